//! Batches against per-element nalgebra and glam loops, with the copy floor: the rows of
//! `common/batch_rows.rs` (which the `ratios` bench prints too), at 4,096 and 1M elements.
//!
//! One core: `cargo bench -p pose-runtime --bench batches`; every core:
//! `cargo bench -p pose-runtime --features rayon --bench batches`.

mod common;

fn main() {
    println!(
        "threads: {}",
        if cfg!(feature = "rayon") {
            "every core (rayon)"
        } else {
            "one"
        }
    );
    common::batch_rows::rows(4096, 31, 200);
    common::batch_rows::rows(1_000_000, 11, 1);
}
