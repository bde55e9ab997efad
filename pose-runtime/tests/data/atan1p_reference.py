"""The high-precision reference for tests/atan1p.rs: atan(sqrt(x)/(1 + y))/sqrt(x) at 20,000
points (x, y), rounded once to f64, computed with mpmath at 60 digits.

The inputs are not stored: both this script and the test make them from the same integer
generator with IEEE +, -, *, / only (correctly rounded in both languages, so the same bits).
Three quarters are in the polynomial's domain (0 <= y <= 1, 0 <= x/(1 + y)^2 < 65/64: y
uniform, near 0 or near 1, and x tiny, uniform, or near the domain's end), a quarter outside
it (y up to 9, x negative, or u beyond 65/64), where the library answers.
Run `python3 atan1p_reference.py > atan1p_reference.txt` (mpmath 1.3).
Each output line is the result's f64 bits in hex.
"""
import mpmath as mp

from explog_reference import Rng  # the same generator, so the test's copy is one

mp.mp.dps = 60


def inputs(n):
    r = Rng(1105)
    out = []
    for i in range(n):
        e = 2.0 ** -(1 + r.k(45))
        kind = r.k(3)
        if i % 4 == 3:
            # Outside the polynomial's domain.
            y = r.u() * 9.0
            if kind == 0:
                x = -(r.u() * 0.8) * (1.0 + y) * (1.0 + y)
            elif kind == 1:
                x = (1.0625 + r.u() * 4.0) * (1.0 + y) * (1.0 + y)
            else:
                x = r.u() * (1.0 + y) * (1.0 + y)
                y = 1.0 + y + e
        else:
            if kind == 0:
                y = r.u()
            elif kind == 1:
                y = r.u() * e
            else:
                y = 1.0 - r.u() * e
            which = r.k(3)
            if which == 0:
                t = r.u() * e
            elif which == 1:
                t = r.u()
            else:
                t = 1.0 - r.u() * e
            x = t * (1.0 + y) * (1.0 + y)
        out.append((x, y))
    return out


def f(x, y):
    x, y = mp.mpf(x), mp.mpf(y)
    d = 1 + y
    if x > 0:
        return mp.atan(mp.sqrt(x) / d) / mp.sqrt(x)
    if x < 0:
        return mp.atanh(mp.sqrt(-x) / d) / mp.sqrt(-x)
    return 1 / d


def hexbits(x):
    import struct
    return "%016x" % struct.unpack("<Q", struct.pack("<d", float(x)))[0]


if __name__ == "__main__":
    for x, y in inputs(20000):
        print(hexbits(f(x, y)))
