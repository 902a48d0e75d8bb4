"""Instance generators, written once for two sources of randomness.

Every generator takes a *source* ``src`` with three methods — ``integer(lo, hi)`` (inclusive), ``choice(seq)``
and ``boolean()`` — and builds exact objects from the integers it draws.  :class:`RandomSource` wraps
:class:`random.Random` (used by ``exactchiral verify``: reproducible by seed); :mod:`exactchiral.strategies`
wraps hypothesis' ``draw`` with the same generators, so that property tests shrink towards small integers.

Generators that must reject a draw (a singular G, coinciding centres) retry a bounded number of times and then
raise :class:`GenerationFailed`; the hypothesis source turns that into ``reject()``.
"""

from __future__ import annotations

import random
from fractions import Fraction

from flint import fmpq

from .geometry import Arrangement, Camera
from .numbers import Matrix, Vector, identity, projectively_equal

__all__ = [
    "RandomSource", "GenerationFailed", "rational", "integer_vector", "rational_vector", "invertible_matrix",
    "camera", "camera_with_center", "rotation", "euclidean_camera", "arrangement", "ARRANGEMENT_KINDS",
    "point", "POINT_KINDS", "homography", "mirrored", "facing",
]

RETRIES = 200


class GenerationFailed(Exception):
    """A generator could not satisfy its constraints within its retry budget."""


class RandomSource:
    """A source backed by :class:`random.Random` (seeded, reproducible)."""

    def __init__(self, seed=None, rng: random.Random | None = None):
        self.rng = rng if rng is not None else random.Random(seed)

    def integer(self, lo: int, hi: int) -> int:
        return self.rng.randint(lo, hi)

    def choice(self, seq):
        return seq[self.rng.randrange(len(seq))]

    def boolean(self) -> bool:
        return self.rng.random() < 0.5


def _retry(fn, what: str, src=None):
    """``fn()`` until it returns something other than None, at most ``src.retries`` times (default RETRIES).

    A hypothesis source sets a small budget: its simplest draw (all zeros) is usually degenerate, and 200 retries
    of it would make hypothesis' smallest example huge (its ``large_base_example`` health check fails)."""
    tries = getattr(src, "retries", RETRIES)
    for _ in range(tries):
        out = fn()
        if out is not None:
            return out
    raise GenerationFailed(f"could not generate {what} in {tries} tries")


def rational(src, height: int = 10) -> fmpq:
    """A rational p/q with |p| <= height and 1 <= q <= height."""
    return fmpq(src.integer(-height, height), src.integer(1, height))


def integer_vector(src, n: int, height: int = 10, nonzero: bool = True) -> Vector:
    def draw():
        v = Vector([src.integer(-height, height) for _ in range(n)])
        return None if nonzero and v.is_zero() else v
    return _retry(draw, "a nonzero integer vector", src)


def rational_vector(src, n: int, height: int = 10, nonzero: bool = True) -> Vector:
    def draw():
        v = Vector([rational(src, height) for _ in range(n)])
        return None if nonzero and v.is_zero() else v
    return _retry(draw, "a nonzero rational vector", src)


def _entry(src, height: int, rational_entries: bool):
    return rational(src, height) if rational_entries else fmpq(src.integer(-height, height))


def invertible_matrix(src, n: int, height: int = 10, rational_entries: bool = False, det_sign: int | None = None
                      ) -> Matrix:
    """A random invertible n x n matrix; with ``det_sign`` = +-1 its determinant has that sign (a row is negated
    when needed)."""
    def draw():
        M = Matrix([[_entry(src, height, rational_entries) for _ in range(n)] for _ in range(n)])
        d = M.det()
        if d == 0:
            return None
        if det_sign is not None and (d > 0) != (det_sign > 0):
            rows = M.rows()
            rows[0] = -rows[0]
            M = Matrix.from_rows(rows)
        return M
    return _retry(draw, f"an invertible {n}x{n} matrix", src)


def camera(src, height: int = 10, det_sign: int | None = None, rational_entries: bool = False) -> Camera:
    """A random finite camera [G | t]; ``det_sign`` = +-1 fixes the sign of det(G) (by negating A, which is the
    same projective camera)."""
    def draw():
        rows = [[_entry(src, height, rational_entries) for _ in range(4)] for _ in range(3)]
        M = Matrix(rows)
        d = M[:, 0:3].det()
        if d == 0:
            return None
        if det_sign is not None and (d > 0) != (det_sign > 0):
            M = -M
        return Camera(M)
    return _retry(draw, "a finite camera", src)


def camera_with_center(src, c, height: int = 10, det_sign: int | None = None) -> Camera:
    """A random finite camera G [I | -c~] whose centre is the finite point c (a 3-vector or a homogeneous
    4-vector with c_4 != 0)."""
    c = Vector(c)
    if len(c) == 4:
        if c[3] == 0:
            raise ValueError("a finite camera has a finite centre (c_4 != 0)")
        c = c[0:3] / c[3]
    G = invertible_matrix(src, 3, height, det_sign=det_sign)
    t = -(G @ c)
    return Camera(Matrix([list(G.row(i)) + [t[i]] for i in range(3)]))


def rotation(src, height: int = 5) -> Matrix:
    """An exact rational rotation (det +1) from an unnormalised quaternion (a, b, c, d) != 0:
    R = M(a, b, c, d) / (a^2 + b^2 + c^2 + d^2)."""
    def draw():
        a, b, c, d = (src.integer(-height, height) for _ in range(4))
        n = a * a + b * b + c * c + d * d
        if n == 0:
            return None
        M = [[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
             [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
             [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]
        return Matrix([[Fraction(x, n) for x in row] for row in M])
    return _retry(draw, "a rotation", src)


def euclidean_camera(src, height: int = 5) -> Camera:
    """A Euclidean camera [R | t] with R an exact rational rotation and t a random rational 3-vector."""
    R = rotation(src, height)
    t = rational_vector(src, 3, height, nonzero=False)
    return Camera(Matrix([list(R.row(i)) + [t[i]] for i in range(3)]))


ARRANGEMENT_KINDS = ("generic", "collinear", "center-on-principal-plane", "parallel-principal-planes")


def arrangement(src, m: int = 3, kind: str = "generic", height: int = 10, mixed_det_signs: bool = True
                ) -> Arrangement:
    """A random arrangement of m finite cameras with distinct centres.

    kind: ``generic``; ``collinear`` (all centres on one line); ``center-on-principal-plane`` (the centre of
    camera 2 lies on the principal plane of camera 1; needs m >= 2); ``parallel-principal-planes`` (all
    principal planes parallel in R^3: the rows G_{3,.} are proportional).  With ``mixed_det_signs`` the sign of
    each det(G_i) is drawn at random, otherwise it is +1.
    """
    if kind not in ARRANGEMENT_KINDS:
        raise ValueError(f"unknown arrangement kind {kind!r}; expected one of {ARRANGEMENT_KINDS}")
    if m < 1:
        raise ValueError("an arrangement has at least one camera")

    def sgn():
        return src.choice((1, -1)) if mixed_det_signs else 1

    def draw():
        if kind == "generic":
            cams = [camera(src, height, det_sign=sgn()) for _ in range(m)]
        elif kind == "collinear":
            p, d = integer_vector(src, 3, height, nonzero=False), integer_vector(src, 3, height)
            ss = set()
            for _ in range(20 * m):
                ss.add(src.integer(-3 * m, 3 * m))
                if len(ss) == m:
                    break
            if len(ss) < m:
                return None
            cams = [camera_with_center(src, p + d * s, height, det_sign=sgn()) for s in sorted(ss)]
        elif kind == "center-on-principal-plane":
            if m < 2:
                raise ValueError("center-on-principal-plane needs m >= 2")
            A1 = camera(src, height, det_sign=sgn())
            c2 = _finite_point_on_plane(src, A1.principal_plane, height)
            if c2 is None:
                return None
            cams = [A1, camera_with_center(src, c2, height, det_sign=sgn())]
            cams += [camera(src, height, det_sign=sgn()) for _ in range(m - 2)]
        else:
            r = integer_vector(src, 3, height)
            cams = []
            for _ in range(m):
                lam = src.choice([k for k in range(-3, 4) if k != 0])
                rows = [[src.integer(-height, height) for _ in range(3)] for _ in range(2)] + [list(r * lam)]
                G = Matrix(rows)
                if G.det() == 0:
                    return None
                t = integer_vector(src, 3, height, nonzero=False)
                A = Camera(Matrix([list(G.row(i)) + [t[i]] for i in range(3)]))
                cams.append(A if sgn() * A.det_G > 0 else Camera(-A.matrix))
        for i in range(len(cams)):
            for j in range(i):
                if projectively_equal(cams[i].center, cams[j].center):
                    return None
        return Arrangement(cams)
    return _retry(draw, f"a {kind} arrangement of {m} cameras", src)


def mirrored(A: Camera) -> Camera:
    """diag(-1, 1, 1) A: same centre and principal plane, opposite principal ray (det G changes sign, the third
    row does not)."""
    M = A.matrix
    return Camera(Matrix([list(-M.row(0)), list(M.row(1)), list(M.row(2))]))


def facing(src, arr: Arrangement, height: int = 10) -> tuple:
    """``(arr', x)``: the arrangement with every camera that sees the random finite point x from behind replaced
    by its mirror image, so that x has positive depth in every camera and D_A' is nonempty.  Centres, principal
    planes and the arrangement's kind are unchanged."""
    def draw():
        x = Vector(list(integer_vector(src, 3, height, nonzero=False)) + [1])
        signs = [A.depth_sign(x) for A in arr]
        if 0 in signs:
            return None
        return Arrangement([A if s > 0 else mirrored(A) for A, s in zip(arr, signs)]), x
    return _retry(draw, "a point off every principal plane", src)


def _finite_point_on_plane(src, plane: Vector, height: int):
    """A finite point q (q_4 = 1) with plane . q = 0, or None if the draw fails."""
    k = next((i for i in range(3) if plane[i] != 0), None)
    if k is None:
        return None  # the plane at infinity has no finite points
    x = [fmpq(src.integer(-height, height)) for _ in range(3)] + [fmpq(1)]
    x[k] = fmpq(0)
    x[k] = -Vector(x).dot(plane) / plane[k]
    return Vector(x)


POINT_KINDS = ("finite", "infinity", "on-principal-plane", "center", "on-two-principal-planes",
               "infinity-on-principal-plane", "near-boundary")


def point(src, kind: str = "finite", arrangement: Arrangement | None = None, height: int = 10) -> Vector:
    """A homogeneous point of P^3 (a nonzero 4-vector), scaled by a random nonzero factor of random sign.

    kind: ``finite`` (q_4 != 0), ``infinity`` (q_4 = 0), ``on-principal-plane`` (finite, on the principal plane of
    a random camera of ``arrangement``), ``center`` (a camera centre of ``arrangement``),
    ``on-two-principal-planes`` (on the principal planes of two cameras at once; needs m >= 2, else one plane),
    ``infinity-on-principal-plane`` (on L_inf and on a principal plane), ``near-boundary`` (q0 + 2^-k d with q0 on
    a principal plane or on L_inf, k in 30..60: the float backend's hard cases).
    """
    if kind not in POINT_KINDS:
        raise ValueError(f"unknown point kind {kind!r}; expected one of {POINT_KINDS}")

    def scale(v):
        return v * src.choice([k for k in range(-3, 4) if k != 0])

    if kind == "finite":
        v = integer_vector(src, 3, height, nonzero=False)
        return scale(Vector(list(v) + [src.choice([k for k in range(-3, 4) if k != 0])]))
    if kind == "infinity":
        return scale(Vector(list(integer_vector(src, 3, height)) + [0]))
    if arrangement is None:
        raise ValueError(f"point kind {kind!r} needs an arrangement")
    A = src.choice(list(arrangement))
    if kind == "center":
        return scale(A.center)
    if kind == "on-principal-plane":
        q = _retry(lambda: _finite_point_on_plane(src, A.principal_plane, height), "a point on a principal plane",
                   src)
        return scale(q)
    if kind == "on-two-principal-planes" and len(arrangement) >= 2:
        i = src.integer(0, len(arrangement) - 1)
        j = src.choice([k for k in range(len(arrangement)) if k != i])
        planes = [arrangement[i].principal_plane, arrangement[j].principal_plane]
    elif kind == "on-two-principal-planes":
        planes = [A.principal_plane]
    elif kind == "infinity-on-principal-plane":
        planes = [A.principal_plane, Vector([0, 0, 0, 1])]
    else:  # near-boundary
        q0 = point(src, src.choice(("on-principal-plane", "infinity", "infinity-on-principal-plane")),
                   arrangement, height)
        k = src.integer(30, 60)
        d = integer_vector(src, 4, height)
        return q0 + d * fmpq(1, 2 ** k)
    return scale(_random_in_kernel(src, planes, height))


def _random_in_kernel(src, rows: list, height: int) -> Vector:
    """A random nonzero integer combination of a kernel basis of the given rows."""
    basis = Matrix.from_rows(rows).nullspace()
    if not basis:
        raise GenerationFailed("the planes meet only in 0")

    def draw():
        v = Vector([0] * len(rows[0]))
        for b in basis:
            v = v + b.primitive() * src.integer(-height, height)
        return None if v.is_zero() else v
    return _retry(draw, "a point on an intersection of planes", src)


def homography(src, height: int = 5, last_row: Vector | None = None, det_sign: int | None = None) -> Matrix:
    """A random invertible 4x4 matrix H; with ``last_row`` its last row is that vector."""
    if last_row is None:
        return invertible_matrix(src, 4, height, det_sign=det_sign)

    def draw():
        rows = [[src.integer(-height, height) for _ in range(4)] for _ in range(3)] + [list(Vector(last_row))]
        H = Matrix(rows)
        d = H.det()
        if d == 0:
            return None
        if det_sign is not None and (d > 0) != (det_sign > 0):
            H = Matrix([[-x for x in rows[0]]] + rows[1:])
        return H
    return _retry(draw, "a homography with the given last row", src)


def identity4() -> Matrix:
    return identity(4)
