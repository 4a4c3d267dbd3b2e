"""1976 U.S. Standard Atmosphere, geometric altitude -5 km to 86 km, in pure numpy.

Reference: *U.S. Standard Atmosphere, 1976*, NOAA, NASA and USAF, Washington D.C.,
October 1976, NOAA-S/T 76-1562 (also NASA-TM-X-74335). Equation and table numbers
below are those of Part 1 of that document.

What is implemented (the standard's own model below 86 km):

* geometric altitude Z -> geopotential altitude H with the standard's effective
  Earth radius r0 = 6 356 766 m (eq. 18), H = r0 Z / (r0 + Z);
* seven layers in geopotential altitude with a linear molecular-scale temperature
  T_M = T_M,b + L_M,b (H - H_b) (eq. 23, Table 4);
* pressure from the hydrostatic equation integrated in H (eqs. 33a, 33b):
  P = P_b [T_M,b / T_M]^(g0' M0 / (R* L_M,b)) for L_M,b != 0 and
  P = P_b exp(-g0' M0 (H - H_b) / (R* T_M,b)) for the isothermal layers; the base
  pressures P_b are chained up from P0 = 101 325 Pa once, at import, from these
  formulas (not typed in);
* density rho = P M0 / (R* T_M) (eq. 42 with T/M = T_M/M0);
* kinetic temperature T = T_M (M / M0) (eq. 21), with M/M0 = 1 below 80 km and
  interpolated linearly in geometric altitude in the standard's Table 8 between
  80 and 86 km;
* speed of sound C_s = (gamma R* T / M)^(1/2) (eq. 50). Because T/M = T_M/M0 this
  is computed as (gamma R* T_M / M0)^(1/2): the standard's sound speed uses the
  *molecular-scale* temperature with the sea-level molecular weight (equivalently
  the kinetic temperature with the local M), not the kinetic temperature with M0.
  The two differ by sqrt(M/M0), at most 2.1e-4 (at 86 km); the standard's
  Table III value at 86 km, 274.10 m/s, is the T_M form.

Constants are the standard's, exactly: g0' = 9.80665 m^2/(s^2 m'), R* = 8314.32
J/(kmol K) (the standard's value, not CODATA), M0 = 28.9644 kg/kmol, gamma = 1.4,
T0 = 288.15 K, P0 = 101 325 Pa.

Conventions: every function accepts a scalar or an array-like; array inputs give
``numpy.ndarray`` outputs of the same shape, scalar inputs (Python or numpy
scalars, 0-d arrays) give Python ``float`` outputs.
"""

from __future__ import annotations

import bisect
import math
from typing import NamedTuple

import numpy as np

__all__ = [
    "H_MIN",
    "H_MAX",
    "R0_GEOPOTENTIAL",
    "AtmosphereRangeError",
    "AtmosphereState",
    "geopotential_altitude",
    "geometric_altitude",
    "us1976",
]

# ---------------------------------------------------------------------------
# Limits and constants (NOAA-S/T 76-1562, Part 1, Table 2 and section 1.2)
# ---------------------------------------------------------------------------

#: Lowest geometric altitude of the standard's tables [m].
H_MIN = -5000.0
#: Highest geometric altitude of the homogeneously mixed region modelled here [m].
H_MAX = 86000.0
#: Effective Earth radius r0 of the geopotential-altitude relation (eq. 18) [m].
R0_GEOPOTENTIAL = 6356766.0

G0 = 9.80665  # g0', m^2/(s^2 m') (geopotential metre)
R_STAR = 8314.32  # R*, J/(kmol K) -- the 1976 standard's value
M0 = 28.9644  # sea-level mean molecular weight, kg/kmol
GAMMA = 1.4  # ratio of specific heats of air
T0 = 288.15  # sea-level temperature, K
P0 = 101325.0  # sea-level pressure, Pa

# Table 4: layer bases in geopotential altitude [m'] and molecular-scale
# temperature gradients L_M,b [K/m'].  The top of layer 6 is 84 852 m'
# (86 km geometric).
_H_BASE = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0])
_LAPSE = np.array([-6.5, 0.0, 1.0, 2.8, 0.0, -2.8, -2.0]) * 1e-3
#: Geopotential altitude of the top of the seventh layer [m'].
H_TOP_GEOPOTENTIAL = 84852.0

# Table 8: M/M0 against geometric altitude, 80 to 86 km in 0.5 km steps.
_Z_MRATIO = np.arange(80000.0, 86000.0 + 1.0, 500.0)
_M_RATIO = np.array([
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579,
])

_GMR = G0 * M0 / R_STAR  # g0' M0 / R*, K/m'


def _base_values():
    """Base temperatures T_M,b (eq. 23) and pressures P_b (eqs. 33a/33b) of the
    seven layers, chained up from T0 and P0 -- computed, not typed in."""
    n = _H_BASE.size
    tb = np.empty(n)
    pb = np.empty(n)
    tb[0], pb[0] = T0, P0
    for i in range(n - 1):
        dh = _H_BASE[i + 1] - _H_BASE[i]
        tb[i + 1] = tb[i] + _LAPSE[i] * dh
        if _LAPSE[i] == 0.0:
            pb[i + 1] = pb[i] * np.exp(-_GMR * dh / tb[i])
        else:
            pb[i + 1] = pb[i] * (tb[i] / tb[i + 1]) ** (_GMR / _LAPSE[i])
    return tb, pb


_T_BASE, _P_BASE = _base_values()


class AtmosphereRangeError(ValueError):
    """Altitude outside [H_MIN, H_MAX] (geometric, m) or not finite."""


class AtmosphereState(NamedTuple):
    """Atmospheric state at a geometric altitude (SI units).

    T: kinetic temperature [K]; p: pressure [Pa]; rho: density [kg/m^3];
    a: speed of sound [m/s].
    """

    T: object
    p: object
    rho: object
    a: object


def _out(x, scalar):
    return float(x) if scalar else x


def geopotential_altitude(z):
    """Geopotential altitude H [m'] from geometric altitude Z [m].

    U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), eq. 18:
    H = r0 Z / (r0 + Z) with r0 = 6 356 766 m. No range check (pure conversion).
    Scalar in -> float out; array in -> ndarray of the same shape.
    """
    zz = np.asarray(z, dtype=float)
    return _out(R0_GEOPOTENTIAL * zz / (R0_GEOPOTENTIAL + zz), zz.ndim == 0)


def geometric_altitude(h):
    """Geometric altitude Z [m] from geopotential altitude H [m'].

    Inverse of eq. 18 of the U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF,
    NOAA-S/T 76-1562): Z = r0 H / (r0 - H), r0 = 6 356 766 m. No range check.
    Scalar in -> float out; array in -> ndarray of the same shape.
    """
    hh = np.asarray(h, dtype=float)
    return _out(R0_GEOPOTENTIAL * hh / (R0_GEOPOTENTIAL - hh), hh.ndim == 0)


def _check_range(z):
    bad = ~np.isfinite(z) | (z < H_MIN) | (z > H_MAX)
    if np.any(bad):
        values = z[bad]
        value = float(values.flat[0])
        more = "" if values.size == 1 else f" (first of {values.size} offending values)"
        raise AtmosphereRangeError(
            f"geometric altitude {value!r} m is outside the 1976 U.S. Standard "
            f"Atmosphere range [{H_MIN:.0f}, {H_MAX:.0f}] m{more}"
        )


def us1976(z):
    """1976 U.S. Standard Atmosphere at geometric altitude ``z`` [m].

    Implements U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562),
    Part 1: eq. 18 (Z -> H), eq. 23 and Table 4 (molecular-scale temperature),
    eqs. 33a/33b (pressure), eq. 42 (density), eq. 21 with Table 8 (kinetic
    temperature, M/M0 interpolated linearly in Z between 80 and 86 km) and eq. 50
    (speed of sound, computed as sqrt(gamma R* T_M / M0) = sqrt(gamma R* T / M)).

    Parameters
    ----------
    z : float or array_like
        Geometric altitude [m], within [H_MIN, H_MAX] = [-5000, 86000] m.

    Returns
    -------
    AtmosphereState
        ``(T, p, rho, a)``: kinetic temperature [K], pressure [Pa], density
        [kg/m^3], speed of sound [m/s]. Python floats for scalar input, ndarrays
        of the input's shape for array input.

    Raises
    ------
    AtmosphereRangeError
        If any altitude is outside [H_MIN, H_MAX] or not finite (NaN, inf); the
        message names the (first) offending value in m and the limits.
    """
    if type(z) is float:  # the 6-DOF's one altitude per step: the same operations on floats
        return _us1976_scalar(z)
    zz = np.asarray(z, dtype=float)
    scalar = zz.ndim == 0
    zf = np.atleast_1d(zz)
    _check_range(zf)

    h = R0_GEOPOTENTIAL * zf / (R0_GEOPOTENTIAL + zf)
    # Layer index: 0 below H = 0 (down to -5 km), 6 up to the top.
    b = np.clip(np.searchsorted(_H_BASE, h, side="right") - 1, 0, _H_BASE.size - 1)
    hb, tb, pb, lb = _H_BASE[b], _T_BASE[b], _P_BASE[b], _LAPSE[b]

    tm = tb + lb * (h - hb)
    iso = lb == 0.0
    lb_safe = np.where(iso, 1.0, lb)
    p = np.where(
        iso,
        pb * np.exp(-_GMR * (h - hb) / tb),
        pb * (tb / tm) ** (_GMR / lb_safe),
    )
    rho = p * M0 / (R_STAR * tm)
    m_ratio = np.interp(zf, _Z_MRATIO, _M_RATIO)  # 1.0 below 80 km
    t = tm * m_ratio
    a = np.sqrt(GAMMA * R_STAR * tm / M0)

    shape = zz.shape
    return AtmosphereState(*(_out(v.reshape(shape), scalar) for v in (t, p, rho, a)))


_H_BASE_F, _LAPSE_F = _H_BASE.tolist(), _LAPSE.tolist()
_T_BASE_F, _P_BASE_F = _T_BASE.tolist(), _P_BASE.tolist()


def _us1976_scalar(z: float) -> AtmosphereState:
    """:func:`us1976` of one altitude (a Python float): the array path's operations in the same
    order on floats, without the array path's ~100 numpy calls. ``math.exp`` and ``**`` are the
    C library's, the same on every x86-64 CPU; numpy's float64 exp and power are the C
    library's too except where numpy dispatches its own SIMD routines (AVX-512 builds: within
    1 ulp each). So the two paths agree to the bit on CPUs without AVX-512 (as where this was
    written) and within 2 ulp everywhere (tested on a grid over the range and every layer
    base); this path itself does not change with the CPU."""
    if not (math.isfinite(z) and H_MIN <= z <= H_MAX):
        _check_range(np.atleast_1d(z))  # raises, with the array path's message
    h = R0_GEOPOTENTIAL * z / (R0_GEOPOTENTIAL + z)
    b = min(max(bisect.bisect_right(_H_BASE_F, h) - 1, 0), len(_H_BASE_F) - 1)
    hb, tb, pb, lb = _H_BASE_F[b], _T_BASE_F[b], _P_BASE_F[b], _LAPSE_F[b]
    tm = tb + lb * (h - hb)
    if lb == 0.0:
        p = pb * math.exp(-_GMR * (h - hb) / tb)
    else:
        p = pb * (tb / tm) ** (_GMR / lb)
    rho = p * M0 / (R_STAR * tm)
    m_ratio = 1.0 if z < _Z_MRATIO_0 else float(np.interp(z, _Z_MRATIO, _M_RATIO))
    return AtmosphereState(tm * m_ratio, p, rho, math.sqrt(GAMMA * R_STAR * tm / M0))


_Z_MRATIO_0 = float(_Z_MRATIO[0])
