"""Seed 000 §5.1 as property tests: the cheiral-inequality solver finds a verified chiral H for every
reconstruction of a chiral scene, Theorem 9 holds for two views, every certificate verifies (and tampered ones
do not), and the linear reduction of Theorem 6 agrees with the printed quadratic sets at sampled h."""

from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import strategies as xst
from exactchiral.chirality import certify
from exactchiral.chirality.cheiral import check_reduction_at, in_printed_S, make_chiral
from exactchiral.chirality.reconstruction import sign_reconstruction
from exactchiral.generate import ARRANGEMENT_KINDS


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(ARRANGEMENT_KINDS), st.integers(2, 5), st.integers(1, 6), st.data())
def test_scenes_are_always_made_chiral(kind, m, n, data):
    rec = data.draw(xst.reconstructions("scene", m=m, n=n, kind=kind))
    ans = make_chiral(rec)
    assert ans.possible and ans.strict
    assert certify.check_yes(rec.cameras, rec.points, ans.H)
    assert in_printed_S(rec, ans.h, 1 if ans.delta > 0 else 2)


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(("scene", "signed", "random")), st.integers(1, 6), st.data())
def test_theorem_9_two_views(family, n, data):
    rec = data.draw(xst.reconstructions(family, m=2, n=n, kind=data.draw(st.sampled_from(("generic",
                                                                                         "collinear")))))
    same_sign = len({rec.cameras[0].principal_ray.dot(q) * rec.cameras[1].principal_ray.dot(q) > 0
                     for q in rec.points}) == 1
    ans = make_chiral(rec)
    assert ans.possible == same_sign
    assert (certify.check_yes(rec.cameras, rec.points, ans.H) if ans.possible
            else certify.check_no(rec.cameras, rec.points, ans.certificate))


@settings(max_examples=30, deadline=None)
@given(st.integers(3, 5), st.integers(1, 5), st.data())
def test_certificates_verify_and_tampering_is_caught(m, n, data):
    rec = data.draw(xst.reconstructions("signed", m=m, n=n,
                                        kind=data.draw(st.sampled_from(("generic", "collinear")))))
    ans = make_chiral(rec)
    if ans.possible:
        assert certify.check_yes(rec.cameras, rec.points, ans.H)
        # tampering: the last row of H sent through a camera centre makes that camera infinite
        from exactchiral.numbers import Matrix, Vector

        c = rec.cameras.centers[0]
        k = next(i for i in range(4) if c[i] != 0)
        h = list(ans.h)
        h[k] = h[k] - ans.h.dot(c) / c[k]  # now h^T c_1 = 0
        rows = ans.H.rows()[:3] + [Vector(h)]
        bad = Matrix.from_rows(rows)
        if bad.det() != 0:
            assert not certify.check_yes(rec.cameras, rec.points, bad)
    else:
        assert certify.check_no(rec.cameras, rec.points, ans.certificate)
        if "T1" in ans.certificate:
            c = ans.certificate["T1"]
            from exactchiral.cones.systems import Motzkin
            from exactchiral.numbers import Vector

            # one multiplier raised by one: A^T y changes by that (nonzero) row, so the certificate is wrong
            # (raising every multiplier by one is not a tampering: the all-ones vector can be a certificate)
            tampered = dict(ans.certificate)
            ys = list(c.y_strict)
            ys[0] += 1
            tampered["T1"] = Motzkin(Vector(ys), c.y_nonstrict, c.y_equal)
            assert not certify.check_no(rec.cameras, rec.points, tampered)


@settings(max_examples=30, deadline=None)
@given(st.integers(2, 4), st.integers(1, 4), xst.homographies(), st.data())
def test_theorem_6_reduction_pointwise(m, n, H, data):
    rec = data.draw(xst.reconstructions("scene", m=m, n=n))
    rs = sign_reconstruction(rec).signed
    assert check_reduction_at(rs, H.row(3))
    ans = make_chiral(rs)
    assert check_reduction_at(rs, ans.h)
