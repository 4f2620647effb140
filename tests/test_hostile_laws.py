"""Laws outside the hypotheses get verdicts, never tracebacks; bounded work; no gait where none exists.

Each hostile input (Coulomb friction, singular and complex-valued laws, anti-damping, a law that
is not T-periodic, towers and long sums) is checked through the library (the verdict of each of
(A1)-(A4), (A4*) with its witness) and, for a handful, through ``python -m verify`` in a subprocess
with a timeout: a valid model file gets its verdicts (exit 0), a command it cannot serve a one-line
error (exit 2), never a traceback, in bounded time.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy as sp

from proofs_check.friction import FrictionLaw
from proofs_check.hypotheses import check_hypotheses
from proofs_check.hypotheses.budget import BudgetSpent, sympy_call
from proofs_check.hypotheses.laws import LawFacts
from proofs_check.model import CrawlerModel
from proofs_check.prediction import dynamics_scope, gated_cycle_summary
from proofs_check.results import Status
from proofs_check.symbols import T, V

ROOT = Path(__file__).resolve().parents[1]
HOLDS, FAILS, UNDET = Status.HOLDS, Status.FAILS, Status.UNDETERMINED
#: a subprocess run of `verify model` on a hostile law: seconds at most (measured 2-9 s on 2 cores)
CLI_TIMEOUT = 60


def two_blocks(law: str, name: str = "hostile") -> CrawlerModel:
    """n = 2, m = 1, k = 1, L = 0.3 sin(2 pi t), T = 1, friction ``law`` on both blocks."""
    expr = sp.sympify(law, locals={"t": T, "v": V})
    return CrawlerModel(name=name, period=sp.Integer(1), masses=(sp.Integer(1), sp.Integer(1)),
                        stiffness=sp.Integer(1), friction=(FrictionLaw(expr), FrictionLaw(expr)),
                        rest_lengths=(sp.Rational(3, 10) * sp.sin(2 * sp.pi * T),))


def model_file(tmp_path: Path, law: str, **extra: str) -> Path:
    fields = {"name": '"hostile"', "period": "1", "masses": "[1, 1]", "stiffness": "1",
              "rest_lengths": '["0.3*sin(2*pi*t)"]', "friction": f'"{law}"'} | extra
    path = tmp_path / "model.toml"
    path.write_text("".join(f"{k} = {v}\n" for k, v in fields.items()))
    return path


def run_cli(*args: str) -> tuple[subprocess.CompletedProcess, float]:
    start = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "verify", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=CLI_TIMEOUT, env=os.environ | {"PYTHONWARNINGS": "ignore"})
    return proc, time.monotonic() - start


# (law, expected statuses of A1, A2, A3, A4, Dfric; None = not asserted)
VERDICTS = [
    # Coulomb friction: not continuous in v (Caratheodory needs continuity for a.e. t), not monotone strongly
    ("sign(v)", FAILS, FAILS, HOLDS, FAILS, HOLDS),
    # continuous, Lipschitz, F(t, 0) = 0, but decreasing for v < 0: (A4) and (A4*) fail
    ("abs(v)", HOLDS, HOLDS, HOLDS, FAILS, FAILS),
    ("log(v)", FAILS, FAILS, FAILS, FAILS, None),
    ("1/v", FAILS, FAILS, FAILS, FAILS, None),
    ("sqrt(v)", FAILS, FAILS, HOLDS, FAILS, None),
    ("v/(v-1)", FAILS, FAILS, HOLDS, FAILS, None),
    ("sqrt(v-1000)", FAILS, FAILS, FAILS, None, None),
    # anti-damping: regular, but neither strongly monotone nor dissipative
    ("-v", HOLDS, HOLDS, HOLDS, FAILS, FAILS),
    ("v + sign(v)", FAILS, FAILS, HOLDS, None, HOLDS),
    # not T-periodic in t: (A1) fails
    ("t*v", FAILS, HOLDS, HOLDS, FAILS, None),
    # a tower: smooth (structural certificate, every float enclosure overflows), F(t, 0) != 0
    ("exp(exp(exp(exp(v))))", HOLDS, HOLDS, FAILS, FAILS, FAILS),
]


@pytest.mark.parametrize("law, a1, a2, a3, a4, dfric", VERDICTS, ids=[v[0] for v in VERDICTS])
def test_verdicts_of_laws_outside_the_hypotheses(law, a1, a2, a3, a4, dfric) -> None:
    report = check_hypotheses(two_blocks(law))
    for hid, want in (("hyp:A1", a1), ("hyp:A2", a2), ("hyp:A3", a3), ("hyp:A4", a4), ("hyp:Dfric", dfric)):
        verdict = report[hid]
        if want is not None:
            assert verdict.status is want, (law, hid, verdict.evidence)
        if verdict.status is FAILS:
            assert verdict.witness and "block" in verdict.witness, (law, hid)


def test_sign_witness_is_the_jump_at_zero() -> None:
    a1 = check_hypotheses(two_blocks("sign(v)"))["hyp:A1"]
    assert a1.witness["v"] == 0.0 and "jumps at v = 0" in a1.evidence


def test_pole_witness_is_the_pole() -> None:
    a1 = check_hypotheses(two_blocks("v/(v-1)"))["hyp:A1"]
    assert a1.witness["v"] == 1.0 and "division by zero" in a1.evidence


def test_anti_damping_witness_is_a_decreasing_pair() -> None:
    a4 = check_hypotheses(two_blocks("-v"))["hyp:A4"]
    assert {"t", "v", "w"} <= set(a4.witness) and a4.witness["v"] < a4.witness["w"]


def test_long_sum_is_decided_within_the_budget() -> None:
    """A sum of 40 terms still gets decided verdicts (the budgets bound each sympy step; how long it takes is
    a benchmark's figure, not this test's: a wall-clock bound here failed under load)."""
    law = " + ".join(f"sin({k}*v + {k}*t)*tanh(v)" for k in range(1, 41))
    report = check_hypotheses(two_blocks(law))
    assert report.status("hyp:A1") is FAILS  # sin(k v + k t) is 2 pi-periodic, not 1-periodic
    assert report.status("hyp:A4") is FAILS


def test_a_sympy_step_past_the_size_limit_is_refused_before_any_work() -> None:
    big = sp.Add(*[sp.sin(k * V) for k in range(1, 400)])
    with pytest.raises(BudgetSpent, match="nodes"):
        sympy_call(sp.simplify, big)


def test_a_slow_sympy_step_is_stopped_by_the_time_budget() -> None:
    def slow(_):
        time.sleep(5)

    start = time.monotonic()
    with pytest.raises(BudgetSpent, match="budget"):
        sympy_call(slow, sp.Integer(1), seconds=0.2)
    assert time.monotonic() - start < 2.0


def test_distinct_laws_are_checked_once_and_bounded_in_number() -> None:
    n = 40
    laws = tuple(FrictionLaw((1 + sp.Rational(j, n)) * V) for j in range(n))
    model = CrawlerModel(name="many", period=sp.Integer(1), masses=(sp.Integer(1),) * n, stiffness=sp.Integer(1),
                         friction=laws, rest_lengths=(sp.Integer(0),) * (n - 1))
    report = check_hypotheses(model)
    assert report.status("hyp:A4") is UNDET and "limit of" in report["hyp:A4"].evidence


def test_no_gait_for_a_law_that_is_not_periodic() -> None:
    model = two_blocks("t*v")
    scope = dynamics_scope(model)
    assert not scope.cycle and "not T-periodic" in scope.cycle_reason
    summary = gated_cycle_summary(model)
    assert summary.found is False and "not T-periodic" in summary.reason


def test_coulomb_friction_gets_a_smoothed_forward_run_stated_as_such() -> None:
    scope = dynamics_scope(two_blocks("sign(v)"))
    assert not scope.cycle and "tanh" in scope.treatment
    assert not scope.forward_model.friction[0].expr.has(sp.sign)


def test_a_periodic_regular_law_is_not_gated() -> None:
    assert dynamics_scope(two_blocks("v + v**3")).cycle


def test_sqrt_enclosure_at_zero_does_not_crash() -> None:
    facts = LawFacts(FrictionLaw(sp.sqrt(V)), sp.Integer(1))
    assert facts.monotonicity.status in (FAILS, UNDET)


# ---------------------------------------------------------------------- through the CLI


@pytest.mark.parametrize("law", ["sign(v)", "1/v", "sqrt(v)", "-v", "t*v"])
def test_verify_model_gives_a_verdict_not_a_traceback(tmp_path: Path, law: str) -> None:
    # each of these is a model (a valid file), so the answer is a report with verdicts: exit 0
    proc, seconds = run_cli("model", str(model_file(tmp_path, law)), "--json")
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert seconds < CLI_TIMEOUT
    data = json.loads(proc.stdout)
    assert any(v["status"] == "fails" for v in data["hypotheses"].values())
    if law == "t*v":
        assert data["cycle"]["found"] is False and "not T-periodic" in data["cycle"]["reason"]
        assert data["hypotheses"]["hyp:A1"]["status"] == "fails"


def test_certify_refuses_a_system_without_a_periodic_state(tmp_path: Path) -> None:
    proc, _ = run_cli("certify", str(model_file(tmp_path, "t*v")))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "not T-periodic" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, limit", [
    (("simulate", "paper:ex-linear", "--periods", "999999", "--samples", "1"), "10000 periods"),
    (("explore", "resonance", "--budget", str(10**9)), "500 friction laws"),
])
def test_numeric_commands_have_up_front_bounds(args, limit: str) -> None:
    proc, seconds = run_cli(*args)
    assert proc.returncode == 2 and limit in proc.stderr and "Traceback" not in proc.stderr
    assert seconds < 20


@pytest.mark.parametrize("extra", [
    {"masses": "[1e-300, 1]", "rest_lengths": '["1e299*sin(2*pi*t)"]'},
    {"stiffness": "1e299"},
], ids=["tiny-mass-huge-amplitude", "huge-stiffness"])
def test_overflowing_integrations_are_undetermined_not_false(tmp_path: Path, extra: dict) -> None:
    proc, seconds = run_cli("model", str(model_file(tmp_path, "v", **extra)), "--json")
    assert proc.returncode == 0 and "Traceback" not in proc.stderr, proc.stderr  # a model: verdicts, exit 0
    assert seconds < 30
    for t in json.loads(proc.stdout)["theorems"]:
        if t["applies"] == "yes":
            assert t["confirmed"] is not False, t


def test_realness_of_a_tower_is_bounded_work() -> None:
    """sympy's is_real may evaluate a value numerically: exp(exp(exp(exp(1000)))) overflows and other
    towers run for hours (a CI run hung in hyp:A1's search for undefined points, where a loaded
    machine's simplify had left the tower unsimplified). Undecided within the budget: None."""
    from proofs_check.hypotheses.laws import real_or_none

    start = time.monotonic()
    for v0 in (sp.Integer(1000), sp.Rational(1234567, 1000), sp.Rational(7, 3)):
        assert real_or_none(sp.exp(sp.exp(sp.exp(sp.exp(v0))))) in (True, None)  # never an exception
    assert time.monotonic() - start < 30  # three budgets of 2 s at most, and sympy's own work

    def overflowing() -> None:
        raise OverflowError("too many digits in integer")

    class Tower(sp.Symbol):  # an expression whose realness overflows, as the tower's did in a CI run
        is_real = property(lambda self: overflowing())

    assert real_or_none(Tower("w")) is None
    assert real_or_none(sp.exp(sp.Integer(3))) is True and real_or_none(sp.I + 1) is False
    assert real_or_none(sp.Symbol("z")) is None


def test_the_tower_is_bounded_work_when_simplify_runs_out_of_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """The tower's verdicts with simplify giving up every time (as on a loaded machine)."""
    import proofs_check.hypotheses.laws as laws

    monkeypatch.setattr(laws.facts, "simplified", lambda expr: expr)  # looked up in the submodule of LawFacts
    start = time.monotonic()
    report = check_hypotheses(two_blocks("exp(exp(exp(exp(v))))"))
    assert time.monotonic() - start < 60
    assert report["hyp:A3"].status is FAILS and report["hyp:A4"].status is FAILS


@pytest.mark.parametrize("law, word", [("1/(1 + v**2)", "positive"), ("1 + exp(-v**2)*sin(2*pi*t)**2", "positive"),
                                       ("-2 - v**2", "negative")])
def test_friction_of_one_sign_has_no_gait(law: str, word: str) -> None:
    """Summing eq:reduced, (sum m_i v_i)' = -sum F_i: a friction force of one strict sign moves the total
    momentum one way for ever, so no T-periodic solution exists; the cycle search must not report one."""
    model = two_blocks(law)
    scope = dynamics_scope(model)
    assert not scope.cycle and f"every friction force is {word}" in scope.cycle_reason
    summary = gated_cycle_summary(model)
    assert summary.found is False and "no T-periodic solution" in summary.reason


def test_friction_of_one_sign_has_no_gait_at_any_sweep_point(tmp_path: Path) -> None:
    from proofs_check.modelfile import model_family
    from proofs_check.sweep import parse_axis, run_sweep

    path = model_file(tmp_path, "1/(1 + v**2)", rest_lengths='["A*sin(2*pi*t)"]')
    path.write_text(path.read_text(encoding="utf-8") + "[parameters]\nA = 1\n", encoding="utf-8")
    sweep = run_sweep(model_family(path), [parse_axis("A=1:3:3")], jobs=1)
    assert [p.found for p in sweep.points] == [False, False, False]
    assert all("total momentum" in p.reason for p in sweep.points)


@pytest.mark.parametrize("law", ["v + 1/(1 + v**2)", "(2 + sin(2*pi*t))*v"])
def test_friction_of_both_signs_is_not_gated_by_the_momentum(law: str) -> None:
    """Controls: a law that takes both signs (sympy cannot prove one) keeps its cycle search."""
    scope = dynamics_scope(two_blocks(law))
    assert "total momentum" not in scope.cycle_reason


def test_a_law_periodic_only_on_a_rational_grid_is_refuted() -> None:
    """F(t + T, v) - F(t, v) = v sin(16 pi t)/10 vanishes on every t = j/16: the probe times have no
    rational period, so a certified non-zero difference is found and hyp:A1 fails."""
    law = "(2 + t*sin(16*pi*t)/10)*v + v**3/3"
    facts = LawFacts(FrictionLaw(sp.sympify(law, locals={"t": T, "v": V})), sp.Integer(1))
    assert facts.periodicity.status is FAILS and "!= 0" in facts.periodicity.evidence
    assert not dynamics_scope(two_blocks(law)).cycle


def _periodicity_unshown(monkeypatch) -> None:
    """Make every law's T-periodicity undetermined (a stand-in for a law sympy cannot simplify)."""
    from proofs_check.hypotheses import model as hmodel
    from proofs_check.hypotheses.laws.base import LawFinding

    real = hmodel.law_facts

    class Unshown:
        def __init__(self, facts):
            self._facts = facts

        def __getattr__(self, name):
            if name == "periodicity":
                return LawFinding(UNDET, "sympy cannot simplify F(t+T, v) - F(t, v) (a stand-in)")
            return getattr(self._facts, name)

    monkeypatch.setattr(hmodel, "law_facts", lambda expr, period: Unshown(real(expr, period)))


def test_certify_refuses_a_law_not_shown_periodic(monkeypatch) -> None:
    """A certificate of a unique T-periodic solution needs periodicity shown, not only unrefuted."""
    from proofs_check.certificate import certify_gait
    from proofs_check.errors import MasseraCheckError

    model = two_blocks("(2 + sin(2*pi*t))*v + v**3")
    assert certify_gait(model).status == "proved"  # control: shown periodic, certified
    _periodicity_unshown(monkeypatch)
    with pytest.raises(MasseraCheckError, match="not shown to be T-periodic"):
        certify_gait(model)


def test_cycle_says_when_the_law_is_not_shown_periodic(monkeypatch) -> None:
    """A cycle of a law whose T-periodicity is undetermined is a fixed point of the map over [0, T] only: the
    cycle summary says it is not shown to be a T-periodic gait; a law shown periodic gets no such warning."""
    from proofs_check.prediction import gated_cycle_summary

    model = two_blocks("(2 + sin(2*pi*t))*v + v**3")
    shown = gated_cycle_summary(model)
    assert shown.found and not any("not shown" in w for w in shown.warnings)
    _periodicity_unshown(monkeypatch)
    unshown = gated_cycle_summary(model)
    assert unshown.found and any("not shown to be a T-periodic gait" in w for w in unshown.warnings)


def test_rest_lengths_checked_only_on_a_grid_are_not_shown_periodic(tmp_path) -> None:
    """A rest length past the symbolic budget (nested four deep) that the frequency test cannot read is
    only unrefuted on the grid: the model loads, its validation says "not shown", certify refuses it, and
    the cycle summary says the cycle is not shown to be a T-periodic gait; the same rest length written
    with a period the frequency test reads is shown (the control)."""
    from proofs_check.certificate import certify_gait
    from proofs_check.errors import MasseraCheckError
    from proofs_check.modelfile import load_model
    from proofs_check.prediction.scope import periodicity_not_shown

    def model(rest: str):
        f = tmp_path / "m.toml"
        f.write_text(f'period = 1\nmasses = [1, 1]\nstiffness = 10\nfriction = "2*v + v**3/3"\n'
                     f'rest_lengths = ["{rest}"]\n')
        return load_model(f)

    grid = model("0.2*sin(sin(sin(sin(pi*t)**2)))")
    assert "not shown" in grid.validation["rest_lengths[0]"]
    assert "not shown to be a T-periodic gait" in periodicity_not_shown(grid)
    with pytest.raises(MasseraCheckError, match="only on a grid"):
        certify_gait(grid)
    shown = model("0.2*sin(sin(sin(sin(2*pi*t)**2)))")
    assert "frequency test" in shown.validation["rest_lengths[0]"] and periodicity_not_shown(shown) == ""


def test_certify_on_a_steep_tanh_law_ends_undetermined_not_in_a_crash(tmp_path) -> None:
    """tanh(v/eps) on a wide box: exp's ball is too wide for flint to divide by; the series is nan there
    (nothing enclosed), so certify answers undetermined with its reason, exit 0, instead of exit 3 (it grew
    to tens of GB before the enclosure had a bound)."""
    from flint import arb, arb_series

    from proofs_check.certified.arbexpr import _hyperbolic_series

    wide = arb_series([arb(0, 1e6), arb(1)])
    assert not _hyperbolic_series("tanh", wide).coeffs()[0].is_finite()
    assert _hyperbolic_series("tanh", arb_series([arb(0), arb(1)])).coeffs()[1].contains(1)  # the control
    path = model_file(tmp_path, "2*v + tanh(v/1e-3)", stiffness="10", rest_lengths='["0.2*sin(2*pi*t)"]')
    proc, _ = run_cli("certify", str(path))
    assert proc.returncode == 0 and "Traceback" not in proc.stderr, proc.stderr[-500:]
    assert "undetermined" in proc.stdout


def test_certify_estimates_its_work_before_it_starts(tmp_path) -> None:
    """Masses 1e-12 and stiffness 1e9 over a period of 1: about 1e22 Taylor steps a period. certify refuses
    from the estimate at rest, before any integration (it ran past 120 s), and says why; ex:linear's
    40 steps are far inside the budget (the control)."""
    from proofs_check.certificate import certify_gait
    from proofs_check.certified.nonlinear import MAX_CERTIFIED_STEPS
    from proofs_check.examples import ex_linear

    path = model_file(tmp_path, "2*v + v**3", masses="[1e-12, 1e-12]", stiffness="1e9")
    proc, _ = run_cli("certify", str(path))
    assert proc.returncode == 0 and "Traceback" not in proc.stderr, proc.stderr[-500:]
    assert "Taylor steps a period" in proc.stdout and f"budget of {MAX_CERTIFIED_STEPS}" in proc.stdout
    assert certify_gait(ex_linear()).status == "proved"
