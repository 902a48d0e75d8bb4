"""Seed 002 Part III §3:1.1: invariants of six points of P^3 and five points of P^2 — the frame coordinates, the
pencil cross ratios, the twisted cubic and the conic, their equality and independence, and footnote 5.

Independence is an exact Jacobian rank (dual numbers) of the invariants as functions of the 24 (or 15)
coordinates of the points; equality of two formulations is an identity at every instance, computed by two
different algorithms (e.g. the frame vs brackets in the original coordinates).  The twisted cubic's uniqueness
is cited from [60] and not checked; its existence, degree, the net of quadrics through it and its parameters are.
"""

from __future__ import annotations

from itertools import combinations

from ...invariants import six_points as sp
from ...invariants.brackets import bracket
from ...invariants.degenerate import DegenerateConfiguration, rank_of
from ...invariants.dual import jacobian, jacobian_rank
from ...invariants.normal_curves import (quadric_value, quadrics_through, rational_normal_curve)
from ...numbers import Matrix, Vector, projectively_equal
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from .._shapes import degenerate
from . import _part3_instances as gi

S = "§3:1.1"


def _src(number: str) -> Source:
    return Source("002", S, number)


def _flat(points) -> list:
    return [c for p in points for c in p]


def _unflat(x, dim: int) -> list:
    return [x[k:k + dim] for k in range(0, len(x), dim)]


def gen_six(src) -> dict:
    pts = gi.points(src, 6)
    H = gi.homography(src)
    scales = [gi.nonzero_rational(src) for _ in range(6)]
    return {"points": pts, "H": H, "scales": scales, "line": gi.line(src), "line2": gi.line(src)}


def _moved(inst) -> list:
    return [(inst["H"] @ p) * s for p, s in zip(inst["points"], inst["scales"])]


def _cramer(cols: list, b) -> list:
    """The solution z of [cols] z = b by Cramer's rule (4 columns), with + - * / only (for dual numbers):
    z_i = [cols with column i replaced by b] / [cols]."""
    d = bracket(*cols)
    return [bracket(*(cols[:i] + [b] + cols[i + 1:])) / d for i in range(4)]


def _frame_affine(x, k: int = 3):
    """The frame coordinates in the affine chart y_k = 1 (the three ratios y_i / y_k), computed with + - * / only
    (for dual numbers): B = [x1..x4] diag(lambda), lambda = [x1..x4]^{-1} x5 by Cramer's rule, y = B^{-1} x6 by
    Cramer's rule as well."""
    pts = _unflat(x, 4)
    cols = list(pts[:4])
    lam = _cramer(cols, pts[4])
    B = [[cols[j][r] * lam[j] for r in range(4)] for j in range(4)]  # columns of B
    y = _cramer(B, pts[5])
    return [y[i] / y[k] for i in range(4) if i != k]


@checks("hartley-mundy/section-3.1.1/frame-invariants", _src("frame coordinates of the sixth point"), "text claim",
        generate=gen_six, default_instances=8, float_check=lambda inst: float_frame(inst))
def check_frame(inst) -> Outcome:
    """In the frame in which the first five points are e_1, e_2, e_3, e_4 and (1, 1, 1, 1), the coordinates of the sixth
    point give three independent projective invariants of the six points.

    The frame matrix B (B e_i ≈ x_i, B (1,1,1,1) ≈ x_5) is re-checked; the coordinates B^{-1} x_6 are the
    same for H x_i with every point rescaled; the chart (y1/y4, y2/y4, y3/y4) has Jacobian rank 3 in the 24
    coordinates."""
    pts = inst["points"]
    B = sp.frame_matrix(pts)
    e = [Vector([int(r == c) for r in range(4)]) for c in range(4)] + [Vector([1, 1, 1, 1])]
    frame_ok = all(projectively_equal(B @ v, p) for v, p in zip(e, pts[:5]))
    y = sp.frame_coordinates(pts)
    y2 = sp.frame_coordinates(_moved(inst))
    k = next(i for i in range(4) if y[i] != 0)
    rank = jacobian_rank(lambda v: _frame_affine(v, k), _flat(pts))
    ok = frame_ok and y == y2 and rank == 3
    return Outcome(ok, "" if ok else f"frame {frame_ok}, invariant {y == y2}, rank {rank}",
                   {"frame_coordinates": y, "after_collineation": y2, "jacobian_rank": rank})


def float_frame(inst) -> FloatOutcome:
    from ...invariants import floating as fl

    y = sp.frame_coordinates(inst["points"]).to_numpy()
    yf = fl.frame_coordinates([p.to_numpy() for p in inst["points"]])
    err = float(abs(yf - y).max() / max(1.0, abs(y).max()))
    return FloatOutcome(err < 1e-9, f"relative error {err:.2e}")


@checks("hartley-mundy/section-3.1.1/pencil-cross-ratio", _src("pencil of planes"), "text claim", generate=gen_six,
        default_instances=12)
def check_pencil(inst) -> Outcome:
    """For base points x_0, x_1, the four planes through the line x_0 x_1 and x_2, .., x_5 have a cross ratio, equal to
    the cross ratio of the points where any line skew to x_0 x_1 meets them; it is a projective invariant of the six
    points.

    For every base pair: the bracket formula [ijk1k2][ijk3k4]/([ijk1k3][ijk2k4]) equals the cross ratio of
    the intersection points with two random lines (skew to the axis), and is unchanged by H and rescaling."""
    pts = inst["points"]
    crs = sp.pencil_cross_ratios(pts)
    moved = sp.pencil_cross_ratios(_moved(inst))
    bad = []
    for i, j in combinations(range(6), 2):
        ks = [k for k in range(6) if k not in (i, j)]
        key = sp.pencil_key(i, j, ks)
        for ln in (inst["line"], inst["line2"]):
            if rank_of([pts[i], pts[j], ln[0], ln[1]]) < 4:
                continue  # not skew to the axis: the seed's hypothesis fails for this line
            v = sp.pencil_cross_ratio_via_line(pts, i, j, ks, ln)
            if v != crs[key]:
                bad.append((key, "line", v, crs[key]))
        if moved[key] != crs[key]:
            bad.append((key, "collineation", moved[key], crs[key]))
    return Outcome(not bad, f"{bad[:2]}" if bad else "", {"cross_ratios": crs})


def _pencils_affine(x):
    return sp.pencil_cross_ratios_from(_unflat(x, 4))


@checks("hartley-mundy/section-3.1.1/three-invariants", _src("equality and independence"), "text claim",
        generate=gen_six, default_instances=4)
def check_three(inst) -> Outcome:
    """The frame coordinates and the pencil cross ratios describe the same invariants: each family has exactly three
    independent members, and together they still have three.

    Exact Jacobian ranks at the drawn configuration: frame chart 3, the 15 pencil cross ratios 3, both
    together 3 (so each family is a function of the other near the configuration)."""
    x = _flat(inst["points"])
    y = sp.frame_coordinates(inst["points"])
    if y[3] == 0 or any(v is None for v in sp.pencil_cross_ratios(inst["points"]).values()):
        return degenerate("a chart or a cross ratio is undefined here")
    J_frame, J_pencil = jacobian(_frame_affine, x), jacobian(_pencils_affine, x)
    r_frame, r_pencil = J_frame.rank(), J_pencil.rank()
    r_both = Matrix.from_rows(J_frame.rows() + J_pencil.rows()).rank()
    ok = (r_frame, r_pencil, r_both) == (3, 3, 3)
    return Outcome(ok, "" if ok else f"ranks frame {r_frame}, pencils {r_pencil}, together {r_both}",
                   {"rank_frame": r_frame, "rank_pencils": r_pencil, "rank_together": r_both})


def _chord_parameter(pts, k, fixed, chord):
    """The parameter of point k with the points ``fixed`` at 0, 1, infinity, from the pencil about the chord
    through two other points of the curve: [c1 c2 k f1][c1 c2 f2 f3] / ([c1 c2 k f3][c1 c2 f2 f1])."""
    f1, f2, f3 = fixed
    c1, c2 = chord
    b = lambda p, q: bracket(pts[c1], pts[c2], pts[p], pts[q])  # noqa: E731
    den = b(k, f3) * b(f2, f1)
    return None if den == 0 else b(k, f1) * b(f2, f3) / den


@checks("hartley-mundy/section-3.1.1/twisted-cubic", _src("twisted cubic"), "text claim", generate=gen_six,
        default_instances=8)
def check_twisted_cubic(inst) -> Outcome:
    """Six points in general position lie on a twisted cubic, which can be parametrised so that three of the points have
    parameters 0, 1 and infinity; the parameters alpha, beta, gamma of the other three are (independent) projective
    invariants of the six points.

    The curve B X(theta) (:mod:`exactchiral.invariants.normal_curves`) passes through the six points, has a
    rank-4 coefficient matrix (a twisted cubic, not in a plane) and lies on a net (dimension 3) of the four
    quadrics through the points; with points 1, 2, 3 at 0, 1, infinity, the parameters of points 4, 5, 6 equal
    the cross ratios of the planes through the chord of the two other points (computed from brackets in the
    original coordinates: Chasles), are unchanged by H and rescaling, and have Jacobian rank 3."""
    pts = inst["points"]
    try:
        curve = rational_normal_curve(pts)
    except DegenerateConfiguration as e:
        return degenerate(e)
    on = curve.on_curve()
    rank = curve.coefficients().rank()
    qs = quadrics_through(pts)
    M = Matrix([[quadric_value(q, curve(k, 1)) for k in range(7)] for q in qs])
    net = len(qs) - M.rank()
    params = curve.parameters()
    chords = {k: _chord_parameter(pts, k, (0, 1, 2), [c for c in (3, 4, 5) if c != k]) for k in (3, 4, 5)}
    moved = rational_normal_curve(_moved(inst)).parameters()
    jr = jacobian_rank(lambda v: [_chord_parameter(_unflat(v, 4), k, (0, 1, 2), [c for c in (3, 4, 5) if c != k])
                                  for k in (3, 4, 5)], _flat(pts))
    ok = all(on) and rank == 4 and len(qs) == 4 and net == 3 and params == chords and moved == params and jr == 3
    return Outcome(ok, "" if ok else f"on curve {on}, rank {rank}, quadrics {len(qs)}, net {net}, params {params} "
                   f"vs chords {chords}, moved {moved}, jacobian rank {jr}",
                   {"parameters": {f"point {k + 1}": v for k, v in params.items()}, "coefficient_rank": rank,
                    "quadrics_through_points": len(qs), "net_containing_curve": net, "jacobian_rank": jr})


def gen_five(src) -> dict:
    pts = gi.points(src, 5, dim=3)
    import exactchiral.generate as gen

    H = gen.invertible_matrix(src, 3, 4)
    return {"points": pts, "H": H, "scales": [gi.nonzero_rational(src) for _ in range(5)]}


def _moved5(inst) -> list:
    return [(inst["H"] @ p) * s for p, s in zip(inst["points"], inst["scales"])]


def _planar_pencils(x):
    pts = _unflat(x, 3)
    return [sp.planar_pencil_cross_ratio(pts, i, [k for k in range(5) if k != i]) for i in range(5)]


@checks("hartley-mundy/section-3.1.1/planar-pencil", _src("5 points in a plane"), "text claim", generate=gen_five,
        default_instances=10)
def check_planar_pencil(inst) -> Outcome:
    """For five points of P^2, joining one of them, x_0, to the other four gives four lines whose cross ratio is a
    projective invariant of the five points (two of them are independent).

    The five pencil cross ratios are unchanged by a random 3x3 H and rescaling, equal the cross ratio of the
    points where a line meets the four joining lines, and have Jacobian rank 2 in the 15 coordinates."""
    pts = inst["points"]
    crs = sp.planar_pencil_cross_ratios(pts)
    moved = sp.planar_pencil_cross_ratios(_moved5(inst))
    # the four lines x_i x_k meet the line through two fixed points (1, 2, 3) and (3, -1, 2) at l_k x m
    m = Vector([1, 2, 3]).cross(Vector([3, -1, 2]))
    via = {}
    from ...invariants.brackets import collinear_cross_ratio

    for i in range(5):
        ks = [k for k in range(5) if k != i]
        meets = [pts[i].cross(pts[k]).cross(m) for k in ks]
        if any(v.is_zero() for v in meets) or rank_of([pts[i], Vector([1, 2, 3]), Vector([3, -1, 2])]) < 3:
            continue
        via[sp.pencil_key(i, i, ks, planar=True)] = collinear_cross_ratio(*meets)
    r = jacobian_rank(_planar_pencils, _flat(pts))
    bad = [k for k in crs if moved[k] != crs[k]] + [k for k, v in via.items() if v != crs[k]]
    ok = not bad and r == 2
    return Outcome(ok, "" if ok else f"differ at {bad}, rank {r}", {"cross_ratios": crs, "jacobian_rank": r})


@checks("hartley-mundy/section-3.1.1/conic-parameters", _src("conic through 5 points"), "text claim", generate=gen_five,
        default_instances=10)
def check_conic(inst) -> Outcome:
    """Five points in general position in the plane define a unique conic; parametrised with three of the points at 0, 1
    and infinity, the parameters alpha, beta of the other two are independent invariants of the five points.

    The conics through the points form a one-dimensional space (unique conic); the parametrised curve
    B X(theta) lies on it (Q(X(theta)), of degree 4, vanishes at 5 parameter values) and passes through the
    points; alpha, beta (points 1, 2, 3 at 0, 1, infinity) equal the cross ratios of the lines from a fourth point
    of the conic (Steiner), are unchanged by H and rescaling, and have Jacobian rank 2."""
    pts = inst["points"]
    try:
        curve = rational_normal_curve(pts)
    except DegenerateConfiguration as e:
        return degenerate(e)
    conics = quadrics_through(pts)
    on_conic = len(conics) == 1 and all(quadric_value(conics[0], curve(k, 1)) == 0 for k in range(5))
    params = curve.parameters()

    def steiner(x, k):
        p = _unflat(x, 3)
        o = [c for c in (3, 4) if c != k][0]
        b = lambda u, v: bracket(p[o], p[u], p[v])  # noqa: E731
        den = b(k, 2) * b(1, 0)
        return None if den == 0 else b(k, 0) * b(1, 2) / den

    x = _flat(pts)
    st = {k: steiner(x, k) for k in (3, 4)}
    moved = rational_normal_curve(_moved5(inst)).parameters()
    jr = jacobian_rank(lambda v: [steiner(v, 3), steiner(v, 4)], x)
    ok = all(curve.on_curve()) and on_conic and params == st and moved == params and jr == 2
    return Outcome(ok, "" if ok else f"conics {len(conics)}, on conic {on_conic}, params {params} vs {st}, "
                   f"moved {moved}, rank {jr}",
                   {"parameters": {f"point {k + 1}": v for k, v in params.items()}, "conics_through_points":
                    len(conics), "jacobian_rank": jr})


# --- footnote 5 ---------------------------------------------------------------------------------------------------

#: the collinear triples footnote 5's generator puts in the configuration (0-based)
TRIPLES = ((0, 1, 2), (0, 1, 5), (2, 3, 4), (3, 4, 5), (1, 4, 5))


def gen_collinear(src) -> dict:
    """Six points with one collinear triple (drawn from :data:`TRIPLES`) and otherwise random."""
    import exactchiral.generate as gen

    t = src.choice(TRIPLES)

    def draw():
        pts = gi.points(src, 6)
        i, j, k = t
        pts[k] = pts[i] * src.integer(1, 4) + pts[j] * src.choice((-3, -2, -1, 1, 2, 3))
        return {"points": pts, "triple": t}
    return gen._retry(draw, "six points with a collinear triple", src)


def _footnote_state(pts) -> dict:
    """Which definitions fail: the frame (its reason or None), the pencil about points 1, 2 (None values)."""
    why = sp.frame_failure(pts)
    pencil_12 = sp.pencil_cross_ratio(pts, 0, 1, [2, 3, 4, 5])
    return {"frame_failure": why, "pencil_12": pencil_12}


def printed_footnote_5(inst) -> Outcome:
    """Both these definitions of invariants fail if three of the points happen to be collinear

    As printed: with three collinear points, both the frame definition and the pencil definition (base points
    x_0, x_1 = points 1, 2) fail."""
    st = _footnote_state(inst["points"])
    both = st["frame_failure"] is not None and st["pencil_12"] is None
    return Outcome(both, "" if both else f"with points {[k + 1 for k in inst['triple']]} collinear: frame failure "
                   f"{st['frame_failure']!r}, pencil cross ratio about points 1, 2 = {st['pencil_12']}",
                   {"triple": [k + 1 for k in inst["triple"]], "frame_failure": st["frame_failure"],
                    "pencil_12": st["pencil_12"]})


def _footnote_witness() -> dict:
    pts = [Vector(v) for v in ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, 1, 1, 1],
                               [1, 1, 1, 3])]
    return {"points": pts, "triple": (3, 4, 5)}


@checks("hartley-mundy/footnote-5", Source("002", S, "footnote 5"), "remark", generate=gen_collinear,
        default_instances=15,
        erratum=Erratum(
            corrected="The frame definition fails iff four of the first five points are coplanar (in particular when "
                      "three of them are collinear); the pencil about x_i x_j is 0/0 when another point lies on the "
                      "line x_i x_j.  A collinear triple elsewhere (e.g. the last three points) spoils neither; the "
                      "failures are detected and named.",
            errata_id="E94 seed 002 footnote 5", kind="reading", printed_check=printed_footnote_5,
            witness=_footnote_witness))
def check_footnote_5(inst) -> Outcome:
    """Both definitions of the six-point invariants (the frame, the pencil of planes about x_0 x_1) fail if three of the
    points are collinear.

    The corrected statement: the frame fails exactly when the triple lies among the first five points (and
    then a reason naming collinear points is given); the pencil about points 1, 2 is 0/0 exactly when the triple
    contains points 1 and 2."""
    st = _footnote_state(inst["points"])
    t = set(inst["triple"])
    frame_should_fail = t <= {0, 1, 2, 3, 4}
    pencil_should_fail = {0, 1} <= t
    frame_ok = (st["frame_failure"] is not None) == frame_should_fail and (
        not frame_should_fail or "collinear" in st["frame_failure"] or "coplanar" in st["frame_failure"])
    pencil_ok = (st["pencil_12"] is None) == pencil_should_fail
    ok = frame_ok and pencil_ok
    return Outcome(ok, "" if ok else f"triple {sorted(k + 1 for k in t)}: {st}",
                   {"triple": sorted(k + 1 for k in t), **st})
