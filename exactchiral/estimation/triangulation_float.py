"""The Polynomial method of seed 002 §2:4.3 in float64 (numpy), vectorised over correspondences: the float mirror
of :mod:`.triangulation` (same pencil rule, same cost, same critical sextic), with no guarantee.

Shapes: ``F`` (3, 3); ``pts1``, ``pts2`` (n, 2) image points; quadratics are (n, 3) coefficient arrays, lowest
degree first; the sextic g is (n, 7).  The minimum is taken, as the seed suggests, over s at the real part of
every root of g (real or complex: "which saves the trouble of determining if a root is real or complex") and at
t = oo.  The roots are the eigenvalues of the companion matrices, batched (``numpy.linalg.eigvals``).

Also here: OpenCV's ``cv2.correctMatches`` (the same method in C++; OpenCV 5.x checked: it takes F with
``x2^T F x1 = 0``, the Hartley-Mundy convention of (2.21)) through :mod:`exactchiral.optional`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..optional import require

__all__ = ["FloatPencil", "float_pencil", "cost_quadratics", "critical_sextic", "cost_at", "FloatCorrection",
           "optimal_correction", "opencv_correct_matches", "correction_cost", "epipolar_residual"]


@dataclass
class FloatPencil:
    """lambda(t) = L0 + t L1, lambda'(t) = M0 + t M1 (each shape (3,)), and the pencil rule's name."""

    L0: np.ndarray
    L1: np.ndarray
    M0: np.ndarray
    M1: np.ndarray
    kind: str


def float_pencil(F, e1=None) -> FloatPencil:
    """The pencil of :func:`.triangulation.epipolar_pencil` in float64; e1 (F e1 = 0) from the SVD unless given
    (its sign is irrelevant).  The rule's test e1_3 != 0 becomes |e1_3| > 1e-12 |e1|."""
    F = np.asarray(F, dtype=float)
    if e1 is None:
        e1 = np.linalg.svd(F)[2][-1]
    e1 = np.asarray(e1, dtype=float)
    n = np.linalg.norm(e1)
    if abs(e1[2]) > 1e-12 * n:
        p, q, kind = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), "slope"
    elif abs(e1[1]) > 1e-12 * n:
        p, q, kind = np.array([0, 0, 1.0]), np.array([1.0, 0, 0]), "x-axis"
    else:
        p, q, kind = np.array([0, 0, 1.0]), np.array([0, 1.0, 0]), "y-axis"
    return FloatPencil(np.cross(e1, p), np.cross(e1, q), F @ p, F @ q, kind)


def _line_terms(L0, L1, pts):
    """(N, D) quadratics (n, 3): N = (l(t).u)^2, D = l1(t)^2 + l2(t)^2."""
    a = pts @ L0[:2] + L0[2]
    b = pts @ L1[:2] + L1[2]
    N = np.stack([a * a, 2 * a * b, b * b], axis=1)
    D = np.array([L0[0] ** 2 + L0[1] ** 2, 2 * (L0[0] * L1[0] + L0[1] * L1[1]), L1[0] ** 2 + L1[1] ** 2])
    return N, np.broadcast_to(D, N.shape)


def cost_quadratics(pencil: FloatPencil, pts1, pts2) -> tuple:
    """(N1, D1, N2, D2), each (n, 3): s(t) = N1/D1 + N2/D2."""
    pts1, pts2 = np.asarray(pts1, float), np.asarray(pts2, float)
    N1, D1 = _line_terms(pencil.L0, pencil.L1, pts1)
    N2, D2 = _line_terms(pencil.M0, pencil.M1, pts2)
    return N1, D1, N2, D2


def _pmul(a, b):
    """Batched polynomial product of (n, i) and (n, j) coefficient arrays."""
    out = np.zeros((a.shape[0], a.shape[1] + b.shape[1] - 1))
    for i in range(a.shape[1]):
        out[:, i:i + b.shape[1]] += a[:, i:i + 1] * b
    return out


def _deriv(a):
    return a[:, 1:] * np.arange(1, a.shape[1])


def critical_sextic(N1, D1, N2, D2) -> np.ndarray:
    """g = A1 D2^2 + A2 D1^2 (n, 7), A_k = N_k' D_k - N_k D_k' (its t^3 coefficient cancels)."""
    def A(N, D):
        return _pmul(_deriv(N), D)[:, :3] - _pmul(N, _deriv(D))[:, :3]
    return _pmul(A(N1, D1), _pmul(D2, D2)) + _pmul(A(N2, D2), _pmul(D1, D1))


def _ev(c, t):
    acc = np.zeros_like(t)
    for k in range(c.shape[-1] - 1, -1, -1):
        acc = acc * t + c[..., k]
    return acc


def cost_at(N1, D1, N2, D2, t) -> np.ndarray:
    """s(t) for t of shape (n,) or (n, k) (rows broadcast); +inf where a denominator is 0."""
    t = np.asarray(t, float)
    ex = (slice(None),) + (None,) * (t.ndim - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (_ev(N1[ex], t) / _ev(D1[ex], t)) + (_ev(N2[ex], t) / _ev(D2[ex], t))
    return np.where(np.isnan(s), np.inf, s)


def _cost_inf(N1, D1, N2, D2):
    with np.errstate(divide="ignore", invalid="ignore"):
        s = N1[:, 2] / D1[:, 2] + N2[:, 2] / D2[:, 2]
    return np.where(np.isnan(s), np.inf, s)


def _roots(g) -> np.ndarray:
    """All complex roots of each sextic (n, 6), NaN-padded where the degree is lower (batched companions)."""
    n = g.shape[0]
    out = np.full((n, 6), np.nan + 0j)
    scale = np.max(np.abs(g), axis=1)
    lead = np.abs(g[:, 6]) > 1e-14 * np.where(scale > 0, scale, 1)
    if np.any(lead):
        c = g[lead] / g[lead, 6:7]
        comp = np.zeros((c.shape[0], 6, 6))
        comp[:, 1:, :5] = np.eye(5)
        comp[:, :, 5] = -c[:, :6]
        out[lead] = np.linalg.eigvals(comp)
    for i in np.nonzero(~lead)[0]:  # degree drop: numpy's roots on the polynomial without its negligible top
        c = g[i].copy()               # coefficients (rounding residue of the vanishing ones, e.g. 1e-59)
        while len(c) > 1 and abs(c[-1]) <= 1e-14 * scale[i]:
            c = c[:-1]
        r = np.roots(c[::-1]) if scale[i] > 0 else np.array([])
        out[i, :len(r)] = r
    return out


@dataclass
class FloatCorrection:
    """corrected1, corrected2 (n, 2); cost (n,); t (n,), +inf where the optimum is t = oo; roots (n, 6)."""

    corrected1: np.ndarray
    corrected2: np.ndarray
    cost: np.ndarray
    t: np.ndarray
    roots: np.ndarray


def _feet(L0, L1, t, pts):
    at_inf = np.isinf(t)
    tt = np.where(at_inf, 0.0, t)
    l = L0[None, :] + tt[:, None] * L1[None, :]
    l = np.where(at_inf[:, None], L1[None, :], l)
    k = (np.sum(l[:, :2] * pts, axis=1) + l[:, 2]) / (l[:, 0] ** 2 + l[:, 1] ** 2)
    return pts - k[:, None] * l[:, :2]


def optimal_correction(F, pts1, pts2, pencil: FloatPencil | None = None) -> FloatCorrection:
    """The Polynomial method in float64 for every correspondence (module docstring)."""
    pts1, pts2 = np.atleast_2d(np.asarray(pts1, float)), np.atleast_2d(np.asarray(pts2, float))
    pencil = pencil or float_pencil(F)
    N1, D1, N2, D2 = cost_quadratics(pencil, pts1, pts2)
    g = critical_sextic(N1, D1, N2, D2)
    roots = _roots(g)
    cand = np.where(np.isnan(roots.real), np.inf, roots.real)
    s = cost_at(N1, D1, N2, D2, np.where(np.isinf(cand), 0.0, cand))
    s = np.where(np.isinf(cand), np.inf, s)
    s_inf = _cost_inf(N1, D1, N2, D2)
    k = np.argmin(s, axis=1)
    best = s[np.arange(len(k)), k]
    t = cand[np.arange(len(k)), k]
    use_inf = s_inf < best
    t = np.where(use_inf, np.inf, t)
    cost = np.where(use_inf, s_inf, best)
    c1 = _feet(pencil.L0, pencil.L1, t, pts1)
    c2 = _feet(pencil.M0, pencil.M1, t, pts2)
    return FloatCorrection(c1, c2, cost, t, roots)


def opencv_correct_matches(F, pts1, pts2) -> tuple:
    """OpenCV's ``correctMatches`` (needs the optional cv2): corrected (n, 2) arrays for image 1 and image 2."""
    cv2 = require("cv2")
    p1 = np.ascontiguousarray(np.asarray(pts1, float).reshape(1, -1, 2))
    p2 = np.ascontiguousarray(np.asarray(pts2, float).reshape(1, -1, 2))
    a, b = cv2.correctMatches(np.asarray(F, float), p1, p2)
    return a.reshape(-1, 2), b.reshape(-1, 2)


def correction_cost(pts1, pts2, c1, c2) -> np.ndarray:
    """d(u1, x1)^2 + d(u2, x2)^2 per correspondence, (2.22)."""
    return np.sum((np.asarray(pts1) - c1) ** 2, axis=1) + np.sum((np.asarray(pts2) - c2) ** 2, axis=1)


def epipolar_residual(F, c1, c2) -> np.ndarray:
    """x2^T F x1 per corrected pair ((n,) array)."""
    h1 = np.hstack([c1, np.ones((len(c1), 1))])
    h2 = np.hstack([c2, np.ones((len(c2), 1))])
    return np.einsum("ni,ij,nj->n", h2, np.asarray(F, float), h1)
