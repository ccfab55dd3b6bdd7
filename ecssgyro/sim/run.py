"""Simulate a campaign: N units of a model through profiles, records and campaign file out.

This is the library behind ``ecssgyro simulate``. Units are drawn from the model's ensemble
(seed, unit number), each runs every profile, and each axis and path (raw, filtered) gives
one record, written as CSV and/or NPZ under ``records/<serial>/``; ``campaign.yaml``
describes them all. The same inputs and seed give byte-identical files.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ecssgyro.core.constants import STANDARD_GRAVITY
from ecssgyro.core.errors import OutputError, UsageError
from ecssgyro.core.files import staged_folder, write_atomically
from ecssgyro.core.version import __version__
from ecssgyro.core.yaml import load_model
from ecssgyro.data.campaign import (
    Campaign,
    CampaignRecord,
    CampaignSite,
    CampaignUnit,
    Conditions,
    DeclaredFilter,
    EolAllowance,
    Orientation,
    SegmentSummary,
    dump_campaign,
    load_campaign,
)
from ecssgyro.data.digest import sha256_of
from ecssgyro.sim.chain import srf_basis
from ecssgyro.sim.engine import make_grid, simulate_chunks
from ecssgyro.sim.ensemble import UnitParameters, draw_unit
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import (
    ConstantRate,
    Profile,
    Segment,
    Sine,
    Steps,
    Sweep,
    direction_vector,
    segment_length,
)
from ecssgyro.sim.quantities import Case
from ecssgyro.sim.records import RecordWriter, columns

FORMATS = ("csv", "npz")


@dataclass(frozen=True)
class SimulationSummary:
    """What a campaign simulation wrote."""

    campaign_file: Path
    record_files: tuple[Path, ...]
    units: tuple[str, ...]
    samples: int


def load_gyro_model(path: str | Path) -> GyroModel:
    """Read an FMM model YAML; errors carry file:line:column."""
    return load_model(path, GyroModel, "an FMM model", "fmm-model.schema.json")


def load_profile(path: str | Path) -> Profile:
    """Read an input profile YAML; errors carry file:line:column."""
    return load_model(path, Profile, "an FMM test profile", "fmm-profile.schema.json")


def _vector(values: npt.NDArray[np.float64]) -> tuple[float, float, float]:
    rounded = [round(float(v), 12) + 0.0 for v in values]
    return (rounded[0], rounded[1], rounded[2])


def _frame(matrix: npt.NDArray[np.float64]) -> tuple[tuple[float, float, float], ...]:
    """The reference frame's X, Y, Z axes (columns of reference -> ENU) as ENU vectors."""
    return tuple(_vector(matrix[:, k]) for k in range(3))


def _segments(profile: Profile, direction: npt.NDArray[np.float64]) -> list[SegmentSummary]:
    out = []
    start = 0.0
    orientation = profile.orientation
    first_orientation = profile.segments[0].orientation or orientation
    first_table = profile.segments[0].table_axis
    for segment in profile.segments:
        if segment.orientation is not None:
            orientation = segment.orientation
        length = segment_length(segment)
        same = orientation == first_orientation and segment.table_axis == first_table
        rates: list[str] = []
        frequency = None
        if isinstance(segment, ConstantRate):
            rates = [segment.rate.text]
        elif isinstance(segment, Steps):
            rates = [rate.text for rate in segment.rates]
        elif isinstance(segment, Sine):
            rates, frequency = [segment.amplitude.text], segment.frequency.text
        elif isinstance(segment, Sweep):
            rates = [segment.amplitude.text]
            frequency = f"{segment.f_start.text} to {segment.f_stop.text}"
        out.append(
            SegmentSummary.model_validate(
                {
                    "kind": segment.kind,
                    "start": f"{start!r} s",
                    "duration": f"{length!r} s",
                    "rates": rates,
                    "input_axis": _vector(orientation.matrix() @ direction),
                    "frequency": frequency,
                    # only where the mounting differs from the first segment's
                    "table_axis": None if same else _vector(direction_vector(segment.table_axis)),
                    "frame": None if same else _frame(orientation.matrix()),
                    **_environment(segment),
                }
            )
        )
        start += length
    return out


def _environment(segment: Segment) -> dict[str, object]:
    """The field or micro-vibration a segment applies, for its campaign summary (only where
    it applies one, so other campaigns read as before)."""
    out: dict[str, object] = {}
    if segment.magnetic_field is not None:
        out["magnetic_field"] = [component.text for component in segment.magnetic_field]
    if segment.microvibration is not None:
        out["microvibration"] = segment.microvibration.label
        out["vibration_rms"] = f"{segment.microvibration.rms() / STANDARD_GRAVITY:.4g} g0"
    return out


def _events(profile: Profile) -> list[str]:
    events = [f"{c.at.text}: {c.command}" for c in profile.commands]
    events += [
        f"{f.at.text}: {f.failure} failure"
        + (f" for {f.duration.text}" if f.duration else "")
        + (f" on {f.axis}" if f.axis else "")
        + ("" if f.detected else " (undetected)")
        for f in profile.failures
    ]
    events += [f"{e.at.text}: {e.environment}" for e in profile.environment_steps]
    return events


def _record_entry(
    model: GyroModel,
    profile: Profile,
    serial: str,
    axis_index: int,
    path: str,
    files: list[str],
    facts: dict[str, str],
) -> CampaignRecord:
    """The campaign entry of one written record; `facts` holds its duration and SHA-256."""
    axis = model.axes[axis_index]
    direction = np.array(axis.direction)
    srf_x, srf_y = srf_basis(direction)
    segments = _segments(profile, direction)
    rates: list[str] = []
    for segment in segments:
        rates += [rate.text for rate in segment.rates if rate.text not in rates]
    first = profile.segments[0]
    orientation = first.orientation or profile.orientation
    stimulus = "; ".join(
        f"{s.kind} {s.amplitude.text} from {s.start.text} for {s.duration.text}"
        for s in profile.stimulation
        if s.axis in (None, axis.name)
    )
    thermal = "constant" if not profile.thermal else "plateaus and ramps"
    return CampaignRecord.model_validate(
        {
            "file": files[0],
            "format": Path(files[0]).suffix.lstrip("."),
            "alternates": files[1:],
            "unit": serial,
            "axis": axis.name,
            "role": profile.role,
            "profile": profile.name,
            "output": model.output.type,
            "processing": path,
            "compensated": model.compensation.enabled,
            "sample_rate": model.output.sample_rate.text,
            **facts,
            "orientation": Orientation(
                input_axis=_vector(orientation.matrix() @ direction),
                table_axis=_vector(direction_vector(first.table_axis)),
                srf_x=_vector(orientation.matrix() @ srf_x),
                srf_y=_vector(orientation.matrix() @ srf_y),
                frame=_frame(orientation.matrix()),
            ),
            "applied_rates": rates,
            "stimulus": stimulus or None,
            "segments": segments,
            "conditions": Conditions.model_validate(
                {
                    "temperature": profile.temperature.text,
                    "thermal": thermal,
                    "environment": profile.environment.label if profile.environment else None,
                    "phase": profile.environment.phase if profile.environment else None,
                    "start": profile.start,
                    "events": _events(profile),
                    "elapsed": profile.elapsed.text if profile.elapsed else None,
                }
            ),
        }
    )


def _declared_filters(model: GyroModel) -> list[DeclaredFilter]:
    """The FMM's anti-aliasing filter, as a supplier would declare it (5.4.10.2).

    The simulator runs it digitally at the oversampled rate and reads it at each output
    sample; declared as the analog Butterworth it discretises, with the model's delay.
    """
    if not model.anti_aliasing.enabled:
        return []
    cutoff = model.anti_aliasing.cutoff_ratio * model.filter_frequency
    return [
        DeclaredFilter.model_validate(
            {
                "model": model.name,
                "kind": "butterworth",
                "order": model.anti_aliasing.order,
                "cutoff": f"{cutoff!r} Hz",
                "delay": model.timing.delay.text,
                "document": f"FMM model '{model.name}'",
            }
        )
    ]


def check_output_dir(out_dir: Path, force: bool) -> None:
    """Refuse a non-empty output folder unless forced."""
    if out_dir.exists() and not out_dir.is_dir():
        raise UsageError(
            f"{out_dir} exists and is not a folder",
            hint="choose another output folder",
            setting="output",
        )
    if out_dir.is_dir() and any(out_dir.iterdir()) and not force:
        raise UsageError(
            f"output folder {out_dir} is not empty",
            hint="choose an empty folder, or allow writing over its files",
            setting="force",
        )


def _write_records(
    model: GyroModel,
    profile: Profile,
    unit: UnitParameters,
    out_dir: Path,
    *,
    seed: int,
    case: Case,
    formats: tuple[str, ...],
    chunk: int,
    advance: Callable[[int], None],
) -> tuple[list[CampaignRecord], list[Path], int]:
    """One unit through one profile, chunk by chunk: its record files and campaign entries."""
    folder = out_dir / "records" / unit.serial
    folder.mkdir(parents=True, exist_ok=True)
    names = [a.name for a in model.axes]
    rows = make_grid(model, profile).n_out
    writers: list[RecordWriter] = []
    keys: list[tuple[str, str]] = []
    for parts in simulate_chunks(model, profile, unit, seed, chunk):
        if not writers:
            for output in parts:
                comment = (
                    f"ecssgyro {__version__} simulate: model '{model.name}', unit "
                    f"{unit.serial}, axis {output.axis}, {output.path} output, profile "
                    f"'{profile.name}', seed {seed}, case {case}"
                )
                stem = folder / f"{profile.name}_{output.axis}_{output.path}"
                writers.append(RecordWriter(stem, formats, rows, [comment]))
                keys.append((output.axis, output.path))
        for writer, output in zip(writers, parts, strict=True):
            out = model.output
            writer.append(columns(output, out.type, out.rate_unit, out.angle_unit))
        advance(sum(output.time_tag.size for output in parts))
    entries: list[CampaignRecord] = []
    written: list[Path] = []
    for writer, (axis, path) in zip(writers, keys, strict=True):
        files = writer.close()
        # list the files in the order of --format, the first being the record's main file
        files.sort(key=lambda f: formats.index(f.suffix.lstrip(".")))
        written += files
        relative = [f.relative_to(out_dir).as_posix() for f in files]
        facts = {
            "duration": f"{rows / model.output.sample_rate.si:.12g} s",
            "sha256": sha256_of(files[0]),
        }
        entries.append(
            _record_entry(model, profile, unit.serial, names.index(axis), path, relative, facts)
        )
    return entries, written, rows * len(writers)


_Options = tuple[int, Case, tuple[str, ...], int]  # seed, case, formats, chunk


def _write_profile_from_files(
    model_path: Path,
    profile_paths: list[Path],
    number: int,
    index: int,
    out_dir: Path,
    options: _Options,
) -> tuple[list[CampaignRecord], list[Path], int]:
    """One unit through one profile in a worker (a process or a cluster's): the model's
    parameter types do not pickle, so the worker reads the files again and draws its unit
    itself (the same draw: each unit and profile has its own random streams)."""
    model = load_gyro_model(model_path)
    profile = load_profile(profile_paths[index])
    unit = draw_unit(model, number, options[0], options[1])
    return _write_unit(model, [profile], unit, out_dir, options)


def _write_unit(
    model: GyroModel,
    profiles: list[Profile],
    unit: UnitParameters,
    out_dir: Path,
    options: _Options,
    advance: Callable[[int], None] = lambda count: None,
) -> tuple[list[CampaignRecord], list[Path], int]:
    """One unit through every profile; `advance` hears of every chunk written."""
    seed, case, formats, chunk = options
    records: list[CampaignRecord] = []
    written: list[Path] = []
    samples = 0
    for profile in profiles:
        entries, files, count = _write_records(
            model,
            profile,
            unit,
            out_dir,
            seed=seed,
            case=case,
            formats=formats,
            chunk=chunk,
            advance=advance,
        )
        records += entries
        written += files
        samples += count
    return records, written, samples


def _previous_campaign(campaign_file: Path, latitude: float) -> Campaign:
    """The campaign to append to; its site must be the profiles' site."""
    if not campaign_file.is_file():
        raise UsageError(
            f"there is no {campaign_file} to append the units to",
            hint="simulate once without appending first",
            setting="append",
        )
    previous = load_campaign(campaign_file)
    if previous.site.latitude.si != latitude:
        raise UsageError(
            "cannot append: the profiles' site latitude differs from "
            f"{previous.site.latitude.text} in {campaign_file}",
            hint="one campaign has one test site",
        )
    return previous


def _spread(
    model_path: Path,
    profile_paths: list[Path],
    drawn: list[UnitParameters],
    target: Path,
    options: _Options,
    jobs: int,
    executor: Executor | None,
    advance: Callable[[int], None],
) -> list[tuple[list[CampaignRecord], list[Path], int]]:
    """Every (unit, profile) pair as one job, in `executor` or a pool of `jobs` processes,
    each writing its records straight into `target`; gathered per unit, in profile order."""
    pairs = [(unit.number, index) for unit in drawn for index in range(len(profile_paths))]
    work = partial(
        _write_profile_from_files, model_path.resolve(), [p.resolve() for p in profile_paths]
    )
    arguments = (
        [number for number, _ in pairs],
        [index for _, index in pairs],
        [target.absolute()] * len(pairs),
        [options] * len(pairs),
    )
    runs: list[tuple[list[CampaignRecord], list[Path], int]] = []
    with contextlib.ExitStack() as stack:
        pool = executor or stack.enter_context(
            ProcessPoolExecutor(max_workers=min(jobs, len(pairs)))
        )
        for result in pool.map(work, *arguments):
            runs.append(result)
            advance(result[2])
    unseen = [path for _, files, _ in runs for path in files if not path.is_file()]
    if unseen:
        raise OutputError(
            f"the workers wrote {unseen[0]} ({len(unseen)} records in all) where this machine "
            "does not see it",
            hint="simulate into a folder that the workers and this machine share at the same path",
        )
    per_unit = len(profile_paths)
    results = []
    for start in range(0, len(runs), per_unit):
        group = runs[start : start + per_unit]
        results.append(
            (
                [entry for entries, _, _ in group for entry in entries],
                [file for _, files, _ in group for file in files],
                sum(count for _, _, count in group),
            )
        )
    return results


def simulate_campaign(
    model_path: Path,
    profile_paths: list[Path],
    out_dir: Path,
    *,
    units: int = 1,
    seed: int = 0,
    case: Case = "ensemble",
    formats: tuple[str, ...] = FORMATS,
    force: bool = False,
    append: bool = False,
    first_unit: int = 1,
    chunk: int = 1 << 18,
    jobs: int = 1,
    executor: Executor | None = None,
    progress: Callable[[int, int], None] | None = None,
    eol_allowances: Sequence[EolAllowance] = (),
    invocation: str | None = None,
) -> SimulationSummary:
    """Simulate `units` units through every profile; write records and campaign.yaml.

    With `append`, the units join the campaign already in `out_dir` (same site, new serials):
    a campaign can so mix units of several models, e.g. one out of its limits among good
    ones. `first_unit` numbers the units (and keys their draws) from that number on.
    Records are generated and written `chunk` output samples at a time; with `jobs` > 1
    each unit's run through each profile is one job of a pool of that many processes, or of
    `executor` (a Dask cluster's: its workers write into the campaign folder, which they
    must reach at the same path); each unit and profile draws from its own streams, so the
    files are the same. `progress`, if given, is called with the output samples done and
    their total: after each chunk, or after each job in a pool.
    `eol_allowances` are the supplier's declared EOL allowances (5.1.2c) the campaign carries:
    the FMM draws BOL units, and EOL requirements need them. `invocation` is how the campaign
    file records what generated it (the CLI gives its command line); by default, the settings
    in words.
    """
    if units < 1:
        raise UsageError(f"{units} units: at least one unit is needed", setting="units")
    if jobs < 1:
        raise UsageError(f"{jobs} processes: at least one is needed", setting="jobs")
    if first_unit < 1:
        raise UsageError(
            f"first unit {first_unit}: units are numbered from 1", setting="first_unit"
        )
    if seed < 0:
        raise UsageError(f"seed {seed}: the seed is a non-negative integer", setting="seed")
    if not profile_paths:
        raise UsageError(
            "no profile given", hint="give at least one input profile", setting="profile"
        )
    model = load_gyro_model(model_path)
    profiles = [load_profile(path) for path in profile_paths]
    names = [profile.name for profile in profiles]
    if len(set(names)) != len(names):
        raise UsageError(f"two profiles share a name: {names}", hint="names key the file names")
    site = profiles[0].site
    for path, profile in zip(profile_paths, profiles, strict=True):
        if profile.site.latitude.si != site.latitude.si:
            raise UsageError(
                f"{path}: site latitude {profile.site.latitude.text} differs from "
                f"{site.latitude.text}",
                hint="one campaign has one test site; simulate each site apart",
            )
    campaign_file = out_dir / "campaign.yaml"
    previous = _previous_campaign(campaign_file, site.latitude.si) if append else None
    if previous is None:
        check_output_dir(out_dir, force)

    records: list[CampaignRecord] = list(previous.records) if previous else []
    written: list[Path] = []
    campaign_units: list[CampaignUnit] = list(previous.units) if previous else []
    drawn = [draw_unit(model, n, seed, case) for n in range(first_unit, first_unit + units)]
    clash = sorted({u.serial for u in campaign_units} & {u.serial for u in drawn})
    if clash:
        raise UsageError(
            f"unit {clash[0]} is already in {campaign_file}",
            hint="use another serial_prefix in the model or another first unit number",
            setting="first_unit",
        )
    # check every profile against the model before writing
    rows = [make_grid(model, profile).n_out for profile in profiles]
    outputs = len(model.axes) * (2 if model.anti_aliasing.enabled else 1)  # raw and filtered
    done, total = 0, units * sum(rows) * outputs

    def advance(count: int) -> None:
        nonlocal done
        done += count
        if progress is not None:
            progress(done, total)

    # A new campaign is written into a hidden folder beside out_dir that takes its place at
    # the end; killed half-way, out_dir holds no campaign.yaml over a mix of records.
    # Appending adds new serials' folders, and campaign.yaml is replaced last, all at once.
    destination: contextlib.AbstractContextManager[Path]
    if previous is None:
        destination = staged_folder(out_dir, marker="campaign.yaml")
    else:
        destination = contextlib.nullcontext(out_dir)
    with destination as target:
        samples = 0
        options: _Options = (seed, case, formats, chunk)
        if executor is not None or (jobs > 1 and len(drawn) * len(profiles) > 1):
            results = _spread(
                model_path, profile_paths, drawn, target, options, jobs, executor, advance
            )
        else:
            results = [
                _write_unit(model, profiles, unit, target, options, advance) for unit in drawn
            ]
        for unit, (entries, files, count) in zip(drawn, results, strict=True):
            campaign_units.append(
                CampaignUnit(
                    serial=unit.serial, model=model.name, simulated=True, truth=unit.truth()
                )
            )
            records += entries
            written += files
            samples += count
        generator = invocation or (
            f"ecssgyro {__version__} simulate {model_path.name}: {units} unit(s) from unit "
            f"{first_unit}, seed {seed}, case {case}"
        )
        description = f"{units} unit(s) of '{model.name}' through {len(profiles)} profile(s)."
        campaign = Campaign(
            campaign=previous.campaign if previous else f"{model.name}: simulated campaign",
            description=f"{previous.description} {description}" if previous else description,
            generator=f"{previous.generator}; {generator}" if previous else generator,
            site=previous.site
            if previous
            else CampaignSite.model_validate(
                {
                    "name": site.name,
                    "latitude": site.latitude.text,
                    "earth_rate": site.earth_rate.text,
                }
            ),
            units=campaign_units,
            records=records,
            evidence=previous.evidence if previous else [],
            eol_allowances=[*(previous.eol_allowances if previous else []), *eol_allowances],
            filters=_declared_filters(model),
        )
        write_atomically(target / "campaign.yaml", dump_campaign(campaign), replace=True)
    written = [out_dir / path.absolute().relative_to(target.absolute()) for path in written]
    return SimulationSummary(
        campaign_file, tuple(written), tuple(u.serial for u in campaign_units), samples
    )
