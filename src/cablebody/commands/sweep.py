"""``cablebody sweep SWEEP``: one analysis over a grid of case parameters.

The sweep file (:mod:`cablebody.sweep.file`) names the case, the parameters, the analysis,
the outputs and the executor. Everything is checked before any point runs (exit code 2 on
one line): the sweep file, and where the Dataset, the checkpoint and the plot will be
written. The points are checkpointed as they arrive, so an interrupted sweep continues
with ``--resume``; failed points are NaN in the Dataset and summarised at the end.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Annotated

import typer

from .common import (
    EXIT_BAD_INPUT,
    FLAG,
    PLOT_HELP,
    case_name,
    check_output_file,
    check_output_folder,
    check_plot_target,
    fail,
    print_json,
    write_dataset,
    writing,
)

__all__ = ["EXIT_INTERRUPTED", "command"]

#: The sweep was interrupted (Ctrl-C); what was computed is in the checkpoint.
EXIT_INTERRUPTED = 130


def _sweep_path(sweep_file: Path) -> tuple[Path, bool]:
    """The sweep file, or the example sweep it names; and whether it is an example."""
    if sweep_file.exists():
        return sweep_file, False
    from ..io.embedded import example_case_path

    example = example_case_path(sweep_file)
    return (example, True) if example is not None else (sweep_file, False)


def command(
    sweep_file: Annotated[
        Path,
        typer.Argument(
            metavar="SWEEP",
            help="The sweep file (TOML), or the name of an example sweep such as "
            "sweep_towed_statics (see: cablebody examples --list).",
            show_default=False,
        ),
    ],
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            metavar="FILE.nc",
            help="The NetCDF Dataset (default: the file's out, else SWEEP.nc beside the "
            "sweep file, or in the current folder for an example). Its folder must exist.",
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
            help="Where each point is saved as it completes (default: OUT.points; created "
            "when the first point arrives, its parent must exist).",
        ),
    ] = None,
    resume: Annotated[
        bool,
        typer.Option(
            "--resume", metavar=FLAG, help="Compute only the points the checkpoint lacks."
        ),
    ] = False,
    keep_checkpoint: Annotated[
        bool,
        typer.Option(
            "--keep-checkpoint",
            metavar=FLAG,
            help="Keep the checkpoint after the Dataset is written (default: remove it).",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="FILE|DIR",
            help="One figure (SWEEP_sweep.png in a folder): lines over the first parameter, "
            "one per value of a second; a stability map for a stability sweep over two. "
            f"{PLOT_HELP}.",
        ),
    ] = None,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json", metavar=FLAG, help="Print points, failed, failures, out (and plot) as JSON."
        ),
    ] = False,
) -> None:
    """Run the analysis of SWEEP at every point of its parameters.

    Exit code 2, with one line and before any work, for a bad sweep file (an unknown case
    path, a value of the wrong dimension, an unknown analysis, output or executor, a
    checkpoint that belongs to another sweep) or an output that cannot be written. Exit
    code 130 on Ctrl-C: the points done are in the checkpoint, and --resume computes only
    the rest.
    """
    from ..errors import InputError
    from ..plotting.sweep import sweep_plot_kind
    from ..sweep import failures, make_executor, prepare, sweep
    from ..sweep.file import read_sweep_file

    target = check_plot_target(plot, sweep_file, figures=1)
    path, example = _sweep_path(sweep_file)
    try:
        spec = read_sweep_file(path)
        grid, analysis, _ = prepare(spec.case, spec.parameters, spec.analysis, spec.outputs or None)
        runner = make_executor(
            executor or spec.executor, workers or spec.workers, dask or spec.address
        )
        if target is not None:
            dims = ("point",) if grid.explicit else grid.parameters
            sweep_plot_kind(dims, analysis.name)
    except InputError as error:
        fail(
            str(error) if str(error).startswith(str(path)) else f"{sweep_file}: {error}",
            EXIT_BAD_INPUT,
        )
    except ValueError as error:  # no plot for this many parameters
        fail(f"--plot {plot}: {error}", EXIT_BAD_INPUT)
    if out is None:
        out = (
            spec.out
            if spec.out is not None and not example
            else Path(f"{case_name(sweep_file)}.nc")
            if example
            else path.with_suffix(".nc")
        )
    check_output_file(out)
    folder = checkpoint or (spec.checkpoint if not example else None) or out.with_suffix(".points")
    check_output_folder(folder, "--checkpoint")
    if resume and not (folder / "sweep.json").is_file():
        typer.echo(f"warning: --resume: no checkpoint in {folder}; computing every point", err=True)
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
        ).to_dataset()
    except InputError as error:
        fail(f"{sweep_file}: {error}", EXIT_BAD_INPUT)
    except KeyboardInterrupt:
        typer.echo(
            f"interrupted: the points done are in {folder}; run again with --resume", err=True
        )
        raise typer.Exit(EXIT_INTERRUPTED) from None
    write_dataset(dataset, sweep_file, out, attribute="sweep_file")
    if not keep_checkpoint:
        shutil.rmtree(folder, ignore_errors=True)
    figure_path = None
    if target is not None:
        from ..plotting.sweep import plot_sweep
        from .common import new_figure

        figure = new_figure((7, 5))
        plot_sweep(dataset, ax=figure.add_subplot(), title=case_name(sweep_file))
        figure_path = target.file("sweep")
        with writing(figure_path):
            figure.savefig(figure_path, dpi=110)
    counts = failures(dataset)
    if json_output:
        data = {
            "points": int(dataset["error"].size),
            "failed": sum(counts.values()),
            "failures": counts,
            "out": str(out),
        }
        if figure_path is not None:
            data["plot"] = str(figure_path)
        print_json(data)
        return
    typer.echo(
        f"{sweep_file}: {spec.analysis} at {dataset['error'].size} points on {runner!r}, "
        f"{sum(counts.values())} failed"
    )
    typer.echo(f"  dataset written to {out}")
    if figure_path is not None:
        typer.echo(f"  plot written to {figure_path}")
