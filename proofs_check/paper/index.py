"""The paper's labels as the compiled paper shows them: an index computed from the LaTeX source.

For every ``\\label`` of ``paper.tex``: the environment it labels, its source line, and its number as
typeset ("Theorem 4.1", "(5.3)", "(A4)", "Example 2"), from the counters the source declares
(``\\numberwithin{equation}{section}``, ``\\numberwithin{theorem}{section}`` with lemma, proposition,
corollary, definition and remark sharing the theorem counter, examples on their own counter,
subequations lettered, the appendix lettered, the hypotheses' ``(A\\arabic*)`` items). The project ships
the index of the paper it was checked against (``index.json``, written by ``python -m verify.paperindex
PATH``), so tests and reports need no copy of the paper.

Paper: every label.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import asdict, dataclass
from importlib import resources

#: theorem-like environments of the paper: name -> printed name (all share the theorem counter)
THEOREM_LIKE = {"theorem": "Theorem", "lemma": "Lemma", "prop": "Proposition", "corol": "Corollary",
                "defin": "Definition", "remark": "Remark"}
#: equation environments numbered line by line
MULTILINE = ("align", "gather", "multline", "eqnarray")

_TOKEN = re.compile(r"\\(section|appendix|begin|end|label|item|notag|nonumber|tag)\b(\*)?(?:\{([^}]*)\})?"
                    r"|(\\\\)|(%)")


@dataclass(frozen=True)
class Label:
    """One label: ``kind`` is the environment (equation, theorem, lemma, item, figure, section, ...)."""

    label: str
    kind: str
    line: int
    number: str


@dataclass(frozen=True)
class PaperIndex:
    """Every label of one version of the paper, in source order, with the source's sha256."""

    sha256: str
    labels: tuple[Label, ...]

    def get(self, label: str) -> Label | None:
        """The entry of ``label`` (None when the paper has no such label)."""
        return next((x for x in self.labels if x.label == label), None)

    def to_dict(self) -> dict:
        return {"sha256": self.sha256, "labels": [asdict(x) for x in self.labels]}

    @classmethod
    def from_dict(cls, data: dict) -> PaperIndex:
        return cls(data["sha256"], tuple(Label(**x) for x in data["labels"]))


def _letter(k: int) -> str:
    return chr(ord("a") + k - 1)


def index_paper(text: str) -> PaperIndex:
    """The index of the LaTeX source ``text`` (see the module docstring)."""
    section, appendix, theorem, example, equation = 0, False, 0, 0, 0
    sub_parent, sub_k = None, 0
    stack: list[str] = []        # open environments
    items: list[int] = []        # item counters of the open lists
    enum_formats: list[str] = []  # their label formats ("A\\arabic*"; "" for itemize and plain lists)
    last_count: dict[str, int] = {}  # the last count of each format, for ``resume``
    current: tuple[str, str] | None = None  # (kind, number) the next \label names
    line_has_number = False
    out: list[Label] = []

    def sec_no() -> str:
        return chr(ord("A") + section - 1) if appendix else str(section)

    def next_equation() -> str:
        nonlocal equation, sub_k
        if sub_parent is not None:
            sub_k += 1
            return f"({sub_parent}{_letter(sub_k)})"
        equation += 1
        return f"({sec_no()}.{equation})"

    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw
        for m in _TOKEN.finditer(line):
            cmd, star, arg, newline, comment = m.groups()
            if comment:
                break  # the rest of the line is a comment (\% never starts a token here)
            if newline:
                # a line break ends one numbered line of a multiline environment
                if stack and stack[-1] in MULTILINE and not line_has_number and current is None:
                    next_equation()
                current, line_has_number = (None, False) if stack and stack[-1] in MULTILINE else (current, line_has_number)
                continue
            if cmd == "appendix":
                appendix, section = True, 0
            elif cmd == "section" and not star:
                section, theorem, equation = section + 1, 0, 0
                current = ("section", sec_no())
            elif cmd == "begin":
                env = arg or ""
                stack.append(env)
                if env in THEOREM_LIKE:
                    theorem += 1
                    current = (env, f"{THEOREM_LIKE[env]} {sec_no()}.{theorem}")
                elif env == "example":
                    example += 1
                    current = (env, f"Example {example}")
                elif env == "equation" and not star:
                    current = ("equation", next_equation())
                elif env == "subequations":
                    equation += 1
                    sub_parent, sub_k = f"{sec_no()}.{equation}", 0
                elif env in MULTILINE and not star:
                    current, line_has_number = None, False
                elif env in ("enumerate", "itemize"):
                    fmt = re.search(r"label=\\textup\{\(([^)]*)\)\}", line) if env == "enumerate" else None
                    start = re.search(r"start=(\d+)", line)
                    fmt_text = fmt.group(1) if fmt else ""
                    enum_formats.append(fmt_text)
                    resumed = last_count.get(fmt_text, 0) if "resume" in line else 0
                    items.append(int(start.group(1)) - 1 if start else resumed)
                elif env == "figure":
                    current = ("figure", "")
            elif cmd == "end":
                env = arg or ""
                if stack and stack[-1] == env:
                    stack.pop()
                if env == "subequations":
                    sub_parent = None
                elif env in MULTILINE and not line_has_number and current is None and env != "subequations":
                    next_equation()  # the last line of an align has no trailing \\
                elif env in ("enumerate", "itemize") and items:
                    last_count[enum_formats.pop()] = items.pop()
            elif cmd == "item" and items:
                items[-1] += 1
                fmt = enum_formats[-1]
                if fmt:
                    number = "(" + fmt.replace(r"\arabic*", str(items[-1])).replace("$^*$", "*") + ")"
                    current = ("item", number)
            elif cmd in ("notag", "nonumber"):
                line_has_number = True  # this line takes no number
                current = None
            elif cmd == "label" and arg is not None:
                if stack and stack[-1] in MULTILINE and current is None:
                    current, line_has_number = ("equation", next_equation()), True
                kind, number = current if current is not None else (stack[-1] if stack else "text", "")
                out.append(Label(arg, kind, lineno, number))
    return PaperIndex(hashlib.sha256(text.encode("utf-8")).hexdigest(), tuple(out))



def shipped_index() -> PaperIndex:
    """The index of the paper this version of massera-check was checked against (``index.json``)."""
    data = json.loads(resources.files("proofs_check.paper").joinpath("index.json").read_text(encoding="utf-8"))
    return PaperIndex.from_dict(data)
