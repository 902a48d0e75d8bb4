"""The experiments of seed 002 Part V at full size: §5:2.9 (Graphs 1-5, the three-view algorithm on lines and
points) and §5:3.4 ("choosing equations": the condition of the point equations).

The report's data are not available; the synthetic stand-ins (a 50 mm lens on 35 mm film imaged at 600 x 600
pixels; a pair of block houses at 640 x 480 with 13 points and 15 lines) are described in
``exactchiral/claims/hartley_mundy/part5/_scenes.py``.  Noise: Gaussian, standard deviation sigma pixels on each
image coordinate, sigma = 1..10 (sigma = 0 is checked exactly: the reconstruction is exact over Q).  Residuals:
RMS pixel distance of the measured points from the reprojected ones, and of the measured line end points from the
reprojected lines, for the linear algorithm (§5:2.8) and after Levenberg-Marquardt refinement.

The claims ``hartley-mundy/section-5.2.9/graph-*`` and ``hartley-mundy/section-5.3.4/condition-number`` run small
seeded versions of this in ``exactchiral verify``; here the same conclusions are evaluated on the full runs and the
graphs are drawn (matplotlib) to ``examples/part5_graph_*.png``.

Run:  OPENBLAS_NUM_THREADS=1 python examples/part5_experiments.py [--reps N] [--seed S] [--out DIR]
(one BLAS thread: the problems are small, and threads only contend; the output committed beside this script,
``part5_experiments_output.txt``, is of the default run).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from exactchiral.claims._shapes import Parts
from exactchiral.claims.hartley_mundy.part5 import section5_2_9 as exp
from exactchiral.claims.hartley_mundy.part5 import section5_3_4 as choosing

SIGMAS = tuple(range(1, 11))
CAPTIONS = {
    "graph-1": "Graph 1: residual error for 10 points",
    "graph-2": "Graph 2: 7 points and 10 lines",
    "graph-3": "Graph 3: synthetic house data - linear",
    "graph-4": "Graph 4: synthetic house data - iterative",
    "graph-5": "Graph 5: synthetic house data - comparison",
}
#: the curves of each graph: (label, run key)
CURVES = {
    "graph-1": [("linear, points", "linear_points"), ("iterative, points", "lm_points")],
    "graph-2": [("linear, points", "linear_points"), ("linear, lines", "linear_lines"),
                ("iterative, points", "lm_points"), ("iterative, lines", "lm_lines")],
    "graph-3": [("linear, points", "linear_points"), ("linear, lines", "linear_lines")],
    "graph-4": [("iterative, points", "lm_points"), ("iterative, lines", "lm_lines")],
    "graph-5": [("linear (all residuals)", "linear_all"), ("iterative (all residuals)", "lm_all")],
}


def table(runs, keys) -> str:
    head = "sigma | " + " | ".join(f"{k:>14}" for k in keys)
    lines = [head, "-" * len(head)]
    for s in sorted({r["sigma"] for r in runs}):
        sel = [r for r in runs if r["sigma"] == s]
        lines.append(f"{s:5g} | " + " | ".join(f"{np.median([r[k] for r in sel]):14.3f}" for k in keys))
    return "\n".join(lines)


def plot(name: str, runs, out: Path) -> Path | None:
    from exactchiral.optional import optional_module

    mpl = optional_module("matplotlib")
    if mpl is None:
        return None
    mpl.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    sig = sorted({r["sigma"] for r in runs})
    for label, key in CURVES[name]:
        med = [0.0] + [float(np.median([r[key] for r in runs if r["sigma"] == s])) for s in sig]
        q1 = [0.0] + [float(np.percentile([r[key] for r in runs if r["sigma"] == s], 25)) for s in sig]
        q3 = [0.0] + [float(np.percentile([r[key] for r in runs if r["sigma"] == s], 75)) for s in sig]
        line, = ax.plot([0.0] + sig, med, marker="o", ms=3, label=label)
        ax.fill_between([0.0] + sig, q1, q3, color=line.get_color(), alpha=0.15)
    ax.plot([0, max(sig)], [0, max(sig)], "k:", lw=0.8, label="injected noise")
    ax.set_xlabel("injected noise sigma (pixels per coordinate)")
    ax.set_ylabel("RMS residual (pixels)")
    ax.set_title(CAPTIONS[name] + " (stand-in)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / f"part5_{name.replace('-', '_')}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--reps", type=int, default=40, help="runs per noise level (default 40)")
    ap.add_argument("--seed", type=int, default=2, help="campaign seed (default 2)")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent), help="directory for the figures")
    args = ap.parse_args()
    out = Path(args.out)
    print(f"seed 002 §5:2.9 on synthetic stand-ins: sigma = {SIGMAS[0]}..{SIGMAS[-1]} px, {args.reps} runs per level, "
          f"campaign seed {args.seed}\n")
    results = {}
    for setup in ("graph-1", "graph-2", "house"):
        t0 = time.perf_counter()
        zero = exp.exact_zero_noise(exp.SETUPS[setup](1000 * args.seed))
        runs = exp.campaign(setup, SIGMAS, args.reps, args.seed)
        results[setup] = runs
        print(f"== {setup}: {len(runs)} runs ({time.perf_counter() - t0:.1f} s); zero noise (exact): {zero.detail}")
        print(table(runs, ["linear_points", "linear_lines", "lm_points", "lm_lines", "linear_all", "lm_all"]))
        print()
    print("Conclusions of the captions, on the full runs (the thresholds are the claims'):")
    for name, (setup, conclusions) in exp.CONCLUSIONS.items():
        parts = Parts()
        conclusions(results[setup], parts)
        status = "holds" if parts.ok else "FAILS: " + "; ".join(parts.failed)
        print(f"  {name}: {status}")
        for k, v in parts.evidence.items():
            print(f"      {k}: {v}")
        path = plot(name, results[setup], out)
        if path is not None:
            print(f"      figure: {path.name}")
    print()
    choosing.report_conditioning(seed=args.seed, configurations=200)


if __name__ == "__main__":
    main()
