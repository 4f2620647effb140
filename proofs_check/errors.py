"""The error tree of massera-check: one root, a few branches, each message naming value, rule and fix.

The CLI prints ``verify: error: <message>`` and exits with the code of the branch; no traceback for
these, since they are the user's input, not our bugs.
"""

from __future__ import annotations


class MasseraCheckError(Exception):
    """Root of every error the toolkit raises on purpose (bad input, failed integration, ...)."""

    #: one-line hint appended by the CLI
    fix: str = ""

    def __init__(self, message: str, *, fix: str = "") -> None:
        super().__init__(message)
        if fix:
            self.fix = fix

    def one_line(self) -> str:
        """The message and the fix as one line, for stderr."""
        text = " ".join(str(self).split())
        hint = " ".join(self.fix.split())
        return f"{text}. {hint}" if hint else text


class ExpressionError(MasseraCheckError):
    """An expression string is malformed or uses something outside the whitelist."""

    fix = ("expressions may use numbers, the allowed variables, + - * / ** and parentheses, and "
           "sin cos tan exp log sqrt atan tanh sinh cosh abs sign pi E")


class ModelError(MasseraCheckError):
    """A model (file or object) violates a rule of the paper's Section 2."""

    fix = "correct the model file (see README, 'Model files')"


class IntegrationError(MasseraCheckError):
    """A numerical integration or a Newton iteration failed."""

    fix = "try a smaller tolerance, a shorter horizon, or check that the model is not stiff or singular"


class UnknownClaimError(MasseraCheckError):
    """A claim id is not in the registry."""

    fix = "run 'verify claims --list' for the ids"
