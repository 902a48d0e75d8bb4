"""Symbolic proof of seed 001 (Triggs) Table 2, row R1 [11122]: 0_{A2} = (F_{A1A2} x^{A1}) lambda_1 + (eps_{A2B2C2} e_1^{B2} x^{C2}) lambda_2 [11122]"""

from _triggs import TABLE2_ARGUMENT, TABLE2_ASSUMPTIONS, table2_identity

CLAIM = "triggs/table-2/R1"
STATEMENT = "Table 2 row R1 [11122] vanishes at lambda_i x_i = P_i X for every rig and world point, with the table epipole e^ = -e (as printed with the §7.9 e the row is false: erratum)."
ASSUMPTIONS = TABLE2_ASSUMPTIONS
ARGUMENT = TABLE2_ARGUMENT


def identities():
    yield table2_identity("R1", "corrected")
