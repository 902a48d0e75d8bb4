"""Seed 002 (Hartley & Mundy) Part V §5:3.4 "Choosing equations": which point equations to give the linear
estimation of T.

* Two of the three lines ``lambda'_{qx} = u'^j eps_{jqx}`` (two values of x) are "not orthogonal, and the
  resulting 3 x 2 matrix does not have equal singular values, and in fact may be nearly rank-deficient": exactly,
  the columns x1, x2 have inner product ``-u'^{x1} u'^{x2}``, squared norms ``|u'|^2 - (u'^x)^2`` and Gram determinant
  ``(u'^z)^2 |u'|^2`` (z the third index), so they are orthogonal iff ``u'^{x1} u'^{x2} = 0``, have equal singular
  values iff ``u'^{x1} = u'^{x2} = 0`` (u' is the coordinate point e_z), and are rank-deficient iff ``u'^z = 0``.
* The recommended method (Householder lines): for unit u', the first two columns of the Householder matrix h with
  ``u'^T h = e_3^T`` are an orthonormal pair of lines through u', and the four equations
  ``u^i lambda'_{qx} lambda''_{ry} T_i^{qr}`` (x, y = 1, 2) are orthonormal when |u| = 1 (orthogonal of norm |u| in
  general).  As printed, the points are not normalised: an orthogonal h with ``u'^T h = e_3^T`` exists only for
  |u'| = 1 (E122).
* "the condition of a set of equations derived from a set [of] several point correspondences is substantially
  better when all 9 equations are included": a float statistic over seeded configurations (the 600 x 600 rig of
  :mod:`._scenes`), condition = sigma_1 / sigma_26 of the exact (noise-free) design, in normalised and in raw pixel
  coordinates, against the four equations (5.11) and the four Householder equations.
"""

from __future__ import annotations

from flint import fmpq

from ....geometry import Camera
from ....numbers import Matrix, Vector
from ....tensors import trifocal_tensor
from ....tensors.instances import draw_int, generic_cameras, world_point
from ....tensors.trifocal_extra import lines_through, unit
from ..._shapes import Parts, iff
from ...base import Erratum, Outcome, checks
from ._common import _src

__all__ = ["check_two_lines", "check_householder", "check_conditioning", "conditioning", "report_conditioning"]

_POINT_KINDS = ("generic", "one-zero", "two-zeros", "coordinate-point", "at-infinity")


def _draw_point(src, kind: str) -> Vector:
    while True:
        v = [draw_int(src, -9, 9) for _ in range(3)]
        z = draw_int(src, 0, 2)
        if kind == "one-zero":
            v[z] = 0
        elif kind == "two-zeros":
            v = [v[k] if k == z else 0 for k in range(3)]
        elif kind == "coordinate-point":
            v = [0, 0, 0]
            v[z] = draw_int(src, 1, 5) * (1 if draw_int(src, 0, 1) else -1)
        elif kind == "at-infinity":
            v[2] = 0
        u = Vector(v)
        if not u.is_zero():
            return u


def gen_two_lines(src):
    """A point u' of a drawn kind (generic, a zero coordinate, two zeros, a coordinate point e_z, at infinity), a
    pair x1 < x2 of line indices (the coordinate point is drawn as e_z for the pair's third index z in half the
    coordinate-point draws, so that both directions occur), and random u, u'' for the four-equation block."""
    kind = _POINT_KINDS[draw_int(src, 0, len(_POINT_KINDS) - 1)]
    pair = ((0, 1), (0, 2), (1, 2))[draw_int(src, 0, 2)]
    u1 = _draw_point(src, kind)
    if kind == "coordinate-point" and draw_int(src, 0, 1):
        z = 3 - pair[0] - pair[1]
        u1 = unit(z) * draw_int(src, 1, 5)
    return {"u1": u1, "pair": pair, "kind": kind, "u": _draw_point(src, "generic"), "u2": _draw_point(src, "generic")}


def _columns(u, pair) -> Matrix:
    L = lines_through(u)
    return Matrix.from_columns([L.col(pair[0]), L.col(pair[1])])


@checks("hartley-mundy/section-5.3.4/two-of-three-lines", _src("§5:3.4", "Choosing equations"), "text claim",
        generate=gen_two_lines, default_instances=40, directions={"if": 10, "only_if": 4})
def check_two_lines(inst) -> Outcome:
    """Selecting just two lines through u' (two values of x in lambda'_{qx} = u'^j eps_{jqx}), the two columns are not
    orthogonal and the 3x2 matrix does not have equal singular values (in general), and may be nearly rank-deficient;
    with all three choices of x the matrix is skew-symmetric with two equal singular values.

    iff: the 3x2 matrix N of columns x1, x2 has equal singular values (N^T N = c I) <=> u'^{x1} = u'^{x2} = 0; with
    the exact identities behind it: column inner product -u'^{x1} u'^{x2}, squared norms |u'|^2 - (u'^x)^2,
    det N^T N = (u'^z)^2 |u'|^2 (rank 2 iff u'^z != 0); the four equations of the pair (rows u (x) N' (x) N'')
    have A A^T = |u|^2 (N'^T N') (x) (N''^T N''): equal singular values iff both Gram matrices are scalar; the full
    3x3 matrix is skew with (L L^T)^2 = |u'|^2 L L^T."""
    u1, (x1, x2), u, u2 = inst["u1"], inst["pair"], inst["u"], inst["u2"]
    z = 3 - x1 - x2
    N = _columns(u1, (x1, x2))
    G = N.T @ N
    n2 = u1.dot(u1)
    equal = G[0, 1] == 0 and G[0, 0] == G[1, 1]
    out = iff(equal, u1[x1] == 0 and u1[x2] == 0, "equal singular values vs u'^x1 = u'^x2 = 0",
              {"kind": inst["kind"], "pair": [x1 + 1, x2 + 1], "gram": G})
    parts = Parts()
    parts.add("inner product -u'^x1 u'^x2", G[0, 1] == -u1[x1] * u1[x2])
    parts.add("squared norms |u'|^2 - (u'^x)^2", G[0, 0] == n2 - u1[x1] ** 2 and G[1, 1] == n2 - u1[x2] ** 2)
    parts.add("det N^T N = (u'^z)^2 |u'|^2, rank 2 iff u'^z != 0",
              G.det() == u1[z] ** 2 * n2 and (N.rank() == 2) == (u1[z] != 0))
    N2 = _columns(u2, (x1, x2))
    rows = Matrix.from_rows([Vector([u[i] * N[q, a] * N2[r, b] for i in range(3) for q in range(3) for r in range(3)])
                             for a in range(2) for b in range(2)])
    G2 = N2.T @ N2
    kron = Matrix([[G[a, c] * G2[b, d] * u.dot(u) for c in range(2) for d in range(2)] for a in range(2)
                   for b in range(2)])
    parts.add("four equations: A A^T = |u|^2 (N'^T N') (x) (N''^T N'')", rows @ rows.T == kron)
    L = lines_through(u1)
    LLt = L @ L.T
    parts.add("all three lines: skew, (L L^T)^2 = |u'|^2 L L^T", L.T == -L and LLt @ LLt == LLt * n2)
    if not parts.ok:
        return parts.outcome(direction=out.direction)
    return out


# ---------------------------------------------------------------------------------------------------------------
# the recommended method: Householder lines
# ---------------------------------------------------------------------------------------------------------------

def householder(w: Vector) -> Matrix:
    """The Householder matrix h = I - 2 v v^T / (v^T v), v = w - e_3, for a unit vector w (h = I if w = e_3): symmetric,
    orthogonal, with w^T h = e_3^T (exact for rational unit w)."""
    e3 = unit(2)
    v = w - e3
    if v.is_zero():
        return Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    vv = v.dot(v)
    return Matrix([[(1 if i == j else 0) - 2 * v[i] * v[j] / vv for j in range(3)] for i in range(3)])


def _rational_unit(src) -> Vector:
    """A random rational unit vector: a column of an exact rational rotation."""
    from ....generate import rotation

    R = rotation(src, 4)
    return R.col(draw_int(src, 0, 2)) * (1 if draw_int(src, 0, 1) else -1)


def gen_householder(src):
    """Three generic cameras, re-coordinatised in each image (P_v -> G_v P_v, G_v invertible) so that the world point
    X projects to a rational unit vector w_v; the image points are k_v w_v with random rational scales k_v (|u_v| =
    |k_v|, not 1 in most draws)."""
    while True:
        cams = generic_cameras(src, 3)
        X = world_point(src, cams)
        new, pts = [], []
        for P in cams:
            v = P.matrix @ X
            w = _rational_unit(src)
            if v.dot(w) == 0:
                break
            G = Matrix([[(1 if i == j else 0) + (w[i] - v[i]) * v[j] / v.dot(v) for j in range(3)] for i in range(3)])
            new.append(Camera(G @ P.matrix))
            k = fmpq(draw_int(src, 1, 5), draw_int(src, 1, 3)) * (1 if draw_int(src, 0, 1) else -1)
            pts.append(w * k)
        if len(new) == 3:
            return {"cameras": new, "X": X, "points": pts}


def _norm(u: Vector) -> fmpq:
    """|u| for a vector of rational norm (exact square root of |u|^2)."""
    from ....estimation.line_fit import rational_sqrt

    r = rational_sqrt(u.dot(u))
    if r is None:
        raise ValueError(f"|u|^2 = {u.dot(u)} is not a rational square")
    return r


def _four(u: Vector, H1: Matrix, H2: Matrix) -> Matrix:
    """The four equations u^i h'_{qx} h''_{ry} T_i^{qr}, x, y = 1, 2 (rows; 27 columns)."""
    return Matrix.from_rows([Vector([u[i] * H1[q, x] * H2[r, y] for i in range(3) for q in range(3) for r in range(3)])
                             for x in range(2) for y in range(2)])


def printed_householder(inst) -> Outcome:
    """1. Find Householder matrix h'_{qx} and h''_{ry} such that u'^q h'_{qx} = delta_{3x} and u''^r h'_{ry} =
    delta_{3y}. ... 3. The formula u^i h'_{qx} h''_{ry} T_i^{qr} = 0_{xy} for x, y = 1, 2 gives a set of four
    orthonormal equations.

    As printed, on the instance's (unnormalised) points: step 1 needs an orthogonal h' with u'^T h' = e_3^T (and h''
    for u''), which exists iff |u'| = 1 (|u'^T h| = |u'|); step 3 says the four equations are orthonormal, i.e.
    A A^T = I, which (by the corrected check) holds iff |u| = 1.  ok iff all three hold."""
    u, u1, u2 = inst["points"]
    norms = [u.dot(u), u1.dot(u1), u2.dot(u2)]
    ok = all(n == 1 for n in norms)
    return Outcome(ok, "the points have unit norm" if ok else
                   f"|u|^2, |u'|^2, |u''|^2 = {', '.join(str(n) for n in norms)}: no orthogonal h maps u' to e_3 "
                   "unless |u'| = 1, and the four equations have norm |u|, not 1", {"squared_norms": norms})


def witness_householder():
    from ....generate import RandomSource

    inst = gen_householder(RandomSource(seed=534))
    inst["points"] = [p * 2 for p in inst["points"]]
    return inst


@checks("hartley-mundy/section-5.3.4/householder-equations", _src("§5:3.4", "Recommended method"), "algorithm",
        generate=gen_householder, default_instances=15,
        erratum=Erratum(corrected="Scale u', u'' (and u) to unit length first: then h' = I - 2 v v^T / v^T v (v = "
                                  "u'/|u'| - e_3) is orthogonal with (u'/|u'|)^T h' = e_3^T, its first two columns "
                                  "are orthonormal lines through u', and the four equations satisfy A A^T = |u|^2 I "
                                  "(orthonormal for |u| = 1).",
                        errata_id="E122 seed 002 §5:3.4 recommended method: the points must be scaled to unit length",
                        kind="reading", printed_check=printed_householder, witness=witness_householder))
def check_householder(inst) -> Outcome:
    """Given u <-> u' <-> u'': find Householder matrices h', h'' with u'^q h'_{qx} = delta_{3x}, u''^r h''_{ry} =
    delta_{3y}; for x, y = 1, 2 set lambda'_{qx} = h'_{qx}, lambda''_{ry} = h''_{ry}; then u^i lambda'_{qx}
    lambda''_{ry} T_i^{qr} = 0_{xy} (x, y = 1, 2) is a set of four orthonormal equations in the entries of T.

    The corrected method, exactly (the instance's points have rational norms): for w = u'/|u'| (and u''), h is
    symmetric, orthogonal, w^T h = e_3^T; its columns 1, 2 are lines through u' (h_{.x} . u' = 0) and orthonormal;
    the four equations A have A A^T = |u|^2 I_4 (independent, orthogonal, norm |u|; orthonormal for u scaled to
    unit length), and T of the cameras satisfies them."""
    u, u1, u2 = inst["points"]
    T = trifocal_tensor(*inst["cameras"])
    parts = Parts()
    Hs = []
    for name, p in (("u'", u1), ("u''", u2)):
        w = p / _norm(p)
        H = householder(w)
        Hs.append(H)
        I3 = Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
        parts.add(f"{name}: h symmetric orthogonal with w^T h = e_3^T", H == H.T and H @ H.T == I3 and
                  Matrix.from_rows([w]) @ H == Matrix([[0, 0, 1]]))
        parts.add(f"{name}: columns 1, 2 are orthonormal lines through the point",
                  all(H.col(x).dot(p) == 0 for x in range(2)) and H.col(0).dot(H.col(1)) == 0)
    A = _four(u, *Hs)
    I4 = Matrix([[1 if i == j else 0 for j in range(4)] for i in range(4)])
    parts.add("A A^T = |u|^2 I_4", A @ A.T == I4 * u.dot(u))
    parts.add("scaled to |u| = 1: orthonormal (A A^T = I)", (lambda B: B @ B.T == I4)(_four(u / _norm(u), *Hs)))
    parts.add("T satisfies the four equations", (A @ T.flat()).is_zero())
    return parts.outcome(squared_norms=[u.dot(u), u1.dot(u1), u2.dot(u2)])


# ---------------------------------------------------------------------------------------------------------------
# the condition of the equations (float statistic)
# ---------------------------------------------------------------------------------------------------------------

def conditioning(seed: int, configurations: int) -> dict:
    """For ``configurations`` seeded noise-free configurations (the 600 x 600 rig of :mod:`._scenes`, 7 to 12
    points), the condition sigma_1 / sigma_26 of the design matrix with nine (5.29), four (5.11) and four Householder
    equations per point, in normalised coordinates (§5:2.5) and in raw pixels; returns the ratios per configuration."""
    import numpy as np

    from ....floating import three_view as tv
    from ._scenes import synthetic_scene

    out = {"normalised": [], "raw": []}
    for c in range(configurations):
        n = 7 + c % 6
        pts, _ = synthetic_scene(10 ** 5 * seed + c, n, 0).pixels()
        for mode in out:
            Ns = [tv.normalising_transform(pts[:, v]) if mode == "normalised" else np.eye(3) for v in range(3)]
            ph = np.array([[Ns[v] @ np.append(pts[p, v], 1.0) for v in range(3)] for p in range(n)])
            cond = {k: tv.condition_number(tv.design(ph, [], k), 26) for k in ("9", "4", "householder")}
            out[mode].append({"four_over_nine": cond["4"] / cond["9"],
                              "householder_over_nine": cond["householder"] / cond["9"], "nine": cond["9"]})
    return out


def _median(xs):
    xs = sorted(xs)
    return (xs[(len(xs) - 1) // 2] + xs[len(xs) // 2]) / 2


def _conclusions(data, parts: Parts) -> None:
    for mode, factor in (("normalised", 1.3), ("raw", 10.0)):
        r4 = [d["four_over_nine"] for d in data[mode]]
        rh = [d["householder_over_nine"] for d in data[mode]]
        better = sum(r > 1 for r in r4) / len(r4)
        parts.add(f"{mode}: nine equations better conditioned than four in at least 80 % of the configurations",
                  better >= 0.8)
        parts.add(f"{mode}: substantially (median cond(4) / cond(9) >= {factor:g})", _median(r4) >= factor)
        parts.add(f"{mode}: the four Householder equations as good as the nine (median ratio <= 1)",
                  _median(rh) <= 1)
        parts.evidence[mode] = {"median_cond4_over_cond9": round(_median(r4), 3), "min_cond4_over_cond9":
                                round(min(r4), 3), "fraction_nine_better": round(better, 3),
                                "median_householder_over_nine": round(_median(rh), 3),
                                "median_cond9": round(_median([d["nine"] for d in data[mode]]), 3)}


def gen_conditioning(src):
    return {"seed": src.integer(0, 10 ** 6), "configurations": 12}


@checks("hartley-mundy/section-5.3.4/condition-number", _src("§5:3.4", "Choosing equations"), "text claim",
        generate=gen_conditioning, default_instances=1)
def check_conditioning(inst) -> Outcome:
    """Numerical examples show that the condition (sigma_1 / sigma_n, n the number of linearly independent equations) of
    the equations derived from several point correspondences is substantially better when all 9 equations are included
    for each correspondence; the four Householder equations are the alternative.

    Float statistic over seeded noise-free configurations (n = 26: 7 or more exact correspondences): in at least
    80 % of the configurations the nine equations give a smaller condition than the four (5.11) (not in all: one
    drawn configuration had ratio 0.968 in normalised coordinates; the text's claim is about typical examples);
    substantially: median
    cond(4) / cond(9) >= 1.3 in normalised coordinates and >= 10 in raw pixels (there the two lines (5.11) through
    u' are nearly parallel: their Gram determinant is |u'|^2 against column norms ~|u'|^2 each); the four Householder
    equations are at least as good as the nine (median ratio <= 1)."""
    parts = Parts({"configurations": inst["configurations"]})
    _conclusions(conditioning(inst["seed"], inst["configurations"]), parts)
    return parts.outcome()


def report_conditioning(seed: int = 0, configurations: int = 200) -> None:
    """Print the full-size conditioning study (examples/part5_experiments.py)."""
    data = conditioning(seed, configurations)
    parts = Parts()
    _conclusions(data, parts)
    print(f"seed 002 §5:3.4 choosing equations: {configurations} noise-free configurations (7-12 points), condition "
          "sigma_1 / sigma_26")
    for mode in data:
        print(f"  {mode}: {parts.evidence[mode]}")
    print("  conclusions: " + ("hold" if parts.ok else "FAIL: " + "; ".join(parts.failed)))
