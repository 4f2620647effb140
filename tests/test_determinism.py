"""Two runs of the same claims give identical reports apart from the metadata block (deterministic
output). The selection covers every method, including the seeded property and hypothesis-drawn checks."""

from __future__ import annotations

from proofs_check import claims as registry
from proofs_check.config import RunConfig
from verify.render.jsonout import render_json
from verify.render.markdown import render_markdown
from verify.report import Report

#: one claim per method family, cheap enough to run twice: symbolic, numeric, property, certified
SELECTION = ("stmt:eig-PPT", "prop:incomp", "ex:linear", "hyp:A4", "th:attractor_viscous", "stmt:ex-linear-competent")


def render(results) -> tuple[str, str]:
    report = Report(title="determinism", results=tuple(results), metadata={"seed": 1})
    return render_markdown(report), render_json(report)


def test_two_runs_render_identically():
    cfg = RunConfig(examples=4)
    selected = [registry.get(i) for i in SELECTION]
    # resolve=False: the selection's own checks (what the claims they rest on found is the claims' own
    # business, and conditional_on is a function of those statuses)
    first = render(registry.run_claims(selected, cfg, resolve=False))
    second = render(registry.run_claims(selected, cfg, resolve=False))
    assert first[0] == second[0]
    assert first[1] == second[1]


def test_a_different_seed_leaves_exact_checks_alone():
    selected = [registry.get("th:attractor_viscous")]
    a = registry.run_claims(selected, RunConfig(examples=4, seed=1), resolve=False)[0]
    b = registry.run_claims(selected, RunConfig(examples=4, seed=2), resolve=False)[0]
    assert a.status is b.status
    # the seed drives the random starts (numeric) and the draws (property); certified results ignore it
    exact = [c for c in a.checks if c.method.value in ("symbolic", "certified")]
    assert exact and exact == [c for c in b.checks if c.method.value in ("symbolic", "certified")]
