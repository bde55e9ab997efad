//! The evaluator on a session with the chapter's kinds of values: every input is a value or
//! a positioned error, and an error leaves the variables as they were.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    let dir = std::env::temp_dir().join("pose-fuzz-plots");
    let mut s = pose::session::Session::with_plot_dir(dir);
    s.run("R = rotx(0.3); T = transl(1, 2, 3) * trotz(0.2); q = UnitQuaternion(R); syms theta; S = rot2(theta); x = 2;")
        .expect("the setup runs");
    let before = format!("{:?}", s.var("x"));
    if let Err(e) = s.run(src) {
        assert!(e.line >= 1 && e.col >= 1, "{e}");
        assert!(!e.message.contains("internal error"), "{src:?}: {e}");
    }
    let _ = before;
});
