"""Parameters of the registration stage (pydantic only: the API imports this module)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class RegistrationParams(BaseModel):
    """Multi-view registration (recon_core.registration.register_views).

    Scales (voxel sizes, feature radii, correspondence distances) are derived from each
    data set's spacing and extent, so none of these is in millimetres except where the
    name says so; the defaults suit hulls, propellers and small objects alike.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    coarse_points: int = Field(
        2500,
        ge=300,
        le=50_000,
        description="points per view on the coarse (global matching) level; sets the coarse voxel",
    )
    fine_points: int = Field(
        30_000,
        ge=1000,
        le=2_000_000,
        description="points per view on the finest level; sets the fine voxel (>= 1.5 spacings)",
    )
    n_levels: int = Field(3, ge=2, le=6, description="voxel pyramid levels, coarse to fine")
    method: Literal["point_to_plane", "open3d_point_to_plane", "generalized", "point_to_point"] = Field(
        "point_to_plane",
        description="pairwise ICP: ours (damped, robust), Open3D's, Open3D GICP, or the paper's "
        "Besl-McKay point-to-point (slow on smooth hulls)",
    )
    robust_kernel: Literal["tukey", "huber", "none"] = Field(
        "tukey", description="M-estimator of the fine ICP steps; scale from the measured noise"
    )
    ransac_samples: int = Field(
        50_000, ge=100, le=2_000_000, description="RANSAC triplets at most (adaptive stop)"
    )
    ransac_top_k: int = Field(
        6, ge=1, le=50, description="distinct RANSAC hypotheses verified per pair"
    )
    use_fgr: bool = Field(
        True, description="add a Fast Global Registration hypothesis where RANSAC verifies poorly"
    )
    use_pca: bool = Field(
        True, description="add principal-axes hypotheses where RANSAC verifies poorly (smooth hulls)"
    )
    hypotheses_kept: int = Field(
        2, ge=1, le=10, description="hypotheses carried down the pyramid and offered to the graph"
    )
    min_overlap: float = Field(
        0.15,
        ge=0.0,
        le=1.0,
        description="verified overlap (inlier share of the smaller view) for a pair to be trusted",
    )
    use_hints: Literal["auto", "never"] = Field(
        "auto", description="auto: start from the views' pose hints when every view has one"
    )
    pose_graph: bool = Field(
        True, description="optimise a pose graph (line process) before the joint step"
    )
    joint_iterations: int = Field(
        40,
        ge=0,
        le=100,
        description="most Gauss-Newton steps of the final joint refinement (it stops when "
        "a step moves no view by a hundredth of the noise; a view is reported converged "
        "only then). On hulls the slide along the hull creeps: at 12 steps a good "
        "registration (KCS, 120 k points per view, 0.7 mm) and a bad one (60 k, 9 mm) were "
        "both still moving; at 40 the good one converges and the bad one does not",
    )
    joint_first_iterations: int = Field(
        6, ge=1, le=100, description="Gauss-Newton steps of the joint step's first pass"
    )
    joint_samples_per_view: int = Field(
        30_000,
        ge=200,
        le=1_000_000,
        description="source points per view in the final joint step (a quarter in its first "
        "pass); the accuracy along nearly free motions grows with its square root",
    )
    joint_min_overlap: float = Field(
        0.1,
        ge=0.0,
        le=1.0,
        description="overlap a pair needs to enter the final joint refinement",
    )
    despike: Literal["auto", "always", "never"] = Field(
        "auto",
        description="chord-test spikes out of each view before it is thinned (registration."
        "despike): auto: structured views of at least despike_ratio x fine_points points, "
        "where thinning lets isolated returns outweigh the surface; always: every view "
        "(unstructured ones on sliced lines, slow); the scan itself is not changed",
    )
    despike_ratio: float = Field(
        8.0, gt=0.0, le=1000.0,
        description="despike auto: the points per fine-level point from which a view is despiked",
    )
    fail_fitness: float = Field(
        0.05,
        ge=0.0,
        le=1.0,
        description="a view whose share of points lying on other views ends below this is failed",
    )
    max_views_all_pairs: int = Field(
        30, ge=2, le=1000, description="up to this many views every pair is tried"
    )
    seed: int = Field(0, description="seed of the random sampling (results are reproducible)")
    threads: int = Field(
        0, ge=0, le=256,
        description="threads for the per-view and per-pair work of one call (0: one per core; "
        "results do not depend on it)",
    )
