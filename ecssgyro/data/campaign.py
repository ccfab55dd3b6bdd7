"""The campaign file: which records exist, of which unit, taken how (issue 6's description).

A campaign, measured or simulated, lists the test site (latitude, Earth rate), the units of
the statistical ensemble (serial, model, BOL or EOL) and their records: file, unit, axis,
role, input-axis orientation, applied rates or stimulus, output type, raw or filtered,
compensated or not, and the conditions during the record. It also carries the evidence of
requirements verified by analysis, review of design or inspection, and declared EOL
allowances. Relative file paths resolve against the campaign file's folder.

The simulator writes it; the verification engine reads it.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator

from ecssgyro.core.errors import EcssGyroError, Location, RecordError, excerpt
from ecssgyro.core.files import confined
from ecssgyro.core.quantities import (
    AngleQ,
    Dimension,
    FrequencyQ,
    Quantity,
    RateQ,
    TemperatureQ,
    TimeQ,
)
from ecssgyro.core.units import si_value
from ecssgyro.core.yaml import load_model
from ecssgyro.data.remote import is_url

#: What a record serves to verify; the FMM's profiles carry the same roles.
Role = Literal[
    "static",
    "motion-table",
    "multi-position",
    "switch-on",
    "start-up",
    "thermal-plateau",
    "thermal-ramp",
    "environment",
    "sine",
    "timing",
    "stimulation",
    "failure",
    "magnetic",
    "specific-force",
    "micro-vibration",
    "alignment",
]


FluxQ = Annotated[Quantity, Dimension("magnetic flux density")]
LinearAccelerationQ = Annotated[Quantity, Dimension("acceleration")]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class CampaignSite(_Strict):
    """Where the records were taken (5.2g)."""

    name: str = Field(description="Site name.")
    latitude: AngleQ = Field(description="Geodetic latitude.")
    earth_rate: RateQ = Field(description="Earth rotation rate used for the corrections.")


class CampaignUnit(_Strict):
    """One unit of the statistical ensemble (5.1)."""

    serial: str = Field(description="Serial number.")
    model: str = Field(description="Gyro model name.")
    life: Literal["BOL", "EOL"] = Field("BOL", description="Beginning or end of life.")
    simulated: bool = Field(False, description="True for units drawn by the FMM.")
    truth: dict[str, object] | None = Field(
        None, description="Simulated units: the parameter values drawn (SI floats)."
    )


class Orientation(_Strict):
    """Input-axis orientation at the record start, as unit vectors in East-North-Up."""

    input_axis: tuple[float, float, float] = Field(
        description="Nominal sensing axis in ENU at table angle zero (first segment)."
    )
    table_axis: tuple[float, float, float] = Field(
        description="Motion table rotation axis in ENU (first segment)."
    )
    srf_x: tuple[float, float, float] | None = Field(
        None, description="X of the axis's sensing reference frame in ENU (misalignment x)."
    )
    srf_y: tuple[float, float, float] | None = Field(
        None, description="Y of the axis's sensing reference frame in ENU (misalignment y)."
    )
    frame: tuple[tuple[float, float, float], ...] | None = Field(
        None,
        description="The unit reference frame's X, Y and Z axes in ENU at table angle zero "
        "(first segment); lets a procedure express the table axis in the unit's frame "
        "(misalignment, 5.4.5.3).",
    )


class SegmentSummary(_Strict):
    """One motion segment of the record, for procedures that pick rates or positions."""

    kind: str = Field(description="static, rate, steps, sine, sweep or ramp.")
    start: TimeQ = Field(description="Start, in reference time.")
    duration: TimeQ = Field(description="Duration.")
    rates: list[RateQ] = Field(default_factory=list, description="Table rates applied.")
    input_axis: tuple[float, float, float] = Field(
        description="Nominal sensing axis in ENU at table angle zero during the segment."
    )
    frequency: str | None = Field(None, description="Sine frequency or sweep range.")
    table_axis: tuple[float, float, float] | None = Field(
        None,
        description="Motion table rotation axis in ENU during the segment; none: the "
        "record's orientation.table_axis.",
    )
    frame: tuple[tuple[float, float, float], ...] | None = Field(
        None,
        description="The unit reference frame's X, Y and Z axes in ENU at table angle zero "
        "during the segment; none: the record's orientation.frame.",
    )
    magnetic_field: tuple[FluxQ, FluxQ, FluxQ] | None = Field(
        None,
        description="Flux density applied during the segment along the unit reference "
        "frame's X, Y and Z (Helmholtz coil, 5.4.2.2.6a); none: no field applied.",
    )
    microvibration: str | None = Field(
        None, description="Micro-vibration environment applied during the segment (5.4.2.2.6c)."
    )
    vibration_rms: LinearAccelerationQ | None = Field(
        None, description="Root mean square acceleration of that micro-vibration."
    )


class Conditions(_Strict):
    """Conditions during the record."""

    temperature: TemperatureQ = Field(description="Environment temperature at the start.")
    thermal: str = Field("constant", description="constant, plateaus or ramps.")
    environment: str | None = Field(None, description="Environment label, e.g. vibration.")
    phase: Literal["before", "after"] | None = Field(
        None, description="Before or after that environment."
    )
    start: str = Field("measurement", description="Gyro state at the record start.")
    events: list[str] = Field(
        default_factory=list, description="Timed commands, failures and steps, as text."
    )
    elapsed: TimeQ | None = Field(
        None,
        description="Record start counted from the campaign start (e.g. '30 day'): dates "
        "the estimates of a stability over a period (5.4.4.3l, 5.4.5.3d).",
    )


class CampaignRecord(_Strict):
    """One record file and how it was taken."""

    file: str = Field(
        description="Record file, relative to the campaign file; or an fsspec URL "
        "(s3://bucket/key.npz, file:///shared/x.npz) read in blocks where the records are read."
    )
    format: Literal["csv", "npz", "npy", "hdf5"] = Field(description="File format.")
    alternates: list[str] = Field(
        default_factory=list, description="Other files holding the same data (other formats)."
    )
    unit: str = Field(description="Serial of the unit.")
    axis: str = Field(description="Sensing axis name.")
    role: Role = Field(description="What the record serves to verify.")
    profile: str = Field(description="Name of the input profile.")
    output: Literal["rate", "increment", "cumulated_increment"] = Field(
        description="Measurement output type."
    )
    processing: Literal["raw", "filtered"] = Field(description="Raw or anti-aliasing filtered.")
    compensated: bool = Field(description="Compensated output (5.2k).")
    sample_rate: str = Field(description="Output sampling frequency, with unit.")
    duration: TimeQ | None = Field(
        None, description="Record length, samples x sample interval; checked against the file."
    )
    sha256: str | None = Field(
        None,
        pattern=r"^[0-9a-f]{64}$",
        description="SHA-256 of the record file's bytes; verify refuses a file that differs.",
    )
    orientation: Orientation = Field(description="Orientation at the start.")
    applied_rates: list[RateQ] = Field(
        default_factory=list, description="Distinct table rates applied during the record."
    )
    stimulus: str | None = Field(None, description="Stimulation applied, as text.")
    segments: list[SegmentSummary] = Field(default_factory=list, description="Motion segments.")
    conditions: Conditions = Field(description="Temperature, environment and events.")

    @field_validator("file")
    @classmethod
    def _relative_inside(cls, name: str) -> str:
        if is_url(name):
            return name  # named in full by its storage: not confined to the campaign's folder
        if Path(name).is_absolute() or ".." in Path(name).parts:
            raise ValueError(
                f"record file {excerpt(name)} is not a path inside the campaign's folder "
                "(hint: name it relative to the campaign file, without '..')"
            )
        return name

    @field_validator("sample_rate")
    @classmethod
    def _a_frequency(cls, text: str) -> str:
        try:
            value = si_value(text, "frequency")
        except EcssGyroError as error:
            raise ValueError(f"sample_rate: {error.message} (hint: write e.g. '100 Hz')") from None
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"sample_rate {text} is not a positive frequency")
        return text

    def declared_end(self) -> float | None:
        """The record length the campaign states, s: `duration`, else the segments' end."""
        if self.duration is not None:
            return self.duration.si
        if self.segments:
            return max(s.start.si + s.duration.si for s in self.segments)
        return None


class Evidence(_Strict):
    """Evidence for a requirement verified by analysis, review of design or inspection."""

    requirement: str = Field(description="Requirement id.")
    method: Literal["analysis", "review-of-design", "inspection", "test"] = Field(
        description="Verification method."
    )
    document: str = Field(description="Document reference.")
    issue: str = Field(description="Document issue.")
    value: str | None = Field(None, description="Declared value with its unit.")
    verdict: str | None = Field(None, description="Declared verdict.")
    responsible: str = Field(description="Responsible entity.")


class EolAllowance(_Strict):
    """A declared end-of-life allowance (ageing, radiation) with its analysis (5.1.2c)."""

    metric: str = Field(description="Metric the allowance adds to, e.g. bias.")
    kind: Literal["ageing", "radiation", "other"] = Field(description="Cause.")
    value: str = Field(description="Allowance with its unit.")
    analysis: str = Field(description="Reference of the supporting analysis.")


class DeclaredAllowances(_Strict):
    """A file of declared EOL allowances alone, for a campaign that is written by a tool (the
    simulator) and still needs the supplier's EOL analysis (5.1.2c)."""

    eol_allowances: list[EolAllowance] = Field(
        min_length=1, description="Declared EOL allowances, each with its analysis."
    )


class DeclaredFilter(_Strict):
    """An anti-aliasing filter as the supplier declares it (5.4.10.2), for the template check
    where a sine test cannot reach the template's frequencies."""

    model: str | None = Field(None, description="Unit model it applies to; none: every unit.")
    processing: Literal["filtered", "raw"] = Field(
        "filtered", description="Output path the filter shapes."
    )
    kind: Literal["butterworth", "digital"] = Field(
        description="butterworth (order and cut-off) or digital (b, a at a sampling frequency)."
    )
    order: int | None = Field(None, ge=1, description="Butterworth order.")
    cutoff: FrequencyQ | None = Field(None, description="Butterworth -3 dB cut-off frequency.")
    b: list[float] = Field(default_factory=list, description="Digital numerator in z.")
    a: list[float] = Field(default_factory=list, description="Digital denominator in z.")
    sampling_frequency: FrequencyQ | None = Field(
        None, description="Rate the digital filter runs at."
    )
    delay: TimeQ | None = Field(None, description="Pure delay added to the filter (latency).")
    document: str = Field(description="Where the filter is declared (design file, model).")


class Campaign(_Strict):
    """A test campaign: site, units, records, evidence, EOL allowances."""

    campaign: str = Field(description="Campaign name.")
    description: str = Field("", description="Free text.")
    generator: str | None = Field(None, description="Tool and options that produced it.")
    site: CampaignSite = Field(description="Test site.")
    units: list[CampaignUnit] = Field(min_length=1, description="Units of the ensemble.")
    records: list[CampaignRecord] = Field(default_factory=list, description="Record files.")
    evidence: list[Evidence] = Field(default_factory=list, description="Non-test evidence.")
    eol_allowances: list[EolAllowance] = Field(
        default_factory=list, description="Declared EOL allowances."
    )
    filters: list[DeclaredFilter] = Field(
        default_factory=list, description="Declared anti-aliasing filters (5.4.10.2)."
    )

    @field_validator("records")
    @classmethod
    def _records_of_listed_units(
        cls, records: list[CampaignRecord], info: ValidationInfo
    ) -> list[CampaignRecord]:
        """Each record belongs to a listed unit, and no file counts twice (once per unit)."""
        serials = {unit.serial for unit in info.data.get("units", [])}
        files: dict[str, int] = {}
        hashes: dict[str, int] = {}
        for index, record in enumerate(records):
            if serials and record.unit not in serials:
                raise ValueError(
                    f"records[{index}] ({record.file}) is of unit '{record.unit}', which is not "
                    f"among the units ({', '.join(sorted(serials))}) (hint: add the unit to "
                    "units, or correct the serial)"
                )
            for key, seen, what in ((record.file, files, "file"), (record.sha256, hashes, "data")):
                if key is None:
                    continue
                if key in seen:
                    first = records[seen[key]]
                    raise ValueError(
                        f"records[{index}] ({record.file}, unit {record.unit}) has the same "
                        f"{what} as records[{seen[key]}] ({first.file}, unit {first.unit}) "
                        "(hint: list each record once; one unit's files are not another's)"
                    )
                seen[key] = index
        return records

    def files(self, campaign_file: Path) -> list[Path]:
        """Every local file the campaign names (records and their alternates): inputs to
        protect."""
        names = [n for record in self.records for n in (record.file, *record.alternates)]
        return [_resolve(name, campaign_file) for name in names if not is_url(name)]

    def record_path(self, record: CampaignRecord, campaign_file: Path) -> str:
        """A record's file, resolved against the campaign file's folder; a URL as written."""
        return record.file if is_url(record.file) else str(_resolve(record.file, campaign_file))


def _resolve(name: str, campaign_file: Path) -> Path:
    """A file the campaign names, inside the campaign's folder (symbolic links resolved)."""
    path = confined(campaign_file.parent, name)
    if path is None:
        raise RecordError(
            f"record file {excerpt(name)} is outside the campaign's folder",
            where=Location(str(campaign_file)),
            hint="keep the records in the campaign file's folder or below it, named by "
            "relative paths",
        )
    return path


def load_campaign(path: str | Path) -> Campaign:
    """Read a campaign YAML; errors name file:line:column."""
    return load_model(path, Campaign, "a campaign file", "campaign.schema.json")


def load_allowances(path: str | Path) -> list[EolAllowance]:
    """Read a file of declared EOL allowances; errors name file:line:column."""
    declared = load_model(
        path, DeclaredAllowances, "an EOL allowance file", "eol-allowances.schema.json"
    )
    return declared.eol_allowances


def dump_campaign(campaign: Campaign) -> str:
    """The campaign as YAML text, keys in model order, deterministic."""
    data = campaign.model_dump(mode="json", exclude_none=True)
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
