"""The teaching notebook examples/gait-explorer.ipynb runs top to bottom without a display (CI).

Executed with nbclient in the ``python3`` kernel of the interpreter running the tests (ipykernel in
the same environment: the ``test`` extra), with a timeout per cell; every cell must run without error.
"""

from __future__ import annotations

import pathlib

import pytest

nbformat = pytest.importorskip("nbformat", reason="the notebook test needs the test extra (nbformat)")
nbclient = pytest.importorskip("nbclient", reason="the notebook test needs the test extra (nbclient)")
pytest.importorskip("ipykernel", reason="the notebook test needs the test extra (ipykernel)")
pytest.importorskip("ipywidgets", reason="the notebook test needs the test extra (ipywidgets)")

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "gait-explorer.ipynb"
#: a hang guard per cell, not a speed target (the cells take ~2 s each on 2 cores; their speed is
#: benchmarks/bench_notebook.py's, measured against a baseline in the same process): a cell that passes
#: it is stopped and the test fails with nbclient's CellTimeoutError
CELL_TIMEOUT = 600


def _python3_kernel() -> str:
    """Register this interpreter's kernel as ``python3`` for the current user if none is visible."""
    from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel

    try:
        KernelSpecManager().get_kernel_spec("python3")
    except NoSuchKernel:
        from ipykernel.kernelspec import install

        install(user=True, kernel_name="python3")
    return "python3"


def test_notebook_runs_headless_without_errors(tmp_path, monkeypatch):
    monkeypatch.setenv("MPLBACKEND", "Agg")  # no display, whatever the user's matplotlibrc says
    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name=_python3_kernel(),
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # raises CellExecutionError on the first cell that errors
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors, errors
    # every code cell ran, and the figures and the widget's first call produced output
    assert all(c.get("execution_count") for c in nb.cells if c.cell_type == "code")
    images = sum("image/png" in o.get("data", {}) or "image/gif" in o.get("data", {})
                 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert images >= 3
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "one fold-free branch" in text
