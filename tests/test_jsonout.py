"""claims.json: shape, determinism, round trip, and validity against verify/claims.schema.json.

The schema is checked with a small validator for the subset of JSON Schema it uses (written here,
so the project needs no jsonschema), and additionally with jsonschema when that happens to be
installed. The validator refuses keywords outside its subset, so the schema cannot silently grow
past what is tested.
"""

from __future__ import annotations

import dataclasses
import json
import math
from typing import Any

import numpy as np
import pytest
from sample_report import sample_report

from proofs_check.results import CheckResult, ClaimResult, Method, Status
from verify.render.jsonout import SCHEMA_PATH, SCHEMA_VERSION, render_json, report_data
from verify.report import Report

_TYPES = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}
_ANNOTATIONS = {"$schema", "$id", "title", "description", "$comment", "$defs"}
_KEYWORDS = {"type", "properties", "required", "additionalProperties", "items", "enum", "const", "minLength",
             "$ref", "allOf", "if", "then", "else"} | _ANNOTATIONS


def _is_type(value: Any, name: str) -> bool:
    if name == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if name == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    return isinstance(value, _TYPES[name]) and not (name != "boolean" and isinstance(value, bool))


def validate(value: Any, schema: dict[str, Any], root: dict[str, Any], path: str = "$") -> list[str]:
    """Errors of ``value`` against ``schema`` (the subset in _KEYWORDS); empty when valid."""
    unknown = set(schema) - _KEYWORDS
    assert not unknown, f"schema keyword(s) {unknown} at {path} are outside the tested subset"
    errors: list[str] = []
    if "$ref" in schema:
        ref = schema["$ref"]
        assert ref.startswith("#/$defs/"), f"only local $defs references are supported, got {ref}"
        errors += validate(value, root["$defs"][ref.removeprefix("#/$defs/")], root, path)
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_is_type(value, t) for t in types):
            return errors + [f"{path}: {type(value).__name__} is not {schema['type']}"]
    if "const" in schema and value != schema["const"]:
        errors.append(f"{path}: {value!r} is not {schema['const']!r}")
    if "enum" in schema and value not in schema["enum"]:
        errors.append(f"{path}: {value!r} not in {schema['enum']}")
    if "minLength" in schema and isinstance(value, str) and len(value) < schema["minLength"]:
        errors.append(f"{path}: shorter than {schema['minLength']}")
    if isinstance(value, dict):
        for key in schema.get("required", ()):
            if key not in value:
                errors.append(f"{path}: missing {key!r}")
        props = schema.get("properties", {})
        for key, item in value.items():
            if key in props:
                errors += validate(item, props[key], root, f"{path}.{key}")
            elif schema.get("additionalProperties") is False:
                errors.append(f"{path}: unexpected key {key!r}")
            elif isinstance(schema.get("additionalProperties"), dict):
                errors += validate(item, schema["additionalProperties"], root, f"{path}.{key}")
    if isinstance(value, list) and "items" in schema:
        for i, item in enumerate(value):
            errors += validate(item, schema["items"], root, f"{path}[{i}]")
    for sub in schema.get("allOf", ()):
        errors += validate(value, sub, root, path)
    if "if" in schema:
        branch = "then" if not validate(value, schema["if"], root, path) else "else"
        if branch in schema:
            errors += validate(value, schema[branch], root, path)
    return errors


@pytest.fixture(scope="module")
def schema() -> dict[str, Any]:
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))


def test_shape_and_format() -> None:
    text = render_json(sample_report())
    data = json.loads(text)
    assert set(data) == {"schema_version", "metadata", "claims"} and data["schema_version"] == SCHEMA_VERSION
    assert text == json.dumps(data, sort_keys=True, indent=2, ensure_ascii=False) + "\n"
    assert text == render_json(sample_report())
    ids = [c["id"] for c in data["claims"]]
    assert ids == [c.id for c in sample_report().results]  # registry order, not sorted
    misprint = next(c for c in data["claims"] if c["status"] == "misprint")
    assert misprint["corrected"]
    for check in (c for claim in data["claims"] for c in claim["checks"]):
        assert {"method", "scope", "passed", "evidence"} <= set(check)


def test_round_trip() -> None:
    data = json.loads(render_json(sample_report()))
    assert tuple(ClaimResult.from_dict(c) for c in data["claims"]) == sample_report().results


def test_validates_against_the_schema(schema: dict[str, Any]) -> None:
    data = json.loads(render_json(sample_report()))
    assert validate(data, schema, schema) == []


@pytest.mark.parametrize("alter, expected", [
    (lambda d: d["claims"][0].pop("checks"), "missing 'checks'"),
    (lambda d: d["claims"][3].update(corrected=""), "shorter than 1"),  # a misprint without its correction
    (lambda d: d["claims"][0]["checks"][0].update(method="guess"), "not in"),
    (lambda d: d["claims"][0]["checks"][0].update(passed=False), "is not True"),  # holds but not passed
    (lambda d: d.update(schema_version=2), "is not 1"),
    (lambda d: d["claims"][0].update(extra=1), "unexpected key 'extra'"),
])
def test_schema_detects_altered_documents(schema: dict[str, Any], alter, expected: str) -> None:
    data = json.loads(render_json(sample_report()))
    assert data["claims"][3]["status"] == "misprint"
    alter(data)
    errors = validate(data, schema, schema)
    assert any(expected in e for e in errors), errors


def test_every_schema_field_is_described(schema: dict[str, Any]) -> None:
    def walk(node: dict[str, Any], path: str) -> None:
        for key, sub in node.get("properties", {}).items():
            assert sub.get("description"), f"{path}.{key} has no description"
            walk(sub, f"{path}.{key}")
        for name, sub in node.get("$defs", {}).items():
            assert sub.get("description"), f"$defs.{name} has no description"
            walk(sub, f"$defs.{name}")

    walk(schema, "$")


def test_with_jsonschema(schema: dict[str, Any]) -> None:
    import jsonschema  # the reference validator (test extra): the schema itself is valid draft 2020-12

    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(json.loads(render_json(sample_report())), schema, cls=jsonschema.Draft202012Validator)


def test_non_finite_and_numpy_values_become_json() -> None:
    report = sample_report()
    check = CheckResult(name="c", method=Method.NUMERIC, status=Status.UNDETERMINED, scope="s", evidence="diverged",
                        details={"residual": math.nan, "bound": math.inf, "n": np.int64(3), "eig": np.array([1.5, -2.0])})
    claim = dataclasses.replace(report.results[0], checks=(check,), status=Status.UNDETERMINED)
    text = render_json(Report(title="t", results=(claim,), metadata={"rtol": np.float64(1e-10)}))
    details = json.loads(text)["claims"][0]["checks"][0]["details"]
    assert details == {"residual": "NaN", "bound": "Infinity", "n": 3, "eig": [1.5, -2.0]}
    assert "NaN," not in text and json.loads(text)["metadata"] == {"rtol": 1e-10}


def test_unserialisable_metadata_is_an_error() -> None:
    with pytest.raises(TypeError, match="has no JSON form"):
        report_data(Report(title="t", results=(), metadata={"obj": object()}))
