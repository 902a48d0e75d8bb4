"""Shared generic data for the seed 001 (Triggs) proofs: generic cameras over Z[p, q, r, s, t, x], the joint image
Grassmannian as polynomials, and a counting wrapper that records how many terms were expanded.

Every I component of a rig of generic 3x4 cameras is ``det(rows) / 24``; the proofs work with ``24 I`` (the
integer determinant polynomials).  Table 1 and Table 2 rows are homogeneous of degree 2 in the matching tensors
(Table 2: of degree 1 in the tensors and 1 in the points), so scaling every tensor by 24 multiplies a row by 24^2
(resp. 24): a row vanishes identically iff it vanishes for ``24 I``.

A row's free indices are eliminated by contracting the residual with generic monomials in fresh variables
``z1, z2, ..``: the components are polynomials in the camera entries only, and distinct monomials in the z's are
linearly independent, so the contraction is the zero polynomial iff every component is.
"""

from __future__ import annotations

from itertools import product

from exactchiral.polynomials import PolyContext, det

CAMERA_NAMES = ("p", "q", "r", "s", "t")


class Counted:
    """A polynomial that counts the terms of every product it forms (the work the expansion did)."""

    __slots__ = ("p",)
    expanded = 0

    def __init__(self, p):
        self.p = p

    def _v(self, o):
        return o.p if isinstance(o, Counted) else o

    def __add__(self, o):
        return Counted(self.p + self._v(o))

    __radd__ = __add__

    def __sub__(self, o):
        return Counted(self.p - self._v(o))

    def __rsub__(self, o):
        return Counted(self._v(o) - self.p)

    def __neg__(self):
        return Counted(-self.p)

    def __mul__(self, o):
        if isinstance(o, Counted):
            out = self.p * o.p
            Counted.expanded += len(out)
            return Counted(out)
        return Counted(self.p * o)

    __rmul__ = __mul__


class Rig:
    """m generic 3x4 cameras (and optionally a generic world point x and free-index variables z)."""

    def __init__(self, m: int, point: bool = False, free: int = 0):
        blocks = {CAMERA_NAMES[i]: (3, 4) for i in range(m)}
        if point:
            blocks["x"] = (4, 1)
        if free:
            blocks["z"] = (free, 1)
        self.ctx = PolyContext(blocks)
        self.m = m
        self.cams = [self.ctx.matrix(CAMERA_NAMES[i]) for i in range(m)]
        self.X = self.ctx.vector("x") if point else None
        self.z = self.ctx.vector("z") if free else None
        self.zero = self.ctx.constant(0)
        self._det = {}

    def I24(self, ix):
        """``24 I^{ix}`` for joint indices given as (image, coordinate) pairs in any order."""
        rows = tuple(ix)
        if len(set(rows)) < 4:
            return self.zero
        key = tuple(sorted(rows))
        if key not in self._det:
            self._det[key] = det([self.cams[i][A] for i, A in key])
        # sign of the permutation sorting ``rows``
        pos = [key.index(r) for r in rows]
        s = 1
        for a in range(4):
            for b in range(a + 1, 4):
                if pos[a] > pos[b]:
                    s = -s
        return self._det[key] if s > 0 else -self._det[key]

    def counted_I(self, ix):
        return Counted(self.I24(ix))

    def image(self, i):
        """``P_i x`` (a 3-vector of polynomials)."""
        P = self.cams[i]
        return [sum((P[A][a] * self.X[a] for a in range(1, 4)), P[A][0] * self.X[0]) for A in range(3)]

    def contract_free(self, residual: dict):
        """``sum over free indices of residual[ix] * z-monomial(ix)`` (each free slot gets its own 3 z's)."""
        total = self.zero
        for ix, v in residual.items():
            v = v.p if isinstance(v, Counted) else v
            mono = self.ctx.constant(1)
            for slot, a in enumerate(ix):
                mono = mono * self.z[3 * slot + a]
            total = total + v * mono
        return total


def table1_identity(name: str, which: str = "corrected"):
    """The identity of Table 1 row ``name``: (description, polynomial, terms expanded)."""
    from exactchiral.tensors import grassmann_identities as gi

    slots = len(gi.FREE[name].split())
    rig = Rig(3, free=3 * slots)
    Counted.expanded = 0
    t = gi.TripleTensors.from_I(rig.counted_I, zero=Counted(rig.zero))
    res = gi.corrected(name, t) if which == "corrected" else gi.printed(name, t)
    poly = rig.contract_free(res)
    return (f"Table 1 {name} {gi.LABELS[name]} ({which}), every component (free {gi.FREE[name]}) for generic "
            f"cameras P1, P2, P3", poly, Counted.expanded)


def all_index_values(k: int):
    return product(range(3), repeat=k)


def table2_identity(name: str, which: str = "corrected"):
    """Table 2 row ``name`` with lambda_i x_i = P_i X substituted (x_i := P_i X, lambda_i := 1) for generic
    cameras and a generic world point X: (description, polynomial, terms expanded)."""
    from exactchiral.tensors import reconstruction_equations as rq

    m = rq.TABLE2_IMAGES[name]
    slots = {"R1": 1, "R2": 2, "R3": 3, "R4": 4, "R5": 5}[name]
    rig = Rig(m, point=True, free=3 * slots)
    Counted.expanded = 0
    t = rq.JointTensors(rig.counted_I, m, zero=Counted(rig.zero))
    xs = [[Counted(c) for c in rig.image(i)] for i in range(m)]
    rows = rq.table2_lambda_system(name, t, xs, printed=(which == "printed"))
    res = {k: sum(v[1:], v[0]) for k, v in rows.items()}
    poly = rig.contract_free(res)
    return (f"Table 2 {name} {rq.TABLE2_LABELS[name]} ({which}) with lambda_i x_i = P_i X, generic P_1..P_{m} "
            f"and X, every free-index component", poly, Counted.expanded)


#: the shared assumptions and argument of the Table 2 proofs (proofs/triggs_table2_R*.py)
TABLE2_ASSUMPTIONS = ["F, G, H, e normalised as in seed 001 §7.1-7.3, §7.9, read off one I = det/24",
                      "lambda_i x_i = P_i X: the true scale factors of the image points of X"]
TABLE2_ARGUMENT = """
Every term of the row is (tensor . x_i) lambda_i, so with lambda_i x_i = P_i X it is a polynomial in the camera
entries and X, linear in the tensors (scaled by 24, which multiplies the row by 24).  The residual is contracted
with distinct monomials in fresh variables z, one per free-index value, and expands to the zero polynomial: every
component vanishes for every rig and every world point, whatever the scales of the image points.
"""


#: the assumptions and argument shared by the Table 1 proofs (proofs/triggs_table1_T*.py)
TABLE1_ASSUMPTIONS = ["F, G, e normalised as in seed 001 §7.1, §7.2 (with the 1/2), §7.9, all read off one I = det/24",
               "no assumption on the cameras: the identity is polynomial in their 36 entries"]
TABLE1_ARGUMENT = """
Each tensor is a single component of I (F = I^(i,A+1)(i,A+2)(j,B+1)(j,B+2), G = I^(i,A+1)(i,A+2)(j,B)(k,C),
e_i^(j) = I^(j,A)(i,0)(i,1)(i,2), e^ = -e), and I = det(rows)/24 is a polynomial in the camera entries.  The row
is homogeneous of degree 2 in the tensors, so it vanishes iff it vanishes with 24 I in place of I.  The identity
contracts the residual with a distinct monomial in fresh variables z per free-index value; it expands to the zero
polynomial, so every component vanishes for every rig (rank-deficient ones included).
"""
