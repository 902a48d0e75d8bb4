"""Symbolic proof of seed 002 Definition 4.8 and the facts stated after it: for every 3x4 matrix P and 4-vector v,
det(P / v^T) = v^T c_P with c_i = (-1)^i det P^(i); p_i^T c_P = 0 (so P c_P = 0); c_4 = det M."""

from _homography import dot

from exactchiral.polynomials import PolyContext, cramer_center, det

CLAIM = "hartley-mundy/definition-4.8"
STATEMENT = "det(P / v^T) = v^T c_P for all v; P c_P = 0; c_4 = det M (P = [M | v])."
ASSUMPTIONS = ["none: the identities hold for every 3x4 P and every v (no rank condition is used)"]
ARGUMENT = """
Generic P = (a_ij) (12 variables) and v (4 variables).  Identity (a): det of the 4x4 matrix [P; v^T] minus
v . c(P) expands to zero, c the Cramer centre c_i = (-1)^i det P^(i) (the cofactor expansion along the last row,
which is what the report says).  Identities (b_i): det [P; p_i^T] has a repeated row, so p_i . c(P) = 0 for
i = 1, 2, 3, i.e. P c_P = 0 (the centre, when rank P = 3 so that c_P != 0).  Identity (c): c_4 = det of the
left 3x3 block M (the sign (-1)^4 = +1).
"""


def identities():
    P = PolyContext({"a": (3, 4), "v": (4, 1)})
    A, v = P.matrix("a"), P.vector("v")
    c = cramer_center(A)
    lhs = det(A + [v])
    rhs = dot(v, c)
    yield ("(a) det(P / v^T) = v^T c_P", lhs - rhs, len(lhs) + len(rhs))
    for i in range(3):
        p = dot(A[i], c)
        yield (f"(b{i + 1}) p_{i + 1}^T c_P = 0", p, len(p))
    M = [row[:3] for row in A]
    d = det(M)
    yield ("(c) c_4 = det M", c[3] - d, len(c[3]) + len(d))
