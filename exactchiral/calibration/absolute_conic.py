"""The absolute conic and calibration (seed 002 §6:1, §6:4.1, §6:6.4-6:6.5), exactly.

* The absolute conic (AC) is x^2 + y^2 + z^2 = 0, t = 0.  For P = K [R | -R t] its image (IAC) is the conic
  ``omega = K^{-T} K^{-1} = (K K^T)^{-1}`` and the dual of the image (DIAC) is ``C = K K^T`` (the printed
  "C = KK/tr" is the extraction's garble of K K^T); C depends on K only.  :func:`diac`, :func:`iac`,
  :func:`diac_of_camera` (``M M^T`` for P = [M | m]: M = K R up to scale, so M M^T is C up to a positive
  factor, from the camera alone).
* K is recovered from C by the "Choleski factorization" C = K K^T with K upper triangular and positive diagonal
  (a reversed Cholesky: an RQ-type factorisation in today's words).  After normalising c_33 = 1 every entry of K
  is a rational function of C except the square roots of k_22^2 and k_11^2: :func:`calibration_squares` returns
  those exact rationals and :func:`calibration_from_diac` returns K exactly when they are rational squares (as they
  are for a DIAC built from a rational K), and None otherwise.  Positive definiteness is decided exactly by the
  leading principal minors of the reversed matrix (Sylvester), :func:`is_positive_definite`.
* The linear equations (6.9) / (6.17) ``C B^{-T} = B C`` for conjugates B = K R K^{-1} of rotations with det B = 1
  (:func:`diac_invariance_system`, nine rows per B in the six entries (a, b, c, d, e, f) of C) and the exact scale
  that gives det B = 1 (:func:`unit_determinant_scale`).

Symmetric 3x3 matrices C are parametrised as in the report: ``C = [[a, b, c], [b, d, e], [c, e, f]]``.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpz

from ..errors import InputError, ShapeError, SingularMatrixError
from ..numbers import Matrix, Vector, as_matrix, identity

__all__ = ["diac", "iac", "diac_of_camera", "normalised", "is_positive_definite", "rational_sqrt",
           "CalibrationSquares", "calibration_squares", "calibration_from_diac", "symmetric_from_entries",
           "symmetric_entries", "SYMMETRIC_BASIS", "diac_invariance_system", "unit_determinant_scale",
           "unit_determinant", "is_rotation", "skew_from_diac", "aspect_condition"]


def _mat3(M, what: str) -> Matrix:
    try:
        return as_matrix(M, (3, 3))
    except ShapeError as e:
        raise ShapeError(f"{what}: {e}") from None


def diac(K) -> Matrix:
    """C = K K^T, the dual of the image of the absolute conic (§6:1)."""
    K = _mat3(K, "K")
    return K @ K.T


def iac(K) -> Matrix:
    """omega = K^{-T} K^{-1} = (K K^T)^{-1}, the image of the absolute conic (§6:1)."""
    K = _mat3(K, "K")
    Ki = K.inverse()
    return Ki.T @ Ki


def diac_of_camera(P) -> Matrix:
    """M M^T for the camera P = [M | m] (any representative): a positive multiple of K K^T when P = lambda K
    [R | -R t] (M M^T = lambda^2 K R R^T K^T).  Independent of R and t (§6:1, "depends only on the calibration")."""
    P = as_matrix(P, (3, 4))
    M = P[:, 0:3]
    if M.det() == 0:
        raise SingularMatrixError("the camera is not finite (det M = 0): it has no calibration K")
    return M @ M.T


def normalised(C) -> Matrix:
    """C / c_33 (the DIAC of a K with K_33 = 1 has c_33 = 1)."""
    C = _mat3(C, "C")
    if C[2, 2] == 0:
        raise InputError("C has c_33 = 0: it is not the DIAC of a finite camera")
    return C / C[2, 2]


def is_positive_definite(C) -> bool:
    """Sylvester's criterion, exactly: C symmetric with c_33 > 0, c_22 c_33 - c_23^2 > 0 and det C > 0 (the
    leading minors of C with rows and columns reversed, the order the reversed Cholesky uses)."""
    C = _mat3(C, "C")
    if C != C.T:
        return False
    m1 = C[2, 2]
    m2 = C[1, 1] * C[2, 2] - C[1, 2] * C[2, 1]
    return m1 > 0 and m2 > 0 and C.det() > 0


def rational_sqrt(q) -> fmpq | None:
    """The nonnegative rational square root of q >= 0 if it is rational, else None."""
    q = fmpq(q) if not isinstance(q, fmpq) else q
    if q < 0:
        return None
    p, d = fmpz(q.p), fmpz(q.q)
    if not (p.is_square() and d.is_square()):
        return None
    return fmpq(p.isqrt(), d.isqrt())


@dataclass
class CalibrationSquares:
    """The reversed Cholesky factor K of C / c_33 in exact form: ``k11_sq`` = k_11^2, ``k22_sq`` = k_22^2,
    ``k12_k22`` = k_12 k_22, ``k13`` and ``k23`` (rational), ``positive_definite``."""

    k11_sq: fmpq
    k22_sq: fmpq
    k12_k22: fmpq
    k13: fmpq
    k23: fmpq
    positive_definite: bool

    @property
    def skew_sq(self) -> fmpq:
        """k_12^2 (rational)."""
        return self.k12_k22 ** 2 / self.k22_sq


def calibration_squares(C) -> CalibrationSquares:
    """C = K K^T with K = [[k11, k12, k13], [0, k22, k23], [0, 0, 1]] after C -> C / c_33:
    k13 = c13, k23 = c23, k22^2 = c22 - c23^2, k12 k22 = c12 - c13 c23, k11^2 = c11 - c13^2 - (k12 k22)^2 / k22^2."""
    C = normalised(C)
    pd = is_positive_definite(C)
    k13, k23 = C[0, 2], C[1, 2]
    k22_sq = C[1, 1] - k23 * k23
    k12_k22 = C[0, 1] - k13 * k23
    if k22_sq == 0:
        raise InputError("C is singular in its lower 2x2 block: no calibration matrix")
    k11_sq = C[0, 0] - k13 * k13 - k12_k22 * k12_k22 / k22_sq
    return CalibrationSquares(k11_sq, k22_sq, k12_k22, k13, k23, pd)


def calibration_from_diac(C) -> Matrix | None:
    """The unique upper-triangular K with positive diagonal and K_33 = 1 such that K K^T = C / c_33 (§6:1), exactly,
    when C is positive definite and k_11, k_22 are rational; None when they are not rational.  Raises
    :class:`InputError` when C is not positive definite (no calibration matrix exists: §6:4.1, §6:6.4)."""
    sq = calibration_squares(C)
    if not sq.positive_definite:
        raise InputError("C is not positive definite: it is not K K^T for any real calibration matrix K")
    k22, k11 = rational_sqrt(sq.k22_sq), rational_sqrt(sq.k11_sq)
    if k22 is None or k11 is None:
        return None
    return Matrix([[k11, sq.k12_k22 / k22, sq.k13], [0, k22, sq.k23], [0, 0, 1]])


def skew_from_diac(C) -> fmpq:
    """k_12 k_22 (after c_33 = 1) = c_12 c_33 - c_13 c_23 over c_33^2: zero iff the skew of K is zero."""
    C = _mat3(C, "C")
    return (C[0, 1] * C[2, 2] - C[0, 2] * C[1, 2]) / (C[2, 2] ** 2)


def aspect_condition(C) -> fmpq:
    """c_33 det C - (c_22 c_33 - c_23^2)^2, a quartic in C that is (k_11^2 - k_22^2) k_22^2 c_33^4 for
    C / c_33 = K K^T: zero iff k_u = k_v (square pixels), for positive definite C.  (With m_ij the 2x2 minors of
    rows/columns {i, 3}: m_11 m_22 - m_12^2 = c_33 det C, k_11^2 = (m_11 m_22 - m_12^2) / (c_33^2 m_22),
    k_22^2 = m_22 / c_33^2.)"""
    C = _mat3(C, "C")
    m22 = C[1, 1] * C[2, 2] - C[1, 2] ** 2
    return C[2, 2] * C.det() - m22 * m22


#: the basis of symmetric 3x3 matrices in the report's order (a, b, c, d, e, f)
SYMMETRIC_BASIS = tuple(Matrix([[int((i, j) in pos or (j, i) in pos) for j in range(3)] for i in range(3)])
                        for pos in ([(0, 0)], [(0, 1)], [(0, 2)], [(1, 1)], [(1, 2)], [(2, 2)]))


def symmetric_from_entries(a) -> Matrix:
    """C = [[a, b, c], [b, d, e], [c, e, f]] from (a, b, c, d, e, f)."""
    a = Vector(a)
    if len(a) != 6:
        raise ShapeError("a symmetric 3x3 matrix has six independent entries (a, b, c, d, e, f)")
    return Matrix([[a[0], a[1], a[2]], [a[1], a[3], a[4]], [a[2], a[4], a[5]]])


def symmetric_entries(C) -> Vector:
    C = _mat3(C, "C")
    return Vector([C[0, 0], C[0, 1], C[0, 2], C[1, 1], C[1, 2], C[2, 2]])


def diac_invariance_system(Bs) -> Matrix:
    """The 9N x 6 matrix X of (6.9) / (6.17): row 3r + s for B_k is the (r, s) entry of C B_k^{-T} - B_k C as a
    linear form in (a, b, c, d, e, f).  X a = 0 iff C B_k^{-T} = B_k C for every k (B_k with det 1, or det +-1)."""
    rows = []
    for B in Bs:
        B = _mat3(B, "B")
        BiT = B.inverse().T
        blocks = [E @ BiT - B @ E for E in SYMMETRIC_BASIS]
        for r in range(3):
            for s in range(3):
                rows.append([blk[r, s] for blk in blocks])
    return Matrix(rows)


def unit_determinant_scale(B) -> fmpq:
    """beta with det(B / beta) = 1, exactly, for B = beta K R K^{-1} with rational beta: the rational cube root of
    det B when there is one, else e_2(B) / e_1(B) (sum of principal 2x2 minors over the trace; for B = beta X with X
    conjugate to a rotation through theta, e_1 = beta (1 + 2 cos theta), e_2 = beta^2 (1 + 2 cos theta)), accepted
    only if its cube is det B.  Raises :class:`InputError` when neither gives a rational beta."""
    B = _mat3(B, "B")
    d = B.det()
    if d == 0:
        raise SingularMatrixError("B is singular")
    sgn = 1 if d > 0 else -1
    p, q = fmpz(abs(d.p)), fmpz(d.q)
    rp, rq = p.root(3), q.root(3)
    if rp ** 3 == p and rq ** 3 == q:
        return fmpq(rp, rq) * sgn
    e1 = B[0, 0] + B[1, 1] + B[2, 2]
    e2 = sum(B[i, i] * B[j, j] - B[i, j] * B[j, i] for i, j in ((0, 1), (0, 2), (1, 2)))
    if e1 != 0 and (e2 / e1) ** 3 == d:
        return e2 / e1
    raise InputError("det B has no rational cube root: B is not a rational multiple of a conjugate of a rotation")


def unit_determinant(B) -> Matrix:
    """B / beta with det 1 (:func:`unit_determinant_scale`)."""
    return _mat3(B, "B") / unit_determinant_scale(B)


def is_rotation(R) -> bool:
    """R R^T = I and det R = 1, exactly."""
    R = _mat3(R, "R")
    return R @ R.T == identity(3) and R.det() == 1
