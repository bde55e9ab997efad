//! Running the `pose` binary as a user does, with standard input.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `pose ARGS` with `stdin` on its standard input.
pub fn pose(args: &[&str], stdin: impl AsRef<[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pose"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("pose runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_ref())
        .unwrap();
    child.wait_with_output().unwrap()
}
