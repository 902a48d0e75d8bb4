"""Symbolic proof of seed 001 (Triggs) Table 1, row T10 [112, 12333]: 0_{A1}^{B1A2B2} = G_{C3}^{B1B2} G_{A1}^{A2C3} + e_3^{B1} F_{A1C2} eps^{C2A2B2} + delta^{B1}_{A1} e_1^{A2} e_3^{B2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T10"
STATEMENT = "Table 1 row T10 [112, 12333] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T10", "corrected")
