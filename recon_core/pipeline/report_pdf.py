"""``report.pdf``: the human report on A4 pages (matplotlib's PDF backend, no new
dependency): the verdict and the deviation statistics, the registration and
propeller tables, then one page per picture beside the report. The same data as
`report_html` (its `verdict` and `deviation_stats`), in print form.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..errors import ExportError
from .report_html import PICTURE_ORDER, deviation_stats, verdict

A4 = (8.27, 11.69)


def _fmt(x: Any) -> str:
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.3f}"
    return str(x)


def _table(fig: Any, top: float, title: str, head: Sequence[str],
           rows: Sequence[Sequence[Any]]) -> float:
    """Draw a titled table from ``top`` (figure fraction) down; returns the new top."""
    if not rows:
        return top
    h = min(0.0165 * (len(rows) + 1), top - 0.06)
    fig.text(0.08, top, title, fontsize=11, weight="bold", va="top")
    ax = fig.add_axes((0.08, top - 0.025 - h, 0.84, h))
    ax.axis("off")
    tb = ax.table(cellText=[[_fmt(c) for c in r] for r in rows], colLabels=list(head),
                  loc="upper left", cellLoc="right", colLoc="right")
    tb.auto_set_font_size(False)
    tb.set_fontsize(8)
    return top - h - 0.06


def _pictures(artifact_dir: Path) -> list[Path]:
    names = [artifact_dir / n for n in PICTURE_ORDER if (artifact_dir / n).is_file()]
    names += sorted(p for p in artifact_dir.glob("*.png") if p not in names)
    if (artifact_dir / "sections").is_dir():
        names += sorted((artifact_dir / "sections").glob("*.png"))
    return names


def write_report_pdf(report: Mapping[str, Any], artifact_dir: str | os.PathLike[str],
                     path: str | os.PathLike[str]) -> Path:
    """Write the PDF report to ``path`` (atomically); returns the path."""
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure
    from matplotlib.image import imread

    d, out = Path(artifact_dir), Path(path)
    tmp = out.with_name(f".{out.name}.part")
    try:
        with PdfPages(tmp) as pdf:
            fig = Figure(figsize=A4)
            kind, text = verdict(report)
            fig.text(0.08, 0.95, "hullscan report", fontsize=16, weight="bold", va="top")
            colour = {"pass": "#1f7a3a", "fail": "#b42318"}.get(kind, "#333333")
            fig.text(0.08, 0.91, text, fontsize=8, color=colour, va="top", wrap=True)
            top = 0.86
            st = deviation_stats(report)
            if st:
                pc = st.get("percentiles_mm") or {}
                rows = [("min", st.get("min_mm")), ("max", st.get("max_mm")),
                        ("mean", st.get("mean_mm")), ("std", st.get("std_mm")),
                        ("rms", st.get("rms_mm"))] + [(f"p{k[1:]}", v) for k, v in pc.items()]
                top = _table(fig, top, "Deviation (mm)", ("statistic", "mm"), rows)
            views = (report.get("registration") or {}).get("views") or []
            if isinstance(views, list) and views:
                top = _table(fig, top, "Registration", ("view", "fitness", "RMSE mm", "state"), [
                    (v.get("name"), v.get("fitness"), v.get("inlier_rmse_mm"),
                     "failed" if v.get("failed") else
                     "weakly constrained" if v.get("weakly_constrained") else "ok") for v in views
                    if isinstance(v, Mapping)])
            prop = report.get("propeller") or {}
            secs = prop.get("sections") if isinstance(prop, Mapping) else None
            if isinstance(secs, list) and secs and top > 0.2:
                top = _table(fig, top, "Propeller sections", (
                    "r/R", "chord", "pitch", "rake", "skew °", "thickness"), [
                    (s.get("r_over_R"), s.get("chord_mm"), s.get("pitch_mm"), s.get("rake_mm"),
                     s.get("skew_deg"), s.get("max_thickness_mm")) for s in secs
                    if isinstance(s, Mapping)])
            pdf.savefig(fig)
            for pic in _pictures(d):
                fig = Figure(figsize=A4)
                ax = fig.add_axes((0.05, 0.1, 0.9, 0.8))
                ax.imshow(imread(pic))
                ax.axis("off")
                fig.text(0.05, 0.93, pic.relative_to(d).as_posix(), fontsize=10)
                pdf.savefig(fig)
        os.replace(tmp, out)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise ExportError(f"{out}: cannot write the PDF report ({exc})") from exc
    return out
