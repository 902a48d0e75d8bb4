"""Mixed strict / non-strict / equality systems: simplex vs Fourier-Motzkin, Motzkin certificates, boundary cases."""

import random

import pytest
from hypothesis import given, settings, strategies as st

from exactchiral.cones import feasible
from exactchiral.cones import fourier_motzkin as fm
from exactchiral.cones.certificates import check_feasibility
from exactchiral.errors import NotANumberError, ShapeError


@st.composite
def systems(draw):
    n = draw(st.integers(1, 4))
    e = st.integers(-2, 2)

    def M(k):
        return [[draw(e) for _ in range(n)] for _ in range(k)]

    p, q, k = draw(st.integers(0, 4)), draw(st.integers(0, 5)), draw(st.integers(0, 2))
    sy = dict(strict=M(p), nonstrict=M(q), equal=M(k), n=n)
    if draw(st.booleans()):
        sy.update(strict_rhs=[draw(e) for _ in range(p)], nonstrict_rhs=[draw(e) for _ in range(q)],
                  equal_rhs=[draw(e) for _ in range(k)])
    return sy


@settings(max_examples=200, deadline=None)
@given(systems())
def test_simplex_and_fourier_motzkin_agree_and_certificates_verify(sy):
    r1, r2 = feasible(**sy), fm.feasible(**sy)
    assert r1.feasible == r2.feasible
    assert check_feasibility(sy, r1, explain=True) == (True, "ok")
    assert check_feasibility(sy, r2, explain=True) == (True, "ok")


@settings(max_examples=40, deadline=None)
@given(systems())
def test_lp_redundancy_removal_does_not_change_the_answer(sy):
    r = fm.feasible(**sy, lp_redundancy=True)
    assert r.feasible == feasible(**sy).feasible
    assert check_feasibility(sy, r)


BOUNDARY = [
    # only solution x = 0 of the closed cone: strict version infeasible
    dict(nonstrict=[[1, 1], [1, -1], [-1, 0]]),
    # only solution x = 1 (inhomogeneous)
    dict(nonstrict=[[1], [-1]], nonstrict_rhs=[1, -1]),
    # a segment on the line x + y = 1 touching x >= 0, y >= 0 only at its ends, with x = y forced
    dict(nonstrict=[[1, 0], [0, 1], [-1, -1]], nonstrict_rhs=[0, 0, -1], equal=[[1, -1]], equal_rhs=[0]),
]


@pytest.mark.parametrize("sy", BOUNDARY)
def test_boundary_only_systems(sy):
    r = feasible(**sy)
    assert r.feasible and check_feasibility(sy, r)
    strict = {"strict": sy["nonstrict"], "strict_rhs": sy.get("nonstrict_rhs")}
    strict.update({k: v for k, v in sy.items() if k.startswith("equal")})
    if "equal" in sy:  # the segment example: its strict version is feasible (open segment), so tighten it
        strict["strict"] = sy["nonstrict"] + [[1, -2]]
        strict["strict_rhs"] = sy["nonstrict_rhs"] + [0]
    s = {k: v for k, v in strict.items() if v is not None}
    r2, r3 = feasible(**s), fm.feasible(**s)
    assert not r2.feasible and not r3.feasible
    assert check_feasibility(s, r2) and check_feasibility(s, r3)


def test_certificate_kinds():
    g = feasible(strict=[[1, 0], [-1, 0]])
    assert not g.feasible and g.certificate.kind == "gordan"
    f = feasible(nonstrict=[[1], [-1]], nonstrict_rhs=[1, 0])
    assert not f.feasible and f.certificate.kind == "farkas"
    m = feasible(strict=[[1, 0]], nonstrict=[[-1, 1], [0, -1]])
    assert not m.feasible and m.certificate.kind == "motzkin"


def test_strictness_is_exact_not_epsilon():
    tiny = "1/" + str(10**40)
    sy = dict(strict=[[1], [-1]], strict_rhs=[0, "-" + tiny])  # 0 < x < 10^-40
    r = feasible(**sy)
    assert r.feasible and check_feasibility(sy, r)
    sy2 = dict(strict=[[1], [-1]], strict_rhs=[tiny, "-" + tiny])  # 10^-40 < x < 10^-40
    assert not feasible(**sy2).feasible and not fm.feasible(**sy2).feasible


def test_many_strict_rows_feasible_and_infeasible():
    rng = random.Random(11)
    xs = [3, -1, 2, 5]
    S = []
    while len(S) < 300:
        r = [rng.randint(-9, 9) for _ in range(4)]
        v = sum(a * b for a, b in zip(r, xs))
        if v:
            S.append(r if v > 0 else [-a for a in r])
    r = feasible(strict=S)
    assert r.feasible and check_feasibility({"strict": S}, r)
    S2 = S + [[-a for a in S[17]]]
    r2 = feasible(strict=S2)
    assert not r2.feasible and check_feasibility({"strict": S2}, r2)


def test_tampered_and_foreign_certificates_are_rejected():
    sy = dict(strict=[[1, 0]], nonstrict=[[-1, 1], [0, -1]])
    r = feasible(**sy)
    assert check_feasibility(sy, r)
    c = r.certificate
    bad = type(c)(c.y_strict, type(c.y_nonstrict)([c.y_nonstrict[0], c.y_nonstrict[1] + 1]), c.y_equal)
    assert not check_feasibility(sy, type(r)(False, certificate=bad))
    assert not check_feasibility(dict(sy, nonstrict=[[-1, 1], [0, 1]]), r)  # different question
    w = feasible(strict=[[1, 1]])
    assert check_feasibility({"strict": [[1, 1]]}, w)
    assert not check_feasibility({"strict": [[1, 1]], "strict_rhs": [10**6]}, w)
    assert not check_feasibility({"strict": [[1, 1]]}, type(w)(True, witness=[0, 0]))


@pytest.mark.parametrize("bad, err", [
    (dict(strict=[[1, 2], [1]]), ShapeError),
    (dict(strict=[[1, float("nan")]]), NotANumberError),
    (dict(strict=[[1, 2]], nonstrict=[[1, 2, 3]]), ShapeError),
    (dict(strict=[[1, 2]], strict_rhs=[1, 2]), ShapeError),
    (dict(), ShapeError),
])
def test_bad_input(bad, err):
    with pytest.raises(err):
        feasible(**bad)
    with pytest.raises(err):
        fm.feasible(**bad)


def _highs_strict(S):
    """scipy HiGHS on the benchmark's float LP for {x : S x > 0}: max t, S x >= t, -1 <= x <= 1, t <= 1.
    Returns (verdict t* > 0, t*)."""
    import numpy as np
    from scipy.optimize import linprog

    A = np.array([[float(a) for a in r] for r in S])
    m, d = A.shape
    res = linprog(np.r_[np.zeros(d), -1.0], A_ub=np.c_[-A, np.ones(m)], b_ub=np.zeros(m),
                  bounds=[(-1, 1)] * d + [(None, 1)], method="highs")
    assert res.status == 0
    return -res.fun > 0, -res.fun


def _cheiral_rows(rng, m, d, noisy):
    """Benchmark-shaped rows sigma_k H X_k (signs from a hidden plane; a few flipped when noisy)."""
    H = [[rng.randint(-5, 5) for _ in range(d)] for _ in range(d)]
    v = [rng.randint(-5, 5) for _ in range(d)]
    out = []
    while len(out) < m:
        X = [rng.randint(-20, 20) for _ in range(d - 1)] + [rng.randint(1, 5)]
        a = [sum(H[i][j] * X[j] for j in range(d)) for i in range(d)]
        s = sum(x * y for x, y in zip(a, v))
        if s:
            sg = (1 if s > 0 else -1) * (-1 if noisy and rng.random() < 0.1 else 1)
            out.append([sg * x for x in a])
    return out


def test_float_cross_check_against_highs_on_cheiral_shaped_systems():
    """The same strict homogeneous systems to the exact solver and to HiGHS: report the agreement; every
    disagreement must be one where HiGHS's optimum is inside its own tolerance (|t*| < 1e-6)."""
    import scipy  # noqa: F401  (in the test extra)
    rng = random.Random(5)
    agree = total = feas = 0
    for k in range(80):
        d, m = rng.choice([3, 4, 5]), rng.choice([5, 20, 150])
        S = _cheiral_rows(rng, m, d, noisy=k % 2 == 1)
        r = feasible(strict=S)
        assert check_feasibility({"strict": S}, r, explain=True) == (True, "ok")
        hv, t = _highs_strict(S)
        total += 1
        feas += r.feasible
        if hv == r.feasible:
            agree += 1
        else:
            assert abs(t) < 1e-6, (S, r, t)
            print(f"disagreement: d={len(S[0])}, m={len(S)}, exact feasible={r.feasible}, HiGHS t*={t!r}")
    print(f"HiGHS agreement on cheiral-shaped strict systems: {agree}/{total} ({feas} feasible)")
    assert 10 <= feas <= total - 10  # both verdicts reached
    assert agree >= total - 2


def test_nearly_degenerate_sliver_where_highs_is_wrong():
    """{x : x_1 > 0, 10^-9 x_2 - x_1 > 0} is a cone of angular width ~10^-9 (x = (1/(2 10^9), 1) is in it).
    HiGHS's optimum of max t (S x >= t, |x| <= 1) is 5e-10, below its 1e-7 feasibility tolerance: it reports
    t* = 0, i.e. "infeasible"; the exact answer is feasible with a checked witness."""
    import scipy  # noqa: F401  (in the test extra)
    from fractions import Fraction

    S = [[1, 0], [-1, Fraction(1, 10**9)]]
    r = feasible(strict=S)
    assert r.feasible and check_feasibility({"strict": S}, r)
    assert fm.feasible(strict=S).feasible  # the second exact procedure agrees
    hv, t = _highs_strict([[1, 0], [-1, 1e-9]])
    assert not hv and t == 0  # the float verdict: wrong


def test_fm_lp_pruning_with_chernikov_regression():
    """Found by hypothesis: LP pruning removed x_0 >= 0 (implied by x_0 >= x_2 >= 0), after which Chernikov's
    count (relative to the input rows) discarded x_0 - x_2 >= 0 + x_2 >= 0 and the contradiction with -x_0 > 0
    was lost.  Chernikov's count now restarts after every pruning."""
    sy = {"strict": [[0, 1, 0, 0], [-1, 0, 0, 0]],
          "nonstrict": [[0, 0, 1, -1], [0, 0, -1, 1], [0, 0, 0, 1], [1, 0, 0, -1]], "n": 4}
    for lp in (False, True):
        r = fm.feasible(**sy, lp_redundancy=lp)
        assert not r.feasible and check_feasibility(sy, r)


def _random_system(rng):
    """Mirror of the hypothesis strategy plus deliberately degenerate shapes (repeated, zero and opposite rows)."""
    n = rng.randint(1, 4)

    def M(k):
        return [[rng.randint(-2, 2) for _ in range(n)] for _ in range(k)]

    sy = dict(strict=M(rng.randint(0, 4)), nonstrict=M(rng.randint(0, 5)), equal=M(rng.randint(0, 2)), n=n)
    if rng.random() < 0.3 and sy["nonstrict"]:  # degenerate: repeat a row, add its opposite or a zero row
        r = sy["nonstrict"][0]
        sy["nonstrict"] += [list(r), [-a for a in r], [0] * n][: rng.randint(1, 3)]
    if rng.random() < 0.5:
        sy.update(strict_rhs=[rng.randint(-2, 2) for _ in sy["strict"]],
                  nonstrict_rhs=[rng.randint(-2, 2) for _ in sy["nonstrict"]],
                  equal_rhs=[rng.randint(-2, 2) for _ in sy["equal"]])
    return sy


def test_simplex_and_fourier_motzkin_agree_across_all_kinds():
    """Seeded companion of the hypothesis test that also counts what it reached: feasible and infeasible,
    with strict rows, with equations, inhomogeneous, unbounded feasible sets (an LP with a random objective
    over the closed system is unbounded) and degenerate systems."""
    from exactchiral.cones import solve_lp

    rng = random.Random(2024)
    seen = dict(feasible=0, infeasible=0, strict=0, equal=0, inhomogeneous=0, unbounded=0, degenerate=0)
    for _ in range(300):
        sy = _random_system(rng)
        r1, r2 = feasible(**sy), fm.feasible(**sy)
        assert r1.feasible == r2.feasible, sy
        assert check_feasibility(sy, r1) and check_feasibility(sy, r2)
        seen["feasible" if r1.feasible else "infeasible"] += 1
        seen["strict"] += bool(sy["strict"])
        seen["equal"] += bool(sy["equal"])
        seen["inhomogeneous"] += "strict_rhs" in sy
        rows = sy["nonstrict"]
        seen["degenerate"] += len({tuple(r) for r in rows}) < len(rows) or any(not any(r) for r in rows)
        if r1.feasible and not sy["strict"]:
            n = sy["n"]
            q = dict(c=[rng.randint(-2, 2) for _ in range(n)], A_ub=[[-a for a in r] for r in rows] or None,
                     b_ub=[-v for v in sy.get("nonstrict_rhs", [0] * len(rows))] or None,
                     A_eq=sy["equal"] or None, b_eq=sy.get("equal_rhs", [0] * len(sy["equal"])) or None)
            lp = solve_lp(**q)
            assert lp.status != "infeasible"  # the simplex LP agrees with both feasibility answers
            seen["unbounded"] += lp.status == "unbounded"
    print(seen)
    assert all(v >= 15 for v in seen.values()), seen


def test_large_inhomogeneous_rational_system_uses_constraint_generation():
    """More rows than CG_THRESHOLD, rational and inhomogeneous (the inhomogeneous start basis), both verdicts."""
    from fractions import Fraction

    from exactchiral.cones.lp import CG_THRESHOLD

    rng = random.Random(9)
    x = [Fraction(1, 3), Fraction(-2, 7), Fraction(5, 2)]
    S, s = [], []
    while len(S) < 3 * CG_THRESHOLD:
        r = [Fraction(rng.randint(-9, 9), rng.randint(1, 4)) for _ in range(3)]
        v = sum(a * b for a, b in zip(r, x))
        S.append(r)
        s.append(v - Fraction(rng.randint(1, 5), 7))  # x satisfies r.x > rhs
    sy = dict(strict=S, strict_rhs=s)
    r = feasible(**sy)
    assert r.feasible and check_feasibility(sy, r) and r.stats.get("rounds", 0) >= 1
    sy2 = dict(strict=S + [[-a for a in S[3]]], strict_rhs=s + [-s[3]])  # r.x > s and -r.x > -s: empty
    r2 = feasible(**sy2)
    assert not r2.feasible and check_feasibility(sy2, r2)
