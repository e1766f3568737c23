"""The report stage's verdict (recon_core.pipeline.report.build_report)."""

from __future__ import annotations

import numpy as np
import pytest

from recon_core.params import PipelineParams
from recon_core.pipeline import Workspace
from recon_core.pipeline.report import build_report


def _job(tmp_path, weak: list[bool], failed: list[bool], share: float) -> dict:
    ws = Workspace(tmp_path / "job")
    views = [{"name": f"station_{k}", "T_world_view": np.eye(4).tolist(), "converged": not f,
              "fitness": 0.5, "inlier_rmse_mm": 0.2, "failed": f, "weakly_constrained": w}
             for k, (w, f) in enumerate(zip(weak, failed, strict=True))]
    ws.write_json("work/register/registration.json", {"views": views, "pairs": [],
                                                      "warnings": []})
    ws.write_json("deviation.json", {"n_points": 1000, "per_patch": {},
                                     "stats": {"count": 1000, "within_tolerance": share,
                                               "histogram": {"edges": [], "counts": []}}})
    return build_report(ws, PipelineParams())


@pytest.mark.parametrize("share", [0.97, 0.90])
def test_verdict_names_weakly_constrained_views(tmp_path, share):
    """A registration slide along the surface does not show in the deviation (a blade
    slides along its helix into itself): the verdict says so instead of a bare PASS."""
    rep = _job(tmp_path, weak=[False, True, True, False], failed=[False] * 4, share=share)
    v = rep["verdict"]
    assert v["pass"] is (share >= 0.95)
    assert v["weakly_constrained_views"] == ["station_1", "station_2"]
    assert "weakly constrained for 2 view(s) (station_1, station_2)" in v["message"]
    assert v["message"].startswith("PASS" if share >= 0.95 else "FAIL")


def test_verdict_without_weak_views_has_no_caveat(tmp_path):
    # a failed view is left out of the merge: it is not a caveat of the surfaces
    rep = _job(tmp_path, weak=[False, False, True], failed=[False, False, True], share=0.99)
    v = rep["verdict"]
    assert v["pass"] and v["weakly_constrained_views"] == []
    assert v["message"] == "PASS: 99.0 % of the points within ±1 mm (required 95 %)"
