"""Kruppa's equations in the report's form (seed 002 §6:2, (6.1)-(6.4)), exactly.

F is in the Hartley-Mundy convention ``u'^T F u = 0`` (u in image 1, u' in image 2).  The derivation of (6.2)
needs only *some* non-singular A, A' with ``F = A'^T E A`` (E the special fundamental matrix (6.1)): the SVD of
(6.4) is one choice (float, :mod:`exactchiral.calibration.floating`), and :func:`rational_factorisation` gives an
exact one: write the rank-2 F as ``F = a'_2 a_1^T - a'_1 a_2^T`` from two independent columns of F, and complete
A, A' by ``a_3 = a_1 x a_2``, ``a'_3 = a'_1 x a'_2``.

With D = A C A^T and D' = A' C' A'^T (C, C' the DIACs of the two images; C = C' for one camera), the Kruppa
equations (6.2) ``d_11 / d'_11 = d_12 / d'_12 = d_22 / d'_22`` say that the 2 x 3 matrix
``[[d_11, d_12, d_22], [d'_11, d'_12, d'_22]]`` (:func:`kruppa_matrix`) has rank 1; they are tested
cross-multiplied (its three 2x2 minors, :func:`kruppa_residuals`), so no division by zero occurs.  An independent
classical form ``F C F^T ~ [e']_x C' [e']_x^T`` is :func:`classical_kruppa_holds`.
"""

from __future__ import annotations

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, projectively_equal
from ..tensors import skew
from .absolute_conic import SYMMETRIC_BASIS, symmetric_from_entries

__all__ = ["E_SPECIAL", "W_SVD", "rational_factorisation", "kruppa_matrix", "kruppa_residuals", "kruppa_holds",
           "kruppa_linear_forms", "kruppa_jacobian", "classical_kruppa_holds", "left_epipole", "right_epipole",
           "equal_singular_values"]

#: (6.1): both epipoles at the origin, corresponding epipolar lines identical
E_SPECIAL = Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 0]])
#: the third factor of the SVD display of §6:2: F = U diag(r, s, 1) E W V^T
W_SVD = Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 1]])


def _F(F) -> Matrix:
    F = as_matrix(F, (3, 3))
    if F.rank() != 2:
        raise InputError(f"F must have rank 2 (a fundamental matrix), got rank {F.rank()}")
    return F


def rational_factorisation(F) -> tuple:
    """(A, A') non-singular and rational with ``F = A'^T E A`` (E of (6.1)), for a rank-2 F."""
    F = _F(F)
    cols = F.cols()
    pair = next((i, j) for i in range(3) for j in range(i + 1, 3)
                if Matrix.from_columns([cols[i], cols[j]]).rank() == 2)
    basis = Matrix.from_columns([cols[pair[0]], cols[pair[1]]])
    # F = basis @ W (2 x 3): the coefficients of each column in the basis
    W = Matrix.from_columns([_coefficients(basis, c) for c in cols])
    p, r = cols[pair[0]], cols[pair[1]]
    q, s = W.row(0), W.row(1)
    a1, a2, a2p, a1p = q, s, p, -r  # F = p q^T + r s^T = a'_2 a_1^T - a'_1 a_2^T
    A = Matrix.from_rows([a1, a2, a1.cross(a2)])
    Ap = Matrix.from_rows([a1p, a2p, a1p.cross(a2p)])
    assert Ap.T @ E_SPECIAL @ A == F and A.det() != 0 and Ap.det() != 0
    return A, Ap


def _coefficients(basis: Matrix, c: Vector) -> Vector:
    """x with basis @ x = c (basis 3 x 2 of rank 2, c in its column space)."""
    G = basis.T @ basis
    return G.solve(basis.T @ c)


def kruppa_matrix(F, C, C2=None, factorisation=None) -> Matrix:
    """[[d_11, d_12, d_22], [d'_11, d'_12, d'_22]] for D = A C A^T, D' = A' C' A'^T (C' = C when C2 is None)."""
    A, Ap = factorisation if factorisation is not None else rational_factorisation(F)
    C = as_matrix(C, (3, 3))
    C2 = C if C2 is None else as_matrix(C2, (3, 3))
    D, Dp = A @ C @ A.T, Ap @ C2 @ Ap.T
    return Matrix([[D[0, 0], D[0, 1], D[1, 1]], [Dp[0, 0], Dp[0, 1], Dp[1, 1]]])


def kruppa_residuals(F, C, C2=None, factorisation=None) -> list:
    """The three 2x2 minors of :func:`kruppa_matrix` ((6.2) cross-multiplied): all zero iff (6.2) holds."""
    M = kruppa_matrix(F, C, C2, factorisation)
    return [M[0, i] * M[1, j] - M[0, j] * M[1, i] for i, j in ((0, 1), (0, 2), (1, 2))]


def kruppa_holds(F, C, C2=None) -> bool:
    return all(r == 0 for r in kruppa_residuals(F, C, C2))


def kruppa_linear_forms(F, factorisation=None) -> tuple:
    """(L, L'): 3 x 6 matrices with (d_11, d_12, d_22) = L a and (d'_11, d'_12, d'_22) = L' a for the entries
    a = (a, b, c, d, e, f) of C (§6:2.1: numerator and denominator of (6.3) are linear in C)."""
    fac = factorisation if factorisation is not None else rational_factorisation(F)
    cols = [kruppa_matrix(F, E, factorisation=fac) for E in SYMMETRIC_BASIS]
    L = Matrix([[cols[k][0, i] for k in range(6)] for i in range(3)])
    Lp = Matrix([[cols[k][1, i] for k in range(6)] for i in range(3)])
    return L, Lp


def kruppa_jacobian(Fs, C) -> Matrix:
    """The Jacobian (3 rows per F, 6 columns) of the residuals of :func:`kruppa_residuals` with respect to the six
    entries of C, at C (the same DIAC in every image), for the fundamental matrices Fs of image pairs."""
    from .absolute_conic import symmetric_entries

    c = symmetric_entries(C)
    rows = []
    for F in Fs:
        L, Lp = kruppa_linear_forms(F)
        d, dp = L @ c, Lp @ c
        for i, j in ((0, 1), (0, 2), (1, 2)):
            rows.append(list(L.row(i) * dp[j] + Lp.row(j) * d[i] - L.row(j) * dp[i] - Lp.row(i) * d[j]))
    return Matrix(rows)


def right_epipole(F) -> Vector:
    """e with F e = 0 (image 1), up to scale."""
    return _F(F).nullspace()[0]


def left_epipole(F) -> Vector:
    """e' with F^T e' = 0 (image 2), up to scale."""
    return _F(F).T.nullspace()[0]


def classical_kruppa_holds(F, C, C2=None) -> bool:
    """The classical form F C F^T ~ [e']_x C' [e']_x^T (projective equality of the symmetric matrices)."""
    F = _F(F)
    C = as_matrix(C, (3, 3))
    C2 = C if C2 is None else as_matrix(C2, (3, 3))
    S = skew(left_epipole(F))
    lhs, rhs = F @ C @ F.T, S @ C2 @ S.T
    return projectively_equal(Vector(lhs.entries()), Vector(rhs.entries()))


def equal_singular_values(F) -> bool:
    """The two nonzero singular values of a rank-2 F are equal, exactly: G = F F^T satisfies G^2 = (tr G / 2) G
    (its nonzero eigenvalues r^2, s^2 are equal iff that holds)."""
    F = _F(F)
    G = F @ F.T
    tr = G[0, 0] + G[1, 1] + G[2, 2]
    return G @ G == G * (tr / 2)
