"""A camera rotating about its centre (seed 002 §6:6), the exact algebra.

* Prop. 6.2 / 6.3: images taken from one place by cameras K R_j are related by ``P_j = K R_j K^{-1}`` (det 1);
  camera j is ``M_j = P_j K``.  :func:`inter_image_homography`.
* §6:6.3: the linear (DLT) estimate of P from matches, ``p_3^T u u' = p_1^T u``, ``p_3^T u v' = p_2^T u`` written
  homogeneously (:func:`homography_design`, :func:`homography_dlt`; exact null space on exact matches).
* §6:6.4-6:6.5: (6.17) ``(K K^T) P_j^{-T} = P_j (K K^T)``, nine linear equations per P_j in C = K K^T
  (:func:`exactchiral.calibration.absolute_conic.diac_invariance_system`); :func:`calibrate_rotating` solves them
  for N >= 2 transforms, and the conic form ``P^{-T} C^{-1} P^{-1} = C^{-1}`` is :func:`preserves_iac`.
* §6:6.9: one transform leaves a pencil of consistent DIACs ``C(t) = C_0 + t h h^T`` (h the fixed point of P, i.e.
  P h = h): :func:`consistent_diacs`.  In C-space the report's two-view constraints are exact: zero skew
  (``c_12 c_33 - c_13 c_23 = 0``) is linear in t (:func:`zero_skew_diac`), square pixels
  (:func:`exactchiral.calibration.absolute_conic.aspect_condition`) quadratic in t (:func:`square_pixel_diacs`).
  The report's own route (P = H R_x H^{-1}, QR of H, (6.20)-(6.21)) needs sin theta and square roots: its float
  form is in :mod:`exactchiral.calibration.floating`; its rational content — (6.21), the square-pixel quadratic
  as printed and as corrected, K'' K''^T = I + (alpha^2 - 1) r_1 r_1^T — is here.
* §6:6.10: the commutant of a rotation (:func:`commutant`) and the exceptional axes.
"""

from __future__ import annotations

from flint import fmpq

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, as_vector, identity
from .absolute_conic import (aspect_condition, is_positive_definite, rational_sqrt, skew_from_diac,
                             symmetric_from_entries, unit_determinant, diac_invariance_system)
from .euclidean_upgrade import CalibrationAnswer, calibration_from_conjugates

__all__ = ["inter_image_homography", "homography_design", "homography_dlt", "calibrate_rotating",
           "preserves_iac", "fixed_point", "consistent_diacs", "zero_skew_diac", "square_pixel_diacs",
           "kdp_gram", "alpha_squared_zero_skew", "printed_square_pixel_quadratic",
           "corrected_square_pixel_quadratic", "commutant", "rotation_angle_cos", "quadratic_roots"]


def inter_image_homography(K, R) -> Matrix:
    """P = K R K^{-1} (Prop. 6.2): image 0 of camera K to image j of camera K R."""
    K = as_matrix(K, (3, 3))
    return K @ as_matrix(R, (3, 3)) @ K.inverse()


def homography_design(matches) -> Matrix:
    """Two rows per match u <-> u' (homogeneous 3-vectors): w' p_1^T u - u' p_3^T u = 0 and
    w' p_2^T u - v' p_3^T u = 0 in the nine entries of P (row-major); with w' = 1 these are the printed equations."""
    rows = []
    for u, up in matches:
        u, up = as_vector(u), as_vector(up)
        z = [0, 0, 0]
        rows.append([up[2] * x for x in u] + z + [-up[0] * x for x in u])
        rows.append(z + [up[2] * x for x in u] + [-up[1] * x for x in u])
    return Matrix(rows)


def homography_dlt(matches) -> Matrix:
    """P from >= 4 exact matches (§6:6.3, linear method): the null vector of :func:`homography_design`, which must
    be one-dimensional."""
    ns = homography_design(matches).nullspace()
    if len(ns) != 1:
        raise InputError(f"the matches determine P only if the design matrix has rank 8 (null space of dimension "
                         f"{len(ns)}): give at least four matches, no three collinear")
    p = ns[0]
    return Matrix([[p[3 * i + j] for j in range(3)] for i in range(3)])


def calibrate_rotating(Ps) -> CalibrationAnswer:
    """§6:6.4: C from (6.17) for the transforms P_1 .. P_N (each scaled to det 1), K by the reversed Cholesky."""
    return calibration_from_conjugates([unit_determinant(P) for P in Ps])


def preserves_iac(P, C) -> bool:
    """§6:6.5: P^{-T} C^{-1} P^{-1} = C^{-1} (P preserves the image of the absolute conic), P with det 1."""
    P, C = unit_determinant(P), as_matrix(C, (3, 3))
    Pi, Ci = P.inverse(), C.inverse()
    return Pi.T @ Ci @ Pi == Ci


def fixed_point(P) -> Vector:
    """h with P h = h for P with det 1 (the image of the rotation axis: h = K r for P = K R K^{-1})."""
    ns = (unit_determinant(P) - identity(3)).nullspace()
    if len(ns) != 1:
        raise InputError("P - I must have a one-dimensional null space (P is the identity or not a conjugate of "
                         "a rotation)")
    return ns[0]


def consistent_diacs(P) -> tuple:
    """(C_0, h): every C with C P^{-T} = P C is C_0 + t h h^T up to scale (the null space of (6.17) for one P is
    two-dimensional and contains h h^T); C_0 is a null vector not proportional to h h^T."""
    X = diac_invariance_system([unit_determinant(P)])
    basis = [symmetric_from_entries(a) for a in X.nullspace()]
    h = fixed_point(P)
    hh = h.column() @ h.row()
    if len(basis) != 2:
        raise InputError(f"one transform should leave a two-dimensional space of DIACs, got {len(basis)} (a rotation "
                         "through pi, or not a conjugate of a rotation)")
    C0 = next(B for B in basis if Matrix.from_rows([Vector(B.entries()), Vector(hh.entries())]).rank() == 2)
    return C0, h


def _pencil_coefficients(f, C0, hh) -> tuple:
    """Coefficients (q0, q1, q2) of the quadratic t -> f(C0 + t hh), by interpolation at t = 0, 1, -1."""
    f0, f1, fm = f(C0), f(C0 + hh), f(C0 - hh)
    q2 = (f1 + fm) / 2 - f0
    q1 = (f1 - fm) / 2
    return f0, q1, q2


def zero_skew_diac(P) -> Matrix | None:
    """The consistent DIAC with zero skew, exactly (normalised c_33 = 1): c_12 c_33 - c_13 c_23 is linear in t on the
    pencil; None when its t-coefficient vanishes (no constraint: e.g. a rotation about the image x axis, §6:6.10)."""
    C0, h = consistent_diacs(P)
    hh = h.column() @ h.row()

    def s(C):
        return C[0, 1] * C[2, 2] - C[0, 2] * C[1, 2]
    q0, q1, q2 = _pencil_coefficients(s, C0, hh)
    assert q2 == 0, "the skew condition must be linear on the pencil"
    if q1 == 0:
        return None
    C = C0 + hh * (-q0 / q1)
    return C / C[2, 2] if C[2, 2] != 0 else C


def quadratic_roots(q0, q1, q2) -> list | None:
    """Rational roots of q2 t^2 + q1 t + q0 (q2 != 0 or linear); None when they are irrational."""
    if q2 == 0:
        return [] if q1 == 0 else [-q0 / q1]
    disc = q1 * q1 - 4 * q2 * q0
    if disc < 0:
        return []
    r = rational_sqrt(disc)
    if r is None:
        return None
    return sorted({(-q1 + r) / (2 * q2), (-q1 - r) / (2 * q2)})


def square_pixel_diacs(P) -> list | None:
    """The consistent positive definite DIACs with k_u = k_v (normalised), exactly: the roots of the quadratic
    t -> aspect_condition(C_0 + t h h^T); ordered by increasing |skew| (the report keeps the one with the smaller
    skew).  None when the roots are irrational (no rational answer)."""
    C0, h = consistent_diacs(P)
    hh = h.column() @ h.row()
    roots = quadratic_roots(*_pencil_coefficients(aspect_condition, C0, hh))
    if roots is None:
        return None
    out = []
    for t in roots:
        C = C0 + hh * t
        if C[2, 2] == 0:
            continue
        C = C / C[2, 2]
        if is_positive_definite(C):
            out.append(C)

    def skew_sq(C):
        m22 = C[1, 1] - C[1, 2] ** 2
        return skew_from_diac(C) ** 2 / m22
    return sorted(out, key=skew_sq)


def kdp_gram(R, alpha_sq) -> Matrix:
    """R diag(alpha^2, 1, 1) R^T = I + (alpha^2 - 1) r_1 r_1^T (r_1 the first column of R): K'' K''^T for K'' of
    (6.20) (§6:6.9, the verification route the report recommends)."""
    R = as_matrix(R, (3, 3))
    r1 = R.col(0)
    return identity(3) + r1.column() @ r1.row() * (fmpq(alpha_sq) - 1)


def alpha_squared_zero_skew(K, R) -> fmpq:
    """(6.21): alpha^2 = (k11 r11 r21 - k12 r11^2) / (k11 r11 r21 - k12 (r11^2 - 1))."""
    K, R = as_matrix(K, (3, 3)), as_matrix(R, (3, 3))
    k11, k12, r11, r21 = K[0, 0], K[0, 1], R[0, 0], R[1, 0]
    den = k11 * r11 * r21 - k12 * (r11 * r11 - 1)
    if den == 0:
        raise InputError("(6.21) has a zero denominator")
    return (k11 * r11 * r21 - k12 * r11 * r11) / den


def printed_square_pixel_quadratic(K, R) -> tuple:
    """(q0, q1, q2) of the printed quadratic in x = alpha^2:
    x^2 (k11^2 r31^2) + x (k11^2 (1 - r31^2) - k22^2 (1 - r11^2)) - k22^2 r11^2 = 0."""
    K, R = as_matrix(K, (3, 3)), as_matrix(R, (3, 3))
    k11, k22, r11, r31 = K[0, 0], K[1, 1], R[0, 0], R[2, 0]
    return (-k22 ** 2 * r11 ** 2, k11 ** 2 * (1 - r31 ** 2) - k22 ** 2 * (1 - r11 ** 2), k11 ** 2 * r31 ** 2)


def corrected_square_pixel_quadratic(K, R) -> tuple:
    """(q0, q1, q2) of k11^2 alpha^2 A - k22^2 B^2 = 0 (the square of k11 alpha sqrt(A) = k22 B), in x = alpha^2:
    x^2 (k11^2 r31^2 - k22^2 (1 - r11^2)^2) + x (k11^2 (1 - r31^2) - 2 k22^2 r11^2 (1 - r11^2)) - k22^2 r11^4."""
    K, R = as_matrix(K, (3, 3)), as_matrix(R, (3, 3))
    k11, k22, r11, r31 = K[0, 0], K[1, 1], R[0, 0], R[2, 0]
    u = 1 - r11 ** 2
    return (-k22 ** 2 * r11 ** 4, k11 ** 2 * (1 - r31 ** 2) - 2 * k22 ** 2 * r11 ** 2 * u,
            k11 ** 2 * r31 ** 2 - k22 ** 2 * u * u)


def commutant(M) -> list:
    """A basis of {X : X M = M X} (exact null space of the 9 x 9 system)."""
    M = as_matrix(M, (3, 3))
    rows = []
    E = [Matrix([[int(3 * i + j == k) for j in range(3)] for i in range(3)]) for k in range(9)]
    D = [X @ M - M @ X for X in E]
    for r in range(3):
        for s in range(3):
            rows.append([Dk[r, s] for Dk in D])
    return [Matrix([[v[3 * i + j] for j in range(3)] for i in range(3)]) for v in Matrix(rows).nullspace()]


def rotation_angle_cos(P) -> fmpq:
    """cos theta of the rotation that P (det 1) is conjugate to: (tr P - 1) / 2 (§6:6.9 step 2)."""
    P = unit_determinant(P)
    return (P[0, 0] + P[1, 1] + P[2, 2] - 1) / 2
