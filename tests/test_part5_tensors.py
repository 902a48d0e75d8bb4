"""Seed 002 Part V: the exact forms of exactchiral.tensors.trifocal_extra (issue 27)."""

from __future__ import annotations

import pytest

from exactchiral.errors import PointError, ShapeError
from exactchiral.generate import RandomSource
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import fundamental_matrix, trifocal_tensor
from exactchiral.tensors.fundamental import fundamental_hm_520
from exactchiral.tensors import trifocal_extra as tx
from exactchiral.tensors.constraints import trilinear_510, trilinear_511, trilinear_529
from exactchiral.tensors.estimation import EstimationError
from exactchiral.tensors.instances import generic_cameras, images, line_images, world_point


@pytest.fixture(scope="module")
def rig():
    src = RandomSource(seed=27)
    cams = generic_cameras(src, 3)
    return cams, [images(cams, world_point(src, cams)) for _ in range(8)], src


ARBITRARY = [Vector([2, -1, 3]), Vector([1, 4, -2]), Vector([5, 1, 1])]


def test_510_rows_are_the_residual(rig):
    cams, pts, _ = rig
    T = trifocal_tensor(*cams)
    R = trilinear_510(T, *ARBITRARY)
    t = T.flat()
    for ix in R.indices():
        assert tx.shashua_510_row(*ARBITRARY, *ix).dot(t) == R[ix]
    assert (tx.shashua_510_rows(*pts[0]) @ t).is_zero()
    assert not (tx.shashua_510_rows(*ARBITRARY) @ t).is_zero()   # a non-correspondence is rejected
    assert tx.shashua_510_rows(*pts[0]).rank() == 4


def test_511_is_minus_510_and_needs_finite_points(rig):
    cams, pts, _ = rig
    T = trifocal_tensor(*cams)
    R11 = trilinear_511(T, *ARBITRARY)
    rows = tx.shashua_511_rows(*ARBITRARY)
    s = [u / u[2] for u in ARBITRARY]
    for i in range(2):
        for l in range(2):
            assert rows.row(2 * i + l).dot(T.flat()) == R11[i, l]
            assert rows.row(2 * i + l) == -tx.shashua_510_row(*s, i, 2, l, 2)
    with pytest.raises(PointError):
        tx.shashua_511_rows(Vector([1, 2, 0]), *ARBITRARY[1:])
    with pytest.raises(PointError):
        tx.shashua_510_row(Vector([0, 0, 0]), *ARBITRARY[1:], 0, 1, 0, 1)


def test_mixed_design_counts(rig):
    cams, pts, src = rig
    T = trifocal_tensor(*cams).flat()
    lines = []
    while len(lines) < 13:
        X, Y = world_point(src, cams), world_point(src, cams)
        ls = line_images(cams, X, Y)
        lines.append(([cams[0].matrix @ (X * 2 + Y), cams[0].matrix @ (X - Y * 3)], ls[1], ls[2]))
    for P, L in ((7, 0), (0, 13), (3, 7), (6, 1)):
        est = tx.estimate_trifocal_lines_points(pts[:P], lines[:L])
        assert est.rank == 26 and Matrix.from_rows([est.tensor.flat(), T]).rank() == 1
    with pytest.raises(EstimationError):
        tx.estimate_trifocal_lines_points(pts[:6], [])           # 24 equations: not determined
    with pytest.raises(EstimationError):
        tx.estimate_trifocal_lines_points(pts[:3], lines[:6])    # 2*6 + 4*3 = 24
    D = tx.design_lines_points(pts[:7], [], equations="5.29")
    assert D.nrows == 63 and D.rank() == 26
    with pytest.raises(ShapeError):
        tx.design_lines_points()
    with pytest.raises(ShapeError):
        tx.point_rows(*pts[0], equations="5.12")
    with pytest.raises(ShapeError):
        tx.line_rows([pts[0][0]], lines[0][1], lines[0][2])


def test_520_521(rig):
    cams, _, _ = rig
    A, B = cams[:2]
    F = fundamental_matrix(A, B)
    assert fundamental_hm_520(A, B) == F
    assert tx.contract_521(F) == tx.minors_521(A, B)
    # a wrong F (transposed) does not satisfy (5.21)
    assert tx.contract_521(F.T) != tx.minors_521(A, B)


def test_three_view_minors_and_527(rig):
    cams, pts, _ = rig
    m = tx.three_view_minors(cams, pts[0])
    assert len(m) == 36 and all(v == 0 for v in m.values())
    kinds = [tx.minor_kind(k)[0] for k in m]
    assert kinds.count("bilinear") == 9 and kinds.count("trilinear") == 9 and kinds.count("trilinear-other") == 18
    assert tx.minor_kind((4, 3)) == ("bilinear", 1, 2)
    assert tx.minor_kind((3, 7)) == ("trilinear", 0, 1)
    other = tx.three_view_minors(cams, ARBITRARY)
    assert any(v != 0 for v in other.values())
    assert tx.trilinear_527(*cams, *ARBITRARY) == trilinear_529(trifocal_tensor(*cams), *ARBITRARY)
    with pytest.raises(ShapeError):
        tx.three_view_minors(cams[:2], pts[0][:2])


def test_lines_through():
    u = Vector([2, -3, 5])
    L = tx.lines_through(u)
    for x in range(3):
        assert L.col(x).dot(u) == 0 and L.col(x).dot(tx.unit(x)) == 0
    assert L == -L.T
    assert [list(L.col(x)) for x in range(3)] == [[0, -5, -3], [5, 0, -2], [3, 2, 0]]
