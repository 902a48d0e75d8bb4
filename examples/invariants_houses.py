"""Seed 002 §3:4 (tables (3.18), (3.19)) reproduced in distribution on synthetic data.

The report's images of two wooden block houses are not available; :mod:`exactchiral.invariants.experiment`
builds a scene to the report's description (two block houses, 13 selected vertices, 15 edges, three views,
fundamental matrices F_12, F_23 estimated from the vertex matches) and computes, as the report does, the
six-point invariants (frame coordinates of the sixth point, via a float projective reconstruction) and the
four-line invariants ((3.7) in image coordinates) of six sets of points and six sets of lines from images 1-2 and
from images 2-3, compared by the metric (3.17).  Line set 4 contains three coplanar edges, as the report's set
S_4 = {B, D, E} does.

The script prints one trial's two tables in the report's layout, the statistics over all trials (what the claim
``hartley-mundy/section-3.4/synthetic-experiment`` checks on 2 x 15 trials), and draws the median tables with
matplotlib when it is installed (``pip install -e '.[plot]'``).

Run:  python examples/invariants_houses.py [--trials 300] [--seed 0] [--sigma 0.5] [--sigma-edge 0.2] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from exactchiral.invariants import experiment as ex  # noqa: E402
from exactchiral.optional import optional_module  # noqa: E402


def fmt(T) -> str:
    return "\n".join("  " + "  ".join(f"{x:10.6g}" for x in row) for row in T)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sigma", type=float, default=0.5, help="vertex noise, px")
    ap.add_argument("--sigma-edge", type=float, default=0.2, help="noise of each edge pixel, px")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    T6s, T4s = [], []
    for _ in range(args.trials):
        T6, T4 = ex.tables(ex.trial(rng, args.sigma, args.sigma_edge))
        T6s.append(T6)
        T4s.append(T4)
    T6s, T4s = np.array(T6s), np.array(T4s)
    n = T6s.shape[1]
    print(f"synthetic §3:4: {args.trials} trials, vertex noise {args.sigma} px, edge-pixel noise {args.sigma_edge} px")
    print("\none trial, six-point invariants (as table (3.18): rows S_i from images 1-2, columns S_j from 2-3):")
    print(fmt(T6s[0]))
    print("\none trial, four-line invariants (as table (3.19); set 4 has three coplanar lines):")
    print(fmt(T4s[0]))
    off = ~np.eye(n, dtype=bool)
    for name, Ts in (("six points", T6s), ("four lines", T4s)):
        diag = np.array([np.diag(T) for T in Ts])
        hit = np.mean(np.argmin(Ts, axis=2) == np.arange(n), axis=0)
        print(f"\n{name}: median diagonal entry per set {np.round(np.median(diag, axis=0), 4).tolist()}")
        print(f"  median off-diagonal entry {np.median(Ts[:, off]):.3f}; row minimum on the diagonal (per set) "
              f"{np.round(hit, 3).tolist()}")
        print(f"  median |T - T^T| {np.median(np.abs(Ts - np.transpose(Ts, (0, 2, 1)))[:, off]):.4f}")
    plt = optional_module("matplotlib.pyplot")
    if plt is None:
        print("\nmatplotlib not installed: no figure (pip install -e '.[plot]')")
        return 0
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for ax, Ts, title in ((axes[0], T6s, "six points (cf. (3.18))"), (axes[1], T4s, "four lines (cf. (3.19))")):
        M = np.median(Ts, axis=0)
        im = ax.imshow(M, vmin=0, vmax=1, cmap="viridis")
        ax.set_title(f"median d (3.17), {args.trials} trials\n{title}", fontsize=9)
        ax.set_xticks(range(n), [f"S{j + 1}" for j in range(n)])
        ax.set_yticks(range(n), [f"S{i + 1}" for i in range(n)])
        ax.set_xlabel("images 2-3")
        ax.set_ylabel("images 1-2")
        for i in range(n):
            for j in range(n):
                ax.text(j, i, f"{M[i, j]:.2f}", ha="center", va="center", fontsize=7,
                        color="white" if M[i, j] < 0.5 else "black")
    fig.colorbar(im, ax=axes, shrink=0.8)
    out = Path(args.out) / "invariants_houses.png"
    fig.savefig(out, dpi=110)
    print(f"\nfigure: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
