"""A structure-from-motion model held in numpy arrays (no Python object per observation), with its exact values.

Every reader (:mod:`.colmap`, :mod:`.bundler`, :mod:`.nvm`) returns an :class:`SfMModel`: images (ids as in the
files, names, exact pose parameters), points (ids, float64 coordinates, and the exact values: a binary double
is its own value, a decimal in a text file the decimal as written), and the observations as two index arrays.

**Poses, one convention.**  Each format's pose is turned into an exact camera [G | t] (up to a positive factor)
with the SfM meaning "X is in front of image i iff (G X + t)_3 > 0":

* COLMAP (world-to-camera quaternion q = (qw, qx, qy, qz), Hamilton, and t; x_cam = R X + t, in front iff
  z_cam > 0): a quaternion that is not exactly unit is the rotation of its normalisation, R = R~(q) / |q|^2 with
  R~(q) the homogeneous quadratic form of :func:`rotation_numerator`, so [G | t] = [R~(q) | |q|^2 t] and the depth
  sign is that of (R~(q) X)_3 + |q|^2 t_3, exact in rationals; det G = |q|^6 > 0.
* Bundler (x_cam = R X + t, the camera looks down -z: in front iff (R X + t)_z < 0): [G | t] = D [R | t] with
  D = diag(1, -1, -1) (the 180-degree turn about x that makes the viewing direction +z); det G = det R.
* NVM (VisualSFM: focal length, quaternion WXYZ and the camera *centre* C, x_cam = R (X - C), in front iff
  z_cam > 0): [G | t] = [R~(q) | -R~(q) C].

The depth form of image i is l_i = (G_3, t_3) (the third row): in front iff l_i^T (X, 1) > 0, behind iff < 0, on
the principal plane iff = 0.  When det G > 0 (COLMAP and NVM always; Bundler when R is a proper rotation) this is
seed 000's depth sign of the camera [G | t] (sign(det G) (A q)_3 q_4 > 0): the SfM reading and the paper's agree.

**The float evaluation** (:meth:`SfMModel.float_front_signs`) is what COLMAP / OpenCV code does in float64:
normalise q, build R from the unit-quaternion formula, z = R_3 X + t_3 (NVM: R_3 (X - C)); Bundler z = R_3 X + t_3
with the -z convention.  Its signs are compared with the exact ones by the audit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable

import numpy as np

from ..errors import InputError

__all__ = ["ModelError", "SfMModel", "rotation_numerator", "unit_quaternion_rotation", "POSE_KINDS"]

#: pose parameterisations: "colmap" (q, t), "bundler" (R, t), "nvm" (q, C)
POSE_KINDS = ("colmap", "bundler", "nvm")


class ModelError(InputError):
    """A model file is unreadable or inconsistent; the message names the file and the line (text) or the byte
    offset and record (binary)."""


def rotation_numerator(q) -> list:
    """R~(q) for q = (w, x, y, z) (Hamilton, scalar first): the 3x3 matrix of quadratic forms with
    R~(q) = |q|^2 R(q / |q|) (R the rotation of a unit quaternion), exact for exact q."""
    w, x, y, z = q
    return [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]


def unit_quaternion_rotation(q: np.ndarray) -> np.ndarray:
    """R for float64 quaternions q (m, 4), normalised in float first (Eigen's ``normalized()`` then
    ``toRotationMatrix()``, as COLMAP does): (m, 3, 3)."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    R = np.empty((len(q), 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - w * z)
    R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y)
    R[:, 2, 1] = 2 * (y * z + w * x)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


@dataclass
class SfMModel:
    """A reconstruction: ``m`` images, ``n`` points, ``N`` observations.

    ``image_ids`` (m,) int64 and ``point_ids`` (n,) int64 are the ids of the files (Bundler / NVM: 0-based
    order).  ``pose_kind`` in :data:`POSE_KINDS`; ``pose_params`` (m, 7) or (m, 12) float64 (COLMAP: qw qx qy qz
    tx ty tz; NVM: qw qx qy qz cx cy cz; Bundler: R row-major then t) and ``exact_pose`` a function i -> the same
    parameters as Fractions (text: the decimals as written).  ``xyz`` (n, 3) float64; ``exact_xyz`` None when
    the doubles are exact (binary files), else a function k -> three Fractions.  ``obs_image``, ``obs_point``
    (N,) int indices into the images and points.  ``intrinsics`` (m, 4) float64 (fx, fy, cx, cy; NaN when the
    format has none), ``camera_models`` names per image (COLMAP) or the format's one model."""

    format: str
    source: str
    pose_kind: str
    image_ids: np.ndarray
    image_names: list
    pose_params: np.ndarray
    exact_pose: Callable
    point_ids: np.ndarray
    xyz: np.ndarray
    exact_xyz: Callable | None
    obs_image: np.ndarray
    obs_point: np.ndarray
    intrinsics: np.ndarray | None = None
    camera_models: list = field(default_factory=list)
    notes: list = field(default_factory=list)

    @property
    def m(self) -> int:
        return len(self.image_ids)

    @property
    def n(self) -> int:
        return len(self.point_ids)

    @property
    def N(self) -> int:
        return len(self.obs_image)

    # --- exact poses ------------------------------------------------------------------------------------------

    def camera(self, i: int) -> tuple:
        """(G, t): the exact camera [G | t] of image i (module docstring), G as 3 rows of 3 Fractions."""
        p = self.exact_pose(i)
        if self.pose_kind == "colmap":
            q, t = p[:4], p[4:7]
            G = rotation_numerator(q)
            s = sum(x * x for x in q)
            return G, [s * x for x in t]
        if self.pose_kind == "nvm":
            q, C = p[:4], p[4:7]
            G = rotation_numerator(q)
            return G, [-sum(g * c for g, c in zip(row, C)) for row in G]
        R = [list(p[0:3]), list(p[3:6]), list(p[6:9])]
        t = list(p[9:12])
        return [R[0], [-x for x in R[1]], [-x for x in R[2]]], [t[0], -t[1], -t[2]]

    def depth_form(self, i: int) -> tuple:
        """l_i = (G_3, t_3): X is in front of image i iff l_i^T (X, 1) > 0 (exact)."""
        G, t = self.camera(i)
        return (*G[2], t[2])

    def depth_forms(self) -> list:
        return [self.depth_form(i) for i in range(self.m)]

    def camera_matrix(self, i: int) -> list:
        """The exact 3x4 matrix [G | t] (rows of Fractions)."""
        G, t = self.camera(i)
        return [list(G[r]) + [t[r]] for r in range(3)]

    def det_G(self, i: int) -> Fraction:
        (a, b, c), (d, e, f), (g, h, k) = self.camera(i)[0]
        return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)

    def rotation(self, i: int):
        """The exact rotation R_i of image i when the pose has one (COLMAP / NVM: R~(q) / |q|^2, exactly a
        rotation; Bundler: R as written, if it is exactly orthogonal with det 1), else None; with the exact t."""
        p = self.exact_pose(i)
        if self.pose_kind in ("colmap", "nvm"):
            q = p[:4]
            s = sum(x * x for x in q)
            R = [[x / s for x in row] for row in rotation_numerator(q)]
            if self.pose_kind == "colmap":
                return R, list(p[4:7])
            return R, [-sum(r * c for r, c in zip(row, p[4:7])) for row in R]
        G, t = self.camera(i)
        ok = all(sum(G[a][k] * G[b][k] for k in range(3)) == (1 if a == b else 0) for a in range(3) for b in range(3))
        return (G, t) if ok and self.det_G(i) == 1 else None

    def exact_point(self, k: int) -> tuple:
        """(X, Y, Z, 1) of point k, exact."""
        if self.exact_xyz is None:
            return (*(Fraction(float(v)) for v in self.xyz[k]), Fraction(1))
        return (*self.exact_xyz(k), Fraction(1))

    def point_tracks(self) -> tuple:
        """(order, start): the observations sorted by point (stable), and where each point's run starts (n + 1)."""
        order = np.argsort(self.obs_point, kind="stable")
        start = np.concatenate([[0], np.cumsum(np.bincount(self.obs_point, minlength=self.n))])
        return order, start

    # --- what float code computes ------------------------------------------------------------------------------

    def float_front_signs(self, chunk: int = 1 << 21) -> np.ndarray:
        """The in-front signs (+1 front, -1 behind, 0 on the plane) that plain float64 code computes: (N,) int8."""
        P = self.pose_params
        if self.pose_kind in ("colmap", "nvm"):
            R3 = unit_quaternion_rotation(P[:, :4])[:, 2, :]
            c = P[:, 4:7]
        else:
            R3 = P[:, 6:9]
            t3 = P[:, 11]
        out = np.empty(self.N, dtype=np.int8)
        for lo in range(0, self.N, chunk):
            i = self.obs_image[lo:lo + chunk]
            X = self.xyz[self.obs_point[lo:lo + chunk]]
            r = R3[i]
            if self.pose_kind == "colmap":
                z = r[:, 0] * X[:, 0] + r[:, 1] * X[:, 1] + r[:, 2] * X[:, 2] + c[i, 2]
            elif self.pose_kind == "nvm":
                d = X - c[i]
                z = r[:, 0] * d[:, 0] + r[:, 1] * d[:, 1] + r[:, 2] * d[:, 2]
            else:
                z = -(r[:, 0] * X[:, 0] + r[:, 1] * X[:, 1] + r[:, 2] * X[:, 2] + t3[i])
            out[lo:lo + chunk] = np.sign(z)
        return out


def model_from_arrays(pose_kind: str, pose_params, xyz, obs_image, obs_point, image_ids=None, point_ids=None,
                      names=None, fmt: str = "arrays") -> SfMModel:
    """A model from float64 arrays whose doubles are the exact values (synthetic models, tests, benchmarks)."""
    if pose_kind not in POSE_KINDS:
        raise ValueError(f"pose_kind must be one of {POSE_KINDS}")
    P = np.ascontiguousarray(pose_params, dtype=np.float64)
    X = np.ascontiguousarray(xyz, dtype=np.float64)
    m, n = len(P), len(X)
    ids = np.arange(1, m + 1, dtype=np.int64) if image_ids is None else np.asarray(image_ids, dtype=np.int64)
    pids = np.arange(1, n + 1, dtype=np.int64) if point_ids is None else np.asarray(point_ids, dtype=np.int64)
    return SfMModel(fmt, fmt, pose_kind, ids, list(names) if names is not None else [f"img{i:05d}.jpg" for i in
                    range(m)], P, lambda i: [Fraction(float(x)) for x in P[i]], pids, X, None,
                    np.asarray(obs_image, dtype=np.int64), np.asarray(obs_point, dtype=np.int64),
                    np.full((m, 4), np.nan), [pose_kind] * m, [])
