//! The lexer and parser on any text: a syntax tree or a positioned error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    if let Err(e) = pose::sym::lang::parse(&src) {
        assert!(e.line >= 1 && e.col >= 1);
    }
});
