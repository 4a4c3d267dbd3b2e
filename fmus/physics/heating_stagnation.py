"""Fay-Riddell stagnation heating of noses and leading edges (seed 2.5.2, (2.55)-(2.66)).

Pure numpy, vectorised over stations (the freestream state is one flight condition).

Post-shock state (seed: "frozen or at equilibrium"):

* **frozen**: the perfect-gas normal shock of :func:`.gas_dynamics.normal_shock` with
  gamma = 1.4 ((2.20)-(2.22)), gamma_2 = 1.4;
* **equilibrium**: the normal shock of thermally perfect air whose vibration is in equilibrium,
  with the oscillator enthalpy of :func:`.heating_air.enthalpy_vibrating` (the integral of
  (2.53)); mass, momentum and energy are solved together by Newton's method on the density
  ratio (the seed matches h = c_p(T_2) T_2 with NASA polynomials, (2.55)-(2.56): we use
  the oscillator of (2.53) for both c_p and h, so the two are consistent), gamma_2 from (2.57).
  No dissociation (see :mod:`.heating_air`).

Then (2.58)-(2.63): u_2 = u_1 rho_1 / rho_2, M_2 = u_2 / a_2, and the stagnation state by the
isentropic relations with gamma_2; for the equilibrium state the stagnation temperature is the
one whose enthalpy is the total enthalpy h_0 = h(T_inf) + V^2/2 (exact energy conservation,
instead of (2.62)'s constant gamma_2). The total enthalpy in (2.66) is that h_0 in both cases.

Two departures from the seed's text, both to the classical forms its references use:

1. (2.64): the wall density is taken at the stagnation pressure p_0 (the pressure at the wall
   under the stagnation point, the boundary-layer edge), not the post-shock static p_2.
2. (2.65): the Newtonian velocity gradient is (1/r) sqrt(2 (p_0 - p_inf) / rho_0) with the
   freestream pressure p_inf (Newtonian theory over a sphere: p_e(phi) = p_inf + (p_0 - p_inf)
   cos^2 phi); the printed p_0 - p_2 would be the small dynamic pressure behind the shock.

Fay-Riddell (2.66): q = 0.763 Pr^-0.6 (rho_w mu_w)^0.1 (rho_0 mu_0)^0.4 [1 + (Le^m - 1)
h_D / h_0] (h_0 - h_w) sqrt(du/dx), m = 0.52 for an equilibrium and 0.63 for a frozen boundary
layer on a catalytic wall (Fay and Riddell 1958; the seed prints 0.54, which does not matter at
its Le = 1, our default too). Stagnation line of a cylinder (an unswept leading edge): the
same with 0.57 for 0.763 (Fay and Riddell's two-dimensional coefficient, as in Hirschel, Basics
of Aerothermodynamics). Swept leading edge: the seed gives none; we combine the cylinder's
stagnation line and the flat-plate (Eckert) heating of the leading-edge strip as
q = sqrt(q_cyl^2 cos^2 Lambda + q_fp^2 sin^2 Lambda), the engineering combination of Tauber,
Menees and Adelman (J. Aircraft 24 (9), 1987), who write the cylinder term as half the squared
flux of a sphere of the same radius; we use the cylinder's own Fay-Riddell flux. It gives the
cylinder unswept and the flat plate at 90 deg.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .gas_dynamics import normal_shock
from .heating_air import (GAMMA, PRANDTL, R_AIR, check_nonnegative,
                          check_temperature, cp_vibrating, enthalpy_perfect, enthalpy_vibrating,
                          sutherland_viscosity, temperature_from_enthalpy, T_MAX)

H_DISSOCIATION = 24.657e6   # J/kg, the seed's dissociation enthalpy of air (2.66)
FAY_RIDDELL_SPHERE = 0.763
FAY_RIDDELL_CYLINDER = 0.57
LEWIS_EXPONENT = {True: 0.52, False: 0.63}   # equilibrium / frozen (catalytic wall)
SHOCK_ITERATIONS = 30       # at most, Newton on the density ratio (round-off by ~5)


class PostShock(NamedTuple):
    """The state behind the normal shock and at the stagnation point (scalars or arrays)."""

    p2: np.ndarray
    rho2: np.ndarray
    T2: np.ndarray
    u2: np.ndarray
    gamma2: np.ndarray
    p0: np.ndarray
    rho0: np.ndarray
    T0: np.ndarray
    h0: np.ndarray       #: total enthalpy h(T_inf) + V^2/2, J/kg


def _equilibrium_shock(p1, T1, u1):
    """rho2/rho1 and T2 of the thermally perfect normal shock (vibration in equilibrium):
    Newton's method on eps = rho1/rho2 for the energy equation h(T2) = h1 + u1^2 (1 - eps^2)/2,
    where momentum and the equation of state give T2 = p2 eps / (rho1 R) with
    p2 = p1 + rho1 u1^2 (1 - eps), from the perfect-gas shock (a few iterations)."""
    rho1, h1, u1sq = p1 / (R_AIR * T1), enthalpy_vibrating(T1), u1 * u1
    eps = 1.0 / normal_shock(np.maximum(u1 / np.sqrt(GAMMA * R_AIR * T1), 1.0)).rho_ratio
    for _ in range(SHOCK_ITERATIONS):
        p2 = p1 + rho1 * u1sq * (1.0 - eps)
        T2 = p2 * eps / (rho1 * R_AIR)
        f = enthalpy_vibrating(T2) - h1 - 0.5 * u1sq * (1.0 - eps * eps)
        df = cp_vibrating(T2) * (p2 - eps * rho1 * u1sq) / (rho1 * R_AIR) + u1sq * eps
        step = f / df
        eps = eps - step
        if np.all(np.abs(step) <= 1e-15):
            break
    p2 = p1 + rho1 * u1sq * (1.0 - eps)
    return 1.0 / eps, p2 * eps / (rho1 * R_AIR)


def post_shock_state(p_inf, T_inf, V, *, equilibrium: bool = True) -> PostShock:
    """The normal-shock and stagnation state ahead of a stagnation point (module docstring).
    A subsonic freestream has no shock: state 2 is the freestream."""
    p1 = check_nonnegative(p_inf, "p_inf", "Pa")
    T1 = check_temperature(T_inf, "T_inf")
    u1 = check_nonnegative(V, "V_inf", "m/s")
    if np.any(p1 <= 0.0):
        raise ValueError(f"p_inf must be > 0 Pa for a stagnation point; got "
                         f"{float(np.min(p1))!r}")
    mach = u1 / np.sqrt(GAMMA * R_AIR * T1)
    shocked = mach >= 1.0
    h0 = (enthalpy_vibrating(T1) if equilibrium else enthalpy_perfect(T1)) + 0.5 * u1 * u1
    if equilibrium:
        r21, T2 = _equilibrium_shock(p1, T1, u1)
        cp2 = cp_vibrating(T2)
        gamma2 = cp2 / (cp2 - R_AIR)                                  # (2.57)
    else:
        ns = normal_shock(np.maximum(mach, 1.0))
        r21, T2 = ns.rho_ratio, T1 * ns.T_ratio
        gamma2 = np.full(np.shape(T2), GAMMA)
    r21, T2 = np.where(shocked, r21, 1.0), np.where(shocked, T2, T1)
    rho2 = p1 / (R_AIR * T1) * r21
    p2 = rho2 * R_AIR * T2
    u2 = u1 / r21                                                      # (2.59)
    m2sq = u2 * u2 / (gamma2 * R_AIR * T2)                            # (2.58), (2.60)
    f = 1.0 + 0.5 * (gamma2 - 1.0) * m2sq
    p0 = p2 * f ** (gamma2 / (gamma2 - 1.0))                          # (2.63)
    if equilibrium:
        T0 = temperature_from_enthalpy(h0)
        rho0 = p0 / (R_AIR * T0)
    else:
        T0 = T2 * f                                                    # (2.62)
        rho0 = rho2 * f ** (1.0 / (gamma2 - 1.0))                     # (2.61)
    hot = T0 > T_MAX
    if np.any(hot):
        j = np.unravel_index(int(np.flatnonzero(hot)[0]), np.shape(hot))
        pick = lambda a: float(np.broadcast_to(a, np.shape(hot))[j])  # noqa: E731
        raise ValueError(f"V_inf = {pick(u1)!r} m/s at T_inf = {pick(T1)!r} K gives a "
                         f"stagnation temperature of {pick(T0)!r} K, above {T_MAX!r} K, the "
                         "limit of the air model (no dissociation)")
    return PostShock(p2, rho2, T2, u2, gamma2, p0, rho0, T0, h0)


def newtonian_velocity_gradient(p0, p_inf, rho0, radius):
    """Stagnation-point velocity gradient du_e/dx = (1/r) sqrt(2 (p_0 - p_inf) / rho_0), the
    modified Newtonian solution over a sphere or cylinder of radius r ((2.65), with p_inf)."""
    return np.sqrt(2.0 * np.maximum(p0 - p_inf, 0.0) / rho0) / radius


def fay_riddell(du_dx, rho_w, mu_w, rho_e, mu_e, h0, h_w, *, lewis: float = 1.0,
                h_d: float = H_DISSOCIATION, equilibrium: bool = True,
                coefficient: float = FAY_RIDDELL_SPHERE, prandtl: float = PRANDTL):
    """The Fay-Riddell heat flux (2.66), W/m^2 (the state arguments in SI units; any
    consistent units give the flux in the matching unit)."""
    m = LEWIS_EXPONENT[bool(equilibrium)]
    return (coefficient * prandtl ** -0.6 * (rho_w * mu_w) ** 0.1 * (rho_e * mu_e) ** 0.4
            * (1.0 + (lewis ** m - 1.0) * h_d / h0) * (h0 - h_w) * np.sqrt(du_dx))


class StagnationHeating(NamedTuple):
    q_conv: np.ndarray     #: convective heat flux into the wall, W/m^2
    du_dx: np.ndarray      #: velocity gradient, 1/s
    state: PostShock
    h_w: np.ndarray        #: wall enthalpy, J/kg


def stagnation_heating(p_inf, T_inf, V, T_w, radius, *, equilibrium: bool = True,
                       lewis: float = 1.0, cylinder=False,
                       state: PostShock | None = None) -> StagnationHeating:
    """Stagnation-point heating of spheres (``cylinder`` False) or the stagnation line of
    unswept cylinders (``cylinder`` True, per element where an array) of ``radius`` [m] at wall
    temperatures ``T_w`` [K]; ``state``: the :func:`post_shock_state` of the same freestream,
    when the caller has it already."""
    T_w = check_temperature(T_w, "T_w")
    radius = np.asarray(radius, dtype=float)
    if not np.all(np.isfinite(radius) & (radius > 0.0)):
        raise ValueError(f"the nose or leading-edge radius must be > 0 m; got {radius!r}")
    if not lewis > 0.0:
        raise ValueError(f"Lewis number must be > 0; got {lewis!r}")
    s = post_shock_state(p_inf, T_inf, V, equilibrium=equilibrium) if state is None else state
    h_w = enthalpy_vibrating(T_w) if equilibrium else enthalpy_perfect(T_w)
    du_dx = newtonian_velocity_gradient(s.p0, p_inf, s.rho0, radius)
    rho_w = s.p0 / (R_AIR * T_w)                                      # (2.64) at p_0
    coefficient = np.where(cylinder, FAY_RIDDELL_CYLINDER, FAY_RIDDELL_SPHERE)
    q = fay_riddell(du_dx, rho_w, sutherland_viscosity(T_w), s.rho0, sutherland_viscosity(s.T0),
                    s.h0, h_w, lewis=lewis, equilibrium=equilibrium, coefficient=coefficient)
    return StagnationHeating(q, du_dx, s, h_w)


def swept_leading_edge(q_cylinder, q_flat_plate, sweep):
    """Heating of a swept cylindrical leading edge from the unswept cylinder's stagnation line
    and the flat-plate heating of the same strip: sqrt(q_cyl^2 cos^2 L + q_fp^2 sin^2 L)
    (module docstring); the sign of the larger term is kept (a wall hotter than recovery)."""
    c, s = np.cos(sweep), np.sin(sweep)
    q2 = (q_cylinder * c) ** 2 + (q_flat_plate * s) ** 2
    sign = np.where(np.abs(q_cylinder * c) >= np.abs(q_flat_plate * s), np.sign(q_cylinder),
                    np.sign(q_flat_plate))
    return sign * np.sqrt(q2)


__all__ = ["H_DISSOCIATION", "PostShock", "post_shock_state", "newtonian_velocity_gradient",
           "fay_riddell", "StagnationHeating", "stagnation_heating", "swept_leading_edge"]
