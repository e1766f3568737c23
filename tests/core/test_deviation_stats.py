"""Deviation statistics against numpy on seeded random data; the report's JSON; params."""

import json

import numpy as np
import pytest
from pydantic import ValidationError

from recon_core.deviation import deviation_report, deviation_stats
from recon_core.errors import ParameterError
from recon_core.params.deviation import DeviationParams
from tests.core.test_deviation_project import bilinear


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(11)
    # a skewed mixture, like a scan: most points tight, a tail on one side
    return np.r_[rng.normal(0.1, 0.4, 90_000), rng.exponential(2.0, 10_000) - 0.5]


def test_statistics_match_numpy(data):
    st = deviation_stats(data, tolerance_mm=0.5, bins=60)
    assert st.count == data.size
    assert st.min_mm == data.min() and st.max_mm == data.max()
    assert st.mean_mm == pytest.approx(np.sum(data) / data.size, rel=1e-12)
    assert st.std_mm == pytest.approx(
        np.sqrt(np.sum((data - data.mean()) ** 2) / data.size), rel=1e-12
    )
    assert st.rms_mm == pytest.approx(np.sqrt(np.sum(data**2) / data.size), rel=1e-12)
    ref = np.percentile(data, [1, 5, 50, 95, 99])
    np.testing.assert_allclose(list(st.percentiles_mm.values()), ref, rtol=0, atol=0)
    assert list(st.percentiles_mm) == ["p1", "p5", "p50", "p95", "p99"]
    assert st.main_range_mm == (ref[1], ref[3])
    # central 90 %: share of points inside the main range
    inside = np.mean((data >= ref[1]) & (data <= ref[3]))
    assert inside == pytest.approx(0.90, abs=1e-4)
    within = np.mean(np.abs(data) <= 0.5)
    assert st.within_tolerance == within and st.within_tolerance_count == int(within * data.size)


@pytest.mark.parametrize("mode", ["symmetric", "data"])
def test_histogram_counts_sum_to_n(data, mode):
    st = deviation_stats(data, bins=37, range_mode=mode)
    assert st.histogram_counts.sum() == data.size
    assert len(st.histogram_edges_mm) == 38
    if mode == "symmetric":
        m = np.abs(data).max()
        assert st.histogram_edges_mm[0] == -m and st.histogram_edges_mm[-1] == m
    else:
        assert st.histogram_edges_mm[0] == data.min() and st.histogram_edges_mm[-1] == data.max()
    ref, _ = np.histogram(
        data, bins=37, range=(st.histogram_edges_mm[0], st.histogram_edges_mm[-1])
    )
    np.testing.assert_array_equal(st.histogram_counts, ref)


def test_fixed_histogram_range_counts_the_rest_apart(data):
    st = deviation_stats(data, bins=20, limit_mm=1.0)
    assert st.histogram_counts.sum() + st.below_histogram + st.above_histogram == data.size
    assert st.below_histogram == np.count_nonzero(data < -1) > 0
    assert st.above_histogram == np.count_nonzero(data > 1) > 0


def test_empty_and_bad_input():
    st = deviation_stats(np.array([]), tolerance_mm=1.0, bins=10)
    assert st.count == 0 and st.rms_mm is None and st.histogram_counts.sum() == 0
    json.dumps(st.to_dict())
    with pytest.raises(ParameterError):
        deviation_stats(np.array([1.0, np.nan]))
    with pytest.raises(ParameterError):
        deviation_stats(np.array([1.0]), tolerance_mm=0.0)


def test_report_json_and_per_patch_stats():
    rng = np.random.default_rng(12)
    a = bilinear([0, 0, 0], [1000, 0, 0], [0, 1000, 0], [1000, 1000, 0])
    b = bilinear([2000, 0, 0], [3000, 0, 0], [2000, 1000, 0], [3000, 1000, 0])
    n = 20_000
    x = np.r_[rng.uniform(0, 1000, n // 2), rng.uniform(2000, 3000, n // 2)]
    z = np.r_[rng.normal(0, 0.3, n // 2), rng.normal(1.0, 0.5, n // 2)]
    P = np.stack([x, rng.uniform(0, 1000, n), z], 1)
    P[:50, 0] = 1500.0  # between the plates, 500 mm beyond either edge: outside
    params = DeviationParams(tolerance_mm=0.5, histogram_bins=25)
    rep = deviation_report(P, [("port", a), ("stbd", b)], params)
    assert rep.outside_count == 50 and rep.unconverged_count == 0
    counted = rep.counted
    np.testing.assert_allclose(rep.distances[counted], P[counted, 2], atol=1e-10)
    ref = deviation_stats(rep.distances[counted], 0.5, 25)
    assert rep.stats.to_dict() == ref.to_dict()
    port = rep.per_patch["port"]
    assert port.count == np.count_nonzero(counted & (x < 1000))
    assert port.mean_mm == pytest.approx(np.mean(z[counted & (x < 1000)]), abs=1e-10)
    assert rep.per_patch["stbd"].mean_mm == pytest.approx(1.0, abs=0.02)
    doc = json.loads(json.dumps(rep.to_dict()))
    assert doc["outside_count"] == 50 and doc["counted"] == n - 50
    assert sum(doc["stats"]["histogram"]["counts"]) == n - 50


def test_params_are_validated():
    with pytest.raises(ValidationError):
        DeviationParams(color_range_mm=(2.0, -2.0))
    with pytest.raises(ValidationError):
        DeviationParams(tolerance_mm=-1)
    with pytest.raises(ValidationError):
        DeviationParams(view_direction=(0, 0, 0))
    with pytest.raises(ValidationError):
        DeviationParams(unknown_field=1)
    assert DeviationParams().model_dump()["histogram_bins"] == 41
