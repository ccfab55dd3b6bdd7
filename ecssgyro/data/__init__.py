"""Test records: one uniformly sampled channel in SI units, and the readers that build it."""

from ecssgyro.data.readers import read_record
from ecssgyro.data.record import OutputKind, Record, check_time_axis, unwrap_counter

__all__ = ["OutputKind", "Record", "check_time_axis", "read_record", "unwrap_counter"]
