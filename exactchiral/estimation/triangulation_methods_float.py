"""The seven triangulation methods compared in seed 002 §2:4.4-§2:4.7, in float64, batched over correspondences:
the float mirror of :mod:`.triangulation_methods` (Linear-LS, Linear-Eigen, Iterative-LS, Mid-point), of
:mod:`.triangulation` (Poly) and of :mod:`.triangulation_abs` (Poly-Abs), plus Iterative-Eigen, which has no exact
version (its iterates are algebraic numbers of growing degree).

Shapes: ``P1``, ``P2`` (3, 4); ``pts1``, ``pts2`` (n, 2) image points; every method returns homogeneous space
points ``X`` (n, 4) (Linear-LS, Iterative-LS and Mid-point with X_4 = 1; Linear-Eigen and Iterative-Eigen of unit
norm; Poly and Poly-Abs as the least singular vector of (2.27) for the corrected pair, where the rays meet).

* Linear-Eigen: the least right singular vector of A (batched SVD); Linear-LS: the least-squares solution of the
  4 x 3 system by the SVD (the pseudo-inverse), as §2:4.4 suggests.
* Iterative-*: the equations of view k are divided by ``w_k = p_3^(k)T x_{i-1}``.  Only the ratio ``rho = w'/w``
  changes the solution (a common factor of both weights does not), so the stopping rule -- the report's "when
  the change in the weights is small" -- is ``|rho_{i+1} - rho_i| <= tol |rho_{i+1}|`` with ``tol`` =
  :data:`ITERATIVE_TOL` (our choice; the report gives none), at most :data:`MAX_ITERATIONS` = 10 re-weightings (the
  report's limit), after which the correspondence is flagged not converged (the experiments then use Poly, as
  the report does).
* Mid-point: ``P = [M | -M c]``, rays ``c + alpha M^{-1} u``, the least-squares (alpha, alpha') and the mid-point.
* Poly: :func:`.triangulation_float.optimal_correction` (the sextic), then the corrected pair triangulated.
* Poly-Abs: :func:`poly_abs_correction`: s_2(t) = |n_1|/sqrt(D_1) + |n_2|/sqrt(D_2) over the rational pencil of
  :mod:`.triangulation`, minimised over the real parts of the roots of the octic ``B_1^2 D_2^3 - B_2^2 D_1^3``
  (:mod:`.triangulation_abs`), the kinks ``n_k(t) = 0`` and t = oo.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import triangulation_float as tfl

__all__ = ["MAX_ITERATIONS", "ITERATIVE_TOL", "METHODS", "linear_equations", "linear_eigen", "linear_ls",
           "IterativeResult", "iterative_eigen", "iterative_ls", "mid_point", "triangulate_corrected", "poly",
           "PolyAbsCorrection", "poly_abs_correction", "poly_abs", "fundamental_from_cameras", "project",
           "reprojection_distances", "triangulate"]

MAX_ITERATIONS = 10
ITERATIVE_TOL = 1e-6


def _pts(pts) -> np.ndarray:
    return np.atleast_2d(np.asarray(pts, dtype=float))


def linear_equations(P1, P2, pts1, pts2, w1=None, w2=None) -> np.ndarray:
    """A (n, 4, 4) of (2.27), the rows of view k divided by w_k (n,) when given."""
    P1, P2 = np.asarray(P1, float), np.asarray(P2, float)
    pts1, pts2 = _pts(pts1), _pts(pts2)
    n = len(pts1)
    A = np.empty((n, 4, 4))
    for k, (P, p, w) in enumerate(((P1, pts1, w1), (P2, pts2, w2))):
        r1 = p[:, 0:1] * P[2] - P[0]
        r2 = p[:, 1:2] * P[2] - P[1]
        if w is not None:
            r1, r2 = r1 / w[:, None], r2 / w[:, None]
        A[:, 2 * k], A[:, 2 * k + 1] = r1, r2
    return A


def _least_singular(A: np.ndarray) -> np.ndarray:
    return np.linalg.svd(A)[2][:, -1, :]


def linear_eigen(P1, P2, pts1, pts2, w1=None, w2=None) -> np.ndarray:
    """Linear-Eigen: the unit x minimising ||A x|| (n, 4)."""
    return _least_singular(linear_equations(P1, P2, pts1, pts2, w1, w2))


def linear_ls(P1, P2, pts1, pts2, w1=None, w2=None) -> np.ndarray:
    """Linear-LS: x = (x, y, z, 1) minimising ||A x|| (n, 4), by the SVD of the 4 x 3 part."""
    A = linear_equations(P1, P2, pts1, pts2, w1, w2)
    A3, b = A[:, :, :3], -A[:, :, 3]
    U, s, Vt = np.linalg.svd(A3, full_matrices=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.einsum("nij,ni->nj", U, b) / s
    y = np.einsum("nji,nj->ni", Vt, c)
    return np.hstack([y, np.ones((len(y), 1))])


@dataclass
class IterativeResult:
    """X (n, 4); converged (n,) bool; iterations (n,) the re-weightings done (<= MAX_ITERATIONS)."""

    X: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray


def _iterative(solve, P1, P2, pts1, pts2, max_iter: int, tol: float) -> IterativeResult:
    P1, P2 = np.asarray(P1, float), np.asarray(P2, float)
    X = solve(P1, P2, pts1, pts2)
    n = len(X)
    done = np.zeros(n, bool)
    iters = np.zeros(n, int)
    w, wp = X @ P1[2], X @ P2[2]
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = wp / w
    for _ in range(max_iter):
        todo = ~done
        if not np.any(todo):
            break
        Xn = solve(P1, P2, pts1[todo], pts2[todo], w[todo], wp[todo])
        X[todo] = Xn
        iters[todo] += 1
        w_new, wp_new = Xn @ P1[2], Xn @ P2[2]
        with np.errstate(divide="ignore", invalid="ignore"):
            rho_new = wp_new / w_new
            ok = np.abs(rho_new - rho[todo]) <= tol * np.abs(rho_new)
        idx = np.nonzero(todo)[0]
        done[idx[ok & np.isfinite(rho_new)]] = True
        w[todo], wp[todo], rho[todo] = w_new, wp_new, rho_new
    return IterativeResult(X, done, iters)


def iterative_eigen(P1, P2, pts1, pts2, max_iter: int = MAX_ITERATIONS, tol: float = ITERATIVE_TOL
                    ) -> IterativeResult:
    """Iterative-Eigen (module docstring)."""
    return _iterative(linear_eigen, P1, P2, _pts(pts1), _pts(pts2), max_iter, tol)


def iterative_ls(P1, P2, pts1, pts2, max_iter: int = MAX_ITERATIONS, tol: float = ITERATIVE_TOL
                 ) -> IterativeResult:
    """Iterative-LS (module docstring)."""
    return _iterative(linear_ls, P1, P2, _pts(pts1), _pts(pts2), max_iter, tol)


def mid_point(P1, P2, pts1, pts2) -> np.ndarray:
    """Mid-point (n, 4): the mid-point of the common perpendicular of the rays (finite cameras)."""
    out = []
    pts1, pts2 = _pts(pts1), _pts(pts2)
    rays = []
    for P, p in ((P1, pts1), (P2, pts2)):
        P = np.asarray(P, float)
        Minv = np.linalg.inv(P[:, :3])
        c = -Minv @ P[:, 3]
        d = np.hstack([p, np.ones((len(p), 1))]) @ Minv.T
        rays.append((c, d))
    (c1, d1), (c2, d2) = rays
    b = c2 - c1
    a11, a12, a22 = np.sum(d1 * d1, 1), -np.sum(d1 * d2, 1), np.sum(d2 * d2, 1)
    r1, r2 = d1 @ b, -(d2 @ b)
    det = a11 * a22 - a12 * a12
    with np.errstate(divide="ignore", invalid="ignore"):
        al = (r1 * a22 - a12 * r2) / det
        al2 = (a11 * r2 - a12 * r1) / det
    m = (c1 + al[:, None] * d1 + c2 + al2[:, None] * d2) / 2
    out = np.hstack([m, np.ones((len(m), 1))])
    return out


def fundamental_from_cameras(P1, P2) -> np.ndarray:
    """F with u2^T F u1 = 0 (seed 002 (2.21)), from the cameras: F = [e2]_x P2 P1^+ ."""
    P1, P2 = np.asarray(P1, float), np.asarray(P2, float)
    c1 = np.linalg.svd(P1)[2][-1]          # sign irrelevant: F is used up to scale
    e2 = P2 @ c1
    ex = np.array([[0, -e2[2], e2[1]], [e2[2], 0, -e2[0]], [-e2[1], e2[0], 0]])
    F = ex @ P2 @ np.linalg.pinv(P1)
    return F / np.linalg.norm(F)


def triangulate_corrected(P1, P2, c1, c2) -> np.ndarray:
    """The point whose images are the corrected pair (c1, c2) ((n, 2) each, on corresponding epipolar lines): the
    least singular vector of (2.27) for the pair (exact intersection up to rounding)."""
    return linear_eigen(P1, P2, c1, c2)


def poly(P1, P2, pts1, pts2, F=None) -> np.ndarray:
    """Poly: the optimal correction (2.22) (the sextic) and the triangulated corrected pair."""
    F = fundamental_from_cameras(P1, P2) if F is None else F
    corr = tfl.optimal_correction(F, _pts(pts1), _pts(pts2))
    return triangulate_corrected(P1, P2, corr.corrected1, corr.corrected2)


# --- Poly-Abs ------------------------------------------------------------------------------------------------

def _lin_quad(L0, L1, pts):
    """n(t) = a0 + a1 t (l(t) . u) and D(t) = d0 + d1 t + d2 t^2 (l_1^2 + l_2^2) for l(t) = L0 + t L1."""
    a0 = pts @ L0[:2] + L0[2]
    a1 = pts @ L1[:2] + L1[2]
    D = np.array([L0[0] ** 2 + L0[1] ** 2, 2 * (L0[0] * L1[0] + L0[1] * L1[1]), L1[0] ** 2 + L1[1] ** 2])
    return a0, a1, D


def _octic(a0, a1, D, b0, b1, E) -> np.ndarray:
    """B_1^2 D_2^3 - B_2^2 D_1^3 (n, 9), B = n' D - n D'/2 (degree <= 1, :mod:`.triangulation_abs`)."""
    n = len(a0)
    D1 = np.broadcast_to(D, (n, 3))
    D2 = np.broadcast_to(E, (n, 3))
    B1 = np.stack([a1 * D[0] - a0 * D[1] / 2, a1 * D[1] / 2 - a0 * D[2]], 1)
    B2 = np.stack([b1 * E[0] - b0 * E[1] / 2, b1 * E[1] / 2 - b0 * E[2]], 1)
    cube = lambda q: tfl._pmul(tfl._pmul(q, q), q)  # noqa: E731
    return tfl._pmul(tfl._pmul(B1, B1), cube(D2)) - tfl._pmul(tfl._pmul(B2, B2), cube(D1))


def _poly_roots(c: np.ndarray) -> np.ndarray:
    """All complex roots of each row (lowest degree first), NaN-padded (batched companions where the leading
    coefficient is not negligible, numpy.roots otherwise)."""
    n, m = c.shape
    d = m - 1
    out = np.full((n, d), np.nan + 0j)
    scale = np.max(np.abs(c), axis=1)
    lead = np.abs(c[:, d]) > 1e-13 * np.where(scale > 0, scale, 1)
    if np.any(lead):
        cc = c[lead] / c[lead, d:d + 1]
        comp = np.zeros((cc.shape[0], d, d))
        comp[:, 1:, :d - 1] = np.eye(d - 1)
        comp[:, :, d - 1] = -cc[:, :d]
        out[lead] = np.linalg.eigvals(comp)
    for i in np.nonzero(~lead)[0]:  # degree drop: the negligible top coefficients (rounding residue) removed
        ci = c[i].copy()
        while len(ci) > 1 and abs(ci[-1]) <= 1e-13 * scale[i]:
            ci = ci[:-1]
        r = np.roots(ci[::-1]) if scale[i] > 0 else np.array([])
        out[i, :len(r)] = r
    return out


def _s2(a0, a1, D, b0, b1, E, t):
    """s_2 at t (n, k); +inf where a line is the line at infinity."""
    with np.errstate(divide="ignore", invalid="ignore"):
        v1 = np.abs(a0[:, None] + a1[:, None] * t) / np.sqrt(D[0] + D[1] * t + D[2] * t * t)
        v2 = np.abs(b0[:, None] + b1[:, None] * t) / np.sqrt(E[0] + E[1] * t + E[2] * t * t)
    s = v1 + v2
    return np.where(np.isfinite(s), s, np.inf)


def _s2_inf(a1, D, b1, E):
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.abs(a1) / np.sqrt(D[2]) + np.abs(b1) / np.sqrt(E[2])
    return np.where(np.isfinite(s), s, np.inf)


@dataclass
class PolyAbsCorrection:
    """corrected1, corrected2 (n, 2); cost (n,) = min s_2; t (n,) (+inf at t = oo); where (n,) the kind of the
    minimiser: 0 a root of the octic, 1 the kink of image 1, 2 the kink of image 2, 3 t = oo."""

    corrected1: np.ndarray
    corrected2: np.ndarray
    cost: np.ndarray
    t: np.ndarray
    where: np.ndarray


def poly_abs_correction(F, pts1, pts2) -> PolyAbsCorrection:
    """Poly-Abs: the pair of corresponding epipolar lines minimising d(u1, lambda) + d(u2, lambda') (module
    docstring), and the feet of the perpendiculars."""
    pts1, pts2 = _pts(pts1), _pts(pts2)
    pen = tfl.float_pencil(F)
    a0, a1, D = _lin_quad(pen.L0, pen.L1, pts1)
    b0, b1, E = _lin_quad(pen.M0, pen.M1, pts2)
    roots = _poly_roots(_octic(a0, a1, D, b0, b1, E)).real
    with np.errstate(divide="ignore", invalid="ignore"):
        k1 = np.where(a1 != 0, -a0 / a1, np.nan)
        k2 = np.where(b1 != 0, -b0 / b1, np.nan)
    cand = np.hstack([roots, k1[:, None], k2[:, None]])
    finite = np.isfinite(cand)
    s = np.where(finite, _s2(a0, a1, D, b0, b1, E, np.where(finite, cand, 0.0)), np.inf)
    s = np.hstack([s, _s2_inf(a1, D, b1, E)[:, None]])
    k = np.argmin(s, axis=1)
    rows = np.arange(len(k))
    cost = s[rows, k]
    t = np.where(k == s.shape[1] - 1, np.inf, np.hstack([cand, np.zeros((len(k), 1))])[rows, k])
    nroots = roots.shape[1]
    where = np.where(k < nroots, 0, np.where(k == nroots, 1, np.where(k == nroots + 1, 2, 3)))
    return PolyAbsCorrection(tfl._feet(pen.L0, pen.L1, t, pts1), tfl._feet(pen.M0, pen.M1, t, pts2), cost, t,
                             where)


def poly_abs(P1, P2, pts1, pts2, F=None) -> np.ndarray:
    """Poly-Abs: the L1-optimal correction and the triangulated corrected pair."""
    F = fundamental_from_cameras(P1, P2) if F is None else F
    corr = poly_abs_correction(F, pts1, pts2)
    return triangulate_corrected(P1, P2, corr.corrected1, corr.corrected2)


# --- evaluation ----------------------------------------------------------------------------------------------

def project(P, X) -> np.ndarray:
    """Image points (n, 2) of homogeneous X (n, 4)."""
    y = np.asarray(X, float) @ np.asarray(P, float).T
    with np.errstate(divide="ignore", invalid="ignore"):
        return y[:, :2] / y[:, 2:3]


def reprojection_distances(P1, P2, pts1, pts2, X) -> tuple:
    """(d1, d2) (n,) each: the image distances between the measured points and the reprojected X."""
    return (np.linalg.norm(project(P1, X) - _pts(pts1), axis=1),
            np.linalg.norm(project(P2, X) - _pts(pts2), axis=1))


def _iterative_point(fn):
    def run(P1, P2, pts1, pts2):
        return fn(P1, P2, pts1, pts2).X
    run.__name__ = fn.__name__
    return run


#: the report's names (§2:4.7's table order) -> a function (P1, P2, pts1, pts2) -> X (n, 4); the iterative
#: entries return their last iterate whether or not they converged (use iterative_* for the flags)
METHODS = {"Poly": poly, "Linear-Eigen": linear_eigen, "Iterative-Eigen": _iterative_point(iterative_eigen),
           "Mid-point": mid_point, "Poly-Abs": poly_abs, "Linear-LS": linear_ls,
           "Iterative-LS": _iterative_point(iterative_ls)}


def triangulate(method: str, P1, P2, pts1, pts2) -> np.ndarray:
    """X (n, 4) by the named method (a key of :data:`METHODS`)."""
    try:
        fn = METHODS[method]
    except KeyError:
        raise ValueError(f"unknown triangulation method {method!r}; expected one of {list(METHODS)}") from None
    return fn(P1, P2, _pts(pts1), _pts(pts2))
