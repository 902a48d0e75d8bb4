"""Seed 001 (Triggs) Note 2, §11.1 C44 and X4 (issue 27)."""

from __future__ import annotations

import pytest

from exactchiral.claims import get_claim
from exactchiral.claims.runner import run_claim
from exactchiral.claims.triggs import notes
from exactchiral.generate import RandomSource
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors.joint_image import JointImage


@pytest.mark.parametrize("cid, status", [("triggs/note-2/transfer-through-a-line", "verified"),
                                         ("triggs/note-2/line-of-solutions", "verified"),
                                         ("triggs/note-2/epipolar-intersection", "erratum"),
                                         ("triggs/section-11.1/det-f", "proved"),
                                         ("triggs/section-11.1/linear-f", "verified"),
                                         ("triggs/section-3/coincident-centres", "verified")])
def test_claims_run_to_their_status(cid, status):
    r = run_claim(get_claim(cid), seed=4)
    assert r["status"] == status, r["detail"]
    assert "shortfall" not in r, r.get("shortfall")


def _inst(kind, lkind, seed=0):
    for k in range(200):
        inst = notes.gen_note2(RandomSource(seed=1000 * seed + k))
        if inst["x2_kind"] == kind and inst["l2_kind"] == lkind and notes._generic_triple(inst):
            return inst
    raise AssertionError("no such instance")


def test_transfer_through_the_epipolar_line_is_zero():
    inst = _inst("match", "epipolar-line")
    G = JointImage(inst["cameras"]).trifocal(0, 1, 2)
    assert notes.transfer_through_line(G, inst["x1"], inst["l2"]).is_zero()
    assert notes.check_transfer_through_line(inst).ok


def test_checks_reject_a_wrong_transfer(monkeypatch):
    """With the contraction on the wrong index (l_{A_3} instead of l_{A_2}: a well-formed but wrong transfer) the
    check fails; with the right one it holds."""
    inst = _inst("random", "random")
    assert notes.check_transfer_through_line(inst).ok
    monkeypatch.setattr(notes, "transfer_through_line", lambda G, x1, l2: G.contract(x1, None, l2))
    assert not notes.check_transfer_through_line(inst).ok


def test_the_pencil_sweeps_the_epipolar_line():
    inst = _inst("random", "random")
    J = JointImage(inst["cameras"])
    G = J.trifocal(0, 1, 2)
    x1, x2 = inst["x1"], inst["x2"]
    sols = [notes.transfer_through_line(G, x1, x2.cross(Vector(v))) for v in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]
    assert Matrix.from_rows(sols).rank() == 2
    ep3 = J.fundamental(0, 2).T @ x1
    assert all(ep3.dot(s) == 0 for s in sols)
    assert notes.check_line_of_solutions(inst).direction == "if"


def test_det_f_rejects_a_fake_kernel_vector():
    F = Matrix([[1, 2, 3], [0, 1, 4], [5, 6, 0]])
    assert F.det() != 0
    assert not notes.check_det_f({"F": F, "e": Vector([1, 1, 1]), "kind": "fake"}).ok


def test_coincident_centres_rejects_distinct_centres():
    inst = notes.gen_coincident(RandomSource(seed=3))
    assert notes.check_coincident_centres(inst).ok
    from exactchiral.tensors.instances import generic_cameras

    cams = generic_cameras(RandomSource(seed=4), len(inst["cameras"]))
    assert not notes.check_coincident_centres(dict(inst, cameras=cams)).ok


def test_epipolar_intersection_witness_and_iff():
    w = notes.witness_prediction()
    assert not notes.printed_prediction(w).ok and notes.check_epipolar_intersection(w).ok
    kinds = {}
    for k in range(60):
        inst = notes.gen_prediction(RandomSource(seed=k))
        if notes._generic_triple(inst):
            out = notes.check_epipolar_intersection(inst)
            assert out.ok, (k, inst["kind"], out.detail)
            kinds.setdefault(inst["kind"], set()).add(out.direction)
    assert kinds["trifocal-lines"] == {"only_if"} and kinds["random"] == {"if"}
