"""Symbolic proof of seed 000 Lemma 7 (24): sign(lambda_1 lambda_2) = sign((b_12 x a_1)^T (b_12 x a_2)), q not on l_12."""

from _lemma7 import camera_level, cross, dot, free, scale, sub, terms

CLAIM = "chiral-domain/lemma-7/eq-24"
STATEMENT = "For q not on the baseline l_12: sign(lambda_1 lambda_2) = sign((b_12 x a_1)^T (b_12 x a_2))."
ASSUMPTIONS = ["G_1, G_2 invertible", "lambda_1, lambda_2 != 0 (q is not a centre)", "q not on l_12 (Lemma 6)"]
ARGUMENT = """
E := (b_12 x a_1)^T (b_12 x a_2) = Z / (D_1^3 D_2^3 lambda_1 lambda_2), Z := (beta x u_1)^T (beta x u_2).
(F28) D_2 (beta x u_1) = D_1 (beta x u_2) (eq. (28) with denominators cleared).  (F24) D_2 Z = D_1 |beta x u_2|^2.
So E = |beta x u_2|^2 / (D_1^2 D_2^4 lambda_1 lambda_2), of sign sign(lambda_1 lambda_2) when beta x u_2 != 0.
If beta x u_2 = 0 then a_2 is parallel to b_12 (u_2 != 0 as q != c_2) and, by (F28), so is a_1: if q_4 != 0,
a_1, a_2, b_12 are collinear and q is on l_12 (Lemma 6); if q_4 = 0, q = (r, 0) with r parallel to a_2 and to
b_12, the baseline's point at infinity, again on l_12.  Both are excluded.
"""


def identities():
    yield from camera_level()
    D1, D2, q4, u1, u2, beta = free()
    f28 = sub(scale(D2, cross(beta, u1)), scale(D1, cross(beta, u2)))
    for k in range(3):
        yield (f"(F28)_{k + 1} D_2 (beta x u_1) = D_1 (beta x u_2)", f28[k], terms(f28[k]))
    b2 = cross(beta, u2)
    Z = dot(cross(beta, u1), b2)
    f24 = D2 * Z - D1 * dot(b2, b2)
    yield ("(F24) D_2 (beta x u_1)^T (beta x u_2) = D_1 |beta x u_2|^2", f24, terms(D2 * Z, D1 * dot(b2, b2)))
