"""Float mirror of :mod:`exactchiral.estimation.eight_point`: the 8-point algorithm of seed 002 §2:3 in numpy.

Conventions (those of the exact module and of seed 002 (2.14)): ``u2^T F u1 = 0`` with ``u1`` in image 1 and
``u2`` in image 2 (``F u1`` is the epipolar line in image 2); point arrays are ``(N, 2)`` pixel coordinates or
``(N, 3)`` homogeneous rows; F is flattened row-major, so a design row is ``kron(u2, u1)``
(:func:`design_matrix`; ``order="column-major"`` gives the printed row (2.16), ``kron(u1, u2)``).

The algorithm (§2:3.1) has two steps, **Solution** (the least eigenvector of ``A^T A``, computed as the last right
singular vector of A) and **Constraint enforcement** (the closest singular matrix in Frobenius norm, by the SVD:
:func:`closest_singular`).  Normalisation (§2:3.4) transforms the points by T, T' first and maps the result back
by ``F = T'^T F^ T``: :func:`isotropic_transform` (centroid to the origin, mean distance sqrt 2) or
:func:`nonisotropic_transform` (``sum u u^T = N K K^T`` with K upper triangular, T = K^{-1}).  The four orderings of
Graph 2 (methods 0-3) are :func:`eight_point` with ``stages``.

Also here: the evaluation metric of §2:3.6 step 4 (:func:`epipolar_distances`, :func:`mean_epipolar_distance`),
the condition number kappa = d_1 / d_8 of ``A^T A`` (§2:3.3), Beardsley and Zisserman's "Iterative Linear"
weights and their "Approximate Calibration" normalisation (§2:3.6).
"""

from __future__ import annotations

import numpy as np

from .tensors import skew

__all__ = ["homogeneous", "pixels", "design_matrix", "least_eigenvector", "linear_solution", "closest_singular",
           "isotropic_transform", "nonisotropic_transform", "normalising_transform", "transformed_fundamental",
           "denormalise", "eight_point", "METHODS", "epipolar_lines", "epipolar_distances", "mean_epipolar_distance",
           "rms_epipolar_distance", "condition_number", "bz_weights", "iterative_linear", "approximate_calibration",
           "epipoles", "unit", "projective_distance", "cameras_from_fundamental", "triangulate_linear"]

#: Graph 2's orderings of the four steps (§2:3.6): method -> the stages normalised
METHODS = {0: (), 1: (1,), 2: (2,), 3: (1, 2)}


def homogeneous(p) -> np.ndarray:
    """``(N, 2)`` pixel coordinates as ``(N, 3)`` homogeneous rows with w = 1; ``(N, 3)`` rows unchanged."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    if p.shape[1] == 2:
        return np.hstack([p, np.ones((len(p), 1))])
    if p.shape[1] != 3:
        raise ValueError(f"image points are (N, 2) or (N, 3) arrays, got shape {p.shape}")
    return p


def pixels(p) -> np.ndarray:
    """``(N, 2)`` inhomogeneous coordinates (an error for points at infinity)."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    if p.shape[1] == 2:
        return p
    h = homogeneous(p)
    if np.any(h[:, 2] == 0):
        raise ValueError("a point at infinity has no pixel coordinates")
    return h[:, :2] / h[:, 2:3]


def design_matrix(u1, u2, order: str = "row-major") -> np.ndarray:
    """The N x 9 equation matrix A of (2.17): row ``kron(u2_i, u1_i)`` for row-major f = (f11, f12, ..., f33);
    ``order="column-major"``: row ``kron(u1_i, u2_i)`` = (uu', uv', u, vu', vv', v, u', v', 1), the printed (2.16)."""
    a, b = homogeneous(u1), homogeneous(u2)
    if a.shape != b.shape:
        raise ValueError(f"{len(a)} points in image 1 against {len(b)} in image 2")
    if order == "row-major":
        return (b[:, :, None] * a[:, None, :]).reshape(len(a), 9)
    if order == "column-major":
        return (a[:, :, None] * b[:, None, :]).reshape(len(a), 9)
    raise ValueError(f"order is 'row-major' or 'column-major', not {order!r}")


#: above this many rows of a *normalised* equation matrix the least eigenvector is taken from A^T A (as OpenCV
#: does): its condition number is then ~1e6-1e8, so the normal equations lose nothing that matters, and they cost a
#: 9 x 9 product instead of an N x 9 factorisation.  Unnormalised matrices always go through the SVD.
NORMAL_EQUATIONS_ABOVE = 1000


def least_eigenvector(A, normalised: bool = False) -> np.ndarray:
    """The unit eigenvector of ``A^T A`` of least eigenvalue (§2:3.1): the last right singular vector of A; for a
    tall A (more than 4 rows per column) that of its QR factor R (A = Q R has the same right singular vectors, and
    both are backward stable); with ``normalised=True`` and more than :data:`NORMAL_EQUATIONS_ABOVE` rows, the
    eigenvector of A^T A itself (``numpy.linalg.eigh``)."""
    A = np.asarray(A, dtype=float)
    if A.shape[0] < A.shape[1]:
        A = np.vstack([A, np.zeros((A.shape[1] - A.shape[0], A.shape[1]))])
    if normalised and A.shape[0] > NORMAL_EQUATIONS_ABOVE:
        return np.linalg.eigh(A.T @ A)[1][:, 0]
    if A.shape[0] > 4 * A.shape[1]:
        A = np.linalg.qr(A, mode="r")
    return np.linalg.svd(A, full_matrices=False)[2][-1]


def linear_solution(u1, u2, normalised: bool = False) -> np.ndarray:
    """**Solution** (§2:3.1): F (3x3, unit Frobenius norm (2.18)) minimising ||A f|| over ||f|| = 1
    (``normalised``: the points are normalised, see :func:`least_eigenvector`)."""
    return least_eigenvector(design_matrix(u1, u2), normalised).reshape(3, 3)


def closest_singular(F) -> np.ndarray:
    """**Constraint enforcement** (§2:3.1, Tsai-Huang): ``U diag(r, s, 0) V^T`` for ``F = U diag(r, s, t) V^T``,
    the singular matrix nearest to F in Frobenius norm (Eckart-Young)."""
    U, s, Vt = np.linalg.svd(np.asarray(F, dtype=float))
    return (U * np.array([s[0], s[1], 0.0])) @ Vt


def isotropic_transform(p) -> np.ndarray:
    """T (3x3) of §2:3.4 "Isotropic Scaling": the centroid to the origin, then one scale factor so that the mean
    distance from the origin is sqrt 2."""
    return _isotropic_columns(pixels(p))[0]


def _isotropic_matrix(s, c) -> np.ndarray:
    """T = [[s, 0, -s c_x], [0, s, -s c_y], [0, 0, 1]] (3x3): translation by -c, then scaling by s (§2:3.4)."""
    return np.array([[s, 0.0, -s * c[0]], [0.0, s, -s * c[1]], [0.0, 0.0, 1.0]])


def _isotropic(x) -> tuple:
    """(T, T u as (N, 3) homogeneous rows) for (N, 2) pixel coordinates x: the transformed points s (x - c) of
    :func:`_isotropic_columns`, formed directly (without the product with T), as rows."""
    T, d = _isotropic_columns(x)
    h = np.empty((len(x), 3))
    h[:, :2] = d.T
    h[:, 2] = 1.0
    return T, h


def _isotropic_columns(x) -> tuple:
    """(T, the transformed pixel coordinates s (x - c) as a (2, N) array) for (N, 2) pixel coordinates x: the one
    computation of the isotropic scaling (:func:`isotropic_transform` and :func:`_isotropic` read it), in the
    transposed layout used by :func:`eight_point`; the centroid is a matrix-vector product (a column-wise mean of
    an (N, 2) array is slower).  The rows of a (2, N) array are contiguous, so
    the centring, the distances and the scaling are each a loop of length N; on an (N, 2) array numpy runs N inner
    loops of length 2, several times slower (at N = 10^4: about 80-90 us here against 300-340 us)."""
    n = len(x)
    c = np.ones(n) @ x / n
    d = np.ascontiguousarray(x.T) - c[:, None]   # the copy first: subtracting from the strided x.T is much slower
    mean_dist = np.sqrt(d[0] * d[0] + d[1] * d[1]).sum() / n
    if mean_dist == 0:
        raise ValueError("all points coincide: isotropic scaling is undefined")
    s = np.sqrt(2.0) / mean_dist
    d *= s
    return _isotropic_matrix(s, c), d


def _design_columns(x1, x2) -> np.ndarray:
    """A^T (9 x N) for the equation matrix A of :func:`design_matrix` (row-major f) of the pixel coordinates x1, x2
    given as (2, N) arrays (w = 1): row 3r + c of A^T is the product of coordinate r of u2 and coordinate c of u1
    (the third coordinate being 1), the same products as ``kron(u2_i, u1_i)``.  Built row by row: each product is
    one loop of length N, where the broadcast of :func:`design_matrix` on (N, 3) rows runs 3N loops of length 3
    (about 40 us here at N = 10^4 against 450-600 us)."""
    n = x1.shape[1]
    At = np.empty((3, 3, n))
    np.multiply(x2[:, None, :], x1[None, :, :], out=At[:2, :2])
    At[:2, 2] = x2
    At[2, :2] = x1
    At[2, 2] = 1.0
    return At.reshape(9, n)


def _least_eigenvector_columns(At) -> np.ndarray:
    """``least_eigenvector(At.T, normalised=True)`` for a *normalised* equation matrix given transposed (9 x N,
    from :func:`_design_columns`): above :data:`NORMAL_EQUATIONS_ABOVE` rows the eigenvector of ``A^T A = At At^T``
    (a product of a matrix and its own transpose, which numpy hands to BLAS syrk), else the same SVD route."""
    if At.shape[1] > NORMAL_EQUATIONS_ABOVE:
        return np.linalg.eigh(At @ At.T)[1][:, 0]
    return least_eigenvector(At.T, True)


def nonisotropic_transform(p) -> np.ndarray:
    """T = K^{-1} of §2:3.4 "Non-isotropic Scaling": ``sum_i u_i u_i^T = N K K^T`` with K upper triangular
    (the Choleski factorisation taken from the bottom up), so ``sum T u_i (T u_i)^T = N I``: centroid at the origin,
    both principal moments 1.  K^{-1} is upper triangular with last row (0, 0, 1): an affine map."""
    u = np.hstack([pixels(p), np.ones((len(p), 1))])
    M = u.T @ u / len(u)
    J = np.eye(3)[::-1]
    L = np.linalg.cholesky(J @ M @ J)   # J M J = L L^T, L lower triangular
    K = J @ L @ J                        # M = K K^T, K upper triangular
    return np.linalg.inv(K)


def normalising_transform(p, normalisation: str) -> np.ndarray:
    """``"isotropic"`` or ``"non-isotropic"`` (§2:3.4)."""
    if normalisation == "isotropic":
        return isotropic_transform(p)
    if normalisation == "non-isotropic":
        return nonisotropic_transform(p)
    raise ValueError(f"normalisation is 'isotropic' or 'non-isotropic', not {normalisation!r}")


def _normalised(p, normalisation: str) -> tuple:
    """(T, the points T u as (N, 3) homogeneous rows) for (N, 2) pixel coordinates p."""
    if normalisation == "isotropic":
        return _isotropic(p)
    T = normalising_transform(p, normalisation)
    return T, homogeneous(p) @ T.T


def transformed_fundamental(F, T1, T2) -> np.ndarray:
    """F^ = T'^{-T} F T^{-1}: the fundamental matrix of the transformed points T u <-> T' u' (§2:3.2)."""
    return np.linalg.inv(np.asarray(T2, float)).T @ np.asarray(F, float) @ np.linalg.inv(np.asarray(T1, float))


def denormalise(Fhat, T1, T2) -> np.ndarray:
    """**Denormalization** F = T'^T F^ T (§2:3.2 step 3)."""
    return np.asarray(T2, float).T @ np.asarray(Fhat, float) @ np.asarray(T1, float)


def unit(F) -> np.ndarray:
    """F / ||F||_F with the sign making the entry of largest modulus positive (a canonical representative)."""
    F = np.asarray(F, dtype=float)
    F = F / np.linalg.norm(F)
    k = np.argmax(np.abs(F))
    return F if F.flat[k] > 0 else -F


def eight_point(u1, u2, normalisation: str | None = "isotropic", stages: tuple = (1, 2), enforce: bool = True,
                scale: bool = True) -> np.ndarray:
    """The 8-point algorithm with normalisation in the given stages (Graph 2 of §2:3.6):

    * ``stages=()`` (method 0): Solution, Constraint enforcement;
    * ``(1,)`` (method 1): Normalization, Solution, Denormalization, Constraint enforcement;
    * ``(2,)`` (method 2): Solution, Normalization (F -> T'^{-T} F T^{-1}), Constraint enforcement, Denormalization;
    * ``(1, 2)`` (method 3, the *normalized 8-point algorithm*): Normalization, Solution, Constraint enforcement,
      Denormalization.

    The points are used as pixel coordinates (homogeneous rows are first scaled to w = 1).
    ``normalisation=None`` is the basic algorithm (method 0).  ``enforce=False`` skips Constraint enforcement.
    Returns F with unit Frobenius norm (:func:`unit`), or as computed (the denormalised matrix, its scale and sign
    those of the SVD) with ``scale=False``."""
    stages = tuple(stages) if normalisation is not None else ()
    if not set(stages) <= {1, 2}:
        raise ValueError(f"stages are a subset of (1, 2), got {stages!r}")
    p1, p2 = pixels(u1), pixels(u2)
    if len(p1) != len(p2):
        raise ValueError(f"{len(p1)} points in image 1 against {len(p2)} in image 2")
    isotropic = normalisation == "isotropic"
    if stages and isotropic:   # the (2, N) layout of _isotropic_columns: the same values, computed faster
        (T1, n1), (T2, n2) = _isotropic_columns(p1), _isotropic_columns(p2)
    elif stages:
        (T1, n1), (T2, n2) = _normalised(p1, normalisation), _normalised(p2, normalisation)
    if 1 in stages:                                        # in the normalised frame
        F = (_least_eigenvector_columns(_design_columns(n1, n2)).reshape(3, 3) if isotropic
             else linear_solution(n1, n2, True))
        if 2 not in stages:
            F = denormalise(F, T1, T2)
    else:
        F = linear_solution(homogeneous(p1), homogeneous(p2))  # in the original frame
        if 2 in stages:
            F = transformed_fundamental(F, T1, T2)
    if enforce:
        F = closest_singular(F)
    if 2 in stages:
        F = denormalise(F, T1, T2)
    return unit(F) if scale else F


def epipolar_lines(F, u1, u2) -> tuple:
    """``(F u1_i, F^T u2_i)`` as (N, 3) arrays: the epipolar lines in image 2 and in image 1."""
    F = np.asarray(F, dtype=float)
    return homogeneous(u1) @ F.T, homogeneous(u2) @ F


def epipolar_distances(F, u1, u2) -> tuple:
    """``(d(u2_i, F u1_i), d(u1_i, F^T u2_i))`` in pixels: point-to-line distances ``|l . p| / sqrt(l_1^2 + l_2^2)``
    with p normalised to w = 1 (§2:3.6 step 4)."""
    a, b = homogeneous(u1), homogeneous(u2)
    a, b = a / a[:, 2:3], b / b[:, 2:3]
    l2, l1 = epipolar_lines(F, a, b)
    eps = np.einsum("ij,ij->i", b, l2)
    return np.abs(eps) / np.hypot(l2[:, 0], l2[:, 1]), np.abs(eps) / np.hypot(l1[:, 0], l1[:, 1])


def mean_epipolar_distance(F, u1, u2) -> float:
    """The evaluation metric of §2:3.6 step 4: the average distance of a point from the epipolar line of its match,
    in both directions (2N distances), over all the matches given."""
    d2, d1 = epipolar_distances(F, u1, u2)
    return float(np.mean(np.concatenate([d2, d1])))


def rms_epipolar_distance(F, u1, u2) -> float:
    """The RMS of the same 2N distances (the right-hand panel of Graph 7)."""
    d2, d1 = epipolar_distances(F, u1, u2)
    return float(np.sqrt(np.mean(np.concatenate([d2, d1]) ** 2)))


def condition_number(A) -> float:
    """kappa = d_1 / d_8 of ``A^T A`` (§2:3.3; footnote 2: d_1 / d_9 is the condition number proper), computed
    from the singular values of A (d_k = s_k^2) rather than by forming ``A^T A``."""
    s = np.linalg.svd(np.asarray(A, dtype=float), compute_uv=False)
    if len(s) < 8:
        raise ValueError("kappa needs at least 8 rows")
    return float((s[0] / s[7]) ** 2)


def bz_weights(F, u1, u2) -> np.ndarray:
    """Beardsley-Zisserman's symmetric weights (§2:3.6 "Iterative Linear"): with ``F u = (l, m, n)`` and
    ``F^T u' = (l', m', n')`` (points with w = 1),
    ``w = ((l^2 + m^2 + l'^2 + m'^2) / ((l^2 + m^2)(l'^2 + m'^2)))^{1/2}``, so that ``w |u'^T F u|`` is
    ``sqrt(d(u', F u)^2 + d(u, F^T u')^2)``."""
    a, b = homogeneous(u1), homogeneous(u2)
    a, b = a / a[:, 2:3], b / b[:, 2:3]
    l2, l1 = epipolar_lines(F, a, b)
    n2, n1 = l2[:, 0] ** 2 + l2[:, 1] ** 2, l1[:, 0] ** 2 + l1[:, 1] ** 2
    return np.sqrt((n1 + n2) / (n1 * n2))


def iterative_linear(u1, u2, iterations: int = 5, normalisation: str = "isotropic") -> np.ndarray:
    """Beardsley-Zisserman "Iterative Linear" (§2:3.6): run the (normalised) 8-point algorithm, weight each
    equation by :func:`bz_weights` of the current estimate, solve again; ``iterations`` re-weightings, then
    Constraint enforcement.  The weights are computed from the denormalised F in pixel coordinates, so the
    weighted equations measure pixel distances (u'^T F u = u^'^T F^ u^ exactly)."""
    u1, u2 = homogeneous(u1), homogeneous(u2)
    T1, T2 = normalising_transform(u1, normalisation), normalising_transform(u2, normalisation)
    A = design_matrix(u1 @ T1.T, u2 @ T2.T)
    Fn = least_eigenvector(A).reshape(3, 3)
    for _ in range(iterations):
        w = bz_weights(denormalise(Fn, T1, T2), u1, u2)
        Fn = least_eigenvector(A * (w / w.max())[:, None]).reshape(3, 3)
    return unit(denormalise(closest_singular(Fn), T1, T2))


def approximate_calibration(u1, u2, centre, focal: float) -> np.ndarray:
    """Beardsley-Zisserman "Approximate Calibration" (§2:3.6): the origin at the image centre, coordinates
    divided by the approximate focal length (pixels), then the 8-point algorithm with Constraint enforcement in
    that frame, mapped back."""
    cx, cy = centre
    T = np.array([[1.0 / focal, 0.0, -cx / focal], [0.0, 1.0 / focal, -cy / focal], [0.0, 0.0, 1.0]])
    u1, u2 = homogeneous(u1), homogeneous(u2)
    F = closest_singular(linear_solution(u1 @ T.T, u2 @ T.T))
    return unit(denormalise(F, T, T))


def epipoles(F) -> tuple:
    """``(e, e')`` with ``F e = 0`` and ``e'^T F = 0`` (least singular vectors; float signs are arbitrary)."""
    U, _, Vt = np.linalg.svd(np.asarray(F, dtype=float))
    return Vt[-1], U[:, -1]


def projective_distance(F, G) -> float:
    """``min_s || F/|F| - s G/|G| ||_F`` over s = +-1: the distance of two matrices up to scale and sign."""
    a = np.asarray(F, float) / np.linalg.norm(F)
    b = np.asarray(G, float) / np.linalg.norm(G)
    return float(min(np.linalg.norm(a - b), np.linalg.norm(a + b)))


def cameras_from_fundamental(F) -> tuple:
    """A realisation ``(P, P') = ([I | 0], [[e']_x F | e'])`` of a rank-2 F (seed 002 §2:2; any realisation serves
    a projective reconstruction)."""
    _, e2 = epipoles(F)
    P = np.hstack([np.eye(3), np.zeros((3, 1))])
    return P, np.hstack([skew(e2) @ np.asarray(F, float), e2[:, None]])


def triangulate_linear(P1, P2, u1, u2) -> np.ndarray:
    """Linear-Eigen triangulation (seed 002 §2:4.4): for each match the least singular vector of the 4x4 system
    ``[x p_3 - p_1; y p_3 - p_2]`` of both views; (N, 4) homogeneous points."""
    a, b = pixels(u1), pixels(u2)
    P1, P2 = np.asarray(P1, float), np.asarray(P2, float)
    rows = np.stack([a[:, :1] * P1[2] - P1[0], a[:, 1:] * P1[2] - P1[1],
                     b[:, :1] * P2[2] - P2[0], b[:, 1:] * P2[2] - P2[1]], axis=1)
    return np.linalg.svd(rows)[2][:, -1, :]
