"""Symbolic proof of seed 000 Lemma 7 (23): sign(lambda_2 q_4) = sign((a_1 x a_2)^T (b_12 x a_1)) for q not on l_12."""

from _lemma7 import camera_level, cross, dot, free, scale, sub, terms

CLAIM = "chiral-domain/lemma-7/eq-23"
STATEMENT = "For q not on the baseline l_12: sign(lambda_2 q_4) = sign((a_1 x a_2)^T (b_12 x a_1))."
ASSUMPTIONS = ["G_1, G_2 invertible", "lambda_1, lambda_2 != 0 (q is not a centre)", "q not on l_12 (Lemma 6)"]
ARGUMENT = """
E := (a_1 x a_2)^T (b_12 x a_1) = Y / (D_1^3 D_2^2 lambda_1^2 lambda_2), Y := (u_1 x u_2)^T (beta x u_1).
(F26) -D_1 (u_2 x u_1) = q_4 (beta x u_1) (eq. (26) with denominators cleared).  (F23) q_4 Y = D_1 |u_1 x u_2|^2.
So q_4 E = |u_1 x u_2|^2 / (D_1^2 D_2^2 lambda_1^2 lambda_2), of sign sign(lambda_2) when u_1 x u_2 != 0; as for (22),
u_1 x u_2 = 0 with q_4 != 0 puts q on l_12, and q_4 = 0 forces u_1 x u_2 = 0 and E = 0.  Hence
sign(E) = sign(lambda_2 q_4): note the roles — the factor b_12 x a_1 goes with lambda_2, which is why the
proof of Lemma 1's (35)/(37) (b_ij x a_i paired with lambda_i) is an erratum.
"""


def identities():
    yield from camera_level()
    D1, D2, q4, u1, u2, beta = free()
    f26 = sub(scale(-D1, cross(u2, u1)), scale(q4, cross(beta, u1)))
    for k in range(3):
        yield (f"(F26)_{k + 1} -D_1 (u_2 x u_1) = q_4 (beta x u_1)", f26[k], terms(f26[k]))
    x12 = cross(u1, u2)
    Y = dot(x12, cross(beta, u1))
    f23 = q4 * Y - D1 * dot(x12, x12)
    yield ("(F23) q_4 (u_1 x u_2)^T (beta x u_1) = D_1 |u_1 x u_2|^2", f23, terms(q4 * Y, D1 * dot(x12, x12)))
