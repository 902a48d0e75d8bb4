"""Seed 002 (Hartley & Mundy) §4:6: orientation (Propositions 4.17, 4.18, the orientability of P^3 after
Proposition 4.17, Corollary 4.19) and oppositely oriented strong realizations (Theorem 4.20)."""

from __future__ import annotations

from flint import fmpq

from .... import generate as gen
from ....chirality import hartley as hm
from ....chirality import realizations as rz
from ....chirality.cheiral import complete_to_homography
from ....chirality.hartley_scenes import real_camera
from ....floating import hartley as fl
from ....numbers import Matrix, Vector, sign
from ..._shapes import checks_under, direction
from ...base import FloatOutcome, Outcome, checks
from ._common import (S46, E2_P2, E3_P2, _certified, _example, _src, feasible_configuration, gen_feasible_two_view,
                      strong_answer)


def gen_corollary_4_19(src) -> dict:
    """Points on the plane z = 0 near the origin; two real cameras (K R [I | -c], K with positive diagonal) at
    heights of chosen signs (same side or opposite sides of the plane), each with every point in front."""
    while True:
        pts = [Vector([fmpq(src.integer(-4, 4), 2), fmpq(src.integer(-4, 4), 2), 0, 1])
               for _ in range(src.integer(4, 7))]
        if all(Matrix.from_columns([Vector([pts[i][0], pts[i][1], 1]) for i in t]).det() != 0
               for t in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))):
            break
    cams = []
    same = src.boolean()
    heights = [1, 1] if same else [1, -1]
    if src.boolean():
        heights = [-h for h in heights]
    for hgt in heights:
        for _ in range(400):
            c = Vector([src.integer(-3, 3), src.integer(-3, 3), hgt * src.integer(4, 9), 1])
            P = real_camera(src, c)
            if all(P.principal_plane.dot(x) != 0 and P.depth_sign(x) > 0 for x in pts):
                cams.append(P)
                break
        else:
            raise gen.GenerationFailed("no real camera facing the points")
    return {"points": pts, "cameras": cams, "same_side": same,
            "E": Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0], [0, 0, 1]])}


@checks("hartley-mundy/corollary-4.19", _src(S46, "Corollary 4.19"), "corollary", generate=gen_corollary_4_19,
        default_instances=12, directions={"if": 3, "only_if": 3})
def check_corollary_4_19(inst) -> Outcome:
    """A q.a. map of P^2 w.r.t. {u_i} is orientation-preserving at all u_i or reversing at all; with det H > 0 it is
    preserving iff all w_i > 0 (two images from the same side of a planar object).

    Cor. 4.19 and its example: the image-to-image map H (from four correspondences, normalised det H > 0) of a
    planar object is orientation-preserving at every u_i or reversing at every u_i (Prop. 4.18: w det H > 0,
    cross-checked with the exact Jacobian), and preserving iff all w_i > 0; for real cameras on the same side of
    the plane it is preserving, on opposite sides reversing."""
    xs, (P, P2) = inst["points"], inst["cameras"]
    us = [hm.hat(P.matrix @ x) for x in xs]
    vs = [hm.hat(P2.matrix @ x) for x in xs]
    H = hm.planar_homography(us, vs)
    if H.det() < 0:
        H = -H
    ws = [(H @ u)[2] for u in us]
    jac = [hm.jacobian_det(H, u) for u in us]
    pres = [j > 0 for j in jac]
    ok = all(p == (w * H.det() > 0) for p, w in zip(pres, ws))
    ok = ok and len(set(pres)) == 1 and (pres[0] == all(w > 0 for w in ws))
    ok = ok and pres[0] == inst["same_side"]
    return Outcome(ok, "" if ok else "the orientation of H at the u_i is not as stated",
                   {"w": ws, "same_side": inst["same_side"]}, direction=direction(pres[0]))


def gen_jacobian(src, n: int) -> dict:
    H = gen.invertible_matrix(src, n + 1, 5, det_sign=src.choice((1, -1)))
    while True:
        x = Vector(list(gen.integer_vector(src, n, 7, nonzero=False)) + [1])
        if H.row(n).dot(x) != 0:
            return {"H": H, "x": x, "n": n}


def _check_jacobian(inst) -> Outcome:
    """Props 4.17 / 4.18: det J = det H / w^{n+1} (n = 3: w^4, n = 2: w^3) with H x^ = w x^', so h is orientation-
    preserving at x iff det H > 0 (n = 3), iff w det H > 0 (n = 2).  The exact Jacobian is also compared with
    sympy's symbolic differentiation at the point."""
    import sympy

    H, x, n = inst["H"], inst["x"], inst["n"]
    w = H.row(n).dot(x)
    dJ = hm.jacobian_det(H, x)
    ok = dJ == H.det() / w ** (n + 1)
    if n == 3:
        ok = ok and (dJ > 0) == (H.det() > 0)
    else:
        ok = ok and (dJ > 0) == (w * H.det() > 0)
    syms = sympy.symbols(f"y1:{n + 1}")
    Hs = H.to_sympy()
    y = sympy.Matrix(list(syms) + [1])
    img = Hs * y
    f = sympy.Matrix([img[i] / img[n] for i in range(n)])
    J = f.jacobian(syms).subs({s: sympy.Rational(int(v.p), int(v.q)) for s, v in zip(syms, x)})
    ok = ok and sympy.simplify(J.det() - sympy.Rational(int(dJ.p), int(dJ.q))) == 0
    return Outcome(ok, "" if ok else "det J is not det H / w^(n+1) or its sign is not as stated",
                   {"det_J": dJ, "w": w}, direction=direction(dJ > 0))


#: Propositions 4.17 (P^3) and 4.18 (P^2), one check (:func:`_check_jacobian`) on instances of dimension n, each
#: proved for all inputs by its proof in proofs/: (claim id, number, n, proof, default instances, statement)
JACOBIAN_PROPOSITIONS = (
    ("hartley-mundy/proposition-4.17", "Proposition 4.17", 3, "hartley_mundy_proposition_4_17", 4,
     "det J = det H / w^4 in P^3, so h is orientation-preserving at every point of R^3 - pi_inf iff det H > 0."),
    ("hartley-mundy/proposition-4.18", "Proposition 4.18", 2, "hartley_mundy_proposition_4_18", 5,
     "det J = det H / w^3 in P^2, so h is orientation-preserving at u iff w det H > 0."),
)
for _id, _number, _n, _proof, _instances, _statement in JACOBIAN_PROPOSITIONS:
    checks(_id, _src(S46, _number), "proposition", _statement, generate=lambda src, n=_n: gen_jacobian(src, n),
           proof=_proof, expected="proved", default_instances=_instances,
           directions={"if": 1, "only_if": 1})(_check_jacobian)


def _p3_point(src, H, k, kind) -> Vector:
    """A point of chart k of P^3 (x_k != 0) of the given kind: "random", "infinity" (x_4 = 0: on the plane at
    infinity of R^3), "pi-inf" (h_4^T x = 0: h sends it to infinity, where Prop. 4.17 says nothing), "all"
    (every coordinate nonzero: in every chart)."""
    for _ in range(gen.RETRIES):
        x = list(gen.integer_vector(src, 4, 6, nonzero=False))
        if kind == "infinity":
            x[3] = 0
        elif kind == "pi-inf":
            h = H.row(3)
            j = next((i for i in range(4) if h[i] != 0 and i != k - 1), None)
            if j is None:
                continue
            x[j] = 0
            x[j] = -Vector(x).dot(h) / h[j]
        elif kind == "all":
            x = [a if a != 0 else src.choice((-1, 1)) for a in x]
        x = Vector(x)
        if x[k - 1] != 0 and not x.is_zero():
            return x * src.choice((1, -1, fmpq(1, 3), -2))
    raise gen.GenerationFailed("no chart point")


def gen_orientation(src) -> dict:
    """A random 4x4 H (det of both signs) with, for every chart k of P^3, points of kinds random / on the plane at
    infinity of R^3 / on pi_inf = h^{-1}(L_inf) / in every chart; a random non-affine 3x3 H2 (det of both signs)
    and points of P^2 with every coordinate nonzero."""
    H = gen.invertible_matrix(src, 4, 5, det_sign=src.choice((1, -1)))
    pts = []
    for k in range(1, 5):
        kinds = ["random", "all", "pi-inf"] + (["infinity"] if k < 4 else [])
        pts += [(k, _p3_point(src, H, k, kind), kind) for kind in kinds]
    while True:
        H2 = gen.invertible_matrix(src, 3, 5, det_sign=src.choice((1, -1)))
        if H2[2, 0] != 0 or H2[2, 1] != 0:  # pi_inf is a finite line: w takes both signs on R^2 - pi_inf
            break
    q = [Vector([a if a != 0 else 1 for a in gen.integer_vector(src, 3, 6, nonzero=False)]) for _ in range(3)]
    return {"H": H, "points": pts, "H2": H2, "points2": q}


def _sympy_chart_det(H, k, l, y, eps) -> object:
    """det D(psi_l o h o psi_k^{-1}) at y by sympy differentiation of the rational map written from the chart
    definitions (an independent evaluation of the derivative)."""
    import sympy

    n = len(y)
    ys = sympy.symbols(f"y1:{n + 1}")
    Hs = H.to_sympy()
    x = sympy.Matrix(hm.chart_lift(list(ys), k, eps[k - 1], sympy.Integer(1)))
    z = Hs * x
    f = sympy.Matrix([a / z[l - 1] for a in hm.chart_numerators(list(z), l, eps[l - 1])])
    J = f.jacobian(ys).xreplace({s: sympy.Rational(int(v.p), int(v.q)) for s, v in zip(ys, y)})
    return J.det()


def float_orientation(inst):
    """The float sign of det J in chart coordinates (exactchiral.floating.hartley.chart_map_jacobian_det) at every
    chart map of the instance, against the exact sign."""
    H = inst["H"]
    Hf, bad, tot = H.to_numpy(), 0, 0
    for k, x, _ in inst["points"]:
        for l in range(1, 5):
            if (H @ x)[l - 1] == 0:
                continue
            v = fl.chart_map_jacobian_det(Hf, fl.chart(x.to_numpy(), k), k, l)
            got = (v > 0) - (v < 0)
            tot += 1
            bad += got != sign(H.det())
    return FloatOutcome(bad == 0, f"{tot - bad}/{tot} chart-map Jacobian signs agree")


@checks("hartley-mundy/section-4.6/p3-orientable", _src(S46, "text after Proposition 4.17"), "text claim",
        generate=gen_orientation, float_check=float_orientation, proof="hartley_mundy_section_4_6_orientable",
        expected="proved", default_instances=6, directions={"if": 1, "only_if": 1})
def check_p3_orientable(inst) -> Outcome:
    """P^3 is orientable -- the charts U_k = {x_k != 0}, psi_k = (eps_k x_j1, x_j2, x_j3) / x_k with eps_k = (-1)^k,
    form an oriented atlas (transition Jacobians 1/w^4 > 0) -- and h is orientation-preserving on the whole of P^3 iff
    det H > 0 (det J = det(H)/w^4 in every pair of charts); P^2 is different: its analogous transition Jacobians
    (-1)^(k+l)/w^3 take both signs on every overlap whatever the chart signs, and det J = det(H)/w^3 changes sign with w
    (Prop. 4.18).

    §4:6 after Prop. 4.17 (both directions) and the P^2 contrast, on instances (the proof covers all points):
    (i) transition maps of the oriented atlas (eps_k = (-1)^k) have det = 1 / w^4 > 0, w = x_l / x_k, at points of
    every overlap, while with the natural charts (eps = 1) the pairs with k + l odd have det < 0; (ii) at points of
    every chart, for every chart l containing h(x), det D(psi_l o h o psi_k^{-1}) (differentiated exactly; by sympy
    for one l per point) equals det(H) / w^4, w = (H x)_l / x_k, and has the sign of det H -- also on the plane at
    infinity of R^3 and on pi_inf, outside Prop. 4.17; so h preserves orientation everywhere iff det H > 0, and
    reverses it everywhere iff det H < 0; (iii) P^2: for each of the 8 choices of chart signs and every pair
    k != l, the transition Jacobian has opposite signs at x and at x with x_l negated (both in U_k ∩ U_l); and
    det J = det(H2) / w^3 (chart 3) takes both signs, one on each side of the finite line pi_inf."""
    from itertools import product

    H, dH = inst["H"], inst["H"].det()
    eps3 = tuple(hm.chart_orientation(k, 3) for k in range(1, 5))
    n_maps = n_trans = 0
    kinds = set()
    for k, x, kind in inst["points"]:
        y = hm.chart(x, k)
        first = True
        for l in range(1, 5):
            if (H @ x)[l - 1] == 0:
                continue
            dJ = hm.chart_map_jacobian_det(H, y, k, l)
            w = (H @ x)[l - 1] / x[k - 1]
            if dJ != dH / w ** 4 or dJ != hm.chart_jacobian_formula(H, x, k, l) or sign(dJ) != sign(dH):
                return Outcome(False, f"chart {k} -> {l}: det J = {dJ}, det H / w^4 = {dH / w ** 4}",
                               {"H": H, "x": x, "k": k, "l": l})
            if first:
                ds = _sympy_chart_det(H, k, l, y, eps3)
                if ds != sympy_rational(dJ):
                    return Outcome(False, f"chart {k} -> {l}: sympy's det J {ds} != {dJ}")
                first = False
            n_maps += 1
            kinds.add(kind)
            if l != k and x[l - 1] != 0:
                t, tn = hm.transition_jacobian_det(y, k, l), hm.transition_jacobian_det(
                    hm.chart(x, k, False), k, l, False)
                wt = x[l - 1] / x[k - 1]
                if t != 1 / wt ** 4 or tn != (1 if (k + l) % 2 == 0 else -1) / wt ** 4:
                    return Outcome(False, f"transition {k} -> {l}: {t} (oriented), {tn} (natural), w = {wt}")
                n_trans += 1
    pairs = {(k, l) for k, x, _ in inst["points"] for l in range(1, 5) if l != k and x[l - 1] != 0}
    if len(pairs) != 12 or len(kinds) != 4:
        return Outcome(False, f"the instance does not reach every overlap / kind: {len(pairs)} pairs, {kinds}")
    # (iii) P^2
    H2 = inst["H2"]
    for eps in product((1, -1), repeat=3):
        for x in inst["points2"]:
            for k in range(1, 4):
                for l in range(1, 4):
                    if l == k:
                        continue
                    x2 = Vector([-a if i == l - 1 else a for i, a in enumerate(x)])
                    a = hm.transition_jacobian_det(hm.chart(x, k, eps), k, l, eps)
                    b = hm.transition_jacobian_det(hm.chart(x2, k, eps), k, l, eps)
                    if sign(a) * sign(b) != -1:
                        return Outcome(False, f"P^2 chart signs {eps}: transition {k} -> {l} has one sign")
    d2 = H2.det()
    signs = set()
    for x in inst["points2"] + _far_points_both_sides(H2):
        xh = x / x[2]
        w = H2.row(2).dot(xh)
        if w == 0:
            continue
        dJ = hm.jacobian_det(H2, xh)
        if dJ != d2 / w ** 3 or dJ != hm.chart_map_jacobian_det(H2, hm.chart(xh, 3), 3, 3):
            return Outcome(False, "P^2: det J != det H / w^3")
        signs.add(sign(dJ))
    if signs != {1, -1}:
        return Outcome(False, f"P^2: det J = det H / w^3 did not change sign ({signs})")
    return Outcome(True, "", {"det_H": dH, "chart_maps": n_maps, "transitions": n_trans, "kinds": sorted(kinds)},
                   direction=direction(dH > 0))


def _far_points_both_sides(H2) -> list:
    """Two finite points of R^2 on opposite sides of pi_inf = {h_3^T (u; 1) = 0} (a finite line): the foot point
    of the line plus and minus its normal."""
    h = H2.row(2)
    nrm = Vector([h[0], h[1]])
    foot = nrm * (-h[2] / nrm.dot(nrm))
    return [Vector(list(foot + nrm * s) + [1]) for s in (1, -1)]


def sympy_rational(q):
    import sympy

    return sympy.Rational(int(q.p), int(q.q))


@checks_under("hartley-mundy/theorem-4.20", _src(S46, "Theorem 4.20"), "theorem", generate=gen_feasible_two_view,
              hypothesis=feasible_configuration, default_instances=20, directions={"if": 5, "only_if": 5},
              examples={"E2 (both orientations)": _example(E2_P2), "E3 (unique)": _example(E3_P2)})
def check_theorem_4_20(inst) -> Outcome:
    """An oppositely oriented strong realization exists iff some plane has both centres on one side and all points on
    the other.

    Thm 4.20 (both directions: configurations with one orientation and with two): given a strong realization, an
    oppositely oriented one exists iff some plane has both centres on one side and all points on the other (decided by
    exact LP in the strong realization, certified); equivalently both delta are feasible in (4.4).  For '<=' the proof's
    H = A G (G sends the separating plane to infinity, det G > 0, det A < 0 affine) is built and verified strong with
    det < 0; for '=>' the plane sent to infinity by the map between the two realizations separates."""
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    ans = strong_answer(inst)
    d0, H = next(iter(ans.H.items()))
    (A, B), ys = rz.transform(H, [P, P2], xs)
    res, q = rz.separating_plane([hm.signed_centre(A), hm.signed_centre(B)], ys)
    if not _certified(q, res):
        return Outcome(False, "the separation LP answer does not verify")
    both = len(ans.H) == 2
    if res.feasible != both:
        return Outcome(False, f"separating plane {res.feasible}, both orientations {both}", direction=direction(both))
    if res.feasible:
        G = complete_to_homography(res.witness, fmpq(1))
        K = rz.DIAG_REVERSE @ G
        (A2, B2), zs = rz.transform(K, [A, B], ys)
        if rz.strong_violations(A2, B2, zs) or K.det() > 0:
            return Outcome(False, "the proof's H = A G is not an oppositely oriented strong realization")
        Hm = ans.H[-d0] @ H.inverse()  # map between the two LP realizations
        hplane = Hm.row(3)
        sep = all(sign(hplane.dot(hm.hat(c))) == sign(hplane.dot(hm.hat(hm.signed_centre(A))))
                  for c in (hm.signed_centre(B),))
        sep = sep and all(sign(hplane.dot(hm.hat(y))) == -sign(hplane.dot(hm.hat(hm.signed_centre(A))))
                          for y in ys)
        if not sep or Hm.det() > 0:
            return Outcome(False, "the plane sent to infinity between the two realizations does not separate")
    return Outcome(True, "", {"both": both, "plane": res.witness if res.feasible else None},
                   direction=direction(both))
