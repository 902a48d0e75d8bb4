"""Exact calibrated scenes for seed 002 Part VI: rational calibration matrices, Cayley rotations, Euclidean cameras
K [R | -R c] with points in front, and rotating cameras K R_j (§6:6).

Every object is rational and exact.  Rotations come from the Cayley transform
``R = (I + [s]_x)(I - [s]_x)^{-1}``: exactly orthonormal with det +1, the rotation through ``2 atan |s|`` about
``s`` (so ``tan(theta/2) = |s|``, ``cos theta = (1 - |s|^2)/(1 + |s|^2)``, ``sin theta = 2|s|/(1 + |s|^2)`` for a
rational |s|, e.g. an axis-aligned s).  A rotation through pi is not a Cayley transform; :func:`half_turn` gives it
exactly (``2 a a^T / |a|^2 - I``).

Generators take a draw source (``src.integer(lo, hi)``, ``src.choice``, ``src.boolean``) as in
:mod:`exactchiral.generate`.
"""

from __future__ import annotations

from flint import fmpq

from ..generate import GenerationFailed
from ..geometry import Camera
from ..numbers import Matrix, Vector, as_matrix, identity
from ..tensors import skew

__all__ = ["cayley", "axis_rotation", "half_turn", "calibration_matrix", "random_calibration", "random_cayley",
           "euclidean_camera", "euclidean_scene", "rotating_scene", "AXES"]

#: the coordinate axes by name (the x, y and z = principal axis of §6:6.10)
AXES = {"x": Vector([1, 0, 0]), "y": Vector([0, 1, 0]), "z": Vector([0, 0, 1])}


def cayley(s) -> Matrix:
    """The Cayley rotation ``(I + [s]_x)(I - [s]_x)^{-1}`` of a rational 3-vector s (angle 2 atan|s| about s)."""
    S = skew(Vector(s))
    I = identity(3)
    return (I + S) @ (I - S).inverse()


def axis_rotation(axis: str, tan_half) -> Matrix:
    """The rotation about a coordinate axis ('x', 'y', 'z') through theta with tan(theta/2) = tan_half:
    R_x = [[1, 0, 0], [0, c, -s], [0, s, c]] and its cyclic analogues (§6:6.9)."""
    return cayley(AXES[axis] * fmpq(tan_half) if not isinstance(tan_half, fmpq) else AXES[axis] * tan_half)


def half_turn(a) -> Matrix:
    """The rotation through pi about a (exact): 2 a a^T / |a|^2 - I."""
    a = Vector(a)
    n = a.dot(a)
    return Matrix([[2 * a[i] * a[j] / n - (1 if i == j else 0) for j in range(3)] for i in range(3)])


def calibration_matrix(k_u, k_v, skew_=0, p_u=0, p_v=0) -> Matrix:
    """K of seed 002 (1.8): [[k_u, s, p_u], [0, k_v, p_v], [0, 0, 1]] (upper triangular, positive diagonal)."""
    K = Matrix([[k_u, skew_, p_u], [0, k_v, p_v], [0, 0, 1]])
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise ValueError("a calibration matrix has k_u > 0 and k_v > 0")
    return K


def _pos(src, lo: int, hi: int) -> fmpq:
    return fmpq(src.integer(lo, hi), src.choice((1, 1, 2, 3)))


def random_calibration(src, zero_skew: bool | None = None, square_pixels: bool = False,
                       principal_point: str = "random", height: int = 12) -> Matrix:
    """A random rational K: k_u, k_v in [1, height] (halves and thirds too), skew and principal point small
    rationals.  ``zero_skew``: None draws it (1 in 3 zero); ``square_pixels`` forces k_u = k_v;
    ``principal_point``: 'random' or 'origin'."""
    ku = _pos(src, 1, height)
    kv = ku if square_pixels else _pos(src, 1, height)
    if zero_skew is None:
        zero_skew = src.integer(0, 2) == 0
    s = fmpq(0) if zero_skew else fmpq(src.integer(-3, 3), src.choice((1, 2, 4)))
    if principal_point == "origin":
        pu = pv = fmpq(0)
    else:
        pu, pv = fmpq(src.integer(-5, 5), src.choice((1, 2))), fmpq(src.integer(-5, 5), src.choice((1, 2)))
    return calibration_matrix(ku, kv, s, pu, pv)


def random_cayley(src, height: int = 3, nontrivial: bool = True) -> Matrix:
    """A Cayley rotation of a random rational s (entries p/q with |p| <= height, q in 1..3); s != 0 when
    ``nontrivial``."""
    for _ in range(200):
        s = Vector([fmpq(src.integer(-height, height), src.integer(1, 3)) for _ in range(3)])
        if not (nontrivial and s.is_zero()):
            return cayley(s)
    raise GenerationFailed("could not draw a nontrivial rotation")


def euclidean_camera(K, R, c) -> Camera:
    """P = K [R | -R c] (§6:1), centre c (a 3-vector)."""
    M = as_matrix(K, (3, 3)) @ as_matrix(R, (3, 3))
    c = Vector(c)
    t = -(M @ c)
    return Camera(Matrix([list(M.row(i)) + [t[i]] for i in range(3)]))


def euclidean_scene(src, m: int = 3, n: int = 6, K: Matrix | None = None, same_K: bool = True,
                    distance: int = 8, height: int = 3, first_at_origin: bool = False) -> dict:
    """m cameras K [R_i | -R_i c_i] looking towards the origin region, and n finite points in front of every
    camera.  Camera 0 has R_0 = I and c_0 = (0, 0, -distance) (it looks along +z at the origin); the others have
    Cayley rotations and centres c_i = -distance R_i^T e_3 + a small offset, so the origin is in front of all of
    them.  Points have coordinates in [-height, height] / 2 (rejected if not in front of every camera).

    ``first_at_origin``: translate the world so that camera 0 is K [I | 0] (centre 0), the frame of §6:4.
    Returns {"K": K or the list of K_i, "Ks", "rotations", "centres", "cameras", "points" (homogeneous 4-vectors)}.
    """
    Ks = [K if K is not None else random_calibration(src)] if same_K else []
    if not same_K:
        Ks = [random_calibration(src) for _ in range(m)]
    Ks = Ks * m if same_K else Ks
    rots, centres = [identity(3)], [Vector([0, 0, -distance])]
    for _ in range(m - 1):
        for _ in range(200):
            R = random_cayley(src, height=2)
            off = Vector([fmpq(src.integer(-2, 2), 2) for _ in range(3)])
            c = -(R.T @ Vector([0, 0, distance])) + off
            if all((c - c2).dot(c - c2) != 0 for c2 in centres):
                break
        rots.append(R)
        centres.append(c)
    cams = [euclidean_camera(Ks[i], rots[i], centres[i]) for i in range(m)]
    pts = []
    for _ in range(200 * n):
        if len(pts) == n:
            break
        x = Vector([fmpq(src.integer(-2 * height, 2 * height), 2) for _ in range(3)] + [1])
        if all(A.depth_sign(x) > 0 for A in cams) and x not in pts:
            pts.append(x)
    if len(pts) < n:
        raise GenerationFailed("could not place the points in front of every camera")
    if first_at_origin:
        shift = centres[0]
        centres = [c - shift for c in centres]
        cams = [euclidean_camera(Ks[i], rots[i], centres[i]) for i in range(m)]
        pts = [Vector(list(x[0:3] - shift) + [1]) for x in pts]
    return {"K": Ks[0] if same_K else Ks, "Ks": Ks, "rotations": rots, "centres": centres, "cameras": cams,
            "points": pts}


def rotating_scene(src, N: int = 3, K: Matrix | None = None, axes=None, n: int = 6) -> dict:
    """A camera rotating about its centre (§6:6): M_j = K R_j, R_0 = I, R_j Cayley rotations (``axes``: a list of
    axis names or 3-vectors s for j = 1..N-1, else random), the homographies P_j = K R_j K^{-1} (Prop. 6.3,
    det 1), n random directions x_i and their images u_i^j = K R_j x_i."""
    K = K if K is not None else random_calibration(src)
    rots = [identity(3)]
    for j in range(1, N):
        a = axes[j - 1] if axes is not None else None
        if a is None:
            rots.append(random_cayley(src))
        elif isinstance(a, str):
            rots.append(axis_rotation(a, fmpq(src.integer(1, 4), src.integer(2, 5))))
        else:
            rots.append(cayley(a))
    Ki = K.inverse()
    Ps = [K @ R @ Ki for R in rots]
    xs = []
    while len(xs) < n:
        x = Vector([src.integer(-4, 4) for _ in range(2)] + [src.integer(3, 8)])
        if x not in xs:
            xs.append(x)
    images = [[K @ R @ x for R in rots] for x in xs]
    return {"K": K, "rotations": rots, "homographies": Ps, "directions": xs, "images": images}
