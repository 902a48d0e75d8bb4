"""The algebra under the invariants layer: brackets and the cross-ratio convention, dual numbers, Q(sqrt D),
binary quadratics and isolating intervals, the orbit Jacobian and the counting of (3.1)."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
from flint import fmpq

from exactchiral.invariants import brackets as br
from exactchiral.invariants.counting import (SEED_TABLE, invariant_count, lower_bound, minimal_configurations,
                                             orbit_jacobian, orbit_jacobian_dual)
from exactchiral.invariants.dual import Dual, jacobian
from exactchiral.invariants.quadratic_field import (QuadraticField, binary_quadratic_roots, isolating_intervals,
                                                    rational_sqrt)
from exactchiral.numbers import Matrix, Vector

R = random.Random(20240601)


def rv(n=4, h=7):
    while True:
        v = Vector([R.randint(-h, h) for _ in range(n)])
        if not v.is_zero():
            return v


def test_det4_and_det3_agree_with_flint():
    for _ in range(100):
        rows = [[fmpq(R.randint(-9, 9), R.randint(1, 4)) for _ in range(4)] for _ in range(4)]
        assert br.det4(*rows) == Matrix(rows).det()
        assert br.det3(*[r[:3] for r in rows[:3]]) == Matrix([r[:3] for r in rows[:3]]).det()


def test_plane_through_is_the_determinant_covector():
    """(3.8): p . y = det[a; b; x; y] for every y, and p . x = 0 (3.9)."""
    for _ in range(30):
        a, b, x, y = rv(), rv(), rv(), rv()
        p = br.plane_through(a, b, x)
        assert br.dot(p, y) == br.det4(a, b, x, y)
        assert br.dot(p, x) == 0 == br.dot(p, a)


def test_cross_ratio_convention():
    """cr(0, alpha; 1, inf) = alpha on the affine parameter, and the Plücker-type identity cr(1,4;3,2) = 1 - cr."""
    pts = lambda al: [Vector([0, 1]), Vector([al, 1]), Vector([1, 1]), Vector([1, 0])]  # noqa: E731
    for al in (fmpq(2), fmpq(-3, 7), fmpq(5, 2)):
        p = pts(al)
        assert br.collinear_cross_ratio(*p) == al
        assert br.collinear_cross_ratio(p[0], p[3], p[2], p[1]) == 1 - al
    # on a line of P^3, the value does not depend on the points' scales or the coordinate pair
    a, b = rv(), rv()
    q = [a * s + b * t for s, t in ((0, 1), (3, 1), (1, 1), (1, 0))]
    q2 = [v * k for v, k in zip(q, (2, -1, 5, fmpq(1, 3)))]
    assert br.collinear_cross_ratio(*q) == br.collinear_cross_ratio(*q2) == 3


def test_cross_ratio_undefined_is_none_and_coincident_points_raise():
    a = Vector([1, 0, 0, 0])
    b = Vector([0, 1, 0, 0])
    assert br.collinear_cross_ratio(a, b, a, b) is None  # [13] = 0
    with pytest.raises(ValueError, match="coincide"):
        br.collinear_cross_ratio(a, a, a * 2, a)


def test_dual_numbers_differentiate_rational_functions():
    f = lambda v: [v[0] * v[0] * v[1] / (v[1] - v[0]), 3 * v[0] - v[1]]  # noqa: E731
    x = [fmpq(2), fmpq(5)]
    J = jacobian(f, x)
    # d/dx0 (x0^2 x1/(x1 - x0)) = (2 x0 x1 (x1 - x0) + x0^2 x1) / (x1 - x0)^2
    x0, x1 = x
    assert J[0, 0] == (2 * x0 * x1 * (x1 - x0) + x0 * x0 * x1) / (x1 - x0) ** 2
    assert J[0, 1] == (x0 * x0 * (x1 - x0) - x0 * x0 * x1) / (x1 - x0) ** 2
    assert (J[1, 0], J[1, 1]) == (3, -1)
    with pytest.raises(ZeroDivisionError):
        Dual(fmpq(1), fmpq(1)) / Dual(fmpq(0), fmpq(1))


def test_quadratic_field_arithmetic():
    K = QuadraticField(fmpq(-3, 2))
    s = K.sqrt
    assert s * s == K(fmpq(-3, 2))
    z = K(2, 5)
    w = K(fmpq(-1, 3), 1)
    assert (z * w) / w == z and (z / w) * w == z
    assert (z * z.conjugate()).is_rational() and (z * z.conjugate()).a == z.norm()
    with pytest.raises(ValueError):
        QuadraticField(fmpq(9, 4))  # a square
    with pytest.raises(ZeroDivisionError):
        z / K(0)
    assert rational_sqrt(fmpq(49, 16)) == fmpq(7, 4) and rational_sqrt(fmpq(2)) is None and rational_sqrt(-1) is None


def _evaluate(A, B, C, root):
    s, t = root
    return A * s * s + B * s * t + C * t * t


@pytest.mark.parametrize("coeffs,kind", [((1, -5, 6), "rational"), ((0, 3, -6), "rational"), ((0, 0, 4), "double"),
                                         ((2, 1, -4), "real"), ((1, 1, 1), "complex"), ((4, 4, 1), "double"),
                                         ((0, 0, 0), "zero")])
def test_binary_quadratic_roots_are_roots(coeffs, kind):
    Q = binary_quadratic_roots(*coeffs)
    assert Q.kind == kind
    for root in Q.roots:
        assert _evaluate(*(fmpq(c) for c in coeffs), root) == 0
        assert not all(c == 0 for c in root)
    if kind in ("real", "complex"):
        assert Q.roots[1][0] == Q.roots[0][0].conjugate()


def test_a_zero_leading_coefficient_keeps_the_root_at_infinity():
    """The homogeneous parameter: 0 s^2 + 3 s t - 6 t^2 has the root (1 : 0), which the affine form loses."""
    Q = binary_quadratic_roots(0, 3, -6)
    assert (fmpq(1), fmpq(0)) in Q.roots


def test_isolating_intervals_contain_one_root_each():
    for a, b, c in ((1, 0, -2), (3, -7, 1), (fmpq(20, 21), fmpq(-71, 21), 1), (-2, 5, 4)):
        ivs = isolating_intervals(a, b, c, bits=20)
        assert len(ivs) == 2 and ivs[0][1] < ivs[1][0]
        f = lambda z: fmpq(a) * z * z + fmpq(b) * z + fmpq(c)  # noqa: E731
        for lo, hi in ivs:
            assert lo < hi and f(lo) * f(hi) < 0  # a sign change: exactly one root inside (two roots in all)
            assert hi - lo < fmpq(1, 2 ** 15)
    assert isolating_intervals(1, 1, 1) == []
    assert isolating_intervals(1, -3, 2) == [(1, 1), (2, 2)]


def test_counting_table_and_minimal_configurations():
    assert minimal_configurations() == list(SEED_TABLE)
    assert [lower_bound(p, l) for p, l in SEED_TABLE] == [3, 1, 2, 3, 1]
    assert lower_bound(5, 0, n=2) == 2


def test_orbit_jacobian_closed_form_equals_dual_numbers():
    for p, l in ((6, 0), (2, 3), (0, 4), (5, 2)):
        pts = [rv() for _ in range(p)]
        lns = [(rv(), rv()) for _ in range(l)]
        if any(Matrix.from_rows(list(x)).rank() < 2 for x in lns):
            continue
        assert orbit_jacobian(pts, lns) == orbit_jacobian_dual(pts, lns)


def test_scalars_act_trivially_and_counts_are_the_papers():
    pts = [rv() for _ in range(6)]
    J = orbit_jacobian(pts)
    scal = Vector([1 if r == c else 0 for r in range(4) for c in range(4)])
    assert (J @ scal).is_zero()
    assert invariant_count(pts) == 3
    lines = [(rv(), rv()) for _ in range(4)]
    assert invariant_count((), lines) == 2


def test_a_degenerate_configuration_has_a_smaller_orbit():
    """Six coplanar points: the collineations fixing their plane pointwise fix them, the orbit rank drops below 15;
    four coplanar points among six do not lower it (the stabilizer stays finite)."""
    base = [rv() for _ in range(3)]
    plane = [base[0] * R.randint(1, 3) + base[1] * R.randint(-3, 3) + base[2] * R.randint(-3, 3) for _ in range(6)]
    assert orbit_jacobian(plane).rank() < 15
    pts = base + [base[0] + base[1] * 2 - base[2]] + [rv(), rv()]
    assert invariant_count(pts) == 3


def test_fraction_inputs_are_accepted():
    assert br.cross_ratio(Fraction(1, 2), Fraction(3), Fraction(1), Fraction(3, 2)) == Fraction(1)
