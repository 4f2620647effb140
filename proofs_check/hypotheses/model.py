"""Which of the paper's hypotheses a crawler model satisfies, and which results then apply.

For each friction law F_i the checks decide, by symbolic computation and certified interval
enclosures (proofs_check.certified.interval), never by sampling alone:

- hyp:A1   Caratheodory and T-periodic: F defined and continuous in v (``sign`` of a vanishing
           argument is the only source of jumps in the grammar; the jump is computed symbolically),
           F(t + T, v) - F(t, v) = 0 symbolically, else a certified non-zero difference, else undetermined;
- hyp:A2   locally Lipschitz in v uniformly in t: dF/dv (a.e.) bounded on every compact;
- hyp:A3   F_i(t, 0) = 0 symbolically;
- hyp:A4   strong monotonicity: mu_hat = inf dF/dv (equivalent for laws absolutely continuous in v)
           as a certified lower bound (branch and bound on [0, T] x [-R, R] and on the tail boxes
           [R, +inf], [-inf, -R] in extended interval arithmetic), a certified witness when it fails;
- hyp:Dfric (A4*) v F_i(t, v) >= 0;  hyp:A5 A_sh symmetric positive definite, L periodic, bounded;
- eq:viscous F_i = mu_i(t) v with mu_i >= 0 bounded;  hyp:stiffbody (A6) as printed
           (C_f < 4k(1 - cos(pi/(n-1)))) and corrected (C_f < 4k(1 - cos(pi/n))), C_f = sup |f'|
           as a certified upper bound.

Sampling is used only to find failure witnesses quickly; every witness is then certified.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields
from functools import cached_property
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.friction import FrictionLaw
from proofs_check.certified.interval import (
    INF, _down, _up, Box, Enclosure, Interval, UnsupportedExpression, compile_expr, constant_interval, cover,
    domain_boxes, minimize,
)
from proofs_check.model import CrawlerModel
from proofs_check.results import Method, Status
from proofs_check.symbols import T, V

#: v-radius splitting the compact part [-R, R] from the tails |v| > R (handled as boxes [R, +inf]);
#: past the knees of the library's laws (tanh(v/eps) with eps >= 0.01 is within 1e-300 of 1 there)
TAIL_R = 16.0
#: target gap between the certified lower bound and the best certified point value of an infimum;
#: ten times below the 1e-3 accuracy promised for mu_hat, and decisions need only its sign
BNB_TOL = 1e-4
#: box budget of one branch and bound (about 1-3 s in pure Python); exhausting it is reported
MAX_BOXES = 20000
#: box budget of one cover (a predicate certified on all boxes)
COVER_BOXES = 8000
#: smallest box widths (relative): below them a box is a leaf and its enclosure stands
MIN_WIDTH = 1e-9
#: sampling grid used only to locate candidate failures, which are then certified
SAMPLE_T, SAMPLE_V = 41, 2001
#: the mu for which an explicit pair witness is given when dF/dv -> 0 at infinity
WITNESS_MU = 1e-3

_HOLDS, _FAILS, _UNDET = Status.HOLDS, Status.FAILS, Status.UNDETERMINED


def _json_safe(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        # the spelling of verify.jsonout (and of JavaScript's JSON), so every output writes them alike
        return "NaN" if math.isnan(x) else ("Infinity" if x > 0 else "-Infinity")
    if isinstance(x, dict):
        return {k: _json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_safe(v) for v in x]
    return x


@dataclass(frozen=True)
class HypothesisVerdict:
    """The verdict on one hypothesis for one model.

    ``witness`` holds the t, v (and w) values where the hypothesis breaks (JSON numbers);
    ``constants`` the certified constants (mu_hat lower bound, C_f upper bound, k, thresholds).
    """

    id: str
    status: Status
    method: Method
    scope: str
    evidence: str
    tolerance: str = ""
    printed: str = ""
    witness: dict[str, Any] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        assert self.scope and self.evidence
        if self.status is _FAILS:
            assert self.witness, f"{self.id}: a failure needs a witness"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: enums as values, infinite floats as the strings "Infinity" / "-Infinity"."""
        out = {f.name: _json_safe(getattr(self, f.name)) for f in fields(self)}
        out["status"], out["method"] = self.status.value, self.method.value
        return out

    def as_verdict_kwargs(self) -> dict[str, Any]:
        """Keyword arguments for ``claims.registry.Verdict`` (witness and constants under details)."""
        return {"status": self.status, "scope": self.scope, "evidence": self.evidence,
                "tolerance": self.tolerance, "printed": self.printed,
                "details": _json_safe({"witness": self.witness, "constants": self.constants})}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "HypothesisVerdict":
        kw = {f.name: data[f.name] for f in fields(cls) if f.name in data}
        kw["status"], kw["method"] = Status(kw["status"]), Method(kw["method"])
        return cls(**kw)


@dataclass(frozen=True)
class HypothesesReport:
    """The verdicts on every hypothesis for one model, in the paper's order."""

    model: str
    n: int
    verdicts: tuple[HypothesisVerdict, ...]

    def __getitem__(self, hid: str) -> HypothesisVerdict:
        for v in self.verdicts:
            if v.id == hid:
                return v
        raise KeyError(hid)

    def status(self, hid: str) -> Status:
        return self[hid].status

    def to_dict(self) -> dict[str, Any]:
        return {"model": self.model, "n": self.n, "verdicts": [v.to_dict() for v in self.verdicts]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "HypothesesReport":
        return cls(model=data["model"], n=data["n"],
                   verdicts=tuple(HypothesisVerdict.from_dict(v) for v in data["verdicts"]))


@dataclass(frozen=True)
class _Part:
    """A law-level finding: status, one-line evidence, witness, constants."""

    status: Status
    evidence: str
    witness: dict[str, Any] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def _quiet(fn, *args):
    """A numpy evaluation with floating-point warnings silenced (samples may hit poles)."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        return fn(*args)


#: sympy's simplify is only tried on expressions up to this many operations: on laws such as
#: exp(-10^8 sin(pi t)^2) v it expands without end (memory grows by gigabytes)
SIMPLIFY_MAX_OPS = 60


def _is_zero(expr: sp.Expr, *, trig: bool = False) -> bool:
    """expr == 0 identically: structurally, after expand, or by simplify on small expressions."""
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    if sp.count_ops(expr) > SIMPLIFY_MAX_OPS:
        return sp.expand(expr, power_exp=False, power_base=False) == 0
    if sp.expand(expr) == 0:
        return True
    return (trig and sp.simplify(sp.expand_trig(expr)) == 0) or sp.simplify(expr) == 0


def _strip_delta(expr: sp.Expr) -> sp.Expr:
    """The a.e. derivative: DiracDelta terms vanish off a null set (jumps are judged by hyp:A1)."""
    return expr.replace(lambda e: isinstance(e, sp.DiracDelta), lambda e: sp.S.Zero)


class _LawFacts:
    """Everything the checks compute about one friction law, each piece computed once."""

    def __init__(self, law: FrictionLaw, period: sp.Expr) -> None:
        self.law = law
        self.F = law.expr
        self.period = sp.sympify(period)
        self.t_hi = constant_interval(self.period).hi  # [0, t_hi] contains [0, T] for the exact T
        self.has_t = self.F.has(T)

    # ------------------------------------------------------------------ shared pieces
    @cached_property
    def D(self) -> sp.Expr:
        return _strip_delta(sp.diff(self.F, V))

    @cached_property
    def F_enc(self) -> Enclosure:
        return compile_expr(self.F)

    @cached_property
    def D_enc(self) -> Enclosure:
        return compile_expr(self.D)

    def boxes(self, expr: sp.Expr, tails: bool = True) -> list[Box]:
        return domain_boxes(self.t_hi if expr.has(T) else 0.0, TAIL_R, tails=tails and expr.has(V)) \
            if expr.has(V) else [Box(Interval(0.0, self.t_hi if expr.has(T) else 0.0), Interval(0.0))]

    def _cover(self, ok, expr: sp.Expr) -> Any:
        return cover(ok, self.boxes(expr), max_boxes=COVER_BOXES, min_t=MIN_WIDTH * max(self.t_hi, 1.0),
                     min_v=MIN_WIDTH, t_scale=max(self.t_hi, 1e-300), v_scale=2 * TAIL_R,
                     use_t=expr.has(T), use_v=expr.has(V))

    def _minimize(self, enc: Enclosure, tol: float = BNB_TOL) -> Any:
        e = enc.expr
        return minimize(enc, self.boxes(e), tol=tol, max_boxes=MAX_BOXES, min_t=MIN_WIDTH * max(self.t_hi, 1.0),
                        min_v=MIN_WIDTH, use_t=e.has(T), use_v=e.has(V))

    def _samples(self, expr: sp.Expr) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """expr on the sampling grid: t shape (K,), v shape (J,), values shape (K, J)."""
        fn = sp.lambdify((T, V), expr, modules="numpy")
        ts = np.linspace(0.0, float(self.period), SAMPLE_T) if self.has_t else np.array([0.0])
        tail = np.geomspace(TAIL_R, 1e9, 200)
        vs = np.concatenate([-tail[::-1], np.linspace(-TAIL_R, TAIL_R, SAMPLE_V), tail])
        vals = np.array([np.broadcast_to(np.asarray(_quiet(fn, t, vs), dtype=float), vs.shape) for t in ts])
        return ts, vs, vals

    # ------------------------------------------------------------------ hyp:A1
    @cached_property
    def periodicity(self) -> _Part:
        diff = self.F.subs(T, T + self.period) - self.F
        if not self.has_t or _is_zero(diff, trig=True):
            return _Part(_HOLDS, "F(t+T, v) - F(t, v) simplifies to 0")
        try:
            enc = compile_expr(diff, rewrite=False)
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"sympy cannot simplify F(t+T, v) - F(t, v) and {exc} has no interval form")
        for t in np.linspace(0.0, float(self.period), 17):
            for v in (1.0, -1.0, 0.5, 3.0):
                val, fl = enc.at(float(t), v)
                if fl.defined and (val.lo > 0 or val.hi < 0):
                    return _Part(_FAILS, f"F(t+T, v) - F(t, v) in [{_fmt(val.lo)}, {_fmt(val.hi)}] != 0",
                                 {"t": float(t), "v": v, "difference": [val.lo, val.hi]})
        return _Part(_UNDET, "sympy cannot simplify F(t+T, v) - F(t, v) to 0 and no certified non-zero value was "
                             "found on a 17 x 4 grid")

    @cached_property
    def continuity(self) -> _Part:
        try:
            enc = self.F_enc
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"no interval form for {exc}")

        def defined(b: Box) -> bool:
            val, fl = enc(b.t, b.v)
            bounded_box = math.isfinite(b.v.lo) and math.isfinite(b.v.hi)
            return fl.defined and (not bounded_box or (math.isfinite(val.lo) and math.isfinite(val.hi)))

        cov = self._cover(defined, self.F)
        if not cov.complete:
            b = cov.unresolved[0]
            t0, v0 = sp.Rational(b.t.mid), sp.Rational(0 if b.v.contains(0.0) else b.v.mid)
            val = self.F.subs({T: t0, V: v0})
            val = sp.simplify(val) if sp.count_ops(val) <= SIMPLIFY_MAX_OPS else val
            if val.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or val.is_real is False:
                return _Part(_FAILS, f"F is undefined at (t, v) = ({t0}, {v0}): F = {val}",
                             {"t": float(t0), "v": float(v0)})
            return _Part(_UNDET, f"F could not be certified defined and finite on the box {b.as_dict()}")
        return self._sign_jumps()

    def _sign_jumps(self) -> _Part:
        """Continuity across the zero sets of the arguments of sign/Heaviside, symbolically."""
        for s in sorted(self.F.atoms(sp.sign, sp.Heaviside), key=sp.default_sort_key):
            g = s.args[0]
            if not g.has(V):
                continue  # a jump in t only: allowed by Caratheodory (measurable in t)
            if g.has(sp.sign, sp.Heaviside):
                return _Part(_UNDET, f"nested discontinuous function {s}: continuity not decided")
            S = sp.Dummy("S")
            FS = self.F.xreplace({s: S})
            values = (1, -1, 0) if s.func is sp.sign else (1, 0, sp.Rational(1, 2))
            try:
                roots = sp.solveset(g, V, sp.S.Reals)
            except (NotImplementedError, ValueError, TypeError):
                roots = None
            if not isinstance(roots, sp.FiniteSet):
                return _Part(_UNDET, f"the zero set of {g} in v is not a finite set sympy can list: continuity of "
                                     f"{s} not decided")
            for r in roots:
                jumps = [(FS.subs(S, values[0]) - FS.subs(S, w)).subs(V, r) for w in values[1:]]
                if all(_is_zero(j) for j in jumps):
                    continue
                jumps = [sp.simplify(j) if sp.count_ops(j) <= SIMPLIFY_MAX_OPS else j for j in jumps]
                jump = jumps[0] if jumps[0] != 0 else jumps[1]
                wit = self._nonzero_in_t(jump)
                if wit is not None:
                    t0, enc_val = wit
                    return _Part(_FAILS, f"{s} jumps at v = {r}: F(t, {r}+) - F(t, {r}-) = {jump} != 0",
                                 {"t": t0, "v": float(sp.N(r.subs(T, t0))), "jump": enc_val})
                return _Part(_UNDET, f"jump {jump} of F across {g} = 0 not certified non-zero")
        return _Part(_HOLDS, "F is certified defined and finite on every box of [0,T] x R (interval cover) and "
                             "continuous across every zero of a sign argument (one-sided values agree symbolically)")

    def _nonzero_in_t(self, expr: sp.Expr) -> tuple[float, list[float]] | None:
        """A t (with a neighbourhood of positive measure) where expr(t) is certified non-zero."""
        enc = compile_expr(expr, rewrite=False)
        h = 1e-6 * max(self.t_hi, 1.0)
        for t in np.linspace(0.0, float(self.period), 25):
            val, fl = enc(Interval(float(t) - h, float(t) + h), Interval(0.0))
            if fl.defined and (val.lo > 0 or val.hi < 0):
                return float(t), [val.lo, val.hi]
        return None

    # ------------------------------------------------------------------ hyp:A2
    @cached_property
    def local_lipschitz(self) -> _Part:
        cont = self.continuity
        if cont.status is _FAILS:
            return _Part(_FAILS, "F is not continuous in v, so not Lipschitz on a compact containing the jump: "
                         + cont.evidence, cont.witness)
        try:
            enc = self.D_enc
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"no interval form for dF/dv: {exc}")

        def defined(b: Box) -> bool:
            val, fl = enc(b.t, b.v)
            bounded_box = math.isfinite(b.v.lo) and math.isfinite(b.v.hi)
            return fl.defined and (not bounded_box or (math.isfinite(val.lo) and math.isfinite(val.hi)))

        cov = self._cover(defined, self.D)
        if cov.complete:
            if cont.status is _HOLDS:
                return _Part(_HOLDS, "the a.e. derivative dF/dv is certified defined, hence bounded, on every "
                                     "bounded box of [0,T] x R (interval cover), and F is continuous")
            return _Part(_UNDET, "dF/dv is locally bounded but the continuity of F is undetermined: " + cont.evidence)
        b = cov.unresolved[0]
        t0 = sp.Rational(b.t.mid)
        v0 = sp.Integer(0) if b.v.contains(0.0) else sp.Rational(b.v.mid)
        q = (self.F.subs(T, t0) - self.F.subs({T: t0, V: v0})) / (V - v0)
        for side in ("+", "-"):
            try:
                lim = sp.limit(sp.Abs(q), V, v0, side)
            except (NotImplementedError, ValueError, TypeError):
                continue
            if lim == sp.oo:
                return _Part(_FAILS, f"|F(t,v) - F(t,{v0})| / |v - {v0}| -> oo as v -> {v0}{side} at t = {t0} "
                                     "(sympy limit): no Lipschitz constant on a compact containing it",
                             {"t": float(t0), "v": float(v0)})
        return _Part(_UNDET, f"dF/dv could not be bounded on the box {b.as_dict()}")

    # ------------------------------------------------------------------ hyp:A3
    @cached_property
    def zero_at_rest(self) -> _Part:
        f0 = self.F.subs(V, 0)
        if _is_zero(f0):
            return _Part(_HOLDS, "F(t, 0) simplifies to 0")
        if f0.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            return _Part(_FAILS, f"F(t, 0) = {f0} is undefined, not 0", {"t": 0.0, "v": 0.0})
        try:
            wit = self._nonzero_in_t(f0)
        except UnsupportedExpression:
            wit = None
        if wit is not None:
            return _Part(_FAILS, f"F(t, 0) = {f0} is certified non-zero", {"t": wit[0], "v": 0.0, "F": wit[1]})
        return _Part(_UNDET, f"F(t, 0) = {f0} neither simplifies to 0 nor is certified non-zero")

    # ------------------------------------------------------------------ hyp:A4
    def _pair_witness(self, t: float, v: float, mu: float) -> dict[str, Any] | None:
        """A certified pair (v, w) at time t with <F(t,w) - F(t,v), w - v> < mu |w - v|^2."""
        for h in (1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8):
            h *= max(1.0, abs(v))
            a, b = v - h, v + h
            fa, fla = self.F_enc.at(t, a)
            fb, flb = self.F_enc.at(t, b)
            if not (fla.defined and flb.defined):
                continue
            # (F(b) - F(a)) (b - a) < mu (b - a)^2  <=>  F(b) - F(a) < mu (b - a)
            gap = (fb - fa) - Interval(mu) * (Interval(b) - Interval(a))
            if gap.hi < 0:
                return {"t": t, "v": a, "w": b, "F(t,w)-F(t,v)": [(fb - fa).lo, (fb - fa).hi], "mu": mu}
        return None

    @cached_property
    def monotonicity(self) -> _Part:
        try:
            enc = self.D_enc
            _ = self.F_enc
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"no interval form: {exc}")
        # 1. sampling, only to find a decreasing stretch quickly; the witness is then certified
        ts, vs, vals = self._samples(self.D)
        finite = np.where(np.isfinite(vals), vals, np.inf)
        k, j = np.unravel_index(int(np.argmin(finite)), finite.shape)
        if finite[k, j] < 0:
            wit = self._pair_witness(float(ts[k]), float(vs[j]), 0.0)
            if wit is not None:
                return self._fails_decreasing(wit)
        # 2. certified branch and bound for inf dF/dv
        m = self._minimize(enc)
        consts = {"mu_hat_lower": m.lower, "mu_hat_upper": m.upper, "argmin": list(m.argmin), "boxes": m.boxes}
        if m.upper > 0 and m.lower <= 0 < m.upper and m.converged is False:
            m2 = self._minimize(enc, tol=max(m.upper / 2, 1e-12))
            if m2.lower > m.lower:
                m = m2
                consts.update(mu_hat_lower=m.lower, mu_hat_upper=m.upper, argmin=list(m.argmin), boxes=m.boxes)
        if m.undefined:
            consts["mu_hat_lower"] = -INF
        if m.upper < 0:
            wit = self._pair_witness(*m.argmin, 0.0)
            if wit is not None:
                return self._fails_decreasing(wit, consts)
        lower = -INF if m.undefined else m.lower
        if lower > 0:
            return _Part(_HOLDS, f"certified inf dF/dv >= {_fmt(lower)} over [0,T] x R (best point value "
                                 f"{_fmt(m.upper)}; {m.boxes} boxes, tails |v| > {TAIL_R:g} in extended "
                                 "interval arithmetic)", constants=consts)
        # 3. inf dF/dv <= 0 without a negative value: a limit at infinity or an exact zero
        asym = self._limit_at_infinity()
        if asym is not None:
            side, lim = asym
            wit = self._small_slope_witness(1 if side == "+" else -1)
            if wit is not None:
                return _Part(_FAILS, f"dF/dv -> {lim} as v -> {side}oo (sympy limit), so for every mu > 0 some v has "
                                     f"dF/dv < mu; certified pair for mu = {WITNESS_MU:g} given",
                             wit, consts | {"limit_at_infinity": str(lim)})
        exact = self._exact_nonpositive(m.argmin)
        if exact is not None:
            return _Part(_FAILS, f"dF/dv = {exact[2]} <= 0 exactly at (t, v) = ({exact[0]}, {exact[1]}) where "
                                 "dF/dv is continuous: for every mu > 0, dF/dv < mu on a neighbourhood",
                         {"t": float(exact[0]), "v": float(exact[1]), "dF/dv": str(exact[2])}, consts)
        why = "boxes where dF/dv is not certified defined" if m.undefined else \
            f"certified enclosure of inf dF/dv is [{_fmt(m.lower)}, {_fmt(m.upper)}]"
        return _Part(_UNDET, f"{why}: cannot decide whether inf dF/dv > 0 (for mu > {_fmt(m.upper)} (A4) fails)",
                     constants=consts)

    def _fails_decreasing(self, wit: dict[str, Any], consts: dict[str, Any] | None = None) -> _Part:
        return _Part(_FAILS, f"F(t, .) decreases at t = {_fmt(wit['t'])} between v = {_fmt(wit['v'])} and "
                             f"w = {_fmt(wit['w'])}: <F(t,v) - F(t,w), v - w> < 0 <= mu |v - w|^2 for every mu",
                     wit, consts or {})

    def _limit_at_infinity(self) -> tuple[str, sp.Expr] | None:
        for side, target in (("+", sp.oo), ("-", -sp.oo)):
            try:
                lim = sp.limit(self.D, V, target)
            except (NotImplementedError, ValueError, TypeError):
                continue
            if lim.free_symbols or lim.has(sp.AccumBounds):
                continue
            if lim.is_real and lim.is_nonpositive:
                return side, lim
        return None

    def _small_slope_witness(self, sign: int) -> dict[str, Any] | None:
        for e in range(0, 200, 2):
            v = sign * 2.0 ** e
            wit = self._pair_witness(0.0, v, WITNESS_MU)
            if wit is not None:
                return wit
        return None

    def _exact_nonpositive(self, point: tuple[float, float]) -> tuple[sp.Expr, sp.Expr, sp.Expr] | None:
        """Snap the numerical argmin to a simple rational point and evaluate dF/dv there exactly."""
        t0, v0 = point
        per = self.period
        t_cands = [per * sp.Rational(round(t0 / float(per) * q), q) for q in (1, 2, 3, 4, 6, 8, 12, 24)] \
            if self.has_t else [sp.Integer(0)]
        v_cands = [sp.Rational(round(v0 * q), q) for q in (1, 2, 4, 8, 10)]
        for ts in dict.fromkeys(t_cands):
            for vs in dict.fromkeys(v_cands):
                if any(a.args[0].subs({T: ts, V: vs}) == 0 for a in self.D.atoms(sp.sign, sp.Heaviside)):
                    continue  # dF/dv jumps there: a single value says nothing about a.e.
                val = self.D.subs({T: ts, V: vs})
                val = sp.simplify(val) if sp.count_ops(val) <= SIMPLIFY_MAX_OPS else val
                if val.is_real and val.is_nonpositive:
                    return ts, vs, val
        return None

    # ------------------------------------------------------------------ hyp:Dfric
    @cached_property
    def dissipative(self) -> _Part:
        try:
            fenc = self.F_enc
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"no interval form: {exc}")
        mean_value = self.zero_at_rest.status is _HOLDS and self.local_lipschitz.status is _HOLDS
        denc = self.D_enc if mean_value else None

        def ok(b: Box) -> bool:
            val, fl = fenc(b.t, b.v)
            if fl.defined and ((b.v.lo >= 0 and val.lo >= 0) or (b.v.hi <= 0 and val.hi <= 0)):
                return True
            if denc is not None:
                # F(t, v) = int_0^v dF/dv: sign(v) F >= 0 if dF/dv >= 0 between 0 and v
                hull = Interval(min(b.v.lo, 0.0), max(b.v.hi, 0.0))
                d, dfl = denc(b.t, hull)
                return dfl.defined and d.lo >= 0
            return False

        ts, vs, vals = self._samples(V * self.F)
        finite = np.where(np.isfinite(vals), vals, np.inf)
        k, j = np.unravel_index(int(np.argmin(finite)), finite.shape)
        if finite[k, j] < 0:
            val, fl = fenc.at(float(ts[k]), float(vs[j]))
            prod = Interval(float(vs[j])) * val
            if fl.defined and prod.hi < 0:
                return _Part(_FAILS, f"v F(t, v) in [{_fmt(prod.lo)}, {_fmt(prod.hi)}] < 0",
                             {"t": float(ts[k]), "v": float(vs[j]), "vF": [prod.lo, prod.hi]})
        cov = self._cover(ok, self.F)
        if cov.complete:
            return _Part(_HOLDS, f"v F(t, v) >= 0 certified on every box of [0,T] x R ({cov.boxes} boxes; sign of F "
                                 "on each side of 0, and dF/dv >= 0 between 0 and v near v = 0)")
        # a certified negative value at a point of an unresolved box (they cluster where v F < 0)
        for b in cov.unresolved:
            for v in dict.fromkeys((b.v.mid, 1.0, -1.0, 0.5 * b.v.mid)):
                if not b.v.contains(v) or v == 0:
                    continue
                val, fl = fenc.at(b.t.mid, v)
                prod = Interval(v) * val
                if fl.defined and prod.hi < 0:
                    return _Part(_FAILS, f"v F(t, v) in [{_fmt(prod.lo)}, {_fmt(prod.hi)}] < 0",
                                 {"t": b.t.mid, "v": v, "vF": [prod.lo, prod.hi]})
        b = cov.unresolved[0]
        return _Part(_UNDET, f"v F(t, v) >= 0 could not be certified on the box {b.as_dict()}")

    # ------------------------------------------------------------------ global Lipschitz constant
    @cached_property
    def lipschitz_sup(self) -> _Part:
        """C_f = ess sup |dF/dv|: constants 'upper' (certified) and 'lower' (a certified box value)."""
        if self.local_lipschitz.status is _FAILS:
            p = self.local_lipschitz
            return _Part(_FAILS, "not even locally Lipschitz: " + p.evidence, p.witness, {"C_f_upper": INF})
        try:
            neg = compile_expr(-sp.Abs(self.D))
        except UnsupportedExpression as exc:
            return _Part(_UNDET, f"no interval form: {exc}")
        unbounded = self._unbounded_slope(neg)
        if unbounded is not None:
            return unbounded
        m = self._minimize(neg)
        upper = INF if m.undefined else -m.lower
        # a certified lower bound of the ess sup: |dF/dv| on a small box around the best point
        t0, v0 = m.argmin
        h = 1e-9 * max(1.0, abs(v0))
        val, fl = neg(Interval(t0), Interval(v0 - h, v0 + h))
        lower = -val.hi if fl.defined else 0.0
        consts = {"C_f_upper": upper, "C_f_lower": lower, "argmax": [t0, v0], "boxes": m.boxes}
        if math.isfinite(upper):
            return _Part(_HOLDS, f"certified C_f = sup |dF/dv| in [{_fmt(lower)}, {_fmt(upper)}]", constants=consts)
        return _Part(_UNDET, "sup |dF/dv| could not be bounded (unbounded enclosure on a tail box)", constants=consts)

    def _unbounded_slope(self, neg: Enclosure) -> _Part | None:
        """|dF/dv| -> oo as v -> +-oo (sympy limit, with t free): no global Lipschitz constant."""
        for target, v in ((sp.oo, 1e6), (-sp.oo, -1e6)):
            try:
                lim = sp.limit(sp.Abs(self.D), V, target)
            except (NotImplementedError, ValueError, TypeError):
                continue
            if lim == sp.oo:
                val, fl = neg(Interval(0.0), Interval(v * (1 - 1e-9), v * (1 + 1e-9)))
                return _Part(_FAILS, f"|dF/dv| -> oo as v -> {target} (sympy limit): no global Lipschitz constant",
                             {"t": 0.0, "v": v, "|dF/dv| >=": -val.hi, "limit": f"v -> {target}"},
                             {"C_f_upper": INF, "C_f_lower": -val.hi})
        return None


# ---------------------------------------------------------------------- model-level verdicts


def _combine_laws(hid: str, method: Method, parts: list[tuple[int, _Part]], *, scope: str, printed: str,
                  tolerance: str = "", constants: dict[str, Any] | None = None, holds_text: str = "") -> HypothesisVerdict:
    """One verdict from the per-law parts: a failure of any block fails, all holding holds."""
    failing = [(i, p) for i, p in parts if p.status is _FAILS]
    undet = [(i, p) for i, p in parts if p.status is _UNDET]
    consts = dict(constants or {})
    if failing:
        i, p = failing[0]
        return HypothesisVerdict(hid, _FAILS, method, scope, f"block {i + 1}: {p.evidence}", tolerance, printed,
                                 {"block": i + 1, **p.witness}, consts | p.constants)
    if undet:
        i, p = undet[0]
        return HypothesisVerdict(hid, _UNDET, method, scope, f"block {i + 1}: {p.evidence}", tolerance, printed,
                                 {}, consts | p.constants)
    text = holds_text or "; ".join(dict.fromkeys(p.evidence for _, p in parts))
    return HypothesisVerdict(hid, _HOLDS, method, scope, text, tolerance, printed, {}, consts)


def _and(*parts: _Part) -> _Part:
    for st in (_FAILS, _UNDET):
        for p in parts:
            if p.status is st:
                return p
    return _Part(_HOLDS, "; ".join(p.evidence for p in parts))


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
        return Interval(_down(float(lo)), _up(float(hi))), "lambda_min(A_sh) bracketed by exact positive-definiteness tests"
    return Interval(-INF, INF), "lambda_min(A_sh) could not be bracketed"


def check_hypotheses(model: CrawlerModel) -> HypothesesReport:
    """The verdict on each hypothesis of the paper for ``model``.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
    """
    facts: dict[sp.Expr, _LawFacts] = {}
    for law in model.friction:
        facts.setdefault(law.expr, _LawFacts(law, model.period))
    per_law = [(i, facts[law.expr]) for i, law in enumerate(model.friction)]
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
    parts = []
    for i, f in per_law:
        p = f.monotonicity
        if p.status is _HOLDS:
            reg = _and(f.continuity, f.local_lipschitz, f.periodicity)
            if reg.status is not _HOLDS:
                p = _Part(_UNDET, "inf dF/dv > 0 on [0,T], but the derivative criterion (F absolutely continuous "
                                  f"in v) or the reduction to [0, T] (T-periodicity) is not established: {reg.evidence}",
                          constants=p.constants)
        parts.append((i, p))
    lowers = [p.constants.get("mu_hat_lower", -INF) for _, p in parts]
    uppers = [p.constants.get("mu_hat_upper", INF) for _, p in parts]
    consts = {"mu_hat_lower": min(lowers), "mu_hat_upper": min(uppers)}
    mu = sp.Symbol(r"\hat\mu")
    return _combine_laws("hyp:A4", Method.CERTIFIED, parts, scope=scope, tolerance=tol, constants=consts,
                         printed=_printed_laws(model, lambda e: sp.Ge(sp.diff(e, V), mu)),
                         holds_text=f"mu_hat >= {_fmt(min(lowers))} (certified lower bound of inf_i inf_(t,v) "
                                    f"dF_i/dv; best point value {_fmt(min(uppers))})")


def _a5_verdict(model: CrawlerModel, k_int: Interval, k_how: str) -> HypothesisVerdict:
    scope = f"model {model.name}, n = {model.n}"
    consts = {"k_lower": k_int.lo, "k_upper": k_int.hi}
    if not k_int.lo > 0:
        return HypothesisVerdict("hyp:A5", _UNDET, Method.CERTIFIED, scope, k_how, constants=consts)
    t_hi = constant_interval(model.period).hi
    for j, L in enumerate(model.rest_length_exprs):
        periodic = _is_zero(L.subs(T, T + model.period) - L, trig=True)
        try:
            enc = compile_expr(L, rewrite=False)

            def finite(b: Box, enc=enc) -> bool:
                val, fl = enc(b.t, b.v)
                return fl.defined and math.isfinite(val.lo) and math.isfinite(val.hi)

            bounded = cover(finite, [Box(Interval(0.0, t_hi), Interval(0.0))], max_boxes=2000,
                            min_t=1e-9 * t_hi, min_v=1.0, t_scale=t_hi, v_scale=1.0, use_v=False).complete
        except UnsupportedExpression:
            bounded = False
        if not (periodic and bounded):
            why = "periodicity not symbolic (the model's validation checked it on a grid)" if not periodic \
                else "boundedness on [0, T] not certified"
            return HypothesisVerdict("hyp:A5", _UNDET, Method.CERTIFIED, scope, f"L_{j + 1} = {L}: {why}",
                                     constants=consts)
    ev = (f"A_sh symmetric positive definite with lambda_min in [{_fmt(k_int.lo)}, {_fmt(k_int.hi)}] ({k_how}); "
          f"each L_i is T-periodic (symbolic) and bounded on [0, T] (interval cover)")
    return HypothesisVerdict("hyp:A5", _HOLDS, Method.CERTIFIED, scope, ev,
                             printed=sp.latex(sp.Matrix(model.rest_length_exprs).T) if model.n <= 13 else "",
                             constants=consts)


def _viscous_coefficient(F: sp.Expr) -> sp.Expr | None:
    """mu(t) when F = mu(t) v identically (eq:viscous), else None."""
    if not (_is_zero(sp.diff(F, V, 2)) and _is_zero(F.subs(V, 0))):
        return None
    return sp.diff(F, V).subs(V, 0)  # dF/dv does not depend on v here


def _viscous_part(f: _LawFacts) -> _Part:
    F = f.F
    mu = _viscous_coefficient(F)
    if mu is None:
        for t in (0.0, 0.37 * float(f.period)):
            for v in (1.0, 2.0, -1.0, 0.5):
                val, fl = compile_expr(F - V * F.subs(V, 1), rewrite=False).at(t, v)
                if fl.defined and (val.lo > 0 or val.hi < 0):
                    return _Part(_FAILS, f"F = {F} is not mu(t) v: F(t, v) - v F(t, 1) in [{_fmt(val.lo)}, "
                                         f"{_fmt(val.hi)}] != 0", {"t": t, "v": v})
        return _Part(_UNDET, f"F = {F} is not symbolically mu(t) v, and no certified deviation was found")
    m = f._minimize(compile_expr(mu))
    consts = {"mu_min_lower": m.lower, "mu_min_upper": m.upper, "constant": not mu.has(T)}
    top = f._minimize(compile_expr(-mu))
    consts["mu_max_upper"] = -top.lower
    if not math.isfinite(-top.lower):
        return _Part(_UNDET, f"mu(t) = {mu} not certified bounded", constants=consts)
    if m.upper < 0:
        return _Part(_FAILS, f"mu(t) = {mu} < 0 at t = {_fmt(m.argmin[0])}", {"t": m.argmin[0], "v": 1.0,
                     "mu": m.upper}, consts)
    if m.lower >= 0 or _is_zero(mu - sp.Abs(mu)):
        return _Part(_HOLDS, f"mu(t) = {mu} in [{_fmt(max(m.lower, 0.0))}, {_fmt(-top.lower)}]", constants=consts)
    if f.periodicity.status is not _HOLDS:
        return _Part(f.periodicity.status, f.periodicity.evidence, f.periodicity.witness, consts)
    try:
        mn = sp.minimum(mu, T, sp.Interval(0, f.period))
        if mn.is_real and mn.is_nonnegative:
            return _Part(_HOLDS, f"mu(t) = {mu} has minimum {mn} >= 0 (sympy) on [0, T]", constants=consts)
    except (NotImplementedError, ValueError, TypeError):
        pass
    return _Part(_UNDET, f"mu(t) = {mu}: min in [{_fmt(m.lower)}, {_fmt(m.upper)}], sign not decided", constants=consts)


def _viscous_verdict(model, per_law, scope, tol) -> HypothesisVerdict:
    parts = [(i, _and(_viscous_part(f), f.periodicity)) for i, f in per_law]
    constant = all(_viscous_coefficient(f.F) is not None and not f.F.has(T) for _, f in per_law)
    return _combine_laws("eq:viscous", Method.CERTIFIED, parts, scope=scope, tolerance=tol,
                         constants={"constant_coefficients": constant},
                         printed=_printed_laws(model, lambda e: sp.Eq(sp.diff(e, V, 2), 0)))


def _a6_verdicts(model, per_law, k_int: Interval, scope, tol) -> list[HypothesisVerdict]:
    n = model.n
    k_lo, k_hi = k_int.lo, k_int.hi
    thresholds = {}
    k_sym = sp.Symbol("k")
    for label, denom in (("printed", n - 1), ("corrected", n)):
        # cos left unevaluated: sympy would expand cos(pi/60) into nested radicals
        cos = sp.cos(sp.pi / denom, evaluate=False)
        c = constant_interval(4 * (1 - cos))
        thresholds[label] = (Interval(k_lo, k_hi) * c, 4 * k_sym * (1 - cos))
    consts = {"k_lower": k_lo, "k_upper": k_hi,
              "threshold_printed": [thresholds["printed"][0].lo, thresholds["printed"][0].hi],
              "threshold_corrected": [thresholds["corrected"][0].lo, thresholds["corrected"][0].hi]}
    # equal masses and equal laws (exact), then C_f
    pre: _Part | None = None
    for i in range(1, n):
        if not _is_zero(model.masses[i] - model.masses[0]):
            pre = _Part(_FAILS, f"m_{i + 1} = {model.masses[i]} != m_1 = {model.masses[0]}",
                        {"block": i + 1, "t": 0.0, "v": 0.0, "masses": [float(model.masses[0]), float(model.masses[i])]})
            break
    if pre is None:
        F1 = model.friction[0].expr
        for i in range(1, n):
            d = model.friction[i].expr - F1
            if not _is_zero(d):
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
            elif c.status is _UNDET:
                p = c
            elif cf_up < thr.lo:
                p = _Part(_HOLDS, f"equal masses and laws; C_f <= {_fmt(cf_up)} < {_fmt(thr.lo)} <= {thr_tex} "
                                  f"({label} threshold, k = lambda_min(A_sh) in [{_fmt(k_lo)}, {_fmt(k_hi)}])")
            elif cf_lo >= thr.hi:
                t0, v0 = c.constants["argmax"]
                p = _Part(_FAILS, f"C_f >= {_fmt(cf_lo)} >= {_fmt(thr.hi)} >= {thr_tex} ({label} threshold)",
                          {"t": t0, "v": v0, "|df/dv|": cf_lo})
            else:
                p = _Part(_UNDET, f"C_f in [{_fmt(cf_lo)}, {_fmt(cf_up)}] overlaps the {label} threshold "
                                  f"[{_fmt(thr.lo)}, {_fmt(thr.hi)}]")
        out.append(HypothesisVerdict(hid, p.status, Method.CERTIFIED, scope + f" ({label} (A6))", p.evidence, tol,
                                     printed, p.witness, consts | p.constants))
    return out


def _law_difference(i: int, d: sp.Expr, period: float) -> _Part:
    d = sp.simplify(d) if sp.count_ops(d) <= SIMPLIFY_MAX_OPS else d  # for the message only
    try:
        enc = compile_expr(d, rewrite=False)
        for t in np.linspace(0.0, period, 9):
            for v in (1.0, -1.0, 0.5, 2.0, 10.0):
                val, fl = enc.at(float(t), v)
                if fl.defined and (val.lo > 0 or val.hi < 0):
                    return _Part(_FAILS, f"F_{i + 1} - F_1 = {d} != 0", {"block": i + 1, "t": float(t), "v": v,
                                                                           "difference": [val.lo, val.hi]})
    except UnsupportedExpression:
        pass
    return _Part(_UNDET, f"F_{i + 1} - F_1 = {d} does not simplify to 0 and no certified difference was found")


# ---------------------------------------------------------------------- which results apply

_THEOREMS: tuple[tuple[str, tuple[str, ...], str], ...] = (
    ("th:glob_existence", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A5", "hyp:Dfric"),
     "solutions exist for all t >= 0"),
    ("th:contrazione", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5"),
     "any two solutions, one with bounded velocity, converge to each other in shape and velocity"),
    ("th:Massera_red", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5"),
     "if one solution is bounded, a T-periodic solution of the reduced system attracts all solutions"),
    ("cor:Massera_loc", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5"),
     "if one solution is bounded in shape and velocity, a unique globally attracting relative-periodic gait"),
    ("cor:contrazione_lip", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5", "global Lipschitz"),
     "any two solutions converge to each other in shape and velocity"),
    ("th:attractor_viscous", ("hyp:A4", "hyp:A5", "eq:viscous"),
     "a unique globally attracting relative-periodic gait, reached exponentially fast"),
    ("th:attractor_stiff", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5", "(A6)"),
     "a unique globally attracting relative-periodic gait"),
    ("lemma:stiff_dissip", ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5", "(A6)"),
     "a compact set that every solution of the reduced system enters and stays in"),
    ("prop:incomp", ("hyp:A4", "hyp:A5", "eq:viscous", "constant coefficients"),
     "zero geometric phase: the limit gait does not advance, (x(t) - x(0))/t -> 0"),
)


def _global_lipschitz(model: CrawlerModel) -> Status:
    """All F_i globally Lipschitz in v uniformly in t (cor:contrazione_lip takes C_F = the largest C_f)."""
    statuses = []
    for law in dict.fromkeys(l.expr for l in model.friction):
        f = _LawFacts(FrictionLaw(law), model.period)
        statuses.append(f.lipschitz_sup.status)
    if _FAILS in statuses:
        return _FAILS
    return _HOLDS if all(s is _HOLDS for s in statuses) else _UNDET


def applicable_theorems(model: CrawlerModel, report: HypothesesReport) -> list[dict[str, Any]]:
    """Which results of the paper apply to ``model``, from the verdicts, and what each predicts.

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
    th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.

    Each entry: ``id``, ``applies`` ("yes", "no", "undetermined"), ``needs``, ``missing`` (the
    hypotheses that fail or are undetermined), ``predicts``, and for the stiff-body results
    ``a6`` = "printed", "corrected" (which (A6) holds; the corrected one is the stronger).
    """
    extra: dict[str, Status] = {"global Lipschitz": _global_lipschitz(model)}
    a6p, a6c = report.status("hyp:stiffbody"), report.status("hyp:stiffbody/corrected")
    # the proof needs the corrected (A6); the printed one is weaker for n >= 3 and for n = 2
    extra["(A6)"] = a6c
    visc = report["eq:viscous"]
    extra["constant coefficients"] = _HOLDS if visc.status is _HOLDS and visc.constants.get("constant_coefficients") \
        else (_FAILS if visc.status is _HOLDS or visc.status is _FAILS else _UNDET)
    out = []
    for tid, needs, predicts in _THEOREMS:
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
        if "(A6)" in needs:
            entry["a6"] = {"printed": a6p.value, "corrected": a6c.value}
            if a6p is _HOLDS and a6c is not _HOLDS:
                entry["note"] = ("the printed (A6) holds but the corrected one does not: the proof of "
                                 "lemma:stiff_dissip does not cover this model")
        out.append(entry)
    return out
