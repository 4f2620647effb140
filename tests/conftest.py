"""Shared pytest configuration: hypothesis profiles and the ``--update-golden`` option.

Profiles (chosen by ``HYPOTHESIS_PROFILE``, else ``ci`` when ``CI`` is set, else ``dev``):

- ``dev``: fast feedback while editing, ~20 examples per property;
- ``ci``: derandomized (the same examples on every run, so a red CI is reproducible), no example
  database, no deadline (shared runners have noisy timings), ``print_blob`` for reproduction;
- ``thorough``: 500 examples per property, for a release or a suspected bug.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

# Drawing a crawler model builds sympy expressions and lambdifies them (a few ms each); on a machine
# shared by several jobs that can trip the too_slow health check without anything being wrong.
_SLOW_DATA = [HealthCheck.too_slow]

# No deadline anywhere: the properties integrate ODEs and build sympy objects, whose wall-clock time
# on a shared 2-core machine varies by more than any deadline that would still mean something.
settings.register_profile("dev", max_examples=20, deadline=None, suppress_health_check=_SLOW_DATA)
settings.register_profile("ci", max_examples=50, derandomize=True, deadline=None, database=None,
                          print_blob=True, suppress_health_check=_SLOW_DATA)
settings.register_profile("thorough", max_examples=500, deadline=None, suppress_health_check=_SLOW_DATA)


def _profile_name() -> str:
    explicit = os.environ.get("HYPOTHESIS_PROFILE")
    if explicit:
        return explicit
    return "ci" if os.environ.get("CI") else "dev"


settings.load_profile(_profile_name())


def pytest_configure(config: pytest.Config) -> None:
    # When a property fails, hypothesis writes a source patch with the failing example, importing
    # libcst -> typing_inspect -> mypy_extensions, which warns on import. Under filterwarnings=error
    # that warning, raised inside hypothesis's report hook, becomes an INTERNALERROR that hides the
    # very failure being reported; it is a third-party deprecation, not ours.
    config.addinivalue_line("filterwarnings", "ignore:mypy_extensions.TypedDict is deprecated:DeprecationWarning")


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite the golden files of rendered output instead of comparing against them")


def pytest_report_header(config: pytest.Config) -> str:
    return f"hypothesis profile: {_profile_name()}"


@pytest.fixture
def update_golden(request: pytest.FixtureRequest) -> bool:
    """True when the run was started with ``--update-golden``."""
    return bool(request.config.getoption("--update-golden"))
