"""Aerodynamic heating at a component's heating stations (seed 2.5): what the heating FMU
computes, one call per evaluation, vectorised over the stations.

Each station has a kind (:data:`KINDS`, the panel meshes' station kinds):

* ``stagnation`` (the nose cap's polar fan): Fay-Riddell on a sphere of the station's radius
  (:mod:`.heating_stagnation`);
* ``leading_edge`` (a fin's leading-edge strip): the swept-cylinder combination of the
  cylinder's Fay-Riddell stagnation line (the station's radius) and the Eckert heating of the
  strip with the station's sweep;
* ``surface``: Eckert's reference temperature on the station's edge conditions and running
  length (:mod:`.heating_eckert`).

Every station also radiates: the net flux into the wall is q_w = q_conv - eps sigma
(T_w^4 - T_inf^4) (2.54). The models: :mod:`.heating_air` (properties, radiation),
:mod:`.heating_eckert`, :mod:`.heating_stagnation`.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .heating_air import check_fraction, check_temperature, radiated_flux
from .heating_eckert import eckert_heating
from .heating_stagnation import (PostShock, post_shock_state, stagnation_heating,
                                 swept_leading_edge)

STAGNATION, LEADING_EDGE, SURFACE = "stagnation", "leading_edge", "surface"
KINDS = (STAGNATION, LEADING_EDGE, SURFACE)
#: boundary-layer state per station as published: laminar, turbulent, or neither (a
#: stagnation point or leading edge, whose Fay-Riddell layer is laminar by construction, or a
#: surface station without an attached layer)
LAMINAR, TURBULENT, NO_LAYER = 0.0, 1.0, -1.0


class Stations(NamedTuple):
    """The fixed description of a station set (from the heating dataset)."""

    kind: np.ndarray            #: str per station, one of KINDS
    running_length: np.ndarray  #: m
    radius: np.ndarray          #: m (stagnation and leading-edge stations)
    sweep: np.ndarray           #: rad (leading-edge stations)
    emissivity: np.ndarray      #: of the wall, [0, 1]

    def at(self, index) -> "Stations":
        """The stations ``index`` picks, in its order (repeats allowed: the wall patches or
        faces of a station each get its description)."""
        return Stations(*(np.asarray(v)[index] for v in self))


class StationHeating(NamedTuple):
    """Per station, except ``q_stag``."""

    q_w: np.ndarray       #: net heat flux into the wall, convection minus radiation, W/m^2
    q_conv: np.ndarray    #: convective part, W/m^2
    q_rad: np.ndarray     #: radiated, eps sigma (T_w^4 - T_inf^4), W/m^2
    T_aw: np.ndarray      #: adiabatic wall temperature of the convective model, K
    state: np.ndarray     #: LAMINAR, TURBULENT or NO_LAYER
    q_stag: float         #: Fay-Riddell flux at the (first) stagnation station, NaN if none


def check_stations(st: Stations) -> Stations:
    """Refuse unknown kinds and radii that the stagnation-type stations cannot use."""
    kind = np.asarray(st.kind).astype(str)
    unknown = sorted(set(kind) - set(KINDS))
    if unknown:
        raise ValueError(f"station kinds {unknown} are not among {KINDS}")
    blunt = kind != SURFACE
    bad = blunt & ~(np.asarray(st.radius) > 0.0)
    if bad.any():
        j = int(np.flatnonzero(bad)[0])
        raise ValueError(f"station {j} of kind {str(kind[j])!r} needs a radius > 0 m; got "
                         f"{float(st.radius[j])!r}")
    check_fraction(st.emissivity, "emissivity")
    return st._replace(kind=kind)


def station_heating(st: Stations, p_e, T_e, M_e, V_e, T_w, *, p_inf: float, T_inf: float,
                    V_inf: float, transition: float = 0.0, equilibrium: bool = True,
                    lewis: float = 1.0, shock: PostShock | None = None) -> StationHeating:
    """Heat fluxes at every station of ``st`` (checked by :func:`check_stations`) for the edge
    conditions and wall temperatures given per station and the freestream ``p_inf``,
    ``T_inf``, airspeed ``V_inf``. ``transition``, ``equilibrium``, ``lewis``: see
    :func:`.heating_eckert.eckert_heating` and :func:`.heating_stagnation.stagnation_heating`;
    ``shock``: the :func:`.heating_stagnation.post_shock_state` of this freestream, when the
    caller keeps it. Bad inputs raise ``ValueError`` naming the input and the limit."""
    T_w = np.broadcast_to(check_temperature(T_w, "T_w"), np.shape(st.kind))
    T_inf = float(check_temperature(T_inf, "T_inf"))
    ek = eckert_heating(p_e, T_e, M_e, V_e, T_w, st.running_length, transition=transition)
    q_conv, T_aw = ek.q_conv.copy(), ek.T_r.copy()
    state = np.where(ek.attached, np.where(ek.turbulent, TURBULENT, LAMINAR), NO_LAYER)
    blunt = np.flatnonzero(st.kind != SURFACE)
    q_stag = float("nan")
    if blunt.size:
        if shock is None:
            shock = post_shock_state(p_inf, T_inf, V_inf, equilibrium=equilibrium)
        cylinder = st.kind[blunt] == LEADING_EDGE
        fr = stagnation_heating(p_inf, T_inf, V_inf, T_w[blunt], st.radius[blunt],
                                equilibrium=equilibrium, lewis=lewis, cylinder=cylinder,
                                state=shock)
        q_blunt = np.where(cylinder, swept_leading_edge(fr.q_conv, q_conv[blunt],
                                                        st.sweep[blunt]), fr.q_conv)
        q_conv[blunt] = q_blunt
        T_aw[blunt] = np.where(cylinder, T_aw[blunt], shock.T0)
        state[blunt] = NO_LAYER
        stag = np.flatnonzero(~cylinder)
        if stag.size:
            q_stag = float(fr.q_conv[stag[0]])
    q_rad = radiated_flux(T_w, T_inf, st.emissivity)
    return StationHeating(q_conv - q_rad, q_conv, q_rad, T_aw, state, q_stag)
