"""A pitch autopilot that tracks a commanded angle of attack: pure functions (no FMI).

The airframe is the short-period approximation of the longitudinal motion (Stevens, Lewis &
Johnson, *Aircraft Control and Simulation*, the short-period approximation of the linearised
longitudinal equations), states alpha and pitch rate q, control the pitch deflection d of the
fins:

    alpha' = Z_alpha alpha + q + Z_delta d
    q'     = M_alpha alpha + M_q q + M_delta d

(Z_* are the normal-force derivatives divided by the airspeed, so in 1/s; M_* are the pitching-
moment derivatives divided by Iyy.) The law is a proportional-integral loop on the alpha error
e = alpha_cmd - alpha with pitch-rate feedback for damping (the classic "alpha command" /
"pitch-rate damper with outer loop" structure of those texts) and a feed-forward of the trim
deflection:

    d_cmd = d_trim + k_p e + k_i integral(e) + k_q q

The integrator makes the steady-state error zero for a constant command whatever the trim
deflection's error. The gains are placed by :func:`place_gains` so that the closed loop of the
short-period model has the characteristic polynomial (s^2 + 2 zeta w s + w^2)(s + p_i).

The actuator: the command clipped to +-``delta_max``, then a first-order lag of time constant
``tau`` whose rate is clipped to +-``rate_max`` (``tau`` 0: the deflection follows the clipped
command, still rate-limited). Anti-windup by conditional integration: the integrator holds while
the command is saturated and the error would drive it further into the limit (Astrom &
Hagglund, *PID Controllers*, integrator windup).

Mixing onto the x-configuration fins (fin1 upper right, fin2 lower right, fin3 lower left, fin4
upper left; hinge axes radially outward): a pitch deflection d is (d, d, -d, -d) on delta[1..4];
roll and yaw hold zero.

The IC3X's short-period derivatives at its cruise (Mach 6, 22.9 km, trim alpha 2.315 deg, the
terminal phase's reserve-fuel mass 307 kg, CG 2.06 m, Iyy 338 kg m^2, seed Table 5.3) in
:data:`IC3X_CRUISE` were fitted by least squares to the 1 deg fin doublet of the rigid glide
scenario (models_xml/scenarios/ic3x_rigid_glide.toml: 6-DOF body and whole-vehicle
shock-expansion aero; F_z / (m V) and M_y / Iyy against alpha, q, d; residual 0.034 rad/s^2 on
the doublet's range of 3.5 rad/s^2). Against the fully fuelled vehicle's fit (375 kg, CG 2.09 m)
Z_alpha and Z_delta grow as 375/307, as they must, and M_alpha from -11.3 to -18.4 1/s^2: the
CG 3 cm further forward gives the 80 kN/rad of lift 3 cm more arm. The open loop:
w_sp = sqrt(-M_alpha) = 4.3 rad/s with damping ratio 0.03,
lightly damped as hypersonic airframes are; the default gains place w = 6 rad/s, zeta = 0.7 and
an integrator pole at 3 rad/s: fast beside the path's phugoid, slow beside a 2 ms co-simulation
step and a 20 ms actuator. The command enters through the proportional term too, so the PI
zero at -k_i/k_p = -2.6 rad/s shapes the step response: on the linear model a 1 deg step
overshoots 9.1 % and settles within 2 % in 1.1 s (the rigid IC3X through the FMUs: 8.6 %,
models_xml/scenarios/ic3x_rigid_autopilot.toml).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: IC3X short-period derivatives at Mach 6, 22.9 km (fitted, see the module docstring)
IC3X_CRUISE = {"Z_alpha": -0.1468, "Z_delta": -0.04277, "M_alpha": -18.41, "M_q": -0.1224,
               "M_delta": -79.41}
#: the closed loop the default gains place: natural frequency (rad/s), damping, integrator pole
DESIGN = {"omega": 6.0, "zeta": 0.7, "p_i": 3.0}
#: fin deflection limits: +-15 deg, 200 deg/s (a typical electromechanical fin actuator)
DELTA_MAX = np.radians(15.0)
RATE_MAX = np.radians(200.0)
TAU_ACTUATOR = 0.02  # s
#: the x-configuration pitch mixing, delta[1..4] = MIX_PITCH * d
MIX_PITCH = np.array([1.0, 1.0, -1.0, -1.0])


@dataclass(frozen=True)
class Gains:
    """Gains of d_cmd = d_trim + k_p e + k_i integral(e) + k_q q (rad/rad, 1/s, s)."""
    k_p: float
    k_i: float
    k_q: float


@dataclass(frozen=True)
class Actuator:
    """Deflection limit (rad), rate limit (rad/s) and lag time constant (s, 0: none)."""
    delta_max: float = DELTA_MAX
    rate_max: float = RATE_MAX
    tau: float = TAU_ACTUATOR


def short_period_matrices(Z_alpha, Z_delta, M_alpha, M_q, M_delta):
    """A (2x2) and B (2,) of the short-period model, states (alpha, q), control d."""
    A = np.array([[Z_alpha, 1.0], [M_alpha, M_q]])
    B = np.array([Z_delta, M_delta])
    return A, B


def augmented(A, B):
    """The short-period model with the integral of the error, states (alpha, q, xi),
    xi' = alpha_cmd - alpha; returns A_a (3x3), B_a (control) and E (command input)."""
    Aa = np.zeros((3, 3))
    Aa[:2, :2] = A
    Aa[2, 0] = -1.0
    return Aa, np.r_[B, 0.0], np.array([0.0, 0.0, 1.0])


def closed_loop(A, B, gains: Gains):
    """State matrix and command input of the linear closed loop (no limits, ideal actuator):
    d = k_p (alpha_cmd - alpha) + k_i xi + k_q q about the trim."""
    Aa, Ba, E = augmented(A, B)
    K = np.array([-gains.k_p, gains.k_q, gains.k_i])  # d = K x + k_p alpha_cmd
    return Aa + np.outer(Ba, K), E + Ba * gains.k_p


def place_gains(Z_alpha, Z_delta, M_alpha, M_q, M_delta, omega=DESIGN["omega"],
                zeta=DESIGN["zeta"], p_i=DESIGN["p_i"]) -> Gains:
    """Gains giving the closed loop of :func:`closed_loop` the poles of
    (s^2 + 2 zeta omega s + omega^2)(s + p_i). The characteristic polynomial of A + B K is
    affine in K for one control (Ackermann's formula is the closed form), so its three
    coefficients at four gain vectors give the linear system for K."""
    A, B = short_period_matrices(Z_alpha, Z_delta, M_alpha, M_q, M_delta)
    target = np.polymul([1.0, 2.0 * zeta * omega, omega ** 2], [1.0, p_i])[1:]

    def coeffs(g):
        return np.poly(closed_loop(A, B, Gains(*g))[0])[1:]

    c0 = coeffs(np.zeros(3))
    J = np.column_stack([coeffs(e) - c0 for e in np.eye(3)])
    if abs(np.linalg.det(J)) < 1e-12 * max(1.0, np.abs(J).max()) ** 3:
        raise ValueError(f"the short-period model (M_delta = {M_delta!r}) is not controllable "
                         "by the fins: no gains place the poles")
    return Gains(*(float(k) for k in np.linalg.solve(J, target - c0)))


#: the default gains: :func:`place_gains` on the IC3X cruise derivatives, to 6 significant
#: digits: they are the FMU's parameter start values, so they enter its model description and
#: GUID, which must not take the solver's last bits (they change with the BLAS kernel)
IC3X_GAINS = Gains(**{k: float(f"{v:.6g}") for k, v in vars(place_gains(**IC3X_CRUISE)).items()})


def command(e, xi, q, gains: Gains, delta_trim):
    """The unlimited pitch deflection command d_cmd (rad)."""
    return delta_trim + gains.k_p * e + gains.k_i * xi + gains.k_q * q


def integrate_error(xi, e, h, d_cmd, delta_max, k_i):
    """The integrator after a step ``h`` with conditional integration (anti-windup): it holds
    while the command ``d_cmd`` is beyond +-``delta_max`` and integrating ``e`` would push it
    further out (the sign of k_i e is the direction the integral moves the command)."""
    push = k_i * e
    if (d_cmd > delta_max and push > 0.0) or (d_cmd < -delta_max and push < 0.0):
        return xi
    return xi + h * e


def actuate(delta, d_cmd, h, act: Actuator):
    """The fin deflection after a step ``h`` from ``delta`` towards ``d_cmd``: position limit,
    first-order lag (exact for a constant command over the step) and rate limit."""
    target = float(np.clip(d_cmd, -act.delta_max, act.delta_max))
    move = target - delta
    if act.tau > 0.0:
        move *= -np.expm1(-h / act.tau)
    step_max = act.rate_max * h
    return float(delta + np.clip(move, -step_max, step_max))


def step(xi, delta, alpha_cmd, alpha, q, h, gains: Gains, delta_trim, act: Actuator):
    """One sample of the autopilot over ``h`` with the inputs held: returns (xi, delta, d_cmd)
    after the step (the command from the inputs and the integrator at the step's start)."""
    e = alpha_cmd - alpha
    d_cmd = command(e, xi, q, gains, delta_trim)
    xi_new = integrate_error(xi, e, h, d_cmd, act.delta_max, gains.k_i)
    return xi_new, actuate(delta, d_cmd, h, act), d_cmd


def fin_deflections(d):
    """The x-configuration mixing: delta[1..4] for the pitch deflection ``d``."""
    return MIX_PITCH * d
