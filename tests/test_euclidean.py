"""Euclidean reconstructions and their chirality (seed 000 §5.2; exactchiral.chirality.euclidean)."""

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

import exactchiral.claims.chiral_domain.section5_2 as S52
from exactchiral import generate as gen
from exactchiral.chirality.domain import check_membership_certificate, check_membership_witness
from exactchiral.chirality.euclidean import (
    admissible_choices, check_euclidean_answer, euclidean_camera, euclidean_signed_reconstruction,
    homography_inverse, is_euclidean, is_euclidean_camera, is_euclidean_up_to_positive_scale, is_quasi_euclidean,
    is_rotation, lemma_9_vector, make_euclidean_chiral, normalise, normalising_similarity, printed_choices,
    r_corrected, r_printed, sign_step, theorem_10_corrected, theorem_10_exactly_one, theorem_10_printed,
    theorem_11_condition)
from exactchiral.chirality.reconstruction import Reconstruction
from exactchiral.claims.base import get_claim
from exactchiral.claims.proofs import run_proof
from exactchiral.claims.runner import run_claim
from exactchiral.errors import CameraError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Matrix, Vector

I34 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
seeds = st.integers(0, 2 ** 32 - 1)


def test_rotations_and_definition_8():
    src = gen.RandomSource(1)
    R = gen.rotation(src)
    assert is_rotation(R) and not is_rotation(-R) and not is_rotation(R * 2)
    A = Camera(Matrix([list(R.row(i)) + [i] for i in range(3)]))
    assert is_euclidean_camera(A) and is_quasi_euclidean(A)
    B = A.scaled(-1)  # [-R | -t]: quasi-Euclidean, det -1, not Euclidean
    assert is_quasi_euclidean(B) and not is_euclidean_camera(B) and not is_euclidean_up_to_positive_scale(B)
    assert is_euclidean_up_to_positive_scale(A.scaled(fmpq(3, 7))) and not is_quasi_euclidean(A.scaled(3))
    (C,), signs = sign_step([B])
    assert signs == [-1] and is_euclidean_camera(C) and C.principal_ray == B.principal_ray
    with pytest.raises(CameraError):
        sign_step([A.scaled(2)])
    with pytest.raises(CameraError):
        euclidean_camera(R * 2, [0, 0, 0])


def test_bad_input_is_refused():
    src = gen.RandomSource(2)
    with pytest.raises(CameraError):
        lemma_9_vector(Camera(I34))  # t = 0
    rec = Reconstruction([Camera([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), gen.euclidean_camera(src)],
                         [Vector([1, 2, 3, 1])])
    with pytest.raises(CameraError):
        make_euclidean_chiral(rec)  # first camera not Euclidean
    with pytest.raises(ValueError):
        normalising_similarity(Camera(I34), scale=-1)
    er = euclidean_signed_reconstruction(src, m=2, n=2, normalised=False)
    with pytest.raises(CameraError):
        admissible_choices(er)  # not normalised
    with pytest.raises(ValueError):
        make_euclidean_chiral(er, frame="world")


@settings(max_examples=25, deadline=None)
@given(seeds, st.sampled_from([1, fmpq(1, 3), 5]))
def test_normalisation_keeps_chirality(seed, scale):
    inst = S52.gen_general(gen.RandomSource(seed))
    rec = inst["reconstruction"]
    nrm = normalise(rec, scale)
    rn = nrm.reconstruction
    assert rn.cameras[0].matrix == Matrix(I34) and is_euclidean(rn)
    assert rec.sigma_matrix() == rn.sigma_matrix()
    from exactchiral.chirality.domain import decide_definition_1
    assert [decide_definition_1(q, rec.cameras).inside for q in rec.points] == \
        [decide_definition_1(q, rn.cameras).inside for q in rn.points]


def test_lemma_9_proof_and_choices():
    assert run_proof("chiral_domain_lemma_9")["ok"]
    A = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert lemma_9_vector(A) == Vector([-2, 0, 0])
    for v in ([0, 0, 0], [-2, 0, 0]):
        assert is_quasi_euclidean(Camera(A.matrix @ homography_inverse(v, fmpq(-5, 2))))
    assert not is_quasi_euclidean(Camera(A.matrix @ homography_inverse([2, 0, 0], 1)))
    names = [c.name for c in printed_choices(A)]
    assert names == ["H_1", "H_2", "H_3", "H_4"]
    # the last row of H_3 is r' (corrected), not the printed r
    assert printed_choices(A)[2].h == r_corrected(A) == Vector([2, 0, 0, 1]) and r_printed(A) == Vector([-2, 0, 0, 1])


@pytest.mark.parametrize("name", list(S52.THEOREM_10_COUNTEREXAMPLES))
def test_theorem_10_counterexamples(name):
    cam2, pts, printed, truth = S52.THEOREM_10_COUNTEREXAMPLES[name]
    rec = Reconstruction([Camera(I34), Camera(cam2)], [Vector(q) for q in pts])
    ans = make_euclidean_chiral(rec)
    assert theorem_10_printed(rec) == printed != truth == ans.possible == theorem_10_corrected(rec)
    assert S52.brute_force(rec)["possible"] == truth
    if truth:
        assert check_euclidean_answer(rec, ans) and ans.choice in ("H_3", "H_4")
        assert "twisted pair" in ans.description
    else:
        for ch, fail in ans.certificate["choices"].items():
            H = next(c for c in admissible_choices(rec) if c.name == ch)
            cams, _ = sign_step([Camera(A.matrix @ H.H_inv) for A in rec.cameras])
            q = H.H @ rec.points[fail["point"]]
            assert check_membership_certificate(q, Arrangement(cams), fail["definition_1_certificate"])


def test_exactly_one_reading():
    cam2, pts = S52.EXACTLY_ONE_COUNTEREXAMPLES["two of the four hold (q_4 > 0 and r^T q > 0), chiral by H_1"]
    rec = Reconstruction([Camera(I34), Camera(cam2)], [Vector(q) for q in pts])
    lit = theorem_10_exactly_one(rec)
    assert lit["count"] == 2 and not lit["exactly_one"] and lit["at_least_one"]
    ans = make_euclidean_chiral(rec)
    assert ans.possible and ans.choice == "H_1" and check_euclidean_answer(rec, ans)


def test_answer_in_the_users_frame():
    """Un-normalised, unsigned (but signable) input: the answer keeps A_1, its cameras are exactly Euclidean and
    its points in front (Definition 1 witnesses re-checked)."""
    found = 0
    for seed in range(40):
        src = gen.RandomSource(seed)
        rec = euclidean_signed_reconstruction(src, m=2, n=3, normalised=False)
        flipped = Reconstruction(rec.cameras, [q if k % 2 else -q for k, q in enumerate(rec.points)])
        ans = make_euclidean_chiral(flipped)
        if not ans.possible:
            rn = ans.normalised
            for ch in admissible_choices(rn):
                fail = ans.certificate["choices"][ch.name]
                cams, _ = sign_step([Camera(A.matrix @ ch.H_inv) for A in rn.cameras])
                assert check_membership_certificate(ch.H @ rn.points[fail["point"]], Arrangement(cams),
                                                    fail["definition_1_certificate"])
            continue
        found += 1
        assert check_euclidean_answer(flipped, ans)
        assert ans.transformed.cameras[0].matrix == rec.cameras[0].matrix
        assert all(is_euclidean_camera(A) for A in ans.transformed.cameras)
        assert all(check_membership_witness(q, ans.transformed.cameras, w)
                   for q, w in zip(ans.transformed.points, ans.witnesses))
        nrm = make_euclidean_chiral(flipped, frame="normalised")
        assert nrm.transformed.cameras[0].matrix == Matrix(I34) and check_euclidean_answer(flipped, nrm)
    assert found >= 10


def test_checker_can_fail():
    cam2, pts = S52.EXACTLY_ONE_COUNTEREXAMPLES["two of the four hold (q_4 > 0 and r^T q > 0), chiral by H_1"]
    rec = Reconstruction([Camera(I34), Camera(cam2)], [Vector(q) for q in pts])
    ans = make_euclidean_chiral(rec)
    ans.camera_signs = [-s for s in ans.camera_signs]
    assert not check_euclidean_answer(rec, ans)
    ans.camera_signs = [-s for s in ans.camera_signs]
    ans.H = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]])  # H_2 does not work here
    assert not check_euclidean_answer(rec, ans)


@settings(max_examples=30, deadline=None)
@given(seeds, st.sampled_from([2, 2, 3, 4]))
def test_corrected_theorems_agree_with_the_answer(seed, m):
    src = gen.RandomSource(seed)
    rec = euclidean_signed_reconstruction(src, m=m, n=src.integer(1, 5))
    ans = make_euclidean_chiral(rec)
    cond = theorem_10_corrected(rec) if m == 2 else theorem_11_condition(rec)
    assert ans.possible == cond
    if ans.possible:
        assert check_euclidean_answer(rec, ans)
    if m > 2:
        assert [c.name for c in admissible_choices(rec)] == ["H_1", "H_2"]


def test_no_finite_example():
    for name, inst in S52.NO_FINITE_EXAMPLES.items():
        assert S52.check_no_finite(inst).ok, name


@pytest.mark.parametrize("cid,status", [
    ("chiral-domain/definition-8", "verified"), ("chiral-domain/lemma-9", "proved"),
    ("chiral-domain/section-5.2/homographies-58-61", "verified"), ("chiral-domain/lemma-10", "verified"),
    ("chiral-domain/theorem-11", "verified"), ("chiral-domain/section-5.2/no-finite-reconstruction", "verified"),
    ("chiral-domain/section-5.2/normalisation", "verified")])
def test_claims(cid, status):
    r = run_claim(get_claim(cid), seed=3, instances=4)
    assert r["status"] == status, r["detail"]


@pytest.mark.parametrize("cid", ["chiral-domain/theorem-10", "chiral-domain/theorem-10/proof-last-rows",
                                 "chiral-domain/theorem-10/equivalently"])
def test_errata_claims(cid):
    """The printed statement fails (evidence confirmed) and the corrected one holds on instances.  (That the
    erratum has its ERRATA.md entry is checked by tests/test_claims_cli.py.)"""
    from exactchiral.claims.runner import instance_source

    c = get_claim(cid)
    ev = c.erratum.evidence()
    assert ev.ok, ev.detail
    for i in range(4):
        out = c.check(c.generate(instance_source(3, cid, i)))
        assert out.ok, out.detail
