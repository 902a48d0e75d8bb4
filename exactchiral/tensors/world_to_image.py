"""3D-to-2D matching (seed 001, Triggs §7.8): the projection matrix as the 'constraint tensor'.

* point: ``x^{[A} P^{B]}_a x^a = 0 <=> eps_{ABC} x^A P^B_a x^a = 0`` (three equations, two independent);
* line: ``l_A P^A_{[a} l_{bc]} = 0 <=> l_A P^A_a l_{bc} eps^{abcd} = 0``, or dually ``l_A P^A_a l^{ab} = 0`` (four
  equations each).
"""

from __future__ import annotations

from itertools import permutations

from flint import fmpq

from ..numbers import Vector, as_vector
from .epsilon import levi_civita
from .joint_image import camera_matrix

__all__ = ["point_residual", "line_residual_covariant", "line_residual_contravariant"]


def point_residual(P, x, X) -> Vector:
    """``eps_{ABC} x^A P^B_a X^a`` (free C) = x x (P X)."""
    return as_vector(x).cross(camera_matrix(P) @ as_vector(X))


def line_residual_covariant(P, l, L) -> Vector:
    """``l_A P^A_a L_{bc} eps^{abcd}`` (free d) for a covariant world line ``L_{bc}`` (AntisymmetricTensor)."""
    pi = camera_matrix(P).T @ as_vector(l)
    return Vector([sum((levi_civita(a, b, c, d) * pi[a] * L[b, c] for a, b, c in
                        permutations([t for t in range(4) if t != d], 3)), fmpq(0)) for d in range(4)])


def line_residual_contravariant(P, l, L) -> Vector:
    """``l_A P^A_a L^{ab}`` (free b) for a contravariant world line ``L^{ab}``."""
    pi = camera_matrix(P).T @ as_vector(l)
    return Vector([sum((pi[a] * L[a, b] for a in range(4)), fmpq(0)) for b in range(4)])
