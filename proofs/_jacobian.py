"""Shared: the numerator matrix of the Jacobian of x~ -> (H x^)_{1..n} / (H x^)_{n+1}, from polynomial
derivatives (quotient rule: w^2 d(y_i / w)/dx_j = (dy_i/dx_j) w - y_i (dw/dx_j))."""

from exactchiral.polynomials import PolyContext, det


def jacobian_identity(n: int):
    P = PolyContext({"h": (n + 1, n + 1), "x": (n, 1)})
    H, x = P.matrix("h"), P.vector("x")
    one = P.constant(1)
    xh = list(x) + [one]
    y = [sum((H[i][k] * xh[k] for k in range(1, n + 1)), H[i][0] * xh[0]) for i in range(n + 1)]
    w = y[n]
    names = [f"x{j + 1}" for j in range(n)]
    Jnum = [[y[i].derivative(names[j]) * w - y[i] * w.derivative(names[j]) for j in range(n)] for i in range(n)]
    lhs = det(Jnum)
    rhs = det(H) * w ** (n - 1)
    checks = [(f"dw/dx_{j + 1} = h_{n + 1},{j + 1}", w.derivative(names[j]) - H[n][j]) for j in range(n)]
    return lhs, rhs, checks
