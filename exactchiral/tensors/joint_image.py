"""The joint image and its Grassmannian (seed 001, Triggs §3-§5, §7.9).

m cameras ``P_i`` ((D_i + 1) x (d + 1) matrices of full row rank; 3x4 for 2D images of 3D space, 2x4 for 1D
cameras, 3x3 for images of a plane) stack into the **joint projection** ``P^alpha_a`` ((D + m) x (d + 1)).  Its
column span is the homogeneous joint image ``I^alpha``; its Grassmann coordinates are the **joint image
Grassmannian**

    I^{alpha_0 .. alpha_d} = (1/(d+1)!) P^{alpha_0}_{a_0} .. P^{alpha_d}_{a_d} eps^{a_0 .. a_d}
                           = P_0^{[alpha_0} .. P_d^{alpha_d]} = det[rows alpha_0 .. alpha_d] / (d+1)!

(§5; both printed expressions are *equal*, not just proportional).  Joint indices are 0-based and flat:
``alpha = offset_i + A`` (``3 i + A`` for 2D images), with ``(i, A)`` pairs accepted everywhere.

:class:`JointImage` reads the matching tensors off ``I`` by the paper's contractions (§7.1-7.3, §7.9), which for
2D images of 3D space reduce to single components (``A+1, A+2`` taken mod 3 are the cyclic complement):

* epipole (stated, §7.9)  ``e_i^{A_j} = (1/3!) eps_{A_i B_i C_i} I^{A_j A_i B_i C_i} = I^{(j,A), (i,0), (i,1), (i,2)}``;
  the sign Tables 1-2 need is ``\\hat e = -e = I^{(i,0),(i,1),(i,2),(j,A)}`` (``convention="triggs-table"``);
* ``F_{A_i A_j} = (1/4) eps eps I^{B_i C_i B_j C_j} = I^{(i,A+1),(i,A+2),(j,B+1),(j,B+2)}``;
* ``G_{A_i}^{A_j A_k} = (1/2) eps_{A_i B_i C_i} I^{B_i C_i A_j A_k} = I^{(i,A+1),(i,A+2),(j,B),(k,C)}``;
* ``H^{A_i A_j A_k A_l} = I^{A_i A_j A_k A_l}``,

and :func:`grassmannian_from_tensors` inverts this linearly (§7.9: ``C(3m,4) = 81 C(m,4) + 81 C(m,3) + 9 C(m,2) +
3 m(m-1)``) with the paper's inverse formulas ``I^{A_j A_i B_i C_i} = e_i^{A_j} eps^{A_i B_i C_i}``,
``I^{B_1 C_1 B_2 C_2} = F_{A_1 A_2} eps^{A_1 B_1 C_1} eps^{A_2 B_2 C_2}``, ``I^{A_1 B_1 A_2 A_3} = G_{C_1}^{A_2 A_3}
eps^{C_1 A_1 B_1}``, ``I^{A_1..A_4} = H``.
"""

from __future__ import annotations

from itertools import combinations
from math import comb, factorial, lcm

from flint import fmpq, fmpq_mat, nmod_mat

from ..errors import CameraError, InputError, ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector
from .conventions import TRIGGS, TRIGGS_TABLE, check_convention
from .epsilon import levi_civita
from .exterior import AntisymmetricTensor, apply_linear, in_span, span_witness
from .tensor import Tensor

__all__ = ["JointImage", "joint_projection", "camera_matrix", "degrees_of_freedom", "grassmannian_dimension",
           "grassmannian_from_tensors", "tensors_from_grassmannian", "jacobian_rank", "component_pattern",
           "linear_span_rank"]

_Z = fmpq(0)


def camera_matrix(P) -> Matrix:
    """A camera as a Matrix (a :class:`~exactchiral.geometry.Camera` or anything matrix-like) of full row rank
    (seed 001 §4: rank D_i + 1, e.g. rank 3 for a 3x4 camera)."""
    M = P.matrix if hasattr(P, "matrix") and not isinstance(P, Matrix) else as_matrix(P)
    if M.nrows > M.ncols:
        raise ShapeError(f"a camera has at most as many rows as columns, got {M.nrows}x{M.ncols}")
    if M.rank() != M.nrows:
        raise CameraError(f"a {M.nrows}x{M.ncols} projection must have rank {M.nrows} (seed 001 §4: a unique centre "
                          f"of projection); this one has rank {M.rank()}")
    return M


def joint_projection(cameras) -> Matrix:
    """``P^alpha_a = [P_1; ..; P_m]`` (seed 001 §3, §4)."""
    Ms = [camera_matrix(P) for P in cameras]
    if not Ms:
        raise ShapeError("a joint projection needs at least one camera")
    if len({M.ncols for M in Ms}) != 1:
        raise ShapeError("all cameras must see the same world (same number of columns)")
    return Matrix.from_rows([r for M in Ms for r in M.rows()])


def _int_rows(Ms) -> tuple:
    """Rows scaled to integers per camera: (int rows, per-row denominators)."""
    rows, den = [], []
    for M in Ms:
        d = 1
        for x in M.entries():
            d = lcm(d, int(x.q))
        for r in M.rows():
            rows.append(tuple(int(x.p) * (d // int(x.q)) for x in r))
            den.append(d)
    return rows, den


def _all_minors(rows: list, k: int) -> dict:
    """Every k x k minor (k = number of columns) of the integer rows, sorted row tuples -> int."""
    n = len(rows)
    out = {}
    if k == 4:
        pairs = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
        lap = []
        for a, (c, d) in enumerate(pairs):
            rest = tuple(x for x in range(4) if x not in (c, d))
            lap.append((a, pairs.index(rest), (-1) ** (c + d + 1)))
        p2 = {}
        for a, b in combinations(range(n), 2):
            ra, rb = rows[a], rows[b]
            p2[a, b] = tuple(ra[c] * rb[d] - ra[d] * rb[c] for c, d in pairs)
        for ix in combinations(range(n), 4):
            p, q = p2[ix[0], ix[1]], p2[ix[2], ix[3]]
            v = sum(s * p[u] * q[w] for u, w, s in lap)
            if v:
                out[ix] = v
        return out
    for ix in combinations(range(n), k):
        v = fmpq_mat(k, k, [rows[i][j] for i in ix for j in range(k)]).det()
        if v != 0:
            out[ix] = int(v.p)
    return out


class JointImage:
    """The joint image of m cameras with the given (fixed) scalings, and its Grassmannian ``I`` (seed 001 §5)."""

    def __init__(self, cameras):
        self.cameras = [camera_matrix(P) for P in cameras]
        self.P = joint_projection(self.cameras)
        self.blocks = tuple(M.nrows for M in self.cameras)
        self.m = len(self.blocks)
        self.d = self.P.ncols - 1
        self.offsets = tuple(sum(self.blocks[:i]) for i in range(self.m))
        self.n = sum(self.blocks)
        self._I = None

    # indices ----------------------------------------------------------------------------------------------------
    def alpha(self, i: int, A: int) -> int:
        """The flat joint index of coordinate A of image i (both 0-based)."""
        if not 0 <= i < self.m or not 0 <= A < self.blocks[i]:
            raise ShapeError(f"no coordinate {A} in image {i} (blocks {self.blocks})")
        return self.offsets[i] + A

    def image_of(self, alpha: int) -> tuple:
        for i in range(self.m - 1, -1, -1):
            if alpha >= self.offsets[i]:
                return i, alpha - self.offsets[i]
        raise ShapeError(f"joint index {alpha} out of range")

    def _flat(self, a) -> int:
        return self.alpha(*a) if isinstance(a, tuple) else int(a)

    # the Grassmannian ---------------------------------------------------------------------------------------------
    @property
    def I(self) -> AntisymmetricTensor:
        """``I^{alpha_0..alpha_d}`` (all C(D+m, d+1) components), ``= det(rows) / (d+1)!``."""
        if self._I is None:
            rows, den = _int_rows(self.cameras)
            k = self.d + 1
            scale = factorial(k)
            comps = {}
            for ix, v in _all_minors(rows, k).items():
                q = scale
                for i in ix:
                    q *= den[i]
                comps[ix] = fmpq(v, q)
            self._I = AntisymmetricTensor._raw(self.n, k, comps)
        return self._I

    def component(self, *alphas) -> fmpq:
        """``I^{alphas}`` for joint indices (flat ints or (image, coordinate) pairs) in any order."""
        return self.I[tuple(self._flat(a) for a in alphas)]

    def rank(self) -> int:
        """rank P^alpha: d + 1 iff the joint image is (d+1)-dimensional and P^alpha a bijection onto it (§4)."""
        return self.P.rank()

    def embed(self, i: int, x) -> Vector:
        """An image vector x^{A_i} as the element of H^alpha whose other components vanish (§4)."""
        x = as_vector(x)
        if len(x) != self.blocks[i]:
            raise ShapeError(f"image {i} has {self.blocks[i]} homogeneous coordinates, got {len(x)}")
        v = [_Z] * self.n
        for A, a in enumerate(x):
            v[self.offsets[i] + A] = a
        return Vector(v)

    def stack(self, points, scales=None) -> Vector:
        """``sum_i lambda_i x^{A_i}`` (scales default to 1)."""
        pts = [as_vector(x) for x in points]
        if len(pts) != self.m:
            raise ShapeError(f"{self.m} images but {len(pts)} points")
        lam = [fmpq(1)] * self.m if scales is None else list(scales)
        return Vector([lam[i] * pts[i][A] for i in range(self.m) for A in range(self.blocks[i])])

    def contains(self, x) -> bool:
        """Membership in the homogeneous joint image by the Grassmannian: ``I^{[alpha_0..alpha_d} x^{beta]} = 0``
        (§5, §6; the extraction drops the brackets)."""
        x = as_vector(x)
        if len(x) != self.n:
            raise ShapeError(f"a joint image vector has {self.n} components, got {len(x)}")
        return in_span(self.I, x)

    def membership_witness(self, x):
        return span_witness(self.I, as_vector(x))

    # matching tensors ---------------------------------------------------------------------------------------------
    def _require_2d_in_3d(self, *imgs):
        if self.d != 3 or any(self.blocks[i] != 3 for i in imgs):
            raise ShapeError("these matching tensors are defined for 2D images (3x4 cameras) of 3D space")

    def epipole(self, i: int, j: int, convention: str = TRIGGS) -> Vector:
        """The image in camera j of the centre of camera i: §7.9 ``e_i^{A_j} = (1/3!) eps_{A_iB_iC_i}
        I^{A_j A_i B_i C_i}`` (``"triggs"``), or the opposite sign ``\\hat e`` of Tables 1-2 (``"triggs-table"``)."""
        check_convention(convention, (TRIGGS, TRIGGS_TABLE))
        self._require_2d_in_3d(i, j)
        if i == j:
            raise ShapeError("an epipole needs two different images")
        ci = [self.alpha(i, A) for A in range(3)]
        if convention == TRIGGS:
            return Vector([self.I[(self.alpha(j, A),) + tuple(ci)] for A in range(3)])
        return Vector([self.I[tuple(ci) + (self.alpha(j, A),)] for A in range(3)])

    def epipole_literal(self, i: int, j: int) -> Vector:
        """§7.9 summed literally: ``(1/3!) sum eps_{A_i B_i C_i} I^{A_j A_i B_i C_i}`` (reference for tests)."""
        self._require_2d_in_3d(i, j)
        out = []
        for Aj in range(3):
            acc = _Z
            for A in range(3):
                for B in range(3):
                    for C in range(3):
                        e = levi_civita(A, B, C)
                        if e:
                            acc += e * self.component((j, Aj), (i, A), (i, B), (i, C))
            out.append(acc / 6)
        return Vector(out)

    def fundamental(self, i: int, j: int) -> Matrix:
        """``F_{A_i A_j} = (1/4) eps_{A_i B_i C_i} eps_{A_j B_j C_j} I^{B_i C_i B_j C_j}`` (§7.1); rows image i."""
        self._require_2d_in_3d(i, j)
        ent = [self.component((i, (A + 1) % 3), (i, (A + 2) % 3), (j, (B + 1) % 3), (j, (B + 2) % 3))
               for A in range(3) for B in range(3)]
        return Matrix._wrap(fmpq_mat(3, 3, ent))

    def trifocal(self, i: int, j: int, k: int) -> Tensor:
        """``G_{A_i}^{A_j A_k} = (1/2) eps_{A_i B_i C_i} I^{B_i C_i A_j A_k}`` (§7.2): axis 0 image i (covariant),
        axes 1, 2 images j, k in the order given (antisymmetric under swapping them)."""
        self._require_2d_in_3d(i, j, k)
        ent = [self.component((i, (A + 1) % 3), (i, (A + 2) % 3), (j, B), (k, C))
               for A in range(3) for B in range(3) for C in range(3)]
        return Tensor._raw((3, 3, 3), ent)

    def quadrifocal(self, i: int, j: int, k: int, l: int) -> Tensor:
        """``H^{A_i A_j A_k A_l} = I^{A_i A_j A_k A_l}`` (§7.3)."""
        self._require_2d_in_3d(i, j, k, l)
        ent = [self.component((i, A), (j, B), (k, C), (l, D)) for A in range(3) for B in range(3)
               for C in range(3) for D in range(3)]
        return Tensor._raw((3, 3, 3, 3), ent)

    def matching_tensors(self) -> dict:
        """All matching tensors with the keys of :func:`~exactchiral.tensors.matching.all_matching_tensors`
        (Triggs convention, stated epipoles)."""
        return tensors_from_grassmannian(self)

    def joint_epipole(self, i: int) -> Vector:
        """``e_i^alpha = (e_i^{A_1}, .., 0, .., e_i^{A_m})`` (§7.9): the joint image point where PI^alpha meets
        {x^{A_i} = 0}; equals ``P^alpha c_i / 24`` with c_i the epsilon-centre of camera i."""
        parts = []
        for j in range(self.m):
            parts.extend([_Z] * 3 if j == i else list(self.epipole(i, j)))
        return Vector(parts)

    # covariance ---------------------------------------------------------------------------------------------------
    def world_transformed(self, L) -> "JointImage":
        """The joint image of ``P Lambda`` (world basis change, §5): same span, ``I -> Det(Lambda) I``."""
        L = as_matrix(L)
        return JointImage([M @ L for M in self.cameras])

    def image_transformed(self, Ts) -> "JointImage":
        """The joint image of ``T_i P_i`` (image homographies)."""
        Ts = [as_matrix(T) for T in Ts]
        return JointImage([T @ M for T, M in zip(Ts, self.cameras)])

    def rescaled(self, scales) -> "JointImage":
        """The joint image of ``s_i P_i``: I moves bodily (§4); components scale by the product of the s over the
        images of their indices."""
        return JointImage([M * s for M, s in zip(self.cameras, scales)])

    def block_diagonal(self, Ts) -> Matrix:
        """``diag(T_1, .., T_m)``, the action of image homographies on H^alpha."""
        Ts = [as_matrix(T) for T in Ts]
        rows = []
        for i, T in enumerate(Ts):
            for r in range(T.nrows):
                row = [_Z] * self.n
                for c in range(T.ncols):
                    row[self.offsets[i] + c] = T[r, c]
                rows.append(row)
        return Matrix(rows)

    def transformed_grassmannian(self, Ts) -> AntisymmetricTensor:
        """``I`` pushed forward by ``diag(T_i)`` as a contravariant tensor (Cauchy-Binet)."""
        return apply_linear(self.I, self.block_diagonal(Ts))


# ---------------------------------------------------------------------------------------------------------------
# the linear bijection between I and the matching tensors (§7.9)
# ---------------------------------------------------------------------------------------------------------------

def tensors_from_grassmannian(J: JointImage) -> dict:
    """Epipoles ``("e", i, j)`` (centre i seen in j, stated sign), ``("F", i, j)`` (i < j), ``("T", i, j, k)`` (i the
    covariant image, j < k) and ``("Q", i, j, k, l)`` (i < j < k < l), read off I by the paper's contractions."""
    m = J.m
    out = {}
    for i in range(m):
        for j in range(m):
            if i != j:
                out["e", i, j] = J.epipole(i, j)
    for i, j in combinations(range(m), 2):
        out["F", i, j] = J.fundamental(i, j)
    for i in range(m):
        others = [x for x in range(m) if x != i]
        for j, k in combinations(others, 2):
            out["T", i, j, k] = J.trifocal(i, j, k)
    for q in combinations(range(m), 4):
        out[("Q",) + q] = J.quadrifocal(*q)
    return out


def _G(tensors, i, j, k):
    """G^{(i; j, k)} from the dict (which stores j < k), by the antisymmetry of §9."""
    if j < k:
        return lambda A, B, C: tensors["T", i, j, k][A, B, C]
    T = tensors["T", i, k, j]
    return lambda A, B, C: -T[A, C, B]


def grassmannian_from_tensors(tensors: dict, m: int) -> AntisymmetricTensor:
    """The joint image Grassmannian of m 2D images, rebuilt *linearly* from a complete, coherently scaled set of
    matching tensors (Triggs convention, stated epipoles), by the inverse formulas of §7.1-7.3, §7.9."""
    n = 3 * m
    comps = {}
    for ix in combinations(range(n), 4):
        imgs = [a // 3 for a in ix]
        coords = [a % 3 for a in ix]
        groups = {}
        for pos, i in enumerate(imgs):
            groups.setdefault(i, []).append(pos)
        pattern = sorted(len(g) for g in groups.values())
        if pattern == [1, 3]:
            i = next(x for x, g in groups.items() if len(g) == 3)
            j = next(x for x, g in groups.items() if len(g) == 1)
            A = coords[groups[j][0]]
            # I^{(j,A),(i,0),(i,1),(i,2)} = e_i^{A_j}; reorder to the sorted index
            order = [groups[j][0]] + groups[i]
            s = levi_civita(*order)
            v = s * tensors["e", i, j][A]
        elif pattern == [2, 2]:
            i, j = sorted(groups)
            (p, q), (r, t) = [coords[x] for x in groups[i]], [coords[x] for x in groups[j]]
            A, B = 3 - p - q, 3 - r - t
            v = tensors["F", i, j][A, B] * levi_civita(A, p, q) * levi_civita(B, r, t)
        elif pattern == [1, 1, 2]:
            i = next(x for x, g in groups.items() if len(g) == 2)
            j, k = sorted(x for x, g in groups.items() if len(g) == 1)
            p, q = [coords[x] for x in groups[i]]
            C = 3 - p - q
            order = groups[i] + groups[j] + groups[k]
            s = levi_civita(*order)
            v = s * _G(tensors, i, j, k)(C, coords[groups[j][0]], coords[groups[k][0]]) * levi_civita(C, p, q)
        elif pattern == [1, 1, 1, 1]:
            v = tensors[("Q",) + tuple(imgs)][tuple(coords)]
        else:  # pragma: no cover - a 4-subset of 2D-image rows has one of the four patterns
            raise AssertionError(pattern)
        if v != 0:
            comps[ix] = fmpq(v) if not isinstance(v, fmpq) else v
    return AntisymmetricTensor._raw(n, 4, comps)


def component_pattern(ix, blocks=None) -> tuple:
    """The image-count pattern of a joint index tuple (sorted descending): (3,1) epipole, (2,2) F, (2,1,1) G,
    (1,1,1,1) H for 2D images."""
    if blocks is None:
        imgs = [a // 3 for a in ix]
    else:
        offs = [sum(blocks[:i]) for i in range(len(blocks))]
        imgs = [max(i for i in range(len(blocks)) if a >= offs[i]) for a in ix]
    counts = {}
    for i in imgs:
        counts[i] = counts.get(i, 0) + 1
    return tuple(sorted(counts.values(), reverse=True))


# ---------------------------------------------------------------------------------------------------------------
# dimensions and degrees of freedom (§5)
# ---------------------------------------------------------------------------------------------------------------

def degrees_of_freedom(blocks, d: int) -> dict:
    """§5: ``sum_i ((D_i+1)(d+1) - 1) - ((d+1)^2 - 1)`` and the closed form ``(D + m - d - 1)(d + 1) - m + 1``
    (``blocks`` = the row counts D_i + 1)."""
    blocks = list(blocks)
    m = len(blocks)
    D = sum(blocks) - m
    by_cameras = sum(b * (d + 1) - 1 for b in blocks) - ((d + 1) ** 2 - 1)
    closed = (D + m - d - 1) * (d + 1) - m + 1
    return {"by_cameras": by_cameras, "closed_form": closed, "grassmannian": grassmannian_dimension(blocks, d),
            "components": comb(D + m, d + 1)}


def grassmannian_dimension(blocks, d: int) -> int:
    """``(D + m - d - 1)(d + 1)``: the dimension of the space of locations of the joint image (§5)."""
    n = sum(blocks)
    return (n - d - 1) * (d + 1)


def jacobian_rank(cameras, prime: int | None = None) -> int:
    """The exact rank of the Jacobian of ``P -> I`` (all C(D+m, d+1) components) with respect to every entry of
    the cameras.  I is linear in each row, so ``dI^{J}/dP_{r,a} = (-1)^{p+a} det(rows J without r, columns without
    a) / (d+1)!`` for r at position p of J.  ``prime``: compute the rank mod p instead (a lower bound for the rank
    over Q, conclusive when it reaches the expected value)."""
    J = JointImage(cameras)
    rows, den = _int_rows(J.cameras)
    n, k = J.n, J.d + 1
    keys = list(combinations(range(n), k))
    cols = [(r, a) for r in range(n) for a in range(k)]
    mat = []
    for ix in keys:
        row = [0] * len(cols)
        for p, r in enumerate(ix):
            others = [rows[x] for x in ix if x != r]
            for a in range(k):
                sub = [[x[c] for c in range(k) if c != a] for x in others]
                dv = fmpq_mat(k - 1, k - 1, [y for s in sub for y in s]).det() if k > 1 else fmpq(1)
                if dv != 0:
                    row[r * k + a] = int(dv.p) * (-1) ** (p + a)
        mat.append(row)
    # rows scaled to integers per camera: the rank is unchanged (invertible column scaling)
    if prime is not None:
        return nmod_mat(len(mat), len(cols), [x % prime for r in mat for x in r], prime).rank()
    return Matrix(mat).rank()


def linear_span_rank(vectors, prime: int | None = None) -> int:
    """Rank of a list of component vectors (exact, or mod ``prime``)."""
    if prime is None:
        return Matrix(vectors).rank()
    rows = []
    for v in vectors:
        den = 1
        for x in v:
            den = lcm(den, int(fmpq(x).q))
        rows.append([int((fmpq(x) * den).p) % prime for x in v])
    return nmod_mat(len(rows), len(rows[0]), [x for r in rows for x in r], prime).rank()
