"""Carlsson's double-algebra formulas (seed 002 §3:3, (3.14)-(3.16)): line and six-point invariants straight from
the image coordinates and F, without a reconstruction.

* (3.14) ``|l_i l_j| = k u'_ij^T F u_ij`` with ``u_ij = l_i x l_j`` (image 1) and ``u'_ij = l'_i x l'_j``
  (image 2) — :func:`carlsson_bracket` is the right side without k.  With F built by (5.19) from (P, P') and
  each 3-D line represented by its back-projected planes ``(P^T l_i, P'^T l'_i)`` in the order of (3.3), the
  constant is k = -1 for every pair (:func:`plane_pair_bracket` is the left side);
* the image form of (3.7) — :func:`image_invariant_vector`;
* (3.15) — :func:`six_point_ratio_315`: ``|l12 l45||l13 l46| / (|l12 l46||l13 l45|)`` of the lines
  l_ij = x_i x_j (the printed left side "I_1(l12, l45, l13, l46)" has the vanishing denominator
  |l12 l13||l45 l46|: ERRATA E92; :func:`printed_I1_315` evaluates it);
* (3.16) — :func:`six_point_ratio_316`: the same ratio from images, with
  ``u_{ij:kl} = (u_i x u_j) x (u_k x u_l)`` (formula (30) of Carlsson).
"""

from __future__ import annotations

from ..numbers import Vector, as_matrix, as_vector
from .brackets import bracket
from .four_lines import I1, PAIRINGS

__all__ = ["carlsson_bracket", "plane_pair_bracket", "image_invariant_vector", "six_point_lines",
           "six_point_ratio_315", "printed_I1_315", "meet_of_joins", "six_point_ratio_316"]


def carlsson_bracket(F, li, lj, lpi, lpj):
    """u'_ij^T F u_ij with u_ij = l_i x l_j, u'_ij = l'_i x l'_j."""
    u = as_vector(li).cross(as_vector(lj))
    up = as_vector(lpi).cross(as_vector(lpj))
    return up.dot(as_matrix(F) @ u)


def plane_pair_bracket(P, P2, li, lj, lpi, lpj):
    """(3.3) for the lines given as plane pairs: det[P^T l_i; P'^T l'_i; P^T l_j; P'^T l'_j]."""
    P, P2 = as_matrix(P), as_matrix(P2)
    return bracket(P.T @ as_vector(li), P2.T @ as_vector(lpi), P.T @ as_vector(lj), P2.T @ as_vector(lpj))


def image_invariant_vector(F, lines1, lines2) -> Vector:
    """(3.7) from two views: (c12 c34, c13 c24, c14 c23) with c_ij = u'_ij^T F u_ij."""
    c = {}
    for i in range(4):
        for j in range(i + 1, 4):
            c[i, j] = carlsson_bracket(F, lines1[i], lines1[j], lines2[i], lines2[j])
    return Vector([c[p] * c[q] for p, q in PAIRINGS])


def six_point_lines(points) -> dict:
    """{(i, j): the line x_i x_j} (1-based keys, as in (3.15))."""
    x = [as_vector(p) for p in points]
    return {(i, j): (x[i - 1], x[j - 1]) for i in range(1, 7) for j in range(i + 1, 7)}


def _lb(L, p, q):
    return bracket(L[p][0], L[p][1], L[q][0], L[q][1])


def six_point_ratio_315(points):
    """The printed right side of (3.15): |l12 l45||l13 l46| / (|l12 l46||l13 l45|) (None if the denominator is 0)."""
    L = six_point_lines(points)
    den = _lb(L, (1, 2), (4, 6)) * _lb(L, (1, 3), (4, 5))
    if den == 0:
        return None
    return _lb(L, (1, 2), (4, 5)) * _lb(L, (1, 3), (4, 6)) / den


def printed_I1_315(points):
    """I_1 of (3.4) with the printed argument order (l12, l45, l13, l46): |l12 l45||l13 l46| / (|l12 l13||l45 l46|),
    None when its denominator vanishes (always: l12, l13 meet at x_1)."""
    L = six_point_lines(points)
    return I1([L[1, 2], L[4, 5], L[1, 3], L[4, 6]])


def meet_of_joins(us, i, j, k, l) -> Vector:
    """u_{ij:kl} = (u_i x u_j) x (u_k x u_l) (1-based)."""
    u = [as_vector(x) for x in us]
    return u[i - 1].cross(u[j - 1]).cross(u[k - 1].cross(u[l - 1]))


def six_point_ratio_316(F, us, vs):
    """(3.16): [u'_{12:45}^T F u_{12:45} . u'_{13:46}^T F u_{13:46}] / [u'_{12:46}^T F u_{12:46} . u'_{13:45}^T F
    u_{13:45}] (None if the denominator is 0)."""
    F = as_matrix(F)

    def c(i, j, k, l):
        return meet_of_joins(vs, i, j, k, l).dot(F @ meet_of_joins(us, i, j, k, l))

    den = c(1, 2, 4, 6) * c(1, 3, 4, 5)
    if den == 0:
        return None
    return c(1, 2, 4, 5) * c(1, 3, 4, 6) / den

