"""Symbolic proof of seed 001 (Triggs) Table 2, row R4 [11234]: Corrected R4: the lambda_3 and lambda_4 terms with the opposite signs, i.e. eps H x_1 lambda_1 = G^{A3A4} x_2 lambda_2 - G^{A2A4} x_3 lambda_3 + G^{A2A3} x_4 lambda_4."""

from _triggs import TABLE2_ARGUMENT, TABLE2_ASSUMPTIONS, table2_identity

CLAIM = "triggs/table-2/R4"
STATEMENT = "Table 2 row R4 [11234] vanishes at lambda_i x_i = P_i X for every rig and world point, with the lambda_3 and lambda_4 terms of opposite sign to the print (the printed row is false: erratum)."
ASSUMPTIONS = TABLE2_ASSUMPTIONS
ARGUMENT = TABLE2_ARGUMENT


def identities():
    yield table2_identity("R4", "corrected")
