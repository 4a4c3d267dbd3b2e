"""The optimised terminal phase as a scenario start (builders/trajectory/terminal_start.py) and
flown by the autopilot (issue 16 item 3).

* the committed start fragment is what ``hsv trajectory --scenario-fragment`` generates now,
  within tolerances that let the NLP's last digits move, and its start is the optimiser's;
* a scenario starts from it with ``initial_from``: the fragment's values over the scenario's,
  its schedule unless the scenario gives one of the same input.
"""
from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from hsv_cosim.builders import ic3x_flight
from hsv_cosim.builders.trajectory import dynamics, family, terminal_start
from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.master.scenario import ScenarioError, load_scenario

REPO = Path(__file__).resolve().parents[2]
FRAGMENT = REPO / terminal_start.FRAGMENT


@pytest.fixture(scope="module")
def committed():
    return tomllib.loads(FRAGMENT.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def representative(built, tmp_path_factory):
    """The representative case as the command solves it (its default polar grid and segments;
    the polars evaluated through the session's AeroIc3xVehicle)."""
    vehicle = family.vehicle_from_fmu(built["AeroIc3xVehicle"], tmp_path_factory.mktemp("pol"))
    return family.solve_case(vehicle, *family.REPRESENTATIVE, n_segments=30)


def test_committed_fragment_is_a_fresh_generation(built, representative, committed):
    """Tolerances: the NLP stops at SLSQP's ftol 1e-10 (stationarity ~1e-6), so its last digits
    move between machines and BLAS kernels; the collocated states move by far less than the
    1e-6 relative allowed on the start, 1e-5 rad on the schedule's alpha (5e-4 deg) and 1e-3 s
    on its times. The pitch trim is found to 1e-12 rad; 1e-7 rad covers the FMU's round-off."""
    initial, inputs, record = terminal_start.fragment_tables(representative,
                                                             built["AeroIc3xVehicle"])
    assert sorted(committed["initial"]) == sorted(initial)
    for key, value in initial.items():
        assert committed["initial"][key] == pytest.approx(value, rel=1e-6, abs=1e-7), key
    (name, fresh), = inputs.items()
    old = committed["inputs"][name]
    assert name == "autopilot.alpha_cmd" and old["interpolation"] == "linear"
    np.testing.assert_allclose(old["times"], fresh["times"], atol=1e-3)
    np.testing.assert_allclose(old["values"], fresh["values"], atol=1e-5)
    for key in ("time_s", "range_m", "final_mach", "mass_kg", "x_cg_m", "drag_factor"):
        assert committed["trajectory"][key] == pytest.approx(record[key], rel=1e-6), key


def test_fragment_starts_where_the_optimiser_does(committed):
    """The body's start is the optimiser's: Mach 6 at 22.9 km in the 1976 atmosphere, level
    (pitch = gamma + alpha with gamma 0), at the schedule's first alpha; the mass it assumed is
    the terminal-phase mass of builders/ic3x_flight.py (seed Table 5.3, reserve fuel)."""
    ini, rec = committed["initial"], committed["trajectory"]
    alpha0 = committed["inputs"]["autopilot.alpha_cmd"]["values"][0]
    u, w = ini["body.v_b0[1]"], ini["body.v_b0[3]"]
    assert math.atan2(w, u) == pytest.approx(alpha0, abs=1e-6)
    assert ini["body.euler0[2]"] == pytest.approx(alpha0, abs=1e-6)
    assert math.hypot(u, w) == pytest.approx(6.0 * us1976(22900.0).a, rel=1e-8)
    assert ini["body.alt0"] == 22900.0 and ini["body.earth_model"] == 1
    assert rec["mass_kg"] == dynamics.MASS_TERMINAL == ic3x_flight.MASS_PROPERTIES[
        "reserve_fuel"][0]
    assert rec["x_cg_m"] == ic3x_flight.MASS_PROPERTIES["reserve_fuel"][1]
    # the pitch rate: the path's initial curvature, gamma' = (L/m - g + V^2/r)/V below zero
    # (alpha < 0 pushes over), less the sphere's V/r (2.8e-4 rad/s): about -1 deg/s
    assert -0.03 < ini["body.omega_b0[2]"] < -0.005
    # the feed-forward holds the nose down against the stable vehicle: trailing edges down
    assert 0.0 < ini["autopilot.delta_trim"] < math.radians(5.0)


def test_a_scenario_starts_from_the_fragment(tmp_path, committed):
    (tmp_path / "terminal").mkdir()
    (tmp_path / "terminal" / "start.toml").write_text(FRAGMENT.read_text(encoding="utf-8"))
    scenario = tmp_path / "s.toml"
    scenario.write_text('system = "x.ssd"\ninitial_from = "terminal/start.toml"\n'
                        '[initial]\n"body.alt0" = 1000.0\n"autopilot.k_p" = 2.0\n')
    sc = load_scenario(scenario)
    assert sc.initial["body.alt0"] == 22900.0          # the fragment's over the scenario's
    assert sc.initial["autopilot.k_p"] == 2.0          # the scenario's own keys stay
    assert sc.inputs == committed["inputs"]
    # a schedule of the same input in the scenario is the scenario's
    scenario.write_text(scenario.read_text().replace(
        "[initial]", '[inputs."autopilot.alpha_cmd"]\ntimes = [0.0]\nvalues = [0.01]\n'
                     '[initial]'))
    assert load_scenario(scenario).inputs["autopilot.alpha_cmd"]["values"] == [0.01]
    (tmp_path / "terminal" / "start.toml").write_text('[initial]\n"a.b" = 1.0\n[inputs]\n'
                                                      '"a.c" = 2.0\n')
    with pytest.raises(ScenarioError, match=r"start\.toml.*\[inputs\] holds one table"):
        load_scenario(scenario)
