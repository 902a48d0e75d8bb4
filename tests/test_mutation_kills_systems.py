"""Mixed strict / non-strict systems (:mod:`exactchiral.cones.systems`), the survivors of the 2026-12 mutation
run (issue 14): the closed-form dual feasible start of the slack LP (the module docstring: "no phase 1"), the
start row it uses, the result's ``system`` and ``stats``, the size of a homogeneous witness, the number of
variables (0 included), and the error messages naming the block."""

from __future__ import annotations

import pytest

from exactchiral.cones.certificates import check_feasibility
from exactchiral.cones.systems import _start_row, as_system, feasible
from exactchiral.errors import InputError, ShapeError

#: (kwargs, feasible?) without equations (the start basis is used when there are none): homogeneous and
#: inhomogeneous, feasible and empty
SYSTEMS = [
    (dict(strict=[[1, 2], [3, -1]], strict_rhs=[1, 0], nonstrict=[[1, 1]], nonstrict_rhs=[-5]), True),
    (dict(strict=[[1, 2], [-1, -2]]), False),
    (dict(strict=[[1, 3], [2, -1]]), True),
    (dict(strict=[[1, 2], [-1, -2]], strict_rhs=[0, 1]), False),
    (dict(nonstrict=[[1, 0], [-1, 0]], nonstrict_rhs=[1, 0]), False),
    (dict(strict=[[]], strict_rhs=[-1]), True),
]


@pytest.mark.parametrize("kw, answer", SYSTEMS)
def test_the_slack_lp_starts_from_the_closed_form_dual_feasible_basis(kw, answer):
    """Without equations the simplex accepts the start basis the module docstring constructs (one strict row
    and box rows when homogeneous; ``t <= x0``, ``x0 <= 1`` and ``x_j <= 1`` otherwise): no phase 1.  The
    answer is the right one, the result carries the parsed system and the solver's statistics."""
    res = feasible(**kw)
    assert res.feasible is answer
    assert res.stats.get("warm_start") is True and res.stats["pivots"] >= 0
    assert res.system == as_system(**kw)
    assert check_feasibility(kw, res)


def test_a_system_without_strict_rows_and_right_hand_sides_is_solved_by_zero_without_an_lp():
    """``B x >= 0, C x = 0``: 0 is a solution; the result says it was trivial and carries the system."""
    kw = dict(nonstrict=[[1, 2], [-3, 1]], equal=[[1, 1]])
    res = feasible(**kw)
    assert res.feasible and list(res.witness) == [0, 0]
    assert res.stats == {"trivial": True} and res.system == as_system(**kw)


def test_a_homogeneous_witness_is_the_lp_point_inside_the_box():
    """For a homogeneous system the witness is the LP's point ``x`` itself (|x_j| <= 1), not ``x / t``."""
    for S in ([[1, 3], [2, -1]], [[1, -5], [2, 1]], [[3, 1], [1, 2], [1, -1]]):
        res = feasible(strict=S)
        assert res.feasible and as_system(strict=S).violated(res.witness) == []
        assert all(abs(w) <= 1 for w in res.witness) and max(abs(w) for w in res.witness) == 1


def test_the_inhomogeneous_start_vertex_is_the_all_ones_corner_of_the_box():
    """The inhomogeneous start basis (``t <= x0``, ``x0 <= 1``, ``x_j <= 1``) is the vertex x = (1, ..., 1),
    x0 = t = 1; a system that this corner satisfies with slack >= 1 gets it as its witness."""
    res = feasible(strict=[[1, 0, 0], [0, 1, 0], [0, 0, 1]], strict_rhs=[-1, -1, -1])
    assert res.feasible and list(res.witness) == [1, 1, 1]
    res = feasible(strict=[[1, 0], [0, 1]], strict_rhs=[-1, -1], nonstrict=[[1, 1]], nonstrict_rhs=[-3])
    assert res.feasible and list(res.witness) == [1, 1]


def test_the_start_row_is_the_first_nonzero_row_of_least_l1_norm_among_the_first_16():
    """The documented choice of the homogeneous start row: smallest l1 norm among rows 0..15, zero rows skipped,
    the first one on ties (row 16 and later are not looked at)."""
    assert _start_row(((0, 0), (2, 1), (1, -1), (0, 1), (1, 0))) == 3
    assert _start_row(((0, 0), (1, 0))) == 1
    assert _start_row(((3, 3),) + ((2, 2),) * 15 + ((0, 1),)) == 1
    assert _start_row(((0, 1), (2, 2), (0, 0))) == 0
    assert _start_row(((5, 5), (2, 2), (3, 3))) == 1


def test_hint_is_passed_to_the_solver():
    """A hint that is not one of 'auto', 'highs', None is refused by the LP it would steer."""
    with pytest.raises(InputError, match="hint must be 'auto', 'highs' or None, got 'bogus'"):
        feasible(strict=[[1, 2], [3, -1]], hint="bogus")


def test_zero_variables_are_a_system_too():
    """``n = 0`` (a block of empty rows): ``0 > -1`` holds (empty witness), ``0 > 1`` has a certificate."""
    res = feasible(strict=[[]], strict_rhs=[-1])
    assert res.feasible and list(res.witness) == []
    res = feasible(strict=[[]], strict_rhs=[1])
    assert not res.feasible and list(res.certificate.y_strict) == [1]
    assert as_system(n=0).n == 0


@pytest.mark.parametrize("n", [True, False, -1, "3", 2.0])
def test_n_must_be_a_nonnegative_int(n):
    """``n=`` is a nonnegative int (a bool, a negative number, a string or a float is refused, by name)."""
    with pytest.raises(ShapeError, match=f"^n must be a nonnegative int, got {n!r}$"):
        as_system(strict=[[1, 2]], n=n)


def test_errors_name_the_block():
    """A block that cannot be read, has the wrong number of columns, or a right-hand side of the wrong length is
    named; a system with no block at all says what is missing."""
    with pytest.raises(ShapeError, match="^strict: ragged matrix"):
        as_system(strict=[[1, 2], [3]])
    with pytest.raises(ShapeError, match="^nonstrict: ragged matrix"):
        as_system(nonstrict=[[1, 2], [3]])
    with pytest.raises(ShapeError, match="^nonstrict has 3 columns, expected 2"):
        as_system(strict=[[1, 2]], nonstrict=[[1, 2, 3]])
    with pytest.raises(ShapeError, match="^strict_rhs has length 1, expected 2$"):
        as_system(strict=[[1, 2], [3, 4]], strict_rhs=[1])
    with pytest.raises(ShapeError, match="^cannot tell the number of variables: give a non-empty block or n=$"):
        as_system()
