"""Optimal two-view triangulation, certified: seed 002 §2:4.2-§2:4.3 (the "Polynomial" method), exactly.

The problem (2.22): given a fundamental matrix F (Hartley-Mundy convention ``u2^T F u1 = 0``, (2.21)) and measured
image points u1, u2 in R^2, minimise ``d(u1, x1)^2 + d(u2, x2)^2`` over pairs with ``x2^T F x1 = 0``.  §2:4.3
rewrites it as (2.23): minimise ``d(u1, lambda)^2 + d(u2, lambda')^2`` over pairs of corresponding epipolar lines,
x1 and x2 being the feet of the perpendiculars from u1 and u2.

**The pencil, parameterised rationally** (:func:`epipolar_pencil`; the README documents the same rule).  With e1
the right epipole (F e1 = 0), the epipolar lines of image 1 are ``lambda(t) = e1 x m(t)`` and their partners are
``lambda'(t) = F m(t)``, for m(t) a point moving on a line that misses e1:

* e1 finite (e1_3 != 0): ``m(t) = (1, t, 0)``; lambda(t) is the epipolar line of direction (1, t) (slope t), and
  t = oo the one of direction (0, 1);
* e1 at infinity with e1_2 != 0: ``m(t) = (t, 0, 1)``; lambda(t) is the epipolar line through (t, 0), and t = oo
  the line at infinity;
* e1 = (1, 0, 0) (up to scale): ``m(t) = (0, t, 1)``; lambda(t) is the horizontal line y = t, t = oo the line at
  infinity.

So ``lambda(t) = L0 + t L1`` and ``lambda'(t) = M0 + t M1`` with rational vectors, and every pair of corresponding
epipolar lines is reached once, for one t in the projective line Q u {oo} closure (R u {oo}).

**The cost** (:class:`CostFunction`): the squared distance from (x, y) to the line l is
``(l . (x, y, 1))^2 / (l_1^2 + l_2^2)``, so ``s(t) = N1/D1 + N2/D2`` with N_k, D_k of degree <= 2, D_k a sum of
two squares; s is +oo exactly where a line is the line at infinity (D_k = 0: a rational t).  The seed's own
parameterisation (2.24), with u1 = u2 = 0 and the epipoles (1, 0, f), (1, 0, f'), is :func:`special_cost`.

**The critical points** (:func:`landscape`): ``s' = g / (D1 D2)^2`` with ``g = A1 D2^2 + A2 D1^2``,
``A_k = N_k' D_k - N_k D_k'`` (degree <= 2), so g has degree <= 6 ((2.26) in the seed's parameterisation).  Its
real roots are isolated exactly (:mod:`.real_roots`); each is a local minimum, maximum, or neither, by the exact
sign of g at rational separators on either side; a rational root where some D_k vanishes is a pole (s = +oo, a
maximum).  t = oo is decided the same way from the signs of g beyond all roots (``ds/dtau = t^2 s'`` in the
chart tau = -1/t), and it is a root of multiplicity 6 - deg g of g read as a binary sextic.  g = 0 identically
means s is constant (every pair of epipolar lines is optimal).

**The global minimum** (:func:`global_minimum`): the costs at the local minima are algebraic numbers, enclosed by
Arb balls on the refined isolating intervals; the precision is doubled until one candidate's upper bound lies
below every other candidate's lower bound.  Candidates whose enclosures still overlap at 256 bits are compared
exactly (:func:`.real_roots.values_equal`: rational values directly, a rational value against a root by
divisibility of N - v D by the root's irreducible polynomial, two irrational values through the resultant
``prod (N(a) - v D(a))``); equal ones form a tie group, unequal ones separate under refinement.  The reported
cost interval has width <= ``rel_width * max(1, cost)`` (1e-30 by default).

Nothing here is a float: inputs are exact rationals, enclosures are Arb balls turned into rational intervals.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq, fmpq_poly

from ..errors import InputError, PointError, ShapeError
from ..geometry import Camera, as_camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, to_rational
from .real_roots import RealRoot, enclose, real_roots, separators, sign_at, values_equal

__all__ = ["INF", "REL_WIDTH", "TriangulationError", "EpipolarPencil", "epipolar_pencil", "right_epipole",
           "left_epipole", "CostFunction", "cost_function", "special_form", "special_cost", "special_derivative",
           "polynomial_2_26", "special_cost_at_infinity", "CriticalPoint", "Landscape", "landscape",
           "GlobalMinimum", "global_minimum", "OptimalCorrection", "optimal_correction", "foot_polynomials",
           "TriangulatedPoint", "triangulated_point", "triangulation_polynomials", "image_point"]

INF = "inf"
#: the default relative width of the reported cost interval: width <= REL_WIDTH * max(1, cost)
REL_WIDTH = fmpq(1, 10 ** 30)
#: candidates still overlapping at this precision (bits) are compared exactly
EXACT_AFTER_BITS = 256


class TriangulationError(InputError):
    """Input that optimal triangulation cannot use (F not of rank 2, an image point at infinity, ...)."""


# =================================================================================================================
# the pencil of epipolar lines
# =================================================================================================================

def _check_F(F) -> Matrix:
    try:
        F = as_matrix(F, shape=(3, 3))
    except ShapeError as e:
        raise TriangulationError(f"F: {e}") from None
    r = F.rank()
    if r != 2:
        raise TriangulationError(f"F: a fundamental matrix has rank 2 (seed 002 §2:2.1), this one has rank {r}")
    return F


def right_epipole(F) -> Vector:
    """e1 with F e1 = 0 (the epipole of image 1), as a primitive integer vector (its sign is irrelevant here)."""
    F = _check_F(F)
    return F.nullspace()[0].primitive()


def left_epipole(F) -> Vector:
    """e2 with e2^T F = 0 (the epipole of image 2), as a primitive integer vector."""
    F = _check_F(F)
    return F.T.nullspace()[0].primitive()


@dataclass(frozen=True)
class EpipolarPencil:
    """``lambda(t) = e1 x (p + t q) = L0 + t L1`` in image 1 and ``lambda'(t) = F (p + t q) = M0 + t M1`` in
    image 2 (module docstring: the rule choosing p, q; ``kind`` names the case)."""

    F: Matrix
    e1: Vector
    e2: Vector
    p: Vector
    q: Vector
    kind: str

    @property
    def L0(self) -> Vector:
        return self.e1.cross(self.p)

    @property
    def L1(self) -> Vector:
        return self.e1.cross(self.q)

    @property
    def M0(self) -> Vector:
        return self.F @ self.p

    @property
    def M1(self) -> Vector:
        return self.F @ self.q

    def point(self, t) -> Vector:
        """m(t) = p + t q (q itself at t = oo)."""
        return self.q if t == INF else self.p + self.q * to_rational(t)

    def line1(self, t) -> Vector:
        """lambda(t), a line of image 1 through e1."""
        return self.e1.cross(self.point(t))

    def line2(self, t) -> Vector:
        """lambda'(t) = F m(t), the corresponding line of image 2 (through e2)."""
        return self.F @ self.point(t)

    def describe(self) -> str:
        return {"slope": "lambda(t) = e1 x (1, t, 0): the epipolar line of direction (1, t); t = inf: direction "
                         "(0, 1)",
                "x-axis": "lambda(t) = e1 x (t, 0, 1): the epipolar line through (t, 0); t = inf: the line at "
                          "infinity",
                "y-axis": "lambda(t) = e1 x (0, t, 1): the line y = t; t = inf: the line at infinity"}[self.kind]


def epipolar_pencil(F) -> EpipolarPencil:
    """The rational parameterisation of the epipolar pencil of F (module docstring)."""
    F = _check_F(F)
    e1, e2 = right_epipole(F), left_epipole(F)
    if e1[2] != 0:
        p, q, kind = Vector([1, 0, 0]), Vector([0, 1, 0]), "slope"
    elif e1[1] != 0:
        p, q, kind = Vector([0, 0, 1]), Vector([1, 0, 0]), "x-axis"
    else:
        p, q, kind = Vector([0, 0, 1]), Vector([0, 1, 0]), "y-axis"
    return EpipolarPencil(F, e1, e2, p, q, kind)


def image_point(u, field: str = "image point") -> Vector:
    """An image point as (x, y, 1): from (x, y), or from a homogeneous (x, y, w) with w != 0."""
    u = as_vector(u)
    if len(u) == 2:
        return Vector([u[0], u[1], 1])
    if len(u) != 3:
        raise TriangulationError(f"{field}: expected (x, y) or a homogeneous (x, y, w), got {len(u)} numbers")
    if u[2] == 0:
        raise TriangulationError(f"{field}: a point at infinity (w = 0) has no Euclidean distance to a line "
                                 "(seed 002 (2.22) measures image distances)")
    return u / u[2]


# =================================================================================================================
# the cost s(t) and its critical polynomial
# =================================================================================================================

def _lin(a, b) -> fmpq_poly:
    """a + b t."""
    return fmpq_poly([to_rational(a), to_rational(b)])


def line_cost_terms(L0: Vector, L1: Vector, u: Vector) -> tuple:
    """(N, D) with N = (l(t) . u)^2, D = l_1(t)^2 + l_2(t)^2 for the line l(t) = L0 + t L1 and u = (x, y, 1):
    the squared distance from u to l(t) is N/D."""
    n = _lin(L0.dot(u), L1.dot(u))
    a, b = _lin(L0[0], L1[0]), _lin(L0[1], L1[1])
    return n * n, a * a + b * b


def _limit(N: fmpq_poly, D: fmpq_poly):
    """lim_{t -> +-oo} N/D for N, D >= 0 on R (None for +oo)."""
    if N.is_zero():
        return fmpq(0)
    if N.degree() > D.degree():
        return None
    if N.degree() < D.degree():
        return fmpq(0)
    return N.coeffs()[-1] / D.coeffs()[-1]


@dataclass(frozen=True)
class CostFunction:
    """``s(t) = N1(t)/D1(t) + N2(t)/D2(t)`` on the projective line of t (values in [0, +oo])."""

    N1: fmpq_poly
    D1: fmpq_poly
    N2: fmpq_poly
    D2: fmpq_poly

    @property
    def numerator(self) -> fmpq_poly:
        """N = N1 D2 + N2 D1 (s = N / D)."""
        return self.N1 * self.D2 + self.N2 * self.D1

    @property
    def denominator(self) -> fmpq_poly:
        """D = D1 D2."""
        return self.D1 * self.D2

    def critical_polynomial(self) -> fmpq_poly:
        """g = A1 D2^2 + A2 D1^2 with A_k = N_k' D_k - N_k D_k': s'(t) = g(t) / (D1(t) D2(t))^2."""
        A1 = self.N1.derivative() * self.D1 - self.N1 * self.D1.derivative()
        A2 = self.N2.derivative() * self.D2 - self.N2 * self.D2.derivative()
        return A1 * self.D2 * self.D2 + A2 * self.D1 * self.D1

    def is_pole(self, t) -> bool:
        """s(t) = +oo: a line of the pair is the line at infinity (t rational or INF)."""
        return self.value(t) is None

    def value(self, t):
        """s(t) exactly for rational t or INF; None when s(t) = +oo."""
        if t == INF:
            a, b = _limit(self.N1, self.D1), _limit(self.N2, self.D2)
            return None if a is None or b is None else a + b
        t = to_rational(t)
        out = fmpq(0)
        for N, D in ((self.N1, self.D1), (self.N2, self.D2)):
            d = D(t)
            if d == 0:
                return None
            out += N(t) / d
        return out

    def terms(self, t) -> tuple:
        """(d(u1, lambda(t))^2, d(u2, lambda'(t))^2) exactly (None for +oo)."""
        if t == INF:
            return _limit(self.N1, self.D1), _limit(self.N2, self.D2)
        t = to_rational(t)
        return tuple(None if D(t) == 0 else N(t) / D(t) for N, D in ((self.N1, self.D1), (self.N2, self.D2)))


def cost_function(pencil: EpipolarPencil, u1, u2) -> CostFunction:
    """s(t) = d(u1, lambda(t))^2 + d(u2, lambda'(t))^2 for the pencil's parameterisation, (2.23)."""
    u1, u2 = image_point(u1, "u1"), image_point(u2, "u2")
    N1, D1 = line_cost_terms(pencil.L0, pencil.L1, u1)
    N2, D2 = line_cost_terms(pencil.M0, pencil.M1, u2)
    return CostFunction(N1, D1, N2, D2)


# --- the seed's normal form, (2.24)-(2.26) -------------------------------------------------------------------

def special_form(a, b, c, d, f, fp) -> Matrix:
    """The F of §2:4.3 with epipoles (1, 0, f), (1, 0, f'): [[f f' d, -f' c, -f' d], [-f b, a, b], [-f d, c, d]]."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    return Matrix([[f * fp * d, -fp * c, -fp * d], [-f * b, a, b], [-f * d, c, d]])


def special_cost(a, b, c, d, f, fp) -> CostFunction:
    """(2.24): s(t) = t^2 / (1 + f^2 t^2) + (c t + d)^2 / ((a t + b)^2 + f'^2 (c t + d)^2), the pencil
    lambda(t) = (0, t, 1) x (1, 0, f) with u = u' = (0, 0, 1)."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    t = fmpq_poly([0, 1])
    at_b, ct_d = _lin(b, a), _lin(d, c)
    return CostFunction(t * t, fmpq_poly([1, 0, f * f]), ct_d * ct_d, at_b * at_b + ct_d * ct_d * (fp * fp))


def special_derivative(a, b, c, d, f, fp) -> tuple:
    """(2.25) as printed, s'(t) = 2t/(1+f^2t^2)^2 - 2(ad-bc)(at+b)(ct+d)/((at+b)^2+f'^2(ct+d)^2)^2, returned as the
    pairs ((num1, den1), (num2, den2)) of the two terms."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    Q1 = fmpq_poly([1, 0, f * f])
    at_b, ct_d = _lin(b, a), _lin(d, c)
    Q2 = at_b * at_b + ct_d * ct_d * (fp * fp)
    return (fmpq_poly([0, 2]), Q1 * Q1), (-2 * (a * d - b * c) * at_b * ct_d, Q2 * Q2)


def polynomial_2_26(a, b, c, d, f, fp) -> fmpq_poly:
    """(2.26) as printed: f(t) = t((at+b)^2 + f'^2(ct+d)^2)^2 - (ad-bc)(1+f^2t^2)^2(at+b)(ct+d)."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    t = fmpq_poly([0, 1])
    at_b, ct_d = _lin(b, a), _lin(d, c)
    Q1 = fmpq_poly([1, 0, f * f])
    Q2 = at_b * at_b + ct_d * ct_d * (fp * fp)
    return t * Q2 * Q2 - (a * d - b * c) * Q1 * Q1 * at_b * ct_d


def special_cost_at_infinity(a, b, c, d, f, fp):
    """lim s(t), t -> oo, for (2.24): 1/f^2 + c^2/(a^2 + f'^2 c^2); None (+oo) when f = 0."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    if f == 0 or a * a + fp * fp * c * c == 0:
        return None
    return 1 / (f * f) + c * c / (a * a + fp * fp * c * c)


# =================================================================================================================
# critical points and the landscape of s over the projective line
# =================================================================================================================

@dataclass
class CriticalPoint:
    """A critical point of s on the projective line: ``t`` a :class:`RealRoot` of g or ``INF``; ``kind`` one of
    "min", "max", "inflection" (g does not change sign), "pole" (s = +oo there, a maximum of s); ``multiplicity``
    of t as a root of g (for INF: 6 - deg g, g read as a binary sextic; 0 when oo is not critical)."""

    t: object
    kind: str
    multiplicity: int

    @property
    def is_infinity(self) -> bool:
        return self.t == INF

    def t_interval(self) -> tuple:
        return (self.t.lo, self.t.hi) if isinstance(self.t, RealRoot) else (INF, INF)


@dataclass
class Landscape:
    """The critical points of s over R u {oo}, in ascending t with oo last (oo listed whenever it is an
    extremum, a pole or a root of the sextic g); ``constant`` when g = 0 (s constant)."""

    cost: CostFunction
    g: fmpq_poly
    points: list
    constant: bool = False
    #: the sign of g (= of s') for t beyond every real root, on the +oo and -oo sides
    sign_plus: int = 0
    sign_minus: int = 0

    @property
    def minima(self) -> list:
        return [p for p in self.points if p.kind == "min"]

    @property
    def maxima(self) -> list:
        return [p for p in self.points if p.kind in ("max", "pole")]

    @property
    def local_minima(self):
        """The number of local minima of s over the projective line (None when s is constant)."""
        return None if self.constant else len(self.minima)


def _kind(left: int, right: int) -> str:
    if left < 0 < right:
        return "min"
    if left > 0 > right:
        return "max"
    return "inflection"


def landscape(cost: CostFunction) -> Landscape:
    """Every critical point of s on the projective line, classified exactly (module docstring)."""
    g = cost.critical_polynomial()
    if g.is_zero():
        return Landscape(cost, g, [], constant=True)
    roots = real_roots(g)
    seps = separators(roots)
    sg = [(x > 0) - (x < 0) for x in (g(s) for s in seps)]
    points = []
    for k, (r, m) in enumerate(roots):
        if r.is_rational and cost.is_pole(r.value):
            kind = "pole"
        else:
            kind = _kind(sg[k], sg[k + 1])
        points.append(CriticalPoint(r, kind, m))
    plus, minus = sg[-1], sg[0]
    mult_inf = 6 - g.degree()
    if cost.is_pole(INF):
        points.append(CriticalPoint(INF, "pole", mult_inf))
    else:
        kind = _kind(plus, minus)  # before oo: t -> +oo; after oo: t from -oo
        if kind != "inflection" or mult_inf > 0:
            points.append(CriticalPoint(INF, kind, mult_inf))
    return Landscape(cost, g, points, sign_plus=plus, sign_minus=minus)


# =================================================================================================================
# the certified global minimum
# =================================================================================================================

def _enclose_cost(cost: CostFunction, p: CriticalPoint, bits: int) -> tuple:
    if p.t == INF:
        v = cost.value(INF)
        return v, v
    return enclose(cost.numerator, cost.denominator, p.t, bits)


def _equal_costs(cost: CostFunction, a: CriticalPoint, b: CriticalPoint) -> bool:
    """s(a) == s(b), exactly."""
    N, D = cost.numerator, cost.denominator
    if a.t == INF or b.t == INF:
        other = b if a.t == INF else a
        v = cost.value(INF)
        if other.t == INF:
            return True
        r = other.t
        if r.is_rational:
            return cost.value(r.value) == v
        return ((N - D * v) % fmpq_poly(r.poly)).is_zero()
    return values_equal(a.t, b.t, N, D)


@dataclass
class GlobalMinimum:
    """The global minimum of s: ``minimizers`` (the tied global minimizers, usually one; ascending t, oo last),
    ``cost`` a rational interval (lo, hi) containing min s (lo == hi when the minimum is rational),
    ``tie_proofs`` the pairs proved equal exactly, ``bits`` the final working precision."""

    minimizers: list
    cost: tuple
    bits: int
    exact_comparisons: int = 0

    @property
    def t(self):
        return self.minimizers[0].t


def _width_ok(lo: fmpq, hi: fmpq, rel_width) -> bool:
    if rel_width is None:
        return True
    return hi - lo <= rel_width * max(fmpq(1), abs(lo), abs(hi))


def global_minimum(land: Landscape, rel_width=REL_WIDTH) -> GlobalMinimum:
    """The certified global minimum of s over the projective line (module docstring).  ``rel_width=None``
    stops as soon as the minimizer is certified (the cost interval is then as wide as that needed)."""
    if land.constant:
        raise ValueError("s is constant: every t is a global minimizer")
    cands = land.minima
    cost = land.cost
    equal: set = set()
    unequal: set = set()
    exact = 0
    bits = 64
    while True:
        encl = [_enclose_cost(cost, c, bits) for c in cands]
        best = min(range(len(cands)), key=lambda i: encl[i][1])
        contenders = [i for i in range(len(cands)) if encl[i][0] <= encl[best][1]]
        undecided = [i for i in contenders if i != best and (best, i) not in equal and (i, best) not in equal]
        if not undecided:
            lo = max(encl[i][0] for i in contenders)
            hi = min(encl[i][1] for i in contenders)
            if _width_ok(lo, hi, rel_width):
                return GlobalMinimum([cands[i] for i in contenders], (lo, hi), bits, exact)
        elif bits >= EXACT_AFTER_BITS:
            for i in undecided:
                key = (min(best, i), max(best, i))
                if key in unequal:
                    continue
                exact += 1
                if _equal_costs(cost, cands[best], cands[i]):
                    equal.add(key)
                    equal.add((key[1], key[0]))
                else:
                    unequal.add(key)
        bits *= 2


# =================================================================================================================
# the optimal correction: corrected points, degenerate configurations
# =================================================================================================================

def foot_polynomials(L0: Vector, L1: Vector, u: Vector) -> tuple:
    """Homogeneous (X, Y, W) of the foot of the perpendicular from u = (x, y, 1) to l(t) = L0 + t L1:
    X = l2^2 x - l1 l2 y - l1 l3, Y = l1^2 y - l1 l2 x - l2 l3, W = l1^2 + l2^2 (polynomials in t)."""
    l1, l2, l3 = (_lin(L0[i], L1[i]) for i in range(3))
    x, y = u[0], u[1]
    return (l2 * l2 * x - l1 * l2 * y - l1 * l3, l1 * l1 * y - l1 * l2 * x - l2 * l3, l1 * l1 + l2 * l2)


def _foot_exact(l: Vector, u: Vector) -> Vector:
    """The foot of the perpendicular from u = (x, y, 1) onto the (finite) line l, as (x, y)."""
    n2 = l[0] * l[0] + l[1] * l[1]
    k = l.dot(u) / n2
    return Vector([u[0] - k * l[0], u[1] - k * l[1]])


@dataclass
class OptimalCorrection:
    """The certified solution of (2.22) for one correspondence.

    ``cost``: rational interval (lo, hi) containing the minimum; ``t``: the optimal pencil parameter (a
    :class:`RealRoot` or ``INF``), ``minimizers`` all tied optimal parameters; ``corrected``: ((x1, y1), (x2, y2))
    as rational intervals per coordinate (lo == hi when exact); ``local_minima``: the number of local minima of
    s over the projective line (None when s is constant); ``degenerate``: None, "first point at the epipole",
    "second point at the epipole", "both points at the epipoles" or "constant cost"."""

    F: Matrix
    u1: Vector
    u2: Vector
    pencil: EpipolarPencil
    cost_function: CostFunction
    landscape: Landscape | None
    minimum: GlobalMinimum | None
    cost: tuple
    t: object
    corrected: tuple
    local_minima: object
    degenerate: str | None = None
    minimizers: list = field(default_factory=list)

    @property
    def t_interval(self):
        if self.t == INF:
            return INF
        if isinstance(self.t, RealRoot):
            return (self.t.lo, self.t.hi)
        return (self.t, self.t)

    @property
    def is_exact(self) -> bool:
        return self.t == INF or not isinstance(self.t, RealRoot) or self.t.is_rational


def _at_epipole(u: Vector, e: Vector) -> bool:
    return e[2] != 0 and u[0] == e[0] / e[2] and u[1] == e[1] / e[2]


def _corrected_at(pencil: EpipolarPencil, u1: Vector, u2: Vector, t, rel_width) -> tuple:
    """((x1, y1), (x2, y2)) as rational intervals: exact at a rational t or oo, Arb enclosures otherwise."""
    if t == INF or (isinstance(t, RealRoot) and t.is_rational) or not isinstance(t, RealRoot):
        tv = INF if t == INF else (t.value if isinstance(t, RealRoot) else t)
        a, b = _foot_exact(pencil.line1(tv), u1), _foot_exact(pencil.line2(tv), u2)
        return tuple(tuple((x, x) for x in v) for v in (a, b))
    out = []
    for L0, L1, u in ((pencil.L0, pencil.L1, u1), (pencil.M0, pencil.M1, u2)):
        X, Y, W = foot_polynomials(L0, L1, u)
        out.append(tuple(_enclose_to_width(P, W, t, rel_width) for P in (X, Y)))
    return tuple(out)


def _enclose_to_width(num, den, r: RealRoot, rel_width) -> tuple:
    bits = 64
    while True:
        lo, hi = enclose(num, den, r, bits)
        if _width_ok(lo, hi, rel_width if rel_width is not None else fmpq(1, 2 ** 40)):
            return lo, hi
        bits *= 2


def optimal_correction(F, u1, u2, rel_width=REL_WIDTH) -> OptimalCorrection:
    """The certified optimum of (2.22) for F (u2^T F u1 = 0) and the measured points u1, u2 ((x, y) or
    homogeneous with w != 0).  ``rel_width``: the relative width of the cost interval (None: only certify the
    minimizer; the corrected points are then enclosed to 2^-40 relative)."""
    pencil = epipolar_pencil(F)
    u1, u2 = image_point(u1, "u1"), image_point(u2, "u2")
    cost = cost_function(pencil, u1, u2)
    at1, at2 = _at_epipole(u1, pencil.e1), _at_epipole(u2, pencil.e2)
    land = landscape(cost)
    if land.constant:
        t0 = next(fmpq(k) for k in range(3) if not cost.is_pole(k))
        v = cost.value(t0)
        degenerate = "both points at the epipoles" if at1 and at2 else "constant cost"
        corrected = ((tuple((x, x) for x in u1[:2])), tuple((x, x) for x in u2[:2])) if at1 and at2 else \
            _corrected_at(pencil, u1, u2, t0, rel_width)
        return OptimalCorrection(pencil.F, u1, u2, pencil, cost, land, None, (v, v), t0, corrected, None,
                                 degenerate, [t0])
    gm = global_minimum(land, rel_width)
    t = gm.t
    degenerate = "first point at the epipole" if at1 else ("second point at the epipole" if at2 else None)
    corrected = _corrected_at(pencil, u1, u2, t, rel_width)
    return OptimalCorrection(pencil.F, u1, u2, pencil, cost, land, gm, gm.cost, t, corrected, land.local_minima,
                             degenerate, [m.t for m in gm.minimizers])


# =================================================================================================================
# the triangulated point (cameras given)
# =================================================================================================================

def _det3(rows: list):
    (a, b, c), (d, e, f), (g, h, i) = rows
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)


def _plane(P: Camera, line: list) -> list:
    """P^T l for a line l of polynomials: the plane through the centre of P that projects onto l."""
    M = P.matrix
    return [sum((line[i] * M[i, j] for i in range(3)), fmpq_poly([0])) for j in range(4)]


def _perpendicular_through(foot: tuple, line: list) -> list:
    """The line through the homogeneous point foot = (X, Y, W) with direction normal to ``line`` (l1, l2, l3):
    foot x (l1, l2, 0)."""
    X, Y, W = foot
    l1, l2 = line[0], line[1]
    zero = fmpq_poly([0])
    return [Y * zero - W * l2, W * l1 - X * zero, X * l2 - Y * l1]


def triangulation_polynomials(P1, P2, pencil: EpipolarPencil, u1: Vector, u2: Vector) -> list:
    """X(t), a 4-vector of polynomials: the intersection of the epipolar plane P1^T lambda(t) with the planes
    P1^T mu1(t), P2^T mu2(t), mu_k the line through the corrected point x_k(t) perpendicular to its epipolar line.
    For the corrected pair the two rays meet, and X(t) is their intersection (X_j = det[pi0; pi1; pi2; e_j]);
    X(t) = 0 exactly when both corrected points are the epipoles (the rays are the baseline)."""
    P1, P2 = as_camera(P1), as_camera(P2)
    lam = [_lin(pencil.L0[i], pencil.L1[i]) for i in range(3)]
    lam2 = [_lin(pencil.M0[i], pencil.M1[i]) for i in range(3)]
    mu1 = _perpendicular_through(foot_polynomials(pencil.L0, pencil.L1, u1), lam)
    mu2 = _perpendicular_through(foot_polynomials(pencil.M0, pencil.M1, u2), lam2)
    pi = [_plane(P1, lam), _plane(P1, mu1), _plane(P2, mu2)]
    X = []
    for j in range(4):
        cols = [k for k in range(4) if k != j]
        minor = _det3([[row[k] for k in cols] for row in pi])
        X.append(minor if (3 + j) % 2 == 0 else -minor)
    return X


def _leading(p: fmpq_poly, deg: int) -> fmpq:
    c = p.coeffs()
    return c[deg] if len(c) > deg else fmpq(0)


@dataclass
class TriangulatedPoint:
    """The space point of the optimal correction: ``point`` its homogeneous coordinates as rational intervals,
    scaled so that the last coordinate is 1 (finite point) or, at infinity, the first nonzero one is 1; None when
    undetermined (both corrected points at the epipoles).  ``in_front[k]``: the point is in front of camera k
    (seed 000 eq. (2): sign(n_A^T X) sign(X_4) > 0), None where that is undefined (a camera centre, a point on a
    principal plane or at infinity, a camera at infinity).  ``exact``: the point is rational."""

    point: list | None
    in_front: list
    exact: bool
    at_infinity: bool = False


def triangulated_point(P1, P2, corr: OptimalCorrection, rel_width=REL_WIDTH) -> TriangulatedPoint:
    """The space point X whose images are the corrected points of ``corr`` (cameras P1, P2 with
    F(P1, P2) = corr.F up to scale)."""
    P1, P2 = as_camera(P1), as_camera(P2)
    if corr.degenerate == "both points at the epipoles":
        return TriangulatedPoint(None, [None, None], False)
    X = triangulation_polynomials(P1, P2, corr.pencil, corr.u1, corr.u2)
    t = corr.t
    if t == INF:
        deg = max(p.degree() for p in X)
        return _rational_point(P1, P2, Vector([_leading(p, deg) for p in X]))
    if not isinstance(t, RealRoot):
        return _rational_point(P1, P2, Vector([p(to_rational(t)) for p in X]))
    if t.is_rational:
        return _rational_point(P1, P2, Vector([p(t.value) for p in X]))
    signs = [sign_at(p, t) for p in X]
    if all(s == 0 for s in signs):
        return TriangulatedPoint(None, [None, None], False)
    k = 3 if signs[3] != 0 else next(i for i in range(4) if signs[i] != 0)
    coords = [(fmpq(1), fmpq(1)) if i == k else _enclose_to_width(X[i], X[k], t, rel_width) for i in range(4)]
    in_front = []
    for P in (P1, P2):
        if not P.is_finite or signs[3] == 0:
            in_front.append(None)
            continue
        n = P.principal_ray
        depth = sum((X[i] * n[i] for i in range(4)), fmpq_poly([0])) * X[3]
        s = sign_at(depth, t)
        in_front.append(None if s == 0 else s > 0)
    return TriangulatedPoint(coords, in_front, False, at_infinity=signs[3] == 0)


def _rational_point(P1: Camera, P2: Camera, X: Vector) -> TriangulatedPoint:
    if X.is_zero():
        return TriangulatedPoint(None, [None, None], True)
    k = 3 if X[3] != 0 else next(i for i in range(4) if X[i] != 0)
    Xn = X / X[k]
    in_front = []
    for P in (P1, P2):
        if not P.is_finite or X[3] == 0:
            in_front.append(None)
            continue
        try:
            s = P.depth_sign(Xn)
        except PointError:
            s = 0
        in_front.append(None if s == 0 else s > 0)
    return TriangulatedPoint([(x, x) for x in Xn], in_front, True, at_infinity=X[3] == 0)
