"""Helpers shared by the seed 002 §2:2 claim modules (``part2_2``, ``part2_2_2``): sources, projective
comparison, the errata witnesses' camera, the camera-pair and reconstruction generators, F and the epipoles of a
pair."""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ... import generate as gen
from ...chirality import realizations as rz
from ...errors import PointError
from ...estimation import fundamental_theory as ft
from ...estimation import gauge
from ...estimation import oriented_epipolar as oe
from ...floating import fundamental_theory as ffl
from ...floating import geometry as fgeo
from ...floating import tensors as ftens
from ...geometry import Camera
from ...numbers import Matrix, Vector, hstack, identity, projectively_equal, sign
from ...tensors import fundamental_matrix, skew
from ...tensors.estimation import EstimationError, estimate_fundamental
from ...tensors.reconstruction_equations import basic_reconstruction_matrix
from ..base import Source
from . import _cameras as cams


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def proportional(A, B) -> bool:
    """Projective equality of two matrices (nonzero, one a nonzero multiple of the other)."""
    return projectively_equal(Vector(A.entries()), Vector(B.entries()))


def _ratio(A, B):
    """lambda with A = lambda B (B nonzero, proportional)."""
    a, b = A.entries(), B.entries()
    k = next(i for i, x in enumerate(b) if x != 0)
    return a[k] / b[k]


#: the second camera of the errata witnesses (with P = [I | 0]; det M = 5, centre (-9, -3, 13, 5))
WITNESS_CAMERA = [[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]]


def _witness_pair(**extra) -> dict:
    return {"P": Camera(ft.I0), "Q": Camera(WITNESS_CAMERA), "X": Vector([1, 2, 3, 5]), "point_kind": "finite",
            "coincident": False, **extra}


def _distinct_centres(inst) -> bool:
    return Matrix.from_rows([inst["P"].cramer_center, inst["Q"].cramer_center]).rank() == 2


def _image(P, X):
    return P.matrix @ X


def _pair_with_point(src, finite=False, coincident_every=0, kinds=None) -> dict:
    coincident = coincident_every and src.integer(0, coincident_every - 1) == 0
    P, Q = cams.camera_pair(src, finite=finite, coincident=coincident)
    if coincident:
        X, kind = cams.point(src, P, Q, src.choice(("finite", "infinity", "behind")))
    else:
        X, kind = cams.point(src, P, Q, src.choice(kinds) if kinds else None)
    return {"P": P, "Q": Q, "X": X, "point_kind": kind, "coincident": bool(coincident)}


def gen_finite_pair(src) -> dict:
    """Two finite cameras (det M of either sign, coincident centres in one draw of six) and a point of any kind."""
    return _pair_with_point(src, finite=True, coincident_every=6)


def gen_general_pair(src) -> dict:
    """Two cameras, finite or at infinity (det M of either sign), coincident centres in one draw of six, and a
    point of any kind."""
    return _pair_with_point(src, coincident_every=6)


# =================================================================================================================
# §2:1.5 and §2:2.2: the freedom left by P_0 = [I | 0]
# =================================================================================================================

def _reconstruction(src, m: int) -> dict:
    P0 = Camera(ft.I0)
    others = []
    while len(others) < m - 1:  # centres pairwise distinct (coincident centres leave depths undetermined)
        P = cams.camera(src)
        if all(Matrix.from_rows([P.cramer_center, A.cramer_center]).rank() == 2 for A in [P0] + others):
            others.append(P)
    pts = []
    while len(pts) < 8:
        x = gen.integer_vector(src, 3, 8, nonzero=False)
        xh = Vector(list(x) + [1])
        if all((P.matrix @ xh)[2] != 0 for P in [P0] + others):
            pts.append(x)
    return {"cameras": [P0] + others, "points": pts}


def gen_ba(src) -> dict:
    """P_0 = [I | 0], one to three more cameras (finite or at infinity), eight finite points imaged at finite
    points in every camera (so the image coordinates of §2:1.5 are defined)."""
    return _reconstruction(src, src.integer(2, 4))


def _F(P, Q) -> Matrix:
    """F of the pair: (2.13) for finite cameras, else Proposition 2.5 through the normal form."""
    return ft.fundamental_213(P, Q) if P.is_finite and Q.is_finite else ft.fundamental_from_cameras(P, Q)


def _epipoles(P, Q) -> tuple:
    """(p, p'): p = P c_{P'} (image 1), p' = P' c_P (image 2)."""
    return P.matrix @ Q.cramer_center, Q.matrix @ P.cramer_center



def gen_identity(src) -> dict:
    """M of rank 3, 2 or 1 and t."""
    rank = src.choice((3, 3, 2, 1))
    while True:
        A = Matrix([[src.integer(-5, 5) for _ in range(3)] for _ in range(rank)])
        B = Matrix([[src.integer(-3, 3) for _ in range(rank)] for _ in range(3)])
        M = B @ A
        if M.rank() == rank:
            return {"M": M, "t": gen.integer_vector(src, 3, 7)}

