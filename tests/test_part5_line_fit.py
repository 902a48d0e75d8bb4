"""Seed 002 §5:2.10 exactly (exactchiral.estimation.line_fit) and its float mirror (issue 27)."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from exactchiral.errors import InputError, PointError
from exactchiral.estimation.line_fit import (QuadraticNumber, is_positive_definite, least_squares_line,
                                             scatter_matrix, sum_of_squares)
from exactchiral.floating.three_view import line_from_points
from exactchiral.numbers import Vector


def test_quadratic_number_arithmetic_and_sign():
    d = fmpq(2)
    x = QuadraticNumber(1, 1, d)          # 1 + sqrt 2
    y = QuadraticNumber(3, -2, d)         # 3 - 2 sqrt 2 = (sqrt 2 - 1)^2 > 0, tiny
    assert (x * x - QuadraticNumber(3, 2, d)).is_zero()
    assert y.sign() == 1 and (-y).sign() == -1
    assert (x / x - 1).is_zero() and (1 / x - QuadraticNumber(-1, 1, d)).is_zero()
    # signs at the boundary: a = b sqrt d exactly (d a square), and the cases a, b of opposite signs
    assert QuadraticNumber(3, -1, 9).sign() == 0
    assert QuadraticNumber(-3, 2, 2).sign() == -1 and QuadraticNumber(-2, 2, 2).sign() == 1
    # 140/99 < sqrt 2 < 99/70 (convergents of sqrt 2)
    assert QuadraticNumber(fmpq(-140, 99), 1, 2).sign() == 1 and QuadraticNumber(fmpq(-99, 70), 1, 2).sign() == -1
    with pytest.raises(ZeroDivisionError):
        x / QuadraticNumber(0, 0, d)
    # d a rational square: Q(sqrt d) = Q, and division must not use the (then zero) "conjugate"
    q = QuadraticNumber(1, 1, fmpq(9, 4))      # 1 + 3/2
    assert q.b == 0 and (1 / q - fmpq(2, 5)).is_zero() and (QuadraticNumber(3, -2, fmpq(9, 4)) / q).is_zero()
    with pytest.raises(ValueError):
        QuadraticNumber(1, 1, -1)
    with pytest.raises(ValueError):
        QuadraticNumber(0, 1, 2) + QuadraticNumber(0, 1, 3)


def _pts(*xy):
    return [Vector([fmpq(a), fmpq(b), 1]) for a, b in xy]


def test_best_line_and_two_weighted_points():
    pts = _pts((0, 0), (1, 2), (2, 1), (3, 4), (5, 4))
    fit = least_squares_line(pts)
    tr, e2, det = fit.invariants
    assert tr.sign() > 0 and e2.sign() > 0 and det.is_zero()
    (d1, l1), (d2, l2) = fit.weighted_points
    assert d1.sign() > 0 and d2.sign() > 0
    for l in (Vector([1, 0, -2]), Vector([2, -3, 1]), Vector([1, 1, 1])):
        lhs = sum((u.dot(l) ** 2 for u in pts), fmpq(0))
        a, b = (sum((w[k] * l[k] for k in range(3)), QuadraticNumber(0, 0, fit.discriminant)) for w in (l1, l2))
        assert (fit.xi0 * (l[0] ** 2 + l[1] ** 2) + d1 * a * a + d2 * b * b - lhs).is_zero()
        assert (QuadraticNumber(sum_of_squares(pts, l), 0, fit.discriminant) - fit.xi0).sign() > 0
    fl = line_from_points(np.array([[float(x) for x in u] for u in pts]))
    assert abs(fl["xi0"] - float(fit.xi0)) < 1e-9
    lam = np.array([float(x) for x in fit.line])
    assert abs(abs(fl["line"] @ lam) / np.linalg.norm(lam) - 1) < 1e-9 or np.allclose(
        np.cross(fl["line"], lam), 0, atol=1e-9 * np.linalg.norm(lam))


def test_collinear_points_give_xi0_zero_and_a_singular_E():
    pts = _pts((0, 0), (1, 1), (2, 2), (5, 5))
    E = scatter_matrix(pts)
    assert E.det() == 0 and not is_positive_definite(E)
    fit = least_squares_line(pts)
    assert fit.xi0.is_zero()
    line = pts[0].cross(pts[1])
    for _, w in fit.weighted_points:
        assert sum((w[k] * line[k] for k in range(3)), QuadraticNumber(0, 0, fit.discriminant)).is_zero()
    assert is_positive_definite(scatter_matrix(_pts((0, 0), (1, 0), (0, 1))))


def test_bad_inputs():
    with pytest.raises(InputError):          # isotropic: every line through the centre fits equally well
        least_squares_line(_pts((1, 1), (-1, 1), (1, -1), (-1, -1)))
    with pytest.raises(PointError):
        scatter_matrix([Vector([1, 2, 0])])
    with pytest.raises(InputError):
        scatter_matrix([])
    with pytest.raises(InputError):
        sum_of_squares(_pts((0, 0)), Vector([0, 0, 1]))
    with pytest.raises(InputError):
        scatter_matrix([Vector([1, 2, 3, 4])])
