"""Shared generators of the seed 002 Part V claim modules (registers no claim): generic rigs (all 4x4 minors of the
stacked cameras nonzero, recorded with the instance), and a point and a line seen in every view."""

from __future__ import annotations

from ....numbers import Vector
from ....tensors import is_generic
from ....tensors.instances import draw_int, generic_cameras, images, line_images, world_point
from ...base import Source


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _vec(src, n=3, h=9, nonzero_entries=False) -> Vector:
    while True:
        v = Vector([draw_int(src, -h, h) for _ in range(n)])
        if not v.is_zero() and (not nonzero_entries or all(x != 0 for x in v)):
            return v


def _rig(src, m: int) -> dict:
    cams = generic_cameras(src, m)
    return {"cameras": cams, "generic": is_generic(cams)}


def _point_and_line(src, cams) -> tuple:
    X, Y = world_point(src, cams), world_point(src, cams)
    return images(cams, X), line_images(cams, X, Y)



def gen_table(m: int):
    def gen(src):
        inst = _rig(src, m)
        us, ls = _point_and_line(src, inst["cameras"])
        inst.update(points=us, lines=ls)
        return inst
    return gen


def gen_correspondence(m: int):
    """A generator of m generic cameras and the images ("points") of one world point."""
    def gen(src):
        inst = _rig(src, m)
        inst["points"] = images(inst["cameras"], world_point(src, inst["cameras"]))
        return inst
    return gen


def generic_rig(inst) -> bool:
    """The hypothesis "generic cameras": every 4x4 minor of the stacked camera matrices is nonzero."""
    return is_generic(inst["cameras"])
