"""The printed and corrected forms of the statements live in the registry (proofs_check/paper),
and no check module holds a copy of one as code. Each expression of every check module is compared,
normalised, with every part's printed and corrected text; a copy fails this test (the control below
shows that it would)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from proofs_check.paper import statements

CHECKS = Path(__file__).resolve().parents[1] / "proofs_check" / "checks"
#: forms shorter than this are too generic to be a copy of a statement (``2*n``, ``-ip_F``, ``>=``)
MIN_LENGTH = 9
#: (module, form) pairs that are data, not a copy of the judged statement, with the reason
DATA = {
    ("symbolic/s4_resonance.py", "stmt:res-integral.factor (printed)"):
        "ex:resonance's rest length L_1 = A cos(sqrt(2k) t), the data eq:example2 is derived from",
}


def _normal(text: str) -> str:
    """A formula without spacing, module prefixes, SYMBOLS["x"] lookups, float dots or ** vs ^ differences."""
    text = re.sub(r"\b(sp|np|math|mpmath|flint)\.", "", text)
    text = re.sub(r"""SYMBOLS\[["'](\w+)["']\]""", r"\1", text)
    text = text.replace("**", "^").replace(" ", "")
    text = re.sub(r"Rational\((\d+),(\d+)\)", r"\1/\2", text)
    text = re.sub(r"\b(\d+)\.0\b", r"\1", text)
    return text.strip("()")


def forms() -> dict[str, str]:
    """Normalised printed and corrected forms of every expression part -> where it comes from."""
    out = {}
    for st in statements():
        for part in st.parts:
            if part.kind != "expression":
                continue
            for label, text in (("printed", part.printed), ("corrected", part.corrected)):
                if text and len(_normal(text)) >= MIN_LENGTH:
                    out[_normal(text)] = f"{st.id}.{part.name} ({label})"
    return out


def code_expressions(source: str) -> list[str]:
    """The normalised source of every arithmetic expression and call of a module (not strings)."""
    tree = ast.parse(source)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.BinOp, ast.Call, ast.UnaryOp)):
            out.append(_normal(ast.unparse(node)))
    return out


def copies(source: str, known: dict[str, str]) -> list[str]:
    return sorted({known[e] for e in code_expressions(source) if e in known})


def test_no_check_module_holds_a_statement_as_code() -> None:
    known = forms()
    assert len(known) >= 20, "the registry's parts were not found"
    found = {}
    for path in sorted(CHECKS.rglob("*.py")):
        hit = [h for h in copies(path.read_text(encoding="utf-8"), known)
               if (path.relative_to(CHECKS).as_posix(), h) not in DATA]
        if hit:
            found[str(path.relative_to(CHECKS))] = hit
    assert not found, found


@pytest.mark.parametrize("code", [
    "threshold = 4 * K * (1 - sp.cos(sp.pi / (n - 1)))",
    "g = sp.sqrt(2) * sp.sin(sp.sqrt(2 * k) * (t - s)) / (2 * sp.sqrt(k))",
])
def test_the_scan_finds_a_copy(code: str) -> None:
    """Controls: a check that typed a printed or corrected form would be caught."""
    known = forms()
    # the two controls are written as a check would write them; at least one form matches each
    assert copies(code.replace("K", "k"), known) or copies(code, known), code
