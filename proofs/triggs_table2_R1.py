"""Symbolic proof of seed 001 (Triggs) Table 2, row R1 [11122]: 0_{A2} = (F_{A1A2} x^{A1}) lambda_1 + (eps_{A2B2C2} e_1^{B2} x^{C2}) lambda_2 [11122]"""

from _triggs import table2_identity

CLAIM = "triggs/table-2/R1"
STATEMENT = "Table 2 row R1 [11122] vanishes at lambda_i x_i = P_i X for every rig and world point, with the table epipole e^ = -e (as printed with the §7.9 e the row is false: erratum)."
ASSUMPTIONS = ["F, G, H, e normalised as in seed 001 §7.1-7.3, §7.9, read off one I = det/24",
               "lambda_i x_i = P_i X: the true scale factors of the image points of X"]
ARGUMENT = """
Every term of the row is (tensor . x_i) lambda_i, so with lambda_i x_i = P_i X it is a polynomial in the camera
entries and X, linear in the tensors (scaled by 24, which multiplies the row by 24).  The residual is contracted
with distinct monomials in fresh variables z, one per free-index value, and expands to the zero polynomial: every
component vanishes for every rig and every world point, whatever the scales of the image points.
"""


def identities():
    yield table2_identity("R1", "corrected")
