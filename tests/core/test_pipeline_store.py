"""Workspace round trips of result dataclasses: strict JSON on disk, exact values back."""

import dataclasses
import json

import numpy as np

from recon_core.pipeline.store import from_jsonable, to_jsonable
from recon_core.pipeline.workspace import Workspace


@dataclasses.dataclass(frozen=True)
class _Inner:
    residual_mm: float


@dataclasses.dataclass(frozen=True)
class _Result:
    residual_mm: float
    information: np.ndarray
    values: tuple[float, ...]
    inner: _Inner


def test_non_finite_values_survive_the_strict_json_round_trip(tmp_path):
    """A failed pair's residual is +inf: it reads back as +inf, not as None or NaN."""
    info = np.array([[1.0, np.inf], [np.nan, -np.inf]])
    r = _Result(float("inf"), info, (0.1, float("-inf")), _Inner(float("nan")))
    ws = Workspace(tmp_path)
    ws.write_json("r.json", to_jsonable(r))
    json.loads((tmp_path / "r.json").read_text(),
               parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))  # strict
    back = from_jsonable(_Result, ws.read_json("r.json"))
    assert back.residual_mm == np.inf and back.values == (0.1, -np.inf)
    assert np.isnan(back.inner.residual_mm)
    assert back.information.dtype == np.float64
    np.testing.assert_array_equal(back.information, info)
    exact = _Result(0.1 + 0.2, np.array([1e-300, 3.0]), (), _Inner(2.0 / 3.0))
    ws.write_json("e.json", to_jsonable(exact))
    again = from_jsonable(_Result, ws.read_json("e.json"))
    assert again.residual_mm == exact.residual_mm and again.inner == exact.inner
    np.testing.assert_array_equal(again.information, exact.information)
