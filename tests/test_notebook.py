"""The teaching notebook examples/gait-explorer.ipynb runs top to bottom without a display (CI).

Executed with nbclient in the ``python3`` kernel of the interpreter running the tests (ipykernel in
the same environment: the ``test`` extra), with a timeout per cell; every cell must run without error.
"""

from __future__ import annotations

import pathlib
import time

import pytest

nbformat = pytest.importorskip("nbformat", reason="the notebook test needs the test extra (nbformat)")
nbclient = pytest.importorskip("nbclient", reason="the notebook test needs the test extra (nbclient)")
pytest.importorskip("ipykernel", reason="the notebook test needs the test extra (ipykernel)")
pytest.importorskip("ipywidgets", reason="the notebook test needs the test extra (ipywidgets)")

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "gait-explorer.ipynb"
#: seconds per cell at most, and for the whole notebook (the notebook must run fast headless)
CELL_TIMEOUT = 120
TOTAL_SECONDS = 60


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
    durations: dict[int, float] = {}
    began: dict[int, float] = {}

    def on_start(cell, cell_index):
        began[cell_index] = time.monotonic()

    def on_done(cell, cell_index, execute_reply):
        durations[cell_index] = round(time.monotonic() - began[cell_index], 1)

    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name=_python3_kernel(),
                                     resources={"metadata": {"path": str(tmp_path)}},
                                     on_cell_execute=on_start, on_cell_executed=on_done)
    start = time.monotonic()
    client.execute()  # raises CellExecutionError on the first cell that errors
    elapsed = time.monotonic() - start
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors, errors
    # every code cell ran, and the figures and the widget's first call produced output
    assert all(c.get("execution_count") for c in nb.cells if c.cell_type == "code")
    images = sum("image/png" in o.get("data", {}) or "image/gif" in o.get("data", {})
                 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert images >= 3
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "one fold-free branch" in text
    # the cells' time, not the kernel's start (measured: once in ~5 runs on a shared machine the
    # kernel took ~2 minutes to answer, with every cell as fast as ever); a factor 2 for load
    cells = sum(durations.values())
    assert cells < TOTAL_SECONDS * 2, (f"the cells took {cells:.0f} s (target {TOTAL_SECONDS} s; {elapsed:.0f} s "
                                       f"with the kernel's start); per cell {durations}")
