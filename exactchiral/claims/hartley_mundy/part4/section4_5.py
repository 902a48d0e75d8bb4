"""Seed 002 (Hartley & Mundy) §4:5: the epipolar constraint is not sufficient, Proposition 4.14, Condition 4.15,
Theorem 4.16 (feasible iff the w_i w'_i have one sign) with its constructive proof and Figs 4.4-4.7, and Theorem
4.16 as seed 000 Theorem 9."""

from __future__ import annotations

from .... import generate as gen
from ....chirality import certify
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.hartley_scenes import projective_frame, true_scene
from ....cones import feasible
from ....geometry import Arrangement, Camera
from ....numbers import Vector, projectively_equal, sign
from ....tensors import fundamental_matrix
from ..._shapes import checks_under, direction
from ...base import Outcome, checks
from ._common import (S45, E2_P2, E3_P2, _certified, _example, _src, _strong_frames, feasible_configuration,
                      finite_cameras, float_sign_condition, gen_two_view, sign_condition, strong_answer)


@checks_under("hartley-mundy/proposition-4.14", _src(S45, "Proposition 4.14"), "proposition", generate=gen_two_view,
              hypothesis=feasible_configuration, default_instances=15)
def check_proposition_4_14(inst) -> Outcome:
    """In a realization of a feasible epipolar configuration w_i w'_i has the same sign for all i.

    Prop. 4.14: a realization of a feasible configuration has w_i w'_i of one sign (in every frame: the
    given weak realization, the normal form, and the strong realizations found)."""
    _, frames = _strong_frames(inst)
    cands = [(inst["P"], inst["P2"], inst["xs"])]
    for _, _, H in frames:
        cams, ys = rz.transform(H, [inst["P"], inst["P2"]], inst["xs"])
        cands.append((cams[0], cams[1], ys))
    ok = all(rz.sign_condition(*c) for c in cands)
    return Outcome(ok, "" if ok else "a realization of a feasible configuration has w w' of both signs",
                   {"frames": len(cands)})


@checks("hartley-mundy/theorem-4.16", _src(S45, "Condition 4.15, Theorem 4.16"), "theorem", generate=gen_two_view,
        float_check=float_sign_condition, default_instances=30, directions={"if": 7, "only_if": 7},
        examples={"E2 (stereo)": _example(E2_P2), "E3 (facing)": _example(E3_P2)})
def check_theorem_4_16(inst) -> Outcome:
    """Under Condition 4.15 (automatic for finitely many finite image points) an epipolar configuration is feasible iff
    w_i w'_i has the same sign for all i, in any realization.

    Thm 4.16 (both directions): the configuration is feasible iff w_i w'_i has one sign.  Feasible: the solver's
    H (for each feasible delta) gives a realization verified strong by chi and by the independent checker.
    Infeasible: either two products of opposite signs (Prop. 4.14), or (never, by the theorem) Motzkin
    certificates for (4.4) with both delta, checked against the printed system rebuilt from the instance."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    cond = rz.sign_condition(P, P2, xs)
    ans = strong_answer(inst)
    d0 = direction(ans.feasible)
    for d, H in ans.H.items():
        cams, ys = rz.transform(H, [P, P2], xs)
        if rz.strong_violations(*cams, ys) or sign(H.det()) != d or not certify.check_yes([P, P2], xs, H):
            return Outcome(False, f"the delta = {d} answer is not a strong realization", direction=d0)
    if not ans.feasible:
        if cond:
            for d in (1, -1):
                q = rz.cheiral_inequalities(P, P2, xs, d)
                res = feasible(strict=q["strict"], n=4)
                if res.feasible or not _certified(q, res):
                    return Outcome(False, "sign condition holds but the solver found no strong realization",
                                   direction=d0)
            return Outcome(False, "sign condition holds, (4.4) certified infeasible: Theorem 4.16 fails",
                           {"P": P, "P2": P2, "xs": xs}, direction=d0)
        prods = rz.depth_products(P, P2, xs)
        i = next(k for k in range(len(prods)) if (prods[k] > 0) != (prods[0] > 0))
        return Outcome(True, "", {"opposite_products": (0, i), "values": (prods[0], prods[i])}, direction=d0)
    return Outcome(cond, "" if cond else "a strong realization exists but the sign condition fails",
                   {"orientations": sorted(ans.H)}, direction=d0)


def gen_constructive(src) -> dict:
    """Two-view instances, some with the second centre on the first principal plane (Fig. 4.7), some with both
    centres... chosen via the arrangement kinds."""
    return gen_two_view(src, extra_choices=((), (), ((-1, -1),)))


@checks_under("hartley-mundy/theorem-4.16/constructive-proof", _src(S45, "proof of Theorem 4.16, Figs 4.4-4.7"),
              "text claim", generate=gen_constructive, hypothesis=sign_condition, default_instances=30,
              examples={"E2": _example(E2_P2), "E3": _example(E3_P2)})
def check_constructive_proof(inst) -> Outcome:
    """The two-step construction (pi_inf through the line of the principal planes; then a plane separating the centres
    but not X, or diag(-1,-1,-1,1)) turns any weak realization satisfying the sign condition into a strong one.

    The proof of Thm 4.16 (§4:5, Figs 4.4-4.7) carried out exactly: step 1 puts X on one side of each camera,
    step 2 (case by the position of the second centre) ends with a strong realization (verified by chi and the
    independent checker); the construction's intermediate plane of step 2 separates the centres and not X."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    c = rz.constructive_strong_realization(P, P2, xs)
    cams, ys = rz.transform(c.H, [P, P2], xs)
    ok = not rz.strong_violations(*cams, ys) and certify.check_yes([P, P2], xs, c.H)
    # our observation: when step 1's plane contains the line of the principal planes (not displaced), the
    # second centre is on X's side of the first camera, so the Fig. 4.5 case never arises (see the report)
    if not c.displaced and c.case == "fig-4.5":
        return Outcome(False, "Fig. 4.5 case after an undisplaced step 1", {"case": c.case})
    return Outcome(ok, "" if ok else "the construction does not end with a strong realization",
                   {"case": c.case, "displaced": c.displaced, "after_step_1": c.after_step_1})


def gen_step_two(src) -> dict:
    """A finite camera A (normalised) with points X in front of it, and a camera B whose centre is behind A
    (Fig. 4.5), in front of A (Fig. 4.6) or on A's principal plane (Fig. 4.7), with every point of X behind B."""
    from ....chirality.scenes import point_in_front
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


@checks("hartley-mundy/theorem-4.16/figures-4.5-4.7", _src(S45, "Figs 4.5, 4.6, 4.7 (captions)"), "figure",
        generate=gen_step_two, default_instances=30)
def check_step_two(inst) -> Outcome:
    """If X is in front of the first camera and behind the second, a plane just behind / just in front of / oblique
    through the first principal plane (second centre behind / in front of / on it) separates the centres but not X.

    The captions of Figs 4.5-4.7: with X in front of the first camera and behind the second, a plane just behind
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


def gen_counterexample(src) -> dict:
    for _ in range(50):
        sc = true_scene(src, m=2, n=src.integer(7, 9), extra=(src.choice(((1, -1), (-1, 1))),))
        if any(p not in ((1, 1),) for p in sc["patterns"]):
            return {"P": sc["cameras"][0], "P2": sc["cameras"][1], "X": sc["points"]}
    raise gen.GenerationFailed("no point behind exactly one camera")


@checks("hartley-mundy/section-4.5/epipolar-constraint-not-sufficient", _src(S45, "opening of §4:5"), "text claim",
        generate=gen_counterexample, examples={"E1": e1_instance}, default_instances=8)
def check_counterexample(inst) -> Outcome:
    """The epipolar constraint u'^T F u = 0 (rank F = 2) is not sufficient for a set of correspondences to be realizable
    by a real scene.

    §4:5 'that condition is not sufficient': an epipolar configuration (rank F = 2, every u'^T F u = 0 exactly)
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


@checks("hartley-mundy/condition-4.15", _src(S45, "Condition 4.15 and the text after it"), "condition",
        generate=gen_condition_4_15, default_instances=20)
def check_condition_4_15(inst) -> Outcome:
    """For finite point sets both conditions of 4.15 hold trivially (finitely many finite image points are bounded; a
    finite set has no limit point, and no x_i is a camera centre since a centre cannot be imaged); the first is
    independent of the weak realization (image coordinates are unchanged under a homography: (P H^-1)(H x) = P x), and
    so is the second (c_{P H^-1} = H c_P det H^-1, and H x_i ≈ H c_P iff x_i ≈ c_P).

    Condition 4.15 and the text after it, for the finite X of an instance.  (1) 'image coordinates are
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


@checks_under("hartley-mundy/theorem-4.16/agrees-with-chiral-domain-theorem-9",
              _src(S45, "Theorem 4.16 = seed 000 Theorem 9"), "theorem", generate=gen_two_view,
              hypothesis=finite_cameras, default_instances=20, directions={"if": 5, "only_if": 5})
def check_link_theorem_9(inst) -> Outcome:
    """Hartley's Theorem 4.16 and seed 000's Theorem 9 give the same verdicts on the same instances.

    Hartley's Thm 4.16 and seed 000's Thm 9 give the same verdict on the same instance (finite cameras): the
    sign of w_i w'_i is constant iff (n_1^T q_k)(n_2^T q_k) is (n_i^T q = det(G_i) w_i), and both agree with the
    solver; on feasible and on infeasible configurations (the direction is the solver's verdict)."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    h = rz.sign_condition(P, P2, xs)
    prods = {(P.principal_ray.dot(q) * P2.principal_ray.dot(q) > 0) for q in xs}
    t9 = len(prods) == 1
    solver = strong_answer(inst).feasible
    ok = h == t9 == solver
    return Outcome(ok, "" if ok else f"Thm 4.16 {h}, Thm 9 {t9}, solver {solver}", {"verdict": h},
                   direction=direction(solver))
