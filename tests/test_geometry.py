"""exactchiral.geometry: cameras, both centre representatives, principal rays, depth, arrangements, homographies
(seed 000 §2, §5.1, §7; seed 002 §1:3, Def. 4.8), and the float mirror exactchiral.floating.geometry.

Every exact identity is checked with ==, never with a tolerance; only the float-vs-exact comparison uses a
relative error bound, and only on floats.
"""

import random

import numpy as np
import pytest
import sympy
from flint import fmpq
from hypothesis import assume, given, strategies as st

from exactchiral import generate as gen
from exactchiral import strategies as xst
from exactchiral.claims.chiral_domain import lemma4 as lemma4
from exactchiral.errors import (ArrangementError, CameraError, ExactChiralError, PointError, ShapeError,
                                SingularMatrixError)
from exactchiral.floating import geometry as fgeo
from exactchiral.geometry import (N_INF, Arrangement, Camera, apply, as_homography, camera_from_blocks,
                                  camera_from_ray, delta, epipole, last_row)
from exactchiral.numbers import Matrix, Vector, oriented_equal, projectively_equal, sign, vstack

ints = st.integers(-6, 6)
nonzero_ints = st.integers(-5, 5).filter(bool)
nonzero_q = st.builds(fmpq, nonzero_ints, st.integers(1, 5))


@st.composite
def rank3_matrices(draw, finite=None):
    """3x4 integer matrices of rank 3; ``finite`` True / False forces det G != 0 / = 0, None draws either."""
    rows = [draw(st.lists(ints, min_size=4, max_size=4)) for _ in range(3)]
    want_infinite = draw(st.booleans()) if finite is None else not finite
    if want_infinite:  # G's third row a combination of the first two: det G = 0
        a, b = draw(ints), draw(ints)
        rows[2][:3] = [a * x + b * y for x, y in zip(rows[0][:3], rows[1][:3])]
    M = Matrix(rows)
    assume(M.rank() == 3)
    if finite is not None:
        assume((M[:, 0:3].det() != 0) == finite)
    return M


cameras_any = rank3_matrices().map(Camera)
finite_points = xst.points(kind="finite")


def det3(M: Matrix):
    """3x3 determinant by the rule of Sarrus (independent of numbers.Matrix.det)."""
    a = [[M[i, j] for j in range(3)] for i in range(3)]
    return (a[0][0] * a[1][1] * a[2][2] + a[0][1] * a[1][2] * a[2][0] + a[0][2] * a[1][0] * a[2][1]
            - a[0][2] * a[1][1] * a[2][0] - a[0][0] * a[1][2] * a[2][1] - a[0][1] * a[1][0] * a[2][2])


# ---------------------------------------------------------------------------------------------------------------
# centres
# ---------------------------------------------------------------------------------------------------------------

@given(cameras_any)
def test_cramer_center_is_in_the_kernel_and_c4_is_det_G(A):
    c = A.cramer_center
    assert (A.matrix @ c).is_zero()
    assert not c.is_zero()                           # rank 3: the centre is a point of P^3
    assert c[3] == A.det_G == det3(A.G)
    assert projectively_equal(c, A.matrix.nullspace()[0])  # the same point as the kernel, with a fixed sign
    assert A.is_finite == (A.det_G != 0)


@given(cameras_any, st.lists(ints, min_size=4, max_size=4))
def test_det_of_A_with_a_row_appended_is_v_dot_c(A, v):
    """seed 002 Def. 4.8: det([A; v^T]) = v^T c for the Cramer's rule centre."""
    assert vstack([A.matrix, Vector(v)]).det() == Vector(v).dot(A.cramer_center)
    for i in range(4):  # and c_i itself, by the definition c_i = (-1)^i det(A without column i), i = 1..4
        minor = Matrix([[A.matrix[r, j] for j in range(4) if j != i] for r in range(3)])
        assert A.cramer_center[i] == (-1) ** (i + 1) * det3(minor)


@given(cameras_any, nonzero_q)
def test_cramer_center_scales_by_lambda_cubed(A, lam):
    B = A.scaled(lam)
    assert B.cramer_center == A.cramer_center * lam ** 3
    assert B.det_G == A.det_G * lam ** 3
    if lam < 0:  # it flips sign with the camera
        assert oriented_equal(B.cramer_center, -A.cramer_center)


@given(rank3_matrices(finite=True).map(Camera), nonzero_q)
def test_normalised_center_is_scale_free(A, lam):
    c = A.center
    assert c[3] == 1 and (A.matrix @ c).is_zero()
    assert c == A.cramer_center / A.det_G
    assert A.center_affine == -(A.G.inverse() @ A.t)        # [-G^{-1} t; 1], computed independently
    assert Vector(list(A.center_affine) + [1]) == c
    assert A.scaled(lam).center == c
    assert Camera(A.matrix * -1).center == c


@given(rank3_matrices(finite=False).map(Camera))
def test_infinite_camera_has_a_centre_at_infinity_and_no_normalised_centre(A):
    assert not A.is_finite and A.cramer_center[3] == 0
    with pytest.raises(CameraError, match="not finite"):
        A.center
    with pytest.raises(CameraError, match="finite"):
        A.depth_sign([0, 0, 0, 1])
    with pytest.raises(CameraError, match="finite"):
        A.depth_expr([0, 0, 0, 1])
    with pytest.raises(CameraError):
        A.chirality([0, 0, 0, 1])
    assert A.principal_ray.is_zero()  # n_A = det(G) A_3^T = 0


# ---------------------------------------------------------------------------------------------------------------
# principal plane and ray
# ---------------------------------------------------------------------------------------------------------------

@given(cameras_any, nonzero_q)
def test_principal_ray_scales_by_lambda_to_the_fourth(A, lam):
    B = A.scaled(lam)
    assert B.principal_ray == A.principal_ray * lam ** 4
    assert B.principal_plane == A.principal_plane * lam
    if A.is_finite:
        assert oriented_equal(B.principal_ray, A.principal_ray)  # orientation independent of scale, sign included


@given(cameras_any)
def test_principal_ray_definition(A):
    assert A.principal_plane == A.matrix.row(2)
    assert A.principal_ray == A.matrix.row(2) * det3(A.G)
    if A.is_finite:
        assert A.principal_ray.dot(A.center) == 0  # the centre lies on its principal plane


# ---------------------------------------------------------------------------------------------------------------
# depth
# ---------------------------------------------------------------------------------------------------------------

@given(xst.cameras(), finite_points, nonzero_q, nonzero_q)
def test_depth_sign_is_invariant_under_scaling_point_and_camera(A, q, mu, lam):
    s = A.depth_sign(q)
    assert s in (-1, 0, 1)
    assert A.depth_sign(q * mu) == s
    assert A.scaled(lam).depth_sign(q) == s
    assert A.scaled(lam).depth_sign(q * mu) == s
    assert s == sign(A.principal_ray.dot(q)) * sign(q[3])


@given(xst.cameras(), finite_points)
def test_depth_expr_and_float_match_depth_sign(A, q):
    e = A.depth_expr(q)
    assert isinstance(e, sympy.Expr)
    s = A.depth_sign(q)
    assert sympy.sign(e) == s
    f = A.depth_float(q)
    assert isinstance(f, float)
    assert np.sign(f) == s
    assert f == float(sympy.N(e, 50))
    # eq. (2), written out independently: n_A^T q / (|det G| ||A_{3,1:3}|| q_4)
    n = A.principal_ray
    R = lambda x: sympy.Rational(int(x.p), int(x.q))  # noqa: E731
    norm = sympy.sqrt(sum(R(A.matrix[2, j]) ** 2 for j in range(3)))
    assert sympy.simplify(e - R(n.dot(q)) / (abs(R(A.det_G)) * norm * R(q[3]))) == 0


@given(xst.euclidean_cameras(), st.lists(ints, min_size=3, max_size=3), nonzero_q)
def test_depth_of_a_euclidean_camera_is_its_z_coordinate(A, X, lam):
    """For A = [R | t] with R a rotation, depth(q; A) = (R X + t)_3 for q = (X, 1) — and eq. (2) is invariant
    under A -> lambda A for either sign of lambda."""
    q = Vector(list(X) + [1])
    z = (A.matrix @ q)[2]
    expected = sympy.Rational(int(z.p), int(z.q))
    assert A.depth_expr(q) == expected
    assert A.scaled(lam).depth_expr(q) == expected
    assert A.depth_sign(q) == sign(z)


@given(xst.arrangements(m=1), st.data())
def test_depth_sign_is_zero_on_the_principal_plane_and_an_error_at_infinity(arr, data):
    A = arr[0]
    q = data.draw(xst.points(kind="on-principal-plane", arrangement=arr))
    assert A.principal_plane.dot(q) == 0 and q[3] != 0
    assert A.depth_sign(q) == 0 and A.depth_expr(q) == 0 and A.depth_float(q) == 0.0
    with pytest.raises(PointError, match="principal plane"):
        A.chirality(q)
    with pytest.raises(PointError, match="infinity"):
        A.depth_sign([1, 2, 3, 0])
    with pytest.raises(PointError, match="infinity"):
        A.depth_expr([1, 2, 3, 0])
    with pytest.raises(PointError, match="infinity"):
        A.chirality([1, 2, 3, 0])
    c = A.center
    assert A.depth_sign(c) == 0  # the centre lies on the principal plane


@given(xst.cameras(), finite_points)
def test_chirality_is_the_depth_sign_off_the_plane(A, q):
    s = A.depth_sign(q)
    if s != 0:
        assert A.chirality(q) == s
    else:
        with pytest.raises(PointError):
            A.chirality(q)


def test_depth_by_hand():
    A = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert A.depth_sign([0, 0, 1, 1]) == 1 and A.depth_sign([0, 0, -1, 1]) == -1
    assert A.depth_sign([0, 0, 1, -1]) == -1 and A.depth_sign([0, 0, -1, -1]) == 1
    assert A.depth_expr([0, 0, 5, 2]) == sympy.Rational(5, 2)
    B = Camera([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 1, 1]])  # det G = 4, ||A_3|| = 1
    assert B.depth_expr([0, 0, 1, 1]) == 2
    C = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 0]])  # ||A_3|| = sqrt(2): irrational, kept exact
    e = C.depth_expr([0, 0, 1, 1])
    assert e == 1 / sympy.sqrt(2) and not e.is_rational
    assert C.depth_float([0, 0, 1, 1]) == 0.7071067811865476  # 1/sqrt(2) correctly rounded


# ---------------------------------------------------------------------------------------------------------------
# seed 000 §3, Fig. 4: the "train tracks"
# ---------------------------------------------------------------------------------------------------------------

A1_FIG4 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
A2_FIG4 = [[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]]


def test_fig4_cameras():
    A1, A2 = Camera(A1_FIG4), Camera(A2_FIG4)
    assert A1.cramer_center == Vector([0, 0, 0, 1]) == A1.center
    assert A2.cramer_center == Vector([0, 1, 0, 1]) and A2.center == Vector([0, 1, 0, 1])
    assert A2.det_G == 1
    assert A1.principal_ray == Vector([0, 0, 1, 0])
    assert A2.principal_ray == Vector([0, 0, -1, 0])
    arr = Arrangement([A1, A2])
    assert arr.rays == [Vector([0, 0, 1, 0]), Vector([0, 0, -1, 0])]
    assert arr.N == Matrix([[0, 0, 0], [0, 0, 0], [1, -1, 0], [0, 0, 1]])
    assert arr.N.cols() == arr.rays + [N_INF]
    assert arr.centers == [Vector([0, 0, 0, 1]), Vector([0, 1, 0, 1])]
    # e_12 = A_1 c_2, e_21 = A_2 c_1
    assert arr.epipole(0, 1) == Vector([0, 1, 0]) and arr.epipole(1, 0) == Vector([0, 1, 0])
    assert arr.centers_collinear()
    # a point in front of camera 1 is behind camera 2 and vice versa
    for z in (1, -1, 5):
        q = Vector([0, 0, z, 1])
        assert A1.depth_sign(q) == -A2.depth_sign(q) == sign(z)


# ---------------------------------------------------------------------------------------------------------------
# projection, epipoles, arrangements
# ---------------------------------------------------------------------------------------------------------------

@given(xst.arrangements(min_m=2, max_m=4))
def test_epipoles_are_images_of_normalised_centres(arr):
    for i in range(arr.m):
        for j in range(arr.m):
            if i == j:
                with pytest.raises(ArrangementError, match="same centre"):
                    arr.epipole(i, j)
                continue
            e = arr.epipole(i, j)
            assert e == arr[i].matrix @ arr[j].center == arr[i].project(arr[j].center)
            assert epipole(image=arr[i], of=arr[j].scaled(-3)) == e          # scale-free in A_j
            assert epipole(image=arr[i].scaled(-3), of=arr[j]) == e * -3     # scales with A_i


@given(xst.arrangements(min_m=1, max_m=4), finite_points)
def test_arrangement_data(arr, q):
    assert len(arr) == arr.m and list(arr) == list(arr.cameras) and arr[0] is arr.cameras[0]
    assert arr.centers == [A.center for A in arr] and arr.rays == [A.principal_ray for A in arr]
    N = arr.N
    assert N.shape == (4, arr.m + 1) and N.col(arr.m) == N_INF == Vector([0, 0, 0, 1])
    assert all(N.col(i) == arr[i].principal_ray for i in range(arr.m))
    assert arr.centers_collinear() == (Matrix.from_rows(arr.centers).rank() <= 2)
    if all(not (A.matrix @ q).is_zero() for A in arr):
        assert arr.project(q) == [A.matrix @ q for A in arr]
    assert Arrangement(arr.to_strings()).cameras == arr.cameras


def test_project_by_hand():
    A = Camera(A2_FIG4)
    assert A.project([1, 2, 3, 1]) == Vector([1, -1, -3])
    assert A.project(np.array([1, 2, 3, 1])) == Vector([1, -1, -3])


# ---------------------------------------------------------------------------------------------------------------
# homographies and seed 000 Lemma 4
# ---------------------------------------------------------------------------------------------------------------

def lemma4_instances(n=30):
    return [lemma4._instance(gen.RandomSource(f"lemma4-test|{i}")) for i in range(n)]


@pytest.mark.parametrize("check", [lemma4.check_part1, lemma4.check_part2, lemma4.check_part3],
                         ids=["part1", "part2", "part3"])
def test_lemma4_claim_checks_pass_on_generated_instances(check):
    insts = lemma4_instances()
    kinds = {inst["point_kind"] for inst in insts}
    assert kinds == {"finite", "infinity", "on-principal-plane", "center"}
    infinite = [inst for inst in insts if last_row(inst["H"]).dot(inst["A"].center) == 0]
    assert infinite and len(infinite) < len(insts)  # both cases of the 'iff' occur
    for inst in insts:
        out = check(inst)
        assert out.ok, out.detail


@given(xst.cameras(height=6), xst.homographies(), st.data())
def test_lemma4_part1_direct(A, H, data):
    """(1): H maps the plane h^T q = 0 onto L_inf — checked on random points of the plane and of its complement."""
    h = last_row(H)
    assert h == H.row(3)
    coeffs = data.draw(st.lists(ints, min_size=3, max_size=3))
    basis = Matrix([list(h)]).nullspace()
    q = sum((b * c for b, c in zip(basis, coeffs)), Vector([0, 0, 0, 0]))
    assert h.dot(q) == 0
    if not q.is_zero():
        assert apply(H, q)[3] == 0
    # onto: every point of L_inf has a preimage on the plane
    x = Vector(data.draw(st.lists(ints, min_size=3, max_size=3)) + [0])
    assume(not x.is_zero())
    pre = H.inverse() @ x
    assert h.dot(pre) == 0 and H @ pre == x
    assert lemma4.check_part1({"H": H, "q": pre}).ok


@given(xst.cameras(height=6), xst.homographies(), st.booleans())
def test_lemma4_part2_direct(A, H, through_center):
    if through_center:  # force h^T c_A = 0 by replacing the last row of H
        c = A.center
        rows = H.rows()
        h = Vector([1, -2, 3, 0])
        h = Vector(list(h[0:3]) + [-(h[0] * c[0] + h[1] * c[1] + h[2] * c[2])])
        H = Matrix(rows[:3] + [h])
        assume(H.det() != 0)
    h, c = last_row(H), A.center
    B = A.transformed(H)
    assert B.matrix == A.matrix @ H.inverse()
    assert (B.matrix @ (H @ c)).is_zero()                  # H c_A is the centre of A H^{-1}
    assert B.is_finite == (h.dot(c) != 0)
    # Hartley's fact, with the Cramer centre: c(A H^{-1}) = delta H c(A), delta = det(H^{-1})
    assert B.cramer_center == (H @ A.cramer_center) * delta(H)
    assert delta(H) == 1 / H.det() == H.inverse().det()
    if B.is_finite:
        assert B.center == (H @ c) / h.dot(c)
    assert lemma4.check_part2({"A": A, "H": H}).ok


@given(xst.cameras(height=6), xst.homographies(), finite_points)
def test_lemma4_part3_direct(A, H, q):
    B = Camera(A.matrix @ H.inverse())
    hc = last_row(H).dot(A.center)
    expected = (H.inverse().T @ A.principal_ray) * (delta(H) * hc)
    assert B.principal_ray == expected                       # computed from A H^{-1} directly
    assert B.principal_ray.dot(H @ q) == delta(H) * hc * A.principal_ray.dot(q)
    if B.is_finite and (H @ q)[3] != 0:
        # so depth signs transform by sign(delta h^T c_A), up to the signs of the last coordinates
        assert B.depth_sign(H @ q) * sign((H @ q)[3]) == A.depth_sign(q) * sign(q[3]) * sign(delta(H) * hc)
    assert lemma4.check_part3({"A": A, "H": H, "q": q}).ok


def test_homography_helpers():
    H = Matrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]])
    assert as_homography(H) == H and as_homography(H.to_fractions()) == H
    assert apply(H, [1, 0, 0, 0]) == Vector([2, 0, 0, 1])
    assert last_row(H) == Vector([1, 0, 0, 1]) and delta(H) == fmpq(1, 2)
    A = Camera(A1_FIG4)
    assert A.transformed(H).matrix @ (H @ Vector([1, 2, 3, 1])) == A.matrix @ Vector([1, 2, 3, 1])
    with pytest.raises(SingularMatrixError, match="det = 0"):
        as_homography(np.zeros((4, 4)))
    with pytest.raises(SingularMatrixError):
        apply(np.zeros((4, 4)), [1, 0, 0, 0])
    with pytest.raises(SingularMatrixError):
        A.transformed(np.zeros((4, 4)))
    with pytest.raises(ShapeError, match="4x4"):
        as_homography(np.eye(3))
    with pytest.raises(ShapeError, match="4x4"):
        A.transformed(np.eye(3))


# ---------------------------------------------------------------------------------------------------------------
# constructors
# ---------------------------------------------------------------------------------------------------------------

def test_camera_from_blocks():
    A = camera_from_blocks(np.eye(3), [1, 2, 3])
    assert A.matrix == Matrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3]])
    assert A.G == Matrix(np.eye(3)) and A.t == Vector([1, 2, 3])
    assert A.center == Vector([-1, -2, -3, 1])
    with pytest.raises(ShapeError):
        camera_from_blocks(np.eye(3), [1, 2])
    with pytest.raises(ShapeError):
        camera_from_blocks(np.eye(2), [1, 2, 3])


@given(st.lists(ints, min_size=3, max_size=3).filter(any), st.lists(ints, min_size=3, max_size=3))
def test_camera_from_ray(n3, c):
    n = Vector(list(n3) + [-Vector(n3).dot(c)])  # n^T (c, 1) = 0
    A = camera_from_ray(n, c)
    assert A.principal_ray == n and A.center == Vector(list(c) + [1])


def test_camera_from_ray_errors():
    with pytest.raises(CameraError, match="principal plane"):
        camera_from_ray([0, 0, 1, 5], [0, 0, 0])
    with pytest.raises(CameraError):
        camera_from_ray([0, 0, 0, 1], [0, 0, 0])
    with pytest.raises(ShapeError):
        camera_from_ray([0, 0, 1], [0, 0, 0])


# ---------------------------------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------------------------------

def test_camera_input_errors():
    with pytest.raises(CameraError, match="rank 3") as info:
        Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 0]])
    assert "seed 000" in str(info.value) and "rank 2" in str(info.value)
    with pytest.raises(CameraError, match="rank 3"):
        Camera(np.zeros((3, 4)))
    with pytest.raises(ShapeError, match="3x4"):
        Camera(np.eye(3))
    with pytest.raises(ShapeError, match="3x4"):
        Camera([[1, 0, 0, 0], [0, 1, 0, 0]])
    with pytest.raises(ShapeError, match="3x4"):
        Camera(np.eye(4))
    with pytest.raises(ExactChiralError):
        Camera([[1, 0, 0, float("nan")], [0, 1, 0, 0], [0, 0, 1, 0]])
    with pytest.raises(CameraError, match="by 0"):
        Camera(A1_FIG4).scaled(0)
    # the float input is read exactly
    assert Camera(np.array(A1_FIG4, dtype=float) * 0.1).matrix[0, 0] == fmpq(3602879701896397, 36028797018963968)


def test_point_input_errors():
    A = Camera(A2_FIG4)
    with pytest.raises(PointError, match="zero vector"):
        A.project([0, 0, 0, 0])
    with pytest.raises(PointError, match="zero vector"):
        A.depth_sign([0, 0, 0, 0])
    with pytest.raises(PointError, match="centre"):
        A.project([0, 1, 0, 1])
    with pytest.raises(PointError, match="centre"):
        A.project([0, -2, 0, -2])
    with pytest.raises(ShapeError, match="4 homogeneous coordinates"):
        A.project([1, 2, 3])
    with pytest.raises(ShapeError):
        A.depth_sign([1, 2, 3, 4, 5])
    arr = Arrangement([Camera(A1_FIG4), A])
    with pytest.raises(PointError, match="centre"):
        arr.project([0, 0, 0, 1])
    with pytest.raises(PointError):
        apply(np.eye(4), [0, 0, 0, 0])


def test_arrangement_input_errors():
    A1, A2 = Camera(A1_FIG4), Camera(A2_FIG4)
    with pytest.raises(ArrangementError, match="at least one"):
        Arrangement([])
    with pytest.raises(ArrangementError, match=r"cameras\[0\] \(A_1\) and cameras\[2\] \(A_3\) have the same centre"):
        Arrangement([A1, A2, A1.scaled(-2)])
    other = Camera([[0, 1, 0, 0], [1, 0, 0, 0], [1, 1, 1, 0]])  # a different camera with centre (0, 0, 0, 1)
    assert other != A1 and other.center == A1.center
    with pytest.raises(ArrangementError, match="same centre") as info:
        Arrangement([A1, other])
    assert "distinct centres" in str(info.value)
    with pytest.raises(ArrangementError, match="not finite"):
        Arrangement([A1, Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]])])
    with pytest.raises(CameraError, match="rank 3"):
        Arrangement([A1, [[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0]]])
    with pytest.raises(ArrangementError, match="same centre"):
        epipole(image=A1, of=other)
    with pytest.raises(ArrangementError, match="not finite"):  # a homography can make a camera infinite
        Arrangement([A1, A2]).transformed([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]])
    cams = [A1, A2, A1]
    with pytest.raises(ArrangementError):
        Arrangement(cams)
    assert cams == [A1, A2, A1]  # bad input changes nothing


def test_errors_are_value_errors_with_the_package_base():
    for cls in (CameraError, ArrangementError, PointError, ShapeError, SingularMatrixError):
        assert issubclass(cls, ExactChiralError) and issubclass(cls, ValueError)


# ---------------------------------------------------------------------------------------------------------------
# float backend vs exact backend on the same data
# ---------------------------------------------------------------------------------------------------------------

REL = 1e-9  # float64 results on these small, well-conditioned inputs are accurate to ~1e-13; no exact check uses it


def close(f, exact_floats, scale=None):
    """|f - e| <= REL * scale entrywise; scale defaults to max |e| (a relative error bound on the whole array)."""
    f, e = np.asarray(f, dtype=float), np.asarray(exact_floats, dtype=float)
    assert f.shape == e.shape
    s = np.max(np.abs(e), initial=0.0) if scale is None else np.asarray(scale, dtype=float)
    assert np.all(np.abs(f - e) <= REL * np.maximum(s, 1e-300)), (f, e)


@given(xst.cameras(rational_entries=True, height=8), finite_points, xst.homographies())
def test_float_backend_matches_exact(A, q, H):
    Af, qf, Hf = A.to_numpy(), q.to_numpy(), H.to_numpy()
    assert Af.tolist() == [[float(x) for x in r] for r in A.matrix.to_fractions()]
    close(fgeo.det_G(Af), float(sympy.Rational(int(A.det_G.p), int(A.det_G.q))))
    close(fgeo.cramer_center(Af), A.cramer_center.to_numpy())
    close(fgeo.center(Af), A.center.to_numpy())
    close(fgeo.principal_ray(Af), A.principal_ray.to_numpy())
    close(fgeo.project(Af, qf), (A.matrix @ q).to_numpy(), scale=np.abs(Af) @ np.abs(qf))
    d = A.depth_float(q)
    bound = (np.abs(A.principal_ray.to_numpy()) @ np.abs(qf)) / (abs(fgeo.det_G(Af)) * np.linalg.norm(Af[2, :3])
                                                                * abs(qf[3]))
    close(fgeo.depth(Af, qf), d, scale=bound)
    if abs(d) > 1e-6 * bound:
        assert fgeo.depth_sign(Af, qf) == A.depth_sign(q)
    close(fgeo.transformed(Af, Hf), A.transformed(H).to_numpy())


@given(xst.arrangements(min_m=2, max_m=4, height=6))
def test_float_backend_matches_exact_on_arrangements(arr):
    mats = [A.to_numpy() for A in arr]
    close(fgeo.N(mats), arr.N.to_numpy())
    for i in range(arr.m):
        for j in range(arr.m):
            if i != j:
                close(fgeo.epipole(image=mats[i], of=mats[j]), arr.epipole(i, j).to_numpy())


def test_float_backend_shape_errors():
    with pytest.raises(ValueError, match="3x4"):
        fgeo.center(np.eye(3))


def test_float_backend_on_fig4():
    A1, A2 = np.array(A1_FIG4, float), np.array(A2_FIG4, float)
    assert fgeo.cramer_center(A2).tolist() == [0, 1, 0, 1]
    assert fgeo.principal_ray(A2).tolist() == [0, 0, -1, 0]
    assert fgeo.depth_sign(A2, [0, 0, 1, 1]) == -1 and fgeo.depth_sign(A1, [0, 0, 1, 1]) == 1
    assert fgeo.N([A1, A2]).tolist() == [[0, 0, 0], [0, 0, 0], [1, -1, 0], [0, 0, 1]]


def test_exact_geometry_never_returns_floats():
    rng = random.Random(3)
    A = gen.camera(gen.RandomSource(rng=rng), rational_entries=True)
    values = list(A.cramer_center) + list(A.center) + list(A.principal_ray) + [A.det_G]
    assert all(isinstance(x, fmpq) for x in values)
