"""``ecssgyro simulate``: a simulated test campaign from an FMM model and input profiles."""

from __future__ import annotations

import contextlib
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Literal, cast

import typer

from ecssgyro.core.errors import UsageError
from ecssgyro.core.resources import ExampleKind, example_path, examples
from ecssgyro.core.version import __version__


def _names(kind: ExampleKind) -> Callable[[str], list[str]]:
    """Tab completion of the packaged examples of one kind whose name starts as typed."""

    def complete(typed: str) -> list[str]:
        return [example.name for example in examples(kind) if example.name.startswith(typed)]

    return complete


_MODELS, _PROFILES, _ALLOWANCES = _names("model"), _names("profile"), _names("eol-allowances")


def register(app: typer.Typer) -> None:
    """Attach the command."""

    @app.command("simulate")
    def simulate_command(
        model: Path = typer.Argument(
            ...,
            help="FMM model YAML, or the name of a packaged one (astrix120-fog, stim300-mems).",
            autocompletion=_MODELS,
        ),
        profile: list[Path] = typer.Option(
            ...,
            "--profile",
            "-p",
            help="Input profile YAML or packaged name (static-1h, geo-qualification/static-28h);"
            " repeat for several records.",
            autocompletion=_PROFILES,
        ),
        out: Path = typer.Option(..., "-o", "--output", help="Output folder."),
        units: int = typer.Option(1, "--units", "-n", help="Units drawn from the ensemble."),
        seed: int = typer.Option(0, "--seed", help="Seed of every random draw."),
        case: str = typer.Option(
            "ensemble", "--case", help="Parameter values: ensemble, nominal or worst-case."
        ),
        formats: str = typer.Option("csv,npz", "--format", help="Record formats: csv, npz."),
        force: bool = typer.Option(False, "--force", help="Write into a non-empty folder."),
        append: bool = typer.Option(
            False, "--append", help="Add the units to the campaign already in the folder."
        ),
        first_unit: int = typer.Option(
            1, "--first-unit", help="Number of the first unit (keys its draws and serial)."
        ),
        jobs: int = typer.Option(1, "--jobs", help="Units simulated in parallel processes."),
        scheduler: str | None = typer.Option(
            None,
            "--scheduler",
            help="Spread the units and profiles over a Dask cluster: tcp://HOST:8786 for a "
            "running scheduler (its workers write into the output folder, at the same path), "
            "local:N for N local worker processes.",
        ),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="No progress on stderr."),
        eol_allowances: Path | None = typer.Option(
            None,
            "--eol-allowances",
            help="YAML of the supplier's declared EOL allowances (eol_allowances: [...]) "
            "for the campaign to carry (5.1.2c), or a packaged one's name.",
            autocompletion=_ALLOWANCES,
        ),
    ) -> None:
        """Simulate N units through the profiles: records (CSV, NPZ) and campaign.yaml."""
        from ecssgyro.cli._progress import Progress
        from ecssgyro.data.campaign import load_allowances
        from ecssgyro.sim.run import FORMATS, simulate_campaign

        model = example_path(model, "model")
        profile = [example_path(path, "profile") for path in profile]
        if eol_allowances is not None:
            eol_allowances = example_path(eol_allowances, "eol-allowances")
        if case not in ("ensemble", "nominal", "worst-case"):
            raise UsageError(f"--case {case}", hint="use ensemble, nominal or worst-case")
        chosen = tuple(part.strip() for part in formats.split(",") if part.strip())
        if not chosen or any(fmt not in FORMATS for fmt in chosen):
            raise UsageError(f"--format {formats}", hint="use csv, npz or csv,npz")
        if jobs > 1 and scheduler is not None:
            raise UsageError(
                "--jobs and --scheduler both say where the units run",
                hint="give --scheduler local:N for N local processes on a cluster, or --jobs alone",
            )
        from ecssgyro.core.cluster import cluster_executor, parse_scheduler

        where = None if scheduler is None else parse_scheduler(scheduler)
        with contextlib.ExitStack() as stack:
            executor = None if where is None else stack.enter_context(cluster_executor(where))
            summary = simulate_campaign(
                model,
                profile,
                out,
                units=units,
                seed=seed,
                case=cast(Literal["nominal", "worst-case", "ensemble"], case),
                formats=chosen,
                force=force,
                append=append,
                first_unit=first_unit,
                jobs=jobs,
                executor=executor,
                eol_allowances=load_allowances(eol_allowances) if eol_allowances else (),
                progress=None
                if quiet
                else _LongJob(Progress(sys.stderr, "simulate", "output samples")),
                invocation=f"ecssgyro {__version__} simulate {model.name} --units {units} "
                f"--first-unit {first_unit} --seed {seed} --case {case}"
                + (f" --eol-allowances {eol_allowances.name}" if eol_allowances else ""),
            )
        typer.echo(
            f"{len(summary.units)} unit(s), {len(summary.record_files)} record file(s), "
            f"{summary.samples} samples; campaign: {summary.campaign_file}"
        )


class _LongJob:
    """Pass progress on once the job has run for a couple of seconds; short runs stay quiet."""

    AFTER_SECONDS = 2.0

    def __init__(self, report: Callable[[int, int], None]) -> None:
        self.report = report
        self.start = time.monotonic()
        self.reporting = False

    def __call__(self, done: int, total: int) -> None:
        self.reporting = self.reporting or time.monotonic() - self.start >= self.AFTER_SECONDS
        if self.reporting:
            self.report(done, total)
