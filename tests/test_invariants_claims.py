"""The Part III claims (seed 002 §3): every claim runs to its expected status on a small run, the errata's printed
forms fail on their witnesses, and the checks reject instances on which the statement is false."""

from __future__ import annotations

import pytest
from flint import fmpq

from exactchiral.claims import all_claims, get_claim
from exactchiral.claims.hartley_mundy import part3_algebraic as alg
from exactchiral.claims.hartley_mundy import part3_tables as tab
from exactchiral.claims.hartley_mundy import part3_transversals as trv
from exactchiral.claims.runner import instance_source, run_claim

PART3 = [c for c in all_claims() if c.module and ".part3" in c.module]


def test_part3_has_its_claims():
    ids = {c.id for c in PART3}
    assert len(PART3) >= 40
    for must in ("hartley-mundy/equation-3.1", "hartley-mundy/lemma-3.1", "hartley-mundy/lemma-3.2",
                 "hartley-mundy/theorem-3.3", "hartley-mundy/proposition-3.4", "hartley-mundy/equation-3.13",
                 "hartley-mundy/equation-3.15", "hartley-mundy/table-3.18", "hartley-mundy/table-3.19",
                 "hartley-mundy/section-3.1/strategy", "hartley-mundy/section-3.1.2/isotropy"):
        assert must in ids


@pytest.mark.parametrize("c", PART3, ids=lambda c: c.id)
def test_claim_reaches_its_status(c):
    rec = run_claim(c, seed=7, instances=3)
    want = "erratum" if c.erratum is not None else c.expected
    assert rec["status"] == want, (rec["detail"], rec.get("evidence"))


@pytest.mark.parametrize("c", [c for c in PART3 if c.erratum is not None], ids=lambda c: c.id)
def test_erratum_printed_form_fails_on_its_witness_and_holds_where_corrected(c):
    assert c.erratum.confirm().ok
    assert c.erratum.kind in ("error", "typo", "reading")


def test_table_checks_can_fail():
    assert not tab.check_318({"table": tab.TABLE_3_19}).ok
    assert not tab.check_319({"table": tab.TABLE_3_18}).ok


def test_3_13_check_rejects_a_wrong_pairing():
    inst = {"lines": trv.printed_points(2, 3), "alpha": fmpq(3), "beta": fmpq(5), "drawn": "printed points"}
    assert not trv.check_3_13(inst).ok  # the lines are built with alpha = 2, beta = 3


def test_3_14_check_sees_the_constant(monkeypatch):
    """(3.14) is an identity in the cameras and the image lines (the proof), so what the check can get wrong is the
    constant: with F scaled by 2 (k = -1/2) it fails."""
    inst = alg.gen_lines_two_views(instance_source(0, "t", 1))
    assert alg.check_3_14(inst).ok
    real = alg.fundamental_matrix
    monkeypatch.setattr(alg, "fundamental_matrix", lambda A, B: real(A, B) * 2)
    assert not alg.check_3_14(inst).ok


def test_the_claims_are_fast_enough():
    """The Part III claims' default run: their generated instances are small (a budget guard, measured in CPU
    seconds; the real figures are in the report)."""
    import time

    t = time.process_time()
    for cid in ("hartley-mundy/theorem-3.3", "hartley-mundy/equation-3.13"):
        assert run_claim(get_claim(cid))["status"] in ("verified", "erratum")
    assert time.process_time() - t < 20
