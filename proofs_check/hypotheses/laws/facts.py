"""Per-friction-law analysis: :class:`LawFacts`, which of (A1)-(A4), (A4*) one law F_i satisfies, and its C_f.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:stiffbody.
"""

from __future__ import annotations

import math
import time
from functools import cached_property
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.certified.interval import (
    INF,
    Box,
    Cover,
    Enclosure,
    Interval,
    Minimum,
    UnsupportedExpression,
    compile_expr,
    constant_interval,
    cover,
    domain_boxes,
    minimize,
)
from proofs_check.friction import FrictionLaw
from proofs_check.hypotheses.budget import BudgetSpent, small_enough, sympy_call
from proofs_check.hypotheses.laws.base import (
    _FAILS,
    _HOLDS,
    _UNDET,
    BNB_TOL,
    CHECK_SECONDS,
    COVER_BOXES,
    MAX_BOXES,
    MIN_WIDTH,
    PROBE_TIMES,
    SAMPLE_T,
    SAMPLE_V,
    STRUCTURAL_TEXT,
    TAIL_R,
    WITNESS_MU,
    LawFinding,
    _defined_on,
    _quiet,
    _strip_delta,
    box_budget,
    budget_limit,
    fmt,
    is_zero,
    periodicity_probe_times,
    real_or_none,
    simplified,
    structurally_lipschitz,
)
from proofs_check.symbols import T, V


class LawFacts:
    """Everything the checks compute about one friction law F_i(t, v) of period T, each piece once.

    Each hypothesis is a cached property returning a :class:`LawFinding`: ``periodicity`` and
    ``continuity`` (hyp:A1), ``local_lipschitz`` (hyp:A2), ``zero_at_rest`` (hyp:A3),
    ``monotonicity`` (hyp:A4, mu_hat), ``dissipative`` (hyp:Dfric, (A4*)) and ``lipschitz_sup``
    (C_f of hyp:stiffbody). ``F`` is the law, ``D`` its a.e. derivative dF/dv, ``F_enc`` and
    ``D_enc`` their interval enclosures; ``t_hi`` a float >= T.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:stiffbody.
    """

    def __init__(self, law: FrictionLaw, period: sp.Expr) -> None:
        self.law = law
        self.F = law.expr
        self.period = sp.sympify(period)
        self.t_hi = constant_interval(self.period).hi  # [0, t_hi] contains [0, T] for the exact T
        self.has_t = self.F.has(T)

    # ------------------------------------------------------------------ shared pieces
    @cached_property
    def D(self) -> sp.Expr:
        """dF/dv almost everywhere (DiracDelta terms of sign jumps dropped)."""
        return _strip_delta(sp.diff(self.F, V))

    @cached_property
    def F_enc(self) -> Enclosure:
        """The interval enclosure of F on boxes (t, v)."""
        return compile_expr(self.F)

    @cached_property
    def D_enc(self) -> Enclosure:
        """The interval enclosure of dF/dv on boxes (t, v)."""
        return compile_expr(self.D)

    def _boxes(self, expr: sp.Expr, tails: bool = True) -> list[Box]:
        """Boxes covering [0, T] x R, collapsed to a point in t or v where ``expr`` does not depend on it."""
        return domain_boxes(self.t_hi if expr.has(T) else 0.0, TAIL_R, tails=tails and expr.has(V)) \
            if expr.has(V) else [Box(Interval(0.0, self.t_hi if expr.has(T) else 0.0), Interval(0.0))]

    def _cover(self, ok, expr: sp.Expr) -> Cover:
        return cover(ok, self._boxes(expr), max_boxes=box_budget(COVER_BOXES, expr),
                     min_t=MIN_WIDTH * max(self.t_hi, 1.0), min_v=MIN_WIDTH, t_scale=max(self.t_hi, 1e-300),
                     v_scale=2 * TAIL_R, use_t=expr.has(T), use_v=expr.has(V),
                     deadline=time.monotonic() + CHECK_SECONDS)

    def infimum(self, enc: Enclosure, tol: float = BNB_TOL) -> Minimum:
        """A certified enclosure of inf ``enc`` over [0, T] x R (tails included): branch and bound."""
        e = enc.expr
        return minimize(enc, self._boxes(e), tol=tol, max_boxes=box_budget(MAX_BOXES, e),
                        min_t=MIN_WIDTH * max(self.t_hi, 1.0), min_v=MIN_WIDTH, use_t=e.has(T), use_v=e.has(V),
                        deadline=time.monotonic() + CHECK_SECONDS)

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
    def periodicity(self) -> LawFinding:
        """F(t + T, v) = F(t, v): symbolically, else a certified non-zero difference, else undetermined.

        Paper: hyp:A1.
        """
        diff = self.F.subs(T, T + self.period) - self.F
        if not self.has_t or is_zero(diff, trig=True):
            return LawFinding(_HOLDS, "F(t+T, v) - F(t, v) simplifies to 0")
        try:
            enc = compile_expr(diff, rewrite=False)
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"sympy cannot simplify F(t+T, v) - F(t, v) and {exc} has no interval form")
        for t in periodicity_probe_times(float(self.period)):
            for v in (1.0, -1.0, 0.5, 3.0):
                val, fl = enc.at(float(t), v)
                if fl.defined and (val.lo > 0 or val.hi < 0):
                    return LawFinding(_FAILS, f"F(t+T, v) - F(t, v) in [{fmt(val.lo)}, {fmt(val.hi)}] != 0",
                                      {"t": float(t), "v": v, "difference": [val.lo, val.hi]})
        return LawFinding(_UNDET, "sympy cannot simplify F(t+T, v) - F(t, v) to 0 and no certified non-zero value was "
                                  f"found at {PROBE_TIMES} x 4 points")

    @cached_property
    def continuity(self) -> LawFinding:
        """F defined, finite and continuous in v on [0, T] x R (interval cover, then the sign jumps).

        Paper: hyp:A1.
        """
        try:
            enc = self.F_enc
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"no interval form for {exc}")

        defined = _defined_on(enc)
        cov = self._cover(defined, self.F)
        if not cov.complete:
            undefined = self._undefined_point(cov.unresolved)
            if undefined is not None:
                return undefined
            if structurally_lipschitz(self.F):
                return LawFinding(_HOLDS, STRUCTURAL_TEXT + " (floating-point enclosures overflow on some boxes, "
                                  "so the interval cover was not used)")
            b = cov.unresolved[0]
            return LawFinding(_UNDET, f"F could not be certified defined and finite on the box {b.as_dict()}")
        return self._sign_jumps()

    def _undefined_point(self, boxes) -> LawFinding | None:
        """A point of one of ``boxes`` where F is not defined as a real number (a certified failure of hyp:A1).

        Candidates: v = 0 and the box centres, snapped to simple rationals, evaluated exactly by sympy
        (a division by zero gives zoo, a root or log of a negative a non-real value); a point where
        the interval enclosure of F is certainly non-finite also counts.
        """
        seen = set()
        for b in list(boxes)[:8]:
            for v in ((0.0,) if b.v.contains(0.0) else ()) + (b.v.mid, b.v.lo, b.v.hi):
                if not math.isfinite(v):
                    continue
                t0, v0 = sp.Rational(b.t.mid).limit_denominator(10**6), sp.Rational(v).limit_denominator(10**6)
                if (t0, v0) in seen:
                    continue
                seen.add((t0, v0))
                try:
                    val = sympy_call(lambda: self.F.subs({T: t0, V: v0}), size_of=self.F)
                except BudgetSpent:
                    continue
                val = simplified(val)
                undefined = val.has(sp.zoo, sp.nan, sp.oo, -sp.oo)
                real = None if undefined else real_or_none(val)  # None: not decided here, next point
                if undefined or real is False:
                    why = "a division by zero" if val.has(sp.zoo) else \
                        ("a non-real value" if real is False else "not a real number")
                    return LawFinding(_FAILS, f"F is not defined at (t, v) = ({t0}, {v0}): F = {val} ({why})",
                                      {"t": float(t0), "v": float(v0)})
        return None

    def _sign_jumps(self) -> LawFinding:
        """Continuity across the zero sets of the arguments of sign/Heaviside, symbolically."""
        for s in sorted(self.F.atoms(sp.sign, sp.Heaviside), key=sp.default_sort_key):
            g = s.args[0]
            if not g.has(V):
                continue  # a jump in t only: allowed by Caratheodory (measurable in t)
            if g.has(sp.sign, sp.Heaviside):
                return LawFinding(_UNDET, f"nested discontinuous function {s}: continuity not decided")
            S = sp.Dummy("S")
            FS = self.F.xreplace({s: S})
            values = (1, -1, 0) if s.func is sp.sign else (1, 0, sp.Rational(1, 2))
            try:
                roots = sympy_call(sp.solveset, g, V, sp.S.Reals)
            except (BudgetSpent, NotImplementedError, ValueError, TypeError):
                roots = None
            if not isinstance(roots, sp.FiniteSet):
                return LawFinding(_UNDET, f"the zero set of {g} in v is not a finite set sympy can list: continuity of "
                                          f"{s} not decided")
            for r in roots:
                jumps = [(FS.subs(S, values[0]) - FS.subs(S, w)).subs(V, r) for w in values[1:]]
                if all(is_zero(j) for j in jumps):
                    continue
                jumps = [simplified(j) for j in jumps]
                jump = jumps[0] if jumps[0] != 0 else jumps[1]
                try:
                    wit = self._nonzero_in_t(jump)
                except UnsupportedExpression:
                    wit = None
                if wit is not None:
                    t0, enc_val = wit
                    return LawFinding(_FAILS, f"{s} jumps at v = {r}: F(t, {r}+) - F(t, {r}-) = {jump} != 0",
                                      {"t": t0, "v": float(sp.N(r.subs(T, t0))), "jump": enc_val})
                return LawFinding(_UNDET, f"jump {jump} of F across {g} = 0 not certified non-zero")
        return LawFinding(_HOLDS, "F is certified defined and finite on every box of [0,T] x R (interval cover) and "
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
    def local_lipschitz(self) -> LawFinding:
        """F locally Lipschitz in v uniformly in t: dF/dv certified bounded on every bounded box.

        Paper: hyp:A2.
        """
        cont = self.continuity
        if cont.status is _FAILS:
            return LawFinding(_FAILS, "F is not continuous in v, so not Lipschitz on a compact containing the jump: "
                              + cont.evidence, cont.witness)
        try:
            enc = self.D_enc
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"no interval form for dF/dv: {exc}")

        defined = _defined_on(enc)
        cov = self._cover(defined, self.D)
        if cov.complete:
            if cont.status is _HOLDS:
                return LawFinding(_HOLDS, "the a.e. derivative dF/dv is certified defined, hence bounded, on every "
                                          "bounded box of [0,T] x R (interval cover), and F is continuous")
            return LawFinding(_UNDET,
                              "dF/dv is locally bounded but the continuity of F is undetermined: " + cont.evidence)
        if cont.status is _HOLDS and structurally_lipschitz(self.F):
            return LawFinding(_HOLDS, STRUCTURAL_TEXT + " (the interval cover of dF/dv was not complete)")
        b = cov.unresolved[0]
        t0 = sp.Rational(b.t.mid)
        v0 = sp.Integer(0) if b.v.contains(0.0) else sp.Rational(b.v.mid)
        q = (self.F.subs(T, t0) - self.F.subs({T: t0, V: v0})) / (V - v0)
        for side in ("+", "-"):
            lim = budget_limit(sp.Abs(q), V, v0, side)
            if lim == sp.oo:
                return LawFinding(_FAILS, f"|F(t,v) - F(t,{v0})| / |v - {v0}| -> oo as v -> {v0}{side} at t = {t0} "
                                          "(sympy limit): no Lipschitz constant on a compact containing it",
                                  {"t": float(t0), "v": float(v0)})
        return LawFinding(_UNDET, f"dF/dv could not be bounded on the box {b.as_dict()}")

    # ------------------------------------------------------------------ hyp:A3
    @cached_property
    def zero_at_rest(self) -> LawFinding:
        """F(t, 0) = 0: symbolically, else a certified non-zero value.

        Paper: hyp:A3.
        """
        f0 = self.F.subs(V, 0)
        if is_zero(f0):
            return LawFinding(_HOLDS, "F(t, 0) simplifies to 0")
        if f0.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or real_or_none(f0) is False:
            return LawFinding(_FAILS, f"F(t, 0) = {f0} is undefined, not 0", {"t": 0.0, "v": 0.0})
        try:
            wit = self._nonzero_in_t(f0)
        except UnsupportedExpression:
            wit = None
        if wit is not None:
            return LawFinding(_FAILS, f"F(t, 0) = {f0} is certified non-zero", {"t": wit[0], "v": 0.0, "F": wit[1]})
        return LawFinding(_UNDET, f"F(t, 0) = {f0} neither simplifies to 0 nor is certified non-zero")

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
    def monotonicity(self) -> LawFinding:
        """Strong monotonicity: a certified enclosure of mu_hat = inf dF/dv, a certified pair when it fails.

        Constants ``mu_hat_lower`` (certified), ``mu_hat_upper`` (a certified point value), ``argmin``,
        ``boxes``.

        Paper: hyp:A4.
        """
        try:
            enc = self.D_enc
            _ = self.F_enc
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"no interval form: {exc}")
        # 1. sampling, only to find a decreasing stretch quickly; the witness is then certified
        ts, vs, vals = self._samples(self.D)
        finite = np.where(np.isfinite(vals), vals, np.inf)
        k, j = np.unravel_index(int(np.argmin(finite)), finite.shape)
        if finite[k, j] < 0:
            # the witness nearest v = 0 among the decreasing samples (the most telling one), then the minimum
            neg_k, neg_j = np.nonzero(finite < 0)
            near = int(np.argmin(np.abs(vs[neg_j])))
            for kk, jj in dict.fromkeys(((int(neg_k[near]), int(neg_j[near])), (int(k), int(j)))):
                wit = self._pair_witness(float(ts[kk]), float(vs[jj]), 0.0)
                if wit is not None:
                    return self._fails_decreasing(wit)
        # 2. certified branch and bound for inf dF/dv
        m = self.infimum(enc)
        consts = {"mu_hat_lower": m.lower, "mu_hat_upper": m.upper, "argmin": list(m.argmin), "boxes": m.boxes}
        if m.upper > 0 and m.lower <= 0 < m.upper and m.converged is False:
            m2 = self.infimum(enc, tol=max(m.upper / 2, 1e-12))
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
            return LawFinding(_HOLDS, f"certified inf dF/dv >= {fmt(lower)} over [0,T] x R (best point value "
                                      f"{fmt(m.upper)}; {m.boxes} boxes, tails |v| > {TAIL_R:g} in extended "
                                      "interval arithmetic)", constants=consts)
        # 3. inf dF/dv <= 0 without a negative value: a limit at infinity or an exact zero
        asym = self._limit_at_infinity()
        if asym is not None:
            side, lim = asym
            wit = self._small_slope_witness(1 if side == "+" else -1)
            if wit is not None:
                return LawFinding(_FAILS, f"dF/dv -> {lim} as v -> {side}oo (sympy limit), so for every mu > 0 some v has "
                                          f"dF/dv < mu; certified pair for mu = {WITNESS_MU:g} given",
                                  wit, consts | {"limit_at_infinity": str(lim)})
        exact = self._exact_nonpositive(m.argmin)
        if exact is not None:
            return LawFinding(_FAILS, f"dF/dv = {exact[2]} <= 0 exactly at (t, v) = ({exact[0]}, {exact[1]}) where "
                                      "dF/dv is continuous: for every mu > 0, dF/dv < mu on a neighbourhood",
                              {"t": float(exact[0]), "v": float(exact[1]), "dF/dv": str(exact[2])}, consts)
        why = "boxes where dF/dv is not certified defined" if m.undefined else \
            f"certified enclosure of inf dF/dv is [{fmt(m.lower)}, {fmt(m.upper)}]"
        return LawFinding(_UNDET, f"{why}: cannot decide whether inf dF/dv > 0 (for mu > {fmt(m.upper)} (A4) fails)",
                          constants=consts)

    def _fails_decreasing(self, wit: dict[str, Any], consts: dict[str, Any] | None = None) -> LawFinding:
        return LawFinding(_FAILS, f"F(t, .) decreases at t = {fmt(wit['t'])} between v = {fmt(wit['v'])} and "
                                  f"w = {fmt(wit['w'])}: <F(t,v) - F(t,w), v - w> < 0 <= mu |v - w|^2 for every mu",
                          wit, consts or {})

    def _limit_at_infinity(self) -> tuple[str, sp.Expr] | None:
        for side, target in (("+", sp.oo), ("-", -sp.oo)):
            lim = budget_limit(self.D, V, target)
            if lim is None or lim.free_symbols or lim.has(sp.AccumBounds):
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
                if not small_enough(self.D):
                    return None
                if any(a.args[0].subs({T: ts, V: vs}) == 0 for a in self.D.atoms(sp.sign, sp.Heaviside)):
                    continue  # dF/dv jumps there: a single value says nothing about a.e.
                try:
                    val = sympy_call(lambda: self.D.subs({T: ts, V: vs}), size_of=self.D)
                except BudgetSpent:
                    return None
                val = simplified(val)
                if val.is_real and val.is_nonpositive:
                    return ts, vs, val
        return None

    # ------------------------------------------------------------------ hyp:Dfric
    @cached_property
    def dissipative(self) -> LawFinding:
        """v F(t, v) >= 0 on [0, T] x R (interval cover), a certified negative value when it fails.

        Paper: hyp:Dfric.
        """
        try:
            fenc = self.F_enc
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"no interval form: {exc}")
        mean_value = self.zero_at_rest.status is _HOLDS and self.local_lipschitz.status is _HOLDS
        try:
            denc = self.D_enc if mean_value else None
        except UnsupportedExpression:
            denc = None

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
                return LawFinding(_FAILS, f"v F(t, v) in [{fmt(prod.lo)}, {fmt(prod.hi)}] < 0",
                                  {"t": float(ts[k]), "v": float(vs[j]), "vF": [prod.lo, prod.hi]})
        cov = self._cover(ok, self.F)
        if cov.complete:
            return LawFinding(_HOLDS, f"v F(t, v) >= 0 certified on every box of [0,T] x R ({cov.boxes} boxes; sign of F "
                                      "on each side of 0, and dF/dv >= 0 between 0 and v near v = 0)")
        # a certified negative value at a point of an unresolved box (they cluster where v F < 0)
        for b in cov.unresolved:
            for v in dict.fromkeys((b.v.mid, 1.0, -1.0, 0.5 * b.v.mid)):
                if not b.v.contains(v) or v == 0:
                    continue
                val, fl = fenc.at(b.t.mid, v)
                prod = Interval(v) * val
                if fl.defined and prod.hi < 0:
                    return LawFinding(_FAILS, f"v F(t, v) in [{fmt(prod.lo)}, {fmt(prod.hi)}] < 0",
                                      {"t": b.t.mid, "v": v, "vF": [prod.lo, prod.hi]})
        b = cov.unresolved[0]
        return LawFinding(_UNDET, f"v F(t, v) >= 0 could not be certified on the box {b.as_dict()}")

    # ------------------------------------------------------------------ global Lipschitz constant
    @cached_property
    def lipschitz_sup(self) -> LawFinding:
        """C_f = ess sup |dF/dv|, the global Lipschitz constant in v.

        Constants ``C_f_upper`` (certified), ``C_f_lower`` (a certified box value), ``argmax``, ``boxes``.

        Paper: hyp:stiffbody.
        """
        if self.local_lipschitz.status is _FAILS:
            p = self.local_lipschitz
            return LawFinding(_FAILS, "not even locally Lipschitz: " + p.evidence, p.witness, {"C_f_upper": INF})
        try:
            neg = compile_expr(-sp.Abs(self.D))
        except UnsupportedExpression as exc:
            return LawFinding(_UNDET, f"no interval form: {exc}")
        unbounded = self._unbounded_slope(neg)
        if unbounded is not None:
            return unbounded
        m = self.infimum(neg)
        upper = INF if m.undefined else -m.lower
        # a certified lower bound of the ess sup: |dF/dv| on a small box around the best point
        t0, v0 = m.argmin
        h = 1e-9 * max(1.0, abs(v0))
        val, fl = neg(Interval(t0), Interval(v0 - h, v0 + h))
        lower = -val.hi if fl.defined else 0.0
        consts = {"C_f_upper": upper, "C_f_lower": lower, "argmax": [t0, v0], "boxes": m.boxes}
        if math.isfinite(upper):
            return LawFinding(_HOLDS, f"certified C_f = sup |dF/dv| in [{fmt(lower)}, {fmt(upper)}]", constants=consts)
        # a better certified lower bound of the ess sup: |dF/dv| on small boxes around v = +-2^e
        for e in range(0, 64, 3):
            for v in (2.0 ** e, -(2.0 ** e)):
                h = 1e-9 * abs(v)
                val, fl = neg(Interval(0.0), Interval(v - h, v + h))
                if fl.defined and -val.hi > consts["C_f_lower"]:
                    consts.update(C_f_lower=-val.hi, argmax=[0.0, v])
        return LawFinding(_UNDET, "sup |dF/dv| could not be bounded (unbounded enclosure on a tail box); certified "
                                  f"C_f >= {fmt(consts['C_f_lower'])}", constants=consts)

    def _unbounded_slope(self, neg: Enclosure) -> LawFinding | None:
        """|dF/dv| -> oo as v -> +-oo (sympy limit, with t free): no global Lipschitz constant."""
        for target, v in ((sp.oo, 1e6), (-sp.oo, -1e6)):
            lim = budget_limit(sp.Abs(self.D), V, target)
            if lim == sp.oo:
                val, fl = neg(Interval(0.0), Interval(v * (1 - 1e-9), v * (1 + 1e-9)))
                return LawFinding(_FAILS, f"|dF/dv| -> oo as v -> {target} (sympy limit): no global Lipschitz constant",
                                  {"t": 0.0, "v": v, "|dF/dv| >=": -val.hi, "limit": f"v -> {target}"},
                                  {"C_f_upper": INF, "C_f_lower": -val.hi})
        return None
