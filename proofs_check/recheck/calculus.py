"""Derivatives and substitutions of witness expressions, on the syntax tree (for ``integral`` witnesses).

d/dx by the rules of sums, products, quotients, constant powers, and the chain rule for cos, sin, exp,
log and sqrt; a name other than x has derivative 0. A substitution replaces a name by an expression.
The results are trees again, decided by :mod:`.polynomials` as any identity is.
"""

from __future__ import annotations

import ast
import copy

from proofs_check.recheck.syntax import Unsupported, exponent


def _num(v: int) -> ast.expr:
    return ast.Constant(v)


def _bin(a: ast.expr, op: ast.operator, b: ast.expr) -> ast.expr:
    return ast.BinOp(a, op, b)


def _call(name: str, arg: ast.expr) -> ast.expr:
    return ast.Call(ast.Name(name, ast.Load()), [arg], [])


def derivative(node: ast.expr, var: str) -> ast.expr:
    """d node / d var."""
    if isinstance(node, ast.Constant):
        return _num(0)
    if isinstance(node, ast.Name):
        return _num(1 if node.id == var else 0)
    if isinstance(node, ast.UnaryOp):
        d = derivative(node.operand, var)
        return ast.UnaryOp(ast.USub(), d) if isinstance(node.op, ast.USub) else d
    if isinstance(node, ast.Call):
        assert isinstance(node.func, ast.Name)
        u = node.args[0]
        du = derivative(u, var)
        outer = {"cos": lambda: ast.UnaryOp(ast.USub(), _call("sin", u)), "sin": lambda: _call("cos", u),
                 "exp": lambda: _call("exp", u), "log": lambda: _bin(_num(1), ast.Div(), u),
                 "sqrt": lambda: _bin(_num(1), ast.Div(), _bin(_num(2), ast.Mult(), _call("sqrt", u)))}
        if node.func.id not in outer:  # Abs: not differentiable everywhere
            raise Unsupported(f"the derivative of {node.func.id}")
        return _bin(outer[node.func.id](), ast.Mult(), du)
    if not isinstance(node, ast.BinOp):
        raise Unsupported(f"the derivative of {type(node).__name__}")
    a, b = node.left, node.right
    if isinstance(node.op, (ast.Add, ast.Sub)):
        return _bin(derivative(a, var), node.op, derivative(b, var))
    if isinstance(node.op, ast.Mult):
        return _bin(_bin(derivative(a, var), ast.Mult(), b), ast.Add(), _bin(a, ast.Mult(), derivative(b, var)))
    if isinstance(node.op, ast.Div):  # (a' b - a b') / b**2
        top = _bin(_bin(derivative(a, var), ast.Mult(), b), ast.Sub(), _bin(a, ast.Mult(), derivative(b, var)))
        return _bin(top, ast.Div(), _bin(b, ast.Pow(), _num(2)))
    if isinstance(node.op, ast.Pow):
        e = exponent(b)
        if e is None:
            raise Unsupported("the derivative of a power with a non-constant exponent")
        # e a**(e - 1) a', with e and e - 1 written as constants the exponent reader accepts
        lower = e - 1
        low = _num(int(lower)) if lower.denominator == 1 else _bin(_num(lower.numerator), ast.Div(),
                                                                    _num(lower.denominator))
        coef = _num(int(e)) if e.denominator == 1 else _bin(_num(e.numerator), ast.Div(), _num(e.denominator))
        return _bin(_bin(coef, ast.Mult(), _bin(a, ast.Pow(), low)), ast.Mult(), derivative(a, var))
    raise Unsupported(f"the derivative of {type(node.op).__name__}")


class _Replace(ast.NodeTransformer):
    def __init__(self, var: str, by: ast.expr) -> None:
        self.var, self.by = var, by

    def visit_Name(self, node: ast.Name) -> ast.expr:
        return copy.deepcopy(self.by) if node.id == self.var else node


def substitute(node: ast.expr, var: str, by: ast.expr) -> ast.expr:
    """``node`` with the name ``var`` replaced by ``by``."""
    out = _Replace(var, by).visit(copy.deepcopy(node))
    assert isinstance(out, ast.expr)
    return out
