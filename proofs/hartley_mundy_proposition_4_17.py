"""Symbolic proof of seed 002 Proposition 4.17: det J = det H / w^4 for a projectivity of P^3 (H x^ = w x^')."""

from _jacobian import jacobian_identity

CLAIM = "hartley-mundy/proposition-4.17"
STATEMENT = "det J = det(H) / w^4 at every x of R^3 off pi_inf, where H x^ = w x^'."
ASSUMPTIONS = ["w = h_{4}^T x^ != 0 (x off pi_inf = h^{-1}(L_inf))"]
ARGUMENT = """
h(x~) = (y_1 / w, ..., y_3 / w) with y = H x^, w = y_4 (polynomials in the generic entries of H and x).
By the quotient rule J_ij = N_ij / w^2 with N_ij = (dy_i/dx_j) w - y_i (dw/dx_j), the derivatives taken
symbolically.  Identity (a): det N = det(H) w^2 (matrix determinant lemma).  Hence
det J = det N / w^6 = det(H) / w^4.  For n = 3, w^4 > 0, so h is orientation-preserving (det J > 0) at every
point of R^3 - pi_inf iff det H > 0 (Prop. 4.17); for n = 2, w^3 has the sign of w, so h is orientation-preserving
at u iff w det H > 0 (Prop. 4.18).
"""


def identities():
    lhs, rhs, checks = jacobian_identity(3)
    for name, p in checks:
        yield (name, p, len(p))
    yield ("(a) det N = det(H) w^2", lhs - rhs, len(lhs) + len(rhs))
