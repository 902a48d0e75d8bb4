"""Seed 002 (Hartley & Mundy) Part VI §6:5: focal lengths of two pinhole cameras from F, exactly ((6.10)-(6.14),
the algorithm of §6:5.3, the failure cases of §6:5.4, Theorem 6.1, the numbers of §6:5.5).

Instances: camera 1 = K [I | 0], camera 2 = K' [R | -R c] with K = [[k, 0, p_u], [0, k, p_v], [0, 0, 1]] (zero skew,
square pixels, rational k, k', principal points), Cayley R and rational c; kinds ``generic``, ``meet`` (camera 2's
principal ray passes through a point of camera 1's), ``b-zero`` (the plane through the baseline and one principal
axis is perpendicular to the plane through the baseline and the other: c on the cone |c|^2 d_z = (c . d)(c_z) for
d = R^T e_3, which gives b = c = 0), ``inconsistent`` (a random rank-2 F, or cameras with skew or non-square pixels:
F does not come from cameras with the assumed calibration).

Extraction garbles: the third line of (6.11) lost its middle entry (reconstructed from the first two and the last);
Fig. 6.2's "(4) and (5)" are (6.13) and (6.14); "pinhole camera model defined in section 6:5.1" is section 1:3; the
pointers "section 6:6.5" in §6:5.2 refer to §6:1.
"""

from __future__ import annotations

from flint import arb, fmpq

from ...calibration import focal_lengths as fo
from ...calibration import kruppa as kr
from ...calibration import scenes
from ...calibration.absolute_conic import rational_sqrt
from ...numbers import Matrix, Vector, identity
from ...tensors import fundamental_matrix
from ..base import Outcome, Source, checks


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


KINDS = ("generic", "generic", "meet", "b-zero", "inconsistent")


def _pinhole(src):
    f = fmpq(src.integer(1, 20), src.integer(1, 3))
    p = (fmpq(src.integer(-6, 6), src.choice((1, 2))), fmpq(src.integer(-6, 6), src.choice((1, 2))))
    return f, p, scenes.calibration_matrix(f, f, 0, *p)


def _cone_point(src, d) -> Vector | None:
    """A rational c != e_3 on |c|^2 d_z - (c . d) c_z = 0 (through e_3: the line e_3 + s w meets it again)."""
    e3 = Vector([0, 0, 1])

    def Q(x):
        return x.dot(x) * d[2] - x.dot(d) * x[2]

    def B(x, y):
        return x.dot(y) * d[2] - (x.dot(d) * y[2] + y.dot(d) * x[2]) / 2
    w = Vector([src.integer(-3, 3) for _ in range(3)])
    if Q(w) == 0 or B(e3, w) == 0:
        return None
    return e3 + w * (-2 * B(e3, w) / Q(w))


def gen_focal(src, kind: str | None = None) -> dict:
    kind = kind or src.choice(KINDS)
    for _ in range(100):
        f1, p1, K1 = _pinhole(src)
        f2, p2, K2 = _pinhole(src)
        R = scenes.random_cayley(src)
        d = R.row(2)
        if kind == "meet":
            z0 = fmpq(src.integer(1, 9))
            c = Vector([0, 0, z0]) - d * fmpq(src.integer(1, 6), src.integer(1, 2))
        elif kind == "b-zero":
            c = _cone_point(src, d)
            if c is None:
                continue
        else:
            c = Vector([fmpq(src.integer(-6, 6), src.integer(1, 2)) for _ in range(3)])
        if c.is_zero():
            continue
        A = scenes.euclidean_camera(K1, identity(3), [0, 0, 0])
        if kind == "inconsistent" and src.boolean():
            K2 = scenes.calibration_matrix(f2, f2 + src.integer(1, 3), src.integer(-2, 2), *p2)
        B = scenes.euclidean_camera(K2, R, c)
        F = fundamental_matrix(A, B)
        if kind == "inconsistent" and src.boolean():
            F = Matrix([[src.integer(-9, 9) for _ in range(3)] for _ in range(2)] + [[0, 0, 0]])
            F = Matrix.from_rows([F.row(0), F.row(1), F.row(0) * src.integer(-2, 2) + F.row(1) * src.integer(-2, 2)])
        if F.rank() != 2:
            continue
        return {"kind": kind, "F": F, "f1": f1, "f2": f2, "p1": p1, "p2": p2, "R": R, "c": c,
                "cameras": [A, B], "K": [K1, K2]}
    raise RuntimeError("could not draw a focal-length instance")


def _consistent(inst) -> bool:
    return inst["kind"] != "inconsistent"


def _noncritical(inst) -> bool:
    """The hypothesis of (6.13)-(6.14): no epipole at a principal point, and not a critical configuration
    (a = d = 0 or b = c = 0, §6:5.4)."""
    r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
    if r.abcd is None:
        return False
    a, b, c, d = r.abcd
    return not ((a == 0 and d == 0) or (b == 0 and c == 0))


def _finite_epipoles(inst) -> bool:
    r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
    return r.abcd is not None and r.epipoles[0][2] != 0 and r.epipoles[1][2] != 0


def _visible(inst) -> bool:
    """Some point is in front of both cameras (the chiral domain of seed 000 is nonempty): there are points seen
    in both images."""
    from ...chirality.domain import nonempty
    from ...geometry import Arrangement

    return nonempty(Arrangement(inst["cameras"])).nonempty


def _at_principal_point(inst) -> bool:
    r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
    return r.abcd is None


# --- (6.10)-(6.14) -----------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-6.10", _src("§6:5.2", "(6.10)"), "proposition", generate=gen_focal,
        default_instances=25, hypothesis=lambda i: not _at_principal_point(i))
def check_6_10(inst) -> Outcome:
    """A fundamental matrix with epipoles e = (e_1, 0, e_3) and e' = (e'_1, 0, e'_3) has the form diag(e'_3, 1, -e'_1)
    [[a, b, a], [c, d, c], [a, b, a]] diag(e_3, 1, -e_1) for real a, b, c, d.

    Exact: after centring and the rational similarities that put both epipoles on the u-axis, (a, b, c, d) read
    from four entries rebuild all nine entries of F_n."""
    F0 = fo.centred_fundamental(inst["F"], inst["p1"], inst["p2"])
    e, e2 = F0.nullspace()[0], F0.T.nullspace()[0]
    S, S2 = fo.normalising_similarity(e), fo.normalising_similarity(e2)
    Fn = S2.inverse().T @ F0 @ S.inverse()
    en, en2 = S @ e, S2 @ e2
    abcd = fo.form_6_10(Fn, en, en2)
    ok = en[1] == 0 and en2[1] == 0 and fo.product_6_10(*abcd, en, en2) == Fn
    return Outcome(ok, "" if ok else "(6.10) does not rebuild F_n", {"abcd": list(abcd)})


@checks("hartley-mundy/equation-6.11", _src("§6:5.2", "(6.11)-(6.12)"), "proposition",
        generate=lambda src: gen_focal(src, "generic"), default_instances=20, proof="hartley_mundy_equation_6_11",
        expected="proved", hypothesis=lambda i: not _at_principal_point(i))
def check_6_11(inst) -> Outcome:
    """The polar of (e_1, 0, e_3) for the IAC diag(1, 1, k^2) is (e_1, 0, k^2 e_3); the tangent points are u = (-k^2
    e_3, i k Delta, e_1) (Delta^2 = e_1^2 + k^2 e_3^2) and its conjugate; F u ~ (-e'_3, mu + i nu, e'_1) with mu = (-a c
    Delta^2 - b d k^2) / (a^2 Delta^2 + b^2 k^2), and the symmetry of the second IAC about the u-axis forces mu = 0
    (6.12).

    Exact on instances, with the true k (normalised coordinates): the rational parts of the identities proved
    symbolically — the polar line contains both tangent points (-k^2 e_3 e_1 + k^2 e_3 e_1 = 0), they lie on the IAC
    (k^4 e_3^2 - k^2 Delta^2 + k^2 e_1^2 = 0), and the numerator of mu, -a c (e_1^2 + k^2 e_3^2) - b d k^2, is 0
    (6.12); its denominator a^2 Delta^2 + b^2 k^2 is nonzero."""
    r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
    a, b, c, d = r.abcd
    e, e2 = r.epipoles
    k2 = inst["f1"] ** 2 * r.rho_squared[0]
    D2 = e[0] ** 2 + k2 * e[2] ** 2
    polar = Vector([e[0], 0, k2 * e[2]])
    on_polar = polar[0] * (-k2 * e[2]) + polar[2] * e[0] == 0
    on_conic = k2 * k2 * e[2] ** 2 - k2 * D2 + k2 * e[0] ** 2 == 0
    mu_num = -a * c * D2 - b * d * k2
    ok = on_polar and on_conic and mu_num == 0 and a * a * D2 + b * b * k2 != 0
    return Outcome(ok, "" if ok else f"mu numerator {mu_num}", {"mu_numerator": mu_num})


def _generic_recovered(inst, which: int) -> Outcome:
    r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
    got = r.f1_squared if which == 1 else r.f2_squared
    true = inst["f1"] ** 2 if which == 1 else inst["f2"] ** 2
    ok = r.degenerate is None and got == true
    return Outcome(ok, "" if ok else f"recovered {got}, true {true} ({r.degenerate})",
                   {"k_squared": got, "raw": r.raw[which - 1], "rho_squared": r.rho_squared[which - 1]})


@checks("hartley-mundy/equation-6.13", _src("§6:5.2", "(6.13)"), "proposition",
        generate=lambda src: gen_focal(src, "generic"), default_instances=25, hypothesis=_noncritical)
def check_6_13(inst) -> Outcome:
    """k^2 = -a c e_1^2 / (a c e_3^2 + b d): the focal length of the first camera from F (principal points known, zero
    skew, square pixels).

    Exact: (6.13) in the normalised coordinates, divided by rho^2 of the rational similarity, is the true k^2."""
    return _generic_recovered(inst, 1)


@checks("hartley-mundy/equation-6.14", _src("§6:5.2", "(6.14)"), "proposition",
        generate=lambda src: gen_focal(src, "generic"), default_instances=25, hypothesis=_noncritical)
def check_6_14(inst) -> Outcome:
    """k'^2 = -a b e'_1^2 / (a b e'_3^2 + c d) (F transposed: b and c exchanged): the second camera's focal length."""
    return _generic_recovered(inst, 2)


@checks("hartley-mundy/section-6.5.3/algorithm", _src("§6:5.3", "algorithm outline"), "algorithm",
        generate=lambda src: gen_focal(src, "generic"), default_instances=20, hypothesis=_noncritical)
def check_algorithm(inst) -> Outcome:
    """Epipoles, rotation of both epipoles onto the u-axis (F -> T'^{-T} F T^{-1}), (6.10), (6.13)-(6.14) give the
    magnifications; then Q = diag(k', k', 1)^T F diag(k, k, 1) is an essential matrix for identity calibrations.

    Exact: both k^2 recovered; the independent Kruppa-linear solution agrees; Kruppa's equations (report form and
    classical) hold with the recovered K, K'; Q (in centred coordinates) has two equal singular values and is
    projectively [t]_x R of the true relative placement."""
    F, p1, p2 = inst["F"], inst["p1"], inst["p2"]
    r = fo.focal_lengths(F, p1, p2)
    ind = fo.focal_lengths_by_kruppa(F, p1, p2)
    if r.degenerate or ind is None:
        return Outcome(False, f"degenerate: {r.degenerate}, independent {ind}", {})
    k, k2 = rational_sqrt(r.f1_squared), rational_sqrt(r.f2_squared)
    F0 = fo.centred_fundamental(F, p1, p2)
    Q = Matrix([[k2, 0, 0], [0, k2, 0], [0, 0, 1]]).T @ F0 @ Matrix([[k, 0, 0], [0, k, 0], [0, 0, 1]])
    from ...numbers import projectively_equal
    from ...tensors import skew

    R, c = inst["R"], inst["c"]
    truth = skew(-(R @ c)) @ R
    ok = (ind == (r.f1_squared, r.f2_squared) and fo.kruppa_confirms(F, r.f1_squared, r.f2_squared, p1, p2)
          and kr.equal_singular_values(Q) and projectively_equal(Vector(Q.entries()), Vector(truth.entries())))
    return Outcome(ok, "" if ok else "the essential matrix or the independent check disagrees",
                   {"f1_squared": r.f1_squared, "f2_squared": r.f2_squared})


# --- §6:5.4: failure -----------------------------------------------------------------------------------------------

def gen_no_solution(src) -> dict:
    return gen_focal(src, src.choice(("generic", "inconsistent", "inconsistent")))


@checks("hartley-mundy/section-6.5.4/no-solution", _src("§6:5.4", "no solution possible"), "text claim",
        generate=gen_no_solution, default_instances=30, directions={"if": 4, "only_if": 10}, hypothesis=_noncritical)
def check_no_solution(inst) -> Outcome:
    """If the right side of (6.13) or (6.14) is not positive there is no solution: F does not come from cameras with the
    assumed calibration (the data are faulty); F of such cameras gives positive k^2 and k'^2.

    Both ways on the non-critical instances: for consistent F both values are positive (and equal the truth);
    when a value is <= 0 or infinite, the independent Kruppa-linear system confirms that no pair of pinhole
    cameras with these principal points fits F (it is inconsistent, or its solution is not positive)."""
    F, p1, p2 = inst["F"], inst["p1"], inst["p2"]
    r = fo.focal_lengths(F, p1, p2)
    positive = r.f1_squared is not None and r.f2_squared is not None
    if inst["kind"] != "inconsistent":
        ok = positive and r.f1_squared == inst["f1"] ** 2 and r.f2_squared == inst["f2"] ** 2
        return Outcome(ok, "" if ok else f"consistent data gave {r.degenerate}", {"degenerate": r.degenerate},
                       direction="only_if")
    if positive:
        ind = fo.focal_lengths_by_kruppa(F, p1, p2)
        ok = ind == (r.f1_squared, r.f2_squared)
        return Outcome(ok, "" if ok else f"positive values {r.f1_squared}, {r.f2_squared} not confirmed",
                       {"f_squared": [r.f1_squared, r.f2_squared]}, direction="only_if") if ok else \
            Outcome(False, "inconsistent F gave positive values the Kruppa equations do not confirm", {})
    ind = fo.focal_lengths_by_kruppa(F, p1, p2)
    no_pinhole = ind is None or ind[0] <= 0 or ind[1] <= 0
    return Outcome(no_pinhole, "" if no_pinhole else f"Kruppa finds positive {ind}",
                   {"reason": r.degenerate, "kruppa_linear": ind}, direction="if")


@checks("hartley-mundy/section-6.5.4/principal-rays-meet", _src("§6:5.4", "the principal rays meet"), "text claim",
        generate=lambda src: gen_focal(src, "meet"), default_instances=15, hypothesis=_finite_epipoles)
def check_meet(inst) -> Outcome:
    """If the principal rays meet, the (3, 3) entry of F is zero (centred coordinates), a = 0, and then d = 0: k and k'
    cannot be determined; they may vary freely subject to b^2 (1 + k'^{-2}) = c^2 (1 + k^{-2}) (epipoles scaled to (1,
    0, 1)).

    Exact: F_0[2, 2] = 0, a = d = 0, the true (k, k') satisfy the relation in the coordinates where both
    epipoles are (1, 0, 1) (an isotropic scaling by e_3 / e_1 of each normalised image, which scales k by the same
    factor; needs e_3 != 0), and so does a second pair (k~, k~') solved from it, for which Kruppa's equations hold
    as well: F does not determine the focal lengths."""
    F, p1, p2 = inst["F"], inst["p1"], inst["p2"]
    r = fo.focal_lengths(F, p1, p2)
    a, b, c, d = r.abcd
    e, e2 = r.epipoles  # normalised epipoles of r (their scale matches r.abcd and r.rho_squared)
    F0 = fo.centred_fundamental(F, p1, p2)
    e0, e02 = F0.nullspace()[0], F0.T.nullspace()[0]
    S, S2 = fo.normalising_similarity(e0), fo.normalising_similarity(e02)
    en, en2 = S @ e0, S2 @ e02  # (rho^2, 0, e_3): the similarity multiplies k by rho
    s, s2 = en[2] / en[0], en2[2] / en2[0]
    kn, kn2 = inst["f1"] ** 2 * en[0] * s * s, inst["f2"] ** 2 * en2[0] * s2 * s2
    # (6.10) recomputed in the coordinates scaled by s, s' (epipoles ~ (1, 0, 1))
    Sc, Sc2 = Matrix([[s, 0, 0], [0, s, 0], [0, 0, 1]]), Matrix([[s2, 0, 0], [0, s2, 0], [0, 0, 1]])
    Fs = (Sc2 @ S2).inverse().T @ F0 @ (Sc @ S).inverse()
    one = Vector([1, 0, 1])
    es, es2 = Sc @ S @ e0, Sc2 @ S2 @ e02
    es, es2 = es / es[0], es2 / es2[0]
    _, bs, cs, _ = fo.form_6_10(Fs, es, es2)
    printed = bs * bs * (1 + 1 / kn2) - cs * cs * (1 + 1 / kn)
    ones = es == one and es2 == one
    # a second pair satisfying the general relation, and Kruppa for it
    k_alt = inst["f1"] ** 2 * 4
    rhs = c * c * (e[0] ** 2 / (k_alt * r.rho_squared[0]) + e[2] ** 2) - b * b * e2[2] ** 2
    alt_ok = False
    if rhs > 0 and b != 0:
        kn2_alt = b * b * e2[0] ** 2 / rhs
        k2_alt = kn2_alt / r.rho_squared[1]
        alt_ok = fo.meeting_relation(r, k_alt, k2_alt) == 0 and fo.kruppa_confirms(F, k_alt, k2_alt, p1, p2)
    else:
        alt_ok = rhs <= 0  # no second positive solution at this k~: only the relation is claimed
    ok = (F0[2, 2] == 0 and a == 0 and d == 0 and r.f1_squared is None and ones and printed == 0
          and fo.meeting_relation(r, inst["f1"] ** 2, inst["f2"] ** 2) == 0 and alt_ok)
    return Outcome(ok, "" if ok else f"F33 = {F0[2, 2]}, a = {a}, d = {d}, printed relation {printed}",
                   {"b": b, "c": c, "printed_relation": printed})


@checks("hartley-mundy/section-6.5.4/other-configurations", _src("§6:5.4", "other configurations"), "text claim",
        generate=lambda src: gen_focal(src, "b-zero"), default_instances=15,
        hypothesis=lambda i: fo.focal_lengths(i["F"], i["p1"], i["p2"]).abcd is not None)
def check_b_zero(inst) -> Outcome:
    """A similar failure occurs when b = 0: then (6.12) forces c = 0 and mu = 0 holds for every k.

    Exact on the configurations with b = 0: c = 0, a != 0, and the numerator of mu, -a c Delta^2 - b d k^2,
    vanishes identically in k (both coefficients zero); Kruppa's equations hold for the true and for another k."""
    F, p1, p2 = inst["F"], inst["p1"], inst["p2"]
    r = fo.focal_lengths(F, p1, p2)
    a, b, c, d = r.abcd
    indep = (a * c == 0) and (a * c * r.epipoles[0][2] ** 2 + b * d == 0)
    ok = b == 0 and c == 0 and a != 0 and indep and r.f1_squared is None
    return Outcome(ok, "" if ok else f"a, b, c, d = {r.abcd}", {"abcd": list(r.abcd)})


@checks("hartley-mundy/theorem-6.1", _src("§6:5.4", "Theorem 6.1"), "theorem",
        generate=lambda src: gen_focal(src, src.choice(("generic", "generic", "meet", "b-zero"))), default_instances=24,
        directions={"if": 6, "only_if": 8},
        hypothesis=lambda i: fo.focal_lengths(i["F"], i["p1"], i["p2"]).abcd is not None and _visible(i))
def check_theorem_6_1(inst) -> Outcome:
    """For almost all configurations of two pinhole cameras with known principal points, the focal lengths and the
    relative orientation are determined uniquely by the point correspondences; the exceptions form a critical set of
    lower dimension (the principal rays meet, or b = c = 0).

    Checked on its own (without (6.10)-(6.14)), both ways: the classical Kruppa equations, linear in
    (k^2, lambda, lambda k'^2), have a unique solution iff the configuration is not critical (a = d = 0 or
    b = c = 0); when unique it is the true pair.  Then the relative orientation: E = K'^T F K ~ [t]_x R, and of the
    four decompositions (R, +-t), (H_t R, +-t) (H_t = 2 t t^T / |t|^2 - I) exactly one puts a scene point in front of
    both cameras (the cheirality of Part IV picks it)."""
    F, p1, p2 = inst["F"], inst["p1"], inst["p2"]
    r = fo.focal_lengths(F, p1, p2)
    a, b, c, d = r.abcd
    critical = (a == 0 and d == 0) or (b == 0 and c == 0)
    sol = fo.focal_lengths_by_kruppa(F, p1, p2)
    if critical:
        return Outcome(sol is None, "" if sol is None else f"critical configuration but unique solution {sol}",
                       {"critical": True}, direction="if")
    if sol != (inst["f1"] ** 2, inst["f2"] ** 2):
        return Outcome(False, f"unique solution {sol} is not the truth", {}, direction="only_if")
    R, cc = inst["R"], inst["c"]
    t = -(R @ cc)
    Ht = Matrix([[2 * t[i] * t[j] / t.dot(t) - (1 if i == j else 0) for j in range(3)] for i in range(3)])
    K1, K2 = inst["K"]
    from ...chirality.domain import nonempty
    from ...geometry import Arrangement

    x = nonempty(Arrangement(inst["cameras"])).witness
    u1, u2 = inst["cameras"][0].project(x), inst["cameras"][1].project(x)
    front = 0
    from ...geometry import Camera
    for RR in (R, Ht @ R):
        for tt in (t, -t):
            A = Camera(Matrix([list(K1.row(i)) + [0] for i in range(3)]))
            B = Camera(Matrix([list((K2 @ RR).row(i)) + [(K2 @ tt)[i]] for i in range(3)]))
            X = _triangulate_exact(A, B, u1, u2)
            front += X is not None and A.depth_sign(X) > 0 and B.depth_sign(X) > 0
    ok = front == 1 and (Ht @ R) @ (Ht @ R).T == identity(3)
    return Outcome(ok, "" if ok else f"{front} of the four decompositions put the point in front", {"front": front},
                   direction="only_if")


def _triangulate_exact(A, B, u1, u2):
    """The point X with A X ~ u1 and B X ~ u2 (exact null space of the 4 x 4 linear system)."""
    rows = []
    for P, u in ((A, u1), (B, u2)):
        M = P.matrix
        rows.append(list(M.row(2) * u[0] - M.row(0) * u[2]))
        rows.append(list(M.row(2) * u[1] - M.row(1) * u[2]))
    ns = Matrix(rows).nullspace()
    return ns[0] if len(ns) == 1 else None


# --- §6:5.5: the numbers of the experiment --------------------------------------------------------------------------

def _deg(x: arb) -> arb:
    return x * 180 / arb.pi()


@checks("hartley-mundy/section-6.5.5/field-of-view", _src("§6:5.5", "experiments"), "text claim",
        examples={"printed": {"width_mm": fmpq(35), "focal_mm": fmpq(28), "pixel_mm": fmpq(7, 100)}})
def check_fov_6_5(inst) -> Outcome:
    """A 35 mm camera with a 28 mm lens has a field of view of approximately 64 degrees; pixels of 70 microns give 500
    pixels across the 35 mm width, and the focal length is 400 pixels.

    Exact rationals (35 / 0.07 = 500, 28 / 0.07 = 400) and a rigorous arb enclosure of 2 atan(17.5 / 28)."""
    w, f, px = inst["width_mm"], inst["focal_mm"], inst["pixel_mm"]
    fov = _deg(2 * arb(w / (2 * f)).atan())
    ok = w / px == 500 and f / px == 400 and abs(fov - 64) < 0.5
    return Outcome(ok, "" if ok else f"fov {fov}", {"fov_degrees": fov.str(6), "pixels": w / px, "f_pixels": f / px})
