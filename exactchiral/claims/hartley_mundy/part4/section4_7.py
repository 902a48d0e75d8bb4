"""Seed 002 (Hartley & Mundy) §4:7: the cheiral inequalities (4.4), solved by the printed linear program, the
simple form of H, (4.4) as seed 000 Theorem 7, and §4:7.1 quasi-affine reconstruction (the swap algorithm)."""

from __future__ import annotations

from flint import fmpq

from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.cheiral import complete_to_homography, theorem_6_systems
from ....chirality.reconstruction import Reconstruction, sign_reconstruction
from ....cones import feasible
from ....cones.certificates import check_lp
from ....errors import PointError
from ....floating import hartley as fl
from ....numbers import Matrix, Vector, projectively_equal, sign
from ....optional import optional_module
from ..._shapes import checks_under, direction
from ...base import FloatOutcome, Outcome
from ._common import (S47, S471, E2_P2, E3_P2, _certified, _example, _feasible_truth, _map_between, _src,
                      finite_cameras, gen_feasible_two_view, gen_two_view, general_position, per_instance,
                      sign_condition, strong_answer)


@checks_under("hartley-mundy/equation-4.4", _src(S47, "(4.4)"), "text claim", generate=gen_feasible_two_view,
              hypothesis=sign_condition, default_instances=20, directions={"if": 5, "only_if": 5},
              examples={"E2": _example(E2_P2), "E3": _example(E3_P2)})
def check_equation_4_4(inst) -> Outcome:
    """A weak realization (normalised w_i, w'_i > 0) becomes strong under H (last row h_4, sign det H = delta) iff x_i^T
    h_4 > 0, delta c^T h_4 > 0, delta c'^T h_4 > 0; solve for delta = +1 and -1.

    (4.4) for delta = +1 and -1, as printed (after w_i, w'_i > 0): a solution h_4 completed to H with last row
    h_4 and sign det H = delta gives a strong realization (chi > 0 in both cameras), and a strong realization's H
    has its last row solving (4.4) for delta = sign det H (both directions, through (4.3)).  Each system is
    decided exactly (witness or certified Motzkin multipliers) and agrees with cheiral.py's decision.  Every
    instance exercises "only if" (a solution of (4.4) gives a strong realization, and back) for its feasible
    deltas; it is counted as exercising "if" (no strong realization with sign det H = delta, so (4.4) certified
    infeasible) when one orientation is not feasible."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    ans = strong_answer(inst)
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
        return Outcome(False, f"printed (4.4) feasibility {got}, cheiral.py {sorted(ans.H)}",
                       direction=direction(len(ans.H) == 2))
    return Outcome(True, "", {"feasible": got}, direction=direction(len(ans.H) == 2))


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


@checks_under("hartley-mundy/section-4.7/linear-program", _src(S47, "Solving the Cheiral Inequalities"), "algorithm",
              generate=gen_feasible_two_view, hypothesis=sign_condition, float_check=float_printed_lp,
              default_instances=15, directions={"if": 4, "only_if": 4},
              examples={"E2": _example(E2_P2), "E3": _example(E3_P2)})
def check_printed_lp(inst) -> Outcome:
    """Maximise d subject to a^T h_4 >= d for the rows a of (4.4) and -1 <= v_i <= 1; a solution with d > 0 is a desired
    solution.

    §4:7 'Solving the cheiral inequalities': maximise d with a^T h_4 >= d (a the rows of (4.4)) in the box
    -1 <= v_i <= 1; 'if a solution is found for which d > 0 then this will be a desired solution' — and d* > 0 iff
    (4.4) is solvable.  The LP optimum is certified (primal and dual) by check_lp; d* > 0 is compared with the
    exact feasibility decision, and the maximiser completes to a strong realization (both directions: an
    instance where some delta has d* <= 0 exercises "if")."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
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
            Pn, P2n, xn = q["normalised"]
            cams, ys = rz.transform(complete_to_homography(h, fmpq(d)), [Pn, P2n], xn)
            if rz.strong_violations(*cams, ys):
                return Outcome(False, "the LP maximiser does not give a strong realization")
        out[d] = dstar
    return Outcome(True, "", {"d_star": out}, direction=direction(all(v > 0 for v in out.values())))


@checks_under("hartley-mundy/section-4.7/simple-form", _src(S47, "text after (4.4)"), "text claim",
              generate=gen_feasible_two_view, hypothesis=sign_condition, default_instances=15)
def check_simple_form(inst) -> Outcome:
    """If the last component of h_4 is nonzero, H can be chosen with first three rows ±[I | 0].

    §4:7: 'If the last component of h_4 is non-zero, then H can be chosen ... first three rows ±[I | 0]': with
    s = delta sign(v_4), H = [s [I | 0]; h_4^T] has det H = s v_4 ≐ delta and gives the strong realization.  For each
    feasible delta the LP's solution h_4 is used; when its v_4 is 0 it is moved to h_4 + eps e_4, still a solution
    (the inequalities are strict), so the hypothesis "v_4 != 0" can always be met."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    done = 0
    for d in (1, -1):
        q = rz.cheiral_inequalities(P, P2, xs, d)
        res = feasible(strict=q["strict"], n=4)
        if not res.feasible:
            continue
        h = _with_nonzero_last(res.witness, q["strict"])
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
        return Outcome(False, "the sign condition holds but (4.4) has no solution for either delta (Thm 4.16)")
    return Outcome(True, "", {"checked": done})


def _with_nonzero_last(h: Vector, rows) -> Vector:
    """A solution of the strict system ``rows . h > 0`` with last component != 0: h itself, or h + eps e_4 with
    eps = min over the rows with a_4 != 0 of (a . h) / (2 |a_4|) (each a . h stays > 0)."""
    if h[3] != 0:
        return h
    ratios = [sum(a * b for a, b in zip(r, h)) / (2 * abs(r[3])) for r in rows if r[3] != 0]
    eps = min(ratios) if ratios else fmpq(1)
    return Vector(list(h)[:3] + [eps])


def finite_with_sign_condition(inst) -> bool:
    """Seed 000 Theorem 7 needs finite cameras; (4.4) is written for a weak realization with the sign condition."""
    return finite_cameras(inst) and sign_condition(inst)


@checks_under("hartley-mundy/equation-4.4/is-chiral-domain-theorem-7", _src(S47, "(4.4) = seed 000 Theorem 7"),
              "text claim", generate=gen_feasible_two_view, hypothesis=finite_with_sign_condition, default_instances=20)
def check_equation_4_4_link(inst) -> Outcome:
    """The cheiral inequalities (4.4) for delta = +1 / -1 are seed 000's cone conditions (Theorem 7) with K_Q^* replaced
    by its interior: the strict systems T_1 / T_2 of the signed reconstruction.

    Link to seed 000 Theorem 7: for finite cameras, (4.4) with delta = +1 (-1) is the strict system T_1 (T_2)
    of cheiral.py (rows sigma_i c_i and ±q_k of the signed reconstruction): every printed row is a positive
    multiple of eps times the corresponding T row, for one global eps = ±1 (h -> eps h)."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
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


def gen_qa_reconstruction(src) -> dict:
    inst = gen_two_view(src, extra_choices=((),))
    inst["alpha"] = src.choice((fmpq(0), fmpq(1, 3), fmpq(1, 2), fmpq(1)))
    inst["delta"] = src.choice((1, -1))
    return inst


@checks_under("hartley-mundy/section-4.7.1/quasi-affine-reconstruction", _src(S471, "§4:7.1"), "text claim",
              generate=gen_qa_reconstruction, hypothesis=_feasible_truth, default_instances=20)
def check_quasi_affine_reconstruction(inst) -> Outcome:
    """Solving only x_i^T h_4 > 0 (e.g. h_4 = alpha p_3 + (1 - alpha) p'_3) gives a quasi-affine reconstruction; all
    points then lie on one side of each camera (behind the first if delta c^T h_4 < 0).

    §4:7.1: solving only x_i^T h_4 > 0 — h_4 = alpha p_3 + (1 - alpha) p'_3, 0 <= alpha <= 1 — gives a
    reconstruction related to the truth by a q.a. map (both decisions); all points then lie on one side of each
    camera (chi constant per camera, when the centre stays finite), behind camera 1 when delta c^T h_4 < 0
    (printed 'delta c^T h_4^T < 0')."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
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


@per_instance
def _normal_form(inst):
    """The normal form realization (P = [I | 0]) computed from F and the images, or None when an image point is at
    an epipole (the normal form is then not defined)."""
    try:
        return rz.normal_form_realization(inst["F"], inst["us"], inst["vs"])
    except PointError:
        return None


def swap_hypothesis(inst) -> bool:
    """The algorithm's setting: a true scene in front of both cameras, no image point at an epipole, and at least
    five of the true points in general position (so that the map from the truth is determined)."""
    pts = inst["scene"]["points"]
    return _feasible_truth(inst) and len(pts) >= 5 and general_position(pts) and _normal_form(inst) is not None


@checks_under("hartley-mundy/section-4.7.1/swap", _src(S471, "the algorithm for P = [I | 0]"), "algorithm",
              generate=lambda src: gen_two_view(src, ((),), (5, 8)), hypothesis=swap_hypothesis, default_instances=15)
def check_swap(inst) -> Outcome:
    """For a projective reconstruction with P = [I | 0], swapping the last two coordinates of every point and the last
    two columns of every camera gives a quasi-affine reconstruction.

    §4:7.1 algorithm: for a projective reconstruction with P = [I | 0] (the normal form computed from F and the
    images), swapping the last two coordinates of the points and the last two columns of the cameras gives a q.a.
    reconstruction: the map from the truth is q.a. w.r.t. the true points; camera 1's centre goes to infinity
    (h_4 = p_3 passes through it), so it is never a strong realization."""
    P, P2, xs, _ = _normal_form(inst)
    cams, ys = rz.swap_reconstruction([P, P2], xs)
    c2, y2 = rz.transform(rz.SWAP, [P, P2], xs)
    if [A.matrix for A in cams] != [A.matrix for A in c2] or ys != y2:
        return Outcome(False, "the swap is not the transformation by SWAP")
    pts = inst["scene"]["points"]
    K = _map_between(pts, ys)
    if K is None:
        return Outcome(False, "the swapped reconstruction is not projectively related to the truth")
    ok = hm.is_quasi_affine(K, pts) and hm.quasi_affine_by_hull(K, pts).quasi_affine
    ok = ok and cams[0].det_G == 0
    return Outcome(ok, "" if ok else "the swapped reconstruction is not quasi-affine (or camera 1 stays finite)")
