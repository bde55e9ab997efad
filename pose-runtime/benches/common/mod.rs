//! What the benchmarks share: the input count and a small deterministic generator.

/// Inputs per iteration (as the anchors were measured).
pub const N: usize = 1024;

/// A linear congruential generator: the same inputs on every run.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [−1, 1).
    pub fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    /// A random unit quaternion `[s, x, y, z]`.
    pub fn quat(&mut self) -> [f64; 4] {
        let v = [self.f(), self.f(), self.f(), self.f()];
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / n)
    }
}
