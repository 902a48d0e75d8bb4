"""Symbolic proof of seed 001 (Triggs) Table 1, row T12 [112, 22333]: 0_{A1A2}^{B2} = F_{A2A3} G_{A1}^{B2A3} + F_{A1A2} e_3^{B2} - delta^{B2}_{A2} F_{A1C2} e_3^{C2}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T12"
STATEMENT = "Table 1 row T12 [112, 22333] holds for the matching tensors of any three cameras with one choice of scales, with the table-consistent epipole e^ = -e (index j last in I); with the stated e of §7.9 the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T12", "corrected")
