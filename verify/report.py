"""The data a report is rendered from: claim results, figures, metadata. Renderers are pure functions
of a :class:`Report`; only the CLI writes files."""

from __future__ import annotations

import pathlib
from dataclasses import dataclass, field
from typing import Any

from proofs_check.paper.findings import Finding
from proofs_check.results import ClaimResult


@dataclass(frozen=True)
class FigureRef:
    """A figure written by the CLI: paths relative to the report's directory, without extension.

    ``stem`` e.g. ``"figures/fig-linear"``: the PNG is ``stem + ".png"``, the PDF ``stem + ".pdf"``.
    ``label`` is the paper's label the figure reproduces (``fig:linear``) or a new id; ``claim`` the
    claim it illustrates (the report places the figure in that claim's section; "" at the end);
    ``animation`` the path of an animated GIF the figure is the poster of ("" for none), relative to
    the report's directory like ``stem``.
    """

    label: str
    stem: str
    title: str
    caption: str
    claim: str = ""
    animation: str = ""


@dataclass(frozen=True)
class Report:
    """Everything one report shows.

    ``metadata``: package versions, seeds, tolerances, platform, command; rendered in its own block,
    the only part allowed to differ between two runs of the same commit.
    """

    title: str
    results: tuple[ClaimResult, ...]
    figures: tuple[FigureRef, ...] = ()
    metadata: dict[str, Any] = field(default_factory=dict)
    #: the findings table, worst first (proofs_check.paper.findings.summarize of ``results``)
    findings: tuple[Finding, ...] = ()
    #: the dependency graph of the claims (``stem``.pdf and .svg beside ``blueprint.html``), or None
    blueprint: FigureRef | None = None


@dataclass(frozen=True)
class DemoResult:
    """What a demo did: a teaching ``explanation`` (plain text, 5-12 lines, this run's numbers in it),
    the figures written (FigureRef for PNG/PDF pairs, a path for a GIF), and the numbers as data."""

    name: str
    title: str
    section: str
    explanation: str
    figures: tuple[FigureRef | pathlib.Path, ...]
    values: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        figs = [f.stem if isinstance(f, FigureRef) else f.name for f in self.figures]
        return {"name": self.name, "title": self.title, "section": self.section,
                "explanation": self.explanation, "figures": figs, "values": self.values}
