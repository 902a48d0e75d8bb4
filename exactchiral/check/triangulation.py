"""Seed 002 §2:4.3's question: the certified optimal two-view triangulation of each correspondence."""

from __future__ import annotations

from ..errors import InputError
from ..geometry import Camera
from ..numbers import projectively_equal
from . import question

__all__ = ["answer_entry", "instance_fundamental"]


def instance_fundamental(inst) -> tuple:
    """(F, cameras or None) of an instance: F from ``F`` (u2^T F u1 = 0), or from two ``cameras`` (seed 002
    (5.19)); both given: they must agree up to scale."""
    from ..estimation.triangulation import _check_F
    from ..tensors import fundamental_matrix

    cams = None
    if "cameras" in inst:
        if len(inst["cameras"]) != 2:
            raise InputError(f"cameras: optimal triangulation needs exactly two cameras, got {len(inst['cameras'])}")
        cams = [Camera(M) for M in inst["cameras"]]
        Fc = fundamental_matrix(cams[0], cams[1])
        if Fc.is_zero():
            raise InputError("cameras: the two cameras have the same centre, so F = 0 (seed 002 §2:2.1 needs "
                             "distinct centres)")
        if "F" in inst and not projectively_equal(inst["F"].entries(), Fc.entries()):
            raise InputError("F: does not match the F of the two cameras (seed 002 (5.19)) up to scale")
        return _check_F(Fc), cams
    return _check_F(inst["F"]), None


def _iv(pair) -> list:
    return [pair[0], pair[1]]


def _t(t) -> object:
    from ..estimation.real_roots import RealRoot
    from ..estimation.triangulation import INF

    if t == INF:
        return INF
    if isinstance(t, RealRoot):
        return [t.lo, t.hi]
    return [t, t]


def answer_entry(oc, cameras=None) -> tuple:
    """(entry, certificate) of one correspondence, JSON-able through ``jsonable`` (README: the answer's
    fields); the triangulated point and chirality only with cameras."""
    from ..estimation.real_roots import enclose
    from ..estimation.triangulation import INF, triangulated_point

    cert = {"pencil": oc.pencil.kind, "critical_points": [], "minimizers": []}
    entry = {"cost": _iv(oc.cost), "local_minima": oc.local_minima, "global_minimizers": len(oc.minimizers),
             "degenerate": oc.degenerate}
    if oc.landscape is not None and not oc.landscape.constant:
        cf = oc.cost_function
        chosen = {id(m) for m in oc.minimum.minimizers}
        for k, p in enumerate(oc.landscape.points):
            if p.kind == "pole":
                c = None
            elif p.t == INF:
                v = cf.value(INF)
                c = [v, v]
            else:
                c = _iv(enclose(cf.numerator, cf.denominator, p.t, oc.minimum.bits))
            cert["critical_points"].append({"kind": p.kind, "cost": c, "_t": p.t})
            if id(p) in chosen:
                cert["minimizers"].append(k)
    if cameras is not None:
        tp = triangulated_point(cameras[0], cameras[1], oc)
        entry["point"] = None if tp.point is None else [_iv(c) for c in tp.point]
        entry["in_front"] = tp.in_front
    entry["corrected"] = [[_iv(c) for c in img] for img in oc.corrected]
    entry["t"] = _t(oc.t)  # last: the intervals are final once every enclosure above has refined them
    for p in cert["critical_points"]:
        p["t"] = _t(p.pop("_t"))
    return entry, cert


@question("optimal-triangulation", ("image_points", "F|cameras"),
          "The certified optimal triangulation of each correspondence (seed 002 §2:4.3, the Polynomial method): "
          "min d(u1, x1)^2 + d(u2, x2)^2 over x2^T F x1 = 0 as a rational interval, the number of local minima over "
          "the pencil, the optimal pencil parameter t, the corrected points, and with two cameras the "
          "triangulated point and its chirality; checked by an independent Fraction-only re-evaluation",
          optional=("cameras", "F"))
def _optimal_triangulation(inst):
    from ..estimation.triangulation import epipolar_pencil, image_point, optimal_correction
    from ..estimation.triangulation_certificate import check_answer
    from ..outcome import jsonable

    F, cams = instance_fundamental(inst)
    answers, certs, failures = [], [], []
    checked = True
    for k, corr in enumerate(inst["image_points"]):
        if len(corr) != 2:
            raise InputError(f"image_points[{k}]: a correspondence of two views has two image points, got "
                             f"{len(corr)}")
        u1, u2 = (image_point(corr[i], f"image_points[{k}][{i}]") for i in range(2))
        oc = optimal_correction(F, u1, u2)
        entry, cert = answer_entry(oc, cams)
        ok, reason = check_answer(jsonable(F), jsonable(u1), jsonable(u2), jsonable(entry), jsonable(cert))
        if not ok:
            failures.append({"correspondence": k, "reason": reason})
        checked = checked and ok
        answers.append(entry)
        certs.append(cert)
    extra = {"parameterisation": epipolar_pencil(F).describe()}
    if failures:
        extra["check_failures"] = failures
    return {"answer": answers, "certificate": certs, "checked": checked, "extra": extra}
