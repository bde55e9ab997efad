//! pose-runtime without std: see Cargo.toml. Exits 0 when a quarter turn about z, as a
//! kernel and through the typed API, takes x to y.
#![no_std]
#![no_main]

use pose_runtime::group::LieGroup;
use pose_runtime::kernels as k;
use pose_runtime::types::SE3;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

// The C runtime starts the program (its `_start` calls `main`), and the prebuilt core of a
// hosted target names an unwinding personality that this binary, built to abort, never uses.
#[link(name = "c")]
extern "C" {}

#[no_mangle]
extern "C" fn rust_eh_personality() {}

fn near(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12)
}

#[no_mangle]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    let quarter = core::f64::consts::FRAC_PI_2;
    let q = k::quat_exp(&[0.0, 0.0, quarter]);
    let by_kernel = k::quat_act(&q, &[1.0, 0.0, 0.0]);
    // A twist is [v, ω].
    let t = SE3::<f64>::exp(&[1.0, 2.0, 3.0, 0.0, 0.0, quarter]);
    let r = t.rotation();
    let by_type = r * [1.0, 0.0, 0.0];
    if near(by_kernel, [0.0, 1.0, 0.0]) && near(by_type, [0.0, 1.0, 0.0]) {
        0
    } else {
        1
    }
}
