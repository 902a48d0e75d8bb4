"""The chirality checkers of :mod:`exactchiral.chirality.joint_image` and :mod:`~exactchiral.chirality.euclidean`
on what their users hand them (issue 14, the survivors of the mutation run): certificates as plain lists or
numpy arrays are read like the package's own matrices, wrong types are format errors that name the field, a
preimage-line certificate is accepted only for a point whose preimage is a line, and a Gordan vector in
another positive scale (fractions, zero entries for the other forms) proves the same."""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from exactchiral.chirality import joint_image as ji
from exactchiral.chirality.euclidean import check_euclidean_answer
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.errors import CertificateFormatError, ShapeError
from exactchiral.numbers import Matrix, Vector

from test_checkers_chirality import euclidean_rec


# --- check_euclidean_answer ------------------------------------------------------------------------------------

def test_euclidean_H_as_a_list_or_a_numpy_array_is_read_like_a_matrix():
    rec, ans = euclidean_rec()
    rows = [[x for x in r] for r in ans.H.rows()]
    assert check_euclidean_answer(rec, replace(ans, H=rows))
    assert check_euclidean_answer(rec, replace(ans, H=np.array(rows, dtype=object)))
    assert not check_euclidean_answer(rec, replace(ans, H=rows[:3]))            # 3 x 4: another instance
    assert not check_euclidean_answer(rec, replace(ans, H=[r[:3] for r in rows]))


@pytest.mark.parametrize("change, words", [
    (dict(possible="yes"), "possible must be True or False, got 'yes'"),
    (dict(H="I"), "H must be a 4x4 matrix, got str"),
    (dict(H={"a": 1}), "H must be a 4x4 matrix, got dict"),
    (dict(H=None), "H must be a 4x4 matrix, got NoneType"),
    (dict(H=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, "x", 0], [0, 0, 0, 1]]), "H row 2"),
    (dict(camera_signs="+"), "camera_signs must be a list of the integers 1 and -1"),
], ids=["possible", "str", "dict", "None", "row", "signs"])
def test_euclidean_format_errors_name_the_field(change, words):
    rec, ans = euclidean_rec()
    with pytest.raises(CertificateFormatError, match=words):
        check_euclidean_answer(rec, replace(ans, **change))


# --- check_closure_certificate -----------------------------------------------------------------------------------

def _closure():
    arr = c4.lemma_1_counterexample()
    p = [Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([1, 1, 1])]
    return arr, p, ji.decide_joint_image_closure(arr, p).certificate


def test_a_closure_certificate_as_lists_or_numpy_is_read_like_a_matrix():
    arr, p, Y = _closure()
    rows = [list(r) for r in Y.rows()]
    assert ji.check_closure_certificate(arr, p, rows)
    assert ji.check_closure_certificate(arr, p, tuple(tuple(r) for r in rows))
    assert ji.check_closure_certificate(arr, p, np.array(rows, dtype=object))
    assert not ji.check_closure_certificate(arr, p, rows[:-1])


@pytest.mark.parametrize("Y, words", [
    ("Y", "Y must be a matrix \\(a list of rows\\), got str"),
    (5, "Y must be a matrix \\(a list of rows\\), got int"),
    ({"r": 1}, "Y must be a matrix \\(a list of rows\\), got dict"),
    ([[1, 2], [1, "x"]], "Y row 1"),
    ([[1, 2], [1]], "Y is ragged"),
], ids=["str", "int", "dict", "entry", "ragged"])
def test_closure_format_errors_name_the_field(Y, words):
    arr, p, _ = _closure()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_closure_certificate(arr, p, Y)


# --- the preimage-line certificate of check_chiral_answer ---------------------------------------------------------

def _line():
    arr = c4.collinear_e_outside()
    e = ji.point_of_epipoles(arr)
    x = ji.decide_chiral_joint_image(arr, e)
    assert not x.inside and "line" in x.certificate and ji.check_chiral_answer(arr, e, x)
    return arr, e, x


def test_a_line_certificate_in_another_positive_scale_proves_the_same():
    """Halved multipliers, and zero multipliers for every other form, are the same Gordan certificate."""
    arr, e, x = _line()
    g = x.certificate["line"]["gordan"]
    labels = [lab for lab, _ in ji.forms(arr)]
    halved = {lab: fmpq(1, 2) * fmpq(g[lab]) if lab in g else 0 for lab in labels}
    assert any(v == 0 for v in halved.values()) or len(g) == len(labels)
    assert ji.check_chiral_answer(arr, e, replace(x, certificate={"line": dict(x.certificate["line"],
                                                                               gordan=halved)}))


def test_a_line_certificate_with_an_unknown_form_or_a_negative_multiplier_is_rejected():
    arr, e, x = _line()
    line = x.certificate["line"]
    g = dict(line["gordan"])
    assert not ji.check_chiral_answer(arr, e, replace(x, certificate={"line": dict(line, gordan=dict(g, n_9=1))}))
    lab = next(iter(g))
    worse = dict(g, **{lab: -1})
    assert not ji.check_chiral_answer(arr, e, replace(x, certificate={"line": dict(line, gordan=worse)}))


def test_a_line_certificate_for_a_point_whose_preimage_is_not_a_line_is_rejected():
    """A generic image point has a unique preimage (no line): the certificate of e's preimage line says nothing
    about it."""
    arr, e, x = _line()
    p = ji.phi(arr, Vector([1, 2, 3, 1]))
    assert not ji.check_chiral_answer(arr, p, replace(x, certificate={"line": x.certificate["line"]}))


@pytest.mark.parametrize("line, words", [
    (5, "a line certificate"),
    ({"x": 1}, "a line certificate has a 'gordan' vector"),
    ({"gordan": 3}, "gordan"),
    ({"gordan": {"n_1": "x"}}, "gordan\\['n_1'\\]"),
], ids=["not-a-mapping", "no-gordan", "gordan-not-a-mapping", "entry"])
def test_line_certificate_format_errors_name_the_field(line, words):
    arr, e, x = _line()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_answer(arr, e, replace(x, certificate={"line": line}))


# --- the D_A = {} route of the closure and chiral checkers ----------------------------------------------------

def _empty():
    from exactchiral.chirality import domain as dm

    arr = c4.train_track_plus()
    e = dm.nonempty(arr)
    assert not e.nonempty
    p = ji.phi(arr, Vector([1, 2, 3, 1]))
    return arr, p, list(e.certificate)


def test_an_empty_domain_certificate_proves_p_outside_the_chiral_closure():
    arr, p, y = _empty()
    cx = ji.decide_chiral_closure(arr, p)
    assert not cx.inside and "domain_empty" in cx.certificate
    assert ji.check_chiral_closure_certificate(arr, p, cx.certificate)
    assert ji.check_chiral_closure_certificate(arr, p, {"domain_empty": y})
    assert not ji.check_chiral_closure_certificate(arr, p, {"domain_empty": [0] * len(y)})
    assert not ji.check_chiral_closure_certificate(arr, p, {"domain_empty": [-v for v in y]})
    other = c4.stereo_pair()                           # D_A != {}: the same vector proves nothing there
    assert not ji.check_chiral_closure_certificate(other, ji.phi(other, Vector([1, 2, 3, 1])),
                                                   {"domain_empty": y[:len(ji.forms(other))]})


def test_an_empty_domain_certificate_proves_p_outside_the_chiral_joint_image():
    arr, p, y = _empty()
    x = ji.decide_chiral_joint_image(arr, p)
    assert not x.inside
    assert ji.check_chiral_answer(arr, p, replace(x, certificate={"domain_empty": y}))
    assert not ji.check_chiral_answer(arr, p, replace(x, certificate={"domain_empty": [0] * len(y)}))


@pytest.mark.parametrize("cert, words", [
    (5, "a closure certificate"),
    ({"x": 1}, "a closure certificate has 'domain_empty', or 'a' and one 'b<j>' per camera"),
], ids=["not-a-mapping", "no-route"])
def test_closure_certificate_format_errors_name_the_field(cert, words):
    arr, p, _ = _empty()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_closure_certificate(arr, p, cert)


# --- Definition 1 non-membership certificates: the field names -----------------------------------------------

@pytest.mark.parametrize("cert, words", [
    (5, "a Definition 1 certificate must be a mapping, got int"),
    ({"s=+1": 5, "s=-1": {}}, "the certificate for s=\\+1 must be a mapping, got int"),
    ({"s=+1": {"form": "n_1"}, "s=-1": [1]}, "the certificate for s=-1 must be a mapping, got list"),
    ({"s=+1": {"gordan": [1, 2]}, "s=-1": {}}, "a Gordan vector \\{label: y_l\\} must be a mapping, got list"),
], ids=["certificate", "s=+1", "s=-1", "gordan"])
def test_definition_1_certificate_format_errors_name_the_field(cert, words):
    from exactchiral.chirality import domain as dm

    arr = c4.stereo_pair()
    q = Vector([0, 0, -1, 1])               # behind both cameras: n_1(q) < 0, so s=+1 has a form certificate
    with pytest.raises(CertificateFormatError, match=words):
        dm.check_membership_certificate(q, arr, cert)


# --- "inside" answers of check_chiral_answer and check_joint_image_answer -------------------------------------

def _inside():
    arr = c4.lemma_1_counterexample()
    q = Vector([6, 0, fmpq(1, 2), 1])         # in front of all three cameras (0 < z < 1, x > 5)
    p = ji.phi(arr, q)
    x = ji.decide_chiral_joint_image(arr, p)
    assert x.inside and ji.check_chiral_answer(arr, p, x)
    return arr, p, x


def test_an_inside_chiral_answer_needs_its_preimage_lambdas_and_domain_witness():
    arr, p, x = _inside()
    lam = list(x.lambdas)
    assert not ji.check_chiral_answer(arr, p, replace(x, lambdas=Vector([0] + lam[1:])))
    assert not ji.check_chiral_answer(arr, p, replace(x, preimage=Vector([1, 1, 1, 1])))
    bad_witness = dict(x.domain_witness, s=-x.domain_witness["s"])
    assert not ji.check_chiral_answer(arr, p, replace(x, domain_witness=bad_witness))
    rows = [[fmpq(v) for v in x.preimage]]
    assert ji.check_chiral_answer(arr, p, replace(x, preimage=rows[0], lambdas=lam))      # plain lists


@pytest.mark.parametrize("change, words", [
    (dict(inside="yes"), "inside must be True or False"),
    (dict(preimage=[1, 2, "x"]), "preimage"),
    (dict(lambdas="ab"), "lambdas"),
], ids=["inside", "preimage", "lambdas"])
def test_inside_chiral_answer_format_errors_name_the_field(change, words):
    arr, p, x = _inside()
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_answer(arr, p, replace(x, **change))


def test_a_joint_image_certificate_naming_a_camera_past_the_end_is_rejected():
    """camera = m names no camera; a y with y^T M(p) = 0 would satisfy every column condition that exists."""
    arr = c4.lemma_1_counterexample()
    pe = ji.E_point(arr, 0, [1, 2, 3])
    out = ji.decide_joint_image(arr, pe)
    assert not out.inside and ji.check_joint_image_answer(arr, pe, out)
    M = ji.reconstruction_matrix(arr, ji.image_tuple(arr, pe))
    left = M.T.nullspace()
    assert left, "M(p) has a left kernel for m = 3"
    y0 = list(left[0])
    assert all(v == 0 for v in (Matrix([y0]) @ M).rows()[0])
    for cam in (arr.m, arr.m + 1, -1):
        assert not ji.check_joint_image_answer(arr, pe, replace(out, certificate={"camera": cam, "y": y0}))


@pytest.mark.parametrize("change, words", [
    (dict(inside=1), "inside must be True or False"),
    (dict(certificate=[1]), "a joint-image certificate \\{camera, y\\} must be a mapping"),
    (dict(certificate={"camera": 0}), "a joint-image certificate has the keys 'camera' and 'y'"),
    (dict(certificate={"camera": "0", "y": [0] * 9}), "camera"),
    (dict(certificate={"camera": 0, "y": "abc"}), "^y"),
], ids=["inside", "mapping", "keys", "camera", "y"])
def test_joint_image_certificate_format_errors_name_the_field(change, words):
    arr = c4.lemma_1_counterexample()
    pe = ji.E_point(arr, 0, [1, 2, 3])
    out = ji.decide_joint_image(arr, pe)
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_joint_image_answer(arr, pe, replace(out, **change))


def test_joint_image_preimage_format_errors_name_the_field():
    arr = c4.lemma_1_counterexample()
    q = Vector([1, 2, 3, 1])
    p = ji.phi(arr, q)
    ans = ji.decide_joint_image(arr, p)
    assert ans.inside
    with pytest.raises(CertificateFormatError, match="preimage q"):
        ji.check_joint_image_answer(arr, p, replace(ans, preimage="ab"))
    with pytest.raises(CertificateFormatError, match="lambdas"):
        ji.check_joint_image_answer(arr, p, replace(ans, lambdas=[1, "x", 1]))
    assert not ji.check_joint_image_answer(arr, p, replace(ans, preimage=[1, 2]))      # another instance's length


def test_a_preimage_in_another_scale_with_its_lambdas_is_accepted():
    """q and 3 q are the same point of P^3: (3 q, 3 lambda) is the same preimage; (3 q, lambda) is not one."""
    arr = c4.lemma_1_counterexample()
    q = Vector([1, 2, 3, 1])
    p = ji.phi(arr, q)
    ans = ji.decide_joint_image(arr, p)
    lam = list(ans.lambdas)
    q3, lam3 = [3 * v for v in ans.preimage], [3 * v for v in lam]
    assert ji.check_joint_image_answer(arr, p, replace(ans, preimage=q3, lambdas=lam3))
    assert not ji.check_joint_image_answer(arr, p, replace(ans, preimage=q3, lambdas=lam))


# --- check_chiral_closure_witness: both routes with exactly their keys, and the field names --------------------

def _centre_witness():
    arr = c4.stereo_pair()
    p = ji.E_point(arr, 1, [1, 2, 3])
    cx = ji.decide_chiral_closure(arr, p)
    assert cx.inside and cx.route == "centre"
    return arr, p, {k: cx.witness[k] for k in ("j", "d", "mu", "eps", "interior")}


def _preimage_witness():
    arr = c4.stereo_pair()
    p = ji.phi(arr, Vector([1, 2, 3, 1]))
    cq = ji.decide_chiral_closure(arr, p)
    assert cq.inside and cq.route == "preimage"
    return arr, p, {k: cq.witness[k] for k in ("q", "lambdas", "definition_1")}


def test_closure_witnesses_with_exactly_their_keys_are_accepted():
    arr, p, w = _centre_witness()
    assert ji.check_chiral_closure_witness(arr, p, w)
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, d=list(w["d"])[:3]))        # another instance
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, interior=list(w["interior"])[:3]))
    arr, p, w = _preimage_witness()
    assert ji.check_chiral_closure_witness(arr, p, w)


@pytest.mark.parametrize("route, change, words", [
    ("centre", None, "a closure witness must be a mapping"),
    ("centre", dict(drop="eps"), "a centre-route witness has j, d, mu, eps and interior"),
    ("centre", dict(j="0"), "^j"),
    ("centre", dict(d="abcd"), "^d"),
    ("centre", dict(interior=5), "^interior"),
    ("centre", dict(mu="x"), "^mu"),
    ("centre", dict(eps=[1]), "^eps"),
    ("preimage", dict(drop="definition_1"), "a preimage-route witness has q, lambdas and definition_1"),
    ("preimage", dict(q="abcd"), "^q"),
    ("preimage", dict(lambdas=5), "^lambdas"),
], ids=["mapping", "centre-keys", "j", "d", "interior", "mu", "eps", "preimage-keys", "q", "lambdas"])
def test_closure_witness_format_errors_name_the_field(route, change, words):
    arr, p, w = _centre_witness() if route == "centre" else _preimage_witness()
    if change is None:
        w = [w]
    elif "drop" in change:
        w = {k: v for k, v in w.items() if k != change["drop"]}
    else:
        w = dict(w, **change)
    with pytest.raises(CertificateFormatError, match=words):
        ji.check_chiral_closure_witness(arr, p, w)


# --- cheiral.check_reduction_at at tau = -1 and at h^T c_1 sigma_1 = 1 exactly ------------------------------------

def test_the_reduction_holds_for_h_and_minus_h_and_at_unit_scale():
    """S_1, S_2 are symmetric under h -> -h and T_j are not: the reduction goes through tau = sign(h^T sigma_1 c_1);
    both signs of tau, and the scale where tau h^T c_1 sigma_1 is exactly 1, are checked."""
    from exactchiral.chirality.cheiral import check_reduction_at, in_printed_S, make_chiral
    from exactchiral.chirality.reconstruction import sign_reconstruction
    from test_checkers_chirality import _orthogonal_to, chiral_rec

    for seed in range(3):
        rec = sign_reconstruction(chiral_rec(seed)).signed
        h = make_chiral(rec).h
        assert in_printed_S(rec, h, 1) or in_printed_S(rec, h, 2)
        t = h.dot(rec.cameras.centers[0]) * rec.signs()[0]
        assert t != 0
        for g in (h, -h, h / t, -(h / t), _orthogonal_to(rec.cameras.centers[1], h)):
            assert check_reduction_at(rec, g), (seed, g)


# --- check_epipolar_segment: the same set written differently is accepted, its field names on refusal ---------

def _segment():
    from exactchiral.chirality import epipolar_segment as es

    arr = c4.example_2()
    p1 = [-4, 0, 1]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    assert es.check_epipolar_segment(arr[0], arr[1], p1, seg)
    return es, arr, p1, seg


def test_a_segment_with_a_redundant_point_arc_is_the_same_set():
    """A point arc inside the closure, listed first, changes no set: accepted; the same point arc where the
    closure does not reach adds a point: rejected."""
    es, arr, p1, seg = _segment()
    (cl,) = seg.closure
    assert cl.kind == "arc" and cl.start.s is not None and cl.end.s is not None
    inside_s = (cl.start.s.a + cl.end.s.a) / 2 if not cl.through_infinity else cl.start.s.a + 1
    pt = es.P1Point(es.QNum(Fraction(inside_s)))
    point = es.Arc("point", pt, pt, (True, True), False)
    assert es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[point, cl]))
    assert es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[cl, point]))
    outside_s = cl.start.s.a - 1 if not cl.through_infinity else (cl.start.s.a + cl.end.s.a) / 2
    far = es.P1Point(es.QNum(Fraction(outside_s)))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1,
                                         replace(seg, closure=[es.Arc("point", far, far, (True, True), False), cl]))


def test_a_segment_on_another_line_or_with_points_off_it_is_rejected():
    es, arr, p1, seg = _segment()
    A1, A2 = arr[0], arr[1]
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, o=list(seg.o) + [0]))
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, v=list(seg.v)[:2]))
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, line=list(seg.line) + [1]))
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, line=Vector([1, 2, 3])))
    off = seg.o + seg.line                  # not on the line (line . line != 0)
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, o=off))
    assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, v=off))


@pytest.mark.parametrize("change, words", [
    ("json", "an epipolar segment answer is an EpipolarSegment, got dict"),
    (dict(closure="everything"), "closure must be a list of Arc, got str"),
    (dict(matches=[1]), "matches\\[0\\] must be an Arc of kind arc, point or line"),
    ("kind", "closure\\[0\\] must be an Arc of kind arc, point or line"),
    ("closed", "closure\\[0\\]: closed is a pair of bools, through_infinity a bool"),
    ("thru", "closure\\[0\\]: closed is a pair of bools, through_infinity a bool"),
    ("start", "closure\\[0\\].start must be a P1Point, got tuple"),
    ("end-s", "closure\\[0\\].end.s must be a QNum or None, got float"),
    (dict(o="abc"), "^o"),
    (dict(v=[1, "x", 0]), "^v"),
], ids=["type", "closure", "matches", "kind", "closed", "thru", "start", "end-s", "o", "v"])
def test_epipolar_segment_format_errors_name_the_field(change, words):
    es, arr, p1, seg = _segment()
    (cl,) = seg.closure
    if change == "json":
        seg = seg.to_json()
    elif isinstance(change, dict):
        seg = replace(seg, **change)
    else:
        bad = {"kind": dict(kind="ray"), "closed": dict(closed=(True, 1)), "thru": dict(through_infinity=0),
               "start": dict(start=(0, 1)), "end-s": dict(end=replace(cl.end, s=0.5))}[change]
        seg = replace(seg, closure=[replace(cl, **bad)])
    with pytest.raises(CertificateFormatError, match=words):
        es.check_epipolar_segment(arr[0], arr[1], p1, seg)


def test_an_image_point_of_the_wrong_shape_is_named():
    es, arr, p1, seg = _segment()
    with pytest.raises(ShapeError, match="image point p_1 of P\\^2 has 3 homogeneous coordinates, got 2"):
        es.check_epipolar_segment(arr[0], arr[1], [1, 2], seg)


def _arc(es, a, b, closed=(True, True)):
    return es.Arc("arc", es.P1Point(es.QNum(Fraction(a))), es.P1Point(es.QNum(Fraction(b))), closed, False)


def test_a_segment_claiming_a_tiny_extra_arc_anywhere_is_rejected():
    """The claimed closure is [-3/13, 10/13]; an extra arc [2, 2 + 1/1000] (listed first, or last) or a gap
    (0, 1/2) cut out of it changes the set, and the checker samples every claimed end and every cell."""
    es, arr, p1, seg = _segment()
    (cl,) = seg.closure
    assert (cl.start.s.a, cl.end.s.a) == (Fraction(-3, 13), Fraction(10, 13))
    extra = _arc(es, 2, Fraction(2001, 1000))
    for closure in ([extra, cl], [cl, extra], [_arc(es, -5, Fraction(-4999, 1000)), cl]):
        assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=closure))
    cut = [_arc(es, Fraction(-3, 13), 0), _arc(es, Fraction(1, 2), Fraction(10, 13))]
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=cut))
    split = [_arc(es, Fraction(-3, 13), 0), _arc(es, 0, Fraction(10, 13))]     # the same set in two pieces
    assert es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=split))


def test_the_segment_checker_does_not_trust_the_closure_decision_it_calls(monkeypatch):
    """It re-checks the closure answer for (p_1, e_21) it obtains; a wrong one makes it reject."""
    es, arr, p1, seg = _segment()
    real = ji.decide_chiral_closure

    def wrong(a, p):
        ans = real(a, p)
        return replace(ans, inside=not ans.inside, witness={"j": 0, "d": [0, 0, 0, 0], "mu": 1, "eps": 1,
                                                             "interior": [0, 0, 0, 1]},
                       certificate={"domain_empty": [1] * len(ji.forms(a))})

    monkeypatch.setattr(ji, "decide_chiral_closure", wrong)
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, seg)


def test_the_printed_sets_are_cones_and_contain_their_boundary():
    """S_1 and S_2 (eqs. (11), (12)) as printed, re-read here: (h^T q_k)(h^T c_i) sigma_ik >= 0 (resp. <= 0) and
    (h^T c_i)(h^T c_j) sigma_ik sigma_jk > 0 for all i, j, k.  They are cones (h and t h, t > 0 however small, are in
    the same sets) and contain the h with h^T q_k = 0 that satisfy the rest."""
    from exactchiral.chirality.cheiral import in_printed_S, make_chiral
    from exactchiral.chirality.reconstruction import sign_reconstruction
    from test_checkers_chirality import _orthogonal_to, chiral_rec

    def ref(rec, h, which):
        S, cs = rec.sigma_matrix(), rec.cameras.centers
        hq, hc = [h.dot(q) for q in rec.points], [h.dot(c) for c in cs]
        sign = 1 if which == 1 else -1
        return all(sign * hq[k] * hc[i] * S[i][k] >= 0 and all(hc[i] * hc[j] * S[i][k] * S[j][k] > 0
                                                                for j in range(rec.m))
                   for k in range(rec.n) for i in range(rec.m))

    seen = set()
    for seed in range(3):
        rec = sign_reconstruction(chiral_rec(seed)).signed
        h = make_chiral(rec).h
        for g in (h, -h, _orthogonal_to(rec.points[0], h), _orthogonal_to(rec.points[-1], h)):
            for which in (1, 2):
                want = ref(rec, g, which)
                seen.add(want)
                for t in (1, fmpq(1, 10 ** 9), fmpq(7, 3)):
                    assert in_printed_S(rec, g * t, which) == want, (seed, which, t)
    assert seen == {True, False}
