"""Identities of matrices of symbolic size, decided again as non-commutative polynomials.

A ``matrix-identity`` witness is an expression in matrix names (``matrices``), scalar names (every other
name) and rational numbers, with ``T(X)`` the transpose and ``inv(X)`` the inverse of a name. It is
expanded into a sum of words (products of letters, in order) with commuting scalar coefficients, using
only what holds for matrices of any size: (X Y)^T = Y^T X^T, (X^T)^T = X, (X^-1)^T = (X^T)^-1,
X X^-1 = X^-1 X = I, and the witness's stated facts:

- ``symmetric``: names X with X^T = X (A_sh; M, diagonal);
- ``annihilates``: pairs [X, Y] with X Y = 0 (P 1 = 0), and hence Y^T X^T = 0;
- ``commutes`` (optional): pairs [X, W], X a name and W a word, with X W = W X (A_sh and P P^T, a
  hypothesis of the identity), used as the rewrite X W -> W X;
- ``shapes`` (optional): each name's [rows, columns] as text; a word whose shape is 1 x 1 is a scalar and
  equals its transpose, so it is kept as the smaller of the two (u^T X w = w^T X^T u).

The expression is **rechecked** when every word's coefficient cancels. A word that survives is a
non-commutative monomial the facts do not remove, so the identity is **rejected** (it fails for matrices
of some size; the facts are all the witness may use).
"""

from __future__ import annotations

import ast
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

from proofs_check.recheck.syntax import Unsupported, exponent, parse

#: the most words while expanding (bounded work)
MAX_WORDS = 100_000

#: the most rewrites of one word by the commuting facts
MAX_REWRITES = 256

Letter = tuple[str, bool, bool]          # (name, transposed, inverted)
Scalars = tuple[tuple[str, int], ...]           # a monomial of commuting scalar names: (name, power), sorted
Key = tuple[Scalars, tuple[Letter, ...]]          # (scalar monomial, word)
Poly = dict[Key, Fraction]


class _Algebra:
    def __init__(self, matrices: set[str], symmetric: set[str], annihilates: set[tuple[str, str]],
                 shapes: Mapping[str, tuple[str, str]] | None = None) -> None:
        self.matrices, self.symmetric = matrices, symmetric
        self.shapes = dict(shapes or {})
        self.zero_pairs = {((a, False, False), (b, False, False)) for a, b in annihilates}
        self.zero_pairs |= {((b, True, False), (a, True, False)) for a, b in annihilates}
        self.commutes: list[tuple[Letter, tuple[Letter, ...]]] = []

    def commuting(self, x: str, word: str) -> None:
        """The fact X W = W X (X a matrix name, W one word with coefficient 1), applied as X W -> W X."""
        (key, c), = self.read(parse(word, functions=("T", "inv"))).items()
        if x not in self.matrices or c != 1 or key[0] or not key[1]:
            raise Unsupported(f"the commuting fact [{x}, {word[:40]}] (a matrix name and one word)")
        self.commutes.append((self.letter(x), key[1]))

    def letter(self, name: str, transposed: bool = False, inverted: bool = False) -> Letter:
        return (name, transposed and name not in self.symmetric, inverted)

    def normal(self, word: tuple[Letter, ...]) -> tuple[Letter, ...] | None:
        """The word reduced (:meth:`reduce`); a 1 x 1 word is kept as the smaller of it and its transpose."""
        reduced = self.reduce(word)
        if reduced and self._scalar(reduced):
            flipped = self.reduce(tuple(self.letter(n, not t, i) for n, t, i in reversed(reduced)))
            return reduced if flipped is None else min(reduced, flipped)  # None: its transpose is 0, and so is it
        return reduced

    def reduce(self, word: tuple[Letter, ...]) -> tuple[Letter, ...] | None:
        """:meth:`cancel` and the ``commutes`` rules X W -> W X, until neither changes the word."""
        for _ in range(MAX_REWRITES):
            out = self.cancel(word)
            if out is None:
                return None
            word = out
            for x, w in self.commutes:
                at = next((k for k in range(len(out)) if out[k:k + 1 + len(w)] == (x, *w)), None)
                if at is not None:
                    word = out[:at] + w + (x,) + out[at + 1 + len(w):]
                    break
            if word == out:
                return word
        raise Unsupported(f"the commuting facts did not finish in {MAX_REWRITES} rewrites")

    def cancel(self, word: tuple[Letter, ...]) -> tuple[Letter, ...] | None:
        """The word with X X^-1 cancelled, or None when a zero pair occurs in it."""
        out: list[Letter] = []
        for letter in word:
            if out and out[-1][0] == letter[0] and out[-1][1] == letter[1] and out[-1][2] != letter[2]:
                out.pop()
                continue
            if out and (out[-1], letter) in self.zero_pairs:
                return None
            out.append(letter)
        return tuple(out)

    def _scalar(self, word: tuple[Letter, ...]) -> bool:
        """Is the product 1 x 1 (by the stated shapes)?"""
        first, last = word[0], word[-1]
        if first[0] not in self.shapes or last[0] not in self.shapes:
            return False
        rows = self.shapes[first[0]][1 if first[1] else 0]
        cols = self.shapes[last[0]][0 if last[1] else 1]
        return rows == "1" and cols == "1"

    def add(self, p: Poly, q: Poly, sign: int = 1) -> Poly:
        r = dict(p)
        for k, c in q.items():
            r[k] = r.get(k, Fraction(0)) + sign * c
            if r[k] == 0:
                del r[k]
        return r

    def mul(self, p: Poly, q: Poly) -> Poly:
        r: Poly = {}
        for (s1, w1), c1 in p.items():
            for (s2, w2), c2 in q.items():
                w = self.normal(w1 + w2)
                if w is None:
                    continue
                k = (_scalar_product(s1, s2), w)
                r[k] = r.get(k, Fraction(0)) + c1 * c2
                if r[k] == 0:
                    del r[k]
                if len(r) > MAX_WORDS:
                    raise Unsupported(f"more than {MAX_WORDS} words")
        return r

    def transpose(self, p: Poly) -> Poly:
        return {(s, tuple(self.letter(n, not t, i) for n, t, i in reversed(w))): c for (s, w), c in p.items()}

    def read(self, node: ast.expr) -> Poly:
        if isinstance(node, ast.Constant):
            if not isinstance(node.value, int):
                raise Unsupported(f"the inexact number {node.value!r}")
            return {((), ()): Fraction(node.value)} if node.value else {}
        if isinstance(node, ast.Name):
            if node.id in self.matrices:
                return {((), (self.letter(node.id),)): Fraction(1)}
            return {(((node.id, 1),), ()): Fraction(1)}
        if isinstance(node, ast.UnaryOp):
            p = self.read(node.operand)
            return {k: -c for k, c in p.items()} if isinstance(node.op, ast.USub) else p
        if isinstance(node, ast.Call):
            assert isinstance(node.func, ast.Name)
            arg = node.args[0]
            if node.func.id == "T":
                return self.transpose(self.read(arg))
            transposed = False
            if (isinstance(arg, ast.Call) and isinstance(arg.func, ast.Name) and arg.func.id == "T"
                    and len(arg.args) == 1):  # (X^T)^-1 = (X^-1)^T
                arg, transposed = arg.args[0], True
            if not (isinstance(arg, ast.Name) and arg.id in self.matrices):  # inv of a name only
                raise Unsupported(f"the inverse of {ast.unparse(arg)[:40]} (only of a matrix name or its transpose)")
            return {((), (self.letter(arg.id, transposed, True),)): Fraction(1)}
        assert isinstance(node, ast.BinOp)
        if isinstance(node.op, ast.Pow):
            e = exponent(node.right)
            if e is None or e.denominator != 1:
                raise Unsupported(f"the power {ast.unparse(node)[:40]}")
            base = self.read(node.left)
            if e < 0:  # a negative power of a scalar monomial c m: c**e m**e
                if len(base) != 1 or next(iter(base))[1] != ():
                    raise Unsupported(f"the power {ast.unparse(node)[:40]} (negative powers of scalar monomials only)")
                ((scalars, _), c), = base.items()
                return {(tuple((name, p * int(e)) for name, p in scalars), ()): c ** int(e)}
            out: Poly = {((), ()): Fraction(1)}
            for _ in range(int(e)):
                out = self.mul(out, base)
            return out
        a, b = self.read(node.left), self.read(node.right)
        if isinstance(node.op, ast.Add):
            return self.add(a, b)
        if isinstance(node.op, ast.Sub):
            return self.add(a, b, -1)
        if isinstance(node.op, ast.Mult):
            return self.mul(a, b)
        if len(b) == 1 and next(iter(b))[1] == ():  # division by a scalar monomial c m (c != 0)
            ((scalars, _), d), = b.items()
            inverse = tuple((name, -e) for name, e in scalars)
            return {(_scalar_product(s_, inverse), w): c / d for (s_, w), c in a.items()}
        raise Unsupported("a division by other than a nonzero scalar monomial")


def _scalar_product(a: Scalars, b: Scalars) -> Scalars:
    powers: dict[str, int] = dict(a)
    for name, e in b:
        powers[name] = powers.get(name, 0) + e
    return tuple(sorted((n, e) for n, e in powers.items() if e))


def recheck(data: Mapping[str, Any]) -> Any:
    """Decide a ``matrix-identity`` witness (returns the package's Outcome)."""
    from proofs_check.recheck import NOT_RECHECKED, RECHECKED, REJECTED, Outcome

    tree = parse(data["expr"], functions=("T", "inv"))
    alg = _Algebra(set(data.get("matrices", ())), set(data.get("symmetric", ())),
                   {(str(a), str(b)) for a, b in data.get("annihilates", ())},
                   {str(k): (str(v[0]), str(v[1])) for k, v in data.get("shapes", {}).items()})
    for x, word in data.get("commutes", ()):
        alg.commuting(str(x), str(word))
    if not alg.matrices:
        return Outcome(NOT_RECHECKED, "a matrix identity with no matrix names")
    rest = alg.read(tree)
    if not rest:
        return Outcome(RECHECKED, "every word cancels with the stated facts")
    (scalars, word), c = next(iter(sorted(rest.items(), key=lambda kv: (len(kv[0][1]), kv[0]))))
    shown = " ".join(("inv" if i else "") + n + ("^T" if t else "") for n, t, i in word) or "1"
    factor = "*".join(f"{n}**{e}" if e != 1 else n for n, e in scalars)
    return Outcome(REJECTED, f"the word {shown} (coefficient {c}{' ' + factor if factor else ''}) "
                             "does not cancel")
