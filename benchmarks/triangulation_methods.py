"""Benchmark: the relative run times of the seven triangulation methods, seed 002 §2:4.7's table
(Poly 28, Linear-Eigen 6, Iterative-Eigen 10, Mid-point 4, Poly-Abs 60, Linear-LS 4, Iterative-LS 6; "relative
speeds" in the heading, but the numbers behave as run times: Poly-Abs, with its degree-8 solve, is the largest),
measured here on Configuration 1 data (near points, 2 pixels of noise, Euclidean frame), all methods in this
process on the same correspondences.  Two ways of running them:

* batched: the float64 methods of :mod:`exactchiral.estimation.triangulation_methods_float` on all n points at
  once (numpy), time per point;
* one at a time: the same functions called once per correspondence (closer to the report's per-point code, but
  dominated by Python call overhead).

Times are scaled so that Linear-LS = 4 (the table's value), printed beside the table's, with the rank order of
both; also points per second (the report: "all these algorithms will process several thousands of points per
second"), and OpenCV's ``cv2.triangulatePoints`` (the DLT, i.e. Linear-Eigen) as a peer, checked to give the same
points.

    python benchmarks/triangulation_methods.py [--n 5000] [--single 300] [--reps 3] [--seed 0]
"""

import argparse
import time

import numpy as np

from exactchiral.estimation import triangulation_experiment as te
from exactchiral.estimation import triangulation_methods_float as tmf
from exactchiral.optional import optional_module

TABLE = {"Poly": 28, "Linear-Eigen": 6, "Iterative-Eigen": 10, "Mid-point": 4, "Poly-Abs": 60, "Linear-LS": 4,
         "Iterative-LS": 6}


def best_of(fn, reps):
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def ranks(d):
    order = sorted(d, key=d.get)
    return {m: order.index(m) + 1 for m in d}


def report(title, per_point):
    scale = 4 / per_point["Linear-LS"]
    rel = {m: per_point[m] * scale for m in TABLE}
    rt, rm = ranks(TABLE), ranks(rel)
    print(f"\n{title}")
    print(f"{'method':16s} {'table':>6s} {'measured':>9s} {'rank(table)':>11s} {'rank(measured)':>14s} "
          f"{'us/point':>9s} {'points/s':>10s}")
    for m in TABLE:
        print(f"{m:16s} {TABLE[m]:6d} {rel[m]:9.1f} {rt[m]:11d} {rm[m]:14d} {per_point[m] * 1e6:9.2f} "
              f"{1 / per_point[m]:10.0f}")
    x, y = np.array([rt[m] for m in TABLE]), np.array([rm[m] for m in TABLE])
    rho = 1 - 6 * np.sum((x - y) ** 2) / (len(x) * (len(x) ** 2 - 1))
    pairs = [(a, b) for a in TABLE for b in TABLE if TABLE[a] < TABLE[b]]
    agree = sum(rel[a] < rel[b] for a, b in pairs)
    print(f"Spearman rank correlation with the table: {rho:.2f}; strict pairs of the table in the same order: "
          f"{agree}/{len(pairs)}")
    slowest = max(rel, key=rel.get)
    print(f"slowest: {slowest}; Poly-Abs / Poly = {rel['Poly-Abs'] / rel['Poly']:.2f} (table 2.14); "
          f"Poly / Iterative-LS = {rel['Poly'] / rel['Iterative-LS']:.2f} (table 4.67, text 'about 3'); "
          f"Poly / Iterative-Eigen = {rel['Poly'] / rel['Iterative-Eigen']:.2f} (table 2.8, text '2 or 3')")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=5000)
    ap.add_argument("--single", type=int, default=300)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    sc = te.configuration_1(0.15)
    X = te.sample_points(sc, a.n, rng)
    p1 = te._project(sc.P1, X)[0] + rng.normal(0, 2, (a.n, 2))
    p2 = te._project(sc.P2, X)[0] + rng.normal(0, 2, (a.n, 2))
    F = tmf.fundamental_from_cameras(sc.P1, sc.P2)
    fns = {"Poly": lambda q1, q2: tmf.poly(sc.P1, sc.P2, q1, q2, F),
           "Poly-Abs": lambda q1, q2: tmf.poly_abs(sc.P1, sc.P2, q1, q2, F)}
    for m in TABLE:
        fns.setdefault(m, lambda q1, q2, m=m: tmf.triangulate(m, sc.P1, sc.P2, q1, q2))
    print(f"Configuration 1, near points, sigma = 2 px, {a.n} correspondences; best of {a.reps}")
    batched = {m: best_of(lambda f=f: f(p1, p2), a.reps) / a.n for m, f in fns.items()}
    report(f"batched ({a.n} points per call)", batched)
    k = min(a.single, a.n)
    single = {m: best_of(lambda f=f: [f(p1[i:i + 1], p2[i:i + 1]) for i in range(k)], a.reps) / k
              for m, f in fns.items()}
    report(f"one correspondence per call ({k} calls)", single)
    cv2 = optional_module("cv2")
    if cv2 is None:
        print("\nOpenCV: not installed (pip install -e '.[crosscheck]')")
        return
    t = best_of(lambda: cv2.triangulatePoints(sc.P1, sc.P2, p1.T.copy(), p2.T.copy()), a.reps) / a.n
    Y = cv2.triangulatePoints(sc.P1, sc.P2, p1.T.copy(), p2.T.copy()).T
    Z = tmf.linear_eigen(sc.P1, sc.P2, p1, p2)
    Y, Z = Y / Y[:, 3:], Z / Z[:, 3:]
    print(f"\nOpenCV triangulatePoints (DLT): {t * 1e6:.2f} us/point batched, {t / batched['Linear-Eigen']:.2f} x "
          f"our Linear-Eigen; largest difference of the points {np.max(np.abs(Y - Z)):.2e} (space units)")


if __name__ == "__main__":
    main()
