"""Symbolic proof of seed 001 (Triggs) Table 1, row T3 [111, 22233]: 0_{A3} = F_{A2A3} e_1^{A2} - eps_{A3B3C3} e_1^{B3} e_2^{C3}"""

from _triggs import table1_identity

CLAIM = "triggs/table-1/T3"
STATEMENT = "Table 1 row T3 [111, 22233] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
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
    yield table1_identity("T3", "corrected")
