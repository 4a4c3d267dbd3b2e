"""The 3-DOF point-mass equations of motion of the seed's terminal phase, (6.14)-(6.17):

    r' = v sin(gamma)                                  (6.14)
    theta' = v cos(gamma) / r                          (6.15)
    v' = -D / m - g sin(gamma)                         (6.16)
    gamma' = (L / m - cos(gamma) (g - v^2 / r)) / v    (6.17)

on a spherical, non-rotating Earth (the suite's ``"round"`` model: radius R = 6 371 008.8 m, the
WGS-84 GM; :mod:`hsv_cosim.fmus.physics.earth`) with the inverse-square gravity g = GM / r^2
(the seed: "gravitational acceleration as a function of altitude") and the 1976 atmosphere
(:func:`hsv_cosim.fmus.physics.atmosphere.us1976`) at the geometric altitude h = r - R.
The seed prints beta for the flight-path angle and x_lon for the longitude; here they are
``gamma`` and the ground range ``x = R theta``.

The state is ``(h, x, v, gamma)`` [m, m, m/s, rad] (r and theta replaced by h = r - R and
x = R theta, the same equations); the control the angle of attack alpha [rad]; lift and drag
L, D = q S C_L, q S C_D with q = rho v^2 / 2 and the Mach number v / a.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.fmus.physics.earth import ROUND

from ..ic3x_flight import MASS_PROPERTIES

R_EARTH = ROUND.a
GM = ROUND.GM
#: seed Table 5.3, "Reserve Fuel Only": the terminal phase follows the cruise that burnt the
#: rest; the one definition of the terminal-phase mass is builders/ic3x_flight.py
MASS_TERMINAL = MASS_PROPERTIES["reserve_fuel"][0]
STATE_NAMES = ("h", "x", "v", "gamma")


@dataclass(frozen=True)
class PointMass:
    """The vehicle as the point-mass equations see it: mass [kg], reference area [m^2] and the
    coefficients ``aero(mach, alpha) -> (C_L, C_D)`` (arrays; e.g. a :class:`.polars.Polars`)."""

    aero: Callable
    s_ref: float
    mass: float = MASS_TERMINAL


def gravity(h):
    """g = GM / (R + h)^2 [m/s^2]."""
    return GM / (R_EARTH + np.asarray(h, float)) ** 2


def forces(vehicle: PointMass, h, v, alpha):
    """Lift and drag [N] and the Mach number at altitude h, speed v and angle of attack alpha."""
    atm = us1976(h)
    mach = v / atm.a
    cl, cd = vehicle.aero(mach, alpha)
    qs = 0.5 * atm.rho * v * v * vehicle.s_ref
    return qs * cl, qs * cd, mach


def rhs(state, alpha, vehicle: PointMass):
    """d(h, x, v, gamma)/dt of (6.14)-(6.17); ``state`` (4, ...) and ``alpha`` broadcast."""
    h, _, v, gamma = np.asarray(state, float)
    lift, drag, _ = forces(vehicle, h, v, alpha)
    r = R_EARTH + h
    g = gravity(h)
    sg, cg = np.sin(gamma), np.cos(gamma)
    return np.array([v * sg,
                     R_EARTH * v * cg / r,
                     -drag / vehicle.mass - g * sg,
                     (lift / vehicle.mass - cg * (g - v * v / r)) / v])


def specific_energy(state):
    """v^2 / 2 - GM / r [J/kg]: its rate is -D v / m, lift doing no work (the tests' check)."""
    h, _, v, _ = np.asarray(state, float)
    return 0.5 * v * v - GM / (R_EARTH + h)
