"""Symbolic proof of seed 002 §2:4.4 (Poly-Abs): the derivative of s_2(t)."""

from _triangulation import scalars, terms

CLAIM = "hartley-mundy/section-2.4.4/poly-abs-derivative"
STATEMENT = ("For s_2(t) = |t| / sqrt(1 + f^2 t^2) + |ct + d| / sqrt((at + b)^2 + f'^2 (ct + d)^2): s_2'(t) = "
             "omega_1 / (1 + f^2 t^2)^(3/2) - omega_2 (ad - bc)(at + b) / ((at + b)^2 + f'^2 (ct + d)^2)^(3/2), "
             "omega_1 = sign(t), omega_2 = sign(ct + d), wherever t != 0 and ct + d != 0.")
ASSUMPTIONS = ["t != 0 and ct + d != 0 (there |n| = omega n with omega constant near t)",
               "Q1 = 1 + f^2 t^2 > 0 and Q2 = (at+b)^2 + f'^2 (ct+d)^2 > 0 at t"]
ARGUMENT = """
Near such t, |n| / sqrt(Q) = omega n Q^(-1/2) with omega = sign(n) constant, and
(n Q^(-1/2))' = n' Q^(-1/2) - n Q' Q^(-3/2) / 2 = (n' Q - n Q'/2) Q^(-3/2).  Identity (a): with n = t, Q = Q1,
n' Q1 - n Q1'/2 = 1; identity (b): with n = ct + d, Q = Q2, n' Q2 - n Q2'/2 = -(ad - bc)(at + b).  (Identities
written with 2 (n' Q) - n Q' to stay over Z.)
"""


def identities():
    _, G = scalars("a", "b", "c", "d", "f", "g", "t")
    a, b, c, d, f, fp, t = (G[k] for k in "abcdfgt")
    Q1 = 1 + f * f * t * t
    Q2 = (a * t + b) ** 2 + fp * fp * (c * t + d) ** 2
    n2 = c * t + d
    l1, r1 = 2 * Q1 - t * Q1.derivative("t"), 2 + 0 * t
    l2, r2 = 2 * n2.derivative("t") * Q2 - n2 * Q2.derivative("t"), -2 * (a * d - b * c) * (a * t + b)
    yield ("(a) first term: 2 Q1 - t Q1' = 2", l1 - r1, terms(l1, r1))
    yield ("(b) second term: 2 n' Q2 - n Q2' = -2 (ad - bc)(at + b)", l2 - r2, terms(l2, r2))
