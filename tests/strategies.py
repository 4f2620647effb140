"""The hypothesis strategies of the test suite: they live in :mod:`proofs_check.strategies`, where
``verify``'s property checks use them too; this module re-exports them for the tests."""

from proofs_check.strategies import *  # noqa: F401,F403 - the re-export is this module's purpose
from proofs_check.strategies import MONOTONE_KINDS, PERIODS, __all__, stiff_bound  # noqa: F401
