"""Symbolic (sympy) checks of the paper's algebraic claims, one module per paper section.

Each ``check_xxx(cfg) -> Verdict`` recomputes a claim as printed; the predicate it calls (``*_holds``,
``*_residual``) takes the statement as an argument, so tests can feed altered statements to it.
Sections: model (2), relative (3), massera and resonance (4), bound (5), viscous (6), stiff and stiff_barycentre (7),
appendix (A); :mod:`.algebra` holds the paper's symbolic objects they share.
"""
