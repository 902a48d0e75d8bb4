"""Helpers shared by the seed 002 §2:4 claim modules (``part2_4``, ``part2_4_3``): sources, the correspondence
generators (every kind of :data:`CORRESPONDENCE_KINDS`), F with chosen epipoles, the certified correction of an
instance and its float comparison."""

from __future__ import annotations

from flint import fmpq, fmpq_poly

from ... import generate as gen
from ...estimation import triangulation as tri
from ...estimation import triangulation_float as tfl
from ...estimation.real_roots import RealRoot, enclose
from ...geometry import Camera
from ...numbers import Matrix, Vector, projectively_equal
from ...optional import optional_module
from ...tensors import fundamental_matrix
from ...tensors.epsilon import skew
from ..base import Erratum, FloatOutcome, Outcome, Source, checks

S2 = "§2:4.2"
S3 = "§2:4.3"


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _q(x) -> fmpq:
    return x if isinstance(x, fmpq) else fmpq(x)


def _small_rational(src, height: int = 6) -> fmpq:
    return fmpq(src.integer(-height, height), src.choice((1, 1, 2, 3, 4)))


# =================================================================================================================
# generators
# =================================================================================================================

def _point2(src, height: int = 8) -> Vector:
    return Vector([_small_rational(src, height), _small_rational(src, height), 1])


def _epipole(src, kind: str) -> Vector:
    if kind == "finite":
        return _point2(src, 6)
    if kind == "infinity":
        while True:
            v = Vector([src.integer(-4, 4), src.integer(-4, 4), 0])
            if not v.is_zero():
                return v
    return Vector([1, 0, 0])


def F_with_epipoles(src, e1: Vector, e2: Vector) -> Matrix:
    """A random rank-2 F with F e1 = 0 and e2^T F = 0: (e2 x s1)(e1 x r1)^T + (e2 x s2)(e1 x r2)^T."""
    while True:
        r1, r2, s1, s2 = (gen.integer_vector(src, 3, 4) for _ in range(4))
        a, b, c, d = e2.cross(s1), e1.cross(r1), e2.cross(s2), e1.cross(r2)
        F = Matrix([[a[i] * b[j] + c[i] * d[j] for j in range(3)] for i in range(3)])
        if F.rank() == 2:
            return F


def _camera(src) -> Camera:
    return gen.camera(src, 5, det_sign=src.choice((1, -1)))


def _two_cameras(src) -> tuple:
    while True:
        P1, P2 = _camera(src), _camera(src)
        if not fundamental_matrix(P1, P2).is_zero():
            return P1, P2


def _finite_image(P: Camera, X: Vector):
    u = P.matrix @ X
    return None if u[2] == 0 else u / u[2]


def _noise(src) -> fmpq:
    return fmpq(src.integer(-4, 4), 2 ** src.integer(0, 8))


def _on_line(src, l: Vector):
    """A random rational point (x, y, 1) on the finite line l (None for the line at infinity)."""
    if l[0] == 0 and l[1] == 0:
        return None
    if l[1] != 0:
        x = _small_rational(src)
        return Vector([x, -(l[0] * x + l[2]) / l[1], 1])
    y = _small_rational(src)
    return Vector([-l[2] / l[0], y, 1])


CORRESPONDENCE_KINDS = ("cameras-noisy", "cameras-noisy", "cameras-exact", "random", "random", "epipole-infinity",
                        "epipole-(1,0,0)", "at-epipole-1", "at-epipole-2", "both-epipoles", "near-epipole",
                        "perfect-match", "match-at-infinity", "normal-form", "normal-form", "constant")


def gen_correspondence(src, kind: str | None = None) -> dict:
    """One correspondence (F, u1, u2), of the kinds in :data:`CORRESPONDENCE_KINDS` (module docstring)."""
    kind = kind or src.choice(CORRESPONDENCE_KINDS)
    for _ in range(100):
        inst = _draw_correspondence(src, kind)
        if inst is not None:
            inst["kind"] = kind
            return inst
    raise gen.GenerationFailed(f"no correspondence of kind {kind}")


def _draw_correspondence(src, kind: str):
    if kind.startswith("cameras"):
        P1, P2 = _two_cameras(src)
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1])
        u1, u2 = _finite_image(P1, X), _finite_image(P2, X)
        if u1 is None or u2 is None:
            return None
        if kind == "cameras-noisy":
            u1 = u1 + Vector([_noise(src), _noise(src), 0])
            u2 = u2 + Vector([_noise(src), _noise(src), 0])
        return {"F": fundamental_matrix(P1, P2), "u1": u1, "u2": u2, "cameras": [P1, P2]}
    if kind == "normal-form":
        a, b, c, d = (src.integer(-4, 4) for _ in range(4))
        if a * d - b * c == 0:
            return None
        f, fp = src.choice((0, 1, 1, 2, fmpq(1, 2), -1, 3)), src.choice((0, 1, 1, 2, fmpq(1, 3), -2))
        return {"F": tri.special_form(a, b, c, d, f, fp), "u1": Vector([0, 0, 1]), "u2": Vector([0, 0, 1]),
                "normal_form": (a, b, c, d, _q(f), _q(fp))}
    if kind == "constant":
        k = src.choice((1, -2, 3))
        u = _point2(src, 5)
        return {"F": Matrix([[k, 0, 0], [0, k, 0], [0, 0, 0]]), "u1": u, "u2": u}
    k1 = "infinity" if kind == "epipole-infinity" and src.boolean() else (
        "e100" if kind == "epipole-(1,0,0)" else "finite")
    k2 = "infinity" if kind == "epipole-infinity" and (k1 != "infinity" or src.boolean()) else "finite"
    e1, e2 = _epipole(src, k1), _epipole(src, k2)
    F = F_with_epipoles(src, e1, e2)
    u1, u2 = _point2(src), _point2(src)
    if kind in ("at-epipole-1", "both-epipoles", "near-epipole"):
        u1 = e1 / e1[2]
        if kind == "near-epipole":
            h = fmpq(1, 2 ** src.integer(10, 40))
            u1 = u1 + Vector([h * src.integer(-2, 2), h * src.integer(-2, 2), 0])
    if kind in ("at-epipole-2", "both-epipoles"):
        u2 = e2 / e2[2]
    if kind == "perfect-match":
        u2 = _on_line(src, F @ u1)
    if kind == "match-at-infinity":
        pen = tri.epipolar_pencil(F)
        if pen.kind != "slope":
            return None
        u1 = _on_line(src, pen.line1(tri.INF))
        u2 = _on_line(src, pen.line2(tri.INF))
    if u1 is None or u2 is None:
        return None
    return {"F": F, "u1": u1, "u2": u2}


def _correction(inst) -> tri.OptimalCorrection:
    if "_oc" not in inst:
        inst["_oc"] = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
    return inst["_oc"]


def _float_cost(inst) -> FloatOutcome:
    """The float64 Polynomial method (numpy) against the certified minimum, relative 1e-9."""
    oc = _correction(inst)
    fc = tfl.optimal_correction(inst["F"].to_numpy(), [inst["u1"].to_numpy()[:2]], [inst["u2"].to_numpy()[:2]])
    exact = float(oc.cost[0])
    got = float(fc.cost[0])
    agree = abs(got - exact) <= 1e-9 * max(1.0, exact)
    return FloatOutcome(agree, f"float cost {got!r}, certified {exact!r} ({inst.get('kind')})")


