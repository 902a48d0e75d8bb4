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


def jacobian_argument(n: int) -> str:
    """The shared ARGUMENT of the Prop. 4.17 (n = 3) and 4.18 (n = 2) proofs."""
    return """
h(x~) = (y_1 / w, ..., y_{n} / w) with y = H x^, w = y_{n1} (polynomials in the generic entries of H and x).
By the quotient rule J_ij = N_ij / w^2 with N_ij = (dy_i/dx_j) w - y_i (dw/dx_j), the derivatives taken
symbolically.  Identity (a): det N = det(H) w^{nm1} (matrix determinant lemma).  Hence
det J = det N / w^{two_n} = det(H) / w^{n1}.  For n = 3, w^4 > 0, so h is orientation-preserving (det J > 0) at every
point of R^3 - pi_inf iff det H > 0 (Prop. 4.17); for n = 2, w^3 has the sign of w, so h is orientation-preserving
at u iff w det H > 0 (Prop. 4.18).
""".format(n=n, n1=n + 1, nm1=n - 1, two_n=2 * n)
