"""Symbolic proof of seed 002 (2.26): the numerator of s'(t) and its degree."""

from _triangulation import scalars, terms

CLAIM = "hartley-mundy/equation-2.26"
STATEMENT = ("s'(t) (Q1 Q2)^2 / 2 = f(t) = t Q2^2 - (ad - bc) Q1^2 (at+b)(ct+d) (2.26), a polynomial of degree <= 6 "
             "whose t^6 coefficient is -a c f^4 (ad - bc).")
ASSUMPTIONS = ["Q1 = 1 + f^2 t^2 and Q2 = (at+b)^2 + f'^2 (ct+d)^2 (positive for real t when ad - bc != 0 and "
               "f' != 0; see the claim for the poles)"]
ARGUMENT = """
(a) Over the common denominator Q1^2 Q2^2, (2.25) has numerator 2t Q2^2 - 2(ad-bc)(at+b)(ct+d) Q1^2 = 2 f(t);
so the critical points of s where Q1 Q2 != 0 are the roots of f.  (b) t Q2^2 has degree <= 5 and
Q1^2 (at+b)(ct+d) degree <= 6, so f has degree <= 6, and its t^6 coefficient is -(ad-bc) f^4 a c (identity (b):
f(t) minus that times t^6 has no term of degree >= 6).  Hence deg f = 6 exactly when a c f (ad - bc) != 0.
"""


def identities():
    _, G = scalars("a", "b", "c", "d", "f", "g", "t")
    a, b, c, d, f, fp, t = (G[k] for k in "abcdfgt")
    Q1 = 1 + f * f * t * t
    Q2 = (a * t + b) ** 2 + fp * fp * (c * t + d) ** 2
    ft = t * Q2 ** 2 - (a * d - b * c) * Q1 ** 2 * (a * t + b) * (c * t + d)
    num = 2 * t * Q2 ** 2 - 2 * (a * d - b * c) * (a * t + b) * (c * t + d) * Q1 ** 2
    yield ("(a) numerator of (2.25) = 2 f(t)", num - 2 * ft, terms(num, ft))
    rest = ft + a * c * f ** 4 * (a * d - b * c) * t ** 6
    high = sum((coef * mono for mono, coef in _high_terms(rest, 6)), a * 0)
    yield ("(b) f(t) + a c f^4 (ad - bc) t^6 has no term t^k, k >= 6", high, terms(rest))


def _high_terms(p, k):
    """(monomial, coefficient) pairs of p whose degree in t (the last generator) is >= k."""
    ctx = p.context()
    gens = ctx.gens()
    out = []
    for exps, coef in zip(p.monoms(), p.coeffs()):
        if exps[-1] >= k:
            mono = gens[0] ** 0
            for g, e in zip(gens, exps):
                mono = mono * g ** e
            out.append((mono, coef))
    return out
