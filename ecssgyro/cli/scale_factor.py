"""`ecssgyro scale-factor RECORD... --latitude 43.6deg`: least-squares scale factor and bias
from motion-table runs at positive and negative rates (5.4.4.3), with the error in ppm
against SF0, the non-linearity per rate and the asymmetry.

Each record may hold one rate or a staircase of rates (the applied_rate column); every
constant-rate step is one run, cut to whole revolutions and timed by the reference_time
column, never by the gyro time tag (5.4.4.3d-e).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.cli import _record_options as opts
from ecssgyro.core.errors import AnalysisError

if TYPE_CHECKING:
    from ecssgyro.analysis.scale_factor import RateRun


def register(app: typer.Typer) -> None:
    @app.command("scale-factor")
    def scale_factor(
        records: Annotated[
            list[Path], typer.Argument(metavar="RECORD...", help="Motion-table run records.")
        ],
        latitude: opts.Latitude,
        axis: Annotated[
            str, typer.Option("--axis", help="Table axis = sensing axis, ENU: up, north, ...")
        ] = "up",
        sf0: Annotated[
            float, typer.Option("--sf0", help="Reference scale factor SF0 (1 for rad/s outputs).")
        ] = 1.0,
        criterion: Annotated[
            str | None,
            typer.Option("--criterion", help="Scale factor error criterion, e.g. 100ppm."),
        ] = None,
        settle: opts.Settle = "0s",
        partial_revolutions: Annotated[
            bool,
            typer.Option("--partial-revolutions", help="Accept runs shorter than one revolution."),
        ] = False,
        time_is_reference: opts.TimeIsReference = False,
        column: opts.Column = None,
        output_format: opts.Format = "text",
    ) -> int:
        """Scale factor, its error in ppm and the non-linearity (5.4.4.3)."""
        import numpy as np

        from ecssgyro.analysis.earth import earth_rate_on_axis
        from ecssgyro.analysis.runs import rate_runs
        from ecssgyro.analysis.scale_factor import (
            PPM,
            asymmetry,
            fit_scale_factor,
            nonlinearity_over,
        )
        from ecssgyro.core.units import si_value

        opts.check_format(output_format)
        opts.finite_nonzero(sf0, "--sf0")
        phi = opts.latitude(latitude)
        direction = opts.axis(axis)
        limit = si_value(criterion, "ratio") if criterion else None
        earth = earth_rate_on_axis(direction, phi).estimate
        settle_s = si_value(settle, "time")
        runs: list[RateRun] = []
        for path in records:
            record = opts.load(path, column, None, None)
            runs.extend(
                rate_runs(record, earth, time_is_reference=time_is_reference, settle=settle_s)
            )
        static_steps = 0
        if not partial_revolutions:
            kept = opts.turning(runs)
            static_steps, runs = len(runs) - len(kept), kept
        fit = fit_scale_factor(
            runs,
            reference_scale_factor=sf0,
            whole_revolutions=not partial_revolutions,
            criterion=limit,
        )
        rates = np.abs(fit.applied_rates)
        spread = nonlinearity_over(fit, float(np.min(rates)), float(np.max(rates))).spread
        try:
            asym = asymmetry(fit)
        except AnalysisError:
            asym = None
        deg_s = "deg/s"
        data: dict[str, Any] = {
            "clause": "5.4.4.3",
            "records": [str(p) for p in records],
            "static_steps_skipped": static_steps,
            "latitude_deg": float(np.degrees(phi)),
            "earth_rate_deg_h": opts.in_unit(earth, "deg/h"),
            "scale_factor": fit.scale_factor,
            "scale_factor_uncertainty": fit.scale_factor_uncertainty,
            "sf0": sf0,
            "positive": fit.positive,
            "error_ppm": fit.error_ppm,
            "error_uncertainty_ppm": fit.error_uncertainty / PPM,
            "output_gain_error_ppm": fit.output_gain_error / PPM,
            "bias_deg_h": opts.in_unit(fit.bias, "deg/h"),
            "bias_uncertainty_deg_h": opts.in_unit(fit.bias_uncertainty, "deg/h"),
            "runs": [
                {
                    "applied_rate_deg_s": opts.in_unit(r.applied_rate, deg_s),
                    "measured_rate_deg_s": opts.in_unit(r.measured_rate, deg_s),
                    "revolutions": r.revolutions,
                    "duration_s": r.duration,
                    "nonlinearity_ppm": float(nl / PPM),
                }
                for r, nl in zip(fit.runs, fit.nonlinearity, strict=True)
            ],
            "nonlinearity_ppm": {
                "max": spread.max_abs / PPM,
                "sigma": spread.sigma / PPM,
                "peak_to_peak": spread.peak_to_peak / PPM,
            },
            "asymmetry_ppm": None if asym is None else asym.estimate / PPM,
            "asymmetry_uncertainty_ppm": None if asym is None else asym.uncertainty / PPM,
        }
        lines = [
            f"scale factor (5.4.4.3): {len(fit.runs)} runs from {len(records)} record(s)"
            + (f", {static_steps} static step(s) skipped" if static_steps else ""),
            f"SF = {fit.scale_factor:.9g} ± {fit.scale_factor_uncertainty:.2g}"
            f"  (SF0 = {sf0:g}; {'positive' if fit.positive else 'NEGATIVE, see 4.6.1c'})",
            f"scale factor error: {fit.error_ppm:.3f} ± {data['error_uncertainty_ppm']:.3f} ppm",
            f"bias: {data['bias_deg_h']:.5g} ± {data['bias_uncertainty_deg_h']:.3g} deg/h",
            "",
            f"{'applied [deg/s]':>16} {'measured [deg/s]':>17} {'revs':>5} {'NL [ppm]':>10}",
        ]
        lines += [
            f"{run['applied_rate_deg_s']:>16.6f} {run['measured_rate_deg_s']:>17.6f} "
            f"{run['revolutions']:>5.3g} {run['nonlinearity_ppm']:>10.3f}"
            for run in data["runs"]
        ]
        nl = data["nonlinearity_ppm"]
        lines += [
            "",
            f"non-linearity: max {nl['max']:.3f}, 1 sigma {nl['sigma']:.3f},"
            f" peak to peak {nl['peak_to_peak']:.3f} ppm",
        ]
        if asym is not None:
            lines.append(
                f"asymmetry: {data['asymmetry_ppm']:.3f}"
                f" ± {data['asymmetry_uncertainty_ppm']:.3f} ppm"
            )
        findings = not fit.positive
        if fit.noise is not None:
            findings = findings or not fit.noise.below_third
            share = fit.noise.ratio
            lines.append(
                f"noise contribution {fit.error_uncertainty / PPM:.3g} ppm is {share:.1%} of the"
                f" criterion {fit.noise.criterion / PPM:g} ppm"
            )
        opts.emit(data, "\n".join(lines), output_format)
        return 1 if findings else 0
