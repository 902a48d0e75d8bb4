"""Symbolic proof of seed 001 (Triggs) Table 1, row T13 [123, 11123]: 0^{A1A2B2A3B3} = G_{B1}^{A2A3} G_{C1}^{B2B3} eps^{B1C1A1} - G_{C2}^{A1A3} eps^{C2A2B2} e_1^{B3} - G_{C3}^{A1A2} eps^{C3A3B3} e_1^{B2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T13"
STATEMENT = "Table 1 row T13 [123, 11123] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T13", "corrected")
