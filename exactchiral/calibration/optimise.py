"""The report's Levenberg-Marquardt problems (seed 002 §6:3.1, §6:4 (6.7)-(6.8), §6:6.3 (6.15)-(6.16), §6:6.6,
§6:6.11), solved with ``scipy.optimize.least_squares`` (never a hand-written optimiser).

scipy is optional: every function here takes it from :func:`exactchiral.optional.require` and raises
:class:`~exactchiral.optional.MissingOptional` without it; claims check :func:`available` first and report their
float part as skipped.

Parametrisations (each stated once):

* K: ``(k_u, k_v, p_u, p_v, skew)`` with K_33 = 1; ``zero_skew`` clamps skew = 0, ``square_pixels`` k_u = k_v.
* Rotations: ``R_i = X_i Delta`` with ``Delta`` an incremental rotation (Eulerian angles (6:3.1); rotation vectors
  elsewhere); X_i is re-based after each least-squares pass, so the increments stay small, as §6:3.1 describes.
* Points of a rotating camera: directions ``(a, b, 1)`` in the frame of camera 0; image homographies P_j with
  P_0 = I fixed and the (3, 3) entry of P_j fixed to its initial value (the scale gauge).
"""

from __future__ import annotations

import numpy as np

from ..optional import optional_module, require
from .floating import euler_rotation, rodrigues, rq

__all__ = ["available", "k_from_params", "k_params", "upgrade_residuals", "upgrade_lm", "refine_homographies",
           "refine_rotating", "direct_euclidean_lm", "projective_bundle"]


def available() -> bool:
    """scipy.optimize is importable."""
    return optional_module("scipy.optimize") is not None


def _ls():
    return require("scipy.optimize").least_squares


#: below this many parameters the Jacobian is a plain dense finite difference and the trust-region steps are solved
#: exactly; above, grouped finite differences over the sparsity pattern with least_squares' lsmr steps
DENSE_BELOW = 60


def _solve(fun, x0, sparsity, **kw):
    """least_squares (trf): dense for small problems, sparse (jac_sparsity) otherwise."""
    if len(x0) < DENSE_BELOW:
        return _ls()(fun, x0, method="trf", x_scale="jac", **kw)
    return _ls()(fun, x0, method="trf", x_scale="jac", jac_sparsity=sparsity(), **kw)


def k_params(K, zero_skew=False, square_pixels=False) -> np.ndarray:
    K = np.asarray(K, float) / K[2, 2]
    p = [K[0, 0]] + ([] if square_pixels else [K[1, 1]]) + [K[0, 2], K[1, 2]] + ([] if zero_skew else [K[0, 1]])
    return np.array(p)


def k_from_params(p, zero_skew=False, square_pixels=False) -> np.ndarray:
    p = list(p)
    ku = p.pop(0)
    kv = ku if square_pixels else p.pop(0)
    pu, pv = p.pop(0), p.pop(0)
    s = 0.0 if zero_skew else p.pop(0)
    return np.array([[ku, s, pu], [0.0, kv, pv], [0.0, 0.0, 1.0]])


def _obs_arrays(obs):
    """(first index, second index, n x 2 observed pixels) of a list of (a, b, (u, v))."""
    return (np.array([o[0] for o in obs], int), np.array([o[1] for o in obs], int),
            np.array([o[2] for o in obs], float).reshape(-1, 2))


def _reproject(w, UV):
    """Residuals (projected - observed), flattened, for homogeneous image points w (n x 3)."""
    return (w[:, :2] / w[:, 2:3] - UV).ravel()


# --- §6:4 (6.7)-(6.8): the 8-parameter problem in (K, v) ----------------------------------------------------------

def upgrade_residuals(params, cams) -> np.ndarray:
    """(6.8): for i > 0, the diagonal and above-diagonal entries of alpha_i X_i - I, X_i = K^{-1} K'_i with
    A_i (I + t_i v^T) K = K'_i R_i (6.7), alpha_i such that the squares of the diagonal of alpha_i X_i sum to 3 and
    det(alpha_i X_i) > 0.  params = (k_u, k_v, p_u, p_v, skew, v_1, v_2, v_3); cams = [P_i] with P_0 = [I | 0]."""
    K = k_from_params(params[:5])
    v = np.asarray(params[5:8], float)
    Ki = np.linalg.inv(K)
    out = []
    for P in cams[1:]:
        P = np.asarray(P, float)
        A = P[:, :3]
        t = -np.linalg.solve(A, P[:, 3])
        Kp, _ = rq(A @ (np.eye(3) + np.outer(t, v)) @ K)
        X = Ki @ Kp
        a = np.sqrt(3.0 / (np.diag(X) ** 2).sum())
        if np.linalg.det(a * X) < 0:
            a = -a
        E = a * X - np.eye(3)
        out.extend(E[np.triu_indices(3)])
    return np.array(out)


def upgrade_lm(cams, K0, v0, max_nfev: int = 400) -> dict:
    """Minimise (6.8) over (K, v) from (K0, v0) (step 4 of §6:4.3).  Returns {"K", "v", "cost", "result"}."""
    x0 = np.concatenate([k_params(K0), np.asarray(v0, float)])
    res = _ls()(upgrade_residuals, x0, args=(cams,), method="lm", x_scale="jac", max_nfev=max_nfev)
    return {"K": k_from_params(res.x[:5]), "v": res.x[5:8], "cost": float(2 * res.cost), "result": res}


# --- §6:6.3 (6.15)-(6.16): refining the image homographies -----------------------------------------------------

def _homography_from(p, scale):
    return np.append(p, scale).reshape(3, 3)


def refine_homographies(images, Ps, max_nfev=None) -> dict:
    """Minimise (6.15) sum d(u_i^j, P_j x_i)^2 over the P_j (j >= 1; P_0 = I) and the points x_i = (a, b, 1)
    (the unconstrained form of (6.16)).  ``images``: list over points of dicts {j: (u, v)}; ``Ps``: initial
    homographies (P_0 = I first).  Returns {"P": list, "x": n x 2, "rms": pixel RMS, "initial_rms" (x_i from
    the first view that sees the point, as the report initialises), "result"}."""
    N = len(Ps)
    scales = [P[2, 2] for P in Ps]
    x0 = []
    for pts in images:
        j, uv = next(iter(sorted(pts.items())))
        h = np.linalg.solve(Ps[j], np.append(uv, 1.0))
        x0.append(h[:2] / h[2])
    theta0 = np.concatenate([np.asarray(P, float).ravel()[:8] for P in Ps[1:]] + [np.ravel(x0)])
    obs = [(i, j, np.asarray(uv, float)) for i, pts in enumerate(images) for j, uv in pts.items()]
    n_p = 8 * (N - 1)

    I, J, UV = _obs_arrays(obs)

    def fun(th):
        H = np.stack([np.eye(3)] + [_homography_from(th[8 * k:8 * k + 8], scales[k + 1]) for k in range(N - 1)])
        X = th[n_p:].reshape(-1, 2)
        Xh = np.column_stack([X, np.ones(len(X))])
        return _reproject(np.einsum("oab,ob->oa", H[J], Xh[I]), UV)
    r0 = fun(theta0)
    res = _solve(fun, theta0, lambda: _homography_sparsity(obs, N, len(images)), max_nfev=max_nfev)
    H = [np.eye(3)] + [_homography_from(res.x[8 * k:8 * k + 8], scales[k + 1]) for k in range(N - 1)]
    rms = float(np.sqrt(np.mean(res.fun ** 2) * 2)) if len(res.fun) else 0.0
    return {"P": H, "x": res.x[n_p:].reshape(-1, 2), "rms": rms, "initial_rms": float(np.sqrt(np.mean(r0 ** 2) * 2)),
            "result": res}


def _homography_sparsity(obs, N, n):
    lil_matrix = require("scipy.sparse").lil_matrix  # scipy is present whenever least_squares is

    S = lil_matrix((2 * len(obs), 8 * (N - 1) + 2 * n), dtype=int)
    for r, (i, j, _) in enumerate(obs):
        if j > 0:
            S[2 * r:2 * r + 2, 8 * (j - 1):8 * j] = 1
        S[2 * r:2 * r + 2, 8 * (N - 1) + 2 * i:8 * (N - 1) + 2 * i + 2] = 1
    return S


# --- §6:6.6 and §6:6.11: iterative estimation of K for a rotating camera ----------------------------------------

def refine_rotating(images, K0, Rs0, zero_skew=False, square_pixels=False, fixed_rotations=False,
                    passes: int = 1, max_nfev: int | None = 60) -> dict:
    """Minimise sum |u_i^j - K R_j x_i|^2 (6:6.6) over K, R_j (j >= 1; R_0 = I) and the directions
    x_i = (a, b, 1), from K0, Rs0 (the non-iterative solution); x_i start at K0^{-1} u_i^0 (x'_i = K^{-1} x_i of
    §6:6.6).  ``zero_skew`` / ``square_pixels`` clamp K (§6:6.11); ``fixed_rotations`` keeps R_j (the "known
    rotation" run of §6:6.11); ``max_nfev`` bounds the work from a hopeless start (16 pixels of noise).
    Returns {"K", "R", "rms", "result"}."""
    N = len(Rs0)
    Ks = k_params(K0, zero_skew, square_pixels)
    nk = len(Ks)
    base = [np.asarray(R, float) for R in Rs0]
    obs = [(i, j, np.asarray(uv, float)) for i, pts in enumerate(images) for j, uv in pts.items()]
    X0 = []
    K0i = np.linalg.inv(k_from_params(Ks, zero_skew, square_pixels))
    for pts in images:
        j, uv = next(iter(sorted(pts.items())))
        d = base[j].T @ K0i @ np.append(uv, 1.0)
        X0.append(d[:2] / d[2])
    X0 = np.ravel(X0)
    nr = 0 if fixed_rotations else 3 * (N - 1)
    I, J, UV = _obs_arrays(obs)
    res = None
    for _ in range(passes):
        th0 = np.concatenate([Ks, np.zeros(nr), X0])

        def fun(th, base=base):
            K = k_from_params(th[:nk], zero_skew, square_pixels)
            M = np.stack([K @ base[0]] + [K @ base[j] @ (rodrigues(th[nk + 3 * (j - 1):nk + 3 * j]) if nr
                                                         else np.eye(3)) for j in range(1, N)])
            X = th[nk + nr:].reshape(-1, 2)
            Xh = np.column_stack([X, np.ones(len(X))])
            return _reproject(np.einsum("oab,ob->oa", M[J], Xh[I]), UV)
        res = _solve(fun, th0, lambda: _rotating_sparsity(obs, nk, nr, len(images)), max_nfev=max_nfev)
        Ks = res.x[:nk]
        if nr:
            base = [base[0]] + [base[j] @ rodrigues(res.x[nk + 3 * (j - 1):nk + 3 * j]) for j in range(1, N)]
        X0 = res.x[nk + nr:]
    rms = float(np.sqrt(np.mean(res.fun ** 2) * 2))
    return {"K": k_from_params(Ks, zero_skew, square_pixels), "R": base, "rms": rms, "result": res}


def _rotating_sparsity(obs, nk, nr, n):
    lil_matrix = require("scipy.sparse").lil_matrix

    S = lil_matrix((2 * len(obs), nk + nr + 2 * n), dtype=int)
    for r, (i, j, _) in enumerate(obs):
        S[2 * r:2 * r + 2, :nk] = 1
        if nr and j > 0:
            S[2 * r:2 * r + 2, nk + 3 * (j - 1):nk + 3 * j] = 1
        S[2 * r:2 * r + 2, nk + nr + 2 * i:nk + nr + 2 * i + 2] = 1
    return S


# --- §6:3.1: direct Euclidean LM ------------------------------------------------------------------------------------

def direct_euclidean_lm(images, K0, Rs0, cs0, X0, passes: int = 2, zero_skew=False, max_nfev=100) -> dict:
    """Minimise sum_{i,j} d(P_i x_j, u_j^i)^2 over P_i = K [R_i | -R_i c_i] (common K) and the points (§6:3.1).
    R_i = X_i Delta(theta, phi, kappa) (Eulerian increments reset after each pass); camera 0 keeps R_0 = X_0 and
    c_0 fixed, and the first coordinate of c_1 is fixed (the scale gauge).  ``images[i][j]`` = (u, v) of point j
    in camera i (NaN = not seen).  Returns {"K", "R", "c", "X", "rms", "result"}."""
    m = len(Rs0)
    Ks = k_params(K0, zero_skew)
    nk = len(Ks)
    base = [np.asarray(R, float) for R in Rs0]
    cs = [np.asarray(c, float).copy() for c in cs0]
    X = np.asarray(X0, float).copy()
    obs = [(i, j, np.asarray(images[i][j], float)) for i in range(m) for j in range(len(X))
           if np.all(np.isfinite(images[i][j]))]
    res = None
    fix1 = cs[1][0]
    Ii, Jj, UV = _obs_arrays(obs)
    for _ in range(passes):
        th0 = np.concatenate([Ks, np.zeros(3 * (m - 1)), cs[1][1:], np.ravel(cs[2:]) if m > 2 else [], X.ravel()])

        def unpack(th, base=base):
            K = k_from_params(th[:nk], zero_skew)
            o = nk
            R = [base[0]] + [base[i] @ euler_rotation(*th[o + 3 * (i - 1):o + 3 * i]) for i in range(1, m)]
            o += 3 * (m - 1)
            c = [cs[0], np.concatenate([[fix1], th[o:o + 2]])]
            o += 2
            for i in range(2, m):
                c.append(th[o:o + 3])
                o += 3
            return K, R, c, th[o:].reshape(-1, 3)

        def fun(th):
            K, R, c, Xs = unpack(th)
            M = np.stack([K @ Ri for Ri in R])
            C = np.stack(c)
            return _reproject(np.einsum("oab,ob->oa", M[Ii], Xs[Jj] - C[Ii]), UV)
        res = _solve(fun, th0, lambda: _euclid_sparsity(Ii, Jj, nk, m, len(X)), max_nfev=max_nfev)
        K, R, c, X = unpack(res.x)
        Ks, base, cs = k_params(K, zero_skew), R, c
    rms = float(np.sqrt(np.mean(res.fun ** 2) * 2))
    return {"K": k_from_params(Ks, zero_skew), "R": base, "c": cs, "X": X, "rms": rms, "result": res}


def _euclid_sparsity(Ii, Jj, nk, m, n):
    lil_matrix = require("scipy.sparse").lil_matrix

    ncam = 3 * (m - 1) + 2 + 3 * max(m - 2, 0)
    S = lil_matrix((2 * len(Ii), nk + ncam + 3 * n), dtype=int)
    for r, (i, j) in enumerate(zip(Ii, Jj)):
        rows = slice(2 * r, 2 * r + 2)
        S[rows, :nk] = 1
        if i > 0:
            S[rows, nk + 3 * (i - 1):nk + 3 * i] = 1
            o = nk + 3 * (m - 1)
            if i == 1:
                S[rows, o:o + 2] = 1
            else:
                S[rows, o + 2 + 3 * (i - 2):o + 2 + 3 * (i - 1)] = 1
        S[rows, nk + ncam + 3 * j:nk + ncam + 3 * j + 3] = 1
    return S


# --- step 1 of §6:4.3: projective bundle adjustment ------------------------------------------------------------------

def projective_bundle(images, cams0, X0, max_nfev: int = 100) -> dict:
    """Minimise the image error over projective cameras (P_0 = [I | 0] fixed; each other P_i with its largest
    entry fixed, the scale gauge) and points (x, y, z, 1).  ``images[i]`` is n x 2 (NaN = unseen).
    Returns {"cameras", "X", "rms", "result"}."""
    m = len(cams0)
    cams0 = [np.asarray(P, float) for P in cams0]
    fixed = [int(np.argmax(np.abs(P.ravel()))) for P in cams0]
    X0 = np.asarray(X0, float)
    X0 = X0[:, :3] / X0[:, 3:4] if X0.shape[1] == 4 else X0
    obs = [(i, j, np.asarray(images[i][j], float)) for i in range(m) for j in range(len(X0))
           if np.all(np.isfinite(images[i][j]))]
    free = [[k for k in range(12) if k != fixed[i]] for i in range(m)]
    th0 = np.concatenate([cams0[i].ravel()[free[i]] for i in range(1, m)] + [X0.ravel()])

    def unpack(th):
        cams = [cams0[0]]
        for i in range(1, m):
            p = cams0[i].ravel().copy()
            p[free[i]] = th[11 * (i - 1):11 * i]
            cams.append(p.reshape(3, 4))
        return cams, th[11 * (m - 1):].reshape(-1, 3)

    Ii, Jj, UV = _obs_arrays(obs)

    def fun(th):
        cams, Xs = unpack(th)
        Xh = np.column_stack([Xs, np.ones(len(Xs))])
        return _reproject(np.einsum("oab,ob->oa", np.stack(cams)[Ii], Xh[Jj]), UV)
    lil_matrix = require("scipy.sparse").lil_matrix

    S = lil_matrix((2 * len(obs), len(th0)), dtype=int)
    for r, (i, j, _) in enumerate(obs):
        if i > 0:
            S[2 * r:2 * r + 2, 11 * (i - 1):11 * i] = 1
        S[2 * r:2 * r + 2, 11 * (m - 1) + 3 * j:11 * (m - 1) + 3 * j + 3] = 1
    res = _solve(fun, th0, lambda: S, max_nfev=max_nfev)
    cams, Xs = unpack(res.x)
    return {"cameras": cams, "X": Xs, "rms": float(np.sqrt(np.mean(res.fun ** 2) * 2)), "result": res}
