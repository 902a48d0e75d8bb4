"""2D images of a plane: the plane Grassmannian, homographies and the planar constraints (seed 001, Triggs §7.6).

With the world plane ``p_a x^a = 0`` and a 4x3 basis M of it (``p M = 0``), ``P^alpha_A = P^alpha_a M^a_A`` and

    I^{alpha beta gamma} = (1/3!) P^alpha_A P^beta_B P^gamma_C eps^{ABC} ~ (1/4!) p_a P^alpha_b P^beta_c P^gamma_d eps^{abcd}

(:func:`plane_grassmannian`, :func:`plane_grassmannian_world`); the homography ``H_{A1}^{A2} = p_a eps_{A1B1C1}
P^{B1}_b P^{C1}_c P^{A2}_d eps^{abcd}`` with ``x^{A2} ~ H_{A1}^{A2} x^{A1}`` (:func:`plane_homography`, as a matrix
``M[A2][A1]``), and the planar bilinear (free C_2) and trilinear (free C_1 C_2 C_3) constraints.
"""

from __future__ import annotations

from itertools import combinations, permutations, product

from flint import fmpq

from ..numbers import Matrix, Vector, as_vector
from .epsilon import levi_civita
from .joint_image import camera_matrix

__all__ = ["plane_basis", "plane_grassmannian", "plane_grassmannian_world", "plane_homography",
           "planar_bilinear", "planar_trilinear"]


def plane_basis(p) -> Matrix:
    """A 4x3 matrix whose columns span the plane ``p_a x^a = 0``."""
    return Matrix.from_columns(Matrix([list(as_vector(p))]).nullspace())


def plane_grassmannian(cameras, p) -> dict:
    """``(1/3!) P^alpha_A P^beta_B P^gamma_C eps^{ABC}`` for sorted joint triples (det of rows of P M, over 6)."""
    M = plane_basis(p)
    rows = [r for P in cameras for r in (camera_matrix(P) @ M).rows()]
    return {ix: Matrix.from_rows([rows[i] for i in ix]).det() / 6 for ix in combinations(range(len(rows)), 3)}


def plane_grassmannian_world(cameras, p) -> dict:
    """``(1/4!) p_a P^alpha_b P^beta_c P^gamma_d eps^{abcd}`` = det[p; rows] / 24."""
    p = as_vector(p)
    rows = [r for P in cameras for r in camera_matrix(P).rows()]
    return {ix: Matrix.from_rows([p] + [rows[i] for i in ix]).det() / 24 for ix in combinations(range(len(rows)), 3)}


def plane_homography(P1, P2, p) -> Matrix:
    """``M[A2][A1] = H_{A1}^{A2}`` (summed literally over the epsilons)."""
    M1, M2, p = camera_matrix(P1), camera_matrix(P2), as_vector(p)
    out = [[fmpq(0)] * 3 for _ in range(3)]
    for A1, B1, C1 in permutations(range(3)):
        e1 = levi_civita(A1, B1, C1)
        for A2 in range(3):
            s = fmpq(0)
            for a, b, c, d in permutations(range(4)):
                s += levi_civita(a, b, c, d) * p[a] * M1[B1, b] * M1[C1, c] * M2[A2, d]
            out[A2][A1] += e1 * s
    return Matrix(out)


def planar_bilinear(P1, x1, P2, x2, p) -> Vector:
    """``p_a (eps_{A1B1C1} x^{A1} P^{B1}_b P^{C1}_c)(eps_{A2B2C2} x^{A2} P^{B2}_d) eps^{abcd}`` (free C_2)."""
    M1, M2, p, x1, x2 = camera_matrix(P1), camera_matrix(P2), as_vector(p), as_vector(x1), as_vector(x2)
    out = []
    for C2 in range(3):
        s = fmpq(0)
        for a, b, c, d in permutations(range(4)):
            e = levi_civita(a, b, c, d)
            ray = sum((levi_civita(A1, B1, C1) * x1[A1] * M1[B1, b] * M1[C1, c] for A1, B1, C1 in permutations(range(3))),
                      fmpq(0))
            pl = sum((levi_civita(A2, B2, C2) * x2[A2] * M2[B2, d] for A2 in range(3) for B2 in range(3)), fmpq(0))
            s += e * p[a] * ray * pl
        out.append(s)
    return Vector(out)


def planar_trilinear(P1, x1, P2, x2, P3, x3, p) -> dict:
    """``p_a (eps x_1 P^{B1}_b)(eps x_2 P^{B2}_c)(eps x_3 P^{B3}_d) eps^{abcd}`` (free C_1 C_2 C_3)."""
    Ms = [camera_matrix(P) for P in (P1, P2, P3)]
    xs = [as_vector(x) for x in (x1, x2, x3)]
    p = as_vector(p)
    planes = [[[sum((levi_civita(A, B, C) * xs[i][A] * Ms[i][B, col] for A in range(3) for B in range(3)), fmpq(0))
                for col in range(4)] for C in range(3)] for i in range(3)]
    out = {}
    for C1, C2, C3 in product(range(3), repeat=3):
        out[C1, C2, C3] = Matrix([list(p), planes[0][C1], planes[1][C2], planes[2][C3]]).det()
    return out
