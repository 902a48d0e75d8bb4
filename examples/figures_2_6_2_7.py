"""Seed 002 Figs. 2.6 and 2.7 redrawn: the cost s(t) (2.24) of the two printed examples, plotted as the seed does
(footnote 4: t = tan(theta), theta in [-pi/2, pi/2], to show the whole projective line of t), with the certified
local minima (dots) and maxima (crosses) of :func:`exactchiral.estimation.triangulation.landscape` marked; and the
corrected three-minima example of ERRATA E81 ((a, b, c, d) = (2, 3, 3, 4), f = f' = 1) beside them.

    python examples/figures_2_6_2_7.py      # writes examples/figures_2_6_2_7.png
"""

from pathlib import Path

import numpy as np

from exactchiral.estimation import triangulation as tri
from exactchiral.estimation.real_roots import enclose
from exactchiral.optional import require

EXAMPLES = {
    "Fig. 2.6 as printed: (a,b,c,d) = (3,2,4,3)": (3, 2, 4, 3, 1, 1),
    "Fig. 2.7 as printed: (a,b,c,d) = (2,-1,1,0)": (2, -1, 1, 0, 1, 1),
    "E81 corrected: (a,b,c,d) = (2,3,3,4)": (2, 3, 3, 4, 1, 1),
}


def main():
    plt = require("matplotlib.pyplot")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    theta = np.linspace(-np.pi / 2, np.pi / 2, 4001)[1:-1]
    for ax, (title, p) in zip(axes, EXAMPLES.items()):
        a, b, c, d, f, fp = p
        t = np.tan(theta)
        s = t ** 2 / (1 + f * f * t * t) + (c * t + d) ** 2 / ((a * t + b) ** 2 + fp * fp * (c * t + d) ** 2)
        ax.plot(theta, s, lw=1.5)
        cost = tri.special_cost(*p)
        land = tri.landscape(cost)
        for q in land.points:
            if q.is_infinity:
                th, v = np.pi / 2, float(cost.value(tri.INF))
            else:
                th = float(np.arctan(float(q.t)))
                lo, hi = enclose(cost.numerator, cost.denominator, q.t, 64)
                v = float((lo + hi) / 2)
            ax.plot([th], [v], "o" if q.kind == "min" else "x", color="k")
        ax.set_title(f"{title}\n{land.local_minima} local minima (certified)", fontsize=10)
        ax.set_xlabel("theta = arctan t")
        ax.set_ylabel("s(t)")
    fig.tight_layout()
    out = Path(__file__).with_suffix(".png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
