"""Float mirror of :mod:`exactchiral.estimation.kr` and the camera model (numpy float64 in and out).

``kr_decomposition(P) -> (K, R, c, lam)`` with ``P = lam K R [I | -c]``, K upper triangular with positive
diagonal and ``K_33 = 1``, R a rotation (det +1); for ``det M < 0`` the decomposition is of -P (``lam < 0``), as
in the exact module.  The RQ step is numpy's QR of the row-reversed transpose (no optional package needed).
"""

from __future__ import annotations

import numpy as np

__all__ = ["rq", "kr_decomposition", "camera_from_krc"]

_J = np.fliplr(np.eye(3))


def rq(M) -> tuple:
    """``M = K R`` with K upper triangular (positive diagonal) and R orthogonal (det R = sign det M)."""
    M = np.asarray(M, dtype=float)
    if M.shape != (3, 3):
        raise ValueError(f"rq needs a 3x3 matrix, got shape {M.shape}")
    Qt, Rt = np.linalg.qr((_J @ M).T)
    K = _J @ Rt.T @ _J
    R = _J @ Qt.T
    S = np.diag(np.sign(np.diag(K)))
    return K @ S, S @ R


def kr_decomposition(P) -> tuple:
    """``(K, R, c, lam)`` with ``P = lam K R [I | -c]`` (see the module docstring)."""
    P = np.asarray(P, dtype=float)
    if P.shape != (3, 4):
        raise ValueError(f"a camera is a 3x4 matrix, got shape {P.shape}")
    M = P[:, :3]
    d = np.linalg.det(M)
    if d == 0:
        raise ValueError("the camera is at infinity (det M = 0): K, R are defined for finite cameras only")
    sigma = 1.0 if d > 0 else -1.0
    K, R = rq(sigma * M)
    lam = sigma * K[2, 2]
    c = -np.linalg.solve(M, P[:, 3])
    return K / K[2, 2], R, c, lam


def camera_from_krc(K, R, c) -> np.ndarray:
    """(1.6): ``K R [I | -c]``."""
    M = np.asarray(K, dtype=float) @ np.asarray(R, dtype=float)
    return np.hstack([M, -(M @ np.asarray(c, dtype=float))[:, None]])
