"""Tests of the structural ROM (fmus.physics.rom_free_body, rom_sub_body, rom_three_level): the
free main body (seed 2.84-2.88) and the displacement-driven sub-body with the three-level scheme
(2.106-2.116), constraint motion (2.117), interface force (2.118) and the external force without
the thermal part (2.119).

The small FE models (a spring-mass oscillator, an axial bar with consistent mass, an Euler-Bernoulli
cantilever with Hermite elements) are assembled here, independently of ``builders.structures``.
Each tolerance is stated with its reason next to the assertion.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import scipy.linalg as sla

from hsv_cosim.fmus.physics.rom_free_body import (
    free_body_acceleration, free_body_energy, free_body_initial_state, free_body_levels_energy,
    free_body_levels_initial, free_body_propagator, free_body_step, free_body_three_level_step,
    modal_damping)
from hsv_cosim.fmus.physics.rom_sub_body import (
    SubBodyModel, root_displacement_update, seed_interface_force, sub_body_discrete_energy,
    sub_body_advance, sub_body_initial_state, sub_body_static_interface_force, sub_body_step)

TWO_PI = 2.0 * np.pi


# ------------------------------------------------------------------------------------------------
# small FE models
# ------------------------------------------------------------------------------------------------

def bar_matrices(n_el=6, length=1.0, EA=1.0e6, rhoA=2.0):
    """Axial bar, linear elements, consistent mass; nodes 0..n_el (DOF i = node i)."""
    le = length / n_el
    ke = EA / le * np.array([[1.0, -1.0], [-1.0, 1.0]])
    me = rhoA * le / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    n = n_el + 1
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e in range(n_el):
        i = [e, e + 1]
        K[np.ix_(i, i)] += ke
        M[np.ix_(i, i)] += me
    return M, K


def beam_matrices(n_el=5, length=2.0, EI=4.0e4, rhoA=3.0):
    """Euler-Bernoulli beam, Hermite elements, consistent mass; DOFs (w, theta) per node."""
    le = length / n_el
    l = le
    ke = EI / l**3 * np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                               [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l * l, -6 * l, 4 * l * l]])
    me = rhoA * l / 420.0 * np.array([[156, 22 * l, 54, -13 * l], [22 * l, 4 * l * l, 13 * l, -3 * l * l],
                                      [54, 13 * l, 156, -22 * l], [-13 * l, -3 * l * l, -22 * l, 4 * l * l]])
    n = 2 * (n_el + 1)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e in range(n_el):
        i = list(range(2 * e, 2 * e + 4))
        K[np.ix_(i, i)] += ke
        M[np.ix_(i, i)] += me
    return M, K


def partition(M, K, r):
    """u/r partitions of full matrices for root DOFs r."""
    n = M.shape[0]
    u = np.setdiff1d(np.arange(n), r)
    P = lambda A, a, b: A[np.ix_(a, b)]
    return dict(M_uu=P(M, u, u), M_ur=P(M, u, r), M_rr=P(M, r, r),
                K_uu=P(K, u, u), K_ur=P(K, u, r), K_rr=P(K, r, r)), u


def fixed_interface_modes(M_uu, K_uu):
    w2, phi = sla.eigh(K_uu, M_uu)           # mass-normalised: phi^T M_uu phi = I
    return np.sqrt(w2), phi


def oscillator_model(m=2.0, k=800.0, m_r=0.5):
    """Root DOF x_r (mass m_r) -- spring k -- mass m (x_u); one mode Phi = 1/sqrt(m)."""
    return SubBodyModel([[m]], [[0.0]], [[k]], [[-k]], [[1.0 / np.sqrt(m)]],
                           M_rr=[[m_r]], K_rr=[[k]])


def one_mode_model(w):
    """Modal oscillator d'' + w^2 d = f (m_uu = 1, G = 0 since the root carries no mass coupling)."""
    return SubBodyModel([[1.0]], [[0.0]], [[w * w]], [[-w * w]], [[1.0]])


def fit_order(h, err):
    return float(np.polyfit(np.log(h), np.log(err), 1)[0])


# ------------------------------------------------------------------------------------------------
# 1. free main body: exact discretisation
# ------------------------------------------------------------------------------------------------

def damped_closed_form(t, w, zeta, f, x0, v0):
    """eta'' + 2 zeta w eta' + w^2 eta = f (constant), 0 <= zeta < 1."""
    wd = w * np.sqrt(1.0 - zeta**2)
    e0 = x0 - f / w**2
    return (f / w**2 + np.exp(-zeta * w * t) * (e0 * np.cos(wd * t)
                                                + (v0 + zeta * w * e0) / wd * np.sin(wd * t)))


@pytest.mark.parametrize("wh", [1e-2, 1.0, 30.0])
def test_free_body_exact_for_held_force(wh):
    """A held force is integrated exactly at any step size.

    Tolerance 1e-11 of the response amplitude: the only error is that of scipy's expm (Pade with
    scaling and squaring, ~1e-13 relative here) accumulated over 50 steps.
    """
    w, zeta, h = 7.0, 0.03, wh / 7.0
    f, x0, v0 = 3.0, 0.2, -1.5
    st = free_body_initial_state([x0], [v0])
    c = modal_damping([w], [zeta])
    amp = abs(f) / w**2 + abs(x0) + abs(v0) / w
    for n in range(1, 51):
        st = free_body_step(st, h, [f], [w * w], c=c)
        ref = damped_closed_form(n * h, w, zeta, f, x0, v0)
        assert abs(st.eta[0] - ref) <= 1e-11 * amp, (n, st.eta[0], ref)
    assert st.t == pytest.approx(50 * h, rel=1e-14)


def test_free_body_rigid_mode_and_linear_force_exact():
    """k = 0 (a rigid mode) and a linearly varying force are exact too.

    Rigid mode: eta = x0 + v0 t + f t^2/2; undamped ramp f = a + b t:
    eta = (a + b t)/w^2 + (x0 - a/w^2) cos wt + (v0 - b/w^2)/w sin wt.  Tolerance 1e-11 relative:
    expm round-off as above.
    """
    st = free_body_initial_state([0.5], [2.0])
    for n in range(1, 21):
        st = free_body_step(st, 0.1, [4.0], [0.0])
    t = 2.0
    assert st.eta[0] == pytest.approx(0.5 + 2.0 * t + 2.0 * t * t, rel=1e-12)
    assert st.eta_dot[0] == pytest.approx(2.0 + 4.0 * t, rel=1e-12)

    w, a, b, x0, v0, h = 5.0, 1.0, 3.0, 0.1, 0.4, 0.37
    st = free_body_initial_state([x0], [v0], f0=[a])
    for n in range(1, 31):
        st = free_body_step(st, h, st.f, [w * w], f_end=[a + b * n * h])
        t = n * h
        ref = (a + b * t) / w**2 + (x0 - a / w**2) * np.cos(w * t) + (v0 - b / w**2) / w * np.sin(w * t)
        dref = b / w**2 - (x0 - a / w**2) * w * np.sin(w * t) + (v0 - b / w**2) * np.cos(w * t)
        assert st.eta[0] == pytest.approx(ref, abs=1e-11)
        assert st.eta_dot[0] == pytest.approx(dref, abs=1e-11 * w)


def test_free_body_coupled_stiffness_and_damping():
    """A non-diagonal k and c (as after a thermal update) sharing eigenvectors Q: the step equals
    the closed-form response of the decoupled modes transformed back. Tolerance 1e-11 of the
    amplitude: expm round-off."""
    rng = np.random.default_rng(3)
    Q, _ = np.linalg.qr(rng.standard_normal((4, 4)))
    w = np.array([3.0, 11.0, 17.0, 40.0])
    zeta = np.array([0.02, 0.05, 0.0, 0.1])
    k = Q @ np.diag(w**2) @ Q.T
    c = Q @ np.diag(2 * zeta * w) @ Q.T
    f = rng.standard_normal(4)
    x0, v0 = rng.standard_normal(4), rng.standard_normal(4)
    st = free_body_initial_state(x0, v0)
    h = 0.013
    for n in range(1, 41):
        st = free_body_step(st, h, f, k, c=c)
    q = np.array([damped_closed_form(40 * h, w[j], zeta[j], (Q.T @ f)[j], (Q.T @ x0)[j], (Q.T @ v0)[j])
                  for j in range(4)])
    np.testing.assert_allclose(st.eta, Q @ q, atol=1e-11 * np.abs(q).max())
    # the acceleration helper is the equation of motion at the state
    np.testing.assert_allclose(free_body_acceleration(st, k, c, f), f - c @ st.eta_dot - k @ st.eta)


def test_free_body_non_proportional_damping_expm_path():
    """Damping not diagonal in the eigenbasis of k takes the augmented-expm path; it agrees with
    scipy's DOP853 at rtol = atol = 1e-12 (tolerance 1e-9 of the amplitude: the reference
    integrator's error), for a held and for a linearly varying force."""
    from scipy.integrate import solve_ivp
    rng = np.random.default_rng(4)
    A = rng.standard_normal((3, 3))
    k = A @ A.T + 3 * np.eye(3)
    c = np.diag([0.3, 0.0, 0.05]) + 0.02                       # not proportional to k
    h = 0.2
    assert free_body_propagator(k, c, h).method == "expm"
    assert free_body_propagator(k, np.zeros((3, 3)), h).method == "modal"
    f0, f1 = rng.standard_normal(3), rng.standard_normal(3)
    x0, v0 = rng.standard_normal(3), rng.standard_normal(3)
    for ramp in (False, True):
        st = free_body_step(free_body_initial_state(x0, v0), h, f0, k, c=c,
                               f_end=f1 if ramp else None)
        force = (lambda t: f0 + (f1 - f0) * t / h) if ramp else (lambda t: f0)
        rhs = lambda t, y: np.concatenate((y[3:], force(t) - c @ y[3:] - k @ y[:3]))
        ref = solve_ivp(rhs, (0, h), np.concatenate((x0, v0)), method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
        np.testing.assert_allclose(st.eta, ref[:3], atol=1e-9 * np.abs(ref).max())
        np.testing.assert_allclose(st.eta_dot, ref[3:], atol=1e-9 * np.abs(ref).max())


def test_free_body_hold_orders():
    """For a smooth force sampled at the step ends the only error is the hold:
    zero-order hold first order, linear hold second order (fitted slopes within 0.1 of 1 and 2;
    error measured at t = 2 s, after several periods, over h = 1/20..1/320 s)."""
    w, Om = 6.0, 2.3
    exact = lambda t: (np.sin(Om * t) - Om / w * np.sin(w * t)) / (w * w - Om * Om)
    hs, e0, e1 = [], [], []
    for N in (20, 40, 80, 160, 320):
        h = 1.0 / N
        s0 = s1 = free_body_initial_state([0.0], [0.0])
        for n in range(2 * N):
            fa, fb = np.sin(Om * n * h), np.sin(Om * (n + 1) * h)
            s0 = free_body_step(s0, h, [fa], [w * w])
            s1 = free_body_step(s1, h, [fa], [w * w], f_end=[fb])
        hs.append(h)
        e0.append(abs(s0.eta[0] - exact(2.0)))
        e1.append(abs(s1.eta[0] - exact(2.0)))
    assert fit_order(hs, e0) == pytest.approx(1.0, abs=0.1)
    assert fit_order(hs, e1) == pytest.approx(2.0, abs=0.1)


def test_free_body_no_energy_growth():
    """Free undamped vibration of 3 coupled modes over ~1000 periods of the lowest mode at 6 steps
    per period (w h up to 7): the energy is conserved to 1e-10 relative (round-off of the
    propagator, which is exactly orthogonal in the energy norm in exact arithmetic)."""
    rng = np.random.default_rng(7)
    Q, _ = np.linalg.qr(rng.standard_normal((3, 3)))
    w = np.array([1.0, 2.7, 6.9])
    k = Q @ np.diag(w**2) @ Q.T
    st = free_body_initial_state(rng.standard_normal(3), rng.standard_normal(3))
    E0 = free_body_energy(st, k)
    h = TWO_PI / 6.0
    dev = 0.0
    for _ in range(6000):
        st = free_body_step(st, h, np.zeros(3), k)
        dev = max(dev, abs(free_body_energy(st, k) / E0 - 1.0))
    assert dev < 1e-10        # measured 4e-12: ~1e-15 per step from the assembled propagator


# ------------------------------------------------------------------------------------------------
# 1b. free main body on the three-level scheme (the form coupled to sub-bodies)
# ------------------------------------------------------------------------------------------------

def test_free_body_three_level_second_order_against_closed_form():
    """eta'' + 2 zeta w eta' + w^2 eta = f (constant), from rest at a displacement: the largest
    error over 0 < t <= 2 against the closed form falls at order 2 (fit 1.9-2.1) and is within
    1.2 times the phase error the scheme's period lengthening w^2 h^2/8 accumulates over
    w t = 4 pi, times the amplitude |eta0 - f/w^2| (measured 0.58 of it)."""
    w, zeta, f, x0 = 2.0 * np.pi, 0.02, 3.0, 0.1
    hs = np.array([0.02, 0.01, 0.005, 0.0025])
    errs = []
    for h in hs:
        st = free_body_levels_initial([x0], h, [w * w], f0=[f], c=[2 * zeta * w])
        err = 0.0
        for n in range(1, int(round(2.0 / h)) + 1):
            st, _ = free_body_three_level_step(st, [f], [w * w], c=[2 * zeta * w])
            err = max(err, abs(st.eta[0] - damped_closed_form(n * h, w, zeta, f, x0, 0.0)))
        errs.append(err)
    assert 1.9 < fit_order(hs, errs) < 2.1
    assert errs[-1] < 1.2 * abs(x0 - f / w**2) * (w * 2.0) * (w * hs[-1]) ** 2 / 8.0


def test_free_body_three_level_static_start_stays_static_and_conserves_its_invariant():
    """A static start under a constant load stays exactly put (the no-transient property of the
    seed's start); without load and damping the discrete invariant is constant to 1e-12 over
    5000 steps at w h up to 2 (a scheme without energy growth)."""
    k = np.array([4.0, 25.0])
    f = np.array([2.0, -5.0])
    st = free_body_levels_initial(f / k, 0.1, k, f0=f)
    for _ in range(100):
        st, rate = free_body_three_level_step(st, f, k)
    np.testing.assert_allclose(st.eta, f / k, rtol=1e-14)
    assert np.abs(rate).max() < 1e-13
    st = free_body_levels_initial([1.0, -0.5], 0.4, k, eta_dot0=[0.3, 1.0])
    E0 = free_body_levels_energy(st, k)
    dev = 0.0
    for _ in range(5000):
        st, _ = free_body_three_level_step(st, np.zeros(2), k)
        dev = max(dev, abs(free_body_levels_energy(st, k) / E0 - 1.0))
    assert dev < 1e-12


def _monolithic_three_level(M, K, F, x0, h, steps):
    """The three-level scheme written out for a full system M x'' + K x = F(t) (independent of
    the module): M (x1 - 2 x0 + x-1)/h^2 + K (x1 + x0 + x-1)/3 = (F1 + F0 + F-1)/3."""
    H1 = M / h**2 + K / 3.0
    xs = [x0.copy(), x0.copy()]   # from rest, static: x(-1) = x(0)
    Fs = [F(0), F(0)]
    for n in range(1, steps + 1):
        Fs.append(F(n))
        rhs = (Fs[-1] + Fs[-2] + Fs[-3]) / 3.0 + M @ (2 * xs[-1] - xs[-2]) / h**2 - K @ (xs[-1] + xs[-2]) / 3.0
        xs.append(np.linalg.solve(H1, rhs))
    return np.array(xs[2:])


def _interface_loop(iteration, n, tol=1e-12, max_iterations=200):
    """Table 4.1's interface loop by plain fixed point on the interface force: ``iteration(F_r)``
    steps the main body under the sub-body force ``F_r`` and the sub-body under the main body's
    motion, returning ``(main-body result, (sub-body state, outputs))``; repeated until the force
    stops changing (relative ``tol``). Not converging at step ``n`` fails the test."""
    F_r = np.zeros(1)
    for _ in range(max_iterations):
        main, (sub, out) = iteration(F_r)
        if np.abs(out.F_r - F_r).max() < tol * max(1.0, np.abs(F_r).max()):
            return main, (sub, out)
        F_r = out.F_r
    raise AssertionError(f"the interface loop did not converge at step {n}")


def test_partitioned_main_body_and_sub_body_equal_the_monolithic_three_level_scheme():
    """Main body (mass M_b on a spring K_b, one mass-normalised mode) carrying a sub-body (root
    mass m_r, spring k, tip mass m: :func:`oscillator_model`), a step load on the main body from
    t = h. Partitioned as in the FMUs: the main body by :func:`free_body_three_level_step` with the
    sub-body's interface force (2.118) as the level-n load, the sub-body by :func:`sub_body_step`
    driven by the main body's motion, iterated to 1e-12 each step. It equals the three-level
    scheme applied to the assembled two-DOF system to 1e-10 (round-off of the iteration), so the
    coupled pair inherits its stability and energy conservation; the same pair with the exact
    main-body step and the interface force held over the step differs at O(h) instead."""
    M_b, K_b, m, k, m_r, Q, h, steps = 5.0, 2.0e4, 2.0, 800.0, 0.5, 40.0, 2e-3, 400
    sub = oscillator_model(m, k, m_r)
    psi = 1.0 / np.sqrt(M_b)                      # x_b = psi eta
    kb = np.array([K_b / M_b])
    lv = free_body_levels_initial([0.0], h, kb, f0=[0.0])
    fb = free_body_initial_state([0.0])
    ss = sub_body_initial_state(sub, h)
    ss_exact = ss.copy()
    part, exact = [], []
    for n in range(1, steps + 1):
        def three_level(F_r):
            lv1, _ = free_body_three_level_step(lv, [psi * Q], kb, f_centred=psi * F_r)
            return lv1, sub_body_step(sub, ss, [0.0], x_r_next=psi * lv1.eta)

        def exact_hold(F_r):
            fb1 = free_body_step(fb, h, psi * (Q + F_r), kb)
            return fb1, sub_body_step(sub, ss_exact, [0.0], x_r_next=psi * fb1.eta)

        lv, (ss, out) = _interface_loop(three_level, n)
        part.append([psi * lv.eta[0], out.x_u[0]])
        fb, (ss_exact, oe) = _interface_loop(exact_hold, n)
        exact.append([psi * fb.eta[0], oe.x_u[0]])
    M = np.diag([M_b + m_r, m])
    K = np.array([[K_b + k, -k], [-k, k]])
    mono = _monolithic_three_level(M, K, lambda n: np.array([Q if n >= 1 else 0.0, 0.0]),
                                   np.zeros(2), h, steps)
    scale = np.abs(mono).max()
    assert np.abs(np.array(part) - mono).max() < 1e-10 * scale
    assert np.abs(np.array(exact) - mono).max() > 1e-3 * scale


# ------------------------------------------------------------------------------------------------
# 2. the three-level scheme (2.106)-(2.116)
# ------------------------------------------------------------------------------------------------

def coupled_model(m_scale=1.0, seed=0, n_u=5):
    """Random SPD K, M on n_u DOFs, root coupling on 2 DOFs, full (square, non-orthogonal) basis."""
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n_u, n_u))
    K_uu = A @ A.T + n_u * np.eye(n_u)
    B = rng.standard_normal((n_u, n_u))
    M_uu = m_scale * (B @ B.T / n_u + np.eye(n_u))
    K_ur = rng.standard_normal((n_u, 2))
    M_ur = m_scale * 0.1 * rng.standard_normal((n_u, 2))
    Phi = np.eye(n_u) + 0.2 * rng.standard_normal((n_u, n_u))
    return dict(M_uu=M_uu, M_ur=M_ur, K_uu=K_uu, K_ur=K_ur, Phi=Phi)


def test_step_is_the_seed_H_formulas():
    """One step equals H1^-1 (H2 + H3 d(n) + H4 d(n-1)) with H1..H4 written out from
    (2.113)-(2.116) and (2.114) (dense solve here). Tolerance 1e-12 relative: two different
    solvers on a well-conditioned 5x5 system."""
    mats = coupled_model()
    mdl = SubBodyModel(**mats)
    rng = np.random.default_rng(1)
    h = 0.05
    st = sub_body_initial_state(mdl, h, d0=rng.standard_normal(5), d_dot0=rng.standard_normal(5),
                                   x_r0=rng.standard_normal(2), x_r_dot0=rng.standard_normal(2))
    st, _ = sub_body_step(mdl, st, rng.standard_normal(5), x_r_next=rng.standard_normal(2))
    f1, xr1 = rng.standard_normal(5), rng.standard_normal(2)
    new, _ = sub_body_step(mdl, st, f1, x_r_next=xr1)

    Phi, M_uu, M_ur, K_uu, K_ur = (mats[k] for k in ("Phi", "M_uu", "M_ur", "K_uu", "K_ur"))
    m, k = Phi.T @ M_uu @ Phi, Phi.T @ K_uu @ Phi
    H1 = m / h**2 + k / 3
    H2 = ((f1 + st.f + st.f_prev) / 3
          + Phi.T @ (M_uu @ np.linalg.solve(K_uu, K_ur) - M_ur) @ (xr1 - 2 * st.x_r + st.x_r_prev) / h**2)
    H3 = 2 * m / h**2 - k / 3
    H4 = -m / h**2 - k / 3
    ref = np.linalg.solve(H1, H2 + H3 @ st.d + H4 @ st.d_prev)
    np.testing.assert_allclose(new.d, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
    # (2.117)
    x_u = -np.linalg.solve(K_uu, K_ur) @ xr1 + Phi @ ref
    np.testing.assert_allclose(mdl.constraint_motion(xr1, new.d), x_u, rtol=1e-12, atol=1e-12)


def test_seed_start_2_108_to_2_110():
    """Without f0 / x_r_ddot0 the start is (2.108)-(2.110) exactly."""
    mdl = SubBodyModel(**coupled_model())
    d0, v0 = np.arange(5.0), np.linspace(-1, 1, 5)
    st = sub_body_initial_state(mdl, 0.1, d0=d0, d_dot0=v0, x_r0=[1.0, 2.0], x_r_dot0=[3.0, 4.0])
    np.testing.assert_array_equal(st.d_prev, d0 - 0.1 * v0)
    np.testing.assert_allclose(st.f_prev, mdl.k_uu @ (d0 - 0.1 * v0), rtol=1e-15)
    np.testing.assert_allclose(st.f, mdl.k_uu @ d0, rtol=1e-15)
    np.testing.assert_allclose(st.x_r_prev, [0.7, 1.6], rtol=1e-15)


def test_without_inertia_static_solution_exact():
    """M = 0: the scheme returns the static solution exactly, for a static and for a slowly
    varying load and root motion, in modal and in physical space.

    With a full (square) basis the ROM static solution is the FE one, x_u = K_uu^-1 (F_u - K_ur x_r).
    Tolerance 1e-11 relative over 600 steps: exact in exact arithmetic; the massless recursion is
    neutral (roots at the cube roots of unity), so round-off (~1e-15 per step, times cond(H1) ~ 30)
    is not amplified, only accumulated.
    """
    mats = coupled_model(m_scale=0.0)
    mdl = SubBodyModel(**mats)
    assert np.all(mdl.m_uu == 0.0) and np.all(mdl.G == 0.0)
    K_uu, K_ur, Phi = mats["K_uu"], mats["K_ur"], mats["Phi"]
    rng = np.random.default_rng(5)
    F_a, F_b = rng.standard_normal(5), rng.standard_normal(5)
    xr_a, xr_b = rng.standard_normal(2), rng.standard_normal(2)
    h = 0.01

    def loads(t, slow):
        s = np.sin(0.7 * t) if slow else 0.0
        return F_a + s * F_b, xr_a + s * xr_b

    for slow in (False, True):
        F0, xr0 = loads(0.0, slow)
        d0 = np.linalg.solve(mdl.k_uu, mdl.generalised_force(F0))
        dF = 0.7 * F_b if slow else 0 * F_b                        # dF/dt at 0
        v0 = np.linalg.solve(mdl.k_uu, mdl.generalised_force(dF))
        st = sub_body_initial_state(mdl, h, d0=d0, d_dot0=v0, x_r0=xr0)
        worst = 0.0
        for n in range(1, 601):
            F, xr = loads(n * h, slow)
            st, out = sub_body_step(mdl, st, mdl.generalised_force(F), x_r_next=xr)
            x_static = np.linalg.solve(K_uu, F - K_ur @ xr)
            d_static = np.linalg.solve(Phi.T @ K_uu @ Phi, Phi.T @ F)
            worst = max(worst, np.abs(out.x_u - x_static).max() / np.abs(x_static).max(),
                        np.abs(out.d - d_static).max() / np.abs(d_static).max())
        assert worst < 1e-11, (slow, worst)


def test_without_inertia_changing_stiffness():
    """A step change of the stiffness under a constant load, M = 0 (thermal softening limit).

    Seed form (H3, H4 with the current k): a persistent period-3 error with values
    (2D, -D, -D), D = f (1/k1 - 1/k0), derived in the module docstring; asserted to 1e-9 relative.
    "levelwise" form: the static solution k1^-1 f exactly (1e-12 relative, round-off).
    """
    k0, k1, f = 100.0, 80.0, 3.0
    base = SubBodyModel([[0.0]], [[0.0]], [[k0]], [[-k0]], [[1.0]])
    soft = base.with_modal_stiffness([[k1]])
    D = f * (1.0 / k1 - 1.0 / k0)
    for levels in ("seed", "levelwise"):
        st = sub_body_initial_state(base, 0.01, d0=[f / k0])
        for _ in range(5):
            st, _ = sub_body_step(base, st, [f], x_r_next=[0.0], stiffness_levels=levels)
        err = []
        for _ in range(9):
            st, _ = sub_body_step(soft, st, [f], x_r_next=[0.0], stiffness_levels=levels)
            err.append(st.d[0] - f / k1)
        if levels == "seed":
            np.testing.assert_allclose(err, np.tile([2 * D, -D, -D], 3), rtol=1e-9)
        else:
            np.testing.assert_allclose(err, 0.0, atol=1e-12 * f / k1)
    # with inertia, a mode far above the step frequency (w h = 100) behaves like the massless
    # limit: seed 2D (within 1 %), levelwise quasi-static (error < 1 % of D); measured 1.9989 D
    # and 7.5e-4 D over 300 steps
    h = 100.0 / np.sqrt(k0)
    base = SubBodyModel([[1.0]], [[0.0]], [[k0]], [[-k0]], [[1.0]])
    soft = base.with_modal_stiffness([[k1]])
    for levels, expected, tol in (("seed", 2.0, 0.02), ("levelwise", 0.0, 0.01)):
        st = sub_body_initial_state(base, h, d0=[f / k0])
        err = 0.0
        for _ in range(300):
            st, _ = sub_body_step(soft, st, [f], x_r_next=[0.0], stiffness_levels=levels)
            err = max(err, abs(st.d[0] - f / k1))
        assert abs(err / abs(D) - expected) < tol, (levels, err / abs(D))


def test_order_of_accuracy_single_mode():
    """Forced one-DOF oscillator d'' + w^2 d = F sin(Om t), zero initial state (zero initial
    acceleration, as the seed's start assumes): the scheme is second order (central differences
    and a three-level average, each O(h^2)). Fitted slope within 0.05 of 2 over h = T/20..T/320;
    the error (max over two periods) is also checked against the leading phase-error estimate
    (period lengthening w^2 h^2/8) to within a factor 1.5 at the finest step."""
    w, Om = TWO_PI, 3.0
    exact = lambda t: (np.sin(Om * t) - Om / w * np.sin(w * t)) / (w * w - Om * Om)
    mdl = one_mode_model(w)
    hs, errs = [], []
    for N in (20, 40, 80, 160, 320):
        h = 1.0 / N
        st = sub_body_initial_state(mdl, h)
        e = 0.0
        for n in range(1, 2 * N + 1):
            st, _ = sub_body_step(mdl, st, [np.sin(Om * n * h)], x_r_next=[0.0])
            e = max(e, abs(st.d[0] - exact(n * h)))
        hs.append(h)
        errs.append(e)
    assert fit_order(hs, errs) == pytest.approx(2.0, abs=0.05)
    free_amp = Om / w / (w * w - Om * Om)
    phase_err = w * 2.0 * (w * hs[-1]) ** 2 / 8.0 * free_amp       # w t (w h)^2/8 times amplitude
    assert errs[-1] < 1.5 * phase_err + 0.5 * (w * hs[-1]) ** 2 * abs(exact(2.0))


def test_start_order_seed_and_with_initial_acceleration():
    """Release from d0 with zero velocity (initial acceleration -w^2 d0 != 0): the seed's start
    (2.108)-(2.110), which assumes zero initial acceleration, makes the method first order
    (slope 1 +- 0.15); giving the actual initial load f0 = 0 restores second order (2 +- 0.05)."""
    w = TWO_PI
    mdl = one_mode_model(w)
    hs, e_seed, e_f0 = [], [], []
    for N in (40, 80, 160, 320, 640):
        h = 1.0 / N
        for init, errs in (({}, e_seed), ({"f0": [0.0]}, e_f0)):
            st = sub_body_initial_state(mdl, h, d0=[1.0], **init)
            e = 0.0
            for n in range(1, 2 * N + 1):
                st, _ = sub_body_step(mdl, st, [0.0], x_r_next=[0.0])
                e = max(e, abs(st.d[0] - np.cos(w * n * h)))
            errs.append(e)
        hs.append(h)
    assert fit_order(hs, e_seed) == pytest.approx(1.0, abs=0.15)
    assert fit_order(hs, e_f0) == pytest.approx(2.0, abs=0.05)


def test_damped_sub_body_mode_second_order_against_closed_form():
    """A single fixed-interface mode with modal damping c = 2 zeta w (the ``c_uu`` extension of
    the three-level scheme), released from a displacement under a constant load: the largest
    error over 0 < t <= 2 against the closed form of the damped oscillator falls at order 2 (fit
    1.9-2.1), and without load the scheme's invariant decays monotonically (dissipative)."""
    w, zeta, f, x0 = 2.0 * np.pi, 0.05, 3.0, 0.1
    hs = np.array([0.02, 0.01, 0.005, 0.0025])
    errs = []
    for h in hs:
        mdl = SubBodyModel([[1.0]], [[0.0]], [[w * w]], [[-w * w]], [[1.0]],
                              c_uu=[2 * zeta * w])
        st = sub_body_initial_state(mdl, h, d0=[x0], f0=[f])
        err = 0.0
        for n in range(1, int(round(2.0 / h)) + 1):
            st, _ = sub_body_step(mdl, st, [f], x_r_next=[0.0])
            err = max(err, abs(st.d[0] - damped_closed_form(n * h, w, zeta, f, x0, 0.0)))
        errs.append(err)
    assert 1.9 < fit_order(hs, errs) < 2.1
    st = sub_body_initial_state(mdl, hs[-1], d0=[x0], f0=[0.0])
    E = [sub_body_discrete_energy(mdl, st)]
    for _ in range(400):
        st, _ = sub_body_step(mdl, st, [0.0], x_r_next=[0.0])
        E.append(sub_body_discrete_energy(mdl, st))
    assert np.all(np.diff(E) < 0.0)


@pytest.mark.parametrize("wh", [0.3, 3.0, 30.0])
def test_discrete_frequency(wh):
    """Free vibration follows d(n) = A cos(n theta) + B sin(n theta) with
    cos(theta) = (1 - x/6)/(1 + x/3), x = (w h)^2 (derived from H1..H4): unconditionally stable
    (|cos theta| <= 1 for every x) and undamped. Tolerance 1e-9 of the amplitude over 400 steps
    (round-off of the recursion, slightly growing with n)."""
    w = 2.0
    h = wh / w
    mdl = one_mode_model(w)
    # f0 = 0: the actual (zero) load at the start levels; the seed's start would put the static
    # force k d(-1) there, a one-step load that is not part of the free vibration
    st = sub_body_initial_state(mdl, h, d0=[0.0], d_dot0=[1.0], f0=[0.0])
    x = wh**2
    theta = np.arccos((1 - x / 6) / (1 + x / 3))
    d_m1, d_0 = st.d_prev[0], st.d[0]                   # levels -1 and 0 fix A and B
    A = d_0
    B = (A * np.cos(theta) - d_m1) / np.sin(theta)
    amp = np.hypot(A, B)
    for n in range(1, 401):
        st, _ = sub_body_step(mdl, st, [0.0], x_r_next=[0.0])
        assert abs(st.d[0] - (A * np.cos(n * theta) + B * np.sin(n * theta))) < 1e-9 * amp


def test_no_energy_growth_free_oscillation():
    """Three coupled modes (non-diagonal k), w h from 0.1 to 2, 20,000 steps (~300 periods of the
    lowest mode): the discrete invariant of the scheme is constant to 1e-11 relative (round-off),
    and the mechanical energy with the central-difference velocity stays in a band of relative
    width below (w_max h)^2 (the O(h^2) difference between the two), so it cannot grow.
    For a single mode (w h = 0.3, 1000 periods) the band itself does not drift: the extremes of
    the mechanical energy over the first and the last 50 periods agree to 1e-4 (the phase sampling
    of a 21-step period over 50 incommensurate periods resolves the extremes to ~1e-5)."""
    rng = np.random.default_rng(11)
    Q, _ = np.linalg.qr(rng.standard_normal((3, 3)))
    w = np.array([0.1, 0.7, 2.0])
    h = 1.0
    k = Q @ np.diag(w**2) @ Q.T
    mdl = SubBodyModel(np.eye(3), np.zeros((3, 1)), k, -k @ np.ones((3, 1)), np.eye(3))
    st = sub_body_initial_state(mdl, h, d0=rng.standard_normal(3), d_dot0=0.1 * rng.standard_normal(3),
                                   f0=np.zeros(3))
    E0 = sub_body_discrete_energy(mdl, st)
    inv_dev, Ephys = 0.0, []
    for _ in range(20000):
        st, out = sub_body_step(mdl, st, np.zeros(3), x_r_next=[0.0])
        inv_dev = max(inv_dev, abs(sub_body_discrete_energy(mdl, st) / E0 - 1.0))
        v = out.d_dot_centred
        dn = st.d_prev                                   # level n, where d_dot_centred lives
        Ephys.append(0.5 * v @ v + 0.5 * dn @ k @ dn)
    Ephys = np.array(Ephys) / E0
    assert inv_dev < 1e-11
    assert np.abs(Ephys - 1.0).max() < (w.max() * h) ** 2

    w1, h1 = 1.0, 0.3
    m1 = one_mode_model(w1)
    st = sub_body_initial_state(m1, h1, d0=[1.0], f0=[0.0])
    E = []
    n_per = TWO_PI / w1 / h1
    for _ in range(int(1000 * n_per)):
        st, out = sub_body_step(m1, st, [0.0], x_r_next=[0.0])
        E.append(0.5 * out.d_dot_centred[0] ** 2 + 0.5 * w1**2 * st.d_prev[0] ** 2)
    E = np.array(E)
    win = int(50 * n_per)
    assert E[:win].max() == pytest.approx(E[-win:].max(), rel=1e-4)
    assert E[:win].min() == pytest.approx(E[-win:].min(), rel=1e-4)


# ------------------------------------------------------------------------------------------------
# 3. enforced motion, interface force (2.118), (2.119)
# ------------------------------------------------------------------------------------------------

def steady_acceleration_run(mdl, a, x0, v0, h, steps, use_velocity=False):
    """Start in the quasi-static state of a constant root acceleration (d = k^-1 G a, at rest
    relative to the root, no external load) and move the root as x0 + v0 t + a t^2/2."""
    d_s = np.linalg.solve(mdl.k_uu, mdl.G @ a)
    st = sub_body_initial_state(mdl, h, d0=d_s, x_r0=x0, x_r_dot0=v0, x_r_ddot0=a,
                                   f0=np.zeros(mdl.n_modes))
    outs, states = [], [st]
    for n in range(1, steps + 1):
        t = n * h
        if use_velocity:
            st, out = sub_body_step(mdl, st, np.zeros(mdl.n_modes), x_r_dot_next=v0 + a * t)
        else:
            st, out = sub_body_step(mdl, st, np.zeros(mdl.n_modes), x_r_next=x0 + v0 * t + 0.5 * a * t * t)
        outs.append(out)
        states.append(st)
    return outs, states, d_s


@pytest.mark.parametrize("use_velocity", [False, True])
def test_rigid_translation_bar_force_is_minus_mass_times_acceleration(use_velocity):
    """Axial bar (6 consistent-mass elements, root = node 0) translated rigidly with constant
    acceleration, full fixed-interface basis: F_r = -m_total a at every step, m_total = rhoA L
    including the root node's share M_rr.

    Tolerance 1e-8 relative: the central difference of the root displacement (|x_r| ~ 0.03 m,
    h = 1e-4 s) loses ~eps |x_r|/(h^2 a) ~ 1e-10 of a. The literal seed (2.118), without M_rr and
    K_rr, differs by exactly M_rr a + K_rr x_r(avg) (a spurious spring force ~1e5 N here against
    m a ~ 20 N).  The elastic state stays at its quasi-static value (1e-10 relative).
    """
    M, K = bar_matrices()
    parts, u = partition(M, K, [0])
    _, phi = fixed_interface_modes(parts["M_uu"], parts["K_uu"])
    mdl = SubBodyModel(parts["M_uu"], parts["M_ur"], parts["K_uu"], parts["K_ur"], phi,
                          M_rr=parts["M_rr"], K_rr=parts["K_rr"])
    np.testing.assert_allclose(mdl.U, 1.0, rtol=1e-12)               # constraint mode = rigid
    a, x0, v0, h = np.array([9.81]), np.array([0.01]), np.array([0.3]), 1e-4
    outs, states, d_s = steady_acceleration_run(mdl, a, x0, v0, h, 200, use_velocity)
    m_total = M.sum()
    assert m_total == pytest.approx(2.0, rel=1e-14)
    for n, out in enumerate(outs):
        assert out.F_r[0] == pytest.approx(-m_total * a[0], rel=1e-8), n
        np.testing.assert_allclose(out.d, d_s, rtol=0, atol=1e-10 * np.abs(d_s).max())
        seed = seed_interface_force(mdl, states[n], states[n + 1])
        xr_avg = (states[n + 1].x_r + states[n].x_r + states[n].x_r_prev) / 3
        np.testing.assert_allclose(seed - out.F_r, parts["M_rr"] @ a + parts["K_rr"] @ xr_avg, rtol=1e-9)
    # x_u = U x_r + Phi d (2.117): rigid motion plus the quasi-static stretch
    t = 200 * h
    np.testing.assert_allclose(outs[-1].x_u, x0 + v0 * t + 0.5 * a * t * t + phi @ d_s, rtol=1e-12)


def _bar_sub_body(n_modes):
    """The axial bar of :func:`bar_matrices` (root = node 0) on its first ``n_modes``
    fixed-interface modes (of 6): a truncated basis."""
    M, K = bar_matrices()
    parts, u = partition(M, K, [0])
    _, phi = fixed_interface_modes(parts["M_uu"], parts["K_uu"])
    mdl = SubBodyModel(parts["M_uu"], parts["M_ur"], parts["K_uu"], parts["K_ur"],
                          phi[:, :n_modes], M_rr=parts["M_rr"], K_rr=parts["K_rr"])
    return mdl, M


@pytest.mark.parametrize("n_modes", [1, 6])
def test_summation_force_exact_for_rigid_acceleration_and_static_load_with_any_basis(n_modes):
    """interface_force="summation": the bar accelerated rigidly returns -m a and, at rest under a
    constant distributed load F_u, the load's resultant U^T F_u, to 1e-8 with one mode as with
    all six (its mass and load terms are exact projections). The seed form is exact with the
    full basis and is not with one mode (> 1 % off on the static load: the mode-displacement
    error), which is what the summation form removes."""
    mdl, M = _bar_sub_body(n_modes)
    a, x0, v0, h = np.array([9.81]), np.array([0.01]), np.array([0.3]), 1e-4
    d_s = np.linalg.solve(mdl.k_uu, mdl.G @ a)
    st = sub_body_initial_state(mdl, h, d0=d_s, x_r0=x0, x_r_dot0=v0, x_r_ddot0=a,
                                   f0=np.zeros(n_modes))
    for n in range(1, 50):
        st, out = sub_body_step(mdl, st, np.zeros(n_modes), interface_force="summation",
                                   x_r_next=x0 + v0 * n * h + 0.5 * a * (n * h) ** 2)
        assert out.F_r[0] == pytest.approx(-M.sum() * a[0], rel=1e-8), n
    F_u = np.linspace(1.0, 3.0, mdl.n_u) * 7.0           # a linearly varying axial load
    f, f_r = mdl.Phi.T @ F_u, mdl.U.T @ F_u
    d0 = mdl.static_modal_deflection(f)
    forces = {}
    for form in ("summation", "seed"):
        st = sub_body_initial_state(mdl, h, d0=d0, f0=f, f_root0=f_r)
        for _ in range(5):
            st, out = sub_body_step(mdl, st, f, x_r_next=[0.0], interface_force=form,
                                       f_root_next=f_r)
        forces[form] = out.F_r[0]
    print(f"\n{n_modes} mode(s): static root force / load resultant - 1: summation "
          f"{forces['summation'] / F_u.sum() - 1:.1e}, seed {forces['seed'] / F_u.sum() - 1:.1e}")
    assert forces["summation"] == pytest.approx(F_u.sum(), rel=1e-8)
    if n_modes == 6:
        assert forces["seed"] == pytest.approx(F_u.sum(), rel=1e-8)
    else:
        assert abs(forces["seed"] / F_u.sum() - 1.0) > 0.01


@pytest.mark.parametrize("form", ["summation", "seed"])
def test_partitioned_truncated_sub_body_against_the_assembled_reduced_system(form):
    """A main body (mass M_b, spring K_b, one mass-normalised mode) carrying the bar on 2 of
    its 6 modes, a step load on the main body and a distributed load on the bar. With the
    summation force the partitioned pair (main body three-level step, interface iterated to
    1e-12) equals the three-level scheme of the assembled reduced system q = [x_b, d],
    M = [[M_b + M_G, -G^T], [-G, m]], K = [[K_b + S, 0], [0, k]], to 1e-10; with the seed form it
    does not (it is not a projection of that system: 1e-3 of the response and more)."""
    mdl, _ = _bar_sub_body(2)
    M_b, K_b, Q, h, steps = 1.0, 4.0e6, 50.0, 1e-4, 300
    psi, kb = 1.0 / np.sqrt(M_b), np.array([K_b / M_b])
    F_u = np.linspace(1.0, 3.0, mdl.n_u) * 7.0
    f, f_r = mdl.Phi.T @ F_u, mdl.U.T @ F_u
    load = lambda n: (n >= 1) * 1.0                       # both loads switched on at level 1
    lv = free_body_levels_initial([0.0], h, kb)
    ss = sub_body_initial_state(mdl, h, f0=np.zeros(2), f_root0=np.zeros(1))
    part = []
    for n in range(1, steps + 1):
        def iteration(F_r):
            lv1, _ = free_body_three_level_step(lv, [psi * Q * load(n)], kb, f_centred=psi * F_r)
            return lv1, sub_body_step(mdl, ss, f * load(n), x_r_next=psi * lv1.eta,
                                         interface_force=form, f_root_next=f_r * load(n))

        lv, (ss, _) = _interface_loop(iteration, n)
        part.append(np.r_[psi * lv.eta, ss.d])
    S = mdl._S
    Mq = np.block([[M_b + mdl.M_G, -mdl.G.T], [-mdl.G, mdl.m_uu]])
    Kq = np.block([[K_b + S, np.zeros((1, 2))], [np.zeros((2, 1)), mdl.k_uu]])
    mono = _monolithic_three_level(Mq, Kq, lambda n: np.r_[Q + f_r, f] * load(n), np.zeros(3),
                                   h, steps)
    dev = np.abs(np.array(part) - mono).max() / np.abs(mono).max(axis=0).max()
    print(f"\n{form}: partitioned vs assembled reduced system, max deviation / max response {dev:.2e}")
    if form == "summation":
        assert dev < 1e-10
    else:
        assert dev > 1e-3


def test_rigid_translation_beam_modes_and_ritz_vector():
    """Cantilever beam (5 Hermite elements), root DOFs (w0, theta0), rigid translation
    w0 = x0 + v0 t + a t^2/2, theta0 = 0.  Basis: the first two fixed-interface modes plus the
    static shape of the inertia load (the first load-dependent Ritz vector), M-orthonormalised.
    Then the root force is -m a and the root moment -m a x_cg exactly (1e-8 relative, as above),
    since the quasi-static elastic response lies in the basis.  With the two modes alone the force
    misses the effective mass of the omitted modes (10 % of the force here, asserted > 5 %), which
    is why the seed's basis carries load-dependent Ritz vectors.
    """
    L, rhoA = 2.0, 3.0
    M, K = beam_matrices(length=L, rhoA=rhoA)
    parts, u = partition(M, K, [0, 1])
    _, phi = fixed_interface_modes(parts["M_uu"], parts["K_uu"])
    M_uu, K_uu = parts["M_uu"], parts["K_uu"]
    U = -np.linalg.solve(K_uu, parts["K_ur"])
    load = -(M_uu @ U[:, 0] + parts["M_ur"][:, 0])                    # inertia load of unit a
    ritz = np.linalg.solve(K_uu, load)
    basis = [phi[:, 0], phi[:, 1]]
    for b in basis:
        ritz = ritz - (b @ M_uu @ ritz) * b
    basis.append(ritz / np.sqrt(ritz @ M_uu @ ritz))
    Phi = np.column_stack(basis)
    a, x0, v0, h = np.array([4.0, 0.0]), np.array([0.02, 0.0]), np.array([-0.5, 0.0]), 2e-4
    m, x_cg = rhoA * L, L / 2
    for basis_cols, exact in ((Phi, True), (phi[:, :2], False)):
        mdl = SubBodyModel(M_uu, parts["M_ur"], K_uu, parts["K_ur"], basis_cols,
                              M_rr=parts["M_rr"], K_rr=parts["K_rr"])
        outs, _, _ = steady_acceleration_run(mdl, a, x0, v0, h, 100)
        F = np.array([o.F_r for o in outs])
        if exact:
            np.testing.assert_allclose(F[:, 0], -m * a[0], rtol=1e-8)
            np.testing.assert_allclose(F[:, 1], -m * a[0] * x_cg, rtol=1e-8)
        else:
            assert abs(F[-1, 0] / (-m * a[0]) - 1.0) > 5e-2


@pytest.mark.parametrize("kind", ["spring-mass", "bar, one mode"])
def test_root_acceleration_step_base_excited_oscillator(kind):
    """Root acceleration step a0 at t = 0 from rest (velocities given, displacement by Table 4.1
    step 3).  One-mode models: the modal coordinate is the base-excited oscillator
    d'' + w^2 d = G a0, d = G a0/w^2 (1 - cos w t); the relative displacement x_u^E = Phi d is
    compared with that closed form.  The error converges at second order (slope 2 +- 0.1; the
    acceleration step is resolved by the central difference as a0/2 at t = 0, its mean) and at
    100 steps per period it is below 1.5 x the phase-error estimate w t (w h)^2/8 times the
    amplitude.  For the spring-mass oscillator the interface force is compared too:
    F = -m_r a0 - m a0 (1 - cos w t) (same order and tolerance, relative to m a0).
    """
    if kind == "spring-mass":
        m, k, m_r = 2.0, 800.0, 0.5
        mdl = oscillator_model(m, k, m_r)
    else:
        M, K = bar_matrices(n_el=8, EA=1.0e4, rhoA=1.0)
        parts, u = partition(M, K, [0])
        _, phi = fixed_interface_modes(parts["M_uu"], parts["K_uu"])
        mdl = SubBodyModel(parts["M_uu"], parts["M_ur"], parts["K_uu"], parts["K_ur"], phi[:, :1])
    w = np.sqrt(mdl.k_uu[0, 0] / mdl.m_uu[0, 0])
    G = mdl.G[0, 0]
    a0 = 3.0
    T = TWO_PI / w
    hs, e_x, e_F = [], [], []
    for N in (25, 50, 100, 200):
        h = T / N
        st = sub_body_initial_state(mdl, h)
        ex = eF = 0.0
        for n in range(1, 2 * N + 1):
            t = n * h
            st, out = sub_body_step(mdl, st, [0.0], x_r_dot_next=[a0 * t])
            assert out.x_r[0] == pytest.approx(0.5 * a0 * t * t, rel=1e-12)
            d_ref = G * a0 / w**2 * (1.0 - np.cos(w * t))
            xE = out.x_u - mdl.U[:, 0] * out.x_r[0]
            ex = max(ex, np.abs(xE - mdl.Phi[:, 0] * d_ref).max())
            if kind == "spring-mass" and n >= 2:                      # F_r is centred at t(n-1)
                tF = out.t_F
                F_ref = -m_r * a0 - m * a0 * (1.0 - np.cos(w * tF))
                eF = max(eF, abs(out.F_r[0] - F_ref) / (m * a0))
        hs.append(h)
        e_x.append(ex)
        e_F.append(eF)
    amp = np.abs(mdl.Phi[:, 0]).max() * abs(G) * a0 / w**2
    assert fit_order(hs, e_x) == pytest.approx(2.0, abs=0.1)
    phase = w * 2 * T * (w * hs[2]) ** 2 / 8.0
    assert e_x[2] < 1.5 * phase * amp
    if kind == "spring-mass":
        assert fit_order(hs, e_F) == pytest.approx(2.0, abs=0.1)
        assert e_F[2] < 1.5 * phase * 2.0


def test_static_interface_force_is_the_fe_reaction_and_what_a_step_from_rest_gives():
    """The static state's interface force (what an FMU publishes before its first step): with a
    full basis both forms equal the reaction of the FE model at rest under a load F_u with the
    root displaced, -(K_ru x_u + K_rr x_r), x_u = K_uu^-1 (F_u - K_ur x_r) (1e-10 relative:
    solves of condition ~1e2); and a step from that state with the inputs held returns it
    to 1e-8 of the force (measured 3e-10 at h = 1 ms: the step's d'' is the solve's round-off
    of d, ~1e-16 |d|, divided by h^2, times the mass coupling)."""
    p = coupled_model(seed=3)
    rng = np.random.default_rng(4)
    A = rng.standard_normal((2, 2))
    K_rr, M_rr = A @ A.T + 5.0 * np.eye(2), 0.3 * np.eye(2)
    mdl = SubBodyModel(p["M_uu"], p["M_ur"], p["K_uu"], p["K_ur"], p["Phi"], M_rr=M_rr,
                       K_rr=K_rr)
    F_u, x_r = rng.standard_normal(mdl.n_u) * 10.0, np.array([0.02, -0.01])
    x_u = np.linalg.solve(p["K_uu"], F_u - p["K_ur"] @ x_r)
    reaction = -(p["K_ur"].T @ x_u + K_rr @ x_r)
    f, f_r = mdl.generalised_force(F_u), mdl.U.T @ F_u
    d = mdl.static_modal_deflection(f)
    for form in ("seed", "summation"):
        F_s = sub_body_static_interface_force(mdl, d, x_r, interface_force=form, f_root=f_r)
        np.testing.assert_allclose(F_s, reaction, rtol=1e-10)
        st = sub_body_initial_state(mdl, 1e-3, d0=d, x_r0=x_r, f0=f, f_root0=f_r)
        _, out = sub_body_step(mdl, st, f, x_r_next=x_r, x_r_dot_next=np.zeros(2),
                               interface_force=form, f_root_next=f_r)
        np.testing.assert_allclose(out.F_r, F_s, rtol=0, atol=1e-8 * np.abs(F_s).max())
    with pytest.raises(ValueError, match="interface_force"):
        sub_body_static_interface_force(mdl, d, x_r, interface_force="other")


def test_external_force_without_thermal_part():
    """(2.119): a static thermal load alone gives F_wb = 0 while the elastic deformation and the
    interface force are not zero; under a static mechanical load F_wb equals the (statically
    determinate root) interface force.  Massless bar, static start: tolerances 1e-10 relative
    (round-off of the static recursion)."""
    M, K = bar_matrices()
    parts, u = partition(M, K, [0])
    _, phi = fixed_interface_modes(parts["M_uu"], parts["K_uu"])
    mdl = SubBodyModel(0 * parts["M_uu"], 0 * parts["M_ur"], parts["K_uu"], parts["K_ur"], phi,
                          K_rr=parts["K_rr"])
    F_u = np.linspace(1.0, 2.0, u.size) * 100.0
    f = mdl.generalised_force(F_u)
    d0 = mdl.static_modal_deflection(f)
    st = sub_body_initial_state(mdl, 1e-3, d0=d0)
    for _ in range(5):
        st_t, out_t = sub_body_step(mdl, st, f, x_r_next=[0.0], f_thermal=f)
        st_m, out_m = sub_body_step(mdl, st, f, x_r_next=[0.0])
        st = st_m
    np.testing.assert_allclose(out_t.F_wb, 0.0, atol=1e-10 * F_u.sum())
    assert out_t.F_r[0] == pytest.approx(F_u.sum(), rel=1e-10)      # the root carries the load
    np.testing.assert_allclose(out_m.F_wb, out_m.F_r, rtol=1e-10)


def test_root_displacement_update_trapezoid():
    """Table 4.1 step 3 is the trapezoidal rule: exact for a linear velocity."""
    x = root_displacement_update([1.0, 2.0], [0.5, -1.0], [1.5, 1.0], 0.2)
    np.testing.assert_allclose(x, [1.0 + 0.2, 2.0 + 0.0], rtol=1e-15)


def test_stiffness_update_refactorises():
    """with_stiffness recomputes U, k_uu, G and H1 (and leaves the original model untouched);
    with_modal_stiffness replaces k_uu only.  Exact to round-off (1e-12)."""
    mats = coupled_model()
    mdl = SubBodyModel(**mats)
    H1_old = mdl.h1_factor(0.1)
    K2 = 0.8 * mats["K_uu"]
    K2ur = 0.8 * mats["K_ur"] + 0.01
    mdl2 = mdl.with_stiffness(K2, K2ur)
    Phi = mats["Phi"]
    np.testing.assert_allclose(mdl2.k_uu, Phi.T @ K2 @ Phi, rtol=1e-12)
    np.testing.assert_allclose(mdl2.U, -np.linalg.solve(K2, K2ur), rtol=1e-12)
    np.testing.assert_allclose(mdl.k_uu, Phi.T @ mats["K_uu"] @ Phi, rtol=1e-12)
    assert mdl.h1_factor(0.1) is H1_old and mdl2.h1_factor(0.1) is not H1_old
    H1 = mdl2.m_uu / 0.01 + mdl2.k_uu / 3
    b = np.arange(5.0)
    np.testing.assert_allclose(sla.cho_solve(mdl2.h1_factor(0.1)[1], b), np.linalg.solve(H1, b), rtol=1e-12)
    mdl3 = mdl.with_modal_stiffness(2 * mdl.k_uu)
    np.testing.assert_allclose(mdl3.k_uu, 2 * mdl.k_uu)
    np.testing.assert_array_equal(mdl3.U, mdl.U)
    # sparse FE input gives the same model
    import scipy.sparse as sp
    mdl_sp = SubBodyModel(sp.csr_matrix(mats["M_uu"]), sp.csr_matrix(mats["M_ur"]),
                             sp.csr_matrix(mats["K_uu"]), sp.csr_matrix(mats["K_ur"]), Phi)
    for name in ("U", "k_uu", "m_uu", "G"):
        np.testing.assert_allclose(getattr(mdl_sp, name), getattr(mdl, name), rtol=1e-12, atol=1e-13)


def test_steps_are_pure_and_states_copyable():
    """The step functions do not modify their input state; re-running a step from the same state
    (interface-loop iterations, FMU state restore) is bit-identical; deep copies continue
    identically."""
    mdl = SubBodyModel(**coupled_model())
    st = sub_body_initial_state(mdl, 0.02, d0=np.ones(5), x_r_dot0=[1.0, 0.0])
    before = copy.deepcopy(st)
    s1, o1 = sub_body_step(mdl, st, np.ones(5), x_r_dot_next=[1.1, 0.2])
    s2, o2 = sub_body_step(mdl, st.copy(), np.ones(5), x_r_dot_next=[1.1, 0.2])
    for name in ("d", "d_prev", "f", "f_prev", "g", "g_prev", "x_r", "x_r_prev", "x_r_dot"):
        np.testing.assert_array_equal(getattr(st, name), getattr(before, name))
        np.testing.assert_array_equal(getattr(s1, name), getattr(s2, name))
    np.testing.assert_array_equal(o1.F_r, o2.F_r)
    np.testing.assert_array_equal(o1.x_u, o2.x_u)
    s3, o3 = sub_body_step(mdl, st, np.ones(5), x_r_dot_next=[1.1, 0.2], with_x_u=False)
    assert o3.x_u is None  # left out, and nothing else changes
    for name in ("d", "d_dot", "d_dot_centred", "d_ddot_centred", "x_r", "F_r", "F_wb"):
        np.testing.assert_array_equal(getattr(o3, name), getattr(o1, name))
    np.testing.assert_array_equal(s3.d, s1.d)

    fb = free_body_initial_state([1.0, 0.0], [0.0, 1.0])
    fb_copy = copy.deepcopy(fb)
    a = free_body_step(fb, 0.1, [1.0, 2.0], [4.0, 9.0])
    b = free_body_step(fb_copy, 0.1, [1.0, 2.0], [4.0, 9.0])
    np.testing.assert_array_equal(a.eta, b.eta)
    np.testing.assert_array_equal(fb.eta, [1.0, 0.0])


def _old_sub_body_step(mdl, st, f1, xr1, v1, form, fr1):
    """The arithmetic of sub_body_step as it was before sub_body_advance (d1, d'(n+1), F_r and
    the new levels), written out: the reference the fast path must equal to the bit."""
    h = st.dt
    d0, dm1 = st.d, st.d_prev
    _, H3, H4 = mdl.three_level_matrices(h)
    a_r = (xr1 - 2.0 * st.x_r + st.x_r_prev) / (h * h)
    rhs = (f1 + st.f + st.f_prev) / 3.0 + mdl.G @ a_r + H3 @ d0 + H4 @ dm1
    rhs = rhs + mdl.c_uu @ dm1 / (2.0 * h)
    fac = mdl.h1_factor(h)
    d1 = fac[2](fac[1][0], rhs, lower=fac[1][1])[0]
    d_ddot = (d1 - 2.0 * d0 + dm1) / (h * h)
    xr_avg, d_avg = (xr1 + st.x_r + st.x_r_prev) / 3.0, (d1 + d0 + dm1) / 3.0
    zero = np.zeros(mdl.n_r)
    fr_avg = ((zero if fr1 is None else fr1) + (zero if st.f_r is None else st.f_r)
              + (zero if st.f_r_prev is None else st.f_r_prev)) / 3.0
    if form == "seed":
        F_r = -(mdl._Mr_r @ a_r + mdl._Mr_d @ d_ddot) - (mdl._S @ xr_avg + mdl._Kr_d @ d_avg)
    else:
        F_r = -mdl.M_G @ a_r + mdl.G.T @ d_ddot - mdl._S @ xr_avg + fr_avg
    return d1, (3.0 * d1 - 4.0 * d0 + dm1) / (2.0 * h), F_r, mdl.k_uu @ d1


@pytest.mark.parametrize("form", ["seed", "summation"])
def test_sub_body_advance_equals_the_old_step_to_the_bit(form):
    """The FMU's fast path (sub_body_advance: no argument checks, levels shared) and
    sub_body_step give, over 30 steps with random loads, root motion and root loads, exactly
    the values of the step as written before (:func:`_old_sub_body_step`); sub_body_step's
    levels are independent of the state they came from, sub_body_advance's share its arrays."""
    mdl = SubBodyModel(**coupled_model(), M_rr=np.eye(2), K_rr=np.eye(2),
                       c_uu=0.1 * np.ones(5))
    rng = np.random.default_rng(7)
    h = 0.01
    fast = slow = sub_body_initial_state(mdl, h, d0=rng.standard_normal(5),
                                         f0=rng.standard_normal(5), f_root0=np.ones(2))
    for n in range(30):
        f1, xr1, v1 = rng.standard_normal(5), rng.standard_normal(2), rng.standard_normal(2)
        fr1 = None if n % 3 == 0 else rng.standard_normal(2)
        d1, d_dot, F_r, g1 = _old_sub_body_step(mdl, fast, f1, xr1, v1, form, fr1)
        before_slow, before_fast = slow, fast
        slow, out = sub_body_step(mdl, slow, f1, x_r_next=xr1, x_r_dot_next=v1,
                                  interface_force=form, f_root_next=fr1)
        fast, f_dot, _, f_F = sub_body_advance(mdl, fast, f1.copy(), xr1.copy(), v1.copy(),
                                               form, None if fr1 is None else fr1.copy())
        for a, b in [(d1, fast.d), (d1, slow.d), (d1, out.d), (d_dot, f_dot), (d_dot, out.d_dot),
                     (F_r, f_F), (F_r, out.F_r), (g1, fast.g), (g1, slow.g)]:
            assert np.array_equal(a, b)
        # sub_body_step's levels own their arrays, sub_body_advance's share level n's
        assert not np.shares_memory(slow.d_prev, before_slow.d)
        assert not np.shares_memory(slow.f_prev, before_slow.f)
        assert fast.d_prev is before_fast.d and fast.f_prev is before_fast.f


@pytest.mark.parametrize("n", [2, 6, 17])
def test_free_body_diagonal_step_equals_the_dense_step_to_the_bit(n):
    """The free body's three-level step with diagonal k and c (the elementwise path) equals the
    step with the same k and c as (n, n) matrices (the dense path: products and LAPACK's solve)
    to the bit, over 40 steps with random loads and stiffnesses over 10 decades; also with
    c left out (zero damping). The bit-identity rests on the BLAS solving a diagonal system by
    division (OpenBLAS here); a BLAS that multiplies by reciprocals would differ by an ulp."""
    rng = np.random.default_rng(n)
    w2 = (TWO_PI * 10.0 ** rng.uniform(-1.0, 4.0, n)) ** 2
    w2[0] = 0.0  # a rigid mode
    for c in (2.0 * 0.02 * np.sqrt(w2), None):
        C = None if c is None else np.diag(c)
        h = 1e-3
        diag = dense = free_body_levels_initial(rng.standard_normal(n), h, w2, c=c)
        for _ in range(40):
            f1, fc = rng.standard_normal(n) * 100.0, rng.standard_normal(n)
            diag, r1 = free_body_three_level_step(diag, f1, w2, c=c, f_centred=fc)
            dense, r2 = free_body_three_level_step(dense, f1, np.diag(w2), c=C, f_centred=fc)
            assert np.array_equal(diag.eta, dense.eta) and np.array_equal(r1, r2)


# ------------------------------------------------------------------------------------------------
# 4. bad input
# ------------------------------------------------------------------------------------------------

def test_bad_input_free_body():
    st = free_body_initial_state([0.0, 0.0])
    with pytest.raises(ValueError, match=r"^f must be finite"):
        free_body_step(st, 0.1, [np.nan, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"^f_end must be finite"):
        free_body_step(st, 0.1, [0.0, 0.0], [1.0, 1.0], f_end=[0.0, np.inf])
    with pytest.raises(ValueError, match=r"^f must have shape \(2,\)"):
        free_body_step(st, 0.1, [0.0, 0.0, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"^k must have shape \(2, 2\)"):
        free_body_step(st, 0.1, [0.0, 0.0], np.eye(3))
    with pytest.raises(ValueError, match=r"^k must have shape \(2,\)"):
        free_body_step(st, 0.1, [0.0, 0.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"^c must be finite"):
        free_body_step(st, 0.1, [0.0, 0.0], [1.0, 1.0], c=[np.nan, 0.0])
    with pytest.raises(ValueError, match=r"^dt must be > 0"):
        free_body_step(st, 0.0, [0.0, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"^eta0 must be finite"):
        free_body_initial_state([np.nan])


def test_bad_input_sub_body():
    mats = coupled_model()
    mdl = SubBodyModel(**mats)
    st = sub_body_initial_state(mdl, 0.01)
    with pytest.raises(ValueError, match=r"^f_next must be finite; got nan at index 2"):
        sub_body_step(mdl, st, [0, 0, np.nan, 0, 0], x_r_next=[0, 0])
    with pytest.raises(ValueError, match=r"^f_next must have shape \(5,\); got shape \(4,\)"):
        sub_body_step(mdl, st, np.zeros(4), x_r_next=[0, 0])
    with pytest.raises(ValueError, match=r"^x_r_next must have shape \(2,\)"):
        sub_body_step(mdl, st, np.zeros(5), x_r_next=[0, 0, 0])
    with pytest.raises(ValueError, match=r"^x_r_next must be finite"):
        sub_body_step(mdl, st, np.zeros(5), x_r_next=[0, np.inf])
    with pytest.raises(ValueError, match=r"^x_r_dot_next must be finite"):
        sub_body_step(mdl, st, np.zeros(5), x_r_dot_next=[np.nan, 0])
    with pytest.raises(ValueError, match=r"^f_thermal must have shape"):
        sub_body_step(mdl, st, np.zeros(5), x_r_next=[0, 0], f_thermal=np.zeros(3))
    with pytest.raises(ValueError, match=r"x_r_next or x_r_dot_next"):
        sub_body_step(mdl, st, np.zeros(5))
    with pytest.raises(ValueError, match=r"stiffness_levels"):
        sub_body_step(mdl, st, np.zeros(5), x_r_next=[0, 0], stiffness_levels="current")
    other = SubBodyModel(mats["M_uu"], mats["M_ur"], mats["K_uu"], mats["K_ur"], mats["Phi"][:, :3])
    with pytest.raises(ValueError, match=r"state does not match the model"):
        sub_body_step(other, st, np.zeros(3), x_r_next=[0, 0])
    # model construction: wrong sizes, NaN, singular stiffness
    with pytest.raises(ValueError, match=r"^Phi must have|^Phi must be"):
        SubBodyModel(mats["M_uu"], mats["M_ur"], mats["K_uu"], mats["K_ur"], np.ones(5))
    with pytest.raises(ValueError, match=r"^M_uu must have shape \(4, 4\)"):
        SubBodyModel(mats["M_uu"], mats["M_ur"][:4], mats["K_uu"], mats["K_ur"], mats["Phi"][:4])
    with pytest.raises(ValueError, match=r"^K_ur must have shape \(5, 2\)"):
        SubBodyModel(mats["M_uu"], mats["M_ur"], mats["K_uu"], mats["K_ur"][:, :1], mats["Phi"])
    bad = mats["K_uu"].copy()
    bad[1, 1] = np.nan
    with pytest.raises(ValueError, match=r"^K_uu must be finite; got nan at index \(1, 1\)"):
        SubBodyModel(mats["M_uu"], mats["M_ur"], bad, mats["K_ur"], mats["Phi"])
    with pytest.raises(ValueError, match=r"^K_uu .*singular"):
        SubBodyModel(mats["M_uu"], mats["M_ur"], np.zeros((5, 5)), mats["K_ur"], mats["Phi"])
    with pytest.raises(ValueError, match=r"^K_rr must be given"):
        SubBodyModel(**mats, K_rr=np.eye(2)).with_stiffness(mats["K_uu"], mats["K_ur"])
    with pytest.raises(ValueError, match=r"^d0 must have shape \(5,\)"):
        sub_body_initial_state(mdl, 0.01, d0=np.zeros(2))
    with pytest.raises(ValueError, match=r"^dt must be > 0"):
        sub_body_initial_state(mdl, -0.01)
    massless = SubBodyModel(**coupled_model(m_scale=0.0))
    with pytest.raises(ValueError, match=r"not in static equilibrium"):
        sub_body_initial_state(massless, 0.01, f0=np.ones(5))
