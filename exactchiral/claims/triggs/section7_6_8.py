"""Seed 001 (Triggs) §7.6 (planes and homographies), §7.7 (1D cameras), §7.8 (3D-to-2D matching) and §8 (minimal
reconstruction): catalogue C32-C34, C37-C38, D20-D23.
"""

from __future__ import annotations

from itertools import combinations, product

from flint import fmpq

from ...numbers import Matrix, Vector
from ...tensors import linear_cameras as lc
from ...tensors import minimal as mn
from ...tensors import planar as pl
from ...tensors import world_to_image as w2i
from ...tensors.exterior import grassmann_coordinates, hodge_dual
from ...tensors.instances import draw_int
from ...tensors.joint_image import JointImage
from ...tensors.lines import line_from_two_views
from ..base import Erratum, Outcome, claim, register
from ._common import _src, rig, vec, world_point


# ---------------------------------------------------------------------------------------------------------------
# §7.6 planes
# ---------------------------------------------------------------------------------------------------------------

def gen_plane(src):
    r = rig(src, 3, ["generic", "scaled"][src.integer(0, 1)])
    cams = r["cameras"]
    p = vec(src, 4, 5)
    basis = Matrix([list(p)]).nullspace()
    while True:
        c = [draw_int(src, -4, 4) for _ in range(3)]
        Y = sum((b * k for b, k in zip(basis, c)), Vector([0, 0, 0, 0]))
        if all(not (P.matrix @ Y).is_zero() for P in cams):
            break
    off = world_point(src, cams)
    return {"cameras": cams, "p": p, "Y": Y, "off": off, "kind": r["kind"]}


def check_plane(inst) -> Outcome:
    """C32 (§7.6): the plane Grassmannian (1/3!) P_A P_B P_C eps^{ABC} is proportional to (1/4!) p_a P P P eps^{abcd}
    with one constant for all components; x_2 ~ H_{A1}^{A2} x_1 for points of the plane; the planar bilinear
    (free C2) and trilinear (free C1C2C3) constraints vanish for on-plane points and the bilinear one fails for a
    point off the plane (hypothesis: off the plane and not on the line through camera 1's centre ... checked by the
    exact value); cyclic consistency M12 M23 ~ M13."""
    cams, p, Y = inst["cameras"], inst["p"], inst["Y"]
    a, b = pl.plane_grassmannian(cams, p), pl.plane_grassmannian_world(cams, p)
    k0 = next(ix for ix in a if b[ix] != 0)
    ratio = a[k0] / b[k0]
    ok = ratio != 0 and all(a[ix] == ratio * b[ix] for ix in a)
    xs = [P.matrix @ Y for P in cams]
    H = {(i, j): pl.plane_homography(cams[i], cams[j], p) for i in range(3) for j in range(3) if i != j}
    ok = ok and all(Matrix.from_rows([H[0, j] @ xs[0], xs[j]]).rank() == 1 for j in (1, 2))
    ok = ok and pl.planar_bilinear(cams[0], xs[0], cams[1], xs[1], p).is_zero()
    ok = ok and all(v == 0 for v in pl.planar_trilinear(cams[0], xs[0], cams[1], xs[1], cams[2], xs[2], p).values())
    X = inst["off"]
    offv = pl.planar_bilinear(cams[0], cams[0].matrix @ X, cams[1], cams[1].matrix @ X, p)
    ok = ok and (not offv.is_zero() or p.dot(X) == 0 or (H[0, 1] @ (cams[0].matrix @ X)).cross(
        cams[1].matrix @ X).is_zero())
    M12, M23, M13 = H[1, 0], H[2, 1], H[2, 0]
    ok = ok and Matrix.from_rows([Vector((M12 @ M23).entries()), Vector(M13.entries())]).rank() == 1
    return Outcome(ok, "" if ok else "a planar statement failed", {"kind": inst["kind"], "constant": ratio})


register(claim(
    id="triggs/section-7.6/plane-homographies", source=_src("§7.6", "C32, D20, D11 (plane)"), kind="text claim",
    statement="For 2D images of a plane p_a x^a = 0: I^{alpha beta gamma} = (1/3!) P_A P_B P_C eps^{ABC} ~ (1/4!) p_a "
              "P_b P_c P_d eps^{abcd}; bilinear and trilinear planar constraints; the homography H_{A1}^{A2} = p_a "
              "eps_{A1B1C1} P^{B1}_b P^{C1}_c P^{A2}_d eps^{abcd} maps x_1 to x_2, and H_{A2}^{A1} H_{A3}^{A2} ~ "
              "H_{A3}^{A1}.",
    check=check_plane, generate=gen_plane, default_instances=6))


# ---------------------------------------------------------------------------------------------------------------
# §7.7 1D cameras
# ---------------------------------------------------------------------------------------------------------------

def _cam(src, rows, cols=4):
    while True:
        M = Matrix([[draw_int(src, -6, 6) for _ in range(cols)] for _ in range(rows)])
        if M.rank() == rows:
            return M


def gen_1d(src):
    cams = [_cam(src, 2) for _ in range(4)]
    mixed = [_cam(src, 3), _cam(src, 2), _cam(src, 2)]
    X = vec(src, 4, 6)
    return {"cameras": cams, "mixed": mixed, "X": X, "random": [vec(src, 2, 6) for _ in range(4)],
            "random_mixed": [vec(src, 3, 6), vec(src, 2, 6), vec(src, 2, 6)]}


def check_1d(inst) -> Outcome:
    """C33 (§7.7): four 1D cameras: the four pulled-back planes of matching points are dependent (the scalar
    quadrilinear vanishes) and random points give a nonzero value; with the natural H_{A1..A4} = eps..eps I (the
    paper leaves H undefined), H x x x x = det(planes)/24; one 2D and two 1D cameras: the 7x7 basic determinant (a
    scalar trilinear) vanishes at matches only; the irreducible row patterns for all-1D rigs exist only for m = 4
    (2m = m + 4), so m <= 3 1D cameras give no constraint."""
    cams, X = inst["cameras"], inst["X"]
    xs = [M @ X for M in cams]
    if any(x.is_zero() for x in xs):
        return Outcome(True, "X is a centre", {}, vacuous=True)
    ok = lc.quadrilinear_1d_planes(cams, xs) == 0
    rnd = lc.quadrilinear_1d_planes(cams, inst["random"])
    H = lc.quadrilinear_1d_tensor(cams)
    for pts in (xs, inst["random"]):
        v = sum((H[A] * pts[0][A[0]] * pts[1][A[1]] * pts[2][A[2]] * pts[3][A[3]] for A in H), fmpq(0))
        ok = ok and v == lc.quadrilinear_1d_planes(cams, pts) / 24
    mixed = inst["mixed"]
    ys = [M @ X for M in mixed]
    ok = ok and lc.trilinear_2d_1d_1d(mixed, ys) == 0
    rndm = lc.trilinear_2d_1d_1d(mixed, inst["random_mixed"])
    pats = {m: [r for r in product(range(3), repeat=m) if sum(r) == m + 4 and all(x >= 2 for x in r)]
            for m in range(2, 8)}
    ok = ok and all((len(v) > 0) == (m == 4) for m, v in pats.items())
    ok = ok and (rnd != 0 or Matrix.from_rows([lc.pulled_back_plane_1d(M, x) for M, x in zip(cams, inst["random"])]
                                              ).rank() < 4)
    return Outcome(ok, "" if ok else "a 1D statement failed", {"random_quadrilinear": rnd,
                                                              "random_mixed_trilinear": rndm})


register(claim(
    id="triggs/section-7.7/1d-cameras", source=_src("§7.7", "C33, D21, N25"), kind="text claim",
    statement="With 1D cameras, constraints needing three rows of a 1D image disappear: for all-1D rigs the only "
              "irreducible constraint is the scalar quadrilinear 0 = H_{A1A2A3A4} x x x x = (eps x P)(eps x P)"
              "(eps x P)(eps x P) eps^{abcd} (the four pulled-back planes meet); a 2D and two 1D cameras give a "
              "scalar trilinear constraint.",
    check=check_1d, generate=gen_1d, default_instances=8))


# ---------------------------------------------------------------------------------------------------------------
# §7.8 3D-to-2D
# ---------------------------------------------------------------------------------------------------------------

def gen_3d2d(src):
    r = rig(src, 1, ["generic", "any"][src.integer(0, 1)])
    P = r["cameras"][0]
    X, Y = world_point(src, [P]), world_point(src, [P])
    return {"P": P, "X": X, "Y": Y, "x": vec(src), "l": vec(src), "Z": vec(src, 4, 6)}


def check_3d2d(inst) -> Outcome:
    """C34 (§7.8): x^{[A} P^{B]} X = 0 iff eps_{ABC} x^A P^B X = 0 iff x ~ P X (both directions); its three
    equations have rank 2 (as linear forms in X, and in x); an image line l through the images of X and Y and the
    world line: l_A P^A_a l_{bc} eps^{abcd} = 0 and l_A P^A_a l^{ab} = 0 (with l_{bc} = (1/2) eps l^{de}); four
    equations of rank 2 as forms in l_A; for l^{ab} ~ x^{[a} y^{b]} they reduce to l P x = l P y = 0; a line not
    through the images fails."""
    P, X, Y = inst["P"], inst["X"], inst["Y"]
    x = P.matrix @ X
    ok = w2i.point_residual(P, x, X).is_zero()
    wedge2 = all(x[A] * P.matrix.row(B).dot(X) == x[B] * P.matrix.row(A).dot(X) for A in range(3) for B in range(3))
    ok = ok and wedge2
    xr = inst["x"]
    ok = ok and (w2i.point_residual(P, xr, X).is_zero() == (Matrix.from_rows([xr, x]).rank() == 1))
    from ...tensors.epsilon import skew
    ok = ok and (skew(x) @ P.matrix).rank() == 2 and (skew(P.matrix @ X)).rank() == 2
    y = P.matrix @ Y
    l = x.cross(y)
    if l.is_zero():
        return Outcome(True, "X and Y project to the same point", {}, vacuous=True)
    Lup = grassmann_coordinates([X, Y])
    Llow = hodge_dual(Lup)
    ok = ok and w2i.line_residual_contravariant(P, l, Lup).is_zero() and w2i.line_residual_covariant(P, l, Llow).is_zero()
    pi = P.matrix.T @ l
    ok = ok and pi.dot(X) == 0 and pi.dot(Y) == 0
    # four equations as linear forms in l_A: the 4x3 matrix (P^A_a L^{ab}) over (b, A) has rank 2
    M = Matrix([[sum((P.matrix[A, a] * Lup[a, b] for a in range(4)), fmpq(0)) for A in range(3)] for b in range(4)])
    ok = ok and M.rank() == 2
    lr = inst["l"]
    fails = not w2i.line_residual_contravariant(P, lr, Lup).is_zero()
    ok = ok and (fails or lr.cross(l).is_zero())
    return Outcome(ok, "" if ok else "a 3D-to-2D statement failed", {"line_forms_rank": M.rank()})


register(claim(
    id="triggs/section-7.8/3d-to-2d", source=_src("§7.8", "C34, D22, N23"), kind="text claim",
    statement="x^{[A} P^{B]}_a x^a = 0 <=> eps_{ABC} x^A P^B_a x^a = 0 (three bilinear equations, two independent); a "
              "world line and a corresponding image line satisfy l_A P^A_{[a} l_{bc]} = 0 <=> l_A P^A_a l_{bc} "
              "eps^{abcd} = 0, or dually l_A P^A_a l^{ab} = 0 (four equations, two linearly independent); for "
              "l^{ab} ~ x^{[a} y^{b]} they reduce to l_A P^A_a x^a = l_A P^A_a y^a = 0.",
    check=check_3d2d, generate=gen_3d2d, default_instances=10))


# ---------------------------------------------------------------------------------------------------------------
# §8 minimal reconstruction
# ---------------------------------------------------------------------------------------------------------------

def gen_minimal(src):
    r = rig(src, 3, ["generic", "scaled"][src.integer(0, 1)])
    cams = r["cameras"]
    X = world_point(src, cams)
    return {"cameras": cams, "X": X, "x2_bad": vec(src), "A": Matrix([[draw_int(src, -5, 5) for _ in range(4)]
                                                                      for _ in range(3)]),
            "extra": vec(src, 4, 5), "kind": r["kind"]}


def check_minimal(inst) -> Outcome:
    """C37, C38 (§8, Note 3): the signed-minor vector of a rank-k k x (k+1) system solves it (det[r; A] = r.v), an
    extra row keeps a solution iff it is orthogonal to the minor vector; every nonzero two-view (free B_2) and
    three-view (free B_1B_2B_3, last factor P^{C3}) candidate is parallel to X for matching points; for a
    non-matching pair the two-view candidates are not all parallel; P^{a[alpha_1 alpha_2 alpha_3]} of three camera
    rows is the point where the three row planes meet; the projected candidate P^{C_l} x^a is proportional to
    x^{C_l} only at a match."""
    A, cams, X = inst["A"], inst["cameras"], inst["X"]
    if A.rank() == 3:
        v = mn.minor_vector(A)
        ok = (A @ v).is_zero() and not v.is_zero()
        e = inst["extra"]
        ok = ok and Matrix.from_rows([e] + list(A.rows())).det() == e.dot(v)
        ok = ok and mn.solvable_by_minors(Matrix.from_rows(list(A.rows()) + [A.row(0) * 2 + A.row(1)]))
        ok = ok and (mn.solvable_by_minors(Matrix.from_rows(list(A.rows()) + [e])) == (e.dot(v) == 0))
    else:
        ok = True
    xs = [P.matrix @ X for P in cams]
    two = mn.two_view_candidates(cams[0], xs[0], cams[1], xs[1])
    nz2 = [c for c in two.values() if not c.is_zero()]
    ok = ok and bool(nz2) and all(Matrix.from_rows([c, X]).rank() == 1 for c in nz2)
    three = mn.three_view_candidates(cams[0], xs[0], cams[1], xs[1], cams[2], xs[2])
    nz3 = [c for c in three.values() if not c.is_zero()]
    ok = ok and bool(nz3) and all(Matrix.from_rows([c, X]).rank() == 1 for c in nz3)
    bad = mn.two_view_candidates(cams[0], xs[0], cams[1], inst["x2_bad"])
    nzb = [c for c in bad.values() if not c.is_zero()]
    J = JointImage(cams)
    F = J.fundamental(0, 1)
    if xs[0].dot(F @ inst["x2_bad"]) == 0:
        return Outcome(True, "the random x2 happens to match", {}, vacuous=True)
    ok = ok and Matrix.from_rows(nzb).rank() >= 2
    rows = [cams[0].matrix.row(0), cams[1].matrix.row(1), cams[2].matrix.row(2)]
    pt = mn.minimal_tensor(rows)
    ok = ok and all(r.dot(pt) == 0 for r in rows) and not pt.is_zero()
    proj = cams[2].matrix @ nz2[0]
    ok = ok and proj.cross(xs[2]).is_zero()
    return Outcome(ok, "" if ok else "a minimal-reconstruction statement failed", {
        "kind": inst["kind"], "nonzero_two_view": len(nz2), "nonzero_three_view": len(nz3),
        "nonmatch_candidate_rank": Matrix.from_rows(nzb).rank()})


def minimal_evidence() -> Outcome:
    """The three-view formula as printed (last factor P^{C2}_d) never involves image 3's camera and, read literally,
    contracts the symmetric sum_{C2} (eps x_2)_{B2 C2} P^{C2}_c P^{C2}_d with eps^{abcd}: all 27 candidates are the
    zero vector at a match of the catalogue rig, while the corrected ones are nonzero and parallel to X."""
    from .table1 import GOLDEN

    X = Vector([1, 2, -1, 3])
    xs = [Matrix(P) @ X for P in GOLDEN]
    lit = mn.three_view_candidates(GOLDEN[0], xs[0], GOLDEN[1], xs[1], GOLDEN[2], xs[2], printed=True)
    fixed = mn.three_view_candidates(GOLDEN[0], xs[0], GOLDEN[1], xs[1], GOLDEN[2], xs[2])
    nz = [v for v in fixed.values() if not v.is_zero()]
    ok = all(v.is_zero() for v in lit.values()) and nz and all(Matrix.from_rows([v, X]).rank() == 1 for v in nz)
    return Outcome(bool(ok), "every literal printed candidate is the zero vector (no reconstruction)",
                   {"literal_nonzero": sum(1 for v in lit.values() if not v.is_zero()), "corrected_nonzero": len(nz)})


register(claim(
    id="triggs/section-8/minimal-reconstruction", source=_src("§8, Note 3", "C37, C38, D23"), kind="text claim",
    statement="A rank-k k x (k+1) system has the minor vector as unique solution; minimal reconstructions "
              "x^a ~ P^{a[B_i..]} x^{A_i}..: for 2D images of 3D, x^a ~ (eps x_1 P P)(eps x_2 P^{C2}_d) eps^{abcd} "
              "and x^a ~ (eps x_1 P^{C1}_b)(eps x_2 P^{C2}_c)(eps x_3 P^{C2}_d) eps^{abcd}; for matching points "
              "every value of the free indices gives a vector parallel to x^a.",
    check=check_minimal, generate=gen_minimal, default_instances=6, erratum=Erratum(
        printed="x^a ~ (eps_{A1B1C1} x^{A1} P_b^{C1})(eps_{A2B2C2} x^{A2} P_c^{C2})(eps_{A3B3C3} x^{A3} P_d^{C2}) "
                "eps^{abcd}",
        corrected="the last factor is eps_{A3B3C3} x^{A3} P_d^{C3} (a constraint plane of image 3)",
        evidence=minimal_evidence, errata_id="E21 seed 001 §8: the three-view minimal reconstruction's last factor")))


# ---------------------------------------------------------------------------------------------------------------
# §7.8: how many of the four line equations are linearly independent (issue 10 follow-up)
# ---------------------------------------------------------------------------------------------------------------

_PL = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


def _line_forms(P, l) -> dict:
    """For a fixed image line l: the 4 x 6 coefficient matrices, in the Plücker coordinates (a < b), of the four
    contravariant equations l_A P^A_a l^{ab} (b free) and of the four covariant ones l_A P^A_a l_{bc} eps^{abcd}
    (d free)."""
    from ...tensors.epsilon import levi_civita

    w = P.matrix.T @ l
    contra = [[fmpq(0)] * 6 for _ in range(4)]
    cov = [[fmpq(0)] * 6 for _ in range(4)]
    for n, (a, b) in enumerate(_PL):
        # l^{ab} = -l^{ba}: the coordinate (a, b) enters equation b with w_a and equation a with -w_b
        contra[b][n] += w[a]
        contra[a][n] -= w[b]
        for d in range(4):
            s = fmpq(0)
            for x in range(4):
                s += levi_civita(x, a, b, d) * w[x] * 2   # l_{bc} and l_{cb} both occur in the sum
            cov[d][n] += s
    return {"contravariant": Matrix(contra), "covariant": Matrix(cov), "plane": w}


def gen_3d2d_lines(src):
    r = rig(src, 1, ["generic", "any"][src.integer(0, 1)])
    P = r["cameras"][0]
    while True:
        X, Y = world_point(src, [P]), world_point(src, [P])
        l = (P.matrix @ X).cross(P.matrix @ Y)
        if not l.is_zero():
            return {"P": P, "X": X, "Y": Y, "l": l}


def check_3d2d_lines(inst) -> Outcome:
    """Corrected §7.8 count: for a given image line l the four equations (either form) have rank 3 as linear forms
    in the six Plücker coordinates; their common zeros are exactly the Plücker vectors of the lines in the
    pulled-back plane w = l_A P^A_a (the 3-dimensional span of x ^ y for x, y in the plane); restricted to the
    tangent space of the Klein quadric at a line of that plane they have rank 2 (two conditions on a line: the
    lines of a plane have codimension 2 in the 4-dimensional Grassmannian); as forms in l_A for a fixed world
    line they have rank 2 (checked in triggs/section-7.8/3d-to-2d)."""
    P, l, X, Y = inst["P"], inst["l"], inst["X"], inst["Y"]
    f = _line_forms(P, l)
    w = f["plane"]
    ev = {}
    ok = True
    basis = Matrix([list(w)]).nullspace()     # three points spanning the plane w
    plane_lines = [grassmann_coordinates([basis[i], basis[j]]) for i, j in ((0, 1), (0, 2), (1, 2))]
    vecs = [Vector([L[a, b] for a, b in _PL]) for L in plane_lines]
    cov_vecs = [Vector([hodge_dual(L)[a, b] for a, b in _PL]) for L in plane_lines]
    L0 = grassmann_coordinates([X, Y])
    for name in ("contravariant", "covariant"):
        M = f[name]
        if name == "covariant":
            vecs, L0 = cov_vecs, hodge_dual(grassmann_coordinates([X, Y]))
        l0 = Vector([L0[a, b] for a, b in _PL])
        # tangent space of the Klein quadric at l0: {M : l0 ^ M = 0}, the hyperplane q(l0, M) = 0
        q = Vector([l0[5], -l0[4], l0[3], l0[2], -l0[1], l0[0]])
        tangent = Matrix([list(q)]).nullspace()
        ker = M.nullspace()
        ev[name + "_rank"] = M.rank()
        ev[name + "_tangent_rank"] = (M @ Matrix.from_columns(tangent)).rank()
        ok = ok and M.rank() == 3 and Matrix.from_rows(vecs).rank() == 3
        ok = ok and Matrix.from_rows(list(ker) + vecs).rank() == 3 and all((M @ v).is_zero() for v in vecs)
        ok = ok and (M @ l0).is_zero() and ev[name + "_tangent_rank"] == 2
    return Outcome(ok, "" if ok else f"ranks {ev}", ev)


def evidence_3d2d_lines() -> Outcome:
    """The printed 'only two of which are linearly independent for any given image line': for the camera
    [I | 0] and the image line (0, 0, 1) the four equations l_A P^A_a l^{ab} = 0 have rank 3 in l^{ab}."""
    from ...geometry import Camera

    P = Camera(Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]))
    f = _line_forms(P, Vector([0, 0, 1]))
    r1, r2 = f["contravariant"].rank(), f["covariant"].rank()
    return Outcome(r1 == 3 and r2 == 3, f"ranks {r1} (contravariant) and {r2} (covariant), not 2",
                   {"contravariant": f["contravariant"], "covariant": f["covariant"]})


register(claim(
    id="triggs/section-7.8/line-equation-count", source=_src("§7.8", "D22, N23"), kind="text claim",
    statement="Each form (l_A P^A_a l_{bc} eps^{abcd} = 0, or l_A P^A_a l^{ab} = 0) contains four bilinear "
              "equations, only two of which are linearly independent for any given image line.",
    check=check_3d2d_lines, generate=gen_3d2d_lines, default_instances=10,
    erratum=Erratum(
        printed="Each form contains four bilinear equations, only two of which are linearly independent for any "
                "given image line.",
        corrected="For a given image line the four equations have rank 3 as linear forms in the Plücker "
                  "coordinates (they say that the line lies in the plane l_A P^A_a); they impose two independent "
                  "conditions on a line (rank 2 on the tangent space of the Klein quadric), and for a given world "
                  "line they have rank 2 as linear forms in l_A.",
        evidence=evidence_3d2d_lines,
        errata_id="E50 seed 001 §7.8: three of the four line equations are linearly independent, not two")))


# ---------------------------------------------------------------------------------------------------------------
# §7.6 / §7.7: which constraint types exist (planar scenes, 1D cameras)
# ---------------------------------------------------------------------------------------------------------------

def irreducible_patterns(rows_per_image, m: int, columns: int) -> list:
    """Row-count patterns (r_1..r_m) of an irreducible (columns + m)-minor of the basic reconstruction system
    (r_i <= rows_per_image, every r_i >= 2: an image with fewer rows can be eliminated, seed 001 §7)."""
    return [r for r in product(range(rows_per_image + 1), repeat=m) if sum(r) == columns + m and min(r) >= 2]


def gen_types(src):
    return {"seed": src.integer(0, 10 ** 6)}


def check_types(inst) -> Outcome:
    """§7.6: 2D images of a plane (3 columns, 3 rows per image): irreducible minors exist for m = 2 (bilinear) and
    m = 3 (trilinear) only, m = 2..8; §7.7: all-1D cameras in 3D (4 columns, 2 rows): only m = 4 (the scalar
    quadrilinear, one minor); a 2D camera with two 1D cameras: one scalar 7 x 7 minor; and the constraints that
    exist are nontrivial: for a planar rig the 5 x 5 minors of the 6 x 5 two-view system and the (2,2,2) 6 x 6
    minors of the three-view system vanish at a match and not at random points."""
    import random

    planar = {m: irreducible_patterns(3, m, 3) for m in range(2, 9)}
    oned = {m: irreducible_patterns(2, m, 4) for m in range(2, 9)}
    mixed = [r for r in product([3], [0, 1, 2], [0, 1, 2]) if sum(r) == 7 and min(r) >= 2]
    ok = all((len(v) > 0) == (m in (2, 3)) for m, v in planar.items())
    ok = ok and all((len(v) > 0) == (m == 4) for m, v in oned.items()) and oned[4] == [(2, 2, 2, 2)]
    ok = ok and mixed == [(3, 2, 2)]
    r = random.Random(inst["seed"])
    Ps = [Matrix([[r.randint(-6, 6) for _ in range(3)] for _ in range(3)]) for _ in range(3)]
    if any(P.det() == 0 for P in Ps):
        return Outcome(True, "singular planar camera drawn", {}, vacuous=True)
    Xp = Vector([r.randint(-6, 6) for _ in range(3)])
    xs = [P @ Xp for P in Ps]
    rnd = [Vector([r.randint(-6, 6) for _ in range(3)]) for _ in range(3)]

    def system(pts, m):
        rows = []
        for i in range(m):
            for A in range(3):
                rows.append(list(Ps[i].row(A)) + [pts[i][A] if k == i else 0 for k in range(m)])
        return Matrix(rows)
    def minors5(pts):
        S = system(pts, 2)
        return [Matrix([[S[i, j] for j in range(5)] for i in rows]).det() for rows in combinations(range(6), 5)]
    ok = ok and all(v == 0 for v in minors5(xs)) and any(v != 0 for v in minors5(rnd))
    def minors6(pts):
        S = system(pts, 3)
        return [Matrix([[S[i, j] for j in range(6)] for i in rows]).det() for rows in combinations(range(9), 6)
                if all(sum(1 for x in rows if x // 3 == k) == 2 for k in range(3))]
    ok = ok and all(v == 0 for v in minors6(xs))
    rnd3 = minors6(rnd)
    ok = ok and any(v != 0 for v in rnd3)
    return Outcome(ok, "" if ok else "a type count failed", {
        "planar_patterns": {m: [list(p) for p in v] for m, v in planar.items() if v},
        "1d_patterns": {m: [list(p) for p in v] for m, v in oned.items() if v}, "mixed": [list(p) for p in mixed]})


register(claim(
    id="triggs/section-7.6/constraint-types", source=_src("§7.6, §7.7", "N24, N25"), kind="text claim",
    statement="For 2D images of a planar scene there are only bilinear and trilinear matching constraints; with all "
              "cameras 1D the only irreducible constraint is the scalar quadrilinear; one 2D and two 1D cameras "
              "give a scalar trilinear constraint.",
    check=check_types, generate=gen_types, default_instances=6))
