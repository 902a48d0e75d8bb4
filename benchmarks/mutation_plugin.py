"""pytest plugin for the mutation run (benchmarks/mutation.py loads it through ``[tool.mutmut] pytest_add_cli_args``).

Two things, both only under mutation (nothing here runs in CI):

* Each property test runs at most ``MUTATION_MAX_EXAMPLES`` hypothesis examples (default 20; the suite's own
  settings go up to 200): a mutant that changes an answer is almost always caught within the first examples, and a
  surviving mutant costs the time of every test that covers it.  The stats run, the clean run and every mutant run
  use the same cap, so mutmut's time estimates (and its timeouts) are measured with it.
* A per-test CPU limit while a mutant is active: a test that uses more than ``LIMIT_FACTOR`` (10) times its CPU
  time of the unmutated stats run (its wall time there, an upper bound) plus ``LIMIT_CONSTANT`` (2) s fails with
  :class:`MutantTestTimeout`.  mutmut's own limit is per mutant, (the sum of *all* its tests' times + 2 s) x 3 of
  wall time, so a mutant that makes one test loop forever (a parser that no longer rejects a 10^6-digit number, a
  pivoting rule that cycles) cost 17-23 s each in the 2026-12 runs; with this limit it costs at most ~2-7 s.  The
  verdict is the same one mutmut gives a timeout (detected: the mutant made a test hang), and the limit is on CPU
  time (``ITIMER_PROF``), so a loaded machine does not turn a slow survivor into a kill.  The exception is a
  ``BaseException`` so that hypothesis does not catch it and start shrinking (which would hang again).
"""

from __future__ import annotations

import json
import os
import pathlib
import signal

import pytest
from hypothesis import settings

CAP = int(os.environ.get("MUTATION_MAX_EXAMPLES", "20"))
LIMIT_FACTOR = float(os.environ.get("MUTATION_TEST_LIMIT_FACTOR", "10"))
LIMIT_CONSTANT = float(os.environ.get("MUTATION_TEST_LIMIT_CONSTANT", "2"))

_DURATIONS: dict | None = None


class MutantTestTimeout(BaseException):
    """A test ran past its CPU limit under a mutant (the mutant made it hang)."""


def pytest_collection_modifyitems(items):
    for item in items:
        fn = getattr(item, "obj", None)
        s = getattr(fn, "_hypothesis_internal_use_settings", None)
        if s is not None and hasattr(fn, "hypothesis") and s.max_examples > CAP:
            fn._hypothesis_internal_use_settings = settings(s, max_examples=CAP)


def _durations() -> dict:
    """{test id: seconds} of mutmut's stats run (``mutmut-stats.json`` in the mutants directory, the cwd)."""
    global _DURATIONS
    if _DURATIONS is None:
        try:
            _DURATIONS = json.loads(pathlib.Path("mutmut-stats.json").read_text(encoding="utf-8"))["duration_by_test"]
        except (OSError, ValueError, KeyError):
            _DURATIONS = {}
    return _DURATIONS


def _timeout(signum, frame):
    raise MutantTestTimeout("the test ran past its CPU limit under this mutant")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    seconds = _durations().get(item.nodeid) if "__mutmut_" in os.environ.get("MUTANT_UNDER_TEST", "") else None
    if seconds is None:
        yield
        return
    old = signal.signal(signal.SIGPROF, _timeout)
    signal.setitimer(signal.ITIMER_PROF, LIMIT_FACTOR * seconds + LIMIT_CONSTANT, 0.5)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, old)
