"""``report.html``: self-contained, tables present, verdict right against the tolerance.

The report dict is built by hand in the shape the report stage writes, with real
statistics (``recon_core.deviation.deviation_stats`` on seeded deviations) and real
pictures (the deviation module's PNG writers) beside it.
"""

from __future__ import annotations

import base64
import re
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from recon_core.deviation.pictures import plot_deviation_histogram, render_deviation_picture
from recon_core.deviation.stats import deviation_stats
from recon_core.pipeline.report_html import render_report_html, verdict


class Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.refs: list[tuple[str, str, str]] = []  # (tag, attr, value)
        self.tags: list[str] = []
        self.tables: list[list[list[str]]] = []
        self._cell: list[str] | None = None
        self.h2: list[str] = []
        self._in_h2 = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        for k, v in attrs:
            if k in ("src", "href", "srcset", "poster", "data", "action") and v is not None:
                self.refs.append((tag, k, v))
        if tag == "table":
            self.tables.append([])
        elif tag == "tr":
            self.tables[-1].append([])
        elif tag in ("td", "th"):
            self._cell = []
        elif tag == "h2":
            self._in_h2 = True
            self.h2.append("")

    def handle_endtag(self, tag: str) -> None:
        if tag in ("td", "th") and self._cell is not None:
            self.tables[-1][-1].append("".join(self._cell).strip())
            self._cell = None
        elif tag == "h2":
            self._in_h2 = False

    def handle_data(self, data: str) -> None:
        if self._cell is not None:
            self._cell.append(data)
        if self._in_h2:
            self.h2[-1] += data


def parse(html: str) -> Page:
    p = Page()
    p.feed(html)
    return p


def find_table(page: Page, first_header: str) -> list[list[str]]:
    return next(t for t in page.tables if t and t[0] and t[0][0] == first_header)


@pytest.fixture
def job_dir(tmp_path: Path) -> tuple[dict[str, Any], Path, np.ndarray]:
    rng = np.random.default_rng(7)
    n = 20_000
    pts = rng.uniform(-100, 100, size=(n, 3)) * np.array([1.0, 1.0, 0.05])
    d = rng.normal(0.05, 0.2, n)
    st = deviation_stats(d, tolerance_mm=0.5)
    render_deviation_picture(tmp_path / "deviation.png", pts, d, width_px=400, height_px=300)
    plot_deviation_histogram(tmp_path / "deviation_histogram.png", st)
    (tmp_path / "sections").mkdir()
    plot_deviation_histogram(tmp_path / "sections" / "r0.7.png", st)
    for name in ("surface.step", "surface.igs", "mesh.ply", "report.json"):
        (tmp_path / name).write_bytes(b"x" * 10)
    report = {
        "report_version": 1, "job_id": "4b1f0f6a", "object": {"kind": "propeller"},
        "inputs": [{"name": f"station_{k}.ply", "sha256": "ab" * 32, "size": 1000 + k,
                    "unit": "mm"} for k in range(3)],
        "library_versions": {"numpy": np.__version__, "open3d": "0.20"},
        "registration": {
            "views": [{"name": "station_0", "T_world_view": np.eye(4).tolist(), "converged": True,
                       "fitness": 1.0, "inlier_rmse_mm": 0.0, "failed": False, "reason": None},
                      {"name": "station_1", "T_world_view": [[1, 0, 0, 12.5], [0, 1, 0, -3.0],
                                                             [0, 0, 1, 7.25], [0, 0, 0, 1]],
                       "converged": True, "fitness": 0.812, "inlier_rmse_mm": 0.231,
                       "failed": False, "reason": None, "weakly_constrained": True,
                       "slip_mm": 0.57},
                      {"name": "station_2", "T_world_view": None, "converged": False,
                       "fitness": 0.05, "inlier_rmse_mm": 4.1, "failed": True,
                       "reason": "overlap below 10 %"}],
            "pairs": [{"i": 0, "j": 1, "overlap": 0.41, "residual_mm": 0.22, "used": True},
                      {"i": 1, "j": 2, "overlap": 0.04, "residual_mm": 3.9, "used": False}],
            "warnings": ["station_1 slides along the blade (weakly constrained rotation)"]},
        "filtering": {"views": [{"name": "station_0", "n_in": 10000, "n_noise": 120,
                                 "n_out": 7000}], "merged": {"n_points": 14000}},
        "mesh": {"n_vertices": 5000, "n_triangles": 9800, "method": "poisson"},
        "surfaces": [{"name": "blade_1", "degree_u": 3, "degree_v": 3, "n_ctrl_u": 12,
                      "n_ctrl_v": 9, "rms_mm": 0.11, "max_deviation_mm": 0.93},
                     {"name": "hub", "degree": [3, 2], "n_ctrl": [8, 5], "rms_mm": 0.05,
                      "max_mm": 0.2}],
        "deviation": {"method": "surface", "stats": st.to_dict(), "per_patch": {
            "blade_1": st.to_dict()}, "outside_count": 12},
        "propeller": {"Z": 4, "diameter_mm": 250.0, "hub_radius_mm": 25.0, "blade_parameters": [
            {"r_over_R": r, "chord_mm": 50 + 10 * r, "pitch_mm": 200.0 + r, "rake_mm": 0.5,
             "skew_deg": 10 * r, "max_thickness_mm": 4.0 - r} for r in (0.3, 0.5, 0.7, 0.9)]},
        "warnings": [{"message": "view station_2 did not register and was left out"}],
        "timings": {"ingest": 0.4, "register": 3.2},
        "artifacts": [{"name": "surface.step"}, {"name": "surface.igs"}, "mesh.ply"],
    }
    return report, tmp_path, d


def test_self_contained(job_dir: tuple[dict[str, Any], Path, np.ndarray]) -> None:
    report, d, _ = job_dir
    html = render_report_html(report, d)
    page = parse(html)
    assert "script" not in page.tags and "link" not in page.tags and "iframe" not in page.tags
    assert not re.search(r"url\(", html) and "@import" not in html
    srcs = [v for t, k, v in page.refs if k == "src"]
    hrefs = [v for t, k, v in page.refs if k == "href"]
    assert len(srcs) == 3 and all(s.startswith("data:image/png;base64,") for s in srcs)
    for h in hrefs:
        assert not re.match(r"^[a-z][a-z0-9+.-]*:", h, re.I) and not h.startswith(("/", "\\")), h
        assert (d / h).is_file(), h  # every link is a file beside report.html
    assert {"surface.step", "surface.igs", "mesh.ply", "deviation.png", "report.json",
            "sections/r0.7.png"} <= set(hrefs)
    # the pictures are the files' bytes
    emb = {base64.b64decode(s.split(",", 1)[1]) for s in srcs}
    assert (d / "deviation.png").read_bytes() in emb
    assert (d / "sections" / "r0.7.png").read_bytes() in emb


def test_tables_and_numbers(job_dir: tuple[dict[str, Any], Path, np.ndarray]) -> None:
    report, d, dev = job_dir
    page = parse(render_report_html(report, d))
    assert {"Deviation (mm, signed along the surface normal)", "Registration", "Propeller",
            "Files", "Inputs", "Surfaces", "Mesh", "Warnings"} <= set(page.h2)
    t = {r[0]: r[1] for r in find_table(page, "statistic")[1:]}
    assert float(t["rms"]) == pytest.approx(np.sqrt(np.mean(dev ** 2)), abs=1e-3)
    assert float(t["max"]) == pytest.approx(dev.max(), abs=1e-3)
    assert float(t["percentile 95"]) == pytest.approx(np.percentile(dev, 95), abs=1e-3)
    views = find_table(page, "view")
    assert [r[0] for r in views[1:]] == ["station_0", "station_1", "station_2"]
    assert views[2][3] == "12.5 -3.0 7.2" or views[2][3].startswith("12.5 -3.0 7.")
    assert views[3][4] == "failed: overlap below 10 %"
    assert views[2][4] == "converged; weakly constrained (slip ~0.57 mm)"
    pairs = find_table(page, "pair")
    assert len(pairs) == 3 and pairs[2][3] == "no"
    prop = find_table(page, "r/R")
    assert [float(r[0]) for r in prop[1:]] == [0.3, 0.5, 0.7, 0.9]
    assert [float(r[1]) for r in prop[1:]] == pytest.approx([53, 55, 57, 59])
    facts = dict(r for t in page.tables for r in t if len(r) == 2)
    assert facts["blades Z"] == "4" and float(facts["diameter D mm"]) == 250.0
    surf = find_table(page, "surface")
    assert surf[1][:3] == ["blade_1", "3 × 3", "12 × 9"] and surf[2][:3] == ["hub", "3 × 2", "8 × 5"]
    assert float(surf[1][4]) == 0.93
    html = render_report_html(report, d)
    assert "weakly constrained rotation" in html and "left out" in html


def test_verdict_against_tolerance(job_dir: tuple[dict[str, Any], Path, np.ndarray]) -> None:
    report, d, dev = job_dir
    share = float(np.mean(np.abs(dev) <= 0.5))  # independent of the stats module
    assert share > 0.95
    kind, text = verdict(report)
    assert kind == "pass" and f"{share * 100:.1f} %" in text and "±0.5 mm" in text
    assert 'class="verdict pass"' in render_report_html(report, d)
    tight = deviation_stats(dev, tolerance_mm=0.2)
    share2 = float(np.mean(np.abs(dev) <= 0.2))
    assert share2 < 0.95
    r2 = {**report, "deviation": {"stats": tight.to_dict()}}
    kind, text = verdict(r2)
    assert kind == "fail" and text.startswith("FAIL") and f"{share2 * 100:.1f} %" in text
    assert 'class="verdict fail"' in render_report_html(r2, d)
    # a stricter acceptance turns the first report into a fail
    assert verdict({**report, "acceptance": {"required_share": 0.999}})[0] == "fail"
    # a report's own verdict is shown as stated
    assert verdict({**report, "verdict": {"pass": False, "message": "max 6 mm"}}) == \
        ("fail", "max 6 mm")


def test_partial_reports_render(tmp_path: Path) -> None:
    for rep in ({}, {"deviation": None}, {"registration": {"views": []}},
                {"deviation": {"stats": deviation_stats(np.zeros(0)).to_dict()}},
                {"propeller": {"Z": 5}}, {"surfaces": [{"name": "s"}], "artifacts": ["a.step"]},
                {"hull": {"offsets": {"x_mm": [0.0, 100.0], "z_mm": [0.0, 50.0],
                                      "half_breadth_mm": [[10.0, None], [12.0, 13.5]]}}}):
        html = render_report_html(rep, tmp_path / "missing")
        page = parse(html)
        assert html.startswith("<!DOCTYPE html>") and "</html>" in html
        assert not [v for _, k, v in page.refs if k == "src"]
        if "registration" not in rep:
            assert "Registration" not in page.h2
        if "hull" in rep:
            off = find_table(page, "x \\ z")
            assert off[1] == ["0", "10.000", "–"] and off[2] == ["100", "12.000", "13.500"]
    assert verdict({})[0] == "unknown"


def test_histogram_svg_without_picture(job_dir: tuple[dict[str, Any], Path, np.ndarray]) -> None:
    report, d, _ = job_dir
    (d / "deviation_histogram.png").unlink()
    html = render_report_html(report, d)
    svg = re.search(r"<svg.*?</svg>", html, re.S)
    assert svg is not None
    bins = len(report["deviation"]["stats"]["histogram"]["counts"])
    assert svg.group(0).count("<rect") == bins
    assert svg.group(0).count("stroke-dasharray") == 2  # the ±tolerance marks


def test_escapes_hostile_text(tmp_path: Path) -> None:
    rep = {"warnings": ['<script>alert(1)</script>'], "inputs": [
        {"name": '"><img src=x onerror=alert(1)>', "sha256": "0", "size": 1}],
        "artifacts": ["https://evil.example/x", "/etc/passwd", "ok.step"]}
    html = render_report_html(rep, tmp_path)
    page = parse(html)
    assert "script" not in page.tags and "img" not in page.tags
    assert [v for _, k, v in page.refs if k == "href"] == ["ok.step"]


def test_pdf_report(job_dir: tuple[dict[str, Any], Path, np.ndarray], tmp_path: Path) -> None:
    from recon_core.pipeline.report_pdf import write_report_pdf

    report, d, _ = job_dir
    out = write_report_pdf(report, d, tmp_path / "report.pdf")
    data = out.read_bytes()
    assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")
    pages = len(re.findall(rb"/Type\s*/Page\b(?!s)", data))
    assert pages == 1 + 3  # the summary, then deviation.png, the histogram, sections/r0.7.png
    assert not list(tmp_path.glob(".report.pdf.part"))
    # a report without data still gives a one-page PDF
    empty = write_report_pdf({}, tmp_path / "none", tmp_path / "empty.pdf")
    assert len(re.findall(rb"/Type\s*/Page\b(?!s)", empty.read_bytes())) == 1
