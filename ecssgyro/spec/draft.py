"""A new spec with every item the customer has to specify present and marked TBS.

The draft is built from the catalogue, so it follows the standard as the catalogue reads it:
for each clause the customer must fill in, the first way of covering it is written out with
``TBS`` values, under a comment naming the clause. `ecssgyro check` on the draft then lists
exactly what is left to specify.
"""

from __future__ import annotations

import typing
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel

from ecssgyro.core.jsonschema import modeline
from ecssgyro.core.quantities import TBS
from ecssgyro.core.resources import resource_dir
from ecssgyro.spec.model import Conditions, Defaults, Spec
from ecssgyro.standard import Clause, Reference, catalogue
from ecssgyro.standard.metrics import METRICS_BY_NAME

#: Presets of `ecssgyro init`: the blank draft and the bundled example specs.
PRESETS: dict[str, str] = {
    "blank": "every customer item present and TBS",
    "fog-geo": "three-axis FOG for a 15-year GEO mission (specs/fog-geo-3axis.yaml)",
    "mems-leo": "three-axis MEMS unit for a 5-year LEO small satellite "
    "(specs/mems-leo-smallsat.yaml)",
}
_EXAMPLE_FILES = {"fog-geo": "fog-geo-3axis.yaml", "mems-leo": "mems-leo-smallsat.yaml"}
_CONDITION_SET = "operational"
_MODELINE_START = "# yaml-language-server:"
_SECTION_ORDER = (
    "ecssgyro",
    "document",
    "defaults",
    "ensemble",
    "configuration",
    "modes",
    "timing",
    "outputs",
    "anti_aliasing",
    "stimulation",
    "lifetime",
    "interface",
    "conditions",
    "psd_sidedness",
)


def draft_text(preset: str = "blank", target: Path | None = None) -> str:
    """The YAML text `ecssgyro init` writes for a preset.

    Its first line binds the file to the spec schema by a path that resolves from `target`
    (the file to be written; the current folder when None), see `ecssgyro.core.jsonschema.modeline`.
    """
    if preset in _EXAMPLE_FILES:
        text = (resource_dir("specs") / _EXAMPLE_FILES[preset]).read_text(encoding="utf-8")
    elif preset == "blank":
        text = _blank()
    else:
        raise KeyError(preset)
    body = text.split("\n", 1)[1] if text.startswith(_MODELINE_START) else text
    line = modeline(target if target is not None else Path("draft.yaml"), "spec.schema.json")
    return f"{line}\n{body}"


def _blank() -> str:
    data: dict[str, Any] = {
        "ecssgyro": 1,
        "document": {"id": "TBS", "issue": "0.1", "title": "TBS", "customer": "TBS"},
        "defaults": {
            "performance_type": TBS,
            "conditions": _CONDITION_SET,
            "verification": ["test"],
        },
    }
    requirements: list[tuple[Clause, dict[str, Any]]] = []
    counters: dict[str, int] = {}
    for clause in catalogue().customer_clauses():
        reference = clause.fulfilled_by[0]
        if reference.kind == "field":
            _put(data, reference)
        elif reference.kind == "each" and reference.attribute in Defaults.model_fields:
            data["defaults"].setdefault(reference.attribute, TBS)
        else:
            metric = _first_metric(reference)
            existing = [r for _, r in requirements if r["metric"] == metric]
            if existing:
                if reference.attribute:
                    existing[0].setdefault(reference.attribute, TBS)
                continue
            family = metric.split(".")[0].upper()
            counters[family] = counters.get(family, 0) + 10
            requirement = _requirement(metric, f"{family}-{counters[family]:03d}")
            if reference.attribute:
                requirement.setdefault(reference.attribute, TBS)
            requirements.append((clause, requirement))
    _fill_required(Spec, data)
    ordered = {key: data[key] for key in _SECTION_ORDER if key in data}
    lines = [
        "# Draft gyro procurement spec written by `ecssgyro init`. Every item ECSS-E-ST-60-21C",
        "# leaves to the customer is present and marked TBS. Replace each TBS with a value, or",
        "# tailor the clause out under `tailoring:` with a rationale, then run `ecssgyro check`.",
        "",
        _dump(ordered).rstrip(),
        "",
        "requirements:",
    ]
    for clause, requirement in requirements:
        lines.append(f"  # {clause.id}: {clause.title}")
        block = _dump([requirement]).rstrip().splitlines()
        lines.extend("  " + line for line in block)
    lines += [
        "",
        "# Tailoring: one entry per clause that is modified or not applicable, e.g.",
        "#  - {clause: 5.4.13.1a, status: not-applicable, rationale: no stimulation function}",
        "tailoring: []",
        "",
    ]
    return "\n".join(lines)


def _first_metric(reference: Reference) -> str:
    for name in METRICS_BY_NAME:
        if reference.matches_metric(name):
            return name
    raise KeyError(reference.target)


def _requirement(metric_name: str, number: str) -> dict[str, Any]:
    metric = METRICS_BY_NAME[metric_name]
    requirement: dict[str, Any] = {"id": f"REQ-{number}", "metric": metric_name}
    if metric.dimension is not None:
        requirement["limit"] = TBS
    for name in metric.required:
        requirement[name] = TBS
    return requirement


def _put(data: dict[str, Any], reference: Reference) -> None:
    """Create the field a reference names, with TBS at its end."""
    parts = list(reference.path)
    node = data
    for position, part in enumerate(parts):
        last = position == len(parts) - 1
        if part == "*":
            # a mapping of named sets (conditions) or a list (outputs): one TBS entry
            return
        following = parts[position + 1] if not last else None
        if last:
            node.setdefault(part, TBS)
        elif following == "*":
            if part == "conditions":
                container = node.setdefault(part, {_CONDITION_SET: {}})
                node = container[_CONDITION_SET]
                parts_left = parts[position + 2 :]
                _put_path(node, parts_left)
            else:
                node.setdefault(part, TBS)
            return
        else:
            existing = node.get(part)
            if existing == TBS or existing is None:
                node[part] = {}
            node = node[part]


def _put_path(node: dict[str, Any], parts: list[str]) -> None:
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    if parts:
        node.setdefault(parts[-1], TBS)


def _fill_required(model: type[BaseModel], data: dict[str, Any]) -> None:
    """Give every required field of the sections present a TBS value, so the draft validates."""
    for name, info in model.model_fields.items():
        key = info.alias or name
        if info.is_required() and key not in data:
            data[key] = TBS
        value = data.get(key)
        if isinstance(value, dict):
            inner = _section_model(info.annotation)
            if inner is not None and inner is not Conditions:
                _fill_required(inner, value)


def _section_model(annotation: Any) -> type[BaseModel] | None:
    for candidate in typing.get_args(annotation) or (annotation,):
        if isinstance(candidate, type) and issubclass(candidate, BaseModel):
            return candidate
    return None


def _dump(data: Any) -> str:
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
