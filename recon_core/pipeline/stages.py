"""Stages as map/reduce phases over a workspace.

A stage is a short sequence of phases. A phase names its units of work (the views
to read, the pairs to register, ...), runs each unit independently, then reduces.
`hullscan run` executes the units one after another; the service runs them as a
Celery group across workers, then the reduce as the chord's callback. Units and
reduces read their inputs from, and write their outputs to, the workspace only, so
any worker can pick any of them up, and repeating one is harmless.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from ..params import PipelineParams
from ..types import ProgressFn, report_progress
from .workspace import Workspace

STAGES: tuple[str, ...] = (
    "ingest", "register", "filter", "mesh", "fit", "deviation", "export", "report",
)

UnitsFn = Callable[[Workspace, PipelineParams], list[str]]
UnitFn = Callable[[Workspace, PipelineParams, str, ProgressFn | None], None]
ReduceFn = Callable[[Workspace, PipelineParams, ProgressFn | None], None]


@dataclass(frozen=True)
class Phase:
    """One map/reduce step of a stage. ``units`` may only be called after the
    previous phase's reduce has run."""

    stage: str
    name: str
    units: UnitsFn | None = None
    run_unit: UnitFn | None = None
    reduce: ReduceFn | None = None

    def list_units(self, ws: Workspace, params: PipelineParams) -> list[str]:
        return [] if self.units is None else self.units(ws, params)


_REGISTRY: dict[str, tuple[Phase, ...]] = {}


def register_stage(stage: str, *phases: Phase) -> None:
    if stage not in STAGES:
        raise ValueError(f"unknown stage {stage!r}")
    _REGISTRY[stage] = phases


def stage_phases(stage: str) -> tuple[Phase, ...]:
    """The phases of a stage, in order."""
    from . import implementations  # noqa: F401  (registers the stages)

    if stage not in STAGES:
        raise ValueError(f"unknown stage {stage!r}; stages are {', '.join(STAGES)}")
    return _REGISTRY[stage]


def stage_done_marker(stage: str) -> str:
    return f"work/{stage}/DONE.json"


def mark_stage_done(ws: Workspace, stage: str, seconds: float) -> None:
    ws.write_json(stage_done_marker(stage), {"stage": stage, "seconds": seconds})


def stage_is_done(ws: Workspace, stage: str) -> bool:
    return ws.exists(stage_done_marker(stage))


def first_unfinished_stage(ws: Workspace) -> str | None:
    for s in STAGES:
        if not stage_is_done(ws, s):
            return s
    return None


def stages_from(stage: str) -> list[str]:
    return list(STAGES[STAGES.index(stage):])


def reset_from(ws: Workspace, stage: str) -> None:
    """Forget the state of ``stage`` and of every later stage (restart from it)."""
    ws.clear_work(stages_from(stage))


def run_stage(ws: Workspace, stage: str, params: PipelineParams,
              progress: ProgressFn | None = None) -> float:
    """Run every phase and unit of one stage in this process; returns seconds."""
    t0 = time.perf_counter()
    phases = stage_phases(stage)
    n = len(phases)
    for k, phase in enumerate(phases):
        units = phase.list_units(ws, params)

        def sub(frac: float, msg: str, _k: int = k) -> bool | None:
            return progress((_k + frac) / n, msg) if progress else None

        for i, unit in enumerate(units):
            report_progress(sub, i / max(len(units), 1) * 0.9, f"{stage}: {phase.name} {unit}")
            assert phase.run_unit is not None
            phase.run_unit(ws, params, unit, None)
        if phase.reduce is not None:
            report_progress(sub, 0.9, f"{stage}: {phase.name}")
            phase.reduce(ws, params, lambda f, m, _s=sub: _s(0.9 + 0.1 * f, m))
    seconds = time.perf_counter() - t0
    mark_stage_done(ws, stage, seconds)
    report_progress(progress, 1.0, f"{stage} done")
    return seconds


def run_pipeline(ws: Workspace, params: PipelineParams, progress: ProgressFn | None = None,
                 start: str | None = None) -> dict[str, float]:
    """Run the stages from ``start`` (default: the first unfinished one) to the end."""
    start = start or first_unfinished_stage(ws) or STAGES[0]
    todo = stages_from(start)
    reset_from(ws, start)
    timings: dict[str, float] = {}
    for k, stage in enumerate(todo):

        def sub(frac: float, msg: str, _k: int = k) -> bool | None:
            return progress((_k + frac) / len(todo), msg) if progress else None

        timings[stage] = run_stage(ws, stage, params, sub)
    return timings
