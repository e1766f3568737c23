"""Small HTML building blocks of the human report (:mod:`.report_html`).

Escaping, number formatting (``None`` and non-finite values show as a dash), tables,
mapping lookups that tolerate missing keys, the page's inline CSS and an inline SVG
histogram for reports without a histogram picture.
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

CSS = """
body{font:14px/1.45 system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:0;color:#1d2733;
background:#f4f6f8}main{max-width:1100px;margin:0 auto;padding:24px}
h1{font-size:22px;margin:0 0 4px}h2{font-size:17px;margin:28px 0 8px;border-bottom:1px solid #d5dbe1;
padding-bottom:4px}.sub{color:#5b6773;margin:0 0 16px}
table{border-collapse:collapse;background:#fff;margin:6px 0 12px;font-variant-numeric:tabular-nums}
th,td{border:1px solid #d5dbe1;padding:3px 8px;text-align:right}th{background:#e9eef3}
td.l,th.l{text-align:left}.verdict{padding:14px 18px;border-radius:6px;font-size:16px;margin:12px 0}
.pass{background:#dff3e4;border:1px solid #6cbf84}.fail{background:#fbe1e1;border:1px solid #d46a6a}
.unknown{background:#eef0f3;border:1px solid #a9b3bd}.warn{color:#8a5a00}.bad{color:#b42318}
figure{margin:8px 0 16px;background:#fff;border:1px solid #d5dbe1;padding:8px;display:inline-block;
max-width:100%}figure img{max-width:100%;height:auto;display:block}figcaption{color:#5b6773;font-size:12px}
ul.warn li{margin:2px 0}code{font-size:12px}
"""


def esc(x: Any) -> str:
    return html.escape(str(x), quote=True)


def num(x: Any, digits: int = 3) -> str:
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return f"{x:,}".replace(",", " ")
    if isinstance(x, float):
        if not math.isfinite(x):
            return "–"
        return f"{x:.{digits}f}"
    return esc(x)


def pct(x: Any) -> str:
    return "–" if not isinstance(x, (int, float)) else f"{100.0 * float(x):.1f} %"


def table(head: Sequence[str], rows: Iterable[Sequence[Any]], left: int = 1) -> str:
    th = "".join(f'<th class="{"l" if k < left else ""}">{esc(h)}</th>' for k, h in enumerate(head))
    body = []
    for r in rows:
        tds = "".join(f'<td class="{"l" if k < left else ""}">{c if isinstance(c, Raw) else num(c)}'
                      "</td>" for k, c in enumerate(r))
        body.append(f"<tr>{tds}</tr>")
    thead = f"<thead><tr>{th}</tr></thead>" if any(head) else ""
    return f"<table>{thead}<tbody>{''.join(body)}</tbody></table>"


class Raw(str):
    """Already-escaped HTML inside a table cell."""


def kv(d: Mapping[str, Any]) -> str:
    rows = [(k, Raw(esc(v)) if isinstance(v, (dict, list)) else v) for k, v in d.items()]
    return table(("", "value"), rows)


def dig(d: Any, *path: str, default: Any = None) -> Any:
    for p in path:
        if not isinstance(d, Mapping) or p not in d:
            return default
        d = d[p]
    return d


def first(d: Mapping[str, Any], *keys: str) -> Any:
    return next((d[k] for k in keys if k in d and d[k] is not None), None)


def histogram_svg(edges: Sequence[float], counts: Sequence[int], tol: float | None = None,
                  width: int = 640, height: int = 220) -> str:
    """An inline SVG bar chart of a histogram (used when no histogram picture exists)."""
    if len(edges) != len(counts) + 1 or not counts:
        return ""
    lo, hi, top = float(edges[0]), float(edges[-1]), max(max(counts), 1)
    if hi <= lo:
        return ""
    pad, w, h = 30, width - 40, height - 40

    def x(v: float) -> float:
        return pad + (v - lo) / (hi - lo) * w

    bars = "".join(
        f'<rect x="{x(a):.1f}" y="{10 + h - c / top * h:.1f}" width="{max(x(b) - x(a) - 1, 0.5):.1f}"'
        f' height="{c / top * h:.1f}" fill="#4a78a8"/>'
        for a, b, c in zip(edges[:-1], edges[1:], counts, strict=True))
    marks = ""
    if tol:
        for v in (-tol, tol):
            if lo <= v <= hi:
                marks += (f'<line x1="{x(v):.1f}" x2="{x(v):.1f}" y1="10" y2="{10 + h}" '
                          'stroke="#b42318" stroke-dasharray="4 3"/>')
    axis = (f'<text x="{pad}" y="{height - 8}" font-size="11">{lo:+.3f} mm</text>'
            f'<text x="{pad + w}" y="{height - 8}" font-size="11" text-anchor="end">'
            f'{hi:+.3f} mm</text>')
    return (f'<svg width="{width}" height="{height}" '
            f'role="img" aria-label="deviation histogram">{bars}{marks}{axis}</svg>')
