"""Seed 002 (Hartley & Mundy) §4:9: the order of points on a ray (Proposition 4.22) and when the orientation of a
reconstruction is determined (the text after it)."""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....geometry import Camera
from ....numbers import Vector, sign
from ..._shapes import checks_under
from ...base import Outcome, checks
from ._common import _src, gen_two_view, _feasible_truth, S49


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


@checks("hartley-mundy/proposition-4.22", _src(S49, "Proposition 4.22, Fig. 4.10"), "proposition",
        generate=gen_ray_pair, proof="hartley_mundy_proposition_4_22", expected="proved", default_instances=30)
def check_proposition_4_22(inst) -> Outcome:
    """Of two points with the same image, the one nearer the front has the greater chi in a frame of the true
    orientation and the smaller chi in a frame of the opposite orientation.

    Prop. 4.22: of two points on a ray through the centre, the one nearer the front of the camera in the true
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


def no_separating_plane(inst) -> bool:
    """The hypothesis of the text after Prop. 4.22: the true scene is in front of both cameras and no plane has
    the camera centres on one side and the points on the other (decided by exact LP in the true frame)."""
    if not _feasible_truth(inst):
        return False
    sc = inst["scene"]
    res, _ = rz.separating_plane([hm.signed_centre(A) for A in sc["cameras"]], sc["points"])
    return not res.feasible


@checks_under("hartley-mundy/section-4.9/orientation-determined", _src(S49, "text after Proposition 4.22"),
              "text claim",
              generate=lambda src: gen_two_view(src, ((),), (3, 7),
                                                kind=src.choice(("surrounding", "surrounding", None))),
              hypothesis=no_separating_plane, default_instances=20)
def check_orientation_determined(inst) -> Outcome:
    """Unless a plane separates the camera centres from the points, the orientation of a projective reconstruction (the
    sign of det of its map to the truth) is determined, by the LPs of §4:7.

    §4:9 (text after Prop. 4.22): when no plane separates the centres from the points (decided in the true
    frame), the orientation of the frame is determined: exactly one delta is feasible in (4.4), and the map from
    the frame to the true scene has det of sign delta (checked against the known H0: frame = H0 truth)."""
    o = rz.frame_orientation(inst["P"], inst["P2"], inst["xs"])
    if o is None:
        return Outcome(False, "no plane separates the centres from the points, yet the orientation is not "
                              "determined by (4.4)")
    ok = o == sign(inst["H0"].inverse().det())
    return Outcome(ok, "" if ok else "the determined orientation is not that of the frame", {"orientation": o})
