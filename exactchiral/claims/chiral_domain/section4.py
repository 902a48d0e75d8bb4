"""Seed 000 §4 (the chiral joint image) with the §7 proofs for it: Definitions 2-4, Theorems 3-5, Remarks 6-7,
Lemmas 1-3 and 6-8, Example 2 and Figs. 6-7.

The closure of X_A is decided on its own (:func:`exactchiral.chirality.joint_image.decide_chiral_closure`, through
preimages, Definition 1 and a tangent-cone LP at the centres), never through C_A, so Theorem 5's equations compare
two independent computations.  Instances come from every source the hypotheses admit: images of points of every
kind (finite, at infinity, on principal planes, on baselines, the baselines' points at infinity), points of every
E_j (p_j random, at infinity, on the sign-rule boundary, epipoles), the point of epipoles e, points satisfying
the epipolar constraints only, random points; arrangements: generic, collinear (m = 2 included), centre on a
principal plane, parallel principal planes, E^0 built on purpose, the stereo pair and the planar camera array,
D_A empty, det G < 0.
"""

from __future__ import annotations

from itertools import permutations

from flint import fmpq

from ... import generate as gen
from ...chirality import domain as dom
from ...chirality import joint_image as ji
from ...geometry import Arrangement, Camera, camera_from_ray
from ...numbers import Matrix, Vector, projectively_equal, sign
from ..base import Erratum, Outcome, Source, claim, register

S4, S7 = "§4", "§7"


def _src(section, number):
    return Source("000", section, number)


# --- the paper's and our named arrangements ------------------------------------------------------------------

def example_2() -> Arrangement:
    """Example 2: A_1 = [I | 0], A_2 = [I | t], t = (1, 1, 1) (printed)."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])])


def lemma_1_counterexample() -> Arrangement:
    """Ours: c_1 = 0 facing +z, c_2 = (0, 0, 1) facing -z, c_3 = (5, 0, 1/2) facing +x.  The baseline l_12 meets
    L_inf at q = (0, 0, 1, 0), which lies on L_3, with n_1^T q = 1 > 0 > -1 = n_2^T q."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((0, 0, -1, 1), (0, 0, 1)),
                        camera_from_ray((1, 0, 0, -5), (5, 0, fmpq(1, 2)))])


def lemma_1_counterexample_e0() -> Arrangement:
    """As :func:`lemma_1_counterexample` with c_3 = (5, 0, 0) on L_1 (so E^0 = E_3 != {}): a counterexample to (9)."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((0, 0, -1, 1), (0, 0, 1)),
                        camera_from_ray((1, 0, 0, -5), (5, 0, 0))])


def collinear_e_outside() -> Arrangement:
    """Ours (m = 2): c_1 = 0 facing +z, c_2 = (0, 0, -1) with n_2 = (1, 0, -1, -1): D_A != {}, E^0 = E^+ = {},
    and the baseline misses D_A, so e is in the closure of J_A and in C_A but not in the closure of X_A."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((1, 0, -1, -1), (0, 0, -1))])


def train_track_plus() -> Arrangement:
    """Fig. 4's train-track cameras (printed) and a third camera at (5, 0, 0) facing -x (ours): D_A = {}, centres
    not collinear, and c_1 has nonnegative depth in every camera (0, 0, 5)."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]]),
                        camera_from_ray((-1, 0, 0, 5), (5, 0, 0))])


def stereo_pair() -> Arrangement:
    """The stereo pair of §4's last paragraph: [I | 0] and [I | (-1, 0, 0)], centres on the common principal
    plane z = 0, same orientation."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]])])


def planar_array() -> Arrangement:
    """A planar camera array (§4): [I | -c_k], c_k = (0,0,0), (1,0,0), (0,1,0), (1,1,0) on the common principal
    plane z = 0."""
    return Arrangement([Camera([[1, 0, 0, -x], [0, 1, 0, -y], [0, 0, 1, 0]]) for x, y in ((0, 0), (1, 0), (0, 1),
                                                                                       (1, 1))])


def e0_mixed() -> Arrangement:
    """Ours (m = 2): c_2 = (1, 0, 0) on L_1 = {z = 0}, n_1 = (0,0,1,0), n_2 = (1,0,1,-1): c_2 in D_A with depth 0
    in A_1, and the restricted forms (0,0,1), (1,0,1) are not proportional: E^0 is partly outside the closure."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((1, 0, 1, -1), (1, 0, 0))])


# --- random cameras with prescribed centre and principal ray ------------------------------------------------

def _camera(src, n, c, height=4) -> Camera:
    """K [G_0 | t_0] with [G_0 | t_0] = camera_from_ray(n, c) and K = [[*,*,*],[*,*,*],[0,0,k]] with
    det(K) k > 0 (so n_A is a positive multiple of n), then scaled by +-1 (det G of either sign)."""
    A0 = camera_from_ray(n, c)
    for _ in range(100):
        K = Matrix([[src.integer(-height, height) for _ in range(3)] for _ in range(2)] + [[0, 0, src.integer(1, 3)]])
        d = K.det()
        if d != 0:
            if d < 0:
                K = Matrix([list(-K.row(0)), list(K.row(1)), list(K.row(2))])
            A = Camera(K @ A0.matrix)
            return A if src.boolean() else A.scaled(-1)
    raise gen.GenerationFailed("no invertible K")


def _plane_through(src, c3, x, extra=None, height=5):
    """A principal ray n = (w, -w.c) through the finite centre c (3-vector) with n^T x > 0 (x finite, homog.),
    w in the plane orthogonal to ``extra`` (a 3-vector) if given."""
    if (_hom(c3) - x * (1 / x[3])).is_zero():
        raise gen.GenerationFailed("x is the centre: no plane through c has x strictly in front")
    for _ in range(200):
        w = gen.integer_vector(src, 3, height)
        if extra is not None:
            w = w.cross(extra)
            if w.is_zero():
                continue
        n = Vector(list(w) + [-w.dot(c3)])
        v = n.dot(x)
        if v != 0:
            return n if v > 0 else -n
    raise gen.GenerationFailed("no plane")


def _finite(src, height=5):
    return gen.integer_vector(src, 3, height, nonzero=False)


def _hom(c3):
    return Vector(list(c3) + [1])


def arrangement_e0(src, m=None) -> Arrangement:
    """D_A != {} (x in front of every camera) and c_2 on L_1 with positive depth in A_3..A_m: j = 2 in E^0."""
    m = m or src.integer(2, 4)
    for _ in range(50):
        try:
            return _arrangement_e0_once(src, m)
        except gen.GenerationFailed:
            continue
    raise gen.GenerationFailed("no E^0 arrangement")


def _arrangement_e0_once(src, m):
    for _ in range(1):
        x = _hom(_finite(src))
        c1 = _finite(src)
        n1 = _plane_through(src, c1, x)
        c2 = gen._finite_point_on_plane(src, n1, 5)
        if c2 is None or projectively_equal(c2, _hom(c1)):
            continue
        c2t = c2[0:3]
        n2 = _plane_through(src, c2t, x)
        rays, cents = [n1, n2], [c1, c2t]
        ok = True
        for _k in range(m - 2):
            ck = _finite(src)
            nk = _plane_through(src, ck, x)
            if nk.dot(c2) <= 0 or any(ck == c for c in cents):
                ok = False
                break
            rays.append(nk)
            cents.append(ck)
        if not ok:
            continue
        try:
            return Arrangement([_camera(src, n, c) for n, c in zip(rays, cents)])
        except Exception:
            continue
    raise gen.GenerationFailed("no E^0 arrangement (attempt)")


def arrangement_planar(src, m=None) -> Arrangement:
    """m >= 2 cameras, centres on one plane pi (random), all with principal ray n_pi (same orientation): the
    stereo pair (m = 2) and the planar camera array (m >= 3, centres noncollinear when drawn so)."""
    m = m or src.integer(2, 4)
    w = gen.integer_vector(src, 3, 3)
    o = _finite(src, 3)
    n = Vector(list(w) + [-w.dot(o)])
    cents = []
    while len(cents) < m:
        c = gen._finite_point_on_plane(src, n, 5)
        if c is not None and all(not projectively_equal(c, d) for d in cents):
            cents.append(c)
    return Arrangement([_camera(src, n, c[0:3]) for c in cents])


def arrangement_lemma_1_family(src, m=3) -> Arrangement:
    """D_A != {}, centres noncollinear, q = (b_12, 0) with (n_1^T q)(n_2^T q) < 0 and q on L_k for k >= 3."""
    for _ in range(100):
        try:
            arr = _lemma_1_family_once(src, m)
        except gen.GenerationFailed:
            continue
        if arr is not None:
            return arr
    raise gen.GenerationFailed("no Lemma 1 family arrangement")


def _lemma_1_family_once(src, m):
    for _ in range(1):
        x = _hom(_finite(src))
        c1, c2 = _finite(src), _finite(src)
        b = c2 - c1
        if b.is_zero():
            continue
        qb = Vector(list(b) + [0])
        n1, n2 = _plane_through(src, c1, x), _plane_through(src, c2, x)
        if n1.dot(qb) * n2.dot(qb) >= 0:
            continue
        rays, cents = [n1, n2], [c1, c2]
        for _k in range(m - 2):
            ck = _finite(src)
            if (ck - c1).cross(b).is_zero():
                break
            rays.append(_plane_through(src, ck, x, extra=b))
            cents.append(ck)
        if len(rays) == m:
            return Arrangement([_camera(src, n, c) for n, c in zip(rays, cents)])
    return None


ARR_KINDS = ("generic", "collinear", "center-on-principal-plane", "parallel-principal-planes", "facing-generic",
             "facing-collinear", "facing-center-on-plane", "e0", "planar", "lemma-1-family", "named")
NAMED = (example_2, lemma_1_counterexample, lemma_1_counterexample_e0, collinear_e_outside, train_track_plus,
         stereo_pair, planar_array, e0_mixed)


def any_arrangement(src, kinds=ARR_KINDS, m=None) -> Arrangement:
    kind = src.choice(kinds)
    mm = m or src.integer(2, 4)
    if kind == "named":
        return src.choice(NAMED)()
    if kind == "e0":
        return arrangement_e0(src, mm)
    if kind == "planar":
        return arrangement_planar(src, mm)
    if kind == "lemma-1-family":
        return arrangement_lemma_1_family(src, 3)
    facing = kind.startswith("facing-")
    base = {"facing-generic": "generic", "facing-collinear": "collinear",
            "facing-center-on-plane": "center-on-principal-plane"}.get(kind, kind)
    arr = gen.arrangement(src, m=mm, kind=base, height=5)
    return gen.facing(src, arr, height=5)[0] if facing else arr


# --- points of (P^2)^m --------------------------------------------------------------------------------------

def _rescale(src, p):
    return [u * src.choice((-3, -2, -1, 1, 2, 5)) for u in p]


def _q_kinds(src, arr):
    kind = src.choice(("finite", "infinity", "on-principal-plane", "on-two-principal-planes",
                       "infinity-on-principal-plane", "baseline", "baseline-infinity", "front", "centre-nbhd"))
    m = arr.m
    if kind == "baseline":
        i, j = src.integer(0, m - 1), src.integer(0, m - 1)
        if i == j:
            j = (i + 1) % m
        return arr.centers[i] * src.integer(-4, 4) + arr.centers[j] * src.integer(-4, 4)
    if kind == "baseline-infinity":
        pts = list(ji.baseline_points_at_infinity(arr).values())
        return src.choice(pts)
    if kind == "front":
        e = dom.nonempty(arr)
        if e.nonempty:
            return e.witness + gen.integer_vector(src, 4, 3) * fmpq(1, src.integer(1, 4))
        return gen.point(src, "finite", arr, height=6)
    if kind == "centre-nbhd":
        return arr.centers[src.integer(0, m - 1)] + gen.integer_vector(src, 4, 3) * fmpq(1, 64)
    return gen.point(src, kind, arr, height=6)


def image_of_point(src, arr):
    for _ in range(50):
        q = _q_kinds(src, arr)
        if q.is_zero() or any(projectively_equal(q, c) for c in arr.centers):
            continue
        return _rescale(src, ji.phi(arr, q)), q
    raise gen.GenerationFailed("no non-centre point")


def e_point(src, arr, j=None):
    j = src.integer(0, arr.m - 1) if j is None else j
    kind = src.choice(("random", "infinity", "boundary", "epipole", "random"))
    G = arr[j].G
    if kind == "random":
        pj = gen.integer_vector(src, 3, 6)
    elif kind == "infinity":
        pj = Vector(list(gen.integer_vector(src, 2, 6)) + [0])
    elif kind == "epipole" and arr.m >= 2:
        k = src.choice([k for k in range(arr.m) if k != j])
        pj = arr.epipole(j, k)
    else:  # on the boundary of the sign rule: n_i^T (a, 0) = 0 for an active i (or a random plane)
        c = arr.centers[j]
        act = [n for n in arr.rays if n.dot(c) == 0] or arr.rays
        n = src.choice(act)
        a = gen.integer_vector(src, 3, 6).cross(Vector(list(n[0:3])))
        if a.is_zero():
            a = gen.integer_vector(src, 3, 6)
        pj = G @ a
    return _rescale(src, ji.E_point(arr, j, pj)), j


def any_point(src, arr):
    """(p, label): an image of a point of P^3, a point of some E_j, e, a point on the epipolar lines only (m = 3),
    or a random point."""
    kind = src.choice(("image", "image", "image", "E", "E", "e", "epipolar-only", "random"))
    if kind == "image":
        return image_of_point(src, arr)[0], kind
    if kind == "E":
        return e_point(src, arr)[0], kind
    if kind == "e":
        e = ji.point_of_epipoles(arr)
        if e is not None:
            return _rescale(src, e), kind
        return e_point(src, arr)[0], "E"
    if kind == "epipolar-only" and arr.m >= 3 and not arr.centers_collinear():
        pi = Matrix.from_rows(arr.centers[:3]).nullspace()
        if len(pi) == 1:
            plane = pi[0]
            pts = []
            for A in arr:
                for _ in range(20):
                    q = gen._random_in_kernel(src, [plane], 5)
                    if not any(projectively_equal(q, c) for c in arr.centers):
                        pts.append(A.matrix @ q)
                        break
            if len(pts) == arr.m and all(not u.is_zero() for u in pts):
                return pts, kind
    return [gen.integer_vector(src, 3, 6) for _ in range(arr.m)], "random"


def gen_point_instance(src, kinds=ARR_KINDS):
    arr = any_arrangement(src, kinds)
    p, label = any_point(src, arr)
    return {"arrangement": arr, "p": p, "label": label}


# --- Definition 2, 3; Theorems 3, 4 -------------------------------------------------------------------------

def check_definition_2(inst) -> Outcome:
    """X_A = phi_A(D_A): the exact decision carries a witness (a non-centre preimage with a Definition 1 witness) or
    a certificate, both re-checked; for images of points q the answer agrees with q in D_A where q is the unique
    preimage."""
    arr, p = inst["arrangement"], inst["p"]
    a = ji.decide_chiral_joint_image(arr, p)
    ok = ji.check_chiral_answer(arr, p, a)
    q = inst.get("q")
    if ok and q is not None and len(a.joint.fibre) == 1:
        ok = a.inside == dom.decide_definition_1(q, arr).inside
    return Outcome(ok, "" if ok else "answer not certified / disagrees with the preimage",
                   {"inside": a.inside, "preimage": a.preimage, "certificate": a.certificate})


def gen_definition_2(src):
    arr = any_arrangement(src)
    if src.boolean():
        p, q = image_of_point(src, arr)
        return {"arrangement": arr, "p": p, "q": q}
    return {"arrangement": arr, "p": any_point(src, arr)[0]}


def check_definition_3(inst) -> Outcome:
    """E_j = e_1j x .. P^2_j .. x e_mj with e_ij = A_i c_j: the point built is in E_j (and the closure of J_A
    contains it, kernel vector (c_j, lambda) with lambda_j = 0); E_A is the union (E_indices lists j)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    ok = ji.in_E(arr, p, j) and j in ji.E_indices(arr, p)
    ok = ok and all(projectively_equal(arr.epipole(i, j), arr[i].matrix @ arr.centers[j]) for i in range(arr.m)
                    if i != j)
    cl = ji.decide_joint_image_closure(arr, p)
    ok = ok and cl.inside and j in cl.E
    return Outcome(ok, "", {"j": j, "E": cl.E})


def gen_definition_3(src):
    arr = any_arrangement(src)
    p, j = e_point(src, arr)
    return {"arrangement": arr, "p": p, "j": j}


def check_theorem_3(inst) -> Outcome:
    """J_A ∪ E_A is the Zariski closure: (i) it is the zero set V of the maximal minors of M(p) (ker M(p) != 0 iff
    p in J_A or p in some E_j, decided with a preimage / kernel vector or a left-inverse certificate), and it
    equals the zero set of the epipolar and trifocal constraints (both directions); (ii) each point of E_j is a
    limit of J_A points along the curve of Theorem 4's proof (exact).  V is Zariski closed and contains J_A,
    (ii) puts E_A in the closure of J_A, so the closure is J_A ∪ E_A."""
    arr, p = inst["arrangement"], inst["p"]
    cl = ji.decide_joint_image_closure(arr, p)
    if cl.inside:
        if cl.in_J:
            ok = ji.check_joint_image_answer(arr, p, cl.joint)
        else:
            ok = bool(cl.E) and ji.check_joint_image_answer(arr, p, cl.joint)
    else:
        ok = ji.check_closure_certificate(arr, p, cl.certificate) and not ji.E_indices(arr, p)
    mv = ji.MultiviewConstraints(arr)
    res = mv.residuals(p)
    ok = ok and (not res) == cl.inside
    for j in cl.E:
        ok = ok and _curve_limit_ok(arr, p, j)
    return Outcome(ok, "" if ok else f"rank decision {cl.inside} vs constraints {not res}",
                   {"in_closure": cl.inside, "in_J": cl.in_J, "E": cl.E, "nonzero_constraints": sorted(res),
                    "label": inst.get("label")})


def _curve_limit_ok(arr, p, j) -> bool:
    """Theorem 4's proof: v(s) = (s G_j^{-1} p_j, 0) + c_j; A_i v(s) = s G_i G_j^{-1} p_j + e_ij (i != j) and
    A_j v(s) = s p_j, as polynomial identities in s (coefficients compared); so phi_A(v(s)) -> p as s -> 0."""
    p = ji.image_tuple(arr, p)
    Gj = arr[j].G
    a = Vector(list(Gj.solve(p[j])) + [0])
    c = arr.centers[j]
    ok = True
    for i, A in enumerate(arr):
        const, lin = A.matrix @ c, A.matrix @ a
        if i == j:
            ok = ok and const.is_zero() and lin == p[j]
        else:
            ok = ok and const == arr.epipole(i, j) and lin == arr[i].G @ Gj.solve(p[j])
            ok = ok and not const.is_zero() and projectively_equal(const, p[i])
    return ok


def check_multiview_text(inst) -> Outcome:
    """§4: "the epipolar and trifocal constraints cut out the joint image variety": the constraint decision
    equals the rank decision; on points that satisfy all epipolar constraints but lie off the variety (points of
    the trifocal plane), the trifocal constraints are what excludes them."""
    out = check_theorem_3(inst)
    if out.ok and inst.get("label") == "epipolar-only":
        arr, p = inst["arrangement"], inst["p"]
        mv = ji.MultiviewConstraints(arr)
        if mv.epipolar_only(p) and not mv.contains(p):
            out.evidence["epipolar_satisfied_but_off_variety"] = True
    return out


def gen_multiview(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "collinear", "planar", "e0", "named"), m=src.integer(3, 4))
    p, label = any_point(src, arr)
    if src.integer(0, 2) == 0 and arr.m >= 3 and not arr.centers_collinear():
        p2, label2 = any_point(src, arr)
        p, label = (p2, label2)
    return {"arrangement": arr, "p": p, "label": label}


def check_theorem_4(inst) -> Outcome:
    """Theorem 4's proof, displayed formulas exactly: for p in E_j, A_i v(s) = s G_i G_j^{-1} p_j + e_ij and
    A_j v(s) = s p_j, hence p is a limit of points of J_A (v(s) is not a centre for small s != 0)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    ok = _curve_limit_ok(arr, p, j)
    a = arr[j].G.solve(ji.image_tuple(arr, p)[j])
    for s in (fmpq(1, 1000), fmpq(-1, 10 ** 6)):
        v = Vector(list(a * s) + [0]) + arr.centers[j]
        ok = ok and not any(projectively_equal(v, c) for c in arr.centers)
        ok = ok and ji.decide_joint_image(arr, ji.phi(arr, v)).inside
    return Outcome(ok, "", {"j": j})


# --- Remark 6 -----------------------------------------------------------------------------------------------

def check_remark_6(inst) -> Outcome:
    """(a:b) -> (a^3 + a b^2 : a^2 b + b^3 : a^3): the image lies on y^2 z = x^2 (x - z) (polynomial identity); the
    cubic is irreducible over Q; (0:0:1) lies on it and is an isolated real point (on the chart z = 1,
    y^2 = x^2 (x - 1) <= 0 for x < 1, so only x = y = 0 near the origin); it is not in the real image (x = 0 forces
    a = 0 over R, then z = 0) nor in its closure (on z != 0 the image has x/z = (a^2 + b^2)/a^2 >= 1); over C it is
    the image of (1 : i)."""
    import sympy as sp

    a, b, x, y, z = sp.symbols("a b x y z")
    X, Y, Z = a ** 3 + a * b ** 2, a ** 2 * b + b ** 3, a ** 3
    curve = y ** 2 * z - x ** 2 * (x - z)
    ok = sp.expand(curve.subs({x: X, y: Y, z: Z}, simultaneous=True)) == 0
    fl = sp.factor_list(sp.Poly(curve, x, y, z))
    ok = ok and len(fl[1]) == 1 and fl[1][0][1] == 1
    ok = ok and curve.subs({x: 0, y: 0, z: 1}) == 0
    ok = ok and sp.expand(X / Z - (a ** 2 + b ** 2) / a ** 2) == 0
    ok = ok and sp.simplify(sp.Matrix([X, Y, Z]).subs({a: 1, b: sp.I})) == sp.Matrix([0, 0, 1])
    # isolated: on z = 1, y^2 = x^2 (x - 1); for |x| < 1, x^2 (x - 1) <= 0 with equality only at x = 0
    ok = ok and sp.solve_univariate_inequality(x ** 2 * (x - 1) >= 0, x, relational=False) == \
        sp.Union(sp.FiniteSet(0), sp.Interval(1, sp.oo))
    return Outcome(ok, "", {"curve": str(curve), "factorisation": str(fl)})


# --- Definition 4 -------------------------------------------------------------------------------------------

def check_def4_well_defined(inst) -> Outcome:
    """Each polynomial of Definition 4 has even degree in every P^2 factor: under p_k -> mu_k p_k its value is
    multiplied by mu_i^2 mu_j^2 (exactly), so its sign is well defined on (P^2)^m."""
    arr, p, mu = inst["arrangement"], inst["p"], inst["mu"]
    t0 = ji.definition_4_terms(arr, p)
    t1 = ji.definition_4_terms(arr, [u * k for u, k in zip(p, mu)])
    ok = all(b["value"] == a["value"] * mu[a["i"]] ** 2 * mu[a["j"]] ** 2 for a, b in zip(t0, t1))
    return Outcome(ok, "", {"mu": mu})


def gen_def4_scaled(src):
    inst = gen_point_instance(src)
    inst["mu"] = [fmpq(src.choice((-7, -3, -1, 2, 5)), src.integer(1, 4)) for _ in range(inst["arrangement"].m)]
    return inst


def check_def4_degree(inst) -> Outcome:
    """With p_i, p_j symbolic and the cameras fixed, each inequality polynomial is bihomogeneous of degree (2, 2)
    in (p_i, p_j) (every monomial checked), and is not identically zero (so the degree is attained)."""
    import sympy as sp

    arr = inst["arrangement"]
    i, j = 0, 1
    P = [sp.Matrix(sp.symbols(f"x{k}_1:4")) for k in (i, j)]
    ok = True
    degs = []
    Gs = [arr[k].G.to_sympy() for k in (i, j)]
    ts = [arr[k].t.to_sympy() for k in (i, j)]
    dets = [sp.Rational(str(arr[k].det_G)) for k in (i, j)]
    a = [Gs[0].LUsolve(P[0]), Gs[1].LUsolve(P[1])]
    b = Gs[0].LUsolve(ts[0]) - Gs[1].LUsolve(ts[1])
    polys = [dets[0] * P[0][2] * a[0].cross(a[1]).dot(b.cross(a[1])),
             dets[1] * P[1][2] * a[1].cross(a[0]).dot((-b).cross(a[0])),
             dets[0] * dets[1] * P[0][2] * P[1][2] * b.cross(a[0]).dot(b.cross(a[1]))]
    for f in polys:
        poly = sp.Poly(sp.expand(f), *P[0], *P[1])
        ok = ok and not poly.is_zero
        for mon in poly.monoms():
            dij = (sum(mon[:3]), sum(mon[3:]))
            ok = ok and dij == (2, 2)
        degs.append("(2, 2)" if ok else "?")
    return Outcome(ok, "", {"degrees": degs})


def check_def4_order(inst) -> Outcome:
    """Relabelling the cameras by a permutation pi permutes the inequalities: C_{pi A} = pi(C_A), and every
    inequality value of (pi A, pi p) equals the value of the corresponding (relabelled) inequality of (A, p)."""
    arr, p, perm = inst["arrangement"], inst["p"], inst["perm"]
    arr2 = Arrangement([arr[k] for k in perm])
    p2 = [p[k] for k in perm]
    v1 = {(t["family"], t["i"], t["j"]): t["value"] for t in ji.definition_4_terms(arr, p)}
    ok = True
    for t in ji.definition_4_terms(arr2, p2):
        i, j = perm[t["i"]], perm[t["j"]]
        key = (t["family"], i, j) if t["family"] == "first" else ("second", min(i, j), max(i, j))
        ok = ok and v1[key] == t["value"]
    ok = ok and ji.in_C(arr, p)[0] == ji.in_C(arr2, p2)[0]
    return Outcome(ok, "", {"perm": perm})


def gen_def4_perm(src):
    inst = gen_point_instance(src)
    m = inst["arrangement"].m
    perms = list(permutations(range(m)))
    inst["perm"] = list(src.choice(perms[1:]))
    return inst


def check_def4_baseline(inst) -> Outcome:
    """b_ij = G_i^{-1} t_i - G_j^{-1} t_j = c~_j - c~_i: a direction of the baseline (Definition 4); b_ji = -b_ij;
    (b_ij, 0) is the baseline's point at infinity (Lemma 6's proof: it lies on span(c_i, c_j))."""
    arr = inst["arrangement"]
    ok = True
    for i in range(arr.m):
        for j in range(arr.m):
            if i != j:
                b = ji.baseline_direction(arr, i, j)
                ok = ok and b == arr[j].center_affine - arr[i].center_affine
                ok = ok and ji.baseline_direction(arr, j, i) == -b
                ok = ok and Matrix.from_rows([Vector(list(b) + [0]), arr.centers[i], arr.centers[j]]).rank() == 2
    return Outcome(ok, "", {})


def gen_arr(src):
    return {"arrangement": any_arrangement(src)}


def b_restated_evidence() -> Outcome:
    """§7 restates b_ij = G_i^{-1} t_i - G_i^{-1} t_j (with a stray p_i from the extraction): for Example 2's
    cameras with A_1 replaced by [2I | 0]-like G_1 != G_2 it is not a baseline direction."""
    arr = Arrangement([Camera([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                       Camera([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 0]])])
    G1, t1, t2 = arr[0].G, arr[0].t, arr[1].t
    printed = G1.solve(t1) - G1.solve(t2)
    true = ji.baseline_direction(arr, 0, 1)
    ok = not printed.cross(true).is_zero()
    return Outcome(ok, "printed b_12 is not parallel to c~_2 - c~_1",
                   {"cameras": arr, "printed_b12": printed, "definition_4_b12": true})


# --- Lemma 6 and Lemma 7 ------------------------------------------------------------------------------------

def _pair_instance(src, baseline_share=True):
    arr = any_arrangement(src, ("generic", "facing-generic", "collinear", "center-on-principal-plane",
                                "parallel-principal-planes", "e0", "planar", "named"), m=2)
    arr = Arrangement(list(arr)[:2])
    kind = src.choice(("q", "q", "q", "baseline", "baseline", "baseline-inf") if baseline_share else
                      ("q", "q", "q", "q", "q", "q", "q", "baseline", "baseline-inf"))
    if kind == "q":
        q = _q_kinds(src, arr)
    elif kind == "baseline":
        q = arr.centers[0] * src.choice((-3, -1, 1, 2)) + arr.centers[1] * src.choice((-2, -1, 1, 4))
    else:
        q = ji.baseline_points_at_infinity(arr)[(0, 1)] * src.choice((-2, 1, 3))
    if q.is_zero() or any(projectively_equal(q, c) for c in arr.centers):
        q = Vector([1, 2, 3, 0])
    lam = [fmpq(src.choice((-5, -2, -1, 1, 3)), src.integer(1, 3)) for _ in range(2)]
    return {"arrangement": arr, "q": q, "lambdas": lam}


def _pair_instance_off(src):
    """Mostly q off the baseline (the hypothesis of Lemma 7), some on it (counted as vacuous)."""
    for _ in range(3):
        inst = _pair_instance(src, baseline_share=False)
        if Matrix.from_rows([inst["q"]] + inst["arrangement"].centers).rank() > 2:
            return inst
    return inst


def _pair_data(inst):
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]   # A_i q = lambda_i p_i
    a = ji.a_vectors(arr, p)
    b = ji.baseline_direction(arr, 0, 1)
    on_line = Matrix.from_rows([q] + arr.centers).rank() <= 2
    return arr, q, lam, p, a, b, on_line


def check_lemma_6(inst) -> Outcome:
    """a_1, a_2, b_12 collinear in R^3 (rank [a_1 a_2 b_12] <= 1) iff q in l_12; then p_1 ~ e_12, p_2 ~ e_21."""
    arr, q, lam, p, a, b, on = _pair_data(inst)
    coll = Matrix.from_rows([a[0], a[1], b]).rank() <= 1
    ok = coll == on
    if on:
        ok = ok and projectively_equal(p[0], arr.epipole(0, 1)) and projectively_equal(p[1], arr.epipole(1, 0))
    return Outcome(ok, "" if ok else f"collinear {coll}, on baseline {on}", {"on_baseline": on})


def check_lemma_7(which):
    def check(inst) -> Outcome:
        arr, q, lam, p, a, b, on = _pair_data(inst)
        if on:
            return Outcome(True, "q on the baseline (hypothesis q not in l_12 not met)", vacuous=True)
        x = a[0].cross(a[1])
        if which == 21:
            ok, v = b.dot(x) == 0, b.dot(x)
        elif which == 22:
            v = x.dot(b.cross(a[1]))
            ok = sign(lam[0] * q[3]) == sign(v)
        elif which == 23:
            v = x.dot(b.cross(a[0]))
            ok = sign(lam[1] * q[3]) == sign(v)
        else:
            v = b.cross(a[0]).dot(b.cross(a[1]))
            ok = sign(lam[0] * lam[1]) == sign(v)
        return Outcome(ok, "" if ok else f"eq. ({which}) fails", {"value": v, "q4": q[3], "lambdas": lam})
    return check


def check_lemma_7_25_28(inst) -> Outcome:
    """(25) lambda_1 a_1 - lambda_2 a_2 = q_4 b; (26) -lambda_2 (a_2 x a_1) = q_4 (b x a_1); (27) lambda_1 (a_1 x a_2)
    = q_4 (b x a_2); (28) lambda_1 (b x a_1) = lambda_2 (b x a_2), exactly as printed (any q != c_1, c_2)."""
    arr, q, lam, p, a, b, on = _pair_data(inst)
    l1, l2, q4 = lam[0], lam[1], q[3]
    ok = a[0] * l1 - a[1] * l2 == b * q4
    ok = ok and a[1].cross(a[0]) * (-l2) == b.cross(a[0]) * q4
    ok = ok and a[0].cross(a[1]) * l1 == b.cross(a[1]) * q4
    ok = ok and b.cross(a[0]) * l1 == b.cross(a[1]) * l2
    return Outcome(ok, "", {"on_baseline": on})


# --- Remark 7 -----------------------------------------------------------------------------------------------

def check_remark_7(inst) -> Outcome:
    """[22, Thm 4]: w p_1 = G p_2 + rho t with w, rho > 0 (an exact LP with a Motzkin certificate when infeasible)
    iff lambda_1 p_1 = lambda_2 G p_2 + q_4 t with lambda_1 q_4, lambda_2 q_4, lambda_1 lambda_2 > 0; for
    A_1 = [G | t], A_2 = [I | 0] this is (25), and by Lemma 7 the three signs are those of (22)-(24), computed from
    the image data.  Compared: LP feasibility vs. the three signs of Lemma 7 (q off the baseline)."""
    from ...cones import feasible

    G, t, q, lam = inst["G"], inst["t"], inst["q"], inst["lambdas"]
    arr = Arrangement([Camera(Matrix([list(G.row(r)) + [t[r]] for r in range(3)])),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
    if Matrix.from_rows([q] + arr.centers).rank() <= 2:
        return Outcome(True, "q on the baseline", vacuous=True)
    p1, p2 = (arr[0].matrix @ q) / lam[0], (arr[1].matrix @ q) / lam[1]
    # unknowns (w, rho): w p_1 - rho t = G p_2
    Gp2 = G @ p2
    res = feasible(strict=[[1, 0], [0, 1]], equal=[[p1[r], -t[r]] for r in range(3)], equal_rhs=list(Gp2), n=2)
    a = ji.a_vectors(arr, [p1, p2])
    b = ji.baseline_direction(arr, 0, 1)
    x = a[0].cross(a[1])
    s22, s23, s24 = sign(x.dot(b.cross(a[1]))), sign(x.dot(b.cross(a[0]))), sign(b.cross(a[0]).dot(b.cross(a[1])))
    signs_ok = s22 > 0 and s23 > 0 and s24 > 0
    truth = lam[0] * q[3] > 0 and lam[1] * q[3] > 0 and lam[0] * lam[1] > 0
    ok = res.feasible == signs_ok == truth
    if res.feasible:
        w, rho = res.witness
        ok = ok and w > 0 and rho > 0 and p1 * w == Gp2 + t * rho
    return Outcome(ok, "" if ok else f"LP {res.feasible}, Lemma 7 signs {signs_ok}, truth {truth}",
                   {"lp_feasible": res.feasible, "signs_22_23_24": [s22, s23, s24]})


def gen_remark_7(src):
    G = gen.invertible_matrix(src, 3, 5, det_sign=src.choice((1, -1)))
    t = gen.integer_vector(src, 3, 5)
    q = src.choice((gen.point(src, "finite", None, 6), gen.point(src, "infinity", None, 6)))
    lam = [fmpq(src.choice((-3, -1, 1, 2)), src.integer(1, 3)) for _ in range(2)]
    if src.boolean():  # make all products positive (a true chiral match)
        s = 1 if q[3] > 0 else -1
        lam = [abs(l) * s for l in lam]
    return {"G": G, "t": t, "q": q, "lambdas": lam}


# --- Lemma 1 ------------------------------------------------------------------------------------------------

def gen_lemma_1(src, kinds=("generic", "facing-generic", "center-on-principal-plane", "facing-center-on-plane",
                            "e0", "planar", "lemma-1-family", "named", "parallel-principal-planes")):
    for _ in range(30):
        arr = any_arrangement(src, kinds, m=src.integer(3, 4))
        if arr.m >= 2:
            break
    if src.integer(0, 3) == 0:
        pts = list(ji.baseline_points_at_infinity(arr).values())
        q = src.choice(pts)
        return {"arrangement": arr, "p": _rescale(src, ji.phi(arr, q)), "q": q}
    p, q = image_of_point(src, arr)
    return {"arrangement": arr, "p": p, "q": q}


def check_lemma_1_corrected(inst) -> Outcome:
    """Corrected Lemma 1 (6): D_A != {}, centres not collinear: X_A = (J_A ∩ C_A) \\ B_A with B_A the images of the
    baselines' points at infinity that are not in D_A.  Compared pointwise with the independent X_A decision."""
    arr, p = inst["arrangement"], inst["p"]
    if arr.centers_collinear() or not dom.nonempty(arr).nonempty:
        return Outcome(True, "hypothesis not met (collinear centres or D_A = {})", vacuous=True)
    x = ji.decide_chiral_joint_image(arr, p)
    inJ = x.joint.inside
    rhs = inJ and ji.in_C(arr, p)[0] and not ji.in_exceptional(arr, p)
    ok = x.inside == rhs and ji.check_chiral_answer(arr, p, x)
    return Outcome(ok, "" if ok else f"X_A {x.inside}, corrected (J ∩ C) \\ B {rhs}",
                   {"X_A": x.inside, "in_C": ji.in_C(arr, p)[0], "in_B": ji.in_exceptional(arr, p)})


def lemma_1_evidence() -> Outcome:
    """Lemma 1 (6) as printed fails: for :func:`lemma_1_counterexample` (D_A != {}, centres not collinear), the
    point p = phi_A(q), q = (0,0,1,0), is in J_A and in C_A (every inequality of Definition 4 is 0 there) but not in
    X_A: its preimage is unique (rank M(p) = m + 3) and Definition 1 certifies q is not in D_A (n_1^T q = 1,
    n_2^T q = -1).  The proof's step (38)-(40) divides by lambda_k^2 and infers sign(lambda_i lambda_j) from
    inequalities carrying the factor p_k3, which is 0 here (q is on L_3); for q_4 = 0 the first family is 0 too."""
    arr = lemma_1_counterexample()
    q = Vector([0, 0, 1, 0])
    p = ji.phi(arr, q)
    x = ji.decide_chiral_joint_image(arr, p)
    terms = ji.definition_4_terms(arr, p)
    ok = (not arr.centers_collinear() and dom.nonempty(arr).nonempty and x.joint.inside
          and ji.in_C(arr, p)[0] and not x.inside and ji.check_chiral_answer(arr, p, x))
    return Outcome(ok, "phi_A((0,0,1,0)) is in J_A ∩ C_A but not in X_A",
                   {"cameras": arr, "q": q, "p": p, "definition_4_values": [t["value"] for t in terms],
                    "X_A_certificate": x.certificate})


def check_lemma_1_collinear(inst) -> Outcome:
    """Lemma 1 (7): D_A != {}, centres collinear: X_A \\ {e} = (J_A ∩ C_A) \\ {e} (pointwise, independent X_A)."""
    arr, p = inst["arrangement"], inst["p"]
    if not dom.nonempty(arr).nonempty:
        return Outcome(True, "D_A = {}", vacuous=True)
    e = ji.point_of_epipoles(arr)
    if all(projectively_equal(u, v) for u, v in zip(p, e)):
        return Outcome(True, "p = e (excluded)", vacuous=True)
    x = ji.decide_chiral_joint_image(arr, p)
    rhs = x.joint.inside and ji.in_C(arr, p)[0]
    ok = x.inside == rhs and ji.check_chiral_answer(arr, p, x)
    return Outcome(ok, "" if ok else f"X_A {x.inside}, J ∩ C {rhs}", {"X_A": x.inside})


def gen_lemma_1_collinear(src):
    arr = any_arrangement(src, ("collinear", "facing-collinear", "named", "planar"), m=src.integer(2, 4))
    if not arr.centers_collinear():
        arr = gen.facing(src, gen.arrangement(src, m=src.integer(2, 4), kind="collinear", height=5), height=5)[0]
    p, q = image_of_point(src, arr)
    return {"arrangement": arr, "p": p, "q": q}


def check_lemma_1_closure(inst) -> Outcome:
    """Lemma 1, last sentence: the closure of X_A lies in C_A (points decided in the closure independently)."""
    arr, p = inst["arrangement"], inst["p"]
    cx = ji.decide_chiral_closure(arr, p)
    if not cx.inside:
        return Outcome(True, "p not in the closure of X_A", vacuous=True)
    ok = ji.check_chiral_closure_witness(arr, p, cx.witness) and ji.in_C(arr, p)[0]
    return Outcome(ok, "" if ok else "a point of the closure violates C_A", {"route": cx.route})


def gen_in_closure(src):
    arr = any_arrangement(src, ("facing-generic", "facing-collinear", "facing-center-on-plane", "e0", "planar",
                                "lemma-1-family", "named"))
    if src.boolean():
        p, _ = e_point(src, arr)
    else:
        p, _ = image_of_point(src, arr)
    return {"arrangement": arr, "p": p}


def check_eq_37_corrected(inst) -> Outcome:
    """Corrected (35)/(37)/(42): for q not on l_ij, sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_j)) (Lemma 7
    (22), the first family of Definition 4), for every ordered pair."""
    arr, q = inst["arrangement"], inst["q"]
    lam = inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    a = ji.a_vectors(arr, p)
    ok = True
    for i in range(arr.m):
        for j in range(arr.m):
            if i == j or Matrix.from_rows([q, arr.centers[i], arr.centers[j]]).rank() <= 2:
                continue
            b = ji.baseline_direction(arr, i, j)
            ok = ok and sign(lam[i] * q[3]) == sign(a[i].cross(a[j]).dot(b.cross(a[j])))
    return Outcome(ok, "", {})


def gen_eq_37(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "e0", "planar", "named"))
    for _ in range(30):
        q = _q_kinds(src, arr)
        if not q.is_zero() and not any(projectively_equal(q, c) for c in arr.centers):
            break
    lam = [fmpq(src.choice((-3, -1, 1, 2)), src.integer(1, 3)) for _ in range(arr.m)]
    return {"arrangement": arr, "q": q, "lambdas": lam}


def eq_37_evidence() -> Outcome:
    """(37) as printed, sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_i)), fails on Example 2's cameras for
    q = (1, 0, 1, 1) with lambda_1 = 1, lambda_2 = -1: the printed right side has the sign of lambda_j q_4 (Lemma 7
    (23)), and (35) differs from Definition 4's (b_ij x a_j)."""
    arr = example_2()
    q = Vector([1, 0, 1, 1])
    lam = [fmpq(1), fmpq(-1)]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    a = ji.a_vectors(arr, p)
    b = ji.baseline_direction(arr, 0, 1)
    printed = a[0].cross(a[1]).dot(b.cross(a[0]))
    correct = a[0].cross(a[1]).dot(b.cross(a[1]))
    ok = sign(lam[0] * q[3]) == 1 and sign(printed) == -1 and sign(correct) == 1
    t35 = ji.definition_4_terms(arr, p, first_cross="a_i")
    t4 = ji.definition_4_terms(arr, p)
    return Outcome(ok, "sign(lambda_1 q_4) = +1 but the printed (37) expression is negative",
                   {"q": q, "lambdas": lam, "printed_37": printed, "definition_4": correct,
                    "eq_35_values": [t["value"] for t in t35], "definition_4_values": [t["value"] for t in t4]})


def check_eq_38_40(inst) -> Outcome:
    """(38)-(40): for q off l_ik and l_jk, sign(lambda_i lambda_j) = sign((b_ik x a_i)^T (b_ik x a_k)) *
    sign((b_jk x a_j)^T (b_jk x a_k))."""
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    if arr.m < 3:
        return Outcome(True, "m < 3", vacuous=True)
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    a = ji.a_vectors(arr, p)
    ok, used = True, 0
    for i, j, k in permutations(range(arr.m), 3):
        if any(Matrix.from_rows([q, arr.centers[x], arr.centers[y]]).rank() <= 2 for x, y in ((i, k), (j, k))):
            continue
        b1, b2 = ji.baseline_direction(arr, i, k), ji.baseline_direction(arr, j, k)
        rhs = sign(b1.cross(a[i]).dot(b1.cross(a[k]))) * sign(b2.cross(a[j]).dot(b2.cross(a[k])))
        ok = ok and sign(lam[i] * lam[j]) == rhs
        used += 1
    if not used:
        return Outcome(True, "no admissible triple", vacuous=True)
    return Outcome(ok, "", {"triples": used})


def gen_eq_38(src):
    inst = gen_eq_37(src)
    if inst["arrangement"].m < 3:
        arr = any_arrangement(src, ("generic", "facing-generic", "e0", "planar"), m=3)
        inst = {"arrangement": arr, "q": image_of_point(src, arr)[1],
                "lambdas": [fmpq(src.choice((-3, -1, 1, 2))) for _ in range(3)]}
    return inst


# --- Lemma 8 ------------------------------------------------------------------------------------------------

def gen_lemma_8(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "center-on-principal-plane", "e0", "planar", "named"),
                          m=2)
    arr = Arrangement(list(arr)[:2])
    p, j = e_point(src, arr)
    return {"arrangement": arr, "p": p, "j": j}


def check_lemma_8(inst) -> Outcome:
    """Two cameras: if depth(c_j; A_i) >= 0 then E_j ⊆ C_A, otherwise (e_12, e_21) is the only point of E_j in
    C_A (tested pointwise on E_j points of every kind)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    i = 1 - j
    nonneg = arr.rays[i].dot(arr.centers[j]) >= 0
    inC = ji.in_C(arr, p)[0]
    is_e = projectively_equal(p[0], arr.epipole(0, 1)) and projectively_equal(p[1], arr.epipole(1, 0))
    ok = inC if nonneg else (inC == is_e)
    return Outcome(ok, "" if ok else f"depth >= 0: {nonneg}, in C: {inC}, p = e: {is_e}",
                   {"depth_nonneg": nonneg, "in_C": inC, "p_is_e": is_e})


def check_lemma_8_proof(inst) -> Outcome:
    """The displays of Lemma 8's proof (j = 2): s_1 = G_1 c~_2 + t_1 = G_1 b = e_12, s_2 = G_2 c~_1 + t_2 = -G_2 b =
    e_21; at p_1 = lambda_1 s_1 only (43) is not identically 0 and equals det(G_1) lambda_1^2 s_13 |b x a_2|^2
    ((44)-(45)); (47) b x a_2 = 0 iff p_2 ~ e_21; (48) depth(c_2; A_1) = det(G_1) s_13 / (|det G_1| |G_1,3.|)."""
    import sympy as sp

    arr, p = inst["arrangement"], inst["p"]
    lam1 = inst["lambda1"]
    A1, A2 = arr
    b = A2.center_affine - A1.center_affine
    s1 = A1.G @ A2.center_affine + A1.t
    s2 = A2.G @ A1.center_affine + A2.t
    ok = s1 == A1.G @ b and s1 == arr.epipole(0, 1) and s2 == -(A2.G @ b) and s2 == arr.epipole(1, 0)
    p = [s1 * lam1, ji.image_tuple(arr, p)[1]]
    a = ji.a_vectors(arr, p)
    ok = ok and a[0] == b * lam1 and b.cross(a[0]).is_zero()
    terms = {(t["family"], t["i"], t["j"]): t["value"] for t in ji.definition_4_terms(arr, p)}
    bx = b.cross(a[1])
    ok = ok and terms[("first", 1, 0)] == 0 and terms[("second", 0, 1)] == 0
    ok = ok and terms[("first", 0, 1)] == A1.det_G * lam1 ** 2 * s1[2] * bx.dot(bx)
    ok = ok and bx.is_zero() == projectively_equal(p[1], arr.epipole(1, 0))
    depth = A1.depth_expr(arr.centers[1])
    R = lambda x: sp.Rational(int(x.p), int(x.q))  # noqa: E731
    norm = sp.sqrt(sum(R(A1.G[2, k]) ** 2 for k in range(3)))
    ok = ok and sp.simplify(depth - R(A1.det_G) * R(s1[2]) / (abs(R(A1.det_G)) * norm)) == 0
    return Outcome(ok, "", {"s1": s1, "s2": s2})


def gen_lemma_8_proof(src):
    inst = gen_lemma_8(src)
    arr = inst["arrangement"]
    inst["p"] = ji.E_point(arr, 1, gen.integer_vector(src, 3, 6) if src.boolean() else arr.epipole(1, 0))
    inst["lambda1"] = fmpq(src.choice((-3, -1, 2, 5)), src.integer(1, 3))
    return inst


# --- Lemma 2 ------------------------------------------------------------------------------------------------

def gen_lemma_2(src):
    arr = any_arrangement(src, ARR_KINDS)
    p, j = e_point(src, arr)
    return {"arrangement": arr, "p": p, "j": j}


def check_lemma_2_corrected(inst) -> Outcome:
    """Corrected Lemma 2 (any arrangement, D_A possibly empty): for p in E_A, p in C_A iff p in E^{>=} (c_j of
    nonnegative depth in every camera, for some j with p in E_j) or (centres collinear and p = e).  When
    D_A != {}, E^{>=} = E^+ (so Lemma 2 as printed holds)."""
    arr, p = inst["arrangement"], inst["p"]
    es = ji.e_sets(arr)
    Ej = ji.E_indices(arr, p)
    e = ji.point_of_epipoles(arr)
    is_e = e is not None and all(projectively_equal(u, v) for u, v in zip(p, e))
    inC = ji.in_C(arr, p)[0]
    rhs = any(j in es.nonneg for j in Ej) or is_e
    ok = inC == rhs
    if es.domain_nonempty:
        ok = ok and es.nonneg == es.plus
    return Outcome(ok, "" if ok else f"in C {inC}, corrected rhs {rhs}",
                   {"E_indices": Ej, "E_nonneg": es.nonneg, "E_plus": es.plus, "p_is_e": is_e})


def lemma_2_evidence() -> Outcome:
    """Lemma 2 as printed (no hypothesis D_A != {}) fails for :func:`train_track_plus`: D_A = {} (Gordan
    certificate), so E^+ = {}, centres not collinear, yet p = (P, e_21, e_31) in E_1 lies in C_A for every P tried
    (c_1 has depth 0, 0, 5 >= 0)."""
    arr = train_track_plus()
    emp = dom.nonempty(arr)
    pts = [ji.E_point(arr, 0, u) for u in ([1, 2, 3], [0, 0, 1], [1, 0, 0], [-4, 1, 1])]
    ok = (not emp.nonempty and dom.check_emptiness_answer(arr, emp) and not arr.centers_collinear()
          and ji.e_sets(arr).plus == [] and all(ji.in_C(arr, p)[0] for p in pts))
    return Outcome(ok, "D_A = {}, E^+ = {}, but E_1 ∩ C_A != {}",
                   {"cameras": arr, "gordan": emp.certificate, "points_of_E_1_in_C": pts})


# --- Lemma 3 ------------------------------------------------------------------------------------------------

def check_lemma_3(inst) -> Outcome:
    """E^{++} ⊆ closure of X_A: for p in E_j with c_j of positive depth in every other camera, the independent
    closure decision says inside with a witness that re-checks; and the proof's curve v(s) = (s G_j^{-1} p_j, 0) +
    c_j is in D_A for small s of one sign (checked at s = +-2^-20 by Definition 1 and the cameras' depths)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    es = ji.e_sets(arr)
    if j not in es.plusplus:
        return Outcome(True, "c_j not in front of every other camera", vacuous=True)
    cx = ji.decide_chiral_closure(arr, p)
    ok = cx.inside and ji.check_chiral_closure_witness(arr, p, cx.witness)
    a = arr[j].G.solve(ji.image_tuple(arr, p)[j])
    some = False
    for s in (fmpq(1, 2 ** 20), fmpq(-1, 2 ** 20)):
        v = Vector(list(a * s) + [0]) + arr.centers[j]
        some = some or dom.decide_definition_1(v, arr).inside
    return Outcome(ok and some, "" if ok and some else "E^{++} point not in the closure",
                   {"route": cx.route, "curve_in_D": some})


def gen_lemma_3(src):
    for _ in range(40):
        arr = any_arrangement(src, ("facing-generic", "facing-collinear", "e0", "named", "facing-center-on-plane"))
        es = ji.e_sets(arr)
        if es.plusplus:
            j = src.choice(es.plusplus)
            p, _ = e_point(src, arr, j)
            return {"arrangement": arr, "p": p, "j": j}
    arr = example_2()
    return {"arrangement": arr, "p": e_point(src, arr, 0)[0], "j": 0}


# --- Theorem 5 ----------------------------------------------------------------------------------------------

def _theorem_5_data(inst):
    arr, p = inst["arrangement"], inst["p"]
    cl = ji.decide_joint_image_closure(arr, p)
    lhs = cl.inside and ji.in_C(arr, p)[0]
    cx = ji.decide_chiral_closure(arr, p)
    ok_cert = (ji.check_chiral_closure_witness(arr, p, cx.witness) if cx.inside
               else ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    x = ji.decide_chiral_joint_image(arr, p)
    es = ji.e_sets(arr)
    Ej = ji.E_indices(arr, p)
    in_plus = any(j in es.plus for j in Ej)
    in_zero = any(j in es.zero for j in Ej)
    e = ji.point_of_epipoles(arr)
    is_e = e is not None and all(projectively_equal(u, v) for u, v in zip(p, e))
    return arr, lhs, cx.inside, ok_cert, x.inside, in_plus, in_zero, is_e, es


def _t5_hyp(arr, es, case):
    if not es.domain_nonempty:
        return False
    coll = arr.centers_collinear()
    if case == 8:
        return not es.zero
    if case == 9:
        return bool(es.zero) and not coll
    return coll


def check_theorem_5(case, corrected):
    def check(inst) -> Outcome:
        arr, lhs, xbar, ok_cert, xa, in_plus, in_zero, is_e, es = _theorem_5_data(inst)
        if not _t5_hyp(arr, es, case):
            return Outcome(True, f"hypothesis of eq. ({case}) not met", vacuous=True)
        p = inst["p"]
        coll = arr.centers_collinear()
        if corrected and case in (8, 9):
            lhs = lhs and not ji.in_exceptional(arr, p)
        if case == 8:
            if corrected and coll:  # (8) needs noncollinear centres; collinear is (10)
                return Outcome(True, "collinear centres: the case of (10)", vacuous=True)
            ok, rhs = lhs == xbar, xbar
        elif case == 9:
            rhs1, rhs2 = xa or in_plus, xbar or in_zero
            ok, rhs = lhs == rhs1 == rhs2, (rhs1, rhs2)
        else:
            rhs1, rhs2 = xa or in_plus or is_e, xbar or in_zero or is_e
            ok, rhs = lhs == rhs1 == rhs2, (rhs1, rhs2)
        ok = ok and ok_cert
        return Outcome(ok, "" if ok else f"lhs (closure of J ∩ C) {lhs}, rhs {rhs}",
                       {"lhs": lhs, "rhs": rhs, "closure_X": xbar, "label": inst.get("label")})
    return check


def gen_theorem_5(case):
    kinds = {8: ("facing-generic", "lemma-1-family", "facing-center-on-plane", "named", "facing-collinear"),
             9: ("e0", "planar", "named", "facing-center-on-plane"),
             10: ("facing-collinear", "planar", "named", "e0")}[case]

    def g(src):
        for _ in range(40):
            arr = any_arrangement(src, kinds, m=2 if case == 10 and src.boolean() else None)
            es = ji.e_sets(arr)
            if _t5_hyp(arr, es, case):
                break
        kind = src.choice(("image", "E", "E", "e", "Binf", "image"))
        if kind == "E":
            js = es.zero if (es.zero and src.boolean()) else list(range(arr.m))
            p = e_point(src, arr, src.choice(js))[0]
        elif kind == "e" and ji.point_of_epipoles(arr) is not None:
            p = _rescale(src, ji.point_of_epipoles(arr))
        elif kind == "Binf":
            p = _rescale(src, ji.phi(arr, src.choice(list(ji.baseline_points_at_infinity(arr).values()))))
        else:
            p = image_of_point(src, arr)[0]
        return {"arrangement": arr, "p": p, "label": kind}
    return g


def theorem_5_eq8_evidence() -> Outcome:
    """(8) as printed fails twice.  (i) :func:`lemma_1_counterexample`: D_A != {}, E^0 = {}, centres not collinear;
    p = phi_A((0,0,1,0)) is in the closure of J_A and in C_A but not in the closure of X_A (certificate re-checked).
    (ii) :func:`collinear_e_outside` (m = 2, E^0 = {}): e is in the closure of J_A and in C_A (all inequalities 0)
    but not in the closure of X_A ((8) states no noncollinearity hypothesis)."""
    out = {}
    ok = True
    for name, arr, p in (("lemma-1 point", lemma_1_counterexample(), None),
                         ("e, collinear", collinear_e_outside(), None)):
        p = ji.phi(arr, Vector([0, 0, 1, 0])) if name.startswith("lemma") else ji.point_of_epipoles(arr)
        es = ji.e_sets(arr)
        cl = ji.decide_joint_image_closure(arr, p)
        cx = ji.decide_chiral_closure(arr, p)
        good = (es.domain_nonempty and not es.zero and cl.inside and ji.in_C(arr, p)[0] and not cx.inside
                and ji.check_chiral_closure_certificate(arr, p, cx.certificate))
        ok = ok and good
        out[name] = {"cameras": arr, "p": p, "closure_X_certificate": cx.certificate, "confirmed": good}
    return Outcome(ok, "two points of (closure J) ∩ C_A outside the closure of X_A with E^0 = {}", out)


def theorem_5_eq9_evidence() -> Outcome:
    """(9) as printed fails for :func:`lemma_1_counterexample_e0` (E^0 = E_3 != {}, centres not collinear):
    p = phi_A((0,0,1,0)) is in the closure of J_A and in C_A, but not in X_A ∪ E^+ (unique preimage outside D_A,
    p in no E_j) nor in the closure of X_A ∪ E^0."""
    arr = lemma_1_counterexample_e0()
    p = ji.phi(arr, Vector([0, 0, 1, 0]))
    es = ji.e_sets(arr)
    cx = ji.decide_chiral_closure(arr, p)
    ok = (es.domain_nonempty and es.zero and not arr.centers_collinear() and ji.in_C(arr, p)[0]
          and ji.decide_joint_image_closure(arr, p).inside and not ji.decide_chiral_joint_image(arr, p).inside
          and not ji.E_indices(arr, p) and not cx.inside and ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    return Outcome(ok, "a point of (closure J) ∩ C_A outside X_A ∪ E^+", {"cameras": arr, "p": p, "E0": es.zero})


# --- the sets E^+, E^{++}, E^0 and the text around Theorem 5 --------------------------------------------------

def check_e_sets(inst) -> Outcome:
    """§4: E^{++} ⊆ E^+ (positive depth in every other camera puts c_j in D_A), and when D_A != {}:
    E^+ = E^{++} ∪ E^0 (disjoint as index sets), with c_j in D_A iff c_j has nonnegative depth in every camera."""
    arr = inst["arrangement"]
    es = ji.e_sets(arr)
    ok = set(es.plusplus) <= set(es.plus)
    if es.domain_nonempty:
        ok = ok and set(es.plus) == set(es.plusplus) | set(es.zero) and not set(es.plusplus) & set(es.zero)
        ok = ok and es.plus == es.nonneg
    return Outcome(ok, "", {"E_plus": es.plus, "E_plusplus": es.plusplus, "E_zero": es.zero,
                            "D_nonempty": es.domain_nonempty})


def check_e0_in_C(inst) -> Outcome:
    """§4: E^0 is always contained in C_A (points of E_j, j in E^0)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    if j not in ji.e_sets(arr).zero:
        return Outcome(True, "j not in E^0", vacuous=True)
    return Outcome(ji.in_C(arr, p)[0], "", {"j": j})


def gen_e0_points(src):
    for _ in range(40):
        arr = any_arrangement(src, ("e0", "planar", "named"))
        es = ji.e_sets(arr)
        if es.zero:
            j = src.choice(es.zero)
            return {"arrangement": arr, "p": e_point(src, arr, j)[0], "j": j}
    arr = stereo_pair()
    return {"arrangement": arr, "p": e_point(src, arr, 1)[0], "j": 1}


def _restricted_forms(arr, j):
    c = arr.centers[j]
    return [Vector(list(n[0:3])) for n in arr.rays if n.dot(c) == 0]


def check_e0_refined(inst) -> Outcome:
    """Corrected text claim (E^0 decided exactly): for j in E^0, E_j ⊆ closure(X_A) iff the restricted active
    forms n_i[1:3] (i with c_j on L_i) are positive multiples of one vector; otherwise an explicit point of E_j
    with mixed signs (built here) is certified outside the closure, and a point with equal signs inside.  The
    closure answers are re-checked (witness / Motzkin certificates)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    es = ji.e_sets(arr)
    if j not in es.zero:
        return Outcome(True, "j not in E^0", vacuous=True)
    fs = _restricted_forms(arr, j)
    f0 = fs[0]
    prop = all(f.cross(f0).is_zero() and f.dot(f0) > 0 for f in fs)
    cx = ji.decide_chiral_closure(arr, p)
    ok = (ji.check_chiral_closure_witness(arr, p, cx.witness) if cx.inside
          else ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    if prop:
        ok = ok and cx.inside
    else:
        g = next(f for f in fs if not (f.cross(f0).is_zero() and f.dot(f0) > 0))
        # a with f0.a = 1, g.a = -1 (or f0.a = 1 and g.a < 0 if g = -k f0)
        M = Matrix.from_rows([f0, g])
        a = M.solve(Vector([1, -1])) if M.rank() == 2 else f0
        pm = ji.E_point(arr, j, arr[j].G @ a)
        cm = ji.decide_chiral_closure(arr, pm)
        ok = ok and not cm.inside and ji.check_chiral_closure_certificate(arr, pm, cm.certificate)
        ok = ok and ji.in_C(arr, pm)[0]
    return Outcome(ok, "", {"positively_proportional": prop, "inside": cx.inside})


def e0_text_evidence() -> Outcome:
    """§4 says E^0 "may intersect (but not be contained in)" the closure of X_A, and that for the stereo pair and
    the planar camera array only parts of E^0 are in it.  For the stereo pair [I|0], [I|(-1,0,0)] (and the planar
    array of :func:`planar_array`), E^0 = E_A and E^0 ⊆ closure(X_A): at c_j the active forms are
    n_i = (0,0,1,0) for all i, so d = s (G_j^{-1} p_j, 0) with s = sign(p_j3) (any s if p_j3 = 0) satisfies
    n_i^T d = s p_j3 >= 0 for every active i: the sign rule holds for every p_j.  Checked (witness re-checked) on
    a grid of p_j including p_j3 = 0 and p_j = epipoles; and for these arrangements (8) holds: closure(J) ∩ C_A =
    closure(X_A) on every point tested."""
    ok = True
    ev = {}
    grid = [[1, 2, 3], [0, 0, 1], [1, 0, 0], [3, -1, -2], [0, 1, 0], [-5, 2, 1], [2, 2, -1]]
    for name, arr in (("stereo pair", stereo_pair()), ("planar array", planar_array())):
        es = ji.e_sets(arr)
        ok = ok and es.zero == list(range(arr.m))
        for j in es.zero:
            fs = _restricted_forms(arr, j)
            ok = ok and all(f == fs[0] for f in fs)
            for u in grid + [arr.epipole(j, (j + 1) % arr.m)]:
                p = ji.E_point(arr, j, u)
                cx = ji.decide_chiral_closure(arr, p)
                ok = ok and cx.inside and ji.check_chiral_closure_witness(arr, p, cx.witness)
                ok = ok and ji.in_C(arr, p)[0]
        ev[name] = {"cameras": arr, "E0": es.zero}
    return Outcome(ok, "for the stereo pair and the planar array E^0 is contained in the closure of X_A", ev)


def gen_e0_refined(src):
    inst = gen_e0_points(src)
    if src.integer(0, 2) == 0:
        arr = e0_mixed()
        inst = {"arrangement": arr, "p": e_point(src, arr, 1)[0], "j": 1}
    return inst


# --- Example 2, Figs. 6-7 -------------------------------------------------------------------------------------

def check_example_2(inst) -> Outcome:
    """Example 2 / Figs. 6-7 (printed cameras): for p_1 on the documented line (u, 0, 1) and random p_1, the
    epipolar segment computed from Definition 4's inequalities (sympy roots) equals the one computed from D_A
    (preimage ray and Definition 1) up to the epipole e_21; for p_1 = (-4, 0, 1) the closure is the closed
    segment from e_21 = (1, 1, 1) to (-4, 0, 1) (the vanishing point of the ray), and with p_23 = 1 the three
    inequalities have degrees 2, 1, 1 in (p_21, p_22) ("one quadratic and two linear")."""
    from ...chirality import epipolar_segment as es

    arr = example_2()
    p1 = inst["p1"]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    ok = seg.consistent
    ev = {"p1": p1, "closure": seg.to_json()["closure"]}
    if list(p1) == [-4, 0, 1]:
        arcs = seg.closure
        ok = ok and len(arcs) == 1 and arcs[0].closed == (True, True)
        ends = {tuple(arcs[0].start.point_list()), tuple(arcs[0].end.point_list())}
        ok = ok and ends == {(1, 1, 1), (-4, 0, 1)}
        ok = ok and es.degrees_on_chart(arr[0], arr[1], p1) == [2, 1, 1]
        ev["degrees_on_p23=1"] = es.degrees_on_chart(arr[0], arr[1], p1)
    return Outcome(ok, "" if ok else "C_A route and D_A route disagree / printed picture not reproduced", ev)


def gen_example_2(src):
    k = src.integer(0, 2)
    if k == 0:
        return {"p1": Vector([-4, 0, 1])}
    if k == 1:
        return {"p1": Vector([fmpq(src.integer(-12, 12), 2), 0, 1])}
    for _ in range(20):
        p1 = gen.integer_vector(src, 3, 6)
        if not projectively_equal(p1, Vector([-1, -1, -1])):
            return {"p1": p1}
    return {"p1": Vector([1, 0, 0])}


# --- registration -------------------------------------------------------------------------------------------

LEMMA_7_STATEMENT = {
    21: "For q not on l_12: b_12^T (a_1 x a_2) = 0 (eq. (21)).",
    22: "For q not on l_12: sign(lambda_1 q_4) = sign((a_1 x a_2)^T (b_12 x a_2)) (eq. (22)).",
    23: "For q not on l_12: sign(lambda_2 q_4) = sign((a_1 x a_2)^T (b_12 x a_1)) (eq. (23)).",
    24: "For q not on l_12: sign(lambda_1 lambda_2) = sign((b_12 x a_1)^T (b_12 x a_2)) (eq. (24)).",
}

register(claim(
    id="chiral-domain/definition-2", source=_src(S4, "Definition 2"), kind="definition",
    statement="X_A = phi_A(D_A), decided exactly with a preimage in D_A or a certificate.",
    check=check_definition_2, generate=gen_definition_2, default_instances=20))

register(claim(
    id="chiral-domain/definition-3", source=_src(S4, "Definition 3"), kind="definition",
    statement="E_j = e_1j x .. P^2_j .. x e_mj with e_ij = A_i c_j, E_A = union of the E_j; E_A lies in the closure "
              "of J_A.",
    check=check_definition_3, generate=gen_definition_3, default_instances=15))

register(claim(
    id="chiral-domain/theorem-3", source=_src(S4, "Theorem 3"), kind="theorem",
    statement="For distinct centres, the Zariski closure of J_A is J_A ∪ E_A.",
    check=check_theorem_3, generate=gen_point_instance, default_instances=20))

register(claim(
    id="chiral-domain/section-4/multiview-constraints", source=_src(S4, "text before Definition 3"),
    kind="text claim",
    statement="The epipolar and trifocal constraints cut out the joint image variety.",
    check=check_multiview_text, generate=gen_multiview, default_instances=15))

register(claim(
    id="chiral-domain/theorem-4", source=_src(S4, "Theorem 4"), kind="theorem",
    statement="The Euclidean closure of J_A equals its Zariski closure J_A ∪ E_A (the proof's curve v(s)).",
    check=check_theorem_4, generate=gen_definition_3, default_instances=15))

register(claim(
    id="chiral-domain/remark-6", source=_src(S4, "Remark 6"), kind="remark",
    statement="(a:b) -> (a^3+ab^2 : a^2b+b^3 : a^3) has image on y^2 z = x^2 (x - z), which has an isolated real "
              "point (0:0:1) not in the closure of the image.",
    check=check_remark_6, examples={"printed map": {}}))

register(claim(
    id="chiral-domain/definition-4/well-defined", source=_src(S4, "Definition 4, text after"), kind="definition",
    statement="The inequalities of C_A are well defined on (P^2)^m (even degree in every factor).",
    check=check_def4_well_defined, generate=gen_def4_scaled, default_instances=20))

register(claim(
    id="chiral-domain/definition-4/degree", source=_src(S4, "Definition 4, text after"), kind="definition",
    statement="The inequalities of C_A are biquadratic: of degree (2, 2).",
    check=check_def4_degree, generate=gen_arr, default_instances=4))

register(claim(
    id="chiral-domain/definition-4/order-independent", source=_src(S4, "Definition 4, text after"),
    kind="definition",
    statement="The sign conditions do not depend on the order of the cameras (relabelling permutes them).",
    check=check_def4_order, generate=gen_def4_perm, default_instances=15))

register(claim(
    id="chiral-domain/definition-4/b-ij", source=_src(S4, "Definition 4"), kind="definition",
    statement="b_ij = G_i^{-1} t_i - G_j^{-1} t_j is a direction of the baseline connecting c_i and c_j.",
    check=check_def4_baseline, generate=gen_arr, default_instances=15))

register(claim(
    id="chiral-domain/section-7/b-ij-restatement", source=_src(S7, "Proofs from Section 4, first sentence"),
    kind="text claim",
    statement="Recall from Definition 4 that b_ij = G_i^{-1} t_i - G_i^{-1} t_j.",
    check=check_def4_baseline, generate=gen_arr, default_instances=5,
    erratum=Erratum(
        printed="b_ij = G_i^{-1} t_i - p_i G_i^{-1} t_j (the p_i is an extraction artefact; the index of the second "
                "G is i).",
        corrected="b_ij = G_i^{-1} t_i - G_j^{-1} t_j, as in Definition 4 (and as used in (25) and Lemma 8).",
        evidence=b_restated_evidence, errata_id="E15 seed 000 §7: restatement of b_ij")))

register(claim(
    id="chiral-domain/lemma-6", source=_src(S7, "Lemma 6"), kind="lemma",
    statement="a_1, a_2, b_12 are collinear in R^3 iff q is on the baseline l_12; then p_1 = e_12, p_2 = e_21.",
    check=check_lemma_6, generate=_pair_instance, default_instances=25))

for _n in (21, 22, 23, 24):
    register(claim(
        id=f"chiral-domain/lemma-7/eq-{_n}", source=_src(S7, f"Lemma 7 ({_n})"), kind="lemma",
        statement=LEMMA_7_STATEMENT[_n], check=check_lemma_7(_n), generate=_pair_instance_off, default_instances=20,
        proof=f"chiral_domain_lemma_7_eq{_n}"))

register(claim(
    id="chiral-domain/lemma-7/eq-25-28", source=_src(S7, "proof of Lemma 7, (25)-(28)"), kind="lemma",
    statement="lambda_1 a_1 - lambda_2 a_2 = q_4 b (25) and its cross products (26)-(28), as printed.",
    check=check_lemma_7_25_28, generate=_pair_instance, default_instances=20, proof="chiral_domain_lemma_7_eq25"))

register(claim(
    id="chiral-domain/remark-7", source=_src(S7, "Remark 7"), kind="remark",
    statement="w p_1 = G p_2 + rho t with w, rho > 0 iff lambda_1 p_1 = lambda_2 G p_2 + q_4 t with lambda_1 q_4, "
              "lambda_2 q_4, lambda_1 lambda_2 > 0; the signs come from the image data (Lemma 7).",
    check=check_remark_7, generate=gen_remark_7, default_instances=20))

register(claim(
    id="chiral-domain/lemma-1", source=_src(S4, "Lemma 1 (6)"), kind="lemma",
    statement="If D_A is nonempty and the centres are not collinear, X_A = J_A ∩ C_A.",
    check=check_lemma_1_corrected, generate=gen_lemma_1, default_instances=20,
    erratum=Erratum(
        printed="Let D_A be nonempty. If the centres of A are not collinear, then X_A = J_A ∩ C_A (6).",
        corrected="X_A = (J_A ∩ C_A) \\ B_A, B_A = {phi_A((b_ij, 0)) : i < j, (b_ij, 0) not in D_A}: the only "
                  "points of J_A ∩ C_A outside X_A are images of baseline points at infinity q = (b_ij, 0) with "
                  "(n_i^T q)(n_j^T q) < 0 that lie on L_k for every camera k with c_k off l_ij.",
        evidence=lemma_1_evidence, errata_id="E10 seed 000 Lemma 1 (6): J_A ∩ C_A is larger than X_A")))

register(claim(
    id="chiral-domain/lemma-1/collinear", source=_src(S4, "Lemma 1 (7)"), kind="lemma",
    statement="If D_A is nonempty and the centres are collinear, X_A \\ {e} = (J_A ∩ C_A) \\ {e}.",
    check=check_lemma_1_collinear, generate=gen_lemma_1_collinear, default_instances=20))

register(claim(
    id="chiral-domain/lemma-1/closure-in-C", source=_src(S4, "Lemma 1, last sentence"), kind="lemma",
    statement="In both cases the closure of X_A is contained in C_A.",
    check=check_lemma_1_closure, generate=gen_in_closure, default_instances=20))

register(claim(
    id="chiral-domain/lemma-1/eq-35", source=_src(S7, "proof of Lemma 1, (35), (37), (41)-(42)"), kind="lemma",
    statement="(37): for q not on l_ij, sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_i)); (35) is Definition "
              "4's first inequality.",
    check=check_eq_37_corrected, generate=gen_eq_37, default_instances=15,
    erratum=Erratum(
        printed="(35)/(37)/(41)-(42) use (a_i x a_j)^T (b_ij x a_i); Definition 4 has (b_ij x a_j).",
        corrected="sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_j)) (Lemma 7 (22)); (a_i x a_j)^T (b_ij x a_i) "
                  "has the sign of lambda_j q_4 (Lemma 7 (23)). (35) should read as Definition 4.",
        evidence=eq_37_evidence, errata_id="E11 seed 000 Lemma 1 proof (35)/(37): a_i for a_j")))

register(claim(
    id="chiral-domain/lemma-1/eq-38-40", source=_src(S7, "proof of Lemma 1, (38)-(40)"), kind="lemma",
    statement="For q off l_ik and l_jk: sign(lambda_i lambda_j) = sign((b_ik x a_i)^T (b_ik x a_k)) * "
              "sign((b_jk x a_j)^T (b_jk x a_k)).",
    check=check_eq_38_40, generate=gen_eq_38, default_instances=12))

register(claim(
    id="chiral-domain/lemma-8", source=_src(S7, "Lemma 8"), kind="lemma",
    statement="For two cameras: if c_j has nonnegative depth in the other camera, E_j ⊆ C_A; otherwise (e_12, e_21) "
              "is the only point of E_j in C_A.",
    check=check_lemma_8, generate=gen_lemma_8, default_instances=25))

register(claim(
    id="chiral-domain/lemma-8/proof", source=_src(S7, "proof of Lemma 8, (43)-(48)"), kind="lemma",
    statement="s_1 = G_1 b = e_12, s_2 = -G_2 b = e_21; (43)-(46); (47); (48) depth(c_2; A_1) = det(G_1) s_13 / "
              "(|det G_1| |G_1,3.|).",
    check=check_lemma_8_proof, generate=gen_lemma_8_proof, default_instances=10))

register(claim(
    id="chiral-domain/lemma-2", source=_src(S4, "Lemma 2"), kind="lemma",
    statement="If the centres are not collinear, E_A ∩ C_A = E_A^+; otherwise E_A ∩ C_A = E_A^+ ∪ {e}.",
    check=check_lemma_2_corrected, generate=gen_lemma_2, default_instances=25,
    erratum=Erratum(
        printed="Let A be an arrangement of finite cameras. If the centres are not collinear then E_A ∩ C_A = E_A^+; "
                "otherwise E_A ∩ C_A = E_A^+ ∪ {e} (no hypothesis D_A != {}).",
        corrected="Replace E_A^+ by E_A^{>=} (the E_j with c_j of nonnegative depth in every camera); it equals E_A^+ "
                  "when D_A != {} (so Lemma 2 holds under Theorem 5's hypothesis D_A != {}).",
        evidence=lemma_2_evidence, errata_id="E12 seed 000 Lemma 2: needs D_A != {}")))

register(claim(
    id="chiral-domain/lemma-3", source=_src(S4, "Lemma 3"), kind="lemma",
    statement="E_A^{++} is contained in the closure of X_A.",
    check=check_lemma_3, generate=gen_lemma_3, default_instances=12))

register(claim(
    id="chiral-domain/section-4/E-sets", source=_src(S4, "text before Theorem 5"), kind="text claim",
    statement="E^+ is divided into E^{++} and E^0.",
    check=check_e_sets, generate=gen_arr, default_instances=20))

register(claim(
    id="chiral-domain/section-4/E0-in-C", source=_src(S4, "text before Theorem 5"), kind="text claim",
    statement="E^0_A is always contained in C_A.",
    check=check_e0_in_C, generate=gen_e0_points, default_instances=15))

register(claim(
    id="chiral-domain/section-4/E0-closure", source=_src(S4, "text before and after Theorem 5"), kind="text claim",
    statement="E^0_A may intersect (but not be contained in) the closure of X_A; for the stereo pair and the planar "
              "camera array only parts of E^0_A are in the closure.",
    check=check_e0_refined, generate=gen_e0_refined, default_instances=12,
    erratum=Erratum(
        printed="E^0 may intersect (but not be contained in) the closure of X_A; ... only parts of E^0 are included "
                "in the closed set ... particularly relevant for ... the stereo pair and the planar camera array.",
        corrected="For j in E^0, p in E_j is in the closure of X_A iff the signs of n_i^T (G_j^{-1} p_j, 0) over the "
                  "cameras i with c_j on L_i (j included) are not both +1 and -1; E_j ⊆ closure iff these restricted "
                  "forms are positive multiples of one another — true for the stereo pair and planar camera arrays "
                  "with a common principal plane, for which E^0 ⊆ closure(X_A) and (8) holds.",
        evidence=e0_text_evidence, errata_id="E14 seed 000 §4: E^0 for the stereo pair and planar arrays")))

register(claim(
    id="chiral-domain/theorem-5/eq-8", source=_src(S4, "Theorem 5 (8)"), kind="theorem",
    statement="D_A nonempty and E^0_A empty: closure(J_A) ∩ C_A = closure(X_A).",
    check=check_theorem_5(8, corrected=True), generate=gen_theorem_5(8), default_instances=24, weight=0.5,
    erratum=Erratum(
        printed="If the camera centres are in general position, i.e. E^0_A = {}, then closure(J_A) ∩ C_A = "
                "closure(X_A) (8).",
        corrected="If E^0_A = {} and the centres are not collinear: (closure(J_A) ∩ C_A) \\ B_A = closure(X_A) "
                  "(B_A of corrected Lemma 1); for collinear centres (10) applies (e may be outside closure(X_A)).",
        evidence=theorem_5_eq8_evidence, errata_id="E13 seed 000 Theorem 5 (8), (9)")))

register(claim(
    id="chiral-domain/theorem-5/eq-9", source=_src(S4, "Theorem 5 (9)"), kind="theorem",
    statement="D_A nonempty, E^0_A nonempty, centres not collinear: closure(J_A) ∩ C_A = X_A ∪ E^+_A = "
              "closure(X_A) ∪ E^0_A.",
    check=check_theorem_5(9, corrected=True), generate=gen_theorem_5(9), default_instances=24, weight=0.5,
    erratum=Erratum(
        printed="closure(J_A) ∩ C_A = X_A ∪ E_A^+ = closure(X_A) ∪ E_A^0 (9).",
        corrected="(closure(J_A) ∩ C_A) \\ B_A = X_A ∪ E_A^+ = closure(X_A) ∪ E_A^0 (the second equality holds as "
                  "printed); closure(X_A) itself is decided exactly by the sign rule on E^0.",
        evidence=theorem_5_eq9_evidence, errata_id="E13 seed 000 Theorem 5 (8), (9)")))

register(claim(
    id="chiral-domain/theorem-5/eq-10", source=_src(S4, "Theorem 5 (10)"), kind="theorem",
    statement="D_A nonempty, centres collinear: closure(J_A) ∩ C_A = X_A ∪ E^+_A ∪ {e} = closure(X_A) ∪ E^0_A ∪ {e}.",
    check=check_theorem_5(10, corrected=False), generate=gen_theorem_5(10), default_instances=24, weight=0.5))

register(claim(
    id="chiral-domain/example-2", source=_src(S4, "Example 2, Figs. 6-7"), kind="example",
    statement="For A_1 = [I | 0], A_2 = [I | (1,1,1)], the inequalities of C_A clip the epipolar line of p_1 to the "
              "chiral segment; with p_23 = 1 one inequality is quadratic in p_2 and two are linear.",
    check=check_example_2, generate=gen_example_2, default_instances=8,
    examples={"p_1 = (-4, 0, 1)": {"p1": Vector([-4, 0, 1])}}))
