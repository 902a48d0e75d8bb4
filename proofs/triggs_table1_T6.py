"""Symbolic proof of seed 001 (Triggs) Table 1, row T6 [112, 11223]: 0_{B2}^{A1A2A3} = F_{B1B2} G_{C1}^{A2A3} eps^{B1C1A1} - e_1^{A2} G_{B2}^{A1A3} + delta^{A2}_{B2} e_1^{C2} G_{C2}^{A1A3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T6"
STATEMENT = "Table 1 row T6 [112, 11223] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T6", "corrected")
