"""Symbolic proof of seed 001 (Triggs) Table 1, row T5 [111, 12233]: 0_{A2A3}^{A1} = eps_{A2B2C2} e_1^{B2} G_{A3}^{A1C2} + eps_{A3B3C3} e_1^{B3} G_{A2}^{A1C3}"""

from _triggs import table1_identity

CLAIM = "triggs/table-1/T5"
STATEMENT = "Table 1 row T5 [111, 12233] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = ["F, G, e normalised as in seed 001 §7.1, §7.2 (with the 1/2), §7.9, all read off one I = det/24",
               "no assumption on the cameras: the identity is polynomial in their 36 entries"]
ARGUMENT = """
Each tensor is a single component of I (F = I^(i,A+1)(i,A+2)(j,B+1)(j,B+2), G = I^(i,A+1)(i,A+2)(j,B)(k,C),
e_i^(j) = I^(j,A)(i,0)(i,1)(i,2), e^ = -e), and I = det(rows)/24 is a polynomial in the camera entries.  The row
is homogeneous of degree 2 in the tensors, so it vanishes iff it vanishes with 24 I in place of I.  The identity
contracts the residual with a distinct monomial in fresh variables z per free-index value; it expands to the zero
polynomial, so every component vanishes for every rig (rank-deficient ones included).
"""


def identities():
    yield table1_identity("T5", "corrected")
