"""The size limits of the expression language, measured after sympy's folding, and safe display of raw input.

Every parsed expression must stay below MAX_LENGTH characters, MAX_DEPTH nesting, MAX_NODES tree
nodes, MAX_DEGREE polynomial degree, MAX_CONSTANT_DIGITS digits and MAX_MAGNITUDE in size;
:func:`measure_expression` checks a built expression without expanding it.
"""

from __future__ import annotations

import reprlib

import sympy as sp

from proofs_check.errors import ExpressionError

#: longest accepted expression: far above any friction law, far below anything that strains the parser
MAX_LENGTH = 2000
#: deepest accepted nesting of parentheses/operators; Python's parser itself recurses on depth
MAX_DEPTH = 60
#: largest numeric literal, and largest intermediate constant, accepted (keeps ``9**9**9`` out)
MAX_MAGNITUDE = sp.Float(1e300)
#: largest exponent of a numeric power
MAX_EXPONENT = 100
#: largest polynomial degree in the variables, measured AFTER sympy's automatic folding, which turns
#: ``((1+t)**100)**100`` into ``(1+t)**10000`` and ``v*v*...*v`` into ``v**901`` although every
#: literal exponent is small; ``expand`` of a degree-d power has O(d) terms (O(d^k) in k variables),
#: so 100 keeps every later expand/simplify/lambdify cheap while being far above any friction law
#: or rest length in the literature (cubic, quintic)
MAX_DEGREE = 100
#: largest number of nodes of the folded expression tree: a 2000-character text gives at most ~1000;
#: folding may distribute a power over a product, so allow some growth, not unbounded growth
MAX_NODES = 2000
#: most digits of the numerator or denominator of an exact rational constant (``1e-300`` becomes
#: 1/10**300); more only slows every later exact computation
MAX_CONSTANT_DIGITS = 320
#: short, safe display of raw input in messages: a nested list 10^5 deep or a 5000-digit integer
#: must neither recurse nor hit Python's int-to-str limit
_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxstring, _REPR.maxother = 3, 6, 4, 60, 60
_REPR.maxlong = 40


def show(value: object) -> str:
    """A short repr of raw input for messages (bounded length and depth, never raises)."""
    try:
        return _REPR.repr(value)
    except (ValueError, RecursionError, MemoryError):  # pragma: no cover - reprlib bounds both
        return f"<{type(value).__name__}>"


def measure_expression(expr: sp.Expr, *, where: str, text: str = "") -> None:
    """Refuse an expression past the size limits, measured after sympy's folding.

    Checks the polynomial degree in the variables (:data:`MAX_DEGREE`), the number of tree nodes
    (:data:`MAX_NODES`), the nesting depth (:data:`MAX_DEPTH`) and the size of exact constants
    (:data:`MAX_CONSTANT_DIGITS`, :data:`MAX_MAGNITUDE`). Linear in the size of the tree and does no
    expansion, so it runs before any ``expand``/``simplify``/``lambdify``.

    Raises
    ------
    ExpressionError
        naming ``where``, the measure and the limit.
    """
    label = f"{where} = {_short(text)}" if text else where
    nodes = 0
    # an explicit stack: a hostile tree must not exhaust the Python stack while it is measured
    stack: list[tuple[sp.Basic, int]] = [(expr, 1)]
    while stack:
        node, depth = stack.pop()
        nodes += 1
        if nodes > MAX_NODES:
            raise ExpressionError(f"{label}: more than {MAX_NODES} terms and operations after simplification",
                                  fix="write a shorter expression")
        if depth > MAX_DEPTH:
            raise ExpressionError(f"{label}: nested deeper than {MAX_DEPTH}", fix="write a flatter expression")
        if node.is_Rational and not node.is_Integer:
            _check_digits(node.p, label)
            _check_digits(node.q, label)
        elif node.is_Integer:
            _check_digits(node.p, label)
        stack.extend((a, depth + 1) for a in node.args)
    degree = _degree(expr)
    if degree > MAX_DEGREE:
        raise ExpressionError(f"{label}: polynomial degree {degree} in the variables exceeds the limit of "
                              f"{MAX_DEGREE} (after folding powers of powers and repeated factors)",
                              fix=f"use powers of degree at most {MAX_DEGREE}")


def _check_digits(value: int, label: str) -> None:
    # bit_length, not str(): converting a 5000-digit integer to text is itself refused by Python
    if abs(value).bit_length() > MAX_CONSTANT_DIGITS * 3.33:
        raise ExpressionError(f"{label}: an exact constant with more than {MAX_CONSTANT_DIGITS} digits",
                              fix=f"keep constants between 1e-300 and {float(MAX_MAGNITUDE):g}")


def _degree(expr: sp.Basic) -> int:
    """An upper bound of the largest polynomial degree in the free symbols of any subexpression.

    deg(Add) = max, deg(Mul) = sum, deg(b**k) = |k| deg(b) for a numeric k, and a function's
    argument is measured on its own (sin(t**200) has degree 200 inside). Iterative (post-order).
    """
    outer: dict[int, int] = {}
    worst = 0
    stack: list[tuple[sp.Basic, bool]] = [(expr, False)]
    while stack:
        node, done = stack.pop()
        if not done:
            stack.append((node, True))
            stack.extend((a, False) for a in node.args)
            continue
        if node.is_Symbol:
            d = 1
        elif not node.args or not node.free_symbols:
            d = 0
        elif node.is_Add:
            d = max(outer[id(a)] for a in node.args)
        elif node.is_Mul:
            d = sum(outer[id(a)] for a in node.args)
        elif node.is_Pow and node.exp.is_Number:
            base = outer[id(node.base)]
            d = int(sp.ceiling(abs(node.exp) * base)) if base else 0
        else:  # a function, or a power with a symbolic exponent: its arguments were measured already
            d = 0
        outer[id(node)] = d
        worst = max(worst, d)
    return worst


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
