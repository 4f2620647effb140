"""File output: a full run's reports/ (claims.json, REPORT.md, report.tex, .pdf, figures/) and the
per-model report of ``verify model --report DIR`` (REPORT.md, report.tex, model.json, figures/).

Every byte goes through :mod:`verify.files` (no link followed, no system directory); the renderers
(:mod:`verify.render`) are pure.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import TYPE_CHECKING, Any

from proofs_check.config import RunConfig
from proofs_check.paper.index import shipped_index
from proofs_check.results import ClaimResult
from verify.files import check_tree, make_dir, move_tree, private_dir, prune_dir, write_file
from verify.pdf import BUILD_DIR, build_pdf
from verify.report import FigureRef, Report
from verify.run import package_versions, run_metadata, tool_commit

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics before a claims run
    from proofs_check.certificate import GaitCertificate
    from proofs_check.model import CrawlerModel
    from proofs_check.prediction import Prediction

#: the fixed names a full run writes into --out (besides the figures drawn in a private directory and
#: renamed into figures/, which replace whatever stands at their names): checked before any work
REPORT_FILES = ("claims.json", "REPORT.md", "report.tex", "report.pdf", "report.log", "blueprint.html",
                "figures/blueprint.pdf", "figures/blueprint.svg")
#: the same for ``verify model --report DIR``
MODEL_REPORT_FILES = ("REPORT.md", "report.tex", "model.json", "report.pdf", "report.log")
#: the directories both write into
REPORT_DIRS = ("figures", BUILD_DIR, "witnesses")


def check_report_dir(out: Path | str, option: str = "--out") -> Path:
    """Refuse, before any work, a report directory of a full run that cannot be written safely:
    the directory itself, figures/, the PDF's build directory and every fixed file name in it
    (:func:`verify.files.check_tree`)."""
    return check_tree(out, option, dirs=REPORT_DIRS, files=REPORT_FILES)


def check_model_report_dir(out: Path | str, option: str = "--report") -> Path:
    """:func:`check_report_dir` for ``verify model --report DIR``."""
    return check_tree(out, option, dirs=REPORT_DIRS, files=MODEL_REPORT_FILES)


REPORT_TITLE = ("massera-check: verification of Gidoni & Margheri, \"A Massera-type Theorem on relative-periodic "
                "solutions for a second-order model of rectilinear locomotion\"")


def write_reports(results: list[ClaimResult], cfg: RunConfig, argv: list[str], *, out: Path,
                  figures: bool = True, pdf: bool = False, drawn: tuple[FigureRef, ...] | None = None,
                  metadata: dict[str, object] | None = None) -> list[Path]:
    """Write the three report formats (and figures) into ``out``; returns the paths written.

    ``drawn``: the references :func:`paper_figures` returned when it already ran (beside the claims);
    ``metadata``: :func:`~verify.run.run_metadata` taken when the run started (the checkout's commit
    and whether it is dirty, before this run rewrote any tracked report or figure); default: now."""
    from verify.render.jsonout import render_json
    from verify.render.latex import render_latex
    from verify.render.markdown import render_markdown
    from verify.render.witnesses import WITNESS_DIR, render_witnesses

    out = make_dir(check_report_dir(out))
    figs = (drawn if drawn is not None else paper_figures(out)) if figures else ()
    from proofs_check.paper.findings import summarize
    from verify.graphviz import write_blueprint, write_blueprint_figures
    from verify.render.blueprint import BLUEPRINT_CAPTION

    # the blueprint needs Graphviz's dot; without it (a user's machine) the reports are written without
    # it, as report.pdf is without pdflatex, and the CLI says so
    graph = FigureRef(label="blueprint", stem="figures/blueprint", title="Blueprint of the paper's claims",
                      caption=BLUEPRINT_CAPTION) if shutil.which("dot") else None
    report = Report(title=REPORT_TITLE, results=tuple(results), figures=figs, metadata=metadata or run_metadata(cfg, argv),
                    findings=summarize(results), blueprint=graph)
    written = []
    for name, text in (("claims.json", render_json(report)), ("REPORT.md", render_markdown(report)),
                       ("report.tex", render_latex(report))):
        written.append(write_file(out, name, text))
    witness_dir = make_dir(out / WITNESS_DIR)
    witness_files = render_witnesses(results)
    for name, text in witness_files.items():
        written.append(write_file(witness_dir, name, text))
    prune_dir(witness_dir, set(witness_files), ".json")  # a claim without witnesses now keeps no old file
    if graph is not None:
        written.append(write_blueprint(report, out))
        if figures:
            written += write_blueprint_figures(report, out / "figures")
    if pdf:
        written.append(build_pdf(out / "report.tex"))
    return written


def paper_figures(out: Path) -> tuple[FigureRef, ...]:
    """Draw the paper's figures (fig:crawler, fig:resonance, fig:linear) and the teaching extras."""
    from verify import paper_figures as pf

    out = make_dir(Path(out))
    make_dir(out / "figures")
    with private_dir(out) as private:
        refs = pf.draw_all(private)  # references relative to the root: figures/<stem>, the same in out
        move_tree(private / "figures", out / "figures")
    return refs


def model_report_data(model: CrawlerModel, prediction: Prediction,
                      figures: list[FigureRef] | tuple[FigureRef, ...] = (),
                      certificate: GaitCertificate | None = None) -> dict[str, Any]:
    """Everything the per-model report shows, as JSON data (model.json is this dict): the model's
    description (``reduced_system`` left out: the report shows the LaTeX forms), the prediction, the
    figures and a metadata block with versions and the seed."""
    from proofs_check.description import describe_model

    desc = {k: v for k, v in describe_model(model).items() if k != "reduced_system"}
    extra = {"certificate": certificate.to_dict()} if certificate else {}
    return {**extra,
        "model": desc,
        "prediction": prediction.to_dict(),
        "figures": [{"label": f.label, "stem": f.stem, "title": f.title, "caption": f.caption} for f in figures],
        "metadata": {"versions": package_versions(), "seed": prediction.seed, "tool_commit": tool_commit(),
                     "paper_sha256": shipped_index().sha256},
    }


def write_model_report(model: CrawlerModel, prediction: Prediction, out_dir: Path, *, pdf: bool = False,
                       certificate: GaitCertificate | None = None) -> list[Path]:
    """Write out_dir/REPORT.md, report.tex, model.json and figures/ (and report.pdf with ``pdf``).

    Returns the paths written (figures as their PNG and PDF files).
    """
    from verify.model_figures import write_figures
    from verify.render.model_report import render_model_latex, render_model_markdown

    out_dir = make_dir(check_model_report_dir(out_dir))  # refused before the figures are drawn, not half-way
    make_dir(out_dir / "figures")
    with private_dir(out_dir) as private:
        make_dir(private / "figures")
        figures = write_figures(model, prediction, private / "figures", private)
        move_tree(private / "figures", out_dir / "figures")
    data = model_report_data(model, prediction, figures, certificate)
    written = []
    for name, text in (("REPORT.md", render_model_markdown(data)), ("report.tex", render_model_latex(data)),
                       ("model.json", json.dumps(data, sort_keys=True, indent=2, allow_nan=False) + "\n")):
        written.append(write_file(out_dir, name, text))
    for f in figures:
        written += [out_dir / (f.stem + ".png"), out_dir / (f.stem + ".pdf")]
    if pdf:
        written.append(build_pdf(out_dir / "report.tex"))
    return written
