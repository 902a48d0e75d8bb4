"""Symbolic proof of seed 002 Proposition 4.18: det J = det H / w^3 for a projectivity of P^2 (H x^ = w x^')."""

from _jacobian import jacobian_argument, jacobian_identity

CLAIM = "hartley-mundy/proposition-4.18"
STATEMENT = "det J = det(H) / w^3 at every x of R^2 off pi_inf, where H x^ = w x^'."
ASSUMPTIONS = ["w = h_{3}^T x^ != 0 (x off pi_inf = h^{-1}(L_inf))"]
ARGUMENT = jacobian_argument(2)


def identities():
    lhs, rhs, checks = jacobian_identity(2)
    for name, p in checks:
        yield (name, p, len(p))
    yield ("(a) det N = det(H) w^1", lhs - rhs, len(lhs) + len(rhs))
