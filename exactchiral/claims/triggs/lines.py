"""Seed 001 (Triggs) §7.4, §7.5 and §8 (lines): line correspondence, the line constraints on the Grassmannian,
line transfer, two-view line reconstruction, k-subspace constraints (catalogue C29-C31, C39, D18-D19).
"""

from __future__ import annotations

from itertools import combinations
from math import comb

from flint import fmpq

from ...numbers import Matrix, Vector
from ...tensors import lines as ln
from ...tensors.constraints import line_transfer_triggs, point_line_line_triggs, four_line_triggs
from ...tensors.exterior import AntisymmetricTensor, grassmann_coordinates, hodge_dual
from ...tensors.joint_image import JointImage
from ...tensors.instances import draw_int
from .._shapes import Parts, checks_under, direction
from ..base import Outcome, checks
from ._common import _src, distinct_centres, rig, vec, world_point


def _line_images(src, cams) -> tuple:
    """A random world line XY (X, Y no centres) whose images are all lines, and those images."""
    while True:
        X, Y = world_point(src, cams), world_point(src, cams)
        ls = [(P.matrix @ X).cross(P.matrix @ Y) for P in cams]
        if Matrix.from_rows([X, Y]).rank() == 2 and all(not l.is_zero() for l in ls):
            return X, Y, ls


def gen_lines(src):
    """Four cameras (generic, rescaled or with collinear centres), the images of a world line, random vectors,
    and four test lines: the images of a second world line or, in half the draws, random lines."""
    r = rig(src, 4, ["generic", "scaled", "collinear"][src.integer(0, 2)])
    cams = r["cameras"]
    X, Y, ls = _line_images(src, cams)
    test = _line_images(src, cams)[2] if src.boolean() else [vec(src) for _ in cams]
    return {"cameras": cams, "kind": r["kind"], "X": X, "Y": Y, "lines": ls, "random": [vec(src) for _ in cams],
            "test": test}


def _correspond_by_transfer(cams, ls) -> bool:
    """Whether the lines come from one world line, decided apart from the plane matrix: the line reconstructed
    from views 1 and 2, projected into views 3 and 4 (§8, :func:`exactchiral.tensors.lines.projected_line_transfer`),
    is the given line there."""
    t = [ln.projected_line_transfer(cams[0], ls[0], cams[1], ls[1], cams[k]) for k in (2, 3)]
    return all(not v.is_zero() and v.cross(ls[k]).is_zero() for v, k in zip(t, (2, 3)))


@checks_under("triggs/section-7.4/line-constraints", _src("§7.4, §8", "C29, C30, C39, D18"), "text claim",
              generate=gen_lines, hypothesis=distinct_centres, default_instances=6, directions={"if": 1, "only_if": 1})
def check_lines(inst) -> Outcome:
    """Two image lines always come from a unique 3D line l_{ab} = l_{A1} l_{A2} P^{A1}_{[a} P^{A2}_{b]}; m lines
    correspond iff the m x 4 pulled-back plane matrix has rank 2, i.e. l_{A1} l_{A2} l_{A3} I^{alpha A1 A2 A3} = 0 for
    all alpha; line transfer l_{A1} ~ l_{A2} l_{A3} G_{A1}^{A2A3}.

    C29-C31, C39 (§7.4, §8): the images of a 3D line XY have a rank-2 plane matrix; both directions on the four test
    lines (the images of a world line, or random lines): they correspond, decided by reconstructing the line from views
    1-2 and projecting it into views 3-4, iff their plane matrix has rank 2 iff every Grassmannian line constraint l l l
    I^{alpha A1 A2 A3} vanishes; two views never constrain: l_{ab} = l l P_{[a} P_{b]} is the (covariant) line, and its
    contravariant form l^{ab} = l l P_c P_d eps^{abcd} is proportional to X^{[a} Y^{b]}; the Grassmannian line
    constraints l l l I^{alpha A1 A2 A3} vanish for every alpha (all 3m) and span at most 4 dimensions over many line
    triples; line transfer l_1 ~ l_2 l_3 G_{A1}^{A2A3}, and into image 3 by the image-3 tensor and by projecting and
    dualising the two-view line; the point-line-line and four-line constraints."""
    cams, ls, X, Y = inst["cameras"], inst["lines"], inst["X"], inst["Y"]
    J = JointImage(cams)
    parts = Parts({"kind": inst["kind"]})
    parts.add("the images of a world line correspond", ln.lines_correspond(cams, ls))
    test = inst["test"]
    corr = _correspond_by_transfer(cams, test)
    parts.add("the test lines correspond iff their plane matrix has rank 2", ln.lines_correspond(cams, test) == corr)
    parts.add("... iff every Grassmannian line constraint vanishes", corr == all(
        ln.line_constraints(J, tri, [test[i] for i in tri]).is_zero() for tri in combinations(range(4), 3)))
    L2 = ln.line_from_two_views(cams[0], ls[0], cams[1], ls[1], covariant=False)
    XY = grassmann_coordinates([X, Y])
    parts.add("l^{ab} ~ X^{[a} Y^{b]}", L2.projectively_equal(XY) or L2.is_zero())
    Lc = ln.line_from_two_views(cams[0], ls[0], cams[1], ls[1])
    parts.add("l_{ab} ~ the dual of X^{[a} Y^{b]}", Lc.projectively_equal(hodge_dual(XY)) or Lc.is_zero())
    parts.add("the line constraints of the world line vanish", all(
        ln.line_constraints(J, tri, [ls[i] for i in tri]).is_zero() for tri in combinations(range(4), 3)))
    G1 = J.trifocal(0, 1, 2)
    parts.add("line transfer l_1 ~ l_2 l_3 G_1", line_transfer_triggs(G1, ls[1], ls[2]).cross(ls[0]).is_zero())
    G3 = J.trifocal(2, 0, 1)
    t3 = line_transfer_triggs(G3, ls[0], ls[1])
    pt3 = ln.projected_line_transfer(cams[0], ls[0], cams[1], ls[1], cams[2])
    parts.add("transfer into image 3, by G_3 and by projecting the two-view line",
              t3.cross(ls[2]).is_zero() and pt3.cross(ls[2]).is_zero() and not t3.is_zero())
    x1, x2, x3 = (cams[k].matrix @ X for k in range(3))
    l2 = x2.cross(inst["random"][0])
    l3 = x3.cross(inst["random"][1])
    if not l2.is_zero() and not l3.is_zero():
        parts.add("the point-line-line constraint", point_line_line_triggs(G1, x1, l2, l3) == 0)
    parts.add("the four-line constraint", four_line_triggs(J.quadrifocal(0, 1, 2, 3), *ls) == 0)
    return parts.outcome(direction(corr), test_lines_correspond=corr,
                         test_plane_rank=ln.line_plane_matrix(cams, test).rank())


@checks("triggs/section-7.4/line-constraint-counts", _src("§7.4", "C31, N19"), "text claim", generate=gen_lines,
        default_instances=3, weight=0.7)
def check_line_counts(inst) -> Outcome:
    """For each triple of lines the naive 3m trilinear constraints contain at most 4 linearly independent ones; only 2m
    - 4 are algebraically independent.

    C31 (§7.4): for each line triple the 3m constraints l l l I^{alpha ...} are contractions of 4 world
    constraints, so over many (random) triples they span at most 4 dimensions (exactly 4 generically); the
    Jacobian rank of all 3x3 minors of the plane matrix at corresponding lines is 2m - 4 (m = 3, 4)."""
    cams = inst["cameras"]
    J = JointImage(cams)
    import random

    r = random.Random(7)
    rows = []
    for _ in range(12):
        tri = [Vector([r.randint(-5, 5) for _ in range(3)]) for _ in range(3)]
        rows.append(list(ln.line_constraints(J, (0, 1, 2), tri)))
    # the constraint vectors live in the 12-dim alpha space; their span is at most 4
    span = Matrix(rows).rank()
    ls = inst["lines"]
    ranks = {}
    for m in (3, 4):
        jac = []
        for S in combinations(range(m), 3):
            for cols in combinations(range(4), 3):
                row = []
                for i in range(m):
                    for A in range(3):
                        ll = list(ls[:m])
                        ll[i] = Vector([1 if k == A else 0 for k in range(3)])
                        if i not in S:
                            row.append(fmpq(0))
                            continue
                        Pm = ln.line_plane_matrix([cams[k] for k in S], [ll[k] for k in S])
                        row.append(Matrix([[Pm[a, c] for c in cols] for a in range(3)]).det())
                jac.append(row)
        ranks[m] = Matrix(jac).rank()
    ok = span == 4 and ranks == {3: 2, 4: 4}
    return Outcome(ok, "" if ok else f"span {span}, Jacobian ranks {ranks}", {"span": span, "jacobian": ranks})


@checks("triggs/section-7.5/k-subspace-constraints", _src("§7.5, §8", "D19"), "text claim", generate=gen_lines,
        default_instances=3, weight=0.7)
def check_k_subspaces(inst) -> Outcome:
    """Matching constraints for k-subspaces: contract d + 1 - k covariant indices of the image Grassmann tensors with I,
    leaving k free indices; dropping one index gives the reconstruction of the subspace in another image.

    D19 (§7.5, §8): the covariant k-subspace constraint for k = 0 (points as x_{AB} = eps_{ABC} x^C, any choice
    of d + 1 = 4 contracted indices from 2 or 3 images) and k = 1 (lines, 3 contracted indices, 1 free alpha)
    vanishes for matching data and not for non-matching data; dropping one index (k = 1, two images) gives the
    line in the third image: l l I^{B3 C3 A1 A2} ~ eps^{A3 B3 C3} l_{A3}.  k = 2 (planes): the image of a plane not
    through the centre is the whole image (rank 3), so there is nothing to match (no constraint); through the
    centre it is a line (rank 2)."""
    cams, X = inst["cameras"], inst["X"]
    J = JointImage(cams)
    xs = [P.matrix @ X for P in cams]
    pts = [ln.image_point_dual(x) for x in xs]
    bad = ln.image_point_dual(inst["random"][1])
    ok = True
    for items in ([(0, pts[0], 2), (1, pts[1], 2)], [(0, pts[0], 2), (1, pts[1], 1), (2, pts[2], 1)],
                  [(0, pts[0], 1), (1, pts[1], 1), (2, pts[2], 1), (3, pts[3], 1)]):
        res = ln.subspace_constraint(J, items, 0)
        ok = ok and all(v == 0 for v in res.values())
        wrong = [(i, bad if i == 1 else T, c) for i, T, c in items]
        ok = ok and any(v != 0 for v in ln.subspace_constraint(J, wrong, 0).values())
    ls = inst["lines"]
    lt = [AntisymmetricTensor(3, 1, {(A,): l[A] for A in range(3)}, covariant=True) for l in ls]
    res = ln.subspace_constraint(J, [(0, lt[0], 1), (1, lt[1], 1), (2, lt[2], 1)], 1)
    ok = ok and all(v == 0 for v in res.values())
    lrand = AntisymmetricTensor(3, 1, {(A,): inst["random"][2][A] for A in range(3)}, covariant=True)
    ok = ok and any(v != 0 for v in ln.subspace_constraint(J, [(0, lt[0], 1), (1, lt[1], 1), (2, lrand, 1)],
                                                            1).values())
    rec = ln.subspace_constraint(J, [(0, lt[0], 1), (1, lt[1], 1)], 2)
    # alphas (B3, C3) in image 3: antisymmetric, the dual of l_3
    v = Vector([rec[((J.alpha(2, 1), J.alpha(2, 2)), ((), ()))], rec[((J.alpha(2, 2), J.alpha(2, 0)), ((), ()))],
                rec[((J.alpha(2, 0), J.alpha(2, 1)), ((), ()))]])
    ok = ok and not v.is_zero() and v.cross(ls[2]).is_zero()
    # k = 2 (planes; the paper gives no separate statement, only the general one): a plane projects to the whole
    # image ('generically k dimensional image subspaces', D_i - k = 0 indices), so its image tensors have no
    # covariant index to contract with I and the general formula yields no constraint; a plane through centre i is
    # the non-generic case (its image is a line)
    c0 = cams[0].cramer_center
    pi = Vector(list(inst["random"][3]) + [1])                            # a world plane (covector)
    planes_ok = True
    if pi.dot(c0) != 0:
        planes_ok = (cams[0].matrix @ Matrix.from_columns(Matrix([list(pi)]).nullspace())).rank() == 3
    pi_c = Matrix([list(c0)]).nullspace()[0]                               # a plane through centre 1
    planes_ok = planes_ok and (cams[0].matrix @ Matrix.from_columns(Matrix([list(pi_c)]).nullspace())).rank() == 2
    ok = ok and planes_ok
    return Outcome(ok, "" if ok else "a k-subspace constraint failed", {"kind": inst["kind"], "k=2": planes_ok})


# ---------------------------------------------------------------------------------------------------------------
# §7.4: the 4 C(m,3) count over m images (issue 10 follow-up)
# ---------------------------------------------------------------------------------------------------------------

def line_form_rank(cams) -> dict:
    """§7.4 'for m matching images of lines this leaves 4 C(m,3) linearly independent constraints': the
    Grassmannian forms l_{A_i} l_{A_j} l_{A_k} I^{alpha A_i A_j A_k} (every triple i < j < k, every alpha of all
    3m) and the 3x3 minors of the m x 4 plane matrix (4 per triple: the omitted column) as trilinear polynomials
    in the line coordinates, written in the monomial basis l_i[A] l_j[B] l_k[C]; exact ranks over Q."""
    from itertools import product as _prod

    m = len(cams)
    J = JointImage(cams)
    trip = list(combinations(range(m), 3))
    col = {(t, A, B, C): n for n, (t, (A, B, C)) in enumerate(_prod(trip, list(_prod(range(3), repeat=3))))}
    ncol = len(col)
    grass, minors = [], []
    for t in trip:
        i, j, k = t
        for al in range(J.n):
            row = [fmpq(0)] * ncol
            for A, B, C in _prod(range(3), repeat=3):
                row[col[t, A, B, C]] = J.component(al, (i, A), (j, B), (k, C))
            grass.append(row)
        for omit in range(4):
            keep = [c for c in range(4) if c != omit]
            row = [fmpq(0)] * ncol
            for A, B, C in _prod(range(3), repeat=3):
                rows3 = [cams[i].matrix.row(A), cams[j].matrix.row(B), cams[k].matrix.row(C)]
                row[col[t, A, B, C]] = Matrix([[r[c] for c in keep] for r in rows3]).det()
            minors.append(row)
    return {"triples": len(trip), "grassmannian_forms": len(grass), "rank_grassmannian": Matrix(grass).rank(),
            "minor_forms": len(minors), "rank_minors": Matrix(minors).rank(),
            "rank_union": Matrix(grass + minors).rank()}


def gen_line_total(src):
    m = 3 + src.integer(0, 2)
    r = rig(src, m, ["generic", "scaled"][src.integer(0, 1)])
    return {"cameras": r["cameras"], "m": m, "kind": r["kind"]}


@checks_under("triggs/section-7.4/line-constraint-total", _src("§7.4", "C31, N19 (4 C(m,3))"), "text claim",
              generate=gen_line_total, hypothesis=distinct_centres, default_instances=3, weight=0.7)
def check_line_total(inst) -> Outcome:
    """For m matching images of lines there are 4 C(m,3) linearly independent trilinear line constraints (the 3m naive
    constraints of each triple are contractions of its 4 underlying world constraints).

    §7.4: over m images the trilinear line constraints (all 3m alpha for every triple) span exactly 4 C(m,3)
    dimensions as polynomials in the lines, the same span as the 4 C(m,3) minors of the plane matrix, which are
    linearly independent (m = 3..5 by default, 6 in the tests)."""
    cams = inst["cameras"]
    m = len(cams)
    r = line_form_rank(cams)
    want = 4 * comb(m, 3)
    ok = r["rank_grassmannian"] == want and r["rank_minors"] == want and r["rank_union"] == want
    return Outcome(ok, "" if ok else f"ranks {r}, expected {want}", dict(r, expected=want, m=m))


# ---------------------------------------------------------------------------------------------------------------
# §11.1 (catalogue X6): lines in an epipolar plane
# ---------------------------------------------------------------------------------------------------------------

def gen_epipolar_line(src):
    """A world line in an epipolar plane of images 1, 2 (through both centres' line): in a random such plane (not
    the trifocal plane: redrawn), in the trifocal plane, or with all four centres collinear."""
    kind = ("epipolar-plane", "trifocal-plane", "collinear")[src.integer(0, 2)]
    r = rig(src, 4, "collinear" if kind == "collinear" else "generic")
    cams = r["cameras"]
    c = [P.cramer_center for P in cams]
    while True:
        Z = vec(src, 4, 9) if kind != "trifocal-plane" else c[2]
        a = [draw_int(src, -5, 5) for _ in range(6)]
        X = c[0] * a[0] + c[1] * a[1] + Z * a[2]
        Y = c[0] * a[3] + c[1] * a[4] + Z * a[5]
        ls = [(P.matrix @ X).cross(P.matrix @ Y) for P in cams]
        in_trifocal_plane = Matrix.from_rows([X, Y] + c[:3]).rank() <= 3
        if Matrix.from_rows([X, Y]).rank() == 2 and all(not l.is_zero() for l in ls) and \
                (kind != "epipolar-plane" or not in_trifocal_plane):
            break
    return {"cameras": cams, "kind": kind, "X": X, "Y": Y, "lines": ls}


@checks("triggs/section-11.1/lines-in-epipolar-plane", _src("§11.1", "X6"), "text claim", generate=gen_epipolar_line,
        default_instances=6)
def check_epipolar_line(inst) -> Outcome:
    """For lines lying in an epipolar plane of two images the constraints mediated by trivalent tensors are vacuous
    (there is still enough information to reconstruct the 3D line unless it lies in the trifocal plane or the optical
    centres are aligned) and those mediated by quadrivalent tensors are rank deficient.

    §11.1 (X6): a line in an epipolar plane of images 1, 2: the trivalent-tensor constraints of the triple
    (1, 2, 3) (alpha in images 1-3), as linear forms in l_3, are all zero (vacuous: rank 0; rank 2 for a line in no
    epipolar plane), so is the transfer l_1 l_2 G_{A3}^{A1A2}; the quadrivalent ones of that triple (alpha in image
    4) are rank deficient (rank 0 < 2); the constraints of a triple without the pair (1, 3, 4) keep rank 2; the
    line is reconstructible from images 1-3 (plane matrix rank 2, kernel = the line, although images 1, 2 alone
    give rank 1) unless it lies in the trifocal plane or the centres are collinear (rank 1 for images 1-3)."""
    cams, ls, X, Y = inst["cameras"], inst["lines"], inst["X"], inst["Y"]
    J = JointImage(cams)
    E = [Vector([1 if k == a else 0 for k in range(3)]) for a in range(3)]

    def rank_in_third(tri, alphas):
        vals = [ln.line_constraints(J, tri, [ls[tri[0]], ls[tri[1]], e]) for e in E]
        return Matrix([[v[al] for v in vals] for al in alphas]).rank()
    ev = {"kind": inst["kind"]}
    ev["trivalent_123"] = rank_in_third((0, 1, 2), range(9))
    ev["quadrivalent_123"] = rank_in_third((0, 1, 2), range(9, 12))
    ev["transfer_into_3"] = line_transfer_triggs(J.trifocal(2, 0, 1), ls[0], ls[1])
    Pm = ln.line_plane_matrix(cams[:3], ls[:3])
    ev["plane_rank_12"] = ln.line_plane_matrix(cams[:2], ls[:2]).rank()
    ev["plane_rank_123"] = Pm.rank()
    ok = ev["trivalent_123"] == 0 and ev["quadrivalent_123"] == 0 and ev["transfer_into_3"].is_zero()
    ok = ok and ev["plane_rank_12"] == 1
    if inst["kind"] == "epipolar-plane":
        ev["trivalent_134"] = rank_in_third((0, 2, 3), [0, 1, 2, 6, 7, 8, 9, 10, 11])
        kernel = Pm.nullspace()
        ok = ok and ev["plane_rank_123"] == 2 and ev["trivalent_134"] == 2
        ok = ok and Matrix.from_rows(list(kernel) + [X, Y]).rank() == 2
    else:
        ok = ok and ev["plane_rank_123"] == 1
    return Outcome(ok, "" if ok else f"{ev}", ev)


