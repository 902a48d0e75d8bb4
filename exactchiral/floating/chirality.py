"""Float mirror of seed 000's decision "can this signed reconstruction be made chiral?" (Theorem 6 of
:mod:`exactchiral.chirality.cheiral`), by a floating-point LP: what ordinary float code would have said.

For delta = +-1: maximise d subject to ``sigma_i c_i^T h >= d`` (c_i the normalised centres [-G^{-1} t; 1],
sigma_i the sign of ``n_i^T q_1``, n_i = det(G_i) A_i3^T) and ``delta q_k^T h >= d`` for every point, each row
scaled to unit norm, ``-1 <= h <= 1``, ``d <= 1`` (scipy ``linprog``, HiGHS); "possible" iff some optimum
d* > ``margin``.  scipy is optional (:func:`exactchiral.optional.require`).
"""

from __future__ import annotations

import numpy as np

from ..optional import require

__all__ = ["chiral_decision"]


def chiral_decision(cameras, points, margin: float = 1e-9) -> bool:
    """cameras: 3x4 arrays; points: homogeneous 4-vectors (float); module doc."""
    linprog = require("scipy.optimize").linprog
    cams = [np.asarray(M, dtype=float) for M in cameras]
    qs = [np.asarray(q, dtype=float) for q in points]
    cs = []
    for M in cams:
        c = np.linalg.solve(M[:, :3], -M[:, 3])
        cs.append(np.append(c, 1.0))
    sig = [np.sign(np.linalg.det(M[:, :3]) * M[2] @ qs[0]) for M in cams]
    for sgn in (1.0, -1.0):
        rows = [s * c for s, c in zip(sig, cs)] + [sgn * q for q in qs]
        rows = [r / np.linalg.norm(r) for r in rows]
        A_ub = np.array([np.append(-r, 1.0) for r in rows])  # -r.h + d <= 0
        res = linprog(c=[0, 0, 0, 0, -1.0], A_ub=A_ub, b_ub=np.zeros(len(rows)),
                      bounds=[(-1, 1)] * 4 + [(None, 1)], method="highs")
        if res.status == 0 and -res.fun > margin:
            return True
    return False
