"""JSON Schemas of the simulator's YAML formats: FMM model, input profile, campaign.

Editors use them for completion and validation (``# yaml-language-server: $schema=...``);
`schemas()` maps a file name to its maker, ready for the ``ecssgyro schema`` command.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pydantic import BaseModel

from ecssgyro.core.jsonschema import finish
from ecssgyro.data.campaign import Campaign, DeclaredAllowances
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile


def _schema(model: type[BaseModel], title: str) -> dict[str, Any]:
    return finish(model.model_json_schema(), title)


def model_json_schema() -> dict[str, Any]:
    """Schema of an FMM model YAML (5.5, Annex A)."""
    return _schema(GyroModel, "ecssgyro FMM gyro model")


def profile_json_schema() -> dict[str, Any]:
    """Schema of an input profile YAML."""
    return _schema(Profile, "ecssgyro FMM input profile")


def campaign_json_schema() -> dict[str, Any]:
    """Schema of a campaign YAML (records and how they were taken)."""
    return _schema(Campaign, "ecssgyro test campaign")


def schemas() -> dict[str, Callable[[], dict[str, Any]]]:
    """File name -> schema maker, for the simulator's three formats."""
    return {
        "fmm-model.schema.json": model_json_schema,
        "fmm-profile.schema.json": profile_json_schema,
        "campaign.schema.json": campaign_json_schema,
        "eol-allowances.schema.json": lambda: _schema(
            DeclaredAllowances, "ecssgyro declared EOL allowances"
        ),
    }
