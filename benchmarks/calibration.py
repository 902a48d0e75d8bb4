"""Focal lengths from fundamental matrices (seed 002 §6:5): exact (python-flint, exactchiral.calibration) vs sympy
(the same algorithm in sympy rationals) vs float (numpy, the report's rotations), in the same process; and the float
error near the critical configurations (principal rays meeting), where the exact answer is known.

    python benchmarks/calibration.py [--n 10000] [--sympy 200] [--seed 0]

Prints the load average, the times, the ratios (sympy / exact must be >= 50; float / exact for scale; the
step-by-step exact reference / exact) and the float error table.
The sympy and float peers compute the same (6.10)-(6.14) quantities; sympy runs on a subset (it is slow) and its
time is extrapolated per matrix, which the output says.
"""

from __future__ import annotations

import argparse
import os
import random
import time

import numpy as np
import sympy as sp
from flint import fmpq

from exactchiral.calibration import floating as cfl
from exactchiral.calibration import focal_lengths as fo
from exactchiral.calibration import scenes
from exactchiral.generate import RandomSource
from exactchiral.numbers import Vector, identity
from exactchiral.tensors import fundamental_matrix


def instances(n: int, seed: int) -> list:
    """n fundamental matrices of pinhole pairs with rational focal lengths and principal points (exact truth)."""
    src = RandomSource(rng=random.Random(seed))
    out = []
    while len(out) < n:
        f1, f2 = fmpq(src.integer(100, 900)), fmpq(src.integer(100, 900))
        p1 = (src.integer(-50, 50), src.integer(-50, 50))
        p2 = (src.integer(-50, 50), src.integer(-50, 50))
        R = scenes.random_cayley(src)
        c = Vector([src.integer(-9, 9) for _ in range(3)])
        if c.is_zero():
            continue
        A = scenes.euclidean_camera(scenes.calibration_matrix(f1, f1, 0, *p1), identity(3), [0, 0, 0])
        B = scenes.euclidean_camera(scenes.calibration_matrix(f2, f2, 0, *p2), R, c)
        out.append((fundamental_matrix(A, B), p1, p2, f1 * f1, f2 * f2))
    return out


def sympy_focal(F, p1, p2):
    """The same algorithm in sympy Rationals (centring, rational similarity, (6.10), (6.13)-(6.14))."""
    Fm = sp.Matrix(3, 3, [sp.Rational(int(x.p), int(x.q)) for x in F.entries()])
    T1 = sp.Matrix([[1, 0, p1[0]], [0, 1, p1[1]], [0, 0, 1]])
    T2 = sp.Matrix([[1, 0, p2[0]], [0, 1, p2[1]], [0, 0, 1]])
    F0 = T2.T * Fm * T1
    e, e2 = F0.nullspace()[0], F0.T.nullspace()[0]
    S = sp.Matrix([[e[0], e[1], 0], [-e[1], e[0], 0], [0, 0, 1]])
    S2 = sp.Matrix([[e2[0], e2[1], 0], [-e2[1], e2[0], 0], [0, 0, 1]])
    Fn = S2.inv().T * F0 * S.inv()
    en, en2 = S * e, S2 * e2
    a = Fn[2, 2] / (en[0] * en2[0])
    b, c, d = -Fn[2, 1] / en2[0], -Fn[1, 2] / en[0], Fn[1, 1]
    k1 = -a * c * en[0] ** 2 / (a * c * en[2] ** 2 + b * d) / (e[0] ** 2 + e[1] ** 2)
    k2 = -a * b * en2[0] ** 2 / (a * b * en2[2] ** 2 + c * d) / (e2[0] ** 2 + e2[1] ** 2)
    return k1, k2


def near_critical(eps_list, seed: int) -> list:
    """Camera 2's principal ray passes eps away from a point of camera 1's (eps = 0: they meet); exact f^2 vs the
    float algorithm on the exact F rounded to doubles."""
    src = RandomSource(rng=random.Random(seed))
    R = scenes.random_cayley(src)
    d = R.row(2)
    rows = []
    for eps in eps_list:
        c = Vector([0, 0, 5]) - d * 3 + Vector([fmpq(eps), 0, 0])
        A = scenes.euclidean_camera(scenes.calibration_matrix(400, 400), identity(3), [0, 0, 0])
        B = scenes.euclidean_camera(scenes.calibration_matrix(500, 500), R, c)
        F = fundamental_matrix(A, B)
        ex = fo.focal_lengths(F)
        fl = cfl.focal_lengths(F.to_numpy())
        rows.append((eps, ex.f1_squared, ex.degenerate is not None, fl["f1_squared"]))
    return rows


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--sympy", type=int, default=200, help="how many of the n matrices sympy runs on")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)
    load = os.getloadavg() if hasattr(os, "getloadavg") else None
    data = instances(a.n, a.seed)
    t0 = time.perf_counter()
    exact = [fo.focal_lengths(F, p1, p2) for F, p1, p2, _, _ in data]
    t_exact = time.perf_counter() - t0
    t0 = time.perf_counter()
    stepwise = [fo.focal_lengths_stepwise(F, p1, p2) for F, p1, p2, _, _ in data]
    t_stepwise = time.perf_counter() - t0
    same = sum(r == s for r, s in zip(exact, stepwise))
    del stepwise
    wrong = sum((r.f1_squared, r.f2_squared) != (k1, k2) for r, (_, _, _, k1, k2) in zip(exact, data)
                if r.degenerate is None)
    degenerate = sum(r.degenerate is not None for r in exact)
    floats = [(F.to_numpy(), p1, p2) for F, p1, p2, _, _ in data]
    t0 = time.perf_counter()
    fl = [cfl.focal_lengths(F, p1, p2) for F, p1, p2 in floats]
    t_float = time.perf_counter() - t0
    rel = np.array([abs(r["f1_squared"] - float(k1)) / float(k1) for r, (_, _, _, k1, _), e in zip(fl, data, exact)
                    if e.degenerate is None])
    generic = [x for x, r in zip(data, exact) if r.degenerate is None][:a.sympy]
    m = len(generic)
    t0 = time.perf_counter()
    agree = 0
    for F, p1, p2, k1, k2 in generic:
        s1, s2 = sympy_focal(F, p1, p2)
        agree += (s1, s2) == (sp.Rational(int(k1.p), int(k1.q)), sp.Rational(int(k2.p), int(k2.q)))
    t_sympy = (time.perf_counter() - t0) / m * a.n
    print(f"focal lengths from {a.n} fundamental matrices (seed {a.seed}); {degenerate} critical, "
          f"{wrong} exact answers different from the truth (must be 0)")
    if load is not None:
        print(f"  load average at start {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, at the end "
              + " ".join(f"{x:.2f}" for x in os.getloadavg()) + f" ({os.cpu_count()} cores)")
    print(f"  exact (flint)  {t_exact:8.3f} s   {1e6 * t_exact / a.n:8.1f} us per F   (closed form, focal_lengths)")
    print(f"  exact stepwise {t_stepwise:8.3f} s   {1e6 * t_stepwise / a.n:8.1f} us per F   (products and the (6.10) "
          f"re-check, focal_lengths_stepwise; {same} of {a.n} results identical)   ratio stepwise/exact = "
          f"{t_stepwise / t_exact:6.2f}x")
    print(f"  sympy          {t_sympy:8.3f} s   (measured on {m} non-critical F, extrapolated; {agree} agree with "
          f"the truth)   ratio sympy/exact = {t_sympy / t_exact:6.1f}x")
    print(f"  float (numpy)  {t_float:8.3f} s   ratio float/exact = {t_float / t_exact:6.2f}x; "
          f"float relative error of f1^2: median {np.median(rel):.1e}, max {rel.max():.1e}")
    print("near the critical configuration (principal rays meeting at eps = 0; true f1^2 = 160000):")
    print("      eps   exact f1^2        exact degenerate   float f1^2        float rel. error")
    for eps, ex, deg, fv in near_critical([fmpq(1, 10 ** k) for k in (1, 2, 3, 4, 6, 8, 10)] + [0], a.seed):
        err = abs(fv - 160000) / 160000 if np.isfinite(fv) else float("nan")
        print(f"  {float(eps):8.1e}   {str(ex):16s}  {str(deg):17s}  {fv:16.6g}  {err:10.2e}")


if __name__ == "__main__":
    main()
