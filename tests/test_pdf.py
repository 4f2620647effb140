"""build_pdf: compiles, is reproducible, and turns a missing pdflatex or a LaTeX error into one clear
MasseraCheckError (the CLI prints it as one line)."""

from __future__ import annotations

import os
import pathlib
import shutil

import pytest

from proofs_check.errors import MasseraCheckError
from verify import pdf
from verify.pdf import build_pdf

# skipped on a user's machine without LaTeX; under CI (which installs it) a missing pdflatex fails the test
needs_pdflatex = pytest.mark.skipif(shutil.which("pdflatex") is None and not os.environ.get("CI"),
                                    reason="pdflatex not installed (CI installs texlive-latex-base/recommended/extra)")

MINIMAL = "\\documentclass{article}\n\\begin{document}\nHello, $x^2$.\n\\end{document}\n"


def test_missing_pdflatex_names_the_packages(tmp_path: pathlib.Path, monkeypatch: pytest.MonkeyPatch) -> None:
    tex = tmp_path / "report.tex"
    tex.write_text(MINIMAL, encoding="ascii")
    monkeypatch.setattr(pdf.shutil, "which", lambda name: None)
    with pytest.raises(MasseraCheckError) as err:
        build_pdf(tex)
    assert "pdflatex not found" in str(err.value)
    assert "apt-get install texlive-latex-base texlive-latex-recommended texlive-latex-extra" in err.value.one_line()


@needs_pdflatex
def test_missing_tex_file(tmp_path: pathlib.Path) -> None:
    with pytest.raises(MasseraCheckError, match="no such LaTeX file"):
        build_pdf(tmp_path / "absent.tex")


@needs_pdflatex
def test_builds_reproducibly(tmp_path: pathlib.Path) -> None:
    tex = tmp_path / "report.tex"
    tex.write_text(MINIMAL, encoding="ascii")
    first = build_pdf(tex).read_bytes()
    second = build_pdf(tex).read_bytes()
    assert first.startswith(b"%PDF")
    assert first == second, "two builds of one .tex differ (a timestamp in the PDF?)"


@needs_pdflatex
def test_a_successful_build_leaves_only_the_pdf(tmp_path: pathlib.Path) -> None:
    tex = tmp_path / "report.tex"
    tex.write_text(MINIMAL.replace("Hello", "\\undefinedmacro Hello"), encoding="ascii")
    with pytest.raises(MasseraCheckError):
        build_pdf(tex)
    assert (tmp_path / "report.log").is_file()  # the failed build's log is kept, for its error
    tex.write_text(MINIMAL, encoding="ascii")
    build_pdf(tex)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.pdf", "report.tex"]


@needs_pdflatex
def test_latex_error_reports_the_first_error_line(tmp_path: pathlib.Path) -> None:
    tex = tmp_path / "report.tex"
    tex.write_text(MINIMAL.replace("Hello", "\\undefinedmacro Hello"), encoding="ascii")
    with pytest.raises(MasseraCheckError) as err:
        build_pdf(tex)
    assert "Undefined control sequence" in str(err.value) and "l.3" in str(err.value)
    assert "report.log" in err.value.fix


@needs_pdflatex
def test_outputs_never_follow_a_planted_symlink(tmp_path: pathlib.Path) -> None:
    # pdflatex writes into a private directory; only the .pdf and .log are renamed into place, over
    # (not through) a link planted there, and nothing else is left beside the .tex
    victim = tmp_path / "victim"
    victim.write_text("precious", encoding="ascii")
    out = tmp_path / "out"
    out.mkdir()
    tex = out / "report.tex"
    tex.write_text(MINIMAL, encoding="ascii")
    for name in ("report.log", "report.pdf"):
        (out / name).symlink_to(victim)
    pdf_path = build_pdf(tex)
    assert victim.read_text(encoding="ascii") == "precious"
    assert pdf_path.read_bytes().startswith(b"%PDF") and not pdf_path.is_symlink()
    # the planted report.log is left alone (a successful build keeps no log), and no .aux/.out is left
    assert sorted(p.name for p in out.iterdir()) == ["report.log", "report.pdf", "report.tex"]
    assert (out / "report.log").is_symlink()
