"""Flutter of the heated control surface through the FMUs (master/heated_flutter.py; issue 14
item 3, seed 6.1.3, Figures 6.8-6.11): the shipped scenario cruiser_elevon_flutter.toml (the
clamped elevon's aero and thermoelastic structure) with its heating scenario
cruiser_elevon_heating.toml (aero edge conditions, heating, thermal ROM).

* The cold boundary, found by the eigenvalues of the FMI linearisation (6th-order forward
  differences over 7 steps, (6.4)-(6.5)), against damping fitted to time simulations started
  on the critical root's eigenvector on both sides of it (seed Figures 6.10-6.11): the fitted
  damping ratios have the eigenvalues' signs and agree with them within 5 % + 5e-4 (the panel
  flutter test's tolerance: the fit's own error on a 0.5 s trace of a root this close to the
  axis). Measured (the transverse 15-mode basis): boundary Mach 5.1247; at 5.1 fitted
  +0.01280 against the eigenvalue's +0.01255, at 5.25 -0.04168 against -0.04181.
* Heated: the flutter Mach number at 150 s in flow 5-15 % below the cold one (the cold
  analysis above, shared by the module), each surface heated at its own Mach number from
  293.15 K. Measured with the ROM on the heating FMU's wall patches (`hsv heated-flutter
  cruiser_elevon_flutter --times 0 50 100 150`): 5.1247, 4.6813, 4.6165, 4.5802 (10.6 % lost
  at 150 s; the seed 78 %), and 4.8735 at 10 s, 4.7563 at 25 s (`--times 0 10 25`): monotone,
  no temporary rise at these times. With one wall temperature per heating station (until this session)
  the ROM under-heated the leading edge's titanium (547 K against its FE model's 1477 K at
  Mach 6, 50 s) and the surface lost 1.3 % (5.167 at 50 s, 5.060 at 150 s): the lower bound
  is what tells the two apart. 50 and 100 s are not flown here (the times cost a heating run
  per swept Mach number each).
The sweeps are two-point brackets about the boundaries (measured with the full sweep of the
scenario), refined to 0.5 % (Flutter.refine returns a value inside a bracket of linearised
points of both signs that narrow: the growth rises steeply just below the crossing, -0.90 1/s
at 5.10, -0.089 at 5.12); every linearisation costs 31 runs of the same two FMU instances
(fmi2Reset).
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


def test_each_point_takes_the_thermal_history_at_its_own_mach_number():
    """HeatedFlutter's changes (no FMUs): the swept Mach number and, after t = 0, the
    structure's coordinates of the history at that Mach number and exposure time."""
    from types import SimpleNamespace

    from hsv_cosim.master.heated_flutter import HeatedFlutter
    history = SimpleNamespace(hspec=SimpleNamespace(times=[0.0, 150.0]),
                              coordinates=lambda mach, k: {"panel.c[1]": 10.0 * mach + k})
    base = SimpleNamespace(path="f.toml", initial={"aero.Mach": 10.0})
    cold_, hot = (HeatedFlutter(base, None, _fspec(*COLD), history, k) for k in (0, 1))
    assert cold_.changes(5.2) == {"aero.Mach": 5.2}
    assert hot.changes(5.2) == {"aero.Mach": 5.2, "panel.c[1]": 53.0}


@pytest.fixture(scope="module")
def cold(scenario):
    """The cold analysis with its time-simulation checks (both tests read it)."""
    return Flutter(scenario, spec_of(scenario), _fspec(*COLD)).analyse(verify=True)


def _onset(result) -> float:
    onsets = [b.value for b in result.boundaries if b.kind == "onset"]
    assert len(onsets) == 1, result.boundaries
    return onsets[0]


def test_cold_boundary_agrees_with_time_simulation(cold):
    onset = _onset(cold)
    assert COLD[0] < onset < COLD[1]
    print(f"cold flutter Mach {onset:.4f} (seed 16.1)")
    below, above = cold.checks
    for c in cold.checks:
        print(f"  Mach {c.value:.4f}: damping fitted {c.fit.damping:+.5f}, eigenvalue "
              f"{c.eigen_damping:+.5f} (fit residual {c.fit.rms:.1e})")
        assert abs(c.fit.damping - c.eigen_damping) < 0.05 * abs(c.eigen_damping) + 5e-4
    assert below.eigen_damping > 0 > above.eigen_damping
    assert below.fit.damping > 0 > above.fit.damping


def test_heated_boundary_after_150_s_in_flow_lies_below_the_cold_one(scenario, cold):
    hspec = dataclasses.replace(HeatedSpec.of(scenario, [150.0]), range=HEATED)
    (heated,) = analyse(scenario, spec_of(scenario), _fspec(*COLD), hspec, verify=False)
    lost = 1.0 - heated.mach / _onset(cold)
    print(f"flutter Mach: cold {_onset(cold):.4f}, after 150 s in flow {heated.mach:.4f} "
          f"({100 * lost:.1f} % lost)")
    # measured (the full sweep of the scenario, brackets as here): cold 5.1247, 150 s 4.5802,
    # 10.6 % lost. The reference: the same FMU pair on the FE model's own temperatures (POD
    # coordinates of the FE run at each swept Mach number, tests/benchmarks/
    # elevon_fe_flutter.py) loses 10.1 % (4.6090). Bounds: 5-15 %, that reference +-5 points
    # (the ROM's LE titanium runs up to 4 % of its rise off the FE's, its shields 9 %): the
    # former station-mean ROM (1.3 %) fails the lower bound; the softening comes from the
    # leading-edge column's titanium (the mid-chord skins stay within 10 K of 293 K behind
    # the Min-K, tests/benchmarks/elevon_heated_layers.py), so this fails if the ROM starves
    # that titanium again, or overheats it by far.
    assert np.isfinite(heated.mach)
    assert 0.05 <= lost <= 0.15
