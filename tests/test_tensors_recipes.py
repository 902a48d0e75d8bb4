"""F, T, Q and epipoles: each paper's recipes, their agreement, the conventions, and covariance (exact)."""

import random
from itertools import combinations, permutations

import pytest
from flint import fmpq

from exactchiral.errors import CameraError
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import (all_matching_tensors, convert_epipole, convert_fundamental, convert_quadrifocal,
                                 convert_trifocal, epipole, fundamental_matrix, levi_civita, quadrifocal_tensor,
                                 skew, trifocal_tensor, Tensor, joint_image_grassmannian)
from exactchiral.tensors.conventions import ConventionError
from exactchiral.tensors.fundamental import fundamental_hm_520, fundamental_triggs
from exactchiral.tensors.instances import generic_cameras
from exactchiral.tensors.matching import component_count
from exactchiral.tensors.trifocal import trifocal_hm_528, trifocal_normal_form, trifocal_triggs
from exactchiral.tensors.quadrifocal import quadrifocal_triggs
from exactchiral.tensors.epsilon import camera_rows, det_rows

SEEDS = range(4)


def rig(seed, m=4):
    return generic_cameras(random.Random(seed), m)


def invertible(rng, n, h=4):
    while True:
        M = Matrix([[rng.randint(-h, h) for _ in range(n)] for _ in range(n)])
        if M.det() != 0:
            return M


def cam(M):
    return Camera(M)


@pytest.mark.parametrize("seed", SEEDS)
def test_fundamental_recipes_agree(seed):
    A, B = rig(seed, 2)
    F = fundamental_matrix(A, B)
    assert F == fundamental_hm_520(A, B)                                   # (5.19) = (5.20)
    assert F.rank() == 2
    a, b = camera_rows(A), camera_rows(B)
    for p, q, r, s in [(0, 1, 0, 2), (1, 0, 2, 1), (2, 1, 1, 0)]:            # (5.21)
        lhs = sum(F[j, i] * levi_civita(i, p, q) * levi_civita(j, r, s) for i in range(3) for j in range(3))
        assert lhs == det_rows([a[p], a[q], b[r], b[s]])
    Ft = fundamental_matrix(A, B, "triggs")
    assert Ft == fundamental_triggs(A, B) == F.T / 24                      # seed 001 §7.1 vs (5.19)
    assert convert_fundamental(F, "hartley-mundy", "triggs") == Ft
    assert convert_fundamental(Ft, "triggs", "hartley-mundy") == F
    assert fundamental_matrix(B, A) == F.T                                 # F^{(21)} = F^{(12)T}


@pytest.mark.parametrize("seed", SEEDS)
def test_fundamental_epipoles_and_factorisation(seed):
    A, B = rig(seed, 2)
    F = fundamental_matrix(A, B)
    e_in_A, e_in_B = epipole(image=A, of=B), epipole(image=B, of=A)
    assert (F @ e_in_A).is_zero() and (F.T @ e_in_B).is_zero()
    # F ~ [e']_x B A^+  with A^+ = A^T (A A^T)^{-1} (catalogue D11)
    Ap = A.matrix.T @ (A.matrix @ A.matrix.T).inverse()
    assert Tensor(F).projectively_equal(Tensor(skew(e_in_B) @ B.matrix @ Ap))
    # Carlsson (5.22): (l' x m')^T F (l x m) = det[A^T l; A^T m; B^T l'; B^T m'], exactly
    rng = random.Random(seed)
    l, mm, l2, m2 = (Vector([rng.randint(-5, 5) for _ in range(3)]) for _ in range(4))
    rhs = Matrix.from_rows([A.matrix.T @ l, A.matrix.T @ mm, B.matrix.T @ l2, B.matrix.T @ m2]).det()
    assert l2.cross(m2).dot(F @ l.cross(mm)) == rhs


def test_epipole_conventions():
    A, B = rig(7, 2)
    e = epipole(image=B, of=A)
    assert e == B.matrix @ A.cramer_center
    assert epipole(image=B, of=A, convention="triggs") == -e / 24 == convert_epipole(e, "hartley-mundy", "triggs")
    assert epipole(image=B, of=A, convention="triggs-table") == e / 24
    I = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert epipole(image=B, of=I) == B.matrix.col(3)                                # a_4 of seed 002 §5:2.2
    with pytest.raises(CameraError):
        epipole(image=Camera(Matrix([[2, 0, 1], [0, 1, 0], [1, 1, 1]]) @ A.matrix), of=A)
    with pytest.raises(ConventionError):
        epipole(image=B, of=A, convention="hz")


@pytest.mark.parametrize("seed", SEEDS)
def test_trifocal_recipes_agree(seed):
    A, B, C = rig(seed, 3)
    T = trifocal_tensor(A, B, C)
    assert T == trifocal_hm_528(A, B, C)                                   # (5.30) = (5.28)
    G = trifocal_tensor(A, B, C, "triggs")
    assert G == trifocal_triggs(A, B, C) == T / 24 == convert_trifocal(T, "hartley-mundy", "triggs")
    assert trifocal_tensor(A, C, B) == -T.transpose(0, 2, 1)               # swap views 2 and 3
    # normal form: A = [I|0] after a world homography; (5.31) = (5.30) and = (5.4)
    H = Matrix.from_rows(list(A.matrix.rows()) + [Vector([0, 0, 0, 1])])
    if H.det() == 0:
        H = Matrix.from_rows(list(A.matrix.rows()) + [Vector([1, 0, 0, 0])])
    Hi = H.inverse()
    A0, B0, C0 = (Camera(P.matrix @ Hi) for P in (A, B, C))
    assert A0.matrix == Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert trifocal_tensor(A0, B0, C0) == trifocal_normal_form(B0, C0)
    for i in range(3):
        assert T.matrix(i).rank() == 2


@pytest.mark.parametrize("seed", SEEDS)
def test_quadrifocal_recipes_and_view_permutations(seed):
    cams = rig(seed, 4)
    Q = quadrifocal_tensor(*cams)
    assert quadrifocal_tensor(*cams, convention="triggs") == quadrifocal_triggs(*cams) == Q / 24
    assert convert_quadrifocal(Q, "hartley-mundy", "triggs") == Q / 24
    for perm in [(1, 0, 2, 3), (2, 3, 0, 1), (3, 1, 2, 0)]:
        Qp = quadrifocal_tensor(*(cams[k] for k in perm))
        sgn = levi_civita(*perm)
        assert Qp == Q.transpose(*perm) * sgn


@pytest.mark.parametrize("seed", SEEDS)
def test_covariance_world_image_and_scale(seed):
    rng = random.Random(100 + seed)
    cams = rig(seed, 4)
    A, B, C, D = cams
    F, T, Q = fundamental_matrix(A, B), trifocal_tensor(A, B, C), quadrifocal_tensor(*cams)
    # world homography x -> H^{-1} x: P -> P H multiplies every 4x4 minor by det H
    H = invertible(rng, 4)
    PH = [cam(P.matrix @ H) for P in cams]
    d = H.det()
    assert fundamental_matrix(*PH[:2]) == F * d
    assert trifocal_tensor(*PH[:3]) == T * d
    assert quadrifocal_tensor(*PH) == Q * d
    # image homographies P_k -> K_k P_k
    K = [invertible(rng, 3) for _ in range(4)]
    KP = [cam(k @ P.matrix) for k, P in zip(K, cams)]
    assert fundamental_matrix(*KP[:2]) == (K[1].inverse().T @ F @ K[0].inverse()) * (K[0].det() * K[1].det())
    assert trifocal_tensor(*KP[:3]) == T.apply(K[0].inverse().T, K[1], K[2]) * K[0].det()
    assert quadrifocal_tensor(*KP) == Q.apply(*K)
    G = trifocal_tensor(A, B, C, "triggs")
    assert trifocal_tensor(*KP[:3], convention="triggs") == G.apply(K[0].inverse().T, K[1], K[2]) * K[0].det()
    # rescaling cameras
    s = [fmpq(rng.choice([-3, -2, 2, 5]), rng.choice([1, 2, 7])) for _ in range(4)]
    sP = [cam(P.matrix * x) for x, P in zip(s, cams)]
    assert fundamental_matrix(*sP[:2]) == F * (s[0] ** 2 * s[1] ** 2)
    assert trifocal_tensor(*sP[:3]) == T * (s[0] ** 2 * s[1] * s[2])
    assert quadrifocal_tensor(*sP) == Q * (s[0] * s[1] * s[2] * s[3])
    assert epipole(image=sP[1], of=sP[0]) == epipole(image=B, of=A) * (s[0] ** 3 * s[1])


@pytest.mark.parametrize("convention", ["hartley-mundy", "triggs"])
def test_all_matching_tensors_agree_with_recipes(convention):
    cams = rig(11, 5)
    allt = all_matching_tensors(cams, convention)
    for i, j in permutations(range(5), 2):
        assert allt["e", i, j] == epipole(image=cams[j], of=cams[i], convention=convention)
    for i, j in combinations(range(5), 2):
        assert allt["F", i, j] == fundamental_matrix(cams[i], cams[j], convention)
    for i in range(5):
        for j, k in combinations([x for x in range(5) if x != i], 2):
            assert allt["T", i, j, k] == trifocal_tensor(cams[i], cams[j], cams[k], convention)
    for quad in combinations(range(5), 4):
        assert allt[("Q",) + quad] == quadrifocal_tensor(*(cams[k] for k in quad), convention=convention)


def test_rational_cameras_fast_path():
    rng = random.Random(4)
    cams = [Camera(Matrix([[fmpq(rng.randint(-9, 9), rng.randint(1, 9)) for _ in range(4)] for _ in range(3)]))
            for _ in range(4)]
    allt = all_matching_tensors(cams)
    assert allt["T", 2, 0, 3] == trifocal_tensor(cams[2], cams[0], cams[3])
    assert allt["Q", 0, 1, 2, 3] == quadrifocal_tensor(*cams)


@pytest.mark.parametrize("m", [2, 3, 4, 5, 6, 7, 8])
def test_component_count_partitions_the_grassmannian(m):
    # seed 001 §7.9: C(3m,4) = 81 C(m,4) + 27*3 C(m,3) + 9 C(m,2) + 3 m(m-1), by row pattern
    c = component_count(m)
    assert c["grassmannian"] == c["quadrifocal"] + c["trifocal"] + c["fundamental"] + c["epipole"]
    from collections import Counter
    from itertools import combinations as comb
    patterns = Counter()
    for ix in comb(range(3 * m), 4):
        patterns[tuple(sorted(Counter(a // 3 for a in ix).values()))] += 1
    assert patterns[(1, 1, 1, 1)] == c["quadrifocal"] and patterns[(1, 1, 2)] == c["trifocal"]
    assert patterns[(2, 2)] == c["fundamental"] and patterns[(1, 3)] == c["epipole"]


def test_triggs_tensors_are_grassmann_components():
    cams = rig(3, 3)
    I = joint_image_grassmannian(cams)
    A, B, C = cams
    Ft = fundamental_matrix(A, B, "triggs")
    # F_{AA'} = I^{BCB'C'} with (A,B,C), (A',B',C') cyclic (catalogue D12)
    cyc = {0: (1, 2), 1: (2, 0), 2: (0, 1)}
    for a in range(3):
        for a2 in range(3):
            b, c = cyc[a]
            b2, c2 = cyc[a2]
            ix = (b, c, 3 + b2, 3 + c2)
            s = levi_civita(*[sorted(ix).index(x) for x in ix])
            assert Ft[a, a2] == s * I[tuple(sorted(ix))]
    assert len(I) == 126


def test_coincident_centres_give_zero_tensors():
    A, B = rig(5, 2)
    B2 = Camera(Matrix([[1, 2, 0], [0, 1, 0], [3, 0, 1]]) @ A.matrix)
    assert fundamental_matrix(A, B2).is_zero() and not fundamental_matrix(A, B).is_zero()
    # the quadrifocal tensor of (A, B2, B, C) is not zero, but its pattern-(2,2) parent minors are: every
    # Grassmann coordinate with two rows of A and two of B2 vanishes
    I = joint_image_grassmannian([A, B2])
    assert all(v == 0 for ix, v in I.items() if sorted(x // 3 for x in ix) == [0, 0, 1, 1])


def test_the_two_epipoles_pinned_to_the_vgg_convention():
    """One convention per name (issue 18): both epipole functions take (image=, of=); the tensors one in the
    Hartley–Mundy convention is the geometry one with the Cramer centre — VGG's e_2 = P_2 C_1 — and the geometry
    default is seed 000's normalised e_ij = A_i c_j."""
    from exactchiral.geometry import epipole as g_epipole

    P1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera([[2, 1, 0, 3], [0, -1, 1, -2], [1, 0, 2, 1]])
    C1 = P1.cramer_center
    assert epipole(image=P2, of=P1) == P2.matrix @ C1 == g_epipole(image=P2, of=P1, centre="cramer")
    assert g_epipole(image=P2, of=P1) == P2.matrix @ P1.center
    S = P1.scaled(-2)  # the Cramer centre scales with the cube of the factor; the normalised one not at all
    assert epipole(image=P2, of=S) == P2.matrix @ C1 * (-8) and g_epipole(image=P2, of=S) == g_epipole(image=P2, of=P1)
    with pytest.raises(TypeError):
        epipole(P1, P2)  # positional calls (whose order differed between the two) are refused
