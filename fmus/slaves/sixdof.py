"""6-DOF body FMU: the main body's rigid-body flight mechanics (DESIGN section 5, seed 4.3.1).

A thin FMI shell over :mod:`..physics.rigid_body`: parameters set the mass properties, the Earth
model and the initial state; ``doStep`` integrates the equations of motion with Dormand-Prince 5(4)
and error control, the loads held constant over the step.

Loads arrive through ``N_LOAD_PORTS`` ports (FMI allows one connection per input, DESIGN section 3):
port k has a force ``F<k>`` and a moment ``M<k>`` in body axes and an application point ``r<k>``
(a parameter, body axes, from the centre of gravity). The FMU sums them and transfers them to the
centre of gravity: F = sum F_k, M = sum (M_k + r_k x F_k).
"""
from __future__ import annotations

import math

import numpy as np

from ..physics import rigid_body
from ..physics.atmosphere import H_MAX, H_MIN, AtmosphereRangeError
from ..physics.earth import get_earth
from .base import FmuInputError, HsvSlave

EARTH_MODELS = ("flat", "round", "wgs84")
# Refused load: a specific force above 1e5 g (no flight structure survives it; the integrator's
# error control would need millions of substeps to follow it)
ACCEL_MAX = 1.0e5 * 9.80665  # m/s2
ALPHA_MAX = 1.0e5  # rad/s2, the angular counterpart (1,000 rad/s gained in 10 ms)


def _cross(a, b):
    """Row-wise a x b of (n, 3) arrays: the products and differences of ``np.cross``, without
    its axis handling (a third of the step's cost)."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    out = np.empty(a.shape)  # the columns written in place: np.stack's values, not its cost
    out[:, 0] = a1 * b2 - a2 * b1
    out[:, 1] = a2 * b0 - a0 * b2
    out[:, 2] = a0 * b1 - a1 * b0
    return out


def _norm(v):
    """Euclidean norm of a real vector: np.linalg.norm's arithmetic, ``sqrt(v.dot(v))``
    (the same bits), without its dispatch."""
    return math.sqrt(v.dot(v))


class SixDofBody(HsvSlave):
    """Rigid-body 6-DOF equations of motion with quaternion attitude."""

    N_LOAD_PORTS = 4
    IMMUTABLE_STATE = STEP_REFRESHES_OUTPUTS = True

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        real, vec = self.real, self.real_vector
        # --- parameters
        self.k_mass = real("mass", "parameter", 1000.0, unit="kg",
                           description="Mass of the body")
        self.k_inertia = np.array([
            real(n, "parameter", s, unit="kg.m2", description=d) for n, s, d in [
                ("Ixx", 100.0, "Moment of inertia about body x through the centre of gravity"),
                ("Iyy", 1000.0, "Moment of inertia about body y through the centre of gravity"),
                ("Izz", 1000.0, "Moment of inertia about body z through the centre of gravity"),
                ("Ixy", 0.0, "Product of inertia integral(x y dm); the tensor holds -Ixy"),
                ("Ixz", 0.0, "Product of inertia integral(x z dm); the tensor holds -Ixz"),
                ("Iyz", 0.0, "Product of inertia integral(y z dm); the tensor holds -Iyz"),
            ]])
        self.k_earth = self.integer("earth_model", "parameter", 2, min=0, max=2,
                                    description="Earth model: 0 flat (constant g0, NED frame at the "
                                                "initial point), 1 round non-rotating, "
                                                "2 WGS-84 rotating with J2 gravity")
        self.k_lat0 = real("lat0", "parameter", 0.0, unit="rad", display_unit="deg",
                           min=-np.pi / 2, max=np.pi / 2, description="Initial geodetic latitude")
        self.k_lon0 = real("lon0", "parameter", 0.0, unit="rad", display_unit="deg",
                           description="Initial longitude")
        self.k_alt0 = real("alt0", "parameter", 10000.0, unit="m", min=H_MIN, max=H_MAX,
                           description="Initial geodetic altitude above the ellipsoid (sphere); "
                                       "limits: the range of the 1976 U.S. Standard Atmosphere")
        self.k_euler0 = vec("euler0", 3, "parameter", 0.0, unit="rad", display_unit="deg",
                            description="Initial Euler angles roll, pitch, yaw (3-2-1) to local NED")
        self.k_v0 = vec("v_b0", 3, "parameter", 0.0, unit="m/s",
                        description="Initial velocity relative to the Earth in body axes (u, v, w)")
        self.k_w0 = vec("omega_b0", 3, "parameter", 0.0, unit="rad/s", display_unit="deg/s",
                        description="Initial body rates p, q, r relative to inertial space, body axes")
        self.k_rtol = real("rtol", "parameter", 1e-10, min=1e-14, max=1e-2,
                           description="Relative error tolerance of the Dormand-Prince integrator")
        self.k_atol = real("atol", "parameter", 1e-10, min=1e-16, max=1.0,
                           description="Absolute error tolerance of the Dormand-Prince integrator "
                                       "(on every state component, SI units)")
        # --- load ports
        n = int(type(self).N_LOAD_PORTS)
        self.k_F = np.empty((n, 3), dtype=np.intp)
        self.k_M = np.empty((n, 3), dtype=np.intp)
        self.k_r = np.empty((n, 3), dtype=np.intp)
        for p in range(n):
            self.k_F[p] = vec(f"F{p + 1}", 3, "input", 0.0, unit="N",
                              description=f"Load port {p + 1}: force in body axes")
            self.k_M[p] = vec(f"M{p + 1}", 3, "input", 0.0, unit="N.m",
                              description=f"Load port {p + 1}: moment in body axes about its "
                                          f"application point r{p + 1}")
            self.k_r[p] = vec(f"r{p + 1}", 3, "parameter", 0.0, unit="m",
                              description=f"Load port {p + 1}: application point in body axes "
                                          "from the centre of gravity")
        inputs = [self.real_names[k] for k in np.r_[self.k_F.ravel(), self.k_M.ravel()]]
        # --- outputs
        self.o_pos = vec("r_e", 3, "output", unit="m",
                         description="Position of the centre of gravity: ECEF for the round and "
                                     "WGS-84 models, NED from the initial point for the flat model")
        self.o_lat = real("lat", "output", unit="rad", display_unit="deg",
                          description="Geodetic latitude")
        self.o_lon = real("lon", "output", unit="rad", display_unit="deg", description="Longitude")
        self.o_alt = real("alt", "output", unit="m", description="Geodetic altitude")
        self.o_euler = vec("euler", 3, "output", unit="rad", display_unit="deg",
                           description="Euler angles roll, pitch, yaw (3-2-1) relative to local NED")
        self.o_quat = vec("q_att", 4, "output", unit="1",
                          description="Attitude quaternion body to state frame (scalar first)")
        self.o_vb = vec("v_b", 3, "output", unit="m/s",
                        description="Velocity relative to the Earth in body axes (u, v, w)")
        self.o_vned = vec("v_ned", 3, "output", unit="m/s",
                          description="Velocity relative to the Earth in local NED axes")
        self.o_wb = vec("omega_b", 3, "output", unit="rad/s", display_unit="deg/s",
                        description="Body rates p, q, r relative to inertial space, body axes")
        self.o_ab = vec("a_b", 3, "output", unit="m/s2", depends_on=inputs,
                        description="Inertial acceleration of the centre of gravity in body axes "
                                    "(gravity included)")
        self.o_fb = vec("f_b", 3, "output", unit="m/s2", depends_on=inputs,
                        description="Specific force (what an accelerometer at the centre of "
                                    "gravity reads) in body axes")
        self.o_wdot = vec("omegadot_b", 3, "output", unit="rad/s2", display_unit="deg/s2",
                          depends_on=inputs,
                          description="Angular acceleration relative to inertial space, body axes")
        # (name, unit, display unit, description, key in rigid_body.outputs)
        scalars = [
            ("gamma", "rad", "deg", "Flight-path angle relative to the Earth", "flight_path_angle"),
            ("V", "m/s", None, "Airspeed (no wind: speed relative to the Earth)", "airspeed"),
            ("Mach", "1", None, "Mach number", "mach"),
            ("qbar", "Pa", None, "Dynamic pressure", "qbar"),
            ("alpha", "rad", "deg", "Angle of attack atan2(w, u)", "alpha"),
            ("beta", "rad", "deg", "Sideslip angle asin(v / V)", "beta"),
            ("p_inf", "Pa", None, "Freestream static pressure (1976 U.S. Standard Atmosphere)", "p"),
            ("T_inf", "K", None, "Freestream static temperature (1976 U.S. Standard Atmosphere)",
             "T"),
            ("rho_inf", "kg/m3", None, "Freestream density (1976 U.S. Standard Atmosphere)", "rho"),
            ("a_inf", "m/s", None, "Freestream speed of sound", "a"),
            ("g_local", "m/s2", None, "Magnitude of the local gravitational acceleration",
             "gravity"),
        ]
        self.o_scalar = {name: real(name, "output", unit=u, display_unit=du, description=d)
                         for name, u, du, d, _ in scalars}
        self.o_keys = {name: key for name, _, _, _, key in scalars}
        self.y = np.zeros(13)
        self.t = 0.0
        self.h_last = None
        self.earth = None
        self.freeze_interface()
        self.o_all = self._output_index()

    # ------------------------------------------------------------------ FMI life cycle
    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self.t = float(start_time)

    def _mass_properties(self):
        m = float(self.r[self.k_mass])
        ixx, iyy, izz, ixy, ixz, iyz = self.r[self.k_inertia]
        inertia = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
        return m, inertia

    def initialize(self):
        m, inertia = self._mass_properties()
        if not m > 0.0:
            raise FmuInputError(f"mass = {m!r} kg must be positive")
        eig = np.linalg.eigvalsh(inertia)
        if not eig.min() > 0.0:
            raise FmuInputError(f"inertia tensor (Ixx..Iyz = {self.r[self.k_inertia].tolist()} "
                                f"kg.m2) is not positive definite: eigenvalues {eig.tolist()}")
        # principal moments of a rigid body satisfy the triangle inequality
        if eig.max() > eig.sum() - eig.max() + 1e-12 * eig.max():
            raise FmuInputError(f"inertia tensor eigenvalues {eig.tolist()} kg.m2 violate the "
                                "triangle inequality of a physical rigid body")
        self.mass, self.inertia = m, inertia
        # the inverse rigid_body computes (and caches) itself: passed on, the same numbers
        self.inertia_inv = rigid_body.inertia_inverse(inertia)
        lat0, lon0 = float(self.r[self.k_lat0]), float(self.r[self.k_lon0])
        self.earth = get_earth(EARTH_MODELS[int(self.i[self.k_earth])], lat0=lat0, lon0=lon0)
        alt0 = float(self.r[self.k_alt0])
        if not H_MIN <= alt0 <= H_MAX:  # also checked at set time (declared limits)
            raise FmuInputError(f"alt0 = {alt0!r} m is outside the 1976 U.S. Standard "
                                f"Atmosphere range [{H_MIN!r}, {H_MAX!r}] m")
        self.y = rigid_body.initial_state(self.earth, lat0, lon0, alt0,
                                          self.r[self.k_euler0], self.r[self.k_v0],
                                          self.r[self.k_w0], omega_is_inertial=True)
        try:
            self._write_outputs(self.y, *self._loads())
        except FmuInputError as e:
            raise FmuInputError(f"the initial state from alt0 = {alt0!r} m, lat0 = {lat0!r} rad, "
                                f"v_b0 = {self.r[self.k_v0].tolist()} m/s: {e}") from None

    # ------------------------------------------------------------------ stepping
    def _loads(self):
        """Total force and moment about the centre of gravity from all load ports."""
        r = self.r
        F, p = r[self.k_F], r[self.k_r]
        M = r[self.k_M] + _cross(p, F)
        return F.sum(axis=0), M.sum(axis=0)

    def do_step(self, current_time, step_size):
        F, M = self._loads()
        accel = _norm(F) / self.mass
        if not accel <= ACCEL_MAX:
            raise FmuInputError(f"the load ports' total force |F| = {float(np.linalg.norm(F))!r} N "
                                f"on mass {self.mass!r} kg is a specific force of {accel!r} m/s2, "
                                f"above the limit {ACCEL_MAX!r} m/s2 (1e5 g): caused by input "
                                f"{self.suspects()}")
        alpha = _norm(self.inertia_inv.dot(M))
        if not alpha <= ALPHA_MAX:
            raise FmuInputError(f"the load ports' total moment {M.tolist()} N.m gives an angular "
                                f"acceleration of {alpha!r} rad/s2, above the limit "
                                f"{ALPHA_MAX!r} rad/s2: caused by input {self.suspects()}")
        try:
            y_new, h_last, _ = rigid_body.integrate(
                self.y, current_time, step_size, self.earth, self.mass, self.inertia, F, M,
                rtol=float(self.r[self.k_rtol]), atol=float(self.r[self.k_atol]),
                first_step=self.h_last, inertia_inv=self.inertia_inv)
        except RuntimeError as e:
            raise FmuInputError(f"doStep from t = {current_time!r} s: {e} (force {F.tolist()} N, "
                                f"moment {M.tolist()} N.m): caused by input "
                                f"{self.suspects()}") from None
        if np.count_nonzero(np.isfinite(y_new)) != y_new.size:  # np.all at a third of the cost
            raise FmuInputError(f"the state became non-finite at t = {current_time + step_size} s "
                                f"(force {F.tolist()} N, moment {M.tolist()} N.m): caused by "
                                f"input {self.suspects()}; the state is left as it was")
        self._write_outputs(y_new, F, M)  # raises before committing if the state leaves the envelope
        self.y, self.h_last, self.t = y_new, h_last, current_time + step_size
        return True

    def refresh_outputs(self):
        if self.earth is not None:
            self._write_outputs(self.y, *self._loads())

    def _output_index(self):
        """Where each of :func:`.rigid_body.output_values` goes in ``self.r``, in its order
        (:data:`.rigid_body.OUTPUT_LAYOUT`), for the values this FMU publishes: they lead."""
        where = {"position": self.o_pos, "latitude": self.o_lat, "longitude": self.o_lon,
                 "altitude": self.o_alt, "euler": self.o_euler, "quaternion": self.o_quat,
                 "v_body": self.o_vb, "v_ned": self.o_vned, "omega_body": self.o_wb,
                 "accel_body": self.o_ab, "specific_force_body": self.o_fb,
                 "omega_dot_body": self.o_wdot}
        where.update({self.o_keys[name]: k for name, k in self.o_scalar.items()})
        index = []
        for key, n in rigid_body.OUTPUT_LAYOUT:
            if key not in where:  # the unpublished values follow the published ones
                break
            index.extend(np.atleast_1d(where[key]).tolist())
        assert len(index) == len(self._out_r), "an output of SixDofBody is not written"
        return np.array(index, dtype=np.intp)

    def _write_outputs(self, y, F, M):
        try:
            o = rigid_body.output_values(y, self.earth, self.mass, self.inertia, F, M,
                                         inertia_inv=self.inertia_inv)
        except AtmosphereRangeError as e:
            raise FmuInputError(f"alt: {e}") from None
        self.r[self.o_all] = o[:len(self.o_all)]
