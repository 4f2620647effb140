"""proofs_check: the mathematics of massera-check.

Model, friction laws, symbolic derivations, numerics, certified enclosures, the claims registry and
results as data, for Gidoni & Margheri, *A Massera-type Theorem on relative-periodic solutions for a
second-order model of rectilinear locomotion*. No printing, no files, no argv: that is ``verify``'s job.

The layers, bottom first (``tests/test_layers.py`` keeps imports running downward):

1. ``results``, ``config``, ``errors``, ``symbols``, ``prose``, ``witnesses``, ``recheck``, ``parallel``:
   verdicts as data, run options, the error tree, the symbols, formulas in words, the witnesses of exact
   verdicts and their independent re-checker (python-flint, no sympy), the one process pool;
2. ``expressions``, ``friction``, ``model``: the safe parser, the friction laws, the crawler;
3. ``modelfile``, ``examples``, ``strategies``, ``paper``: model files, every named model, drawn
   models, the paper's statements as data;
4. ``dynamics``, ``certified``, ``hypotheses``: floating-point dynamics, ball arithmetic, (A1)-(A6);
5. ``prediction``, ``explore``, ``sweep``, ``description``, ``demos``, ``certificate``,
   ``family_continuation``: what the theorems predict for a model, the resonance search, sweeps, a
   model as printable data, the demos' computations, the certified gait, continuation in a parameter;
6. ``checks``: every check ``cfg -> Verdict``, by method and paper section;
7. ``claims``: the registry (claims, their checks, ``uses``).

The names a user of the library needs are importable from here; they load on first use, so that
``import proofs_check`` stays cheap::

    from proofs_check import load_model, find_cycle, floquet, check_hypotheses
    model = load_model("models/paper-ex-linear.toml")
    orbit = find_cycle(model)
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.2.0"

#: public name -> the module that defines it
_EXPORTS = {
    "CrawlerModel": "proofs_check.model",
    "InitialState": "proofs_check.model",
    "FrictionLaw": "proofs_check.friction",
    "load_model": "proofs_check.modelfile",
    "BUILTIN_MODELS": "proofs_check.examples",
    "simulate": "proofs_check.dynamics.simulate",
    "find_cycle": "proofs_check.dynamics.periodic",
    "PeriodicOrbit": "proofs_check.dynamics.periodic",
    "floquet": "proofs_check.dynamics.floquet",
    "gait": "proofs_check.dynamics.gait",
    "check_hypotheses": "proofs_check.hypotheses",
    "predict_and_confirm": "proofs_check.prediction",
    "all_claims": "proofs_check.claims",
    "run_claims": "proofs_check.claims",
    "RunConfig": "proofs_check.config",
    "Status": "proofs_check.results",
    "Verdict": "proofs_check.results",
    "ClaimResult": "proofs_check.results",
    "MasseraCheckError": "proofs_check.errors",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str) -> Any:
    """Load a public name from its module on first use (PEP 562)."""
    try:
        module = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'proofs_check' has no attribute {name!r}") from None
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
