"""Exterior algebra over Q with seed 001's normalisations (Triggs §2, §5, §9 and Appendix A).

An antisymmetric tensor is stored by its independent components: :class:`AntisymmetricTensor` holds the ambient
dimension ``n``, the number of indices ``k``, whether the indices are covariant, and a dict
``{sorted index tuple: fmpq}`` of the nonzero components; ``T[i_0, .., i_{k-1}]`` reads any index order with the
sign of the permutation (0 when two indices coincide).  Indices are 0-based.

Normalisations (the paper's, App. A.1-A.2 and §2):

* antisymmetrisation ``T^{[a_1..a_k]} = (1/k!) sum_sigma sgn(sigma) T^{a_sigma(1)..a_sigma(k)}``
  (:func:`antisymmetrize`);
* Grassmann coordinates of a span ``x^{a_0..a_k} = x_0^{[a_0} .. x_k^{a_k]}``: the (k+1) x (k+1) minors of the
  matrix of spanning vectors divided by (k+1)! (:func:`grassmann_coordinates`; ``normalised=False`` gives the bare
  minors);
* the wedge (antisymmetrised product) ``S^{[a..} T^{b..]}`` with the same 1/(k+l)! (:func:`wedge`): its
  components are ``k! l!/(k+l)! sum_{K u L = J} sgn(K, L) S^K T^L``;
* the Hodge dual of §2 ``(*T)_{a_{k+1}..a_d} = (1/(k+1)!) eps_{a_{k+1}..a_d b_0..b_k} T^{b_0..b_k}`` (free indices
  first), whose components are ``(*T)_J = sgn(J, J^c) T^{J^c}``, and its inverse
  ``T^{a_0..a_k} = (1/(d-k)!) (*T)_{b_{k+1}..b_d} eps^{b_{k+1}..b_d a_0..a_k}`` (summed indices first):
  ``T^I = sgn(I^c, I) (*T)_{I^c}`` (:func:`hodge_dual`, :func:`hodge_inverse`);
* the Grassmann simplicity relations of §9, for a tensor with r indices, ``r - 1`` alphas and ``r + 1`` betas:
  ``0 = I^{alpha [beta_0} I^{beta_1 .. beta_r]} = (1/(r+1)) sum_a (-1)^a I^{alpha beta_a} I^{beta without beta_a}``
  (:func:`grassmann_relation`), and the dual form (App. A.2, reconstructed from a garble)
  ``(*T)_{a_1 .. a_{n-r-1} c} T^{c b_2 .. b_r} = 0`` (:func:`dual_grassmann_relation`).

:func:`is_simple` decides simplicity exactly with a witness either way: a basis of the span when the tensor is a
wedge of vectors, a violated Grassmann relation (its indices and nonzero value) when it is not
(:func:`simplicity_certificate`).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations, permutations, product
from math import comb, factorial

from flint import fmpq, fmpq_mat

from ..errors import InputError, ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector, to_rational
from .epsilon import levi_civita, permutation_parity_sort
from .tensor import Tensor, as_tensor

__all__ = ["AntisymmetricTensor", "antisymmetrize", "symmetrize", "grassmann_coordinates",
           "dual_grassmann_coordinates", "wedge", "hodge_dual", "hodge_inverse", "in_span", "span_witness",
           "grassmann_relation", "grassmann_relations", "dual_grassmann_relation", "simple_factors", "is_simple",
           "simplicity_certificate", "SimplicityCertificate", "apply_linear", "join", "meet",
           "grassmannian_manifold_dimension", "plucker_jacobian_rank", "random_antisymmetric"]

_ZERO = fmpq(0)


def _sign_sorted(idx) -> tuple:
    return permutation_parity_sort(tuple(idx))


class AntisymmetricTensor:
    """An antisymmetric k-index tensor on an n-dimensional space (contravariant unless ``covariant``)."""

    __slots__ = ("n", "k", "covariant", "_c")

    def __init__(self, n: int, k: int, components: dict | None = None, covariant: bool = False):
        if not isinstance(n, int) or not isinstance(k, int) or n < 1 or k < 0 or k > n:
            raise ShapeError(f"an antisymmetric tensor needs 0 <= k <= n, got n={n!r}, k={k!r}")
        self.n, self.k, self.covariant = n, k, bool(covariant)
        c = {}
        for ix, v in (components or {}).items():
            ix = tuple(ix)
            if len(ix) != k or any(not 0 <= i < n for i in ix):
                raise ShapeError(f"component index {ix} does not fit k={k}, n={n}")
            s, srt = _sign_sorted(ix)
            if s == 0:
                if to_rational(v) != 0:
                    raise InputError(f"component {ix} has a repeated index but value {v}: not antisymmetric")
                continue
            v = to_rational(v) * s
            if v != 0:
                if srt in c and c[srt] != v:
                    raise InputError(f"components for {srt} given twice with inconsistent values")
                c[srt] = v
        self._c = c

    @classmethod
    def _raw(cls, n, k, comps: dict, covariant=False) -> "AntisymmetricTensor":
        t = object.__new__(cls)
        t.n, t.k, t.covariant = n, k, covariant
        t._c = {ix: v for ix, v in comps.items() if v != 0}
        return t

    # access -----------------------------------------------------------------------------------------------------
    def __getitem__(self, idx) -> fmpq:
        if not isinstance(idx, tuple):
            idx = (idx,)
        if len(idx) != self.k:
            raise ShapeError(f"this tensor has {self.k} indices, got {len(idx)}")
        s, srt = _sign_sorted(idx)
        if s == 0:
            return _ZERO
        v = self._c.get(srt, _ZERO)
        return v if s > 0 else -v

    def component(self, *idx) -> fmpq:
        return self[tuple(idx)]

    def items(self):
        """(sorted index, value) for every nonzero independent component."""
        return sorted(self._c.items())

    def keys(self):
        return combinations(range(self.n), self.k)

    def independent_components(self) -> list:
        """All C(n, k) independent components, in lexicographic order of the sorted indices."""
        return [self._c.get(ix, _ZERO) for ix in combinations(range(self.n), self.k)]

    def is_zero(self) -> bool:
        return not self._c

    def support(self) -> list:
        return sorted(self._c)

    def __eq__(self, other) -> bool:
        if not isinstance(other, AntisymmetricTensor):
            return NotImplemented
        return (self.n, self.k, self.covariant, self._c) == (other.n, other.k, other.covariant, other._c)

    def __hash__(self):
        return hash((self.n, self.k, self.covariant, tuple(sorted(self._c.items()))))

    def __mul__(self, s) -> "AntisymmetricTensor":
        s = to_rational(s)
        return AntisymmetricTensor._raw(self.n, self.k, {i: v * s for i, v in self._c.items()}, self.covariant)

    __rmul__ = __mul__

    def __neg__(self):
        return self * -1

    def __add__(self, other):
        self._compatible(other)
        c = dict(self._c)
        for i, v in other._c.items():
            c[i] = c.get(i, _ZERO) + v
        return AntisymmetricTensor._raw(self.n, self.k, c, self.covariant)

    def __sub__(self, other):
        return self + (-other)

    def _compatible(self, other):
        if not isinstance(other, AntisymmetricTensor) or (self.n, self.k, self.covariant) != (
                other.n, other.k, other.covariant):
            raise ShapeError("antisymmetric tensors of different shapes or variance")

    def ratio(self, other):
        """The nonzero s with ``self == s * other``, or None (also when either is zero)."""
        self._compatible(other)
        if self.is_zero() or other.is_zero() or set(self._c) != set(other._c):
            return None
        k0 = next(iter(other._c))
        s = self._c[k0] / other._c[k0]
        return s if all(self._c[i] == s * other._c[i] for i in other._c) else None

    def projectively_equal(self, other) -> bool:
        return self.ratio(other) is not None

    # conversions ------------------------------------------------------------------------------------------------
    def to_tensor(self) -> Tensor:
        """The full ``(n,) * k`` array (small n, k only)."""
        return Tensor.from_function((self.n,) * self.k, lambda *ix: self[ix])

    @classmethod
    def from_tensor(cls, T, covariant: bool = False) -> "AntisymmetricTensor":
        """An antisymmetric :class:`Tensor` (checked exactly: every transposition flips the sign)."""
        T = as_tensor(T)
        k = T.ndim
        if k == 0 or len(set(T.shape)) != 1:
            raise ShapeError(f"an antisymmetric tensor has k equal axes, got shape {T.shape}")
        n = T.shape[0]
        for ix, v in T.items():
            s, srt = _sign_sorted(ix)
            expect = _ZERO if s == 0 else (T[srt] if s > 0 else -T[srt])
            if v != expect:
                raise InputError(f"the tensor is not antisymmetric: T{ix} = {v} but the sorted component gives "
                                 f"{expect}")
        return cls._raw(n, k, {ix: T[ix] for ix in combinations(range(n), k)}, covariant)

    def to_strings(self) -> dict:
        def s(a):
            return int(a.p) if a.q == 1 else f"{a.p}/{a.q}"
        return {",".join(map(str, ix)): s(v) for ix, v in sorted(self._c.items())}

    def __repr__(self) -> str:
        kind = "covariant" if self.covariant else "contravariant"
        return f"AntisymmetricTensor(n={self.n}, k={self.k}, {kind}, {len(self._c)} nonzero components)"


# ---------------------------------------------------------------------------------------------------------------
# (anti)symmetrisation of full tensors
# ---------------------------------------------------------------------------------------------------------------

def _perm_sign(p) -> int:
    return levi_civita(*p)


def antisymmetrize(T, axes=None) -> Tensor:
    """``T^{[a_1..a_k]}`` over ``axes`` (default: all), with the paper's 1/k! (seed 001 §2, App. A.1)."""
    T = as_tensor(T)
    axes = list(range(T.ndim)) if axes is None else list(axes)
    if len(set(axes)) != len(axes) or any(not 0 <= a < T.ndim for a in axes):
        raise ShapeError(f"bad axes {axes} for a {T.ndim}-index tensor")
    if len({T.shape[a] for a in axes}) > 1:
        raise ShapeError("antisymmetrised axes must have the same size")
    k = len(axes)
    perms = [(p, _perm_sign(p)) for p in permutations(range(k))]
    scale = fmpq(1, factorial(k))

    def f(*ix):
        acc = _ZERO
        for p, s in perms:
            src = list(ix)
            for pos, q in zip(axes, p):
                src[pos] = ix[axes[q]]
            acc += s * T[tuple(src)]
        return acc * scale
    return Tensor.from_function(T.shape, f)


def symmetrize(T, axes=None) -> Tensor:
    """``T^{(a_1..a_k)}``: the same average with every sign +."""
    T = as_tensor(T)
    axes = list(range(T.ndim)) if axes is None else list(axes)
    k = len(axes)
    perms = list(permutations(range(k)))
    scale = fmpq(1, factorial(k))

    def f(*ix):
        acc = _ZERO
        for p in perms:
            src = list(ix)
            for pos, q in zip(axes, p):
                src[pos] = ix[axes[q]]
            acc += T[tuple(src)]
        return acc * scale
    return Tensor.from_function(T.shape, f)


# ---------------------------------------------------------------------------------------------------------------
# Grassmann coordinates, wedge, duals
# ---------------------------------------------------------------------------------------------------------------

def _vectors(vectors) -> list:
    vs = [as_vector(v) for v in vectors]
    if not vs:
        raise ShapeError("a span needs at least one vector")
    n = len(vs[0])
    if any(len(v) != n for v in vs):
        raise ShapeError("spanning vectors must have the same length")
    return vs


def grassmann_coordinates(vectors, normalised: bool = True, covariant: bool = False) -> AntisymmetricTensor:
    """``x_0^{[a_0} .. x_k^{a_k]}`` for the given k+1 vectors: component ``I`` (sorted) is the minor of the rows
    ``I`` of the n x (k+1) matrix ``[x_0 .. x_k]``, divided by (k+1)! when ``normalised`` (seed 001 §5, App. A.2).
    Zero iff the vectors are dependent."""
    vs = _vectors(vectors)
    n, r = len(vs[0]), len(vs)
    if r > n:
        raise ShapeError(f"{r} vectors in an {n}-dimensional space are dependent")
    scale = fmpq(1, factorial(r)) if normalised else fmpq(1)
    comps = {}
    for I in combinations(range(n), r):
        d = fmpq_mat(r, r, [vs[j][i] for i in I for j in range(r)]).det()
        if d != 0:
            comps[I] = d * scale
    return AntisymmetricTensor._raw(n, r, comps, covariant)


def dual_grassmann_coordinates(covectors, normalised: bool = True) -> AntisymmetricTensor:
    """``l^{k+1}_{[a_{k+1}} .. l^d_{a_d]}``: the covariant Grassmann coordinates of the common zero set of the
    covectors (seed 001 §2, App. A.2)."""
    return grassmann_coordinates(covectors, normalised=normalised, covariant=True)


def wedge(S, T) -> AntisymmetricTensor:
    """``S^{[a_1..a_k} T^{b_1..b_l]}`` (normalised antisymmetrisation of the product; a vector counts as k = 1).
    Both must have the same variance and dimension."""
    S, T = _as_alt(S), _as_alt(T, covariant=None if isinstance(T, AntisymmetricTensor) else S.covariant)
    if S.n != T.n or S.covariant != T.covariant:
        raise ShapeError("wedge needs tensors on the same space with the same variance")
    n, k, l = S.n, S.k, T.k
    if k + l > n:
        return AntisymmetricTensor._raw(n, k + l, {}, S.covariant)  # more than n indices: identically zero
    scale = fmpq(factorial(k) * factorial(l), factorial(k + l))
    out = {}
    for K, s in S._c.items():
        Ks = set(K)
        for L, t in T._c.items():
            if Ks.intersection(L):
                continue
            sg, J = _sign_sorted(K + L)
            out[J] = out.get(J, _ZERO) + (s * t if sg > 0 else -(s * t))
    return AntisymmetricTensor._raw(n, k + l, {J: v * scale for J, v in out.items()}, S.covariant)


def _as_alt(x, covariant=False) -> AntisymmetricTensor:
    if isinstance(x, AntisymmetricTensor):
        return x
    v = as_vector(x)
    return AntisymmetricTensor._raw(len(v), 1, {(i,): a for i, a in enumerate(v)}, bool(covariant))


def _complement(I, n) -> tuple:
    s = set(I)
    return tuple(i for i in range(n) if i not in s)


def hodge_dual(T) -> AntisymmetricTensor:
    """seed 001 §2: ``(*T)_{J} = (1/r!) eps_{J b_1..b_r} T^{b_1..b_r} = sgn(J, J^c) T^{J^c}`` (free indices first in
    the epsilon); the variance flips.  (App. A states the same with k indices in a d-dimensional space.)"""
    T = _as_alt(T)
    n = T.n
    out = {}
    for I, v in T._c.items():
        J = _complement(I, n)
        out[J] = v * levi_civita(*(J + I))
    return AntisymmetricTensor._raw(n, n - T.k, out, not T.covariant)


def hodge_inverse(D) -> AntisymmetricTensor:
    """The paper's inverse of :func:`hodge_dual`: ``T^{I} = (1/(n-r)!) (*T)_{b..} eps^{b.. I} = sgn(I^c, I)
    (*T)_{I^c}`` (summed indices first), so ``hodge_inverse(hodge_dual(T)) == T``."""
    D = _as_alt(D)
    n = D.n
    out = {}
    for J, v in D._c.items():
        I = _complement(J, n)
        out[I] = v * levi_civita(*(J + I))
    return AntisymmetricTensor._raw(n, n - D.k, out, not D.covariant)


def apply_linear(G, M) -> AntisymmetricTensor:
    """The induced action of a matrix on k-vectors (Cauchy-Binet): ``(M G)^{J} = sum_K det(M[J, K]) G^K``, so the
    Grassmann coordinates of ``M x_0, .., M x_k`` are ``apply_linear(grassmann(x), M)``."""
    G = _as_alt(G)
    M = as_matrix(M)
    if M.ncols != G.n:
        raise ShapeError(f"a {M.nrows}x{M.ncols} matrix cannot act on an {G.n}-dimensional space")
    k = G.k
    Mf = M.flint
    nz_rows = {c: [r for r in range(M.nrows) if Mf[r, c] != 0] for c in range(M.ncols)}
    out = {}
    for K, g in G._c.items():
        rows = sorted(set().union(*(nz_rows[c] for c in K)))
        for J in combinations(rows, k):
            d = fmpq_mat(k, k, [Mf[r, c] for r in J for c in K]).det()
            if d != 0:
                out[J] = out.get(J, _ZERO) + d * g
    return AntisymmetricTensor._raw(M.nrows, k, out, G.covariant)


def join(S, T) -> AntisymmetricTensor:
    """The span of two independent subspaces: ``S^{[a..} T^{b..]}`` (App. A.2)."""
    return wedge(S, T)


def meet(S, T) -> AntisymmetricTensor:
    """The intersection of two minimally intersecting subspaces: the wedge of the dual coordinates
    ``S_{[a..} T_{b..]}`` (App. A.2), returned contravariant (through :func:`hodge_inverse`)."""
    return hodge_inverse(wedge(hodge_dual(S), hodge_dual(T)))


# ---------------------------------------------------------------------------------------------------------------
# membership and simplicity
# ---------------------------------------------------------------------------------------------------------------

def span_witness(G, y):
    """None if ``y`` lies in the span (``G^{[a_0..a_k} y^{b]} = 0``), else a sorted index where that wedge is
    nonzero, with its value (a certificate a reader checks with :func:`wedge`)."""
    W = wedge(G, y)
    if W.is_zero():
        return None
    ix, v = W.items()[0]
    return ix, v


def in_span(G, y) -> bool:
    """seed 001 §5 / App. A.2: ``y`` lies in the subspace iff ``G^{[a_0..a_k} y^{a_{k+1}]} = 0``."""
    return span_witness(G, y) is None


def grassmann_relation(G, alphas, betas) -> fmpq:
    """seed 001 §9: ``(1/(r+1)) sum_{a=0}^{r} (-1)^a G^{alphas beta_a} G^{beta_0 .. ^beta_a .. beta_r}`` for a tensor
    with r indices, ``len(alphas) == r - 1`` and ``len(betas) == r + 1``; zero for every choice iff G is simple."""
    G = _as_alt(G)
    alphas, betas = tuple(alphas), tuple(betas)
    r = G.k
    if len(alphas) != r - 1 or len(betas) != r + 1:
        raise ShapeError(f"a Grassmann relation of a {r}-index tensor has {r - 1} alphas and {r + 1} betas")
    acc = _ZERO
    for a in range(r + 1):
        x = G[alphas + (betas[a],)]
        if x == 0:
            continue
        y = G[betas[:a] + betas[a + 1:]]
        if y != 0:
            acc += x * y if a % 2 == 0 else -(x * y)
    return acc / (r + 1)


def grassmann_relations(G, alphas_from=None, betas_from=None):
    """Yield ``(alphas, betas, value)`` for sorted alphas (r-1 indices) and sorted betas (r+1 indices) drawn from
    ``alphas_from`` / ``betas_from`` (default: all indices).  Every unsorted choice is +-1 times one of these."""
    G = _as_alt(G)
    r = G.k
    A = range(G.n) if alphas_from is None else sorted(alphas_from)
    B = range(G.n) if betas_from is None else sorted(betas_from)
    for al in combinations(A, r - 1):
        for be in combinations(B, r + 1):
            yield al, be, grassmann_relation(G, al, be)


def dual_grassmann_relation(G, A, B) -> fmpq:
    """The dual Grassmann relation (App. A.2, as reconstructed from the garble, catalogue Gb16):
    ``sum_c (*G)_{A c} G^{c B}`` with ``len(A) = n - r - 1`` and ``len(B) = r - 1``."""
    G = _as_alt(G)
    D = hodge_dual(G)
    A, B = tuple(A), tuple(B)
    if len(A) != G.n - G.k - 1 or len(B) != G.k - 1:
        raise ShapeError(f"the dual relation needs {G.n - G.k - 1} + {G.k - 1} free indices")
    acc = _ZERO
    for c in range(G.n):
        x = D[A + (c,)]
        if x != 0:
            acc += x * G[(c,) + B]
    return acc


def simple_factors(G):
    """Vectors ``w_0 .. w_{r-1}`` with ``G = s * w_0^{[a_0} .. w_{r-1}^{a_{r-1}]}`` (s != 0), or None if G is not
    simple (or is zero).  With ``I0`` a nonzero component, ``w_j^b = G^{I0 with its j-th index replaced by b}``:
    these lie in the span of any decomposition and are independent (``w_j^{I0_i} = G^{I0} delta_ij``), so G is
    simple iff their Grassmann coordinates are proportional to G."""
    G = _as_alt(G)
    if G.is_zero():
        return None
    I0 = min(G._c)
    ws = []
    for j in range(G.k):
        ws.append(Vector([G[I0[:j] + (b,) + I0[j + 1:]] for b in range(G.n)]))
    W = grassmann_coordinates(ws, covariant=G.covariant)
    return ws if W.projectively_equal(G) else None


def is_simple(G) -> bool:
    """True iff G is a nonzero wedge of vectors (satisfies every Grassmann relation)."""
    return simple_factors(G) is not None


@dataclass
class SimplicityCertificate:
    """Either ``basis`` (G is simple: the Grassmann coordinates of the basis are proportional to G) or
    ``relation = (alphas, betas, value)`` with value != 0 (G is not simple)."""

    simple: bool
    basis: list | None = None
    relation: tuple | None = None


def simplicity_certificate(G) -> SimplicityCertificate:
    """A witness for :func:`is_simple`.  When G is not simple a violated relation is found among those with
    ``alphas`` inside the first nonzero index ``I0`` (these relations alone force ``G = wedge(w)`` on the chart
    ``G^{I0} != 0``), falling back to all relations."""
    G = _as_alt(G)
    ws = simple_factors(G)
    if ws is not None:
        return SimplicityCertificate(True, basis=ws)
    if G.is_zero():
        return SimplicityCertificate(False)
    I0 = min(G._c)
    for al, be, v in grassmann_relations(G, alphas_from=I0):
        if v != 0:
            return SimplicityCertificate(False, relation=(al, be, v))
    for al, be, v in grassmann_relations(G):
        if v != 0:
            return SimplicityCertificate(False, relation=(al, be, v))
    raise AssertionError("a non-simple tensor satisfied every Grassmann relation")  # pragma: no cover


# ---------------------------------------------------------------------------------------------------------------
# dimensions
# ---------------------------------------------------------------------------------------------------------------

def grassmannian_manifold_dimension(k: int, n: int) -> int:
    """The dimension of the space of k-dimensional linear subspaces of an n-dimensional vector space:
    ``k (n - k)`` (App. A.2 prints a garbled "k binom(d-k)(k)")."""
    return k * (n - k)


def plucker_jacobian_rank(vectors) -> int:
    """The exact rank of the Jacobian of ``(x_0, .., x_{k-1}) -> Grassmann coordinates`` at the given vectors
    (each minor is linear in each vector, so the partial derivative in entry (i, j) is the minor with column j
    replaced by the basis vector e_i).  For independent vectors it is ``k (n - k) + 1`` (the extra 1 is scale)."""
    vs = _vectors(vectors)
    n, k = len(vs[0]), len(vs)
    rows = []
    for j in range(k):
        for i in range(n):
            e = Vector([1 if t == i else 0 for t in range(n)])
            ws = vs[:j] + [e] + vs[j + 1:]
            rows.append(grassmann_coordinates(ws, normalised=False).independent_components())
    return Matrix(rows).rank()


def random_antisymmetric(src, n: int, k: int, height: int = 5) -> AntisymmetricTensor:
    """A random antisymmetric tensor with independent integer components (almost never simple when
    2 <= k <= n - 2): the negative control for the Grassmann relations."""
    from .instances import draw_int

    return AntisymmetricTensor._raw(n, k, {I: fmpq(draw_int(src, -height, height))
                                           for I in combinations(range(n), k)})
