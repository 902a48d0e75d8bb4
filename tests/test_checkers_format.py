"""Certificates of the wrong type raise the package's certificate-format error at once (issue 14): a bool, NaN,
a non-numeric string, a 10^6-digit number (refused before any arithmetic on it), a ragged list — for every
checker, never a crash (TypeError, KeyError, IndexError ...) and never a hang."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import pytest
from hypothesis import given, settings

from exactchiral import strategies as xst
from exactchiral.chirality import certify
from exactchiral.chirality import domain as dm
from exactchiral.chirality import joint_image as ji
from exactchiral.chirality.reconstruction import Reconstruction, check_signing_certificate
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.cones.certificates import (check_cone_membership, check_dual_membership, check_feasibility,
                                            check_lp, check_remark1)
from exactchiral.errors import CertificateFormatError, InputError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Vector, identity
from exactchiral.parse import certificate_number, certificate_vector

HUGE = 10 ** (10 ** 6)          # built once; every checker must refuse it without arithmetic
BAD_NUMBERS = [True, float("nan"), float("inf"), "abc", "1/0", HUGE, -HUGE, "7" * 200_000, None, [1],
               {"a": 1}]
BAD_VECTORS = ["123", 5, True, {"a": 1}, {1, 2}, [[1, 2], [3]], [1, [2, 3]], [1, float("nan")], [HUGE, 1], None]
CAM = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
Q = Vector([0, 0, 1, 1])


def test_the_error_is_an_input_error():
    assert issubclass(CertificateFormatError, InputError) and issubclass(CertificateFormatError, ValueError)


@pytest.mark.parametrize("x", BAD_NUMBERS, ids=range(len(BAD_NUMBERS)))
def test_certificate_number_refuses(x):
    with pytest.raises(CertificateFormatError):
        certificate_number(x)


@pytest.mark.parametrize("v", BAD_VECTORS, ids=lambda v: type(v).__name__)
def test_certificate_vector_refuses(v):
    with pytest.raises(CertificateFormatError):
        certificate_vector(v)


def test_good_numbers_pass():
    assert certificate_number("3/4") == certificate_number(0.75) and certificate_vector([1, "2/3", 0.5])[1] * 3 == 2


MOTZ = {"n": 1, "strict": [[1]], "nonstrict": [[-1]]}


@pytest.mark.parametrize("bad", BAD_VECTORS[:-1], ids=lambda v: type(v).__name__)
def test_cone_checkers(bad):
    with pytest.raises(CertificateFormatError):
        check_feasibility(MOTZ, {"feasible": False, "certificate": SimpleNamespace(y_strict=bad, y_nonstrict=[1],
                                                                                   y_equal=[])})
    with pytest.raises(CertificateFormatError):
        check_feasibility(MOTZ, {"feasible": True, "witness": bad})
    with pytest.raises(CertificateFormatError):
        check_lp({"c": [1], "A_ub": [[1]], "b_ub": [1]}, SimpleNamespace(status="optimal", x=bad, y_ub=[1],
                                                                          y_eq=[], y_lower=[0], y_upper=[0]))
    with pytest.raises(CertificateFormatError):
        check_cone_membership([[1, 0]], [1, 0], ("in", bad))
    with pytest.raises(CertificateFormatError):
        check_remark1([], [[1, 0]], SimpleNamespace(y=bad, value=1))


def test_cone_checkers_structure():
    with pytest.raises(CertificateFormatError):
        check_feasibility(MOTZ, {"feasible": "no", "certificate": None})
    with pytest.raises(CertificateFormatError):
        check_feasibility({"n": 2, "strict": [[1, 0], [1]]}, {"feasible": True, "witness": [1, 1]})
    with pytest.raises(CertificateFormatError):
        check_dual_membership([[1, 0]], [1, 0], "in")
    with pytest.raises(CertificateFormatError):
        check_remark1([], [[1, 0]], SimpleNamespace(y=[1, 0], value=HUGE))


@settings(max_examples=30, deadline=None)
@given(xst.wrong_type_values(huge_digits=100_000), xst.ragged_lists())
def test_any_wrong_entry_is_a_format_error(x, ragged):
    for call in (lambda: check_feasibility(MOTZ, {"feasible": True, "witness": [x]}),
                 lambda: certify.check_yes(CAM, [Q], [[x, 0, 0, 0]] + [[0] * 4] * 3),
                 lambda: dm.check_membership_witness(Q, CAM, {"s": 1, "d": [x, 0, 0, 0], "eps": 1}),
                 lambda: check_feasibility({"n": 2, "strict": ragged}, {"feasible": True, "witness": [1, 1]}),
                 lambda: certify.check_yes(CAM, [Q], ragged)):
        with pytest.raises(CertificateFormatError):
            call()


@pytest.mark.parametrize("H", [[[True] * 4] * 4, "I", [[1, 0, 0, 0]] * 3, [[1, 0, 0], [0, 1, 0, 0]] * 2,
                               [[float("nan")] * 4] * 4, [[HUGE, 0, 0, 0]] + [[0] * 4] * 3, None],
                         ids=["bools", "string", "3x4", "ragged", "nan", "huge", "none"])
def test_check_yes_format(H):
    with pytest.raises(CertificateFormatError):
        certify.check_yes(CAM, [Q], H)


def test_check_yes_reads_floats_exactly():
    assert certify.check_yes(CAM, [[0.1, 0, 1, 1]], identity(4))


@pytest.mark.parametrize("cert", [None, [1, 2], {"T1": 1, "T2": 2}, {"unsignable": "0101"},
                                  {"unsignable": (0, 0, 0, True)}, {"unsignable": (0, 0, 0)},
                                  {"T1": {"y_strict": [True], "y_nonstrict": [], "y_equal": []},
                                   "T2": {"y_strict": [1], "y_nonstrict": [], "y_equal": []}}, {"flips": []}],
                         ids=range(8))
def test_check_no_format(cert):
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])])
    with pytest.raises(CertificateFormatError):
        certify.check_no(arr, [Vector([0, 0, 1, 1])], cert)


@pytest.mark.parametrize("w", [None, [1, 2], {"s": True, "d": [0, 0, 0, 0], "eps": 1},
                               {"s": 1.0, "d": [0, 0, 0, 0], "eps": 1}, {"s": 1, "d": "0000", "eps": 1},
                               {"s": 1, "d": [0, 0, 0, 0], "eps": "big"}, {"s": 1, "d": [0, 0, 0, 0], "eps": HUGE},
                               {"s": 1, "d": [0, 0, 0, 0]}], ids=range(8))
def test_definition_1_witness_format(w):
    with pytest.raises(CertificateFormatError):
        dm.check_membership_witness(Q, CAM, w)


@pytest.mark.parametrize("c", [None, "out", {"s=+1": "n_1", "s=-1": {"form": "n_1"}},
                               {"s=+1": {"form": 1}, "s=-1": {"form": "n_1"}},
                               {"s=+1": {"gordan": [1, 2]}, "s=-1": {"form": "n_1"}},
                               {"s=+1": {"gordan": {"n_1": True}}, "s=-1": {"form": "n_1"}},
                               {"s=+1": {"other": 1}, "s=-1": {"form": "n_1"}}], ids=range(7))
def test_definition_1_certificate_format(c):
    with pytest.raises(CertificateFormatError):
        dm.check_membership_certificate(Vector([0, 0, -1, 1]), CAM, c)


def test_emptiness_format():
    with pytest.raises(CertificateFormatError):
        dm.check_emptiness_answer(CAM, dm.EmptinessAnswer("yes", witness=Q))
    with pytest.raises(CertificateFormatError):
        dm.check_emptiness_answer(CAM, dm.EmptinessAnswer(True, witness="0011"))
    with pytest.raises(CertificateFormatError):
        dm.check_emptiness_answer(CAM, dm.EmptinessAnswer(False, certificate=[HUGE, 1]))


def test_joint_image_format():
    arr = c4.stereo_pair()
    p = ji.phi(arr, Vector([1, 2, 3, 1]))
    ans = ji.decide_joint_image(arr, p)
    for bad in (replace(ans, inside="yes"), replace(ans, preimage="1231"), replace(ans, lambdas=[True, 1]),
                replace(ans, inside=False, certificate=None), replace(ans, inside=False, certificate={"camera": 0}),
                replace(ans, inside=False, certificate={"camera": "0", "y": [0] * 6})):
        with pytest.raises(CertificateFormatError):
            ji.check_joint_image_answer(arr, p, bad)
    with pytest.raises(CertificateFormatError):
        ji.check_closure_certificate(arr, p, "Y")
    with pytest.raises(CertificateFormatError):
        ji.check_closure_certificate(arr, p, [[1, 2], [3]])
    for w in (None, {"q": [1, 2, 3, 1]}, {"j": 0}, {"j": True, "d": [0] * 4, "mu": 1, "eps": 1, "interior": [0] * 4},
              {"j": 0, "d": [0] * 4, "mu": float("nan"), "eps": 1, "interior": [0] * 4}):
        with pytest.raises(CertificateFormatError):
            ji.check_chiral_closure_witness(arr, p, w)
    x = ji.decide_chiral_joint_image(arr, p)
    for bad in (replace(x, inside=1), replace(x, inside=False, certificate="no"),
                replace(x, inside=False, certificate={"line": {"gordan": "y"}}),
                replace(x, inside=False, certificate={"preimage": "q"})):
        with pytest.raises(CertificateFormatError):
            ji.check_chiral_answer(arr, p, bad)
    for cert in ("no", {"b1": {}}, {"a": {"domain_empty": "y"}, "b1": "x", "b2": "x"}):
        with pytest.raises(CertificateFormatError):
            ji.check_chiral_closure_certificate(arr, p, cert)


def test_signing_and_euclidean_format():
    from exactchiral.chirality.euclidean import EuclideanChiralAnswer, check_euclidean_answer

    rec = Reconstruction(CAM, [Q])
    with pytest.raises(CertificateFormatError):
        check_signing_certificate(rec, (0, 0, 0, "1"))
    for ans in (EuclideanChiralAnswer("yes"), EuclideanChiralAnswer(True, H="I", camera_signs=[1]),
                EuclideanChiralAnswer(True, H=identity(4), camera_signs="+"),
                EuclideanChiralAnswer(True, H=[[True] * 4] * 4, camera_signs=[1])):
        with pytest.raises(CertificateFormatError):
            check_euclidean_answer(rec, ans)


@pytest.mark.parametrize("call, words", [
    (lambda: check_signing_certificate(Reconstruction(CAM, [Q]), "0101"), "four indices"),
    (lambda: check_signing_certificate(Reconstruction(CAM, [Q]), (0, 0, 0)), "four indices"),
    (lambda: check_signing_certificate(Reconstruction(CAM, [Q]), (0, 0, 0, 1.5)), "signing certificate index"),
    (lambda: dm.check_membership_witness(Q, CAM, {"s": 1, "d": "0000", "eps": 1}), "witness d"),
    (lambda: dm.check_membership_witness(Q, CAM, {"s": 1, "d": [0] * 4, "eps": "x"}), "witness eps"),
    (lambda: dm.check_membership_witness(Q, CAM, {"s": True, "d": [0] * 4, "eps": 1}), "witness s"),
    (lambda: dm.check_membership_witness(Q, CAM, {"s": 1}), "missing"),
    (lambda: dm.check_membership_witness(Q, CAM, 5), "witness must be a mapping"),
    (lambda: dm.check_membership_certificate(Q, CAM, {"s=+1": {"gordan": {"n_1": "x"}}}), "gordan"),
    (lambda: dm.check_membership_certificate(Q, CAM, {"s=+1": {"form": 3}}), "form label"),
    (lambda: dm.check_membership_certificate(Q, CAM, {"s=+1": {"x": 3}}), "neither"),
    (lambda: dm.check_emptiness_answer(CAM, dm.EmptinessAnswer("y")), "nonempty"),
    (lambda: dm.check_emptiness_answer(CAM, dm.EmptinessAnswer(True, witness="q")), "witness q"),
    (lambda: dm.check_emptiness_answer(CAM, dm.EmptinessAnswer(False, certificate="y")), "Gordan vector"),
    (lambda: certify.check_yes(CAM, [Q], [[1, 0, 0]] * 4), "H must be 4x4"),
    (lambda: certify.check_yes(CAM, [[0, 0, 1]], identity(4)), "point 1"),
    (lambda: certify.check_yes([[[1, 0, 0]] * 3], [Q], identity(4)), "camera 1"),
    (lambda: certify.check_no(CAM, [Q], [1]), "mapping"),
    (lambda: certify.check_no(CAM, [Q], {"x": 1}), "'unsignable', or"),
    (lambda: certify.check_no(CAM, [Q], {"unsignable": (0, 0, 0)}), "4 indices"),
    (lambda: certify.check_no(CAM, [Q], {"T1": 1, "T2": 1}), "Motzkin certificate"),
    (lambda: certify.check_no(CAM, [Q], {"T1": {"y_strict": []}, "T2": 1}), "no 'y_nonstrict'"),
])
def test_format_errors_name_the_field(call, words):
    with pytest.raises(CertificateFormatError, match=words):
        call()


def test_long_number_strings_are_read_up_to_the_documented_limits():
    """Python's int() refuses strings of more than 4300 digits; the checkers' limits (MAX_BITS, _MAX_CHARS) admit
    far longer ones, so they are read in pieces: an LP certificate whose optimum is written with 8000 digits (as
    an integer, a ratio, a decimal, with an exponent) is checked exactly, a wrong one by one unit in the last
    digit rejected, malformed long strings and numbers past the bit limit refused with their reason."""
    import sys

    from exactchiral.cones.certificates import MAX_BITS
    from exactchiral.errors import CertificateFormatError
    digits = "1234567890" * 800
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        big = int(digits)
    finally:
        sys.set_int_max_str_digits(old)
    # max x s.t. x <= big: optimum big, dual y = 1
    q = {"c": [1], "A_ub": [[1]], "b_ub": [digits]}
    for x in (digits, f"{digits}/1", f"{digits}.000", f"{digits[:-1]}.{digits[-1]}e1", f"+{digits}"):
        assert check_lp(q, SimpleNamespace(status="optimal", x=[x], y_ub=[1], y_eq=[], objective=x))
    assert big % 10 == 0
    off = digits[:-1] + "1"                                     # big + 1: one unit past the bound
    assert not check_lp(q, SimpleNamespace(status="optimal", x=[off], y_ub=[1], y_eq=[], objective=off))
    assert not check_lp({"c": [1], "A_ub": [[1]], "b_ub": [f"-{digits}/7"]},
                        SimpleNamespace(status="optimal", x=[digits], y_ub=[1], y_eq=[], objective=digits))
    assert check_lp({"c": [-1], "A_ub": [[-1]], "b_ub": [f"0.{digits}"]},
                    SimpleNamespace(status="optimal", x=[f"-0.{digits}"], y_ub=[1], y_eq=[],
                                    objective=f"0.{digits}"))
    for bad in (digits + "x", digits + "/-3", digits + "..1", "1_" + digits, digits + "/", "/" + digits):
        with pytest.raises(CertificateFormatError, match="is not a number"):
            check_lp(q, SimpleNamespace(status="optimal", x=[bad], y_ub=[1], y_eq=[], objective=digits))
    huge = "9" * (MAX_BITS // 3 + 10)                           # more than MAX_BITS bits, fewer characters
    with pytest.raises(CertificateFormatError, match="bits"):
        check_lp(q, SimpleNamespace(status="optimal", x=[huge], y_ub=[1], y_eq=[], objective=digits))
