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
