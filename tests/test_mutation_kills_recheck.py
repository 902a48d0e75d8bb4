"""benchmarks/mutation.py ``--recheck``: which mutants a recheck re-runs after the code changed since the saved run.

The bug this pins (issue 14 item 4): the change detection compared today's source with the ``mutants/`` copy, which
mutmut rewrites from the source on every ``mutmut run`` (a recheck stopped at its budget, a partial run, a run by
hand): after one such run a function changed since the saved full run compared equal to itself and kept its stale
verdicts; and a function added since the saved run was never run (only functions of the old copy were compared),
so its mutants were missing from the counts.  The baseline is now the source hashes saved with the verdicts.
"""

from __future__ import annotations

import importlib.util
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("mutation_benchmark", ROOT / "benchmarks" / "mutation.py")
mutation = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mutation)

M = "exactchiral.cones.certificates"
SOURCE = '''
LIMIT = 10

def check(x):
    return x < LIMIT

class Box:
    SIDE = 2

    def area(self):
        return self.SIDE ** 2

def helper(y):
    return -y
'''


def hashes(source: str) -> dict:
    return mutation.source_function_hashes(M, source)


def test_function_names_follow_mutmuts_mangling():
    assert set(hashes(SOURCE)) == {f"{M}.x_check", f"{M}.x\u01c1Box\u01c1area", f"{M}.x_helper"}


def test_a_body_edit_changes_only_that_function():
    before, after = hashes(SOURCE), hashes(SOURCE.replace("return -y", "return y"))
    assert {f for f in before if before[f] != after[f]} == {f"{M}.x_helper"}


def test_a_changed_default_argument_is_a_change():
    before, after = hashes(SOURCE), hashes(SOURCE.replace("def helper(y)", "def helper(y=1)"))
    assert before[f"{M}.x_helper"] != after[f"{M}.x_helper"]


def test_a_changed_module_constant_changes_every_function_beside_it():
    before, after = hashes(SOURCE), hashes(SOURCE.replace("LIMIT = 10", "LIMIT = 11"))
    assert all(before[f] != after[f] for f in before)
    before, after = hashes(SOURCE), hashes(SOURCE.replace("SIDE = 2", "SIDE = 3"))
    assert {f for f in before if before[f] != after[f]} == {f"{M}.x\u01c1Box\u01c1area"}


def test_comments_and_formatting_are_no_change():
    assert hashes(SOURCE) == hashes(SOURCE.replace("return -y", "return -y  # negate").replace("x < LIMIT",
                                                                                                 "(x) < LIMIT"))


def test_the_mutants_copy_reads_the_orig_functions():
    copy = '''
LIMIT = 10
x_check__mutmut_orig_unused = None

def check(x):
    return trampoline()

def x_check__mutmut_orig(x):
    return x < LIMIT

def x_check__mutmut_1(x):
    return x <= LIMIT
'''
    got = mutation.source_function_hashes(M, copy, mutated=True)
    assert set(got) == {f"{M}.x_check"}


def _plan(saved, baseline, now, eq=()):
    return mutation.plan_recheck(saved, baseline, now, set(eq), lambda f: f.startswith(M))


def test_recheck_reruns_functions_changed_since_the_saved_run_even_after_the_copy_was_rewritten():
    saved = {f"{M}.x_check__mutmut_1": "killed", f"{M}.x_check__mutmut_2": "survived",
             f"{M}.x_helper__mutmut_1": "survived", f"{M}.x_helper__mutmut_2": "killed"}
    baseline = hashes(SOURCE)
    edited = SOURCE.replace("x < LIMIT", "x <= LIMIT")
    # whatever the mutants/ copy says now, the baseline is the source of the saved run
    survivors, changed, removed = _plan(saved, baseline, hashes(edited))
    assert changed == [f"{M}.x_check"]
    assert survivors == [f"{M}.x_helper__mutmut_1"]
    assert removed == []


def test_recheck_runs_functions_added_since_and_drops_deleted_ones():
    saved = {f"{M}.x_check__mutmut_1": "survived", f"{M}.x_helper__mutmut_1": "survived"}
    added = SOURCE + "\ndef fresh(z):\n    return z + 1\n"
    removed_helper = added.replace("def helper(y):\n    return -y\n", "")
    survivors, changed, removed = _plan(saved, hashes(SOURCE), hashes(removed_helper))
    assert changed == [f"{M}.x_fresh"]
    assert removed == [f"{M}.x_helper"]
    assert survivors == [f"{M}.x_check__mutmut_1"]


def test_recheck_skips_equivalents_and_out_of_scope_mutants():
    saved = {f"{M}.x_check__mutmut_1": "survived", f"{M}.x_check__mutmut_2": "no tests",
             "exactchiral.other.x_f__mutmut_1": "survived", f"{M}.x_check__mutmut_3": "killed"}
    survivors, changed, _ = _plan(saved, hashes(SOURCE), hashes(SOURCE), eq=[f"{M}.x_check__mutmut_1"])
    assert survivors == [f"{M}.x_check__mutmut_2"] and changed == []


def test_merge_replaces_the_changed_functions_verdicts_and_keeps_the_rest():
    saved = {f"{M}.x_check__mutmut_1": "killed", f"{M}.x_check__mutmut_2": "survived",
             f"{M}.x_helper__mutmut_1": "survived", f"{M}.x_helper__mutmut_2": "killed",
             f"{M}.x_gone__mutmut_1": "survived"}
    new = {f"{M}.x_check__mutmut_1": "survived", f"{M}.x_check__mutmut_3": "killed",  # the edited function today
           f"{M}.x_helper__mutmut_1": "not checked", f"{M}.x_helper__mutmut_2": "killed"}
    merged = mutation.merge_recheck(saved, new, [f"{M}.x_helper__mutmut_1"], [f"{M}.x_check"], [f"{M}.x_gone"])
    assert merged == {f"{M}.x_check__mutmut_1": "survived", f"{M}.x_check__mutmut_3": "killed",
                      f"{M}.x_helper__mutmut_1": "survived", f"{M}.x_helper__mutmut_2": "killed"}
    new[f"{M}.x_helper__mutmut_1"] = "killed"
    merged = mutation.merge_recheck(saved, new, [f"{M}.x_helper__mutmut_1"], [], [])
    assert merged[f"{M}.x_helper__mutmut_1"] == "killed" and merged[f"{M}.x_gone__mutmut_1"] == "survived"


def test_the_trust_core_hashes_of_this_checkout_are_complete():
    now = mutation.function_hashes(ROOT)
    for fn in ("exactchiral.cones.certificates.x_check_feasibility", "exactchiral.chirality.certify.x_check_yes",
               "exactchiral.cones.fourier_motzkin.x\u01c1FMRow\u01c1scaled", "exactchiral.cones.lp.x_solve_lp"):
        assert fn in now


def test_every_trust_core_test_file_is_in_the_mutation_selection():
    """A killing test that mutmut never runs kills nothing: the selection must name every checker and
    mutation-kill test file (this one excepted: it tests the tool, not the trust core)."""
    import tomllib

    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mutmut"]
    selected = set(cfg["pytest_add_cli_args_test_selection"])
    wanted = {f"tests/{p.name}" for p in (ROOT / "tests").glob("test_mutation_kills_*.py")} \
        | {f"tests/{p.name}" for p in (ROOT / "tests").glob("test_checkers_*.py")}
    wanted.discard("tests/test_mutation_kills_recheck.py")
    assert wanted <= selected, sorted(wanted - selected)
