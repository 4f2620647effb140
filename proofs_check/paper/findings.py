"""How much a finding matters: the severity of each claim that may not hold as printed, and the chains
of related findings that a referee reads as one.

This is the referee's judgement, kept as data beside the statements (the verdicts themselves are
computed): ``major`` when a conclusion or a hypothesis of a theorem changes, ``minor`` when a step's
formula is wrong but the conclusion stands, ``typo`` for notation. A claim without an assessment that
turns out not to hold is reported as ``major`` until it is assessed (the safe default).

Paper: the findings of the registry (Sections 2-7 and the appendix).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Severity = Literal["major", "minor", "typo"]
#: the order of severities in a report, worst first
SEVERITY_ORDER: tuple[Severity, ...] = ("major", "minor", "typo")


@dataclass(frozen=True)
class Chain:
    """Related findings, one entry of the report: ``steps`` in the order the argument runs."""

    id: str
    title: str
    steps: tuple[str, ...]
    severity: Severity
    why: str


@dataclass(frozen=True)
class Assessment:
    """The severity of a claim when it does not hold as printed, and why; ``chain`` groups it."""

    severity: Severity
    why: str
    chain: str = ""


CHAINS: tuple[Chain, ...] = (
    Chain("stiff-body", "The stiff-body hypothesis (A6) and the proof of Lemma lemma:stiff_dissip",
          ("stmt:eig-PPT", "stmt:lambda-min-B", "hyp:stiffbody", "eq:Vcoerc", "eq:dotV", "eq:Vsteep",
           "lemma:stiff_dissip"),
          "major", "the threshold of (A6), a hypothesis of th:attractor_stiff, is too large as printed, and the proof "
                   "covers only A_sh commuting with P P^T"),
    Chain("resonance", "The variation-of-constants argument of Example ex:resonance",
          ("stmt:res-green", "stmt:res-integral"),
          "minor", "the formulas of the proof are wrong as printed; the unboundedness it proves survives"),
)

ASSESSMENTS: dict[str, Assessment] = {
    "stmt:norm-M": Assessment("typo", "the norm is written without its square root; every use reads it as a norm"),
    "hyp:A5": Assessment("typo", "the A_sh-norm is written without its square root; the energy is the usual one"),
    "cor:Massera_loc": Assessment("typo", "the solution space is written R^{2n} where R^n is meant"),
    "cor:contrazione_lip": Assessment("typo", "the conclusion cites eq:conv_shape and eq:conv_vel, which speak of "
                                              "x*; eq:convform and eq:convelo are meant"),
    "stmt:res-green": Assessment("minor", "the variation-of-constants formula lacks the factor 1/sqrt(2k)",
                                 "resonance"),
    "stmt:res-integral": Assessment("minor", "the resonant integral and the two-sided bound are wrong as printed; "
                                             "the corrected bound still forces unbounded oscillations", "resonance"),
    "eq:example": Assessment("minor", "the forcing signs of the example's system are flipped: only the direction "
                                      "of travel changes"),
    "stmt:r-bound": Assessment("minor", "a strict inequality where equality can hold (all mu_i equal); nothing "
                                        "uses the strictness"),
    "stmt:stiff-beta": Assessment("minor", "beta and t_0 have the wrong sign; the time bound holds with the sign "
                                           "corrected"),
    "stmt:app-gronwall": Assessment("typo", "the appendix mixes the interval [t_0, t_0 + omega) with its endpoint"),
    "stmt:eig-PPT": Assessment("major", "the spectrum of P P^T is misquoted (index shifted), which makes the (A6) "
                                        "threshold too large", "stiff-body"),
    "stmt:lambda-min-B": Assessment("major", "the lower bound on lambda_min(B) is too large, and (A6)'s threshold "
                                             "is derived from it", "stiff-body"),
    "hyp:stiffbody": Assessment("major", "the hypothesis of th:attractor_stiff must be C_f < 4k(1 - cos(pi/n)), "
                                         "not 4k(1 - cos(pi/(n-1)))", "stiff-body"),
    "eq:Vcoerc": Assessment("major", "V need not be positive definite when A_sh does not commute with P P^T",
                            "stiff-body"),
    "eq:dotV": Assessment("major", "the estimate of V' needs B symmetric (A_sh commuting with P P^T)", "stiff-body"),
    "eq:Vsteep": Assessment("minor", "V' depends on x', not only on (z, z'): K_1 must be defined through the "
                                     "majorant of eq:dotV", "stiff-body"),
    "lemma:stiff_dissip": Assessment("major", "the published proof covers A_sh commuting with P P^T only",
                                     "stiff-body"),
}


def assessment(claim_id: str) -> Assessment:
    """The assessment of ``claim_id`` (``major`` with a note to assess it, for a claim not assessed yet)."""
    return ASSESSMENTS.get(claim_id, Assessment("major", "not assessed yet: treated as major"))


def chain(chain_id: str) -> Chain:
    """The chain called ``chain_id``."""
    return next(c for c in CHAINS if c.id == chain_id)


@dataclass(frozen=True)
class Finding:
    """One entry of the findings table: a claim that does not hold as printed, or a chain of them.

    ``where`` the paper's places ("line 795; (7.3)"), ``verdict`` the worst verdict with its strength
    ("misprint - finite"), ``affects`` the claims that use the finding's claims and are not in it.
    """

    id: str
    title: str
    claims: tuple[str, ...]
    where: str
    severity: Severity
    verdict: str
    why: str
    affects: tuple[str, ...]


def place(claim_id: str) -> tuple[int, str]:
    """(source line, number as typeset) of a claim: its label's, else its statement's first part's line."""
    from proofs_check.paper import statement
    from proofs_check.paper.index import shipped_index

    entry = shipped_index().get(claim_id)
    if entry is not None:
        return entry.line, entry.number
    try:
        st = statement(claim_id)
    except KeyError:  # a claim the paper does not state (a test's, a user's)
        return 0, ""
    lines = [p.line for p in st.parts if p.line]
    return (min(lines) if lines else 0), ""


def _where(ids: tuple[str, ...]) -> str:
    out = []
    for cid in ids:
        line, number = place(cid)
        if line:
            item = f"line {line}" + (f" {number}" if number else "")
            if item not in out:
                out.append(item)
    return "; ".join(out)


def summarize(results) -> tuple[Finding, ...]:
    """The findings of a run, worst first (major, minor, typo), related findings grouped into chains.

    ``results`` are :class:`proofs_check.results.ClaimResult`; a claim is a finding when its status is
    not ``holds``.
    """
    from proofs_check.paper import statements
    from proofs_check.results import Status

    found = {r.id: r for r in results if r.status is not Status.HOLDS}
    users: dict[str, set[str]] = {}
    for s in statements():
        for u in s.uses:
            users.setdefault(u, set()).add(s.id)
    order = [s.id for s in statements()] + [r.id for r in results if r.id not in {s.id for s in statements()}]

    def verdict(ids: tuple[str, ...]) -> str:
        worst = max((found[i] for i in ids), key=lambda r: ("undetermined", "holds", "gap", "misprint", "fails")
                    .index(r.status.value))
        return worst.status.value + (f" - {worst.strength.value}" if worst.strength else "")

    def affects(ids: tuple[str, ...]) -> tuple[str, ...]:
        hit = set().union(*(users.get(i, set()) for i in ids)) - set(ids)
        return tuple(sorted(hit, key=order.index))

    out, done = [], set()
    for ch in CHAINS:
        ids = tuple(i for i in ch.steps if i in found)
        if not ids:
            continue
        done |= set(ids)
        out.append(Finding(ch.id, ch.title, ids, _where(ids), ch.severity, verdict(ids), ch.why, affects(ids)))
    for cid in order:
        if cid in found and cid not in done:
            a = assessment(cid)
            out.append(Finding(cid, found[cid].title, (cid,), _where((cid,)), a.severity, verdict((cid,)), a.why,
                               affects((cid,))))
    return tuple(sorted(out, key=lambda f: SEVERITY_ORDER.index(f.severity)))
