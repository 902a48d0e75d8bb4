"""Instances shared by the seed 002 §2:4.4-§2:4.8 claim modules (``part2_4_methods``, ``part2_4_experiments``):
two finite integer cameras (det G of both signs), a space point (finite, or at infinity), its exact images, and
rational image noise; homographies of the three classes of §2:4.1 / §2:4.8 (projective, affine, and the report's
"Euclidean" transformations, i.e. similarities sR + t, §2 intro)."""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...numbers import Matrix, Vector
from ...tensors import fundamental_matrix
from ..base import Source

CLASSES = ("projective", "affine", "euclidean")


def src002(section: str, number: str) -> Source:
    return Source("002", section, number)


def _finite_image(P, X):
    u = P.matrix @ X
    return None if u[2] == 0 else u / u[2]


def noise(src) -> fmpq:
    return fmpq(src.integer(-6, 6), 2 ** src.integer(1, 6))


def two_views(src, noisy: bool = True, at_infinity: bool = False) -> dict:
    """P1, P2, the true point X and its (noisy) images u1, u2 (finite; X not on the baseline)."""
    for _ in range(200):
        P1 = gen.camera(src, 5, det_sign=src.choice((1, -1)))
        P2 = gen.camera(src, 5, det_sign=src.choice((1, -1)))
        F = fundamental_matrix(P1, P2)
        if F.is_zero():
            continue
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=at_infinity)) + [0 if at_infinity else 1])
        a, b = _finite_image(P1, X), _finite_image(P2, X)
        if a is None or b is None:
            continue
        if Matrix.from_rows([P1.cramer_center, P2.cramer_center, X]).rank() < 3:
            continue  # on the baseline: the images are the epipoles (§2:4.3's excluded configuration)
        u1, u2 = a, b
        if noisy:
            while True:
                u1 = Vector([a[0] + noise(src), a[1] + noise(src), 1])
                u2 = Vector([b[0] + noise(src), b[1] + noise(src), 1])
                if u2.dot(F @ u1) != 0:
                    break
        return {"P1": P1, "P2": P2, "X": X, "u1": u1, "u2": u2, "F": F, "noisy": noisy}
    raise gen.GenerationFailed("no two-view instance")


def homography(src, cls: str) -> Matrix:
    """A random exact H of the class: projective (any invertible 4 x 4), affine (last row (0, 0, 0, 1)),
    euclidean (a similarity [[s R, t], [0, 1]], R an exact rational rotation, s != 0)."""
    if cls == "projective":
        while True:
            H = gen.homography(src, 4, det_sign=src.choice((1, -1)))
            if any(H[3, j] != 0 for j in range(3)):
                return H
    if cls == "affine":
        return gen.homography(src, 4, last_row=Vector([0, 0, 0, 1]))
    R = gen.rotation(src, 3)
    s = src.choice((fmpq(1), fmpq(2), fmpq(1, 3), fmpq(-3, 2)))
    t = gen.integer_vector(src, 3, 5, nonzero=False)
    return Matrix([list(R.row(i) * s) + [t[i]] for i in range(3)] + [[0, 0, 0, 1]])


def with_homography(src, cls: str, **kw) -> dict:
    inst = two_views(src, **kw)
    inst["H"] = homography(src, cls)
    inst["class"] = cls
    return inst


def noisy(inst) -> bool:
    """The measured points do not correspond exactly (u2^T F u1 != 0)."""
    return inst["u2"].dot(inst["F"] @ inst["u1"]) != 0


def floats(u) -> list:
    return [float(u[0] / u[2]), float(u[1] / u[2])]
