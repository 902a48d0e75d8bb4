"""Seed 002 (Hartley & Mundy) Part IV, §4:1-4:11: cheirality, quasi-affine maps, realizations of epipolar
configurations, the cheiral inequalities, orientation, visibility, and cheiral sequences; plus the claims linking
them to seed 000 §5 (the chiral domain paper re-derives much of Part IV).

Instances are true scenes (cameras facing a common point, points in front; extra points behind one or both
cameras) seen through random projective frames with det of both signs, random signs and scales of cameras and
points, and frames whose plane at infinity passes through (or within 2^-k of) a scene point or a camera centre.
Every LP answer is certified by :func:`exactchiral.cones.certificates.check_feasibility` / ``check_lp`` against
the question rebuilt from the instance, and every "strong realization" answer by the Fraction-only
:func:`exactchiral.chirality.certify.check_yes`.
"""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...floating import hartley as fl
from ...chirality import certify
from ...chirality import cheiral_sequences as cs
from ...chirality import hartley as hm
from ...chirality import realizations as rz
from ...chirality.cheiral import theorem_6_systems
from ...chirality.domain import decide_definition_1
from ...chirality.hartley_scenes import (planar_scene, projective_frame, real_camera, true_scene,
                                        weak_realization)
from ...chirality.reconstruction import Reconstruction, sign_reconstruction
from ...cones import feasible
from ...cones.certificates import check_feasibility, check_lp
from ...errors import PointError
from ...geometry import Arrangement, Camera
from ...numbers import Matrix, Vector, projectively_equal, sign
from ...tensors import fundamental_matrix
from ...tensors.estimation import EstimationError, estimate_fundamental
from ...optional import optional_module
from ..base import Erratum, FloatOutcome, Outcome, Source, claim, register


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _certified(question: dict, res) -> bool:
    q = {k: v for k, v in question.items() if k in ("strict", "nonstrict", "equal", "strict_rhs", "nonstrict_rhs",
                                                   "equal_rhs", "n")}
    return check_feasibility(q, res)


def _rand_camera(src, height=6, det_sign=None, infinite=False) -> Camera:
    if not infinite:
        return gen.camera(src, height, det_sign=det_sign)
    while True:  # det M = 0, rank 3
        a, b = gen.integer_vector(src, 3, height), gen.integer_vector(src, 3, height)
        la, lb = src.integer(-3, 3), src.integer(-3, 3)
        rows = [list(a) + [src.integer(-height, height)], list(b) + [src.integer(-height, height)],
                list(a * la + b * lb) + [src.integer(-height, height)]]
        M = Matrix(rows)
        if M.rank() == 3:
            return Camera(M)


def _rand_point4(src, kind=None, cam=None) -> Vector:
    kind = kind or src.choice(("finite", "finite", "finite", "infinity"))
    if kind == "infinity":
        return Vector(list(gen.integer_vector(src, 3, 8)) + [0])
    v = gen.integer_vector(src, 3, 8, nonzero=False)
    return Vector(list(v) + [1]) * src.choice((-3, -1, fmpq(1, 2), 1, 2))


# =================================================================================================================
# §4:2 and §4:4: chi, normalised cameras, the signed centre
# =================================================================================================================

def gen_camera_point(src) -> dict:
    infinite = src.integer(0, 5) == 0
    P = _rand_camera(src, det_sign=src.choice((1, -1)), infinite=infinite)
    while True:
        x = _rand_point4(src)
        if hm.camera_w(P, x) != 0:
            break
    return {"P": P, "x": x, "k": src.choice((-3, -1, fmpq(1, 2), 2, 5)), "lam": src.choice((-4, -1, fmpq(1, 3), 7))}


def check_definition_4_1(inst) -> Outcome:
    """Definition 4.1: P normalised iff det M > 0; -P is normalised when det M < 0; with the convention, [I | 0]
    sees points with z > 0 in front; and 'in front' (w > 0 for normalised P, x^) agrees with seed 000's depth."""
    P, x = inst["P"], inst["x"]
    if P.det_G == 0 or x[3] == 0:
        return Outcome(True, "camera or point at infinity", vacuous=True)
    Pn = hm.normalized(P)
    ok = hm.is_normalized(Pn) and (Pn.matrix == P.matrix or Pn.matrix == -P.matrix)
    front = hm.in_front(x, P)
    ok = ok and front == (P.depth_sign(x) > 0)
    I0 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    z = x[2] / x[3]
    if z != 0:
        ok = ok and hm.in_front(x, I0) == (z > 0)
    return Outcome(ok, "", {"front": front})


def check_definition_4_2(inst) -> Outcome:
    """Definition 4.2 and the text after Prop. 4.3: chi(x; P) = (det M)^{1/3} t / w is unchanged by x -> lam x and
    P -> k P (checked on chi^3 = det M t^3 / w^3 exactly); chi ≐ t det M / w; chi = 0 on the plane at infinity
    and for a camera at infinity; for normalised P and x = x^, chi ≐ w."""
    P, x, k, lam = inst["P"], inst["x"], inst["k"], inst["lam"]
    c3 = hm.chi_cubed(x, P)
    ok = c3 == hm.chi_cubed(x * lam, P) == hm.chi_cubed(x, Camera(P.matrix * k))
    ok = ok and sign(c3) == sign(x[3] * P.det_G / hm.camera_w(P, x)) == hm.chi_sign(x, P)
    if x[3] == 0 or P.det_G == 0:
        ok = ok and c3 == 0
    elif P.det_G > 0:
        ok = ok and sign(c3) == sign(hm.camera_w(P, x / x[3]))
    return Outcome(ok, "", {"chi_cubed": c3})


def check_proposition_4_3(inst) -> Outcome:
    """Prop. 4.3: x (finite, camera finite) lies in front of P (Definition 4.1, decided on the normalised camera)
    iff chi(x; P) > 0; on the principal plane chi is infinite (an error is raised)."""
    P, x = inst["P"], inst["x"]
    if P.det_G == 0 or x[3] == 0:
        return Outcome(True, "front/back undefined (chi = 0)", vacuous=True)
    ok = hm.in_front(x, P) == (hm.chi_sign(x, P) > 0)
    on_plane = gen._finite_point_on_plane(gen.RandomSource(7), P.principal_plane, 5)
    if on_plane is not None:
        try:
            hm.chi_sign(on_plane, P)
            ok = False
        except PointError:
            pass
    return Outcome(ok, "")


def float_chi(inst):
    P, x = inst["P"], inst["x"]
    got = fl.chi_sign(x.to_numpy(), P.to_numpy())
    exact = hm.chi_sign(x, P)
    return FloatOutcome(got == exact, f"float chi sign {got}, exact {exact}")


def gen_signed_centre(src) -> dict:
    inst = gen_camera_point(src)
    inst["v"] = gen.integer_vector(src, 4, 6, nonzero=False)
    inst["H"] = gen.homography(src, height=4, det_sign=src.choice((1, -1)))
    return inst


def check_definition_4_8(inst) -> Outcome:
    """Definition 4.8: c_i = (-1)^i det P^(i); det(P / v^T) = v^T c_P for every v; P c_P = 0; c_4 = det M; it
    equals seed 000's Cramer centre; c_{-P} = -c_P."""
    P, v = inst["P"], inst["v"]
    c = hm.signed_centre(P)
    ok = hm.augmented_det(P, v) == v.dot(c) and (P.matrix @ c).is_zero() and c[3] == P.det_G
    ok = ok and c == P.cramer_center and hm.signed_centre(Camera(-P.matrix)) == -c
    ok = ok and all(hm.augmented_det(P, P.row(i)) == 0 for i in range(3))
    return Outcome(ok, "", {"c_P": c})


def check_equation_4_1(inst) -> Outcome:
    """(4.1): chi(x; P) ≐ (e_4^T x)(e_4^T c_P) / w."""
    P, x = inst["P"], inst["x"]
    c = hm.signed_centre(P)
    pred = sign(x[3] * c[3] * hm.camera_w(P, x))
    return Outcome(pred == hm.chi_sign(x, P) == sign(hm.chi_value(x, P)), "")


def check_equation_4_2(inst) -> Outcome:
    """(4.2): c_{P H^{-1}} = H c_P det H^{-1}, exactly (not only up to scale)."""
    P, H = inst["P"], inst["H"]
    lhs = hm.signed_centre(Camera(P.matrix @ H.inverse()))
    rhs = (H @ hm.signed_centre(P)) / H.det()
    return Outcome(lhs == rhs, "", {"c": lhs})


def check_equation_4_3(inst) -> Outcome:
    """(4.3): chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c_P) / w, delta = sign det H, w = (P x)_3 unchanged."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    P2 = Camera(P.matrix @ H.inverse())
    ok = hm.camera_w(P2, H @ x) == hm.camera_w(P, x)
    ok = ok and hm.chi_sign(H @ x, P2) == hm.predicted_cheirality(H, x, P)
    return Outcome(ok, "")


def check_equation_4_2_link(inst) -> Outcome:
    """Link: (4.2) is seed 000 Lemma 4 (2) for finite cameras: with c_A the normalised centre and c_P = det(M) c_A,
    the normalised centre of A H^{-1} is H c_A / (h^T c_A), and A H^{-1} is finite iff h^T c_A != 0."""
    P, H = inst["P"], inst["H"]
    if P.det_G == 0:
        return Outcome(True, "camera at infinity: Lemma 4 assumes finite cameras", vacuous=True)
    h = H.row(3)
    cA = P.center
    P2 = Camera(P.matrix @ H.inverse())
    if h.dot(cA) == 0:
        return Outcome(P2.det_G == 0, "")
    return Outcome(P2.det_G != 0 and P2.center == (H @ cA) / h.dot(cA), "")


# =================================================================================================================
# §4:3 quasi-affine maps
# =================================================================================================================

def _hull_plane_point(src, pts) -> Vector:
    lam = [fmpq(src.integer(1, 5)) for _ in pts]
    s = sum(lam)
    return sum((p * (l / s) for p, l in zip(pts, lam)), Vector([0] * len(pts[0])))


def gen_quasi_affine(src) -> dict:
    """n in {1, 2, 3}, N points of R^n, H whose plane at infinity passes through a hull point (not q.a.), through
    a point of B (B meets pi_inf), within 2^-k of a point, or random."""
    n = src.choice((1, 2, 2, 3, 3))
    N = src.integer(1, 7)
    pts = [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1]) for _ in range(N)]
    mode = src.choice(("random", "random", "hull", "point", "near", "outside"))
    if mode == "random":
        H = gen.invertible_matrix(src, n + 1, 4, det_sign=src.choice((1, -1)))
    else:
        target = {"hull": lambda: _hull_plane_point(src, pts), "point": lambda: src.choice(pts),
                  "near": lambda: src.choice(pts), "outside": lambda: Vector(
                      list(gen.integer_vector(src, n, 9)) + [1])}[mode]()
        while True:
            h = list(gen.integer_vector(src, n + 1, 5))
            k = src.integer(0, n - 1) if any(target[i] != 0 for i in range(n)) else n
            if target[k] == 0:
                k = n
            h[k] = 0
            h[k] = -Vector(h).dot(target) / target[k]
            h = Vector(h)
            if mode == "near":
                h = h + Vector([0] * n + [fmpq(1, 2 ** src.integer(20, 40))])
            if h.is_zero():
                continue
            rows = [list(gen.integer_vector(src, n + 1, 4, nonzero=False)) for _ in range(n)] + [list(h)]
            H = Matrix(rows)
            if H.det() != 0:
                break
    return {"H": H, "points": pts, "mode": mode, "n": n}


def check_theorem_4_5(inst) -> Outcome:
    """Definition 4.4 (pi_inf misses the convex hull, decided by exact LP with a witness or a Motzkin certificate
    checked independently) and Theorem 4.5 (all w_i = h_last^T x^_i of one sign), both directions: the two
    independent decisions agree.  Points on pi_inf (outside Theorem 4.5's hypothesis) are not q.a. by Def. 4.4."""
    H, pts = inst["H"], inst["points"]
    a = hm.quasi_affine_by_hull(H, pts)
    b = hm.quasi_affine_by_signs(H, pts)
    if not _certified(a.question, a.certificate):
        return Outcome(False, "the hull LP answer does not verify")
    if not a.quasi_affine:
        z = a.hull_point
        if H.row(H.nrows - 1).dot(z) != 0:
            return Outcome(False, "the hull witness is not on pi_inf")
    hyp = all(w != 0 for w in b.w)
    if a.quasi_affine != b.quasi_affine:
        return Outcome(False, f"Definition 4.4 says {a.quasi_affine}, Theorem 4.5 says {b.quasi_affine}",
                       {"w": b.w})
    return Outcome(True, "" if hyp else "a point on pi_inf: both say not quasi-affine",
                   {"quasi_affine": a.quasi_affine, "w": b.w, "mode": inst["mode"]})


def float_theorem_4_5(inst):
    H, pts = inst["H"].to_numpy(), [p.to_numpy() for p in inst["points"]]
    ws = fl.w_values(H, pts)
    got = fl.quasi_affine_by_signs(H, pts)
    ex = hm.quasi_affine_by_signs(inst["H"], inst["points"]).quasi_affine
    return FloatOutcome(got == ex, f"float {got}, exact {ex}, min |w| = {min(abs(ws)):.3g}")


def check_composition_inverse(inst) -> Outcome:
    """§4:3: if h is q.a. w.r.t. B then h^{-1} is q.a. w.r.t. h(B); if moreover g is q.a. w.r.t. h(B) then g o h is
    q.a. w.r.t. B (decided by Def. 4.4 and Thm 4.5)."""
    H, pts = inst["H"], inst["points"]
    if not hm.is_quasi_affine(H, pts):
        return Outcome(True, "h not quasi-affine", vacuous=True)
    hB = [hm.hat(H @ p) for p in pts]
    ok = hm.is_quasi_affine(H.inverse(), hB) and hm.quasi_affine_by_hull(H.inverse(), hB).quasi_affine
    Gm = inst["G"]
    if hm.is_quasi_affine(Gm, hB):
        ok = ok and hm.is_quasi_affine(Gm @ H, pts) and hm.quasi_affine_by_hull(Gm @ H, pts).quasi_affine
    return Outcome(ok, "")


def gen_composition(src) -> dict:
    inst = gen_quasi_affine(src)
    n = inst["n"]
    inst["G"] = gen.invertible_matrix(src, n + 1, 3, det_sign=src.choice((1, -1)))
    if src.boolean():  # make h quasi-affine (last row a positive combination hitting all points positively)
        H = inst["H"]
        ws = hm.w_values(H, inst["points"])
        if all(w != 0 for w in ws):
            bump = 1 + max(abs(w) for w in ws)
            rows = [list(H.row(i)) for i in range(n)] + [list(H.row(n) + Vector([0] * n + [bump]))]
            if Matrix(rows).det() != 0:
                inst["H"] = Matrix(rows)
    return inst


def not_a_group_evidence() -> Outcome:
    """§4:3: q.a. maps w.r.t. one fixed B do not form a group: B = {0, 1} in R^1 and h: x -> x / (1 - x/2)
    (pi_inf at x = 2) is q.a. w.r.t. B, but h o h (pi_inf at x = 1, a point of B) is not (both decisions)."""
    B = [Vector([0, 1]), Vector([1, 1])]
    h = Matrix([[1, 0], [fmpq(-1, 2), 1]])
    ok = hm.is_quasi_affine(h, B) and not hm.is_quasi_affine(h @ h, B)
    ok = ok and hm.quasi_affine_by_hull(h, B).quasi_affine and not hm.quasi_affine_by_hull(h @ h, B).quasi_affine
    return Outcome(ok, "h and h are q.a. w.r.t. B, h o h is not", {"h": h, "hh": h @ h})


def check_hull_preserved(inst) -> Outcome:
    """§4:3 / after Prop. 4.23: a q.a. h maps conv(B) onto conv(h(B)) (a hull point z = sum lambda_i x^_i goes to
    the hull point with coefficients lambda_i w_i / sum lambda_j w_j; and the Def. 4.4 witness of a non-q.a. h is a
    hull point sent to infinity, so the hull is not preserved)."""
    H, pts = inst["H"], inst["points"]
    n = inst["n"]
    a = hm.quasi_affine_by_hull(H, pts)
    if not a.quasi_affine:
        z = a.hull_point
        return Outcome((H @ z)[n] == 0, "a hull point goes to infinity")
    lam = [fmpq(inst["lams"][i % len(inst["lams"])]) for i in range(len(pts))]
    s = sum(lam)
    lam = [l / s for l in lam]
    z = sum((p * l for p, l in zip(pts, lam)), Vector([0] * (n + 1)))
    hz = hm.hat(H @ z)
    ws = hm.w_values(H, pts)
    coef = [l * w / sum(l2 * w2 for l2, w2 in zip(lam, ws)) for l, w in zip(lam, ws)]
    img = [hm.hat(H @ p) for p in pts]
    comb = sum((p * c for p, c in zip(img, coef)), Vector([0] * (n + 1)))
    res, q = hm.hull_membership(hz, img)
    return Outcome(comb == hz and all(c >= 0 for c in coef) and res.feasible and _certified(q, res), "")


def gen_hull(src):
    inst = gen_quasi_affine(src)
    inst["lams"] = [src.integer(0, 4) + 1 for _ in range(4)]
    return inst


# --- Theorem 4.6, Prop. 4.7, Cor. 4.19 ---------------------------------------------------------------------------

def gen_planar(src) -> dict:
    """A plane with points, and a camera facing a random point of the plane's point set (most points in front;
    some instances have points on both sides of the principal plane)."""
    sc = planar_scene(src, n=src.integer(3, 7))
    want_front = src.integer(0, 2) > 0
    for k in range(200):
        P = gen.camera(src, 6)
        if P.principal_plane.dot(sc["x"][0]) == 0:
            continue
        if P.depth_sign(sc["x"][0]) < 0:
            P = gen.mirrored(P)
        A = P.matrix @ sc["E"]
        if A.det() != 0 and all(P.principal_plane.dot(x) != 0 for x in sc["x"]):
            if not want_front or all(P.depth_sign(x) > 0 for x in sc["x"]) or k == 199:
                break
    sc["P"] = P
    return sc


def check_theorem_4_6(inst) -> Outcome:
    """Thm 4.6: B in an object plane and entirely in front of P => the plane-to-image map A = P E is q.a. w.r.t. B
    (decided by the hull LP of Def. 4.4, certified).  Instances with B on both sides of the principal plane check
    the proof's converse reasoning: the line L = h^{-1}(L_inf) (principal plane ∩ object plane) then meets the
    hull."""
    P, E, ss, xs = inst["P"], inst["E"], inst["s"], inst["x"]
    A = P.matrix @ E
    a = hm.quasi_affine_by_hull(A, ss)
    if not _certified(a.question, a.certificate):
        return Outcome(False, "hull LP answer does not verify")
    front = all(P.depth_sign(x) > 0 for x in xs)
    sides = {P.depth_sign(x) for x in xs}
    if front:
        return Outcome(a.quasi_affine, "", {"quasi_affine": a.quasi_affine})
    if len(sides) == 2:
        return Outcome(not a.quasi_affine, "B on both sides: not q.a.", {"hull_point": a.hull_point})
    return Outcome(a.quasi_affine, "B behind the camera: still on one side of L", vacuous=True)


def gen_two_planar(src) -> dict:
    """Two cameras (random, mirrored to face the first point) seeing every planar point in front; the points are
    resampled until both cameras see all of them."""
    for _ in range(100):
        sc = gen_planar(src)
        cams = []
        for _ in range(2):
            for _ in range(100):
                P = gen.camera(src, 6)
                if P.principal_plane.dot(sc["x"][0]) == 0:
                    continue
                if P.depth_sign(sc["x"][0]) < 0:
                    P = gen.mirrored(P)
                if (P.matrix @ sc["E"]).det() != 0:
                    cams.append(P)
                    break
        keep = [k for k, x in enumerate(sc["x"]) if all(A.principal_plane.dot(x) != 0 and A.depth_sign(x) > 0
                                                        for A in cams)]
        if len(cams) == 2 and len(keep) >= 4:
            sc["x"] = [sc["x"][k] for k in keep]
            sc["s"] = [sc["s"][k] for k in keep]
            sc["P"], sc["P2"] = cams
            return sc
    raise gen.GenerationFailed("no pair of cameras seeing four planar points")


def check_proposition_4_7(inst) -> Outcome:
    """Prop. 4.7: for two views of planar points (visible in both), the H computed from four image correspondences
    maps every u^_i to w_i u^'_i with all w_i of one sign."""
    P, P2, xs = inst["P"], inst["P2"], inst["x"]
    if not all(P.depth_sign(x) > 0 and P2.depth_sign(x) > 0 for x in xs):
        return Outcome(True, "not visible in both", vacuous=True)
    us = [hm.hat(P.matrix @ x) for x in xs]
    vs = [hm.hat(P2.matrix @ x) for x in xs]
    if len(xs) < 4 or any(Matrix.from_columns([us[i], us[j], us[k]]).det() == 0
                          for i, j, k in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))):
        return Outcome(True, "fewer than four points in general position", vacuous=True)
    H = hm.planar_homography(us, vs)
    ws = [(H @ u)[2] for u in us]
    ok = all(projectively_equal(H @ u, v) for u, v in zip(us, vs))
    ok = ok and (all(w > 0 for w in ws) or all(w < 0 for w in ws))
    return Outcome(ok, "", {"w": ws})


def gen_corollary_4_19(src) -> dict:
    """Points on the plane z = 0 near the origin; two real cameras (K R [I | -c], K with positive diagonal) at
    heights of chosen signs (same side or opposite sides of the plane), each with every point in front."""
    while True:
        pts = [Vector([fmpq(src.integer(-4, 4), 2), fmpq(src.integer(-4, 4), 2), 0, 1])
               for _ in range(src.integer(4, 7))]
        if all(Matrix.from_columns([Vector([pts[i][0], pts[i][1], 1]) for i in t]).det() != 0
               for t in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))):
            break
    cams = []
    same = src.boolean()
    heights = [1, 1] if same else [1, -1]
    if src.boolean():
        heights = [-h for h in heights]
    for hgt in heights:
        for _ in range(400):
            c = Vector([src.integer(-3, 3), src.integer(-3, 3), hgt * src.integer(4, 9), 1])
            P = real_camera(src, c)
            if all(P.principal_plane.dot(x) != 0 and P.depth_sign(x) > 0 for x in pts):
                cams.append(P)
                break
        else:
            raise gen.GenerationFailed("no real camera facing the points")
    return {"points": pts, "cameras": cams, "same_side": same,
            "E": Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0], [0, 0, 1]])}


def check_corollary_4_19(inst) -> Outcome:
    """Cor. 4.19 and its example: the image-to-image map H (from four correspondences, normalised det H > 0) of a
    planar object is orientation-preserving at every u_i or reversing at every u_i (Prop. 4.18: w det H > 0,
    cross-checked with the exact Jacobian), and preserving iff all w_i > 0; for real cameras on the same side of
    the plane it is preserving, on opposite sides reversing."""
    xs, (P, P2) = inst["points"], inst["cameras"]
    us = [hm.hat(P.matrix @ x) for x in xs]
    vs = [hm.hat(P2.matrix @ x) for x in xs]
    H = hm.planar_homography(us, vs)
    if H.det() < 0:
        H = -H
    ws = [(H @ u)[2] for u in us]
    jac = [hm.jacobian_det(H, u) for u in us]
    pres = [j > 0 for j in jac]
    ok = all(p == (w * H.det() > 0) for p, w in zip(pres, ws))
    ok = ok and len(set(pres)) == 1 and (pres[0] == all(w > 0 for w in ws))
    ok = ok and pres[0] == inst["same_side"]
    return Outcome(ok, "", {"w": ws, "same_side": inst["same_side"]})


# =================================================================================================================
# §4:4 realizations, Props 4.9-4.10, Thm 4.11-4.13
# =================================================================================================================

FRAME_MODES = ("random", "random", "random", "through-point", "near-point", "through-centre")


def gen_two_view(src, extra_choices=((), (), ((1, -1),), ((-1, 1),), ((-1, -1),), ((1, -1), (-1, -1))),
                 n_range=(2, 7), kind=None) -> dict:
    """A true two-view scene (any arrangement kind, or cameras surrounding the points; maybe with extra points
    behind one or both cameras) and a weak realization of it in a random frame (or the normal form computed from
    F and the images)."""
    extra = src.choice(extra_choices)
    sc = true_scene(src, m=2, n=src.integer(*n_range), extra=extra, kind=kind)
    cams, pts = sc["cameras"], sc["points"]
    mode = src.choice(FRAME_MODES)
    H0 = projective_frame(src, pts, cams, mode)
    wc, wx = weak_realization(src, cams, pts, H0)
    F = fundamental_matrix(*cams)
    us = [hm.hat(cams[0].matrix @ x) for x in pts]
    vs = [hm.hat(cams[1].matrix @ x) for x in pts]
    inst = {"scene": sc, "H0": H0, "mode": mode, "P": wc[0], "P2": wc[1], "xs": wx, "F": F, "us": us, "vs": vs}
    if src.integer(0, 3) == 0 and len(pts) >= 5:
        try:
            P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
            K = _map_between(pts, xs)  # the normal form's frame: x_nf ≈ K x_true (unique: five general points)
            if K is not None:
                inst.update(P=P, P2=P2, xs=xs, mode="normal-form", H0=K)
        except PointError:
            pass
    return inst


def _feasible_truth(inst) -> bool:
    return all(p == (1, 1) for p in inst["scene"]["patterns"])


def check_realizations(inst) -> Outcome:
    """§4:4 definitions: (F, {u}, {u'}) is an epipolar configuration (rank F = 2, u'^T F u = 0); the frame-changed
    cameras and points are a weak realization; the truth is a strong realization iff every point is in front of
    both cameras; and chi(x; P) > 0, chi(x; P') > 0 force finite points and finite centres."""
    F, us, vs = inst["F"], inst["us"], inst["vs"]
    ec = rz.check_epipolar_configuration(F, us, vs)
    ok, why = rz.is_weak_realization(F, us, vs, inst["P"], inst["P2"], inst["xs"])
    if not ec.ok or not ok:
        return Outcome(False, f"epipolar {ec.ok}, weak {ok}: {why}")
    cams, pts = inst["scene"]["cameras"], inst["scene"]["points"]
    strong, _ = rz.is_strong_realization(F, us, vs, cams[0], cams[1], pts)
    if strong != _feasible_truth(inst):
        return Outcome(False, "strong realization test disagrees with the depth signs of the truth")
    s2, _ = rz.is_strong_realization(F, us, vs, inst["P"], inst["P2"], inst["xs"])
    if s2:
        fin = all(x[3] != 0 for x in inst["xs"]) and inst["P"].det_G != 0 and inst["P2"].det_G != 0
        if not fin:
            return Outcome(False, "a strong realization with an infinite point or centre")
    return Outcome(True, "", {"truth_strong": strong, "frame_strong": s2})


def strong_typo_evidence() -> Outcome:
    """As printed ('chi(x_i; P) > 0 and chi(x_i; P) > 0'), only P is constrained: a weak realization with P' at
    infinity (det M' = 0) satisfies it, contradicting 'this condition implies that the points and the camera
    centres are at finite points'."""
    P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [1, 1, 0, 0]])  # det M' = 0: centre at infinity
    xs = [Vector([1, 2, 3, 1]), Vector([2, 1, 2, 1]), Vector([2, -1, 4, 1])]
    F = fundamental_matrix(P, P2)
    us, vs = [P.matrix @ x for x in xs], [P2.matrix @ x for x in xs]
    weak, _ = rz.is_weak_realization(F, us, vs, P, P2, xs)
    printed = all(hm.chi_sign(x, P) > 0 for x in xs)
    ok = weak and printed and F.rank() == 2 and hm.signed_centre(P2)[3] == 0
    return Outcome(ok, "the printed condition holds with P' centred at infinity",
                   {"P2": P2, "c_P2": hm.signed_centre(P2), "chi_P2": [hm.chi_sign(x, P2) for x in xs]})


def gen_affine_or_projective(src, affine: bool) -> dict:
    P = gen.camera(src, 6, det_sign=src.choice((1, -1)))
    while True:
        x = Vector(list(gen.integer_vector(src, 3, 8, nonzero=False)) + [src.choice((1, 2, -1))])
        if hm.camera_w(P, x) != 0:
            break
    if affine:
        H = gen.homography(src, height=4, last_row=Vector([0, 0, 0, src.choice((1, 2, -1))]),
                           det_sign=src.choice((1, -1)))
    else:
        H = gen.homography(src, height=4, det_sign=1)
    return {"P": P, "x": x, "H": H}


def check_proposition_4_9(inst) -> Outcome:
    """Prop. 4.9: an affine H with det H > 0 preserves the cheirality of every point, with det H < 0 reverses it
    (chi(x; P) ≐ chi(H x; P H^{-1}) det H)."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    a = hm.chi_sign(x, P)
    b = hm.chi_sign(H @ x, Camera(P.matrix @ H.inverse()))
    return Outcome(a == b * sign(H.det()), "", {"det_H": H.det()})


def check_proposition_4_10(inst) -> Outcome:
    """Prop. 4.10: det H > 0, x and the centre finite and off pi_inf: cheirality preserved iff x and c lie on the
    same side of pi_inf (h_4^T x^ ≐ h_4^T c^)."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    h = H.row(3)
    c = hm.hat(hm.signed_centre(P))
    xh = hm.hat(x)
    if h.dot(xh) == 0 or h.dot(c) == 0:
        return Outcome(True, "x or c on pi_inf", vacuous=True)
    pres = hm.chi_sign(x, P) == hm.chi_sign(H @ x, Camera(P.matrix @ H.inverse()))
    return Outcome(pres == (sign(h.dot(xh)) == sign(h.dot(c))), "", {"preserved": pres})


def _strong_frames(inst):
    """Strong realizations of the instance's weak realization: one per feasible delta, plus the constructive one."""
    ans = rz.strong_realization(inst["P"], inst["P2"], inst["xs"])
    out = [("lp", d, H) for d, H in ans.H.items()]
    if ans.feasible:
        out.append(("constructive", 0, rz.constructive_strong_realization(inst["P"], inst["P2"], inst["xs"]).H))
    return ans, out


def _map_between(xs_a, xs_b) -> Matrix | None:
    """The projectivity x_a -> x_b determined by the first five points in general position (None if none)."""
    from itertools import combinations
    for idx in combinations(range(len(xs_a)), 5):
        try:
            K = hm.projective_basis_map([xs_a[i] for i in idx], [xs_b[i] for i in idx])
        except PointError:
            continue
        if all(projectively_equal(K @ a, b) for a, b in zip(xs_a, xs_b)):
            return K
        return None
    return None


def check_theorem_4_11(inst) -> Outcome:
    """Thm 4.11: two strong realizations of one epipolar configuration are related by a projectivity that is q.a.
    w.r.t. the points (the map is recomputed from five point pairs; q.a. decided by Def. 4.4 and Thm 4.5)."""
    ans, frames = _strong_frames(inst)
    if len(frames) < 2 or len(inst["xs"]) < 5:
        return Outcome(True, "fewer than two strong realizations or five points", vacuous=True)
    sets = [[H @ x for x in inst["xs"]] for _, _, H in frames]
    for i in range(len(sets)):
        for j in range(len(sets)):
            if i == j:
                continue
            K = _map_between(sets[i], sets[j])
            if K is None:
                return Outcome(True, "points not in general position", vacuous=True)
            if not (hm.is_quasi_affine(K, sets[i]) and hm.quasi_affine_by_hull(K, sets[i]).quasi_affine):
                return Outcome(False, f"realizations {frames[i][:2]} and {frames[j][:2]}: the map is not q.a.")
    return Outcome(True, "", {"realizations": len(sets)})


def check_corollary_4_12(inst) -> Outcome:
    """Cor. 4.12: if the true points are in front of both true cameras, every strong realization (each feasible
    delta, and the constructive one) is related to the truth by a q.a. map (the composite H H0 is known; its q.a.
    property w.r.t. the true points is decided both ways)."""
    if not _feasible_truth(inst):
        return Outcome(True, "some true point is not in front of both cameras", vacuous=True)
    ans, frames = _strong_frames(inst)
    if not ans.feasible:
        return Outcome(False, "the truth is strong but no strong realization was found")
    pts = inst["scene"]["points"]
    for name, d, H in frames:
        K = H @ inst["H0"]
        if not (hm.is_quasi_affine(K, pts) and hm.quasi_affine_by_hull(K, pts).quasi_affine):
            return Outcome(False, f"{name} {d}: the map truth -> strong realization is not q.a.")
    return Outcome(True, "", {"realizations": len(frames)})


def float_sign_condition(inst):
    P, P2, X = inst["P"].to_numpy(), inst["P2"].to_numpy(), [x.to_numpy() for x in inst["xs"]]
    ws = fl.depth_products(P, P2, X)
    got = fl.sign_condition(P, P2, X)
    ex = rz.sign_condition(inst["P"], inst["P2"], inst["xs"])
    return FloatOutcome(got == ex, f"float {got}, exact {ex}; min |w w'| = {min(abs(ws)):.3g}")


def gen_three_view(src) -> dict:
    sc = true_scene(src, m=3, n=src.integer(5, 8))
    cams, pts = sc["cameras"], sc["points"]
    H0 = projective_frame(src, pts, cams, src.choice(FRAME_MODES))
    wc, wx = weak_realization(src, cams, pts, H0)
    return {"scene": sc, "H0": H0, "cams": wc, "xs": wx}


def check_theorem_4_13(inst) -> Outcome:
    """Thm 4.13: strong realizations computed from two different image pairs (views 1-2 and 2-3, each from the
    images through F and the normal form) are related by a q.a. map of the points."""
    sc = inst["scene"]
    cams, pts = sc["cameras"], sc["points"]
    sets = []
    for a, b in ((0, 1), (1, 2)):
        F = fundamental_matrix(cams[a], cams[b])
        us = [cams[a].matrix @ x for x in pts]
        vs = [cams[b].matrix @ x for x in pts]
        try:
            P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
        except PointError:
            return Outcome(True, "a point at an epipole", vacuous=True)
        ans = rz.strong_realization(P, P2, xs)
        if not ans.feasible:
            return Outcome(False, f"views {a + 1}-{b + 1}: no strong realization of a true scene")
        H = next(iter(ans.H.values()))
        sets.append([H @ x for x in xs])
    K = _map_between(sets[0], sets[1])
    if K is None:
        return Outcome(True, "points not in general position", vacuous=True)
    ok = hm.is_quasi_affine(K, sets[0]) and hm.quasi_affine_by_hull(K, sets[0]).quasi_affine
    return Outcome(ok, "")


# =================================================================================================================
# §4:5 Prop. 4.14, Theorem 4.16, the constructive proof, the counterexample
# =================================================================================================================

def check_proposition_4_14(inst) -> Outcome:
    """Prop. 4.14: a realization of a feasible configuration has w_i w'_i of one sign (in every frame: the
    given weak realization, the normal form, and the strong realizations found)."""
    ans, frames = _strong_frames(inst)
    if not ans.feasible:
        return Outcome(True, "configuration not feasible", vacuous=True)
    cands = [(inst["P"], inst["P2"], inst["xs"])]
    for _, _, H in frames:
        cams, ys = rz.transform(H, [inst["P"], inst["P2"]], inst["xs"])
        cands.append((cams[0], cams[1], ys))
    return Outcome(all(rz.sign_condition(*c) for c in cands), "", {"frames": len(cands)})


def check_theorem_4_16(inst) -> Outcome:
    """Thm 4.16 (both directions): the configuration is feasible iff w_i w'_i has one sign.  Feasible: the solver's
    H (for each feasible delta) gives a realization verified strong by chi and by the independent checker.
    Infeasible: either two products of opposite signs (Prop. 4.14), or (never, by the theorem) Motzkin
    certificates for (4.4) with both delta, checked against the printed system rebuilt from the instance."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    cond = rz.sign_condition(P, P2, xs)
    ans = rz.strong_realization(P, P2, xs)
    for d, H in ans.H.items():
        cams, ys = rz.transform(H, [P, P2], xs)
        if rz.strong_violations(*cams, ys) or sign(H.det()) != d or not certify.check_yes([P, P2], xs, H):
            return Outcome(False, f"the delta = {d} answer is not a strong realization")
    if not ans.feasible:
        if cond:
            for d in (1, -1):
                q = rz.cheiral_inequalities(P, P2, xs, d)
                res = feasible(strict=q["strict"], n=4)
                if res.feasible or not _certified(q, res):
                    return Outcome(False, "sign condition holds but the solver found no strong realization")
            return Outcome(False, "sign condition holds, (4.4) certified infeasible: Theorem 4.16 fails",
                           {"P": P, "P2": P2, "xs": xs})
        prods = rz.depth_products(P, P2, xs)
        i = next(k for k in range(len(prods)) if (prods[k] > 0) != (prods[0] > 0))
        return Outcome(True, "", {"opposite_products": (0, i), "values": (prods[0], prods[i])})
    return Outcome(cond, "" if cond else "a strong realization exists but the sign condition fails",
                   {"orientations": sorted(ans.H)})


def check_constructive_proof(inst) -> Outcome:
    """The proof of Thm 4.16 (§4:5, Figs 4.4-4.7) carried out exactly: step 1 puts X on one side of each camera,
    step 2 (case by the position of the second centre) ends with a strong realization (verified by chi and the
    independent checker); the construction's intermediate plane of step 2 separates the centres and not X."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not rz.sign_condition(P, P2, xs):
        return Outcome(True, "sign condition fails", vacuous=True)
    c = rz.constructive_strong_realization(P, P2, xs)
    cams, ys = rz.transform(c.H, [P, P2], xs)
    ok = not rz.strong_violations(*cams, ys) and certify.check_yes([P, P2], xs, c.H)
    # our observation: when step 1's plane contains the line of the principal planes (not displaced), the
    # second centre is on X's side of the first camera, so the Fig. 4.5 case never arises (see the report)
    if not c.displaced and c.case == "fig-4.5":
        return Outcome(False, "Fig. 4.5 case after an undisplaced step 1", {"case": c.case})
    return Outcome(ok, "", {"case": c.case, "displaced": c.displaced, "after_step_1": c.after_step_1})


def gen_constructive(src) -> dict:
    """Two-view instances, some with the second centre on the first principal plane (Fig. 4.7), some with both
    centres... chosen via the arrangement kinds."""
    return gen_two_view(src, extra_choices=((), (), ((-1, -1),)))


def gen_step_two(src) -> dict:
    """A finite camera A (normalised) with points X in front of it, and a camera B whose centre is behind A
    (Fig. 4.5), in front of A (Fig. 4.6) or on A's principal plane (Fig. 4.7), with every point of X behind B."""
    from ...chirality.scenes import point_in_front
    case = src.choice(("fig-4.5", "fig-4.6", "fig-4.7"))
    for _ in range(gen.RETRIES):
        A = hm.normalized(gen.camera(src, 6))
        x0 = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1])
        if A.principal_plane.dot(x0) <= 0:
            continue
        X = [point_in_front(src, Arrangement([A]), x0, 6) for _ in range(src.integer(2, 6))]
        X = [x / x[3] for x in X]
        p = A.row(2)
        if case == "fig-4.7":
            cb = gen._finite_point_on_plane(src, p, 6)
        else:
            cb = Vector(list(gen.integer_vector(src, 3, 8, nonzero=False)) + [1])
        if cb is None or (case == "fig-4.5" and p.dot(cb) >= 0) or (case == "fig-4.6" and p.dot(cb) <= 0):
            continue
        B = gen.camera_with_center(src, cb, 6)
        sides = {B.depth_sign(x) for x in X}
        if 0 in sides or len(sides) != 1:
            continue
        if sides == {1}:
            B = gen.mirrored(B)
        if projectively_equal(A.center, B.center):
            continue
        return {"A": A, "B": B, "X": X, "case": case}
    raise gen.GenerationFailed("no step-2 configuration")


def check_step_two(inst) -> Outcome:
    """The captions of Figs 4.5-4.7: with X in front of the first camera and behind the second, a plane just behind
    (4.5) / just in front of (4.6, closer to the centre than X) / oblique through (4.7) the first principal plane
    separates the two centres but not X; sending it to infinity (det > 0), then diag(-1,-1,-1,1) if needed, gives
    a strong realization.  The plane's separation properties are re-checked from H's last row."""
    A, B, X = inst["A"], inst["B"], inst["X"]
    H, case = rz.separating_step(A, B, X)
    pi = H.row(3)
    ca, cb = hm.hat(A.center), hm.hat(B.center)
    ok = case == inst["case"] and sign(pi.dot(ca)) * sign(pi.dot(cb)) == -1
    ok = ok and len({sign(pi.dot(x)) for x in X}) == 1 and H.det() > 0
    (A2, B2), ys = rz.transform(H, [A, B], X)
    s = {(hm.chi_sign(y, A2), hm.chi_sign(y, B2)) for y in ys}
    if s == {(-1, -1)}:
        (A2, B2), ys = rz.transform(rz.DIAG_REVERSE, [A2, B2], ys)
    ok = ok and len(s) == 1 and len(set(next(iter(s)))) == 1  # X on one side of both cameras now
    ok = ok and not rz.strong_violations(A2, B2, ys)
    return Outcome(ok, "", {"case": case})


E1_P2 = [[0, 0, -1, 1], [0, 1, 0, 0], [1, 0, 0, -1]]
E1_POINTS = ((2, 0, 1), (3, 1, 2), (4, -1, 3), (5, 2, 1), (2, 1, 4), (3, -2, 5), (6, 1, 2), (4, 3, 3), (0, 1, 2))


def e1_instance() -> dict:
    P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera(E1_P2)
    X = [hm.homogeneous(x) for x in E1_POINTS]
    return {"P": P, "P2": P2, "X": X}


def check_counterexample(inst) -> Outcome:
    """§4:5 'that condition is not sufficient': an epipolar configuration (rank F = 2, every u'^T F u = 0 exactly)
    that is not feasible: the sign test fails in the normal-form realization computed from (F, u, u') alone, the
    solver finds no strong realization (Lemma 5 certificate: two products of opposite sign), and the printed
    (4.4) cannot even be normalised; dropping the offending point makes it feasible."""
    P, P2, X = inst["P"], inst["P2"], inst["X"]
    F = fundamental_matrix(P, P2)
    us, vs = [P.matrix @ x for x in X], [P2.matrix @ x for x in X]
    ec = rz.check_epipolar_configuration(F, us, vs)
    Pn, P2n, xs, betas = rz.normal_form_realization(F, us, vs)
    ans = rz.strong_realization(Pn, P2n, xs)
    bad = [k for k, x in enumerate(X) if P.depth_sign(x) * P2.depth_sign(x) < 0]
    keep = [k for k in range(len(X)) if k not in bad]
    ans2 = rz.strong_realization(Pn, P2n, [xs[k] for k in keep])
    ok = ec.ok and not rz.sign_condition(Pn, P2n, xs) and not ans.feasible and ans.unsignable is not None
    ok = ok and ans2.feasible and bool(bad)
    return Outcome(ok, "", {"betas": betas, "offending": bad, "residuals": ec.residuals})


def gen_counterexample(src) -> dict:
    for _ in range(50):
        sc = true_scene(src, m=2, n=src.integer(7, 9), extra=(src.choice(((1, -1), (-1, 1))),))
        if any(p not in ((1, 1),) for p in sc["patterns"]):
            return {"P": sc["cameras"][0], "P2": sc["cameras"][1], "X": sc["points"]}
    raise gen.GenerationFailed("no point behind exactly one camera")


def gen_condition_4_15(src) -> dict:
    """A weak realization (gen_two_view: any arrangement kind, points at infinity, centres at infinity, det of
    both signs) and a second one related to it by a random H (random, through a point, near a point, or through a
    centre: a camera sent to infinity)."""
    inst = gen_two_view(src)
    mode = src.choice(("random", "random", "through-point", "near-point", "through-centre"))
    finite = [x for x in inst["xs"] if x[3] != 0]  # projective_frame's targets must be finite points / centres
    cams = [A for A in (inst["P"], inst["P2"]) if A.det_G != 0]
    if (mode in ("through-point", "near-point") and not finite) or (mode == "through-centre" and not cams):
        mode = "random"
    inst["H_mode"] = mode
    inst["H"] = projective_frame(src, finite or inst["xs"], cams or [inst["P"]], mode)
    return inst


def check_condition_4_15(inst) -> Outcome:
    """Condition 4.15 and the text after it, for the finite X of an instance.  (1) 'image coordinates are
    unchanged under transformation': (P H^{-1})(H x_i) = P x_i as vectors (so w_i and u^_i are the same), for both
    cameras; the image points are the configuration's u^_i (finite), so their coordinates are bounded, by the same
    bound in both realizations.  (2) a camera centre is not a limit point of X: a finite set has no accumulation
    point at all; in the closure reading (c in the closure of X iff c in X for finite X) it says c_P is none of the
    x_i, which holds because c cannot be imaged (P c_P = 0, Def. 4.8, whereas P x_i ≈ u_i != 0: replacing x_1 by
    c_P is refused as a realization) and is preserved: c_{P H^{-1}} ≈ H c_P ((4.2)) and H x_i ≈ H c_P iff x_i ≈
    c_P.  Both conditions are checked in both realizations, for both cameras."""
    F, us, vs, P, P2, xs, H = inst["F"], inst["us"], inst["vs"], inst["P"], inst["P2"], inst["xs"], inst["H"]
    (Q, Q2), ys = rz.transform(H, [P, P2], xs)
    for name, (a, b, xa, xb) in {"first": (P, Q, xs, ys), "second": (P2, Q2, xs, ys)}.items():
        for x, y in zip(xa, xb):
            if a.matrix @ x != b.matrix @ y:
                return Outcome(False, f"{name} camera: the image vector changed under H")
    for R in ((P, P2, xs), (Q, Q2, ys)):
        ok, why = rz.is_weak_realization(F, us, vs, *R)
        if not ok:
            return Outcome(False, f"not a weak realization: {why}")
    bounds = []
    for R in ((P, P2, xs), (Q, Q2, ys)):
        hats = [hm.hat(R[j].matrix @ x) for j in (0, 1) for x in R[2]]  # a PointError if an image were infinite
        if hats != [hm.hat(u) for u in us] + [hm.hat(v) for v in vs]:
            return Outcome(False, "the image points of the realization are not the configuration's")
        bounds.append(max(abs(c) for u in hats for c in u))
    if bounds[0] != bounds[1]:
        return Outcome(False, f"image coordinate bounds differ: {bounds}")
    at_inf = []
    for A, B in ((P, Q), (P2, Q2)):
        c, cq = hm.signed_centre(A), hm.signed_centre(B)
        if not projectively_equal(cq, H @ c) or cq != (H @ c) / H.det():
            return Outcome(False, "c_{P H^-1} != H c_P det H^-1 ((4.2))")
        if not (A.matrix @ c).is_zero():
            return Outcome(False, "P c_P != 0")
        for cam, cen, pts in ((A, c, xs), (B, cq, ys)):
            if any(projectively_equal(x, cen) or (cam.matrix @ x).is_zero() for x in pts):
                return Outcome(False, "a camera centre is a point of X", {"centre": cen})
        ok, _ = rz.is_weak_realization(F, us, vs, P, P2, [c] + list(xs[1:]))  # x_1 moved to the centre
        if ok:
            return Outcome(False, "a 'realization' with a point at a camera centre was accepted")
        at_inf.append(H.row(3).dot(c) == 0)
    return Outcome(True, "", {"image_bound": bounds[0], "centre_sent_to_infinity": at_inf, "H_mode": inst["H_mode"],
                              "points_at_infinity": sum(1 for x in xs if x[3] == 0)})


# =================================================================================================================
# §4:6 orientation
# =================================================================================================================

def gen_jacobian(src, n: int) -> dict:
    H = gen.invertible_matrix(src, n + 1, 5, det_sign=src.choice((1, -1)))
    while True:
        x = Vector(list(gen.integer_vector(src, n, 7, nonzero=False)) + [1])
        if H.row(n).dot(x) != 0:
            return {"H": H, "x": x, "n": n}


def check_jacobian(inst) -> Outcome:
    """Props 4.17 / 4.18: det J = det H / w^{n+1} (n = 3: w^4, n = 2: w^3) with H x^ = w x^', so h is orientation-
    preserving at x iff det H > 0 (n = 3), iff w det H > 0 (n = 2).  The exact Jacobian is also compared with
    sympy's symbolic differentiation at the point."""
    import sympy

    H, x, n = inst["H"], inst["x"], inst["n"]
    w = H.row(n).dot(x)
    dJ = hm.jacobian_det(H, x)
    ok = dJ == H.det() / w ** (n + 1)
    if n == 3:
        ok = ok and (dJ > 0) == (H.det() > 0)
    else:
        ok = ok and (dJ > 0) == (w * H.det() > 0)
    syms = sympy.symbols(f"y1:{n + 1}")
    Hs = H.to_sympy()
    y = sympy.Matrix(list(syms) + [1])
    img = Hs * y
    f = sympy.Matrix([img[i] / img[n] for i in range(n)])
    J = f.jacobian(syms).subs({s: sympy.Rational(int(v.p), int(v.q)) for s, v in zip(syms, x)})
    ok = ok and sympy.simplify(J.det() - sympy.Rational(int(dJ.p), int(dJ.q))) == 0
    return Outcome(ok, "", {"det_J": dJ, "w": w})


def _p3_point(src, H, k, kind) -> Vector:
    """A point of chart k of P^3 (x_k != 0) of the given kind: "random", "infinity" (x_4 = 0: on the plane at
    infinity of R^3), "pi-inf" (h_4^T x = 0: h sends it to infinity, where Prop. 4.17 says nothing), "all"
    (every coordinate nonzero: in every chart)."""
    for _ in range(gen.RETRIES):
        x = list(gen.integer_vector(src, 4, 6, nonzero=False))
        if kind == "infinity":
            x[3] = 0
        elif kind == "pi-inf":
            h = H.row(3)
            j = next((i for i in range(4) if h[i] != 0 and i != k - 1), None)
            if j is None:
                continue
            x[j] = 0
            x[j] = -Vector(x).dot(h) / h[j]
        elif kind == "all":
            x = [a if a != 0 else src.choice((-1, 1)) for a in x]
        x = Vector(x)
        if x[k - 1] != 0 and not x.is_zero():
            return x * src.choice((1, -1, fmpq(1, 3), -2))
    raise gen.GenerationFailed("no chart point")


def gen_orientation(src) -> dict:
    """A random 4x4 H (det of both signs) with, for every chart k of P^3, points of kinds random / on the plane at
    infinity of R^3 / on pi_inf = h^{-1}(L_inf) / in every chart; a random non-affine 3x3 H2 (det of both signs)
    and points of P^2 with every coordinate nonzero."""
    H = gen.invertible_matrix(src, 4, 5, det_sign=src.choice((1, -1)))
    pts = []
    for k in range(1, 5):
        kinds = ["random", "all", "pi-inf"] + (["infinity"] if k < 4 else [])
        pts += [(k, _p3_point(src, H, k, kind), kind) for kind in kinds]
    while True:
        H2 = gen.invertible_matrix(src, 3, 5, det_sign=src.choice((1, -1)))
        if H2[2, 0] != 0 or H2[2, 1] != 0:  # pi_inf is a finite line: w takes both signs on R^2 - pi_inf
            break
    q = [Vector([a if a != 0 else 1 for a in gen.integer_vector(src, 3, 6, nonzero=False)]) for _ in range(3)]
    return {"H": H, "points": pts, "H2": H2, "points2": q}


def _sympy_chart_det(H, k, l, y, eps) -> object:
    """det D(psi_l o h o psi_k^{-1}) at y by sympy differentiation of the rational map written from the chart
    definitions (an independent evaluation of the derivative)."""
    import sympy

    n = len(y)
    ys = sympy.symbols(f"y1:{n + 1}")
    Hs = H.to_sympy()
    x = sympy.Matrix(hm.chart_lift(list(ys), k, eps[k - 1], sympy.Integer(1)))
    z = Hs * x
    f = sympy.Matrix([a / z[l - 1] for a in hm.chart_numerators(list(z), l, eps[l - 1])])
    J = f.jacobian(ys).xreplace({s: sympy.Rational(int(v.p), int(v.q)) for s, v in zip(ys, y)})
    return J.det()


def check_p3_orientable(inst) -> Outcome:
    """§4:6 after Prop. 4.17 (both directions) and the P^2 contrast, on instances (the proof covers all points):
    (i) transition maps of the oriented atlas (eps_k = (-1)^k) have det = 1 / w^4 > 0, w = x_l / x_k, at points of
    every overlap, while with the natural charts (eps = 1) the pairs with k + l odd have det < 0; (ii) at points of
    every chart, for every chart l containing h(x), det D(psi_l o h o psi_k^{-1}) (differentiated exactly; by sympy
    for one l per point) equals det(H) / w^4, w = (H x)_l / x_k, and has the sign of det H -- also on the plane at
    infinity of R^3 and on pi_inf, outside Prop. 4.17; so h preserves orientation everywhere iff det H > 0, and
    reverses it everywhere iff det H < 0; (iii) P^2: for each of the 8 choices of chart signs and every pair
    k != l, the transition Jacobian has opposite signs at x and at x with x_l negated (both in U_k ∩ U_l); and
    det J = det(H2) / w^3 (chart 3) takes both signs, one on each side of the finite line pi_inf."""
    from itertools import product

    H, dH = inst["H"], inst["H"].det()
    eps3 = tuple(hm.chart_orientation(k, 3) for k in range(1, 5))
    n_maps = n_trans = 0
    kinds = set()
    for k, x, kind in inst["points"]:
        y = hm.chart(x, k)
        first = True
        for l in range(1, 5):
            if (H @ x)[l - 1] == 0:
                continue
            dJ = hm.chart_map_jacobian_det(H, y, k, l)
            w = (H @ x)[l - 1] / x[k - 1]
            if dJ != dH / w ** 4 or dJ != hm.chart_jacobian_formula(H, x, k, l) or sign(dJ) != sign(dH):
                return Outcome(False, f"chart {k} -> {l}: det J = {dJ}, det H / w^4 = {dH / w ** 4}",
                               {"H": H, "x": x, "k": k, "l": l})
            if first:
                ds = _sympy_chart_det(H, k, l, y, eps3)
                if ds != sympy_rational(dJ):
                    return Outcome(False, f"chart {k} -> {l}: sympy's det J {ds} != {dJ}")
                first = False
            n_maps += 1
            kinds.add(kind)
            if l != k and x[l - 1] != 0:
                t, tn = hm.transition_jacobian_det(y, k, l), hm.transition_jacobian_det(
                    hm.chart(x, k, False), k, l, False)
                wt = x[l - 1] / x[k - 1]
                if t != 1 / wt ** 4 or tn != (1 if (k + l) % 2 == 0 else -1) / wt ** 4:
                    return Outcome(False, f"transition {k} -> {l}: {t} (oriented), {tn} (natural), w = {wt}")
                n_trans += 1
    pairs = {(k, l) for k, x, _ in inst["points"] for l in range(1, 5) if l != k and x[l - 1] != 0}
    if len(pairs) != 12 or len(kinds) != 4:
        return Outcome(False, f"the instance does not reach every overlap / kind: {len(pairs)} pairs, {kinds}")
    # (iii) P^2
    H2 = inst["H2"]
    for eps in product((1, -1), repeat=3):
        for x in inst["points2"]:
            for k in range(1, 4):
                for l in range(1, 4):
                    if l == k:
                        continue
                    x2 = Vector([-a if i == l - 1 else a for i, a in enumerate(x)])
                    a = hm.transition_jacobian_det(hm.chart(x, k, eps), k, l, eps)
                    b = hm.transition_jacobian_det(hm.chart(x2, k, eps), k, l, eps)
                    if sign(a) * sign(b) != -1:
                        return Outcome(False, f"P^2 chart signs {eps}: transition {k} -> {l} has one sign")
    d2 = H2.det()
    signs = set()
    for x in inst["points2"] + _far_points_both_sides(H2):
        xh = x / x[2]
        w = H2.row(2).dot(xh)
        if w == 0:
            continue
        dJ = hm.jacobian_det(H2, xh)
        if dJ != d2 / w ** 3 or dJ != hm.chart_map_jacobian_det(H2, hm.chart(xh, 3), 3, 3):
            return Outcome(False, "P^2: det J != det H / w^3")
        signs.add(sign(dJ))
    if signs != {1, -1}:
        return Outcome(False, f"P^2: det J = det H / w^3 did not change sign ({signs})")
    return Outcome(True, "", {"det_H": dH, "chart_maps": n_maps, "transitions": n_trans, "kinds": sorted(kinds)})


def _far_points_both_sides(H2) -> list:
    """Two finite points of R^2 on opposite sides of pi_inf = {h_3^T (u; 1) = 0} (a finite line): the foot point
    of the line plus and minus its normal."""
    h = H2.row(2)
    nrm = Vector([h[0], h[1]])
    foot = nrm * (-h[2] / nrm.dot(nrm))
    return [Vector(list(foot + nrm * s) + [1]) for s in (1, -1)]


def sympy_rational(q):
    import sympy

    return sympy.Rational(int(q.p), int(q.q))


def float_orientation(inst):
    """The float sign of det J in chart coordinates (exactchiral.floating.hartley.chart_map_jacobian_det) at every
    chart map of the instance, against the exact sign."""
    H = inst["H"]
    Hf, bad, tot = H.to_numpy(), 0, 0
    for k, x, _ in inst["points"]:
        for l in range(1, 5):
            if (H @ x)[l - 1] == 0:
                continue
            v = fl.chart_map_jacobian_det(Hf, fl.chart(x.to_numpy(), k), k, l)
            got = (v > 0) - (v < 0)
            tot += 1
            bad += got != sign(H.det())
    return FloatOutcome(bad == 0, f"{tot - bad}/{tot} chart-map Jacobian signs agree")


def check_theorem_4_20(inst) -> Outcome:
    """Thm 4.20 (both directions): given a strong realization, an oppositely oriented one exists iff some plane has
    both centres on one side and all points on the other (decided by exact LP in the strong realization,
    certified); equivalently both delta are feasible in (4.4).  For '<=' the proof's H = A G (G sends the
    separating plane to infinity, det G > 0, det A < 0 affine) is built and verified strong with det < 0; for
    '=>' the plane sent to infinity by the map between the two realizations separates."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    ans = rz.strong_realization(P, P2, xs)
    if not ans.feasible:
        return Outcome(True, "not feasible", vacuous=True)
    d0, H = next(iter(ans.H.items()))
    (A, B), ys = rz.transform(H, [P, P2], xs)
    res, q = rz.separating_plane([hm.signed_centre(A), hm.signed_centre(B)], ys)
    if not _certified(q, res):
        return Outcome(False, "the separation LP answer does not verify")
    both = len(ans.H) == 2
    if res.feasible != both:
        return Outcome(False, f"separating plane {res.feasible}, both orientations {both}")
    if res.feasible:
        from ...chirality.cheiral import complete_to_homography
        G = complete_to_homography(res.witness, fmpq(1))
        K = rz.DIAG_REVERSE @ G
        (A2, B2), zs = rz.transform(K, [A, B], ys)
        if rz.strong_violations(A2, B2, zs) or K.det() > 0:
            return Outcome(False, "the proof's H = A G is not an oppositely oriented strong realization")
        Hm = ans.H[-d0] @ H.inverse()  # map between the two LP realizations
        hplane = Hm.row(3)
        sep = all(sign(hplane.dot(hm.hat(c))) == sign(hplane.dot(hm.hat(hm.signed_centre(A))))
                  for c in (hm.signed_centre(B),))
        sep = sep and all(sign(hplane.dot(hm.hat(y))) == -sign(hplane.dot(hm.hat(hm.signed_centre(A))))
                          for y in ys)
        if not sep or Hm.det() > 0:
            return Outcome(False, "the plane sent to infinity between the two realizations does not separate")
    return Outcome(True, "", {"both": both, "plane": res.witness if res.feasible else None})


E2_P2 = [[1, 0, 0, -2], [0, 1, 0, 0], [0, 0, 1, 0]]
E3_P2 = [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 10]]


def _cube():
    return [hm.homogeneous((a, b, 5 + c)) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]


def _example(P2):
    return {"P": Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), "P2": Camera(P2), "xs": _cube()}


# =================================================================================================================
# §4:7 the cheiral inequalities
# =================================================================================================================

def check_equation_4_4(inst) -> Outcome:
    """(4.4) for delta = +1 and -1, as printed (after w_i, w'_i > 0): a solution h_4 completed to H with last row
    h_4 and sign det H = delta gives a strong realization (chi > 0 in both cameras), and a strong realization's H
    has its last row solving (4.4) for delta = sign det H (both directions, through (4.3)).  Each system is
    decided exactly (witness or certified Motzkin multipliers) and agrees with cheiral.py's decision."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not rz.sign_condition(P, P2, xs):
        return Outcome(True, "sign condition fails: (4.4) is not defined", vacuous=True)
    ans = rz.strong_realization(P, P2, xs)
    got = {}
    for d in (1, -1):
        q = rz.cheiral_inequalities(P, P2, xs, d)
        res = feasible(strict=q["strict"], n=4)
        if not _certified(q, res):
            return Outcome(False, f"delta = {d}: the answer does not verify")
        got[d] = res.feasible
        Pn, P2n, xn = q["normalised"]
        if res.feasible:
            h = res.witness
            from ...chirality.cheiral import complete_to_homography
            H = complete_to_homography(h, fmpq(d))  # det H^{-1} = d, so sign det H = d
            cams, ys = rz.transform(H, [Pn, P2n], xn)
            if rz.strong_violations(*cams, ys):
                return Outcome(False, f"delta = {d}: a solution of (4.4) does not give a strong realization")
        if d in ans.H:  # converse: the last row of a strong realization's H solves (4.4)
            h = ans.H[d].row(3)
            ok_rows = all(sum(a * b for a, b in zip(r, h)) > 0 for r in q["strict"])
            ok_neg = all(sum(a * b for a, b in zip(r, -h)) > 0 for r in q["strict"])
            if not (ok_rows or ok_neg):
                return Outcome(False, f"delta = {d}: a strong realization's h_4 does not solve (4.4) (nor -h_4)")
    if got != {d: d in ans.H for d in (1, -1)}:
        return Outcome(False, f"printed (4.4) feasibility {got}, cheiral.py {sorted(ans.H)}")
    return Outcome(True, "", {"feasible": got})


def check_printed_lp(inst) -> Outcome:
    """§4:7 'Solving the cheiral inequalities': maximise d with a^T h_4 >= d (a the rows of (4.4)) in the box
    -1 <= v_i <= 1; 'if a solution is found for which d > 0 then this will be a desired solution' — and d* > 0 iff
    (4.4) is solvable.  The LP optimum is certified (primal and dual) by check_lp; d* > 0 is compared with the
    exact feasibility decision, and the maximiser completes to a strong realization."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not rz.sign_condition(P, P2, xs):
        return Outcome(True, "sign condition fails", vacuous=True)
    out = {}
    for d in (1, -1):
        dstar, h, res, question = rz.cheiral_lp(P, P2, xs, d)
        if not check_lp(question, res):
            return Outcome(False, "the LP certificate does not verify")
        q = rz.cheiral_inequalities(P, P2, xs, d)
        fe = feasible(strict=q["strict"], n=4).feasible
        if (dstar > 0) != fe:
            return Outcome(False, f"delta = {d}: d* = {dstar} but (4.4) feasible = {fe}")
        if dstar > 0:
            from ...chirality.cheiral import complete_to_homography
            Pn, P2n, xn = q["normalised"]
            cams, ys = rz.transform(complete_to_homography(h, fmpq(d)), [Pn, P2n], xn)
            if rz.strong_violations(*cams, ys):
                return Outcome(False, "the LP maximiser does not give a strong realization")
        out[d] = dstar
    return Outcome(True, "", {"d_star": out})


def float_printed_lp(inst):
    """The whole §4:7 pipeline in float (normalisation, centres, (4.4), the LP with HiGHS) from the float data."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not rz.sign_condition(P, P2, xs):
        return None
    if optional_module("scipy.optimize") is None:
        return FloatOutcome.skipped_for("scipy")
    Pf, P2f, Xf = P.to_numpy(), P2.to_numpy(), [x.to_numpy() for x in xs]
    if not fl.sign_condition(Pf, P2f, Xf):
        return FloatOutcome(False, "float sign condition fails where the exact one holds")
    agree, notes = True, []
    for d in (1, -1):
        q = rz.cheiral_inequalities(P, P2, xs, d)
        dstar, _, got = fl.cheiral_lp(Pf, P2f, Xf, d)
        ex = feasible(strict=q["strict"], n=4).feasible
        agree = agree and got == ex
        notes.append(f"delta {d}: float d* = {dstar:.3g}, exact feasible {ex}")
    return FloatOutcome(agree, "; ".join(notes))


def check_simple_form(inst) -> Outcome:
    """§4:7: 'If the last component of h_4 is non-zero, then H can be chosen ... first three rows ±[I | 0]': with
    s = delta sign(v_4), H = [s [I | 0]; h_4^T] has det H = s v_4 ≐ delta and gives the strong realization."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not rz.sign_condition(P, P2, xs):
        return Outcome(True, "sign condition fails", vacuous=True)
    done = 0
    for d in (1, -1):
        q = rz.cheiral_inequalities(P, P2, xs, d)
        res = feasible(strict=q["strict"], n=4)
        if not res.feasible or res.witness[3] == 0:
            continue
        h = res.witness
        s = d * sign(h[3])
        H = Matrix([[s, 0, 0, 0], [0, s, 0, 0], [0, 0, s, 0], list(h)])
        if sign(H.det()) != d:
            return Outcome(False, "det H does not have the sign delta")
        Pn, P2n, xn = q["normalised"]
        cams, ys = rz.transform(H, [Pn, P2n], xn)
        if rz.strong_violations(*cams, ys):
            return Outcome(False, "±[I|0; h_4^T] does not give a strong realization")
        done += 1
    if not done:
        return Outcome(True, "no solution with v_4 != 0", vacuous=True)
    return Outcome(True, "", {"checked": done})


def check_equation_4_4_link(inst) -> Outcome:
    """Link to seed 000 Theorem 7: for finite cameras, (4.4) with delta = +1 (-1) is the strict system T_1 (T_2)
    of cheiral.py (rows sigma_i c_i and ±q_k of the signed reconstruction): every printed row is a positive
    multiple of eps times the corresponding T row, for one global eps = ±1 (h -> eps h)."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if P.det_G == 0 or P2.det_G == 0 or not rz.sign_condition(P, P2, xs):
        return Outcome(True, "camera at infinity or sign condition fails", vacuous=True)
    rec = Reconstruction([P, P2], xs)
    rs = sign_reconstruction(rec).signed
    T = theorem_6_systems(rs, strict_points=True)
    for d, name in ((1, "T1"), (-1, "T2")):
        printed = rz.cheiral_inequalities(P, P2, xs, d)["strict"]
        sysrows = list(T[name].S)
        # T rows: centres first, then points; printed: points first, then centres
        m = 2
        sysrows = sysrows[m:] + sysrows[:m]
        ratios = set()
        for a, b in zip(printed, sysrows):
            a, b = Vector(a), Vector(b)
            if not projectively_equal(a, b):
                return Outcome(False, f"{name}: a printed row is not proportional to the system's row")
            k = next(i for i in range(4) if b[i] != 0)
            ratios.add(sign(a[k] / b[k]))
        if len(ratios) != 1:
            return Outcome(False, f"{name}: the rows agree only up to mixed signs {ratios}")
    return Outcome(True, "")


# --- §4:7.1 -------------------------------------------------------------------------------------------------------

def check_quasi_affine_reconstruction(inst) -> Outcome:
    """§4:7.1: solving only x_i^T h_4 > 0 — h_4 = alpha p_3 + (1 - alpha) p'_3, 0 <= alpha <= 1 — gives a
    reconstruction related to the truth by a q.a. map (both decisions); all points then lie on one side of each
    camera (chi constant per camera, when the centre stays finite), behind camera 1 when delta c^T h_4 < 0
    (printed 'delta c^T h_4^T < 0')."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if not _feasible_truth(inst):
        return Outcome(True, "the truth is not in front of both cameras", vacuous=True)
    alpha = inst.get("alpha", fmpq(1, 2))
    delta = inst.get("delta", 1)
    H = rz.quasi_affine_reconstruction(P, P2, xs, alpha, delta)
    K = H @ inst["H0"]
    pts = inst["scene"]["points"]
    if not (hm.is_quasi_affine(K, pts) and hm.quasi_affine_by_hull(K, pts).quasi_affine):
        return Outcome(False, "the quasi-affine reconstruction is not q.a. w.r.t. the true points")
    Pn, P2n, xn = rz.normalise_weak_realization(P, P2, xs)
    cams, ys = rz.transform(H, [Pn, P2n], xn)
    h = H.row(3)
    if not all(h.dot(x) > 0 for x in xn):
        return Outcome(False, "h_4 does not solve x_i^T h_4 > 0")
    sides = []
    for A, c in zip(cams, (hm.signed_centre(Pn), hm.signed_centre(P2n))):
        if A.det_G == 0:
            sides.append(0)  # the centre went to infinity (h_4^T c = 0): chi = 0 for every point
            continue
        s = {hm.chi_sign(y, A) for y in ys}
        if len(s) != 1:
            return Outcome(False, "points on both sides of a camera")
        if (sign(H.det()) * h.dot(c) < 0) != (s == {-1}):
            return Outcome(False, "behind the camera iff delta c^T h_4 < 0 fails")
        sides.append(s.pop())
    return Outcome(True, "", {"alpha": alpha, "sides": sides})


def gen_qa_reconstruction(src) -> dict:
    inst = gen_two_view(src, extra_choices=((),))
    inst["alpha"] = src.choice((fmpq(0), fmpq(1, 3), fmpq(1, 2), fmpq(1)))
    inst["delta"] = src.choice((1, -1))
    return inst


def check_swap(inst) -> Outcome:
    """§4:7.1 algorithm: for a projective reconstruction with P = [I | 0] (the normal form computed from F and the
    images), swapping the last two coordinates of the points and the last two columns of the cameras gives a q.a.
    reconstruction: the map from the truth is q.a. w.r.t. the true points; camera 1's centre goes to infinity
    (h_4 = p_3 passes through it), so it is never a strong realization."""
    if not _feasible_truth(inst):
        return Outcome(True, "truth not in front of both cameras", vacuous=True)
    try:
        P, P2, xs, _ = rz.normal_form_realization(inst["F"], inst["us"], inst["vs"])
    except PointError:
        return Outcome(True, "a point at an epipole", vacuous=True)
    cams, ys = rz.swap_reconstruction([P, P2], xs)
    c2, y2 = rz.transform(rz.SWAP, [P, P2], xs)
    if [A.matrix for A in cams] != [A.matrix for A in c2] or ys != y2:
        return Outcome(False, "the swap is not the transformation by SWAP")
    pts = inst["scene"]["points"]
    K = _map_between(pts, ys) if len(pts) >= 5 else None
    if K is None:
        return Outcome(True, "fewer than five points in general position", vacuous=True)
    ok = hm.is_quasi_affine(K, pts) and hm.quasi_affine_by_hull(K, pts).quasi_affine
    ok = ok and cams[0].det_G == 0
    return Outcome(ok, "")


# =================================================================================================================
# §4:8-4:9
# =================================================================================================================

def gen_visibility(src) -> dict:
    """Cameras 1, 2 facing the points; camera 3 centred inside the point cloud (mixed visibility), in a random
    frame with random signs; a reference point visible in view 3."""
    for _ in range(100):
        sc = true_scene(src, m=2, n=src.integer(6, 10))
        cams, pts = sc["cameras"], sc["points"]
        centre = sum((p for p in pts), Vector([0, 0, 0, 0])) / len(pts)
        P3 = gen.camera_with_center(src, centre, 6)
        if any(P3.principal_plane.dot(x) == 0 for x in pts):
            continue
        vis = [P3.depth_sign(x) > 0 for x in pts]
        if any(vis):
            break
    H0 = projective_frame(src, pts, cams + [P3], src.choice(FRAME_MODES))
    wc, wx = weak_realization(src, cams + [P3], pts, H0)
    j0 = src.choice([j for j, v in enumerate(vis) if v])
    return {"cams": wc, "xs": wx, "visible": vis, "j0": j0, "truth": cams + [P3], "points": pts}


def check_proposition_4_21(inst) -> Outcome:
    """Prop. 4.21: w^1_j w^3_j has one sign over the points visible in view 3 (in any realization of views 1-2 and
    the third camera in its frame), and, as an iff with one reference point j0 known to be visible: x_j is
    visible in view 3 iff sign(w^1_j w^3_j) = sign(w^1_j0 w^3_j0)."""
    (P1, P2, P3), xs, vis = inst["cams"], inst["xs"], inst["visible"]
    prods = {sign(hm.camera_w(P1, x) * hm.camera_w(P3, x)) for x, v in zip(xs, vis) if v}
    pred = rz.visible_in_third_view(P1, P3, xs, inst["j0"])
    ok = len(prods) == 1 and pred == vis
    return Outcome(ok, "", {"visible": vis, "mixed": len(set(vis)) == 2})


def gen_ray_pair(src) -> dict:
    """A camera, two finite points on one ray through its centre (true frame), and a random frame H (det of both
    signs; camera centre not sent to infinity)."""
    P = gen.camera(src, 6, det_sign=src.choice((1, -1)))
    c = P.center
    while True:
        d = Vector(list(gen.integer_vector(src, 3, 6)) + [0])
        if P.principal_plane.dot(d) != 0:
            break
    ss = set()
    while len(ss) < 2:
        s = fmpq(src.integer(-12, 12), src.integer(1, 4))
        if s != 0:
            ss.add(s)
    x1, x2 = (c + d * s for s in ss)
    while True:
        H = gen.homography(src, 4, det_sign=src.choice((1, -1)))
        h = H.row(3)
        if h.dot(c) != 0 and h.dot(x1) != 0 and h.dot(x2) != 0:
            break
    return {"P": P, "x1": x1, "x2": x2, "H": H}


def check_proposition_4_22(inst) -> Outcome:
    """Prop. 4.22: of two points on a ray through the centre, the one nearer the front of the camera in the true
    scene has the greater chi in a frame of the same orientation (det H > 0), the smaller chi otherwise; exact
    form: sign(chi'(x1) - chi'(x2)) = sign(det H) sign(chi(x1) - chi(x2)).  'Nearer the front' is decided in the
    true frame: for points both in front, the smaller depth; in general the order along the ray starting at the
    centre towards the front (chi decreases from +inf through 0 at L_inf to -inf, Fig. 4.10)."""
    P, x1, x2, H = inst["P"], inst["x1"], inst["x2"], inst["H"]
    P2 = Camera(P.matrix @ H.inverse())
    a, b = hm.chi_cubed(x1, P), hm.chi_cubed(x2, P)
    a2, b2 = hm.chi_cubed(H @ x1, P2), hm.chi_cubed(H @ x2, P2)
    ok = sign(a2 - b2) == sign(H.det()) * sign(a - b)
    ok = ok and sign(hm.chi_value(H @ x1, P2) - hm.chi_value(H @ x2, P2)) == sign(a2 - b2)
    f1, f2 = P.depth_sign(x1) > 0, P.depth_sign(x2) > 0
    if f1 and f2:  # both in front: nearer = smaller depth w (normalised camera, x^)
        d1, d2 = (hm.camera_w(hm.normalized(P), x / x[3]) for x in (x1, x2))
        nearer = 0 if d1 < d2 else 1
        ok = ok and rz.nearer_point(P2, H @ x1, H @ x2, sign(H.det())) == nearer
    return Outcome(ok, "", {"det_H": sign(H.det()), "both_in_front": f1 and f2})


def check_orientation_determined(inst) -> Outcome:
    """§4:9 (text after Prop. 4.22): unless a plane separates the centres from the points, the orientation of the
    frame is determined: if exactly one delta is feasible in (4.4), the map from the frame to the true scene has
    det of sign delta (checked against the known H0: frame = H0 truth)."""
    if not _feasible_truth(inst):
        return Outcome(True, "truth not in front of both cameras", vacuous=True)
    o = rz.frame_orientation(inst["P"], inst["P2"], inst["xs"])
    if o is None:
        return Outcome(True, "both orientations available", vacuous=True)
    return Outcome(o == sign(inst["H0"].inverse().det()), "", {"orientation": o})


# =================================================================================================================
# §4:10 plane separation and cheiral sequences
# =================================================================================================================

def check_proposition_4_23(inst) -> Outcome:
    """Prop. 4.23 (both directions): for H q.a. w.r.t. {x0, x1} and a plane v through neither point, x0 and x1 are
    on the same side of v iff x0', x1' are on the same side of v' = H^{-T} v; the proof's identity
    v'^T x^'_i = v^T x^_i / w_i (with H x^_i = w_i x^'_i)."""
    H, pts, v = inst["H"], inst["points"][:2], inst["v"]
    if len(pts) < 2 or not hm.is_quasi_affine(H, pts):
        return Outcome(True, "H not q.a. w.r.t. the two points", vacuous=True)
    if any(v.dot(hm.hat(p)) == 0 for p in pts):
        return Outcome(True, "the plane passes through a point", vacuous=True)
    vp = H.inverse().T @ v
    img = [hm.hat(H @ p) for p in pts]
    ws = hm.w_values(H, pts)
    ok = all(vp.dot(q) == v.dot(hm.hat(p)) / w for p, q, w in zip(pts, img, ws))
    ok = ok and hm.same_side(v, *pts) == hm.same_side(vp, *img)
    return Outcome(ok, "", {"same_side": hm.same_side(v, *pts)})


def gen_prop_4_23(src) -> dict:
    inst = gen_composition(src)
    n = inst["n"]
    inst["points"] = inst["points"] + [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1])]
    inst["v"] = gen.integer_vector(src, n + 1, 6)
    return inst


def gen_sequence(src) -> dict:
    """N >= n+2 points of R^n (n = 2, 3, 4), the first n+2 in general position, some later points exactly on
    pi_inf(g) (eta = 0) or within 2^-k of it; a random H (q.a. or not) with all images finite."""
    n = src.choice((2, 2, 3, 3, 4))
    while True:
        pts = [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1]) for _ in range(n + 2)]
        try:
            G = hm.projective_basis_map(pts, cs.canonical_basis(n))
            break
        except PointError:
            continue
    for _ in range(src.integer(0, 4)):
        kind = src.choice(("random", "random", "on-plane", "near-plane"))
        q = Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1])
        if kind != "random":
            g = G.row(n)
            k = next((i for i in range(n) if g[i] != 0), None)
            if k is not None:
                q = list(q)
                q[k] = 0
                q[k] = -Vector(q).dot(g) / g[k]
                q = Vector(q)
                if kind == "near-plane":
                    q = q + Vector([int(i == k) for i in range(n)] + [0]) * fmpq(1, 2 ** src.integer(20, 40))
        pts.append(q)
    qa = src.boolean()
    for _ in range(gen.RETRIES):
        H = gen.invertible_matrix(src, n + 1, 4, det_sign=src.choice((1, -1)))
        ws = hm.w_values(H, pts)
        if any(w == 0 for w in ws):
            continue
        if qa and not (all(w > 0 for w in ws) or all(w < 0 for w in ws)):
            bump = 1 + max(abs(w) for w in ws)
            rows = [list(H.row(i)) for i in range(n)] + [list(H.row(n) + Vector([0] * n + [bump]))]
            H = Matrix(rows)
            if H.det() == 0:
                continue
        break
    return {"points": pts, "H": H, "n": n}


def check_theorem_4_24(inst) -> Outcome:
    """Thm 4.24 (both directions): with all eta_i != 0, h is q.a. (Def. 4.4 and Thm 4.5 agree) iff the cheiral
    sequences of {x_i} and {h(x_i)} agree up to one global sign; the proof's identity eta_i = eta'_i w_i with
    G = G' H.  Also (4.5): the value is invariant under q.a. maps."""
    pts, H = inst["points"], inst["H"]
    imgs = [hm.hat(H @ p) for p in pts]
    s, s2 = cs.cheiral_sequence(pts), cs.cheiral_sequence(imgs)
    if any(e == 0 for e in s.eta):
        return Outcome(True, "some eta_i = 0 (see theorem-4.24/eta-zero)", vacuous=True)
    qa = hm.is_quasi_affine(H, pts)
    if qa != hm.quasi_affine_by_hull(H, pts).quasi_affine:
        return Outcome(False, "Def. 4.4 and Thm 4.5 disagree")
    same = s.signs == s2.signs
    if qa != same:
        return Outcome(False, f"q.a. {qa} but sequences {s.signs} / {s2.signs}")
    # the proof: G = G' H (scale fixed on the first point), eta_i = eta'_i w_i
    Gp = s2.G
    k = (Gp @ H).entries()
    lam = next(a / b for a, b in zip(s.G.entries(), k) if b != 0)
    ws = hm.w_values(H, pts)
    ok = s.G == (Gp @ H) * lam and all(e == e2 * lam * w for e, e2, w in zip(s.eta, s2.eta, ws))
    ok = ok and (not qa or s.value == s2.value)
    return Outcome(ok, "", {"sequence": s.signs, "quasi_affine": qa})


def float_sequence(inst):
    pts = inst["points"]
    s = cs.cheiral_sequence(pts)
    et, got = fl.cheiral_sequence([p.to_numpy() for p in pts])
    return FloatOutcome(got == s.signs, f"float {got}, exact {s.signs}; min |eta| = {min(abs(et)):.3g}")


def e5_evidence() -> Outcome:
    """'This theorem is not true without the assumption that eta_i != 0': E5 — basis (0,0),(1,0),(0,1),(1,1);
    x = (0,0), (4/5,0), (0,1), (4/5,4/5), (4,0) with x_5 on pi_inf(g) (eta_5 = 0); h with last row (-1/2, 0, 1)
    gives the same cheiral sequence (+,+,+,+,0), yet w_5 < 0 so h is not q.a. (also by the hull LP)."""
    xs = [hm.homogeneous(p) for p in [(0, 0), (fmpq(4, 5), 0), (0, 1), (fmpq(4, 5), fmpq(4, 5)), (4, 0)]]
    H = Matrix([[1, 0, 0], [0, 1, 0], [fmpq(-1, 2), 0, 1]])
    img = [hm.hat(H @ x) for x in xs]
    a, b = cs.cheiral_sequence(xs), cs.cheiral_sequence(img)
    ok = a.signs == b.signs == (1, 1, 1, 1, 0) and not hm.is_quasi_affine(H, xs)
    ok = ok and not hm.quasi_affine_by_hull(H, xs).quasi_affine
    return Outcome(ok, "same sequence, not q.a.", {"eta": a.eta, "eta_image": b.eta, "w": hm.w_values(H, xs)})


def check_eta_zero(inst) -> Outcome:
    """Without eta_i != 0: the forward direction survives (q.a. => same sequence up to sign, zeros included, since
    eta_i = eta'_i w_i) and the zeros are common to both sequences; the converse fails (E5, and generated
    instances are counted)."""
    pts, H = inst["points"], inst["H"]
    imgs = [hm.hat(H @ p) for p in pts]
    s, s2 = cs.cheiral_sequence(pts), cs.cheiral_sequence(imgs)
    if all(e != 0 for e in s.eta):
        return Outcome(True, "all eta_i != 0", vacuous=True)
    zeros = [e == 0 for e in s.eta] == [e == 0 for e in s2.eta]
    qa = hm.is_quasi_affine(H, pts)
    ok = zeros and (not qa or s.signs == s2.signs)
    return Outcome(ok, "", {"quasi_affine": qa, "same": s.signs == s2.signs})


def check_cheiral_sequence_definition(inst) -> Outcome:
    """§4:10.1: G maps x_1..x_{n+2} to the basis; eta_i is the last coordinate of G x^_i (G x^_i = eta_i e^_i, with
    e^_i = g(x_i) for i > n+2); eta_i = 0 iff g(x_i) is at infinity; (4.5) codes the sequence injectively up to
    the global sign (balanced ternary); the binary display puts 0 for 'same side as x_1'."""
    pts = inst["points"]
    n = inst["n"]
    s = cs.cheiral_sequence(pts)
    E = cs.canonical_basis(n)
    ok = all(projectively_equal(s.G @ p, e) for p, e in zip(pts[:n + 2], E))
    for p, e in zip(pts, s.eta):
        y = s.G @ p
        ok = ok and y[n] == e and ((e == 0) == (y[n] == 0))
        if e != 0 and len(pts) > 0:
            ok = ok and (y / e)[n] == 1
    # (4.5) injective up to sign: decode balanced ternary
    v = sum(x * 3 ** i for i, x in enumerate(s.signs))
    dec = []
    for _ in s.signs:
        r = v % 3
        r = -1 if r == 2 else r
        dec.append(r)
        v = (v - r) // 3
    ok = ok and tuple(dec) == s.signs and s.value == abs(sum(x * 3 ** i for i, x in enumerate(s.signs)))
    b = cs.binary_string(s.signs)
    ok = ok and all((c == "0") == (x == s.signs[0]) for c, x in zip(b, s.signs) if x != 0)
    return Outcome(ok, "", {"sequence": s.signs, "value": s.value, "binary": b})


def gen_four_points(src) -> dict:
    while True:
        us = [Vector([fmpq(src.integer(-8, 8), src.integer(1, 3)), fmpq(src.integer(-8, 8), src.integer(1, 3)), 1])
              for _ in range(src.integer(4, 7))]
        if all(Matrix.from_columns([us[i], us[j], us[k]]).det() != 0
               for i, j, k in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))):
            return {"points": us}


def check_construction_2d(inst) -> Outcome:
    """§4:10.2: pi = <p_1234, p_1324> is pi_inf = g^{-1}(L_inf) (proportional to the last row of G), it is L_inf
    itself for the canonical basis, and the side signs xi_i are the cheiral sequence (also for points beyond the
    first four)."""
    us = inst["points"]
    pi = cs.rothwell_line(us)
    s = cs.cheiral_sequence(us)
    ok = projectively_equal(pi, s.G.row(2)) and cs.cheiral_sequence_2d(us) == s.signs
    ok = ok and projectively_equal(cs.rothwell_line(cs.canonical_basis(2)), Vector([0, 0, 1]))
    return Outcome(ok, "", {"sequence": s.signs})


def _count_check(n: int, printed_classes: int | None, printed_missing: int | None) -> Outcome:
    cnt = cs.enumerate_sequences(n)
    for s, res in cnt.excluded.items():
        if not _certified(cnt.questions[s], res):
            return Outcome(False, f"the certificate for {s} does not verify")
    for s, (l, pts) in cnt.occurring.items():
        res = feasible(**cnt.questions[s])
        if not _certified(cnt.questions[s], res) or cs.cheiral_sequence(pts).signs != s:
            return Outcome(False, f"the witness for {s} does not verify")
    mu = cs.basis_dependence(cs.canonical_basis(n))
    missing = cs.normalise_sign([sign(m) for m in mu])
    ok = cnt.classes == 2 ** (n + 1) - 1 and list(cnt.excluded) == [missing]
    if printed_classes is not None:
        ok = ok and cnt.classes == printed_classes
    if printed_missing is not None:
        ok = ok and len(cnt.excluded) == printed_missing
    # geometric classes (n = 2, 3): the witness point sets realise distinct classes, bijectively
    classes = {}
    if n in (2, 3):
        for s, (l, pts) in cnt.occurring.items():
            classes[s] = cs.configuration_class(pts)
        kinds = [c[0] for c in classes.values()]
        ok = ok and len(set(map(str, classes.values()))) == len(classes)
        ok = ok and kinds.count("interior") == n + 2
        if n == 3:
            bip = [c for c in classes.values() if c[0] == "bipyramid"]
            ok = ok and len(bip) == 10 and all(c[2] == 6 and c[3] == (3, 3, 4, 4, 4) for c in bip)
            ok = ok and len({c[1] for c in bip}) == 10
        else:
            ok = ok and kinds.count("convex") == 3
    return Outcome(ok, "", {"classes": cnt.classes, "missing": missing,
                            "certificates": {str(s): r.certificate for s, r in cnt.excluded.items()},
                            "witnesses": {cs.binary_string(s): [list(p) for p in pts]
                                          for s, (l, pts) in cnt.occurring.items()},
                            "geometric": {cs.binary_string(s): str(c) for s, c in classes.items()}})


def check_seven(inst) -> Outcome:
    """§4:10.2 / Fig. 4.11: 4 labelled points in the plane (no three collinear) fall into 7 quasi-affine classes
    (3 convex quadrilaterals by their diagonals, 4 with one point inside), distinguished by the cheiral sequence;
    of the 8 sequences up to sign one never occurs ((+,-,-,+), '0110', for the report's basis): a witness point
    set for each of the 7, a Gordan certificate for the 8th; the classes decided geometrically (hull LPs)."""
    return _count_check(2, 7, 1)


def check_fifteen(inst) -> Outcome:
    """§4:10.3: 5 points in R^3, no four coplanar: 15 = 5 + 10 classes (one point interior to the tetrahedron of the
    others, or a bipyramid with 6 faces, 9 edges and vertex degrees (4,4,4,3,3), chosen by its two apexes), all
    distinguished by the cheiral sequence, and one of the 16 sequences never occurs ((+,-,-,-,+) for the basis
    0, e1, e2, e3, (1,1,1))."""
    return _count_check(3, 15, 1)


def check_higher(inst) -> Outcome:
    """§4:10.3's question 'Does this observation hold in higher dimensions?': yes.  For n+2 points of R^n exactly
    2^{n+1} - 1 sequences occur up to sign and exactly one never does (±sign(mu), mu the dependency of the basis),
    decided by exact LP for each sign vector (witness point sets / Gordan certificates); instance n = 2..5; the
    general proof is in the docstring of exactchiral.chirality.cheiral_sequences."""
    return _count_check(inst["n"], None, None)


def check_radon(inst) -> Outcome:
    """The general-n argument on instances: for n+2 points, sign(eta_i) = eps sign(lambda_i) sign(mu_i) with
    lambda the affine (Radon) dependence of the points (sum lambda_i = 0) and mu the basis's; so sign(eta) is never
    ±sign(mu)."""
    pts = inst["points"][:inst["n"] + 2]
    s = cs.cheiral_sequence(pts)
    lam = cs.radon_dependence(pts)
    mu = cs.basis_dependence(cs.canonical_basis(inst["n"]))
    prod = cs.normalise_sign([sign(l) * sign(m) for l, m in zip(lam, mu)])
    ok = prod == s.signs and sum(lam) == 0 and s.signs != cs.normalise_sign([sign(m) for m in mu])
    return Outcome(ok, "", {"lambda": lam})


# --- §4:10.3 algorithm and §4:11 --------------------------------------------------------------------------------

def _sequence_from_views(A, B, pts, idx, estimate: bool):
    us = [A.matrix @ x for x in pts]
    vs = [B.matrix @ x for x in pts]
    F = estimate_fundamental(list(zip(us, vs))).tensor if estimate else fundamental_matrix(A, B)
    P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
    _, ys = rz.swap_reconstruction([P, P2], xs)
    return cs.cheiral_sequence([hm.hat(ys[i]) for i in idx]).signs


def gen_experiment(src) -> dict:
    sc = true_scene(src, m=3, n=src.integer(9, 12), height=6)
    pts = sc["points"]
    sets = []
    for _ in range(3):
        idx = list(range(len(pts)))
        for i in range(len(idx) - 1, 0, -1):
            j = src.integer(0, i)
            idx[i], idx[j] = idx[j], idx[i]
        sets.append(idx[:6])
    return {"scene": sc, "sets": sets}


def check_algorithm(inst) -> Outcome:
    """§4:10.3's four steps (projective reconstruction with P = [I | 0] from F estimated linearly from the image
    matches, quasi-affine reconstruction by the swap, map to the basis, eta) give the cheiral sequence of the true
    points (Thm 4.24: the reconstruction is q.a. equivalent to the truth)."""
    sc = inst["scene"]
    cams, pts = sc["cameras"], sc["points"]
    done = 0
    for idx in inst["sets"]:
        try:
            truth = cs.cheiral_sequence([pts[i] for i in idx]).signs
            got = _sequence_from_views(cams[0], cams[1], pts, idx, estimate=True)
        except (PointError, EstimationError):  # degenerate sets / F not determined by the matches
            continue
        if got != truth:
            return Outcome(False, f"set {idx}: from views {got}, truth {truth}")
        done += 1
    return Outcome(True, "", {"sets": done}, vacuous=done == 0)


def check_view_pairs(inst) -> Outcome:
    """§4:11: 'these invariant values were the same whether computed using the first pair of views or the second
    pair' (Thm 4.13 + Thm 4.24), on a synthetic three-view scene (the report's images are not available)."""
    sc = inst["scene"]
    cams, pts = sc["cameras"], sc["points"]
    done = 0
    for idx in inst["sets"]:
        try:
            a = _sequence_from_views(cams[0], cams[1], pts, idx, estimate=True)
            b = _sequence_from_views(cams[1], cams[2], pts, idx, estimate=True)
        except (PointError, EstimationError):
            continue
        if a != b:
            return Outcome(False, f"set {idx}: views 1-2 give {a}, views 2-3 give {b}")
        done += 1
    return Outcome(True, "", {"sets": done}, vacuous=done == 0)


# =================================================================================================================
# links with seed 000
# =================================================================================================================

def check_link_theorem_9(inst) -> Outcome:
    """Hartley's Thm 4.16 and seed 000's Thm 9 give the same verdict on the same instance (finite cameras): the
    sign of w_i w'_i is constant iff (n_1^T q_k)(n_2^T q_k) is (n_i^T q = det(G_i) w_i), and both agree with the
    solver."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    if P.det_G == 0 or P2.det_G == 0:
        return Outcome(True, "camera at infinity (seed 000 needs finite cameras)", vacuous=True)
    h = rz.sign_condition(P, P2, xs)
    prods = {(P.principal_ray.dot(q) * P2.principal_ray.dot(q) > 0) for q in xs}
    t9 = len(prods) == 1
    return Outcome(h == t9 == rz.strong_realization(P, P2, xs).feasible, "", {"verdict": h})


def check_link_strong_is_chiral(inst) -> Outcome:
    """Hartley's strong realization = seed 000's finite chiral reconstruction (Definition 5 with finite points):
    for finite cameras, chi(x_i; P) > 0 and chi(x_i; P') > 0 for all i iff every x_i is finite and in D_A
    (decided by Definition 1); checked on the given frame and on the solver's strong realizations."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    frames = [(P, P2, xs)]
    ans = rz.strong_realization(P, P2, xs)
    for H in ans.H.values():
        cams, ys = rz.transform(H, [P, P2], xs)
        frames.append((cams[0], cams[1], ys))
    checked = 0
    for A, B, ys in frames:
        if A.det_G == 0 or B.det_G == 0:
            continue
        strong = not rz.strong_violations(A, B, ys)
        arr = Arrangement([A, B])
        chiral_finite = all(y[3] != 0 for y in ys) and all(decide_definition_1(y, arr).inside for y in ys)
        if strong != chiral_finite:
            return Outcome(False, f"strong {strong}, finite chiral {chiral_finite}")
        checked += 1
    return Outcome(True, "", {"frames": checked}, vacuous=checked == 0)


def check_link_definition_7(inst) -> Outcome:
    """Hartley's Def. 4.4 (points of R^n, x^ with last coordinate 1) is seed 000's *strict* quasi-affinity
    (Definition 7: h in int K*_X ∪ int K*_{-X}), decided by the cone machinery independently: Hartley q.a. iff
    {h : ...} ... i.e. iff the strict system {x^_i^T y > 0} or {-x^_i^T y > 0} holds at y = h (membership of h in the
    interior of the dual cone, via exactchiral.cones.cone.Cone.dual_interior_contains)."""
    from ...cones.cone import Cone

    H, pts = inst["H"], inst["points"]
    h = H.row(H.nrows - 1)
    xh = [hm.hat(p) for p in pts]
    K = Cone([list(p) for p in xh])
    Kn = Cone([list(-p) for p in xh])
    mem = bool(K.dual_interior_contains(h)) or bool(Kn.dual_interior_contains(h))
    return Outcome(mem == hm.quasi_affine_by_hull(H, pts).quasi_affine, "", {"member": mem})


# =================================================================================================================
# registration
# =================================================================================================================

S42, S43, S44, S441, S442, S45, S46, S47, S471, S48, S49 = ("§4:2", "§4:3", "§4:4", "§4:4.1", "§4:4.2", "§4:5",
                                                          "§4:6", "§4:7", "§4:7.1", "§4:8", "§4:9")
S410, S4101, S4102, S4103, S411 = "§4:10", "§4:10.1", "§4:10.2", "§4:10.3", "§4:11"

register(claim(
    id="hartley-mundy/definition-4.1", source=_src(S42, "Definition 4.1"), kind="definition",
    statement="P = [M | v] is normalised iff det M > 0; then x is in front iff P x^ = w u^ with w > 0; any P is "
              "normalised by multiplying by -1; [I | 0] sees points with z > 0 in front.",
    check=check_definition_4_1, generate=gen_camera_point, default_instances=30))

register(claim(
    id="hartley-mundy/definition-4.2", source=_src(S42, "Definition 4.2"), kind="definition",
    statement="chi(x; P) = (det M)^{1/3} t / w is independent of the representatives of x and P; chi ≐ t det M / w; "
              "chi = 0 at infinity and for a camera at infinity; for normalised P and x = x^, chi ≐ w.",
    check=check_definition_4_2, generate=gen_camera_point, float_check=float_chi, default_instances=40))

register(claim(
    id="hartley-mundy/proposition-4.3", source=_src(S42, "Proposition 4.3"), kind="proposition",
    statement="x lies in front of P iff chi(x; P) > 0 (chi infinite on the principal plane).",
    check=check_proposition_4_3, generate=gen_camera_point, default_instances=30))

register(claim(
    id="hartley-mundy/definition-4.8", source=_src(S44, "Definition 4.8"), kind="definition",
    statement="c_P with c_i = (-1)^i det P^(i) satisfies det(P / v^T) = v^T c_P for all v, P c_P = 0 and "
              "c_4 = det M.",
    check=check_definition_4_8, generate=gen_signed_centre, proof="hartley_mundy_definition_4_8",
    expected="proved", default_instances=30))

register(claim(
    id="hartley-mundy/equation-4.1", source=_src(S44, "(4.1)"), kind="text claim",
    statement="chi(x; P) ≐ (e_4^T x)(e_4^T c_P) / w.",
    check=check_equation_4_1, generate=gen_camera_point, default_instances=30))

register(claim(
    id="hartley-mundy/equation-4.2", source=_src(S441, "(4.2)"), kind="text claim",
    statement="c_{P H^{-1}} = H c_P det H^{-1}.",
    check=check_equation_4_2, generate=gen_signed_centre, proof="hartley_mundy_equation_4_2", expected="proved",
    default_instances=30))

register(claim(
    id="hartley-mundy/equation-4.3", source=_src(S441, "(4.3)"), kind="text claim",
    statement="chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c) / w, delta = sign det H.",
    check=check_equation_4_3, generate=gen_signed_centre, proof="hartley_mundy_equation_4_3", expected="proved",
    default_instances=30))

register(claim(
    id="hartley-mundy/equation-4.2/agrees-with-chiral-domain-lemma-4", source=_src(S441, "(4.2) = seed 000 Lemma 4"),
    kind="text claim",
    statement="For finite cameras (4.2) is seed 000 Lemma 4 (2): A H^{-1} is finite iff h^T c_A != 0 and its "
              "normalised centre is H c_A / (h^T c_A).",
    check=check_equation_4_2_link, generate=gen_signed_centre, default_instances=30))

register(claim(
    id="hartley-mundy/theorem-4.5", source=_src(S43, "Definition 4.4, Theorem 4.5"), kind="theorem",
    statement="H is quasi-affine w.r.t. finite B (pi_inf misses conv B, Def. 4.4) iff the w_i with H x^_i = "
              "w_i x^'_i all have one sign.",
    check=check_theorem_4_5, generate=gen_quasi_affine, float_check=float_theorem_4_5, default_instances=40))

register(claim(
    id="hartley-mundy/definition-4.4/agrees-with-chiral-domain-definition-7",
    source=_src(S43, "Definition 4.4 = seed 000 Definition 7 (strict)"), kind="definition",
    statement="Hartley's quasi-affinity w.r.t. points of R^n is seed 000's strict quasi-affinity: the last row h "
              "lies in int K*_X ∪ int K*_{-X}.",
    check=check_link_definition_7, generate=gen_quasi_affine, default_instances=25))

register(claim(
    id="hartley-mundy/section-4.3/inverse-and-composition", source=_src(S43, "text after Definition 4.4"),
    kind="text claim",
    statement="If h is q.a. w.r.t. B then h^{-1} is q.a. w.r.t. h(B); if g is q.a. w.r.t. h(B) then g o h is q.a. "
              "w.r.t. B; q.a. maps w.r.t. a fixed B do not form a group.",
    check=check_composition_inverse, generate=gen_composition, default_instances=30))

register(claim(
    id="hartley-mundy/section-4.3/not-a-group", source=_src(S43, "text after Definition 4.4"), kind="text claim",
    statement="Quasi-affine projectivities w.r.t. a fixed B do not form a group.",
    check=lambda inst: not_a_group_evidence(), examples={"B = {0, 1} in R^1": {}}))

register(claim(
    id="hartley-mundy/section-4.3/convex-hull", source=_src(S43, "text after Def. 4.4; after Prop. 4.23"),
    kind="text claim",
    statement="A projectivity q.a. w.r.t. B is precisely one that preserves the convex hull of B.",
    check=check_hull_preserved, generate=gen_hull, default_instances=30))

register(claim(
    id="hartley-mundy/theorem-4.6", source=_src(S43, "Theorem 4.6"), kind="theorem",
    statement="If B lies in an object plane and entirely in front of a camera, the plane-to-image map is q.a. "
              "w.r.t. B.",
    check=check_theorem_4_6, generate=gen_planar, default_instances=25))

register(claim(
    id="hartley-mundy/proposition-4.7", source=_src(S43, "Proposition 4.7"), kind="proposition",
    statement="For two views of planar points there is H with H u^_i = w_i u^'_i and all w_i of one sign.",
    check=check_proposition_4_7, generate=gen_two_planar, default_instances=15))

register(claim(
    id="hartley-mundy/section-4.4/realizations", source=_src(S44, "epipolar configuration, weak/strong realization"),
    kind="definition",
    statement="(F, {u}, {u'}) with rank F = 2 and u'^T F u = 0 is an epipolar configuration; a weak realization "
              "(P, P', {x}) realises F and the matches; a strong one has chi(x_i; P) > 0 and chi(x_i; P') > 0, "
              "which forces the points and the centres to be finite.",
    check=check_realizations, generate=gen_two_view, float_check=float_sign_condition, default_instances=25,
    erratum=Erratum(
        printed="A strong realization is a weak realization with 'chi(x_i; P) > 0 and chi(x_i; P) > 0 for all i. "
                "This condition implies that the points and the camera centres are at finite points.'",
        corrected="chi(x_i; P) > 0 and chi(x_i; P') > 0 for all i (then the points and both centres are finite).",
        evidence=strong_typo_evidence,
        errata_id="E22 seed 002 §4:4: strong realization printed with chi(x_i; P) twice")))

register(claim(
    id="hartley-mundy/section-4.4/strong-realization-is-finite-chiral-reconstruction",
    source=_src(S44, "strong realization = seed 000 §5.1 finite chiral reconstruction"), kind="definition",
    statement="Hartley's strong realization is seed 000's finite chiral reconstruction (every point finite and in "
              "the chiral domain D_A, Definitions 1 and 5).",
    check=check_link_strong_is_chiral, generate=gen_two_view, default_instances=20))

register(claim(
    id="hartley-mundy/proposition-4.9", source=_src(S441, "Proposition 4.9"), kind="proposition",
    statement="An affine H with det H > 0 preserves the cheirality of every point; with det H < 0 it reverses it.",
    check=check_proposition_4_9, generate=lambda src: gen_affine_or_projective(src, True), default_instances=30))

register(claim(
    id="hartley-mundy/proposition-4.10", source=_src(S441, "Proposition 4.10"), kind="proposition",
    statement="For det H > 0 the cheirality of x is preserved iff x lies on the same side of pi_inf as the camera "
              "centre.",
    check=check_proposition_4_10, generate=lambda src: gen_affine_or_projective(src, False), default_instances=40))

register(claim(
    id="hartley-mundy/theorem-4.11", source=_src(S442, "Theorem 4.11"), kind="theorem",
    statement="Two strong realizations of one epipolar configuration are related by a projectivity q.a. w.r.t. the "
              "points.",
    check=check_theorem_4_11, generate=lambda src: gen_two_view(src, ((), ((-1, -1),)), (5, 7)),
    default_instances=12))

register(claim(
    id="hartley-mundy/corollary-4.12", source=_src(S442, "Corollary 4.12"), kind="corollary",
    statement="If the true points are in front of both true cameras, any strong realization is related to the "
              "truth by a quasi-affine map.",
    check=check_corollary_4_12, generate=gen_two_view, default_instances=15))

register(claim(
    id="hartley-mundy/theorem-4.13", source=_src(S442, "Theorem 4.13"), kind="theorem",
    statement="Strong realizations from different image pairs of one point set are related by a q.a. map.",
    check=check_theorem_4_13, generate=gen_three_view, default_instances=8))

register(claim(
    id="hartley-mundy/proposition-4.14", source=_src(S45, "Proposition 4.14"), kind="proposition",
    statement="In a realization of a feasible epipolar configuration w_i w'_i has the same sign for all i.",
    check=check_proposition_4_14, generate=gen_two_view, default_instances=15))

register(claim(
    id="hartley-mundy/theorem-4.16", source=_src(S45, "Condition 4.15, Theorem 4.16"), kind="theorem",
    statement="Under Condition 4.15 (automatic for finitely many finite image points) an epipolar configuration is "
              "feasible iff w_i w'_i has the same sign for all i, in any realization.",
    check=check_theorem_4_16, generate=gen_two_view, float_check=float_sign_condition, default_instances=30,
    examples={"E2 (stereo)": _example(E2_P2), "E3 (facing)": _example(E3_P2)}))

register(claim(
    id="hartley-mundy/condition-4.15", source=_src(S45, "Condition 4.15 and the text after it"), kind="condition",
    statement="For finite point sets both conditions of 4.15 hold trivially (finitely many finite image points are "
              "bounded; a finite set has no limit point, and no x_i is a camera centre since a centre cannot be "
              "imaged); the first is independent of the weak realization (image coordinates are unchanged under "
              "a homography: (P H^-1)(H x) = P x), and so is the second (c_{P H^-1} = H c_P det H^-1, and "
              "H x_i ≈ H c_P iff x_i ≈ c_P).",
    check=check_condition_4_15, generate=gen_condition_4_15, default_instances=20))

register(claim(
    id="hartley-mundy/theorem-4.16/constructive-proof", source=_src(S45, "proof of Theorem 4.16, Figs 4.4-4.7"),
    kind="text claim",
    statement="The two-step construction (pi_inf through the line of the principal planes; then a plane separating "
              "the centres but not X, or diag(-1,-1,-1,1)) turns any weak realization satisfying the sign "
              "condition into a strong one.",
    check=check_constructive_proof, generate=gen_constructive, default_instances=30,
    examples={"E2": _example(E2_P2), "E3": _example(E3_P2)}))

register(claim(
    id="hartley-mundy/theorem-4.16/figures-4.5-4.7", source=_src(S45, "Figs 4.5, 4.6, 4.7 (captions)"),
    kind="figure",
    statement="If X is in front of the first camera and behind the second, a plane just behind / just in front of / "
              "oblique through the first principal plane (second centre behind / in front of / on it) separates "
              "the centres but not X.",
    check=check_step_two, generate=gen_step_two, default_instances=30))

register(claim(
    id="hartley-mundy/section-4.5/epipolar-constraint-not-sufficient", source=_src(S45, "opening of §4:5"),
    kind="text claim",
    statement="The epipolar constraint u'^T F u = 0 (rank F = 2) is not sufficient for a set of correspondences to "
              "be realizable by a real scene.",
    check=check_counterexample, generate=gen_counterexample, examples={"E1": e1_instance},
    default_instances=8))

register(claim(
    id="hartley-mundy/theorem-4.16/agrees-with-chiral-domain-theorem-9",
    source=_src(S45, "Theorem 4.16 = seed 000 Theorem 9"), kind="theorem",
    statement="Hartley's Theorem 4.16 and seed 000's Theorem 9 give the same verdicts on the same instances.",
    check=check_link_theorem_9, generate=gen_two_view, default_instances=20))

register(claim(
    id="hartley-mundy/proposition-4.17", source=_src(S46, "Proposition 4.17"), kind="proposition",
    statement="det J = det H / w^4 in P^3, so h is orientation-preserving at every point of R^3 - pi_inf iff "
              "det H > 0.",
    check=check_jacobian, generate=lambda src: gen_jacobian(src, 3), proof="hartley_mundy_proposition_4_17",
    expected="proved", default_instances=4))

register(claim(
    id="hartley-mundy/proposition-4.18", source=_src(S46, "Proposition 4.18"), kind="proposition",
    statement="det J = det H / w^3 in P^2, so h is orientation-preserving at u iff w det H > 0.",
    check=check_jacobian, generate=lambda src: gen_jacobian(src, 2), proof="hartley_mundy_proposition_4_18",
    expected="proved", default_instances=5))

register(claim(
    id="hartley-mundy/section-4.6/p3-orientable", source=_src(S46, "text after Proposition 4.17"), kind="text claim",
    statement="P^3 is orientable -- the charts U_k = {x_k != 0}, psi_k = (eps_k x_j1, x_j2, x_j3) / x_k with "
              "eps_k = (-1)^k, form an oriented atlas (transition Jacobians 1/w^4 > 0) -- and h is orientation-"
              "preserving on the whole of P^3 iff det H > 0 (det J = det(H)/w^4 in every pair of charts); P^2 is "
              "different: its analogous transition Jacobians (-1)^(k+l)/w^3 take both signs on every overlap "
              "whatever the chart signs, and det J = det(H)/w^3 changes sign with w (Prop. 4.18).",
    check=check_p3_orientable, generate=gen_orientation, float_check=float_orientation,
    proof="hartley_mundy_section_4_6_orientable", expected="proved", default_instances=6))

register(claim(
    id="hartley-mundy/corollary-4.19", source=_src(S46, "Corollary 4.19"), kind="corollary",
    statement="A q.a. map of P^2 w.r.t. {u_i} is orientation-preserving at all u_i or reversing at all; with "
              "det H > 0 it is preserving iff all w_i > 0 (two images from the same side of a planar object).",
    check=check_corollary_4_19, generate=gen_corollary_4_19, default_instances=12))

register(claim(
    id="hartley-mundy/theorem-4.20", source=_src(S46, "Theorem 4.20"), kind="theorem",
    statement="An oppositely oriented strong realization exists iff some plane has both centres on one side and "
              "all points on the other.",
    check=check_theorem_4_20, generate=gen_two_view, default_instances=20,
    examples={"E2 (both orientations)": _example(E2_P2), "E3 (unique)": _example(E3_P2)}))

register(claim(
    id="hartley-mundy/equation-4.4", source=_src(S47, "(4.4)"), kind="text claim",
    statement="A weak realization (normalised w_i, w'_i > 0) becomes strong under H (last row h_4, sign det H = "
              "delta) iff x_i^T h_4 > 0, delta c^T h_4 > 0, delta c'^T h_4 > 0; solve for delta = +1 and -1.",
    check=check_equation_4_4, generate=gen_two_view, default_instances=20,
    examples={"E2": _example(E2_P2), "E3": _example(E3_P2)}))

register(claim(
    id="hartley-mundy/equation-4.4/is-chiral-domain-theorem-7", source=_src(S47, "(4.4) = seed 000 Theorem 7"),
    kind="text claim",
    statement="The cheiral inequalities (4.4) for delta = +1 / -1 are seed 000's cone conditions (Theorem 7) with "
              "K_Q^* replaced by its interior: the strict systems T_1 / T_2 of the signed reconstruction.",
    check=check_equation_4_4_link, generate=gen_two_view, default_instances=20))

register(claim(
    id="hartley-mundy/section-4.7/linear-program", source=_src(S47, "Solving the Cheiral Inequalities"),
    kind="algorithm",
    statement="Maximise d subject to a^T h_4 >= d for the rows a of (4.4) and -1 <= v_i <= 1; a solution with "
              "d > 0 is a desired solution.",
    check=check_printed_lp, generate=gen_two_view, float_check=float_printed_lp, default_instances=15,
    examples={"E2": _example(E2_P2), "E3": _example(E3_P2)}))

register(claim(
    id="hartley-mundy/section-4.7/simple-form", source=_src(S47, "text after (4.4)"), kind="text claim",
    statement="If the last component of h_4 is nonzero, H can be chosen with first three rows ±[I | 0].",
    check=check_simple_form, generate=gen_two_view, default_instances=15))

register(claim(
    id="hartley-mundy/section-4.7.1/quasi-affine-reconstruction", source=_src(S471, "§4:7.1"), kind="text claim",
    statement="Solving only x_i^T h_4 > 0 (e.g. h_4 = alpha p_3 + (1 - alpha) p'_3) gives a quasi-affine "
              "reconstruction; all points then lie on one side of each camera (behind the first if "
              "delta c^T h_4 < 0).",
    check=check_quasi_affine_reconstruction, generate=gen_qa_reconstruction, default_instances=20))

register(claim(
    id="hartley-mundy/section-4.7.1/swap", source=_src(S471, "the algorithm for P = [I | 0]"), kind="algorithm",
    statement="For a projective reconstruction with P = [I | 0], swapping the last two coordinates of every point "
              "and the last two columns of every camera gives a quasi-affine reconstruction.",
    check=check_swap, generate=lambda src: gen_two_view(src, ((),), (5, 8)), default_instances=15))

register(claim(
    id="hartley-mundy/proposition-4.21", source=_src(S48, "Proposition 4.21"), kind="proposition",
    statement="w^1_j w^3_j has the same sign for all points visible in the third view (and, with one reference "
              "point known visible, this decides visibility).",
    check=check_proposition_4_21, generate=gen_visibility, default_instances=20))

register(claim(
    id="hartley-mundy/proposition-4.22", source=_src(S49, "Proposition 4.22, Fig. 4.10"), kind="proposition",
    statement="Of two points with the same image, the one nearer the front has the greater chi in a frame of the "
              "true orientation and the smaller chi in a frame of the opposite orientation.",
    check=check_proposition_4_22, generate=gen_ray_pair, proof="hartley_mundy_proposition_4_22",
    expected="proved", default_instances=30))

register(claim(
    id="hartley-mundy/section-4.9/orientation-determined", source=_src(S49, "text after Proposition 4.22"),
    kind="text claim",
    statement="Unless a plane separates the camera centres from the points, the orientation of a projective "
              "reconstruction (the sign of det of its map to the truth) is determined, by the LPs of §4:7.",
    check=check_orientation_determined,
    generate=lambda src: gen_two_view(src, ((),), (3, 7), kind=src.choice(("surrounding", None))),
    default_instances=20))

register(claim(
    id="hartley-mundy/proposition-4.23", source=_src(S410, "Proposition 4.23"), kind="proposition",
    statement="Quasi-affine maps preserve the separation of two points by a plane.",
    check=check_proposition_4_23, generate=gen_prop_4_23, default_instances=30))

register(claim(
    id="hartley-mundy/section-4.10.1/cheiral-sequence", source=_src(S4101, "definition, (4.5)"), kind="definition",
    statement="With G mapping the first n+2 points to the basis, G x^_i = eta_i e^_i; the cheiral sequence is "
              "(sign eta_i), coded by (4.5) = |sum sign(eta_i) 3^{i-1}|.",
    check=check_cheiral_sequence_definition, generate=gen_sequence, default_instances=25))

register(claim(
    id="hartley-mundy/theorem-4.24", source=_src(S4101, "Theorem 4.24"), kind="theorem",
    statement="With all eta_i != 0, h is quasi-affine iff eta_i ≐ eps eta'_i for one eps = ±1.",
    check=check_theorem_4_24, generate=gen_sequence, float_check=float_sequence, default_instances=40))

register(claim(
    id="hartley-mundy/theorem-4.24/eta-zero", source=_src(S4101, "text after Theorem 4.24"), kind="text claim",
    statement="Theorem 4.24 is not true without the assumption eta_i != 0.",
    check=lambda inst: e5_evidence() if inst.get("e5") else check_eta_zero(inst), generate=gen_sequence,
    examples={"E5": {"e5": True}}, default_instances=40))

register(claim(
    id="hartley-mundy/section-4.10.2/construction", source=_src(S4102, "Rothwell's construction"),
    kind="text claim",
    statement="pi = <p_1234, p_1324> is pi_inf = h^{-1}(L_inf) (L_inf for the canonical basis), and the sides of pi "
              "give the cheiral sequence.",
    check=check_construction_2d, generate=gen_four_points, default_instances=30))

register(claim(
    id="hartley-mundy/section-4.10.2/seven-configurations", source=_src(S4102, "Fig. 4.11"), kind="figure",
    statement="Four labelled points in the plane have 7 quasi-affine classes, all distinguished by the cheiral "
              "sequence; one of the 8 sequences never occurs.",
    check=check_seven, examples={"n = 2": {}}))

register(claim(
    id="hartley-mundy/section-4.10.3/fifteen-configurations", source=_src(S4103, "5 points in R^3"),
    kind="text claim",
    statement="Five points in R^3 (no four coplanar) have 15 = 5 + 10 quasi-affine classes, distinguished by the "
              "cheiral sequence; one of the 16 sequences cannot occur.",
    check=check_fifteen, examples={"n = 3": {}}))

register(claim(
    id="hartley-mundy/section-4.10.3/higher-dimensions", source=_src(S4103, "'Does this observation hold in higher "
                                                                    "dimensions?'"),
    kind="text claim",
    statement="For n+2 points in R^n exactly one cheiral sequence (up to sign) never occurs: 2^{n+1} - 1 classes.",
    check=check_higher, examples={f"n = {n}": {"n": n} for n in (2, 3, 4, 5)}))

register(claim(
    id="hartley-mundy/section-4.10.3/radon-form", source=_src(S4103, "the count, general n (our proof)"),
    kind="text claim",
    statement="For n+2 points sign(eta_i) = eps sign(lambda_i) sign(mu_i) (lambda the Radon dependence of the "
              "points, mu the basis's), so the sequence ±sign(mu) never occurs.",
    check=check_radon, generate=gen_sequence, default_instances=30))

register(claim(
    id="hartley-mundy/section-4.10.3/algorithm", source=_src(S4103, "four steps"), kind="algorithm",
    statement="Projective reconstruction with P = [I | 0], swap to a quasi-affine reconstruction, map to the "
              "basis, eta: the cheiral sequence of a point set from two views.",
    check=check_algorithm, generate=gen_experiment, default_instances=6))

register(claim(
    id="hartley-mundy/section-4.11/view-pairs-agree", source=_src(S411, "experimental results"), kind="text claim",
    statement="The cheiral sequences computed from the first and from the second pair of views agree.",
    check=check_view_pairs, generate=gen_experiment, default_instances=6))

