"""reports/claims.json: the results for machines, a pure function of a :class:`Report`.

``{"schema_version": 1, "metadata": {...}, "claims": [ClaimResult.to_dict(), ...]}``, keys sorted,
indent 2, claims in the registry's order; documented by ``verify/claims.schema.json``
(:data:`SCHEMA_PATH`). JSON has no NaN or infinity: such floats are written as the strings ``"NaN"``,
``"Infinity"``, ``"-Infinity"``; numpy scalars and arrays as numbers and lists
(:func:`proofs_check.results.to_json_value`, the encoder of every output).
"""

from __future__ import annotations

import json
import pathlib
from typing import Any

from proofs_check.results import to_json_value
from verify.report import Report

#: bumped when a field is removed or changes meaning (adding a field keeps the version)
SCHEMA_VERSION = 1
#: the JSON Schema (draft 2020-12) of the output
SCHEMA_PATH = pathlib.Path(__file__).parents[1] / "claims.schema.json"


def _plain(value: Any) -> Any:
    """``value`` as JSON data (:func:`proofs_check.results.to_json_value`, the one encoder); TypeError
    when something in it has no JSON form."""
    data = to_json_value(value)
    try:
        json.dumps(data, allow_nan=False)
    except TypeError as exc:  # to_json_value passes unknown objects through; json names their type
        raise TypeError(f"{exc}: the value has no JSON form: give numbers, strings, lists or dicts") from None
    return data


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

