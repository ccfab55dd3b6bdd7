"""`ecssgyro verify SPEC CAMPAIGN -o results.json`: a verdict per requirement, with evidence."""

from __future__ import annotations

import json
import re
import sys
from concurrent.futures import Executor
from contextlib import AbstractContextManager, nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Literal

import typer

from ecssgyro.cli._output import STDOUT, check_writable, say, write_output
from ecssgyro.cli._progress import Progress
from ecssgyro.core.errors import UsageError, printable

if TYPE_CHECKING:
    from ecssgyro.core.cluster import Scheduler
    from ecssgyro.verify.results import Results, Signature
    from ecssgyro.verify.tasks import Outcome, RecordTask


class _Analysed:
    """The engine's progress (one call per record analysis) as a progress bar with an ETA on
    a terminal, one line per analysis in a log; a record's problem is always printed."""

    def __init__(self, progress: Progress) -> None:
        self.progress = progress

    def __call__(self, index: int, total: int, task: RecordTask, outcome: Outcome) -> None:
        path = Path(task.path)
        name = f"{path.parent.name}/{path.name}"  # the unit's folder tells two units apart
        self.progress(index, total, f"{task.analysis} {name}")
        if outcome.problem is not None:
            self.progress.note(f"{task.analysis} {name}: problem: {outcome.problem}")


def _limit_cell(limit: str | None, bound: str | None) -> str:
    """'<= 0.01 deg/h' or '>= 10 Hz': which side of the limit complies."""
    if not limit:
        return "-"
    return f"{'>=' if bound == 'lower' else '<='} {limit}"


def summary_table(results: Results) -> str:
    """One line per requirement: id, verdict, value, what the value is, limit, margin; then the
    warnings about the evidence (simulated units, ensemble shortfall, EOL not shown)."""
    from ecssgyro.report.evidence import banners, value_basis
    from ecssgyro.report.texts import margin_percent_text
    from ecssgyro.verify.results import VERDICT_ABBREVIATIONS

    rows = [("requirement", "verdict", "value", "value is", "limit", "margin")]
    for result in results.requirements:
        rows.append(
            (
                result.id,
                VERDICT_ABBREVIATIONS[result.verdict],
                result.measured.text if result.measured else "-",
                value_basis(result) or "-",
                _limit_cell(result.limit, result.bound),
                margin_percent_text(result.margin_percent),
            )
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = [
        "  ".join(cell.ljust(width) for cell, width in zip(row, widths, strict=True)).rstrip()
        for row in rows
    ]
    counts = ", ".join(
        f"{count} {VERDICT_ABBREVIATIONS[verdict]}"
        for verdict, count in results.summary.items()
        if count
    )
    lines.extend(banners(results))
    lines.append(f"{len(results.requirements)} requirements: {counts}")
    return "\n".join(lines)


def verify_command(
    spec: Annotated[Path, typer.Argument(help="The procurement spec YAML.")],
    campaign: Annotated[Path, typer.Argument(help="The test campaign YAML.")],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="Results JSON to write; - for stdout.")
    ],
    only: Annotated[
        list[str] | None, typer.Option("--only", help="Verify only this requirement id (repeat).")
    ] = None,
    jobs: Annotated[int, typer.Option("--jobs", help="Records analysed in parallel.")] = 1,
    scheduler: Annotated[
        str | None,
        typer.Option(
            "--scheduler",
            help="Run the record analyses on a Dask cluster: tcp://HOST:8786 for a running "
            "scheduler, local:N for N local worker processes.",
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite the results file.")] = False,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="No progress on stderr.")] = False,
    soc: Annotated[
        Path | None,
        typer.Option(
            "--soc",
            help="The supplier's statement of compliance: its answers, documents and the "
            "waivers of the register it names are rolled up over the verdicts.",
        ),
    ] = None,
    prepared_by: Annotated[
        str | None,
        typer.Option("--prepared-by", help="Who prepared the results: 'Name[, YYYY-MM-DD]'."),
    ] = None,
    checked_by: Annotated[
        str | None,
        typer.Option("--checked-by", help="Who checked them: 'Name[, YYYY-MM-DD]'."),
    ] = None,
    approved_by: Annotated[
        str | None,
        typer.Option("--approved-by", help="Who approved them: 'Name[, YYYY-MM-DD]'."),
    ] = None,
) -> int:
    """Verify a spec against a campaign; exit 1 unless every requirement is compliant, NA or
    compliant with an accepted waiver."""
    if jobs < 1:
        raise UsageError(f"--jobs {jobs} is not a number of processes", hint="use --jobs 1 or more")
    if jobs > 1 and scheduler is not None:
        raise UsageError(
            "--jobs and --scheduler both say where the analyses run",
            hint="give --scheduler local:N for N local processes on a cluster, or --jobs alone",
        )
    where = None
    if scheduler is not None:
        from ecssgyro.core.cluster import parse_scheduler

        where = parse_scheduler(scheduler)
    signers: tuple[tuple[Role, str, str | None], ...] = (
        ("prepared", "--prepared-by", prepared_by),
        ("checked", "--checked-by", checked_by),
        ("approved", "--approved-by", approved_by),
    )
    signatures = [_signature(r, flag, text) for r, flag, text in signers if text is not None]
    check_writable(output, force, inputs=(spec, campaign, *((soc,) if soc else ())))
    from ecssgyro.data.campaign import load_campaign
    from ecssgyro.spec.compliance_statement import check_answers, load_statement
    from ecssgyro.spec.deviations import load_register
    from ecssgyro.spec.loader import load_spec
    from ecssgyro.verify.engine import verify
    from ecssgyro.verify.signoff import signed

    check_writable(output, force, inputs=load_campaign(campaign).files(campaign))
    statement = load_statement(soc) if soc is not None else None
    register_path = statement.register_path() if statement is not None else None
    register = load_register(register_path) if register_path is not None else None
    if register_path is not None:
        check_writable(output, force, inputs=(register_path,))
    loaded = load_spec(spec)
    if statement is not None:
        check_answers(statement, loaded.spec)
    progress = _Analysed(Progress(sys.stderr, "verify", "analyses", every_step=True))
    with _executor(where) as executor:
        results = verify(
            loaded,
            campaign,
            only=tuple(only or ()),
            jobs=jobs,
            executor=executor,
            progress=None if quiet else progress,
            statement=statement,
            register=register,
        )
    results = signed(results, signatures)
    write_output(
        output,
        json.dumps(results.model_dump(mode="json"), indent=1, sort_keys=True) + "\n",
        replace=force,
    )
    say(printable(summary_table(results)), output)
    if output != STDOUT:
        typer.echo(f"results: {output}")
    closed = ("compliant", "not-applicable", "compliant-with-waiver")
    passed = all(r.verdict in closed for r in results.requirements)
    return 0 if passed else 1


def _executor(where: Scheduler | None) -> AbstractContextManager[Executor | None]:
    """The cluster's executor for `--scheduler`; none (the local pool) without it."""
    if where is None:
        return nullcontext(None)
    from ecssgyro.core.cluster import cluster_executor

    return cluster_executor(where)


Role = Literal["prepared", "checked", "approved"]
_SIGNATURE = re.compile(r"^(?P<name>.*?)(?:,\s*(?P<date>\d{4}-\d{2}-\d{2}))?\s*$")


def _signature(role: Role, flag: str, text: str) -> Signature:
    """'A. Engineer (EGS), 2026-12-15' -> a signature with its date; the date is optional."""
    from ecssgyro.verify.results import Signature

    match = _SIGNATURE.match(text)
    name = match["name"].strip() if match else ""
    if not name:
        raise UsageError(f"{flag} '{text}' names nobody", hint=f"write {flag} 'Name, YYYY-MM-DD'")
    assert match is not None
    return Signature(role=role, name=name, date=match["date"])


def register(app: typer.Typer) -> None:
    app.command("verify")(verify_command)
