"""Seed 002 (Hartley & Mundy) Part I, §1:3: the camera model — (1.1)-(1.9), the hierarchy of camera models, their
degrees of freedom, and K, R, c of a finite camera.

Extraction garbles (not errata): the matrices of (1.2), (1.3), (1.4), (1.5), (1.7) and (1.8) are printed with their
blank (zero) entries dropped, e.g. (1.2) as ``[f 0; f 0; 0 1 0]`` — ragged rows that are no 3x4 matrix under any
alignment.  The text itself names the matrix of (1.2), "diag(f, f, 1)[I | 0]", and that is what is checked; each
other matrix is read with its blanks as zeros (for (1.3) the zero in the skew position: the printed first row
``f p_u 0`` has three entries for four columns).  "[I | 0]^T represents a matrix divided up into a 3 x 3 block ..."
has a stray transpose.  The hierarchy's "Pinhole camera ... calibration matrix of the form (1.4)" means the K of
(1.4)-(1.5).  "Using the QR decomposition" is the RQ decomposition (triangular factor on the left).

Errata: (1.3)'s middle vector misses the factor z on the principal point (E60); the finite camera's
"M = K R, R a rotation, K with positive diagonal" needs det M > 0, i.e. the decomposition of -P when det M < 0
(E61).
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ... import generate as gen
from ...estimation import camera_model as cm
from ...estimation.kr import kr_decomposition
from ...floating import kr as fkr
from ...geometry import Camera
from ...numbers import Matrix, Vector, identity, projectively_equal, sign
from .._shapes import unmet
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from . import _cameras as cams

SEC = "§1:3"


def _src(number: str) -> Source:
    return Source("002", SEC, number)


def _nonzero_rational(src, height=9, positive=False):
    while True:
        q = gen.rational(src, height)
        if q != 0 and (not positive or q > 0):
            return q


def _point3(src, height=9, z_nonzero=True):
    while True:
        x = Vector([gen.rational(src, height) for _ in range(3)])
        if not z_nonzero or x[2] != 0:
            return x


# =================================================================================================================
# (1.1)-(1.3): central projection
# =================================================================================================================

def gen_projection(src) -> dict:
    """f != 0 of either sign, a principal point, and a point x with z of either sign (behind the centre too);
    z = 0 (the plane of the centre, where (1.1) is undefined) in about one draw in eight."""
    x = _point3(src)
    if src.integer(0, 7) == 0:
        x = Vector([x[0], x[1], 0])
    return {"f": _nonzero_rational(src), "p": Vector([gen.rational(src), gen.rational(src)]), "x": x,
            "t": src.choice(SCALES_NONZERO)}


SCALES_NONZERO = (1, 1, 2, -1, fmpq(1, 3), -5)


def _z_nonzero(inst) -> bool:
    return inst["x"][2] != 0


@checks("hartley-mundy/equation-1.1", _src("(1.1)"), "text claim", generate=gen_projection, default_instances=20,
        hypothesis=_z_nonzero)
def check_equation_1_1(inst) -> Outcome:
    """The line from the centre (the origin) through x = (x, y, z) meets the focal plane z = f at (f x/z, f y/z, f)
    (similar triangles); dropping the last coordinate gives the central projection (x, y, z) -> (f x/z, f y/z).

    The intersection lambda x of the line with the plane z = f (lambda from the plane equation) lies on the line
    (rank [x; q] = 1) and on the plane (q_3 = f), and its first two coordinates are (1.1)."""
    f, x = inst["f"], inst["x"]
    q = cm.focal_plane_intersection(f, x)
    on_line = Matrix.from_rows([x, q]).rank() == 1
    ok = on_line and q[2] == f and Vector([q[0], q[1]]) == cm.basic_pinhole(f, x)
    return Outcome(ok, "" if ok else f"intersection {q} vs (1.1) {cm.basic_pinhole(f, x)}", {"image": q})


@checks("hartley-mundy/equation-1.2", _src("(1.2)"), "text claim", generate=gen_projection, default_instances=20,
        hypothesis=_z_nonzero)
def check_equation_1_2(inst) -> Outcome:
    """In homogeneous coordinates central projection is linear: (x, y, z, 1) -> (f x, f y, z) = diag(f, f, 1) [I | 0]
    (x, y, z, 1)^T, whose dehomogenisation is (1.1); u = diag(f, f, 1)[I | 0] x for every homogeneous x.

    ``diag(f, f, 1) [I | 0]`` (the text's own form of the garbled printed matrix) maps (x, y, z, 1) to exactly
    (f x, f y, z), dehomogenises to (1.1), and maps the homogeneous t (x, y, z, 1) to the same image point."""
    f, x, t = inst["f"], inst["x"], inst["t"]
    D = Matrix([[f, 0, 0], [0, f, 0], [0, 0, 1]])
    Pm = cm.basic_pinhole_matrix(f)
    xh = Vector(list(x) + [1])
    u = Pm @ xh
    ok = Pm == D @ Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    ok = ok and u == Vector([f * x[0], f * x[1], x[2]])
    ok = ok and Vector([u[0] / u[2], u[1] / u[2]]) == cm.basic_pinhole(f, x)
    ok = ok and projectively_equal(Pm @ (xh * t), u)
    return Outcome(ok, "" if ok else f"image {u}", {"u": u, "printed_rows_read_literally": _printed_12(f, xh)})


def _printed_12(f, xh) -> dict:
    """The extraction's rows [f 0; f 0; 0 1 0] padded with zeros to 3x4, left- and right-aligned, and their
    images of x (neither is (f x, f y, z): the dropped entries are blanks of the original, read as zeros at the
    positions that diag(f, f, 1)[I | 0] names)."""
    rows = ([f, 0], [f, 0], [0, 1, 0])
    left = Matrix([list(r) + [0] * (4 - len(r)) for r in rows])
    right = Matrix([[0] * (4 - len(r)) + list(r) for r in rows])
    return {"left_aligned_image": left @ xh, "right_aligned_image": right @ xh}


def _printed_13(inst) -> Outcome:
    """(x, y, z, 1)^T -> (f x + p_u, f y + p_v, z)^T = [f p_u 0; f p_v 0; 1 0] (x, y, z, 1)^T (1.3)

    (1.3) as printed: the middle vector (f x + p_u, f y + p_v, z) equals the matrix times (x, y, z, 1),
    projectively, and dehomogenises to (f x/z + p_u, f y/z + p_v)."""
    f, p, x = inst["f"], inst["p"], inst["x"]
    if x[2] == 0:
        return unmet("z = 0: (1.3) is undefined there")
    printed = Vector([f * x[0] + p[0], f * x[1] + p[1], x[2]])
    matrix_image = cm.principal_offset_matrix(f, p[0], p[1]) @ Vector(list(x) + [1])
    inhom = Vector([printed[0] / printed[2], printed[1] / printed[2]])
    ok = projectively_equal(printed, matrix_image) and inhom == cm.principal_offset(f, p[0], p[1], x)
    return Outcome(ok, "" if ok else f"printed (f x + p_u, f y + p_v, z) = {printed} is not the matrix image "
                                     f"{matrix_image}; it dehomogenises to {inhom}, (1.3) gives "
                                     f"{cm.principal_offset(f, p[0], p[1], x)}",
                   {"printed_vector": printed, "matrix_image": matrix_image})


@checks("hartley-mundy/equation-1.3", _src("(1.3)"), "text claim", generate=gen_projection, default_instances=20,
        hypothesis=_z_nonzero,
        erratum=Erratum(corrected="(x, y, z, 1)^T -> (f x + z p_u, f y + z p_v, z)^T = [[f, 0, p_u, 0], [0, f, p_v, "
                                  "0], [0, 0, 1, 0]] (x, y, z, 1)^T",
                        errata_id="E60 seed 002 (1.3)", kind="typo", printed_check=_printed_13,
                        witness={"f": fmpq(2), "p": Vector([3, 5]), "x": Vector([1, 1, 2]), "t": 1}))
def check_equation_1_3(inst) -> Outcome:
    """With principal point offset, (x, y, z) -> (f x/z + p_u, f y/z + p_v); homogeneously (x, y, z, 1) -> (f x + z p_u,
    f y + z p_v, z) = [[f, 0, p_u, 0], [0, f, p_v, 0], [0, 0, 1, 0]] (x, y, z, 1)^T.

    Corrected (1.3): the matrix maps (x, y, z, 1) to exactly (f x + z p_u, f y + z p_v, z), which
    dehomogenises to the inhomogeneous map (f x/z + p_u, f y/z + p_v)."""
    f, p, x = inst["f"], inst["p"], inst["x"]
    u = cm.principal_offset_matrix(f, p[0], p[1]) @ Vector(list(x) + [1])
    ok = u == Vector([f * x[0] + x[2] * p[0], f * x[1] + x[2] * p[1], x[2]])
    ok = ok and Vector([u[0] / u[2], u[1] / u[2]]) == cm.principal_offset(f, p[0], p[1], x)
    return Outcome(ok, "" if ok else f"matrix image {u}", {"u": u})


# =================================================================================================================
# rotation and translation, (1.4)-(1.6)
# =================================================================================================================

def gen_pinhole(src) -> dict:
    """Pinhole parameters (f != 0 of either sign, principal point, Cayley rotation parameters w, centre c), a
    world point x (any side of the camera) and a scale of the camera matrix of either sign."""
    return {"f": _nonzero_rational(src, 7), "p": Vector([gen.rational(src, 7), gen.rational(src, 7)]),
            "w": gen.integer_vector(src, 3, 4, nonzero=False), "c": gen.integer_vector(src, 3, 6, nonzero=False),
            "x": gen.integer_vector(src, 3, 9, nonzero=False), "y": gen.integer_vector(src, 3, 9, nonzero=False),
            "lam": src.choice(cams.SCALES)}


@checks("hartley-mundy/section-1.3/world-to-camera", _src("camera rotation and translation"), "text claim",
        generate=gen_pinhole, default_instances=15)
def check_world_to_camera(inst) -> Outcome:
    """World and camera frames are related by x' = R (x - c) (R a rotation, c the centre), in homogeneous coordinates
    (x', 1) = [[R, -R c], [0, 1]] (x, 1); the change of frame is Euclidean (distances kept).
    """
    R, c, x, y = cm.cayley_rotation(inst["w"]), inst["c"], inst["x"], inst["y"]
    T = cm.world_to_camera(R, c)
    xp = R @ (x - c)
    yp = R @ (y - c)
    ok = R @ R.T == identity(3) and R.det() == 1
    ok = ok and T @ Vector(list(x) + [1]) == Vector(list(xp) + [1])
    ok = ok and (xp - yp).dot(xp - yp) == (x - y).dot(x - y)
    return Outcome(ok, "" if ok else "the homogeneous frame change disagrees with x' = R (x - c)", {"x_camera": xp})


@checks("hartley-mundy/equation-1.4", _src("(1.4)"), "text claim", generate=gen_pinhole, default_instances=15)
def check_equation_1_4(inst) -> Outcome:
    """Composing the frame change with (1.3): a world point x maps to K R [I | -c] (x, 1) with K = [[f, 0, p_u], [0, f,
    p_v], [0, 0, 1]], which is (1.3) applied to the camera coordinates R (x - c).

    The camera K R [I | -c] sends x to the (1.3) image of x' = R (x - c) (equality in P^2; x' with z' = 0 goes
    to the line at infinity, where (1.3) is undefined)."""
    f, p, c, x = inst["f"], inst["p"], inst["c"], inst["x"]
    R = cm.cayley_rotation(inst["w"])
    P = cm.camera_from_krc(cm.pinhole_calibration(f, p[0], p[1]), R, c)
    u = P.matrix @ Vector(list(x) + [1])
    xp = R @ (x - c)
    if xp[2] == 0:
        ok = u[2] == 0 and not u.is_zero() if not xp.is_zero() else u.is_zero()
        return Outcome(ok, "" if ok else "a point on the principal plane is not sent to infinity", {"u": u})
    want = cm.principal_offset(f, p[0], p[1], xp)
    ok = projectively_equal(u, Vector(list(want) + [1]))
    return Outcome(ok, "" if ok else f"K R [I | -c] x = {u}, (1.3) of R (x - c) = {want}", {"u": u})


@checks("hartley-mundy/equation-1.5", _src("(1.5)"), "definition", generate=gen_pinhole, default_instances=10)
def check_equation_1_5(inst) -> Outcome:
    """With K = [[f, 0, p_u], [0, f, p_v], [0, 0, 1]] (1.5), the matrix of (1.3) is K [I | 0] and the mapping (1.4) is x
    -> K R [I | -c] x, i.e. K R [I | -c] = (K [I | 0]) [[R, -R c], [0, 1]].
    """
    f, p, c = inst["f"], inst["p"], inst["c"]
    R = cm.cayley_rotation(inst["w"])
    K = cm.pinhole_calibration(f, p[0], p[1])
    KI = K @ Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    ok = KI == cm.principal_offset_matrix(f, p[0], p[1])
    ok = ok and cm.camera_from_krc(K, R, c).matrix == KI @ cm.world_to_camera(R, c)
    return Outcome(ok, "" if ok else f"K = {K}", {"K": K})


def _dof_check(model: str, expected: int, point: dict) -> Outcome:
    d = cm.tangent_dimension(model, point)
    ok = d["dimension"] == expected == d["parameters"] - (model in ("finite", "general"))
    return Outcome(ok, "" if ok else f"{model}: tangent dimension {d['dimension']}, expected {expected}",
                   {k: v for k, v in d.items() if k != "camera"})


@checks("hartley-mundy/equation-1.6", _src("(1.5)-(1.6)"), "text claim", generate=gen_pinhole, default_instances=15)
def check_equation_1_6(inst) -> Outcome:
    """The pinhole camera u = K R [I | -c] x with K = [[f, 0, p_u], [0, f, p_v], [0, 0, 1]] (1.5) has 9 degrees of
    freedom: its parametrisation (f, p_u, p_v, R, c) has a 9-dimensional image in P^11; it is a pinhole camera of the
    hierarchy.

    The exact tangent dimension at the instance's parameters (rank [J | vec P] - 1 = 9, with J the Jacobian of
    the Cayley-parametrised map; rank 9 at one point and 9 parameters prove the count), and the camera
    lambda K R [I | -c] is classified as a pinhole camera (not calibrated: f = 1 and p = 0 are excluded then)."""
    f, p, w, c = inst["f"], inst["p"], inst["w"], inst["c"]
    point = {"f": f, "pu": p[0], "pv": p[1], "w1": w[0], "w2": w[1], "w3": w[2], "c1": c[0], "c2": c[1],
             "c3": c[2]}
    out = _dof_check("pinhole", 9, point)
    P = cm.camera_from_krc(cm.pinhole_calibration(f, p[0], p[1]), cm.cayley_rotation(w), c).scaled(inst["lam"])
    want = "calibrated" if (f * f == 1 and p.is_zero()) else "pinhole"
    cls = cm.camera_class(P)
    ok = out.ok and cls == want
    return Outcome(ok, out.detail or ("" if ok else f"class {cls}, expected {want}"), {**out.evidence, "class": cls})


def gen_ccd(src) -> dict:
    d = gen_pinhole(src)
    d.update(m=Vector([_nonzero_rational(src, 5, positive=True), _nonzero_rational(src, 5, positive=True)]),
             s=_nonzero_rational(src, 5))
    return d


@checks("hartley-mundy/equation-1.7", _src("(1.7)"), "text claim", generate=gen_ccd, default_instances=15)
def check_equation_1_7(inst) -> Outcome:
    """A CCD camera multiplies (1.5) on the left by diag(m_u, m_v, 1): K = [[k_u, 0, p_u], [0, k_v, p_v], [0, 0, 1]]
    with k_u = f m_u, k_v = f m_v (and the principal point in pixels); a CCD camera has 10 degrees of freedom and zero
    skew.
    """
    f, p, m, w, c = inst["f"], inst["p"], inst["m"], inst["w"], inst["c"]
    K = cm.ccd_calibration(f, m[0], m[1], p[0], p[1])
    ok = K == cm.calibration_matrix(f * m[0], f * m[1], m[0] * p[0], m[1] * p[1], 0)
    point = {"ku": f * m[0], "kv": f * m[1], "pu": K[0, 2], "pv": K[1, 2], "w1": w[0], "w2": w[1], "w3": w[2],
             "c1": c[0], "c2": c[1], "c3": c[2]}
    out = _dof_check("ccd", 10, point)
    P = cm.camera_from_krc(K, cm.cayley_rotation(w), c).scaled(inst["lam"])
    zs = cm.is_zero_skew(P)
    ok = ok and out.ok and zs and cm.is_pinhole(P) == (m[0] == m[1])
    return Outcome(ok, out.detail or ("" if ok else f"K = {K}, zero skew {zs}"), {**out.evidence, "K": K})


@checks("hartley-mundy/equation-1.8", _src("(1.8)"), "text claim", generate=gen_ccd, default_instances=15)
def check_equation_1_8(inst) -> Outcome:
    """A projective camera P = K R [I | -c] with K = [[k_u, s, p_u], [0, k_v, p_v], [0, 0, 1]] (skew s) has 11 degrees
    of freedom, the same number as a 3x4 matrix defined up to scale (12 - 1); for s != 0 it is not a zero-skew camera.
    """
    f, p, m, w, c, s = inst["f"], inst["p"], inst["m"], inst["w"], inst["c"], inst["s"]
    ku, kv = f * m[0], f * m[1]
    point = {"ku": ku, "kv": kv, "s": s, "pu": p[0], "pv": p[1], "w1": w[0], "w2": w[1], "w3": w[2],
             "c1": c[0], "c2": c[1], "c3": c[2]}
    out = _dof_check("projective", 11, point)
    P = cm.camera_from_krc(cm.calibration_matrix(ku, kv, p[0], p[1], s), cm.cayley_rotation(w), c)
    general = _dof_check("general", 11, {f"p{i + 1}{j + 1}": P.matrix[i, j] for i in range(3) for j in range(4)})
    cls = cm.camera_class(P.scaled(inst["lam"]))
    ok = out.ok and general.ok and cls == "finite"
    return Outcome(ok, out.detail or general.detail or ("" if ok else f"class {cls}"),
                   {**out.evidence, "general_3x4_dimension": general.evidence["dimension"], "class": cls})


# =================================================================================================================
# finite cameras: K, R, c
# =================================================================================================================

def gen_finite_camera(src) -> dict:
    """A random finite camera, det M of either sign (a third of them built as K R [I | -c] times a negative
    scale)."""
    if src.integer(0, 2) == 0:
        d = gen_ccd(src)
        K = cm.calibration_matrix(d["f"] * d["m"][0], d["f"] * d["m"][1], d["p"][0], d["p"][1], d["s"])
        P = cm.camera_from_krc(K, cm.cayley_rotation(d["w"]), d["c"]).scaled(-abs(fmpq(d["lam"])))
        return {"P": P, "symbolic": src.integer(0, 3) == 0}
    return {"P": gen.camera(src, 6, det_sign=src.choice((1, -1))), "symbolic": src.integer(0, 3) == 0}


def _printed_finite_kr(inst) -> Outcome:
    """The camera matrix P may be written in the form P = [M | -M c] where c is the camera centre and M is
    non-singular.  Using the QR decomposition M can be decomposed as M = K R, where R is a rotation and K is an upper
    triangular matrix with positive diagonal entries.

    As printed: M = K R with R a rotation (det +1) and K upper triangular with positive diagonal.  Such a
    product has det = det K det R > 0, so it exists iff det M > 0 (for det M > 0 the exact decomposition exists:
    see the corrected check)."""
    d = inst["P"].det_G
    ok = d > 0
    return Outcome(ok, "" if ok else f"det M = {d} < 0, but det(K R) = det K > 0 for every such K and rotation R",
                   {"det_M": d})


@checks("hartley-mundy/section-1.3/finite-camera-kr", _src("Finite Projective Camera"), "definition",
        generate=gen_finite_camera, default_instances=15, float_check=lambda inst: float_finite_kr(inst),
        erratum=Erratum(
            corrected="M = lambda K R with lambda = sign(det M) sqrt((M M^T)_33), i.e. M = K R holds for one of the "
                      "representatives P, -P of the camera (the one with det M > 0)",
            errata_id="E61 seed 002 §1:3 finite camera", kind="reading", printed_check=_printed_finite_kr,
            witness=lambda: {"P": Camera([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0]]), "symbolic": False}))
def check_finite_camera_kr(inst) -> Outcome:
    """A finite camera P = [M | -M c] (M non-singular, c its centre) decomposes as P = lambda K R [I | -c] with K upper
    triangular with positive diagonal (K_33 = 1), R a rotation and lambda = sign(det M) sqrt((M M^T)_33): for det M < 0
    it is the decomposition of -P, the same camera.

    The exact decomposition (:func:`exactchiral.estimation.kr.kr_decomposition`): its rational certificate
    (``U D^{-1} U^T = M M^T / a33``, rows of R orthonormal, ``det R = +1``), ``P = [M | -M c]`` with c the
    camera centre (``P (c; 1) = 0``), the sign ``sigma = sign(det M)``; on a third of the instances also the sympy
    check of ``lambda K R = M``, ``R R^T = I``, ``det R = 1`` in Q(sqrt d1, sqrt d2, sqrt a33)."""
    P = inst["P"]
    d = kr_decomposition(P)
    ok = d.certificate_holds() and d.camera_matches(P) and (P.matrix @ Vector(list(d.c) + [1])).is_zero()
    ok = ok and d.sigma == sign(P.det_G)
    ev = d.to_json()
    if inst.get("symbolic"):
        sym = d.symbolic_check()
        ev["symbolic"] = sym
        ok = ok and all(sym.values())
    return Outcome(ok, "" if ok else f"decomposition failed: {ev}", ev)


def float_finite_kr(inst) -> FloatOutcome:
    """numpy RQ (:mod:`exactchiral.floating.kr`) against the exact K, the principal point and lambda^2."""
    P = inst["P"]
    d = kr_decomposition(P)
    K, R, c, lam = fkr.kr_decomposition(P.to_numpy())
    exact_K = np.array([[float(np.sqrt(float(d.d1))), float(d.b12) / float(np.sqrt(float(d.d2))), float(d.p[0])],
                        [0, float(np.sqrt(float(d.d2))), float(d.p[1])], [0, 0, 1]])
    err = float(np.max(np.abs(K - exact_K)) / max(1.0, np.max(np.abs(exact_K))))
    agree = err < 1e-9 and abs(lam * lam - float(d.a33)) < 1e-9 * float(d.a33) and np.sign(lam) == d.sigma
    agree = agree and abs(np.linalg.det(R) - 1) < 1e-12
    return FloatOutcome(bool(agree), f"relative K error {err:.2e}, lambda {lam!r} vs sign {d.sigma}")


def gen_general_camera(src) -> dict:
    P = cams.camera(src)
    return {"P": P, "x": cams.point(src, P, P, src.choice(("finite", "infinity", "behind")))[0],
            "lam": src.choice(cams.SCALES)}


@checks("hartley-mundy/equation-1.9", _src("(1.9)"), "definition", generate=gen_general_camera, default_instances=20)
def check_equation_1_9(inst) -> Outcome:
    """A general projective camera is a 3x4 matrix P of rank 3 acting by u = P x, defined up to a nonzero factor; its
    centre (the 1-dimensional kernel) is at infinity iff the left 3x3 block M is singular, and the cameras with a finite
    centre are exactly the P = [M | -M c], M non-singular, c the centre.

    lambda P gives the same image points (projectively); the kernel of P is 1-dimensional and spanned by the
    Cramer centre, whose c_4 = det M, so the centre is at infinity iff det M = 0; for det M != 0,
    P = [M | -M c] with c the normalised centre."""
    P, x, lam = inst["P"], inst["x"], inst["lam"]
    ok = projectively_equal(P.matrix @ x, (P.matrix * lam) @ x)
    ker = P.matrix.nullspace()
    C = P.cramer_center
    ok = ok and len(ker) == 1 and projectively_equal(ker[0], C) and C[3] == P.det_G
    ok = ok and cm.is_general_projective(P.matrix) and cm.is_finite_camera(P) == (C[3] != 0)
    if P.is_finite:
        c = P.center_affine
        ok = ok and P.matrix.col(3) == -(P.G @ c)
    return Outcome(ok, "" if ok else "the kernel / finiteness / [M | -M c] form disagree", {"centre": C})


# =================================================================================================================
# the hierarchy
# =================================================================================================================

LEVELS = cm.HIERARCHY


def gen_hierarchy(src) -> dict:
    """A camera built at one level of the hierarchy, strictly (the parameters that would put it one level down
    are nonzero / unequal), multiplied by a scale of either sign."""
    level = src.choice(LEVELS)
    lam = src.choice(cams.SCALES)
    if level == "general projective":
        return {"P": cams.camera_at_infinity(src).scaled(lam), "level": level}
    w, c = gen.integer_vector(src, 3, 4, nonzero=False), gen.integer_vector(src, 3, 6, nonzero=False)
    R = cm.cayley_rotation(w)
    k = _nonzero_rational(src, 6, positive=True)
    p = Vector([gen.rational(src, 5), gen.rational(src, 5)])
    if level == "calibrated":
        K = identity(3)
    elif level == "pinhole":
        if k == 1 and p.is_zero():
            k = fmpq(2)
        K = cm.pinhole_calibration(k, p[0], p[1])
    else:
        k2 = _nonzero_rational(src, 6, positive=True)
        if k2 == k:
            k2 = k + 1
        s = _nonzero_rational(src, 4) if level == "finite" else 0
        K = cm.calibration_matrix(k, k2, p[0], p[1], s)
    return {"P": cm.camera_from_krc(K, R, c).scaled(lam), "level": level}


@checks("hartley-mundy/section-1.3/hierarchy", _src("the hierarchy of camera models"), "definition",
        generate=gen_hierarchy, default_instances=25)
def check_hierarchy(inst) -> Outcome:
    """General projective (rank 3) ⊃ finite (M non-singular) ⊃ zero-skew (K of form (1.7)) ⊃ pinhole (zero skew, k_u =
    k_v) ⊃ calibrated (P = [R | -R c], K = I), each a property of the camera up to scale.

    The exact predicates (rational conditions on M M^T) put the camera exactly at the level it was built at,
    each finer predicate implies the coarser ones, and they agree with the exact KR decomposition
    (K_12 = 0 iff b12 = 0; k_u = k_v iff d1 = d2; K = I iff d1 = d2 = 1 and b12 = 0 and p = 0)."""
    P, level = inst["P"], inst["level"]
    preds = [cm.is_general_projective(P.matrix), cm.is_finite_camera(P), cm.is_zero_skew(P), cm.is_pinhole(P),
             cm.is_calibrated(P)]
    monotone = all(preds[i] or not preds[i + 1] for i in range(4))
    cls = cm.camera_class(P)
    ok = monotone and cls == level
    if P.is_finite:
        d = kr_decomposition(P)
        from_kr = [True, True, d.b12 == 0, d.b12 == 0 and d.d1 == d.d2,
                   d.b12 == 0 and d.d1 == 1 and d.d2 == 1 and d.p.is_zero()]
        ok = ok and from_kr == preds
    return Outcome(ok, "" if ok else f"built as {level}, classified {cls}, predicates {preds}",
                   {"class": cls, "predicates": preds})
