"""Projective reconstructions (A, Q) of image data and their signs (seed 000 §5.1, Definitions 5–6, Lemma 5),
for finite cameras as in seed 000 and for any rank-3 cameras (cameras at infinity in the given frame, issue 17).

A projective reconstruction is a list of cameras with distinct centres and points q_k in R^4 \\ {0} with
A_i q_k = w_ik p^_ik, p^_ik having last coordinate 1; so w_ik = (A_i q_k)_3 != 0 and no point lies on a principal
plane.  Seed 000 takes finite cameras (:class:`Reconstruction`, an :class:`~exactchiral.geometry.Arrangement`):
sigma_ik = sign(n_i^T q_k), and n_i^T q_k = det(G_i) w_ik (the text after Lemma 4).

**Any rank-3 cameras** (:class:`ProjectiveReconstruction`).  A reconstruction from a pipeline can have cameras
with det G_i = 0 in its frame (n_i = 0 there); the question "which H makes it chiral?" needs finiteness of the
*result* only.  With c_i the Cramer centre (c_i4 = det G_i) and H in GL_4 with last row h, delta = det(H^{-1}):
the Cramer centre of A_i H^{-1} is delta H c_i, so det G'_i = delta h^T c_i; A_i H^{-1} (H q_k) = A_i q_k keeps
w_ik; (H q_k)_4 = h^T q_k.  So the depth sign of H q_k in A_i H^{-1} (seed 000 eq. (2)) is

    sign(w_ik * delta * (h^T c_i) * (h^T q_k))                       (seed 000 Lemma 4; seed 002 §4:7)

for every rank-3 camera.  The sign convention, fixed here once: each camera gets the orientation
e_i = sign(det G_i) (e_i = +1 when det G_i = 0), the **oriented centre** o_i = c_i / det G_i (the normalised centre
[-G_i^{-1} t_i; 1]) when det G_i != 0 and o_i = c_i (the Cramer centre, a point at infinity) when det G_i = 0, and

    sigma_ik = e_i sign(w_ik),        so that   sigma_ik o_i = sign(w_ik) c_i / |det G_i|   (or sign(w_ik) c_i),

a positive multiple of sign(w_ik) c_i: the depth sign above is sign(delta sigma_ik (h^T o_i)(h^T q_k)).  For a
finite camera sigma_ik = sign(det(G_i) w_ik) = sign(n_i^T q_k) and o_i = c_i: seed 000's signs and centres
exactly, so on finite cameras every answer (signing, Theorem 6's systems, the solver's H and certificates) is the
one of seed 000's finite construction.  The orientation e_i is a gauge: flipping it flips sigma_i. and o_i
together and changes no answer.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ArrangementError, CertificateFormatError, PointError, field_name
from ..geometry import Arrangement, Camera, as_camera, as_point
from ..numbers import Vector, projectively_equal, sign
from ..parse import certificate_index
from .domain import decide_definition_1

__all__ = ["ProjectiveReconstruction", "Reconstruction", "SigningAnswer",
           "sign_reconstruction", "check_signing_certificate", "camera_orientation", "oriented_center"]


def camera_orientation(A: Camera) -> int:
    """e_A = sign(det G) for a finite camera, +1 for a camera with det G = 0 (the gauge of the module docstring)."""
    return sign(A.det_G) if A.is_finite else 1


def oriented_center(A: Camera) -> Vector:
    """o_A: the normalised centre [-G^{-1} t; 1] of a finite camera, the Cramer centre (c_4 = det G = 0, a point
    at infinity) of a camera with det G = 0 (module docstring)."""
    return A.center if A.is_finite else A.cramer_center


class ProjectiveReconstruction:
    """(A, Q) with any rank-3 cameras: ``cameras`` 3x4 matrices of rank 3 (det G = 0 allowed) with pairwise
    distinct centres (Cramer centres compared projectively), ``points`` homogeneous 4-vectors (representatives
    matter: a signed reconstruction fixes them).  Raises :class:`PointError` if some q_k is on a principal plane
    or is a centre (then A_i q_k has no affine image point p^_ik, so (A, Q) reconstructs no finite image data),
    naming the point and the camera as the instance file spells them."""

    def __init__(self, cameras, points):
        self.cameras = self._cameras(cameras)
        self.points = [as_point(q) for q in points]
        if not self.points:
            raise PointError("a reconstruction has at least one point")
        for k, q in enumerate(self.points):
            for i, A in enumerate(self.cameras):
                if A.principal_plane.dot(q) == 0:
                    raise PointError(f"{field_name('points', k, 'q')} lies on the principal plane of "
                                     f"{field_name('cameras', i, 'A')}: w = (A_{i + 1} q_{k + 1})_3 = 0, its image "
                                     "is at infinity, so this is not a projective reconstruction of finite image "
                                     "points (seed 000 §5.1)")

    @staticmethod
    def _cameras(cameras) -> tuple:
        """Rank-3 cameras with pairwise distinct centres (seed 000 §2's assumption, projectively invariant)."""
        cams = tuple(as_camera(A) for A in cameras)
        if not cams:
            raise ArrangementError("a reconstruction has at least one camera")
        for i in range(len(cams)):
            for j in range(i):
                if projectively_equal(cams[i].cramer_center, cams[j].cramer_center):
                    raise ArrangementError(f"{field_name('cameras', j, 'A')} and {field_name('cameras', i, 'A')} "
                                           "have the same centre; seed 000 §2 assumes distinct centres")
        return cams

    @property
    def m(self) -> int:
        return len(self.cameras)

    @property
    def n(self) -> int:
        return len(self.points)

    def w(self, i: int, k: int):
        """w_ik = (A_i q_k)_3, the scale with A_i q_k = w_ik p^_ik."""
        return self.cameras[i].principal_plane.dot(self.points[k])

    def image_point(self, i: int, k: int) -> Vector:
        """p^_ik = A_i q_k / w_ik (last coordinate 1)."""
        return self.cameras[i].project(self.points[k]) / self.w(i, k)

    def image_points(self) -> list:
        """[[p^_1k, ..., p^_mk] for each k]: the image data P this is a reconstruction of."""
        return [[self.image_point(i, k) for i in range(self.m)] for k in range(self.n)]

    @property
    def oriented_centers(self) -> list:
        """o_i (module docstring): the normalised centre of a finite camera, the Cramer centre of one with
        det G = 0."""
        return [oriented_center(A) for A in self.cameras]

    @property
    def infinite_cameras(self) -> list:
        """The indices i with det G_i = 0 (cameras whose centre is at infinity in this frame)."""
        return [i for i, A in enumerate(self.cameras) if not A.is_finite]

    def sigma_of(self, i: int, q) -> int:
        """e_i sign((A_i q)_3) for any 4-vector q: sign(n_i^T q) for a finite camera."""
        return camera_orientation(self.cameras[i]) * sign(self.cameras[i].principal_plane.dot(q))

    def sigma(self, i: int, k: int) -> int:
        """sigma_ik = e_i sign(w_ik) in {-1, +1}; sign(n_i^T q_k) for a finite camera (module docstring)."""
        return self.sigma_of(i, self.points[k])

    def sigma_matrix(self) -> list:
        return [[self.sigma(i, k) for k in range(self.n)] for i in range(self.m)]

    def is_signed(self) -> bool:
        """Definition 6: for each camera, sigma_ik is the same for all k (for any rank-3 cameras: sign(w_ik) is
        constant in k, a property every change of frame keeps)."""
        return all(len(set(row)) == 1 for row in self.sigma_matrix())

    def signs(self) -> list:
        """sigma_i of a signed reconstruction."""
        if not self.is_signed():
            raise PointError("the reconstruction is not signed (Definition 6)")
        return [row[0] for row in self.sigma_matrix()]

    def with_points(self, points) -> "ProjectiveReconstruction":
        """The same cameras (the same object) with other representatives of the points."""
        return ProjectiveReconstruction(self.cameras, points)

    def transformed(self, H) -> "ProjectiveReconstruction":
        """(A H^{-1}, H Q); cameras may become (or stop being) infinite."""
        from ..geometry import as_homography

        H = as_homography(H)
        Hinv = H.inverse()
        return ProjectiveReconstruction([Camera(A.matrix @ Hinv) for A in self.cameras],
                                        [H @ q for q in self.points])

    def as_finite(self) -> "Reconstruction":
        """The same reconstruction as seed 000's :class:`Reconstruction` (an error when a camera is not finite)."""
        return Reconstruction(Arrangement(self.cameras), self.points)

    def to_strings(self) -> dict:
        return {"cameras": [A.to_strings() for A in self.cameras], "points": [q.to_strings() for q in self.points]}

    def __repr__(self) -> str:
        return f"{type(self).__name__}({list(self.cameras)!r}, {self.points!r})"


class Reconstruction(ProjectiveReconstruction):
    """Seed 000's (A, Q): ``cameras`` an :class:`Arrangement` (finite cameras with distinct centres),
    ``points`` homogeneous 4-vectors.  Raises :class:`PointError` if some q_k is on a principal plane or is a
    centre (then A_i q_k has no affine image point p^_ik, so (A, Q) reconstructs no image data)."""

    @staticmethod
    def _cameras(cameras) -> Arrangement:
        return cameras if isinstance(cameras, Arrangement) else Arrangement(cameras)

    def is_finite(self) -> bool:
        """All points finite (cameras are finite by construction)."""
        return all(q[3] != 0 for q in self.points)

    def is_chiral(self) -> bool:
        """Definition 5: every q_k lies in D_A (decided by Definition 1)."""
        return all(decide_definition_1(q, self.cameras).inside for q in self.points)

    def with_points(self, points) -> "Reconstruction":
        return Reconstruction(self.cameras, points)

    def transformed(self, H) -> "Reconstruction":
        """(A H^{-1}, H Q); an error if a camera becomes infinite (use :meth:`general` first to allow that)."""
        from ..geometry import as_homography

        H = as_homography(H)
        return Reconstruction(self.cameras.transformed(H), [H @ q for q in self.points])

    def general(self) -> ProjectiveReconstruction:
        """The same data as a :class:`ProjectiveReconstruction` (whose changes of frame may make cameras
        infinite)."""
        return ProjectiveReconstruction(self.cameras.cameras, self.points)

    def as_finite(self) -> "Reconstruction":
        return self

    def to_strings(self) -> dict:
        return {"cameras": self.cameras.to_strings(), "points": [q.to_strings() for q in self.points]}

    def __repr__(self) -> str:
        return f"Reconstruction({self.cameras!r}, {self.points!r})"


@dataclass
class SigningAnswer:
    """Lemma 5 / Definition 6: ``signable``; if so ``signed`` (q_k^s = ±q_k, sign(n_1^T q_k^s) = +1) and
    ``flips`` (the k with q_k^s = -q_k); otherwise ``certificate`` = (i, j, k, l) with
    sigma_ik sigma_jk != sigma_il sigma_jl, so no choice of representatives signs it."""

    signable: bool
    signed: ProjectiveReconstruction | None = None
    flips: tuple = ()
    certificate: tuple | None = None


def sign_reconstruction(rec: ProjectiveReconstruction) -> SigningAnswer:
    """Decide whether (A, Q) can be signed and sign it, as in the proof of Lemma 5: flip q_k when
    sigma_1k = -1, then check that each sigma_ik is constant in k.  Any rank-3 cameras (sigma_ik of the module
    docstring); the signed reconstruction has the same class and the same cameras."""
    S = rec.sigma_matrix()
    for i in range(rec.m):
        for k in range(rec.n):
            if S[i][k] * S[0][k] != S[i][0] * S[0][0]:
                return SigningAnswer(False, certificate=(0, i, 0, k))
    flips = tuple(k for k in range(rec.n) if S[0][k] < 0)
    pts = [-q if k in flips else q for k, q in enumerate(rec.points)]
    return SigningAnswer(True, signed=rec.with_points(pts), flips=flips)


def check_signing_certificate(rec: ProjectiveReconstruction, cert: tuple) -> bool:
    """Re-check (i, j, k, l): the products sigma_ik sigma_jk and sigma_il sigma_jl differ, and they do not
    depend on the representatives (each q appears twice).  Indices out of range name another instance (rejected);
    a certificate that is not four integers raises :class:`~exactchiral.errors.CertificateFormatError`."""
    if isinstance(cert, (str, bytes, dict, set)) or not hasattr(cert, "__iter__"):
        raise CertificateFormatError(f"a signing certificate is four indices (i, j, k, l), got {cert!r}")
    idx = [certificate_index(x, "signing certificate index") for x in cert]
    if len(idx) != 4:
        raise CertificateFormatError(f"a signing certificate is four indices (i, j, k, l), got {len(idx)}")
    i, j, k, l = idx
    if not (0 <= i < rec.m and 0 <= j < rec.m and 0 <= k < rec.n and 0 <= l < rec.n):
        return False
    return rec.sigma(i, k) * rec.sigma(j, k) != rec.sigma(i, l) * rec.sigma(j, l)
