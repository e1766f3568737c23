"""Shared fixtures. Third-party data is read from ../shared/data (never copied into the repo)."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = (REPO / ".." / "shared" / "data").resolve()
#: test folders whose tests share the machine's PostgreSQL and Redis (one restarts Redis),
#: local ports and Chromium: under pytest-xdist they all run in one worker, in order
SERIAL_DIRS = ("browser", "e2e", "service")


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Under pytest-xdist (``scripts/test`` runs ``-n <cores> --dist loadgroup``): each
    library test module is one unit of work (its module-scoped scans are simulated once,
    in one worker), and every test of the service, end-to-end and browser folders is in
    one group that a single worker runs serially beside the library modules."""
    if not config.pluginmanager.hasplugin("xdist"):
        return
    tests = REPO / "tests"
    for item in items:
        try:
            parts = Path(str(item.path)).resolve().relative_to(tests).parts
        except ValueError:
            parts = (item.nodeid.split("::")[0],)
        serial = parts[0] in SERIAL_DIRS or item.get_closest_marker("service") is not None \
            or item.get_closest_marker("browser") is not None
        item.add_marker(pytest.mark.xdist_group("services" if serial else "/".join(parts)))


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """Path of ../shared/data; tests that need it are skipped only if it is absent."""
    if not SHARED_DATA.is_dir():
        pytest.skip(f"shared data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
