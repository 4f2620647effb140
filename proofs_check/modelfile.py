"""Model files: a TOML format written by hand, validated field by field, never executed.

Every expression goes through :mod:`proofs_check.expressions` (a whitelist parser); numbers may be
given as numbers or constant expressions such as ``"2*pi"``. Errors name the file, the field, the
value and the rule.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

import sympy as sp

from proofs_check.errors import ExpressionError, ModelError
from proofs_check.expressions import parse_constant, parse_expression
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel, InitialState
from proofs_check.examples import BUILTIN_MODELS

#: largest model file read (a hand-written model is a few hundred bytes; a 1000-block one ~100 kB)
MAX_FILE_BYTES = 2_000_000
#: largest chain accepted from a file (the dynamics engine is sized for this; see benchmarks/)
MAX_BLOCKS = 20_000

KNOWN_KEYS = {"name", "description", "period", "masses", "stiffness", "rest_lengths", "friction", "initial"}


def load_model(source: str | Path) -> CrawlerModel:
    """A model from a file path or a built-in name (``paper:ex-linear``, ``paper:ex-resonance``, ...)."""
    text = str(source)
    if text.startswith("paper:"):
        if text not in BUILTIN_MODELS:
            names = ", ".join(sorted(BUILTIN_MODELS))
            raise ModelError(f"unknown built-in model '{text}'", fix=f"built-in names are {names}")
        return BUILTIN_MODELS[text]()
    path = Path(source)
    if not path.is_file():
        raise ModelError(f"model file '{path}' does not exist", fix="give the path of a .toml model file or a built-in name such as paper:ex-linear")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise ModelError(f"model file '{path}' is {path.stat().st_size} bytes, over the limit of {MAX_FILE_BYTES}")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ModelError(f"{path}: not valid TOML ({exc})", fix="check the file's syntax against models/paper-ex-linear.toml") from exc
    try:
        return model_from_dict(data, default_name=path.stem)
    except (ModelError, ExpressionError) as exc:
        raise type(exc)(f"{path}: {exc}", fix=exc.fix) from None


def model_from_dict(data: dict[str, Any], *, default_name: str = "model") -> CrawlerModel:
    """Build and validate a model from the parsed TOML table."""
    unknown = sorted(set(data) - KNOWN_KEYS)
    if unknown:
        raise ModelError(f"unknown field(s) {unknown}", fix=f"the fields are {sorted(KNOWN_KEYS)}")
    for key in ("period", "masses", "stiffness", "rest_lengths", "friction"):
        if key not in data:
            raise ModelError(f"missing field '{key}'", fix="see models/paper-ex-linear.toml for a complete model")
    name = data.get("name", default_name)
    if not isinstance(name, str):
        raise ModelError(f"name = {name!r}: must be a string")
    masses_raw = data["masses"]
    if not isinstance(masses_raw, list) or not masses_raw:
        raise ModelError(f"masses = {masses_raw!r}: must be a non-empty list of n numbers (eq:massmatrix)")
    if len(masses_raw) > MAX_BLOCKS:
        raise ModelError(f"masses has {len(masses_raw)} entries: at most {MAX_BLOCKS} blocks are supported")
    masses = tuple(parse_constant(m, where=f"masses[{i}]") for i, m in enumerate(masses_raw))
    n = len(masses)
    period = parse_constant(data["period"], where="period")
    stiffness = _stiffness(data["stiffness"], n)
    rest, template = _rest_lengths(data["rest_lengths"])
    friction = _friction(data["friction"], n)
    initial = _initial(data.get("initial"))
    description = data.get("description", "")
    if not isinstance(description, str):
        raise ModelError(f"description = {description!r}: must be a string")
    return CrawlerModel(name=name, period=period, masses=masses, stiffness=stiffness, friction=friction,
                        rest_lengths=rest, rest_length_template=template, initial=initial,
                        description=description)


def _stiffness(raw: Any, n: int) -> sp.Expr | sp.ImmutableMatrix:
    if isinstance(raw, list):
        if raw and all(isinstance(r, list) for r in raw):
            rows = [[parse_constant(e, where=f"stiffness[{i}][{j}]") for j, e in enumerate(r)] for i, r in enumerate(raw)]
            if len({len(r) for r in rows}) != 1 or len(rows) != len(rows[0]):
                raise ModelError(f"stiffness has rows of lengths {[len(r) for r in rows]}: A_sh must be a square "
                                 f"{n - 1}x{n - 1} matrix (hyp:A5)")
            return sp.ImmutableMatrix(rows)
        if raw and not any(isinstance(r, list) for r in raw):
            # a flat list: the link constants k_1..k_{n-1}, A_sh = diag(k)
            ks = [parse_constant(e, where=f"stiffness[{i}]") for i, e in enumerate(raw)]
            return sp.ImmutableMatrix(sp.diag(*ks))
        raise ModelError(f"stiffness = {raw!r}: give a number k, a list of n-1 link constants, or a list of rows (hyp:A5)")
    return parse_constant(raw, where="stiffness")


def _rest_lengths(raw: Any) -> tuple[tuple[sp.Expr, ...], sp.Expr | None]:
    if isinstance(raw, str):
        # one template for every link, in t, i (the link index 1..n-1) and n
        return (), parse_expression(raw, variables=("t", "i", "n"), where="rest_lengths")
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"rest_lengths = {raw!r}: must be a list of n-1 expressions in t (hyp:A5)")
    return tuple(parse_expression(e, variables=("t",), where=f"rest_lengths[{i}]") for i, e in enumerate(raw)), None


def _friction(raw: Any, n: int) -> tuple[FrictionLaw, ...]:
    if isinstance(raw, str):
        law = FrictionLaw(parse_expression(raw, variables=("t", "v"), where="friction"))
        return (law,) * n
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"friction = {raw!r}: give one expression in t, v for all blocks or a list of n (hyp:A1)")
    if len(raw) == 1:
        return (FrictionLaw(parse_expression(raw[0], variables=("t", "v"), where="friction[0]")),) * n
    if len(raw) != n:
        raise ModelError(f"friction has {len(raw)} laws for {n} blocks: give n laws or one for all (hyp:A1)")
    return tuple(FrictionLaw(parse_expression(e, variables=("t", "v"), where=f"friction[{i}]")) for i, e in enumerate(raw))


def _initial(raw: Any) -> InitialState | None:
    if raw is None:
        return None
    if not isinstance(raw, dict) or set(raw) - {"x", "v"} or not {"x", "v"} <= set(raw):
        raise ModelError(f"initial = {raw!r}: must be a table with lists x and v")
    vals = {}
    for key in ("x", "v"):
        lst = raw[key]
        if not isinstance(lst, list):
            raise ModelError(f"initial.{key} = {lst!r}: must be a list of n numbers")
        vals[key] = tuple(float(parse_constant(e, where=f"initial.{key}[{i}]")) for i, e in enumerate(lst))
    return InitialState(x=vals["x"], v=vals["v"])
