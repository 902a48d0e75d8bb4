"""Adversarial tests of the independent cone checker (exactchiral.cones.certificates, issue 14).

Every wrong-certificate class is built from a right certificate: zero vectors, zero strict parts, a multiplier of
the wrong sign, a boundary witness, a certificate of a different instance, a rational one unit away in the last
place.  Validity is decided by a reference predicate written here (plain Fractions, the theorem's conditions
spelled out), never assumed: some tamperings leave a valid certificate, and the checker must accept those.
"""

from __future__ import annotations

from fractions import Fraction
from types import SimpleNamespace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import strategies as xst
from exactchiral.cones import feasible, fourier_motzkin, solve_lp
from exactchiral.cones.certificates import (check_cone_membership, check_dual_membership, check_dual_strict,
                                            check_feasibility, check_lp, check_remark1)
from exactchiral.cones.cone import Cone, remark1_lp
from exactchiral.errors import CertificateFormatError

F = Fraction


def fr(v):
    return [F(int(x.p), int(x.q)) if hasattr(x, "p") else F(x) for x in v]


def dot(u, v):
    return sum((F(a) * F(b) for a, b in zip(u, v)), F(0))


# ---------------------------------------------------------------------------------------------------------------
# reference validity (the theorems of the alternative, spelled out)
# ---------------------------------------------------------------------------------------------------------------

def motzkin_valid(q, yS, yB, yC) -> bool:
    """y_S, y_B >= 0; S^T y_S + B^T y_B + C^T y_C = 0; sigma > 0, or sigma >= 0 and y_S != 0."""
    S, B, C = (q.get(k) or [] for k in ("strict", "nonstrict", "equal"))
    s, b, c = (q.get(k + "_rhs") or [0] * len(M) for k, M in (("strict", S), ("nonstrict", B), ("equal", C)))
    if (len(yS), len(yB), len(yC)) != (len(S), len(B), len(C)):
        return False
    if any(v < 0 for v in yS + yB):
        return False
    n = q["n"]
    comb = [sum(F(y) * F(r[j]) for M, ys in ((S, yS), (B, yB), (C, yC)) for r, y in zip(M, ys)) for j in range(n)]
    if any(comb):
        return False
    sigma = dot(yS, s) + dot(yB, b) + dot(yC, c)
    return sigma > 0 or (sigma >= 0 and any(yS))


def witness_valid(q, x) -> bool:
    S, B, C = (q.get(k) or [] for k in ("strict", "nonstrict", "equal"))
    s, b, c = (q.get(k + "_rhs") or [0] * len(M) for k, M in (("strict", S), ("nonstrict", B), ("equal", C)))
    return (len(x) == q["n"] and all(dot(r, x) > v for r, v in zip(S, s)) and all(dot(r, x) >= v for r, v in zip(B, b))
            and all(dot(r, x) == v for r, v in zip(C, c)))


def motzkin_result(yS, yB, yC):
    return {"feasible": False, "certificate": SimpleNamespace(y_strict=yS, y_nonstrict=yB, y_equal=yC)}


# ---------------------------------------------------------------------------------------------------------------
# systems: Motzkin, Farkas, Gordan (from the LP solver and from Fourier-Motzkin)
# ---------------------------------------------------------------------------------------------------------------

#: infeasible systems of each certificate kind
GORDAN = {"n": 2, "strict": [[1, 0], [-1, 1], [0, -1]]}                        # x > 0, y > x, y < 0
FARKAS = {"n": 2, "nonstrict": [[1, 1], [-1, -1]], "nonstrict_rhs": [1, 1]}   # x + y >= 1, x + y <= -1
MOTZKIN = {"n": 2, "strict": [[1, 0]], "nonstrict": [[-1, 0]], "nonstrict_rhs": [0]}  # x > 0, x <= 0
EQUAL = {"n": 3, "strict": [[1, 0, 0]], "equal": [[1, 1, 0], [0, 1, 0]], "equal_rhs": [0, 0]}  # x > 0, x + y = 0, y = 0
INFEASIBLE = {"gordan": GORDAN, "farkas": FARKAS, "motzkin": MOTZKIN, "equal": EQUAL}


def _solve(q, how):
    kw = {k: v for k, v in q.items()}
    if how == "lp":
        return feasible(**kw)
    return fourier_motzkin.feasible(**kw)


@pytest.mark.parametrize("how", ["lp", "fm"])
@pytest.mark.parametrize("name", sorted(INFEASIBLE))
def test_right_motzkin_certificates_are_accepted(name, how):
    q = INFEASIBLE[name]
    res = _solve(q, how)
    assert not res.feasible
    c = res.certificate
    assert motzkin_valid(q, fr(c.y_strict), fr(c.y_nonstrict), fr(c.y_equal))
    assert check_feasibility(q, res)


def test_each_kind_has_its_certificate_shape():
    assert feasible(**GORDAN).certificate.kind == "gordan"
    assert feasible(**FARKAS).certificate.kind == "farkas"
    assert feasible(**MOTZKIN).certificate.kind == "motzkin"


def test_zero_strict_part_is_rejected():
    """Issue 14's surviving bug: a Motzkin certificate with sigma = 0 and an all-zero strict part proves nothing
    (0 >= 0).  Here y_B = (1) for B x >= 0 with the strict row zeroed: sum = 0 needs y_S = 0 ... choose a system
    where y_S = 0, y_B != 0 combine to zero with sigma = 0."""
    q = {"n": 1, "strict": [[1]], "nonstrict": [[1], [-1]], "nonstrict_rhs": [0, 0]}  # x > 0, x >= 0, x <= 0
    good = feasible(**q)
    assert not good.feasible and check_feasibility(q, good)
    bad = motzkin_result([0], [1, 1], [])           # combination 0, sigma = 0, but y_S = 0
    assert not motzkin_valid(q, [0], [1, 1], [])
    assert not check_feasibility(q, bad)
    ok = motzkin_result([1], [0, 1], [])            # y_S != 0, sigma = 0: valid
    assert motzkin_valid(q, [1], [0, 1], []) and check_feasibility(q, ok)


def test_zero_vectors_and_wrong_signs_are_rejected():
    for name, q in INFEASIBLE.items():
        c = feasible(**q).certificate
        yS, yB, yC = fr(c.y_strict), fr(c.y_nonstrict), fr(c.y_equal)
        zero = motzkin_result([0] * len(yS), [0] * len(yB), [0] * len(yC))
        assert not check_feasibility(q, zero), name
        for k in range(len(yS)):
            if yS[k]:
                t = list(yS)
                t[k] = -t[k]
                assert not motzkin_valid(q, t, yB, yC)
                assert not check_feasibility(q, motzkin_result(t, yB, yC)), name
        for k in range(len(yB)):
            if yB[k]:
                t = list(yB)
                t[k] = -t[k]
                assert not check_feasibility(q, motzkin_result(yS, t, yC)), name


def test_sigma_negative_is_rejected():
    """Farkas: x + y >= 1, x + y <= -1 multiplied with the roles reversed gives sigma < 0."""
    q = {"n": 1, "nonstrict": [[1], [-1]], "nonstrict_rhs": [-1, -1]}  # x >= -1, x <= 1: feasible
    assert not motzkin_valid(q, [], [1, 1], []) and not check_feasibility(q, motzkin_result([], [1, 1], []))


def test_certificate_of_a_different_instance_is_rejected():
    c = feasible(**GORDAN).certificate
    other = {"n": 2, "strict": [[1, 0], [-1, 2], [0, -1]]}
    assert not motzkin_valid(other, fr(c.y_strict), [], [])
    assert not check_feasibility(other, feasible(**GORDAN))
    # and a certificate of a bigger system: wrong lengths
    assert not check_feasibility(GORDAN, motzkin_result([1, 1, 1, 0], [], []))


def test_witness_on_the_boundary_is_rejected():
    q = {"n": 2, "strict": [[1, 0]], "nonstrict": [[0, 1]], "nonstrict_rhs": [1]}  # x > 0, y >= 1
    res = feasible(**q)
    assert res.feasible and check_feasibility(q, res)
    for x in ([0, 1], [0, 5], [1, F(1) - F(1, 10 ** 30)]):
        assert not witness_valid(q, x)
        assert not check_feasibility(q, {"feasible": True, "witness": x})
    assert check_feasibility(q, {"feasible": True, "witness": [F(1, 10 ** 30), 1]})
    eq = {"n": 2, "equal": [[1, 1]], "equal_rhs": [1], "strict": [[1, 0]]}
    assert not check_feasibility(eq, {"feasible": True, "witness": [F(1, 2), F(1, 2) + F(1, 10 ** 20)]})
    assert check_feasibility(eq, {"feasible": True, "witness": [F(1, 2), F(1, 2)]})


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(sorted(INFEASIBLE)), st.sampled_from(["y_strict", "y_nonstrict", "y_equal"]),
       st.data())
def test_tampered_motzkin_certificates_agree_with_the_reference(name, part, data):
    q = INFEASIBLE[name]
    c = feasible(**q).certificate
    ys = {"y_strict": fr(c.y_strict), "y_nonstrict": fr(c.y_nonstrict), "y_equal": fr(c.y_equal)}
    if not ys[part]:
        return
    how, t = data.draw(xst.tampered_vectors(ys[part]))
    ys[part] = fr(t)
    expected = motzkin_valid(q, ys["y_strict"], ys["y_nonstrict"], ys["y_equal"])
    assert check_feasibility(q, motzkin_result(ys["y_strict"], ys["y_nonstrict"], ys["y_equal"])) == expected, how


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_tampered_witnesses_agree_with_the_reference(data):
    q = {"n": 3, "strict": [[1, 1, 0], [0, 1, -1]], "nonstrict": [[1, 0, 0]], "nonstrict_rhs": [F(1, 3)],
         "equal": [[1, -1, 1]], "equal_rhs": [F(2, 7)]}
    res = feasible(**q)
    assert res.feasible
    how, x = data.draw(xst.tampered_vectors(res.witness))
    assert check_feasibility(q, {"feasible": True, "witness": x}) == witness_valid(q, fr(x)), how


def test_raising_every_multiplier_can_stay_valid():
    """The hypothesis-found case of tests/test_cheiral_solver.py: adding the same constant to every multiplier of
    rows that sum to zero keeps the certificate valid, and the checker (rightly) accepts it."""
    q = GORDAN
    assert check_feasibility(q, motzkin_result([1, 1, 1], [], []))  # the rows sum to zero
    assert check_feasibility(q, motzkin_result([5, 5, 5], [], []))
    assert not check_feasibility(q, motzkin_result([5, 5, 6], [], []))


# ---------------------------------------------------------------------------------------------------------------
# LP: optimal, infeasible (Farkas), unbounded
# ---------------------------------------------------------------------------------------------------------------

LP_OPT = {"c": [1, 1], "A_ub": [[1, 2], [3, 1]], "b_ub": [4, 6], "bounds": [(0, None), (0, None)]}
LP_INF = {"c": [1, 0], "A_ub": [[1, 1]], "b_ub": [-1], "bounds": [(0, None), (0, None)]}
LP_UNB = {"c": [1, -1], "A_ub": [[-1, 1]], "b_ub": [1], "bounds": [(None, None), (0, 3)]}


def lp_ref_optimal(q, x, y_ub, y_lo, y_hi, maximize=True):
    """Primal feasible, dual feasible (max: y_ub >= 0, y_lo <= 0, y_hi >= 0), A^T y + y_lo + y_hi = c, equal values."""
    sg = 1 if maximize else -1
    A, b, c = q["A_ub"], q["b_ub"], q["c"]
    bounds = q.get("bounds") or [(None, None)] * len(c)
    if any(dot(r, x) > bi for r, bi in zip(A, b)):
        return False
    for j, (lo, hi) in enumerate(bounds):
        if (lo is not None and x[j] < lo) or (hi is not None and x[j] > hi):
            return False
        if (lo is None and y_lo[j]) or (hi is None and y_hi[j]) or sg * y_lo[j] > 0 or sg * y_hi[j] < 0:
            return False
    if any(sg * v < 0 for v in y_ub):
        return False
    comb = [sum(F(v) * r[j] for v, r in zip(y_ub, A)) + y_lo[j] + y_hi[j] for j in range(len(c))]
    val = dot(y_ub, b) + sum(F(lo) * v for (lo, _), v in zip(bounds, y_lo) if lo is not None) \
        + sum(F(hi) * v for (_, hi), v in zip(bounds, y_hi) if hi is not None)
    return comb == [F(v) for v in c] and val == dot(c, x)


def _opt_res(x, y_ub, y_lo, y_hi, value=None):
    return SimpleNamespace(status="optimal", x=x, y_ub=y_ub, y_eq=[], y_lower=y_lo, y_upper=y_hi, value=value)


def test_right_lp_certificates_are_accepted():
    for q in (LP_OPT, LP_INF, LP_UNB):
        res = solve_lp(**q)
        assert check_lp(q, res), res.status
    assert solve_lp(**LP_OPT).status == "optimal"
    assert solve_lp(**LP_INF).status == "infeasible"
    assert solve_lp(**LP_UNB).status == "unbounded"
    qmin = dict(LP_OPT, maximize=False, c=[1, 2])
    assert check_lp(qmin, solve_lp(**qmin))


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(["x", "y_ub", "y_lower", "y_upper"]), st.data())
def test_tampered_optimal_lp_certificates_agree_with_the_reference(part, data):
    res = solve_lp(**LP_OPT)
    parts = {"x": fr(res.x), "y_ub": fr(res.y_ub), "y_lower": fr(res.y_lower), "y_upper": fr(res.y_upper)}
    how, t = data.draw(xst.tampered_vectors(parts[part]))
    parts[part] = fr(t)
    n = 2
    if len(parts["x"]) != n or len(parts["y_ub"]) != 2 or len(parts["y_lower"]) != n or len(parts["y_upper"]) != n:
        expected = False
    else:
        expected = lp_ref_optimal(LP_OPT, parts["x"], parts["y_ub"], parts["y_lower"], parts["y_upper"])
    got = check_lp(LP_OPT, _opt_res(parts["x"], parts["y_ub"], parts["y_lower"], parts["y_upper"]))
    assert got == expected, how


def test_lp_wrong_value_sign_and_suboptimal_point_are_rejected():
    res = solve_lp(**LP_OPT)
    x, yu, yl, yh = fr(res.x), fr(res.y_ub), fr(res.y_lower), fr(res.y_upper)
    assert check_lp(LP_OPT, _opt_res(x, yu, yl, yh, value=res.value))
    assert not check_lp(LP_OPT, _opt_res(x, yu, yl, yh, value=res.value + 1))
    assert not check_lp(LP_OPT, _opt_res([0, 0], yu, yl, yh))           # feasible, not optimal
    assert not check_lp(LP_OPT, _opt_res(x, [-v for v in yu], yl, yh))   # duals of the wrong sign
    assert not check_lp(dict(LP_OPT, maximize=False), _opt_res(x, yu, yl, yh))  # the max certificate for min
    # a multiplier on a bound that does not exist
    q = dict(LP_OPT, bounds=[(0, None), (None, None)])
    assert not check_lp(q, _opt_res(x, yu, [0, -1], [0, 1]))


def test_lp_farkas_tamperings_are_rejected():
    res = solve_lp(**LP_INF)
    f = res.farkas
    assert check_lp(LP_INF, res)

    def farkas(y_ub, y_lo, y_hi):
        return SimpleNamespace(status="infeasible",
                               farkas=SimpleNamespace(y_ub=y_ub, y_eq=[], y_lower=y_lo, y_upper=y_hi))
    yu, yl, yh = fr(f.y_ub), fr(f.y_lower), fr(f.y_upper)
    assert not check_lp(LP_INF, farkas([0] * len(yu), [0, 0], [0, 0]))         # zero vector: 0 < 0 fails
    assert not check_lp(LP_INF, farkas([-v for v in yu], yl, yh))               # wrong sign
    assert not check_lp(LP_INF, farkas(yu, [-v for v in yl], yh))
    assert not check_lp(LP_INF, SimpleNamespace(status="infeasible", farkas=None))
    feasible_q = dict(LP_INF, b_ub=[1])
    assert not check_lp(feasible_q, res)                                        # another instance


def test_lp_unbounded_tamperings_are_rejected():
    res = solve_lp(**LP_UNB)
    x, d = fr(res.x), fr(res.ray)
    assert check_lp(LP_UNB, res)

    def unb(x, d):
        return SimpleNamespace(status="unbounded", x=x, ray=d)
    assert not check_lp(LP_UNB, unb(x, [0, 0]))                     # zero ray does not improve
    assert not check_lp(LP_UNB, unb(x, [-v for v in d]))            # the ray leaves / does not improve
    assert not check_lp(LP_UNB, unb([x[0], 4], d))                  # x above its bound
    assert not check_lp(LP_UNB, unb(x, [1, 1]) if dot([1, -1], [1, 1]) <= 0 else unb(x, [0, 1]))
    assert not check_lp(dict(LP_UNB, maximize=False), res)          # improving for max, not for min


def test_lp_unknown_status_is_a_format_error():
    with pytest.raises(CertificateFormatError):
        check_lp(LP_OPT, SimpleNamespace(status="maybe"))
    with pytest.raises(CertificateFormatError):
        check_lp(dict(LP_OPT, maximize="yes"), solve_lp(**LP_OPT))


# ---------------------------------------------------------------------------------------------------------------
# cones: membership in K, K^*, the strict set; Remark 1
# ---------------------------------------------------------------------------------------------------------------

GENS = [[1, 0, 0], [0, 1, 0], [1, 1, 1]]


def test_cone_membership_in_and_out():
    K = Cone(GENS)
    inside = [2, 3, 1]
    r = K.contains(inside)
    assert r.member and check_cone_membership(GENS, inside, r.certificate)
    lam = fr(r.certificate[1])
    assert not check_cone_membership(GENS, inside, ("in", tamper_neg(lam)))        # a negative coefficient
    assert not check_cone_membership(GENS, inside, ("in", [0, 0, 0]))              # zero vector
    assert not check_cone_membership(GENS, [2, 3, 2], r.certificate)                # another x
    assert not check_cone_membership(GENS, inside, ("in", lam[:2]))                 # wrong length
    outside = [-1, 0, 0]
    r = K.contains(outside)
    assert not r.member and check_cone_membership(GENS, outside, r.certificate)
    y = fr(r.certificate[1])
    assert not check_cone_membership(GENS, outside, ("out", [0, 0, 0]))            # y^T x = 0: not separating
    assert not check_cone_membership(GENS, outside, ("out", [-v for v in y]))
    # boundary: y in K^* with y^T x = 0 (x on the boundary plane)
    assert not check_cone_membership(GENS, [0, 1, 0], ("out", [1, 0, 0]))
    assert not check_cone_membership(GENS, outside, ("out", y[:2]))


def tamper_neg(lam):
    k = next(i for i, v in enumerate(lam) if v)
    return [(-v if i == k else v) for i, v in enumerate(lam)]


def test_dual_and_strict_membership():
    y_in, y_bd, y_out = [1, 1, 1], [0, 1, 0], [1, -1, 1]
    assert check_dual_membership(GENS, y_in, ("in", None))
    assert check_dual_membership(GENS, y_bd, ("in", None))           # boundary is in K^*
    assert not check_dual_strict(GENS, y_bd, ("in", None))            # but not in the strict set
    assert check_dual_strict(GENS, y_bd, ("out", 0))                  # y^T u_0 = 0 <= 0
    assert not check_dual_membership(GENS, y_bd, ("out", 0))          # 0 is not < 0
    assert check_dual_membership(GENS, y_out, ("out", 1))
    assert not check_dual_membership(GENS, y_out, ("out", 0))         # the named generator is fine
    assert not check_dual_membership(GENS, y_out, ("out", 3))         # no such generator
    assert not check_dual_membership(GENS, y_out, ("out", -1))
    assert not check_dual_membership(GENS, y_out, ("in", None))
    assert check_dual_strict(GENS, y_in, ("in", None))
    assert not check_dual_strict(GENS, y_in, ("out", 2))
    for bad in (("out", True), ("out", 1.0), ("out", "1"), ("sideways", None), ("in",), "in"):
        with pytest.raises(CertificateFormatError):
            check_dual_membership(GENS, y_out, bad)
    with pytest.raises(CertificateFormatError):
        check_dual_strict(GENS, [1, 1], ("in", None))                 # y of another ambient dimension


def test_remark1_certificates():
    L, W = [[1, -1, 0]], [[1, 1, 0], [0, 0, 1]]
    r = remark1_lp(L, W, d=3)
    assert r.value == 1 and check_remark1(L, W, r)
    assert not check_remark1(L, W, SimpleNamespace(y=[1, 1, -1], value=1))       # y^T w_2 < 1
    assert not check_remark1(L, W, SimpleNamespace(y=[1, 2, 1], value=1))        # A y != 0
    assert not check_remark1(L, W, SimpleNamespace(y=[1, 1], value=1))           # another dimension (was accepted)
    W2 = [[1, 0, 0], [-1, 0, 0]]
    r2 = remark1_lp([], W2, d=3)
    assert r2.value == 0 and check_remark1([], W2, r2)
    mu = fr(r2.mu)
    assert not check_remark1([], W2, SimpleNamespace(y=r2.y, value=0, mu=[2 * v for v in mu], z=[]))  # sum mu != 1
    assert not check_remark1([], W2, SimpleNamespace(y=r2.y, value=0, mu=[1, 0], z=[]))   # does not cancel
    assert not check_remark1([], W2, SimpleNamespace(y=r2.y, value=F(-1), mu=mu, z=[]))   # not the optimum
    assert not check_remark1([], W2, SimpleNamespace(y=[0, 0, 0], value=1))


def test_explained_rejections_say_why():
    ok, why = check_dual_strict(GENS, [0, 1, 0], ("in", None), explain=True)
    assert not ok and "<= 0" in why
    ok, why = check_dual_membership(GENS, [1, -1, 1], ("in", None), explain=True)
    assert not ok and "< 0" in why and "<=" not in why
    ok, why = check_dual_membership(GENS, [1, -1, 1], ("out", 0), explain=True)
    assert not ok and "< 0" in why and "<=" not in why
    ok, why = check_dual_strict(GENS, [1, 1, 1], ("out", 0), explain=True)
    assert not ok and "<= 0" in why
    assert check_dual_strict(GENS, [1, 1, 1], ("in", None), explain=True) == (True, "ok")
    assert check_feasibility(GORDAN, motzkin_result([0, 0, 0], [], []), explain=True)[0] is False


def test_remark1_lengths_and_zero_multipliers():
    W = [[1, 0, 0], [-1, 0, 0], [0, 1, 0]]
    good = SimpleNamespace(y=[0, 0, 0], value=0, mu=[F(1, 2), F(1, 2), 0], z=[])
    assert check_remark1([], W, good)                                   # a zero multiplier is fine
    assert not check_remark1([], W, SimpleNamespace(y=[0, 0, 0], value=0, mu=[F(1, 2), F(1, 2), 0, 0], z=[]))
    assert not check_remark1([], W, SimpleNamespace(y=[0, 0, 0], value=0, mu=[F(1, 2), F(1, 2)], z=[]))
    assert not check_remark1([], W, SimpleNamespace(y=[0, 0], value=0, mu=[F(1, 2), F(1, 2), 0], z=[]))
    assert not check_remark1([], [[1, 0]], SimpleNamespace(y=[1], value=1))          # y of another dimension
    L = [[0, 0, 1]]
    ok = SimpleNamespace(y=[0, 0, 0], value=0, mu=[F(1, 2), F(1, 2), 0], z=[0])
    assert check_remark1(L, W, ok)
    assert not check_remark1(L, W, SimpleNamespace(y=[0, 0, 0], value=0, mu=[F(1, 2), F(1, 2), 0], z=[0, 0]))
    assert not check_remark1(L, [], SimpleNamespace(y=[0, 0], value=0, mu=[], z=[1]))  # y of another dimension
    assert not check_remark1([], W, SimpleNamespace(y=[2, 2, 2], value=F(3, 2)))       # beyond the bound eps <= 1
