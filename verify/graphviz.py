"""Graphviz: ``dot`` lays out the blueprint's graphs (:mod:`verify.render.blueprint` writes them in
DOT), and the blueprint's page and figures are written (through :mod:`verify.files`).

The one module besides :mod:`verify.pdf` that runs a program. ``dot`` runs with a fixed environment
and the PDF's creation date is fixed, so the same graph gives the same bytes on every machine.

Paper: every label (the graph of the claims and their ``uses``).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from proofs_check.errors import MasseraCheckError
from verify.files import write_file
from verify.render.blueprint import blueprint, model_to_dot, render_html, to_dot
from verify.report import Report

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics
    from proofs_check.hypotheses.model import HypothesesReport
    from proofs_check.prediction import TheoremPrediction

#: seconds ``dot`` may take: the 78-claim graph lays out in well under a second
DOT_TIMEOUT = 60
#: the install command named when ``dot`` is missing
INSTALL_HINT = "install Graphviz: apt-get install graphviz"
#: the creation date written into the PDF in place of cairo's clock (1980-01-01, as verify.pdf)
PDF_DATE = b"D:19800101000000Z"


class GraphvizError(MasseraCheckError):
    """Graphviz's ``dot`` is missing or failed on the blueprint's graph."""

    fix = INSTALL_HINT


def _run_dot(source: str, fmt: str) -> bytes:
    """``dot -T<fmt>`` of ``source``; GraphvizError when dot is missing or fails."""
    exe = shutil.which("dot")
    if exe is None:
        raise GraphvizError("Graphviz's dot not found on PATH: cannot lay out the blueprint")
    # a fixed environment: no user config or locale leaks into the layout, and cairo's clock is fixed
    env = {"PATH": os.environ.get("PATH", ""), "LC_ALL": "C.UTF-8", "TZ": "UTC", "SOURCE_DATE_EPOCH": "315532800",
           "HOME": os.environ.get("HOME", "/")}
    try:
        done = subprocess.run([exe, f"-T{fmt}"], input=source.encode("utf-8"), capture_output=True, env=env,
                              timeout=DOT_TIMEOUT, check=False)
    except subprocess.TimeoutExpired:
        raise GraphvizError(f"dot -T{fmt} took longer than {DOT_TIMEOUT} s on the blueprint") from None
    if done.returncode != 0:
        first = (done.stderr.decode("utf-8", "replace").strip().splitlines() or ["no message"])[0]
        raise GraphvizError(f"dot -T{fmt} failed on the blueprint: {first}",
                            fix="report it as a bug with the graph (verify.render.blueprint.to_dot)")
    return done.stdout


def layout_svg(source: str) -> str:
    """``dot``'s SVG of ``source`` without the XML prolog, doctype and comments (they name the Graphviz
    version and would make reports differ between machines that lay out alike)."""
    svg = _run_dot(source, "svg").decode("utf-8")
    svg = re.sub(r"<\?xml[^>]*\?>\s*|<!DOCTYPE[^>]*>\s*|<!--.*?-->\s*", "", svg, flags=re.S)
    return svg.strip() + "\n"


def layout_pdf(source: str) -> bytes:
    """``dot``'s PDF of ``source`` with its creation date fixed (cairo writes the clock's; the date is
    replaced by one of the same length so that the cross-reference offsets stay right)."""
    pdf = _run_dot(source, "pdf")

    def fixed(m: re.Match[bytes]) -> bytes:
        date = m.group(1)
        return b"/CreationDate (" + PDF_DATE[:len(date)].ljust(len(date), b"0") + b")"

    return re.sub(rb"/CreationDate \((D:[^)]*)\)", fixed, pdf)


def layout_png(source: str, dpi: int = 110) -> bytes:
    """``dot``'s PNG of ``source`` at ``dpi`` (for REPORT.md, which shows PNGs; cairo writes no date)."""
    return _run_dot(f"{source.rstrip().removesuffix('}')}  graph [dpi={dpi}];\n}}\n", "png")


_SVG_PROLOG = '<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n'


def render_figure_svg(report: Report) -> str:
    """reports/figures/blueprint.svg: the graph with its legend."""
    return _SVG_PROLOG + layout_svg(to_dot(blueprint(report), legend=True))


def render_figure_pdf(report: Report) -> bytes:
    """reports/figures/blueprint.pdf: the graph with its legend (for report.pdf)."""
    return layout_pdf(to_dot(blueprint(report), legend=True))


def render_page(report: Report) -> str:
    """reports/blueprint.html: :func:`verify.render.blueprint.render_html` with the graph laid out by dot."""
    return render_html(report, layout_svg(to_dot(blueprint(report))))


def write_blueprint(report: Report, out: Path) -> Path:
    """Write ``out``/blueprint.html; returns its path."""
    return write_file(out, "blueprint.html", render_page(report))


def _write_figure(source: str, figures_dir: Path, name: str) -> tuple[Path, Path]:
    """``name``.pdf and ``name``.svg of the DOT ``source`` in ``figures_dir``; returns (pdf, svg)."""
    return (write_file(figures_dir, f"{name}.pdf", layout_pdf(source)),
            write_file(figures_dir, f"{name}.svg", _SVG_PROLOG + layout_svg(source)))


def write_blueprint_figures(report: Report, figures_dir: Path) -> tuple[Path, Path]:
    """Write ``figures_dir``/blueprint.pdf and blueprint.svg (the static figure with its legend);
    returns (pdf, svg). In a report: stem ``figures/blueprint``, caption :data:`BLUEPRINT_CAPTION`."""
    return _write_figure(to_dot(blueprint(report), legend=True), figures_dir, "blueprint")


def write_model_blueprint_figures(hypotheses: HypothesesReport, theorems: Sequence[TheoremPrediction], figures_dir: Path,
                                  name: str = "blueprint-model") -> tuple[Path, Path, Path]:
    """Write ``figures_dir``/``name``.pdf, .svg and .png, the model's graph (:func:`model_blueprint`);
    returns (pdf, svg, png). Caption: :data:`MODEL_BLUEPRINT_CAPTION`."""
    source = model_to_dot(hypotheses, theorems)
    return (*_write_figure(source, figures_dir, name), write_file(figures_dir, f"{name}.png", layout_png(source)))
