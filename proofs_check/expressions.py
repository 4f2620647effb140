"""Safe parsing of the expression strings in model files: parsed, never ``eval``-ed.

The text is parsed by :func:`ast.parse` into a syntax tree, every node is checked against a
whitelist, and the sympy expression is built node by node from the whitelisted constructors. Nothing
from the file is ever handed to ``eval``, ``exec``, ``sympify`` or ``parse_expr``, so a model file
cannot run code: names, attributes, subscripts, strings, lambdas, comprehensions and keyword
arguments are rejected before anything is evaluated.
"""

from __future__ import annotations

import ast
import reprlib
from collections.abc import Iterable, Mapping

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
        raise ExpressionError(f"{where} = {show(text)}: must be a number or an expression string")
    if isinstance(text, (int, float)):
        return _number(text, where)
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
    builder = _Builder(allowed, where, text)
    try:
        expr = builder.build(tree.body, 0)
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
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"{where}: expression of {len(text)} characters exceeds the limit of {MAX_LENGTH}")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        hint = " (use ** for powers)" if "^" in text else ""
        raise ExpressionError(f"{where} = {_short(text)}: not a valid expression{hint}") from exc
    return _Builder((), where, text, symbols).build(tree.body, 0)


def parse_constant(text: object, *, where: str) -> sp.Expr:
    """Parse a constant (a number or an expression without variables, e.g. ``"2*pi"``)."""
    return parse_expression(text, variables=(), where=where)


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
