"""Symbolic proof of seed 001 (Triggs) Table 2, row R4 [11234]: Corrected R4: the lambda_3 and lambda_4 terms with the opposite signs, i.e. eps H x_1 lambda_1 = G^{A3A4} x_2 lambda_2 - G^{A2A4} x_3 lambda_3 + G^{A2A3} x_4 lambda_4."""

from _triggs import table2_identity

CLAIM = "triggs/table-2/R4"
STATEMENT = "Table 2 row R4 [11234] vanishes at lambda_i x_i = P_i X for every rig and world point, with the lambda_3 and lambda_4 terms of opposite sign to the print (the printed row is false: erratum)."
ASSUMPTIONS = ["F, G, H, e normalised as in seed 001 §7.1-7.3, §7.9, read off one I = det/24",
               "lambda_i x_i = P_i X: the true scale factors of the image points of X"]
ARGUMENT = """
Every term of the row is (tensor . x_i) lambda_i, so with lambda_i x_i = P_i X it is a polynomial in the camera
entries and X, linear in the tensors (scaled by 24, which multiplies the row by 24).  The residual is contracted
with distinct monomials in fresh variables z, one per free-index value, and expands to the zero polynomial: every
component vanishes for every rig and every world point, whatever the scales of the image points.
"""


def identities():
    yield table2_identity("R4", "corrected")
