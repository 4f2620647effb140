"""The whitelist of the expression language and the builder of sympy expressions from a syntax tree.

:class:`_Builder` walks a tree from :func:`ast.parse`, accepts only whitelisted nodes (numbers, the
allowed VARIABLES, FUNCTIONS and CONSTANTS, + - * / **), names every other construct in words
(``_NOT_IN_LANGUAGE``), and refuses, as it builds, powers and constants that sympy's folding pushes
past the limits. Nothing is evaluated from the text.
"""

from __future__ import annotations

import ast
from collections.abc import Mapping

import sympy as sp

from proofs_check.errors import ExpressionError
from proofs_check.expressions.limits import (
    MAX_CONSTANT_DIGITS,
    MAX_DEGREE,
    MAX_DEPTH,
    MAX_EXPONENT,
    MAX_MAGNITUDE,
    _short,
    show,
)
from proofs_check.symbols import I_SYM, N_SYM, T, V

#: operators and constructs of Python that are not part of the expression language, in words
_NOT_IN_LANGUAGE: dict[type, str] = {
    ast.MatMult: "'@' (matrix product)", ast.FloorDiv: "'//' (floor division)", ast.Mod: "'%' (modulo)",
    ast.BitXor: "'^' (use ** for powers)", ast.BitAnd: "'&' (bitwise and)", ast.BitOr: "'|' (bitwise or)",
    ast.LShift: "'<<' (shift)", ast.RShift: "'>>' (shift)", ast.Invert: "'~' (bitwise not)",
    ast.Not: "'not'", ast.Compare: "a comparison", ast.BoolOp: "'and'/'or'", ast.IfExp: "'if ... else'",
    ast.Lambda: "a lambda", ast.Attribute: "an attribute access ('.')", ast.Subscript: "a subscript ('[...]')",
    ast.Tuple: "a tuple (',')", ast.List: "a list", ast.Dict: "a dictionary", ast.Set: "a set",
    ast.ListComp: "a comprehension", ast.SetComp: "a comprehension", ast.DictComp: "a comprehension",
    ast.GeneratorExp: "a generator", ast.JoinedStr: "an f-string", ast.NamedExpr: "':=' (assignment)",
    ast.Starred: "'*' unpacking", ast.Await: "'await'", ast.Yield: "'yield'", ast.YieldFrom: "'yield'",
    ast.Slice: "a slice",
}


VARIABLES: dict[str, sp.Symbol] = {"t": T, "v": V, "i": I_SYM, "n": N_SYM}

FUNCTIONS: dict[str, tuple[object, int]] = {
    "sin": (sp.sin, 1), "cos": (sp.cos, 1), "tan": (sp.tan, 1), "exp": (sp.exp, 1),
    "log": (sp.log, 1), "sqrt": (sp.sqrt, 1), "atan": (sp.atan, 1), "tanh": (sp.tanh, 1),
    "sinh": (sp.sinh, 1), "cosh": (sp.cosh, 1), "abs": (sp.Abs, 1), "sign": (sp.sign, 1),
}
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi, "E": sp.E}

_BINARY = {ast.Add: sp.Add, ast.Sub: None, ast.Mult: sp.Mul, ast.Div: None, ast.Pow: sp.Pow}


def _number(value: int | float, where: str) -> sp.Expr:
    if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
        raise ExpressionError(f"{where} = {value!r}: must be a finite number")
    if isinstance(value, int) and abs(value).bit_length() > 1100:  # > ~1e331: no str(), no sympify
        raise ExpressionError(f"{where} = an integer of about {int(abs(value).bit_length() * 0.30103)} digits: "
                              f"magnitude exceeds {float(MAX_MAGNITUDE):g}")
    if abs(value) > MAX_MAGNITUDE:
        raise ExpressionError(f"{where} = {show(value)}: magnitude exceeds {float(MAX_MAGNITUDE):g}")
    # floats become exact rationals of their decimal form, so 0.5 is 1/2 in symbolic checks
    return sp.Integer(value) if isinstance(value, int) else sp.nsimplify(sp.Float(repr(value)), rational=True)


class _Builder:
    """Walks a syntax tree, accepting only whitelisted nodes, and builds the sympy expression."""

    def __init__(self, allowed: tuple[str, ...], where: str, text: str,
                 symbols: Mapping[str, sp.Expr] | None = None) -> None:
        self.allowed = allowed
        self.symbols = dict(symbols or {})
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
        construct = node.op if isinstance(node, (ast.BinOp, ast.UnaryOp)) else node
        words = _NOT_IN_LANGUAGE.get(type(construct))
        if words is not None:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: {words} is not part of the expression "
                                  "language")
        raise self.fail(f"the construct {type(node).__name__}")

    def name(self, name: str) -> sp.Expr:
        if name in self.symbols:  # a statement's own symbols (parse_statement) take precedence
            return self.symbols[name]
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
            if left.is_Rational and right.is_Integer and left not in (0, 1, -1):
                # measured before it is computed: ((1/7)**100)**100)**100 would be an exact rational of
                # 10^8 * log10(7) digits (minutes of CPU), refused at the step that would make it
                bits = max(abs(left.p).bit_length(), abs(left.q).bit_length()) * abs(int(right))
                if bits > MAX_CONSTANT_DIGITS * 3.33:
                    raise ExpressionError(f"{self.where} = {_short(self.text)}: the power {_short(str(left), 40)}"
                                          f"**{right} is an exact constant of about {int(bits * 0.30103)} digits, "
                                          f"over the limit of {MAX_CONSTANT_DIGITS}",
                                          fix=f"keep exact constants below {MAX_CONSTANT_DIGITS} digits")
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
        self.check_folded(out)
        return out

    def check_folded(self, out: sp.Expr) -> None:
        """Refuse, as it is built, a power that sympy's folding pushed past the limits.

        ``(x**a)**b`` folds to ``x**(a b)`` and ``x**a * x`` to ``x**(a+1)``, and a power of a product
        distributes over its factors; so the new powers are ``out`` or its direct arguments. Checking
        at every step keeps ``(((1+t)**100)**100)**100`` from ever reaching exponent 10^6.
        """
        for node in (out, *out.args):
            if node.is_Pow and node.exp.is_Number:
                if node.base.free_symbols and abs(node.exp) > MAX_DEGREE:
                    raise ExpressionError(f"{self.where} = {_short(self.text)}: the power {_short(str(node), 40)} "
                                          f"has degree {node.exp} after folding, over the limit of {MAX_DEGREE}",
                                          fix=f"use powers of degree at most {MAX_DEGREE}")
        if not out.free_symbols and not out.is_Number:
            self.check_constant(out)

    def check_constant(self, value: sp.Expr) -> None:
        """Refuse a constant subexpression (``exp(1000)``, ``E**10000``) whose value exceeds the limit.

        Evaluated with 15 digits by mpmath, whose exponents are unbounded integers, so ``exp(10**299)``
        is measured (about 10**(4.3e298)) without overflowing; every argument has passed this test,
        so the evaluation is of a bounded input.
        """
        if value.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            raise ExpressionError(f"{self.where} = {_short(self.text)}: evaluates to an infinite or undefined value")
        try:
            num = sp.N(value, 15)
            big = bool(abs(num) > MAX_MAGNITUDE) if num.is_number else False
        except (OverflowError, ValueError, RecursionError, MemoryError, TypeError):
            big = True
        if big:
            raise ExpressionError(f"{self.where} = {_short(self.text)}: the constant {_short(str(value), 40)} "
                                  f"exceeds {float(MAX_MAGNITUDE):g}",
                                  fix=f"keep constants below {float(MAX_MAGNITUDE):g}")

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
        out = func(*args)  # type: ignore[operator]
        if not out.free_symbols and not out.is_Number:
            self.check_constant(out)
        return out
