"""Synthetic stand-ins for the data of seed 002 §5:2.9 (registers no claim; used by :mod:`.section5_2_9` and by
``examples/part5_experiments.py``).

The report's data are not available: its synthetic generator is described only as "approximating the sort of data
that would be taken with a 35mm camera with a standard 50mm lens.  The images measured about 600 x 600 pixels.
Between 0 and 10 pixels of noise was added to all three images", and its house data (Fig. 5.1: "three images of a
pair of wooden houses", 640 x 480 pixels, "15 lines and 13 points", coordinates "corrected so that the match
corresponded precisely with the projection model") are not in the report.  What we chose, built exactly over Q:

* **Synthetic rig (Graphs 1, 2)**: K = [[833, 0, 300], [0, 833, 300], [0, 0, 1]] (a 50 mm lens on 36 mm of film
  imaged on 600 pixels: f = 600 / 36 * 50 ~ 833 px); world points uniform in the unit ball (coordinates in
  hundredths); three cameras K R [I | -c] with R the exact rational rotation of the quaternion
  (20, b, y + c, d), y = -4, 0, 4 for the three views (a turn of ~22.6 degrees about the vertical axis between
  neighbouring views) and b, c, d in {-1, 0, 1} (tilts of up to ~6 degrees), each looking exactly at the origin
  from distance 7/2 (c = -(7/2) R^T e_3); a line is a segment between two points of the ball, and each view sees a
  sub-segment trimmed by random fractions in [0, 3/20] at each end (end points need not correspond between views).
  All points project well inside the 600 x 600 image.
* **House stand-in (Graphs 3-5)**: two block houses (a gabled house 4 x 3 x 3 with ridge height 9/2, and a lower
  gabled house 3 x 3 x 5/2 behind it to the right), 13 vertices as the points and 15 of their edges as the lines (each
  view seeing a trimmed sub-segment, as above); K = [[800, 0, 320], [0, 800, 240], [0, 0, 1]] (640 x 480 images);
  three cameras looking at the centre (9/2, 7/2, 2) of the scene from distance 18, from the front-left, front and
  front-right (yaw quaternion components -3/-1, 0, 1/3 against a = 20, small random tilts).

Noise: independent Gaussian noise of standard deviation sigma (pixels) on each image coordinate of every measured
point and end point ("noise in each axial direction"), sigma = 0, 1, ..., 10.
"""

from __future__ import annotations

from flint import fmpq

from ....generate import RandomSource
from ....geometry import Camera
from ....numbers import Matrix, Vector

__all__ = ["rotation", "look_at_camera", "synthetic_scene", "house_scene", "Scene", "K_SYNTHETIC", "K_HOUSE",
           "HOUSE_VERTICES", "HOUSE_EDGES"]

K_SYNTHETIC = Matrix([[833, 0, 300], [0, 833, 300], [0, 0, 1]])
K_HOUSE = Matrix([[800, 0, 320], [0, 800, 240], [0, 0, 1]])

#: the 13 points of the house stand-in (house 1: gabled box, house 2: lower gabled box behind it, to the right)
HOUSE_VERTICES = [
    (0, 0, 0), (4, 0, 0), (0, 0, 3), (4, 0, 3), (4, 3, 3), (0, 3, 3),        # 0-5: house 1 front corners, eaves
    (0, fmpq(3, 2), fmpq(9, 2)), (4, fmpq(3, 2), fmpq(9, 2)),               # 6-7: house 1 ridge
    (6, 4, 0), (9, 4, 0), (6, 4, fmpq(5, 2)), (9, 4, fmpq(5, 2)),            # 8-11: house 2 front
    (fmpq(15, 2), 4, fmpq(7, 2)),                                            # 12: house 2 gable top
]
#: 15 edges (pairs of vertex indices) seen as lines
HOUSE_EDGES = [(0, 1), (0, 2), (1, 3), (2, 3), (3, 4), (4, 5), (2, 6), (3, 7), (6, 7), (5, 6),
               (8, 9), (8, 10), (9, 11), (10, 12), (11, 12)]


def rotation(a: int, b: int, c: int, d: int) -> Matrix:
    """The exact rotation of the quaternion (a, b, c, d) != 0 (divided by its squared norm)."""
    n = a * a + b * b + c * c + d * d
    M = [[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
         [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
         [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]
    return Matrix([[fmpq(x, n) for x in row] for row in M])


def look_at_camera(K: Matrix, R: Matrix, target: Vector, distance) -> Camera:
    """K R [I | -c] with c = target - distance R^T e_3: the principal ray passes through ``target``."""
    axis = Vector([R[2, j] for j in range(3)])
    c = target - axis * distance
    t = -(R @ c)
    return Camera(K @ Matrix([list(R.row(i)) + [t[i]] for i in range(3)]))


class Scene:
    """Cameras (exact), world points (homogeneous 4-vectors, exact), world segments (pairs of points) and, for
    each segment and view, the trimmed sub-segment the view measures (pairs of world points); ``image_size`` in
    pixels."""

    def __init__(self, cameras, points, segments, seen, image_size):
        self.cameras, self.points, self.segments, self.seen, self.image_size = (cameras, points, segments, seen,
                                                                               image_size)

    def image_points(self) -> list:
        """Exact homogeneous images ``[[P_v X for v] for X]``."""
        return [[P.matrix @ X for P in self.cameras] for X in self.points]

    def image_segments(self) -> list:
        """Exact homogeneous end points ``[[[P_v E_0, P_v E_1] for v] for segment]``."""
        return [[[P.matrix @ E for E in self.seen[k][v]] for v, P in enumerate(self.cameras)]
                for k in range(len(self.segments))]

    def pixels(self):
        """(points (n, 3, 2), segments (m, 3, 2, 2)) in float pixels."""
        import numpy as np

        def px(u):
            return [float(u[0] / u[2]), float(u[1] / u[2])]
        pts = np.array([[px(u) for u in row] for row in self.image_points()], dtype=float).reshape(-1, 3, 2)
        segs = np.array([[[px(e) for e in v] for v in row] for row in self.image_segments()],
                        dtype=float).reshape(-1, 3, 2, 2)
        return pts, segs

    def inside(self) -> bool:
        """Every measured point and end point is in front of each camera and inside the image."""
        w, h = self.image_size
        for u in [u for row in self.image_points() for u in row] + \
                 [e for row in self.image_segments() for v in row for e in v]:
            if u[2] <= 0 or not (0 <= u[0] / u[2] <= w and 0 <= u[1] / u[2] <= h):
                return False
        return True


def _trim(src, X: Vector, Y: Vector) -> tuple:
    s, t = fmpq(src.integer(0, 15), 100), fmpq(src.integer(85, 100), 100)
    return (X * (1 - s) + Y * s, X * (1 - t) + Y * t)


def _ball_point(src) -> Vector:
    while True:
        v = [fmpq(src.integer(-100, 100), 100) for _ in range(3)]
        if sum(x * x for x in v) <= 1:
            return Vector(v + [1])


def synthetic_scene(seed: int, n_points: int = 10, n_lines: int = 0) -> Scene:
    """The synthetic rig of Graphs 1-2 (module doc), drawn from ``seed``."""
    src = RandomSource(seed=seed)
    while True:
        cams = []
        for yaw in (-4, 0, 4):
            q = (20, src.integer(-1, 1), yaw + src.integer(-1, 1), src.integer(-1, 1))
            cams.append(look_at_camera(K_SYNTHETIC, rotation(*q), Vector([0, 0, 0]), fmpq(7, 2)))
        centres = Matrix.from_rows([P.cramer_center for P in cams])
        if centres.rank() < 3:  # two views with the same rotation coincide: redraw
            continue
        points = [_ball_point(src) for _ in range(n_points)]
        segments = [(_ball_point(src), _ball_point(src)) for _ in range(n_lines)]
        seen = [[_trim(src, X, Y) for _ in range(3)] for X, Y in segments]
        sc = Scene(cams, points, segments, seen, (600, 600))
        if sc.inside():
            return sc


def house_scene(seed: int) -> Scene:
    """The house stand-in of Graphs 3-5 (module doc): the 13 vertices, the 15 edges (trimmed per view), three
    cameras with random small tilts drawn from ``seed``."""
    src = RandomSource(seed=seed)
    base = Matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]])  # camera x = world x, camera y = -world z, optical axis = +y
    target = Vector([fmpq(9, 2), fmpq(7, 2), 2])
    pts = [Vector(list(v) + [1]) for v in HOUSE_VERTICES]
    while True:
        cams = []
        for yaw in ((-3, -1), (0, 0), (1, 3)):
            q = (20, src.integer(-1, 1), src.integer(*yaw) if yaw != (0, 0) else src.integer(-1, 1),
                 src.integer(-1, 1))
            # rotation about the world axes (q acts in the world frame), then the base change to camera axes
            R = base @ rotation(q[0], q[1], q[3], q[2])
            cams.append(look_at_camera(K_HOUSE, R, target, 18))
        segments = [(pts[a], pts[b]) for a, b in HOUSE_EDGES]
        seen = [[_trim(src, X, Y) for _ in range(3)] for X, Y in segments]
        sc = Scene(cams, pts, segments, seen, (640, 480))
        if sc.inside() and Matrix.from_rows([P.cramer_center for P in cams]).rank() == 3:
            return sc
