"""Search targets (conjectures to refute) about chiral reconstructions, for :mod:`exactchiral.search`.

* ``chiral-domain/three-view-signed-is-chiral`` — "every signed reconstruction with m = 3 cameras can be made
  chiral" (false: seed 000 §5.1.2 says so after Theorem 9; Example 3 is its printed witness, see ERRATA E2).
  Instances come from the generic generators (cameras with random integer entries, a sign pattern sigma drawn
  first, then points with sign(n_i^T q_k) = sigma_i); no data from Example 3.
* ``chiral-domain/two-view-signed-is-chiral`` — the same for m = 2 (true by Theorem 9: a search finds nothing).
"""

from __future__ import annotations

from math import lcm

from ..claims.base import Outcome
from ..geometry import Arrangement, Camera
from ..numbers import Matrix, Vector
from ..search import Target, target
from . import certify
from .cheiral import make_chiral
from .reconstruction import Reconstruction
from .scenes import signed_reconstruction


def _refutes(rec: Reconstruction) -> Outcome:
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


def _primitive_row_block(entries: list) -> list:
    den = 1
    for x in entries:
        den = lcm(den, int(x.q))
    return [int(x.p) * (den // int(x.q)) for x in entries]


def _entries(rec: Reconstruction) -> list:
    """Integer entries: each camera and point scaled by a positive factor to integers (the same projective
    objects, and the same representatives' signs)."""
    out = []
    for A in rec.cameras:
        out += _primitive_row_block(A.matrix.entries())
    for q in rec.points:
        out += _primitive_row_block(list(q))
    return out


def _with_entries(rec: Reconstruction, ents: list) -> Reconstruction:
    m, k = rec.m, 0
    cams = []
    for _ in range(m):
        cams.append(Camera(Matrix([ents[k + 4 * r:k + 4 * r + 4] for r in range(3)])))
        k += 12
    pts = [Vector(ents[k + 4 * j:k + 4 * j + 4]) for j in range(rec.n)]
    return Reconstruction(Arrangement(cams), pts)


def _gen(m):
    def generate(src):
        return signed_reconstruction(src, m=m, n=src.integer(1, 6), kind="generic", height=6)
    return generate


for _m, _word in ((3, "three"), (2, "two")):
    target(Target(
        name=f"chiral-domain/{_word}-view-signed-is-chiral",
        statement=f"every signed reconstruction with m = {_m} cameras can be made chiral by a homography",
        generate=_gen(_m), refutes=_refutes, to_data=_to_data, from_data=_from_data, entries=_entries,
        with_entries=_with_entries))


def _gen_collinear(src):
    sigma = [src.choice((1, -1)) for _ in range(3)]
    return signed_reconstruction(src, m=3, n=src.integer(1, 4), kind="collinear", height=6, sigma=sigma)


target(Target(
    name="chiral-domain/three-collinear-view-signed-is-chiral",
    statement="every signed reconstruction with 3 cameras on a line can be made chiral by a homography",
    generate=_gen_collinear, refutes=_refutes, to_data=_to_data, from_data=_from_data, entries=_entries,
    with_entries=_with_entries))
