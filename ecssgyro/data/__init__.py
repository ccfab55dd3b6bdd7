"""Test records (one uniformly sampled channel in SI units, and its readers) and campaigns."""

from ecssgyro.data.campaign import Campaign, load_campaign
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import OutputKind, Record, check_time_axis, unwrap_counter

__all__ = [
    "Campaign",
    "OutputKind",
    "Record",
    "check_time_axis",
    "load_campaign",
    "read_record",
    "unwrap_counter",
]
