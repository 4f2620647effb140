"""The README's commands and claim table cannot drift from the code."""

from __future__ import annotations

import json
import re
from pathlib import Path

from verify import docs

ROOT = Path(__file__).resolve().parents[1]


def readme() -> str:
    return (ROOT / "README.md").read_text(encoding="utf-8")


def bash_blocks(text: str) -> list[str]:
    return [b.strip() for b in re.findall(r"```bash\n(.*?)```", text, flags=re.S)]


def test_ci_runs_the_readme_test_command():
    blocks = bash_blocks(readme())
    assert len(blocks) >= 2, "the README gives the main command and the test command"
    test_command = blocks[1]
    assert "pytest" in test_command
    assert test_command in (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def test_main_command_runs_verify():
    assert bash_blocks(readme())[0].endswith("verify")


def test_claims_table_is_current(update_golden):
    table = docs.claims_table(ROOT / "tests")
    text = readme()
    if update_golden:
        (ROOT / "README.md").write_text(docs.splice(text, table), encoding="utf-8")
        text = readme()
    start, end = text.index(docs.BEGIN) + len(docs.BEGIN), text.index(docs.END)
    assert text[start:end].strip() == table.strip(), "README claim table is stale: run pytest --update-golden"


def test_findings_list_matches_the_committed_report(update_golden):
    claims_json = json.loads((ROOT / "reports" / "claims.json").read_text(encoding="utf-8"))
    findings = docs.findings_list(claims_json)
    text = readme()
    if update_golden:
        (ROOT / "README.md").write_text(docs.splice(text, findings, docs.FINDINGS_BEGIN, docs.FINDINGS_END),
                                        encoding="utf-8")
        text = readme()
    start, end = text.index(docs.FINDINGS_BEGIN) + len(docs.FINDINGS_BEGIN), text.index(docs.FINDINGS_END)
    assert text[start:end].strip() == findings.strip(), "README findings are stale: run verify, then pytest --update-golden"


def test_committed_report_covers_the_registry():
    from proofs_check import claims as registry

    claims_json = json.loads((ROOT / "reports" / "claims.json").read_text(encoding="utf-8"))
    assert [c["id"] for c in claims_json["claims"]] == registry.ids(), "reports/ is stale: run verify"
