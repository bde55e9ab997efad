//! pose-runtime's kernels are committed (`pose-runtime/src/kernels/`): regenerating them from
//! the catalog must give the files byte for byte, so that no change to the simplifier, the
//! generator or the catalog alters shipped code without the diff showing it. On a
//! difference, run the command the files' header names and review the diff.

use pose_sym::codegen::committed::{groups, kernel_files, COMMAND, DIR};

/// The generated files, made once for both tests (generating them is most of the time).
fn files() -> &'static [(String, String)] {
    static FILES: std::sync::OnceLock<Vec<(String, String)>> = std::sync::OnceLock::new();
    FILES.get_or_init(|| kernel_files(&groups()).unwrap())
}

#[test]
fn the_committed_kernels_are_what_the_generator_makes() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(DIR);
    let files = files();
    let mut stale = Vec::new();
    for (name, text) in files {
        match std::fs::read_to_string(dir.join(name)) {
            Ok(committed) if committed == *text => {}
            Ok(committed) => {
                let line = committed
                    .lines()
                    .zip(text.lines())
                    .position(|(a, b)| a != b)
                    .map_or(committed.lines().count().min(text.lines().count()), |i| i);
                stale.push(format!("{name} differs from line {}", line + 1));
            }
            Err(e) => stale.push(format!("{name}: {e}")),
        }
    }
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".rs") && !files.iter().any(|(f, _)| *f == name) {
            stale.push(format!("{name} is not generated"));
        }
    }
    assert!(
        stale.is_empty(),
        "the committed kernels are stale ({}): run `{COMMAND}` and review the diff",
        stale.join("; ")
    );
}

#[test]
fn every_kernel_is_filed_once_under_its_group() {
    let files = files();
    for e in pose_sym::codegen::catalog::CATALOG {
        let name = e
            .spec
            .split(['(', '<'])
            .next()
            .unwrap()
            .trim_start_matches("pub fn ");
        let decl = format!("pub fn {name}<");
        let holders: Vec<&str> = files
            .iter()
            .filter(|(_, t)| t.contains(&decl))
            .map(|(f, _)| f.as_str())
            .collect();
        let module = pose_sym::codegen::committed::module_of(e.group).unwrap();
        assert_eq!(holders, [format!("{module}.rs")], "{name}");
    }
}
