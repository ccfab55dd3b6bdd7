"""`ecssgyro misalignment x:RECORD y:RECORD --latitude 43.6deg`: sensing axis misalignment
from motion-table runs with the sensing axis perpendicular to the table axis, the table axis
along +X_SRF for the `x:` records and along +Y_SRF for the `y:` records (5.4.5.3 note 1); a
positive table rate turns the unit positively about that axis.

Each record holds runs at opposite table rates (a staircase in applied_rate), cut to whole
revolutions; the result is the two angular projections and the half-cone value
(3.2.27 note 3).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.cli import _record_options as opts
from ecssgyro.core.errors import UsageError

if TYPE_CHECKING:
    from ecssgyro.analysis.misalignment import AxisProjection
    from ecssgyro.analysis.scale_factor import RateRun


def _split(records: list[str]) -> tuple[list[Path], list[Path]]:
    x_paths, y_paths = [], []
    for item in records:
        prefix, _, path = item.partition(":")
        if prefix.lower() == "x" and path:
            x_paths.append(Path(path))
        elif prefix.lower() == "y" and path:
            y_paths.append(Path(path))
        else:
            raise UsageError(
                f"'{item}' does not say its orientation",
                hint="write x:FILE for the table axis along X_SRF, y:FILE for along Y_SRF",
            )
    return x_paths, y_paths


def _projection(p: AxisProjection, unit: str) -> dict[str, Any]:
    from ecssgyro.core.units import from_si

    return {"value": from_si(p.estimate, unit), "uncertainty": from_si(p.uncertainty, unit)}


def register(app: typer.Typer) -> None:
    @app.command("misalignment")
    def misalignment_command(
        records: Annotated[
            list[str],
            typer.Argument(metavar="x:RECORD|y:RECORD...", help="Runs for each orientation."),
        ],
        latitude: opts.Latitude,
        table_axis: Annotated[
            str, typer.Option("--table-axis", help="Table axis in ENU: up, north, ...")
        ] = "up",
        scale_factor: Annotated[
            float, typer.Option("--scale-factor", help="Known scale factor (1 for rad/s).")
        ] = 1.0,
        bias: Annotated[
            str | None, typer.Option("--bias", help="Known bias, needed with one rate only.")
        ] = None,
        settle: opts.Settle = "0s",
        time_is_reference: opts.TimeIsReference = False,
        unit: Annotated[
            str, typer.Option("--out-unit", help="Unit of the printed angles.")
        ] = "arcsec",
        column: opts.Column = None,
        output_format: opts.Format = "text",
    ) -> int:
        """Misalignment projections and half-cone value (5.4.5.3, 3.2.27 note 3)."""
        from ecssgyro.analysis.earth import earth_rate_on_axis
        from ecssgyro.analysis.misalignment import misalignment
        from ecssgyro.core.units import from_si, si_value

        opts.check_format(output_format)
        opts.out_unit(unit, "angle")
        opts.finite_nonzero(scale_factor, "--scale-factor")
        phi = opts.latitude(latitude)
        # Over whole revolutions only the Earth rate along the table axis stays (note 1).
        along_table = earth_rate_on_axis(opts.axis(table_axis), phi).estimate
        x_paths, y_paths = _split(records)
        settle_s = si_value(settle, "time")

        def runs_of(paths: list[Path]) -> list[RateRun]:
            from ecssgyro.analysis.runs import rate_runs

            runs: list[RateRun] = []
            for path in paths:
                record = opts.load(path, column, None, None)
                runs.extend(
                    rate_runs(
                        record, along_table, time_is_reference=time_is_reference, settle=settle_s
                    )
                )
            return opts.turning(runs)

        known_bias = si_value(bias, "angular rate") if bias else None
        result = misalignment(
            runs_of(x_paths), runs_of(y_paths), scale_factor=scale_factor, bias=known_bias
        )
        data: dict[str, Any] = {
            "clause": "5.4.5.3",
            "unit": unit,
            "x_records": [str(p) for p in x_paths],
            "y_records": [str(p) for p in y_paths],
            "projection_x": _projection(result.projection_x, unit),
            "projection_y": _projection(result.projection_y, unit),
            "half_cone": from_si(result.half_cone, unit),
            "half_cone_uncertainty": from_si(result.half_cone_uncertainty, unit),
        }
        px, py = data["projection_x"], data["projection_y"]
        lines = [
            f"misalignment (5.4.5.3): {len(x_paths)} x record(s), {len(y_paths)} y record(s)",
            f"projection on X_SRF: {px['value']:.4g} ± {px['uncertainty']:.2g} {unit}",
            f"projection on Y_SRF: {py['value']:.4g} ± {py['uncertainty']:.2g} {unit}",
            f"half-cone: {data['half_cone']:.4g} ± {data['half_cone_uncertainty']:.2g} {unit}"
            f" ({math.degrees(result.half_cone) * 1e3:.4g} mdeg)",
        ]
        opts.emit(data, "\n".join(lines), output_format)
        return 0
