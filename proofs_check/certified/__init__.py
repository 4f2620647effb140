"""Certified enclosures in ball arithmetic (python-flint / Arb): monodromy, gait and constants.

- :mod:`.arbexpr`: sympy expressions as functions on arb / acb / arb_series (whitelist, never eval).
- :mod:`.taylor`: a rigorous Taylor integrator for linear ODEs with analytic coefficients.
- :mod:`.linear`: certified monodromy, multipliers, periodic state and geometric phase of viscous
  crawlers (Section 6), ``certify(model) -> CertifiedGait``.
- :mod:`.constants`: the spectrum of P P^T and the thresholds of Section 7; alpha of ex:resonance.
- :mod:`.checks`: the certified checks ``cfg -> Verdict`` for the claims registry.

Paper: th:attractor_viscous, eq:linear_homogeneous, ex:linear, stmt:eig-PPT, hyp:stiffbody,
eq:delta_cond, stmt:res-alpha.
"""

from proofs_check.certified.linear import CertifiedGait, certify

__all__ = ["CertifiedGait", "certify"]
