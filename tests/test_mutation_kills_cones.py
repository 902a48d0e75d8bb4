"""The cone checkers (:mod:`exactchiral.cones.certificates`) and the solvers' certificate paths on what their
users hand them (issue 14, the survivors of the mutation run)."""

from __future__ import annotations

import re
from fractions import Fraction
from types import SimpleNamespace

import numpy as np
import pytest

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
