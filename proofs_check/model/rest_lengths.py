"""The load-time checks of hyp:A5 on a model's rest lengths: L T-periodic and bounded (L in L^infinity).

Periodicity by the first method that decides: the frequency test, sympy (within the
PERIODIC_SYMBOLIC_* budget), a grid of PERIODICITY_GRID points; families of generated per-link lists
are decided once per family. Boundedness: structural (no tan, log, negative or fractional power), else
each possible pole is looked for on POLE_GRID points. Each check returns how it decided, or raises a
ModelError naming the field.

Paper: hyp:A5.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from proofs_check.errors import ModelError
from proofs_check.expressions import ExpressionFamily
from proofs_check.symbols import I_SYM, T

#: points of the grid on which periodicity is checked when sympy cannot decide it (a refuter only: a grid
#: without a counterexample does not show periodicity, t sin(16 pi t) vanishes on every t = j/16)
PERIODICITY_GRID = 97
#: how a model's validation says that L(t + T) = L(t) was not shown (certify refuses such a model, cycle
#: and model say so: proofs_check.certificate, proofs_check.prediction.scope)
PERIODICITY_NOT_SHOWN = "not shown"
#: tolerance of that grid check, relative to the size of the function (double rounding of trig
#: functions of arguments up to ~1e3 is ~1e-13; a real aperiodicity is many orders larger)
PERIODICITY_RTOL = 1e-9
#: the budget of sympy's periodicity decision (expand, then simplify): larger expressions go to the
#: frequency test and the grid. simplify of (sin t + cos t)**100 or of ten nested sin does not finish
#: in minutes; every rest length in models/ and in the tests is well inside these limits
#: - tree nodes
PERIODIC_SYMBOLIC_MAX_NODES = 150
#: - integer power of a non-atomic base (expand makes O(p^k) terms of a k-term base to the power p)
PERIODIC_SYMBOLIC_MAX_POWER = 8
#: - nesting of functions (simplify tries rewrites at every level: exponential in the depth)
PERIODIC_SYMBOLIC_MAX_NESTING = 3
#: points per period on which a possible pole (tan, a negative power, log) of a rest length is
#: looked for: a sign change or a zero of the denominator between two points is a pole
POLE_GRID = 1025
#: |denominator| below this fraction of its largest value on the grid counts as a zero (a double
#: zero such as sin(2 pi t)**2 touches 0 without changing sign; rounding gives ~1e-32 there)
POLE_RTOL = 1e-12
#: links of a rest-length template evaluated at once (memory: chunk x grid doubles, ~8 MB)
TEMPLATE_CHUNK = 1024


def _check_periodic(expr: sp.Expr, period: sp.Expr, per: float, where: str, index: bool = False,
                    n_links: int = 3) -> str:
    """Raise unless L is T-periodic and bounded (hyp:A5); return how that was decided.

    Periodicity, by the first method that decides: the frequency test (every ``t`` sits in a sin,
    cos or tan whose argument is a t + b with a T an integer multiple of the function's period:
    sufficient, and linear in the size), sympy (``expand``, then ``simplify``, only within the
    PERIODIC_SYMBOLIC_* budget), and a grid of PERIODICITY_GRID points. A template in the link index
    ``i`` is evaluated on EVERY link i = 1..n-1 (vectorised), so a division by zero at one link is
    found. Boundedness: see :func:`_check_bounded`.

    Paper: hyp:A5 (L T-periodic, L in L^infinity).
    """
    expr = sp.sympify(expr)
    how = "frequency test" if _periodic_by_frequencies(expr, period) else None
    if how is None and _within_symbolic_budget(expr):
        diff = expr.subs(T, T + period) - expr
        # expand first: it distributes 2 pi (t + T)/T inside cos/sin, whose auto-evaluation then drops
        # whole periods; that decides trigonometric polynomials in well under a millisecond
        expanded = sp.expand(diff)
        if expanded == 0:
            how = "sympy"
        elif expanded.is_Number:
            # decided symbolically: L(t + T) - L(t) is a nonzero constant (e.g. a drift c t)
            raise ModelError(f"{where} = {expr} is not T-periodic with T = {period}: L(t+T) - L(t) = {expanded} "
                             "(decided by sympy) (hyp:A5)")
        else:
            try:
                if sp.simplify(sp.expand_trig(diff)) == 0 or sp.simplify(diff) == 0:
                    how = "sympy"
            except Exception:  # noqa: BLE001 - sympy may fail to simplify exotic input; the grid decides then
                pass
    links = np.arange(1, n_links + 1, dtype=float) if index else None
    parts = _singular_parts(expr)
    if how is None or parts:
        # without tan, log or negative/fractional powers L is finite and real everywhere (and on every
        # link); otherwise it is evaluated, which finds a division by zero at one link of a template
        _grid_check(expr, per, where, links, periodic_known=how is not None, period=period)
    bounded = _check_bounded(expr, per, where, links, parts)
    periodic = how or f"{PERIODICITY_NOT_SHOWN} (no counterexample on a grid of {PERIODICITY_GRID} times)"
    return f"T-periodic: {periodic}{' (every link)' if index else ''}; bounded: {bounded}"


def _periodic_by_frequencies(expr: sp.Expr, period: sp.Expr) -> bool:
    """True when every occurrence of t is inside sin/cos/tan(a t + b) with a T / (2 pi) (pi for tan)
    an integer: then expr(t + T) = expr(t) whatever surrounds those functions (a sufficient test). A trig
    function of an argument that is not linear in t is T-periodic where its argument is (looked at inside)."""
    if T not in expr.free_symbols:
        return True
    stack = [expr]
    while stack:
        node = stack.pop()
        if T not in node.free_symbols:
            continue
        if isinstance(node, (sp.sin, sp.cos, sp.tan)):
            arg = node.args[0]
            a = sp.diff(arg, T)
            if T in a.free_symbols:
                # not a t + b: sin(g(t)) is T-periodic where g is, so the test goes on inside g
                stack.append(arg)
                continue
            base = sp.pi if isinstance(node, sp.tan) else 2 * sp.pi
            if (a * period / base).is_integer is not True:
                return False
            continue
        if node == T or not node.args:
            return False
        stack.extend(node.args)
    return True


def _check_periodic_family(fam: ExpressionFamily, period: sp.Expr, per: float) -> dict[int, str]:
    """:func:`_check_periodic` for every member of a family of rest lengths, mostly at once.

    The frequency test runs on the template: each frequency a(p) of t (inside sin, cos, tan) gives
    q(p) = a T / (2 pi) (pi for tan), decided EXACTLY (sympy, exact literals) once per distinct value
    of the literals q depends on; a template without tan, log or non-integer/negative powers has no
    pole, and the members are evaluated on the grid of PERIODICITY_GRID points (one vectorised call)
    to see that they are finite. Members not settled so (t outside a trig function, a possible pole,
    a frequency that is not a multiple) are checked one by one by :func:`_check_periodic`, whose
    errors name them. Returns how each member was decided.

    Paper: hyp:A5.
    """
    n_mem = len(fam.members)
    settled = np.ones(n_mem, dtype=bool)
    if _singular_parts(fam.template):
        settled[:] = False
    freqs = []
    for node in sp.preorder_traversal(fam.template):
        if isinstance(node, (sp.sin, sp.cos, sp.tan)) and T in node.free_symbols:
            a = sp.diff(node.args[0], T)
            if T in a.free_symbols:
                settled[:] = False
                break
            freqs.append(a * period / (sp.pi if isinstance(node, sp.tan) else 2 * sp.pi))
    if not _t_only_in_trig(fam.template):
        settled[:] = False
    for q in freqs if settled.any() else ():
        used = [k for k, p in enumerate(fam.params) if p in q.free_symbols]
        verdict: dict[tuple, bool] = {}
        for j in range(n_mem):
            if not settled[j]:
                continue
            key = tuple(fam.exact[j][k] for k in used)
            if key not in verdict:
                val = q.xreplace({fam.params[k]: sp.Rational(v.numerator, v.denominator) for k, v in zip(used, key)})
                verdict[key] = bool(val.is_integer)
            settled[j] = verdict[key]
    if settled.any():
        ts = np.linspace(0.0, per, PERIODICITY_GRID)
        fn = fam.numeric((T,))
        with np.errstate(all="ignore"):
            vals = np.stack([fn(t) for t in ts])
        settled &= np.all(np.isfinite(vals), axis=0)
    out = {}
    how_family = "T-periodic: frequency test (family of one template); bounded: no pole possible (structural)"
    for j, i in enumerate(fam.members.tolist()):
        if settled[j]:
            out[i] = how_family
        else:
            out[i] = _check_periodic(fam.member(j), period, per, f"rest_lengths[{i}]")
    return out


def _t_only_in_trig(expr: sp.Expr) -> bool:
    """True when every occurrence of t is inside a sin, cos or tan (the frequency test's structure)."""
    stack = [expr]
    while stack:
        node = stack.pop()
        if T not in node.free_symbols or isinstance(node, (sp.sin, sp.cos, sp.tan)):
            continue
        if node == T or not node.args:
            return False
        stack.extend(node.args)
    return True


def _within_symbolic_budget(expr: sp.Expr) -> bool:
    """True when sympy's expand/simplify may decide periodicity in bounded time (the PERIODIC_SYMBOLIC_*
    limits: tree size, integer powers of non-atomic bases, nesting of functions)."""
    nodes = 0
    stack: list[tuple[sp.Basic, int]] = [(expr, 0)]
    while stack:
        node, nesting = stack.pop()
        nodes += 1
        if nodes > PERIODIC_SYMBOLIC_MAX_NODES:
            return False
        if node.is_Pow and node.exp.is_Number and not node.base.is_Atom and abs(node.exp) > PERIODIC_SYMBOLIC_MAX_POWER:
            return False
        if isinstance(node, sp.Function):
            nesting += 1
            if nesting > PERIODIC_SYMBOLIC_MAX_NESTING:
                return False
        stack.extend((a, nesting) for a in node.args)
    return True


def _evaluate(expr: sp.Expr, ts: np.ndarray, links: np.ndarray | None) -> np.ndarray:
    """expr on the grid ts (shape (K,)), or on ts x links (shape (K, len(links))) for a template."""
    if links is None:
        fn = sp.lambdify(T, expr, modules="numpy")
        with np.errstate(all="ignore"):
            return np.broadcast_to(np.asarray(fn(ts), dtype=complex), ts.shape)
    fn = sp.lambdify((T, I_SYM), expr, modules="numpy")
    with np.errstate(all="ignore"):
        return np.broadcast_to(np.asarray(fn(ts[:, None], links[None, :]), dtype=complex), (ts.size, links.size))


def _chunks(links: np.ndarray | None):
    if links is None:
        yield None
        return
    for k in range(0, links.size, TEMPLATE_CHUNK):
        yield links[k:k + TEMPLATE_CHUNK]


def _link_text(links: np.ndarray | None, col: int) -> str:
    return "" if links is None else f" on link i = {int(links[col])}"


def _grid_check(expr: sp.Expr, per: float, where: str, links: np.ndarray | None, *, periodic_known: bool,
                period: sp.Expr) -> None:
    """Finite and real on a grid of [0, T] (every link of a template); T-periodic there unless known."""
    ts = np.linspace(0.0, per, PERIODICITY_GRID)
    for chunk in _chunks(links):
        a = _evaluate(expr, ts, chunk)
        b = None if periodic_known else _evaluate(expr, ts + per, chunk)
        for vals in (a, b):
            if vals is None:
                continue
            bad = ~np.isfinite(vals)
            if bad.any():
                k = np.argwhere(bad)[0]
                t0 = float(ts[k[0]]) + (per if vals is b else 0.0)
                raise ModelError(f"{where} = {expr} is not defined (or not finite) at t = {t0:.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: rest lengths must be "
                                 "bounded, L in L^infinity (hyp:A5)")
            if np.any(np.abs(vals.imag) > PERIODICITY_RTOL * (1.0 + np.abs(vals.real))):
                k = np.argwhere(np.abs(vals.imag) > PERIODICITY_RTOL * (1.0 + np.abs(vals.real)))[0]
                raise ModelError(f"{where} = {expr} is not real at t = {float(ts[k[0]]):.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: rest lengths are real "
                                 "lengths (hyp:A5)")
        if b is None:
            continue
        gap_all = np.abs(a - b)
        scale = 1.0 + np.max(np.abs(a), axis=0)
        rel = gap_all / scale
        if np.max(rel) > PERIODICITY_RTOL:
            k = np.unravel_index(int(np.argmax(rel)), rel.shape)
            link = _link_text(chunk, k[1]) if chunk is not None else ""
            raise ModelError(f"{where} = {expr} is not T-periodic with T = {period}: L(t+T) - L(t) = "
                             f"{float(gap_all[k]):.3g} at t = {float(ts[k[0]]):.4g}{link} (decided on a grid of "
                             f"{PERIODICITY_GRID} points) (hyp:A5)")


def _singular_parts(expr: sp.Expr) -> list[tuple[sp.Expr, str]]:
    """The subexpressions where expr can blow up or leave the reals, as (g, kind): a pole where g = 0
    (negative powers, tan via cos, log), not real where g < 0 (fractional powers, log)."""
    out = []
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.tan):
            out.append((sp.cos(node.args[0]), "pole"))
        elif isinstance(node, sp.log):
            out.append((node.args[0], "pole+real"))
        elif node.is_Pow and node.base.free_symbols:
            e = node.exp
            kind = ("pole" if e.is_negative else "") + ("" if e.is_integer else "+real")
            if kind:
                out.append((node.base, kind.lstrip("+")))
    return [(g, k) for g, k in out if g.free_symbols & {T, I_SYM}]


def _check_bounded(expr: sp.Expr, per: float, where: str, links: np.ndarray | None,
                   parts: list[tuple[sp.Expr, str]]) -> str:
    """Raise when L has a pole or leaves the reals on [0, T] (hyp:A5 asks L in L^infinity).

    Structural first: without tan, log, negative or fractional powers, L is a composition of
    functions continuous on R, hence bounded on the period. Otherwise each denominator g is
    evaluated on POLE_GRID points (every link of a template): a sign change, or |g| below
    POLE_RTOL max |g|, is a pole (a zero of a continuous g, by the intermediate value theorem).
    """
    if not parts:
        return "no pole possible (structural)"
    ts = np.linspace(0.0, per, POLE_GRID)
    for g, kind in parts:
        for chunk in _chunks(links):
            vals = _evaluate(g, ts, chunk)
            re = vals.real if vals.ndim == 2 else vals.real[:, None]
            bad_imag = np.abs(vals.imag) > 0
            bad_imag = bad_imag if bad_imag.ndim == 2 else bad_imag[:, None]
            if "real" in kind and (np.any(re < 0) or np.any(bad_imag)):
                k = np.argwhere((re < 0) | bad_imag)[0]
                raise ModelError(f"{where} = {expr} is not real at t = {float(ts[k[0]]):.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: {g} < 0 there; rest "
                                 "lengths are real (hyp:A5)")
            if "pole" not in kind:
                continue
            scale = np.max(np.abs(np.where(np.isfinite(re), re, 0.0)), axis=0)
            near = (np.abs(re) <= POLE_RTOL * scale) | ~np.isfinite(re)
            flips = np.zeros_like(near)
            flips[:-1] = np.sign(re[:-1]) * np.sign(re[1:]) < 0
            hit = near | flips
            if hit.any():
                k = np.argwhere(hit)[0]
                t0 = float(ts[k[0]]) if near[tuple(k)] else 0.5 * float(ts[k[0]] + ts[k[0] + 1])
                raise ModelError(f"{where} = {expr} is unbounded: {g} vanishes near t = {t0:.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}, a pole; rest lengths "
                                 "must be bounded, L in L^infinity (hyp:A5)")
    return f"no pole found on a grid of {POLE_GRID} points"
