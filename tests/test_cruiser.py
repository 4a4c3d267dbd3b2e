"""The AFRL cruiser's shipped systems (issue 12 items 2, 5): the scenarios check clean and each
starts in its own trim (hsv trim of its [trim] table; the fragments' residual accelerations
through freshly built FMUs below the trim tolerance, and the trim holding until the elevon
step), the partitioned and monolithic trims agree as the seed's (6.1.1: rigid, and flexible:
the elastic fuselage in both), a short run of each converges in every window, and the
partitioned vehicle (fuselage aero and the fuselage's free modes, elevons as
displacement-driven sub-bodies mounted on it, rigid rudders) pitches as the flexible
monolithic one (one whole-vehicle aero dataset deformed by the fuselage modes, surfaces rigid)
does (seed 6.1.2, Figures 6.3-6.6): pitch angle and pitch rate RMSE between the two; rigid
(cruiser_partitioned_rigid against cruiser_monolithic) the two are the same vehicle to 1e-4.

The scenarios run 3 s (seed 6.1.2); the tests run the first SHORT_STOP of them (the elevon step
at 0.1 s inside), which takes about a minute for the three: the 3 s runs of the two the seed
compares, their figures and wall times are tests/benchmarks/compare_cruiser.py's.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy.util import read_csv

from hsv_cosim.builders.structures.beam import CRUISER_FUSELAGE as TABLE_5_1
from hsv_cosim.master.scenario import run_scenario
from hsv_cosim.master.shipped import scenarios_dir
from hsv_cosim.master.system_check import check_scenario
from hsv_cosim.master.trim_fragment import read_fragment
from hsv_cosim.master.trim_scenario import start_residuals
from tests.benchmarks.compare_cruiser import pitch_rmse

#: the shipped cruiser scenarios (cruiser_<variant>.toml): each with a [trim] table, and the
#: residuals its trim zeroes
RIGID_BODY = {"body.a_b[1]", "body.a_b[3]", "body.omegadot_b[2]"}
FUSELAGE = {"struct.eta_dot[1]", "struct.eta_dot[2]", "struct.eta_dot[3]"}
TRIMMED = {"monolithic": RIGID_BODY,
           "monolithic_flexible": RIGID_BODY | FUSELAGE,
           "partitioned": RIGID_BODY | FUSELAGE | {"struct_elevon_l.d_dot[1]",
                                                   "struct_elevon_r.d_dot[1]"},
           "partitioned_rigid": RIGID_BODY,
           "partitioned_rigid_surfaces": RIGID_BODY | FUSELAGE}
VARIANTS = tuple(TRIMMED)
SHORT_STOP = 0.2    # s: 200 aeroelastic windows, the elevon step at 0.1 s inside
STEP_TIME = 0.1     # s: the open-loop elevon step of both scenarios


def _short_scenario(variant: str, folder: Path) -> Path:
    """A copy of the shipped scenario that stops at SHORT_STOP (paths made absolute)."""
    where = scenarios_dir().as_posix()
    text = (scenarios_dir() / f"cruiser_{variant}.toml").read_text()
    text = text.replace('system = "../', f'system = "{scenarios_dir().parent.as_posix()}/')
    text = text.replace('initial_from = "trim/', f'initial_from = "{where}/trim/')
    text = text.replace("stop = 3.0 ", f"stop = {SHORT_STOP} ")
    path = folder / f"cruiser_{variant}_short.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def short_runs(built, tmp_path_factory):
    """{variant: results} of each cruiser scenario run to SHORT_STOP through the built FMUs."""
    fmu_dir = Path(built["SixDofBody"]).parent
    tmp = tmp_path_factory.mktemp("cruiser")
    out = {}
    for v in VARIANTS:
        path = _short_scenario(v, tmp)
        summary = run_scenario(path, tmp / f"{v}.csv", progress=False, fmu_dirs=[fmu_dir])
        out[v] = (summary, read_csv(summary["results"]))
    return out


@pytest.mark.parametrize("variant", VARIANTS)
def test_the_cruiser_systems_check_without_errors(built, variant):
    findings = check_scenario(scenarios_dir() / f"cruiser_{variant}.toml",
                              [Path(built["SixDofBody"]).parent])
    errors = [str(f) for f in findings if f.severity == "error"]
    assert not errors, errors


@pytest.mark.parametrize("variant", VARIANTS)
def test_a_short_cruiser_run_converges_in_every_window(short_runs, variant):
    summary, _ = short_runs[variant]
    assert summary["stop_reached"]
    failed = [o.detail for o in summary["expectations"] if not o.passed]
    assert summary["expectations"] and not failed, failed   # the scenario's converged = true


@pytest.mark.parametrize("variant", VARIANTS)
def test_the_cruiser_starts_in_its_own_trim(built, variant):
    """The committed fragment (hsv trim of the scenario's [trim] table), through freshly built
    FMUs as hsv run starts it, evaluated as the trim evaluates (the partitioned vehicle: one
    window of its plan, the elevons relaxed to their static deflection, then rolled back): the
    residual accelerations below the trim tolerance, 1e-9 (a fragment left stale by a change of
    the system, its plan or its FMUs fails). Measured (before the fuselage became elastic; the
    elastic-fuselage fragments pass, their values not recorded): monolithic 1.9e-14, partitioned 4.2e-13
    (the trim's own cost 5.7e-16; this evaluation starts from the fragment's values, the trim's
    from the system's, and the interface loop converges each to within its 1e-5 m, a
    difference not traced further), rigid partitioned 1.5e-14."""
    path = scenarios_dir() / f"cruiser_{variant}.toml"
    got, cost, spec = start_residuals(path, [Path(built["SixDofBody"]).parent])
    assert cost < spec.tolerance, (got, "regenerate: hsv trim "
                                   f"models_xml/scenarios/cruiser_{variant}.toml")
    assert set(got) == TRIMMED[variant]


def _trim(variant: str) -> dict:
    """The committed trim of a cruiser scenario: {variable: value} of its fragment's record."""
    return read_fragment(scenarios_dir() / "trim" / f"cruiser_{variant}.trim.toml")["trim"][
        "variables"]


def test_partitioned_and_monolithic_trims_agree_as_the_seeds():
    """Seed 6.1.1 (Table 6.1 is not in its text; its narrative and conclusions): rigid, the
    partitioned and monolithic trims are under 5 % apart; flexible, they differ by at most
    0.45 deg of elevon and 0.017 of equivalence ratio. Ours (each fragment hsv trim of its own
    system, the rigid two from the same initial guesses, the flexible ones from the rigid
    monolithic trim to three digits; test_the_cruiser_starts_in_its_own_trim keeps them
    current):

    - rigid (cruiser_partitioned_rigid against cruiser_monolithic): every variable within 5 %
      (the seed's bound) and within 3e-4 relative (measured 5.6e-6 alpha, 9.9e-7 elevon, 5.5e-7
      phi). The partitioned aero datasets are the whole vehicle's panels split by component and
      the pressure law is local to each panel, so the partition moves no load; what is left is
      the trims' own tolerance: a cost of 1e-9 leaves the pitch acceleration up to 3.2e-5
      rad/s^2, over the pitch sensitivity to the elevon (about 3 rad/s^2 per rad) 1.1e-5 rad,
      1.2e-4 of the elevon, for each trim. The seed's "minor differences" came from its
      separately meshed parts.
    - flexible (cruiser_partitioned: the elastic fuselage as the main body, the elevons as
      sub-bodies in their static deflection mounted on it; against cruiser_monolithic_flexible:
      one whole-vehicle dataset deformed by the same three fuselage modes, surfaces rigid and
      carried by the beam, each deflected surface riding its hinge's section): elevon within
      0.45 deg (measured 0.090 deg, the partitioned closer to neutral), phi within 0.017
      (measured 5.0e-4), alpha within the rigid bound 5 % (measured 4.1e-3 relative). The two differ as the seed's pair do: the partitioned
      elevons bend on their own and do not bend with the fuselage, the monolithic ones bend
      with it alone. The seed's own flexible pair (6.1: surfaces rigid in both, the same
      three elastic DOFs; cruiser_partitioned_rigid_surfaces against the same monolithic
      vehicle) within the same bounds (measured 0.040 deg of elevon, 3.5e-5 of phi, 5.6e-4
      of alpha; 0.060 deg, 2.8e-4 and 8.4e-3 while the monolithic aero FMU turned the
      fuselage's motion of the surfaces with their deflection): what is left is the surfaces
      riding the fuselage's bending in the monolithic vehicle only, as the seed explains its
      differences. And the fuselage's flexibility is
      seen: the flexible monolithic elevon moves more than 0.1 % from the rigid monolithic
      trim (measured 1.3 %, 0.17 deg), four times what the trims' tolerance allows between
      two trims of one vehicle (2.4e-4, above)."""
    mono, rigid, mono_flexible = (_trim(v) for v in ("monolithic", "partitioned_rigid",
                                                     "monolithic_flexible"))
    for name, value in mono.items():
        assert abs(rigid[name] - value) < 0.05 * abs(value), (name, rigid[name], value)
        assert abs(rigid[name] - value) < 3e-4 * abs(value), (name, rigid[name], value)
    for variant in ("partitioned", "partitioned_rigid_surfaces"):
        flexible = _trim(variant)
        assert abs(np.degrees(flexible["elevon"] - mono_flexible["elevon"])) < 0.45, variant
        assert abs(flexible["phi"] - mono_flexible["phi"]) < 0.017, variant
        assert abs(flexible["alpha"] - mono_flexible["alpha"]) < 0.05 * abs(
            mono_flexible["alpha"]), variant
    assert abs(mono_flexible["elevon"] - mono["elevon"]) > 1e-3 * abs(mono["elevon"])


def test_the_trim_burns_below_choking_with_the_exhaust_on_the_ramp_and_the_inlet_turn(
        short_runs):
    """The seed's Table 6.1 is not in its text; its narrative (6.1.1) gives the flexible trims'
    differences as 0.017 in equivalence ratio, 14 %, so phi = 0.12 at its trim. Ours is 0.254
    (measured), not within that 0.017: the engine takes only the air its inlet captures (555
    kg/s at the trim, where the capture face taken as station 1 swallowed 2.0 times that and
    trimmed at phi 0.116; issue 12), and the cowl shock's turn of it pushes the nose down (170
    kN, 3.7 m ahead of the CG), which the elevons (13.4 deg) and more thrust line moment
    answer. Asserted: the combustor not choked along the run and the trim's phi below the
    choking one the engine reports (measured 0.318); the exhaust's lift on the expansion ramp
    positive, a fifth to a half of the weight (measured 105 kN, 0.34 W; 327 kN before: the
    smaller combustor's exhaust expands further, A_n 26.5 instead of 12.9); the turn load
    downward (+z), between a fifth and a whole of the captured air's momentum flux times
    sin(10.2 deg) (an order-of-magnitude bound; tests/physics/test_inlet_capture.py checks it
    to 1e-9)."""
    frag = read_fragment(scenarios_dir() / "trim" / "cruiser_monolithic.trim.toml")
    _, mono = short_runs["monolithic"]
    assert np.all(mono["prop.choked"] == 0.0)
    assert frag["initial"]["prop.phi"] < mono["prop.phi_choke"][0]
    weight = 9.80665 * (TABLE_5_1["mu_fore"] * TABLE_5_1["L_fore"]
                        + TABLE_5_1["mu_aft"] * TABLE_5_1["L_aft"])
    assert 0.2 * weight < mono["prop.ramp_lift"][0] < 0.5 * weight
    flux = 555.0 * mono["body.V"][0]   # captured air x flight speed: the momentum scale
    assert 0.2 * flux * np.sin(np.radians(10.2)) < mono["prop.turn_force"][0] < flux * np.sin(
        np.radians(10.2))


def test_the_trimmed_cruiser_is_statically_unstable_as_its_elevon_step_assumes():
    """The scenarios' elevon step is -0.05 deg because the trimmed vehicle diverges in pitch;
    tests/benchmarks/cruiser_stability.py says why. Its loads (the physics functions the aero
    and propulsion FMUs wrap, on the same mesh, moment point and engine) balance at the
    committed trim as the FMUs' do: F_x - W sin(alpha) and M_y below what the trim tolerance
    allows, sqrt(1e-9) times the mass and Iyy (1 N, 75 N m; measured 0.020 N, 3.6 N m, the
    fragment's own omegadot residual times Iyy). Then the neutral point lies ahead of the CG
    (Table 5.1 as uniform halves, 16.70 m aft of the nose) by more than 1 m (measured 1.77 m:
    the forebody's lift, +53.6 MN m/rad about the CG, against the aftbody, elevons, exhaust
    ramp and the cowl shock's turn, -35.1; 1.43 m before the engine took only its captured air
    with that turn, issue 12; modified Newtonian puts the aero's neutral point 0.3 m further
    forward still), and the (alpha, q) model's divergent root is 2.2-2.8 1/s (measured 2.59;
    sqrt(M_alpha / Iyy) 2.79; 2.47 and 2.67 before): a model change that moves these wants the
    step and its comments revisited."""
    from tests.benchmarks.cruiser_stability import Cruiser, static_stability, trim_point

    tolerance = 1e-9   # the [trim] table's
    st = static_stability(Cruiser(), trim_point())
    assert abs(st["residual_x"]) < np.sqrt(tolerance) * st["mass"]
    assert abs(st["residual_m"]) < np.sqrt(tolerance) * st["Iyy"]
    assert st["margin"] < -1.0, st["margin"]
    assert 2.2 < st["roots"][-1] < 2.8, st["roots"]


def _pre_step(res):
    return res["time"] <= STEP_TIME + 1e-9


@pytest.mark.parametrize("variant", VARIANTS)
def test_the_trim_holds_until_the_elevon_step(short_runs, variant):
    """Until the step at 0.1 s: the pitch rate below 1e-4 deg/s and the angle of attack within
    2e-4 deg of its start, each vehicle from its own trim (measured, monolithic, partitioned
    and rigid partitioned: 3.7e-5, 3.8e-5 and 3.8e-5 deg/s, 1.09e-4 deg each; the partitioned
    one from the monolithic trim with a hand-corrected elevon, as before this trim, 1.2e-5
    deg/s with today's FMUs, whose structures publish their static loads before the first
    step). What moves them is common to all and not the trims' residuals (1e-7 rad/s^2 of
    pitch acceleration makes 6e-7 deg/s in 0.1 s): the vehicle is statically unstable, and its
    angle of attack's drift, about linear, times M_alpha / Iyy (7.1 1/s^2, test_the_trimmed_
    cruiser_is_statically_unstable_as_its_elevon_step_assumes) integrates to 3.9e-5 deg/s (the
    drift's own cause is not traced here). The bounds allow the measured three and two times
    over."""
    _, res = short_runs[variant]
    pre = _pre_step(res)
    assert np.max(np.abs(np.degrees(res["body.omega_b[2]"][pre]))) < 1e-4
    alpha = np.degrees(res["body.alpha"][pre])
    assert np.max(np.abs(alpha - alpha[0])) < 2e-4


def test_partitioned_and_monolithic_cruiser_pitch_alike(short_runs):
    """The flexible pair of seed 6.1.2: the partitioned vehicle (elastic fuselage, elevon
    sub-bodies) against the flexible monolithic one (one whole-vehicle dataset in the fuselage
    modes). After the -0.05 deg elevon step (pitch up): the change of the pitch rate since the
    step within 25 % of the monolithic one's at the end of the run (measured 9.5 % ahead); the
    pitch angle's change since the start, RMSE between the two, within 25 % of the monolithic
    pitch angle's change (measured 7.8e-5 deg against 0.0045 deg); the pitch angle's RMSE
    itself within that plus the trims' different pitch at the start (measured 0.0019 deg, the
    trims' alpha 0.4432 against 0.4450 deg: the elevons bend 6.6 cm at the tip under the trim
    load); and the pitch rate's RMSE within 50 % of its peak (measured 0.0016 deg/s against
    0.025 deg/s). They differ by the elevons' own flexibility and by how the fuselage carries
    them (below): the rigid pair pitches alike to 1e-4
    (test_the_rigid_partitioned_cruiser_pitches_as_the_monolithic_one).
    Over the 3 s of the scenarios (python tests/benchmarks/compare_cruiser.py): see that
    benchmark's output; the vehicle is statically unstable (test_the_trimmed_cruiser_is_
    statically_unstable_as_its_elevon_step_assumes) and the partitioned one, ahead in pitch
    rate from the step on, separates from the monolithic one as the pitch-up grows."""
    (_, mono), (_, part) = short_runs["monolithic_flexible"], short_runs["partitioned"]
    np.testing.assert_allclose(part["time"], mono["time"])
    after = ~_pre_step(mono)
    k0 = np.flatnonzero(_pre_step(mono))[-1]
    dq_m = mono["body.omega_b[2]"][after] - mono["body.omega_b[2]"][k0]
    dq_p = part["body.omega_b[2]"][after] - part["body.omega_b[2]"][k0]
    assert dq_m[-1] > np.radians(0.005)   # a real pitch-up response to compare
    assert abs(dq_p[-1] - dq_m[-1]) < 0.25 * dq_m[-1]
    r = pitch_rmse(mono, part)
    theta_change = np.degrees(np.ptp(mono["body.euler[2]"]))
    q_peak = np.degrees(np.max(np.abs(mono["body.omega_b[2]"])))
    offset = np.degrees(abs(part["body.euler[2]"][0] - mono["body.euler[2]"][0]))
    response = {k: v["body.euler[2]"] - v["body.euler[2]"][0] for k, v in (("m", mono),
                                                                            ("p", part))}
    rmse_response = np.degrees(np.sqrt(np.mean((response["p"] - response["m"]) ** 2)))
    assert rmse_response < 0.25 * theta_change, (rmse_response, theta_change)
    assert r["theta_deg"] < offset + 0.25 * theta_change and r["q_deg_s"] < 0.5 * q_peak, r
    # the elevons deflect under load and the mirror twins carry the same interface load
    assert np.max(np.abs(part["struct_elevon_l.tip_deflection"])) > 1e-3
    np.testing.assert_allclose(part["struct_elevon_r.F_root[3]"],
                               part["struct_elevon_l.F_root[3]"], rtol=1e-6, atol=1e-3)
    # the fuselage bends in both, alike: its longitudinal bending amplitude within 5 % of the
    # monolithic one's at the start (the trims' loads) and at the end (measured -0.3907 against
    # -0.3925, 0.46 %, and -0.3881 against -0.3923, 1.1 %: the elevons' hinges 2.65 mm up).
    # Both carry the deflected elevons rigidly with the hinge's section (the monolithic aero FMU
    # through its dataset's hinge_shapes; before it turned the fuselage's motion with the
    # 13.5 deg elevons too: -0.439, 11 % apart)
    for k in (0, -1):
        assert abs(part["struct.eta[1]"][k] - mono["struct.eta[1]"][k]) < 0.05 * abs(
            mono["struct.eta[1]"][k]), (k, part["struct.eta[1]"][k], mono["struct.eta[1]"][k])


def test_the_rigid_partitioned_cruiser_pitches_as_the_monolithic_one(short_runs):
    """With rigid elevons the partitioned vehicle is the monolithic one's panels split into
    separate aero datasets, from trims 4e-7 apart (test_partitioned_and_monolithic_trims_agree_
    as_the_seeds): its pitch-rate change after the step within 1e-3 of the monolithic one's and
    the pitch angle and pitch rate RMSE within 1e-3 of the monolithic pitch angle's change and
    pitch rate's peak (measured 4.9e-5, 5.2e-5 and 5.6e-5; over 3 s 4.4e-4 deg and 1.8e-3
    deg/s). 1e-3: the trims' tolerance allows 2.4e-4 between two trims of one vehicle, which
    the unstable response carries and grows. So the flexible partitioned vehicle's 9.5 % is its
    elevons' flexibility, not the partition."""
    (_, mono), (_, rigid) = short_runs["monolithic"], short_runs["partitioned_rigid"]
    np.testing.assert_allclose(rigid["time"], mono["time"])
    k0 = np.flatnonzero(_pre_step(mono))[-1]
    dq_m = mono["body.omega_b[2]"][-1] - mono["body.omega_b[2]"][k0]
    dq_r = rigid["body.omega_b[2]"][-1] - rigid["body.omega_b[2]"][k0]
    assert abs(dq_r - dq_m) < 1e-3 * dq_m
    r = pitch_rmse(mono, rigid)
    assert r["theta_deg"] < 1e-3 * np.degrees(np.ptp(mono["body.euler[2]"])), r
    assert r["q_deg_s"] < 1e-3 * np.degrees(np.max(np.abs(mono["body.omega_b[2]"]))), r


def test_rigid_surfaces_on_the_elastic_fuselage_pitch_as_the_monolithic_one(short_runs):
    """The seed's own flexible pair (6.1: surfaces rigid in both, the fuselage's three elastic
    DOFs): cruiser_partitioned_rigid_surfaces against cruiser_monolithic_flexible. The
    pitch-rate change after the step within 5 % of the monolithic one's (measured 1.0 %; the
    elastic elevons' partitioned vehicle: 9.5 %), the pitch response's RMSE (pitch angle less
    its start) within 2 % of the monolithic pitch angle's change (measured 0.04 %), the pitch
    rate's RMSE within 2 % of its peak (measured 0.22 %). The fuselage's bending amplitude
    within 1 % of the monolithic one's at the start and the end (measured -0.39201 against
    -0.39252 and -0.39181 against -0.39231, 0.13 %: what is left is the beam's curvature over
    the surfaces, which the monolithic dataset's shapes carry and the rigid attachment does
    not), with the elevon trims 0.040 deg apart: 5 % and 2 % hold that, and the elastic
    elevons' 9.5 % would fail them."""
    (_, mono), (_, part) = (short_runs["monolithic_flexible"],
                            short_runs["partitioned_rigid_surfaces"])
    np.testing.assert_allclose(part["time"], mono["time"])
    k0 = np.flatnonzero(_pre_step(mono))[-1]
    dq_m = mono["body.omega_b[2]"][-1] - mono["body.omega_b[2]"][k0]
    dq_p = part["body.omega_b[2]"][-1] - part["body.omega_b[2]"][k0]
    assert abs(dq_p - dq_m) < 0.05 * dq_m, (dq_p, dq_m)
    response = {k: v["body.euler[2]"] - v["body.euler[2]"][0] for k, v in (("m", mono),
                                                                            ("p", part))}
    rmse_response = np.degrees(np.sqrt(np.mean((response["p"] - response["m"]) ** 2)))
    assert rmse_response < 0.02 * np.degrees(np.ptp(mono["body.euler[2]"])), rmse_response
    r = pitch_rmse(mono, part)
    assert r["q_deg_s"] < 0.02 * np.degrees(np.max(np.abs(mono["body.omega_b[2]"]))), r
    for k in (0, -1):
        assert abs(part["struct.eta[1]"][k] - mono["struct.eta[1]"][k]) < 0.01 * abs(
            mono["struct.eta[1]"][k]), (k, part["struct.eta[1]"][k], mono["struct.eta[1]"][k])
