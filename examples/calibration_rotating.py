"""Seed 002 §6:6.8 and §6:6.11 at full size: Tables 6.3-6.7 (a rotating camera, 3 and 10 views) and Tables
6.10-6.11 (two views), reproduced in distribution on the report's synthetic setups
(exactchiral.calibration.experiments: 700 x 460 images, k = 1000, 100 points; choices stated there).  The
transforms are computed as the report does: linear, chained to J_0, refined by (6.15) (scipy).

    python examples/calibration_rotating.py [--runs 100] [--seed 0] [--out examples]

Writes calibration_rotating_output.txt.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from exactchiral.calibration import experiments as ex
from exactchiral.calibration import floating as fl

COLS = ("k_u", "k_v", "p_u", "p_v", "skew")


def fmt(K) -> str:
    if K is None:
        return "   (C not positive definite)"
    p = fl.calibration_parameters(K)
    return " ".join(f"{p[c]:8.1f}" for c in COLS)


def levels(rng, N, theta, noises, lines, title):
    sc = ex.rotating_scene(rng, N, theta)
    pat = ex.noise_pattern(rng, sc["images"])
    lines.append(title)
    lines.append(f"{'noise':>6}   Choleski: {'  '.join(f'{c:>6}' for c in COLS)}   |   LM: {'  '.join(f'{c:>6}' for c in COLS)}")
    for s in noises:
        r = ex.rotating_run(sc, s, pattern=pat)
        lines.append(f"{s:6.3f}   {fmt(r['K_choleski'])}   |   {fmt(r['K_lm'])}")


def trials(rng, runs, sigma, lines):
    ch, lm = [], []
    for _ in range(runs):
        sc = ex.rotating_scene(rng, 3, 10)
        r = ex.rotating_run(sc, sigma, rng=rng)
        if r["K_choleski"] is not None:
            ch.append([fl.calibration_parameters(r["K_choleski"])[c] for c in COLS])
        if r["K_lm"] is not None:
            lm.append([fl.calibration_parameters(r["K_lm"])[c] for c in COLS])
    for name, arr in (("Choleski", np.array(ch)), ("Marquardt", np.array(lm))):
        lines.append(f"{sigma:5.1f} {name:9s} mean  " + " ".join(f"{x:8.1f}" for x in arr.mean(0)) + f"   ({len(arr)} runs)")
        lines.append(f"{'':5s} {'':9s} sigma " + " ".join(f"{x:8.1f}" for x in arr.std(0)))
    c = np.corrcoef(np.array(ch).T)
    lines.append(f"      corr(k_u, k_v) = {c[0, 1]:.3f}; largest other |corr| = "
                 f"{max(abs(c[i, j]) for i in range(5) for j in range(i + 1, 5) if (i, j) != (0, 1)):.3f}")


def two_view(rng, kind, noises, lines):
    if kind == "pan":
        R = fl.rodrigues(np.arctan(0.35) * np.array([0.0, 1.0, 0.0]))
        cons, title = "square-pixels", "Table 6.10: two views, 50% overlap (19.29-degree pan), k_u = k_v; LM with skew 0"
    else:
        R = fl.rodrigues(np.radians(90) * np.array([0.0, 0.0, 1.0])) @ fl.rodrigues(np.radians(10) * np.array([0.0, 1, 0]))
        cons, title = "zero-skew", "Table 6.11: two views, 10-degree pan then 90-degree roll, zero skew; LM with k_u = k_v"
    sc = ex.two_view_scene(rng, R)
    pat = ex.noise_pattern(rng, sc["images"])
    lines.append(title)
    lines.append(f"{'noise':>6}   non-iterative: {'  '.join(f'{c:>6}' for c in COLS)}  angle   |   LM: k_u, p_u, p_v")
    for s in noises:
        r = ex.two_view_run(sc, s, cons, pattern=pat)
        lmk = fl.calibration_parameters(r["K_lm"]) if r["K_lm"] is not None else None
        lm = f"{lmk['k_u']:8.1f} {lmk['p_u']:8.1f} {lmk['p_v']:8.1f}" if lmk else "-"
        lines.append(f"{s:6.2f}   {fmt(r['K'])}  {r['angle']:6.2f}   |   {lm}")
    if kind == "pan":
        r = ex.two_view_run(sc, 2.0, cons, pattern=pat, fixed_rotation=True)
        p = fl.calibration_parameters(r["K_lm"])
        lines.append(f"known rotation, noise 2.0: k_u = k_v = {p['k_u']:.2f}; p_u = {p['p_u']:.1f}; p_v = {p['p_v']:.1f}"
                     "  (report: 1000.35, 15.9, 47.7)")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    a = ap.parse_args(argv)
    rng = np.random.default_rng(a.seed)
    lines = [f"Seed 002 Tables 6.3-6.7, 6.10, 6.11 reproduced (seed {a.seed})", ""]
    levels(rng, 3, 10, (0.0, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16), lines,
           "Tables 6.3 / 6.4: three views within 10 degrees, one noise pattern scaled")
    lines += ["", f"Table 6.5: {a.runs} runs, three views within 10 degrees"]
    for s in (1.0, 2.0):
        trials(rng, a.runs, s, lines)
    lines.append("")
    levels(rng, 10, 30, (0.0, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16), lines,
           "Tables 6.6 / 6.7: ten views within 30 degrees, one noise pattern scaled")
    lines.append("")
    two_view(rng, "pan", (0.0, 0.1, 0.25, 0.5, 1, 2, 3, 4, 5), lines)
    lines.append("")
    two_view(rng, "roll", (0.0, 0.1, 0.25, 0.5, 1, 2, 3, 4, 5), lines)
    text = "\n".join(lines) + "\n"
    print(text)
    (Path(a.out) / "calibration_rotating_output.txt").write_text(text)


if __name__ == "__main__":
    main()
