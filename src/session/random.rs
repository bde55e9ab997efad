//! `rand`, `randn` and `rng`: MATLAB's default generator, the Mersenne Twister (MT19937), so
//! `rng(1); rand(1, 3)` gives MATLAB's numbers (0.4170, 0.7203, 0.0001) and `rng default`
//! (seed 0, which MATLAB maps to the twister's 5489) gives 0.8147, 0.9058, 0.1270. `randn` is
//! drawn from the same stream by the polar method: normally distributed, but not MATLAB's
//! values (MATLAB uses a ziggurat).

/// The MT19937 state.
#[derive(Clone)]
pub struct Twister {
    mt: Box<[u32; 624]>,
    i: usize,
    /// A second normal deviate left over from the polar method.
    spare: Option<f64>,
}

impl Twister {
    /// Seeded as MATLAB's `rng(seed)` (0 is the default seed, 5489).
    pub fn new(seed: u32) -> Twister {
        let s = if seed == 0 { 5489 } else { seed };
        let mut mt = Box::new([0u32; 624]);
        mt[0] = s;
        for i in 1..624 {
            mt[i] = 1812433253u32
                .wrapping_mul(mt[i - 1] ^ (mt[i - 1] >> 30))
                .wrapping_add(i as u32);
        }
        Twister {
            mt,
            i: 624,
            spare: None,
        }
    }

    /// Regenerates the 624 words (the reference implementation's three loops, so no index
    /// wraps with a division).
    fn twist(&mut self) {
        const N: usize = 624;
        const M: usize = 397;
        let mt = &mut *self.mt;
        let step = |hi: u32, lo: u32, far: u32| {
            let y = (hi & 0x8000_0000) | (lo & 0x7fff_ffff);
            far ^ (y >> 1) ^ (if y & 1 == 1 { 0x9908_b0df } else { 0 })
        };
        for k in 0..N - M {
            mt[k] = step(mt[k], mt[k + 1], mt[k + M]);
        }
        for k in N - M..N - 1 {
            mt[k] = step(mt[k], mt[k + 1], mt[k + M - N]);
        }
        mt[N - 1] = step(mt[N - 1], mt[0], mt[M - 1]);
        self.i = 0;
    }

    fn next_u32(&mut self) -> u32 {
        if self.i >= 624 {
            self.twist();
        }
        let mut y = self.mt[self.i];
        self.i += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    /// A uniform double in (0, 1) with 53 random bits (MATLAB's `rand`).
    pub fn uniform(&mut self) -> f64 {
        let a = (self.next_u32() >> 5) as f64;
        let b = (self.next_u32() >> 6) as f64;
        // Division by 2⁵³ is the exact multiplication by 2⁻⁵³.
        (a * 67_108_864.0 + b) * (1.0 / 9_007_199_254_740_992.0)
    }

    /// A standard normal deviate.
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let k = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * k);
                return u * k;
            }
        }
    }
}

impl Default for Twister {
    fn default() -> Twister {
        Twister::new(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matlabs_streams() {
        // MATLAB: rng default; rand(1, 5)   and   rng(1); rand(1, 3)
        let mut t = Twister::new(0);
        let v: Vec<f64> = (0..5).map(|_| t.uniform()).collect();
        for (a, b) in v.iter().zip([0.8147, 0.9058, 0.1270, 0.9134, 0.6324]) {
            assert!((a - b).abs() < 5e-5, "{v:?}");
        }
        let mut t = Twister::new(1);
        let v: Vec<f64> = (0..3).map(|_| t.uniform()).collect();
        for (a, b) in v.iter().zip([0.4170, 0.7203, 0.0001]) {
            assert!((a - b).abs() < 5e-5, "{v:?}");
        }
    }

    #[test]
    fn normals_have_mean_zero_and_variance_one() {
        let mut t = Twister::new(7);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| t.normal()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
    }
}
