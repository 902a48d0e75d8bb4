"""Helpers shared by the seed-000 claim modules (private: registers no claim).

* :func:`sources` — the :class:`~exactchiral.claims.base.Source` factory of one section of seed 000;
* :func:`iff` — the outcome of an "iff" check on one instance, with its direction (the runner counts both);
* :func:`printed_holds` — the outcome of a printed form tested on one instance (``Erratum.printed_check``);
* certified decisions used across sections: Definition 1 with its witness or certificate re-checked, the cheiral
  solver of Theorem 6 with its answer re-checked, points on a baseline, the point of epipoles;
* :func:`empty_domain_arrangement` — arrangements with D_A = {} by construction (a Gordan vector built in), so
  that generators reach the "D_A empty" side of the seed's statements as often as they need to.
"""

from __future__ import annotations

from ... import generate as gen
from ...chirality import certify
from ...chirality import domain as dom
from ...chirality.cheiral import make_chiral
from ...geometry import N_INF, Arrangement, camera_from_ray
from ...numbers import Matrix, projectively_equal
from ..base import Outcome, Source

SEED = "000"


def sources(section: str):
    """``number -> Source("000", section, number)``."""
    def source(number: str) -> Source:
        return Source(SEED, section, number)
    return source


def iff(left: bool, right: bool, detail: str = "", evidence: dict | None = None, extra: bool = True) -> Outcome:
    """An "iff" claim checked on one instance: ok iff ``left == right`` and ``extra`` (the further conditions the
    statement adds); the direction is ``only_if`` when the left side holds (left => right checked) and ``if``
    when it fails (not left => not right, the contrapositive of right => left).  ``detail`` is reported only
    when the check fails."""
    ok = bool(left == right and extra)
    return Outcome(ok, "" if ok else (detail or f"left side {left}, right side {right}"), evidence or {},
                   direction="only_if" if left else "if")


def printed_holds(ok: bool, detail: str, evidence: dict | None = None) -> Outcome:
    """The printed form of an erratum claim on one instance: ``ok`` iff it holds there (``detail`` says why it
    fails, or what was compared)."""
    return Outcome(bool(ok), "" if ok else detail, evidence or {})


# --- certified decisions ------------------------------------------------------------------------------------

def certified_membership(q, arr: Arrangement, m=None) -> bool:
    """The Definition 1 answer ``m`` for q (computed if not given) re-checked by the independent checker: the
    witness segment when inside, the certificate of non-membership when outside."""
    m = dom.decide_definition_1(q, arr) if m is None else m
    return (dom.check_membership_witness(q, arr, m.witness) if m.inside
            else dom.check_membership_certificate(q, arr, m.certificate))


def in_front(x, arr: Arrangement) -> bool:
    """x is a finite point of positive depth in every camera (a certificate of D_A != {})."""
    return x[3] != 0 and all(A.depth_sign(x) == 1 for A in arr)


#: the last reconstruction answered by :func:`certified_make_chiral` and its answer (a declared hypothesis and
#: the check that follows it ask about the same instance object; reconstructions are not mutated)
_LAST_ANSWER: list = [None, None]


def certified_make_chiral(rec):
    """The cheiral solver's answer (Theorem 6) for a reconstruction, re-checked from the instance: the chiral H
    by the independent checker, or the certificate that none exists.  Raises when it does not verify (a failure
    of the check, never hidden).  The answer for the same object asked twice in a row is reused."""
    if _LAST_ANSWER[0] is rec:
        return _LAST_ANSWER[1]
    ans = make_chiral(rec)
    ok = (certify.check_yes(rec.cameras, rec.points, ans.H) if ans.possible
          else certify.check_no(rec.cameras, rec.points, ans.certificate))
    if not ok:
        raise AssertionError("the cheiral solver's answer does not verify")
    _LAST_ANSWER[:] = [rec, ans]
    return ans


def sign_products_constant(S) -> bool:
    """sigma_ik sigma_jk constant in k for every pair i, j (S the m x n matrix of signs; Definition 6)."""
    n = len(S[0]) if S else 0
    return all(len({S[i][k] * S[j][k] for k in range(n)}) == 1 for i in range(len(S)) for j in range(len(S)))


def on_line(q, *points) -> bool:
    """q lies on the line spanned by two points of P^3 (rank of the stacked vectors <= 2)."""
    return Matrix.from_rows([q, *points]).rank() <= 2


def is_point(p, e) -> bool:
    """p = e in (P^2)^m (e may be None: no such point)."""
    return e is not None and all(projectively_equal(u, v) for u, v in zip(p, e))


# --- arrangements with an empty chiral domain ----------------------------------------------------------------

def empty_domain_arrangement(src, base: Arrangement) -> Arrangement:
    """``base`` plus one camera whose principal ray is n = -(l_0 n_inf + sum_i l_i n_i) (l_i >= 0 integers, not all
    0), centred on its own principal plane: then N l' = 0 with l' = (l, 1) >= 0, a Gordan vector, so D_A = {}
    (Theorem 2).  Falls back to ``base`` after a bounded number of draws (the caller checks emptiness)."""
    for _ in range(50):
        lam = [src.integer(0, 3) for _ in range(base.m + 1)]
        if not any(lam[1:]):
            lam[1 + src.integer(0, base.m - 1)] = 1
        n = N_INF * (-lam[0])
        for li, ni in zip(lam[1:], base.rays):
            n = n - ni * li
        if all(x == 0 for x in n[0:3]):
            continue
        c = gen._finite_point_on_plane(src, n, 5)
        if c is None or any(projectively_equal(c, d) for d in base.centers):
            continue
        A = camera_from_ray(n, c)
        return Arrangement(list(base) + [A if src.boolean() else A.scaled(-1)])
    return base
