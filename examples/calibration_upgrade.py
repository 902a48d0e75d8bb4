"""Seed 002 §6:4.4 at full size: Tables 6.1 (three views) and 6.2 (15 views of 50 points), the Euclidean
reconstruction of §6:4.3 on synthetic data built to the report's description
(exactchiral.calibration.experiments.upgrade_scene / upgrade_run; choices stated there).

    python examples/calibration_upgrade.py [--seed 0] [--out examples]

Writes calibration_upgrade_output.txt.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from exactchiral.calibration import experiments as ex
from exactchiral.calibration import floating as fl


def row(s, r) -> str:
    if not r["ok"]:
        return f"{s:5.1f}   no positive definite candidate found"
    p = fl.calibration_parameters(r["K5"])
    return (f"{s:5.1f} {p['p_u']:10.4g} {p['p_v']:10.4g} {p['k_v']:10.5g} {p['skew']:10.5g} "
            f"{p['k_u'] / p['k_v']:10.5g} {r['delta1']:10.3e} {r['delta2']:8.3f} {r['delta3']:8.3f}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    a = ap.parse_args(argv)
    rng = np.random.default_rng(a.seed)
    head = f"{'noise':>5} {'p_u':>10} {'p_v':>10} {'k_v':>10} {'skew':>10} {'k_u/k_v':>10} {'Delta1':>10} {'Delta2':>8} {'Delta3':>8}"
    lines = [f"Seed 002 Tables 6.1 and 6.2 reproduced (seed {a.seed}); Delta1 = 3-D RMS error after Horn alignment, "
             "Delta2 / Delta3 = pixel RMS after steps 4 / 5", ""]
    for title, K, m, n, dist, noises in (
            ("Table 6.1: three views, 50 points", ex.TABLE_6_1_K, 3, 50, (6.5, 0.5), (0.0, 0.1, 0.5, 1.0, 2.0)),
            ("Table 6.2: 15 views, 50 points", ex.TABLE_6_2_K, 15, 50, (2.5, 0.25),
             (0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0))):
        sc = ex.upgrade_scene(rng, m, n, K, distance=dist)
        pat = [rng.normal(size=im.shape) for im in sc["images"]]
        p = fl.calibration_parameters(K)
        lines += [title, head, f"{'-':>5} {p['p_u']:10.4g} {p['p_v']:10.4g} {p['k_v']:10.5g} {p['skew']:10.5g} "
                               f"{p['k_u'] / p['k_v']:10.5g}"]
        for s in noises:
            lines.append(row(s, ex.upgrade_run(sc, s, rng, pattern=pat, n_candidates=4)))
            print(lines[-1], flush=True)
        lines.append("")
    text = "\n".join(lines) + "\n"
    print(text)
    (Path(a.out) / "calibration_upgrade_output.txt").write_text(text)


if __name__ == "__main__":
    main()
