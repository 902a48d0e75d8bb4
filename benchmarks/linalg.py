"""Exact linear algebra over Q: exactchiral (python-flint) vs sympy Matrix vs plain Fraction code.

Run by hand::

    python benchmarks/linalg.py [--seed S] [--budget SECONDS] [--quick]

Operations: det, rank, nullspace, solve on random rational 4x4 and 12x12 matrices; rank and nullspace on random
4x1000 ones.  Every entry is p/q with a random 10-digit numerator p (of random sign) and a random 10-digit
denominator q.  A random square matrix has full rank, so its kernel is {0}; nullspace is therefore also timed on
square matrices whose last two rows are rational combinations (10-digit coefficients) of the first two (rank
n - 2), where the kernel basis is the real work.  solve uses a random 10-digit right-hand side.

Each implementation's answers are cross-checked (det equal, rank equal, the same rref nullspace basis, the same
solution) before anything is timed, and "agree" is printed.  Times are the median per call over repeated runs;
an implementation is repeated until ``--budget`` seconds (default 0.5) are spent, at least once and at most 1000
times, so slow peers (sympy on the large cases) are timed on few repetitions: the repetition count is printed.
Matrices are built before timing, so conversions are not timed.  Target (issue 2): exactchiral at least 50x
faster than sympy on every operation.
"""

from __future__ import annotations

import argparse
import platform
import random
import statistics
import sys
import time
from fractions import Fraction

import flint
import sympy

from exactchiral.numbers import Matrix, Vector

TARGET = 50.0


# ---------------------------------------------------------------------------------------------------------------
# the plain Fraction baseline: textbook Gauss-Jordan elimination, written here from scratch
# ---------------------------------------------------------------------------------------------------------------

def frac_rref(rows):
    """(R, pivots) of a list of lists of Fractions (Gauss-Jordan, first nonzero pivot)."""
    R = [list(r) for r in rows]
    n = len(R)
    m = len(R[0]) if R else 0
    pivots = []
    i = 0
    for j in range(m):
        if i == n:
            break
        k = next((k for k in range(i, n) if R[k][j] != 0), None)
        if k is None:
            continue
        R[i], R[k] = R[k], R[i]
        piv = R[i][j]
        R[i] = [x / piv for x in R[i]]
        ri = R[i]
        for k in range(n):
            if k != i and R[k][j] != 0:
                f = R[k][j]
                R[k] = [a - f * b for a, b in zip(R[k], ri)]
        pivots.append(j)
        i += 1
    return R, pivots


def frac_det(rows):
    """Determinant by Gaussian elimination with Fractions."""
    R = [list(r) for r in rows]
    n = len(R)
    det = Fraction(1)
    for j in range(n):
        k = next((k for k in range(j, n) if R[k][j] != 0), None)
        if k is None:
            return Fraction(0)
        if k != j:
            R[j], R[k] = R[k], R[j]
            det = -det
        piv = R[j][j]
        det *= piv
        for k in range(j + 1, n):
            if R[k][j] != 0:
                f = R[k][j] / piv
                R[k] = [a - f * b for a, b in zip(R[k], R[j])]
    return det


def frac_rank(rows):
    """Rank by forward elimination only (no back substitution)."""
    R = [list(r) for r in rows]
    n = len(R)
    m = len(R[0]) if R else 0
    i = 0
    for j in range(m):
        if i == n:
            break
        k = next((k for k in range(i, n) if R[k][j] != 0), None)
        if k is None:
            continue
        R[i], R[k] = R[k], R[i]
        piv = R[i][j]
        for k in range(i + 1, n):
            if R[k][j] != 0:
                f = R[k][j] / piv
                R[k] = [a - f * b for a, b in zip(R[k], R[i])]
        i += 1
    return i


def frac_nullspace(rows):
    """The rref kernel basis: one vector per free column, with entry 1 there."""
    m = len(rows[0])
    R, pivots = frac_rref(rows)
    free = [j for j in range(m) if j not in set(pivots)]
    basis = []
    for f in free:
        v = [Fraction(0)] * m
        v[f] = Fraction(1)
        for i, p in enumerate(pivots):
            v[p] = -R[i][f]
        basis.append(v)
    return basis


def frac_solve(rows, b):
    """The solution of a square invertible system via Gauss-Jordan on [A | b]."""
    R, pivots = frac_rref([list(r) + [bi] for r, bi in zip(rows, b)])
    if len(pivots) != len(rows) or pivots[-1] == len(rows):
        raise ValueError("singular or inconsistent")
    return [r[-1] for r in R]


# ---------------------------------------------------------------------------------------------------------------
# data
# ---------------------------------------------------------------------------------------------------------------

def ten_digit(rng: random.Random) -> Fraction:
    p = rng.randint(10 ** 9, 10 ** 10 - 1) * rng.choice((1, -1))
    q = rng.randint(10 ** 9, 10 ** 10 - 1)
    return Fraction(p, q)


def random_rows(rng, n, m):
    return [[ten_digit(rng) for _ in range(m)] for _ in range(n)]


def deficient_rows(rng, n):
    """n x n, rank n - 2: the last two rows are combinations (10-digit rational coefficients) of the first two."""
    rows = random_rows(rng, n - 2, n)
    for _ in range(2):
        a, b = ten_digit(rng), ten_digit(rng)
        rows.append([a * x + b * y for x, y in zip(rows[0], rows[1])])
    return rows


# ---------------------------------------------------------------------------------------------------------------
# timing
# ---------------------------------------------------------------------------------------------------------------

def timed(fn, budget: float, max_reps: int = 1000):
    """(median seconds per call, repetitions)."""
    times = []
    start = time.perf_counter()
    while len(times) < max_reps:
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
        if time.perf_counter() - start >= budget:
            break
    return statistics.median(times), len(times)


def fmt(t: float) -> str:
    if t < 1e-3:
        return f"{t * 1e6:8.1f} us"
    if t < 1:
        return f"{t * 1e3:8.2f} ms"
    return f"{t:8.2f} s "


def frac_to_sympy(rows):
    return sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in r] for r in rows])


def sym_vector_to_fractions(v):
    return [Fraction(int(x.p), int(x.q)) for x in v]


def cases(rng):
    """(name, {impl: thunk}, check) for every benchmarked operation."""
    out = []
    for n in (4, 12):
        rows = random_rows(rng, n, n)
        X, S = Matrix(rows), frac_to_sympy(rows)
        out.append((f"det {n}x{n}", {"exactchiral": X.det, "sympy": S.det, "fractions": lambda r=rows: frac_det(r)},
                    lambda res: Fraction(int(res["exactchiral"].p), int(res["exactchiral"].q))
                    == res["fractions"] == Fraction(int(res["sympy"].p), int(res["sympy"].q))))
        out.append((f"rank {n}x{n}", {"exactchiral": X.rank, "sympy": S.rank,
                                      "fractions": lambda r=rows: frac_rank(r)},
                    lambda res, n=n: res["exactchiral"] == res["sympy"] == res["fractions"] == n))
        out.append((f"nullspace {n}x{n} (full rank)", {"exactchiral": X.nullspace, "sympy": S.nullspace,
                                                       "fractions": lambda r=rows: frac_nullspace(r)}, _same_kernel))
        drows = deficient_rows(rng, n)
        DX, DS = Matrix(drows), frac_to_sympy(drows)
        out.append((f"nullspace {n}x{n} (rank {n - 2})",
                    {"exactchiral": DX.nullspace, "sympy": DS.nullspace,
                     "fractions": lambda r=drows: frac_nullspace(r)}, _same_kernel))
        b = [ten_digit(rng) for _ in range(n)]
        bX, bS = Vector(b), frac_to_sympy([[x] for x in b])
        out.append((f"solve {n}x{n}", {"exactchiral": lambda X=X, bX=bX: X.solve(bX),
                                       "sympy": lambda S=S, bS=bS: S.solve(bS),
                                       "fractions": lambda r=rows, b=b: frac_solve(r, b)},
                    lambda res: res["exactchiral"].to_fractions() == res["fractions"]
                    == sym_vector_to_fractions(res["sympy"])))
    rows = random_rows(rng, 4, 1000)
    X, S = Matrix(rows), frac_to_sympy(rows)
    out.append(("rank 4x1000", {"exactchiral": X.rank, "sympy": S.rank, "fractions": lambda r=rows: frac_rank(r)},
                lambda res: res["exactchiral"] == res["sympy"] == res["fractions"] == 4))
    out.append(("nullspace 4x1000", {"exactchiral": X.nullspace, "sympy": S.nullspace,
                                     "fractions": lambda r=rows: frac_nullspace(r)}, _same_kernel))
    return out


def _same_kernel(res) -> bool:
    """All three return the rref kernel basis (one vector per free column, 1 there): compare them exactly."""
    xs = [v.to_fractions() for v in res["exactchiral"]]
    ss = [sym_vector_to_fractions(v) for v in res["sympy"]]
    return xs == ss == res["fractions"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--budget", type=float, default=0.5, help="seconds spent timing each implementation per case")
    ap.add_argument("--quick", action="store_true", help="skip the 4x1000 cases")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    print(f"exact linear algebra over Q, entries p/q with 10-digit p and q (seed {args.seed})")
    print(f"python {platform.python_version()}, python-flint {flint.__version__}, sympy {sympy.__version__} "
          f"(ground types {sympy.external.gmpy.GROUND_TYPES})")
    print(f"median time per call; each implementation repeated until {args.budget}s are spent (at least once, at "
          "most 1000 times): 'reps' shows how often, so slow sympy cases rest on few repetitions")
    print()
    head = (f"{'case':<28} {'exactchiral':>11} {'reps':>5} {'sympy':>11} {'reps':>5} {'fractions':>11} {'reps':>5}"
            f" {'sympy/xc':>9} {'frac/xc':>8}  check")
    print(head)
    print("-" * len(head))
    misses = []
    for name, impls, check in cases(rng):
        if args.quick and "1000" in name:
            continue
        res = {k: f() for k, f in impls.items()}
        agree = check(res)
        t = {}
        for k, f in impls.items():
            t[k] = timed(f, args.budget)
        xc = t["exactchiral"][0]
        rs, rf = t["sympy"][0] / xc, t["fractions"][0] / xc
        if rs < TARGET:
            misses.append(name)
        print(f"{name:<28} {fmt(xc):>11} {t['exactchiral'][1]:>5} {fmt(t['sympy'][0]):>11} {t['sympy'][1]:>5} "
              f"{fmt(t['fractions'][0]):>11} {t['fractions'][1]:>5} {rs:>8.0f}x {rf:>7.0f}x  "
              f"{'agree' if agree else 'DISAGREE'}", flush=True)
        if not agree:
            print("  the implementations disagree on this case: this is a bug", file=sys.stderr)
            return 1
    print()
    if misses:
        print(f"target ({TARGET:.0f}x faster than sympy) missed on: " + ", ".join(misses))
    else:
        print(f"target ({TARGET:.0f}x faster than sympy) met on every case")
    return 0


if __name__ == "__main__":
    sys.exit(main())
