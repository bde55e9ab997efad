"""The high-precision reference for tests/sincos.rs: the rotation matrix of (roll, pitch, yaw),
zyx (Eq. 2.15: R = Rz(yaw) Ry(pitch) Rx(roll)), at 4,000 angle triples, each entry rounded once
to f64, computed with mpmath at 60 digits.

The inputs are not stored: both this script and the test make them from the same integer
generator (explog_reference.Rng) with IEEE +, -, *, / only. A quarter uniform over a turn (pitch
over a half turn), a quarter with pitch within 2^-k of +-pi/2 (the gimbal lock), a quarter with
every angle within 2^-k of 0, a quarter within 2^-k of +-pi.
Run `python3 rpy_reference.py > rpy_reference.txt` (mpmath 1.3).
Each output line is the nine entries' f64 bits in hex, row-major.
"""
import mpmath as mp

from explog_reference import Rng

mp.mp.dps = 60
PI = 3.141592653589793
HALF_PI = 1.5707963267948966


def inputs(n):
    r = Rng(2015)
    out = []
    for i in range(n):
        kind = i % 4
        e = 2.0 ** -(1 + r.k(50))
        if kind == 0:
            a = [(2.0 * r.u() - 1.0) * PI, (2.0 * r.u() - 1.0) * HALF_PI, (2.0 * r.u() - 1.0) * PI]
        elif kind == 1:
            s = 1.0 if r.u() < 0.5 else -1.0
            a = [(2.0 * r.u() - 1.0) * PI, s * (HALF_PI - r.u() * e), (2.0 * r.u() - 1.0) * PI]
        elif kind == 2:
            a = [(2.0 * r.u() - 1.0) * e for _ in range(3)]
        else:
            a = [(1.0 if r.u() < 0.5 else -1.0) * (PI - r.u() * e) for _ in range(3)]
        out.append(a)
    return out


def rotation(a):
    roll, pitch, yaw = (mp.mpf(v) for v in a)
    cr, sr = mp.cos(roll), mp.sin(roll)
    cp, sp = mp.cos(pitch), mp.sin(pitch)
    cy, sy = mp.cos(yaw), mp.sin(yaw)
    rz = mp.matrix([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = mp.matrix([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = mp.matrix([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    m = rz * ry * rx
    return [m[i, j] for i in range(3) for j in range(3)]


def main():
    import struct

    for a in inputs(4000):
        row = [struct.unpack(">Q", struct.pack(">d", float(v)))[0] for v in rotation(a)]
        print(" ".join("%016x" % b for b in row))


if __name__ == "__main__":
    main()
