"""Parameters of the filtering stage (``recon_core.filtering``).

Per-view steps (each view in its own frame, before merging): chord-deviation noise on
scan lines, statistical outliers, optional radius outliers, optional chord
simplification, normals. Merged-cloud steps: voxel thinning, bilateral filter.
``None`` for a length means "derived from the point spacing" (median nearest-neighbour
distance, estimated per cloud); the derived value is written into the step report.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

MM = 1.0e6  # upper bound for lengths in millimetres (a kilometre)


class FilterParams(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    # -- chord deviation noise (DESIGN §1, the paper's formula (8), corrected) ----------
    chord_noise: bool = Field(
        True, description="remove spikes by the chord deviation on scan lines"
    )
    chord_lines: Literal["auto", "rows", "cols", "both", "sliced"] = Field(
        "auto",
        description="scan lines: 'auto' = rows and columns of a structured view, else lines "
        "built by slicing; 'rows'/'cols'/'both' need View.row/col",
    )
    chord_tol_mm: float | None = Field(
        None, gt=0, le=MM, description="noise threshold ε in mm; None = chord_noise_k × noise scale"
    )
    chord_noise_k: float = Field(
        5.0,
        ge=1.0,
        le=100.0,
        description="ε as a multiple of the robust noise scale of h (dimensionless)",
    )
    chord_tol_min_mm: float = Field(
        0.05, ge=0.0, le=MM, description="floor of the estimated ε in mm (noise-free input)"
    )
    chord_guard_ratio: float = Field(
        5.0,
        ge=1.0,
        le=1000.0,
        description="a point is tested only if its chord is at most this many times the mean "
        "length of the two segments just outside it (dimensionless; skips depth steps)",
    )
    chord_window: int = Field(
        51,
        ge=0,
        le=100_000,
        description="entries of a line over which the noise scale is a running median "
        "(count; <= 1: one global scale)",
    )
    chord_noise_floor: float = Field(
        0.5, ge=0.0, le=1.0, description="local noise scale at least this × the global one (ratio)"
    )
    chord_end_factor: float = Field(
        2.0, ge=1.0, le=100.0, description="line ends are tested against this × ε (ratio)"
    )
    chord_max_iterations: int = Field(
        3, ge=1, le=100, description="remove-the-local-maximum rounds per line set"
    )
    max_index_gap: int = Field(
        1,
        ge=1,
        le=1000,
        description="structured lines break where the column (row) index jumps by more",
    )
    slice_thickness_mm: float | None = Field(
        None,
        gt=0,
        le=MM,
        description="slab thickness of sliced lines in mm; None = spacing along each slicing direction",
    )

    # -- statistical outliers -----------------------------------------------------------
    statistical: bool = Field(True, description="statistical outlier removal")
    stat_k: int = Field(16, ge=2, le=500, description="neighbours per point (count)")
    stat_local: bool = Field(
        True, description="test the mean distance relative to the neighbours' (spacing varies)"
    )
    stat_std_ratio: float = Field(
        3.0, gt=0.0, le=100.0, description="keep mean distance ≤ mean + ratio × std (dimensionless)"
    )

    # -- radius outliers ----------------------------------------------------------------
    radius_outliers: bool = Field(False, description="radius outlier removal")
    radius_mm: float | None = Field(
        None, gt=0, le=MM, description="search radius in mm; None = 3 × spacing"
    )
    radius_min_neighbors: int = Field(
        4, ge=1, le=10_000, description="minimum other points inside the radius (count)"
    )

    # -- chord simplification -----------------------------------------------------------
    simplify: bool = Field(False, description="drop flat-region points by the chord height")
    simplify_tol_mm: float = Field(
        0.5, gt=0, le=MM, description="surface tolerance of the simplification in mm"
    )
    simplify_ratio: float = Field(
        0.2,
        gt=0.0,
        le=1.0,
        description="drop a point if h < ratio × simplify_tol_mm (dimensionless)",
    )
    simplify_max_spacing_mm: float | None = Field(
        None, gt=0, le=MM, description="longest chord left after thinning in mm; None = 6 × spacing"
    )
    simplify_max_passes: int = Field(6, ge=1, le=100, description="thinning passes (count)")

    # -- normals (Open3D, scan order, oriented towards the scanner at the view origin) ---
    estimate_normals: bool = Field(True, description="estimate normals of each view if absent")
    normals_k: int = Field(20, ge=3, le=500, description="neighbours for PCA normals (count)")

    # -- merged cloud -------------------------------------------------------------------
    voxel_mm: float = Field(0.0, ge=0.0, le=MM, description="voxel edge in mm; 0 disables thinning")
    bilateral: bool = Field(True, description="bilateral filter on the merged cloud")
    bilateral_k: int = Field(24, ge=3, le=500, description="neighbours per point (count)")
    bilateral_sigma_d_mm: float | None = Field(
        None, gt=0, le=MM, description="spatial Gaussian width in mm; None = 2 × spacing"
    )
    bilateral_sigma_n_mm: float | None = Field(
        None, gt=0, le=MM, description="normal-offset Gaussian width in mm; None = 2 × noise scale"
    )
    bilateral_iterations: int = Field(1, ge=1, le=20, description="filter passes (count)")
