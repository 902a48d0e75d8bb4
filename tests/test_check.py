"""`exactchiral check` questions (exactchiral.check.ask) on instance files built here and on examples/instances.

Every answer is re-derived here by an independent computation (sympy rationals, from the instance alone), where
that is cheap: witnesses are re-verified (a point in front of every camera, a homography that makes the
reconstruction chiral, a preimage, a signing), certificates are re-checked (Gordan vectors, Motzkin multipliers,
sign quadruples), and simple decision rules (Definition 1 where at most two forms vanish; the sign-matrix test
for signability; the chiral points on an epipolar ray) are compared with the answers.
"""

import json
import re
from pathlib import Path

import pytest
from flint import fmpq

from exactchiral.numbers import Matrix
import sympy as sp

from exactchiral import generate as gen
from exactchiral.check import QUESTIONS, ask
from exactchiral.chirality import scenes
from exactchiral.chirality.domain import theorem_2_independent
from exactchiral.errors import ExactChiralError, InputError
from exactchiral.generate import RandomSource
from exactchiral.geometry import Arrangement
from exactchiral.io import dump_instance, load_instance, parse_instance

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "instances"
DOCUMENTED = {"chiral-domain-nonempty", "in-chiral-domain", "signed", "chiral-reconstruction", "chiral-joint-image",
              "epipolar-segment", "euclidean-chiral-reconstruction"}
E4 = sp.Matrix([0, 0, 0, 1])


# ---------------------------------------------------------------------------------------------------------------
# independent exact helpers (sympy rationals; nothing from exactchiral's geometry)
# ---------------------------------------------------------------------------------------------------------------

def Q(x) -> sp.Rational:
    if isinstance(x, bool) or isinstance(x, float):
        raise AssertionError(f"not an exact number in the output: {x!r}")
    return sp.Rational(str(x))


def mat(M) -> sp.Matrix:
    rows = M.to_strings() if hasattr(M, "to_strings") else M
    return sp.Matrix([[Q(x) for x in r] for r in rows])


def vec(v) -> sp.Matrix:
    return sp.Matrix([Q(x) for x in (v.to_strings() if hasattr(v, "to_strings") else v)])


def sgn(x) -> int:
    return int(bool(x > 0)) - int(bool(x < 0))


def ray(A: sp.Matrix) -> sp.Matrix:
    """n_A = det(G) A_3^T."""
    return A[:, :3].det() * A[2, :].T


def centre(A: sp.Matrix) -> sp.Matrix:
    """Cramer's rule, normalised to c_4 = 1 (finite cameras)."""
    c = [(-1) ** (i + 1) * A[:, [j for j in range(4) if j != i]].det() for i in range(4)]
    return sp.Matrix(c) / c[3]


def depth_sign(A: sp.Matrix, X: sp.Matrix) -> int:
    """sign of the depth of a finite point X in camera A: sign(det G (A X)_3 X_4)."""
    assert X[3] != 0
    return sgn((ray(A).T * X)[0] * X[3])


def proportional(u: sp.Matrix, v: sp.Matrix) -> bool:
    u, v = sp.Matrix(u).reshape(len(u), 1), sp.Matrix(v).reshape(len(v), 1)
    return u.rank() == 1 and sp.Matrix.hstack(u, v).rank() == 1


def forms(cams) -> list:
    return [ray(A) for A in cams] + [E4]


def definition_1(cams, q: sp.Matrix):
    """q in D_A when at most two forms vanish at q (else None): the nonzero values have one sign s, and some d has
    l^T d > 0 for the (at most two) vanishing forms l, i.e. no two of them are negatively proportional."""
    vals = [(l.T * q)[0] for l in forms(cams)]
    zero = [l for l, v in zip(forms(cams), vals) if v == 0]
    nonzero = {sgn(v) for v in vals if v != 0}
    if len(nonzero) > 1:
        return False
    if len(zero) > 2 or not nonzero:
        return None
    if len(zero) == 2:
        a, b = zero
        if proportional(a, b) and (a.T * b)[0] < 0:
            return False
    return True


def is_exact(obj) -> bool:
    """Output numbers are integers or exact strings, never floats."""
    if isinstance(obj, float):
        return False
    if isinstance(obj, dict):
        return all(is_exact(v) for v in obj.values())
    if isinstance(obj, list):
        return all(is_exact(v) for v in obj)
    return True


def instance(**kw) -> dict:
    """An instance parsed from the file text, as a user's file would be."""
    extra = {k: v for k, v in kw.items() if k not in ("cameras", "points")}
    return parse_instance(dump_instance(cameras=kw.get("cameras"), points=kw.get("points"), **extra))


def asked(inst: dict, q: str, **options) -> dict:
    out = ask(inst, q, **options)
    batch = {"method", "exact", "domain_nonempty", "signs_by_stage", "points_past_the_float_filter"}
    extra = {"chiral-joint-image": {"in_closure", "in_joint_image_closure_and_C"},
             "euclidean-chiral-reconstruction": {"camera_scales", "euclidean_cameras"},
             "in-chiral-domain": {"method"} if options.get("certificates") else batch}.get(q, set())
    assert set(out) == {"question", "answer", "witness", "certificate", "checked"} | extra
    assert out["question"] == q and isinstance(out["checked"], bool)
    text = json.dumps(out)  # JSON-serialisable ...
    assert is_exact(json.loads(text)), "a float in the output"  # ... and exact
    return out


def cams_of(inst) -> list:
    return [mat(M) for M in inst["cameras"]]


def jl(x) -> list:
    """Camera / vector objects of exactchiral as JSON data for an instance file."""
    return x.to_strings()


# ---------------------------------------------------------------------------------------------------------------
# the registry of questions and errors
# ---------------------------------------------------------------------------------------------------------------

def test_the_documented_questions_exist():
    assert DOCUMENTED <= set(QUESTIONS)
    for q in QUESTIONS.values():
        assert q.description and any("cameras" in alt.split("|") for alt in q.needs)


def test_unknown_question_and_missing_keys():
    inst = load_instance(EXAMPLES / "example3_printed.json")
    with pytest.raises(InputError, match="unknown question 'frobnicate'.*chiral-reconstruction"):
        ask(inst, "frobnicate")
    with pytest.raises(InputError, match=r"needs the instance key\(s\) \['image_points'\]"):
        ask(inst, "chiral-joint-image")
    with pytest.raises(InputError, match=r"\['p1'\]"):
        ask(inst, "epipolar-segment")
    with pytest.raises(InputError, match=r"\['cameras', 'points'\]"):
        ask(parse_instance("{}"), "signed")


def test_an_instance_that_is_not_a_reconstruction_is_a_clear_error():
    # train_track.json's second point (1, 0, 0, 0) lies on the principal plane of camera 1
    inst = load_instance(EXAMPLES / "train_track.json")
    for q in ("signed", "chiral-reconstruction"):
        with pytest.raises(ExactChiralError, match=r"points\[1\] \(q_2\) lies on the principal plane of cameras\[0\] \(A_1\)"):
            ask(inst, q)
    with pytest.raises(ExactChiralError, match=r"cameras\[0\] \(A_1\): .*rank 2"):  # a singular "camera"
        ask(instance(cameras=[[[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0]]]), "chiral-domain-nonempty")


# ---------------------------------------------------------------------------------------------------------------
# the example files
# ---------------------------------------------------------------------------------------------------------------

def verify_chiral_witness(inst, out):
    """witness.H makes (A H^-1, H Q) a finite chiral reconstruction; the stated cameras/points are those."""
    w = out["witness"]
    H = mat(w["H"])
    assert H.shape == (4, 4) and H.det() != 0
    Hinv = H.inv()
    new_cams = [A * Hinv for A in cams_of(inst)]
    new_pts = [H * vec(q) for q in inst["points"]]
    for A in new_cams:
        assert A[:, :3].det() != 0  # finite
    for X in new_pts:
        assert X[3] != 0
        assert all(depth_sign(A, X) == 1 for A in new_cams)
    assert len(w["cameras"]) == len(new_cams) and len(w["points"]) == len(new_pts)
    for A, B in zip(new_cams, w["cameras"]):
        assert proportional(A.reshape(12, 1), mat(B).reshape(12, 1))
    for X, Y in zip(new_pts, w["points"]):
        assert proportional(X, vec(Y))
    assert proportional(H[3, :].T, vec(w["h"]))
    for row in w["H"]:  # "numbers as integers or p/q strings"
        assert all(isinstance(x, int) or re.fullmatch(r"-?\d+/\d+", x) for x in row)


def motzkin_ok(strict_rows, nonstrict_rows, y) -> bool:
    """y_S >= 0, y_S != 0, y_B >= 0, S^T y_S + B^T y_B = 0: {S h > 0, B h >= 0} has no solution."""
    yS, yB = [Q(x) for x in y["y_strict"]], [Q(x) for x in y["y_nonstrict"]]
    if len(yS) != len(strict_rows) or len(yB) != len(nonstrict_rows) or y.get("y_equal"):
        return False
    if any(v < 0 for v in yS + yB) or all(v == 0 for v in yS):
        return False
    total = sp.zeros(4, 1)
    for v, r in zip(yS, strict_rows):
        total += v * r
    for v, r in zip(yB, nonstrict_rows):
        total += v * r
    return total == sp.zeros(4, 1)


def verify_no_chiral_certificate(cams, points, cert) -> bool:
    """Theorem 6's "no": for the signed points (signed by camera 1), neither {sigma_i c_i^T h > 0, q_k^T h >= 0}
    nor {sigma_i c_i^T h > 0, -q_k^T h >= 0} is feasible (then no H exists), or four indices show no signing."""
    S = [[sgn((ray(A).T * q)[0]) for q in points] for A in cams]
    if "unsignable" in cert:
        i, j, k, l = cert["unsignable"]
        return S[i][k] * S[j][k] != S[i][l] * S[j][l]
    signed = [q * S[0][k] for k, q in enumerate(points)]
    sigma = [sgn((ray(A).T * signed[0])[0]) for A in cams]
    assert all(sgn((ray(A).T * q)[0]) == s for A, s in zip(cams, sigma) for q in signed)
    cs = [s * centre(A) for A, s in zip(cams, sigma)]
    return motzkin_ok(cs, signed, cert["T1"]) and motzkin_ok(cs, [-q for q in signed], cert["T2"])


def test_example3_printed_can_be_made_chiral():
    """ERRATA E2: as printed, seed 000 Example 3 is not a counterexample — a chiral H exists."""
    inst = load_instance(EXAMPLES / "example3_printed.json")
    out = asked(inst, "chiral-reconstruction")
    assert out["answer"] is True and out["checked"] is True and out["certificate"] is None
    verify_chiral_witness(inst, out)
    # the printed A_2 has centre (-1, 0, 1, 1), not the printed column (1, 0, 1, 1) of M^±
    assert centre(cams_of(inst)[1]) == sp.Matrix([-1, 0, 1, 1])


def test_example3_corrected_cannot_be_made_chiral():
    inst = load_instance(EXAMPLES / "example3_corrected.json")
    assert centre(cams_of(inst)[1]) == sp.Matrix([1, 0, 1, 1])
    out = asked(inst, "chiral-reconstruction")
    assert out["answer"] is False and out["checked"] is True and out["witness"] is None
    assert verify_no_chiral_certificate(cams_of(inst), [vec(q) for q in inst["points"]], out["certificate"])
    s = asked(inst, "signed")
    assert s["answer"] is True and s["checked"] and s["witness"]["sigma"] == [1, 1, 1]
    d = asked(inst, "in-chiral-domain", certificates=True)  # E2: q_1 is not in D_A
    assert d["answer"] == [definition_1(cams_of(inst), vec(q)) for q in inst["points"]] == [False, True]
    assert d["checked"]


def test_train_track():
    """seed 000 Fig. 4: two cameras on a track facing opposite ways — D_A is empty."""
    inst = load_instance(EXAMPLES / "train_track.json")
    assert asked(inst, "in-chiral-domain")["answer"] == [False, False]  # the batch verdicts
    out = asked(inst, "in-chiral-domain", certificates=True)
    assert out["answer"] == [False, False] and out["checked"] is True
    assert out["witness"] == [None, None] and all(c is not None for c in out["certificate"])
    assert definition_1(cams_of(inst), vec(inst["points"][0])) is False  # n_1 q = 1/3, n_2 q = -1/3
    ne = asked(inst, "chiral-domain-nonempty")
    assert ne["answer"] is False and ne["checked"] is True
    verify_gordan(cams_of(inst), ne["certificate"]["gordan_y"])


# ---------------------------------------------------------------------------------------------------------------
# chiral-domain-nonempty and in-chiral-domain on generated arrangements
# ---------------------------------------------------------------------------------------------------------------

def verify_gordan(cams, y) -> None:
    y = [Q(v) for v in y]
    N = sp.Matrix.hstack(*forms(cams))
    assert len(y) == len(cams) + 1 and all(v >= 0 for v in y) and any(v != 0 for v in y)
    assert N * sp.Matrix(y) == sp.zeros(4, 1)


def arrangements(ms=(2, 4, 5)):
    """Generated arrangements of every kind and size, with and without facing cameras (several with D_A empty)."""
    out = []
    for kind in gen.ARRANGEMENT_KINDS:
        for m in ms:
            for facing in (False, True):
                src = RandomSource(f"check-arr-{kind}-{m}-{facing}")
                arr = gen.arrangement(src, m=m, kind=kind, height=5)
                out.append(gen.facing(src, arr)[0] if facing else arr)
    return out


def test_chiral_domain_nonempty():
    answers = []
    for arr in arrangements():
        inst = instance(cameras=arr.cameras)
        out = asked(inst, "chiral-domain-nonempty")
        assert out["checked"] is True
        cams = cams_of(inst)
        if out["answer"]:
            q = vec(out["witness"]["q"])
            assert q[3] != 0 and all(depth_sign(A, q) == 1 for A in cams)
            assert out["certificate"] is None
        else:
            verify_gordan(cams, out["certificate"]["gordan_y"])
            assert out["witness"] is None
        assert out["answer"] == theorem_2_independent(arr)  # Fourier-Motzkin, without N
        answers.append(out["answer"])
    assert True in answers and False in answers  # both answers reached


def test_facing_cameras_have_a_nonempty_domain():
    for s in range(6):
        src = RandomSource(f"facing-{s}")
        arr, x = gen.facing(src, gen.arrangement(src, m=3 + s % 2, height=6))
        out = asked(instance(cameras=arr.cameras), "chiral-domain-nonempty")
        assert out["answer"] is True and out["checked"]


POINT_KINDS = ("finite", "infinity", "on-principal-plane", "on-two-principal-planes", "infinity-on-principal-plane",
               "center")


def test_in_chiral_domain_against_definition_1():
    decided = {True: 0, False: 0}
    for k, arr in enumerate(arrangements((3, 4))):
        src = RandomSource(f"dom-points-{k}")
        pts = [gen.point(src, kind, arrangement=arr, height=4) for kind in POINT_KINDS]
        inst = instance(cameras=arr.cameras, points=pts)
        batch = asked(inst, "in-chiral-domain")
        out = asked(inst, "in-chiral-domain", certificates=True)
        assert out["checked"] is True and batch["checked"] is True and batch["answer"] == out["answer"]
        assert isinstance(out["answer"], list) and len(out["answer"]) == len(pts)
        assert len(out["witness"]) == len(pts) and len(out["certificate"]) == len(pts)
        cams = cams_of(inst)
        for q, a, w, c in zip(inst["points"], out["answer"], out["witness"], out["certificate"]):
            assert isinstance(a, bool)
            expected = definition_1(cams, vec(q))
            if expected is not None:
                assert a == expected, (q, a)
                decided[a] += 1
            if a:
                assert c is None
                # the witness: s q + eps d is finite with positive depth in every camera (and tends to s q)
                y = vec(w["point"])
                assert y == w["s"] * vec(q) + Q(w["eps"]) * vec(w["d"]) and Q(w["eps"]) > 0
                assert y[3] != 0 and all(depth_sign(A, y) == 1 for A in cams)
            else:
                assert w is None and set(c) == {"s=+1", "s=-1"}
        ne = asked(instance(cameras=arr.cameras), "chiral-domain-nonempty")["answer"]
        if not ne:
            assert not any(out["answer"])  # D_A empty: no point is in it
    assert decided[True] >= 3 and decided[False] >= 3


# ---------------------------------------------------------------------------------------------------------------
# signed and chiral-reconstruction
# ---------------------------------------------------------------------------------------------------------------

def reconstructions():
    """(kind, reconstruction): chiral scenes in random frames, signed ones (often not chiral), random ones."""
    out = []
    for s in range(5):
        src = RandomSource(f"rec-{s}")
        out.append(("scene", scenes.reconstruction_from_scene(src, m=2 + s % 3, n=3, height=5)))
        out.append(("signed", scenes.signed_reconstruction(src, m=3, n=3, kind=("generic", "collinear")[s % 2],
                                                           height=5)))
        out.append(("random", scenes.random_reconstruction(src, m=3, n=4, height=5)))
    return out


def sign_matrix(inst) -> list:
    return [[sgn((ray(A).T * vec(q))[0]) for q in inst["points"]] for A in cams_of(inst)]


def test_signed_against_the_sign_matrix():
    answers = set()
    for kind, rec in reconstructions():
        inst = instance(cameras=rec.cameras, points=rec.points)
        out = asked(inst, "signed")
        assert out["checked"] is True
        S = sign_matrix(inst)
        # signable iff every column of the sign matrix is plus or minus the first
        col0 = [row[0] for row in S]
        expected = all([row[k] for row in S] in (col0, [-x for x in col0]) for k in range(len(inst["points"])))
        assert out["answer"] == expected, kind
        if kind in ("scene", "signed"):
            assert out["answer"] is True
        if out["answer"]:
            w = out["witness"]
            flipped = set(w["flipped"])
            for k, (q, p) in enumerate(zip(inst["points"], w["points"])):
                assert vec(p) == (-1 if k in flipped else 1) * vec(q)
            for A, s in zip(cams_of(inst), w["sigma"]):
                assert all(sgn((ray(A).T * vec(p))[0]) == s for p in w["points"])
        else:
            i, j, k, l = out["certificate"]["i_j_k_l"]
            assert S[i][k] * S[j][k] != S[i][l] * S[j][l]
        answers.add(out["answer"])
    assert answers == {True, False}


def test_chiral_reconstruction():
    answers = {"scene": set(), "signed": set(), "random": set()}
    for kind, rec in reconstructions():
        inst = instance(cameras=rec.cameras, points=rec.points)
        out = asked(inst, "chiral-reconstruction")
        assert out["checked"] is True
        if out["answer"]:
            verify_chiral_witness(inst, out)
            assert asked(inst, "signed")["answer"] is True  # chiral implies signed (Lemma 5)
        else:
            assert verify_no_chiral_certificate(cams_of(inst), [vec(q) for q in inst["points"]],
                                                out["certificate"])
        answers[kind].add(out["answer"])
    assert answers["scene"] == {True}  # a chiral scene seen in another frame can be made chiral again
    assert False in answers["random"]


def test_a_collinear_counterexample_is_answered_no():
    """A signed three-view reconstruction with collinear centres that no H makes chiral (from the search)."""
    from exactchiral.search import search

    r = search("chiral-domain/three-collinear-view-signed-is-chiral", seed=1, max_tries=50)
    assert r.hit
    inst = instance(cameras=r.instance.cameras, points=r.instance.points)
    out = asked(inst, "chiral-reconstruction")
    assert out["answer"] is False and out["checked"] is True
    assert verify_no_chiral_certificate(cams_of(inst), [vec(q) for q in inst["points"]], out["certificate"])
    assert asked(inst, "signed")["answer"] is True


def test_euclidean_chiral_reconstruction():
    from exactchiral.chirality.euclidean import euclidean_signed_reconstruction

    answers = set()
    for s in range(10):
        rec = euclidean_signed_reconstruction(RandomSource(f"eucl-{s}"), m=2, n=3)
        inst = instance(cameras=rec.cameras, points=rec.points)
        out = asked(inst, "euclidean-chiral-reconstruction")
        assert out["checked"] is True
        answers.add(out["answer"])
        if out["answer"]:
            w = out["witness"]
            H = mat(w["H"])
            assert H.det() != 0
            for A, B in zip(cams_of(inst), w["cameras"]):
                B = mat(B)
                R = B[:, :3]
                assert R.T * R == sp.eye(3) and R.det() == 1  # exactly [R | t], R in SO(3)
                assert proportional((A * H.inv()).reshape(12, 1), B.reshape(12, 1))
            new_cams = [mat(B) for B in w["cameras"]]
            for q, p in zip(inst["points"], w["points"]):
                assert proportional(H * vec(q), vec(p))
                assert definition_1(new_cams, vec(p)) in (True, None)
    assert answers == {True, False}


def test_euclidean_question_accepts_calibrated_and_scaled_cameras():
    """Issue 17: lambda [R | t] (either sign) and lambda K [R | t] with the key K give the answer of [R | t]; the
    scales come back; K must be upper triangular with positive diagonal and R exactly a rotation."""
    from exactchiral.chirality.euclidean import euclidean_signed_reconstruction
    from exactchiral.errors import CameraError

    K = [[2, 1, 3], [0, 3, -1], [0, 0, 1]]
    Km = Matrix(K)
    for s in range(6):
        rec = euclidean_signed_reconstruction(RandomSource(f"eucl-K-{s}"), m=2, n=3)
        plain = ask(instance(cameras=rec.cameras, points=rec.points), "euclidean-chiral-reconstruction")
        lams = [fmpq(-4), fmpq(3, 2)]
        scaled = [A.matrix * l for A, l in zip(rec.cameras, lams)]
        out = ask(instance(cameras=scaled, points=rec.points), "euclidean-chiral-reconstruction")
        calib = [Km @ A.matrix * l for A, l in zip(rec.cameras, lams)]
        inst = instance(cameras=calib, points=rec.points)
        inst["K"] = Km
        out_k = ask(inst, "euclidean-chiral-reconstruction")
        for o in (out, out_k):
            assert (o["answer"], o["checked"]) == (plain["answer"], plain["checked"]) and o["checked"]
            assert o["camera_scales"] == [-4, "3/2"] and o["euclidean_cameras"] == plain["euclidean_cameras"]
    bad = instance(cameras=[A.matrix for A in rec.cameras], points=rec.points)
    bad["K"] = Matrix([[2, 0, 0], [1, 3, 0], [0, 0, 1]])
    with pytest.raises(CameraError, match="upper triangular"):
        ask(bad, "euclidean-chiral-reconstruction")
    skew = instance(cameras=[Matrix([[1, 1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), rec.cameras[1].matrix],
                    points=rec.points)
    with pytest.raises(CameraError, match=r"cameras\[0\] \(A_1\)"):
        ask(skew, "euclidean-chiral-reconstruction")


# ---------------------------------------------------------------------------------------------------------------
# chiral-joint-image
# ---------------------------------------------------------------------------------------------------------------

def test_chiral_joint_image():
    seen = {"front": 0, "mixed": 0, "random": 0}
    for s in range(4):
        src = RandomSource(f"ji-{s}")
        arr, x = gen.facing(src, gen.arrangement(src, m=3, height=5))
        front = [scenes.point_in_front(src, arr, x, 4) for _ in range(2)]
        mixed = []
        while len(mixed) < 2:
            q = gen.integer_vector(src, 4, 5)
            signs = {A.depth_sign(q) for A in arr} if q[3] != 0 else {0}
            if 0 not in signs and len(signs) == 2:
                mixed.append(q)
        corr = [[(A.matrix @ q) for A in arr] for q in front + mixed]
        corr.append([gen.integer_vector(src, 3, 5) for _ in arr])  # almost surely not in J_A
        inst = instance(cameras=arr.cameras, image_points=[[jl(p) for p in c] for c in corr])
        out = asked(inst, "chiral-joint-image")
        assert out["checked"] is True
        n = len(corr)
        assert len(out["answer"]) == len(out["witness"]) == len(out["certificate"]) == n
        det = out
        assert len(det["in_closure"]) == len(det["in_joint_image_closure_and_C"]) == n
        cams = cams_of(inst)
        for k, q in enumerate(front):
            assert out["answer"][k] is True and det["in_closure"][k] is True
            assert det["in_joint_image_closure_and_C"][k] is True  # X_A is in closure(J_A) ∩ C_A
            pre = vec(out["witness"][k]["preimage"])
            assert proportional(pre, vec(jl(q)))
            for A, p in zip(cams, inst["image_points"][k]):
                assert proportional(A * pre, vec(p))
            assert definition_1(cams, pre) is True
            seen["front"] += 1
        for k in range(len(front), len(front) + len(mixed)):
            # the unique preimage has depths of both signs: not in X_A, and not in its closure
            assert out["answer"][k] is False and det["in_closure"][k] is False
            assert out["witness"][k] is None and out["certificate"][k] is not None
            seen["mixed"] += 1
        # a random triple of image points: not in X_A; independently, it fails the epipolar constraint
        assert out["answer"][-1] is False and det["in_closure"][-1] is False
        A1, A2 = cams[0], cams[1]
        p1, p2 = (vec(p) for p in inst["image_points"][-1][:2])
        M = sp.Matrix.vstack(sp.Matrix.hstack(A1, p1, sp.zeros(3, 1)), sp.Matrix.hstack(A2, sp.zeros(3, 1), p2))
        assert M.det() != 0  # no (q, l1, l2) with A_1 q = l1 p_1, A_2 q = l2 p_2
        seen["random"] += 1
        for a, c in zip(out["answer"], det["in_closure"]):
            assert c or not a  # X_A is in its closure
    assert min(seen.values()) > 0


# ---------------------------------------------------------------------------------------------------------------
# epipolar-segment
# ---------------------------------------------------------------------------------------------------------------

def s_parameter(point: sp.Matrix, o: sp.Matrix, v: sp.Matrix):
    """s with point ~ o + s v (None for v, s = infinity); asserts the point is on the line."""
    a, b = point.cross(o), point.cross(v)
    if b == sp.zeros(3, 1):
        return None
    k = next(i for i in range(3) if b[i] != 0)
    s = -a[k] / b[k]
    assert point.cross(o + s * v) == sp.zeros(3, 1), "the point is not on the parametrised line"
    return s


def json_number(x):
    """A JSON number form of the answers: an int, "p/q", or {"a", "b", "sqrt"} for a + b sqrt(d) (sympy)."""
    if isinstance(x, dict):
        return sp.Rational(x["a"]) + sp.Rational(x["b"]) * sp.sqrt(sp.Rational(x["sqrt"]))
    return sp.Rational(x)


def endpoint(e, o, v):
    """The parameter of an arc end {"s", "point"}, checked against its point (which must lie at o + s v)."""
    pt = sp.Matrix([json_number(x) for x in e["point"]])
    s = s_parameter(pt, o, v)
    if e["s"] == "inf":
        assert s is None
        return None
    assert sp.simplify(s - json_number(e["s"])) == 0
    return json_number(e["s"])


def in_arcs(s, arcs, o, v) -> bool:
    """Is the finite parameter s in the union of arcs {"from", "to", "closed", "kind", "through_infinity"}?"""
    for a in arcs:
        if a["kind"] == "line":
            return True
        lo = endpoint(a["from"], o, v)
        hi = endpoint(a["to"], o, v)
        if a["kind"] == "point":
            if lo == s:
                return True
            continue
        if s == lo:
            if a["closed"][0]:
                return True
            continue
        if s == hi:
            if a["closed"][1]:
                return True
            continue
        if lo is None and hi is None:
            return True
        if lo is None:
            inside = s < hi
        elif hi is None:
            inside = s > lo
        elif a["through_infinity"]:
            inside = s > lo or s < hi
        else:
            inside = lo < s < hi
        if inside:
            return True
    return False


def test_epipolar_segment_against_the_points_of_the_ray():
    """Along the preimage ray c_1 + t (G_1^{-1} p_1, 0) of p_1, the match A_2 q is chiral exactly when q is in front
    of both cameras (q finite, away from the principal planes and the epipole): compare with the arcs."""
    counts = {True: 0, False: 0}
    ts = [sp.Rational(k, 2) for k in range(-24, 25)] + [sp.Rational(k) for k in (-1000, -100, 100, 1000)]
    for s in range(5):
        src = RandomSource(f"epi-{s}")
        arr, x = gen.facing(src, gen.arrangement(src, m=2, height=5))
        if s % 2:  # a camera seeing x from behind: the segment may be different, or empty
            arr = Arrangement([arr.cameras[0], gen.mirrored(arr.cameras[1])])
        inst = instance(cameras=arr.cameras, p1=jl(arr.cameras[0].matrix @ x))
        out = asked(inst, "epipolar-segment")
        assert out["checked"] is True
        w = out["witness"]
        o, v = vec(w["parametrisation"]["o"]), vec(w["parametrisation"]["v"])
        line = vec(w["line"])
        A1, A2 = cams_of(inst)
        p1 = vec(inst["p1"])
        c1, d = centre(A1), sp.Matrix(list(A1[:, :3].inv() * p1) + [0])
        for t in ts:
            q = c1 + t * d
            a, b = (ray(A1).T * q)[0], (ray(A2).T * q)[0]
            if a == 0 or b == 0:
                continue
            p2 = A2 * q
            assert (line.T * p2)[0] == 0  # on the epipolar line
            sp2 = s_parameter(p2, o, v)
            if sp2 is None:
                continue
            chiral = a > 0 and b > 0  # q_4 = 1: forms (n_1 q, n_2 q, 1) all positive
            assert in_arcs(sp2, out["answer"], o, v) == chiral, (s, t)
            assert in_arcs(sp2, w["open"], o, v) == chiral
            assert in_arcs(sp2, w["matches"], o, v) == chiral
            counts[chiral] += 1
        # the endpoints: where q(t) crosses a form's zero set — t = 0 (q = c_1, the epipole e_21), n_2^T q(t) = 0
        # (an image point at infinity) or t = infinity (q = (d, 0))
        n2c, n2d = (ray(A2).T * c1)[0], (ray(A2).T * d)[0]
        ends = [A2 * c1, A2 * sp.Matrix(list(d[:3]) + [0])] + ([A2 * (c1 - n2c / n2d * d)] if n2d != 0 else [])
        for arc in out["answer"]:
            assert set(arc) >= {"from", "to", "closed"} and arc["closed"] == [True, True]  # a closed set
            for e in (arc["from"], arc["to"]) if arc["kind"] != "line" else ():
                pt = sp.Matrix([json_number(c) for c in e["point"]])
                assert any(proportional(pt, x) for x in ends), e
        assert all(arc["closed"] == [False, False] for arc in w["open"])  # an open set
    assert counts[True] > 10 and counts[False] > 10


def test_epipolar_segment_is_the_same_for_p1_and_minus_p1():
    """Issue 16: p_1 and -p_1 are one point of P^2, so the answer is identical (canonical representatives)."""
    for s in range(4):
        src = RandomSource(f"epi-sign-{s}")
        arr, x = gen.facing(src, gen.arrangement(src, m=2, height=5))
        p1 = arr.cameras[0].matrix @ x
        a = ask(instance(cameras=arr.cameras, p1=jl(p1)), "epipolar-segment")
        b = ask(instance(cameras=arr.cameras, p1=jl(p1 * -3)), "epipolar-segment")
        assert a == b and a["checked"]


def test_epipolar_segment_pair_selects_the_cameras():
    src = RandomSource("epi-pair")
    arr, x = gen.facing(src, gen.arrangement(src, m=3, height=5))
    p1 = jl(arr.cameras[2].matrix @ x)
    three = asked(instance(cameras=arr.cameras, p1=p1, pair=[2, 0]), "epipolar-segment")
    two = asked(instance(cameras=[arr.cameras[2], arr.cameras[0]], p1=p1), "epipolar-segment")
    assert three == two and three["answer"]
    p1 = jl(arr.cameras[0].matrix @ x)
    assert asked(instance(cameras=arr.cameras, p1=p1), "epipolar-segment") == \
        asked(instance(cameras=arr.cameras, p1=p1, pair=[0, 1]), "epipolar-segment")  # the default pair


# ---------------------------------------------------------------------------------------------------------------
# `checked` is the independent re-check: a wrong answer is not checked
# ---------------------------------------------------------------------------------------------------------------

def test_a_wrong_answer_is_not_checked(monkeypatch):
    """Solver answers replaced by wrong ones (each well-formed): the independent re-check says checked = False."""
    import dataclasses

    from exactchiral import cli
    from exactchiral.chirality import cheiral, domain, reconstruction
    from exactchiral.geometry import Camera
    from exactchiral.numbers import Matrix, Vector

    printed = load_instance(EXAMPLES / "example3_printed.json")
    corrected = load_instance(EXAMPLES / "example3_corrected.json")
    track = load_instance(EXAMPLES / "train_track.json")
    rec_of = {id(inst): reconstruction.Reconstruction(Arrangement([Camera(M) for M in inst["cameras"]]),
                                                      inst["points"]) for inst in (printed, corrected)}
    I4 = Matrix([[int(i == j) for j in range(4)] for i in range(4)])

    # "nonempty" with a point that is not in front of every camera; "empty" with a wrong Gordan vector
    with monkeypatch.context() as mp:
        mp.setattr(domain, "nonempty", lambda arr: domain.EmptinessAnswer(True, witness=Vector([0, 0, 1, 1])))
        assert asked(track, "chiral-domain-nonempty")["checked"] is False
        mp.setattr(domain, "nonempty", lambda arr: domain.EmptinessAnswer(False, certificate=Vector([1, 0, 1])))
        assert asked(track, "chiral-domain-nonempty")["checked"] is False

    # membership: "inside" with a witness that is not one, "outside" with a certificate that is not one
    real_def1 = domain.decide_definition_1
    with monkeypatch.context() as mp:
        mp.setattr(domain, "decide_definition_1", lambda q, arr: _w_def1(q, arr, real_def1))
        out = asked(corrected, "in-chiral-domain", certificates=True)
        assert out["answer"] == [True, False] and out["checked"] is False

    # "yes" with a homography that does not make the reconstruction chiral
    real_chiral = cheiral.make_chiral
    with monkeypatch.context() as mp:
        mp.setattr(cheiral, "make_chiral", lambda rec: dataclasses.replace(real_chiral(rec), H=I4))
        assert asked(printed, "chiral-reconstruction")["checked"] is False
        # the command exits 1 when the answer could not be checked
        assert cli.main(["check", str(EXAMPLES / "example3_printed.json"), "-q", "chiral-reconstruction"]) == 1

    # "no" with the Motzkin vectors of the two systems swapped, or a false unsignability claim
    no = real_chiral(rec_of[id(corrected)])
    assert not no.possible and no.certificate["T1"] != no.certificate["T2"]
    swapped = dataclasses.replace(no, certificate={**no.certificate, "T1": no.certificate["T2"],
                                                   "T2": no.certificate["T1"]})
    with monkeypatch.context() as mp:
        mp.setattr(cheiral, "make_chiral", lambda rec: swapped)
        assert asked(corrected, "chiral-reconstruction")["checked"] is False
        mp.setattr(cheiral, "make_chiral",
                   lambda rec: cheiral.ChiralAnswer(False, certificate={"unsignable": (0, 1, 0, 1)}))
        assert asked(corrected, "chiral-reconstruction")["checked"] is False

    # a false "cannot be signed"
    with monkeypatch.context() as mp:
        mp.setattr(reconstruction, "sign_reconstruction",
                   lambda rec: reconstruction.SigningAnswer(False, certificate=(0, 1, 0, 1)))
        assert asked(corrected, "signed")["checked"] is False


def _w_def1(q, arr, real):
    """The opposite of Definition 1's answer, with a well-formed but wrong witness or certificate."""
    from exactchiral.chirality.domain import DomainMembership
    from exactchiral.numbers import Vector

    if real(q, arr).inside:
        return DomainMembership(q, False, certificate={"s=+1": {"form": "n_1", "value": 0},
                                                       "s=-1": {"gordan": {"n_1": 1}}})
    return DomainMembership(q, True, witness={"s": 1, "d": Vector([0, 0, 0, 0]), "eps": 1, "point": q})
