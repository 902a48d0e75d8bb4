"""The cone checkers (:mod:`exactchiral.cones.certificates`) and the solvers' certificate paths on what their
users hand them (issue 14, the survivors of the mutation run)."""

from __future__ import annotations

import re
from decimal import Decimal
from fractions import Fraction
from types import SimpleNamespace

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpz

from exactchiral.cones.certificates import (check_cone_membership, check_dual_membership, check_dual_strict,
                                            check_feasibility, check_lp, check_remark1)
from exactchiral.errors import CertificateFormatError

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


# --- check_remark1: every rejection says which condition failed --------------------------------------------------

A1 = [[0, 1]]                       # y_2 = 0
W1 = [[1, 0], [-1, 0]]              # y_1 >= eps and -y_1 >= eps: the optimum is 0
R1 = dict(y=[0, 0], value=0, mu=[Fraction(1, 2), Fraction(1, 2)], z=[0])


@pytest.mark.parametrize("change, reason", [
    (dict(y=[0, 0, 0]), "y has length 3, expected 2"),
    (dict(y=[0, 1]), "A y != 0 in row 0"),
    (dict(value=Fraction(1, 2)), "y does not attain the value"),
    (dict(mu=[1, 1]), "mu is not a probability vector"),
    (dict(mu=[-1, 2]), "mu is not a probability vector"),
    (dict(mu=[1, 0]), "sum mu_j w_j \\+ A\\^T z != 0"),
    (dict(value=-1), "the dual proves value <= 0 but the reported value is not 0"),
], ids=["length", "Ay", "attain", "sum-mu", "negative-mu", "combination", "value"])
def test_remark1_rejections_give_the_failed_condition(change, reason):
    assert check_remark1(A1, W1, SimpleNamespace(**R1)) is True
    assert check_remark1(A1, W1, SimpleNamespace(**R1), explain=True) == (True, "ok")
    ok, why = check_remark1(A1, W1, SimpleNamespace(**dict(R1, **change)), explain=True)
    assert not ok and re.fullmatch(reason, why), why


def test_remark1_y_of_another_dimension_is_rejected_without_generators():
    """With no w_j the dimension comes from A: a y of another length is another instance's answer."""
    assert check_remark1([[1, 0, 0]], [], SimpleNamespace(y=[0, 1, 0], value=1))
    assert not check_remark1([[1, 0, 0]], [], SimpleNamespace(y=[0, 1], value=1))


@pytest.mark.parametrize("A, W, change, words", [
    ([[0, 1, 0]], W1, {}, "A has 3 columns but the w_j have 2 entries"),
    ([[0, 1], [0]], W1, {}, "^A is ragged"),
    (A1, W1, dict(y="ab"), "^y must be a sequence"),
    (A1, W1, dict(mu=5), "^mu must be a sequence"),
    (A1, W1, dict(z=5), "^z must be a sequence"),
], ids=["columns", "A", "y", "mu", "z"])
def test_remark1_format_errors_name_the_field(A, W, change, words):
    with pytest.raises(CertificateFormatError, match=words):
        check_remark1(A, W, SimpleNamespace(**dict(R1, **change)))


# --- cone and dual-cone membership: the reasons and the field names ----------------------------------------------

G2 = [[1, 0], [1, 1]]               # the cone between the x-axis and the diagonal


@pytest.mark.parametrize("x, cert, reason", [
    ([2, 1], ("in", [1, 1]), "ok"),
    ([2, 1], ("in", [1, 1, 0]), "lambdas has length 3, expected 2"),
    ([2, 1], ("in", [3, -1]), "a coefficient is negative"),
    ([2, 1], ("in", [1, 2]), "the combination is not x"),
    ([0, 1], ("out", [1, -1]), "ok"),
    ([0, 1], ("out", [1, -1, 0]), "y has length 3, expected 2"),
    ([0, 1], ("out", [-1, 0]), "y is not in the dual cone"),
    ([0, 1], ("out", [0, 1]), "y does not separate x"),
], ids=["in", "in-length", "in-negative", "in-combination", "out", "out-length", "out-dual", "out-separate"])
def test_cone_membership_reasons(x, cert, reason):
    assert check_cone_membership(G2, x, cert, explain=True) == (reason == "ok", reason)
    assert check_cone_membership(G2, x, cert) is (reason == "ok")


@pytest.mark.parametrize("call, words", [
    (lambda: check_cone_membership(G2, "ab", ("in", [1, 1])), "^x must be a sequence"),
    (lambda: check_cone_membership(G2, [2, 1], ("in", 5)), "^lambdas must be a sequence"),
    (lambda: check_cone_membership(G2, [0, 1], ("out", 5)), "^y must be a sequence"),
    (lambda: check_dual_membership(G2, "ab", ("in", None)), "^y must be a sequence"),
    (lambda: check_dual_membership(G2, [1, 0], ("out", "0")), "the named generator must be an integer index"),
    (lambda: check_dual_membership(G2, [1, 0, 0], ("in", None)), "y has length 3, the generators 2"),
    (lambda: check_cone_membership(G2, [2, 1], 5), "a membership certificate is a pair \\(kind, data\\), got 5"),
    (lambda: check_cone_membership(G2, [2, 1], ("maybe", [1])), "unknown certificate kind 'maybe'"),
], ids=["x", "lambdas", "y", "dual-y", "dual-index", "dual-length", "pair", "kind"])
def test_cone_format_errors_name_the_field(call, words):
    with pytest.raises(CertificateFormatError, match=words):
        call()


@pytest.mark.parametrize("y, cert, weak, strict", [
    ([1, 0], ("in", None), (True, "ok"), (True, "ok")),
    ([1, -1], ("in", None), (True, "ok"), (False, "y^T u_i <= 0 for some generator")),
    ([1, -2], ("in", None), (False, "y^T u_i < 0 for some generator"),
     (False, "y^T u_i <= 0 for some generator")),
    ([1, -1], ("out", 1), (False, "the named generator does not have y^T u_i < 0"), (True, "ok")),
    ([1, -2], ("out", 1), (True, "ok"), (True, "ok")),
    ([1, -2], ("out", 2), (False, "the named generator does not have y^T u_i < 0"),
     (False, "the named generator does not have y^T u_i <= 0")),
], ids=["interior", "boundary", "outside", "boundary-named", "outside-named", "index-past-the-end"])
def test_dual_and_strict_dual_membership_decide_the_boundary_exactly(y, cert, weak, strict):
    """y^T u_i = 0 is in K* and not in its strict set: the two checkers differ exactly there."""
    assert check_dual_membership(G2, y, cert, explain=True) == weak
    assert check_dual_strict(G2, y, cert, explain=True) == strict
    assert check_dual_membership(G2, y, cert) is weak[0] and check_dual_strict(G2, y, cert) is strict[0]


# --- check_lp: every certificate condition, at fractional boundaries, with the reason ---------------------------

# max x1 + x2  s.t.  x1 + 2 x2 <= 4,  x1 - x2 = 1,  x1 >= 0 (a string bound), x2 <= 3 (a float bound)
LP = {"c": [1, 1], "A_ub": [[1, 2]], "b_ub": [4], "A_eq": [[1, -1]], "b_eq": [1],
      "bounds": [("0", None), (None, 3.0)]}
OPT = dict(status="optimal", x=[2, 1], value=3, y_ub=[Fraction(2, 3)], y_eq=[Fraction(1, 3)], y_lower=[0, 0],
           y_upper=[0, 0])
# max x  s.t.  x <= -1,  x >= 0: infeasible
INF_LP = {"c": [1], "A_ub": [[1]], "b_ub": [-1], "bounds": (0, None)}
INF = dict(status="infeasible", farkas=SimpleNamespace(y_ub=[1], y_eq=[], y_lower=[-1], y_upper=[0]))
# max x1  s.t.  x2 - x1 <= 0,  x1 >= 0,  x2 <= 5: unbounded along (1, 0)
UNB_LP = {"c": [1, 0], "A_ub": [[-1, 1]], "b_ub": [0], "bounds": ((0, None), (None, 5))}
UNB = dict(status="unbounded", x=[0, 0], ray=[1, 0])


def _lp(q, res, **change):
    return check_lp(q, SimpleNamespace(**dict(res, **change)), explain=True)


@pytest.mark.parametrize("q, res, change, reason", [
    (LP, OPT, {}, "ok"),
    (LP, OPT, dict(x=[2, 1, 0]), "x has length 3, expected 2"),
    (LP, OPT, dict(x=[3, 2]), "x violates inequality row 0"),
    (LP, OPT, dict(x=[1, 1]), "x violates equality row 0"),
    (LP, OPT, dict(x=[-1, -2]), "x_0 is below its lower bound"),
    (LP, OPT, dict(y_ub=[Fraction(-2, 3)]), "an inequality multiplier has the wrong sign"),
    (LP, OPT, dict(y_lower=[Fraction(1, 2), 0]), "lower-bound multiplier 0 is wrong .*"),
    (LP, OPT, dict(y_lower=[0, Fraction(-1, 2)]), "lower-bound multiplier 1 is wrong .*"),
    (LP, OPT, dict(y_upper=[Fraction(1, 2), 0]), "upper-bound multiplier 0 is wrong .*"),
    (LP, OPT, dict(y_upper=[0, Fraction(-1, 2)]), "upper-bound multiplier 1 is wrong .*"),
    (LP, OPT, dict(y_eq=[0]), "the duals do not combine the constraints into c"),
    (LP, OPT, dict(y_ub=[Fraction(4, 3)], y_eq=[Fraction(2, 3)]), "the duals do not combine the constraints into c"),
    (LP, OPT, dict(x=[1, 0], value=1), "primal and dual objective values differ"),
    (LP, OPT, dict(value=4), "the reported value is not c\\^T x"),
    (LP, OPT, dict(y_ub=[1, 0]), "y_ub has length 2, expected 1"),
    (LP, OPT, dict(y_eq=[0, 0]), "y_eq has length 2, expected 1"),
    (LP, OPT, dict(y_lower=[0]), "y_lower has length 1, expected 2"),
    (LP, OPT, dict(y_upper=[0, 0, 0]), "y_upper has length 3, expected 2"),
    (INF_LP, INF, {}, "ok"),
    (INF_LP, INF, dict(farkas=None), "no Farkas certificate"),
    (INF_LP, INF, dict(farkas=SimpleNamespace(y_ub=[1], y_eq=[], y_lower=[0], y_upper=[0])),
     "the Farkas combination of the constraint rows is not zero"),
    (INF_LP, INF, dict(farkas=SimpleNamespace(y_ub=[0], y_eq=[], y_lower=[0], y_upper=[0])),
     "the Farkas combination of the right-hand sides is not negative"),
    (UNB_LP, UNB, {}, "ok"),
    (UNB_LP, UNB, dict(ray=[1, 0, 0]), "ray has length 3, expected 2"),
    (UNB_LP, UNB, dict(x=[0]), "x has length 1, expected 2"),
    (UNB_LP, UNB, dict(ray=[1, Fraction(3, 2)]), "the ray leaves inequality row 0"),
    (UNB_LP, UNB, dict(ray=[1, Fraction(1, 2)]), "the ray leaves the bounds of x_1"),
    (UNB_LP, UNB, dict(ray=[-1, -2]), "the ray leaves the bounds of x_0"),
    (UNB_LP, UNB, dict(ray=[0, -1]), "the ray does not improve the objective"),
    (dict(UNB_LP, maximize=False), UNB, dict(ray=[Fraction(1, 2), 0]), "the ray does not improve the objective"),
    (dict(UNB_LP, maximize=False), UNB, dict(ray=[0, -1]), "the ray does not improve the objective"),
    (dict(UNB_LP, c=[-1, 0], maximize=False), UNB, {}, "ok"),
], ids=[f"case{i}" for i in range(32)])
def test_check_lp_decides_each_condition_and_names_it(q, res, change, reason):
    ok, why = _lp(q, res, **change)
    assert ok is (reason == "ok") and re.fullmatch(reason, why), why


def test_an_lp_ray_that_leaves_an_equation_is_rejected():
    q = dict(UNB_LP, A_eq=[[0, 1]], b_eq=[0])
    assert _lp(q, UNB) == (True, "ok")
    assert _lp(q, UNB, ray=[1, Fraction(-1, 2)]) == (False, "the ray leaves equality row 0")


@pytest.mark.parametrize("q, words", [
    (dict(LP, c="ab"), "^c must be a sequence"),
    (dict(LP, A_ub=[[1, 2], [1]]), "^A_ub row 1 has 1 entries, expected 2"),
    (dict(LP, A_eq=[[1, 2, 3]]), "^A_eq row 0 has 3 entries, expected 2"),
    (dict(LP, b_ub="x"), "^b_ub must be a sequence"),
    (dict(LP, b_eq="x"), "^b_eq must be a sequence"),
    (dict(LP, b_ub=[4, 5]), "the question's b_ub has length 2, expected 1"),
    (dict(LP, b_eq=[]), "the question's b_eq has length 0, expected 1"),
    (dict(LP, bounds=[(0, None)] * 3), "bounds has 3 pairs, expected 2"),
    (dict(LP, maximize="yes"), "^maximize must be True or False"),
], ids=["c", "A_ub", "A_eq", "b_ub", "b_eq", "b_ub-length", "b_eq-length", "bounds", "maximize"])
def test_a_malformed_lp_question_is_a_format_error_naming_the_field(q, words):
    """A right-hand side of the wrong length used to escape as the checker's private exception."""
    with pytest.raises(CertificateFormatError, match=words):
        check_lp(q, SimpleNamespace(**OPT))


def test_an_unknown_lp_status_is_a_format_error():
    with pytest.raises(CertificateFormatError, match="unknown LP status 'done' \\(expected optimal, infeasible"):
        check_lp(LP, SimpleNamespace(**dict(OPT, status="done")))


@pytest.mark.parametrize("bounds", [[None, (None, 5)], ((0, float("inf")), (-float("inf"), 5))],
                         ids=["None-pair", "infinities"])
def test_lp_bounds_without_a_side_are_no_bound(bounds):
    q = dict(UNB_LP, bounds=bounds)
    assert _lp(q, UNB) == (True, "ok")
    assert _lp(q, UNB, ray=[1, 1]) == (False, "the ray leaves the bounds of x_1")


def test_a_malformed_system_question_is_a_format_error():
    with pytest.raises(CertificateFormatError, match="the question's strict_rhs has length 2, expected 1"):
        check_feasibility({"n": 1, "strict": [[1]], "strict_rhs": [1, 2]}, {"feasible": True, "witness": [2]})


# --- Fourier-Motzkin witnesses: the simplest point of each interval (the documented choice) ----------------------

@pytest.mark.parametrize("strict, strict_rhs, nonstrict, nonstrict_rhs, x", [
    ([[1]], ["5/2"], [], [], 3), ([], [], [[1]], [3], 3), ([[1]], [3], [], [], 4),
    ([[-1]], ["5/2"], [], [], -3), ([], [], [[-1]], [3], -3), ([[-1]], [3], [], [], -4),
    ([[1], [-1]], [-1, -1], [], [], 0), ([[1]], ["-5/2"], [], [], 0),
    ([[1], [-1]], ["1/3", "-2/3"], [], [], "1/2"), ([], [], [[1], [-1]], ["1/3", "-1/3"], "1/3"),
    ([[1]], [2], [[-1]], [-3], 3), ([[-1]], [-3], [[1]], [2], 2),
], ids=["x>5/2", "x>=3", "x>3", "x<-5/2", "x<=-3", "x<-3", "|x|<1", "x>-5/2", "1/3<x<2/3", "x=1/3",
        "2<x<=3", "2<=x<3"])
def test_fourier_motzkin_witness_is_the_simplest_point(strict, strict_rhs, nonstrict, nonstrict_rhs, x):
    from flint import fmpq

    from exactchiral.cones import fourier_motzkin as fm

    q = lambda v: [fmpq(*map(int, str(t).split("/"))) if "/" in str(t) else fmpq(int(t)) for t in v]  # noqa: E731
    r = fm.feasible(strict=strict or None, strict_rhs=q(strict_rhs) or None, nonstrict=nonstrict or None,
                    nonstrict_rhs=q(nonstrict_rhs) or None, n=1)
    assert r.feasible and list(r.witness) == q([x])
    for chernikov in (True, False):
        assert fm.feasible(strict=strict or None, strict_rhs=q(strict_rhs) or None, nonstrict=nonstrict or None,
                           nonstrict_rhs=q(nonstrict_rhs) or None, n=1, chernikov=chernikov).witness == r.witness


def test_fourier_motzkin_two_variables_back_substitute_exactly():
    """x + y > 1, x - y >= 0, y >= 1/2: y is picked first (its interval [1/2, inf) gives 1), then x > 0, x >= 1."""
    from exactchiral.cones import fourier_motzkin as fm
    from exactchiral.cones.certificates import check_feasibility

    q = {"n": 2, "strict": [[1, 1]], "strict_rhs": [1], "nonstrict": [[1, -1], [0, 2]], "nonstrict_rhs": [0, 1]}
    r = fm.feasible(**q)
    assert r.feasible and check_feasibility(q, {"feasible": True, "witness": list(r.witness)})
    x, y = r.witness
    assert x + y > 1 and x - y >= 0 and 2 * y >= 1


# --- solve_lp: its input handling, and every status certified on bounded / free / mixed variables ---------------

def _solve(q, **kw):
    from exactchiral.cones.lp import solve_lp

    return solve_lp(q["c"], A_ub=q.get("A_ub"), b_ub=q.get("b_ub"), A_eq=q.get("A_eq"), b_eq=q.get("b_eq"),
                    bounds=q.get("bounds"), maximize=q.get("maximize", True), **kw)


@pytest.mark.parametrize("q, status, value", [
    (LP, "optimal", 3), (dict(LP, maximize=False, bounds=[(0, None), (-1, 3.0)]), "optimal", -1),
    (INF_LP, "infeasible", None), (UNB_LP, "unbounded", None),
    (dict(UNB_LP, bounds=[None, (float("-inf"), 5)]), "unbounded", None),
    (dict(UNB_LP, bounds=((0, float("inf")), (-float("inf"), 5))), "unbounded", None),
    (dict(UNB_LP, maximize=False), "optimal", 0), ({"c": [1, -1], "bounds": (0, 1)}, "optimal", 1),
    ({"c": [1], "bounds": [(1, 0)]}, "infeasible", None),
], ids=["optimal", "min", "infeasible", "unbounded", "None-pair", "infinities", "min-bounded", "one-pair",
        "empty-interval"])
def test_solve_lp_answers_carry_certificates_the_checker_accepts(q, status, value):
    for hint in ("auto", None):
        r = _solve(q, hint=hint)
        assert r.status == status and (value is None or r.value == value)
        assert r.maximize is q.get("maximize", True) and isinstance(r.stats, dict)
        assert check_lp(q, r, explain=True) == (True, "ok")


@pytest.mark.parametrize("kw, words", [
    (dict(c=[]), "c is empty"),
    (dict(c=[1, 1], A_ub=[[1, 1]]), "b_ub is missing"),
    (dict(c=[1, 1], A_eq=[[1, 1]]), "b_eq is missing"),
    (dict(c=[1, 1], bounds=[(0, 1)] * 3), "bounds has 3 pairs, expected one \\(lo, hi\\) pair per variable \\(2\\)"),
    (dict(c=[1, 1], bounds=[(0, 1), (0, 1, 2)]), "bounds\\[1\\] = \\(0, 1, 2\\) is not a \\(lo, hi\\) pair"),
    (dict(c=[1, 1], bounds=[(0, 1), 5]), "bounds\\[1\\] = 5 is not a \\(lo, hi\\) pair"),
    (dict(c=[1], hint="fast"), "hint must be 'auto', 'highs' or None, got 'fast'"),
], ids=["empty", "A_ub", "A_eq", "pairs", "triple", "scalar", "hint"])
def test_solve_lp_bad_input_is_named(kw, words):
    from exactchiral.cones.lp import solve_lp
    from exactchiral.errors import InputError

    with pytest.raises(InputError, match=words):
        solve_lp(**kw)


# --- the cone checkers' own number reader: every exact type at its exact value --------------------------------

HALF_SYS = {"n": 1, "nonstrict": [[2]], "nonstrict_rhs": [1], "strict": [[-1]], "strict_rhs": [-1]}   # 1/2 <= x < 1


@pytest.mark.parametrize("x, ok", [
    (Fraction(1, 2), True), ("1/2", True), ("0.5", True), (" 0.5 ", True), ("5e-1", True), ("0x1p-1", True),
    (0.5, True), (np.float64(0.5), True), (np.float32(0.5), True), (Decimal("0.5"), True),
    (fmpq(1, 2), True), (sympy.Rational(1, 2), True), (fmpq(1, 3), False), ("0x1.0000000000001p-1", True),
    (np.float32(0.9999999), True), (np.int64(1), False), (fmpz(0), False), (np.array(0.5)[()], True),
    (Decimal("0.4999999999999999999999999"), False), ("0.99999999999999999999", True),
], ids=lambda v: repr(v)[:30])
def test_witness_entries_are_read_at_their_exact_value(x, ok):
    """1/2 <= x < 1: the boundary 1/2 is in, 1 is out, 1/3 is out; a float32 just below 1 is in, a decimal just
    below 1/2 is out -- each read exactly, whatever its type."""
    assert check_feasibility(HALF_SYS, {"feasible": True, "witness": [x]}) is ok


@pytest.mark.parametrize("x, words", [
    (np.True_, "boolean"), (float("nan"), "not a finite number"), (np.float32("inf"), "not a finite number"),
    (Decimal("NaN"), "not a finite number"), (Decimal("1e999999999"), "exponent too large"),
    ("1e99999999", "string .1e99999999. has an exponent too large to read"), ("abc", "string 'abc' is not a number"), ("1/0", "is not a number"),
    ("7" * 200_000, "characters is refused unread"), (object(), "object is not a number"),
    (2 ** (1 << 18), "bits is refused unread"), (Fraction(1, 2 ** (1 << 18)), "bits is refused unread"),
], ids=lambda v: type(v).__name__ if not isinstance(v, str) else None)
def test_a_witness_entry_of_the_wrong_type_is_a_format_error_that_says_why(x, words):
    with pytest.raises(CertificateFormatError, match=words):
        check_feasibility(HALF_SYS, {"feasible": True, "witness": [x]})


def test_linear_system_violated_names_each_violated_row_and_refuses_other_lengths():
    from exactchiral.cones.systems import as_system
    from exactchiral.errors import InputError

    sy = as_system(strict=[[1, 0]], strict_rhs=[0], nonstrict=[[0, 1], [1, 1]], nonstrict_rhs=[0, 1],
                   equal=[[1, -1]], equal_rhs=[0])
    assert sy.violated([1, 1]) == []
    assert sy.violated([0, 0]) == [("strict", 0), ("nonstrict", 1)]
    assert sy.violated([-1, 2]) == [("strict", 0), ("equal", 0)]
    assert sy.violated(["1/2", "1/2"]) == []
    with pytest.raises(InputError, match="point"):
        sy.violated([1, 1, 1])


SYS = {"n": 2, "strict": [[1, 0]], "strict_rhs": [0], "nonstrict": [[0, 1]], "nonstrict_rhs": [0],
       "equal": [[1, -1]], "equal_rhs": [0]}                     # x > 0, y >= 0, x = y


@pytest.mark.parametrize("result, reason", [
    ({"feasible": True, "witness": [1, 1]}, "ok"),
    ({"feasible": True, "witness": [0, 0]}, "witness violates strict row 0"),
    ({"feasible": True, "witness": [-1, -1]}, "witness violates strict row 0"),
    ({"feasible": True, "witness": [1, 2]}, "witness violates equation 0"),
    ({"feasible": True, "witness": [1, 1, 1]}, "witness has length 3, expected 2"),
    ({"feasible": False, "certificate": None}, "infeasible answer without a certificate"),
], ids=["ok", "strict", "both", "equation", "length", "no-certificate"])
def test_check_feasibility_reasons(result, reason):
    assert check_feasibility(SYS, result, explain=True) == (reason == "ok", reason)


def test_check_feasibility_nonstrict_reason():
    q = dict(SYS, equal=None, equal_rhs=None)
    assert check_feasibility(q, {"feasible": True, "witness": [1, -1]}, explain=True) == \
        (False, "witness violates nonstrict row 0")


@pytest.mark.parametrize("result, words", [
    ({"feasible": 1, "witness": [1, 1]}, "^feasible must be True or False"),
    ({"feasible": True, "witness": "ab"}, "^witness must be a sequence"),
    ({"feasible": False, "certificate": SimpleNamespace(y_strict="a", y_nonstrict=[0], y_equal=[0])},
     "^y_strict must be a sequence"),
    ({"feasible": False, "certificate": SimpleNamespace(y_strict=[1], y_nonstrict="a", y_equal=[0])},
     "^y_nonstrict must be a sequence"),
    ({"feasible": False, "certificate": SimpleNamespace(y_strict=[1], y_nonstrict=[0], y_equal="a")},
     "^y_equal must be a sequence"),
], ids=["feasible", "witness", "y_strict", "y_nonstrict", "y_equal"])
def test_check_feasibility_format_errors_name_the_field(result, words):
    with pytest.raises(CertificateFormatError, match=words):
        check_feasibility(SYS, result)
