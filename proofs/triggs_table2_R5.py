"""Symbolic proof of seed 001 (Triggs) Table 2, row R5 [12345]: 0^{A1..A5} = sum_i (-1)^{i-1} (H^{A_1 .. ^A_i .. A_5} x^{A_i}) lambda_i [12345]"""

from _triggs import TABLE2_ARGUMENT, TABLE2_ASSUMPTIONS, table2_identity

CLAIM = "triggs/table-2/R5"
STATEMENT = "Table 2 row R5 [12345] vanishes at lambda_i x_i = P_i X for every rig and world point, as printed."
ASSUMPTIONS = TABLE2_ASSUMPTIONS
ARGUMENT = TABLE2_ARGUMENT


def identities():
    yield table2_identity("R5", "corrected")
