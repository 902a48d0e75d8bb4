"""The synthetic experiments of seed 002 §2:4.5 (Graphs 1-9, Fig. 2.8) and a synthetic stand-in for the real-image
experiment of §2:4.6 (Graph 10), in float64, to the report's description.  The full-size runs are
``examples/triangulation_experiments.py``; the claims of ``part2_4_experiments`` run small seeded versions.

**Configuration 1** (the report's numbers; Fig. 2.8 left): K = diag(700, 700, 1) for both cameras (principal point
0, a 700 x 700 image), P = K [I | 0] at the origin and P' = K [I | -c'] with c' = (0, 0, 1): a baseline of 1 unit
along the common optical axis ("a robot moving down a corridor, looking straight ahead"), so both epipoles are at
the image centres.  The points are uniform in a ball of radius 0.05 whose centre lies on the baseline, 0.15 (near)
or 0.55 (far) units beyond the front camera P' (§2:4.5 gives "the distance between the centre of the point sphere and
the projection centre of the second camera"; its later "in front of the first camera" names the front camera
differently -- the geometry is the same).  **Configuration 2** (Fig. 2.8 right; the report gives no numbers, these
are ours): P' = K [R | -R c'] with c' = (1, 0, 0) and R a rotation by about 2 degrees about the y axis (nearly parallel
cameras, as in aerial imaging), points uniform in a ball of radius 0.25 D about (0.5, 0, D), roughly equidistant
from both cameras, D = 2, 4, 8.

**Protocol**: 50 points visible in both images (|x|, |y| < 350 pixels), each reconstructed 100 times per noise
level (5000 trials), Gaussian noise of standard deviation sigma = 1..10 pixels in each coordinate.  Frames: the
Euclidean one (no transformation); affine and projective ones chosen, as in the report, so that the first camera
becomes [I | 0]: ``H^{-1} = [[M^{-1}, 0], [v^T, 1]]`` with M = diag(700, 700, 1), v = 0 (affine: H = diag(700, 700,
1, 1)) or v = M^{-1} g with g = :data:`PROJECTIVE_G` (projective: the plane g . x = 1, which sends to infinity, stays
well away from the cameras and the points -- our choice; the report does not give its H).  The methods run on the
transformed cameras and the noisy points; their answers are mapped back by H^{-1}.

**Errors**: 3D error = distance to the true point (space units); 2D error of a trial = (d + d') / 2, the mean of the
two image distances between the measured and the reprojected points (pixels) -- with this definition Poly-Abs, which
minimises d + d' over corrected pairs, is optimal trial by trial, as Graph 3 says ("optimized for this task").
Statistics per noise level: RMS, mean and median over the trials.  The iterative methods fall back to Poly where they
have not converged within 10 iterations (the report's protocol); their non-convergence rate is recorded, and the
statistics over converged trials only (Graph 4) as well.

**Graph 10 stand-in** (:func:`calibration_stand_in`): the report used a real image pair of a calibration object
(dark squares; epipoles far from the images) with a projective frame computed once from noiseless data.  Ours:
a synthetic jig -- the corners of 4 x 4 squares (side 1 unit, spacing 2) on two perpendicular planes, 128 points
-- seen by two cameras 40 units away with a baseline of 4 units and a small convergence (epipoles far outside the
images), K = [[1000, 0, 256], [0, 1000, 256], [0, 0, 1]]; the projective frame is the one §2:2's reconstruction
method gives from the noiseless data (:func:`reconstruction_frame`: F, its SVD factorisation, P = [I | 0],
P' = [M | t]); noise 0.02..2 pixels; 10 runs per level; the error is the mean 3D error in units of the square's
side.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..floating import fundamental_theory as fft
from . import triangulation_methods_float as tmf

__all__ = ["K", "PROJECTIVE_G", "FRAMES", "Scene", "configuration_1", "configuration_2", "sample_points",
           "frame_homography", "Trials", "run_level", "run_experiment", "calibration_stand_in", "run_stand_in",
           "reconstruction_frame", "summarise", "GRAPHS",
           "METHOD_NAMES"]

K = np.diag([700.0, 700.0, 1.0])
PROJECTIVE_G = np.array([0.3, 0.2, 0.4])
FRAMES = ("euclidean", "affine", "projective")
METHOD_NAMES = ("Poly", "Poly-Abs", "Linear-Eigen", "Linear-LS", "Iterative-Eigen", "Iterative-LS", "Mid-point")


@dataclass
class Scene:
    """Two cameras (3 x 4), the ball of points (centre (3,), radius), the image half-size, a name."""

    P1: np.ndarray
    P2: np.ndarray
    centre: np.ndarray
    radius: float
    half: float = 350.0
    name: str = ""


def configuration_1(distance: float = 0.15) -> Scene:
    """Configuration 1 (module docstring): the sphere centre ``distance`` beyond the front camera."""
    P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = K @ np.hstack([np.eye(3), -np.array([[0.0], [0.0], [1.0]])])
    return Scene(P1, P2, np.array([0.0, 0.0, 1.0 + distance]), 0.05, name=f"configuration 1, {distance}")


#: the rotation of configuration 2's second camera: the unit quaternion (57, 0, -1, 0) / |.|, a rotation about the
#: y axis by 2 atan(1/57) = 2.0099 degrees (rational, so that the exact claims can use the same cameras)
CONFIGURATION_2_QUATERNION = (57, 0, -1, 0)


def quaternion_rotation(q) -> np.ndarray:
    """R = M(a, b, c, d) / (a^2 + b^2 + c^2 + d^2) (the formula of :func:`exactchiral.generate.rotation`)."""
    a, b, c, d = q
    n = a * a + b * b + c * c + d * d
    M = [[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
         [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
         [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]
    return np.array(M, float) / n


def configuration_2(depth: float = 4.0) -> Scene:
    """Configuration 2 (module docstring; our numbers)."""
    R = quaternion_rotation(CONFIGURATION_2_QUATERNION)
    c = np.array([1.0, 0.0, 0.0])
    P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = K @ np.hstack([R, -(R @ c)[:, None]])
    return Scene(P1, P2, np.array([0.5, 0.0, depth]), 0.25 * depth, name=f"configuration 2, depth {depth}")


def _project(P, X):
    y = np.hstack([X, np.ones((len(X), 1))]) @ P.T
    return y[:, :2] / y[:, 2:3], y[:, 2]


def sample_points(scene: Scene, n: int, rng) -> np.ndarray:
    """n points uniform in the scene's ball, in front of both cameras and inside both images."""
    out = []
    while len(out) < n:
        v = rng.normal(size=(4 * n, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        r = scene.radius * rng.uniform(size=(4 * n, 1)) ** (1 / 3)
        X = scene.centre + v * r
        ok = np.ones(len(X), bool)
        for P in (scene.P1, scene.P2):
            u, w = _project(P, X)
            ok &= (w > 0) & (np.abs(u) < scene.half).all(axis=1)
        out.extend(X[ok])
    return np.array(out[:n])


def frame_homography(frame: str, P1: np.ndarray = None) -> np.ndarray:
    """H of the frame (module docstring): identity, diag(700, 700, 1, 1), or the projective one; first camera
    [M | 0] -> [I | 0] for the affine and projective frames."""
    if frame == "euclidean":
        return np.eye(4)
    Hinv = np.eye(4)
    Hinv[:3, :3] = np.linalg.inv(K)
    if frame == "projective":
        Hinv[3, :3] = np.linalg.inv(K) @ PROJECTIVE_G   # v = M^{-1} g: the plane g . x = 1 goes to infinity
    elif frame != "affine":
        raise ValueError(f"unknown frame {frame!r}; expected one of {FRAMES}")
    return np.linalg.inv(Hinv)


@dataclass
class Trials:
    """Per method: e3 (trials,) 3D errors, e2 (trials,) 2D errors (mean of the two image distances), and for the
    iterative methods ``converged`` (trials,)."""

    e3: dict = field(default_factory=dict)
    e2: dict = field(default_factory=dict)
    converged: dict = field(default_factory=dict)

    def stat(self, method: str, what: str = "e3", how: str = "rms", converged_only: bool = False) -> float:
        v = getattr(self, what)[method]
        if converged_only and method in self.converged:
            v = v[self.converged[method]]
        if how == "rms":
            return float(np.sqrt(np.mean(v ** 2)))
        if how == "mean":
            return float(np.mean(v))
        if how == "median":
            return float(np.median(v))
        raise ValueError(how)

    def nonconvergence(self, method: str) -> float:
        return float(1 - np.mean(self.converged[method]))


def _triangulate_all(Q1, Q2, p1, p2, methods) -> tuple:
    out, conv = {}, {}
    poly = None
    for m in methods:
        if m in ("Iterative-Eigen", "Iterative-LS"):
            fn = tmf.iterative_eigen if m == "Iterative-Eigen" else tmf.iterative_ls
            r = fn(Q1, Q2, p1, p2)
            X = r.X.copy()
            if not r.converged.all():   # the report's backup: Poly where 10 iterations did not converge
                if poly is None:
                    poly = tmf.poly(Q1, Q2, p1, p2)
                X[~r.converged] = poly[~r.converged]
            out[m], conv[m] = X, r.converged
        else:
            X = tmf.triangulate(m, Q1, Q2, p1, p2)
            if m == "Poly":
                poly = X
            out[m] = X
    return out, conv


def run_level(scene: Scene, X: np.ndarray, sigma: float, reps: int, frame: str, rng, methods=METHOD_NAMES,
              H: np.ndarray | None = None) -> Trials:
    """All trials of one noise level in one frame: every point of X (n, 3) reconstructed ``reps`` times."""
    H = frame_homography(frame) if H is None else H
    Hinv = np.linalg.inv(H)
    Xt = np.repeat(X, reps, axis=0)
    u1, _ = _project(scene.P1, Xt)
    u2, _ = _project(scene.P2, Xt)
    p1 = u1 + rng.normal(0, sigma, u1.shape)
    p2 = u2 + rng.normal(0, sigma, u2.shape)
    Q1, Q2 = scene.P1 @ Hinv, scene.P2 @ Hinv
    pts, conv = _triangulate_all(Q1, Q2, p1, p2, methods)
    tr = Trials(converged=conv)
    for m, Xf in pts.items():
        Xe = Xf @ Hinv.T
        with np.errstate(divide="ignore", invalid="ignore"):
            Xa = Xe[:, :3] / Xe[:, 3:4]
        e3 = np.linalg.norm(Xa - Xt, axis=1)
        d1, d2 = tmf.reprojection_distances(scene.P1, scene.P2, p1, p2, Xe)
        tr.e3[m] = np.where(np.isfinite(e3), e3, np.inf)
        e2 = (d1 + d2) / 2
        tr.e2[m] = np.where(np.isfinite(e2), e2, np.inf)
    return tr


def run_experiment(scene: Scene, sigmas, n_points: int = 50, reps: int = 100, frames=FRAMES, seed: int = 0,
                   methods=METHOD_NAMES) -> dict:
    """{frame: {sigma: Trials}} for one scene: the same points and noise draws in every frame (the seed of each
    level is fixed, so the frames see identical data)."""
    rng = np.random.default_rng(seed)
    X = sample_points(scene, n_points, rng)
    out = {f: {} for f in frames}
    for k, s in enumerate(sigmas):
        for f in frames:
            out[f][s] = run_level(scene, X, s, reps, f, np.random.default_rng([seed, k]), methods)
    return out


# --- Graph 10: the synthetic stand-in ------------------------------------------------------------------------

def calibration_stand_in() -> tuple:
    """(P1, P2, X (128, 3)): the jig and cameras of the module docstring."""
    corners = []
    for a in range(4):
        for b in range(4):
            for da, db in ((0, 0), (1, 0), (0, 1), (1, 1)):
                s, t = 2.0 * a + da, 2.0 * b + db
                corners.append((s, t))
    corners = np.array(corners[:64])
    left = np.stack([np.zeros(64), corners[:, 1] - 4.0, corners[:, 0]], 1)        # the plane x = 0
    right = np.stack([corners[:, 0], corners[:, 1] - 4.0, np.zeros(64)], 1)       # the plane z = 0
    X = np.vstack([left, right])
    Kc = np.array([[1000.0, 0, 256], [0, 1000.0, 256], [0, 0, 1]])
    target = np.array([3.5, 0.0, 3.5])

    def look_at(c):
        z = target - c
        z /= np.linalg.norm(z)
        x = np.cross([0, 1.0, 0], z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.vstack([x, y, z])
        return Kc @ np.hstack([R, -(R @ c)[:, None]])

    d = np.array([1.0, 0.0, 1.0]) / np.sqrt(2)
    side = np.array([1.0, 0.0, -1.0]) / np.sqrt(2)
    c1 = target - 40 * d - 2 * side + np.array([0, 3.0, 0])
    c2 = target - 40 * d + 2 * side + np.array([0, 3.0, 0])
    return look_at(c1), look_at(c2), X


def reconstruction_frame(P1: np.ndarray, P2: np.ndarray) -> tuple:
    """The projective frame of §2:2's reconstruction from F (computed once, from noiseless data): F from the
    cameras, its SVD factorisation F = [t]_x M (:func:`exactchiral.floating.fundamental_theory.svd_factorisation`),
    Q1 = [I | 0], Q2 = [M | t]; and H with P1 H^{-1} ~ Q1, P2 H^{-1} ~ Q2 (the null vector of the 24 x 18 linear
    system in (H^{-1}, a, b): P1 H^{-1} = a Q1, P2 H^{-1} = b Q2).  Returns (H, Q1, Q2)."""
    F = tmf.fundamental_from_cameras(P1, P2)
    _, M, t = fft.svd_factorisation(F)
    Q1, Q2 = np.hstack([np.eye(3), np.zeros((3, 1))]), np.hstack([M, t[:, None]])
    rows = []
    for P, Q, k in ((P1, Q1, 16), (P2, Q2, 17)):
        for r in range(3):
            for c in range(4):
                row = np.zeros(18)
                row[4 * np.arange(4) + c] = P[r]
                row[k] = -Q[r, c]
                rows.append(row)
    Hinv = np.linalg.svd(np.array(rows))[2][-1][:16].reshape(4, 4)
    return np.linalg.inv(Hinv), Q1, Q2


def run_stand_in(sigmas, runs: int = 10, seed: int = 0, methods=METHOD_NAMES) -> dict:
    """{method: {sigma: mean 3D error over all points and runs}}: triangulation in the projective frame of
    :func:`reconstruction_frame` (computed once from the noiseless cameras, as in §2:4.6), errors measured after
    mapping back by H^{-1}, in units of the square's side (1)."""
    P1, P2, X = calibration_stand_in()
    H, Q1, Q2 = reconstruction_frame(P1, P2)
    Hinv = np.linalg.inv(H)
    out = {m: {} for m in methods}
    u1, _ = _project(P1, X)
    u2, _ = _project(P2, X)
    for k, s in enumerate(sigmas):
        r = np.random.default_rng([seed, k])
        acc = {m: [] for m in methods}
        for _ in range(runs):
            p1 = u1 + r.normal(0, s, u1.shape)
            p2 = u2 + r.normal(0, s, u2.shape)
            pts, _ = _triangulate_all(Q1, Q2, p1, p2, methods)
            for m, Xf in pts.items():
                Xe = Xf @ Hinv.T
                acc[m].append(np.linalg.norm(Xe[:, :3] / Xe[:, 3:4] - X, axis=1))
        for m in methods:
            out[m][s] = float(np.mean(np.concatenate(acc[m])))
    return out


def summarise(results: dict) -> dict:
    """{frame: {method: {stat: [value per sigma]}}} with stats rms3, mean3, median3, rms2, mean2, median2 (and for
    the iterative methods nonconv, rms2_conv, mean2_conv: over converged trials only), plus "sigmas"."""
    out = {}
    for frame, levels in results.items():
        sig = list(levels)
        out[frame] = {"sigmas": sig}
        for m in next(iter(levels.values())).e3:
            d = {}
            for what in ("e3", "e2"):
                for how in ("rms", "mean", "median"):
                    d[f"{how}{what[1]}"] = [levels[s].stat(m, what, how) for s in sig]
            if m in next(iter(levels.values())).converged:
                d["nonconv"] = [levels[s].nonconvergence(m) for s in sig]
                for how in ("rms", "mean"):
                    d[f"{how}2_conv"] = [levels[s].stat(m, "e2", how, converged_only=True) for s in sig]
                    d[f"{how}3_conv"] = [levels[s].stat(m, "e3", how, converged_only=True) for s in sig]
            out[frame][m] = d
    return out


# --- the report's conclusions as statistics ------------------------------------------------------------------
#
# Each function takes summaries (:func:`summarise`) and returns [(statement, holds, numbers)], one entry per part of
# the graph's commentary that is checked.  Curves "from the bottom" are compared by their area (the sum over the
# noise levels run); "almost equal" / "indistinguishable" / "very bad" are the thresholds below (our reading).

ALMOST_EQUAL = 1.5       # "all perform almost equally": areas within this factor of the smallest
INDISTINGUISHABLE = 1.05  # "almost indistinguishable" / "identical": areas within 5 %
VERY_BAD = 3.0           # "very bad performers": at least this factor above, at every level


def area(S: dict, frame: str, method: str, stat: str) -> float:
    return float(np.sum(S[frame][method][stat]))


def _ratio(a: float, b: float) -> float:
    return max(a, b) / min(a, b) if min(a, b) > 0 else float("inf")


def _fmt(d: dict) -> str:
    return ", ".join(f"{k} {v:.4g}" for k, v in d.items())


def graph_1(near: dict, stat: str = "rms3") -> list:
    """3D error, Euclidean, near points (RMS; ``stat`` "median3" for the medians the report also computed)."""
    a = {m: area(near, "euclidean", m, stat) for m in METHOD_NAMES}
    best3 = [a[m] for m in ("Mid-point", "Linear-LS", "Iterative-LS")]
    return [("all methods perform almost equally", max(a.values()) <= ALMOST_EQUAL * min(a.values()), _fmt(a)),
            ("Mid-point, Linear-LS and Iterative-LS are almost indistinguishable",
             max(best3) <= INDISTINGUISHABLE * min(best3), _fmt({k: a[k] for k in ("Mid-point", "Linear-LS",
                                                                                  "Iterative-LS")})),
            ("they are (marginally) the best", max(best3) <= INDISTINGUISHABLE * min(a.values()), _fmt(a)),
            ("Poly is marginally worse than them", min(best3) < a["Poly"] <= ALMOST_EQUAL * min(best3),
             f"Poly {a['Poly']:.4g}")]


def graph_2(far: dict, stat: str = "rms3") -> list:
    """3D error, Euclidean, far points (RMS)."""
    a = {m: area(far, "euclidean", m, stat) for m in METHOD_NAMES}
    return [("Linear-LS is the bottom curve", a["Linear-LS"] <= INDISTINGUISHABLE * min(a.values()), _fmt(a)),
            ("Mid-point and Iterative-LS are identical with Linear-LS",
             _ratio(a["Mid-point"], a["Linear-LS"]) <= INDISTINGUISHABLE and
             _ratio(a["Iterative-LS"], a["Linear-LS"]) <= INDISTINGUISHABLE, _fmt(a)),
            ("Iterative-Eigen is identical with Linear-Eigen",
             _ratio(a["Iterative-Eigen"], a["Linear-Eigen"]) <= INDISTINGUISHABLE, _fmt(a)),
            ("then Poly-Abs, below Poly and Linear-Eigen", a["Linear-LS"] <= a["Poly-Abs"] <
             min(a["Poly"], a["Linear-Eigen"]), _fmt(a))]


def graph_3(near: dict) -> list:
    """2D error (mean), Euclidean, near points."""
    S = near["euclidean"]
    n = len(near["euclidean"]["sigmas"])
    pa = S["Poly-Abs"]["mean2"]
    good = ("Poly", "Iterative-LS", "Iterative-Eigen")
    bad = ("Linear-Eigen", "Linear-LS", "Mid-point")
    return [("Poly-Abs performs best", all(pa[k] <= min(S[m]["mean2"][k] for m in METHOD_NAMES) for k in range(n)),
             f"Poly-Abs {pa}"),
            ("Poly, Iterative-LS and Iterative-Eigen are almost indistinguishable",
             all(max(S[m]["mean2"][k] for m in good) <= INDISTINGUISHABLE * min(S[m]["mean2"][k] for m in good)
                 for k in range(n)), _fmt({m: area(near, "euclidean", m, "mean2") for m in good})),
            ("Linear-Eigen, Linear-LS and Mid-point are very bad", all(S[m]["mean2"][k] >= VERY_BAD *
                                                                       S["Poly"]["mean2"][k] for m in bad
                                                                       for k in range(n)),
             _fmt({m: area(near, "euclidean", m, "mean2") for m in bad}))]


def graph_4(near: dict, max_rate: float = 0.15) -> list:
    """Iterative-Eigen, Euclidean vs projective 2D error (mean over converged trials), non-convergence; Poly."""
    e = near["euclidean"]["Iterative-Eigen"]["mean2_conv"]
    p = near["projective"]["Iterative-Eigen"]["mean2_conv"]
    nc = near["projective"]["Iterative-Eigen"]["nonconv"]
    pe, pp = near["euclidean"]["Poly"]["mean2"], near["projective"]["Poly"]["mean2"]
    return [("Iterative-Eigen is almost projective-invariant (the curves almost the same)",
             all(_ratio(a, b) <= ALMOST_EQUAL for a, b in zip(e, p)), f"euclidean {e}, projective {p}"),
            (f"it fails to converge occasionally (at most {max_rate:.0%} of the trials), more often at higher "
             "noise, and only in the unstable projective frame",
             max(nc) <= max_rate and nc[-1] > nc[0] and max(near["euclidean"]["Iterative-Eigen"]["nonconv"]) == 0,
             f"non-convergence {nc}"),
            ("Poly is exactly projective-invariant (the curves superimposed)",
             all(abs(a - b) <= 1e-6 * a for a, b in zip(pe, pp)), f"euclidean {pe}, projective {pp}")]


def graph_5(near: dict) -> list:
    """2D error (RMS), projective, near points."""
    S = near["projective"]
    n = len(S["sigmas"])
    return [("Poly is the bottom curve, below Iterative-Eigen and Iterative-LS",
             all(S["Poly"]["rms2"][k] <= min(S["Iterative-Eigen"]["rms2"][k], S["Iterative-LS"]["rms2"][k])
                 for k in range(n)), _fmt({m: area(near, "projective", m, "rms2") for m in
                                           ("Poly", "Iterative-Eigen", "Iterative-LS")})),
            ("Poly-Abs performs almost identically with Poly",
             _ratio(area(near, "projective", "Poly-Abs", "rms2"), area(near, "projective", "Poly", "rms2")) <= 1.25,
             _fmt({m: area(near, "projective", m, "rms2") for m in ("Poly", "Poly-Abs")})),
            ("full Y-scale 20 pixels: these curves stay below 20 pixels",
             max(max(S[m]["rms2"]) for m in ("Poly", "Poly-Abs", "Iterative-Eigen", "Iterative-LS")) <= 20,
             _fmt({m: max(S[m]["rms2"]) for m in ("Poly", "Poly-Abs", "Iterative-Eigen", "Iterative-LS")}))]


def graph_6(near: dict) -> list:
    """2D error (mean), projective, near points, the other methods."""
    a = {m: area(near, "projective", m, "mean2") for m in ("Poly-Abs", "Linear-Eigen", "Linear-LS", "Mid-point")}
    S = near["projective"]
    return [("from the bottom: Poly-Abs, Linear-Eigen, Linear-LS, Mid-point",
             a["Poly-Abs"] < a["Linear-Eigen"] < a["Linear-LS"] < a["Mid-point"], _fmt(a)),
            ("non-invariance is serious: Mid-point at least 10 times Poly-Abs at every level",
             all(m >= 10 * p for m, p in zip(S["Mid-point"]["mean2"], S["Poly-Abs"]["mean2"])),
             f"Mid-point {S['Mid-point']['mean2']}")]


def graph_7(near: dict, stat: str = "rms3") -> list:
    """3D error (RMS), projective, near points."""
    a = {m: area(near, "projective", m, stat) for m in ("Poly-Abs", "Poly", "Iterative-Eigen", "Iterative-LS")}
    S = near["projective"]
    return [("Poly-Abs performs marginally better than Poly", a["Poly-Abs"] <= a["Poly"] <= ALMOST_EQUAL *
             a["Poly-Abs"], _fmt(a)),
            ("full Y-scale 0.5 units: Poly and Poly-Abs stay below 0.5",
             max(max(S["Poly"][stat]), max(S["Poly-Abs"][stat])) <= 0.5,
             _fmt({m: max(S[m][stat]) for m in ("Poly", "Poly-Abs")}))]


def graph_8(near: dict, stat: str = "rms3") -> list:
    """3D error (RMS), projective, near points, the other methods."""
    a = {m: area(near, "projective", m, stat) for m in ("Poly-Abs", "Linear-Eigen", "Linear-LS", "Mid-point")}
    S = near["projective"]
    return [("Poly-Abs is the bottom curve of these", a["Poly-Abs"] <= min(a.values()) * INDISTINGUISHABLE, _fmt(a)),
            ("Mid-point is the top curve, far above from the lowest noise level on",
             a["Mid-point"] == max(a.values()) and S["Mid-point"][stat][0] >= 5 * S["Poly-Abs"][stat][0],
             f"Mid-point {S['Mid-point']['rms3']}")]


def graph_9(near: dict) -> list:
    """Affine invariance of the iterative methods (2D error, mean)."""
    ie, ia = near["euclidean"]["Iterative-Eigen"]["mean2"], near["affine"]["Iterative-Eigen"]["mean2"]
    le, la = near["euclidean"]["Iterative-LS"]["mean2"], near["affine"]["Iterative-LS"]["mean2"]
    sig = near["affine"]["sigmas"]
    return [("Iterative-LS is precisely affine-invariant (Euclidean and affine curves superimposed)",
             all(abs(a - b) <= 1e-6 * a for a, b in zip(le, la)), f"euclidean {le}, affine {la}"),
            ("Iterative-Eigen is not (but almost): its affine curve is above its Euclidean one and the Iterative-LS "
             "curve", all(a > max(b, c) for s, a, b, c in zip(sig, ia, ie, le) if s >= 3) and
             all(_ratio(a, b) <= ALMOST_EQUAL for a, b in zip(ia, ie)), f"affine {ia}, euclidean {ie}")]


def graph_10(stand: dict, low: float = 0.02) -> list:
    """Mid-point above Poly; the linear and iterative methods close to Poly; small error at the 0.02 pixel level."""
    sig = sorted(stand["Poly"])
    high = [s for s in sig if s > low]
    close = {m: max(_ratio(stand[m][s], stand["Poly"][s]) for s in high)
             for m in ("Linear-LS", "Linear-Eigen", "Iterative-LS", "Iterative-Eigen")}
    return [("Mid-point (above) has a larger reconstruction error than Poly", all(stand["Mid-point"][s] >
                                                                                    stand["Poly"][s] for s in high),
             _fmt({f"{s}": stand["Mid-point"][s] / stand["Poly"][s] for s in high})),
            ("Linear-LS, Linear-Eigen, Iterative-LS and Iterative-Eigen give results close to Poly (within a factor "
             f"{ALMOST_EQUAL})", all(v <= ALMOST_EQUAL for v in close.values()), _fmt(close)),
            ("at the matches' own accuracy (0.02 pixels) the error is small (< 0.05 squares), and it grows with "
             "the noise", stand["Poly"][low] < 0.05 and all(stand["Poly"][a] < stand["Poly"][b]
                                                            for a, b in zip(sig, sig[1:])),
             _fmt({f"{s}": stand["Poly"][s] for s in sig}))]


def configuration_2_benign(S: dict) -> list:
    """Configuration 2 (Euclidean frame, 3D RMS): most methods work relatively well."""
    a = {m: area(S, "euclidean", m, "rms3") for m in METHOD_NAMES}
    good = [m for m in METHOD_NAMES if a[m] <= ALMOST_EQUAL * min(a.values())]
    return [("most methods work relatively well (3D error within a factor 1.5 of the best)", len(good) >= 5,
             _fmt(a))]


GRAPHS = {1: graph_1, 2: graph_2, 3: graph_3, 4: graph_4, 5: graph_5, 6: graph_6, 7: graph_7, 8: graph_8,
          9: graph_9, 10: graph_10}
