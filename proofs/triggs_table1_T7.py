"""Symbolic proof of seed 001 (Triggs) Table 1, row T7 [112, 11233]: 0_{A1B1A3}^{A2B2} = eps_{A3B3C3} G_{A1}^{A2B3} G_{B1}^{B2C3} - e_1^{A2} eps_{A1B1C1} G_{A3}^{C1B2} - F_{A1C2} eps^{C2A2B2} F_{B1A3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T7"
STATEMENT = "Table 1 row T7 [112, 11233] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T7", "corrected")
