"""Seed 002 Part IV core: chi, the signed centre, (4.1)-(4.3), quasi-affine maps (two independent decisions),
plane separation, the Jacobian of a projectivity, and the symbolic proofs."""

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import generate as gen
from exactchiral import strategies as xst
from exactchiral.chirality import hartley as hm
from exactchiral.claims.proofs import run_proof
from exactchiral.cones.certificates import check_feasibility
from exactchiral.errors import CameraError, PointError, ShapeError
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector, sign

SEEDS = st.integers(0, 10 ** 9)


def _question(q):
    return {k: v for k, v in q.items() if k in ("strict", "nonstrict", "equal", "strict_rhs", "nonstrict_rhs",
                                               "equal_rhs", "n")}


@given(xst.cameras(height=6), xst.points(height=8), xst.homographies(height=4), SEEDS)
@settings(max_examples=40)
def test_centre_chi_and_equations_4_1_to_4_3(P, x, H, seed):
    src = gen.RandomSource(seed)
    v = gen.integer_vector(src, 4, 5, nonzero=False)
    c = hm.signed_centre(P)
    assert c == P.cramer_center and c[3] == P.det_G and (P.matrix @ c).is_zero()
    assert hm.augmented_det(P, v) == v.dot(c)
    assert hm.signed_centre(Camera(-P.matrix)) == -c  # c flips with P
    P2 = Camera(P.matrix @ H.inverse())
    assert hm.signed_centre(P2) == (H @ c) / H.det()  # (4.2), with its sign
    if hm.camera_w(P, x) == 0:
        with pytest.raises(PointError):
            hm.chi_sign(x, P)
        return
    s = hm.chi_sign(x, P)
    assert s == sign(x[3] * c[3] * hm.camera_w(P, x)) == sign(hm.chi_value(x, P)) == sign(hm.chi_cubed(x, P))
    assert hm.chi_cubed(x * -3, Camera(P.matrix * fmpq(-2, 7))) == hm.chi_cubed(x, P)  # Definition 4.2
    assert hm.chi_sign(H @ x, P2) == hm.predicted_cheirality(H, x, P)  # (4.3)
    if x[3] != 0:
        assert hm.in_front(x, P) == (s > 0) == (P.depth_sign(x) > 0)  # Prop. 4.3 and seed 000 depth


def test_chi_special_values_and_errors():
    P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert hm.chi_sign([1, 2, 3, 0], P) == 0  # on the plane at infinity
    Pinf = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [1, 1, 0, 0]])  # det M = 0
    assert hm.chi_sign([1, 2, 3, 1], Pinf) == 0 and hm.signed_centre(Pinf)[3] == 0
    with pytest.raises(CameraError):
        hm.normalized(Pinf)
    with pytest.raises(PointError):
        hm.chi_sign([1, 2, 0, 1], P)  # principal plane: chi infinite
    with pytest.raises(PointError):
        hm.in_front([1, 2, 3, 0], P)
    with pytest.raises(ShapeError):
        hm.signed_centre([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(PointError):
        hm.hat([1, 2, 0])
    assert hm.in_front([0, 0, 5, 1], P) and not hm.in_front([0, 0, -5, 1], P)  # [I | 0] sees z > 0


def _qa_instance(src):
    n = src.choice((1, 2, 3))
    pts = [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1]) for _ in range(src.integer(1, 6))]
    mode = src.choice(("random", "through", "near"))
    H = gen.invertible_matrix(src, n + 1, 4, det_sign=src.choice((1, -1)))
    if mode != "random":
        t = src.choice(pts)
        h = list(H.row(n))
        h[n] = 0
        h[n] = -Vector(h).dot(t)
        if mode == "near":
            h[n] += fmpq(1, 2 ** src.integer(25, 45))
        M = Matrix([list(H.row(i)) for i in range(n)] + [h])
        if M.det() != 0:
            H = M
    return H, pts


@given(SEEDS)
@settings(max_examples=60)
def test_quasi_affine_two_decisions_agree_and_are_certified(seed):
    H, pts = _qa_instance(gen.RandomSource(seed))
    a, b = hm.quasi_affine_by_hull(H, pts), hm.quasi_affine_by_signs(H, pts)
    assert a.quasi_affine == b.quasi_affine
    assert check_feasibility(_question(a.question), a.certificate)
    if not a.quasi_affine:
        z = a.hull_point
        assert H.row(H.nrows - 1).dot(z) == 0
        assert all(l >= 0 for l in a.coefficients) and sum(a.coefficients) == 1
    if a.quasi_affine:  # inverse and plane separation (Prop. 4.23)
        img = [hm.hat(H @ p) for p in pts]
        assert hm.is_quasi_affine(H.inverse(), img)


def test_quasi_affine_rejects_points_at_infinity():
    with pytest.raises(PointError):
        hm.quasi_affine_by_hull(Matrix([[1, 0], [0, 1]]), [[1, 0]])


@given(SEEDS, st.sampled_from((2, 3)))
@settings(max_examples=30)
def test_jacobian_det(seed, n):
    src = gen.RandomSource(seed)
    H = gen.invertible_matrix(src, n + 1, 5, det_sign=src.choice((1, -1)))
    x = Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1])
    w = H.row(n).dot(x)
    if w == 0:
        with pytest.raises(PointError):
            hm.jacobian_det(H, x)
        return
    assert hm.jacobian_det(H, x) == H.det() / w ** (n + 1)


def test_planar_homography_and_frames():
    us = [Vector(u) for u in ([0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1], [3, 5, 1])]
    H0 = Matrix([[2, 1, 0], [0, 1, 3], [1, 0, 1]])
    vs = [H0 @ u for u in us]
    H = hm.planar_homography(us, vs)
    assert all((H @ u).cross(v).is_zero() for u, v in zip(us, vs))
    with pytest.raises(PointError):
        hm.standard_frame([[0, 0, 1], [1, 0, 1], [2, 0, 1], [1, 1, 1]])


@pytest.mark.parametrize("name", ["hartley_mundy_definition_4_8", "hartley_mundy_equation_4_2",
                                  "hartley_mundy_equation_4_3", "hartley_mundy_proposition_4_17",
                                  "hartley_mundy_proposition_4_18", "hartley_mundy_proposition_4_22"])
def test_symbolic_proofs_pass(name):
    r = run_proof(name)
    assert r["ok"] and r["identities"]


def test_jacobian_identity_can_fail():
    """The proof's identity is not vacuous: with the wrong power of w it does not expand to zero."""
    import sys

    from exactchiral.claims.proofs import proofs_dir

    sys.path.insert(0, str(proofs_dir()))
    from _jacobian import jacobian_identity

    lhs, rhs, _ = jacobian_identity(3)
    assert (lhs - rhs).is_zero()
    assert not (lhs + rhs).is_zero()  # the sign matters: det J = +det H / w^4
