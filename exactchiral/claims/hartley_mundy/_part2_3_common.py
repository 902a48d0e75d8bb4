"""Helpers shared by the seed 002 §2:3 claim modules (``part2_3``, ``part2_3_4``): sources, float conversion, the
correspondence and scene generators."""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...estimation import eight_point as e8
from ...estimation.linear_fundamental import solve_linear
from ...numbers import Matrix, Vector, identity, projectively_equal
from ...tensors import fundamental_matrix
from ...tensors.instances import draw_int, generic_cameras, images, world_point
from ..base import Erratum, FloatOutcome, Outcome, Source, checks

S31, S32, S33, S34, S35, S36 = "§2:3.1", "§2:3.2", "§2:3.3", "§2:3.4", "§2:3.5", "§2:3.6"



def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _fl(M):
    import numpy as np

    return np.array(M.to_numpy(), dtype=float)


# ---------------------------------------------------------------------------------------------------------------
# instances
# ---------------------------------------------------------------------------------------------------------------

def _ivec(src, n: int, h: int = 9, nonzero=True) -> Vector:
    while True:
        v = Vector([draw_int(src, -h, h) for _ in range(n)])
        if not (nonzero and v.is_zero()):
            return v


def _pixel(src, lo: int = 1, hi: int = 200) -> Vector:
    return Vector([draw_int(src, lo, hi), draw_int(src, lo, hi), 1])


def _matches(src, cams, n: int, kind: str) -> list:
    """n exact matches of a two-camera scene: ``generic`` world points, ``coplanar`` (all on the plane z = 0), or
    ``noisy`` (generic, each image point moved by a small rational amount)."""
    out = []
    for _ in range(n):
        X = world_point(src, cams)
        if kind == "coplanar":
            X = Vector([X[0], X[1], 0, X[3] if X[3] != 0 else 1])
            if any(u.is_zero() for u in (cams[0].matrix @ X, cams[1].matrix @ X)):
                continue
        u1, u2 = images(cams, X)
        if kind == "noisy":
            u2 = u2 + Vector([fmpq(draw_int(src, -3, 3), 97), fmpq(draw_int(src, -3, 3), 89), 0])
        out.append((u1, u2))
    return out


def gen_scene(src) -> dict:
    """Two generic integer cameras and N in 8..14 matches of a kind (generic, coplanar, noisy)."""
    cams = generic_cameras(src, 2, height=6)
    kind = src.choice(("generic", "generic", "coplanar", "noisy"))
    n = draw_int(src, 8, 14)
    return {"cameras": cams, "kind": kind, "pairs": _matches(src, cams, n, kind)}


def gen_identity(src) -> dict:
    return {"u": _ivec(src, 3), "u2": _ivec(src, 3), "F": Matrix([list(_ivec(src, 3, nonzero=False))
                                                               for _ in range(3)])}


def gen_transform(src) -> dict:
    """An identity instance plus two invertible transformations T, T' (affine or projective)."""
    inst = gen_identity(src)
    for key in ("T", "T2"):
        M = gen.invertible_matrix(src, 3, height=6)
        if src.boolean():  # affine: last row (0, 0, 1)
            rows = M.rows()
            rows[2] = Vector([0, 0, 1])
            M = Matrix.from_rows(rows)
            if M.det() == 0:
                M = identity(3)
        inst[key] = M
    return inst


def _unit_point(src) -> Vector:
    """A point with coordinates of order 1 (tenths in [-2, 2]), like normalised image coordinates."""
    return Vector([fmpq(draw_int(src, -20, 20), 10), fmpq(draw_int(src, -20, 20), 10), 1])


def gen_noisy_scaled(src) -> dict:
    """Inconsistent matches (rank-9 A) with coordinates of order 1 and T = diag(s, s, 1), T' = diag(s', s', 1)."""
    n = draw_int(src, 9, 14)
    pairs = [(_unit_point(src), _unit_point(src)) for _ in range(n)]
    s, s2 = draw_int(src, 2, 12), draw_int(src, 2, 12)
    return {"pairs": pairs, "T": Matrix([[s, 0, 0], [0, s, 0], [0, 0, 1]]),
            "T2": Matrix([[s2, 0, 0], [0, s2, 0], [0, 0, 1]])}


