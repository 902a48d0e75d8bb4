"""Symbolic proof of seed 001 (Triggs) Table 1, row T3 [111, 22233]: 0_{A3} = F_{A2A3} e_1^{A2} - eps_{A3B3C3} e_1^{B3} e_2^{C3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T3"
STATEMENT = "Table 1 row T3 [111, 22233] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T3", "corrected")
