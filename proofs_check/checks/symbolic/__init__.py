"""Symbolic (sympy) checks of the paper's algebraic claims, one module per section of the paper.

Each ``check_xxx(cfg) -> Verdict`` recomputes a claim as printed; the predicate it calls (``*_holds``,
``*_residual``) takes the statement as an argument, so tests can feed altered statements to it.
"""
