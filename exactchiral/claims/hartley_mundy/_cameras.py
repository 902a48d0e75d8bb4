"""Instance helpers shared by the Part I and §2:2 claims: cameras with a prescribed centre (finite or at
infinity), cameras at infinity, camera pairs with distinct or coincident centres, and points of every kind
(finite, at infinity, behind a camera, on the baseline, a camera centre)."""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...geometry import Camera
from ...numbers import Matrix, Vector

SCALES = (-3, -1, fmpq(-1, 2), fmpq(1, 3), 1, 2, 5)


def camera_with_centre(src, C, height: int = 5) -> Camera:
    """A random camera whose centre is the point C of P^3 (finite or at infinity): its rows are random
    combinations of a basis of ``C^perp`` (rank 3 re-drawn until it holds)."""
    basis = Matrix([list(C)]).nullspace()
    while True:
        rows = []
        for _ in range(3):
            coeffs = [src.integer(-height, height) for _ in basis]
            rows.append(sum((b * k for b, k in zip(basis[1:], coeffs[1:])), basis[0] * coeffs[0]))
        M = Matrix.from_rows(rows)
        if M.rank() == 3:
            return Camera(M)


def camera_at_infinity(src, height: int = 5) -> Camera:
    """A rank-3 camera with det M = 0 (its centre is a point at infinity (d; 0))."""
    d = gen.integer_vector(src, 3, 3)
    return camera_with_centre(src, Vector(list(d) + [0]), height)


def camera(src, kind: str | None = None, height: int = 6) -> Camera:
    """``kind`` "finite" (det M of either sign) or "infinity"; random (finite 3 times in 4) if None."""
    kind = kind or src.choice(("finite", "finite", "finite", "infinity"))
    if kind == "infinity":
        return camera_at_infinity(src)
    return gen.camera(src, height, det_sign=src.choice((1, -1)))


def camera_pair(src, finite: bool = False, coincident: bool = False) -> tuple:
    """(P, P'): finite (det M of either sign) or, unless ``finite``, one or both at infinity; with
    ``coincident`` the two centres are equal."""
    P = camera(src, "finite" if finite else None)
    if coincident:
        C = P.cramer_center
        while True:
            Q = camera_with_centre(src, C)
            if not finite or Q.is_finite:
                return P, Q
    while True:
        Q = camera(src, "finite" if finite else None)
        if Matrix.from_rows([P.cramer_center, Q.cramer_center]).rank() == 2:
            return P, Q


POINT_KINDS = ("finite", "finite", "infinity", "baseline", "behind")


def point(src, P, Q, kind: str | None = None) -> tuple:
    """``(X, kind)``: a point of P^3 that is not a centre of P or Q.  Kinds: finite, at infinity, on the baseline
    (a combination of the two centres), "behind" (a finite point with a random sign and scale)."""
    kind = kind or src.choice(POINT_KINDS)
    while True:
        if kind == "baseline":
            a, b = src.integer(-4, 4), src.integer(-4, 4)
            X = P.cramer_center * a + Q.cramer_center * b
        elif kind == "infinity":
            X = Vector(list(gen.integer_vector(src, 3, 8)) + [0])
        else:
            X = Vector(list(gen.integer_vector(src, 3, 8, nonzero=False)) + [1])
            if kind == "behind":
                X = X * src.choice(SCALES)
        if not X.is_zero() and not (P.matrix @ X).is_zero() and not (Q.matrix @ X).is_zero():
            return X, kind
