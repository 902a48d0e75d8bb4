"""Float mirror of :mod:`exactchiral.tensors` (same names and conventions, numpy float64 in and out).

Conventions as in :mod:`exactchiral.tensors.conventions`: ``"hartley-mundy"`` F[j, i] (u'^T F u = 0), T[i, q, r]
with axis 0 the covariant index of view 1, Q[p, q, r, s]; ``"triggs"`` = F^T / 24, T / 24, Q / 24.  Estimation
uses the SVD (the least singular vector), as seed 002 §5:2.5 does; there is no exact rank here, only the float
singular values, returned so the caller can see how close to degenerate the system is.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

__all__ = ["skew", "fundamental_matrix", "trifocal_tensor", "quadrifocal_tensor", "epipole", "epipolar",
           "trilinear_529", "point_line_line", "line_transfer", "point_transfer", "quadrilinear_539",
           "design_fundamental", "design_trifocal", "design_quadrifocal", "estimate_fundamental",
           "estimate_trifocal", "estimate_quadrifocal", "epipoles_from_trifocal", "all_matching_tensors"]

_CONV = ("hartley-mundy", "triggs")


def _cam(P) -> np.ndarray:
    P = np.asarray(P, dtype=float)
    if P.shape != (3, 4):
        raise ValueError(f"a camera is a 3x4 matrix, got shape {P.shape}")
    return P


def _check(convention: str) -> None:
    if convention not in _CONV:
        raise ValueError(f"unknown convention {convention!r}; expected one of {_CONV}")


def skew(u) -> np.ndarray:
    u1, u2, u3 = np.asarray(u, dtype=float)
    return np.array([[0.0, -u3, u2], [u3, 0.0, -u1], [-u2, u1, 0.0]])


def fundamental_matrix(A, B, convention: str = "hartley-mundy") -> np.ndarray:
    """(5.19) F[j, i] = (-1)^{i+j} det[~a^i; ~b^j]; Triggs: F^T / 24."""
    _check(convention)
    A, B = _cam(A), _cam(B)
    F = np.empty((3, 3))
    for j in range(3):
        for i in range(3):
            F[j, i] = (-1) ** (i + j) * np.linalg.det(np.vstack([np.delete(A, i, 0), np.delete(B, j, 0)]))
    return F if convention == "hartley-mundy" else F.T / 24


def trifocal_tensor(A, B, C, convention: str = "hartley-mundy") -> np.ndarray:
    """(5.30) T[i, q, r] = (-1)^{i+1} det[~a^i; b^q; c^r] (1-based i); Triggs: T / 24."""
    _check(convention)
    A, B, C = _cam(A), _cam(B), _cam(C)
    T = np.empty((3, 3, 3))
    for i in range(3):
        rest = np.delete(A, i, 0)
        for q in range(3):
            for r in range(3):
                T[i, q, r] = (-1) ** i * np.linalg.det(np.vstack([rest, B[q], C[r]]))
    return T if convention == "hartley-mundy" else T / 24


def quadrifocal_tensor(A, B, C, D, convention: str = "hartley-mundy") -> np.ndarray:
    """(5.40) Q[p, q, r, s] = det[a^p; b^q; c^r; d^s]; Triggs: Q / 24."""
    _check(convention)
    A, B, C, D = (_cam(P) for P in (A, B, C, D))
    rows = np.stack(np.meshgrid(range(3), range(3), range(3), range(3), indexing="ij"), -1).reshape(-1, 4)
    mats = np.stack([A[rows[:, 0]], B[rows[:, 1]], C[rows[:, 2]], D[rows[:, 3]]], axis=1)
    Q = np.linalg.det(mats).reshape(3, 3, 3, 3)
    return Q if convention == "hartley-mundy" else Q / 24


def _cramer(A) -> np.ndarray:
    return np.array([(-1) ** (i + 1) * np.linalg.det(np.delete(A, i, 1)) for i in range(4)])


def epipole(*, image, of, convention: str = "hartley-mundy") -> np.ndarray:
    """The epipole in the image of ``image`` = B of the centre of ``of`` = A: B c_A (Cramer centre); Triggs:
    -B c_A / 24; "triggs-table": B c_A / 24 (the exact :func:`exactchiral.tensors.epipole`)."""
    e = _cam(image) @ _cramer(_cam(of))
    return {"hartley-mundy": e, "triggs": -e / 24, "triggs-table": e / 24}[convention]


def epipolar(F, u1, u2, convention: str = "hartley-mundy") -> float:
    _check(convention)
    F, u1, u2 = (np.asarray(x, dtype=float) for x in (F, u1, u2))
    return float(u2 @ F @ u1) if convention == "hartley-mundy" else float(u1 @ F @ u2)


def trilinear_529(T, u, u1, u2) -> np.ndarray:
    """(5.29) as [u']_x M(u) [u'']_x^T."""
    M = np.einsum("i,iqr->qr", np.asarray(u, float), np.asarray(T, float))
    return skew(u1) @ M @ skew(u2).T


def point_line_line(T, u, l1, l2) -> float:
    return float(np.einsum("i,q,r,iqr->", u, l1, l2, np.asarray(T, float)))


def line_transfer(T, l1, l2) -> np.ndarray:
    return np.einsum("q,r,pqr->p", l1, l2, np.asarray(T, float))


def point_transfer(T, u, u1, i: int = 0, j: int = 1) -> np.ndarray:
    M = np.einsum("k,kqr->qr", np.asarray(u, float), np.asarray(T, float))
    u1 = np.asarray(u1, float)
    return u1[i] * M[j] - u1[j] * M[i]


def quadrilinear_539(Q, u, u1, u2, u3) -> np.ndarray:
    S = [skew(x) for x in (u, u1, u2, u3)]
    return np.einsum("wp,xq,yr,zs,pqrs->wxyz", *S, np.asarray(Q, float))


def design_fundamental(pairs, convention: str = "hartley-mundy") -> np.ndarray:
    _check(convention)
    return np.array([np.kron(b, a) if convention == "hartley-mundy" else np.kron(a, b)
                     for a, b in ((np.asarray(p, float), np.asarray(q, float)) for p, q in pairs)])


def design_trifocal(triples) -> np.ndarray:
    """(5.48) blocks kron(u, [u']_x, [u'']_x) for point triples."""
    return np.vstack([np.kron(np.kron(np.asarray(u, float)[None, :], skew(a)), skew(b)) for u, a, b in triples])


def design_quadrifocal(quads) -> np.ndarray:
    """(5.41) blocks kron([u]_x, [u']_x, [u'']_x, [u''']_x)."""
    out = []
    for pts in quads:
        K = np.ones((1, 1))
        for x in pts:
            K = np.kron(K, skew(x))
        out.append(K)
    return np.vstack(out)


def _least(D: np.ndarray, shape) -> tuple:
    _, s, Vt = np.linalg.svd(D)
    return Vt[-1].reshape(shape), s


def estimate_fundamental(pairs, convention: str = "hartley-mundy") -> tuple:
    """``(F, singular values)``: the least right singular vector of the design matrix."""
    return _least(design_fundamental(pairs, convention), (3, 3))


def estimate_trifocal(triples) -> tuple:
    return _least(design_trifocal(triples), (3, 3, 3))


def estimate_quadrifocal(quads) -> tuple:
    return _least(design_quadrifocal(quads), (3, 3, 3, 3))


def epipoles_from_trifocal(T) -> tuple:
    """Least singular vectors of the stacked left / right null vectors of the slices (seed 002 §5:2.8 step 5)."""
    T = np.asarray(T, float)
    left = np.array([np.linalg.svd(T[i].T)[2][-1] for i in range(3)])
    right = np.array([np.linalg.svd(T[i])[2][-1] for i in range(3)])
    return np.linalg.svd(left)[2][-1], np.linalg.svd(right)[2][-1]


def all_matching_tensors(cameras, convention: str = "hartley-mundy") -> dict:
    """Same keys as the exact function; each tensor by its own determinant recipe."""
    cams = [_cam(P) for P in cameras]
    m = len(cams)
    out = {}
    for a in range(m):
        for b in range(m):
            if a != b:
                out["e", a, b] = epipole(image=cams[b], of=cams[a], convention=convention)
    for a, b in combinations(range(m), 2):
        out["F", a, b] = fundamental_matrix(cams[a], cams[b], convention)
    for a in range(m):
        for b, c in combinations([x for x in range(m) if x != a], 2):
            out["T", a, b, c] = trifocal_tensor(cams[a], cams[b], cams[c], convention)
    for quad in combinations(range(m), 4):
        out[("Q",) + quad] = quadrifocal_tensor(*(cams[k] for k in quad), convention=convention)
    return out
