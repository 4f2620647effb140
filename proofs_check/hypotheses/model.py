"""Model-level verdicts: which of the hypotheses (A1)-(A6) a crawler model satisfies, and what then applies.

:func:`check_hypotheses` combines the per-law findings of :mod:`proofs_check.hypotheses.laws` over
the n blocks (a failure of any block fails; all holding holds) into one :class:`HypothesisVerdict`
per hypothesis, and decides the model-level ones itself:

- hyp:A5   A_sh symmetric positive definite (k = lambda_min(A_sh) bracketed by exact rational
           positive-definiteness tests), each L_i T-periodic (symbolic) and bounded (interval cover);
- eq:viscous F_i = mu_i(t) v with mu_i >= 0 bounded (certified bounds of mu_i on [0, T]);
- hyp:stiffbody (A6) as printed (C_f < 4k(1 - cos(pi/(n-1)))) and corrected (C_f < 4k(1 - cos(pi/n))),
           equal masses and equal laws decided exactly, C_f = sup |f'| as a certified upper bound.

:func:`applicable_theorems` reads the verdicts and lists which results of the paper apply.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from functools import lru_cache
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.certified.interval import (
    INF,
    Box,
    Interval,
    UnsupportedExpression,
    compile_expr,
    constant_interval,
    cover,
    round_down,
    round_up,
)
from proofs_check.friction import FrictionLaw
from proofs_check.hypotheses.budget import MAX_DISTINCT_LAWS, BudgetSpent, sympy_call
from proofs_check.hypotheses.laws import BNB_TOL, MIN_WIDTH, LawFacts, LawFinding, fmt, is_zero, simplified
from proofs_check.model import CrawlerModel
from proofs_check.paper import statement, theorem_needs
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Method, Status, Verdict, json_value, to_json_value
from proofs_check.symbols import I_SYM, N_SYM, T, V

_HOLDS, _FAILS, _UNDET = Status.HOLDS, Status.FAILS, Status.UNDETERMINED

#: the keys of HypothesisVerdict.to_dict, in this order: model JSON (``verify model --json``) reads them
_DICT_KEYS = ("id", "status", "method", "scope", "evidence", "tolerance", "printed", "witness", "constants")


@dataclass(frozen=True, kw_only=True)
class HypothesisVerdict(Verdict):
    """The verdict on one hypothesis for one model: a :class:`~proofs_check.results.Verdict` with its id.

    ``id`` is the hypothesis label ("hyp:A4", "hyp:stiffbody/corrected"), ``method`` how it was
    decided; ``witness`` holds the t, v (and w) values where the hypothesis breaks (JSON numbers);
    ``constants`` the certified constants (mu_hat lower bound, C_f upper bound, k, thresholds).
    ``details`` is derived, ``{"witness": ..., "constants": ...}`` as JSON data, so the verdict
    serves as is wherever a check's Verdict is expected.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
    """

    id: str
    method: Method
    witness: dict[str, Any] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)
    details: dict[str, Any] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        assert self.scope and self.evidence
        if self.status is _FAILS:
            assert self.witness, f"{self.id}: a failure needs a witness"
        object.__setattr__(self, "details", json_value({"witness": self.witness, "constants": self.constants}))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: enums as values, non-finite floats as the strings "Infinity", "-Infinity", "NaN"."""
        out = {key: to_json_value(getattr(self, key)) for key in _DICT_KEYS}
        # explicitly: to_json_value passes str-valued enums such as Status through unchanged
        out["status"], out["method"] = self.status.value, self.method.value
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> HypothesisVerdict:
        """The verdict written by :meth:`to_dict` (non-finite constants stay strings)."""
        kw = {f.name: data[f.name] for f in fields(cls) if f.init and f.name in data}
        kw["status"], kw["method"] = Status(kw["status"]), Method(kw["method"])
        return cls(**kw)


@dataclass(frozen=True)
class HypothesesReport:
    """The verdicts on every hypothesis for one model, in the paper's order; ``report[hid]`` is one.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
    """

    model: str
    n: int
    verdicts: tuple[HypothesisVerdict, ...]

    def __getitem__(self, hid: str) -> HypothesisVerdict:
        for v in self.verdicts:
            if v.id == hid:
                return v
        raise KeyError(hid)

    def status(self, hid: str) -> Status:
        """The status of the verdict on ``hid``."""
        return self[hid].status

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: model name, n and each verdict's :meth:`HypothesisVerdict.to_dict`."""
        return {"model": self.model, "n": self.n, "verdicts": [v.to_dict() for v in self.verdicts]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> HypothesesReport:
        """The report written by :meth:`to_dict`."""
        return cls(model=data["model"], n=data["n"],
                   verdicts=tuple(HypothesisVerdict.from_dict(v) for v in data["verdicts"]))


# ---------------------------------------------------------------------- model-level verdicts


def _combine_laws(hid: str, method: Method, parts: list[tuple[int, LawFinding]], *, scope: str, printed: str,
                  tolerance: str = "", constants: dict[str, Any] | None = None,
                  holds_text: str = "") -> HypothesisVerdict:
    """One verdict from the per-law parts: a failure of any block fails, all holding holds."""
    failing = [(i, p) for i, p in parts if p.status is _FAILS]
    undet = [(i, p) for i, p in parts if p.status is _UNDET]
    consts = dict(constants or {})
    if failing:
        i, p = failing[0]
        return HypothesisVerdict(id=hid, status=_FAILS, method=method, scope=scope,
                                 evidence=f"block {i + 1}: {p.evidence}", tolerance=tolerance, printed=printed,
                                 witness={"block": i + 1, **p.witness}, constants=consts | p.constants)
    if undet:
        i, p = undet[0]
        return HypothesisVerdict(id=hid, status=_UNDET, method=method, scope=scope,
                                 evidence=f"block {i + 1}: {p.evidence}", tolerance=tolerance, printed=printed,
                                 constants=consts | p.constants)
    text = holds_text or "; ".join(dict.fromkeys(p.evidence for _, p in parts))
    return HypothesisVerdict(id=hid, status=_HOLDS, method=method, scope=scope, evidence=text, tolerance=tolerance,
                             printed=printed, constants=consts)


def _and(*parts: LawFinding) -> LawFinding:
    for st in (_FAILS, _UNDET):
        for p in parts:
            if p.status is st:
                return p
    return LawFinding(_HOLDS, "; ".join(p.evidence for p in parts))


def _printed_laws(model: CrawlerModel, make) -> str:
    exprs = list(dict.fromkeys(law.expr for law in model.friction))
    return "; ".join(sp.latex(make(e)) for e in exprs)


def _stiffness_bracket(model: CrawlerModel) -> tuple[Interval, str]:
    """A certified enclosure of k = lambda_min(A_sh)."""
    if model.scalar_stiffness:
        return constant_interval(model.stiffness), "A_sh = k I"
    A = sp.ImmutableMatrix(model.stiffness)
    lam = float(np.linalg.eigvalsh(model.Ash)[0])
    delta = 1e-9 * max(1.0, abs(lam))
    lo, hi = sp.Rational(lam - delta), sp.Rational(lam + delta)  # exact binary fractions
    eye = sp.eye(A.shape[0])
    # exact (rational) Cholesky tests: A - lo I > 0 and A - hi I not >= 0 bracket lambda_min
    if (A - lo * eye).is_positive_definite and not (A - hi * eye).is_positive_semidefinite:
        return (Interval(round_down(float(lo)), round_up(float(hi))),
                "lambda_min(A_sh) bracketed by exact positive-definiteness tests")
    return Interval(-INF, INF), "lambda_min(A_sh) could not be bracketed"


@lru_cache(maxsize=256)
def law_facts(expr: sp.Expr, period: sp.Expr) -> LawFacts:
    """The (cached) facts of one distinct law: check_hypotheses and applicable_theorems share them."""
    return LawFacts(FrictionLaw(expr), period)


class _Unchecked:
    """Stands for a law past MAX_DISTINCT_LAWS: every finding is undetermined ("not checked")."""

    def __init__(self, expr: sp.Expr, distinct: int) -> None:
        self.F = expr
        self.finding = LawFinding(_UNDET, f"not checked: the model has {distinct} distinct friction laws, more than "
                                          f"the limit of {MAX_DISTINCT_LAWS} checked per model (each may take seconds)")

    def __getattr__(self, name: str) -> LawFinding:
        if name in ("periodicity", "continuity", "local_lipschitz", "zero_at_rest", "monotonicity", "dissipative",
                    "lipschitz_sup"):
            return self.finding
        raise AttributeError(name)


def _per_law(model: CrawlerModel) -> list[tuple[int, Any]]:
    """(block index, facts) for every block: the first MAX_DISTINCT_LAWS distinct laws are checked, the
    rest stand as unchecked (each distinct law is checked once, whatever the number of blocks using it)."""
    distinct = list(dict.fromkeys(law.expr for law in model.friction))
    facts: dict[sp.Expr, Any] = {}
    for j, expr in enumerate(distinct):
        facts[expr] = law_facts(expr, model.period) if j < MAX_DISTINCT_LAWS else _Unchecked(expr, len(distinct))
    return [(i, facts[law.expr]) for i, law in enumerate(model.friction)]


def check_hypotheses(model: CrawlerModel) -> HypothesesReport:
    """The verdict on each hypothesis of the paper for ``model``.

    Each distinct friction law is checked once (cached), at most MAX_DISTINCT_LAWS of them per model.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
    """
    per_law = _per_law(model)
    scope = f"model {model.name}, n = {model.n}, t in [0, T], v in R"
    cert_tol = (f"certified: outward-rounded interval arithmetic (arb for transcendental functions); boxes down "
                f"to relative width {MIN_WIDTH:g}; branch-and-bound gap {BNB_TOL:g}")
    verdicts = []

    verdicts.append(_combine_laws(
        "hyp:A1", Method.CERTIFIED, [(i, _and(f.continuity, f.periodicity)) for i, f in per_law], scope=scope,
        printed=_printed_laws(model, lambda e: sp.Eq(e.subs(T, T + model.period) - e, 0)), tolerance=cert_tol))
    verdicts.append(_combine_laws(
        "hyp:A2", Method.CERTIFIED, [(i, f.local_lipschitz) for i, f in per_law], scope=scope,
        printed=_printed_laws(model, lambda e: sp.diff(e, V)), tolerance=cert_tol))
    verdicts.append(_combine_laws(
        "hyp:A3", Method.SYMBOLIC, [(i, f.zero_at_rest) for i, f in per_law], scope=scope,
        printed=_printed_laws(model, lambda e: sp.Eq(e.subs(V, 0), 0))))
    verdicts.append(_a4_verdict(model, per_law, scope, cert_tol))
    verdicts.append(_combine_laws(
        "hyp:Dfric", Method.CERTIFIED, [(i, f.dissipative) for i, f in per_law], scope=scope,
        printed=_printed_laws(model, lambda e: sp.Ge(V * e, 0)), tolerance=cert_tol))
    k_int, k_how = _stiffness_bracket(model)
    verdicts.append(_a5_verdict(model, k_int, k_how))
    verdicts.append(_viscous_verdict(model, per_law, scope, cert_tol))
    verdicts.extend(_a6_verdicts(model, per_law, k_int, scope, cert_tol))
    return HypothesesReport(model=model.name, n=model.n, verdicts=tuple(verdicts))


def _a4_verdict(model, per_law, scope, tol) -> HypothesisVerdict:
    """hyp:A4 over the blocks; mu_hat holds only where the derivative criterion and T-periodicity do."""
    parts = []
    for i, f in per_law:
        p = f.monotonicity
        if p.status is _HOLDS:
            reg = _and(f.continuity, f.local_lipschitz, f.periodicity)
            if reg.status is not _HOLDS:
                p = LawFinding(_UNDET, "inf dF/dv > 0 on [0,T], but the derivative criterion (F absolutely continuous "
                                       f"in v) or the reduction to [0, T] (T-periodicity) is not established: {reg.evidence}",
                               constants=p.constants)
        parts.append((i, p))
    lowers = [p.constants.get("mu_hat_lower", -INF) for _, p in parts]
    uppers = [p.constants.get("mu_hat_upper", INF) for _, p in parts]
    consts = {"mu_hat_lower": min(lowers), "mu_hat_upper": min(uppers)}
    mu = sp.Symbol(r"\hat\mu")
    return _combine_laws("hyp:A4", Method.CERTIFIED, parts, scope=scope, tolerance=tol, constants=consts,
                         printed=_printed_laws(model, lambda e: sp.Ge(sp.diff(e, V), mu)),
                         holds_text=f"mu_hat >= {fmt(min(lowers))} (certified lower bound of inf_i inf_(t,v) "
                                    f"dF_i/dv; best point value {fmt(min(uppers))})")


#: links of a rest-length template checked one by one when the continuum check (i in [1, n-1]) does
#: not decide: each link costs a sympy substitution (~0.05 s for trigonometric templates)
A5_PER_LINK_MAX = 60


def _rest_length_items(model: CrawlerModel) -> list[tuple[str, sp.Expr, bool]]:
    """(name, L, is_template) to check for hyp:A5: the template once (i left symbolic), else each
    distinct L_i once (a list of 1000 equal entries costs one check)."""
    if model.rest_length_template is not None:
        return [("L_i (template, i = 1..n-1)", model.rest_length_template.subs(N_SYM, model.n), True)]
    first: dict[sp.Expr, int] = {}
    for j, L in enumerate(model.rest_length_exprs):
        first.setdefault(L, j)
    return [(f"L_{j + 1}", L, False) for L, j in first.items()]


def _pole_witness(L: sp.Expr, boxes, period: sp.Expr, n: int, template: bool) -> dict[str, Any] | None:
    """A point (t, link) of ``boxes`` where L is exactly undefined (sympy: a division by zero, zoo)."""
    for b in list(boxes)[:10]:
        t_cands = [period * sp.Rational(round(b.t.mid / float(period) * q), q) for q in (1, 2, 3, 4, 6, 8, 12, 24)]
        links = sorted({min(max(round(x), 1), n - 1) for x in (b.v.lo, b.v.mid, b.v.hi)}) if template else [None]
        for i in links:
            Li = L.subs(I_SYM, i) if i is not None else L
            for t0 in dict.fromkeys(t_cands):
                try:
                    val = sympy_call(lambda: Li.subs(T, t0), size_of=Li)
                except BudgetSpent:
                    continue
                if val.has(sp.zoo, sp.nan) or val.is_real is False:
                    return {"t": float(t0), "v": 0.0, **({"link": i} if i is not None else {}), "value": str(val)}
    return None


def _bounded(L: sp.Expr, t_hi: float, links: tuple[float, float] | None):
    """Interval cover certifying L finite on [0, T] (x the link continuum [1, n-1] for a template):
    (complete, unresolved boxes). The link index i is relaxed to a real in [1, n-1] (sound: bounded on
    the continuum implies bounded at the integers)."""
    expr = L.subs(I_SYM, V) if links is not None else L
    enc = compile_expr(expr, rewrite=False)

    def finite(b: Box) -> bool:
        val, fl = enc(b.t, b.v)
        return fl.defined and math.isfinite(val.lo) and math.isfinite(val.hi)

    v = Interval(*links) if links is not None else Interval(0.0)
    cov = cover(finite, [Box(Interval(0.0, t_hi), v)], max_boxes=2000, min_t=1e-9 * t_hi,
                min_v=1e-9 if links is not None else 1.0, t_scale=t_hi, v_scale=max(v.width, 1.0),
                use_v=links is not None)
    return cov.complete, cov.unresolved


def _a5_verdict(model: CrawlerModel, k_int: Interval, k_how: str) -> HypothesisVerdict:
    """hyp:A5: A_sh positive definite (k bracketed), each L_i T-periodic and bounded on [0, T].

    A template L_i(t) (an expression in t, i, n) is decided once for all links: T-periodicity with i
    symbolic, boundedness by an interval cover of [0, T] x [1, n-1] (i relaxed to a real); where that
    does not decide, the links of the undecided boxes are checked exactly (a pole at one link fails,
    with the link as witness) and, for at most A5_PER_LINK_MAX links, every link on its own.
    """
    scope = f"model {model.name}, n = {model.n}"
    consts = {"k_lower": k_int.lo, "k_upper": k_int.hi}
    if not k_int.lo > 0:
        return HypothesisVerdict(id="hyp:A5", status=_UNDET, method=Method.CERTIFIED, scope=scope, evidence=k_how,
                                 constants=consts)
    t_hi = constant_interval(model.period).hi

    def verdict(status: Status, evidence: str, witness: dict[str, Any] | None = None) -> HypothesisVerdict:
        return HypothesisVerdict(id="hyp:A5", status=status, method=Method.CERTIFIED, scope=scope, evidence=evidence,
                                 witness=witness or {}, constants=consts)

    for name, L, template in _rest_length_items(model):
        diff = L.subs(T, T + model.period) - L
        periodic = is_zero(diff, trig=True)
        if not periodic:
            try:
                enc = compile_expr(diff.subs(I_SYM, 1) if template else diff, rewrite=False)
                for t in np.linspace(0.0, float(model.period), 17):
                    val, fl = enc.at(float(t), 0.0)
                    if fl.defined and (val.lo > 0 or val.hi < 0):
                        return verdict(_FAILS, f"{name} = {L} is not T-periodic: L(t+T) - L(t) in [{fmt(val.lo)}, "
                                               f"{fmt(val.hi)}] != 0 at t = {fmt(float(t))}", {"t": float(t), "v": 0.0})
            except UnsupportedExpression:
                pass
        links = (1.0, float(model.n - 1)) if template else None
        try:
            bounded, unresolved = _bounded(L, t_hi, links)
        except UnsupportedExpression:
            bounded, unresolved = False, ()
        if not bounded and unresolved:
            pole = _pole_witness(L, unresolved, model.period, model.n, template)
            if pole is not None:
                where = f" at link i = {pole['link']}" if "link" in pole else ""
                return verdict(_FAILS, f"{name} = {L} is not bounded{where}: L = {pole['value']} at t = {fmt(pole['t'])} "
                                       "(a pole: L is not in L^infinity([0, T]))", pole)
        if not bounded and template and model.n - 1 <= A5_PER_LINK_MAX:
            try:
                bounded = all(_bounded(L.subs(I_SYM, i), t_hi, None)[0] for i in range(1, model.n))
            except UnsupportedExpression:
                bounded = False
        if not (periodic and bounded):
            if not periodic:
                why = "T-periodicity not shown symbolically within the budget (the model's validation: " \
                      f"{'; '.join(model.validation.values()) or 'none recorded'})"
            elif template and model.n - 1 > A5_PER_LINK_MAX:
                why = (f"boundedness on [0, T] x [1, n-1] (i relaxed to a real) not certified, and the per-link check "
                       f"is limited to {A5_PER_LINK_MAX} links")
            else:
                why = "boundedness on [0, T] not certified"
            return verdict(_UNDET, f"{name} = {L}: {why}")
    how = ("the template once: T-periodic with i symbolic, bounded on [0, T] x [1, n-1] (interval cover, i relaxed "
           "to a real)") if model.rest_length_template is not None else \
        "each L_i is T-periodic (symbolic) and bounded on [0, T] (interval cover)"
    ev = (f"A_sh symmetric positive definite with lambda_min in [{fmt(k_int.lo)}, {fmt(k_int.hi)}] ({k_how}); {how}")
    return HypothesisVerdict(id="hyp:A5", status=_HOLDS, method=Method.CERTIFIED, scope=scope, evidence=ev,
                             printed=sp.latex(sp.Matrix(model.rest_length_exprs).T) if model.n <= 13 else "",
                             constants=consts)


def _viscous_coefficient(F: sp.Expr) -> sp.Expr | None:
    """mu(t) when F = mu(t) v identically (eq:viscous), else None."""
    if not (is_zero(sp.diff(F, V, 2)) and is_zero(F.subs(V, 0))):
        return None
    return sp.diff(F, V).subs(V, 0)  # dF/dv does not depend on v here


def _viscous_part(f: LawFacts) -> LawFinding:
    """eq:viscous for one law: F = mu(t) v with mu certified bounded and >= 0 on [0, T]."""
    F = f.F
    mu = _viscous_coefficient(F)
    if mu is None:
        # F = mu(t) v means F(t, v) = (v / w) F(t, w) for every w != 0; a reference w where F is defined
        for w in (1, 2, -1, 3, 1001, 10**6):
            ref = F.subs(V, w)
            if ref.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or ref.is_real is False:
                continue
            try:
                enc = compile_expr(F - V * ref / w, rewrite=False)
            except UnsupportedExpression:
                continue
            for t in (0.0, 0.37 * float(f.period)):
                for v in (1.0, 2.0, -1.0, 0.5, 1500.0):
                    val, fl = enc.at(t, v)
                    if fl.defined and (val.lo > 0 or val.hi < 0):
                        ref_text = "v F(t, 1)" if w == 1 else f"(v/{w}) F(t, {w})"
                        return LawFinding(_FAILS, f"F = {F} is not mu(t) v: F(t, v) - {ref_text} in "
                                                  f"[{fmt(val.lo)}, {fmt(val.hi)}] != 0", {"t": t, "v": v})
        return LawFinding(_UNDET, f"F = {F} is not symbolically mu(t) v, and no certified deviation was found")
    try:
        mu_enc, neg_enc = compile_expr(mu), compile_expr(-mu)
    except UnsupportedExpression as exc:
        return LawFinding(_UNDET, f"mu(t) = {mu} has no interval form: {exc}")
    m = f.infimum(mu_enc)
    consts = {"mu_min_lower": m.lower, "mu_min_upper": m.upper, "constant": not mu.has(T)}
    top = f.infimum(neg_enc)
    consts["mu_max_upper"] = -top.lower
    if not math.isfinite(-top.lower):
        return LawFinding(_UNDET, f"mu(t) = {mu} not certified bounded", constants=consts)
    if m.upper < 0:
        return LawFinding(_FAILS, f"mu(t) = {mu} < 0 at t = {fmt(m.argmin[0])}", {"t": m.argmin[0], "v": 1.0,
                          "mu": m.upper}, consts)
    if m.lower >= 0 or is_zero(mu - sp.Abs(mu)):
        return LawFinding(_HOLDS, f"mu(t) = {mu} in [{fmt(max(m.lower, 0.0))}, {fmt(-top.lower)}]", constants=consts)
    if f.periodicity.status is not _HOLDS:
        return LawFinding(f.periodicity.status, f.periodicity.evidence, f.periodicity.witness, consts)
    try:
        mn = sympy_call(sp.minimum, mu, T, sp.Interval(0, f.period))
        if mn.is_real and mn.is_nonnegative:
            return LawFinding(_HOLDS, f"mu(t) = {mu} has minimum {mn} >= 0 (sympy) on [0, T]", constants=consts)
    except (BudgetSpent, NotImplementedError, ValueError, TypeError):
        pass
    return LawFinding(_UNDET, f"mu(t) = {mu}: min in [{fmt(m.lower)}, {fmt(m.upper)}], sign not decided",
                      constants=consts)


def _viscous_verdict(model, per_law, scope, tol) -> HypothesisVerdict:
    """eq:viscous over the blocks, with whether every coefficient is constant (prop:incomp)."""
    parts = [(i, f.finding if isinstance(f, _Unchecked) else _and(_viscous_part(f), f.periodicity))
             for i, f in per_law]
    distinct = list(dict.fromkeys(f.F for _, f in per_law))
    constant = all(_viscous_coefficient(F) is not None and not F.has(T) for F in distinct)
    return _combine_laws("eq:viscous", Method.CERTIFIED, parts, scope=scope, tolerance=tol,
                         constants={"constant_coefficients": constant},
                         printed=_printed_laws(model, lambda e: sp.Eq(sp.diff(e, V, 2), 0)))


def _a6_verdicts(model, per_law, k_int: Interval, scope, tol) -> list[HypothesisVerdict]:
    """hyp:stiffbody printed (pi/(n-1)) and corrected (pi/n): equal masses, equal laws, C_f below 4k(1 - cos)."""
    n = model.n
    k_lo, k_hi = k_int.lo, k_int.hi
    thresholds = {}
    part = statement("hyp:stiffbody").part("threshold")  # the paper's threshold and its verified correction
    k_sym, n_sym = SYMBOLS["k"], SYMBOLS["n"]
    for label, text in (("printed", part.printed), ("corrected", part.corrected)):
        expr = part.parse(text)
        per_k = sp.simplify(expr / k_sym)
        assert not per_k.has(k_sym), f"hyp:stiffbody's {label} threshold is not linear in k: {expr}"
        # cos left unevaluated: sympy would expand cos(pi/60) into nested radicals
        factor = per_k.subs(n_sym, sp.Integer(n)).replace(sp.cos, lambda a: sp.cos(a, evaluate=False))
        thresholds[label] = (Interval(k_lo, k_hi) * constant_interval(factor), (k_sym * factor))
    consts = {"k_lower": k_lo, "k_upper": k_hi,
              "threshold_printed": [thresholds["printed"][0].lo, thresholds["printed"][0].hi],
              "threshold_corrected": [thresholds["corrected"][0].lo, thresholds["corrected"][0].hi]}
    # equal masses and equal laws (exact), then C_f
    pre: LawFinding | None = None
    for i in range(1, n):
        if not is_zero(model.masses[i] - model.masses[0]):
            pre = LawFinding(_FAILS, f"m_{i + 1} = {model.masses[i]} != m_1 = {model.masses[0]}",
                             {"block": i + 1, "t": 0.0, "v": 0.0, "masses": [float(model.masses[0]), float(model.masses[i])]})
            break
    if pre is None:
        F1 = model.friction[0].expr
        for i in range(1, n):
            d = model.friction[i].expr - F1
            if not is_zero(d):
                pre = _law_difference(i, d, float(model.period))
                break
    out = []
    for label in ("printed", "corrected"):
        thr, thr_expr = thresholds[label]
        thr_tex = str(thr_expr)
        hid = "hyp:stiffbody" if label == "printed" else "hyp:stiffbody/corrected"
        printed = sp.latex(sp.StrictLessThan(sp.Symbol("C_f"), thr_expr))
        if pre is not None:
            p = pre
        else:
            c = per_law[0][1].lipschitz_sup
            cf_up = c.constants.get("C_f_upper", INF)
            cf_lo = c.constants.get("C_f_lower", 0.0)
            consts = consts | {"C_f_upper": cf_up, "C_f_lower": cf_lo}
            if c.status is _FAILS:
                p = c
            elif c.status is _UNDET and cf_lo >= thr.hi:
                t0, v0 = c.constants.get("argmax", [0.0, 0.0])
                p = LawFinding(_FAILS, f"C_f >= {fmt(cf_lo)} >= {fmt(thr.hi)} >= {thr_tex} ({label} threshold; certified "
                                       f"lower bound of sup |dF/dv|)", {"t": t0, "v": v0, "|df/dv|": cf_lo})
            elif c.status is _UNDET:
                p = c
            elif cf_up < thr.lo:
                p = LawFinding(_HOLDS, f"equal masses and laws; C_f <= {fmt(cf_up)} < {fmt(thr.lo)} <= {thr_tex} "
                                       f"({label} threshold, k = lambda_min(A_sh) in [{fmt(k_lo)}, {fmt(k_hi)}])")
            elif cf_lo >= thr.hi:
                t0, v0 = c.constants["argmax"]
                p = LawFinding(_FAILS, f"C_f >= {fmt(cf_lo)} >= {fmt(thr.hi)} >= {thr_tex} ({label} threshold)",
                               {"t": t0, "v": v0, "|df/dv|": cf_lo})
            else:
                p = LawFinding(_UNDET, f"C_f in [{fmt(cf_lo)}, {fmt(cf_up)}] overlaps the {label} threshold "
                                       f"[{fmt(thr.lo)}, {fmt(thr.hi)}]")
        out.append(HypothesisVerdict(id=hid, status=p.status, method=Method.CERTIFIED,
                                     scope=scope + f" ({label} (A6))", evidence=p.evidence, tolerance=tol,
                                     printed=printed, witness=p.witness, constants=consts | p.constants))
    return out


def _law_difference(i: int, d: sp.Expr, period: float) -> LawFinding:
    """F_{i+1} - F_1 = d, not identically 0: a certified non-zero value as the witness of unequal laws."""
    d = simplified(d)  # for the message only
    try:
        enc = compile_expr(d, rewrite=False)
        for t in np.linspace(0.0, period, 9):
            for v in (1.0, -1.0, 0.5, 2.0, 10.0):
                val, fl = enc.at(float(t), v)
                if fl.defined and (val.lo > 0 or val.hi < 0):
                    return LawFinding(_FAILS, f"F_{i + 1} - F_1 = {d} != 0", {"block": i + 1, "t": float(t), "v": v,
                                                                                "difference": [val.lo, val.hi]})
    except UnsupportedExpression:
        pass
    return LawFinding(_UNDET, f"F_{i + 1} - F_1 = {d} does not simplify to 0 and no certified difference was found")


# ---------------------------------------------------------------------- which results apply



def _global_lipschitz(model: CrawlerModel) -> Status:
    """All F_i globally Lipschitz in v uniformly in t (cor:contrazione_lip takes C_F = the largest C_f)."""
    statuses = [f.lipschitz_sup.status for f in dict.fromkeys(f for _, f in _per_law(model))]
    if _FAILS in statuses:
        return _FAILS
    return _HOLDS if all(s is _HOLDS for s in statuses) else _UNDET


#: relative tolerance of "A_sh commutes with P P^T" (exact data, float products: rounding is ~1e-15)
COMMUTE_RTOL = 1e-12


def ashes_commute_with_PPT(model: CrawlerModel) -> bool:
    """True when A_sh P P^T = P P^T A_sh (what the proof of lemma:stiff_dissip needs: B symmetric).

    Paper: lemma:stiff_dissip, stmt:lambda-min-B (the gap found by check_B_symmetry).
    """
    if model.scalar_stiffness:
        return True
    A = model.Ash
    q = A.shape[0]
    G = 2 * np.eye(q) - np.eye(q, k=1) - np.eye(q, k=-1)  # P P^T
    return bool(np.linalg.norm(A @ G - G @ A) <= COMMUTE_RTOL * max(1.0, np.linalg.norm(A)) * np.linalg.norm(G))


def applicable_theorems(model: CrawlerModel, report: HypothesesReport) -> list[dict[str, Any]]:
    """Which results of the paper apply to ``model``, from the verdicts, and what each predicts.

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
    th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.

    The results and their hypotheses are the paper's statements (:func:`proofs_check.paper.theorem_needs`:
    the hypothesis claims each statement uses, and the conditions it states without a label);
    hyp:stiffbody is judged in its corrected form, the one the proof of lemma:stiff_dissip needs.

    Each entry: ``id``, ``applies`` ("yes", "no", "undetermined"), ``needs``, ``missing`` (the
    hypotheses that fail or are undetermined), ``predicts``, and for the stiff-body results
    ``a6`` = "printed", "corrected" (which (A6) holds; the corrected one is the stronger).
    """
    extra: dict[str, Status] = {"global Lipschitz": _global_lipschitz(model)}
    a6p, a6c = report.status("hyp:stiffbody"), report.status("hyp:stiffbody/corrected")
    # the proof needs the corrected (A6); the printed one is weaker for n >= 3 and for n = 2
    extra["hyp:stiffbody"] = a6c
    visc = report["eq:viscous"]
    extra["constant coefficients"] = _HOLDS if visc.status is _HOLDS and visc.constants.get("constant_coefficients") \
        else (_FAILS if visc.status is _HOLDS or visc.status is _FAILS else _UNDET)
    commutes = ashes_commute_with_PPT(model)
    out = []
    for theorem in theorem_needs():
        tid, needs, predicts = theorem.id, theorem.needs, theorem.predicts
        sts = {h: (extra[h] if h in extra else report.status(h)) for h in needs}
        missing = [h for h, s in sts.items() if s is not _HOLDS]
        if not missing:
            applies = "yes"
        elif any(s is _FAILS for s in sts.values()):
            applies = "no"
        else:
            applies = "undetermined"
        entry = {"id": tid, "applies": applies, "needs": list(needs), "missing": missing,
                 "statuses": {h: s.value for h, s in sts.items()}, "predicts": predicts}
        if "hyp:stiffbody" in needs:
            entry["a6"] = {"printed": a6p.value, "corrected": a6c.value}
            if a6p is _HOLDS and a6c is not _HOLDS:
                entry["note"] = ("the printed (A6) holds but the corrected one does not: the proof of "
                                 "lemma:stiff_dissip does not cover this model")
            elif not commutes:
                entry["proof_gap"] = ("lemma:stiff_dissip (gap): its proof needs A_sh to commute with P P^T "
                                      "(B = P P^T A_sh / m symmetric); this model's A_sh does not, so the "
                                      "published proof does not cover it; what the numerics show is reported "
                                      "as confirmation, not as the theorem")
        out.append(entry)
    return out
