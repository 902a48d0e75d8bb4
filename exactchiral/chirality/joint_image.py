"""The joint image, its closure and the chiral joint image of a camera arrangement (seed 000 §4, §7).

Notation (seed 000): an arrangement A = {A_1, ..., A_m} of finite cameras A_i = [G_i | t_i] with distinct
centres c_i = [-G_i^{-1} t_i; 1] (the *normalised* centre, ``Camera.center``), principal rays
n_i = det(G_i) (A_i)_{3,.}^T, epipoles e_ij = A_i c_j.  A point p = (p_1, ..., p_m) of (P^2)^m is a list of m
nonzero rational 3-vectors.  Indices are 0-based in code (camera ``i`` is A_{i+1} of the paper).

* :func:`phi` — the joint image map phi_A(q) = (A_1 q, ..., A_m q), eq. (4) (undefined at the centres).
* :func:`decide_joint_image` — p in J_A = phi_A(P^3 \\ centres) with an exact preimage, or a proof that none
  exists.  With M(p) = [A | -diag(p)] (3m x (4+m), :func:`reconstruction_matrix`), the pairs (q, lambda) with
  A_i q = lambda_i p_i for all i are exactly ker M(p).  p is in J_A iff some kernel vector has every lambda_i != 0
  (then q is not a centre, as A_i q = lambda_i p_i != 0).  The set of kernel vectors with lambda_i = 0 is a
  subspace, so this fails iff one coordinate lambda_i vanishes on the whole kernel, i.e. iff e_{4+i} is in the row
  space of M(p).  Certificate of non-membership: y with y^T M(p) = e_{4+i}^T (then lambda_i = y^T M (q, lambda) = 0
  for every kernel vector).  The preimage is found by trying the combinations sum_r s^r k_r (s = 0, 1, 2, ...)
  of a kernel basis: each lambda_i is a nonzero polynomial of degree < dim ker in s, so at most
  m (dim ker - 1) values of s fail.
* :func:`decide_joint_image_closure` — p in J_A ∪ E_A, which is the closure (Theorems 3 and 4, Definition 3):
  ker M(p) != 0 iff p is in J_A or in some E_j (a kernel vector with q = c_j, lambda_j = 0 exists iff p_i ~ e_ij
  for all i != j).  Certificate of non-membership: a left inverse Y of M(p) (Y M(p) = I), so ker M(p) = 0.
* :class:`MultiviewConstraints` — the joint image variety by the multiview constraints (epipolar for every pair,
  the trifocal point relation (5.29) of seed 002 for every ordered triple), with the tensors of
  :mod:`exactchiral.tensors` in the Hartley–Mundy convention.  Compared with the rank decision in the claims.
* :func:`definition_4_terms` / :func:`in_C` — the set C_A of Definition 4 by its biquadratic inequalities, over
  ordered pairs i != j for the first family, unordered pairs for the (symmetric) second family.
* :func:`e_sets` — the index sets of E_A^+ (c_j in D_A), E_A^{++} (c_j of positive depth in every other camera),
  E_A^0 (c_j in D_A and of depth 0 in some other camera) and E_A^{>=} (c_j of nonnegative depth in every camera).
* :func:`decide_chiral_joint_image` — p in X_A = phi_A(D_A) (Definition 2), through the preimage and
  :func:`exactchiral.chirality.domain.decide_definition_1`.
* :func:`decide_chiral_closure` — p in the Euclidean closure of X_A, decided on its own (never through C_A), by
  the theorem below; every answer carries a witness or a certificate; :func:`check_chiral_closure_witness`
  re-checks a witness.

**Theorem (the closure of X_A, including E^0; our statement and proof — the paper leaves E^0 open).**  Let
D_A != {} (otherwise X_A is empty and so is its closure).  Then D_A = P(Q) with the closed cone
Q = {v in R^4 : v_4 >= 0, n_i^T v >= 0} (Theorem 1 / corrected Remark 4).  A point p of (P^2)^m lies in the
closure of X_A iff

  (a) p = phi_A(q) for a non-centre q in D_A (p in X_A), or
  (b) for some j: p in E_j, c_j in D_A, and there are d in R^4 and mu != 0 with A_j d = mu p_j and
      n_l^T d >= 0 for every l with n_l^T c_j = 0 (the tangent cone of Q at c_j; l = inf is never active since
      (c_j)_4 = 1).

Equivalently in (b), with a_j = G_j^{-1} p_j and I_j = {i : n_i^T c_j = 0} (it contains j): the numbers
sigma_i = sign(n_i^T (a_j, 0)) = sign(det(G_i) (G_i)_{3,.} a_j), i in I_j (sigma_j = sign(det(G_j) p_j3)), are not
of both signs +1 and -1 (:func:`e_zero_sign_rule`).  For j in E^{++} (I_j = {j}) (b) holds for every p in E_j
(Lemma 3); for j in E^0 it is a real condition.

*Proof.*  (a) and (b) are sufficient.  (a): p in X_A.  (b): Q is polyhedral, so c_j + eps d is in Q for
0 < eps <= eps_0 (the active forms are eps n_l^T d >= 0, the inactive ones are positive at c_j), hence its class is
in D_A; for all but finitely many eps it is not a centre, and phi_A(c_j + eps d) = (e_1j + eps A_1 d, ...,
eps mu p_j, ...) -> (e_1j, ..., p_j, ..., e_mj) = p as eps -> 0+.  Necessity: let q_k be non-centres in D_A with
phi_A(q_k) -> p.  P^3 is compact, so a subsequence converges to some q* in D_A (closed).  If q* is not a centre,
phi_A is continuous at q* and phi_A(q*) = p: case (a).  If q* = c_j, then for i != j, A_i q_k -> A_i c_j = e_ij != 0
(distinct centres), so p_i ~ e_ij: p in E_j, and c_j in D_A.  Take representatives v_k in Q; as v_k -> c_j in P^3
and (v_k)_4 >= 0 while (c_j)_4 = 1, we may scale v_k = c_j + (x_k, 0) with x_k -> 0, x_k != 0.  Then
A_j v_k = G_j x_k -> p_j projectively, so (a subsequence of) x_k / |x_k| converges to +-a_j / |a_j|.  Since
v_k - c_j lies in the tangent cone T = {d : n_l^T d >= 0, l active at c_j}, closed, the limit direction
d = +-(a_j, 0) is in T, and A_j d = +-p_j: case (b) with mu = +-1.  The sign-rule form: (b) holds with some d iff it
holds with d = s (a_j, 0), s = +-1 (add a multiple of c_j to d, which changes no active form and makes d_4 = 0;
then A_j d = G_j d_{1:3} = mu p_j forces d_{1:3} = mu a_j), i.e. iff s sigma_i >= 0 for all i in I_j.  QED.

Decision procedure (:func:`decide_chiral_closure`): decide D_A != {} (Theorem 2 LP; Gordan certificate if
empty); decide (a) by :func:`decide_chiral_joint_image`; for every j with p in E_j decide c_j in D_A by
Definition 1 and (b) by two exact LPs (mu > 0 and mu < 0) with :func:`exactchiral.cones.feasible`, whose Motzkin
certificates prove infeasibility; the sign rule is computed too and must agree (an internal consistency check).
(a) and (b) can hold together only at e (collinear centres): for noncollinear centres J_A ∩ E_A = {} and the
sets E_j are pairwise disjoint.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations, permutations

from flint import fmpq

from ..cones import feasible
from ..errors import ArrangementError, CertificateFormatError, PointError, ShapeError
from ..geometry import N_INF, Arrangement
from ..numbers import Matrix, Vector, as_vector, projectively_equal, sign
from ..parse import certificate_index, certificate_number, certificate_vector
from .domain import check_membership_witness, decide_definition_1, forms, nonempty

__all__ = [
    "image_point", "image_tuple", "phi", "reconstruction_matrix", "JointImageAnswer", "decide_joint_image",
    "check_joint_image_answer", "ClosureAnswer", "decide_joint_image_closure", "in_E", "E_indices", "E_point",
    "point_of_epipoles", "MultiviewConstraints", "baseline_direction", "a_vectors", "definition_4_terms", "in_C",
    "ESets", "e_sets", "ChiralAnswer", "decide_chiral_joint_image", "ClosureXAnswer", "decide_chiral_closure",
    "check_chiral_closure_witness", "tangent_cone_lp", "e_zero_sign_rule", "baseline_points_at_infinity",
    "lemma_1_exceptional_points",
]


# ---------------------------------------------------------------------------------------------------------------
# image tuples and the joint image map
# ---------------------------------------------------------------------------------------------------------------

def image_point(u, what: str = "image point") -> Vector:
    """``u`` as a nonzero rational 3-vector (a point of P^2)."""
    v = as_vector(u)
    if len(v) != 3:
        raise ShapeError(f"an {what} of P^2 has 3 homogeneous coordinates, got {len(v)}")
    if v.is_zero():
        raise PointError(f"the zero vector is not an {what} of P^2")
    return v


def image_tuple(arr: Arrangement, p) -> list:
    """``p`` as a list of m nonzero 3-vectors, one per camera of ``arr``."""
    pts = list(p)
    if len(pts) != arr.m:
        raise ShapeError(f"a point of (P^2)^m has one image point per camera: m = {arr.m}, got {len(pts)}")
    return [image_point(u, f"image point p_{i + 1}") for i, u in enumerate(pts)]


def phi(arr: Arrangement, q) -> list:
    """phi_A(q) = (A_1 q, ..., A_m q) (seed 000 eq. (4)); a PointError at a camera centre."""
    return arr.project(q)


def reconstruction_matrix(arr: Arrangement, p) -> Matrix:
    """M(p) = [A | -diag(p_1, ..., p_m)] (3m x (4+m)): M (q, lambda) = 0 iff A_i q = lambda_i p_i for all i."""
    p = image_tuple(arr, p)
    m = arr.m
    rows = []
    for i, A in enumerate(arr):
        for r in range(3):
            row = list(A.matrix.row(r)) + [fmpq(0)] * m
            row[4 + i] = -p[i][r]
            rows.append(row)
    return Matrix(rows)


def _kernel(M: Matrix) -> list:
    return M.nullspace()


@dataclass
class JointImageAnswer:
    """p in J_A?  ``preimage``: a non-centre q with A_i q = lambda_i p_i, all lambda_i != 0 (``lambdas``);
    ``fibre``: a basis of the q-parts of ker M(p) (the preimage space, centres included: dimension 1, or 2 at e
    for collinear centres); ``certificate`` (outside): ``{"camera": i, "y": y}`` with y^T M(p) = e_{4+i}^T."""

    p: list
    inside: bool
    preimage: Vector | None = None
    lambdas: Vector | None = None
    fibre: list = field(default_factory=list)
    certificate: dict | None = None


def decide_joint_image(arr: Arrangement, p) -> JointImageAnswer:
    """Decide p in J_A exactly (module docstring): a preimage, or a row-space certificate."""
    p = image_tuple(arr, p)
    m = arr.m
    M = reconstruction_matrix(arr, p)
    K = _kernel(M)
    fibre = _q_basis(K)
    for i in range(m):
        if all(k[4 + i] == 0 for k in K):
            e = Vector([1 if c == 4 + i else 0 for c in range(4 + m)])
            y = M.T.solve(e)
            return JointImageAnswer(p, False, fibre=fibre, certificate={"camera": i, "y": y})
    bound = m * max(len(K) - 1, 0) + 1
    for s in range(bound + 1):
        v = Vector([0] * (4 + m))
        for r, k in enumerate(K):
            v = v + k * fmpq(s) ** r
        lam = v[4:]
        if all(x != 0 for x in lam):
            return JointImageAnswer(p, True, preimage=v[0:4], lambdas=lam, fibre=fibre)
    raise AssertionError("unreachable: a polynomial of degree < dim ker has fewer roots than tried")


def _q_basis(K: list) -> list:
    """A basis of the span of the q-parts of the kernel vectors."""
    qs = [k[0:4] for k in K if not k[0:4].is_zero()]
    if not qs:
        return []
    R, piv = Matrix.from_rows(qs).rref()
    return [R.row(i) for i in range(len(piv))]


def _cvec(v, what: str, length: int):
    """A certificate vector as a :class:`Vector`, or None when its length names another instance; wrong types
    raise :class:`~exactchiral.errors.CertificateFormatError`."""
    out = certificate_vector(v, what)
    return Vector._raw(tuple(out)) if len(out) == length else None


def _cmap(x, what: str) -> dict:
    if not isinstance(x, dict):
        raise CertificateFormatError(f"{what} must be a mapping, got {type(x).__name__}")
    return x


def _cbool(x, what: str) -> bool:
    if not isinstance(x, bool):
        raise CertificateFormatError(f"{what} must be True or False, got {x!r}")
    return x


def _maps_to(arr: Arrangement, p: list, q, lam) -> bool:
    """A_i q = lambda_i p_i with every lambda_i != 0 (so q is no centre and phi_A(q) = p)."""
    return q is not None and lam is not None and all(
        lam[i] != 0 and A.matrix @ q == p[i] * lam[i] for i, A in enumerate(arr))


def check_joint_image_answer(arr: Arrangement, p, ans: JointImageAnswer) -> bool:
    """Independent re-check: a preimage satisfies A_i q = lambda_i p_i with every lambda_i != 0; a certificate
    satisfies y^T M(p) = e_{4+i}^T (rebuilt from the cameras and p).  Wrong types raise
    :class:`~exactchiral.errors.CertificateFormatError`."""
    p = image_tuple(arr, p)
    m = arr.m
    if _cbool(ans.inside, "inside"):
        return _maps_to(arr, p, _cvec(ans.preimage, "preimage q", 4), _cvec(ans.lambdas, "lambdas", m))
    cert = _cmap(ans.certificate, "a joint-image certificate {camera, y}")
    if not {"camera", "y"} <= set(cert):
        raise CertificateFormatError("a joint-image certificate has the keys 'camera' and 'y'")
    i, y = certificate_index(cert["camera"], "camera"), _cvec(cert["y"], "y", 3 * m)
    if y is None or not 0 <= i < m:
        return False
    for col in range(4 + m):
        acc = fmpq(0)
        for k, A in enumerate(arr):
            for r in range(3):
                if col < 4:
                    entry = A.matrix[r, col]
                else:
                    entry = -p[k][r] if col - 4 == k else fmpq(0)
                acc += y[3 * k + r] * entry
        if acc != (1 if col == 4 + i else 0):
            return False
    return True


# ---------------------------------------------------------------------------------------------------------------
# E_j, E_A and the closure of J_A (Definition 3, Theorems 3-4)
# ---------------------------------------------------------------------------------------------------------------

def in_E(arr: Arrangement, p, j: int) -> bool:
    """p in E_j = e_1j x ... x P^2_j x ... x e_mj (Definition 3): p_i ~ e_ij = A_i c_j for every i != j."""
    p = image_tuple(arr, p)
    return all(projectively_equal(p[i], arr.epipole(i, j)) for i in range(arr.m) if i != j)


def E_indices(arr: Arrangement, p) -> list:
    """The (0-based) j with p in E_j."""
    return [j for j in range(arr.m) if in_E(arr, p, j)]


def E_point(arr: Arrangement, j: int, p_j) -> list:
    """(e_1j, ..., p_j, ..., e_mj), the point of E_j with j-th coordinate p_j."""
    return [image_point(p_j) if i == j else arr.epipole(i, j) for i in range(arr.m)]


def point_of_epipoles(arr: Arrangement):
    """e = (e_1, ..., e_m), the image of the common baseline under phi_A (Lemma 1, Theorem 5), for collinear
    centres (m >= 2); None otherwise.  e_i = e_ij for any j != i (all equal projectively)."""
    if arr.m < 2 or not arr.centers_collinear():
        return None
    return [arr.epipole(i, 1 if i == 0 else 0) for i in range(arr.m)]


@dataclass
class ClosureAnswer:
    """p in the closure of J_A (= J_A ∪ E_A, Theorems 3-4)?  ``in_J``, ``E`` (the j with p in E_j) and
    ``certificate`` (outside): a left inverse Y of M(p), Y M(p) = I_{4+m}."""

    inside: bool
    in_J: bool
    E: list
    joint: JointImageAnswer | None = None
    certificate: Matrix | None = None


def decide_joint_image_closure(arr: Arrangement, p) -> ClosureAnswer:
    p = image_tuple(arr, p)
    M = reconstruction_matrix(arr, p)
    if M.rank() == M.ncols:
        Y = (M.T @ M).inverse() @ M.T
        return ClosureAnswer(False, False, [], certificate=Y)
    ja = decide_joint_image(arr, p)
    return ClosureAnswer(True, ja.inside, E_indices(arr, p), joint=ja)


def check_closure_certificate(arr: Arrangement, p, Y: Matrix) -> bool:
    """Y M(p) = I: ker M(p) = 0, so p is neither in J_A nor in any E_j.  Y is (4 + m) x 3m; another shape is a
    certificate of another instance (rejected), entries of the wrong type raise
    :class:`~exactchiral.errors.CertificateFormatError`."""
    M = reconstruction_matrix(arr, p)
    n = M.ncols
    rows = [certificate_vector(r, f"Y row {k}") for k, r in enumerate(
        Y.rows() if isinstance(Y, Matrix) else _rows_of_certificate(Y, "Y"))]
    if any(len(r) != len(rows[0]) for r in rows):
        raise CertificateFormatError("Y is ragged: its rows have different lengths")
    if len(rows) != n or any(len(r) != M.nrows for r in rows):
        return False
    P = Matrix(rows) @ M
    return all(P[r, c] == (1 if r == c else 0) for r in range(n) for c in range(n))


def _rows_of_certificate(Y, what: str) -> list:
    if isinstance(Y, (str, bytes, dict, set, frozenset)) or not hasattr(Y, "__iter__"):
        raise CertificateFormatError(f"{what} must be a matrix (a list of rows), got {type(Y).__name__}")
    return list(Y.tolist() if hasattr(Y, "tolist") else Y)


class MultiviewConstraints:
    """The multiview constraints of an arrangement (epipolar for every pair i < j, the trifocal point relation
    (5.29) for every ordered triple of distinct cameras), seed 002 / Hartley–Mundy convention of
    :mod:`exactchiral.tensors`: ``u_j^T F(A_i, A_j) u_i = 0`` and ``[u_j]_x M_T(u_i) [u_k]_x^T = 0``."""

    def __init__(self, arr: Arrangement, trifocal: bool = True):
        from ..tensors import fundamental_matrix, trifocal_tensor

        self.arr = arr
        self.F = {(i, j): fundamental_matrix(arr[i], arr[j]) for i, j in combinations(range(arr.m), 2)}
        self.T = {}
        if trifocal:
            self.T = {(i, j, k): trifocal_tensor(arr[i], arr[j], arr[k]) for i, j, k in permutations(range(arr.m), 3)
                      if j < k}

    def residuals(self, p) -> dict:
        """Nonzero residuals by name ("F12", "T1;23", ...); empty iff p satisfies every constraint."""
        from ..tensors.constraints import epipolar, trilinear_529

        p = image_tuple(self.arr, p)
        out = {}
        for (i, j), F in self.F.items():
            r = epipolar(F, p[i], p[j])
            if r != 0:
                out[f"F{i + 1}{j + 1}"] = r
        for (i, j, k), T in self.T.items():
            R = trilinear_529(T, p[i], p[j], p[k])
            if not R.is_zero():
                out[f"T{i + 1};{j + 1}{k + 1}"] = R
        return out

    def epipolar_only(self, p) -> bool:
        return not any(k.startswith("F") for k in self.residuals(p))

    def contains(self, p) -> bool:
        return not self.residuals(p)


# ---------------------------------------------------------------------------------------------------------------
# Definition 4: C_A
# ---------------------------------------------------------------------------------------------------------------

def baseline_direction(arr: Arrangement, i: int, j: int) -> Vector:
    """b_ij = G_i^{-1} t_i - G_j^{-1} t_j (Definition 4) = c~_j - c~_i, a direction of the baseline."""
    Ai, Aj = arr[i], arr[j]
    return Ai.G.solve(Ai.t) - Aj.G.solve(Aj.t)


def a_vectors(arr: Arrangement, p) -> list:
    """a_i = G_i^{-1} p_i (Definition 4)."""
    p = image_tuple(arr, p)
    return [A.G.solve(u) for A, u in zip(arr, p)]


def definition_4_terms(arr: Arrangement, p, first_cross: str = "a_j") -> list:
    """The values of the polynomials of Definition 4 at p, as dicts {"family", "i", "j", "value"} (0-based):

    * family "first", ordered pairs i != j: det(G_i) p_i3 (a_i x a_j)^T (b_ij x a_j);
    * family "second", pairs i < j: det(G_i) det(G_j) p_i3 p_j3 (b_ij x a_i)^T (b_ij x a_j) (symmetric in i, j).

    ``first_cross="a_i"`` evaluates instead the first family as printed in the proof of Lemma 1, eq. (35):
    det(G_i) p_i3 (a_i x a_j)^T (b_ij x a_i) (an erratum; see the claims).
    """
    p = image_tuple(arr, p)
    a = a_vectors(arr, p)
    out = []
    m = arr.m
    for i in range(m):
        for j in range(m):
            if i == j:
                continue
            b = baseline_direction(arr, i, j)
            last = a[j] if first_cross == "a_j" else a[i]
            v = arr[i].det_G * p[i][2] * a[i].cross(a[j]).dot(b.cross(last))
            out.append({"family": "first", "i": i, "j": j, "value": v})
    for i, j in combinations(range(m), 2):
        b = baseline_direction(arr, i, j)
        v = arr[i].det_G * arr[j].det_G * p[i][2] * p[j][2] * b.cross(a[i]).dot(b.cross(a[j]))
        out.append({"family": "second", "i": i, "j": j, "value": v})
    return out


def in_C(arr: Arrangement, p, first_cross: str = "a_j") -> tuple:
    """(p in C_A, the violated terms).  See :func:`definition_4_terms`."""
    bad = [t for t in definition_4_terms(arr, p, first_cross) if t["value"] < 0]
    return (not bad), bad


# ---------------------------------------------------------------------------------------------------------------
# E_A^+, E_A^{++}, E_A^0
# ---------------------------------------------------------------------------------------------------------------

@dataclass
class ESets:
    """The parts of E_A of seed 000 §4 for an arrangement (0-based camera indices).

    ``depth[i][j]`` = sign(n_i^T c_j) = sign of depth(c_j; A_i) (c_j normalised, (c_j)_4 = 1).
    ``in_domain[j]``: c_j in D_A (Definition 1, decided).  ``plus`` (E^+): c_j in D_A; ``plusplus`` (E^{++}):
    depth(c_j; A_i) > 0 for all i != j; ``zero`` (E^0): c_j in D_A and depth 0 in some A_i, i != j; ``nonneg``
    (E^{>=}): depth(c_j; A_i) >= 0 for all i.  ``domain_nonempty``: D_A != {}."""

    depth: list
    in_domain: list
    plus: list
    plusplus: list
    zero: list
    nonneg: list
    domain_nonempty: bool


def e_sets(arr: Arrangement) -> ESets:
    m = arr.m
    cs, ns = arr.centers, arr.rays
    depth = [[sign(ns[i].dot(cs[j])) for j in range(m)] for i in range(m)]
    ind = [decide_definition_1(cs[j], arr).inside for j in range(m)]
    plus = [j for j in range(m) if ind[j]]
    pp = [j for j in range(m) if all(depth[i][j] > 0 for i in range(m) if i != j)]
    zero = [j for j in plus if any(depth[i][j] == 0 for i in range(m) if i != j)]
    nonneg = [j for j in range(m) if all(depth[i][j] >= 0 for i in range(m))]
    return ESets(depth, ind, plus, pp, zero, nonneg, nonempty(arr).nonempty)


# ---------------------------------------------------------------------------------------------------------------
# X_A (Definition 2)
# ---------------------------------------------------------------------------------------------------------------

@dataclass
class ChiralAnswer:
    """p in X_A = phi_A(D_A)?  ``preimage`` (inside): a non-centre q in D_A with phi_A(q) = p, and
    ``domain_witness`` (Definition 1 witness for q).  ``certificate`` (outside): ``{"not_in_J": ...}``, or
    ``{"preimage": q, "definition_1": ...}`` (the unique preimage is not in D_A), or ``{"line": ...}`` (the
    preimage line of e meets D_A in centres only), or ``{"domain_empty": y}``."""

    inside: bool
    preimage: Vector | None = None
    domain_witness: dict | None = None
    certificate: dict | None = None
    joint: JointImageAnswer | None = None
    lambdas: Vector | None = None


def _is_centre(arr: Arrangement, q: Vector) -> bool:
    return any(projectively_equal(q, c) for c in arr.centers)


def decide_chiral_joint_image(arr: Arrangement, p) -> ChiralAnswer:
    """Decide p in X_A exactly, through its preimage(s) and Definition 1 (never through C_A)."""
    p = image_tuple(arr, p)
    ja = decide_joint_image(arr, p)
    if not ja.inside:
        return ChiralAnswer(False, certificate={"not_in_J": ja.certificate}, joint=ja)
    if len(ja.fibre) == 1:
        q = ja.preimage
        dm = decide_definition_1(q, arr)
        if dm.inside:
            return ChiralAnswer(True, preimage=q, domain_witness=dm.witness, joint=ja, lambdas=ja.lambdas)
        return ChiralAnswer(False, certificate={"preimage": q, "unique": True, "definition_1": dm.certificate},
                            joint=ja)
    # a preimage line (e for collinear centres, or m = 1): does it meet D_A off the centres?
    emp = nonempty(arr)
    if not emp.nonempty:
        return ChiralAnswer(False, certificate={"domain_empty": emp.certificate}, joint=ja)
    q, cert = _line_point_in_domain(arr, ja.fibre[0], ja.fibre[1])
    if q is None:
        return ChiralAnswer(False, certificate={"line": cert}, joint=ja)
    dm = decide_definition_1(q, arr)
    if not dm.inside:
        raise AssertionError("internal inconsistency: a point of P(Q) is not in D_A although D_A != {}")
    return ChiralAnswer(True, preimage=q, domain_witness=dm.witness, joint=ja, lambdas=_lambdas(arr, p, q))


def _lambdas(arr: Arrangement, p: list, q: Vector) -> Vector:
    """lambda_i with A_i q = lambda_i p_i (q a preimage of p)."""
    out = []
    for A, u in zip(arr, p):
        v = A.matrix @ q
        k = next(r for r in range(3) if u[r] != 0)
        out.append(v[k] / u[k])
    return Vector(out)


def _line_point_in_domain(arr: Arrangement, u: Vector, w: Vector):
    """A non-centre point of span(u, w) in P(Q) (D_A != {} assumed), or (None, certificate).

    K = {(x, y) : l(x u + y w) >= 0 for every form l} is a cone in R^2; P(K ∪ -K) = P(K).  If the strict system on
    the forms not vanishing on the plane is feasible, K has interior and infinitely many classes; else K lies in
    a line and P(K) is at most one point, found among the null directions of the forms."""
    fl = [(lab, (l.dot(u), l.dot(w))) for lab, l in forms(arr)]
    live = [(lab, f) for lab, f in fl if f != (0, 0)]
    if not live:
        for k in range(arr.m + 1):
            q = u + w * k
            if not _is_centre(arr, q):
                return q, None
        raise AssertionError("unreachable: m + 1 distinct classes cannot all be centres")
    res = feasible(strict=[list(f) for _, f in live], n=2)
    if res.feasible:
        x0 = res.witness
        # move x0 inside the open cone, across classes (perpendicular direction e), to avoid the centres
        e = (-x0[1], x0[0])
        slack = [f[0] * x0[0] + f[1] * x0[1] for _, f in live]
        scale = min(s / (2 * (abs(f[0] * e[0] + f[1] * e[1]) + 1)) for s, (_, f) in zip(slack, live))
        for k in range(arr.m + 1):
            t = scale * fmpq(k, arr.m + 1)
            x = (x0[0] + t * e[0], x0[1] + t * e[1])
            q = u * x[0] + w * x[1]
            if all(f[0] * x[0] + f[1] * x[1] > 0 for _, f in live) and not _is_centre(arr, q):
                return q, None
        raise AssertionError("unreachable: m + 1 distinct classes cannot all be centres")
    rays = []
    for _, f in live:
        for r in ((f[1], -f[0]), (-f[1], f[0])):
            if all(g[0] * r[0] + g[1] * r[1] >= 0 for _, g in live):
                rays.append(r)
    for r in rays:
        q = u * r[0] + w * r[1]
        if not _is_centre(arr, q):
            return q, None
    return None, {"gordan": {lab: y for (lab, _), y in zip(live, res.certificate.y_strict)},
                  "candidate_rays_in_K": [u * r[0] + w * r[1] for r in rays],
                  "note": "K has empty interior (Gordan), and its nonzero rays are centres (or none exist)"}


# ---------------------------------------------------------------------------------------------------------------
# the closure of X_A
# ---------------------------------------------------------------------------------------------------------------

def e_zero_sign_rule(arr: Arrangement, j: int, p_j) -> tuple:
    """The sign rule of the module theorem for p in E_j with c_j in D_A: (holds, {i: sigma_i}) with
    sigma_i = sign(n_i^T (a_j, 0)), a_j = G_j^{-1} p_j, over I_j = {i : n_i^T c_j = 0}; holds iff not both +1
    and -1 occur."""
    p_j = image_point(p_j)
    a = arr[j].G.solve(p_j)
    d = Vector(list(a) + [0])
    c = arr.centers[j]
    sig = {i: sign(n.dot(d)) for i, n in enumerate(arr.rays) if n.dot(c) == 0}
    vals = set(sig.values())
    return not ({1, -1} <= vals), sig


def tangent_cone_lp(arr: Arrangement, j: int, p_j) -> dict:
    """The LPs of (b): d in R^4, mu with A_j d = mu p_j, n_l^T d >= 0 for the forms l active at c_j, and mu > 0
    (resp. mu < 0).  Returns {"feasible", "d", "mu", "active", "certificates": {"+": Motzkin, "-": Motzkin}}."""
    p_j = image_point(p_j)
    c = arr.centers[j]
    active = [(lab, l) for lab, l in forms(arr) if l.dot(c) == 0]
    A = arr[j].matrix
    eq = [list(A.row(r)) + [-p_j[r]] for r in range(3)]
    nonstrict = [list(l) + [0] for _, l in active]
    certs = {}
    for s in (1, -1):
        res = feasible(strict=[[0, 0, 0, 0, s]], nonstrict=nonstrict or None, equal=eq, n=5)
        if res.feasible:
            w = res.witness
            return {"feasible": True, "d": w[0:4], "mu": w[4], "active": [lab for lab, _ in active]}
        certs["+" if s > 0 else "-"] = res.certificate
    return {"feasible": False, "active": [lab for lab, _ in active], "certificates": certs}


@dataclass
class ClosureXAnswer:
    """p in the closure of X_A?  ``route`` "preimage" (witness: q and its Definition 1 witness) or "centre"
    (witness: j, d, mu, eps, interior point x), see :func:`check_chiral_closure_witness`; ``certificate``
    (outside) explains why each route fails."""

    inside: bool
    route: str | None = None
    witness: dict | None = None
    certificate: dict | None = None
    sign_rule: dict = field(default_factory=dict)


def _eps_into_Q(arr: Arrangement, c: Vector, d: Vector) -> fmpq:
    """The largest eps <= 1 halved until every form is >= 0 at c + eps d, given the active ones have l(d) >= 0."""
    eps = fmpq(1)
    for _, l in forms(arr):
        a, b = l.dot(c), l.dot(d)
        if a > 0 and b < 0:
            eps = min(eps, a / (-b) / 2)
    return eps


def decide_chiral_closure(arr: Arrangement, p) -> ClosureXAnswer:
    """Decide p in the closure of X_A by the module theorem (routes (a) and (b)), exactly, with witness or
    certificate.  Independent of C_A."""
    p = image_tuple(arr, p)
    emp = nonempty(arr)
    if not emp.nonempty:
        return ClosureXAnswer(False, certificate={"domain_empty": emp.certificate})
    cert = {}
    xa = decide_chiral_joint_image(arr, p)
    if xa.inside:
        return ClosureXAnswer(True, "preimage", {"q": xa.preimage, "definition_1": xa.domain_witness,
                                                 "lambdas": xa.lambdas})
    cert["a"] = xa.certificate
    rules = {}
    for j in range(arr.m):
        if not in_E(arr, p, j):
            i = next(i for i in range(arr.m) if i != j and not projectively_equal(p[i], arr.epipole(i, j)))
            cert[f"b{j}"] = {"not_in_E": {"camera": i, "p_i x e_ij": p[i].cross(arr.epipole(i, j))}}
            continue
        c = arr.centers[j]
        dm = decide_definition_1(c, arr)
        if not dm.inside:
            cert[f"b{j}"] = {"centre_not_in_D": dm.certificate}
            continue
        rule, sig = e_zero_sign_rule(arr, j, p[j])
        rules[j] = {"holds": rule, "sigma": sig}
        lp = tangent_cone_lp(arr, j, p[j])
        if lp["feasible"] != rule:
            raise AssertionError("internal inconsistency: tangent-cone LP and sign rule disagree")
        if lp["feasible"]:
            d, mu = lp["d"], lp["mu"]
            eps = _eps_into_Q(arr, c, d)
            return ClosureXAnswer(True, "centre", {"j": j, "d": d, "mu": mu, "eps": eps, "interior": emp.witness,
                                                   "active": lp["active"]}, sign_rule=rules)
        cert[f"b{j}"] = {"tangent_cone_infeasible": lp["certificates"], "active": lp["active"], "sigma": sig}
    return ClosureXAnswer(False, certificate=cert, sign_rule=rules)


def check_chiral_closure_witness(arr: Arrangement, p, witness: dict) -> bool:
    """Independent re-check of an "inside" answer of :func:`decide_chiral_closure`.

    * preimage route: A_i q = lambda_i p_i, lambda_i != 0, and q's Definition 1 witness checks.
    * centre route: x has every form > 0 (so D_A != {} and D_A = P(Q)); c_j and c_j + eps d have every form >= 0
      (so by convexity c_j + e d is in Q for 0 <= e <= eps); A_j d = mu p_j with mu != 0; p_i ~ A_i c_j (i != j).
      Then phi_A(c_j + e d) -> p as e -> 0+ through points of D_A (module theorem).
    Wrong types raise :class:`~exactchiral.errors.CertificateFormatError`."""
    p = image_tuple(arr, p)
    witness = _cmap(witness, "a closure witness")
    if "q" in witness:
        if not {"lambdas", "definition_1"} <= set(witness):
            raise CertificateFormatError("a preimage-route witness has q, lambdas and definition_1")
        q, lam = _cvec(witness["q"], "q", 4), _cvec(witness["lambdas"], "lambdas", arr.m)
        return _maps_to(arr, p, q, lam) and check_membership_witness(q, arr, witness["definition_1"])
    if not {"j", "d", "mu", "eps", "interior"} <= set(witness):
        raise CertificateFormatError("a centre-route witness has j, d, mu, eps and interior")
    j = certificate_index(witness["j"], "j")
    d, x = _cvec(witness["d"], "d", 4), _cvec(witness["interior"], "interior", 4)
    mu, eps = certificate_number(witness["mu"], "mu"), certificate_number(witness["eps"], "eps")
    if not 0 <= j < arr.m or d is None or x is None:
        return False
    fs = [l for _, l in forms(arr)]
    c = arr.cameras[j].cramer_center / arr.cameras[j].det_G
    if not (eps > 0 and mu != 0):
        return False
    if not all(l.dot(x) > 0 for l in fs):
        return False
    if not all(l.dot(c) >= 0 and l.dot(c + d * eps) >= 0 for l in fs):
        return False
    if arr[j].matrix @ d != p[j] * mu:
        return False
    return all(projectively_equal(p[i], arr[i].matrix @ c) for i in range(arr.m) if i != j)


# ---------------------------------------------------------------------------------------------------------------
# the exceptional points of Lemma 1 (an erratum: see the claims)
# ---------------------------------------------------------------------------------------------------------------

def baseline_points_at_infinity(arr: Arrangement) -> dict:
    """{(i, j): (b_ij, 0)} for i < j: the point where the baseline l_ij meets L_inf (Lemma 6's proof)."""
    return {(i, j): Vector(list(baseline_direction(arr, i, j)) + [0]) for i, j in combinations(range(arr.m), 2)}


def lemma_1_exceptional_points(arr: Arrangement) -> list:
    """B_A = {phi_A((b_ij, 0)) : (b_ij, 0) not in D_A}: the only points of J_A ∩ C_A outside X_A for noncollinear
    centres (corrected Lemma 1).  A point of J_A ∩ C_A can fail to be in X_A only if its (unique) preimage q lies
    on a baseline l_ij at infinity with (n_i^T q)(n_j^T q) < 0 and n_k^T q = 0 for every c_k off l_ij — then every
    inequality of C_A vanishes or is blind to the sign of (n_i^T q)(n_j^T q)."""
    out = []
    for (i, j), q in baseline_points_at_infinity(arr).items():
        if not decide_definition_1(q, arr).inside:
            out.append(((i, j), phi(arr, q)))
    return out


def in_exceptional(arr: Arrangement, p) -> bool:
    p = image_tuple(arr, p)
    return any(all(projectively_equal(u, v) for u, v in zip(p, pt)) for _, pt in lemma_1_exceptional_points(arr))


def _fibre_basis(arr: Arrangement, p: list) -> list:
    """A basis of the q-parts of ker M(p), rebuilt from the instance (the preimages of p, centres included)."""
    K = reconstruction_matrix(arr, p).nullspace()
    qs = [k[0:4] for k in K if not k[0:4].is_zero()]
    if not qs:
        return []
    R, piv = Matrix.from_rows(qs).rref()
    return [R.row(i) for i in range(len(piv))]


def _check_line_certificate(arr: Arrangement, p: list, line) -> bool:
    """The preimage line of p (rebuilt: ker M(p) has a 2-dimensional q-part) meets P(Q) only in centres: a
    Gordan vector y >= 0, y != 0 over forms with sum y_l l = 0 on the line proves that K = {(x, y) : l(x u + y w)
    >= 0} has empty interior, so every nonzero point of K makes some live form vanish; the checker lists those
    null directions itself and requires each one in K to be a centre.  (D_A is contained in P(Q) always.)"""
    line = _cmap(line, "a line certificate")
    if "gordan" not in line:
        raise CertificateFormatError("a line certificate has a 'gordan' vector {label: y_l}")
    y = {lab: certificate_number(v, f"gordan[{lab!r}]") for lab, v in _cmap(line["gordan"], "gordan").items()}
    basis = _fibre_basis(arr, p)
    if len(basis) != 2:
        return False
    u, w = basis
    fs = dict(forms(arr))
    if not y or any(lab not in fs for lab in y) or any(v < 0 for v in y.values()) or all(v == 0 for v in y.values()):
        return False
    if sum((fs[lab].dot(u) * v for lab, v in y.items()), fmpq(0)) != 0 \
            or sum((fs[lab].dot(w) * v for lab, v in y.items()), fmpq(0)) != 0:
        return False
    live = [(l.dot(u), l.dot(w)) for l in fs.values() if (l.dot(u), l.dot(w)) != (0, 0)]
    if not live:
        return False  # the whole line lies in Q: it meets D_A off the centres
    for f in live:
        for r in ((f[1], -f[0]), (-f[1], f[0])):
            if all(g[0] * r[0] + g[1] * r[1] >= 0 for g in live) and not _is_centre(arr, u * r[0] + w * r[1]):
                return False
    return True


def check_chiral_answer(arr: Arrangement, p, ans: ChiralAnswer) -> bool:
    """Independent re-check of :func:`decide_chiral_joint_image`: inside — q maps to p with nonzero lambdas and
    q's Definition 1 witness checks; outside — the J_A certificate, or the unique preimage (rank M(p) = m + 3)
    with a Definition 1 non-membership certificate, or the Gordan certificate of D_A = {}, or (preimage line) a
    Gordan vector for the forms on the line (re-checked on a basis of the line rebuilt from the instance) and every
    null direction in K a centre (:func:`_check_line_certificate`).  Wrong types raise
    :class:`~exactchiral.errors.CertificateFormatError`."""
    from .domain import check_emptiness_answer, check_membership_certificate, EmptinessAnswer

    p = image_tuple(arr, p)
    if _cbool(ans.inside, "inside"):
        q, lam = _cvec(ans.preimage, "preimage", 4), _cvec(ans.lambdas, "lambdas", arr.m)
        return _maps_to(arr, p, q, lam) and check_membership_witness(q, arr, ans.domain_witness)
    c = _cmap(ans.certificate, "an X_A certificate")
    if "not_in_J" in c:
        return check_joint_image_answer(arr, p, JointImageAnswer(p, False, certificate=c["not_in_J"]))
    if "domain_empty" in c:
        return check_emptiness_answer(arr, EmptinessAnswer(False, certificate=c["domain_empty"]))
    if "preimage" in c:
        q = _cvec(c["preimage"], "preimage", 4)
        if q is None or q.is_zero():
            return False
        M = reconstruction_matrix(arr, p)
        maps = all(projectively_equal(A.matrix @ q, u) for A, u in zip(arr, p))
        return maps and M.rank() == M.ncols - 1 and check_membership_certificate(q, arr, c.get("definition_1"))
    if "line" in c:
        return _check_line_certificate(arr, p, c["line"])
    raise CertificateFormatError("an X_A certificate has one of not_in_J, domain_empty, preimage, line")


def check_chiral_closure_certificate(arr: Arrangement, p, cert: dict) -> bool:
    """Independent re-check of an "outside" answer of :func:`decide_chiral_closure`: route (a) fails (its
    certificate, see :func:`check_chiral_answer`), and for every j route (b) fails: p_i x e_ij != 0 for the named
    i, or c_j is certified outside D_A, or both tangent-cone LPs (mu > 0, mu < 0) have Motzkin certificates that
    the independent checker of :mod:`exactchiral.cones.certificates` accepts for the system rebuilt from the
    cameras and p.  Wrong types raise :class:`~exactchiral.errors.CertificateFormatError`."""
    from ..cones.certificates import check_feasibility
    from .domain import EmptinessAnswer, check_emptiness_answer, check_membership_certificate

    p = image_tuple(arr, p)
    cert = _cmap(cert, "a closure certificate")
    if "domain_empty" in cert:
        return check_emptiness_answer(arr, EmptinessAnswer(False, certificate=cert["domain_empty"]))
    if "a" not in cert:
        raise CertificateFormatError("a closure certificate has 'domain_empty', or 'a' and one 'b<j>' per camera")
    if not check_chiral_answer(arr, p, ChiralAnswer(False, certificate=cert["a"])):
        return False
    for j in range(arr.m):
        b = cert.get(f"b{j}")
        if b is None:
            return False
        b = _cmap(b, f"b{j}")
        if "not_in_E" in b:
            i = certificate_index(_cmap(b["not_in_E"], "not_in_E").get("camera"), "not_in_E camera")
            if not 0 <= i < arr.m or i == j or projectively_equal(p[i], arr[i].matrix @ arr.centers[j]):
                return False
            continue
        if "centre_not_in_D" in b:
            if not check_membership_certificate(arr.centers[j], arr, b["centre_not_in_D"]):
                return False
            continue
        if "tangent_cone_infeasible" not in b:
            raise CertificateFormatError(f"b{j} has one of not_in_E, centre_not_in_D, tangent_cone_infeasible")
        tc = _cmap(b["tangent_cone_infeasible"], "tangent_cone_infeasible")
        c = arr.centers[j]
        active = [l for _, l in forms(arr) if l.dot(c) == 0]
        A = arr[j].matrix
        for s, key in ((1, "+"), (-1, "-")):
            if key not in tc:
                return False
            q = {"n": 5, "strict": [[0, 0, 0, 0, s]], "nonstrict": [list(l) + [0] for l in active],
                 "equal": [list(A.row(r)) + [-p[j][r]] for r in range(3)]}
            if not check_feasibility(q, {"feasible": False, "certificate": tc[key]}):
                return False
    return True
