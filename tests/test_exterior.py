"""Exterior algebra with seed 001's normalisations (exactchiral.tensors.exterior)."""

import random
from itertools import combinations

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral.errors import InputError, ShapeError
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import exterior as ex
from exactchiral.tensors.joint_image import JointImage
from exactchiral.tensors.instances import generic_cameras
from exactchiral.tensors.tensor import Tensor


def _vecs(r, n, k, h=5):
    while True:
        vs = [Vector([r.randint(-h, h) for _ in range(n)]) for _ in range(k)]
        if Matrix.from_rows(vs).rank() == k:
            return vs


def test_antisymmetrize_normalisation():
    T = Tensor([[1, 2, 0], [5, 3, 1], [4, 0, 2]])
    A = ex.antisymmetrize(T)
    assert A[0, 1] == fmpq(2 - 5, 2) and A[1, 0] == fmpq(5 - 2, 2) and A[2, 2] == 0
    assert ex.symmetrize(T)[0, 1] == fmpq(7, 2)


def test_component_signs_and_from_tensor():
    G = ex.AntisymmetricTensor(4, 2, {(0, 1): 3, (3, 2): 5})
    assert G[1, 0] == -3 and G[2, 3] == -5 and G[1, 1] == 0
    assert ex.AntisymmetricTensor.from_tensor(G.to_tensor()) == G
    with pytest.raises(InputError):
        ex.AntisymmetricTensor.from_tensor(Tensor([[0, 1], [1, 0]]))     # symmetric, not antisymmetric
    with pytest.raises(InputError):
        ex.AntisymmetricTensor(3, 2, {(1, 1): 2})
    with pytest.raises(ShapeError):
        ex.AntisymmetricTensor(3, 4)


@given(st.integers(0, 2**32 - 1).map(random.Random))
@settings(max_examples=25, deadline=None)
def test_grassmann_coordinates_wedge_dual(r):
    n = r.randint(3, 6)
    k = r.randint(1, n - 1)
    vs = _vecs(r, n, k)
    G = ex.grassmann_coordinates(vs)
    W = ex.grassmann_coordinates(vs[:1])
    for v in vs[1:]:
        W = ex.wedge(W, v)
    assert W == G                                        # iterated normalised wedge = 1/k! minors
    assert ex.hodge_inverse(ex.hodge_dual(G)) == G       # the paper's round trip, exactly
    assert ex.is_simple(G) and ex.simplicity_certificate(G).simple
    inside = sum((v * r.randint(-3, 3) for v in vs), Vector([0] * n))
    assert ex.in_span(G, inside)
    out = Vector([r.randint(-5, 5) for _ in range(n)])
    assert ex.in_span(G, out) == (Matrix.from_rows(vs + [out]).rank() == k)
    # the dual coordinates of the annihilator are proportional to the Hodge dual (App. A.2)
    ann = Matrix.from_rows(vs).nullspace()
    if ann:
        assert ex.dual_grassmann_coordinates(ann).projectively_equal(ex.hodge_dual(G))


def test_random_antisymmetric_tensors_violate_the_relations():
    """The negative control: relations can fail, and the certificate is a relation that really is nonzero."""
    r = random.Random(2024)
    violated = 0
    for n, k in [(5, 2), (6, 3), (6, 4), (7, 3)]:
        for _ in range(5):
            R = ex.random_antisymmetric(r, n, k)
            cert = ex.simplicity_certificate(R)
            assert not cert.simple and not ex.is_simple(R)
            al, be, v = cert.relation
            assert v != 0 and ex.grassmann_relation(R, al, be) == v
            violated += 1
            duals = [ex.dual_grassmann_relation(R, A, B) for A in combinations(range(n), n - k - 1)
                     for B in combinations(range(n), k - 1)]
            assert any(x != 0 for x in duals)
    assert violated == 20


def test_real_joint_images_satisfy_every_relation_exactly():
    r = random.Random(5)
    J = JointImage(generic_cameras(r, 2))
    rels = list(ex.grassmann_relations(J.I))
    assert len(rels) == 20 * 6 and all(v == 0 for _, _, v in rels)
    duals = [ex.dual_grassmann_relation(J.I, A, B) for A in combinations(range(6), 1)
             for B in combinations(range(6), 3)]
    assert all(x == 0 for x in duals)
    J3 = JointImage(generic_cameras(r, 3))
    assert all(v == 0 for _, _, v in ex.grassmann_relations(J3.I, alphas_from=range(4)))
    assert ex.is_simple(J3.I)
    # perturbing one component breaks simplicity (the relations are not vacuous on real data)
    c = dict(J3.I.items())
    k0 = next(iter(c))
    c[k0] = c[k0] + 1
    assert not ex.is_simple(ex.AntisymmetricTensor(9, 4, c))


def test_apply_linear_is_cauchy_binet():
    r = random.Random(3)
    vs = _vecs(r, 4, 2)
    M = Matrix([[r.randint(-4, 4) for _ in range(4)] for _ in range(5)])
    assert ex.apply_linear(ex.grassmann_coordinates(vs), M) == ex.grassmann_coordinates([M @ v for v in vs])


def test_meet_and_join():
    e = [Vector([1 if i == j else 0 for i in range(4)]) for j in range(4)]
    A = ex.grassmann_coordinates([e[0], e[1], e[2]])
    B = ex.grassmann_coordinates([e[1], e[2], e[3]])
    assert ex.meet(A, B).projectively_equal(ex.grassmann_coordinates([e[1], e[2]]))
    assert ex.join(ex.grassmann_coordinates([e[0]]), ex.grassmann_coordinates([e[3]])).projectively_equal(
        ex.grassmann_coordinates([e[0], e[3]]))


def test_plucker_dimension():
    r = random.Random(9)
    for n, k in [(4, 2), (5, 2), (6, 3)]:
        assert ex.plucker_jacobian_rank(_vecs(r, n, k)) - 1 == k * (n - k) == ex.grassmannian_manifold_dimension(k, n)
