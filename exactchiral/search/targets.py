"""Search targets (conjectures to refute) about chiral reconstructions, for :mod:`exactchiral.search`.

* ``chiral-domain/three-view-signed-is-chiral`` — "every signed reconstruction with m = 3 cameras can be made
  chiral" (false: seed 000 §5.1.2 says so after Theorem 9; Example 3 is its printed witness, see ERRATA E2).
  Instances come from the generic generators (cameras with random integer entries, a sign pattern sigma drawn
  first, then points with sign(n_i^T q_k) = sigma_i); no data from Example 3.
* ``chiral-domain/two-view-signed-is-chiral`` — the same for m = 2 (true by Theorem 9: a search finds nothing).
* ``chiral-domain/three-view-signed-is-chiral/any-rank-3-cameras`` and ``.../two-view-...`` — the same
  conjectures for reconstructions with any rank-3 cameras (issue 17): signed reconstructions seen in a random
  frame that sends one to three cameras to infinity (det G = 0), and signed affine reconstructions; the shrinker's
  changes of frame may then make cameras finite or infinite.  The verdicts use the general signs and centres of
  :mod:`exactchiral.chirality.reconstruction` and the general checker.
"""

from __future__ import annotations


from ..outcome import Outcome
from ..geometry import Arrangement, Camera
from ..numbers import Matrix, Vector, oriented_equal, sign
from . import Target, target
from ..chirality import certify
from ..chirality.cheiral import make_chiral
from ..chirality.general_cameras import reconstruction_at_infinity
from ..chirality.reconstruction import ProjectiveReconstruction, Reconstruction, sign_reconstruction
from ..chirality.scenes import signed_reconstruction


def _refutes(rec: ProjectiveReconstruction) -> Outcome:
    """A verified counterexample: signed, and no H makes it chiral (certificate re-checked from the data)."""
    if not rec.is_signed():
        return Outcome(False, "not signed")
    ans = make_chiral(rec)
    if ans.possible:
        return Outcome(False, "can be made chiral")
    ok = certify.check_no(rec.cameras, rec.points, ans.certificate)
    return Outcome(ok, "signed but not projectively equivalent to a chiral reconstruction",
                   {"no_chiral_certificate": ans.certificate, "sigma": rec.signs()})


def _to_data(rec: Reconstruction) -> dict:
    return {"cameras": [A.matrix for A in rec.cameras], "points": list(rec.points)}


def _from_data(d: dict) -> Reconstruction:
    return Reconstruction(Arrangement([Camera(M) for M in d["cameras"]]), d["points"])


def _from_data_general(d: dict) -> ProjectiveReconstruction:
    return ProjectiveReconstruction([Camera(M) for M in d["cameras"]], d["points"])


def _primitive_row_block(entries: list) -> list:
    """The entries times the positive factor making them coprime integers (Vector.primitive), as ints."""
    return [int(x) for x in Vector(entries).primitive()]


def _entries(rec: Reconstruction) -> list:
    """Integer entries: each camera and point scaled by a positive factor to integers (the same projective
    objects, and the same representatives' signs)."""
    out = []
    for A in rec.cameras:
        out += _primitive_row_block(A.matrix.entries())
    for q in rec.points:
        out += _primitive_row_block(list(q))
    return out


def _with_entries(rec: ProjectiveReconstruction, ents: list) -> ProjectiveReconstruction:
    """The same class as ``rec`` (finite cameras stay required for seed 000's :class:`Reconstruction`)."""
    m, k = rec.m, 0
    cams = []
    for _ in range(m):
        cams.append(Camera(Matrix([ents[k + 4 * r:k + 4 * r + 4] for r in range(3)])))
        k += 12
    pts = [Vector(ents[k + 4 * j:k + 4 * j + 4]) for j in range(rec.n)]
    return type(rec)(cams, pts)


def _max_entry(rec: Reconstruction) -> int:
    return max(abs(e) for e in _entries(rec))


def _reduce(rec: ProjectiveReconstruction) -> ProjectiveReconstruction:
    """Smaller entries by world homographies: (A H^{-1}, H Q) is a counterexample iff (A, Q) is (chirality up to a
    homography and signedness are invariant), so greedily apply elementary unimodular H = I + k e_i e_j^T
    (k = ±1) while the largest integer entry (cameras and points scaled to primitive integers) decreases.  A
    seed-000 :class:`Reconstruction` keeps finite cameras (a step that would make one infinite is skipped); a
    :class:`ProjectiveReconstruction` may pass through cameras at infinity."""
    from ..numbers import identity

    cur, best = rec, _max_entry(rec)
    for _ in range(200):
        improved = False
        for i in range(4):
            for j in range(4):
                if i == j:
                    continue
                for k in (1, -1):
                    rows = identity(4).rows()
                    rows[i] = rows[i] + identity(4).row(j) * k
                    H = Matrix.from_rows(rows)
                    try:
                        cand = cur.transformed(H)
                    except Exception:
                        continue
                    v = _max_entry(cand)
                    if v < best:
                        cur, best, improved = cand, v, True
        if not improved:
            break
    cams = [_reduce_camera(A) for A in cur.cameras]
    cur = type(cur)(cams, cur.points)
    return _with_entries(_replace_points(cur), _entries(_replace_points(cur)))


_SMALL_POINTS = None


def _small_points() -> list:
    """The nonzero integer 4-vectors with entries in [-3, 3], smallest maximum entry first."""
    global _SMALL_POINTS
    if _SMALL_POINTS is None:
        from itertools import product

        _SMALL_POINTS = sorted((Vector(v) for v in product(range(-3, 4), repeat=4) if any(v)),
                               key=lambda v: max(abs(x) for x in v))
    return _SMALL_POINTS


def _replace_points(rec: ProjectiveReconstruction) -> ProjectiveReconstruction:
    """Replace each point with an entry above 3 by the first small point with the same signs sigma_i that keeps a
    verified counterexample (only the signed systems of Theorem 6 matter, and they are re-decided)."""
    if not rec.is_signed():
        return rec
    sig = rec.signs()
    for k in sorted(range(rec.n), key=lambda k: -max(abs(x) for x in rec.points[k])):
        if max(abs(x) for x in Vector(_primitive_row_block(list(rec.points[k])))) <= 3:
            continue
        for q in _small_points():
            if all(rec.sigma_of(i, q) == s for i, s in enumerate(sig)):
                pts = list(rec.points)
                pts[k] = q
                cand = rec.with_points(pts)
                if _refutes(cand).ok:
                    rec = cand
                    break
    return rec


def _reduce_camera(A: Camera) -> Camera:
    """K A with K = [[*, *, *], [*, *, *], [0, 0, g]], g > 0, det K > 0: the Cramer centre (c_{KA} = det(K) c_A)
    and the third row (g A_3) are unchanged up to positive factors, hence so are w_ik, det G's sign, the principal
    ray up to a positive factor (n_{KA} = det(K) g n_A), the signs sigma_ik and the chirality question — for any
    rank-3 camera.  Rows are made primitive (positive factors) and rows 1-2 reduced greedily by adding
    ±(another row) while the largest entry decreases."""
    rows = [Vector(_primitive_row_block(list(A.matrix.row(r)))) for r in range(3)]
    for _ in range(100):
        best = max(abs(x) for r in rows for x in r)
        improved = False
        for r in (0, 1):
            for t in range(3):
                if t == r:
                    continue
                for k in (1, -1):
                    trial = list(rows)
                    trial[r] = Vector(_primitive_row_block(list(rows[r] + rows[t] * k)))
                    M = Matrix.from_rows(trial)
                    if M.rank() != 3 or sign(M[:, 0:3].det()) != sign(A.det_G):
                        continue
                    v = max(abs(x) for row in trial for x in row)
                    if v < best:
                        rows, best, improved = trial, v, True
        if not improved:
            break
    B = Camera(Matrix.from_rows(rows))
    # keep the orientation: B's third row and Cramer centre must be positive multiples of A's (else undo)
    return B if oriented_equal(B.row(2), A.row(2)) and oriented_equal(B.cramer_center, A.cramer_center) else A


def _gen(m):
    def generate(src):
        return signed_reconstruction(src, m=m, n=src.integer(1, 6), kind="generic", height=6)
    return generate


for _m, _word in ((3, "three"), (2, "two")):
    target(Target(
        name=f"chiral-domain/{_word}-view-signed-is-chiral",
        statement=f"every signed reconstruction with m = {_m} cameras can be made chiral by a homography",
        generate=_gen(_m), refutes=_refutes, to_data=_to_data, from_data=_from_data, entries=_entries,
        with_entries=_with_entries, reduce=_reduce))


def _gen_collinear(src):
    sigma = [src.choice((1, -1)) for _ in range(3)]
    return signed_reconstruction(src, m=3, n=src.integer(1, 4), kind="collinear", height=6, sigma=sigma)


target(Target(
    name="chiral-domain/three-collinear-view-signed-is-chiral",
    statement="every signed reconstruction with 3 cameras on a line can be made chiral by a homography",
    generate=_gen_collinear, refutes=_refutes, to_data=_to_data, from_data=_from_data, entries=_entries,
    with_entries=_with_entries, reduce=_reduce))


def _gen_any_cameras(m):
    def generate(src):
        if src.integer(0, 3) == 0:  # affine cameras (every centre at infinity), signed
            rec = reconstruction_at_infinity(src, m=m, n=src.integer(1, 6), family="affine", height=6)
            return sign_reconstruction(rec).signed
        return reconstruction_at_infinity(src, m=m, n=src.integer(1, 6), family="signed",
                                          kind=src.choice(("generic", "generic", "collinear")), height=6)
    return generate


for _m, _word in ((3, "three"), (2, "two")):
    target(Target(
        name=f"chiral-domain/{_word}-view-signed-is-chiral/any-rank-3-cameras",
        statement=f"every signed reconstruction with m = {_m} rank-3 cameras (det G = 0 allowed) can be made chiral "
                  "by a homography",
        generate=_gen_any_cameras(_m), refutes=_refutes, to_data=_to_data, from_data=_from_data_general,
        entries=_entries, with_entries=_with_entries, reduce=_reduce))
