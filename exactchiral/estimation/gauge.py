"""The projective freedom left once the first camera is fixed to ``P_0 = [I | 0]`` (seed 002 §2:1.5 and §2:2.2),
decided exactly.

* The homographies keeping ``[I | 0]``: ``{G : [I | 0] G = lambda [I | 0]}`` is the 5-dimensional space
  ``G = [[lambda I, 0], [w^T, k]]`` (:func:`canonical_stabiliser`), 4-dimensional up to scale (= 15 - 11: PGL(4)
  has dimension 15 and the orbit of a camera in P^11 is open).  So the matrices with ``[I | 0] H^{-1} = [I | 0]``
  are ``H = [[I, 0], [v^T, k]]``, k != 0: the plane at infinity (v, 3 parameters) *and* the scaling k about the
  first centre (:func:`stabilises_canonical_camera`).
* In the report's bundle adjustment (§2:1.5: unknowns the inhomogeneous 3D points and all 12 entries of every
  ``P_i``, i > 0; residuals the image coordinates), the Jacobian (:func:`ba_jacobian`) has a null space spanned
  by the 4 gauge directions of that stabiliser plus one scale direction per free camera
  (:func:`gauge_directions`), so its nullity is ``4 + (m - 1)`` for m cameras in general position.
* Fixing the plane at infinity as well leaves ``diag(1, 1, 1, k)`` (:func:`plane_fixing_stabiliser`): one
  degree of freedom, which fixes every point at infinity, so "specifying three points to lie on the plane at
  infinity" does not constrain the solution completely.
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..errors import InputError, ShapeError
from ..geometry import as_camera
from ..numbers import Matrix, Vector, as_vector

__all__ = ["canonical_stabiliser", "stabilises_canonical_camera", "plane_fixing_stabiliser", "ba_jacobian",
           "gauge_directions", "ba_nullity"]

_I0 = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])


def _unflatten(v, n: int = 4) -> Matrix:
    return Matrix([[v[n * i + j] for j in range(n)] for i in range(n)])


def canonical_stabiliser() -> list:
    """A basis of ``{G : [I | 0] G = lambda [I | 0] for some lambda}`` as 4x4 matrices: the null space of the
    12 x 17 linear system in ``(G, lambda)``, projected to G.  Its dimension (5) minus 1 is the number of
    projective degrees of freedom that fixing ``P_0 = [I | 0]`` leaves."""
    rows = []
    for r in range(3):
        for c in range(4):
            row = [fmpq(0)] * 17
            for a in range(4):
                row[4 * a + c] += _I0[r, a]             # ([I | 0] G)[r, c]
            row[16] = -_I0[r, c]                        # - lambda [I | 0][r, c]
            rows.append(row)
    return [_unflatten(list(b)[:16]) for b in Matrix(rows).nullspace()]


def stabilises_canonical_camera(H) -> bool:
    """``[I | 0] H^{-1} = [I | 0]`` exactly (H non-singular)."""
    H = Matrix(H) if not isinstance(H, Matrix) else H
    if H.shape != (4, 4) or H.det() == 0:
        raise ShapeError("H must be a non-singular 4x4 matrix")
    return _I0 @ H.inverse() == _I0


def plane_fixing_stabiliser() -> list:
    """A basis of ``{G : [I | 0] G = lambda [I | 0], G^T e_4 = mu e_4}`` (G keeps [I | 0] and the plane at
    infinity): ``diag(lambda, lambda, lambda, k)``, 2-dimensional, 1 up to scale."""
    rows = []
    for r in range(3):
        for c in range(4):
            row = [fmpq(0)] * 18
            row[4 * r + c] = fmpq(1)
            row[16] = -_I0[r, c]
            rows.append(row)
    for c in range(3):  # (G^T e_4)_c = G[3, c] = 0 (the plane t = 0 maps to itself, G^T e_4 = mu e_4)
        row = [fmpq(0)] * 18
        row[12 + c] = fmpq(1)
        rows.append(row)
    row = [fmpq(0)] * 18
    row[15], row[17] = fmpq(1), fmpq(-1)
    rows.append(row)
    return [_unflatten(list(b)[:16]) for b in Matrix(rows).nullspace()]


def _inhomogeneous(points) -> list:
    out = []
    for x in points:
        x = as_vector(x)
        if len(x) == 4:
            if x[3] == 0:
                raise InputError("§2:1.5 parametrises the points by their 3D coordinates: a point at infinity has "
                                 "none")
            x = x[0:3] / x[3]
        if len(x) != 3:
            raise ShapeError("a 3D point has 3 coordinates (or 4 homogeneous ones)")
        out.append(x)
    return out


def _cameras(cameras) -> list:
    cams = [as_camera(P).matrix for P in cameras]
    if not cams or cams[0] != _I0:
        raise InputError("§2:1.5 fixes the first camera to P_0 = [I | 0]")
    return cams


def ba_jacobian(cameras, points) -> Matrix:
    """The exact Jacobian of §2:1.5's map (points x_j in R^3, entries of P_i for i >= 1) -> image coordinates
    ``((P_i x^_j)_1 / (P_i x^_j)_3, (P_i x^_j)_2 / (P_i x^_j)_3)`` for every camera i (P_0 = [I | 0] included,
    fixed) and point j.  Rows: (i, j, coordinate) in that order; columns: the 3 N point coordinates, then the 12
    entries of each P_i (i >= 1, row-major).  Quotient rule ``d(y_k / w) = (dy_k w - y_k dw) / w^2``."""
    cams, pts = _cameras(cameras), _inhomogeneous(points)
    m, n = len(cams), len(pts)
    ncols = 3 * n + 12 * (m - 1)
    ent = []
    for i, P in enumerate(cams):
        for j, x in enumerate(pts):
            xh = Vector(list(x) + [1])
            y = P @ xh
            w = y[2]
            if w == 0:
                raise InputError(f"point {j} projects to the line at infinity of image {i} (w = 0)")
            for k in range(2):
                row = [fmpq(0)] * ncols
                for l in range(3):  # d/dx_l: dy = P[:, l]
                    row[3 * j + l] = (P[k, l] * w - y[k] * P[2, l]) / (w * w)
                if i > 0:
                    base = 3 * n + 12 * (i - 1)
                    for l in range(4):  # d/dP[k, l] = x^_l / w ; d/dP[2, l] = -y_k x^_l / w^2
                        row[base + 4 * k + l] += xh[l] / w
                        row[base + 8 + l] += -y[k] * xh[l] / (w * w)
                ent.extend(row)
    return Matrix._wrap(fmpq_mat(2 * m * n, ncols, ent))


def gauge_directions(cameras, points) -> list:
    """The tangent vectors (in :func:`ba_jacobian`'s column order) of the 4 gauge motions ``H = I + eps E``,
    ``E = [[0, 0], [w^T, kappa]]`` (w = e_1, e_2, e_3, then kappa = 1; points ``x -> -(w.x + kappa) x``, cameras
    ``P_i -> -P_i E``), followed by one scale direction ``P_i -> P_i`` per free camera."""
    cams, pts = _cameras(cameras), _inhomogeneous(points)
    m, n = len(cams), len(pts)
    out = []
    for e in ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]):
        w, kappa = Vector(e[:3]), fmpq(e[3])
        Em = Matrix([[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], e])
        vec = []
        for x in pts:
            vec += list(x * (-(w.dot(x) + kappa)))
        for P in cams[1:]:
            vec += list((-(P @ Em)).entries())
        out.append(Vector(vec))
    for i in range(1, m):
        vec = [fmpq(0)] * (3 * n + 12 * (m - 1))
        base = 3 * n + 12 * (i - 1)
        for idx, x in enumerate(cams[i].entries()):
            vec[base + idx] = x
        out.append(Vector(vec))
    return out


def ba_nullity(cameras, points) -> dict:
    """Nullity of :func:`ba_jacobian` with the certificate that the gauge directions span its null space:
    ``J g = 0`` for each, their rank, and the nullity; the projective freedom is the nullity minus the camera
    scales (m - 1)."""
    J = ba_jacobian(cameras, points)
    gs = gauge_directions(cameras, points)
    annihilated = all((J @ g).is_zero() for g in gs)
    rank_g = Matrix.from_rows(gs).rank()
    nullity = J.ncols - J.rank()
    m = len(cameras)
    return {"unknowns": J.ncols, "residuals": J.nrows, "nullity": nullity, "camera_scales": m - 1,
            "projective_freedom": nullity - (m - 1), "gauge_annihilated": annihilated, "gauge_rank": rank_g,
            "gauge_spans_null_space": annihilated and rank_g == nullity}
