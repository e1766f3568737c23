"""Registration is deterministic: the same input gives the same poses, to the last bit,
in one process and in two (the service runs the steps in other processes than a direct
run). CI saw 0.16 mm between the two: Open3D's FGR drew from Open3D's global random
engine, which is seeded from ``std::random_device`` unless we seed it.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
import time
import warnings

import numpy as np
import open3d as o3d

from recon_core.registration import choose_voxel_sizes, pairwise, prepare_view, register_views
from recon_core.registration.global_ import fgr_hypothesis, samples_needed

_SCANS = textwrap.dedent("""
    from recon_core.synthetic import propeller_scan_setup, simulate_scans
    V, F, S = propeller_scan_setup(n_views=4, seed=0)
    scans = simulate_scans(V, F, S, points_per_view=4000, noise_sigma_mm=0.5,
                           outlier_fraction=0.01, seed=0, random_frames=True)
    views = [s.view for s in scans]
""")


def _views():
    ns: dict = {}
    exec(_SCANS, ns)  # the very code the child process runs
    return ns["views"]


def test_fgr_is_seeded():
    views = _views()
    coarse, fine = choose_voxel_sizes(views[:2], 2500, 30000)
    a, b = (prepare_view(v, coarse, fine) for v in views[:2])
    args = (a.points[0], a.normals[0], a.fpfh, b.points[0], b.normals[0], b.fpfh,
            3.0 * a.voxels_mm[0])
    T1 = fgr_hypothesis(*args, seed=5)
    o3d.utility.random.seed(12345)  # someone else moved Open3D's global engine
    T2 = fgr_hypothesis(*args, seed=5)
    assert T1 is not None
    np.testing.assert_array_equal(T1, T2)


def test_registration_is_bit_identical_in_two_processes(monkeypatch, tmp_path):
    calls = []
    real = pairwise.fgr_hypothesis

    def counted(*a, **k):
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(pairwise, "fgr_hypothesis", counted)
    T_here = np.array(register_views(_views()).T_world_view)
    assert calls, "the case should exercise the FGR fallback (the unseeded step)"
    child = _SCANS + textwrap.dedent("""
        import sys
        import numpy as np
        from recon_core.registration import register_views
        np.save(sys.argv[1], np.array(register_views(views).T_world_view))
    """)
    f = tmp_path / "T.npy"
    subprocess.run([sys.executable, "-W", "ignore", "-c", child, str(f)], check=True,
                   capture_output=True, timeout=300)
    T_there = np.load(f)
    np.testing.assert_array_equal(T_here, T_there)


def test_registration_does_not_depend_on_the_thread_count():
    from recon_core.params.registration import RegistrationParams

    views = _views()
    one = register_views(views, RegistrationParams(threads=1))
    many = register_views(views, RegistrationParams(threads=3))
    np.testing.assert_array_equal(np.array(one.T_world_view), np.array(many.T_world_view))
    assert [(p.i, p.j, p.overlap) for p in one.pairs] == [(p.i, p.j, p.overlap) for p in many.pairs]


def test_a_cancelled_run_stops_its_threads_early():
    from recon_core.registration.parallel import map_ordered

    started = []

    def unit(k):
        started.append(k)
        time.sleep(0.01)
        return k

    out = map_ordered(unit, range(100), 2)
    assert next(out) == 0
    out.close()  # the caller stops (a progress callback raised)
    n = len(started)
    assert n < 100, "units not yet started must be cancelled"
    assert list(map_ordered(lambda k: k * k, range(5), 4)) == [0, 1, 4, 9, 16]


def test_ransac_stop_never_divides_by_zero():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for w in (0.0, 1e-12, 1e-6, 1e-5, 0.01, 0.5, 1.0, 2.0, float("nan")):
            n = samples_needed(w)
            assert n >= 1.0 or np.isinf(n)
        assert np.isinf(samples_needed(0.0))
        assert abs(samples_needed(0.1) - np.log(1e-3) / np.log(1 - 1e-3)) < 1e-6


def test_ransac_with_no_inlier_at_all_is_quiet():
    from recon_core.registration.global_ import ransac_hypotheses

    rng = np.random.default_rng(0)
    pa, pb = rng.normal(size=(400, 3)) * 100, rng.normal(size=(400, 3)) * 100
    corr = np.column_stack([rng.integers(0, 400, 300), rng.integers(0, 400, 300)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = ransac_hypotheses(pa, pb, corr, 1e-9, 20_000, 3, seed=1)
    assert isinstance(out, list)


def test_dot_rows_is_the_numpy_sum_to_the_last_bit():
    from recon_core.types import dot_rows

    rng = np.random.default_rng(3)
    for shape in [(1, 3), (601, 3), (40_001, 3), (7, 300, 3)]:
        a, b = rng.normal(size=shape) * 1e3, rng.normal(size=shape)
        np.testing.assert_array_equal(dot_rows(a, b), np.sum(a * b, axis=-1))
        np.testing.assert_array_equal(np.sqrt(dot_rows(a, a)), np.linalg.norm(a, axis=-1))
    a, b = rng.normal(size=(7, 300, 3)), rng.normal(size=(300, 3))  # broadcast, as in RANSAC
    np.testing.assert_array_equal(dot_rows(a, b), np.sum(a * b, axis=-1))


def test_patch_batches_claimed_in_order_fit_as_a_serial_run():
    """The joint step claims its quadric patch batches in the serial order and fits them
    on threads (recon_core.registration.matching): the coefficients equal ensure()'s."""
    from recon_core.registration.quadric import fit_patches

    rng = np.random.default_rng(4)
    uv = rng.uniform(-50, 50, (5000, 2))
    pts = np.column_stack([uv, 1e-3 * np.sum(uv**2, axis=1) + rng.normal(0, 0.05, 5000)])
    nrm = np.tile([0.0, 0.0, 1.0], (5000, 1))
    batches = [rng.integers(0, 5000, 800) for _ in range(4)]
    serial, claimed = fit_patches(pts, nrm), fit_patches(pts, nrm)
    for idx in batches:
        serial.ensure(idx)
    todo = [claimed.claim(idx) for idx in batches]
    for t in reversed(todo):  # any order once claimed
        claimed.fit(t)
    np.testing.assert_array_equal(serial.coef, claimed.coef)
    np.testing.assert_array_equal(serial.done, claimed.done)
