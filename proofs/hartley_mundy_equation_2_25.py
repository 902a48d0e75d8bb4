"""Symbolic proof of seed 002 (2.25): the derivative of s(t) (2.24)."""

from _triangulation import scalars, terms

CLAIM = "hartley-mundy/equation-2.25"
STATEMENT = ("s'(t) = 2t/(1 + f^2 t^2)^2 - 2(ad - bc)(at + b)(ct + d)/((at + b)^2 + f'^2 (ct + d)^2)^2 for s of "
             "(2.24).")
ASSUMPTIONS = ["the denominators Q1 = 1 + f^2 t^2 and Q2 = (at+b)^2 + f'^2 (ct+d)^2 do not vanish at t"]
ARGUMENT = """
By the quotient rule (N/Q)' = (N' Q - N Q') / Q^2, derivatives taken symbolically in t.  Identity (a):
(t^2)' Q1 - t^2 Q1' = 2t; identity (b): ((ct+d)^2)' Q2 - (ct+d)^2 Q2' = -2(ad - bc)(at+b)(ct+d).  Dividing by
Q1^2 and Q2^2 gives the two printed terms of (2.25).
"""


def identities():
    _, G = scalars("a", "b", "c", "d", "f", "g", "t")
    a, b, c, d, f, fp, t = (G[k] for k in "abcdfgt")
    Q1 = 1 + f * f * t * t
    N1 = t * t
    Q2 = (a * t + b) ** 2 + fp * fp * (c * t + d) ** 2
    N2 = (c * t + d) ** 2
    l1, r1 = N1.derivative("t") * Q1 - N1 * Q1.derivative("t"), 2 * t
    l2, r2 = N2.derivative("t") * Q2 - N2 * Q2.derivative("t"), -2 * (a * d - b * c) * (a * t + b) * (c * t + d)
    yield ("(a) quotient rule, first term", l1 - r1, terms(l1, r1))
    yield ("(b) quotient rule, second term", l2 - r2, terms(l2, r2))
