"""What ``verify`` checks of a command's input before any work: every output path it will write
(:mod:`verify.files`), the Dask scheduler's address (heard once, here), and the ``--paper`` and
``--with`` files.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from proofs_check.errors import MasseraCheckError

#: the largest paper source --paper reads (the paper's is ~60 kB; a long paper's LaTeX is ~1 MB)
MAX_PAPER_BYTES = 4 * 1024 * 1024


def check_inputs(args: argparse.Namespace) -> None:
    """Refuse, before any work, every output path the command will write that is /, in a system
    directory, reached through a symbolic link, or of the wrong kind (see :mod:`verify.files`)."""
    from verify import files

    if args.command is None:
        from verify import output  # (it loads the paper's index: not for commands that need none of it)

        output.check_report_dir(args.out, "--out")
    elif args.command == "demo":
        files.check_tree(args.out, "--out", files=sorted(
            p.name for p in Path(args.out).glob(f"demo-{args.name}-*")) if args.name and Path(args.out).is_dir() else ())
    if getattr(args, "report", None) is not None:
        from verify import output

        output.check_model_report_dir(args.report, "--report")
    if getattr(args, "plot", None) is not None:
        files.check_plot(args.plot, "--plot")
    if getattr(args, "scheduler", None) is not None:  # '' too: an empty address is refused, not ignored
        # checked and heard once here, not by each worker process later (a tarpit would hold every one)
        from proofs_check import parallel

        args.scheduler = parallel.probe_scheduler(args.scheduler)


def compare_paper(path: Path) -> None:
    """Print, on stderr, how the labels of the paper at ``path`` differ from the shipped index."""
    from proofs_check.paper.index import index_paper, shipped_index
    from verify.paperindex import compare

    if not path.is_file():
        raise MasseraCheckError(f"--paper {path}: not a file", fix="give the paper's LaTeX source")
    size = path.stat().st_size
    if size > MAX_PAPER_BYTES:  # checked before the file is read: it is read whole
        raise MasseraCheckError(f"--paper {path}: {size} bytes exceed the limit of {MAX_PAPER_BYTES} bytes for a "
                                "LaTeX source", fix="give the paper's .tex file, not an archive or a PDF")
    new = index_paper(path.read_text(encoding="utf-8", errors="replace"))
    diff = compare(shipped_index(), new)
    for line in diff:
        sys.stderr.write(f"paper: {line}\n")
    if diff:
        sys.stderr.write(f"paper: {len(diff)} labels differ from the version the checks were written for; "
                         "the verdicts below are for that version\n")
    elif new.sha256 != shipped_index().sha256:
        sys.stderr.write("paper: the labels agree with the checked version; the text differs elsewhere\n")
    else:
        sys.stderr.write("paper: the same source as the checked version\n")


def revision_of(spec: str) -> dict:
    """The revision --with names: 'corrected' (every recorded correction) or a TOML file."""
    from proofs_check.paper.revision import corrected_revision, load_revision

    return corrected_revision() if spec == "corrected" else load_revision(spec)
