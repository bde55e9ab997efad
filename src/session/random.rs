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
    /// wraps with a division). Out of line, so that [`Twister::next_u32`]'s common path
    /// inlines.
    #[cold]
    #[inline(never)]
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

    #[inline]
    fn next_u32(&mut self) -> u32 {
        if self.i >= 624 {
            self.twist();
        }
        let y = self.mt[self.i];
        self.i += 1;
        temper(y)
    }

    /// A uniform double in (0, 1) with 53 random bits (MATLAB's `rand`).
    #[inline]
    pub fn uniform(&mut self) -> f64 {
        let a = self.next_u32();
        let b = self.next_u32();
        double(a, b)
    }

    /// `n` of [`Twister::uniform`]'s doubles in order, the state advanced as by `n` calls
    /// of it: each run of whole pairs of words left in the state converted in one loop on
    /// the stack (vectorized), then copied out, so the output is written once (no zeroing
    /// first). `rand(3, 1e6)` in a session, on pages it had used before: 10.5–11.5 ms,
    /// against 12.6–15.8 converted straight into the output by `extend` (not vectorized)
    /// and 28–42 a call of `uniform` at a time into `DMatrix::from_fn`.
    pub fn uniforms(&mut self, n: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(n);
        while out.len() < n {
            if self.i >= 624 {
                self.twist();
            }
            let pairs = ((624 - self.i) / 2).min(n - out.len());
            if pairs == 0 {
                // One word left (a lone `next_u32` before): this double straddles a twist.
                out.push(self.uniform());
                continue;
            }
            // Converted on the stack (a loop the compiler vectorizes), then copied out.
            let mut block = [0.0; 312];
            let words = &self.mt[self.i..self.i + 2 * pairs];
            for (o, w) in block.iter_mut().zip(words.chunks_exact(2)) {
                *o = double(temper(w[0]), temper(w[1]));
            }
            out.extend_from_slice(&block[..pairs]);
            self.i += 2 * pairs;
        }
        out
    }

    /// `n` standard normal deviates by the polar method, in order, the state (and the spare
    /// deviate) left as by `n` draws of one at a time (`normal`, which the tests keep as the
    /// definition): the uniforms drawn in rounds of as many pairs as could
    /// still be needed — every one of which the one-at-a-time loop would draw too, since it
    /// needs that many accepted — through [`Twister::uniforms`] (`randn(3, 1e6)` 51–90 ms,
    /// against 60–106 one at a time; the logarithms and square roots are most of it).
    pub fn normals(&mut self, n: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(n);
        if n > 0 {
            out.extend(self.spare.take());
        }
        while out.len() < n {
            let pairs = (n - out.len()).div_ceil(2);
            for w in self.uniforms(2 * pairs).chunks_exact(2) {
                if let Some((a, b)) = polar(w[0], w[1]) {
                    out.push(a);
                    if out.len() < n {
                        out.push(b);
                    } else {
                        self.spare = Some(b);
                    }
                }
            }
        }
        out
    }

    /// A standard normal deviate, drawn alone: the definition [`Twister::normals`] is tested
    /// against.
    #[cfg(test)]
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let (p, q) = (self.uniform(), self.uniform());
            if let Some((a, b)) = polar(p, q) {
                self.spare = Some(b);
                return a;
            }
        }
    }
}

/// The polar method's two normal deviates from two uniforms in (0, 1), or `None` where the
/// point they make falls outside the unit disc (or at its centre).
#[inline]
fn polar(p: f64, q: f64) -> Option<(f64, f64)> {
    let (u, v) = (2.0 * p - 1.0, 2.0 * q - 1.0);
    let s = u * u + v * v;
    (s > 0.0 && s < 1.0).then(|| {
        let k = (-2.0 * s.ln() / s).sqrt();
        (u * k, v * k)
    })
}

/// MT19937's tempering of a state word into an output.
#[inline]
fn temper(mut y: u32) -> u32 {
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c_5680;
    y ^= (y << 15) & 0xefc6_0000;
    y ^ (y >> 18)
}

/// The double in (0, 1) of two outputs: 27 bits of the first and 26 of the second, as
/// MATLAB's `rand` (genrand_res53).
#[inline]
fn double(a: u32, b: u32) -> f64 {
    let (a, b) = ((a >> 5) as f64, (b >> 6) as f64);
    // Division by 2⁵³ is the exact multiplication by 2⁻⁵³.
    (a * 67_108_864.0 + b) * (1.0 / 9_007_199_254_740_992.0)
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
    fn filled_doubles_are_the_one_at_a_time_stream() {
        // From a fresh state and from one a lone word off its pairs (so doubles straddle
        // the twists), over lengths up to several twists: the same bits, and the states
        // after agree.
        for (seed, skew) in [(0, false), (7, false), (7, true), (1, true)] {
            for n in [0, 1, 311, 312, 313, 624, 1000, 2000] {
                let mut a = Twister::new(seed);
                if skew {
                    a.next_u32();
                }
                let mut b = a.clone();
                let one: Vec<f64> = (0..n).map(|_| a.uniform()).collect();
                let filled = b.uniforms(n);
                assert!(
                    one.iter()
                        .zip(&filled)
                        .all(|(x, y)| x.to_bits() == y.to_bits()),
                    "seed {seed} skew {skew} n {n}"
                );
                assert_eq!(a.next_u32(), b.next_u32(), "seed {seed} skew {skew} n {n}");
            }
        }
    }

    #[test]
    fn drawn_normals_are_the_one_at_a_time_stream() {
        // With and without a spare deviate to start from, over lengths odd and even: the
        // same bits, then the same spare and state after.
        for (seed, spare) in [(0, false), (3, true), (9, false), (9, true)] {
            for n in [0, 1, 2, 3, 311, 1000, 4097] {
                let mut a = Twister::new(seed);
                if spare {
                    a.normal();
                }
                let mut b = a.clone();
                let one: Vec<f64> = (0..n).map(|_| a.normal()).collect();
                let drawn = b.normals(n);
                assert!(
                    one.iter()
                        .zip(&drawn)
                        .all(|(x, y)| x.to_bits() == y.to_bits())
                        && one.len() == drawn.len(),
                    "seed {seed} spare {spare} n {n}"
                );
                assert_eq!(
                    a.normal().to_bits(),
                    b.normal().to_bits(),
                    "seed {seed} spare {spare} n {n}"
                );
                assert_eq!(
                    a.uniform().to_bits(),
                    b.uniform().to_bits(),
                    "seed {seed} spare {spare} n {n}"
                );
            }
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
