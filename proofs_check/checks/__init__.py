"""Every check of the paper's claims: a function ``cfg -> Verdict``, by method and paper section.

Checks import the concept layers (model, friction, dynamics, certified, hypotheses, examples) and
the bottom (results, config); never :mod:`proofs_check.claims`, which imports them.
"""
