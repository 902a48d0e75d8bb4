"""Seed 000's questions: the chiral domain, signed and chiral reconstructions, the chiral joint image, the
epipolar segment, Euclidean reconstructions."""

from __future__ import annotations

from ..geometry import Arrangement, Camera
from . import question


def _arrangement(inst) -> Arrangement:
    return Arrangement([Camera(M) for M in inst["cameras"]])


@question("chiral-domain-nonempty", ("cameras",),
          "Is the chiral domain D_A nonempty? (seed 000 Theorem 2; witness: a finite point in front of every "
          "camera; certificate: Gordan y >= 0, N y = 0)")
def _nonempty(inst):
    from ..chirality.domain import check_emptiness_answer, nonempty

    arr = _arrangement(inst)
    ans = nonempty(arr)
    return {"answer": ans.nonempty, "witness": {"q": ans.witness} if ans.nonempty else None,
            "certificate": None if ans.nonempty else {"gordan_y": ans.certificate},
            "checked": check_emptiness_answer(arr, ans)}


@question("in-chiral-domain", ("cameras", "points"),
          "Is each point in the chiral domain D_A (seed 000 Definition 1, decided directly)?")
def _in_domain(inst):
    from ..chirality.domain import check_membership_certificate, check_membership_witness, decide_definition_1

    arr = _arrangement(inst)
    answers, witnesses, certs, checked = [], [], [], True
    for q in inst["points"]:
        m = decide_definition_1(q, arr)
        answers.append(m.inside)
        witnesses.append(m.witness)
        certs.append(m.certificate)
        checked = checked and (check_membership_witness(q, arr, m.witness) if m.inside
                               else check_membership_certificate(q, arr, m.certificate))
    return {"answer": answers, "witness": witnesses, "certificate": certs, "checked": checked}


@question("signed", ("cameras", "points"),
          "Can the projective reconstruction be signed (seed 000 Definition 6 / Lemma 5)?")
def _signed(inst):
    from ..chirality.reconstruction import Reconstruction, check_signing_certificate, sign_reconstruction

    rec = Reconstruction(_arrangement(inst), inst["points"])
    sa = sign_reconstruction(rec)
    if sa.signable:
        ok = sa.signed.is_signed() and all(p == q or p == -q for p, q in zip(sa.signed.points, rec.points))
        return {"answer": True, "witness": {"points": sa.signed.points, "flipped": list(sa.flips),
                                            "sigma": sa.signed.signs()}, "checked": ok}
    return {"answer": False, "certificate": {"i_j_k_l": list(sa.certificate)},
            "checked": check_signing_certificate(rec, sa.certificate)}


@question("chiral-reconstruction", ("cameras", "points"),
          "Can the projective reconstruction be made chiral by a homography H, and by which? (seed 000 Theorem 6; "
          "witness.H with the transformed cameras and points; certificate: Motzkin vectors or unsignability)")
def _chiral(inst):
    from ..chirality import certify
    from ..chirality.cheiral import make_chiral
    from ..chirality.reconstruction import Reconstruction

    rec = Reconstruction(_arrangement(inst), inst["points"])
    ans = make_chiral(rec)
    if ans.possible:
        return {"answer": True, "witness": {"H": ans.H, "h": ans.h, "delta": ans.delta,
                                            "cameras": [A.matrix for A in ans.transformed.cameras],
                                            "points": ans.transformed.points,
                                            "all_points_finite_and_in_front": ans.strict},
                "checked": certify.check_yes(rec.cameras, rec.points, ans.H) if ans.strict else False}
    return {"answer": False, "certificate": ans.certificate,
            "checked": certify.check_no(rec.cameras, rec.points, ans.certificate)}


@question("chiral-joint-image", ("cameras", "image_points"),
          "Is each correspondence in the chiral joint image X_A (an exact preimage in D_A), in its closure, and in "
          "closure(J_A) ∩ C_A? (seed 000 §4; the last two differ exactly on the E_A points and the exceptional "
          "points of ERRATA E10)")
def _chiral_joint_image(inst):
    from ..chirality import joint_image as ji

    arr = _arrangement(inst)
    answers, witnesses, certs, in_closure, in_jc, checked = [], [], [], [], [], True
    for corr in inst["image_points"]:
        xa = ji.decide_chiral_joint_image(arr, corr)
        cl = ji.decide_chiral_closure(arr, corr)
        answers.append(xa.inside)
        witnesses.append({"preimage": xa.preimage, "definition_1": xa.domain_witness} if xa.inside else None)
        certs.append(None if xa.inside else xa.certificate)
        in_closure.append(cl.inside)
        jc = ji.decide_joint_image_closure(arr, corr).inside and ji.in_C(arr, corr)[0]
        in_jc.append(jc)
        checked = checked and ji.check_chiral_answer(arr, corr, xa) and (
            ji.check_chiral_closure_witness(arr, corr, cl.witness) if cl.inside
            else ji.check_chiral_closure_certificate(arr, corr, cl.certificate))
    return {"answer": answers, "witness": witnesses, "certificate": certs, "checked": checked,
            "extra": {"in_closure": in_closure, "in_joint_image_closure_and_C": in_jc}}


@question("epipolar-segment", ("cameras", "p1"),
          "The exact part of the epipolar line of p1 in image j that can hold chiral matches, as arcs with exact "
          "endpoints (seed 000 Example 2, Figs. 6-7); `pair` selects (i, j), default (0, 1)")
def _epipolar_segment(inst):
    from ..chirality.epipolar_segment import check_epipolar_segment, chiral_epipolar_segment

    i, j = inst.get("pair", (0, 1))
    cams = [Camera(M) for M in inst["cameras"]]
    seg = chiral_epipolar_segment(cams[i], cams[j], inst["p1"])
    data = seg.to_json()
    return {"answer": data["closure"], "witness": {"matches": data["matches"], "open": data["open"],
                                                   "line": data["line"], "parametrisation": data["parametrisation"]},
            "checked": bool(seg.consistent) and check_epipolar_segment(cams[i], cams[j], inst["p1"], seg)}


@question("euclidean-chiral-reconstruction", ("cameras", "points"),
          "Can this Euclidean reconstruction (cameras [R | t], R in SO(3)) be made chiral by a Euclidean-preserving "
          "homography, and by which (the twisted-pair / reflection choice)? (seed 000 §5.2)")
def _euclidean(inst):
    from ..chirality.euclidean import check_euclidean_answer, make_euclidean_chiral, require_euclidean
    from ..chirality.reconstruction import Reconstruction

    rec = Reconstruction(_arrangement(inst), inst["points"])
    require_euclidean(rec.cameras)
    ans = make_euclidean_chiral(rec)
    if ans.possible:
        return {"answer": True, "witness": {"choice": ans.choice, "description": ans.description, "H": ans.H,
                                            "camera_signs": ans.camera_signs,
                                            "cameras": [A.matrix for A in ans.transformed.cameras],
                                            "points": ans.transformed.points},
                "checked": check_euclidean_answer(rec, ans)}
    # a "no": every admissible choice fails at a point with a Definition 1 certificate (re-checked there)
    return {"answer": False, "certificate": ans.certificate, "checked": _check_euclidean_no(rec, ans)}


def _check_euclidean_no(rec, ans) -> bool:
    """Rebuild every admissible choice (58)-(61) from the instance (signing, normalisation A_1 = [I | 0]) and
    re-check that choice's failing point with its Definition 1 certificate; Lemma 9 says no other
    Euclidean-preserving homography exists."""
    from ..chirality.domain import check_membership_certificate
    from ..chirality.euclidean import admissible_choices, normalise
    from ..chirality.reconstruction import check_signing_certificate, sign_reconstruction

    cert = ans.certificate or {}
    if "unsignable" in cert:
        return check_signing_certificate(rec, cert["unsignable"])
    sa = sign_reconstruction(rec)
    if not sa.signable:
        return False
    rn = normalise(sa.signed).reconstruction
    fails = cert.get("choices", {})
    choices = admissible_choices(rn)
    for ch in choices:
        f = fails.get(ch.name)
        if f is None:
            return False
        arr = Arrangement([Camera(A.matrix @ ch.H_inv) for A in rn.cameras])
        q = ch.H @ rn.points[f["point"]]
        if not check_membership_certificate(q, arr, f["definition_1_certificate"]):
            return False
    return bool(choices)
