"""verify --jobs N: independent claims run in processes, claims that share a check in one process, and
the results equal a serial run's, field for field (the whole paper in parallel)."""

from __future__ import annotations

import pytest

from proofs_check import claims as registry
from proofs_check.config import RunConfig
from proofs_check.results import ClaimResult, Kind, Status
from verify.run import run, run_parallel

#: cheap claims of every method without dependencies to run, two sharing their check
#: (check_B_symmetry), one with drawn examples (th:glob_existence's property check)
SELECTION = ("eq:massmatrix", "hyp:A4", "eq:Vcoerc", "eq:dotV", "th:glob_existence")


def test_claims_sharing_a_check_are_one_group() -> None:
    claims = [registry.get(i) for i in SELECTION]
    groups = registry.sharing_groups(claims)
    assert sorted(c.id for g in groups for c in g) == sorted(SELECTION)
    together = next(g for g in groups if any(c.id == "eq:Vcoerc" for c in g))
    assert "eq:dotV" in [c.id for c in together]
    for a in groups:  # no check is in two groups
        for b in groups:
            if a is not b:
                assert not {ch.fn for c in a for ch in c.checks} & {ch.fn for c in b for ch in c.checks}


def test_a_selection_without_shared_checks_is_one_group_per_claim() -> None:
    claims = [registry.get(i) for i in ("eq:massmatrix", "stmt:r-bound")]
    assert [[c.id for c in g] for g in registry.sharing_groups(claims)] == [["eq:massmatrix"], ["stmt:r-bound"]]


def test_conditions_come_from_all_results() -> None:
    """with_conditions (run in the parent after the workers) marks a claim resting on a gap; given
    every claim it rests on, it runs nothing."""
    target = "lemma:stiff_dissip"
    deps = sorted(registry.rests_on(target))
    fake = [ClaimResult(id=d, kind=Kind.EQUATION, section="s", title="t", printed="p", checks=(),
                        status=Status.GAP if d == "eq:Vcoerc" else Status.HOLDS) for d in deps]
    mine = ClaimResult(id=target, kind=Kind.EQUATION, section="s", title="t", printed="p", checks=(), status=Status.HOLDS)
    out = registry.with_conditions(fake + [mine], RunConfig())
    assert out[-1].conditional_on == ("eq:Vcoerc",)
    holds = [r if r.id != "eq:Vcoerc" else ClaimResult(**{**r.__dict__, "status": Status.HOLDS}) for r in fake]
    assert registry.with_conditions(holds + [mine], RunConfig())[-1].conditional_on == ()


def test_parallel_equals_serial(monkeypatch: pytest.MonkeyPatch) -> None:
    # dependencies left unrun in both (their conditions are test_conditions_come_from_all_results')
    monkeypatch.setattr(registry, "rests_on", lambda claim_id: frozenset())
    cfg = RunConfig(n_max=4, examples=3)
    claims = [registry.get(i) for i in SELECTION]
    serial = run(claims, cfg)
    seen: list[tuple[int, int]] = []
    parallel = run_parallel(claims, cfg, jobs=2, done=lambda n, total: seen.append((n, total)))
    assert [r.id for r in parallel] == list(SELECTION)
    assert [r.to_dict() for r in parallel] == [r.to_dict() for r in serial]
    assert seen[-1][0] == seen[-1][1] == len(registry.sharing_groups(claims))


def test_a_task_alongside_runs_in_the_pool_and_returns_its_result() -> None:
    """verify draws the paper's figures beside the claims: the task's result comes back with the
    claims' results (which are unchanged), and its exception is raised in the parent."""
    import functools
    import math

    from verify.run import run_parallel_with

    claims = [registry.get(i) for i in ("eq:massmatrix", "stmt:r-bound")]
    cfg = RunConfig(n_max=4, examples=3)
    results, side = run_parallel_with(claims, cfg, 2, functools.partial(math.hypot, 3.0, 4.0))
    assert side == 5.0 and [r.id for r in results] == ["eq:massmatrix", "stmt:r-bound"]
    assert all(r.checks for r in results)  # the claims ran (their verdicts are test_parallel_equals_serial's)
    with pytest.raises(ValueError, match="math domain error"):
        run_parallel_with(claims, cfg, 2, functools.partial(math.sqrt, -1.0))
    # without a pool the task runs after the claims, in this process
    assert run_parallel_with(claims[:1], cfg, 2, functools.partial(math.hypot, 6.0, 8.0))[1] == 10.0


def test_claims_in_processes_send_their_property_examples_to_a_dask_cluster(monkeypatch: pytest.MonkeyPatch) -> None:
    """verify --jobs 2 --scheduler ADDRESS: the claims run in local processes and each one's property
    checks compute their drawn examples on the cluster; the results are a serial run's."""
    import dataclasses

    distributed = pytest.importorskip("distributed")
    monkeypatch.setattr(registry, "rests_on", lambda claim_id: frozenset())
    claims = [registry.get(i) for i in ("eq:massmatrix", "th:glob_existence")]
    cfg = RunConfig(n_max=4, examples=3)
    serial = run(claims, cfg)
    # tcp, not the in-process transport: the claims' worker processes connect to it
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1, protocol="tcp",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        with distributed.get_task_stream(client) as stream:
            on_cluster = run_parallel(claims, dataclasses.replace(cfg, scheduler=cluster.scheduler_address), jobs=2)
    assert [r.to_dict() for r in on_cluster] == [r.to_dict() for r in serial]
    assert any("outcomes_of" in task["key"] for task in stream.data)  # the examples were computed there
