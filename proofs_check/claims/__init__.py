"""The claims registry: each statement of :mod:`proofs_check.paper` with its checks, in the paper's order.

One module per section wires claim ids to checks (``CHECKS``); the statements themselves are data in
:mod:`proofs_check.paper`.

``all_claims()`` is the ordered tuple of every claim; ``get`` finds one by id (with close matches in
the error); ``run_claims`` runs a selection.

The section modules import every check (and so sympy, scipy, hypothesis, python-flint); they are
imported on the first call that needs them, not when this package is, so that ``verify model`` and
the other model commands do not pay for them.
"""

from __future__ import annotations

import dataclasses
import difflib
import importlib
from collections.abc import Callable, Iterable, Mapping
from functools import cache

from proofs_check import paper
from proofs_check.claims.registry import Claim
from proofs_check.config import RunConfig
from proofs_check.errors import UnknownClaimError
from proofs_check.paper import SECTIONS
from proofs_check.paper.findings import assessment
from proofs_check.paper.statement import Judged
from proofs_check.results import ClaimResult, Status


@cache
def _registry() -> tuple[tuple[Claim, ...], dict[str, Claim]]:
    checks: dict[str, tuple] = {}
    for name in SECTIONS:
        section_checks = importlib.import_module(f"proofs_check.claims.{name}").CHECKS
        assert not set(section_checks) & set(checks), f"claims.{name} wires a claim another section wires"
        checks.update(section_checks)
    known = {s.id for s in paper.statements()}
    assert set(checks) <= known, f"checks for claims the paper does not state: {sorted(set(checks) - known)}"
    claims = tuple(Claim(id=s.id, kind=s.kind, section=s.section, title=s.title, printed=s.printed,
                         checks=checks.get(s.id, ()), uses=s.uses, statement=s) for s in paper.statements())
    return claims, {c.id: c for c in claims}


def all_claims() -> tuple[Claim, ...]:
    """Every claim of the paper, in the paper's order."""
    return _registry()[0]


def ids() -> list[str]:
    """All claim ids in the paper's order."""
    return [c.id for c in _registry()[0]]


def get(claim_id: str) -> Claim:
    """The claim with this id, or UnknownClaimError with close matches."""
    by_id = _registry()[1]
    try:
        return by_id[claim_id]
    except KeyError:
        close = difflib.get_close_matches(claim_id, by_id, n=3, cutoff=0.5)
        hint = f"did you mean {', '.join(close)}?" if close else "run 'verify claims --list' for the ids"
        raise UnknownClaimError(f"unknown claim id '{claim_id}'", fix=hint) from None


def run_claims(selected: Iterable[Claim], cfg: RunConfig,
               progress: Callable[[int, int, Claim], None] | None = None,
               cache: dict | None = None, revision: Mapping[str, Judged] | None = None,
               resolve: bool = True) -> list[ClaimResult]:
    """Run the checks of each selected claim, in order; ``progress(i, total, claim)`` before each.
    ``resolve`` False leaves ``conditional_on`` unset (:func:`with_conditions` sets it afterwards).

    ``revision`` maps claim ids to the statement to judge instead of the printed one (``verify claims
    --with``). Each result's ``conditional_on`` names the claims it rests on through ``uses``
    (transitively) that have a gap, or a misprint whose correction changes what may be used; the claims it rests on are run too where the selection leaves them out,
    so that a gap is found whatever was selected. A check shared by several claims runs once per call
    (``cache``, fresh unless given): nothing is kept between calls.
    """
    claims = list(selected)
    cache = {} if cache is None else cache
    revision = revision or {}
    out = []
    for i, claim in enumerate(claims):
        if progress is not None:
            progress(i, len(claims), claim)
        out.append(claim.run(cfg, cache, revision.get(claim.id)))
    return with_conditions(out, cfg, cache, revision) if resolve else out


def with_conditions(results: list[ClaimResult], cfg: RunConfig, cache: dict | None = None,
                    revision: Mapping[str, Judged] | None = None) -> list[ClaimResult]:
    """``results`` with ``conditional_on`` set: the claims each rests on through ``uses`` that have a
    gap or a major misprint, the claims not among ``results`` run first (with ``cache``)."""
    cache = {} if cache is None else cache
    revision = revision or {}
    _, by_id = _registry()
    status = {r.id: r.status for r in results}
    for dep in sorted(set().union(*(rests_on(r.id) for r in results)) - set(status), key=ids().index):
        status[dep] = by_id[dep].run(cfg, cache, revision.get(dep)).status
    return [dataclasses.replace(r, conditional_on=tuple(d for d in sorted(rests_on(r.id), key=ids().index)
                                                        if _undermines(d, status.get(d))
                                                        and _takes_finding(r.id, d, status.get(d))))
            for r in results]


def _takes_finding(claim_id: str, dep: str, dep_status: Status | None) -> bool:
    """Does ``claim_id`` rest on what is wrong in ``dep``: is there a claim on its way to ``dep`` (itself
    included) that uses ``dep`` whole, or the parts of ``dep`` that have a correction?  A gap is in the proof:
    every use takes it."""
    by_id = _registry()[1]
    statement = by_id[dep].statement if dep in by_id else None
    wrong = {p.name for p in statement.parts if p.corrected} if statement is not None else set()
    gap = dep_status is Status.GAP
    for c in (claim_id, *rests_on(claim_id)):
        claim = by_id.get(c)
        if claim is None or dep not in claim.uses:
            continue
        only = dict(claim.statement.uses_only).get(dep) if claim.statement is not None else None
        if only is None or gap or not wrong or set(only) & wrong:
            return True
    return False



def sharing_groups(selected: Iterable[Claim]) -> list[list[Claim]]:
    """The selected claims grouped so that claims sharing a check are in one group (which then runs
    the check once), each group in the order given, groups in the order of their first claim."""
    claims = list(selected)
    parent = list(range(len(claims)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[object, int] = {}
    for i, claim in enumerate(claims):
        for check in claim.checks:
            j = owner.setdefault(check.fn, i)
            parent[find(i)] = find(j)
    groups: dict[int, list[Claim]] = {}
    for i, claim in enumerate(claims):
        groups.setdefault(find(i), []).append(claim)
    return sorted(groups.values(), key=lambda g: claims.index(g[0]))


def _undermines(claim_id: str, status: Status | None) -> bool:
    """A claim that what rests on it is conditional on: a gap, a false step (eq:Vcoerc, refuted for the A_sh
    its hypothesis allows), or a misprint whose correction changes what later claims may use (a ``major``
    finding: a hypothesis or a conclusion changes, paper.findings)."""
    return status in (Status.GAP, Status.FAILS) or (status is Status.MISPRINT
                                                    and assessment(claim_id).severity == "major")


@cache
def rests_on(claim_id: str) -> frozenset[str]:
    """Every claim that ``claim_id`` uses, directly or through the claims it uses."""
    by_id = _registry()[1]
    seen: set[str] = set()
    todo = list(by_id[claim_id].uses) if claim_id in by_id else []
    while todo:
        u = todo.pop()
        if u in seen or u not in by_id or u == claim_id:
            continue
        seen.add(u)
        todo.extend(by_id[u].uses)
    return frozenset(seen)
