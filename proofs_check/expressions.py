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
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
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


# ---------------------------------------------------------------------------------------------------
# lists of expressions that differ only in their numbers (generated model files)


@dataclass(frozen=True, eq=False)
class ExpressionFamily:
    """Members of a list that are one expression up to their numeric literals.

    ``template`` is built by the safe parser from the members' shared tree with each literal
    replaced by a parameter symbol (``params``); ``values`` shape (members, params) holds each
    member's literals as floats and ``exact`` the same as exact rationals (the decimal value
    written, as :func:`parse_expression` reads a float). ``members`` are the positions in the list.
    """

    template: sp.Expr
    params: tuple[sp.Symbol, ...]
    values: np.ndarray
    exact: tuple[tuple[Fraction, ...], ...]
    members: np.ndarray

    def member(self, j: int) -> sp.Expr:
        """The j-th member (in family order) as a sympy expression (exact literals substituted)."""
        return self.template.xreplace({p: sp.Rational(v.numerator, v.denominator)
                                       for p, v in zip(self.params, self.exact[j])})

    def numeric(self, variables: tuple[sp.Symbol, ...]) -> Callable[..., np.ndarray]:
        """(variables...) -> values of every member, shape (members,) (one lambdified template)."""
        fn = sp.lambdify((*variables, *self.params), self.template, modules="numpy")
        cols = [self.values[:, k] for k in range(len(self.params))]
        shape = (len(self.members),)
        return lambda *x: np.broadcast_to(np.asarray(fn(*x, *cols), dtype=float), shape)


class ExpressionList(Sequence):
    """A list of parsed expressions, held as families (:class:`ExpressionFamily`) and single members.

    Behaves as the tuple of its sympy expressions (``len``, indexing, iteration, equality with a
    tuple); members of a family are built as sympy objects only when indexed, so a 10,000-link list
    is parsed in O(n) with a few sympy constructions, and evaluated by one call per family.
    """

    def __init__(self, size: int, families: tuple[ExpressionFamily, ...], singles: dict[int, sp.Expr]) -> None:
        self._size = size
        self.families = families
        self.singles = dict(singles)
        self._where: dict[int, tuple[int, int]] = {}
        for f, fam in enumerate(families):
            for j, i in enumerate(fam.members.tolist()):
                self._where[i] = (f, j)
        self._built: dict[int, sp.Expr] = {}
        assert len(self._where) + len(self.singles) == size

    def __len__(self) -> int:
        return self._size

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return tuple(self[k] for k in range(*i.indices(self._size)))
        if i < 0:
            i += self._size
        if not 0 <= i < self._size:
            raise IndexError(i)
        if i in self.singles:
            return self.singles[i]
        if i not in self._built:
            f, j = self._where[i]
            self._built[i] = self.families[f].member(j)
        return self._built[i]

    def _key(self) -> tuple:
        return (self._size, tuple((f.template, f.values.tobytes(), f.members.tobytes()) for f in self.families),
                tuple(sorted(self.singles.items(), key=lambda kv: kv[0])))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ExpressionList):
            return self._key() == other._key()
        if isinstance(other, tuple):
            return len(other) == self._size and all(a == b for a, b in zip(self, other))
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return f"ExpressionList({self._size} expressions, {len(self.families)} families)"

    def numeric(self, variables: tuple[sp.Symbol, ...]) -> Callable[..., np.ndarray]:
        """(variables...) -> all values, shape (len,): one call per family, one per single member."""
        fams = [(f.members, f.numeric(variables)) for f in self.families]
        singles = [(i, sp.lambdify(variables, e, modules="numpy")) for i, e in self.singles.items()]

        def evaluate(*x) -> np.ndarray:
            out = np.empty(self._size)
            for idx, fn in fams:
                out[idx] = fn(*x)
            for i, fn in singles:
                out[i] = float(fn(*x))
            return out

        return evaluate


#: a family is worth its template from this many members on (below, members are parsed one by one)
FAMILY_MIN_MEMBERS = 4


def parse_expression_list(texts: Sequence[object], *, variables: Iterable[str], where: str,
                          parameters: Mapping[str, sp.Symbol] | None = None) -> ExpressionList:
    """Parse ``texts`` (``where[i]`` names entry i in errors) into an :class:`ExpressionList`.

    Entries that are the same expression up to their numeric literals (as a script writes one per
    link) share one template, built once by the safe parser with the literals as parameters; the
    rest (and every entry of a family smaller than FAMILY_MIN_MEMBERS) go through
    :func:`parse_expression`. Literals in an exponent, zeros and integers too large for a float stay
    part of the shared tree, so the limits on degrees and the refusal of a division by zero apply
    to the template as to any expression; the members' values are checked on a grid by the model
    (finite and real, :func:`proofs_check.model._check_periodic_family`). ``parameters`` as in
    :func:`parse_expression` (their names stay names in every template).
    """
    allowed = tuple(variables)
    params = dict(parameters or {})
    groups: dict[str, tuple[ast.AST, list[int], list[list]]] = {}
    singles: dict[int, sp.Expr] = {}
    for i, text in enumerate(texts):
        parsed = _skeleton(text) if isinstance(text, str) and len(text) <= MAX_LENGTH else None
        if parsed is None:
            singles[i] = parse_expression(text, variables=allowed, where=f"{where}[{i}]", parameters=params)
            continue
        key, tree, lits = parsed
        entry = groups.setdefault(key, (tree, [], []))
        entry[1].append(i)
        entry[2].append(lits)
    families = []
    for tree, members, lits in groups.values():
        first = members[0]
        # the first member is parsed in full: its errors are the family's structural errors
        parse_expression(texts[first], variables=allowed, where=f"{where}[{first}]", parameters=params)
        if len(members) < FAMILY_MIN_MEMBERS or not lits[0]:
            for i in members:
                singles[i] = parse_expression(texts[i], variables=allowed, where=f"{where}[{i}]", parameters=params)
            continue
        k = len(lits[0])
        lit_syms = tuple(sp.Symbol(f"_p{j}", real=True) for j in range(k))
        template = _build_checked(tree, allowed, f"{where}[{first}]", str(texts[first]),
                                  {**params, **{f"_p{j}": lit_syms[j] for j in range(k)}})
        exact = tuple(tuple(row) for row in lits)
        values = np.array([[float(x) for x in row] for row in lits], dtype=float)
        families.append(ExpressionFamily(template, lit_syms, values, exact, np.array(members)))
    return ExpressionList(len(texts), tuple(families), singles)


def _skeleton(text: str) -> tuple[str, ast.AST, list[Fraction]] | None:
    """(key, tree, literals): the tree with its parameterisable literals replaced by names ``_p0``..
    (key: its dump, equal for expressions that differ only in those literals), or None if the text
    does not parse (then :func:`parse_expression` reports why)."""
    try:
        tree = ast.parse(text.lstrip("\ufeff").strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    lits: list[Fraction] = []

    class Lift(ast.NodeTransformer):
        def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
            node.left = self.visit(node.left)
            if not isinstance(node.op, ast.Pow):  # exponents stay in the tree (degree limits)
                node.right = self.visit(node.right)
            return node

        def visit_Constant(self, node: ast.Constant) -> ast.AST:
            v = node.value
            if isinstance(v, bool) or not isinstance(v, (int, float)) or v == 0:
                return node
            if isinstance(v, int) and v.bit_length() > 1000 or isinstance(v, float) and not abs(v) <= 1e300:
                return node
            lits.append(Fraction(v) if isinstance(v, int) else Fraction(repr(v)))
            return ast.Name(id=f"_p{len(lits) - 1}", ctx=ast.Load())

    try:
        body = Lift().visit(tree.body)
    except RecursionError:
        return None
    return ast.dump(body), body, lits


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


def parse_constant(text: object, *, where: str, parameters: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    """Parse a constant (a number or an expression without variables, e.g. ``"2*pi"``, or in ``parameters``)."""
    return parse_expression(text, variables=(), where=where, parameters=parameters)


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
