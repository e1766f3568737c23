"""Schemathesis against the OpenAPI schema: no 5xx, responses match the schema.

Runs in-process (ASGI) on the embedded profile with a real key; a share of the
generated cases is pointed at ids that exist (an upload, a job with a report), so
the routes' bodies run too, not only their 404s.
"""

from __future__ import annotations

import itertools
import json
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from .helpers import auth, ply_bytes, upload

pytestmark = [pytest.mark.slow]

_STATE: dict[str, Any] = {}
_COUNTER = itertools.count()


_TMP = Path(tempfile.mkdtemp(prefix="hullscan-schemathesis-"))


def _app() -> Any:
    from api.main import create_app

    from .conftest import make_settings

    st = make_settings(_TMP)
    app = create_app(st)
    return app


APP = _app()
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)


@pytest.fixture(scope="module", autouse=True)
def seeded() -> Iterator[None]:
    """Migrate, create a key, a completed upload and a job with a report artifact."""
    import hashlib
    import shutil

    from fastapi.testclient import TestClient

    from services import steps as tx
    from services.db import session_scope
    from services.keys import create_key
    from services.storage import get_storage

    st = APP.state.settings
    with TestClient(APP) as c:
        key = create_key("acme", settings=st)
        up = upload(c, key, ply_bytes(50))
        r = c.post("/v1/jobs", headers=auth(key), files=[("files", ("a.ply", ply_bytes(20)))])
        jid = r.json()["id"]
    rep = json.dumps({"report_version": "1"}).encode()
    get_storage(st).put_bytes(f"jobs/{jid}/report.json", rep)
    with session_scope(str(st.database_url), write=True) as s:
        tx.record_artifacts(s, jid, "report", [tx.ArtifactFile(
            "report.json", len(rep), hashlib.sha256(rep).hexdigest(), "application/json")])
    _STATE.update(key=key, job_id=jid, upload_id=up["id"], name="report.json")
    yield
    shutil.rmtree(_TMP, ignore_errors=True)


@schema.parametrize()
@settings(max_examples=30, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                 HealthCheck.function_scoped_fixture])
def test_api_conforms(case: Any) -> None:
    n = next(_COUNTER)
    if case.path_parameters and n % 2 == 0:  # every other case hits real ids
        for k in list(case.path_parameters):
            if k in _STATE:
                case.path_parameters[k] = _STATE[k]
        if case.path.endswith("/events"):  # the job never ends here: a short stream
            case.query = {"wait": 1}
    headers = dict(case.headers or {})
    if n % 7 != 3:  # and most are authenticated
        headers.update(auth(_STATE["key"]))
    case.headers = headers
    case.call_and_validate(checks=[not_a_server_error, response_schema_conformance,
                                   content_type_conformance, status_code_conformance])
