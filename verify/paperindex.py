"""``python -m verify.paperindex PATH [--check]``: write (or check) the shipped index of the paper's labels.

Writes ``proofs_check/paper/index.json`` from the LaTeX source at PATH: every label, its kind, source
line and number as typeset, and the source's sha256. With ``--check`` nothing is written: the labels of
PATH are compared with the shipped index, and those that moved, appeared or vanished are named (exit 1
when the index is not current).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from proofs_check.paper.index import PaperIndex, index_paper, shipped_index

INDEX_PATH = Path(__file__).resolve().parents[1] / "proofs_check" / "paper" / "index.json"


def compare(old: PaperIndex, new: PaperIndex) -> list[str]:
    """One line per label that moved (line or number), appeared or vanished between two indexes."""
    before = {x.label: x for x in old.labels}
    after = {x.label: x for x in new.labels}
    out = [f"vanished: {k}" for k in before if k not in after]
    out += [f"appeared: {k} (line {after[k].line}, {after[k].number or after[k].kind})" for k in after if k not in before]
    for k in before.keys() & after.keys():
        a, b = before[k], after[k]
        if (a.line, a.number) != (b.line, b.number):
            out.append(f"moved: {k} from line {a.line} {a.number} to line {b.line} {b.number}".rstrip())
    return sorted(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m verify.paperindex", description=__doc__.splitlines()[0])
    parser.add_argument("paper", type=Path, help="the paper's LaTeX source")
    parser.add_argument("--check", action="store_true", help="compare with the shipped index; write nothing")
    args = parser.parse_args(argv)
    if not args.paper.is_file():
        sys.stderr.write(f"verify.paperindex: error: '{args.paper}' is not a file. Give the paper's .tex source.\n")
        return 2
    new = index_paper(args.paper.read_text(encoding="utf-8"))
    if args.check:
        diff = compare(shipped_index(), new)
        for line in diff:
            print(line)
        same = not diff and new.sha256 == shipped_index().sha256
        print("the shipped index is current" if same else
              ("the labels agree; the source differs elsewhere" if not diff else "the shipped index is not current"))
        return 0 if not diff else 1
    from verify.files import write_bytes

    write_bytes(INDEX_PATH, json.dumps(new.to_dict(), indent=1, ensure_ascii=False) + "\n")
    print(f"wrote {INDEX_PATH} ({len(new.labels)} labels)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
