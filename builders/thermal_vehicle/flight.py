"""Flight histories of the IC3X thermal analyses and the heat fluxes they put on the heating
stations (seed 6.2.4): the 520 s cruise, then the 37.5 s terminal phase.

* :data:`CRUISE`: Mach 6 at 22.9 km for 520 s at the seed's cruise trim angle of attack
  (:data:`hsv_cosim.builders.ic3x_flight.CRUISE`, seed Figure 6.15), steady.
* :data:`TERMINAL`: the optimised terminal phase (issue 14's trajectory of maximum final
  kinetic energy, ``hsv trajectory``; seed 6.2.3 optimised with GPOPS-II and flew its states in
  the heat transfer, 6.2.4): from Mach 6 at 22.9 km, level, to the ground in 37.47 s, as
  committed in the terminal start fragment (:func:`.trajectory.terminal_start.committed_start`:
  the path's altitude and Mach number and the alpha schedule at the collocation's nodes and
  midpoints, linear in between). The pitch-over from the cruise trim (+2.3 deg) to the terminal
  phase's first angle of attack (-3.97 deg) is instantaneous at t = 0 (seed 6.2.4: "transition
  from the trim condition at the end of cruise to the condition at the beginning of the
  terminal phase is considered instantaneous").

Edge conditions (:func:`station_edge_conditions`) are what the aero FMU publishes: the panel
loads of :func:`hsv_cosim.fmus.physics.panel_aero.loads` (shock-expansion, the aero FMUs'
default and the systems' method) and their station means
(:func:`~hsv_cosim.fmus.physics.panel_aero.station_conditions`) on the component's aero-dataset
mesh, rigid and undeflected. Heat fluxes (:class:`StationFlux`) are the heating FMU's:
:func:`hsv_cosim.fmus.physics.heating.station_heating` on the component's heating dataset with
the FMU's default parameters (turbulent everywhere, equilibrium stagnation heating, Lewis 1), at
each wall face's own temperature. The seed took the flow conditions of the nearest 0.1 s record
(6.2.4); here they are cached on a 0.1 s grid and interpolated linearly.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from hsv_cosim.fmus.physics import heating as ht
from hsv_cosim.fmus.physics import heating_stagnation as hs
from hsv_cosim.fmus.physics import panel_aero as pa
from hsv_cosim.fmus.physics.atmosphere import M0, R_STAR, us1976

from .. import ic3x_flight
from ..aero_datasets import DATASETS, buried_root_faces
from ..component_bases import vehicle_mesh
from ..heating_datasets import component_stations, heating_dataset

R_AIR = R_STAR / M0    # J/(kg K), the aero and heating FMUs' gas constant (1976 standard)
GAMMA = 1.4            # the aero FMU's default ratio of specific heats
COMPONENTS = ("ic3x_body", "ic3x_fin", "cruiser_elevon")   # the heated FE models' components

#: name -> (value, unit, where it came from)
CHOICES = {
    "cruise_duration": (520.0, "s", "seed 6.2.4: 500 nautical miles in about 520 s"),
    "terminal_path": ("models_xml/scenarios/terminal/ic3x_terminal.schedule.toml", "-",
                      "the optimised terminal phase (hsv trajectory --scenario-fragment): its "
                      "[trajectory] path_time_s, path_alt_m, path_mach and its "
                      "autopilot.alpha_cmd schedule, linear between the samples"),
    "edge_grid": (0.1, "s", "seed 6.2.4: aerodynamic solutions every 0.1 s (the seed took the "
                            "nearest; here linear interpolation)"),
    "heating_parameters": ({"transition": 0.0, "equilibrium": True, "lewis": 1.0}, "-",
                           "the heating FMU's defaults: turbulent everywhere (the seed's worst "
                           "case), equilibrium post-shock state, Lewis number 1"),
}


class FlightPoint(NamedTuple):
    """One flight condition with its 1976-atmosphere freestream."""

    mach: float
    alt: float        #: geometric altitude, m
    alpha: float      #: rad
    beta: float       #: rad
    p_inf: float      #: Pa
    T_inf: float      #: K
    rho_inf: float    #: kg/m^3
    V_inf: float      #: m/s


@dataclass(frozen=True, eq=False)
class FlightHistory:
    """Mach number, altitude, angle of attack and sideslip at knot times ``t`` (s from the
    phase's start), linear in between."""

    name: str
    t: np.ndarray
    mach: np.ndarray
    alt: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    description: str = field(default="", compare=False)

    def __post_init__(self):
        for k in ("t", "mach", "alt", "alpha", "beta"):
            v = np.array(getattr(self, k), dtype=float)
            v.flags.writeable = False
            object.__setattr__(self, k, v)
        if self.t.ndim != 1 or len(self.t) < 2 or np.any(np.diff(self.t) <= 0.0):
            raise ValueError("knot times must increase, at least two")
        if any(getattr(self, k).shape != self.t.shape for k in ("mach", "alt", "alpha", "beta")):
            raise ValueError("mach, alt, alpha, beta need one value per knot")

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    def at(self, t: float) -> FlightPoint:
        """The flight condition at time ``t`` (clamped to the history's span)."""
        t = float(np.clip(t, self.t[0], self.t[-1]))
        mach, alt, alpha, beta = (float(np.interp(t, self.t, getattr(self, k)))
                                  for k in ("mach", "alt", "alpha", "beta"))
        atm = us1976(alt)
        return FlightPoint(mach, alt, alpha, beta, float(atm.p), float(atm.T), float(atm.rho),
                           mach * float(atm.a))

    def segments_constant(self) -> np.ndarray:
        """Per knot interval: True where the flight condition does not change over it."""
        v = np.column_stack([self.mach, self.alt, self.alpha, self.beta])
        return np.all(np.diff(v, axis=0) == 0.0, axis=1)


def _cruise() -> FlightHistory:
    c = ic3x_flight.CRUISE
    d = CHOICES["cruise_duration"][0]
    return FlightHistory("cruise", [0.0, d], [c["mach"]] * 2, [c["alt0"]] * 2,
                         [np.radians(c["alpha_deg"])] * 2, [0.0, 0.0],
                         description=f"steady Mach {c['mach']:g} at {c['alt0'] / 1e3:g} km, "
                                     f"alpha {c['alpha_deg']:g} deg, {d:g} s (seed 6.2.4)")


def _terminal() -> FlightHistory:
    from ..trajectory.terminal_start import ALPHA_INPUT, committed_start
    start = committed_start()
    path, alpha = start["trajectory"], start["inputs"][ALPHA_INPUT]
    if alpha["times"] != path["path_time_s"]:
        raise ValueError(f"{CHOICES['terminal_path'][0]}: the alpha schedule and the path are "
                         "sampled at different times; regenerate it (hsv trajectory "
                         "--scenario-fragment)")
    t = np.asarray(path["path_time_s"], float)
    return FlightHistory("terminal", t, path["path_mach"], path["path_alt_m"], alpha["values"],
                         np.zeros_like(t),
                         description=f"the optimised terminal phase, Mach {path['mach0']:g} at "
                                     f"{path['alt0_m'] / 1e3:g} km to the ground in "
                                     f"{path['time_s']:.2f} s (final Mach "
                                     f"{path['final_mach']:.2f}, {path['range_m'] / 1e3:.1f} km)")


CRUISE = _cruise()
TERMINAL = _terminal()


# ---------------------------------------------------------------------------- edge conditions
class ComponentPanels(NamedTuple):
    """A component's panel mesh and its heating stations' wetted panels."""

    mesh: object           # the PanelMesh (with its hinges), buried root faces included
    indicator: object      # (S, T) sparse: the stations' wetted panels
    station_names: list
    station_panels: list   # per station: its wetted triangles (indices into mesh.triangles)


@lru_cache(maxsize=None)
def component_panels(component: str) -> ComponentPanels:
    """The component's aero-dataset mesh and its heating stations (the wetted panels only, as
    :func:`hsv_cosim.builders.aero_datasets.make_dataset` keeps them; the buried fin root faces
    stay in the mesh but belong to no station)."""
    if component not in COMPONENTS:
        raise ValueError(f"component must be one of {COMPONENTS}, not {component!r}")
    ds = DATASETS[component]
    mesh = vehicle_mesh(ds.vehicle, ds.n_panels).submesh(list(ds.groups), name=ds.name)
    buried = buried_root_faces(mesh)
    stations = component_stations(component)
    panels = [np.setdiff1d(st.triangles, buried) for st in stations]
    # the aero dataset keeps the station's triangles in their mesh order
    panels = [st.triangles[np.isin(st.triangles, p)] for st, p in zip(stations, panels)]
    return ComponentPanels(mesh, pa.station_indicator(panels, mesh.n_triangles),
                           [st.name for st in stations], panels)


def station_names(component: str) -> list:
    """The component's heating-station names, in the aero and heating FMUs' order."""
    return list(component_panels(component).station_names)


def station_edge_conditions(component: str, point: FlightPoint):
    """``(p_e, T_e, M_e, V_e)``, arrays over the component's stations, at flight ``point``:
    what the component's aero FMU publishes there (rigid, undeflected, shock-expansion)."""
    p = component_panels(component)
    a_inf = np.sqrt(GAMMA * R_AIR * point.T_inf)
    lo = pa.loads(p.mesh.vertices, p.mesh.triangles, mach=point.mach, p_inf=point.p_inf,
                  alpha=point.alpha, beta=point.beta, method=pa.SHOCK_EXPANSION, a_inf=a_inf,
                  gamma=GAMMA)
    edge = pa.station_conditions(p.indicator, lo.geometry.areas, lo.p_ratio, lo.T_ratio,
                                 lo.mach, lo.regime, point.p_inf, point.T_inf, R_AIR, GAMMA)
    return tuple(edge.T.copy())


def _edge_grid(history: FlightHistory, dt: float) -> np.ndarray:
    """Times at which the edge conditions are cached: the knots, refined to at most ``dt``
    inside every knot interval where the flight condition changes."""
    out = [history.t[:1]]
    for k, const in enumerate(history.segments_constant()):
        a, b = history.t[k], history.t[k + 1]
        n = 1 if const else max(1, int(np.ceil((b - a) / dt - 1e-9)))
        out.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(out)


# ------------------------------------------------------------------------------ heat fluxes
@lru_cache(maxsize=None)
def _stations(component: str) -> ht.Stations:
    """The heating stations of the component's heating dataset (what the heating FMU reads)."""
    data = heating_dataset(component)
    return ht.check_stations(ht.Stations(data.station_kind, data.station_running_length,
                                         data.station_radius, data.station_sweep,
                                         data.station_emissivity))


class StationFlux:
    """The heating FMU's net wall heat flux along a flight history, for FE wall faces.

    ``face_station[j]`` is the station index (into :func:`station_names`) of wall face j. As a
    :class:`hsv_cosim.builders.thermal.Flux` law: ``flux(t, T_face)`` -> q (W/m^2 into the wall,
    convection minus radiation) per face at time ``t`` (s from the history's start) and the
    faces' temperatures; :meth:`dq_dT` its derivative for Newton's tangent. The edge conditions
    are cached on a grid (:data:`CHOICES` ``edge_grid``) and interpolated linearly.
    """

    def __init__(self, component: str, history: FlightHistory, face_station=None,
                 dt: float | None = None):
        self.component, self.history = component, history
        stations = _stations(component)
        n = len(stations.kind)
        fs = np.arange(n) if face_station is None else np.asarray(face_station, int)
        if fs.size and (fs.min() < 0 or fs.max() >= n):
            raise ValueError(f"face_station holds indices outside the {n} stations")
        self.face_station = fs
        self.stations = stations.at(fs)
        self.grid = _edge_grid(history, dt or CHOICES["edge_grid"][0])
        self.edge = np.array([station_edge_conditions(component, history.at(t))
                              for t in self.grid])                      # (k, 4, S)
        self._shock_for, self._shock = None, None
        self.parameters = dict(CHOICES["heating_parameters"][0])

    def edge_at(self, t: float) -> np.ndarray:
        """(4, S) edge conditions at ``t``, linear between the grid times."""
        g = self.grid
        t = float(np.clip(t, g[0], g[-1]))
        k = int(np.clip(np.searchsorted(g, t, side="right") - 1, 0, len(g) - 2))
        w = (t - g[k]) / (g[k + 1] - g[k])
        return (1.0 - w) * self.edge[k] + w * self.edge[k + 1]

    def _freestream_shock(self, t: float):
        fp = self.history.at(t)
        key = (fp.p_inf, fp.T_inf, fp.V_inf)
        if key != self._shock_for:
            self._shock = hs.post_shock_state(*key, equilibrium=self.parameters["equilibrium"])
            self._shock_for = key
        return fp, self._shock

    def heating(self, t: float, T_face) -> ht.StationHeating:
        """The full :class:`~hsv_cosim.fmus.physics.heating.StationHeating` per face."""
        fp, shock = self._freestream_shock(t)
        p_e, T_e, M_e, V_e = self.edge_at(t)[:, self.face_station]
        return ht.station_heating(self.stations, p_e, T_e, M_e, V_e, T_face, p_inf=fp.p_inf,
                                  T_inf=fp.T_inf, V_inf=fp.V_inf, shock=shock,
                                  **self.parameters)

    def __call__(self, t: float, T_face) -> np.ndarray:
        return self.heating(t, T_face).q_w

    def dq_dT(self, t: float, T_face, h: float = 0.01) -> np.ndarray:
        """dq/dT_w per face by a forward difference of ``h`` kelvin (Newton's tangent only)."""
        T = np.asarray(T_face, float)
        return (self(t, T + h) - self(t, T)) / h


def station_flux(component: str, history: FlightHistory, t: float, T_w) -> np.ndarray:
    """Net heat flux into the wall at every station of ``component`` at time ``t`` of
    ``history`` for the station wall temperatures ``T_w`` (the heating FMU's ``q_w``), with the
    edge conditions of that instant (no grid)."""
    fp = history.at(t)
    stations = _stations(component)
    return ht.station_heating(stations, *station_edge_conditions(component, fp), T_w,
                              p_inf=fp.p_inf, T_inf=fp.T_inf, V_inf=fp.V_inf,
                              **CHOICES["heating_parameters"][0]).q_w


def heated_flight(mesh, faces, face_station, component: str, history: FlightHistory, T0,
                  times, scheme: str = "cn", dt: float | None = None, tol: float = 1e-4,
                  flux: str = "linearised", lumped: bool = False):
    """The FE conduction of ``mesh`` (:class:`hsv_cosim.builders.thermal.ThermalMesh`) along
    ``history``: the wall ``faces`` (a face-set name of ``mesh``, or an (f, k) node array) take
    the heating FMU's flux of their
    station ``face_station`` (:class:`StationFlux`), adiabatic elsewhere; from ``T0`` at the
    history's start, snapshots at ``times`` (the first at the start). ``scheme``/``dt``/``tol``
    (K): :func:`hsv_cosim.builders.thermal.solve_transient`.

    ``flux="implicit"``: the flux at each face's end-of-step temperature, Newton with the
    flux's tangent. Newton cannot converge where the heating law jumps in T_w, which it does at
    the fin's leading edge: :func:`hsv_cosim.fmus.physics.heating_stagnation.swept_leading_edge`
    flips the sign of its combination discontinuously when the cylinder and strip fluxes have
    opposite signs (up to 80 kW/m^2 at about 1008 K in the terminal phase). So by default
    (``"linearised"``) each snapshot interval is one step whose flux is linearised about the
    faces' temperatures at its start, q(T) = q(T_0) + dq/dT(T_0) (T - T_0), at the step's mid
    time: the law is evaluated only there, the step stays implicit in the flux's dependence on
    T_w (stable: an explicit flux is unstable at 0.1 s on the 1 mm TPS under leading-edge
    heating), and the error is second order in the step where the law is smooth.
    ``lumped``: row-sum capacity (for meshes of cells far wider than thick, where the
    consistent capacity undershoots below any physical temperature beside a sudden heating:
    the elevon's). Returns ``(t, T (k, nodes), law)``."""
    from ..thermal import Flux, solve_transient
    nodes = mesh.face_nodes(faces)      # a name keeps the faces' quadrature cached
    law = StationFlux(component, history, face_station)
    if flux == "implicit":
        t, T = solve_transient(mesh, T0, times, [Flux(faces, law, dq_dT=law.dq_dT)],
                               scheme=scheme, dt=dt, tol=tol, lumped=lumped)
        return t, T, law
    if flux != "linearised":
        raise ValueError(f"flux must be 'linearised' or 'implicit', not {flux!r}")
    times = np.asarray(times, float)
    out = np.empty((len(times), mesh.n_nodes))
    out[0] = np.broadcast_to(np.asarray(T0, float), (mesh.n_nodes,))
    for i in range(1, len(times)):
        t0, t1, T = times[i - 1], times[i], out[i - 1]
        tm, Tf0 = 0.5 * (t0 + t1), T[nodes].mean(axis=1)
        q0, dq0 = law(tm, Tf0), law.dq_dT(tm, Tf0)
        step = Flux(faces, lambda t, Tf, q0=q0, dq0=dq0, Tf0=Tf0: q0 + dq0 * (Tf - Tf0),
                    dq_dT=lambda t, Tf, dq0=dq0: dq0)
        out[i] = solve_transient(mesh, T, [t1], [step], scheme=scheme, dt=dt, tol=tol, t0=t0,
                                 newton="modified", lumped=lumped)[1][0]
    return times.copy(), out, law
