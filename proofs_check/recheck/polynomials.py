"""Is an expression identically 0?  Decided again with python-flint's exact multivariate rationals.

The expression is read as a rational function whose unknowns are its names and its *atoms* (``cos(u)``,
``sin(u)``, ``sqrt(u)``, ``u**(p/q)``, ``exp(u)``, ``log(u)``, ``I``, ``pi``, ``E``), each one variable of an
``fmpq_mpoly``. Its numerator is reduced by the only relations the checker trusts:

- ``sin(u)**2 = 1 - cos(u)**2`` (the same ``u``),
- the addition formulas: when ``u`` is a sum of rational multiples of products of names (``(i + 1)*theta``,
  ``pi*j/n``), cos(u) and sin(u) are the real and imaginary parts of the product of
  (cos b + I sin b)**k over its terms k*b (k an integer, b a product of names divided by a positive integer),
- ``(u**(1/q))**q = u`` (``sqrt(u)`` is ``u**(1/2)``) when ``u`` is a polynomial,
- ``I**2 = -1``.

Each is an identity of functions, so a numerator that reduces to 0 is 0: the witness is **rechecked**. A
numerator that does not reduce to 0 decides nothing by itself (the engine may have used a relation the
checker lacks); :mod:`proofs_check.recheck.values` then evaluates the expression at points.
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass
from fractions import Fraction

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx

from proofs_check.recheck.syntax import FUNCTIONS, Unsupported, exponent, key

#: the most terms of a numerator or denominator while computing: past it the witness is "not rechecked"
#: (bounded work; an identity of the paper expands to a few thousand terms at most)
MAX_TERMS = 200_000

#: rounds of reduction by the relations (each lowers the degree in a related atom)
MAX_ROUNDS = 64


@dataclass(frozen=True)
class Atom:
    """One variable of the polynomial ring: its canonical text, and (for related atoms) its relation."""

    text: str
    root: int = 0              # q for u**(1/q) (sqrt: 2), 0 if none
    radicand: ast.expr | None = None
    sine_of: str | None = None  # for sin(u): the text of cos(u)


Monomial = tuple[tuple[str, int], ...]

#: the most terms of an angle (an argument of cos or sin) read as a sum of multiples of products of names
MAX_ANGLE_TERMS = 32


def _mono_mul(a: Monomial, b: Monomial) -> Monomial:
    powers: dict[str, int] = dict(a)
    for name, e in b:
        powers[name] = powers.get(name, 0) + e
    return tuple(sorted((n, e) for n, e in powers.items() if e))


def _laurent(node: ast.expr) -> dict[Monomial, Fraction] | None:
    """``node`` as a sum of rational multiples of products of integer powers of names, or None."""
    if isinstance(node, ast.Constant):
        return {(): Fraction(node.value)} if isinstance(node.value, int) and node.value else ({} if node.value == 0
                                                                                              else None)
    if isinstance(node, ast.Name):
        return None if node.id in ("I", "E") else {((node.id, 1),): Fraction(1)}
    if isinstance(node, ast.Call):  # a factor such as sqrt(k) is one unknown of the angle, by its text
        return {((key(node), 1),): Fraction(1)}
    if isinstance(node, ast.UnaryOp):
        p = _laurent(node.operand)
        return None if p is None else ({m: -c for m, c in p.items()} if isinstance(node.op, ast.USub) else p)
    if not isinstance(node, ast.BinOp):
        return None
    if isinstance(node.op, ast.Pow):
        e = exponent(node.right)
        base = _laurent(node.left)
        if e is None or e.denominator != 1 or base is None:
            return None
        if len(base) == 1:
            ((m, c),) = base.items()
            if c == 0:
                return None
            return {tuple(sorted((n, k * int(e)) for n, k in m)): c ** int(e)}
        if e < 0:
            return None
        out: dict[Monomial, Fraction] | None = {(): Fraction(1)}
        for _ in range(int(e)):
            out = _laurent_mul(out, base)
            if out is None:
                return None
        return out
    a, b = _laurent(node.left), _laurent(node.right)
    if a is None or b is None:
        return None
    if isinstance(node.op, (ast.Add, ast.Sub)):
        sign = 1 if isinstance(node.op, ast.Add) else -1
        out = dict(a)
        for m, c in b.items():
            out[m] = out.get(m, Fraction(0)) + sign * c
        return {m: c for m, c in out.items() if c}
    if isinstance(node.op, ast.Mult):
        return _laurent_mul(a, b)
    if isinstance(node.op, ast.Div) and len(b) == 1:
        ((m, c),) = b.items()
        return _laurent_mul(a, {tuple((n, -k) for n, k in m): 1 / c})
    return None


def _laurent_mul(a: dict[Monomial, Fraction] | None, b: dict[Monomial, Fraction]) -> dict[Monomial, Fraction] | None:
    if a is None or len(a) * len(b) > MAX_ANGLE_TERMS ** 2:
        return None
    out: dict[Monomial, Fraction] = {}
    for m1, c1 in a.items():
        for m2, c2 in b.items():
            m = _mono_mul(m1, m2)
            out[m] = out.get(m, Fraction(0)) + c1 * c2
    out = {m: c for m, c in out.items() if c}
    return out if len(out) <= MAX_ANGLE_TERMS else None


def _angle_text(m: Monomial, divisor: int) -> str:
    """The canonical text of the basic angle m/divisor."""
    body = "*".join(n if e == 1 else f"{n}**({e})" for n, e in m) or "1"
    return body if divisor == 1 else f"({body})/{divisor}"


def angle_terms(terms: dict[Monomial, Fraction], divisors: dict[Monomial, int]) -> list[tuple[str, int]] | None:
    """An angle (a cos's or sin's argument read by ``_laurent``) as [(basic angle text, integer multiple)], the
    basic angle of a product of names m being m / divisors[m] (the lcm of m's denominators over the whole
    expression, so cos(a) and cos(a/2) share one basic angle); None when a multiple exceeds the exponent bound."""
    out = []
    for m, c in sorted(terms.items()):
        k = c * divisors[m]
        if k.denominator != 1 or abs(k.numerator) > 64:
            return None
        out.append((_angle_text(m, divisors[m]), k.numerator))
    return out


def _root_atom(base: ast.expr, q: int) -> Atom:
    text = f"sqrt({key(base)})" if q == 2 else f"({key(base)})**(1/{q})"
    return Atom(text, root=q, radicand=base)


def _atom_of(node: ast.expr) -> Atom | None:
    if isinstance(node, ast.Name):
        if node.id in FUNCTIONS:  # the name of a called function, not an unknown
            return None
        return Atom(node.id, root=2 if node.id == "I" else 0)
    if isinstance(node, ast.Call):
        assert isinstance(node.func, ast.Name)
        fn, (arg,) = node.func.id, node.args
        if fn == "sqrt":
            return _root_atom(arg, 2)
        if fn == "sin":
            return Atom(key(node), sine_of=f"cos({key(arg)})")
        return Atom(key(node))
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
        e = exponent(node.right)
        if e is None:
            raise Unsupported(f"the power {key(node)[:60]} (exponents are rational constants)")
        if e.denominator != 1:
            return _root_atom(node.left, e.denominator)
    return None


class Ring:
    """The polynomial ring of one expression's atoms, and its reading as a rational function."""

    def __init__(self, tree: ast.expr) -> None:
        self.atoms: dict[str, Atom] = {}
        #: cos(u), sin(u) expanded by the addition formulas: the text of the call -> [(basic angle, multiple)]
        self.angles: dict[str, list[tuple[str, int]]] = {}
        read: dict[str, dict[Monomial, Fraction]] = {}
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("cos", "sin")
                    and (lin := _laurent(node.args[0])) is not None):
                read[key(node)] = lin
        divisors: dict[Monomial, int] = {}
        for lin in read.values():
            for m, c in lin.items():
                divisors[m] = math.lcm(divisors.get(m, 1), c.denominator)
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and key(node) in read
                    and (terms := angle_terms(read[key(node)], divisors)) is not None):
                self.angles[key(node)] = terms
                for b, _ in terms:
                    self.atoms.setdefault(f"cos({b})", Atom(f"cos({b})"))
                    self.atoms.setdefault(f"sin({b})", Atom(f"sin({b})", sine_of=f"cos({b})"))
                continue
            atom = _atom_of(node) if isinstance(node, ast.expr) else None
            if atom is not None:
                self.atoms.setdefault(atom.text, atom)
                if atom.sine_of is not None:
                    self.atoms.setdefault(atom.sine_of, Atom(atom.sine_of))
        self.order = sorted(self.atoms)
        self.index = {t: i for i, t in enumerate(self.order)}
        self.ctx = fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(max(len(self.order), 1))), "lex")
        self.gens = self.ctx.gens()

    def const(self, value: Fraction | int) -> fmpq_mpoly:
        v = Fraction(value)
        return self.ctx.from_dict({(0,) * len(self.gens): fmpq(v.numerator, v.denominator)})

    def var(self, atom: Atom) -> fmpq_mpoly:
        return self.gens[self.index[atom.text]]

    # ------------------------------------------------------------------ reading
    def read(self, node: ast.expr) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        """``node`` as (numerator, denominator)."""
        num, den = self._read(node)
        for p in (num, den):
            if len(p) > MAX_TERMS:
                raise Unsupported(f"more than {MAX_TERMS} terms")
        return num, den

    def _read(self, node: ast.expr) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        one = self.const(1)
        if isinstance(node, ast.Constant):
            if not isinstance(node.value, int):
                raise Unsupported(f"the inexact number {node.value!r} in an identity")
            return self.const(node.value), one
        if isinstance(node, ast.UnaryOp):
            n, d = self.read(node.operand)
            return (-n, d) if isinstance(node.op, ast.USub) else (n, d)
        if isinstance(node, ast.Call) and key(node) in self.angles:
            return self._trig(node), one
        atom = _atom_of(node)
        if isinstance(node, (ast.Name, ast.Call)):
            assert atom is not None
            return self.var(atom), one
        assert isinstance(node, ast.BinOp)
        if isinstance(node.op, ast.Pow):
            e = exponent(node.right)
            assert e is not None
            if atom is not None:  # u**(p/q) = (u**(1/q))**p
                base, power = (self.var(atom), one), e.numerator
            else:
                base, power = self.read(node.left), e.numerator
            return self._power(base, power)
        a, b = self.read(node.left), self.read(node.right)
        if isinstance(node.op, ast.Add):
            return self._sum(a, b, 1)
        if isinstance(node.op, ast.Sub):
            return self._sum(a, b, -1)
        if isinstance(node.op, ast.Mult):
            return self._cancel(a[0] * b[0], a[1] * b[1])
        if b[0].is_zero():
            raise Unsupported("a division by an expression that is 0")
        return self._cancel(a[0] * b[1], a[1] * b[0])

    def _trig(self, node: ast.Call) -> fmpq_mpoly:
        """cos(u) or sin(u) by the addition formulas: Re or Im of prod (cos b + I sin b)**k."""
        assert isinstance(node.func, ast.Name)
        re, im = self.const(1), self.const(0)
        for b, k in self.angles[key(node)]:
            c, sn = self.gens[self.index[f"cos({b})"]], self.gens[self.index[f"sin({b})"]]
            sn = sn if k > 0 else -sn
            for _ in range(abs(k)):
                re, im = re * c - im * sn, re * sn + im * c
                if len(re) > MAX_TERMS or len(im) > MAX_TERMS:
                    raise Unsupported(f"more than {MAX_TERMS} terms in an addition formula")
        return re if node.func.id == "cos" else im

    def _power(self, base: tuple[fmpq_mpoly, fmpq_mpoly], power: int) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        n, d = base
        if power < 0:
            if n.is_zero():
                raise Unsupported("a negative power of 0")
            n, d, power = d, n, -power
        return n ** power, d ** power

    def _sum(self, a, b, sign: int) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        if a[1] == b[1]:
            return a[0] + sign * b[0], a[1]
        return self._cancel(a[0] * b[1] + sign * b[0] * a[1], a[1] * b[1])

    def _cancel(self, n: fmpq_mpoly, d: fmpq_mpoly) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        if len(n) > MAX_TERMS or len(d) > MAX_TERMS:
            raise Unsupported(f"more than {MAX_TERMS} terms")
        if n.is_zero():
            return n, self.const(1)
        if not d.is_constant():
            g = n.gcd(d)
            if not g.is_constant():
                n, d = n / g, d / g
        return n, d

    # ------------------------------------------------------------------ the relations
    def relations(self) -> list[tuple[int, int, fmpq_mpoly]]:
        """(variable index, q, r): x**q may be replaced by the polynomial r."""
        out = []
        for atom in self.atoms.values():
            i = self.index[atom.text]
            if atom.text == "I":
                out.append((i, 2, self.const(-1)))
            elif atom.sine_of is not None:
                out.append((i, 2, self.const(1) - self.var(self.atoms[atom.sine_of]) ** 2))
            elif atom.root and atom.radicand is not None:
                try:
                    n, d = self.read(atom.radicand)
                except Unsupported:
                    continue
                if d.is_constant() and not d.is_zero():
                    out.append((i, atom.root, n / d))
        return out

    def reduce(self, p: fmpq_mpoly) -> fmpq_mpoly:
        """``p`` with every power x**e (e >= q) of a related atom replaced by x**(e mod q) r**(e // q)."""
        rules = self.relations()
        for _ in range(MAX_ROUNDS):
            if not rules or p.is_zero():
                return p
            changed = False
            out = self.ctx.from_dict({})
            for exps, coeff in p.terms():
                term = self.ctx.from_dict({tuple(exps): coeff})
                for i, q, r in rules:
                    if exps[i] >= q:
                        lowered = list(exps)
                        lowered[i] = exps[i] % q
                        term = self.ctx.from_dict({tuple(lowered): coeff}) * r ** (exps[i] // q)
                        changed = True
                        break
                out += term
                if len(out) > MAX_TERMS:
                    raise Unsupported(f"more than {MAX_TERMS} terms while reducing")
            p = out
            if not changed:
                return p
        raise Unsupported(f"the relations did not finish reducing in {MAX_ROUNDS} rounds")


def reduces_to_zero(tree: ast.expr) -> bool:
    """Does ``tree``'s numerator reduce to 0 by the relations (so the expression is identically 0)?"""
    ring = Ring(tree)
    num, _ = ring.read(tree)
    return ring.reduce(num).is_zero()


def positive_coefficients(tree: ast.expr, positive: set[str], *, strict: bool,
                          nonnegative: frozenset[str] | set[str] = frozenset()) -> bool:
    """Is ``tree`` >= 0 (> 0 when ``strict``) wherever its names are positive, because its numerator and its
    denominator each have coefficients of one sign (their product's sign >= 0) in unknowns that are all
    positive: names listed in ``positive``, ``pi``, ``E`` and ``exp`` of anything real?  False when that
    pattern does not show it (which decides nothing about the expression). Names in ``nonnegative`` may be 0
    too, in the numerator only (a polynomial >= 0 where they are > 0 is >= 0 at 0); when ``strict``, one of its
    terms must be free of them (that term is > 0, the others >= 0)."""
    ring = Ring(tree)
    if ring.angles:
        return False
    for atom in ring.atoms.values():
        text = atom.text
        if not (text in positive or text in ("pi", "E") or (text.startswith("exp(") and "I" not in text)
                or text in nonnegative):
            return False
    num, den = ring.read(tree)
    zero_too = [ring.index[x] for x in set(nonnegative) & set(ring.index)]
    if any(e[i] for i in zero_too for e, _ in den.terms()) or (
            strict and not any(all(e[i] == 0 for i in zero_too) for e, _ in num.terms())):
        return False  # a denominator that may vanish, or a numerator that is 0 where they are
    if num.is_zero():
        return not strict

    def sign(p: fmpq_mpoly) -> int:
        signs = {1 if c > 0 else -1 for _, c in p.terms()}
        return signs.pop() if len(signs) == 1 else 0

    s_num, s_den = sign(num), sign(den)
    return s_num != 0 and s_den != 0 and s_num * s_den > 0
