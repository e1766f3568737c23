"""Shared fixtures. Third-party data is read from ../shared/data (never copied into the repo)."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = (REPO / ".." / "shared" / "data").resolve()
#: test folders whose tests must not run beside each other under pytest-xdist, by group:
#: the service tests share the machine's PostgreSQL and Redis (one restarts Redis); the
#: end-to-end and browser tests start embedded services (SQLite, local files) and Chromium
SERIAL_GROUPS = {"service": "services", "e2e": "embedded", "browser": "embedded"}
#: the longest library modules (measured in CI, 2026-12-22: 100-350 s each), scheduled right
#: after the two serial groups, longest first, so that no long module is left for the end
#: while the other worker idles
LONG_MODULES = (
    "core/test_pipeline_real_hulls.py",
    "core/test_registration_synthetic.py",
    "core/test_modeling_hull_real.py",
    "core/test_pipeline_propeller.py",
    "core/test_registration_sparse.py",
    "core/test_registration_sparse_posed.py",
    "core/test_modeling_propeller_sparse.py",
    "core/test_pipeline_hull.py",
    "core/test_registration_bunny.py",
    "core/test_sections_poisson.py",
)
#: modules without module-scoped scans: each test is its own unit of work
SPLIT_MODULES = {"core/test_pipeline_real_hulls.py"}


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Under pytest-xdist (``scripts/test`` runs ``-n <cores> --dist loadgroup``): each
    library test module is one unit of work (its module-scoped scans are simulated once,
    in one worker); the service tests are one group and the end-to-end and browser tests
    another, each run serially by one worker. The two long groups are put first, so that
    they start at once, then the long library modules (``LONG_MODULES``), and the short
    ones fill the gaps."""
    if not config.pluginmanager.hasplugin("xdist"):
        return
    tests = REPO / "tests"
    rank = {}
    for item in items:
        try:
            parts = Path(str(item.path)).resolve().relative_to(tests).parts
        except ValueError:
            parts = (item.nodeid.split("::")[0],)
        group = SERIAL_GROUPS.get(parts[0])
        if group is None and item.get_closest_marker("service") is not None:
            group = "services"
        elif group is None and item.get_closest_marker("browser") is not None:
            group = "embedded"
        module = "/".join(parts)
        unit = item.nodeid if module in SPLIT_MODULES else module
        item.add_marker(pytest.mark.xdist_group(group or unit))
        if group is not None:
            rank[item.nodeid] = {"services": 0, "embedded": 1}[group]
        elif module in LONG_MODULES:
            rank[item.nodeid] = 2 + LONG_MODULES.index(module) / len(LONG_MODULES)
        else:
            rank[item.nodeid] = 3
    items.sort(key=lambda it: rank[it.nodeid])  # stable: modules stay whole and in order


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """Path of ../shared/data; tests that need it are skipped only if it is absent."""
    if not SHARED_DATA.is_dir():
        pytest.skip(f"shared data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
