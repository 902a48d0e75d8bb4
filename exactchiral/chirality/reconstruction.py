"""Projective reconstructions (A, Q) of image data and their signs (seed 000 §5.1, Definitions 5–6, Lemma 5).

A projective reconstruction is an arrangement of finite cameras and points q_k in R^4 \\ {0} with
A_i q_k = w_ik p^_ik, p^_ik having last coordinate 1; so w_ik = (A_i q_k)_3 != 0 and no point lies on a principal
plane.  sigma_ik = sign(n_i^T q_k), and n_i^T q_k = det(G_i) w_ik (the text after Lemma 4).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import CertificateFormatError, PointError, field_name
from ..geometry import Arrangement, as_point
from ..numbers import Vector, sign
from ..parse import certificate_index
from .domain import decide_definition_1

__all__ = ["Reconstruction", "SigningAnswer"]


class Reconstruction:
    """(A, Q): ``cameras`` an :class:`Arrangement`, ``points`` homogeneous 4-vectors (representatives matter: a
    signed reconstruction fixes them).  Raises :class:`PointError` if some q_k is on a principal plane or is a
    centre (then A_i q_k has no affine image point p^_ik, so (A, Q) reconstructs no image data)."""

    def __init__(self, cameras, points):
        self.cameras = cameras if isinstance(cameras, Arrangement) else Arrangement(cameras)
        self.points = [as_point(q) for q in points]
        if not self.points:
            raise PointError("a reconstruction has at least one point")
        for k, q in enumerate(self.points):
            for i, A in enumerate(self.cameras):
                if A.principal_plane.dot(q) == 0:
                    raise PointError(f"{field_name('points', k, 'q')} lies on the principal plane of "
                                     f"{field_name('cameras', i, 'A')}: A_i q_k has no affine image (w_ik = 0), "
                                     "so this is not a projective reconstruction of finite image points "
                                     "(seed 000 §5.1)")

    @property
    def m(self) -> int:
        return self.cameras.m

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

    def sigma(self, i: int, k: int) -> int:
        """sigma_ik = sign(n_i^T q_k) in {-1, +1}."""
        return sign(self.cameras[i].principal_ray.dot(self.points[k]))

    def sigma_matrix(self) -> list:
        return [[self.sigma(i, k) for k in range(self.n)] for i in range(self.m)]

    def is_finite(self) -> bool:
        """All points finite (cameras are finite by construction)."""
        return all(q[3] != 0 for q in self.points)

    def is_chiral(self) -> bool:
        """Definition 5: every q_k lies in D_A (decided by Definition 1)."""
        return all(decide_definition_1(q, self.cameras).inside for q in self.points)

    def is_signed(self) -> bool:
        """Definition 6: for each camera, sign(n_i^T q_k) is the same for all k."""
        return all(len(set(row)) == 1 for row in self.sigma_matrix())

    def signs(self) -> list:
        """sigma_i of a signed reconstruction."""
        if not self.is_signed():
            raise PointError("the reconstruction is not signed (Definition 6)")
        return [row[0] for row in self.sigma_matrix()]

    def transformed(self, H) -> "Reconstruction":
        """(A H^{-1}, H Q)."""
        from ..geometry import as_homography

        H = as_homography(H)
        return Reconstruction(self.cameras.transformed(H), [H @ q for q in self.points])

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
    signed: Reconstruction | None = None
    flips: tuple = ()
    certificate: tuple | None = None


def sign_reconstruction(rec: Reconstruction) -> SigningAnswer:
    """Decide whether (A, Q) can be signed and sign it, as in the proof of Lemma 5: flip q_k when
    sigma_1k = -1, then check that each sigma_ik is constant in k."""
    S = rec.sigma_matrix()
    for i in range(rec.m):
        for k in range(rec.n):
            if S[i][k] * S[0][k] != S[i][0] * S[0][0]:
                return SigningAnswer(False, certificate=(0, i, 0, k))
    flips = tuple(k for k in range(rec.n) if S[0][k] < 0)
    pts = [-q if k in flips else q for k, q in enumerate(rec.points)]
    return SigningAnswer(True, signed=Reconstruction(rec.cameras, pts), flips=flips)


def check_signing_certificate(rec: Reconstruction, cert: tuple) -> bool:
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
