"""Seed 000's questions: the chiral domain, signed and chiral reconstructions, the chiral joint image, the
epipolar segment, Euclidean reconstructions."""

from __future__ import annotations

from ..errors import ExactChiralError, field_name
from ..geometry import Arrangement, Camera
from . import question


def cameras_of(inst) -> list:
    """The instance's cameras; a matrix that is not a camera is refused naming its field (``cameras[2] (A_3)
    has rank 2 ...``)."""
    cams = []
    for i, M in enumerate(inst["cameras"]):
        try:
            cams.append(Camera(M))
        except ExactChiralError as e:
            raise type(e)(f"{field_name('cameras', i, 'A')}: {e}") from None
    return cams


def _arrangement(inst) -> Arrangement:
    return Arrangement(cameras_of(inst))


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
          "Is each point in the chiral domain D_A?  Exact batch verdicts (a filtered predicate with exact fallback, "
          "re-checked by exact integer signs); with --certificates, seed 000 Definition 1 decided per point with a "
          "witness or certificate each, every one re-verified", options=("certificates",))
def _in_domain(inst, certificates: bool = False):
    if certificates:
        return _in_domain_certified(inst)
    return _in_domain_batch(inst)


def _in_domain_certified(inst):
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
    return {"answer": answers, "witness": witnesses, "certificate": certs, "checked": checked,
            "extra": {"method": "definition-1"}}


def _points_for_batch(pts) -> tuple:
    """(float64 values, exact_point function or None, integer rows) of the instance's points: a
    :class:`~exactchiral.io.PointArray` (large files) as parsed, a list of exact vectors converted here."""
    import numpy as np
    from fractions import Fraction
    from math import lcm

    from ..io import PointArray

    if isinstance(pts, PointArray):
        return pts.values, pts.exact, pts.integer_rows()
    exact = [tuple(Fraction(int(x.p), int(x.q)) for x in q) for q in pts]
    vals = np.array([[float(x) for x in q] for q in exact], dtype=float).reshape(len(exact), 4)
    rows = []
    for q in exact:
        d = 1
        for x in q:
            d = lcm(d, x.denominator)
        rows.append([x.numerator * (d // x.denominator) for x in q])
    return vals, (lambda k: exact[k]), rows


def recheck_domain_batch(cameras, int_rows: list, inside: list) -> bool:
    """Independent re-check of batch verdicts (plain integers and one flint integer matrix product; no float, no
    filter): the forms n_i = det(G_i) (A_i)_{3,.} and n_inf = e_4 are rebuilt from the camera matrices; for a
    nonempty D_A (decided with its own re-checked witness or Gordan certificate) q is in D_A iff all l(q) >= 0 or
    all <= 0 (seed 000 Theorem 1 / Remark 4 with D_A != {}, ERRATA E1); for an empty D_A every verdict is False."""
    from fractions import Fraction
    from math import lcm

    from flint import fmpz_mat

    from ..chirality.domain import check_emptiness_answer, nonempty

    cols = []
    for A in cameras:
        M = [[Fraction(int(x.p), int(x.q)) for x in A.matrix.row(r)] for r in range(3)]
        g = [row[:3] for row in M]
        det = (g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1]) - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
               + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0]))
        n = [det * x for x in M[2]]
        d = 1
        for x in n:
            d = lcm(d, x.denominator)
        cols.append([x.numerator * (d // x.denominator) for x in n])
    cols.append([0, 0, 0, 1])
    arr = Arrangement(list(cameras))
    emptiness = nonempty(arr)
    if not check_emptiness_answer(arr, emptiness):
        return False
    if not emptiness.nonempty:
        return not any(inside)
    N = fmpz_mat([[c[i] for c in cols] for i in range(4)])
    k = len(cols)
    block = 200_000
    for lo in range(0, len(int_rows), block):
        vals = (fmpz_mat(int_rows[lo:lo + block]) * N).entries()
        for t in range(len(vals) // k):
            row = vals[t * k:(t + 1) * k]
            ok = all(v >= 0 for v in row) or all(v <= 0 for v in row)
            if ok != bool(inside[lo + t]):
                return False
    return True


def _in_domain_batch(inst):
    from ..chirality.membership import members

    cams = cameras_of(inst)
    arr = Arrangement(cams)
    vals, exact_point, rows = _points_for_batch(inst["points"])
    batch = members(vals, arr, exact_point=exact_point)
    answers = [bool(x) for x in batch.inside]
    return {"answer": answers, "witness": None, "certificate": None,
            "checked": recheck_domain_batch(cams, rows, answers),
            "extra": {"method": "batch", "exact": True, "domain_nonempty": batch.domain_nonempty,
                      "signs_by_stage": batch.stages, "points_past_the_float_filter": batch.fallback_points}}


def _reconstruction(inst):
    """(A, Q) for any rank-3 cameras (det G = 0 allowed: issue 17) with distinct centres; a point on a principal
    plane is an error naming the point and the camera."""
    from ..chirality.reconstruction import ProjectiveReconstruction

    return ProjectiveReconstruction(cameras_of(inst), inst["points"])


@question("signed", ("cameras", "points"),
          "Can the projective reconstruction be signed (seed 000 Definition 6 / Lemma 5)?  Any rank-3 cameras: "
          "sigma_ik = sign(n_i^T q_k) for finite ones, sign(w_ik) for det G_i = 0")
def _signed(inst):
    """Both answers are re-checked by :mod:`exactchiral.chirality.certify` (Fraction-only, from the file's cameras
    and points): the signed points are +-q_k with sign(w_ik) constant in k, or the four indices' sign products
    differ."""
    from ..chirality import certify
    from ..chirality.reconstruction import sign_reconstruction

    rec = _reconstruction(inst)
    sa = sign_reconstruction(rec)
    if sa.signable:
        return {"answer": True, "witness": {"points": sa.signed.points, "flipped": list(sa.flips),
                                            "sigma": sa.signed.signs()},
                "checked": certify.check_signed(inst["cameras"], inst["points"], sa.signed.points)}
    return {"answer": False, "certificate": {"i_j_k_l": list(sa.certificate)},
            "checked": certify.check_unsignable(inst["cameras"], inst["points"], sa.certificate)}


@question("chiral-reconstruction", ("cameras", "points"),
          "Can the projective reconstruction be made chiral by a homography H, and by which? (seed 000 Theorem 6; "
          "any rank-3 cameras, det G = 0 allowed; witness.H with the transformed cameras and points; certificate: "
          "Motzkin vectors or unsignability)")
def _chiral(inst):
    from ..chirality import certify
    from ..chirality.cheiral import make_chiral

    rec = _reconstruction(inst)
    ans = make_chiral(rec)
    if ans.possible:
        return {"answer": True, "witness": {"H": ans.H, "h": ans.h, "delta": ans.delta,
                                            "cameras": [A.matrix for A in ans.transformed.cameras],
                                            "points": ans.transformed.points,
                                            "all_points_finite_and_in_front": ans.strict},
                "checked": certify.check_yes(inst["cameras"], inst["points"], ans.H) if ans.strict else False}
    return {"answer": False, "certificate": ans.certificate,
            "checked": certify.check_no(inst["cameras"], inst["points"], ans.certificate)}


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
    cams = cameras_of(inst)
    seg = chiral_epipolar_segment(cams[i], cams[j], inst["p1"])
    data = seg.to_json()
    return {"answer": data["closure"], "witness": {"matches": data["matches"], "open": data["open"],
                                                   "line": data["line"], "parametrisation": data["parametrisation"]},
            "checked": bool(seg.consistent) and check_epipolar_segment(cams[i], cams[j], inst["p1"], seg)}


def _rational_sqrt(x):
    """The positive rational square root of x, or None when x is not the square of a rational."""
    from flint import fmpq

    x = fmpq(x)
    if x <= 0 or not (x.p.is_square() and x.q.is_square()):
        return None
    return fmpq(x.p.isqrt(), x.q.isqrt())


def euclidean_cameras(inst) -> tuple:
    """The instance's cameras as [R | t] with R in SO(3) exactly, and the scale of each (issue 17).

    A camera may be given as ``lambda [R | t]`` for any rational lambda != 0, or — with the instance key ``"K"``
    (one 3x3 matrix shared by every camera, or one per camera; upper triangular with positive diagonal) — as
    ``lambda K [R | t]``.  K^{-1} A = lambda [R | t] gives lambda^2 = (G G^T)_11 and sign(lambda) = sign(det G).
    The sign is part of the data: seed 000's chirality of a point, sign(n_A^T q) with n_A = det(G) A_3, is the
    same for A and lambda A (n_{lambda A} = lambda^4 n_A), and K has det K > 0 and third row (0, 0, k_33 > 0),
    so every answer for lambda K [R | t] is the answer for [R | t]; the scales are returned with the answer
    (``camera_scales``), and a matrix that is no such multiple is an error naming its field."""
    from ..chirality.euclidean import is_rotation
    from ..errors import CameraError
    from ..numbers import Matrix

    mats = inst["cameras"]
    Ks = inst.get("K")
    if Ks is not None and not isinstance(Ks, list):
        Ks = [Ks] * len(mats)
    out, scales = [], []
    for i, M in enumerate(mats):
        name = field_name("cameras", i, "A")
        if Ks is not None:
            K = Ks[i]
            kname = "K" if not isinstance(inst["K"], list) else f"K[{i}]"
            if any(K[r, c] != 0 for r in range(3) for c in range(r)) or any(K[d, d] <= 0 for d in range(3)):
                raise CameraError(f"{kname}: a calibration matrix is upper triangular with a positive diagonal")
            M = K.inverse() @ M
        G = Matrix([[M[r, c] for c in range(3)] for r in range(3)])
        lam = _rational_sqrt((G @ G.T)[0, 0])
        if lam is None or G.det() == 0:
            raise CameraError(f"{name}: not a rational multiple of [R | t] with R in SO(3)"
                              + (" after K^-1" if Ks is not None else ""))
        if G.det() < 0:
            lam = -lam
        R = G / lam
        if not is_rotation(R):
            raise CameraError(f"{name}: {'K^-1 A' if Ks is not None else 'A'} = lambda [R | t] needs R R^T = I and "
                              "det R = 1 exactly (seed 000 §5.2)")
        out.append(Camera(M / lam))
        scales.append(lam)
    return out, scales


@question("euclidean-chiral-reconstruction", ("cameras", "points"),
          "Can this Euclidean reconstruction (cameras lambda [R | t], or lambda K [R | t] with the key K; R in SO(3) "
          "exactly) be made chiral by a Euclidean-preserving homography, and by which (the twisted-pair / reflection "
          "choice)? (seed 000 §5.2)", optional=("K",))
def _euclidean(inst):
    from ..chirality.euclidean import check_euclidean_answer, make_euclidean_chiral, require_euclidean
    from ..chirality.reconstruction import Reconstruction

    cams, scales = euclidean_cameras(inst)
    rec = Reconstruction(Arrangement(cams), inst["points"])
    require_euclidean(rec.cameras)
    ans = make_euclidean_chiral(rec)
    extra = {"camera_scales": scales, "euclidean_cameras": [A.matrix for A in cams]}
    if ans.possible:
        return {"answer": True, "witness": {"choice": ans.choice, "description": ans.description, "H": ans.H,
                                            "camera_signs": ans.camera_signs,
                                            "cameras": [A.matrix for A in ans.transformed.cameras],
                                            "points": ans.transformed.points},
                "checked": check_euclidean_answer(rec, ans), "extra": extra}
    # a "no": every admissible choice fails at a point with a Definition 1 certificate (re-checked there)
    return {"answer": False, "certificate": ans.certificate, "checked": _check_euclidean_no(rec, ans),
            "extra": extra}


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
