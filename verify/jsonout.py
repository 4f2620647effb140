"""reports/claims.json: the results for machines, a pure function of a :class:`Report`.

``{"schema_version": 1, "metadata": {...}, "claims": [ClaimResult.to_dict(), ...]}``, keys sorted,
indent 2, claims in the registry's order; documented by ``verify/claims.schema.json``
(:data:`SCHEMA_PATH`). JSON has no NaN or infinity: such floats are written as the strings ``"NaN"``,
``"Infinity"``, ``"-Infinity"``; numpy scalars and arrays as numbers and lists.
"""

from __future__ import annotations

import enum
import json
import math
import pathlib
from collections.abc import Mapping
from typing import Any

from verify.report import Report

#: bumped when a field is removed or changes meaning (adding a field keeps the version)
SCHEMA_VERSION = 1
#: the JSON Schema (draft 2020-12) of the output
SCHEMA_PATH = pathlib.Path(__file__).with_name("claims.schema.json")


def _plain(value: Any) -> Any:
    """``value`` as JSON data: non-finite floats as strings, numpy values as Python, enums by value."""
    if isinstance(value, bool) or value is None or isinstance(value, (int, str)):
        return value
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        if math.isinf(value):
            return "Infinity" if value > 0 else "-Infinity"
        return value
    if isinstance(value, enum.Enum):
        return _plain(value.value)
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, pathlib.PurePath):
        return value.as_posix()
    tolist = getattr(value, "tolist", None)  # numpy scalars and arrays
    if callable(tolist):
        return _plain(tolist())
    raise TypeError(f"{type(value).__name__} value {value!r} has no JSON form: give numbers, strings, lists or dicts")


def report_data(report: Report) -> dict[str, Any]:
    """The JSON document as Python data."""
    return {
        "schema_version": SCHEMA_VERSION,
        "metadata": _plain(dict(report.metadata)),
        "claims": [_plain(c.to_dict()) for c in report.results],
    }


def render_json(report: Report) -> str:
    """reports/claims.json's text: sorted keys, indent 2, a final newline, deterministic."""
    return json.dumps(report_data(report), sort_keys=True, indent=2, ensure_ascii=False, allow_nan=False) + "\n"

