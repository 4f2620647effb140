"""The property-check runner: hypothesis-drawn examples, a recorded seed, a Verdict from the run.

Every property check draws models and states with :mod:`proofs_check.strategies` and asserts a
margin on each; the runner turns the run into a Verdict that says how many examples were drawn,
how many of them were decided, and why the others were not.

An example is *decided* when its body returned a finite margin or raised :class:`PropertyFailure`;
it is *undecided* when the integrator or Newton failed on it (a :class:`MasseraCheckError`) or its
margin could not be computed (not a finite number). A property holds only if at least
:data:`DECIDED_FRACTION` of its drawn examples were decided: a check that could not look at most of
its examples has not seen them.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from hypothesis import HealthCheck, Phase, Verbosity, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st

from proofs_check.config import RunConfig
from proofs_check.errors import MasseraCheckError
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength, Verdict

#: integrator tolerance of the property runs: E and V are quadratic in the state, so their numerical
#: error is ~ rtol * |state|^2; 1e-10 keeps it far below the tolerances asserted below
PROPERTY_RTOL = 1e-10


#: samples per period along each solution
SAMPLES = 40

#: a property check is undetermined unless at least this fraction of its drawn examples was decided
DECIDED_FRACTION = 0.9


class PropertyFailure(AssertionError):
    """A drawn example contradicts the claim; ``info`` describes it (shrunk by hypothesis).

    ``info`` is the counterexample: the model (``describe_model``), the initial state or sampled
    point, and the measured quantity that broke the claim.
    """

    def __init__(self, message: str, info: dict[str, Any]) -> None:
        super().__init__(message)
        self.info = info


#: a property check spreads its drawn examples over local processes (``jobs`` > 1) only from this
#: many examples on (on a Dask cluster, which the user asked for by name, always): the default budgets (6 to 15 examples of about a second each) finish
#: before the spawned workers have imported sympy and scipy; the thorough budgets (150 to 300) gain
PARALLEL_MIN_EXAMPLES = 24

#: chunks per worker: the examples go out in contiguous chunks, a few per worker so that a slow
#: chunk does not leave the other workers idle
CHUNKS_PER_JOB = 8
#: the workers a Dask cluster's share of the examples is cut for (its size is not asked: chunks of
#: one example at the default thorough budgets are fine for any cluster up to this size)
CLUSTER_WORKERS = 16


@dataclass
class _Run:
    """What a property run saw, counted over the examples drawn before the first failure.

    Hypothesis re-runs the body while it shrinks a failure; those re-runs are not drawn examples
    and are not counted (``shrink_runs`` says how many there were). ``notes`` are the second items
    of the bodies that return ``(margin, note)``, one per decided example, in the order drawn.
    """

    drawn: int = 0
    decided: int = 0
    failure: PropertyFailure | None = None
    worst: float = -math.inf
    undecided: list[str] = field(default_factory=list)
    shrink_runs: int = 0
    notes: list[Any] = field(default_factory=list)

    @property
    def examples(self) -> int:
        """The decided examples (the figure the evidence rests on)."""
        return self.decided

    @property
    def decided_fraction(self) -> float:
        return self.decided / self.drawn if self.drawn else 0.0

    def counts(self) -> dict[str, Any]:
        return {"drawn": self.drawn, "decided": self.decided, "undecided": len(self.undecided),
                "examples": self.decided, "undecided_examples": len(self.undecided),
                "undecided_reasons": sorted(set(self.undecided))[:3],
                "decided_fraction_required": DECIDED_FRACTION}

    def record(self, outcome: tuple[Any, ...]) -> None:
        """Count one drawn example's outcome (not a failure: :func:`_hypothesis_run` keeps those)."""
        self.drawn += 1
        if outcome[0] == "undecided":
            self.undecided.append(outcome[1])
        else:
            self.decided += 1
            self.worst = max(self.worst, outcome[1])
            if len(outcome) > 2:
                self.notes.append(outcome[2])


#: who hears of a property run's progress: ``(examples decided or undecided so far, budget)`` after
#: each example (serial) or each chunk (in processes). The CLI sets it for a claim run in its own
#: process, to show the examples on its status line; a context variable, so a run in a thread or a
#: worker hears nothing unless its caller says so
EXAMPLE_PROGRESS: ContextVar[Callable[[int, int], None] | None] = ContextVar("example_progress", default=None)


def _report(done: int, total: int) -> None:
    hook = EXAMPLE_PROGRESS.get()
    if hook is not None:
        hook(done, total)


#: an example's outcome: ("margin", margin[, note]), ("undecided", reason) or ("failure", message, info)
Outcome = tuple[Any, ...]


def outcome_of(body: Callable[[Any], Any], value: Any) -> Outcome:
    """Run ``body`` on one drawn value; a body returns a margin or ``(margin, note)``, or raises
    :class:`PropertyFailure`; a :class:`MasseraCheckError` or a non-finite margin leaves it undecided."""
    try:
        returned = body(value)
    except PropertyFailure as exc:
        return ("failure", str(exc), exc.info)
    except MasseraCheckError as exc:
        # the integrator or Newton could not decide this example: not evidence either way
        return ("undecided", exc.one_line())
    margin, *note = returned if isinstance(returned, tuple) else (returned,)
    if not (isinstance(margin, (int, float)) and math.isfinite(margin)):
        return ("undecided", f"the margin could not be computed ({margin!r})")
    return ("margin", float(margin), *note)


def outcomes_of(body: Callable[[Any], Any], values: list[Any]) -> list[Outcome]:
    """A worker's chunk: the outcome of every value, in order."""
    return [outcome_of(body, v) for v in values]


def run_property(strategy: st.SearchStrategy, body: Callable[[Any], Any], *, examples: int,
                 seed: int, jobs: int = 1, scheduler: Any = None) -> _Run:
    """Run ``body`` on ``examples`` drawn values; body returns a margin (worst-case figure), or
    ``(margin, note)``, or raises :class:`PropertyFailure`.

    Returns the counts (drawn, decided, undecided with reasons), the largest margin, the notes, and
    the shrunk failure if any. A body that raises :class:`MasseraCheckError` or returns a non-finite
    margin leaves its example undecided.

    With a Dask ``scheduler``, or ``jobs`` > 1 and at least :data:`PARALLEL_MIN_EXAMPLES` examples
    (and in both cases a body that pickles: a module-level function, or a ``functools.partial`` of one, of plain
    data) the values are drawn first, by the same seeded hypothesis run with a body that only keeps
    them (hypothesis draws the same values whatever a passing body computes), their outcomes are
    computed in the processes of :func:`proofs_check.parallel.completed`, and a failure is replayed
    serially: the outcomes before it are reused and hypothesis shrinks it as a serial run would. The
    returned run equals the serial one in every field.
    """
    if (scheduler is not None or (jobs > 1 and examples >= PARALLEL_MIN_EXAMPLES)) and _pickles(body):
        return _parallel_run(strategy, body, examples, seed, jobs, scheduler)
    return _hypothesis_run(strategy, body, examples, seed)


def run_configured(strategy: st.SearchStrategy, body: Callable[[Any], Any], cfg: RunConfig, *,
                   default: int, thorough: int) -> _Run:
    """:func:`run_property` with the budget, seed and processes of ``cfg``."""
    return run_property(strategy, body, examples=cfg.budget(default, thorough), seed=cfg.seed, jobs=cfg.jobs,
                        scheduler=cfg.scheduler)


def _pickles(body: Callable[[Any], Any]) -> bool:
    import pickle

    try:
        pickle.dumps(body)
    except (pickle.PicklingError, AttributeError, TypeError):
        return False
    return True


def _hypothesis_run(strategy: st.SearchStrategy, body: Callable[[Any], Any], examples: int, seed: int,
                    known: list[Outcome] | None = None) -> _Run:
    """The seeded hypothesis run; ``known``: the outcomes of the first examples, reused, not recomputed."""
    run = _Run()
    reuse = known or []
    failed = False  # after the first failure hypothesis is shrinking it

    @hypothesis_seed(seed)
    @settings(max_examples=examples, database=None, deadline=None, verbosity=Verbosity.quiet,
              suppress_health_check=list(HealthCheck), phases=(Phase.generate, Phase.shrink),
              derandomize=False, report_multiple_bugs=False)
    @given(strategy)
    def prop(value: Any) -> None:
        nonlocal failed
        if failed:
            run.shrink_runs += 1
            outcome = outcome_of(body, value)
            if outcome[0] == "failure":
                _raise(outcome)
            return
        outcome = reuse[run.drawn] if run.drawn < len(reuse) else outcome_of(body, value)
        if outcome[0] == "failure":
            run.drawn += 1
            run.decided += 1
            failed = True
            _raise(outcome)  # run.failure is set below, from the shrunk example
        run.record(outcome)
        _report(run.drawn, examples)

    try:
        with _without_local_constants():
            prop()
    except PropertyFailure as exc:
        run.failure = exc
    return run


@contextmanager
def _without_local_constants() -> Iterator[None]:
    """Hypothesis draws without the constants it collects from the source of the modules imported so
    far (hypothesis >= 6.131 mixes them into its draws, 5% of the time): the drawn values would depend
    on what the process imported before (a claim run alone or after others, an editable or an
    installed package), and a seeded property check must draw the same models everywhere.

    Hypothesis's only hook for this is internal (``providers._get_local_constants``); where it is
    missing (a release without local constants) there is nothing to switch off.
    ``tests/test_property_parallel.py`` checks that the draws do not depend on imported modules.
    """
    try:
        from hypothesis.internal.conjecture import providers
    except ImportError:  # pragma: no cover - a hypothesis without the module
        yield
        return
    original = getattr(providers, "_get_local_constants", None)
    cache = getattr(providers, "CONSTANTS_CACHE", None)
    if original is None or cache is None:  # pragma: no cover - a hypothesis without local constants
        yield
        return
    none = providers.Constants()
    cache.cache.clear()  # it caches the pools of permitted constants, local ones included
    providers._get_local_constants = lambda: none
    try:
        yield
    finally:
        providers._get_local_constants = original
        cache.cache.clear()


def _raise(outcome: Outcome) -> None:
    """Raise a failing outcome's PropertyFailure, from this one line: hypothesis tells failures apart
    by where they were raised, and a reused outcome must be the same failure as a recomputed one."""
    raise PropertyFailure(outcome[1], outcome[2])


def _drawn_values(strategy: st.SearchStrategy, examples: int, seed: int) -> list[Any]:
    """The values the seeded run of :func:`_hypothesis_run` draws, in order, while its body passes."""
    values: list[Any] = []
    token = EXAMPLE_PROGRESS.set(None)  # drawing is not computing: the progress is the outcomes'
    try:
        _hypothesis_run(strategy, lambda v: values.append(v) or 0.0, examples, seed)
    finally:
        EXAMPLE_PROGRESS.reset(token)
    return values


def _parallel_run(strategy: st.SearchStrategy, body: Callable[[Any], Any], examples: int, seed: int,
                  jobs: int, scheduler: Any) -> _Run:
    from proofs_check.parallel import completed

    values = _drawn_values(strategy, examples, seed)
    # a cluster's size is not known here: enough chunks for CLUSTER_WORKERS workers
    workers = CLUSTER_WORKERS if scheduler is not None else max(jobs, 1)
    size = max(1, math.ceil(len(values) / (workers * CHUNKS_PER_JOB)))
    chunks = [values[i:i + size] for i in range(0, len(values), size)]
    outcomes: list[list[Outcome]] = [[] for _ in chunks]
    done = 0
    for k, chunk_outcomes in completed(outcomes_of, [(c,) for c in chunks], jobs=jobs, scheduler=scheduler,
                                       shared=(body,)):
        outcomes[k] = chunk_outcomes
        done += len(chunk_outcomes)
        _report(done, len(values))
    flat = [o for chunk in outcomes for o in chunk]
    first = next((i for i, o in enumerate(flat) if o[0] == "failure"), None)
    if first is not None:  # hypothesis shrinks it in this process, from the same draws
        return _hypothesis_run(strategy, body, examples, seed, known=flat[:first])
    run = _Run()
    for outcome in flat:
        run.record(outcome)
    return run


def describe_model(model: CrawlerModel) -> dict[str, Any]:
    return {"name": model.name, "n": model.n, "period": str(model.period), "masses": [str(m) for m in model.masses],
            "stiffness": str(model.stiffness), "friction": sorted({str(f.expr) for f in model.friction}),
            "rest_lengths": [str(L) for L in model.rest_length_exprs]}


def property_verdict(run: _Run, *, scope: str, holds: str, tolerance: str, what: str) -> Verdict:
    """The verdict of a property run: fails (with the shrunk counterexample), undetermined (fewer than
    DECIDED_FRACTION of the drawn examples decided), or holds; always ``Strength.EVIDENCE``.

    ``scope`` describes the drawn models; the verdict's scope prefixes it with the counts.
    """
    counts = run.counts()
    tally = f"{run.drawn} drawn, {run.decided} decided, {len(run.undecided)} undecided"
    full_scope = f"{run.drawn} drawn model{'' if run.drawn == 1 else 's'}, {run.decided} decided ({what}; {scope})"
    if run.failure is not None:
        return Verdict(Status.FAILS, full_scope,
                       f"counterexample (shrunk by hypothesis): {run.failure} [{tally}]",
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={"counterexample": run.failure.info, **counts, "shrink_runs": run.shrink_runs})
    reasons = "; ".join(counts["undecided_reasons"]) or "no example was drawn"
    if run.drawn == 0 or run.decided < DECIDED_FRACTION * run.drawn:
        return Verdict(Status.UNDETERMINED, full_scope,
                       f"only {run.decided} of {run.drawn} drawn examples could be decided (at least "
                       f"{DECIDED_FRACTION:.0%} needed): {reasons}",
                       tolerance=tolerance, strength=Strength.EVIDENCE, details={**counts, "worst": run.worst})
    note = f"; {len(run.undecided)} undecided: {reasons}" if run.undecided else ""
    return Verdict(Status.HOLDS, full_scope, holds.format(worst=run.worst) + f" [{tally}]" + note,
                   tolerance=tolerance, strength=Strength.EVIDENCE, details={**counts, "worst": run.worst})


def drawn_states(draw_scale: float) -> st.SearchStrategy[np.ndarray]:
    return st.lists(st.floats(-draw_scale, draw_scale, allow_nan=False), min_size=16, max_size=16).map(np.array)


def with_models(models: tuple[CrawlerModel, ...], *rest: st.SearchStrategy) -> st.SearchStrategy:
    """A strategy drawing one of ``models`` (and, if given, values of ``rest`` beside it, as a tuple):
    the override the property checks' ``models=`` knob builds, for controls outside the hypotheses."""
    pick = st.sampled_from(models)
    return st.tuples(pick, *rest) if rest else pick
