"""Results as frozen data: the verdict of one check, the verdict of one claim.

A false claim is a result (``fails``, ``misprint``, ``gap``); being unable to decide is
``undetermined`` with a reason; a crash is a bug and never becomes a result.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import PurePath
from typing import Any


class Status(str, enum.Enum):
    """The verdict on a claim, or on one check of it."""

    HOLDS = "holds"                  # verified as printed (within the check's stated scope)
    MISPRINT = "misprint"            # false as printed; a corrected statement was verified
    GAP = "gap"                      # a proof step needs a hypothesis the paper does not state
    FAILS = "fails"                  # false, with a counterexample
    UNDETERMINED = "undetermined"    # no check could decide; the reason is recorded


class Method(str, enum.Enum):
    """How a check decides."""

    SYMBOLIC = "symbolic"
    NUMERIC = "numeric"
    PROPERTY = "property"
    CERTIFIED = "certified"


class Strength(str, enum.Enum):
    """How strong a decided verdict is, strongest first."""

    PROOF = "proof"          # an exact symbolic identity for symbolic general n, or a certified enclosure of
                             # exactly the quantity claimed
    FINITE = "finite"        # exact (or certified), for every n up to a stated N
    INSTANCE = "instance"    # exact or certified, for named models only
    EVIDENCE = "evidence"    # floating-point or property runs on K models


#: the order of strengths, strongest first
STRENGTH_ORDER = (Strength.PROOF, Strength.FINITE, Strength.INSTANCE, Strength.EVIDENCE)


def default_strength(method: Method) -> Strength:
    """The strength of a verdict that states none, by its method alone (nothing is read from the scope's
    words): certified checks are ``instance``, numeric and property runs ``evidence``, and a symbolic
    check ``finite``, the weakest exact grade: a symbolic argument for every n declares ``proof``."""
    if method is Method.SYMBOLIC:
        return Strength.FINITE
    if method is Method.CERTIFIED:
        return Strength.INSTANCE
    return Strength.EVIDENCE


class Kind(str, enum.Enum):
    """What a claim of the paper is."""

    HYPOTHESIS = "hypothesis"
    DEFINITION = "definition"
    EQUATION = "equation"
    THEOREM = "theorem"
    LEMMA = "lemma"
    COROLLARY = "corollary"
    PROPOSITION = "proposition"
    EXAMPLE = "example"
    REMARK = "remark"
    STATEMENT = "statement"


#: precedence when a claim's checks disagree: a refutation outranks a confirmation
_SEVERITY = {Status.FAILS: 4, Status.MISPRINT: 3, Status.GAP: 2, Status.HOLDS: 1, Status.UNDETERMINED: 0}


def to_json_value(value: Any, *, nonfinite: str = "string") -> Any:
    """``value`` as JSON data: the one encoder of every output (claims.json, model.json, ``--json``).

    sympy integers become int, other sympy numbers float, other sympy objects their string; numpy
    scalars and arrays Python numbers and lists; enums their value; paths POSIX strings; containers
    are converted recursively. JSON has no NaN or infinity: with ``nonfinite="string"`` such floats
    become ``"NaN"``, ``"Infinity"``, ``"-Infinity"`` (JavaScript's spelling); ``"keep"`` leaves them
    as floats (for data still to be computed with, e.g. a check's ``details``).
    """
    import numpy as np
    import sympy as sp

    if isinstance(value, enum.Enum):  # first: Status and Method are str enums
        return to_json_value(value.value, nonfinite=nonfinite)
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        if nonfinite == "string" and not math.isfinite(value):
            return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
        return float(value)  # also numpy.float64, a float subclass
    if isinstance(value, Mapping):
        return {str(k): to_json_value(v, nonfinite=nonfinite) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_json_value(v, nonfinite=nonfinite) for v in value]
    if isinstance(value, PurePath):
        return value.as_posix()
    if isinstance(value, np.ndarray):
        return to_json_value(value.tolist(), nonfinite=nonfinite)
    if isinstance(value, np.generic):
        return to_json_value(value.item(), nonfinite=nonfinite)
    if isinstance(value, sp.Basic):
        if value.is_Integer:
            return int(value)
        if value.is_Number:
            return to_json_value(float(value), nonfinite=nonfinite)
        return str(value)
    return value


def json_value(value: Any) -> Any:
    """``to_json_value`` keeping non-finite floats (the form of a check's ``details``)."""
    return to_json_value(value, nonfinite="keep")


@dataclass(frozen=True)
class Verdict:
    """What a check function returns: the verdict without the check's name and method.

    ``scope`` ("general n", "n = 2..12", "400 drawn models"), ``evidence`` (one line), ``tolerance``
    (value and why it suffices), ``printed``/``corrected`` (LaTeX from ``sympy.latex`` of the
    expressions that were checked, or short text where the statement is not a formula),
    ``consequences`` (which later claims use it and whether they survive), ``details`` (JSON numbers).
    """

    status: Status
    scope: str
    evidence: str
    tolerance: str = ""
    printed: str = ""
    corrected: str = ""
    consequences: str = ""
    details: dict[str, Any] = field(default_factory=dict)
    #: how strong the verdict is where it decided (None: the method's default, see default_strength)
    strength: Strength | None = None


@dataclass(frozen=True, kw_only=True)
class CheckResult(Verdict):
    """What one check found: its :class:`Verdict`, stamped with the check's name and method.

    Built by the registry's runner (``claims.registry.Check.run``), so a result always names the
    computation that produced it.
    """

    name: str
    method: Method
    #: the witnesses of the exact steps the check relied on (plain data, proofs_check.witnesses' kinds)
    witnesses: tuple[dict[str, Any], ...] = ()
    #: witnesses not kept by the size caps
    witnesses_omitted: int = 0
    #: the independent re-checker's answer on them: True, False (rejected), None (not rechecked, or none)
    rechecked: bool | None = None
    #: why (one line)
    recheck: str = ""

    def __post_init__(self) -> None:
        assert isinstance(self.method, Method) and isinstance(self.status, Status)
        assert self.scope and self.evidence, "a check must state its scope and its evidence"
        if self.status is Status.MISPRINT:
            assert self.corrected, "a misprint must carry the corrected statement"
        if self.strength is None:
            object.__setattr__(self, "strength", default_strength(self.method))
        object.__setattr__(self, "details", json_value(self.details))

    @classmethod
    def stamp(cls, verdict: Verdict, *, name: str, method: Method) -> CheckResult:
        """``verdict`` as the result of the check ``name`` by ``method``."""
        return cls(name=name, method=method, **{f.name: getattr(verdict, f.name) for f in fields(Verdict)})

    @property
    def passed(self) -> bool:
        """True when the statement as printed passed this check."""
        return self.status is Status.HOLDS

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "method": self.method}
        out.update({f.name: getattr(self, f.name) for f in fields(Verdict)})
        out["method"] = self.method.value
        out["status"] = self.status.value
        out["strength"] = self.strength.value if self.strength is not None else None
        out["passed"] = self.passed
        out["rechecked"] = self.rechecked
        out["recheck"] = self.recheck
        out["witnesses"] = len(self.witnesses)
        out["witness_kinds"] = sorted({str(w.get("kind")) for w in self.witnesses})
        out["witnesses_omitted"] = self.witnesses_omitted
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> CheckResult:
        kwargs = {f.name: data[f.name] for f in fields(cls) if f.name in data and f.name != "witnesses"}
        kwargs["method"] = Method(kwargs["method"])
        kwargs["status"] = Status(kwargs["status"])
        if kwargs.get("strength") is not None:
            kwargs["strength"] = Strength(kwargs["strength"])
        return cls(**kwargs)


@dataclass(frozen=True)
class ClaimResult:
    """A claim of the paper and the verdict of all its checks."""

    id: str
    kind: Kind
    section: str
    title: str
    printed: str
    checks: tuple[CheckResult, ...]
    status: Status
    reason: str = ""
    corrected: str = ""
    uses: tuple[str, ...] = ()
    #: the strength of the strongest check that decided, lowered one step when a check stayed undetermined
    strength: Strength | None = None
    #: the checks that could not decide (shown beside the verdict)
    undecided: tuple[str, ...] = ()
    #: the claims this one rests on through ``uses`` (transitively) that have a gap, or a major misprint
    conditional_on: tuple[str, ...] = ()
    #: which statement was judged: "paper" (as printed) or the file of a revision (verify claims --with)
    statement: str = "paper"
    #: where the claim stands in the paper's source (line) and its number as typeset ("Theorem 4.1", "(7.5)")
    line: int = 0
    number: str = ""

    @property
    def rechecked(self) -> bool | None:
        """The independent re-checker on the claim's exact checks: True when each of them was rechecked,
        False when one was rejected, None when none was, or one could not be (no witness, an unsupported kind)."""
        flags = [c.rechecked for c in self.checks if c.recheck]
        if not flags:
            return None
        if any(f is False for f in flags):
            return False
        return True if all(f is True for f in flags) else None

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "kind": self.kind.value,
            "section": self.section,
            "title": self.title,
            "status": self.status.value,
            "strength": self.strength.value if self.strength else None,
            "undecided": list(self.undecided),
            "conditional_on": list(self.conditional_on),
            "statement": self.statement,
            "line": self.line,
            "number": self.number,
            "printed": self.printed,
            "corrected": self.corrected,
            "reason": self.reason,
            "uses": list(self.uses),
            "rechecked": self.rechecked,
            "checks": [c.to_dict() for c in self.checks],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ClaimResult:
        return cls(
            id=data["id"], kind=Kind(data["kind"]), section=data["section"], title=data["title"],
            printed=data["printed"], status=Status(data["status"]), reason=data.get("reason", ""),
            corrected=data.get("corrected", ""), uses=tuple(data.get("uses", ())),
            checks=tuple(CheckResult.from_dict(c) for c in data["checks"]),
            strength=Strength(data["strength"]) if data.get("strength") else None,
            undecided=tuple(data.get("undecided", ())), conditional_on=tuple(data.get("conditional_on", ())),
            statement=data.get("statement", "paper"), line=data.get("line", 0), number=data.get("number", ""),
        )


@dataclass(frozen=True)
class Combined:
    """What a claim's checks say together (see :func:`combine`)."""

    status: Status
    reason: str
    corrected: str
    strength: Strength | None
    undecided: tuple[str, ...]


def combine(checks: tuple[CheckResult, ...]) -> Combined:
    """The claim's verdict from its checks.

    A refutation (fails > misprint > gap) outranks a confirmation. Undetermined checks never vanish:
    they are listed in ``undecided``, and a verdict reached beside them has its strength lowered one
    step. The strength is that of the strongest check that reached the claim's verdict. A claim whose
    checks are all undetermined, or that has none, is undetermined with the reasons joined.
    """
    if not checks:
        return Combined(Status.UNDETERMINED, "no check implemented", "", None, ())
    undecided = tuple(c.name for c in checks if c.status is Status.UNDETERMINED)
    worst = max(checks, key=lambda c: _SEVERITY[c.status])
    if worst.status is Status.UNDETERMINED:
        reason = "; ".join(dict.fromkeys(c.evidence for c in checks))
        return Combined(Status.UNDETERMINED, reason, "", None, undecided)
    deciding = [c for c in checks if c.status is worst.status]
    strength = min((c.strength for c in deciding), key=STRENGTH_ORDER.index)
    if undecided:
        strength = STRENGTH_ORDER[min(STRENGTH_ORDER.index(strength) + 1, len(STRENGTH_ORDER) - 1)]
    # every distinct correction of the deciding checks (a claim may be misprinted in two formulas);
    # displayed formulas join in one display, a LaTeX sentence (with $) is kept alone
    forms = list(dict.fromkeys(c.corrected for c in deciding if c.corrected))
    corrected = r";\qquad ".join(forms) if forms and not any("$" in f for f in forms) else (forms[0] if forms else "")
    reason = worst.evidence if worst.status is not Status.HOLDS else ""
    return Combined(worst.status, reason, corrected, strength, undecided)
