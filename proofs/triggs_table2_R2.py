"""Symbolic proof of seed 001 (Triggs) Table 2, row R2 [11123]: 0^{A2A3} = (G_{A1}^{A2A3} x^{A1}) lambda_1 - (e_1^{A3} x^{A2}) lambda_2 + (e_1^{A2} x^{A3}) lambda_3 [11123]"""

from _triggs import TABLE2_ARGUMENT, TABLE2_ASSUMPTIONS, table2_identity

CLAIM = "triggs/table-2/R2"
STATEMENT = "Table 2 row R2 [11123] vanishes at lambda_i x_i = P_i X for every rig and world point, with the table epipole e^ = -e (as printed with the §7.9 e the row is false: erratum)."
ASSUMPTIONS = TABLE2_ASSUMPTIONS
ARGUMENT = TABLE2_ARGUMENT


def identities():
    yield table2_identity("R2", "corrected")
