"""What a report shows and in which order, independent of its format.

The Markdown and LaTeX renderers walk the same outline: a summary of all claims, the findings (every
claim that does not hold, worst first), the claims section by section in the registry's (the paper's)
order, the figures, the metadata. Values are formatted here once (one float format), so the two
formats and two runs agree.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

from proofs_check.paper.findings import Finding
from proofs_check.results import CheckResult, ClaimResult, Method, Status
from verify.report import Report

#: the one float format of every report: 6 significant digits show a tolerance (1e-10) or a rate
#: (0.381966) exactly enough to compare runs, and rounding noise below 1e-6 relative never shows
FLOAT_FORMAT = "{:.6g}"
#: the float format of the per-model report (verify.render.model_report), kept at 8 digits: its tests
#: and readers compare the gait's mean velocity with the paper's five printed digits plus margin
#: (0.1903399), which 6 digits would round to the paper's own 0.19034
MODEL_REPORT_FLOAT_FORMAT = "{:.8g}"

#: the order findings are listed in: a refutation before a gap before an open question
FINDING_ORDER: tuple[Status, ...] = (Status.FAILS, Status.MISPRINT, Status.GAP, Status.UNDETERMINED)

#: what each status means, after the status word ("misprint: false as printed; ...")
STATUS_MEANING: dict[Status, str] = {
    Status.HOLDS: "verified as printed, within the scope of the checks",
    Status.MISPRINT: "false as printed; a corrected statement was verified",
    Status.GAP: "a proof step needs a hypothesis the paper does not state",
    Status.FAILS: "false: a counterexample was found",
    Status.UNDETERMINED: "no check could decide",
}


def format_number(x: float | int) -> str:
    """A number in the report's one format (integers exactly, floats with FLOAT_FORMAT)."""
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return FLOAT_FORMAT.format(x)


def format_value(value: Any) -> str:
    """A metadata or details value as one line: numbers formatted, a ball ``{mid, rad}`` as
    ``mid +- rad``, a complex ``{re, im}`` as ``a + bi``, lists and mappings flattened, empty values
    as ``none``."""
    if value is None or (isinstance(value, (str, list, tuple, Mapping)) and not value):
        return "none"
    if isinstance(value, (bool, int, float)):
        return format_number(value)
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping) and set(value) == {"mid", "rad"}:
        return f"{format_value(value['mid'])} +- {format_value(value['rad'])}"
    if isinstance(value, Mapping) and set(value) == {"re", "im"}:
        im = value["im"]
        if isinstance(im, Mapping) or isinstance(value["re"], Mapping):
            return f"({format_value(value['re'])}) + ({format_value(im)})i"
        sign = "-" if float(im) < 0 else "+"
        return f"{format_number(value['re'])} {sign} {format_number(abs(float(im)))}i"
    if isinstance(value, Mapping):
        return ", ".join(f"{k}: {format_value(v)}" for k, v in sorted(value.items(), key=lambda kv: str(kv[0])))
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    tolist = getattr(value, "tolist", None)  # numpy scalars and arrays
    if callable(tolist):
        return format_value(tolist())
    return str(value)


def flatten(mapping: Mapping[str, Any], prefix: str = "") -> list[tuple[str, str]]:
    """Nested mappings as sorted ``(dotted.key, formatted value)`` rows."""
    rows: list[tuple[str, str]] = []
    for key in sorted(mapping, key=str):
        value, name = mapping[key], f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            rows.extend(flatten(value, name + "."))
        else:
            rows.append((name, format_value(value)))
    return rows


def claim_methods(claim: ClaimResult) -> tuple[str, ...]:
    """The methods of a claim's checks, each once, in the order of :class:`Method`."""
    used = {c.method for c in claim.checks}
    return tuple(m.value for m in Method if m in used)


def claim_scope(claim: ClaimResult) -> str:
    """The scopes of a claim's checks, each once, in check order; ``"no check"`` when there is none."""
    scopes = dict.fromkeys(c.scope for c in claim.checks)
    return "; ".join(scopes) if scopes else "no check"


def claim_consequences(claim: ClaimResult) -> tuple[str, ...]:
    """What the checks say a finding affects, each statement once."""
    return tuple(dict.fromkeys(c.consequences for c in claim.checks if c.consequences))


def used_by(report: Report, claim_id: str) -> tuple[str, ...]:
    """Ids of the claims of the report whose proofs use ``claim_id`` (the reverse of ``uses``)."""
    return tuple(c.id for c in report.results if claim_id in c.uses)


def findings(report: Report) -> tuple[ClaimResult, ...]:
    """Every claim that does not hold, by severity (FINDING_ORDER), then in the registry's order."""
    rank = {s: i for i, s in enumerate(FINDING_ORDER)}
    bad = [c for c in report.results if c.status is not Status.HOLDS]
    return tuple(sorted(bad, key=lambda c: rank[c.status]))  # sorted is stable: registry order kept


def finding_checks(claim: ClaimResult) -> tuple[CheckResult, ...]:
    """The checks that carry a claim's finding: those with the claim's status, else all of them."""
    same = tuple(c for c in claim.checks if c.status is claim.status)
    return same or claim.checks


def status_counts(report: Report) -> list[tuple[Status, int]]:
    """How many claims have each status, in the order of :class:`Status`, zero counts left out."""
    counts = [(s, sum(c.status is s for c in report.results)) for s in Status]
    return [(s, n) for s, n in counts if n]


def counts_sentence(results: Sequence[ClaimResult], found: Sequence[Finding]) -> str:
    """The first sentence of every report: how many claims, how many hold and by what strength, the
    other verdicts, how many findings of each severity."""
    if not results:
        return "No claims were checked."
    strengths: dict[str, int] = {}
    for c in results:
        if c.status is Status.HOLDS and c.strength:
            strengths[c.strength.value] = strengths.get(c.strength.value, 0) + 1
    held = sum(c.status is Status.HOLDS for c in results)
    by = ", ".join(f"{n} by {s}" for s, n in sorted(strengths.items(), key=lambda kv: (-kv[1], kv[0])))
    others = ", ".join(f"{n} {s.value}" for s in Status if s is not Status.HOLDS
                       for n in [sum(c.status is s for c in results)] if n)
    severities = [f.severity for f in found]
    counted = ", ".join(f"{severities.count(s)} {s}" for s in ("major", "minor", "typo") if s in severities)
    return (f"{len(results)} claims: {held} hold" + (f" ({by})" if by else "") + (f", {others}" if others else "")
            + f"; {len(found)} findings" + (f" ({counted})" if counted else "") + ".")


@dataclass(frozen=True)
class Section:
    """Consecutive claims of one section of the paper."""

    title: str
    claims: tuple[ClaimResult, ...]


def sections(report: Report) -> tuple[Section, ...]:
    """The claims grouped by consecutive ``section``, keeping the registry's order."""
    groups: list[tuple[str, list[ClaimResult]]] = []
    for claim in report.results:
        if not groups or groups[-1][0] != claim.section:
            groups.append((claim.section, []))
        groups[-1][1].append(claim)
    return tuple(Section(title, tuple(claims)) for title, claims in groups)


def anchor(claim_id: str) -> str:
    """A link target for a claim, safe in HTML ids and LaTeX labels: ``eq:2n_system`` ->
    ``claim-eq-2n-system``."""
    slug = "".join(ch if ch.isascii() and ch.isalnum() else "-" for ch in claim_id)
    return "claim-" + "-".join(part for part in slug.split("-") if part)


def anchors(report: Report) -> dict[str, str]:
    """:func:`anchor` of every claim of the report, made unique with a numeric suffix if two collide."""
    out: dict[str, str] = {}
    taken: set[str] = set()
    for claim in report.results:
        base = candidate = anchor(claim.id)
        k = 2
        while candidate in taken:
            candidate, k = f"{base}-{k}", k + 1
        taken.add(candidate)
        out[claim.id] = candidate
    return out


# ------------------------------------------------------------------ tables of the model report

#: how a writer typesets a table cell: prose (with ``$...$``), a hypothesis or result id, a status
#: word, a key (escaped, no math), a value shown as it is, or (prose, [formulas]) of the model table
CellKind = Literal["prose", "id", "status", "key", "raw", "formulas"]
Cell = tuple[CellKind, Any]


@dataclass(frozen=True)
class Column:
    """A table column: its header (plain text), its width in report.tex, the header there if not
    the plain one capitalised."""

    header: str
    width: str
    latex_header: str | None = None


@dataclass(frozen=True)
class Strong:
    """A run of a paragraph that REPORT.md sets in bold."""

    text: str
