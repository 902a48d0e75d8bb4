"""Benchmark (issue 24): the certified argmin of optimal two-view triangulation (seed 002 §2:4.3) for 10^3 and 10^4
correspondences, against OpenCV ``cv2.correctMatches`` and against the float64 Polynomial method of this package
(:mod:`exactchiral.estimation.triangulation_float`, no guarantee), all run in this process on the same data.

Certified: :func:`exactchiral.estimation.triangulation_batch.certified_argmin` (float64 interval filter with a
rigorous bound, exact fallback where the bound cannot decide); the exact path alone
(:func:`exactchiral.estimation.triangulation.optimal_correction` with ``rel_width=None``, argmin only) is timed on
a sample and scaled, and said so.  Data: a 640 x 480 pixel scene seen by two integer cameras (F exactly of rank 2
in float64), 1 px Gaussian noise; "mixed" adds 10% of correspondences within 2^-k px (k = 0..40) of an epipole.
Target: certified within 5x of OpenCV.  Times are the best of --reps runs.

    python benchmarks/triangulation.py [--sizes 1000 10000] [--seed 0] [--reps 3]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples"))

from triangulation_opencv_crosscheck import cameras, primitive_F, project, scene_points  # noqa: E402

from exactchiral.estimation import triangulation as tri  # noqa: E402
from exactchiral.estimation import triangulation_batch as tb  # noqa: E402
from exactchiral.estimation import triangulation_float as tfl  # noqa: E402
from exactchiral.numbers import to_rational  # noqa: E402
from exactchiral.optional import optional_module  # noqa: E402


def best_of(fn, reps):
    best, out = float("inf"), None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def data(rng, n, mixed):
    P1, P2 = cameras(rng)
    F = primitive_F(P1, P2)
    X = scene_points(rng, n)
    p1 = project(P1, X) + rng.normal(size=(n, 2))
    p2 = project(P2, X) + rng.normal(size=(n, 2))
    if mixed:
        e1 = F.nullspace()[0]
        e = np.array([float(e1[0] / e1[2]), float(e1[1] / e1[2])])
        k = rng.choice(n, size=n // 10, replace=False)
        p1[k] = e + rng.normal(size=(len(k), 2)) * (2.0 ** -rng.integers(0, 41, size=len(k)))[:, None]
    return F, p1, p2


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--exact-sample", type=int, default=100)
    a = ap.parse_args()
    cv2 = optional_module("cv2")
    print(f"OpenCV {cv2.__version__ if cv2 else 'not installed'}; numpy {np.__version__}; best of {a.reps}")
    for mixed in (False, True):
        for n in a.sizes:
            rng = np.random.default_rng([a.seed, n, int(mixed)])
            F, p1, p2 = data(rng, n, mixed)
            Ff = F.to_numpy()
            label = f"n = {n:6d} {'mixed (10% near an epipole)' if mixed else 'random'}"
            t_float, fc = best_of(lambda: tfl.optimal_correction(Ff, p1, p2), a.reps)
            t_cert, bc = best_of(lambda: tb.certified_argmin(F, p1, p2), a.reps)
            k = min(a.exact_sample, n)
            t0 = time.perf_counter()
            for i in range(k):
                tri.optimal_correction(F, [to_rational(float(v)) for v in p1[i]],
                                       [to_rational(float(v)) for v in p2[i]], rel_width=None)
            t_exact = (time.perf_counter() - t0) * n / k
            line = (f"{label}: certified {t_cert * 1e3:8.1f} ms ({bc.fallbacks} exact fallbacks), float "
                    f"{t_float * 1e3:7.1f} ms, exact only ~{t_exact * 1e3:8.0f} ms (sampled {k}, scaled)")
            if cv2 is not None:
                try:
                    t_cv, (c1, c2) = best_of(lambda: tfl.opencv_correct_matches(Ff, p1, p2), a.reps)
                    cv_cost = tfl.correction_cost(p1, p2, c1, c2)
                    above = int(np.sum(cv_cost > bc.cost_hi * (1 + 1e-9)))
                    line += (f", OpenCV {t_cv * 1e3:8.1f} ms | certified/OpenCV {t_cert / t_cv:5.2f}, "
                             f"float/OpenCV {t_float / t_cv:5.2f}; OpenCV above the certified bound: {above}")
                except Exception as exc:  # OpenCV refuses some degenerate sextics (see the cross-check)
                    line += f", OpenCV raised {type(exc).__name__} on this batch"
            inside = int(np.sum((fc.cost >= bc.cost_lo * (1 - 1e-9)) & (fc.cost <= bc.cost_hi * (1 + 1e-9))))
            print(line + f"; float cost within the certified interval (1e-9): {inside}/{n}")


if __name__ == "__main__":
    main()
