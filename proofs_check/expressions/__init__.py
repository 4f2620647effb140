"""Safe parsing of the expression strings in model files: parsed, never ``eval``-ed.

- :mod:`.limits`: the size limits (MAX_*), their measurement after sympy's folding
  (:func:`measure_expression`), and the safe display of raw input in messages (:func:`show`);
- :mod:`.builder`: the whitelist (variables, functions, constants) and the builder of the sympy
  expression from a syntax tree, node by node;
- :mod:`.parsing`: the entry points :func:`parse_expression` (cached), :func:`parse_constant` and
  :func:`parse_statement`;
- :mod:`.lists`: lists of expressions that differ only in their numbers (generated model files):
  :class:`ExpressionFamily`, :class:`ExpressionList`, :func:`parse_expression_list`.

The text is parsed by :func:`ast.parse` into a syntax tree, every node is checked against a
whitelist, and the sympy expression is built node by node from the whitelisted constructors. Nothing
from the file is ever handed to ``eval``, ``exec``, ``sympify`` or ``parse_expr``, so a model file
cannot run code: names, attributes, subscripts, strings, lambdas, comprehensions and keyword
arguments are rejected before anything is evaluated.
"""

from proofs_check.expressions.builder import CONSTANTS, FUNCTIONS, VARIABLES
from proofs_check.expressions.limits import (
    MAX_CONSTANT_DIGITS,
    MAX_DEGREE,
    MAX_DEPTH,
    MAX_EXPONENT,
    MAX_LENGTH,
    MAX_MAGNITUDE,
    MAX_NODES,
    measure_expression,
    show,
)
from proofs_check.expressions.lists import FAMILY_MIN_MEMBERS, ExpressionFamily, ExpressionList, parse_expression_list
from proofs_check.expressions.parsing import PARSE_CACHE_SIZE, parse_constant, parse_expression, parse_statement

__all__ = [
    "MAX_LENGTH", "MAX_DEPTH", "MAX_MAGNITUDE", "MAX_EXPONENT", "MAX_DEGREE", "MAX_NODES", "MAX_CONSTANT_DIGITS",
    "show", "VARIABLES", "FUNCTIONS", "CONSTANTS", "parse_expression", "PARSE_CACHE_SIZE", "ExpressionFamily",
    "ExpressionList", "FAMILY_MIN_MEMBERS", "parse_expression_list", "parse_statement", "parse_constant",
    "measure_expression",
]
