"""The four pose candidates of an essential matrix, each with its exact chirality verdict (seed 000 §5.2, §7).

With the first camera A_1 = [I | 0] and a second Euclidean camera A_2 = [R | t] (R in SO(3) exactly, t != 0), the
Euclidean cameras [R' | t'] with essential matrix [t']_x R' proportional to E = [t]_x R are the classical four:

    H_1   [R | t]          the given pose
    H_2   [R | -t]         the reflection x -> -x of the scene (seed 000 (58))
    H_3   [R_a R | -t]     the twisted pair (59): R_a = 2 t t^T / ||t||^2 - I, the half-turn about the baseline
    H_4   [R_a R | t]      the twisted pair composed with the reflection

They are computed here exactly as seed 000 §7 builds them — camera 2 of the reconstruction (A H_j^{-1}, H_j Q) for
the homographies H_j of :func:`exactchiral.chirality.euclidean.printed_choices` (Lemma 9's v = -2 R^T t / ||t||^2),
followed by the sign step of Definition 8 — so the names and the order are those of the seed; every R_a has
rational entries because ||t||^2 is rational.

For each candidate, every correspondence (u_1, u_2) (homogeneous 3-vectors, or affine 2-vectors with w = 1; pixel
coordinates when K is given, the cameras being K [I | 0] and K [R' | t']) is decided in the chiral joint image
X_A = phi_A(D_A) (Definition 2) by :func:`exactchiral.chirality.joint_image.decide_chiral_joint_image`, exactly,
with its witness (a preimage in D_A with its Definition 1 witness) or its certificate (not in the joint image,
or the unique preimage certified outside D_A, ...).  A correspondence that is not in the joint image at all (the
data violate u_2^T E u_1 = 0, e.g. rounded or noisy points) is rejected by every candidate: for float data use
:mod:`exactchiral.estimation.decidability`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import CameraError, ShapeError
from ..geometry import Arrangement, Camera, as_camera
from ..numbers import Matrix, Vector, as_matrix, hstack, identity
from .euclidean import is_euclidean_camera, printed_choices, sign_step
from .joint_image import ChiralAnswer, decide_chiral_joint_image, image_point

__all__ = ["PoseCandidate", "PoseCandidates", "four_pose_candidates", "pose_cameras"]


@dataclass
class PoseCandidate:
    """One (R, t) choice: ``name`` (H_1 .. H_4 of seed 000 (58)-(59)), ``R`` (3x3 exact, in SO(3)), ``t``,
    ``camera`` = [R | t] (K [R | t] with K), and per correspondence its ``verdicts`` (the
    :class:`~exactchiral.chirality.joint_image.ChiralAnswer` of X_A membership for the arrangement
    {K [I | 0], K [R | t]})."""

    name: str
    R: Matrix
    t: Vector
    camera: Camera
    verdicts: list = field(default_factory=list)

    @property
    def chiral(self) -> list:
        """Per correspondence: is it in the chiral joint image of this candidate's arrangement?"""
        return [v.inside for v in self.verdicts]

    @property
    def count(self) -> int:
        return sum(self.chiral)

    @property
    def all_chiral(self) -> bool:
        """Every correspondence is chiral for this pose (vacuously True without correspondences)."""
        return all(self.chiral)


@dataclass
class PoseCandidates:
    """The four candidates (in the order H_1 .. H_4) and the correspondences they were decided on."""

    candidates: list
    correspondences: list

    @property
    def chiral(self) -> list:
        """The candidates under which every correspondence is chiral."""
        return [c for c in self.candidates if c.all_chiral]

    @property
    def unique(self) -> PoseCandidate | None:
        """The only candidate under which every correspondence is chiral, or None (none, or several)."""
        ok = self.chiral
        return ok[0] if len(ok) == 1 else None

    def __iter__(self):
        return iter(self.candidates)

    def __getitem__(self, i) -> PoseCandidate:
        return self.candidates[i]


def _calibration(K) -> Matrix:
    if K is None:
        return identity(3)
    K = as_matrix(K, shape=(3, 3))
    if K.det() == 0:
        raise CameraError("K must be invertible (a calibration matrix)")
    return K


def pose_cameras(A2) -> list:
    """``[(name, R', t')]`` for the four candidates of A_2 = [R | t] (module docstring), exactly."""
    A2 = as_camera(A2)
    if not is_euclidean_camera(A2):
        raise CameraError("A2 must be a Euclidean camera [R | t] with R in SO(3) exactly (seed 000 §5.2)")
    if A2.t.is_zero():
        raise CameraError("t = 0: the two centres coincide, so there is no essential matrix and no candidate")
    out = []
    for ch in printed_choices(A2):
        (B,), _ = sign_step([Camera(A2.matrix @ ch.H_inv)])
        out.append((ch.name, B.G, B.t))
    return out


def _correspondence(c, k: int) -> list:
    pair = list(c)
    if len(pair) != 2:
        raise ShapeError(f"correspondences[{k}] must be a pair (u1, u2), got {len(pair)} entries")
    out = []
    for i, u in enumerate(pair):
        v = Vector(u)
        if len(v) == 2:
            v = Vector(list(v) + [1])
        out.append(image_point(v, f"image point correspondences[{k}][{i}]"))
    return out


def four_pose_candidates(A2, correspondences, K=None) -> PoseCandidates:
    """Each of the four (R, t) choices of A_2 = [R | t] with, for every correspondence, its exact X_A verdict
    (module docstring).  ``K``: one calibration matrix shared by both cameras (correspondences then in pixels)."""
    Km = _calibration(K)
    corr = [_correspondence(c, k) for k, c in enumerate(correspondences)]
    A1 = Camera(Km @ hstack([identity(3), Vector([0, 0, 0])]))
    cands = []
    for name, R, t in pose_cameras(A2):
        B = Camera(Km @ hstack([R, t]))
        arr = Arrangement([A1, B])
        verdicts: list[ChiralAnswer] = [decide_chiral_joint_image(arr, p) for p in corr]
        cands.append(PoseCandidate(name, R, t, B, verdicts))
    return PoseCandidates(cands, corr)
