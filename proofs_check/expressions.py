"""Safe parsing of the expression strings in model files: parsed, never ``eval``-ed.

The text is parsed by :func:`ast.parse` into a syntax tree, every node is checked against a
whitelist, and the sympy expression is built node by node from the whitelisted constructors. Nothing
from the file is ever handed to ``eval``, ``exec``, ``sympify`` or ``parse_expr``, so a model file
cannot run code: names, attributes, subscripts, strings, lambdas, comprehensions and keyword
arguments are rejected before anything is evaluated.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable

import sympy as sp

from proofs_check.errors import ExpressionError
from proofs_check.symbols import I_SYM, N_SYM, T, V

#: longest accepted expression: far above any friction law, far below anything that strains the parser
MAX_LENGTH = 2000
#: deepest accepted nesting of parentheses/operators; Python's parser itself recurses on depth
MAX_DEPTH = 60
#: largest numeric literal, and largest intermediate constant, accepted (keeps ``9**9**9`` out)
MAX_MAGNITUDE = sp.Float(1e300)
#: largest exponent of a numeric power
MAX_EXPONENT = 100

VARIABLES: dict[str, sp.Symbol] = {"t": T, "v": V, "i": I_SYM, "n": N_SYM}

FUNCTIONS: dict[str, tuple[object, int]] = {
    "sin": (sp.sin, 1), "cos": (sp.cos, 1), "tan": (sp.tan, 1), "exp": (sp.exp, 1),
    "log": (sp.log, 1), "sqrt": (sp.sqrt, 1), "atan": (sp.atan, 1), "tanh": (sp.tanh, 1),
    "sinh": (sp.sinh, 1), "cosh": (sp.cosh, 1), "abs": (sp.Abs, 1), "sign": (sp.sign, 1),
}
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi, "E": sp.E}

_BINARY = {ast.Add: sp.Add, ast.Sub: None, ast.Mult: sp.Mul, ast.Div: None, ast.Pow: sp.Pow}


def parse_expression(text: object, *, variables: Iterable[str] = ("t", "v"), where: str = "expression") -> sp.Expr:
    """Parse a whitelisted arithmetic expression into a sympy expression.

    Parameters
    ----------
    text:
        the expression, e.g. ``"(2 + sin(2*pi*t))*v"``; an int or float is accepted as a constant.
    variables:
        the variable names allowed here (a subset of ``t``, ``v``, ``i``, ``n``); constants use ``()``.
    where:
        the field the text came from, e.g. ``"friction[0]"``, named in every error.

    Raises
    ------
    ExpressionError
        naming the field, the offending token and the rule.
    """
    allowed = tuple(variables)
    assert set(allowed) <= set(VARIABLES), allowed
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise ExpressionError(f"{where} = {text!r}: must be a number or an expression string")
    if isinstance(text, (int, float)):
        return _number(text, where)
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
    builder = _Builder(allowed, where, text)
    expr = builder.build(tree.body, 0)
    if expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise ExpressionError(f"{where} = {_short(text)}: evaluates to an infinite or undefined value")
    if expr.has(sp.I):
        # sqrt(-1), (-8)**0.5, ...: forces, masses and lengths are real (Section 2)
        raise ExpressionError(f"{where} = {_short(text)}: evaluates to a complex value; model quantities are real")
    return expr


def parse_constant(text: object, *, where: str) -> sp.Expr:
    """Parse a constant (a number or an expression without variables, e.g. ``"2*pi"``)."""
    return parse_expression(text, variables=(), where=where)


def _short(text: str, limit: int = 60) -> str:
    return repr(text if len(text) <= limit else text[:limit] + "...")


def _paren_depth(text: str) -> int:
    depth = deepest = 0
    for ch in text:
        if ch in "([{":
            depth += 1
            deepest = max(deepest, depth)
        elif ch in ")]}":
            depth -= 1
    return deepest


def _number(value: int | float, where: str) -> sp.Expr:
    if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
        raise ExpressionError(f"{where} = {value!r}: must be a finite number")
    if abs(value) > MAX_MAGNITUDE:
        raise ExpressionError(f"{where} = {value!r}: magnitude exceeds {float(MAX_MAGNITUDE):g}")
    # floats become exact rationals of their decimal form, so 0.5 is 1/2 in symbolic checks
    return sp.Integer(value) if isinstance(value, int) else sp.nsimplify(sp.Float(repr(value)), rational=True)


class _Builder:
    """Walks a syntax tree, accepting only whitelisted nodes, and builds the sympy expression."""

    def __init__(self, allowed: tuple[str, ...], where: str, text: str) -> None:
        self.allowed = allowed
        self.where = where
        self.text = text

    def fail(self, what: str) -> ExpressionError:
        return ExpressionError(f"{self.where} = {_short(self.text)}: {what} is not allowed")

    def build(self, node: ast.AST, depth: int) -> sp.Expr:
        if depth > MAX_DEPTH:
            raise ExpressionError(f"{self.where}: expression nested deeper than {MAX_DEPTH}")
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise self.fail(f"the literal {node.value!r}")
            return _number(node.value, self.where)
        if isinstance(node, ast.Name):
            return self.name(node.id)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
            operand = self.build(node.operand, depth + 1)
            return -operand if isinstance(node.op, ast.USub) else operand
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            # a flat chain a + b - c + ... is a left spine as deep as it is long: walk the spine in a
            # loop, so a 100-term Fourier series is not "nested 100 deep" (and cannot exhaust the
            # Python stack); only genuine nesting (parentheses, right operands) counts as depth
            spine = []
            while isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
                spine.append(node)
                node = node.left
            value = self.build(node, depth + 1)
            for op_node in reversed(spine):
                right = self.build(op_node.right, depth + 1)
                value = self.binary(op_node.op, value, right)
            return value
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitXor):
            raise self.fail("'^' (use ** for powers)")
        raise self.fail(f"the construct {type(node).__name__}")

    def name(self, name: str) -> sp.Expr:
        if name in CONSTANTS:
            return CONSTANTS[name]
        if name in self.allowed:
            return VARIABLES[name]
        if name in VARIABLES:
            vars_ = ", ".join(self.allowed) or "none (a constant is expected)"
            raise ExpressionError(f"{self.where} = {_short(self.text)}: the variable '{name}' is not allowed "
                                  f"here (allowed variables: {vars_})")
        raise self.fail(f"the name '{name}'")

    def binary(self, op: ast.operator, left: sp.Expr, right: sp.Expr) -> sp.Expr:
        if isinstance(op, ast.Pow) and right.is_Number:
            if abs(right) > MAX_EXPONENT:
                raise ExpressionError(f"{self.where} = {_short(self.text)}: exponent {right} exceeds {MAX_EXPONENT}")
            if left.is_Number and left.is_zero and right.is_negative:
                raise ExpressionError(f"{self.where} = {_short(self.text)}: division by zero")
            if left.is_Number and left.is_negative and not right.is_integer:
                # sympy keeps (-8)**(1/3) as the complex principal root 2 (-1)**(1/3)
                raise ExpressionError(f"{self.where} = {_short(self.text)}: a negative number to a fractional "
                                      "power is complex")
        if isinstance(op, ast.Div) and right.is_zero:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: division by zero")
        if isinstance(op, ast.Add):
            out = left + right
        elif isinstance(op, ast.Sub):
            out = left - right
        elif isinstance(op, ast.Mult):
            out = left * right
        elif isinstance(op, ast.Div):
            out = left / right
        else:
            out = left ** right
        if out.is_Number and abs(out) > MAX_MAGNITUDE:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: a constant exceeds {float(MAX_MAGNITUDE):g}")
        return out

    def call(self, node: ast.Call, depth: int) -> sp.Expr:
        if not isinstance(node.func, ast.Name):
            raise self.fail("calling anything but a function name")
        name = node.func.id
        if name not in FUNCTIONS:
            raise self.fail(f"the function '{name}'")
        if node.keywords:
            raise self.fail("a keyword argument")
        func, arity = FUNCTIONS[name]
        if len(node.args) != arity or any(isinstance(a, ast.Starred) for a in node.args):
            raise ExpressionError(f"{self.where} = {_short(self.text)}: {name} takes {arity} argument(s)")
        args = [self.build(a, depth + 1) for a in node.args]
        if name in ("log",) and args[0].is_Number and not args[0].is_positive:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: log of a non-positive number")
        if name == "sqrt" and args[0].is_Number and args[0].is_negative:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: sqrt of a negative number")
        return func(*args)  # type: ignore[operator]
