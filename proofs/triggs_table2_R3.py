"""Symbolic proof of seed 001 (Triggs) Table 2, row R3 [11223]: 0_{A1A2}^{A3} = (eps_{A1B1C1} G_{A2}^{B1A3} x^{C1}) lambda_1 + (eps_{A2B2C2} G_{A1}^{B2A3} x^{C2}) lambda_2 - (F_{A1A2} x^{A3}) lambda_3 [11223]"""

from _triggs import TABLE2_ARGUMENT, TABLE2_ASSUMPTIONS, table2_identity

CLAIM = "triggs/table-2/R3"
STATEMENT = "Table 2 row R3 [11223] vanishes at lambda_i x_i = P_i X for every rig and world point, as printed."
ASSUMPTIONS = TABLE2_ASSUMPTIONS
ARGUMENT = TABLE2_ARGUMENT


def identities():
    yield table2_identity("R3", "corrected")
