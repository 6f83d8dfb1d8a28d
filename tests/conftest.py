"""Shared test helpers, and the Hypothesis profiles of the suite."""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parent.parent
MATRICES = ROOT / "derivations" / "matrices"

# The suite is deterministic wherever it runs: the same examples on every machine, whether or
# not the CI variable is set, and no wall-clock deadline (a loaded 2-core machine is slow, not wrong).
# `pytest --hypothesis-profile=explore` draws fresh random examples, for a bug hunt.
settings.register_profile("symclosure", derandomize=True, deadline=None, database=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("explore", parent=settings.get_profile("symclosure"), derandomize=False)
settings.load_profile("symclosure")


@pytest.fixture
def matrices_dir() -> Path:
    return MATRICES
