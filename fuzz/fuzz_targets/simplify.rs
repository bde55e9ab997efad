//! `pose simplify`'s reading of any script: a simplified value or a positioned error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    if let Err(e) = pose::session::simplify_script(src, Default::default()) {
        assert!(e.line >= 1 && e.col >= 1);
        assert!(!e.message.contains("internal error"), "{src:?}: {e}");
    }
});
