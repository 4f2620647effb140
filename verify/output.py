"""File output: a full run's reports/ (claims.json, REPORT.md, report.tex, .pdf, figures/) and the
per-model report of ``verify model --report DIR`` (REPORT.md, report.tex, model.json, figures/).

The only module besides the figure and PDF builders that writes files; the renderers
(:mod:`verify.render`) are pure.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from proofs_check.config import RunConfig
from proofs_check.results import ClaimResult
from verify.report import FigureRef, Report
from verify.run import package_versions, run_metadata

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics before a claims run
    from proofs_check.model import CrawlerModel
    from proofs_check.prediction import Prediction

REPORT_TITLE = ("massera-check: verification of Gidoni & Margheri, \"A Massera-type Theorem on relative-periodic "
                "solutions for a second-order model of rectilinear locomotion\"")


def write_reports(results: list[ClaimResult], cfg: RunConfig, argv: list[str], *, out: Path,
                  figures: bool = True, pdf: bool = False) -> list[Path]:
    """Write the three report formats (and figures) into ``out``; returns the paths written."""
    from verify.render.jsonout import render_json
    from verify.render.latex import render_latex
    from verify.render.markdown import render_markdown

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


def model_report_data(model: CrawlerModel, prediction: Prediction,
                      figures: list[FigureRef] | tuple[FigureRef, ...] = ()) -> dict[str, Any]:
    """Everything the per-model report shows, as JSON data (model.json is this dict): the model's
    description (``reduced_system`` left out: the report shows the LaTeX forms), the prediction, the
    figures and a metadata block with versions and the seed."""
    from proofs_check.description import describe_model

    desc = {k: v for k, v in describe_model(model).items() if k != "reduced_system"}
    return {
        "model": desc,
        "prediction": prediction.to_dict(),
        "figures": [{"label": f.label, "stem": f.stem, "title": f.title, "caption": f.caption} for f in figures],
        "metadata": {"versions": package_versions(), "seed": prediction.seed},
    }


def write_model_report(model: CrawlerModel, prediction: Prediction, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Write out_dir/REPORT.md, report.tex, model.json and figures/ (and report.pdf with ``pdf``).

    Returns the paths written (figures as their PNG and PDF files).
    """
    from verify.model_figures import write_figures
    from verify.render.model_report import render_model_latex, render_model_markdown

    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    figures = write_figures(model, prediction.to_dict(), fig_dir, out_dir)
    data = model_report_data(model, prediction, figures)
    written = []
    for name, text in (("REPORT.md", render_model_markdown(data)), ("report.tex", render_model_latex(data)),
                       ("model.json", json.dumps(data, sort_keys=True, indent=2, allow_nan=False) + "\n")):
        path = out_dir / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    for f in figures:
        written += [out_dir / (f.stem + ".png"), out_dir / (f.stem + ".pdf")]
    if pdf:
        from verify.pdf import build_pdf
        written.append(build_pdf(out_dir / "report.tex"))
    return written
