"""Symbolic proof of seed 002 §2:4.3, (2.22) = (2.23): the optimum of (2.22) lies on a pair of corresponding
epipolar lines at the feet of the perpendiculars, with cost d(u, lambda)^2 + d(u', lambda')^2."""

from _triangulation import cross, det3, dot, foot, scalars, terms

CLAIM = "hartley-mundy/equation-2.23"
STATEMENT = ("min of d(u1, x1)^2 + d(u2, x2)^2 over x2^T F x1 = 0 equals the min of d(u1, lambda)^2 + "
             "d(u2, lambda')^2 over corresponding epipolar lines, attained at the feet of the perpendiculars.")
ASSUMPTIONS = ["F has rank 2 with F e1 = 0", "the lines are finite (l1^2 + l2^2 != 0); d is the Euclidean distance"]
ARGUMENT = """
Identity (a), the expansion of x in a basis: det[e,m,w] x = det[x,m,w] e + det[e,x,w] m + det[e,m,x] w.  With
F e = 0 and x on the line e x m (det[e,m,x] = 0), applying F gives det[e,m,w] F x = det[e,x,w] F m: every point of
the epipolar line lambda = e x m other than e maps to (a multiple of) the same line lambda' = F m, and (b) the
generic rank-2 F = a b^T + c d^T has F (b x d) = 0.  So the feasible pairs of (2.22) are exactly the pairs
(x1, x2) with x1 on some lambda and x2 on its partner lambda' (x1 = e1 lies on every lambda and pairs with every
x2).  On one pair of lines: (c) the foot x^ of the perpendicular from u lies on the line; (d) Pythagoras:
|u - z|^2 = |u - x^|^2 + |z - x^|^2 for every z on the line (denominators W = l1^2 + l2^2 cleared), so the
feet minimise the sum on that pair; (e) |u - x^|^2 W = (l . u)^2, the squared distance d(u, l)^2 W.  Hence min
(2.22) = min over corresponding pairs of d(u1, lambda)^2 + d(u2, lambda')^2, which is (2.23), attained at the
feet, and the feet satisfy the constraint (x^1 on lambda, so F x^1 is a multiple of lambda', which holds x^2).
"""


def identities():
    names = [f"{v}{i}" for v in "emwx" for i in range(1, 4)]
    _, g = scalars(*names)
    e, m, w, x = ([g[f"{v}{i}"] for i in range(1, 4)] for v in "emwx")
    for k in range(3):
        lhs = det3(e, m, w) * x[k]
        rhs = det3(x, m, w) * e[k] + det3(e, x, w) * m[k] + det3(e, m, x) * w[k]
        yield (f"(a) basis expansion, component {k + 1}", lhs - rhs, terms(lhs, rhs))
    names = [f"{v}{i}" for v in "abcd" for i in range(1, 4)]
    _, g = scalars(*names)
    a, b, c, d = ([g[f"{v}{i}"] for i in range(1, 4)] for v in "abcd")
    F = [[a[i] * b[j] + c[i] * d[j] for j in range(3)] for i in range(3)]
    e1 = cross(b, d)
    for i in range(3):
        p = dot(F[i], e1)
        parts = [F[i][j] * e1[j] for j in range(3)]
        yield (f"(b) (a b^T + c d^T)(b x d), component {i + 1}", p, terms(*parts))
    _, g = scalars("l1", "l2", "l3", "x", "y", "s")
    l1, l2, l3, xx, yy, s = (g[k] for k in ("l1", "l2", "l3", "x", "y", "s"))
    X, Y, W = foot([l1, l2, l3], xx, yy)
    on = l1 * X + l2 * Y + l3 * W
    yield ("(c) l . x^ = 0", on, terms(l1 * X, l2 * Y, l3 * W))
    # z = x^/W + s (-l2, l1): (u W - X - s W (-l2)), (v W - Y - s W l1)
    dz = [xx * W - X + s * W * l2, yy * W - Y - s * W * l1]
    d0 = [xx * W - X, yy * W - Y]
    lhs = dz[0] ** 2 + dz[1] ** 2
    rhs = d0[0] ** 2 + d0[1] ** 2 + s * s * W * W * (l1 * l1 + l2 * l2)
    yield ("(d) |u - z|^2 = |u - x^|^2 + |z - x^|^2 (times W^2)", lhs - rhs, terms(lhs, rhs))
    lhs = d0[0] ** 2 + d0[1] ** 2
    rhs = W * (l1 * xx + l2 * yy + l3) ** 2
    yield ("(e) |u - x^|^2 W^2 = W (l . u)^2", lhs - rhs, terms(lhs, rhs))
