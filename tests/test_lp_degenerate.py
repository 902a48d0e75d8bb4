"""Degenerate LPs (issue 14): a cycling LP that loops forever without the anti-cycling rule (with this simplex's
own tie-breaking) and terminates with a re-checked certificate with it, and degenerate LPs of every status whose
certificates the independent checker re-checks."""

from __future__ import annotations

from itertools import combinations
from types import SimpleNamespace

import pytest
from flint import fmpq, fmpq_mat

from exactchiral.cones import feasible, lp, solve_lp
from exactchiral.cones.certificates import check_feasibility, check_lp

F = fmpq

#: Beale's example (1955) as this simplex sees it.  The simplex of ``lp`` works on the dual of
#: ``max c^T x, A x <= b``: ``min b^T y, A^T y = c, y >= 0``, one column per row of A.  Columns 0-2 are the
#: slacks, so ``start = [0, 1, 2]`` is the identity basis (dual feasible: B^-1 c = (0, 0, 1) >= 0, the path that
#: :func:`exactchiral.cones.feasible` uses with its closed-form start basis).  With Dantzig's rule (most negative
#: reduced cost enters, first index on ties) and the ratio-test tie broken towards the smallest basic index,
#: the pivots are x4 in / x1 out, x5 / x2, x6 / x4, x7 / x5, x1 / x6, x2 / x7: back to the start, forever.
BEALE_M = [[1, 0, 0, F(1, 4), -8, -1, 9], [0, 1, 0, F(1, 2), -12, F(-1, 2), 3], [0, 0, 1, 0, 0, 1, 0]]
BEALE_COST = [0, 0, 0, F(-3, 4), 20, F(-1, 2), 6]
BEALE_RHS = [0, 0, 1]


def beale():
    A = fmpq_mat(7, 3, [F(BEALE_M[i][j]) for j in range(7) for i in range(3)])
    return A, [F(v) for v in BEALE_COST], [F(v) for v in BEALE_RHS]


class Cycling(Exception):
    pass


class PivotBudget(dict):
    """The solver's stats dict, raising once the pivot count exceeds the number of bases: a simplex that never
    cycles visits each basis at most once per phase, so more pivots than bases means a basis repeated."""

    def __init__(self, limit: int):
        super().__init__()
        self.limit = limit

    def __setitem__(self, key, value):
        if key == "pivots" and value > self.limit:
            raise Cycling(value)
        super().__setitem__(key, value)


N_BASES = sum(1 for _ in combinations(range(7 + 3), 3))  # columns: 7 rows of A and 3 artificials


def _question():
    return {"c": BEALE_RHS, "A_ub": [[BEALE_M[i][j] for i in range(3)] for j in range(7)], "b_ub": BEALE_COST}


def _as_result(raw, n):
    st = raw[0]
    if st == "optimal":
        return SimpleNamespace(status="optimal", x=raw[1], y_ub=raw[2], y_eq=[], y_lower=[0] * n, y_upper=[0] * n)
    if st == "unbounded":
        return SimpleNamespace(status="unbounded", x=raw[1], ray=raw[2])
    return SimpleNamespace(status="infeasible", farkas=SimpleNamespace(y_ub=raw[1], y_eq=[], y_lower=[0] * n,
                                                                      y_upper=[0] * n))


def test_beale_cycles_without_blands_rule(monkeypatch):
    A, b, c = beale()
    monkeypatch.setattr(lp, "ANTI_CYCLING", False)
    seen = []
    real = lp._Simplex.basis_matrix

    def record(self, basis):
        if not seen or seen[-1] != tuple(basis):
            seen.append(tuple(basis))
        return real(self, basis)

    monkeypatch.setattr(lp._Simplex, "basis_matrix", record)
    with pytest.raises(Cycling):
        lp._solve_ineq(A, b, c, None, PivotBudget(N_BASES), start=[0, 1, 2])
    # the cycle itself: Beale's six bases, the start basis among them, repeating
    cycle = [(0, 1, 2), (3, 1, 2), (3, 4, 2), (5, 4, 2), (5, 6, 2), (0, 6, 2)]
    assert seen[:len(cycle)] == cycle and seen[len(cycle):2 * len(cycle)] == cycle


def test_beale_terminates_with_blands_rule_and_a_valid_certificate():
    A, b, c = beale()
    stats = PivotBudget(N_BASES)
    raw = lp._solve_ineq(A, b, c, None, stats, start=[0, 1, 2])
    assert raw[0] == "optimal" and stats.get("warm_start")
    assert check_lp(_question(), _as_result(raw, 3))
    # Beale's known optimum: y = (3/4, 0, 0, 1, 0, 1, 0) with b^T y = -5/4 = c^T x
    assert list(raw[2]) == [F(3, 4), 0, 0, 1, 0, 1, 0] and sum(v * w for v, w in zip(raw[1], BEALE_RHS)) == F(-5, 4)
    res = solve_lp(**_question())                       # the public path (phase 1) agrees and is certified
    assert res.status == "optimal" and check_lp(_question(), res)
    assert res.value == sum(F(a) * b_ for a, b_ in zip(raw[1], BEALE_RHS))


def test_degenerate_optimal_vertex_with_many_tight_rows():
    """Eight constraints tight at the optimal vertex (0, 0, 0) of a 3-variable LP (a pyramid's apex)."""
    rows = [[1, 1, 1], [1, -1, 1], [-1, 1, 1], [-1, -1, 1], [2, 1, 3], [1, 2, 3], [0, 0, 1], [1, 0, 1]]
    q = {"c": [0, 0, -1], "A_ub": [[-a for a in r] for r in rows], "b_ub": [0] * len(rows)}
    res = solve_lp(**q)
    assert res.status == "optimal" and res.value == 0 and check_lp(q, res)
    q_min = dict(q, maximize=False, c=[0, 0, 1])
    r2 = solve_lp(**q_min)
    assert r2.status == "optimal" and check_lp(q_min, r2)


def test_degenerate_infeasible():
    """Redundant copies of the contradictory pair x + y <= 0, x + y >= 1 and many rows through the origin."""
    rows = [[1, 1], [2, 2], [1, 0], [0, 1], [-1, -1], [-3, -3]]
    rhs = [0, 0, 0, 0, -1, -3]
    q = {"c": [1, 1], "A_ub": rows, "b_ub": rhs}
    res = solve_lp(**q)
    assert res.status == "infeasible" and check_lp(q, res)
    sysq = {"n": 2, "nonstrict": [[-a for a in r] for r in rows], "nonstrict_rhs": [-v for v in rhs]}
    fr = feasible(**sysq)
    assert not fr.feasible and check_feasibility(sysq, fr)


def test_degenerate_unbounded():
    """An unbounded LP whose feasible vertices are all degenerate (three rows tight at the origin in R^2)."""
    q = {"c": [1, 1], "A_ub": [[-1, 0], [0, -1], [-1, -1], [1, -1]], "b_ub": [0, 0, 0, 0]}
    res = solve_lp(**q)
    assert res.status == "unbounded" and check_lp(q, res)


def test_degenerate_lps_with_equalities_and_bounds():
    q = {"c": [1, 2, 3], "A_ub": [[1, 1, 1], [1, 1, 1], [2, 2, 2]], "b_ub": [1, 1, 2],
         "A_eq": [[1, -1, 0], [2, -2, 0]], "b_eq": [0, 0], "bounds": [(0, None), (0, None), (0, 1)]}
    res = solve_lp(**q)
    assert res.status == "optimal" and check_lp(q, res)
    bad = dict(q, b_eq=[0, 1])               # inconsistent equalities: a Farkas vector on the equations
    r2 = solve_lp(**bad)
    assert r2.status == "infeasible" and check_lp(bad, r2)
    empty_box = dict(q, bounds=[(0, None), (0, None), (2, 1)])
    r3 = solve_lp(**empty_box)
    assert r3.status == "infeasible" and check_lp(empty_box, r3)


def test_degenerate_strict_systems():
    """Strict systems whose slack LP is degenerate at the apex: every status of ``feasible`` re-checked."""
    cases = [({"n": 3, "strict": [[1, 0, 0], [0, 1, 0], [-1, -1, 0]]}, False),
             ({"n": 3, "strict": [[1, 0, 0], [1, 0, 0], [2, 0, 0]], "nonstrict": [[0, 1, 0], [0, -1, 0]]}, True),
             ({"n": 2, "strict": [[1, 1]], "equal": [[1, 1], [2, 2]], "equal_rhs": [0, 0]}, False),
             ({"n": 2, "strict": [[1, 0]], "strict_rhs": [0], "nonstrict": [[-1, 0], [-2, 0]],
               "nonstrict_rhs": [0, 0]}, False)]
    for q, expected in cases:
        r = feasible(**q)
        assert r.feasible == expected and check_feasibility(q, r), q
