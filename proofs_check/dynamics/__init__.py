"""The dynamics of a crawler model, in floating point.

- :mod:`.simulate`: integration of eqcrawl / eq:reduced and of the variational equation;
- :mod:`.periodic`: the T-periodic solution of eq:reduced (Newton shooting, the linear solver);
- :mod:`.floquet`: Floquet multipliers of the periodic solution;
- :mod:`.gait`: the relative-periodic gait: geometric phase (eq:reconstruction), mean velocity,
  convergence of other solutions to it;
- :mod:`.lyapunov`: the paper's Lyapunov function E (eq:defE) along computed solutions;
- :mod:`.trajectories`: sampled solutions and the data of the figures;
- :mod:`.continuation`: the cycle continued in a parameter (pseudo-arclength), folds, crossings.

Paper: eq:2n_system, eq:reduced, def:relativeperiodic, eq:reconstruction, eq:linear_homogeneous.
"""
