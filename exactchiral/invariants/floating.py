"""Float mirror of the invariants layer (same names, numpy float64 in and out), for comparison with the exact
answers and for the benchmark's error study near degenerate configurations.

* :func:`frame_coordinates` — (n+2, n+1) array of points -> the last point's frame coordinates, scaled so that
  the first coordinate of magnitude above ``1e-12`` times the largest is 1 (the exact rule is "first nonzero");
* :func:`pencil_cross_ratios` — the 15 pencil cross ratios (``inf`` / ``nan`` where the exact ones are None);
* :func:`invariant_vector` — (3.7) for lines given as a (4, 2, 4) array; :func:`unit` scales to length 1 as in
  §3:4.1; :func:`distance_317` is the metric (3.17);
* :func:`transversal_invariants` — the two roots of ``I_2 z^2 - (I_1 + I_2 - I_3) z + I_1`` (complex allowed);
* :func:`reconstruct` — P = [I | 0], P' = [[e']_x F | e'] and SVD triangulation (float, least-squares).
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

__all__ = ["frame_coordinates", "pencil_cross_ratios", "invariant_vector", "unit", "distance_317",
           "transversal_invariants", "reconstruct", "line_brackets"]


def _first_significant(v: np.ndarray) -> float:
    m = np.max(np.abs(v))
    k = int(np.argmax(np.abs(v) > 1e-12 * m))
    return v[k]


def frame_coordinates(points) -> np.ndarray:
    X = np.asarray(points, dtype=float)
    n1 = X.shape[1]
    B = X[:n1].T
    lam = np.linalg.solve(B, X[n1])
    y = np.linalg.solve(B * lam, X[n1 + 1])
    return y / _first_significant(y)


_QUADS = list(combinations(range(6), 4))
_QIDX = {q: n for n, q in enumerate(_QUADS)}


def _sign(idx) -> int:
    s = 1
    for a in range(len(idx)):
        for b in range(a + 1, len(idx)):
            if idx[a] > idx[b]:
                s = -s
    return s


def _plan() -> list:
    out = []
    for i, j in combinations(range(6), 2):
        k = [m for m in range(6) if m not in (i, j)]
        quad = [(i, j, k[0], k[1]), (i, j, k[2], k[3]), (i, j, k[0], k[2]), (i, j, k[1], k[3])]
        key = f"{i + 1}{j + 1}|" + "".join(str(m + 1) for m in k)
        out.append((key, [(_QIDX[tuple(sorted(q))], _sign(q)) for q in quad]))
    return out


_PLAN = _plan()


def pencil_cross_ratios(points) -> dict:
    """The 15 brackets once (one batched determinant call), then the 15 cross ratios."""
    X = np.asarray(points, dtype=float)
    dets = np.linalg.det(X[np.array(_QUADS)])
    out = {}
    with np.errstate(divide="ignore", invalid="ignore"):
        for key, quad in _PLAN:
            b12, b34, b13, b24 = (dets[n] * s for n, s in quad)
            out[key] = np.float64(b12 * b34) / np.float64(b13 * b24)
    return out


_PAIRS = list(combinations(range(4), 2))


def line_brackets(lines) -> dict:
    L = np.asarray(lines, dtype=float)
    M = np.array([[L[i, 0], L[i, 1], L[j, 0], L[j, 1]] for i, j in _PAIRS])
    return dict(zip(_PAIRS, np.linalg.det(M)))


def invariant_vector(lines) -> np.ndarray:
    t = line_brackets(lines)
    return np.array([t[0, 1] * t[2, 3], t[0, 2] * t[1, 3], t[0, 3] * t[1, 2]])


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def distance_317(v1, v2) -> float:
    """(3.17): (1 - |v1 . v2| / (|v1| |v2|))^(1/2) (clipped at 0 against rounding)."""
    v1, v2 = np.asarray(v1, dtype=float), np.asarray(v2, dtype=float)
    c = abs(float(v1 @ v2)) / (np.linalg.norm(v1) * np.linalg.norm(v2))
    return float(np.sqrt(max(0.0, 1.0 - c)))


def transversal_invariants(I) -> np.ndarray:
    I1, I2, I3 = np.asarray(I, dtype=float)
    return np.roots([I2, -(I1 + I2 - I3), I1])


def _skew(u) -> np.ndarray:
    a, b, c = u
    return np.array([[0.0, -c, b], [c, 0.0, -a], [-b, a, 0.0]])


def reconstruct(F, us, vs) -> tuple:
    """(P, P', points): the canonical float realization and SVD triangulation."""
    F = np.asarray(F, dtype=float)
    e2 = np.linalg.svd(F.T)[2][-1]
    P = np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = np.hstack([_skew(e2) @ F, e2[:, None]])
    pts = []
    for u, v in zip(np.asarray(us, dtype=float), np.asarray(vs, dtype=float)):
        A = np.vstack([_skew(u) @ P, _skew(v) @ P2])
        pts.append(np.linalg.svd(A)[2][-1])
    return P, P2, np.array(pts)
