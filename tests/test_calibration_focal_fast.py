"""The closed form of focal_lengths (seed 002 §6:5, (6.10)-(6.14)) against the report's steps: symbolically for
generic F (sympy), and focal_lengths against focal_lengths_stepwise (the products with the similarities and the
(6.10) re-check) on random, near-critical and critical F, every field and every failure case."""

from __future__ import annotations

import random
from collections import Counter

import pytest
import sympy as sp
from flint import fmpq

from exactchiral.calibration import focal_lengths as fo
from exactchiral.calibration import scenes
from exactchiral.errors import InputError
from exactchiral.generate import RandomSource
from exactchiral.numbers import Matrix, Vector, identity
from exactchiral.tensors import fundamental_matrix


def _printed_steps(F0, e, e2):
    """Steps 3-5 of §6:5.3 as printed, in sympy: S, S' (rational similarities), F_n = S'^{-T} F_0 S^{-1} with true
    inverses, (6.10)'s a = F_n33 / (e_1 e'_1), b = -F_n32 / e'_1, c = -F_n23 / e_1, d = F_n22 (normalised epipoles),
    (6.13)-(6.14) divided by rho^2.  Returns (F_n, S e, S' e', (a, b, c, d), k^2, k'^2)."""
    S = sp.Matrix([[e[0], e[1], 0], [-e[1], e[0], 0], [0, 0, 1]])
    S2 = sp.Matrix([[e2[0], e2[1], 0], [-e2[1], e2[0], 0], [0, 0, 1]])
    Fn = S2.inv().T * F0 * S.inv()
    en, en2 = S * sp.Matrix(e), S2 * sp.Matrix(e2)
    a = Fn[2, 2] / (en[0] * en2[0])
    b, c, d = -Fn[2, 1] / en2[0], -Fn[1, 2] / en[0], Fn[1, 1]
    k1 = -a * c * en[0] ** 2 / (a * c * en[2] ** 2 + b * d) / (e[0] ** 2 + e[1] ** 2)
    k2 = -a * b * en2[0] ** 2 / (a * b * en2[2] ** 2 + c * d) / (e2[0] ** 2 + e2[1] ** 2)
    return Fn, en, en2, (a, b, c, d), k1, k2


def test_closed_form_is_the_printed_steps_for_generic_F():
    """For symbolic F_0, e, e': the closed form's (a, b, c, d) are the printed ones times rho^2 rho'^2 > 0 (the
    adjugates of S, S' instead of their inverses), rho^2 = e_1^2 + e_2^2, and k^2, k'^2 are the printed (6.13)-(6.14)
    over rho^2 — identities of rational functions."""
    m, e, e2 = sp.symbols("m0:9"), sp.symbols("e0:3"), sp.symbols("d0:3")
    _, en, en2, abcd, k1, k2 = _printed_steps(sp.Matrix(3, 3, m), e, e2)
    a, b, c, d, rho2, rho22, n1, m1, n2, m2 = fo.closed_form_6_13(m, e, e2)
    assert sp.expand(rho2 - en[0]) == 0 and sp.expand(rho22 - en2[0]) == 0 and en[1] == 0 and en2[1] == 0
    assert all(sp.cancel(x - rho2 * rho22 * y) == 0 for x, y in zip((a, b, c, d), abcd))
    assert sp.cancel(k1 - n1 / m1) == 0 and sp.cancel(k2 - n2 / m2) == 0
    # the test has teeth: a sign slip in b is not an identity
    assert sp.cancel(k1 - (-a * c * rho2) / (a * c * e[2] ** 2 - b * d)) != 0


def test_decomposition_6_10_holds_for_every_rank_two_F0_with_independent_first_rows():
    """F_0 with rows r_0, r_1, alpha r_0 + beta r_1 (symbols), e = r_0 x r_1, e' = (alpha, beta, -1): the
    decomposition (6.10) with the closed form's a, b, c, d reproduces rho^2 rho'^2 F_n entry by entry — the re-check
    focal_lengths_stepwise makes and focal_lengths omits."""
    al, be = sp.symbols("alpha beta")
    r = sp.symbols("r0:6")
    G = sp.Matrix([list(r[:3]), list(r[3:]), [al * r[i] + be * r[3 + i] for i in range(3)]])
    e = tuple(sp.Matrix(r[:3]).cross(sp.Matrix(r[3:])))
    e2 = (al, be, -1)
    assert (G * sp.Matrix(e)).expand() == sp.zeros(3, 1) and (sp.Matrix([e2]) * G).expand() == sp.zeros(1, 3)
    Fn, en, en2, _, _, _ = _printed_steps(G, e, e2)
    a, b, c, d, rho2, rho22, *_ = fo.closed_form_6_13(tuple(G), e, e2)
    P = sp.diag(en2[2], 1, -en2[0]) * sp.Matrix([[a, b, a], [c, d, c], [a, b, a]]) * sp.diag(en[2], 1, -en[0])
    assert all(sp.cancel(x) == 0 for x in Fn * (rho2 * rho22) - P)
    P_wrong = sp.diag(en2[2], 1, -en2[0]) * sp.Matrix([[a, b, a], [c, d, c], [a, -b, a]]) * sp.diag(en[2], 1, -en[0])
    assert any(sp.cancel(x) != 0 for x in Fn * (rho2 * rho22) - P_wrong)


def _pinhole_F(src, f1, f2, p1, p2, c=None):
    R = scenes.random_cayley(src)
    c = c if c is not None else Vector([src.integer(-9, 9) for _ in range(2)] + [src.integer(1, 9)])
    A = scenes.euclidean_camera(scenes.calibration_matrix(f1, f1, 0, *p1), identity(3), [0, 0, 0])
    B = scenes.euclidean_camera(scenes.calibration_matrix(f2, f2, 0, *p2), R, c)
    return fundamental_matrix(A, B)


def _same(F, p1=None, p2=None):
    """focal_lengths and focal_lengths_stepwise agree in every field (and in the types of the raw values)."""
    r, s = fo.focal_lengths(F, p1, p2), fo.focal_lengths_stepwise(F, p1, p2)
    assert r == s
    assert [type(x) for x in r.raw or ()] == [type(x) for x in s.raw or ()]
    return r


def test_random_pinhole_pairs_give_the_true_focal_lengths_as_the_steps_do():
    src = RandomSource(rng=random.Random(28))
    for k in range(60):
        f1, f2 = fmpq(src.integer(1, 900), src.integer(1, 3)), fmpq(src.integer(1, 900))
        if k % 3 == 0:
            p1, p2 = (fmpq(src.integer(-50, 50), 7), fmpq(1, 2)), (src.integer(-50, 50), fmpq(-5, 3))
        else:
            p1, p2 = (src.integer(-50, 50), src.integer(-50, 50)), (src.integer(-50, 50), src.integer(-50, 50))
        F = _pinhole_F(src, f1, f2, p1, p2) * fmpq(src.integer(-9, 9) or 1, src.integer(1, 9))
        r = _same(F, p1, p2)
        if r.degenerate is None:
            assert (r.f1_squared, r.f2_squared) == (f1 * f1, f2 * f2)
        else:   # a random pair may be critical: then both say so
            assert _case(r) in ("meet", "b = c = 0", "epipole 1", "epipole 2"), r.degenerate


def test_input_forms_nested_lists_vectors_and_homogeneous_principal_points():
    src = RandomSource(rng=random.Random(5))
    p1, p2 = (fmpq(3, 2), fmpq(-1, 3)), (7, fmpq(5, 4))
    F = _pinhole_F(src, 300, 420, p1, p2)
    rows = [[F[i, j] for j in range(3)] for i in range(3)]
    for q1, q2 in ((p1, p2), (Vector([3, fmpq(-2, 3), 2]), [14, fmpq(5, 2), 2]), ([fmpq(3, 2), fmpq(-1, 3)], p2)):
        r = _same(rows, q1, q2)
        assert (r.f1_squared, r.f2_squared) == (90000, 176400)
    for bad in (identity(3), Matrix([[1, 2, 3], [2, 4, 6], [3, 6, 9]]), [[0] * 3] * 3):
        messages = []
        for fn in (fo.focal_lengths, fo.focal_lengths_stepwise):
            with pytest.raises(InputError) as exc:
                fn(bad)
            messages.append(str(exc.value))
        assert messages[0] == messages[1] and "rank 2" in messages[0]
    with pytest.raises(InputError, match="principal point"):
        fo.focal_lengths(F, [1, 2, 0])


def test_near_critical_pairs_keep_the_answer_and_the_meeting_rays_are_detected():
    """Camera 2's principal ray passes eps from a point of camera 1's: f1^2 = 160000 exactly for every eps > 0,
    'principal rays meet' at eps = 0, the same from both functions."""
    src = RandomSource(rng=random.Random(3))
    R = scenes.random_cayley(src)
    for eps in [fmpq(1, 10 ** k) for k in (1, 4, 8, 12, 20)] + [0]:
        c = Vector([0, 0, 5]) - R.row(2) * 3 + Vector([eps, 0, 0])
        A = scenes.euclidean_camera(scenes.calibration_matrix(400, 400, 0, 2, -3), identity(3), [0, 0, 0])
        B = scenes.euclidean_camera(scenes.calibration_matrix(500, 500), R, c)
        r = _same(fundamental_matrix(A, B), (2, -3), None)
        if eps:
            assert r.degenerate is None and (r.f1_squared, r.f2_squared) == (160000, 250000)
        else:
            assert r.f1_squared is None and "principal rays meet" in r.degenerate


def test_a_camera_on_the_other_principal_ray_is_detected_in_either_image():
    src = RandomSource(rng=random.Random(9))
    R = scenes.random_cayley(src)
    A = scenes.euclidean_camera(scenes.calibration_matrix(400, 400, 0, 1, 1), identity(3), [0, 0, 0])
    B = scenes.euclidean_camera(scenes.calibration_matrix(500, 500, 0, -2, 0), R, [0, 0, 7])  # on A's principal ray
    r = _same(fundamental_matrix(A, B), (1, 1), (-2, 0))
    assert "the epipole in the first image is at its principal point" in r.degenerate and r.abcd is None
    C = scenes.euclidean_camera(scenes.calibration_matrix(500, 500, 0, -2, 0), R, R.T @ Vector([0, 0, -4]))
    r = _same(fundamental_matrix(C, A), (-2, 0), (1, 1))   # A on C's principal ray, C first
    assert "the epipole in the first image" in r.degenerate
    r = _same(fundamental_matrix(A, C), (1, 1), (-2, 0))
    assert "the epipole in the second image" in r.degenerate


# "k^2 (6.13) is 0/0" alone (a c = b d = 0 with neither a = d = 0 nor b = c = 0) needs c = d = 0 or a = b = 0,
# and then (6.10) has two zero or proportional rows: rank 1, refused before.  The branch is kept but unreachable.
CASES = {"ok": None, "epipole 1": "epipole in the first", "epipole 2": "epipole in the second",
         "meet": "principal rays meet", "b = c = 0": "b = c = 0", "0/0": "is 0/0", "infinite": "is infinite",
         "<= 0": "<= 0: no solution"}


def _case(r) -> str:
    if r.degenerate is None:
        return "ok"
    return next(k for k, v in CASES.items() if v and v in r.degenerate)


def test_small_integer_rank_two_F_reach_every_failure_case_and_agree():
    """Rank-2 F with entries of a few units (rows or columns dependent, shuffled), principal points at the origin,
    integer or rational: every reachable case of §6:5.4 (CASES) is reached, with a = 0 but d != 0 (the note), and
    rank < 2 rejected."""
    rng = random.Random(28)
    seen, notes, rank_errors = Counter(), 0, 0
    for _ in range(2500):
        k = rng.choice((1, 2, 3))
        rows = [[rng.randint(-k, k) for _ in range(3)] for _ in range(2)]
        al, be = rng.randint(-2, 2), rng.randint(-2, 2)
        rows.append([al * x + be * y for x, y in zip(*rows)])
        rng.shuffle(rows)
        if rng.random() < 0.5:
            rows = [list(col) for col in zip(*rows)]
        pts = rng.choice([(None, None), ((rng.randint(-2, 2), rng.randint(-2, 2)), (rng.randint(-2, 2), 1)),
                          ((fmpq(1, 2), fmpq(-1, 3)), (fmpq(2, 3), 1))])
        try:
            r = _same(Matrix(rows), *pts)
        except InputError:
            rank_errors += 1
            with pytest.raises(InputError):
                fo.focal_lengths_stepwise(Matrix(rows), *pts)
            continue
        seen[_case(r)] += 1
        notes += bool(r.notes)
    assert set(seen) == set(CASES) - {"0/0"}, seen
    assert notes > 0 and rank_errors > 0


def test_the_comparison_catches_a_wrong_closed_form(monkeypatch):
    """A closed form with a sign slip in d (or with k_n^2 not scaled by rho^2) no longer agrees with the steps."""
    src = RandomSource(rng=random.Random(1))
    F = _pinhole_F(src, 400, 550, (10, -5), (3, 8), c=Vector([3, fmpq(1, 2), 1]))
    real = fo.closed_form_6_13

    def sign_slip(m, e, e2):
        a, b, c, d, rho2, rho22, *_ = real(m, e, e2)
        return a, b, c, -d, rho2, rho22, -a * c * rho2, a * c * e[2] ** 2 - b * d, -a * b * rho22, \
            a * b * e2[2] ** 2 - c * d

    monkeypatch.setattr(fo, "closed_form_6_13", sign_slip)
    assert fo.focal_lengths(F, (10, -5), (3, 8)) != fo.focal_lengths_stepwise(F, (10, -5), (3, 8))
    monkeypatch.setattr(fo, "closed_form_6_13", real)
    monkeypatch.setattr(fo, "_quotients", lambda n, m, rho2: (fmpq(n, m), fmpq(n, m)))
    assert fo.focal_lengths(F, (10, -5), (3, 8)) != fo.focal_lengths_stepwise(F, (10, -5), (3, 8))
