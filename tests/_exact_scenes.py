"""Exact correspondences of a random pair of integer cameras, shared by the 8-point tests."""

from __future__ import annotations

import random

from exactchiral.numbers import Vector
from exactchiral.tensors.instances import generic_cameras, world_point


def scene_pairs(seed: int, n: int, planar: bool = False, camera_height: int = 6, point_height: int = 9):
    """``((A, B), pairs)``: two generic integer cameras and n exact image pairs ``(A X, B X)`` of integer world
    points (``planar``: on the plane z = 0), neither image zero."""
    r = random.Random(seed)
    A, B = generic_cameras(r, 2, height=camera_height)
    pairs = []
    while len(pairs) < n:
        X = world_point(r, [A, B], height=point_height)
        if planar:
            X = Vector([X[0], X[1], 0, X[3] or 1])
        u, v = A.matrix @ X, B.matrix @ X
        if not (u.is_zero() or v.is_zero()):
            pairs.append((u, v))
    return (A, B), pairs
