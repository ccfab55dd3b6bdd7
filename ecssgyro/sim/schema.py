"""JSON Schemas of the simulator's YAML formats: FMM model, input profile, campaign.

Editors use them for completion and validation (``# yaml-language-server: $schema=...``);
`schemas()` maps a file name to its maker, ready for the ``ecssgyro schema`` command.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pydantic import BaseModel

from ecssgyro.data.campaign import Campaign
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile

_BASE = "https://ecssgyro.example/schemas/"


def _schema(model: type[BaseModel], name: str, title: str) -> dict[str, Any]:
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = _BASE + name
    schema["title"] = title
    return schema


def model_json_schema() -> dict[str, Any]:
    """Schema of an FMM model YAML (5.5, Annex A)."""
    return _schema(GyroModel, "fmm-model.schema.json", "ecssgyro FMM gyro model")


def profile_json_schema() -> dict[str, Any]:
    """Schema of an input profile YAML."""
    return _schema(Profile, "fmm-profile.schema.json", "ecssgyro FMM input profile")


def campaign_json_schema() -> dict[str, Any]:
    """Schema of a campaign YAML (records and how they were taken)."""
    return _schema(Campaign, "campaign.schema.json", "ecssgyro test campaign")


def schemas() -> dict[str, Callable[[], dict[str, Any]]]:
    """File name -> schema maker, for the simulator's three formats."""
    return {
        "fmm-model.schema.json": model_json_schema,
        "fmm-profile.schema.json": profile_json_schema,
        "campaign.schema.json": campaign_json_schema,
    }
