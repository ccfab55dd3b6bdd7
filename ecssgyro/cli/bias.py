"""`ecssgyro bias RECORD --latitude 43.6deg --axis up`: the bias of a static record
(5.4.2.3.1), Earth rate removed, with the advised observation time at the Allan deviation
minimum and, with --window, one estimate per window and their spread."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.cli import _record_options as opts
from ecssgyro.core.errors import AnalysisError

if TYPE_CHECKING:
    from ecssgyro.analysis.common import NoiseCheck


def _noise(check: NoiseCheck | None, unit: str) -> dict[str, Any] | None:
    if check is None:
        return None
    return {
        "noise": opts.in_unit(check.noise, unit),
        "criterion": opts.in_unit(check.criterion, unit),
        "below_third": check.below_third,
        "below_tenth": check.below_tenth,
    }


def register(app: typer.Typer) -> None:
    @app.command("bias")
    def bias(
        record_path: Annotated[Path, typer.Argument(metavar="RECORD", help="Static test record.")],
        latitude: opts.Latitude,
        axis: Annotated[
            str, typer.Option("--axis", help="Input axis: up, north, ..., 'E,N,U' or az=..,el=..")
        ] = "up",
        window: Annotated[
            str | None, typer.Option("--window", help="Observation time T per estimate, e.g. 100s.")
        ] = None,
        criterion: Annotated[
            str | None,
            typer.Option("--criterion", help="Bias test criterion, e.g. 0.01deg/h (5.4.2.3.2b)."),
        ] = None,
        compensated: Annotated[
            bool, typer.Option("--compensated", help="The output is the compensated one.")
        ] = False,
        unit: Annotated[
            str, typer.Option("--out-unit", help="Unit of the printed rates.")
        ] = "deg/h",
        column: opts.Column = None,
        input_unit: Annotated[
            str | None,
            typer.Option("--unit", help="Unit of the gyro output when the file has none (.npy)."),
        ] = None,
        sample_rate: Annotated[
            str | None, typer.Option("--sample-rate", help="Sample rate of a bare .npy.")
        ] = None,
        output_format: opts.Format = "text",
    ) -> int:
        """Bias of a static record over T, Earth rate removed (5.4.2.3.1)."""
        import numpy as np

        from ecssgyro.analysis.bias import advised_observation_time, bias_per_window, estimate_bias
        from ecssgyro.analysis.earth import earth_rate_on_axis
        from ecssgyro.analysis.runs import rate_and_time, valid_mask
        from ecssgyro.core.units import si_value

        opts.check_format(output_format)
        opts.out_unit(unit, "angular rate")
        phi = opts.latitude(latitude)
        direction = opts.axis(axis)
        limit = si_value(criterion, "angular rate") if criterion else None
        record = opts.load(record_path, column, input_unit, sample_rate)
        rate, time = rate_and_time(record)
        keep = valid_mask(record, len(rate))
        applied = 0.0 if record.applied_rate is None else record.applied_rate[-len(rate) :][keep]
        rate, time = rate[keep], time[keep]
        earth = earth_rate_on_axis(direction, phi)
        whole = estimate_bias(
            time,
            rate,
            applied_rate=applied,
            earth_rate=earth.estimate,
            compensated=compensated,
            criterion=limit,
        )
        try:
            advised = advised_observation_time(time, rate)
        except AnalysisError:
            advised = None
        windows = (
            bias_per_window(
                time,
                rate,
                si_value(window, "time"),
                applied_rate=applied,
                earth_rate=earth.estimate,
                compensated=compensated,
                criterion=limit,
            )
            if window
            else None
        )
        u = unit
        data: dict[str, Any] = {
            "clause": "5.4.2.3.1",
            "record": str(record_path),
            "unit": u,
            "compensated": compensated,
            "latitude_deg": float(np.degrees(phi)),
            "axis_enu": [float(v) for v in direction],
            "earth_rate": opts.in_unit(earth.estimate, u),
            "samples": whole.samples,
            "observation_time_s": whole.observation_time,
            "bias": opts.in_unit(whole.estimate, u),
            "uncertainty": opts.in_unit(whole.uncertainty, u),
            "noise_check": _noise(whole.noise, u),
            "advised_observation_time_s": None if advised is None else advised.observation_time,
            "adev_minimum_reached": None if advised is None else advised.reached_minimum,
            "adev_minimum": None if advised is None else opts.in_unit(advised.minimum_adev, u),
        }
        lines = [
            f"bias (5.4.2.3.1{', compensated' if compensated else ''}): {record_path}",
            f"Earth rate on the axis: {data['earth_rate']:.6g} {u} at latitude "
            f"{data['latitude_deg']:.6g} deg",
            f"bias over {whole.observation_time:g} s ({whole.samples} samples): "
            f"{data['bias']:.6g} ± {data['uncertainty']:.3g} {u} (1 sigma)",
        ]
        if advised is not None:
            bound = "" if advised.reached_minimum else " (ADEV still falling: at least this)"
            lines.append(
                f"advised T at the ADEV minimum: {advised.observation_time:g} s{bound}, "
                f"ADEV {data['adev_minimum']:.3g} {u}"
            )
        if windows is not None:
            spread = windows.spread
            data["window_s"] = windows.window
            data["windows"] = [
                {
                    "start_s": e.start_time,
                    "bias": opts.in_unit(e.estimate, u),
                    "uncertainty": opts.in_unit(e.uncertainty, u),
                }
                for e in windows.estimates
            ]
            data["window_spread"] = {
                "max_abs": opts.in_unit(spread.max_abs, u),
                "sigma": opts.in_unit(spread.sigma, u),
                "peak_to_peak": opts.in_unit(spread.peak_to_peak, u),
            }
            shown = data["window_spread"]
            lines.append(
                f"{len(windows.estimates)} windows of {windows.window:g} s: max |bias| "
                f"{shown['max_abs']:.6g}, 1 sigma {shown['sigma']:.3g},"
                f" peak to peak {shown['peak_to_peak']:.3g} {u}"
            )
        findings = False
        checks = [whole.noise] + ([e.noise for e in windows.estimates] if windows else [])
        if limit is not None:
            worst = max((c for c in checks if c is not None), key=lambda c: c.noise)
            findings = not worst.below_third
            verdict = (
                "below a tenth"
                if worst.below_tenth
                else "below a third"
                if worst.below_third
                else "NOT below a third"
            )
            lines.append(
                f"noise contribution {opts.in_unit(worst.noise, u):.3g} {u} is {verdict} of the "
                f"criterion {opts.in_unit(worst.criterion, u):.3g} {u} (5.4.2.3.2b note 1)"
            )
        opts.emit(data, "\n".join(lines), output_format)
        return 1 if findings else 0
