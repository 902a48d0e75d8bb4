"""Shared generators for the seed 001 (Triggs) claim modules (registers no claim).

Rigs reach every case the statements admit: generic cameras, cameras with some vanishing 4x4 minors, collinear
centres, two cameras with a common centre (joint rank still 4 through a third camera), all centres equal (joint
rank 3), and cameras rescaled by rationals of either sign.
"""

from __future__ import annotations

from math import gcd

from flint import fmpq

from ...geometry import Camera
from ...numbers import Matrix, Vector
from ...tensors.instances import draw_int, generic_cameras, integer_camera

RIG_KINDS = ("generic", "any", "collinear", "shared-centre", "scaled", "sparse")

#: the catalogue's golden rig X1 (cameras 1-3), and two more cameras for Table 2's four- and five-image rows
GOLDEN = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3]],
          [[0, 1, 0, 1], [0, 0, 1, -1], [1, 0, 0, 2]]]
GOLDEN5 = GOLDEN + [[[1, 1, 0, 0], [0, 1, 1, 1], [1, 0, 1, -2]], [[2, 0, 1, 0], [0, 1, 0, -1], [1, 1, 1, 1]]]


def _src(section: str, number: str):
    from ..base import Source

    return Source("001", section, number)


def nonzero_int(src, h=9) -> int:
    while True:
        v = draw_int(src, -h, h)
        if v:
            return v


def rational(src, h=7) -> fmpq:
    return fmpq(nonzero_int(src, h), draw_int(src, 1, h))


def vec(src, n=3, h=9, nonzero_entries=False) -> Vector:
    while True:
        v = Vector([draw_int(src, -h, h) for _ in range(n)])
        if not v.is_zero() and (not nonzero_entries or all(x != 0 for x in v)):
            return v


def invertible(src, n=3, h=5) -> Matrix:
    while True:
        M = Matrix([[draw_int(src, -h, h) for _ in range(n)] for _ in range(n)])
        if M.det() != 0:
            return M


def camera_with_centre(src, c: Vector) -> Camera:
    """A random rank-3 camera whose kernel is the (homogeneous) point c."""
    basis = Matrix([list(c)]).nullspace()  # three covectors vanishing at c
    while True:
        K = invertible(src)
        M = K @ Matrix.from_rows(basis)
        d = 1
        for x in M.entries():
            d = d * int(x.q) // gcd(d, int(x.q))
        return Camera(M * d)


def distinct_centres(inst) -> bool:
    """The hypothesis "at least two centres are distinct": the joint projection P^alpha has rank 4 (§4)."""
    from ...tensors.joint_image import JointImage

    return JointImage(inst["cameras"]).rank() == 4


def rig(src, m: int, kind: str | None = None) -> dict:
    """m cameras of the given kind (random kind if None)."""
    kind = kind or RIG_KINDS[draw_int(src, 0, len(RIG_KINDS) - 1)]
    if kind == "generic":
        cams = generic_cameras(src, m)
    elif kind == "any":
        cams = [integer_camera(src, 3) for _ in range(m)]
    elif kind == "sparse":
        cams = [integer_camera(src, 1) for _ in range(m)]
    elif kind == "collinear":
        c0, d = vec(src, 4, 5), vec(src, 4, 5)
        while Matrix.from_rows([c0, d]).rank() < 2:
            d = vec(src, 4, 5)
        cams = [camera_with_centre(src, c0 + d * k) for k in range(m)]
    elif kind == "shared-centre":
        cams = generic_cameras(src, m)
        cams[1] = Camera(invertible(src) @ cams[0].matrix)
    elif kind == "same-centre":
        c = vec(src, 4, 5)
        cams = [camera_with_centre(src, c) for _ in range(m)]
    elif kind == "scaled":
        cams = [Camera(P.matrix * rational(src)) for P in generic_cameras(src, m)]
    else:
        raise ValueError(kind)
    return {"cameras": cams, "kind": kind}


def world_point(src, cams, h=9) -> Vector:
    """A random world point that is no centre (images nonzero)."""
    while True:
        X = vec(src, 4, h)
        if all(not (P.matrix @ X).is_zero() for P in cams):
            return X


def scaled_images(src, cams, X) -> tuple:
    """Images x_i = P_i X / s_i with random nonzero rational scales s_i; then lambda_i = s_i (lambda_i x_i = P_i X)."""
    s = [rational(src) for _ in cams]
    xs = [(P.matrix @ X) / si for P, si in zip(cams, s)]
    return xs, s
