"""The property checks' drawn examples in processes or on a Dask cluster the
verdict equals the serial run's in every field, a failure is the same shrunk counterexample, and a
body that cannot travel to a worker runs serially.

The examples are few (6 per check): the point is the equality of the two runs, which does not
depend on the budget; the threshold below which a check stays serial is lowered to 0 for the test.
"""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import strategies as st

import proofs_check.parallel as parallel
from proofs_check import examples
from proofs_check.checks.properties import runner
from proofs_check.checks.properties.runner import PropertyFailure, run_property
from proofs_check.checks.properties.s2_model import check_prop_energy
from proofs_check.checks.properties.s4_massera import check_prop_contraction
from proofs_check.checks.properties.s5_bound import check_prop_stiff_dissipative, check_prop_viscous
from proofs_check.checks.properties.s6_viscous import check_prop_incomp
from proofs_check.checks.properties.s7_stiff import check_prop_stiff_dotV
from proofs_check.config import RunConfig
from proofs_check.results import Status

SERIAL = RunConfig(examples=6)
TWO = dataclasses.replace(SERIAL, jobs=2)

CHECKS = [check_prop_contraction, check_prop_stiff_dotV, check_prop_viscous, check_prop_incomp,
          check_prop_energy, check_prop_stiff_dissipative]


@pytest.fixture
def pool_calls(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """Every property run with jobs > 1 goes to the pool (threshold 0); the list counts the pools."""
    monkeypatch.setattr(runner, "PARALLEL_MIN_EXAMPLES", 0)
    calls: list[int] = []
    original = parallel.completed

    def spy(fn, tasks, **kw):
        calls.append(len(tasks))
        yield from original(fn, tasks, **kw)

    monkeypatch.setattr(parallel, "completed", spy)
    return calls


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
def test_parallel_examples_give_the_serial_verdict(check, pool_calls: list[int]) -> None:
    serial = check(SERIAL)
    two = check(TWO)
    assert pool_calls, "the examples did not go to the pool"
    assert two == serial  # status, scope, evidence, details (counts, worst margin, notes) alike


def _mixed_constant_viscous() -> tuple:
    """Constant viscous crawlers (prop:incomp holds) and ex:linear (time-dependent: competent),
    the failing one last, so that passing examples are drawn before it."""
    return tuple(examples.constant_viscous(n) for n in (2, 3, 4, 5)) + (examples.ex_linear(),)


def test_a_failure_found_in_the_pool_is_the_serial_shrunk_counterexample(pool_calls: list[int]) -> None:
    models = _mixed_constant_viscous()
    cfg = RunConfig(examples=30)
    serial = check_prop_incomp(cfg, models=models)
    two = check_prop_incomp(dataclasses.replace(cfg, jobs=2), models=models)
    assert pool_calls
    assert serial.status is Status.FAILS and serial.details["drawn"] > 1  # passing draws came first
    assert two == serial
    assert two.details["counterexample"]["model"]["name"] == "paper:ex-linear"


def test_a_dask_cluster_gives_the_serial_verdict(pool_calls: list[int]) -> None:
    distributed = pytest.importorskip("distributed")
    serial = check_prop_incomp(SERIAL)
    # tcp: an address must be tcp:// or tls:// (inproc://, the default without processes, is refused)
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1, protocol="tcp",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        on_cluster = check_prop_incomp(dataclasses.replace(SERIAL, scheduler=client))
        by_address = check_prop_incomp(dataclasses.replace(SERIAL, scheduler=cluster.scheduler_address))
    assert len(pool_calls) == 2
    assert on_cluster == serial == by_address


def test_a_body_that_does_not_pickle_runs_serially(pool_calls: list[int]) -> None:
    limit = 10

    def closure(x: int) -> float:  # a local function: it cannot be sent to a worker
        if x >= limit:
            raise PropertyFailure(f"x = {x}", {"x": x})
        return float(x)

    serial = run_property(st.integers(0, 1000), closure, examples=40, seed=3)
    two = run_property(st.integers(0, 1000), closure, examples=40, seed=3, jobs=2)
    assert not pool_calls
    assert two.failure is not None and two.failure.info == serial.failure.info == {"x": limit}
    assert (two.drawn, two.decided, two.shrink_runs) == (serial.drawn, serial.decided, serial.shrink_runs)


def test_the_values_drawn_first_are_those_a_serial_run_sees() -> None:
    """The premise of the parallel run: a passing body does not change what hypothesis draws."""
    seen: list[int] = []

    def body(x: int) -> float:
        seen.append(x)
        return float(x % 7)

    strategy = st.tuples(st.integers(-50, 50), st.integers(0, 3)).map(lambda p: p[0] * p[1])
    run_property(strategy, body, examples=60, seed=11)
    assert runner._drawn_values(strategy, 60, 11) == seen and len(seen) == 60


def test_the_default_budgets_stay_in_this_process(monkeypatch: pytest.MonkeyPatch) -> None:
    """Below PARALLEL_MIN_EXAMPLES starting workers costs more than it saves: no pool."""
    calls: list[int] = []
    monkeypatch.setattr(parallel, "completed", lambda *a, **k: calls.append(1) or iter(()))
    verdict = check_prop_incomp(RunConfig(jobs=2))
    assert verdict.status is Status.HOLDS and not calls
    assert RunConfig().budget(10, 300) < runner.PARALLEL_MIN_EXAMPLES <= RunConfig(thorough=True).budget(10, 300)


def _draw_after_importing(tmp_path, name: str) -> list:
    """The drawn values of one seeded run after importing a new local module full of constants
    (hypothesis collects constants from local modules' source and mixes them into its draws)."""
    import importlib
    import sys

    (tmp_path / f"{name}.py").write_text("VALUES = [" + ", ".join(str(k) for k in range(3, 97, 2)) + "]\n"
                                         "SCALES = [" + ", ".join(f"{k}.{k}5" for k in range(1, 40)) + "]\n")
    sys.path.insert(0, str(tmp_path))
    try:
        importlib.import_module(name)
    finally:
        sys.path.remove(str(tmp_path))
    strategy = st.tuples(st.integers(0, 100), st.floats(0, 50, allow_nan=False))
    return runner._drawn_values(strategy, 80, 5)


def test_the_draws_do_not_depend_on_the_modules_imported(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    before = runner._drawn_values(st.tuples(st.integers(0, 100), st.floats(0, 50, allow_nan=False)), 80, 5)
    assert _draw_after_importing(tmp_path, "constants_one") == before
    # control: with hypothesis's local constants left on, the same import changes the draws
    import contextlib

    monkeypatch.setattr(runner, "_without_local_constants", contextlib.nullcontext)
    assert _draw_after_importing(tmp_path, "constants_two") != before


def _dotV_claim() -> list:
    from proofs_check.claims.registry import Check, Claim
    from proofs_check.results import Kind, Method

    return [Claim("x:dotV", Kind.EQUATION, "s", "eq:dotV's property check alone", "p",
                  checks=(Check("check_prop_stiff_dotV", Method.PROPERTY, check_prop_stiff_dotV),))]


def test_verify_claims_on_a_dask_cluster_prints_the_serial_json(capsys, monkeypatch: pytest.MonkeyPatch) -> None:
    distributed = pytest.importorskip("distributed")
    from verify import cli

    monkeypatch.setattr(cli.claims, "select", lambda ids: _dotV_claim())
    assert cli.main(["claims", "--json", "--quiet"]) == 0
    serial = capsys.readouterr().out
    # tcp: an address must be tcp:// or tls:// (inproc://, the default without processes, is refused)
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1, protocol="tcp",
                                  dashboard_address=None) as cluster:
        assert cli.main(["claims", "--json", "--quiet", "--scheduler", cluster.scheduler_address]) == 0
    assert capsys.readouterr().out == serial and '"holds"' in serial


def test_an_unreachable_scheduler_is_a_one_line_error(capsys, monkeypatch: pytest.MonkeyPatch) -> None:
    dask = pytest.importorskip("dask")
    pytest.importorskip("distributed")
    from verify import cli

    monkeypatch.setattr(cli.claims, "select", lambda ids: _dotV_claim())
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):
        code = cli.main(["claims", "--quiet", "--scheduler", "tcp://127.0.0.1:9"])
    err = capsys.readouterr().err
    assert code == cli.ExitCode.USAGE
    assert "--scheduler tcp://127.0.0.1:9: cannot connect" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) <= 2  # the message and its fix


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_property_run_reports_its_examples(jobs: int, pool_calls: list[int]) -> None:
    """The status line's figures: examples done out of the budget, rising to the budget, serial
    (after each example) and in processes (after each chunk)."""
    seen: list[tuple[int, int]] = []
    token = runner.EXAMPLE_PROGRESS.set(lambda done, total: seen.append((done, total)))
    try:
        verdict = check_prop_stiff_dotV(dataclasses.replace(SERIAL, jobs=jobs))
    finally:
        runner.EXAMPLE_PROGRESS.reset(token)
    assert verdict.status is Status.HOLDS
    assert seen[-1] == (6, 6) and [d for d, _ in seen] == sorted(d for d, _ in seen)
    assert (len(seen) == 6) if jobs == 1 else (1 <= len(seen) <= 6)
