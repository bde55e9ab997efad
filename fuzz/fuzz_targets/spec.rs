//! The `kernel!` spec parser and generator on any text: a kernel or a spec error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    let _ = pose::sym::codegen::generate_str(src);
});
