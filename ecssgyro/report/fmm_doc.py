"""The FMM description document of Annex A (DRD A.2.1 <1> to <6>), built from an FMM model file.

Sections follow the DRD: <1> introduction (purpose, assumptions, status and limitations),
<2> applicable and reference documents, <3> definitions (the glossary of clause 3 and the
FMM's own variable names, 5.5h), <4> the model (the chain from true rate to outputs item by
item of 5.5f, the outputs, the parameters with nominal and worst-case values (5.5g), the
modelling constraints, and the expected outputs for a simulated static profile), <5> the
software tools and <6> the files. The text is ours; the numbers come from the model file and
from running the model.
"""

from __future__ import annotations

import math
import platform
import re
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel

import ecssgyro.sim
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.units import from_si
from ecssgyro.core.version import __version__
from ecssgyro.data.digest import sha256_of
from ecssgyro.report.plots import Figure, figure_from_plot
from ecssgyro.report.views import Entry, Header
from ecssgyro.sim.expected import adev_closed_form, expected_outputs, static_profile
from ecssgyro.sim.parameters import VARIABLES, GyroModel
from ecssgyro.sim.profiles import Profile
from ecssgyro.sim.quantities import Parameter
from ecssgyro.standard import glossary
from ecssgyro.verify.plot_data import AdevCurve, AdevPlot

#: The chain of 5.5f, in the order the model applies it: clause, stage, what the model does,
#: and the parameter groups of the model file that feed the stage.
CHAIN: tuple[tuple[str, str, str, str], ...] = (
    (
        "5.5f.1",
        "Stimuli",
        "The profile sets the motion of the test table (static, constant rates over whole "
        "turns, steps, sines, sweeps, ramps), the mounting of the unit and the site latitude; "
        "the rate in the reference frame is the Earth rate seen by the table plus the table "
        "rate.",
        "profile",
    ),
    (
        "5.5f.2",
        "Projection into the reference frames",
        "Each sensing axis sees the reference-frame rate along its real direction: the nominal "
        "direction (a row of the transformation matrix) tilted by its two misalignment "
        "projections, which drift with the record's date at the ageing rate. Where the profile "
        "measures the mounting on the unit's reference cube, the true mounting is the declared "
        "one turned by a small rotation drawn for the record, of the cube measurement's error.",
        "axes, alignment, profile reference_cube",
    ),
    (
        "5.5f.3",
        "Measurement deadband",
        "Below the deadband half-width the sensed rate gives no output change (dead zone, or "
        "the lock-in law of a ring laser).",
        "deadband",
    ),
    (
        "5.5f.8",
        "Misalignment and scale factor error",
        "The sensed rate is scaled by one plus the scale factor error: a constant part, a part "
        "growing with |rate| over the input range, an asymmetry, a thermal slope, and draws at "
        "each switch-on and environment step.",
        "scale_factor, alignment",
    ),
    (
        "5.5f.9, 5.5f.10",
        "Bias and its environment dependence",
        "A bias is added: constant, thermal slope, thermal-gradient term, switch-on and "
        "environment draws, and the warm-up transient that decays over the warm-up time. With "
        "compensation on, the compensated values apply and the thermal slopes act through the "
        "error of the gyro's own temperature reading. The environment adds, per axis: the dot "
        "product of a magnetic sensitivity vector with the flux density a profile segment "
        "applies; a g-sensitivity vector times the specific force of gravity in the reference "
        "frame, plus a g-squared term per component (equal in opposite positions); and under "
        "a micro-vibration spectrum, its mean square acceleration times the rectification "
        "coefficient plus the g-squared terms along its direction.",
        "bias, environment, compensation, temperature",
    ),
    (
        "5.5f.11",
        "Scale factor dependence on the environment",
        "The thermal slope of the scale factor error follows the unit's temperature "
        "(environment plus self-heating); environment steps shift it by a repeatability draw.",
        "scale_factor, temperature",
    ),
    (
        "5.5f.12",
        "Noise",
        "White rate noise (ARW), true 1/f rate flicker (bias instability; a pole-zero cascade "
        "with Kasdin's 1/f spectrum to 0.012 dB), "
        "rate random walk and rate ramp are added to the rate; angular white noise is added to "
        "the cumulated angle.",
        "noise",
    ),
    (
        "5.5f.13",
        "Saturation",
        "The rate is clipped at the input range and the health status flags it.",
        "input_range",
    ),
    (
        "5.5f.7",
        "Delays",
        "The output lags the motion by a whole number of internal samples.",
        "timing.delay",
    ),
    (
        "5.5f.4",
        "Anti-aliasing filter",
        "A Butterworth low-pass (order and cut-off over Fr from the file) runs on the internal "
        "grid; the filtered output reads it at each output sample.",
        "anti_aliasing",
    ),
    (
        "5.5f.5",
        "Integration and sampling",
        "Increments integrate the internal rate over each output interval and are dated at its "
        "end; the cumulated angle is quantised to the angle LSB, so that the total angle error "
        "stays within half an LSB.",
        "output",
    ),
    (
        "5.5f.6",
        "Datation error",
        "Each time tag is the true date times one plus the clock error, plus a uniform jitter, "
        "quantised to the tag resolution.",
        "timing",
    ),
    (
        "5.5f.14",
        "Functional failures",
        "Profiles can inject frozen outputs, degraded noise, bias jumps and invalid data, each "
        "detected (health bit, validity off) or not.",
        "profile failures",
    ),
    (
        "4.2",
        "Operating modes",
        "Off, start-up (no valid output), warm-up, measurement, test and programmable modes; a "
        "reset runs the start-up again and power can be cut in any mode.",
        "start_up",
    ),
)

OUTPUTS: tuple[tuple[str, str], ...] = (
    ("Time tag", "date of each output sample as the unit tags it, s (A.2.1<4>b.1)"),
    ("Reference time", "the true date of the sample, for comparison with the tag"),
    ("Rate", "measured angular rate of each axis (A.2.1<4>b.1)"),
    ("Increment", "angle over each output interval, and the cumulated angle since start-up"),
    ("Validity", "0 or 1 per sample"),
    ("Health status", "bit field: saturation, temperature out of range, failures (A.2.1<4>b.2)"),
    ("Mode", "operating mode code of Figure 4-1"),
    ("Temperature", "the unit's own temperature reading"),
    ("Applied rate", "table rate averaged over the interval, for the test records"),
)

ASSUMPTIONS: tuple[str, ...] = (
    "The sensing axes are independent apart from their misalignment: no cross-coupling "
    "between axes is modelled.",
    "The bias depends on the magnetic flux density and the specific force linearly through a "
    "vector per axis in the reference frame, and on the square of each specific force "
    "component; none of these is compensated. The specific force is the reaction to gravity, "
    "g0 up; the centripetal force of the table is left out (a unit near the table axis at a "
    "few deg/s feels micro-g).",
    "A micro-vibration is a set of sinusoidal lines of linear acceleration along one "
    "direction; only the bias it rectifies (proportional to its mean square) is modelled.",
    "Unit-to-unit variation is a normal (or uniform) draw of each parameter around its "
    "nominal value with the stated 1-sigma spread (case 'ensemble'); case 'worst-case' sets "
    "every parameter to its worst-case value instead, and case 'nominal' to its nominal one.",
    "Environment steps shift bias, scale factor and misalignment by draws of their "
    "repeatability, keyed by the environment's name.",
    "The temperature is the environment history plus a self-heating that settles with the "
    "warm-up time constant.",
)

LIMITATIONS: tuple[str, ...] = (
    "A record is generated in chunks of output samples, each stage carrying its state to the "
    "next chunk; the 1/f flicker filter cascade is designed for the record's length, so a "
    "record cannot be extended afterwards with the same flicker.",
    "Rate flicker and temperature noise are drawn on the output grid and held across the "
    "internal samples; the other noises are drawn on the internal grid.",
    "The delay is rounded to the internal grid, and the time-tag clock runs on through "
    "off periods.",
    "The response of the output at the micro-vibration frequencies (tens to hundreds of Hz, "
    "above the output band) is not generated: sampling it on the internal grid would alias "
    "it. A field step or a change of position acts at once, with no transient.",
    "The alignment ageing is a constant drift rate of each misalignment projection with the "
    "record's date; it stands for settling over the life, not for launch shifts (those are "
    "the environment repeatability draws).",
)

CONSTRAINTS: tuple[str, ...] = (
    "The internal grid is the output rate times the oversampling factor: motion above half "
    "the internal rate is not represented, and aliasing is only as faithful as that grid.",
    "The anti-aliasing filter frequency Fr is kept below Fs/2 (5.4.10.2); with no value the "
    "model uses Fs/4.",
    "Quantisation acts on the cumulated angle, not on each increment, so that quantisation "
    "errors do not accumulate; increments of a restarted counter begin again from zero.",
    "The same model, profile, unit number and seed give the same samples: each noise term "
    "has its own named random stream.",
    "The expected outputs below come from one nominal unit; a campaign of several units "
    "draws each from the spreads.",
)

DOCUMENTS: tuple[tuple[str, str], ...] = (
    ("ECSS-E-ST-60-21C", "Gyro terminology and performance specification (15 February 2017)"),
    ("ECSS-S-ST-00-01", "ECSS glossary of terms"),
    ("ECSS-E-ST-10-02", "Verification (methods, VCD)"),
    ("IEEE Std 952", "Test procedure and specification format, single-axis fibre optic gyros"),
    ("IEEE Std 647", "Test procedure and specification format, single-axis laser gyros"),
    ("NIST SP 1065", "Handbook of frequency stability analysis (Allan deviation, EDF)"),
)

TOOLS = ("numpy", "scipy", "pydantic", "matplotlib", "typst", "jinja2", "pint")

#: The expected-output table shows the ADEV at these averaging times (s).
TABLE_TAUS = (0.1, 1.0, 10.0, 100.0)


@dataclass(frozen=True)
class ParameterRow:
    """One parameter of the model file: its value for the nominal and the worst-case unit."""

    name: str
    nominal: str
    worst_case: str
    spread: str
    description: str


@dataclass(frozen=True)
class ParameterGroup:
    name: str
    rows: tuple[ParameterRow, ...]


@dataclass(frozen=True)
class ChainStep:
    number: int
    clause: str
    stage: str
    description: str
    parameters: str


@dataclass(frozen=True)
class TermRow:
    key: str
    term: str
    definition: str


@dataclass(frozen=True)
class FileRow:
    name: str
    role: str
    sha256: str


@dataclass(frozen=True)
class ExpectedTable:
    """ADEV of the simulated record against the closed form, at a few averaging times."""

    columns: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class FmmDocView:
    header: Header
    model_name: str
    purpose: tuple[str, ...]
    assumptions: tuple[str, ...]
    limitations: tuple[str, ...]
    documents: tuple[Entry, ...]
    terms: tuple[TermRow, ...]
    abbreviations: tuple[TermRow, ...]
    variables: tuple[TermRow, ...]
    chain: tuple[ChainStep, ...]
    outputs: tuple[Entry, ...]
    parameters: tuple[ParameterGroup, ...]
    constraints: tuple[str, ...]
    profile: tuple[Entry, ...]
    expected: ExpectedTable
    figures: tuple[Figure, ...]
    tools: tuple[Entry, ...]
    files: tuple[FileRow, ...]


# --- parameters ------------------------------------------------------------------------------


def _value_text(value: Any) -> tuple[str, str, str]:
    """Nominal, worst-case and spread text of one field value."""
    if isinstance(value, Parameter):
        nominal, worst, spread = value.nominal, value.worst_case, value.spread
        spread_text = f"{spread.text} ({value.distribution})" if spread is not None else "-"
        return nominal.text, worst.text if worst is not None else "= nominal", spread_text
    if isinstance(value, Quantity):
        return value.text, "= nominal", "-"
    if value is None:
        return "not given", "-", "-"
    if isinstance(value, bool):
        return ("yes" if value else "no"), "-", "-"
    return str(value), "-", "-"


def _rows(model: BaseModel, prefix: str, of: str = "") -> list[ParameterRow]:
    rows = []
    for name, field in type(model).model_fields.items():
        value = getattr(model, name)
        if isinstance(value, BaseModel) and not isinstance(value, Parameter):
            # a vector of parameters (the environment sensitivities): one row per component
            rows += _rows(value, f"{prefix}{name}.", field.description or "")
            continue
        nominal, worst, spread = _value_text(value)
        description = f"{of} ({name.upper()} component)" if of else field.description or ""
        rows.append(ParameterRow(f"{prefix}{name}", nominal, worst, spread, description))
    return rows


def parameter_groups(model: GyroModel) -> tuple[ParameterGroup, ...]:
    """Every parameter of the model file, grouped by the chain stage it feeds (5.5g, 5.5h)."""
    general = [
        ParameterRow("name", model.name, "-", "-", "Model name."),
        ParameterRow("technology", model.technology, "-", "-", "Gyro technology."),
        ParameterRow("reference_frame", model.reference_frame, "-", "-", "Frame of the axes."),
        ParameterRow("input_range", model.input_range.text, "= nominal", "-", "Saturation."),
    ]
    for axis in model.axes:
        direction = ", ".join(f"{c:.4g}" for c in axis.direction)
        general.append(
            ParameterRow(f"axes.{axis.name}", f"({direction})", "-", "-", "Nominal direction.")
        )
    groups = [ParameterGroup("general", tuple(general))]
    for name in type(model).model_fields:
        value = getattr(model, name)
        if isinstance(value, BaseModel) and not isinstance(value, Parameter | Quantity):
            groups.append(ParameterGroup(name, tuple(_rows(value, f"{name}."))))
    return tuple(groups)


# --- expected outputs ------------------------------------------------------------------------


EXPECTED_MODEL = "closed form of the nominal noise terms"
EXPECTED_CAPTION = (
    "Allan deviation of the raw rate of each axis of the nominal unit (solid), its 68 % "
    "confidence band (shaded) and the closed form of the nominal noise terms (dashed)."
)


def expected_plot_and_table(
    model: GyroModel, profile: Profile, seed: int
) -> tuple[AdevPlot, ExpectedTable]:
    """The expected outputs as the ADEV plot data and the table at TABLE_TAUS."""
    curves = []
    table_rows: list[tuple[str, ...]] = []
    for axis in expected_outputs(model, profile, seed):
        curves.append(
            AdevCurve(
                unit="nominal",
                file=f"{profile.name}_{axis.axis}",
                tau=axis.tau.tolist(),
                adev=axis.adev.tolist(),
                low=axis.low.tolist(),
                high=axis.high.tolist(),
                model=adev_closed_form(model, axis.tau),
            )
        )
        cells = [axis.axis]
        for tau in TABLE_TAUS:
            index = int(np.argmin(np.abs(np.log(axis.tau / tau))))
            close = abs(math.log(axis.tau[index] / tau)) < 0.05
            cells.append(f"{from_si(float(axis.adev[index]), 'deg/h'):.3g}" if close else "-")
        table_rows.append(tuple(cells))
    theory = adev_closed_form(model, np.asarray(TABLE_TAUS, dtype=np.float64))
    table_rows.append(("model", *(f"{from_si(v, 'deg/h'):.3g}" for v in theory)))
    plot = AdevPlot(template_tau=[], template_adev=[], curves=curves)
    columns = ("axis", *(f"ADEV at {tau:g} s [deg/h]" for tau in TABLE_TAUS))
    return plot, ExpectedTable(columns, tuple(table_rows))


# --- the document ----------------------------------------------------------------------------


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").upper()[:40] or "MODEL"


def _tools() -> tuple[Entry, ...]:
    entries = [
        Entry("ecssgyro", (f"{__version__}: the FMM (ecssgyro.sim) and this document",)),
        Entry("Python", (platform.python_version(),)),
    ]
    for name in TOOLS:
        try:
            version = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
        entries.append(Entry(name, (version,)))
    return tuple(entries)


def _files(model_path: Path, profile_paths: tuple[Path, ...]) -> tuple[FileRow, ...]:
    rows = [FileRow(model_path.name, "FMM model (parameters)", sha256_of(model_path))]
    rows += [FileRow(path.name, "input profile", sha256_of(path)) for path in profile_paths]
    sources = Path(ecssgyro.sim.__file__).resolve().parent
    rows += [
        FileRow(f"ecssgyro/sim/{path.name}", "model source (A.2.1<6>a.2)", sha256_of(path))
        for path in sorted(sources.glob("*.py"))
    ]
    return tuple(rows)


def _profile_entries(profile: Profile, model: GyroModel) -> tuple[Entry, ...]:
    return (
        Entry("Profile", (f"{profile.name} ({profile.role}): {profile.description or '-'}",)),
        Entry("Site", (f"{profile.site.name}, latitude {profile.site.latitude.text}",)),
        Entry("Duration", (f"{profile.duration():g} s",)),
        Entry("Output", (f"{model.output.type} at {model.output.sample_rate.text}",)),
        Entry("Unit", ("the nominal unit (every parameter at its nominal value)",)),
    )


def fmm_doc_view(
    model: GyroModel,
    model_path: Path,
    *,
    profile: Profile | None = None,
    profile_paths: tuple[Path, ...] = (),
    seed: int = 1,
    document_id: str | None = None,
    issue: str = "1",
) -> FmmDocView:
    """The FMM description of `model` (read from `model_path`), with its expected outputs."""
    profile = profile or static_profile()
    plot, table = expected_plot_and_table(model, profile, seed)
    figure = figure_from_plot(
        plot,
        "expected-adev",
        f"Expected ADEV, profile {profile.name}",
        caption=EXPECTED_CAPTION,
        model_label=EXPECTED_MODEL,
    )
    words = glossary()
    header = Header(
        document_id=document_id or f"FMM-{_slug(model.name)}",
        issue=issue,
        title=model.name,
        customer="",
        date="",
        report_title="FMM description (ECSS-E-ST-60-21C Annex A)",
        generator=f"ecssgyro {__version__}",
    )
    purpose = (
        f"This document describes the functional and performance mathematical model of the "
        f"{model.name} ({model.technology}, {len(model.axes)} axes in the "
        f"{model.reference_frame}), as clause 5.5 asks and the DRD of Annex A lays out.",
        "The model turns a true inertial rate into the outputs the unit delivers, sample by "
        "sample, so that AOCS simulations and verification tools run on data whose truth is "
        "known.",
        *((model.description.strip(),) if model.description.strip() else ()),
    )
    return FmmDocView(
        header=header,
        model_name=model.name,
        purpose=purpose,
        assumptions=ASSUMPTIONS,
        limitations=LIMITATIONS,
        documents=tuple(Entry(ident, (title,)) for ident, title in DOCUMENTS),
        terms=tuple(
            TermRow(t.id, t.term + (f" ({t.abbreviation})" if t.abbreviation else ""), t.definition)
            for t in words.terms
        ),
        abbreviations=tuple(
            TermRow(a.abbreviation, a.abbreviation, a.meaning) for a in words.abbreviations
        ),
        variables=tuple(TermRow(name, unit, meaning) for name, unit, meaning in VARIABLES),
        chain=tuple(
            ChainStep(i, clause, stage, text, params)
            for i, (clause, stage, text, params) in enumerate(CHAIN, start=1)
        ),
        outputs=tuple(Entry(name, (text,)) for name, text in OUTPUTS),
        parameters=parameter_groups(model),
        constraints=CONSTRAINTS,
        profile=_profile_entries(profile, model),
        expected=table,
        figures=(figure,) if figure is not None else (),
        tools=_tools(),
        files=_files(model_path, profile_paths),
    )
