"""The figures of the per-model report: the crawler, solutions, convergence (or growth), phase portrait.

The samples come from :func:`proofs_check.dynamics.trajectories.model_figure_data`; the drawing from
:mod:`verify.figures`.

Paper: fig:crawler, fig:linear (the same panels for any model), th:Massera_red.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from proofs_check.dynamics.trajectories import FIGURE_MAX_SHAPE_ROWS, FIGURE_PERIODS, model_figure_data
from proofs_check.model import CrawlerModel
from proofs_check.prediction import Prediction
from verify.figures import fig_convergence, fig_crawler, fig_linear, fig_phase
from verify.report import FigureRef


def write_figures(model: CrawlerModel, pred: Prediction, fig_dir: Path, root: Path) -> list[FigureRef]:
    """Crawler, solutions (shape, barycentre), convergence (or growth), phase portrait with the cycle.

    Paper: fig:crawler, fig:linear (the same panels for this model), th:Massera_red.
    """
    name, T, n = model.name, model.T, model.n
    refs = [fig_crawler(model, fig_dir / "crawler", label="fig:model-crawler", title=f"The crawler {name}",
                        caption=f"n = {n} blocks with their masses, joined by active elastic links.", root=root)]
    # model_figure_data (proofs_check.dynamics, below prediction) reads the prediction as JSON data
    data = model_figure_data(model, pred.to_dict())
    trajs = [{"t": s.t, "z": s.z[:FIGURE_MAX_SHAPE_ROWS], "xbar": s.barycentre, "xbar_dot": s.barycentre_velocity,
              "label": f"solution {s.index}"} for s in data.solutions]
    if trajs:
        refs.append(fig_linear(trajs, fig_dir / "solutions",
                               period=T, label="fig:model-solutions", title=f"Solutions of {name}",
                               caption=(f"{len(trajs)} solutions over {FIGURE_PERIODS} periods: shape z(t) (at most "
                                        f"{FIGURE_MAX_SHAPE_ROWS} components), barycentre position and velocity, "
                                        "and the velocity on the last two periods."), root=root))
    att = pred.attraction
    done = [r for r in att.runs if r.completed]
    if done:
        L = min(len(r.distances) for r in done)
        refs.append(fig_convergence(T * np.arange(L), {f"start {k}": np.array(r.distances[:L])
                                                       for k, r in enumerate(done, start=1)},
                                    fig_dir / "convergence", ylabel=r"$|\eta(jT) - \eta^*|_\infty$",
                                    rate=att.expected_rate, label="fig:model-convergence",
                                    title=f"Convergence to the cycle of {name}",
                                    caption=("Distance of forward solutions of eq:reduced to the cycle at t = jT; "
                                             "dashed: the Floquet rate -log(rho)/T."), root=root))
    elif pred.growth.completed:
        per = np.array(pred.growth.max_abs_z_per_period)
        refs.append(fig_convergence(T * np.arange(len(per)), {"max |z| over the period": per}, fig_dir / "growth",
                                    ylabel=r"$\max |z|$", label="fig:model-growth", title=f"Growth of the shape of {name}",
                                    caption="No cycle was found: max |z| over each period of the horizon run.", root=root))
    if data.solutions:
        zs = np.array([s.z[0] for s in data.solutions])
        zd = np.array([s.v[1] - s.v[0] for s in data.solutions])
        refs.append(fig_phase(zs, zd, fig_dir / "phase", cycle=data.cycle_shape, label="fig:model-phase",
                              title=f"Phase portrait of {name}",
                              caption=("The first shape component z_1 against its velocity v_2 - v_1 for the drawn "
                                       "solutions" + ("; black: the cycle." if data.cycle_shape is not None else ".")),
                              root=root))
    import shutil

    from verify.graphviz import write_model_blueprint_figures
    from verify.render.blueprint import MODEL_BLUEPRINT_CAPTION

    if shutil.which("dot") is None:  # Graphviz is optional for a model report (the CI installs it)
        return refs
    write_model_blueprint_figures(pred.hypotheses, pred.theorems, fig_dir, name="blueprint-model")
    refs.append(FigureRef(label="blueprint-model", stem=f"{fig_dir.relative_to(root).as_posix()}/blueprint-model",
                          title=f"The paper's results for {name}", caption=MODEL_BLUEPRINT_CAPTION))
    return refs
