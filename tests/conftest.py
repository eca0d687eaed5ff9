"""Shared fixtures and hypothesis settings for the helixswim tests."""

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "helixswim", max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("helixswim")


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


# --------------------------------------------------------------------------
# slow tests: sympy derivations, the claims registry and the notebooks
# (`make test-fast` deselects them for the edit loop; `make test` runs all)
# --------------------------------------------------------------------------
#: files whose every test runs a sympy derivation or the whole claims registry
SLOW_FILES = {"test_smallamp.py", "test_symbolic_kinematics.py", "test_claims.py", "test_claims_smallamp.py",
              "test_report.py"}
#: fixtures that run a sympy series (mixed files)
SLOW_FIXTURES = {"series", "symbolic_series"}


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: sympy derivations, the claims registry, notebooks (make test-fast skips)")


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = getattr(item, "path", None)
        name = path.name if path is not None else ""
        fixtures = set(getattr(item, "fixturenames", ()))
        if (name in SLOW_FILES or name.endswith(".ipynb") or fixtures & SLOW_FIXTURES
                or "symbolic" in item.name):
            item.add_marker(pytest.mark.slow)
