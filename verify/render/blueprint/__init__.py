"""The paper's blueprint: every claim as a node of its dependency graph, coloured by verdict and strength.

As in the blueprints of large formalisation projects, the picture shows at a glance where the weak
links are and what rests on them:

- **nodes**: one per claim, in the paper's order, grouped by section; shape by kind (:data:`SHAPES`),
  border and tint by verdict (:data:`VERDICT_COLOURS`), fill by strength (:data:`STRENGTH_FILL`:
  solid for a proof, a gradient for a finite range, a ring for named instances, no fill for
  evidence), a dagger on a claim ``conditional_on`` a gap or a major misprint;
- **edges**: from the registry's ``uses``, drawn from the claim used to the claim using it.

:func:`blueprint` builds the graph as data from the run's :class:`~verify.report.Report` (the
renderers' input); :func:`to_dot` writes it in Graphviz's language, which :mod:`verify.graphviz` has
``dot`` lay out (the one layout engine; no layout is computed here). :func:`render_html` is
reports/blueprint.html: the laid-out SVG inline, with inline scripts and styles (KaTeX for the
statements, vendored under ``assets/katex``) so the page works offline; clicking a node shows the
claim. :func:`model_blueprint` is the small graph of a model report (the results that apply to a
model and the hypotheses they need, coloured by the model's verdicts), :func:`model_to_dot` its DOT.

All of these are pure: text in, text out, no file and no subprocess (running ``dot`` and writing the
files is :mod:`verify.graphviz`'s).

Paper: every label (the graph of the claims and their ``uses``).
"""

from verify.render.blueprint.graph import (  # noqa: F401
                                           BLUEPRINT_CAPTION,
                                           CONDITIONAL_MARK,
                                           FILL_MEANING,
                                           FONT,
                                           SHAPES,
                                           STRENGTH_FILL,
                                           VERDICT_COLOURS,
                                           Blueprint,
                                           Edge,
                                           Node,
                                           blueprint,
                                           node_style,
                                           to_dot,
)
from verify.render.blueprint.model import MODEL_BLUEPRINT_CAPTION, ModelNode, model_blueprint, model_to_dot  # noqa: F401
from verify.render.blueprint.page import render_html, segments  # noqa: F401
