"""Symbolic proof of seed 000 Lemma 7 (22): sign(lambda_1 q_4) = sign((a_1 x a_2)^T (b_12 x a_2)) for q not on l_12."""

from _lemma7 import camera_level, cross, dot, free, scale, sub, terms

CLAIM = "chiral-domain/lemma-7/eq-22"
STATEMENT = "For q not on the baseline l_12: sign(lambda_1 q_4) = sign((a_1 x a_2)^T (b_12 x a_2))."
ASSUMPTIONS = ["G_1, G_2 invertible", "lambda_1, lambda_2 != 0 (q is not a centre)", "q not on l_12 (Lemma 6)"]
ARGUMENT = """
With a_i = u_i / (D_i lambda_i), b_12 = beta / (D_1 D_2) (identities (C_i)):
E := (a_1 x a_2)^T (b_12 x a_2) = X / (D_1^2 D_2^3 lambda_1 lambda_2^2), X := (u_1 x u_2)^T (beta x u_2).
(F27) D_2 (u_1 x u_2) = q_4 (beta x u_2) (eq. (27) with denominators cleared; from (F25) D_2 u_1 - D_1 u_2 =
q_4 beta).  (F22) q_4 X = D_2 |u_1 x u_2|^2.  Hence q_4 E = |u_1 x u_2|^2 / (D_1^2 D_2^2 lambda_1 lambda_2^2), whose
sign is sign(lambda_1) when u_1 x u_2 != 0.  Case q_4 != 0: if u_1 x u_2 = 0 then (F26), (F27) give
beta x u_1 = beta x u_2 = 0, so a_1, a_2, b_12 are collinear and q is on l_12 (Lemma 6), excluded; so
sign(E) = sign(lambda_1) / sign(q_4) = sign(lambda_1 q_4).  Case q_4 = 0: (F27) gives u_1 x u_2 = 0, so E = 0 =
sign(lambda_1 q_4).
"""


def identities():
    yield from camera_level()
    D1, D2, q4, u1, u2, beta = free()
    f25 = sub(sub(scale(D2, u1), scale(D1, u2)), scale(q4, beta))
    for k in range(3):
        yield (f"(F25)_{k + 1} D_2 u_1 - D_1 u_2 = q_4 beta", f25[k], terms(f25[k]))
    x12 = cross(u1, u2)
    f27 = sub(scale(D2, x12), scale(q4, cross(beta, u2)))
    for k in range(3):
        yield (f"(F27)_{k + 1} D_2 (u_1 x u_2) = q_4 (beta x u_2)", f27[k], terms(f27[k]))
    X = dot(x12, cross(beta, u2))
    f22 = q4 * X - D2 * dot(x12, x12)
    yield ("(F22) q_4 (u_1 x u_2)^T (beta x u_2) = D_2 |u_1 x u_2|^2", f22, terms(q4 * X, D2 * dot(x12, x12)))
