"""reports/report.pdf: report.tex compiled with pdflatex (the one module here that runs a program).

Two passes (the second resolves the longtable widths and hyperref targets), in the .tex's directory
so the relative figure paths resolve, with ``SOURCE_DATE_EPOCH`` fixed so the PDF carries no build
time. A LaTeX error raises :class:`MasseraCheckError` with the log's first error line.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess

from proofs_check.errors import MasseraCheckError
from verify.files import fresh_dir, move_file

#: seconds one pdflatex pass may take: the report compiles in ~2 s; a hang (a missing file prompt
#: despite nonstopmode, a runaway macro) must not block the CLI
PDFLATEX_TIMEOUT = 120
#: the install command named when pdflatex is missing (the packages the report's preamble needs)
INSTALL_HINT = "install it: apt-get install texlive-latex-base texlive-latex-recommended texlive-latex-extra"
#: the date written into the PDF (1980-01-01, the ZIP epoch): fixed, so two builds are identical
SOURCE_DATE_EPOCH = "315532800"
#: the private directory, inside the report directory, where pdflatex writes its files
BUILD_DIR = ".pdflatex-build"


def _first_error(log: str) -> str:
    """The first error of a pdflatex log: a ``! ...`` line (with the ``l.<n>`` line that follows)."""
    lines = log.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("!"):
            where = next((ln.split(" ", 1)[0] for ln in lines[i + 1:i + 12] if ln.startswith("l.")), "")
            return f"{line[1:].strip()} ({where})" if where else line[1:].strip()
    return "no error line in the log"


def build_pdf(tex_path: pathlib.Path, *, keep_log: bool = False) -> pathlib.Path:
    """Compile ``tex_path`` with pdflatex (two passes) and return the path of the PDF beside it; the
    log is kept beside it only on an error, or with ``keep_log``.

    Raises MasseraCheckError when pdflatex is missing (naming the packages to install), times out,
    or reports a LaTeX error (with the first error line of the log).
    """
    tex_path = pathlib.Path(tex_path)
    exe = shutil.which("pdflatex")
    if exe is None:
        raise MasseraCheckError("pdflatex not found on PATH: cannot build the PDF report", fix=INSTALL_HINT)
    if not tex_path.is_file():
        raise MasseraCheckError(f"{tex_path}: no such LaTeX file", fix="render the report first ('verify report')")
    workdir = tex_path.resolve().parent
    # pdflatex writes .aux/.log/.out/.pdf into a fresh private directory (where no link can have been
    # planted), and only the .pdf (or, on an error, the .log) is then renamed into workdir by
    # verify.files.move_file, which replaces a symlink at the target instead of writing through it.
    # The name is fixed (not random) because pdfTeX hashes the output path into the PDF's /ID: two
    # builds must be identical.
    build = fresh_dir(workdir, BUILD_DIR)
    cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", f"-output-directory={BUILD_DIR}",
           tex_path.name]
    env = dict(os.environ, SOURCE_DATE_EPOCH=SOURCE_DATE_EPOCH, FORCE_SOURCE_DATE="1")
    log_path = workdir / (tex_path.stem + ".log")
    try:
        for _pass in range(2):
            try:
                proc = subprocess.run(cmd, cwd=workdir, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                                      timeout=PDFLATEX_TIMEOUT, check=False)
            except subprocess.TimeoutExpired:
                _keep(build, workdir, tex_path.stem + ".log")
                raise MasseraCheckError(f"pdflatex did not finish {tex_path.name} within {PDFLATEX_TIMEOUT} s",
                                        fix=f"see {log_path}") from None
            if proc.returncode != 0:
                _keep(build, workdir, tex_path.stem + ".log")
                log = log_path.read_text(encoding="latin-1") if log_path.is_file() else proc.stdout.decode("latin-1")
                raise MasseraCheckError(f"pdflatex failed on {tex_path.name}: {_first_error(log)}",
                                        fix=f"see {log_path}")
        _keep(build, workdir, tex_path.stem + ".pdf")
        stale = workdir / (tex_path.stem + ".log")  # a successful build leaves no by-product, not even
        if keep_log:  # the log of an earlier failed one
            _keep(build, workdir, tex_path.stem + ".log")
        elif stale.is_file() and not stale.is_symlink():
            stale.unlink()
    finally:
        shutil.rmtree(build, ignore_errors=True)
    pdf = workdir / (tex_path.stem + ".pdf")
    assert pdf.is_file(), f"pdflatex succeeded but wrote no {pdf}"
    return pdf


def _keep(build: pathlib.Path, workdir: pathlib.Path, name: str) -> None:
    """Rename build/name over workdir/name (replacing, never following, a link there), if it exists."""
    if (build / name).is_file():
        move_file(build / name, workdir)
