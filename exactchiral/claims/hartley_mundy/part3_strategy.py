"""Seed 002 Part III §3:1: the report's strategy end to end — invariants computed from two views (a projective
reconstruction from F and the correspondences) equal those of the 3-D configuration exactly, in any projective
frame (:mod:`exactchiral.invariants.two_views`).
"""

from __future__ import annotations

from ...invariants import four_lines as fl
from ...invariants import six_points as sp
from ...invariants import transversals as tr
from ...invariants.two_views import line_from_two_views, reconstruct
from ...numbers import Vector, projectively_equal
from ...tensors import fundamental_matrix
from ..base import FloatOutcome, Outcome, Source, checks
from . import _part3_instances as gi


def gen_strategy(src) -> dict:
    import exactchiral.generate as gen

    A, B = gi.two_cameras(src)

    def draw():
        X = gi.points(src, 6)
        L = gi.skew_lines(src, 4)
        us, vs = [A.matrix @ x for x in X], [B.matrix @ x for x in X]
        ims = [gi.images_of_line([A, B], l) for l in L]
        if any(u.is_zero() for u in us + vs) or any(m.is_zero() for p in ims for m in p):
            return None
        return {"P": A, "P2": B, "points": X, "lines": L, "us": [u * (k + 1) for k, u in enumerate(us)],
                "vs": [v * (-1) ** k for k, v in enumerate(vs)], "line_images": ims,
                "F_scale": gi.nonzero_rational(src), "H": gi.homography(src)}
    return gen._retry(draw, "six points and four lines seen in two views", src)


def _from_views(inst, H=None) -> dict:
    """Reconstruct from (F, correspondences) only; optionally move the reconstruction by H (another frame)."""
    F = fundamental_matrix(inst["P"], inst["P2"]) * inst["F_scale"]
    rec = reconstruct(F, inst["us"], inst["vs"])
    P, P2, pts = rec.P, rec.P2, rec.points
    lines = [line_from_two_views(P, l1, P2, l2, k) for k, (l1, l2) in enumerate(inst["line_images"])]
    if H is not None:
        Hi = H.inverse()
        P, P2 = P @ Hi, P2 @ Hi
        pts = [H @ x for x in pts]
        lines = [(Hi.T @ a, Hi.T @ b) for a, b in lines]  # planes transform by H^{-T}
    return {"F": F, "P": P, "P2": P2, "points": pts, "line_planes": lines}


def _invariants(points, lines) -> dict:
    I = fl.invariant_vector(lines)
    return {"frame": sp.frame_coordinates(points), "pencils": sp.pencil_cross_ratios(points),
            "I": fl.normalised(I), "quadratic": tr.invariant_quadratic(fl.normalised(I)).coefficients}


@checks("hartley-mundy/section-3.1/strategy", Source("002", "§3:1", "the general strategy"), "algorithm",
        generate=gen_strategy, default_instances=8, float_check=lambda inst: float_strategy(inst))
def check_strategy(inst) -> Outcome:
    """Projective invariants of the 3-D structure computed from a projective reconstruction (from two views) have the
    same values as if computed from the actual scene: (1) compute a projective reconstruction, (2) compute the invariant
    in P^3.

    From F (by (5.19), rescaled) and the rescaled image points and lines alone: the realization reproduces F
    and the images exactly; the six-point frame coordinates and pencil cross ratios, the four-line vector (3.7)
    (lines as back-projected plane pairs) and the transversal quadratic equal those of the true scene, also after
    moving the reconstruction by a random collineation (another frame)."""
    rec = _from_views(inst)
    F = rec["F"]
    realizes = projectively_equal(Vector(fundamental_matrix(rec["P"], rec["P2"]).entries()), Vector(F.entries()))
    reproj = all(projectively_equal(rec["P"] @ x, u) and projectively_equal(rec["P2"] @ x, v)
                 for x, u, v in zip(rec["points"], inst["us"], inst["vs"]))
    truth = _invariants(inst["points"], inst["lines"])
    got = _invariants(rec["points"], rec["line_planes"])
    moved = _from_views(inst, inst["H"])
    got2 = _invariants(moved["points"], moved["line_planes"])
    ok = realizes and reproj and got == truth and got2 == truth
    diff = [k for k in truth if got[k] != truth[k] or got2[k] != truth[k]]
    return Outcome(ok, "" if ok else f"realizes F {realizes}, reprojects {reproj}, differ: {diff}",
                   {"frame_coordinates": truth["frame"], "I": truth["I"]})


def float_strategy(inst) -> FloatOutcome:
    """The float pipeline (SVD realization and triangulation) against the exact frame coordinates."""
    from ...invariants import floating as f

    F = (fundamental_matrix(inst["P"], inst["P2"]) * inst["F_scale"]).to_numpy()
    _, _, X = f.reconstruct(F, [u.to_numpy() for u in inst["us"]], [v.to_numpy() for v in inst["vs"]])
    y = f.frame_coordinates(X)
    ye = sp.frame_coordinates(inst["points"]).to_numpy()
    err = float(abs(y - ye).max() / max(1.0, abs(ye).max()))
    return FloatOutcome(err < 1e-6, f"relative error of the float frame coordinates {err:.2e}")


