"""Float (numpy float64) reconstruction from lines and points in three views: the algorithm of seed 002 §5:2.8 and
its refinement by least squares (§5:2.9), the point equations of §5:3.4, and the line fitted to several points of
§5:2.10.  The exact counterparts are :mod:`exactchiral.tensors.trifocal_extra` (equations, design) and
:mod:`exactchiral.tensors.estimation` (epipoles, camera retrieval); this module is what ordinary float code does.

Conventions as in :mod:`.tensors`: ``T[i, q, r]`` (axis 0 = the covariant index of view 1), flattened in C order;
image points are homogeneous 3-vectors, measured points pixel pairs ``(x, y)``; lines are covariant 3-vectors.

Observations (pixels): ``points`` has shape (n, 3, 2) (point p seen in view v at ``points[p, v]``), ``segments`` has
shape (m, 3, 2, 2) (line l seen in view v as the segment with end points ``segments[l, v, 0]`` and
``segments[l, v, 1]``; end points need not correspond between views).

The algorithm (§5:2.8):

1. each image is translated and scaled so that the centroid of all its given coordinates is the origin and their
   average distance from it is sqrt(2) (:func:`normalising_transform`);
2. the lines of views 2, 3 are computed from their end points and scaled to ``l_1^2 + l_2^2 = 1``; end points have
   ``u^3 = 1``;
3. two equations (5.6) per line (the end points of the view-1 segment) and, per point, the nine (5.29) (the text's
   experiments, §5:2.4), the four (5.11) (§5:2.8 step 3) or the four orthonormal Householder equations (§5:3.4);
4. T is the unit least right singular vector of ``A`` (= the least eigenvector of ``A^T A``);
5. the epipoles are the common normals of the slices' null vectors (:func:`.tensors.epipoles_from_trifocal`);
6. the cameras by the recomputation method of §5:2.6: minimise ``||A H y||`` subject to ``||y|| = 1`` and
   ``C y = 0`` (``a_j^i a_4^i = 0``), with ``y = V' y'`` (V' = the columns of V past the rank of C);
7. points by linear triangulation (the least singular vector of the stacked ``[u]_x P``), lines as the two least
   right singular vectors of the three pulled-back planes ``P^T l``;
8. the cameras are brought back to pixel coordinates (``P = N^{-1} P_n``).

Errors (§5:2.9: "the RMS distance between the original points and the projection of the points obtained by
reconstruction"): for points, the RMS over points and views of the Euclidean pixel distance between the measured
point and the reprojected one; for lines, the RMS over end points and views of the pixel distance of each measured
end point from the reprojected line.

:func:`refine` is the Levenberg-Marquardt-type refinement (``scipy.optimize.least_squares``, trust-region
reflective, through :mod:`exactchiral.optional`) of the same errors over the cameras M', M'' (M = [I | 0] fixed), the
homogeneous points and the two points spanning each line.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .tensors import epipoles_from_trifocal

__all__ = ["normalising_transform", "homogeneous", "line_through", "normalise_line", "lines_through_point",
           "householder", "householder_lines", "point_equations", "line_equations", "design", "estimate_trifocal",
           "retrieval_system", "cameras_recomputation", "triangulate_point", "triangulate_line", "point_errors",
           "line_errors", "Reconstruction", "reconstruct_linear", "refine", "condition_number", "line_from_points"]


# ---------------------------------------------------------------------------------------------------------------
# data normalisation, lines
# ---------------------------------------------------------------------------------------------------------------

def normalising_transform(xy) -> np.ndarray:
    """The 3x3 similarity N of §5:2.5 for pixel coordinates ``xy`` (k, 2): N (x, y, 1) has centroid 0 and average
    distance sqrt(2) from the origin."""
    xy = np.asarray(xy, float).reshape(-1, 2)
    c = xy.mean(axis=0)
    d = np.mean(np.linalg.norm(xy - c, axis=1))
    s = np.sqrt(2) / d if d > 0 else 1.0
    return np.array([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1.0]])


def homogeneous(xy) -> np.ndarray:
    """(k, 2) pixel points -> (k, 3) homogeneous points with third coordinate 1."""
    xy = np.atleast_2d(np.asarray(xy, float))
    return np.hstack([xy, np.ones((len(xy), 1))])


def line_through(p, q) -> np.ndarray:
    """The line through two homogeneous points."""
    return np.cross(p, q)


def normalise_line(l) -> np.ndarray:
    """A line scaled so that ``l_1^2 + l_2^2 = 1`` (§5:2.3): then ``u^T l`` is the distance of u (u^3 = 1)."""
    l = np.asarray(l, float)
    return l / np.hypot(l[0], l[1])


def lines_through_point(u) -> np.ndarray:
    """(5.37) ``lambda_{qx} = u^j eps_{jqx}`` (rows q, columns x): columns (0, -u3, u2), (u3, 0, -u1), (-u2, u1, 0)."""
    u1, u2, u3 = np.asarray(u, float)
    return np.array([[0.0, u3, -u2], [-u3, 0.0, u1], [u2, -u1, 0.0]])


def householder(u) -> np.ndarray:
    """The Householder matrix h (symmetric, orthogonal) with ``(u / |u|)^T h = (0, 0, 1)`` (§5:3.4 step 1, after
    scaling u to unit length: an orthogonal matrix cannot map u to e_3 otherwise)."""
    u = np.asarray(u, float)
    w = u / np.linalg.norm(u)
    v = w - np.array([0.0, 0.0, 1.0])
    nv = v @ v
    if nv < 1e-30:
        return np.eye(3)
    return np.eye(3) - 2.0 * np.outer(v, v) / nv


def householder_lines(u) -> np.ndarray:
    """§5:3.4 step 2: the first two columns of :func:`householder`, an orthonormal pair of lines through u (3x2)."""
    return householder(u)[:, :2]


# ---------------------------------------------------------------------------------------------------------------
# equations
# ---------------------------------------------------------------------------------------------------------------

def _kron_rows(u, L1, L2) -> np.ndarray:
    """Rows ``u^i L1[q, x] L2[r, y] `` for all columns x of L1, y of L2 (rows (x, y), 27 columns (i, q, r))."""
    u = np.asarray(u, float)
    return np.einsum("i,qx,ry->xyiqr", u, L1, L2).reshape(L1.shape[1] * L2.shape[1], 27)


def point_equations(u, u1, u2, kind: str = "9") -> np.ndarray:
    """The equations of one point triple as rows of 27 coefficients: ``"9"`` the nine (5.29) (all x, y);
    ``"4"`` the four (5.11) (j = m = 3, points scaled to third coordinate 1: the lines through u', u'' parallel to the
    coordinate axes); ``"householder"`` the four orthonormal equations of §5:3.4 (Householder lines of the unit
    u', u'')."""
    u, u1, u2 = (np.asarray(x, float) for x in (u, u1, u2))
    if kind == "9":
        return _kron_rows(u, lines_through_point(u1), lines_through_point(u2))
    if kind == "4":
        u, u1, u2 = u / u[2], u1 / u1[2], u2 / u2[2]
        e3 = np.eye(3)[2]
        L1 = np.stack([u1[i] * e3 - np.eye(3)[i] for i in range(2)], axis=1)
        L2 = np.stack([u2[i] * e3 - np.eye(3)[i] for i in range(2)], axis=1)
        return _kron_rows(u, L1, L2)
    if kind == "householder":
        return _kron_rows(u, householder_lines(u1), householder_lines(u2))
    raise ValueError(f"point equations are '9', '4' or 'householder', got {kind!r}")


def line_equations(ends, l1, l2) -> np.ndarray:
    """(5.6): one row ``u (x) l' (x) l''`` per end point u of the view-1 segment (2 x 27)."""
    return np.stack([np.einsum("i,q,r->iqr", np.asarray(u, float), l1, l2).ravel() for u in ends])


def design(points_h, lines_h, kind: str = "9") -> np.ndarray:
    """The stacked equations of homogeneous point triples ``points_h`` (n, 3, 3) and line correspondences
    ``lines_h`` given as (view-1 end points (2, 3), l' (3,), l'' (3,))."""
    blocks = [point_equations(*p, kind=kind) for p in points_h]
    blocks += [line_equations(e, l1, l2) for e, l1, l2 in lines_h]
    return np.vstack(blocks)


def estimate_trifocal(A) -> np.ndarray:
    """T: the unit least right singular vector of A (§5:2.5: the least eigenvector of A^T A), shape (3, 3, 3)."""
    return np.linalg.svd(A)[2][-1].reshape(3, 3, 3)


def condition_number(A, n: int | None = None) -> float:
    """§5:3.4: sigma_1 / sigma_n, n = the number of linearly independent equations (default: all columns)."""
    s = np.linalg.svd(A, compute_uv=False)
    n = len(s) if n is None else n
    return float(s[0] / s[n - 1])


# ---------------------------------------------------------------------------------------------------------------
# cameras from T (§5:2.6, the recomputation method)
# ---------------------------------------------------------------------------------------------------------------

def retrieval_system(e2, e3) -> tuple:
    """(H, C): (5.4) as ``t = H y`` (27 x 18; y = the 9 entries a_j^i of M' then the 9 b_j^i of M'', row-major) and
    the gauge constraints ``a_j^i a_4^i = 0`` as ``C y = 0`` (3 x 18)."""
    H = np.zeros((27, 18))
    for i in range(3):
        for j in range(3):
            for k in range(3):
                row = 9 * i + 3 * j + k
                H[row, 3 * j + i] += e3[k]
                H[row, 9 + 3 * k + i] -= e2[j]
    C = np.zeros((3, 18))
    for j in range(3):
        for i in range(3):
            C[j, 3 * i + j] = e2[i]
    return H, C


def cameras_recomputation(A, e2, e3) -> tuple:
    """(M', M''): minimise ``||A H y||`` subject to ``||y|| = 1``, ``C y = 0`` (§5:2.6 algorithm, steps 2-6):
    ``y = V' y'`` with V' the columns of V (C = U D V^T) past the rank of C, y' the least eigenvector of
    ``V'^T H^T A^T A H V'``."""
    H, C = retrieval_system(e2, e3)
    _, s, Vt = np.linalg.svd(C)
    r = int(np.sum(s > s[0] * 1e-12))
    Vp = Vt[r:].T
    AHV = A @ H @ Vp
    yp = np.linalg.svd(AHV)[2][-1]
    y = Vp @ yp
    M2 = np.hstack([y[:9].reshape(3, 3), np.asarray(e2, float)[:, None]])
    M3 = np.hstack([y[9:].reshape(3, 3), np.asarray(e3, float)[:, None]])
    return M2, M3


# ---------------------------------------------------------------------------------------------------------------
# triangulation and errors
# ---------------------------------------------------------------------------------------------------------------

def _skew(u) -> np.ndarray:
    a, b, c = u
    return np.array([[0.0, -c, b], [c, 0.0, -a], [-b, a, 0.0]])


def triangulate_point(cams, pts_h) -> np.ndarray:
    """Linear triangulation: the unit least right singular vector of the stacked ``[u_v]_x P_v``; ``pts_h`` (3, 3)
    for one point or (n, 3, 3) for n points (batched)."""
    U = np.asarray(pts_h, float)
    one = U.ndim == 2
    U = U.reshape(-1, len(cams), 3)
    U = U / np.linalg.norm(U, axis=2, keepdims=True)
    A = np.einsum("pvij,vjk->pvik", _skews(U), np.stack(cams)).reshape(len(U), 3 * len(cams), 4)
    X = np.linalg.svd(A)[2][:, -1]
    return X[0] if one else X


def triangulate_line(cams, lines) -> np.ndarray:
    """The world line of image lines (one per camera): the two least right singular vectors of the stacked
    pulled-back planes ``P_v^T l_v`` (unit planes), as a (2, 4) array of points spanning it; ``lines`` (3, 3) for
    one line or (m, 3, 3) for m lines (batched, then (m, 2, 4))."""
    Lh = np.asarray(lines, float)
    one = Lh.ndim == 2
    Lh = Lh.reshape(-1, len(cams), 3)
    A = np.einsum("vjk,mvj->mvk", np.stack(cams), Lh)
    A = A / np.linalg.norm(A, axis=2, keepdims=True)
    L = np.linalg.svd(A)[2][:, -2:]
    return L[0] if one else L


def _project(P, X) -> np.ndarray:
    x = P @ X
    return x[:2] / x[2]


def point_errors(cams, Xs, points) -> np.ndarray:
    """Pixel distances between the measured points ``points`` (n, 3, 2) and the reprojected ``P_v X_p`` (n, 3)."""
    return np.array([[np.linalg.norm(_project(P, X) - points[p, v]) for v, P in enumerate(cams)]
                     for p, X in enumerate(Xs)])


def line_errors(cams, Ls, segments) -> np.ndarray:
    """Pixel distances of the measured end points ``segments`` (m, 3, 2, 2) from the reprojected lines
    ``(P X_1) x (P X_2)`` (m, 3, 2)."""
    out = np.empty(segments.shape[:3])
    for k, L in enumerate(Ls):
        for v, P in enumerate(cams):
            l = normalise_line(np.cross(P @ L[0], P @ L[1]))
            for e in range(2):
                out[k, v, e] = abs(l @ np.append(segments[k, v, e], 1.0))
    return out


def _rms(x) -> float:
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x ** 2))) if x.size else 0.0


@dataclass
class Reconstruction:
    """Cameras in pixel coordinates (M = N_1^{-1} [I | 0]), points, lines (pairs of points), the RMS errors, and
    the normalising transforms with the cameras in normalised coordinates (the frame of :func:`refine`)."""

    cameras: list
    points: np.ndarray
    lines: np.ndarray
    point_rms: float
    line_rms: float
    transforms: list
    normalised_cameras: list
    tensor: np.ndarray


def _normalised_observations(points, segments):
    points = np.asarray(points, float).reshape(-1, 3, 2)
    segments = np.asarray(segments, float).reshape(-1, 3, 2, 2)
    Ns = [normalising_transform(np.vstack([points[:, v].reshape(-1, 2), segments[:, v].reshape(-1, 2)]))
          for v in range(3)]
    ph = np.array([[Ns[v] @ np.append(points[p, v], 1.0) for v in range(3)] for p in range(len(points))])
    eh = np.array([[[Ns[v] @ np.append(segments[k, v, e], 1.0) for e in range(2)] for v in range(3)]
                   for k in range(len(segments))])
    return points, segments, Ns, ph.reshape(-1, 3, 3), eh.reshape(-1, 3, 2, 3)


def _refine_structure(cams_n, Ninv, Xs, Ls, points, segments):
    """Step 7 with the triangulation of [33] (the optimal one: least squares in the image): the points and the lines
    refined with the cameras fixed (``scipy.optimize.least_squares``, MINPACK; the problem separates into one small
    problem per point and per line, solved together), starting from the linear estimates.  Without scipy the linear
    estimates are returned."""
    from ..optional import optional_module

    opt = optional_module("scipy.optimize")
    if opt is None or (len(Xs) == 0 and len(Ls) == 0):
        return Xs, Ls
    X0, L0, Bp, Bl = _structure_basis(Xs, Ls)
    cams = np.concatenate([cams_n[1].ravel(), cams_n[2].ravel()])
    args = (len(X0), len(L0), Ninv, points, segments)

    def full(z):
        return np.concatenate([cams, _structure_move(X0, L0, Bp, Bl, z)])
    sol = opt.least_squares(lambda z: _residuals(full(z), *args), np.zeros(3 * len(X0) + 4 * len(L0)),
                            jac=lambda z: _jacobian(full(z), *args, bases=(None, Bp, Bl)), method="lm")
    prm = _structure_move(X0, L0, Bp, Bl, sol.x)
    return prm[:4 * len(X0)].reshape(-1, 4), prm[4 * len(X0):].reshape(-1, 2, 4)


def reconstruct_linear(points, segments, kind: str = "9", triangulation: str = "optimal") -> Reconstruction:
    """The linear algorithm of §5:2.8 (steps 1-8, see the module doc) on pixel observations; ``triangulation``
    ``"optimal"`` (step 7 with [33]: each point and line refined alone in the image, cameras fixed; needs scipy,
    else linear) or ``"linear"``."""
    points, segments, Ns, ph, eh = _normalised_observations(points, segments)
    lines_h = [(eh[k, 0], normalise_line(np.cross(*eh[k, 1])), normalise_line(np.cross(*eh[k, 2])))
               for k in range(len(eh))]
    A = design(ph, lines_h, kind)
    T = estimate_trifocal(A)
    e2, e3 = epipoles_from_trifocal(T)
    M2, M3 = cameras_recomputation(A, e2, e3)
    cams_n = [np.hstack([np.eye(3), np.zeros((3, 1))]), M2, M3]
    Xs = triangulate_point(cams_n, ph) if len(ph) else np.zeros((0, 4))
    Ls = triangulate_line(cams_n, np.cross(eh[:, :, 0], eh[:, :, 1])) if len(eh) else np.zeros((0, 2, 4))
    Ninv = [np.linalg.inv(N) for N in Ns]
    if triangulation == "optimal":
        Xs, Ls = _refine_structure(cams_n, Ninv, Xs, Ls, points, segments)
    elif triangulation != "linear":
        raise ValueError(f"triangulation is 'optimal' or 'linear', got {triangulation!r}")
    cams = [Ni @ P for Ni, P in zip(Ninv, cams_n)]
    return Reconstruction(cams, Xs, Ls, _rms(point_errors(cams, Xs, points)), _rms(line_errors(cams, Ls, segments)),
                          Ns, cams_n, T)


# ---------------------------------------------------------------------------------------------------------------
# refinement (§5:2.9: Levenberg-Marquardt iterative least squares)
# ---------------------------------------------------------------------------------------------------------------

def _unpack(params, n_pts, n_lines, Ninv):
    M = [np.hstack([np.eye(3), np.zeros((3, 1))]), params[:12].reshape(3, 4), params[12:24].reshape(3, 4)]
    C = np.stack([Ni @ Mi for Ni, Mi in zip(Ninv, M)])
    Xs = params[24:24 + 4 * n_pts].reshape(n_pts, 4)
    Ls = params[24 + 4 * n_pts:].reshape(n_lines, 2, 4)
    return C, Xs, Ls


def _residuals(params, n_pts, n_lines, Ninv, points, segments):
    """Pixel residuals: (x / x_3 - measured) for every point and view, then the distance of every measured end point
    from the projected line ``(C X_1) x (C X_2)`` (scaled to l_1^2 + l_2^2 = 1)."""
    C, Xs, Ls = _unpack(params, n_pts, n_lines, Ninv)
    x = np.einsum("vij,pj->pvi", C, Xs)
    r_pts = (x[..., :2] / x[..., 2:3] - points).ravel()
    ends = np.einsum("vij,kej->kvei", C, Ls)
    l = np.cross(ends[:, :, 0], ends[:, :, 1])
    l = l / np.hypot(l[..., 0], l[..., 1])[..., None]
    r_lines = (np.einsum("kvec,kvc->kve", segments, l[..., :2]) + l[..., 2:3]).ravel()
    return np.concatenate([r_pts, r_lines])


def _skews(v) -> np.ndarray:
    """[v]_x for a stack of 3-vectors (..., 3) -> (..., 3, 3)."""
    z = np.zeros(v.shape[:-1])
    a, b, c = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -c, b], -1), np.stack([c, z, -a], -1), np.stack([-b, a, z], -1)], -2)


def _derivatives(params, n_pts, n_lines, Ninv, points, segments) -> tuple:
    """The nonzero blocks of the Jacobian of :func:`_residuals`: for points ``(dcam (p, 3, 2, 24), dX (p, 3, 2, 4))``
    and for lines ``(dcam (k, 3, 2, 24), dX1 (k, 3, 2, 4), dX2 (k, 3, 2, 4))`` (rows: view, coordinate or end point;
    dcam: the derivative in the 24 entries of (M', M''), zero for view 1)."""
    C, Xs, Ls = _unpack(params, n_pts, n_lines, Ninv)
    Nv = np.stack(Ninv)
    x = np.einsum("vij,pj->pvi", C, Xs)                                         # (p, v, 3)
    D = np.zeros(x.shape[:2] + (2, 3))
    D[..., 0, 0] = D[..., 1, 1] = 1 / x[..., 2]
    D[..., 0, 2] = -x[..., 0] / x[..., 2] ** 2
    D[..., 1, 2] = -x[..., 1] / x[..., 2] ** 2
    dX = np.einsum("pvij,vjk->pvik", D, C)
    dMp = np.einsum("pvia,pb->pviab", np.einsum("pvij,vja->pvia", D, Nv), Xs).reshape(n_pts, 3, 2, 12)
    ends = np.einsum("vij,kej->kvei", C, Ls)                                     # (k, v, 2, 3)
    P, Q = ends[:, :, 0], ends[:, :, 1]
    l = np.cross(P, Q)
    n = np.hypot(l[..., 0], l[..., 1])
    s = np.concatenate([segments, np.ones(segments.shape[:3] + (1,))], -1)      # (k, v, e, 3)
    sl = np.einsum("kvec,kvc->kve", s, l)
    l12 = np.concatenate([l[..., :2], np.zeros(l.shape[:2] + (1,))], -1)
    g = s / n[..., None, None] - (sl / n[..., None] ** 3)[..., None] * l12[:, :, None, :]   # df/dl
    gP = -np.einsum("kvec,kvcd->kved", g, _skews(Q))                            # df/dp, p = C X_1
    gQ = np.einsum("kvec,kvcd->kved", g, _skews(P))                             # df/dq, q = C X_2
    dX1, dX2 = np.einsum("kved,vdj->kvej", gP, C), np.einsum("kved,vdj->kvej", gQ, C)
    dMl = (np.einsum("kvea,kb->kveab", np.einsum("kved,vda->kvea", gP, Nv), Ls[:, 0])
           + np.einsum("kvea,kb->kveab", np.einsum("kved,vda->kvea", gQ, Nv), Ls[:, 1])).reshape(n_lines, 3, 2, 12)

    def cam(dM):
        out = np.zeros(dM.shape[:3] + (24,))
        out[:, 1, :, :12], out[:, 2, :, 12:] = dM[:, 1], dM[:, 2]
        return out
    return (cam(dMp), dX), (cam(dMl), dX1, dX2)


def _block_diagonal(blocks) -> np.ndarray:
    """(n, r, c) blocks -> the (n r) x (n c) block-diagonal matrix."""
    n, r, c = blocks.shape
    out = np.zeros((n, r, n, c))
    out[np.arange(n), :, np.arange(n), :] = blocks
    return out.reshape(n * r, n * c)


def _jacobian(params, n_pts, n_lines, Ninv, points, segments, bases=None):
    """The analytic Jacobian of :func:`_residuals`.  Without ``bases``: dense, columns M' (12), M'' (12), points
    (4 each), lines (8 each).  With ``bases = (Bc (24, c) or None, Bp (p, 4, 3), Bl (k, 4, 2))``: in the minimal
    coordinates of :func:`refine` (camera moves ``Bc``, or none; point moves ``Bp``; moves ``Bl`` of each of a line's
    two points), assembled block by block."""
    (cp, dX), (cl, dX1, dX2) = _derivatives(params, n_pts, n_lines, Ninv, points, segments)
    if bases is None:
        Bc = np.eye(24)
        Bp = np.broadcast_to(np.eye(4), (n_pts, 4, 4))
        Bl = np.broadcast_to(np.eye(4), (n_lines, 4, 4))
    else:
        Bc, Bp, Bl = bases
    blocks = []
    if Bc is not None:
        kc = Bc.shape[1]
        blocks.append(np.vstack([np.einsum("pvec,ck->pvek", cp, Bc).reshape(6 * n_pts, kc),
                                 np.einsum("pvec,ck->pvek", cl, Bc).reshape(6 * n_lines, kc)]))
    kp, kl = Bp.shape[2], 2 * Bl.shape[2]
    jp = _block_diagonal(np.einsum("pvej,pjk->pvek", dX, Bp).reshape(n_pts, 6, kp))
    jl = _block_diagonal(np.concatenate([np.einsum("pvej,pjk->pvek", dX1, Bl),
                                         np.einsum("pvej,pjk->pvek", dX2, Bl)], -1).reshape(n_lines, 6, kl))
    structure = np.zeros((6 * (n_pts + n_lines), jp.shape[1] + jl.shape[1]))
    structure[:6 * n_pts, :jp.shape[1]] = jp
    structure[6 * n_pts:, jp.shape[1]:] = jl
    blocks.append(structure)
    return np.hstack(blocks)


def _complement(V) -> np.ndarray:
    """An orthonormal basis (columns) of the orthogonal complement in R^k of the span of the rows of V (of full row
    rank), by Gram-Schmidt against the standard basis; V (r, k) -> (k, k - r), or batched (n, r, k) -> (n, k, k - r)."""
    V = np.asarray(V, float)
    one = V.ndim == 2
    V = V.reshape((-1,) + V.shape[-2:])
    n, r, k = V.shape
    basis = []
    for i in range(r):
        w = V[:, i].copy()
        for b in basis:
            w -= np.einsum("nk,nk->n", w, b)[:, None] * b
        basis.append(w / np.linalg.norm(w, axis=1, keepdims=True))
    out = []
    for e in np.eye(k)[np.argsort(np.abs(V).sum(axis=(0, 1)))]:
        w = np.broadcast_to(e, (n, k)).copy()
        for b in basis:
            w -= np.einsum("nk,nk->n", w, b)[:, None] * b
        nw = np.linalg.norm(w, axis=1, keepdims=True)
        if len(out) < k - r:
            basis.append(w / np.where(nw > 0, nw, 1))
            out.append(basis[-1])
    C = np.stack(out, axis=2)
    return C[0] if one else C


def _structure_basis(Xs, Ls) -> tuple:
    """(X0, L0, Bp, Bl): the unit points and line points, and the bases of their minimal moves: each point in the
    orthogonal complement of itself in R^4 (Bp (p, 4, 3)), each of the two points of a line in the complement of
    both (Bl (k, 4, 2)): 3 parameters per point, 4 per line."""
    Xs = np.asarray(Xs, float).reshape(-1, 4)
    Ls = np.asarray(Ls, float).reshape(-1, 2, 4)
    X0 = Xs / np.linalg.norm(Xs, axis=1, keepdims=True) if len(Xs) else Xs
    L0 = Ls / np.linalg.norm(Ls, axis=2, keepdims=True) if len(Ls) else Ls
    Bp = _complement(X0[:, None, :]) if len(X0) else np.zeros((0, 4, 3))
    Bl = _complement(L0) if len(L0) else np.zeros((0, 4, 2))
    return X0, L0, Bp, Bl


def _structure_move(X0, L0, Bp, Bl, z) -> np.ndarray:
    """The flat points and lines moved by the minimal parameters z (3 per point, then 4 per line)."""
    n, m = len(X0), len(L0)
    zp = z[:3 * n].reshape(n, 3)
    zl = z[3 * n:].reshape(m, 2, 2)
    Xs = X0 + np.einsum("pjk,pk->pj", Bp, zp)
    Ls = L0 + np.einsum("kjc,kec->kej", Bl, zl)
    return np.concatenate([Xs.ravel(), Ls.ravel()])


def _camera_basis(M2, M3) -> np.ndarray:
    """An orthonormal basis (24 x 18) of the moves of (M', M'') (M = [I | 0] fixed) orthogonal to the 6 gauge
    directions: M' -> M' H, M'' -> M'' H with H = [[I, 0], [v^T, k]] (4), and the scales of M' and M'' (2)."""
    a4, b4 = M2[:, 3], M3[:, 3]
    dirs = []
    for j in range(3):
        d2, d3 = np.zeros((3, 4)), np.zeros((3, 4))
        d2[:, j], d3[:, j] = a4, b4
        dirs.append(np.concatenate([d2.ravel(), d3.ravel()]))
    d2, d3 = np.zeros((3, 4)), np.zeros((3, 4))
    d2[:, 3], d3[:, 3] = a4, b4
    dirs.append(np.concatenate([d2.ravel(), d3.ravel()]))
    dirs.append(np.concatenate([M2.ravel(), np.zeros(12)]))
    dirs.append(np.concatenate([np.zeros(12), M3.ravel()]))
    return _complement(np.array(dirs))


def refine(rec: Reconstruction, points, segments, max_nfev: int = 200):
    """Least-squares refinement (§5:2.9) of ``rec`` against the pixel observations: minimises the squared point
    distances and end-point-to-line distances over M', M'' (normalised frame, M = [I | 0] fixed), the points and
    the lines, with ``scipy.optimize.least_squares`` (Levenberg-Marquardt, MINPACK, analytic Jacobian), in minimal
    parameters: the camera moves orthogonal to the projective gauge (18), 3 per point, 4 per line.  Returns the
    refined :class:`Reconstruction`, or None when scipy is not installed."""
    from ..optional import optional_module

    opt = optional_module("scipy.optimize")
    if opt is None:
        return None
    points = np.asarray(points, float).reshape(-1, 3, 2)
    segments = np.asarray(segments, float).reshape(-1, 3, 2, 2)
    n_pts, n_lines = len(points), len(segments)
    Ninv = [np.linalg.inv(N) for N in rec.transforms]
    M2, M3 = rec.normalised_cameras[1], rec.normalised_cameras[2]
    sc = np.linalg.norm(np.concatenate([M2.ravel(), M3.ravel()]))
    M2, M3 = M2 / sc, M3 / sc
    X0, L0, Bp, Bl = _structure_basis(rec.points, rec.lines)
    Bc = _camera_basis(M2, M3)
    c0 = np.concatenate([M2.ravel(), M3.ravel()])
    kc = Bc.shape[1]
    args = (n_pts, n_lines, Ninv, points, segments)

    def full(z):
        return np.concatenate([c0 + Bc @ z[:kc], _structure_move(X0, L0, Bp, Bl, z[kc:])])

    def fun(z):
        return _residuals(full(z), *args)

    def jac(z):
        return _jacobian(full(z), *args, bases=(Bc, Bp, Bl))

    n_min = kc + 3 * n_pts + 4 * n_lines
    method = "lm" if 6 * (n_pts + n_lines) >= n_min else "trf"
    sol = opt.least_squares(fun, np.zeros(n_min), jac=jac, method=method, max_nfev=max_nfev)
    prm = full(sol.x)
    cams_n = [rec.normalised_cameras[0], prm[:12].reshape(3, 4), prm[12:24].reshape(3, 4)]
    cams = [Ni @ P for Ni, P in zip(Ninv, cams_n)]
    Xs = prm[24:24 + 4 * n_pts].reshape(n_pts, 4)
    Ls = prm[24 + 4 * n_pts:].reshape(n_lines, 2, 4)
    return Reconstruction(cams, Xs, Ls, _rms(point_errors(cams, Xs, points)), _rms(line_errors(cams, Ls, segments)),
                          rec.transforms, cams_n, rec.tensor)


# ---------------------------------------------------------------------------------------------------------------
# §5:2.10: a line specified by several points
# ---------------------------------------------------------------------------------------------------------------

def line_from_points(points_h) -> dict:
    """§5:2.10 in float: ``E = sum u_i u_i^T`` (u^3 = 1), ``xi_0`` = the least root of ``det(E - xi J) = 0``
    (J = diag(1, 1, 0)), the best line (the null vector of ``E - xi_0 J``, scaled to l_1^2 + l_2^2 = 1),
    ``E - xi_0 J = V diag(r, s, 0) V^T`` and the two weighted points ``sqrt(r) v_1``, ``sqrt(s) v_2`` of (5.13)."""
    U = np.asarray(points_h, float)
    U = U / U[:, 2:3]
    E = U.T @ U
    J = np.diag([1.0, 1.0, 0.0])
    # det(E - xi J) = c2 xi^2 + c1 xi + c0
    c2 = E[2, 2]
    c1 = -(E[0, 0] * E[2, 2] - E[0, 2] ** 2 + E[1, 1] * E[2, 2] - E[1, 2] ** 2)
    c0 = np.linalg.det(E)
    xi0 = float(np.min(np.roots([c2, c1, c0]).real))
    R = E - xi0 * J
    w, V = np.linalg.eigh(R)
    order = np.argsort(w)[::-1]
    w, V = w[order], V[:, order]
    line = normalise_line(V[:, 2])
    return {"E": E, "xi0": xi0, "line": line, "r": float(w[0]), "s": float(w[1]),
            "points": np.stack([np.sqrt(max(w[0], 0)) * V[:, 0], np.sqrt(max(w[1], 0)) * V[:, 1]])}
