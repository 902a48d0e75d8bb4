"""Checkers say why (issue 14): every refusal of cones/certificates.py's checkers carries its reason
(``explain=True``) and every format error names the field at fault; certify reads every number kind it documents
and refuses the rest; the Motzkin certificates of cones.feasible are primitive integer vectors."""

from __future__ import annotations

from fractions import Fraction
from math import gcd

import numpy as np
import pytest
import sympy as sp
from flint import fmpq

from exactchiral.chirality import certify
from exactchiral.cones import feasible
from exactchiral.cones.certificates import check_cone_membership, check_feasibility, check_lp
from exactchiral.errors import CertificateFormatError

# x > 0 and x >= 1: feasible
Q = dict(n=1, strict=[[1]], strict_rhs=[0], nonstrict=[[1]], nonstrict_rhs=[1])


def _no(yS, yB, yC=()):
    return {"feasible": False, "certificate": {"y_strict": list(yS), "y_nonstrict": list(yB), "y_equal": list(yC)}}


@pytest.mark.parametrize("cert, reason", [
    (_no([-1], [1]), "an inequality multiplier is negative"),       # combines to 0 with sigma = 1: only the sign
    (_no([1], [-1]), "an inequality multiplier is negative"),
    (_no([1], [1]), "the multipliers do not combine the rows into 0"),
    (_no([0], [0]), "neither sigma > 0 nor \\(sigma >= 0 and y_strict != 0\\)"),
    (_no([0], [0, 0]), "y_nonstrict has length 2, expected 1"),    # a certificate of another instance
    (_no([0, 0], [0]), "y_strict has length 2, expected 1"),
    ({"feasible": True, "witness": [0]}, "witness violates strict row 0"),
    ({"feasible": True, "witness": [Fraction(1, 2)]}, "witness violates nonstrict row 0"),
    ({"feasible": False}, "infeasible answer without a certificate"),
])
def test_check_feasibility_gives_the_reason(cert, reason):
    ok, why = check_feasibility(Q, cert, explain=True)
    assert not ok and __import__("re").fullmatch(reason, why), why
    assert check_feasibility(Q, {"feasible": True, "witness": [1]}, explain=True) == (True, "ok")


def test_a_witness_of_an_equation_is_checked_with_its_reason():
    q = dict(n=2, equal=[[1, 1]], equal_rhs=[1])
    assert check_feasibility(q, {"feasible": True, "witness": [Fraction(1, 3), Fraction(2, 3)]})
    assert check_feasibility(q, {"feasible": True, "witness": [1, 1]}, explain=True) == (
        False, "witness violates equation 0")


@pytest.mark.parametrize("question, words", [
    (dict(strict=[[1, 2], [1]], strict_rhs=[0, 0]), "strict is ragged"),
    (dict(n=2, nonstrict=[[1, 2, 3]], nonstrict_rhs=[0]), "nonstrict row 0 has 3 entries, expected 2"),
    (dict(strict_rhs=[]), "cannot tell the number of variables"),
    (dict(n=True, strict=[[1]], strict_rhs=[0]), "n must be an integer index, got True"),
    (dict(n=1.0, strict=[[1]], strict_rhs=[0]), "n must be an integer index, got 1.0"),
    (dict(n=np.float64(1), strict=[[1]], strict_rhs=[0]), "n must be an integer index, got"),
    (dict(equal="x", equal_rhs=[0]), "equal must be a sequence, got str"),
])
def test_feasibility_questions_of_the_wrong_shape_name_the_field(question, words):
    with pytest.raises(CertificateFormatError, match=words):
        check_feasibility(question, {"feasible": True, "witness": [0]})


def test_numpy_integer_indices_are_indices():
    assert check_feasibility(dict(n=np.int64(1), strict=[[1]], strict_rhs=[0]), {"feasible": True, "witness": [1]})


def test_check_lp_names_the_bound_a_point_breaks():
    q = dict(c=[1], A_ub=[[1]], b_ub=[5], bounds=[(0, 3)])
    ok, why = check_lp(q, {"status": "unbounded", "x": [4], "ray": [1]}, explain=True)
    assert not ok and why == "x_0 is above its upper bound"
    ok, why = check_lp(q, {"status": "unbounded", "x": [-1], "ray": [1]}, explain=True)
    assert not ok and why == "x_0 is below its lower bound"


def test_an_lp_question_without_right_hand_sides_means_zeros():
    """A_ub without b_ub (and A_eq without b_eq) reads b = 0; no rows, no right-hand side needed."""
    r = {"status": "optimal", "x": [0], "value": 0, "y_ub": [1], "y_eq": [], "y_lower": [0], "y_upper": [0]}
    assert check_lp(dict(c=[1], A_ub=[[1]]), r)
    assert check_lp(dict(c=[1], A_ub=[[1]], b_ub=[0]), r)
    assert check_lp(dict(c=[1], A_ub=[], A_eq=[], bounds=[(0, 0)]),
                    {"status": "optimal", "x": [0], "value": 0, "y_ub": [], "y_eq": [], "y_lower": [0],
                     "y_upper": [1]})


def test_generators_of_the_wrong_shape_are_named():
    with pytest.raises(CertificateFormatError, match="generators is ragged"):
        check_cone_membership([[1, 0], [1]], [1, 0], ("in", [1, 0]))
    with pytest.raises(CertificateFormatError, match="generators must be a sequence, got str"):
        check_cone_membership("gens", [1, 0], ("in", [1]))


@pytest.mark.parametrize("bad, words", [
    (sp.Float(0.5), "is not a number"),                 # would truncate to 0 if read through __int__
    (fmpq(1, 2), "y_strict must be a sequence, got fmpq"),
    (np.array(3), "y_strict must be a sequence, got a 0-dimensional array"),
    (object(), "y_strict must be a sequence, got object"),
])
def test_a_certificate_of_the_wrong_type_is_refused_by_name(bad, words):
    cert = {"feasible": False, "certificate": {"y_strict": bad if words.startswith("y_strict") else [bad],
                                               "y_nonstrict": [0], "y_equal": []}}
    with pytest.raises(CertificateFormatError, match=words):
        check_feasibility(Q, cert)


def test_numpy_vectors_and_scalars_read_as_their_values():
    good = {"feasible": True, "witness": np.array([2])}
    assert check_feasibility(Q, good)
    assert check_feasibility(Q, {"feasible": True, "witness": [np.float64(1.5)]})
    assert check_feasibility(Q, {"feasible": True, "witness": [np.int32(1)]})
    assert not check_feasibility(Q, {"feasible": True, "witness": np.array([0.5])})


# --- certify: the number reader --------------------------------------------------------------------------------

I34 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
H = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def test_certify_reads_every_documented_number_kind():
    for one in (1, Fraction(1), 1.0, "1", "1/1", "1e0", "10E-1", fmpq(1), sp.Integer(1), sp.Rational(2, 2),
                np.int64(1), np.float64(1.0), np.str_("1")):
        h = [row[:] for row in H]
        h[0][0] = one
        assert certify.check_yes([I34], [[0, 0, 1, 1]], h), repr(one)
    half = [row[:] for row in H]
    half[3][3] = np.float64(0.5)
    assert certify.check_yes([I34], [[0, 0, 1, 1]], half)


@pytest.mark.parametrize("bad, words", [
    (np.complex128(1), "is not a number"),
    ("1e100000", "is not a rational number"),           # an exponent that would build a 100,000-digit integer
    ("1E100000", "is not a rational number"),
    ("1e10001", "is not a rational number"),          # 10^10001 has ~33,000 bits, within the bit limit: refused
    ("1E20000", "is not a rational number"),          # for its exponent alone (beyond 10,000)
    ("-2.5e-10001", "is not a rational number"),
    ("0x10", "is not a rational number"),
    (" " * (certify.MAX_BITS // 3) + "1", "a string of 87382 characters is refused unread"),
])
def test_certify_refuses_numbers_it_does_not_read(bad, words):
    h = [row[:] for row in H]
    h[0][0] = bad
    with pytest.raises(CertificateFormatError, match=words):
        certify.check_yes([I34], [[0, 0, 1, 1]], h)


def test_a_decimal_exponent_of_10000_is_read():
    h = [row[:] for row in H]
    h[3][3] = "1e10000"
    assert certify.check_yes([I34], [[0, 0, 1, 1]], h)
    h[3][3] = "1E-10000"
    assert certify.check_yes([I34], [[0, 0, 1, 1]], h)


def test_a_string_at_the_length_limit_is_read():
    h = [row[:] for row in H]
    h[0][0] = " " * (certify.MAX_BITS // 3 - 1) + "1"          # the limit counts the characters as given
    assert certify.check_yes([I34], [[0, 0, 1, 1]], h)
    h[0][0] = "1" + " " * (certify.MAX_BITS // 4)
    assert certify.check_yes([I34], [[0, 0, 1, 1]], h)


def test_a_point_sent_to_infinity_on_a_principal_plane_is_not_in_front():
    """H q = (1, 0, 0, 0): at infinity and with zero depth (n_A^T (H q) = 0) at once; not in front."""
    assert not certify.check_yes([I34], [[1, 0, 0, 0]], H)
    assert not certify.check_yes([I34], [[0, 0, 1, 1], [1, 0, 0, 0]], H)
    # depth 0 (on the principal plane z = 0) with a negative last coordinate: sign 0 times sign -1 is no +1
    assert not certify.check_yes([I34], [[1, 0, 0, -1]], H)
    assert certify.check_yes([I34], [[0, 0, -1, -1]], H)               # the same point as (0, 0, 1, 1)
    assert certify.check_yes([I34], [[0, 0, 1, 1]], H)


# --- cones.feasible: primitive Motzkin certificates ------------------------------------------------------------

@pytest.mark.parametrize("system", [
    dict(strict=[[1, 0], [-1, 0]], strict_rhs=[0, 0]),
    dict(nonstrict=[[2, 0], [-2, 0]], nonstrict_rhs=[1, 1]),
    dict(strict=[[3, 1]], strict_rhs=[1], nonstrict=[[-3, -1]], nonstrict_rhs=[Fraction(1, 2)]),
    dict(strict=[[1, 1]], strict_rhs=[0], equal=[[2, 2]], equal_rhs=[-4]),
])
def test_motzkin_certificates_are_primitive_integers(system):
    r = feasible(**system)
    assert not r.feasible and check_feasibility(dict(n=2, **system), r)
    ys = [v for part in (r.certificate.y_strict, r.certificate.y_nonstrict, r.certificate.y_equal) for v in part]
    assert all(fmpq(v).q == 1 for v in ys), ys
    g = 0
    for v in ys:
        g = gcd(g, int(fmpq(v).p))
    assert g == 1, ys


def test_signed_hexadecimal_strings_are_read():
    for s, v in (("-0x1p1", -2), ("+0x1p1", 2), ("0x1.8p0", Fraction(3, 2)), ("-0x1p-1", Fraction(-1, 2))):
        q = dict(n=1, equal=[[1]], equal_rhs=[v])
        assert check_feasibility(q, {"feasible": True, "witness": [s]}), s
        assert not check_feasibility(q, {"feasible": True, "witness": [str(-v) if v else "1"]}), s


def test_the_certificate_bit_limit_is_exact():
    from exactchiral.cones.certificates import MAX_BITS

    at = 2 ** (MAX_BITS - 1)                       # MAX_BITS bits: read
    assert check_feasibility(Q, {"feasible": True, "witness": [at]})
    assert check_feasibility(Q, {"feasible": True, "witness": [Fraction(at, 3)]})
    for beyond in (2 ** MAX_BITS, Fraction(1, 2 ** MAX_BITS), -(2 ** MAX_BITS)):
        with pytest.raises(CertificateFormatError, match=f"a number of more than {MAX_BITS} bits is refused"):
            check_feasibility(Q, {"feasible": True, "witness": [beyond]})
