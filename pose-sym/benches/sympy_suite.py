#!/usr/bin/env python3
"""SymPy's `simplify` on the ten tasks of `benches/simplify.rs` (the table of
../shared/notes/anchors.md), each timed from building the input to the simplified output,
as the Rust bench times them. Run beside `cargo bench -p pose-sym --bench simplify` and
compare the total with its `ten_tasks` row:

    python3 pose-sym/benches/sympy_suite.py
"""
import time

import sympy as sp
from sympy import cos, sin, pi, Matrix, eye, simplify


def rot2(t):
    return Matrix([[cos(t), -sin(t)], [sin(t), cos(t)]])


def rotx(t):
    return Matrix([[1, 0, 0], [0, cos(t), -sin(t)], [0, sin(t), cos(t)]])


def roty(t):
    return Matrix([[cos(t), 0, sin(t)], [0, 1, 0], [-sin(t), 0, cos(t)]])


def rotz(t):
    return Matrix([[cos(t), -sin(t), 0], [sin(t), cos(t), 0], [0, 0, 1]])


def rpy2r(r, p, y):
    return rotz(y) * roty(p) * rotx(r)


def homogeneous(r, t):
    m = eye(4)
    m[:3, :3] = r
    m[:3, 3] = t
    return m


th, a, b, r, p, y, w, x, yy, z, phi, psi = sp.symbols(
    "theta a b r p y w x yy z phi psi", real=True
)

TASKS = [
    ("rot2_squared", lambda: simplify(rot2(th) * rot2(th))),
    ("det_rot2", lambda: simplify(rot2(th).det())),
    ("det_rpy2r", lambda: simplify(rpy2r(r, p, y).det())),
    ("det_eul2r", lambda: simplify((rotz(phi) * roty(th) * rotz(psi)).det())),
    ("rtr_rpy2r", lambda: simplify(rpy2r(r, p, y).T * rpy2r(r, p, y))),
    ("rotz_sum", lambda: simplify(rotz(a) * rotz(b))),
    ("cyclic_rule", lambda: simplify(rotx(pi / 2) * roty(th) * rotx(pi / 2).T)),
    ("gimbal_lock", lambda: simplify(roty(p) * rotz(pi / 2) * rotx(y))),
    (
        "se3_times_inverse",
        lambda: simplify(
            homogeneous(rpy2r(r, p, w), Matrix([x, yy, z]))
            * homogeneous(rpy2r(r, p, w), Matrix([x, yy, z])).inv()
        ),
    ),
    ("rot2_cubed", lambda: simplify(rot2(th) * rot2(th) * rot2(th))),
]


def main():
    print(f"SymPy {sp.__version__}")
    total = 0.0
    for name, f in TASKS:
        t0 = time.perf_counter()
        f()
        dt = time.perf_counter() - t0
        total += dt
        print(f"{name:20s} {dt * 1e3:10.1f} ms")
    print(f"{'ten_tasks':20s} {total * 1e3:10.1f} ms")


if __name__ == "__main__":
    main()
