"""Expressions evaluated in ball arithmetic (python-flint's ``acb``), at exact points.

Used twice: a counterexample's point must give a ball that excludes 0 and contains the value the engine
recorded; an identity the relations do not reduce is evaluated at points of its unknowns, and a ball
that excludes 0 there *rejects* it (the expression is not identically 0), while balls that contain 0
leave it "not rechecked".
"""

from __future__ import annotations

import ast
import random
from collections.abc import Mapping
from fractions import Fraction

import flint
from flint import acb, arb, fmpq

from proofs_check.recheck.syntax import Unsupported, exponent

#: working precision (bits) of the evaluations: the engine's counterexamples are exact rationals and its
#: recorded values have 30 significant digits (about 100 bits)
PRECISION = 256

#: a recorded value and the recomputed ball may differ by this much relative to the value (the recorded
#: value is rounded to 30 digits; a moved point changes the value by far more)
VALUE_TOLERANCE = Fraction(1, 10**24)


def evaluate(node: ast.expr, point: Mapping[str, Fraction | acb]) -> acb:
    """``node`` at ``point`` (every unknown must be given), in ``acb`` at the current precision."""
    if isinstance(node, ast.Constant):
        if isinstance(node.value, int):
            return acb(node.value)
        return acb(arb(repr(node.value)))
    if isinstance(node, ast.Name):
        if node.id == "pi":
            return acb.pi()
        if node.id == "E":
            return acb(1).exp()
        if node.id == "I":
            return acb(0, 1)
        if node.id not in point:
            raise Unsupported(f"the point gives no value to {node.id}")
        v = point[node.id]
        if isinstance(v, acb):  # an exact constant given as its ball
            return v
        return acb(fmpq(v.numerator, v.denominator))
    if isinstance(node, ast.UnaryOp):
        x = evaluate(node.operand, point)
        return -x if isinstance(node.op, ast.USub) else x
    if isinstance(node, ast.Call):
        assert isinstance(node.func, ast.Name)
        x = evaluate(node.args[0], point)
        if node.func.id == "Abs":
            return acb(abs(x))
        return {"cos": acb.cos, "sin": acb.sin, "exp": acb.exp, "log": acb.log, "sqrt": acb.sqrt}[node.func.id](x)
    assert isinstance(node, ast.BinOp)
    if isinstance(node.op, ast.Pow):
        e = exponent(node.right)
        base = evaluate(node.left, point)
        if e is None:
            raise Unsupported("a power with a non-constant exponent")
        if e.denominator == 1:
            return base ** int(e)
        return base ** acb(fmpq(e.numerator, e.denominator))
    a, b = evaluate(node.left, point), evaluate(node.right, point)
    if isinstance(node.op, ast.Add):
        return a + b
    if isinstance(node.op, ast.Sub):
        return a - b
    if isinstance(node.op, ast.Mult):
        return a * b
    if b.contains(0):
        raise Unsupported("a division by a ball that contains 0")
    return a / b


def at_precision(node: ast.expr, point: Mapping[str, Fraction | acb]) -> acb:
    """``evaluate`` at PRECISION bits (restoring flint's precision after)."""
    old = flint.ctx.prec
    flint.ctx.prec = PRECISION
    try:
        return evaluate(node, point)
    finally:
        flint.ctx.prec = old


def sign_at(node: ast.expr, precisions: tuple[int, ...]) -> int:
    """The sign of a real constant from the first ball (at each precision in turn) that excludes 0 on one
    side of the real axis with an imaginary part that holds 0; 0 when none does."""
    old = flint.ctx.prec
    try:
        for bits in precisions:
            flint.ctx.prec = bits
            try:
                z = evaluate(node, {})
            except Unsupported:
                continue
            if not z.imag.contains(0):
                return 0
            if z.real > 0:
                return 1
            if z.real < 0:
                return -1
        return 0
    finally:
        flint.ctx.prec = old


def excludes_zero(z: acb) -> bool:
    """Is the ball certainly not 0?"""
    return not z.contains(0)


def sample_points(unknowns: set[str], positive: set[str], seed: str, count: int = 2, *,
                  integer: frozenset[str] | set[str] = frozenset()) -> list[dict[str, Fraction]]:
    """``count`` points with rational coordinates (positive where an unknown is assumed positive, integers
    2..9 where it is assumed an integer), seeded by ``seed`` (the expression's text) so a recheck is
    deterministic."""
    rng = random.Random(seed)
    points = []
    for _ in range(count):
        pt = {}
        for name in sorted(unknowns):
            v = Fraction(rng.randint(2, 9)) if name in integer else Fraction(rng.randint(7, 97), rng.randint(11, 41))
            pt[name] = v if name in positive or rng.random() < 0.5 else -v
        points.append(pt)
    return points


def matches(z: acb, recorded: str) -> bool:
    """Does the ball ``z`` agree with the recorded decimal value (within VALUE_TOLERANCE of it)?"""
    old = flint.ctx.prec
    flint.ctx.prec = PRECISION
    try:
        r = acb(arb(recorded)) if "I" not in recorded else None
        if r is None:
            return False
        tol = arb(fmpq(VALUE_TOLERANCE.numerator, VALUE_TOLERANCE.denominator)) * (1 + abs(r.real))
        return bool(abs(z - r) < tol)
    finally:
        flint.ctx.prec = old
