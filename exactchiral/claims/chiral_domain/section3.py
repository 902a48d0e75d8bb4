"""Seed 000 §3: the chiral domain D_A (Definition 1, Theorem 1, Remarks 2–5, Theorem 2, Example 1, Fig. 4–5)."""

from __future__ import annotations

import numpy as np

from ... import generate as gen
from ...chirality import domain as dom
from ...cones.cone import Cone
from ...floating import geometry as fgeo
from ...geometry import N_INF, Arrangement, Camera, camera_from_ray
from ...numbers import Matrix, Vector
from ..base import Erratum, FloatOutcome, Outcome, checks
from ._common import certified_membership, empty_domain_arrangement, iff, in_front, printed_holds, sources

source = sources("§3")

# --- the paper's arrangements -----------------------------------------------------------------------------------

#: Fig. 4 / Remark 3: two cameras on a train track facing opposite directions (printed matrices).
TRAIN_TRACK = ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]])
#: Example 1: the printed principal rays; centres chosen by us on each principal plane (the text gives none).
EXAMPLE_1_RAYS = ((-1, 0, 0, 0), (1, -1, 0, 0), (0, 1, -1, 0), (0, 0, 1, -1))
EXAMPLE_1_CENTERS = ((0, 0, 0), (1, 1, 0), (0, 1, 1), (0, 0, 1))
#: Fig. 5a (arrangement A) and 5c (arrangement B): printed rays; centres ours ("parallel tracks").
FIG5_A_RAYS = ((0, 0, 1, 0), (0, 0, 1, -1))
FIG5_B_RAYS = ((0, 0, 1, 0), (0, 0, -1, 1))
FIG5_CENTERS = ((0, 0, 0), (1, 0, 1))


def train_track() -> Arrangement:
    return Arrangement([Camera(M) for M in TRAIN_TRACK])


def from_rays(rays, centers) -> Arrangement:
    """Finite cameras with exactly the given principal rays and centres (see geometry.camera_from_ray)."""
    return Arrangement([camera_from_ray(n, c) for n, c in zip(rays, centers)])


def example_1() -> Arrangement:
    return from_rays(EXAMPLE_1_RAYS, EXAMPLE_1_CENTERS)


def fig5_A() -> Arrangement:
    return from_rays(FIG5_A_RAYS, FIG5_CENTERS)


def fig5_B() -> Arrangement:
    return from_rays(FIG5_B_RAYS, FIG5_CENTERS)


# --- generators -------------------------------------------------------------------------------------------------

POINTS = gen.POINT_KINDS


def _arrangement(src, m_max=6):
    m = src.integer(1, m_max)
    kinds = [k for k in gen.ARRANGEMENT_KINDS if not (k == "center-on-principal-plane" and m < 2)]
    return gen.arrangement(src, m=m, kind=src.choice(kinds), height=6)


def boundary_point(src, arr: Arrangement, x: Vector, height: int = 8) -> Vector:
    """A point on the boundary of D_A: the first point where the segment (1 - t) x + t y (x in front of every
    camera, y random in R^4) leaves the open cone P_+ = {v_4 > 0, n_i^T v > 0}; it lies on one or more principal
    planes or on L_inf, with nonnegative values of all the other forms."""
    fs = [l for _, l in dom.forms(arr)]
    for _ in range(100):
        y = gen.integer_vector(src, 4, height)
        ts = [l.dot(x) / (l.dot(x) - l.dot(y)) for l in fs if l.dot(y) < 0]
        if ts:
            t = min(ts)
            return x * (1 - t) + y * t
    raise gen.GenerationFailed("no boundary crossing found")


def gen_any(src) -> dict:
    """Any arrangement (m = 1..6, every kind, det G of both signs; D_A often empty), in half of the draws with
    its cameras mirrored to face a random point (so that points in D_A are common too), and a point of any kind."""
    arr = _arrangement(src)
    if src.boolean():
        arr = gen.facing(src, arr, height=6)[0]
    return {"arrangement": arr, "q": gen.point(src, src.choice(POINTS), arr, height=8)}


def gen_nonempty(src) -> dict:
    """An arrangement with D_A nonempty by construction (cameras mirrored to face a random point) and a point
    of any kind (on one or two principal planes, at infinity, centres, near the boundary, ...)."""
    arr, x = gen.facing(src, _arrangement(src), height=6)
    kind = src.choice(POINTS + ("boundary", "boundary"))
    q = boundary_point(src, arr, x) if kind == "boundary" else gen.point(src, kind, arr, height=8)
    return {"arrangement": arr, "q": q, "point_in_front": x}


def gen_empty(src, m_max: int = 4) -> dict:
    """An arrangement of at most m_max + 1 cameras with D_A = {} by construction (a camera opposing a nonnegative
    combination of the others' principal rays and n_inf, see _common.empty_domain_arrangement)."""
    for _ in range(20):
        arr = empty_domain_arrangement(src, _arrangement(src, m_max=m_max))
        if not dom.nonempty(arr).nonempty:
            return {"arrangement": arr}
    return {"arrangement": train_track()}


def gen_emptiness(src) -> dict:
    """D_A nonempty (cameras facing a point) or empty by construction, about half each, or any arrangement."""
    k = src.integer(0, 4)
    if k < 2:
        return {"arrangement": gen.facing(src, _arrangement(src), height=6)[0]}
    if k < 4:
        return gen_empty(src)
    return {"arrangement": _arrangement(src)}


# --- float cross-check ------------------------------------------------------------------------------------------

def float_membership(inst) -> FloatOutcome:
    """Float64 decision of q in D_A by the signs of N^T q (Remark 4's test, as float code would do it) vs the
    exact Definition 1 decision; the note gives the exact smallest nonzero |l(q)|."""
    arr, q = inst["arrangement"], inst["q"]
    exact = dom.decide_definition_1(q, arr).inside
    Nf = fgeo.N([A.to_numpy() for A in arr])
    vals = q.to_numpy() @ Nf
    fl = bool(np.all(vals >= 0) or np.all(vals <= 0))
    if not dom.nonempty(arr).nonempty:
        return None  # the float test presumes D_A != {} (Remark 4); nothing to compare
    margins = [abs(l.dot(q)) for _, l in dom.forms(arr) if l.dot(q) != 0]
    return FloatOutcome(fl == exact, f"float says {fl}, exact {exact}; smallest nonzero |l(q)| = "
                                     f"{float(min(margins)) if margins else 0:.3e}")


# --- Definition 1, Theorem 1 --------------------------------------------------------------------------------------

@checks("chiral-domain/definition-1", source("Definition 1"), "definition", generate=gen_any,
        float_check=float_membership, default_instances=60, directions={"if": 15, "only_if": 15})
def check_definition_1(inst) -> Outcome:
    """q is in D_A (chi(q; A) = 1) iff q is a limit in P^3 of finite points with positive depth in every camera; decided
    directly with a witness segment or a certificate.

    The Definition 1 decision carries a witness (s q + ε d finite with positive depth in every camera for all
    0 < ε <= ε_0, re-checked form by form and, at ε_0 and ε_0/2^10, by the cameras' own depth signs: "only if")
    or a certificate that q is no such limit, which the independent checker accepts ("if")."""
    arr, q = inst["arrangement"], inst["q"]
    m = dom.decide_definition_1(q, arr)
    ok = certified_membership(q, arr, m)
    if m.inside:
        s, d, eps = m.witness["s"], m.witness["d"], m.witness["eps"]
        ok = ok and all(in_front(q * s + d * e, arr) for e in (eps, eps / 1024))
    return iff(m.inside, m.inside, "witness/certificate rejected",
               {"inside": m.inside, "witness": m.witness, "certificate": m.certificate}, extra=ok)


def _has_point_in_front(inst) -> bool:
    """The hypothesis D_A != {}, certified by the instance's point in front of every camera."""
    return in_front(inst["point_in_front"], inst["arrangement"])


@checks("chiral-domain/theorem-1", source("Theorem 1"), "theorem", generate=gen_nonempty,
        hypothesis=_has_point_in_front, float_check=float_membership, default_instances=80,
        directions={"if": 20, "only_if": 20})
def check_theorem_1(inst) -> Outcome:
    """If D_A is nonempty, D_A = {q : (n_inf^T q)(n_i^T q) >= 0, (n_i^T q)(n_j^T q) >= 0 for all i, j}.

    Hypothesis D_A != {} (certified by a finite point of positive depth in every camera); then q in D_A by
    Definition 1 iff q satisfies the quadratic inequalities (3)."""
    arr, q = inst["arrangement"], inst["q"]
    m = dom.decide_definition_1(q, arr)
    t1, pair = dom.in_theorem_1_set(q, arr)
    return iff(m.inside, t1, f"Definition 1 says {m.inside}, (3) says {t1} (violated pair {pair})",
               {"definition_1": m.inside, "inequalities_3": t1, "violated_pair": pair})


# --- Remark 2 -----------------------------------------------------------------------------------------------------

@checks("chiral-domain/remark-2", source("Remark 2"), "remark", generate=gen_emptiness,
        directions={"if": 7, "only_if": 7})
def check_remark_2(inst) -> Outcome:
    """The chiral domain is nonempty iff it has nonempty interior.

    D_A != {} iff D_A has nonempty interior.  Only if: the witness x of Theorem 2 has an explicit box
    neighbourhood |v_k - x_k| < r of finite points with positive depth in every camera (its 16 corners checked
    exactly; every form is affine, so the box lies in D_A).  If: when the solver says D_A = {}, its Gordan
    certificate is re-checked (then the interior is empty too).  The generator draws empty and nonempty domains
    about equally often, so neither side is a lucky default."""
    arr = inst["arrangement"]
    e = dom.nonempty(arr)
    if not e.nonempty:
        return iff(False, False, "the emptiness certificate does not check", {"certificate": e.certificate},
                   extra=dom.check_emptiness_answer(arr, e))
    x = e.witness / e.witness[3]
    r = min(l.dot(x) / sum(abs(c) for c in l) for _, l in dom.forms(arr)) / 2
    # every v with |v_k - x_k| < r has l(v) >= l(x) - r * ||l||_1 > 0; check the box's corners exactly
    corners = [Vector([x[k] + (r if (corner >> k) & 1 else -r) for k in range(4)]) for corner in range(16)]
    box = r > 0 and in_front(x, arr) and all(in_front(v, arr) for v in corners)
    return iff(True, box, "the box around the witness leaves D_A", {"center": x, "radius": r})


# --- Remark 3 -----------------------------------------------------------------------------------------------------

def _finite_off_planes(inst) -> bool:
    """The hypothesis of Remark 3's sign statement: q finite and off both principal planes."""
    q = inst["q"]
    return q[3] != 0 and all(A.principal_plane.dot(q) != 0 for A in train_track())


def gen_remark_3(src) -> dict:
    """A finite point off the train-track cameras' principal planes (a random finite point, or one near a
    boundary with its last coordinate forced nonzero; redrawn, bounded, while it lies on a plane) and a point of
    L_inf ∩ L_A1."""
    arr = train_track()
    for _ in range(10):
        q = gen.point(src, src.choice(("finite", "finite", "near-boundary")), arr, height=8)
        q = Vector(list(q[0:3]) + [q[3] or src.choice((-2, 1, 3))])
        if _finite_off_planes({"q": q}):
            break
    line = gen._random_in_kernel(src, [arr[0].principal_plane, N_INF], 8)
    return {"q": q, "line_point": line}


@checks("chiral-domain/remark-3", source("Remark 3 and Fig. 4"), "remark", generate=gen_remark_3,
        hypothesis=_finite_off_planes)
def check_remark_3(inst) -> Outcome:
    """For the train-track cameras of Fig. 4, chi(q; A_1) = -chi(q; A_2) for finite q off the principal planes and D_A
    is empty, yet the points of L_inf ∩ L_A1 satisfy the inequalities (3).

    Fig. 4 train-track cameras: for finite q off the principal planes (the hypothesis) chi(q; A_1) =
    -chi(q; A_2); D_A is empty (certified) although the instance's point of L_inf ∩ L_A1 satisfies the
    inequalities (3) (and Definition 1 puts it outside D_A)."""
    arr, q, line_pt = train_track(), inst["q"], inst["line_point"]
    A1, A2 = arr
    e = dom.nonempty(arr)
    t1, _ = dom.in_theorem_1_set(line_pt, arr)
    ok = (not e.nonempty and dom.check_emptiness_answer(arr, e) and A1.chirality(q) == -A2.chirality(q)
          and t1 and not dom.decide_definition_1(line_pt, arr).inside)
    return Outcome(ok, "" if ok else "chi(q; A_1) = chi(q; A_2), D_A nonempty, or the line point fails (3)",
                   {"q": q, "point_on_Linf_cap_LA": line_pt})


def _on_some_plane_nonneg(inst) -> bool:
    """The hypothesis of Remark 3's last sentence: q finite, on the principal plane of some camera, with
    nonnegative depth in the others."""
    arr, q = inst["arrangement"], inst["q"]
    if q[3] == 0:
        return False
    signs = [A.depth_sign(q) for A in arr]
    return 0 in signs and -1 not in signs


def gen_remark_3_general(src) -> dict:
    """The first crossing of a segment leaving the front region of a facing arrangement: on some principal
    plane(s) or at infinity, with nonnegative depth in the other cameras; redrawn (bounded) while it is at
    infinity, so that the hypothesis (a finite point) holds on most draws."""
    arr, x = gen.facing(src, _arrangement(src), height=6)
    for _ in range(8):
        q = boundary_point(src, arr, x)
        if q[3] != 0:
            break
    return {"arrangement": arr, "q": q}


@checks("chiral-domain/remark-3/general", source("Remark 3, last sentence"), "remark", generate=gen_remark_3_general,
        hypothesis=_on_some_plane_nonneg)
def check_remark_3_general(inst) -> Outcome:
    """The non-strict inequalities (3) admit all points that lie on the principal planes of some cameras and have
    nonnegative depth in the others.

    Remark 3, last sentence: a finite point on the principal planes of some cameras with nonnegative depth in
    the others (the hypothesis) satisfies the non-strict inequalities (3)."""
    arr, q = inst["arrangement"], inst["q"]
    t1, pair = dom.in_theorem_1_set(q, arr)
    return Outcome(t1, "" if t1 else f"(3) fails at {pair}", {"depth_signs": [A.depth_sign(q) for A in arr]})


# --- Remark 4 -----------------------------------------------------------------------------------------------------

def _remark_4_points(arr, q) -> list:
    """q and the generators of Q = {v_4 >= 0, n_i^T v >= 0} (the points at which the printed set equality is
    compared)."""
    return [q] + [Vector(list(g)) for g in dom.chiral_domain_cone(arr).generators]


def gen_remark_4(src) -> dict:
    """Two draws in three: an arrangement with D_A != {} (the hypothesis) and a point of any kind
    (:func:`gen_nonempty`); one in three: D_A = {} by construction with at most 3 cameras (then n_inf and the rays,
    at most 4 vectors, cannot positively span R^4, so Q != {0}) and q a nonnegative combination of generators of
    Q: the printed statement, which has no hypothesis, fails there."""
    if src.integer(0, 2):
        return gen_nonempty(src)
    arr = gen_empty(src, m_max=2)["arrangement"]
    gens = [Vector(list(g)) for g in dom.chiral_domain_cone(arr).generators]
    q = Vector([0, 0, 0, 0])
    for g in gens:
        q = q + g * src.integer(0, 3)
    if q.is_zero():
        q = gens[0] if gens else gen.point(src, "finite", arr, height=8)
    return {"arrangement": arr, "q": q}


def _domain_nonempty(inst) -> bool:
    return dom.nonempty(inst["arrangement"]).nonempty


def remark_4_printed(inst) -> Outcome:
    """D_A is the projectivization of the polyhedral cone Q defined by q_4 >= 0 and n_i^T q >= 0 (no hypothesis stated).

    Remark 4 as printed (no hypothesis): D_A = P(Q), compared at q and at the generators of Q — each point x
    is in D_A (Definition 1) iff x or -x lies in Q."""
    arr, q = inst["arrangement"], inst["q"]
    for x in _remark_4_points(arr, q):
        inside, in_Q = dom.decide_definition_1(x, arr).inside, dom.in_remark_4_cone(x, arr)
        if inside != in_Q:
            return printed_holds(False, f"x = {list(x)}: in D_A {inside}, in P(Q) {in_Q}",
                                 {"x": x, "in_D_A": inside, "in_P(Q)": in_Q})
    return printed_holds(True, "", {})


def remark_4_evidence() -> Outcome:
    """Remark 4 as printed (no hypothesis) fails on the train-track cameras of Fig. 4: D_A is empty (Gordan
    certificate y with N y = 0) but q = (1, 0, 0, 0) lies in Q (n_1^T q = n_2^T q = q_4 = 0) and Definition 1
    certifies q is not in D_A."""
    arr = train_track()
    q = Vector([1, 0, 0, 0])
    e = dom.nonempty(arr)
    m = dom.decide_definition_1(q, arr)
    ok = (not e.nonempty and dom.check_emptiness_answer(arr, e) and dom.in_remark_4_cone(q, arr)
          and not m.inside and dom.check_membership_certificate(q, arr, m.certificate))
    return Outcome(ok, "train-track cameras: D_A empty, yet q = (1,0,0,0) is in Q",
                   {"cameras": arr, "q": q, "emptiness_certificate": e.certificate,
                    "definition_1_certificate": m.certificate})


@checks("chiral-domain/remark-4", source("Remark 4"), "remark", generate=gen_remark_4, hypothesis=_domain_nonempty,
        default_instances=60, directions={"if": 15, "only_if": 15},
        erratum=Erratum(
            corrected="If D_A is nonempty, D_A is the projectivization of Q (the hypothesis of Theorem 1, whose proof "
                      "the remark cites, is needed).",
            errata_id="E1 seed 000 Remark 4: missing hypothesis D_A != {}", kind="reading",
            printed_check=remark_4_printed, witness=lambda: {"arrangement": train_track(), "q": Vector([1, 0, 0, 0])},
            evidence=remark_4_evidence))
def check_remark_4_corrected(inst) -> Outcome:
    """D_A is the projectivisation of the cone Q = {q : q_4 >= 0, n_i^T q >= 0}.

    Corrected Remark 4 (hypothesis D_A != {} declared): q in D_A iff q or -q is in
    Q = {q_4 >= 0, n_i^T q >= 0}; Q is full-dimensional and its V-description (generators) and its irredundant
    H-description (facets) describe the same set, checked at q."""
    arr, q = inst["arrangement"], inst["q"]
    m = dom.decide_definition_1(q, arr)
    r4 = dom.in_remark_4_cone(q, arr)
    Qc = dom.chiral_domain_cone(arr)
    V = Cone([list(g) for g in Qc.generators], ambient=4)
    in_V = bool(V.contains(q)) or bool(V.contains(-q))
    fs = dict(dom.forms(arr))
    gens_ok = all(l.dot(g) >= 0 for g in Qc.generators for l in fs.values())
    facet_vals = [fs[f].dot(q) for f in Qc.facets]
    facets_only = all(v >= 0 for v in facet_vals) or all(v <= 0 for v in facet_vals)
    return iff(m.inside, r4, f"Definition 1 {m.inside}, Q (inequalities) {r4}, Q (generators) {in_V}, "
                             f"Q (facets only) {facets_only}",
               {"definition_1": m.inside, "in_Q_or_minus_Q": r4, "Q_generators": Qc.generators,
                "Q_facets": Qc.facets, "redundant_forms": sorted(Qc.redundant)},
               extra=r4 == in_V == facets_only and gens_ok and Qc.full_dimensional)


# --- Remark 5 and the text before Definition 1 ---------------------------------------------------------------------

def gen_remark_5(src) -> dict:
    """One camera and a point of any kind, finite points (the only ones that can lie outside D_{A}) weighted up
    so that both sides of the "iff" are common."""
    arr = gen.arrangement(src, m=1, height=6)
    return {"arrangement": arr, "q": gen.point(src, src.choice(POINTS + ("finite",) * 5), arr, height=8)}


@checks("chiral-domain/remark-5", source("Remark 5"), "remark", generate=gen_remark_5,
        directions={"if": 7, "only_if": 7})
def check_remark_5(inst) -> Outcome:
    """For one camera, D_{A} = {q : (n_A^T q)(n_inf^T q) >= 0}; so chi(q; {A}) = 1 on L_inf ∪ L_A.

    One camera: q in D_{A} (Definition 1) iff (n_A^T q)(n_inf^T q) >= 0, and q in D_{A} whenever it lies on
    L_inf ∪ L_A."""
    arr, q = inst["arrangement"], inst["q"]
    n = arr[0].principal_ray
    m = dom.decide_definition_1(q, arr)
    on_boundary = n.dot(q) == 0 or q[3] == 0
    return iff(m.inside, n.dot(q) * q[3] >= 0, f"Definition 1 {m.inside} vs Remark 5", {"inside": m.inside},
               extra=m.inside or not on_boundary)


def gen_one_camera_approach(src) -> dict:
    arr, x = gen.facing(src, gen.arrangement(src, m=1, height=6), height=6)
    kind = src.choice(("infinity", "on-principal-plane", "infinity-on-principal-plane"))
    return {"arrangement": arr, "q": gen.point(src, kind, arr, height=8), "a": x}


@checks("chiral-domain/section-3/one-camera-approach", source("text before Definition 1"), "text claim",
        generate=gen_one_camera_approach)
def check_text_one_camera_approach(inst) -> Outcome:
    """For one camera, every point of L_inf ∪ L_A is the limit of q_t = a/t + q (after choosing the sign of q), points
    of positive depth.

    §3 text before Def. 1: for one camera, a point q of L_inf with n_A^T q >= 0, or of L_A \\ L_inf with
    q_4 > 0, is the limit of q_t = a/t + q (a finite with positive depth), which has positive depth for all
    t > 0 (checked for t = 1, 10^3, 10^9 and through the affine-in-1/t argument)."""
    arr, q, a = inst["arrangement"], inst["q"], inst["a"]
    A = arr[0]
    n = A.principal_ray
    if q[3] == 0 and n.dot(q) < 0:
        q = -q
    if q[3] != 0 and q[3] < 0:
        q = -q
    ok = all(in_front(a / t + q, arr) for t in (1, 1000, 10 ** 9))
    # n.q_t = n.a / t + n.q with n.a > 0, n.q >= 0; (q_t)_4 = 1/t + q_4 with q_4 >= 0
    ok = ok and n.dot(a) > 0 and n.dot(q) >= 0 and q[3] >= 0
    return Outcome(ok, "", {"q": q, "a": a})


# --- Theorem 2 and its corollary ----------------------------------------------------------------------------------

@checks("chiral-domain/theorem-2", source("Theorem 2"), "theorem", generate=gen_emptiness, default_instances=40,
        directions={"if": 10, "only_if": 10})
def check_theorem_2(inst) -> Outcome:
    """D_A is nonempty iff the row space of N = [n_1 ... n_m n_inf] meets the positive orthant.

    D_A != {} iff the row space of N meets R^{m+1}_{++}: the left side independently by Fourier–Motzkin on
    {x in R^3 : n_i^T (x, 1) > 0}, the right side by the exact simplex (a certified q with N^T q > 0 or a Gordan
    vector y >= 0, N y = 0); both directions compared (empty and nonempty domains drawn about equally often)."""
    arr = inst["arrangement"]
    e = dom.nonempty(arr)
    certified = dom.check_emptiness_answer(arr, e)
    lhs = dom.theorem_2_independent(arr)
    return iff(lhs, e.nonempty, f"FM {lhs} vs row-space LP {e.nonempty} (certified {certified})",
               {"nonempty": e.nonempty, "witness": e.witness, "certificate": e.certificate}, extra=certified)


def _independent_rays(inst) -> bool:
    """The corollary's hypothesis: n_inf, n_1, ..., n_m linearly independent (rank of N is m + 1)."""
    arr = inst["arrangement"]
    return arr.N.rank() == arr.m + 1


def gen_corollary(src) -> dict:
    m = src.integer(1, 3)
    kinds = [k for k in gen.ARRANGEMENT_KINDS if not (k == "center-on-principal-plane" and m < 2)]
    return {"arrangement": gen.arrangement(src, m=m, kind=src.choice(kinds), height=6)}


@checks("chiral-domain/theorem-2/corollary", source("Theorem 2, second sentence"), "corollary", generate=gen_corollary,
        hypothesis=_independent_rays)
def check_theorem_2_corollary(inst) -> Outcome:
    """For m <= 3 cameras whose rays n_1, ..., n_m and n_inf are linearly independent, D_A is nonempty.

    m <= 3 and n_inf, n_1, ..., n_m linearly independent (the hypothesis, by rank) => D_A != {} (the
    solver's point re-checked)."""
    arr = inst["arrangement"]
    e = dom.nonempty(arr)
    ok = e.nonempty and dom.check_emptiness_answer(arr, e)
    return Outcome(ok, "" if ok else "independent rays but D_A empty", {"witness": e.witness})


# --- Example 1 and Fig. 5 -----------------------------------------------------------------------------------------

@checks("chiral-domain/example-1", source("Example 1"), "example", examples={"printed rays": {}})
def check_example_1(inst) -> Outcome:
    """The four printed principal rays give a full-rank N whose row space misses R^5_{++}: D_A is empty.

    Example 1: cameras built with the printed rays; N (built) equals the printed N, has full rank 4, and D_A is
    empty with a Gordan certificate y >= 0, N y = 0 (the row space misses R^5_{++})."""
    arr = example_1()
    printed_N = Matrix([[-1, 1, 0, 0, 0], [0, -1, 1, 0, 0], [0, 0, -1, 1, 0], [0, 0, 0, -1, 1]])
    built = arr.N
    e = dom.nonempty(arr)
    ok = (list(arr.rays) == [Vector(n) for n in EXAMPLE_1_RAYS] and built == printed_N and built.rank() == 4
          and not e.nonempty and dom.check_emptiness_answer(arr, e) and not dom.theorem_2_independent(arr))
    return Outcome(ok, "", {"cameras": arr, "N": built, "gordan_certificate": e.certificate,
                            "constructed": "cameras G = [e_a/D; e_b; n_{1:3}], t = -G c with centres "
                                           f"{EXAMPLE_1_CENTERS}"})


def gen_infinity(src) -> dict:
    if src.boolean():
        return {"q": gen.point(src, "infinity", None, height=8)}
    # on L_inf ∩ L_B1 ∩ L_B2 (= L_inf ∩ {q_3 = 0}), the case the text singles out
    return {"q": Vector([src.integer(-8, 8), src.integer(1, 8), 0, 0])}


@checks("chiral-domain/figure-5/A", source("Fig. 5a-b"), "figure", generate=gen_infinity)
def check_fig5_A(inst) -> Outcome:
    """For n_1 = (0,0,1,0), n_2 = (0,0,1,-1) every point at infinity is in D_A.

    Fig. 5a/5b: with n_1 = (0,0,1,0), n_2 = (0,0,1,-1) every point at infinity is in D_A; the principal
    planes are parallel and distinct and meet L_inf in a line (rank [n_1 n_2 n_inf] = 2)."""
    arr, q = fig5_A(), inst["q"]
    m = dom.decide_definition_1(q, arr)
    ok = m.inside and dom.check_membership_witness(q, arr, m.witness)
    ok = ok and Matrix.from_rows(arr.rays + [N_INF]).rank() == 2 and arr.rays[0] != arr.rays[1]
    return Outcome(ok, "" if ok else "a point at infinity outside D_A", {"q": q, "witness": m.witness})


@checks("chiral-domain/figure-5/B", source("Fig. 5c-d"), "figure", generate=gen_infinity,
        directions={"if": 7, "only_if": 7})
def check_fig5_B(inst) -> Outcome:
    """For n_B1 = (0,0,1,0), n_B2 = (0,0,-1,1) the only points at infinity in D_B are those of L_inf ∩ L_B1 ∩ L_B2.

    Fig. 5c/5d: with n_B1 = (0,0,1,0), n_B2 = (0,0,-1,1) a point at infinity is in D_B iff it lies on
    L_inf ∩ L_B1 ∩ L_B2 (both directions, certificates checked)."""
    arr, q = fig5_B(), inst["q"]
    m = dom.decide_definition_1(q, arr)
    on = all(n.dot(q) == 0 for n in arr.rays)
    return iff(m.inside, on, f"q on the triple intersection: {on}, in D_B: {m.inside}", {"q": q},
               extra=certified_membership(q, arr, m))


def gen_not_intersection(src) -> dict:
    return {"q": Vector([src.integer(-8, 8), src.integer(-8, 8), src.choice((-3, -1, 1, 2)), 0])}


@checks("chiral-domain/section-3/not-intersection", source("text after Fig. 5"), "text claim",
        generate=gen_not_intersection)
def check_not_intersection(inst) -> Outcome:
    """D_{B1,B2} is not the intersection of the one-camera domains: L_inf lies in D_{B1} and D_{B2} but only partly in
    D_B; relaxing depth > 0 to (n_inf^T q)(n_i^T q) >= 0 admits all of L_inf.

    §3 text: D_{B1,B2} is not the intersection D_{B1} ∩ D_{B2} (Fig. 5c): a point of L_inf off L_B1 (every
    draw) lies in both one-camera domains but not in D_B (certified); and relaxing depth > 0 to
    (n_inf^T q)(n_i^T q) >= 0 admits every point of L_inf."""
    arr, q = fig5_B(), inst["q"]
    singles = [dom.decide_definition_1(q, Arrangement([A])).inside for A in arr]
    both = dom.decide_definition_1(q, arr)
    relaxed = all(q[3] * n.dot(q) >= 0 for n in arr.rays)
    ok = (all(singles) and relaxed and q[3] == 0 and q[2] != 0 and not both.inside
          and dom.check_membership_certificate(q, arr, both.certificate))
    return Outcome(ok, "", {"q": q, "in_single_domains": singles, "in_D_B": both.inside})
