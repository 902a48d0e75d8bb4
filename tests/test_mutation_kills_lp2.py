"""``solve_lp``'s routing (``exactchiral.cones.lp``): equations keep a large LP off the inequality-only large-m
path, and the ``hint`` is validated and honoured on both paths (issue 14: survivors of the LP mutation run).
Every answer is re-verified by the independent checker."""

from __future__ import annotations

import pytest

from exactchiral.cones.certificates import check_lp
from exactchiral.cones.lp import CG_THRESHOLD, solve_lp
from exactchiral.errors import InputError
from exactchiral.optional import optional_module


def _many_rows(m: int):
    """max x + y s.t. x + k y <= k^2 + 1 (k = 1..m): a fan of rows, few variables, small integers."""
    A = [[1, k] for k in range(1, m + 1)]
    b = [k * k + 1 for k in range(1, m + 1)]
    return A, b


def test_equations_keep_a_large_lp_on_the_general_path():
    """An LP with 1,000+ inequality rows in two variables AND an equation: the equation must be honoured (the
    large-m path reads the inequalities only); the optimum satisfies x = y and the checker accepts it."""
    A, b = _many_rows(1000)
    q = dict(c=[1, 1], A_ub=A, b_ub=b, A_eq=[[1, -1]], b_eq=[0], bounds=[(0, None), (0, None)])
    res = solve_lp(**q)
    assert res.status == "optimal"
    assert res.x[0] == res.x[1]
    assert check_lp(q, res)
    free = solve_lp(c=[1, 1], A_ub=A, b_ub=b, bounds=[(0, None), (0, None)])
    assert free.x[0] != free.x[1]  # without the equation the solver's optimum is another point


@pytest.mark.parametrize("m", [1000, CG_THRESHOLD + 30])
def test_an_unknown_hint_is_refused_on_every_path(m):
    """``hint`` must be 'auto', 'highs' or None: anything else is an InputError naming it, on the large-m path
    (1,000 rows) and on the general path above the constraint-generation threshold."""
    A, b = _many_rows(m)
    with pytest.raises(InputError, match="hint must be"):
        solve_lp(c=[1, 1], A_ub=A, b_ub=b, bounds=[(0, None), (0, None)], hint="fast")
    with pytest.raises(InputError, match="hint must be"):
        solve_lp(c=[1, 1], A_ub=A, b_ub=b, A_eq=[[1, -1]], b_eq=[0], hint="fast")


@pytest.mark.skipif(optional_module("scipy.optimize") is None, reason="the HiGHS hint needs scipy")
def test_the_highs_hint_is_used_on_large_lps_and_never_changes_the_answer():
    """``hint='highs'`` seeds the working set from HiGHS on large LPs (``stats['hint'] == 'highs'``) on the
    general path (an equation present) and on the large-m path; 'auto' does not; the certified answer is the
    same either way."""
    A, b = _many_rows(CG_THRESHOLD + 30)
    q = dict(c=[1, 1], A_ub=A, b_ub=b, A_eq=[[1, -1]], b_eq=[0])
    h, a = solve_lp(**q, hint="highs"), solve_lp(**q, hint="auto")
    assert h.stats.get("hint") == "highs" and a.stats.get("hint") != "highs"
    assert h.value == a.value and check_lp(q, h) and check_lp(q, a)
    A, b = _many_rows(1000)
    q = dict(c=[1, 1], A_ub=A, b_ub=b)
    h, a = solve_lp(**q, hint="highs"), solve_lp(**q, hint="auto")
    assert h.stats.get("lowdim") and h.stats.get("hint") == "highs" and a.stats.get("hint") != "highs"
    assert h.value == a.value and check_lp(q, h) and check_lp(q, a)


def test_equations_that_fix_the_point_and_equations_alone():
    """Equations that determine x uniquely (no free direction left: the reduced problem has no columns), with
    inequalities that the point satisfies (optimal) or violates (infeasible, a Farkas certificate); and an LP of
    equations only, with neither inequality rows nor bounds.  Every answer re-verified by the checker."""
    eq = dict(A_eq=[[1, 0], [0, 1]], b_eq=[1, 2])
    q = dict(c=[3, -1], A_ub=[[1, 1]], b_ub=[5], **eq)
    res = solve_lp(**q)
    assert res.status == "optimal" and list(res.x) == [1, 2] and res.value == 1 and check_lp(q, res)
    q = dict(c=[3, -1], A_ub=[[1, 1]], b_ub=[2], bounds=[(0, None), (None, 3)], **eq)
    res = solve_lp(**q)
    assert res.status == "infeasible" and check_lp(q, res)
    q = dict(c=[1, 1], A_eq=[[1, 1]], b_eq=[1])
    res = solve_lp(**q)
    assert res.status == "optimal" and res.value == 1 and list(res.y_eq) == [1] and check_lp(q, res)
    q = dict(c=[1, 1], A_eq=[[1, 1], [2, 2]], b_eq=[1, 3])
    res = solve_lp(**q)
    assert res.status == "infeasible" and check_lp(q, res)


def test_more_inequality_rows_than_bound_rows():
    """Three (redundant) inequality rows and one lower bound: the bound row is appended after the A_ub rows
    (the general path's row count is rows plus bounds); the optimum and its multipliers check."""
    q = dict(c=[1], A_ub=[[1], [1], [2]], b_ub=[1, 2, 3], bounds=[(0, None)])
    res = solve_lp(**q)
    assert res.status == "optimal" and res.value == 1 and check_lp(q, res)
