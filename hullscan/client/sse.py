"""A parser of ``text/event-stream`` (the WHATWG server-sent events format)."""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator

from .types import JobEvent


def parse_sse(lines: Iterable[str]) -> Iterator[JobEvent]:
    """Events from the stream's lines: ``event:``/``data:``/``id:`` fields, dispatched on a
    blank line; comments (``:``) are keep-alives. ``data`` is decoded as JSON (non-JSON
    data arrives as ``{"text": ...}``)."""
    event, data, eid = "message", [], None
    for raw in lines:
        line = raw.rstrip("\r\n")
        if not line:
            if data:
                text = "\n".join(data)
                try:
                    payload = json.loads(text)
                except json.JSONDecodeError:
                    payload = {"text": text}
                yield JobEvent(event, payload if isinstance(payload, dict) else {"value": payload},
                               eid)
            event, data = "message", []
            continue
        if line.startswith(":"):
            continue
        name, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if name == "event":
            event = value
        elif name == "data":
            data.append(value)
        elif name == "id":
            eid = value
