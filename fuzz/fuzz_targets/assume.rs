//! The `--assume` parser on any text: an assumption or a message.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    let mut a = pose::sym::assume::Assumptions::new();
    let _ = pose::sym::assume::parse_assumption(src, &mut a);
});
