"""The cheiral-solver checker (:mod:`exactchiral.chirality.certify`) on what its users hand it (issue 14, the
survivors of the mutation run): certificates in numpy, flint and sympy number types are read at their exact
value (never through a float, never truncated), the refusal limit of :data:`certify.MAX_BITS` is exact, a wrong
type is a format error naming the field, and a "no" certificate is only accepted where it proves something (a
point on a principal plane, an unsignable instance with T_1 / T_2 multipliers: rejected)."""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction
from types import SimpleNamespace

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpz

from exactchiral.chirality import certify
from exactchiral.chirality.reconstruction import Reconstruction, sign_reconstruction
from exactchiral.errors import CertificateFormatError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import identity

from test_checkers_chirality import no_instance

CAM = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
Q = [0, 0, 1, 1]
K = 2 ** 53 + 1   # an integer a float cannot hold


def _with_T1(cert, y_strict):
    T1 = SimpleNamespace(y_strict=y_strict, y_nonstrict=list(cert["T1"].y_nonstrict), y_equal=[])
    return dict(cert, T1=T1)


def test_the_no_instance_certificate_is_the_one_these_tests_scale():
    rec, ans = no_instance()
    assert [int(v) for v in ans.certificate["T1"].y_strict] == [1, 2, 1]
    assert certify.check_no(rec.cameras, rec.points, ans.certificate)


@pytest.mark.parametrize("y", [
    [fmpq(1, 3), fmpq(2, 3), fmpq(1, 3)],
    [sympy.Rational(1, 3), sympy.Rational(2, 3), sympy.Rational(1, 3)],
    [fmpz(K), 2 * K, fmpz(K)],
    [np.int64(K), 2 * K, np.int64(K)],
    [np.float32(0.5), 1, np.float32(0.5)],
    [np.float64(0.25), "1/2", Fraction(1, 4)],
], ids=["fmpq", "sympy", "fmpz", "numpy-int", "numpy-float32", "mixed"])
def test_multipliers_of_every_number_type_are_read_exactly(y):
    """A positive multiple of the solver's multipliers proves the same thing, in whatever type the user holds it;
    read through a float or truncated, these entries would no longer sum the centres to zero."""
    rec, ans = no_instance()
    assert certify.check_no(rec.cameras, rec.points, _with_T1(ans.certificate, y))


@pytest.mark.parametrize("y", [
    [fmpq(1, 3), fmpq(2, 3), fmpq(1, 2)],
    [np.int64(K), 2 * K - 1, np.int64(K)],
    [sympy.Rational(1, 3), sympy.Rational(3, 2), sympy.Rational(1, 3)],
], ids=["fmpq", "numpy-int", "sympy"])
def test_multipliers_one_step_off_are_rejected_in_every_type(y):
    rec, ans = no_instance()
    assert not certify.check_no(rec.cameras, rec.points, _with_T1(ans.certificate, y))


def test_the_refusal_limit_is_exact():
    """A number of exactly MAX_BITS bits is read; one bit more is refused unread (the documented limit)."""
    edge = 2 ** (certify.MAX_BITS - 1)           # bit_length == MAX_BITS
    assert edge.bit_length() == certify.MAX_BITS
    H = [[edge, 0, 0, 0], [0, edge, 0, 0], [0, 0, edge, 0], [0, 0, 0, edge]]
    assert certify.check_yes(CAM, [Q], H)
    with pytest.raises(CertificateFormatError, match="bits"):
        certify.check_yes(CAM, [Q], [[2 * edge, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    with pytest.raises(CertificateFormatError, match="bits"):
        certify.check_yes(CAM, [Q], [[fmpq(1, 2 * edge), 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


@pytest.mark.parametrize("entry, words", [
    (True, "boolean"), (np.bool_(True), "boolean"), (float("nan"), "finite"), (np.float32("inf"), "finite"),
    (Decimal("0.5"), "Decimal is not a number"), (object(), "object is not a number"),
], ids=["bool", "numpy-bool", "nan", "numpy-inf", "decimal", "object"])
def test_a_wrong_number_type_in_H_is_a_format_error_that_says_why(entry, words):
    """Never a truncation (a Decimal has __int__), never a float reading of a non-number."""
    H = [[entry, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    with pytest.raises(CertificateFormatError, match=words):
        certify.check_yes(CAM, [Q], H)


@pytest.mark.parametrize("call, words", [
    (lambda: certify.check_yes(CAM, [Q, [0, 0, [1], 1]], identity(4)), "point 2 is nested"),
    (lambda: certify.check_yes(CAM, [Q, 7], identity(4)), "point 2 must be a sequence"),
    (lambda: certify.check_no(CAM, [Q], {"T1": 1, "T2": 1}), "got int"),
    (lambda: certify.check_no(CAM, [Q], [1]), "mapping, got list"),
    (lambda: certify.check_no(CAM, [Q], {"unsignable": 5}), "unsignable must be a sequence"),
    (lambda: certify.check_no(CAM, [Q], {"unsignable": (0, 0, 0, 0.0)}), "unsignable must list integer"),
    (lambda: certify.check_no(CAM, [Q], {"flips": 3, "T1": {}, "T2": {}}), "flips must be a sequence"),
])
def test_format_errors_name_the_field(call, words):
    with pytest.raises(CertificateFormatError, match=words):
        call()


@pytest.mark.parametrize("field", ["y_strict", "y_nonstrict", "y_equal"])
def test_a_motzkin_field_of_the_wrong_shape_is_named(field):
    rec, ans = no_instance()
    T1 = {"y_strict": [1, 2, 1], "y_nonstrict": [0], "y_equal": []}
    T1[field] = 3
    with pytest.raises(CertificateFormatError, match=f"{field} must be a sequence"):
        certify.check_no(rec.cameras, rec.points, dict(ans.certificate, T1=T1))


def test_an_unsignable_certificate_on_a_point_of_a_principal_plane_is_rejected():
    """Point 2 lies on the principal plane of camera 2 (depth 0): the instance is not a projective
    reconstruction, so no sign-product certificate proves anything about it — even one whose products would
    differ if that zero were read as a sign."""
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    pts = [[0, 0, 3, 1], [0, 0, 2, 1]]       # in front of both cameras; on camera 2's principal plane
    assert certify.check_no(arr, [[0, 0, 3, 1], [0, 0, 1, 1]], {"unsignable": (0, 1, 0, 1)})   # a right one
    assert not certify.check_no(arr, pts, {"unsignable": (0, 1, 0, 1)})
    assert not certify.check_no(arr, pts, {"unsignable": (1, 0, 1, 0)})


def test_multipliers_for_an_unsignable_instance_prove_nothing():
    """T_1 / T_2 are systems of the signed reconstruction; on an instance that cannot be signed there is none,
    so a certificate of that form is rejected (the right certificate there is 'unsignable')."""
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    pts = [[0, 0, 1, 1], [0, 0, 3, 1]]
    assert not sign_reconstruction(Reconstruction(arr, pts)).signable
    T = {"y_strict": [1, 1], "y_nonstrict": [0, 0], "y_equal": []}
    assert not certify.check_no(arr, pts, {"flips": [], "T1": T, "T2": T})


def test_multipliers_of_another_length_are_another_instance():
    """Trailing zeros make a vector of another instance: rejected, for either block."""
    rec, ans = no_instance()
    cert = ans.certificate
    T1 = cert["T1"]
    longer_B = SimpleNamespace(y_strict=list(T1.y_strict), y_nonstrict=list(T1.y_nonstrict) + [0], y_equal=[])
    longer_S = SimpleNamespace(y_strict=list(T1.y_strict) + [0], y_nonstrict=list(T1.y_nonstrict), y_equal=[])
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=longer_B))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=longer_S))
