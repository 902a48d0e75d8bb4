"""Seed 002 (Hartley & Mundy) §4:4: the signed centre (Definition 4.8, (4.1)), epipolar configurations and
weak / strong realizations (E22), §4:4.1 the effect of a homography ((4.2), (4.3), Propositions 4.9, 4.10, and (4.2)
as seed 000 Lemma 4), §4:4.2 strong realizations related by quasi-affine maps (Theorems 4.11, 4.13, Corollary
4.12), and the strong realization as seed 000's finite chiral reconstruction."""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.domain import decide_definition_1
from ....chirality.hartley_scenes import projective_frame, true_scene, weak_realization
from ....geometry import Arrangement, Camera
from ....numbers import Vector, sign
from ....tensors import fundamental_matrix
from ..._shapes import checks_under, direction, iff
from ...base import Erratum, Outcome, checks
from ._common import (S44, S441, S442, FRAME_MODES, _feasible_truth, _map_between, _src, _strong_frames,
                      feasible_configuration, float_sign_condition, gen_camera_point, gen_signed_centre, gen_two_view,
                      general_position, strong_answer)


@checks("hartley-mundy/definition-4.8", _src(S44, "Definition 4.8"), "definition", generate=gen_signed_centre,
        proof="hartley_mundy_definition_4_8", expected="proved", default_instances=30)
def check_definition_4_8(inst) -> Outcome:
    """c_P with c_i = (-1)^i det P^(i) satisfies det(P / v^T) = v^T c_P for all v, P c_P = 0 and c_4 = det M.

    Definition 4.8: c_i = (-1)^i det P^(i); det(P / v^T) = v^T c_P for every v; P c_P = 0; c_4 = det M; it
    equals seed 000's Cramer centre; c_{-P} = -c_P."""
    P, v = inst["P"], inst["v"]
    c = hm.signed_centre(P)
    ok = hm.augmented_det(P, v) == v.dot(c) and (P.matrix @ c).is_zero() and c[3] == P.det_G
    ok = ok and c == P.cramer_center and hm.signed_centre(Camera(-P.matrix)) == -c
    ok = ok and all(hm.augmented_det(P, P.row(i)) == 0 for i in range(3))
    return Outcome(ok, "", {"c_P": c})


@checks("hartley-mundy/equation-4.1", _src(S44, "(4.1)"), "text claim", generate=gen_camera_point, default_instances=30)
def check_equation_4_1(inst) -> Outcome:
    """chi(x; P) ≐ (e_4^T x)(e_4^T c_P) / w.

    (4.1): chi(x; P) ≐ (e_4^T x)(e_4^T c_P) / w."""
    P, x = inst["P"], inst["x"]
    c = hm.signed_centre(P)
    pred = sign(x[3] * c[3] * hm.camera_w(P, x))
    return Outcome(pred == hm.chi_sign(x, P) == sign(hm.chi_value(x, P)), "")


@checks("hartley-mundy/equation-4.2", _src(S441, "(4.2)"), "text claim", generate=gen_signed_centre,
        proof="hartley_mundy_equation_4_2", expected="proved", default_instances=30)
def check_equation_4_2(inst) -> Outcome:
    """c_{P H^{-1}} = H c_P det H^{-1}.

    (4.2): c_{P H^{-1}} = H c_P det H^{-1}, exactly (not only up to scale)."""
    P, H = inst["P"], inst["H"]
    lhs = hm.signed_centre(Camera(P.matrix @ H.inverse()))
    rhs = (H @ hm.signed_centre(P)) / H.det()
    return Outcome(lhs == rhs, "", {"c": lhs})


@checks("hartley-mundy/equation-4.3", _src(S441, "(4.3)"), "text claim", generate=gen_signed_centre,
        proof="hartley_mundy_equation_4_3", expected="proved", default_instances=30)
def check_equation_4_3(inst) -> Outcome:
    """chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c) / w, delta = sign det H.

    (4.3): chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c_P) / w, delta = sign det H, w = (P x)_3 unchanged."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    P2 = Camera(P.matrix @ H.inverse())
    ok = hm.camera_w(P2, H @ x) == hm.camera_w(P, x)
    ok = ok and hm.chi_sign(H @ x, P2) == hm.predicted_cheirality(H, x, P)
    return Outcome(ok, "")


def gen_lemma_4_link(src) -> dict:
    """A signed-centre instance (gen_signed_centre) whose camera is finite, with, in a third of the draws, H
    replaced by a homography whose last row h is orthogonal to c_A (then A H^{-1} is not finite)."""
    inst = gen_signed_centre(src)
    while inst["P"].det_G == 0:
        inst = gen_signed_centre(src)
    if src.integer(0, 2) == 0:
        c = inst["P"].center
        h = [fmpq(src.integer(-5, 5)) for _ in range(3)]
        h.append(-(h[0] * c[0] + h[1] * c[1] + h[2] * c[2]))  # h^T c_A = 0
        if any(x != 0 for x in h):
            inst["H"] = gen.homography(src, height=4, last_row=Vector(h), det_sign=src.choice((1, -1)))
    return inst


def finite_camera(inst) -> bool:
    """Seed 000 Lemma 4 assumes a finite camera (det M != 0)."""
    return inst["P"].det_G != 0


@checks_under("hartley-mundy/equation-4.2/agrees-with-chiral-domain-lemma-4", _src(S441, "(4.2) = seed 000 Lemma 4"),
              "text claim", generate=gen_lemma_4_link, hypothesis=finite_camera, default_instances=30,
              directions={"if": 7, "only_if": 7})
def check_equation_4_2_link(inst) -> Outcome:
    """For finite cameras (4.2) is seed 000 Lemma 4 (2): A H^{-1} is finite iff h^T c_A != 0 and its normalised centre
    is H c_A / (h^T c_A).

    Link: (4.2) is seed 000 Lemma 4 (2) for finite cameras: with c_A the normalised centre and c_P = det(M) c_A,
    the normalised centre of A H^{-1} is H c_A / (h^T c_A), and A H^{-1} is finite iff h^T c_A != 0 (both
    directions: h^T c_A = 0 in about a third of the draws)."""
    P, H = inst["P"], inst["H"]
    h = H.row(3)
    cA = P.center
    P2 = Camera(P.matrix @ H.inverse())
    out = iff(P2.det_G != 0, h.dot(cA) != 0, "A H^-1 finite vs h^T c_A != 0", {"h_dot_cA": h.dot(cA)})
    if out.ok and P2.det_G != 0 and P2.center != (H @ cA) / h.dot(cA):
        return Outcome(False, f"centre {P2.center} != H c_A / h^T c_A", out.evidence, direction=out.direction)
    return out


def strong_typo_evidence() -> Outcome:
    """The witness is an honest weak realization of an epipolar configuration (rank F = 2, exact matches) with P'
    centred at infinity."""
    w = strong_typo_witness()
    weak, why = rz.is_weak_realization(w["F"], w["us"], w["vs"], w["P"], w["P2"], w["xs"])
    ok = weak and w["F"].rank() == 2 and hm.signed_centre(w["P2"])[3] == 0
    return Outcome(ok, "the witness is a weak realization with P' centred at infinity" if ok else why,
                   {"chi_P2": [hm.chi_sign(x, w["P2"]) for x in w["xs"]]})


def printed_strong(inst) -> Outcome:
    """A strong realization is a weak realization with 'chi(x_i; P) > 0 and chi(x_i; P) > 0 for all i. This condition
    implies that the points and the camera centres are at finite points.'

    As printed: on the instance's weak realization, "chi(x_i; P) > 0 and chi(x_i; P) > 0 for all i ... implies
    that the points and the camera centres are at finite points" (ok iff the printed condition fails there, or the
    points and both centres are finite)."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    printed = all(hm.chi_sign(x, P) > 0 for x in xs)
    finite = all(x[3] != 0 for x in xs) and hm.signed_centre(P)[3] != 0 and hm.signed_centre(P2)[3] != 0
    ok = not printed or finite
    return Outcome(ok, "the printed condition holds and " + ("everything is finite" if finite else
                                                             "a point or a centre is at infinity") if printed
                   else "the printed condition does not hold", {"printed_condition": printed, "finite": finite,
                                                                 "c_P2": hm.signed_centre(P2)})


def strong_typo_witness() -> dict:
    """P = [I | 0], P' with det M' = 0 (centre at infinity) and three points in front of P."""
    P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [1, 1, 0, 0]])
    xs = [Vector([1, 2, 3, 1]), Vector([2, 1, 2, 1]), Vector([2, -1, 4, 1])]
    F = fundamental_matrix(P, P2)
    return {"P": P, "P2": P2, "xs": xs, "F": F, "us": [P.matrix @ x for x in xs], "vs": [P2.matrix @ x for x in xs]}


@checks("hartley-mundy/section-4.4/realizations", _src(S44, "epipolar configuration, weak/strong realization"),
        "definition", generate=gen_two_view, float_check=float_sign_condition, default_instances=25,
        directions={"if": 6, "only_if": 6},
        erratum=Erratum(corrected="chi(x_i; P) > 0 and chi(x_i; P') > 0 for all i (then the points and both centres "
                                  "are finite).",
                        errata_id="E22 seed 002 §4:4: strong realization printed with chi(x_i; P) twice", kind="typo",
                        printed_check=printed_strong, witness=strong_typo_witness, evidence=strong_typo_evidence))
def check_realizations(inst) -> Outcome:
    """(F, {u}, {u'}) with rank F = 2 and u'^T F u = 0 is an epipolar configuration; a weak realization (P, P', {x})
    realises F and the matches; a strong one has chi(x_i; P) > 0 and chi(x_i; P') > 0, which forces the points and the
    centres to be finite.

    §4:4 definitions: (F, {u}, {u'}) is an epipolar configuration (rank F = 2, u'^T F u = 0); the frame-changed
    cameras and points are a weak realization; the truth is a strong realization iff every point is in front of
    both cameras (both directions: scenes with and without points behind a camera); and chi(x; P) > 0,
    chi(x; P') > 0 force finite points and finite centres."""
    F, us, vs = inst["F"], inst["us"], inst["vs"]
    ec = rz.check_epipolar_configuration(F, us, vs)
    ok, why = rz.is_weak_realization(F, us, vs, inst["P"], inst["P2"], inst["xs"])
    if not ec.ok or not ok:
        return Outcome(False, f"epipolar {ec.ok}, weak {ok}: {why}")
    cams, pts = inst["scene"]["cameras"], inst["scene"]["points"]
    strong, _ = rz.is_strong_realization(F, us, vs, cams[0], cams[1], pts)
    front = _feasible_truth(inst)
    if strong != front:
        return Outcome(False, "strong realization test disagrees with the depth signs of the truth",
                       direction=direction(front))
    s2, _ = rz.is_strong_realization(F, us, vs, inst["P"], inst["P2"], inst["xs"])
    if s2:
        fin = all(x[3] != 0 for x in inst["xs"]) and inst["P"].det_G != 0 and inst["P2"].det_G != 0
        if not fin:
            return Outcome(False, "a strong realization with an infinite point or centre", direction=direction(front))
    return Outcome(True, "", {"truth_strong": strong, "frame_strong": s2}, direction=direction(front))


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


@checks("hartley-mundy/proposition-4.9", _src(S441, "Proposition 4.9"), "proposition",
        generate=lambda src: gen_affine_or_projective(src, True), default_instances=30)
def check_proposition_4_9(inst) -> Outcome:
    """An affine H with det H > 0 preserves the cheirality of every point; with det H < 0 it reverses it.

    Prop. 4.9: an affine H with det H > 0 preserves the cheirality of every point, with det H < 0 reverses it
    (chi(x; P) ≐ chi(H x; P H^{-1}) det H)."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    a = hm.chi_sign(x, P)
    b = hm.chi_sign(H @ x, Camera(P.matrix @ H.inverse()))
    return Outcome(a == b * sign(H.det()), "", {"det_H": H.det()})


def off_pi_inf(inst) -> bool:
    """The hypothesis of Prop. 4.10: neither x nor the camera centre lies on pi_inf = h_4^{-1}(0)."""
    h = inst["H"].row(3)
    return h.dot(hm.hat(inst["x"])) != 0 and h.dot(hm.hat(hm.signed_centre(inst["P"]))) != 0


@checks_under("hartley-mundy/proposition-4.10", _src(S441, "Proposition 4.10"), "proposition",
              generate=lambda src: gen_affine_or_projective(src, False), hypothesis=off_pi_inf, default_instances=40,
              directions={"if": 10, "only_if": 10})
def check_proposition_4_10(inst) -> Outcome:
    """For det H > 0 the cheirality of x is preserved iff x lies on the same side of pi_inf as the camera centre.

    Prop. 4.10: det H > 0, x and the centre finite and off pi_inf: cheirality preserved iff x and c lie on the
    same side of pi_inf (h_4^T x^ ≐ h_4^T c^)."""
    P, x, H = inst["P"], inst["x"], inst["H"]
    h = H.row(3)
    c = hm.hat(hm.signed_centre(P))
    xh = hm.hat(x)
    pres = hm.chi_sign(x, P) == hm.chi_sign(H @ x, Camera(P.matrix @ H.inverse()))
    return iff(pres, sign(h.dot(xh)) == sign(h.dot(c)), "cheirality preserved vs x and c on one side of pi_inf")


def two_strong_realizations(inst) -> bool:
    """The hypothesis of Thm 4.11: the configuration is feasible (decided by LP: then the LP's and the
    constructive realization are two), with at least five points in general position (so that the map between
    two realizations is determined by the points)."""
    return len(inst["xs"]) >= 5 and general_position(inst["xs"]) and feasible_configuration(inst)


@checks_under("hartley-mundy/theorem-4.11", _src(S442, "Theorem 4.11"), "theorem",
              generate=lambda src: gen_two_view(src, ((), ((-1, -1),)), (5, 7)), hypothesis=two_strong_realizations,
              default_instances=12)
def check_theorem_4_11(inst) -> Outcome:
    """Two strong realizations of one epipolar configuration are related by a projectivity q.a. w.r.t. the points.

    Thm 4.11: two strong realizations of one epipolar configuration are related by a projectivity that is q.a.
    w.r.t. the points (the map is recomputed from five point pairs; q.a. decided by Def. 4.4 and Thm 4.5)."""
    ans, frames = _strong_frames(inst)
    if len(frames) < 2:
        return Outcome(False, f"a feasible configuration with {len(frames)} strong realizations")
    sets = [[H @ x for x in inst["xs"]] for _, _, H in frames]
    for i in range(len(sets)):
        for j in range(len(sets)):
            if i == j:
                continue
            K = _map_between(sets[i], sets[j])
            if K is None:
                return Outcome(False, f"realizations {frames[i][:2]} and {frames[j][:2]} are not projectively related")
            if not (hm.is_quasi_affine(K, sets[i]) and hm.quasi_affine_by_hull(K, sets[i]).quasi_affine):
                return Outcome(False, f"realizations {frames[i][:2]} and {frames[j][:2]}: the map is not q.a.")
    return Outcome(True, "", {"realizations": len(sets)})


@checks_under("hartley-mundy/corollary-4.12", _src(S442, "Corollary 4.12"), "corollary", generate=gen_two_view,
              hypothesis=_feasible_truth, default_instances=15)
def check_corollary_4_12(inst) -> Outcome:
    """If the true points are in front of both true cameras, any strong realization is related to the truth by a
    quasi-affine map.

    Cor. 4.12: if the true points are in front of both true cameras, every strong realization (each feasible
    delta, and the constructive one) is related to the truth by a q.a. map (the composite H H0 is known; its q.a.
    property w.r.t. the true points is decided both ways)."""
    ans, frames = _strong_frames(inst)
    if not ans.feasible:
        return Outcome(False, "the truth is strong but no strong realization was found")
    pts = inst["scene"]["points"]
    for name, d, H in frames:
        K = H @ inst["H0"]
        if not (hm.is_quasi_affine(K, pts) and hm.quasi_affine_by_hull(K, pts).quasi_affine):
            return Outcome(False, f"{name} {d}: the map truth -> strong realization is not q.a.")
    return Outcome(True, "", {"realizations": len(frames)})


def gen_three_view(src) -> dict:
    sc = true_scene(src, m=3, n=src.integer(5, 8))
    cams, pts = sc["cameras"], sc["points"]
    H0 = projective_frame(src, pts, cams, src.choice(FRAME_MODES))
    wc, wx = weak_realization(src, cams, pts, H0)
    return {"scene": sc, "H0": H0, "cams": wc, "xs": wx}


def _no_point_at_an_epipole(inst) -> bool:
    """No true point is imaged at an epipole of the view pairs 1-2 or 2-3 (the normal form realization of each
    pair is defined), and five of the points are in general position."""
    cams, pts = inst["scene"]["cameras"], inst["scene"]["points"]
    for a, b in ((0, 1), (1, 2)):
        ea, eb = cams[a].matrix @ cams[b].cramer_center, cams[b].matrix @ cams[a].cramer_center
        if any((cams[a].matrix @ x).cross(ea).is_zero() or (cams[b].matrix @ x).cross(eb).is_zero() for x in pts):
            return False
    return general_position(pts)


@checks_under("hartley-mundy/theorem-4.13", _src(S442, "Theorem 4.13"), "theorem", generate=gen_three_view,
              hypothesis=_no_point_at_an_epipole, default_instances=8)
def check_theorem_4_13(inst) -> Outcome:
    """Strong realizations from different image pairs of one point set are related by a q.a. map.

    Thm 4.13: strong realizations computed from two different image pairs (views 1-2 and 2-3, each from the
    images through F and the normal form) are related by a q.a. map of the points."""
    sc = inst["scene"]
    cams, pts = sc["cameras"], sc["points"]
    sets = []
    for a, b in ((0, 1), (1, 2)):
        F = fundamental_matrix(cams[a], cams[b])
        us = [cams[a].matrix @ x for x in pts]
        vs = [cams[b].matrix @ x for x in pts]
        P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
        ans = rz.strong_realization(P, P2, xs)
        if not ans.feasible:
            return Outcome(False, f"views {a + 1}-{b + 1}: no strong realization of a true scene")
        H = next(iter(ans.H.values()))
        sets.append([H @ x for x in xs])
    K = _map_between(sets[0], sets[1])
    if K is None:
        return Outcome(False, "the realizations of the two view pairs are not projectively related")
    ok = hm.is_quasi_affine(K, sets[0]) and hm.quasi_affine_by_hull(K, sets[0]).quasi_affine
    return Outcome(ok, "" if ok else "the map between the two realizations is not quasi-affine")


def gen_strong_link(src) -> dict:
    """A two-view instance (gen_two_view) whose given frame is, in half the draws, the true scene itself (strong
    when every true point is in front of both cameras)."""
    inst = gen_two_view(src)
    if src.boolean():
        sc = inst["scene"]
        inst.update(P=sc["cameras"][0], P2=sc["cameras"][1], xs=list(sc["points"]), mode="truth")
    return inst


def _finite_frames(inst) -> list:
    """The given frame and the solver's strong realizations, those whose two cameras are finite."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    frames = [(P, P2, xs)]
    for H in strong_answer(inst).H.values():
        cams, ys = rz.transform(H, [P, P2], xs)
        frames.append((cams[0], cams[1], ys))
    return [(A, B, ys) for A, B, ys in frames if A.det_G != 0 and B.det_G != 0]


def some_finite_frame(inst) -> bool:
    """Seed 000's definitions need finite cameras: the given frame or a strong realization has them."""
    return bool(_finite_frames(inst))


@checks_under("hartley-mundy/section-4.4/strong-realization-is-finite-chiral-reconstruction",
              _src(S44, "strong realization = seed 000 §5.1 finite chiral reconstruction"), "definition",
              generate=gen_strong_link, hypothesis=some_finite_frame, default_instances=20,
              directions={"if": 5, "only_if": 5})
def check_link_strong_is_chiral(inst) -> Outcome:
    """Hartley's strong realization is seed 000's finite chiral reconstruction (every point finite and in the chiral
    domain D_A, Definitions 1 and 5).

    Hartley's strong realization = seed 000's finite chiral reconstruction (Definition 5 with finite points):
    for finite cameras, chi(x_i; P) > 0 and chi(x_i; P') > 0 for all i iff every x_i is finite and in D_A
    (decided by Definition 1); checked on the given frame (the true scene in about half the draws) and on the
    solver's strong realizations, those with finite cameras; the direction is that of the first such frame."""
    verdicts = []
    for A, B, ys in _finite_frames(inst):
        strong = not rz.strong_violations(A, B, ys)
        arr = Arrangement([A, B])
        chiral_finite = all(y[3] != 0 for y in ys) and all(decide_definition_1(y, arr).inside for y in ys)
        verdicts.append((strong, chiral_finite))
    d = direction(verdicts[0][0])
    bad = [v for v in verdicts if v[0] != v[1]]
    if bad:
        return Outcome(False, f"strong {bad[0][0]}, finite chiral {bad[0][1]}", direction=d)
    return Outcome(True, "", {"frames": len(verdicts), "given_frame_strong": verdicts[0][0]}, direction=d)
