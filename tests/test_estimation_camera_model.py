"""Seed 002 Part I: the camera model (exactchiral.estimation.camera_model), exact K, R, c (estimation.kr) and the
numpy RQ beside it (floating.kr), and the Part I claims.

Independent references: sympy (the Cholesky factor of J A J, symbolic derivatives), hand computations from the
report's formulas.
"""

import numpy as np
import pytest
import sympy as sp
from flint import fmpq

from exactchiral import generate as gen
from exactchiral.claims.base import get_claim
from exactchiral.claims.hartley_mundy import part1
from exactchiral.claims.runner import instance_source, run_claim
from exactchiral.errors import CameraError, PointError, ShapeError
from exactchiral.estimation import camera_model as cm
from exactchiral.estimation.kr import KRDecomposition, kr_decomposition
from exactchiral.floating import kr as fkr
from exactchiral.generate import RandomSource
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector, identity

I0 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


def sym(M):
    return sp.Matrix([[sp.Rational(str(x)) for x in row] for row in M.to_strings()])


# ---------------------------------------------------------------------------------------------------------------
# (1.1)-(1.8)
# ---------------------------------------------------------------------------------------------------------------

def test_central_projection_by_hand():
    assert cm.basic_pinhole(2, [1, 4, 8]) == Vector([fmpq(1, 4), 1])
    assert cm.focal_plane_intersection(2, [1, 4, 8]) == Vector([fmpq(1, 4), 1, 2])
    assert cm.focal_plane_intersection(2, [1, 4, -8]) == Vector([fmpq(-1, 4), -1, 2])  # behind: still central
    assert cm.principal_offset_matrix(2, 3, 5) @ Vector([1, 1, 2, 1]) == Vector([8, 12, 2])  # (f x + z p_u, ...)
    assert cm.principal_offset(2, 3, 5, [1, 1, 2]) == Vector([4, 6])
    with pytest.raises(PointError):
        cm.basic_pinhole(1, [1, 2, 0])
    with pytest.raises(ShapeError):
        cm.basic_pinhole(1, [1, 2])


def test_ccd_and_projective_calibration_matrices():
    K = cm.ccd_calibration(2, 3, 5, 1, -1)
    assert K == Matrix([[6, 0, 3], [0, 10, -5], [0, 0, 1]])
    assert cm.calibration_matrix(1, 2, 3, 4, 5) == Matrix([[1, 5, 3], [0, 2, 4], [0, 0, 1]])
    R = cm.cayley_rotation([1, 2, -3])
    assert R @ R.T == identity(3) and R.det() == 1
    P = cm.camera_from_krc(K, R, [1, 2, 3])
    assert P.center_affine == Vector([1, 2, 3])
    with pytest.raises(CameraError):
        cm.camera_from_krc(Matrix([[1, 0, 0], [0, 0, 0], [0, 0, 1]]), R, [0, 0, 0])


# ---------------------------------------------------------------------------------------------------------------
# the hierarchy
# ---------------------------------------------------------------------------------------------------------------

def sympy_K(P):
    """The upper-triangular positive-diagonal K with K K^T = M M^T / (M M^T)_33, from sympy's Cholesky of
    J A J (J the exchange matrix): independent of estimation.kr."""
    M = sym(P.matrix)[:, :3]
    A = M * M.T / (M * M.T)[2, 2]
    J = sp.Matrix([[0, 0, 1], [0, 1, 0], [1, 0, 0]])
    L = (J * A * J).cholesky(hermitian=False)
    return J * L * J


@pytest.mark.parametrize("seed", range(6))
def test_predicates_agree_with_sympy_cholesky(seed):
    src = RandomSource(seed)
    inst = part1.gen_hierarchy(src)
    P = inst["P"]
    if not P.is_finite:
        assert cm.camera_class(P) == "general projective"
        return
    K = sympy_K(P)
    assert cm.is_zero_skew(P) == (K[0, 1] == 0)
    assert cm.is_pinhole(P) == (K[0, 1] == 0 and sp.simplify(K[0, 0] - K[1, 1]) == 0)
    assert cm.is_calibrated(P) == (sp.simplify(K - sp.eye(3)) == sp.zeros(3, 3))
    assert cm.camera_class(P) == inst["level"]


def test_hierarchy_by_hand_and_scale_invariance():
    assert cm.camera_class(Camera(I0)) == "calibrated"
    assert cm.camera_class(Camera(I0).scaled(-3)) == "calibrated"
    pin = cm.camera_from_krc(cm.pinhole_calibration(2, 1, 1), identity(3), [0, 0, 0])
    assert cm.camera_class(pin) == "pinhole" and cm.camera_class(pin.scaled(-1)) == "pinhole"
    ccd = cm.camera_from_krc(cm.calibration_matrix(2, 3, 0, 0), identity(3), [0, 0, 0])
    assert cm.camera_class(ccd) == "zero-skew"
    skewed = cm.camera_from_krc(cm.calibration_matrix(2, 3, 0, 0, 1), identity(3), [0, 0, 0])
    assert cm.camera_class(skewed) == "finite"
    assert cm.camera_class(Camera([[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 1]])) == "general projective"
    with pytest.raises(CameraError):
        cm.camera_class([[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 0]])
    assert not cm.is_general_projective([[1, 0, 0, 0], [2, 0, 0, 0], [0, 0, 1, 0]])


# ---------------------------------------------------------------------------------------------------------------
# degrees of freedom
# ---------------------------------------------------------------------------------------------------------------

POINT = {"f": 3, "ku": 3, "kv": 5, "s": 1, "pu": 2, "pv": -1, "w1": 1, "w2": -2, "w3": 1, "c1": 1, "c2": 2,
         "c3": -1, **{f"m{i}{j}": (i * j + i) % 5 + 1 for i in range(1, 4) for j in range(1, 4)},
         **{f"p{i}{j}": (2 * i + j * j) % 7 - 3 for i in range(1, 4) for j in range(1, 5)}}


@pytest.mark.parametrize("model, dim", [("pinhole", 9), ("ccd", 10), ("projective", 11), ("calibrated", 6),
                                        ("finite", 11), ("general", 11)])
def test_tangent_dimensions(model, dim):
    d = cm.tangent_dimension(model, POINT)
    assert d["dimension"] == dim


def test_jacobian_matches_sympy_derivatives():
    names = cm.model_parameters("projective")
    syms = sp.symbols(names)
    env = dict(zip(names, syms))
    w = [env["w1"], env["w2"], env["w3"]]
    n = sum(x * x for x in w)
    Sx = sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    Rt = (1 - n) * sp.eye(3) + 2 * sp.Matrix(w) * sp.Matrix(w).T + 2 * Sx
    K = sp.Matrix([[env["ku"], env["s"], env["pu"]], [0, env["kv"], env["pv"]], [0, 0, 1]])
    c = sp.Matrix([env["c1"], env["c2"], env["c3"]])
    P = (K * Rt).row_join(-(K * Rt) * c)
    Js = sp.Matrix(list(P)).jacobian(syms).subs({s: POINT[str(s)] for s in syms})
    J, _ = cm.jacobian("projective", POINT)
    assert sym(J) == Js


def test_tangent_dimension_can_drop():
    """Negative control: at f = 0 the pinhole parametrisation is degenerate and the computed dimension drops."""
    assert cm.tangent_dimension("pinhole", {**POINT, "f": 0})["dimension"] < 9


# ---------------------------------------------------------------------------------------------------------------
# K, R, c exactly, and the float RQ
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("det_sign", [1, -1])
def test_kr_decomposition_both_signs(det_sign):
    src = RandomSource(11 + det_sign)
    P = gen.camera(src, 6, det_sign=det_sign)
    d = kr_decomposition(P)
    assert d.sigma == det_sign and d.certificate_holds() and d.camera_matches(P)
    assert all(d.symbolic_check().values())
    K, R = d.K(), d.R()
    assert sp.simplify(d.scale() * K * R - sym(P.matrix)[:, :3]) == sp.zeros(3, 3)
    assert sympy_K(P).equals(K)
    assert (d.scale() < 0) == (det_sign < 0)


def test_kr_certificate_rejects_wrong_decompositions():
    P = gen.camera(RandomSource(5), 6)
    d = kr_decomposition(P)
    fields = {f: getattr(d, f) for f in ("M", "sigma", "a33", "d1", "d2", "b12", "p", "Q", "c")}
    wrong = [dict(fields, sigma=-d.sigma),                       # det R = -1
             dict(fields, d1=d.d1 * 4),                          # K K^T != A'
             dict(fields, d2=fmpq(0)),                           # boundary: not positive
             dict(fields, b12=-d.b12 if d.b12 else fmpq(1)),     # wrong skew
             dict(fields, Q=Matrix.from_rows([-d.Q.row(0), d.Q.row(1), d.Q.row(2)]))]  # R orthogonal, U Q != M
    for w in wrong:
        assert not KRDecomposition(**w).certificate_holds()
    assert not KRDecomposition(**dict(fields, c=d.c + Vector([1, 0, 0]))).camera_matches(P)


def test_kr_of_minus_identity_and_camera_at_infinity():
    d = kr_decomposition(Camera([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0]]))
    assert d.sigma == -1 and d.K() == sp.eye(3) and d.R() == sp.eye(3) and d.scale() == -1
    with pytest.raises(CameraError, match="at infinity"):
        kr_decomposition(Camera([[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 1]]))


@pytest.mark.parametrize("seed", range(4))
def test_float_rq(seed):
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(3, 3))
    K, R = fkr.rq(M)
    assert np.allclose(K @ R, M) and np.allclose(np.tril(K, -1), 0) and np.all(np.diag(K) > 0)
    assert np.allclose(R @ R.T, np.eye(3)) and np.sign(np.linalg.det(R)) == np.sign(np.linalg.det(M))
    P = np.hstack([M, rng.normal(size=(3, 1))])
    K, R, c, lam = fkr.kr_decomposition(P)
    assert np.allclose(lam * fkr.camera_from_krc(K, R, c), P) and np.isclose(np.linalg.det(R), 1) and K[2, 2] == 1


# ---------------------------------------------------------------------------------------------------------------
# the claims
# ---------------------------------------------------------------------------------------------------------------

PART1 = ["hartley-mundy/equation-1.1", "hartley-mundy/equation-1.2", "hartley-mundy/equation-1.3",
         "hartley-mundy/section-1.3/world-to-camera", "hartley-mundy/equation-1.4", "hartley-mundy/equation-1.5",
         "hartley-mundy/equation-1.6",
         "hartley-mundy/equation-1.7", "hartley-mundy/equation-1.8", "hartley-mundy/section-1.3/finite-camera-kr",
         "hartley-mundy/equation-1.9", "hartley-mundy/section-1.3/hierarchy"]
ERRATA = {"hartley-mundy/equation-1.3": "typo", "hartley-mundy/section-1.3/finite-camera-kr": "reading"}


@pytest.mark.parametrize("cid", PART1)
def test_part1_claim_status(cid):
    rec = run_claim(get_claim(cid), seed=1)
    assert rec["status"] == ("erratum" if cid in ERRATA else "verified"), rec["detail"]
    if cid in ERRATA:
        assert rec["erratum_kind"] == ERRATA[cid]
    assert rec["checked"] >= rec["instances"] // 2


def test_printed_13_holds_where_it_should():
    """The printed (1.3) is not refuted trivially: it holds when z = 1 or the principal point is 0."""
    c = get_claim("hartley-mundy/equation-1.3")
    assert c.erratum.printed_check({"f": fmpq(2), "p": Vector([3, 5]), "x": Vector([1, 1, 1]), "t": 1}).ok
    assert c.erratum.printed_check({"f": fmpq(2), "p": Vector([0, 0]), "x": Vector([1, 1, 3]), "t": 1}).ok
    assert not c.erratum.printed_check(c.erratum.witness_instance()).ok


def test_generators_reach_every_level_and_both_signs():
    levels = {part1.gen_hierarchy(instance_source(0, "h", i))["level"] for i in range(40)}
    assert levels == set(cm.HIERARCHY)
    signs = {part1.gen_finite_camera(instance_source(0, "k", i))["P"].det_G > 0 for i in range(20)}
    assert signs == {True, False}
    zs = [part1.gen_projection(instance_source(0, "p", i))["x"][2] for i in range(40)]
    assert any(z > 0 for z in zs) and any(z < 0 for z in zs) and any(z == 0 for z in zs)


def test_a_wrong_hierarchy_check_is_refuted():
    """The hierarchy claim is not vacuous: a camera labelled one level too fine is a counterexample."""
    c = get_claim("hartley-mundy/section-1.3/hierarchy")
    skewed = cm.camera_from_krc(cm.calibration_matrix(2, 3, 0, 0, 1), identity(3), [0, 0, 0])
    assert not c.check({"P": skewed, "level": "zero-skew"}).ok
    assert c.check({"P": skewed, "level": "finite"}).ok


def test_readme_block_runs_and_its_stated_values_hold():
    """The README's seed-002 Part I / §2:2 block: each expression line's stated value, worked out by hand:
    -M = [[2, 0, -1], [0, 3, -2], [0, 0, 1]] is already K R with R = I (zero skew, k_u = 2 != k_v = 3)."""
    import ast
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "kr_decomposition" in b]
    assert len(blocks) == 1
    expected = {"cm.camera_class(P)": "zero-skew", "d.sigma": -1,
                "d.K()": sp.Matrix([[2, 0, -1], [0, 3, -2], [0, 0, 1]]), "t": Vector([2, 3, 1])}
    ns, seen = {}, set()
    for node in ast.parse(blocks[0]).body:
        src = ast.get_source_segment(blocks[0], node)
        if isinstance(node, ast.Expr):
            value = eval(compile(ast.Expression(node.value), "<README>", "eval"), ns)
            key = next((k for k in expected if src == k), None)
            if key is None:
                assert value == 11  # the tangent-dimension line
            else:
                assert value == expected[key], src
            seen.add(src)
        else:
            exec(compile(ast.Module([node], []), "<README>", "exec"), ns)
    assert set(expected) <= seen
    from exactchiral.tensors import skew
    assert skew(ns["t"]) @ ns["M"] == ns["F"] and ns["M"].det() != 0


def test_kr_against_opencv():
    """A float peer nobody here wrote: OpenCV's decomposeProjectionMatrix (RQ) gives the exact K (normalised to
    K_33 = 1) for det M > 0; for det M < 0 it returns a rotation of det -1 or a negative diagonal, which is the
    sign issue of ERRATA E61, so the comparison is made on -P there, as the exact decomposition does."""
    from exactchiral.optional import optional_module

    cv2 = optional_module("cv2")
    if cv2 is None:
        pytest.skip("cv2 (opencv-python-headless) not installed")
    for seed in range(4):
        P = gen.camera(RandomSource(40 + seed), 6, det_sign=(-1) ** seed)
        d = kr_decomposition(P)
        Pf = P.to_numpy() * d.sigma
        K, R, C = cv2.decomposeProjectionMatrix(Pf)[:3]
        K = K / K[2, 2]
        assert np.allclose(K, np.array(d.K().evalf(), dtype=float), rtol=1e-9, atol=1e-9)
        assert np.allclose(R, np.array(d.R().evalf(), dtype=float), atol=1e-9)
        assert np.allclose((C[:3] / C[3]).ravel(), [float(x) for x in d.c])
