//! Exact rational numbers, the constants of every expression.
//!
//! A [`Rat`] is `n/d` in lowest terms with `d > 0`, stored in `i128` (38 digits: a product of
//! two 16-digit decimals, as a session makes of a number next to a symbol, is exact).
//! Arithmetic is checked: an operation whose exact result does not fit returns `None`, and
//! the caller keeps the expression as it is (`a*b` of two numbers, every factor printed)
//! rather than computing a wrong answer.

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
/// // Past 2^63: 4294967296 · 4294967297 exactly.
/// let p = Rat::int(4294967296).checked_mul(Rat::int(4294967297)).unwrap();
/// assert_eq!(p.to_string(), "18446744078004518912");
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Rat {
    n: i128,
    d: i128,
}

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    // The common case, both within 64 bits: the machine's division, not u128's (a call).
    if let (Ok(x), Ok(y)) = (u64::try_from(a), u64::try_from(b)) {
        let (mut x, mut y) = (x, y);
        while y != 0 {
            let t = x % y;
            x = y;
            y = t;
        }
        return x as i128;
    }
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    // Only gcd(i128::MIN, 0) or gcd(i128::MIN, i128::MIN) is 2^127, which does not fit:
    // the callers then find no exact result.
    i128::try_from(a).unwrap_or(0)
}

/// `a / b`, by the machine's division where both fit in 64 bits (u128's is a call).
fn div(a: i128, b: i128) -> i128 {
    match (i64::try_from(a), i64::try_from(b)) {
        (Ok(x), Ok(y)) if y != -1 => (x / y) as i128,
        _ => a / b,
    }
}

/// The integer square root (the largest r with r² ≤ v), for v ≥ 0.
fn isqrt(v: i128) -> i128 {
    if v < 2 {
        return v;
    }
    // Newton's iteration from above, on unsigned values (no overflow).
    let v = v as u128;
    let mut x = 1u128 << (128 - v.leading_zeros()).div_ceil(2);
    loop {
        let y = (x + v / x) / 2;
        if y >= x {
            return x as i128;
        }
        x = y;
    }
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
        Rat::ratio(n as i128, d as i128).expect("an i64 ratio always fits after reduction")
    }

    /// The integer `n`.
    pub const fn int(n: i64) -> Rat {
        Rat { n: n as i128, d: 1 }
    }

    /// The integer `n` of up to 38 digits.
    pub const fn int128(n: i128) -> Rat {
        Rat { n, d: 1 }
    }

    /// `n/d` reduced, or `None` if `d` is 0 or a reduced part does not fit.
    pub fn ratio(n: i128, d: i128) -> Option<Rat> {
        if d == 0 {
            return None;
        }
        let g = gcd(n, d);
        if g == 0 {
            return None;
        }
        let (mut n, mut d) = if g == 1 {
            (n, d)
        } else {
            (div(n, g), div(d, g))
        };
        if d < 0 {
            n = n.checked_neg()?;
            d = d.checked_neg()?;
        }
        Some(Rat { n, d })
    }

    /// The numerator (carries the sign).
    pub fn numer(self) -> i128 {
        self.n
    }

    /// The denominator (always positive).
    pub fn denom(self) -> i128 {
        self.d
    }

    /// The value as an `i64`, if it is an integer that fits.
    pub fn to_i64(self) -> Option<i64> {
        if self.d == 1 {
            i64::try_from(self.n).ok()
        } else {
            None
        }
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
        // a/b + c/d = (a·(d/g) + c·(b/g)) / (b·(d/g)), g = gcd(b, d): no larger than needed.
        let g = gcd(self.d, o.d);
        let (bd, db) = (div(self.d, g), div(o.d, g));
        let n = self.n.checked_mul(db)?.checked_add(o.n.checked_mul(bd)?)?;
        Rat::ratio(n, self.d.checked_mul(db)?)
    }

    /// `self - o`, or `None` on overflow.
    pub fn checked_sub(self, o: Rat) -> Option<Rat> {
        self.checked_add(o.checked_neg()?)
    }

    /// `self * o`, or `None` on overflow.
    pub fn checked_mul(self, o: Rat) -> Option<Rat> {
        // Cross-reduced first, so the products are the result's own parts.
        let g1 = gcd(self.n, o.d).max(1);
        let g2 = gcd(o.n, self.d).max(1);
        let n = div(self.n, g1).checked_mul(div(o.n, g2))?;
        let d = div(self.d, g2).checked_mul(div(o.d, g1))?;
        Rat::ratio(n, d)
    }

    /// `self / o`, or `None` when `o` is zero or on overflow.
    pub fn checked_div(self, o: Rat) -> Option<Rat> {
        if o.n == 0 {
            return None;
        }
        self.checked_mul(Rat::ratio(o.d, o.n)?)
    }

    /// `-self`, or `None` for the one value whose negation does not fit.
    pub fn checked_neg(self) -> Option<Rat> {
        Some(Rat {
            n: self.n.checked_neg()?,
            d: self.d,
        })
    }

    /// `-self` (saturating at the one value whose negation does not fit, −2^127).
    #[allow(clippy::should_implement_trait)]
    pub fn neg(self) -> Rat {
        Rat {
            n: self.n.saturating_neg(),
            d: self.d,
        }
    }

    /// `|self|` (saturating as [`neg`](Self::neg)).
    pub fn abs(self) -> Rat {
        Rat {
            n: self.n.saturating_abs(),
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
        let root = |v: i128| -> Option<i128> {
            let r = isqrt(v);
            (r.checked_mul(r) == Some(v)).then_some(r)
        };
        Some(Rat {
            n: root(self.n)?,
            d: root(self.d)?,
        })
    }

    /// The nearest `f64` (within an ulp or so: each part rounded, then divided).
    pub fn to_f64(self) -> f64 {
        self.n as f64 / self.d as f64
    }

    /// `self` reduced into `[0, m)` for positive `m` (used for angle multiples of π).
    pub fn rem_euclid(self, m: Rat) -> Option<Rat> {
        let q = self.checked_div(m)?;
        let fl = q.n.div_euclid(q.d);
        self.checked_sub(m.checked_mul(Rat::int128(fl))?)
    }
}

impl Ord for Rat {
    /// Exact, without overflow: the integer parts first, then (reversed) the reciprocals of
    /// the fractional parts — the continued-fraction comparison.
    fn cmp(&self, o: &Rat) -> Ordering {
        // Parts within 64 bits: their cross products fit in 128.
        let small = |v: i128| i64::try_from(v).is_ok();
        if small(self.n) && small(self.d) && small(o.n) && small(o.d) {
            return (self.n * o.d).cmp(&(o.n * self.d));
        }
        let (mut a, mut b, mut c, mut d) = (self.n, self.d, o.n, o.d);
        let mut flip = false;
        loop {
            let (qa, ra) = (a.div_euclid(b), a.rem_euclid(b));
            let (qc, rc) = (c.div_euclid(d), c.rem_euclid(d));
            let ord = qa.cmp(&qc).then_with(|| match (ra == 0, rc == 0) {
                (true, true) => Ordering::Equal,
                (true, false) => Ordering::Less,
                (false, true) => Ordering::Greater,
                (false, false) => Ordering::Equal,
            });
            if ord != Ordering::Equal || ra == 0 || rc == 0 {
                return if flip { ord.reverse() } else { ord };
            }
            // ra/b vs rc/d, both in (0, 1): compare d/rc vs b/ra instead.
            (a, b, c, d) = (b, ra, d, rc);
            flip = !flip;
        }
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
            let a: i128 = a.trim().parse().map_err(|_| err())?;
            let b: i128 = b.trim().parse().map_err(|_| err())?;
            return Rat::ratio(a, b).ok_or_else(err);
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
        let v = Rat::int128(n).checked_mul(ten).ok_or_else(err)?;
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
        let big = Rat::int128(i128::MAX);
        assert_eq!(big.checked_mul(Rat::int(2)), None);
        assert_eq!(big.checked_add(Rat::ONE), None);
        assert_eq!(Rat::int128(i128::MIN).checked_neg(), None);
        assert_eq!(Rat::int(3).checked_pow(-2), Some(Rat::new(1, 9)));
        assert_eq!(Rat::new(9, 4).sqrt_exact(), Some(Rat::new(3, 2)));
        assert_eq!(Rat::int(2).sqrt_exact(), None);
        assert_eq!(Rat::new(5, 2).rem_euclid(Rat::int(2)), Some(Rat::new(1, 2)));
        assert_eq!(
            Rat::new(-1, 2).rem_euclid(Rat::int(2)),
            Some(Rat::new(3, 2))
        );
    }

    #[test]
    fn past_two_to_the_63_is_exact() {
        let a = Rat::int(123456789);
        assert_eq!(
            a.checked_pow(3).unwrap().to_string(),
            "1881676371789154860897069"
        );
        assert_eq!(
            "0.0028942893050953804".parse::<Rat>().unwrap().to_string(),
            "7235723262738451/2500000000000000000"
        );
        let sq = Rat::int128(9999999999999999999).checked_pow(2).unwrap();
        assert_eq!(sq.sqrt_exact(), Some(Rat::int128(9999999999999999999)));
        assert_eq!(sq.checked_add(Rat::ONE).unwrap().sqrt_exact(), None);
    }

    #[test]
    fn comparison_is_exact_where_cross_products_overflow() {
        let big = i128::MAX / 3;
        let (a, b) = (
            Rat::ratio(big, big - 1).unwrap(),
            Rat::ratio(big - 1, big - 2).unwrap(),
        );
        // (n)/(n−1) decreases in n: b is the larger.
        assert!(a < b);
        assert_eq!(b.cmp(&a), Ordering::Greater);
        assert_eq!(a.cmp(&a), Ordering::Equal);
        let mut v = vec![
            Rat::new(3, 7),
            Rat::new(-1, 2),
            Rat::new(2, 5),
            Rat::int(-3),
            Rat::new(5, 12),
        ];
        v.sort();
        assert_eq!(
            v,
            [
                Rat::int(-3),
                Rat::new(-1, 2),
                Rat::new(2, 5),
                Rat::new(5, 12),
                Rat::new(3, 7)
            ]
        );
        assert!(Rat::new(-1, 3) > Rat::new(-1, 2));
    }
}
