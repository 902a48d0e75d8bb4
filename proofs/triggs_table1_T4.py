"""Symbolic proof of seed 001 (Triggs) Table 1, row T4 [111, 11223]: 0_{A1A2}^{A3} = eps_{A2B2C2} e_1^{B2} G_{A1}^{C2A3} + e_1^{A3} F_{A1A2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T4"
STATEMENT = "Table 1 row T4 [111, 11223] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T4", "corrected")
