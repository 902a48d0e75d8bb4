"""Benchmark: six-point and four-line invariants (seed 002 Part III) of N random configurations, exact
(python-flint) vs sympy vs numpy float, and the float answers' error near degenerate configurations.

    python benchmarks/invariants.py [--n 10000] [--sympy-n 300] [--seed 0]

Per configuration:

* six points: the sixth point's frame coordinates and the 15 pencil cross ratios
  (exact: :mod:`exactchiral.invariants.six_points`; sympy: the same recipe with sympy.Matrix on Rationals —
  ``solve`` for the frame, ``det`` for the 15 brackets; float: :mod:`exactchiral.invariants.floating`);
* four lines: the vector (3.7) normalised and the quadratic of the transversal invariants (corrected (3.13))
  (exact: :mod:`exactchiral.invariants.four_lines`, :mod:`.transversals`; sympy: sympy determinants; float:
  numpy determinants).

Sympy runs on the first ``--sympy-n`` configurations (it is slow); its per-configuration time is compared with
the exact per-configuration time over the same configurations.  The error study moves a configuration towards
a degenerate one by eps = 10^-k exactly (rational) and compares the float answer with the exact answer of the
same rational input: for six points, x_5 approaches the plane of x_1, x_2, x_3 (the frame degenerates); for four
lines, line 3 approaches the plane of lines 1 and 2 (I -> 0, ERRATA E91's first case).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from itertools import combinations
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402
import sympy  # noqa: E402
from flint import fmpq  # noqa: E402

from exactchiral.invariants import floating as fl  # noqa: E402
from exactchiral.invariants import four_lines as fourl  # noqa: E402
from exactchiral.invariants import six_points as sp  # noqa: E402
from exactchiral.invariants.transversals import invariant_quadratic  # noqa: E402
from exactchiral.numbers import Matrix, Vector  # noqa: E402


def rand_points(rng, n, h=20):
    return [Vector([rng.randint(-h, h) for _ in range(4)]) for _ in range(n)]


def configurations(rng, N):
    """N six-point configurations whose first five points form a frame (the rare others are redrawn) and N
    four-line configurations (as drawn)."""
    six = []
    while len(six) < N:
        c = rand_points(rng, 6)
        if sp.frame_failure(c) is None:
            six.append(c)
    lines = [[tuple(rand_points(rng, 2)) for _ in range(4)] for _ in range(N)]
    return six, lines


# --- the three implementations --------------------------------------------------------------------------------

def exact_six(pts):
    return sp.frame_coordinates(pts), sp.pencil_cross_ratios(pts)


def exact_four(ls):
    """(3.7) normalised and the coefficients of the transversal invariants' quadratic (the same work as
    :func:`sympy_four`; the roots and isolating intervals are timed separately)."""
    I = fourl.normalised(fourl.invariant_vector(ls))
    return I, ((I[1], -(I[0] + I[1] - I[2]), I[0]) if I is not None else None)


def exact_four_roots(ls):
    """The same plus the roots of the quadratic (exact, a + b sqrt(D)) and their isolating intervals."""
    I = fourl.normalised(fourl.invariant_vector(ls))
    return I, (invariant_quadratic(I) if I is not None else None)


def _sq(v):
    return [sympy.Integer(int(x)) for x in v]


def sympy_six(pts):
    X = [_sq(p) for p in pts]
    B = sympy.Matrix([X[0], X[1], X[2], X[3]]).T
    lam = B.solve(sympy.Matrix(X[4]))
    Bn = B * sympy.diag(*lam)
    y = Bn.solve(sympy.Matrix(X[5]))
    k = next(i for i in range(4) if y[i] != 0)
    y = [c / y[k] for c in y]
    out = {}
    for i, j in combinations(range(6), 2):
        ks = [m for m in range(6) if m not in (i, j)]
        b = lambda p, q: sympy.Matrix([X[i], X[j], X[p], X[q]]).det()  # noqa: E731
        den = b(ks[0], ks[2]) * b(ks[1], ks[3])
        out[(i, j)] = None if den == 0 else b(ks[0], ks[1]) * b(ks[2], ks[3]) / den
    return y, out


def sympy_four(ls):
    L = [(_sq(a), _sq(b)) for a, b in ls]
    t = {(i, j): sympy.Matrix([L[i][0], L[i][1], L[j][0], L[j][1]]).det() for i, j in combinations(range(4), 2)}
    I = [t[0, 1] * t[2, 3], t[0, 2] * t[1, 3], t[0, 3] * t[1, 2]]
    k = next((i for i in range(3) if I[i] != 0), None)
    if k is None:
        return None, None
    I = [c / I[k] for c in I]
    return I, (I[1], -(I[0] + I[1] - I[2]), I[0])


def float_six(X):
    return fl.frame_coordinates(X), fl.pencil_cross_ratios(X)


def float_four(L):
    I = fl.invariant_vector(L)
    I = I / I[np.argmax(np.abs(I) > 0)]
    return I, (I[1], -(I[0] + I[1] - I[2]), I[0])


def run(fn, items):
    """CPU seconds (process time: the machine may be shared; every implementation runs in this process)."""
    t = time.process_time()
    for it in items:
        fn(it)
    return time.process_time() - t


def _agree_six(ex, sy):
    y, crs = ex
    ys, cs = sy
    ok = [fmpq(int(c.p), int(c.q)) for c in ys] == list(y)
    keys = list(combinations(range(6), 2))
    for key, (k2, v) in zip(keys, crs.items()):
        s = cs[key]
        ok = ok and ((v is None and s is None) or (s is not None and v == fmpq(int(s.p), int(s.q))))
    return ok


def _agree_four(ex, sy):
    I, q = ex
    Is, qs = sy
    if I is None or Is is None:
        return I is None and Is is None
    conv = lambda v: [fmpq(int(sympy.Rational(c).p), int(sympy.Rational(c).q)) for c in v]  # noqa: E731
    return list(I) == conv(Is) and list(q) == conv(qs)


# --- the error study ----------------------------------------------------------------------------------------------

#: an integer collineation applied to the near-degenerate configurations, so that the small brackets arise by
#: cancellation of O(1) terms, as they do in data
H_MIX = Matrix([[3, -1, 2, 5], [1, 4, -2, 1], [-2, 1, 3, 2], [1, 2, 1, -3]])


def near_degenerate_six(k):
    """x_5 = x_1 + x_2 + x_3 + eps e_4 with eps = 10^-k (the frame degenerates as eps -> 0), moved by H_MIX."""
    eps = fmpq(1, 10 ** k)
    base = [Vector([1, 2, 0, 1]), Vector([0, 1, 3, 1]), Vector([2, -1, 1, 1]), Vector([1, 1, 1, 3])]
    x5 = base[0] + base[1] + base[2] + Vector([0, 0, 0, 1]) * eps
    return [H_MIX @ p for p in base + [x5, Vector([3, 1, 2, 5])]]


def near_degenerate_lines(k):
    """Lines 1, 2 in the plane t = 0 (meeting); line 3 = ((1,1,0,0), (0,1,1,eps)) tends to that plane (I -> 0:
    three coplanar lines); moved by H_MIX."""
    eps = fmpq(1, 10 ** k)
    ls = [(Vector([1, 0, 0, 0]), Vector([0, 1, 0, 0])), (Vector([1, 1, 1, 0]), Vector([0, 2, 1, 0])),
          (Vector([1, 1, 0, 0]), Vector([0, 1, 1, 0]) + Vector([0, 0, 0, 1]) * eps),
          (Vector([1, 2, 3, 4]), Vector([2, -1, 0, 5]))]
    return [(H_MIX @ a, H_MIX @ b) for a, b in ls]


def error_study():
    print("\nfloat error near degenerate configurations (float of the same rational input vs exact):")
    print("  eps      six points: rel. error of frame coords   four lines: d(I_float, I_exact) (3.17), "
          "|I_float|/scale, |I_1 float|/|I|  (I_1 = 0 exactly)")
    for k in (1, 2, 4, 6, 8, 10, 12, 14):
        pts = near_degenerate_six(k)
        ye = sp.frame_coordinates(pts).to_numpy()
        with np.errstate(all="ignore"):
            yf = fl.frame_coordinates([p.to_numpy() for p in pts])
        e6 = float(np.max(np.abs(yf - ye)) / np.max(np.abs(ye)))
        ls = near_degenerate_lines(k)
        Ie = fourl.invariant_vector(ls).to_numpy()
        Lf = [[p.to_numpy() for p in l] for l in ls]
        If = fl.invariant_vector(Lf)
        d = fl.distance_317(If, Ie) if np.linalg.norm(If) > 0 else float("nan")
        scale = np.prod([np.linalg.norm(l[0]) * np.linalg.norm(l[1]) for l in Lf]) ** 2
        print(f"  1e-{k:<5d} {e6:10.2e}                                 {d:10.2e}   {np.linalg.norm(If) / scale:10.2e}"
              f"   {abs(If[0]) / np.linalg.norm(If):10.2e}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=10000)
    ap.add_argument("--sympy-n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    six, lines = configurations(rng, args.n)
    six_np = [np.array([p.to_numpy() for p in c]) for c in six]
    lines_np = [np.array([[p.to_numpy() for p in l] for l in c]) for c in lines]
    ns = min(args.sympy_n, args.n)
    print(f"{args.n} configurations (integer entries in [-20, 20]); sympy on the first {ns}")
    for name, ex, sy, fo, items, items_np in (("six points", exact_six, sympy_six, float_six, six, six_np),
                                                ("four lines", exact_four, sympy_four, float_four, lines, lines_np)):
        t_ex = run(ex, items)
        t_fl = run(fo, items_np)
        t_ex_s = run(ex, items[:ns])
        t_sy = run(sy, items[:ns])
        print(f"\n{name} (CPU seconds): exact {t_ex:.2f} s ({1e6 * t_ex / len(items):.0f} us/config), float {t_fl:.2f} s "
              f"({1e6 * t_fl / len(items):.0f} us/config); exact/float = {t_ex / t_fl:.1f}x")
        print(f"  on {ns} configs: exact {1e3 * t_ex_s / ns:.2f} ms/config, sympy {1e3 * t_sy / ns:.2f} ms/config: "
              f"sympy/exact = {t_sy / t_ex_s:.0f}x")
        if name == "six points":
            agree = sum(_agree_six(exact_six(c), sympy_six(c)) for c in items[:min(ns, 50)])
            print(f"  exact == sympy on {agree}/{min(ns, 50)} configurations")
        else:
            agree = sum(_agree_four(exact_four(c), sympy_four(c)) for c in items[:min(ns, 50)])
            t_roots = run(exact_four_roots, items)
            print(f"  exact == sympy on {agree}/{min(ns, 50)} configurations; with the exact roots and isolating "
                  f"intervals: {1e6 * t_roots / len(items):.0f} us/config")
    error_study()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
