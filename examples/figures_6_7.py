"""Seed 000 Example 2 and Figures 6-7: chirality clips epipolar lines.

Cameras (printed): A_1 = [I | 0], A_2 = [I | t], t = (1, 1, 1).  For an image point p_1 the epipolar line of p_1 in
image 2 is clipped to the points that can be chiral matches (exactchiral.chirality.epipolar_segment).

* Fig. 6: p_1 = (-4, 0, 1) (printed).
* Fig. 7: the figure's line is not given in the text; we move p_1 along the documented line p_1(u) = (u, 0, 1),
  u = -6, -5, ..., 6 (it contains the printed point, u = -4).

The script prints the arcs (closure of the chiral joint image, the matches X_A, the open set, and C_A's region from
Definition 4's inequalities), checks the text's "restricting to p_23 = 1, one inequality is quadratic in the p_2
factor while the other two are linear", and draws the figures with matplotlib when it is installed
(``pip install exactchiral[plot]``); without matplotlib it says so and skips the drawing.

Run:  python examples/figures_6_7.py [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import sys

from exactchiral.chirality import epipolar_segment as es
from exactchiral.claims.chiral_domain.section4 import example_2

ARR = example_2()
P1 = (-4, 0, 1)
LINE = [(u, 0, 1) for u in range(-6, 7)]


def describe(arcs) -> str:
    if not arcs:
        return "empty"
    out = []
    for a in arcs:
        j = a.to_json()
        if j["kind"] == "line":
            out.append("the whole line")
        elif j["kind"] == "point":
            out.append("{" + ", ".join(j["from"]) + "}")
        else:
            l, r = ("[" if j["closed"][0] else "("), ("]" if j["closed"][1] else ")")
            thru = " (through the line's point at infinity)" if j["through_infinity"] else ""
            out.append(f"{l}({', '.join(j['from'])}) .. ({', '.join(j['to'])}){r}{thru}")
    return " ∪ ".join(out)


def report(p1) -> dict:
    seg = es.chiral_epipolar_segment(ARR[0], ARR[1], p1)
    print(f"p_1 = {p1}: epipolar line l = {[str(x) for x in seg.line]}, e_21 = {[str(x) for x in seg.epipole]}")
    print(f"   closure of X_A : {describe(seg.closure)}")
    print(f"   matches (X_A)  : {describe(seg.matches)}")
    print(f"   open set       : {describe(seg.open)}")
    print(f"   C_A (Def. 4)   : {describe(seg.c_region)}   [agrees with the D_A route off e_21: {seg.consistent}]")
    return seg.to_json()


def check_degrees() -> bool:
    d = es.degrees_on_chart(ARR[0], ARR[1], P1)
    ok = d == [2, 1, 1]
    print(f"degrees in (p_21, p_22) on p_23 = 1 of the three inequalities [(1,2), (2,1), second]: {d} -> "
          f"{'one quadratic and two linear, as the text says' if ok else 'NOT as the text says'}")
    return ok


def draw(outdir: str) -> None:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        print("matplotlib is not installed: skipping the drawing (pip install exactchiral[plot])")
        return
    import sympy as sp

    x, y = sp.symbols("x y")
    A1, A2 = ARR
    a1 = sp.Matrix(P1)
    p2 = sp.Matrix([x, y, 1])
    b = -A2.G.to_sympy().LUsolve(A2.t.to_sympy())
    polys = [a1.cross(p2).dot(b.cross(p2)), p2.cross(a1).dot((-b).cross(a1)), b.cross(a1).dot(b.cross(p2))]
    fs = [sp.lambdify((x, y), f, "numpy") for f in polys]
    X, Y = np.meshgrid(np.linspace(-8, 4, 400), np.linspace(-4, 4, 300))
    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    colours = ["tab:red", "tab:green", "tab:blue"]
    seg = es.chiral_epipolar_segment(A1, A2, P1)
    l = [float(v) for v in seg.line]
    xs = np.linspace(-8, 4, 2)
    for k, ax in enumerate(axes):
        masks = [f(X, Y) >= 0 for f in fs]
        mask = masks[k] if k < 3 else masks[0] & masks[1] & masks[2]
        ax.contourf(X, Y, mask.astype(float), levels=[0.5, 1.5], colors=[colours[k] if k < 3 else "gold"], alpha=0.4)
        ax.plot(xs, -(l[0] * xs + l[2]) / l[1], "k--", lw=1)
        for arc in seg.closure:
            pa, pb = arc.start.point(), arc.end.point()
            ax.plot([float(pa[0]), float(pb[0])], [float(pa[1]), float(pb[1])], "k-", lw=3)
        ax.set_title(["(a) (1,2) first", "(b) (2,1) first", "(c) second", "(d) all three"][k])
    fig.savefig(f"{outdir}/figure_6.png", dpi=120)
    fig, ax = plt.subplots(figsize=(6, 5))
    for p1 in LINE:
        s = es.chiral_epipolar_segment(A1, A2, p1)
        l = [float(v) for v in s.line]
        ax.plot(xs, -(l[0] * xs + l[2]) / l[1], "k--", lw=0.5)
        for arc in s.closure:
            pa, pb = arc.start.point(), arc.end.point()
            ax.plot([float(pa[0]), float(pb[0])], [float(pa[1]), float(pb[1])], "k-", lw=2)
    ax.set_xlim(-8, 8)
    ax.set_ylim(-4, 4)
    ax.set_title("Fig. 7: p_1 = (u, 0, 1), u = -6..6")
    fig.savefig(f"{outdir}/figure_7.png", dpi=120)
    print(f"wrote {outdir}/figure_6.png and {outdir}/figure_7.png")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="directory for the PNG files")
    ap.add_argument("--json", action="store_true", help="print the arcs as JSON")
    args = ap.parse_args(argv)
    print("Fig. 6")
    data = {"figure_6": report(P1)}
    ok = check_degrees()
    print("Fig. 7 (p_1 = (u, 0, 1))")
    data["figure_7"] = [report(p) for p in LINE]
    if args.json:
        print(json.dumps(data, indent=1))
    draw(args.out)
    return 0 if ok and all(d["consistent"] for d in [data["figure_6"]] + data["figure_7"]) else 1


if __name__ == "__main__":
    sys.exit(main())
