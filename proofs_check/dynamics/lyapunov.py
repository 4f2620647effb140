"""The paper's Lyapunov function E evaluated along computed solutions.

E(z, zeta, v, w) = ||v - w||_M^2 / 2 + ||z - zeta||_{A_sh}^2 / 2 (eq:defE, with the norms read with
their square roots, stmt:norm-M): the distance of two solutions of eq:reduced that th:contrazione
shows is non-increasing.

Paper: eq:defE, eq:dotEb, th:contrazione.
"""

from __future__ import annotations

import numpy as np

from proofs_check.model import CrawlerModel


def contraction_energy(model: CrawlerModel, ya: np.ndarray, yb: np.ndarray) -> np.ndarray:
    """E of eq:defE between two reduced trajectories ``ya``, ``yb`` of shape (2n-1, K); shape (K,).

    Paper: eq:defE.
    """
    n = model.n
    dz, dv = ya[: n - 1] - yb[: n - 1], ya[n - 1:] - yb[n - 1:]
    kinetic = 0.5 * np.sum(model.m[:, None] * dv**2, axis=0)
    elastic = 0.5 * np.sum(dz * model.apply_Ash(dz), axis=0)
    return kinetic + elastic
