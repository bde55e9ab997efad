//! Exact rational numbers, the constants of every expression.
//!
//! A [`Rat`] is `n/d` in lowest terms with `d > 0`, stored in `i64`. Arithmetic is checked:
//! an operation whose exact result does not fit returns `None`, and the caller treats the
//! expression as opaque rather than computing a wrong answer.

use std::cmp::Ordering;
use std::fmt;
use std::str::FromStr;

/// An exact rational number in lowest terms.
///
/// ```
/// use pose_sym::Rat;
/// let half = Rat::new(1, 2);
/// assert_eq!(half.checked_add(half), Some(Rat::ONE));
/// assert_eq!("0.25".parse::<Rat>().unwrap(), Rat::new(1, 4));
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Rat {
    n: i64,
    d: i64,
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

impl Rat {
    /// Zero.
    pub const ZERO: Rat = Rat { n: 0, d: 1 };
    /// One.
    pub const ONE: Rat = Rat { n: 1, d: 1 };
    /// Minus one.
    pub const MINUS_ONE: Rat = Rat { n: -1, d: 1 };

    /// `n/d` reduced to lowest terms. Panics only if `d == 0` (a programming error).
    pub fn new(n: i64, d: i64) -> Rat {
        assert!(d != 0, "Rat::new with zero denominator");
        Rat::from_i128(n as i128, d as i128).expect("i64 ratio always fits after reduction")
    }

    /// The integer `n`.
    pub const fn int(n: i64) -> Rat {
        Rat { n, d: 1 }
    }

    fn from_i128(n: i128, d: i128) -> Option<Rat> {
        if d == 0 {
            return None;
        }
        let g = gcd(n, d).max(1);
        let (mut n, mut d) = (n / g, d / g);
        if d < 0 {
            n = -n;
            d = -d;
        }
        Some(Rat {
            n: i64::try_from(n).ok()?,
            d: i64::try_from(d).ok()?,
        })
    }

    /// The numerator (carries the sign).
    pub fn numer(self) -> i64 {
        self.n
    }

    /// The denominator (always positive).
    pub fn denom(self) -> i64 {
        self.d
    }

    /// Whether this is an integer.
    pub fn is_integer(self) -> bool {
        self.d == 1
    }

    /// Whether this is zero.
    pub fn is_zero(self) -> bool {
        self.n == 0
    }

    /// Whether this is one.
    pub fn is_one(self) -> bool {
        self.n == 1 && self.d == 1
    }

    /// Whether this is negative.
    pub fn is_negative(self) -> bool {
        self.n < 0
    }

    /// `self + o`, or `None` on overflow.
    pub fn checked_add(self, o: Rat) -> Option<Rat> {
        let n = self.n as i128 * o.d as i128 + o.n as i128 * self.d as i128;
        Rat::from_i128(n, self.d as i128 * o.d as i128)
    }

    /// `self - o`, or `None` on overflow.
    pub fn checked_sub(self, o: Rat) -> Option<Rat> {
        self.checked_add(o.neg())
    }

    /// `self * o`, or `None` on overflow.
    pub fn checked_mul(self, o: Rat) -> Option<Rat> {
        Rat::from_i128(self.n as i128 * o.n as i128, self.d as i128 * o.d as i128)
    }

    /// `self / o`, or `None` when `o` is zero or on overflow.
    pub fn checked_div(self, o: Rat) -> Option<Rat> {
        if o.n == 0 {
            return None;
        }
        Rat::from_i128(self.n as i128 * o.d as i128, self.d as i128 * o.n as i128)
    }

    /// `-self`.
    #[allow(clippy::should_implement_trait)]
    pub fn neg(self) -> Rat {
        Rat {
            n: -self.n,
            d: self.d,
        }
    }

    /// `|self|`.
    pub fn abs(self) -> Rat {
        Rat {
            n: self.n.abs(),
            d: self.d,
        }
    }

    /// `self^k` for an integer `k` (negative powers invert), or `None` on overflow or `0^-k`.
    pub fn checked_pow(self, k: i32) -> Option<Rat> {
        let mut base = if k < 0 {
            Rat::ONE.checked_div(self)?
        } else {
            self
        };
        let mut e = k.unsigned_abs();
        let mut acc = Rat::ONE;
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.checked_mul(base)?;
            }
            e >>= 1;
            if e > 0 {
                base = base.checked_mul(base)?;
            }
        }
        Some(acc)
    }

    /// The exact square root when numerator and denominator are perfect squares.
    pub fn sqrt_exact(self) -> Option<Rat> {
        if self.n < 0 {
            return None;
        }
        let isqrt = |v: i64| -> Option<i64> {
            let r = (v as f64).sqrt().round() as i64;
            (r - 1..=r + 1).find(|c| *c >= 0 && c.checked_mul(*c) == Some(v))
        };
        Some(Rat {
            n: isqrt(self.n)?,
            d: isqrt(self.d)?,
        })
    }

    /// The nearest `f64`.
    pub fn to_f64(self) -> f64 {
        self.n as f64 / self.d as f64
    }

    /// `self` reduced into `[0, m)` for positive `m` (used for angle multiples of π).
    pub fn rem_euclid(self, m: Rat) -> Option<Rat> {
        let q = self.checked_div(m)?;
        let fl = q.n.div_euclid(q.d);
        self.checked_sub(m.checked_mul(Rat::int(fl))?)
    }
}

impl Ord for Rat {
    fn cmp(&self, o: &Rat) -> Ordering {
        (self.n as i128 * o.d as i128).cmp(&(o.n as i128 * self.d as i128))
    }
}

impl PartialOrd for Rat {
    fn partial_cmp(&self, o: &Rat) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl fmt::Display for Rat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.d == 1 {
            write!(f, "{}", self.n)
        } else {
            write!(f, "{}/{}", self.n, self.d)
        }
    }
}

/// Why a string is not a rational literal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseRatError(pub String);

impl fmt::Display for ParseRatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "not an exact number: {}", self.0)
    }
}

impl std::error::Error for ParseRatError {}

impl FromStr for Rat {
    type Err = ParseRatError;

    /// Parses `12`, `-3/4`, `0.25`, `1e-3`, `2.5e2` exactly.
    fn from_str(s: &str) -> Result<Rat, ParseRatError> {
        let err = || ParseRatError(s.to_string());
        if let Some((a, b)) = s.split_once('/') {
            let a: i64 = a.trim().parse().map_err(|_| err())?;
            let b: i64 = b.trim().parse().map_err(|_| err())?;
            if b == 0 {
                return Err(err());
            }
            return Ok(Rat::new(a, b));
        }
        let (mant, exp) = match s.find(['e', 'E']) {
            Some(i) => (&s[..i], s[i + 1..].parse::<i32>().map_err(|_| err())?),
            None => (s, 0),
        };
        let (neg, mant) = match mant.strip_prefix('-') {
            Some(m) => (true, m),
            None => (false, mant.strip_prefix('+').unwrap_or(mant)),
        };
        let (ip, fp) = mant.split_once('.').unwrap_or((mant, ""));
        if ip.is_empty() && fp.is_empty() {
            return Err(err());
        }
        if !ip.chars().chain(fp.chars()).all(|c| c.is_ascii_digit()) {
            return Err(err());
        }
        let digits = format!("{ip}{fp}");
        let digits = digits.trim_start_matches('0');
        let n: i128 = if digits.is_empty() {
            0
        } else {
            digits.parse().map_err(|_| err())?
        };
        let scale = exp - fp.len() as i32;
        let ten = Rat::int(10).checked_pow(scale).ok_or_else(err)?;
        let n = i64::try_from(n).map_err(|_| err())?;
        let v = Rat::int(n).checked_mul(ten).ok_or_else(err)?;
        Ok(if neg { v.neg() } else { v })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_decimal_exactly() {
        assert_eq!("0.3".parse::<Rat>().unwrap(), Rat::new(3, 10));
        assert_eq!("-2.5e2".parse::<Rat>().unwrap(), Rat::int(-250));
        assert_eq!("1e-3".parse::<Rat>().unwrap(), Rat::new(1, 1000));
        assert_eq!("6/8".parse::<Rat>().unwrap(), Rat::new(3, 4));
        assert!("1/0".parse::<Rat>().is_err());
        assert!("abc".parse::<Rat>().is_err());
    }

    #[test]
    fn overflow_is_none_not_wrong() {
        let big = Rat::int(i64::MAX);
        assert_eq!(big.checked_mul(Rat::int(2)), None);
        assert_eq!(Rat::int(3).checked_pow(-2), Some(Rat::new(1, 9)));
        assert_eq!(Rat::new(9, 4).sqrt_exact(), Some(Rat::new(3, 2)));
        assert_eq!(Rat::int(2).sqrt_exact(), None);
        assert_eq!(Rat::new(5, 2).rem_euclid(Rat::int(2)), Some(Rat::new(1, 2)));
        assert_eq!(
            Rat::new(-1, 2).rem_euclid(Rat::int(2)),
            Some(Rat::new(3, 2))
        );
    }
}
