"""Exact real roots of rational polynomials: isolation, refinement, the sign of a polynomial at a root, and the
exact equality of the values of a rational function at two roots.

A real algebraic number is a :class:`RealRoot`: an irreducible primitive integer polynomial ``poly`` and an
isolating interval ``[lo, hi]`` with rational (dyadic) endpoints on which ``poly`` changes sign and has exactly one
root; a root of a degree-1 factor is held exactly (``lo == hi == value``).

Isolation (:func:`real_roots`): the polynomial is factored over Z (python-flint), and the real roots of each
irreducible factor are isolated by ``fmpz_poly.complex_roots`` (Arb's certified root isolation: the enclosures
are disjoint, each holds exactly one root, and real roots are returned first, in ascending order, with an exact
zero imaginary part); every interval is then confirmed by an exact sign change of the factor at its rational
endpoints, and intervals of different factors are bisected until pairwise disjoint.  Refinement re-isolates at a
higher working precision (the k-th real root of a factor stays the k-th) and keeps the intersection, re-confirmed
by exact signs.

Signs and comparisons are decided exactly: :func:`sign_at` refines until an Arb enclosure excludes 0, after
proving exactly (``gcd``) that the polynomial does not vanish at the root; :func:`values_equal` decides
``N(r)/D(r) == N(r')/D(r')`` for two roots through the polynomial ``prod_{p(a)=0} (N(a) - v D(a))`` (a resultant,
computed by evaluation at integers and interpolation), whose roots are the values at all the conjugates.

Counting (for the 8-point analysis): :func:`roots_above` counts, with multiplicity, the roots above t of a
real-rooted polynomial (Descartes' rule on ``p(x + t)``, exact then); :func:`sturm_count` the distinct real roots in
(a, b] (Sturm's theorem).  :func:`isolate_real_roots` gives the distinct real roots refined to a requested width as
:class:`IsolatedRoot` records (interval, exact value when rational, minimal polynomial) for JSON answers.

No tolerance: Arb balls are rigorous enclosures, endpoints are exact rationals, every decision is exact.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

from flint import arb, ctx, fmpq, fmpq_poly, fmpz_poly

__all__ = ["RealRoot", "real_roots", "separators", "sign_at", "enclose", "values_equal", "value_polynomial",
           "working_precision", "arb_to_interval", "as_fmpq_poly", "IsolatedRoot", "isolate_real_roots",
           "sign_variations", "roots_above", "sturm_sequence", "sturm_count", "cauchy_bound"]


@contextmanager
def working_precision(bits: int):
    """Arb's working precision set to ``bits`` for the block (restored afterwards)."""
    old = ctx.prec
    ctx.prec = max(int(bits), 53)
    try:
        yield
    finally:
        ctx.prec = old


def _arb_exact_to_fmpq(x: arb) -> fmpq:
    m, e = x.man_exp()
    m, e = int(m), int(e)
    return fmpq(m * 2 ** e) if e >= 0 else fmpq(m, 2 ** -e)


def arb_to_interval(x: arb) -> tuple:
    """The ball ``x`` as an interval of exact rationals ``(lo, hi)`` containing it."""
    if not x.is_finite():
        raise ArithmeticError("an Arb enclosure is not finite")
    return _arb_exact_to_fmpq(x.lower()), _arb_exact_to_fmpq(x.upper())


def as_fmpq_poly(p) -> fmpq_poly:
    return p if isinstance(p, fmpq_poly) else fmpq_poly(p)


def _primitive_integer(p: fmpq_poly) -> fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient proportional to ``p``."""
    q = fmpz_poly(p.numer())
    c = q.content()
    if c != 0:
        q = fmpz_poly([x // c for x in q.coeffs()])
    if q.degree() >= 0 and q.leading_coefficient() < 0:
        q = -q
    return q


def _sign(x) -> int:
    return (x > 0) - (x < 0)


class RealRoot:
    """A real root of the irreducible primitive integer polynomial ``poly``: the ``index``-th real root of
    ``poly`` in ascending order, isolated by ``[lo, hi]`` (``lo == hi == value`` when ``poly`` has degree 1)."""

    __slots__ = ("poly", "index", "lo", "hi", "value", "_qpoly")

    def __init__(self, poly: fmpz_poly, index: int, lo: fmpq, hi: fmpq):
        self.poly = poly
        self.index = index
        self._qpoly = fmpq_poly(poly)
        if poly.degree() == 1:
            c0, c1 = poly.coeffs()
            self.value = fmpq(-int(c0), int(c1))
            self.lo = self.hi = self.value
        else:
            self.value = None
            self.lo, self.hi = lo, hi
            self._confirm()

    @property
    def is_rational(self) -> bool:
        return self.value is not None

    @property
    def width(self) -> fmpq:
        return self.hi - self.lo

    def _confirm(self) -> None:
        """The factor changes sign on [lo, hi] (exact): at least one root inside; Arb's isolation and the
        disjointness from the other roots of the factor make it exactly one."""
        a, b = self._qpoly(self.lo), self._qpoly(self.hi)
        if not (self.lo < self.hi and _sign(a) * _sign(b) < 0):
            raise ArithmeticError(f"isolating interval [{self.lo}, {self.hi}] of a root of {self.poly} not confirmed")

    def contains(self, x: fmpq) -> bool:
        return self.lo <= x <= self.hi

    def bisect(self) -> None:
        """Halve the isolating interval (exact sign at the midpoint)."""
        if self.is_rational:
            return
        mid = (self.lo + self.hi) / 2
        sm = _sign(self._qpoly(mid))
        if sm == 0:  # impossible for an irreducible factor of degree >= 2 (its roots are irrational)
            raise ArithmeticError("an irrational root's factor vanished at a rational point")
        if sm == _sign(self._qpoly(self.lo)):
            self.lo = mid
        else:
            self.hi = mid

    def refine(self, bits: int) -> None:
        """Shrink the interval to a width of about 2^-bits * max(1, |root|): re-isolate the roots of ``poly`` at
        working precision ``bits + 16``, take the index-th real one, intersect, and confirm exactly."""
        if self.is_rational:
            return
        scale = max(fmpq(1), abs(self.lo), abs(self.hi))
        target = scale / fmpq(2) ** bits
        if self.width <= target:
            return
        with working_precision(bits + 16):
            reals = [c for c, _ in self.poly.complex_roots() if c.imag.is_zero()]
            lo, hi = arb_to_interval(reals[self.index].real)
        lo, hi = max(lo, self.lo), min(hi, self.hi)
        if lo >= hi:
            raise ArithmeticError("re-isolation at a higher precision does not meet the isolating interval")
        self.lo, self.hi = lo, hi
        self._confirm()
        while self.width > target:  # Arb returned less than asked: finish by exact bisection
            self.bisect()

    def ball(self) -> arb:
        """An Arb ball containing the isolating interval (at the current working precision)."""
        if self.is_rational:
            return arb(self.value)
        return arb(self.lo).union(arb(self.hi))

    def __float__(self) -> float:
        return float(self.lo + self.hi) / 2 if not self.is_rational else float(self.value)

    def __repr__(self) -> str:
        if self.is_rational:
            return f"RealRoot({self.value})"
        return f"RealRoot(root {self.index} of {self.poly} in [{float(self.lo):.17g}, {float(self.hi):.17g}])"


def _factor_roots(p: fmpz_poly) -> list:
    if p.degree() == 1:
        return [RealRoot(p, 0, fmpq(0), fmpq(0))]
    out = []
    reals = [c for c, _ in p.complex_roots() if c.imag.is_zero()]
    for k, c in enumerate(reals):
        lo, hi = arb_to_interval(c.real)
        out.append(RealRoot(p, k, lo, hi))
    return out


def _overlap(a: RealRoot, b: RealRoot) -> bool:
    return a.lo <= b.hi and b.lo <= a.hi


def real_roots(g) -> list:
    """The distinct real roots of the nonzero rational polynomial ``g`` with their multiplicities, as
    ``[(RealRoot, multiplicity), ...]`` in ascending order, with pairwise disjoint isolating intervals."""
    g = as_fmpq_poly(g)
    if g.is_zero():
        raise ValueError("the zero polynomial has every number as a root")
    _, factors = _primitive_integer(g).factor()
    roots = []
    for p, e in factors:
        if p.leading_coefficient() < 0:
            p = -p
        roots += [(r, int(e)) for r in _factor_roots(p)]
    changed = True
    while changed:  # roots of different factors are distinct: bisect until the intervals are disjoint
        changed = False
        for i in range(len(roots)):
            for j in range(i + 1, len(roots)):
                a, b = roots[i][0], roots[j][0]
                while _overlap(a, b):
                    changed = True
                    (a if a.width >= b.width else b).bisect()
    roots.sort(key=lambda re: re[0].lo)
    return roots


def separators(roots: list) -> list:
    """Rational points s_0 < r_0 < s_1 < r_1 < ... < r_{n-1} < s_n between consecutive isolating intervals (and
    one beyond each end); no root of the polynomial lies in [s_k, lo_k) or (hi_k, s_{k+1}]."""
    if not roots:
        return [fmpq(0)]
    rs = [r for r, _ in roots]
    seps = [rs[0].lo - 1]
    for a, b in zip(rs, rs[1:]):
        seps.append((a.hi + b.lo) / 2)
    seps.append(rs[-1].hi + 1)
    return seps


def sign_at(p, r: RealRoot) -> int:
    """The exact sign of the rational polynomial ``p`` at the real root ``r``."""
    p = as_fmpq_poly(p)
    if r.is_rational:
        return _sign(p(r.value))
    if p.is_zero() or (p % fmpq_poly(r.poly)).is_zero():
        return 0
    # p(r) != 0 (the irreducible poly does not divide p): refine until the enclosure excludes 0
    bits = 64
    while True:
        r.refine(bits)
        with working_precision(bits + 32):
            v = _horner_arb(p, r.ball())
            if v > 0:
                return 1
            if v < 0:
                return -1
        bits *= 2


def _horner_arb(p: fmpq_poly, x: arb) -> arb:
    acc = arb(0)
    for c in reversed(p.coeffs()):
        acc = acc * x + arb(c)
    return acc


def enclose(num, den, r: RealRoot, bits: int) -> tuple:
    """A rational interval containing num(r)/den(r) (den(r) != 0), from an Arb evaluation at working precision
    ``bits`` on the root's interval refined to about ``bits`` bits; exact (lo == hi) for a rational root."""
    num, den = as_fmpq_poly(num), as_fmpq_poly(den)
    if r.is_rational:
        d = den(r.value)
        if d == 0:
            raise ZeroDivisionError("the denominator vanishes at the root")
        v = num(r.value) / d
        return v, v
    while True:
        r.refine(bits)
        with working_precision(bits + 32):
            t = r.ball()
            d = _horner_arb(den, t)
            if not d.contains(0):
                return arb_to_interval(_horner_arb(num, t) / d)
        if sign_at(den, r) == 0:
            raise ZeroDivisionError("the denominator vanishes at the root")
        bits *= 2


def value_polynomial(p: fmpz_poly, num, den) -> fmpq_poly:
    """``Pi(v) = prod_{p(a) = 0} (num(a) - v den(a))`` over all complex roots a of the squarefree ``p``:
    ``Res(p, num - v den) / lc(p)^deg(num - v den)`` at v = 0, 1, ..., deg p, interpolated (Lagrange).  Its roots
    are the values num(a)/den(a) at the conjugates a of each root (where den(a) != 0)."""
    num, den = as_fmpq_poly(num), as_fmpq_poly(den)
    pq = fmpq_poly(p)
    lc = fmpq(p.leading_coefficient())
    n = p.degree()
    xs = [fmpq(k) for k in range(n + 1)]
    ys = []
    for v in xs:
        q = num - den * v
        if q.is_zero():
            ys.append(fmpq(0))
            continue
        ys.append(pq.resultant(q) / lc ** q.degree())
    out = fmpq_poly([0])
    for k, (xk, yk) in enumerate(zip(xs, ys)):
        if yk == 0:
            continue
        term = fmpq_poly([yk])
        for j, xj in enumerate(xs):
            if j != k:
                term = term * fmpq_poly([-xj, 1]) / (xk - xj)
        out += term
    return out


def _interval_hits(lo: fmpq, hi: fmpq, roots: list) -> list:
    return [k for k, (w, _) in enumerate(roots) if w.lo <= hi and lo <= w.hi]


def values_equal(r1: RealRoot, r2: RealRoot, num, den) -> bool:
    """Exactly: num(r1)/den(r1) == num(r2)/den(r2) (both denominators nonzero)."""
    num, den = as_fmpq_poly(num), as_fmpq_poly(den)
    if r1.is_rational and r2.is_rational:
        return num(r1.value) / den(r1.value) == num(r2.value) / den(r2.value)
    if r1.is_rational or r2.is_rational:
        q, irr = (r1, r2) if r1.is_rational else (r2, r1)
        v = num(q.value) / den(q.value)
        return ((num - den * v) % fmpq_poly(irr.poly)).is_zero()
    # both irrational: the values are roots of W = Pi_1 * Pi_2; identify each with its isolated root of W
    W = value_polynomial(r1.poly, num, den)
    if r2.poly != r1.poly:
        W = W * value_polynomial(r2.poly, num, den)
    wroots = real_roots(W)
    which = []
    for r in (r1, r2):
        bits = 64
        while True:
            lo, hi = enclose(num, den, r, bits)
            hits = _interval_hits(lo, hi, wroots)
            if len(hits) == 1:
                which.append(hits[0])
                break
            for k in hits:  # shrink the W intervals too, so that they can be told apart from the enclosure
                wroots[k][0].refine(bits)
            bits *= 2
    return which[0] == which[1]


# --- counting and width-bounded isolation (seed 002 §2:3: the condition analysis, the 7-point cubic) -------------

@dataclass(frozen=True)
class IsolatedRoot:
    """One real root as an answer record: ``exact`` (a rational) when the root is rational, else None;
    ``interval`` (lo, hi) holds it (lo == hi == exact for a rational root); ``factor``: its minimal polynomial over
    Q (the irreducible factor it is a root of)."""

    interval: tuple
    exact: fmpq | None
    factor: fmpq_poly

    def to_strings(self) -> dict:
        def s(x):
            return str(x.p) if x.q == 1 else f"{x.p}/{x.q}"
        coeffs = [s(c) for c in self.factor.coeffs()]
        return {"interval": [s(self.interval[0]), s(self.interval[1])],
                "exact": None if self.exact is None else s(self.exact), "minimal_polynomial": coeffs}


def isolate_real_roots(p, width=fmpq(1, 2 ** 20)) -> list:
    """Every distinct real root of ``p`` (nonzero), in increasing order, as :class:`IsolatedRoot`: the roots of
    :func:`real_roots`, each irrational one bisected (exact signs) until its interval is at most ``width`` wide; the
    intervals stay pairwise disjoint."""
    width = fmpq(width)
    out = []
    for r, _ in real_roots(as_fmpq_poly(p)):
        while r.width > width:
            r.bisect()
        out.append(IsolatedRoot((r.lo, r.hi), r.value, fmpq_poly(r.poly)))
    return out


def sign_variations(coeffs) -> int:
    """The number of sign changes in a coefficient sequence (zeros skipped)."""
    signs = [1 if c > 0 else -1 for c in coeffs if c != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def roots_above(p, t) -> int:
    """The number of roots of ``p`` greater than ``t``, counted with multiplicity, **for a polynomial whose roots
    are all real** (Descartes' rule of signs is exact then): the sign variations of ``p(x + t)``."""
    p = as_fmpq_poly(p)
    return sign_variations(p(fmpq_poly([fmpq(t), 1])).coeffs())


def sturm_sequence(p) -> list:
    """p, p', and the negated remainders down to a constant."""
    p = as_fmpq_poly(p)
    seq = [p, p.derivative()]
    while not seq[-1].is_zero() and seq[-1].degree() > 0:
        r = divmod(seq[-2], seq[-1])[1]
        if r.is_zero():
            break
        seq.append(-r)
    return seq


def sturm_count(p, a, b, seq=None) -> int:
    """The number of distinct real roots of ``p`` in (a, b] (Sturm's theorem; a < b rationals)."""
    seq = sturm_sequence(p) if seq is None else seq

    def variations(x):
        return sign_variations([q(fmpq(x)) for q in seq])
    return variations(a) - variations(b)


def cauchy_bound(p) -> fmpq:
    """A power of two B with every root of p in (-B, B): B >= 1 + max |a_i / a_n| (Cauchy's bound)."""
    c = as_fmpq_poly(p).coeffs()
    lead = abs(c[-1])
    b = 1 + max((abs(x) / lead for x in c[:-1]), default=fmpq(0))
    k = 0
    while fmpq(2) ** k < b:
        k += 1
    return fmpq(2) ** k
