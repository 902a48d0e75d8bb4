"""Conversions between exactchiral's exact objects and OpenCV's float shapes (the glue a property test needs).

OpenCV (``cv2``) conventions, as used by ``triangulatePoints``, ``recoverPose``, ``correctMatches``,
``findFundamentalMat`` and ``findEssentialMat``:

* image points are affine (x, y) float arrays of shape **N x 2**, **2 x N** (``triangulatePoints``,
  ``correctMatches`` accept it) or **N x 1 x 2** (what ``correctMatches`` returns, the "vector of Point2d" form);
* a camera is ``P = K [R | t]`` (x_cam = R X + t), 3 x 4; ``triangulatePoints`` returns homogeneous points as a
  **4 x N** array;
* ``findFundamentalMat`` returns F with ``x2^T F x1 = 0`` — the Hartley–Mundy convention of this package, so F
  needs no transposition; ``recoverPose`` takes E = [t]_x R with the same convention (x2^T E x1 = 0 in normalised
  coordinates) and returns (R, t) with ||t|| = 1.

Everything read *from* a float is read exactly (every double is the rational it denotes,
:func:`exactchiral.numbers.to_rational`; NaN and infinities are refused).  Everything written *to* OpenCV is the
nearest double of the exact value (``require_exact=True`` refuses a value that is not a double exactly).

Contents: :func:`as_image_array` (any of the three shapes to N x 2), :func:`exact_image_points` (to exact
homogeneous 3-vectors), :func:`to_cv_image_points` (exact points to any of the three shapes),
:func:`project_to_cv` (the images of space points in one camera), :func:`correspondences`;
:func:`exact_points_3d` (N x 3 or N x 4 rows), :func:`exact_homogeneous_columns` (4 x N), :func:`to_cv_points_3d`;
:func:`essential_matrix` ([t]_x R, exact); :func:`camera_from_pose` ((R, t) or (K, R, t) to a
:class:`~exactchiral.geometry.Camera`), :func:`pose_from_camera`, :func:`to_cv_pose`, :func:`to_cv_matrix`,
:func:`camera_from_cv`; :func:`snap_rotation` and :func:`snap_pose` (a float rotation or pose snapped to the
nearest exact candidate of a decision, e.g. the four of :func:`exactchiral.chirality.poses.four_pose_candidates`,
with the distance reported).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import sqrt

import numpy as np

from .errors import CameraError, InputError, ShapeError
from .geometry import Camera, as_camera
from .numbers import Matrix, Vector, as_matrix, as_vector, hstack, to_rational
from .tensors import skew

__all__ = ["LAYOUTS", "as_image_array", "exact_image_points", "to_cv_image_points", "project_to_cv",
           "correspondences", "exact_points_3d", "exact_homogeneous_columns", "to_cv_points_3d", "essential_matrix",
           "camera_from_pose", "pose_from_camera", "to_cv_pose", "to_cv_matrix", "camera_from_cv", "Snap",
           "snap_rotation", "PoseSnap", "snap_pose", "nearest_double"]

#: the image point layouts OpenCV uses
LAYOUTS = ("Nx2", "2xN", "Nx1x2")


# ---------------------------------------------------------------------------------------------------------------
# numbers
# ---------------------------------------------------------------------------------------------------------------

def nearest_double(x, require_exact: bool = False, what: str = "value") -> float:
    """The double nearest to the exact rational x (correctly rounded); with ``require_exact`` an InputError unless
    x is a double exactly."""
    q = to_rational(x)
    f = Fraction(int(q.p), int(q.q))
    d = float(f)
    if require_exact and Fraction(d) != f:
        raise InputError(f"{what} {f} is not exactly representable as a double (nearest: {d!r})")
    return d


def _float_array(a, what: str, finite: bool = True) -> np.ndarray:
    arr = np.asarray(a)
    if arr.dtype.kind not in "fiu":
        raise ShapeError(f"{what} must be a numeric array, got dtype {arr.dtype}")
    if finite and arr.dtype.kind == "f" and not np.all(np.isfinite(arr)):
        raise InputError(f"{what} contains NaN or infinity")
    return arr


# ---------------------------------------------------------------------------------------------------------------
# image points
# ---------------------------------------------------------------------------------------------------------------

def as_image_array(a, layout: str | None = None) -> np.ndarray:
    """OpenCV image points in any of :data:`LAYOUTS` as an N x 2 array (same dtype, no rounding).  Without
    ``layout`` the shape decides; a 2 x 2 array (both N x 2 and 2 x N) is read as N x 2, OpenCV's usual layout —
    pass ``layout="2xN"`` for two points as columns.  Values are not inspected (NaN passes: it is a reshape)."""
    arr = _float_array(a, "image points", finite=False)
    if layout is not None and layout not in LAYOUTS:
        raise InputError(f"layout must be one of {LAYOUTS}, got {layout!r}")
    if arr.ndim == 3:
        if arr.shape[1:] != (1, 2) or layout not in (None, "Nx1x2"):
            raise ShapeError(f"image points of shape {arr.shape} are not N x 1 x 2")
        return arr.reshape(-1, 2)
    if arr.ndim != 2 or 2 not in arr.shape:
        raise ShapeError(f"image points must be N x 2, 2 x N or N x 1 x 2, got shape {arr.shape}")
    if layout == "2xN" or (layout is None and arr.shape[1] != 2):
        if arr.shape[0] != 2:
            raise ShapeError(f"image points of shape {arr.shape} are not 2 x N")
        return arr.T
    if arr.shape[1] != 2:
        raise ShapeError(f"image points of shape {arr.shape} are not N x 2")
    return arr


def exact_image_points(a, layout: str | None = None) -> list:
    """OpenCV image points (any of :data:`LAYOUTS`) as exact homogeneous 3-vectors (x, y, 1), each double read
    exactly."""
    return [Vector([to_rational(x), to_rational(y), 1])
            for x, y in as_image_array(_float_array(a, "image points"), layout).tolist()]


def _affine(u, what: str) -> tuple:
    v = as_vector(u)
    if len(v) == 2:
        return v[0], v[1]
    if len(v) != 3:
        raise ShapeError(f"{what} must be an affine 2-vector or a homogeneous 3-vector, got length {len(v)}")
    if v[2] == 0:
        raise InputError(f"{what} is a point at infinity (w = 0): it has no affine (x, y) for OpenCV")
    return v[0] / v[2], v[1] / v[2]


def to_cv_image_points(points, layout: str = "Nx2", require_exact: bool = False) -> np.ndarray:
    """Exact image points (homogeneous 3-vectors with w != 0, or affine 2-vectors) as a float64 array in
    ``layout`` (nearest doubles; ``require_exact``: refuse one that is not a double exactly)."""
    if layout not in LAYOUTS:
        raise InputError(f"layout must be one of {LAYOUTS}, got {layout!r}")
    rows = []
    for k, u in enumerate(points):
        x, y = _affine(u, f"image point {k}")
        rows.append([nearest_double(x, require_exact, f"image point {k}: x ="),
                     nearest_double(y, require_exact, f"image point {k}: y =")])
    arr = np.array(rows, dtype=np.float64).reshape(-1, 2)
    if layout == "2xN":
        return np.ascontiguousarray(arr.T)
    if layout == "Nx1x2":
        return arr.reshape(-1, 1, 2)
    return arr


def project_to_cv(camera, points, layout: str = "Nx2", require_exact: bool = False) -> np.ndarray:
    """The images A q of exact space points in one camera, as an OpenCV array in ``layout`` (nearest doubles;
    ``require_exact``: refuse an image coordinate that is not a double, e.g. for scenes drawn with
    ``exact_doubles=True``, where what OpenCV receives is then exactly the scene)."""
    A = as_camera(camera)
    return to_cv_image_points([A.project(q) for q in points], layout, require_exact)


def correspondences(pts1, pts2, layout: str | None = None) -> list:
    """Two OpenCV point arrays (the same layout) as the exact correspondences ``[u1, u2]`` that
    :func:`exactchiral.chirality.poses.four_pose_candidates` and the joint image decisions take."""
    a, b = exact_image_points(pts1, layout), exact_image_points(pts2, layout)
    if len(a) != len(b):
        raise ShapeError(f"the two point arrays have {len(a)} and {len(b)} points")
    return [[u, v] for u, v in zip(a, b)]


# ---------------------------------------------------------------------------------------------------------------
# space points
# ---------------------------------------------------------------------------------------------------------------

def exact_points_3d(a) -> list:
    """Space points given as rows — N x 3 (affine, w = 1) or N x 4 (homogeneous) — as exact homogeneous
    4-vectors, each double read exactly.  (The 4 x N columns of ``triangulatePoints``:
    :func:`exact_homogeneous_columns`.)"""
    arr = _float_array(a, "space points")
    if arr.ndim != 2 or arr.shape[1] not in (3, 4):
        raise ShapeError(f"space points must be N x 3 or N x 4 rows, got shape {arr.shape}")
    if arr.shape[1] == 3:
        return [Vector([to_rational(x) for x in row] + [1]) for row in arr.tolist()]
    out = [Vector([to_rational(x) for x in row]) for row in arr.tolist()]
    for k, q in enumerate(out):
        if q.is_zero():
            raise InputError(f"space point {k} is the zero vector, not a point of P^3")
    return out


def exact_homogeneous_columns(H) -> list:
    """The 4 x N array of homogeneous columns that ``triangulatePoints`` returns, as exact 4-vectors."""
    arr = _float_array(H, "homogeneous points")
    if arr.ndim != 2 or arr.shape[0] != 4:
        raise ShapeError(f"homogeneous points as columns must be 4 x N, got shape {arr.shape}")
    return exact_points_3d(np.ascontiguousarray(arr.T))


def to_cv_points_3d(points, require_exact: bool = False) -> np.ndarray:
    """Finite exact points (homogeneous 4-vectors with w != 0, or 3-vectors) as an N x 3 float64 array."""
    rows = []
    for k, q in enumerate(points):
        v = as_vector(q)
        if len(v) == 4:
            if v[3] == 0:
                raise InputError(f"space point {k} is at infinity (w = 0): it has no affine (x, y, z)")
            v = v[0:3] / v[3]
        if len(v) != 3:
            raise ShapeError(f"space point {k} must be a 3-vector or a homogeneous 4-vector, got length {len(v)}")
        rows.append([nearest_double(x, require_exact, f"space point {k}:") for x in v])
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


# ---------------------------------------------------------------------------------------------------------------
# matrices, poses and cameras
# ---------------------------------------------------------------------------------------------------------------

def _exact_matrix(M, shape: tuple, what: str) -> Matrix:
    if isinstance(M, np.ndarray):
        M = _float_array(M, what)
        if M.shape != shape and M.size == shape[0] * shape[1] and shape[1] == 1:
            M = M.reshape(shape)
        if M.shape != shape:
            raise ShapeError(f"{what} must be {shape[0]} x {shape[1]}, got shape {M.shape}")
        M = M.tolist()
    return as_matrix(M, shape=shape)


def _exact_t(t) -> Vector:
    if isinstance(t, np.ndarray):
        t = _float_array(t, "t").reshape(-1).tolist()
    v = as_vector(t)
    if len(v) != 3:
        raise ShapeError(f"t must be a 3-vector (or 3 x 1), got length {len(v)}")
    return v


def essential_matrix(R, t) -> Matrix:
    """E = [t]_x R (exact; floats read exactly): x2^T E x1 = 0 for the normalised images x1 ~ X, x2 ~ R X + t of
    every space point X (OpenCV's convention, and the Hartley–Mundy one of this package)."""
    return skew(_exact_t(t)) @ _exact_matrix(R, (3, 3), "R")


def camera_from_pose(R, t, K=None) -> Camera:
    """The camera K [R | t] (K = I when None) from exact or float (read exactly) R (3 x 3), t (3, or 3 x 1) and
    K (3 x 3): OpenCV's projection matrix.  R need not be a rotation (a float R never is exactly)."""
    A = hstack([_exact_matrix(R, (3, 3), "R"), _exact_t(t)])
    if K is not None:
        A = _exact_matrix(K, (3, 3), "K") @ A
    return Camera(A)


def pose_from_camera(A, K=None) -> tuple:
    """(R, t) with A = K [R | t] exactly (K = I when None), R in SO(3) exactly; a CameraError otherwise (a
    Euclidean camera with another scale or sign, or a wrong K)."""
    from .chirality.euclidean import is_rotation

    M = as_camera(A).matrix
    if K is not None:
        M = _exact_matrix(K, (3, 3), "K").inverse() @ M
    R, t = M[:, 0:3], M.col(3)
    if not is_rotation(R):
        raise CameraError("the camera is not K [R | t] with R in SO(3) exactly (R R^T = I, det R = 1)")
    return R, t


def to_cv_matrix(M) -> np.ndarray:
    """An exact matrix (or Camera) as a float64 array of nearest doubles."""
    if isinstance(M, Camera):
        M = M.matrix
    return as_matrix(M).to_numpy()


def to_cv_pose(A, K=None) -> tuple:
    """(R, t) of :func:`pose_from_camera` as float64 arrays: R 3 x 3, t 3 x 1 (OpenCV's shapes)."""
    R, t = pose_from_camera(A, K)
    return R.to_numpy(), t.to_numpy().reshape(3, 1)


def camera_from_cv(P) -> Camera:
    """An OpenCV 3 x 4 projection matrix, read exactly."""
    return Camera(_exact_matrix(P, (3, 4), "P"))


# ---------------------------------------------------------------------------------------------------------------
# snapping float answers to the exact candidates of a decision
# ---------------------------------------------------------------------------------------------------------------

@dataclass
class Snap:
    """``index`` of the nearest candidate, the ``candidate`` itself, its Frobenius ``distance`` to the float
    value (computed from the exact difference, rounded once), and the ``distances`` to every candidate."""

    index: int
    candidate: object
    distance: float
    distances: list

    @property
    def margin(self) -> float:
        """Second-nearest distance minus the nearest (inf with one candidate): how clearly the snap decided."""
        others = sorted(self.distances)
        return others[1] - others[0] if len(others) > 1 else float("inf")


def _frobenius(M: Matrix, Mf) -> float:
    d = Fraction(0)
    for x, y in zip(M.entries(), Mf.entries()):
        e = Fraction(int(x.p), int(x.q)) - Fraction(int(y.p), int(y.q))
        d += e * e
    return sqrt(d)


def _rotation_of(c) -> Matrix:
    if hasattr(c, "R"):
        return c.R
    if isinstance(c, tuple):
        return _exact_matrix(c[0], (3, 3), "R")
    return _exact_matrix(c, (3, 3), "R")


def snap_rotation(R, candidates) -> Snap:
    """The exact candidate rotation nearest to the float rotation R (Frobenius norm), with the distances.
    ``candidates``: exact 3 x 3 matrices, (R, t) pairs, or objects with an ``R`` (pose candidates)."""
    cands = list(candidates)
    if not cands:
        raise InputError("no candidates to snap to")
    Rf = _exact_matrix(R, (3, 3), "R")
    ds = [_frobenius(_rotation_of(c), Rf) for c in cands]
    k = min(range(len(ds)), key=ds.__getitem__)
    return Snap(k, cands[k], ds[k], ds)


@dataclass
class PoseSnap:
    """The candidate nearest to a float pose: ``index``, ``candidate``, ``rotation_distance`` (Frobenius),
    ``direction_distance`` (|| t / ||t|| - t_c / ||t_c|| ||, in [0, 2]: 2 means opposite directions) and
    ``distances`` (their sums, per candidate)."""

    index: int
    candidate: object
    rotation_distance: float
    direction_distance: float
    distances: list


def _unit(v) -> np.ndarray:
    a = np.array([float(Fraction(int(x.p), int(x.q))) for x in v])
    n = np.linalg.norm(a)
    if n == 0:
        raise InputError("t = 0 has no direction")
    return a / n


def snap_pose(R, t, candidates) -> PoseSnap:
    """The exact candidate (R_c, t_c) nearest to a float pose (R, t) — translation compared by direction only, as
    ``recoverPose`` returns ||t|| = 1 — with both distances.  ``candidates``: (R, t) pairs or pose candidates."""
    cands = list(candidates)
    if not cands:
        raise InputError("no candidates to snap to")
    Rf, tf = _exact_matrix(R, (3, 3), "R"), _unit(_exact_t(t))
    rot, dirs = [], []
    for c in cands:
        Rc, tc = (c.R, c.t) if hasattr(c, "R") else (_exact_matrix(c[0], (3, 3), "R"), _exact_t(c[1]))
        rot.append(_frobenius(Rc, Rf))
        dirs.append(float(np.linalg.norm(_unit(tc) - tf)))
    total = [a + b for a, b in zip(rot, dirs)]
    k = min(range(len(total)), key=total.__getitem__)
    return PoseSnap(k, cands[k], rot[k], dirs[k], total)
