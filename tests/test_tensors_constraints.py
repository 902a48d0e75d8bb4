"""Matching constraints in every printed form; transfer; minors of the reconstruction matrix (exact)."""

import random
from itertools import product

import pytest

from exactchiral.errors import PointError, ShapeError
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import epsilon, fundamental_matrix, quadrifocal_tensor, skew, trifocal_tensor
from exactchiral.tensors.constraints import (epipolar, four_line, four_line_triggs, line, line_plane_matrix,
                                             line_transfer, line_transfer_triggs, point, point_line_line,
                                             point_line_line_triggs, point_transfer, point_transfer_triggs,
                                             quadrilinear, quadrilinear_539, quadrilinear_triggs,
                                             reconstruction_matrix, trilinear_510, trilinear_511,
                                             trilinear_529, trilinear_535, trilinear_536, trilinear_triggs,
                                             trilinear_triggs_matrix)
from exactchiral.tensors.instances import generic_cameras, images, line_images, line_through, world_point

EPS = epsilon(3)


def setup(seed, m=4):
    rng = random.Random(seed)
    cams = generic_cameras(rng, m)
    X, Y = world_point(rng, cams), world_point(rng, cams)
    return rng, cams, X, Y, images(cams, X), line_images(cams, X, Y)


def rvec(rng, n=3):
    while True:
        v = Vector([rng.randint(-9, 9) for _ in range(n)])
        if all(x != 0 for x in v):
            return v


# literal index sums, written from the printed equations ------------------------------------------------------

def lit_529(T, u, a, b):
    return [[sum(u[i] * a[j] * b[k] * EPS[j, q, x] * EPS[k, r, y] * T[i, q, r]
                 for i, j, k, q, r in product(range(3), repeat=5)) for y in range(3)] for x in range(3)]


def lit_535(T, l, l1, l2):
    return [sum(l[p] * l1[q] * l2[r] * EPS[p, i, w] * T[i, q, r] for p, i, q, r in product(range(3), repeat=4))
            for w in range(3)]


def lit_536(T, u, a, l2):
    return [sum(u[i] * a[j] * l2[r] * EPS[j, q, x] * T[i, q, r] for i, j, q, r in product(range(3), repeat=4))
            for x in range(3)]


def lit_539_entry(Q, us, w, x, y, z):
    u, a, b, c = us
    acc = 0
    for i, j, k, l in product(range(3), repeat=4):
        coef = u[i] * a[j] * b[k] * c[l]
        if coef == 0:
            continue
        for p, q, r, s in product(range(3), repeat=4):
            e = EPS[i, p, w] * EPS[j, q, x] * EPS[k, r, y] * EPS[l, s, z]
            if e:
                acc += coef * e * Q[p, q, r, s]
    return acc


@pytest.mark.parametrize("seed", range(3))
def test_generic_forms_equal_literal_sums(seed):
    rng = random.Random(seed)
    T = trifocal_tensor(*generic_cameras(rng, 3))
    u, a, b, l, l1, l2 = (rvec(rng) for _ in range(6))   # not correspondences: the identities are formal
    assert trilinear_529(T, u, a, b) == Matrix(lit_529(T, u, a, b))
    assert trilinear_535(T, l, l1, l2) == Vector(lit_535(T, l, l1, l2))
    assert trilinear_535(T, l, l1, l2) == l.cross(line_transfer(T, l1, l2))
    assert trilinear_536(T, u, a, l2) == Vector(lit_536(T, u, a, l2))
    assert trilinear_529(T, u, a, b) == skew(a) @ T.contract(u, None, None) @ skew(b).T
    assert trilinear_triggs(T, u, a, b) == trilinear_529(T, u, a, b)
    assert trilinear_triggs_matrix(T, u, a, b) == -trilinear_triggs(T, u, a, b)
    Q = quadrifocal_tensor(*generic_cameras(rng, 4))
    us = [rvec(rng) for _ in range(4)]
    R = quadrilinear_539(Q, *us)
    for w, x, y, z in [(0, 0, 0, 0), (1, 2, 0, 1), (2, 1, 2, 0)]:
        assert R[w, x, y, z] == lit_539_entry(Q, us, w, x, y, z)
    assert quadrilinear_triggs(Q, *us) == R


@pytest.mark.parametrize("seed", range(4))
def test_all_forms_vanish_on_exact_correspondences(seed):
    rng, cams, X, Y, us, ls = setup(seed)
    A, B, C, D = cams
    F, T, Q = fundamental_matrix(A, B), trifocal_tensor(A, B, C), quadrifocal_tensor(*cams)
    Ft, G, H = (fundamental_matrix(A, B, "triggs"), trifocal_tensor(A, B, C, convention="triggs"),
                quadrifocal_tensor(*cams, convention="triggs"))
    u, u1, u2, u3 = us
    l1, l2, l3 = (line_through(rng, v) for v in (u1, u2, u3))
    assert epipolar(F, u, u1) == 0 and epipolar(Ft, u, u1, "triggs") == 0
    assert trilinear_510(T, u, u1, u2).is_zero()                                      # (5.10), all 81
    assert trilinear_511(T, u, u1, u2).is_zero()                                      # (5.11)
    assert trilinear_529(T, u, u1, u2).is_zero()                                      # (5.29)
    assert point_line_line(T, u, l1, l2) == 0                                         # (5.33), (5.6)
    assert trilinear_535(T, *ls[:3]).is_zero()                                        # (5.35)
    assert trilinear_536(T, u, u1, l2).is_zero()                                      # (5.36)
    assert line_transfer(T, ls[1], ls[2]).cross(ls[0]).is_zero()                      # (5.34)
    assert not line_transfer(T, ls[1], ls[2]).is_zero()
    for i, j in [(0, 1), (0, 2), (1, 2)]:                                             # (5.9)
        t = point_transfer(T, u, u1, i, j)
        assert not t.is_zero() and t.cross(u2).is_zero()
    assert quadrilinear_539(Q, *us).is_zero()                                         # (5.39)
    for k in range(5):                                                                # Table 2, all rows
        items = [point(v) for v in us[:4 - k]] + [line(v) for v in ls[4 - k:]]
        res = quadrilinear(Q, items)
        assert (res == 0) if k == 4 else res.is_zero()
    assert four_line(Q, *ls) == 0
    # four non-corresponding lines whose world lines meet at X (seed 001 §7.4)
    meet = [(P.matrix @ X).cross(P.matrix @ world_point(rng, cams)) for P in cams]
    assert four_line(Q, *meet) == 0 and four_line_triggs(H, *meet) == 0
    # seed 001 forms
    assert trilinear_triggs(G, u, u1, u2).is_zero() and trilinear_triggs_matrix(G, u, u1, u2).is_zero()
    assert quadrilinear_triggs(H, *us).is_zero()
    assert point_line_line_triggs(G, u, l1, l2) == 0
    assert four_line_triggs(H, *ls) == 0
    assert line_transfer_triggs(G, ls[1], ls[2]).cross(ls[0]).is_zero()
    for c in range(3):
        t = point_transfer_triggs(G, u, u1, c)
        assert t.is_zero() or t.cross(u2).is_zero()
    assert line_plane_matrix(cams, ls).rank() == 2
    assert reconstruction_matrix(cams, us).rank() == 7


@pytest.mark.parametrize("seed", range(3))
def test_forms_detect_non_correspondences(seed):
    rng, cams, X, Y, us, ls = setup(seed)
    A, B, C, D = cams
    T, Q, F = trifocal_tensor(A, B, C), quadrifocal_tensor(*cams), fundamental_matrix(A, B)
    bad = rvec(rng)
    assert epipolar(F, us[0], bad) != 0
    assert not trilinear_529(T, us[0], us[1], bad).is_zero()
    assert not trilinear_511(T, us[0], us[1], bad).is_zero()
    assert not quadrilinear_539(Q, us[0], us[1], us[2], bad).is_zero()
    # (three image lines of one world line make any fourth line satisfy the four-line relation: their planes
    # already share a line, so the non-correspondence must be four unrelated lines)
    assert four_line(Q, *(rvec(rng) for _ in range(4))) != 0
    assert line_plane_matrix(cams, ls[:3] + [rvec(rng)]).rank() == 3
    assert reconstruction_matrix(cams, us[:3] + [bad]).rank() == 8


def test_511_needs_finite_points_and_transfer_degenerates_on_epipolar_line():
    rng, cams, X, Y, us, ls = setup(9, 3)
    T = trifocal_tensor(*cams)
    with pytest.raises(PointError):
        trilinear_511(T, us[0], Vector([1, 2, 0]), us[2])
    with pytest.raises(ShapeError):
        point_transfer(T, us[0], us[1], 1, 1)
    # (5.9) with the pair (i, j) uses the line l_j = u'^i, l_i = -u'^j through u'; if that line is the epipolar
    # line F u of u, the transfer is the zero vector (catalogue D9 / DEG-3)
    # That line joins u' to (0, 0, 1); take u whose epipolar line in view 2 passes through (0, 0, 1).
    F = fundamental_matrix(cams[0], cams[1])
    origin = Vector([0, 0, 1])
    u = (F.T @ origin).cross(rvec(rng))
    el = F @ u
    assert el.dot(origin) == 0
    u1 = el.cross(rvec(rng))
    assert not point_transfer(T, u, u1, 0, 2).is_zero()
    assert point_transfer(T, u, u1, 0, 1).is_zero()


@pytest.mark.parametrize("seed", range(3))
def test_reconstruction_minors_are_the_forms_with_exact_constants(seed):
    """Polynomial identities in the image coordinates (each minor is linear in each image point, so checking all
    basis-vector choices proves the identity for the fixed cameras): seed 002 (5.17), (5.27), (5.38) and the
    constants of seed 001 §7 (catalogue C16)."""
    rng = random.Random(seed)
    cams = generic_cameras(rng, 4)
    basis = [Vector([1 if k == a else 0 for k in range(3)]) for a in range(3)]
    F, Ft = fundamental_matrix(*cams[:2]), fundamental_matrix(*cams[:2], convention="triggs")
    T, G = trifocal_tensor(*cams[:3]), trifocal_tensor(*cams[:3], convention="triggs")
    Q, H = quadrifocal_tensor(*cams), quadrifocal_tensor(*cams, convention="triggs")

    def minor(M, rows):
        return Matrix([[M[i, j] for j in range(M.ncols)] for i in rows]).det()

    for a, b in product(basis, repeat=2):
        d = reconstruction_matrix(cams[:2], [a, b]).det()
        assert d == epipolar(F, a, b) == 24 * epipolar(Ft, a, b, "triggs")
    for a, b, c in product(basis, repeat=3):
        M = reconstruction_matrix(cams[:3], [a, b, c])
        R, Rt = trilinear_529(T, a, b, c), trilinear_triggs(G, a, b, c)
        for x, y in product(range(3), repeat=2):
            rows = [0, 1, 2] + [3 + k for k in range(3) if k != x] + [6 + k for k in range(3) if k != y]
            d = minor(M, rows)
            assert d == (-1) ** (x + y + 1) * R[x, y] == -24 * (-1) ** (x + y) * Rt[x, y]
    for pts in [tuple(rng.choice(basis) for _ in range(4)) for _ in range(6)]:
        M = reconstruction_matrix(cams, pts)
        R, Rh = quadrilinear_539(Q, *pts), quadrilinear_triggs(H, *pts)
        for omit in product(range(3), repeat=4):
            rows = [3 * i + k for i, c in enumerate(omit) for k in range(3) if k != c]
            assert minor(M, rows) == (-1) ** sum(omit) * R[omit] == 24 * (-1) ** sum(omit) * Rh[omit]


def test_single_row_minor_factorises():
    """seed 001 §7: a minor with exactly one row from an image is +-x^{A} times a minor with one image fewer;
    rows (all of image 1, all of image 2, row 1 of image 3) give exactly +x_3^1 det(6x6)."""
    rng = random.Random(21)
    cams = generic_cameras(rng, 3)
    pts = [rvec(rng) for _ in range(3)]
    M = reconstruction_matrix(cams, pts)
    for A in range(3):
        sub = Matrix([[M[i, j] for j in range(7)] for i in [0, 1, 2, 3, 4, 5, 6 + A]]).det()
        assert sub == pts[2][A] * reconstruction_matrix(cams[:2], pts[:2]).det()
