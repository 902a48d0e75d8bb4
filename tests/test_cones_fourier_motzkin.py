"""Fourier-Motzkin projection: exactness of the projected set, row-count logs, Klee-Minty."""

import random
from fractions import Fraction

import pytest

from exactchiral.cones import feasible
from exactchiral.cones import fourier_motzkin as fm
from exactchiral.errors import ShapeError


def in_projection_by_lp(sy, keep, point):
    """Is ``point`` (values of the kept variables) in the projection?  Asked to the simplex, with the kept
    variables fixed by equations."""
    n = sy["n"]
    fix = [[1 if j == k else 0 for j in range(n)] for k in keep]
    q = dict(sy)
    q["equal"] = sy.get("equal", []) + fix
    q["equal_rhs"] = sy.get("equal_rhs", [0] * len(sy.get("equal", []))) + list(point)
    for k in ("strict", "nonstrict"):
        q.setdefault(k + "_rhs", [0] * len(q.get(k, [])))
    return feasible(**q).feasible


def holds(projection, point):
    return not projection.system.violated([Fraction(v) for v in point])


@pytest.mark.parametrize("seed", range(12))
def test_projection_is_exact(seed):
    rng = random.Random(seed)
    n = 3
    sy = dict(n=n, strict=[[rng.randint(-2, 2) for _ in range(n)] for _ in range(rng.randint(0, 3))],
              nonstrict=[[rng.randint(-2, 2) for _ in range(n)] for _ in range(rng.randint(1, 4))])
    sy["strict_rhs"] = [rng.randint(-2, 2) for _ in sy["strict"]]
    sy["nonstrict_rhs"] = [rng.randint(-2, 2) for _ in sy["nonstrict"]]
    keep = [2, 0]
    for lp in (False, True):
        P = fm.project(keep=keep, lp_redundancy=lp, **sy)
        for _ in range(25):
            pt = [Fraction(rng.randint(-6, 6), rng.choice([1, 2])) for _ in keep]
            assert holds(P, pt) == in_projection_by_lp(sy, keep, pt)


def test_projection_with_equations_keeps_them():
    P = fm.project(equal=[[1, -1, 0]], equal_rhs=[0], nonstrict=[[0, 1, 1]], keep=[0, 2])
    # x0 = x1, x1 + x2 >= 0  ->  x0 + x2 >= 0
    assert holds(P, [1, -1]) and not holds(P, [1, -2])


def klee_minty_rows(d):
    A = [[2 ** (i - j + 1) for j in range(i)] + [1] + [0] * (d - i - 1) for i in range(d)]
    rows = [[-a for a in r] for r in A] + [[1 if j == i else 0 for j in range(d)] for i in range(d)]
    return rows, [-(5 ** (i + 1)) for i in range(d)] + [0] * d


@pytest.mark.parametrize("d", range(3, 9))
def test_klee_minty_projected_to_one_variable(d):
    rows, rhs = klee_minty_rows(d)
    P = fm.project(nonstrict=rows, nonstrict_rhs=rhs, keep=[0])
    assert max(step["rows"] for step in P.log) <= 2 * d
    # the projection onto x_1 is [0, 5]
    assert holds(P, [0]) and holds(P, [5]) and not holds(P, [Fraction(51, 10)]) and not holds(P, [-1])


def test_empty_projection_carries_a_certificate():
    P = fm.project(nonstrict=[[1, 1], [-1, -1]], nonstrict_rhs=[1, 0], keep=[0])
    assert P.empty and P.certificate is not None
    from exactchiral.cones.certificates import check_feasibility

    q = dict(nonstrict=[[1, 1], [-1, -1]], nonstrict_rhs=[1, 0])
    assert check_feasibility(q, type(feasible(**q))(False, certificate=P.certificate))


def test_bad_keep():
    with pytest.raises(ShapeError):
        fm.project(nonstrict=[[1, 1]], keep=[5])
    with pytest.raises(ShapeError):
        fm.project(nonstrict=[[1, 1]], keep=[0, 0])
