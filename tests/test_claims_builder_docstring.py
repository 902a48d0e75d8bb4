"""The builder's short forms (issue 18 item 1): a claim's statement from its check's docstring, an erratum's printed
statement from its printed_check's docstring, families registered from tables of rows."""

import importlib
import inspect

import pytest

from exactchiral.claims import base
from exactchiral.claims.base import Erratum, Outcome, Source, checks, docstring_statement


def _ok(inst) -> Outcome:
    return Outcome(True, "", {})


def test_docstring_statement_is_the_first_paragraph_joined():
    def f(inst):
        """The first line
        and its continuation,   kept as written inside a line.

        How it is checked: not part of the statement."""
    assert docstring_statement(f) == "The first line and its continuation,   kept as written inside a line."


def test_docstring_statement_needs_a_docstring():
    def f(inst):
        return None
    with pytest.raises(ValueError, match="no docstring"):
        docstring_statement(f)


def test_checks_takes_the_statement_from_the_docstring_and_an_explicit_one_wins():
    try:
        @checks("x/docstring-statement", Source("000", "§0", "test"), "remark", examples={"one": {}})
        def check_a(inst) -> Outcome:
            """A statement over
            two lines.

            The method."""
            return _ok(inst)

        @checks("x/explicit-statement", Source("000", "§0", "test"), "remark", "The explicit one.",
                examples={"one": {}})
        def check_b(inst) -> Outcome:
            """Not the statement."""
            return _ok(inst)

        assert base.REGISTRY["x/docstring-statement"].statement == "A statement over two lines."
        assert base.REGISTRY["x/explicit-statement"].statement == "The explicit one."
        assert check_a({}).ok and check_a.__name__ == "check_a"   # the function is returned unchanged
        with pytest.raises(ValueError, match="no docstring"):
            checks("x/no-statement", Source("000", "§0", "test"), "remark", examples={"one": {}})(lambda inst: None)
    finally:
        for k in ("x/docstring-statement", "x/explicit-statement", "x/no-statement"):
            base.REGISTRY.pop(k, None)


def test_erratum_printed_from_the_printed_check_docstring():
    def printed(inst) -> Outcome:
        """As printed: 1 = 2.

        It fails everywhere."""
        return Outcome(False, "1 != 2", {})

    e = Erratum(corrected="1 = 1", errata_id="E0 test", kind="typo", printed_check=printed, witness={})
    assert e.printed == "As printed: 1 = 2."
    assert Erratum(printed="given", corrected="", errata_id="E0 test", kind="typo", printed_check=printed,
                   witness={}).printed == "given"
    assert e.confirm().ok
    with pytest.raises(ValueError, match="printed statement"):
        Erratum(corrected="", errata_id="E0 test", evidence=lambda: Outcome(True, "", {}))
    with pytest.raises(ValueError, match="errata_id"):
        Erratum(printed="p", corrected="c", printed_check=printed, witness={})


def test_every_claim_has_a_one_paragraph_statement_and_errata_their_printed_text():
    for c in base.all_claims():
        assert c.statement and c.statement == c.statement.strip() and "\n" not in c.statement, c.id
        if c.erratum is not None:
            assert c.erratum.printed and "\n" not in c.erratum.printed, c.id


def test_families_registered_from_tables_keep_their_ids_greppable():
    """The rows of the tables that register families name their claims' ids in full."""
    from exactchiral.claims.hartley_mundy import part2_4_experiments, part6_tables
    from exactchiral.claims.hartley_mundy.part4 import section4_6

    for module, rows in ((part2_4_experiments, part2_4_experiments.GRAPHS),
                         (part6_tables, part6_tables.SIMULATED_TABLES),
                         (section4_6, section4_6.JACOBIAN_PROPOSITIONS)):
        src = inspect.getsource(importlib.import_module(module.__name__))
        for row in rows:
            cid = row[0]
            assert f'"{cid}"' in src and base.get_claim(cid).module == module.__name__, cid


def test_a_graph_row_check_is_named_after_its_claim_and_checks_its_kept_conclusions():
    from exactchiral.claims.hartley_mundy import part2_4_experiments as exps

    check = base.get_claim("hartley-mundy/section-2.4.5/graph-1").check
    assert check.__name__ == "check_graph_1"
    rows = [("kept", True, 1), ("dropped", False, 2)]
    made = exps._conclusions_check("x/graph-0", lambda seed: seed, lambda run: rows, {"kept"})
    assert made({"seed": 0}).ok
    refuted = exps._conclusions_check("x/graph-0", lambda seed: seed, lambda run: rows, None)
    assert not refuted({"seed": 0}).ok and "dropped" in refuted({"seed": 0}).detail
