"""The committed reports/ (what the README's main command writes) read as a referee needs them: the
findings table within the first 60 lines, with severities and paper lines; chains as single entries;
no sympy syntax or Python truth values in the prose; a third of the first report's length; every
claim of claims.json present in REPORT.md.

These tests read the files `verify` wrote; tests/test_markdown.py tests the renderer itself on a
fixed sample. A report regenerated after a change must pass them again.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

REPORTS = Path(__file__).resolve().parents[1] / "reports"
#: REPORT.md had 3,166 lines when the referee-report issue was filed; the issue asks for a third
FIRST_REPORT_LINES = 3166
#: sympy's printed forms a reader must never see: a power, an absolute value, a derivative
SYMPY_SYNTAX = re.compile(r"[\w)]\*\*[\w(]|\\\*\\\*|\bAbs\(|\bDerivative\(")
TRUTH_WORDS = re.compile(r"\b(True|False)\b")


@pytest.fixture(scope="module")
def report() -> str:
    return (REPORTS / "REPORT.md").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def claims() -> dict:
    return json.loads((REPORTS / "claims.json").read_text(encoding="utf-8"))


def _prose(report: str) -> str:
    """REPORT.md without its metadata table (package versions and commands are not prose) and without
    code spans and math (whose ``**`` or ``True`` would be a formula's or an identifier's)."""
    body = report.split("\n## Metadata", 1)[0]
    body = re.sub(r"\$`.*?`\$", "", body)
    body = re.sub(r"```math\n.*?\n```", "", body, flags=re.S)
    return re.sub(r"`[^`]*`", "", body)


def test_the_findings_table_is_on_the_first_screen(report: str, claims: dict) -> None:
    head = report.splitlines()[:60]
    table = [line for line in head if re.match(r"^\| \*\*(major|minor|typo)\*\* \|", line)]
    not_holding = [c for c in claims["claims"] if c["status"] != "holds"]
    assert table, "no findings table in the first 60 lines"
    assert all(re.search(r"line \d+", row) for row in table), "a finding without its paper line"
    # the chains: the stiff-body chain is one row naming all its claims, in the order of the argument
    chain = [row for row in table if "stmt:eig-PPT" in row]
    assert len(chain) == 1 and all(c in chain[0] for c in ("stmt:lambda-min-B", "hyp:stiffbody", "lemma:stiff_dissip"))
    assert chain[0].index("stmt:eig-PPT") < chain[0].index("hyp:stiffbody") < chain[0].index("lemma:stiff_dissip")
    # every claim that does not hold is in some row
    assert all(any(f"`{c['id']}`" in row for row in table) for c in not_holding)
    # the counts sentence says how many hold by proof and by evidence
    assert any(re.search(r"\d+ claims: \d+ hold \(.*by proof.*by evidence", line) for line in head)


def test_no_sympy_syntax_or_truth_values_in_the_prose(report: str) -> None:
    prose = _prose(report)
    assert not SYMPY_SYNTAX.findall(prose), SYMPY_SYNTAX.findall(prose)[:5]
    assert not TRUTH_WORDS.findall(prose), [prose[max(0, m.start() - 60):m.end()]
                                           for m in TRUTH_WORDS.finditer(prose)][:5]


def test_the_controls_of_the_prose_tests_fail_on_what_they_forbid() -> None:
    assert SYMPY_SYNTAX.search("(c**2 - Abs(c))") and SYMPY_SYNTAX.search(r"c\*\*2")
    assert SYMPY_SYNTAX.search("9*z1(t)*Derivative(z2(t), t)")
    assert not SYMPY_SYNTAX.search("| **major** | the **bold** word")
    assert TRUTH_WORDS.search("an attractor is found too (True)") and not _prose("`True`").strip()


def test_length_and_completeness(report: str, claims: dict) -> None:
    assert len(report.splitlines()) <= FIRST_REPORT_LINES // 3
    for claim in claims["claims"]:
        assert f'<a id="claim-{re.sub(r"[^A-Za-z0-9]+", "-", claim["id"]).strip("-")}"></a>' in report, claim["id"]
    assert report.count("<details>") == report.count("</details>") == len(claims["claims"])


def test_what_it_affects_names_no_internal_function(report: str) -> None:
    sentences = re.findall(r"\*\*What it affects\.\*\* (.*)", report)
    assert sentences
    for sentence in sentences:
        assert not re.search(r"\bcheck_\w+|\w+\.py\b|\w+\.check", sentence), sentence


def test_a_shared_counterexample_is_written_once(report: str) -> None:
    # the B-symmetry counterexample (eq:Vcoerc, eq:dotV, lemma:stiff_dissip share it) appears once
    assert report.count(r"\sqrt{61}") == 1
