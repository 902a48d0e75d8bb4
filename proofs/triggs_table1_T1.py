"""Symbolic proof of seed 001 (Triggs) Table 1, row T1 [111, 11122]: 0_{A1} = F_{A1A2} e_1^{A2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T1"
STATEMENT = "Table 1 row T1 [111, 11122] holds for the matching tensors of any three cameras with one choice of scales, with either epipole sign (every term has the same parity of epipole factors), so the printed row is proved as printed."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T1", "corrected")
