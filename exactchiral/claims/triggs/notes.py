"""Seed 001 (Triggs): Note 2 (transfer through a line, catalogue C21 / X7: why using only some of the transfer
equations fails), §11.1 C44 (the quadratic relation F e = 0 implies the cubic Det F = 0) and the coincident-centre
degeneracy X4 (§3, §4, §6).

Conventions of :class:`exactchiral.tensors.joint_image.JointImage`: ``F_{A_1 A_2}`` with ``x_1^T F x_2 = 0``,
``G_{A_1}^{A_2 A_3}`` (axis 0 image 1), ``e_i^{A_j}`` the image in camera j of centre i.  The transfer of Note 2 is
``x^{A_3}(x^{A_1}, l_{A_2}) ~ l_{A_2} G_{A_1}^{A_2 A_3} x^{A_1}``.
"""

from __future__ import annotations

from ...numbers import Matrix, Vector
from ...tensors.constraints import point_transfer_triggs, trilinear_triggs
from ...tensors.estimation import estimate_fundamental
from ...tensors.joint_image import JointImage
from ...tensors.reconstruction_equations import basic_reconstruction_matrix, reconstruct
from .._shapes import Parts, checks_under, iff
from ..base import Erratum, Outcome, checks
from ._common import GOLDEN, _src, invertible, rig, vec, world_point

__all__ = ["transfer_through_line", "gen_note2", "check_transfer_through_line", "check_line_of_solutions",
           "check_epipolar_intersection", "check_det_f", "check_linear_f", "check_coincident_centres"]


def transfer_through_line(G, x1: Vector, l2: Vector) -> Vector:
    """Note 2: ``x^{A_3} ~ l_{A_2} G_{A_1}^{A_2 A_3} x^{A_1}`` (zero when l_2 is the epipolar line of x_1)."""
    return G.contract(x1, l2, None)


def _parallel(u: Vector, v: Vector) -> bool:
    return not u.is_zero() and not v.is_zero() and u.cross(v).is_zero()


def _on_line(src, line: Vector) -> Vector:
    while True:
        p = line.cross(vec(src))
        if not p.is_zero():
            return p


def _through(src, p: Vector) -> Vector:
    while True:
        l = p.cross(vec(src))
        if not l.is_zero():
            return l


def _generic_triple(inst) -> bool:
    """The hypothesis "three cameras with distinct, non-collinear centres" (the trifocal plane and lines exist)."""
    cams = inst["cameras"]
    return JointImage(cams).rank() == 4 and Matrix.from_rows([P.cramer_center for P in cams]).rank() == 3


# ---------------------------------------------------------------------------------------------------------------
# Note 2: transfer through a line (C21) and the line of 'solutions' (X7)
# ---------------------------------------------------------------------------------------------------------------

X2_KINDS = ("match", "on-epipolar-line", "random", "random")
L2_KINDS = ("random", "random", "through-epipole", "epipolar-line")


def gen_note2(src):
    """Three cameras (generic or rescaled), x1 = P_1 X, and x2 the true match, another point of the epipolar line of
    x1 in image 2, or a random point; a line l2 through x2 (random, through the image-2 epipole of camera 3, or the
    epipolar line of x1 itself)."""
    r = rig(src, 3, ["generic", "scaled"][src.integer(0, 1)])
    cams = r["cameras"]
    J = JointImage(cams)
    while True:  # x1 is not an epipole (X off the baselines of camera 1)
        X = world_point(src, cams)
        x1 = cams[0].matrix @ X
        if not (_parallel(x1, J.epipole(1, 0)) or _parallel(x1, J.epipole(2, 0))):
            break
    ep2 = J.fundamental(0, 1).T @ x1  # the epipolar line of x1 in image 2: x1^T F x2 = 0
    kind = X2_KINDS[src.integer(0, len(X2_KINDS) - 1)]
    x2 = cams[1].matrix @ X if kind == "match" else _on_line(src, ep2) if kind == "on-epipolar-line" else vec(src)
    lkind = L2_KINDS[src.integer(0, len(L2_KINDS) - 1)]
    if lkind == "epipolar-line" and ep2.dot(x2) == 0:
        l2 = ep2
    elif lkind == "through-epipole" and not J.epipole(2, 1).cross(x2).is_zero():
        l2 = J.epipole(2, 1).cross(x2)
    else:
        lkind = "random"
        l2 = _through(src, x2)
    return {"cameras": cams, "kind": r["kind"], "X": X, "x1": x1, "x2": x2, "x2_kind": kind, "l2": l2,
            "l2_kind": lkind}


@checks_under("triggs/note-2/transfer-through-a-line", _src("Note 2", "C21"), "text claim", generate=gen_note2,
              hypothesis=_generic_triple, default_instances=24)
def check_transfer_through_line(inst) -> Outcome:
    """For fixed x^{A_1} and any line l_{A_2} there is a 'solution' x^{A_3}(x^{A_1}, l_{A_2}) ~ l_{A_2} G_{A_1}^{A_2
    A_3} x^{A_1}: the intersection of the image 3 epipolar line of x^{A_1} with the image 3 epipolar line of the
    intersection of l_{A_2} and the image 2 epipolar line of x^{A_1}, i.e. the transfer of the only point on l_{A_2}
    that could be a correct match.

    x3 = l2 G x1 is 0 exactly when l2 is the epipolar line of x1 in image 2 (then there is no intersection point);
    otherwise y = l2 x (epipolar line of x1) is the only point of l2 that could match x1, x3 lies on the epipolar
    line of x1 in image 3 and equals P_3 Y for the world point Y reconstructed from (x1, y) - the transfer of that
    candidate match - and, where the two image-3 epipolar lines are distinct, their intersection; if l2 passes
    through the true match, x3 is the true image P_3 X."""
    cams, x1, l2 = inst["cameras"], inst["x1"], inst["l2"]
    J = JointImage(cams)
    G = J.trifocal(0, 1, 2)
    x3 = transfer_through_line(G, x1, l2)
    ep2 = J.fundamental(0, 1).T @ x1
    parts = Parts({"x2_kind": inst["x2_kind"], "l2_kind": inst["l2_kind"]})
    degenerate = _parallel(l2, ep2)
    parts.add("x3 = 0 iff l2 is the epipolar line of x1", x3.is_zero() == degenerate)
    if degenerate:
        return parts.outcome()
    y = l2.cross(ep2)
    parts.add("x3 on the image-3 epipolar line of x1", x1.dot(J.fundamental(0, 2) @ x3) == 0)
    rec = reconstruct(cams[:2], [x1, y])
    parts.add("x3 = P_3 Y, the transfer of the candidate match y = l2 x (epipolar line of x1)",
              rec is not None and _parallel(x3, cams[2].matrix @ rec.X))
    m1, m2 = J.fundamental(0, 2).T @ x1, J.fundamental(1, 2).T @ y
    if not _parallel(m1, m2):
        parts.add("x3 is the intersection of the two image-3 epipolar lines", _parallel(x3, m1.cross(m2)))
    if l2.dot(cams[1].matrix @ inst["X"]) == 0:
        parts.add("l2 through the true match: x3 = P_3 X", _parallel(x3, cams[2].matrix @ inst["X"]))
    return parts.outcome()


@checks_under("triggs/note-2/line-of-solutions", _src("Note 2", "X7"), "text claim", generate=gen_note2,
              hypothesis=_generic_triple, default_instances=24, directions={"if": 6, "only_if": 6})
def check_line_of_solutions(inst) -> Outcome:
    """If x^{A_1} and x^{A_2} are not matching points, the transfer equations trace out an entire line of mutually
    inconsistent 'solutions' as [A_2 B_2] or C_2 vary; as l_{A_2} traces out the pencil of lines through x^{A_2} the
    'solutions' trace out the entire epipolar line of x^{A_1} in image 3; the line of 'solutions' collapses to a point
    only when x^{A_2} lies on the epipolar line of x^{A_1}.

    iff: x2 on the epipolar line of x1 <=> the transfers of the pencil through x2 (l = x2 x e_k, k = 1..3) span one
    point.  Otherwise they span exactly the epipolar line of x1 in image 3 (rank 2, all on it: the whole line), and
    the three point transfers eps_{C_2 A_2 B_2} x^{A_1} x^{A_2} G_{A_1}^{B_2 A_3} (C_2 = 0, 1, 2) are mutually
    inconsistent (rank 2); on the epipolar line they all give one point (rank 1), P_3 X for the true match."""
    cams, x1, x2 = inst["cameras"], inst["x1"], inst["x2"]
    J = JointImage(cams)
    G = J.trifocal(0, 1, 2)
    on_epi = x1.dot(J.fundamental(0, 1) @ x2) == 0
    pencil = [x2.cross(Vector([1 if i == k else 0 for i in range(3)])) for k in range(3)]
    sols = [transfer_through_line(G, x1, l) for l in pencil if not l.is_zero()]
    sols = [s for s in sols if not s.is_zero()]
    span = Matrix.from_rows(sols).rank() if sols else 0
    ep3 = J.fundamental(0, 2).T @ x1
    out = iff(on_epi, span == 1, "x2 on the epipolar line of x1 vs the pencil's transfers collapse to a point",
              {"x2_kind": inst["x2_kind"], "span": span})
    parts = Parts()
    parts.add("every transfer lies on the image-3 epipolar line of x1", all(ep3.dot(s) == 0 for s in sols))
    C2 = [point_transfer_triggs(G, x1, x2, c) for c in range(3)]
    C2 = [v for v in C2 if not v.is_zero()]
    rank_c2 = Matrix.from_rows(C2).rank() if C2 else 0
    parts.add("the three C_2 transfers: rank 1 on the epipolar line, rank 2 (inconsistent) off it",
              rank_c2 == (1 if on_epi else 2))
    if inst["x2_kind"] == "match":
        parts.add("a true match transfers to P_3 X", all(_parallel(s, cams[2].matrix @ inst["X"]) for s in sols))
    if not parts.ok:
        return parts.outcome(direction=out.direction)
    out.evidence["c2_rank"] = rank_c2
    return out


# ---------------------------------------------------------------------------------------------------------------
# Note 2: the epipolar-intersection prediction (E123)
# ---------------------------------------------------------------------------------------------------------------

PRED_KINDS = ("match", "random", "random", "trifocal-lines", "epipole-1", "epipole-2", "one-on-trifocal-line")


def gen_prediction(src):
    """Three generic cameras and a pair (x1, x2): a true match, random points, both points on their trifocal lines
    (the images of the plane of the three centres), x1 the epipole e_3^{A_1} or x2 the epipole e_3^{A_2}, or only x1 on
    its trifocal line."""
    r = rig(src, 3, ["generic", "scaled"][src.integer(0, 1)])
    cams = r["cameras"]
    J = JointImage(cams)
    X = world_point(src, cams)
    kind = PRED_KINDS[src.integer(0, len(PRED_KINDS) - 1)]
    t1 = J.epipole(1, 0).cross(J.epipole(2, 0))  # trifocal line of image 1
    t2 = J.epipole(0, 1).cross(J.epipole(2, 1))
    x1, x2 = vec(src), vec(src)
    if kind == "match":
        x1, x2 = cams[0].matrix @ X, cams[1].matrix @ X
    elif kind == "trifocal-lines":
        x1, x2 = _on_line(src, t1), _on_line(src, t2)
    elif kind == "one-on-trifocal-line":
        x1 = _on_line(src, t1)
    elif kind == "epipole-1":
        x1 = J.epipole(2, 0)
    elif kind == "epipole-2":
        x2 = J.epipole(2, 1)
    return {"cameras": cams, "X": X, "x1": x1, "x2": x2, "kind": kind}


def _prediction(inst):
    cams = inst["cameras"]
    J = JointImage(cams)
    m1, m2 = J.fundamental(0, 2).T @ inst["x1"], J.fundamental(1, 2).T @ inst["x2"]
    return J, m1, m2, m1.cross(m2)


def printed_prediction(inst) -> Outcome:
    """Similarly, x^{A_3} could be predicted as the intersection of the epipolar lines of x^{A_1} and x^{A_2} in
    P^{A_3}.  This intersection always exists, ...

    As printed: 'x^{A_3} could be predicted as the intersection of the epipolar lines of x^{A_1} and x^{A_2} in
    P^{A_3}.  This intersection always exists' - ok iff the two epipolar lines are two distinct lines (their cross
    product, the intersection point, is not 0)."""
    _, m1, m2, p = _prediction(inst)
    return Outcome(not p.is_zero(), "the epipolar lines meet in one point" if not p.is_zero() else
                   f"the epipolar lines {m1} and {m2} of x1, x2 in image 3 " +
                   ("coincide" if not m1.is_zero() and not m2.is_zero() else "are not both defined (an epipole)") +
                   ": there is no intersection point", {"lines": [m1, m2]})


def witness_prediction() -> dict:
    """The golden rig X1 of the catalogue (Cramer centres (0, 0, 0, 1), (-1, -2, -3, 1), (-2, -1, 1, 1)), x1 = P_1 Y
    and x2 = P_2 Z for two points Y, Z of the plane of the three centres (their rays meet in that plane)."""
    from ...geometry import Camera

    cams = [Camera(Matrix(P)) for P in GOLDEN]
    plane = Matrix.from_rows([P.cramer_center for P in cams]).nullspace()[0]
    basis = Matrix.from_rows([plane]).nullspace()
    Y = basis[0] + basis[1]
    Z = basis[1] - basis[2] * 2
    return {"cameras": cams, "X": Y, "x1": cams[0].matrix @ Y, "x2": cams[1].matrix @ Z, "kind": "trifocal-lines"}


@checks_under("triggs/note-2/epipolar-intersection", _src("Note 2", "X7 (epipolar prediction)"), "text claim",
              generate=gen_prediction, hypothesis=_generic_triple, default_instances=28,
              directions={"if": 6, "only_if": 6},
              erratum=Erratum(
                  corrected="The intersection exists unless the two epipolar lines coincide or one is undefined: "
                            "exactly when x^{A_1} is the epipole e_3^{A_1}, x^{A_2} is the epipole e_3^{A_2}, or both "
                            "points lie on their trifocal lines (the images of the plane of the three centres: both "
                            "epipolar lines are then the trifocal line of image 3, cf. the breakdown of bilinear "
                            "transfer in the trifocal plane, §11.1).  Where it exists it is meaningful only for a "
                            "corresponding pair.",
                  errata_id="E123 seed 001 Note 2: the epipolar intersection does not always exist", kind="reading",
                  printed_check=printed_prediction, witness=witness_prediction))
def check_epipolar_intersection(inst) -> Outcome:
    """x^{A_3} could be predicted as the intersection of the epipolar lines of x^{A_1} and x^{A_2} in P^{A_3}; this
    intersection always exists, but it is not structurally meaningful if x^{A_1} and x^{A_2} do not correspond: it is
    dangerous to use only some of the available equations for transfer.

    Corrected, as an iff: the prediction (F_13^T x1) x (F_23^T x2) is 0 <=> x1 ~ e_3^{A_1}, or x2 ~ e_3^{A_2}, or
    both lie on their trifocal lines.  Where it exists it satisfies the two epipolar constraints used to build it;
    for a true match (off the trifocal plane) it is P_3 X; for a non-matching pair (x1^T F_12 x2 != 0) the triple
    (x1, x2, prediction) fails the image-1 trilinear constraint: the prediction is not structurally meaningful."""
    J, m1, m2, p = _prediction(inst)
    x1, x2 = inst["x1"], inst["x2"]
    t1 = J.epipole(1, 0).cross(J.epipole(2, 0))
    t2 = J.epipole(0, 1).cross(J.epipole(2, 1))
    fails = (_parallel(x1, J.epipole(2, 0)) or _parallel(x2, J.epipole(2, 1))
             or (t1.dot(x1) == 0 and t2.dot(x2) == 0))
    out = iff(p.is_zero(), fails, "no intersection vs an epipole or both points on the trifocal lines",
              {"kind": inst["kind"]})
    if p.is_zero() or not out.ok:
        return out
    parts = Parts()
    parts.add("the prediction satisfies the epipolar constraints 1-3 and 2-3",
              x1.dot(J.fundamental(0, 2) @ p) == 0 and x2.dot(J.fundamental(1, 2) @ p) == 0)
    matching = x1.dot(J.fundamental(0, 1) @ x2) == 0
    G = J.trifocal(0, 1, 2)
    if inst["kind"] == "match":
        parts.add("a true match: the prediction is P_3 X", _parallel(p, inst["cameras"][2].matrix @ inst["X"]))
    if not matching:
        parts.add("a non-matching pair: the predicted triple fails the trilinear constraint",
                  not trilinear_triggs(G, x1, x2, p).is_zero())
    if not parts.ok:
        return parts.outcome(direction=out.direction)
    return out


# ---------------------------------------------------------------------------------------------------------------
# §11.1 C44: F e = 0 implies Det F = 0
# ---------------------------------------------------------------------------------------------------------------

def gen_det_f(src):
    """A 3x3 matrix F with a nonzero kernel vector e: a fundamental matrix (of two cameras; e its epipole), or a
    random rank <= 2 matrix (a random matrix with one row replaced by a combination of the others), with e from
    its null space; also a random F (no kernel, in most draws) for the converse."""
    kind = ("fundamental", "rank-2", "rank-1", "random")[src.integer(0, 3)]
    if kind == "fundamental":
        cams = rig(src, 2, "generic")["cameras"]
        F = JointImage(cams).fundamental(0, 1)
    else:
        rows = [vec(src, 3, 6) for _ in range(3)]
        if kind == "rank-2":
            rows[2] = rows[0] * src.integer(-3, 3) + rows[1] * src.integer(-3, 3)
        elif kind == "rank-1":
            rows = [rows[0] * src.integer(-3, 3) for _ in range(3)]
        F = Matrix.from_rows(rows)
    null = F.nullspace()
    return {"F": F, "kind": kind, "e": null[0] if null else None}


def _has_kernel(inst) -> bool:
    """The hypothesis: F e = 0 for a nonzero e."""
    return inst["e"] is not None


@checks_under("triggs/section-11.1/det-f", _src("§11.1", "C44"), "text claim", generate=gen_det_f,
              hypothesis=_has_kernel, default_instances=20, proof="triggs_section_11_1_det_f", expected="proved")
def check_det_f(inst) -> Outcome:
    """The quadratic epipolar relation F_{A_1 A_2} e_1^{A_2} = 0 (e != 0) implies the cubic constraint Det(F) = 0.

    On the instance: F e = 0 with e != 0, and det F = 0 (with adj(F) F = det(F) I, the identity of the proof); the
    relation F e is bilinear in (F, e) (degree 2) and det F cubic in F."""
    F, e = inst["F"], inst["e"]
    adj = Matrix([[(-1) ** (i + j) * Matrix([[F[r, c] for c in range(3) if c != i] for r in range(3) if r != j]).det()
                   for j in range(3)] for i in range(3)])
    I3 = Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    ok = (F @ e).is_zero() and not e.is_zero() and F.det() == 0 and adj @ F == I3 * F.det()
    return Outcome(ok, "" if ok else f"F e = {F @ e}, det F = {F.det()}", {"kind": inst["kind"], "det": F.det()})


def gen_linear_f(src):
    """Two generic cameras and 8 point pairs: exact matches, or random (inconsistent, e.g. noisy) pairs."""
    cams = rig(src, 2, "generic")["cameras"]
    exact = src.boolean()
    pairs = []
    while len(pairs) < 8:
        if exact:
            X = world_point(src, cams)
            pairs.append((cams[0].matrix @ X, cams[1].matrix @ X))
        else:
            pairs.append((vec(src), vec(src)))
    return {"cameras": cams, "pairs": pairs, "exact": exact}


def _determined(inst) -> bool:
    """The hypothesis: the 8 pairs determine F up to scale (the design matrix has rank 8)."""
    from ...tensors.estimation import design_fundamental

    return design_fundamental(inst["pairs"]).rank() == 8


@checks_under("triggs/section-11.1/linear-f", _src("§11.1", "C44 (linear estimation)"), "text claim",
              generate=gen_linear_f, hypothesis=_determined, default_instances=12, directions={"if": 3, "only_if": 3})
def check_linear_f(inst) -> Outcome:
    """Even for a single fundamental matrix there is a nonlinear constraint (Det F = 0, implied by F e = 0) that can not
    be expressed within the linear framework: a linear estimate of F need not satisfy it.

    iff, for 8 pairs determining F linearly (rank-8 design): the pairs are consistent (exact matches of two
    cameras) <=> the linear estimate has det F = 0 (and then an epipole e != 0 with F e = 0, the true one); for
    random pairs the unique linear solution has det F != 0: no epipole exists, the cubic constraint is violated."""
    F = estimate_fundamental(inst["pairs"]).tensor
    true = JointImage(inst["cameras"]).fundamental(0, 1)
    out = iff(inst["exact"], F.det() == 0, "consistent pairs vs Det F = 0", {"det": F.det()})
    if out.ok and inst["exact"]:
        from ...tensors import convert_fundamental

        Fh = convert_fundamental(true, "triggs", "hartley-mundy")
        good = Matrix.from_rows([Vector(F.entries()), Vector(Fh.entries())]).rank() == 1 and len(F.nullspace()) == 1
        if not good:
            return Outcome(False, "the linear F is not the true one", out.evidence, direction=out.direction)
    if out.ok and not inst["exact"] and F.nullspace():
        return Outcome(False, "det F != 0 but a kernel vector exists", out.evidence, direction=out.direction)
    return out


# ---------------------------------------------------------------------------------------------------------------
# X4: coincident centres
# ---------------------------------------------------------------------------------------------------------------

def gen_coincident(src):
    """m = 2, 3 or 4 cameras with one common centre (P_k = M_k P_1 with M_k invertible, or drawn from the centre),
    and a world point X (no centre)."""
    m = src.integer(2, 4)
    if src.boolean():
        r = rig(src, m, "same-centre")
        cams = r["cameras"]
    else:
        P1 = rig(src, 1, "generic")["cameras"][0]
        cams = [P1] + [type(P1)(invertible(src) @ P1.matrix) for _ in range(m - 1)]
    return {"cameras": cams, "X": world_point(src, cams), "m": m}


@checks("triggs/section-3/coincident-centres", _src("§3, §4, §6", "X4"), "text claim", generate=gen_coincident,
        default_instances=12)
def check_coincident_centres(inst) -> Outcome:
    """When the centres of projection coincide (P_2 = M P_1) the joint projection has rank 3: the joint image is not
    4-dimensional and the reconstruction is not unique; every 4x4 minor of the joint projection vanishes, so the
    Grassmannian I, the fundamental matrices and all the epipoles (and the trilinear and quadrilinear tensors) are
    identically zero.

    rank P^alpha = 3; every component of I vanishes, hence F_ij, e_i^{A_j}, G (m >= 3) and H (m = 4); the basic
    reconstruction system of the images of X has a null space of dimension >= 2 containing (c; 0, .., 0) with c the
    common centre (X + t c gives the same images: not unique), and the images are related by the homographies
    x_k ~ M_k x_1 (M_k solved from P_k = M_k P_1)."""
    cams, X = inst["cameras"], inst["X"]
    J = JointImage(cams)
    m = len(cams)
    parts = Parts({"m": m})
    parts.add("rank P^alpha = 3", J.rank() == 3)
    parts.add("I = 0", J.I.is_zero())
    parts.add("every F_ij = 0 and every epipole = 0",
              all(J.fundamental(i, j).is_zero() and J.epipole(i, j).is_zero() for i in range(m) for j in range(m)
                  if i != j))
    if m >= 3:
        parts.add("the trilinear tensors vanish", J.trifocal(0, 1, 2).is_zero() and J.trifocal(1, 0, 2).is_zero())
    if m == 4:
        parts.add("the quadrilinear tensor vanishes", J.quadrifocal(0, 1, 2, 3).is_zero())
    xs = [P.matrix @ X for P in cams]
    B = basic_reconstruction_matrix(cams, xs)
    null = B.nullspace()
    c = cams[0].cramer_center
    parts.add("reconstruction not unique: null space of dimension >= 2 containing (c; 0)",
              len(null) >= 2 and Matrix.from_rows(null + [Vector(list(c) + [0] * m)]).rank() == len(null))
    P1 = cams[0].matrix
    for k in range(1, m):
        # P_k = M_k P_1: solve on three columns where P_1 is invertible (some 3 columns are, P_1 having rank 3)
        cols = next(cs for cs in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))
                    if Matrix([[P1[i, j] for j in cs] for i in range(3)]).det() != 0)
        A = Matrix([[P1[i, j] for j in cols] for i in range(3)])
        Bk = Matrix([[cams[k].matrix[i, j] for j in cols] for i in range(3)])
        M = Bk @ A.inverse()
        parts.add(f"P_{k + 1} = M P_1 and x_{k + 1} ~ M x_1", M @ P1 == cams[k].matrix and _parallel(xs[k], M @ xs[0]))
    return parts.outcome()
