"""Float mirror of :mod:`exactchiral.chirality.hartley`, :mod:`~exactchiral.chirality.realizations` and
:mod:`~exactchiral.chirality.cheiral_sequences` (seed 002 Part IV): same function names, numpy float64 in and out,
no error bounds (what ordinary floating-point code would say).  The conventions are those of the exact modules:
the signed centre of Definition 4.8 (c_i = (-1)^i det P^(i)), w = (P x)_3, chi ≐ t det M / w, the sign
normalisation of §4:7, the charts psi_k of P^n with eps_k = (-1)^(k+n+1).

The claims of :mod:`exactchiral.claims.hartley_mundy.part4` call these in their float cross-checks.
"""

from __future__ import annotations

import numpy as np

__all__ = ["signed_centre", "camera_w", "chi_sign", "w_values", "quasi_affine_by_signs", "depth_products",
           "sign_condition", "normalise_weak_realization", "cheiral_inequalities", "cheiral_lp", "factor_fundamental",
           "normal_form_realization", "swap_points", "standard_frame",
           "projective_basis_map", "canonical_basis", "cheiral_sequence", "jacobian_det", "chart_orientation",
           "chart", "chart_inverse", "chart_map_jacobian_det"]


def _arr(a, shape=None) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    if shape is not None and a.shape != shape:
        raise ValueError(f"expected shape {shape}, got {a.shape}")
    return a


def _points(points) -> np.ndarray:
    """Finite points (homogeneous rows) divided by their last coordinate."""
    X = np.atleast_2d(_arr(points))
    if np.any(X[:, -1] == 0):
        raise ValueError("a point at infinity has no x^")
    return X / X[:, -1:]


# --- cameras -----------------------------------------------------------------------------------------------------

def signed_centre(P) -> np.ndarray:
    """Definition 4.8: c_i = (-1)^i det P^(i), i = 1..4."""
    P = _arr(P, (3, 4))
    return np.array([(1 if (i + 1) % 2 == 0 else -1) * np.linalg.det(np.delete(P, i, axis=1)) for i in range(4)])


def camera_w(P, x) -> float:
    """w = (P x)_3."""
    return float(_arr(P, (3, 4))[2] @ _arr(x))


def chi_sign(x, P) -> int:
    """sign(t det M / w) (Definition 4.2); the float sign of 0 or +-inf is whatever numpy says."""
    P, x = _arr(P, (3, 4)), _arr(x)
    return int(np.sign(np.linalg.det(P[:, :3]) * x[3] / (P[2] @ x)))


# --- quasi-affine maps -------------------------------------------------------------------------------------------

def w_values(H, points) -> np.ndarray:
    """w_i = h_last^T x^_i (Theorem 4.5)."""
    H = _arr(H)
    return _points(points) @ H[-1]


def quasi_affine_by_signs(H, points) -> bool:
    """Theorem 4.5: all w_i of one sign."""
    ws = w_values(H, points)
    return bool(np.all(ws > 0) or np.all(ws < 0))


def jacobian_det(H, x) -> float:
    """det J of x~ -> (H x^)_{1..n} / (H x^)_{n+1} at x (quotient rule)."""
    H = _arr(H)
    n = H.shape[0] - 1
    xh = _points(x)[0]
    y = H @ xh
    w = y[n]
    J = (H[:n, :n] * w - np.outer(y[:n], H[n, :n])) / w ** 2
    return float(np.linalg.det(J))


# --- realizations ------------------------------------------------------------------------------------------------

def depth_products(P, P2, xs) -> np.ndarray:
    """w_i w'_i (Prop. 4.14)."""
    X = np.atleast_2d(_arr(xs))
    return (X @ _arr(P, (3, 4))[2]) * (X @ _arr(P2, (3, 4))[2])


def sign_condition(P, P2, xs) -> bool:
    """Theorem 4.16's condition: all w_i w'_i of one sign (nonzero)."""
    p = depth_products(P, P2, xs)
    return bool(np.all(p > 0) or np.all(p < 0))


def normalise_weak_realization(P, P2, xs) -> tuple:
    """§4:7: P -> -P if w_1 w'_1 < 0, then x_i -> sign(w_i) x_i (float signs)."""
    P, P2 = _arr(P, (3, 4)), _arr(P2, (3, 4))
    X = np.atleast_2d(_arr(xs))
    if not sign_condition(P, P2, X):
        raise ValueError("the products w_i w'_i do not have one sign")
    if (P[2] @ X[0]) * (P2[2] @ X[0]) < 0:
        P = -P
    return P, P2, X * np.sign(X @ P[2])[:, None]


def cheiral_inequalities(P, P2, xs, delta: int) -> np.ndarray:
    """(4.4) after the §4:7 normalisation: the rows x_i^T, delta c^T, delta c'^T (the unknown is h_4)."""
    Pn, P2n, X = normalise_weak_realization(P, P2, xs)
    return np.vstack([X, delta * signed_centre(Pn), delta * signed_centre(P2n)])


def cheiral_lp(P, P2, xs, delta: int, tol: float = 1e-9) -> tuple:
    """The report's LP (§4:7) with scipy's HiGHS on unit-normalised rows: maximise d with a^T h_4 >= d, box
    -1 <= v_j <= 1.  Returns (d*, h_4, solvable) with solvable = d* > tol (a float decision needs a threshold).
    Needs scipy (the ``float`` extra): :class:`~exactchiral.optional.MissingOptional` otherwise."""
    from ..optional import require

    linprog = require("scipy.optimize").linprog

    A = cheiral_inequalities(P, P2, xs, delta)
    A = A / np.linalg.norm(A, axis=1, keepdims=True)
    res = linprog(c=[0, 0, 0, 0, -1], A_ub=np.hstack([-A, np.ones((len(A), 1))]), b_ub=np.zeros(len(A)),
                  bounds=[(-1, 1)] * 4 + [(None, None)], method="highs")
    if res.status != 0:
        return float("nan"), np.full(4, np.nan), False
    return float(-res.fun), np.asarray(res.x[:4]), bool(-res.fun > tol)


def factor_fundamental(F, a=(1.0, 1.0, 1.0)) -> tuple:
    """(t, M) with F = [t]_x M (Prop. 2.5, Lemma 2.6): t the least left singular vector of F (its sign is the
    SVD's) and M = -[t]_x F / |t|^2 + t a^T (the exact function picks the first a of a list making M invertible;
    here a is given, (1, 1, 1) by default)."""
    from .tensors import skew

    F = _arr(F, (3, 3))
    t = np.linalg.svd(F.T)[2][-1]
    return t, -skew(t) @ F / (t @ t) + np.outer(t, a)


def normal_form_realization(F, us, vs) -> tuple:
    """(P, P', xs): P = [I | 0], P' = [M | t] (:func:`factor_fundamental`) and x_i = (u^_i; alpha_i) with
    M u^ = beta u^' - alpha t solved in least squares (image points with last coordinate 1, rows of us, vs)."""
    t, M = factor_fundamental(F)
    xs = []
    for a, b in zip(np.atleast_2d(_arr(us)), np.atleast_2d(_arr(vs))):
        A = np.stack([b, -t], axis=1)
        beta, alpha = np.linalg.lstsq(A, M @ a, rcond=None)[0]
        xs.append(np.array([a[0], a[1], a[2], alpha]))
    P = np.hstack([np.eye(3), np.zeros((3, 1))])
    return P, np.hstack([M, t[:, None]]), np.array(xs)


def swap_points(xs) -> np.ndarray:
    """§4:7.1's swap of the last two coordinates of every point (rows)."""
    return np.atleast_2d(_arr(xs))[:, [0, 1, 3, 2]]


# --- cheiral sequences -------------------------------------------------------------------------------------------

def standard_frame(points) -> np.ndarray:
    """[p_1..p_{n+1}] diag([p_1..p_{n+1}]^{-1} p_{n+2}) for n+2 points of P^n (rows)."""
    pts = np.atleast_2d(_arr(points))
    d = pts.shape[1]
    if pts.shape[0] != d + 1:
        raise ValueError(f"a projective frame of P^{d - 1} has {d + 1} points")
    B = pts[:d].T
    lam = np.linalg.solve(B, pts[d])
    return B * lam


def projective_basis_map(source, target) -> np.ndarray:
    """G with G source_i ≈ target_i: std(target) std(source)^{-1}."""
    return standard_frame(target) @ np.linalg.inv(standard_frame(source))


def canonical_basis(n: int) -> np.ndarray:
    """0, e_1, ..., e_n, (1, ..., 1) as homogeneous rows."""
    pts = [[0.0] * n] + [[float(i == j) for j in range(n)] for i in range(n)] + [[1.0] * n]
    return np.hstack([np.array(pts), np.ones((n + 2, 1))])


def cheiral_sequence(points, basis=None) -> tuple:
    """(eta, signs): eta_i = (G x^_i)_{n+1} with G the basis map of the first n+2 points (scaled to max |G| = 1),
    and the sign sequence normalised to start with +1 (its first nonzero entry)."""
    X = _points(points)
    n = X.shape[1] - 1
    E = canonical_basis(n) if basis is None else _points(basis)
    G = projective_basis_map(X[:n + 2], E)
    G = G / np.abs(G).max()
    eta = X @ G[n]
    s = [int(v) for v in np.sign(eta)]
    f0 = next((v for v in s if v != 0), 1)
    return eta, tuple(v * f0 for v in s)


# --- charts of P^n -----------------------------------------------------------------------------------------------

def chart_orientation(k: int, n: int = 3) -> int:
    """eps_k = (-1)^(k+n+1) (1-indexed chart k)."""
    return 1 if (k + n + 1) % 2 == 0 else -1


def chart(x, k: int, oriented: bool = True) -> np.ndarray:
    """psi_k(x) = (eps_k x_{j1}, x_{j2}, ...) / x_k."""
    x = _arr(x)
    n = len(x) - 1
    y = np.delete(x, k - 1) / x[k - 1]
    if oriented:
        y[0] *= chart_orientation(k, n)
    return y


def chart_inverse(y, k: int, oriented: bool = True) -> np.ndarray:
    """psi_k^{-1}(y), the representative with x_k = 1."""
    y = _arr(y).copy()
    n = len(y)
    if oriented:
        y[0] *= chart_orientation(k, n)
    return np.insert(y, k - 1, 1.0)


def chart_map_jacobian_det(H, y, k: int, l: int, oriented: bool = True) -> float:
    """det of the derivative of psi_l o h o psi_k^{-1} at y (quotient rule, float)."""
    H = _arr(H)
    y = _arr(y)
    n = len(y)
    z = H @ chart_inverse(y, k, oriented)
    base = chart_inverse(np.zeros(n), k, oriented)
    dz = np.array([H @ (chart_inverse(np.eye(n)[j], k, oriented) - base) for j in range(n)])  # row j = dz/dy_j
    el = chart_orientation(l, n) if oriented else 1

    def num(v):
        out = np.delete(v, l - 1)
        out[0] *= el
        return out

    zl = z[l - 1]
    J = np.column_stack([(num(dz[j]) * zl - num(z) * dz[j][l - 1]) / zl ** 2 for j in range(n)])
    return float(np.linalg.det(J))
