"""Symbolic proof of seed 002 Proposition 4.17: det J = det H / w^4 for a projectivity of P^3 (H x^ = w x^')."""

from _jacobian import jacobian_argument, jacobian_identity

CLAIM = "hartley-mundy/proposition-4.17"
STATEMENT = "det J = det(H) / w^4 at every x of R^3 off pi_inf, where H x^ = w x^'."
ASSUMPTIONS = ["w = h_{4}^T x^ != 0 (x off pi_inf = h^{-1}(L_inf))"]
ARGUMENT = jacobian_argument(3)


def identities():
    lhs, rhs, checks = jacobian_identity(3)
    for name, p in checks:
        yield (name, p, len(p))
    yield ("(a) det N = det(H) w^2", lhs - rhs, len(lhs) + len(rhs))
