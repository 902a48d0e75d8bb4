"""check_chiral_closure_certificate and check_chiral_answer: wrong blocks rejected, malformed ones named
(issue 14).  The instance: the collinear pair of seed 000's discussion (ours: c4.collinear_e_outside) at
p = (e_12, E-point of camera 2), outside the closure of X_A with a 'not_in_E' block for camera 0 and a
'centre_not_in_D' block for camera 1."""

from __future__ import annotations

import copy

import pytest

from exactchiral.chirality import joint_image as ji
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.errors import CertificateFormatError


def _instance():
    arr = c4.collinear_e_outside()
    p = ji.E_point(arr, 1, [1, 2, 3])
    cl = ji.decide_chiral_closure(arr, p)
    assert not cl.inside and "not_in_E" in cl.certificate["b0"] and "centre_not_in_D" in cl.certificate["b1"]
    assert ji.check_chiral_closure_certificate(arr, p, cl.certificate)
    return arr, p, cl.certificate


def _with(cert, path, value):
    out = copy.deepcopy(cert)
    d = out
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value
    return out


def test_wrong_blocks_are_rejected():
    arr, p, cert = _instance()
    other = ji.decide_chiral_closure(arr, ji.point_of_epipoles(arr)).certificate
    assert not ji.check_chiral_closure_certificate(arr, p, dict(cert, a=other["a"]))        # route (a) of another p
    assert not ji.check_chiral_closure_certificate(arr, p, _with(cert, ("b0", "not_in_E", "camera"), 0))  # i == j
    assert not ji.check_chiral_closure_certificate(arr, p, _with(cert, ("b0", "not_in_E", "camera"), 2))  # no camera
    assert not ji.check_chiral_closure_certificate(arr, p, _with(cert, ("b0", "not_in_E", "camera"), -1))
    # a right block for camera 0, then a wrong one for camera 1: still read, still rejected
    bad_b1 = {"centre_not_in_D": {"s=+1": {"form": "n_inf", "value": 1}, "s=-1": {"form": "n_inf", "value": 1}}}
    assert not ji.check_chiral_closure_certificate(arr, p, dict(cert, b1=bad_b1))
    assert not ji.check_chiral_closure_certificate(arr, p, {k: v for k, v in cert.items() if k != "b1"})


@pytest.mark.parametrize("path, value, words", [
    (("b0",), 5, "b0 must be a mapping"),
    (("b0", "not_in_E"), 5, "not_in_E must be a mapping"),
    (("b0", "not_in_E", "camera"), "x", "not_in_E camera"),
    (("b0",), {"other": 1}, "b0 has one of not_in_E, centre_not_in_D, tangent_cone_infeasible"),
    (("b1",), {"tangent_cone_infeasible": 5}, "tangent_cone_infeasible must be a mapping"),
])
def test_malformed_blocks_are_named(path, value, words):
    arr, p, cert = _instance()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_closure_certificate(arr, p, _with(cert, path, value))


def test_a_closure_certificate_without_its_parts_is_named():
    arr, p, cert = _instance()
    with pytest.raises(CertificateFormatError, match="a closure certificate has 'domain_empty', or 'a' and"):
        ji.check_chiral_closure_certificate(arr, p, {"b0": cert["b0"]})
    with pytest.raises(CertificateFormatError, match="a closure certificate must be a mapping"):
        ji.check_chiral_closure_certificate(arr, p, [cert])


@pytest.mark.parametrize("certificate, words", [
    (5, "an X_A certificate must be a mapping, got int"),
    ({}, "an X_A certificate has one of not_in_J, domain_empty, preimage, line"),
    ({"preimage": "abc"}, "preimage"),
])
def test_malformed_chiral_answers_are_named(certificate, words):
    arr, p, cert = _instance()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_answer(arr, p, ji.ChiralAnswer(False, certificate=certificate))
