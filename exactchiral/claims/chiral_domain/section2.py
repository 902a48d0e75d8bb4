"""Seed 000 §2 (background on polyhedral cones, Figures 2–3) and Remark 1, as checkable claims.

``K_U = cone(u_1, ..., u_l)``, ``K_U^* = {y : y^T u_i >= 0}``.  The checks use :mod:`exactchiral.cones` for the
computation and :mod:`exactchiral.cones.certificates` (plain fractions) to re-check every membership certificate.
Three "interiors" are kept apart (see :mod:`exactchiral.cones.cone`): ``relint``, the topological ``int`` and the
strict set ``{y : y^T u_i > 0}``.
"""

from __future__ import annotations

from ...cones import certificates as cert
from ...cones.cone import Cone, remark1_lp
from ...numbers import to_fraction
from ..base import Erratum, Outcome, checks
from ._common import iff, printed_holds, sources

source = sources("§2")


# ---------------------------------------------------------------------------------------------------------------
# instances: small integer cones in R^2..R^4 of four shapes (pointed, with lines, flat, arbitrary)
# ---------------------------------------------------------------------------------------------------------------

def _vec(src, d: int, h: int = 3) -> list:
    while True:
        v = [src.integer(-h, h) for _ in range(d)]
        if any(v):
            return v


def gen_cone(src) -> dict:
    """Generators u_i (all nonzero) of a cone of shape ``pointed`` (in an open half-space), ``lines`` (a pointed
    cone plus ±a line), ``flat`` (in a hyperplane) or ``random``."""
    d = src.integer(2, 4)
    l = src.integer(1, 5)
    shape = src.choice(("pointed", "lines", "flat", "random"))
    U = [_vec(src, d) for _ in range(l)]
    if shape in ("pointed", "lines"):
        y0 = _vec(src, d)
        U = [u if sum(a * b for a, b in zip(u, y0)) > 0 else [-a for a in u] for u in U
             if sum(a * b for a, b in zip(u, y0)) != 0] or [y0]
        if shape == "lines":
            v = _vec(src, d)
            U += [v, [-a for a in v]]
    elif shape == "flat":
        U = [u[:-1] + [0] for u in U if any(u[:-1])] or [[1] + [0] * (d - 1)]
    return {"U": U, "d": d, "shape": shape}


def _samples(K: Cone, U: list, d: int) -> list:
    """Test points for set equalities: coordinate vectors, sums of generators, the Remark 1 point, 0."""
    pts = [[1 if i == j else 0 for i in range(d)] for j in range(d)]
    pts += [[-a for a in p] for p in pts] + [[0] * d] + [list(u) for u in U]
    pts.append([sum(u[k] for u in U) for k in range(d)])
    pts.append(list(K.remark1().y))
    L, W = K.split()
    pts += [list(w) for w in W]
    return [[to_fraction(a) for a in p] for p in pts]


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


# ---------------------------------------------------------------------------------------------------------------
# biduality, pointed <-> full-dimensional
# ---------------------------------------------------------------------------------------------------------------

@checks("chiral-domain/section-2/biduality", source("text after Fig. 2"), "text claim", generate=gen_cone)
def check_biduality(inst) -> Outcome:
    """Polyhedral cones are bidual: K_U = (K_U^*)^*.

    K_U = (K_U^*)^*: every u_i satisfies the inequalities of K^** (g^T u_i >= 0 for the generators g of K^*),
    and every generator of K^** is in K_U, with a checked nonnegative combination."""
    U = inst["U"]
    K = Cone(U)
    D = K.dual()
    G = [list(g) for g in D.generators]
    for u in U:
        if any(_dot(g, u) < 0 for g in G):
            return Outcome(False, f"u = {u} is not in K^**", {"u": u, "dual_generators": G})
    for g in D.dual().generators:
        m = K.contains(g)
        if not (m.member and cert.check_cone_membership(U, g, m.certificate)):
            return Outcome(False, f"{g} is in K^** but not in K", {"g": g, "certificate": m.certificate})
    return Outcome(True, f"K^* has {len(G)} generators; K^** = K", {"dual_generators": G})


@checks("chiral-domain/section-2/pointed-iff-dual-full-dimensional", source("text after Fig. 2"), "text claim",
        generate=gen_cone, directions={"if": 7, "only_if": 7})
def check_pointed_iff_dual_full(inst) -> Outcome:
    """K_U is pointed if and only if K_U^* is full-dimensional.

    K_U pointed (no lineality) <=> K_U^* full-dimensional (its dimension computed from its own generators);
    the instance decides the direction (shapes ``pointed`` and ``lines`` reach both)."""
    K = Cone(inst["U"])
    lin = K.lineality_space()
    ddim = K.dual().dim
    return iff(not lin, ddim == inst["d"], f"dim L = {len(lin)}, dim K^* = {ddim}, d = {inst['d']}",
               {"lineality": lin, "dual_dim": ddim, "pointed": not lin})


@checks("chiral-domain/section-2/full-dimensional-iff-dual-pointed", source("text after Fig. 2"), "text claim",
        generate=gen_cone, directions={"if": 7, "only_if": 7})
def check_full_iff_dual_pointed(inst) -> Outcome:
    """K_U is full-dimensional if and only if K_U^* is pointed (by biduality).

    K_U full-dimensional <=> K_U^* pointed (the lineality space of K_U^* computed from its generators)."""
    K = Cone(inst["U"])
    D = K.dual()
    return iff(K.dim == inst["d"], not D.lineality_space(),
               f"dim K = {K.dim}, dim lineality(K^*) = {len(D.lineality_space())}",
               {"dim": K.dim, "dual_lineality": D.lineality_space()})


# ---------------------------------------------------------------------------------------------------------------
# int K^* = {y : y^T u_i > 0} when K^* is full-dimensional
# ---------------------------------------------------------------------------------------------------------------

def _interior_certificate_holds(U: list, y: list, inside: bool) -> bool:
    """Topological interior, certified without the formula under test.  Inside: with
    eps = min_i (u_i^T y) / |u_i|_1 > 0 the 2d points y ± eps e_k are in K^* (so is their convex hull, a
    neighbourhood of y).  Outside: for u_i with u_i^T y <= 0, y - t u_i is outside K^* for every t > 0."""
    from fractions import Fraction

    d = len(y)
    if inside:
        eps = min(Fraction(_dot(u, y), sum(abs(a) for a in u)) for u in U)
        if eps <= 0:
            return False
        return all(cert.check_dual_membership(U, [yy + (s * eps if j == k else 0) for j, yy in enumerate(y)],
                                              ("in", None)) for k in range(d) for s in (1, -1))
    bad = [u for u in U if _dot(u, y) <= 0]
    if not bad:
        return False
    u = bad[0]
    p = [a - b for a, b in zip(y, u)]  # t = 1; then u^T p = u^T y - |u|^2 < 0 (scaling t only helps)
    return not cert.check_dual_membership(U, p, ("in", None)) and _dot(u, u) > 0


def _dual_full_dimensional(inst) -> bool:
    """The hypothesis of the interior formula: K_U^* full-dimensional and every generator nonzero."""
    return Cone(inst["U"]).dual_dim == inst["d"] and all(any(u) for u in inst["U"])


@checks("chiral-domain/section-2/interior-of-dual", source("text after Fig. 2"), "text claim", generate=gen_cone,
        hypothesis=_dual_full_dimensional)
def check_interior_formula(inst) -> Outcome:
    """If K_U^* is full-dimensional then int K_U^* = {y : y^T u_i > 0 for all i} (generators u_i nonzero; with a zero
    generator the right side is empty, see interior_formula_zero_generator).

    int K^* = {y : y^T u_i > 0 for all i} (hypothesis: K^* full-dimensional, u_i nonzero): on the sample
    points, strict membership comes with a checked interior / non-interior certificate."""
    U, d = inst["U"], inst["d"]
    K = Cone(U)
    for y in _samples(K, U, d):
        s = K.strict_dual_contains(y)
        if not cert.check_dual_strict(U, y, s.certificate) or not _interior_certificate_holds(U, y, s.member):
            return Outcome(False, f"y = {y}: strict membership {s.member} disagrees with the interior", {"y": y})
    return Outcome(True, "int K^* = strict set on every sample point", {"dual_dim": K.dual_dim})


def interior_formula_zero_generator() -> dict:
    """The formula needs u_i != 0: with a zero generator the strict set is empty while int K^* is not."""
    U = [[1, 0], [0, 1], [0, 0]]
    K = Cone(U)
    y = [1, 1]
    return {"U": U, "y": y, "in_int": K.dual_interior_contains(y).member,
            "in_strict": K.strict_dual_contains(y).member,
            "interior_certificate": _interior_certificate_holds([[1, 0], [0, 1]], y, True)}


# ---------------------------------------------------------------------------------------------------------------
# Fig. 3: K_U^* = L^perp ∩ K_W^*  (printed with y^T w_j > 0)
# ---------------------------------------------------------------------------------------------------------------

def _split(K: Cone) -> tuple:
    """K_U = L + K_W (Cone.split) with exact entries: (rows of a basis of L, the w_j)."""
    L, W = K.split()
    return [[to_fraction(a) for a in v] for v in L], [[to_fraction(a) for a in w] for w in W]


def _in_printed_set(Lr: list, W: list, y) -> bool:
    """y in {y : A y = 0, y^T w_j > 0 for all j}, A the rows of a basis of L (the set printed for K_U^*)."""
    return all(_dot(r, y) == 0 for r in Lr) and all(_dot(w, y) > 0 for w in W)


def figure_3_printed(inst) -> Outcome:
    """K_U^* = L^perp ∩ K_W^* = {y : A y = 0, y^T w_j > 0 for all j = 1..p}.

    The printed K_U^* = {y : A y = 0, y^T w_j > 0} on one cone: compared with K_U^* (membership re-checked
    from the generators u_i) at the sample points (0 among them) and at the generators of K_U^*."""
    U, d = inst["U"], inst["d"]
    K = Cone(U)
    Lr, W = _split(K)
    for y in _samples(K, U, d) + [[to_fraction(a) for a in g] for g in K.dual().generators]:
        in_dual = cert.check_dual_membership(U, y, ("in", None))
        if in_dual != _in_printed_set(Lr, W, y):
            return printed_holds(False, f"y = {[str(a) for a in y]}: in K_U^* {in_dual}, in the printed set "
                                        f"{not in_dual}", {"y": y, "in_dual_cone": in_dual})
    return printed_holds(True, "", {"L": Lr, "W": W})


#: E4's cone: K_U = cone(e1, -e1, e2, e3) in R^3 (L = span e1, W = {e2, e3})
FIGURE_3_WITNESS = {"U": [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1]], "d": 3, "shape": "lines"}


def split_dual_evidence() -> Outcome:
    """As printed, {y : A y = 0, y^T w_j > 0} is not K_U^*: for K_U = cone(e1, -e1, e2, e3) in R^3 (L = span e1,
    W = {e2, e3}, A = [1 0 0]) the points y = 0 and y = e2 are in K_U^* (checked) but not in the printed set
    (e2^T w_2 = 0); the printed set is relint K_U^*."""
    U = FIGURE_3_WITNESS["U"]
    K = Cone(U)
    L, W = K.split()
    Lr, Wf = _split(K)
    ys = ([0, 0, 0], [0, 1, 0])
    in_dual = [cert.check_dual_membership(U, y, ("in", None)) for y in ys]
    printed = [_in_printed_set(Lr, Wf, y) for y in ys]
    ok = all(in_dual) and not any(printed) and [list(v) for v in L] == [[1, 0, 0]]
    return Outcome(ok, "y = 0 and y = e2 lie in K_U^* but not in {y : Ay = 0, y^T w_j > 0}",
                   {"U": U, "L": L, "W": W, "points": ys, "in_dual_cone": in_dual, "in_printed_set": printed})


@checks("chiral-domain/section-2/figure-3", source("Figure 3 and the text before it"), "figure", generate=gen_cone,
        erratum=Erratum(corrected="K_U^* = {y : A y = 0, y^T w_j >= 0}; {y : A y = 0, y^T w_j > 0} is relint K_U^* "
                                  "(for w_j not in L), which is what Remark 1 and the later theorems use.",
                        errata_id="E4 seed 000 §2 (Fig. 3 text): K_U^* printed with a strict inequality", kind="typo",
                        printed_check=figure_3_printed, witness=FIGURE_3_WITNESS, evidence=split_dual_evidence))
def check_split_dual_corrected(inst) -> Outcome:
    """If K_U = L + K_W with K_W = cone(w_1..w_p) pointed and L^perp = ker A, then K_U^* = L^perp ∩ K_W^* = {y : A y =
    0, y^T w_j >= 0}; the strict version is relint K_U^*.

    Corrected Fig. 3 statement: with K_U = L + K_W (Cone.split), K_U^* = {y : A y = 0, y^T w_j >= 0} (A the
    rows of a basis of L), and {y : A y = 0, y^T w_j > 0} = relint K_U^*.  Checked as equality of cones
    (L^perp ∩ K_W^* is the dual of cone(W ∪ L ∪ -L)) and pointwise on samples for the relative interior."""
    U, d = inst["U"], inst["d"]
    K = Cone(U)
    L, _ = K.split()
    Lr, W = _split(K)
    M = Cone(W + Lr + [[-a for a in v] for v in Lr], ambient=d)
    for g in M.dual().generators:  # L^perp ∩ K_W^* ⊆ K_U^*
        if not cert.check_dual_membership(U, g, ("in", None)):
            return Outcome(False, f"{g} in L^perp ∩ K_W^* but not in K_U^*", {"g": g})
    for g in K.dual().generators:  # K_U^* ⊆ L^perp ∩ K_W^*
        g = [to_fraction(a) for a in g]
        if any(_dot(r, g) != 0 for r in Lr) or any(_dot(w, g) < 0 for w in W):
            return Outcome(False, f"{g} in K_U^* but not in L^perp ∩ K_W^*", {"g": g})
    for y in _samples(K, U, d):
        if _in_printed_set(Lr, W, y) != K.dual_relative_interior_contains(y).member:
            return Outcome(False, f"y = {y}: strict set != relint K_U^*", {"y": y})
    return Outcome(True, f"dim L = {len(L)}, |W| = {len(W)}", {"L": L, "W": W})


# ---------------------------------------------------------------------------------------------------------------
# Remark 1
# ---------------------------------------------------------------------------------------------------------------

@checks("chiral-domain/remark-1", source("Remark 1"), "remark", generate=gen_cone, directions={"only_if": 7})
def check_remark1(inst) -> Outcome:
    """The optimum of max{eps : A y = 0, eps <= 1, y^T w_j >= eps} is positive iff int K_U^* != {}, with int read as the
    relative interior and the split K_U = L + K_W taken with no w_j in L (topologically it holds iff K_U is pointed; see
    remark1_readings).

    Remark 1 under the relative-interior reading (the seed's "int"): with the split of Cone.split
    (w_j not in L) the LP optimum is positive iff relint K_U^* != {}; the LP answer is re-checked and its y is
    a checked point of relint K_U^*.  Under this reading both sides always hold (relint of a cone is never
    empty), so every instance exercises "only if" and the "if" direction has nothing to refute (its
    contrapositive needs an empty relative interior); remark1_readings has the split outside the reading (w_j in
    L, value 0).  The topological reading, which our statement says holds iff K_U is pointed, is part of the
    verdict: int K_U^* != {} (a certified interior point) exactly when K_U is pointed."""
    K = Cone(inst["U"])
    L, W = K.split()
    r = K.remark1()
    if not cert.check_remark1([list(v) for v in L], [list(w) for w in W], r):
        return Outcome(False, "the LP answer does not check", {"result": r})
    in_relint = K.dual_relative_interior_contains(r.y).member
    topo = K.dual_interior_point() is not None
    topological_reading = (r.value > 0) == topo
    return iff(r.value > 0, in_relint, f"value {r.value}; LP point in relint K^*: {in_relint}",
               {"value": r.value, "y": r.y, "pointed": K.is_pointed, "topological_reading_holds":
                topological_reading}, extra=topological_reading == K.is_pointed)


def remark1_readings() -> dict:
    """Instances where the readings differ.  (a) K = cone(e1, -e1, e2): value 1, relint K^* = {y1 = 0, y2 > 0},
    int K^* = {} (topological reading false).  (b) the admissible-looking split L = span(e1), W = {e1} of
    K = cone(e1, -e1): value 0 while relint K^* = span(e2) != {} (the reading needs w_j not in L)."""
    a = Cone([[1, 0], [-1, 0], [0, 1]])
    ra = a.remark1()
    rb = remark1_lp([[1, 0]], [[1, 0]])
    return {"a": {"value": ra.value, "relint_point": ra.y, "int_empty": a.dual_interior_point() is None},
            "b": {"value": rb.value, "mu": rb.mu, "z": rb.z,
                  "relint_nonempty": Cone([[1, 0], [-1, 0]]).dual_relative_interior_contains([0, 1]).member}}
