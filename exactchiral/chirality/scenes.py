"""Generators of scenes and reconstructions for the chirality claims (sources as in :mod:`exactchiral.generate`).

* :func:`point_in_front` — a finite point with positive depth in every camera;
* :func:`reconstruction_from_scene` — a chiral scene seen through a random projective frame: (A H0^{-1}, H0 Q)
  with random representatives of the points (random signs) and random camera scalings (det G of both signs);
  always projectively equivalent to a chiral reconstruction;
* :func:`signed_reconstruction` — cameras, a sign pattern sigma drawn first, then points with
  sign(n_i^T q_k) = sigma_i (sampled around an exact witness of the open cone {sigma_i n_i^T q > 0});
* :func:`random_reconstruction` — random points off the principal planes (usually neither signed nor chiral).
"""

from __future__ import annotations

from flint import fmpq

from .. import generate as gen
from ..cones import feasible
from ..geometry import Arrangement
from ..numbers import Vector
from .domain import forms
from .reconstruction import Reconstruction

__all__ = ["point_in_front", "reconstruction_from_scene", "signed_reconstruction", "random_reconstruction",
           "frame_change"]


def point_in_front(src, arr: Arrangement, x: Vector, height: int = 6) -> Vector:
    """A finite point x + t d (x in front of every camera) with t half the distance to the first crossing of a
    principal plane or of L_inf along d (so still in front of every camera)."""
    fs = [l for _, l in forms(arr)]
    d = gen.integer_vector(src, 4, height)
    d = Vector(list(d[0:3]) + [0])
    ts = [l.dot(x) / -l.dot(d) for l in fs if l.dot(d) < 0]
    t = min(ts) / 2 if ts else fmpq(src.integer(1, 4))
    return x + d * t


def frame_change(src, points, cameras, height: int = 4):
    """A random homography H0 keeping every camera finite (h0^T c_i != 0) and every point finite
    (h0^T q_k != 0)."""
    for _ in range(gen.RETRIES):
        H = gen.homography(src, height=height, det_sign=src.choice((1, -1)))
        h = H.row(3)
        if all(h.dot(c) != 0 for c in cameras.centers) and all(h.dot(q) != 0 for q in points):
            return H
    raise gen.GenerationFailed("no admissible frame change")


def reconstruction_from_scene(src, m: int = 3, n: int = 5, kind: str = "generic", height: int = 6
                              ) -> Reconstruction:
    """A chiral scene (cameras facing a common point, n points in front) seen in a random projective frame,
    with random point signs and random camera scales."""
    arr, x = gen.facing(src, gen.arrangement(src, m=m, kind=kind, height=height), height=height)
    pts = [point_in_front(src, arr, x, height) for _ in range(n)]
    H0 = frame_change(src, pts, arr)
    cams = [A.transformed(H0).scaled(src.choice((-3, -2, -1, 1, 2, 3))) for A in arr]
    qs = [(H0 @ q) * src.choice((-2, -1, 1, 3)) for q in pts]
    return Reconstruction(Arrangement(cams), qs)


def signed_reconstruction(src, m: int = 3, n: int = 5, kind: str = "generic", height: int = 6,
                          sigma=None) -> Reconstruction:
    """Cameras, then a sign pattern sigma (given or drawn), then n points with sign(n_i^T q_k) = sigma_i, by
    rejection: each try is a small integer point (entries in [-3, 3]) or a point around an exact witness y of
    {sigma_i n_i^T q > 0} (GenerationFailed if that cone is empty)."""
    for _ in range(50):
        arr = gen.arrangement(src, m=m, kind=kind, height=height)
        sig = list(sigma) if sigma is not None else [src.choice((1, -1)) for _ in range(m)]
        rows = [list(n_i * s) for n_i, s in zip(arr.rays, sig)]
        res = feasible(strict=rows, n=4)
        if not res.feasible:
            continue
        y = res.witness.primitive()
        pts = []
        for _ in range(20 * n):
            if src.integer(0, 1) == 0:  # a small point when the cone admits one (0: shrinking prefers it)
                q = gen.integer_vector(src, 4, 3)
            else:
                q = y * src.integer(1, 4) * 8 + gen.integer_vector(src, 4, height, nonzero=False)
            if all(s * n_i.dot(q) > 0 for n_i, s in zip(arr.rays, sig)) and not q.is_zero():
                pts.append(q)
                if len(pts) == n:
                    return Reconstruction(arr, pts)
    raise gen.GenerationFailed("no signed reconstruction with this sign pattern")


def random_reconstruction(src, m: int = 3, n: int = 5, kind: str = "generic", height: int = 6
                          ) -> Reconstruction:
    """Random cameras and random points (off every principal plane)."""
    arr = gen.arrangement(src, m=m, kind=kind, height=height)
    pts = []
    while len(pts) < n:
        q = gen.integer_vector(src, 4, height)
        if all(A.principal_plane.dot(q) != 0 for A in arr):
            pts.append(q)
    return Reconstruction(arr, pts)
