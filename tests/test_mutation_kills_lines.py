"""The preimage-line certificate of check_chiral_answer on many two-view instances (issue 14).

For two cameras the point of epipoles e = (e_12, e_21) has the baseline as its preimage line, so every pair gives
one.  Where the baseline misses D_A (off the centres) the solver answers "outside" with a Gordan vector y over the
forms restricted to the line; where it meets D_A the answer is "inside".  Here the Gordan conditions are re-derived
independently on the basis (c_1, c_2) of the baseline (the Cramer centres): y >= 0, y != 0, sum y_l l(c_1) = 0 =
sum y_l l(c_2).  Every rescaled, zero-padded or perturbed multiplier vector is accepted exactly when those hold,
and no certificate of one pair proves anything for a pair whose baseline meets D_A.
"""

from __future__ import annotations

import functools
import random
from dataclasses import replace

from flint import fmpq

from exactchiral.chirality import joint_image as ji
from exactchiral.errors import ArrangementError
from exactchiral.geometry import Arrangement
from exactchiral.geometry.camera import camera_from_ray


def _camera(rng, on_plane=None):
    """A random finite camera; with ``on_plane`` = (d, c) its centre lies on the plane d . (x - c) = 0 (another
    camera's principal plane: that camera's form then vanishes on the whole baseline)."""
    d = [0, 0, 0]
    while d == [0, 0, 0]:
        d = [rng.randint(-2, 2) for _ in range(3)]
    c = [rng.randint(-3, 3) for _ in range(3)]
    if on_plane is not None:
        d0, c0 = on_plane
        k = next(i for i in range(3) if d0[i] != 0)     # move c onto the plane along axis k
        rest = sum(d0[i] * (c[i] - c0[i]) for i in range(3) if i != k)
        c[k] = c0[k] - fmpq(rest, d0[k])
    n = tuple(d + [-sum(a * b for a, b in zip(d, c))])
    return camera_from_ray(n, tuple(c)), (d, c)


@functools.lru_cache(maxsize=1)
def _pairs(count=60, seed=11):
    rng = random.Random(seed)
    out, ins = [], []
    for _ in range(count):
        try:
            A, plane = _camera(rng)
            B, _ = _camera(rng, plane if rng.random() < 0.4 else None)
            arr = Arrangement([A, B])
        except (ArrangementError, ValueError):          # the same centre twice
            continue
        e = ji.point_of_epipoles(arr)
        x = ji.decide_chiral_joint_image(arr, e)
        if x.inside:
            ins.append((arr, e, x))
        elif "line" in x.certificate:     # (the other outside answers: D_A = {}, or e not in J_A)
            out.append((arr, e, x))
    return out, ins


def _gordan_on_baseline(arr, y) -> bool:
    fs = dict(ji.forms(arr))
    if not y or any(lab not in fs for lab in y) or any(v < 0 for v in y.values()) or all(v == 0 for v in y.values()):
        return False
    c1, c2 = arr[0].cramer_center, arr[1].cramer_center
    return all(sum((fs[lab].dot(c) * v for lab, v in y.items()), fmpq(0)) == 0 for c in (c1, c2))


def _variants(g, labels):
    yield {lab: fmpq(g[lab]) * 2 for lab in g}                               # rescaled: the same proof
    yield {lab: fmpq(g.get(lab, 0)) * fmpq(3, 7) for lab in labels}         # zeros for the other forms
    for lab in g:
        yield dict(g, **{lab: fmpq(g[lab]) * 2})                              # one multiplier doubled
        yield dict(g, **{lab: 0})                                             # one dropped
        yield dict(g, **{lab: fmpq(g[lab]) + fmpq(1, 10 ** 9)})               # one unit off
        yield {k: (v if k != lab else -fmpq(v)) for k, v in g.items()}        # a wrong sign
    yield {lab: 0 for lab in g}
    for lab in labels:                                                        # one form alone
        yield {k: (1 if k == lab else 0) for k in labels}


def _restricted(arr):
    """{label: (l(c_1), l(c_2))}: the forms on the baseline in the basis of the two Cramer centres."""
    c1, c2 = arr[0].cramer_center, arr[1].cramer_center
    return {lab: (l.dot(c1), l.dot(c2)) for lab, l in ji.forms(arr)}


def _own_gordan(arr):
    """A nonnegative nonzero y with sum y_l l = 0 on the baseline, if the kernel of the 2 x 3 system has one."""
    r = _restricted(arr)
    labels = list(r)
    R1 = [r[lab][0] for lab in labels]
    R2 = [r[lab][1] for lab in labels]
    y = [R1[1] * R2[2] - R1[2] * R2[1], R1[2] * R2[0] - R1[0] * R2[2], R1[0] * R2[1] - R1[1] * R2[0]]
    if all(v == 0 for v in y):                  # two proportional rows or worse: take a form that vanishes
        zero = [lab for lab in labels if r[lab] == (0, 0)]
        return {lab: (1 if lab == zero[0] else 0) for lab in labels} if zero else None
    if all(v <= 0 for v in y):
        y = [-v for v in y]
    return dict(zip(labels, y)) if all(v >= 0 for v in y) else None


def test_there_are_outside_and_inside_pairs():
    OUT, INS = _pairs()
    assert len(OUT) >= 3 and len(INS) >= 10
    for arr, e, x in OUT:
        assert "line" in x.certificate and ji.check_chiral_answer(arr, e, x)


def test_multipliers_are_accepted_exactly_when_they_are_a_gordan_vector_on_the_baseline():
    seen = set()
    for arr, e, x in _pairs()[0]:
        line = x.certificate["line"]
        labels = [lab for lab, _ in ji.forms(arr)]
        assert _gordan_on_baseline(arr, {k: fmpq(v) for k, v in line["gordan"].items()})
        for y in _variants(line["gordan"], labels):
            want = _gordan_on_baseline(arr, {k: fmpq(v) for k, v in y.items()})
            seen.add(want)
            got = ji.check_chiral_answer(arr, e, replace(x, certificate={"line": dict(line, gordan=y)}))
            assert got == want, (y, want)
    assert seen == {True, False}


def test_no_line_certificate_proves_a_baseline_that_meets_the_domain():
    """Another pair's certificate, and this pair's own Gordan vector where one exists (K then has empty interior,
    but a null direction of K off the centres lies in P(Q)): all rejected, the baseline meets D_A."""
    OUT, INS = _pairs()
    own = 0
    for arr, e, x in INS:
        for _, _, other in OUT:
            cert = {"line": other.certificate["line"]}
            assert not ji.check_chiral_answer(arr, e, ji.ChiralAnswer(False, certificate=cert, joint=x.joint))
        y = _own_gordan(arr)
        if y is not None:
            own += 1
            assert _gordan_on_baseline(arr, {k: fmpq(v) for k, v in y.items()})
            cert = {"line": {"gordan": y}}
            assert not ji.check_chiral_answer(arr, e, ji.ChiralAnswer(False, certificate=cert, joint=x.joint))
    assert own >= 3
