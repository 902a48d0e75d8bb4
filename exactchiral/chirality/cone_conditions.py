"""The cone forms of the chirality question (seed 000 Theorem 7, Definition 7, Theorem 8, Hartley's Def. 21.3).

For a signed reconstruction, K_Q = cone(q_1..q_n), K_{sigma C} = cone(sigma_1 c_1, ..., sigma_m c_m).  Seed 000
writes "int" for the relative interior (§2) but Theorem 7 says "the interior of the dual cone"; the two differ
exactly when K_{sigma C} is not pointed (then int K* = {} while relint K* is not), which happens for collinear
centres with mixed signs (a centre between two others with the opposite sign).  Each function takes
``reading`` in {"interior", "relative-interior", "strict"} and decides the condition exactly with a witness h:

* interior: y in int K* iff K is pointed and y^T u > 0 for every generator (all nonzero here);
* relative-interior: y^T u = 0 for the generators u in the lineality space L of K, y^T u > 0 for the others;
* strict: y^T u > 0 for every generator (equals the interior here, since centres are nonzero).
"""

from __future__ import annotations

from ..cones import feasible
from ..cones.cone import Cone
from ..numbers import Vector
from .reconstruction import Reconstruction

__all__ = ["READINGS", "dual_interior_rows", "theorem_7_condition", "theorem_8_condition",
           "quasi_affine_def_21_3", "convex_hull_meets_plane"]

READINGS = ("interior", "relative-interior", "strict")


def dual_interior_rows(generators: list, reading: str):
    """(strict_rows, equal_rows) describing int K*, relint K* or the strict set of K = cone(generators), or None
    when the set is empty under the reading (interior of the dual of a non-pointed cone)."""
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}")
    gens = [list(g) for g in generators]
    if reading == "strict":
        return gens, []
    K = Cone(gens, ambient=4)
    if reading == "interior":
        return (gens, []) if K.is_pointed else None
    I = set(K._lineality_indices())
    return [g for i, g in enumerate(gens) if i not in I], [g for i, g in enumerate(gens) if i in I]


def _nonzero_point(strict, equal, nonstrict):
    """A nonzero y with y^T s > 0 (s in strict), y^T e = 0, y^T b >= 0, or None."""
    if strict:
        r = feasible(strict=strict, nonstrict=nonstrict or None, equal=equal or None, n=4)
        return r.witness if r.feasible else None
    for k in range(4):  # no strict rows: look for y != 0 through +-e_k > 0
        for s in (1, -1):
            e = [0] * 4
            e[k] = s
            r = feasible(strict=[e], nonstrict=nonstrict or None, equal=equal or None, n=4)
            if r.feasible:
                return r.witness
    return None


def theorem_7_condition(rec: Reconstruction, reading: str = "interior") -> dict:
    """(19): K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) != {0}, under the given reading of "int".
    Returns {"holds", "h", "which"} with h in K_Q^* and in the chosen interior of K*_{±sigma C}."""
    sig = rec.signs()
    sc = [c * s for c, s in zip(rec.cameras.centers, sig)]
    Q = [list(q) for q in rec.points]
    for which, gens in (("+sigma C", sc), ("-sigma C", [-c for c in sc])):
        rows = dual_interior_rows(gens, reading)
        if rows is None:
            continue
        h = _nonzero_point(rows[0], rows[1], Q)
        if h is not None:
            return {"holds": True, "h": h, "which": which}
    return {"holds": False, "h": None, "which": None}


def theorem_8_condition(rec: Reconstruction, reading: str = "relative-interior") -> dict:
    """Theorem 8 / Definition 7: some H (last row h != 0) is quasi-affine w.r.t. Q (h in K_Q^* ∪ K_{-Q}^*) and
    strictly quasi-affine w.r.t. sigma C (h in int K*_{sigma C} ∪ int K*_{-sigma C}), "int" per ``reading``."""
    sig = rec.signs()
    sc = [c * s for c, s in zip(rec.cameras.centers, sig)]
    for qs in (1, -1):
        Q = [list(q * qs) for q in rec.points]
        for which, gens in (("+sigma C", sc), ("-sigma C", [-c for c in sc])):
            rows = dual_interior_rows(gens, reading)
            if rows is None:
                continue
            h = _nonzero_point(rows[0], rows[1], Q)
            if h is not None:
                return {"holds": True, "h": h, "which": which, "Q_sign": qs}
    return {"holds": False, "h": None}


def convex_hull_meets_plane(X: list, h) -> bool:
    """Some point of conv(X) (X: finite points, last coordinate 1) lies on the plane h^T x = 0 (sent to infinity
    by any H with last row h): an exact LP in the convex weights."""
    h = Vector(h)
    vals = [h.dot(x) for x in X]
    n = len(X)
    r = feasible(nonstrict=[[int(i == j) for j in range(n)] for i in range(n)],
                 equal=[[1] * n, vals], equal_rhs=[1, 0], n=n)
    return r.feasible


def quasi_affine_def_21_3(X: list, h) -> dict:
    """Hartley's Definition 21.3 as seed 000 restates it: H is quasi-affine w.r.t. X iff no point of conv(X) is
    sent to infinity, and the seed's equivalent: h in int K*_X or int K*_{-X}.  Both sides decided."""
    h = Vector(h)
    hull = not convex_hull_meets_plane(X, h)
    K = Cone([list(x) for x in X], ambient=4)
    Km = Cone([list(-x) for x in X], ambient=4)
    cone_side = bool(K.dual_interior_contains(h)) or bool(Km.dual_interior_contains(h))
    return {"hull_avoids_plane": hull, "h_in_int_dual": cone_side}
