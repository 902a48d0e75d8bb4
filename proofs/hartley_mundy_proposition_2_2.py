"""Symbolic proof of seed 002 Proposition 2.2 and its supporting identity M^* [t]_x = [M t]_x M (M^* the cofactor
matrix), with the exact scale factors between the three formulas."""

from _fundamental import cofactor, entries_zero, skew

from exactchiral.polynomials import PolyContext, adjugate, matmul, transpose

CLAIM = "hartley-mundy/proposition-2.2"
STATEMENT = ("For P = [M | -M c], P' = [M' | -M' c'] (M, M' non-singular), d = c' - c: [M' d]_x M' M^{-1} = "
             "det(M') M'^{-T} [d]_x M^{-1} and (M' M^{-1})^{-T} [M d]_x = det(M) M'^{-T} [d]_x M^{-1}; so the three "
             "formulas are one projective matrix (equal up to the factors det M', det M).")
ASSUMPTIONS = ["det M != 0, det M' != 0 (finite cameras)", "M^* is the cofactor matrix det(M) M^{-T} (the "
               "transpose of the adjugate; the report does not define M^*)"]
ARGUMENT = """
Generic M, M' (3x3) and d (3-vector), 21 variables.  (I) cof(M)[d]_x = [M d]_x M for every M (the report's
identity M^*[t]_x = [Mt]_x M with M^* = cof(M)).  With the inverses written as adj/det:
form1 * det M = [M'd]_x M' adj(M) and det M' det M * form2 = cof(M') [d]_x adj(M) (M'^{-T} = cof(M')/det M');
(II) [M'd]_x M' adj(M) = cof(M')[d]_x adj(M) gives form1 = det(M') form2.  (M'M^{-1})^{-T} = cof(M') M^T / det M',
so det M' * form3 = cof(M') M^T [Md]_x and det M' det M * form2 = cof(M')[d]_x adj(M); (III)
cof(M') M^T [M d]_x = cof(M') [d]_x adj(M) gives form3 = det(M) form2.
"""


def identities():
    P = PolyContext({"m": (3, 3), "n": (3, 3), "d": (3, 1)})
    M, N, d = P.matrix("m"), P.matrix("n"), P.vector("d")
    Md = [row[0] * d[0] + row[1] * d[1] + row[2] * d[2] for row in M]
    Nd = [row[0] * d[0] + row[1] * d[1] + row[2] * d[2] for row in N]
    yield from entries_zero("(I) cof(M)[d]_x = [Md]_x M", matmul(cofactor(M), skew(d)), matmul(skew(Md), M))
    adjM = adjugate(M)
    yield from entries_zero("(II) [M'd]_x M' adj M = cof(M')[d]_x adj M", matmul(matmul(skew(Nd), N), adjM),
                            matmul(matmul(cofactor(N), skew(d)), adjM))
    yield from entries_zero("(III) cof(M') M^T [Md]_x = cof(M')[d]_x adj M",
                            matmul(matmul(cofactor(N), transpose(M)), skew(Md)),
                            matmul(matmul(cofactor(N), skew(d)), adjM))
