"""Symbolic proof of seed 002 §2:4.4 (Poly-Abs): the squared critical equation is a polynomial of degree 8."""

from _triangulation import scalars, terms

CLAIM = "hartley-mundy/section-2.4.4/poly-abs-octic"
STATEMENT = ("s_2'(t) = 0 implies ((at+b)^2 + f'^2 (ct+d)^2)^3 - (ad-bc)^2 (at+b)^2 (1 + f^2 t^2)^3 = 0, a polynomial "
             "of degree <= 8 whose t^8 coefficient is -a^2 f^6 (ad - bc)^2 (degree 8 iff a f (ad - bc) != 0); it is "
             "B_1^2 D_2^3 - B_2^2 D_1^3 with B_k = n_k' D_k - n_k D_k'/2 for n_1 = -t, D_1 = 1 + f^2 t^2, "
             "n_2 = ct + d, D_2 = (at+b)^2 + f'^2 (ct+d)^2.")
ASSUMPTIONS = ["t is a smooth point (t != 0, ct + d != 0), as for the derivative"]
ARGUMENT = """
By the derivative (proved in hartley_mundy_section_2_4_4_poly_abs_derivative), s_2' = 0 means
omega_1 Q1^(-3/2) = omega_2 (ad - bc)(at + b) Q2^(-3/2); squaring and multiplying by Q1^3 Q2^3 > 0 gives
Q2^3 = (ad-bc)^2 (at+b)^2 Q1^3.  Identity (a): 2 B_1 = -2 and 2 B_2 = -2 (ad - bc)(at + b), so
B_1^2 D_2^3 - B_2^2 D_1^3 is the printed polynomial.  Identity (b): the printed polynomial minus
(-a^2 f^6 (ad - bc)^2) t^8 has no t^8 term and no higher one: the t-degree of each part is read off the expanded
polynomial (Q2^3 has t-degree 6, (at+b)^2 Q1^3 has t-degree 8 with leading coefficient a^2 f^6).
"""


def identities():
    ctx, G = scalars("a", "b", "c", "d", "f", "g", "t")
    a, b, c, d, f, fp, t = (G[k] for k in "abcdfgt")
    Q1 = 1 + f * f * t * t
    Q2 = (a * t + b) ** 2 + fp * fp * (c * t + d) ** 2
    det = a * d - b * c
    n1, n2 = -t, c * t + d
    B1x2 = 2 * n1.derivative("t") * Q1 - n1 * Q1.derivative("t")
    B2x2 = 2 * n2.derivative("t") * Q2 - n2 * Q2.derivative("t")
    printed = Q2 ** 3 - det ** 2 * (a * t + b) ** 2 * Q1 ** 3
    yield ("(a1) 2 B_1 = -2", B1x2 + 2, terms(B1x2))
    yield ("(a2) 2 B_2 = -2 (ad - bc)(at + b)", B2x2 + 2 * det * (a * t + b), terms(B2x2))
    general = B1x2 ** 2 * Q2 ** 3 - B2x2 ** 2 * Q1 ** 3
    yield ("(a3) 4 (B_1^2 D_2^3 - B_2^2 D_1^3) = 4 x the printed polynomial", general - 4 * printed,
           terms(general, printed))
    rest = printed + a * a * f ** 6 * det ** 2 * t ** 8
    # (b) rest has t-degree <= 7: its part of t-degree >= 8 (the terms whose exponent of t, the last variable,
    # is >= 8) is the zero polynomial
    high = ctx.from_dict({e: c for e, c in rest.to_dict().items() if e[-1] >= 8})
    yield ("(b) no t^k, k >= 8, besides -a^2 f^6 (ad - bc)^2 t^8", high, terms(rest))
