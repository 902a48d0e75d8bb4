"""Benchmark (issue 4): batch membership in D_A for 10^5 float64 points and 10 cameras.

Peers, run in this process on the same data: plain numpy float64 signs of N^T q (no guarantee), and
exactchiral.chirality.membership.members (exact: float filter with a rigorous error bound, exact fallback).
A pure exact evaluation (flint, every sign exact) is timed on a sample and scaled, and said so.
Prints times, ratios and the fallback rate on random points and on near-boundary points.

    python benchmarks/membership.py [--n 100000] [--m 10] [--seed 0]
"""

import argparse
import time

import numpy as np

from exactchiral import generate as gen
from exactchiral.chirality.membership import _float_matrix, _form_matrix, exact_form_signs, members


def best_of(fn, reps=5):
    best = float("inf")
    out = None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def numpy_signs(Q, Nf):
    V = Q @ Nf
    return np.all(V >= 0, axis=1) | np.all(V <= 0, axis=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--m", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    src = gen.RandomSource(a.seed)
    arr, x = gen.facing(src, gen.arrangement(src, m=a.m, height=6), height=3)
    Nq = _form_matrix(arr)
    Nf = _float_matrix(Nq)
    rng = np.random.default_rng(a.seed)
    xf = np.array([float(v) for v in x])
    random_pts = xf + rng.normal(scale=5.0, size=(a.n, 4))
    # near-boundary: points on a principal plane or on L_inf (in float) plus 2^-k perturbations, k = 30..60
    base = rng.normal(scale=5.0, size=(a.n, 4))
    which = rng.integers(0, Nf.shape[1], size=a.n)
    normals = Nf[:, which].T
    base -= (np.sum(base * normals, axis=1) / np.sum(normals * normals, axis=1))[:, None] * normals
    near = base + rng.normal(size=(a.n, 4)) * 2.0 ** -rng.integers(30, 61, size=(a.n, 1))
    print(f"m = {a.m} cameras, n = {a.n} points, seed {a.seed}")
    for name, Q in (("random", random_pts), ("near-boundary", near)):
        t_np, ins_np = best_of(lambda: numpy_signs(Q, Nf))
        t_ex, batch = best_of(lambda: members(Q, arr))
        k = min(2000, a.n)
        t0 = time.perf_counter()
        for row in Q[:k]:
            exact_form_signs(row, Nq)
        t_pure = (time.perf_counter() - t0) * a.n / k
        disagree = int(np.sum(ins_np != batch.inside))
        print(f"  {name:>13}: numpy float {t_np * 1e3:8.2f} ms | exactchiral exact {t_ex * 1e3:8.2f} ms "
              f"(ratio {t_ex / t_np:5.2f}x, fallback {batch.fallback_rate:.4%} of points, "
              f"{batch.fallback_entries} signs) | pure exact ~{t_pure * 1e3:9.1f} ms (scaled from {k}) | "
              f"float answers wrong: {disagree}")


if __name__ == "__main__":
    main()
