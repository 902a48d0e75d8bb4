"""Symbolic proof of seed 001 (Triggs) Table 1, row T8 [112, 11333]: 0_{A1B1}^{A2} = F_{A1A3} G_{B1}^{A2A3} + eps_{A1B1C1} e_3^{C1} e_1^{A2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T8"
STATEMENT = "Table 1 row T8 [112, 11333] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T8", "corrected")
