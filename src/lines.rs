//! Reading standard input a line at a time for `pose eval --json -` and the piped REPL:
//! each line in bytes first, so that a bad byte is an error for that line only, and never more
//! than a script's limit in all.

use std::io::{BufRead, Read};

/// One line read: its text (without the line end), or which byte of it is not UTF-8.
pub type Line = Result<String, usize>;

/// The next line of `input`, `None` at the end.
pub fn next(input: &mut impl BufRead) -> std::io::Result<Option<Line>> {
    let mut bytes = Vec::new();
    if input
        .take(pose::session::limits::MAX_SCRIPT)
        .read_until(b'\n', &mut bytes)?
        == 0
    {
        return Ok(None);
    }
    Ok(Some(match String::from_utf8(bytes) {
        Ok(l) => Ok(l.trim_end_matches(['\n', '\r']).to_string()),
        Err(e) => Err(e.utf8_error().valid_up_to() + 1),
    }))
}
