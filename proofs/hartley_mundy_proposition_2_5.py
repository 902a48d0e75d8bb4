"""Symbolic proof of seed 002 Proposition 2.5: for P = [I | 0] and P' = [M | t], P'^T ([t]_x M) P is skew-symmetric
(so F = t x M by Proposition 2.3), for every M (singular or not) and t."""

from _fundamental import skew

from exactchiral.polynomials import PolyContext, matmul, transpose

CLAIM = "hartley-mundy/proposition-2.5"
STATEMENT = "P'^T [t]_x M [I | 0] + (P'^T [t]_x M [I | 0])^T = 0 for P' = [M | t], any M and t."
ASSUMPTIONS = ["none for the identity; F = t x M is *the* fundamental matrix when the centres differ "
               "(Proposition 2.3 and the uniqueness argument of §2:2.2)"]
ARGUMENT = """
Generic M (3x3) and t, 12 variables.  A = P'^T [t]_x M [I | 0] is the 4x4 matrix [[M^T [t]_x M, 0], [t^T [t]_x M, 0]];
each entry of A + A^T expands to zero (M^T [t]_x M is skew because [t]_x is, and t^T [t]_x = 0), which is the
report's proof.  By Proposition 2.3, (P, P') is then a realisation of F = [t]_x M.
"""


def identities():
    P = PolyContext({"m": (3, 3), "t": (3, 1)})
    M, t = P.matrix("m"), P.vector("t")
    z = t[0] - t[0]
    Pp = [M[i] + [t[i]] for i in range(3)]
    I0 = [[z + (1 if i == j else 0) for j in range(4)] for i in range(3)]
    A = matmul(matmul(transpose(Pp), matmul(skew(t), M)), I0)
    for i in range(4):
        for j in range(i, 4):
            s = A[i][j] + A[j][i]
            yield (f"(A + A^T) entry ({i + 1},{j + 1})", s, len(A[i][j]) + len(A[j][i]))
