"""Symbolic proof of the displays (25)-(28) in the proof of seed 000 Lemma 7 (generic finite cameras)."""

from _lemma7 import camera_level, cross, free, scale, sub, terms

CLAIM = "chiral-domain/lemma-7/eq-25-28"
STATEMENT = ("lambda_1 a_1 - lambda_2 a_2 = q_4 b (25); -lambda_2 (a_2 x a_1) = q_4 (b x a_1) (26); "
             "lambda_1 (a_1 x a_2) = q_4 (b x a_2) (27); lambda_1 (b x a_1) = lambda_2 (b x a_2) (28).")
ASSUMPTIONS = ["G_1, G_2 invertible", "lambda_1, lambda_2 != 0 (q is not a centre)"]
ARGUMENT = """
With a_i = u_i / (D_i lambda_i), b = beta / (D_1 D_2) (identities (C_i)), multiplying (25) by D_1 D_2 gives (F25)
D_2 u_1 - D_1 u_2 = q_4 beta; (26) times D_1^2 D_2 lambda_1 is (F26) -D_1 (u_2 x u_1) = q_4 (beta x u_1); (27) times
D_1 D_2^2 lambda_2 is (F27) D_2 (u_1 x u_2) = q_4 (beta x u_2); (28) times D_1^2 D_2^2 is (F28)
D_2 (beta x u_1) = D_1 (beta x u_2).  The multipliers are nonzero, so (F25)-(F28) are equivalent to (25)-(28).
"""


def identities():
    yield from camera_level()
    D1, D2, q4, u1, u2, beta = free()
    rows = {
        "(F25) D_2 u_1 - D_1 u_2 = q_4 beta": sub(sub(scale(D2, u1), scale(D1, u2)), scale(q4, beta)),
        "(F26) -D_1 (u_2 x u_1) = q_4 (beta x u_1)": sub(scale(-D1, cross(u2, u1)), scale(q4, cross(beta, u1))),
        "(F27) D_2 (u_1 x u_2) = q_4 (beta x u_2)": sub(scale(D2, cross(u1, u2)), scale(q4, cross(beta, u2))),
        "(F28) D_2 (beta x u_1) = D_1 (beta x u_2)": sub(scale(D2, cross(beta, u1)), scale(D1, cross(beta, u2))),
    }
    for name, vec in rows.items():
        for k in range(3):
            yield (f"{name}, component {k + 1}", vec[k], terms(vec[k]))
