"""Symbolic proof of the oriented form of seed 002 (2.13): F P = -[P' c_P]_x P' for every pair of 3x4 matrices,
with F of (5.19) and c_P the Cramer centre (c_4 = det M)."""

from _fundamental import entries_zero, fundamental_519, skew

from exactchiral.polynomials import PolyContext, cramer_center, matmul

CLAIM = "hartley-mundy/equation-2.13/oriented"
STATEMENT = "F P = kappa [e']_x P' with kappa = -1, F = F_(5.19)(P, P') and e' = P' c_P, for all P, P'."
ASSUMPTIONS = ["none: a polynomial identity in the 24 entries of P and P' (cameras at infinity included)"]
ARGUMENT = """
Generic P, P' (3x4 each), 24 variables.  Each of the 12 entries of F P + [P' c_P]_x P' expands to zero, with
F_{ji} = (-1)^{i+j} det[~p^i; ~p'^j] (5.19) and c_P the Cramer centre.  Hence for x with P x = w u and
P' x = w' u': w F u = F P x = -[e']_x P' x = -w' (e' x u'), so (e' x u') . F u = -(w'/w) |e' x u'|^2 and
sign((e' x u') . F u) = -sign(w w') whenever u' is not the epipole.
"""


def identities():
    P = PolyContext({"a": (3, 4), "b": (3, 4)})
    A, B = P.matrix("a"), P.matrix("b")
    c = cramer_center(A)
    e2 = [B[i][0] * c[0] + B[i][1] * c[1] + B[i][2] * c[2] + B[i][3] * c[3] for i in range(3)]
    L = matmul(fundamental_519(A, B), A)
    R = matmul(skew(e2), B)
    neg = [[-x for x in row] for row in R]
    yield from entries_zero("F P = -[P' c_P]_x P'", L, neg)
