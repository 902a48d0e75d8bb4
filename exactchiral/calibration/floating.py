"""Float mirror of the calibration layer (numpy float64 in and out, same names as the exact modules), plus the
report's own floating-point routes where the exact code takes another path.

* :func:`diac`, :func:`iac`, :func:`calibration_from_diac` (reversed Cholesky, None when C is not positive
  definite), :func:`diac_invariance_system`, :func:`calibrate_from_conjugates` (least eigenvector of X^T X, the
  report's least-squares solution of (6.9) / (6.17));
* :func:`svd_factorisation` and :func:`kruppa_svd_ratios`: (6.4) with the SVD F = U diag(r, s, 0) V^T;
* :func:`focal_lengths`: §6:5.3 with true image rotations (the report's step 2), returning NaN-free results
  and a ``degenerate`` reason;
* :func:`homography_dlt`: §6:6.3 linear method (optionally with Hartley's normalisation, our choice, stated);
* :func:`two_view_calibration`: the six-step algorithm of §6:6.9 (P = H R_x H^{-1} from (6.18)-(6.19), RQ of H,
  (6.21) or the square-pixel quadratic, RQ of H diag(alpha, 1, 1)) with the printed quadratic available for the
  erratum's demonstration;
* :func:`rq`: M = K R with K upper triangular, positive diagonal, R orthogonal (the report's "QR decomposition");
* :func:`horn_alignment`: the similarity (s, R, t) minimising sum |s R x + t - y|^2 (Horn [38], closed form).
"""

from __future__ import annotations

import numpy as np

__all__ = ["diac", "iac", "calibration_from_diac", "is_positive_definite", "diac_invariance_system",
           "calibrate_from_conjugates", "unit_determinant", "svd_factorisation", "kruppa_svd_ratios",
           "focal_lengths", "homography_dlt", "two_view_calibration", "rq", "rotation_angle_deg",
           "horn_alignment", "euler_rotation", "rodrigues", "calibration_parameters", "project",
           "skew", "E_SPECIAL", "W_SVD"]

E_SPECIAL = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
W_SVD = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def skew(u) -> np.ndarray:
    u1, u2, u3 = np.asarray(u, dtype=float)
    return np.array([[0.0, -u3, u2], [u3, 0.0, -u1], [-u2, u1, 0.0]])


def diac(K) -> np.ndarray:
    K = np.asarray(K, float)
    return K @ K.T


def iac(K) -> np.ndarray:
    Ki = np.linalg.inv(np.asarray(K, float))
    return Ki.T @ Ki


def is_positive_definite(C) -> bool:
    C = np.asarray(C, float)
    C = (C + C.T) / 2
    try:
        np.linalg.cholesky(C)
        return True
    except np.linalg.LinAlgError:
        return False


def calibration_from_diac(C) -> np.ndarray | None:
    """Upper-triangular K, positive diagonal, K_33 = 1, with K K^T = C / c_33; None if C is not positive definite.
    (J C J = L L^T with J the exchange matrix gives K = J L J.)"""
    C = np.asarray(C, float)
    C = (C + C.T) / 2
    if C[2, 2] == 0:
        return None
    C = C / C[2, 2]
    J = np.eye(3)[::-1]
    try:
        L = np.linalg.cholesky(J @ C @ J)
    except np.linalg.LinAlgError:
        return None
    K = J @ L @ J
    return K / K[2, 2]


def calibration_parameters(K) -> dict:
    """(k_u, k_v, p_u, p_v, skew) of K / K_33 (seed 002 (1.8))."""
    K = np.asarray(K, float) / K[2, 2]
    return {"k_u": K[0, 0], "k_v": K[1, 1], "p_u": K[0, 2], "p_v": K[1, 2], "skew": K[0, 1]}


_BASIS = [np.array(m, float) for m in (
    [[1, 0, 0], [0, 0, 0], [0, 0, 0]], [[0, 1, 0], [1, 0, 0], [0, 0, 0]], [[0, 0, 1], [0, 0, 0], [1, 0, 0]],
    [[0, 0, 0], [0, 1, 0], [0, 0, 0]], [[0, 0, 0], [0, 0, 1], [0, 1, 0]], [[0, 0, 0], [0, 0, 0], [0, 0, 1]])]


def unit_determinant(B) -> np.ndarray:
    """B / cbrt(det B)."""
    B = np.asarray(B, float)
    return B / np.cbrt(np.linalg.det(B))


def diac_invariance_system(Bs) -> np.ndarray:
    """X (9N x 6) of (6.9) / (6.17): rows of C B^{-T} - B C in (a, b, c, d, e, f)."""
    rows = []
    for B in Bs:
        B = unit_determinant(B)
        BiT = np.linalg.inv(B).T
        rows.append(np.stack([(E @ BiT - B @ E).ravel() for E in _BASIS], axis=1))
    return np.vstack(rows)


def calibrate_from_conjugates(Bs) -> tuple:
    """(C, K or None): a = least eigenvector of X^T X (by SVD of X), C normalised c_33 = 1 (§6:4.1, §6:6.4)."""
    X = diac_invariance_system(Bs)
    a = np.linalg.svd(X)[2][-1]
    C = np.array([[a[0], a[1], a[2]], [a[1], a[3], a[4]], [a[2], a[4], a[5]]])
    if C[2, 2] != 0:
        C = C / C[2, 2]
    return C, calibration_from_diac(C)


def svd_factorisation(F) -> tuple:
    """(A, A', r, s) of §6:2: F = U diag(r, s, 0) V^T, A' = diag(r, s, 1) U^T, A = W V^T, F = A'^T E A."""
    U, S, Vt = np.linalg.svd(np.asarray(F, float))
    r, s = S[0], S[1]
    Ap = np.diag([r, s, 1.0]) @ U.T
    A = W_SVD @ Vt
    return A, Ap, r, s


def kruppa_svd_ratios(F, C, C2=None) -> np.ndarray:
    """The three ratios of (6.4): v2^T C v2 / (r^2 u1^T C' u1), -v2^T C v1 / (r s u1^T C' u2),
    v1^T C v1 / (s^2 u2^T C' u2) (C' = C by default); equal iff the Kruppa equations hold."""
    C = np.asarray(C, float)
    C2 = C if C2 is None else np.asarray(C2, float)
    U, S, Vt = np.linalg.svd(np.asarray(F, float))
    r, s = S[0], S[1]
    u1, u2 = U[:, 0], U[:, 1]
    v1, v2 = Vt[0], Vt[1]
    return np.array([v2 @ C @ v2 / (r * r * (u1 @ C2 @ u1)), -(v2 @ C @ v1) / (r * s * (u1 @ C2 @ u2)),
                     v1 @ C @ v1 / (s * s * (u2 @ C2 @ u2))])


def _rotation_to_axis(e) -> np.ndarray:
    """The image rotation about the origin taking (e_1, e_2) to the positive u-axis."""
    n = np.hypot(e[0], e[1])
    c, s = e[0] / n, e[1] / n
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def focal_lengths(F, p1=(0.0, 0.0), p2=(0.0, 0.0)) -> dict:
    """§6:5.3 in float: centre the principal points, rotate each image so its epipole is on the u-axis, read
    (a, b, c, d) of (6.10), then (6.13), (6.14).  Returns {"f1_squared", "f2_squared", "abcd", "degenerate"}
    (values NaN where undefined; ``degenerate`` the reason or None)."""
    F = np.asarray(F, float)
    T1 = np.array([[1.0, 0, p1[0]], [0, 1.0, p1[1]], [0, 0, 1.0]])
    T2 = np.array([[1.0, 0, p2[0]], [0, 1.0, p2[1]], [0, 0, 1.0]])
    F0 = T2.T @ F @ T1
    e = np.linalg.svd(F0)[2][-1]
    e2 = np.linalg.svd(F0.T)[2][-1]
    out = {"f1_squared": np.nan, "f2_squared": np.nan, "abcd": None, "degenerate": None}
    if np.hypot(e[0], e[1]) == 0 or np.hypot(e2[0], e2[1]) == 0:
        out["degenerate"] = "an epipole is at the principal point"
        return out
    R1, R2 = _rotation_to_axis(e), _rotation_to_axis(e2)
    Fn = R2 @ F0 @ R1.T  # R^{-T} = R for a rotation
    en, en2 = R1 @ e, R2 @ e2
    a = Fn[2, 2] / (en[0] * en2[0])
    b = -Fn[2, 1] / en2[0]
    c = -Fn[1, 2] / en[0]
    d = Fn[1, 1]
    out["abcd"] = (a, b, c, d)
    den1, den2 = a * c * en[2] ** 2 + b * d, a * b * en2[2] ** 2 + c * d
    k1 = -a * c * en[0] ** 2 / den1 if den1 != 0 else np.inf
    k2 = -a * b * en2[0] ** 2 / den2 if den2 != 0 else np.inf
    out["f1_squared"], out["f2_squared"] = k1, k2
    if not (np.isfinite(k1) and np.isfinite(k2)) or k1 <= 0 or k2 <= 0:
        out["degenerate"] = "k^2 or k'^2 is not a positive number (no solution, §6:5.4)"
    return out


def _normaliser(pts: np.ndarray) -> np.ndarray:
    c = pts.mean(axis=0)
    d = np.sqrt(((pts - c) ** 2).sum(axis=1)).mean()
    s = np.sqrt(2) / d if d > 0 else 1.0
    return np.array([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1.0]])


def homography_dlt(u, v, normalise: bool = True) -> np.ndarray:
    """P with v ~ P u from n >= 4 matches (n x 2 pixel arrays), §6:6.3: the least right singular vector of the
    2n x 9 design matrix.  ``normalise``: Hartley's centroid / sqrt(2) conditioning first (our choice; the report
    solves the raw system)."""
    u, v = np.asarray(u, float), np.asarray(v, float)
    T, T2 = (_normaliser(u), _normaliser(v)) if normalise else (np.eye(3), np.eye(3))
    uh = (T @ np.column_stack([u, np.ones(len(u))]).T).T
    vh = (T2 @ np.column_stack([v, np.ones(len(v))]).T).T
    rows = []
    for x, y in zip(uh, vh):
        rows.append(np.concatenate([y[2] * x, np.zeros(3), -y[0] * x]))
        rows.append(np.concatenate([np.zeros(3), y[2] * x, -y[1] * x]))
    P = np.linalg.svd(np.array(rows))[2][-1].reshape(3, 3)
    P = np.linalg.inv(T2) @ P @ T
    return P / np.cbrt(np.linalg.det(P))


def rq(M) -> tuple:
    """(K, R): M = K R, K upper triangular with positive diagonal, R orthogonal (det R = sign det M)."""
    M = np.asarray(M, float)
    J = np.eye(3)[::-1]
    Q, U = np.linalg.qr((J @ M).T)
    K = J @ U.T @ J
    R = J @ Q.T
    D = np.diag(np.sign(np.diag(K)))
    return K @ D, D @ R


def rotation_angle_deg(P) -> float:
    """The rotation angle of the conjugate-of-rotation P (det 1): arccos((tr P - 1) / 2), in degrees."""
    P = unit_determinant(P)
    return float(np.degrees(np.arccos(np.clip((np.trace(P) - 1) / 2, -1.0, 1.0))))


def _null(M: np.ndarray, k: int = 1) -> np.ndarray:
    return np.linalg.svd(M)[2][-k:]


def two_view_calibration(P, constraint: str = "zero-skew", printed_quadratic: bool = False) -> dict:
    """The algorithm of §6:6.9 for one transform P between two images from the same place.

    1. det P = 1; 2. theta from the complex eigenvalues (cos theta = (tr P - 1)/2); 3. H = (h_1, h_2, h_3) from
    (6.18) (P - I) h_1 = 0 and (6.19), least squares (smallest singular vectors); 4. H = K R (RQ, det H > 0);
    5. alpha > 0 from (6.21) (zero skew) or from the square-pixel quadratic (the corrected one; the printed one with
    ``printed_quadratic=True``), keeping the root with the smaller skew; 6. K' from the RQ of H diag(alpha, 1, 1).
    Returns {"K", "angle", "alpha", "H", "candidates"}; K is None when no positive alpha^2 exists."""
    P = unit_determinant(P)
    c = np.clip((np.trace(P) - 1) / 2, -1.0, 1.0)
    s = np.sqrt(1 - c * c)
    h1 = _null(P - np.eye(3))[0]
    I = np.eye(3)
    big = np.block([[P - c * I, -s * I], [s * I, P - c * I]])
    w = _null(big)[0]
    H = np.column_stack([h1, w[:3], w[3:]])
    if np.linalg.det(H) < 0:
        H[:, 0] = -H[:, 0]
    K, R = rq(H)
    K = K / K[2, 2]
    k11, k12, k22 = K[0, 0], K[0, 1], K[1, 1]
    r11, r21, r31 = R[0, 0], R[1, 0], R[2, 0]
    if constraint == "zero-skew":
        den = k11 * r11 * r21 - k12 * (r11 ** 2 - 1)
        cands = [(k11 * r11 * r21 - k12 * r11 ** 2) / den] if den != 0 else []
    elif constraint == "square-pixels":
        if printed_quadratic:
            q = (k11 ** 2 * r31 ** 2, k11 ** 2 * (1 - r31 ** 2) - k22 ** 2 * (1 - r11 ** 2), -k22 ** 2 * r11 ** 2)
        else:
            u = 1 - r11 ** 2
            q = (k11 ** 2 * r31 ** 2 - k22 ** 2 * u * u, k11 ** 2 * (1 - r31 ** 2) - 2 * k22 ** 2 * r11 ** 2 * u,
                 -k22 ** 2 * r11 ** 4)
        roots = np.roots(q) if q[0] != 0 else np.array([-q[2] / q[1]])
        cands = [float(x.real) for x in np.atleast_1d(roots) if abs(x.imag) < 1e-12 * max(1, abs(x))]
    else:
        raise ValueError("constraint is 'zero-skew' or 'square-pixels'")
    best = None
    sols = []
    for a2 in cands:
        if not a2 > 0:
            continue
        Kp, _ = rq(H @ np.diag([np.sqrt(a2), 1.0, 1.0]))
        Kp = Kp / Kp[2, 2]
        sols.append(Kp)
        if best is None or abs(Kp[0, 1]) < abs(best[0, 1]):
            best = Kp
    return {"K": best, "angle": float(np.degrees(np.arccos(c))), "alpha_squared": cands, "H": H,
            "candidates": sols}


def horn_alignment(X, Y) -> tuple:
    """(s, R, t) minimising sum_i |s R x_i + t - y_i|^2 (Horn [38]; SVD form), X and Y n x 3."""
    X, Y = np.asarray(X, float), np.asarray(Y, float)
    mx, my = X.mean(axis=0), Y.mean(axis=0)
    A, B = X - mx, Y - my
    U, S, Vt = np.linalg.svd(B.T @ A)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    s = np.trace(np.diag(S) @ D) / (A ** 2).sum()
    return s, R, my - s * R @ mx


def rodrigues(w) -> np.ndarray:
    """exp([w]_x), the rotation through |w| about w."""
    w = np.asarray(w, float)
    th = np.linalg.norm(w)
    if th < 1e-300:
        return np.eye(3) + skew(w)
    k = skew(w / th)
    return np.eye(3) + np.sin(th) * k + (1 - np.cos(th)) * k @ k


def euler_rotation(theta, phi, kappa) -> np.ndarray:
    """Delta(theta, phi, kappa) = R_x(theta) R_y(phi) R_z(kappa) (Eulerian angles of §6:3.1)."""
    cx, sx, cy, sy, cz, sz = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi), np.cos(kappa), np.sin(kappa)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


def project(P, X) -> np.ndarray:
    """Pixel coordinates (n x 2) of the points X (n x 3 or n x 4 homogeneous) under the 3x4 (or 3x3) matrix P."""
    P, X = np.asarray(P, float), np.asarray(X, float)
    if P.shape[1] == 4 and X.shape[1] == 3:
        X = np.column_stack([X, np.ones(len(X))])
    u = X @ P.T
    return u[:, :2] / u[:, 2:3]
