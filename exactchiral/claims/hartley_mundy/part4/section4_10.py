"""Seed 002 (Hartley & Mundy) §4:10: plane separation (Proposition 4.23), cheiral sequences (§4:10.1, (4.5),
Theorem 4.24 with and without eta_i != 0), Rothwell's construction and Fig. 4.11 (§4:10.2), and §4:10.3: the 15
configurations of five points in R^3, the count in every dimension, its Radon form, and the four-step algorithm."""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import cheiral_sequences as cs
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.hartley_scenes import true_scene
from ....cones import feasible
from ....errors import PointError
from ....floating import hartley as fl
from ....numbers import Matrix, Vector, projectively_equal, sign
from ....tensors import fundamental_matrix
from ....tensors.estimation import EstimationError, estimate_fundamental
from ..._shapes import checks_under, direction, iff
from ...base import FloatOutcome, Outcome, checks
from ._common import per_instance
from ._common import _src, _certified, gen_composition, S410, S4101, S4102, S4103


def gen_prop_4_23(src) -> dict:
    inst = gen_composition(src)
    n = inst["n"]
    inst["points"] = inst["points"] + [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1])]
    inst["v"] = gen.integer_vector(src, n + 1, 6)
    return inst


def quasi_affine_off_plane(inst) -> bool:
    """The hypotheses of Prop. 4.23: H is q.a. w.r.t. the two points x0, x1 and the plane v passes through neither."""
    H, pts, v = inst["H"], inst["points"][:2], inst["v"]
    return len(pts) == 2 and hm.is_quasi_affine(H, pts) and all(v.dot(hm.hat(p)) != 0 for p in pts)


@checks_under("hartley-mundy/proposition-4.23", _src(S410, "Proposition 4.23"), "proposition", generate=gen_prop_4_23,
              hypothesis=quasi_affine_off_plane, default_instances=30, directions={"if": 7, "only_if": 7})
def check_proposition_4_23(inst) -> Outcome:
    """Quasi-affine maps preserve the separation of two points by a plane.

    Prop. 4.23 (both directions): for H q.a. w.r.t. {x0, x1} and a plane v through neither point, x0 and x1 are
    on the same side of v iff x0', x1' are on the same side of v' = H^{-T} v; the proof's identity
    v'^T x^'_i = v^T x^_i / w_i (with H x^_i = w_i x^'_i)."""
    H, pts, v = inst["H"], inst["points"][:2], inst["v"]
    vp = H.inverse().T @ v
    img = [hm.hat(H @ p) for p in pts]
    ws = hm.w_values(H, pts)
    if not all(vp.dot(q) == v.dot(hm.hat(p)) / w for p, q, w in zip(pts, img, ws)):
        return Outcome(False, "v'^T x^'_i != v^T x^_i / w_i")
    return iff(hm.same_side(v, *pts), hm.same_side(vp, *img), "x0, x1 on one side of v vs x0', x1' of v'")


def gen_sequence(src, zero_eta: bool | None = None) -> dict:
    """N >= n+2 points of R^n (n = 2, 3, 4), the first n+2 in general position, some later points exactly on
    pi_inf(g) (eta = 0) or within 2^-k of it; a random H (q.a. or not) with all images finite.  ``zero_eta``:
    False draws no later point on pi_inf(g) (every eta_i != 0), True at least one (the first later point)."""
    n = src.choice((2, 2, 3, 3, 4))
    while True:
        pts = [Vector(list(gen.integer_vector(src, n, 6, nonzero=False)) + [1]) for _ in range(n + 2)]
        try:
            G = hm.projective_basis_map(pts, cs.canonical_basis(n))
            break
        except PointError:
            continue
    extra = src.integer(1 if zero_eta else 0, 4)
    for j in range(extra):
        if zero_eta is None:
            kind = src.choice(("random", "random", "on-plane", "near-plane"))
        elif zero_eta and j == 0:
            kind = "on-plane"
        else:
            kind = src.choice(("random", "random", "near-plane"))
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


def float_sequence(inst):
    pts = inst["points"]
    s = cs.cheiral_sequence(pts)
    et, got = fl.cheiral_sequence([p.to_numpy() for p in pts])
    return FloatOutcome(got == s.signs, f"float {got}, exact {s.signs}; min |eta| = {min(abs(et)):.3g}")


def _sequences(inst) -> tuple:
    pts, H = inst["points"], inst["H"]
    return cs.cheiral_sequence(pts), cs.cheiral_sequence([hm.hat(H @ p) for p in pts])


def eta_nonzero(inst) -> bool:
    """The hypothesis of Thm 4.24: every eta_i != 0 (no point is sent to infinity by g)."""
    return all(e != 0 for e in cs.cheiral_sequence(inst["points"]).eta)


@checks_under("hartley-mundy/theorem-4.24", _src(S4101, "Theorem 4.24"), "theorem",
              generate=lambda src: gen_sequence(src, zero_eta=False), hypothesis=eta_nonzero,
              float_check=float_sequence, default_instances=40, directions={"if": 10, "only_if": 10})
def check_theorem_4_24(inst) -> Outcome:
    """With all eta_i != 0, h is quasi-affine iff eta_i ≐ eps eta'_i for one eps = ±1.

    Thm 4.24 (both directions): with all eta_i != 0, h is q.a. (Def. 4.4 and Thm 4.5 agree) iff the cheiral
    sequences of {x_i} and {h(x_i)} agree up to one global sign; the proof's identity eta_i = eta'_i w_i with
    G = G' H.  Also (4.5): the value is invariant under q.a. maps."""
    pts, H = inst["points"], inst["H"]
    s, s2 = _sequences(inst)
    qa = hm.is_quasi_affine(H, pts)
    if qa != hm.quasi_affine_by_hull(H, pts).quasi_affine:
        return Outcome(False, "Def. 4.4 and Thm 4.5 disagree", direction=direction(qa))
    same = s.signs == s2.signs
    if qa != same:
        return Outcome(False, f"q.a. {qa} but sequences {s.signs} / {s2.signs}", direction=direction(qa))
    # the proof: G = G' H (scale fixed on the first point), eta_i = eta'_i w_i
    Gp = s2.G
    k = (Gp @ H).entries()
    lam = next(a / b for a, b in zip(s.G.entries(), k) if b != 0)
    ws = hm.w_values(H, pts)
    ok = s.G == (Gp @ H) * lam and all(e == e2 * lam * w for e, e2, w in zip(s.eta, s2.eta, ws))
    ok = ok and (not qa or s.value == s2.value)
    return Outcome(ok, "" if ok else "the proof's identity eta_i = eta'_i w_i (or the invariance of (4.5)) fails",
                   {"sequence": s.signs, "quasi_affine": qa}, direction=direction(qa))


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


def some_eta_zero(inst) -> bool:
    """The setting of the text after Thm 4.24: the report's example E5, or some eta_i = 0."""
    return bool(inst.get("e5")) or not eta_nonzero(inst)


@checks_under("hartley-mundy/theorem-4.24/eta-zero", _src(S4101, "text after Theorem 4.24"), "text claim",
              generate=lambda src: gen_sequence(src, zero_eta=True), hypothesis=some_eta_zero,
              examples={"E5": {"e5": True}}, default_instances=40)
def check_eta_zero(inst) -> Outcome:
    """Theorem 4.24 is not true without the assumption eta_i != 0.

    Without eta_i != 0: on the example E5 the converse fails (same sequence, not q.a.); on generated instances
    with some eta_i = 0 the forward direction survives (q.a. => same sequence up to sign, zeros included, since
    eta_i = eta'_i w_i) and the zeros are common to both sequences."""
    if inst.get("e5"):
        return e5_evidence()
    pts, H = inst["points"], inst["H"]
    s, s2 = _sequences(inst)
    zeros = [e == 0 for e in s.eta] == [e == 0 for e in s2.eta]
    qa = hm.is_quasi_affine(H, pts)
    ok = zeros and (not qa or s.signs == s2.signs)
    return Outcome(ok, "" if ok else "the zeros differ, or a q.a. map changes the sequence",
                   {"quasi_affine": qa, "same": s.signs == s2.signs})


@checks("hartley-mundy/section-4.10.1/cheiral-sequence", _src(S4101, "definition, (4.5)"), "definition",
        generate=gen_sequence, default_instances=25)
def check_cheiral_sequence_definition(inst) -> Outcome:
    """With G mapping the first n+2 points to the basis, G x^_i = eta_i e^_i; the cheiral sequence is (sign eta_i),
    coded by (4.5) = |sum sign(eta_i) 3^{i-1}|.

    §4:10.1: G maps x_1..x_{n+2} to the basis; eta_i is the last coordinate of G x^_i (G x^_i = eta_i e^_i, with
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


@checks("hartley-mundy/section-4.10.2/construction", _src(S4102, "Rothwell's construction"), "text claim",
        generate=gen_four_points, default_instances=30)
def check_construction_2d(inst) -> Outcome:
    """pi = <p_1234, p_1324> is pi_inf = h^{-1}(L_inf) (L_inf for the canonical basis), and the sides of pi give the
    cheiral sequence.

    §4:10.2: pi = <p_1234, p_1324> is pi_inf = g^{-1}(L_inf) (proportional to the last row of G), it is L_inf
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


@checks("hartley-mundy/section-4.10.2/seven-configurations", _src(S4102, "Fig. 4.11"), "figure", examples={"n = 2": {}})
def check_seven(inst) -> Outcome:
    """Four labelled points in the plane have 7 quasi-affine classes, all distinguished by the cheiral sequence; one of
    the 8 sequences never occurs.

    §4:10.2 / Fig. 4.11: 4 labelled points in the plane (no three collinear) fall into 7 quasi-affine classes
    (3 convex quadrilaterals by their diagonals, 4 with one point inside), distinguished by the cheiral sequence;
    of the 8 sequences up to sign one never occurs ((+,-,-,+), '0110', for the report's basis): a witness point
    set for each of the 7, a Gordan certificate for the 8th; the classes decided geometrically (hull LPs)."""
    return _count_check(2, 7, 1)


@checks("hartley-mundy/section-4.10.3/fifteen-configurations", _src(S4103, "5 points in R^3"), "text claim",
        examples={"n = 3": {}})
def check_fifteen(inst) -> Outcome:
    """Five points in R^3 (no four coplanar) have 15 = 5 + 10 quasi-affine classes, distinguished by the cheiral
    sequence; one of the 16 sequences cannot occur.

    §4:10.3: 5 points in R^3, no four coplanar: 15 = 5 + 10 classes (one point interior to the tetrahedron of the
    others, or a bipyramid with 6 faces, 9 edges and vertex degrees (4,4,4,3,3), chosen by its two apexes), all
    distinguished by the cheiral sequence, and one of the 16 sequences never occurs ((+,-,-,-,+) for the basis
    0, e1, e2, e3, (1,1,1))."""
    return _count_check(3, 15, 1)


@checks("hartley-mundy/section-4.10.3/higher-dimensions",
        _src(S4103, "'Does this observation hold in higher "
                                                                    "dimensions?'"),
        "text claim", examples={f"n = {n}": {"n": n} for n in (2, 3, 4, 5)})
def check_higher(inst) -> Outcome:
    """For n+2 points in R^n exactly one cheiral sequence (up to sign) never occurs: 2^{n+1} - 1 classes.

    §4:10.3's question 'Does this observation hold in higher dimensions?': yes.  For n+2 points of R^n exactly
    2^{n+1} - 1 sequences occur up to sign and exactly one never does (±sign(mu), mu the dependency of the basis),
    decided by exact LP for each sign vector (witness point sets / Gordan certificates); instance n = 2..5; the
    general proof is in the docstring of exactchiral.chirality.cheiral_sequences."""
    return _count_check(inst["n"], None, None)


@checks("hartley-mundy/section-4.10.3/radon-form", _src(S4103, "the count, general n (our proof)"), "text claim",
        generate=gen_sequence, default_instances=30)
def check_radon(inst) -> Outcome:
    """For n+2 points sign(eta_i) = eps sign(lambda_i) sign(mu_i) (lambda the Radon dependence of the points, mu the
    basis's), so the sequence ±sign(mu) never occurs.

    The general-n argument on instances: for n+2 points, sign(eta_i) = eps sign(lambda_i) sign(mu_i) with
    lambda the affine (Radon) dependence of the points (sum lambda_i = 0) and mu the basis's; so sign(eta) is never
    ±sign(mu)."""
    pts = inst["points"][:inst["n"] + 2]
    s = cs.cheiral_sequence(pts)
    lam = cs.radon_dependence(pts)
    mu = cs.basis_dependence(cs.canonical_basis(inst["n"]))
    prod = cs.normalise_sign([sign(l) * sign(m) for l, m in zip(lam, mu)])
    ok = prod == s.signs and sum(lam) == 0 and s.signs != cs.normalise_sign([sign(m) for m in mu])
    return Outcome(ok, "", {"lambda": lam})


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


def sequences_from_views(inst, pairs) -> list:
    """For each 6-point set of the instance: the cheiral sequences of the set by the four steps from each view pair
    of ``pairs`` (and, for the pair None, of the true points), or None for a degenerate set (its points not in
    general position, a point at an epipole, or F not determined by the matches: outside the algorithm's
    hypotheses)."""
    sc = inst["scene"]
    cams, pts = sc["cameras"], sc["points"]
    out = []
    for idx in inst["sets"]:
        try:
            out.append(tuple(cs.cheiral_sequence([pts[i] for i in idx]).signs if p is None else
                             _sequence_from_views(cams[p[0]], cams[p[1]], pts, idx, estimate=True) for p in pairs))
        except (PointError, EstimationError):
            out.append(None)
    return out


def sequences_agree(inst, results, names) -> Outcome:
    """ok iff the two sequences of every non-degenerate set agree (``results`` from :func:`sequences_from_views`)."""
    for idx, r in zip(inst["sets"], results):
        if r is not None and r[0] != r[1]:
            return Outcome(False, f"set {idx}: {names[0]} give {r[0]}, {names[1]} give {r[1]}")
    done = sum(1 for r in results if r is not None)
    return Outcome(True, "", {"sets": done, "degenerate_sets": len(results) - done})


@per_instance
def _truth_and_views_12(inst) -> list:
    return sequences_from_views(inst, (None, (0, 1)))


def some_set_nondegenerate(inst) -> bool:
    """At least one of the instance's 6-point sets is in the algorithm's setting (see :func:`sequences_from_views`)."""
    return any(r is not None for r in _truth_and_views_12(inst))


@checks_under("hartley-mundy/section-4.10.3/algorithm", _src(S4103, "four steps"), "algorithm", generate=gen_experiment,
              hypothesis=some_set_nondegenerate, default_instances=6)
def check_algorithm(inst) -> Outcome:
    """Projective reconstruction with P = [I | 0], swap to a quasi-affine reconstruction, map to the basis, eta: the
    cheiral sequence of a point set from two views.

    §4:10.3's four steps (projective reconstruction with P = [I | 0] from F estimated linearly from the image
    matches, quasi-affine reconstruction by the swap, map to the basis, eta) give the cheiral sequence of the true
    points (Thm 4.24: the reconstruction is q.a. equivalent to the truth), on every non-degenerate set."""
    return sequences_agree(inst, _truth_and_views_12(inst), ("the true points", "views 1-2"))
