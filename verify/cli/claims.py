"""The commands that run the paper's claims: ``verify`` (every claim, the reports written),
``verify claims`` and ``verify statements``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import TYPE_CHECKING

from proofs_check.config import RunConfig
from proofs_check.results import ClaimResult, Status
from verify.cli.inputs import revision_of
from verify.cli.parser import ExitCode
from verify.cli.progress import run_selected
from verify.render import text

if TYPE_CHECKING:  # the registry imports every check (sympy-heavy, ~1 s): only the commands that run claims load it
    from proofs_check.claims.registry import Claim


def cmd_statements(args: argparse.Namespace) -> int:
    from proofs_check import claims as registry
    from proofs_check.paper import statement, statements
    from proofs_check.paper.revision import corrected_revision, revision_toml

    if args.toml:
        print(revision_toml(corrected_revision()), end="")
        return ExitCode.OK
    chosen = [statement(registry.get(i).id) for i in args.ids] if args.ids else [s for s in statements() if s.parts]
    data = [{"id": s.id, "title": s.title,
             "parts": [{"name": p.name, "kind": p.kind, "printed": p.printed, "symbols": list(p.symbols),
                        "line": p.line, **({"corrected": p.corrected} if p.corrected else {})} for p in s.parts]}
            for s in chosen]
    if args.json:
        print(json.dumps(data, indent=2, sort_keys=True))
        return ExitCode.OK
    print(text.format_statements(data))
    return ExitCode.OK


def select(ids: list[str]) -> list[Claim]:
    from proofs_check import claims as registry

    if not ids:
        return list(registry.all_claims())
    wanted = {registry.get(i).id for i in ids}  # raises with close matches on an unknown id
    return [c for c in registry.all_claims() if c.id in wanted]  # the paper's order


def strict_code(results: list[ClaimResult], strict: bool) -> int:
    if strict and any(r.status is not Status.HOLDS for r in results):
        return ExitCode.NOT_HOLDS
    return ExitCode.OK


def cmd_claims(args: argparse.Namespace, cfg: RunConfig) -> int:
    from proofs_check import claims as registry

    if args.list:
        for c in registry.all_claims():
            print(f"{c.id:<28} {c.kind.value:<12} {c.title}")
        return ExitCode.OK
    revision = revision_of(args.revision) if args.revision else None
    selected = select(args.ids) if args.ids or revision is None else select(sorted(revision))
    if args.scheduler:
        cfg = dataclasses.replace(cfg, scheduler=args.scheduler)
    results, _ = run_selected(selected, cfg, args.quiet, revision, jobs=args.jobs)
    if args.json:
        print(json.dumps([r.to_dict() for r in results], indent=2, sort_keys=True))
    else:
        print(text.format_table(results))
    return strict_code(results, args.strict)


def cmd_all(args: argparse.Namespace, cfg: RunConfig, argv: list[str]) -> int:
    import functools

    from proofs_check.parallel import default_jobs
    from verify import files, output
    from verify.run import run_metadata

    if args.scheduler:
        cfg = dataclasses.replace(cfg, scheduler=args.scheduler)
    metadata = run_metadata(cfg, argv)  # the checkout as it was before this run rewrote reports/
    jobs = args.jobs or default_jobs()
    # the paper's figures do not depend on the claims' results: with processes they are drawn in the
    # pool beside the claims (the output directory is checked first, so a bad --out fails at once)
    draw = None
    if not args.no_figures and jobs > 1:
        files.make_dir(args.out)  # checked already (check_inputs)
        draw = functools.partial(output.paper_figures, args.out)
    results, figs = run_selected(select([]), cfg, args.quiet, jobs=jobs, alongside=draw)
    print(text.format_findings(results))
    print()
    print(text.format_table(results))
    import shutil

    pdf = args.pdf or (not args.no_pdf and shutil.which("pdflatex") is not None)
    if not pdf and not args.no_pdf:
        sys.stderr.write("note: pdflatex not found, reports/report.pdf not built (install: apt-get install "
                         "texlive-latex-base texlive-latex-recommended texlive-latex-extra)\n")
    if shutil.which("dot") is None:
        sys.stderr.write("note: Graphviz's dot not found, reports/blueprint.html and the blueprint figure not "
                         "written (install: apt-get install graphviz)\n")
    written = output.write_reports(results, cfg, argv, out=args.out, figures=not args.no_figures, pdf=pdf,
                                   drawn=figs, metadata=metadata)
    for path in written:
        sys.stderr.write(f"wrote {path}\n")
    return strict_code(results, args.strict)
