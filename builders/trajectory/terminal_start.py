"""The optimised terminal phase as a scenario start: the 6-DOF body's initial state at the start
of the terminal phase and the autopilot's angle-of-attack schedule, in a start fragment
(:mod:`hsv_cosim.master.trim_fragment`) that a scenario names with ``initial_from``.

Written by ``hsv trajectory --scenario-fragment OUT`` (committed as
``models_xml/scenarios/terminal/ic3x_terminal.schedule.toml``). What it holds:

* ``[initial]``: the body on the optimiser's spherical, non-rotating Earth (``earth_model`` 1,
  the same radius and GM as :mod:`.dynamics`) at the initial altitude, speed and flight-path
  angle, pitched to the optimiser's initial angle of attack (``euler0[2]`` = gamma + alpha,
  ``v_b0`` = V (cos alpha, 0, sin alpha)), pitching at the optimal path's initial inertial
  rate (``omega_b0[2]`` = gamma' + alpha' - V cos(gamma) / r: the local horizontal turns
  nose-down at V cos(gamma) / r as the vehicle moves over the sphere); and the autopilot's
  feed-forward ``delta_trim``: the symmetric pitch deflection that zeroes the aero FMU's
  pitching moment about the terminal-phase CG at that start (the point mass assumes moment
  balance), found through FMI;
* no gains: the dynamic pressure grows eightfold from 22.9 km to the ground, and the cruise's
  fixed gains make the sampled loop unstable above about four times the cruise's at a 20 ms
  window (:func:`hsv_cosim.fmus.physics.autopilot.sampled_loop`); the autopilot schedules its
  gains on the body's dynamic pressure and airspeed (the design poles placed at every step),
  stable over the whole phase (tests/physics/test_autopilot.py);
* ``[inputs."autopilot.alpha_cmd"]``: the optimised alpha(t) at the collocation's nodes and
  midpoints, linear in between (:func:`.family.schedule_samples`); and
  ``[inputs."autopilot.q_cmd"]``, the path's inertial pitch rate at the same times
  (:func:`path_pitch_rate`), which the autopilot's rate feedback leaves alone;
* ``[trajectory]``: what the optimiser found (final time, range, Mach; the NLP's optimality)
  and assumed (mass, CG, drag factor), for the reader and the tests; and the path's altitude
  and Mach number at the schedule's times (:func:`path_record`), which the thermal ROMs of
  the terminal phase are trained on.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from hsv_cosim.fmus.physics import autopilot as ap
from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.master.trim_fragment import write_fragment

from ..ic3x_flight import MASS_PROPERTIES
from .dynamics import R_EARTH, rhs
from .family import CaseResult, schedule_samples
from .polars import _FmuAero

#: the schedule's input and the fragment's place in the shipped scenarios
ALPHA_INPUT = "autopilot.alpha_cmd"
RATE_INPUT = "autopilot.q_cmd"
#: the data files this module reads, (package, resource): in the data recipe hash of every FMU
#: whose maker imports it (builders/packaging.py data_recipe_hash), so that regenerating the
#: fragment marks the thermal ROMs trained on its path stale
RECIPE_DATA = (("hsv_cosim.models_xml.scenarios.terminal", "ic3x_terminal.schedule.toml"),)
FRAGMENT = Path("models_xml/scenarios/terminal") / RECIPE_DATA[0][1]
#: the 6-DOF body's earth_model for the optimiser's sphere: 1, round non-rotating
ROUND_EARTH = 1
#: terminal-phase CG, m aft of the nose (seed Table 5.3, reserve fuel): the moment reference
X_CG_TERMINAL = MASS_PROPERTIES["reserve_fuel"][1]
_RATE_STEP = 1e-3  # s, the one-sided difference of alpha' at t = 0


def committed_start() -> dict:
    """The committed fragment's tables (``initial``, ``inputs``, ``trajectory``), read from the
    installed package (``hsv_cosim.models_xml``): what the terminal-phase systems start from."""
    import tomllib
    from importlib.resources import files
    package, name = RECIPE_DATA[0]
    text = (files(package) / name).read_text(encoding="utf-8")
    return tomllib.loads(text)


def path_pitch_rate(tr, t, states):
    """The inertial pitch rate [rad/s] of the optimised path ``tr`` at times ``t`` with its
    states (4, n) there: gamma' + alpha' - V cos(gamma) / r (the local horizontal turns
    nose-down at V cos(gamma) / r as the vehicle moves over the sphere), gamma' of (6.17),
    alpha' a one-sided difference of the collocation's control over 1 ms (backward at t_f)."""
    t = np.asarray(t, float)
    h, _, v, gamma = np.asarray(states, float)
    gamma_dot = rhs(states, tr.alpha_at(t), tr.vehicle)[3]
    ahead = np.minimum(t + _RATE_STEP, tr.tf)
    alpha_dot = (tr.alpha_at(ahead) - tr.alpha_at(ahead - _RATE_STEP)) / _RATE_STEP
    return gamma_dot + alpha_dot - v * np.cos(gamma) / (R_EARTH + h)


def body_start(res: CaseResult) -> dict:
    """The SixDofBody's initial values (``body.*``) at the start of the optimised trajectory."""
    tr = res.trajectory
    h, _, v, gamma = tr.states[:, 0]
    alpha = float(tr.alpha_at(0.0))
    q0 = float(path_pitch_rate(tr, [0.0], tr.states[:, :1])[0])
    return {"body.earth_model": ROUND_EARTH, "body.lat0": 0.0, "body.lon0": 0.0,
            "body.alt0": float(h), "body.euler0[1]": 0.0, "body.euler0[2]": float(gamma + alpha),
            "body.euler0[3]": 0.0, "body.v_b0[1]": float(v * math.cos(alpha)),
            "body.v_b0[2]": 0.0, "body.v_b0[3]": float(v * math.sin(alpha)),
            "body.omega_b0[1]": 0.0, "body.omega_b0[2]": float(q0), "body.omega_b0[3]": 0.0}


def pitch_trim(fmu: Path, alt: float, speed: float, alpha: float, q: float,
               x_cg: float = X_CG_TERMINAL, bracket=(-0.2, 0.2)) -> float:
    """The pitch deflection d (fins ``ap.MIX_PITCH * d``) at which the aero FMU's pitching moment
    about the CG ``x_cg`` [m aft of the nose] vanishes at altitude ``alt``, ``speed``, angle of
    attack ``alpha`` and pitch rate ``q`` (Brent's method on M_y through FMI)."""
    atm = us1976(alt)
    flight = {"Mach": speed / float(atm.a), "p_inf": float(atm.p), "T_inf": float(atm.T),
              "rho_inf": float(atm.rho),
              "alpha": alpha, "omega_b[2]": q}
    aero = _FmuAero(Path(fmu), {"x_ref[1]": -x_cg, "x_ref[2]": 0.0, "x_ref[3]": 0.0})
    try:
        def moment(d):
            fins = {f"delta[{k + 1}]": m * d for k, m in enumerate(ap.MIX_PITCH)}
            return aero({**flight, **fins}, ["M[2]"])[0]
        return float(brentq(moment, *bracket, xtol=1e-12))
    finally:
        aero.close()


def fragment_tables(res: CaseResult, fmu: Path) -> tuple[dict, dict, dict]:
    """(``[initial]``, ``[inputs]``, ``[trajectory]``) of the start fragment of ``res``."""
    tr = res.trajectory
    initial = body_start(res)
    initial["autopilot.delta_trim"] = pitch_trim(
        fmu, initial["body.alt0"], float(tr.states[2, 0]), float(tr.alpha_at(0.0)),
        initial["body.omega_b0[2]"])
    t, u = schedule_samples(tr)
    states = tr.reintegrate().sol(t)
    q = path_pitch_rate(tr, t, states)
    times = [round(float(x), 4) for x in t]
    inputs = {name: {"times": times, "values": [round(float(x), digits) for x in values],
                     "interpolation": "linear"}
              for name, values, digits in ((ALPHA_INPUT, u, 6), (RATE_INPUT, q, 7))}
    r = res.row()
    record = {"command": f"hsv trajectory --mach {tr.problem.mach0:g} --alt "
                         f"{tr.problem.h0 / 1e3:g} --segments {tr.problem.n_segments} "
                         "--scenario-fragment OUT",
              "mach0": tr.problem.mach0, "alt0_m": tr.problem.h0,
              "gamma0_deg": math.degrees(tr.problem.gamma0),
              "alpha0_deg": math.degrees(float(tr.alpha_at(0.0))),
              **{k: float(r[k]) for k in ("time_s", "range_m", "final_mach", "final_speed_m_s",
                                          "final_gamma_deg")},
              "mass_kg": float(tr.vehicle.mass), "x_cg_m": X_CG_TERMINAL,
              "drag_factor": float(getattr(tr.vehicle.aero, "drag_factor", 1.0)),
              "segments": tr.problem.n_segments, "stationarity": float(r["stationarity"]),
              "violation": float(r["violation"]),
              **path_record(times, states)}
    # 9 significant digits: the file does not churn with the NLP's last bits
    return ({k: v if type(v) is int else _digits(v) for k, v in initial.items()}, inputs,
            {k: _digits(v) if isinstance(v, float) else v for k, v in record.items()})


def path_record(times, states) -> dict:
    """The path's altitude [m] and Mach number at the schedule's ``times`` (states (4, n) of
    the re-integrated solution there): what the thermal analyses fly (builders/thermal_vehicle/
    flight.py, TERMINAL), as the seed's heat transfer flew its GPOPS-II states (6.2.4)."""
    h, v = np.asarray(states, float)[[0, 2]]
    mach = v / us1976(h).a
    return {"path_time_s": list(times), "path_alt_m": [round(float(x), 2) for x in h],
            "path_mach": [round(float(x), 6) for x in mach]}


def _digits(x, n: int = 9) -> float:
    return float(f"{float(x):.{n}g}")


def write_start_fragment(res: CaseResult, fmu: Path, path: Path) -> Path:
    """Write the start fragment of ``res`` (aero FMU ``fmu`` for the pitch trim) to ``path``."""
    initial, inputs, record = fragment_tables(res, fmu)
    tr = res.trajectory
    header = (f"The IC3X terminal phase as a scenario start (builders/trajectory/terminal_start.py)"
              f":\nthe optimised trajectory of maximum final kinetic energy from Mach "
              f"{tr.problem.mach0:g} at {tr.problem.h0:g} m, level, to the\nground in "
              f"{tr.tf:.2f} s, range {tr.states[1, -1]:.0f} m, final Mach {tr.mach[-1]:.3f}; "
              f"the body's start, the autopilot's\nfeed-forward, its alpha [rad] and pitch-rate "
              f"[rad/s] schedules. Regenerate: {record['command']}")
    return write_fragment(path, initial, record, header, inputs, record_table="trajectory")

