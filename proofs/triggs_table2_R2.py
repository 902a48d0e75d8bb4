"""Symbolic proof of seed 001 (Triggs) Table 2, row R2 [11123]: 0^{A2A3} = (G_{A1}^{A2A3} x^{A1}) lambda_1 - (e_1^{A3} x^{A2}) lambda_2 + (e_1^{A2} x^{A3}) lambda_3 [11123]"""

from _triggs import table2_identity

CLAIM = "triggs/table-2/R2"
STATEMENT = "Table 2 row R2 [11123] vanishes at lambda_i x_i = P_i X for every rig and world point, with the table epipole e^ = -e (as printed with the §7.9 e the row is false: erratum)."
ASSUMPTIONS = ["F, G, H, e normalised as in seed 001 §7.1-7.3, §7.9, read off one I = det/24",
               "lambda_i x_i = P_i X: the true scale factors of the image points of X"]
ARGUMENT = """
Every term of the row is (tensor . x_i) lambda_i, so with lambda_i x_i = P_i X it is a polynomial in the camera
entries and X, linear in the tensors (scaled by 24, which multiplies the row by 24).  The residual is contracted
with distinct monomials in fresh variables z, one per free-index value, and expands to the zero polynomial: every
component vanishes for every rig and every world point, whatever the scales of the image points.
"""


def identities():
    yield table2_identity("R2", "corrected")
