"""The independent re-checker: verifies the witnesses ``verify`` wrote, with python-flint and without sympy.

It imports neither sympy nor any check of the engine (``tests/test_layers.py`` enforces it): it reads
plain data (``proofs_check.witnesses``' kinds) and decides each witness again, in its own way.

- ``identity``: the expression is read as a rational function over Q in its unknowns and atoms
  (python-flint ``fmpq_mpoly``) and its numerator reduced by sin^2 + cos^2 = 1, (u^(1/q))^q = u and
  I^2 = -1 (:mod:`.polynomials`). Reduced to 0: **rechecked**. Otherwise it is evaluated in ball arithmetic
  at two seeded rational points; a ball that excludes 0 **rejects** it (the engine's zero test was
  wrong); balls that contain 0 leave it **not rechecked**, with the reason.
- ``counterexample``: the expression at the recorded exact point, in ``acb`` at 256 bits: the ball must
  exclude 0 and agree with the recorded value (:mod:`.values`); otherwise **rejected**.
- ``matrix-identity``: a non-commutative polynomial in matrix names, normalised with the stated facts
  (symmetric names, annihilating pairs, commuting pairs: :mod:`.matrices`).
- ``integral``: a definite integral from its antiderivative G (G' = integrand, G(b) - G(a) = value), by
  the derivative rules on the syntax tree (:mod:`.calculus`) and the identity test above.
- ``nonnegative``: an expression >= 0 (or > 0) where its names are positive (or, listed ``nonnegative``,
  >= 0): numerator and denominator with coefficients of one sign in those unknowns, and a term free of
  the nonnegative ones in the denominator (and, for > 0, in the numerator).
- ``integer-identity`` (:mod:`.integers`), ``limit`` (:mod:`.limits`), ``sine-zero`` (:mod:`.sine_zero`): see
  those modules.
- ``sign``: an exact constant's sign, from balls at 128, 512 and 2048 bits (0: it reduces to 0).
- ``sine-zero``: sin(angle) = 0, the angle pi times an integer polynomial in integer names (:mod:`.sine_zero`).
- any other kind: **not rechecked**, with its kind (never counted as rechecked).

What it trusts: Python's parser (``ast``, used as a grammar only), python-flint's exact arithmetic and
ball arithmetic, and the three relations above.
"""

from __future__ import annotations

import ast
import json
import pathlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from proofs_check.recheck import calculus, integers, limits, matrices, polynomials, sine_zero, syntax, values
from proofs_check.recheck.syntax import Unsupported

RECHECKED = "rechecked"
REJECTED = "rejected"
NOT_RECHECKED = "not rechecked"


@dataclass(frozen=True)
class Outcome:
    """The re-checker's answer on one witness, one check or one claim: a status and why."""

    status: str
    why: str = ""

    @property
    def flag(self) -> bool | None:
        """``rechecked`` in the claims' JSON: True, False (rejected) or None (not rechecked)."""
        return {RECHECKED: True, REJECTED: False}.get(self.status)


def _fraction(text: str) -> Fraction:
    return Fraction(text)


def recheck_identity(data: Mapping[str, Any]) -> Outcome:
    tree = syntax.parse(data["expr"])
    if data.get("equals", "0") != "0":
        return Outcome(NOT_RECHECKED, f"an identity with right-hand side {data.get('equals')!r}")
    if polynomials.reduces_to_zero(tree):
        return Outcome(RECHECKED, "its numerator reduces to 0 in Q[atoms] by the trusted relations")
    unknowns = syntax.names(tree)
    shown = []
    for point in values.sample_points(unknowns, set(data.get("positive", ())), data["expr"],
                                      integer=set(data.get("integer", ()))):
        try:
            z = values.at_precision(tree, point)
        except Unsupported:
            continue
        if values.excludes_zero(z):
            shown.append(point)
    if len(shown) == 2:
        where = ", ".join(f"{k} = {v}" for k, v in list(shown[0].items())[:6])
        return Outcome(REJECTED, f"not identically 0: its value at {where} is a ball without 0")
    return Outcome(NOT_RECHECKED, "the trusted relations do not reduce it, and its values at two points "
                                  "do not refute it")


def recheck_counterexample(data: Mapping[str, Any]) -> Outcome:
    tree = syntax.parse(data["expr"])
    point: dict[str, Any] = {}
    for k, v in data["point"].items():
        try:
            point[str(k)] = _fraction(str(v))
        except ValueError:  # an exact constant (pi/4): its ball
            coordinate = syntax.parse(str(v))
            if syntax.names(coordinate):
                return Outcome(REJECTED, f"the point's coordinate {k} = {v} is not a constant")
            point[str(k)] = values.at_precision(coordinate, {})
    missing = syntax.names(tree) - set(point)
    if missing:
        return Outcome(REJECTED, f"the point gives no value to {', '.join(sorted(missing))}")
    z = values.at_precision(tree, point)
    if not values.excludes_zero(z):
        return Outcome(REJECTED, "the expression at the point is a ball that contains 0")
    if not values.matches(z, str(data["value"])):
        return Outcome(REJECTED, f"the expression at the point is {z.real.str(12)}, not the recorded {data['value']}")
    return Outcome(RECHECKED, "nonzero at the exact point, with the recorded value")


def recheck_integral(data: Mapping[str, Any]) -> Outcome:
    """int_lower^upper integrand d(variable) = value, from the recorded antiderivative G: G' - integrand and
    G(upper) - G(lower) - value must both reduce to 0 (the fundamental theorem of calculus)."""
    var = str(data["variable"])
    if not var.isidentifier():
        return Outcome(REJECTED, f"the variable {var!r} is not a name")
    f, big_g, value = (syntax.parse(data[k]) for k in ("integrand", "antiderivative", "value"))
    lower, upper = syntax.parse(data["lower"]), syntax.parse(data["upper"])
    slope = ast.BinOp(calculus.derivative(big_g, var), ast.Sub(), f)
    if not polynomials.reduces_to_zero(slope):
        return _undecided_or_rejected(slope, data, "the antiderivative's derivative is not the integrand")
    ends = ast.BinOp(ast.BinOp(calculus.substitute(big_g, var, upper), ast.Sub(),
                               calculus.substitute(big_g, var, lower)), ast.Sub(), value)
    if not polynomials.reduces_to_zero(ends):
        return _undecided_or_rejected(ends, data, "G(upper) - G(lower) is not the value")
    return Outcome(RECHECKED, "G' = integrand and G(upper) - G(lower) = value reduce to 0")


def _undecided_or_rejected(tree: ast.expr, data: Mapping[str, Any], what: str) -> Outcome:
    """An expression that should be 0 and does not reduce: rejected where balls at two points exclude 0."""
    out = recheck_identity({"expr": ast.unparse(tree), "positive": data.get("positive", ()),
                            "integer": data.get("integer", ())})
    if out.status == RECHECKED:
        return out
    return Outcome(out.status, f"{what}: {out.why}")


def recheck_nonnegative(data: Mapping[str, Any]) -> Outcome:
    """expr >= 0 (> 0 if strict) for positive names: shown when numerator and denominator have coefficients of
    one sign in positive unknowns; refuted by a point (positive names) where a ball lies below 0."""
    tree = syntax.parse(data["expr"])
    strict = bool(data.get("strict", False))
    positive = set(data.get("positive", ()))
    if polynomials.positive_coefficients(tree, positive, strict=strict, nonnegative=set(data.get("nonnegative", ()))):
        return Outcome(RECHECKED, "numerator and denominator have coefficients of one sign in positive unknowns")
    for point in values.sample_points(syntax.names(tree), syntax.names(tree), data["expr"]):
        try:
            z = values.at_precision(tree, point)
        except Unsupported:
            continue
        if z.imag.contains(0) and z.real < 0:
            return Outcome(REJECTED, f"negative at the positive point {point}")
    return Outcome(NOT_RECHECKED, "the sign pattern of its coefficients does not show it, and no positive point "
                                  "refutes it")


#: the precisions (bits) at which a constant's sign is sought, in turn
SIGN_PRECISIONS = (128, 512, 2048)


def recheck_sign(data: Mapping[str, Any]) -> Outcome:
    """An exact constant has the recorded sign: 0 when it reduces to 0 by the trusted relations; +-1 when a
    ball at one of SIGN_PRECISIONS excludes 0 on that side."""
    tree = syntax.parse(data["expr"])
    sign = int(data["sign"])
    if syntax.names(tree):
        return Outcome(REJECTED, f"a constant with unknowns {', '.join(sorted(syntax.names(tree)))}")
    if sign == 0:
        if polynomials.reduces_to_zero(tree):
            return Outcome(RECHECKED, "the constant reduces to 0")
        sign_seen = values.sign_at(tree, SIGN_PRECISIONS)
        if sign_seen:
            return Outcome(REJECTED, f"the constant recorded as 0 has the sign {sign_seen:+d}")
        return Outcome(NOT_RECHECKED, "the constant does not reduce to 0, and its balls hold 0")
    seen = values.sign_at(tree, SIGN_PRECISIONS)
    if seen == sign:
        return Outcome(RECHECKED, f"a ball excludes 0 on the side {sign:+d}")
    if seen:
        return Outcome(REJECTED, f"the constant has the sign {seen:+d}, not the recorded {sign:+d}")
    return Outcome(NOT_RECHECKED, f"its balls hold 0 up to {SIGN_PRECISIONS[-1]} bits")


_KINDS = {"identity": recheck_identity, "counterexample": recheck_counterexample, "sign": recheck_sign,
          "integral": recheck_integral, "nonnegative": recheck_nonnegative,
          "matrix-identity": matrices.recheck, "sine-zero": sine_zero.recheck, "integer-identity": integers.recheck,
          "limit": limits.recheck}


def recheck_witness(data: Mapping[str, Any]) -> Outcome:
    """One witness (a kind and its data) decided again."""
    if not isinstance(data, Mapping):
        return Outcome(REJECTED, f"a witness that is not an object ({type(data).__name__})")
    kind = data.get("kind")
    fn = _KINDS.get(kind) if isinstance(kind, str) else None
    if fn is None:
        return Outcome(NOT_RECHECKED, f"the kind {kind!r} has no re-checker")
    try:
        return fn(data)
    except Unsupported as exc:
        return Outcome(NOT_RECHECKED, f"{kind}: {exc}")
    except RecursionError:
        return Outcome(NOT_RECHECKED, f"{kind}: nested deeper than the reader goes")
    except (KeyError, TypeError, ValueError, ZeroDivisionError, AttributeError) as exc:
        return Outcome(REJECTED, f"a malformed {kind} witness ({type(exc).__name__}: {exc})")


def recheck_check(entry: Mapping[str, Any]) -> Outcome:
    """A check's witnesses (``{"witnesses": [...], "omitted": k}``): rejected if one is, rechecked if all are
    and there is at least one; else not rechecked, with the kinds not rechecked."""
    ws = entry.get("witnesses", []) if isinstance(entry, Mapping) else None
    if not isinstance(ws, (list, tuple)):
        return Outcome(REJECTED, "a check entry without a list of witnesses")
    if not ws:
        return Outcome(NOT_RECHECKED, "no witness was recorded")
    outcomes = [recheck_witness(w) for w in ws]
    rejected = [(i, o) for i, o in enumerate(outcomes) if o.status == REJECTED]
    if rejected:
        i, o = rejected[0]
        return Outcome(REJECTED, f"witness {i + 1} of {len(ws)}: {o.why}")
    missed = [o.why for o in outcomes if o.status == NOT_RECHECKED]
    omitted = entry.get("omitted", 0) if isinstance(entry.get("omitted", 0), int) else 0
    tail = f"; {omitted} more were over the size cap and not kept" if omitted else ""
    if missed:
        return Outcome(NOT_RECHECKED, f"{len(missed)} of {len(ws)} witnesses not rechecked (first: {missed[0]}){tail}")
    return Outcome(RECHECKED, f"{len(ws)} of {len(ws)} witnesses rechecked{tail}")


def recheck_document(doc: Mapping[str, Any]) -> dict[str, Outcome]:
    """A claim's witness file: each check's outcome."""
    checks = doc.get("checks", {})
    if not isinstance(checks, Mapping):
        return {"checks": Outcome(REJECTED, "'checks' is not an object")}
    return {str(name): recheck_check(entry) for name, entry in checks.items()}


def combine(outcomes: Iterable[Outcome]) -> Outcome:
    """A claim's outcome from its checks': rejected if one is, else rechecked if every one is."""
    outs = list(outcomes)
    if not outs:
        return Outcome(NOT_RECHECKED, "no check exported a witness")
    for o in outs:
        if o.status == REJECTED:
            return o
    if all(o.status == RECHECKED for o in outs):
        return Outcome(RECHECKED, f"{len(outs)} checks rechecked")
    return next(o for o in outs if o.status == NOT_RECHECKED)


#: the largest witness file read (the engine caps a check at 400,000 characters)
MAX_FILE_BYTES = 16 * 2**20


def recheck_tree(directory: pathlib.Path) -> dict[str, Outcome]:
    """Every ``<claim>.json`` under ``directory``: each claim's outcome (by its id, sorted)."""
    out = {}
    for path in sorted(directory.glob("*.json")):
        if path.is_symlink() or path.stat().st_size > MAX_FILE_BYTES:
            out[path.stem] = Outcome(REJECTED, f"{path.name} is a link or larger than {MAX_FILE_BYTES} bytes")
            continue
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
            out[path.stem] = Outcome(REJECTED, f"{path.name} is not a witness file ({exc})")
            continue
        claim = str(doc.get("claim", path.stem)) if isinstance(doc, dict) else path.stem
        out[claim] = combine(recheck_document(doc).values()) if isinstance(doc, dict) else \
            Outcome(REJECTED, f"{path.name} is not a witness file")
    return out
