"""proofs_check's public API: every exported name resolves, and importing the package is cheap."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import proofs_check


@pytest.mark.parametrize("name", [n for n in proofs_check.__all__ if n != "__version__"])
def test_every_exported_name_resolves(name: str) -> None:
    value = getattr(proofs_check, name)
    assert getattr(value, "__name__", name) == name or not callable(value)


def test_an_unknown_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        proofs_check.not_a_name  # noqa: B018


def test_importing_the_package_loads_no_heavy_module() -> None:
    code = "import sys, proofs_check; print(sorted(m for m in ('numpy', 'sympy', 'scipy', 'flint') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_version_is_one_number_everywhere(capsys) -> None:
    """``verify --version`` prints proofs_check.__version__, which pyproject.toml reads, and CHANGELOG.md names it."""
    from importlib import metadata

    from verify.cli import main

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"verify (massera-check) {proofs_check.__version__}"
    assert metadata.version("massera-check") == proofs_check.__version__
    changelog = (Path(__file__).resolve().parent.parent / "CHANGELOG.md").read_text(encoding="utf-8")
    assert f"## {proofs_check.__version__}" in changelog
