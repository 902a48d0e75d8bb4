"""Symbolic proof of seed 001 (Triggs) §11.1 (catalogue C44): the quadratic epipolar relation F e = 0 (e != 0) implies
the cubic constraint Det F = 0, for every 3x3 matrix F."""

from exactchiral.polynomials import PolyContext, adjugate, det, matmul

CLAIM = "triggs/section-11.1/det-f"
STATEMENT = "adj(F) F = Det(F) I for a generic 3x3 F; hence F e = 0 with e != 0 gives Det(F) e = 0, so Det F = 0."
ASSUMPTIONS = ["e != 0 (the epipole is a point of the projective plane)"]
ARGUMENT = """
Generic F (9 variables).  Each entry of adj(F) F - Det(F) I expands to zero (Cramer's rule).  If F e = 0 then
Det(F) e = adj(F) (F e) = 0, and since some coordinate of e is nonzero, Det F = 0.  The relation F e = 0 is bilinear
(degree 2 in the entries of F and e together), Det F is cubic in F: the quadratic relation implies the cubic one.
"""


def identities():
    P = PolyContext({"f": (3, 3)})
    F = P.matrix("f")
    D = det(F)
    A = matmul(adjugate(F), F)
    for i in range(3):
        for j in range(3):
            rhs = D if i == j else P.constant(0)
            yield (f"(adj(F) F - Det(F) I)[{i + 1}][{j + 1}]", A[i][j] - rhs, len(A[i][j]) + len(rhs))
