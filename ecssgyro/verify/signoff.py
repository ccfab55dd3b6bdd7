"""Sign-off of the results: who prepared, checked and approved them, and the baseline they
approve (the SHA-256 of the spec, the statement of compliance, the deviation register and the
campaign), so a signature never carries over to results of other inputs."""

from __future__ import annotations

from collections.abc import Sequence

from ecssgyro.verify.results import Baseline, Results, Signature, SignOff

__all__ = ["baseline_of", "signed"]


def baseline_of(results: Results) -> Baseline:
    """The inputs the results rest on, by SHA-256."""
    return Baseline(
        spec=results.spec.sha256,
        statement=results.statement.sha256 if results.statement else None,
        deviations=results.deviations.sha256 if results.deviations else None,
        campaign=results.campaign.sha256,
    )


def signed(results: Results, signatures: Sequence[Signature]) -> Results:
    """The results with their sign-off; unchanged without signatures."""
    if not signatures:
        return results
    order = ("prepared", "checked", "approved")
    ordered = sorted(signatures, key=lambda s: order.index(s.role))
    return results.model_copy(
        update={"signoff": SignOff(signatures=ordered, baseline=baseline_of(results))}
    )
