"""Linear estimation of F, T, Q; epipoles and cameras from T; the projective gauge (exact)."""

import random

import pytest
from flint import fmpq

from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import Tensor, epipole, fundamental_matrix, quadrifocal_tensor, trifocal_tensor
from exactchiral.tensors.constraints import epipolar, line, point, quadrilinear, trilinear
from exactchiral.tensors.estimation import (EstimationError, cameras_from_trifocal, closed_form_512,
                                            design_fundamental, design_quadrifocal, design_trifocal,
                                            epipoles_from_trifocal, estimate_fundamental, estimate_quadrifocal,
                                            estimate_trifocal, kron, projective_gauge, retrieval_system)
from exactchiral.tensors.instances import generic_cameras, images, line_images, line_through, world_point
from exactchiral.tensors.trifocal import trifocal_normal_form


def correspondences(rng, cams, n):
    return [images(cams, world_point(rng, cams)) for _ in range(n)]


def rand_tensor(rng, shape):
    from math import prod
    return Tensor._raw(shape, [fmpq(rng.randint(-9, 9)) for _ in range(prod(shape))])


def test_kron_small():
    K = kron(Matrix([[1, 2]]), Matrix([[0, 1], [1, 0]]))
    assert K == Matrix([[0, 1, 0, 2], [1, 0, 2, 0]])


@pytest.mark.parametrize("seed", range(3))
def test_design_rows_evaluate_the_constraints(seed):
    """design @ vec(tensor) equals the constraint functions for arbitrary tensors and items (links the Kronecker
    rows of (5.41), (5.48) to the contractions)."""
    rng = random.Random(seed)
    v = [Vector([rng.randint(-9, 9) or 1 for _ in range(3)]) for _ in range(8)]
    F = Matrix([[rng.randint(-9, 9) for _ in range(3)] for _ in range(3)])
    for conv in ("hartley-mundy", "triggs"):
        D = design_fundamental([(v[0], v[1])], conv)
        assert (D @ Vector(F.entries()))[0] == epipolar(F, v[0], v[1], conv)
    T = rand_tensor(rng, (3, 3, 3))
    for kinds in [("point",) * 3, ("point", "point", "line"), ("point", "line", "line"), ("line",) * 3]:
        items = [point(x) if k == "point" else line(x) for k, x in zip(kinds, v)]
        res = trilinear(T, *items)
        flat = list(res.entries()) if hasattr(res, "entries") else (list(res) if hasattr(res, "__len__") else [res])
        assert list(design_trifocal([items]) @ T.flat()) == flat
    Q = rand_tensor(rng, (3, 3, 3, 3))
    for k in range(5):
        items = [point(x) for x in v[:4 - k]] + [line(x) for x in v[4 - k:4]]
        res = quadrilinear(Q, items)
        flat = [res] if k == 4 else (list(res) if k == 3 else list(res.entries()))
        assert list(design_quadrifocal([items]) @ Q.flat()) == flat


@pytest.mark.parametrize("seed", range(3))
def test_fundamental_estimation(seed):
    rng = random.Random(seed)
    A, B = generic_cameras(rng, 2)
    pairs = [c for c in correspondences(rng, [A, B], 9)]
    assert design_fundamental(pairs[:7]).rank() == 7
    assert design_fundamental(pairs[:8]).rank() == 8 and design_fundamental(pairs).rank() == 8
    for conv in ("hartley-mundy", "triggs"):
        est = estimate_fundamental(pairs[:8], conv)
        assert est.rank == 8 and est.unknowns == 9
        assert Tensor(est.tensor).projectively_equal(Tensor(fundamental_matrix(A, B, conv)))
    with pytest.raises(EstimationError):
        estimate_fundamental(pairs[:7])


@pytest.mark.parametrize("seed", range(3))
def test_trifocal_estimation_points_lines_mixed(seed):
    rng = random.Random(seed)
    cams = generic_cameras(rng, 3)
    T = trifocal_tensor(*cams)
    pts = correspondences(rng, cams, 8)
    assert [design_trifocal(pts[:n]).rank() for n in (6, 7, 8)] == [24, 26, 26]
    est = estimate_trifocal(pts[:7])
    assert est.rank == 26 and est.tensor.projectively_equal(T)
    with pytest.raises(EstimationError):
        estimate_trifocal(pts[:6])
    # 13 lines (2 equations each, (5.35))
    lines = []
    for _ in range(13):
        X, Y = world_point(rng, cams), world_point(rng, cams)
        lines.append([line(l) for l in line_images(cams, X, Y)])
    est = estimate_trifocal(lines)
    assert est.rank == 26 and est.tensor.projectively_equal(T)
    # mixture: 2 #lines + 4 #points >= 26 (seed 002 §5:2.5)
    est = estimate_trifocal(pts[:5] + lines[:3])
    assert est.rank == 26 and est.tensor.projectively_equal(T)
    # point-line-line rows (5.33)
    plls = []
    for c in correspondences(rng, cams, 26):
        plls.append([point(c[0]), line(line_through(rng, c[1])), line(line_through(rng, c[2]))])
    est = estimate_trifocal(plls)
    assert est.rank == 26 and est.tensor.projectively_equal(T)
    # the Triggs tensor is the same ray
    assert est.tensor.projectively_equal(trifocal_tensor(*cams, convention="triggs"))


def test_quadrifocal_estimation():
    rng = random.Random(5)
    cams = generic_cameras(rng, 4)
    pts = correspondences(rng, cams, 6)
    assert design_quadrifocal(pts[:5]).rank() == 70
    est = estimate_quadrifocal(pts)
    assert est.rank == 80 and est.tensor.projectively_equal(quadrifocal_tensor(*cams))
    with pytest.raises(EstimationError):
        estimate_quadrifocal(pts[:5])


@pytest.mark.parametrize("seed", range(4))
def test_epipoles_and_camera_retrieval(seed):
    rng = random.Random(seed)
    cams = generic_cameras(rng, 3)
    A, B, C = cams
    T = estimate_trifocal(correspondences(rng, cams, 7)).tensor      # exact, arbitrary scale
    e2, e3 = epipoles_from_trifocal(T)
    assert e2.cross(epipole(image=B, of=A)).is_zero() and e3.cross(epipole(image=C, of=A)).is_zero()
    H, Cm = retrieval_system(e2, e3)
    assert H.rank() == 15 and Cm.rank() == 3                          # gauge freedom of (5.4)
    M1, M2, M3 = cameras_from_trifocal(T)
    assert M1.matrix == Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    for j in range(3):                                                # the gauge a_j . a_4 = 0
        assert sum(M2.matrix[i, j] * M2.matrix[i, 3] for i in range(3)) == 0
    assert trifocal_tensor(M1, M2, M3) == T                           # recomputed by (5.30), exactly
    G, s = projective_gauge(cams, [M1, M2, M3])
    for P, Mr, x in zip(cams, (M1, M2, M3), s):
        assert P.matrix @ G == Mr.matrix * x


def test_closed_form_512_needs_unit_epipoles():
    rng = random.Random(2)
    a4 = Vector([fmpq(2, 7), fmpq(3, 7), fmpq(6, 7)])
    b4 = Vector([fmpq(3, 5), 0, fmpq(4, 5)])
    B = Camera(Matrix([[rng.randint(-9, 9) for _ in range(3)] + [a4[i]] for i in range(3)]))
    C = Camera(Matrix([[rng.randint(-9, 9) for _ in range(3)] + [b4[i]] for i in range(3)]))
    T = trifocal_normal_form(B, C)

    def rebuilt(M2, M3):
        return trifocal_normal_form(Camera(M2), Camera(M3))

    assert rebuilt(*closed_form_512(T, a4, b4)) == T                          # |a4| = |b4| = 1: right
    assert not rebuilt(*closed_form_512(T, a4 * 7, b4 * 5)).projectively_equal(T)  # printed form, other scale
    assert rebuilt(*closed_form_512(T, a4 * 7, b4 * 5, rational=True)) == T   # scale-free variant


def test_estimation_errors():
    T = Tensor.zeros((3, 3, 3))
    with pytest.raises(EstimationError):
        epipoles_from_trifocal(T)
    rng = random.Random(8)
    a, b = generic_cameras(rng, 3), generic_cameras(rng, 3)
    assert projective_gauge(a, b) is None                      # unrelated triples of cameras
    g = projective_gauge(a[:1], b[:1])                          # one camera: always related
    assert g is not None and a[0].matrix @ g[0] == b[0].matrix * g[1][0]
