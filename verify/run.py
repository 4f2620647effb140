"""Orchestration: run the registry's claims and gather the metadata every report records."""

from __future__ import annotations

import dataclasses
import platform
from collections.abc import Callable
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

from proofs_check import claims as registry
from proofs_check.claims.registry import Claim
from proofs_check.config import RunConfig
from proofs_check.results import ClaimResult

#: the packages whose versions every report records
RECORDED_PACKAGES = ("massera-check", "sympy", "numpy", "scipy", "mpmath", "hypothesis", "matplotlib", "python-flint")


def package_versions() -> dict[str, str]:
    """Installed versions of the recorded packages (``"not installed"`` where absent)."""
    out = {"python": platform.python_version()}
    for name in RECORDED_PACKAGES:
        try:
            out[name] = importlib_metadata.version(name)
        except importlib_metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def default_tolerances() -> dict[str, float]:
    """The numerical defaults the checks use unless a check states its own (each check also does)."""
    from proofs_check.checks.properties.runner import PROPERTY_RTOL
    from proofs_check.checks.properties.s5_bound import DISSIPATIVITY_EXCESS, DISSIPATIVITY_GROWTH
    from proofs_check.config import PROPERTY_E_INCREASE_RTOL
    from proofs_check.dynamics import periodic, simulate

    return {
        "integrator_rtol": simulate.DEFAULT_RTOL,
        "integrator_atol": simulate.DEFAULT_ATOL,
        "cycle_fixed_point_tol": periodic.DEFAULT_TOL,
        "liouville_atol_per_unit_trace": simulate.LIOUVILLE_ATOL,
        "property_integrator_rtol": PROPERTY_RTOL,
        "property_E_increase_rtol": PROPERTY_E_INCREASE_RTOL,
        "property_dissipativity_excess": DISSIPATIVITY_EXCESS,
        "property_dissipativity_growth_exponent": DISSIPATIVITY_GROWTH,
    }


def tool_commit() -> str:
    """The git commit of the checkout massera-check runs from ("+dirty" with uncommitted changes), or
    "unknown" outside a git checkout (an installed package)."""
    import subprocess

    root = Path(__file__).resolve().parents[1]
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def run_metadata(cfg: RunConfig, command: list[str]) -> dict[str, object]:
    """The metadata block: versions and commit, the sha256 of the paper checked against, seed, budgets,
    default tolerances, platform and the command line."""
    from proofs_check.paper.index import shipped_index

    return {
        "tool_commit": tool_commit(),
        "paper_sha256": shipped_index().sha256,
        "versions": package_versions(),
        "tolerances": default_tolerances(),
        "seed": cfg.seed,
        "thorough": cfg.thorough,
        "symbolic_n_max": cfg.n_max,
        "property_examples": cfg.examples or "per-check default",
        "platform": f"{platform.system()} {platform.machine()}",
        "command": " ".join(["verify", *command]),
    }


def run(selected: list[Claim], cfg: RunConfig, progress: Callable[[int, int, Claim], None] | None = None,
        cache: dict | None = None, revision: dict | None = None) -> list[ClaimResult]:
    """Run the selected claims in the order given (``cache`` shares checks within one run; ``revision``:
    claim id -> the statement to judge instead of the printed one)."""
    return registry.run_claims(selected, cfg, progress, cache, revision=revision)


class ClaimCrash(Exception):
    """A check crashed in a worker of :func:`run_parallel` (a bug): the claim and the traceback."""

    def __init__(self, claim_id: str, trace: str) -> None:
        super().__init__(claim_id)
        self.claim_id, self.trace = claim_id, trace


def _run_group(ids: list[str], cfg: RunConfig, revision: dict | None) -> list[tuple[str, str, object]]:
    """A worker's part of :func:`run_parallel`: the claims of one sharing group with one cache, each as
    (id, "ok", result), (id, "error", (message, fix)) for a MasseraCheckError, or (id, "crash", traceback)."""
    import traceback

    from proofs_check.errors import MasseraCheckError

    out: list[tuple[str, str, object]] = []
    cache: dict = {}
    for cid in ids:
        try:
            out.append((cid, "ok", registry.run_claims([registry.get(cid)], cfg, cache=cache, revision=revision,
                                                       resolve=False)[0]))
        except MasseraCheckError as exc:
            out.append((cid, "error", (str(exc), exc.fix)))
        except Exception:  # noqa: BLE001 - a crash is a bug: the parent reports it with its traceback
            out.append((cid, "crash", traceback.format_exc()))
    return out


def run_parallel(selected: list[Claim], cfg: RunConfig, jobs: int, revision: dict | None = None,
                 done: Callable[[int, int], None] | None = None) -> list[ClaimResult]:
    """The selected claims run in ``jobs`` processes: claims that share a check go to one process
    (:func:`proofs_check.claims.sharing_groups`), so every check runs once as in a serial run, and
    the results, in the order given, equal a serial run's (every check is deterministic: seeded
    draws, fixed tolerances). ``done(finished, total)`` after each group; ``conditional_on`` is set
    from all results. The first claim (in the order given) whose check failed raises: a
    MasseraCheckError as it is, a crash as :class:`ClaimCrash`.
    """
    return run_parallel_with(selected, cfg, jobs, None, revision=revision, done=done)[0]


def run_parallel_with(selected: list[Claim], cfg: RunConfig, jobs: int, alongside: Callable[[], Any] | None,
                      revision: dict | None = None,
                      done: Callable[[int, int], None] | None = None) -> tuple[list[ClaimResult], Any]:
    """:func:`run_parallel`, and one more task ``alongside`` (a picklable callable: drawing the
    figures) in the same pool, submitted first since it is longer than any group of claims; returns
    (the results, what ``alongside`` returned). An exception it raises is raised here, after the
    claims. Without a pool (one process or one group) it runs after the claims, in this process.
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from proofs_check.errors import MasseraCheckError

    groups = registry.sharing_groups(selected)
    if jobs <= 1 or len(groups) <= 1:
        results = run(selected, cfg, revision=revision)  # cfg.jobs: the property checks may use the processes
        return results, (alongside() if alongside is not None else None)
    # the processes run the claims: no local pool inside a worker (a Dask scheduler stays: each
    # worker's property checks send their examples to the cluster)
    work = dataclasses.replace(cfg, jobs=1)
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["verify.run"])  # the workers fork from a process that imported the registry
    finished: dict[str, tuple[str, object]] = {}
    # the groups with the most checks first, so that no long group starts last
    order = sorted(range(len(groups)), key=lambda k: -sum(len(c.checks) for c in groups[k]))
    with ProcessPoolExecutor(max_workers=min(jobs, len(groups)), mp_context=ctx) as pool:
        extra = pool.submit(alongside) if alongside is not None else None
        futures = [pool.submit(_run_group, [c.id for c in groups[k]], work, revision) for k in order]
        for n, future in enumerate(as_completed(futures), start=1):
            finished.update({cid: (kind, payload) for cid, kind, payload in future.result()})
            if done is not None:
                done(n, len(futures))
        side = extra.result() if extra is not None else None
    for claim in selected:
        kind, payload = finished[claim.id]
        if kind == "error":
            message, fix = payload  # type: ignore[misc]
            raise MasseraCheckError(message, fix=fix)
        if kind == "crash":
            raise ClaimCrash(claim.id, str(payload))
    results = registry.with_conditions([finished[c.id][1] for c in selected], cfg, revision=revision)  # type: ignore[misc]
    return results, side
