"""Poly-Abs (seed 002 §2:4.4, "Minimizing the sum of the magnitudes of distances"): the pair of corresponding
epipolar lines minimising ``d(u, lambda) + d(u', lambda')``, with its algebra exact and its minimum certified.

Over the rational pencil of :mod:`.triangulation` (``lambda(t) = L0 + t L1``, ``lambda'(t) = M0 + t M1``) the
distances are ``|n_k(t)| / sqrt(D_k(t))`` with ``n_k = l_k(t) . u_k`` linear and ``D_k = l_{k,1}^2 + l_{k,2}^2``
quadratic, so

    s_2(t) = |n_1| / sqrt(D_1) + |n_2| / sqrt(D_2),
    s_2'(t) = omega_1 B_1 / D_1^(3/2) + omega_2 B_2 / D_2^(3/2),   B_k = n_k' D_k - n_k D_k' / 2,

with ``omega_k = sign(n_k)`` (:class:`AbsCost`).  The ``t^2`` terms of B_k cancel, so B_k has degree <= 1, and the
smooth critical points are among the real roots of the octic ``B_1^2 D_2^3 - B_2^2 D_1^3`` (:func:`octic`).  In the
seed's normal form (u = u' = 0, epipoles (1, 0, f), (1, 0, f')) ``B_1 = -1`` and ``B_2 = -(ad - bc)(at + b)``, so
the octic is the printed ``((at+b)^2 + f'^2 (ct+d)^2)^3 - (ad-bc)^2 (at+b)^2 (1 + f^2 t^2)^3``
(:func:`special_octic`), of degree 8 with leading coefficient ``-a^2 f^6 (ad - bc)^2``.

s_2 is not differentiable where ``n_k(t) = 0`` (the kinks: u_k lies on the line, a rational t; t = 0 and
t = -d/c in the normal form), and t = oo must be looked at too.  Between consecutive candidates s_2 is smooth with
a derivative of constant sign, so its global minimum over the projective line of t is the least value at the real
roots of the octic, the kinks and t = oo (:func:`candidates`) -- the report evaluates s_2 "at the roots of this
polynomial" only; the kinks are where the minimum usually is (ERRATA E130).

:func:`abs_minimum` certifies the argmin: s_2 is enclosed by Arb balls (on the refined isolating interval of an
irrational root; exactly at a rational t, where ``s_2^2`` terms are rational) and the precision is doubled until
one candidate's upper bound is below every other's lower bound; candidates whose values are equal are decided
exactly where both are kinks (s_2 is then the square root of one rational each).
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import arb, fmpq, fmpq_poly

from ..numbers import to_rational
from .real_roots import RealRoot, real_roots, working_precision
from .triangulation import INF, EpipolarPencil, TriangulationError, epipolar_pencil, image_point

__all__ = ["AbsCost", "abs_cost", "octic", "special_abs_cost", "special_octic", "special_abs_derivative",
           "Candidate", "candidates", "s2_ball", "AbsMinimum", "abs_minimum", "abs_minimum_for", "MAX_BITS"]

#: candidates still overlapping at this precision are reported as a tie (``AbsMinimum.tied``)
MAX_BITS = 2048


def _lin(a, b) -> fmpq_poly:
    return fmpq_poly([to_rational(a), to_rational(b)])


@dataclass(frozen=True)
class AbsCost:
    """s_2(t) = |n1|/sqrt(D1) + |n2|/sqrt(D2) (module docstring); n_k linear, D_k quadratic (fmpq_poly)."""

    n1: fmpq_poly
    D1: fmpq_poly
    n2: fmpq_poly
    D2: fmpq_poly

    @property
    def B1(self) -> fmpq_poly:
        return self.n1.derivative() * self.D1 - self.n1 * self.D1.derivative() / 2

    @property
    def B2(self) -> fmpq_poly:
        return self.n2.derivative() * self.D2 - self.n2 * self.D2.derivative() / 2

    def squared_terms(self, t) -> tuple:
        """(d(u1, lambda(t))^2, d(u2, lambda'(t))^2) exactly at a rational t or INF (None for +oo)."""
        if t == INF:
            out = []
            for n, D in ((self.n1, self.D1), (self.n2, self.D2)):
                dn, dd = n.degree(), D.degree()
                if n.is_zero():
                    out.append(fmpq(0))
                elif 2 * dn > dd:
                    out.append(None)
                elif 2 * dn < dd:
                    out.append(fmpq(0))
                else:
                    out.append(n.coeffs()[-1] ** 2 / D.coeffs()[-1])
            return tuple(out)
        t = to_rational(t)
        return tuple(None if D(t) == 0 else n(t) ** 2 / D(t) for n, D in ((self.n1, self.D1), (self.n2, self.D2)))

    def kinks(self) -> list:
        """The rational t where some n_k(t) = 0 (ascending, distinct)."""
        out = set()
        for n in (self.n1, self.n2):
            if n.degree() == 1:
                a, b = n.coeffs()
                out.add(-a / b)
        return sorted(out)

    def is_constant(self) -> bool:
        """Both points at their epipoles: n1 = n2 = 0 identically (s_2 = 0)."""
        return self.n1.is_zero() and self.n2.is_zero()


def abs_cost(pencil: EpipolarPencil, u1, u2) -> AbsCost:
    """s_2 for the pencil's parameterisation and the measured points."""
    u1, u2 = image_point(u1, "u1"), image_point(u2, "u2")
    out = []
    for L0, L1, u in ((pencil.L0, pencil.L1, u1), (pencil.M0, pencil.M1, u2)):
        n = _lin(L0.dot(u), L1.dot(u))
        a, b = _lin(L0[0], L1[0]), _lin(L0[1], L1[1])
        out += [n, a * a + b * b]
    return AbsCost(*out)


def octic(cost: AbsCost) -> fmpq_poly:
    """B_1^2 D_2^3 - B_2^2 D_1^3: zero at every smooth critical point of s_2 (s_2' = 0 squared)."""
    return cost.B1 ** 2 * cost.D2 ** 3 - cost.B2 ** 2 * cost.D1 ** 3


# --- the seed's normal form ----------------------------------------------------------------------------------

def special_abs_cost(a, b, c, d, f, fp) -> AbsCost:
    """The printed s_2(t) = |t| / sqrt(1 + f^2 t^2) + |ct + d| / sqrt((at + b)^2 + f'^2 (ct + d)^2) (u = u' = 0,
    lambda(t) = (t f, 1, -t), lambda'(t) = (-f'(ct + d), at + b, ct + d)); n_1 = -t."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    t = fmpq_poly([0, 1])
    at_b, ct_d = _lin(b, a), _lin(d, c)
    return AbsCost(-t, fmpq_poly([1, 0, f * f]), ct_d, at_b * at_b + ct_d * ct_d * (fp * fp))


def special_octic(a, b, c, d, f, fp) -> fmpq_poly:
    """The printed degree-8 polynomial: ((at+b)^2 + f'^2 (ct+d)^2)^3 - (ad-bc)^2 (at+b)^2 (1 + f^2 t^2)^3."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    at_b, ct_d = _lin(b, a), _lin(d, c)
    Q1 = fmpq_poly([1, 0, f * f])
    Q2 = at_b * at_b + ct_d * ct_d * (fp * fp)
    return Q2 ** 3 - (a * d - b * c) ** 2 * at_b * at_b * Q1 ** 3


def special_abs_derivative(a, b, c, d, f, fp) -> tuple:
    """The printed s_2'(t) = omega_1 / (1 + f^2 t^2)^(3/2) - omega_2 (ad - bc)(at + b) / Q2^(3/2), as the pairs
    ((numerator, base of the 3/2 power), ...) of the two terms, signs omega_k omitted."""
    a, b, c, d, f, fp = (to_rational(x) for x in (a, b, c, d, f, fp))
    at_b, ct_d = _lin(b, a), _lin(d, c)
    Q2 = at_b * at_b + ct_d * ct_d * (fp * fp)
    return (fmpq_poly([1]), fmpq_poly([1, 0, f * f])), (-(a * d - b * c) * at_b, Q2)


# --- candidates and the certified minimum ------------------------------------------------------------------

@dataclass
class Candidate:
    """A point of the projective line where the minimum may be: ``t`` a RealRoot (a root of the octic), a
    rational (a kink) or INF; ``kind`` "root", "kink" or "infinity"."""

    t: object
    kind: str

    def is_rational(self) -> bool:
        return self.kind == "kink" or (isinstance(self.t, RealRoot) and self.t.is_rational)

    def rational_t(self):
        return self.t if self.kind == "kink" else (self.t.value if isinstance(self.t, RealRoot) else None)


def candidates(cost: AbsCost) -> list:
    """The real roots of the octic (poles, where some D_k = 0, left out), the kinks and t = oo (not a pole)."""
    out, seen = [], set()
    for k in cost.kinks():
        if all(x is not None for x in cost.squared_terms(k)):
            out.append(Candidate(k, "kink"))
            seen.add(k)
    g = octic(cost)
    if not g.is_zero():
        for r, _ in real_roots(g):
            if r.is_rational:
                if r.value in seen or any(x is None for x in cost.squared_terms(r.value)):
                    continue
                seen.add(r.value)
            out.append(Candidate(r, "root"))
    if all(x is not None for x in cost.squared_terms(INF)):
        out.append(Candidate(INF, "infinity"))
    return out


def _sqrt_ball(q: fmpq) -> arb:
    return arb(q).sqrt()


def s2_ball(cost: AbsCost, c: Candidate, bits: int) -> arb:
    """An Arb ball containing s_2 at the candidate (working precision ``bits``)."""
    rt = c.rational_t()
    if c.kind == "infinity" or rt is not None:
        terms = cost.squared_terms(INF if c.kind == "infinity" else rt)
        with working_precision(bits):
            return _sqrt_ball(terms[0]) + _sqrt_ball(terms[1])
    r = c.t
    r.refine(bits)
    with working_precision(bits + 32):
        t = r.ball()
        out = arb(0)
        for n, D in ((cost.n1, cost.D1), (cost.n2, cost.D2)):
            nv = _horner(n, t)
            Dv = _horner(D, t)
            out += (nv * nv / Dv).sqrt() if not nv.contains(0) else abs(nv) / Dv.sqrt()
        return out


def _horner(p: fmpq_poly, x: arb) -> arb:
    acc = arb(0)
    for c in reversed(p.coeffs()):
        acc = acc * x + arb(c)
    return acc


def _kink_value(cost: AbsCost, c: Candidate) -> fmpq:
    """s_2^2 at a kink: one term is 0, so s_2 = sqrt(the other squared term)."""
    a, b = cost.squared_terms(c.rational_t())
    return a + b if a == 0 or b == 0 else None


@dataclass
class AbsMinimum:
    """The certified minimum of s_2: ``best`` the minimising candidate(s) (ties: all, when proved equal or still
    overlapping at MAX_BITS), ``value`` an Arb ball containing min s_2, ``candidates`` all of them, ``tied`` True
    when some tie could not be decided exactly, ``bits`` the final precision."""

    best: list
    value: arb
    candidates: list
    bits: int
    tied: bool = False

    @property
    def kind(self) -> str:
        return self.best[0].kind

    @property
    def t(self):
        return self.best[0].t


def abs_minimum(cost: AbsCost) -> AbsMinimum:
    """The certified global minimum of s_2 over the projective line of t (module docstring)."""
    if cost.is_constant():
        c = Candidate(fmpq(0), "kink")
        return AbsMinimum([c], arb(0), [c], 53)
    cands = candidates(cost)
    if not cands:
        raise TriangulationError("Poly-Abs: no candidate (every line of the pencil is at infinity?)")
    bits = 64
    while True:
        balls = [s2_ball(cost, c, bits) for c in cands]
        ups = [float(b.upper()) for b in balls]
        i = min(range(len(cands)), key=lambda k: ups[k])
        rivals = [k for k in range(len(cands)) if k != i and not (balls[k] > balls[i])]
        exact = [k for k in rivals if _kink_value(cost, cands[k]) is not None
                 and _kink_value(cost, cands[i]) is not None
                 and _kink_value(cost, cands[k]) == _kink_value(cost, cands[i])]
        undecided = [k for k in rivals if k not in exact]
        if not undecided:
            return AbsMinimum([cands[i]] + [cands[k] for k in exact], balls[i], cands, bits)
        if bits >= MAX_BITS:
            return AbsMinimum([cands[i]] + [cands[k] for k in rivals], balls[i], cands, bits, tied=True)
        bits *= 2


def abs_minimum_for(F, u1, u2) -> AbsMinimum:
    """Poly-Abs for a fundamental matrix (u2^T F u1 = 0) and measured points."""
    return abs_minimum(abs_cost(epipolar_pencil(F), u1, u2))
