"""The checks that decide their statements for every n (stmt:eig-PPT, eq:1card_bis, stmt:r-bound), two-sided
through the judged statement: the printed form gets its verdict, the corrected form and true variants hold
with strength ``proof`` (an argument for symbolic n ran), mutants that agree with the truth for n <= 12 or
n <= 50 only are refused at the first n where they differ, and a form no general-n argument covers is never
``holds - proof``."""

from __future__ import annotations

import pytest
from revisions import product, run_revised

from proofs_check.checks.symbolic.s6_viscous import check_r_bound
from proofs_check.checks.symbolic.s7_stiff import check_eig_PPT
from proofs_check.checks.symbolic.s7_stiff_barycentre import check_1card_bis
from proofs_check.config import RunConfig
from proofs_check.results import Status, Strength

CFG = RunConfig()


def judged(fn, claim: str, texts: dict[str, str] | None = None):
    return run_revised(fn, claim, texts, CFG)


CHECKS = {"stmt:eig-PPT": check_eig_PPT, "eq:1card_bis": check_1card_bis, "stmt:r-bound": check_r_bound}

PROVED = [
    ("stmt:eig-PPT", {"eigenvalue": "2 - 2*cos(j*pi/n)"}),
    ("stmt:eig-PPT", {"eigenvalue": "4*sin(j*pi/(2*n))**2"}),          # the same values, another form
    ("stmt:eig-PPT", {"eigenvalue": "2 + 2*cos(j*pi/n)"}),             # the same values in reverse order
    ("eq:1card_bis", {"rhs": "-sum_f/(n*m)"}),
    ("eq:1card_bis", {"rhs": "-(sum_f/n)/m"}),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": "n*mu_hat/M"}),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": "n*mu_hat/(2*M)"}),   # weaker: a sign argument in n
    ("stmt:r-bound", {"relation": ">", "lower_bound": "(n - 1)*mu_hat/M"}),
]

#: (claim, texts, the n where the mutant first differs from the truth)
LATE_MUTANTS = [
    ("stmt:eig-PPT", {"eigenvalue": f"2 - 2*cos(j*pi/n) + {product(50)}"}, 51),
    ("stmt:eig-PPT", {"eigenvalue": f"2 - 2*cos(j*pi/n) + j*{product(12)}"}, 13),
    ("stmt:eig-PPT", {"eigenvalue": f"2 - 2*cos(j*pi/n)*(1 + {product(12)}/n**2)"}, 13),
    ("eq:1card_bis", {"rhs": f"-sum_f/(n*m) + sum_f*{product(12)}"}, 13),
    ("eq:1card_bis", {"rhs": f"-sum_f/(n*m)*(1 + {product(12)})"}, 13),
    ("eq:1card_bis", {"rhs": f"-sum_f/(n*m) + m*{product(13)}"}, 14),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": f"n*mu_hat/M*(1 + {product(12)})"}, 13),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": f"n*mu_hat/M + mu_hat*{product(12)}"}, 13),
    ("stmt:r-bound", {"relation": ">", "lower_bound": f"(n - 1)*mu_hat/M + {product(12)}**2"}, 13),
]


@pytest.mark.parametrize(("claim", "texts"), PROVED, ids=[f"{c}:{list(t.values())[-1]}" for c, t in PROVED])
def test_true_forms_hold_for_every_n(claim: str, texts: dict[str, str]) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, f"{v.status} {v.strength}: {v.evidence}"
    assert "symbolic n" in v.scope


@pytest.mark.parametrize(("claim", "texts", "n0"), LATE_MUTANTS, ids=[f"{c}:n0={n}" for c, _, n in LATE_MUTANTS])
def test_a_form_true_for_small_n_only_is_refused_where_it_first_fails(claim: str, texts: dict[str, str],
                                                                      n0: int) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status is not Status.HOLDS, v.evidence
    found = v.details.get("counterexample", {})
    assert v.status is Status.FAILS and found.get("n") == n0, (v.status, found, v.evidence)


@pytest.mark.parametrize(("claim", "status"), [("stmt:eig-PPT", Status.MISPRINT), ("eq:1card_bis", Status.HOLDS),
                                                ("stmt:r-bound", Status.MISPRINT)])
def test_the_paper_as_printed_and_corrected(claim: str, status: Status) -> None:
    v = judged(CHECKS[claim], claim)
    assert v.status is status, v.evidence
    assert v.strength is Strength.PROOF, (v.strength, v.evidence)  # a misprint is as strong as its correction


@pytest.mark.parametrize(("claim", "texts"), [
    # true for every n, but the difference to the proved form is not a polynomial factor sympy can sign
    ("stmt:r-bound", {"relation": ">=", "lower_bound": f"n*mu_hat/M*(1 - {product(12)}*(n - 13)**2)"}),
    # 2(cos(pi/7) - cos(2pi/7) + cos(3pi/7)) = 1, an identity sympy does not see
    ("eq:1card_bis", {"rhs": "-sum_f/(n*m)*2*(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7))"}),
    ("stmt:eig-PPT", {"eigenvalue": "(2 - 2*cos(j*pi/n))*2*(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7))"}),
])
def test_a_form_no_argument_covers_is_never_holds_proof(claim: str, texts: dict[str, str]) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status in (Status.HOLDS, Status.UNDETERMINED), v.evidence
    assert v.strength is not Strength.PROOF, v.evidence


def test_an_enclosure_is_not_called_equality() -> None:
    """2 - 2cos(j pi/n) + 2^-80 lies inside every certified eigenvalue enclosure (width 2^-60): the
    certified check may not grade that as exact, and the exact check refutes it."""
    from proofs_check.checks.certified.s7_stiff import check_eig_PPT_certified

    texts = {"eigenvalue": "2 - 2*cos(j*pi/n) + 1/2**80"}
    near = judged(check_eig_PPT_certified, "stmt:eig-PPT", texts)
    assert near.status is not Status.HOLDS or near.strength is Strength.EVIDENCE, (near.strength, near.evidence)
    assert "equality is not shown" in near.evidence or near.status is not Status.HOLDS
    exact = judged(check_eig_PPT, "stmt:eig-PPT", texts)
    assert exact.status is Status.FAILS and exact.details["counterexample"]["n"] == 2
