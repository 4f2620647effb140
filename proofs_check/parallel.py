"""Independent tasks in local processes or on a Dask cluster, yielded as they complete.

One pool for every parallel computation below the CLI: the sweep's blocks of grid points
(:mod:`proofs_check.sweep`) and the property checks' drawn examples
(:mod:`proofs_check.checks.properties.runner`). The caller puts the results back in order, so the
numbers never depend on how many processes ran them; only the order of completion does.

Local workers are spawned (a fresh interpreter each: no forked copy of the parent's threads or BLAS
state). ``scheduler`` is the address of a running ``dask.distributed`` scheduler (or a
``distributed.Client``); the optional extra ``massera-check[distributed]`` installs it.

Sits at the bottom of the import graph beside :mod:`proofs_check.config`: it imports only the errors.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from proofs_check.errors import MasseraCheckError


def default_jobs() -> int:
    """The local CPU count (the processes this one may use, where the OS says)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - macOS, Windows
        return max(1, os.cpu_count() or 1)


def completed(fn: Callable[..., Any], tasks: Sequence[tuple[Any, ...]], *, jobs: int = 1, scheduler: Any = None,
              shared: tuple[Any, ...] = ()) -> Iterator[tuple[int, Any]]:
    """``(k, fn(*shared, *tasks[k]))`` for every task, in the order they complete.

    Serial (in this process, in order) when ``jobs <= 1`` or there is one task and no scheduler; in
    a pool of ``jobs`` spawned processes otherwise (kept for later calls); on the Dask cluster ``scheduler`` if one
    is given (``shared`` is then sent once to every worker). ``fn`` and the arguments must pickle:
    a module-level function and plain data.
    """
    if scheduler is not None:
        yield from _on_dask(fn, tasks, scheduler, shared)
        return
    if jobs <= 1 or len(tasks) <= 1:
        for k, task in enumerate(tasks):
            yield k, fn(*shared, *task)
        return
    from concurrent.futures import as_completed
    from concurrent.futures.process import BrokenProcessPool

    ex = _pool(jobs)
    futures = {ex.submit(fn, *shared, *task): k for k, task in enumerate(tasks)}
    try:
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    except BrokenProcessPool as exc:
        _POOLS.pop(jobs, None)  # the next call starts a new pool
        raise MasseraCheckError(f"--jobs {jobs}: a worker process died or could not start ({exc})",
                                fix="run with --jobs 1, or (calling the library) from a script file whose main "
                                    "part is under `if __name__ == \"__main__\":` (spawned workers re-import it)"
                                ) from None
    finally:
        for fut in futures:  # a caller that stops early (an error) leaves no queued work behind
            fut.cancel()


#: the local pools, one per size, kept for the life of the process: a property check or a sweep
#: then pays the workers' start-up (importing sympy, scipy and the checks, ~2 s) once per run, not
#: once per call; closed at exit
_POOLS: dict[int, Any] = {}


def _pool(jobs: int) -> Any:
    pool = _POOLS.get(jobs)
    if pool is None:
        import atexit
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"))
        if not _POOLS:
            atexit.register(shutdown)
        _POOLS[jobs] = pool
    return pool


def shutdown() -> None:
    """Stop the local worker processes (at exit; a caller may do it earlier)."""
    while _POOLS:
        _POOLS.popitem()[1].shutdown(wait=True, cancel_futures=True)


def _on_dask(fn: Callable[..., Any], tasks: Sequence[tuple[Any, ...]], scheduler: Any,
             shared: tuple[Any, ...]) -> Iterator[tuple[int, Any]]:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise MasseraCheckError("--scheduler needs the 'distributed' package",
                                fix="pip install 'massera-check[distributed]'") from None
    own = not isinstance(scheduler, Client)
    try:
        client = Client(scheduler) if own else scheduler
    except (OSError, TimeoutError, ValueError) as exc:
        raise MasseraCheckError(f"--scheduler {scheduler}: cannot connect to a Dask scheduler ({exc})",
                                fix="give the address of a running dask scheduler, e.g. tcp://host:8786") from None
    try:
        sent = [client.scatter(s, broadcast=True) for s in shared]
        futures = [client.submit(fn, *sent, *task, pure=False) for task in tasks]
        index = {f.key: k for k, f in enumerate(futures)}
        for fut in as_completed(futures):
            yield index[fut.key], fut.result()
    finally:
        if own:
            client.close()
