"""Reconstructions with any rank-3 cameras: cameras at infinity in the given frame (issue 17).

The sign convention (the orientation e_i, the oriented centre o_i, sigma_ik = e_i sign(w_ik)) is fixed once in
:mod:`.reconstruction`; the solver (:mod:`.cheiral`) and the independent checker (:mod:`.certify`) use it for
every rank-3 camera.  This module has what the general case adds around them:

* :func:`depth_sign_after` — seed 000 Lemma 4 (3) for any rank-3 camera (Hartley's cheiral inequalities, seed 002
  §4:7): the depth sign of H q in A H^{-1} is sign(w delta (h^T c)(h^T q)), c the Cramer centre, w = (A q)_3,
  h the last row of H, delta = det(H^{-1});
* :func:`finite_frame` — a homography G making every camera finite (g^T c_i != 0 for every Cramer centre c_i),
  to compare the general answers with seed 000's finite construction on (A G^{-1}, G Q);
* generators of reconstructions in random projective frames where some cameras have det G = 0:
  :func:`frame_at_infinity` (a homography whose last row vanishes on chosen centres), :func:`in_random_frame`,
  :func:`affine_reconstruction` (affine cameras, row 3 = (0, 0, 0, lambda): every centre at infinity) and
  :func:`reconstruction_at_infinity` (all of these, from the chiral-scene, signed and random families).
"""

from __future__ import annotations

from .. import generate as gen
from ..errors import ArrangementError
from ..geometry import Camera
from ..numbers import Matrix, Vector, sign
from .reconstruction import ProjectiveReconstruction, Reconstruction
from .scenes import random_reconstruction, reconstruction_from_scene, signed_reconstruction

__all__ = ["depth_sign_after", "finite_frame", "frame_at_infinity", "in_random_frame", "affine_reconstruction",
           "singular_camera", "reconstruction_at_infinity", "FAMILIES"]

#: the families of :func:`reconstruction_at_infinity`: a chiral scene (always chiral-able), a signed
#: reconstruction (often not), a random one (usually unsignable) — each seen in a frame with cameras at infinity —
#: and affine cameras
FAMILIES = ("scene", "signed", "random", "affine")


def depth_sign_after(A: Camera, q, H: Matrix) -> int:
    """sign(w delta (h^T c)(h^T q)) with w = (A q)_3, c the Cramer centre of A (c_4 = det G), h the last row of H
    and delta = det(H^{-1}): the depth sign of H q in A H^{-1} (seed 000 eq. (2)) when both are finite, 0 exactly
    when A H^{-1} is not finite (h^T c = 0), H q is at infinity (h^T q = 0) or q is on the principal plane
    (w = 0).  Valid for every rank-3 camera: det(G') = delta h^T c by Lemma 4 (claim
    ``chiral-domain/any-rank-3-cameras/lemma-4``)."""
    q = Vector(q)
    h = H.row(3)
    return sign(A.principal_plane.dot(q)) * sign(H.det()) * sign(h.dot(A.cramer_center)) * sign(h.dot(q))


def finite_frame(src, rec: ProjectiveReconstruction, height: int = 4) -> Matrix:
    """A random homography G with g^T c_i != 0 for every Cramer centre c_i (g its last row): every camera of
    (A G^{-1}, G Q) is finite (Lemma 4 (2))."""
    centres = [A.cramer_center for A in rec.cameras]
    for _ in range(gen.RETRIES):
        G = gen.homography(src, height=height, det_sign=src.choice((1, -1)))
        if all(G.row(3).dot(c) != 0 for c in centres):
            return G
    raise gen.GenerationFailed("no homography making every camera finite")


def frame_at_infinity(src, rec: ProjectiveReconstruction, at_infinity: list, height: int = 4) -> Matrix:
    """A random homography H0 whose last row h0 vanishes on the centres of the cameras ``at_infinity`` (at most
    three, or centres spanning at most a plane), so that those cameras of (A H0^{-1}, H0 Q) have det G = 0
    (Lemma 4 (2)); the other cameras stay finite unless their centre happens to lie on h0^T x = 0."""
    rows = [list(rec.cameras[i].cramer_center) for i in at_infinity]
    basis = Matrix.from_rows(rows).nullspace()
    if not basis:
        raise gen.GenerationFailed("the chosen centres span P^3: no plane contains them")
    for _ in range(gen.RETRIES):
        h0 = Vector([0, 0, 0, 0])
        for b in basis:
            h0 = h0 + b.primitive() * src.integer(-height, height)
        if not h0.is_zero():
            return gen.homography(src, height=height, last_row=h0, det_sign=src.choice((1, -1)))
    raise gen.GenerationFailed("no plane through the chosen centres")


def in_random_frame(src, rec: ProjectiveReconstruction, at_infinity: list, height: int = 4
                    ) -> ProjectiveReconstruction:
    """(A H0^{-1}, H0 Q) with H0 from :func:`frame_at_infinity`, random camera scalings (both signs) and random
    point representatives (both signs): a reconstruction of the same image data whose cameras ``at_infinity``
    have det G = 0.  Signability and "can be made chiral" are unchanged (they are frame-invariant)."""
    H0 = frame_at_infinity(src, rec, at_infinity, height)
    moved = ProjectiveReconstruction(rec.cameras, rec.points).transformed(H0)
    cams = [A.scaled(src.choice((-3, -2, -1, 1, 2, 3))) for A in moved.cameras]
    pts = [q * src.choice((-2, -1, 1, 3)) for q in moved.points]
    return ProjectiveReconstruction(cams, pts)


def singular_camera(src, height: int = 6) -> Camera:
    """A random rank-3 camera with det G = 0: G's third row a combination of the first two (centre at infinity,
    principal plane a finite plane), or an affine camera (third row (0, 0, 0, lambda): the principal plane is
    the plane at infinity)."""
    def draw():
        r1 = [src.integer(-height, height) for _ in range(4)]
        r2 = [src.integer(-height, height) for _ in range(4)]
        if src.boolean():
            a, b = src.integer(-2, 2), src.integer(-2, 2)
            r3 = [a * x + b * y for x, y in zip(r1[:3], r2[:3])] + [src.integer(-height, height)]
        else:
            r3 = [0, 0, 0, src.choice((-3, -1, 1, 2))]
        M = Matrix([r1, r2, r3])
        return Camera(M) if M.rank() == 3 and M[:, 0:3].det() == 0 else None
    return gen._retry(draw, "a camera with det G = 0", src)


def affine_reconstruction(src, m: int = 3, n: int = 4, height: int = 5) -> ProjectiveReconstruction:
    """m affine cameras [M_i | t_i; 0 0 0 lambda_i] (lambda_i of both signs; every centre at infinity, every
    principal plane the plane at infinity) with distinct centres, and n finite points with random
    representatives (both signs)."""
    def draw():
        cams = []
        for _ in range(m):
            rows = [[src.integer(-height, height) for _ in range(4)] for _ in range(2)]
            M = Matrix(rows + [[0, 0, 0, src.choice((-2, -1, 1, 3))]])
            if M.rank() != 3:
                return None
            cams.append(Camera(M))
        pts = [Vector(list(gen.integer_vector(src, 3, height, nonzero=False)) + [1]) * src.choice((-2, -1, 1, 3))
               for _ in range(n)]
        try:
            return ProjectiveReconstruction(cams, pts)
        except ArrangementError:  # coincident centres: draw again
            return None
    return gen._retry(draw, f"an affine reconstruction with {m} cameras", src)


def reconstruction_at_infinity(src, m: int = 3, n: int = 4, family: str = "scene", kind: str = "generic",
                               height: int = 5) -> ProjectiveReconstruction:
    """A reconstruction in a frame where at least one camera has det G = 0: a chiral scene, a signed or a random
    finite reconstruction (:mod:`.scenes`) moved by :func:`in_random_frame` with 1 to min(m, 3) cameras sent to
    infinity (all m when their centres span at most a plane), or ``family="affine"``."""
    if family not in FAMILIES:
        raise ValueError(f"unknown family {family!r}; expected one of {FAMILIES}")
    if family == "affine":
        return affine_reconstruction(src, m=m, n=n, height=height)
    make = {"scene": reconstruction_from_scene, "signed": signed_reconstruction, "random": random_reconstruction}
    base: Reconstruction = make[family](src, m=m, n=n, kind=kind, height=height)
    coplanar = Matrix.from_rows(base.cameras.centers).rank() <= 3
    size = m if coplanar and src.boolean() else src.integer(1, min(m, 3))
    order = list(range(m))
    for j in range(m - 1, 0, -1):  # a random subset of cameras to send to infinity
        t = src.integer(0, j)
        order[j], order[t] = order[t], order[j]
    return in_random_frame(src, base, sorted(order[:size]))
