"""The large-m path of solve_lp (exactchiral.cones.lowdim): exact int64 limb signs, the same certified answers as
the general path on LPs of every status, and the exact fallbacks when a float hint is wrong."""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest

from exactchiral.cones import lowdim, solve_lp
from exactchiral.cones.certificates import check_lp
from exactchiral.errors import NotANumberError, ShapeError


def F(v):
    return Fraction(int(v.p), int(v.q))


def general(q):
    """The same LP through the general path of lp.py (the large-m path switched off)."""
    old = lowdim.MIN_ROWS
    lowdim.MIN_ROWS = 10 ** 12
    try:
        return solve_lp(**q)
    finally:
        lowdim.MIN_ROWS = old


def same_answer(q, r):
    """``r`` (large-m path) is certified, and agrees with the general path on status and optimum."""
    assert r.stats.get("lowdim"), r.stats
    assert check_lp(q, r, explain=True) == (True, "ok")
    g = general(q)
    assert "lowdim" not in g.stats
    assert g.status == r.status
    if r.status == "optimal":
        assert r.value == g.value
    return g


# ---------------------------------------------------------------------------------------------------------------
# exact signs of M z in int64
# ---------------------------------------------------------------------------------------------------------------

def exact(M, z):
    return [int(np.sign(0)) if v == 0 else (1 if v > 0 else -1)
            for v in (sum(int(a) * b for a, b in zip(row, z)) for row in M.tolist())]


@pytest.mark.parametrize("bits, zbits", [(3, 5), (20, 40), (39, 200), (40, 1000), (40, 57)])
def test_exact_signs_agree_with_python_integers(bits, zbits):
    rng = random.Random(bits * 1000 + zbits)
    for k in (1, 2, 7, 13):
        M = np.array([[rng.randint(-(2 ** bits - 1), 2 ** bits - 1) for _ in range(k)] for _ in range(300)],
                     dtype=np.int64)
        M[:5] = 2 ** bits - 1  # the extreme entries, both signs
        M[5:10] = -(2 ** bits - 1)
        M[10] = 0
        for _ in range(5):
            z = [rng.choice([-1, 1]) * rng.getrandbits(rng.randint(0, zbits)) for _ in range(k)]
            assert lowdim.exact_signs(M, z).tolist() == exact(M, z)


def test_exact_signs_on_ties_and_off_by_one():
    """Huge z with M z exactly 0, +1, -1 (where a float has no chance): every sign right."""
    rng = random.Random(5)
    rows, zs = [], []
    for _ in range(200):
        p, q = rng.randint(1, 2 ** 39), rng.randint(1, 2 ** 39)
        rows.append([q, -p, 1])
    M = np.array(rows, dtype=np.int64)
    big = 3 ** 400
    for r in rows[:20]:
        q, p = r[0], -r[1]
        for off in (-1, 0, 1):
            z = [p * big, q * big, off]  # q p big - p q big + off = off
            s = lowdim.exact_signs(M, z)
            assert s[rows.index(r)] == off
            assert s.tolist() == exact(M, z)
            zs.append(z)
    assert lowdim.exact_signs(M, [0, 0, 0]).tolist() == [0] * len(rows)


def test_exact_signs_refuses_entries_it_cannot_split():
    with pytest.raises(ValueError):
        lowdim.exact_signs(np.array([[2 ** 60, 1]], dtype=np.int64), [1, 1])
    with pytest.raises(ValueError):
        lowdim.exact_signs(np.array([[1, 1]], dtype=np.int64), [1])


# ---------------------------------------------------------------------------------------------------------------
# the same certified answers as the general path, every status
# ---------------------------------------------------------------------------------------------------------------

def cheiral_lp(n, d, noisy, seed, as_numpy=True):
    """The benchmark's LP: max t s.t. a_k v >= t, t <= 1, |v_j| <= 1 for a_k = sigma_k H X_k."""
    rng = random.Random(seed)
    H = [[rng.randint(-5, 5) for _ in range(d)] for _ in range(d)]
    w = [rng.randint(-5, 5) for _ in range(d)]
    rows = []
    while len(rows) < n:
        X = [rng.randint(-20, 20) for _ in range(d - 1)] + [rng.randint(1, 5)]
        a = [sum(H[i][j] * X[j] for j in range(d)) for i in range(d)]
        s = sum(x * y for x, y in zip(a, w))
        if s == 0:
            continue
        sg = (1 if s > 0 else -1) * (-1 if noisy and rng.random() < 0.02 else 1)
        rows.append([-sg * x for x in a] + [1])
    A = np.array(rows, dtype=np.int64) if as_numpy else rows
    b = np.zeros(n, dtype=np.int64) if as_numpy else [0] * n
    return dict(c=[0] * d + [1], A_ub=A, b_ub=b, bounds=[(-1, 1)] * d + [(None, 1)])


@pytest.mark.parametrize("n, d, noisy", [(1200, 4, False), (1200, 5, True), (5000, 4, False), (5000, 5, True)])
def test_cheiral_lps_match_the_general_path(n, d, noisy):
    q = cheiral_lp(n, d, noisy, seed=n + d + noisy)
    r = solve_lp(**q)
    same_answer(q, r)
    assert (r.value > 0) == (not noisy)
    if n > lowdim.FULL_ROWS:
        assert r.stats["rounds"] >= 1 and r.stats["working_rows"] < n  # constraint sampling did the work


def random_lp(rng, m, n, status):
    """An LP with small integer data of the requested kind."""
    x0 = [rng.randint(-3, 3) for _ in range(n)]
    A = [[rng.randint(-9, 9) for _ in range(n)] for _ in range(m)]
    b = [sum(a * x for a, x in zip(row, x0)) + rng.randint(0, 5) for row in A]  # x0 feasible
    c = [rng.randint(-4, 4) for _ in range(n)]
    bounds = rng.choice([[(-10, 10)] * n, [(None, 7)] * (n - 1) + [(-7, None)], None])
    if status == "infeasible":  # two opposite rows with a gap
        A += [[1] + [0] * (n - 1), [-1] + [0] * (n - 1)]
        b += [5, -6]
    if status == "unbounded":  # every row admits the direction -e_0 ... and the objective wants it
        A = [[abs(r[0])] + r[1:] for r in A]
        b = [sum(a * x for a, x in zip(row, x0)) + 1 for row in A]
        c = [-1] + [0] * (n - 1)
        bounds = [(None, None)] + [(-5, 5)] * (n - 1)
    return dict(c=c, A_ub=A, b_ub=b, bounds=bounds, maximize=rng.random() < 0.5 or status == "unbounded")


@pytest.mark.parametrize("status", ["optimal", "infeasible", "unbounded"])
@pytest.mark.parametrize("seed", [1, 2])
def test_random_lps_of_every_status(status, seed):
    rng = random.Random(seed * 10 + len(status))
    q = random_lp(rng, 1000 + 400 * seed, rng.randint(2, 6), status)
    r = solve_lp(**q)
    same_answer(q, r)
    assert r.status == status


def test_minimise_rational_bounds_and_input_forms():
    rng = random.Random(11)
    q = random_lp(rng, 1500, 3, "optimal")
    q["bounds"] = [(Fraction(-7, 3), Fraction(5, 2)), (None, Fraction(9, 4)), (Fraction(-1, 6), None)]
    q["maximize"] = False
    r = solve_lp(**q)
    same_answer(q, r)
    A = np.array(q["A_ub"])
    for form in (A.astype(np.int32), A.astype(np.float64), A.astype(np.int16)):
        r2 = solve_lp(**dict(q, A_ub=form, b_ub=np.array(q["b_ub"], dtype=np.float64)))
        assert r2.stats.get("lowdim") and r2.value == r.value and check_lp(dict(q, A_ub=form), r2)


def test_degenerate_lp_with_every_row_through_the_optimum():
    """2000 rows all tight at the optimal vertex 0 (cycling territory): the lexicographic rule ends."""
    rng = random.Random(4)
    n = 5
    A = [[rng.randint(-6, 6) for _ in range(n)] for _ in range(2000)]
    A = [r for r in A if any(r)] + [[1, 2, 0, -1, 0], [-1, -2, 1, 1, 0]]
    c = [0, 0, 1, 0, 0]  # the sum of the last two rows: c is in their cone, so 0 is optimal
    q = dict(c=c, A_ub=A, b_ub=[0] * len(A), bounds=[(-1, 1)] * n)
    r = solve_lp(**q)
    same_answer(q, r)
    assert r.value == 0 and r.stats.get("degenerate", 0) > 0 and r.stats.get("lex_ties", 0) > 0, r.stats


def test_inputs_outside_the_fast_path_take_the_general_path():
    rng = random.Random(2)
    q = random_lp(rng, 1100, 3, "optimal")
    for A in ([[Fraction(a) for a in r] for r in q["A_ub"]],  # fractions
              [[a * 2 ** 41 for a in r] for r in q["A_ub"]],  # beyond 2^40
              np.array(q["A_ub"], dtype=np.float64) + 0.5):  # non-integral floats
        r = solve_lp(**dict(q, A_ub=A))
        assert "lowdim" not in r.stats and check_lp(dict(q, A_ub=A), r)
    with pytest.raises(ShapeError):  # bad input: the same errors as before
        solve_lp(**dict(q, b_ub=q["b_ub"][:-1]))
    with pytest.raises(ShapeError):
        solve_lp(**dict(q, A_ub=q["A_ub"][:-1] + [[1, 2]]))
    with pytest.raises(NotANumberError):
        solve_lp(**dict(q, A_ub=q["A_ub"][:-1] + [[True, 0, 1]]))
    with pytest.raises(NotANumberError):
        solve_lp(**dict(q, A_ub=np.array(q["A_ub"], dtype=np.float64) * np.nan))


# ---------------------------------------------------------------------------------------------------------------
# wrong floats: the exact fallbacks
# ---------------------------------------------------------------------------------------------------------------

def sneaky_lp(m, seed):
    """Box LP whose box optimum (1, 1, -1) violates 40 rows with coefficients near 2^39 by exactly 1: per unit
    row norm that is about 1e-12, below what the float ranking calls violated.  The true optimum is below 3."""
    rng = random.Random(seed)
    n = 3
    N = 2 ** 39
    A = [[rng.randint(-9, 9) for _ in range(n)] for _ in range(m - 40)]
    b = [sum(abs(a) for a in r) + 1 for r in A]  # slack at every box point
    for k in range(40):
        row = [N - k, N - 2 * k, N - 3 * k]
        A.append(row)
        b.append(row[0] + row[1] - row[2] - 1)  # at the corner (1, 1, -1): row . x - b = 1 > 0
    order = list(range(m))
    rng.shuffle(order)
    return dict(c=[1, 1, -1], A_ub=[A[i] for i in order], b_ub=[b[i] for i in order], bounds=[(-1, 1)] * n)


@pytest.mark.parametrize("m", [1500, 6000])
def test_violations_the_float_misses_are_caught_exactly(m):
    q = sneaky_lp(m, seed=m)
    r = solve_lp(**q)
    g = same_answer(q, r)
    assert r.value < 3 and g.value == r.value
    assert r.stats.get("float_missed", 0) >= 1, r.stats  # the exact check found what the float did not


@pytest.mark.parametrize("garbage", ["random", "negated", "none"])
def test_adversarial_float_points_change_nothing(monkeypatch, garbage):
    """Every float the path computes replaced by nonsense: the answers stay certified and equal."""
    rng = np.random.default_rng(0)
    real = lowdim._float_point

    def fake(x):
        xf = real(x)
        if garbage == "none" or xf is None:
            return None
        return rng.standard_normal(len(xf)) * 100 if garbage == "random" else -xf

    monkeypatch.setattr(lowdim, "_float_point", fake)
    fallbacks = 0
    for q in (cheiral_lp(1200, 4, False, seed=3), cheiral_lp(4000, 5, True, seed=4), sneaky_lp(1300, 5),
              random_lp(random.Random(9), 1200, 4, "infeasible")):
        r = solve_lp(**q)
        same_answer(q, r)
        fallbacks += sum(r.stats.get(k, 0) for k in ("float_false_alarms", "float_missed"))
        if garbage == "none" and not r.stats.get("general_rounds"):  # every pivot priced exactly
            assert r.stats.get("exact_pricing", 0) == r.stats["pivots"]
    assert garbage == "none" or fallbacks > 0  # the wrong floats were noticed and overruled exactly


@pytest.mark.parametrize("wrong", ["singular", "dual infeasible", "repeated"])
def test_a_wrong_highs_start_basis_falls_back_to_the_exact_simplex(monkeypatch, wrong):
    rng = random.Random(21)
    q = random_lp(rng, 1400, 3, "optimal")
    q["bounds"] = None  # no closed-form start: the start basis comes from the float hint
    A, b = q["A_ub"], q["b_ub"]
    A.append([u + v for u, v in zip(A[0], A[1])])  # a redundant row: rows 0, 1 and this one are dependent
    b.append(b[0] + b[1])
    bad = {"singular": lambda R, c: [0, 1, len(A) - 1],
           "dual infeasible": _dual_infeasible,
           "repeated": lambda R, c: [5, 5, 7]}[wrong]
    monkeypatch.setattr(lowdim, "_highs_start", lambda R, idx, c, stats: bad(R, c))
    r = solve_lp(**q, hint="highs")
    same_answer(q, r)
    assert r.stats.get("general_rounds", 0) >= 1  # the exact two-phase simplex took over


def _dual_infeasible(R, c):
    """Three rows forming a nonsingular basis whose multipliers y_B = A_B^-T c have a negative entry."""
    from flint import fmpq_mat

    n = R.n
    for i in range(0, R.m - 2, 3):
        B = [i, i + 1, i + 2]
        AB = fmpq_mat(n, n, R.M[B, :n].ravel().tolist())
        if AB.det() != 0 and any(v < 0 for v in AB.transpose().solve(fmpq_mat(n, 1, c)).entries()):
            return B
    raise AssertionError("no dual infeasible basis")


def test_highs_hint_on_a_nearly_degenerate_lp_with_huge_and_tiny_coefficients():
    """Rows 2^38 apart in scale, a vertex where many rows nearly meet: whatever HiGHS proposes, the answer is the
    exact one (same optimum as without the hint, certificate re-checked)."""
    import scipy  # noqa: F401  (the test extra installs it: missing is a failure, not a skip)
    rng = random.Random(8)
    n, N = 3, 2 ** 38
    A, b = [], []
    for k in range(1500):
        if k % 3 == 0:
            row = [N + rng.randint(-3, 3), N + rng.randint(-3, 3), N + rng.randint(-3, 3)]
            A.append(row)
            b.append(sum(row) - rng.randint(0, 2))
        else:
            row = [rng.randint(-2, 2) for _ in range(n)]
            A.append(row)
            b.append(sum(abs(a) for a in row) + rng.randint(0, 1))
    q = dict(c=[1, 1, 1], A_ub=A, b_ub=b, bounds=None)
    r = solve_lp(**q, hint="highs")
    r0 = solve_lp(**q, hint=None)
    same_answer(q, r)
    assert r.status == r0.status and r.value == r0.value
