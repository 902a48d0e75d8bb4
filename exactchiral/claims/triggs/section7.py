"""Seed 001 (Triggs) §7 (with §7.9 and §11.1): matching constraints as minors of the reconstruction system, the
three types, the counts of linearly and algebraically independent constraints, linear estimation, and the special
configurations (trifocal plane, centre stratum, collinear centres).

Labels follow ../shared/notes/seed-001-triggs.md (C16-C28, C47-C48, X2-X5).  The paper prints no numeric
constants for the minors; the ones checked here (24, signs) are those of the catalogue (C16), decided exactly.
"""

from __future__ import annotations

from collections import Counter
from itertools import combinations, product

from flint import fmpq

from ...geometry import Camera
from ...numbers import Matrix, Vector
from ...tensors import epipole, fundamental_matrix, is_generic, quadrifocal_tensor, trifocal_tensor
from ...tensors.constraints import (epipolar, point_transfer, quadrilinear_triggs, reconstruction_matrix,
                                   trilinear_529, trilinear_triggs)
from ...tensors.estimation import design_fundamental, design_quadrifocal, design_trifocal
from ...tensors.instances import draw_int, generic_cameras, images, world_point
from ...tensors.matching import component_count
from .._shapes import Parts, direction
from ..base import Outcome, Source, checks

BASIS = [Vector([1 if k == a else 0 for k in range(3)]) for a in range(3)]


def _src(section: str, number: str) -> Source:
    return Source("001", section, number)


def _vec(src, n=3, h=9) -> Vector:
    while True:
        v = Vector([draw_int(src, -h, h) for _ in range(n)])
        if all(x != 0 for x in v):
            return v


def _minor(M: Matrix, rows) -> fmpq:
    return Matrix([[M[i, j] for j in range(M.ncols)] for i in rows]).det()


def gen_rig(m: int):
    def gen(src):
        cams = generic_cameras(src, m)
        return {"cameras": cams, "generic": is_generic(cams)}
    return gen


# ---------------------------------------------------------------------------------------------------------------
# C16: minors = 24 x the bilinear / trilinear / quadrilinear forms, with signs
# ---------------------------------------------------------------------------------------------------------------

@checks("triggs/section-7/minor-constants", _src("§7, §7.1-7.3", "C16"), "text claim", generate=gen_rig(4),
        default_instances=2, weight=0.5)
def check_minor_constants(inst) -> Outcome:
    """The maximal minors of the basic reconstruction system are the matching constraints: det(6x6) = 24 F x x; 7x7 =
    -24 (-1)^{C2+C3} [eps eps G x x x]_{C2C3}; 8x8 = 24 (-1)^{C1+..+C4} [eps^4 x^4 H]_{C1..C4} (constants with I =
    det/24).

    Polynomial identities for the fixed cameras (checked on all basis-vector tuples; the minors are linear in
    each image point): det(6x6) = 24 F_{A1A2} x^{A1} x^{A2}; the 7x7 minor (all of image 1, image 2 without row
    C2, image 3 without C3) = -24 (-1)^{C2+C3} eps eps G x x x; the 8x8 minor (image i without row C_i) =
    24 (-1)^{C1+..+C4} eps^4 x^4 H."""
    cams = inst["cameras"]
    Ft = fundamental_matrix(*cams[:2], convention="triggs")
    G = trifocal_tensor(*cams[:3], convention="triggs")
    H = quadrifocal_tensor(*cams, convention="triggs")
    for a, b in product(BASIS, repeat=2):
        if reconstruction_matrix(cams[:2], [a, b]).det() != 24 * epipolar(Ft, a, b, "triggs"):
            return Outcome(False, "6x6 minor != 24 F x x", {"at": [a, b]})
    for pts in product(BASIS, repeat=3):
        M = reconstruction_matrix(cams[:3], pts)
        R = trilinear_triggs(G, *pts)
        for C2, C3 in product(range(3), repeat=2):
            rows = [0, 1, 2] + [3 + k for k in range(3) if k != C2] + [6 + k for k in range(3) if k != C3]
            if _minor(M, rows) != -24 * (-1) ** (C2 + C3) * R[C2, C3]:
                return Outcome(False, "7x7 minor constant", {"at": list(pts), "C": [C2, C3]})
    for pts in product(BASIS, repeat=4):
        M = reconstruction_matrix(cams, pts)
        R = quadrilinear_triggs(H, *pts)
        for omit in [(0, 0, 0, 0), (1, 2, 0, 1), (2, 2, 1, 0), (0, 1, 2, 2)]:
            rows = [3 * i + k for i, c in enumerate(omit) for k in range(3) if k != c]
            if _minor(M, rows) != 24 * (-1) ** sum(omit) * R[omit]:
                return Outcome(False, "8x8 minor constant", {"at": list(pts), "C": list(omit)})
    return Outcome(True, "constants 24, -24 (-1)^{C2+C3}, 24 (-1)^{sum C} hold identically",
                   {"generic": inst["generic"]})


# ---------------------------------------------------------------------------------------------------------------
# C17: only three types
# ---------------------------------------------------------------------------------------------------------------

def irreducible_patterns(m: int) -> set:
    """Row-count patterns (r_1..r_m), 0 <= r_i <= 3, sum m + 4, with every r_i >= 2 (no image missing, none
    contributing a single row), sorted descending."""
    out = set()
    for r in product(range(4), repeat=m):
        if sum(r) == m + 4 and all(x >= 2 for x in r):
            out.add(tuple(sorted(r, reverse=True)))
    return out


def gen_three_types(src):
    cams = generic_cameras(src, 4)
    X = world_point(src, cams)
    return {"cameras": cams, "points": [_vec(src) for _ in range(4)], "match": images(cams, X)}


@checks("triggs/section-7/three-types", _src("§7", "C17"), "theorem", generate=gen_three_types, default_instances=2,
        weight=0.5)
def check_three_types(inst) -> Outcome:
    """Every minor needs a row from each image and factorises if it takes one row from an image, so the irreducible
    constraints are bilinear (3,3), trilinear (3,2,2) and quadrilinear (2,2,2,2); none for more than 4 images.

    Combinatorics for m = 2..8: the irreducible patterns are (3,3), (3,2,2), (2,2,2,2) and none for m >= 5.
    Numerics (m = 4, all 495 8x8 minors at random image points): a minor with an image missing vanishes, and a
    minor with one row A from image k equals +-x_k^A times the minor of the other images (Laplace, exact)."""
    expected = {2: {(3, 3)}, 3: {(3, 2, 2)}, 4: {(2, 2, 2, 2)}}
    pats = {m: sorted(irreducible_patterns(m)) for m in range(2, 9)}
    for m in range(2, 9):
        if set(pats[m]) != expected.get(m, set()):
            return Outcome(False, f"m = {m}: irreducible patterns {pats[m]}", {"patterns": pats})
    cams, pts = inst["cameras"], inst["points"]
    M = reconstruction_matrix(cams, pts)
    counts = Counter()
    for S in combinations(range(12), 8):
        per = Counter(r // 3 for r in S)
        d = _minor(M, S)
        if len(per) < 4:
            counts["image missing"] += 1
            if d != 0:
                return Outcome(False, f"minor {S} with an image missing is {d}", {})
            continue
        singles = [k for k in range(4) if per[k] == 1]
        if not singles:
            counts["irreducible"] += 1
            continue
        counts["factorises"] += 1
        k = singles[0]
        row = next(r for r in S if r // 3 == k)
        pos = S.index(row)
        others = [i for i in range(4) if i != k]
        sub = reconstruction_matrix([cams[i] for i in others], [pts[i] for i in others])
        sub_rows = [3 * others.index(r // 3) + r % 3 for r in S if r != row]
        expect = (-1) ** (pos + 4 + k) * pts[k][row % 3] * _minor(sub, sub_rows)
        if d != expect:
            return Outcome(False, f"minor {S} does not factor through image {k + 1}", {})
    return Outcome(True, "three irreducible types; all other minors vanish or factorise",
                   {"patterns": {m: [list(p) for p in pats[m]] for m in pats}, "minor_counts": dict(counts)})


# ---------------------------------------------------------------------------------------------------------------
# C19/C23/C26/C27/C15: counts of linearly and algebraically independent constraints
# ---------------------------------------------------------------------------------------------------------------

def _grassmann_form(cams_all, image_ids, pts, S) -> list:
    """Coefficient vector, over the sorted Grassmann coordinates of all images, of the reconstruction minor with
    joint rows S (global joint indices) of the subsystem of ``image_ids``; generalised Laplace expansion along the
    4 camera columns: minor = sum_R (-1)^{sum of positions of R in S} 24 I^R det(x-block of S \\ R)."""
    m = len(cams_all)
    keys = list(combinations(range(3 * m), 4))
    col = {k: n for n, k in enumerate(keys)}
    vec = [fmpq(0)] * len(keys)
    S = list(S)
    for R in combinations(range(len(S)), 4):
        rest = [S[p] for p in range(len(S)) if p not in R]
        X = [[pts[i][r % 3] if r // 3 == i else 0 for i in image_ids] for r in rest]
        d = Matrix(X).det() if X else fmpq(1)
        if d == 0:
            continue
        vec[col[tuple(S[p] for p in R)]] += (-1) ** sum(R) * 24 * d
    return vec


def _forms(cams, pts) -> dict:
    m = len(cams)
    out = {"bilinear": [], "trilinear": [], "quadrilinear": []}
    for i, j in combinations(range(m), 2):
        out["bilinear"].append(_grassmann_form(cams, [i, j], pts, [3 * i + a for a in range(3)] +
                                               [3 * j + a for a in range(3)]))
    for i in range(m):
        for j, k in combinations([x for x in range(m) if x != i], 2):
            for x, y in product(range(3), repeat=2):
                S = sorted([3 * i + a for a in range(3)] + [3 * j + a for a in range(3) if a != x] +
                           [3 * k + a for a in range(3) if a != y])
                out["trilinear"].append(_grassmann_form(cams, sorted([i, j, k]), pts, S))
    for quad in combinations(range(m), 4):
        for omit in product(range(3), repeat=4):
            S = [3 * q + a for q, c in zip(quad, omit) for a in range(3) if a != c]
            out["quadrilinear"].append(_grassmann_form(cams, list(quad), pts, S))
    return out


def _jacobian_rank(cams, match) -> int:
    """Rank of the Jacobian, w.r.t. the 3m image coordinates at a matching tuple, of all (m+4)-minors of the basic
    system (each minor is linear in each x_i, so d/dx_i^A = the minor with x_i replaced by e_A)."""
    m = len(cams)
    rows = []
    for S in combinations(range(3 * m), m + 4):
        row = []
        for i in range(m):
            for a in range(3):
                pts = list(match)
                pts[i] = BASIS[a]
                row.append(_minor(reconstruction_matrix(cams, pts), S))
        rows.append(row)
    return Matrix(rows).rank()


def gen_counts(src):
    cams = generic_cameras(src, 4)
    X = world_point(src, cams)
    return {"cameras": cams, "match": images(cams, X), "generic": is_generic(cams)}


@checks("triggs/section-7/constraint-counts", _src("§7, §7.2, §7.3", "C15, C19, C23, C26, C27"), "text claim",
        generate=gen_counts, default_instances=1, weight=0.3)
def check_counts(inst) -> Outcome:
    """1 / 4 / 16 linearly independent bilinear / trilinear / quadrilinear equations per correspondence; for m = 3, 12
    trilinear + 3 bilinear = 15 linearly independent, 2m - 3 = 3 algebraically; for m = 4, 16 + 48 + 6 = 70 linearly
    independent, 5 algebraically.

    Per correspondence: F, G, H equations of rank 1, 4, 16 in the tensor entries.  As linear forms on the
    Grassmann coordinates at a matching tuple: m = 3, 27 trilinear forms of rank 12, with the 3 bilinear ones 15;
    m = 4, bilinear 6, trilinear 48, quadrilinear 16, all together 70.  Algebraically independent: 2m - 3 = 3
    (m = 3) and 5 (m = 4), the Jacobian rank of all the minors at a match."""
    cams, x = inst["cameras"], inst["match"]
    per = [design_fundamental([x[:2]]).rank(), design_trifocal([x[:3]]).rank(), design_quadrifocal([x]).rank()]
    ev = {"per_correspondence": per}
    if per != [1, 4, 16]:
        return Outcome(False, f"per-correspondence ranks {per}", ev)
    f3 = _forms(cams[:3], x[:3])
    r3 = {"trilinear": Matrix(f3["trilinear"]).rank(), "all": Matrix(f3["bilinear"] + f3["trilinear"]).rank()}
    f4 = _forms(cams, x)
    r4 = {k: Matrix(v).rank() for k, v in f4.items()}
    r4["all"] = Matrix(f4["bilinear"] + f4["trilinear"] + f4["quadrilinear"]).rank()
    ev.update(m3=r3, m4=r4, forms_m4=len(f4["bilinear"] + f4["trilinear"] + f4["quadrilinear"]))
    if r3 != {"trilinear": 12, "all": 15} or r4 != {"bilinear": 6, "trilinear": 48, "quadrilinear": 16, "all": 70}:
        return Outcome(False, f"linear counts m=3 {r3}, m=4 {r4}", ev)
    alg = {m: _jacobian_rank(cams[:m], x[:m]) for m in (2, 3, 4)}
    ev["algebraic"] = alg
    ok = alg == {2: 1, 3: 3, 4: 5}
    return Outcome(ok, "" if ok else f"Jacobian ranks {alg}", ev)


# ---------------------------------------------------------------------------------------------------------------
# §11.1: linear estimation minima; §7.9 component count
# ---------------------------------------------------------------------------------------------------------------

def gen_estimation(src):
    cams = generic_cameras(src, 4)
    return {"cameras": cams, "matches": [images(cams, world_point(src, cams)) for _ in range(8)],
            "generic": is_generic(cams)}


@checks("triggs/section-11.1/linear-estimation", _src("§11.1", "C47"), "text claim", generate=gen_estimation,
        default_instances=3, weight=0.5)
def check_estimation(inst) -> Outcome:
    """Linear estimation needs at least 8 point pairs for F, 7 triples for each trilinear tensor and 6 quadruples for
    the quadrilinear tensor.

    F from 8 pairs (rank 8 of 9; 7 give 7), each G from 7 triples (26 of 27; 6 give 24), H from 6 quadruples
    (80 of 81; 5 give only 70): these are the minimal numbers, and the null space is the true tensor."""
    cams, mt = inst["cameras"], inst["matches"]
    ranks = {"F": [design_fundamental([c[:2] for c in mt[:n]]).rank() for n in (7, 8)],
             "G": [design_trifocal([c[:3] for c in mt[:n]]).rank() for n in (6, 7)],
             "H": [design_quadrifocal(mt[:n]).rank() for n in (5, 6)]}
    ok = ranks == {"F": [7, 8], "G": [24, 26], "H": [70, 80]}
    G = trifocal_tensor(*cams[:3], convention="triggs")
    ok = ok and (design_trifocal([c[:3] for c in mt[:7]]) @ G.flat()).is_zero()
    return Outcome(ok, "" if ok else f"ranks {ranks}", {"ranks": ranks})


def gen_component(src):
    return {"m": draw_int(src, 2, 8)}


@checks("triggs/section-7.9/component-count", _src("§7.9", "C36"), "text claim", generate=gen_component,
        default_instances=7)
def check_component(inst) -> Outcome:
    """C(3m,4) = 81 C(m,4) + 27*3 C(m,3) + 9 C(m,2) + 3 m(m-1): the Grassmann coordinates are exactly the quadrilinear,
    trilinear, bilinear and epipole components.

    C(3m, 4) = 81 C(m,4) + 27*3 C(m,3) + 9 C(m,2) + 3 m(m-1), the Grassmann coordinates split by row pattern
    (1,1,1,1) / (2,1,1) / (2,2) / (3,1) into quadrifocal / trifocal / fundamental / epipole components."""
    m = inst["m"]
    c = component_count(m)
    pat = Counter(tuple(sorted(Counter(a // 3 for a in ix).values())) for ix in combinations(range(3 * m), 4))
    ok = (c["grassmannian"] == c["quadrifocal"] + c["trifocal"] + c["fundamental"] + c["epipole"]
          and pat[(1, 1, 1, 1)] == c["quadrifocal"] and pat[(1, 1, 2)] == c["trifocal"]
          and pat[(2, 2)] == c["fundamental"] and pat[(1, 3)] == c["epipole"])
    return Outcome(ok, "" if ok else f"counts {c}, patterns {dict(pat)}", {"m": m, "counts": c})


# ---------------------------------------------------------------------------------------------------------------
# special configurations
# ---------------------------------------------------------------------------------------------------------------

def _plane_point(src, centres) -> Vector:
    """sum mu_k c_k with every mu_k nonzero: a point of the trifocal plane off the baselines (Triggs §11.1:
    "the points avoid the lines passing between [the centres]")."""
    mu = [draw_int(src, 1, 5) * (1 if draw_int(src, 0, 1) else -1) for _ in centres]
    return sum((c * k for c, k in zip(centres, mu)), Vector([0, 0, 0, 0]))


def gen_trifocal_plane(src):
    cams = generic_cameras(src, 3)
    centres = [P.cramer_center for P in cams]
    while True:
        Ys = [_plane_point(src, centres) for _ in range(3)]
        xs = [P.matrix @ Y for P, Y in zip(cams, Ys)]
        # the hypothesis: the three rays do not meet in one point (basic system of full rank 7)
        if all(not x.is_zero() for x in xs) and reconstruction_matrix(cams, xs).rank() == 7:
            return {"cameras": cams, "world_points": Ys, "points": xs}


@checks("triggs/section-7.2/trifocal-plane", _src("§7.2", "X2"), "text claim", generate=gen_trifocal_plane,
        default_instances=20)
def check_trifocal_plane(inst) -> Outcome:
    """If three image points satisfy the three epipolar constraints but their rays do not meet in one point, the rays
    lie in the trifocal plane: there the epipolar constraints hold and the trilinear ones do not.

    Images of three points of the trifocal plane whose rays do not meet in one point (basic system of rank 7,
    the hypothesis, ensured by the generator): all three epipolar constraints hold, the trilinear constraints
    fail, and each x_i lies on the trifocal line e_j^{(i)} x e_k^{(i)}."""
    cams, xs = inst["cameras"], inst["points"]
    epi = [epipolar(fundamental_matrix(cams[a], cams[b]), xs[a], xs[b]) for a, b in ((0, 1), (0, 2), (1, 2))]
    tri = trilinear_529(trifocal_tensor(*cams), *xs)
    rank = reconstruction_matrix(cams, xs).rank()
    on_lines = all(epipole(image=cams[i], of=cams[j]).cross(epipole(image=cams[i], of=cams[k])).dot(xs[i]) == 0
                   for i, j, k in ((0, 1, 2), (1, 0, 2), (2, 0, 1)))
    ok = all(e == 0 for e in epi) and not tri.is_zero() and rank == 7 and on_lines
    return Outcome(ok, "" if ok else f"epipolar {epi}, trilinear zero {tri.is_zero()}, rank {rank}",
                   {"epipolar": epi, "trilinear": tri, "rank": rank})


def gen_centre_stratum(src):
    cams = generic_cameras(src, 3)
    return {"cameras": cams, "x2": _vec(src)}


@checks("triggs/section-7/centre-stratum", _src("§4, §7.2", "X3"), "text claim", generate=gen_centre_stratum,
        default_instances=20)
def check_centre_stratum(inst) -> Outcome:
    """Triples (e_2^{(1)}, x_2, e_2^{(3)}) satisfy every bilinear and trilinear constraint for any x_2; they are points
    of the lower stratum (centre 2 with lambda_2 = 0), not projections of a world point.

    (e_2^{(1)}, x_2, e_2^{(3)}) with x_2 arbitrary satisfies all three epipolar and all 27 trilinear
    constraints, yet it is not the projection of a world point: the basic system has rank 6 and its null vector
    is (c_2; lambda_1, 0, lambda_3), the centre of camera 2 with lambda_2 = 0 (a lower stratum of FPI)."""
    A, B, C = inst["cameras"]
    xs = [epipole(image=A, of=B), inst["x2"], epipole(image=C, of=B)]
    cams = [A, B, C]
    epi = [epipolar(fundamental_matrix(cams[a], cams[b]), xs[a], xs[b]) for a, b in ((0, 1), (0, 2), (1, 2))]
    tri = [trilinear_529(trifocal_tensor(cams[i], cams[j], cams[k]), xs[i], xs[j], xs[k]).is_zero()
           for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1))]
    M = reconstruction_matrix(cams, xs)
    null = M.nullspace()
    ok = all(e == 0 for e in epi) and all(tri) and M.rank() == 6 and len(null) == 1
    if ok:
        v = null[0]
        ok = v[5] == 0 and Matrix.from_rows([v[0:4], B.cramer_center]).rank() == 1
    return Outcome(ok, "" if ok else f"epipolar {epi}, trilinear {tri}, rank {M.rank()}",
                   {"rank": M.rank(), "null_vector": null[0] if null else None})


def _camera_with_centre(src, c3: Vector) -> Camera:
    while True:
        K = Matrix([[draw_int(src, -6, 6) for _ in range(3)] for _ in range(3)])
        if K.det() != 0:
            Mx = Matrix([[1, 0, 0, -c3[0]], [0, 1, 0, -c3[1]], [0, 0, 1, -c3[2]]])
            return Camera(K @ Mx)


def gen_collinear(src):
    c1, d = _vec(src), _vec(src)
    cs = [c1, c1 + d, c1 + d * 2]
    cams = [_camera_with_centre(src, c) for c in cs]
    while True:
        X = Vector([draw_int(src, -9, 9) for _ in range(3)] + [1])
        xs = [P.matrix @ X for P in cams]
        if all(all(v != 0 for v in x) for x in xs) and Matrix.from_rows([X] + [Vector(list(c) + [1]) for c in cs]
                                                                          ).rank() == 3:
            return {"cameras": cams, "X": X, "points": xs}


def _epipolar_transfer(cams, xs) -> Vector:
    l13 = fundamental_matrix(cams[0], cams[2]) @ xs[0]
    l23 = fundamental_matrix(cams[1], cams[2]) @ xs[1]
    return l13.cross(l23)


def _trilinear_transfer_ok(cams, xs) -> bool:
    T = trifocal_tensor(*cams)
    ts = [point_transfer(T, xs[0], xs[1], i, j) for i, j in ((0, 1), (0, 2), (1, 2))]
    good = [t for t in ts if not t.is_zero()]
    return bool(good) and all(t.cross(xs[2]).is_zero() for t in good)


@checks("triggs/section-11.1/collinear-centres", _src("§11.1", "C48 / X5"), "text claim", generate=gen_collinear,
        default_instances=20)
def check_collinear(inst) -> Outcome:
    """Bilinear (epipolar) transfer breaks down when the optical centres are aligned; trilinear transfer continues to
    work.

    §11.1 (Faugeras-Mourrain): with collinear centres the epipolar transfer (F13 x1) x (F23 x2) is the zero
    vector, while trilinear transfer (5.9) still returns x3."""
    cams, xs = inst["cameras"], inst["points"]
    et = _epipolar_transfer(cams, xs)
    ok = et.is_zero() and _trilinear_transfer_ok(cams, xs)
    return Outcome(ok, "" if ok else f"epipolar transfer {et}", {"epipolar_transfer": et})


def gen_plane_point(src):
    cams = generic_cameras(src, 3)
    centres = [P.cramer_center for P in cams]
    while True:
        Y = _plane_point(src, centres)
        xs = [P.matrix @ Y for P in cams]
        if all(not x.is_zero() for x in xs):
            return {"cameras": cams, "X": Y, "points": xs}


@checks("triggs/section-11.1/trifocal-plane-transfer", _src("§11.1", "C48"), "text claim", generate=gen_plane_point,
        default_instances=20)
def check_plane_point(inst) -> Outcome:
    """Bilinear transfer breaks down when the 3D point lies in the trifocal plane; trilinear transfer continues to work.

    §11.1: for a world point in the trifocal plane the epipolar transfer is the zero vector, trilinear
    transfer returns x3."""
    cams, xs = inst["cameras"], inst["points"]
    et = _epipolar_transfer(cams, xs)
    ok = et.is_zero() and _trilinear_transfer_ok(cams, xs)
    return Outcome(ok, "" if ok else f"epipolar transfer {et}", {"epipolar_transfer": et})


def gen_implication(src):
    """Three generic cameras, a match (x1, x2, x3) and a test point x2' for image 2: the true x2 rescaled, a random
    point of the epipolar line of x1 (its ray meets x1's ray elsewhere), or a point off that line."""
    cams = generic_cameras(src, 3)
    X = world_point(src, cams)
    match = images(cams, X)
    F = fundamental_matrix(cams[0], cams[1])
    line = F.T @ match[0]           # the epipolar line of x1 in image 2: x2^T (F^T x1) = 0
    kind = ("true", "epipolar-line", "off-line")[src.integer(0, 2)]
    while True:
        if kind == "true":
            x2 = match[1] * draw_int(src, 1, 5)
        elif kind == "epipolar-line":
            x2 = line.cross(_vec(src))
        else:
            x2 = _vec(src)
        if not x2.is_zero() and (kind != "off-line" or line.dot(x2) != 0):
            return {"cameras": cams, "X": X, "match": match, "x2_test": x2, "test_kind": kind}


def _system_in_x3(G, x1, x2) -> Matrix:
    """The 9 equations of the image-1 trilinear constraint at (x1, x2) as a 9 x 3 matrix acting on x3."""
    cols = [list(trilinear_triggs(G, x1, x2, e).entries()) for e in BASIS]
    return Matrix([[cols[c][r] for c in range(3)] for r in range(9)])


@checks("triggs/section-7.2/trilinear-implies-matching", _src("§7.2", "C24"), "text claim", generate=gen_implication,
        default_instances=20, directions={"if": 5, "only_if": 5})
def check_implication(inst) -> Outcome:
    """The image-1 trilinear constraint alone implies that the three rays meet: for fixed (x1, x2) its equations in x3
    have rank 2 (solution P3 X) at a match and rank 3 otherwise.

    §7.2: the image-1 trilinear constraint alone forces matching, both directions on the test pair (x1, x2'):
    when the rays of x1 and x2' meet (x2' on the epipolar line of x1, decided by F), the 9 equations, linear in x3,
    have rank 2 and their solution is the image in view 3 of the point where the rays meet (reconstructed from the
    basic system of views 1-2); otherwise they have rank 3 (only x3 = 0)."""
    cams, x1, x2 = inst["cameras"], inst["match"][0], inst["x2_test"]
    G = trifocal_tensor(*cams, convention="triggs")
    S = _system_in_x3(G, x1, x2)
    meet = epipolar(fundamental_matrix(cams[0], cams[1]), x1, x2) == 0
    parts = Parts({"rank": S.rank(), "test_kind": inst["test_kind"]})
    if meet:
        Y = Matrix.from_rows([r[:4] for r in reconstruction_matrix(cams[:2], [x1, x2]).nullspace()])
        sol = S.nullspace()
        parts.add("rank 2 where the rays meet", S.rank() == 2 and len(sol) == 1)
        parts.add("the solution is the third image of the meeting point", len(sol) == 1 and Y.nrows == 1
                  and sol[0].cross(cams[2].matrix @ Y.row(0)).is_zero())
    else:
        parts.add("rank 3 where the rays do not meet", S.rank() == 3)
    return parts.outcome(direction(meet), rays_meet=meet)
