"""File output of a full run: reports/claims.json, REPORT.md, report.tex (and .pdf), figures/.

The only module besides the figure and PDF builders that writes files; the renderers are pure.
"""

from __future__ import annotations

from pathlib import Path

from proofs_check.config import RunConfig
from proofs_check.results import ClaimResult
from verify.report import FigureRef, Report
from verify.run import run_metadata

REPORT_TITLE = ("massera-check: verification of Gidoni & Margheri, \"A Massera-type Theorem on relative-periodic "
                "solutions for a second-order model of rectilinear locomotion\"")


def write_reports(results: list[ClaimResult], cfg: RunConfig, argv: list[str], *, out: Path,
                  figures: bool = True, pdf: bool = False) -> list[Path]:
    """Write the three report formats (and figures) into ``out``; returns the paths written."""
    from verify.jsonout import render_json
    from verify.latex import render_latex
    from verify.markdown import render_markdown

    out.mkdir(parents=True, exist_ok=True)
    figs = paper_figures(out) if figures else ()
    report = Report(title=REPORT_TITLE, results=tuple(results), figures=figs, metadata=run_metadata(cfg, argv))
    written = []
    for name, text in (("claims.json", render_json(report)), ("REPORT.md", render_markdown(report)),
                       ("report.tex", render_latex(report))):
        path = out / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    if pdf:
        from verify.pdf import build_pdf
        written.append(build_pdf(out / "report.tex"))
    return written


def paper_figures(out: Path) -> tuple[FigureRef, ...]:
    """Draw the paper's figures (fig:crawler, fig:resonance, fig:linear) and the teaching extras."""
    from verify import paper_figures as pf

    (out / "figures").mkdir(parents=True, exist_ok=True)
    return pf.draw_all(out)
