"""proofs_check: the mathematics of massera-check.

Model, friction laws, symbolic derivations, numerics, certified enclosures, the claims registry and
results as data, for Gidoni & Margheri, *A Massera-type Theorem on relative-periodic solutions for a
second-order model of rectilinear locomotion*. No printing, no files, no argv: that is ``verify``'s job.
"""

__version__ = "0.1.0"
