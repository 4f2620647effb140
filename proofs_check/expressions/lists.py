"""Lists of expressions that differ only in their numbers (generated model files): one template per family.

:func:`parse_expression_list` groups the entries by their syntax tree with the numeric literals
lifted out (``_skeleton``); each family is one :class:`ExpressionFamily` (a template built by the safe
parser, and the members' literals), held with the single members in an :class:`ExpressionList`.
"""

from __future__ import annotations

import ast
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp

from proofs_check.expressions.limits import MAX_LENGTH
from proofs_check.expressions.parsing import _build_checked, parse_expression

# ---------------------------------------------------------------------------------------------------
# lists of expressions that differ only in their numbers (generated model files)


@dataclass(frozen=True, eq=False)
class ExpressionFamily:
    """Members of a list that are one expression up to their numeric literals.

    ``template`` is built by the safe parser from the members' shared tree with each literal
    replaced by a parameter symbol (``params``); ``values`` shape (members, params) holds each
    member's literals as floats and ``exact`` the same as exact rationals (the decimal value
    written, as :func:`parse_expression` reads a float). ``members`` are the positions in the list.
    """

    template: sp.Expr
    params: tuple[sp.Symbol, ...]
    values: np.ndarray
    exact: tuple[tuple[Fraction, ...], ...]
    members: np.ndarray

    def member(self, j: int) -> sp.Expr:
        """The j-th member (in family order) as a sympy expression (exact literals substituted)."""
        return self.template.xreplace({p: sp.Rational(v.numerator, v.denominator)
                                       for p, v in zip(self.params, self.exact[j])})

    def numeric(self, variables: tuple[sp.Symbol, ...]) -> Callable[..., np.ndarray]:
        """(variables...) -> values of every member, shape (members,) (one lambdified template)."""
        fn = sp.lambdify((*variables, *self.params), self.template, modules="numpy")
        cols = [self.values[:, k] for k in range(len(self.params))]
        shape = (len(self.members),)
        return lambda *x: np.broadcast_to(np.asarray(fn(*x, *cols), dtype=float), shape)


class ExpressionList(Sequence):
    """A list of parsed expressions, held as families (:class:`ExpressionFamily`) and single members.

    Behaves as the tuple of its sympy expressions (``len``, indexing, iteration, equality with a
    tuple); members of a family are built as sympy objects only when indexed, so a 10,000-link list
    is parsed in O(n) with a few sympy constructions, and evaluated by one call per family.
    """

    def __init__(self, size: int, families: tuple[ExpressionFamily, ...], singles: dict[int, sp.Expr]) -> None:
        self._size = size
        self.families = families
        self.singles = dict(singles)
        self._where: dict[int, tuple[int, int]] = {}
        for f, fam in enumerate(families):
            for j, i in enumerate(fam.members.tolist()):
                self._where[i] = (f, j)
        self._built: dict[int, sp.Expr] = {}
        assert len(self._where) + len(self.singles) == size

    def __len__(self) -> int:
        return self._size

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return tuple(self[k] for k in range(*i.indices(self._size)))
        if i < 0:
            i += self._size
        if not 0 <= i < self._size:
            raise IndexError(i)
        if i in self.singles:
            return self.singles[i]
        if i not in self._built:
            f, j = self._where[i]
            self._built[i] = self.families[f].member(j)
        return self._built[i]

    def _key(self) -> tuple:
        return (self._size, tuple((f.template, f.values.tobytes(), f.members.tobytes()) for f in self.families),
                tuple(sorted(self.singles.items(), key=lambda kv: kv[0])))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ExpressionList):
            return self._key() == other._key()
        if isinstance(other, tuple):
            return len(other) == self._size and all(a == b for a, b in zip(self, other))
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return f"ExpressionList({self._size} expressions, {len(self.families)} families)"

    def numeric(self, variables: tuple[sp.Symbol, ...]) -> Callable[..., np.ndarray]:
        """(variables...) -> all values, shape (len,): one call per family, one per single member."""
        fams = [(f.members, f.numeric(variables)) for f in self.families]
        singles = [(i, sp.lambdify(variables, e, modules="numpy")) for i, e in self.singles.items()]

        def evaluate(*x) -> np.ndarray:
            out = np.empty(self._size)
            for idx, fn in fams:
                out[idx] = fn(*x)
            for i, fn in singles:
                out[i] = float(fn(*x))
            return out

        return evaluate


#: a family is worth its template from this many members on (below, members are parsed one by one)
FAMILY_MIN_MEMBERS = 4


def parse_expression_list(texts: Sequence[object], *, variables: Iterable[str], where: str,
                          parameters: Mapping[str, sp.Symbol] | None = None) -> ExpressionList:
    """Parse ``texts`` (``where[i]`` names entry i in errors) into an :class:`ExpressionList`.

    Entries that are the same expression up to their numeric literals (as a script writes one per
    link) share one template, built once by the safe parser with the literals as parameters; the
    rest (and every entry of a family smaller than FAMILY_MIN_MEMBERS) go through
    :func:`parse_expression`. Literals in an exponent, zeros and integers too large for a float stay
    part of the shared tree, so the limits on degrees and the refusal of a division by zero apply
    to the template as to any expression; the members' values are checked on a grid by the model
    (finite and real, :func:`proofs_check.model._check_periodic_family`). ``parameters`` as in
    :func:`parse_expression` (their names stay names in every template).
    """
    allowed = tuple(variables)
    params = dict(parameters or {})
    groups: dict[str, tuple[ast.AST, list[int], list[list]]] = {}
    singles: dict[int, sp.Expr] = {}
    for i, text in enumerate(texts):
        parsed = _skeleton(text) if isinstance(text, str) and len(text) <= MAX_LENGTH else None
        if parsed is None:
            singles[i] = parse_expression(text, variables=allowed, where=f"{where}[{i}]", parameters=params)
            continue
        key, tree, lits = parsed
        entry = groups.setdefault(key, (tree, [], []))
        entry[1].append(i)
        entry[2].append(lits)
    families = []
    for tree, members, lits in groups.values():
        first = members[0]
        # the first member is parsed in full: its errors are the family's structural errors
        parse_expression(texts[first], variables=allowed, where=f"{where}[{first}]", parameters=params)
        if len(members) < FAMILY_MIN_MEMBERS or not lits[0]:
            for i in members:
                singles[i] = parse_expression(texts[i], variables=allowed, where=f"{where}[{i}]", parameters=params)
            continue
        k = len(lits[0])
        lit_syms = tuple(sp.Symbol(f"_p{j}", real=True) for j in range(k))
        template = _build_checked(tree, allowed, f"{where}[{first}]", str(texts[first]),
                                  {**params, **{f"_p{j}": lit_syms[j] for j in range(k)}})
        exact = tuple(tuple(row) for row in lits)
        values = np.array([[float(x) for x in row] for row in lits], dtype=float)
        families.append(ExpressionFamily(template, lit_syms, values, exact, np.array(members)))
    return ExpressionList(len(texts), tuple(families), singles)


def _skeleton(text: str) -> tuple[str, ast.AST, list[Fraction]] | None:
    """(key, tree, literals): the tree with its parameterisable literals replaced by names ``_p0``..
    (key: its dump, equal for expressions that differ only in those literals), or None if the text
    does not parse (then :func:`parse_expression` reports why)."""
    try:
        tree = ast.parse(text.lstrip("\ufeff").strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    lits: list[Fraction] = []

    class Lift(ast.NodeTransformer):
        def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
            node.left = self.visit(node.left)
            if not isinstance(node.op, ast.Pow):  # exponents stay in the tree (degree limits)
                node.right = self.visit(node.right)
            return node

        def visit_Constant(self, node: ast.Constant) -> ast.AST:
            v = node.value
            if isinstance(v, bool) or not isinstance(v, (int, float)) or v == 0:
                return node
            if isinstance(v, int) and v.bit_length() > 1000 or isinstance(v, float) and not abs(v) <= 1e300:
                return node
            lits.append(Fraction(v) if isinstance(v, int) else Fraction(repr(v)))
            return ast.Name(id=f"_p{len(lits) - 1}", ctx=ast.Load())

    try:
        body = Lift().visit(tree.body)
    except RecursionError:
        return None
    return ast.dump(body), body, lits
