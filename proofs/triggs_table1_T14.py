"""Symbolic proof of seed 001 (Triggs) Table 1, row T14 [123, 11223]: 0_{A1A2}^{B1B2A3B3} = G_{A2}^{B1A3} G_{A1}^{B2B3} - G_{A2}^{B1B3} G_{A1}^{B2A3} + F_{A1A2} G_{C3}^{B1B2} eps^{C3A3B3} - delta^{B2}_{A2} G_{C2}^{B1A3} G_{A1}^{C2B3} + delta^{B1}_{A1} G_{A2}^{C1B3} G_{C1}^{B2A3}"""

from _triggs import TABLE1_ARGUMENT, TABLE1_ASSUMPTIONS, table1_identity

CLAIM = "triggs/table-1/T14"
STATEMENT = "Table 1 row T14 [123, 11223] holds for the matching tensors of any three cameras with one choice of scales, with the first term repaired (G_{A1}^{B2B3}) and the third term's sign +; the printed row is false (erratum), so this proves the corrected row."
ASSUMPTIONS = TABLE1_ASSUMPTIONS
ARGUMENT = TABLE1_ARGUMENT


def identities():
    yield table1_identity("T14", "corrected")
