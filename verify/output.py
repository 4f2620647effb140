"""File output: a full run's reports/ (claims.json, REPORT.md, report.tex, .pdf, figures/) and the
per-model report of ``verify model --report DIR`` (REPORT.md, report.tex, model.json, figures/).

The only module besides the figure and PDF builders that writes files; the renderers
(:mod:`verify.render`) are pure.
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

from proofs_check.paper.index import shipped_index
from proofs_check.config import RunConfig
from proofs_check.errors import MasseraCheckError
from proofs_check.results import ClaimResult
from verify.report import FigureRef, Report
from verify.run import package_versions, run_metadata, tool_commit

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics before a claims run
    from proofs_check.model import CrawlerModel
    from proofs_check.prediction import Prediction

#: directories no report is ever written into (a typo such as ``--report /`` or ``--out /etc`` must
#: not scatter files there); /var/tmp is the one writable place under /var
SYSTEM_DIRS = ("/etc", "/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/boot", "/dev", "/proc", "/sys",
               "/var")
ALLOWED_UNDER_SYSTEM = ("/var/tmp",)


class OutputPathError(MasseraCheckError):
    """An output directory (--out, --report) or a file inside it cannot be written safely."""

    fix = "give a new or existing directory of your own, e.g. --report reports/my-model"


def _inside(path: str, top: str) -> bool:
    return path == top or path.startswith(top.rstrip("/") + "/")


def check_output_dir(path: Path | str, option: str) -> Path:
    """Refuse an output directory that is empty, ``/``, a system directory or an existing non-directory.

    Both the path as given (made absolute) and its resolution (symlinks followed) are checked, so
    ``/bin`` (a link to /usr/bin) and a link to /etc are refused alike. Returns the path unchanged.
    """
    text = os.fspath(path)
    if not str(text).strip():
        raise OutputPathError(f"{option}: the directory name is empty")
    given = os.path.abspath(text)
    resolved = os.path.realpath(text)
    for candidate in (given, resolved):
        if candidate == "/":
            raise OutputPathError(f"{option} {text}: refusing to write into the root directory /")
        for top in SYSTEM_DIRS:
            if _inside(candidate, top) and not any(_inside(candidate, ok) for ok in ALLOWED_UNDER_SYSTEM):
                raise OutputPathError(f"{option} {text}: refusing to write into the system directory {top}")
    try:
        st = os.stat(text)
    except FileNotFoundError:
        return Path(path)
    except OSError as exc:
        raise OutputPathError(f"cannot use '{text}' ({option}): {exc.strerror or exc}") from None
    if not stat.S_ISDIR(st.st_mode):
        kind = "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a file" if stat.S_ISREG(st.st_mode) else "not a directory"
        raise OutputPathError(f"{option} {text}: exists and is {kind}, not a directory")
    return Path(path)


def _make_dir(path: Path) -> Path:
    """mkdir -p, refusing a symlink or a non-directory where the directory should be."""
    path = Path(path)
    if path.is_symlink() and path.parent != path and path.name in ("figures",):
        raise OutputPathError(f"{path} is a symbolic link: refusing to write figures through it")
    path.mkdir(parents=True, exist_ok=True)
    if not path.is_dir():  # pragma: no cover - mkdir raised already
        raise OutputPathError(f"{path} is not a directory")
    return path


def write_file(directory: Path, name: str, data: str | bytes) -> Path:
    """Create or replace ``directory/name`` with ``data`` without following a symlink.

    The data goes to a fresh temporary file in ``directory`` (created exclusively, mode 0600 then
    0644) and is renamed over the target with :func:`os.replace`, which replaces a link planted at
    the target instead of writing through it. A symlink at the target is refused up front, so the
    user learns about it. ``name`` is one path component: nothing is written outside ``directory``.
    """
    assert name and "/" not in name and name not in (".", ".."), name
    directory = Path(directory)
    target = directory / name
    if target.is_symlink():
        raise OutputPathError(f"{target} is a symbolic link: refusing to write through it",
                              fix="remove the link or choose another directory")
    if target.is_dir():
        raise OutputPathError(f"{target} is a directory: cannot write the file {name} there")
    payload = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(payload)
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)
    except BaseException:
        if os.path.lexists(tmp):
            os.unlink(tmp)
        raise
    return target


def _move_tree(src: Path, dst: Path) -> None:
    """Move the files drawn into the private ``src`` into ``dst`` (same layout), never through a symlink."""
    for root, _dirs, files in os.walk(src):
        rel = Path(root).relative_to(src)
        target_dir = dst / rel
        if target_dir.is_symlink():
            raise OutputPathError(f"{target_dir} is a symbolic link: refusing to write figures through it",
                                  fix="remove the link or choose another directory")
        target_dir.mkdir(parents=True, exist_ok=True)
        for name in files:
            # os.replace renames over a link planted at the target: the link goes, its target is untouched
            os.replace(Path(root) / name, target_dir / name)


class _PrivateDir:
    """A fresh directory (mode 0700, unpredictable name) inside ``parent``, removed afterwards: figures
    are drawn there, where nobody can have planted a link, and then moved into place."""

    def __init__(self, parent: Path) -> None:
        self.path = Path(tempfile.mkdtemp(dir=parent, prefix=".verify-"))

    def __enter__(self) -> Path:
        return self.path

    def __exit__(self, *exc: object) -> None:
        shutil.rmtree(self.path, ignore_errors=True)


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

    out = _make_dir(Path(out))
    figs = (drawn if drawn is not None else paper_figures(out)) if figures else ()
    from proofs_check.paper.findings import summarize

    from verify.render.blueprint import BLUEPRINT_CAPTION, write_blueprint, write_blueprint_figures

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
    if graph is not None:
        written.append(write_blueprint(report, out))
        if figures:
            written += write_blueprint_figures(report, out / "figures")
    if pdf:
        from verify.pdf import build_pdf
        written.append(build_pdf(out / "report.tex"))
    return written


def check_out_dir(out: Path) -> None:
    """Refuse a report directory that cannot be written (before any work is done)."""
    _make_dir(Path(out))


def paper_figures(out: Path) -> tuple[FigureRef, ...]:
    """Draw the paper's figures (fig:crawler, fig:resonance, fig:linear) and the teaching extras."""
    from verify import paper_figures as pf

    out = _make_dir(Path(out))
    _make_dir(out / "figures")
    with _PrivateDir(out) as private:
        refs = pf.draw_all(private)  # references relative to the root: figures/<stem>, the same in out
        _move_tree(private / "figures", out / "figures")
    return refs


def model_report_data(model: CrawlerModel, prediction: Prediction,
                      figures: list[FigureRef] | tuple[FigureRef, ...] = (),
                      certificate: dict[str, Any] | None = None) -> dict[str, Any]:
    """Everything the per-model report shows, as JSON data (model.json is this dict): the model's
    description (``reduced_system`` left out: the report shows the LaTeX forms), the prediction, the
    figures and a metadata block with versions and the seed."""
    from proofs_check.description import describe_model

    desc = {k: v for k, v in describe_model(model).items() if k != "reduced_system"}
    extra = {"certificate": {k: v for k, v in certificate.items() if k != "viscous"}} if certificate else {}
    return {**extra,
        "model": desc,
        "prediction": prediction.to_dict(),
        "figures": [{"label": f.label, "stem": f.stem, "title": f.title, "caption": f.caption} for f in figures],
        "metadata": {"versions": package_versions(), "seed": prediction.seed, "tool_commit": tool_commit(),
                     "paper_sha256": shipped_index().sha256},
    }


def write_model_report(model: CrawlerModel, prediction: Prediction, out_dir: Path, *, pdf: bool = False,
                       certificate: dict[str, Any] | None = None) -> list[Path]:
    """Write out_dir/REPORT.md, report.tex, model.json and figures/ (and report.pdf with ``pdf``).

    Returns the paths written (figures as their PNG and PDF files).
    """
    from verify.model_figures import write_figures
    from verify.render.model_report import render_model_latex, render_model_markdown

    out_dir = _make_dir(Path(out_dir))
    for name in ("REPORT.md", "report.tex", "model.json", "report.pdf", "report.log"):
        if (out_dir / name).is_symlink():  # refused before the figures are drawn, not half-way
            raise OutputPathError(f"{out_dir / name} is a symbolic link: refusing to write through it",
                                  fix="remove the link or choose another directory")
    _make_dir(out_dir / "figures")
    with _PrivateDir(out_dir) as private:
        (private / "figures").mkdir()
        figures = write_figures(model, prediction, private / "figures", private)
        _move_tree(private / "figures", out_dir / "figures")
    data = model_report_data(model, prediction, figures, certificate)
    written = []
    for name, text in (("REPORT.md", render_model_markdown(data)), ("report.tex", render_model_latex(data)),
                       ("model.json", json.dumps(data, sort_keys=True, indent=2, allow_nan=False) + "\n")):
        written.append(write_file(out_dir, name, text))
    for f in figures:
        written += [out_dir / (f.stem + ".png"), out_dir / (f.stem + ".pdf")]
    if pdf:
        from verify.pdf import build_pdf
        written.append(build_pdf(out_dir / "report.tex"))
    return written
