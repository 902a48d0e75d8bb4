"""Reconstructions with any rank-3 cameras (issue 17 items 1 and 3): cameras with det G = 0 in the given frame.

Instances are reconstructions seen in random projective frames that send one to three cameras (all of them when
their centres are coplanar) to infinity, and affine cameras (every centre at infinity).  Every answer is
re-checked twice: by the Fraction-only checker of :mod:`exactchiral.chirality.certify`, and here by sympy from the
instance alone (a "yes": A H^{-1} finite and every H q_k finite with positive depth; a "no": the answer of a finite
frame (A G^{-1}, G Q), which seed 000's finite construction decides).  On finite cameras the general signs and
centres are seed 000's, recomputed here from det G and the normalised centre.
"""

import json
import subprocess
from fractions import Fraction
import sys
from itertools import product
from pathlib import Path

import pytest
import sympy as sp

from exactchiral.check import ask
from exactchiral.chirality import certify
from exactchiral.chirality.cheiral import make_chiral, theorem_6_systems
from exactchiral.chirality.general_cameras import (FAMILIES, depth_sign_after, finite_frame,
                                                   reconstruction_at_infinity, singular_camera)
from exactchiral.chirality.reconstruction import ProjectiveReconstruction, Reconstruction, sign_reconstruction
from exactchiral.chirality.scenes import random_reconstruction, reconstruction_from_scene, signed_reconstruction
from exactchiral.errors import ArrangementError, CertificateFormatError, InputError, PointError
from exactchiral.generate import GenerationFailed, RandomSource
from exactchiral.geometry import Camera
from exactchiral.io import dump_instance, parse_instance
from exactchiral.numbers import Matrix, Vector
from exactchiral.search import TARGETS, load_targets, search
from exactchiral.search.codec import decode, encode

ROOT = Path(__file__).resolve().parents[1]
THREE = "chiral-domain/three-view-signed-is-chiral/any-rank-3-cameras"
TWO = "chiral-domain/two-view-signed-is-chiral/any-rank-3-cameras"
KINDS = ("generic", "collinear", "center-on-principal-plane", "parallel-principal-planes")

# three affine cameras with collinear centres at infinity and one point: signed, never chiral (the search's
# shrunk hit of THREE, seed 0); the strict rows sigma_i o_i sum to zero
AFFINE_NO = {"cameras": [[[0, 0, -1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], [[0, 0, 1, 0], [-1, 0, 0, 0], [0, 0, 0, 1]],
                         [[0, 0, -1, 0], [-1, 1, 0, 0], [0, 0, 0, 1]]], "points": [[0, 0, 0, 1]]}


# ---------------------------------------------------------------------------------------------------------------
# independent exact helpers (sympy, from the numbers alone)
# ---------------------------------------------------------------------------------------------------------------

def S(M) -> sp.Matrix:
    rows = M.to_strings() if hasattr(M, "to_strings") else M
    return sp.Matrix([[sp.Rational(str(x)) for x in r] for r in rows])


def V(v) -> sp.Matrix:
    return sp.Matrix([sp.Rational(str(x)) for x in (v.to_strings() if hasattr(v, "to_strings") else v)])


def sgn(x) -> int:
    return int(bool(x > 0)) - int(bool(x < 0))


def cramer(A: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([(-1) ** (i + 1) * A[:, [j for j in range(4) if j != i]].det() for i in range(4)])


def chiral_after(cams, pts, H) -> bool:
    """(A H^{-1}, H Q) has finite cameras and every H q_k finite with positive depth sign(det G' w' x_4)."""
    H = S(H)
    if H.det() == 0:
        return False
    new = [A * H.inv() for A in cams]
    if any(B[:, :3].det() == 0 for B in new):
        return False
    for q in pts:
        x = H * q
        if x[3] == 0 or any(sgn(B[:, :3].det() * (B * x)[2] * x[3]) != 1 for B in new):
            return False
    return True


def seed_000_signs(cams, pts) -> list:
    """sigma_ik = sign(n_i^T q_k), n_i = det(G_i) A_i3 (seed 000, finite cameras)."""
    return [[sgn(A[:, :3].det() * (A[2, :] * q)[0]) for q in pts] for A in cams]


def sympy_instance(rec):
    return [S(A.matrix) for A in rec.cameras], [V(q) for q in rec.points]


# ---------------------------------------------------------------------------------------------------------------
# the instances: random projective frames with cameras at infinity
# ---------------------------------------------------------------------------------------------------------------

def _draw(seed: int):
    src = RandomSource(f"rank3|{seed}")
    family = FAMILIES[seed % len(FAMILIES)]
    m = 2 + seed % 3 if family != "affine" else 2 + seed % 4
    try:
        rec = reconstruction_at_infinity(src, m=m, n=1 + seed % 5, family=family, kind=KINDS[seed % len(KINDS)])
        return family, rec, finite_frame(src, rec)
    except GenerationFailed:
        return None


INSTANCES = [x for x in (_draw(s) for s in range(44)) if x is not None]


def test_the_frames_have_cameras_at_infinity_and_reach_every_family():
    assert len(INSTANCES) >= 36
    assert {f for f, _, _ in INSTANCES} == set(FAMILIES)
    for family, rec, _ in INSTANCES:
        inf = rec.infinite_cameras
        assert inf, "a generated frame with no camera at infinity"
        assert all(S(rec.cameras[i].matrix)[:, :3].det() == 0 for i in inf)
        if family == "affine":
            assert len(inf) == rec.m
    assert any(0 < len(r.infinite_cameras) < r.m for _, r, _ in INSTANCES)  # mixed finite and infinite cameras


def test_every_answer_is_rechecked_and_both_answers_occur():
    seen = {True: 0, False: 0}
    for family, rec, G in INSTANCES:
        cams, pts = sympy_instance(rec)
        ans = make_chiral(rec)
        seen[ans.possible] += 1
        if ans.possible:
            assert ans.strict  # always: the strict version of a feasible system is feasible (cheiral.py)
            assert certify.check_yes(rec.cameras, rec.points, ans.H)
            assert chiral_after(cams, pts, ans.H)
            assert ans.transformed.is_chiral() and ans.transformed.is_finite()
        else:
            assert certify.check_no(rec.cameras, rec.points, ans.certificate)
        if family == "scene":  # a chiral scene in disguise
            assert ans.possible
    assert seen[True] >= 10 and seen[False] >= 8, seen


def test_the_answers_are_those_of_a_finite_frame():
    """Frame invariance: (A, Q) can be made chiral iff (A G^{-1}, G Q) can (seed 000's finite construction
    decides the latter); H works for (A, Q) iff H G^{-1} works for the finite version."""
    for _, rec, G in INSTANCES:
        fin = rec.transformed(G).as_finite()
        assert isinstance(fin, Reconstruction) and not fin.infinite_cameras
        a, b = make_chiral(rec), make_chiral(fin)
        assert a.possible == b.possible
        assert sign_reconstruction(rec).signable == sign_reconstruction(fin).signable
        if a.possible:
            fc, fp = sympy_instance(fin)
            assert chiral_after(fc, fp, a.H @ G.inverse())
            gc, gp = sympy_instance(rec)
            assert chiral_after(gc, gp, b.H @ G)


def test_the_finite_case_agrees_with_seed_000():
    """On finite cameras sigma_ik = e_i sign(w_ik) is sign(n_i^T q_k) and the oriented centres are the normalised
    centres, so Theorem 6's systems, the solver's H and its certificates are seed 000's; and the general class
    answers exactly as seed 000's :class:`Reconstruction` on the same data."""
    makers = (reconstruction_from_scene, signed_reconstruction, random_reconstruction)
    for seed in range(30):
        src = RandomSource(f"rank3-finite|{seed}")
        try:
            rec = makers[seed % 3](src, m=2 + seed % 3, n=1 + seed % 5, kind=KINDS[seed % len(KINDS)])
        except GenerationFailed:
            continue
        gen_rec = rec.general()
        assert type(gen_rec) is ProjectiveReconstruction and not gen_rec.infinite_cameras
        cams, pts = sympy_instance(rec)
        assert gen_rec.sigma_matrix() == rec.sigma_matrix() == seed_000_signs(cams, pts)
        for o, A in zip(gen_rec.oriented_centers, cams):
            c = cramer(A)
            assert V(o) == c / c[3]
        sa, sb = sign_reconstruction(rec), sign_reconstruction(gen_rec)
        assert (sa.signable, sa.flips, sa.certificate) == (sb.signable, sb.flips, sb.certificate)
        if sa.signable:
            assert theorem_6_systems(sa.signed) == theorem_6_systems(sb.signed)
        a, b = make_chiral(rec), make_chiral(gen_rec)
        assert (a.possible, a.H, a.strict, a.system, a.certificate) == (b.possible, b.H, b.strict, b.system,
                                                                        b.certificate)


def test_depth_sign_after_is_the_depth_in_the_new_frame():
    """Seed 000 Lemma 4 for det G = 0 (the claim chiral-domain/any-rank-3-cameras/lemma-4), against sympy."""
    src = RandomSource("rank3-lemma4")
    for _ in range(25):
        A = singular_camera(src)
        H = Matrix([[src.integer(-4, 4) for _ in range(4)] for _ in range(4)])
        if H.det() == 0:
            continue
        q = Vector([src.integer(-5, 5) for _ in range(3)] + [src.choice((-1, 1, 2))])
        B = S(A.matrix) * S(H).inv()
        x = S(H) * V(q)
        expected = sgn(B[:, :3].det() * (B * x)[2] * x[3])
        assert depth_sign_after(A, q, H) == expected


# ---------------------------------------------------------------------------------------------------------------
# the check questions
# ---------------------------------------------------------------------------------------------------------------

def file_of(rec) -> dict:
    return parse_instance(dump_instance(cameras=[A.matrix for A in rec.cameras], points=list(rec.points)))


def test_the_questions_accept_cameras_at_infinity_and_recheck_both_answers():
    seen = {("signed", True): 0, ("signed", False): 0, ("chiral", True): 0, ("chiral", False): 0}
    for _, rec, _ in INSTANCES[:24]:
        inst = file_of(rec)
        cams, pts = [S(M) for M in inst["cameras"]], [V(q) for q in inst["points"]]
        s = json.loads(json.dumps(ask(inst, "signed")))
        assert s["checked"] is True
        w = [[sgn((A[2, :] * q)[0]) for q in pts] for A in cams]
        const = all(len({w[i][k] * w[0][k] for k in range(len(pts))}) == 1 for i in range(len(cams)))
        assert s["answer"] == const
        if s["answer"]:
            signed = [V(q) for q in s["witness"]["points"]]
            assert all(p in (q, -q) for p, q in zip(signed, pts))
            assert all(len({sgn((A[2, :] * p)[0]) for p in signed}) == 1 for A in cams)
        else:
            i, j, k, l = s["certificate"]["i_j_k_l"]
            assert w[i][k] * w[j][k] != w[i][l] * w[j][l]
        seen[("signed", s["answer"])] += 1
        c = json.loads(json.dumps(ask(inst, "chiral-reconstruction")))
        assert c["checked"] is True
        if c["answer"]:
            H = S(c["witness"]["H"])
            assert chiral_after(cams, pts, c["witness"]["H"])
            assert [S(M) for M in c["witness"]["cameras"]] == [A * H.inv() for A in cams]
            assert [V(x) for x in c["witness"]["points"]] == [H * q for q in pts]
        seen[("chiral", c["answer"])] += 1
    assert all(v > 0 for v in seen.values()), seen


def run(*args):
    return subprocess.run([sys.executable, "-m", "exactchiral.cli", *map(str, args)], capture_output=True,
                          text=True, timeout=120, cwd=ROOT)


AFFINE = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]          # centre (0, 0, 1, 0), principal plane at infinity
SINGULAR = [[1, 0, 0, 0], [0, 0, 1, 0], [1, 0, 1, 2]]        # det G = 0, centre (0, 1, 0, 0), plane x + z + 2w = 0
FINITE = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


@pytest.mark.parametrize("data, message", [
    ({"cameras": [FINITE, AFFINE], "points": [[1, 2, 3, 1], [1, 1, 1, 1], [1, 2, 5, 0]]},
     r"points\[2\] \(q_3\) lies on the principal plane of cameras\[1\] \(A_2\): w = \(A_2 q_3\)_3 = 0"),
    ({"cameras": [SINGULAR, FINITE], "points": [[1, 1, 1, 3], [-2, 1, 0, 1]]},
     r"points\[1\] \(q_2\) lies on the principal plane of cameras\[0\] \(A_1\)"),
    ({"cameras": [FINITE, AFFINE], "points": [[1, 1, 1, 1], [0, 0, 1, 0]]},  # the centre of the affine camera
     r"points\[1\] \(q_2\) lies on the principal plane of cameras\[1\] \(A_2\)"),
    ({"cameras": [AFFINE, [[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 0, -1]]], "points": [[1, 1, 1, 1]]},
     r"cameras\[0\] \(A_1\) and cameras\[1\] \(A_2\) have the same centre"),
    ({"cameras": [FINITE, [[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 0]]], "points": [[1, 1, 1, 1]]},
     r"cameras\[1\] \(A_2\): .*rank 2"),
])
@pytest.mark.parametrize("question", ["signed", "chiral-reconstruction"])
def test_bad_reconstructions_are_one_line_errors(tmp_path, data, message, question):
    import re

    f = tmp_path / "bad.json"
    f.write_text(json.dumps(data))
    p = run("check", f, "--question", question)
    assert p.returncode == 2, (p.stdout, p.stderr)
    assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert re.search(message, p.stderr), p.stderr
    with pytest.raises(InputError):
        ask(parse_instance(json.dumps(data)), question)


def test_the_cli_answers_a_reconstruction_with_affine_cameras(tmp_path):
    f = tmp_path / "affine.json"
    f.write_text(json.dumps(AFFINE_NO))
    p = run("check", f, "--question", "chiral-reconstruction", "--json")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["answer"] is False and out["checked"] is True
    yes = {"cameras": [FINITE, AFFINE, SINGULAR], "points": [[1, 1, 1, 1], [2, -1, 3, 1]]}
    f.write_text(json.dumps(yes))
    out = json.loads(run("check", f, "--question", "chiral-reconstruction", "--json").stdout)
    assert out["answer"] is True and out["checked"] is True
    assert chiral_after([S(M) for M in yes["cameras"]], [V(q) for q in yes["points"]], out["witness"]["H"])


# ---------------------------------------------------------------------------------------------------------------
# the independent checker rejects wrong answers on cameras at infinity
# ---------------------------------------------------------------------------------------------------------------

def _yes_and_no():
    yes = next(r for f, r, _ in INSTANCES if f == "scene" and len(r.infinite_cameras) >= 1)
    no = next(r for _, r, _ in INSTANCES if r.is_signed() and not make_chiral(r).possible)
    return yes, no


def test_check_yes_rejects_wrong_homographies():
    yes, _ = _yes_and_no()
    ans = make_chiral(yes)
    A, Q = yes.cameras, yes.points
    assert certify.check_yes(A, Q, ans.H)
    I4 = Matrix([[int(i == j) for j in range(4)] for i in range(4)])
    assert not certify.check_yes(A, Q, I4)  # a given camera at infinity stays so
    flipped = Matrix.from_rows(ans.H.rows()[:3] + [-ans.H.row(3)])  # every depth changes sign
    assert not certify.check_yes(A, Q, flipped)
    c = A[yes.infinite_cameras[0]].cramer_center  # last row orthogonal to an infinite camera's centre
    h = next(v for v in Matrix([list(c)]).nullspace() if Matrix.from_rows(ans.H.rows()[:3] + [v]).det() != 0)
    assert not certify.check_yes(A, Q, Matrix.from_rows(ans.H.rows()[:3] + [h]))
    assert not certify.check_yes(A, Q, Matrix([[0] * 4] * 4))
    with pytest.raises(CertificateFormatError):
        certify.check_yes(A, Q, [[1, 0, 0]])


def test_check_no_rejects_wrong_certificates():
    yes, no = _yes_and_no()
    cert = make_chiral(no).certificate
    assert "T1" in cert and certify.check_no(no.cameras, no.points, cert)
    zero = {k: dict(v, y_strict=[0] * len(v["y_strict"])) if k != "flips" else v for k, v in _plain(cert).items()}
    assert not certify.check_no(no.cameras, no.points, zero)
    assert not certify.check_no(no.cameras, no.points, dict(_plain(cert), flips=[] if cert["flips"] else [0]))
    neg = _plain(cert)
    neg["T1"] = dict(neg["T1"], y_strict=[str(-Fraction(x)) for x in neg["T1"]["y_strict"]])
    assert not certify.check_no(no.cameras, no.points, neg)
    # the same numbers are no certificate for a chiral-able reconstruction with as many cameras and points
    for r in (r for f, r, _ in INSTANCES if f == "scene"):
        sa = sign_reconstruction(r)
        fake = {"flips": list(sa.flips), "T1": {"y_strict": [1] * r.m, "y_nonstrict": [1] * r.n, "y_equal": []},
                "T2": {"y_strict": [1] * r.m, "y_nonstrict": [1] * r.n, "y_equal": []}}
        assert not certify.check_no(r.cameras, r.points, fake)
        assert not any(certify.check_no(r.cameras, r.points, {"unsignable": list(t)})
                       for t in product(range(r.m), range(r.m), range(r.n), range(r.n)))
    # a rank-2 "camera" has a zero strict row: the trivial Motzkin vector must not pass
    rank2 = [[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 0]]
    trivial = {"flips": [], "T1": {"y_strict": [0, 1], "y_nonstrict": [0], "y_equal": []},
               "T2": {"y_strict": [0, 1], "y_nonstrict": [0], "y_equal": []}}
    assert not certify.check_no([FINITE, rank2], [[1, 1, 1, 1]], trivial)


def _plain(cert) -> dict:
    return json.loads(json.dumps({k: (v if k == "flips" else {"y_strict": [str(x) for x in v.y_strict],
                                                              "y_nonstrict": [str(x) for x in v.y_nonstrict],
                                                              "y_equal": [str(x) for x in v.y_equal]})
                                  for k, v in cert.items()}))


def test_the_signing_checkers_reject_wrong_answers():
    for _, rec, _ in INSTANCES[:20]:
        sa = sign_reconstruction(rec)
        A, Q = rec.cameras, rec.points
        if sa.signable:
            assert certify.check_signed(A, Q, sa.signed.points)
            assert certify.check_signed(A, Q, [-q for q in sa.signed.points])  # one global sign: still signed
            assert not certify.check_signed(A, Q, [q * 2 for q in sa.signed.points])  # not the file's +-q_k
            assert not certify.check_signed(A, Q, sa.signed.points[1:])
            assert not any(certify.check_unsignable(A, Q, t)
                           for t in product(range(rec.m), range(rec.m), range(min(rec.n, 2)), range(rec.n)))
            if rec.n > 1:  # flip one point of a signed set: no longer signed
                bad = list(sa.signed.points)
                bad[1] = -bad[1]
                assert not certify.check_signed(A, Q, bad)
        else:
            assert certify.check_unsignable(A, Q, sa.certificate)
            assert not certify.check_signed(A, Q, rec.points)
            i, j, k, l = sa.certificate
            assert not certify.check_unsignable(A, Q, (i, j, k, k))
            assert not certify.check_unsignable(A, Q, (i, j, k, rec.n))  # another instance's index
    with pytest.raises(CertificateFormatError):
        certify.check_unsignable([FINITE], [[1, 1, 1, 1]], (0, 0, 0))
    assert not certify.check_signed([FINITE, AFFINE], [[1, 0, 0, 0]], [[1, 0, 0, 0]])  # w = 0: no reconstruction


# ---------------------------------------------------------------------------------------------------------------
# classes, codec, search targets
# ---------------------------------------------------------------------------------------------------------------

def test_seed_000_reconstructions_still_require_finite_cameras():
    with pytest.raises(ArrangementError):
        Reconstruction([Camera(FINITE), Camera(AFFINE)], [Vector([1, 1, 1, 1])])
    rec = ProjectiveReconstruction([Camera(FINITE), Camera(AFFINE)], [Vector([1, 1, 1, 1])])
    assert rec.infinite_cameras == [1]
    with pytest.raises(ArrangementError):
        rec.as_finite()
    with pytest.raises(PointError, match=r"points\[0\] \(q_1\)"):
        ProjectiveReconstruction([Camera(AFFINE)], [Vector([1, 0, 0, 0])])


def test_the_codec_keeps_the_class():
    _, rec, _ = INSTANCES[0]
    back = decode(encode(rec))
    assert type(back) is ProjectiveReconstruction
    assert [A.matrix for A in back.cameras] == [A.matrix for A in rec.cameras] and back.points == rec.points
    fin = rec.transformed(INSTANCES[0][2]).as_finite()
    assert type(decode(encode(fin))) is Reconstruction


def test_the_search_targets_for_any_rank_3_cameras():
    load_targets()
    tgt = TARGETS[THREE]
    known = tgt.from_data(AFFINE_NO)
    assert type(known) is ProjectiveReconstruction and len(known.infinite_cameras) == 3
    assert tgt.refutes(known).ok
    reduced = tgt.reduce(known)
    assert tgt.refutes(reduced).ok
    res = search(THREE, seed=0, max_tries=200)
    assert res.hit and res.outcome.ok
    rec = res.instance
    assert rec.infinite_cameras and rec.is_signed() and not make_chiral(rec).possible
    assert certify.check_no(rec.cameras, rec.points, res.outcome.evidence["no_chiral_certificate"])
    assert not search(TWO, seed=0, max_tries=120).hit  # Theorem 9, in any frame
    chiral_able = next(r for f, r, _ in INSTANCES if f == "scene")
    assert not tgt.refutes(chiral_able).ok


@pytest.mark.parametrize("name, possible", [("cameras_at_infinity.json", True), ("affine_three_views.json", False)])
def test_the_example_files(name, possible):
    from exactchiral.io import load_instance

    inst = load_instance(ROOT / "examples" / "instances" / name)
    cams, pts = [S(M) for M in inst["cameras"]], [V(q) for q in inst["points"]]
    assert any(A[:, :3].det() == 0 for A in cams)
    s, c = ask(inst, "signed"), ask(inst, "chiral-reconstruction")
    assert s["answer"] is True and s["checked"] is True
    assert c["answer"] is possible and c["checked"] is True
    if possible:
        assert chiral_after(cams, pts, c["witness"]["H"])
    else:
        assert list(inst["cameras"]) == [Matrix(M) for M in AFFINE_NO["cameras"]]
        assert list(inst["points"]) == [Vector(q) for q in AFFINE_NO["points"]]
