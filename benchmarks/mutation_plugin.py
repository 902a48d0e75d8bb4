"""pytest plugin for the mutation run (benchmarks/mutation.py loads it through ``[tool.mutmut] pytest_add_cli_args``).

Under mutation each property test runs at most ``MUTATION_MAX_EXAMPLES`` hypothesis examples (default 20; the
suite's own settings go up to 200): a mutant that changes an answer is almost always caught within the first
examples, and a surviving mutant costs the time of every test that covers it, so this is what lets the whole
trust core run within the 60-minute budget on 2 cores.  The stats run, the clean run and every mutant run use the
same cap, so mutmut's time estimates (and its timeouts) are measured with it.  Nothing here runs in CI.
"""

from __future__ import annotations

import os

from hypothesis import settings

CAP = int(os.environ.get("MUTATION_MAX_EXAMPLES", "20"))


def pytest_collection_modifyitems(items):
    for item in items:
        fn = getattr(item, "obj", None)
        s = getattr(fn, "_hypothesis_internal_use_settings", None)
        if s is not None and hasattr(fn, "hypothesis") and s.max_examples > CAP:
            fn._hypothesis_internal_use_settings = settings(s, max_examples=CAP)
