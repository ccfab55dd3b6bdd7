"""What a campaign says about a record, checked against the file before any analysis.

A campaign entry states the file's SHA-256 (written by `simulate`), its length, sampling rate
and output type. A record edited, cut, resampled or swapped after the campaign was written
would otherwise become a verdict on data nobody declared; here it is refused instead.
Raw versus filtered processing is not visible in the data, so it rests on the SHA-256.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ecssgyro.core.errors import Location, RecordError
from ecssgyro.core.units import si_value
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import Record

#: Tolerated relative difference of the stated sampling rate and length from the file's.
RATE_TOLERANCE = 0.001
LENGTH_TOLERANCE = 0.01


@dataclass(frozen=True)
class Declared:
    """A campaign entry's claims about its file; small and picklable for the workers."""

    file: str
    campaign: str
    output: str
    sample_rate: float
    sample_rate_text: str
    end: float | None
    sha256: str | None


def declared_of(entry: CampaignRecord, campaign_file: Path) -> Declared:
    return Declared(
        file=entry.file,
        campaign=str(campaign_file),
        output=entry.output,
        sample_rate=si_value(entry.sample_rate, "frequency"),
        sample_rate_text=entry.sample_rate,
        end=entry.declared_end(),
        sha256=entry.sha256,
    )


def _refuse(declared: Declared, what: str, hint: str) -> RecordError:
    return RecordError(
        f"record {declared.file}: {what}",
        where=Location(declared.campaign),
        hint=hint,
    )


def check_digest(digest: str, declared: Declared) -> str:
    """The file's SHA-256, which must be the campaign's when the campaign states one."""
    if declared.sha256 is not None and digest != declared.sha256:
        raise _refuse(
            declared,
            f"the file's SHA-256 is {digest[:12]}..., the campaign states "
            f"{declared.sha256[:12]}...: the file changed after the campaign was written",
            "restore the original record, or take the campaign again; nothing was verified",
        )
    return digest


def read_declared(path: str, declared: Declared) -> tuple[Record, str]:
    """The record at `path` (a local file or a URL) and its SHA-256, both checked against
    the campaign entry; a URL is hashed in the same pass that reads it."""
    digests: list[str] = []
    record = read_record(path, digest=lambda digest: digests.append(check_digest(digest, declared)))
    check_contents(record, declared)
    return record, digests[0]


def check_contents(record: Record, declared: Declared) -> None:
    """Output type, sampling rate and length as the campaign states them."""
    if record.kind.value != declared.output:
        raise _refuse(
            declared,
            f"the campaign declares a {declared.output} output, the file holds "
            f"{record.kind.value} ({record.column})",
            "correct the campaign's output, or give the record it describes",
        )
    rate = 1.0 / record.sample_interval
    if abs(rate / declared.sample_rate - 1.0) > RATE_TOLERANCE:
        raise _refuse(
            declared,
            f"the campaign declares {declared.sample_rate_text}, the file is sampled at "
            f"{rate:.6g} Hz",
            "correct the campaign's sample_rate, or give the record it describes",
        )
    if declared.end is not None:
        slack = max(2.0 * record.sample_interval, LENGTH_TOLERANCE * declared.end)
        if abs(record.duration - declared.end) > slack:
            raise _refuse(
                declared,
                f"the campaign declares {declared.end:.6g} s of data, the file holds "
                f"{record.duration:.6g} s ({record.size} samples)",
                "a record cut or extended after the campaign was written is not the record "
                "it describes; restore it or correct the campaign",
            )
