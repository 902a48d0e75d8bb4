"""The synthetic experiments of seed 002 Part VI, built to the report's descriptions (float, seeded numpy RNG).

Each setup states the choices the report leaves open.  The claims run small seeded versions; the scripts
``examples/calibration_*.py`` run them at full size, print the tables and draw the figures.

* :func:`rotating_scene` / :func:`rotating_run` — §6:6.8 (Tables 6.3-6.7): 35 mm camera, 50 mm lens, 20 px/mm
  -> 700 x 460 pixels, k_u = k_v = 1000, skew 0, principal point (0, 0) (image coordinates centred); N cameras
  whose principal rays lie within theta of +z (direction uniform on the spherical cap, roll uniform in
  [-theta, theta]: our choice, "arbitrary orientations" in the report); 100 points uniform on the unit sphere,
  each kept only if it is inside the field of view of at least two cameras.  Pipeline: DLT homographies chained
  to image 0 (§6:6.3), joint refinement (6.15), (6.17) + Choleski, then LM (6:6.6).
* :func:`two_view_scene` / :func:`two_view_run` — §6:6.11 (Tables 6.10, 6.11): the same camera with principal
  point (20, 30); 100 directions visible in both images; the report's six-step algorithm (square pixels with the
  corrected quadratic, or zero skew), then LM with skew clamped to 0 and k_u = k_v.
* :func:`focal_scene` / :func:`focal_run` — §6:5.5 (Figures 6.2-6.5): f = 400 pixels, 500 x 500 images
  (principal point at the centre, i.e. the origin), 30 points uniform in a ball of diameter 1.5; the cameras look
  at the ball centre from distance 1.5 (the ball fills the view), their principal axes turned +-15 degrees about y
  (30 degrees apart) and displaced +-delta/2 along y, so they are skew lines delta apart and the image of each
  principal axis in the other image passes alpha pixels from the principal point (alpha equal in both images by
  symmetry; delta solved for alpha).  F by the normalised 8-point algorithm with rank 2 enforced; focal lengths by
  (6.13)-(6.14); reconstruction by the essential matrix, cheirality and linear triangulation; error after Horn's
  similarity alignment.
* :func:`upgrade_scene` / :func:`upgrade_run` — §6:4.4 (Tables 6.1, 6.2): points uniform in the unit ball;
  cameras at distance d from the centre (Gaussian with the stated mean and deviation), random orientation about
  their principal ray, the principal ray through a random point of the sphere of radius 0.1 (Table 6.2's setup;
  Table 6.1 gives no geometry: we use the same with 3 views and a distance at which the points fill the image).
  Pipeline = §6:4.3: projective reconstruction (8-point for views 0, 1, triangulation, projective LM, DLT
  resection of the others, projective LM), cheiral LP for a first v, random search in the cheiral region for v
  giving a positive definite C, (6.8) LM, then the direct LM of §6:3.1.

Noise is zero-mean Gaussian of the stated deviation on each image coordinate.
"""

from __future__ import annotations

import numpy as np

from . import floating as fl
from . import optimise as opt

__all__ = ["rotation_in_cone", "rotating_scene", "rotating_run", "two_view_scene", "two_view_run",
           "focal_scene", "focal_run", "upgrade_scene", "upgrade_run", "fundamental_8point", "triangulate",
           "resection", "canonical_cameras", "essential_decompositions", "TABLE_6_1_K", "TABLE_6_2_K"]

#: the true calibration rows "—" of Tables 6.1 and 6.2 (k_u = (k_u / k_v) k_v)
TABLE_6_1_K = np.array([[0.9 * 2500, 20.0, 300.0], [0.0, 2500.0, 350.0], [0.0, 0.0, 1.0]])
TABLE_6_2_K = np.array([[0.9 * 1000, -50.0, 500.0], [0.0, 1000.0, 400.0], [0.0, 0.0, 1.0]])


def rotation_in_cone(rng, theta_deg: float, roll_deg: float | None = None) -> np.ndarray:
    """A camera rotation R (world -> camera) whose principal ray R^T e_3 is uniform on the cap of half-angle theta
    about +z, with a roll about the principal ray uniform in [-roll, roll] (default theta)."""
    th = np.radians(theta_deg)
    cos_a = 1 - rng.random() * (1 - np.cos(th))
    phi = rng.random() * 2 * np.pi
    sin_a = np.sqrt(1 - cos_a ** 2)
    z = np.array([sin_a * np.cos(phi), sin_a * np.sin(phi), cos_a])
    return _looking_along(z, np.radians(roll_deg if roll_deg is not None else theta_deg) * (2 * rng.random() - 1))


def _looking_along(z, roll: float = 0.0) -> np.ndarray:
    """The rotation with third row z (the principal ray), x axis near world x, then rolled by ``roll``."""
    z = z / np.linalg.norm(z)
    up = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.vstack([x, y, z])
    c, s = np.cos(roll), np.sin(roll)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]]) @ R


def _in_view(u, size) -> np.ndarray:
    w, h = size
    return (np.abs(u[:, 0]) <= w / 2) & (np.abs(u[:, 1]) <= h / 2)


# --- §6:6.8: a rotating camera ----------------------------------------------------------------------------------

def rotating_scene(rng, N: int, theta_deg: float, K=None, n_points: int = 100, size=(700, 460),
                   principal_point=(0.0, 0.0), rotations=None) -> dict:
    """Images of points on the unit sphere seen from the origin by N rotated copies of one camera.
    ``images``: per point a dict {view: (u, v)} (pixel coordinates, principal point included), only views where the
    point is in front and inside the ``size`` frame centred at the principal point; points seen by fewer than two
    views are dropped (drawing more until ``n_points`` remain)."""
    K = np.array([[1000.0, 0, principal_point[0]], [0, 1000.0, principal_point[1]], [0, 0, 1]]) if K is None \
        else np.asarray(K, float)
    Rs = rotations if rotations is not None else [rotation_in_cone(rng, theta_deg) for _ in range(N)]
    pts, images = [], []
    while len(pts) < n_points:
        x = rng.normal(size=3)
        x /= np.linalg.norm(x)
        seen = {}
        for j, R in enumerate(Rs):
            w = K @ R @ x
            if w[2] <= 0:
                continue
            uv = w[:2] / w[2]
            if _in_view((uv - np.asarray(principal_point))[None, :], size)[0]:
                seen[j] = uv
        if len(seen) >= 2:
            pts.append(x)
            images.append(seen)
    return {"K": K, "R": Rs, "X": np.array(pts), "images": images}


def _noisy(images, sigma: float, pattern=None, rng=None):
    """Images with noise sigma * pattern (a fixed standard-normal pattern: "the displacements of each pixel due to
    noise are in the same direction for all noise levels", Table 6.3) or fresh noise from rng."""
    out = []
    for i, pts in enumerate(images):
        d = {}
        for j, uv in pts.items():
            n = pattern[i][j] if pattern is not None else rng.normal(size=2)
            d[j] = np.asarray(uv) + sigma * n
        out.append(d)
    return out


def noise_pattern(rng, images) -> list:
    return [{j: rng.normal(size=2) for j in pts} for pts in images]


def reorder_views(images, N: int) -> tuple:
    """§6:6.3's ordering: J_0 the image with the most matches, then repeatedly the image with the most matches with
    the images already chosen.  Returns (images relabelled so that view k is the k-th chosen, order)."""
    count = [sum(j in pts for pts in images) for j in range(N)]
    order = [int(np.argmax(count))]
    while len(order) < N:
        rest = [j for j in range(N) if j not in order]
        links = [sum(1 for pts in images if j in pts and any(k in pts for k in order)) for j in rest]
        order.append(rest[int(np.argmax(links))])
    new = {old: k for k, old in enumerate(order)}
    return [{new[j]: uv for j, uv in pts.items()} for pts in images], order


def chained_homographies(images, N: int) -> list:
    """§6:6.3 "Computing all the transforms": P_0 = I; P_j from the matches of image j with any earlier image k,
    mapped back to image 0 by P_k^{-1} (views taken in index order)."""
    Ps = [np.eye(3)]
    for j in range(1, N):
        src, dst = [], []
        for pts in images:
            if j not in pts:
                continue
            earlier = [k for k in pts if k < j]
            if not earlier:
                continue
            k = min(earlier)
            h = np.linalg.solve(Ps[k], np.append(pts[k], 1.0))
            src.append(h[:2] / h[2])
            dst.append(pts[j])
        if len(src) < 4:
            raise ValueError(f"image {j} has fewer than four matches with earlier images")
        Ps.append(fl.homography_dlt(np.array(src), np.array(dst)))
    return Ps


def rotating_run(scene, sigma: float, pattern=None, rng=None, lm: bool = True, refine: bool = True) -> dict:
    """The calibration pipeline of §6:6.2 on noisy images: {"K_choleski" (None if C is not positive definite),
    "K_lm", "C", "P" (from the first image of §6:6.3's order)}.  ``refine``: refine the linear transforms by
    (6.15) (scipy); ``lm``: the LM of 6:6.6.  The calibration does not depend on which image is J_0."""
    N = len(scene["R"])
    imgs, order = reorder_views(_noisy(scene["images"], sigma, pattern, rng), N)
    Ps = chained_homographies(imgs, N)
    if refine:
        Ps = opt.refine_homographies(imgs, Ps)["P"]
    C, K = fl.calibrate_from_conjugates(Ps[1:])
    out = {"K_choleski": K, "C": C, "P": Ps, "K_lm": None}
    if lm and K is not None:
        Rs = [np.eye(3)] + [_nearest_rotation(np.linalg.inv(K) @ fl.unit_determinant(P) @ K) for P in Ps[1:]]
        out["K_lm"] = opt.refine_rotating(imgs, K, Rs)["K"]
    return out


def _nearest_rotation(M) -> np.ndarray:
    U, _, Vt = np.linalg.svd(M)
    R = U @ Vt
    return R if np.linalg.det(R) > 0 else -R


# --- §6:6.11: two views -------------------------------------------------------------------------------------------

def two_view_scene(rng, R, K=None, n_points: int = 100, size=(700, 460)) -> dict:
    """n_points directions seen in both images (camera I and camera R, the same K)."""
    K = np.array([[1000.0, 0, 20.0], [0, 1000.0, 30.0], [0, 0, 1]]) if K is None else np.asarray(K, float)
    pp = K[:2, 2]
    Rs = [np.eye(3), np.asarray(R, float)]
    pts, images = [], []
    while len(pts) < n_points:
        u = np.array([rng.uniform(-size[0] / 2, size[0] / 2), rng.uniform(-size[1] / 2, size[1] / 2)]) + pp
        x = np.linalg.solve(K, np.append(u, 1.0))
        w = K @ Rs[1] @ x
        if w[2] <= 0:
            continue
        uv = w[:2] / w[2]
        if _in_view((uv - pp)[None, :], size)[0]:
            pts.append(x / np.linalg.norm(x))
            images.append({0: u, 1: uv})
    return {"K": K, "R": Rs, "X": np.array(pts), "images": images}


def two_view_run(scene, sigma: float, constraint: str, pattern=None, rng=None, lm: bool = True,
                 fixed_rotation: bool = False, refine: bool = True) -> dict:
    """{"K": non-iterative K of §6:6.9 (or None), "angle", "K_lm" (LM with skew = 0 and k_u = k_v)}."""
    imgs = _noisy(scene["images"], sigma, pattern, rng)
    Ps = chained_homographies(imgs, 2)
    P = opt.refine_homographies(imgs, Ps)["P"][1] if refine else Ps[1]
    res = fl.two_view_calibration(P, constraint)
    out = {"K": res["K"], "angle": res["angle"], "K_lm": None}
    if lm and res["K"] is not None:
        K0 = res["K"]
        R0 = scene["R"][1] if fixed_rotation else _nearest_rotation(np.linalg.inv(K0) @ fl.unit_determinant(P) @ K0)
        out["K_lm"] = opt.refine_rotating(imgs, K0, [np.eye(3), R0], zero_skew=True, square_pixels=True,
                                          fixed_rotations=fixed_rotation)["K"]
    return out


# --- §6:5.5: focal lengths from F -----------------------------------------------------------------------------------

def _focal_cameras(delta: float, f: float, D: float, half_angle_deg: float = 15.0):
    Ks = np.diag([f, f, 1.0])
    cams = []
    for sgn in (-1, 1):
        a = np.radians(sgn * half_angle_deg)
        d = np.array([np.sin(a), 0.0, np.cos(a)])  # principal ray direction
        c = -D * d + np.array([0.0, sgn * delta / 2, 0.0])
        R = _looking_along(d)
        cams.append((Ks @ np.hstack([R, -(R @ c)[:, None]]), R, c, d))
    return cams


def _axis_offset(cams, f) -> float:
    """alpha: the distance in pixels from the principal point of image 1 to the image of camera 2's principal
    axis (a line through c_2 along d_2)."""
    P1 = cams[0][0]
    c2, d2 = cams[1][2], cams[1][3]
    a = P1 @ np.append(c2, 1.0)
    b = P1 @ np.append(d2, 0.0)
    line = np.cross(a, b)
    return abs(line[2]) / np.hypot(line[0], line[1])


def focal_scene(rng, alpha: float, f: float = 400.0, D: float = 1.5, n_points: int = 30) -> dict:
    """The two cameras of §6:5.5 with principal-axis offset alpha pixels, and n_points points in the ball of
    diameter 1.5 about the origin (all in front of both cameras)."""
    lo, hi = 0.0, 2.0
    for _ in range(80):  # alpha grows with delta: bisection
        mid = (lo + hi) / 2
        if _axis_offset(_focal_cameras(mid, f, D), f) < alpha:
            lo = mid
        else:
            hi = mid
    cams = _focal_cameras((lo + hi) / 2, f, D)
    X = []
    while len(X) < n_points:
        x = rng.uniform(-0.75, 0.75, size=3)
        if np.linalg.norm(x) <= 0.75:
            X.append(x)
    X = np.array(X)
    images = [fl.project(P, X) for P, *_ in cams]
    alphas = (_axis_offset(cams, f), _axis_offset(cams[::-1], f))
    return {"cameras": [c[0] for c in cams], "X": X, "images": images, "f": f, "alpha": alphas,
            "delta": (lo + hi) / 2}


def fundamental_8point(u1, u2) -> np.ndarray:
    """F (u2^T F u1 = 0) by the normalised 8-point algorithm with the rank-2 constraint (seed 002 Part II)."""
    T1, T2 = fl._normaliser(u1), fl._normaliser(u2)
    a = (T1 @ np.column_stack([u1, np.ones(len(u1))]).T).T
    b = (T2 @ np.column_stack([u2, np.ones(len(u2))]).T).T
    D = np.array([np.kron(y, x) for x, y in zip(a, b)])
    F = np.linalg.svd(D)[2][-1].reshape(3, 3)
    U, S, Vt = np.linalg.svd(F)
    F = U @ np.diag([S[0], S[1], 0.0]) @ Vt
    return T2.T @ F @ T1


def triangulate(cams, uvs) -> np.ndarray:
    """Linear (DLT) triangulation of one point seen as uvs[i] by cams[i]; homogeneous 4-vector."""
    rows = []
    for P, uv in zip(cams, uvs):
        P = np.asarray(P, float)
        rows.append(uv[0] * P[2] - P[0])
        rows.append(uv[1] * P[2] - P[1])
    return np.linalg.svd(np.array(rows))[2][-1]


def resection(X, uv) -> np.ndarray:
    """The 3x4 camera from >= 6 points X (n x 4) and their images uv (n x 2), by the DLT."""
    rows = []
    for x, (u, v) in zip(X, uv):
        z = np.zeros(4)
        rows.append(np.concatenate([x, z, -u * x]))
        rows.append(np.concatenate([z, x, -v * x]))
    return np.linalg.svd(np.array(rows))[2][-1].reshape(3, 4)


def canonical_cameras(F) -> tuple:
    """P = [I | 0], P' = [[e']_x F + e' e'^T | e'] (the canonical pair of seed 002 Part II, F^T e' = 0, with the
    free vector w = e' of the family [[e']_x F + e' w^T | e'] so that P' has a finite centre, as (6.6) needs)."""
    e2 = np.linalg.svd(F.T)[2][-1]
    return np.hstack([np.eye(3), np.zeros((3, 1))]), np.hstack([fl.skew(e2) @ F + np.outer(e2, e2), e2[:, None]])


def essential_decompositions(E) -> list:
    """The four (R, t) with E ~ [t]_x R (twisted pair and baseline sign)."""
    U, _, Vt = np.linalg.svd(E)
    if np.linalg.det(U) < 0:
        U = -U
    if np.linalg.det(Vt) < 0:
        Vt = -Vt
    W = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    t = U[:, 2]
    return [(U @ W @ Vt, t), (U @ W @ Vt, -t), (U @ W.T @ Vt, t), (U @ W.T @ Vt, -t)]


def focal_run(scene, sigma: float, rng) -> dict:
    """One noisy trial of §6:5.5: {"success", "f1", "f2", "ratio", "rms3d"} (NaN where the algorithm failed)."""
    u1 = scene["images"][0] + sigma * rng.normal(size=scene["images"][0].shape)
    u2 = scene["images"][1] + sigma * rng.normal(size=scene["images"][1].shape)
    F = fundamental_8point(u1, u2)
    res = fl.focal_lengths(F)
    out = {"success": res["degenerate"] is None, "f1": np.nan, "f2": np.nan, "ratio": np.nan, "rms3d": np.nan}
    if not out["success"]:
        return out
    f1, f2 = np.sqrt(res["f1_squared"]), np.sqrt(res["f2_squared"])
    out.update(f1=f1, f2=f2, ratio=f1 / f2)
    K1, K2 = np.diag([f1, f1, 1.0]), np.diag([f2, f2, 1.0])
    E = K2.T @ F @ K1
    P1 = np.hstack([np.eye(3), np.zeros((3, 1))])
    best = None
    for R, t in essential_decompositions(E):
        P2 = np.hstack([R, t[:, None]])
        Xh = np.array([triangulate([K1 @ P1, K2 @ P2], [a, b]) for a, b in zip(u1, u2)])
        Xe = Xh[:, :3] / Xh[:, 3:4]
        front = np.sum((Xe[:, 2] > 0) & ((Xe @ R.T + t)[:, 2] > 0))
        if best is None or front > best[0]:
            best = (front, Xe)
    s, R, t = fl.horn_alignment(best[1], scene["X"])
    Y = s * best[1] @ R.T + t
    out["rms3d"] = float(np.sqrt(np.mean(np.sum((Y - scene["X"]) ** 2, axis=1))))
    return out


# --- §6:4.4: Euclidean reconstruction from projective ----------------------------------------------------------------

def upgrade_scene(rng, n_views: int, n_points: int, K, distance=(2.5, 0.25)) -> dict:
    """Points uniform in the unit ball; cameras K [R_i | -R_i c_i] at a Gaussian distance from the centre, principal
    ray through a random point of the sphere of radius 0.1, random roll; camera 0 is moved to K [I | 0] by a
    Euclidean change of world frame (the frame of §6:4).  ``images[i]`` is n x 2."""
    K = np.asarray(K, float)
    X = []
    while len(X) < n_points:
        x = rng.uniform(-1, 1, size=3)
        if np.linalg.norm(x) <= 1:
            X.append(x)
    X = np.array(X)
    Rs, cs = [], []
    for _ in range(n_views):
        while True:
            d = rng.normal(size=3)
            d /= np.linalg.norm(d)
            target = rng.normal(size=3)
            target *= 0.1 / np.linalg.norm(target)
            c = target - max(rng.normal(*distance), 1.2) * d
            R = _looking_along(d, rng.uniform(-np.pi, np.pi))
            if np.all((X - c) @ R[2] > 0.05):
                break
        Rs.append(R)
        cs.append(c)
    R0, c0 = Rs[0], cs[0]
    Xw = (X - c0) @ R0.T  # world frame of camera 0
    Rw = [R @ R0.T for R in Rs]
    cw = [R0 @ (c - c0) for c in cs]
    cams = [K @ np.hstack([R, -(R @ c)[:, None]]) for R, c in zip(Rw, cw)]
    images = [fl.project(P, Xw) for P in cams]
    return {"K": K, "R": Rw, "c": cw, "X": Xw, "cameras": cams, "images": images}


def _projective_reconstruction(images) -> dict:
    """Step 1 of §6:4.3 in float."""
    m = len(images)
    F = fundamental_8point(images[0], images[1])
    P0, P1 = canonical_cameras(F)
    X = np.array([triangulate([P0, P1], [images[0][j], images[1][j]]) for j in range(len(images[0]))])
    X = X / X[:, 3:4]
    b = opt.projective_bundle(images[:2], [P0, P1], X)
    cams, X = b["cameras"], np.column_stack([b["X"], np.ones(len(b["X"]))])
    for i in range(2, m):
        cams.append(resection(X, images[i]))
    X = np.array([triangulate(cams, [images[i][j] for i in range(m)]) for j in range(len(X))])
    X = X / X[:, 3:4]
    b = opt.projective_bundle(images, cams, X)
    return {"cameras": b["cameras"], "X": np.column_stack([b["X"], np.ones(len(b["X"]))]), "rms": b["rms"]}


def _signed(cams, X):
    """Flip points and cameras so every point has w > 0 in camera 0 and the majority sign is + in every camera."""
    X = X * np.sign(X @ cams[0][2])[:, None]
    out = [cams[0]]
    for P in cams[1:]:
        s = np.sign(np.sum(np.sign(X @ P[2])))
        out.append(P * (s if s != 0 else 1))
    return out, X


def cheiral_lp_float(cams, X) -> np.ndarray | None:
    """h maximising d subject to a^T h >= d for the cheiral rows (signed centres, points), -1 <= h_k <= 1
    (§4:7), by scipy's HiGHS; None when infeasible (d <= 0)."""
    from ..optional import require

    linprog = require("scipy.optimize").linprog
    cams, X = _signed(cams, X)
    rows = [fl_signed_centre(P) for P in cams] + list(X)
    best = None
    for sgn in (1, -1):
        A = np.array([r if k < len(cams) else sgn * r for k, r in enumerate(rows)])
        A = A / np.linalg.norm(A, axis=1)[:, None]
        res = linprog(c=[0, 0, 0, 0, -1], A_ub=np.column_stack([-A, np.ones(len(A))]), b_ub=np.zeros(len(A)),
                      bounds=[(-1, 1)] * 4 + [(None, None)], method="highs")
        if res.status == 0 and -res.fun > 0 and (best is None or -res.fun > best[0]):
            best = (-res.fun, res.x[:4], A)
    return None if best is None else best


def fl_signed_centre(P) -> np.ndarray:
    """c_i = (-1)^i det P^(i) (Definition 4.8), float."""
    P = np.asarray(P, float)
    return np.array([(-1) ** (i + 1) * np.linalg.det(np.delete(P, i, axis=1)) for i in range(4)])


def _candidates_v(cams, X, rng, n_candidates: int, max_draws: int = 1500) -> list:
    """Steps 2-3 of §6:4.3: v from the cheiral LP, then random points of the cheiral region (h = h_LP + noise,
    kept if every cheiral inequality holds) until n_candidates give a positive definite C."""
    lp = cheiral_lp_float(cams, X)
    if lp is None:
        return []
    d, h0, A = lp
    out = []
    h = h0.copy()
    for k in range(max_draws):
        if k > 0:  # hit-and-run in {A h > 0, |h_k| <= 1}: a uniform point of a random chord through h
            u = rng.normal(size=4)
            lo, hi = _chord(A, h, u)
            h = h + rng.uniform(lo, hi) * u
        if abs(h[3]) < 1e-12:
            continue
        v = h[:3] / h[3]
        Bs = [P[:, :3] @ (np.eye(3) + np.outer(-np.linalg.solve(P[:, :3], P[:, 3]), v)) for P in cams[1:]]
        C, K = fl.calibrate_from_conjugates(Bs)
        if K is not None:
            out.append((K, v))
            if len(out) >= n_candidates:
                break
    return out


def _chord(A, h, u) -> tuple:
    """(lo, hi): h + s u stays in {A h >= 0, -1 <= h_k <= 1} for lo <= s <= hi (h strictly inside)."""
    lo, hi = -np.inf, np.inf
    rows = np.vstack([A, np.eye(4), -np.eye(4)])
    rhs = np.concatenate([np.zeros(len(A)), -np.ones(4), -np.ones(4)])  # rows . x >= rhs
    a, b = rows @ u, rows @ h - rhs
    for ai, bi in zip(a, b):
        if ai > 0:
            lo = max(lo, -bi / ai)
        elif ai < 0:
            hi = min(hi, -bi / ai)
    return lo, hi


def _euclidean_from(cams, X, K, v):
    """Cameras K [R_i | -R_i c_i] nearest to P_i H^{-1} (R_i from the RQ of (6.7)) and points H x_j."""
    Hi = np.block([[K, np.zeros((3, 1))], [-(v @ K)[None, :], np.ones((1, 1))]])
    H = np.linalg.inv(Hi)
    Xe = X @ H.T
    Xe = Xe[:, :3] / Xe[:, 3:4]
    Rs, cs = [], []
    for P in cams:
        M = P @ Hi
        _, R = fl.rq(M[:, :3])
        if np.linalg.det(R) < 0:
            R = -R
        Rs.append(R)
        cs.append(-np.linalg.solve(M[:, :3], M[:, 3]))
    return Rs, cs, Xe


def _residual(images, K, Rs, cs, Xe) -> float:
    errs = []
    for i, (R, c) in enumerate(zip(Rs, cs)):
        u = fl.project(K @ np.hstack([R, -(R @ c)[:, None]]), Xe)
        errs.append(np.sum((u - images[i]) ** 2, axis=1))
    return float(np.sqrt(np.mean(np.concatenate(errs))))


def upgrade_run(scene, sigma: float, rng, pattern=None, n_candidates: int = 4, final_lm: bool = True) -> dict:
    """§6:4.3 on noisy images: {"K4", "K5" (after steps 4 and 5), "delta1" (3-D RMS error after Horn alignment of
    the final points), "delta2", "delta3" (pixel RMS after steps 4 and 5), "projective_rms", "ok", "candidates"}.

    Conditioning (our choice, stated): all images are first mapped by one common similarity T (centroid to the
    origin, mean distance sqrt(2): the same T for every view keeps "one calibration for all cameras"), and
    K = T^{-1} K_T at the end.  Each of ``n_candidates`` positive definite candidates of step 3 is iterated through
    step 4 and the one with the smallest image residual goes through step 5 ("find several candidate vectors v and
    iterate from each of them, finally selecting the best solution", §6:4.2)."""
    noisy = [im + sigma * (pattern[i] if pattern is not None else rng.normal(size=im.shape))
             for i, im in enumerate(scene["images"])]
    T = fl._normaliser(np.vstack(noisy))
    Ti = np.linalg.inv(T)
    imgs = [fl.project(T, np.column_stack([im, np.ones(len(im))])) for im in noisy]
    pr = _projective_reconstruction(imgs)
    cams, X = pr["cameras"], pr["X"]
    out = {"ok": False, "projective_rms": pr["rms"] / T[0, 0], "K4": None, "K5": None, "delta1": np.nan,
           "delta2": np.nan, "delta3": np.nan, "candidates": 0}
    best = None
    cands = _candidates_v(cams, X, rng, n_candidates)
    out["candidates"] = len(cands)
    for K0, v0 in cands:  # step 4 from every candidate; the best (smallest image residual) goes on to step 5
        r = opt.upgrade_lm(cams, K0, v0)
        K4, v4 = r["K"], r["v"]
        if K4[0, 0] < 0 or K4[1, 1] < 0:
            continue
        Rs, cs, Xe = _euclidean_from(cams, X, K4, v4)
        if np.median((Xe - cs[0]) @ Rs[0][2]) < 0:  # points behind the cameras: the point reflection x -> -x
            cs, Xe = [-c for c in cs], -Xe           # keeps every image (K R (x - c) changes sign)
        d2 = _residual(noisy, Ti @ K4, Rs, cs, Xe)
        if best is None or d2 < best[0]:
            best = (d2, K4, Rs, cs, Xe)
    if best is None:
        return out
    d2, K4, Rs, cs, Xe = best
    t = {"K4": Ti @ K4, "delta2": d2, "K5": Ti @ K4, "X": Xe, "delta3": np.nan}
    if final_lm:
        ims = [[imgs[i][j] for j in range(len(Xe))] for i in range(len(imgs))]
        d = opt.direct_euclidean_lm(ims, K4, Rs, cs, Xe, passes=1, max_nfev=60)
        t.update(K5=Ti @ d["K"], X=d["X"], delta3=d["rms"] / T[0, 0])
    out.update(ok=True, K4=t["K4"] / t["K4"][2, 2], K5=t["K5"] / t["K5"][2, 2], delta2=t["delta2"],
               delta3=t["delta3"])
    s, R, tr = fl.horn_alignment(t["X"], scene["X"])
    Y = s * t["X"] @ R.T + tr
    out["delta1"] = float(np.sqrt(np.mean(np.sum((Y - scene["X"]) ** 2, axis=1))))
    return out
