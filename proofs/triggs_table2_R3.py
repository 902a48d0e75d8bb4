"""Symbolic proof of seed 001 (Triggs) Table 2, row R3 [11223]: 0_{A1A2}^{A3} = (eps_{A1B1C1} G_{A2}^{B1A3} x^{C1}) lambda_1 + (eps_{A2B2C2} G_{A1}^{B2A3} x^{C2}) lambda_2 - (F_{A1A2} x^{A3}) lambda_3 [11223]"""

from _triggs import table2_identity

CLAIM = "triggs/table-2/R3"
STATEMENT = "Table 2 row R3 [11223] vanishes at lambda_i x_i = P_i X for every rig and world point, as printed."
ASSUMPTIONS = ["F, G, H, e normalised as in seed 001 §7.1-7.3, §7.9, read off one I = det/24",
               "lambda_i x_i = P_i X: the true scale factors of the image points of X"]
ARGUMENT = """
Every term of the row is (tensor . x_i) lambda_i, so with lambda_i x_i = P_i X it is a polynomial in the camera
entries and X, linear in the tensors (scaled by 24, which multiplies the row by 24).  The residual is contracted
with distinct monomials in fresh variables z, one per free-index value, and expands to the zero polynomial: every
component vanishes for every rig and every world point, whatever the scales of the image points.
"""


def identities():
    yield table2_identity("R3", "corrected")
