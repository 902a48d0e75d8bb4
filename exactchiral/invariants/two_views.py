"""Invariants from two views: the report's strategy (seed 002 §3:1) — a projective reconstruction from F and the
correspondences, then the invariants of the reconstruction in P^3.

* :func:`check_correspondences` — every ``u2^T F u1`` must vanish exactly; the first that does not is an
  :class:`~exactchiral.errors.InputError` naming it (F must have rank 2);
* :func:`realization` — cameras realizing F: P = [I | 0], P' = [M | t] with F = [t]_x M (Prop. 2.5, by
  :func:`exactchiral.tensors.factorisation.factor_fundamental`); another realization differs by a collineation;
* :func:`triangulate` — the exact point: the one-dimensional nullspace of the stacked equations
  ``[u]_x P x = 0``, ``[u']_x P' x = 0`` (6 x 4); a correspondence whose nullspace is larger (both image points
  are the epipoles: the point is on the baseline) is reported, not guessed;
* :func:`back_projected_plane` — Lemma 3.1: the image line l of camera P pulls back to the plane ``pi = P^T l``
  (3.2), which contains the camera centre and every point mapped onto l;
* :func:`line_from_two_views` — the 3-D line as the pair of planes (P^T l, P'^T l') (refused when the planes
  coincide: the line lies in an epipolar plane and two views do not determine it);
* :func:`reconstruct` — all of it for a list of correspondences.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, as_vector
from ..tensors import skew
from .degenerate import DegenerateConfiguration, rank_of

__all__ = ["check_correspondences", "realization", "triangulate", "TwoViewReconstruction", "reconstruct",
           "back_projected_plane", "line_from_two_views", "EpipolarViolation"]


class EpipolarViolation(InputError):
    """A correspondence violates u2^T F u1 = 0 exactly."""


def check_correspondences(F, us, vs, what: str = "image_points") -> Matrix:
    """F (3x3, rank 2, u2^T F u1 = 0) and the correspondences u1_k <-> u2_k; raises naming the first bad one."""
    F = as_matrix(F, shape=(3, 3))
    if F.rank() != 2:
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    for k, (u, v) in enumerate(zip(us, vs)):
        u, v = as_vector(u), as_vector(v)
        if u.is_zero() or v.is_zero():
            raise InputError(f"{what}[{k}]: the zero vector is not an image point")
        r = v.dot(F @ u)
        if r != 0:
            raise EpipolarViolation(f"{what}[{k}]: u2^T F u1 = {r} != 0 (the correspondence violates the epipolar "
                                    "constraint exactly)")
    return F


def realization(F) -> tuple:
    """(P, P') = ([I | 0], [M | t]) with F = [t]_x M (u'^T F u = 0 for u = P x, u' = P' x)."""
    from ..tensors.factorisation import factor_fundamental

    fac = factor_fundamental(F)
    t, M = fac.t, fac.M
    P = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Matrix([list(M.row(i)) + [t[i]] for i in range(3)])
    return P, P2


def triangulate(P, P2, u, v, k: int = 0) -> Vector:
    """The point x with P x ≈ u and P' x ≈ v: the nullspace of [[u]_x P; [v]_x P'] (rank 3 for a correspondence
    off the baseline)."""
    P, P2 = as_matrix(P), as_matrix(P2)
    A = Matrix.from_rows((skew(as_vector(u)) @ P).rows() + (skew(as_vector(v)) @ P2).rows())
    ker = A.nullspace()
    if len(ker) == 0:
        raise EpipolarViolation(f"correspondence {k + 1}: no point projects to both image points")
    if len(ker) > 1:
        raise DegenerateConfiguration(f"correspondence {k + 1}: both image points are the epipoles, so the point "
                                      "lies on the baseline and two views do not determine it")
    return ker[0]


@dataclass
class TwoViewReconstruction:
    """``P``, ``P2`` the realization; ``points`` the triangulated points (projectively P x ≈ u, P' x ≈ u')."""

    P: Matrix
    P2: Matrix
    points: list


def reconstruct(F, us, vs, what: str = "image_points") -> TwoViewReconstruction:
    F = check_correspondences(F, us, vs, what)
    P, P2 = realization(F)
    return TwoViewReconstruction(P, P2, [triangulate(P, P2, u, v, k) for k, (u, v) in enumerate(zip(us, vs))])


def back_projected_plane(P, l) -> Vector:
    """Lemma 3.1: pi = P^T l (3.2)."""
    return as_matrix(P).T @ as_vector(l)


def line_from_two_views(P, l, P2, lp, k: int = 0) -> tuple:
    """The 3-D line seen as l by P and as l' by P', as the pair of planes (P^T l, P'^T l')."""
    a, b = back_projected_plane(P, l), back_projected_plane(P2, lp)
    if a.is_zero() or b.is_zero():
        raise DegenerateConfiguration(f"line {k + 1}: the zero vector is not an image line")
    if rank_of([a, b]) < 2:
        raise DegenerateConfiguration(f"line {k + 1}: its two back-projected planes coincide (the line lies in an "
                                      "epipolar plane), so two views do not determine it")
    return a, b
