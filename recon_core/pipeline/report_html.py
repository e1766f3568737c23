"""The human report: ``report.html``, one self-contained page per job.

`render_report_html(report, artifact_dir)` turns the machine report (``report.json``)
into HTML with inline CSS, no script and no external asset: the pictures beside it
(deviation map, histogram, body plan, section plots) are embedded as ``data:`` URIs,
and the artifacts are linked by their relative names (they sit beside report.html in
the job directory, and at ``/v1/jobs/{id}/artifacts/{name}`` in the service, where
the same relative links resolve). ``pipeline.report`` calls it for ``report.html``.

Sections appear only where the report has the data, so a partial job (``until``)
or an older ``report_version`` still renders. The verdict compares the share of
points within ±tolerance (the paper's error analysis, its figs. 11 and 17: "most"
points within a range) against the required share (``deviation.required_share`` of
the parameters, default 95 %); a report that states its own ``verdict`` (the report
stage does) is shown as stated.
"""

from __future__ import annotations

import base64
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any
from urllib.parse import quote

from .html_parts import CSS, Raw, dig, esc, first, histogram_svg, kv, pct, table

DEFAULT_REQUIRED_SHARE = 0.95
PICTURE_ORDER = ("deviation.png", "deviation_histogram.png", "body_plan.png")
MAX_PICTURE_BYTES = 8 << 20

# ------------------------------------------------------------------ verdict

def deviation_stats(report: Mapping[str, Any]) -> dict[str, Any] | None:
    """The overall deviation statistics of a report (``deviation.stats`` or ``deviation``)."""
    dev = report.get("deviation")
    if not isinstance(dev, Mapping):
        return None
    st = dev.get("stats", dev)
    return dict(st) if isinstance(st, Mapping) and ("rms_mm" in st or "count" in st) else None


def verdict(report: Mapping[str, Any]) -> tuple[str, str]:
    """``("pass" | "fail" | "unknown", sentence)`` against the tolerance."""
    stated = report.get("verdict")
    if isinstance(stated, Mapping) and "pass" in stated:
        ok = bool(stated["pass"])
        return ("pass" if ok else "fail"), str(stated.get("message") or
                                               ("within tolerance" if ok else "out of tolerance"))
    st = deviation_stats(report)
    if not st or st.get("within_tolerance") is None:
        return "unknown", "no deviation analysis in this report: no verdict"
    tol = st.get("tolerance_mm") or dig(report, "deviation", "tolerance_mm") or \
        dig(report, "parameters", "deviation", "tolerance_mm")
    need = dig(report, "acceptance", "required_share") or \
        dig(report, "parameters", "deviation", "required_share") or DEFAULT_REQUIRED_SHARE
    share = float(st["within_tolerance"])
    ok = share >= float(need)
    rng = st.get("main_range_mm")
    rng_s = f"; 90 % of the points within {rng[0]:+.3f} … {rng[1]:+.3f} mm" if rng else ""
    word = "PASS" if ok else "FAIL"
    return ("pass" if ok else "fail"), (
        f"{word}: {share * 100:.1f} % of {int(st.get('count') or 0):,} points within ±{tol} mm "
        f"(required {float(need) * 100:.0f} %){rng_s}".replace(",", " "))


# ------------------------------------------------------------------ sections

def _summary(report: Mapping[str, Any]) -> str:
    kind, text = verdict(report)
    out = [f'<div class="verdict {kind}"><b>{esc(text)}</b></div>']
    facts = []
    obj = first(report, "object", "kind")
    if isinstance(obj, Mapping):
        obj = obj.get("kind")
    if obj:
        facts.append(("object", obj))
    inputs = report.get("inputs")
    if isinstance(inputs, list):
        facts.append(("scans", len(inputs)))
    views = dig(report, "registration", "views")
    if isinstance(views, list):
        bad = [v for v in views if isinstance(v, Mapping) and (v.get("failed") or
                                                                v.get("converged") is False)]
        facts.append(("views registered", f"{len(views) - len(bad)} of {len(views)}"))
    surfs = report.get("surfaces")
    if isinstance(surfs, list):
        facts.append(("surfaces", len(surfs)))
    if facts:
        out.append(table(("", ""), facts))
    return "".join(out)


def _deviation(report: Mapping[str, Any]) -> str:
    st = deviation_stats(report)
    if not st:
        return ""
    pc = st.get("percentiles_mm") or {}
    rows = [("points counted", st.get("count")), ("min", st.get("min_mm")),
            ("max", st.get("max_mm")), ("mean", st.get("mean_mm")), ("std", st.get("std_mm")),
            ("rms", st.get("rms_mm"))]
    rows += [(f"percentile {k[1:]}", v) for k, v in pc.items()]
    mr = st.get("main_range_mm")
    if mr:
        rows.append(("main range (p5 … p95)", Raw(f"{mr[0]:+.3f} … {mr[1]:+.3f}")))
    rows += [("tolerance ±", st.get("tolerance_mm")),
             ("within tolerance", Raw(pct(st.get("within_tolerance"))))]
    out = ["<h2>Deviation (mm, signed along the surface normal)</h2>", table(("statistic", "mm"), rows)]
    dev = report.get("deviation") or {}
    extra = {k: dev[k] for k in ("method", "outside_count", "unconverged_count",
                                 "surface_error_mm") if k in dev}
    if extra:
        out.append(kv(extra))
    per = dev.get("per_patch") if isinstance(dev, Mapping) else None
    if isinstance(per, Mapping) and per:
        out.append("<h3>Per patch</h3>")
        out.append(table(("patch", "points", "min", "max", "mean", "rms", "within tol."), [
            (n, s.get("count"), s.get("min_mm"), s.get("max_mm"), s.get("mean_mm"),
             s.get("rms_mm"), Raw(pct(s.get("within_tolerance"))))
            for n, s in per.items() if isinstance(s, Mapping)]))
    return "".join(out)


def _registration(report: Mapping[str, Any]) -> str:
    reg = report.get("registration")
    if not isinstance(reg, Mapping):
        return ""
    out = ["<h2>Registration</h2>"]
    views = reg.get("views")
    if isinstance(views, list) and views:
        rows = []
        for k, v in enumerate(views):
            if not isinstance(v, Mapping):
                continue
            t = v.get("T_world_view")
            tr = (Raw(" ".join(f"{float(t[r][3]):.1f}" for r in range(3)))
                  if isinstance(t, list) and len(t) >= 3 else None)
            state = ("failed: " + str(v.get("reason") or "")) if v.get("failed") else \
                ("converged" if v.get("converged", True) else "not converged")
            if not v.get("failed") and v.get("weakly_constrained"):
                slip = v.get("slip_mm")
                state += "; weakly constrained" + (
                    f" (slip ~{float(slip):.2f} mm)" if isinstance(slip, (int, float)) else "")
            cls = "bad" if v.get("failed") or v.get("converged") is False else (
                "warn" if v.get("weakly_constrained") else "")
            rows.append((v.get("name", k), v.get("fitness"), v.get("inlier_rmse_mm"), tr,
                         Raw(f'<span class="{cls}">{esc(state)}</span>')))
        out.append(table(("view", "fitness", "inlier RMSE mm", "translation mm", "state"),
                          rows))
    pairs = reg.get("pairs")
    if isinstance(pairs, list) and pairs:
        out.append(table(("pair", "overlap", "residual mm", "used"), [
            (f"{p.get('i')} – {p.get('j')}", p.get("overlap"), p.get("residual_mm"),
             p.get("used")) for p in pairs if isinstance(p, Mapping)]))
    out.append(_warnings(reg.get("warnings")))
    return "".join(out)


def _warnings(ws: Any, title: str = "") -> str:
    if not isinstance(ws, list) or not ws:
        return ""
    items = "".join(f"<li>{esc(w.get('message', w) if isinstance(w, Mapping) else w)}</li>"
                    for w in ws)
    return f"{f'<h2>{esc(title)}</h2>' if title else ''}<ul class=\"warn\">{items}</ul>"


def _processing(report: Mapping[str, Any]) -> str:
    out = []
    filt = report.get("filtering")
    if isinstance(filt, Mapping):
        out.append("<h2>Filtering</h2>")
        per = filt.get("views") or filt.get("per_view")
        if isinstance(per, list) and per and isinstance(per[0], Mapping):
            keys = [k for k in per[0] if not isinstance(per[0][k], (dict, list))]
            out.append(table(keys, [[v.get(k) for k in keys] for v in per]))
        merged = filt.get("merged")
        if isinstance(merged, Mapping):
            out.append(kv({f"merged: {k}": v for k, v in merged.items()
                            if not isinstance(v, (dict, list))}))
            steps = [x for x in merged.get("steps") or [] if isinstance(x, Mapping)]
            if steps:
                out.append(table(("merged cloud step", "points in", "removed", "s"), [
                    (x.get("name"), x.get("n_in"), x.get("n_removed"), x.get("seconds"))
                    for x in steps]))
    mesh = report.get("mesh")
    if isinstance(mesh, Mapping):
        out += ["<h2>Mesh</h2>", kv({k: v for k, v in mesh.items()
                                       if not isinstance(v, (dict, list))})]
    surfs = report.get("surfaces")
    if isinstance(surfs, list) and surfs:
        out += ["<h2>Surfaces</h2>", table(("surface", "degree", "control points", "rms mm",
                                             "max mm"), [
            (s.get("name"), Raw(_pair(s, "degree")), Raw(_pair(s, "n_ctrl")), s.get("rms_mm"),
             first(s, "max_deviation_mm", "max_mm")) for s in surfs if isinstance(s, Mapping)])]
    return "".join(out)


def _pair(s: Mapping[str, Any], key: str) -> str:
    """``degree`` / ``n_ctrl`` as ``u × v`` from ``key`` (a pair) or ``key_u`` and ``key_v``."""
    v = s.get(key)
    if v is None and (f"{key}_u" in s or f"{key}_v" in s):
        v = (s.get(f"{key}_u"), s.get(f"{key}_v"))
    if isinstance(v, (list, tuple)):
        return " × ".join(esc(x) for x in v)
    return "–" if v is None else esc(v)


def _propeller(report: Mapping[str, Any]) -> str:
    p = report.get("propeller")
    if not isinstance(p, Mapping):
        return ""
    facts = [(label, first(p, *keys)) for label, keys in (
        ("blades Z", ("Z", "n_blades", "blades")), ("diameter D mm", ("D", "diameter_mm", "D_mm")),
        ("hub radius mm", ("hub_radius_mm", "hub_radius")),
        ("right-handed", ("right_handed",)))]
    out = ["<h2>Propeller</h2>", table(("", ""), [f for f in facts if f[1] is not None])]
    secs = first(p, "sections", "blade", "blade_parameters")
    if isinstance(secs, list) and secs:
        cols: tuple[tuple[str, str], ...] = (("r/R", "r_over_R"), ("chord mm", "chord_mm"), ("pitch mm", "pitch_mm"),
            ("P/D", "pitch_over_D"), ("rake mm", "rake_mm"), ("skew °", "skew_deg"),
            ("thickness mm", "max_thickness_mm"), ("camber mm", "max_camber_mm"))
        cols = tuple(c for c in cols if any(isinstance(s, Mapping) and c[1] in s for s in secs))
        out.append(table([c[0] for c in cols], [[s.get(c[1]) for c in cols] for s in secs
                                                 if isinstance(s, Mapping)], left=0))
    return "".join(out)


def _hull(report: Mapping[str, Any]) -> str:
    h = report.get("hull")
    if not isinstance(h, Mapping):
        return ""
    out = ["<h2>Hull</h2>"]
    scalars = {k: v for k, v in h.items() if isinstance(v, (int, float, str))}
    if scalars:
        out.append(kv(scalars))
    off = h.get("offsets")
    if isinstance(off, Mapping) and off.get("half_breadth_mm"):
        xs, zs, hb = off.get("x_mm", []), off.get("z_mm", []), off["half_breadth_mm"]
        out.append("<h3>Offsets table: half-breadths (mm) at stations x and waterlines z</h3>")
        out.append(table(["x \\ z"] + [f"{z:.0f}" for z in zs],
                          [[Raw(f"{x:.0f}")] + [None if v is None else float(v) for v in row]
                           for x, row in zip(xs, hb, strict=False)], left=1))
    return "".join(out)


def _pictures(report: Mapping[str, Any], artifact_dir: Path) -> str:
    names = [n for n in PICTURE_ORDER if (artifact_dir / n).is_file()]
    names += sorted(p.name for p in artifact_dir.glob("*.png") if p.name not in names)
    sec = artifact_dir / "sections"
    if sec.is_dir():
        names += sorted(f"sections/{p.name}" for p in sec.glob("*.png"))
    out = []
    for n in names:
        data = (artifact_dir / n).read_bytes()
        if len(data) > MAX_PICTURE_BYTES or not data.startswith(b"\x89PNG"):
            continue
        uri = "data:image/png;base64," + base64.b64encode(data).decode()
        out.append(f'<figure><img src="{uri}" alt="{esc(n)}"><figcaption>{esc(n)}</figcaption>'
                   "</figure>")
    st = deviation_stats(report) or {}
    hist = st.get("histogram") or {}
    if "deviation_histogram.png" not in names and hist.get("counts"):
        out.append(f"<figure>{histogram_svg(hist['edges_mm'], hist['counts'], st.get('tolerance_mm'))}"
                   "<figcaption>deviation histogram</figcaption></figure>")
    return f"<h2>Pictures</h2>{''.join(out)}" if out else ""


def _artifacts(report: Mapping[str, Any], artifact_dir: Path) -> str:
    listed = report.get("artifacts")
    names: list[str] = []
    if isinstance(listed, list):
        names = [str(a.get("name") or "") if isinstance(a, Mapping) else str(a) for a in listed]
    if artifact_dir.is_dir():
        names += [p.name for p in sorted(artifact_dir.iterdir()) if p.is_file() and
                  not p.name.startswith(".") and p.name not in ("inputs.json", "report.html")]
        sec = artifact_dir / "sections"
        if sec.is_dir():
            names += [f"sections/{p.name}" for p in sorted(sec.iterdir()) if p.is_file()]
    seen: list[str] = []
    for n in names:
        if n and n not in seen and "://" not in n and not n.startswith("/"):
            seen.append(n)
    if not seen:
        return ""
    rows = []
    for n in seen:
        p = artifact_dir / n
        size = p.stat().st_size if p.is_file() else None
        rows.append((Raw(f'<a href="{esc(quote(n))}">{esc(n)}</a>'), size))
    return "<h2>Files</h2>" + table(("file", "bytes"), rows)


def _provenance(report: Mapping[str, Any]) -> str:
    out = []
    inputs = report.get("inputs")
    if isinstance(inputs, list) and inputs:
        out += ["<h2>Inputs</h2>", table(("scan", "bytes", "unit", "sha256"), [
            (i.get("name"), i.get("size"), i.get("unit"), Raw(f"<code>{esc(i.get('sha256'))}</code>"))
            for i in inputs if isinstance(i, Mapping)])]
    timings = report.get("timings")
    if isinstance(timings, Mapping) and timings:
        out += ["<h2>Timings (s)</h2>", table(("stage", "s"), list(timings.items()))]
    versions = first(report, "library_versions", "versions")
    if isinstance(versions, Mapping) and versions:
        out += ["<h2>Library versions</h2>", kv(versions)]
    return "".join(out)


def render_report_html(report: Mapping[str, Any], artifact_dir: str | os.PathLike[str]) -> str:
    """The report page as one HTML string (self-contained; see the module docstring).

    ``report`` is the parsed ``report.json``; ``artifact_dir`` the directory holding
    the artifacts (pictures are read from it, files are linked relative to it)."""
    d = Path(artifact_dir)
    obj = dig(report, "object", "kind") or report.get("object") or ""
    title = f"hullscan report{f' – {obj}' if isinstance(obj, str) and obj else ''}"
    job = report.get("job_id") or dig(report, "job", "id")
    sub = " · ".join(esc(x) for x in (
        f"job {job}" if job else None, report.get("created_at") or report.get("created"),
        f"report v{report['report_version']}" if "report_version" in report else None) if x)
    parts = [_summary(report), _warnings(report.get("warnings"), "Warnings"),
             _deviation(report), _pictures(report, d), _registration(report),
             _propeller(report), _hull(report), _processing(report), _artifacts(report, d),
             _provenance(report)]
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<meta name=\"viewport\" content=\"width=device-width,initial-scale=1\">"
            f"<title>{esc(title)}</title><style>{CSS}</style></head><body><main>"
            f"<h1>{esc(title)}</h1><p class=\"sub\">{sub}</p>{''.join(parts)}</main></body></html>")
