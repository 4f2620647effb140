"""The independent re-checker (proofs_check.recheck): it confirms true witnesses, rejects tampered ones,
lists what it cannot decide, reads hostile text without running it, and imports no sympy."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import sympy as sp

from proofs_check import recheck, witnesses
from proofs_check.checks.symbolic.algebra import is_zero, row_witness
from proofs_check.claims.registry import Check, rechecked
from proofs_check.config import RunConfig
from proofs_check.recheck import NOT_RECHECKED, RECHECKED, REJECTED, recheck_witness
from proofs_check.results import CheckResult, Method, Status, Strength, Verdict
from proofs_check.witnesses import Witness


def identity(expr: str, **extra) -> dict:
    return {"kind": "identity", "expr": expr, "equals": "0", **extra}


TRUE_IDENTITIES = [
    "(x + y)**2 - x**2 - 2*x*y - y**2",
    "sin(a)**2 + cos(a)**2 - 1",
    "1/(x + 1) - 1/(1 + x) + sqrt(2)**2/x - 2/x",
    "x**(3/2)*x**(1/2) - x**2",
    "I**2 + 1",
    # the generic row of (P P^T - lambda_j) v_j = 0 (stmt:eig-PPT), by the addition formulas
    "-sin((i - 1)*theta) + 2*sin(i*theta) - sin((i + 1)*theta) - (2 - 2*cos(theta))*sin(i*theta)",
    "2 - 2*cos(pi*j/n) - 4*sin(pi*j/(2*n))**2",
    "cos(a/2)**2 - (1 + cos(a))/2",
]


@pytest.mark.parametrize("expr", TRUE_IDENTITIES)
def test_true_identities_are_rechecked(expr: str) -> None:
    assert recheck_witness(identity(expr, integer=["i", "j", "n"])).status == RECHECKED


@pytest.mark.parametrize(("expr", "tampered"), [
    ("(x + y)**2 - x**2 - 2*x*y - y**2", "(x + y)**2 - x**2 - 3*x*y - y**2"),          # a coefficient
    ("(x + y)**2 - x**2 - 2*x*y - y**2", "(x + y)**3 - x**2 - 2*x*y - y**2"),          # an exponent
    ("sin(a)**2 + cos(a)**2 - 1", "sin(a)**2 + cos(b)**2 - 1"),                         # a substitution
    ("2 - 2*cos(pi*j/n) - 4*sin(pi*j/(2*n))**2", "2 - 2*cos(pi*j/n) - 4*sin(pi*j/(3*n))**2"),
    ("-sin((i - 1)*theta) + 2*sin(i*theta) - sin((i + 1)*theta) - (2 - 2*cos(theta))*sin(i*theta)",
     "-sin((i - 1)*theta) + 2*sin(i*theta) - sin((i + 2)*theta) - (2 - 2*cos(theta))*sin(i*theta)"),
    ("1/(x + 1) - 1/(1 + x)", "1/(x + 1) - 1/(1 + x) + 1/10**40"),                      # off by 1e-40
])
def test_a_changed_witness_is_rejected(expr: str, tampered: str) -> None:
    assert recheck_witness(identity(expr, integer=["i", "j", "n"])).status == RECHECKED
    out = recheck_witness(identity(tampered, integer=["i", "j", "n"]))
    assert out.status == REJECTED, out


def test_an_identity_beyond_the_trusted_relations_is_not_rechecked() -> None:
    # true (cos(2a) = cos^2 a - sin^2 a is used, but exp(log x) = x is not a trusted relation)
    out = recheck_witness(identity("exp(log(x)) - x", positive=["x"]))
    assert out.status == NOT_RECHECKED and "do not reduce" in out.why


def test_counterexamples() -> None:
    ok = {"kind": "counterexample", "expr": "x**2 - 2*y", "point": {"x": "1/3", "y": "1"},
          "value": "-1.88888888888888888888888888889"}
    assert recheck_witness(ok).status == RECHECKED
    moved = {**ok, "point": {"x": "1/2", "y": "1"}}
    assert recheck_witness(moved).status == REJECTED
    zero = {**ok, "point": {"x": "2", "y": "2"}, "value": "0"}
    assert recheck_witness(zero).status == REJECTED
    missing = {**ok, "point": {"x": "1/3"}}
    assert recheck_witness(missing).status == REJECTED


def test_matrix_identities_use_only_the_stated_facts() -> None:
    w = {"kind": "matrix-identity", "expr": "T(T(P)*A*P*x) - T(x)*T(P)*A*P", "matrices": ["P", "A", "x"],
         "symmetric": ["A"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "symmetric": []}).status == REJECTED       # A^T = A was needed
    w = {"kind": "matrix-identity", "expr": "A*P*one + inv(M)*M*x - x + 2*T(one)*T(P)/2",
         "matrices": ["A", "P", "one", "M", "x"], "annihilates": [["P", "one"]]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "annihilates": []}).status == REJECTED
    assert recheck_witness({**w, "expr": "A*P*x"}).status == REJECTED


@pytest.mark.parametrize("text", ["__import__('os').system('true')", "x.real", "[1, 2]", "lambda: 0", "x if y else z",
                                  "x**1000", "(" * 400 + "x" + ")" * 400, "F(t)", "1.5*x - 1.5*x"])
def test_hostile_or_unsupported_text_is_not_rechecked_and_nothing_runs(text: str) -> None:
    out = recheck_witness(identity(text))
    assert out.status in (NOT_RECHECKED, REJECTED) and out.status != RECHECKED


def test_unknown_kinds_are_listed_not_counted() -> None:
    out = recheck.recheck_check({"witnesses": [identity("x - x"), {"kind": "sum", "G": "k"}]})
    assert out.status == NOT_RECHECKED and "1 of 2" in out.why
    assert recheck.recheck_check({"witnesses": []}).status == NOT_RECHECKED


def test_the_engine_exports_what_the_rechecker_confirms() -> None:
    t, v = sp.symbols("t v", real=True)
    m = sp.Symbol("m", positive=True)
    F = sp.Function("F")(t, v)
    with witnesses.recording() as log:
        assert is_zero((m * v + sp.Derivative(F, v)) * (v + 1) - m * v ** 2 - m * v - (v + 1) * sp.Derivative(F, v))
        assert is_zero(sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1)
        assert row_witness(m * v - F + 2)  # a nonzero residual: its point is a counterexample
    kinds = [w.kind for w in log.witnesses]
    assert kinds == ["identity", "identity", "counterexample"], kinds
    for w in log.witnesses:
        assert recheck_witness(w.as_json()).status == RECHECKED, w


def test_a_rejected_witness_makes_the_check_undetermined() -> None:
    def check_lying(cfg: RunConfig) -> Verdict:
        witnesses.record(Witness("identity", {"expr": "x - 1", "equals": "0"}))
        return Verdict(Status.HOLDS, "n = 2..12", "x - 1 = 0 (wrongly)", strength=Strength.FINITE)

    def check_true(cfg: RunConfig) -> Verdict:
        witnesses.record(Witness("identity", {"expr": "x - x**2/x", "equals": "0"}))
        return Verdict(Status.HOLDS, "n = 2..12", "x - x^2/x = 0", strength=Strength.FINITE)

    lying = Check("check_lying", Method.SYMBOLIC, check_lying).run(RunConfig())
    assert lying.status is Status.UNDETERMINED and lying.rechecked is False
    assert "re-checker rejects" in lying.evidence
    true = Check("check_true", Method.SYMBOLIC, check_true).run(RunConfig())
    assert true.status is Status.HOLDS and true.rechecked is True and len(true.witnesses) == 1


def test_evidence_checks_keep_no_witness() -> None:
    result = CheckResult.stamp(Verdict(Status.HOLDS, "400 models", "ran"), name="c", method=Method.NUMERIC)
    log = witnesses.Log()
    log.add(Witness("identity", {"expr": "x - 1"}))
    assert rechecked(result, log) is result


def test_the_caps_count_what_they_omit() -> None:
    log = witnesses.Log()
    log.add(Witness("identity", {"expr": "x" * (witnesses.MAX_WITNESS_CHARS + 1)}))
    log.add(Witness("identity", {"expr": "x - x"}))
    log.add(Witness("identity", {"expr": "x - x"}))  # a repeat is kept once
    assert log.omitted == 1 and len(log.witnesses) == 1


def test_the_rechecker_imports_no_sympy(tmp_path) -> None:
    (tmp_path / "eq.x.json").write_text(json.dumps({"claim": "eq:x", "checks": {"c": {"witnesses": [
        identity("(x + 1)**2 - x**2 - 2*x - 1")]}}}))
    code = ("import sys; from verify.cli import main; rc = main(['recheck', sys.argv[1]]); "
            "assert 'sympy' not in sys.modules, 'sympy was imported'; "
            "assert not any(m.startswith('proofs_check.checks') for m in sys.modules); sys.exit(rc)")
    proc = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "eq:x" in proc.stdout and "1 claims rechecked" in proc.stdout


def test_recheck_cli_exit_codes(tmp_path, capsys) -> None:
    from verify.cli import main

    doc = {"claim": "eq:x", "checks": {"c": {"witnesses": [identity("(x + 1)**2 - x**2 - 2*x - 1")]}}}
    (tmp_path / "eq.x.json").write_text(json.dumps(doc))
    assert main(["recheck", str(tmp_path)]) == 0
    doc["checks"]["c"]["witnesses"][0]["expr"] = "(x + 1)**2 - x**2 - 3*x - 1"  # one coefficient changed
    (tmp_path / "eq.x.json").write_text(json.dumps(doc))
    assert main(["recheck", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    assert "eq:x" in out and "rejected" in out
    assert main(["recheck", str(tmp_path / "missing")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a directory" in err


def test_witness_files_round_trip_through_the_rechecker(tmp_path) -> None:
    from proofs_check.results import ClaimResult, Kind
    from verify.render.witnesses import render_witnesses, witness_file_name

    def check_true(cfg: RunConfig) -> Verdict:
        assert is_zero((sp.Symbol("x") + 1) ** 2 - sp.Symbol("x") ** 2 - 2 * sp.Symbol("x") - 1)
        return Verdict(Status.HOLDS, "general n", "an identity", strength=Strength.PROOF)

    check = Check("check_true", Method.SYMBOLIC, check_true).run(RunConfig())
    claim = ClaimResult(id="eq:demo", kind=Kind.EQUATION, section="s", title="t", printed="p", checks=(check,),
                        status=Status.HOLDS, strength=Strength.PROOF)
    assert claim.rechecked is True and witness_file_name("eq:demo") == "eq.demo.json"
    files = render_witnesses([claim])
    assert list(files) == ["eq.demo.json"]
    (tmp_path / "eq.demo.json").write_text(files["eq.demo.json"])
    assert recheck.recheck_tree(tmp_path)["eq:demo"].status == RECHECKED
    tampered = files["eq.demo.json"].replace("2*x", "3*x")
    assert tampered != files["eq.demo.json"]
    (tmp_path / "eq.demo.json").write_text(tampered)
    assert recheck.recheck_tree(tmp_path)["eq:demo"].status == REJECTED


def test_signs_of_constants() -> None:
    from proofs_check.checks.symbolic.inequalities import constant_sign

    with witnesses.recording() as log:
        assert constant_sign(sp.pi - sp.Rational(355, 113)) == -1
        assert constant_sign(4 * (1 - sp.cos(sp.pi / 7)) - sp.Rational(1, 2)) == -1
        assert constant_sign(sp.exp(-60)) == 1
    signs = [w.as_json() for w in log.witnesses if w.kind == "sign"]
    assert len(signs) == 3
    for w in signs:
        assert recheck_witness(w).status == RECHECKED, w
        assert recheck_witness({**w, "sign": -w["sign"]}).status == REJECTED
    tiny = "1/1" + "0" * 3000  # 1e-3000, as sympy prints a rational: the sign of pi - 355/113 is kept
    assert recheck_witness({"kind": "sign", "expr": f"pi - 355/113 + {tiny}", "sign": -1}).status == RECHECKED
    assert recheck_witness({"kind": "sign", "expr": f"{tiny}", "sign": 1}).status == RECHECKED
    assert recheck_witness({"kind": "sign", "expr": "x - 1", "sign": 1}).status == REJECTED


def test_integral_witnesses_and_their_tampering() -> None:
    w = {"kind": "integral", "integrand": "sin(W*(t - s))*cos(W*s)", "variable": "s", "lower": "0", "upper": "t",
         "antiderivative": "s*sin(W*t)/2 + cos(W*t - 2*W*s)/(4*W)", "value": "t*sin(W*t)/2", "positive": ["W"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "value": "t*sin(W*t)/3"}).status == REJECTED            # a coefficient
    assert recheck_witness({**w, "antiderivative": "s*sin(W*t)/2"}).status == REJECTED  # a term dropped
    assert recheck_witness({**w, "upper": "2*t"}).status == REJECTED                     # a bound moved


def test_the_resonance_integrals_export_rechecked_integrals() -> None:
    from proofs_check.checks.symbolic import s4_resonance

    with witnesses.recording() as log:
        s4_resonance.resonance_integral(lambda s: s4_resonance.OMEGA * s)
    kinds = sorted(w.kind for w in log.witnesses)
    assert "integral" in kinds, kinds
    for w in log.witnesses:
        assert recheck_witness(w.as_json()).status == RECHECKED, w


def test_nonnegative_witnesses() -> None:
    from proofs_check.checks.symbolic.s2_model import sign_or_witness

    k, m = sp.symbols("k m", positive=True)
    with witnesses.recording() as log:
        assert sign_or_witness(k / (2 * m) + m * k ** 2 + sp.exp(-k), [], strict=True)[0] is True
    (w,) = [w.as_json() for w in log.witnesses if w.kind == "nonnegative"]
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "expr": "k/(2*m) - m*k**2"}).status == REJECTED  # negative for large k
    assert recheck_witness({**w, "expr": "k/(2*m) + m*k**2", "positive": ["k"]}).status != RECHECKED  # m's sign
    assert recheck_witness({"kind": "nonnegative", "expr": "0", "strict": True, "positive": []}).status != RECHECKED


def test_a_scalar_product_equals_its_transpose_only_when_the_shapes_say_so() -> None:
    w = {"kind": "matrix-identity", "expr": "T(u)*X*w - T(w)*T(X)*u", "matrices": ["u", "X", "w"],
         "shapes": {"u": ["n", "1"], "X": ["n", "n"], "w": ["n", "1"]}}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "shapes": {"u": ["n", "k"], "X": ["n", "n"], "w": ["n", "k"]}}).status == REJECTED
    n = sp.Symbol("n", integer=True, positive=True)
    u, v = sp.MatrixSymbol("u", n, 1), sp.MatrixSymbol("v", n, 1)
    A = sp.MatrixSymbol("A", n, n)
    from proofs_check.checks.symbolic.witness_export import record_matrix_zero

    with witnesses.recording() as log:
        record_matrix_zero(u.T * A * v - v.T * A * u, symmetric=("A",))
    assert recheck_witness(log.witnesses[0].as_json()).status == RECHECKED


def test_inverse_of_a_transpose() -> None:
    w = {"kind": "matrix-identity", "expr": "inv(T(M))*T(M)*x - x", "matrices": ["M", "x"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "expr": "inv(T(M))*M*x - x"}).status == REJECTED           # M not symmetric
    assert recheck_witness({**w, "expr": "inv(T(M))*M*x - x", "symmetric": ["M"]}).status == RECHECKED


def test_matrix_identities_with_scalar_monomials() -> None:
    w = {"kind": "matrix-identity", "expr": "(1/m)*P*x*m - P*x + 2*A/(2*m*k) - A*k**(-1)/m", "matrices": ["P", "x", "A"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "expr": "(1/m)*P*x - P*x"}).status == REJECTED
    assert recheck_witness({**w, "expr": "P*x/(m + 1)"}).status == NOT_RECHECKED


REPORTS = __import__("pathlib").Path(__file__).resolve().parents[1] / "reports"


def test_the_committed_run_has_no_rejected_witness() -> None:
    """Two engines agree on the committed reports: no check's witness was rejected (a rejection would make it
    undetermined, and means a bug in sympy, in a check's use of it, or in an export)."""
    data = json.loads((REPORTS / "claims.json").read_text(encoding="utf-8"))
    rejected = [(c["id"], k["name"], k["recheck"]) for c in data["claims"] for k in c["checks"] if k["rechecked"] is False]
    assert not rejected, rejected
    rechecked = [k for c in data["claims"] for k in c["checks"] if k["rechecked"] is True]
    assert rechecked, "no check of the committed run was rechecked"


def test_verify_recheck_on_the_committed_witnesses(tmp_path, capsys) -> None:
    from verify.cli import main

    assert main(["recheck", str(REPORTS / "witnesses")]) == 0
    out = capsys.readouterr().out
    assert "rejected" not in out.splitlines()[-1].split(",")[0]
    # one changed coefficient in a copy makes it exit 1 and name the claim
    files = sorted((REPORTS / "witnesses").glob("*.json"))
    target = next(p for p in files if '"kind": "identity"' in p.read_text(encoding="utf-8"))
    doc = json.loads(target.read_text(encoding="utf-8"))
    for entry in doc["checks"].values():
        for w in entry["witnesses"]:
            if w["kind"] == "identity":
                w["expr"] = f"({w['expr']}) + 1/3"
                break
        else:
            continue
        break
    (tmp_path / target.name).write_text(json.dumps(doc), encoding="utf-8")
    assert main(["recheck", str(tmp_path)]) == 1
    assert doc["claim"] in capsys.readouterr().out


def test_abs_in_counterexamples_and_as_an_atom() -> None:
    ok = {"kind": "counterexample", "expr": "c**2*q - q*Abs(c)", "point": {"c": "-2", "q": "1"},
          "value": "2.00000000000000000000000000000"}
    assert recheck_witness(ok).status == RECHECKED
    assert recheck_witness({**ok, "value": "6.00000000000000000000000000000"}).status == REJECTED  # Abs dropped
    assert recheck_witness(identity("Abs(x)*(y + 1) - Abs(x)*y - Abs(x)")).status == RECHECKED
    assert recheck_witness(identity("Abs(x) - x")).status == REJECTED


def test_a_counterexample_at_an_exact_irrational_point() -> None:
    w = {"kind": "counterexample", "expr": "t*sin(t) - 1", "point": {"t": "pi/4"},
         "value": "-0.444639632730204219123014876242"}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "point": {"t": "pi/3"}}).status == REJECTED
    assert recheck_witness({**w, "point": {"t": "pi*s"}}).status == REJECTED


def test_a_cached_step_is_witnessed_in_every_check_that_uses_it() -> None:
    calls = []

    @witnesses.cached()
    def step(x: int) -> int:
        calls.append(x)
        witnesses.record(Witness("identity", {"expr": f"{x} - {x}", "equals": "0"}))
        return x

    with witnesses.recording() as first:
        step(3)
    with witnesses.recording() as second:
        step(3)
    assert calls == [3]  # computed once
    assert [w.data for w in first.witnesses] == [w.data for w in second.witnesses] == [{"expr": "3 - 3", "equals": "0"}]


@pytest.mark.parametrize("doc", ['{"claim": "eq:x", "checks": [1, 2]}', '{"claim": "eq:x", "checks": {"c": 3}}',
                                 '{"claim": "eq:x", "checks": {"c": {"witnesses": [7]}}}',
                                 '{"claim": "eq:x", "checks": {"c": {"witnesses": "x"}}}', "[" * 100_000 + "]" * 100_000,
                                 '{"claim": "eq:x", "checks": {"c": {"witnesses": [{"kind": "identity", "expr": "'
                                 + "-" * 5000 + 'x"}]}}}'])
def test_malformed_witness_files_are_answered_not_crashed_on(tmp_path, capsys, doc: str) -> None:
    from verify.cli import main

    (tmp_path / "eq.x.json").write_text(doc)
    assert main(["recheck", str(tmp_path)]) in (0, 1)
    assert "Traceback" not in capsys.readouterr().err


def test_an_integral_witness_names_two_latex_symbols_apart() -> None:
    """The parts of an integral witness are exported one by one: two LaTeX-named symbols get one name each
    for all the parts (exported alone, each would be _s0, and the re-checker would take them for one)."""
    import sympy as sp

    from proofs_check.checks.symbolic.witness_export import record_integral
    from proofs_check.witnesses import recording

    x = sp.Symbol("x", real=True)
    mu, om = sp.Symbol(r"\hat{\mu}", positive=True), sp.Symbol(r"\omega", positive=True)
    with recording() as log:
        # int_0^omega mu dx = mu omega, the integrand holding only mu and the bound only omega
        record_integral(mu, x, sp.Integer(0), om, mu * x, mu * om)
    (w,) = log.witnesses
    assert w.kind == "integral" and w.data["integrand"] != w.data["upper"]
    assert recheck.recheck_witness(w.as_json()).status == recheck.RECHECKED
    # the control: a value that swaps the roles is rejected
    with recording() as log:
        record_integral(mu, x, sp.Integer(0), om, mu * x, mu * mu)
    assert recheck.recheck_witness(log.witnesses[0].as_json()).status == recheck.REJECTED
