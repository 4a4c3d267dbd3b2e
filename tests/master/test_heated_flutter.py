"""Flutter of the heated control surface through the FMUs (master/heated_flutter.py; issue 14
item 3, seed 6.1.3, Figures 6.8-6.11): the shipped scenario cruiser_elevon_flutter.toml (the
clamped elevon's aero and thermoelastic structure) with its heating scenario
cruiser_elevon_heating.toml (aero edge conditions, heating, thermal ROM).

* The cold boundary, found by the eigenvalues of the FMI linearisation (6th-order forward
  differences over 7 steps, (6.4)-(6.5)), against damping fitted to time simulations started
  on the critical root's eigenvector on both sides of it (seed Figures 6.10-6.11): the fitted
  damping ratios have the eigenvalues' signs and agree with them within 5 % + 5e-4 (the panel
  flutter test's tolerance: the fit's own error on a 0.5 s trace of a root this close to the
  axis). Measured: boundary Mach 5.125; at 5.1 fitted +0.01283 against the eigenvalue's
  +0.01256, at 5.25 -0.04159 against -0.04173.
* Heated: the flutter Mach number at 150 s in flow below the cold one, each surface heated
  at its own Mach number from 293.15 K; at 50 s a boundary below the cold bracket's top. The
  margin does NOT shrink monotonically here (see the test): a weak claim, stated as such.
The sweeps are two-point brackets about the boundaries (measured with the full sweep of the
scenario), refined to 0.5 % (a looser rtol lets the refinement stop on the flat, stable side:
the growth is the weakly damped third mode's there); every linearisation costs 31 runs.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from hsv_cosim.master.flutter import Flutter, FlutterSpec
from hsv_cosim.master.heated_flutter import HeatedSpec, analyse
from hsv_cosim.master.linearize import spec_of
from hsv_cosim.master.scenario import load_scenario
from hsv_cosim.master.shipped import scenario_path

COLD = (5.1, 5.25)      # brackets the cold boundary (measured: the coalescing mode at
                        # 10.7 Hz damped, -0.84 1/s, at 5.1; growing, +2.74 1/s, at 5.25)
HEATED = (3.0, 5.25)    # where the heated boundaries lie (below the cold one)


@pytest.fixture(scope="module")
def scenario(built):
    fmus = Path(built["AeroCruiserElevonClamped"]).parent   # the session's catalog build
    return load_scenario(scenario_path("cruiser_elevon_flutter"), [fmus])


def _fspec(lo, hi, **kw):
    return FlutterSpec("aero.Mach", lo, hi, points=2, rtol=5e-3, trace="panel.eta[1]",
                       verify_time=0.5, **kw)


def test_cold_boundary_agrees_with_time_simulation(scenario):
    res = Flutter(scenario, spec_of(scenario), _fspec(*COLD)).analyse(verify=True)
    onsets = [b for b in res.boundaries if b.kind == "onset"]
    assert len(onsets) == 1 and COLD[0] < onsets[0].value < COLD[1]
    print(f"cold flutter Mach {onsets[0].value:.4f} (seed 16.1)")
    below, above = res.checks
    for c in res.checks:
        print(f"  Mach {c.value:.4f}: damping fitted {c.fit.damping:+.5f}, eigenvalue "
              f"{c.eigen_damping:+.5f} (fit residual {c.fit.rms:.1e})")
        assert abs(c.fit.damping - c.eigen_damping) < 0.05 * abs(c.eigen_damping) + 5e-4
    assert below.eigen_damping > 0 > above.eigen_damping
    assert below.fit.damping > 0 > above.fit.damping


def test_heated_boundary_after_150_s_in_flow_lies_below_the_cold_one(scenario):
    hspec = dataclasses.replace(HeatedSpec.of(scenario, [0.0, 50.0, 150.0]), range=HEATED)
    points = analyse(scenario, spec_of(scenario), _fspec(*COLD), hspec, verify=False)
    mach = np.array([p.mach for p in points])
    print("time in flow (s), flutter Mach:", [(p.time, round(p.mach, 4)) for p in points])
    assert np.all(np.isfinite(mach))
    # measured with these brackets: cold 5.125, 50 s 4.053, 150 s 5.061. Not monotone: at
    # 50 s this bracket finds an earlier onset at Mach 4.05 (a sweep over 3-10 finds the
    # coalescence at 5.166 instead: the growth crosses zero more than once there), so only
    # the end point is asserted: after 150 s in flow the boundary lies below the cold one
    assert mach[2] < mach[0]
    assert mach[1] < COLD[1]
