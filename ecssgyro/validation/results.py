"""The validation JSON: what `validate-model` writes and `fmm-doc` reads back.

Like the results of `verify`, it has no time stamp, so the same model and campaign give the
same bytes; `status` and `disagreeing` are written for the reader and derived again on
reading.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from pydantic import TypeAdapter, ValidationError

from ecssgyro.core.errors import Location, UsageError
from ecssgyro.validation.model_check import ModelValidation

FORMAT = "ecssgyro-model-validation/1"
_ADAPTER = TypeAdapter(ModelValidation)


def validation_json(validation: ModelValidation) -> str:
    """The JSON text of a validation, keys sorted."""
    document = {
        "format": FORMAT,
        **dataclasses.asdict(validation),
        "status": validation.status,
        "disagreeing": list(validation.disagreeing),
    }
    return json.dumps(document, indent=2, sort_keys=True) + "\n"


def read_validation(path: Path) -> ModelValidation:
    """A validation JSON that `validate-model` wrote; anything else is a UsageError."""
    hint = "give the JSON that the validate-model command wrote"
    where = Location(str(path))
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"validation file {path} does not exist", hint=hint) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise UsageError(f"not a validation file: {error}", where=where, hint=hint) from None
    except OSError as error:
        raise UsageError(
            f"cannot read the validation: {error.strerror or error}", where=where, hint=hint
        ) from None
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        raise UsageError(
            f"not an ecssgyro model validation (format {FORMAT})", where=where, hint=hint
        )
    try:
        return _ADAPTER.validate_python(document)
    except ValidationError as error:
        first = error.errors()[0]
        place = ".".join(str(part) for part in first["loc"]) or "top level"
        raise UsageError(
            f"not an ecssgyro model validation ({place}: {first['msg']})", where=where, hint=hint
        ) from None
