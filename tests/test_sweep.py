"""Sweeps (proofs_check/sweep.py, ``verify sweep``): linearity of ex:linear's gait in its forcing,
agreement with ``verify cycle`` point by point, identical results serial / --jobs / Dask, the grid's
walk and blocks, the outputs (JSON, CSV, plot) and hostile grids."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from proofs_check.errors import MasseraCheckError
from proofs_check.modelfile import load_model, model_family
from proofs_check.prediction import gated_cycle_summary
from proofs_check.sweep import Axis, SweepError, blocks, grid, parse_axis, run_sweep, walk_order
from verify.cli import main

PARAM_FILE = Path(__file__).resolve().parent.parent / "models" / "ex-linear-param.toml"

#: a nonlinear three-block crawler with a non-scalar A_sh: Newton shooting, which the warm starts feed
NONLINEAR = """
period = 1
masses = [1, 1, 1]
stiffness = [[2, 1], [1, 2]]
rest_lengths = ["A*cos(2*pi*t)", "A*sin(2*pi*t)"]
friction = "v + c*v**3"

[parameters]
A = 0.5
c = 0.3
"""


@pytest.fixture(scope="module")
def nonlinear(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("sweep") / "nonlinear.toml"
    path.write_text(NONLINEAR, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def amplitude_sweep():
    return run_sweep(model_family(PARAM_FILE), [parse_axis("A=0:10:11")])


def test_mean_velocity_is_linear_in_the_forcing(amplitude_sweep) -> None:
    """ex:linear is linear: its gait is linear in the forcing amplitude A, so g*/T = c A."""
    sweep = amplitude_sweep
    assert all(p.found for p in sweep.points)
    A = np.array([p.parameters["A"] for p in sweep.points])
    mv = sweep.column("mean_velocity")
    slope = mv[5] / A[5]
    assert abs(slope) > 1e-3
    np.testing.assert_allclose(mv, slope * A, rtol=0, atol=1e-10 * abs(slope) * A.max())
    # the spectral radius does not depend on the forcing; no verdict changes along the grid
    assert np.ptp(sweep.column("spectral_radius")) < 1e-10
    assert sweep.varying == () and sweep.constant["hyp:A4"] == "holds"
    assert all(set(p.hypotheses) == {"hyp:A4", "hyp:stiffbody"} for p in sweep.points)
    assert "th:attractor_viscous" in sweep.points[0].theorems


def test_frequency_sweep_agrees_with_verify_cycle_point_by_point() -> None:
    sweep = run_sweep(model_family(PARAM_FILE), [parse_axis("w=4:8:3")])
    for p in sweep.points:
        cycle = gated_cycle_summary(load_model(PARAM_FILE, {"w": p.parameters["w"]}))
        assert p.found and cycle.found
        assert p.mean_velocity == pytest.approx(cycle.mean_velocity, rel=1e-9, abs=1e-12)
        assert p.spectral_radius == pytest.approx(cycle.spectral_radius, rel=1e-9)


def test_parallel_runs_equal_the_serial_run_point_for_point(nonlinear: Path) -> None:
    family = model_family(nonlinear)
    axes = [parse_axis("A=0.2:0.6:4")]
    serial = run_sweep(family, axes, block_points=2)
    assert all(p.found and p.method == "shooting" for p in serial.points)
    parallel = run_sweep(family, axes, block_points=2, jobs=2)
    assert parallel.to_dict() == serial.to_dict()


def test_a_dask_cluster_gives_the_serial_results(nonlinear: Path) -> None:
    distributed = pytest.importorskip("distributed")
    family = model_family(nonlinear)
    axes = [parse_axis("A=0.2:0.6:3"), parse_axis("c=0.1:0.3:2")]
    serial = run_sweep(family, axes, block_points=2)
    # tcp: an address must be tcp:// or tls:// (inproc://, the default without processes, is refused)
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1, protocol="tcp",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        on_cluster = run_sweep(family, axes, block_points=2, scheduler=client)
        by_address = run_sweep(family, axes, block_points=2, scheduler=cluster.scheduler_address)
    assert on_cluster.to_dict() == serial.to_dict() == by_address.to_dict()


def test_the_walk_is_a_snake_cut_into_blocks_independent_of_jobs() -> None:
    axes = [Axis("a", 0, 1, 3), Axis("b", 0, 1, 3)]
    assert walk_order(axes) == [0, 1, 2, 5, 4, 3, 6, 7, 8]
    assert blocks(axes, 4) == [[0, 1, 2, 5], [4, 3, 6, 7], [8]]
    assert grid(axes)[3] == {"a": 0.5, "b": 0.0}


def test_progress_is_reported_per_block(nonlinear: Path) -> None:
    seen = []
    run_sweep(model_family(PARAM_FILE), [parse_axis("A=0:1:3")], block_points=2, progress=lambda d, t: seen.append((d, t)))
    assert seen == [(2, 3), (3, 3)]


@pytest.mark.parametrize("text, match", [
    ("A=0:10:0", "COUNT = 0 must be between 1"),
    ("A=0:10:-3", "COUNT = -3 must be between 1"),
    ("A=0:10", "not of the form NAME=START:STOP:COUNT"),
    ("0:10:5", "not of the form"),
    ("A=0:10:2.5", "is not a whole number"),
    ("A=x:1:3", "the name 'x' is not allowed"),
    ("A=__import__('os'):1:3", "the function '__import__' is not allowed"),
])
def test_a_malformed_grid_is_refused(text: str, match: str) -> None:
    with pytest.raises(MasseraCheckError, match=match):
        parse_axis(text)


def test_grids_that_name_the_wrong_parameters_are_refused(tmp_path: Path) -> None:
    fam = model_family(PARAM_FILE)
    with pytest.raises(SweepError, match=r"--param Q: not a parameter .*\(its parameters: A, w, k\)"):
        run_sweep(fam, [parse_axis("Q=0:1:2")])
    with pytest.raises(SweepError, match="given twice"):
        run_sweep(fam, [parse_axis("A=0:1:2"), parse_axis("A=0:1:2")])
    with pytest.raises(SweepError, match="one or two --param"):
        run_sweep(fam, [parse_axis("A=0:1:2"), parse_axis("w=1:2:2"), parse_axis("k=1:2:2")])
    with pytest.raises(SweepError, match="either fixed or swept"):
        run_sweep(fam, [parse_axis("A=0:1:2")], fixed={"A": 1})
    with pytest.raises(SweepError, match="over the limit"):
        run_sweep(fam, [parse_axis("A=0:1:10000"), parse_axis("w=1:2:10000")])


def test_a_point_where_the_model_is_invalid_is_reported_not_raised() -> None:
    sweep = run_sweep(model_family(PARAM_FILE), [parse_axis("k=-1:1:2")])
    bad, good = sweep.points
    assert not bad.found and "stiffness" in bad.reason and bad.mean_velocity is None
    assert good.found


def test_cli_json_csv_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plot = tmp_path / "sweep.png"
    assert main(["sweep", str(PARAM_FILE), "--param", "A=0:2:3", "--set", "k=2", "--json", "--jobs", "1",
                 "--plot", str(plot)]) == 0
    out = json.loads(capsys.readouterr().out)["sweep"]
    assert out["parameters"] == [{"name": "A", "start": 0.0, "stop": 2.0, "count": 3}]
    assert [p["parameters"] for p in out["points"]] == [{"A": 0.0}, {"A": 1.0}, {"A": 2.0}]
    assert {"found", "mean_velocity", "spectral_radius", "hypotheses", "theorems"} <= set(out["points"][0])
    # --set k=2 reached every point: the cycle is ex:linear's with k = 2
    assert out["points"][1]["mean_velocity"] == pytest.approx(
        gated_cycle_summary(load_model(PARAM_FILE, {"k": 2, "A": 1})).mean_velocity, rel=1e-9)
    assert plot.read_bytes()[:4] == b"\x89PNG"
    assert main(["sweep", str(PARAM_FILE), "--param", "A=0:1:2", "--param", "w=6:7:2", "--csv", "--jobs", "1",
                 "--plot", str(tmp_path / "map.pdf")]) == 0
    rows = capsys.readouterr().out.strip().splitlines()
    assert rows[0].startswith("A,w,found,mean_velocity,spectral_radius,method") and len(rows) == 5
    assert (tmp_path / "map.pdf").read_bytes()[:4] == b"%PDF"


@pytest.mark.parametrize("argv, match", [
    (["cycle", str(PARAM_FILE), "--set", "Q=1"], "unknown parameter(s) Q"),
    (["cycle", str(PARAM_FILE), "--set", "A=abc"], "parameter A = 'abc': the name 'abc' is not allowed"),
    (["simulate", str(PARAM_FILE), "--periods", "1", "--set", "A"], "--set 'A': not of the form NAME=VALUE"),
    (["model", "paper:ex-linear", "--set", "A=1"], "unknown parameter(s) A (parameters of this model: none)"),
    (["sweep", str(PARAM_FILE), "--param", "A=0:10:0"], "COUNT = 0 must be between 1"),
    (["sweep", str(PARAM_FILE), "--param", "A=0:1:2", "--set", "t=1"], "unknown parameter(s) t"),
])
def test_cli_errors_are_one_line_and_exit_2(argv, match, capsys: pytest.CaptureFixture[str]) -> None:
    try:
        code = main(argv)
    except SystemExit as exc:  # a malformed --param is refused by its argparse type, while parsing
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("verify: error: ") and err.count("\n") == 1 and match in err


def test_set_overrides_on_cycle(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cycle", str(PARAM_FILE), "--set", "A=10", "--set", "w=2*pi", "--json"]) == 0
    at10 = json.loads(capsys.readouterr().out)["cycle"]["mean_velocity"]
    assert main(["cycle", str(PARAM_FILE), "--json"]) == 0
    at5 = json.loads(capsys.readouterr().out)["cycle"]["mean_velocity"]
    assert at10 == pytest.approx(2 * at5, rel=1e-10)
