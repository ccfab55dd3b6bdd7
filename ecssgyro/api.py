"""The calls a notebook or script makes: verify a campaign, analyse a record's noise.

They take paths or loaded objects alike and return the typed results the reports read;
`docs/api.md` shows them at work (its examples run as tests). The verification is
`verify_campaign`, not `verify`: ``ecssgyro.verify`` is the package of the engine.
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import Executor
from pathlib import Path

from ecssgyro.analysis.noise_analysis import NoiseAnalysis, analyse_noise
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import Record
from ecssgyro.spec.loader import LoadedSpec, load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results


def verify_campaign(
    spec: str | Path | LoadedSpec,
    campaign: str | Path,
    *,
    only: Sequence[str] = (),
    jobs: int = 1,
    executor: Executor | None = None,
) -> Results:
    """A verdict per requirement of `spec` from the records of `campaign` (a campaign.yaml).

    `executor` runs the record analyses (a process pool, or a Dask ``Client``); else `jobs`
    local processes do.
    """
    loaded = spec if isinstance(spec, LoadedSpec) else load_spec(spec)
    return verify(loaded, campaign, only=only, jobs=jobs, executor=executor)


def noise(
    record: str | Path | Record,
    *,
    column: str | None = None,
    sample_rate: float | str | None = None,
    unit: str | None = None,
    level: float = 0.683,
) -> NoiseAnalysis:
    """Overlapping Allan deviation, fitted Q N B K R and their intervals (clause 5.4.3).

    A path is read as `ecssgyro noise` reads it (`column`, and for a bare .npy `sample_rate`
    and `unit`); `level` is the confidence of the band and the coefficient intervals.
    """
    if not isinstance(record, Record):
        record = read_record(record, column=column, sample_rate=sample_rate, unit=unit)
    return analyse_noise(record, level=level)
