"""Floating-point interval arithmetic with outward rounding, for branch and bound over boxes in (t, v).

- :mod:`.arithmetic`: the :class:`Interval` [lo, hi], outward rounding, + - *, the evaluation :class:`Flags`;
- :mod:`.elementary`: the elementary functions (exp, sin, log, powers, sign, ...) on intervals, endpoints in arb;
- :mod:`.enclosure`: sympy expressions compiled to evaluators on boxes (:func:`compile_expr` -> :class:`Enclosure`);
- :mod:`.branch_bound`: boxes in (t, v), the branch and bound :func:`minimize` and :func:`cover`.

This is the certified/ package's floating-point interval arithmetic, used for the branch and bound
of the hypotheses checks (proofs_check.hypotheses); it stands beside the Arb-based modules
(:mod:`~proofs_check.certified.arbexpr`, :mod:`~proofs_check.certified.taylor`,
:mod:`~proofs_check.certified.linear`, :mod:`~proofs_check.certified.nonlinear`,
:mod:`~proofs_check.certified.constants`), which compute in python-flint balls throughout. Float
endpoints keep the many small box evaluations of a branch and bound cheap; Arb is called only at
endpoints, for what IEEE arithmetic does not round correctly (transcendental functions, powers,
reciprocals, constants).

An :class:`Interval` is a closed set [lo, hi] of the extended reals with float endpoints. Every
operation returns an interval that contains the exact range: + - * / use IEEE arithmetic (correctly
rounded) widened outward by one ulp; the transcendental functions are evaluated at the endpoints in
python-flint's ``arb`` ball arithmetic (rigorous error bounds) and widened to the ball's lower/upper
end, so no libm rounding is trusted. Infinite endpoints are allowed (the tails |v| > R are boxes
[R, +inf]), with the convention 0 * inf = 0 of extended interval arithmetic.

:func:`compile_expr` turns a sympy expression of the whitelist grammar (proofs_check.expressions)
into an evaluator ``(t_box, v_box) -> Interval`` that also records, per evaluation, whether the
expression is certainly defined (no denominator, log or root argument meeting its boundary) and
certainly continuous (no ``sign`` of an argument that may vanish) on the box. :func:`minimize`
is a best-first branch and bound for a certified lower bound of an infimum over [t0, t1] x [v0, v1]
(v0, v1 may be infinite).

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from proofs_check.certified.interval.arithmetic import INF, Flags, Interval, NotANumber, round_down, round_up
from proofs_check.certified.interval.branch_bound import (
    POLISH_EVERY,
    V_CAP,
    Box,
    Cover,
    Minimum,
    cover,
    domain_boxes,
    minimize,
)
from proofs_check.certified.interval.enclosure import (
    Enclosure,
    Node,
    UnsupportedExpression,
    compile_expr,
    constant_interval,
    equivalent_forms,
)

__all__ = [
    "INF", "round_down", "round_up", "NotANumber", "Interval", "Flags", "UnsupportedExpression", "Node",
    "constant_interval", "Enclosure", "equivalent_forms", "compile_expr", "POLISH_EVERY", "V_CAP", "Box", "Minimum",
    "minimize", "domain_boxes", "Cover", "cover",
]
