"""Seed 002 Part VI's question: the focal lengths of two pinhole cameras from F (§6:5), exactly."""

from __future__ import annotations

from ..errors import InputError
from ..geometry import Camera
from . import question


def _fundamental(inst):
    """F of the instance (Hartley-Mundy convention u2^T F u1 = 0) and where it came from."""
    from ..tensors import fundamental_matrix

    if "F" in inst:
        return inst["F"], "F"
    cams = inst["cameras"]
    i, j = inst.get("pair", (0, 1))
    if len(cams) < 2:
        raise InputError("cameras: the focal-lengths question needs two cameras (or the key F)")
    if "pair" not in inst and len(cams) != 2:
        raise InputError(f"cameras: {len(cams)} cameras given; say which two with pair [i, j] (or give F)")
    try:
        A, B = Camera(cams[i]), Camera(cams[j])
    except InputError as e:
        raise InputError(f"cameras: {e}") from None
    F = fundamental_matrix(A, B)
    if F.is_zero():
        raise InputError(f"cameras[{i}], cameras[{j}]: the two cameras have the same centre, so F = 0")
    return F, f"cameras[{i}], cameras[{j}]"


def _principal_points(inst) -> tuple:
    if "principal_points" not in inst:
        return (0, 0), (0, 0)
    pp = inst["principal_points"]
    if len(pp) != 2:
        raise InputError(f"principal_points: expected one principal point per view (2), got {len(pp)}")
    for k, p in enumerate(pp):
        if p[2] == 0:
            raise InputError(f"principal_points[{k}]: a principal point is a finite image point (w != 0)")
    return pp[0], pp[1]


@question("focal-lengths", ("F|cameras",),
          "Focal lengths f1, f2 of two pinhole cameras (zero skew, square pixels, known principal points) from F, "
          "seed 002 §6:5 (6.13)-(6.14), exactly: f^2 as rationals, isolating intervals of f, the failure cases "
          "explained; checked by the Kruppa equations with the recovered K",
          optional=("principal_points", "pair"))
def _focal_lengths(inst):
    from ..calibration.focal_lengths import (focal_lengths, focal_lengths_by_kruppa, kruppa_confirms,
                                             sqrt_interval)

    F, source = _fundamental(inst)
    if F.rank() != 2:
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    p1, p2 = _principal_points(inst)
    r = focal_lengths(F, p1, p2)
    answer = {"f1_squared": r.f1_squared, "f2_squared": r.f2_squared,
              "f1": sqrt_interval(r.f1_squared) if r.f1_squared is not None else None,
              "f2": sqrt_interval(r.f2_squared) if r.f2_squared is not None else None,
              "degenerate": r.degenerate}
    independent = focal_lengths_by_kruppa(F, p1, p2)
    checked = False
    if r.f1_squared is not None and r.f2_squared is not None:
        checked = independent == (r.f1_squared, r.f2_squared) and kruppa_confirms(F, r.f1_squared, r.f2_squared,
                                                                                  p1, p2)
    elif r.degenerate is not None:
        # a failure is re-checked too: no unique positive solution of the Kruppa equations exists
        checked = independent is None or independent[0] <= 0 or independent[1] <= 0
    witness = {"abcd": list(r.abcd) if r.abcd else None, "epipoles": list(r.epipoles) if r.epipoles else None,
               "rho_squared": list(r.rho_squared) if r.rho_squared else None, "F_from": source,
               "kruppa_linear_solution": list(independent) if independent is not None else None}
    if r.notes:
        witness["notes"] = r.notes
    return {"answer": answer, "witness": witness, "checked": checked}
