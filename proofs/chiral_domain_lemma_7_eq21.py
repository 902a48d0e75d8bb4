"""Symbolic proof of seed 000 Lemma 7 (21): b_12^T (a_1 x a_2) = 0 for every q (generic finite cameras)."""

from _lemma7 import camera_level, cross, dot, free, terms

CLAIM = "chiral-domain/lemma-7/eq-21"
STATEMENT = "For q not a centre (A_i q = lambda_i p_i), b_12^T (a_1 x a_2) = 0."
ASSUMPTIONS = ["G_1, G_2 invertible (finite cameras)", "lambda_1, lambda_2 != 0 (q is not a centre)"]
ARGUMENT = """
(C_i) give u_i = adj(G_i) A_i q = D_i r + q_4 w_i.  (F21) at the free level: beta^T (u_1 x u_2) = 0 identically.
Since a_i = u_i / (D_i lambda_i) and b_12 = beta / (D_1 D_2), b_12^T (a_1 x a_2) = beta^T (u_1 x u_2) /
(D_1^2 D_2^2 lambda_1 lambda_2) = 0.  (The identity holds for all q, on the baseline too.)
"""


def identities():
    yield from camera_level()
    D1, D2, q4, u1, u2, beta = free()
    x = dot(beta, cross(u1, u2))
    yield ("(F21) beta^T (u_1 x u_2) = 0", x, terms(x))
