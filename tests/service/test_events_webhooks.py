"""Server-sent events, signed webhooks with retries, Range parsing."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import httpx
import pytest
from sqlalchemy import select

from api.ranges import Unsatisfiable, etag_matches, parse_range
from services import steps as tx
from services.db import session_scope
from services.keys import create_key, webhook_secret
from services.models import Step, WebhookDelivery
from services.settings import Settings
from services.webhooks import deliver, sign, validate_callback_url, verify

from .helpers import auth, ply_bytes


class Receiver:
    """A loopback HTTP server that fails the first ``fail`` requests with 503."""

    def __init__(self, fail: int = 0) -> None:
        self.requests: list[tuple[dict[str, str], bytes]] = []
        self.fail = fail
        outer = self

        class H(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802
                body = self.rfile.read(int(self.headers["Content-Length"]))
                outer.requests.append(({k.lower(): v for k, v in self.headers.items()}, body))
                code = 503 if len(outer.requests) <= outer.fail else 204
                self.send_response(code)
                self.send_header("Content-Length", "0")
                self.end_headers()

            def log_message(self, *a: Any) -> None:
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), H)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/hook"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self) -> None:
        self.server.shutdown()
        self.server.server_close()


def _job_to_failure(client: Any, key: str, settings: Settings, callback: str) -> str:
    r = client.post("/v1/jobs", headers=auth(key), files=[("files", ("a.ply", ply_bytes(10)))],
                    data={"callback_url": callback})
    assert r.status_code == 202, r.text
    jid = r.json()["id"]
    url = str(settings.database_url)
    with session_scope(url) as s:
        sid = s.scalar(select(Step.id).where(Step.job_id == jid))
    with session_scope(url, write=True) as s:
        assert tx.claim_step(s, settings, int(sid), "w1") is not None  # type: ignore[arg-type]
    with session_scope(url, write=True) as s:
        tx.fail_step(s, int(sid), "w1", "scan_unreadable", "a.ply: truncated")  # type: ignore[arg-type]
    return jid  # type: ignore[no-any-return]


def test_signed_webhook_retried_with_backoff(client: Any, key: str, settings: Settings) -> None:
    rx = Receiver(fail=2)
    try:
        jid = _job_to_failure(client, key, settings, rx.url)
        with session_scope(str(settings.database_url)) as s:
            did = s.scalar(select(WebhookDelivery.id).where(WebhookDelivery.job_id == jid))
        delays = []
        while (d := deliver(settings, str(did))) is not None:
            delays.append(d)
        assert delays == [settings.webhook_backoff_s, 2 * settings.webhook_backoff_s]
        assert deliver(settings, str(did)) is None  # delivered: nothing more
        assert len(rx.requests) == 3
        secret = webhook_secret("acme", settings=settings)
        for headers, body in rx.requests:
            ts = int(headers["x-hullscan-timestamp"])
            assert verify(secret, ts, body, headers["x-hullscan-signature"])
            assert not verify(secret, ts, body + b" ", headers["x-hullscan-signature"])
            assert headers["x-hullscan-delivery"] == did and headers["x-hullscan-event"] == \
                "job.failed"
        payload = json.loads(rx.requests[0][1])
        assert payload["job_id"] == jid and payload["error"]["code"] == "scan_unreadable"
        hooks = client.get(f"/v1/jobs/{jid}/webhooks", headers=auth(key)).json()["items"]
        assert len(hooks) == 1 and hooks[0]["status"] == "delivered"
        assert [a.get("status_code") for a in hooks[0]["log"]] == [503, 503, 204]
    finally:
        rx.close()


def test_webhook_gives_up_after_max_attempts(client: Any, key: str, tmp_path: Path) -> None:
    from .conftest import make_settings

    st = make_settings(tmp_path, webhook_max_attempts=2, webhook_timeout_s=1.0)
    jid = _job_to_failure(client, key, client.app.state.settings, "http://127.0.0.1:9/closed")
    url = str(st.database_url)
    with session_scope(url) as s:
        did = str(s.scalar(select(WebhookDelivery.id).where(WebhookDelivery.job_id == jid)))
    assert deliver(st, did) == st.webhook_backoff_s
    assert deliver(st, did) is None
    with session_scope(url) as s:
        d = s.get(WebhookDelivery, did)
        assert d is not None and d.status == "failed" and d.attempts == 2
        assert all("error" in a for a in d.log)


def test_delivery_refuses_a_private_target_in_production_mode(client: Any, key: str,
                                                              tmp_path: Path) -> None:
    from .conftest import make_settings

    jid = _job_to_failure(client, key, client.app.state.settings, "http://127.0.0.1:9/x")
    st = make_settings(tmp_path, webhook_allow_private=False)
    st = st.model_copy(update={"database_url": client.app.state.settings.database_url})
    with session_scope(str(st.database_url)) as s:
        did = str(s.scalar(select(WebhookDelivery.id).where(WebhookDelivery.job_id == jid)))
    assert deliver(st, did) is None  # refused, not retried
    with session_scope(str(st.database_url)) as s:
        d = s.get(WebhookDelivery, did)
        assert d is not None and d.status == "failed" and "refused" in d.log[0]["error"]


def test_signature_and_url_rules() -> None:
    body = b'{"a":1}'
    sig = sign("k", 1000, body)
    assert sig.startswith("sha256=") and verify("k", 1000, body, sig, now=1100)
    assert not verify("k", 1000, body, sig, now=2000)  # stale
    assert not verify("other", 1000, body, sig, now=1000)
    with pytest.raises(ValueError):
        validate_callback_url("file:///etc/passwd", True)
    with pytest.raises(ValueError):
        validate_callback_url("http://127.0.0.1/x", allow_private=False)
    assert validate_callback_url("https://127.0.0.1/x", True)


def _read_events(resp: httpx.Response, out: list[tuple[str, Any]]) -> None:
    event = None
    for line in resp.iter_lines():
        if line.startswith("event: "):
            event = line[7:]
        elif line.startswith("data: ") and event:
            out.append((event, json.loads(line[6:])))
            if event == "end":
                return


def test_event_stream(live: str, settings: Settings) -> None:
    key = create_key("acme", settings=settings)
    r = httpx.post(f"{live}/v1/jobs", headers=auth(key),
                   files=[("files", ("a.ply", ply_bytes(10)))], data={"params": '{"until":"ingest"}'})
    jid = r.json()["id"]
    url = str(settings.database_url)
    events: list[tuple[str, Any]] = []
    with httpx.stream("GET", f"{live}/v1/jobs/{jid}/events", headers=auth(key),
                      timeout=30) as resp:
        assert resp.status_code == 200
        assert resp.headers["content-type"].startswith("text/event-stream")
        reader = threading.Thread(target=_read_events, args=(resp, events))
        reader.start()
        time.sleep(0.7)
        with session_scope(url) as s:
            sid = int(s.scalar(select(Step.id).where(Step.job_id == jid)))  # type: ignore[arg-type]
        with session_scope(url, write=True) as s:
            tx.claim_step(s, settings, sid, "w")
        time.sleep(0.7)
        with session_scope(url, write=True) as s:
            tx.set_stage_progress(s, jid, 1, "ingest", 0.5, "reading a.ply")
        time.sleep(0.7)
        with session_scope(url, write=True) as s:
            tx.finish_phase(s, sid, "w", last_phase=True, artifacts=[])
        reader.join(20)
    names = [e for e, _ in events]
    assert names[0] == "job" and names[-1] == "end", names
    assert ("status", "running") in [(e, d.get("status")) for e, d in events]
    prog = [d for e, d in events if e == "progress"]
    assert any(p["stage_progress"] == 0.5 and p["message"] == "reading a.ply" for p in prog)
    assert events[-1][1]["status"] == "succeeded"
    r = httpx.get(f"{live}/v1/jobs/{'0' * 32}/events", headers=auth(key))
    assert r.status_code == 404


def test_event_stream_times_out(client: Any, key: str) -> None:
    jid = client.post("/v1/jobs", headers=auth(key),
                      files=[("files", ("a.ply", ply_bytes(10)))]).json()["id"]
    t0 = time.monotonic()
    r = client.get(f"/v1/jobs/{jid}/events", headers=auth(key), params={"wait": 0.5})
    assert r.status_code == 200 and time.monotonic() - t0 < 10
    names = [ln[7:] for ln in r.text.splitlines() if ln.startswith("event: ")]
    assert names == ["job", "timeout"]


@pytest.mark.parametrize("header, size, expect", [
    (None, 100, None), ("bytes=0-9", 100, (0, 9)), ("bytes=90-", 100, (90, 99)),
    ("bytes=-5", 100, (95, 99)), ("bytes=-500", 100, (0, 99)), ("bytes=50-1000", 100, (50, 99)),
    ("bytes=0-1,5-6", 100, None), ("items=0-1", 100, None), ("bytes=9-3", 100, None),
])
def test_parse_range(header: str | None, size: int, expect: tuple[int, int] | None) -> None:
    assert parse_range(header, size) == expect


@pytest.mark.parametrize("header", ["bytes=100-", "bytes=-0", "bytes=200-300"])
def test_unsatisfiable_ranges(header: str) -> None:
    with pytest.raises(Unsatisfiable):
        parse_range(header, 100)


def test_etag_matching() -> None:
    assert etag_matches('"a", "b"', '"b"') and etag_matches("*", '"x"')
    assert etag_matches('W/"a"', '"a"') and not etag_matches('"a"', '"b"')
