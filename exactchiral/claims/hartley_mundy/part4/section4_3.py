"""Seed 002 (Hartley & Mundy) §4:3: quasi-affine maps (Definition 4.4, Theorem 4.5, the text after them:
inverse and composition, not a group, the convex hull), planar objects (Theorem 4.6, Proposition 4.7), and
Definition 4.4 as seed 000's strict quasi-affinity (Definition 7)."""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality.hartley_scenes import planar_scene
from ....floating import hartley as fl
from ....numbers import Matrix, Vector, projectively_equal
from ..._shapes import checks_under, direction, iff
from ...base import FloatOutcome, Outcome, checks
from ._common import _src, _certified, gen_quasi_affine, gen_composition, S43


def float_theorem_4_5(inst):
    H, pts = inst["H"].to_numpy(), [p.to_numpy() for p in inst["points"]]
    ws = fl.w_values(H, pts)
    got = fl.quasi_affine_by_signs(H, pts)
    ex = hm.quasi_affine_by_signs(inst["H"], inst["points"]).quasi_affine
    return FloatOutcome(got == ex, f"float {got}, exact {ex}, min |w| = {min(abs(ws)):.3g}")


@checks("hartley-mundy/theorem-4.5", _src(S43, "Definition 4.4, Theorem 4.5"), "theorem", generate=gen_quasi_affine,
        float_check=float_theorem_4_5, default_instances=40, directions={"if": 10, "only_if": 10})
def check_theorem_4_5(inst) -> Outcome:
    """H is quasi-affine w.r.t. finite B (pi_inf misses conv B, Def. 4.4) iff the w_i with H x^_i = w_i x^'_i all have
    one sign.

    Definition 4.4 (pi_inf misses the convex hull, decided by exact LP with a witness or a Motzkin certificate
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
                       {"w": b.w}, direction=direction(a.quasi_affine))
    return Outcome(True, "" if hyp else "a point on pi_inf: both say not quasi-affine",
                   {"quasi_affine": a.quasi_affine, "w": b.w, "mode": inst["mode"]},
                   direction=direction(a.quasi_affine))


def quasi_affine_h(inst) -> bool:
    """The hypothesis "h is quasi-affine w.r.t. B" (Theorem 4.5's sign test)."""
    return hm.is_quasi_affine(inst["H"], inst["points"])


@checks_under("hartley-mundy/section-4.3/inverse-and-composition", _src(S43, "text after Definition 4.4"), "text claim",
              generate=gen_composition, hypothesis=quasi_affine_h, default_instances=30)
def check_composition_inverse(inst) -> Outcome:
    """If h is q.a. w.r.t. B then h^{-1} is q.a. w.r.t. h(B); if g is q.a. w.r.t. h(B) then g o h is q.a. w.r.t. B; q.a.
    maps w.r.t. a fixed B do not form a group.

    §4:3: if h is q.a. w.r.t. B then h^{-1} is q.a. w.r.t. h(B); if moreover g is q.a. w.r.t. h(B) then g o h is
    q.a. w.r.t. B (decided by Def. 4.4 and Thm 4.5)."""
    H, pts = inst["H"], inst["points"]
    hB = [hm.hat(H @ p) for p in pts]
    ok = hm.is_quasi_affine(H.inverse(), hB) and hm.quasi_affine_by_hull(H.inverse(), hB).quasi_affine
    Gm = inst["G"]
    g_qa = hm.is_quasi_affine(Gm, hB)
    if g_qa:
        ok = ok and hm.is_quasi_affine(Gm @ H, pts) and hm.quasi_affine_by_hull(Gm @ H, pts).quasi_affine
    return Outcome(ok, "" if ok else "an inverse or a composition is not quasi-affine", {"g_quasi_affine": g_qa})


def gen_hull(src):
    inst = gen_quasi_affine(src)
    inst["lams"] = [src.integer(0, 4) + 1 for _ in range(4)]
    return inst


@checks("hartley-mundy/section-4.3/convex-hull", _src(S43, "text after Def. 4.4; after Prop. 4.23"), "text claim",
        generate=gen_hull, default_instances=30, directions={"if": 7, "only_if": 7})
def check_hull_preserved(inst) -> Outcome:
    """A projectivity q.a. w.r.t. B is precisely one that preserves the convex hull of B.

    §4:3 / after Prop. 4.23: a q.a. h maps conv(B) onto conv(h(B)) (a hull point z = sum lambda_i x^_i goes to
    the hull point with coefficients lambda_i w_i / sum lambda_j w_j; and the Def. 4.4 witness of a non-q.a. h is a
    hull point sent to infinity, so the hull is not preserved); both directions, q.a. or not."""
    H, pts = inst["H"], inst["points"]
    n = inst["n"]
    a = hm.quasi_affine_by_hull(H, pts)
    if not a.quasi_affine:
        z = a.hull_point
        return Outcome((H @ z)[n] == 0, "a hull point goes to infinity", {"quasi_affine": False}, direction="if")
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
    ok = comb == hz and all(c >= 0 for c in coef) and res.feasible and _certified(q, res)
    return Outcome(ok, "" if ok else "the image of a hull point is not the hull point of the images",
                   {"quasi_affine": True}, direction="only_if")


def gen_planar(src) -> dict:
    """A plane with points, and a camera facing a random point of the plane's point set (most points in front;
    some instances have points on both sides of the principal plane)."""
    sc = planar_scene(src, n=src.integer(3, 7))
    want_front = src.integer(0, 2) > 0
    for k in range(200):
        P = _camera_facing(src, sc["x"][0])
        if P is None:
            continue
        A = P.matrix @ sc["E"]
        if A.det() != 0 and all(P.principal_plane.dot(x) != 0 for x in sc["x"]):
            if not want_front or all(P.depth_sign(x) > 0 for x in sc["x"]) or k == 199:
                break
    sc["P"] = P
    return sc


def _camera_facing(src, x):
    """A random camera with x in front of it (mirrored if needed), or None when x falls on its principal plane."""
    P = gen.camera(src, 6)
    if P.principal_plane.dot(x) == 0:
        return None
    return gen.mirrored(P) if P.depth_sign(x) < 0 else P


@checks("hartley-mundy/theorem-4.6", _src(S43, "Theorem 4.6"), "theorem", generate=gen_planar, default_instances=25)
def check_theorem_4_6(inst) -> Outcome:
    """If B lies in an object plane and entirely in front of a camera, the plane-to-image map is q.a. w.r.t. B.

    Thm 4.6: B in an object plane and entirely in front of P => the plane-to-image map A = P E is q.a. w.r.t. B
    (decided by the hull LP of Def. 4.4, certified).  Instances with B on both sides of the principal plane check
    the proof's converse reasoning: the line L = h^{-1}(L_inf) (principal plane ∩ object plane) then meets the
    hull; instances with B entirely behind the camera check the proof's other side: B is still on one side of L,
    so A is q.a. too."""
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
    return Outcome(a.quasi_affine, "" if a.quasi_affine else "B behind the camera (one side of L) but A is not q.a.",
                   {"quasi_affine": a.quasi_affine, "behind": True})


def gen_two_planar(src) -> dict:
    """Two cameras (random, mirrored to face the first point) seeing every planar point in front; the points are
    resampled until both cameras see all of them."""
    for _ in range(100):
        sc = gen_planar(src)
        cams = []
        for _ in range(2):
            for _ in range(100):
                P = _camera_facing(src, sc["x"][0])
                if P is not None and (P.matrix @ sc["E"]).det() != 0:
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


def _image_points(inst) -> tuple:
    P, P2, xs = inst["P"], inst["P2"], inst["x"]
    return [hm.hat(P.matrix @ x) for x in xs], [hm.hat(P2.matrix @ x) for x in xs]


def visible_in_general_position(inst) -> bool:
    """The hypothesis of Prop. 4.7: every point is in front of both cameras, and the first four image points (the
    correspondences H is computed from) have no three collinear."""
    P, P2, xs = inst["P"], inst["P2"], inst["x"]
    if len(xs) < 4 or not all(P.depth_sign(x) > 0 and P2.depth_sign(x) > 0 for x in xs):
        return False
    us, _ = _image_points(inst)
    return all(Matrix.from_columns([us[i], us[j], us[k]]).det() != 0
               for i, j, k in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)))


@checks_under("hartley-mundy/proposition-4.7", _src(S43, "Proposition 4.7"), "proposition", generate=gen_two_planar,
              hypothesis=visible_in_general_position, default_instances=15)
def check_proposition_4_7(inst) -> Outcome:
    """For two views of planar points there is H with H u^_i = w_i u^'_i and all w_i of one sign.

    Prop. 4.7: for two views of planar points (visible in both), the H computed from four image correspondences
    maps every u^_i to w_i u^'_i with all w_i of one sign."""
    us, vs = _image_points(inst)
    H = hm.planar_homography(us, vs)
    ws = [(H @ u)[2] for u in us]
    ok = all(projectively_equal(H @ u, v) for u, v in zip(us, vs))
    ok = ok and (all(w > 0 for w in ws) or all(w < 0 for w in ws))
    return Outcome(ok, "" if ok else "H does not map the u_i to the u'_i with one sign of w", {"w": ws})


@checks("hartley-mundy/definition-4.4/agrees-with-chiral-domain-definition-7",
        _src(S43, "Definition 4.4 = seed 000 Definition 7 (strict)"), "definition", generate=gen_quasi_affine,
        default_instances=25, directions={"if": 6, "only_if": 6})
def check_link_definition_7(inst) -> Outcome:
    """Hartley's quasi-affinity w.r.t. points of R^n is seed 000's strict quasi-affinity: the last row h lies in int
    K*_X ∪ int K*_{-X}.

    Hartley's Def. 4.4 (points of R^n, x^ with last coordinate 1) is seed 000's *strict* quasi-affinity
    (Definition 7: h in int K*_X ∪ int K*_{-X}), decided by the cone machinery independently: Hartley q.a. iff
    {h : ...} ... i.e. iff the strict system {x^_i^T y > 0} or {-x^_i^T y > 0} holds at y = h (membership of h in the
    interior of the dual cone, via exactchiral.cones.cone.Cone.dual_interior_contains)."""
    from ....cones.cone import Cone

    H, pts = inst["H"], inst["points"]
    h = H.row(H.nrows - 1)
    xh = [hm.hat(p) for p in pts]
    K = Cone([list(p) for p in xh])
    Kn = Cone([list(-p) for p in xh])
    mem = bool(K.dual_interior_contains(h)) or bool(Kn.dual_interior_contains(h))
    return iff(hm.quasi_affine_by_hull(H, pts).quasi_affine, mem, "Hartley q.a. vs h in int K*_X or int K*_-X")


@checks("hartley-mundy/section-4.3/not-a-group", _src(S43, "text after Definition 4.4"), "text claim",
        examples={"B = {0, 1} in R^1": {}})
def check_not_a_group(inst) -> Outcome:
    """Quasi-affine projectivities w.r.t. a fixed B do not form a group.

    §4:3: q.a. maps w.r.t. one fixed B do not form a group: B = {0, 1} in R^1 and h: x -> x / (1 - x/2)
    (pi_inf at x = 2) is q.a. w.r.t. B, but h o h (pi_inf at x = 1, a point of B) is not (both decisions)."""
    B = [Vector([0, 1]), Vector([1, 1])]
    h = Matrix([[1, 0], [fmpq(-1, 2), 1]])
    ok = hm.is_quasi_affine(h, B) and not hm.is_quasi_affine(h @ h, B)
    ok = ok and hm.quasi_affine_by_hull(h, B).quasi_affine and not hm.quasi_affine_by_hull(h @ h, B).quasi_affine
    return Outcome(ok, "h and h are q.a. w.r.t. B, h o h is not", {"h": h, "hh": h @ h})
