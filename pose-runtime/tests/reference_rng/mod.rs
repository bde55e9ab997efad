//! The integer generator the mpmath reference scripts (`data/*_reference.py`) make their
//! inputs with, so that a test rebuilds the same inputs bit for bit: a 64-bit linear
//! congruential generator, 53 bits of it an exact uniform in [0, 1) — IEEE basic operations
//! only, correctly rounded in both languages.

/// The generator's state.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1): 53 bits, exactly (the scripts' `u`).
    pub fn u(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// An integer in [0, n) (the scripts' `k`).
    pub fn k(&mut self, n: usize) -> usize {
        (self.u() * n as f64) as usize
    }
}
