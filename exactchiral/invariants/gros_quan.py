"""The geometric approach after Gros and Quan (seed 002 §3:2, Proposition 3.4, Figs 3.1-3.3): invariants from
two views and the epipoles p, p', by plane homographies, without a reconstruction.

* :func:`plane_transfer` — the 2-D projective map T with T u_i ≈ u'_i (i = 1, 2, 3) and T p ≈ p' (unique when
  no three of u_1, u_2, u_3, p are collinear; :func:`exactchiral.chirality.hartley.planar_homography`);
* Proposition 3.4 — :func:`coplanarity_test`: x_1..x_4 are coplanar iff T u_4 ≈ u'_4 (exact test
  ``(T u_4) x u'_4 = 0``);
* Fig. 3.1 — :func:`line_meets_plane_image`: the image in view 2 of the point where the line L (images
  lambda, lambda') meets the plane of x_1, x_2, x_3 is ``lambda' x (T^{-T} lambda)``; the seed's "T lambda" is
  (as it says, "somewhat loosely") the transferred line T^{-T} lambda;
* Fig. 3.2 — :func:`three_points_two_lines`: the five coplanar image points u'_1, u'_2, u'_3, A' x A'',
  B' x B'' and their planar invariants (the pencil cross ratios of :mod:`.six_points`);
* Fig. 3.3 — :func:`four_points_one_line`: H_j (p -> p', u_i -> u'_i for i != j), q_j = A' x H_j^{-T} A and the
  cross ratio of q_1..q_4 on A';
* six points via a line — :func:`six_points_via_line`: A = u_5 x u_6; the four points q_j together with u'_5,
  u'_6 are six points on A'; their cross ratios cr(u'_5, u'_6; q_j, q_k) (three independent).

The 3-D counterparts (for the claims' comparisons) are :func:`plane_line_meet`, :func:`planar_invariants_3d` and
:func:`line_plane_cross_ratio_3d`.
"""

from __future__ import annotations

from itertools import combinations

from ..chirality.hartley import planar_homography
from ..numbers import Matrix, Vector, as_vector
from .brackets import collinear_cross_ratio, cross_ratio, det4, meet_line_plane, plane_through
from .degenerate import DegenerateConfiguration, rank_of

__all__ = ["plane_transfer", "coplanarity_test", "CoplanarityTest", "transfer_line", "line_meets_plane_image",
           "three_points_two_lines", "four_points_one_line", "six_points_via_line", "plane_line_meet",
           "planar_invariants_3d", "planar_invariants_image", "line_plane_cross_ratio_3d", "six_point_line_3d"]


def plane_transfer(us, vs, p, pp) -> Matrix:
    """T with T u_i ≈ u'_i (the three given) and T p ≈ p'."""
    src = [as_vector(u) for u in us] + [as_vector(p)]
    dst = [as_vector(v) for v in vs] + [as_vector(pp)]
    for pts, which in ((src, "view 1"), (dst, "view 2")):
        for t in combinations(range(4), 3):
            if rank_of([pts[k] for k in t]) < 3:
                raise DegenerateConfiguration(f"{which}: three of the three image points and the epipole are "
                                              "collinear, so the plane transfer is not unique")
    return planar_homography(src, dst)


class CoplanarityTest:
    """Proposition 3.4 on one quadruple: ``T`` the transfer, ``residual`` = (T u_4) x u'_4, ``coplanar`` iff it
    is zero."""

    def __init__(self, T: Matrix, residual: Vector):
        self.T, self.residual = T, residual

    @property
    def coplanar(self) -> bool:
        return self.residual.is_zero()


def coplanarity_test(us, vs, p, pp) -> CoplanarityTest:
    """Prop. 3.4: four matches u_i <-> u'_i (i = 1..4) and the epipoles."""
    T = plane_transfer(us[:3], vs[:3], p, pp)
    return CoplanarityTest(T, (T @ as_vector(us[3])).cross(as_vector(vs[3])))


def transfer_line(T: Matrix, lam) -> Vector:
    """The image of the line lam under the point map T: T^{-T} lam."""
    return T.inverse().T @ as_vector(lam)


def line_meets_plane_image(us, vs, p, pp, lam, lamp) -> Vector:
    """Fig. 3.1: lambda' x T^{-T} lambda."""
    T = plane_transfer(us[:3], vs[:3], p, pp)
    return as_vector(lamp).cross(transfer_line(T, lam))


def planar_invariants_image(points5) -> dict:
    """The five pencil cross ratios of five image points (``"i|klmn"``, :mod:`.six_points`)."""
    from .six_points import planar_pencil_cross_ratios

    return planar_pencil_cross_ratios(points5)


def three_points_two_lines(us, vs, p, pp, lines1, lines2) -> tuple:
    """Fig. 3.2: (the five image-2 points u'_1, u'_2, u'_3, A' x A'', B' x B'', their planar invariants)."""
    T = plane_transfer(us[:3], vs[:3], p, pp)
    five = [as_vector(v) for v in vs[:3]]
    for A, Ap in zip(lines1, lines2):
        five.append(as_vector(Ap).cross(transfer_line(T, A)))
    return five, planar_invariants_image(five)


def four_points_one_line(us, vs, p, pp, A, Ap) -> tuple:
    """Fig. 3.3: (q_1..q_4 on A', cr(q_1, q_2; q_3, q_4))."""
    qs = []
    for j in range(4):
        idx = [i for i in range(4) if i != j]
        T = plane_transfer([us[i] for i in idx], [vs[i] for i in idx], p, pp)
        qs.append(as_vector(Ap).cross(transfer_line(T, A)))
    return qs, collinear_cross_ratio(*qs)


def six_points_via_line(us, vs, p, pp) -> tuple:
    """Six points, the line A through the images of points 5 and 6: (the six points q_1..q_4, u'_5, u'_6 on A',
    {"56|jk": cr(u'_5, u'_6; q_j, q_k)} for j < k)."""
    us = [as_vector(u) for u in us]
    vs = [as_vector(v) for v in vs]
    A, Ap = us[4].cross(us[5]), vs[4].cross(vs[5])
    qs, _ = four_points_one_line(us[:4], vs[:4], p, pp, A, Ap)
    six = qs + [vs[4], vs[5]]
    crs = {f"56|{j + 1}{k + 1}": collinear_cross_ratio(vs[4], vs[5], qs[j], qs[k]) for j, k in combinations(range(4), 2)}
    return six, crs


# --- the same invariants computed in P^3 ------------------------------------------------------------------------

def plane_line_meet(plane_points, line) -> Vector:
    """The point where the line (a, b) meets the plane through three points: (pi . b) a - (pi . a) b."""
    return Vector(meet_line_plane([as_vector(v) for v in line], plane_through(*plane_points)))


def planar_invariants_3d(points5, off_plane) -> dict:
    """Pencil cross ratios of five coplanar points of P^3, with the plane brackets [p q r] = det[p; q; r; o] for a
    point o off the plane (the factor of o cancels in each ratio)."""
    x = [as_vector(v) for v in points5]
    o = as_vector(off_plane)
    out = {}
    for i in range(5):
        ks = [k for k in range(5) if k != i]
        b = lambda p, q: det4(x[i], x[p], x[q], o)  # noqa: E731
        k1, k2, k3, k4 = ks
        out[f"{i + 1}|" + "".join(str(k + 1) for k in ks)] = cross_ratio(b(k1, k2), b(k3, k4), b(k1, k3), b(k2, k4))
    return out


def line_plane_cross_ratio_3d(points4, line) -> tuple:
    """(Q_1..Q_4, cr(Q_1, Q_2; Q_3, Q_4)): Q_j = the line ∩ the plane of the points other than x_j."""
    qs = [plane_line_meet([points4[i] for i in range(4) if i != j], line) for j in range(4)]
    return qs, collinear_cross_ratio(*qs)


def six_point_line_3d(points6) -> dict:
    """The 3-D counterpart of :func:`six_points_via_line`: on the line x_5 x_6, cr(x_5, x_6; Q_j, Q_k)."""
    x = [as_vector(v) for v in points6]
    qs, _ = line_plane_cross_ratio_3d(x[:4], (x[4], x[5]))
    return {f"56|{j + 1}{k + 1}": collinear_cross_ratio(x[4], x[5], qs[j], qs[k]) for j, k in combinations(range(4), 2)}

