"""The LP checker reads large questions (more rows than its 2^18-bit number limit) and refuses, unread, only what
exceeds its documented entry limit (``certificates.MAX_ENTRIES``)."""

from __future__ import annotations

import pytest

from exactchiral.cones import solve_lp
from exactchiral.cones.certificates import MAX_BITS, MAX_ENTRIES, check_lp
from exactchiral.errors import CertificateFormatError


def _question(n: int, value: int) -> dict:
    """min x subject to n copies of -x <= -value (x >= value): optimum value, one nonzero multiplier."""
    return {"c": [1], "A_ub": [[-1]] * n, "b_ub": [-value] * n, "maximize": False}


def test_an_lp_with_more_rows_than_max_bits_is_checked():
    n = MAX_BITS + 1000
    q = _question(n, 3)
    res = solve_lp(**q)
    assert res.status == "optimal" and res.value == 3
    assert check_lp(q, res) is True
    wrong = solve_lp(**_question(n, 2))   # another instance's certificate: value 2, not 3
    assert check_lp(q, wrong) is False


def test_a_vector_over_max_entries_is_refused_unread():
    q = _question(1, 0)
    res = solve_lp(**q)
    big = dict(q, b_ub=[0] * (MAX_ENTRIES + 1))
    with pytest.raises(CertificateFormatError, match=f"b_ub has {MAX_ENTRIES + 1} entries"):
        check_lp(big, res)
    with pytest.raises(CertificateFormatError, match=f"A_ub has {MAX_ENTRIES + 1} rows"):
        check_lp(dict(q, A_ub=[[-1]] * (MAX_ENTRIES + 1)), res)
