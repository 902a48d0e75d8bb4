"""The cone checkers (:mod:`exactchiral.cones.certificates`) and the solvers' certificate paths on what their
users hand them (issue 14, the survivors of the mutation run)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from exactchiral.cones.certificates import check_feasibility, check_lp

FEASIBLE = {"n": 2, "strict": [[1, 0]], "nonstrict": [[0, 1]]}          # x > 0, y >= 0


@pytest.mark.parametrize("flag", [np.True_, np.bool_(True), np.all(np.array([1, 2]) > 0)],
                         ids=["np.True_", "np.bool_", "np.all"])
def test_a_numpy_bool_answer_is_read_as_the_bool_it_is(flag):
    """numpy 2 names its bool type 'bool' (numpy 1: 'bool_'): a flag computed with numpy is a yes/no answer,
    not a format error (the bug the mutation run showed: every numpy bool was refused)."""
    assert check_feasibility(FEASIBLE, {"feasible": flag, "witness": [1, 0]})
    assert not check_feasibility(FEASIBLE, {"feasible": flag, "witness": [0, 0]})
    lp = {"c": [1], "A_ub": [[1]], "b_ub": [1], "maximize": flag}
    res = SimpleNamespace(status="optimal", x=[1], y_ub=[1], y_eq=[], y_lower=[0], y_upper=[0], value=1)
    assert check_lp(lp, res)
    assert not check_lp(dict(lp, maximize=np.False_), res)
