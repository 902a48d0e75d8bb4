"""Symbolic proof of the identity after seed 002 Proposition 2.2: M^* [t]_x = [M t]_x M for every 3x3 M and t,
with M^* the cofactor matrix (det(M) M^{-T} when M is invertible)."""

from _fundamental import cofactor, entries_zero, skew

from exactchiral.polynomials import PolyContext, matmul

CLAIM = "hartley-mundy/proposition-2.2/identity"
STATEMENT = "cof(M) [t]_x = [M t]_x M for all 3x3 M and 3-vectors t."
ASSUMPTIONS = ["none (singular M included); M^* read as the cofactor matrix, which the report does not define"]
ARGUMENT = """
Generic M (9 variables) and t (3): each entry of cof(M)[t]_x - [Mt]_x M expands to zero.  (With the adjugate
cof(M)^T in place of cof(M) the entries do not vanish: the identity needs the cofactor matrix.)
"""


def identities():
    P = PolyContext({"m": (3, 3), "t": (3, 1)})
    M, t = P.matrix("m"), P.vector("t")
    Mt = [row[0] * t[0] + row[1] * t[1] + row[2] * t[2] for row in M]
    yield from entries_zero("cof(M)[t]_x = [Mt]_x M", matmul(cofactor(M), skew(t)), matmul(skew(Mt), M))
