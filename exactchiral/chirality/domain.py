"""The chiral domain D_A of a camera arrangement (seed 000 §3), decided three independent ways.

* :func:`decide_definition_1` — Definition 1 by its own quantifiers: q is in D_A iff q is a limit (in P^3) of
  finite points with positive depth in every camera.  Write S~ = {v in R^4 : v_4 != 0, depth(v; A_i) > 0 for
  all i}.  By eq. (2), depth(v; A_i) > 0 iff n_i^T v and v_4 are nonzero of the same sign, so
  S~ = P_+ ∪ (-P_+) with P_+ = {v : v_4 > 0, n_i^T v > 0 for all i}, an open convex cone.  A point q of P^3 is
  in the closure of S iff some representative s q (s = ±1) is in the closure of P_+ in R^4, and for an open
  convex set that holds iff the segment s q + ε d lies in P_+ for all small ε > 0 for some direction d (take d
  = x - s q for any x in P_+).  For each linear form l in {n_1, ..., n_m, n_inf}, "l(s q + ε d) > 0 for all
  small ε > 0" holds iff s l(q) > 0, or l(q) = 0 and l(d) > 0.  So q is in D_A iff for some s: s l(q) >= 0 for
  every l, and the strict homogeneous system {l(d) > 0 : l(q) = 0} has a solution d.  The decision is exact:
  the witness is (s, d, ε_0) with s q + ε d in P_+ for every 0 < ε <= ε_0 (each form is affine in ε, so it
  suffices to check the sign at ε -> 0+ and at ε_0); the certificate of non-membership names, for each s, a
  form with s l(q) < 0 or a Gordan vector y >= 0, y != 0, sum y_l l = 0 over the forms vanishing at q.
* :func:`in_theorem_1_set` — the quadratic inequalities (3) of Theorem 1.
* :func:`in_remark_4_cone` — Remark 4: q or -q lies in Q = {v : v_4 >= 0, n_i^T v >= 0}.

Theorem 1 and Remark 4 describe D_A only when D_A is nonempty (Remark 3); the three decisions are compared in
the claims, never substituted for each other.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..cones import feasible
from ..errors import CertificateFormatError
from ..geometry import N_INF, Arrangement, as_point
from ..numbers import Matrix, Vector
from ..parse import certificate_number, certificate_vector

__all__ = ["forms", "DomainMembership", "decide_definition_1", "chirality", "in_theorem_1_set",
           "in_remark_4_cone", "nonempty", "EmptinessAnswer", "check_membership_witness",
           "check_membership_certificate", "check_emptiness_answer", "theorem_2_independent", "eps_for"]


def forms(arr: Arrangement) -> list:
    """The linear forms (n_1, ..., n_m, n_inf) of seed 000 §3, labelled; n_inf = (0, 0, 0, 1)."""
    return [(f"n_{i + 1}", n) for i, n in enumerate(arr.rays)] + [("n_inf", N_INF)]


@dataclass
class DomainMembership:
    """Answer of Definition 1 for one point.

    ``inside``: q in D_A.  ``witness`` (inside): ``{"s", "d", "eps", "point"}`` with ``point = s q + eps d`` and
    s q + ε d finite with positive depth in every camera for all 0 < ε <= eps.  ``certificate`` (outside): for
    each sign s, either ``{"form": label, "value": l(q)}`` with s l(q) < 0, or ``{"gordan": {label: y_l}}`` with
    y_l >= 0, not all 0, sum y_l l = 0 over forms vanishing at q.
    """

    q: Vector
    inside: bool
    witness: dict | None = None
    certificate: dict | None = None
    detail: str = field(default="", repr=False)


def eps_for(values: list, slopes: list) -> fmpq:
    """The largest ε_0 <= 1 of the form 1/2^k (or half a ratio) with values + ε slopes > 0 on (0, ε_0] where
    values >= 0 and value = 0 implies slope > 0."""
    eps = fmpq(1)
    for a, b in zip(values, slopes):
        if a > 0 and b < 0:
            eps = min(eps, a / (-b) / 2)
    return eps




def decide_definition_1(q, arr: Arrangement) -> DomainMembership:
    """Decide q in D_A from Definition 1 of seed 000 (closure of the finite points of positive depth in every
    camera), by the segment argument of the module docstring.  Exact, with witness or certificate."""
    q = as_point(q)
    fs = forms(arr)
    cert = {}
    for s in (1, -1):
        vals = [s * l.dot(q) for _, l in fs]
        neg = [(lab, v) for (lab, _), v in zip(fs, vals) if v < 0]
        if neg:
            cert[f"s={s:+d}"] = {"form": neg[0][0], "value": neg[0][1] * s}
            continue
        zero = [(lab, l) for (lab, l), v in zip(fs, vals) if v == 0]
        if zero:
            res = feasible(strict=[list(l) for _, l in zero], n=4)
            if not res.feasible:
                y = res.certificate.y_strict
                cert[f"s={s:+d}"] = {"gordan": {lab: y[k] for k, (lab, _) in enumerate(zero)}}
                continue
            d = res.witness
        else:
            d = Vector([0, 0, 0, 0])
        slopes = [l.dot(d) for _, l in fs]
        eps = eps_for(vals, slopes)
        point = q * s + d * eps
        return DomainMembership(q, True, witness={"s": s, "d": d, "eps": eps, "point": point})
    return DomainMembership(q, False, certificate=cert)


def chirality(q, arr: Arrangement) -> int:
    """chi(q; A) of seed 000 Definition 1: 1 iff q in D_A, else 0 (the paper defines only the value 1)."""
    return 1 if decide_definition_1(q, arr).inside else 0


def _mapping(x, what: str) -> dict:
    if not isinstance(x, dict):
        raise CertificateFormatError(f"{what} must be a mapping, got {type(x).__name__}")
    return x


def _sign_field(s, what: str) -> int:
    if isinstance(s, bool) or not isinstance(s, int):
        raise CertificateFormatError(f"{what} must be the integer 1 or -1, got {s!r}")
    return s


def check_membership_witness(q, arr: Arrangement, witness: dict) -> bool:
    """Independent re-check of a Definition 1 witness: every form l in (n_1..n_m, n_inf) is positive on
    s q + ε d for all 0 < ε <= eps (affine in ε: positive at eps, and at 0+ either positive or zero with positive
    slope), hence s q + ε d is finite with positive depth in every camera and tends to s q.  A witness of the
    wrong type (not a mapping, s not an int, d not a flat list of numbers, eps not a number) raises
    :class:`~exactchiral.errors.CertificateFormatError`."""
    q = as_point(q)
    witness = _mapping(witness, "a Definition 1 witness")
    missing = {"s", "d", "eps"} - set(witness)
    if missing:
        raise CertificateFormatError(f"a Definition 1 witness needs s, d and eps; missing {sorted(missing)}")
    s = _sign_field(witness["s"], "witness s")
    d = certificate_vector(witness["d"], "witness d")
    eps = certificate_number(witness["eps"], "witness eps")
    if s not in (1, -1) or not eps > 0 or len(d) != 4:
        return False
    d = Vector._raw(tuple(d))
    for _, l in forms(arr):
        a, b = s * l.dot(q), l.dot(d)
        if not (a + eps * b > 0 and (a > 0 or (a == 0 and b > 0))):
            return False
    return True


def check_membership_certificate(q, arr: Arrangement, certificate: dict) -> bool:
    """Independent re-check of a non-membership certificate for both signs s = ±1: for each s either a form with
    s l(q) < 0 (strictly), or a Gordan vector y >= 0, y != 0 over forms that vanish at q with sum y_l l = 0.  A
    label that names no form of this arrangement is a certificate of another instance (rejected); a certificate
    of the wrong type raises :class:`~exactchiral.errors.CertificateFormatError`."""
    q = as_point(q)
    certificate = _mapping(certificate, "a Definition 1 certificate")
    fs = dict(forms(arr))
    for s in (1, -1):
        c = certificate.get(f"s={s:+d}")
        if c is None:
            return False
        c = _mapping(c, f"the certificate for s={s:+d}")
        if "form" in c:
            if not isinstance(c["form"], str):
                raise CertificateFormatError(f"a form label is a string like 'n_1', got {c['form']!r}")
            if c["form"] not in fs or s * fs[c["form"]].dot(q) >= 0:
                return False
            continue
        if "gordan" not in c:
            raise CertificateFormatError(f"the certificate for s={s:+d} has neither 'form' nor 'gordan'")
        y = _mapping(c["gordan"], "a Gordan vector {label: y_l}")
        y = {lab: certificate_number(v, f"gordan[{lab!r}]") for lab, v in y.items()}
        if not y or any(lab not in fs for lab in y):
            return False
        if any(v < 0 for v in y.values()) or all(v == 0 for v in y.values()):
            return False
        if any(fs[lab].dot(q) != 0 for lab in y):
            return False
        total = Vector([0, 0, 0, 0])
        for lab, v in y.items():
            total = total + fs[lab] * v
        if not total.is_zero():
            return False
    return True


def in_theorem_1_set(q, arr: Arrangement) -> tuple:
    """(holds, violated pair): the inequalities (3) of Theorem 1, (n_inf^T q)(n_i^T q) >= 0 and
    (n_i^T q)(n_j^T q) >= 0 for all i, j (products of pairs of forms; well defined on P^3, degree 2)."""
    q = as_point(q)
    vals = [(lab, l.dot(q)) for lab, l in forms(arr)]
    for a in range(len(vals)):
        for b in range(a + 1, len(vals)):
            if vals[a][1] * vals[b][1] < 0:
                return False, (vals[a][0], vals[b][0])
    return True, None


def in_remark_4_cone(q, arr: Arrangement) -> bool:
    """Remark 4: q in D_A iff q or -q lies in Q = {v : v_4 >= 0, n_i^T v >= 0 (i = 1..m)}."""
    q = as_point(q)
    vals = [l.dot(q) for _, l in forms(arr)]
    return all(v >= 0 for v in vals) or all(v <= 0 for v in vals)


@dataclass
class EmptinessAnswer:
    """Theorem 2: ``nonempty`` iff the row space of N meets R^{m+1}_{++}.

    ``witness``: q with N^T q > 0 (then q is a finite point, q_4 > 0, with positive depth in every camera);
    ``certificate``: a Gordan vector y >= 0, y != 0 with N y = 0 (no q has N^T q > 0)."""

    nonempty: bool
    witness: Vector | None = None
    certificate: Vector | None = None


def nonempty(arr: Arrangement) -> EmptinessAnswer:
    """Decide D_A != {} by Theorem 2 / Remark 1: is there q with N^T q > 0?"""
    N = arr.N
    res = feasible(strict=[list(r) for r in N.T.rows()], n=4)
    if res.feasible:
        return EmptinessAnswer(True, witness=res.witness)
    return EmptinessAnswer(False, certificate=res.certificate.y_strict)


def check_emptiness_answer(arr: Arrangement, ans: EmptinessAnswer) -> bool:
    """Independent re-check: a witness has q_4 != 0 and positive depth in every camera; a certificate is
    y >= 0, y != 0, N y = 0.  An answer of the wrong type raises
    :class:`~exactchiral.errors.CertificateFormatError`."""
    if not isinstance(ans.nonempty, bool):
        raise CertificateFormatError(f"nonempty must be True or False, got {ans.nonempty!r}")
    if ans.nonempty:
        q = certificate_vector(ans.witness, "the Theorem 2 witness q")
        if len(q) != 4:
            return False
        q = Vector._raw(tuple(q))
        return q[3] != 0 and all(A.depth_sign(q) == 1 for A in arr)
    y = certificate_vector(ans.certificate, "the Gordan vector y")
    if len(y) != arr.m + 1 or any(v < 0 for v in y) or all(v == 0 for v in y):
        return False
    return (arr.N @ Vector._raw(tuple(y))).is_zero()


def theorem_2_independent(arr: Arrangement) -> bool:
    """D_A != {} decided without N: a finite point x (x_4 = 1) with depth(x; A_i) > 0 for all i, i.e.
    n_i^T (x, 1) > 0 — a 3-variable inhomogeneous strict system, decided by Fourier–Motzkin elimination."""
    from ..cones import fourier_motzkin

    S = [[n[0], n[1], n[2]] for n in arr.rays]
    rhs = [-n[3] for n in arr.rays]
    return fourier_motzkin.feasible(fourier_motzkin_system(S, rhs)).feasible


def fourier_motzkin_system(S, rhs):
    from ..cones.systems import as_system

    return as_system(strict=S, strict_rhs=rhs, n=3)


def point_matrix(points) -> Matrix:
    return Matrix.from_columns(points)


@dataclass
class ChiralDomainCone:
    """Remark 4: D_A is the projectivisation of Q = {q : N^T q >= 0} (when D_A != {}; ERRATA E1).

    ``generators``: generators of Q (± a basis of its lineality space, then its extreme rays, primitive integer
    vectors); ``facets``: the labels of the irredundant inequalities among n_1, ..., n_m, n_inf (each removal
    enlarges Q: witness v with l(v) < 0 and the other forms >= 0); ``redundant``: the others, each with a
    certificate that it is implied (the system {l(v) < 0, others >= 0} is infeasible — Motzkin vector)."""

    generators: list
    facets: list
    redundant: dict
    full_dimensional: bool


def chiral_domain_cone(arr: Arrangement) -> ChiralDomainCone:
    """The V- and H-descriptions of the cone Q of Remark 4, exactly."""
    from ..cones.cone import Cone

    fs = forms(arr)
    K = Cone([list(l) for _, l in fs], ambient=4)
    gens = [g for g in K.dual().generators]
    facets, redundant, seen = [], {}, {}
    for k, (lab, l) in enumerate(fs):
        key = tuple(l.primitive())
        if key in seen:  # a positive multiple of an earlier form: implied by it
            redundant[lab] = {"multiple_of": seen[key]}
            continue
        seen[key] = lab
        others = [list(l2) for k2, (_, l2) in enumerate(fs) if k2 != k]
        res = feasible(strict=[list(-l)], nonstrict=others or None, n=4)
        if res.feasible:
            facets.append(lab)
        else:
            redundant[lab] = {"motzkin": res.certificate}
    return ChiralDomainCone(gens, facets, redundant, K.is_pointed)
