"""Rigid-body flight mechanics of the main body: 6-DOF equations of motion, integration, outputs.

The seed (Klock 2017, section 4.3.1 "Integration of States") integrates the main-body equations of
motion with Matlab's ode45, the Dormand-Prince 5(4) embedded Runge-Kutta pair with error control
(default normalised tolerance 1e-9).  :func:`integrate` does the same with
:mod:`.dormand_prince` (``scipy.integrate.RK45``'s Dormand-Prince 5(4), bit for bit), over one
communication step with the forces and moments held constant.

State vector ``y`` (13 floats, SI units)
---------------------------------------
===========  ================================================================================
``y[0:3]``   position of the centre of gravity in the Earth model's state frame, m:
             ECEF for ``"round"`` and ``"wgs84"``, the fixed local NED frame for ``"flat"``
``y[3:6]``   velocity of the CG *relative to the Earth* (time derivative of ``y[0:3]`` in the
             state frame), state-frame components, m/s
``y[6:10]``  attitude quaternion ``[w, x, y, z]`` body-to-state-frame (``v_ref = C(q) v_body``)
``y[10:13]`` body angular velocity relative to inertial space, body axes ``(p, q, r)``, rad/s
===========  ================================================================================

Equations (``Omega`` = Earth rate vector, zero for flat and round; ``C`` = body-to-frame DCM)::

    r'     = v
    v'     = C F_b / m + g(r) - 2 Omega x v - Omega x (Omega x r)
    q'     = 0.5 q * [0, omega - C^T Omega]
    omega' = J^-1 (M_b - omega x (J omega))

``F_b`` and ``M_b`` are the external (non-gravitational) force and moment in body axes about the
CG; gravity ``g`` (J2 for WGS-84, see :mod:`fmus.physics.earth`) is added here.  ``J`` is the full
inertia tensor about the CG in body axes, ``J = integral((r.r) I - r r^T) dm`` (so its
off-diagonal entries are the *negated* products of inertia ``-Ixy, -Ixz, -Iyz`` of the usual
convention).  The flat and round models are inertial frames; WGS-84 ECEF rotates, hence the
Coriolis and centrifugal terms.
"""

from __future__ import annotations

import math

import numpy as np

from .atmosphere import us1976
from .dormand_prince import integrate_interval
from .earth import (EarthModel, get_earth, position_from_geodetic, ned_to_frame_quat,
                    _geodetic_scalar, _gravity_scalar)
from .quaternion import quat_from_euler, quat_multiply, quat_to_dcm

__all__ = ["STATE_SIZE", "POSITION", "VELOCITY", "QUATERNION", "OMEGA",
           "initial_state", "derivatives", "integrate", "outputs", "output_values", "OUTPUT_LAYOUT",
           "inertia_inverse"]

STATE_SIZE = 13
POSITION = slice(0, 3)
VELOCITY = slice(3, 6)
QUATERNION = slice(6, 10)
OMEGA = slice(10, 13)

_inv_cache: dict = {}     # inertia tensor bytes -> inverse, so repeated calls skip the 3x3 inverse


def _earth(earth) -> EarthModel:
    return earth if isinstance(earth, EarthModel) else get_earth(earth)


def inertia_inverse(inertia):
    """The inverse of a 3x3 inertia tensor as the equations of motion use it (cached, shared:
    read-only)."""
    inertia = np.asarray(inertia, dtype=float)
    key = inertia.tobytes()
    inv = _inv_cache.get(key)
    if inv is None:
        if len(_inv_cache) > 64:
            _inv_cache.clear()
        inv = np.linalg.inv(inertia.reshape(3, 3))
        inv.flags.writeable = False
        _inv_cache[key] = inv
    return inv


def initial_state(earth, lat, lon, alt, euler, v_body_rel_earth, omega_body, omega_is_inertial=True):
    """Build the 13-element state vector ``y`` (layout in the module docstring).

    Parameters
    ----------
    earth : ``"flat"``, ``"round"``, ``"wgs84"`` or an :class:`~fmus.physics.earth.EarthModel`.
    lat, lon : latitude and longitude, rad (geodetic for WGS-84, geocentric for the sphere, the
        tangent-plane display mapping for flat).
    alt : height above the ellipsoid / sphere / flat ground, m.
    euler : ``(roll, pitch, yaw)`` 3-2-1 Euler angles of the body relative to local NED, rad.
    v_body_rel_earth : ``(u, v, w)`` velocity of the CG relative to the Earth, body axes, m/s.
    omega_body : ``(p, q, r)`` body angular rate, body axes, rad/s.
    omega_is_inertial : if True ``omega_body`` is relative to inertial space (as stored in the
        state); if False it is relative to the Earth (ECEF) frame and the Earth rate is added.
    """
    e = _earth(earth)
    r = position_from_geodetic(e, lat, lon, alt)
    q_nb = quat_from_euler(*euler)
    q_fb = quat_multiply(ned_to_frame_quat(e, lat, lon), q_nb)
    q_fb = q_fb / np.linalg.norm(q_fb)
    c_fb = quat_to_dcm(q_fb)
    v = c_fb @ np.asarray(v_body_rel_earth, dtype=float)
    w = np.array(omega_body, dtype=float)
    if not omega_is_inertial:
        w = w + c_fb.T @ np.array([0.0, 0.0, e.omega])
    y = np.empty(STATE_SIZE)
    y[POSITION] = r
    y[VELOCITY] = v
    y[QUATERNION] = q_fb
    y[OMEGA] = w
    return y


def _make_rhs(earth, mass, inertia, inertia_inv, force_body, moment_body):
    """Right-hand side f(t, y) of the equations of motion with constant loads (plain-float code)."""
    e = _earth(earth)
    we = float(e.omega)
    we2 = we * we
    name = e.name
    flat = name == "flat"
    GM = float(e.GM)
    kJ2 = 1.5 * float(e.J2) * e.a * e.a
    g0 = float(e.g0)
    im = 1.0 / float(mass)
    fx, fy, fz = (c * im for c in np.asarray(force_body, dtype=float).ravel().tolist())
    mx, my, mz = np.asarray(moment_body, dtype=float).ravel().tolist()
    (j11, j12, j13), (j21, j22, j23), (j31, j32, j33) = np.asarray(inertia, dtype=float).reshape(3, 3).tolist()
    if inertia_inv is None:
        inertia_inv = inertia_inverse(inertia)
    (k11, k12, k13), (k21, k22, k23), (k31, k32, k33) = np.asarray(inertia_inv, dtype=float).reshape(3, 3).tolist()
    sqrt = math.sqrt
    array = np.array

    def rhs(t, y):
        x, yy, z, vx, vy, vz, q0, q1, q2, q3, p, q, r = y.tolist()
        s = 2.0 / (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        c11 = 1.0 - s * (q2 * q2 + q3 * q3)
        c12 = s * (q1 * q2 - q0 * q3)
        c13 = s * (q1 * q3 + q0 * q2)
        c21 = s * (q1 * q2 + q0 * q3)
        c22 = 1.0 - s * (q1 * q1 + q3 * q3)
        c23 = s * (q2 * q3 - q0 * q1)
        c31 = s * (q1 * q3 - q0 * q2)
        c32 = s * (q2 * q3 + q0 * q1)
        c33 = 1.0 - s * (q1 * q1 + q2 * q2)
        ax = c11 * fx + c12 * fy + c13 * fz
        ay = c21 * fx + c22 * fy + c23 * fz
        az = c31 * fx + c32 * fy + c33 * fz
        if flat:
            az += g0
        else:
            r2 = x * x + yy * yy + z * z
            gm_r3 = GM / (r2 * sqrt(r2))
            if kJ2:
                k = kJ2 / r2
                t5 = 5.0 * z * z / r2
                gxy = gm_r3 * (1.0 + k * (1.0 - t5))
                ax -= gxy * x
                ay -= gxy * yy
                az -= gm_r3 * (1.0 + k * (3.0 - t5)) * z
            else:
                ax -= gm_r3 * x
                ay -= gm_r3 * yy
                az -= gm_r3 * z
            if we:
                ax += 2.0 * we * vy + we2 * x
                ay += -2.0 * we * vx + we2 * yy
        # body rate relative to the state frame: omega - C^T Omega
        wx = p - we * c31
        wy = q - we * c32
        wz = r - we * c33
        # Euler's equation with the full tensor
        hx = j11 * p + j12 * q + j13 * r
        hy = j21 * p + j22 * q + j23 * r
        hz = j31 * p + j32 * q + j33 * r
        tx = mx - (q * hz - r * hy)
        ty = my - (r * hx - p * hz)
        tz = mz - (p * hy - q * hx)
        return array((
            vx, vy, vz, ax, ay, az,
            -0.5 * (q1 * wx + q2 * wy + q3 * wz),
            0.5 * (q0 * wx + q2 * wz - q3 * wy),
            0.5 * (q0 * wy + q3 * wx - q1 * wz),
            0.5 * (q0 * wz + q1 * wy - q2 * wx),
            k11 * tx + k12 * ty + k13 * tz,
            k21 * tx + k22 * ty + k23 * tz,
            k31 * tx + k32 * ty + k33 * tz,
        ))

    return rhs


def derivatives(t, y, earth, mass, inertia, inertia_inv, force_body, moment_body):
    """Time derivative ``dy/dt`` of the 13-element state (layout and equations: module docstring).

    Parameters
    ----------
    t : time, s (the equations are autonomous; accepted for ODE-solver signatures).
    y : state vector.
    earth : Earth model name or :class:`~fmus.physics.earth.EarthModel`.
    mass : kg.
    inertia, inertia_inv : 3x3 inertia tensor about the CG in body axes (kg m^2) and its inverse
        (``None`` computes and caches it).
    force_body : external force at the CG, body axes, N (gravity is added here).
    moment_body : external moment about the CG, body axes, N m.

    Returns ``[v (m/s), dv/dt (m/s^2, Earth-relative acceleration in the state frame), dq/dt (1/s),
    d omega/dt (rad/s^2, body axes)]``.
    """
    return _make_rhs(earth, mass, inertia, inertia_inv, force_body, moment_body)(t, np.asarray(y, dtype=float))


def integrate(y, t, h, earth, mass, inertia, force_body, moment_body, rtol=1e-9, atol=1e-9,
              first_step=None, inertia_inv=None, max_steps=5000):
    """Integrate the state from ``t`` to ``t + h`` with constant force and moment.

    Uses Dormand-Prince 5(4) with embedded error control, the method of the seed's ode45, Klock
    2017 section 4.3.1 (:func:`.dormand_prince.integrate_interval`: ``scipy.integrate.RK45``
    bit for bit without its per-call set-up), stepped until it lands exactly on
    ``t_bound = t + h``.  The quaternion is renormalised at the end (its sign is left as integrated,
    so the quaternion output is continuous in time).
    The computation is deterministic: the same inputs give bit-identical outputs.

    Parameters
    ----------
    y : 13-element state at ``t`` (not modified).
    t, h : start time and step, s (``h >= 0``; ``h == 0`` returns a copy of ``y``).
    earth, mass, inertia, force_body, moment_body : as in :func:`derivatives` (SI units, loads in
        body axes about the CG).
    rtol, atol : RK45 relative and absolute tolerances (scalar or per-component ``atol``); the
        default 1e-9 is the seed's normalised tolerance.  Position is O(6.4e6 m) on ECEF models, so
        ``rtol`` sets its local error to about ``rtol * 6.4e6`` m per step.
    first_step : initial step size, s; ``None`` lets RK45 choose (two extra function calls).  Pass
        the ``last_step`` of the previous call to continue with the controller's step size.
    max_steps : most accepted RK45 steps in one call (RuntimeError beyond: loads that need more
        are outside any flight envelope, and an unbounded loop would hang the host).
    inertia_inv : optional precomputed inverse of ``inertia``.

    Returns
    -------
    (y_new, last_step, n_steps) : the state at ``t + h``; the step size the error controller
        proposes next (RK45's ``h_abs`` after the final accepted step; possibly larger than ``h``,
        it is clipped to the step when passed back as ``first_step``); the number of accepted steps.
    """
    y = np.asarray(y, dtype=float)
    if not (h >= 0.0 and math.isfinite(h)):
        raise ValueError(f"step h must be finite and >= 0, got {h}")
    if h == 0.0:
        return y.copy(), first_step, 0
    fun = _make_rhs(earth, mass, inertia, inertia_inv, force_body, moment_body)
    t_bound = t + h
    if first_step is not None:
        first_step = min(float(first_step), t_bound - t)
        if not first_step > 0.0:
            first_step = None
    y_new, h_abs, n = integrate_interval(fun, t, y, t_bound, rtol=rtol, atol=atol,
                                         first_step=first_step, max_steps=max_steps)
    y_new = y_new.copy()
    q = y_new[QUATERNION]
    y_new[QUATERNION] = q / math.sqrt(float(q.dot(q)))
    return y_new, h_abs, n


def outputs(y, earth, mass, inertia, force_body, moment_body, inertia_inv=None):
    """Flight-mechanics outputs of state ``y`` with the current loads, as a dict of numpy values.

    Keys (SI units; frames as named):

    ==========================  ==================================================================
    ``position``                (3,) CG position, state frame (ECEF / flat NED), m
    ``latitude``, ``longitude``  rad (geodetic for WGS-84, geocentric for round, display for flat)
    ``altitude``                height above ellipsoid / sphere / flat ground, m
    ``euler``                   (3,) roll, pitch, yaw, 3-2-1 relative to local NED, rad
    ``quaternion``              (4,) body-to-state-frame quaternion ``[w, x, y, z]`` (unit; sign
                                as integrated, continuous in time)
    ``quaternion_ned``          (4,) body-to-local-NED quaternion (same sign convention)
    ``v_body``                  (3,) u, v, w: CG velocity relative to the Earth, body axes, m/s
    ``v_ned``                   (3,) CG velocity relative to the Earth, local NED, m/s
    ``omega_body``              (3,) p, q, r: body rate relative to inertial space, body axes, rad/s
    ``accel_body``              (3,) inertial acceleration of the CG (second time derivative of the
                                position in an inertial frame), body axes:
                                ``F_b/m + C^T g(r)`` with ``g`` the gravitational acceleration,
                                m/s^2.  It includes gravity; it is *not* an accelerometer reading.
    ``specific_force_body``     (3,) ``F_b/m``: what an ideal accelerometer at the CG reads, m/s^2
    ``omega_dot_body``          (3,) ``d omega/dt``, body axes, rad/s^2 (inertial angular
                                acceleration; equal in body and inertial axes for omega itself)
    ``flight_path_angle``       ``atan2(-v_down, |v_horizontal|)`` of the Earth-relative velocity, rad
    ``airspeed``                Earth-relative speed (no wind), m/s
    ``alpha``                   angle of attack ``atan2(w, u)``, rad
    ``beta``                    sideslip ``asin(v / V)`` (0 when V = 0), rad
    ``gravity``                 local gravitational acceleration magnitude (NESC localGravity:
                                J2 gravitational, no centrifugal), m/s^2
    ``T``, ``p``, ``rho``, ``a``  1976 US Standard Atmosphere at the geodetic altitude: K, Pa,
                                kg/m^3, m/s
    ``mach``                    airspeed / a
    ``qbar``                    dynamic pressure ``0.5 rho V^2``, Pa
    ==========================  ==================================================================

    Raises ``fmus.physics.atmosphere.AtmosphereRangeError`` (propagated) when the altitude is
    outside the atmosphere model.
    """
    values = output_values(y, earth, mass, inertia, force_body, moment_body, inertia_inv)
    out, k = {}, 0
    for key, n in OUTPUT_LAYOUT:
        out[key] = np.array(values[k:k + n]) if n > 1 else np.float64(values[k])
        k += n
    return out


#: (key of :func:`outputs`, length) in the order of :func:`output_values`
OUTPUT_LAYOUT = (
    ("position", 3), ("latitude", 1), ("longitude", 1), ("altitude", 1), ("euler", 3),
    ("quaternion", 4), ("v_body", 3), ("v_ned", 3), ("omega_body", 3), ("accel_body", 3),
    ("specific_force_body", 3), ("omega_dot_body", 3), ("flight_path_angle", 1),
    ("airspeed", 1), ("alpha", 1), ("beta", 1), ("gravity", 1), ("T", 1), ("p", 1), ("rho", 1),
    ("a", 1), ("mach", 1), ("qbar", 1), ("quaternion_ned", 4),
)


def output_values(y, earth, mass, inertia, force_body, moment_body, inertia_inv=None):
    """The values of :func:`outputs` as one list of floats, in the order of
    :data:`OUTPUT_LAYOUT` (the same numbers: an FMU writes them with one indexed assignment
    instead of building the dict's 24 numpy objects). Arguments as :func:`outputs`."""
    e = _earth(earth)
    y = np.asarray(y, dtype=float)
    x, yy, z, vx, vy, vz, q0, q1, q2, q3, p, q, r = y.tolist()
    lat, lon, alt = _geodetic_scalar(e, x, yy, z)

    # body -> state frame DCM (y holds a unit quaternion; normalised defensively, sign kept)
    nq = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
    q0, q1, q2, q3 = q0 / nq, q1 / nq, q2 / nq, q3 / nq
    c11 = 1.0 - 2.0 * (q2 * q2 + q3 * q3)
    c12 = 2.0 * (q1 * q2 - q0 * q3)
    c13 = 2.0 * (q1 * q3 + q0 * q2)
    c21 = 2.0 * (q1 * q2 + q0 * q3)
    c22 = 1.0 - 2.0 * (q1 * q1 + q3 * q3)
    c23 = 2.0 * (q2 * q3 - q0 * q1)
    c31 = 2.0 * (q1 * q3 - q0 * q2)
    c32 = 2.0 * (q2 * q3 + q0 * q1)
    c33 = 1.0 - 2.0 * (q1 * q1 + q2 * q2)

    # NED -> state frame quaternion q_fn, then q_nb = conj(q_fn) * q_fb
    if e.name == "flat":
        n0, n1, n2, n3 = q0, q1, q2, q3
        vn, ve, vd = vx, vy, vz
    else:
        hz = 0.5 * lon
        hy = -0.5 * (lat + 0.5 * math.pi)
        cz, sz, cy, sy = math.cos(hz), math.sin(hz), math.cos(hy), math.sin(hy)
        a0, a1, a2, a3 = cz * cy, sz * sy, -cz * sy, -sz * cy   # conj(q_fn)
        n0 = a0 * q0 - a1 * q1 - a2 * q2 - a3 * q3
        n1 = a0 * q1 + a1 * q0 + a2 * q3 - a3 * q2
        n2 = a0 * q2 - a1 * q3 + a2 * q0 + a3 * q1
        n3 = a0 * q3 + a1 * q2 - a2 * q1 + a3 * q0
        sp, cp, sl, cl = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
        vn = -sp * cl * vx - sp * sl * vy + cp * vz
        ve = -sl * vx + cl * vy
        vd = -cp * cl * vx - cp * sl * vy - sp * vz

    # 3-2-1 Euler angles, robust near +-90 deg pitch (see quaternion.quat_to_euler)
    uu = math.hypot(n0 + n2, n3 - n1)
    vv = math.hypot(n0 - n2, n3 + n1)
    pitch = 0.5 * math.pi - 2.0 * math.atan2(vv, uu)
    bb = math.atan2(n3 - n1, n0 + n2)
    aa = math.atan2(n3 + n1, n0 - n2)
    scale = max(uu, vv)
    if vv <= 1e-12 * scale:
        aa = bb
    elif uu <= 1e-12 * scale:
        bb = aa
    yaw = math.remainder(aa + bb, 2.0 * math.pi)
    roll = math.remainder(aa - bb, 2.0 * math.pi) if (vv > 1e-12 * scale and uu > 1e-12 * scale) else 0.0

    # body-axis Earth-relative velocity: C^T v
    u = c11 * vx + c21 * vy + c31 * vz
    v = c12 * vx + c22 * vy + c32 * vz
    w = c13 * vx + c23 * vy + c33 * vz
    speed = math.sqrt(u * u + v * v + w * w)
    alpha = math.atan2(w, u)
    beta = math.asin(max(-1.0, min(1.0, v / speed))) if speed > 0.0 else 0.0
    gamma = math.atan2(-vd, math.hypot(vn, ve))

    # accelerations
    fb = np.asarray(force_body, dtype=float).ravel()
    mb = np.asarray(moment_body, dtype=float).ravel()
    im = 1.0 / float(mass)
    sfx, sfy, sfz = (c * im for c in fb.tolist())
    gx, gy, gz = _gravity_scalar(e, x, yy, z)
    gbx = c11 * gx + c21 * gy + c31 * gz
    gby = c12 * gx + c22 * gy + c32 * gz
    gbz = c13 * gx + c23 * gy + c33 * gz
    jm = np.asarray(inertia, dtype=float).reshape(3, 3)
    if inertia_inv is None:
        inertia_inv = inertia_inverse(jm)
    (j11, j12, j13), (j21, j22, j23), (j31, j32, j33) = jm.tolist()
    hx = j11 * p + j12 * q + j13 * r
    hy = j21 * p + j22 * q + j23 * r
    hz = j31 * p + j32 * q + j33 * r
    mx, my, mz = mb.tolist()
    omega_dot = np.asarray(inertia_inv, dtype=float).reshape(3, 3).dot(np.array(
        (mx - (q * hz - r * hy), my - (r * hx - p * hz), mz - (p * hy - q * hx))))

    atm = us1976(alt)
    a_sound = float(atm.a)
    rho = float(atm.rho)
    return [x, yy, z, lat, lon, alt, roll, pitch, yaw, q0, q1, q2, q3, u, v, w, vn, ve, vd,
            p, q, r, sfx + gbx, sfy + gby, sfz + gbz, sfx, sfy, sfz, *omega_dot.tolist(), gamma,
            speed, alpha, beta, math.sqrt(gx * gx + gy * gy + gz * gz), float(atm.T),
            float(atm.p), rho, a_sound, speed / a_sound, 0.5 * rho * speed * speed,
            n0, n1, n2, n3]
