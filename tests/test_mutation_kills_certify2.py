"""The cheiral-solver checker (:mod:`exactchiral.chirality.certify`), second round of mutation survivors (issue
14): format errors name the field and the shape expected, matrices arrive in numpy and flint types, a camera of
rank 2 makes every answer a rejection, an instance with a camera at infinity (det G = 0) is checked with its
Cramer centre, and the Motzkin totals are exact (a multiplier off by 2^-1200 is rejected, never rounded away)."""

from __future__ import annotations

from collections import namedtuple
from fractions import Fraction
from types import SimpleNamespace

import numpy as np
import pytest
from flint import fmpq, fmpq_mat

from exactchiral.chirality import certify
from exactchiral.errors import CertificateFormatError

from test_checkers_chirality import no_instance

I3 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
I4 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
Q = [0, 0, 1, 1]          # depth 1 in [I | 0]: (I3, Q, H = I4) is a "yes"


@pytest.mark.parametrize("H, words", [
    ([[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "H is ragged"),
    ([], "H must be 4x4"),
    ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "H must be 4x4"),
    ([[1, 0, 0, 0], 5, [0, 0, 1, 0], [0, 0, 0, 1]], "H row 1 must be a sequence, got int"),
    ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, [1], 0], [0, 0, 0, 1]], "H row 2 is nested"),
    (5, "H must be a sequence, got int"),
    (complex(1, 2), "H must be a sequence, got complex"),
    ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, SimpleNamespace(p=1), 0], [0, 0, 0, 1]], "is not a number"),
], ids=["ragged", "empty", "3x3", "row-int", "row-nested", "int", "complex", "p-without-q"])
def test_a_malformed_H_is_a_format_error_naming_the_field_and_shape(H, words):
    """A malformed H (ragged, empty, wrong shape, a row or the whole not a sequence, an entry that only looks like a
    rational) is one CertificateFormatError whose message names H (its row) and what was expected."""
    with pytest.raises(CertificateFormatError) as e:
        certify.check_yes([I3], [Q], H)
    assert words in str(e.value)


def test_a_camera_of_the_wrong_shape_names_the_camera_and_3x4():
    """A 3x3 camera: the message says which camera and that it must be 3x4 (not 4x4)."""
    with pytest.raises(CertificateFormatError, match=r"camera 2 must be 3x4"):
        certify.check_yes([I3, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]], [Q], I4)


@pytest.mark.parametrize("points", [[fmpq(1, 2)], [Fraction(1, 2)]], ids=["fmpq", "Fraction"])
def test_a_rational_where_a_point_is_expected_is_a_format_error(points):
    """A number in place of a point (an fmpq has .p and .q: a rational, never a sequence) names the point."""
    with pytest.raises(CertificateFormatError, match=r"point 1 must be a sequence"):
        certify.check_yes([I3], points, I4)


@pytest.mark.parametrize("H", [np.eye(4, dtype=np.int64), np.eye(4), fmpq_mat(4, 4, [int(i == j) for i in range(4)
                                                                                  for j in range(4)])],
                         ids=["numpy-int", "numpy-float", "fmpq_mat"])
def test_H_as_a_numpy_or_flint_matrix_is_read_row_by_row(H):
    """H handed over as a numpy array or a flint fmpq_mat is read through tolist() (its rows), and the yes-answer
    is accepted as with nested lists; a non-chiral H in the same type is rejected."""
    assert certify.check_yes([I3], [Q], H)
    assert certify.check_yes([np.array(I3)], np.array([Q]), H)
    flip = np.diag([1, 1, 1, -1])      # H q has q_4 < 0: depth -1
    assert not certify.check_yes([I3], [Q], flip if isinstance(H, np.ndarray) else fmpq_mat(flip.tolist()))


def test_a_sequence_with_a_field_named_p_is_still_a_sequence():
    """Only an object with both .p and .q is taken for a rational: a point as a namedtuple with a field p is read."""
    P = namedtuple("P", "p x y w")
    assert certify.check_yes([I3], [P(0, 0, 1, 1)], I4)


def test_a_rank_2_camera_makes_the_signing_answers_rejections():
    """Camera 1 of rank 2 (Cramer centre 0): no projective reconstruction, so an otherwise correct "unsignable"
    certificate and a signing are both rejected (with camera 1 of rank 3 the same certificate is accepted)."""
    rank2 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 0]]            # w = q_2
    pts = [[0, 1, 1, 1], [0, 1, -1, 1]]                           # w in camera 2 ([I | 0]): q_3 = 1, -1
    assert not certify.check_unsignable([rank2, I3], pts, (0, 1, 0, 1))
    assert not certify.check_no([rank2, I3], pts, {"unsignable": (0, 1, 0, 1)})
    assert not certify.check_signed([rank2], [[0, 1, 1, 1]], [[0, 1, 1, 1]])
    rank3 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 1]]            # w = q_2 + q_4
    assert certify.check_unsignable([rank3, I3], pts, (0, 1, 0, 1))
    assert certify.check_signed([rank3], [[0, 1, 1, 1]], [[0, 1, 1, 1]])


#: no_instance() carried by H^{-1} = [c_1 | e_2 | e_3 | e_4] (c_1 camera 1's Cramer centre): camera 1 is then at
#: infinity (det G_1 = 0); the answer ("no", with these T_1 / T_2 multipliers) does not change under H
INF_CAMS = [[[0, 4, -2, -14], [0, -2, -3, -8], [0, 4, -2, -16]],
            [[-432, -3, 1, 43], [336, 4, -3, -47], [528, 2, 1, -35]],
            [[-2016, -3, -3, 128], [-1152, 0, -4, 48], [-2400, -4, -3, 138]]]
INF_PTS = [[Fraction(769407, 32), 671724, -2308223, Fraction(772797, 2)]]


def _motzkin(y_strict, y_nonstrict=(0,)):
    return SimpleNamespace(y_strict=list(y_strict), y_nonstrict=list(y_nonstrict), y_equal=[])


def test_a_no_certificate_with_a_camera_at_infinity_uses_its_cramer_centre():
    """det G_1 = 0: the strict row of camera 1 is its Cramer centre c_1 itself (no division by c_14 = 0); the
    solver's certificate is accepted, a wrong multiplier rejected."""
    cams = [c[:] for c in INF_CAMS]
    assert certify._det([r[:3] for r in certify._mat(cams[0])]) == 0
    cert = {"flips": [], "T1": _motzkin([155, 496, 20]), "T2": _motzkin([155, 496, 20])}
    assert certify.check_no(cams, INF_PTS, cert)
    assert not certify.check_no(cams, INF_PTS, dict(cert, T1=_motzkin([155, 496, 21])))


def test_motzkin_totals_are_exact_not_rounded():
    """A strict multiplier off by 2^-1200 leaves a total of about 2^-1200 (below every double): exact arithmetic
    rejects it; a float total would round it to 0 and accept."""
    rec, ans = no_instance()
    cert = ans.certificate
    assert certify.check_no(rec.cameras, rec.points, cert)
    ys = [Fraction(int(v.p), int(v.q)) for v in cert["T1"].y_strict]
    yb = [Fraction(int(v.p), int(v.q)) for v in cert["T1"].y_nonstrict]
    ys[0] += Fraction(1, 2 ** 1200)
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=_motzkin(ys, yb)))
