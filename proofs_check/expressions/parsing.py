"""Parsing expression strings: :func:`parse_expression` (model files, cached by text), :func:`parse_constant`,
:func:`parse_statement` (the paper's formulas); parsed by :func:`ast.parse`, built by the whitelisting
builder, never ``eval``-ed, and measured against the limits.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Mapping

import sympy as sp

from proofs_check.errors import ExpressionError
from proofs_check.expressions.builder import VARIABLES, _Builder, _number
from proofs_check.expressions.limits import (
    MAX_DEPTH,
    MAX_EXPONENT,
    MAX_LENGTH,
    MAX_MAGNITUDE,
    _paren_depth,
    _short,
    measure_expression,
    show,
)


def parse_expression(text: object, *, variables: Iterable[str] = ("t", "v"), where: str = "expression",
                     parameters: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    """Parse a whitelisted arithmetic expression into a sympy expression.

    Parameters
    ----------
    text:
        the expression, e.g. ``"(2 + sin(2*pi*t))*v"``; an int or float is accepted as a constant.
    variables:
        the variable names allowed here (a subset of ``t``, ``v``, ``i``, ``n``); constants use ``()``.
    where:
        the field the text came from, e.g. ``"friction[0]"``, named in every error.
    parameters:
        a model file's ``[parameters]`` names and their symbols (validated by the caller not to
        shadow a variable, function or constant); the caller substitutes their values.

    Raises
    ------
    ExpressionError
        naming the field, the offending token and the rule.
    """
    allowed = tuple(variables)
    assert set(allowed) <= set(VARIABLES), allowed
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise ExpressionError(f"{where} = {show(text)}: must be a number or an expression string")
    if isinstance(text, (int, float)):
        return _number(text, where)
    params = dict(parameters or {})
    key = (text, allowed, tuple(params.items()))
    if key in _PARSED:  # equal texts are parsed once (only successes are kept, so errors name their field)
        return _PARSED[key]
    expr = _parse_text(text, allowed, where, params)
    if len(_PARSED) < PARSE_CACHE_SIZE:
        _PARSED[key] = expr
    return expr


#: parsed expressions kept by (text, allowed variables): generated model files repeat the same law
#: or rest length thousands of times, and sympy's construction costs ~1-20 ms per expression
PARSE_CACHE_SIZE = 8192
_PARSED: dict[tuple[str, tuple[str, ...], tuple], sp.Expr] = {}


def _parse_text(text: str, allowed: tuple[str, ...], where: str,
                parameters: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    text = text.lstrip("\ufeff")  # a byte-order mark pasted from an editor is not part of the formula
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"{where}: expression of {len(text)} characters exceeds the limit of {MAX_LENGTH}")
    if not text.strip():
        raise ExpressionError(f"{where} = {text!r}: empty expression")
    depth = _paren_depth(text)
    if depth > MAX_DEPTH:
        raise ExpressionError(f"{where}: parentheses nested {depth} deep exceed the limit of {MAX_DEPTH}")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        hint = " (use ** for powers)" if "^" in text else ""
        raise ExpressionError(f"{where} = {_short(text)}: not a valid expression{hint}") from exc
    return _build_checked(tree.body, allowed, where, text, parameters)


def _build_checked(body: ast.AST, allowed: tuple[str, ...], where: str, text: str,
                   symbols: Mapping[str, sp.Expr] | None = None) -> sp.Expr:
    """Build the sympy expression of a parsed tree and apply every limit to the result."""
    builder = _Builder(allowed, where, text, symbols)
    try:
        expr = builder.build(body, 0)
    except (RecursionError, MemoryError, OverflowError, ValueError, ZeroDivisionError) as exc:
        # sympy's automatic evaluation of a hostile constant (a huge integer power, an overflowing
        # float conversion) is refused like any other over-limit input, not shown as a traceback
        raise ExpressionError(f"{where} = {_short(text)}: too large to evaluate ({type(exc).__name__})",
                              fix=f"keep constants below {float(MAX_MAGNITUDE):g} and exponents below "
                              f"{MAX_EXPONENT}") from None
    measure_expression(expr, where=where, text=text)
    if expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise ExpressionError(f"{where} = {_short(text)}: evaluates to an infinite or undefined value")
    if expr.has(sp.I):
        # sqrt(-1), (-8)**0.5, ...: forces, masses and lengths are real (Section 2)
        raise ExpressionError(f"{where} = {_short(text)}: evaluates to a complex value; model quantities are real")
    return expr


def parse_statement(text: str, symbols: Mapping[str, sp.Expr], *, where: str) -> sp.Expr:
    """Parse a formula of the paper (a part of a claim's statement) in the model files' syntax.

    ``symbols`` maps each name the formula may use (e.g. ``j``, ``n``, ``k``, ``C_f``) to its sympy
    symbol; the whitelist of functions and constants is the model files'. Used for the printed and
    corrected statements of :mod:`proofs_check.paper` and for a user's ``--with`` file.

    Raises
    ------
    ExpressionError
        naming ``where``, the offending token and the rule.
    """
    if not isinstance(text, str) or not text.strip():
        raise ExpressionError(f"{where} = {text!r}: must be a non-empty expression string")
    # one rule for a statement and a model file: length, nesting, the checked build and its measure
    return _parse_text(text, (), where, symbols)


def parse_constant(text: object, *, where: str, parameters: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    """Parse a constant (a number or an expression without variables, e.g. ``"2*pi"``, or in ``parameters``)."""
    return parse_expression(text, variables=(), where=where, parameters=parameters)
