"""Invariants from two views: the exact reconstruction from F (and its refusals), Lemma 3.1, Gros-Quan's plane
transfers, Carlsson's formulas, and the float mirror against the exact answers."""

from __future__ import annotations

import numpy as np
import pytest

from exactchiral.claims.hartley_mundy import _part3_instances as gi
from exactchiral.errors import InputError
from exactchiral.generate import RandomSource
from exactchiral.geometry import Camera
from exactchiral.invariants import double_algebra as da
from exactchiral.invariants import floating as fl_float
from exactchiral.invariants import four_lines as fl
from exactchiral.invariants import gros_quan as gq
from exactchiral.invariants import six_points as sp
from exactchiral.invariants.degenerate import DegenerateConfiguration
from exactchiral.invariants.two_views import (EpipolarViolation, check_correspondences, line_from_two_views,
                                              reconstruct, triangulate)
from exactchiral.numbers import Matrix, Vector, projectively_equal
from exactchiral.tensors import fundamental_matrix

P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
P2 = Camera([[2, 1, 0, 3], [0, 1, 1, -1], [1, 0, 2, 4]])
F = fundamental_matrix(P, P2)
X = [Vector(v) for v in ([1, 2, 3, 1], [2, -1, 1, 1], [0, 1, 4, 1], [3, 3, 1, 1], [-1, 2, 2, 1], [2, 2, 5, 1])]
US = [P.matrix @ x for x in X]
VS = [P2.matrix @ x for x in X]


def test_reconstruction_from_F_gives_the_scenes_invariants():
    rec = reconstruct(F * 7, [u * 3 for u in US], VS)
    assert sp.frame_coordinates(rec.points) == sp.frame_coordinates(X)
    assert sp.pencil_cross_ratios(rec.points) == sp.pencil_cross_ratios(X)
    assert projectively_equal(Vector(fundamental_matrix(Camera(rec.P), Camera(rec.P2)).entries()), Vector(F.entries()))


def test_epipolar_violation_is_an_input_error_naming_the_correspondence():
    vs = list(VS)
    vs[4] = vs[4] + Vector([0, 0, 1])
    with pytest.raises(EpipolarViolation, match=r"image_points\[4\]: u2\^T F u1 = .* != 0"):
        check_correspondences(F, US, vs)
    with pytest.raises(InputError, match="rank 2"):
        check_correspondences(Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), US, VS)


def test_a_point_on_the_baseline_is_reported_not_guessed():
    rP, rP2 = P.matrix, P2.matrix
    e1 = rP @ P2.cramer_center
    e2 = rP2 @ P.cramer_center
    with pytest.raises(DegenerateConfiguration, match="baseline"):
        triangulate(rP, rP2, e1, e2)


def test_lemma_3_1_and_lines_from_two_views():
    a, b = Vector([1, 0, 2, 1]), Vector([0, 3, 1, 1])
    l, lp = (P.matrix @ a).cross(P.matrix @ b), (P2.matrix @ a).cross(P2.matrix @ b)
    pa, pb = line_from_two_views(P.matrix, l, P2.matrix, lp)
    assert pa.dot(P.cramer_center) == 0 and pa.dot(a) == 0 and pb.dot(b) == 0
    pts = fl.dual_line((pa, pb))
    assert Matrix.from_rows([a, b, pts[0], pts[1]]).rank() == 2
    # a line in an epipolar plane (the plane of both centres and a) is not determined by two views
    c1, c2 = P.cramer_center, P2.cramer_center
    e, f = c1 + a, c2 * 2 - a
    l2, lp2 = (P.matrix @ e).cross(P.matrix @ f), (P2.matrix @ e).cross(P2.matrix @ f)
    with pytest.raises(DegenerateConfiguration, match="epipolar plane"):
        line_from_two_views(P.matrix, l2, P2.matrix, lp2)


def _epipoles():
    return P.matrix @ P2.cramer_center, P2.matrix @ P.cramer_center


def test_coplanarity_test_both_ways():
    p, pp = _epipoles()
    assert not gq.coplanarity_test(US[:4], VS[:4], p, pp).coplanar
    x4 = X[0] * 2 - X[1] + X[2] * 3
    us = US[:3] + [P.matrix @ x4]
    vs = VS[:3] + [P2.matrix @ x4]
    assert gq.coplanarity_test(us, vs, p, pp).coplanar


def test_plane_transfer_refuses_collinear_data():
    p, pp = _epipoles()
    with pytest.raises(DegenerateConfiguration, match="collinear"):
        gq.plane_transfer([US[0], US[1], US[0] * 2 + US[1]], VS[:3], p, pp)


def test_four_points_one_line_equals_3d():
    p, pp = _epipoles()
    L = (Vector([1, 1, 0, 2]), Vector([0, 1, 3, 1]))
    A = (P.matrix @ L[0]).cross(P.matrix @ L[1])
    Ap = (P2.matrix @ L[0]).cross(P2.matrix @ L[1])
    assert gq.four_points_one_line(US, VS, p, pp, A, Ap)[1] == gq.line_plane_cross_ratio_3d(X[:4], L)[1]
    assert gq.six_points_via_line(US, VS, p, pp)[1] == gq.six_point_line_3d(X)


def test_carlsson_formulas():
    assert da.six_point_ratio_316(F, US, VS) == da.six_point_ratio_315(X)
    assert da.printed_I1_315(X) is None
    y = sp.frame_coordinates(X)
    assert da.six_point_ratio_315(X) == y[1] / y[2]
    L = [(Vector([1, 0, 0, 1]), Vector([0, 1, 2, 1])), (Vector([0, 1, 0, 2]), Vector([1, 0, 3, 1])),
         (Vector([0, 0, 1, 3]), Vector([2, 1, 0, 1])), (Vector([1, 1, 1, 1]), Vector([0, 3, 1, 2]))]
    l1 = [(P.matrix @ a).cross(P.matrix @ b) for a, b in L]
    l2 = [(P2.matrix @ a).cross(P2.matrix @ b) for a, b in L]
    assert projectively_equal(da.image_invariant_vector(F, l1, l2), fl.invariant_vector(L))
    for i in range(4):
        for j in range(i + 1, 4):
            assert da.plane_pair_bracket(P.matrix, P2.matrix, l1[i], l1[j], l2[i], l2[j]) == \
                -da.carlsson_bracket(F, l1[i], l1[j], l2[i], l2[j])


def test_float_mirror_agrees_with_exact():
    y = sp.frame_coordinates(X).to_numpy()
    assert np.allclose(fl_float.frame_coordinates([x.to_numpy() for x in X]), y)
    crs = sp.pencil_cross_ratios(X)
    fcrs = fl_float.pencil_cross_ratios([x.to_numpy() for x in X])
    assert all(abs(fcrs[k] - float(v)) < 1e-9 * max(1, abs(float(v))) for k, v in crs.items())
    _, _, Xf = fl_float.reconstruct(F.to_numpy(), [u.to_numpy() for u in US], [v.to_numpy() for v in VS])
    assert np.allclose(fl_float.frame_coordinates(Xf), y)
    assert fl_float.distance_317([1, 2, 3], [-2, -4, -6]) < 1e-7
    assert 0 <= fl_float.distance_317([1, 0, 0], [0, 1, 0]) == 1.0


def test_random_two_view_scenes():
    for k in range(3):
        src = RandomSource(f"views-{k}")
        A, B = gi.two_cameras(src)
        pts = gi.points(src, 6)
        Fk = fundamental_matrix(A, B)
        rec = reconstruct(Fk, [A.matrix @ x for x in pts], [B.matrix @ x for x in pts])
        assert sp.frame_coordinates(rec.points) == sp.frame_coordinates(pts)


def test_readme_invariants_block_runs_and_its_stated_values_hold():
    """The README's invariants example, run line by line; each expression's value is the one its comment states
    (checked here against values worked out independently above: frame, Carlsson, brackets)."""
    import ast
    import re
    from pathlib import Path

    from flint import fmpq

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = next(b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "exactchiral.invariants" in b)
    expected = {
        "frame_coordinates(X)": Vector([1, fmpq(35, 31), fmpq(770, 713), fmpq(65, 62)]),
        'pencil_cross_ratios(X)["12|3456"]': fmpq(9, 308),
        "normalised(invariant_vector(L))": Vector([1, fmpq(20, 21), fmpq(-10, 7)]),
        "invariant_quadratic(invariant_vector(L)).coefficients": (-40, 142, -42),
        "transversals(L).kind": "real",
        "degeneracy(L)": None,
    }
    ns, seen = {}, set()
    for node in ast.parse(block).body:
        src = ast.get_source_segment(block, node)
        if isinstance(node, ast.Expr):
            assert eval(compile(ast.Expression(node.value), "<README>", "eval"), ns) == expected[src], src
            seen.add(src)
        else:
            exec(compile(ast.Module([node], []), "<README>", "exec"), ns)
    assert seen == set(expected)
    # the stated transversal cross ratios 71/40 -+ sqrt(3361)/40 are the roots of the stated quadratic
    from exactchiral.invariants.quadratic_field import QuadraticField

    K = QuadraticField(3361)
    for sgn in (1, -1):
        z = K(fmpq(71, 40), fmpq(sgn, 40))
        assert -40 * z * z + 142 * z - 42 == 0


def test_the_synthetic_experiments_sets_are_what_its_docstring_says():
    """§3:4's synthetic scene: the six-point sets are in general position, five line sets are pairwise skew and
    set 4 has exactly three coplanar lines (exact arithmetic on the rational scene); at zero noise the invariants
    from images 1-2 and 2-3 agree (diagonal 0) except for the indeterminate set."""
    from fractions import Fraction

    from exactchiral.invariants import experiment as ex
    from exactchiral.invariants.degenerate import general_position_failure

    V = [Vector([Fraction(x).limit_denominator(10) for x in v] + [1]) for v in ex.VERTICES]
    assert all(general_position_failure([V[k - 1] for k in S]) is None for S in ex.SIX_POINT_SETS)
    for k, S in enumerate(ex.FOUR_LINE_SETS):
        ls = [(V[ex.EDGES[n][0]], V[ex.EDGES[n][1]]) for n in S]
        if k == ex.COPLANAR_LINE_SET:
            assert "one plane" in fl.degeneracy(ls)
        else:
            assert fl.meeting_pairs(ls) == []
    T6, T4 = ex.tables(ex.trial(np.random.default_rng(0), 0.0, 0.0))
    assert np.allclose(np.diag(T6), 0, atol=1e-6)
    assert np.allclose([T4[k, k] for k in range(6) if k != ex.COPLANAR_LINE_SET], 0, atol=1e-6)
