"""A revision of the paper's statements: other texts for the parts of some claims, from a TOML file.

What an author preparing a revision, or a referee proposing a fix, writes::

    ["stmt:eig-PPT"]
    eigenvalue = "2 - 2*cos(j*pi/n)"

    ["hyp:stiffbody"]
    threshold = "4*k*(1 - cos(pi/n))"

Each table is a claim id, each key one of its parts (``verify statements`` lists them), each value an
expression in the model files' safe syntax over the part's symbols: parsed, never evaluated.
:func:`corrected_revision` is the revision that sets every recorded correction (the corrected paper).

Paper: every claim with parts (``verify statements``).
"""

from __future__ import annotations

import difflib
import tomllib
from collections.abc import Mapping
from pathlib import Path

from proofs_check.errors import ExpressionError, ModelError
from proofs_check.paper import statement, statements
from proofs_check.paper.statement import Judged

#: largest revision file read (a revision is a few lines; anything larger is a mistake)
MAX_REVISION_BYTES = 256 * 1024


def corrected_revision() -> dict[str, Judged]:
    """Every statement with a recorded correction, each of its parts at its ``corrected`` text."""
    out = {}
    for s in statements():
        texts = {p.name: p.corrected for p in s.parts if p.corrected}
        if texts:
            out[s.id] = Judged(s).with_texts("corrected", texts)
    return out


def revision_from_mapping(data: Mapping[str, object], *, source: str) -> dict[str, Judged]:
    """The judged statements a ``{claim id: {part: text}}`` mapping gives (validated, parsed).

    Raises ModelError (unknown claim or part, wrong type) or ExpressionError (a text that does not
    parse), naming the claim, the part and the rule.
    """
    known = {s.id for s in statements()}
    out = {}
    for cid, table in data.items():
        if cid not in known:
            close = difflib.get_close_matches(cid, sorted(known), n=3, cutoff=0.5)
            raise ModelError(f"{source}: unknown claim id '{cid}'",
                             fix=f"did you mean {', '.join(close)}?" if close else "run 'verify statements' for the ids")
        st = statement(cid)
        if not st.parts:
            raise ModelError(f"{source}: claim '{cid}' has no parts to revise",
                             fix="run 'verify statements' for the claims with parts")
        if not isinstance(table, Mapping):
            raise ModelError(f"{source}: [{cid}] must be a table of part = \"expression\"", fix="see 'verify statements'")
        names = [p.name for p in st.parts]
        texts = {}
        for name, text in table.items():
            if name not in names:
                raise ModelError(f"{source}: claim '{cid}' has no part '{name}' (its parts: {', '.join(names)})",
                                 fix="use one of its parts")
            if not isinstance(text, str):
                raise ModelError(f"{source}: {cid}.{name} = {text!r} must be a string", fix='write it as "expression"')
            try:
                st.part(name).parse(text, where=f"{source}: {cid}.{name}")
            except ValueError as exc:
                raise ExpressionError(str(exc)) from None
            texts[name] = text
        out[cid] = Judged(st).with_texts(source, texts)
    return out


def load_revision(path: str | Path) -> dict[str, Judged]:
    """The revision in TOML file ``path`` (see the module docstring).

    Raises ModelError for an unreadable or malformed file and the errors of :func:`revision_from_mapping`.
    """
    p = Path(path)
    if not p.is_file():
        what = "a directory" if p.is_dir() else "not found"
        raise ModelError(f"revision file '{p}' is {what}", fix="give a TOML file of [claim-id] tables")
    if p.stat().st_size > MAX_REVISION_BYTES:
        raise ModelError(f"revision file '{p}' is larger than {MAX_REVISION_BYTES} bytes", fix="give only the revised parts")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8-sig"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError, RecursionError) as exc:
        raise ModelError(f"revision file '{p}' is not valid TOML: {str(exc).splitlines()[0]}",
                         fix="write [claim-id] tables of part = \"expression\"") from None
    return revision_from_mapping(data, source=str(p))


def revision_toml(revision: Mapping[str, Judged]) -> str:
    """The TOML text of a revision (e.g. of :func:`corrected_revision`, for a referee to edit)."""
    lines = []
    for cid, judged in revision.items():
        lines.append(f'["{cid}"]')
        for name, text in judged.texts.items():
            lines.append(f'{name} = "{text}"')
        lines.append("")
    return "\n".join(lines)
