"""A synthetic version of seed 002 §3:4 (float, numpy): two block houses seen in three views, invariants of six
points and of four lines computed from images 1-2 and from images 2-3 with estimated fundamental matrices, and
their distance tables (3.17), as in tables (3.18) and (3.19).

The report's images are not available, so the scene is built to its description (what we chose):

* **scene** — two houses (a box with a gable roof, 4 x 3 x 2 units plus a ridge 1 unit higher, and a smaller box
  house beside it), of whose vertices 13 are "selected" (:data:`VERTICES`) and 15 edges (:data:`EDGES`);
* **views** — three cameras 12-16 units away looking at the houses from the front-left, front and front-right,
  focal length 800 px, principal point (256, 256);
* **measurements** — every image vertex gets independent Gaussian noise of ``sigma`` px (default 0.5, a corner
  detector); every edge's image line is fitted (total least squares) to edge pixels sampled every pixel along the
  true image segment, each with its own Gaussian noise of ``sigma_edge`` px (default 0.2, a subpixel edge
  detector; the seed: edges were found separately by the segmentation, not joined through the vertices);
* **F** — normalised 8-point estimate from the 13 noisy vertex matches (Hartley normalisation, least singular
  vector of the design matrix, rank 2 enforced by SVD) for views 1-2 and 2-3;
* **invariants** — six points: the float reconstruction from F (P = [I | 0], P' = [[e']_x F | e'], SVD
  triangulation) and the sixth point's frame coordinates; four lines: (3.7) in image coordinates (Carlsson's
  formula with (3.14)); both compared with (3.17).  The vertex and edge sets are :data:`SIX_POINT_SETS` and
  :data:`FOUR_LINE_SETS`; line set 4 contains three coplanar edges (B, D, E in the seed; here three edges of
  the big house's front face), which makes I = (0, 0, 0) in exact arithmetic.
"""

from __future__ import annotations

import numpy as np

from .floating import distance_317, frame_coordinates, reconstruct, unit

__all__ = ["VERTICES", "EDGES", "SIX_POINT_SETS", "FOUR_LINE_SETS", "COPLANAR_LINE_SET", "cameras", "trial",
           "estimate_F", "tables"]

#: 13 selected vertices (x, y, z): the big house (box 0..4 x 0..3 x 0..2, ridge at z = 3 along y = 1.5) and the
#: small house (box 5..7 x 0..2 x 0..1.5)
VERTICES = np.array([
    [0, 0, 0], [4, 0, 0], [4, 3, 0], [0, 0, 2], [4, 0, 2], [4, 3, 2], [0, 3, 2],   # 1-7 big house
    [0, 1.5, 3], [4, 1.5, 3],                                                       # 8-9 its ridge
    [5, 0, 0], [7, 0, 0], [5, 0, 1.5], [7, 2, 1.5],                                 # 10-13 small house
], dtype=float)

#: 15 edges A..O as pairs of 0-based vertex indices
EDGES = {"A": (0, 1), "B": (0, 3), "C": (1, 4), "D": (3, 4), "E": (1, 2), "F": (2, 5), "G": (4, 5),
         "H": (3, 7), "I": (4, 8), "J": (7, 8), "K": (6, 7), "L": (9, 10), "M": (9, 11), "N": (11, 12),
         "O": (5, 8)}

#: six sets of six vertices (1-based, as the seed's S_1..S_6), each in general position (drawn once at random
#: from the 405 such subsets of the 13 vertices: most subsets of a house's corners have four coplanar points)
SIX_POINT_SETS = ((1, 7, 8, 9, 12, 13), (3, 6, 8, 11, 12, 13), (3, 5, 6, 8, 11, 13), (1, 3, 6, 9, 11, 13),
                  (2, 5, 7, 9, 10, 13), (3, 7, 9, 10, 11, 12))

#: six sets of four edges: five of pairwise skew edges (16 such sets exist) and set 4 (index 3) with three
#: coplanar edges B, C, D of the front face y = 0 (B and C are parallel: they meet at infinity) and N
FOUR_LINE_SETS = (("I", "K", "L", "N"), ("F", "H", "L", "N"), ("D", "F", "K", "N"), ("B", "C", "D", "N"),
                  ("G", "K", "L", "N"), ("A", "F", "H", "N"))
COPLANAR_LINE_SET = 3


def _look_at(centre, target, f=800.0, pp=(256.0, 256.0)) -> np.ndarray:
    """P = K R [I | -c] looking from ``centre`` at ``target`` (z up)."""
    c, t = np.asarray(centre, float), np.asarray(target, float)
    z = t - c
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.vstack([x, y, z])
    K = np.array([[f, 0, pp[0]], [0, f, pp[1]], [0, 0, 1.0]])
    return K @ R @ np.hstack([np.eye(3), -c[:, None]])


def cameras() -> list:
    target = (3.5, 1.5, 1.2)
    return [_look_at((-6.0, -11.0, 5.0), target), _look_at((3.5, -14.0, 4.0), target),
            _look_at((13.0, -10.0, 5.5), target)]


def _normaliser(u: np.ndarray) -> np.ndarray:
    x = u[:, :2] / u[:, 2:]
    m = x.mean(axis=0)
    s = np.sqrt(2) / np.mean(np.linalg.norm(x - m, axis=1))
    return np.array([[s, 0, -s * m[0]], [0, s, -s * m[1]], [0, 0, 1.0]])


def estimate_F(u1: np.ndarray, u2: np.ndarray) -> np.ndarray:
    """Normalised 8-point F with u2^T F u1 = 0 (rank 2 by SVD)."""
    from ..floating.tensors import estimate_fundamental

    T1, T2 = _normaliser(u1), _normaliser(u2)
    a, b = (T1 @ u1.T).T, (T2 @ u2.T).T
    Fn, _ = estimate_fundamental(list(zip(a, b)))
    U, s, Vt = np.linalg.svd(Fn)
    Fn = U @ np.diag([s[0], s[1], 0.0]) @ Vt
    return T2.T @ Fn @ T1


def _project(P, X) -> np.ndarray:
    Xh = np.hstack([X, np.ones((len(X), 1))])
    u = (P @ Xh.T).T
    return u / u[:, 2:]


def _noisy(u, sigma, rng) -> np.ndarray:
    out = u.copy()
    out[:, :2] += rng.normal(0.0, sigma, size=(len(u), 2))
    return out


def _fitted_line(p, q, sigma, rng) -> np.ndarray:
    """The total-least-squares line through edge pixels sampled every pixel from p to q, each displaced by
    Gaussian noise (sigma px per coordinate)."""
    n = max(2, int(np.linalg.norm(q[:2] - p[:2])))
    t = np.linspace(0.0, 1.0, n)[:, None]
    pts = p[:2] * (1 - t) + q[:2] * t + rng.normal(0.0, sigma, size=(n, 2))
    m = pts.mean(axis=0)
    d = pts - m
    normal = np.linalg.eigh(d.T @ d)[1][:, 0]  # the direction of least scatter
    return np.array([normal[0], normal[1], -normal @ m])


def trial(rng, sigma: float = 0.5, sigma_edge: float = 0.2) -> dict:
    """One synthetic experiment: noisy vertices (``sigma`` px) and edge lines (fitted to edge pixels with
    ``sigma_edge`` px of noise each) in the three views, F_12 and F_23."""
    cams = cameras()
    clean = [_project(P, VERTICES) for P in cams]
    verts = [_noisy(u, sigma, rng) for u in clean]
    lines = [{name: _fitted_line(u[i], u[j], sigma_edge, rng) for name, (i, j) in EDGES.items()} for u in clean]
    return {"vertices": verts, "lines": lines, "F12": estimate_F(verts[0], verts[1]),
            "F23": estimate_F(verts[1], verts[2])}


def _six_point_invariant(F, u1, u2, idx) -> np.ndarray:
    _, _, X = reconstruct(F, u1[list(idx)], u2[list(idx)])
    return unit(frame_coordinates(X))


def _line_invariant(F, l1: dict, l2: dict, names) -> np.ndarray:
    c = {}
    for i in range(4):
        for j in range(i + 1, 4):
            u, up = np.cross(l1[names[i]], l1[names[j]]), np.cross(l2[names[i]], l2[names[j]])
            c[i, j] = float(up @ F @ u)
    I = np.array([c[0, 1] * c[2, 3], c[0, 2] * c[1, 3], c[0, 3] * c[1, 2]])
    n = np.linalg.norm(I)
    return I / n if n > 0 else I


def tables(t: dict) -> tuple:
    """(T6, T4): entry (i, j) = d(invariant of set i from images 1-2, invariant of set j from images 2-3)."""
    v, L = t["vertices"], t["lines"]
    six12 = [_six_point_invariant(t["F12"], v[0], v[1], [k - 1 for k in S]) for S in SIX_POINT_SETS]
    six23 = [_six_point_invariant(t["F23"], v[1], v[2], [k - 1 for k in S]) for S in SIX_POINT_SETS]
    four12 = [_line_invariant(t["F12"], L[0], L[1], S) for S in FOUR_LINE_SETS]
    four23 = [_line_invariant(t["F23"], L[1], L[2], S) for S in FOUR_LINE_SETS]
    T6 = np.array([[distance_317(a, b) for b in six23] for a in six12])
    T4 = np.array([[distance_317(a, b) for b in four23] for a in four12])
    return T6, T4
