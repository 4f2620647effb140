"""Benchmark of the certified enclosures: Example ex:linear's monodromy and gait, Section 7's spectra,
and the Krawczyk certificates of nonlinear gaits.

Prints wall time and the largest radii against the targets (baseline: certified
ex:linear in < 30 s with monodromy radii <= 1e-12 and gait radii <= 1e-10) and of the nonlinear gaits (the
non-resonant example and models/three-block-cubic.toml: state radius <= 1e-8 in <= 60 s each).

    PYTHONPATH=. python3 benchmarks/bench_certified.py     (or after pip install -e .)
"""

from __future__ import annotations

import time
from pathlib import Path

from proofs_check.certified.constants import certify_spectrum
from proofs_check.certified.linear import certify, max_radius
from proofs_check.certified.nonlinear import krawczyk_periodic_orbit
from proofs_check.examples import ex_linear, ex_nonresonant
from proofs_check.modelfile import load_model

#: the targets of the linear certificate
BASELINE_SECONDS = 30.0
MONODROMY_RADIUS = 1e-12
GAIT_RADIUS = 1e-10
#: the targets of the nonlinear gaits
NONLINEAR_SECONDS = 60.0
NONLINEAR_RADIUS = 1e-8
THREE_BLOCK_FILE = Path(__file__).resolve().parents[1] / "models" / "three-block-cubic.toml"


def bench_nonlinear(model) -> None:
    t0 = time.perf_counter()
    orbit = krawczyk_periodic_orbit(model)
    seconds = time.perf_counter() - t0
    d = orbit.to_dict()
    rho = d["spectral_radius"]
    print(f"{model.name}: {'proved' if orbit.proved else 'NOT proved'} in {seconds:.3f} s (baseline "
          f"{NONLINEAR_SECONDS:g} s); box flow {orbit.steps} steps of order {orbit.order}, point flow "
          f"{orbit.point_steps} steps of order {orbit.point_order}")
    print(f"  periodic state max radius {max_radius(orbit.state):.2e}  (target <= {NONLINEAR_RADIUS:g})")
    print(f"  geometric phase           {d['geometric_phase']['mid']:.15f} radius {d['geometric_phase']['rad']:.2e}")
    print(f"  mean velocity             {d['mean_velocity']['mid']:.15f} radius {d['mean_velocity']['rad']:.2e}")
    print(f"  spectral radius <=        {rho['mid'] + rho['rad']:.15f} ({orbit.spectral_method})")


def main() -> None:
    t0 = time.perf_counter()
    gait = certify(ex_linear())
    seconds = time.perf_counter() - t0
    mono = max_radius(gait.monodromy)
    state = max_radius((*gait.z0, *gait.v0))
    phase = max_radius(gait.geometric_phase)
    d = gait.to_dict()
    print(f"ex:linear certified in {seconds:.3f} s (baseline {BASELINE_SECONDS:g} s); "
          f"{gait.steps} steps of Taylor order {gait.order}, largest step tail {gait.max_tail:.2e}")
    print(f"  monodromy max radius      {mono:.2e}  (target <= {MONODROMY_RADIUS:g})")
    print(f"  periodic state max radius {state:.2e}  (target <= {GAIT_RADIUS:g})")
    print(f"  geometric phase           {d['geometric_phase']['mid']:.15f} radius {phase:.2e}")
    print(f"  mean velocity             {d['mean_velocity']['mid']:.15f} radius {max_radius(gait.mean_velocity):.2e}")
    print(f"  spectral radius <=        {d['spectral_radius']['mid'] + d['spectral_radius']['rad']:.15f} "
          f"({gait.spectral_method})")
    print(f"  det Phi(T) radius {max_radius(gait.det_monodromy):.2e}; Liouville e^-4 consistent: "
          f"{gait.liouville_consistent}")
    t0 = time.perf_counter()
    ok = all(certify_spectrum(n) is not None for n in range(2, 51))
    print(f"spectra of P P^T, n = 2..50, certified: {ok} in {time.perf_counter() - t0:.3f} s")
    bench_nonlinear(ex_nonresonant())
    bench_nonlinear(load_model(THREE_BLOCK_FILE))


if __name__ == "__main__":
    main()
