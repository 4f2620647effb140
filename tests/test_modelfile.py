"""Model files (proofs_check/modelfile.py): one test per class of validation error, each checking the
error type and that the message names the field, the value and the rule; and the shipped models."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from proofs_check.errors import ExpressionError, ModelError
from proofs_check.examples import BUILTIN_MODELS, MODEL_FILE_TWINS, ex_linear
from proofs_check.model import SYMBOLIC_MAX_N
from proofs_check.modelfile import MAX_FILE_BYTES, load_model, model_from_dict

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"

#: a valid three-block model; each test changes one field
BASE = {
    "name": "base",
    "period": 1,
    "masses": [1, 2, 1],
    "stiffness": [[3, 1], [1, 3]],
    "rest_lengths": ["0.5*cos(2*pi*t)", "0.5*sin(2*pi*t)"],
    "friction": ["v", "3*v", "2*v + v**3"],
    "initial": {"x": [0, 1, 2], "v": [0, 0, 0]},
}


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a valid TOML basic string
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(value)


def write_model(tmp_path: Path, data: dict, name: str = "model.toml") -> Path:
    path = tmp_path / name
    path.write_text("".join(f"{k} = {_toml_value(v)}\n" for k, v in data.items()), encoding="utf-8")
    return path


def variant(**changes) -> dict:
    data = {k: v for k, v in BASE.items() if k not in changes or changes[k] is not None}
    data.update({k: v for k, v in changes.items() if v is not None})
    return data


def load_error(tmp_path: Path, data: dict, error: type[Exception]) -> str:
    path = write_model(tmp_path, data)
    with pytest.raises(error) as info:
        load_model(path)
    assert type(info.value) is error
    msg = str(info.value)
    assert msg.startswith(str(path)), msg  # the file is named
    return msg


def assert_names(msg: str, *fragments: str) -> None:
    for fragment in fragments:
        assert fragment in msg, f"{fragment!r} not in {msg!r}"


def test_base_model_is_valid(tmp_path: Path) -> None:
    # the fixture of every other test: a failure below must be due to the one changed field
    model = load_model(write_model(tmp_path, BASE))
    assert model.n == 3 and model.name == "base"


def test_missing_field(tmp_path: Path) -> None:
    path = write_model(tmp_path, variant(period=None))
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert_names(str(info.value), str(path), "missing field 'period'")
    assert "paper-ex-linear.toml" in info.value.fix  # the fix points to a complete model


def test_unknown_field(tmp_path: Path) -> None:
    path = write_model(tmp_path, variant(colour="red"))
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert_names(str(info.value), "unknown field", "'colour'")
    assert "masses" in info.value.fix  # the fix lists the known fields


def test_invalid_toml(tmp_path: Path) -> None:
    path = tmp_path / "broken.toml"
    path.write_text("period = 1\nmasses = [1, 2\nfriction = 'v'\n", encoding="utf-8")
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert_names(str(info.value), str(path), "not valid TOML", "Unclosed array (at line 3")


@pytest.mark.parametrize(("changes", "fragments"), [
    ({"friction": ["v", "v"]}, ["friction has 2 laws for 3 blocks", "hyp:A1"]),
    ({"rest_lengths": ["cos(2*pi*t)"]}, ["rest_lengths has 1 entries for 3 blocks", "n-1 = 2", "hyp:A5"]),
    ({"masses": [1, 1], "stiffness": 1, "friction": "v", "initial": None},
     ["rest_lengths has 2 entries for 2 blocks"]),
    ({"masses": [1], "stiffness": 1, "friction": "v", "rest_lengths": ["0"], "initial": None},
     ["masses has 1 entry", "n >= 2"]),
])
def test_wrong_counts(tmp_path: Path, changes: dict, fragments: list[str]) -> None:
    # changes set to None remove the field
    assert_names(load_error(tmp_path, variant(**changes), ModelError), *fragments)


@pytest.mark.parametrize(("masses", "index", "shown"), [([1, -1, 1], 1, "-1"), ([0, 1, 1], 0, "0"),
                                                         ([1, 1, "-pi"], 2, "-pi")])
def test_non_positive_mass(tmp_path: Path, masses, index, shown) -> None:
    msg = load_error(tmp_path, variant(masses=masses), ModelError)
    assert_names(msg, f"masses[{index}] = {shown}: masses must be > 0 (eq:massmatrix)")


@pytest.mark.parametrize(("value", "fragments"), [
    ("heavy", ["masses[1] = 'heavy'", "the name 'heavy' is not allowed"]),
    (True, ["masses[1] = True", "must be a number or an expression string"]),
    ([1], ["masses[1] = [1]", "must be a number"]),
])
def test_non_numeric_mass(tmp_path: Path, value, fragments) -> None:
    msg = load_error(tmp_path, variant(masses=[1, value, 1]), ExpressionError)
    assert_names(msg, *fragments)


@pytest.mark.parametrize(("period", "shown"), [(0, "0"), (-1, "-1"), ("-2*pi", "-2*pi")])
def test_period_not_positive(tmp_path: Path, period, shown) -> None:
    msg = load_error(tmp_path, variant(period=period), ModelError)
    assert_names(msg, f"period = {shown}: the period T must be > 0 (hyp:A1)")


def test_stiffness_not_symmetric(tmp_path: Path) -> None:
    msg = load_error(tmp_path, variant(stiffness=[[3, 1], [0, 3]]), ModelError)
    assert_names(msg, "stiffness[0][1] = 1 but stiffness[1][0] = 0", "A_sh must be symmetric (hyp:A5)")


def test_stiffness_with_symbolic_entries(tmp_path: Path) -> None:
    # exact constants such as pi are compared exactly: symmetric accepted, a near-miss rejected
    model = load_model(write_model(tmp_path, variant(stiffness=[[4, "pi/2"], ["pi/2", 4]])))
    assert model.stiffness[0, 1] == sp.pi / 2
    msg = load_error(tmp_path, variant(stiffness=[[4, "sqrt(2)"], ["1.4142135623730951", 4]]), ModelError)
    assert_names(msg, "stiffness[0][1] = sqrt(2) but stiffness[1][0] = ", "A_sh must be symmetric (hyp:A5)")


@pytest.mark.parametrize(("stiffness", "fragments"), [
    ([[1, 2], [2, 1]], ["smallest eigenvalue -1", "positive definite (hyp:A5)"]),
    ([[1, 1], [1, 1]], ["smallest eigenvalue 0", "positive definite (hyp:A5)"]),
    ([2, -1], ["smallest eigenvalue -1", "positive definite (hyp:A5)"]),
    (-3, ["stiffness = -3", "must be > 0 (hyp:A5)"]),
    (0, ["stiffness = 0", "must be > 0 (hyp:A5)"]),
])
def test_stiffness_not_positive_definite(tmp_path: Path, stiffness, fragments) -> None:
    assert_names(load_error(tmp_path, variant(stiffness=stiffness), ModelError), *fragments)


@pytest.mark.parametrize(("stiffness", "fragments"), [
    ([[2]], ["stiffness is 1x1 for 3 blocks", "A_sh must be 2x2 (hyp:A5)"]),
    ([[2, 0, 0], [0, 2, 0], [0, 0, 2]], ["stiffness is 3x3 for 3 blocks", "2x2"]),
    ([1, 2, 3], ["stiffness is 3x3 for 3 blocks"]),
])
def test_stiffness_wrong_size(tmp_path: Path, stiffness, fragments) -> None:
    assert_names(load_error(tmp_path, variant(stiffness=stiffness), ModelError), *fragments)


@pytest.mark.parametrize(("stiffness", "fragments"), [
    ([[2, 1], [1]], ["stiffness has rows of lengths [2, 1]", "square 2x2 matrix (hyp:A5)"]),
    ([[2, 1], 3], ["stiffness = [[2, 1], 3]", "a list of rows (hyp:A5)"]),
    ([], ["stiffness = []"]),
])
def test_stiffness_rows_not_square(tmp_path: Path, stiffness, fragments) -> None:
    assert_names(load_error(tmp_path, variant(stiffness=stiffness), ModelError), *fragments)


def test_rest_length_not_periodic_decided_by_sympy(tmp_path: Path) -> None:
    # L(t + T) - L(t) = 3/10 exactly: sympy decides, no grid (no "at t =")
    msg = load_error(tmp_path, variant(rest_lengths=["0.5*cos(2*pi*t)", "0.3*t"]), ModelError)
    assert_names(msg, "rest_lengths[1] = 3*t/10 is not T-periodic with T = 1", "= 3/10", "(hyp:A5)")
    assert "at t =" not in msg


def test_rest_length_not_periodic_found_on_the_grid(tmp_path: Path) -> None:
    # sin(t) with T = 1: the difference sin(t + 1) - sin(t) is no constant; the grid finds the gap
    msg = load_error(tmp_path, variant(rest_lengths=["sin(t)", "0.5*sin(2*pi*t)"]), ModelError)
    assert_names(msg, "rest_lengths[0] = sin(t) is not T-periodic with T = 1", "at t =", "(hyp:A5)")


def test_rest_length_periodic_with_irrational_period_accepted(tmp_path: Path) -> None:
    model = load_model(write_model(tmp_path, variant(period="2*pi/sqrt(2)", rest_lengths=["cos(sqrt(2)*t)", "1"])))
    assert sp.simplify(model.period - sp.sqrt(2) * sp.pi) == 0


def test_rest_length_template_not_periodic(tmp_path: Path) -> None:
    msg = load_error(tmp_path, variant(rest_lengths="sin(2*pi*t) + i*t"), ModelError)
    assert_names(msg, "rest_lengths (template)", "not T-periodic", "(hyp:A5)")


@pytest.mark.parametrize(("changes", "fragments"), [
    ({"rest_lengths": ["0.5*cos(2*pi*t) + v", "0"]}, ["rest_lengths[0]", "the variable 'v' is not allowed here",
                                                    "allowed variables: t"]),
    ({"masses": ["t", 1, 1]}, ["masses[0] = 't'", "the variable 't' is not allowed here", "a constant is expected"]),
    ({"period": "1 + t"}, ["period = '1 + t'", "variable 't' is not allowed"]),
    ({"friction": ["v", "i*v", "v"]}, ["friction[1] = 'i*v'", "variable 'i' is not allowed here",
                                       "allowed variables: t, v"]),
    ({"stiffness": [[3, "v"], ["v", 3]]}, ["stiffness[0][1] = 'v'", "variable 'v' is not allowed"]),
    ({"rest_lengths": "sin(2*pi*t)*v"}, ["rest_lengths = ", "variable 'v' is not allowed", "t, i, n"]),
])
def test_expression_in_wrong_variables(tmp_path: Path, changes: dict, fragments: list[str]) -> None:
    assert_names(load_error(tmp_path, variant(**changes), ExpressionError), *fragments)


@pytest.mark.parametrize("field", ["friction", "rest_lengths", "masses", "period", "stiffness"])
def test_malicious_expression_in_file(tmp_path: Path, field: str, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    sentinel = tmp_path / "pwned"
    attack = f"__import__('os').system('touch {sentinel}')"
    value = {"friction": attack, "rest_lengths": [attack, "0"], "masses": [1, attack, 1], "period": attack,
             "stiffness": attack}[field]
    msg = load_error(tmp_path, variant(**{field: value}), ExpressionError)
    assert_names(msg, field, "__import__", "is not allowed")
    assert not sentinel.exists()


@pytest.mark.parametrize(("initial", "error", "fragments"), [
    ({"x": [0, 1], "v": [0, 0, 0]}, ModelError, ["initial.x has 2 entries for 3 blocks", "give n values"]),
    ({"x": [0, 1, 2], "v": [0]}, ModelError, ["initial.v has 1 entries for 3 blocks"]),
    ({"x": [0, 1, 2]}, ModelError, ["initial = ", "must be a table with lists x and v"]),
    ({"x": [0, 1, 2], "v": [0, 0, 0], "a": [1]}, ModelError, ["must be a table with lists x and v"]),
    ({"x": 1, "v": [0, 0, 0]}, ModelError, ["initial.x = 1", "must be a list of n numbers"]),
    ({"x": [0, "v", 2], "v": [0, 0, 0]}, ExpressionError, ["initial.x[1] = 'v'", "not allowed"]),
])
def test_initial_wrong(tmp_path: Path, initial: dict, error, fragments) -> None:
    assert_names(load_error(tmp_path, variant(initial=initial), error), *fragments)


def test_file_too_large(tmp_path: Path) -> None:
    path = write_model(tmp_path, BASE)
    with path.open("a", encoding="utf-8") as fh:
        fh.write("#" * MAX_FILE_BYTES + "\n")  # a valid comment, so only the size is wrong
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert_names(str(info.value), str(path), f"{path.stat().st_size} bytes", f"limit of {MAX_FILE_BYTES}")


def test_nonexistent_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.toml"
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert_names(str(info.value), str(path), "does not exist")
    assert "paper:ex-linear" in info.value.fix


def test_unknown_builtin_name() -> None:
    with pytest.raises(ModelError) as info:
        load_model("paper:ex-linaer")
    assert_names(str(info.value), "unknown built-in model 'paper:ex-linaer'")
    for name in BUILTIN_MODELS:
        assert name in info.value.fix


@pytest.mark.parametrize(("changes", "fragments"), [
    ({"masses": []}, ["masses = []", "non-empty list"]),
    ({"friction": []}, ["friction = []"]),
    ({"rest_lengths": []}, ["rest_lengths = []"]),
    ({"name": 3}, ["name = 3", "must be a string"]),
    ({"description": ["x"]}, ["description = ['x']", "must be a string"]),
])
def test_malformed_containers(tmp_path: Path, changes: dict, fragments: list[str]) -> None:
    assert_names(load_error(tmp_path, variant(**changes), ModelError), *fragments)


def test_model_from_dict_reports_without_path() -> None:
    with pytest.raises(ModelError, match=r"^masses\[1\] = -1: masses must be > 0 \(eq:massmatrix\)$"):
        model_from_dict(variant(masses=[1, -1, 1]))


def test_one_friction_law_for_all_blocks(tmp_path: Path) -> None:
    for friction in ("v + v**3", ["v + v**3"]):
        model = load_model(write_model(tmp_path, variant(friction=friction)))
        assert all(sp.simplify(law.expr - (sp.Symbol("v", real=True) + sp.Symbol("v", real=True) ** 3)) == 0
                   for law in model.friction)
        assert len(model.friction) == 3


# ----------------------------------------------------------------------------- shipped models

SHIPPED = sorted(MODELS_DIR.glob("*.toml"))


def test_models_directory_is_not_empty() -> None:
    assert len(SHIPPED) >= 2


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_every_shipped_model_loads(path: Path) -> None:
    model = load_model(path)
    assert model.n >= 2
    # the numeric side works too: one evaluation of the reduced right-hand side is finite
    y = model.initial_reduced()
    assert np.all(np.isfinite(model.reduced_rhs(0.3, y)))


def _same_model(a, b) -> None:
    assert a.n == b.n
    for ma, mb in zip(a.masses, b.masses):
        assert sp.simplify(ma - mb) == 0
    assert sp.simplify(a.period - b.period) == 0
    if a.n <= SYMBOLIC_MAX_N:
        assert sp.simplify(sp.Matrix(a.stiffness_matrix()) - sp.Matrix(b.stiffness_matrix())) == sp.zeros(a.n - 1)
    else:  # long chains have no symbolic A_sh: compare the data it is built from
        assert sp.sympify(a.stiffness) == sp.sympify(b.stiffness), (a.stiffness, b.stiffness)
    for La, Lb in zip(a.rest_length_exprs, b.rest_length_exprs, strict=True):
        assert sp.simplify(La - Lb) == 0, (La, Lb)
    for fa, fb in zip(a.friction, b.friction, strict=True):
        assert sp.simplify(fa.expr - fb.expr) == 0, (fa.expr, fb.expr)
    assert (a.initial is None) == (b.initial is None)
    if a.initial is not None:
        # the file writes 1/6 as a 16-digit decimal: equal to double rounding
        np.testing.assert_allclose(a.initial.x, b.initial.x, rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(a.initial.v, b.initial.v, rtol=1e-15, atol=1e-15)


@pytest.mark.parametrize("filename", sorted(MODEL_FILE_TWINS))
def test_model_files_equal_their_twins_in_examples(filename: str) -> None:
    """Every models/*.toml that proofs_check.examples also defines is the same model."""
    _same_model(load_model(MODELS_DIR / filename), MODEL_FILE_TWINS[filename]())


def test_every_twin_names_a_shipped_file() -> None:
    assert set(MODEL_FILE_TWINS) <= {p.name for p in SHIPPED}


def test_same_model_comparison_detects_a_difference(tmp_path: Path) -> None:
    # the comparison above can fail: a file with mu_2 = 2 + sin differs from ex_linear
    text = (MODELS_DIR / "paper-ex-linear.toml").read_text(encoding="utf-8").replace(
        '"(2 - sin(2*pi*t))*v"', '"(2 + sin(2*pi*t))*v"')
    path = tmp_path / "altered.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(AssertionError):
        _same_model(load_model(path), ex_linear())


@pytest.mark.parametrize("name", sorted(BUILTIN_MODELS))
def test_builtin_names_load(name: str) -> None:
    assert load_model(name).name == name


def test_explicit_1000_link_file_is_the_template_model(tmp_path):
    # a generated file: one rest length per link, equal up to their numbers, as a script writes them
    n = 1000
    common = (f'period = 1\nmasses = [{", ".join(["1"] * n)}]\nstiffness = 10\n'
              'friction = "(1 + 0.5*sin(2*pi*t))*v + 0.3*v**3"\n')
    explicit = tmp_path / "explicit.toml"
    explicit.write_text(common + "rest_lengths = [" + ", ".join(f'"0.2*sin(2*pi*t - 2*pi*{i}/{n})"'
                                                              for i in range(1, n)) + "]\n")
    template = tmp_path / "template.toml"
    template.write_text(common + 'rest_lengths = "0.2*sin(2*pi*t - 2*pi*i/n)"\n')
    a = load_model(explicit)  # its speed (O(n), one template) is benchmarks/bench_cycle.py --files's
    b = load_model(template)
    assert a.n == b.n and a.masses == b.masses and a.stiffness == b.stiffness and a.friction == b.friction
    for t in (0.0, 0.137, 0.5, 0.91):
        np.testing.assert_allclose(a.L(t), b.L(t), rtol=0, atol=1e-15)
    # the members are the exact expressions of the template's links, built on demand
    from proofs_check.symbols import I_SYM, N_SYM
    for i in (0, 499, 998):
        assert sp.simplify(a.rest_lengths[i] - b.rest_length_template.subs({I_SYM: i + 1, N_SYM: n})) == 0
    assert all("frequency test" in a.validation[f"rest_lengths[{i}]"] for i in range(n - 1))


def test_a_family_member_that_is_not_periodic_is_named(tmp_path):
    texts = [f'"0.2*sin(2*pi*t - {i}/7)"' for i in range(1, 9)] + ['"0.2*sin(3*t - 1/7)"']
    f = tmp_path / "bad.toml"
    f.write_text('period = 1\nmasses = [' + ", ".join(["1"] * 10) + ']\nstiffness = 1\nfriction = "v"\n'
                 f'rest_lengths = [{", ".join(texts)}]\n')
    with pytest.raises(ModelError, match=r"rest_lengths\[8\].*not T-periodic"):
        load_model(f)
