"""Float mirror of :mod:`exactchiral.estimation.fundamental_theory` (numpy float64 in and out): (2.13) and the
report's SVD factorisation of F (§2:2.2).

``svd_factorisation(F, alpha) -> (S, M, t)``: numpy's SVD ``F = U diag(r, s, s3) V^T`` (s3 ~ 0 for a fundamental
matrix), ``S = U Z U^T = [t]_x`` with ``t = -det(U) u_3`` and ``M = U E diag(r, s, alpha) V^T``, so that
``S M = U diag(r, s, 0) V^T``: F itself when F has rank 2, its closest rank-2 matrix in the Frobenius norm
otherwise (§2:3, Tsai-Huang).
"""

from __future__ import annotations

import numpy as np

__all__ = ["E", "Z", "svd_factorisation", "fundamental_213"]

E = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
Z = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])


def _skew(t) -> np.ndarray:
    t1, t2, t3 = np.asarray(t, dtype=float)
    return np.array([[0.0, -t3, t2], [t3, 0.0, -t1], [-t2, t1, 0.0]])


def svd_factorisation(F, alpha: float = 1.0) -> tuple:
    """``(S, M, t)`` of the report's recipe (see the module docstring)."""
    F = np.asarray(F, dtype=float)
    if F.shape != (3, 3):
        raise ValueError(f"F is a 3x3 matrix, got shape {F.shape}")
    U, d, Vt = np.linalg.svd(F)
    S = U @ Z @ U.T
    M = U @ E @ np.diag([d[0], d[1], float(alpha)]) @ Vt
    t = -np.linalg.det(U) * U[:, 2]
    return S, M, t


def fundamental_213(P, P2) -> np.ndarray:
    """(2.13): ``[M'(c - c')]_x M' M^{-1}`` for finite cameras (float)."""
    P, P2 = np.asarray(P, dtype=float), np.asarray(P2, dtype=float)
    M, M2 = P[:, :3], P2[:, :3]
    c, c2 = -np.linalg.solve(M, P[:, 3]), -np.linalg.solve(M2, P2[:, 3])
    return _skew(M2 @ (c - c2)) @ M2 @ np.linalg.inv(M)
