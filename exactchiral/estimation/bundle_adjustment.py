"""The algebra of bundle adjustment, seed 002 §2:1, exactly: Newton (Gauss-Newton) steps and the normal equations
(§2:1.1), the augmented normal equations of Levenberg-Marquardt (§2:1.2), weights (§2:1.3), the sparse block
solution of §2:1.4 -- (2.3)-(2.10) -- against the dense solve, and the parametrisation of §2:1.5.  The float runs
(scipy's ``least_squares`` with a sparse Jacobian pattern) are :mod:`.bundle_adjustment_float`.

**Parametrisation (§2:1.5).**  Unknowns: the 12 entries (row-major) of every camera P_i that is not fixed (P_0 =
[I | 0] by default), then the inhomogeneous coordinates of every point x_j in R^3 (the order of (2.3): Delta(P),
then Delta(X)).  Residuals: for each observed pair (i, j) (missing observations are simply absent: "rows missing
from the matrix") ``eps(u_j^i) = u_j^i - u^_j^i`` with ``u^ = ((P x^)_1, (P x^)_2) / (P x^)_3`` and
``x^ = (x_j, 1)`` -- so ``eps = y^ - f(x)`` as in §2:1.1 and ``J = d u^ / d(params)``.  Index convention: camera
i, point j, as §2:1.4 writes u_j^i (Part II's intro uses the opposite order; we name them explicitly).

**Blocks (2.4).**  ``D(u_j^i, P_i)`` (2 x 12) and ``D(u_j^i, x_j)`` (2 x 3) by the quotient rule
(:func:`camera_derivative`, :func:`point_derivative`); ``U_i = sum_j D_P^T C_ij D_P``, ``V_j = sum_i D_x^T C_ij D_x``,
``W_ij = D_P^T C_ij D_x``, ``eps(P_i) = sum_j D_P^T C_ij eps_ij``, ``eps(x_j) = sum_i D_x^T C_ij eps_ij``, where
C_ij is the weight (inverse covariance, §2:1.3) of the observation (the identity unless given).  Priors
(§2:1.4's extension 2: an estimated value with a confidence weight) on a camera or a point add their information
matrix to U_i or V_j and ``Lambda (target - current)`` to the right-hand side.  LM's augmentation (§2:1.2)
multiplies the diagonal entries of U_i and V_j by (1 + lambda) (:func:`normal_blocks`).

**The sparse solution (2.5)-(2.10)** (:func:`sparse_solve`): ``A_ik = delta_ik U_i - sum_j W_ij V_j^{-1}
W_kj^T`` (2.8), ``b_i = eps(P_i) - sum_j W_ij V_j^{-1} eps(x_j)`` (2.9), ``A Delta(P) = b`` (2.6), and the
back-substitution ``Delta(x_j) = V_j^{-1} (eps(x_j) - sum_i W_ij^T Delta(P_i))`` (2.10).  The text calls the
block back-substitution "the back-substitution given by (2.10)"; it means (2.7) (a cross-reference slip).
:func:`dense_normal_equations` forms ``J^T C J`` and ``J^T C eps`` from the dense Jacobian, which the block
formulas must equal exactly.  ``SparseSolution.counts`` records the block operations done (the text: "linear in
the number of points and in the number of observed points").
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, as_vector, identity, to_rational, zeros

__all__ = ["Reconstruction", "projection", "camera_derivative", "point_derivative", "residual", "residuals",
           "jacobian", "cost", "weight_matrix", "dense_normal_equations", "augment", "NormalBlocks",
           "normal_blocks", "assemble", "reduced_camera_system", "SparseSolution", "sparse_solve", "dense_solve",
           "apply_step", "gauss_newton_step", "independent_columns", "LMIteration", "lm_iteration",
           "unknown_count", "is_positive_definite", "I0"]

I0 = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])


@dataclass
class Reconstruction:
    """Cameras (3 x 4 Matrices), points (3-vectors, inhomogeneous), observations {(i, j): (u, v)} (measured image
    points), ``fixed`` the indices of the cameras held fixed (default: P_0)."""

    cameras: list
    points: list
    observations: dict
    fixed: tuple = (0,)

    def __post_init__(self):
        self.cameras = [as_matrix(P.matrix if hasattr(P, "matrix") else P, shape=(3, 4)) for P in self.cameras]
        pts = []
        for x in self.points:
            x = as_vector(x)
            if len(x) == 4:
                if x[3] == 0:
                    raise InputError("§2:1.5 parametrises the points by their 3D coordinates: a point at infinity "
                                     "has none")
                x = x[0:3] / x[3]
            if len(x) != 3:
                raise InputError(f"a point has 3 coordinates (or 4 homogeneous ones), got {len(x)}")
            pts.append(x)
        self.points = pts
        obs = {}
        for (i, j), u in self.observations.items():
            if not (0 <= i < len(self.cameras) and 0 <= j < len(self.points)):
                raise InputError(f"observation ({i}, {j}) names a camera or point that does not exist")
            u = as_vector(u)
            obs[(i, j)] = u if len(u) == 2 else Vector([u[0] / u[2], u[1] / u[2]])
        self.observations = dict(sorted(obs.items()))
        self.fixed = tuple(sorted(set(self.fixed)))

    @property
    def free_cameras(self) -> list:
        return [i for i in range(len(self.cameras)) if i not in self.fixed]

    @property
    def keys(self) -> list:
        """The observed pairs (i, j) in the row order of the Jacobian."""
        return list(self.observations)

    def camera_column(self, i: int) -> int:
        return 12 * self.free_cameras.index(i)

    def point_column(self, j: int) -> int:
        return 12 * len(self.free_cameras) + 3 * j

    @property
    def n_unknowns(self) -> int:
        return 12 * len(self.free_cameras) + 3 * len(self.points)


def unknown_count(n_cameras: int, n_points: int, n_fixed: int = 1) -> int:
    """The number of unknowns of §2:1.5's parametrisation: 12 per free camera and 3 per point."""
    return 12 * (n_cameras - n_fixed) + 3 * n_points


def _xh(x: Vector) -> Vector:
    return Vector(list(x) + [1])


def _image(P: Matrix, x: Vector) -> Vector:
    y = P @ _xh(x)
    if y[2] == 0:
        raise InputError("a point projects to the line at infinity of an image (P x^ has third coordinate 0)")
    return y


def projection(P, x) -> Vector:
    """u^ = ((P x^)_1, (P x^)_2) / (P x^)_3, x^ = (x, 1)."""
    y = _image(as_matrix(P), as_vector(x))
    return Vector([y[0] / y[2], y[1] / y[2]])


def camera_derivative(P, x) -> Matrix:
    """D(u, P) (2 x 12): d u^_k / d P[r, l] = (delta_rk x^_l - delta_r3 u^_k x^_l) / (P x^)_3 (row-major)."""
    P, x = as_matrix(P), as_vector(x)
    y = _image(P, x)
    xh = _xh(x)
    rows = []
    for k in range(2):
        row = [fmpq(0)] * 12
        for l in range(4):
            row[4 * k + l] = xh[l] / y[2]
            row[8 + l] = -y[k] * xh[l] / (y[2] * y[2])
        rows.append(row)
    return Matrix(rows)


def point_derivative(P, x) -> Matrix:
    """D(u, x) (2 x 3): d u^_k / d x_l = (P[k, l] (P x^)_3 - (P x^)_k P[2, l]) / (P x^)_3^2."""
    P, x = as_matrix(P), as_vector(x)
    y = _image(P, x)
    return Matrix([[(P[k, l] * y[2] - y[k] * P[2, l]) / (y[2] * y[2]) for l in range(3)] for k in range(2)])


def residual(rec: Reconstruction, i: int, j: int) -> Vector:
    """eps(u_j^i) = u_j^i - u^_j^i."""
    return rec.observations[(i, j)] - projection(rec.cameras[i], rec.points[j])


def residuals(rec: Reconstruction) -> Vector:
    out = []
    for i, j in rec.keys:
        out += list(residual(rec, i, j))
    return Vector(out)


def jacobian(rec: Reconstruction) -> Matrix:
    """The dense J = d u^ / d(params) (2 * #observations x n_unknowns), rows in :attr:`Reconstruction.keys` order."""
    free = set(rec.free_cameras)
    rows = []
    for i, j in rec.keys:
        P, x = rec.cameras[i], rec.points[j]
        Dx = point_derivative(P, x)
        DP = camera_derivative(P, x) if i in free else None
        for k in range(2):
            row = [fmpq(0)] * rec.n_unknowns
            if DP is not None:
                c = rec.camera_column(i)
                for l in range(12):
                    row[c + l] = DP[k, l]
            c = rec.point_column(j)
            for l in range(3):
                row[c + l] = Dx[k, l]
            rows.append(row)
    return Matrix(rows, shape=(len(rows), rec.n_unknowns)) if rows else zeros(0, rec.n_unknowns)


def weight_matrix(rec: Reconstruction, weights: dict | None) -> Matrix:
    """The block-diagonal C^{-1} of the residual vector: ``weights[(i, j)]`` (2 x 2, symmetric positive definite)
    for each observation, the identity where none is given."""
    n = 2 * len(rec.keys)
    W = zeros(n, n)
    rows = [[fmpq(0)] * n for _ in range(n)]
    for r, key in enumerate(rec.keys):
        C = as_matrix(weights[key], shape=(2, 2)) if weights and key in weights else identity(2)
        for a in range(2):
            for b in range(2):
                rows[2 * r + a][2 * r + b] = C[a, b]
    return Matrix(rows, shape=(n, n)) if n else W


def cost(rec: Reconstruction, weights: dict | None = None) -> fmpq:
    """(2.2): sum over observations of eps^T C eps (C the observation's weight; the squared image distance when
    unweighted)."""
    total = fmpq(0)
    for key in rec.keys:
        e = residual(rec, *key)
        C = as_matrix(weights[key], shape=(2, 2)) if weights and key in weights else identity(2)
        total += e.dot(C @ e)
    return total


def _prior_rows(rec: Reconstruction, priors: dict | None) -> tuple:
    """(rows of the prior 'Jacobian', prior residuals, information blocks) for the dense form of the priors:
    a prior on a block is the residual (target - current) with Jacobian the identity on that block."""
    if not priors:
        return [], [], []
    rows, res, info = [], [], []
    for (what, idx), (Lam, target) in priors.items():
        Lam, target = as_matrix(Lam), as_vector(target)
        if what == "camera":
            if idx in rec.fixed:
                raise InputError(f"a prior on camera {idx}, which is fixed")
            col, cur = rec.camera_column(idx), Vector(rec.cameras[idx].entries())
        elif what == "point":
            col, cur = rec.point_column(idx), rec.points[idx]
        else:
            raise InputError(f"a prior is on a 'camera' or a 'point', not {what!r}")
        if Lam.shape != (len(cur), len(cur)) or len(target) != len(cur):
            raise InputError(f"the prior on {what} {idx} needs a {len(cur)} x {len(cur)} information matrix and "
                             f"a target of length {len(cur)}")
        for a in range(len(cur)):
            row = [fmpq(0)] * rec.n_unknowns
            row[col + a] = fmpq(1)
            rows.append(row)
        res += list(target - cur)
        info.append(Lam)
    return rows, res, info


def dense_normal_equations(rec: Reconstruction, weights: dict | None = None, priors: dict | None = None) -> tuple:
    """(N, g) = (J^T C J, J^T C eps) from the dense Jacobian (2.3), priors appended as rows with their
    information matrices in C."""
    J, e = jacobian(rec), residuals(rec)
    C = weight_matrix(rec, weights)
    prow, pres, pinfo = _prior_rows(rec, priors)
    if prow:
        J = Matrix(J.rows() + prow, shape=(J.nrows + len(prow), J.ncols)) if J.nrows else Matrix(prow)
        e = Vector(list(e) + pres)
        n0 = C.nrows
        size = n0 + len(prow)
        rows = [[fmpq(0)] * size for _ in range(size)]
        for a in range(n0):
            for b in range(n0):
                rows[a][b] = C[a, b]
        off = n0
        for L in pinfo:
            for a in range(L.nrows):
                for b in range(L.ncols):
                    rows[off + a][off + b] = L[a, b]
            off += L.nrows
        C = Matrix(rows)
    JtC = J.T @ C
    return JtC @ J, JtC @ e


def augment(N: Matrix, lam) -> Matrix:
    """N' with N'_ii = (1 + lambda) N_ii and N'_ij = N_ij (§2:1.2)."""
    lam = to_rational(lam)
    rows = [list(r) for r in N.rows()]
    for i in range(N.nrows):
        rows[i][i] = rows[i][i] * (1 + lam)
    return Matrix(rows, shape=N.shape)


@dataclass
class NormalBlocks:
    """The blocks of (2.4): U[i] (12 x 12), V[j] (3 x 3), W[(i, j)] (12 x 3), eP[i] (12), eX[j] (3), for the free
    cameras i and all points j (augmented by ``lam`` when given)."""

    rec: Reconstruction
    U: dict
    V: dict
    W: dict
    eP: dict
    eX: dict
    lam: object = 0


def _add(d: dict, key, M):
    d[key] = M if key not in d else d[key] + M


def normal_blocks(rec: Reconstruction, lam=0, weights: dict | None = None, priors: dict | None = None
                  ) -> NormalBlocks:
    """(2.4), with the observation weights, the priors and LM's augmentation (module docstring)."""
    free = set(rec.free_cameras)
    U = {i: zeros(12, 12) for i in rec.free_cameras}
    V = {j: zeros(3, 3) for j in range(len(rec.points))}
    eP = {i: Vector([0] * 12) for i in rec.free_cameras}
    eX = {j: Vector([0] * 3) for j in range(len(rec.points))}
    W = {}
    for (i, j) in rec.keys:
        P, x = rec.cameras[i], rec.points[j]
        e = residual(rec, i, j)
        C = as_matrix(weights[(i, j)], shape=(2, 2)) if weights and (i, j) in weights else identity(2)
        Dx = point_derivative(P, x)
        DxtC = Dx.T @ C
        V[j] = V[j] + DxtC @ Dx
        eX[j] = eX[j] + DxtC @ e
        if i in free:
            DP = camera_derivative(P, x)
            DPtC = DP.T @ C
            U[i] = U[i] + DPtC @ DP
            eP[i] = eP[i] + DPtC @ e
            W[(i, j)] = DPtC @ Dx
    for (what, idx), (Lam, target) in (priors or {}).items():
        Lam, target = as_matrix(Lam), as_vector(target)
        if what == "camera":
            U[idx] = U[idx] + Lam
            eP[idx] = eP[idx] + Lam @ (target - Vector(rec.cameras[idx].entries()))
        else:
            V[idx] = V[idx] + Lam
            eX[idx] = eX[idx] + Lam @ (target - rec.points[idx])
    lam = to_rational(lam)
    if lam != 0:
        U = {i: augment(M, lam) for i, M in U.items()}
        V = {j: augment(M, lam) for j, M in V.items()}
    return NormalBlocks(rec, U, V, W, eP, eX, lam)


def assemble(b: NormalBlocks) -> tuple:
    """The dense (N, g) of (2.3) put together from the blocks: [[U, W], [W^T, V]] and (eps(P); eps(X))."""
    rec = b.rec
    n = rec.n_unknowns
    rows = [[fmpq(0)] * n for _ in range(n)]
    g = [fmpq(0)] * n

    def put(r0, c0, M):
        for a in range(M.nrows):
            for c in range(M.ncols):
                rows[r0 + a][c0 + c] = M[a, c]

    for i in rec.free_cameras:
        c = rec.camera_column(i)
        put(c, c, b.U[i])
        for a in range(12):
            g[c + a] = b.eP[i][a]
    for j in range(len(rec.points)):
        c = rec.point_column(j)
        put(c, c, b.V[j])
        for a in range(3):
            g[c + a] = b.eX[j][a]
    for (i, j), M in b.W.items():
        put(rec.camera_column(i), rec.point_column(j), M)
        put(rec.point_column(j), rec.camera_column(i), M.T)
    return Matrix(rows, shape=(n, n)), Vector(g)


def _inverse(M: Matrix, what: str) -> Matrix:
    if M.det() == 0:
        raise InputError(f"{what} is singular (augment the normal equations, lambda > 0: §2:1.4)")
    return M.inverse()


def reduced_camera_system(b: NormalBlocks) -> tuple:
    """(A, rhs, Vinv): A_ik of (2.8) and b_i of (2.9) as a dense (12 m' x 12 m') matrix and vector over the free
    cameras, and the V_j^{-1} used; only pairs of cameras that see a common point get a product."""
    rec = b.rec
    free = rec.free_cameras
    Vinv = {j: _inverse(V, f"V_{j}") for j, V in b.V.items()}
    seen = {}
    for (i, j) in b.W:
        seen.setdefault(j, []).append(i)
    Ablk = {(i, k): (b.U[i] if i == k else zeros(12, 12)) for i in free for k in free}
    rhs = {i: b.eP[i] for i in free}
    products = 0
    for j, cams in seen.items():
        WV = {i: b.W[(i, j)] @ Vinv[j] for i in cams}
        for i in cams:
            rhs[i] = rhs[i] - WV[i] @ b.eX[j]
            for k in cams:
                Ablk[(i, k)] = Ablk[(i, k)] - WV[i] @ b.W[(k, j)].T
                products += 1
    m = len(free)
    rows = [[fmpq(0)] * (12 * m) for _ in range(12 * m)]
    for (i, k), M in Ablk.items():
        r0, c0 = 12 * free.index(i), 12 * free.index(k)
        for a in range(12):
            for c in range(12):
                rows[r0 + a][c0 + c] = M[a, c]
    vec = []
    for i in free:
        vec += list(rhs[i])
    A = Matrix(rows, shape=(12 * m, 12 * m)) if m else zeros(0, 0)
    return A, Vector(vec), Vinv, products


@dataclass
class SparseSolution:
    """Delta(P_i) (dict, free cameras) and Delta(x_j) (dict) from (2.6)-(2.10); the reduced matrix A and vector
    b; ``counts`` of block operations: V_j inversions, W V^{-1} W^T products of (2.8), back-substitution
    products of (2.10)."""

    dP: dict
    dX: dict
    A: Matrix
    b: Vector
    counts: dict = field(default_factory=dict)

    def vector(self, rec: Reconstruction) -> Vector:
        """(Delta(P); Delta(X)) in the column order of :func:`jacobian`."""
        out = []
        for i in rec.free_cameras:
            out += list(self.dP[i])
        for j in range(len(rec.points)):
            out += list(self.dX[j])
        return Vector(out)


def sparse_solve(b: NormalBlocks) -> SparseSolution:
    """(2.6) then the back-substitution (2.10), block by block (module docstring)."""
    rec = b.rec
    A, rhs, Vinv, products = reduced_camera_system(b)
    free = rec.free_cameras
    if free:
        if A.det() == 0:
            raise InputError("the reduced camera system (2.6) is singular (augment it, lambda > 0: §2:1.4)")
        dPv = A.solve(rhs)
    else:
        dPv = Vector([])
    dP = {i: Vector(list(dPv)[12 * k:12 * k + 12]) for k, i in enumerate(free)}
    dX, back = {}, 0
    for j in range(len(rec.points)):
        r = b.eX[j]
        for i in free:
            if (i, j) in b.W:
                r = r - b.W[(i, j)].T @ dP[i]
                back += 1
        dX[j] = Vinv[j] @ r
    counts = {"V_inversions": len(Vinv), "reduced_products": products, "back_substitution_products": back,
              "reduced_dimension": A.nrows}
    return SparseSolution(dP, dX, A, rhs, counts)


def dense_solve(N: Matrix, g: Vector) -> Vector:
    """Delta with N Delta = g (N non-singular)."""
    if N.det() == 0:
        raise InputError("the normal equations are singular")
    return N.solve(g)


def apply_step(rec: Reconstruction, delta: Vector) -> Reconstruction:
    """x_{i+1} = x_i + Delta (§2:1.1), in the column order of :func:`jacobian`."""
    cams = list(rec.cameras)
    d = list(delta)
    for i in rec.free_cameras:
        c = rec.camera_column(i)
        cams[i] = Matrix([[rec.cameras[i][r, l] + d[c + 4 * r + l] for l in range(4)] for r in range(3)])
    pts = [rec.points[j] + Vector(d[rec.point_column(j):rec.point_column(j) + 3]) for j in range(len(rec.points))]
    return Reconstruction(cams, pts, rec.observations, rec.fixed)


def is_positive_definite(M: Matrix) -> bool:
    """Exactly: the symmetric M is positive definite (every pivot of symmetric Gaussian elimination, without
    row exchanges, is > 0 -- equivalently every leading principal minor is)."""
    if M != M.T:
        return False
    n = M.nrows
    a = [list(r) for r in M.rows()]
    for k in range(n):
        if a[k][k] <= 0:
            return False
        for i in range(k + 1, n):
            f = a[i][k] / a[k][k]
            if f != 0:
                for j in range(k, n):
                    a[i][j] -= f * a[k][j]
    return True


def independent_columns(J: Matrix) -> list:
    """The pivot columns of J (rref): a maximal set of linearly independent columns; the remaining unknowns are
    held fixed by a gauge-fixed Newton step."""
    return list(J.rref()[1])


def gauss_newton_step(J: Matrix, eps: Vector, columns: list | None = None) -> Vector:
    """The Newton step of §2:1.1: the solution of J^T J Delta = J^T eps, over the given columns (the others 0;
    default: all, which needs J of full column rank)."""
    cols = list(range(J.ncols)) if columns is None else list(columns)
    Js = Matrix([[J[r, c] for c in cols] for r in range(J.nrows)], shape=(J.nrows, len(cols)))
    N = Js.T @ Js
    if N.det() == 0:
        raise InputError("J^T J is singular on these columns (fix the gauge: §2:1.5)")
    d = N.solve(Js.T @ eps)
    out = [fmpq(0)] * J.ncols
    for k, c in enumerate(cols):
        out[c] = d[k]
    return Vector(out)


@dataclass
class LMIteration:
    """One LM iteration (§2:1.2): the accepted reconstruction, the cost before and after, the lambda used for
    the accepted step, the lambda for the next iteration (used / 10) and the lambdas tried."""

    rec: Reconstruction
    cost_before: fmpq
    cost_after: fmpq
    lam: fmpq
    next_lam: fmpq
    tried: list


def lm_iteration(rec: Reconstruction, lam=fmpq(1, 1000), max_tries: int = 40, weights: dict | None = None
                 ) -> LMIteration:
    """One iteration of §2:1.2, exactly: solve the augmented normal equations (by the sparse method); accept if
    the error decreases (lambda / 10 next time), else lambda * 10 and solve again."""
    lam = to_rational(lam)
    c0 = cost(rec, weights)
    tried = []
    for _ in range(max_tries):
        tried.append(lam)
        step = sparse_solve(normal_blocks(rec, lam, weights))
        try:
            new = apply_step(rec, step.vector(rec))
            c1 = cost(new, weights)
        except InputError:  # the step sent a point onto a principal plane: an increase, in effect
            c1 = None
        if c1 is not None and c1 < c0:
            return LMIteration(new, c0, c1, lam, lam / 10, tried)
        lam *= 10
    raise InputError(f"LM: no decrease of the error after {max_tries} values of lambda (at a stationary point?)")
