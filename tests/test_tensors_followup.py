"""Issue 9 / 10 follow-up: the compiled Table 1 map, the new claims (5.7), (5.23), §7.4 4 C(m,3), §7.6 types,
§7.8 line count, §11.1 X6, the float hooks, and the external F cross-check (skipped without OpenCV)."""

from __future__ import annotations

import random
from itertools import permutations

import numpy as np
import pytest

from exactchiral.claims.hartley_mundy import part5 as h5
from exactchiral.claims.triggs import lines as tl
from exactchiral.claims.triggs import section7_6_8 as t768
from exactchiral.generate import RandomSource
from exactchiral.tensors import grassmann_identities as gi
from exactchiral.tensors.instances import generic_cameras
from exactchiral.tensors.joint_image import JointImage, _all_minors, _int_rows


def _scalar_rows(x_row, which="corrected"):
    """The scalar row code on one input vector (the 126 variables of the compiled map)."""
    var = gi._input_variables()
    vals = {key: x_row[i] for i, (key, _) in enumerate(var)}
    R3 = range(3)
    F = {(a, b): [[vals["F", a, b, A, B] for B in R3] for A in R3] for a, b in ((0, 1), (0, 2), (1, 2))}
    G = {(a, b, c): [[[vals["G", a, b, c, A, B, C] for C in R3] for B in R3] for A in R3]
         for a, b, c in ((0, 1, 2), (1, 0, 2), (2, 0, 1))}
    e = {(a, b): [vals["e", a, b, A] for A in R3] for a in R3 for b in R3 if a != b}
    t = gi.TripleTensors(F, G, e, 0)
    fn = gi.corrected if which == "corrected" else gi.printed
    return {(n, free): v for n in gi.row_names() for free, v in fn(n, t).items()}


@pytest.mark.parametrize("which", ["corrected", "printed"])
def test_compiled_rows_equal_the_row_code_on_random_tensors(which):
    # random (non-Grassmannian) inputs: the residuals are nonzero, so equality is a real comparison
    rng = random.Random(7)
    X = np.array([[rng.randint(-30, 30) for _ in range(126)] for _ in range(3)], dtype=object)
    C = gi.compile_rows(which=which)
    R = C.evaluate(X)
    for n in range(3):
        ref = _scalar_rows(list(X[n]), which)
        got = {c: R[n, j] for j, c in enumerate(C.components)}
        assert sum(1 for v in got.values() if v != 0) > 1000
        assert all(ref[c] == got[c] for c in got)
        assert all(ref[c] == 0 for c in ref if c not in got)       # the dropped components are identically 0
    assert len(C.components) + C.zero_components == sum(3 ** len(gi.FREE[r].split()) for r in gi.row_names())


def test_batch_inputs_and_evaluation_on_cameras():
    cams = generic_cameras(random.Random(4), 4, height=30)
    rows, den = _int_rows(JointImage(cams).cameras)
    minors = _all_minors(rows, 4)
    tris = list(permutations(range(4), 3))
    X = gi.batch_inputs_from_minors(minors, tris)
    J = JointImage(cams)
    assert (gi.batch_inputs(lambda ix: 24 * J.component(*ix), tris) == X).all()
    assert not (gi.evaluate_batch(X) != 0).any()
    # the printed rows fail (errata E16, E17) and a perturbed entry breaks the corrected ones
    assert (gi.evaluate_batch(X, which="printed") != 0).any()
    X[3, 17] += 1
    bad = gi.evaluate_batch(X) != 0
    assert bad[3].any() and not bad[np.arange(len(tris)) != 3].any()


def test_line_constraint_total_4_binom_m_3():
    for m, want in ((3, 4), (4, 16), (6, 80)):
        r = tl.line_form_rank(generic_cameras(random.Random(m), m))
        assert r["rank_grassmannian"] == r["rank_minors"] == r["rank_union"] == want


def _run(gen, check, n, seed=0):
    outs = [check(gen(RandomSource(seed=seed + k))) for k in range(n)]
    assert all(o.ok for o in outs), [o.detail for o in outs if not o.ok]
    assert any(not o.vacuous for o in outs)
    return outs


def test_equation_5_7_corrected_and_printed():
    outs = _run(h5.gen_5_7, h5.check_5_7, 30)
    assert any(o.evidence.get("zero_denominator") for o in outs if not o.vacuous)
    assert any(o.evidence.get("kind") == "infinity" for o in outs if not o.vacuous)
    assert h5.evidence_5_7().ok


def test_equation_5_23_invariance():
    _run(h5.gen_5_23, h5.check_5_23, 6)


def test_section_7_8_line_count_erratum():
    outs = _run(t768.gen_3d2d_lines, t768.check_3d2d_lines, 8)
    assert all(o.evidence["contravariant_rank"] == 3 and o.evidence["covariant_rank"] == 3 for o in outs)
    assert t768.evidence_3d2d_lines().ok


def test_constraint_types_and_epipolar_lines():
    _run(t768.gen_types, t768.check_types, 4)
    outs = _run(tl.gen_epipolar_line, tl.check_epipolar_line, 12)
    kinds = {o.evidence["kind"] for o in outs if not o.vacuous}
    assert kinds == {"epipolar-plane", "trifocal-plane", "collinear"}


def test_float_hooks_report_sign_agreement():
    inst = h5.gen_table(3)(RandomSource(seed=3))
    assert h5.float_table_1(inst).agree
    assert h5.float_5_18(h5.gen_table(2)(RandomSource(seed=3))).agree


def test_crosscheck_fundamental_opencv():
    import cv2  # noqa: F401  (the test extra installs OpenCV: this cross-check must run, not skip)
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    import crosscheck_fundamental as cf

    F, Ft, p1, p2 = cf.exact_instance(random.Random(1), 20)
    Fx = cf.opencv_F(p1, p2)
    assert cf.projective_difference(Fx, F) < 1e-4
    assert cf.projective_difference(Fx, F.T) > 1e-2
