"""Parameters in model files (proofs_check/modelfile.py's ``[parameters]``, ModelFamily) and ``--set``:
the shipped parametrised twin of ex:linear, substitution, and hostile input (names that shadow the
language, cycles, unknown names, values that are not real numbers)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sympy as sp

from proofs_check.errors import ExpressionError, MasseraCheckError, ModelError
from proofs_check.examples import ex_linear
from proofs_check.modelfile import ModelFamily, load_model, model_family
from proofs_check.symbols import T

PARAM_FILE = Path(__file__).resolve().parent.parent / "models" / "ex-linear-param.toml"

BASE = """
name = "p"
period = "2*pi/w"
masses = ["m", 1]
stiffness = "k"
rest_lengths = ["A*cos(w*t)"]
friction = ["(2 + sin(w*t))*v", "c*v"]

[parameters]
A = 5
w = "2*pi"
k = 1
m = 1
c = "k + 1"
"""


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "m.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _params(tmp_path: Path, table: str, rest: str = "A*cos(2*pi*t)") -> Path:
    return _write(tmp_path, f'period = 1\nmasses = [1, 1]\nstiffness = 1\nrest_lengths = ["{rest}"]\n'
                            f'friction = "v"\n[parameters]\n{table}\n')


def test_shipped_file_at_its_defaults_is_ex_linear() -> None:
    a, b = load_model(PARAM_FILE), ex_linear()
    assert sp.simplify(a.period - b.period) == 0
    assert [sp.simplify(x - y) for x, y in zip(a.rest_length_exprs, b.rest_length_exprs, strict=True)] == [0]
    assert all(sp.simplify(f.expr - g.expr) == 0 for f, g in zip(a.friction, b.friction, strict=True))
    assert a.masses == b.masses and sp.simplify(a.stiffness - b.stiffness) == 0


def test_family_defaults_in_file_order_and_substitution(tmp_path: Path) -> None:
    fam = model_family(_write(tmp_path, BASE))
    assert isinstance(fam, ModelFamily)
    assert list(fam.parameters) == ["A", "w", "k", "m", "c"]
    assert fam.parameters["w"] == pytest.approx(2 * 3.141592653589793, rel=1e-15)
    m = fam.at(A=3, w="4*pi", k=2.5)
    assert m.rest_length_exprs == (3 * sp.cos(4 * sp.pi * T),)
    assert m.period == sp.Rational(1, 2)
    assert m.stiffness == sp.Rational(5, 2)
    # c = k + 1 follows the overridden k; overriding c itself wins
    assert m.friction[1].expr == sp.Rational(7, 2) * sp.Symbol("v", real=True)
    assert fam.at(k=2.5, c=1).friction[1].expr == sp.Symbol("v", real=True)
    # load_model(overrides=) is at(); the defaults are unchanged by a call
    assert load_model(_write(tmp_path, BASE), {"A": 3}).rest_length_exprs == (3 * sp.cos(2 * sp.pi * T),)
    assert fam.at().rest_length_exprs == (5 * sp.cos(2 * sp.pi * T),)


def test_parameters_reach_every_field(tmp_path: Path) -> None:
    path = _write(tmp_path, 'period = "P"\nmasses = ["m", "2*m"]\nstiffness = [["k"]]\nrest_lengths = "A*i*cos(2*pi*t/P)"\n'
                            'friction = "mu*v"\n[initial]\nx = ["x0", 0]\nv = [0, 0]\n'
                            '[parameters]\nP = 2\nm = 3\nk = 4\nA = 0.5\nmu = 7\nx0 = "-A"\n')
    m = load_model(path, {"m": 1})
    assert m.period == 2 and m.masses == (1, 2) and m.initial.x == (-0.5, 0.0)
    assert m.friction[0].expr == 7 * sp.Symbol("v", real=True)


@pytest.mark.parametrize("name, kind", [("t", "variable"), ("v", "variable"), ("i", "variable"), ("n", "variable"),
                                        ("sin", "function"), ("abs", "function"), ("pi", "constant"),
                                        ("E", "constant")])
def test_a_name_that_shadows_the_language_is_refused(tmp_path: Path, name: str, kind: str) -> None:
    with pytest.raises(ModelError, match=f"parameter name '{name}' shadows the {kind}"):
        model_family(_params(tmp_path, f"{name} = 1"))


@pytest.mark.parametrize("name", ["__import__", "_p0", "os.system", "lambda", "1a", "a b", "x" * 40])
def test_a_name_that_is_not_a_plain_identifier_is_refused(tmp_path: Path, name: str) -> None:
    with pytest.raises(ModelError, match="parameter name .* must be a letter"):
        model_family(_params(tmp_path, f"{json.dumps(name)} = 1"))


def test_a_cycle_or_forward_reference_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match=r"parameters\.a = 'b' uses b, not defined above it.*no cycles"):
        model_family(_params(tmp_path, 'a = "b"\nb = "a"'))
    with pytest.raises(ModelError, match=r"parameters\.a = 'a \+ 1' uses a"):
        model_family(_params(tmp_path, 'a = "a + 1"'))


@pytest.mark.parametrize("table, match", [
    ('A = "__import__(\'os\')"', "the function '__import__' is not allowed"),
    ('A = "t"', "the variable 't' is not allowed here"),
    ('A = "sqrt(-1)"', "sqrt of a negative number"),
    ('A = "B"', "the name 'B' is not allowed"),
    ("A = true", "must be a number or an expression string"),
    ('A = [1]', "must be a number or an expression string"),
])
def test_a_bad_value_is_refused(tmp_path: Path, table: str, match: str) -> None:
    with pytest.raises(MasseraCheckError, match=match):
        model_family(_params(tmp_path, table))


def test_unknown_names_in_fields_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ExpressionError, match="rest_lengths.*the name 'B' is not allowed"):
        model_family(_params(tmp_path, "A = 1", rest="B*cos(2*pi*t)"))
    with pytest.raises(ModelError, match="parameters = 3: must be a table"):
        model_family(_write(tmp_path, 'parameters = 3\nperiod = 1\nmasses = [1, 1]\nstiffness = 1\n'
                                      'rest_lengths = ["0"]\nfriction = "v"\n'))


def test_overrides_unknown_non_number_and_singular(tmp_path: Path) -> None:
    fam = model_family(_write(tmp_path, BASE))
    with pytest.raises(ModelError, match=r"unknown parameter\(s\) Q \(parameters of this model: A, w, k, m, c\)"):
        fam.at(Q=1)
    with pytest.raises(ExpressionError, match="parameter A = 'x'"):
        fam.at(A="x")
    with pytest.raises(ModelError, match="parameter A = 'w': may use only the parameters before it"):
        fam.at(A="w")
    with pytest.raises(ModelError, match="masses.* must be > 0"):
        fam.at(m=-1)
    with pytest.raises(ExpressionError, match="parameter A = nan: must be a finite number"):
        fam.at(A=float("nan"))
    with pytest.raises(ModelError, match="parameter c = .sqrt.*must be a finite real number"):
        fam.at(k=-1, c="sqrt(k)")
    with pytest.raises(ModelError, match="unknown parameter"):
        load_model("paper:ex-linear", {"A": 1})
    singular = model_family(_params(tmp_path, "A = 1", rest="cos(2*pi*t)/(A - 5)"))
    with pytest.raises(ExpressionError, match="infinite or undefined at these parameter values"):
        singular.at(A=5)


def test_a_file_without_parameters_is_a_family_of_one(tmp_path: Path) -> None:
    fam = model_family(Path(__file__).resolve().parent.parent / "models" / "paper-ex-linear.toml")
    assert fam.parameters == {} and fam.at() is fam.at()
    assert model_family("paper:ex-linear").at().name == ex_linear().name


@pytest.mark.parametrize("degree", ["1000", "100000", "1e9"])
def test_a_parameter_cannot_smuggle_in_what_the_text_may_not_say(tmp_path: Path, degree: str) -> None:
    """v**p with p set to 1000 is refused as the text v**1000 is (the text by its exponent, the
    substituted law by its degree, both limited to 100)."""
    from proofs_check.expressions import MAX_DEGREE, MAX_EXPONENT

    assert MAX_DEGREE == MAX_EXPONENT == 100
    path = _write(tmp_path, BASE.replace('"c*v"', '"c*v + v**p"') + "p = 3\n")
    assert load_model(path).friction[1].expr.has(sp.Pow)  # p = 3 is fine
    literal = tmp_path / "literal.toml"
    literal.write_text(BASE.replace('"c*v"', f'"c*v + v**{int(float(degree))}"'), encoding="utf-8")
    with pytest.raises(ExpressionError, match="exceeds 100"):
        load_model(literal)
    with pytest.raises(ExpressionError, match=f"degree .* exceeds the limit of {MAX_DEGREE}") as set_refusal:
        load_model(path, {"p": degree})
    assert "(at p = " in str(set_refusal.value) and "friction[1]" in str(set_refusal.value)
