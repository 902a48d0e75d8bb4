"""Seed 002 §6:5.5, Figures 6.2-6.5 at full size: focal lengths of two pinhole cameras from F under noise.

Setup (exactchiral.calibration.experiments.focal_scene, the report's description): f = 400 pixels (28 mm lens,
70 micron pixels), 30 points in a ball of diameter 1.5, cameras 30 degrees apart whose principal axes are skew
lines alpha pixels from meeting (alpha = 20, 39, 58, 75), Gaussian noise sigma = 0.25 ... 5 pixels per coordinate,
100 runs per (alpha, sigma); F by the normalised 8-point algorithm, focal lengths by (6.13)-(6.14).

    python examples/calibration_focal_lengths.py [--runs 100] [--seed 0] [--out examples]

Writes calibration_focal_lengths_output.txt and figure_6_2.png ... figure_6_5.png (matplotlib).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from exactchiral.calibration import experiments as ex

ALPHAS = (20, 39, 58, 75)
SIGMAS = (0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    a = ap.parse_args(argv)
    rng = np.random.default_rng(a.seed)
    stats = {}
    for al in ALPHAS:
        sc = ex.focal_scene(rng, al)
        for s in SIGMAS:
            rs = [ex.focal_run(sc, s, rng) for _ in range(a.runs)]
            ok = [r for r in rs if r["success"]]
            f = np.array([x for r in ok for x in (r["f1"], r["f2"])])
            stats[al, s] = {"fail": 100 * (1 - len(ok) / a.runs), "f_mean": f.mean() if len(f) else np.nan,
                            "f_std": f.std() if len(f) else np.nan,
                            "ratio_std": np.std([r["ratio"] for r in ok]) if ok else np.nan,
                            "rms3d": np.sqrt(np.mean([r["rms3d"] ** 2 for r in ok])) if ok else np.nan}
    lines = [f"Seed 002 Figures 6.2-6.5 reproduced: {a.runs} runs per cell, seed {a.seed}, f = 400 pixels",
             f"{'alpha':>6} {'sigma':>6} {'fail %':>7} {'mean f':>8} {'std f':>8} {'std ratio':>10} {'RMS 3-D':>8}"]
    for (al, s), v in stats.items():
        lines.append(f"{al:6d} {s:6.2f} {v['fail']:7.1f} {v['f_mean']:8.1f} {v['f_std']:8.1f} {v['ratio_std']:10.4f} "
                     f"{v['rms3d']:8.4f}")
    text = "\n".join(lines) + "\n"
    print(text)
    out = Path(a.out)
    (out / "calibration_focal_lengths_output.txt").write_text(text)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no figures")
        return
    for num, key, label in (("6_2", "fail", "failure (%)"), ("6_3", "f_std", "std of f (pixels)"),
                            ("6_4", "ratio_std", "std of f1 / f2"), ("6_5", "rms3d", "RMS 3-D error (units)")):
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for al in ALPHAS:
            ax.plot(SIGMAS, [stats[al, s][key] for s in SIGMAS], marker="o", label=f"alpha = {al}")
        ax.set_xlabel("noise sigma (pixels)")
        ax.set_ylabel(label)
        ax.set_title(f"Figure {num.replace('_', '.')} (reproduced)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"figure_{num}.png", dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    main()
