"""Seed 002 Part III §3:2: the geometric approach after Gros and Quan — the coplanarity test (Proposition 3.4), the
line-plane intersection (Fig. 3.1), three points + two lines (Fig. 3.2), four points + one line (Fig. 3.3) and
six points through a line — each compared with the same invariant computed in P^3.

Instances: two random finite cameras with distinct centres, random points and lines; the epipoles are
p = P c_{P'} and p' = P' c_P (Cramer centres).  The seed assumes no image point is an epipole; an instance where
a plane transfer is not unique (three of u_1, u_2, u_3, p collinear) does not meet the hypothesis and is
counted as vacuous.
"""

from __future__ import annotations

from ...invariants import gros_quan as gq
from ...invariants.degenerate import DegenerateConfiguration, rank_of
from ...invariants.dual import jacobian
from ...numbers import projectively_equal
from ..base import Outcome, Source, checks
from .._shapes import degenerate
from . import _part3_instances as gi

S = "§3:2"


def _src(number: str) -> Source:
    return Source("002", S, number)


def _views(src, n_points: int, n_lines: int = 0, coplanar4: bool = False) -> dict:
    A, B = gi.two_cameras(src)
    X = gi.points(src, n_points)
    if coplanar4:
        X[3] = X[0] * src.integer(1, 3) + X[1] * src.choice((-2, -1, 1, 2)) + X[2] * src.choice((-3, -1, 2))
    L = [gi.line(src) for _ in range(n_lines)]
    return {"P": A, "P2": B, "X": X, "L": L, "coplanar": coplanar4}


def _images(inst) -> dict:
    A, B = inst["P"].matrix, inst["P2"].matrix
    us = [A @ x for x in inst["X"]]
    vs = [B @ x for x in inst["X"]]
    p = A @ inst["P2"].cramer_center
    pp = B @ inst["P"].cramer_center
    l1 = [(A @ a).cross(A @ b) for a, b in inst["L"]]
    l2 = [(B @ a).cross(B @ b) for a, b in inst["L"]]
    return {"us": us, "vs": vs, "p": p, "pp": pp, "l1": l1, "l2": l2}


def _hypothesis(inst) -> bool:
    """No image point is zero or an epipole; no image line is zero."""
    im = _images(inst)
    pts_ok = all(not u.is_zero() and rank_of([u, im["p"]]) == 2 for u in im["us"]) and \
        all(not v.is_zero() and rank_of([v, im["pp"]]) == 2 for v in im["vs"])
    return pts_ok and all(not l.is_zero() for l in im["l1"] + im["l2"])


def _hypothesis_transfer(inst) -> bool:
    """As :func:`_hypothesis`, and the plane transfer T (u_i -> u'_i for the first three points, p -> p') is
    unique: no three of u_1, u_2, u_3, p collinear, nor of u'_1, u'_2, u'_3, p' (the first three world points not
    in an epipolar plane, nor collinear) — the general position that Figs. 3.1-3.3 and §3:2 draw."""
    from itertools import combinations

    if not _hypothesis(inst):
        return False
    im = _images(inst)
    for pts in (im["us"][:3] + [im["p"]], im["vs"][:3] + [im["pp"]]):
        if any(rank_of(list(c)) < 3 for c in combinations(pts, 3)):
            return False
    return True


def gen_coplanarity(src) -> dict:
    return _views(src, 4, coplanar4=src.boolean())


@checks("hartley-mundy/proposition-3.4", Source("002", S, "Proposition 3.4"), "proposition", generate=gen_coplanarity,
        default_instances=16, hypothesis=_hypothesis, directions={"if": 4, "only_if": 4})
def check_prop_3_4(inst) -> Outcome:
    """Four points x_i seen as u_i <-> u'_i in two views with epipoles p, p' (no image point an epipole) lie in a plane
    iff a 2D projective transformation takes u_1, u_2, u_3, u_4, p to u'_1, u'_2, u'_3, u'_4, p'.

    T is the unique map with T u_i ≈ u'_i (i = 1, 2, 3) and T p ≈ p'; the test (T u_4) x u'_4 = 0 against
    the 3-D truth det[x_1; x_2; x_3; x_4] = 0, both ways."""
    im = _images(inst)
    try:
        test = gq.coplanarity_test(im["us"], im["vs"], im["p"], im["pp"])
    except DegenerateConfiguration as e:
        return degenerate(e)
    coplanar = rank_of(inst["X"]) < 4
    ok = test.coplanar == coplanar
    return Outcome(ok, "" if ok else f"test says {test.coplanar}, points coplanar {coplanar}",
                   {"T": test.T, "residual": test.residual}, direction="only_if" if coplanar else "if")


@checks("hartley-mundy/figure-3.1", _src("Fig. 3.1"), "figure", generate=lambda src: _views(src, 3, 1),
        default_instances=10, hypothesis=_hypothesis_transfer)
def check_fig_3_1(inst) -> Outcome:
    """With T the transfer u_i -> u'_i, p -> p' of three points, the intersection of lambda' with the transferred line T
    lambda is the image in view 2 of the point where L meets the plane of the three points.

    lambda' x T^{-T} lambda ≈ P' (L ∩ plane(x_1, x_2, x_3)), the latter computed in P^3."""
    im = _images(inst)
    try:
        q = gq.line_meets_plane_image(im["us"], im["vs"], im["p"], im["pp"], im["l1"][0], im["l2"][0])
    except DegenerateConfiguration as e:
        return degenerate(e)
    X3 = gq.plane_line_meet(inst["X"][:3], inst["L"][0])
    truth = inst["P2"].matrix @ X3
    ok = projectively_equal(q, truth)
    return Outcome(ok, "" if ok else f"{q} vs the image {truth}", {"image_point": q})


@checks("hartley-mundy/figure-3.2", _src("Fig. 3.2 (three points and two lines)"), "figure",
        generate=lambda src: _views(src, 4, 2), default_instances=10, hypothesis=_hypothesis_transfer)
def check_fig_3_2(inst) -> Outcome:
    """For three points and two lines: u'_1, u'_2, u'_3, A' ∩ A'' and B' ∩ B'' (A'', B'' the lines A, B transferred by
    H) are the images of five coplanar points, and their two 2D projective invariants are invariants of the three points
    and two lines.

    The five image points are the images of x_1, x_2, x_3, A ∩ pi, B ∩ pi (pi the plane of x_1, x_2, x_3);
    their five planar pencil cross ratios equal those of the five coplanar points of P^3 (brackets
    det[p; q; r; x_4], x_4 off the plane), so they do not depend on the views."""
    im = _images(inst)
    try:
        five, inv = gq.three_points_two_lines(im["us"], im["vs"], im["p"], im["pp"], im["l1"], im["l2"])
    except DegenerateConfiguration as e:
        return degenerate(e)
    X = inst["X"]
    five3 = X[:3] + [gq.plane_line_meet(X[:3], l) for l in inst["L"]]
    images = all(projectively_equal(u, inst["P2"].matrix @ x) for u, x in zip(five, five3))
    inv3 = gq.planar_invariants_3d(five3, X[3])
    ok = images and inv == inv3
    return Outcome(ok, "" if ok else f"images {images}, invariants {inv} vs {inv3}", {"invariants": inv})


@checks("hartley-mundy/figure-3.3", _src("Fig. 3.3 (four points and one line)"), "figure",
        generate=lambda src: _views(src, 4, 1), default_instances=10, hypothesis=_hypothesis_transfer)
def check_fig_3_3(inst) -> Outcome:
    """For four points and a line: mapping A by the transfers H_j (p -> p', u_i -> u'_i for i != j) gives lines A''_j
    whose intersections with A' have a cross ratio that is an invariant of the four points and the line: the cross ratio
    of the points where the line meets the four planes of three of the points.

    q_j = A' x H_j^{-T} A ≈ P' Q_j with Q_j = L ∩ plane(x_i, i != j); cr(q_1, q_2; q_3, q_4) equals the 3-D
    cr(Q_1, Q_2; Q_3, Q_4)."""
    im = _images(inst)
    try:
        qs, cr = gq.four_points_one_line(im["us"], im["vs"], im["p"], im["pp"], im["l1"][0], im["l2"][0])
    except DegenerateConfiguration as e:
        return degenerate(e)
    Qs, cr3 = gq.line_plane_cross_ratio_3d(inst["X"], inst["L"][0])
    images = all(projectively_equal(q, inst["P2"].matrix @ Q) for q, Q in zip(qs, Qs))
    ok = images and cr == cr3
    return Outcome(ok, "" if ok else f"images {images}, cross ratio {cr} vs {cr3}", {"cross_ratio": cr})


def _six_line_affine(x):
    """cr(x_5, x_6; Q_1, Q_j) (j = 2, 3, 4) with + - * / only: Q_j = (pi_j . x_6) x_5 - (pi_j . x_5) x_6 has the
    parameter (pi_j . x_6, -pi_j . x_5) on the line in the basis x_5, x_6 (pi_j the plane of x_i, i != j)."""
    from ...invariants.brackets import cross_ratio, det2, dot, plane_through

    pts = [x[k:k + 4] for k in range(0, 24, 4)]
    par = []
    for j in range(4):
        pi = plane_through(*[pts[i] for i in range(4) if i != j])
        par.append((dot(pi, pts[5]), -dot(pi, pts[4])))
    one, zero = x[0] * 0 + 1, x[0] * 0
    e5, e6 = (one, zero), (zero, one)
    b = lambda p, q: det2(p[0], p[1], q[0], q[1])  # noqa: E731
    return [cross_ratio(b(e5, e6), b(par[0], par[j]), b(e5, par[0]), b(e6, par[j])) for j in (1, 2, 3)]


@checks("hartley-mundy/section-3.2/six-points", _src("Six Points"), "text claim", generate=lambda src: _views(src, 6),
        default_instances=8, hypothesis=_hypothesis_transfer)
def check_six_points(inst) -> Outcome:
    """For six points, the line through two of them reduces to four points and one line; with the two points defining
    the line this gives six points on A', from which three independent cross ratios are extracted.

    The six points q_1..q_4, u'_5, u'_6 on A' (A = u_5 x u_6): the cross ratios cr(u'_5, u'_6; q_j, q_k) equal
    their 3-D counterparts on the line x_5 x_6, and three of them have Jacobian rank 3 in the 24 point
    coordinates (exact)."""
    im = _images(inst)
    try:
        six, crs = gq.six_points_via_line(im["us"], im["vs"], im["p"], im["pp"])
    except DegenerateConfiguration as e:
        return degenerate(e)
    on_line = all(v.dot(im["vs"][4].cross(im["vs"][5])) == 0 for v in six)
    crs3 = gq.six_point_line_3d(inst["X"])
    x = [c for p in inst["X"] for c in p]
    try:
        r = jacobian(_six_line_affine, x).rank()
    except ZeroDivisionError:
        return degenerate("a cross ratio is undefined at this configuration")
    ok = on_line and crs == crs3 and r == 3
    return Outcome(ok, "" if ok else f"on A' {on_line}, cross ratios equal {crs == crs3}, rank {r}",
                   {"cross_ratios": crs, "jacobian_rank": r})

