"""Shared for the seed 002 §2:4.3 proofs: generic scalars over Z, vector helpers, and the foot of the perpendicular
from a point to a line (as in exactchiral.estimation.triangulation.foot_polynomials, written out again here)."""

from flint import fmpz_mpoly_ctx


def scalars(*names):
    """The generators named ``names`` of one polynomial ring over Z (degrevlex)."""
    ctx = fmpz_mpoly_ctx.get(tuple(names), "degrevlex")
    return ctx, dict(zip(names, ctx.gens()))


def dot(u, v):
    return sum((u[k] * v[k] for k in range(1, len(u))), u[0] * v[0])


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def det3(a, b, c):
    return dot(a, cross(b, c))


def matvec(M, v):
    return [dot(row, v) for row in M]


def foot(l, x, y):
    """Homogeneous foot (X, Y, W) of the perpendicular from (x, y) to the line l = (l1, l2, l3)."""
    l1, l2, l3 = l
    return [l2 * l2 * x - l1 * l2 * y - l1 * l3, l1 * l1 * y - l1 * l2 * x - l2 * l3, l1 * l1 + l2 * l2]


def special_form(a, b, c, d, f, fp):
    """The F of §2:4.3 with epipoles (1, 0, f), (1, 0, f')."""
    return [[f * fp * d, -fp * c, -fp * d], [-f * b, a, b], [-f * d, c, d]]


def terms(*polys):
    return sum(len(p) for p in polys)
