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
from ...tensors.epsilon import skew
from ...tensors.joint_image import JointImage
from .._shapes import Parts, direction
from ..base import Erratum, Outcome, checks
from ._common import GOLDEN, _src, invertible, rig, vec, world_point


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


@checks("triggs/section-7.6/plane-homographies", _src("§7.6", "C32, D20, D11 (plane)"), "text claim",
        generate=gen_plane, default_instances=6)
def check_plane(inst) -> Outcome:
    """For 2D images of a plane p_a x^a = 0: I^{alpha beta gamma} = (1/3!) P_A P_B P_C eps^{ABC} ~ (1/4!) p_a P_b P_c
    P_d eps^{abcd}; bilinear and trilinear planar constraints; the homography H_{A1}^{A2} = p_a eps_{A1B1C1} P^{B1}_b
    P^{C1}_c P^{A2}_d eps^{abcd} maps x_1 to x_2, and H_{A2}^{A1} H_{A3}^{A2} ~ H_{A3}^{A1}.

    C32 (§7.6): the plane Grassmannian (1/3!) P_A P_B P_C eps^{ABC} is proportional to (1/4!) p_a P P P eps^{abcd}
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


# ---------------------------------------------------------------------------------------------------------------
# §7.7 1D cameras
# ---------------------------------------------------------------------------------------------------------------

def _cam(src, rows, cols=4):
    while True:
        M = Matrix([[draw_int(src, -6, 6) for _ in range(cols)] for _ in range(rows)])
        if M.rank() == rows:
            return M


def gen_1d(src):
    """Four 1D cameras, a 2D camera with two 1D cameras, a world point X that is no centre of any of them, and
    random image points for both rigs."""
    cams = [_cam(src, 2) for _ in range(4)]
    mixed = [_cam(src, 3), _cam(src, 2), _cam(src, 2)]
    while True:
        X = vec(src, 4, 6)
        if all(not (M @ X).is_zero() for M in cams + mixed):
            break
    return {"cameras": cams, "mixed": mixed, "X": X, "random": [vec(src, 2, 6) for _ in range(4)],
            "random_mixed": [vec(src, 3, 6), vec(src, 2, 6), vec(src, 2, 6)]}


@checks("triggs/section-7.7/1d-cameras", _src("§7.7", "C33, D21, N25"), "text claim", generate=gen_1d,
        default_instances=8)
def check_1d(inst) -> Outcome:
    """With 1D cameras, constraints needing three rows of a 1D image disappear: for all-1D rigs the only irreducible
    constraint is the scalar quadrilinear 0 = H_{A1A2A3A4} x x x x = (eps x P)(eps x P)(eps x P)(eps x P) eps^{abcd}
    (the four pulled-back planes meet); a 2D and two 1D cameras give a scalar trilinear constraint.

    C33 (§7.7): four 1D cameras: the four pulled-back planes of matching points are dependent (the scalar
    quadrilinear vanishes) and random points give a nonzero value; with the natural H_{A1..A4} = eps..eps I (the
    paper leaves H undefined), H x x x x = det(planes)/24; one 2D and two 1D cameras: the 7x7 basic determinant (a
    scalar trilinear) vanishes at matches only; the irreducible row patterns for all-1D rigs exist only for m = 4
    (2m = m + 4), so m <= 3 1D cameras give no constraint."""
    cams, X = inst["cameras"], inst["X"]
    xs = [M @ X for M in cams]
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
    ok = ok and (rndm != 0) == (not _mixed_match(mixed, inst["random_mixed"]))
    return Outcome(ok, "" if ok else "a 1D statement failed", {"random_quadrilinear": rnd,
                                                              "random_mixed_trilinear": rndm})


def _mixed_match(cams, pts) -> bool:
    """Whether the ray of the 2D point and the planes of the two 1D points meet in a world point, decided apart
    from the 7x7 determinant: the planes restricted to the ray (a 2-dimensional null space) have rank < 2."""
    ray = (skew(pts[0]) @ cams[0]).nullspace()
    planes = [lc.pulled_back_plane_1d(M, x) for M, x in zip(cams[1:], pts[1:])]
    return Matrix([[p.dot(r) for r in ray] for p in planes]).rank() < len(ray)


# ---------------------------------------------------------------------------------------------------------------
# §7.8 3D-to-2D
# ---------------------------------------------------------------------------------------------------------------

def _camera_and_line(src) -> tuple:
    """(P, X, Y, l): the camera of a one-camera rig (generic or any) and two world points X, Y with distinct images,
    l = P X x P Y the image of the line XY."""
    r = rig(src, 1, ["generic", "any"][src.integer(0, 1)])
    P = r["cameras"][0]
    while True:
        X, Y = world_point(src, [P]), world_point(src, [P])
        l = (P.matrix @ X).cross(P.matrix @ Y)
        if not l.is_zero():
            return P, X, Y, l


def gen_3d2d(src):
    """A camera, two world points X, Y with distinct images, a test image point x (P X rescaled, or random) and a
    test image line l (the image of the line XY rescaled, or random), each case in about half the draws."""
    P, X, Y, line = _camera_and_line(src)
    x = P.matrix @ X * draw_int(src, 1, 5) if src.boolean() else vec(src)
    l = line * draw_int(src, 1, 5) if src.boolean() else vec(src)
    return {"P": P, "X": X, "Y": Y, "x": x, "l": l}


@checks("triggs/section-7.8/3d-to-2d", _src("§7.8", "C34, D22, N23"), "text claim", generate=gen_3d2d,
        default_instances=10, directions={"if": 2, "only_if": 2})
def check_3d2d(inst) -> Outcome:
    """x^{[A} P^{B]}_a x^a = 0 <=> eps_{ABC} x^A P^B_a x^a = 0 (three bilinear equations, two independent); a world line
    and a corresponding image line satisfy l_A P^A_{[a} l_{bc]} = 0 <=> l_A P^A_a l_{bc} eps^{abcd} = 0, or dually l_A
    P^A_a l^{ab} = 0 (four equations, two linearly independent); for l^{ab} ~ x^{[a} y^{b]} they reduce to l_A P^A_a x^a
    = l_A P^A_a y^a = 0.

    C34 (§7.8): x^{[A} P^{B]} X = 0 iff eps_{ABC} x^A P^B X = 0 iff x ~ P X (both directions); its three
    equations have rank 2 (as linear forms in X, and in x); an image line l through the images of X and Y and the
    world line: l_A P^A_a l_{bc} eps^{abcd} = 0 and l_A P^A_a l^{ab} = 0 (with l_{bc} = (1/2) eps l^{de}); four
    equations of rank 2 as forms in l_A; for l^{ab} ~ x^{[a} y^{b]} they reduce to l P x = l P y = 0; a line not
    through the images fails."""
    P, X, Y = inst["P"], inst["X"], inst["Y"]
    x = P.matrix @ X
    parts = Parts()
    parts.add("eps_{ABC} x^A P^B X = 0 at x = P X", w2i.point_residual(P, x, X).is_zero())
    parts.add("x^{[A} P^{B]} X = 0 at x = P X", _wedge_zero(x, P.matrix @ X))
    xr = inst["x"]
    on = Matrix.from_rows([xr, x]).rank() == 1
    parts.add("the test point: eps form = 0 iff x ~ P X", w2i.point_residual(P, xr, X).is_zero() == on)
    parts.add("the test point: wedge form = 0 iff x ~ P X", _wedge_zero(xr, P.matrix @ X) == on)
    parts.add("three equations of rank 2 (in X and in x)", (skew(x) @ P.matrix).rank() == 2
              and skew(P.matrix @ X).rank() == 2)
    l = x.cross(P.matrix @ Y)
    Lup = grassmann_coordinates([X, Y])
    Llow = hodge_dual(Lup)
    parts.add("l_A P^A_a l^{ab} = 0 and l_A P^A_a l_{bc} eps^{abcd} = 0 for the image line",
              w2i.line_residual_contravariant(P, l, Lup).is_zero()
              and w2i.line_residual_covariant(P, l, Llow).is_zero())
    pi = P.matrix.T @ l
    parts.add("l P x = l P y = 0", pi.dot(X) == 0 and pi.dot(Y) == 0)
    # four equations as linear forms in l_A: the 4x3 matrix (P^A_a L^{ab}) over (b, A) has rank 2
    M = Matrix([[sum((P.matrix[A, a] * Lup[a, b] for a in range(4)), fmpq(0)) for A in range(3)] for b in range(4)])
    parts.add("rank 2 as forms in l_A", M.rank() == 2)
    lr = inst["l"]
    parts.add("the test line satisfies them iff it is the image line",
              w2i.line_residual_contravariant(P, lr, Lup).is_zero() == lr.cross(l).is_zero())
    return parts.outcome(direction(on), line_forms_rank=M.rank(), test_point_is_image=on)


def _wedge_zero(x, y) -> bool:
    """x^{[A} y^{B]} = 0 for every pair (A, B)."""
    return all(x[A] * y[B] == x[B] * y[A] for A in range(3) for B in range(3))


# ---------------------------------------------------------------------------------------------------------------
# §8 minimal reconstruction
# ---------------------------------------------------------------------------------------------------------------

def gen_minimal(src):
    """Three cameras, a world point, a point x2' of image 2 off the epipolar line of x1 (a non-match), a random
    3 x 4 system of rank 3 and a random extra row."""
    r = rig(src, 3, ["generic", "scaled"][src.integer(0, 1)])
    cams = r["cameras"]
    X = world_point(src, cams)
    F = JointImage(cams).fundamental(0, 1)
    while True:
        bad = vec(src)
        if (cams[0].matrix @ X).dot(F @ bad) != 0:
            break
    while True:
        A = Matrix([[draw_int(src, -5, 5) for _ in range(4)] for _ in range(3)])
        if A.rank() == 3:
            break
    return {"cameras": cams, "X": X, "x2_bad": bad, "A": A, "extra": vec(src, 4, 5), "kind": r["kind"]}


def _parallel_candidates(cands: dict, X) -> tuple:
    """(the nonzero candidate vectors, whether there is one and all are parallel to X)."""
    nz = [c for c in cands.values() if not c.is_zero()]
    return nz, bool(nz) and all(Matrix.from_rows([c, X]).rank() == 1 for c in nz)


def printed_minimal(inst) -> Outcome:
    """x^a ~ (eps_{A1B1C1} x^{A1} P_b^{C1})(eps_{A2B2C2} x^{A2} P_c^{C2})(eps_{A3B3C3} x^{A3} P_d^{C2}) eps^{abcd}

    As printed (last factor eps_{A3B3C3} x^{A3} P_d^{C2}, read literally): at the match of the instance some
    three-view candidate is nonzero and every nonzero one is parallel to X.  Read literally the formula never
    involves image 3's camera and contracts the symmetric sum_{C2} (eps x_2)_{B2 C2} P^{C2}_c P^{C2}_d with
    eps^{abcd}."""
    cams, X = inst["cameras"], inst["X"]
    xs = [Matrix(P.matrix if hasattr(P, "matrix") else P) @ X for P in cams]
    lit = mn.three_view_candidates(cams[0], xs[0], cams[1], xs[1], cams[2], xs[2], printed=True)
    nz, ok = _parallel_candidates(lit, X)
    return Outcome(ok, f"{len(nz)} of {len(lit)} printed candidates nonzero" + ("" if ok else ": no reconstruction"),
                   {"printed_nonzero": len(nz)})


MINIMAL_WITNESS = {"cameras": GOLDEN, "X": Vector([1, 2, -1, 3]), "kind": "golden (catalogue X1)"}


@checks("triggs/section-8/minimal-reconstruction", _src("§8, Note 3", "C37, C38, D23"), "text claim",
        generate=gen_minimal, default_instances=6,
        erratum=Erratum(corrected="the last factor is eps_{A3B3C3} x^{A3} P_d^{C3} (a constraint plane of image 3)",
                        errata_id="E21 seed 001 §8: the three-view minimal reconstruction's last factor", kind="typo",
                        printed_check=printed_minimal, witness=MINIMAL_WITNESS))
def check_minimal(inst) -> Outcome:
    """A rank-k k x (k+1) system has the minor vector as unique solution; minimal reconstructions x^a ~ P^{a[B_i..]}
    x^{A_i}..: for 2D images of 3D, x^a ~ (eps x_1 P P)(eps x_2 P^{C2}_d) eps^{abcd} and x^a ~ (eps x_1 P^{C1}_b)(eps
    x_2 P^{C2}_c)(eps x_3 P^{C2}_d) eps^{abcd}; for matching points every value of the free indices gives a vector
    parallel to x^a.

    C37, C38 (§8, Note 3): the signed-minor vector of a rank-k k x (k+1) system solves it (det[r; A] = r.v), an
    extra row keeps a solution iff it is orthogonal to the minor vector; every nonzero two-view (free B_2) and
    three-view (free B_1B_2B_3, last factor P^{C3}) candidate is parallel to X for matching points; for a
    non-matching pair the two-view candidates are not all parallel; P^{a[alpha_1 alpha_2 alpha_3]} of three camera
    rows is the point where the three row planes meet; the projected candidate P^{C_l} x^a is proportional to
    x^{C_l} only at a match."""
    A, cams, X = inst["A"], inst["cameras"], inst["X"]
    parts = Parts({"kind": inst["kind"]})
    v = mn.minor_vector(A)
    parts.add("the minor vector solves the rank-3 system", (A @ v).is_zero() and not v.is_zero())
    e = inst["extra"]
    parts.add("det[r; A] = r.v", Matrix.from_rows([e] + list(A.rows())).det() == e.dot(v))
    parts.add("a dependent extra row keeps a solution",
              mn.solvable_by_minors(Matrix.from_rows(list(A.rows()) + [A.row(0) * 2 + A.row(1)])))
    parts.add("an extra row keeps a solution iff it is orthogonal to the minor vector",
              mn.solvable_by_minors(Matrix.from_rows(list(A.rows()) + [e])) == (e.dot(v) == 0))
    xs = [P.matrix @ X for P in cams]
    nz2, ok2 = _parallel_candidates(mn.two_view_candidates(cams[0], xs[0], cams[1], xs[1]), X)
    parts.add("the two-view candidates are parallel to X", ok2)
    nz3, ok3 = _parallel_candidates(mn.three_view_candidates(cams[0], xs[0], cams[1], xs[1], cams[2], xs[2]), X)
    parts.add("the three-view candidates are parallel to X", ok3)
    bad = mn.two_view_candidates(cams[0], xs[0], cams[1], inst["x2_bad"])
    nzb = [c for c in bad.values() if not c.is_zero()]
    parts.add("at a non-match the two-view candidates are not all parallel", bool(nzb)
              and Matrix.from_rows(nzb).rank() >= 2)
    rows = [cams[0].matrix.row(0), cams[1].matrix.row(1), cams[2].matrix.row(2)]
    pt = mn.minimal_tensor(rows)
    parts.add("P^{a[alpha_1 alpha_2 alpha_3]} is the meet of the three row planes",
              all(r.dot(pt) == 0 for r in rows) and not pt.is_zero())
    parts.add("the projected candidate is proportional to x_3", bool(nz2) and (cams[2].matrix @ nz2[0]).cross(
        xs[2]).is_zero())
    return parts.outcome(nonzero_two_view=len(nz2), nonzero_three_view=len(nz3),
                         nonmatch_candidate_rank=Matrix.from_rows(nzb).rank() if nzb else 0)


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
    P, X, Y, l = _camera_and_line(src)
    return {"P": P, "X": X, "Y": Y, "l": l}


def printed_3d2d_lines(inst) -> Outcome:
    """Each form contains four bilinear equations, only two of which are linearly independent for any given image line.

    As printed: for the instance's image line each form's four equations have rank 2 (only two linearly
    independent) as linear forms in the line coordinates l^{ab} / l_{ab}."""
    f = _line_forms(inst["P"], inst["l"])
    r1, r2 = f["contravariant"].rank(), f["covariant"].rank()
    return Outcome(r1 == r2 == 2, f"ranks {r1} (contravariant) and {r2} (covariant)",
                   {"contravariant": f["contravariant"], "covariant": f["covariant"]})


def line_count_witness() -> dict:
    """The camera [I | 0] and the image line (0, 0, 1) of the world line through (1, 0, 0, 1) and (0, 1, 0, 1)."""
    from ...geometry import Camera

    P = Camera(Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]))
    X, Y = Vector([1, 0, 0, 1]), Vector([0, 1, 0, 1])
    return {"P": P, "X": X, "Y": Y, "l": (P.matrix @ X).cross(P.matrix @ Y)}


def evidence_3d2d_lines() -> Outcome:
    """The printed 'only two of which are linearly independent for any given image line' fails on the witness:
    for the camera [I | 0] and the image line (0, 0, 1) the four equations have rank 3, not 2."""
    out = printed_3d2d_lines(line_count_witness())
    return Outcome(not out.ok, out.detail + ", not 2", out.evidence)


@checks("triggs/section-7.8/line-equation-count", _src("§7.8", "D22, N23"), "text claim", generate=gen_3d2d_lines,
        default_instances=10,
        erratum=Erratum(
            corrected="For a given image line the four equations have rank 3 as linear forms in the Plücker "
                      "coordinates (they say that the line lies in the plane l_A P^A_a); they impose two independent "
                      "conditions on a line (rank 2 on the tangent space of the Klein quadric), and for a given world "
                      "line they have rank 2 as linear forms in l_A.",
            errata_id="E50 seed 001 §7.8: three of the four line equations are linearly independent, not two",
            kind="reading", printed_check=printed_3d2d_lines, witness=line_count_witness))
def check_3d2d_lines(inst) -> Outcome:
    """Each form (l_A P^A_a l_{bc} eps^{abcd} = 0, or l_A P^A_a l^{ab} = 0) contains four bilinear equations, only two
    of which are linearly independent for any given image line.

    Corrected §7.8 count: for a given image line l the four equations (either form) have rank 3 as linear forms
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


# ---------------------------------------------------------------------------------------------------------------
# §7.6 / §7.7: which constraint types exist (planar scenes, 1D cameras)
# ---------------------------------------------------------------------------------------------------------------

def irreducible_patterns(rows_per_image, m: int, columns: int) -> list:
    """Row-count patterns (r_1..r_m) of an irreducible (columns + m)-minor of the basic reconstruction system
    (r_i <= rows_per_image, every r_i >= 2: an image with fewer rows can be eliminated, seed 001 §7)."""
    return [r for r in product(range(rows_per_image + 1), repeat=m) if sum(r) == columns + m and min(r) >= 2]


def gen_types(src):
    """Three nonsingular planar cameras (3 x 3), a point of the plane and three random image points."""
    return {"planar_cameras": [invertible(src, 3, 6) for _ in range(3)], "plane_point": vec(src, 3, 6),
            "random": [vec(src, 3, 6) for _ in range(3)]}


@checks("triggs/section-7.6/constraint-types", _src("§7.6, §7.7", "N24, N25"), "text claim", generate=gen_types,
        default_instances=6)
def check_types(inst) -> Outcome:
    """For 2D images of a planar scene there are only bilinear and trilinear matching constraints; with all cameras 1D
    the only irreducible constraint is the scalar quadrilinear; one 2D and two 1D cameras give a scalar trilinear
    constraint.

    §7.6: 2D images of a plane (3 columns, 3 rows per image): irreducible minors exist for m = 2 (bilinear) and
    m = 3 (trilinear) only, m = 2..8; §7.7: all-1D cameras in 3D (4 columns, 2 rows): only m = 4 (the scalar
    quadrilinear, one minor); a 2D camera with two 1D cameras: one scalar 7 x 7 minor; and the constraints that
    exist are nontrivial: for a planar rig the 5 x 5 minors of the 6 x 5 two-view system and the (2,2,2) 6 x 6
    minors of the three-view system vanish at a match and not at random points."""
    planar = {m: irreducible_patterns(3, m, 3) for m in range(2, 9)}
    oned = {m: irreducible_patterns(2, m, 4) for m in range(2, 9)}
    mixed = [r for r in product([3], [0, 1, 2], [0, 1, 2]) if sum(r) == 7 and min(r) >= 2]
    ok = all((len(v) > 0) == (m in (2, 3)) for m, v in planar.items())
    ok = ok and all((len(v) > 0) == (m == 4) for m, v in oned.items()) and oned[4] == [(2, 2, 2, 2)]
    ok = ok and mixed == [(3, 2, 2)]
    Ps = inst["planar_cameras"]
    xs = [P @ inst["plane_point"] for P in Ps]
    rnd = inst["random"]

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


