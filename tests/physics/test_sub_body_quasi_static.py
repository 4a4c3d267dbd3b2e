"""The sub-body's quasi-static condensation of its high modes (issue 13):
:meth:`hsv_cosim.fmus.physics.rom_sub_body.SubBodyModel.with_quasi_static`, the mode-acceleration /
static-correction method (Craig & Kurdila; Geradin & Rixen) inside the seed's three-level scheme
(Klock 2017, (2.100)-(2.116)).

The model: a two-mass chain on a moving root, ``root -k1- m1 -k2- m2`` (n_r = 1, n_u = 2), with its
two fixed-interface modes as the (mass-normalised) basis. A stiff ``k2`` makes mode 2 the stiff
mode; for ``k2 -> infinity`` the chain is one rigid mass ``m1 + m2`` on ``k1``.  Every tolerance is
stated next to its assertion.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from hsv_cosim.fmus.physics.rom_sub_body import (
    SubBodyModel, sub_body_initial_state, sub_body_step)

M1, M2, K1 = 1.0, 0.5, 900.0            # kept mode about sqrt(900/1.5) = 24.5 rad/s


def chain(k2, c_uu=None):
    """The two-mass chain's SubBodyModel (modes sorted by frequency) and the modes' omega."""
    M_uu = np.diag([M1, M2])
    K_uu = np.array([[K1 + k2, -k2], [-k2, k2]])
    K_ur = np.array([[-K1], [0.0]])
    w2, Phi = sla.eigh(K_uu, M_uu)              # mass-normalised: Phi^T M Phi = I
    model = SubBodyModel(M_uu, np.zeros((2, 1)), K_uu, K_ur, Phi, M_rr=np.array([[0.2]]),
                         K_rr=np.array([[K1]]), c_uu=c_uu)
    return model, np.sqrt(w2)


def smooth(t, Om):
    """``sin(Om t)^3``: zero value, rate and acceleration at t = 0 (a start at rest is exact)."""
    return np.sin(Om * t) ** 3


def run(model, h, t_end, load, root):
    """Step ``model`` from rest: ``load(t)`` the physical load vector on the unrestrained DOFs,
    ``root(t)`` the enforced root displacement. Returns (t, x_u (n, n_u), F_r (n,), d (n, m))."""
    s = sub_body_initial_state(model, h)
    n = int(round(t_end / h))
    xs, Fs, ds = np.empty((n, model.n_u)), np.empty(n), np.empty((n, model.n_modes))
    for i in range(n):
        t1 = (i + 1) * h
        s, out = sub_body_step(model, s, model.generalised_force(load(t1)), x_r_next=[root(t1)])
        xs[i], Fs[i], ds[i] = out.x_u, out.F_r[0], out.d
    return np.arange(1, n + 1) * h, xs, Fs, ds


def test_off_is_the_model_itself():
    """No mode condensed (cutoff 0, None, above every mode, an empty set): the model itself, so
    the step is today's arithmetic to the bit (the same object, the same code path)."""
    model, omega = chain(4.0e4)
    for m in (model.with_quasi_static(None), model.with_quasi_static([]),
              model.with_quasi_static(np.zeros(2, bool)), model.with_quasi_static_above(0.0),
              model.with_quasi_static_above(None), model.with_quasi_static_above(1e9, omega)):
        assert m is model
    assert model.quasi_static is None
    with pytest.raises(ValueError):
        model.with_quasi_static([2])
    with pytest.raises(ValueError):
        model.with_quasi_static(np.ones(3, bool))


def test_condensed_rows_are_static_with_thermal_coupling():
    """With a non-diagonal k (a thermal ``k(c)``: ``with_modal_stiffness``) and a moving root, the
    condensed mode satisfies at every level its static row ``k_hk d_k + k_hh d_h = f_h + G_h
    x_r''`` (the step's central root acceleration) to round-off (1e-10 of the row's terms: a 2x2
    solve), and the kept mode the three-level row of the Guyan-condensed system: checked by
    eliminating d_h by hand and stepping that 1-DOF scheme (same tolerance)."""
    base, _ = chain(4.0e4)
    k = base.k_uu.copy()
    k[0, 1] = k[1, 0] = 0.3 * np.sqrt(k[0, 0] * k[1, 1])     # a strong thermal coupling
    model = base.with_modal_stiffness(k).with_quasi_static([1])
    h, Om = 2e-3, 15.0
    s = sub_body_initial_state(model, h)
    G, kk, kh, hh = model.G[:, 0], k[0, 0], k[0, 1], k[1, 1]
    kc = kk - kh * kh / hh                                   # Guyan-condensed stiffness
    # the condensed 1-DOF scheme: q = d_k, load f_c = f_k - kh/hh f_h, root load G_c a_r
    q0 = q1 = 0.0
    fc = [0.0, 0.0]
    dh_prev = [0.0, 0.0]
    xr = [0.0, 0.0]
    for i in range(200):
        t1 = (i + 1) * h
        f = model.generalised_force(np.array([0.0, 50.0 * smooth(t1, Om)]))
        x_r1 = 0.01 * smooth(t1, Om)
        s, out = sub_body_step(model, s, f, x_r_next=[x_r1])
        a_r = (x_r1 - 2 * xr[-1] + xr[-2]) / h**2
        row = k[1, 0] * out.d[0] + hh * out.d[1] - (f[1] + G[1] * a_r)
        assert abs(row) <= 1e-10 * (abs(f[1]) + abs(G[1] * a_r) + abs(hh * out.d[1]) + 1e-30)
        # kept row of (2.112) with d_h at the three levels, d_h static at each
        rhs = ((f[0] + fc[-1] + fc[-2]) / 3.0 + G[0] * a_r + (2 * q1 - q0) / h**2
               - kk * (q1 + q0) / 3.0 - kh * (dh_prev[-1] + dh_prev[-2]) / 3.0)
        dh_from_q = lambda q: (f[1] + G[1] * a_r - kh * q) / hh
        # 1/h^2 q + kk q/3 + kh dh(q)/3 = rhs  ->  (1/h^2 + kc/3) q = rhs - kh (f_h + G_h a_r)/(3 hh)
        q2 = (rhs - kh * (f[1] + G[1] * a_r) / (3 * hh)) / (1.0 / h**2 + kc / 3.0)
        assert out.d[0] == pytest.approx(q2, rel=1e-10, abs=1e-14)
        assert out.d[1] == pytest.approx(dh_from_q(q2), rel=1e-10, abs=1e-14)
        q0, q1 = q1, out.d[0]
        fc.append(f[0])
        dh_prev.append(out.d[1])
        xr.append(x_r1)


def rigid_chain():
    """The limit k2 -> infinity: one mass m1 + m2 on k1, as a one-DOF sub-body."""
    Phi = np.array([[1.0 / np.sqrt(M1 + M2)]])
    return SubBodyModel(np.array([[M1 + M2]]), np.zeros((1, 1)), np.array([[K1]]),
                        np.array([[-K1]]), Phi)


def test_rigid_limit():
    """As the stiff frequency grows the condensed chain tends to the quasi-static limit, one
    rigid mass m1 + m2 on k1 under a step load F on m2 (from rest, static start at zero). The
    scheme's own time error is the same in both and cancels: the reference is the rigid
    oscillator stepped by the same scheme at the same h. What remains is the kept mode's frequency
    shift and the static stretch of k2, both O((w/w2)^2): the difference falls by 4 for k2 x 4,
    allowed [3.5, 4.5] (the next terms are O((w/w2)^4), under 1 % of it here). The step
    (h = 2e-4, w h = 5e-3) resolves the kept mode, not the stiff one (w2 h up to 0.44)."""
    F, h, t_end = 30.0, 2e-4, 0.5
    w = np.sqrt(K1 / (M1 + M2))
    _, x_ref, _, _ = run(rigid_chain(), h, t_end, lambda t: np.array([F]), lambda t: 0.0)
    errs, ratios = [], []
    for k2 in (1e5, 4e5, 1.6e6):
        model, omega = chain(k2)
        qs = model.with_quasi_static_above(10 * w / (2 * np.pi), omega)
        assert qs.quasi_static.tolist() == [False, True]
        _, x, _, _ = run(qs, h, t_end, lambda t: np.array([0.0, F]), lambda t: 0.0)
        errs.append(np.abs(x[:, 1] - x_ref[:, 0]).max() / (2 * F / K1))
        ratios.append((w / omega[1]) ** 2)
    print("rigid limit: errors", errs, "(w/w2)^2", ratios)
    assert errs[0] / errs[1] == pytest.approx(4.0, abs=0.5)
    assert errs[1] / errs[2] == pytest.approx(4.0, abs=0.5)


def test_approaches_the_dynamic_solution():
    """Smooth load on m2 and smooth root motion (``sin(Om t)^3``, Om = 15 rad/s: the base-motion
    inertia G_h x_r'' drives the condensed mode too), from rest. Against the full dynamic model
    at a step resolving the stiff mode (w2 h = 0.05), both at that step. The condensed mode's
    amplitude differs from the dynamic one by O((Om/w2)^2) of its range (the neglected d_h'';
    the stiff mode's start transient, excited by the load's jerk, is of the same order): a
    factor 4 for k2 x 4, allowed [3, 5] (higher-order terms, and the kept mode's response at its
    own frequency, 1.6 Om), and at most 3 (Om/w2)^2 (measured about 0.3-1). The stiff mode's
    share of the displacements and of the interface force is itself O((w1/w2)^2), so their
    difference falls as 1/w2^4: a factor 16 for k2 x 4, allowed [12, 20]."""
    Om, t_end = 15.0, 0.6
    load = lambda t: np.array([0.0, 40.0 * smooth(t, Om)])
    root = lambda t: 0.02 * smooth(t, Om)
    errs, scales = [], []
    for k2 in (2e4, 8e4):
        model, omega = chain(k2)
        h = 0.05 / omega[1]
        _, x_full, F_full, d_full = run(model, h, t_end, load, root)
        _, x_qs, F_qs, d_qs = run(model.with_quasi_static([1]), h, t_end, load, root)
        errs.append([np.abs(a - b).max() / np.ptp(b) for a, b in
                     ((d_qs[:, 1], d_full[:, 1]), (x_qs, x_full), (F_qs, F_full))])
        scales.append((Om / omega[1]) ** 2)
    print("dynamic: errors (d_h, x, F)", errs, "(Om/w2)^2", scales)
    assert errs[0][0] / errs[1][0] == pytest.approx(4.0, abs=1.0)
    assert errs[1][0] <= 3.0 * scales[1]
    for j in (1, 2):
        assert errs[0][j] / errs[1][j] == pytest.approx(16.0, abs=4.0)


def test_no_ringing_at_a_coarse_step():
    """What the option is for: a step load on the chain at h = 1 ms with the stiff mode above the
    step's resolution, w2 h = 3 (the IC3X fin's 480 Hz mode at the doublet's 1 ms). Stepped, the
    stiff mode rings undamped about its static value (the three-level scheme does not damp it):
    measured 0.38 of that value, still 0.38 over the last half (asserted > 0.3 both; 0.83 at
    w h = 1, 0.19 at 5, 0.056 at 10, 0.0017 at 60: about 1.7/(w h)^2 for w h >> 1); condensed,
    it sits at its static value from the first level on (to 1e-10 of it: measured 1.7e-12, the
    round-off coupling k_12 ~ 1e-16 k_22 of the eigh basis times the kept mode's far larger
    amplitude), and the kept mode is that of the stepped model (no coupling but that: 1e-10)."""
    model, omega = chain((3.0 / 1e-3) ** 2 / 3.0)       # w2 = 3000 rad/s
    h = 1e-3
    assert omega[1] * h == pytest.approx(3.0, rel=1e-3)
    F = lambda t: np.array([0.0, 30.0])
    _, _, _, d_full = run(model, h, 0.2, F, lambda t: 0.0)
    qs = model.with_quasi_static_above(100.0, omega)
    _, _, _, d_qs = run(qs, h, 0.2, F, lambda t: 0.0)
    static = qs.generalised_force(F(0))[1] / qs.k_uu[1, 1]
    ring = np.abs(d_full[:, 1] - static) / abs(static)
    assert ring.max() > 0.3 and ring[100:].max() > 0.3
    assert np.abs(d_qs[:, 1] - static).max() <= 1e-10 * abs(static)
    assert np.abs(d_qs[:, 0] - d_full[:, 0]).max() <= 1e-10 * np.abs(d_full[:, 0]).max()
