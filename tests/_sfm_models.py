"""Small SfM models with exact values for the sfm / audit tests, written in each format.

The central one (:func:`plane_scene`): camera 1 has the non-unit quaternion q = (2, 1, 0, 0) (|q|^2 = 5; the
rotation of q/|q| about the x axis) and t = 0, so its depth form is l = (0, 4, 3, 0) / 5-scaled: point
(0, 3, -4) lies *exactly* on its principal plane (4*3 + 3*(-4) = 0), and the doubles next to 3 put a point one ulp
in front of or behind it.  Camera 2 (identity, t = (0, 0, 10)) sees everything in front; camera 3 is camera 2
turned by 180 degrees about y (q = (0, 0, 1, 0)), so a point in front of camera 2 near the axis is behind it.
"""

from __future__ import annotations

from fractions import Fraction as Fr

import numpy as np

from exactchiral.sfm.model import SfMModel

ULP_UP = float(np.nextafter(3.0, 4.0))    # 3 + 2^-51: Y one ulp above the plane
ULP_DOWN = float(np.nextafter(3.0, 2.0))  # 3 - 2^-51


def exact_model(pose_kind, poses, points, tracks, fmt="test", image_ids=None, point_ids=None) -> SfMModel:
    """A model from exact poses / points (Fractions or ints); the float arrays are their nearest doubles;
    ``tracks``: per point the list of image indices that observe it."""
    poses = [[Fr(x) for x in p] for p in poses]
    points = [[Fr(x) for x in p] for p in points]
    P = np.array([[float(x) for x in p] for p in poses])
    X = np.array([[float(x) for x in p] for p in points]).reshape(-1, 3)
    oi = np.array([i for tr in tracks for i in tr], dtype=np.int64)
    op = np.array([k for k, tr in enumerate(tracks) for _ in tr], dtype=np.int64)
    m, n = len(poses), len(points)
    ids = np.arange(1, m + 1, dtype=np.int64) if image_ids is None else np.array(image_ids, dtype=np.int64)
    pids = np.arange(1, n + 1, dtype=np.int64) if point_ids is None else np.array(point_ids, dtype=np.int64)
    exact_x = None if all(Fr(float(v)) == v for p in points for v in p) else (lambda k: points[k])
    return SfMModel(fmt, fmt, pose_kind, ids, [f"im{i}.jpg" for i in range(m)], P, lambda i: poses[i], pids, X,
                    exact_x, oi, op, np.full((m, 4), np.nan), [pose_kind] * m, [])


def plane_scene():
    """COLMAP poses (qw qx qy qz tx ty tz); points; tracks; the expected signs per (point, image index)."""
    poses = [[2, 1, 0, 0, 0, 0, 0],          # non-unit q: depth numerator 4Y + 3Z (times |q|^2 = 5 on t)
             [1, 0, 0, 0, 0, 0, 10],         # identity, camera at z = -10
             [0, 0, 1, 0, 0, 0, 10]]         # turned about y: z_cam = -Z + 10
    points = [[0, 3, -4],                    # on camera 1's plane exactly
              [0, ULP_UP, -4],               # one ulp in front of camera 1
              [0, ULP_DOWN, -4],             # one ulp behind camera 1
              [1, 2, 30],                    # behind camera 3 only (z_cam3 = -20)
              [Fr(1, 4), Fr(1, 2), 1]]       # in front of all three
    tracks = [[0, 1, 2], [0, 1, 2], [0, 1, 2], [0, 1, 2], [0, 1, 2]]
    expected = {(0, 0): 0, (1, 0): 1, (2, 0): -1, (3, 2): -1}
    return poses, points, tracks, expected


def expected_sign(pose, point) -> int:
    """Independent exact depth sign for a COLMAP pose: R = R~(q)/|q|^2 built entry by entry."""
    w, x, y, z = (Fr(v) for v in pose[:4])
    n = w * w + x * x + y * y + z * z
    r3 = [2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n]
    v = sum(a * Fr(b) for a, b in zip(r3, point)) + Fr(pose[6])
    return (v > 0) - (v < 0)


def rotation_of(pose) -> list:
    """R = R~(q) / |q|^2 of a COLMAP pose, exact."""
    w, x, y, z = (Fr(v) for v in pose[:4])
    n = w * w + x * x + y * y + z * z
    R = [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]
    return [[v / n for v in row] for row in R]


def as_bundler(pose) -> list:
    """The same camera in Bundler's convention (looks down -z): R_b = D R, t_b = D t, D = diag(1, -1, -1)."""
    R = rotation_of(pose)
    t = [Fr(v) for v in pose[4:7]]
    D = (1, -1, -1)
    return [D[r] * R[r][c] for r in range(3) for c in range(3)] + [D[r] * t[r] for r in range(3)]


def as_nvm(pose) -> list:
    """The same camera in NVM's convention: q and the centre C = -R^T t."""
    R = rotation_of(pose)
    t = [Fr(v) for v in pose[4:7]]
    C = [-sum(R[r][c] * t[r] for r in range(3)) for c in range(3)]
    return [Fr(v) for v in pose[:4]] + C


def mirrored(poses, points):
    """The image under H_2 = diag(1, 1, 1, -1) (seed 000 (58)): cameras [R | -t], points -X: every sign flips."""
    return ([list(p[:4]) + [-Fr(v) for v in p[4:7]] for p in poses], [[-Fr(v) for v in X] for X in points])


#: seed 000 Example 3 with A_2 corrected (ERRATA E2) as an SfM model, scaled by 6 (a positive similarity): the
#: rotations are quaternions (1, 0, -1, 0), (1, 1, 0, 0), (1, 0, 0, 0); signed, but no homography makes it chiral
EXAMPLE_3_POSES = [[1, 0, -1, 0, -6, 6, 0], [1, 1, 0, 0, -6, 6, 0], [1, 0, 0, 0, 6, -6, 0]]
EXAMPLE_3_POINTS = [[-1, -1, -2], [1, 1, 2]]
