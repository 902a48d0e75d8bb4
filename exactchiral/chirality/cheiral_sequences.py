"""Cheiral sequences (seed 002 §4:10): the quasi-affine invariant of N >= n+2 points of R^n w.r.t. a canonical
basis, its value (4.5), Rothwell's 2-D construction (§4:10.2), and the exact count of the sequences of n+2
points (§4:10.3's question, settled for every n).

**Definition (§4:10.1).**  e_1..e_{n+2} is a projective basis of *finite* points (default
:func:`canonical_basis`: 0, e_1, ..., e_n, (1, ..., 1); for n = 2 the report's (0,0), (1,0), (0,1), (1,1)).  G is
the matrix of the projectivity g with g(x_i) = e_i (i <= n+2); ``G x^_i = eta_i e^_i`` defines eta_i (its last
coordinate), eta_i = 0 if g(x_i) is at infinity.  G is fixed up to a nonzero scale, so the sequence
(sign eta_i) is fixed up to one global sign; :class:`CheiralSequence` reports it normalised with
sign(eta_1) = +1 (eta_1 != 0 always: g(x_1) = e_1 is finite).

**The count for n+2 points (every n).**  Let K = G^{-1} and l^T its last row.  Then x^_i = eta_i K e^_i, and
the last coordinate gives 1 = eta_i (l^T e^_i): sign(eta_i) = sign(l^T e^_i).  Conversely for every l with
l^T e^_i != 0 for all i, completing l to an invertible K and setting x^_i = K e^_i / (l^T e^_i) gives n+2 finite
points in general position (K preserves general position) whose g is K^{-1} (up to scale), with
eta_i = 1 / (l^T e^_i).  Hence **a sign vector s occurs as a cheiral sequence iff the strict system
{s_i e^_i^T l > 0 (i = 1..n+2)} in l in R^{n+1} is feasible** (:func:`sequence_system`).  By Gordan's theorem
it is infeasible iff some y >= 0, y != 0 has sum_i y_i s_i e^_i = 0; the n+2 vectors e^_i in R^{n+1} (a
basis in general position) have a one-dimensional space of dependencies, spanned by mu with all mu_i != 0
(:func:`basis_dependence`), so y_i s_i = t mu_i, i.e. s = ±sign(mu).  So exactly the two sequences ±sign(mu)
never occur: 2^{n+2} - 2 sequences occur, 2^{n+1} - 1 up to the global sign, and the missing class is
sign(mu).  (Equivalently sign(eta_i) = eps sign(lambda_i) sign(mu_i) with lambda the affine dependence of the
x^_i, whose entries sum to 0 — the Radon partition; :func:`radon_dependence`.)  :func:`enumerate_sequences`
decides every sign vector by exact LP for a given n and basis: a witness point set per occurring sequence (its
sequence recomputed from scratch), a Gordan certificate per excluded one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations, product

from ..cones import feasible
from ..errors import PointError, ShapeError
from ..numbers import Matrix, Vector, as_vector, sign
from .hartley import hat, homogeneous, hull_membership, projective_basis_map

__all__ = ["canonical_basis", "CheiralSequence", "cheiral_sequence", "sequence_value", "normalise_sign",
           "binary_string", "rothwell_line", "cheiral_sequence_2d", "basis_dependence", "radon_dependence",
           "sequence_system", "point_set_for_sequence", "SequenceCount", "enumerate_sequences", "radon_partition",
           "configuration_class", "hull_faces"]


def canonical_basis(n: int) -> list:
    """0, e_1, ..., e_n, (1, ..., 1) as homogeneous (n+1)-vectors (finite points of R^n, a projective basis)."""
    if n < 1:
        raise ShapeError("n >= 1")
    pts = [[0] * n] + [[int(i == j) for j in range(n)] for i in range(n)] + [[1] * n]
    return [homogeneous(p) for p in pts]


@dataclass
class CheiralSequence:
    """``eta`` (the exact eta_i for the computed G), ``signs`` normalised with signs[0] = +1, ``value`` (4.5)
    and ``G``."""

    eta: list
    signs: tuple
    value: int
    G: Matrix

    @property
    def binary(self) -> str:
        return binary_string(self.signs)


def _check_points(points) -> list:
    pts = [as_vector(p) for p in points]
    d = len(pts[0])
    for k, p in enumerate(pts):
        if len(p) != d:
            raise ShapeError("all points need the same number of coordinates")
        if p[d - 1] == 0:
            raise PointError(f"point {k + 1} is at infinity; cheiral sequences are defined for points of R^n")
    return pts


def cheiral_sequence(points, basis=None) -> CheiralSequence:
    """The cheiral sequence of N >= n+2 finite points (homogeneous (n+1)-vectors; the first n+2 in general
    position) w.r.t. ``basis`` (finite points; default :func:`canonical_basis`)."""
    pts = _check_points(points)
    n = len(pts[0]) - 1
    if len(pts) < n + 2:
        raise ShapeError(f"a cheiral sequence of points of R^{n} needs at least {n + 2} points")
    E = _check_points(basis) if basis is not None else canonical_basis(n)
    if len(E) != n + 2 or len(E[0]) != n + 1:
        raise ShapeError(f"the basis has n+2 = {n + 2} points of R^{n}")
    G = projective_basis_map(pts[:n + 2], E)
    eta = [(G @ hat(p))[n] for p in pts]
    signs = normalise_sign([sign(e) for e in eta])
    return CheiralSequence(eta, signs, sequence_value(signs), G)


def normalise_sign(signs) -> tuple:
    """The sequence times sign(first nonzero entry), so that it starts with +1."""
    s = [int(x) for x in signs]
    f = next((x for x in s if x != 0), 1)
    return tuple(x * f for x in s)


def sequence_value(signs) -> int:
    """(4.5): |sum_i sign(eta_i) 3^{i-1}|."""
    return abs(sum(int(s) * 3 ** i for i, s in enumerate(signs)))


def binary_string(signs) -> str:
    """The report's display (§4:10.1, §4:11): 0 for -1 and 1 for +1 (and '*' for 0), normalised so that the first
    digit is ... as printed in Fig. 4.11: 0 for 'same side as u_1', i.e. digit i = 0 iff s_i = s_1."""
    s = normalise_sign(signs)
    return "".join("*" if x == 0 else ("0" if x == s[0] else "1") for x in s)


# --- the 2-D construction (§4:10.2) ------------------------------------------------------------------------------

def rothwell_line(us) -> Vector:
    """pi = <p_1234, p_1324> with p_1234 = <u1, u2> x <u3, u4> and p_1324 = <u1, u3> x <u2, u4> (joins and meets
    by cross products of homogeneous 3-vectors)."""
    u1, u2, u3, u4 = (as_vector(u) for u in us[:4])
    for a, b, c in combinations((u1, u2, u3, u4), 3):
        if Matrix.from_columns([a, b, c]).det() == 0:
            raise PointError("three of the four points are collinear (§4:10.2 assumes no three collinear)")
    p1234 = u1.cross(u2).cross(u3.cross(u4))
    p1324 = u1.cross(u3).cross(u2.cross(u4))
    pi = p1234.cross(p1324)
    if pi.is_zero():
        raise PointError("three of the four points are collinear")
    return pi


def cheiral_sequence_2d(us) -> tuple:
    """xi_i = sign(pi^T u^_i) for the line pi of :func:`rothwell_line` (built from the first four points),
    normalised so that xi_1 = +1."""
    pi = rothwell_line(us)
    return normalise_sign([sign(pi.dot(hat(u))) for u in us])


# --- the count ----------------------------------------------------------------------------------------------------

def basis_dependence(points) -> Vector:
    """The dependency mu (sum mu_i p^_i = 0, normalised mu_{last} = -1) of n+2 points of R^n in general position:
    (lambda; -1) with [p^_1..p^_{n+1}] lambda = p^_{n+2}."""
    pts = [hat(p) for p in points]
    d = len(pts[0])
    if len(pts) != d + 1:
        raise ShapeError("n+2 points of R^n")
    B = Matrix.from_columns(pts[:d])
    if B.det() == 0:
        raise PointError("the points are not in general position")
    lam = B.solve(pts[d])
    return Vector(list(lam) + [-1])


radon_dependence = basis_dependence  # the affine dependence of n+2 points (entries sum to 0): the Radon partition


def radon_partition(points) -> tuple:
    """(I, J): the Radon partition of n+2 points in general position (conv I meets conv J), 0-based, I the part
    containing point 0."""
    lam = radon_dependence(points)
    if any(x == 0 for x in lam):
        raise PointError("the points are not in general position")
    I = tuple(i for i, x in enumerate(lam) if (x > 0) == (lam[0] > 0))
    J = tuple(i for i in range(len(lam)) if i not in I)
    return I, J


def sequence_system(signs, basis=None, n=None) -> dict:
    """The strict system {s_i e^_i^T l > 0} in l in R^{n+1} (question dict for ``feasible``): s occurs as the
    cheiral sequence of some n+2 points iff it is feasible (module docstring)."""
    E = [hat(e) for e in (basis if basis is not None else canonical_basis(n if n is not None else len(signs) - 2))]
    if len(signs) != len(E):
        raise ShapeError("one sign per basis point")
    return {"strict": [list(e * s) for e, s in zip(E, signs)], "n": len(E[0])}


def point_set_for_sequence(l, basis) -> list:
    """The n+2 points x^_i = K e^_i / (l^T e^_i), K an invertible completion of l (last row)."""
    l = as_vector(l)
    d = len(l)
    k = next(i for i in range(d) if l[i] != 0)
    rows = [Vector([int(i == j) for j in range(d)]) for i in range(d) if i != k] + [l]
    K = Matrix.from_rows(rows)
    assert K.det() != 0
    return [(K @ hat(e)) / l.dot(hat(e)) for e in basis]


@dataclass
class SequenceCount:
    """Every sign vector s with s_1 = +1 decided: ``occurring[s]`` = (l, points) with the points' sequence
    recomputed and equal to s; ``excluded[s]`` = FeasibilityResult with a Gordan certificate; ``questions[s]``
    the system decided."""

    n: int
    basis: list
    occurring: dict = field(default_factory=dict)
    excluded: dict = field(default_factory=dict)
    questions: dict = field(default_factory=dict)

    @property
    def classes(self) -> int:
        return len(self.occurring)


def enumerate_sequences(n: int, basis=None) -> SequenceCount:
    """Decide, for each of the 2^{n+1} sign vectors with first entry +1, whether it is the cheiral sequence of
    some n+2 points of R^n w.r.t. ``basis`` (exact LP, witness or certificate for each)."""
    E = [hat(e) for e in (basis if basis is not None else canonical_basis(n))]
    out = SequenceCount(n, E)
    for tail in product((1, -1), repeat=n + 1):
        s = (1,) + tail
        q = sequence_system(s, E)
        res = feasible(**q)
        out.questions[s] = q
        if res.feasible:
            pts = point_set_for_sequence(res.witness, E)
            got = cheiral_sequence(pts, E).signs
            if got != s:
                raise AssertionError(f"the witness point set of {s} has sequence {got}")
            out.occurring[s] = (res.witness, pts)
        else:
            out.excluded[s] = res
    return out


# --- geometric classes (n = 2, 3) -----------------------------------------------------------------------------------

def hull_faces(points) -> list:
    """The facets of conv of n+2 points of R^3 in general position (no four coplanar): triples whose plane has
    every other point strictly on one side."""
    pts = [hat(p) for p in points]
    faces = []
    for tri in combinations(range(len(pts)), 3):
        a, b, c = (pts[i][0:3] for i in tri)
        nrm = (b - a).cross(c - a)
        vals = [nrm.dot(pts[j][0:3] - a) for j in range(len(pts)) if j not in tri]
        if all(v > 0 for v in vals) or all(v < 0 for v in vals):
            faces.append(tri)
    return faces


def configuration_class(points) -> tuple:
    """The combinatorial class of n+2 labelled points of R^n in general position, decided geometrically (hull
    LPs, no sequences): ("interior", i) if point i lies in the convex hull of the others, otherwise for n = 2
    ("convex", diagonal pairs) and for n = 3 ("bipyramid", apexes = the two vertices of degree 3)."""
    pts = [hat(p) for p in points]
    n = len(pts[0]) - 1
    for i in range(len(pts)):
        res, _ = hull_membership(pts[i], [p for j, p in enumerate(pts) if j != i])
        if res.feasible:
            return ("interior", i)
    if n == 2:
        # the two diagonals of the convex quadrilateral: the pairs {i, j} whose segment crosses segment {k, l}
        for (i, j) in ((0, 1), (0, 2), (0, 3)):
            k, l = (m for m in range(4) if m not in (i, j))
            if _segments_cross(pts[i], pts[j], pts[k], pts[l]):
                return ("convex", ((i, j), (k, l)))
        raise AssertionError("a convex quadrilateral has crossing diagonals")
    if n == 3:
        faces = hull_faces(pts)
        deg = [len({v for f in faces if i in f for v in f} - {i}) for i in range(5)]
        apexes = tuple(i for i in range(5) if deg[i] == 3)
        return ("bipyramid", apexes, len(faces), tuple(sorted(deg)))
    return ("all on the hull", ())


def _segments_cross(a, b, c, d) -> bool:
    def orient(p, q, r):
        return sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))
    return orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0
