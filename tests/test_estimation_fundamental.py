"""Seed 002 §2:2: the theory of the fundamental matrix (estimation.fundamental_theory), the gauge left by
P_0 = [I | 0] (estimation.gauge), the oriented epipolar constraint (estimation.oriented_epipolar) and its check
question, the float mirror (floating.fundamental_theory), the proofs and the §2:2 claims.

Edge cases: det M < 0, cameras at infinity, coincident centres, F of rank < 2, points at the epipoles / on the
baseline.  Independent references: sympy and plain Fractions.
"""

import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from flint import fmpq

from exactchiral import generate as gen
from exactchiral.check import ask
from exactchiral.chirality import realizations as rz
from exactchiral.claims.base import get_claim
from exactchiral.claims.hartley_mundy import _cameras as cams
from exactchiral.claims.hartley_mundy import _part2_common, part2_2, part2_2_2
from exactchiral.claims.proofs import expand_proof, load_proof
from exactchiral.claims.runner import instance_source, run_claim
from exactchiral.errors import InputError, PointError
from exactchiral.estimation import fundamental_theory as ft
from exactchiral.estimation import gauge
from exactchiral.estimation import oriented_epipolar as oe
from exactchiral.floating import fundamental_theory as ffl
from exactchiral.generate import RandomSource
from exactchiral.geometry import Camera
from exactchiral.io import load_instance
from exactchiral.numbers import Matrix, Vector, hstack, identity, projectively_equal
from exactchiral.tensors import fundamental_matrix, skew

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "instances"
I0 = Camera(ft.I0)
P1 = Camera([[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]])
AT_INF = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 1]])   # det M = 0


def prop(A, B):
    return projectively_equal(Vector(A.entries()), Vector(B.entries()))


def pair(seed, **kw):
    return cams.camera_pair(RandomSource(seed), **kw)


# ---------------------------------------------------------------------------------------------------------------
# (2.11)-(2.13), Proposition 2.2
# ---------------------------------------------------------------------------------------------------------------

def test_cross_product_notation():
    t, v = Vector([2, 3, 5]), Vector([7, -1, 4])
    assert skew(t) @ v == t.cross(v) == Vector([17, 27, -23])
    assert ft.skew_as_printed(t) @ v == Vector([14, -6, -26])
    M = Matrix([[1, 2, 3], [0, -1, 4], [2, 2, 1]])
    assert ft.cross_columns(t, M) == skew(t) @ M and ft.cross_rows(M, t) == M @ skew(t)
    assert ft.vector_of_skew(skew(t)) == t
    with pytest.raises(InputError):
        ft.vector_of_skew(M)


@pytest.mark.parametrize("seed", range(4))
def test_213_and_proposition_22_scales(seed):
    P, Q = pair(seed, finite=True)
    F = ft.fundamental_213(P, Q)
    assert fundamental_matrix(P, Q) == F * (-P.det_G)
    f1, f2, f3 = ft.proposition_22_forms(P, Q)
    assert f1 == f2 * Q.det_G and f3 == f2 * P.det_G and f1 == -F
    u = Vector([1, -2, 3])
    assert F @ u == ft.epipolar_line_212(P, Q, u)


def test_cofactor_not_adjugate():
    M = Matrix([[1, 2, 0], [3, -1, 4], [0, 5, 2]])
    t = Vector([1, -3, 2])
    Ms = sp.Matrix(M.to_fractions())
    assert sp.Matrix(ft.cofactor(M).to_fractions()) == Ms.adjugate().T == Ms.det() * Ms.inv().T
    assert ft.cofactor(M) @ skew(t) == skew(M @ t) @ M
    assert ft.cofactor(M).T @ skew(t) != skew(M @ t) @ M
    S = Matrix([[1, 2, 3], [2, 4, 6], [0, 1, 1]])  # singular
    assert ft.cofactor(S) @ skew(t) == skew(S @ t) @ S


def test_finite_only_formulas_refuse_cameras_at_infinity():
    with pytest.raises(InputError, match="at infinity"):
        ft.fundamental_213(I0, AT_INF)


# ---------------------------------------------------------------------------------------------------------------
# epipoles, realisations, uniqueness
# ---------------------------------------------------------------------------------------------------------------

def test_epipoles_need_rank_two():
    F = ft.fundamental_from_cameras(I0, P1)
    e, e2 = ft.epipoles(F)
    assert (F @ e).is_zero() and (F.T @ e2).is_zero()
    for bad in (Matrix([[1, 0, 0], [0, 0, 0], [0, 0, 0]]), identity(3), Matrix([[0] * 3] * 3)):
        with pytest.raises(InputError, match="rank"):
            ft.epipoles(bad)


@pytest.mark.parametrize("seed", range(3))
def test_realisation_space_dimension(seed):
    P, Q = pair(seed)
    sp_ = ft.realisation_space(P, Q)
    assert len(sp_) == 1 and prop(sp_[0], fundamental_matrix(P, Q))
    P, Q = pair(seed, coincident=True)
    assert len(ft.realisation_space(P, Q)) == 3 and fundamental_matrix(P, Q).is_zero()


def test_fundamental_from_cameras_at_infinity():
    for P, Q in ((I0, AT_INF), (AT_INF, P1), pair(7)):
        F = ft.fundamental_from_cameras(P, Q)
        assert F.rank() == 2 and prop(F, fundamental_matrix(P, Q)) and ft.is_realisation(F, P, Q)


# ---------------------------------------------------------------------------------------------------------------
# Proposition 2.4 and make_centres_finite
# ---------------------------------------------------------------------------------------------------------------

ADVERSARIAL = [Vector([0, 0, 1, 0]), Matrix([[0, 0, 1, 1], [1, 2, 3, 1], [3, -1, 2, 1]]).nullspace()[0],
               Matrix([[5, 7, -3, 1], [1, 0, 0, 0], [0, 1, 0, 0]]).nullspace()[0]]


def test_make_centres_finite_on_centres_blocking_its_fixed_planes():
    """Regression: these three centres lie on all seven planes make_centres_finite used to try (it raised)."""
    src = RandomSource(3)
    cs = [cams.camera_with_centre(src, c) for c in ADVERSARIAL]
    H = rz.make_centres_finite(cs)
    assert all(Camera(P.matrix @ H.inverse()).is_finite for P in cs)
    nf = ft.normal_form([I0] + cs)
    assert nf.transformed[0].matrix == ft.I0 and all(P.is_finite for P in nf.transformed[1:])


def test_plane_avoiding_terminates_on_points_blocking_small_k():
    # x_4 + x_1 k + x_2 k^2 + x_3 k^3 vanishes at k = 0, 1, 2 for (x_1, x_2, x_3, x_4) = (2, -3, 1, 0)
    pts = [Vector([2, -3, 1, 0]), Vector([-3, 1, 0, 2]), Vector([0, 0, 0, 1]), Vector([1, 0, 0, -3])]
    v = ft.plane_avoiding(pts)
    assert all(Vector(list(v) + [1]).dot(x) != 0 for x in pts)
    with pytest.raises(Exception):
        ft.plane_avoiding([Vector([0, 0, 0, 0])])


# ---------------------------------------------------------------------------------------------------------------
# factorisations, Lemma 2.6, Theorem 2.7, §2:2.3
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(4))
def test_factor_into_cameras_and_lemma_26(seed):
    P, Q = pair(seed)
    F = fundamental_matrix(P, Q)
    t, M = ft.factor_into_cameras(F)
    assert skew(t) @ M == F and M.det() != 0
    t1, M1 = ft.factor_into_cameras(F, a=[1, -2, 3])
    t2, M2 = t1 * 3, M1 / 3  # another factorisation of the same F
    k, a = ft.lemma_26_relation(t, M, t2, M2)
    assert t2 == t * k and M2 == (M + t.column() @ a.row()) / k
    ts, Ms = ft.factor_into_cameras(F, a=[0, 0, 0])  # M_0 itself: rank 2, a camera at infinity
    assert Ms.rank() == 2 and skew(ts) @ Ms == F
    # a factorisation of another F is not related
    assert ft.lemma_26_relation(t, M, t2, M2 + identity(3)) is None


def test_factorisation_rejects_rank_deficient_F():
    for bad in (Matrix([[1, 2, 3], [2, 4, 6], [1, 2, 3]]), identity(3)):
        with pytest.raises(InputError):
            ft.factor_into_cameras(bad)


def test_svd_factorisation_exact_and_float():
    src = RandomSource(2)
    U, V = gen.rotation(src, 3) * -1, gen.rotation(src, 3)
    F, S, M = ft.svd_factorisation(U, 3, 2, V, 0)
    assert S @ M == F and M.det() == 0 and ft.vector_of_skew(S) == U.col(2) * (-U.det())
    with pytest.raises(InputError, match="orthogonal"):
        ft.svd_factorisation(identity(3) * 2, 3, 2, V, 1)
    rng = np.random.default_rng(0)
    G = rng.normal(size=(3, 3))
    Sf, Mf, tf = ffl.svd_factorisation(G, 1.0)
    Uu, d, Vt = np.linalg.svd(G)
    assert np.allclose(Sf @ Mf, Uu @ np.diag([d[0], d[1], 0]) @ Vt)  # the closest rank-2 matrix
    assert np.allclose(Sf, -Sf.T) and np.allclose(Sf @ tf, 0)
    P, Q = pair(4, finite=True)
    assert np.allclose(ffl.fundamental_213(P.to_numpy(), Q.to_numpy()), ft.fundamental_213(P, Q).to_numpy())


@pytest.mark.parametrize("seed", range(4))
def test_relating_homography(seed):
    P, Q = pair(seed)
    H = gen.homography(RandomSource(seed + 50), 4)
    P2, Q2 = Camera(P.matrix @ H.inverse() * 3), Camera(Q.matrix @ H.inverse() * -2)
    Hr, rho = ft.relating_homography((P, Q), (P2, Q2))
    assert P.matrix @ Hr.inverse() == P2.matrix and Q.matrix @ Hr.inverse() == Q2.matrix * rho
    R, R2 = pair(seed + 100)
    assert ft.relating_homography((P, Q), (R, R2)) is None


def test_reconstruct_point_and_its_degenerate_cases():
    F = ft.fundamental_from_cameras(I0, P1)
    t, M = ft.factor_into_cameras(F)
    R2 = Camera(hstack([M, t]))
    H, _ = ft.relating_homography((I0, P1), (I0, R2))
    X = H @ Vector([2, -1, 3, 5])
    u, u2 = ft.I0 @ X, R2.matrix @ X
    x, alpha, beta = ft.reconstruct_point(M, t, u, u2)
    assert ft.I0 @ x == u and R2.matrix @ x == u2 * beta and projectively_equal(x, X)
    with pytest.raises(PointError, match="epipole of image 2"):
        ft.reconstruct_point(M, t, u, t)
    e1 = ft.I0 @ R2.cramer_center                          # image-1 epipole, u' elsewhere
    with pytest.raises(PointError, match="epipole of image 1"):
        ft.reconstruct_point(M, t, e1, u2)
    with pytest.raises(PointError, match="epipolar constraint"):
        ft.reconstruct_point(M, t, u, u2 + Vector([1, 0, 0]))


# ---------------------------------------------------------------------------------------------------------------
# the gauge (§2:1.5)
# ---------------------------------------------------------------------------------------------------------------

def test_stabiliser_dimensions():
    assert len(gauge.canonical_stabiliser()) == 5 and len(gauge.plane_fixing_stabiliser()) == 2
    assert gauge.stabilises_canonical_camera(ft.plane_homography([1, 2, 3], 5))
    assert not gauge.stabilises_canonical_camera(Matrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]))


@pytest.mark.parametrize("m", [2, 3])
def test_ba_nullity_is_four_plus_scales(m):
    inst = _part2_common._reconstruction(RandomSource(m), m)
    nz = gauge.ba_nullity(inst["cameras"], inst["points"])
    assert nz["projective_freedom"] == 4 and nz["gauge_spans_null_space"]
    J = gauge.ba_jacobian(inst["cameras"], inst["points"])
    g = gauge.gauge_directions(inst["cameras"], inst["points"])
    wrong = Vector([x + (1 if i == 0 else 0) for i, x in enumerate(g[0])])   # a tampered gauge direction
    assert not (J @ wrong).is_zero()


def test_ba_jacobian_matches_sympy():
    cs, pts = [I0, P1], [Vector([1, 2, 3]), Vector([2, -1, 1])]
    J = gauge.ba_jacobian(cs, pts)
    xs = sp.symbols("x0:6")
    ps = sp.symbols("p0:12")
    Pm = sp.Matrix(3, 4, ps)
    res = []
    for Pc in (sp.Matrix(ft.I0.to_fractions()), Pm):
        for j in range(2):
            y = Pc * sp.Matrix([xs[3 * j], xs[3 * j + 1], xs[3 * j + 2], 1])
            res += [y[0] / y[2], y[1] / y[2]]
    at = dict(zip(xs, [1, 2, 3, 2, -1, 1]))
    at.update(zip(ps, [sp.Rational(str(v)) for v in P1.matrix.to_strings() for v in v]))
    Js = sp.Matrix(res).jacobian(list(xs) + list(ps)).subs(at)
    assert sp.Matrix(J.to_fractions()) == Js


def test_coincident_centres_add_null_directions():
    """The nullity is not a constant: a free camera with the centre of P_0 leaves the depths free."""
    cs = [I0, Camera([[1, 2, 0, 0], [0, 1, 1, 0], [2, 0, 3, 0]])]
    pts = [Vector(v) for v in ([1, 2, 3], [2, -1, 1], [0, 1, 4], [3, 3, 1], [-1, 2, 2], [1, -3, 5], [2, 2, -1],
                               [4, 0, 3])]
    assert gauge.ba_nullity(cs, pts)["projective_freedom"] > 4
    with pytest.raises(InputError):
        gauge.ba_jacobian([P1, I0], pts)


# ---------------------------------------------------------------------------------------------------------------
# the oriented epipolar constraint and its question
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(5))
def test_kappa_is_minus_one_for_every_pair(seed):
    P, Q = pair(seed)
    assert oe.camera_kappa(P, Q)[0] == -1
    assert oe.camera_kappa(Q.scaled(-2), P.scaled(3))[0] == -1


def test_oriented_sign_with_fractions():
    P, Q = I0, Camera([[1, 0, 0, -2], [0, 1, 0, 0], [0, 0, 1, 1]])
    _, F, e2 = oe.camera_kappa(P, Q)
    Ff = [[Fraction(str(x)) for x in r] for r in F.to_strings()]
    for X, expect in (([0, 0, 4, 1], 1), ([0, 1, -3, 1], 1), ([2, 0, fmpq(-1, 2), 1], -1)):
        X = Vector(X)
        u, u2 = P.matrix @ X, Q.matrix @ X
        w, w2 = u[2], u2[2]
        a, b = [Fraction(str(v)) for v in (u / w).to_strings()], [Fraction(str(v)) for v in (u2 / w2).to_strings()]
        e = [Fraction(str(v)) for v in e2.to_strings()]
        cr = [e[1] * b[2] - e[2] * b[1], e[2] * b[0] - e[0] * b[2], e[0] * b[1] - e[1] * b[0]]
        val = sum(cr[i] * sum(Ff[i][j] * a[j] for j in range(3)) for i in range(3))
        assert (val > 0) - (val < 0) == -expect == oe.oriented_sign(F, e2, u / w, u2 / w2)


def test_question_on_the_examples():
    out = ask(load_instance(EXAMPLES / "oriented_epipolar.json"), "oriented-epipolar")
    assert out["answer"] == [True, True, True, False] and out["checked"]
    assert out["kappa"] == -1 and out["agrees"] == [True] * 4 and out["agrees_with_chirality"] == [True] * 4
    assert out["chirality"] == [[1, 1], [1, 1], [-1, -1], [-1, 1]]
    outF = ask(load_instance(EXAMPLES / "oriented_epipolar_F.json"), "oriented-epipolar")
    assert outF["answer"] == out["answer"] and outF["checked"] and outF["reference"] == 0
    assert all(r == 0 for r in outF["residuals"])


def test_question_at_the_epipoles_and_off_the_epipolar_line():
    inst = load_instance(EXAMPLES / "oriented_epipolar.json")
    P, Q = (Camera(M) for M in inst["cameras"])
    e1, e2 = P.matrix @ Q.cramer_center, Q.matrix @ P.cramer_center
    inst["image_points"] = [[Vector([0, 0, 1]), Vector([Fraction(-2, 5), 0, 1])], [e1, e2],
                            [Vector([1, 1, 1]), Vector([5, 1, 1])]]
    out = ask(inst, "oriented-epipolar")
    assert out["signs"][1] == 0 and out["answer"][1] is None and out["agrees"][1] is None
    assert out["residuals"][2] != 0 and out["answer"][2] is None and out["checked"]


def run_cli(tmp_path, data, *args):
    f = tmp_path / "inst.json"
    f.write_text(json.dumps(data))
    p = subprocess.run([sys.executable, "-m", "exactchiral.cli", "check", str(f), "-q", "oriented-epipolar", *args],
                       capture_output=True, text=True, cwd=ROOT)
    return p


BAD = [
    ({"F": [[1, 0, 0], [0, 0, 0], [0, 0, 0]], "image_points": [[[0, 0, 1], [1, 0, 1]]]}, "F: a fundamental matrix"),
    ({"F": [[0, 1, 0], [-1, 0, -2], [0, 2, 0]], "image_points": [[[0, 0, 1]]]}, "image_points[0]"),
    ({"F": [[0, 1, 0], [-1, 0, -2], [0, 2, 0]], "image_points": [[[0, 0, 0], [1, 0, 1]]]}, "zero vector"),
    ({"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, -2], [0, 1, 0, 0], [0, 0, 1, 1]]],
      "F": [[1, 0, 0], [0, 1, 0], [0, 0, 0]], "image_points": [[[0, 0, 1], [1, 0, 1]]]}, "F: not proportional"),
    ({"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[2, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 0]]],
      "image_points": [[[0, 0, 1], [1, 0, 1]]]}, "centres coincide"),
    ({"image_points": [[[0, 0, 1], [1, 0, 1]]]}, "F or cameras"),
]


@pytest.mark.parametrize("data, msg", BAD)
def test_question_bad_inputs_exit_2_with_one_line(tmp_path, data, msg):
    p = run_cli(tmp_path, data)
    assert p.returncode == 2, p.stdout + p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and msg in lines[0] and "Traceback" not in p.stderr


# ---------------------------------------------------------------------------------------------------------------
# proofs
# ---------------------------------------------------------------------------------------------------------------

PROOFS = ["hartley_mundy_proposition_2_2", "hartley_mundy_proposition_2_2_identity",
          "hartley_mundy_proposition_2_5", "hartley_mundy_equation_2_13_oriented"]


@pytest.mark.parametrize("name", PROOFS)
def test_proofs_expand_to_zero(name):
    assert expand_proof(name)["ok"]


def test_a_wrong_identity_does_not_expand_to_zero():
    """Negative controls for the proof helpers: the adjugate in place of the cofactor, and kappa = +1."""
    load_proof("hartley_mundy_proposition_2_2_identity")
    import _fundamental as fh  # noqa: E402  (proofs/ is on sys.path once a proof is loaded)
    from exactchiral.polynomials import PolyContext, adjugate, cramer_center, matmul

    Pc = PolyContext({"m": (3, 3), "t": (3, 1)})
    M, t = Pc.matrix("m"), Pc.vector("t")
    Mt = [r[0] * t[0] + r[1] * t[1] + r[2] * t[2] for r in M]
    bad = [d for _, d, _ in fh.entries_zero("adj", matmul(adjugate(M), fh.skew(t)), matmul(fh.skew(Mt), M))]
    assert any(len(d) for d in bad)
    Pc = PolyContext({"a": (3, 4), "b": (3, 4)})
    A, B = Pc.matrix("a"), Pc.matrix("b")
    c = cramer_center(A)
    e2 = [sum((B[i][k] * c[k] for k in range(1, 4)), B[i][0] * c[0]) for i in range(3)]
    plus = [d for _, d, _ in fh.entries_zero("+", matmul(fh.fundamental_519(A, B), A), matmul(fh.skew(e2), B))]
    assert any(len(d) for d in plus)


# ---------------------------------------------------------------------------------------------------------------
# the claims
# ---------------------------------------------------------------------------------------------------------------

ERRATA = {"hartley-mundy/equation-2.11": "typo", "hartley-mundy/proposition-2.1/4": "typo",
          "hartley-mundy/proposition-2.1/6": "typo", "hartley-mundy/section-2.2.2/realisation-ambiguity": "typo",
          "hartley-mundy/section-2.2.2/general-form-of-H": "error",
          "hartley-mundy/section-2.1.5/free-parameters": "error",
          "hartley-mundy/section-2.2.3/point-reconstruction": "reading", "hartley-mundy/theorem-2.8": "reading"}
PROVED = {"hartley-mundy/equation-2.13/oriented", "hartley-mundy/proposition-2.2",
          "hartley-mundy/proposition-2.2/identity", "hartley-mundy/proposition-2.5"}
VERIFIED = {"hartley-mundy/section-2.2/essential-matrix", "hartley-mundy/equation-2.12", "hartley-mundy/equation-2.13",
            "hartley-mundy/proposition-2.1/1", "hartley-mundy/proposition-2.1/2", "hartley-mundy/proposition-2.1/3",
            "hartley-mundy/proposition-2.1/5", "hartley-mundy/proposition-2.3",
            "hartley-mundy/section-2.2.2/projective-transform", "hartley-mundy/section-2.2.2/uniqueness-of-F",
            "hartley-mundy/proposition-2.4", "hartley-mundy/proposition-2.4/make-centres-finite",
            "hartley-mundy/section-2.2.2/factorisation", "hartley-mundy/section-2.2.2/factorisation/rational",
            "hartley-mundy/lemma-2.6", "hartley-mundy/theorem-2.7"}


@pytest.mark.parametrize("cid", sorted(set(ERRATA) | PROVED | VERIFIED))
def test_section_22_claim_status(cid):
    rec = run_claim(get_claim(cid), seed=3)
    want = "erratum" if cid in ERRATA else ("proved" if cid in PROVED else "verified")
    assert rec["status"] == want, rec["detail"]
    assert "shortfall" not in rec
    if cid in ERRATA:
        assert rec["erratum_kind"] == ERRATA[cid]
    if rec["float"]["instances"]:
        assert rec["float"]["disagree"] == 0


def test_generators_reach_the_edge_cases():
    kinds, coincident, infinite, negative = set(), False, False, False
    for i in range(60):
        inst = _part2_common.gen_general_pair(instance_source(0, "g", i))
        kinds.add(inst["point_kind"])
        coincident |= inst["coincident"]
        infinite |= not inst["P"].is_finite or not inst["Q"].is_finite
        negative |= inst["P"].det_G < 0
    assert kinds == {"finite", "infinity", "baseline", "behind"} and coincident and infinite and negative
    assert any(part2_2_2.gen_theorem_28(instance_source(0, "t", i))["baseline"] for i in range(8))
    assert any(part2_2_2.gen_cameras_24(instance_source(0, "c", i))["adversarial"] for i in range(12))


def test_printed_forms_hold_where_they_should():
    """The printed-form predicates are not constant False: each holds on some instance."""
    amb = get_claim("hartley-mundy/section-2.2.2/realisation-ambiguity").erratum.printed_check
    # (P'H, PH) realises F when F^T ~ F: a pure translation has F = [t]_x, skew-symmetric
    P, Q = I0, Camera([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]])   # pure translation: F = [t]_x is skew
    assert amb({"P": P, "Q": Q, "H": identity(4)}).ok
    gh = get_claim("hartley-mundy/section-2.2.2/general-form-of-H").erratum.printed_check
    assert gh({"v": Vector([1, 2, 3]), "k": fmpq(1)}).ok and not gh({"v": Vector([1, 2, 3]), "k": fmpq(3)}).ok
    pr = get_claim("hartley-mundy/section-2.2.3/point-reconstruction").erratum.printed_check
    w = part2_2_2._baseline_witness()
    assert not pr(w).ok and pr({**w, "X": Vector([2, -1, 3, 5])}).ok


PRINTED = sorted(ERRATA) + ["hartley-mundy/equation-1.3", "hartley-mundy/section-1.3/finite-camera-kr"]


@pytest.mark.parametrize("cid", PRINTED)
def test_printed_checks_run_on_generated_instances(cid):
    """Each printed-form predicate works on its claim's own generator (a counterexample search runs it there) and
    never crashes there."""
    c = get_claim(cid)
    outs = [c.erratum.printed_check(c.generate(instance_source(9, cid, i))) for i in range(6)]
    assert all(isinstance(o.ok, bool) for o in outs)
