"""Synthetic analogues of the five image pairs of seed 002 §2:3.6 (Figs. 2.1-2.5), for the float experiments.

The report's images and matched points are not available.  Each analogue is built to the report's description of
its pair (image size, the kind of scene, where the epipoles lie, how accurate the matches were); what the report
does not say is chosen here and stated in :data:`SCENES`.  All images are 512 x 512 pixels (the house pair's size,
§2:3.5; the report gives no other size) with the origin at the top-left corner, so that every coordinate is
positive, as in the report's discussion of translation (§2:3.3).  Cameras are ``K [R | -R C]`` with the focal
length and principal point of :data:`SCENES`; world y points down.  Only matches visible in both images (inside
the image, in front of both cameras) are kept, so a scene has at most ``points`` matches.

============  =====================================================================  ==============  ========
name          report's description (figure caption / text)                            epipoles here   noise px
============  =====================================================================  ==============  ========
house         Fig. 2.1 "The epipoles are a long way from the image centres"; 512x512  ~5000 px right  0.5
statue        Fig. 2.2 outdoor scene, "epipoles well away from the centre"            ~1500 px        0.5
museum        Fig. 2.3 "The epipoles are close to the image"; less accurate matches   ~100 px outside 1.5
corridor      Fig. 2.4 "the epipoles are right in the image" (forward motion);        inside          0.1
              matches known "with extreme accuracy" (the basement scene of Graph 3)
calibration   Fig. 2.5 calibration jig, points "known extremely accurately"; the     ~1000 px        0.05
              accuracy experiment's model has 128 points (corners of black squares)
============  =====================================================================  ==============  ========

The noise levels are our choice (the report gives none): sub-pixel for the automatically matched pairs, larger
for the museum, very small for the corridor and the jig.  ``scene(name, rng)`` draws the 3-D points (a seeded
numpy generator); :func:`observe` adds isotropic Gaussian pixel noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SCENES", "Scene", "scene", "observe", "look_at", "camera", "project", "calibration_cube"]

IMAGE = 512.0

#: name -> (description, number of matches asked, noise sigma in pixels, focal length in pixels)
SCENES = {
    "house": ("two block houses seen from two positions 8.3 : 1 sideways : forward (cf. the epipoles of (2.20))",
              120, 0.5, 700.0),
    "statue": ("a statue in front of a wall, outdoor, the second camera displaced sideways and forwards", 120, 0.5,
               600.0),
    "museum": ("a building facade with depth relief, the second camera moved towards the facade and aside", 120, 1.5,
               500.0),
    "corridor": ("a corridor (walls, floor, ceiling) and forward motion along it", 120, 0.1, 400.0),
    "calibration": ("the calibration cube: corners of 4 x 4 black squares on two faces (128 points)", 128, 0.05,
                    800.0),
}


@dataclass
class Scene:
    """Two cameras (3x4), the 3-D points (N x 4, homogeneous) and their exact images (N x 2 pixels)."""

    name: str
    P1: np.ndarray
    P2: np.ndarray
    X: np.ndarray
    u1: np.ndarray
    u2: np.ndarray
    sigma: float
    focal: float
    centre: tuple = (IMAGE / 2, IMAGE / 2)

    @property
    def F(self) -> np.ndarray:
        """The true fundamental matrix [e']_x P' P^+ (u2^T F u1 = 0), unit Frobenius norm."""
        from ..floating.eight_point import unit
        from ..floating.tensors import fundamental_matrix

        return unit(fundamental_matrix(self.P1, self.P2))

    def epipoles(self) -> tuple:
        """(e, e') in pixels: the images of the other camera's centre (None when at infinity)."""
        out = []
        for A, B in ((self.P1, self.P2), (self.P2, self.P1)):
            c = np.linalg.svd(B)[2][-1]
            e = A @ c
            out.append(None if abs(e[2]) < 1e-12 * np.linalg.norm(e) else e[:2] / e[2])
        return tuple(out)


def look_at(C, target) -> np.ndarray:
    """The rotation R (rows x_c, y_c, z_c) of a camera at C looking at ``target``, image y along world +y (down)."""
    z = np.asarray(target, float) - np.asarray(C, float)
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    return np.vstack([x, np.cross(z, x), z])


def camera(focal: float, R, C, centre=(IMAGE / 2, IMAGE / 2)) -> np.ndarray:
    """``K [R | -R C]`` with ``K = [[f, 0, cx], [0, f, cy], [0, 0, 1]]``."""
    K = np.array([[focal, 0.0, centre[0]], [0.0, focal, centre[1]], [0.0, 0.0, 1.0]])
    R = np.asarray(R, float)
    return K @ np.hstack([R, -(R @ np.asarray(C, float))[:, None]])


def project(P, X) -> tuple:
    """``(pixels (N, 2), depths (N,))``: the images of homogeneous points and the third coordinate of P X."""
    y = np.asarray(X, float) @ np.asarray(P, float).T
    return y[:, :2] / y[:, 2:3], y[:, 2]


def _box_points(rng, lo, hi, n) -> np.ndarray:
    """n random points on the surface of the axis-aligned box [lo, hi] (faces chosen by area)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    d = hi - lo
    areas = np.array([d[1] * d[2], d[0] * d[2], d[0] * d[1]] * 2)
    faces = rng.choice(6, size=n, p=areas / areas.sum())
    P = lo + rng.uniform(size=(n, 3)) * d
    axis, side = faces % 3, faces // 3
    P[np.arange(n), axis] = np.where(side == 0, lo[axis], hi[axis])
    return P


def calibration_cube(square: float = 1.0) -> np.ndarray:
    """The accuracy experiment's model (§2:3.6): the corners of 4 x 4 black squares (side ``square``, gap one side
    length) on two visible faces of a cube, 2 x 16 x 4 = 128 points (N x 3, units: the side of a square)."""
    pts = []
    for a in range(4):
        for b in range(4):
            for da, db in ((0, 0), (1, 0), (1, 1), (0, 1)):
                s, t = (2 * a + 0.5 + da) * square, (2 * b + 0.5 + db) * square
                pts.append((s, t, 0.0))     # face z = 0 (x, y in [0, 8])
                pts.append((0.0, t, s))     # face x = 0 (z, y in [0, 8])
    return np.array(pts)


def _geometry(name: str, rng, n: int) -> tuple:
    """(3-D points (M x 3, M >= n candidates), C1, target1, C2, target2) of each analogue."""
    if name == "house":
        pts = np.vstack([_box_points(rng, (-3.0, -1.0, 9.0), (-0.5, 1.5, 12.0), 3 * n),
                         _box_points(rng, (0.5, -0.5, 10.0), (3.0, 1.5, 14.0), 3 * n)])
        return pts, (0, 0, 0), (0, 0.3, 11), (1.66, 0.07, 0.2), (1.5, 0.3, 11)
    if name == "statue":
        statue = rng.normal(size=(3 * n, 3)) * (0.5, 1.2, 0.5) + (0, 0, 10)
        wall = np.c_[rng.uniform(-6, 6, 3 * n), rng.uniform(-3, 2, 3 * n), np.full(3 * n, 16.0)]
        return np.vstack([statue, wall]), (0, 0, 0), (0, 0, 10), (2.5, -0.2, 1.0), (0.3, 0, 10)
    if name == "museum":
        facade = np.c_[rng.uniform(-5, 5, 6 * n), rng.uniform(-4, 3, 6 * n), rng.uniform(11, 13, 6 * n)]
        return facade, (0, 0, 0), (0, -0.5, 12), (1.2, -0.3, 2.0), (-0.8, -0.5, 12)
    if name == "corridor":
        m = 6 * n
        z = rng.uniform(3, 25, m)
        side = rng.integers(0, 4, m)
        a = rng.uniform(-1, 1, m)
        x = np.where(side == 0, -1.5, np.where(side == 1, 1.5, 1.5 * a))
        y = np.where(side == 2, 1.2, np.where(side == 3, -1.2, 1.2 * a))
        return np.c_[x, y, z], (0, 0, 0), (0, 0, 10), (0.15, 0.05, 1.5), (0.12, 0.05, 11.5)
    if name == "calibration":
        cube = calibration_cube() - (4.0, 4.0, 4.0)
        return cube, (-9.0, -7.0, -22.0), (-2, 0, -2), (-20.0, -7.0, -14.0), (-2, 0, -2)
    raise ValueError(f"unknown scene {name!r}; scenes: {', '.join(SCENES)}")


def scene(name: str, rng) -> Scene:
    """The analogue ``name`` of :data:`SCENES`, its 3-D points drawn from the numpy generator ``rng``."""
    desc, n, sigma, focal = SCENES[name]
    pts, C1, t1, C2, t2 = _geometry(name, rng, n)
    P1, P2 = camera(focal, look_at(C1, t1), C1), camera(focal, look_at(C2, t2), C2)
    X = np.hstack([pts, np.ones((len(pts), 1))])
    u1, d1 = project(P1, X)
    u2, d2 = project(P2, X)
    inside = (d1 > 0) & (d2 > 0) & np.all((u1 >= 0) & (u1 <= IMAGE) & (u2 >= 0) & (u2 <= IMAGE), axis=1)
    keep = np.sort(rng.permutation(np.flatnonzero(inside))[:n])
    return Scene(name, P1, P2, X[keep], u1[keep], u2[keep], sigma, focal)


def observe(sc: Scene, rng, sigma: float | None = None) -> tuple:
    """The matches with isotropic Gaussian noise of standard deviation ``sigma`` (default: the scene's) pixels."""
    s = sc.sigma if sigma is None else sigma
    return sc.u1 + rng.normal(0, s, sc.u1.shape), sc.u2 + rng.normal(0, s, sc.u2.shape)
