"""Exact LP (exactchiral.cones.lp): certificates, classic hard cases, float cross-check, bad input."""

from fractions import Fraction

import pytest
from hypothesis import given, settings, strategies as st

from exactchiral.cones import solve_lp
from exactchiral.cones.certificates import check_lp
from exactchiral.errors import NotANumberError, ShapeError

small = st.integers(-3, 3)


def F(v):
    """An exact result value as a Fraction."""
    return Fraction(int(v.p), int(v.q))


@st.composite
def lps(draw):
    n = draw(st.integers(1, 4))
    m = draw(st.integers(0, 6))
    k = draw(st.integers(0, 2))
    A = [[draw(small) for _ in range(n)] for _ in range(m)]
    E = [[draw(small) for _ in range(n)] for _ in range(k)]
    bounds = draw(st.sampled_from([None, (0, None), "mixed"]))
    if bounds == "mixed":
        bounds = [(draw(st.sampled_from([None, -1, 0])), draw(st.sampled_from([None, 1, 2]))) for _ in range(n)]
    return dict(c=[draw(small) for _ in range(n)], A_ub=A or None, b_ub=[draw(small) for _ in range(m)] or None,
                A_eq=E or None, b_eq=[draw(small) for _ in range(k)] or None, bounds=bounds,
                maximize=draw(st.booleans()))


@settings(max_examples=150, deadline=None)
@given(lps())
def test_every_lp_certificate_verifies(q):
    r = solve_lp(**q)
    assert r.status in ("optimal", "infeasible", "unbounded")
    assert check_lp(q, r, explain=True) == (True, "ok")
    # Fourier-Motzkin decides the feasibility of the same constraints independently
    from exactchiral.cones import fourier_motzkin as fm

    n = len(q["c"])
    rows, rhs = [[-a for a in r_] for r_ in (q["A_ub"] or [])], [-v for v in (q["b_ub"] or [])]
    lo_hi = [q["bounds"]] * n if isinstance(q["bounds"], tuple) else (q["bounds"] or [(None, None)] * n)
    for j, (lo, hi) in enumerate(lo_hi):
        e = [1 if k == j else 0 for k in range(n)]
        if lo is not None:
            rows.append(e)
            rhs.append(lo)
        if hi is not None:
            rows.append([-v for v in e])
            rhs.append(-hi)
    sy = dict(nonstrict=rows, nonstrict_rhs=rhs, equal=q["A_eq"] or [], equal_rhs=q["b_eq"] or [], n=n)
    assert fm.feasible(**sy).feasible == (r.status != "infeasible")


def test_lp_generator_reaches_every_status():
    import random

    rng = random.Random(1)
    seen = {"optimal": 0, "infeasible": 0, "unbounded": 0}
    for _ in range(300):
        n, m = rng.randint(1, 4), rng.randint(0, 6)
        q = dict(c=[rng.randint(-3, 3) for _ in range(n)],
                 A_ub=[[rng.randint(-3, 3) for _ in range(n)] for _ in range(m)] or None,
                 b_ub=[rng.randint(-3, 3) for _ in range(m)] or None,
                 A_eq=[[rng.randint(-3, 3) for _ in range(n)]] if rng.random() < 0.3 else None, b_eq=None,
                 bounds=rng.choice([None, (0, None)]), maximize=rng.random() < 0.5)
        if q["A_eq"]:
            q["b_eq"] = [rng.randint(-3, 3)]
        r = solve_lp(**q)
        assert check_lp(q, r)
        seen[r.status] += 1
    assert min(seen.values()) >= 20, seen


def scipy_status(q):
    import numpy as np
    from scipy.optimize import linprog

    n = len(q["c"])
    c = np.array(q["c"], float) * (-1 if q["maximize"] else 1)
    bounds = q["bounds"]
    if bounds is None:
        bounds = [(None, None)] * n
    res = linprog(c, A_ub=q["A_ub"], b_ub=q["b_ub"], A_eq=q["A_eq"], b_eq=q["b_eq"], bounds=bounds,
                  method="highs")
    status = {0: "optimal", 2: "infeasible", 3: "unbounded"}.get(res.status, "other")
    return status, (None if res.status != 0 else (-res.fun if q["maximize"] else res.fun))


def test_float_cross_check_against_highs_on_random_problems():
    import scipy  # noqa: F401  (in the test extra)
    import random

    rng = random.Random(7)
    agree = total = 0
    for _ in range(200):
        n, m = rng.randint(1, 4), rng.randint(1, 6)
        q = dict(c=[rng.randint(-3, 3) for _ in range(n)],
                 A_ub=[[rng.randint(-3, 3) for _ in range(n)] for _ in range(m)],
                 b_ub=[rng.randint(-3, 3) for _ in range(m)], A_eq=None, b_eq=None,
                 bounds=rng.choice([None, (0, None)]), maximize=rng.random() < 0.5)
        r = solve_lp(**q)
        st_, val = scipy_status(q)
        total += 1
        same = st_ == r.status and (val is None or abs(val - float(F(r.value))) < 1e-7)
        agree += same
    print(f"HiGHS agreement on small integer LPs: {agree}/{total}")
    # on small integer data both must agree; a disagreement is a bug in one of them worth looking at
    assert agree == total


def test_nearly_degenerate_example_where_float_is_wrong():
    """x >= 10^-9 and x <= 0: empty.  HiGHS's primal feasibility tolerance (1e-7) accepts x = 0."""
    import scipy  # noqa: F401  (in the test extra)
    q = dict(c=[1], A_ub=[[-1], [1]], b_ub=[Fraction(-1, 10**9), 0], A_eq=None, b_eq=None, bounds=None,
             maximize=True)
    r = solve_lp(**q)
    assert r.status == "infeasible"
    assert check_lp(q, r)
    status, _ = scipy_status(dict(q, b_ub=[-1e-9, 0]))
    assert status == "optimal"  # the float answer: wrong


def test_beale_cycling_example():
    """Beale (1955): cycles under the textbook Dantzig rule with naive tie-breaking; optimum -5/4 (minimise)."""
    c = [Fraction(-3, 4), 20, Fraction(-1, 2), 6]
    A = [[Fraction(1, 4), -8, -1, 9], [Fraction(1, 2), -12, Fraction(-1, 2), 3], [0, 0, 1, 0]]
    q = dict(c=c, A_ub=A, b_ub=[0, 0, 1], A_eq=None, b_eq=None, bounds=(0, None), maximize=False)
    r = solve_lp(**q)
    assert r.status == "optimal" and F(r.value) == Fraction(-5, 4)
    assert check_lp(q, r)


def klee_minty(d):
    A = [[2 ** (i - j + 1) for j in range(i)] + [1] + [0] * (d - i - 1) for i in range(d)]
    b = [5 ** (i + 1) for i in range(d)]
    c = [2 ** (d - 1 - j) for j in range(d)]
    return dict(c=c, A_ub=A, b_ub=b, A_eq=None, b_eq=None, bounds=(0, None), maximize=True)


@pytest.mark.parametrize("d", range(3, 9))
def test_klee_minty(d):
    q = klee_minty(d)
    r = solve_lp(**q)
    assert r.status == "optimal" and r.value == 5 ** d
    assert list(r.x) == [0] * (d - 1) + [5 ** d]
    assert check_lp(q, r)


def test_degenerate_vertex_with_many_redundant_rows():
    # 40 constraints all tight at the optimum (1, 1): highly degenerate
    A = [[k, 40 - k] for k in range(1, 40)] + [[1, 0]]
    b = [40] * 39 + [1]
    q = dict(c=[1, 1], A_ub=A, b_ub=b, A_eq=None, b_eq=None, bounds=None, maximize=True)
    r = solve_lp(**q)
    assert r.status == "optimal" and r.value == 2 and check_lp(q, r)


@pytest.mark.parametrize("hint", [None, "highs"])
def test_many_rows_constraint_generation(hint):
    import random

    rng = random.Random(3)
    A = [[rng.randint(-20, 20) for _ in range(4)] for _ in range(400)]
    b = [rng.randint(1, 30) for _ in range(400)]
    q = dict(c=[1, -2, 3, 1], A_ub=A, b_ub=b, A_eq=None, b_eq=None, bounds=None, maximize=True)
    r = solve_lp(**q, hint=hint) if hint else solve_lp(**q, hint=None)
    assert r.status == "optimal" and check_lp(q, r)
    r2 = solve_lp(**dict(q, A_ub=A[:60], b_ub=b[:60]))
    assert r2.value >= r.value  # fewer constraints: never smaller


def test_unbounded_and_infeasible_have_certificates():
    q = dict(c=[1, 0], A_ub=[[-1, 0]], b_ub=[0], A_eq=None, b_eq=None, bounds=None, maximize=True)
    r = solve_lp(**q)
    assert r.status == "unbounded" and check_lp(q, r)
    q2 = dict(c=[1, 1], A_ub=[[1, 1]], b_ub=[1], A_eq=[[1, 1]], b_eq=[2], bounds=None, maximize=True)
    r2 = solve_lp(**q2)
    assert r2.status == "infeasible" and check_lp(q2, r2)


def test_tampered_and_foreign_certificates_are_rejected():
    import copy

    q = dict(c=[1, 1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 6], A_eq=None, b_eq=None, bounds=(0, None), maximize=True)
    r = solve_lp(**q)
    assert check_lp(q, r)
    t = copy.copy(r)
    t.y_ub = [F(r.y_ub[0]) + Fraction(1, 10**6), F(r.y_ub[1])]
    assert not check_lp(q, t)
    t = copy.copy(r)
    t.x = [F(r.x[0]), F(r.x[1]) + Fraction(1, 10**9)]
    assert not check_lp(q, t)
    t = copy.copy(r)
    t.status = "infeasible"
    assert not check_lp(q, t)
    other = dict(q, b_ub=[4, 7])  # a different question
    assert not check_lp(other, r)
    qi = dict(c=[1], A_ub=[[1], [-1]], b_ub=[1, -2], A_eq=None, b_eq=None, bounds=None, maximize=True)
    ri = solve_lp(**qi)
    assert check_lp(qi, ri) and not check_lp(dict(qi, b_ub=[2, -2]), ri)


@pytest.mark.parametrize("bad, err", [
    (dict(c=[1, 2], A_ub=[[1, 2], [3]], b_ub=[1, 2]), ShapeError),
    (dict(c=[1, float("nan")]), NotANumberError),
    (dict(c=[1, 2], A_ub=[[1, 2, 3]], b_ub=[1]), ShapeError),
    (dict(c=[1, 2], A_ub=[[1, 2]], b_ub=[1, 2]), ShapeError),
    (dict(c=[1, 2], A_ub=[[1, float("inf")]], b_ub=[1]), NotANumberError),
    (dict(c=[]), ShapeError),
    (dict(c=[1], bounds=[(0, 1), (0, 1)]), ShapeError),
    (dict(c=[True]), NotANumberError),
])
def test_bad_input_raises_clear_errors(bad, err):
    with pytest.raises(err):
        solve_lp(**bad)


def test_inputs_are_read_exactly():
    import numpy as np

    r = solve_lp(np.array([1.0]), A_ub=np.array([[1.0]]), b_ub=np.array([0.1]))
    assert F(r.value) == Fraction(0.1)  # the binary value 0.1 denotes, not 1/10
    r = solve_lp(["1"], A_ub=[["3"]], b_ub=["1/7"])
    assert F(r.value) == Fraction(1, 21)
