"""Float mirror of :mod:`exactchiral.geometry` (same names, numpy float64 in and out).

The conventions are those of the exact module: Cramer's rule centre c_i = (-1)^i det(A without column i)
(seed 000 §7), normalised centre [-G^{-1} t; 1], principal ray n_A = det(G) A_{3,.}^T, depth of seed 000 eq. (2).
"""

from __future__ import annotations

import numpy as np

N_INF = np.array([0.0, 0.0, 0.0, 1.0])


def _cam(A) -> np.ndarray:
    A = np.asarray(A, dtype=float)
    if A.shape != (3, 4):
        raise ValueError(f"a camera is a 3x4 matrix, got shape {A.shape}")
    return A


def det_G(A) -> float:
    return float(np.linalg.det(_cam(A)[:, :3]))


def cramer_center(A) -> np.ndarray:
    """c_i = (-1)^i det(A without column i), i = 1..4."""
    A = _cam(A)
    c = np.empty(4)
    for i in range(4):
        minor = np.linalg.det(np.delete(A, i, axis=1))
        c[i] = minor if (i + 1) % 2 == 0 else -minor
    return c


def center(A) -> np.ndarray:
    """[-G^{-1} t; 1]."""
    A = _cam(A)
    return np.append(-np.linalg.solve(A[:, :3], A[:, 3]), 1.0)


def principal_ray(A) -> np.ndarray:
    A = _cam(A)
    return det_G(A) * A[2]


def project(A, q) -> np.ndarray:
    return _cam(A) @ np.asarray(q, dtype=float)


def depth(A, q) -> float:
    """depth(q; A) of seed 000 eq. (2)."""
    A = _cam(A)
    q = np.asarray(q, dtype=float)
    return float(principal_ray(A) @ q / (abs(det_G(A)) * np.linalg.norm(A[2, :3]) * q[3]))


def depth_sign(A, q) -> int:
    """The sign of n_A^T q times the sign of q_4, computed in float64 (no error bound); like the exact
    function, an error at infinity (q_4 = 0), where depth is undefined."""
    q = np.asarray(q, dtype=float)
    if q[3] == 0:
        raise ValueError("depth (seed 000 eq. (2)) is undefined for points at infinity (q_4 = 0)")
    return int(np.sign(principal_ray(A) @ q) * np.sign(q[3]))


def epipole(*, image, of) -> np.ndarray:
    """The float :func:`exactchiral.geometry.epipole` (normalised centre): ``image`` times the centre of ``of``."""
    return _cam(image) @ center(of)


def N(cameras) -> np.ndarray:
    """[n_1 ... n_m n_inf], 4 x (m+1)."""
    return np.column_stack([principal_ray(A) for A in cameras] + [N_INF])


def transformed(A, H) -> np.ndarray:
    """A H^{-1}."""
    return _cam(A) @ np.linalg.inv(np.asarray(H, dtype=float))
