"""Multi-rate aerothermal stepping through the master (issue 11; seed 4.3.4, DESIGN section 7):
the fin's heating and thermal ROM pair (HeatIc3xFin, ThermalIc3xFin) stepped once per thermal
window of N aeroelastic windows of the fin's aero FMU (AeroIc3xFin, 1 ms), N = 1, 10, 100.

The plan is the seed's: ``Group("thermal", [Group("aeroelastic", ["aero"], substeps=N), "heat",
"therm"])``. The heating FMU sees the aero's station edge conditions averaged over the thermal
window (the trapezoidal rule over its N sub-windows) and the ROM's wall temperatures of the
window start; the ROM takes the heating's net fluxes (``q_w``: convection less radiation) as the
window mean. The flight is the start of a pitch-over (angle of attack 2.3 -> 8 deg, Mach 6 -> 5
over the second, at 15 km) from the ROM's initial state (the end of the cruise): the leading
edge heats by 244 K in the second.

What the scheme promises: the wall temperatures of N = 10 and 100 agree with N = 1 to a stated
tolerance, and the difference shrinks at first order in the thermal window (the heating reads
the wall temperature one thermal window late: an explicit, first-order coupling; the averaging
of the edge conditions and the ROM's Crank-Nicolson steps are second order), so that
e(100) / e(10) is about (100 - 1) / (10 - 1) = 11.
"""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.master.component import Component
from hsv_cosim.master.plan import Group, Plan
from hsv_cosim.master.run import Experiment, Schedule, Simulation
from hsv_cosim.master.ssp import Connection

H_AE = 1e-3        # s, the aeroelastic window
DURATION = 1.0     # s
ALT = 15000.0      # m
EDGES = ("p_e", "T_e", "M_e", "V_e")


def _links(n_stations: int) -> list[Connection]:
    out = []
    for i in range(1, n_stations + 1):
        out += [Connection("aero", f"{e}[{i}]", "heat", f"{e}[{i}]") for e in EDGES]
        out += [Connection("heat", f"q_w[{i}]", "therm", f"q[{i}]"),
                Connection("therm", f"T_wall[{i}]", "heat", f"T_w[{i}]")]
    return out


def _flight() -> tuple[list[Schedule], dict]:
    """The pitch-over: schedules of the aero FMU's Mach and angle of attack, the freestream of
    the heating FMU (speed from the same Mach ramp)."""
    atm = us1976(ALT)
    t = [0.0, DURATION]
    mach, alpha = [6.0, 5.0], [np.radians(2.3), np.radians(8.0)]
    sched = [Schedule("aero", "Mach", t, mach, "linear"),
             Schedule("aero", "alpha", t, alpha, "linear"),
             Schedule("heat", "V_inf", t, [m * atm.a for m in mach], "linear")]
    starts = {"aero": {"p_inf": atm.p, "T_inf": atm.T, "rho_inf": atm.rho},
              "heat": {"p_inf": atm.p, "T_inf": atm.T}}
    return sched, starts


def wall_temperatures(built, n: int) -> np.ndarray:
    """The ROM's station wall temperatures after DURATION with thermal window n * H_AE."""
    comps = {"aero": Component("aero", built["AeroIc3xFin"]),
             "heat": Component("heat", built["HeatIc3xFin"]),
             "therm": Component("therm", built["ThermalIc3xFin"])}
    therm = comps["therm"]
    walls = therm.vector([v for v in therm.variables if v.startswith("T_wall[")])
    plan = Plan(Group("thermal", [Group("aeroelastic", ["aero"], substeps=n), "heat", "therm"]))
    schedules, starts = _flight()
    with Simulation(comps, _links(walls.n), plan, Experiment(0.0, DURATION, n * H_AE),
                    start_values=starts, schedules=schedules) as sim:
        sim.initialize()
        T0 = therm.get(walls).copy()
        sim.run()
        T = therm.get(walls).copy()
    return T0, T


@pytest.fixture(scope="module")
def runs(built):
    return {n: wall_temperatures(built, n) for n in (1, 10, 100)}


def test_the_flight_heats_the_fin(runs):
    """The case exercises the coupling: the pitch-over heats the leading edge by hundreds of
    kelvins in the second (measured 244 K)."""
    T0, T = runs[1]
    assert np.max(np.abs(T - T0)) > 100.0


def test_thermal_windows_of_10_and_100_agree_with_1(runs):
    """Largest wall-temperature difference after 1 s against N = 1, relative to the largest
    change over the run (244 K at the fin's leading edge): measured 1.1 % for N = 10 (10 ms)
    and 12.6 % for N = 100 (100 ms); bounds 2 % and 20 %. The leading edge's thin TPS heats at
    about 250 K/s, so a 100 ms lag of its wall temperature in the heating is felt: the shipped
    aerothermoelastic scenario uses N = 10."""
    T0, T1 = runs[1]
    change = np.max(np.abs(T1 - T0))
    for n, tol in ((10, 0.02), (100, 0.20)):
        err = np.max(np.abs(runs[n][1] - T1))
        assert err < tol * change, (n, err, change)


def test_the_difference_shrinks_at_first_order_in_the_thermal_window(runs):
    """e(N) = max |T_N - T_1| is about C (N - 1) H_AE: e(100) / e(10) within 25 % of 11
    (measured 11.2)."""
    T1 = runs[1][1]
    e10, e100 = (np.max(np.abs(runs[n][1] - T1)) for n in (10, 100))
    assert e100 / e10 == pytest.approx(99.0 / 9.0, rel=0.25), (e10, e100)
