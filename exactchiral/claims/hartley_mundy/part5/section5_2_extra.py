"""Seed 002 (Hartley & Mundy) Part V §5:2.4-5:2.5, the rest: Shashua's trilinearities (5.10) and their chosen four
(5.11), "7 point correspondences ... 28 equations ... enough", and the mixed line/point count of §5:2.5
(``2 #lines + 4 #points >= 26``; §5:2.8 writes it ``#lines + 2 #points >= 13``).

All counts are exact ranks over Q of the equations as linear forms in the 27 entries of T (the tensor of
:mod:`exactchiral.tensors.trifocal`, which for M = [I | 0] is (5.4)).

Notes on the text.  (5.10) says "Since we get the same relation by interchanging i and l, or l and m": the
interchange of i and l does not give the same relation (E120; i and j was meant).  "only two of the three choices of
pair (i, j) given independent equations" reads "give".  §5:2.8 step 3 asks for "a pair of equations of the form
(5.5)" per line: the equations are (5.6) (one per end point; (5.5) is the transfer formula).  §5:2.4 says the
experiments "use all 9 equations" per point while §5:2.8 step 3 prescribes the four (5.11); both are built here
(:func:`exactchiral.tensors.trifocal_extra.point_rows`).
"""

from __future__ import annotations

from ....errors import PointError
from ....numbers import Matrix, Vector
from ....tensors import trifocal_tensor
from ....tensors.constraints import trilinear_510
from ....tensors.instances import draw_int, generic_cameras, images, line_images, world_point
from ....tensors.trifocal_extra import design_lines_points, shashua_510_row, shashua_510_rows, shashua_511_rows
from ..._shapes import Parts, checks_under, iff
from ...base import Erratum, Outcome, checks
from ._common import _src, generic_rig

_PAIRS = ((0, 1), (0, 2), (1, 2))
#: the kinds of world point a correspondence generator reaches
POINT_KINDS = ("generic", "at-infinity", "zero-coordinate", "through-origin")


def _special_point(src, cams, kind: str) -> Vector:
    """A world point of the given kind, no centre: generic; at infinity (X_4 = 0); on a plane where one image
    coordinate vanishes (a^i . X = 0 for a drawn view and row); on the ray of a view through the image origin
    (0, 0, 1) (its image has two zero coordinates)."""
    while True:
        if kind == "generic":
            return world_point(src, cams)
        if kind == "at-infinity":
            X = Vector([draw_int(src, -9, 9) for _ in range(3)] + [0])
        else:
            v, row = draw_int(src, 0, len(cams) - 1), draw_int(src, 0, 2)
            P = cams[v].matrix
            if kind == "zero-coordinate":
                basis = Matrix.from_rows([P.row(row)]).nullspace()
            else:
                basis = Matrix.from_rows([P.row(0), P.row(1)]).nullspace()
            X = sum((b * draw_int(src, -5, 5) for b in basis), Vector([0, 0, 0, 0]))
        if not X.is_zero() and all(not (P.matrix @ X).is_zero() for P in cams):
            return X


def gen_point_kinds(src):
    """Three generic cameras and the images of a world point of a drawn kind (:data:`POINT_KINDS`), and a second
    triple of random image points (no correspondence) for the statements about the equations as linear forms."""
    cams = generic_cameras(src, 3)
    kind = POINT_KINDS[draw_int(src, 0, len(POINT_KINDS) - 1)]
    X = _special_point(src, cams, kind)
    other = []
    while len(other) < 3:
        v = Vector([draw_int(src, -9, 9) for _ in range(3)])
        if not v.is_zero():
            other.append(v)
    return {"cameras": cams, "kind": kind, "X": X, "points": images(cams, X), "other": other}


# ---------------------------------------------------------------------------------------------------------------
# (5.10)
# ---------------------------------------------------------------------------------------------------------------

def _same_relation(r: Vector, s: Vector) -> bool:
    """Two equations (rows of coefficients in T) are the same relation: proportional, both nonzero."""
    return not r.is_zero() and not s.is_zero() and Matrix.from_rows([r, s]).rank() == 1


def printed_510_interchange(inst) -> Outcome:
    """Since we get the same relation by interchanging i and l, or l and m, we may assume that i < j and l < m.

    As printed: 'we get the same relation by interchanging i and l, or l and m' - ok iff at the instance's
    triple every equation (5.10) with i != j, l != m is the same relation (proportional, as a linear form in T) as
    the one with i and l interchanged, wherever that one is also admissible (l != j, i != m) and both are nonzero."""
    u, u1, u2 = inst["other"]
    bad = []
    for i in range(3):
        for j in range(3):
            for l in range(3):
                for m in range(3):
                    if i == j or l == m or l == j or i == m:
                        continue
                    r, s = shashua_510_row(u, u1, u2, i, j, l, m), shashua_510_row(u, u1, u2, l, j, i, m)
                    if r.is_zero() or s.is_zero():
                        continue
                    if not _same_relation(r, s):
                        bad.append((i + 1, j + 1, l + 1, m + 1))
    return Outcome(not bad, "interchanging i and l gives the same relation everywhere" if not bad else
                   f"(i, j, l, m) = {bad[0]}: interchanging i and l gives a different relation ({len(bad)} index "
                   "choices)", {"differing_index_choices": bad})


def witness_510():
    from ....generate import RandomSource

    return gen_point_kinds(RandomSource(seed=510))


@checks("hartley-mundy/equation-5.10", _src("§5:2.4", "(5.10)"), "text claim", generate=gen_point_kinds,
        default_instances=20,
        erratum=Erratum(
            corrected="Interchanging i and j, or l and m, negates the relation (the same relation), so we may assume "
                      "i < j and l < m; interchanging i and l gives a different relation.",
            errata_id="E120 seed 002 (5.10): interchanging i and j, not i and l", kind="typo",
            printed_check=printed_510_interchange, witness=witness_510))
def check_510(inst) -> Outcome:
    """u^k (u'^i u''^m T_k^{jl} - u'^j u''^m T_k^{il}) = u^k (u'^i u''^l T_k^{jm} - u'^j u''^l T_k^{im}) for
    corresponding points, one equation for each i != j and l != m; interchanging i and j, or l and m, gives the same
    relation, so i < j and l < m: 9 equations, of which (only two of the three pairs (i, j), and of (l, m), being
    independent) 4 are independent.

    (5.10) at a true correspondence: all 81 index choices (the trilinear residual of
    :func:`exactchiral.tensors.constraints.trilinear_510`) vanish, and each equals the row
    u (x) (u'^i e_j - u'^j e_i) (x) (u''^m e_l - u''^l e_m) applied to T; as linear forms in T (at the
    correspondence and at an arbitrary triple) interchanging i <-> j or l <-> m negates the equation, i = j or
    l = m gives 0; the 9 equations i < j, l < m have rank 4, each fixed (l, m) (resp. (i, j)) leaves three
    equations of rank 2 (unless the fixed pair's line u''^m e_l - u''^l e_m, resp. u'^i e_j - u'^j e_i, is 0, as when
    the point has two zero coordinates: then its three equations vanish identically), and T satisfies them."""
    cams, us = inst["cameras"], inst["points"]
    T = trifocal_tensor(*cams)
    t = T.flat()
    R = trilinear_510(T, *us)
    parts = Parts({"kind": inst["kind"]})
    parts.add("all 81 index choices vanish", R.is_zero())
    idx = [(i, j, l, m) for i in range(3) for j in range(3) for l in range(3) for m in range(3)]
    parts.add("each index choice is the row u (x) (u'^i e_j - u'^j e_i) (x) (u''^m e_l - u''^l e_m) applied to T",
              all(shashua_510_row(*us, *ix).dot(t) == R[ix] for ix in idx))
    for name, tri in (("correspondence", us), ("arbitrary triple", inst["other"])):
        rows = {ix: shashua_510_row(*tri, *ix) for ix in idx}
        parts.add(f"{name}: i <-> j and l <-> m negate the equation",
                  all(rows[(j, i, l, m)] == -rows[(i, j, l, m)] and rows[(i, j, m, l)] == -rows[(i, j, l, m)]
                      for i, j, l, m in idx))
        parts.add(f"{name}: i = j or l = m gives 0",
                  all(rows[(i, j, l, m)].is_zero() for i, j, l, m in idx if i == j or l == m))
        nine = shashua_510_rows(*tri)
        parts.add(f"{name}: the 9 equations have rank 4", nine.rank() == 4)
        blocks = [Matrix.from_rows([nine.row(3 * a + b) for a in range(3)]) for b in range(3)] + \
            [Matrix.from_rows([nine.row(3 * a + b) for b in range(3)]) for a in range(3)]
        parts.add(f"{name}: for each (l, m) the three pairs (i, j) give rank 2, and for each (i, j) the three (l, m) "
                  "(where the fixed pair's line is not 0)", all(B.rank() == 2 for B in blocks if not B.is_zero()))
    parts.add("T satisfies the 9 equations", (shashua_510_rows(*us) @ t).is_zero())
    return parts.outcome(rank_9=shashua_510_rows(*us).rank())


# ---------------------------------------------------------------------------------------------------------------
# (5.11) and "7 point correspondences ... 28 equations"
# ---------------------------------------------------------------------------------------------------------------

def _finite_images(inst) -> bool:
    """The hypothesis of (5.11): the three image points have nonzero third coordinate (they are scaled to 1)."""
    return all(u[2] != 0 for u in inst["points"])


@checks_under("hartley-mundy/equation-5.11", _src("§5:2.4", "(5.11)"), "text claim", generate=gen_point_kinds,
              hypothesis=_finite_images, default_instances=20)
def check_511(inst) -> Outcome:
    """Choosing j = m = 3 and setting u^3 = u'^3 = u''^3 = 1, (5.10) becomes u^k (u'^i u''^l T_k^{33} - u''^l T_k^{i3} -
    u'^i T_k^{3l} + T_k^{il}) = 0; the four choices i, l = 1, 2 give four different (independent) equations in the
    observed image coordinates.

    (5.11) is (5.10) at (i, 3, l, 3) up to sign: as linear forms in T, the four rows of (5.11) are the negatives of
    the (5.10) rows (i, 3, l, 3) of the points scaled to third coordinate 1 (at the correspondence and at an
    arbitrary triple of finite points); they vanish on T at the correspondence, and they have rank 4."""
    cams, us = inst["cameras"], inst["points"]
    T = trifocal_tensor(*cams)
    parts = Parts({"kind": inst["kind"]})
    for name, tri in (("correspondence", us), ("arbitrary triple", inst["other"])):
        if any(u[2] == 0 for u in tri):
            continue
        s = [u / u[2] for u in tri]
        R11 = shashua_511_rows(*tri)
        parts.add(f"{name}: (5.11) = -(5.10) at (i, 3, l, 3)",
                  all(R11.row(2 * i + l) == -shashua_510_row(*s, i, 2, l, 2) for i in range(2) for l in range(2)))
        parts.add(f"{name}: the four equations are independent (rank 4)", R11.rank() == 4)
    parts.add("T satisfies (5.11) at the correspondence", (shashua_511_rows(*us) @ T.flat()).is_zero())
    return parts.outcome()


def gen_seven(src):
    """Three generic cameras and 7 point correspondences (images of random world points, kept in the instance)."""
    cams = generic_cameras(src, 3)
    Xs = [world_point(src, cams) for _ in range(7)]
    return {"cameras": cams, "world": Xs, "points": [images(cams, X) for X in Xs]}


def general_position(inst) -> bool:
    """The hypothesis of the counts: generic cameras (every 4x4 minor nonzero) and world points in general position
    (no three collinear, no four coplanar: the point features and the two points spanning each line feature).
    Special configurations lose equations: three collinear world points, for instance, drop the rank of their
    twelve (5.11) equations below 12 (drawn by the generators with small integer coordinates)."""
    from itertools import combinations

    if not generic_rig(inst):
        return False
    Xs = inst["world"]
    return (all(Matrix.from_rows(list(q)).rank() == 3 for q in combinations(Xs, 3))
            and all(Matrix.from_rows(list(q)).rank() == 4 for q in combinations(Xs, 4)))


@checks_under("hartley-mundy/section-5.2.4/seven-points", _src("§5:2.4", "text after (5.11)"), "text claim",
              generate=gen_seven, hypothesis=general_position, default_instances=6)
def check_seven(inst) -> Outcome:
    """Given 7 point correspondences, the 28 equations (5.11) are enough to solve for the tensor T_i^{jk} (up to scale).

    The 28 x 27 system of (5.11) for 7 generic correspondences has rank 26, so its null space is the line
    spanned by T; with 6 correspondences (24 equations) the rank is at most 24 (24 generically; 23 was drawn once,
    for a special configuration of small integer points) and the tensor is not determined."""
    T = trifocal_tensor(*inst["cameras"]).flat()
    D7 = Matrix.from_rows([r for p in inst["points"] for r in shashua_511_rows(*p).rows()])
    D6 = Matrix.from_rows(D7.rows()[:24])
    basis = D7.nullspace()
    parts = Parts({"rank_7_points": D7.rank(), "rank_6_points": D6.rank()})
    parts.add("28 equations of rank 26", D7.nrows == 28 and D7.rank() == 26)
    parts.add("their null space is spanned by T", len(basis) == 1 and Matrix.from_rows([basis[0], T]).rank() == 1)
    parts.add("6 points: rank < 26 (T not determined)", D6.rank() < 26)
    return parts.outcome()


# ---------------------------------------------------------------------------------------------------------------
# §5:2.5: lines and points, 2 #lines + 4 #points >= 26
# ---------------------------------------------------------------------------------------------------------------

def gen_mixed(src):
    """Three generic cameras, P point correspondences and L line correspondences with 20 <= 2L + 4P <= 30 (both
    sides of 26); a line is the image of a world line XY in views 2, 3 and, in view 1, the segment between the
    images of two other points of it (end points need not correspond between views)."""
    cams = generic_cameras(src, 3)
    while True:
        P, L = draw_int(src, 0, 7), draw_int(src, 0, 15)
        if 20 <= 2 * L + 4 * P <= 30:
            break
    world = [world_point(src, cams) for _ in range(P)]
    points = [images(cams, X) for X in world]
    lines = []
    while len(lines) < L:
        X, Y = world_point(src, cams), world_point(src, cams)
        if Matrix.from_rows([X, Y]).rank() < 2:
            continue
        try:
            ls = line_images(cams, X, Y)
        except PointError:
            continue
        a, b = draw_int(src, 1, 4), draw_int(src, -4, -1)
        ends = [cams[0].matrix @ (X * a + Y), cams[0].matrix @ (X + Y * b)]
        if any(e.is_zero() for e in ends) or ends[0].cross(ends[1]).is_zero():
            continue
        lines.append((ends, ls[1], ls[2]))
        world += [X, Y]
    return {"cameras": cams, "world": world, "points": points, "lines": lines, "P": P, "L": L}


@checks_under("hartley-mundy/section-5.2.5/lines-and-points", _src("§5:2.5, §5:2.8", "2 #lines + 4 #points >= 26"),
              "text claim", generate=gen_mixed, hypothesis=general_position, default_instances=16,
              directions={"if": 5, "only_if": 5})
def check_mixed(inst) -> Outcome:
    """Each line correspondence gives two linear equations (5.6) in T and each point correspondence four (5.11);
    provided 2 #lines + 4 #points >= 26 (#lines + 2 #points >= 13) there are enough matches to solve for T, found up to
    a common scale.

    iff, on generic data: 2L + 4P >= 26 <=> the stacked equations (two (5.6) per line, one per end point of the
    view-1 segment; four (5.11) per point) have a 1-dimensional null space, spanned by T.  Their rank is
    min(2L + 4P, 26): each line adds 2 and each point 4 independent equations, and T is always a solution."""
    T = trifocal_tensor(*inst["cameras"]).flat()
    P, L = inst["P"], inst["L"]
    n = 2 * L + 4 * P
    D = design_lines_points(inst["points"], [(e, l1, l2) for e, l1, l2 in inst["lines"]])
    basis = D.nullspace()
    solved = len(basis) == 1 and Matrix.from_rows([basis[0], T]).rank() == 1
    out = iff(n >= 26, solved, "2 #lines + 4 #points >= 26 vs T determined",
              {"points": P, "lines": L, "equations": D.nrows, "rank": D.rank(), "nullity": len(basis)})
    if out.ok and (D.rank() != min(n, 26) or not (D @ T).is_zero()):
        return Outcome(False, f"rank {D.rank()}, expected min({n}, 26)", out.evidence, direction=out.direction)
    return out


