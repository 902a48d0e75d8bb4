"""Homographies of P^3 and their action on points and cameras (seed 000 §5.1, Lemma 4)."""

from __future__ import annotations

from flint import fmpq

from ..errors import SingularMatrixError
from ..numbers import Matrix, Vector, as_matrix
from .camera import as_point

__all__ = ["as_homography", "apply", "last_row", "delta"]


def as_homography(H) -> Matrix:
    """``H`` as an invertible 4x4 exact matrix (an element of GL_4)."""
    M = as_matrix(H, shape=(4, 4))
    if M.det() == 0:
        raise SingularMatrixError("a homography of P^3 is an invertible 4x4 matrix; this one has det = 0")
    return M


def apply(H, q) -> Vector:
    """H q."""
    return as_homography(H) @ as_point(q)


def last_row(H) -> Vector:
    """h^T, the last row of H: the plane h^T q = 0 is sent to infinity (seed 000 Lemma 4 (1))."""
    return as_homography(H).row(3)


def delta(H) -> fmpq:
    """delta = det(H^{-1}) = 1 / det(H) (seed 000 Lemma 4)."""
    return 1 / as_homography(H).det()
