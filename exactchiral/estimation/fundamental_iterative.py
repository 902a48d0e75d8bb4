"""The iterative estimators of F that seed 002 §2:3.6 compares the 8-point algorithm with (float; scipy).

* :func:`gold_standard` — "Minimizing point displacement" (method 4, the report's "optimal" algorithm, its refs.
  [29, 30]): find F with det F = 0 and points u^_i <-> u^'_i with ``u^'_i^T F u^_i = 0`` exactly that minimise
  ``sum_i d(u^_i, u_i)^2 + d(u^'_i, u'_i)^2``.  Parametrised as a projective reconstruction: ``P = [I | 0]``,
  ``P' = [M | t]`` (12 parameters) and one point ``X_i = (x, y, z, 1)`` per match; the fitted images are
  ``u^_i = P X_i``, ``u^'_i = P' X_i`` and ``F = [t]_x M``.
* :func:`minimise_epipolar_distance` — "Minimizing the epipolar distances" (Luong's method as implemented by Long
  Quan, refs. [44, 9]): F with a 7-parameter parametrisation (rank 2 built in), minimising the squared
  point-to-epipolar-line distances in both images.  Here ``F^ = R(a) diag(1, s, 0) R(b)^T`` (two rotation vectors
  and one ratio: 7 parameters).

Both run in the isotropically normalised frame (§2:3.4) for conditioning, with residuals measured in pixels, and
start from the normalised 8-point estimate.  The optimiser is ``scipy.optimize.least_squares`` with the analytic
Jacobian (the gold standard: MINPACK's Levenberg-Marquardt for few matches, the trust region reflective method with
the sparse Jacobian for more); scipy is optional (:func:`exactchiral.optional.require`).
"""

from __future__ import annotations

import numpy as np

from ..floating import eight_point as ep
from ..floating.tensors import skew
from ..optional import require

__all__ = ["gold_standard", "minimise_epipolar_distance", "rotation_from_vector", "LM_LIMIT"]

#: the gold standard uses MINPACK's Levenberg-Marquardt (dense) for 12..LM_LIMIT matches, the sparse trust region
#: reflective method otherwise (measured: the faster of the two in each range)
LM_LIMIT = 30


def rotation_from_vector(w) -> np.ndarray:
    """The rotation exp([w]_x) (Rodrigues' formula)."""
    w = np.asarray(w, dtype=float)
    th = np.linalg.norm(w)
    W = skew(w)
    if th < 1e-12:
        return np.eye(3) + W
    return np.eye(3) + np.sin(th) / th * W + (1 - np.cos(th)) / th ** 2 * (W @ W)


def _normalised(u1, u2):
    u1, u2 = ep.homogeneous(u1), ep.homogeneous(u2)
    T1, T2 = ep.isotropic_transform(u1), ep.isotropic_transform(u2)
    a, b = u1 @ T1.T, u2 @ T2.T
    return a[:, :2] / a[:, 2:3], b[:, :2] / b[:, 2:3], T1, T2


def gold_standard(u1, u2, F0=None, max_nfev: int = 200) -> tuple:
    """``(F, info)``: the maximum-likelihood F under Gaussian pixel noise (module doc), from the normalised
    8-point estimate (or ``F0``).  ``info``: the corrected points ``(u^, u^')`` in pixels, the final cost
    ``sum d^2`` (pixels^2) and scipy's status."""
    least_squares = require("scipy.optimize").least_squares
    sparse = require("scipy.sparse")
    a, b, T1, T2 = _normalised(u1, u2)
    n = len(a)
    Fn = ep.transformed_fundamental(ep.eight_point(u1, u2) if F0 is None else F0, T1, T2)
    P1, P2 = ep.cameras_from_fundamental(Fn)
    X = ep.triangulate_linear(P1, P2, a, b)
    X = X[:, :3] / X[:, 3:4]
    s1, s2 = T1[0, 0], T2[0, 0]

    rows, cols = _jacobian_pattern(n)

    def residuals(p):
        M, Xh = p[:12].reshape(3, 4), np.hstack([p[12:].reshape(n, 3), np.ones((n, 1))])
        y = Xh @ M.T
        return np.concatenate([((Xh[:, :2] / Xh[:, 2:3] - a) / s1).ravel(), ((y[:, :2] / y[:, 2:3] - b) / s2).ravel()])

    # MINPACK's Levenberg-Marquardt on the dense Jacobian is the faster of scipy's methods for few matches (it
    # needs at least as many residuals as parameters: 4 N >= 12 + 3 N); beyond LM_LIMIT the sparse trust region
    dense = 12 <= n <= LM_LIMIT

    def jacobian(p):
        M, Xh = p[:12].reshape(3, 4), np.hstack([p[12:].reshape(n, 3), np.ones((n, 1))])
        J = sparse.csr_matrix((_jacobian_values(M, Xh, s1, s2), (rows, cols)), shape=(4 * n, 12 + 3 * n))
        return J.toarray() if dense else J

    x0 = np.concatenate([P2.ravel(), X.ravel()])
    if dense:
        res = least_squares(residuals, x0, jac=jacobian, method="lm", max_nfev=max_nfev)
    else:
        res = least_squares(residuals, x0, jac=jacobian, method="trf", x_scale="jac", max_nfev=max_nfev)
    M = res.x[:12].reshape(3, 4)
    F = ep.unit(ep.denormalise(skew(M[:, 3]) @ M[:, :3], T1, T2))
    r = res.fun
    fitted1 = ep.pixels(u1) + np.reshape(r[:2 * n], (n, 2))
    fitted2 = ep.pixels(u2) + np.reshape(r[2 * n:], (n, 2))
    return F, {"points": (fitted1, fitted2), "cost": float(r @ r), "status": int(res.status),
               "X": np.hstack([res.x[12:].reshape(n, 3), np.ones((n, 1))]), "P2": M, "T": (T1, T2)}


def _jacobian_pattern(n: int) -> tuple:
    """Row and column indices of the nonzero entries of the gold standard's Jacobian, in the order of
    :func:`_jacobian_values`: residuals (x1, y1 of each point in image 1, then x2, y2 in image 2), parameters
    (the 12 entries of P' row-major, then x, y, z of each point)."""
    i = np.arange(n)
    r1 = np.repeat(np.stack([2 * i, 2 * i + 1], 1), 3, axis=1)            # (n, 6): image-1 rows vs X_i
    c1 = np.tile(12 + 3 * i[:, None] + np.arange(3), 2)
    r2 = 2 * n + np.repeat(np.stack([2 * i, 2 * i + 1], 1), 15, axis=1)   # (n, 30): image-2 rows vs P', X_i
    c2 = np.tile(np.concatenate([np.broadcast_to(np.arange(12), (n, 12)), 12 + 3 * i[:, None] + np.arange(3)], 1), 2)
    return np.concatenate([r1.ravel(), r2.ravel()]), np.concatenate([c1.ravel(), c2.ravel()])


def _jacobian_values(M, Xh, s1: float, s2: float) -> np.ndarray:
    """The nonzero Jacobian entries (quotient rule) in the order of :func:`_jacobian_pattern`."""
    n = len(Xh)
    x, yy, z = Xh[:, 0], Xh[:, 1], Xh[:, 2]
    J1 = np.stack([1 / z, np.zeros(n), -x / z ** 2, np.zeros(n), 1 / z, -yy / z ** 2], 1) / s1
    y = Xh @ M.T
    w = y[:, 2:3]
    out = []
    for k in range(2):
        dM = np.zeros((n, 12))
        dM[:, 4 * k:4 * k + 4] = Xh / w
        dM[:, 8:12] = -y[:, k:k + 1] * Xh / w ** 2
        dX = (M[k, :3][None, :] * w - y[:, k:k + 1] * M[2, :3][None, :]) / w ** 2
        out.append(np.hstack([dM, dX]) / s2)
    J2 = np.stack(out, 1).reshape(n, 30)
    return np.concatenate([J1.ravel(), J2.ravel()])


def _rank2(p) -> np.ndarray:
    return rotation_from_vector(p[:3]) @ np.diag([1.0, p[6], 0.0]) @ rotation_from_vector(p[3:6]).T


def _log_rotation(R) -> np.ndarray:
    """A rotation vector w with exp([w]_x) = R (R a rotation; the angle pi case by its eigenvector)."""
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    th = np.arccos(c)
    if th < 1e-12:
        return np.zeros(3)
    if np.pi - th < 1e-6:
        vals, vecs = np.linalg.eigh((R + R.T) / 2)
        return th * vecs[:, np.argmax(vals)]
    return th / (2 * np.sin(th)) * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


def minimise_epipolar_distance(u1, u2, F0=None, max_nfev: int = 200) -> tuple:
    """``(F, info)``: the rank-2 F minimising ``sum_i d(u'_i, F u_i)^2 + d(u_i, F^T u'_i)^2`` (pixels), from the
    normalised 8-point estimate (or ``F0``); ``info`` has the final cost and scipy's status."""
    least_squares = require("scipy.optimize").least_squares
    u1, u2 = ep.homogeneous(u1), ep.homogeneous(u2)
    T1, T2 = ep.isotropic_transform(u1), ep.isotropic_transform(u2)
    Fn = ep.transformed_fundamental(ep.eight_point(u1, u2) if F0 is None else F0, T1, T2)
    U, s, Vt = np.linalg.svd(Fn)
    U, V = U * np.sign(np.linalg.det(U)), Vt.T * np.sign(np.linalg.det(Vt))
    # U diag(s) V^T is unchanged up to the sign of F when both U and V are negated: a rank-2 F is fixed up to scale
    p0 = np.concatenate([_log_rotation(U), _log_rotation(V), [s[1] / s[0]]])

    def residuals(p):
        d2, d1 = _signed_distances(ep.denormalise(_rank2(p), T1, T2), u1, u2)
        return np.concatenate([d2, d1])

    res = least_squares(residuals, p0, method="trf", max_nfev=max_nfev)
    F = ep.unit(ep.denormalise(_rank2(res.x), T1, T2))
    return F, {"cost": float(res.fun @ res.fun), "status": int(res.status)}


def _signed_distances(F, u1, u2) -> tuple:
    a, b = u1 / u1[:, 2:3], u2 / u2[:, 2:3]
    l2, l1 = ep.epipolar_lines(F, a, b)
    eps = np.einsum("ij,ij->i", b, l2)
    return eps / np.hypot(l2[:, 0], l2[:, 1]), eps / np.hypot(l1[:, 0], l1[:, 1])
