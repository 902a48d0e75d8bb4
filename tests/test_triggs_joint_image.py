"""The joint image Grassmannian, Table 1 and Table 2 of seed 001 (Triggs)."""

import random

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral.errors import CameraError, PointError
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import all_matching_tensors
from exactchiral.tensors import grassmann_identities as gi
from exactchiral.tensors import reconstruction_equations as rq
from exactchiral.tensors.instances import generic_cameras
from exactchiral.tensors.joint_image import (JointImage, degrees_of_freedom, grassmannian_from_tensors,
                                             jacobian_rank, tensors_from_grassmannian)

X1 = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3]],
      [[0, 1, 0, 1], [0, 0, 1, -1], [1, 0, 0, 2]], [[1, 1, 0, 0], [0, 1, 1, 1], [1, 0, 1, -2]]]


def test_golden_rig_values():
    """The catalogue's golden rig X1, computed independently there."""
    J = JointImage(X1)
    assert J.fundamental(0, 1) == Matrix([[0, fmpq(-1, 8), fmpq(1, 12)], [fmpq(1, 8), 0, fmpq(-1, 24)],
                                          [fmpq(-1, 12), fmpq(1, 24), 0]])
    assert J.epipole(0, 1) == Vector([fmpq(-1, 24), fmpq(-1, 12), fmpq(-1, 8)])
    assert J.epipole(0, 1, "triggs-table") == -J.epipole(0, 1)
    assert J.component((0, 0), (0, 1), (0, 2), (1, 0)) == fmpq(1, 24)
    H = J.quadrifocal(0, 1, 2, 3)
    assert (H[0, 0, 0, 1], H[0, 0, 1, 0], H[0, 1, 1, 0]) == (fmpq(1, 24), fmpq(-1, 24), fmpq(-1, 12))
    assert sum(1 for x in H.entries() if x != 0) == 52


@given(st.integers(0, 2**32 - 1).map(random.Random))
@settings(max_examples=8, deadline=None)
def test_bijection_both_directions(r):
    m = r.randint(2, 4)
    cams = generic_cameras(r, m, 6)
    J = JointImage(cams)
    T = tensors_from_grassmannian(J)
    assert T == all_matching_tensors(cams, "triggs")
    assert grassmannian_from_tensors(T, m) == J.I


def test_dof_and_coincident_centres():
    r = random.Random(1)
    assert degrees_of_freedom([3] * 4, 3)["closed_form"] == 29
    assert jacobian_rank(generic_cameras(r, 3)) == 21
    P = generic_cameras(r, 1)[0]
    M = Matrix([[2, 1, 0], [0, 1, 1], [1, 0, 3]])
    J = JointImage([P, M @ P.matrix])
    assert J.rank() == 3 and J.I.is_zero()
    with pytest.raises(CameraError):
        JointImage([[[1, 0, 0, 0], [2, 0, 0, 0], [0, 0, 1, 0]]])


@given(st.integers(0, 2**32 - 1).map(random.Random))
@settings(max_examples=10, deadline=None)
def test_table1_corrected_rows_hold_and_printed_sign_rows_fail(r):
    cams = generic_cameras(r, 3, 6)
    t = gi.TripleTensors.from_cameras(cams)
    for name in gi.row_names():
        assert all(v == 0 for v in gi.corrected(name, t).values()), name
    for name in gi.E_DEPENDENT + ("T14",):
        assert any(v != 0 for v in gi.printed(name, t).values()), name   # the check can fail, and does here


def test_table1_on_a_rescaled_rig():
    r = random.Random(4)
    cams = [Matrix(P.matrix * s) for P, s in zip(generic_cameras(r, 3), [fmpq(-2, 3), 5, fmpq(1, 7)])]
    J = JointImage(cams)
    t = gi.TripleTensors.from_I(lambda ix: J.component(*ix), zero=fmpq(0))
    assert all(all(v == 0 for v in gi.corrected(n, t).values()) for n in gi.row_names())


def test_table2_and_scale_factors():
    r = random.Random(8)
    cams = generic_cameras(r, 5)
    J = JointImage(cams)
    X = Vector([2, -1, 3, 1])
    s = [fmpq(3), fmpq(-1, 2), fmpq(5, 3), fmpq(7), fmpq(-2)]
    xs = [(P.matrix @ X) / si for P, si in zip(cams, s)]
    t = rq.JointTensors.of(J)
    for name, k in rq.TABLE2_IMAGES.items():
        assert all(v == 0 for v in rq.table2_residual(name, t, xs[:k], s[:k]).values()), name
    for name in ("R1", "R2", "R4"):
        k = rq.TABLE2_IMAGES[name]
        assert any(v != 0 for v in rq.table2_residual(name, t, xs[:k], s[:k], printed=True).values())
    xa, lam = rq.reconstruct_in_joint_image(J, xs)
    assert Matrix.from_rows([Vector(lam), Vector(s)]).rank() == 1 and J.contains(xa)
    bad = list(xs)
    bad[0] = Vector([1, 0, 0])
    assert rq.reconstruct_in_joint_image(J, bad) is None and rq.reconstruct(cams, bad) is None
    with pytest.raises(PointError):
        rq.reduced_reconstruction_matrix(cams[:2], [Vector([0, 1, 2]), xs[1]])
