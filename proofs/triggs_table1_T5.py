"""Symbolic proof of seed 001 (Triggs) Table 1, row T5 [111, 12233]: 0_{A2A3}^{A1} = eps_{A2B2C2} e_1^{B2} G_{A3}^{A1C2} + eps_{A3B3C3} e_1^{B3} G_{A2}^{A1C3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T5"
STATEMENT = "Table 1 row T5 [111, 12233] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T5", "corrected")
