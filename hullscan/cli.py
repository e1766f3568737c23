"""The `hullscan` command line.

    hullscan run SCAN... --out DIR [--params FILE] [--unit mm|m|...]
    hullscan simulate {propeller,hull,vp1304} --out DIR [--views N] [--points N]
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="Scan-to-CAD for ship hulls and propellers.")


def _load_params(path: Path | None, unit: str | None):
    from recon_core.params import PipelineParams

    data = json.loads(path.read_text()) if path else {}
    if unit:
        data.setdefault("ingest", {})["unit"] = unit
    return PipelineParams.model_validate(data)


@app.command()
def run(
    scans: Annotated[list[Path], typer.Argument(help="scan files (PLY, PCD, XYZ/PTS/CSV, LAS/LAZ, E57)")],
    out: Annotated[Path, typer.Option("--out", "-o", help="output directory")],
    params: Annotated[Path | None, typer.Option("--params", help="job parameters (JSON)")] = None,
    unit: Annotated[str | None, typer.Option("--unit", help="unit of the scans: mm, cm, m, in, ft")] = None,
    start: Annotated[str | None, typer.Option("--from", help="restart from this stage")] = None,
) -> None:
    """Run the whole pipeline locally (no service) and write the artifacts and report.json."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from recon_core.errors import ReconError
    from recon_core.pipeline import Workspace, run_pipeline

    try:
        p = _load_params(params, unit)
    except (ValueError, OSError) as e:
        typer.secho(f"invalid parameters: {e}", fg="red", err=True)
        raise typer.Exit(2) from e
    ws = Workspace(out)
    if start is None:
        ws.set_inputs([])
        for s in scans:
            if not s.is_file():
                typer.secho(f"{s}: no such file", fg="red", err=True)
                raise typer.Exit(2)
            ws.add_input(s.name, s, copy=False)
    with Progress(TextColumn("{task.description:<40}"), BarColumn(), TextColumn("{task.percentage:>5.1f}%"),
                  TimeElapsedColumn()) as bar:
        task = bar.add_task("starting", total=1.0)

        def progress(frac: float, msg: str) -> None:
            bar.update(task, completed=frac, description=msg[:40])

        try:
            timings = run_pipeline(ws, p, progress, start=start)
        except ReconError as e:
            bar.stop()
            typer.secho(f"failed ({e.code}): {e}", fg="red", err=True)
            raise typer.Exit(1) from e
    typer.echo(f"done in {sum(timings.values()):.1f} s: {out / 'report.json'}")


@app.command()
def simulate(
    kind: Annotated[str, typer.Argument(help="propeller | hull | vp1304")],
    out: Annotated[Path, typer.Option("--out", "-o")],
    views: Annotated[int, typer.Option(help="number of scanner stations")] = 5,
    points: Annotated[int, typer.Option(help="points per view")] = 50_000,
    noise: Annotated[float, typer.Option(help="range noise sigma, mm")] = 0.5,
    outliers: Annotated[float, typer.Option(help="outlier fraction")] = 0.01,
    seed: Annotated[int, typer.Option()] = 0,
    fmt: Annotated[str, typer.Option("--format", help="ply | e57")] = "ply",
) -> None:
    """Write simulated multi-view scans (each view in its own frame) and their true poses."""
    from hullscan.samples import simulate_sample

    paths = simulate_sample(kind, out, n_views=views, points_per_view=points, noise_sigma_mm=noise,
                            outlier_fraction=outliers, seed=seed, fmt=fmt)
    for p in paths:
        typer.echo(str(p))


from hullscan.commands import register as _register_commands  # noqa: E402

_register_commands(app)  # serve, worker, demo, submit, status, wait, download, keys


def main() -> None:
    app()


if __name__ == "__main__":
    main()
