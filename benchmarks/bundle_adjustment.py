"""Benchmark: the sparse method of seed 002 §2:1.4 against the dense normal equations, and scipy's least_squares
with and without the sparse Jacobian pattern.

1. One LM step (lambda = 10^-3) for 3 cameras and n points: the block solution (2.6)-(2.10)
   (:func:`exactchiral.estimation.bundle_adjustment_float.block_solve`: reduced 24 x 24 system, point blocks
   3 x 3) against numpy's dense solve of the (24 + 3 n)-square system (2.3), same blocks, same answer (checked);
   times for doubling n: the text says the block method is "linear in the number of points", the dense one is
   cubic.
2. The projective bundle adjustment of §2:1.5 by ``scipy.optimize.least_squares`` (trf, finite differences) with
   the sparse pattern (grouped differences, sparse trust-region solver) against the same call without the pattern
   (dense Jacobian), on the same data: time and final cost.

    python benchmarks/bundle_adjustment.py [--points 100 200 400 800 1600] [--lsq-points 40 80 160] [--reps 3]
"""

import argparse
import time

import numpy as np

from exactchiral.claims.hartley_mundy.part2_1 import _float_scene
from exactchiral.estimation import bundle_adjustment_float as bf
from exactchiral.optional import require


def best_of(fn, reps):
    best, out = float("inf"), None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def step_benchmark(sizes, reps):
    print("one LM step, 3 cameras (P_0 fixed), lambda = 1e-3")
    print(f"{'points':>7s} {'unknowns':>9s} {'block s':>10s} {'dense s':>10s} {'dense/block':>12s} {'max |diff|':>11s}")
    prev = None
    for n in sizes:
        cams, X, cam, pt, uv, _ = _float_scene({"m": 3, "n": n, "seed": n})
        lay = bf.layout(3, n)
        B = bf.normal_blocks(cams, X, cam, pt, uv, lay, 1e-3)
        tb, a = best_of(lambda: bf.block_solve(B), reps)
        td, d = best_of(lambda: bf.dense_solve(B), reps)
        diff = max(np.max(np.abs(a[0] - d[0])) / np.max(np.abs(d[0])), np.max(np.abs(a[1] - d[1])) / np.max(np.abs(d[1])))
        growth = "" if prev is None else f"   (x{tb / prev[0]:.1f} block, x{td / prev[1]:.1f} dense)"
        print(f"{n:7d} {lay.n_params:9d} {tb:10.4f} {td:10.4f} {td / tb:12.1f} {diff:11.1e}{growth}")
        prev = (tb, td)


def lsq_benchmark(sizes, reps):
    optimize = require("scipy.optimize")
    print("\nprojective bundle adjustment (§2:1.5), scipy least_squares trf, 3 cameras")
    print(f"{'points':>7s} {'sparse s':>9s} {'dense s':>9s} {'ratio':>6s} {'cost sparse':>12s} {'cost dense':>11s} "
          f"{'expected':>9s}")
    for n in sizes:
        cams, X, cam, pt, uv, rng = _float_scene({"m": 3, "n": n, "seed": n})
        c0 = cams.copy()
        c0[1:] *= 1 + rng.normal(0, 1e-4, c0[1:].shape)
        x0 = X * (1 + rng.normal(0, 1e-3, X.shape))
        ts, rs = best_of(lambda: bf.projective_bundle_adjustment(c0, x0, cam, pt, uv), reps)
        lay = bf.layout(3, n)
        p0 = bf.pack(c0, x0, lay)

        def dense():
            f = lambda p: bf.residuals(*bf.unpack(p, c0, lay), cam, pt, uv)  # noqa: E731
            return optimize.least_squares(f, p0, jac="2-point", method="trf", x_scale="jac")
        td, rd = best_of(dense, reps)
        print(f"{n:7d} {ts:9.3f} {td:9.3f} {td / ts:6.1f} {rs.cost:12.4g} {float(np.sum(rd.fun ** 2)):11.4g} "
              f"{bf.expected_cost(3, n, 1.0):9.4g}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, nargs="+", default=[100, 200, 400, 800, 1600])
    ap.add_argument("--lsq-points", type=int, nargs="+", default=[40, 80, 160])
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    step_benchmark(a.points, a.reps)
    lsq_benchmark(a.lsq_points, a.reps)


if __name__ == "__main__":
    main()
