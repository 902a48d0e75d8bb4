"""Seed 002 §2:4.5-§2:4.7 reproduced in distribution: the triangulation experiments at full size.

Configuration 1 (the report's numbers) with near (0.15) and far (0.55) points, 50 points x 100 noise draws =
5000 trials per noise level, sigma = 1..10 pixels, in the Euclidean, affine and projective frames (the frames and
every choice the report leaves open are stated in :mod:`exactchiral.estimation.triangulation_experiment`);
Configuration 2 (nearly parallel cameras, depths 2, 4, 8); the Graph 10 stand-in (a synthetic calibration jig in
§2:2's projective reconstruction frame, 10 runs per noise level); and the timing order of §2:4.7 (batched
float64 methods).  For every graph the report's commentary is checked as statistics, with the RMS / mean the
report plots and with the medians it says led to the same conclusions; the verdicts are printed with their numbers.
The claims ``hartley-mundy/section-2.4.5/*``, ``section-2.4.6/graph-10`` run small seeded versions of the same code.

Figures (matplotlib, ``pip install -e '.[plot]'``): ``triangulation_graphs_1_9.png`` (Graphs 1-9 as the report
describes them), ``triangulation_graph_10.png`` and ``figure_2_8.png`` (the two configurations).

Run:  python examples/triangulation_experiments.py [--points 50] [--draws 100] [--seed 0] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from exactchiral.estimation import triangulation_experiment as te  # noqa: E402
from exactchiral.estimation import triangulation_methods_float as tmf  # noqa: E402
from exactchiral.optional import optional_module  # noqa: E402

SIGMAS = list(range(1, 11))
STAND_IN_SIGMAS = [0.02, 0.25, 0.5, 1.0, 1.5, 2.0]
TIMING = {"Poly": 28, "Linear-Eigen": 6, "Iterative-Eigen": 10, "Mid-point": 4, "Poly-Abs": 60, "Linear-LS": 4,
          "Iterative-LS": 6}


def table(S: dict, frame: str, stat: str, methods=te.METHOD_NAMES) -> str:
    head = f"    {'sigma':16s}" + "".join(f"{s:>9g}" for s in S[frame]["sigmas"])
    rows = [f"    {m:16s}" + "".join(f"{v:9.4g}" for v in S[frame][m][stat]) for m in methods]
    return "\n".join([head] + rows)


def verdicts(title: str, results: list) -> str:
    out = [f"  {title}"]
    for st, ok, num in results:
        out.append(f"    [{'holds' if ok else 'FAILS'}] {st}\n             {num}")
    return "\n".join(out)


def plot_graphs(near, far, path):
    plt = optional_module("matplotlib.pyplot")
    if plt is None:
        return "matplotlib not installed: no figure"
    spec = [(1, near, "euclidean", "rms3", te.METHOD_NAMES, "3D error (RMS), Euclidean, near"),
            (2, far, "euclidean", "rms3", te.METHOD_NAMES, "3D error (RMS), Euclidean, far"),
            (3, near, "euclidean", "mean2", te.METHOD_NAMES, "2D error (mean), Euclidean, near"),
            (4, None, None, None, None, "Iterative-Eigen: Euclidean vs projective 2D (converged)"),
            (5, near, "projective", "rms2", ("Poly", "Poly-Abs", "Iterative-Eigen", "Iterative-LS"),
             "2D error (RMS), projective, near"),
            (6, near, "projective", "mean2", ("Poly-Abs", "Linear-Eigen", "Linear-LS", "Mid-point"),
             "2D error (mean), projective, near"),
            (7, near, "projective", "rms3", ("Poly-Abs", "Poly", "Iterative-Eigen", "Iterative-LS"),
             "3D error (RMS), projective, near"),
            (8, near, "projective", "rms3", ("Poly-Abs", "Linear-Eigen", "Linear-LS", "Mid-point"),
             "3D error (RMS), projective, near"),
            (9, None, None, None, None, "affine invariance (2D mean)")]
    fig, axes = plt.subplots(3, 3, figsize=(15, 13))
    for ax, (k, S, frame, stat, methods, title) in zip(axes.ravel(), spec):
        sig = near["euclidean"]["sigmas"]
        if k == 4:
            for f in ("euclidean", "projective"):
                ax.plot(sig, near[f]["Iterative-Eigen"]["mean2_conv"], marker="o", label=f"Iterative-Eigen, {f}")
                ax.plot(sig, near[f]["Poly"]["mean2"], ls="--", label=f"Poly, {f}")
        elif k == 9:
            ax.plot(sig, near["euclidean"]["Iterative-Eigen"]["mean2"], marker="o", label="Iterative-Eigen, Euclidean")
            ax.plot(sig, near["euclidean"]["Iterative-LS"]["mean2"], marker="s", label="Iterative-LS, Euclidean")
            ax.plot(sig, near["affine"]["Iterative-LS"]["mean2"], ls=":", lw=3, label="Iterative-LS, affine")
            ax.plot(sig, near["affine"]["Iterative-Eigen"]["mean2"], marker="^", label="Iterative-Eigen, affine")
        else:
            for m in methods:
                ax.plot(S[frame]["sigmas"], S[frame][m][stat], marker="o", ms=3, label=m)
            ax.set_yscale("log")
        ax.set_title(f"Graph {k}: {title}", fontsize=9)
        ax.set_xlabel("noise (pixels)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return f"wrote {path.name}"


def plot_graph_10(stand, path):
    plt = optional_module("matplotlib.pyplot")
    if plt is None:
        return "matplotlib not installed: no figure"
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for m in te.METHOD_NAMES:
        ax.plot(STAND_IN_SIGMAS, [stand[m][s] for s in STAND_IN_SIGMAS], marker="o", ms=3, label=m)
    ax.set_xlabel("noise (pixels)")
    ax.set_ylabel("mean 3D error (square sides)")
    ax.set_title("Graph 10 (synthetic stand-in): projective frame from noiseless data", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return f"wrote {path.name}"


def plot_figure_2_8(path):
    plt = optional_module("matplotlib.pyplot")
    if plt is None:
        return "matplotlib not installed: no figure"
    rng = np.random.default_rng(0)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, sc, title in ((axes[0], te.configuration_1(0.15), "Configuration 1 (near: 0.15; far: 0.55)"),
                          (axes[1], te.configuration_2(4.0), "Configuration 2 (ours: depth 4)")):
        X = te.sample_points(sc, 200, rng)
        ax.scatter(X[:, 2], X[:, 0], s=3, c="k")
        if sc is not None and "1" in title:
            Xf = te.sample_points(te.configuration_1(0.55), 200, rng)
            ax.scatter(Xf[:, 2], Xf[:, 0], s=3, c="grey")
        for P, name in ((sc.P1, "P"), (sc.P2, "P'")):
            c = -np.linalg.solve(P[:, :3], P[:, 3])
            axis = P[2, :3] * np.sign(np.linalg.det(P[:, :3]))
            axis = axis / np.linalg.norm(axis)
            ax.plot([c[2]], [c[0]], "rs")
            ax.annotate(name, (c[2], c[0]), textcoords="offset points", xytext=(4, 6))
            ax.arrow(c[2], c[0], 0.3 * axis[2], 0.3 * axis[0], head_width=0.04, color="r")
        ax.set_xlabel("z (optical axis of P)")
        ax.set_ylabel("x")
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return f"wrote {path.name}"


def timing(n: int, seed: int) -> str:
    rng = np.random.default_rng(seed)
    sc = te.configuration_1(0.15)
    X = te.sample_points(sc, n, rng)
    p1 = te._project(sc.P1, X)[0] + rng.normal(0, 2, (n, 2))
    p2 = te._project(sc.P2, X)[0] + rng.normal(0, 2, (n, 2))
    t = {}
    for m in TIMING:
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            tmf.triangulate(m, sc.P1, sc.P2, p1, p2)
            best = min(best, time.perf_counter() - t0)
        t[m] = best / n
    rel = {m: 4 * t[m] / t["Linear-LS"] for m in TIMING}
    lines = [f"  {'method':16s} {'table':>6s} {'measured':>9s} {'points/s':>10s}"]
    lines += [f"  {m:16s} {TIMING[m]:6d} {rel[m]:9.1f} {1 / t[m]:10.0f}" for m in TIMING]
    pairs = [(a, b) for a in TIMING for b in TIMING if TIMING[a] < TIMING[b]]
    agree = sum(rel[a] < rel[b] for a, b in pairs)
    lines.append(f"  the table's strict pairs in the same order: {agree}/{len(pairs)} (batched float64, {n} points; "
                 "benchmarks/triangulation_methods.py also times one correspondence per call)")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=50)
    ap.add_argument("--draws", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    a = ap.parse_args(argv)
    out = Path(a.out)
    t0 = time.time()
    print(__doc__.split("\n\n")[0])
    print(f"{a.points} points x {a.draws} draws per noise level, seed {a.seed}\n")
    near = te.summarise(te.run_experiment(te.configuration_1(0.15), SIGMAS, a.points, a.draws, seed=a.seed))
    far = te.summarise(te.run_experiment(te.configuration_1(0.55), SIGMAS, a.points, a.draws, seed=a.seed + 1))
    for name, S in (("Configuration 1, near points (0.15)", near), ("Configuration 1, far points (0.55)", far)):
        print(f"== {name}")
        for frame in te.FRAMES:
            for stat, what in (("rms3", "3D error, RMS (units)"), ("median3", "3D error, median"),
                               ("mean2", "2D error, mean (pixels)"), ("rms2", "2D error, RMS")):
                print(f"  {frame}: {what}")
                print(table(S, frame, stat))
            nc = S[frame]
            print(f"  {frame}: non-convergence (10 iterations): Iterative-Eigen "
                  f"{[round(x, 4) for x in nc['Iterative-Eigen']['nonconv']]}, Iterative-LS "
                  f"{[round(x, 4) for x in nc['Iterative-LS']['nonconv']]}\n")
    print("== The report's conclusions as statistics (curves compared by their area over sigma = 1..10)")
    for k in range(1, 10):
        S = far if k == 2 else near
        print(verdicts(f"Graph {k}", te.GRAPHS[k](S)))
        if k in (1, 2, 7, 8):
            print(verdicts(f"Graph {k}, with the median 3D error", te.GRAPHS[k](S, stat="median3")))
    print("\n== Configuration 2 (nearly parallel cameras), Euclidean frame, RMS 3D error")
    for depth in (2.0, 4.0, 8.0):
        C = te.summarise(te.run_experiment(te.configuration_2(depth), SIGMAS, a.points, a.draws, seed=a.seed + 2,
                                           frames=("euclidean",)))
        print(f"  depth {depth}")
        print(table(C, "euclidean", "rms3"))
        print(verdicts("conclusion", te.configuration_2_benign(C)))
    print("\n== Graph 10 stand-in: mean 3D error (square sides), projective frame of §2:2 from noiseless data")
    stand = te.run_stand_in(STAND_IN_SIGMAS, runs=10, seed=a.seed)
    print(f"    {'sigma':16s}" + "".join(f"{s:>9g}" for s in STAND_IN_SIGMAS))
    for m in te.METHOD_NAMES:
        print(f"    {m:16s}" + "".join(f"{stand[m][s]:9.4g}" for s in STAND_IN_SIGMAS))
    print(verdicts("Graph 10", te.graph_10(stand)))
    print("\n== §2:4.7 timing (relative run times, Linear-LS = 4)")
    print(timing(5000, a.seed))
    print()
    print(plot_graphs(near, far, out / "triangulation_graphs_1_9.png"))
    print(plot_graph_10(stand, out / "triangulation_graph_10.png"))
    print(plot_figure_2_8(out / "figure_2_8.png"))
    print(f"({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
