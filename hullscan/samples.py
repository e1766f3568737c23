"""Sample scan sets made by the scan simulator (``recon_core.synthetic``)."""

from __future__ import annotations

from pathlib import Path

from recon_core.errors import ParameterError

SAMPLE_KINDS = ("propeller", "vp1304", "hull")

VP1304_PFF = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / \
    "propeller_pptc_vp1304" / "case2_PPTC.PFF"


def simulate_sample(kind: str, out_dir: str | Path, *, n_views: int = 5,
                    points_per_view: int = 50_000, noise_sigma_mm: float = 0.5,
                    outlier_fraction: float = 0.01, seed: int = 0, fmt: str = "ply",
                    pff_path: str | Path | None = None,
                    pose_hint_error: tuple[float, float] | None = None) -> list[Path]:
    """Simulate ``n_views`` scans of a sample object, each in its own random frame.

    ``kind``: ``propeller`` (a parametric 4-blade, 250 mm propeller), ``vp1304`` (the
    PPTC VP1304 design table), ``hull`` (a 4 m Wigley hull in a dock). Writes the scan
    files and ``ground_truth.json`` (the true poses) into ``out_dir``.

    ``pose_hint_error`` (degrees, mm): also store each station's pose as the scanner's
    field registration gives it, that far off the truth (E57 only: a scan's pose; the
    job then starts from these poses instead of from nothing).
    """
    from recon_core import synthetic as syn

    if kind == "hull":
        V, F, stations = syn.hull_scan_setup(n_views=n_views, seed=seed)
        surface = syn.WigleySurface()
    elif kind in ("propeller", "vp1304"):
        design = (syn.vp1304_design(pff_path or VP1304_PFF) if kind == "vp1304"
                  else syn.default_propeller())
        V, F, stations = syn.propeller_scan_setup(design, n_views=n_views, seed=seed)
        surface = None
    else:
        raise ParameterError(f"unknown sample {kind!r}; choose one of {', '.join(SAMPLE_KINDS)}")
    scans = syn.simulate_scans(V, F, stations, points_per_view=points_per_view,
                               noise_sigma_mm=noise_sigma_mm, outlier_fraction=outlier_fraction,
                               seed=seed, random_frames=True, surface=surface,
                               pose_hint_error=pose_hint_error)
    if pose_hint_error is not None and fmt != "e57":
        raise ParameterError(f"scan poses are stored in E57 files only, not {fmt!r}")
    return syn.write_scans(scans, out_dir, fmt=fmt, truth_json=True,
                           with_pose_hints=pose_hint_error is not None)
