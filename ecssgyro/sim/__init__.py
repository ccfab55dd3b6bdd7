"""The gyro functional and performance mathematical model (FMM, clause 5.5 and Annex A).

`GyroModel` (parameters, YAML) and `Profile` (what the bench does) go in; `simulate` runs one
unit drawn by `draw_unit` through one profile and gives each axis's outputs; `simulate_campaign`
writes a whole campaign (records and campaign.yaml), as ``ecssgyro simulate`` does.
"""

from __future__ import annotations

from ecssgyro.data.campaign import Campaign, load_campaign
from ecssgyro.sim.builders import from_datasheet, from_spec
from ecssgyro.sim.engine import AxisOutput, simulate
from ecssgyro.sim.ensemble import UnitParameters, draw_unit
from ecssgyro.sim.modes import Health, Mode
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile
from ecssgyro.sim.run import load_gyro_model, load_profile, simulate_campaign
from ecssgyro.sim.schema import campaign_json_schema, model_json_schema, profile_json_schema

__all__ = [
    "AxisOutput",
    "Campaign",
    "GyroModel",
    "Health",
    "Mode",
    "Profile",
    "UnitParameters",
    "campaign_json_schema",
    "draw_unit",
    "from_datasheet",
    "from_spec",
    "load_campaign",
    "load_gyro_model",
    "load_profile",
    "model_json_schema",
    "profile_json_schema",
    "simulate",
    "simulate_campaign",
]
