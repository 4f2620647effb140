"""The safe expression parser (proofs_check/expressions.py): accepts the grammar, rejects the rest
without evaluating it, and names the field in every error."""

from __future__ import annotations

import ast
import builtins
import contextlib

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from proofs_check.errors import ExpressionError
from proofs_check.expressions import MAX_DEPTH, MAX_LENGTH, parse_constant, parse_expression
from proofs_check.symbols import I_SYM, N_SYM, T, V

# ----------------------------------------------------------------------------- the grammar

GRAMMAR = [
    ("2", sp.Integer(2)),
    ("0.25", sp.Rational(1, 4)),       # floats become the exact rational of their decimal form
    ("1e-3", sp.Rational(1, 1000)),
    ("t", T),
    ("v", V),
    ("t + v", T + V),
    ("t - v", T - V),
    ("-v", -V),
    ("+v", V),
    ("2*v", 2 * V),
    ("v/3", V / 3),
    ("v**3", V**3),
    ("v**-2", V**-2),
    ("2**-1", sp.Rational(1, 2)),
    ("(1 + v)*(2 - t)", (1 + V) * (2 - T)),
    ("1 - 2 - 3", sp.Integer(-4)),     # left associativity of -
    ("2**3**2", sp.Integer(512)),      # right associativity of **
    ("8/2/2", sp.Integer(2)),          # left associativity of /
    ("sin(t)", sp.sin(T)),
    ("cos(t)", sp.cos(T)),
    ("tan(t)", sp.tan(T)),
    ("exp(v)", sp.exp(V)),
    ("log(2 + v**2)", sp.log(2 + V**2)),
    ("sqrt(1 + v**2)", sp.sqrt(1 + V**2)),
    ("atan(v)", sp.atan(V)),
    ("tanh(v)", sp.tanh(V)),
    ("sinh(v)", sp.sinh(V)),
    ("cosh(v)", sp.cosh(V)),
    ("abs(v)", sp.Abs(V)),
    ("sign(v)", sp.sign(V)),
    ("pi", sp.pi),
    ("E", sp.E),
    ("(2 + sin(2*pi*t))*v", (2 + sp.sin(2 * sp.pi * T)) * V),
    ("atan(v)*(5 - atan(v))/4", sp.atan(V) * (5 - sp.atan(V)) / 4),
    ("  v  ", V),                      # surrounding whitespace
]


@pytest.mark.parametrize(("text", "expected"), GRAMMAR, ids=[g[0] for g in GRAMMAR])
def test_grammar_is_accepted(text: str, expected: sp.Expr) -> None:
    got = parse_expression(text)
    assert sp.simplify(got - expected) == 0


def test_numbers_are_accepted_as_constants() -> None:
    assert parse_constant(3, where="period") == 3
    assert parse_constant(0.5, where="period") == sp.Rational(1, 2)
    assert parse_constant("2*pi", where="period") == 2 * sp.pi


def test_template_variables_where_allowed() -> None:
    got = parse_expression("sin(2*pi*t - 2*pi*i/n)", variables=("t", "i", "n"), where="rest_lengths")
    assert sp.simplify(got - sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM)) == 0


def test_long_flat_sums_are_not_mistaken_for_nesting() -> None:
    # a Fourier series of 120 terms is flat, not 150 deep (regression: such sums were rejected)
    text = "+".join(f"cos({k}*t)/{k}" for k in range(1, 120))
    assert len(text) <= MAX_LENGTH
    got = parse_expression(text, variables=("t",))
    assert sp.simplify(got - sum(sp.cos(k * T) / k for k in range(1, 120))) == 0
    assert parse_expression("+".join(["v"] * 900)) == 900 * V


# A random expression tree and the sympy value it should parse to: checks that every operator and
# function of the grammar maps to the right sympy constructor, in any combination.
_FUNCS = {"sin": sp.sin, "cos": sp.cos, "exp": sp.exp, "atan": sp.atan, "tanh": sp.tanh,
          "sinh": sp.sinh, "cosh": sp.cosh, "abs": sp.Abs}
_LEAVES = st.sampled_from([("t", T), ("v", V), ("pi", sp.pi), ("2", sp.Integer(2)), ("3", sp.Integer(3))])


def _extend(children):
    binary = st.tuples(children, st.sampled_from(["+", "-", "*"]), children).map(
        lambda c: (f"({c[0][0]}){c[1]}({c[2][0]})",
                   {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b}[c[1]](c[0][1], c[2][1])))
    power = st.tuples(children, st.integers(0, 3)).map(lambda c: (f"({c[0][0]})**{c[1]}", c[0][1] ** c[1]))
    call = st.tuples(st.sampled_from(sorted(_FUNCS)), children).map(
        lambda c: (f"{c[0]}({c[1][0]})", _FUNCS[c[0]](c[1][1])))
    return binary | power | call


@given(st.recursive(_LEAVES, _extend, max_leaves=8))
def test_random_grammar_trees_parse_to_their_value(pair) -> None:
    text, expected = pair
    assert sp.expand(parse_expression(text) - expected) == 0


# ----------------------------------------------------------------------------- malicious input


class Tripwires:
    """While armed, the dangerous builtins are recorders and ``compile`` is watched.

    ``ast.parse`` calls ``compile`` with ``PyCF_ONLY_AST``, which builds a syntax tree and no code;
    any other compile, or any eval/exec/open/os import, would be the parser running the input. The
    patch is applied only around the parse call (pytest itself needs the real builtins).
    """

    DANGEROUS_MODULES = {"os", "subprocess", "shutil", "socket", "ctypes", "pty"}

    def __init__(self) -> None:
        self.record: list[str] = []

    @contextlib.contextmanager
    def armed(self):
        record = self.record
        real = {name: getattr(builtins, name) for name in ("eval", "exec", "open", "breakpoint", "input",
                                                             "__import__", "compile")}
        import sympy.parsing.sympy_parser as sympy_parser
        real_parse_expr = sympy_parser.parse_expr

        def fake(name):
            def call(*args, **kwargs):
                record.append(f"{name}{args!r}")
                raise AssertionError(f"{name} called")
            return call

        def watched_import(name, *args, **kwargs):
            if name.split(".")[0] in self.DANGEROUS_MODULES:
                record.append(f"import {name}")
            return real["__import__"](name, *args, **kwargs)

        def watched_compile(source, filename, mode, flags=0, *args, **kwargs):
            if not flags & ast.PyCF_ONLY_AST:
                record.append(f"compile {source!r}")
            return real["compile"](source, filename, mode, flags, *args, **kwargs)

        try:
            for name in ("eval", "exec", "open", "breakpoint", "input"):
                setattr(builtins, name, fake(name))
            builtins.__import__ = watched_import
            builtins.compile = watched_compile
            sympy_parser.parse_expr = fake("parse_expr")  # what sympify(str) would call
            yield
        finally:
            for name, fn in real.items():
                setattr(builtins, name, fn)
            sympy_parser.parse_expr = real_parse_expr


@pytest.fixture
def tripwires() -> Tripwires:
    return Tripwires()


def test_tripwires_do_trip(tripwires: Tripwires, tmp_path) -> None:
    # the harness itself can fail: evaluating, opening or sympify-ing a string is recorded
    with tripwires.armed():
        for run in (lambda: eval("1"), lambda: open(tmp_path / "x", "w"), lambda: sp.sympify("1 + v"),
                    lambda: compile("1", "<s>", "eval")):
            try:
                run()
            except AssertionError:
                pass
        __import__("os")
    assert [r.split("(")[0].split(" ")[0] for r in tripwires.record] == ["eval", "open", "parse_expr", "compile",
                                                                         "import"]
    assert not (tmp_path / "x").exists()


SENTINEL = "massera_pwned"

MALICIOUS = [
    "__import__('os')",
    "__import__('os').system('touch {sentinel}')",
    "().__class__",
    "().__class__.__bases__[0].__subclasses__()",
    "open('{sentinel}', 'w')",
    "open('{sentinel}', 'w').write('x')",
    "lambda: 0",
    "eval('1')",
    "exec('x=1')",
    "exec(\"open('{sentinel}', 'w')\")",
    "v.__class__",
    "sin.__globals__",
    "sin.__globals__['__builtins__']",
    "[x for x in ()]",
    "(x for x in ())",
    "'a'",
    "f'{{1}}'",
    "b'a'",
    "sin(v, key=1)",
    "sin(v=1)",
    "getattr(v, 'x')",
    "9**9**9",
    "(10**100)**100",
    "v if v else t",
    "v[0]",
    "{{1: 2}}",
    "{{1, 2}}",
    "[1, 2]",
    "(1, 2)",
    "*v",
    "sin(*v)",
    "(x := 1)",
    "v < 1",
    "v and t",
    "not v",
    "~v",
    "v % 2",
    "v // 2",
    "v @ v",
    "v << 1",
    "...",
    "1j",
    "None",
    "True",
    "import os",
    "x = 1",
    "v; open('{sentinel}', 'w')",
    "v\nopen('{sentinel}', 'w')",
    "breakpoint()",
    "input()",
    "x",
    "sympy.sin(v)",
    "Symbol('v')",
    "await v",
    "yield v",
    "\x00",
]


@pytest.mark.parametrize("template", MALICIOUS, ids=range(len(MALICIOUS)))
def test_malicious_input_rejected_without_evaluation(template: str, tripwires: Tripwires, tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)  # a relative sentinel path would be created here
    text = template.format(sentinel=tmp_path / SENTINEL)
    with pytest.raises(ExpressionError) as info, tripwires.armed():
        parse_expression(text, where="friction[3]")
    assert tripwires.record == [], f"the parser ran part of {text!r}: {tripwires.record}"
    assert not (tmp_path / SENTINEL).exists()
    assert str(info.value).startswith("friction[3]"), str(info.value)


@pytest.mark.parametrize(("text", "fragment"), [
    ("v" * 10**6, "1000000 characters"),                 # names the size
    ("(" * 10000 + "v" + ")" * 10000, "characters"),
    ("(" * 100 + "v" + ")" * 100, "nested 100 deep"),  # within the length limit: the depth limit
    ("sin(" * 300 + "v" + ")" * 300, "nested 300 deep"),
    ("-" * 1900 + "v", f"deeper than {MAX_DEPTH}"),
    ("v**" * 600 + "v", f"deeper than {MAX_DEPTH}"),
])
def test_resource_exhaustion_rejected(text: str, fragment: str, tripwires: Tripwires) -> None:
    with pytest.raises(ExpressionError) as info, tripwires.armed():
        parse_expression(text, where="friction[0]")
    msg = str(info.value)
    assert msg.startswith("friction[0]") and fragment in msg, msg
    assert tripwires.record == []


def test_length_limit_is_a_limit_not_a_cap_below_it() -> None:
    text = "v+" * ((MAX_LENGTH - 1) // 2) + "v"
    assert len(text) <= MAX_LENGTH
    parse_expression(text)
    with pytest.raises(ExpressionError, match="exceeds the limit"):
        parse_expression(text + "+v")


def test_caret_gets_the_power_hint() -> None:
    with pytest.raises(ExpressionError) as info:
        parse_expression("v^3", where="friction[0]")
    assert "use ** for powers" in str(info.value) and "friction[0]" in str(info.value)
    # also when '^' makes the text unparsable
    with pytest.raises(ExpressionError, match=r"use \*\* for powers"):
        parse_expression("v^", where="friction[0]")


@pytest.mark.parametrize(("text", "variables", "where", "bad"), [
    ("5*cos(2*pi*t) + v", ("t",), "rest_lengths[0]", "v"),
    ("t", (), "masses[1]", "t"),
    ("2*v", (), "period", "v"),
    ("i*v", ("t", "v"), "friction[0]", "i"),
])
def test_variables_outside_their_context_rejected(text, variables, where, bad) -> None:
    with pytest.raises(ExpressionError) as info:
        parse_expression(text, variables=variables, where=where)
    msg = str(info.value)
    assert msg.startswith(where) and f"variable '{bad}' is not allowed here" in msg, msg
    assert "allowed variables: " + (", ".join(variables) or "none") in msg


@pytest.mark.parametrize(("text", "fragment"), [
    ("1/0", "division by zero"),
    ("v/(2 - 2)", "division by zero"),
    ("v/(t - t)", "division by zero"),
    ("1/sin(pi)", "division by zero"),
    ("0**-1", "division by zero"),
    ("log(0)", "log of a non-positive number"),
    ("log(1 - 1)", "log of a non-positive number"),
    ("log(-2)", "log of a non-positive number"),
    ("tan(pi/2)", "infinite or undefined"),
    ("1e400", "finite"),
    ("sqrt(-1)*v", "sqrt of a negative number"),
    ("(-8)**(1/3)", "fractional power is complex"),
    ("10**300*10**300", "exceeds"),
    ("", "empty expression"),
    ("   ", "empty expression"),
])
def test_degenerate_constants_rejected(text: str, fragment: str) -> None:
    with pytest.raises(ExpressionError) as info:
        parse_expression(text, where="friction[2]")
    assert str(info.value).startswith("friction[2]") and fragment in str(info.value), str(info.value)


@pytest.mark.parametrize("value", [None, True, [1], {"a": 1}, b"v", float("nan"), float("inf")])
def test_non_text_values_rejected(value) -> None:
    with pytest.raises(ExpressionError) as info:
        parse_expression(value, where="masses[0]")
    assert str(info.value).startswith("masses[0]")


def test_error_carries_the_grammar_as_fix() -> None:
    with pytest.raises(ExpressionError) as info:
        parse_expression("v.real", where="friction[0]")
    assert "sin cos tan exp log sqrt" in info.value.one_line()


@given(st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=80))
def test_printable_text_only_ever_raises_expression_error(text: str) -> None:
    try:
        out = parse_expression(text, where="friction[0]")
    except ExpressionError as exc:
        assert str(exc).startswith("friction[0]")
    else:
        assert isinstance(out, sp.Expr) and out.free_symbols <= {T, V}


# text over the grammar's own alphabet reaches far deeper into the builder than arbitrary text
_GRAMMAR_ALPHABET = st.sampled_from(list("tv0123456789.+-*/()^ ,e") + ["sin", "log", "sqrt", "atan", "abs",
                                                                          "sign", "pi", "E", "**", "i", "n"])


@given(st.lists(_GRAMMAR_ALPHABET, max_size=40).map("".join))
def test_grammar_like_text_only_ever_raises_expression_error(text: str) -> None:
    try:
        out = parse_expression(text, where="friction[0]")
    except ExpressionError:
        pass
    else:
        assert isinstance(out, sp.Expr)
        assert not out.has(sp.zoo, sp.nan, sp.oo, sp.I)
