"""The orchestrator: the method's stages over a job workspace.

    ingest     read every scan (one view per scan)                 per input file
    register   coarse + fine pairwise registration, pose graph     per view, per pair
    filter     chord deviation / outliers per view; merge, thin    per view
    mesh       Poisson / ball pivoting, smoothing, repair
    fit        segmentation, sections, B-spline curves and surfaces
    deviation  scan points against the fitted surfaces
    export     STEP, IGES, 3DM, meshes, JSON
    report     report.json (and report.html)

`run_pipeline` runs them in this process (``hullscan run``); the service runs the
same phases as Celery tasks (see `stages`).
"""

from .stages import (
    STAGES,
    Phase,
    first_unfinished_stage,
    reset_from,
    run_pipeline,
    run_stage,
    stage_is_done,
    stage_phases,
    stages_from,
)
from .workspace import InputFile, Workspace, sha256_file

__all__ = [
    "STAGES", "Phase", "InputFile", "Workspace", "first_unfinished_stage", "reset_from",
    "run_pipeline", "run_stage", "sha256_file", "stage_is_done", "stage_phases", "stages_from",
]
