"""Epsilon tensors, [u]_x, signed minors, the Tensor class (exactchiral.tensors.epsilon / .tensor)."""

import random
from itertools import permutations, product

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings, strategies as st

from exactchiral.errors import CameraError, ShapeError
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import Tensor, epsilon, is_generic, levi_civita, skew
from exactchiral.tensors.epsilon import all_maximal_minors, signed_minor
from exactchiral.tensors.instances import generic_cameras

ints = st.integers(-20, 20)
vec3 = st.lists(ints, min_size=3, max_size=3)


def inversion_sign(p):
    """Sign by counting inversions (independent of levi_civita's cycle count)."""
    inv = sum(1 for a in range(len(p)) for b in range(a + 1, len(p)) if p[a] > p[b])
    return -1 if inv % 2 else 1


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_levi_civita_matches_inversion_count(n):
    for p in permutations(range(n)):
        assert levi_civita(*p) == inversion_sign(p)
    for ix in product(range(n), repeat=n):
        if len(set(ix)) < n:
            assert levi_civita(*ix) == 0


def test_epsilon_tensor_normalisation():
    assert epsilon(3)[0, 1, 2] == 1 and epsilon(3)[1, 0, 2] == -1 and epsilon(3)[0, 0, 1] == 0
    assert epsilon(4)[0, 1, 2, 3] == 1 and epsilon(4)[3, 2, 1, 0] == 1 and epsilon(4)[1, 0, 2, 3] == -1
    assert sum(abs(x) for x in epsilon(4).entries()) == 24
    with pytest.raises(ShapeError):
        epsilon(0)


def test_determinant_by_epsilon_contraction():
    # seed 001 App. A.1: Det(T) = (1/n!) eps_{a..} T^a_b .. eps^{b..}
    rng = random.Random(5)
    M = [[rng.randint(-9, 9) for _ in range(3)] for _ in range(3)]
    acc = 0
    for a in permutations(range(3)):
        for b in permutations(range(3)):
            acc += levi_civita(*a) * levi_civita(*b) * M[a[0]][b[0]] * M[a[1]][b[1]] * M[a[2]][b[2]]
    assert fmpq(acc, 6) == Matrix(M).det()


@given(vec3, vec3)
@settings(max_examples=40, deadline=None)
def test_skew_is_cross_product_and_epsilon_forms(u, v):
    S = skew(u)
    assert S @ Vector(v) == Vector(u).cross(Vector(v))
    assert S.T == -S
    eps = epsilon(3)
    for w in range(3):
        for p in range(3):
            # seed 002 5:3.4: S_{wp} = u^i eps_{ipw};  seed 001: eps_{ABC} x^A = [x]_x[C, B]
            assert S[w, p] == sum(u[i] * eps[i, p, w] for i in range(3))
            assert S[p, w] == sum(u[a] * eps[a, w, p] for a in range(3))


def test_skew_rejects_wrong_shape():
    with pytest.raises(ShapeError):
        skew([1, 2])


def test_signed_minor_and_genericity():
    rng = random.Random(2)
    cams = generic_cameras(rng, 3)
    mins = all_maximal_minors(cams)
    assert len(mins) == 126 and all(v != 0 for v in mins.values())
    # order matters: swapping two picked rows flips the sign
    picks = [(0, 0), (0, 1), (1, 2), (2, 0)]
    swapped = [(0, 1), (0, 0), (1, 2), (2, 0)]
    assert signed_minor(cams, picks) == -signed_minor(cams, swapped) != 0
    # a repeated centre kills genericity (every minor with 2 rows from each of the two cameras vanishes)
    P = cams[0].matrix
    K = Matrix([[2, 1, 0], [0, 1, 1], [1, 0, 3]])
    assert not is_generic([cams[0], K @ P, cams[2]])
    with pytest.raises(CameraError):
        signed_minor([[[1, 0, 0, 0], [2, 0, 0, 0], [0, 0, 1, 0]]], [(0, 0)] * 4)


def test_tensor_basics():
    T = Tensor([[[1, 2], [3, 4]], [[5, 6], [7, fmpq(1, 3)]]])
    assert T.shape == (2, 2, 2) and T[1, 1, 1] == fmpq(1, 3) and T[0, 1, 0] == 3
    assert T.transpose(0, 2, 1)[0, 0, 1] == T[0, 1, 0]
    assert T.transpose(2, 0, 1)[1, 0, 1] == T[0, 1, 1]
    assert np.allclose(T.to_numpy(), [[[1, 2], [3, 4]], [[5, 6], [7, 1 / 3]]])
    assert (2 * T).ratio(T) == 2 and T.ratio(Tensor.zeros((2, 2, 2))) is None
    assert not T.projectively_equal(T + Tensor.zeros((2, 2, 2)) + Tensor([[[1, 0], [0, 0]], [[0, 0], [0, 0]]]))
    assert T.to_nested()[1][0][1] == 6
    with pytest.raises(ShapeError):
        Tensor([[1, 2], [3]])
    with pytest.raises(ShapeError):
        T[0, 0]


@given(st.lists(ints, min_size=27, max_size=27), st.lists(ints, min_size=9, max_size=9),
       st.lists(ints, min_size=6, max_size=6))
@settings(max_examples=25, deadline=None)
def test_tensor_apply_matches_brute_force(t, m, n):
    T = Tensor._raw((3, 3, 3), [fmpq(x) for x in t])
    M = Matrix([m[0:3], m[3:6], m[6:9]])
    N = Matrix([n[0:3], n[3:6]])
    out = T.apply(M, None, N)
    assert out.shape == (3, 3, 2)
    for a, b, c in product(range(3), range(3), range(2)):
        assert out[a, b, c] == sum(M[a, i] * N[c, k] * T[i, b, k] for i in range(3) for k in range(3))
    v = Vector(m[0:3])
    assert T.contract(v, None, None) == Matrix([[sum(v[i] * T[i, b, c] for i in range(3)) for c in range(3)]
                                               for b in range(3)])
