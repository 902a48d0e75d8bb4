"""Bundle adjustment in float64 (seed 002 §2:1): the float mirror of :mod:`.bundle_adjustment` -- the same
parametrisation (the 12 entries of every free camera, then the 3D points; P_0 = [I | 0] fixed, §2:1.5), the same
residuals and blocks -- and the minimisation itself, which is scipy's ``least_squares`` (never a hand-written
optimiser), given the sparse Jacobian pattern of §2:1.4 (``jac_sparsity``: the rows of observation (i, j) touch
only the columns of P_i and x_j), so that scipy's finite differences and trust-region solver exploit it.
scipy is optional (:mod:`exactchiral.optional`): :func:`projective_bundle_adjustment` raises MissingOptional
without it.

Shapes: cameras (m, 3, 4); points (n, 3); observations as index arrays ``cam`` (k,), ``pt`` (k,) and measured
image points ``uv`` (k, 2).

Also here: §2:1.3's numerical derivative (:func:`numerical_jacobian`: x_i incremented by ``delta = max(|1e-4
x_i|, 1e-6)``, forward difference), the analytic Jacobian (:func:`jacobian`), and the float block solve of
(2.6)-(2.10) beside the dense solve of (2.3) (:func:`block_solve`, :func:`dense_solve`) for the benchmark.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..optional import require

__all__ = ["Layout", "layout", "unpack", "pack", "project", "residuals", "jacobian", "sparsity_pattern",
           "numerical_jacobian", "BAResult", "projective_bundle_adjustment", "normal_blocks", "block_solve",
           "dense_solve", "expected_cost"]


@dataclass
class Layout:
    """Which cameras are free, how many points; the column of each free camera and point."""

    m: int
    n: int
    free: list

    @property
    def n_params(self) -> int:
        return 12 * len(self.free) + 3 * self.n

    def camera_column(self, i: int) -> int:
        return 12 * self.free.index(i)

    def point_column(self, j: int) -> int:
        return 12 * len(self.free) + 3 * j


def layout(m: int, n: int, fixed=(0,)) -> Layout:
    return Layout(m, n, [i for i in range(m) if i not in set(fixed)])


def pack(cameras, points, lay: Layout) -> np.ndarray:
    cams = np.asarray(cameras, float)
    return np.concatenate([cams[lay.free].reshape(-1), np.asarray(points, float).reshape(-1)])


def unpack(params, cameras, lay: Layout) -> tuple:
    """(cameras (m, 3, 4), points (n, 3)): the free cameras from ``params``, the fixed ones from ``cameras``."""
    cams = np.array(cameras, float, copy=True)
    k = 12 * len(lay.free)
    if lay.free:
        cams[lay.free] = np.asarray(params[:k]).reshape(-1, 3, 4)
    return cams, np.asarray(params[k:]).reshape(lay.n, 3)


def project(cameras, points, cam, pt) -> np.ndarray:
    """u^ (k, 2) of point pt[r] in camera cam[r]."""
    cams, pts = np.asarray(cameras, float), np.asarray(points, float)
    y = np.einsum("kab,kb->ka", cams[cam][:, :, :3], pts[pt]) + cams[cam][:, :, 3]
    return y[:, :2] / y[:, 2:3]


def residuals(cameras, points, cam, pt, uv) -> np.ndarray:
    """eps = u - u^ (2k,), observation by observation."""
    return (np.asarray(uv, float) - project(cameras, points, cam, pt)).reshape(-1)


def jacobian(cameras, points, cam, pt, lay: Layout) -> np.ndarray:
    """The dense J = d u^ / d(params) (2k x n_params), the exact formulas of :mod:`.bundle_adjustment` in
    float."""
    cams, pts = np.asarray(cameras, float), np.asarray(points, float)
    k = len(cam)
    J = np.zeros((2 * k, lay.n_params))
    for r, (i, j) in enumerate(zip(cam, pt)):
        P, xh = cams[i], np.append(pts[j], 1.0)
        y = P @ xh
        for a in range(2):
            if i in lay.free:
                c = lay.camera_column(i)
                J[2 * r + a, c + 4 * a:c + 4 * a + 4] = xh / y[2]
                J[2 * r + a, c + 8:c + 12] = -y[a] * xh / y[2] ** 2
            c = lay.point_column(j)
            J[2 * r + a, c:c + 3] = (P[a, :3] * y[2] - y[a] * P[2, :3]) / y[2] ** 2
    return J


def sparsity_pattern(cam, pt, lay: Layout):
    """The Jacobian's pattern (scipy.sparse, 2k x n_params): observation (i, j) touches P_i (if free) and x_j."""
    sparse = require("scipy.sparse")
    rows, cols = [], []
    for r, (i, j) in enumerate(zip(cam, pt)):
        blocks = [lay.point_column(j) + c for c in range(3)]
        if i in lay.free:
            blocks += [lay.camera_column(i) + c for c in range(12)]
        for a in range(2):
            rows += [2 * r + a] * len(blocks)
            cols += blocks
    return sparse.coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(2 * len(cam), lay.n_params)).tolil()


def numerical_jacobian(f, x) -> np.ndarray:
    """§2:1.3: each x_i incremented to x_i + delta, delta = max(|1e-4 x_i|, 1e-6), derivative (f(x + delta e_i) -
    f(x)) / delta; f maps (p,) to (q,), the result is (q, p)."""
    x = np.asarray(x, float)
    f0 = np.asarray(f(x), float)
    J = np.empty((len(f0), len(x)))
    for i in range(len(x)):
        delta = max(abs(1e-4 * x[i]), 1e-6)
        xp = x.copy()
        xp[i] += delta
        J[:, i] = (np.asarray(f(xp), float) - f0) / delta
    return J


@dataclass
class BAResult:
    """cameras (m, 3, 4) and points (n, 3) at the end; cost = sum of squared image residuals (2.2); the initial
    cost; nfev; success and scipy's message; the number of structurally nonzero Jacobian entries."""

    cameras: np.ndarray
    points: np.ndarray
    cost: float
    initial_cost: float
    nfev: int
    success: bool
    message: str
    jac_nonzeros: int


def projective_bundle_adjustment(cameras, points, cam, pt, uv, fixed=(0,), max_nfev: int | None = None,
                                 ftol: float = 1e-8, xtol: float = 1e-8, gtol: float = 1e-8) -> BAResult:
    """§2:1.5: minimise (2.2) over the free cameras' entries and the 3D points, by scipy's ``least_squares``
    (method "trf", finite differences grouped by the sparse pattern, ``x_scale="jac"``)."""
    optimize = require("scipy.optimize")
    cam, pt = np.asarray(cam, int), np.asarray(pt, int)
    cams0 = np.asarray(cameras, float)
    lay = layout(len(cams0), len(points), fixed)
    x0 = pack(cams0, points, lay)

    def fun(p):
        c, x = unpack(p, cams0, lay)
        return residuals(c, x, cam, pt, uv)

    pattern = sparsity_pattern(cam, pt, lay)
    r0 = fun(x0)
    res = optimize.least_squares(fun, x0, jac="2-point", jac_sparsity=pattern, method="trf", x_scale="jac",
                                 ftol=ftol, xtol=xtol, gtol=gtol, max_nfev=max_nfev)
    c, x = unpack(res.x, cams0, lay)
    return BAResult(c, x, float(np.sum(res.fun ** 2)), float(np.sum(r0 ** 2)), int(res.nfev), bool(res.success),
                    str(res.message), int(pattern.nnz))


def expected_cost(m: int, n: int, sigma: float, n_obs: int | None = None) -> float:
    """The expected (2.2) at the maximum-likelihood projective reconstruction under isotropic Gaussian image noise
    of standard deviation sigma: sigma^2 (2 k - d), k observations (all m n by default) and d = 3 n + 11 m - 15
    the dimension of the projective reconstructions (15 = dim PGL(4); with P_0 = [I | 0] fixed, the 4 remaining
    gauge directions and the m - 1 camera scales of the parametrisation are not counted: E66)."""
    k = m * n if n_obs is None else n_obs
    return sigma ** 2 * (2 * k - (3 * n + 11 * m - 15))


# --- (2.3)-(2.10) in float, for the benchmark ----------------------------------------------------------------

def normal_blocks(cameras, points, cam, pt, uv, lay: Layout, lam: float = 0.0) -> dict:
    """U (m', 12, 12), V (n, 3, 3), W {(i, j): (12, 3)} (as arrays indexed by observation), eP (m', 12),
    eX (n, 3) of (2.4), augmented by (1 + lam) on the diagonals."""
    cams, pts = np.asarray(cameras, float), np.asarray(points, float)
    k = len(cam)
    xh = np.hstack([pts[pt], np.ones((k, 1))])
    P = cams[cam]
    y = np.einsum("kab,kb->ka", P, xh)
    e = np.asarray(uv, float) - y[:, :2] / y[:, 2:3]
    DP = np.zeros((k, 2, 12))
    for a in range(2):
        DP[:, a, 4 * a:4 * a + 4] = xh / y[:, 2:3]
        DP[:, a, 8:12] = -(y[:, a:a + 1] * xh) / y[:, 2:3] ** 2
    Dx = (P[:, :2, :3] * y[:, 2, None, None] - y[:, :2, None] * P[:, 2, None, :3]) / y[:, 2, None, None] ** 2
    fi = {i: r for r, i in enumerate(lay.free)}
    free_obs = np.array([c in fi for c in cam])
    U = np.zeros((len(lay.free), 12, 12))
    eP = np.zeros((len(lay.free), 12))
    idx = np.array([fi.get(c, -1) for c in cam])
    np.add.at(U, idx[free_obs], np.einsum("kai,kaj->kij", DP[free_obs], DP[free_obs]))
    np.add.at(eP, idx[free_obs], np.einsum("kai,ka->ki", DP[free_obs], e[free_obs]))
    V = np.zeros((lay.n, 3, 3))
    eX = np.zeros((lay.n, 3))
    np.add.at(V, pt, np.einsum("kai,kaj->kij", Dx, Dx))
    np.add.at(eX, pt, np.einsum("kai,ka->ki", Dx, e))
    W = np.einsum("kai,kaj->kij", DP, Dx)
    if lam:
        for M in (U, V):
            d = np.einsum("kii->ki", M)
            d *= (1 + lam)
    return {"U": U, "V": V, "W": W, "eP": eP, "eX": eX, "idx": idx, "free_obs": free_obs, "pt": np.asarray(pt)}


def block_solve(blocks: dict) -> tuple:
    """(Delta(P) (m', 12), Delta(X) (n, 3)) by (2.6)-(2.10): the reduced camera system, then back-substitution."""
    U, V, W, eP, eX = (blocks[k] for k in ("U", "V", "W", "eP", "eX"))
    idx, fo, pt = blocks["idx"], blocks["free_obs"], blocks["pt"]
    mp = len(U)
    Vinv = np.linalg.inv(V)
    WV = np.einsum("kij,kjl->kil", W[fo], Vinv[pt[fo]])            # W_ij V_j^{-1} per observation
    A = np.zeros((mp, mp, 12, 12))
    A[np.arange(mp), np.arange(mp)] = U
    b = eP.copy()
    np.add.at(b, idx[fo], -np.einsum("kij,kj->ki", WV, eX[pt[fo]]))
    obs_by_point = {}
    for r, (j, i) in enumerate(zip(pt[fo], idx[fo])):
        obs_by_point.setdefault(j, []).append((r, i))
    Wf = W[fo]
    for j, lst in obs_by_point.items():
        for r1, i1 in lst:
            for r2, i2 in lst:
                A[i1, i2] -= WV[r1] @ Wf[r2].T
    dP = np.linalg.solve(A.transpose(0, 2, 1, 3).reshape(12 * mp, 12 * mp), b.reshape(-1)).reshape(mp, 12)
    r = eX.copy()
    np.add.at(r, pt[fo], -np.einsum("kji,kj->ki", Wf, dP[idx[fo]]))
    dX = np.einsum("nij,nj->ni", Vinv, r)
    return dP, dX


def dense_solve(blocks: dict) -> tuple:
    """The same step by the dense normal equations (2.3) assembled from the blocks and solved at once."""
    U, V, W, eP, eX = (blocks[k] for k in ("U", "V", "W", "eP", "eX"))
    idx, fo, pt = blocks["idx"], blocks["free_obs"], blocks["pt"]
    mp, n = len(U), len(V)
    size = 12 * mp + 3 * n
    N = np.zeros((size, size))
    for i in range(mp):
        N[12 * i:12 * i + 12, 12 * i:12 * i + 12] = U[i]
    for j in range(n):
        c = 12 * mp + 3 * j
        N[c:c + 3, c:c + 3] = V[j]
    for Wk, i, j in zip(W[fo], idx[fo], pt[fo]):
        r, c = 12 * i, 12 * mp + 3 * j
        N[r:r + 12, c:c + 3] += Wk
        N[c:c + 3, r:r + 12] += Wk.T
    d = np.linalg.solve(N, np.concatenate([eP.reshape(-1), eX.reshape(-1)]))
    return d[:12 * mp].reshape(mp, 12), d[12 * mp:].reshape(n, 3)
