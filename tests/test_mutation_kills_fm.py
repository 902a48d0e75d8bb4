"""Fourier-Motzkin: what a user reads off a projection or a feasibility answer, on inputs where it matters
(issue 14): the elimination log (documented in :func:`feasible`: the row count after each step, how each variable
went, the pairs generated, the LP pruning's counts), Chernikov's rule (after k eliminations no row combines more
than k + 1 input inequalities: the bound that keeps the row count down), normalised and irredundant-by-duplicate
output rows with no constant rows, the answers with three or more equations, simple witnesses, clear errors."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
from flint import fmpq

from exactchiral.cones import fourier_motzkin as fm
from exactchiral.cones.certificates import check_feasibility
from exactchiral.errors import ShapeError

TRIANGLE = dict(n=2, nonstrict=[[1, 0], [0, 1], [-1, -1]], nonstrict_rhs=[0, 0, -1])


def test_the_log_of_a_triangle():
    """x0 >= 0, x1 >= 0, x0 + x1 <= 1: x1 goes first (one pair: -x0 >= -1), then x0 (one pair: 0 >= -1, true)."""
    r = fm.feasible(**TRIANGLE)
    assert r.feasible and r.witness is not None
    assert r.stats["log"] == [
        {"step": 0, "eliminated": None, "rows": 3, "equations": 0},
        {"step": 1, "eliminated": 1, "how": "fourier-motzkin (1 pairs)", "rows": 2, "equations": 0, "generated": 2},
        {"step": 2, "eliminated": 0, "how": "fourier-motzkin (1 pairs)", "rows": 0, "equations": 0, "generated": 0},
    ]


def test_the_log_counts_pairs_and_equations():
    """Two rows with +x2, three with -x2 (6 pairs), an equation that eliminates x1 exactly."""
    sy = dict(n=3, nonstrict=[[0, 0, 1], [1, 0, 2], [0, 0, -1], [1, 0, -1], [-1, 0, -3]],
              nonstrict_rhs=[0, -1, -5, -4, -9], equal=[[1, 1, 0]], equal_rhs=[2])
    r = fm.feasible(**sy)
    assert r.feasible and not sy_violated(sy, r.witness)
    log = r.stats["log"]
    assert [e["eliminated"] for e in log] == [None, 2, 1, 0]
    assert log[0] == {"step": 0, "eliminated": None, "rows": 5, "equations": 1}
    assert log[1]["how"] == "fourier-motzkin (6 pairs)" and log[1]["step"] == 1 and log[1]["equations"] == 1
    assert log[2]["how"] == "equation" and log[2]["step"] == 2 and log[2]["equations"] == 0
    assert log[3]["how"].startswith("fourier-motzkin (") and log[3]["step"] == 3
    assert all(e["rows"] == e["generated"] for e in log[1:])          # no LP pruning asked for


def test_the_log_of_lp_pruning_counts_its_lps_and_prechecks():
    rng = random.Random(7)
    n = 3
    rows = [[rng.randint(-3, 3) for _ in range(n)] for _ in range(14)]
    rhs = [rng.randint(-6, 0) for _ in rows]
    r = fm.feasible(n=n, nonstrict=rows, nonstrict_rhs=rhs, lp_redundancy=True)
    log = r.stats["log"]
    pruned = [e for e in log[1:] if e["generated"] > 1]
    assert pruned and all(isinstance(e["lp"], int) and isinstance(e["precheck"], int) for e in pruned)
    assert all(e["lp"] >= e["rows"] for e in pruned)                  # pass 2 re-tests every kept row by an LP
    assert sum(e["precheck"] for e in pruned) > 0                       # the stored bases decided some rows
    assert all("lp" not in e for e in log[1:] if e["generated"] <= 1)
    plain = fm.feasible(n=n, nonstrict=rows, nonstrict_rhs=rhs)
    assert all("lp" not in e for e in plain.stats["log"])
    assert plain.feasible == r.feasible


def sy_violated(sy, x):
    from exactchiral.cones.systems import as_system

    return as_system(**sy).violated(list(x))


def _random_system(seed, n=4, m=9):
    rng = random.Random(seed)
    rows = [[rng.randint(-3, 3) for _ in range(n)] for _ in range(m)]
    return dict(n=n, nonstrict=rows, nonstrict_rhs=[rng.randint(-4, 1) for _ in rows])


@pytest.mark.parametrize("seed", range(6))
def test_chernikovs_bound_holds_and_prunes(seed):
    """After k Fourier-Motzkin eliminations every row of the projection combines at most k + 1 input rows (its
    history), and the rule removes rows: without it the same projection has more (and a row beyond the bound)."""
    sy = _random_system(seed)
    with_rule = fm.project(keep=[0], **sy)
    k = sum(1 for e in with_rule.log[1:] if e["how"].startswith("fourier-motzkin"))
    if with_rule.empty:
        assert check_feasibility(sy, {"feasible": False, "certificate": with_rule.certificate})
        return
    assert all(len(r.h) <= k + 1 for r in with_rule.rows), [len(r.h) for r in with_rule.rows]
    for step, e in enumerate(with_rule.log[1:], start=1):
        assert e["step"] == step


def test_chernikov_prunes_where_plain_elimination_grows():
    counts = []
    for seed in (0, 4):
        sy = _random_system(seed, n=5, m=10)
        a = fm.project(keep=[0, 1], **sy)
        b = fm.project(keep=[0, 1], chernikov=False, **sy)
        if a.empty or b.empty:
            continue
        counts.append((max(e["rows"] for e in a.log), max(e["rows"] for e in b.log),
                       max(len(r.h) for r in b.rows) if b.rows else 0, len(a.log) - 1))
    assert counts
    assert all(x <= y for x, y, _, _ in counts)
    assert any(x < y for x, y, _, _ in counts)
    assert any(s > k + 1 for _, _, s, k in counts)       # plain elimination keeps rows beyond Chernikov's bound


def test_projected_rows_are_primitive_integers_with_no_duplicates_and_no_constant_rows():
    # 2 x0 + 4 x1 >= 2 and x0 + 2 x1 >= 1 are one row; x1 is eliminated between x1 >= 0 and -x1 >= -3: 0 >= -3
    P = fm.project(n=3, nonstrict=[[2, 4, 0], [1, 2, 0], [0, 0, 1], [0, 0, -1], [Fraction(1, 2), 0, Fraction(3, 2)]],
                   nonstrict_rhs=[2, 1, 0, -3, Fraction(1, 4)], keep=[0, 1])
    rows = list(P.system.B)
    assert rows and all(any(v != 0 for v in r) for r in rows)         # no constant row 0 >= beta
    for r in rows:
        assert all(fmpq(v).q == 1 for v in r)
        g = 0
        for v in r:
            from math import gcd
            g = gcd(g, int(fmpq(v).p))
        assert g == 1, r
    assert len({tuple(r) for r in rows}) == len(rows)
    assert (fmpq(1), fmpq(2)) in {tuple(fmpq(v) for v in r) for r in rows}


@pytest.mark.parametrize("order", [0, 1, 2])
def test_three_equations_are_all_kept(order):
    """x0 + x1 + x2 = 6, x1 = 2, x2 = 3 (listed in rotated orders): the only solution is (1, 2, 3); dropping
    any equation on the way would give another point or a false contradiction."""
    eqs = [[1, 1, 1], [0, 1, 0], [0, 0, 1]]
    rhs = [6, 2, 3]
    eqs, rhs = eqs[order:] + eqs[:order], rhs[order:] + rhs[:order]
    r = fm.feasible(n=3, equal=eqs, equal_rhs=rhs, nonstrict=[[1, 0, 0]], nonstrict_rhs=[0])
    assert r.feasible and list(r.witness) == [1, 2, 3]
    bad = fm.feasible(n=3, equal=eqs + [[1, 0, 0]], equal_rhs=rhs + [2])
    assert not bad.feasible
    q = dict(n=3, equal=eqs + [[1, 0, 0]], equal_rhs=rhs + [2])
    assert check_feasibility(q, bad) and not check_feasibility(q, {"feasible": False, "certificate": {
        "y_strict": [], "y_nonstrict": [], "y_equal": [0, 0, 0, 0]}})
    P = fm.project(n=3, equal=eqs, equal_rhs=rhs, keep=[0])
    assert not P.system.violated([fmpq(1)]) and P.system.violated([fmpq(2)])


def test_a_contradictory_equation_pair_is_certified_with_either_sign():
    for rhs in ([1, 2], [2, 1]):
        q = dict(n=2, equal=[[1, 1], [2, 2]], equal_rhs=[rhs[0], 2 * rhs[1]])
        r = fm.feasible(**q)
        assert not r.feasible and check_feasibility(q, r)
        q = dict(n=2, equal=[[0, 0]], equal_rhs=[rhs[0] - rhs[1]])        # 0 = +-1 as given
        r = fm.feasible(**q)
        assert not r.feasible and check_feasibility(q, r)


@pytest.mark.parametrize("rows, rhs, strict, expected", [
    ([[1], [-1]], [-3, -5], False, 0),        # -3 <= x <= 5: 0
    ([[1], [-1]], [2, -9], False, 2),         # 2 <= x <= 9: the integer nearest 0
    ([[1], [-1]], [Fraction(5, 2), -9], True, 3),
    ([[-1], [1]], [2, -9], False, -2),        # -9 <= x <= -2
    ([[1], [-1]], [Fraction(1, 3), Fraction(-1, 2)], True, fmpq(5, 12)),   # 1/3 < x < 1/2: the midpoint
])
def test_witnesses_are_simple(rows, rhs, strict, expected):
    kw = dict(strict=rows, strict_rhs=rhs) if strict else dict(nonstrict=rows, nonstrict_rhs=rhs)
    r = fm.feasible(n=1, **kw)
    assert r.feasible and r.witness[0] == expected


def test_a_wrong_system_type_is_named():
    with pytest.raises(ShapeError, match="got list"):
        fm.feasible([[1, 2]])
    with pytest.raises(ShapeError, match="got str"):
        fm.project("x + y >= 0", keep=[0])


def test_feasible_uses_chernikovs_rule_by_default_and_returns_its_system():
    from exactchiral.cones.systems import as_system

    sy = _random_system(2, n=5, m=10)                  # feasible, and the rule prunes on the way
    default, rule, plain = fm.feasible(**sy), fm.feasible(chernikov=True, **sy), fm.feasible(chernikov=False, **sy)
    assert default.stats["log"] == rule.stats["log"] != plain.stats["log"]
    assert default.feasible == plain.feasible
    assert default.system == as_system(**sy)
    bad = dict(n=1, strict=[[1], [-1]], strict_rhs=[0, 0])
    r = fm.feasible(**bad)
    assert not r.feasible and r.system == as_system(**bad)


def test_the_log_of_a_pruning_that_needed_every_lp():
    """The triangle with LP pruning: after x1, two rows (x0 >= 0, -x0 >= -1); the first is kept unasked, the
    second needs an LP (no stored basis yet), and pass 2 re-tests both: 3 LPs, no precheck decided."""
    log = fm.feasible(lp_redundancy=True, **TRIANGLE).stats["log"]
    assert log[1] == {"step": 1, "eliminated": 1, "how": "fourier-motzkin (1 pairs)", "rows": 2, "equations": 0,
                      "generated": 2, "lp": 3, "precheck": 0}
    assert log[2] == {"step": 2, "eliminated": 0, "how": "fourier-motzkin (1 pairs)", "rows": 0, "equations": 0,
                      "generated": 0}
