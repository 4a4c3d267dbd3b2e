"""The optimised terminal phase as a scenario start (builders/trajectory/terminal_start.py) and
flown by the autopilot (issue 16 item 3).

* the committed start fragment is what ``hsv trajectory --scenario-fragment`` generates now,
  within tolerances that let the NLP's last digits move, and its start is the optimiser's;
* a scenario starts from it with ``initial_from``: the fragment's values over the scenario's,
  its schedule unless the scenario gives one of the same input;
* the InletDrag FMU adds the seed's factor on the aero drag as the optimiser's polars do: the
  total force's drag is the factor times the aero force's, its lift and side force unchanged
  (wind axes built independently, by scipy's rotations);
* the full 37.47 s terminal phase, rigid (models_xml/scenarios/ic3x_terminal_rigid.toml: 6-DOF
  body, whole-vehicle aero, inlet drag, the autopilot on the optimised schedule): it ends
  within a stated distance of the optimiser's end point, the distance explained term by term
  by the point mass of (6.14)-(6.17) re-flown under the run's own alpha(t) (solve_ivp), with
  and without the lift and drag of the fins' trim deflection, and the autopilot tracks its
  command within a stated error.
"""
from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hsv_cosim.builders import ic3x_flight
from hsv_cosim.builders.trajectory import attribution, dynamics, family, terminal_start, tracking
from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.fmus.physics.inlet_drag import INLET_DRAG_FACTOR
from hsv_cosim.master import trim_scenario
from hsv_cosim.master.scenario import ScenarioError, load_scenario
from hsv_cosim.master.testing import run
from tests.fmi_host import Instance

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
    assert sorted(inputs) == sorted(committed["inputs"]) == ["autopilot.alpha_cmd",
                                                             "autopilot.q_cmd"]
    for name, fresh in inputs.items():
        old = committed["inputs"][name]
        assert old["interpolation"] == "linear"
        np.testing.assert_allclose(old["times"], fresh["times"], atol=1e-3)
        # alpha to 1e-5 rad; the pitch rate, alpha's difference over 1 ms, to 1e-4 rad/s
        tol = 1e-5 if name == "autopilot.alpha_cmd" else 1e-4
        np.testing.assert_allclose(old["values"], fresh["values"], atol=tol)
    for key in ("time_s", "range_m", "final_mach", "mass_kg", "x_cg_m", "drag_factor"):
        assert committed["trajectory"][key] == pytest.approx(record[key], rel=1e-6), key
    # the path the thermal ROMs are trained on: at the schedule's times, altitude to 0.1 m and
    # Mach to 1e-5 (the states' 1e-6 relative and the file's 2 and 6 decimals)
    path = committed["trajectory"]
    assert path["path_time_s"] == committed["inputs"]["autopilot.alpha_cmd"]["times"]
    np.testing.assert_allclose(path["path_alt_m"], record["path_alt_m"], atol=0.1)
    np.testing.assert_allclose(path["path_mach"], record["path_mach"], atol=1e-5)
    sample = family.sampled(representative.trajectory)
    np.testing.assert_allclose(path["path_alt_m"], np.interp(path["path_time_s"], sample["t"],
                                                             sample["alt"]), atol=1.0)


def test_path_record_is_the_atmosphere_point_by_point():
    """path_record calls us1976 once on all the path's altitudes: the same digits as one call
    per point (the 0-d array path it took before and the scalar float path alike), over the
    terminal phase's altitudes and speeds, 0 to 30 km and 400 to 3300 m/s."""
    rng = np.random.default_rng(7)
    n = 400
    h = np.concatenate([[0.0, 11000.0, 20000.0, 30000.0], rng.uniform(0.0, 30000.0, n)])
    v = rng.uniform(400.0, 3300.0, len(h))
    states = np.vstack([h, rng.uniform(0.0, 1e5, len(h)), v, rng.uniform(-1.0, 0.0, len(h))])
    times = list(np.arange(len(h)) * 0.1)
    rec = terminal_start.path_record(times, states)
    for a_of in (lambda x: us1976(np.float64(x)).a, lambda x: us1976(float(x)).a):
        mach = [round(float(vi / a_of(hi)), 6) for hi, vi in zip(h, v)]
        assert rec["path_mach"] == mach
    assert rec["path_alt_m"] == [round(float(x), 2) for x in h]
    assert rec["path_time_s"] == times


def test_a_run_stopping_on_its_window_grid_is_compared_where_it_ends(representative, committed):
    """A run on 10 ms windows stops at 37.46 s, short of the optimiser's 37.4697: it is compared
    with the optimiser's path at its last record (a run that flew the path exactly differs by
    round-off), not refused; without the path it is still refused, as a track that does not
    reach the time compared."""
    sample = family.sampled(representative.trajectory)
    t = np.arange(0.0, 37.46 + 1e-9, 0.01)
    track = {"t": t, **{k: np.interp(t, sample["t"], sample[k]) for k in ("alt", "range", "mach")},
             "alpha": np.interp(t, sample["t"], sample["alpha"]),
             "alpha_cmd": np.interp(t, sample["t"], sample["alpha"]), "delta": 0.0 * t}
    d = tracking.compare(track, committed["trajectory"], sample)
    assert d["t_compared"] == pytest.approx(37.46)
    assert abs(d["d_alt_m"]) < 1e-6 and abs(d["d_range_m"]) < 1e-6 and abs(d["d_mach"]) < 1e-9
    with pytest.raises(ValueError, match="outside the run"):
        tracking.compare(track, committed["trajectory"])


def test_pitch_rate_schedule_is_the_paths(representative, committed):
    """autopilot.q_cmd is the path's inertial pitch rate: the central difference of the pitch
    gamma + alpha of the re-integrated trajectory over 10 ms, less the sphere's V cos(gamma)/r,
    at the schedule's midpoints (inside the segments, where the control is smooth): within
    2e-4 rad/s (the rate's scale 0.03 rad/s; the difference's error on the quadratic control
    is below 1e-6 rad/s). Its first value is the body's initial pitch rate (to its rounding)."""
    tr = representative.trajectory
    table = committed["inputs"]["autopilot.q_cmd"]
    t, q = np.array(table["times"][1::2]), np.array(table["values"][1::2])
    sol, dt = tr.reintegrate().sol, 5e-3

    def pitch(s):
        return sol(s)[3] + tr.alpha_at(s)

    h, _, v, gamma = sol(t)
    want = (pitch(t + dt) - pitch(t - dt)) / (2 * dt) - v * np.cos(gamma) / (
        dynamics.R_EARTH + h)
    np.testing.assert_allclose(q, want, atol=2e-4)
    assert table["values"][0] == pytest.approx(committed["initial"]["body.omega_b0[2]"],
                                               abs=1e-7)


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
                        '[initial]\n"body.alt0" = 1000.0\n"autopilot.rate_max" = 2.0\n')
    sc = load_scenario(scenario)
    assert sc.initial["body.alt0"] == 22900.0          # the fragment's over the scenario's
    assert sc.initial["autopilot.rate_max"] == 2.0     # the scenario's own keys stay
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


def test_a_list_of_fragments_applies_in_order(tmp_path, committed):
    """initial_from = [start, trim]: the trim's values over the start's, the start's schedule
    kept; hsv trim writes the last and trims from the ones before it (the default scenario's
    start: the terminal fragment, then the flexible system's trim of the feed-forward)."""
    (tmp_path / "terminal").mkdir()
    (tmp_path / "terminal" / "start.toml").write_text(FRAGMENT.read_text(encoding="utf-8"))
    (tmp_path / "trim.toml").write_text('[initial]\n"autopilot.delta_trim" = 0.02\n')
    scenario = tmp_path / "s.toml"
    scenario.write_text('system = "x.ssd"\n'
                        'initial_from = ["terminal/start.toml", "trim.toml"]\n'
                        '[initial]\n"prop.phi" = 0.0\n[trim]\n')
    sc = load_scenario(scenario)
    assert sc.initial["autopilot.delta_trim"] == 0.02
    assert sc.initial["body.alt0"] == 22900.0 and sc.initial["prop.phi"] == 0.0
    assert sc.inputs == committed["inputs"]
    assert trim_scenario.default_fragment(sc) == tmp_path / "trim.toml"
    for bad in ('[]', '["terminal/start.toml", 1]'):
        scenario.write_text(f'system = "x.ssd"\ninitial_from = {bad}\n')
        with pytest.raises(ScenarioError, match="give a file name or a list of file names"):
            load_scenario(scenario)


def test_inlet_drag_fmu_scales_the_drag_alone(built):
    """At random attitudes and forces: the wind axes of the body axes are the body rotated by
    -alpha about y, then by beta about z (x_w along the velocity); in them the drag (-x_w) of
    F_aero + F is the factor times that of F_aero, lift (-z_w) and side force (y_w) the same,
    to round-off (1e-9 of the force)."""
    rng = np.random.default_rng(16)
    with Instance(built["InletDrag"]) as inst:
        inst.initialize()
        assert inst.get(["factor"])[0] == INLET_DRAG_FACTOR == 1.5
        for _ in range(20):
            force = rng.uniform(-5e4, 5e4, 3)
            alpha, beta = rng.uniform(-0.3, 0.3, 2)
            inst.set({"F_aero[1]": force[0], "F_aero[2]": force[1], "F_aero[3]": force[2],
                      "alpha": alpha, "beta": beta})
            extra = inst.get(["F[1]", "F[2]", "F[3]"])
            to_wind = Rotation.from_euler("YZ", [-alpha, beta]).inv()  # body -> wind axes
            before, after = to_wind.apply(force), to_wind.apply(force + extra)
            scale = np.linalg.norm(force)
            assert after[0] == pytest.approx(INLET_DRAG_FACTOR * before[0], abs=1e-9 * scale)
            np.testing.assert_allclose(after[1:], before[1:], atol=1e-9 * scale)
            assert inst.get(["D_aero"])[0] == pytest.approx(-before[0], abs=1e-9 * scale)


@pytest.fixture(scope="module")
def terminal_run(built, tmp_path_factory):
    """The shipped scenario, whole (1874 windows of 20 ms; about 1.5 min on a quiet core)."""
    res = run(REPO / "models_xml" / "scenarios" / "ic3x_terminal_rigid.toml",
              results_dir=tmp_path_factory.mktemp("terminal"),
              fmu_dirs=[Path(built["SixDofBody"]).parent])
    assert res.summary["stop_reached"], res.summary
    return res


def test_full_terminal_phase_ends_where_the_point_mass_says(built, terminal_run, committed,
                                                            representative):
    """End point at the optimiser's final time (37.47 s), measured: altitude +1271 m (not yet
    down), range +2026 m, Mach +0.281 against the optimiser's (0 m, 51.17 km, 3.166). The
    3-DOF optimiser's polars have the fins at 0; the 6-DOF trims with its fins at +0.4 to
    +1.05 deg (trailing edges down, against the nose-down moment of the negative alpha), whose
    lift (dC_L/d delta 2.8 at Mach 6 to 5.5 at Mach 3, on C_L about -0.6) the point mass lacks:
    less push-over, a flatter, higher dive in thinner air. The point mass re-flown under the
    run's own alpha(t) with that fin lift and drag lands where the run does (measured 2 m,
    9 m, Mach -0.012), and without it where the optimiser does (-8 m, -39 m, -0.002: the
    tracking error's part). Tolerances: against the fin-corrected point mass 100 m, 100 m,
    Mach 0.04 (what is left: the pitch dynamics, the fin increments linear in delta and
    sampled at 4 Mach numbers, the polars' spline); the remainder against the optimiser,
    the tracking error's share, 100 m, 300 m, Mach 0.02; against the optimiser itself the
    fin lift's shift with a margin of a half: 2 km, 3 km, Mach 0.45."""
    rec = committed["trajectory"]
    track = tracking.read_track(terminal_run.csv)
    d = tracking.compare(track, rec)
    assert abs(d["d_alt_m"]) < 2000.0 and abs(d["d_range_m"]) < 3000.0
    assert abs(d["d_mach"]) < 0.45
    vehicle = representative.trajectory.vehicle
    t_f = rec["time_s"]
    fins = attribution.fin_increments(built["AeroIc3xVehicle"])
    h, x, v, _ = attribution.point_mass_under(track, vehicle, t_f, fins)
    end = d["end"]
    assert abs(end["alt"] - h) < 100.0 and abs(end["range"] - x) < 100.0
    assert abs(end["mach"] - v / us1976(max(h, 0.0)).a) < 0.04
    h0, x0, v0, _ = attribution.point_mass_under(track, vehicle, t_f)
    assert abs(h0) < 100.0 and abs(x0 - rec["range_m"]) < 300.0
    assert abs(v0 / us1976(max(h0, 0.0)).a - rec["final_mach"]) < 0.02


def test_autopilot_tracks_the_optimised_schedule(terminal_run):
    """alpha_cmd - alpha over the whole phase with the gains scheduled on the dynamic pressure
    and the rate feedback on q - q_cmd, measured: RMS 0.031 deg, largest 0.137 deg at the end,
    where the command rises fastest (0.5 deg/s): the PI loop's lag on a ramp (0.23 s at the
    end's 8.5 times the cruise's qbar). 0.015 deg in the first 2 s and from 2 to 20 s. (With the
    phase-mean fixed gains and rate feedback on q: RMS 0.105, largest 0.53, 0.20 in the first
    2 s, 0.062 from 2 to 20 s.) Tolerances about three times the measured: RMS 0.1 deg, largest
    0.4 deg, 0.05 deg in the first 2 s and from 2 to 20 s; the fins stay inside their +-15 deg
    (measured 1.06 deg at most)."""
    track = tracking.read_track(terminal_run.csv)
    err = np.degrees(tracking.tracking_error(track))
    t = track["t"]
    assert np.sqrt(np.mean(err ** 2)) < 0.1 and np.max(np.abs(err)) < 0.4
    assert np.max(np.abs(err[t < 2.0])) < 0.05
    assert np.max(np.abs(err[(t >= 2.0) & (t <= 20.0)])) < 0.05
    assert np.max(np.abs(np.degrees(track["delta"]))) < 15.0
