"""Model files: a TOML format written by hand, validated field by field, never executed.

Every expression goes through :mod:`proofs_check.expressions` (a whitelist parser); numbers may be
given as numbers or constant expressions such as ``"2*pi"``. Errors name the file, the field, the
value and the rule.

An optional ``[parameters]`` table (``A = 5``, ``w = "2*pi"``) names constants that every later
parameter, expression and numeric field may use (``period = "2*pi/w"``). A file is parsed once into
a :class:`ModelFamily`; :meth:`ModelFamily.at` substitutes values (``--set A=3``, a sweep's grid).
"""

from __future__ import annotations

import ast
import dataclasses
import keyword
import math
import os
import re
import stat
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sympy as sp

from proofs_check.errors import ExpressionError, ModelError
from proofs_check.examples import BUILTIN_MODELS
from proofs_check.expressions import (
    CONSTANTS,
    FUNCTIONS,
    MAX_MAGNITUDE,
    VARIABLES,
    ExpressionList,
    measure_expression,
    parse_constant,
    parse_expression,
    parse_expression_list,
    show,
)
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel, InitialState

#: largest model file read (a hand-written model is a few hundred bytes; a generated 100,000-block
#: one with an explicit per-link list of rest lengths ~5 MB)
MAX_FILE_BYTES = 16_000_000
#: largest chain accepted from a file: the harmonic-balance engine is O(n) in time and memory and
#: measured at n = 100,000 (benchmarks/bench_cycle.py)
MAX_BLOCKS = 200_000

KNOWN_KEYS = {"name", "description", "period", "masses", "stiffness", "rest_lengths", "friction", "initial",
              "parameters"}
#: most entries of a [parameters] table (a model has a handful; a sweep varies one or two)
MAX_PARAMETERS = 100
#: a parameter name: a letter, then letters, digits, underscores (no leading '_': the parser's own
#: placeholders are _p0, _p1, ...; no dunder names)
_PARAMETER_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}")


def load_model(source: str | Path, overrides: Mapping[str, float | str] | None = None) -> CrawlerModel:
    """A model from a file path or a built-in name (``paper:ex-linear``, ``paper:ex-resonance``, ...).

    ``overrides`` replaces values of the file's ``[parameters]`` (``{"A": 3}``, ``{"w": "4*pi"}``);
    an unknown name is a ModelError.
    """
    text = str(source)
    if text.startswith("paper:") and not overrides:
        if text not in BUILTIN_MODELS:
            names = ", ".join(sorted(BUILTIN_MODELS))
            raise ModelError(f"unknown built-in model '{text}'", fix=f"built-in names are {names}")
        return BUILTIN_MODELS[text]()
    return model_family(source).at(**dict(overrides or {}))


def model_family(source: str | Path) -> ModelFamily:
    """The family of models of a file with ``[parameters]`` (a file without is a family of one).

    Parsed once; ``family.parameters`` holds the defaults in file order and ``family.at(A=3)``
    builds the model at other values by substitution.
    """
    text = str(source)
    if text.startswith("paper:"):
        if text not in BUILTIN_MODELS:
            names = ", ".join(sorted(BUILTIN_MODELS))
            raise ModelError(f"unknown built-in model '{text}'", fix=f"built-in names are {names}")
        return ModelFamily(label=text, builtin=text)
    path = Path(source)
    raw = _read_model_file(text, path)
    if raw.startswith(b"\xef\xbb\xbf"):
        raw = raw[3:]  # a UTF-8 byte-order mark (some Windows editors write one): not part of the TOML
    syntax_fix = "check the file's syntax against models/paper-ex-linear.toml"
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ModelError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})",
                         fix="save the model file as UTF-8") from None
    except tomllib.TOMLDecodeError as exc:
        raise ModelError(f"{path}: not valid TOML ({exc})", fix=syntax_fix) from None
    except RecursionError:
        raise ModelError(f"{path}: not valid TOML (arrays or tables nested too deeply for the TOML reader)",
                         fix="a model file nests at most two levels (stiffness rows)") from None
    except (ValueError, OverflowError, MemoryError) as exc:
        # tomllib converts literals with int()/float(): a 5000-digit integer exceeds Python's limit
        what = "an integer with too many digits" if "digits" in str(exc) else type(exc).__name__
        raise ModelError(f"{path}: not a usable TOML file ({what})",
                         fix="numbers in a model file stay below 1e300 in magnitude") from None
    try:
        return family_from_dict(data, default_name=path.stem, label=str(path))
    except (ModelError, ExpressionError) as exc:
        raise type(exc)(f"{path}: {exc}", fix=exc.fix) from None


def _read_model_file(text: str, path: Path) -> bytes:
    """The bytes of a model file, or a ModelError saying what kind of path it is instead."""
    hint = "give the path of a .toml model file or a built-in name such as paper:ex-linear"
    if not text.strip():
        raise ModelError("the model file name is empty", fix=hint)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise ModelError(f"model file '{path}' does not exist", fix=hint) from None
    except (OSError, ValueError) as exc:  # ENAMETOOLONG, ELOOP, EACCES on a parent, an embedded NUL
        raise ModelError(f"model file '{show(text)}' cannot be opened ({getattr(exc, 'strerror', None) or exc})",
                         fix=hint) from None
    if stat.S_ISDIR(st.st_mode):
        raise ModelError(f"model file '{path}' is a directory, not a file", fix=hint)
    if stat.S_ISFIFO(st.st_mode):
        raise ModelError(f"model file '{path}' is a FIFO (named pipe), not a regular file",
                         fix="save the model to a regular .toml file")
    if not stat.S_ISREG(st.st_mode):
        raise ModelError(f"model file '{path}' is not a regular file (a device or a socket)", fix=hint)
    if st.st_size > MAX_FILE_BYTES:
        raise ModelError(f"model file '{path}' is {st.st_size} bytes, over the limit of {MAX_FILE_BYTES}")
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)  # the size may change between stat and read
    except OSError as exc:
        raise ModelError(f"model file '{path}' cannot be read ({exc.strerror or exc})", fix=hint) from None
    if len(raw) > MAX_FILE_BYTES:
        raise ModelError(f"model file '{path}' is over the limit of {MAX_FILE_BYTES} bytes")
    return raw


def model_from_dict(data: dict[str, Any], *, default_name: str = "model") -> CrawlerModel:
    """Build and validate a model from the parsed TOML table (at its parameters' defaults)."""
    return family_from_dict(data, default_name=default_name).at()


def family_from_dict(data: dict[str, Any], *, default_name: str = "model", label: str = "") -> ModelFamily:
    """Parse the TOML table once into a :class:`ModelFamily` (validated at its defaults)."""
    if not isinstance(data, dict):
        raise ModelError(f"model = {show(data)}: must be a TOML table")
    unknown = sorted(set(data) - KNOWN_KEYS)
    if unknown:
        raise ModelError(f"unknown field(s) {unknown}", fix=f"the fields are {sorted(KNOWN_KEYS)}")
    for key in ("period", "masses", "stiffness", "rest_lengths", "friction"):
        if key not in data:
            raise ModelError(f"missing field '{key}'", fix="see models/paper-ex-linear.toml for a complete model")
    name = data.get("name", default_name)
    if not isinstance(name, str):
        raise ModelError(f"name = {show(name)}: must be a string")
    masses_raw = data["masses"]
    if not isinstance(masses_raw, list) or not masses_raw:
        raise ModelError(f"masses = {show(masses_raw)}: must be a non-empty list of n numbers (eq:massmatrix)")
    if len(masses_raw) < 2:
        # checked before the other fields, whose sizes (n-1 rest lengths) are derived from n
        raise ModelError(f"masses has {len(masses_raw)} entry: a crawler needs n >= 2 blocks (Section 2)",
                         fix="give at least two masses")
    if len(masses_raw) > MAX_BLOCKS:
        raise ModelError(f"masses has {len(masses_raw)} entries: at most {MAX_BLOCKS} blocks are supported")
    symbols, definitions = _parameters(data.get("parameters"))
    masses = tuple(parse_constant(m, where=f"masses[{i}]", parameters=symbols) for i, m in enumerate(masses_raw))
    n = len(masses)
    period = parse_constant(data["period"], where="period", parameters=symbols)
    stiffness = _stiffness(data["stiffness"], n, symbols)
    rest, template = _rest_lengths(data["rest_lengths"], n, symbols)
    friction = _friction(data["friction"], n, symbols)
    initial = _initial(data.get("initial"), symbols)
    description = data.get("description", "")
    if not isinstance(description, str):
        raise ModelError(f"description = {show(description)}: must be a string")
    fields = dict(name=name, period=period, masses=masses, stiffness=stiffness, friction=friction,
                  rest_lengths=rest, rest_length_template=template, initial=initial, description=description)
    family = ModelFamily(label=label, fields=fields, symbols=symbols, definitions=definitions)
    family._default = family.at()  # validated once at the defaults, and cached
    return family


# ---------------------------------------------------------------------------------------------------
# [parameters] and families of models


def _parameters(raw: Any) -> tuple[dict[str, sp.Symbol], dict[str, sp.Expr]]:
    """The parameter symbols and their definitions (each in the parameters above it), in file order."""
    if raw is None:
        return {}, {}
    if not isinstance(raw, dict):
        raise ModelError(f"parameters = {show(raw)}: must be a table of name = number or expression",
                         fix='write [parameters] with lines such as A = 5 and w = "2*pi"')
    if len(raw) > MAX_PARAMETERS:
        raise ModelError(f"parameters has {len(raw)} entries, over the limit of {MAX_PARAMETERS}")
    symbols: dict[str, sp.Symbol] = {}
    definitions: dict[str, sp.Expr] = {}
    names = list(raw)
    for k, name in enumerate(names):
        check_parameter_name(name)
        value = raw[name]
        later = _names_used(value) & set(names[k:])
        if later:
            used = ", ".join(sorted(later))
            raise ModelError(f"parameters.{name} = {show(value)} uses {used}, not defined above it: a parameter "
                             "may use only the parameters before it (no cycles)",
                             fix="order the [parameters] table so every name is defined before it is used")
        definitions[name] = parse_constant(value, where=f"parameters.{name}", parameters=symbols)
        symbols[name] = sp.Symbol(name, real=True)
    return symbols, definitions


def check_parameter_name(name: object) -> None:
    """Refuse a parameter name that is not an identifier or shadows a variable, function or constant."""
    if not isinstance(name, str) or not _PARAMETER_NAME.fullmatch(name) or keyword.iskeyword(name):
        raise ModelError(f"parameter name {show(name)}: must be a letter followed by letters, digits or '_' "
                         "(at most 32 characters)", fix="rename the parameter, e.g. A, w, k_1")
    for kind, table in (("variable", VARIABLES), ("function", FUNCTIONS), ("constant", CONSTANTS)):
        if name in table:
            raise ModelError(f"parameter name '{name}' shadows the {kind} '{name}' of the expression language",
                             fix="rename the parameter (t, v, i, n, the functions and pi, E are reserved)")


def definitions_values(symbols: Mapping[str, sp.Symbol], values: Mapping[str, sp.Expr]) -> dict[sp.Symbol, sp.Expr]:
    """The substitution {symbol: value} for the parameters with a value."""
    return {symbols[k]: v for k, v in values.items() if k in symbols}


def _names_used(value: Any) -> set[str]:
    if not isinstance(value, str):
        return set()
    try:
        tree = ast.parse(value.lstrip("\ufeff").strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return set()  # the parser reports why
    return {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)}


def _value(expr: sp.Expr, where: str, raw: Any) -> sp.Expr:
    """A parameter's value: a finite real constant (kept exact)."""
    try:
        num = complex(sp.N(expr, 17))
    except (TypeError, ValueError, OverflowError):
        raise ModelError(f"{where} = {show(raw)}: not a finite real number") from None
    if num.imag != 0 or not math.isfinite(num.real) or abs(num.real) > float(MAX_MAGNITUDE):
        raise ModelError(f"{where} = {show(raw)}: must be a finite real number (got {num.real if not num.imag else num})")
    return expr


@dataclass(eq=False)
class ModelFamily:
    """The models of one file, one per value of its ``[parameters]``: parsed once, substituted per call.

    ``parameters`` holds the default values (floats, file order). ``at(A=3, w="4*pi")`` gives the
    model with those values (numbers, or expression strings in the earlier parameters and pi, E);
    parameters defined from an overridden one follow it unless overridden themselves.
    """

    label: str
    fields: dict[str, Any] = dataclasses.field(default_factory=dict)
    symbols: dict[str, sp.Symbol] = dataclasses.field(default_factory=dict)
    definitions: dict[str, sp.Expr] = dataclasses.field(default_factory=dict)
    builtin: str = ""
    _default: CrawlerModel | None = dataclasses.field(default=None, repr=False)

    def __post_init__(self) -> None:
        self._laws: dict[sp.Expr, FrictionLaw] = {}
        self.defaults = self.values()  # checks every definition's value (finite, real) once

    @property
    def parameters(self) -> dict[str, float]:
        """The default value of each parameter, in file order."""
        return {k: float(v) for k, v in self.defaults.items()}

    def values(self, **overrides: float | str) -> dict[str, sp.Expr]:
        """Exact values of every parameter with ``overrides`` applied (the others follow their definitions)."""
        unknown = sorted(set(overrides) - set(self.symbols))
        if unknown:
            known = ", ".join(self.symbols) or "none"
            raise ModelError(f"{self._prefix()}unknown parameter(s) {', '.join(unknown)} (parameters of this model: "
                             f"{known})", fix="use a name of the file's [parameters] table")
        out: dict[str, sp.Expr] = {}
        earlier: dict[str, sp.Symbol] = {}
        for name, sym in self.symbols.items():
            where = f"{self._prefix()}parameter {name}"
            if name in overrides:
                raw = overrides[name]
                if isinstance(raw, str) and _names_used(raw) & (set(self.symbols) - set(earlier)):
                    raise ModelError(f"{where} = {show(raw)}: may use only the parameters before it "
                                     f"({', '.join(earlier) or 'none'})")
                try:
                    expr = parse_constant(raw, where=where, parameters=earlier)
                except ExpressionError as exc:
                    raise ExpressionError(str(exc), fix="give a number or a constant expression such as 2*pi") from None
            else:
                expr = self.definitions[name]
            out[name] = _value(expr.xreplace(definitions_values(earlier, out)), where, overrides.get(name, expr))
            earlier[name] = sym
        return out

    def at(self, **overrides: float | str) -> CrawlerModel:
        """The model at the defaults with ``overrides`` applied."""
        if self.builtin:
            if overrides:
                self.values(**overrides)  # raises: a built-in model has no parameters
            return BUILTIN_MODELS[self.builtin]()
        if not overrides and self._default is not None:
            return self._default
        values = self.values(**overrides) if overrides or self._default is not None else self.defaults
        subs = definitions_values(self.symbols, values)
        try:
            return _substitute_model(self.fields, subs, self._laws)
        except (ModelError, ExpressionError) as exc:
            shown = ", ".join(f"{k} = {show(v)}" for k, v in overrides.items())
            raise type(exc)(f"{self._prefix()}{exc}" + (f" (at {shown})" if shown else ""), fix=exc.fix) from None

    def _prefix(self) -> str:
        return f"{self.label}: " if self.label else ""

    def __getstate__(self) -> dict[str, Any]:
        # sent to worker processes (sweeps): the compiled laws and the cached model hold lambdified
        # functions, which do not pickle; a worker rebuilds them on first use
        state = dict(self.__dict__)
        state["_laws"], state["_default"] = {}, None
        return state


def _substitute_model(fields: Mapping[str, Any], subs: dict[sp.Symbol, sp.Expr],
                      laws: dict[sp.Expr, FrictionLaw]) -> CrawlerModel:
    """The CrawlerModel of parsed ``fields`` with the parameter values ``subs`` substituted.

    ``laws`` caches FrictionLaw objects by expression, so equal laws stay one object (compiled once,
    grouped in one vectorised call) within a model and across the models of a family.
    """
    if subs:
        put = lambda e, where: _checked(e.xreplace(subs), where)  # noqa: E731
    else:
        put = lambda e, where: e  # noqa: E731
    masses = tuple(put(m, f"masses[{i}]") for i, m in enumerate(fields["masses"]))
    stiffness = fields["stiffness"]
    stiffness = (sp.ImmutableMatrix(stiffness.applyfunc(lambda e: put(e, "stiffness")))
                 if isinstance(stiffness, sp.MatrixBase) else put(stiffness, "stiffness"))
    rest = fields["rest_lengths"]
    if isinstance(rest, ExpressionList):
        fams = tuple(dataclasses.replace(f, template=put(f.template, "rest_lengths")) for f in rest.families)
        rest = ExpressionList(len(rest), fams, {i: put(e, f"rest_lengths[{i}]") for i, e in rest.singles.items()})
    else:
        rest = tuple(put(e, f"rest_lengths[{i}]") for i, e in enumerate(rest))
    template = fields["rest_length_template"]
    if len(laws) > 64:  # a long sweep of a parameterised law: keep the cache small
        laws.clear()
    friction = []
    for i, law in enumerate(fields["friction"]):
        expr = put(law, f"friction[{i}]")
        if expr not in laws:
            laws[expr] = FrictionLaw(expr)
        friction.append(laws[expr])
    initial = fields["initial"]
    if initial is not None:
        initial = InitialState(x=tuple(float(put(e, f"initial.x[{i}]")) for i, e in enumerate(initial[0])),
                               v=tuple(float(put(e, f"initial.v[{i}]")) for i, e in enumerate(initial[1])))
    return CrawlerModel(name=fields["name"], period=put(fields["period"], "period"), masses=masses,
                        stiffness=stiffness, friction=tuple(friction), rest_lengths=rest,
                        rest_length_template=None if template is None else put(template, "rest_lengths"),
                        initial=initial, description=fields["description"])


def _checked(expr: sp.Expr, where: str) -> sp.Expr:
    """Refuse a substituted expression that became infinite, undefined or complex (``1/(A-5)`` at A = 5),
    or that grew past the limits a file's own text must keep (``v**n`` at n = 1000 through --set): the
    same measure as at parse time, so a parameter cannot smuggle in what the text may not say."""
    measure_expression(expr, where=where)
    if expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise ExpressionError(f"{where} = {expr}: infinite or undefined at these parameter values",
                              fix="choose parameter values where every expression is finite")
    if expr.has(sp.I):
        raise ExpressionError(f"{where} = {expr}: complex at these parameter values; model quantities are real",
                              fix="choose parameter values where every expression is real")
    return expr


def _stiffness(raw: Any, n: int, params: Mapping[str, sp.Symbol]) -> sp.Expr | sp.ImmutableMatrix:
    if isinstance(raw, list):
        # the shape is checked before any entry is parsed: a file may hold 10^6 of them
        wrong_size = f"stiffness is {len(raw)}x{len(raw)} for {n} blocks: A_sh must be {n - 1}x{n - 1} (hyp:A5)"
        if raw and all(isinstance(r, list) for r in raw):
            lengths = [len(r) for r in raw]
            if len(set(lengths)) != 1 or len(raw) != lengths[0]:
                shown = lengths if len(lengths) <= 8 else [*lengths[:8], "..."]
                raise ModelError(f"stiffness has rows of lengths {shown}: A_sh must be a square "
                                 f"{n - 1}x{n - 1} matrix (hyp:A5)")
            if len(raw) != n - 1:
                raise ModelError(wrong_size)
            rows = [[parse_constant(e, where=f"stiffness[{i}][{j}]", parameters=params) for j, e in enumerate(r)] for i, r in enumerate(raw)]
            return sp.ImmutableMatrix(rows)
        if raw and not any(isinstance(r, list) for r in raw):
            if len(raw) != n - 1:
                raise ModelError(wrong_size)
            # a flat list: the link constants k_1..k_{n-1}, A_sh = diag(k)
            ks = [parse_constant(e, where=f"stiffness[{i}]", parameters=params) for i, e in enumerate(raw)]
            return sp.ImmutableMatrix(sp.diag(*ks))
        raise ModelError(f"stiffness = {show(raw)}: give a number k, a list of n-1 link constants, or a list of rows (hyp:A5)")
    return parse_constant(raw, where="stiffness", parameters=params)


def _rest_lengths(raw: Any, n: int, params: Mapping[str, sp.Symbol]) -> tuple[tuple[sp.Expr, ...], sp.Expr | None]:
    if isinstance(raw, str):
        # one template for every link, in t, i (the link index 1..n-1) and n
        return (), parse_expression(raw, variables=("t", "i", "n"), where="rest_lengths", parameters=params)
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"rest_lengths = {show(raw)}: must be a list of n-1 expressions in t (hyp:A5)")
    if len(raw) != n - 1:  # before parsing: a file may hold 10^5 of them
        raise ModelError(f"rest_lengths has {len(raw)} entries for {n} blocks: give n-1 = {n - 1} expressions in t "
                         "(hyp:A5)")
    # one template per family of entries equal up to their numbers (a generated per-link list)
    return parse_expression_list(raw, variables=("t",), where="rest_lengths", parameters=params), None


def _friction(raw: Any, n: int, params: Mapping[str, sp.Symbol]) -> tuple[sp.Expr, ...]:
    """The n friction laws as expressions in t, v and the parameters (FrictionLaw once substituted)."""
    if isinstance(raw, str):
        return (parse_expression(raw, variables=("t", "v"), where="friction", parameters=params),) * n
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"friction = {show(raw)}: give one expression in t, v for all blocks or a list of n (hyp:A1)")
    if len(raw) == 1:
        return (parse_expression(raw[0], variables=("t", "v"), where="friction[0]", parameters=params),) * n
    if len(raw) != n:
        raise ModelError(f"friction has {len(raw)} laws for {n} blocks: give n laws or one for all (hyp:A1)")
    return tuple(parse_expression(e, variables=("t", "v"), where=f"friction[{i}]", parameters=params)
                 for i, e in enumerate(raw))


def _initial(raw: Any, params: Mapping[str, sp.Symbol]) -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]] | None:
    """(x, v) of the optional initial state as constant expressions (floats once substituted)."""
    if raw is None:
        return None
    if not isinstance(raw, dict) or set(raw) - {"x", "v"} or not {"x", "v"} <= set(raw):
        raise ModelError(f"initial = {show(raw)}: must be a table with lists x and v")
    vals = {}
    for key in ("x", "v"):
        lst = raw[key]
        if not isinstance(lst, list):
            raise ModelError(f"initial.{key} = {show(lst)}: must be a list of n numbers")
        if len(lst) > MAX_BLOCKS:
            raise ModelError(f"initial.{key} has {len(lst)} entries: at most {MAX_BLOCKS} blocks are supported")
        vals[key] = tuple(parse_constant(e, where=f"initial.{key}[{i}]", parameters=params) for i, e in enumerate(lst))
    return vals["x"], vals["v"]
