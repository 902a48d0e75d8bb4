"""Symbolic proof of seed 002 (3.4), (3.5): I_1 and I_2 of four lines do not depend on the points chosen on the
lines and are invariant under collineations."""

from exactchiral.polynomials import PolyContext, det, matmul, transpose

CLAIM = "hartley-mundy/equation-3.4"
STATEMENT = ("|l_i l_j| = det[a_i; b_i; a_j; b_j] becomes det D_i det D_j |l_i l_j| when [a_i; b_i] is replaced "
             "by D_i [a_i; b_i], and det H |l_i l_j| when every point x is replaced by H x; hence I_1 and I_2 are "
             "unchanged.")
ASSUMPTIONS = ["det D_i != 0 (two distinct points on each line)", "det H != 0 (a collineation)",
               "the denominators of (3.4), (3.5) are nonzero where I_1, I_2 are evaluated"]
ARGUMENT = """
(a) With M = [a_i; b_i; a_j; b_j] (generic 4x4) and [a'_i; b'_i; a'_j; b'_j] = diag(D_i, D_j) M (generic 2x2 D_i,
D_j): det(diag(D_i, D_j) M) = det D_i det D_j det M, expanded.  (b) With the points transformed, the matrix of
rows (H x)^T is M H^T: det(M H^T) = det M det H, expanded.  In I_1 = |12||34| / (|13||24|) and
I_2 = |12||34| / (|14||23|) each line appears once in the numerator and once in the denominator, so the factors
det D_k cancel, and det H appears twice above and twice below.
"""


def identities():
    P = PolyContext({"m": (4, 4), "d": (2, 2), "e": (2, 2), "h": (4, 4)})
    M, Di, Dj, H = P.matrix("m"), P.matrix("d"), P.matrix("e"), P.matrix("h")
    z = P.constant(0)
    block = [Di[0] + [z, z], Di[1] + [z, z], [z, z] + Dj[0], [z, z] + Dj[1]]
    lhs = det(matmul(block, M))
    rhs = det(Di) * det(Dj) * det(M)
    yield ("(a) det(diag(D_i, D_j) M) = det D_i det D_j det M", lhs - rhs, len(lhs) + len(rhs))
    lhs = det(matmul(M, transpose(H)))
    rhs = det(M) * det(H)
    yield ("(b) det(M H^T) = det M det H", lhs - rhs, len(lhs) + len(rhs))
