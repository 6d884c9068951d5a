"""``cablebody sweep SWEEP.toml``: one analysis over a grid of case parameters.

The sweep file (:mod:`cablebody.sweep.file`) names the case, the parameters, the analysis,
the outputs and the executor. Everything is checked before any point runs (exit code 2 on
one line); the points are checkpointed as they arrive, so an interrupted sweep continues
with ``--resume``; failed points are NaN in the Dataset and summarised at the end.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Annotated

import typer

from .common import EXIT_BAD_INPUT, fail, print_json, writing

__all__ = ["EXIT_INTERRUPTED", "command"]

#: The sweep was interrupted (Ctrl-C); what was computed is in the checkpoint.
EXIT_INTERRUPTED = 130


def command(
    sweep_file: Annotated[
        Path,
        typer.Argument(metavar="SWEEP.toml", help="The sweep file (TOML).", show_default=False),
    ],
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            metavar="FILE.nc",
            help="The NetCDF Dataset (default: the file's out, else SWEEP.nc).",
        ),
    ] = None,
    executor: Annotated[
        str | None,
        typer.Option(
            "--executor", help="processes (default: all cores), serial or dask.", show_default=False
        ),
    ] = None,
    workers: Annotated[
        int | None,
        typer.Option(
            "--workers", min=1, help="Processes (default: every core).", show_default=False
        ),
    ] = None,
    dask: Annotated[
        str | None,
        typer.Option(
            "--dask",
            metavar="ADDRESS",
            help="Run on an existing Dask scheduler, e.g. tcp://host:8786.",
            show_default=False,
        ),
    ] = None,
    checkpoint: Annotated[
        Path | None,
        typer.Option(
            "--checkpoint",
            metavar="DIR",
            help="Where each point is saved as it completes (default: OUT.points).",
        ),
    ] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Compute only the points the checkpoint lacks.")
    ] = False,
    keep_checkpoint: Annotated[
        bool,
        typer.Option(
            "--keep-checkpoint",
            help="Keep the checkpoint after the Dataset is written (default: remove it).",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="FILE.png",
            help="A line plot (one parameter) or a stability map (two).",
        ),
    ] = None,
    json_output: Annotated[
        bool, typer.Option("--json", help="Print points, failed and failures as JSON.")
    ] = False,
) -> None:
    """Run the analysis of SWEEP.toml at every point of its parameters.

    Exit code 2, with one line and before any work, for a bad sweep file: an unknown case
    path, a value of the wrong dimension, an unknown analysis, output or executor, or a
    checkpoint that belongs to another sweep. Exit code 130 on Ctrl-C: the points done are
    in the checkpoint, and --resume computes only the rest.
    """
    from ..case import CaseError
    from ..sweep import failures, make_executor, prepare, sweep
    from ..sweep.file import read_sweep_file

    try:
        spec = read_sweep_file(sweep_file)
        prepare(spec.case, spec.parameters, spec.analysis, spec.outputs or None)
        runner = make_executor(
            executor or spec.executor, workers or spec.workers, dask or spec.address
        )
    except CaseError as error:
        fail(
            str(error) if str(error).startswith(str(sweep_file)) else f"{sweep_file}: {error}",
            EXIT_BAD_INPUT,
        )
    out = out or spec.out or sweep_file.with_suffix(".nc")
    folder = checkpoint or spec.checkpoint or out.with_suffix(".points")
    try:
        dataset = sweep(
            spec.case,
            spec.parameters,
            spec.analysis,
            spec.outputs or None,
            options=spec.options,
            executor=runner,
            checkpoint=folder,
            resume=resume,
            progress=not json_output,
        )
    except CaseError as error:
        fail(f"{sweep_file}: {error}", EXIT_BAD_INPUT)
    except KeyboardInterrupt:
        typer.echo(
            f"interrupted: the points done are in {folder}; run again with --resume", err=True
        )
        raise typer.Exit(EXIT_INTERRUPTED) from None
    from ..io.datasets import write_netcdf

    dataset.attrs["sweep_file"] = str(sweep_file)
    with writing(out):
        write_netcdf(dataset, out)
    if not keep_checkpoint:
        shutil.rmtree(folder, ignore_errors=True)
    if plot is not None:
        from ..plotting.sweep import plot_sweep

        try:
            ax = plot_sweep(dataset)
        except ValueError as error:
            fail(str(error), EXIT_BAD_INPUT)
        with writing(plot):
            ax.figure.savefig(plot, dpi=110)
    counts = failures(dataset)
    if json_output:
        print_json(
            {
                "points": int(dataset["error"].size),
                "failed": sum(counts.values()),
                "failures": counts,
                "out": str(out),
            }
        )
        return
    typer.echo(
        f"{sweep_file}: {spec.analysis} at {dataset['error'].size} points on {runner!r}, "
        f"{sum(counts.values())} failed"
    )
    typer.echo(f"  dataset written to {out}")
    if plot is not None:
        typer.echo(f"  plot written to {plot}")
