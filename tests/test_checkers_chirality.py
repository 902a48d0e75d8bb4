"""Adversarial tests of the chirality checkers (issue 14): certify.check_yes / check_no / _motzkin_ok, the
Definition 1 and Theorem 2 checks of chirality.domain, the five check_* functions of chirality.joint_image,
check_euclidean_answer, check_signing_certificate, check_reduction_at and check_epipolar_segment.

Each right certificate is accepted; each well-formed wrong one (zero vectors, zero strict parts, wrong signs,
boundary witnesses — depth 0, l(q) = 0, a point or a camera sent to infinity, a singular H —, another instance's
certificate, a rational one unit away in the last place) is rejected, its wrongness decided here independently.
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction
from types import SimpleNamespace

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import strategies as xst
from exactchiral.chirality import certify
from exactchiral.chirality import domain as dm
from exactchiral.chirality import epipolar_segment as es
from exactchiral.chirality import joint_image as ji
from exactchiral.chirality.cheiral import check_reduction_at, make_chiral, theorem_6_systems
from exactchiral.chirality.euclidean import check_euclidean_answer, make_euclidean_chiral
from exactchiral.chirality.reconstruction import Reconstruction, check_signing_certificate, sign_reconstruction
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.errors import CertificateFormatError
from exactchiral.generate import RandomSource
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Matrix, Vector, identity

I4 = identity(4)


def stereo():
    return c4.stereo_pair()


def behind_rec():
    """Two views, a point in front of camera 1 and behind camera 2 ([I|0] and [I|(0,0,-2)]: z between 0 and 2)."""
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    return Reconstruction(arr, [[0, 0, 1, 1], [1, 0, 3, 1]])


def yes_valid(rec, H) -> bool:
    """Reference: H invertible, every A_i H^{-1} finite, every H q_k finite with depth_sign +1 in every new camera."""
    H = Matrix(H)
    if H.det() == 0:
        return False
    cams = [A.matrix @ H.inverse() for A in rec.cameras]
    if any(M[:, 0:3].det() == 0 for M in cams):
        return False
    cams = [Camera(M) for M in cams]
    pts = [H @ q for q in rec.points]
    return all(p[3] != 0 and all(C.depth_sign(p) == 1 for C in cams) for p in pts)


# ---------------------------------------------------------------------------------------------------------------
# certify.check_yes
# ---------------------------------------------------------------------------------------------------------------

def chiral_rec(seed=0):
    """A reconstruction of a chiral scene in a random projective frame (always projectively chiral)."""
    from exactchiral.chirality import scenes

    return scenes.reconstruction_from_scene(RandomSource(seed), m=3, n=4, kind="generic", height=6)


def test_check_yes_accepts_the_solver_answer_and_rejects_boundaries():
    rec = chiral_rec()
    ans = make_chiral(rec)
    assert ans.possible and ans.strict
    assert certify.check_yes(rec.cameras, rec.points, ans.H) and yes_valid(rec, ans.H)
    h = ans.h
    # a point sent to infinity: the last row of H orthogonal to q_1 (H kept invertible)
    q = rec.points[0]
    k = next(i for i in range(4) if q[i] != 0)
    h_inf = list(h)
    h_inf[k] -= h.dot(q) / q[k]
    H_inf = Matrix.from_rows(ans.H.rows()[:3] + [Vector(h_inf)])
    assert H_inf.det() != 0 and not yes_valid(rec, H_inf)
    assert not certify.check_yes(rec.cameras, rec.points, H_inf)
    # a camera sent to infinity: last row through the centre c_1
    c = rec.cameras.centers[0]
    k = next(i for i in range(4) if c[i] != 0)
    h_c = list(h)
    h_c[k] -= h.dot(c) / c[k]
    H_c = Matrix.from_rows(ans.H.rows()[:3] + [Vector(h_c)])
    if H_c.det() != 0:
        assert not yes_valid(rec, H_c) and not certify.check_yes(rec.cameras, rec.points, H_c)
    # a singular H
    H_s = Matrix.from_rows(ans.H.rows()[:3] + [ans.H.rows()[0]])
    assert not certify.check_yes(rec.cameras, rec.points, H_s)
    assert not certify.check_yes(rec.cameras, rec.points, Matrix([[0] * 4] * 4))
    # the reflection of the answer (negated last row) puts every point behind
    H_neg = Matrix.from_rows(ans.H.rows()[:3] + [-h])
    assert not yes_valid(rec, H_neg) and not certify.check_yes(rec.cameras, rec.points, H_neg)


def test_check_yes_rejects_depth_zero_and_negative_depth():
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
    assert certify.check_yes(arr, [Vector([0, 0, 1, 1])], I4)
    assert not certify.check_yes(arr, [Vector([1, 0, 0, 1])], I4)      # on the principal plane: depth 0
    assert not certify.check_yes(arr, [Vector([0, 0, -1, 1])], I4)     # behind
    assert not certify.check_yes(arr, [Vector([0, 0, 1, 0])], I4)      # at infinity
    assert certify.check_yes(arr, [Vector([0, 0, -1, -1])], I4)        # the same point, other representative


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 3), st.data())
def test_check_yes_tampered_rows_agree_with_the_reference(row, data):
    rec = chiral_rec()
    H = make_chiral(rec).H
    rows = [list(r) for r in H.rows()]
    how, t = data.draw(xst.tampered_vectors(rows[row], ways=("zero", "zero_entry", "negate_entry", "negate_all",
                                                                "last_place_up", "last_place_down", "swap")))
    rows[row] = t
    assert certify.check_yes(rec.cameras, rec.points, Matrix(rows)) == yes_valid(rec, rows), how


def test_check_yes_other_instance():
    rec = chiral_rec()
    H = make_chiral(rec).H
    other = Reconstruction(rec.cameras, [[1, 1, 2, 1], [0, 0, -7, 1]])
    assert certify.check_yes(other.cameras, other.points, H) == yes_valid(other, H)


# ---------------------------------------------------------------------------------------------------------------
# certify.check_no and _motzkin_ok
# ---------------------------------------------------------------------------------------------------------------

def gordan_valid(S, B, yS, yB) -> bool:
    if len(yS) != len(S) or len(yB) != len(B) or any(v < 0 for v in yS + yB) or not any(yS):
        return False
    return all(sum(_q(y) * _q(r[k]) for y, r in zip(yS + yB, S + B)) == 0 for k in range(4))


def _q(x) -> Fraction:
    return Fraction(int(x.p), int(x.q)) if hasattr(x, "p") else Fraction(x)


def no_instance():
    """A signed reconstruction (three collinear centres, one point) that no homography makes chiral: both T_1 and
    T_2 are infeasible, with Motzkin certificates."""
    from exactchiral.chirality import scenes

    rec = scenes.signed_reconstruction(RandomSource(0), m=3, n=1, kind="collinear", height=4)
    ans = make_chiral(rec)
    assert not ans.possible and "T1" in ans.certificate
    return rec, ans


def _fr(v):
    return [Fraction(int(x.p), int(x.q)) for x in v]


def test_check_no_accepts_and_rejects():
    rec, ans = no_instance()
    cert = ans.certificate
    assert certify.check_no(rec.cameras, rec.points, cert)
    zero_strict = SimpleNamespace(y_strict=Vector([0] * len(cert["T1"].y_strict)), y_nonstrict=cert["T1"].y_nonstrict,
                                  y_equal=Vector([]))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=zero_strict))
    zero = SimpleNamespace(y_strict=Vector([0] * len(cert["T1"].y_strict)),
                           y_nonstrict=Vector([0] * len(cert["T1"].y_nonstrict)), y_equal=Vector([]))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=zero))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=cert["T2"], T2=cert["T1"])) or \
        cert["T1"] == cert["T2"]
    with_eq = SimpleNamespace(y_strict=cert["T1"].y_strict, y_nonstrict=cert["T1"].y_nonstrict, y_equal=Vector([1]))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=with_eq))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, flips=[] if cert["flips"] else [0]))
    assert not certify.check_no(rec.cameras, rec.points, {"T1": cert["T1"], "T2": cert["T2"]}) or not cert["flips"]
    other = Reconstruction(rec.cameras, list(rec.points) * 2)
    assert not certify.check_no(other.cameras, other.points, cert)          # another instance: lengths differ


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(["T1", "T2"]), st.sampled_from(["y_strict", "y_nonstrict"]), st.data())
def test_check_no_tampered_multipliers_agree_with_the_reference(which, part, data):
    rec, ans = no_instance()
    cert = ans.certificate
    sysm = theorem_6_systems(sign_reconstruction(rec).signed)[which]
    S, B = [list(r) for r in sysm.S], [list(r) for r in sysm.B]
    ys = {"y_strict": _fr(cert[which].y_strict), "y_nonstrict": _fr(cert[which].y_nonstrict)}
    how, t = data.draw(xst.tampered_vectors(ys[part]))
    ys[part] = [Fraction(int(x.p), int(x.q)) for x in t]
    # the checker rebuilds its own centres (normalised, signed): the rows are the solver's up to positive scale
    expected = gordan_valid(S, B, ys["y_strict"], ys["y_nonstrict"])
    tampered = SimpleNamespace(y_strict=ys["y_strict"], y_nonstrict=ys["y_nonstrict"], y_equal=[])
    assert certify.check_no(rec.cameras, rec.points, dict(cert, **{which: tampered})) == expected, how


def test_check_no_unsignable_certificates():
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    rec = Reconstruction(arr, [[0, 0, 1, 1], [0, 0, 3, 1]])   # sigma_2 differs between the points: unsignable
    sa = sign_reconstruction(rec)
    assert not sa.signable
    i, j, k, l = sa.certificate
    assert certify.check_no(arr, rec.points, {"unsignable": (i, j, k, l)})
    assert check_signing_certificate(rec, sa.certificate)
    assert not certify.check_no(arr, rec.points, {"unsignable": (0, 0, 0, 1)})   # i = j: products equal
    assert not certify.check_no(arr, rec.points, {"unsignable": (i, j, k, k)})
    assert not certify.check_no(arr, rec.points, {"unsignable": (0, 1, 0, 5)})   # another instance
    assert not check_signing_certificate(rec, (0, 1, 0, 5))
    assert not check_signing_certificate(rec, (0, 1, 0, -1))
    assert not check_signing_certificate(rec, (0, 0, 0, 1))
    for bad in ((0, 1, 0), (0, 1, 0, True), (0, 1, 0, 1.0), "0101", {"i": 0}):
        with pytest.raises(CertificateFormatError):
            check_signing_certificate(rec, bad)
    with pytest.raises(CertificateFormatError):
        certify.check_no(arr, rec.points, {"unsignable": (0, 1, "0", 1)})


def test_check_no_on_a_point_on_a_principal_plane():
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
    assert not certify.check_no(arr, [Vector([1, 0, 0, 1])], {"unsignable": (0, 0, 0, 0)})


# ---------------------------------------------------------------------------------------------------------------
# chirality.domain: Definition 1 witnesses and certificates, Theorem 2 answers
# ---------------------------------------------------------------------------------------------------------------

ARR = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                   Camera([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 5]])])
INSIDE = [Vector([1, 1, 2, 1]), Vector([1, 0, 0, 0]),  Vector([0, 0, 1, 0]), Vector([5, 0, 0, 1]),
          Vector([0, 1, 0, 1]), Vector([0, 0, 0, 1])]
OUTSIDE = [Vector([1, 0, -1, 1]), Vector([9, 0, 1, 1]), Vector([6, 0, 0, 1]), Vector([6, 0, 1, 1])]


def test_definition_1_answers_on_the_boundary_and_at_infinity():
    for q in INSIDE:
        d = dm.decide_definition_1(q, ARR)
        assert d.inside, q
        assert dm.check_membership_witness(q, ARR, d.witness)
    for q in OUTSIDE:
        d = dm.decide_definition_1(q, ARR)
        assert not d.inside, q
        assert dm.check_membership_certificate(q, ARR, d.certificate)


def test_definition_1_wrong_witnesses_are_rejected():
    q = Vector([5, 0, 0, 1])   # the centre of camera 2: on its principal plane (l(q) = 0), needs a direction d
    w = dm.decide_definition_1(q, ARR).witness
    assert dm.check_membership_witness(q, ARR, w)
    assert not dm.check_membership_witness(q, ARR, dict(w, d=[0, 0, 0, 0]))     # zero direction: depth stays 0
    assert not dm.check_membership_witness(q, ARR, dict(w, s=-w["s"]))
    assert not dm.check_membership_witness(q, ARR, dict(w, s=0))
    assert not dm.check_membership_witness(q, ARR, dict(w, s=2))
    assert not dm.check_membership_witness(q, ARR, dict(w, eps=0))
    assert not dm.check_membership_witness(q, ARR, dict(w, eps=-w["eps"]))
    assert not dm.check_membership_witness(q, ARR, dict(w, d=list(w["d"])[:3]))
    assert not dm.check_membership_witness(q, ARR, dict(w, d=[-x for x in w["d"]]))
    # eps too large: the segment leaves the positive cone before eps
    q2 = Vector([1, 1, 2, 1])
    assert dm.check_membership_witness(q2, ARR, {"s": 1, "d": [0, 0, 0, 0], "eps": 1})
    assert not dm.check_membership_witness(q2, ARR, {"s": 1, "d": [0, 0, -100, 0], "eps": 1})
    assert dm.check_membership_witness(q2, ARR, {"s": 1, "d": [0, 0, -100, 0], "eps": fmpq(1, 100)})
    assert not dm.check_membership_witness(q2, ARR, {"s": 1, "d": [0, 0, -100, 0], "eps": fmpq(1, 50)})
    # another instance's witness: the point differs
    assert not dm.check_membership_witness(Vector([1, 0, -1, 1]), ARR, w)


def test_definition_1_wrong_certificates_are_rejected():
    q = Vector([1, 0, -1, 1])
    cert = dm.decide_definition_1(q, ARR).certificate
    assert dm.check_membership_certificate(q, ARR, cert)
    # a form with l(q) = 0 does not separate (issue 14): q0 = (6, 0, 0, 1) lies on L_1 (n_1.q0 = 0)
    q0 = Vector([6, 0, 0, 1])
    c0 = dm.decide_definition_1(q0, ARR).certificate
    assert dm.check_membership_certificate(q0, ARR, c0)
    assert not dm.check_membership_certificate(q0, ARR, dict(c0, **{"s=+1": {"form": "n_1"}}))
    assert not dm.check_membership_certificate(q0, ARR, dict(c0, **{"s=-1": {"form": "n_1"}}))
    # the wrong sign of the form, a label of another instance, a missing sign
    lab = cert["s=+1"].get("form")
    if lab:
        assert not dm.check_membership_certificate(q, ARR, {"s=+1": cert["s=+1"], "s=-1": cert["s=+1"]})
    assert not dm.check_membership_certificate(q, ARR, dict(cert, **{"s=+1": {"form": "n_7"}}))
    assert not dm.check_membership_certificate(q, ARR, {"s=+1": cert["s=+1"]})
    # Gordan certificates (train-track cameras, D_A = {}): zero vector, negative entries, a form that does not
    # vanish at q, a combination that does not cancel, one unit in the last place
    tt = c4.train_track_plus()
    qg = Vector([1, 0, 0, 0])
    cg = dm.decide_definition_1(qg, tt).certificate
    assert "gordan" in cg["s=-1"] and dm.check_membership_certificate(qg, tt, cg)
    g = cg["s=-1"]["gordan"]

    def with_g(y):
        return dict(cg, **{"s=-1": {"gordan": y}})
    assert not dm.check_membership_certificate(qg, tt, with_g({lab: 0 for lab in g}))
    assert not dm.check_membership_certificate(qg, tt, with_g({lab: -v for lab, v in g.items()}))
    assert not dm.check_membership_certificate(qg, tt, with_g({}))
    assert not dm.check_membership_certificate(qg, tt, with_g(dict(g, n_3=1)))            # n_3(q) != 0
    assert not dm.check_membership_certificate(qg, tt, with_g(dict(g, n_9=1)))            # no such form
    lab = next(lab for lab, v in g.items() if v)
    assert not dm.check_membership_certificate(qg, tt, with_g(dict(g, **{lab: fmpq(g[lab].p + 1, g[lab].q)
                                                                        if hasattr(g[lab], "p") else g[lab] + 1})))
    assert not dm.check_membership_certificate(Vector([1, 2, 3, 1]), tt, cg)               # another point


def test_emptiness_answers():
    ans = dm.nonempty(ARR)
    assert ans.nonempty and dm.check_emptiness_answer(ARR, ans)
    assert not dm.check_emptiness_answer(ARR, dm.EmptinessAnswer(True, witness=Vector([1, 1, 2, 0])))  # at infinity
    assert not dm.check_emptiness_answer(ARR, dm.EmptinessAnswer(True, witness=Vector([5, 1, 2, 1])))  # depth 0
    assert not dm.check_emptiness_answer(ARR, dm.EmptinessAnswer(True, witness=Vector([1, 1, 2])))
    empty = c4.train_track_plus()
    e = dm.nonempty(empty)
    assert not e.nonempty and dm.check_emptiness_answer(empty, e)
    y = list(e.certificate)
    assert not dm.check_emptiness_answer(empty, dm.EmptinessAnswer(False, certificate=Vector([0] * len(y))))
    assert not dm.check_emptiness_answer(empty, dm.EmptinessAnswer(False, certificate=Vector([-v for v in y])))
    assert not dm.check_emptiness_answer(empty, dm.EmptinessAnswer(False, certificate=Vector(y[:-1])))
    assert not dm.check_emptiness_answer(ARR, dm.EmptinessAnswer(False, certificate=Vector(y[:3])))  # another
    k = next(i for i, v in enumerate(y) if v)
    up = list(y)
    up[k] = fmpq(up[k].p + 1, up[k].q)
    assert not dm.check_emptiness_answer(empty, dm.EmptinessAnswer(False, certificate=Vector(up)))


# ---------------------------------------------------------------------------------------------------------------
# chirality.joint_image: the five checkers
# ---------------------------------------------------------------------------------------------------------------

def test_joint_image_answer_checker():
    arr = c4.lemma_1_counterexample()
    q = Vector([1, 2, 3, 1])
    p = ji.phi(arr, q)
    ans = ji.decide_joint_image(arr, p)
    assert ans.inside and ji.check_joint_image_answer(arr, p, ans)
    lam = list(ans.lambdas)
    for k in range(3):
        zl = list(lam)
        zl[k] = 0
        assert not ji.check_joint_image_answer(arr, p, replace(ans, lambdas=Vector(zl)))
    assert not ji.check_joint_image_answer(arr, p, replace(ans, preimage=Vector([0, 0, 0, 0])))
    c = arr.centers[0]   # a centre: A_1 c = 0, so lambda_1 would have to vanish
    assert not ji.check_joint_image_answer(arr, p, replace(ans, preimage=c))
    up = list(ans.preimage)
    up[0] = fmpq(up[0].p + 1, up[0].q)
    assert not ji.check_joint_image_answer(arr, p, replace(ans, preimage=Vector(up)))
    assert not ji.check_joint_image_answer(arr, p, replace(ans, lambdas=Vector(lam[:2])))
    pe = ji.E_point(arr, 0, [1, 2, 3])
    out = ji.decide_joint_image(arr, pe)
    assert not out.inside and ji.check_joint_image_answer(arr, pe, out)
    y = list(out.certificate["y"])
    assert not ji.check_joint_image_answer(arr, pe, replace(out, certificate={"camera": 5, "y": y}))
    assert not ji.check_joint_image_answer(arr, pe, replace(out, certificate={"camera": 0, "y": [0] * len(y)}))
    assert not ji.check_joint_image_answer(arr, pe, replace(out, certificate={"camera": 0, "y": y[:-1]}))
    k = next(i for i, v in enumerate(y) if v)
    y2 = list(y)
    y2[k] = fmpq(y2[k].p + 1, y2[k].q)
    assert not ji.check_joint_image_answer(arr, pe, replace(out, certificate={"camera": 0, "y": y2}))
    assert not ji.check_joint_image_answer(arr, p, out)                   # another point's certificate


def test_closure_certificate_checker():
    arr = c4.lemma_1_counterexample()
    p = [Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([1, 1, 1])]
    cl = ji.decide_joint_image_closure(arr, p)
    Y = cl.certificate
    assert ji.check_closure_certificate(arr, p, Y)
    rows = [list(r) for r in Y.rows()]
    bad = [list(r) for r in rows]
    i, j = next((i, j) for i, r in enumerate(rows) for j, v in enumerate(r) if v)
    bad[i][j] = fmpq(bad[i][j].p + 1, bad[i][j].q)
    assert not ji.check_closure_certificate(arr, p, Matrix(bad))
    assert not ji.check_closure_certificate(arr, p, Matrix([[0] * len(rows[0])] * len(rows)))
    assert not ji.check_closure_certificate(arr, p, Matrix(rows[:-1]))
    q = Vector([1, 2, 3, 1])
    assert not ji.check_closure_certificate(arr, ji.phi(arr, q), Y)      # a point of J_A: no left inverse exists


def test_chiral_closure_witness_checker():
    arr = c4.stereo_pair()
    p = ji.E_point(arr, 1, [1, 2, 3])
    cx = ji.decide_chiral_closure(arr, p)
    assert cx.inside and cx.route == "centre"
    w = cx.witness
    assert ji.check_chiral_closure_witness(arr, p, w)
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, mu=0))
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, eps=0))
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, j=1 - w["j"]))
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, j=7))
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, d=[0, 0, 0, 0]))
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, interior=arr.centers[0]))   # on a principal plane
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, interior=[0, 0, 1, 0]))     # at infinity
    assert not ji.check_chiral_closure_witness(arr, p, dict(w, d=[-x for x in w["d"]], mu=-w["mu"]))
    # the preimage route
    q = Vector([1, 2, 3, 1])
    pq = ji.phi(arr, q)
    cq = ji.decide_chiral_closure(arr, pq)
    assert cq.inside and cq.route == "preimage" and ji.check_chiral_closure_witness(arr, pq, cq.witness)
    wq = cq.witness
    assert not ji.check_chiral_closure_witness(arr, pq, dict(wq, lambdas=[0, 1]))
    assert not ji.check_chiral_closure_witness(arr, pq, dict(wq, definition_1=dict(wq["definition_1"], s=-1)))
    assert not ji.check_chiral_closure_witness(arr, p, wq)                                   # another point


def test_chiral_answer_line_certificate_is_checked():
    """The preimage-line certificate (collinear centres, p = e) was accepted without its Gordan vector: a line
    certificate with no candidate rays passed for any instance."""
    arr = c4.collinear_e_outside()
    e = ji.point_of_epipoles(arr)
    x = ji.decide_chiral_joint_image(arr, e)
    assert not x.inside and "line" in x.certificate and ji.check_chiral_answer(arr, e, x)
    line = x.certificate["line"]
    fake = replace(x, certificate={"line": {"gordan": {lab: 0 for lab in line["gordan"]},
                                            "candidate_rays_in_K": []}})
    assert not ji.check_chiral_answer(arr, e, fake)
    neg = replace(x, certificate={"line": dict(line, gordan={lab: -v for lab, v in line["gordan"].items()})})
    assert not ji.check_chiral_answer(arr, e, neg) or all(v == 0 for v in line["gordan"].values())
    # the same line certificate for the stereo pair, whose preimage line of e does meet D_A: rejected
    st_ = c4.stereo_pair()
    e2 = ji.point_of_epipoles(st_)
    assert ji.decide_chiral_joint_image(st_, e2).inside
    assert not ji.check_chiral_answer(st_, e2, replace(x, certificate={"line": {"gordan": {"n_1": 1, "n_2": 1},
                                                                               "candidate_rays_in_K": []}}))


def test_chiral_answer_other_routes():
    arr = c4.lemma_1_counterexample()
    q = Vector([0, 0, 1, 0])     # the exceptional point at infinity: unique preimage, outside D_A
    p = ji.phi(arr, q)
    x = ji.decide_chiral_joint_image(arr, p)
    assert not x.inside and "preimage" in x.certificate and ji.check_chiral_answer(arr, p, x)
    c = x.certificate
    assert not ji.check_chiral_answer(arr, p, replace(x, certificate=dict(c, preimage=Vector([0, 0, 0, 0]))))
    assert not ji.check_chiral_answer(arr, p, replace(x, certificate=dict(c, preimage=Vector([0, 0, 1, 1]))))
    flipped = {"s=+1": c["definition_1"]["s=-1"], "s=-1": c["definition_1"]["s=+1"]}
    if flipped != c["definition_1"]:
        assert ji.check_chiral_answer(arr, p, replace(x, certificate=dict(c, definition_1=flipped))) == \
            dm.check_membership_certificate(q, arr, flipped)
    qi = Vector([1, 2, 3, 1])
    pi = ji.phi(arr, qi)
    xi = ji.decide_chiral_joint_image(arr, pi)
    assert ji.check_chiral_answer(arr, pi, xi) == xi.inside or not xi.inside
    if xi.inside:
        assert not ji.check_chiral_answer(arr, pi, replace(xi, lambdas=Vector([1, 0, 1])))
    with pytest.raises(CertificateFormatError):
        ji.check_chiral_answer(arr, p, replace(x, certificate={"nonsense": 1}))


def test_chiral_closure_certificate_checker():
    arr = c4.e0_mixed()
    a = Vector([-2, 0, 1])
    p = ji.E_point(arr, 1, arr[1].G @ a)
    cx = ji.decide_chiral_closure(arr, p)
    assert not cx.inside and ji.check_chiral_closure_certificate(arr, p, cx.certificate)
    c = cx.certificate
    # b_j saying "not in E_j" with the camera j itself, or a camera whose image is the epipole
    for j in (0, 1):  # certificate keys count cameras from 0: b_j is cameras[j]
        b = c.get(f"b{j}")
        if b is not None:
            bad = dict(c, **{f"b{j}": {"not_in_E": {"camera": j}}})
            assert not ji.check_chiral_closure_certificate(arr, p, bad)
    assert not ji.check_chiral_closure_certificate(arr, p, dict(c, b1={"not_in_E": {"camera": 0}}))
    missing = {k: v for k, v in c.items() if k != "b1"}
    assert not ji.check_chiral_closure_certificate(arr, p, missing)
    b2 = c["b1"]
    t = b2["tangent_cone_infeasible"]
    zero = SimpleNamespace(y_strict=Vector([0]), y_nonstrict=Vector([0] * len(t["+"].y_nonstrict)),
                           y_equal=Vector([0, 0, 0]))
    assert not ji.check_chiral_closure_certificate(arr, p, dict(c, b1=dict(b2, tangent_cone_infeasible={
        "+": zero, "-": t["-"]})))
    assert not ji.check_chiral_closure_certificate(arr, p, dict(c, b1=dict(b2, tangent_cone_infeasible={
        "+": t["+"]})))


# ---------------------------------------------------------------------------------------------------------------
# Euclidean answers and the reduction of Theorem 6
# ---------------------------------------------------------------------------------------------------------------

def euclidean_rec():
    from exactchiral.chirality.euclidean import euclidean_signed_reconstruction

    for seed in range(40):
        rec = euclidean_signed_reconstruction(RandomSource(seed), m=3, n=3)
        ans = make_euclidean_chiral(rec)
        if ans.possible:
            return rec, ans
    raise AssertionError("no chiral-able Euclidean reconstruction drawn")


def test_euclidean_answer_checker():
    rec, ans = euclidean_rec()
    assert check_euclidean_answer(rec, ans)
    signs = list(ans.camera_signs)
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=signs[:1]))     # was accepted (zip)
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[]))
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[0] + signs[1:]))
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[-s for s in signs]))
    assert not check_euclidean_answer(rec, replace(ans, H=Matrix([[0] * 4] * 4)))
    H2 = ans.H * 2                      # cameras scaled by 1/2: not [R | t] with R in SO(3)
    assert not check_euclidean_answer(rec, replace(ans, H=H2))
    diag = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]])
    assert check_euclidean_answer(rec, replace(ans, H=diag @ ans.H)) == all(
        dm.decide_definition_1(diag @ ans.H @ q, Arrangement([Camera(A.matrix @ (diag @ ans.H).inverse() * s)
                                                              for A, s in zip(rec.cameras, signs)])).inside
        for q in rec.points)
    assert not check_euclidean_answer(rec, replace(ans, possible=False))
    with pytest.raises(CertificateFormatError):
        check_euclidean_answer(rec, replace(ans, camera_signs=[True] * len(signs)))


def test_reduction_at_detects_a_wrong_reduction(monkeypatch):
    rec = sign_reconstruction(chiral_rec()).signed
    hs = [Vector(h) for h in ([0, 0, 0, 1], [1, 2, 3, 4], [0, 0, 1, 0], [-1, 0, 0, 5], [1, 1, 1, -3])]
    assert all(check_reduction_at(rec, h) for h in hs)
    from exactchiral.chirality import cheiral

    real = cheiral.in_printed_S
    monkeypatch.setattr(cheiral, "in_printed_S", lambda r, h, which: real(r, h, 3 - which))
    assert not all(check_reduction_at(rec, h) for h in hs)


# ---------------------------------------------------------------------------------------------------------------
# the epipolar segment
# ---------------------------------------------------------------------------------------------------------------

def _with_arc(arcs, k, **kw):
    out = list(arcs)
    out[k] = replace(out[k], **kw)
    return out


def test_epipolar_segment_checker():
    arr = c4.example_2()
    p1 = [-4, 0, 1]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    assert es.check_epipolar_segment(arr[0], arr[1], p1, seg)
    (cl,) = seg.closure
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=_with_arc(seg.closure, 0,
                                                                                              closed=(False, True))))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[]))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, matches=seg.closure))   # e_21 is no match
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, open=seg.matches))
    s = cl.start.s
    moved = replace(cl.start, s=es.QNum(s.a + Fraction(1, 10 ** 12)) if s is not None else es.QNum(Fraction(0)))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[replace(cl, start=moved)]))
    line = es.Arc("line", None, None, (True, True), True)
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[line]))
    other = es.chiral_epipolar_segment(arr[0], arr[1], [1, 2, 1])
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, other)
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, v=seg.o))
    with pytest.raises(CertificateFormatError):
        es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure="everything"))
    with pytest.raises(CertificateFormatError):
        es.check_epipolar_segment(arr[0], arr[1], p1, seg.to_json())


def test_epipolar_segment_checker_on_random_pairs():
    from exactchiral import generate as gen
    from exactchiral.errors import PointError

    n = 0
    for i in range(12):
        src = RandomSource(300 + i)
        arr = gen.arrangement(src, m=2, height=4)
        if src.boolean():
            arr = gen.facing(src, arr, height=4)[0]
        p1 = gen.integer_vector(src, 3, 4)
        try:
            seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
        except PointError:
            continue
        assert es.check_epipolar_segment(arr[0], arr[1], p1, seg)
        if seg.closure and seg.closure[0].kind == "arc":
            a = seg.closure[0]
            bad = replace(seg, closure=[replace(a, closed=(not a.closed[0], a.closed[1]))] + seg.closure[1:])
            assert not es.check_epipolar_segment(arr[0], arr[1], p1, bad)
        n += 1
    assert n >= 8


def test_indices_exactly_one_past_the_end_are_another_instance():
    """An index equal to the number of cameras / points names another instance: rejected, never an IndexError."""
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    rec = Reconstruction(arr, [[0, 0, 1, 1], [0, 0, 3, 1]])
    m, n = rec.m, rec.n
    for cert in ((m, 1, 0, 1), (0, m, 0, 1), (0, 1, n, 1), (0, 1, 0, n)):
        assert not check_signing_certificate(rec, cert)
        assert not certify.check_no(arr, rec.points, {"unsignable": cert})
    st_ = c4.stereo_pair()
    p = ji.E_point(st_, 1, [1, 2, 3])
    w = ji.decide_chiral_closure(st_, p).witness
    assert not ji.check_chiral_closure_witness(st_, p, dict(w, j=st_.m))
    pe = ji.E_point(c4.lemma_1_counterexample(), 0, [1, 2, 3])
    arr3 = c4.lemma_1_counterexample()
    out = ji.decide_joint_image(arr3, pe)
    assert not ji.check_joint_image_answer(arr3, pe, replace(out, certificate=dict(out.certificate, camera=arr3.m)))
    ex = c4.e0_mixed()
    pm = ji.E_point(ex, 1, ex[1].G @ Vector([-2, 0, 1]))
    cm = ji.decide_chiral_closure(ex, pm).certificate
    assert not ji.check_chiral_closure_certificate(ex, pm, dict(cm, b1={"not_in_E": {"camera": ex.m}}))


def test_signing_certificate_is_symmetric():
    """(i, j, k, l) and its swaps i <-> j, k <-> l state the same inequality: all accepted (index 0 included)."""
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])
    rec = Reconstruction(arr, [[0, 0, 1, 1], [0, 0, 3, 1]])
    i, j, k, l = sign_reconstruction(rec).certificate
    for cert in ((i, j, k, l), (j, i, k, l), (i, j, l, k), (j, i, l, k)):
        assert check_signing_certificate(rec, cert) and certify.check_no(arr, rec.points, {"unsignable": cert})


def test_euclidean_answer_with_a_sign_step():
    """The twisted pair H_3 needs the sign step sign(det U) = -1 on camera 2: accepted with it, rejected without."""
    from exactchiral.chirality.euclidean import euclidean_signed_reconstruction

    rec = euclidean_signed_reconstruction(RandomSource(1), m=2, n=3)
    ans = make_euclidean_chiral(rec)
    assert ans.possible and ans.choice == "H_3" and list(ans.camera_signs) == [1, -1]
    assert check_euclidean_answer(rec, ans)
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[1, 1]))
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[1, -2]))
    assert not check_euclidean_answer(rec, replace(ans, camera_signs=[-1, -1]))


def test_eps_for_contract():
    """eps_for(values, slopes): the largest eps_0 <= 1 (halving the first root) with values + eps slopes > 0 on
    (0, eps_0], for values >= 0 whose zeros have positive slopes."""
    F_ = fmpq
    assert dm.eps_for([F_(0)], [F_(1)]) == 1
    assert dm.eps_for([F_(1)], [F_(-1)]) == F_(1, 2)
    assert dm.eps_for([F_(3)], [F_(-1)]) == 1
    assert dm.eps_for([F_(1), F_(2)], [F_(-4), F_(-1)]) == F_(1, 8)
    assert dm.eps_for([F_(2), F_(0)], [F_(-1), F_(5)]) == 1
    assert dm.eps_for([F_(1, 2)], [F_(-3)]) == F_(1, 12)
    assert dm.eps_for([F_(2)], [F_(0)]) == 1
    for vals, slopes in (([F_(1), F_(0)], [F_(-3), F_(2)]), ([F_(5, 7)], [F_(-2, 3)])):
        e = dm.eps_for(vals, slopes)
        assert 0 < e <= 1 and all(v + e * s > 0 for v, s in zip(vals, slopes))


def test_definition_1_witness_for_an_outside_point_is_rejected():
    """q = (1, 0, -1, 1) has n_1(q) < 0 for s = +1: a segment that turns positive later is no witness."""
    q = Vector([1, 0, -1, 1])
    assert not dm.decide_definition_1(q, ARR).inside
    assert not dm.check_membership_witness(q, ARR, {"s": 1, "d": [0, 0, 2, 0], "eps": 1})
    inside = Vector([1, 1, 2, 1])
    assert dm.check_membership_witness(inside, ARR, {"s": 1, "d": [0, 0, 0, 0], "eps": fmpq(1, 3)})
    assert not dm.check_membership_witness(inside, ARR, {"s": 1, "d": [0, 0, 0, 0], "eps": 0})


def points_certificate_instance():
    """Ours: c_1 = 0, c_2 = e_1, c_3 = e_2 with q_1 = -(c_1 + c_2) and q_2 = c_1 + c_3 in front of every camera
    (all n_i^T q_k = 1): h^T q_1 = -(h^T c_1 + h^T c_2) < 0 kills T_1, h^T q_2 > 0 kills T_2, so both Motzkin
    certificates use a point row (unlike the collinear instance, whose certificates use the centres alone)."""
    from exactchiral.geometry import camera_from_ray

    arr = Arrangement([camera_from_ray((-1, 1, 1, 0), (0, 0, 0)), camera_from_ray((1, 3, 0, -1), (1, 0, 0)),
                       camera_from_ray((-3, -1, 0, 1), (0, 1, 0))])
    return Reconstruction(arr, [[-1, 0, 0, -2], [0, 1, 0, 2]])


def test_check_no_with_point_rows():
    rec = points_certificate_instance()
    ans = make_chiral(rec)
    cert = ans.certificate
    assert not ans.possible and any(cert["T1"].y_nonstrict) and any(cert["T2"].y_nonstrict)
    assert certify.check_no(rec.cameras, rec.points, cert)
    # the checker's own centres must be the instance's: scaling one point or another camera breaks it
    assert not certify.check_no(rec.cameras, [rec.points[0] * 2, rec.points[1]], cert)
    moved = Reconstruction(Arrangement([rec.cameras[0], rec.cameras[1], Camera(rec.cameras[2].matrix * 3)]),
                           rec.points)
    assert certify.check_no(moved.cameras, moved.points, cert)      # a camera's scale changes no centre
    for which in ("T1", "T2"):
        c = cert[which]
        half = SimpleNamespace(y_strict=c.y_strict, y_nonstrict=Vector([v * 2 for v in c.y_nonstrict]),
                               y_equal=c.y_equal)
        assert not certify.check_no(rec.cameras, rec.points, dict(cert, **{which: half}))
        nopt = SimpleNamespace(y_strict=c.y_strict, y_nonstrict=Vector([0, 0]), y_equal=c.y_equal)
        assert not certify.check_no(rec.cameras, rec.points, dict(cert, **{which: nopt}))
    assert not certify.check_no(rec.cameras, rec.points, dict(cert, T1=cert["T2"], T2=cert["T1"]))


def _orthogonal_to(v, base):
    """base minus a multiple of a coordinate vector, so that h^T v = 0 (v != 0)."""
    k = next(i for i in range(4) if v[i] != 0)
    h = list(base)
    h[k] -= Vector(base).dot(v) / v[k]
    return Vector(h)


def test_reduction_at_on_the_boundaries():
    """h on the boundaries of the sets: h^T c_1 = 0 (tau undefined), h^T c_2 = 0, h^T q_1 = 0 — the reduction
    "h in S_j iff tau h in T_j" holds there too, and check_reduction_at says so."""
    for rec in (sign_reconstruction(chiral_rec(s)).signed for s in range(3)):
        base = Vector([1, 2, 3, 4])
        hs = [_orthogonal_to(rec.cameras.centers[0], base), _orthogonal_to(rec.cameras.centers[1], base),
              _orthogonal_to(rec.points[0], base), _orthogonal_to(rec.points[0], Vector([-3, 1, 0, 2]))]
        for h in hs:
            assert check_reduction_at(rec, h), h
        ans = make_chiral(rec)
        assert check_reduction_at(rec, ans.h)
        assert check_reduction_at(rec, _orthogonal_to(rec.points[0], ans.h))
