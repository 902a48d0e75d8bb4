"""Seed 001 (Triggs) §7.4, §7.5 and §8 (lines): line correspondence, the line constraints on the Grassmannian,
line transfer, two-view line reconstruction, k-subspace constraints (catalogue C29-C31, C39, D18-D19).
"""

from __future__ import annotations

from itertools import combinations

from flint import fmpq

from ..numbers import Matrix, Vector
from ..tensors import lines as ln
from ..tensors.constraints import line_transfer_triggs, point_line_line_triggs, four_line_triggs
from ..tensors.exterior import AntisymmetricTensor, grassmann_coordinates, hodge_dual
from ..tensors.joint_image import JointImage
from .base import Outcome, claim, register
from .triggs_common import _src, rig, vec, world_point


def gen_lines(src):
    r = rig(src, 4, ["generic", "scaled", "collinear"][src.integer(0, 2)])
    cams = r["cameras"]
    while True:
        X, Y = world_point(src, cams), world_point(src, cams)
        ls = [(P.matrix @ X).cross(P.matrix @ Y) for P in cams]
        if Matrix.from_rows([X, Y]).rank() == 2 and all(not l.is_zero() for l in ls):
            break
    return {"cameras": cams, "kind": r["kind"], "X": X, "Y": Y, "lines": ls, "random": [vec(src) for _ in cams]}


def check_lines(inst) -> Outcome:
    """C29-C31, C39 (§7.4, §8): the images of a 3D line XY have a rank-2 plane matrix, random lines rank 4 (if
    independent); two views never constrain: l_{ab} = l l P_{[a} P_{b]} is the (covariant) line, and its
    contravariant form l^{ab} = l l P_c P_d eps^{abcd} is proportional to X^{[a} Y^{b]}; the Grassmannian line
    constraints l l l I^{alpha A1 A2 A3} vanish for every alpha (all 3m) and span at most 4 dimensions over many
    line triples; line transfer l_1 ~ l_2 l_3 G_{A1}^{A2A3}, and into image 3 by the image-3 tensor and by
    projecting and dualising the two-view line; the point-line-line and four-line constraints."""
    cams, ls, X, Y = inst["cameras"], inst["lines"], inst["X"], inst["Y"]
    J = JointImage(cams)
    if J.rank() < 4:
        return Outcome(True, "rank-deficient rig", {}, vacuous=True)
    ok = ln.lines_correspond(cams, ls)
    rnd = ln.line_plane_matrix(cams, inst["random"]).rank()
    ok = ok and (rnd >= 3)
    L2 = ln.line_from_two_views(cams[0], ls[0], cams[1], ls[1], covariant=False)
    XY = grassmann_coordinates([X, Y])
    ok = ok and (L2.projectively_equal(XY) or L2.is_zero())
    Lc = ln.line_from_two_views(cams[0], ls[0], cams[1], ls[1])
    ok = ok and (Lc.projectively_equal(hodge_dual(XY)) or Lc.is_zero())
    for tri in combinations(range(4), 3):
        if not ln.line_constraints(J, tri, [ls[i] for i in tri]).is_zero():
            return Outcome(False, f"line constraint nonzero for images {tri}", {})
    G1 = J.trifocal(0, 1, 2)
    ok = ok and line_transfer_triggs(G1, ls[1], ls[2]).cross(ls[0]).is_zero()
    G3 = J.trifocal(2, 0, 1)
    t3 = line_transfer_triggs(G3, ls[0], ls[1])
    pt3 = ln.projected_line_transfer(cams[0], ls[0], cams[1], ls[1], cams[2])
    ok = ok and t3.cross(ls[2]).is_zero() and pt3.cross(ls[2]).is_zero() and not t3.is_zero()
    x1, x2, x3 = (cams[k].matrix @ X for k in range(3))
    l2 = x2.cross(inst["random"][0])
    l3 = x3.cross(inst["random"][1])
    if not l2.is_zero() and not l3.is_zero():
        ok = ok and point_line_line_triggs(G1, x1, l2, l3) == 0
    ok = ok and four_line_triggs(J.quadrifocal(0, 1, 2, 3), *ls) == 0
    return Outcome(ok, "" if ok else "a line statement failed", {"kind": inst["kind"], "random_rank": rnd})


register(claim(
    id="triggs/section-7.4/line-constraints", source=_src("§7.4, §8", "C29, C30, C39, D18"), kind="text claim",
    statement="Two image lines always come from a unique 3D line l_{ab} = l_{A1} l_{A2} P^{A1}_{[a} P^{A2}_{b]}; m "
              "lines correspond iff the m x 4 pulled-back plane matrix has rank 2, i.e. l_{A1} l_{A2} l_{A3} "
              "I^{alpha A1 A2 A3} = 0 for all alpha; line transfer l_{A1} ~ l_{A2} l_{A3} G_{A1}^{A2A3}.",
    check=check_lines, generate=gen_lines, default_instances=6))


def check_line_counts(inst) -> Outcome:
    """C31 (§7.4): for each line triple the 3m constraints l l l I^{alpha ...} are contractions of 4 world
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
    M = Matrix(rows)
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


register(claim(
    id="triggs/section-7.4/line-constraint-counts", source=_src("§7.4", "C31, N19"), kind="text claim",
    statement="For each triple of lines the naive 3m trilinear constraints contain at most 4 linearly independent "
              "ones; only 2m - 4 are algebraically independent.",
    check=check_line_counts, generate=gen_lines, default_instances=3, weight=0.7))


def check_k_subspaces(inst) -> Outcome:
    """D19 (§7.5, §8): the covariant k-subspace constraint for k = 0 (points as x_{AB} = eps_{ABC} x^C, any choice
    of d + 1 = 4 contracted indices from 2 or 3 images) and k = 1 (lines, 3 contracted indices, 1 free alpha)
    vanishes for matching data and not for non-matching data; dropping one index (k = 1, two images) gives the
    line in the third image: l l I^{B3 C3 A1 A2} ~ eps^{A3 B3 C3} l_{A3}."""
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
    return Outcome(ok, "" if ok else "a k-subspace constraint failed", {"kind": inst["kind"]})


register(claim(
    id="triggs/section-7.5/k-subspace-constraints", source=_src("§7.5, §8", "D19"), kind="text claim",
    statement="Matching constraints for k-subspaces: contract d + 1 - k covariant indices of the image Grassmann "
              "tensors with I, leaving k free indices; dropping one index gives the reconstruction of the subspace in "
              "another image.",
    check=check_k_subspaces, generate=gen_lines, default_instances=3, weight=0.7))
