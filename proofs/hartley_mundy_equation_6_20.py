"""Symbolic proof of seed 002 (6.20): the QR decomposition of R diag(alpha, 1, 1)."""

from exactchiral.polynomials import PolyContext

CLAIM = "hartley-mundy/equation-6.20"
STATEMENT = ("For a rotation R = (r_ij) and alpha > 0, with A = (1 - r31^2) + alpha^2 r31^2 and "
             "B = r11^2 + alpha^2 (1 - r11^2), the matrix K'' = (1 / sqrt(AB)) [[alpha sqrt(A), (alpha^2 - 1) r11 r21, "
             "(alpha^2 - 1) r11 r31 sqrt(B)], [0, B, (alpha^2 - 1) r21 r31 sqrt(B)], [0, 0, A sqrt(B)]] satisfies "
             "K'' K''^T = I + (alpha^2 - 1) r_1 r_1^T = R diag(alpha, 1, 1) (R diag(alpha, 1, 1))^T, so "
             "R diag(alpha, 1, 1) = K'' R'' with R'' a rotation.")
ASSUMPTIONS = ["r_1 = (r11, r21, r31) is a unit vector (the first column of a rotation), written as "
               "n / N with n = (2 u w, 2 v w, w^2 - u^2 - v^2), N = u^2 + v^2 + w^2 (every rational unit vector but "
               "(0, 0, -1) is of this form; the remaining case follows by continuity of both sides)",
               "alpha > 0"]
ARGUMENT = """
Write M = sqrt(AB) K''.  In M M^T the square roots enter only as sqrt(A)^2 = A (entry (1,1), column 1 being
(alpha sqrt(A), 0, 0)) and sqrt(B)^2 = B (column 3 has the common factor sqrt(B)), so each entry of M M^T is a
rational function of (alpha, r): (M M^T)_ij = M_i1 M_j1 + M_i2 M_j2 + B M'_i3 M'_j3 with M' the third column without
sqrt(B).  The identities (i, j) say (M M^T)_ij = A B (delta_ij + (alpha^2 - 1) r_i r_j) after substituting
r_i = n_i / N and clearing the common denominator N^6 (both sides multiplied by N^6; N != 0).  Hence
K'' K''^T = I + (alpha^2 - 1) r_1 r_1^T.  Identity (Gram): R diag(alpha^2, 1, 1) R^T = I + (alpha^2 - 1) r_1 r_1^T
for R with orthonormal columns (R R^T = I is used as r_1 r_1^T + r_2 r_2^T + r_3 r_3^T = I, so the identity is
R diag(alpha^2 - 1, 0, 0) R^T = (alpha^2 - 1) r_1 r_1^T, an expansion).  K'' is upper triangular with diagonal
alpha / sqrt(B), sqrt(B / A), sqrt(A), all positive since A, B >= min(1, alpha^2) > 0; so K'' is the unique
reversed-Cholesky factor of R diag(alpha^2, 1, 1) R^T, i.e. R diag(alpha, 1, 1) = K'' R'' with
R'' = K''^{-1} R diag(alpha, 1, 1) orthogonal of determinant alpha / (det K'') = alpha / alpha = 1.
"""


class _Frac:
    """A polynomial over N^k (k a nonnegative power of the fixed denominator N)."""

    def __init__(self, num, k, N):
        self.num, self.k, self.N = num, k, N

    def _lift(self, k):
        return self.num * self.N ** (k - self.k)

    def __add__(self, o):
        k = max(self.k, o.k)
        return _Frac(self._lift(k) + o._lift(k), k, self.N)

    def __sub__(self, o):
        k = max(self.k, o.k)
        return _Frac(self._lift(k) - o._lift(k), k, self.N)

    def __mul__(self, o):
        if not isinstance(o, _Frac):
            return _Frac(self.num * o, self.k, self.N)
        return _Frac(self.num * o.num, self.k + o.k, self.N)


def identities():
    pc = PolyContext({"al": (1, 1), "u": (1, 1), "v": (1, 1), "w": (1, 1), "s": (3, 3)})
    al = pc.matrix("al")[0][0]
    u, v, w = (pc.matrix(x)[0][0] for x in "uvw")
    N = u * u + v * v + w * w
    n = [2 * u * w, 2 * v * w, w * w - u * u - v * v]
    r = [_Frac(x, 1, N) for x in n]
    one = _Frac(pc.constant(1), 0, N)
    a2 = _Frac(al * al, 0, N)
    t = a2 - one  # alpha^2 - 1
    A = (one - r[2] * r[2]) + a2 * r[2] * r[2]
    B = r[0] * r[0] + a2 * (one - r[0] * r[0])
    zero = _Frac(pc.constant(0), 0, N)
    col1 = [None, zero, zero]  # entry (1,1) handled through alpha^2 A
    col2 = [t * r[0] * r[1], B, zero]
    col3 = [t * r[0] * r[2], t * r[1] * r[2], A]  # times sqrt(B)
    for i in range(3):
        for j in range(i, 3):
            lhs = col2[i] * col2[j] + B * col3[i] * col3[j]
            if i == 0 and j == 0:
                lhs = lhs + a2 * A
            rhs = A * B * ((one if i == j else zero) + t * r[i] * r[j])
            diff = lhs - rhs
            yield f"(M M^T)_{i + 1}{j + 1}", diff.num, len(lhs.num) + len(rhs.num)
    # Gram identity for a generic matrix S with orthonormal columns: S diag(t, 0, 0) S^T = t s_1 s_1^T
    S = pc.matrix("s")
    for i in range(3):
        for j in range(3):
            g = sum((S[i][k] * S[j][k] * (al * al - 1 if k == 0 else 0) for k in range(3)), pc.constant(0))
            yield f"Gram_{i + 1}{j + 1}", g - (al * al - 1) * S[i][0] * S[j][0], 2
