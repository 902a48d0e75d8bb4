"""1D ('linear') cameras (seed 001, Triggs §7.7): 2x4 projections of 3D space (or 2x3 of a plane).

A point ``x^{A_i}`` (A_i = 0, 1) of a 1D image pulls back to the plane ``eps_{A_i B_i} x^{A_i} P^{B_i}_a``; four 1D
images give the only irreducible constraint, the scalar quadrilinear
``H_{A1A2A3A4} x^{A1} x^{A2} x^{A3} x^{A4} = det(four planes) / 24`` with the natural (unprinted, Gb9) definition
``H_{A1..A4} = eps_{A1B1} .. eps_{A4B4} I^{B1..B4}``; one 2D and two 1D cameras give a scalar trilinear (the 7x7
determinant of the basic system).
"""

from __future__ import annotations

from itertools import product

from flint import fmpq

from ..numbers import Matrix, Vector, as_vector
from .joint_image import JointImage, camera_matrix

__all__ = ["pulled_back_plane_1d", "quadrilinear_1d_planes", "quadrilinear_1d_tensor", "trilinear_2d_1d_1d"]

_E2 = ((0, 1), (-1, 0))


def pulled_back_plane_1d(P, x) -> Vector:
    """``eps_{AB} x^A P^B_a`` (eps_{01} = +1)."""
    M, x = camera_matrix(P), as_vector(x)
    return Vector([sum((_E2[A][B] * x[A] * M[B, a] for A in range(2) for B in range(2)), fmpq(0))
                   for a in range(M.ncols)])


def quadrilinear_1d_planes(cameras, points) -> fmpq:
    """``(eps x P)(eps x P)(eps x P)(eps x P) eps^{abcd}`` = det of the four pulled-back planes."""
    return Matrix.from_rows([pulled_back_plane_1d(P, x) for P, x in zip(cameras, points)]).det()


def quadrilinear_1d_tensor(cameras) -> dict:
    """``H_{A1..A4} = eps_{A1B1} .. eps_{A4B4} I^{B1..B4}`` for four 1D cameras."""
    J = JointImage(cameras)
    out = {}
    for A in product(range(2), repeat=4):
        s = fmpq(0)
        for B in product(range(2), repeat=4):
            w = 1
            for a, b in zip(A, B):
                w *= _E2[a][b]
            if w:
                s += w * J.component(*((i, b) for i, b in enumerate(B)))
        out[A] = s
    return out


def trilinear_2d_1d_1d(cameras, points) -> fmpq:
    """The 7x7 basic reconstruction determinant for one 2D camera (3 rows) and two 1D cameras (2 rows each)."""
    from .reconstruction_equations import basic_reconstruction_matrix

    return basic_reconstruction_matrix(cameras, points).det()
