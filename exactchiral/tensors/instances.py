"""Generic instances for the tensor claims and tests: integer cameras with every 4x4 minor of the stacked cameras
nonzero, world points and lines, and their exact images.

Generators take a *source* with ``integer(lo, hi)`` (inclusive): :class:`exactchiral.generate.RandomSource`, a
hypothesis source, or a plain :class:`random.Random` (its ``randint`` is used).  Rejected draws are retried a
bounded number of times, then :class:`GenerationFailed` (re-exported from ``exactchiral.generate`` when available
is not needed here; this module defines its own) is raised.
"""

from __future__ import annotations

from ..errors import PointError
from ..geometry import Camera
from ..numbers import Matrix, Vector
from .epsilon import is_generic

__all__ = ["InstanceGenerationFailed", "draw_int", "integer_camera", "generic_cameras", "world_point",
           "images", "line_images", "line_through", "RETRIES"]

RETRIES = 200


class InstanceGenerationFailed(Exception):
    """A generator could not satisfy its constraints within its retry budget."""


def draw_int(src, lo: int, hi: int) -> int:
    """An integer in [lo, hi] from ``src`` (``integer`` or ``randint``)."""
    f = getattr(src, "integer", None)
    return f(lo, hi) if f is not None else src.randint(lo, hi)


def _vec(src, n: int, height: int) -> Vector:
    return Vector([draw_int(src, -height, height) for _ in range(n)])


def integer_camera(src, height: int = 9) -> Camera:
    """A random 3x4 integer camera of rank 3 (entries in [-height, height])."""
    for _ in range(RETRIES):
        M = Matrix([[draw_int(src, -height, height) for _ in range(4)] for _ in range(3)])
        if M.rank() == 3:
            return Camera(M)
    raise InstanceGenerationFailed("could not draw a rank-3 camera")


def generic_cameras(src, m: int, height: int = 9) -> list:
    """m integer cameras whose stacked 3m x 4 matrix has every 4x4 minor nonzero (checked, issue 9)."""
    for _ in range(RETRIES):
        cams = [integer_camera(src, height) for _ in range(m)]
        if is_generic(cams):
            return cams
    raise InstanceGenerationFailed(f"could not draw {m} generic cameras")


def world_point(src, cameras=(), height: int = 9) -> Vector:
    """A nonzero integer point of P^3 that is no camera centre and whose images have no zero coordinate."""
    for _ in range(RETRIES):
        X = _vec(src, 4, height)
        if X.is_zero():
            continue
        ims = [P.matrix @ X for P in cameras]
        if all(all(x != 0 for x in u) for u in ims):
            return X
    raise InstanceGenerationFailed("could not draw a world point in general position")


def images(cameras, X) -> list:
    """The exact images ``P_k X`` (an error if X is a centre)."""
    out = []
    for k, P in enumerate(cameras):
        u = P.matrix @ X
        if u.is_zero():
            raise PointError(f"X is the centre of camera {k + 1}; its image is undefined")
        out.append(u)
    return out


def line_images(cameras, X, Y) -> list:
    """The images ``(P_k X) x (P_k Y)`` of the world line XY (an error if it meets a centre's image degenerately)."""
    out = []
    for k, P in enumerate(cameras):
        l = (P.matrix @ X).cross(P.matrix @ Y)
        if l.is_zero():
            raise PointError(f"the line XY passes through the centre of camera {k + 1}; its image is a point")
        out.append(l)
    return out


def line_through(src, u, height: int = 9) -> Vector:
    """A random image line through the image point u (``u x v`` for a random v not parallel to u)."""
    for _ in range(RETRIES):
        l = Vector(u).cross(_vec(src, 3, height))
        if not l.is_zero():
            return l
    raise InstanceGenerationFailed("could not draw a line through the point")
