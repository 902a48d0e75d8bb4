"""Seed 002 Part III §3:3: the algebraic approach (Carlsson's double algebra) — (3.14), the image form of (3.7),
the six-point invariant (3.15), (3.16), and the count of invariants obtained this way.

Extraction notes (not errata): (3.16) is printed "I = (x_1, ..., x_6) = ..." for I(x_1, ..., x_6) with primes and
transposes doubled; "This formula will be proven later in this report (section 3:3)" refers to §5:3.1, where
(5.19)-(5.23) prove it (claim ``hartley-mundy/equation-5.23``).
"""

from __future__ import annotations

from itertools import combinations

from ...invariants import double_algebra as da
from ...invariants import four_lines as fl
from ...invariants import six_points as sp
from ...invariants.dual import jacobian
from ...numbers import Vector, projectively_equal
from ...tensors import fundamental_matrix
from ..base import Erratum, Outcome, Source, checks
from . import _part3_instances as gi

S = "§3:3"


def _src(number: str) -> Source:
    return Source("002", S, number)


def gen_lines_two_views(src) -> dict:
    import exactchiral.generate as gen

    A, B = gi.two_cameras(src)

    def draw():
        ls = gi.patterned_lines(src, src.choice(("generic", "generic", "one-meets-two")))
        ims = [gi.images_of_line([A, B], l) for l in ls]
        if any(m.is_zero() for pair in ims for m in pair):
            return None
        return {"P": A, "P2": B, "lines": ls, "images": ims, "scales": [gi.nonzero_rational(src) for _ in range(8)]}
    return gen._retry(draw, "four lines not through a centre", src)


@checks("hartley-mundy/equation-3.14", _src("(3.14)"), "text claim", generate=gen_lines_two_views, default_instances=10,
        proof="hartley_mundy_equation_3_14", expected="proved")
def check_3_14(inst) -> Outcome:
    """For four lines seen as l_i <-> l'_i in two views, with u_ij = l_i x l_j and u'_ij = l'_i x l'_j, |l_i l_j| = k
    u'_ij^T F u_ij with a constant k (Carlsson).

    With F = (5.19)(P, P') and each 3-D line given by its back-projected planes (P^T l_i, P'^T l'_i) in the order
    of (3.3), |l_i l_j| = -u'_ij^T F u_ij for all six pairs (k = -1), also after rescaling every image line by a
    random factor (both sides are linear in each image line)."""
    P, P2 = inst["P"].matrix, inst["P2"].matrix
    F = fundamental_matrix(inst["P"], inst["P2"])
    im = inst["images"]
    sc = inst["scales"]
    l1 = [pair[0] * sc[k] for k, pair in enumerate(im)]
    l2 = [pair[1] * sc[4 + k] for k, pair in enumerate(im)]
    bad = []
    for i, j in combinations(range(4), 2):
        lhs = da.plane_pair_bracket(P, P2, l1[i], l1[j], l2[i], l2[j])
        rhs = da.carlsson_bracket(F, l1[i], l1[j], l2[i], l2[j])
        if lhs != -rhs:
            bad.append((i + 1, j + 1, lhs, rhs))
    return Outcome(not bad, f"pairs {bad[:2]}: |l_i l_j| != -u'^T F u" if bad else "", {"k": -1})


@checks("hartley-mundy/section-3.3/image-invariant", _src("image form of (3.7)"), "text claim",
        generate=gen_lines_two_views, default_instances=10)
def check_image_invariant(inst) -> Outcome:
    """The invariant (3.7) can be written entirely in image coordinates and F: I = (u'12^T F u12 u'34^T F u34, u'13^T F
    u13 u'24^T F u24, u'14^T F u14 u'23^T F u23).

    The image formula (with F from (5.19), image lines and F rescaled at random) is proportional to (3.7)
    computed from the 3-D lines' points (nonzero unless the configuration is degenerate)."""
    F = fundamental_matrix(inst["P"], inst["P2"]) * inst["scales"][0]
    l1 = [pair[0] * inst["scales"][k] for k, pair in enumerate(inst["images"])]
    l2 = [pair[1] * inst["scales"][4 + k] for k, pair in enumerate(inst["images"])]
    Ii = da.image_invariant_vector(F, l1, l2)
    I3 = fl.invariant_vector(inst["lines"])
    ok = projectively_equal(Ii, I3)
    return Outcome(ok, "" if ok else f"image I {Ii} vs 3-D I {I3}", {"I": fl.normalised(I3)})


def gen_six_two_views(src) -> dict:
    A, B = gi.two_cameras(src)
    return {"P": A, "P2": B, "points": gi.points(src, 6), "H": gi.homography(src)}


def printed_3_15(inst) -> Outcome:
    """I_1(l12, l45, l13, l46) = |l12 l45||l13 l46| / (|l12 l46||l13 l45|) (3.15)

    As printed: I_1(l12, l45, l13, l46) (by (3.4)) equals |l12 l45||l13 l46| / (|l12 l46||l13 l45|)."""
    lhs, rhs = da.printed_I1_315(inst["points"]), da.six_point_ratio_315(inst["points"])
    ok = lhs is not None and lhs == rhs
    return Outcome(ok, "" if ok else f"I_1(l12, l45, l13, l46) = {lhs} (denominator |l12 l13||l45 l46| = 0) while "
                   f"the printed ratio is {rhs}", {"I1_printed_arguments": lhs, "ratio": rhs})


@checks("hartley-mundy/equation-3.15", _src("(3.15)"), "text claim", generate=gen_six_two_views, default_instances=10,
        erratum=Erratum(
            corrected="The ratio is I_2(l12, l45, l13, l46) of (3.5) (= I_1(l12, l45, l46, l13)); I_1 with the "
                      "printed argument order has the denominator |l12 l13||l45 l46| = 0.  The ratio is invariant and "
                      "equals b/c for the sixth point's frame coordinates (a : b : c : d).",
            errata_id="E92 seed 002 (3.15)", kind="typo", printed_check=printed_3_15,
            witness=lambda: {"points": [Vector(v) for v in ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1],
                                                            [1, 1, 1, 1], [1, 2, 3, 4])]}))
def check_3_15(inst) -> Outcome:
    """For six points and l_ij the line x_i x_j, I_1(l12, l45, l13, l46) = |l12 l45||l13 l46| / (|l12 l46||l13 l45|) is
    a projective invariant.

    The corrected statement: the ratio equals I_2(l12, l45, l13, l46) and I_1(l12, l45, l46, l13), is unchanged
    by a collineation, and equals b/c."""
    pts = inst["points"]
    L = da.six_point_lines(pts)
    r = da.six_point_ratio_315(pts)
    i2 = fl.I2([L[1, 2], L[4, 5], L[1, 3], L[4, 6]])
    i1 = fl.I1([L[1, 2], L[4, 5], L[4, 6], L[1, 3]])
    moved = da.six_point_ratio_315([inst["H"] @ p for p in pts])
    y = sp.frame_coordinates(pts)
    bc = None if y[2] == 0 else y[1] / y[2]
    ok = r == i2 == i1 == moved == bc
    return Outcome(ok, "" if ok else f"ratio {r}, I2 {i2}, I1 reordered {i1}, moved {moved}, b/c {bc}",
                   {"ratio": r, "b_over_c": bc})


@checks("hartley-mundy/equation-3.16", _src("(3.16)"), "text claim", generate=gen_six_two_views, default_instances=10)
def check_3_16(inst) -> Outcome:
    """The six-point invariant (3.15) in image coordinates: with u_{ij:kl} = (u_i x u_j) x (u_k x u_l), I(x_1..x_6) =
    [u'_{12:45}^T F u_{12:45} u'_{13:46}^T F u_{13:46}] / [u'_{12:46}^T F u_{12:46} u'_{13:45}^T F u_{13:45}] (formula
    (30) of Carlsson).

    (3.16) from the images (F by (5.19), image points rescaled) equals (3.15) computed from the 3-D points."""
    A, B = inst["P"], inst["P2"]
    us = [(A.matrix @ x) * (k + 2) for k, x in enumerate(inst["points"])]
    vs = [(B.matrix @ x) * (3 - k if k != 3 else 7) for k, x in enumerate(inst["points"])]
    F = fundamental_matrix(A, B)
    v16 = da.six_point_ratio_316(F, us, vs)
    v15 = da.six_point_ratio_315(inst["points"])
    ok = v16 == v15 and v15 is not None
    return Outcome(ok, "" if ok else f"(3.16) {v16} vs (3.15) {v15}", {"value": v15})


def _all_ratios(x):
    """The ratios |l_ij l_lm||l_ik l_ln| / (|l_ij l_ln||l_ik l_lm|) for the choices i; j < k | l; m < n of
    (3.15)'s shape over the six points (i < l, {i, j, k} and {l, m, n} partitioning the six points)."""
    pts = [x[t:t + 4] for t in range(0, 24, 4)]
    table = sp.bracket_table(pts)  # |l_ij l_lm| = [i j l m]: the 15 brackets, computed once
    b = lambda *idx: sp.signed_bracket(table, idx)  # noqa: E731
    out = []
    for i in range(6):
        for l in range(i + 1, 6):
            rest = [k for k in range(6) if k not in (i, l)]
            for j, k in combinations(rest, 2):
                m, n = [r for r in rest if r not in (j, k)]
                out.append(b(i, j, l, m) * b(i, k, l, n) / (b(i, j, l, n) * b(i, k, l, m)))
    return out


@checks("hartley-mundy/section-3.3/six-point-count", _src("after (3.16)"), "text claim", generate=gen_six_two_views,
        default_instances=3)
def check_count(inst) -> Outcome:
    """Since l12, l13 meet (in x_1) and l45, l46 meet (in x_4), the four lines of (3.15) carry only one invariant; other
    ways of joining the points give more, three independent invariants of six points in total.

    The vector (3.7) of (l12, l45, l13, l46) has its middle component |l12 l13||l45 l46| = 0 and the other two
    nonzero (one ratio); the 60 ratios of (3.15)'s shape over all choices of the two meeting pairs have Jacobian
    rank 3 in the 24 coordinates."""
    L = da.six_point_lines(inst["points"])
    I = fl.invariant_vector([L[1, 2], L[4, 5], L[1, 3], L[4, 6]])
    one = I[1] == 0 and I[0] != 0 and I[2] != 0
    x = [c for p in inst["points"] for c in p]
    r = jacobian(_all_ratios, x).rank()
    ok = one and r == 3
    return Outcome(ok, "" if ok else f"I = {I}, rank {r}", {"I": I, "jacobian_rank": r})
