"""Exact real roots of univariate polynomials over Q: counting and isolation (python-flint ``fmpq_poly``).

* :func:`roots_above` counts, **with multiplicity**, the roots greater than t of a polynomial all of whose roots
  are real (a characteristic polynomial of a symmetric matrix): Descartes' rule of signs applied to ``p(x + t)``,
  which is exact for real-rooted polynomials.
* :func:`sturm_count` counts the **distinct** real roots in a half-open interval (a, b] (Sturm's theorem).
* :func:`isolate_real_roots` returns every distinct real root as an exact rational (when it is rational: the
  linear factors of ``p`` over Q) or as an isolating interval (lo, hi) with rational endpoints, p(lo) p(hi) < 0
  and exactly one root inside, refined until hi - lo <= ``width``.

Nothing here touches a float.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_poly

__all__ = ["RealRoot", "as_poly", "sign_variations", "roots_above", "sturm_sequence", "sturm_count",
           "cauchy_bound", "isolate_real_roots"]


@dataclass(frozen=True)
class RealRoot:
    """One real root: ``exact`` (a rational) when the root is rational, else None; ``interval`` (lo, hi) holds it
    (lo == hi == exact for a rational root); ``factor``: the irreducible factor of p over Q it is a root of."""

    interval: tuple
    exact: fmpq | None
    factor: fmpq_poly

    def to_strings(self) -> dict:
        def s(x):
            return str(x.p) if x.q == 1 else f"{x.p}/{x.q}"
        coeffs = [s(c) for c in self.factor.coeffs()]
        return {"interval": [s(self.interval[0]), s(self.interval[1])],
                "exact": None if self.exact is None else s(self.exact), "minimal_polynomial": coeffs}


def as_poly(p) -> fmpq_poly:
    """``p`` as an fmpq_poly (a list of coefficients, lowest degree first, is accepted)."""
    return p if isinstance(p, fmpq_poly) else fmpq_poly([fmpq(c) if not isinstance(c, fmpq) else c for c in p])


def sign_variations(coeffs) -> int:
    """The number of sign changes in a coefficient sequence (zeros skipped)."""
    signs = [1 if c > 0 else -1 for c in coeffs if c != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def roots_above(p, t) -> int:
    """The number of roots of ``p`` greater than ``t``, counted with multiplicity, **for a polynomial whose roots
    are all real** (Descartes' rule of signs is exact then): the sign variations of ``p(x + t)``."""
    p = as_poly(p)
    shifted = p(fmpq_poly([fmpq(t), 1]))
    return sign_variations(shifted.coeffs())


def sturm_sequence(p) -> list:
    """p, p', and the negated remainders down to a constant."""
    p = as_poly(p)
    seq = [p, p.derivative()]
    while not seq[-1].is_zero() and seq[-1].degree() > 0:
        r = divmod(seq[-2], seq[-1])[1]
        if r.is_zero():
            break
        seq.append(-r)
    return seq


def _variations_at(seq, x) -> int:
    return sign_variations([q(x) for q in seq])


def sturm_count(p, a, b, seq=None) -> int:
    """The number of distinct real roots of ``p`` in (a, b] (Sturm's theorem; a < b rationals)."""
    seq = sturm_sequence(p) if seq is None else seq
    return _variations_at(seq, fmpq(a)) - _variations_at(seq, fmpq(b))


def cauchy_bound(p) -> fmpq:
    """A power of two B with every root of p in (-B, B): B >= 1 + max |a_i / a_n| (Cauchy's bound), so that the
    bisection points are dyadic rationals with short denominators."""
    p = as_poly(p)
    c = p.coeffs()
    lead = abs(c[-1])
    b = 1 + max((abs(x) / lead for x in c[:-1]), default=fmpq(0))
    k = 0
    while fmpq(2) ** k < b:
        k += 1
    return fmpq(2) ** k


def _isolate(p, seq, lo, hi, out) -> None:
    """Bisect (lo, hi] until each piece holds exactly one distinct root of the square-free p."""
    n = sturm_count(p, lo, hi, seq)
    if n == 0:
        return
    if n == 1:
        out.append((lo, hi))
        return
    mid = (lo + hi) / 2
    _isolate(p, seq, lo, mid, out)
    _isolate(p, seq, mid, hi, out)


def _refine(q, lo, hi, width) -> tuple:
    """Shrink (lo, hi) around the one root of the irreducible q (degree >= 2, so q has no rational root and
    q(lo), q(hi) are nonzero of opposite signs) by bisection until hi - lo <= ``width``."""
    positive_at_lo = q(lo) > 0
    while hi - lo > width:
        mid = (lo + hi) / 2
        if (q(mid) > 0) == positive_at_lo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def _disjoint(roots: list) -> list:
    """Refine intervals of irrational roots until no two intervals of the sorted list overlap."""
    roots = sorted(roots, key=lambda r: r.interval)
    changed = True
    while changed:
        changed = False
        for k in range(len(roots) - 1):
            a, b = roots[k], roots[k + 1]
            if a.interval[1] >= b.interval[0]:
                for j, r in ((k, a), (k + 1, b)):
                    if r.exact is None:
                        lo, hi = r.interval
                        roots[j] = RealRoot(_refine(r.factor, lo, hi, (hi - lo) / 4), None, r.factor)
                changed = True
        roots.sort(key=lambda r: r.interval)
    return roots


def isolate_real_roots(p, width=fmpq(1, 2 ** 20)) -> list:
    """Every distinct real root of ``p`` (nonzero polynomial), in increasing order, as :class:`RealRoot`.

    Rational roots come from the linear factors of ``p`` over Q and are exact; each other real root is a root of
    an irreducible factor q of degree >= 2, isolated by Sturm bisection on q and refined by sign changes of q
    until the interval is at most ``width`` wide (q(lo) q(hi) < 0, exactly one root of q inside); intervals of
    different roots are refined further until they are disjoint."""
    p = as_poly(p)
    if p.is_zero():
        raise ValueError("the zero polynomial has every number as a root")
    width = fmpq(width)
    roots = []
    for q, _ in p.factor()[1]:
        if q.degree() == 1:
            c = q.coeffs()
            r = -c[0] / c[1]
            roots.append(RealRoot((r, r), r, q))
            continue
        seq = sturm_sequence(q)
        B = cauchy_bound(q)
        pieces = []
        _isolate(q, seq, -B, B, pieces)
        for lo, hi in pieces:
            roots.append(RealRoot(_refine(q, lo, hi, width), None, q))
    return _disjoint(roots)
