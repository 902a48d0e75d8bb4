"""Symbolic proof of seed 001 (Triggs) Table 1, row T9 [112, 12233]: 0_{A1A2A3}^{B1B2} = eps_{A3B3C3} G_{A1}^{B2B3} G_{A2}^{B1C3} - F_{A1A2} G_{A3}^{B1B2} + delta^{B2}_{A2} F_{A1C2} G_{A3}^{B1C2} + delta^{B1}_{A1} e_1^{B2} F_{A2A3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T9"
STATEMENT = "Table 1 row T9 [112, 12233] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T9", "corrected")
