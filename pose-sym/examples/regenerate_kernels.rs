//! Rewrites pose-runtime's committed kernels (`pose-runtime/src/kernels/`) from the catalog:
//! run at the workspace's root after changing the catalog, the simplifier or the generator,
//! then review the diff.
//!
//! ```text
//! cargo run --release -p pose-sym --features codegen --example regenerate_kernels
//! ```

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let dir = root.join(pose_sym::codegen::committed::DIR);
    match pose_sym::codegen::committed::write_kernel_files(&dir) {
        Ok(changed) if changed.is_empty() => println!("{}: unchanged", dir.display()),
        Ok(changed) => println!("{}: rewrote {}", dir.display(), changed.join(", ")),
        Err(e) => {
            eprintln!("regenerate_kernels: {e}");
            std::process::exit(1);
        }
    }
}
