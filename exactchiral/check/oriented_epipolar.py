"""The oriented epipolar constraint as a ``check`` question (seed 002 (2.13) with signs; §4:4's sign condition).

``oriented-epipolar`` (needs ``image_points`` and ``F`` or ``cameras``; ``pair`` picks the two views, default
(0, 1)): per correspondence u <-> u' the sign ``s = sign((e' x u') . F u)``, e' the epipole of the second image.

* With ``F`` only: e' is the primitive left null vector of F (its sign is arbitrary, and so is F's), so only the
  sign relative to a reference is meaningful; the reference is the first correspondence with ``u'^T F u = 0`` and
  ``s != 0``, and ``answer[k]`` says whether ``s_k`` equals it (None for the reference's undefined cases:
  ``s_k = 0`` — u' at the epipole or u at the other epipole — or a pair off its epipolar line).  Correspondences
  that agree are those whose depth products ``w w'`` have one sign (P x = w u, P' x = w' u'): the ones that can
  belong to one strong realization together (Theorem 4.16).
* With ``cameras``: F is (5.19) of the two cameras and ``e' = P' c_P`` (Cramer centre), and ``F P = kappa [e']_x P'``
  with ``kappa = -1``, so ``s = kappa sign(w w')`` absolutely; the triangulated point x (exact, the basic
  reconstruction equations) gives w, w', and its chirality ``chi = sign(x_4 det M / (P x)_3)`` in both cameras
  (seed 002 Def. 4.2) predicts ``s = kappa chi chi' sign(det M det M') sign(u_3 u'_3)``;
  ``agrees_with_chirality[k]`` compares it with s (None where chi is 0 or undefined: a camera or x at infinity,
  an image point on the line at infinity, x not determined).  If ``F`` is given too it must be proportional to the
  cameras' F.

``checked``: the signs, residuals and the left null vector are recomputed with plain Python fractions from the
instance; with cameras also ``F P = kappa [e']_x P'`` entry by entry and every triangulated point's projections
``P x = w u``, ``P' x = w' u'``.
"""

from __future__ import annotations

from fractions import Fraction

from ..errors import InputError
from ..numbers import Matrix, projectively_equal, sign
from . import question


def _pick(inst, corr, k, pair):
    i, j = pair
    if max(i, j) >= len(corr):
        raise InputError(f"image_points[{k}]: has {len(corr)} image points, the pair {list(pair)} needs indices "
                         f"{i} and {j}")
    for idx in (i, j):
        if corr[idx].is_zero():
            raise InputError(f"image_points[{k}][{idx}]: the zero vector is not an image point")
    return corr[i], corr[j]


def _fr(x) -> Fraction:
    return Fraction(int(x.p), int(x.q))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _mv(M, v):
    return [sum(M[r][c] * v[c] for c in range(len(v))) for r in range(len(M))]


def _sgn(x) -> int:
    return (x > 0) - (x < 0)


def _independent_signs(F, e2, pairs) -> tuple:
    """(signs, residuals) recomputed with Fractions."""
    Ff = [[_fr(x) for x in row] for row in F.rows()]
    ef = [_fr(x) for x in e2]
    signs, res = [], []
    for u, u2 in pairs:
        uf, u2f = [_fr(x) for x in u], [_fr(x) for x in u2]
        Fu = _mv(Ff, uf)
        signs.append(_sgn(sum(a * b for a, b in zip(_cross(ef, u2f), Fu))))
        res.append(sum(a * b for a, b in zip(u2f, Fu)))
    return signs, res


@question("oriented-epipolar", ("image_points", "F|cameras"),
          "Per correspondence, the oriented epipolar sign s = sign((e' x u') . F u) and whether it equals the sign of "
          "a reference correspondence (the same side for the depth products w w', seed 002 Theorem 4.16); with "
          "cameras also kappa (F P = kappa [e']_x P'), the triangulated points and whether s agrees with their "
          "chirality", optional=("pair",))
def _oriented(inst):
    from ..estimation import oriented_epipolar as oe

    pair = tuple(inst.get("pair", (0, 1)))
    pairs = [_pick(inst, corr, k, pair) for k, corr in enumerate(inst["image_points"])]
    if "cameras" in inst:
        return _with_cameras(inst, pairs, pair, oe)
    F = inst["F"]
    if F.rank() != 2:
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    out = oe.oriented_relative_to_reference(F, pairs)
    signs = [r.s for r in out["rows"]]
    residuals = [r.residual for r in out["rows"]]
    e2 = out["epipole"]
    isigns, ires = _independent_signs(F, e2, pairs)
    checked = (not e2.is_zero() and (F.T @ e2).is_zero() and isigns == signs
               and ires == [_fr(r) for r in residuals])
    return {"answer": out["same_as_reference"],
            "witness": {"F": F, "epipole": e2, "reference": out["reference"]},
            "checked": checked,
            "extra": {"signs": signs, "residuals": residuals, "reference": out["reference"]}}


def _with_cameras(inst, pairs, pair, oe):
    from ..geometry import Camera

    i, j = pair
    P, Q = Camera(inst["cameras"][i]), Camera(inst["cameras"][j])
    if Matrix.from_rows([P.cramer_center, Q.cramer_center]).rank() < 2:
        raise InputError(f"cameras[{i}], cameras[{j}]: the two centres coincide, so the epipole e' = P' c_P is zero "
                         "and F vanishes (seed 002 §2:2.2 needs distinct centres)")
    out = oe.oriented_with_cameras(P, Q, pairs)
    F, e2, kappa = out["F"], out["epipole"], out["kappa"]
    if "F" in inst and not projectively_equal(inst["F"].entries(), F.entries()):
        raise InputError(f"F: not proportional to the fundamental matrix of cameras[{i}], cameras[{j}] "
                         "(u2^T F u1 = 0 convention, rows image 2)")
    rows = out["rows"]
    signs = [r.s for r in rows]
    dps = [r.depth_product_sign for r in rows]
    chis = [list(r.chi) if r.chi is not None else None for r in rows]
    agrees_chi = []
    dM = sign(P.det_G) * sign(Q.det_G)
    for r, (u, u2) in zip(rows, pairs):
        if r.chi is None or None in r.chi or 0 in r.chi or u[2] == 0 or u2[2] == 0:
            agrees_chi.append(None)
            continue
        predicted = kappa * r.chi[0] * r.chi[1] * dM * sign(u[2]) * sign(u2[2])
        agrees_chi.append(r.s == predicted)
    # independent re-check: signs and residuals, F P = kappa [e']_x P', projections of the triangulated points
    isigns, ires = _independent_signs(F, e2, pairs)
    Pf = [[_fr(x) for x in row] for row in P.matrix.rows()]
    Qf = [[_fr(x) for x in row] for row in Q.matrix.rows()]
    Ff = [[_fr(x) for x in row] for row in F.rows()]
    ef = [_fr(x) for x in e2]
    S = [[0, -ef[2], ef[1]], [ef[2], 0, -ef[0]], [-ef[1], ef[0], 0]]
    FP = [[sum(Ff[r][k] * Pf[k][c] for k in range(3)) for c in range(4)] for r in range(3)]
    SQ = [[sum(S[r][k] * Qf[k][c] for k in range(3)) for c in range(4)] for r in range(3)]
    checked = isigns == signs and ires == [_fr(r.residual) for r in rows]
    checked = checked and all(FP[r][c] == _fr(kappa) * SQ[r][c] for r in range(3) for c in range(4))
    for r, (u, u2) in zip(rows, pairs):
        if r.x is None:
            continue
        xf = [_fr(v) for v in r.x]
        checked = checked and _mv(Pf, xf) == [_fr(r.w) * _fr(v) for v in u]
        checked = checked and _mv(Qf, xf) == [_fr(r.w2) * _fr(v) for v in u2]
    ref, same = oe.relative_to_reference(rows)
    return {"answer": same,
            "witness": {"F": F, "epipole": e2, "kappa": kappa, "reference": ref,
                        "points": [r.x for r in rows]},
            "checked": checked,
            "extra": {"signs": signs, "residuals": [r.residual for r in rows], "reference": ref,
                      "kappa": kappa, "depth_product_signs": dps, "chirality": chis,
                      "agrees": out["agrees"], "agrees_with_chirality": agrees_chi}}
