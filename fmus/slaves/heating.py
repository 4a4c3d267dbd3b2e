"""Heating FMU: heat fluxes at one component's heating stations (DESIGN section 5, seed 2.5).

A thin FMI shell over :func:`..physics.heating.station_heating`. The station set (names, kinds,
running lengths, radii, sweeps, emissivities, starting wall temperatures) is the component's
:class:`..datasets.HeatingDataset` in ``resources/data/heating.npz``, in the order of the
component's aero dataset: the inputs ``p_e[i]``, ``T_e[i]``, ``M_e[i]``, ``V_e[i]`` have the
names of the aero FMU's outputs and connect to them one to one; ``T_w[i]`` are the wall
temperatures (from a thermal ROM; their start values are the dataset's, so the FMU runs
standalone); ``p_inf``, ``T_inf``, ``V_inf`` are the freestream (the 6-DOF body's ``p_inf``,
``T_inf``, ``V``) for the stagnation point and the leading edges. A dataset with wall patches
(:class:`..datasets.HeatingDataset`) makes ``T_w[j]`` and the outputs per patch, each patch
heated with its station's edge conditions and geometry at its own wall temperature.

All outputs are algebraic in the inputs (computed when read after the inputs changed, not in
``doStep``); each declares the inputs it depends on.
"""
from __future__ import annotations

import numpy as np

from ..datasets import HeatingDataset
from ..physics import heating as ht
from ..physics import heating_stagnation as hs
from ..physics.heating_air import R_AIR, T_MAX, T_MIN
from .base import FmuInputError, HsvSlave

# the start values of the edge and freestream inputs: Mach 6 at 22.9 km (the IC3X cruise, 1976
# atmosphere), a consistent operating point for a standalone run
_P0, _T0, _MACH0 = 3168.0, 218.9, 6.0
_V0 = round(_MACH0 * float(np.sqrt(1.4 * R_AIR * _T0)), 1)
V_MAX = 2.0e4      # m/s: above orbital speed (no station sees more)
MACH_MAX = 50.0    # as the aero FMU's freestream Mach limit
TRANSITION_MAX = 1.0e12


class HeatingStations(HsvSlave):
    """Convective (Eckert, Fay-Riddell) and radiative heat fluxes at heating stations."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        st = self.static
        data = self.load_dataset(HeatingDataset)
        if (data.patch_names is None) != (data.patch_station is None):
            raise FmuInputError(f"dataset {HeatingDataset.FILE}: patch_names and "
                                "patch_station come together")
        wall, st.patch_station = data.patches()
        ps = st.patch_station
        try:
            st.stations = ht.check_stations(ht.Stations(
                data.station_kind, data.station_running_length, data.station_radius,
                data.station_sweep, data.station_emissivity).at(ps))
        except ValueError as e:
            raise FmuInputError(f"dataset {HeatingDataset.FILE}: {e}") from None
        names = [str(s) for s in data.station_names]
        n, n_wall = len(names), len(wall)
        kind = st.stations.kind                     # per wall patch
        where = [f"heating station {names[ps[j]]}"
                 + ("" if wall[j] == names[ps[j]] else f" (wall patch {wall[j]})")
                 for j in range(n_wall)]
        st.stag = np.flatnonzero(kind == ht.STAGNATION)
        real = self.real
        # --- parameters
        self.k_transition = real(
            "transition", "parameter", 0.0, min=0.0, max=TRANSITION_MAX,
            description="Boundary-layer transition threshold of Re_theta / M_e: turbulent where "
                        "it is reached (0: turbulent everywhere, the seed's worst case; a very "
                        "large value: laminar everywhere)")
        self.k_lewis = real("lewis", "parameter", 1.0, min=0.1, max=10.0,
                            description="Lewis number of the Fay-Riddell stagnation heating "
                                        "(the seed takes 1)")
        self.k_equilibrium = self.boolean(
            "equilibrium", "parameter", True,
            description="Post-shock state of the stagnation heating: true equilibrium "
                        "(vibrationally excited air), false frozen (perfect gas)")

        def per_station(quantity, causality, unit, what, start=0.0, **kw):
            starts = np.broadcast_to(np.asarray(start, dtype=float), (n,))
            return np.array([real(f"{quantity}[{i + 1}]", causality, float(starts[i]),
                                  unit=unit, description=f"{what} at heating station {names[i]}",
                                  **kw) for i in range(n)], dtype=np.intp)

        # --- inputs
        edge = dict(causality="input")
        self.k_p = per_station("p_e", unit="Pa", what="Edge pressure (the aero FMU's p_e)",
                               start=_P0, min=0.0, **edge)
        self.k_T = per_station("T_e", unit="K", what="Edge temperature (the aero FMU's T_e)",
                               start=_T0, min=T_MIN, max=T_MAX, **edge)
        self.k_M = per_station("M_e", unit="1", what="Edge Mach number (the aero FMU's M_e)",
                               start=_MACH0, min=0.0, max=MACH_MAX, **edge)
        self.k_V = per_station("V_e", unit="m/s", what="Edge velocity (the aero FMU's V_e)",
                               start=_V0, min=0.0, max=V_MAX, **edge)
        self.k_Tw = np.array([real(f"T_w[{j + 1}]", "input",
                                   float(data.wall_temperature[ps[j]]), unit="K",
                                   description=f"Wall temperature at {where[j]}", min=T_MIN,
                                   max=T_MAX) for j in range(n_wall)], dtype=np.intp)
        self.k_pinf = real("p_inf", "input", _P0, unit="Pa", min=0.0,
                           description="Freestream static pressure (the 6-DOF body's p_inf)")
        self.k_Tinf = real("T_inf", "input", _T0, unit="K", min=T_MIN, max=T_MAX,
                           description="Freestream static temperature (the 6-DOF body's T_inf)")
        self.k_Vinf = real("V_inf", "input", _V0, unit="m/s", min=0.0, max=V_MAX,
                           description="Airspeed (the 6-DOF body's V)")
        # --- outputs and what each depends on
        nm = self.real_names
        free = [nm[k] for k in (self.k_pinf, self.k_Tinf, self.k_Vinf)]

        def deps(i, radiation):
            own = [nm[self.k_Tw[i]]]
            if kind[i] != ht.STAGNATION:
                own = [nm[k[ps[i]]] for k in (self.k_p, self.k_T, self.k_M, self.k_V)] + own
            if kind[i] != ht.SURFACE:
                own += free
            elif radiation:
                own.append(nm[self.k_Tinf])
            return own

        def out(quantity, unit, what, radiation=False, state=False):
            return np.array([real(
                f"{quantity}[{i + 1}]", "output", unit=unit,
                depends_on=[] if state and kind[i] != ht.SURFACE else deps(i, radiation),
                description=f"{what} at {where[i]} ({kind[i]})")
                for i in range(n_wall)], dtype=np.intp)

        self.o_qw = out("q_w", "W/m2", "Net heat flux into the wall (convection minus radiation "
                                       "eps sigma (T_w^4 - T_inf^4))", radiation=True)
        self.o_qc = out("q_conv", "W/m2", "Convective heat flux into the wall")
        self.o_Taw = out("T_aw", "K", "Adiabatic wall temperature of the convective model "
                                      "(recovery temperature; total temperature at a "
                                      "stagnation point)")
        self.o_state = out("bl_state", "1", "Boundary-layer state: 1 turbulent, 0 laminar, -1 no "
                                            "attached layer (stagnation point, leading edge, "
                                            "separated flow)", state=True)
        self.o_qstag = None
        if st.stag.size:
            self.o_qstag = real(
                "q_stag", "output", unit="W/m2", depends_on=free + [nm[self.k_Tw[st.stag[0]]]],
                description=f"Fay-Riddell stagnation-point convective heat flux at station "
                            f"{names[ps[st.stag[0]]]} (nose radius "
                            f"{float(st.stations.radius[st.stag[0]]):.4g} m)")
        self.freeze_interface()

    # ---------------------------------------------------------------- FMI
    def initialize(self):
        self.refresh_outputs()

    def do_step(self, current_time, step_size):
        return True  # no state: the outputs are algebraic and computed when read

    def _shock(self, free: tuple):
        """The post-shock state of the freestream ``free`` (p_inf, T_inf, V_inf, equilibrium),
        kept for the next evaluation: a pure function of these inputs, so not FMU state."""
        st = self.static
        if st.stag.size == 0 and not np.any(st.stations.kind == ht.LEADING_EDGE):
            return None
        if getattr(st, "shock_for", None) != free:
            st.shock, st.shock_for = None, None
            st.shock = hs.post_shock_state(*free[:3], equilibrium=free[3])
            st.shock_for = free
        return st.shock

    def refresh_outputs(self):
        r = self.r
        free = (float(r[self.k_pinf]), float(r[self.k_Tinf]), float(r[self.k_Vinf]),
                bool(self.b[self.k_equilibrium]))
        try:
            ps = self.static.patch_station
            h = ht.station_heating(
                self.static.stations, r[self.k_p][ps], r[self.k_T][ps], r[self.k_M][ps],
                r[self.k_V][ps], r[self.k_Tw], p_inf=free[0], T_inf=free[1], V_inf=free[2],
                transition=float(r[self.k_transition]), equilibrium=free[3],
                lewis=float(r[self.k_lewis]), shock=self._shock(free))
        except ValueError as e:
            raise FmuInputError(f"heating: {e}; caused by input {self.suspects()}") from None
        r[self.o_qw], r[self.o_qc], r[self.o_Taw], r[self.o_state] = (
            h.q_w, h.q_conv, h.T_aw, h.state)
        if self.o_qstag is not None:
            r[self.o_qstag] = h.q_stag
