"""report.schema.json: a valid JSON Schema that accepts the pipeline's real reports
and refuses broken ones."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import jsonschema
import pytest

REPO = Path(__file__).resolve().parents[2]
SCHEMA = json.loads((REPO / "report.schema.json").read_text())


def validate_report(report: dict[str, Any]) -> None:
    jsonschema.Draft202012Validator(
        SCHEMA, format_checker=jsonschema.Draft202012Validator.FORMAT_CHECKER).validate(report)


def _stats(counts: list[int]) -> dict[str, Any]:
    return {"count": sum(counts), "min_mm": -1.0, "max_mm": 1.2, "mean_mm": 0.0,
            "std_mm": 0.3, "rms_mm": 0.3, "percentiles_mm": {"p5": -0.5, "p95": 0.4},
            "main_range_mm": [-0.5, 0.4], "tolerance_mm": 0.5, "within_tolerance": 0.9,
            "within_tolerance_count": 8,
            "histogram": {"edges_mm": [-1.0, 0.0, 1.2], "counts": counts, "below": 0,
                          "above": 0}}


def _example() -> dict[str, Any]:
    eye = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]]
    return {
        "report_version": "1", "job_id": "4b1f0f6a0e2c4a57b1b3c9d1e2f30405", "run": 1,
        "created": "2026-01-05T10:00:00+00:00", "object_kind": "propeller",
        "inputs": [{"name": "st0.ply", "sha256": "a" * 64, "size": 1200, "unit": "mm"}],
        "parameters": {"until": "report"},
        "library_versions": {"hullscan": "0.1.0", "numpy": "2.1.0"},
        "registration": {"reference": 0, "views": [
            {"name": "st0", "T_world_view": eye, "converged": True, "fitness": 1.0,
             "inlier_rmse_mm": 0.0, "failed": False, "reason": None},
            {"name": "st1", "T_world_view": eye, "converged": False, "fitness": None,
             "inlier_rmse_mm": None, "failed": True, "reason": "no overlap"}],
            "pairs": [{"i": 0, "j": 1, "overlap": None, "residual_mm": None, "fitness": None,
                       "used": False, "T_i_j": eye}], "warnings": ["st1 did not register"]},
        "filtering": {"views": [{"name": "st0", "n_in": 10, "n_out": 9, "steps": []}],
                      "merged": {"n_in": 9, "n_out": 9, "steps": []}},
        "mesh": {"method": "poisson", "n_vertices": 100, "n_triangles": 196},
        "surfaces": [{"name": "blade_1", "kind": "skinned", "degree_u": 3, "degree_v": 3,
                      "n_ctrl_u": 12, "n_ctrl_v": 9, "rms_mm": 0.2, "max_deviation_mm": 0.9,
                      "tolerance_mm": 1.0, "within_tolerance": True}],
        "deviation": {"n_points": 9, "statistics": _stats([4, 5]),
                      "histogram": _stats([4, 5])["histogram"],
                      "per_patch": {"blade_1": _stats([4, 5])}, "outside_count": 0,
                      "tolerance_mm": 0.5},
        "sections": {"kind": "propeller", "blade_count": 4,
                     "blade_parameters": [{"r_over_R": 0.7, "pitch_mm": 250.0}]},
        "propeller": {"Z": 4, "diameter_mm": 250.0,
                      "blade_parameters": [{"r_over_R": 0.7, "pitch_mm": 250.0}]},
        "hull": None,
        "timings": {"ingest": 0.1, "report": 0.01},
        "artifacts": [{"name": "surface.step", "size": 10, "sha256": "b" * 64},
                      {"name": "sections/r07.csv", "size": 5}],
    }


def test_schema_is_valid_draft_2020_12() -> None:
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["properties"]["report_version"] == {"const": "1"}


def test_accepts_a_complete_report() -> None:
    validate_report(_example())


@pytest.mark.parametrize("path, value", [
    (("report_version",), "2"),
    (("inputs",), []),
    (("inputs", 0, "sha256"), "not-a-hash"),
    (("registration", "views", 0, "T_world_view"), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]),
    (("registration", "views", 0, "fitness"), 1.5),
    (("registration", "pairs", 0, "overlap"), -0.2),
    (("deviation", "histogram", "counts"), [4, -1]),
    (("deviation", "statistics", "std_mm"), -1.0),
    (("deviation", "per_patch", "blade_1", "histogram", "counts"), [1.5]),
    (("sections", "blade_parameters", 0, "r_over_R"), 1.3),
    (("propeller", "Z"), 0),
    (("deviation", "per_patch", "blade_1", "count"), "nine"),
    (("timings", "ingest"), -0.1),
    (("artifacts", 0, "name"), "../../etc/passwd"),
    (("created",), "yesterday"),
])
def test_refuses_broken_reports(path: tuple[Any, ...], value: Any) -> None:
    rep = copy.deepcopy(_example())
    node: Any = rep
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    with pytest.raises(jsonschema.ValidationError):
        validate_report(rep)


@pytest.mark.parametrize("key", SCHEMA["required"])
def test_every_required_key_is_required(key: str) -> None:
    rep = _example()
    del rep[key]
    with pytest.raises(jsonschema.ValidationError):
        validate_report(rep)


@pytest.mark.parametrize("n", [0, 5000])
def test_deviation_stats_of_the_core_validate(n: int) -> None:
    """The deviation section is what recon_core.deviation produces (count 0: nulls)."""
    import numpy as np

    from recon_core.deviation.stats import deviation_stats

    d = np.random.default_rng(0).normal(0.0, 0.4, n)
    stats = json.loads(json.dumps(deviation_stats(d, tolerance_mm=0.5).to_dict()))
    rep = _example()
    rep["deviation"]["statistics"] = {k: v for k, v in stats.items() if k != "histogram"}
    rep["deviation"]["histogram"] = stats["histogram"]
    rep["deviation"]["per_patch"] = {"hub": stats}
    validate_report(rep)
    assert stats["count"] == n and sum(stats["histogram"]["counts"]) <= n


@pytest.mark.slow
def test_real_report_validates(direct_reference: Any) -> None:
    """The report stage's output on simulated propeller scans (recon_core directly)."""
    from .test_runner import implemented_stages

    if "report" not in implemented_stages():
        pytest.xfail("recon_core.pipeline has no report stage yet (implemented: "
                     + ", ".join(implemented_stages()) + ")")
    out = direct_reference({"object": {"kind": "propeller"}})
    text = (out / "report.json").read_text()
    validate_report(json.loads(text))
    strict_json(text)  # undefined section values (a tip section that misses) are null


def strict_json(text: str) -> Any:
    """Parse as RFC 8259 JSON: NaN and Infinity are not JSON (browsers refuse them)."""
    def refuse(name: str) -> Any:
        raise ValueError(f"report.json contains {name}, which is not JSON (write null)")

    return json.loads(text, parse_constant=refuse)
