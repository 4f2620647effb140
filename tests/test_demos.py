"""Tests of verify.demos: each demo writes its figures and explains with this run's numbers."""

from __future__ import annotations

import json
import pathlib

import pytest

from proofs_check.errors import MasseraCheckError
from verify.demos import DEMOS, DemoResult, run_demo
from verify.render.text import format_demo as render_demo
from verify.render.text import format_explore as render_explore
from verify.report import FigureRef


def _files(result: DemoResult, out: pathlib.Path) -> list[pathlib.Path]:
    paths = []
    for f in result.figures:
        if isinstance(f, FigureRef):
            paths += [out / (f.stem + ".png"), out / (f.stem + ".pdf")]
        else:
            paths.append(f)
    return paths


def _common(result: DemoResult, out: pathlib.Path, name: str) -> None:
    assert result.name == name and result.section == DEMOS[name].section and result.title
    assert 5 <= len(result.explanation.splitlines()) <= 12
    files = _files(result, out)
    assert files and all(p.is_file() and p.stat().st_size > 0 for p in files)
    assert all(p.name.startswith(f"demo-{name}-") for p in files)
    json.dumps(result.to_dict())
    assert result.explanation in render_demo(result)


def test_resonance(tmp_path):
    r = run_demo("resonance", tmp_path)
    _common(r, tmp_path, "resonance")
    v = r.values
    assert v["alpha"] == pytest.approx(v["alpha_paper"], rel=1e-6)  # sup |F| computed from the law
    assert v["lower_bound_slope"] == pytest.approx(0.41965, abs=1e-5)
    assert v["lower_bound_slope"] <= v["slope_at_peaks"] <= v["upper_bound_slope"]
    assert v["growing"] and v["a4_status"] == "fails"
    assert v["nonresonant_spectral_radius"] < 1
    assert v["nonresonant_late_amplitude"] == pytest.approx(v["nonresonant_cycle_amplitude"], rel=1e-3)
    assert f"{v['slope_at_peaks']:.4f}" in r.explanation and "0.4197" in r.explanation
    assert f"{v['nonresonant_spectral_radius']:.4f}" in r.explanation


def test_competent(tmp_path):
    r = run_demo("competent", tmp_path)
    _common(r, tmp_path, "competent")
    v = r.values
    assert v["mean_velocity"] == pytest.approx(0.19034, abs=1e-3)
    assert all(s == pytest.approx(v["mean_velocity"], abs=1e-4) for s in v["last_period_speeds"])
    # offsets converge (drift ~ rho^20) to constants that are not 0 (ex:linear's remark)
    assert all(abs(o) > 0.1 for o in v["offsets"]) and max(v["offset_drift"]) < 1e-6
    assert f"{v['mean_velocity']:.5f}" in r.explanation and "0.19034" in r.explanation
    assert any(isinstance(f, pathlib.Path) and f.suffix == ".gif" for f in r.figures)


def test_incompetent(tmp_path):
    r = run_demo("incompetent", tmp_path)
    _common(r, tmp_path, "incompetent")
    v = r.values
    assert abs(v["geometric_phase_viscous"]) < 1e-8
    assert v["geometric_phase_directional"] > 0.1
    assert v["travel"][1] > 100 * abs(v["travel"][0])
    assert f"{v['geometric_phase_viscous']:.1e}" in r.explanation
    assert f"{v['geometric_phase_directional']:.5f}" in r.explanation


def test_contraction(tmp_path):
    r = run_demo("contraction", tmp_path)
    _common(r, tmp_path, "contraction")
    v = r.values
    assert v["max_relative_increase"] <= 1e-8  # th:contrazione: E is non-increasing
    assert v["energy_identity_residual"] < 1e-8  # eq:dotEb integrated
    assert v["E_end"] < 1e-9 * v["E0"]
    # near the cycle E ~ distance^2 decays at twice the Floquet rate (5%: a fitted slope over 6 periods)
    assert v["fitted_rate"] == pytest.approx(v["predicted_rate"], rel=0.05)
    assert f"{v['fitted_rate']:.3f}" in r.explanation


def test_unknown_demo_lists_the_names(tmp_path):
    with pytest.raises(MasseraCheckError) as info:
        run_demo("resonnance", tmp_path)
    assert "resonance" in info.value.fix and all(name in info.value.fix for name in DEMOS)
    assert "did you mean 'resonance'" in info.value.one_line()


def test_render_explore_has_a_row_per_law():
    from proofs_check.explore import ExploreResult, Growth, LawOutcome, ResonantLaw

    out = LawOutcome(law=ResonantLaw(mu=0.1), t_end=100.0, periods=32, growth=Growth(1e-4, 1e-4, (75.0, 100.0), 59.9, 8, False),
                     peak_first=15.0, predicted_linear=60.0, predicted_harmonic=60.0, cycle_found=True,
                     cycle_amplitude=60.0, cycle_rms_amplitude=60.0, rms_bound_held=True, spectral_radius=0.85,
                     simulation_to_cycle=1e-3, classification="bounded")
    res = ExploreResult(1, 0, 2.0, 3.0, (out,), 0, (), "no candidate: test", "theory: test")
    text = render_explore(res)
    assert "0.1 v" in text and "bounded" in text and "no candidate: test" in text


def test_computations_live_in_proofs_check():
    # verify.demos only draws: each demo's computation is the proofs_check.demos function
    from proofs_check import demos as computed

    assert [DEMOS[n].compute for n in DEMOS] == [computed.resonance, computed.competent, computed.incompetent,
                                                 computed.contraction]


def test_contraction_computation_is_eq_defE():
    import numpy as np

    from proofs_check import demos as computed
    from proofs_check.dynamics.lyapunov import contraction_energy

    r = computed.contraction(periods=3, samples_per_period=10)
    assert r.t.shape == r.E.shape == r.kinetic.shape == (31,)
    # E = kinetic + elastic part, both >= 0; non-increasing (eq:dotEb) and the identity E + D = E(0)
    assert np.all(r.kinetic <= r.E * (1 + 1e-12))
    assert r.max_relative_increase <= 1e-8 and r.energy_identity_residual < 1e-8
    assert r.values()["E0"] == r.E0 and r.E0 > 0
    # E of two equal trajectories is 0: the formula is lyapunov.contraction_energy's
    y = np.vstack([np.sin(r.t)] * 5)
    np.testing.assert_allclose(contraction_energy(computed.cubic_chain(3), y, y), 0.0, rtol=0, atol=0)


def test_incompetent_computation_is_typed():
    from proofs_check import demos as computed

    r = computed.incompetent(periods=2)
    assert r.viscous_model and r.directional_model and len(r.runs) == 2
    assert abs(r.geometric_phase_viscous) < 1e-8 < r.geometric_phase_directional
    assert r.values()["travel"] == list(r.travel)
