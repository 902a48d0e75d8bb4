"""Benchmark (issues 4 and 21): batch membership in D_A and the exact sign predicates, 10^5 float64 points and
10 cameras.

Peers, run in this process on the same data:

* **numpy float64** — the plain float answer with no guarantee, written as fast as numpy allows: V = N^T Q^T as
  one (m+1) x n product, then ``(V.min(0) >= 0) | (V.max(0) <= 0)`` (for the sign matrix: ``np.sign(V)``);
* **exactchiral** — :func:`exactchiral.chirality.membership.members` and
  :func:`exactchiral.predicates.form_signs` (exact: float filter, error-free transformations, exact rationals);
* **pure exact** — every sign over Q with python-flint integer matrices (each double read as mantissa * 2^e):
  the reference, recomputed for *every* point; any disagreement of exactchiral with it is printed as a wrong
  answer (the target is zero).

Three point sets: ``random`` (Gaussian around a point of D_A), ``near planes`` (points on a principal plane or on
the plane at infinity, in float, plus 2^-k perturbations, k = 30..60: near *a* plane, the other signs random),
``near D_A`` (points on the boundary of D_A itself — on one facet, every other form positive — plus 2^-k
perturbations: membership there depends on the tiny sign).  Targets of issue 21: membership on random points
within 2x of numpy float64, near the boundary within 5x, zero wrong answers.

Times are the best CPU (process) time of ``--reps`` runs.  OpenBLAS runs single-threaded here (``OPENBLAS_NUM_THREADS=1`` unless set): on a shared 2-core machine its
worker threads make a 4 x n product take 1 ms or 100 ms at random, for both peers alike.

    python benchmarks/membership.py [--n 100000] [--m 10] [--seed 0] [--reps 7]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from math import lcm  # noqa: E402

import numpy as np  # noqa: E402
from flint import fmpz_mat  # noqa: E402

from exactchiral import generate as gen  # noqa: E402
from exactchiral import predicates as pr  # noqa: E402
from exactchiral.chirality.membership import _form_matrix, members  # noqa: E402


def best_of(fn, reps):
    """The best CPU time of ``reps`` runs (process time: on a shared machine wall-clock time mostly measures the
    other processes; everything here is single-threaded) and the last result."""
    best, out = float("inf"), None
    for _ in range(reps):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def numpy_inside(Qt, Nf):
    V = Nf @ Qt
    return (V.min(axis=0) >= 0) | (V.max(axis=0) <= 0)


def numpy_signs(Qt, Nf):
    return np.sign(Nf @ Qt).astype(np.int8)


def exact_signs_all(Q, Nq) -> np.ndarray:
    """Reference: every sign over Q (flint integer products; shares no code with exactchiral.predicates)."""
    cols = []
    for col in Nq:
        d = 1
        for x in col:
            d = lcm(d, int(x.q))
        cols.append([int(x.p) * (d // int(x.q)) for x in col])
    N = fmpz_mat([[cols[j][i] for j in range(len(cols))] for i in range(4)])
    mant, expo = np.frexp(Q)
    M = (mant * 2.0 ** 53).astype(np.int64)
    E = expo.astype(np.int64) - 53
    E = np.where(M == 0, E.max(axis=1, keepdims=True), E)
    shift = E - E.min(axis=1, keepdims=True)
    out = np.empty((len(Q), len(Nq)), dtype=np.int8)
    for lo in range(0, len(Q), 20000):
        rows = [[int(m) << int(sh) for m, sh in zip(mr, sr)]
                for mr, sr in zip(M[lo:lo + 20000].tolist(), shift[lo:lo + 20000].tolist())]
        vals = (fmpz_mat(rows) * N).entries()
        out[lo:lo + 20000] = np.array([(v > 0) - (v < 0) for v in vals], dtype=np.int8).reshape(len(rows), -1)
    return out


def point_sets(arr, x, Nf, n, rng):
    xf = np.array([float(v) for v in x])
    random_pts = xf + rng.normal(scale=5.0, size=(n, 4))
    # near planes: on a principal plane or L_inf (in float) plus 2^-k perturbations
    base = rng.normal(scale=5.0, size=(n, 4))
    which = rng.integers(0, Nf.shape[1], size=n)
    normals = Nf[:, which].T
    base -= (np.sum(base * normals, axis=1) / np.sum(normals * normals, axis=1))[:, None] * normals
    near_planes = base + rng.normal(size=(n, 4)) * 2.0 ** -rng.integers(30, 61, size=(n, 1))
    # near D_A: from the interior point x along a random direction to the first facet, plus 2^-k perturbations
    xs = xf * np.sign(xf[3])
    d = rng.normal(size=(n, 4))
    vx, vd = xs @ Nf, d @ Nf                                    # vx > 0: x is inside
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(vd < 0, -vx / vd, np.inf).min(axis=1)
    s = np.where(np.isfinite(s), s, 1.0)
    boundary = xs + s[:, None] * d
    near_domain = boundary + rng.normal(size=(n, 4)) * 2.0 ** -rng.integers(30, 61, size=(n, 1))
    return {"random": random_pts, "near planes": near_planes, "near D_A": near_domain}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--m", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reps", type=int, default=7)
    a = ap.parse_args()
    src = gen.RandomSource(a.seed)
    arr, x = gen.facing(src, gen.arrangement(src, m=a.m, height=6), height=3)
    Nq = _form_matrix(arr)
    F = pr.prepare_forms(Nq)
    Nf = F.approx                                              # (m+1) x 4, scaled forms
    rng = np.random.default_rng(a.seed)
    print(f"m = {a.m} cameras, n = {a.n} points, seed {a.seed}, best of {a.reps}; "
          f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}")
    for name, Q in point_sets(arr, x, Nf.T, a.n, rng).items():
        Qt = np.ascontiguousarray(Q.T)
        t_np, ins_np = best_of(lambda: numpy_inside(Qt, Nf), a.reps)
        t_ex, batch = best_of(lambda: members(Q, arr), a.reps)
        t_nps, sg_np = best_of(lambda: numpy_signs(Qt, Nf), a.reps)
        stats = pr.SignStats()
        t_exs, sg = best_of(lambda: pr.form_signs(Q, F), a.reps)
        pr.form_signs(Q, F, stats=stats)
        t0 = time.process_time()
        ref = exact_signs_all(Q, Nq)
        t_pure = time.process_time() - t0
        ref_inside = np.all(ref >= 0, axis=1) | np.all(ref <= 0, axis=1)
        print(f"  {name:>11}: membership: numpy {t_np * 1e3:7.2f} ms | exactchiral {t_ex * 1e3:7.2f} ms "
              f"(ratio {t_ex / t_np:5.2f}x; {batch.fallback_rate:.3%} of points past the filter, "
              f"{batch.fallback_entries} signs: {batch.stages}) | wrong: exactchiral "
              f"{int(np.sum(batch.inside != ref_inside))}, numpy {int(np.sum(ins_np != ref_inside))}")
        print(f"  {'':>11}  all signs:  numpy {t_nps * 1e3:7.2f} ms | exactchiral {t_exs * 1e3:7.2f} ms "
              f"(ratio {t_exs / t_nps:5.2f}x; {stats.as_dict()}) | pure exact {t_pure * 1e3:8.1f} ms "
              f"(ratio {t_pure / t_nps:6.0f}x) | wrong signs: exactchiral {int(np.sum(sg != ref))}, "
              f"numpy {int(np.sum(sg_np.T != ref))}")


if __name__ == "__main__":
    main()
