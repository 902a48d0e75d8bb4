"""``exactchiral audit``: exact chirality of a structure-from-motion model (COLMAP, Bundler, NVM), issue 20.

For every observation (point k seen by image i) the audit decides exactly whether k is in front of i, behind it or
on its principal plane: the sign of l_i^T (X_k, 1), l_i the exact depth form of the image's pose
(:mod:`exactchiral.sfm.model`), by the filtered predicates of :mod:`exactchiral.predicates` (float filter,
error-free transformations, exact rationals).  From the signs:

* per image: counts in front / behind / on the plane (a mirrored pose shows as most of one image's points behind);
* per point: whether it lies in the chiral domain of the cameras that observe it.  Every SfM point is finite,
  X = (X, 1) with n_inf^T X = 1 > 0, so by Definition 1 of seed 000 (segment argument of
  :mod:`exactchiral.chirality.domain`) it is in the domain iff it is in front of or on the plane of every observer
  and the strict system {l_i^T d > 0 : i on whose plane it lies} is feasible (decided exactly, with a witness d);
  a point behind one observer is outside.  (This is seed 000's domain of the observers when det G_i > 0, which
  holds for COLMAP and NVM poses and for Bundler poses with det R > 0.)
* per model: ``chiral`` — every point strictly in front of every camera that observes it.  This is the SfM
  reading; seed 000's Definition 5 asks every point to be in the chiral domain of *every* camera of the
  arrangement, observed or not.
* ``float_wrong``: how many of the signs the plain float64 evaluation (what COLMAP / OpenCV code does) gets
  wrong.
* with ``projective``: whether a homography makes every observed pair finite and in front
  (:func:`exactchiral.chirality.observed.observed_cheirality`, any rank-3 cameras, rigs and panoramas included),
  and, when the poses are exact rotations (COLMAP, NVM; Bundler when R is exactly in SO(3)), whether a
  Euclidean-preserving one does (seed 000 §5.2).  Every answer is re-checked by the independent Fraction-only
  checkers of that module; ``checked`` reports it.
"""

from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from . import predicates as pr
from .cones import feasible
from .outcome import jsonable
from .sfm.model import SfMModel

__all__ = ["audit", "signs_of", "instance_of", "format_text"]


def signs_of(model: SfMModel, stats: pr.SignStats | None = None) -> np.ndarray:
    """The exact in-front sign of every observation: (N,) int8, +1 front, -1 behind, 0 on the principal plane."""
    forms = pr.prepare_forms(model.depth_forms())
    return pr.pair_signs(forms, model.xyz, model.obs_image, model.obs_point,
                         exact_point=None if model.exact_xyz is None else model.exact_xyz, stats=stats)


def _boundary_point(model: SfMModel, k: int, zero_images: list) -> dict:
    """Definition 1 for a point on the principal planes of the images ``zero_images`` (and in front of its other
    observers): in the domain iff some d has l_i^T d > 0 for all those images; the witness d or the Gordan
    certificate."""
    rows = [list(model.depth_form(i)) for i in zero_images]
    res = feasible(strict=rows, n=4)
    if res.feasible:
        d = [Fraction(int(v.p), int(v.q)) for v in res.witness]
        ok = all(sum(a * b for a, b in zip(r, d)) > 0 for r in rows)
        return {"inside": True, "witness_d": d, "checked": ok}
    y = [Fraction(int(v.p), int(v.q)) for v in res.certificate.y_strict]
    ok = all(v >= 0 for v in y) and any(y) and all(sum(yy * r[j] for yy, r in zip(y, rows)) == 0 for j in range(4))
    return {"inside": False, "gordan": y, "checked": ok}


def _pairs(model: SfMModel, sel: np.ndarray, limit: int | None) -> list:
    idx = sel if limit is None else sel[:limit]
    return [[int(model.point_ids[model.obs_point[t]]), int(model.image_ids[model.obs_image[t]])] for t in idx]


def _rotations(model: SfMModel):
    """Exact Euclidean cameras [R_i | t_i] for every image, or None (with the reason) when some R is not exactly a
    rotation."""
    cams = []
    for i in range(model.m):
        r = model.rotation(i)
        if r is None:
            return None, (f"image {int(model.image_ids[i])}'s R is not exactly a rotation (R R^T = I, det R = 1): "
                          "the Euclidean question needs exact Euclidean cameras")
        R, t = r
        cams.append([list(R[a]) + [t[a]] for a in range(3)])
    return cams, ""


def _projective(model: SfMModel, signs: np.ndarray, chiral: bool, certificates: bool) -> dict:
    from .chirality import observed as ob

    used_pts = np.unique(model.obs_point)
    cams = [model.camera_matrix(i) for i in range(model.m)]
    pts = {int(k): model.exact_point(int(k)) for k in used_pts}
    points = _PointTable(pts)
    out = {}
    t0 = time.perf_counter()
    if chiral:
        ident = [[Fraction(int(r == c)) for c in range(4)] for r in range(4)]
        ans = ob.ObservedAnswer(True, H=ident, h=ident[3], delta=1, pattern={"note": "already chiral: H = I"})
    else:
        ans = ob.observed_cheirality(cams, points, model.obs_image, model.obs_point, w_signs=signs)
    if ans.possible:
        checked = ob.check_observed_yes(cams, points, model.obs_image, model.obs_point, ans.H)
    elif ans.possible is False:
        checked = ob.check_observed_no(cams, points, model.obs_image, model.obs_point, ans.certificate)
    else:
        checked = False
    out["projective"] = {"possible": ans.possible, "checked": checked, "delta": ans.delta, "H": ans.H,
                         "components": ans.components, "patterns_tried": ans.patterns_tried,
                         "reason": ans.reason, **({"pattern": ans.pattern} if ans.pattern else {}),
                         "certificate_kind": (ans.certificate or {}).get("kind"),
                         **({"certificate": ans.certificate} if certificates else {}),
                         "seconds": round(time.perf_counter() - t0, 3)}
    t0 = time.perf_counter()
    ecams, why = _rotations(model)
    if ecams is None:
        out["euclidean"] = {"possible": None, "checked": False, "reason": why}
        return out
    eans = ob.euclidean_observed(ecams, points, model.obs_image, model.obs_point, w_signs=signs)
    if eans.possible:
        echecked = ob.check_euclidean_yes(ecams, points, model.obs_image, model.obs_point, eans.H)
    else:
        echecked = ob.check_euclidean_no(ecams, points, model.obs_image, model.obs_point, eans.certificate)
    out["euclidean"] = {"possible": eans.possible, "checked": echecked, "delta": eans.delta, "H": eans.H,
                        **({"choice": eans.pattern.get("choice"), "description": eans.pattern.get("description")}
                           if eans.pattern else {}),
                        "reason": eans.reason, "certificate_kind": (eans.certificate or {}).get("kind"),
                        **({"certificate": eans.certificate} if certificates else {}),
                        "seconds": round(time.perf_counter() - t0, 3)}
    return out


class _PointTable:
    """Points by index for the solvers: a mapping that also answers ``len``."""

    def __init__(self, pts: dict):
        self._p = pts

    def __getitem__(self, k):
        return self._p[int(k)]

    def __len__(self):
        return (max(self._p) + 1) if self._p else 0


def audit(model: SfMModel, projective: bool = False, certificates: bool = False, limit: int | None = None,
          read_seconds: float | None = None) -> dict:
    """The audit of a model (module docstring) as a JSON-ready dict; ``limit``: how many offending pairs / points
    to list (None: all)."""
    t0 = time.perf_counter()
    stats = pr.SignStats()
    signs = signs_of(model, stats)
    t_signs = time.perf_counter() - t0
    t1 = time.perf_counter()
    fsigns = model.float_front_signs()
    t_float = time.perf_counter() - t1
    behind = np.flatnonzero(signs < 0)
    plane = np.flatnonzero(signs == 0)
    wrong = np.flatnonzero(fsigns != signs)
    per = {s: np.bincount(model.obs_image, weights=(signs == s), minlength=model.m).astype(np.int64)
           for s in (1, -1, 0)}
    per_image = {str(int(model.image_ids[i])): {"in_front": int(per[1][i]), "behind": int(per[-1][i]),
                                                "on_plane": int(per[0][i])} for i in range(model.m)}
    neg = np.bincount(model.obs_point, weights=(signs < 0), minlength=model.n)
    zer = np.bincount(model.obs_point, weights=(signs == 0), minlength=model.n)
    nobs = np.bincount(model.obs_point, minlength=model.n)
    outside = list(np.flatnonzero(neg > 0))
    boundary, witnesses, all_checked = [], {}, True
    on_plane = {}
    for t in plane.tolist():
        on_plane.setdefault(int(model.obs_point[t]), set()).add(int(model.obs_image[t]))
    for k in np.flatnonzero((neg == 0) & (zer > 0)).tolist():
        r = _boundary_point(model, k, sorted(on_plane[k]))
        all_checked &= r["checked"]
        pid = int(model.point_ids[k])
        witnesses[str(pid)] = r
        (boundary if r["inside"] else outside).append(k)
    outside = sorted(outside)
    chiral = bool(len(behind) == 0 and len(plane) == 0)
    mirrored = [int(model.image_ids[i]) for i in range(model.m) if per[-1][i] > per[1][i] + per[0][i]]
    lim = limit
    report = {
        "model": model.source, "format": model.format,
        "images": model.m, "points": model.n, "observations": model.N,
        "in_front": int((signs > 0).sum()), "behind_count": int(len(behind)), "on_plane_count": int(len(plane)),
        "behind": _pairs(model, behind, lim), "on_principal_plane": _pairs(model, plane, lim),
        "per_image": per_image,
        "points_outside_chiral_domain": [int(model.point_ids[k]) for k in (outside if lim is None else
                                                                            outside[:lim])],
        "points_outside_count": len(outside),
        "points_on_boundary": [int(model.point_ids[k]) for k in sorted(boundary)],
        "unobserved_points": int((nobs == 0).sum()),
        "chiral": chiral,
        "float_wrong": int(len(wrong)),
        "float_wrong_pairs": [[int(model.point_ids[model.obs_point[t]]), int(model.image_ids[model.obs_image[t]]),
                               int(signs[t]), int(fsigns[t])] for t in wrong[:lim if lim is not None else None]],
        "mirrored_images": mirrored,
        "signs_by_stage": stats.as_dict(),
        "boundary_checked": bool(all_checked),
        "notes": list(model.notes),
        "seconds": {"read": None if read_seconds is None else round(read_seconds, 3), "signs": round(t_signs, 3),
                    "float": round(t_float, 3)},
    }
    if certificates and witnesses:
        report["boundary_witnesses"] = witnesses
    if model.pose_kind == "bundler":
        bad = [int(model.image_ids[i]) for i in range(model.m) if model.det_G(i) <= 0]
        if bad:
            report["notes"].append(f"images {bad[:10]} have det R <= 0 (not rotations): 'in front' is Bundler's "
                                   "(R X + t)_z < 0, which differs there from seed 000's depth sign")
    if projective:
        report.update(_projective(model, signs, chiral, certificates))
    report["seconds"]["audit"] = round(time.perf_counter() - t0, 3)
    return jsonable(report)


def instance_of(model: SfMModel) -> dict:
    """The model as an exactchiral-instance/1 dict: cameras [G | t] (exact, det G > 0 for COLMAP / NVM) and points
    (X, Y, Z, 1), in the order of the model (the comment maps indices to the model's ids)."""
    def num(x: Fraction):
        return x.numerator if x.denominator == 1 else f"{x.numerator}/{x.denominator}"

    cams = [[[num(v) for v in row] for row in model.camera_matrix(i)] for i in range(model.m)]
    pts = [[num(v) for v in model.exact_point(k)] for k in range(model.n)]
    return {"schema": "exactchiral-instance/1", "cameras": cams, "points": pts,
            "comment": f"written by exactchiral audit from {model.source} ({model.format}): cameras[i] is image id "
                       f"{[int(v) for v in model.image_ids[:50]]}..., points[k] is point id "
                       f"{[int(v) for v in model.point_ids[:50]]}... (first 50)"}


def format_text(r: dict, limit: int) -> str:
    """The readable summary of an audit report: counts, the verdicts, the first ``limit`` offenders."""
    L = [f"model: {r['model']} ({r['format']}): {r['images']} images, {r['points']} points, "
         f"{r['observations']} observations",
         f"exact signs: {r['in_front']} in front, {r['behind_count']} behind, {r['on_plane_count']} on a principal "
         f"plane  (decided by the float filter {r['signs_by_stage']['float_filter']}, error-free "
         f"{r['signs_by_stage']['error_free']}, exact rationals {r['signs_by_stage']['exact_rational']})",
         f"chiral (every point in front of every camera that observes it): {'yes' if r['chiral'] else 'no'}",
         f"points outside the chiral domain of their observing cameras: {r['points_outside_count']}"
         + (f" (first: {', '.join(map(str, r['points_outside_chiral_domain'][:limit]))})"
            if r['points_outside_count'] else "")]
    if r["unobserved_points"]:
        L.append(f"points observed by no image (no constraint): {r['unobserved_points']}")
    if r["points_on_boundary"]:
        L.append(f"points on a principal plane but in the chiral domain (its closure): {len(r['points_on_boundary'])}")
    bad_imgs = [(iid, c) for iid, c in r["per_image"].items() if c["behind"] or c["on_plane"]]
    if bad_imgs:
        L.append(f"images with points behind or on the plane: {len(bad_imgs)}")
        for iid, c in bad_imgs[:limit]:
            flag = "  <- mirrored pose?" if int(iid) in r["mirrored_images"] else ""
            L.append(f"  image {iid}: {c['in_front']} in front, {c['behind']} behind, {c['on_plane']} on the plane"
                     + flag)
    for key, what in (("behind", "behind"), ("on_principal_plane", "on the principal plane")):
        if r[key]:
            L.append(f"first (point, image) pairs {what}: " + ", ".join(f"({p}, {i})" for p, i in r[key][:limit]))
    L.append(f"plain float64 evaluation (as COLMAP / OpenCV code computes it): {r['float_wrong']} of "
             f"{r['observations']} signs wrong" + ("" if not r["float_wrong"] else ": " + ", ".join(
                 f"(point {p}, image {i}: exact {e:+d}, float {f:+d})" for p, i, e, f in r["float_wrong_pairs"][:limit])))
    for key, what in (("projective", "a homography"), ("euclidean", "a Euclidean-preserving homography")):
        if key in r:
            a = r[key]
            verdict = {True: "yes", False: "no", None: "undecided"}[a["possible"]]
            line = f"can {what} make it chiral on the observed pairs: {verdict} (checked: {a['checked']})"
            if a["possible"] and a.get("H") is not None:
                line += f"; delta = {a['delta']}, H = {a['H']}"
                if a.get("choice"):
                    line += f" [{a['choice']}: {a.get('description', '')}]"
            elif a["possible"] is False:
                line += f"; certificate: {a.get('certificate_kind')}"
            if a.get("reason"):
                line += f"; {a['reason']}"
            L.append(line)
    for note in r["notes"]:
        L.append(f"note: {note}")
    s = r["seconds"]
    L.append("seconds: " + ", ".join(f"{k} {v}" for k, v in s.items() if v is not None))
    return "\n".join(L)
