"""Model files: a TOML format written by hand, validated field by field, never executed.

Every expression goes through :mod:`proofs_check.expressions` (a whitelist parser); numbers may be
given as numbers or constant expressions such as ``"2*pi"``. Errors name the file, the field, the
value and the rule.
"""

from __future__ import annotations

import os
import stat
import tomllib
from pathlib import Path
from typing import Any

import sympy as sp

from proofs_check.errors import ExpressionError, ModelError
from proofs_check.expressions import parse_constant, parse_expression, parse_expression_list, show
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel, InitialState
from proofs_check.examples import BUILTIN_MODELS

#: largest model file read (a hand-written model is a few hundred bytes; a generated 100,000-block
#: one with an explicit per-link list of rest lengths ~5 MB)
MAX_FILE_BYTES = 16_000_000
#: largest chain accepted from a file: the harmonic-balance engine is O(n) in time and memory and
#: measured at n = 100,000 (benchmarks/bench_cycle.py)
MAX_BLOCKS = 200_000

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
        return model_from_dict(data, default_name=path.stem)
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
    """Build and validate a model from the parsed TOML table."""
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
    masses = tuple(parse_constant(m, where=f"masses[{i}]") for i, m in enumerate(masses_raw))
    n = len(masses)
    period = parse_constant(data["period"], where="period")
    stiffness = _stiffness(data["stiffness"], n)
    rest, template = _rest_lengths(data["rest_lengths"], n)
    friction = _friction(data["friction"], n)
    initial = _initial(data.get("initial"))
    description = data.get("description", "")
    if not isinstance(description, str):
        raise ModelError(f"description = {show(description)}: must be a string")
    return CrawlerModel(name=name, period=period, masses=masses, stiffness=stiffness, friction=friction,
                        rest_lengths=rest, rest_length_template=template, initial=initial,
                        description=description)


def _stiffness(raw: Any, n: int) -> sp.Expr | sp.ImmutableMatrix:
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
            rows = [[parse_constant(e, where=f"stiffness[{i}][{j}]") for j, e in enumerate(r)] for i, r in enumerate(raw)]
            return sp.ImmutableMatrix(rows)
        if raw and not any(isinstance(r, list) for r in raw):
            if len(raw) != n - 1:
                raise ModelError(wrong_size)
            # a flat list: the link constants k_1..k_{n-1}, A_sh = diag(k)
            ks = [parse_constant(e, where=f"stiffness[{i}]") for i, e in enumerate(raw)]
            return sp.ImmutableMatrix(sp.diag(*ks))
        raise ModelError(f"stiffness = {show(raw)}: give a number k, a list of n-1 link constants, or a list of rows (hyp:A5)")
    return parse_constant(raw, where="stiffness")


def _rest_lengths(raw: Any, n: int) -> tuple[tuple[sp.Expr, ...], sp.Expr | None]:
    if isinstance(raw, str):
        # one template for every link, in t, i (the link index 1..n-1) and n
        return (), parse_expression(raw, variables=("t", "i", "n"), where="rest_lengths")
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"rest_lengths = {show(raw)}: must be a list of n-1 expressions in t (hyp:A5)")
    if len(raw) != n - 1:  # before parsing: a file may hold 10^5 of them
        raise ModelError(f"rest_lengths has {len(raw)} entries for {n} blocks: give n-1 = {n - 1} expressions in t "
                         "(hyp:A5)")
    # one template per family of entries equal up to their numbers (a generated per-link list)
    return parse_expression_list(raw, variables=("t",), where="rest_lengths"), None


def _friction(raw: Any, n: int) -> tuple[FrictionLaw, ...]:
    if isinstance(raw, str):
        law = FrictionLaw(parse_expression(raw, variables=("t", "v"), where="friction"))
        return (law,) * n
    if not isinstance(raw, list) or not raw:
        raise ModelError(f"friction = {show(raw)}: give one expression in t, v for all blocks or a list of n (hyp:A1)")
    if len(raw) == 1:
        return (FrictionLaw(parse_expression(raw[0], variables=("t", "v"), where="friction[0]")),) * n
    if len(raw) != n:
        raise ModelError(f"friction has {len(raw)} laws for {n} blocks: give n laws or one for all (hyp:A1)")
    return tuple(FrictionLaw(parse_expression(e, variables=("t", "v"), where=f"friction[{i}]")) for i, e in enumerate(raw))


def _initial(raw: Any) -> InitialState | None:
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
        vals[key] = tuple(float(parse_constant(e, where=f"initial.{key}[{i}]")) for i, e in enumerate(lst))
    return InitialState(x=vals["x"], v=vals["v"])
