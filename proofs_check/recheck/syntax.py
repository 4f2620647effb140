"""The witnesses' expression syntax, read without sympy: a bounded parse of ``+ - * / **``, integers,
decimal constants (a counterexample's value only), names and calls of named functions.

Python's own parser reads the text (``ast.parse(mode="eval")``); every node outside the grammar is refused,
so nothing in a witness is ever run. Sizes are bounded before any arithmetic: the text's length, the
number of nodes and the integer exponents.
"""

from __future__ import annotations

import ast
from fractions import Fraction

#: the longest expression text read (the engine caps what it writes at 20,000 characters)
MAX_TEXT = 200_000

#: the most nodes in one expression
MAX_NODES = 100_000

#: the largest integer exponent: x**e with |e| above it is refused before it is expanded
MAX_EXPONENT = 64

#: the functions a witness may call (the rest is refused: the engine names every other function)
FUNCTIONS = ("cos", "sin", "sqrt", "exp", "log", "Abs")

#: the constants (names that are not unknowns)
CONSTANTS = ("pi", "E", "I")


class Unsupported(ValueError):
    """The text is outside the syntax or the bounds (the witness is then "not rechecked", with this reason)."""


_ALLOWED = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Name, ast.Call, ast.Load, ast.Add, ast.Sub,
            ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd)


def parse(text: str, functions: tuple[str, ...] = FUNCTIONS) -> ast.expr:
    """The expression tree of ``text``, checked against the grammar (calls of ``functions`` only) and the
    bounds."""
    if not isinstance(text, str) or len(text) > MAX_TEXT:
        raise Unsupported(f"an expression of {len(text) if isinstance(text, str) else '?'} characters "
                          f"(at most {MAX_TEXT})")
    try:
        tree = ast.parse(text, mode="eval")
    except (SyntaxError, ValueError, RecursionError) as exc:
        raise Unsupported(f"not an expression: {exc}") from None
    count = 0
    for node in ast.walk(tree):
        count += 1
        if count > MAX_NODES:
            raise Unsupported(f"more than {MAX_NODES} nodes")
        if not isinstance(node, _ALLOWED):
            raise Unsupported(f"{type(node).__name__} is outside the witness syntax")
        if isinstance(node, ast.Constant) and (isinstance(node.value, bool)
                                               or not isinstance(node.value, (int, float))):
            raise Unsupported(f"the constant {node.value!r}")
        if isinstance(node, ast.Call):
            if (not isinstance(node.func, ast.Name) or node.func.id not in functions or len(node.args) != 1
                    or node.keywords):
                raise Unsupported(f"the call {ast.unparse(node)[:60]} (only {', '.join(functions)} of one argument)")
    return tree.body


def exponent(node: ast.expr) -> Fraction | None:
    """The exponent of a power as an exact rational (``3``, ``-2``, ``1/2``, ``-3/2``), or None."""
    sign = 1
    while isinstance(node, ast.UnaryOp):
        sign = -sign if isinstance(node.op, ast.USub) else sign
        node = node.operand
    if isinstance(node, ast.Constant) and isinstance(node.value, int):
        value = Fraction(sign * node.value)
    elif (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div) and isinstance(node.left, ast.Constant)
          and isinstance(node.right, ast.Constant) and isinstance(node.left.value, int)
          and isinstance(node.right.value, int) and node.right.value != 0):
        value = sign * Fraction(node.left.value, node.right.value)
    else:
        return None
    if abs(value) > MAX_EXPONENT:
        raise Unsupported(f"the exponent {value} (at most {MAX_EXPONENT} in size)")
    return value


def key(node: ast.expr) -> str:
    """The canonical text of a subexpression (how equal atoms are recognised)."""
    return ast.unparse(node)


def names(node: ast.expr) -> set[str]:
    """The unknowns of an expression (its names that are not constants)."""
    return {n.id for n in ast.walk(node) if isinstance(n, ast.Name) and n.id not in CONSTANTS
            and n.id not in FUNCTIONS}
