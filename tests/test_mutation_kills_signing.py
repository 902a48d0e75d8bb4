"""certify.check_signed and certify.check_unsignable against brute force (issue 14): on small reconstructions
with rank-3 cameras (finite or not) every choice of signs +-q_k is accepted as a signing exactly when each
camera sees all signed points on one side of its principal plane, and every index quadruple (i, j, k, l) is
accepted as an unsignability proof exactly when sign(w_ik w_jk) != sign(w_il w_jl) (Lemma 5); rank-2 cameras
and points on a principal plane are no reconstruction; wrong shapes are named."""

from __future__ import annotations

import itertools
import random
from fractions import Fraction

import pytest

from exactchiral.chirality import certify
from exactchiral.errors import CertificateFormatError


def _sign(x):
    return (x > 0) - (x < 0)


def _w(A, q):
    return sum(Fraction(a) * Fraction(b) for a, b in zip(A[2], q))


def _rank3(A) -> bool:
    import sympy as sp
    return sp.Matrix(A).rank() == 3


def _instances(count=14, seed=5):
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        m, n = rng.choice([2, 3]), rng.choice([2, 3, 4])
        As = [[[rng.randint(-2, 2) for _ in range(4)] for _ in range(3)] for _ in range(m)]
        if len(out) % 4 == 0:
            As[0][2] = [0, 0, 0, 1]                         # a camera whose principal plane is the plane at infinity
        qs = [[rng.randint(-3, 3) for _ in range(4)] for _ in range(n)]
        if all(_rank3(A) for A in As) and all(_w(A, q) != 0 for A in As for q in qs):
            out.append((As, qs))
    return out


@pytest.mark.parametrize("As, qs", _instances())
def test_signings_and_unsignability_proofs_match_brute_force(As, qs):
    m, n = len(As), len(qs)
    signable = False
    for eps in itertools.product((1, -1), repeat=n):
        ss = [[e * x for x in q] for e, q in zip(eps, qs)]
        want = all(len({_sign(_w(A, s)) for s in ss}) == 1 for A in As)
        signable |= want
        assert certify.check_signed(As, qs, ss) == want, (eps, want)
    w = [[_sign(_w(A, q)) for q in qs] for A in As]
    proofs = 0
    for i, j, k, l in itertools.product(range(m), range(m), range(n), range(n)):
        want = w[i][k] * w[j][k] != w[i][l] * w[j][l]
        proofs += want
        assert certify.check_unsignable(As, qs, (i, j, k, l)) == want, (i, j, k, l)
    assert (proofs > 0) == (not signable)                   # Lemma 5: unsignable iff some quadruple proves it


def test_other_points_and_other_indices_prove_nothing():
    As, qs = _instances()[1]
    assert not certify.check_signed(As, qs, [[2 * x for x in q] for q in qs])         # not +-q_k
    assert not certify.check_signed(As, qs, qs[1:])
    assert not certify.check_signed(As, qs, qs + [qs[0]])
    m, n = len(As), len(qs)
    for quad in ((m, 0, 0, 1), (0, m, 0, 1), (0, 0, n, 0), (0, 0, 0, n), (-1, 0, 0, 1)):
        assert not certify.check_unsignable(As, qs, quad)


def test_rank_two_cameras_and_points_on_a_principal_plane_are_no_reconstruction():
    A = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    flat = [[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 0]]                              # rank 2
    qs = [[0, 0, 1, 1], [0, 0, 2, 1]]
    assert certify.check_signed([A], qs, qs)
    assert not certify.check_signed([A, flat], qs, qs)
    assert not certify.check_unsignable([A, flat], qs, (0, 1, 0, 1))
    on_plane = [[0, 0, 1, 1], [1, 0, 0, 1]]                                         # w = 0 for the second
    assert not certify.check_signed([A], on_plane, on_plane)
    assert not certify.check_unsignable([A], on_plane, (0, 0, 0, 1))


@pytest.mark.parametrize("cert, words", [
    ((0, 1, 0), "the signing certificate must have 4 indices, got 3"),
    ((0, 1, 0, 1.0), "the signing certificate must list integer indices"),
    ((0, True, 0, 1), "the signing certificate must list integer indices"),
    ("0101", "the signing certificate must be a sequence, got str"),
])
def test_malformed_unsignability_proofs_are_named(cert, words):
    As, qs = _instances()[0]
    with pytest.raises(CertificateFormatError, match=words):
        certify.check_unsignable(As, qs, cert)


def test_malformed_signed_points_are_named():
    As, qs = _instances()[0]
    with pytest.raises(CertificateFormatError, match="point 1 must have 4 coordinates"):
        certify.check_signed(As, qs, [q[:3] for q in qs])
