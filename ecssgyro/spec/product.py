"""The product a spec is about, as the supplier's data sheet describes it (Annex B, Figure B-1).

The requirements say what the customer asks for; this section says what the unit is: its name,
supplier, electrical and mechanical figures, photograph, heritage and the special features the
data sheet of Figure B-1 lists. Every field is optional but the name, so that a spec written
before a supplier is chosen can still carry a product placeholder.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ecssgyro.core.quantities import (
    Dimension,
    Frequency,
    Quantity,
    Range,
    TemperatureRange,
    Time,
    ToBeSpecified,
)

Power = Annotated[Quantity | ToBeSpecified, Dimension("power")]
Voltage = Annotated[Quantity | ToBeSpecified, Dimension("voltage")]
VoltageRange = Annotated[Range | ToBeSpecified, Dimension("voltage")]
Mass = Annotated[Quantity | ToBeSpecified, Dimension("mass")]
Length = Annotated[Quantity | ToBeSpecified, Dimension("length")]


class _ProductModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _optional(description: str) -> Any:
    return Field(None, description=description)


class Dimensions(_ProductModel):
    """Outer envelope of the unit (width x depth x height)."""

    width: Length = Field(description="Width, e.g. '150 mm'.")
    depth: Length = Field(description="Depth, e.g. '120 mm'.")
    height: Length = Field(description="Height, e.g. '90 mm'.")


class Product(_ProductModel):
    """The gyro unit as its data sheet presents it (Annex B, Figure B-1)."""

    name: str = Field(description="Product name, e.g. 'Astrix 120'.")
    supplier: str | None = _optional("Supplier company.")
    logo: str | None = _optional(
        "Supplier logo image (PNG, JPEG or SVG), relative to the spec file."
    )
    configuration: str | None = _optional(
        "Configuration in words, e.g. 'multiple-axis: three FOG channels in one housing'; "
        "the data sheet falls back on `configuration` of the spec."
    )
    specification: str | None = _optional(
        "Specification the unit answers; the data sheet falls back on the document id and issue."
    )
    interface: str | None = _optional(
        "Electrical and data interface, e.g. 'RS-422, 115.2 kbit/s'; "
        "falls back on `interface.data_bus`."
    )
    power: Power | None = _optional("Power consumption in operation, e.g. '10 W'.")
    voltage: Voltage | None = _optional("Nominal supply voltage, e.g. '28 V'.")
    voltage_range: VoltageRange | None = _optional(
        "Supply voltage range the unit operates over, e.g. ['22 V', '37 V']."
    )
    output_frequency: Frequency | None = _optional(
        "Output data rate, e.g. '50 Hz'; falls back on `timing.measurement_frequency`."
    )
    operating_temperature: TemperatureRange | None = _optional(
        "Operating temperature range, e.g. ['-20 degC', '60 degC']; falls back on the "
        "temperature range of the default conditions."
    )
    mass: Mass | None = _optional("Mass, e.g. '4.9 kg'.")
    dimensions: Dimensions | None = _optional("Outer dimensions width x depth x height.")
    photograph: str | None = _optional(
        "Photograph of the unit (PNG, JPEG or SVG), relative to the spec file."
    )
    lifetime: Time | None = _optional(
        "Design life of the unit, e.g. '18 year'; falls back on `lifetime.in_orbit.duration`."
    )
    flight_experience: str | None = _optional(
        "Heritage: missions flown and hours in orbit, e.g. '60 units on 20 GEO platforms'."
    )
    environments_tested: list[str] = Field(
        default_factory=list,
        description="Environments the unit was qualified for: thermal, vibration, shock, ...",
    )
    failure_detection: str | None = _optional(
        "How the unit detects and reports failures (built-in tests, health word)."
    )
    synchronisation: str | None = _optional(
        "How measurements are synchronised, e.g. 'external pulse or bus command'."
    )
    stimulation: str | None = _optional("Stimulation offered for ground testing (4.12).")
    axes_dependency: str | None = _optional(
        "Whether the axes share electronics or light source, and what one failure takes out."
    )
    other_features: list[str] = Field(
        default_factory=list, description="Further special features worth a line on the sheet."
    )

    @model_validator(mode="after")
    def _nominal_voltage_in_range(self) -> Product:
        nominal, supply = self.voltage, self.voltage_range
        if (
            isinstance(nominal, Quantity)
            and isinstance(supply, Range)
            and not supply.low.si <= nominal.si <= supply.high.si
        ):
            raise ValueError(f"nominal voltage {nominal} lies outside voltage_range {supply}")
        return self
