"""Rigorous arithmetic: every enclosure the project certifies.

- :mod:`.interval`: floating-point interval arithmetic with outward rounding, and branch and bound
  over boxes of (t, v) (the hypotheses checker's certified infima and suprema);
- :mod:`.arbexpr`: sympy expressions as functions on arb / acb / arb_series (whitelist, never eval);
- :mod:`.taylor`: a rigorous Taylor integrator for linear ODEs with analytic coefficients;
- :mod:`.linear`: certified monodromy, multipliers, periodic state and geometric phase of viscous
  crawlers (Section 6), ``certify(model) -> CertifiedGait``;
- :mod:`.nonlinear`: a Krawczyk proof of a periodic orbit of a nonlinear crawler;
- :mod:`.constants`: the spectrum of P P^T and the thresholds of Section 7; alpha of ex:resonance.

The modules are imported where used (python-flint loads with the Arb-based ones only).

Paper: th:attractor_viscous, eq:linear_homogeneous, ex:linear, stmt:eig-PPT, hyp:stiffbody,
eq:delta_cond, stmt:res-alpha, th:Massera_red.
"""
