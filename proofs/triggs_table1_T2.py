"""Symbolic proof of seed 001 (Triggs) Table 1, row T2 [112, 11222]: 0_{A1A2} = F_{B1B2} F_{C1C2} eps^{B1C1A1} eps^{B2C2A2} + 2 e_2^{A1} e_1^{A2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T2"
STATEMENT = "Table 1 row T2 [112, 11222] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T2", "corrected")
