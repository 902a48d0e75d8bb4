"""Shared test configuration.

* A modest, derandomized hypothesis profile, loaded by default (``HYPOTHESIS_PROFILE=thorough python -m pytest`` runs every
  property test on many more examples).
* The proof-result cache (``$XDG_CACHE_HOME/exactchiral``) points into a temporary directory for the whole
  session, inherited by the CLI subprocesses: tests neither read the user's recorded proofs nor write to them.
"""

import os
import shutil
import tempfile

import pytest
from hypothesis import HealthCheck, settings

# derandomize: the suite draws the same examples on every run, so a CI run is reproducible; the "thorough"
# profile (outside CI) explores with fresh random draws
settings.register_profile("ci", max_examples=50, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("thorough", max_examples=1000, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session", autouse=True)
def _private_cache_dir():
    old = os.environ.get("XDG_CACHE_HOME")
    d = tempfile.mkdtemp(prefix="exactchiral-test-cache-")
    os.environ["XDG_CACHE_HOME"] = d
    yield d
    if old is None:
        os.environ.pop("XDG_CACHE_HOME", None)
    else:
        os.environ["XDG_CACHE_HOME"] = old
    shutil.rmtree(d, ignore_errors=True)
