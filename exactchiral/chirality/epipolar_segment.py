"""Chirality clips epipolar lines (seed 000 Example 2, Figs. 6-7): for two cameras A_1, A_2 and an image point p_1,
the exact set of points of the epipolar line of p_1 in image 2 that can be chiral matches.

Parametrisation of the epipolar line l = F p_1 (seed 002 convention, ``u_2^T F u_1 = 0``): with
v = (l_2, -l_1, 0) (the line's point at infinity) and o = (-l_1 l_3, -l_2 l_3, l_1^2 + l_2^2) / (l_1^2 + l_2^2)
(the foot of the perpendicular from the origin, a finite point of l), every point of l is p(s) = o + s v,
s in R, or v itself (s = infinity).  (If l is the line at infinity, o and v are two points of it and "s = infinity"
is just v.)  Subsets of l are unions of :class:`Arc` s, each running from ``start`` to ``end`` in the direction of
increasing s, passing through s = infinity when ``through_infinity``.

Three sets, all exact (:func:`chiral_epipolar_segment`):

* ``matches`` — {p_2 : (p_1, p_2) in X_A}: p_2 = A_2 q with q on the preimage ray R = {q : A_1 q ~ p_1} =
  span(c_1, (G_1^{-1} p_1, 0)), q in D_A and q != c_1 (D_A route: Definition 1 through the cone Q, D_A != {});
* ``closure`` — {p_2 : (p_1, p_2) in the closure of X_A} (the solid segment of Figs. 6-7): the matches, plus the
  epipole e_21 exactly when (p_1, e_21) in E_1 is in the closure (decided by
  :func:`exactchiral.chirality.joint_image.decide_chiral_closure`);
* ``open`` — the strict set: p_2 = A_2 q with q finite of positive depth in both cameras (an open arc).

and, independently, ``c_region`` — {p_2 on l : (p_1, p_2) in C_A} from Definition 4's three polynomials restricted to
l (quadratic binary forms in (1 : s)), with their real roots computed exactly (rational, or in Q(sqrt d);
sympy renders them).  By Lemma 1 (7), Lemma 8 and Theorem 5 (10) for m = 2, c_region and closure differ at most
at e_21; ``consistent`` records that this comparison passed.  (On the epipolar line the quadratic inequality
factors: with q = alpha c_1 + beta (a_1, 0) one finds (a_1 x a_2)^T (b_12 x a_2) = alpha beta |a_1 x b_12|^2, so in
practice the endpoints are rational; the Q(sqrt d) arithmetic is used and tested all the same.)

Observation: the closure never passes *through* the line's point at infinity except in degenerate cases (it may
end there).  The points at infinity of image 2 are images of points of L_2, and along the ray R the class of
D_A ∩ R is P(K) with K = {n_l^T q >= 0 for all l}; crossing L_2 (n_2^T q changes sign) inside K ∪ -K forces every
other form to vanish at the crossing point too.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from math import isqrt

from flint import fmpq

from ..errors import CertificateFormatError, InputError, PointError
from ..geometry import Arrangement, as_camera
from ..numbers import Vector, projectively_equal
from ..parse import certificate_vector
from . import joint_image as ji
from .domain import forms, nonempty

__all__ = ["QNum", "P1Point", "Arc", "EpipolarSegment", "chiral_epipolar_segment", "degrees_on_chart",
           "arcs_from_predicate", "binary_form_roots", "check_epipolar_segment"]


# ---------------------------------------------------------------------------------------------------------------
# exact numbers a + b sqrt(d) (a, b, d rational, d >= 0)
# ---------------------------------------------------------------------------------------------------------------

def _q(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, fmpq):
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def _sign_1(R: Fraction, S: Fraction, g: Fraction) -> int:
    """sign(R + S sqrt(g)), g >= 0."""
    if S == 0 or g == 0:
        return _sign(R)
    if R == 0 or _sign(R) == _sign(S):
        return _sign(S) if R == 0 else _sign(R)
    c = R * R - S * S * g
    return _sign(R) * _sign(c)


def _sign_2(r: Fraction, b1: Fraction, d1: Fraction, b2: Fraction, d2: Fraction) -> int:
    """sign(r + b1 sqrt(d1) + b2 sqrt(d2)), d1, d2 >= 0 (exact): first the sign t of T = b1 sqrt(d1) + b2 sqrt(d2),
    then, if r and T have opposite signs, the sign of r^2 - T^2 = (r^2 - b1^2 d1 - b2^2 d2) - 2 b1 b2 sqrt(d1 d2)."""
    if b1 == 0 or d1 == 0:
        return _sign_1(r, b2, d2)
    if b2 == 0 or d2 == 0:
        return _sign_1(r, b1, d1)
    if _sign(b1) == _sign(b2):
        t = _sign(b1)
    else:
        c = b1 * b1 * d1 - b2 * b2 * d2
        t = _sign(b1) if c > 0 else (_sign(b2) if c < 0 else 0)
    if t == 0:
        return _sign(r)
    if r == 0 or _sign(r) == t:
        return t
    c = _sign_1(r * r - b1 * b1 * d1 - b2 * b2 * d2, -2 * b1 * b2, d1 * d2)
    return _sign(r) if c > 0 else (t if c < 0 else 0)


@dataclass(frozen=True)
class QNum:
    """a + b sqrt(d), exact (a, b, d rational, d >= 0); ordered exactly, also across different d."""

    a: Fraction
    b: Fraction = Fraction(0)
    d: Fraction = Fraction(0)

    @staticmethod
    def rational(x) -> "QNum":
        return QNum(_q(x))

    @property
    def is_rational(self) -> bool:
        return self.b == 0 or self.d == 0 or _is_square(self.d)

    def _norm(self):
        if self.b != 0 and self.d != 0 and _is_square(self.d):
            return QNum(self.a + self.b * _sqrt_rat(self.d))
        return self

    def sign(self) -> int:
        return _sign_1(self.a, self.b, self.d)

    def cmp(self, other: "QNum") -> int:
        return _sign_2(self.a - other.a, self.b, self.d, -other.b, other.d)

    def __lt__(self, other):
        return self.cmp(other) < 0

    def __eq__(self, other):
        return isinstance(other, QNum) and self.cmp(other) == 0

    def __hash__(self):
        n = self._norm()
        return hash((n.a, n.b, n.d)) if not (n.b == 0 or n.d == 0) else hash(n.a)

    def to_sympy(self):
        import sympy as sp

        R = lambda x: sp.Rational(x.numerator, x.denominator)  # noqa: E731
        return sp.nsimplify(R(self.a)) + R(self.b) * sp.sqrt(R(self.d))

    def bounds(self, k: int) -> tuple:
        """Rationals lo <= self <= hi with hi - lo <= |b| 2^-k (exact, integer square roots)."""
        if self.b == 0 or self.d == 0:
            return self.a, self.a
        P, Q = self.d.numerator, self.d.denominator
        N = 2 ** k
        r = isqrt(N * N * P * Q)
        lo_s, hi_s = Fraction(r, N * Q), Fraction(r + 1, N * Q)
        if self.b > 0:
            return self.a + self.b * lo_s, self.a + self.b * hi_s
        return self.a + self.b * hi_s, self.a + self.b * lo_s


def _is_square(x: Fraction) -> bool:
    return x >= 0 and isqrt(x.numerator) ** 2 == x.numerator and isqrt(x.denominator) ** 2 == x.denominator


def _sqrt_rat(x: Fraction) -> Fraction:
    return Fraction(isqrt(x.numerator), isqrt(x.denominator))


def _between(x: QNum, y: QNum) -> Fraction:
    """A rational strictly between x < y."""
    k = 4
    while True:
        xl, xh = x.bounds(k)
        yl, yh = y.bounds(k)
        if xh < yl:
            return (xh + yl) / 2
        k *= 2


def binary_form_roots(coeffs) -> list:
    """The real roots s (as :class:`QNum`) of c_0 + c_1 s + ... + c_n s^n, n <= 2 (coefficients rational); an
    identically zero form has no roots listed (callers treat it as zero everywhere)."""
    c = [_q(x) for x in coeffs] + [Fraction(0)] * (3 - len(coeffs))
    c0, c1, c2 = c[:3]
    if c2 != 0:
        disc = c1 * c1 - 4 * c0 * c2
        if disc < 0:
            return []
        if disc == 0:
            return [QNum(-c1 / (2 * c2))]
        if _is_square(disc):
            r = _sqrt_rat(disc)
            return sorted([QNum((-c1 - r) / (2 * c2)), QNum((-c1 + r) / (2 * c2))])
        return sorted([QNum(-c1 / (2 * c2), -1 / (2 * c2) if c2 > 0 else 1 / (2 * c2), disc),
                       QNum(-c1 / (2 * c2), 1 / (2 * c2) if c2 > 0 else -1 / (2 * c2), disc)])
    if c1 != 0:
        return [QNum(-c0 / c1)]
    return []


def _eval_sign(coeffs, s) -> int:
    """sign of the binary form sum c_k tau^(n-k) sigma^k ... evaluated at (tau, sigma) = (1, s) for finite s, and at
    (0, 1) for s = None (infinity): the coefficient of the top degree ``deg`` (coefficients given up to deg)."""
    c = [_q(x) for x in coeffs]
    if s is None:
        return _sign(c[-1])
    a, b, d = s.a, s.b, s.d
    # value = sum c_k s^k with s = a + b sqrt(d): accumulate (x + y sqrt d)
    x, y = Fraction(0), Fraction(0)
    px, py = Fraction(1), Fraction(0)
    for ck in c:
        x, y = x + ck * px, y + ck * py
        px, py = px * a + py * b * d, px * b + py * a
    return _sign_1(x, y, d)


# ---------------------------------------------------------------------------------------------------------------
# points and arcs of the projective line l
# ---------------------------------------------------------------------------------------------------------------

def _rat_json(x: Fraction):
    return x.numerator if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _squarefree(d: Fraction) -> tuple:
    """(k, r) with sqrt(d) = k sqrt(r), k rational and r a squarefree integer (square factors up to 10^4 pulled
    out; a larger square factor would stay inside r, still exact)."""
    n = d.numerator * d.denominator  # sqrt(p/q) = sqrt(p q) / q
    k = Fraction(1, d.denominator)
    f = 2
    while f * f <= n and f <= 10_000:
        while n % (f * f) == 0:
            n //= f * f
            k *= f
        f += 1
    return k, Fraction(n)


def _qnum_json(x: "QNum"):
    """The JSON number form of a + b sqrt(d): an int or "p/q" when rational, else {"a", "b", "sqrt"} with the
    radicand a squarefree integer."""
    x = x._norm()
    if x.b == 0 or x.d == 0:
        return _rat_json(x.a)
    k, r = _squarefree(x.d)
    return {"a": _rat_json(x.a), "b": _rat_json(x.b * k), "sqrt": _rat_json(r)}


@dataclass(frozen=True)
class P1Point:
    """A point of the epipolar line: parameter ``s`` (a :class:`QNum`, or None for s = infinity) and its image
    coordinates o + s v (or v), exact (sympy)."""

    s: QNum | None
    o: tuple = field(repr=False, default=())
    v: tuple = field(repr=False, default=())

    def point(self):
        import sympy as sp

        R = lambda x: sp.Rational(x.numerator, x.denominator)  # noqa: E731
        o = [R(_q(x)) for x in self.o]
        v = [R(_q(x)) for x in self.v]
        if self.s is None:
            return v
        s = self.s.to_sympy()
        pt = [sp.nsimplify(o[k] + s * v[k]) for k in range(3)]
        if pt[2] != 0:
            pt = [sp.simplify(x / pt[2]) for x in pt]
        return pt

    def point_list(self) -> list:
        """Coordinates as Python numbers when rational (ints where integral), else sympy expressions."""
        out = []
        for x in self.point():
            if x.is_Rational:
                out.append(int(x) if x.q == 1 else Fraction(int(x.p), int(x.q)))
            else:
                out.append(x)
        return out

    def coordinates(self) -> list:
        """The point as exact numbers a + b sqrt(d) (:class:`QNum`), dehomogenised (third coordinate 1) when that
        coordinate is nonzero, else the direction v of the point at infinity (s = inf) or o + s v as it is."""
        if self.s is None:
            return [QNum(_q(x)) for x in self.v]
        a, b, d = self.s.a, self.s.b, self.s.d
        xs = [(_q(o) + a * _q(v), b * _q(v)) for o, v in zip(self.o, self.v)]  # x + y sqrt d
        z, w = xs[2]
        if z == 0 and (w == 0 or d == 0):
            return [QNum(x, y, d)._norm() for x, y in xs]
        den = z * z - w * w * d  # (x + y r) / (z + w r) = (x + y r)(z - w r) / (z^2 - w^2 d)
        if den == 0:  # z + w sqrt d = 0 with d a square: rational, handled by _norm before
            return [QNum(x, y, d)._norm() for x, y in xs]
        return [QNum((x * z - y * w * d) / den, (y * z - x * w) / den, d)._norm() for x, y in xs]

    def to_json(self) -> dict:
        """``{"s": ..., "point": [...]}``: the parameter (``"inf"`` for the point at infinity of the line) and the
        coordinates, each a JSON number form of the package — an integer or ``"p/q"`` when rational, otherwise
        ``{"a": ..., "b": ..., "sqrt": d}`` for a + b sqrt(d) (a, b, d rational)."""
        return {"s": "inf" if self.s is None else _qnum_json(self.s),
                "point": [_qnum_json(x) for x in self.coordinates()]}


@dataclass(frozen=True)
class Arc:
    """A connected subset of the epipolar line, a projective line parametrised by s in R ∪ {inf} through
    p(s) = o + s v (the segment's ``parametrisation``): ``kind`` "arc" runs from ``start`` to ``end`` in the
    direction of increasing s — if ``through_infinity`` it passes s = inf (the line's point at infinity v), i.e.
    it is {s >= start} ∪ {inf} ∪ {s <= end}, otherwise it is the interval between them; ``closed`` = (whether
    ``start`` belongs to it, whether ``end`` does).  "point": start = end, closed (True, True); "line": the whole
    line.  An "arc" whose start and end coincide is the line less that point ``closed`` (False, False) through
    infinity, the whole line (True, True) through infinity, the point (True, True) or empty (False, False)
    otherwise; with one end closed and the other open it would both hold and not hold the point.  An arc that
    starts or ends at s = infinity cannot also pass it.  Both are refused (:meth:`contains` raises
    :class:`~exactchiral.errors.InputError`, the checker a :class:`~exactchiral.errors.CertificateFormatError`):
    read either way, they would mean two different sets."""

    kind: str
    start: P1Point | None
    end: P1Point | None
    closed: tuple
    through_infinity: bool = False

    def contains(self, point, line=None) -> bool:
        """Is the point of P^2 (a homogeneous 3-vector, or an affine (x, y)) in this arc?  Exact.

        The parameter s of the point (point ~ o + s v, or v itself for s = infinity) is compared with the ends'
        parameters in the arc's direction of increasing s (through s = infinity iff ``through_infinity``), each
        end counting only when ``closed`` says so.  A point off the arc's line is not in the arc.  An arc of kind
        "line" carries no coordinates: pass ``line`` (the line's 3-vector, e.g. ``EpipolarSegment.line``) to
        exclude points off it; without it every point is taken to lie on the line."""
        from ..numbers import Matrix, as_vector

        p = as_vector(point)
        if len(p) == 2:
            p = Vector([p[0], p[1], 1])
        if len(p) != 3 or p.is_zero():
            raise PointError("a point of P^2 is a nonzero homogeneous 3-vector (or an affine (x, y))")
        if line is not None and as_vector(line).dot(p) != 0:
            return False
        if self.kind == "line":
            return True
        o, v = Vector(self.start.o), Vector(self.start.v)
        if Matrix.from_rows([o, v, p]).det() != 0:
            return False
        s = _s_of(p, o, v)
        lo, hi = self.start.s, self.end.s
        problem = _ill_formed(self.kind, lo, hi, self.closed, self.through_infinity)
        if problem:
            raise InputError(f"this arc {problem}")
        if self.kind == "point":
            return (s is None and lo is None) or (s is not None and lo is not None and s == lo)
        c0, c1 = self.closed
        if s is None:  # the line's point at infinity
            return self.through_infinity or (lo is None and c0) or (hi is None and c1)
        if lo is not None and s == lo:
            return c0
        if hi is not None and s == hi:
            return c1
        above, below = lo is None or lo < s, hi is None or s < hi
        return (above or below) if self.through_infinity else (above and below)

    def to_json(self) -> dict:
        if self.kind == "line":
            return {"from": None, "to": None, "closed": [True, True], "kind": "line", "through_infinity": True}
        return {"from": self.start.to_json(), "to": self.end.to_json(), "closed": list(self.closed),
                "kind": self.kind, "through_infinity": self.through_infinity}


def _ill_formed(kind: str, a, b, closed: tuple, through_infinity: bool) -> str:
    """Why an arc with end parameters a, b (numbers, None for infinity) reads two ways (:class:`Arc`), or ""."""
    if kind != "arc":
        return ""
    if (a is None) == (b is None) and (a is None or a == b) and closed[0] != closed[1]:
        return "starts and ends at one point, closed at one end and open at the other"
    if through_infinity and (a is None or b is None):
        return "passes s = infinity while starting or ending there"
    return ""


def arcs_from_predicate(pred, critical: list, o=(), v=()) -> tuple:
    """The subset {s in R ∪ {inf} : pred(s)} as arcs, given that pred is constant on each open interval between
    consecutive points of ``critical`` ∪ {inf} (sorted QNums).  Returns (arcs, cells) with cells the list of
    (element, value) around the circle (for comparisons)."""
    crit = _sorted_unique(critical)
    cells = []  # ("pt", s) or ("iv", lo, hi) with lo/hi QNum or None (= infinity)
    if not crit:
        cells = [("iv", None, None), ("pt", None)]
    else:
        for k, c in enumerate(crit):
            cells.append(("pt", c))
            cells.append(("iv", c, crit[k + 1] if k + 1 < len(crit) else None))
        cells.append(("pt", None))
        cells.append(("iv", None, crit[0]))
    vals = []
    for cell in cells:
        if cell[0] == "pt":
            vals.append(pred(cell[1]))
        else:
            lo, hi = cell[1], cell[2]
            if lo is None and hi is None:
                s = Fraction(0)
            elif lo is None:
                s = Fraction(int(hi.bounds(4)[0]) - 2)
            elif hi is None:
                s = Fraction(int(lo.bounds(4)[1]) + 2)
            else:
                s = _between(lo, hi)
            vals.append(pred(QNum(s)))
    n = len(cells)
    if all(vals):
        return [Arc("line", None, None, (True, True), True)], list(zip(cells, vals))
    # rotate so that cells[0] is False
    k0 = vals.index(False)
    order = list(range(k0, n)) + list(range(k0))
    arcs = []
    run = []
    for idx in order + [k0]:
        if vals[idx]:
            run.append(idx)
        elif run:
            arcs.append(_run_to_arc(run, cells, o, v))
            run = []
    return arcs, list(zip(cells, vals))


def _sorted_unique(xs: list) -> list:
    """Sorted by exact comparison, duplicates (equal values in different representations) removed."""
    from functools import cmp_to_key

    out = []
    for x in sorted(xs, key=cmp_to_key(lambda a, b: a.cmp(b))):
        if not out or out[-1].cmp(x) != 0:
            out.append(x)
    return out


def _run_to_arc(run, cells, o, v) -> Arc:
    first, last = cells[run[0]], cells[run[-1]]
    if len(run) == 1 and first[0] == "pt":
        p = P1Point(first[1], o, v)
        return Arc("point", p, p, (True, True))
    if first[0] == "pt":
        start, c0 = P1Point(first[1], o, v), True
    else:
        start, c0 = P1Point(first[1], o, v), False
    if last[0] == "pt":
        end, c1 = P1Point(last[1], o, v), True
    else:
        end, c1 = P1Point(last[2], o, v), False
    thru = any(cells[i][0] == "pt" and cells[i][1] is None for i in run[1:-1])
    return Arc("arc", start, end, (c0, c1), thru)


# ---------------------------------------------------------------------------------------------------------------
# the epipolar segment
# ---------------------------------------------------------------------------------------------------------------

@dataclass
class EpipolarSegment:
    """See the module docstring.  ``line``: l (image 2); ``o``, ``v``: the parametrisation p(s) = o + s v;
    ``epipole``: e_21 with its parameter ``epipole_s`` (None = infinity); ``closure``, ``matches``, ``open``,
    ``c_region``: lists of :class:`Arc`; ``epipole_in_closure``; ``consistent``: C_A route and D_A route agree
    off e_21 (and C_A contains e_21 when the closure does)."""

    p1: Vector
    line: Vector
    o: Vector
    v: Vector
    epipole: Vector
    epipole_s: QNum | None
    closure: list
    matches: list
    open: list
    c_region: list
    epipole_in_closure: bool
    consistent: bool
    domain_nonempty: bool

    def to_json(self) -> dict:
        return {"p1": [str(x) for x in self.p1], "line": [str(x) for x in self.line],
                "parametrisation": {"o": [str(x) for x in self.o], "v": [str(x) for x in self.v],
                                    "point": "o + s v (s = infinity: v)"},
                "epipole_e21": [str(x) for x in self.epipole], "epipole_in_closure": self.epipole_in_closure,
                "closure": [a.to_json() for a in self.closure], "matches": [a.to_json() for a in self.matches],
                "open": [a.to_json() for a in self.open], "c_region": [a.to_json() for a in self.c_region],
                "consistent": self.consistent, "domain_nonempty": self.domain_nonempty}


def _canonical(x: Vector) -> Vector:
    """The representative of a projective point or line as coprime integers with the first nonzero entry
    positive: every multiple of x gives the same one (so the parametrisation, hence the answer, is the same)."""
    x = x.primitive()
    k = next((i for i in range(len(x)) if x[i] != 0), None)
    return x if k is None or x[k] > 0 else -x


def _line_param(l: Vector) -> tuple:
    if l[0] == 0 and l[1] == 0:
        return Vector([1, 0, 0]), Vector([0, 1, 0])
    n2 = l[0] * l[0] + l[1] * l[1]
    o = Vector([-l[0] * l[2] / n2, -l[1] * l[2] / n2, 1])
    v = Vector([l[1], -l[0], 0])
    return o, v


def _s_of(point: Vector, o: Vector, v: Vector):
    """The parameter s of a point of the line (None = infinity): point ~ o + s v."""
    # solve x o + y v = point (2 unknowns, consistent)
    from ..numbers import Matrix

    x, y = Matrix.from_columns([o, v]).solve(point)
    return None if x == 0 else QNum(_q(y / x))


def chiral_epipolar_segment(A1, A2, p1) -> EpipolarSegment:
    """The exact chiral part of the epipolar line of p_1 in image 2 (module docstring).  A PointError if p_1 is
    the epipole e_12 (its epipolar line is undefined: (e_12, p_2) is in E_2 for every p_2)."""
    from ..tensors import fundamental_matrix

    A1, A2 = as_camera(A1), as_camera(A2)
    arr = Arrangement([A1, A2])
    p1 = _canonical(ji.image_point(p1, "p1"))  # every multiple of p_1 is one point of P^2: one answer
    if projectively_equal(p1, arr.epipole(0, 1)):
        raise PointError("p_1 is the epipole e_12: its epipolar line is undefined (every (e_12, p_2) is in E_2)")
    F = fundamental_matrix(A1, A2)
    l = _canonical(F @ p1)  # the line's representative with its first nonzero entry positive
    o, v = _line_param(l)
    # preimages on the ray R of o and v: q = alpha c_1 + beta (a_1, 0) with A_2 q = target
    c1 = arr.centers[0]
    a1 = Vector(list(A1.G.solve(p1)) + [0])
    e21, w = A2.matrix @ c1, A2.matrix @ a1

    def pre(target):
        from ..numbers import Matrix

        al, be = Matrix.from_columns([e21, w]).solve(target)
        return c1 * al + a1 * be

    Qo, Qv = pre(o), pre(v)
    eps = _s_of(e21, o, v)
    dnon = nonempty(arr).nonempty
    fl = [(l_.dot(Qo), l_.dot(Qv)) for _, l_ in forms(arr)]

    def in_D(s, strict=False):
        if not dnon:
            return False
        sg = [_eval_sign(f, s) for f in fl]
        if strict:
            return all(x > 0 for x in sg) or all(x < 0 for x in sg)
        return all(x >= 0 for x in sg) or all(x <= 0 for x in sg)

    def is_e(s):
        return (s is None and eps is None) or (s is not None and eps is not None and s == eps)

    crit_D = [r for f in fl for r in binary_form_roots(f)] + ([eps] if eps is not None else [])
    ex = ji.decide_chiral_closure(arr, [p1, e21]).inside
    closure, cells_cl = arcs_from_predicate(lambda s: ex if is_e(s) else in_D(s), crit_D, tuple(o), tuple(v))
    matches, _ = arcs_from_predicate(lambda s: (not is_e(s)) and in_D(s), crit_D, tuple(o), tuple(v))
    open_, _ = arcs_from_predicate(lambda s: in_D(s, strict=True), crit_D, tuple(o), tuple(v))
    cq = _c_forms(arr, p1, o, v)

    def in_Cs(s):
        return all(_eval_sign(f, s) >= 0 for f in cq)

    crit_C = [r for f in cq for r in binary_form_roots(f)] + ([eps] if eps is not None else [])
    c_region, _ = arcs_from_predicate(in_Cs, crit_C, tuple(o), tuple(v))
    # consistency: compare on every cell of the common refinement
    consistent = True
    allc = _sorted_unique(crit_C + crit_D)
    pts = [None] + allc
    samples = []
    for k, c in enumerate(allc):
        nxt = allc[k + 1] if k + 1 < len(allc) else None
        samples.append(QNum(_between(c, nxt)) if nxt is not None else QNum(Fraction(int(c.bounds(4)[1]) + 2)))
    if allc:
        samples.append(QNum(Fraction(int(allc[0].bounds(4)[0]) - 2)))
    else:
        samples.append(QNum(Fraction(0)))
    for s in pts + samples:
        cl = ex if is_e(s) else in_D(s)
        cc = in_Cs(s)
        if is_e(s):
            consistent = consistent and (cc or not cl)
        else:
            consistent = consistent and cl == cc
    return EpipolarSegment(p1, l, o, v, e21, eps, closure, matches, open_, c_region, ex, consistent, dnon)


def _c_forms(arr, p1, o, v) -> list:
    """Definition 4's polynomials for m = 2 with p_2 = tau o + sigma v, as coefficient lists (c_0, c_1, c_2) of
    tau^2, tau sigma, sigma^2 (evaluated at (1, s): c_0 + c_1 s + c_2 s^2)."""
    A1, A2 = arr
    a1 = A1.G.solve(p1)
    ao, av = A2.G.solve(o), A2.G.solve(v)
    b = ji.baseline_direction(arr, 0, 1)
    d1, d2 = A1.det_G, A2.det_G

    def quad(f):
        # f(a2, p23) bilinear pieces: evaluate the quadratic form on (tau, sigma) by polarisation
        x0 = f(ao, o[2], ao, o[2])
        x2 = f(av, v[2], av, v[2])
        x1 = f(ao, o[2], av, v[2]) + f(av, v[2], ao, o[2])
        return [x0, x1, x2]

    # first (1,2): det G1 p13 (a1 x a2)^T (b x a2)  -- symmetric bilinear in a2
    f12 = quad(lambda u, _u3, w, _w3: d1 * p1[2] * a1.cross(u).dot(b.cross(w)))
    # first (2,1): det G2 p23 (a2 x a1)^T (b21 x a1), b21 = -b
    f21 = quad(lambda u, u3, w, _w3: d2 * u3 * w.cross(a1).dot((-b).cross(a1)))
    # second: det G1 det G2 p13 p23 (b x a1)^T (b x a2)
    fs = quad(lambda u, u3, w, _w3: d1 * d2 * p1[2] * u3 * b.cross(a1).dot(b.cross(w)))
    return [f12, f21, fs]


def degrees_on_chart(A1, A2, p1) -> list:
    """With p_2 = (x, y, 1) symbolic (the chart p_23 = 1 of Example 2's text), the total degrees in (x, y) of the
    three inequalities of Definition 4 for m = 2: [(1,2) first family, (2,1) first family, second family]."""
    import sympy as sp

    A1, A2 = as_camera(A1), as_camera(A2)
    x, y = sp.symbols("x y")
    p2 = sp.Matrix([x, y, 1])
    P1 = ji.image_point(p1).to_sympy()
    G1, G2 = A1.G.to_sympy(), A2.G.to_sympy()
    a1, a2 = G1.LUsolve(P1), G2.LUsolve(p2)
    b = G1.LUsolve(A1.t.to_sympy()) - G2.LUsolve(A2.t.to_sympy())
    d1, d2 = G1.det(), G2.det()
    polys = [d1 * P1[2] * a1.cross(a2).dot(b.cross(a2)),
             d2 * p2[2] * a2.cross(a1).dot((-b).cross(a1)),
             d1 * d2 * P1[2] * p2[2] * b.cross(a1).dot(b.cross(a2))]
    out = []
    for f in polys:
        e = sp.expand(f)
        out.append(sp.Poly(e, x, y).total_degree() if e != 0 else -1)
    return out


# ---------------------------------------------------------------------------------------------------------------
# the independent check of an answer
# ---------------------------------------------------------------------------------------------------------------

def _arc_param(pt, what: str):
    """The parameter of an arc end as a Fraction (None = infinity); an irrational end cannot bound a set whose
    boundary points are roots of linear forms, so it is reported as ``"irrational"``."""
    if not isinstance(pt, P1Point):
        raise CertificateFormatError(f"{what} must be a P1Point, got {type(pt).__name__}")
    s = pt.s
    if s is None:
        return None
    if not isinstance(s, QNum):
        raise CertificateFormatError(f"{what}.s must be a QNum or None, got {type(s).__name__}")
    if not s.is_rational:
        return "irrational"
    n = s._norm()
    return _q(n.a)


def _arcs(arcs, what: str) -> list:
    """[(kind, a, b, closed, through_infinity)] with a, b Fractions or None (infinity)."""
    if not isinstance(arcs, list):
        raise CertificateFormatError(f"{what} must be a list of Arc, got {type(arcs).__name__}")
    out = []
    for k, arc in enumerate(arcs):
        if not isinstance(arc, Arc) or arc.kind not in ("arc", "point", "line"):
            raise CertificateFormatError(f"{what}[{k}] must be an Arc of kind arc, point or line")
        if not (isinstance(arc.closed, tuple) and len(arc.closed) == 2 and all(isinstance(c, bool) for c in arc.closed)
                and isinstance(arc.through_infinity, bool)):
            raise CertificateFormatError(f"{what}[{k}]: closed is a pair of bools, through_infinity a bool")
        if arc.kind == "line":
            out.append(("line", None, None, (True, True), True))
            continue
        a, b = _arc_param(arc.start, f"{what}[{k}].start"), _arc_param(arc.end, f"{what}[{k}].end")
        if "irrational" in (a, b):
            return None
        problem = _ill_formed(arc.kind, a, b, arc.closed, arc.through_infinity)
        if problem:
            raise CertificateFormatError(f"{what}[{k}]: the arc {problem}")
        out.append((arc.kind, a, b, arc.closed, arc.through_infinity))
    return out


def _contains(arcs: list, s) -> bool:
    """Is the parameter s (a Fraction, or None = infinity) in the union of the arcs (read as documented in
    :class:`Arc`: from start to end in increasing s, through infinity iff through_infinity)?"""
    for kind, a, b, closed, thru in arcs:
        if kind == "line":
            return True
        if kind == "point":
            if a == s:
                return True
            continue
        if s is None:
            if thru or (a is None and closed[0]) or (b is None and closed[1]):
                return True
            continue
        if (a == s and closed[0]) or (b == s and closed[1]):
            return True
        if thru:
            if (a is None or s > a) or (b is None or s < b):
                return True
        elif (a is None or s > a) and (b is None or s < b):
            return True
    return False


def check_epipolar_segment(A1, A2, p1, seg: EpipolarSegment) -> bool:
    """Independent re-check of :func:`chiral_epipolar_segment`, from the cameras and p_1 alone.

    The preimage ray of p_1 is R = span(c_1, (G_1^{-1} p_1, 0)); its image in camera 2 is the epipolar line,
    spanned by e_21 = A_2 c_1 and A_2 (G_1^{-1} p_1, 0), and the answer's ``line`` must be it, with ``o`` and ``v``
    independent points of it.  The point o + s v has the preimage q(s) = q_o + s q_v on R, so each form of
    (n_1, n_2, n_inf) is *affine* in s and changes sign at most at one rational s.  The checker lists those
    values and the parameter of e_21 itself, and compares the claimed sets with the truth at every listed value,
    at every claimed end, at infinity and at one rational between any two consecutive such values (both sides are
    constant in between): ``matches`` = {q(s) in P(Q), p(s) != e_21}, ``open`` = {every form > 0, or every form
    < 0} (D_A != {}, so D_A = P(Q), Theorem 1), ``closure`` = matches plus e_21 exactly when (p_1, e_21) is in the
    closure of X_A (decided, and that answer re-checked by :func:`~.joint_image.check_chiral_closure_witness` or
    :func:`~.joint_image.check_chiral_closure_certificate`).  D_A = {} is re-checked by its Gordan certificate
    and then every set must be empty.  Wrong types raise :class:`~exactchiral.errors.CertificateFormatError`."""
    from ..numbers import Matrix
    from .domain import check_emptiness_answer

    if not isinstance(seg, EpipolarSegment):
        raise CertificateFormatError(f"an epipolar segment answer is an EpipolarSegment, got {type(seg).__name__}")
    A1, A2 = as_camera(A1), as_camera(A2)
    arr = Arrangement([A1, A2])
    p1 = ji.image_point(p1, "image point p_1")
    claimed = {name: _arcs(getattr(seg, name), name) for name in ("closure", "matches", "open")}
    if any(v is None for v in claimed.values()):
        return False
    c1 = arr.centers[0]
    a1 = Vector(list(A1.G.solve(p1)) + [0])
    e21, w = A2.matrix @ c1, A2.matrix @ a1
    line = e21.cross(w)
    o = Vector(certificate_vector(seg.o, "o")) if len(seg.o) == 3 else None
    v = Vector(certificate_vector(seg.v, "v")) if len(seg.v) == 3 else None
    if o is None or v is None or len(seg.line) != 3 or not projectively_equal(Vector(seg.line), line):
        return False
    if o.dot(line) != 0 or v.dot(line) != 0 or o.cross(v).is_zero():
        return False
    E = Matrix.from_columns([e21, w])

    def pre(target):
        al, be = E.solve(target)
        return c1 * al + a1 * be

    qo, qv = pre(o), pre(v)
    fl = [(l.dot(qo), l.dot(qv)) for _, l in forms(arr)]  # form value a + s b at q(s); at s = inf: b
    emp = nonempty(arr)
    if not check_emptiness_answer(arr, emp):
        return False
    if not emp.nonempty:
        return all(not arcs for arcs in claimed.values())
    x, y = Matrix.from_columns([o, v]).solve(e21)
    s_e = None if x == 0 else _q(y / x)
    cl = ji.decide_chiral_closure(arr, [p1, e21])
    ok = (ji.check_chiral_closure_witness(arr, [p1, e21], cl.witness) if cl.inside
          else ji.check_chiral_closure_certificate(arr, [p1, e21], cl.certificate))
    if not ok:
        return False
    values = {_q(-a / b) for a, b in fl if b != 0} | ({s_e} if s_e is not None else set())
    for arcs in claimed.values():
        for _, a, b, _, _ in arcs:
            values |= {t for t in (a, b) if t is not None}
    pts = sorted(values)
    samples = [None] + pts + [(u + t) / 2 for u, t in zip(pts, pts[1:])]
    samples += [pts[0] - 1, pts[-1] + 1] if pts else [Fraction(0)]

    def signs(s):
        return [_sign(b) if s is None else _sign(_q(a) + s * _q(b)) for a, b in fl]

    for s in samples:
        sg = signs(s)
        in_q = all(t >= 0 for t in sg) or all(t <= 0 for t in sg)
        is_e = s == s_e
        truth = {"matches": in_q and not is_e, "open": all(t > 0 for t in sg) or all(t < 0 for t in sg),
                 "closure": cl.inside if is_e else in_q}
        if any(_contains(claimed[name], s) != truth[name] for name in truth):
            return False
    return True
