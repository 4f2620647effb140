"""The CLI's exit codes and messages: one line and code 2 for user errors, 3 and a traceback for crashes."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from proofs_check.claims.registry import Check, Claim
from proofs_check.config import RunConfig
from proofs_check.results import Kind, Method, Status, Verdict
from verify import cli


def run(argv, capsys):
    code = cli.main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def fake_claims(status: Status, crash: bool = False) -> list[Claim]:
    def check(cfg: RunConfig) -> Verdict:
        if crash:
            raise ZeroDivisionError("boom")
        return Verdict(status, "n = 2", "computed", corrected="x" if status is Status.MISPRINT else "")

    return [Claim("x:fake", Kind.STATEMENT, "s", "a fake claim", "p", checks=(Check("c", Method.SYMBOLIC, check),))]


def test_list_prints_ids_in_order(capsys):
    code, out, _ = run(["claims", "--list"], capsys)
    assert code == cli.ExitCode.OK
    lines = out.splitlines()
    assert lines[0].startswith("eq:massmatrix")
    assert any(line.startswith("th:contrazione") for line in lines)


def test_unknown_claim_id_is_one_line_with_close_match(capsys):
    code, out, err = run(["claims", "th:contrazion", "--quiet"], capsys)
    assert code == cli.ExitCode.USAGE
    assert err.count("\n") == 1 and err.startswith("verify: error: unknown claim id 'th:contrazion'")
    assert "th:contrazione" in err and "Traceback" not in err


def test_missing_model_file_is_a_usage_error(capsys, tmp_path):
    code, _, err = run(["model", str(tmp_path / "nope.toml")], capsys)
    assert code == cli.ExitCode.USAGE
    assert "does not exist" in err and err.count("\n") == 1


def test_malicious_model_file_is_rejected_without_traceback(capsys, tmp_path):
    path = tmp_path / "evil.toml"
    sentinel = tmp_path / "pwned"
    path.write_text(
        'period = 1\nmasses = [1, 1]\nstiffness = 1\nrest_lengths = ["cos(2*pi*t)"]\n'
        f'friction = ["__import__(\'os\').system(\'touch {sentinel}\')", "v"]\n', encoding="utf-8")
    code, _, err = run(["model", str(path)], capsys)
    assert code == cli.ExitCode.USAGE
    assert "friction[0]" in err and "Traceback" not in err and err.count("\n") == 1
    assert not sentinel.exists()


def test_model_json_has_data_and_reduced_system(capsys):
    code, out, _ = run(["model", "paper:ex-linear", "--json"], capsys)
    assert code == cli.ExitCode.OK
    info = json.loads(out)
    assert info["n"] == 2 and info["masses"] == ["1", "1"]
    assert set(info["reduced_system"]) == {"z1", "v1", "v2"}


def test_bad_option_value_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as info:
        cli.main(["simulate", "paper:ex-linear", "--periods", "-1"])
    assert info.value.code == cli.ExitCode.USAGE
    err = capsys.readouterr().err
    assert err.startswith("verify: error:") and err.count("\n") == 1


def test_strict_exits_1_when_a_claim_does_not_hold(capsys, monkeypatch):
    monkeypatch.setattr(cli.claims, "select", lambda ids: fake_claims(Status.MISPRINT))
    code, out, _ = run(["claims", "--strict", "--quiet"], capsys)
    assert code == cli.ExitCode.NOT_HOLDS and "misprint" in out
    code, _, _ = run(["claims", "--quiet"], capsys)
    assert code == cli.ExitCode.OK


def test_strict_exits_0_when_all_hold(capsys, monkeypatch):
    monkeypatch.setattr(cli.claims, "select", lambda ids: fake_claims(Status.HOLDS))
    code, _, _ = run(["claims", "--strict", "--quiet"], capsys)
    assert code == cli.ExitCode.OK


def test_crash_exits_3_with_traceback(capsys, monkeypatch):
    monkeypatch.setattr(cli.claims, "select", lambda ids: fake_claims(Status.HOLDS, crash=True))
    code, _, err = run(["claims", "--quiet"], capsys)
    assert code == cli.ExitCode.CRASH
    assert "Traceback" in err and "ZeroDivisionError" in err and "x:fake" in err


def test_claims_json_fields(capsys):
    code, out, _ = run(["claims", "eq:massmatrix", "--json", "--quiet"], capsys)
    assert code == cli.ExitCode.OK
    (item,) = json.loads(out)
    assert {"id", "kind", "status", "printed", "checks"} <= set(item)


def test_python_dash_m_verify_runs():
    proc = subprocess.run([sys.executable, "-m", "verify", "claims", "--list"], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 0 and "th:Massera_red" in proc.stdout


def test_unwritable_report_directory_is_a_usage_error(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory", encoding="utf-8")
    code, _, err = run(["model", "paper:ex-linear", "--report", str(blocker / "sub")], capsys)
    assert code == cli.ExitCode.USAGE
    assert err.startswith("verify: error: --report") and f"{blocker} exists and is not a directory" in err
    assert "Traceback" not in err and err.count("\n") == 1


def test_oversized_simulation_is_refused(capsys):
    code, _, err = run(["simulate", "paper:ex-linear", "--periods", "1e9"], capsys)
    assert code == cli.ExitCode.USAGE and "exceed the limit" in err


def test_unknown_demo_suggests_a_name(capsys):
    code, _, err = run(["demo", "resonanse"], capsys)
    assert code == cli.ExitCode.USAGE and "resonance" in err and err.count("\n") == 1


def test_cycle_text_and_json_agree(capsys):
    code, out, _ = run(["cycle", "paper:ex-linear"], capsys)
    assert code == cli.ExitCode.OK and out.startswith("limit cycle (linear")
    code, out_json, _ = run(["cycle", "paper:ex-linear", "--json"], capsys)
    cycle = json.loads(out_json)["cycle"]
    assert cycle["found"] is True and f"{cycle['spectral_radius']:.12g}" in out


def test_paper_option_names_labels_that_moved_appeared_or_vanished(tmp_path, capsys) -> None:
    """verify --paper PATH compares a version of the paper with the index the checks were written for."""
    from proofs_check.paper.index import shipped_index

    source = "\n".join(f"\\label{{{x.label}}}" for x in shipped_index().labels if x.label != "eq:dotV")
    path = tmp_path / "paper.tex"
    path.write_text(source + "\n\\label{eq:new}\n", encoding="utf-8")
    assert cli.main(["--paper", str(path), "claims", "--list"]) == 0
    err = capsys.readouterr().err
    assert "vanished: eq:dotV" in err and "appeared: eq:new" in err and "moved: th:Massera_red" in err
    assert cli.main(["--paper", str(tmp_path / "missing.tex"), "claims", "--list"]) == 2
