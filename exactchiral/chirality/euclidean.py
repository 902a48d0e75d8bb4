"""Euclidean reconstructions and their chirality (seed 000 §5.2 and the §7 "Proofs from Section 5.2").

A *Euclidean reconstruction* is a projective reconstruction (A, Q) (seed 000 §5.1) in which every camera is exactly
[R | t] with R in SO(3) (R^T R = I, det R = 1: checked exactly; rotations with rational entries come from
:func:`exactchiral.generate.rotation`).  The question of §5.2: is there a homography H such that
(A H^{-1}, H Q) is a *chiral Euclidean* reconstruction — every A_i H^{-1} Euclidean, up to the sign that the text
allows (below), and every H q_k in the chiral domain D_{A H^{-1}} (Definition 5)?  Points may be at infinity.

**Normalisation** (text before Theorem 10, citing Proposition 10 of Hartley's *Chirality* [6]).  For
A_1 = [R_1 | t_1] the similarity S = [[R_1, t_1], [0, 1]] (det S = 1 > 0, affine: last row n_inf) has
A_1 S^{-1} = [I | 0] and A_i S^{-1} = [R_i R_1^T | t_i - R_i R_1^T t_1], again Euclidean.  It does not change
chirality: by Lemma 4 (3) with h = n_inf and delta = det S^{-1} = 1, n_{A S^{-1}}^T (S q) = n_A^T q and
(S q)_4 = q_4, so every form of Theorem 1 / Definition 1 keeps its value and D_A membership is unchanged, points at
infinity included.  (Proposition 10 of [6] — an affine transformation with positive determinant preserves
cheirality — is Proposition 4.9 in seed 002's numbering: seed 002 numbers the same results one lower, e.g. [6,
Theorem 17] of seed 000 §5.1.2 is seed 002 Theorem 4.16.)  A similarity with det < 0 *reverses* chirality
(delta = -1); an optional positive scale s (S = [[s R_1, s t_1], [0, 1]], cameras rescaled by s > 0) is allowed.

**The admissible homographies** (§7).  With A_1 = [I | 0] in the start and the target, H^{-1} = [[I, 0], [v^T, delta]]
(the first three rows of H^{-1} are A_1 H^{-1}; a common scale of them is a projective rescaling, which scales the
cameras and the point representatives but changes no chirality).  Then A H^{-1} = [R + t v^T | delta t], and by
**Lemma 9** it is quasi-Euclidean (Definition 8: [U | t'] with U U^T = I) iff v = 0 or v = -2 R^T t / ||t||^2.
|delta| = 1 is no loss: H^{-1}_delta = H^{-1}_{sign delta} diag(1, 1, 1, |delta|), i.e. a further positive scaling
of the scene.  Hence the four choices (58)–(61) for two views:

    H_1 = I                          identity                               camera 2 -> [R | t]
    H_2 = diag(1, 1, 1, -1)          reflection x -> -x                     camera 2 -> [R | -t]
    H_3^{-1} = [[I, 0], [v^T, 1]]    twisted pair, plane sent to infinity:  camera 2 -> [R_a R | -t] (after the
                                     the bisector of the two centres         sign step), R_a the half-turn about t
    H_4^{-1} = [[I, 0], [v^T, -1]]   twisted pair composed with H_2         camera 2 -> [R_a R | t]

— the four (R', t') with essential matrix [t']_x R' proportional to [t]_x R (the classical four-fold ambiguity;
R_a = 2 t t^T / ||t||^2 - I).  For m > 2 cameras with distinct centres the vectors v_i = -2 R_i^T t_i / ||t_i||^2
(the inversion of the centre -R_i^T t_i in the sphere of radius sqrt 2) are pairwise distinct, so only H_1, H_2
remain.  :func:`admissible_choices` returns every choice whose v is admissible for *all* cameras.

**Definition 8 and the sign step.**  A H_3^{-1} has U = (I - 2 t t^T / ||t||^2) R with det U = -1: quasi-Euclidean
but not Euclidean.  Multiplying A_i by sign(det U_i) (the text's step) gives [sign(det U_i) U_i | ...] with
determinant +1 and the same principal ray (n_{lambda A} = lambda^4 n_A), so the same chiral domain: a chiral
Euclidean reconstruction, exactly ([R' | t'], R' in SO(3)); no positive rescaling is needed with |delta| = 1.

**The user-facing answer** is :func:`make_euclidean_chiral`: it signs the reconstruction (Lemma 5), normalises
it, tries every admissible choice, decides chirality of each result directly by Definition 1
(:func:`~exactchiral.chirality.domain.decide_definition_1`, points at infinity included) and returns the choice,
the homography in the user's own frame (H = S^{-1} H_j S, which keeps A_1 unchanged), the transformed Euclidean
cameras (verified [R | t] with R in SO(3) exactly) and the Definition 1 witnesses (or, when no choice works, the
failing point of each choice with its Definition 1 certificate).

**Theorems 10 and 11.**  :func:`theorem_10_printed`, :func:`theorem_10_corrected` and :func:`theorem_11_condition`
evaluate the printed and corrected conditions.  As printed, Theorem 10 is wrong in three ways (see the claims
module :mod:`exactchiral.claims.chiral_domain.section5_2` and ERRATA): (a) the last row of H_3 is (-v, 1) =
[2 R^T t / ||t||^2; 1], not r = [-2 R^T t / ||t||^2; 1] (the proof calls r "h_3", but r is the last row of H_3^{-1});
(b) the condition on n_inf applies only when sigma_1 = sigma_2 and the one on r only when sigma_1 != sigma_2
(Lemma 10): the printed "or" drops the case split; (c) "exactly one of the following holds" should be "at least
one".  Corrected: with r' := [2 R^T t / ||t||^2; 1], a chiral Euclidean reconstruction exists iff
sigma_1 = sigma_2 and n_inf in K_Q^* ∪ K_{-Q}^* (q_k4 >= 0 for all k, or <= 0 for all k), or sigma_1 != sigma_2
and r' in K_Q^* ∪ K_{-Q}^* (r'^T q_k >= 0 for all k, or <= 0 for all k).

"There exists a chiral Euclidean reconstruction of P" is read, as in the proofs (they go through Theorem 7), as
"some homography makes (A, Q) a chiral Euclidean reconstruction".
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..errors import CameraError, CertificateFormatError
from ..geometry import N_INF, Arrangement, Camera
from ..numbers import Matrix, Vector, hstack, identity
from ..parse import certificate_vector
from .domain import decide_definition_1
from .reconstruction import Reconstruction, sign_reconstruction

__all__ = [
    "is_rotation", "is_orthogonal", "is_quasi_euclidean", "is_euclidean_camera", "is_euclidean",
    "is_euclidean_up_to_positive_scale", "euclidean_camera", "require_euclidean",
    "normalising_similarity", "Normalisation", "normalise",
    "lemma_9_vector", "lemma_9_solutions", "homography_inverse", "EuclideanChoice", "CHOICE_NAMES",
    "printed_choices", "admissible_choices", "sign_step", "ChoiceVerdict", "EuclideanChiralAnswer",
    "make_euclidean_chiral", "r_printed", "r_corrected", "theorem_10_printed", "theorem_10_corrected",
    "theorem_10_exactly_one", "theorem_11_condition", "check_euclidean_answer", "euclidean_signed_reconstruction",
]

I3 = identity(3)


# --- Euclidean and quasi-Euclidean cameras ----------------------------------------------------------------------

def _as_matrix3(U) -> Matrix:
    U = U if isinstance(U, Matrix) else Matrix(U)
    if U.shape != (3, 3):
        raise CameraError(f"expected a 3x3 matrix, got {U.nrows}x{U.ncols}")
    return U


def is_orthogonal(U) -> bool:
    """U U^T = I exactly (then also U^T U = I and det U = ±1)."""
    U = _as_matrix3(U)
    return U @ U.T == I3


def is_rotation(R) -> bool:
    """R in SO(3): R R^T = I and det R = 1, exactly."""
    R = _as_matrix3(R)
    return is_orthogonal(R) and R.det() == 1


def _camera(A) -> Camera:
    return A if isinstance(A, Camera) else Camera(A)


def is_quasi_euclidean(A) -> bool:
    """Definition 8 (seed 000 §7): A = [U | t] is quasi-Euclidean if U U^T = I."""
    return is_orthogonal(_camera(A).G)


def is_euclidean_camera(A) -> bool:
    """A = [R | t] with R in SO(3), exactly (seed 000 §5.2)."""
    return is_rotation(_camera(A).G)


def is_euclidean_up_to_positive_scale(A) -> bool:
    """A = lambda [R | t] for some lambda > 0 and R in SO(3): G G^T = s I with s > 0 and det G > 0 (lambda = sqrt s
    may be irrational, so the test avoids it)."""
    G = _camera(A).G
    P = G @ G.T
    s = P[0, 0]
    return s > 0 and P == I3 * s and G.det() > 0


def is_euclidean(rec: Reconstruction) -> bool:
    """Every camera of the reconstruction is exactly [R | t] with R in SO(3)."""
    return all(is_euclidean_camera(A) for A in rec.cameras)


def require_euclidean(rec: Reconstruction) -> None:
    for i, A in enumerate(rec.cameras):
        if not is_euclidean_camera(A):
            raise CameraError(f"camera {i + 1} is not Euclidean: seed 000 §5.2 needs A_i = [R | t] with R in SO(3) "
                              "exactly (R R^T = I, det R = 1)")


def euclidean_camera(R, t) -> Camera:
    """The camera [R | t]; a CameraError unless R is in SO(3) exactly."""
    R = _as_matrix3(R)
    if not is_rotation(R):
        raise CameraError("R must be a rotation (R R^T = I, det R = 1) for a Euclidean camera [R | t] (§5.2)")
    return Camera(hstack([R, Vector(t)]))


# --- normalisation A_1 = [I | 0] (Proposition 10 of [6]) ---------------------------------------------------------

def normalising_similarity(A1, scale=1) -> Matrix:
    """S = [[s R_1, s t_1], [0, 1]] for A_1 = [R_1 | t_1] Euclidean and s > 0: A_1 S^{-1} = (1/s) [I | 0]."""
    A1 = _camera(A1)
    if not is_euclidean_camera(A1):
        raise CameraError("the first camera must be Euclidean [R | t], R in SO(3), to be normalised to [I | 0]")
    s = fmpq(scale) if not isinstance(scale, fmpq) else scale
    if not s > 0:
        raise ValueError("the similarity's scale must be positive (a negative determinant reverses chirality)")
    rows = [list(A1.matrix.row(i) * s) for i in range(3)] + [[0, 0, 0, 1]]
    return Matrix(rows)


@dataclass
class Normalisation:
    """``S`` the similarity, ``reconstruction`` = (A S^{-1} s, S Q): cameras rescaled by s > 0 so that they are
    exactly Euclidean, with A_1 = [I | 0]."""

    S: Matrix
    scale: fmpq
    reconstruction: Reconstruction


def normalise(rec: Reconstruction, scale=1) -> Normalisation:
    """Apply the normalising similarity of the first camera to a Euclidean reconstruction."""
    require_euclidean(rec)
    S = normalising_similarity(rec.cameras[0], scale)
    s = fmpq(scale) if not isinstance(scale, fmpq) else scale
    Sinv = S.inverse()
    cams = [Camera(A.matrix @ Sinv * s) for A in rec.cameras]
    pts = [S @ q for q in rec.points]
    return Normalisation(S, s, Reconstruction(Arrangement(cams), pts))


# --- Lemma 9 and the homographies (58)-(61) -----------------------------------------------------------------------

def lemma_9_vector(A) -> Vector:
    """v* = -2 R^T t / ||t||^2 of Lemma 9 for A = [R | t] with t != 0."""
    A = _camera(A)
    t = A.t
    tt = t.dot(t)
    if tt == 0:
        raise CameraError("Lemma 9 needs t != 0 (the camera's centre differs from the centre of [I | 0])")
    return (A.G.T @ t) * (fmpq(-2) / tt)


def lemma_9_solutions(A) -> list:
    """The v of Lemma 9 for which [R + t v^T | delta t] is quasi-Euclidean: [0, -2 R^T t / ||t||^2]."""
    return [Vector([0, 0, 0]), lemma_9_vector(A)]


def homography_inverse(v, delta) -> Matrix:
    """H^{-1} = [[I, 0], [v^T, delta]] (seed 000 §7)."""
    v = Vector(v)
    d = fmpq(delta) if not isinstance(delta, fmpq) else delta
    if d == 0:
        raise ValueError("delta = det H^{-1} must be nonzero")
    return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(v) + [d]])


CHOICE_NAMES = {
    "H_1": "identity (58): every camera stays [R_i | t_i]",
    "H_2": "reflection x -> -x (58), det H_2 = -1: every camera [R_i | t_i] becomes [R_i | -t_i]",
    "H_3": "twisted pair (59): the bisector plane of the two centres goes to infinity; camera 2 becomes "
           "[R_a R | -t] after the sign step (R_a the half-turn about the baseline)",
    "H_4": "twisted pair composed with the reflection (59): camera 2 becomes [R_a R | t]",
}


@dataclass
class EuclideanChoice:
    """One of the homographies (58)–(61): ``H_inv`` = [[I, 0], [v^T, delta]], ``H`` its inverse, ``h`` the last row
    of H, ``delta`` = det H^{-1}."""

    name: str
    v: Vector
    delta: fmpq
    H_inv: Matrix
    H: Matrix
    description: str = ""

    @property
    def h(self) -> Vector:
        return self.H.row(3)


def _choice(name, v, delta) -> EuclideanChoice:
    Hi = homography_inverse(v, delta)
    return EuclideanChoice(name, Vector(v), fmpq(delta), Hi, Hi.inverse(), CHOICE_NAMES[name])


def printed_choices(A2) -> list:
    """H_1, ..., H_4 of (58)–(59) for the second camera A_2 = [R | t] (t != 0), inverses computed exactly."""
    v = lemma_9_vector(A2)
    z = Vector([0, 0, 0])
    return [_choice("H_1", z, 1), _choice("H_2", z, -1), _choice("H_3", v, 1), _choice("H_4", v, -1)]


def admissible_choices(rec: Reconstruction) -> list:
    """The choices (|delta| = 1) whose H makes *every* camera quasi-Euclidean, for a reconstruction with
    A_1 = [I | 0] and Euclidean cameras: v = 0 always; v = v*_i (Lemma 9) when it works for every camera."""
    if rec.cameras[0].matrix != hstack([I3, Vector([0, 0, 0])]):
        raise CameraError("normalise first: the admissible homographies of §7 assume A_1 = [I | 0]")
    z = Vector([0, 0, 0])
    out = [_choice("H_1", z, 1), _choice("H_2", z, -1)]
    cands = []
    for A in list(rec.cameras)[1:]:
        v = lemma_9_vector(A)
        if v not in cands:
            cands.append(v)
    for v in cands:
        if all(is_quasi_euclidean(Camera(A.matrix @ homography_inverse(v, 1))) for A in rec.cameras):
            out += [_choice("H_3", v, 1), _choice("H_4", v, -1)]
    return out


def sign_step(cameras) -> tuple:
    """The §7 step: multiply each quasi-Euclidean A_i = [U_i | t_i] by sign(det U_i).  Returns (cameras, signs);
    a CameraError if some camera is not quasi-Euclidean."""
    out, signs = [], []
    for i, A in enumerate(cameras):
        A = _camera(A)
        if not is_quasi_euclidean(A):
            raise CameraError(f"camera {i + 1} is not quasi-Euclidean (Definition 8: U U^T = I)")
        s = 1 if A.det_G > 0 else -1
        signs.append(s)
        out.append(Camera(A.matrix * s) if s < 0 else A)
    return out, signs


# --- the user-facing answer ---------------------------------------------------------------------------------------

@dataclass
class ChoiceVerdict:
    """Chirality of (A H_j^{-1}, H_j Q) for one choice: ``chiral``; if not, ``point`` (0-based) is a point outside
    D_{A H_j^{-1}} with its Definition 1 ``certificate``."""

    name: str
    chiral: bool
    point: int | None = None
    certificate: dict | None = None


@dataclass
class EuclideanChiralAnswer:
    """Answer of :func:`make_euclidean_chiral`.

    ``possible``: some Euclidean-preserving homography makes the reconstruction chiral.  Then ``choice`` (the name
    "H_1".."H_4" of (58)–(59)), ``description`` (the twisted-pair / reflection reading), ``H`` (in the user's
    frame: (A H^{-1} diag-signs, H Q) is the answer; H = S^{-1} H_j S keeps A_1), ``H_normalised`` = H_j,
    ``S`` the normalising similarity, ``camera_signs`` (the sign(det U_i) step), ``transformed`` (cameras exactly
    [R | t] with R in SO(3), points H q_k^s) and ``witnesses`` (Definition 1 witnesses, one per point).
    Otherwise ``certificate``: ``{"unsignable": ...}`` (Lemma 5) or, per admissible choice, the failing point and
    its Definition 1 certificate for the point H_j q_k^s and the cameras of H_j applied to ``normalised`` (the signed
    reconstruction in the frame A_1 = [I | 0]), with the sign step applied to the cameras.  ``verdicts`` lists every choice tried; ``flips`` the signing of Lemma 5.
    """

    possible: bool
    choice: str | None = None
    description: str = ""
    H: Matrix | None = None
    H_normalised: Matrix | None = None
    S: Matrix | None = None
    camera_signs: list | None = None
    transformed: Reconstruction | None = None
    witnesses: list | None = None
    certificate: dict | None = None
    verdicts: list = field(default_factory=list)
    flips: tuple = ()
    normalised: Reconstruction | None = field(default=None, repr=False)
    signed: Reconstruction | None = field(default=None, repr=False)


def _verdict(rec_n: Reconstruction, ch: EuclideanChoice) -> tuple:
    cams, signs = sign_step([Camera(A.matrix @ ch.H_inv) for A in rec_n.cameras])
    arr = Arrangement(cams)
    pts = [ch.H @ q for q in rec_n.points]
    wits = []
    for k, q in enumerate(pts):
        d = decide_definition_1(q, arr)
        if not d.inside:
            return ChoiceVerdict(ch.name, False, k, d.certificate), None, None
        wits.append(d.witness)
    return ChoiceVerdict(ch.name, True), (cams, signs, pts), wits


def make_euclidean_chiral(rec: Reconstruction, frame: str = "original") -> EuclideanChiralAnswer:
    """Can this Euclidean reconstruction be made chiral by a Euclidean-preserving homography, and by which?

    ``frame`` = "original": the answer's cameras are in the user's frame (H = S^{-1} H_j S, A_1 unchanged);
    "normalised": in the frame A_1 = [I | 0] (H = H_j S).  Every camera of the answer is verified exactly
    Euclidean and every point in front (Definition 1)."""
    if frame not in ("original", "normalised"):
        raise ValueError("frame must be 'original' or 'normalised'")
    require_euclidean(rec)
    sa = sign_reconstruction(rec)
    if not sa.signable:
        return EuclideanChiralAnswer(False, certificate={"unsignable": sa.certificate})
    rs = sa.signed
    nrm = normalise(rs)
    rn = nrm.reconstruction
    verdicts, failing = [], {}
    for ch in admissible_choices(rn):
        vd, data, wits = _verdict(rn, ch)
        verdicts.append(vd)
        if not vd.chiral:
            failing[ch.name] = {"point": vd.point, "definition_1_certificate": vd.certificate}
            continue
        S = nrm.S
        Hn = ch.H
        H = S.inverse() @ Hn @ S if frame == "original" else Hn @ S
        cams0 = [Camera(A.matrix @ H.inverse()) for A in rs.cameras]
        cams, signs = sign_step(cams0)
        out = Reconstruction(Arrangement(cams), [H @ q for q in rs.points])
        wit = []
        for q in out.points:
            d = decide_definition_1(q, out.cameras)
            if not d.inside:  # cannot happen: frames differ by a positive similarity (chirality preserved)
                raise AssertionError("a positive similarity changed chirality")
            wit.append(d.witness)
        if not all(is_euclidean_camera(A) for A in cams):
            raise AssertionError("the transformed cameras are not Euclidean")
        return EuclideanChiralAnswer(True, ch.name, ch.description, H, Hn, S, signs, out, wit, None, verdicts,
                                     sa.flips, rn, rs)
    return EuclideanChiralAnswer(False, certificate={"choices": failing,
                                                     "complete_by": "Lemma 9 (only v = 0 or v = -2 R^T t/||t||^2 "
                                                                    "keep a camera quasi-Euclidean)"},
                                 verdicts=verdicts, flips=sa.flips, S=nrm.S, normalised=rn, signed=rs)


def check_euclidean_answer(rec: Reconstruction, ans: EuclideanChiralAnswer) -> bool:
    """Re-check a "yes": H invertible, each A_i H^{-1} times the reported sign (one sign +-1 per camera) is exactly
    [R | t] with R in SO(3), and each H q_k (for the signed representatives; signs do not matter in P^3) is in D by
    Definition 1.  A "no" is not checked here (``check`` re-checks it choice by choice); wrong types raise
    :class:`~exactchiral.errors.CertificateFormatError`."""
    if not isinstance(ans.possible, bool):
        raise CertificateFormatError(f"possible must be True or False, got {ans.possible!r}")
    if not ans.possible:
        return False
    if ans.H is None or isinstance(ans.H, (str, bytes, dict)) or not hasattr(ans.H, "__iter__") \
            and not isinstance(ans.H, Matrix):
        raise CertificateFormatError(f"H must be a 4x4 matrix, got {type(ans.H).__name__}")
    rows = [certificate_vector(r, f"H row {k}") for k, r in enumerate(ans.H.rows() if isinstance(ans.H, Matrix)
                                                                       else list(ans.H))]
    signs = ans.camera_signs
    if not isinstance(signs, (list, tuple)) or any(isinstance(s, bool) or not isinstance(s, int) for s in signs):
        raise CertificateFormatError(f"camera_signs must be a list of the integers 1 and -1, got {signs!r}")
    if len(rows) != 4 or any(len(r) != 4 for r in rows) or len(signs) != rec.m or any(s not in (1, -1) for s in signs):
        return False
    H = Matrix(rows)
    if H.det() == 0:
        return False
    Hi = H.inverse()
    cams = []
    for A, s in zip(rec.cameras, signs):
        M = A.matrix @ Hi * s
        if not is_rotation(M[:, 0:3]):
            return False
        cams.append(Camera(M))
    arr = Arrangement(cams)
    return all(decide_definition_1(H @ q, arr).inside for q in rec.points)


# --- Theorems 10 and 11 -------------------------------------------------------------------------------------------

def _two_view(rec: Reconstruction):
    if rec.m != 2:
        raise ValueError("Theorem 10 is about two views")
    if rec.cameras[0].matrix != hstack([I3, Vector([0, 0, 0])]):
        raise CameraError("Theorem 10 assumes A_1 = [I | 0]")
    return rec.cameras[1]


def r_printed(A2) -> Vector:
    """r of Theorem 10 as printed: [-2 R^T t / ||t||^2; 1] (= (v, 1), the last row of H_3^{-1})."""
    return Vector(list(lemma_9_vector(A2)) + [1])


def r_corrected(A2) -> Vector:
    """The last row of H_3 (61): (-v, 1) = [2 R^T t / ||t||^2; 1]; the plane r'^T x = 0 is the perpendicular
    bisector of the two centres."""
    return Vector(list(-lemma_9_vector(A2)) + [1])


def _in_dual_union(y: Vector, points) -> bool:
    """y in K_Q^* ∪ K_{-Q}^*: y^T q_k >= 0 for all k, or <= 0 for all k."""
    vals = [y.dot(q) for q in points]
    return all(x >= 0 for x in vals) or all(x <= 0 for x in vals)


def theorem_10_printed(rec: Reconstruction) -> bool:
    """Theorem 10's condition as printed: n_inf in K_Q^* ∪ K_{-Q}^* or r in K_Q^* ∪ K_{-Q}^*, r printed."""
    A2 = _two_view(rec)
    return _in_dual_union(N_INF, rec.points) or _in_dual_union(r_printed(A2), rec.points)


def theorem_10_corrected(rec: Reconstruction) -> bool:
    """Corrected Theorem 10 (signed two-view Euclidean reconstruction, A_1 = [I | 0], distinct centres):
    sigma_1 = sigma_2 and n_inf in K_Q^* ∪ K_{-Q}^*, or sigma_1 != sigma_2 and r' in K_Q^* ∪ K_{-Q}^* with
    r' = [2 R^T t / ||t||^2; 1] the last row of H_3."""
    A2 = _two_view(rec)
    s1, s2 = rec.signs()
    if s1 == s2:
        return _in_dual_union(N_INF, rec.points)
    return _in_dual_union(r_corrected(A2), rec.points)


def theorem_10_exactly_one(rec: Reconstruction, r: Vector | None = None) -> dict:
    """The "Equivalently" sentence of Theorem 10 read literally: the four statements P1 = "q_k4 >= 0 for all k",
    P2 = "q_k4 <= 0 for all k", P3 = "r^T q_k >= 0 for all k", P4 = "r^T q_k <= 0 for all k" (r printed unless
    given), how many hold, and whether exactly one does."""
    A2 = _two_view(rec)
    r = r_printed(A2) if r is None else r
    P = [all(q[3] >= 0 for q in rec.points), all(q[3] <= 0 for q in rec.points),
         all(r.dot(q) >= 0 for q in rec.points), all(r.dot(q) <= 0 for q in rec.points)]
    per_point = [sum([q[3] >= 0, q[3] <= 0, r.dot(q) >= 0, r.dot(q) <= 0]) for q in rec.points]
    return {"P": P, "count": sum(P), "exactly_one": sum(P) == 1, "at_least_one": any(P),
            "per_point_counts": per_point, "per_point_exactly_one": all(c == 1 for c in per_point)}


def theorem_11_condition(rec: Reconstruction) -> bool:
    """Theorem 11's condition: sigma_i = sigma_j for all i, j, and q_k4 >= 0 for all k or q_k4 <= 0 for all k."""
    sig = rec.signs()
    return len(set(sig)) == 1 and _in_dual_union(N_INF, rec.points)


# --- generators ---------------------------------------------------------------------------------------------------

def _sign_modes():
    return ("free", "pos", "neg", "mixed")


def euclidean_signed_reconstruction(src, m: int = 2, n: int = 4, sigma=None, normalised: bool = True,
                                    height: int = 4, modes: dict | None = None, infinite: bool | None = None
                                    ) -> Reconstruction:
    """A signed Euclidean reconstruction: exact rational rotations, A_1 = [I | 0] when ``normalised``, distinct
    centres; the sign pattern sigma (given or drawn) first, then the points, each drawn around an exact witness
    of its own open cone {sigma_i n_i^T q > 0, plus the point's extra sign targets} and kept only if it has
    those signs (rejection).

    Extra sign targets (to reach both sides of Theorems 10/11): ``modes`` maps a form name — "q4" (n_inf),
    and for two normalised views "r" (printed r) and "r'" (corrected r') — to "free", "pos", "neg" or "mixed"
    (drawn when not given).  "mixed" alternates the sign over the points.  With ``infinite`` (drawn when None)
    some points lie at infinity (q_4 = 0, when the q4 mode allows it), and with "r'" not "mixed" some may lie on
    the plane r'^T q = 0 that H_3 sends to infinity."""
    from .. import generate as gen
    from ..cones import feasible

    for _ in range(60):
        first = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]) if normalised else gen.euclidean_camera(src, height)
        cams = [first]
        while len(cams) < m:
            A = gen.euclidean_camera(src, height)
            if A.t.dot(A.t) == 0 and normalised:
                continue
            cams.append(A)
        try:
            arr = Arrangement(cams)
        except Exception:
            continue
        sig = list(sigma) if sigma is not None else [src.choice((1, -1)) for _ in range(m)]
        forms = {"q4": N_INF}
        if normalised and m == 2:
            forms["r"] = r_printed(cams[1])
            forms["r'"] = r_corrected(cams[1])
        md = dict(modes or {})
        for f in forms:
            md.setdefault(f, src.choice(_sign_modes()))
        inf = src.boolean() if infinite is None else infinite
        base = [list(nv * s) for nv, s in zip(arr.rays, sig)]
        pts = []
        for k in range(n):
            strict, equal = list(base), []
            noise_zero = [False] * 4
            for f, vec_f in forms.items():
                mode = md[f]
                if mode == "free":
                    continue
                s = (1 if k % 2 == 0 else -1) if mode == "mixed" else (1 if mode == "pos" else -1)
                zero_ok = mode != "mixed" and src.integer(0, 3) == 0
                if f == "q4" and inf and zero_ok:
                    equal.append(list(vec_f))
                    noise_zero[3] = True
                elif f == "r'" and zero_ok and src.integer(0, 2) == 0:
                    equal.append(list(vec_f))
                else:
                    strict.append(list(vec_f * s))
            res = feasible(strict=strict, equal=equal or None, n=4)
            if not res.feasible:
                break
            y = res.witness.primitive()
            for _ in range(40):
                noise = gen.integer_vector(src, 4, height, nonzero=False)
                if noise_zero[3]:
                    noise = Vector(list(noise[0:3]) + [0])
                q = y * (src.integer(2, 5) * 4) + noise
                if equal and any(Vector(e).dot(q) != 0 for e in equal):
                    q = y * src.integer(1, 5)
                if q.is_zero():
                    continue
                if all(Vector(r).dot(q) > 0 for r in strict) and all(Vector(e).dot(q) == 0 for e in equal):
                    pts.append(q)
                    break
            else:
                break
        if len(pts) == n:
            return Reconstruction(arr, pts)
    raise gen.GenerationFailed("no signed Euclidean reconstruction with these sign targets")


# --- cameras alone (rigs and panoramas: coincident centres allowed) -----------------------------------------------

def admissible_choices_for_cameras(cameras) -> tuple:
    """The Euclidean-preserving homographies of §7 for Euclidean cameras [R_i | t_i] given alone, centres allowed
    to coincide (rigs, panoramas): ``(S, choices, free)``.  ``S`` is the normalising similarity of the first
    camera (A_1 S^{-1} = [I | 0]); in that frame a camera with t_i = 0 (centre at camera 1's) stays [R_i | 0]
    under every H^{-1} = [[I, 0], [v^T, delta]], and one with t_i != 0 stays quasi-Euclidean iff v = 0 or
    v = v*_i = -2 R_i^T t_i / ||t_i||^2 (Lemma 9).  ``choices``: the :class:`EuclideanChoice` (in the normalised
    frame) whose v works for every camera, |delta| = 1; ``free``: True when every centre coincides with camera 1's,
    so that every v is admissible (then ``choices`` is empty and the question is linear in v)."""
    cams = [_camera(A) for A in cameras]
    for i, A in enumerate(cams):
        if not is_euclidean_camera(A):
            raise CameraError(f"camera {i + 1} is not Euclidean: §5.2 needs [R | t] with R in SO(3) exactly")
    S = normalising_similarity(cams[0])
    Sinv = S.inverse()
    normed = [Camera(A.matrix @ Sinv) for A in cams]
    moved = [A for A in normed[1:] if not A.t.is_zero()]
    if not moved:
        return S, [], True
    z = Vector([0, 0, 0])
    cands = [z] + [v for v in [lemma_9_vector(moved[0])] if all(lemma_9_vector(A) == v for A in moved)]
    out = []
    for v in cands:
        if all(is_quasi_euclidean(Camera(A.matrix @ homography_inverse(v, 1))) for A in normed):
            names = ("H_1", "H_2") if v.is_zero() else ("H_3", "H_4")
            out += [_choice(names[0], v, 1), _choice(names[1], v, -1)]
    return S, out, False
