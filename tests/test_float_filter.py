"""The float filter of chirality.membership tested where it matters (issue 14): points built exactly at
distances 1e-12 .. 1e-300 from a principal plane and from the plane at infinity, then rounded to their nearest
doubles; cameras with huge and tiny entries; subnormal coordinates; overflowing products.  The filtered answer
must equal the exact answer on every point, and overflow / underflow must fall back to exact arithmetic, never
raise.  The tests are about behaviour (filtered == exact), not about the filter's internals."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from exactchiral.chirality import membership as mb
from exactchiral.chirality.domain import forms, nonempty
from exactchiral.generate import RandomSource
from exactchiral import generate as gen
from exactchiral.geometry import Arrangement, Camera

def fq(x) -> fmpq:
    """The exact rational of a float or Fraction, as fmpq."""
    f = Fraction(x)
    return fmpq(f.numerator, f.denominator)


DISTANCES = [10.0 ** -k for k in (12, 16, 20, 30, 50, 100, 150, 200, 250, 300)]


def exact_inside(points: np.ndarray, arr: Arrangement) -> np.ndarray:
    """Reference: every double read exactly (Fraction), every form evaluated over Q, the rule of Remark 4
    (all l(q) >= 0 or all <= 0, D_A nonempty)."""
    if not nonempty(arr).nonempty:
        return np.zeros(len(points), dtype=bool)
    fs = [[Fraction(int(x.p), int(x.q)) for x in l] for _, l in forms(arr)]
    out = []
    for row in points:
        q = [Fraction(float(v)) for v in row]
        vals = [sum(a * b for a, b in zip(l, q)) for l in fs]
        out.append(all(v >= 0 for v in vals) or all(v <= 0 for v in vals))
    return np.array(out, dtype=bool)


def nearest_doubles(q):
    """The nearest doubles of an exact point, or None when a coordinate is beyond the double range."""
    try:
        return [float(Fraction(int(x.p), int(x.q))) if hasattr(x, "p") else float(x) for x in q]
    except OverflowError:
        return None


def arrangements():
    """Integer cameras with nonempty domains (facing scenes) and a few of random orientation."""
    out = []
    for seed in range(4):
        src = RandomSource(seed)
        arr = gen.arrangement(src, m=3, height=6)
        out.append(gen.facing(src, arr, height=6)[0])
    return out


def near_plane_points(arr: Arrangement, seed: int = 0) -> np.ndarray:
    """For every form l (principal planes and n_inf) points q = q0 + delta w with l(q0) = 0 exactly:
    (a) q0 integer with a zero coordinate j where l_j != 0, w = +-e_j: the tiny distance survives rounding;
    (b) q0 rational on the plane, w random, the exact sum rounded to its nearest doubles (|l(q)| then ~1e-17
    relative, below the float error of l(q)); (c) q0 itself (l(q) = 0)."""
    import random

    rng = random.Random(seed)
    pts = []
    for _, l in forms(arr):
        l = [fmpq(x) for x in l]
        nz = [j for j in range(4) if l[j] != 0]
        for delta in DISTANCES:
            for _ in range(3):
                j = rng.choice(nz)
                others = [k for k in range(4) if k != j]
                q0 = [fmpq(rng.randint(-9, 9)) for _ in range(4)]
                # make l(q0) = 0 by solving for one other coordinate k with l_k != 0 (or zero all the others)
                q0[j] = fmpq(0)
                ks = [k for k in others if l[k] != 0]
                if ks:
                    k = ks[0]
                    q0[k] = fmpq(0)
                    rest = sum((l[i] * q0[i] for i in range(4)), fmpq(0))
                    q0[k] = -rest / l[k]
                else:
                    q0 = [fmpq(0) if i in others else q0[i] for i in range(4)]
                    q0[others[0]] = fmpq(1)
                if not any(q0):
                    q0[others[0]] = fmpq(1)
                for sgn in (1, -1):
                    qa = list(q0)
                    qa[j] = fq(sgn * delta)   # exact double delta, placed where q0 is 0
                    pts.append(nearest_doubles(qa))
                w = [fmpq(rng.randint(-5, 5)) for _ in range(4)]
                d = fq(delta)
                pts.append(nearest_doubles([a + d * b for a, b in zip(q0, w)]))
                pts.append(nearest_doubles(q0))
    return np.array([p for p in pts if p is not None and any(p)], dtype=np.float64)


@pytest.mark.parametrize("k", range(4))
def test_points_near_principal_planes_and_infinity(k):
    arr = arrangements()[k]
    Q = near_plane_points(arr, seed=k)
    res = mb.members(Q, arr)
    ref = exact_inside(Q, arr)
    assert res.domain_nonempty
    assert np.array_equal(res.inside, ref), np.flatnonzero(res.inside != ref)[:5]
    assert 0 < res.fallback_points < len(Q)         # the hard points did reach the exact path, the easy ones not


def test_the_tests_catch_a_filter_without_its_bound(monkeypatch):
    """With the error bound set to 0 the filter trusts every float sign: it misclassifies points of these
    tests (issue 14: nothing noticed before, because the tests drew points far from every plane)."""
    monkeypatch.setattr(mb, "BOUND_FACTOR", 0.0)
    monkeypatch.setattr(mb, "UNDERFLOW", 0.0)
    wrong = 0
    for k, arr in enumerate(arrangements()):
        Q = near_plane_points(arr, seed=k)
        wrong += int((mb.members(Q, arr).inside != exact_inside(Q, arr)).sum())
    assert wrong > 0


def scaled(arr: Arrangement, factor) -> Arrangement:
    return Arrangement([Camera(A.matrix * factor) for A in arr])


@pytest.mark.parametrize("factor", [fmpq(10) ** 300, fmpq(1, 10) ** 300, fq(1e200),
                                    fq(5e-324), fmpq(2) ** 1100])
def test_huge_and_tiny_camera_entries(factor):
    """Camera entries 10^300, 10^-300, 2^1100 (beyond every double), a subnormal: the principal rays scale by
    factor^4 (they overflow or underflow float64 by far); the answer must not change and must not raise."""
    arr = arrangements()[0]
    Q = near_plane_points(arr, seed=7)
    big = scaled(arr, factor)
    res = mb.members(Q, big)
    assert np.array_equal(res.inside, exact_inside(Q, arr))


def test_mixed_magnitudes_within_a_camera():
    """One camera with entries of very different sizes: its ray has entries spanning ~600 orders of magnitude,
    some of which round into the subnormal range after scaling (covered by the bound's absolute term)."""
    t = fmpq(1, 10) ** 330
    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [t, t, 1, t]])
    A2 = Camera([[0, 0, 1, 0], [0, 1, 0, 0], [-1, t, t, 5]])
    arr = Arrangement([A1, A2])
    rng = np.random.default_rng(0)
    Q = np.vstack([near_plane_points(arr, seed=3), rng.normal(size=(200, 4)) * 10.0 ** rng.integers(-300, 300,
                                                                                                  size=(200, 1))])
    Q = np.vstack([Q, [[1e300, 1e300, 1e-300, 0.0], [1e300, 0.0, 1e-310, 0.0], [-1e300, 1e-300, 0.0, 1e-320]]])
    res = mb.members(Q, arr)
    assert np.array_equal(res.inside, exact_inside(Q, arr))


def test_subnormal_and_overflowing_points_fall_back_without_error():
    arr = arrangements()[1]
    tiny = [5e-324, -5e-324, 1e-310, 2.5e-308, 0.0]
    huge = [1.7e308, -1.7e308, 1e308, 1e200]
    rng = np.random.default_rng(1)
    pts = [[rng.choice(tiny), rng.choice(tiny), rng.choice(tiny), rng.choice(tiny)] for _ in range(100)]
    pts += [[rng.choice(huge), rng.choice(huge), rng.choice(huge + tiny), rng.choice(huge + tiny)] for _ in range(100)]
    pts += [[1.7e308, 1.7e308, 1.7e308, 1.7e308], [5e-324, 0, 0, 0], [0, 0, 0, 5e-324], [0, 0, 0, -5e-324]]
    Q = np.array([p for p in pts if any(p)], dtype=np.float64)
    with np.errstate(all="raise"):   # the filter must not leak floating-point warnings either
        res = mb.members(Q, arr)
    assert np.array_equal(res.inside, exact_inside(Q, arr))


def test_random_points_mostly_decided_by_the_float():
    arr = arrangements()[2]
    Q = np.random.default_rng(2).normal(size=(2000, 4))
    res = mb.members(Q, arr)
    assert np.array_equal(res.inside, exact_inside(Q, arr))
    assert res.fallback_rate < 0.01


def test_bad_points_are_input_errors():
    from exactchiral.errors import InputError

    arr = arrangements()[0]
    for bad in (np.array([[np.nan, 0, 0, 1.0]]), np.array([[np.inf, 0, 0, 1.0]]), np.zeros((2, 3)),
                np.zeros((2, 4), dtype=np.float32)):
        with pytest.raises(InputError):
            mb.members(bad, arr)


def test_empty_domain_and_fallback_counts():
    from exactchiral.claims.chiral_domain import _joint_image as c4

    tt = c4.train_track_plus()
    Q = np.random.default_rng(3).normal(size=(10, 4))
    res = mb.members(Q, tt)
    assert not res.domain_nonempty and not res.inside.any() and res.inside.dtype == bool and len(res.inside) == 10
    assert (res.fallback_entries, res.fallback_points) == (0, 0)
    arr = arrangements()[0]
    easy = mb.members(np.random.default_rng(4).normal(size=(50, 4)), arr)
    assert easy.domain_nonempty and easy.fallback_entries == easy.fallback_points == 0
    on_planes = np.array([[1.0, 2.0, 3.0, 0.0], [0.0, 0.0, 0.0, 1.0]], dtype=np.float64)
    hard = mb.members(np.vstack([on_planes, near_plane_points(arr, seed=1)]), arr)
    assert hard.fallback_entries >= hard.fallback_points > 0
    assert hard.fallback_rate == hard.fallback_points / len(hard.inside)


def test_exact_form_signs_reads_doubles_exactly():
    arr = arrangements()[1]
    Nq = mb._form_matrix(arr)
    for q in ([0.1, 0.2, 0.3, 1.0], [5e-324, 0.0, 1e300, -1.0], [1.0, 0.0, 0.0, 0.0]):
        fs = [[Fraction(int(x.p), int(x.q)) for x in col] for col in Nq]
        ref = [(v > 0) - (v < 0) for v in (sum(a * Fraction(b) for a, b in zip(l, q)) for l in fs)]
        assert mb.exact_form_signs(q, Nq) == ref
