"""Seed 002 (Hartley & Mundy) §4:8: visibility in a third view (Proposition 4.21)."""

from __future__ import annotations

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.hartley_scenes import projective_frame, true_scene, weak_realization
from ....numbers import Vector, sign
from ..._shapes import direction
from ...base import Outcome, checks
from ._common import _src, FRAME_MODES, S48


def gen_visibility(src) -> dict:
    """Cameras 1, 2 facing the points; camera 3 centred inside the point cloud (mixed visibility), in a random
    frame with random signs; a reference point visible in view 3, and a test point j (visible or not)."""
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
    return {"cams": wc, "xs": wx, "visible": vis, "j0": j0, "truth": cams + [P3], "points": pts,
            "j_test": src.integer(0, len(pts) - 1)}


@checks("hartley-mundy/proposition-4.21", _src(S48, "Proposition 4.21"), "proposition", generate=gen_visibility,
        default_instances=20, directions={"if": 5, "only_if": 5})
def check_proposition_4_21(inst) -> Outcome:
    """w^1_j w^3_j has the same sign for all points visible in the third view (and, with one reference point known
    visible, this decides visibility).

    Prop. 4.21: w^1_j w^3_j has one sign over the points visible in view 3 (in any realization of views 1-2 and
    the third camera in its frame), and, as an iff with one reference point j0 known to be visible: x_j is
    visible in view 3 iff sign(w^1_j w^3_j) = sign(w^1_j0 w^3_j0), visibility taken from the true scene (both
    directions on every point; the direction reported is that of the instance's test point j)."""
    (P1, _, P3), xs, vis = inst["cams"], inst["xs"], inst["visible"]
    prods = {sign(hm.camera_w(P1, x) * hm.camera_w(P3, x)) for x, v in zip(xs, vis) if v}
    pred = rz.visible_in_third_view(P1, P3, xs, inst["j0"])
    ok = len(prods) == 1 and pred == vis
    return Outcome(ok, "" if ok else f"predicted visibility {pred}, true {vis}",
                   {"visible": vis, "mixed": len(set(vis)) == 2}, direction=direction(vis[inst["j_test"]]))
