"""Every claim with a generator is a search target that runs (issue 19, "Tests and benchmark"): 20 tries each, no
crash, no hit on a claim the catalogue verifies; and the printed forms of five errata are refuted from scratch by
``search`` (the generator's own draws, no witness handed in), the hit shrunk and re-checked from its file."""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor

import pytest

from exactchiral import search as S
from exactchiral.search.claims import claim_target, searchable_claims

TRIES = 20
#: the printed forms the issue names: seed 000 Theorem 10, Lemma 1 (6) and Remark 4, seed 001 Table 1 T13,
#: seed 002 (5.7)
PRINTED_FORMS = ["chiral-domain/theorem-10", "chiral-domain/lemma-1", "chiral-domain/remark-4", "triggs/table-1/T13",
                 "hartley-mundy/equation-5.7"]


def _search_one(claim_id: str) -> tuple:
    """(claim id, is an erratum, hit, tries, the hit's detail or the crash) for a 20-try search at seed 0."""
    from exactchiral.claims.base import get_claim

    c = get_claim(claim_id)
    try:
        r = S.search(claim_id, seed=0, max_tries=TRIES)
    except Exception as exc:  # a crash is what this test is for: report it with the claim's id
        return claim_id, c.erratum is not None, None, 0, f"{type(exc).__name__}: {exc}"
    return claim_id, c.erratum is not None, r.hit, r.tries, (r.outcome.detail if r.hit else "")


def test_every_claim_with_a_generator_is_searched_without_a_crash_or_a_hit_on_a_verified_claim():
    ids = sorted(c.id for c in searchable_claims())
    assert len(ids) > 300
    workers = min(2, os.cpu_count() or 1)
    with ProcessPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(_search_one, ids, chunksize=4))
    crashed = [(i, d) for i, _, hit, _, d in results if hit is None]
    assert not crashed, f"searches that crashed: {crashed}"
    short = [(i, n) for i, _, hit, n, _ in results if not hit and n != TRIES]
    assert not short, f"searches that stopped before {TRIES} tries without a hit: {short}"
    new = [(i, d) for i, erratum, hit, _, d in results if hit and not erratum]
    assert not new, f"a verified claim fails under search (a new erratum candidate): {new}"


@pytest.mark.parametrize("claim_id", PRINTED_FORMS)
def test_a_printed_form_is_refuted_from_scratch(claim_id, tmp_path):
    tgt = claim_target(claim_id)
    assert tgt.kind == "claim-erratum"
    r = S.search(claim_id, seed=0, max_tries=200)
    assert r.hit, f"{claim_id}: the printed form survived 200 tries"
    files = S.write_hit(tgt, r.instance, r.outcome, tmp_path, "hit", draws=r.draws)
    assert S.recheck_file(files["json"]).ok
    # shrinking (bounded here: the default 3000 re-checks per stage take a minute or more on these checks) keeps a
    # verified counterexample, which re-checks from its own file
    inst, out = S.shrink(tgt, r, max_evals=40)
    assert out.ok, "the shrunk instance must still refute the printed form"
    assert S.recheck_file(S.write_hit(tgt, inst, out, tmp_path, "shrunk", draws=r.shrunk_draws)["json"]).ok
    # and the same instance satisfies the corrected statement the claim verifies (where its hypothesis holds)
    from exactchiral.claims.base import get_claim

    c = get_claim(claim_id)
    if c.hypothesis is None or c.hypothesis(r.instance):
        assert c.check(r.instance).ok, f"{claim_id}: the corrected statement fails on the printed form's counterexample"
