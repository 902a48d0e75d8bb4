"""Shared pieces of the seed 002 Part IV claim modules (registers no claim): the section labels, the certificate
check of an LP answer, random cameras and points (finite or at infinity, det of both signs), quasi-affine test
maps, true two-view scenes seen through random projective frames (weak realizations), the strong realizations of
an instance, and the report's stereo examples E2, E3 (the cube seen by two cameras).

Instances are true scenes (cameras facing a common point, points in front; extra points behind one or both
cameras) seen through random projective frames with det of both signs, random signs and scales of cameras and
points, and frames whose plane at infinity passes through (or within 2^-k of) a scene point or a camera centre.
Every LP answer is certified by :func:`exactchiral.cones.certificates.check_feasibility` / ``check_lp`` against
the question rebuilt from the instance, and every "strong realization" answer by the Fraction-only
:func:`exactchiral.chirality.certify.check_yes`.
"""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.hartley_scenes import projective_frame, true_scene, weak_realization
from ....cones.certificates import check_feasibility
from ....errors import PointError
from ....floating import hartley as fl
from ....geometry import Camera
from ....numbers import Matrix, Vector, projectively_equal
from ....tensors import fundamental_matrix
from ..._shapes import per_instance
from ...base import FloatOutcome, Source


S42, S43, S44, S441, S442, S45, S46, S47, S471, S48, S49 = ("§4:2", "§4:3", "§4:4", "§4:4.1", "§4:4.2", "§4:5",
                                                          "§4:6", "§4:7", "§4:7.1", "§4:8", "§4:9")
S410, S4101, S4102, S4103, S411 = "§4:10", "§4:10.1", "§4:10.2", "§4:10.3", "§4:11"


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


def gen_camera_point(src) -> dict:
    infinite = src.integer(0, 5) == 0
    P = _rand_camera(src, det_sign=src.choice((1, -1)), infinite=infinite)
    while True:
        x = _rand_point4(src)
        if hm.camera_w(P, x) != 0:
            break
    return {"P": P, "x": x, "k": src.choice((-3, -1, fmpq(1, 2), 2, 5)), "lam": src.choice((-4, -1, fmpq(1, 3), 7))}


def gen_signed_centre(src) -> dict:
    inst = gen_camera_point(src)
    inst["v"] = gen.integer_vector(src, 4, 6, nonzero=False)
    inst["H"] = gen.homography(src, height=4, det_sign=src.choice((1, -1)))
    return inst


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


def gen_composition(src) -> dict:
    inst = gen_quasi_affine(src)
    n = inst["n"]
    inst["G"] = gen.invertible_matrix(src, n + 1, 3, det_sign=src.choice((1, -1)))
    if src.integer(0, 3) > 0:  # in 3 of 4 draws make h quasi-affine (last row shifted: every w_i > 0)
        H = inst["H"]
        ws = hm.w_values(H, inst["points"])
        if all(w != 0 for w in ws):
            bump = 1 + max(abs(w) for w in ws)
            rows = [list(H.row(i)) for i in range(n)] + [list(H.row(n) + Vector([0] * n + [bump]))]
            if Matrix(rows).det() != 0:
                inst["H"] = Matrix(rows)
    return inst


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


def gen_feasible_two_view(src) -> dict:
    """A two-view instance (gen_two_view) whose true scene has no point behind exactly one camera: every point in
    front of both cameras, or some behind both (the sign condition holds, so the configuration is feasible); in
    half the draws the cameras surround the points (then no plane separates the centres from the points and only
    one orientation is feasible, Thm 4.20)."""
    return gen_two_view(src, extra_choices=((), (), ((-1, -1),)), kind=src.choice(("surrounding", None)))


def _feasible_truth(inst) -> bool:
    return all(p == (1, 1) for p in inst["scene"]["patterns"])


@per_instance
def strong_answer(inst):
    """The exact answer (:func:`exactchiral.chirality.realizations.strong_realization`) for the instance's weak
    realization: per orientation delta, the H of a strong realization (empty when the configuration is not
    feasible)."""
    return rz.strong_realization(inst["P"], inst["P2"], inst["xs"])


def feasible_configuration(inst) -> bool:
    """The hypothesis "the epipolar configuration is feasible" (a strong realization exists), decided by LP."""
    return strong_answer(inst).feasible


def sign_condition(inst) -> bool:
    """The hypothesis "w_i w'_i has one sign" (the criterion of Theorem 4.16) on the weak realization."""
    return rz.sign_condition(inst["P"], inst["P2"], inst["xs"])


def finite_cameras(inst) -> bool:
    """Both cameras of the weak realization are finite (det M != 0)."""
    return inst["P"].det_G != 0 and inst["P2"].det_G != 0


def general_position(xs) -> bool:
    """Some five of the points form a projective basis of P^3 (so that a projectivity is determined by them)."""
    from itertools import combinations
    for idx in combinations(range(len(xs)), 5):
        try:
            hm.projective_basis_map([xs[i] for i in idx], [xs[i] for i in idx])
            return True
        except PointError:
            continue
    return False


def _strong_frames(inst):
    """Strong realizations of the instance's weak realization: one per feasible delta, plus the constructive one."""
    ans = strong_answer(inst)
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


def float_sign_condition(inst):
    P, P2, X = inst["P"].to_numpy(), inst["P2"].to_numpy(), [x.to_numpy() for x in inst["xs"]]
    ws = fl.depth_products(P, P2, X)
    got = fl.sign_condition(P, P2, X)
    ex = rz.sign_condition(inst["P"], inst["P2"], inst["xs"])
    return FloatOutcome(got == ex, f"float {got}, exact {ex}; min |w w'| = {min(abs(ws)):.3g}")


E2_P2 = [[1, 0, 0, -2], [0, 1, 0, 0], [0, 0, 1, 0]]


E3_P2 = [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 10]]


def _cube():
    return [hm.homogeneous((a, b, 5 + c)) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]


def _example(P2):
    return {"P": Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), "P2": Camera(P2), "xs": _cube()}
