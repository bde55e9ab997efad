"""The high-precision reference for tests/explog.rs: the exact quaternion exponential and
logarithm of 10,000 inputs each, rounded once to f64, computed with mpmath at 60 digits.

The inputs are not stored: both this script and the test make them from the same integer
generator with IEEE +, -, *, / and sqrt only (correctly rounded in both languages, so the
same bits), at rotation angles spread over [0, pi] with the small-angle and near-pi ends
drawn densely. Run `python3 explog_reference.py > explog_reference.txt` (mpmath 1.3).
Each output line is one result's components as the hex of their f64 bits.
"""
import math

import mpmath as mp

mp.mp.dps = 60
MASK = (1 << 64) - 1
PI = 3.141592653589793  # the f64 nearest pi


class Rng:
    def __init__(self, seed):
        self.s = seed

    def u(self):
        """Uniform in [0, 1): 53 bits, exactly."""
        self.s = (self.s * 6364136223846793005 + 1442695040888963407) & MASK
        return (self.s >> 11) / float(1 << 53)

    def k(self, n):
        """An integer in [0, n)."""
        return int(self.u() * n)


def axis(r):
    while True:
        a = [2.0 * r.u() - 1.0 for _ in range(3)]
        n = math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
        if 0.1 < n <= 1.0:
            return [a[0] / n, a[1] / n, a[2] / n]


def angle(r, i):
    """theta in [0, pi]: a third uniform, a third within 2^-k of 0, a third of pi."""
    kind = i % 3
    if kind == 0:
        return PI * r.u()
    e = 2.0 ** -(1 + r.k(45))
    if kind == 1:
        return r.u() * e
    return PI - r.u() * e


def exp_inputs(n):
    r = Rng(2026)
    out = []
    for i in range(n):
        th = angle(r, i)
        a = axis(r)
        out.append([th * a[0], th * a[1], th * a[2]])
    return out


def log_inputs(n):
    """q = ((1 - t^2)/(1 + t^2), 2t/(1 + t^2) axis) with t = tan(theta/4) in [0, 1], the
    sign of the whole flipped for half of them."""
    r = Rng(4052)
    out = []
    for i in range(n):
        kind = i % 3
        if kind == 0:
            t = r.u()
        else:
            e = 2.0 ** -(1 + r.k(45))
            t = r.u() * e if kind == 1 else 1.0 - r.u() * e
        a = axis(r)
        d = 1.0 + t * t
        c, s = (1.0 - t * t) / d, 2.0 * t / d
        q = [c, s * a[0], s * a[1], s * a[2]]
        if r.u() < 0.5:
            q = [-x for x in q]
        out.append(q)
    return out


def exp_ref(w):
    w = [mp.mpf(x) for x in w]
    th = mp.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
    if th == 0:
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    k = mp.sin(th / 2) / th
    return [mp.cos(th / 2)] + [k * x for x in w]


def log_ref(q):
    q = [mp.mpf(x) for x in q]
    s, v = q[0], q[1:]
    n = mp.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    if n == 0:
        return [mp.mpf(0)] * 3
    sign = -1 if s < 0 else 1
    f = sign * 2 * mp.atan2(n, abs(s)) / n
    return [f * x for x in v]


def hexbits(x):
    import struct
    return "%016x" % struct.unpack("<Q", struct.pack("<d", float(x)))[0]


if __name__ == "__main__":
    N = 10000
    print("# exp %d" % N)
    for w in exp_inputs(N):
        print(" ".join(hexbits(x) for x in exp_ref(w)))
    print("# log %d" % N)
    for q in log_inputs(N):
        print(" ".join(hexbits(x) for x in log_ref(q)))
