"""The experiments of seed 002 §2:3.6 on the synthetic analogues of :mod:`.eight_point_scenes` (float).

The report's protocol (§2:3.6, "Graphical Presentation of the Results"): the matched points of an image pair are
fixed data; for each number of points N (from 8 to three quarters of the matches) the algorithms are run on
randomly selected subsets of N matches (100 per N in the report), and each estimate is scored by the average
point-to-epipolar-line distance over **all** the matches, in both images (:func:`~exactchiral.floating.
eight_point.mean_epipolar_distance`).  Here the "matched points" are one seeded noisy observation of the scene
(:func:`.eight_point_scenes.observe`); the subsets and the noise come from a numpy generator the caller seeds.

:data:`ESTIMATORS` names every algorithm compared: the four orderings of Graph 2 (``unnormalised`` = method 0,
``stage-1``, ``stage-2``, ``normalised`` = method 3, isotropic scaling), ``non-isotropic`` (method 3 with the
Choleski normalisation), ``optimal`` (method 4, :func:`~.fundamental_iterative.gold_standard`),
``epipolar-distance`` (Luong / Quan), ``approximate-calibration`` and ``iterative-linear`` (Beardsley and
Zisserman).  ``optimal`` and ``epipolar-distance`` need scipy (:func:`needs_scipy`).

:func:`accuracy_experiment` is the reconstruction-accuracy experiment at the end of §2:3.6: the calibration
analogue's 128 model points, Gaussian noise of each sigma, F from all the points, a projective reconstruction
(``[I | 0]``, ``[[e']_x F | e']``, linear triangulation; the optimal algorithm's own points), the projective
transformation that brings it most nearly into agreement with the model, and the mean 3-D distance from the model
(units: the side of a black square).
"""

from __future__ import annotations

import numpy as np

from ..floating import eight_point as ep
from ..optional import optional_module
from . import eight_point_scenes as es
from .fundamental_iterative import gold_standard, minimise_epipolar_distance

__all__ = ["ESTIMATORS", "SCIPY_ESTIMATORS", "needs_scipy", "have_scipy", "subsets", "n_values", "error_curves",
           "error_samples", "condition_curves", "fit_projective_alignment", "accuracy_experiment",
           "APPROXIMATE_FOCAL_ERROR"]

#: the "approximate knowledge of camera calibration" given to Approximate Calibration: the focal length it
#: divides by is the true one times this factor (our choice, the nominal focal length; the report gives no
#: number).  The outcome of the Graph 7 comparison depends on it: with a 10% error (1.1) Approximate Calibration
#: is not comparable (factor > 1.5) with the others on three of the five analogues, with 1.0 on one.
APPROXIMATE_FOCAL_ERROR = 1.0

ESTIMATORS = {
    "unnormalised": lambda a, b, sc: ep.eight_point(a, b, None),
    "stage-1": lambda a, b, sc: ep.eight_point(a, b, "isotropic", stages=(1,)),
    "stage-2": lambda a, b, sc: ep.eight_point(a, b, "isotropic", stages=(2,)),
    "normalised": lambda a, b, sc: ep.eight_point(a, b, "isotropic"),
    "non-isotropic": lambda a, b, sc: ep.eight_point(a, b, "non-isotropic"),
    "optimal": lambda a, b, sc: gold_standard(a, b)[0],
    "epipolar-distance": lambda a, b, sc: minimise_epipolar_distance(a, b)[0],
    "approximate-calibration": lambda a, b, sc: ep.approximate_calibration(a, b, sc.centre,
                                                                           sc.focal * APPROXIMATE_FOCAL_ERROR),
    "iterative-linear": lambda a, b, sc: ep.iterative_linear(a, b),
}
SCIPY_ESTIMATORS = ("optimal", "epipolar-distance")


def have_scipy() -> bool:
    return optional_module("scipy.optimize") is not None and optional_module("scipy.sparse") is not None


def needs_scipy(methods) -> bool:
    return any(m in SCIPY_ESTIMATORS for m in methods)


def n_values(total: int, count: int = 8) -> list:
    """About ``count`` values of N from 8 to three quarters of ``total`` (the report's range), denser at the
    small end where the curves change fastest."""
    top = max(8, (3 * total) // 4)
    vals = np.unique(np.round(np.geomspace(8, top, count)).astype(int))
    return [int(v) for v in vals]


def subsets(rng, total: int, N: int, k: int) -> list:
    """k random subsets of N of the ``total`` matches (index arrays)."""
    return [rng.choice(total, N, replace=False) for _ in range(k)]


def error_samples(sc, matches, methods, Ns, k: int, rng) -> dict:
    """``{method: (len(Ns), k) array of evaluation errors}``, one per subset; every method sees the same subsets.
    ``matches`` = (a, b), the noisy matched points."""
    a, b = matches
    out = {m: np.zeros((len(Ns), k)) for m in methods}
    for j, N in enumerate(Ns):
        for i, idx in enumerate(subsets(rng, len(a), N, k)):
            for m in methods:
                out[m][j, i] = ep.mean_epipolar_distance(ESTIMATORS[m](a[idx], b[idx], sc), a, b)
    return out


def error_curves(sc, matches, methods, Ns, k: int, rng) -> dict:
    """``{method: array of the mean (over k subsets) evaluation error at each N}`` (the report's curves)."""
    return {m: v.mean(axis=1) for m, v in error_samples(sc, matches, methods, Ns, k, rng).items()}


def condition_curves(matches, Ns, k: int, rng) -> tuple:
    """Graph 1: ``(log10 kappa unnormalised, log10 kappa normalised)`` at each N (means over k subsets), kappa =
    d_1 / d_8 of A^T A (§2:3.3), normalised = the isotropic transformation of each image."""
    a, b = matches
    raw, nrm = np.zeros(len(Ns)), np.zeros(len(Ns))
    for j, N in enumerate(Ns):
        for idx in subsets(rng, len(a), N, k):
            x, y = ep.homogeneous(a[idx]), ep.homogeneous(b[idx])
            T1, T2 = ep.isotropic_transform(x), ep.isotropic_transform(y)
            raw[j] += np.log10(ep.condition_number(ep.design_matrix(x, y))) / k
            nrm[j] += np.log10(ep.condition_number(ep.design_matrix(x @ T1.T, y @ T2.T))) / k
    return raw, nrm


def _normalise3(X) -> np.ndarray:
    """The similarity taking finite 3-D points (N x 3) to centroid 0, mean distance sqrt 3 (4x4)."""
    c = X.mean(axis=0)
    s = np.sqrt(3.0) / np.mean(np.linalg.norm(X - c, axis=1))
    T = np.eye(4) * s
    T[:3, 3], T[3, 3] = -s * c, 1.0
    return T


def fit_projective_alignment(Xp, Y, refine: bool = True) -> np.ndarray:
    """The 4x4 H bringing the projective reconstruction ``Xp`` (N x 4) most nearly into agreement with the model
    ``Y`` (N x 3): the linear (DLT) solution of ``H X_i ~ (Y_i; 1)`` on normalised model coordinates, then, when
    ``refine`` and scipy are available, ``least_squares`` on the 3-D distances."""
    Xp = Xp / np.linalg.norm(Xp, axis=1, keepdims=True)
    T = _normalise3(Y)
    Yn = np.hstack([Y, np.ones((len(Y), 1))]) @ T.T
    rows = []
    for x, y in zip(Xp, Yn):
        for k in range(3):
            r = np.zeros(16)
            r[4 * k:4 * k + 4] = y[3] * x
            r[12:16] = -y[k] * x
            rows.append(r)
    H = np.linalg.svd(np.array(rows))[2][-1].reshape(4, 4)
    opt = optional_module("scipy.optimize") if refine else None
    if opt is not None:
        def residuals(h):
            Z = Xp @ h.reshape(4, 4).T
            return (Z[:, :3] / Z[:, 3:4] - Yn[:, :3]).ravel()
        H = opt.least_squares(residuals, H.ravel(), method="lm").x.reshape(4, 4)
    return np.linalg.inv(T) @ H


def _reconstruct(method: str, a, b, sc) -> np.ndarray:
    """A projective reconstruction (N x 4) of all the matches: the optimal algorithm's own points, or linear
    triangulation from the realisation [I | 0], [[e']_x F | e'] of the estimated F (``"true-F"``: of the
    analogue's true F, the reference when scipy is missing)."""
    if method == "optimal":
        return gold_standard(a, b)[1]["X"]   # in the normalised frame: any projective frame serves
    F = sc.F if method == "true-F" else ESTIMATORS[method](a, b, sc)
    P1, P2 = ep.cameras_from_fundamental(F)
    return ep.triangulate_linear(P1, P2, a, b)


def accuracy_experiment(rng, sigmas, trials: int, methods=("unnormalised", "normalised", "optimal"),
                        refine: bool = True) -> dict:
    """``{method: mean 3-D error at each sigma}`` (module doc): ``trials`` noise draws per sigma, all 128 points
    of the calibration analogue, errors in units of the side of a black square."""
    sc = es.scene("calibration", rng)
    model = sc.X[:, :3] / sc.X[:, 3:4]
    out = {m: np.zeros(len(sigmas)) for m in methods}
    for j, s in enumerate(sigmas):
        for _ in range(trials):
            a, b = es.observe(sc, rng, s)
            for m in methods:
                Xp = _reconstruct(m, a, b, sc)
                H = fit_projective_alignment(Xp, model, refine=refine)
                Z = Xp @ H.T
                out[m][j] += np.mean(np.linalg.norm(Z[:, :3] / Z[:, 3:4] - model, axis=1)) / trials
    return out
