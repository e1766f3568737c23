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


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Under pytest-xdist (``scripts/test`` runs ``-n <cores> --dist loadgroup``): each
    library test module is one unit of work (its module-scoped scans are simulated once,
    in one worker); the service tests are one group and the end-to-end and browser tests
    another, each run serially by one worker. The two long groups are put first, so that
    they start at once and the library modules fill the gaps."""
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
        item.add_marker(pytest.mark.xdist_group(group or "/".join(parts)))
        rank[item.nodeid] = {"services": 0, "embedded": 1}.get(group or "", 2)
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
