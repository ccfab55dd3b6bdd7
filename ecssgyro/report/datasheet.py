"""The Annex B data sheet (Figure B-1) as a view built from a spec.

Product facts come from the spec's `product` section, with the spec's own sections as
fallback (configuration, interface, output frequency, operating temperature, lifetime). The
performance table takes each of its lines (ARW, AWN, RRW, rate flicker; bias, scale factor
and misalignment stability, sensitivity and repeatability) from the requirements of the
matching metrics, printed in the units the spec was written in. Measured values, when given,
are a mapping requirement id -> `MeasuredValue` and appear beside the specified ones, each
saying what it is (measured or simulated, BOL or EOL); every specified line says whether the
requirement holds at EOL or BOL, so the table is titled "EOL performance" only when it is.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ecssgyro.core.errors import UsageError
from ecssgyro.core.quantities import is_given
from ecssgyro.report.evidence import value_heading
from ecssgyro.report.texts import NOT_GIVEN, NOT_SPECIFIED, conditions_text, specified_text, text_of
from ecssgyro.report.views import Entry, Header, Image, MeasuredValue
from ecssgyro.spec.loader import LoadedSpec
from ecssgyro.spec.model import Conditions, Requirement, Spec
from ecssgyro.spec.product import Product
from ecssgyro.verify.evidence import requirement_life

#: Figure B-1 EOL performance lines: (group, item, metric names in the order they print).
PERFORMANCE_LINES: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("Noise", "ARW", ("noise.arw",)),
    ("Noise", "AWN", ("noise.awn",)),
    ("Noise", "RRW", ("noise.rrw",)),
    ("Noise", "Rate flicker", ("noise.bias-instability",)),
    ("Bias", "stability", ("bias.stability",)),
    (
        "Bias",
        "sensitivity",
        (
            "bias.thermal-sensitivity",
            "bias.thermal-gradient-sensitivity",
            "bias.magnetic-sensitivity",
            "bias.specific-force-sensitivity",
            "bias.microvibration-sensitivity",
        ),
    ),
    (
        "Bias",
        "repeatability",
        (
            "bias.repeatability.switch-on",
            "bias.repeatability.mechanical",
            "bias.repeatability.thermal-vacuum",
            "bias.repeatability.irradiation",
        ),
    ),
    (
        "Scale factor",
        "linearity",
        ("scale-factor.non-linearity", "scale-factor.low-rate-non-linearity"),
    ),
    ("Scale factor", "stability", ("scale-factor.stability",)),
    ("Scale factor", "sensitivity", ("scale-factor.thermal-sensitivity",)),
    (
        "Scale factor",
        "repeatability",
        (
            "scale-factor.repeatability.switch-on",
            "scale-factor.repeatability.mechanical",
            "scale-factor.repeatability.thermal-vacuum",
            "scale-factor.repeatability.irradiation",
        ),
    ),
    (
        "Misalignment",
        "stability",
        ("misalignment.stability.absolute", "misalignment.stability.relative"),
    ),
    (
        "Misalignment",
        "sensitivity",
        (
            "misalignment.thermal-sensitivity.absolute",
            "misalignment.thermal-sensitivity.relative",
        ),
    ),
    (
        "Misalignment",
        "repeatability",
        (
            "misalignment.repeatability.absolute.mechanical",
            "misalignment.repeatability.absolute.thermal-vacuum",
            "misalignment.repeatability.relative.mechanical",
            "misalignment.repeatability.relative.thermal-vacuum",
        ),
    ),
)


#: What the value column and its badges mean (the sheet's legend when results are given).
MEASURED_NOTE = (
    "Values beside the specified ones are the worst unit's value ± its standard uncertainty, "
    "from the results of ecssgyro verify, each marked as what it is: measured on hardware or "
    "simulated by the FMM, and BOL, EOL (units at EOL) or EOL = BOL + declared allowances "
    "(5.1.2c). The badge is the requirement's verdict: C compliant, PC partially compliant, "
    "NC non-compliant, NV not verified (no evidence yet), NA not applicable, TBS to be "
    "specified."
)


@dataclass(frozen=True)
class PerformanceRow:
    """One line of the EOL performance table."""

    item: str
    detail: str
    requirement_id: str
    specified: str
    life: str
    measured: MeasuredValue | None
    conditions: str
    clause: str


@dataclass(frozen=True)
class PerformanceGroup:
    """Noise, bias, scale factor or misalignment lines of the table."""

    name: str
    rows: tuple[PerformanceRow, ...]


@dataclass(frozen=True)
class DatasheetView:
    """Everything Figure B-1 shows, as text."""

    header: Header
    name: str
    supplier: str
    identity: tuple[Entry, ...]
    photograph: Image | None
    logo: Image | None
    eol_life: str
    eol_temperature: str
    performance_title: str
    measured_heading: str
    banners: tuple[str, ...]
    groups: tuple[PerformanceGroup, ...]
    features: tuple[Entry, ...]
    has_measured: bool
    notes: tuple[str, ...]


def default_conditions(spec: Spec) -> tuple[str, Conditions] | None:
    """The condition set requirements hold under by default (or the only one there is)."""
    if not spec.conditions:
        return None
    name = spec.defaults.conditions
    if name is not None and name in spec.conditions:
        return name, spec.conditions[name]
    if len(spec.conditions) == 1:
        return next(iter(spec.conditions.items()))
    return None


def _requirements(spec: Spec, metric: str) -> list[Requirement]:
    return [r for r in spec.requirements if r.metric == metric and r.phase in (None, "measurement")]


def _performance_rows(
    spec: Spec, item: str, metrics: tuple[str, ...], measured: Mapping[str, MeasuredValue]
) -> list[PerformanceRow]:
    rows = []
    for metric in metrics:
        for requirement in _requirements(spec, metric):
            rows.append(
                PerformanceRow(
                    item=item,
                    detail=requirement.title or requirement.metric_info.title,
                    requirement_id=requirement.id,
                    specified=specified_text(spec, requirement),
                    life=_life_of(spec, requirement),
                    measured=measured.get(requirement.id),
                    conditions=conditions_text(requirement),
                    clause=requirement.traced_clause,
                )
            )
    if not rows:
        rows.append(
            PerformanceRow(
                item=item,
                detail="",
                requirement_id="",
                specified=NOT_SPECIFIED,
                life="",
                measured=None,
                conditions="",
                clause="",
            )
        )
    return rows


def _life_of(spec: Spec, requirement: Requirement) -> str:
    """'EOL' or 'BOL' as the requirement's conditions say; 'life not stated' otherwise."""
    life, _ = requirement_life(spec, requirement)
    return life or "life not stated"


def _performance_title(groups: tuple[PerformanceGroup, ...]) -> str:
    """Figure B-1's 'EOL performance' only when every specified line holds at EOL."""
    lives = {row.life for group in groups for row in group.rows if row.requirement_id}
    return "EOL performance" if lives <= {"EOL"} else "Performance (EOL and BOL lines marked)"


def _groups(spec: Spec, measured: Mapping[str, MeasuredValue]) -> tuple[PerformanceGroup, ...]:
    groups: dict[str, list[PerformanceRow]] = {}
    for group, item, metrics in PERFORMANCE_LINES:
        groups.setdefault(group, []).extend(_performance_rows(spec, item, metrics, measured))
    return tuple(PerformanceGroup(name, tuple(rows)) for name, rows in groups.items())


def _first(*values: object) -> str:
    for value in values:
        if is_given(value):
            return text_of(value)
    return NOT_GIVEN


def _identity(spec: Spec, product: Product) -> tuple[Entry, ...]:
    configuration = spec.configuration
    spec_configuration = None
    if configuration is not None and is_given(configuration.type):
        axes = f", {configuration.axes} axes" if configuration.axes else ""
        spec_configuration = f"{configuration.type}{axes}"
    conditions = default_conditions(spec)
    temperature = conditions[1].temperature_range if conditions else None
    dimensions = NOT_GIVEN
    if product.dimensions is not None:
        d = product.dimensions
        dimensions = f"{text_of(d.width)} x {text_of(d.depth)} x {text_of(d.height)} (w x d x h)"
    voltage = _first(product.voltage)
    if is_given(product.voltage_range):
        voltage = f"{voltage} (range {text_of(product.voltage_range)})"
    document = spec.document
    return (
        Entry("Name", (product.name,)),
        Entry("Configuration", (_first(product.configuration, spec_configuration),)),
        Entry(
            "Specification",
            (_first(product.specification, f"{document.id} issue {document.issue}"),),
        ),
        Entry(
            "Interface",
            (_first(product.interface, spec.interface.data_bus if spec.interface else None),),
        ),
        Entry("Power", (_first(product.power),)),
        Entry("Voltage", (voltage,)),
        Entry(
            "Output frequency",
            (
                _first(
                    product.output_frequency,
                    spec.timing.measurement_frequency if spec.timing else None,
                ),
            ),
        ),
        Entry("Operating temperature", (_first(product.operating_temperature, temperature),)),
        Entry("Mass", (_first(product.mass),)),
        Entry("Dimensions", (dimensions,)),
    )


def _requirement_lines(
    spec: Spec, metrics: tuple[str, ...], measured: Mapping[str, MeasuredValue]
) -> list[str]:
    lines = []
    for metric in metrics:
        for requirement in _requirements(spec, metric):
            label = requirement.title or requirement.metric_info.title
            line = f"{label}: {specified_text(spec, requirement)} [{requirement.id}]"
            if requirement.id in measured:
                line += f"; measured: {measured[requirement.id].line}"
            lines.append(line)
    return lines


def _features(
    spec: Spec, product: Product, measured: Mapping[str, MeasuredValue]
) -> tuple[Entry, ...]:
    def entry(label: str, *lines: object, metrics: tuple[str, ...] = ()) -> Entry:
        texts = [text_of(line) for line in lines if is_given(line)]
        texts.extend(_requirement_lines(spec, metrics, measured))
        return Entry(label, tuple(texts) or (NOT_GIVEN,))

    life_lines: list[str] = []
    if is_given(product.lifetime):
        life_lines.append(f"{text_of(product.lifetime)} design life")
    if spec.lifetime is not None and not isinstance(spec.lifetime.in_orbit, str):
        in_orbit = spec.lifetime.in_orbit
        life_lines.append(
            f"{text_of(in_orbit.duration)} required in orbit, "
            f"{text_of(in_orbit.operating_time)} operating"
        )
    conditions = default_conditions(spec)
    ranges: list[str] = []
    input_range: list[str] = []
    if conditions is not None:
        if conditions[1].measurement_ranges:
            ranges.append(f"measurement ranges ±{text_of(conditions[1].measurement_ranges)}")
        if is_given(conditions[1].input_range):
            input_range.append(f"±{text_of(conditions[1].input_range)}")
    synchronisation = product.synchronisation
    if synchronisation is None and spec.timing is not None:
        options = spec.timing.synchronisation_options
        if isinstance(options, list) and options:
            synchronisation = "synchronisation by " + " or ".join(options)
    stimulation = product.stimulation
    tailored = spec.tailoring_of("4.12.1c")
    if stimulation is None and tailored is not None and tailored.status == "not-applicable":
        stimulation = f"not applicable: {tailored.rationale}"
    features = [
        entry("Lifetime", *life_lines),
        entry("Bandwidth", metrics=("output.bandwidth",)),
        entry("Environments tested", *product.environments_tested),
        entry("Flight experience", product.flight_experience),
        entry(
            "Measurement range and quantisation",
            *ranges,
            metrics=("output.quantisation", "noise.quantisation"),
        ),
        entry(
            "Failure detection",
            product.failure_detection,
            metrics=("failure-detection.coverage", "failure-detection.false-alarm"),
        ),
        entry("Start-up and warm-up time", metrics=("start-up.duration", "warm-up.duration")),
        entry("Synchronisation", synchronisation, metrics=("synchronisation.delay",)),
        entry("Angular rate input range", *input_range),
        entry(
            "Stimulation for ground testing",
            stimulation,
            metrics=("stimulation.resolution", "stimulation.scale-factor-error"),
        ),
        entry("Axes dependency", product.axes_dependency),
    ]
    features.extend(Entry("Other", (text,)) for text in product.other_features)
    return tuple(features)


def _image(loaded: LoadedSpec, field: str, name: str) -> Image | None:
    product = loaded.spec.product
    path = getattr(product, field, None) if product is not None else None
    if not path:
        return None
    where = loaded.source.where(("product", field))
    return Image.read(loaded.path.parent, path, name, where)


def _check_measured(spec: Spec, measured: Mapping[str, MeasuredValue]) -> None:
    known = {requirement.id for requirement in spec.requirements}
    unknown = sorted(set(measured) - known)
    if unknown:
        raise UsageError(
            f"measured values for requirements the spec does not have: {', '.join(unknown[:5])}",
            hint="key measured values by the requirement ids of the spec",
        )


def datasheet_view(
    loaded: LoadedSpec,
    measured: Mapping[str, MeasuredValue] | None = None,
    *,
    banners: tuple[str, ...] = (),
) -> DatasheetView:
    """The data sheet of the spec's product; `measured` maps requirement ids to their values,
    `banners` are the results' warnings about the evidence behind them."""
    spec = loaded.spec
    measured = dict(measured or {})
    _check_measured(spec, measured)
    product = spec.product or Product(name=spec.document.title or spec.document.id)
    notes: list[str] = []
    if spec.product is None:
        notes.append("The spec has no product section: product facts are not given.")
    eol = spec.ensemble.eol if spec.ensemble is not None else None
    if eol is not None and not isinstance(eol, str):
        eol_life = f"EOL at the end of a {text_of(eol.lifetime)} life"
        if eol.effects:
            eol_life += f", including {', '.join(eol.effects)}"
    else:
        eol_life = "EOL life not specified"
    conditions = default_conditions(spec)
    if conditions is not None and is_given(conditions[1].temperature_range):
        eol_temperature = (
            f"quoted over {text_of(conditions[1].temperature_range)} "
            f"(conditions '{conditions[0]}', {conditions[1].life})"
        )
    else:
        eol_temperature = "temperature not specified"
    notes.append(
        "Specified values are the limits of the spec's requirements as written; "
        "'not specified' marks a line of Figure B-1 the spec has no requirement for."
    )
    if measured:
        notes.append(MEASURED_NOTE)
    groups = _groups(spec, measured)
    return DatasheetView(
        header=Header.of(spec.document, "Gyro data sheet (ECSS-E-ST-60-21C Annex B)"),
        name=product.name,
        supplier=_first(product.supplier, spec.document.supplier),
        identity=_identity(spec, product),
        photograph=_image(loaded, "photograph", "photograph"),
        logo=_image(loaded, "logo", "logo"),
        eol_life=eol_life,
        eol_temperature=eol_temperature,
        performance_title=_performance_title(groups),
        measured_heading=value_heading([v.simulated for v in measured.values() if v.text]),
        banners=banners,
        groups=groups,
        features=_features(spec, product, measured),
        has_measured=bool(measured),
        notes=tuple(notes),
    )
