"""Hostile and careless input: the parser, the loader and the file output.

Invariants, on generated input: :func:`parse_expression` and :func:`model_from_dict`/:func:`load_model`
return a value or raise the project's error (a :class:`MasseraCheckError`), never another exception,
and within a bounded time; ``python -m verify model FILE --data-only`` exits 0 or 2 with no traceback,
under a memory limit and a timeout, creating no file. Plus one regression test per concrete input of
a hostile-input review that concerns the input layer or file output.
"""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from proofs_check.errors import ExpressionError, MasseraCheckError, ModelError
from proofs_check.expressions import MAX_DEGREE, parse_expression
from proofs_check.modelfile import load_model, model_from_dict

ROOT = Path(__file__).resolve().parent.parent
#: a generous bound on one parse or load: the limits make each take milliseconds; this only
#: turns a hang (an unbounded parse or load) into a failure instead of a stuck CI job
HANG_SECONDS = 20
#: the address-space limit of the CLI subprocesses: unbounded inputs once reached 7.4 GB
SUBPROCESS_MEMORY = 2 * 1024**3
SUBPROCESS_TIMEOUT = 60

VALID = {"period": 1, "masses": [1, 1], "stiffness": 1, "rest_lengths": ["1 + sin(2*pi*t)"], "friction": "v"}


@contextlib.contextmanager
def time_bound(seconds: float = HANG_SECONDS):
    """Fail (TimeoutError) if the block runs longer than ``seconds`` (SIGALRM; main thread only)."""
    def on_alarm(signum, frame):
        raise TimeoutError(f"did not finish within {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


# ------------------------------------------------------------------ strategies
ATOMS = st.sampled_from(["v", "t", "i", "n", "pi", "E", "1", "2.5", "0", "1e300", "1e-300", "x", "foo"])
FUNCS = st.sampled_from(["sin", "cos", "tan", "exp", "log", "sqrt", "atan", "tanh", "sinh", "cosh", "abs", "sign",
                         "eval", "__import__", "open", "getattr"])
OPS = st.sampled_from(["+", "-", "*", "/", "**", "@", "//", "%", "^", "&", "|", "<<", "==", " and ", ","])


def expression_texts() -> st.SearchStrategy[str]:
    """Expression strings, valid and hostile: random trees over the whitelist and outside it, deep
    nesting, towers of powers, long products, dunder attributes, lambdas, unicode, empty, very long."""
    tree = st.recursive(
        ATOMS,
        lambda inner: st.one_of(
            st.tuples(inner, OPS, inner).map(lambda p: f"({p[0]}{p[1]}{p[2]})"),
            st.tuples(FUNCS, inner).map(lambda p: f"{p[0]}({p[1]})"),
            st.tuples(inner, st.integers(-3, 200)).map(lambda p: f"({p[0]})**{p[1]}"),
        ),
        max_leaves=12,
    )
    hostile = st.one_of(
        st.integers(1, 3000).map(lambda d: "(" * d + "v" + ")" * d),
        st.integers(2, 6).map(lambda d: "(" * d + "1+t" + "".join(")**100" for _ in range(d))),
        st.integers(2, 1200).map(lambda k: "*".join(["v"] * k)),
        st.integers(1, 12).map(lambda k: "sin(" * k + "2*pi*t" + ")" * k),
        st.sampled_from(["__import__('os').system('true')", "v.__class__", "(lambda: 1)()", "[v for v in t]",
                         "v if t else 1", "'v'", "f'{v}'", "v[0]", "exp(exp(exp(1000)))*v", "9**9**9",
                         "10**300*10**300", "sqrt(-1)", "v/(v-1)", "\ufeffv", "v\x00", "ν*v", "1" * 5000,
                         "(sin(t)+cos(t))**100", "", "   ", "v" * 3000, "tan(pi/2)", "1e400", "-" * 500 + "v"]),
        st.text(max_size=80),
    )
    return st.one_of(tree, hostile)


def model_dicts() -> st.SearchStrategy[dict]:
    """Model tables: the valid one with one or two fields replaced by something drawn (hostile or not)."""
    values = st.one_of(
        expression_texts(),
        st.integers(-10**6, 10**6),
        st.floats(allow_nan=True, allow_infinity=True),
        st.lists(expression_texts(), max_size=5),
        st.lists(st.lists(st.integers(-3, 3), max_size=4), max_size=4),
        st.dictionaries(st.sampled_from(["x", "v", "y"]), st.lists(st.integers(-2, 2), max_size=3), max_size=3),
        st.none(), st.booleans(),
        st.integers(0, 200).map(lambda d: [[[]]] if d == 0 else eval("[" * d + "]" * d)),  # noqa: S307 - literal
    )
    keys = st.sampled_from(["period", "masses", "stiffness", "rest_lengths", "friction", "initial", "name", "extra"])
    return st.dictionaries(keys, values, max_size=2).map(lambda upd: {k: v for k, v in {**VALID, **upd}.items()
                                                                      if v is not None})


# ------------------------------------------------------------------ properties
@settings(max_examples=150, suppress_health_check=[HealthCheck.too_slow])
@given(expression_texts())
def test_parser_returns_or_raises_the_projects_error(text: str) -> None:
    with time_bound():
        try:
            expr = parse_expression(text, variables=("t", "v"), where="friction[0]")
        except MasseraCheckError as exc:
            assert "friction[0]" in str(exc) or "empty" in str(exc), str(exc)
            assert "\n" not in exc.one_line()
            return
    assert isinstance(expr, sp.Expr)
    assert expr.free_symbols <= {sp.Symbol("t", real=True), sp.Symbol("v", real=True)}


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(model_dicts())
def test_loader_returns_or_raises_the_projects_error(data: dict) -> None:
    with time_bound():
        try:
            model_from_dict(data)
        except MasseraCheckError as exc:
            assert "\n" not in exc.one_line()


@settings(max_examples=40, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.one_of(st.binary(max_size=300),
                 st.text(max_size=300).map(lambda s: s.encode("utf-8", "surrogatepass")),
                 st.integers(0, 400).map(lambda k: (Path(ROOT / "models" / "paper-ex-linear.toml").read_bytes()
                                                    [:k]))))
def test_toml_texts_load_or_raise_the_projects_error(tmp_path: Path, raw: bytes) -> None:
    path = tmp_path / "fuzz.toml"
    path.write_bytes(raw)
    with time_bound():
        try:
            load_model(path)
        except MasseraCheckError:
            pass


# ------------------------------------------------------------------ the CLI in a subprocess
def _limits() -> None:  # runs in the child before exec
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (SUBPROCESS_MEMORY, SUBPROCESS_MEMORY))


def run_cli(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "verify", *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=SUBPROCESS_TIMEOUT, preexec_fn=_limits, check=False)


def toml(**fields: str) -> str:
    base = {"period": "1", "masses": "[1, 1]", "stiffness": "1", "rest_lengths": '["1 + sin(2*pi*t)"]',
            "friction": '"v"'}
    base.update(fields)
    return "".join(f"{k} = {v}\n" for k, v in base.items())


HOSTILE_FILES = {
    "tower": toml(rest_lengths='["(((1+t)**100)**100)**100"]'),
    "product": toml(friction='"' + "*".join(["v"] * 901) + '"'),
    "trig-power": toml(rest_lengths='["(sin(t)+cos(t))**100"]'),
    "nested-sin": toml(rest_lengths='["' + "sin(" * 10 + "2*pi*t" + ")" * 10 + '"]'),
    "template-pole": toml(masses="[1, 1, 1, 1, 1, 1, 1]", rest_lengths='"sin(2*pi*t)/(i-5)"'),
    "tan": toml(rest_lengths='["tan(pi*t)"]'),
    "deep": "a = " + "[" * 100_000 + "]" * 100_000 + "\n",
    "bigint": toml(stiffness="1" + "0" * 5000),
    "expexp": toml(masses='["exp(exp(exp(1000)))", 1]'),
    "matmul": toml(friction='"v @ v"'),
    # stiffness = 1e299 loads in milliseconds (test_huge_stiffness_loads_quickly); `verify model` then
    # spends ~45 s in describe_model's simplify of the reduced system (integer factoring of 10**299),
    # outside the input layer (the description and the numerics judge it), not run here
}


@pytest.mark.parametrize("name", sorted(HOSTILE_FILES))
def test_cli_on_hostile_files_exits_0_or_2_without_traceback(tmp_path: Path, name: str) -> None:
    (tmp_path / "m.toml").write_text(HOSTILE_FILES[name], encoding="utf-8")
    before = sorted(p.name for p in tmp_path.iterdir())
    start = time.monotonic()
    proc = run_cli(["model", "m.toml", "--data-only"], tmp_path)
    assert proc.returncode in (0, 2), proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
    if proc.returncode == 2:
        lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("verify: error:")]
        assert len(lines) == 1, proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == before, "a file was created"
    assert time.monotonic() - start < SUBPROCESS_TIMEOUT


# ------------------------------------------------------------------ regressions: expressions
def _expr_error(text: str, **kw) -> str:
    start = time.monotonic()
    with pytest.raises(ExpressionError) as info:
        parse_expression(text, where="rest_lengths[0]", **kw)
    assert time.monotonic() - start < HANG_SECONDS
    return info.value.one_line()


def test_folded_tower_of_powers_is_refused_with_the_limit() -> None:
    msg = _expr_error("(((1+t)**100)**100)**100", variables=("t",))
    assert "rest_lengths[0]" in msg and f"limit of {MAX_DEGREE}" in msg and "\n" not in msg


def test_folded_product_is_refused() -> None:
    msg = _expr_error("*".join(["v"] * 901))
    assert "degree" in msg and str(MAX_DEGREE) in msg
    assert parse_expression("*".join(["v"] * MAX_DEGREE)) == sp.Symbol("v", real=True) ** MAX_DEGREE


@pytest.mark.parametrize(("text", "words"), [("v @ v", "'@' (matrix product)"), ("v // 2", "'//' (floor division)"),
                                             ("v % 2", "'%' (modulo)")])
def test_operators_named_in_words(text: str, words: str) -> None:
    msg = _expr_error(text)
    assert words in msg and "not part of the expression language" in msg and "BinOp" not in msg


def test_huge_constant_in_a_law_is_refused() -> None:
    assert "exceeds" in _expr_error("exp(exp(exp(1000)))*v")


# ------------------------------------------------------------------ regressions: model files
def _load_error(tmp_path: Path, text: str | bytes) -> str:
    path = tmp_path / "m.toml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    start = time.monotonic()
    with pytest.raises(MasseraCheckError) as info:
        load_model(path)
    assert time.monotonic() - start < HANG_SECONDS
    return info.value.one_line()


def test_template_is_checked_on_every_link(tmp_path: Path) -> None:
    msg = _load_error(tmp_path, toml(masses="[1, 1, 1, 1, 1, 1, 1]", rest_lengths='"sin(2*pi*t)/(i-5)"'))
    assert "i = 5" in msg and "hyp:A5" in msg
    # with n = 5 the links are 1..4: no division by zero, the model loads
    load_model_text = toml(masses="[1, 1, 1, 1, 1]", rest_lengths='"sin(2*pi*t)/(i-5)"')
    (tmp_path / "ok.toml").write_text(load_model_text, encoding="utf-8")
    assert load_model(tmp_path / "ok.toml").n == 5


@pytest.mark.parametrize("law", ["tan(pi*t)", "1/sin(2*pi*t)", "1/sin(2*pi*t)**2", "log(1 + sin(2*pi*t))"])
def test_unbounded_rest_lengths_are_refused(tmp_path: Path, law: str) -> None:
    msg = _load_error(tmp_path, toml(rest_lengths=f'["{law}"]'))
    assert "rest_lengths[0]" in msg and "L^infinity" in msg and "hyp:A5" in msg


@pytest.mark.parametrize("law", ["(sin(2*pi*t)+cos(2*pi*t))**100", "sin(" * 10 + "2*pi*t" + ")" * 10,
                                 "1/(2 + sin(2*pi*t))", "tan(pi*t/4 + pi/8)**0 + sqrt(2 + cos(2*pi*t))"])
def test_periodicity_of_hard_but_valid_rest_lengths_is_decided(tmp_path: Path, law: str) -> None:
    (tmp_path / "m.toml").write_text(toml(rest_lengths=f'["{law}"]'), encoding="utf-8")
    with time_bound():
        model = load_model(tmp_path / "m.toml")
    assert "T-periodic" in model.validation["rest_lengths[0]"]


def test_periodicity_of_a_high_power_is_decided_by_the_frequency_test(tmp_path: Path) -> None:
    (tmp_path / "m.toml").write_text(toml(rest_lengths='["(sin(2*pi*t)+cos(2*pi*t))**100"]'), encoding="utf-8")
    assert "frequency test" in load_model(tmp_path / "m.toml").validation["rest_lengths[0]"]


def test_not_periodic_high_power_is_refused_by_the_grid(tmp_path: Path) -> None:
    msg = _load_error(tmp_path, toml(rest_lengths='["(sin(t)+cos(t))**100"]'))
    assert "not T-periodic" in msg and "grid" in msg


def test_deeply_nested_toml_is_one_line(tmp_path: Path) -> None:
    msg = _load_error(tmp_path, "a = " + "[" * 100_000 + "]" * 100_000 + "\n")
    assert "nested too deeply" in msg


def test_5000_digit_integer_is_one_line(tmp_path: Path) -> None:
    assert "too many digits" in _load_error(tmp_path, toml(stiffness="1" + "0" * 5000))
    with pytest.raises(ExpressionError, match="digits"):
        model_from_dict({**VALID, "stiffness": 10**5000})


def test_huge_mass_is_refused(tmp_path: Path) -> None:
    assert "masses[0]" in _load_error(tmp_path, toml(masses='["exp(exp(exp(1000)))", 1]'))


def test_one_mass_names_the_rule(tmp_path: Path) -> None:
    msg = _load_error(tmp_path, toml(masses="[1]", rest_lengths="[]"))
    assert "n >= 2 blocks" in msg and "rest_lengths" not in msg


def test_bom_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "m.toml"
    path.write_bytes(b"\xef\xbb\xbf" + toml().encode("utf-8"))
    assert load_model(path).n == 2


def test_path_kinds_have_their_own_messages(tmp_path: Path) -> None:
    (tmp_path / "dir").mkdir()
    os.mkfifo(tmp_path / "fifo")
    cases = {str(tmp_path / "dir"): "is a directory", str(tmp_path / "fifo"): "FIFO", "": "empty",
             str(tmp_path / "absent.toml"): "does not exist"}
    for source, fragment in cases.items():
        with pytest.raises(ModelError) as info:
            with time_bound(10):
                load_model(source)
        assert fragment in str(info.value), (source, str(info.value))


def test_huge_stiffness_loads_quickly(tmp_path: Path) -> None:
    (tmp_path / "m.toml").write_text(toml(stiffness="1e299"), encoding="utf-8")
    start = time.monotonic()
    model = load_model(tmp_path / "m.toml")
    assert model.k_scalar == pytest.approx(1e299, rel=1e-12)
    assert time.monotonic() - start < HANG_SECONDS


def test_chain_1000_records_how_its_template_was_checked() -> None:
    model = load_model(ROOT / "models" / "chain-1000.toml")
    assert model.validation["rest_lengths (template)"].startswith("T-periodic: frequency test (every link)")


# ------------------------------------------------------------------ regressions: the CLI and files
def test_negative_seed_is_a_usage_error(tmp_path: Path) -> None:
    proc = run_cli(["model", "paper:ex-linear", "--data-only", "--seed", "-1"], tmp_path)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and "--seed" in proc.stderr


@pytest.mark.parametrize("target", ["/", "/etc", "/usr/share/x", "/proc/self", "FILE", ""])
def test_report_refuses_system_and_non_directories(tmp_path: Path, target: str) -> None:
    from verify.cli import main

    if target == "FILE":
        target = str(tmp_path / "a-file")
        Path(target).write_text("x", encoding="utf-8")
    with pytest.raises(SystemExit) if target == "" else contextlib.nullcontext():
        assert main(["model", "paper:ex-linear", "--report", target]) == 2


def test_out_refuses_root(capsys) -> None:
    from verify.cli import main

    assert main(["--out", "/", "--no-pdf"]) == 2
    assert "root directory" in capsys.readouterr().err


def test_model_report_does_not_follow_a_symlink_in_the_directory(tmp_path: Path) -> None:
    victim = tmp_path / "victim"
    victim.write_text("precious", encoding="utf-8")
    out = tmp_path / "rep"
    out.mkdir()
    (out / "model.json").symlink_to(victim)
    proc = run_cli(["model", "paper:ex-linear", "--report", str(out)], tmp_path)
    assert proc.returncode == 2 and "symbolic link" in proc.stderr and "Traceback" not in proc.stderr
    assert victim.read_text(encoding="utf-8") == "precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep", "victim"]
    assert not [p for p in out.iterdir() if p.name.startswith(".verify-")], "the private directory was left"
