"""Heating physics (fmus/physics/heating*.py, seed 2.5) against references outside it.

* Fay-Riddell (2.66) against the state of a published worked example, J. J. Bertin,
  "Hypersonic Aerothermodynamics", AIAA Education Series, 1994, Exercise 5.2 (a sphere at
  24,000 ft/s), as transcribed with its result in the docstring of pygasflow 1.4.1's
  ``pygasflow.atd.avf.heat_flux_sp.heat_flux_fay_riddell`` (the book itself was not at hand;
  pygasflow is an independent implementation, used here and nowhere in the product);
* the whole stagnation chain (normal shock, Newtonian velocity gradient, Fay-Riddell) against
  the Sutton-Graves correlation, q = k sqrt(rho / R_n) V^3, k = 1.7415e-4 (SI, Earth air;
  Sutton and Graves, NASA TR R-376, 1971), over flight conditions;
* the Eckert chain (2.43)-(2.54) against a hand calculation written out here with ``math``;
* limiting cases: incompressible flat-plate skin friction, recovery factors, the adiabatic wall,
  the radiative equilibrium wall by scipy's brentq;
* Sutherland's law against the 1976 U.S. Standard Atmosphere's viscosity table.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from hsv_cosim.fmus.physics import heating as ht
from hsv_cosim.fmus.physics import heating_air as air
from hsv_cosim.fmus.physics import heating_eckert as ek
from hsv_cosim.fmus.physics import heating_stagnation as hs
from hsv_cosim.fmus.physics.atmosphere import us1976

SUTTON_GRAVES_K = 1.7415e-4   # kg^0.5 / m, Earth air (NASA TR R-376)
# English units of the Bertin example, exact conversions to SI
SLUG_PER_FT3 = 14.59390294 / 0.3048 ** 3       # kg/m^3
LBF_S_PER_FT2 = 4.4482216152605 / 0.3048 ** 2  # Pa s
BTU_PER_LBM = 1.0  # h and q carry the same Btu/lbm factor: the flux ratio does not need it


# ---------------------------------------------------------------- Fay-Riddell, published example
def test_fay_riddell_reproduces_bertin_exercise_5_2():
    """Bertin's Exercise 5.2 state (as transcribed in pygasflow): Pr 0.7368, du/dx
    12871.5 1/s, rho_w 1.2612e-5 and rho_e 6.5254e-7 slug/ft^3, mu_w 1.0513e-6 and mu_e
    4.9687e-6 lbf s/ft^2, h_t2 11586.8 and h_w 599.5 Btu/lbm, perfect gas (no Lewis term);
    its result 2.36807802 lbf s Btu / (ft^3 lbm), i.e. 76.2 Btu/(ft^2 s) = 86.5 W/cm^2. Our
    (2.66) in SI must give the same flux to round-off of the unit conversions (1e-9)."""
    state = dict(du_dx=12871.540335275073,
                 rho_w=1.2611943627968788e-05 * SLUG_PER_FT3,
                 mu_w=1.0512765233552152e-06 * LBF_S_PER_FT2,
                 rho_e=6.525428485981234e-07 * SLUG_PER_FT3,
                 mu_e=4.9686546490717815e-06 * LBF_S_PER_FT2,
                 h0=11586.824574050748 * BTU_PER_LBM, h_w=599.5031167908519 * BTU_PER_LBM)
    q = hs.fay_riddell(**state, prandtl=0.7368421052631579)
    # (kg/(m^2 s)) (Btu/lbm): the book's lbf s/ft^3 is 4.4482216152605 / 0.3048^3 kg/(m^2 s)
    expected = 2.36807802 * 4.4482216152605 / 0.3048 ** 3
    assert q == pytest.approx(expected, rel=1e-8)
    assert q * 2326.0 / 1e4 == pytest.approx(86.5, abs=0.1)   # W/cm^2 with the Btu/lbm


def test_fay_riddell_equals_pygasflow_at_random_states():
    """An independent implementation of (2.66), with the Lewis-number term (equilibrium
    exponent 0.52, frozen 0.63), at random states: equal to 1e-12."""
    pytest.importorskip("pygasflow")
    from pygasflow.atd.avf.heat_flux_sp import heat_flux_fay_riddell
    rng = np.random.default_rng(7)
    for _ in range(50):
        s = dict(du_dx=rng.uniform(1e3, 1e6), rho_w=rng.uniform(1e-3, 1.0),
                 mu_w=rng.uniform(1e-5, 5e-5), rho_e=rng.uniform(1e-4, 0.1),
                 mu_e=rng.uniform(5e-5, 2e-4), h0=rng.uniform(1e6, 3e7),
                 h_w=rng.uniform(1e5, 1e6))
        lewis, eq = rng.uniform(1.0, 1.6), bool(rng.integers(2))
        ours = hs.fay_riddell(**s, lewis=lewis, equilibrium=eq)
        theirs = heat_flux_fay_riddell(s["du_dx"], air.PRANDTL, s["rho_w"], s["mu_w"],
                                       s["rho_e"], s["mu_e"], s["h0"], s["h_w"], Le=lewis,
                                       hD=hs.H_DISSOCIATION, m=0.52 if eq else 0.63)
        assert ours == pytest.approx(theirs, rel=1e-12)


# ---------------------------------------------------------------- Sutton-Graves
@pytest.mark.parametrize("equilibrium", [True, False])
def test_stagnation_chain_agrees_with_sutton_graves(equilibrium):
    """Fay-Riddell on our normal shock and Newtonian velocity gradient against Sutton-Graves
    over 20-60 km, 1.5-3.2 km/s, nose radii 5 mm-0.5 m (the IC3X nose is 5 mm), hot wall 300 K.
    Sutton-Graves is a cold-wall fit: it is multiplied by (1 - h_w/h_0) (the usual hot-wall
    factor, Tauber, NASA TP-2914, 1989). Expected: within 15 %, measured +4 % to +14 %. Why
    not closer: Sutton and Graves fitted one constant to their equilibrium boundary-layer
    solutions mostly at entry speeds (> 5 km/s), and the Newtonian velocity gradient (2.65) is
    known to be a few per cent above the exact one (both raise ours)."""
    ratios = []
    for alt in (20e3, 30e3, 40e3, 50e3, 60e3):
        atm = us1976(alt)
        for V in (1500.0, 2000.0, 2500.0, 3000.0, 3200.0):
            for R in (0.005, 0.05, 0.5):
                r = hs.stagnation_heating(atm.p, atm.T, V, 300.0, R, equilibrium=equilibrium)
                sg = SUTTON_GRAVES_K * math.sqrt(atm.rho / R) * V ** 3
                ratios.append(float(r.q_conv) / (sg * (1.0 - float(r.h_w / r.state.h0))))
    ratios = np.array(ratios)
    assert ratios.min() > 0.95 and ratios.max() < 1.15, (ratios.min(), ratios.max())
    assert abs(ratios.mean() - 1.0) < 0.10


def test_equilibrium_shock_conserves_mass_momentum_and_energy():
    """The thermally perfect normal shock satisfies the Rankine-Hugoniot equations with the
    oscillator enthalpy to round-off; vibration takes energy, so T_2 is below the frozen T_2
    and the density ratio above it; the heating differs by well under 2 %."""
    atm = us1976(30e3)
    V = 3000.0
    eq = hs.post_shock_state(atm.p, atm.T, V, equilibrium=True)
    fr = hs.post_shock_state(atm.p, atm.T, V, equilibrium=False)
    rho1 = atm.p / (air.R_AIR * atm.T)
    u2, rho2, p2 = float(eq.u2), float(eq.rho2), float(eq.p2)
    assert rho2 * u2 == pytest.approx(rho1 * V, rel=1e-12)
    assert p2 + rho2 * u2 ** 2 == pytest.approx(atm.p + rho1 * V ** 2, rel=1e-12)
    assert (float(air.enthalpy_vibrating(eq.T2)) + 0.5 * u2 ** 2
            == pytest.approx(float(air.enthalpy_vibrating(atm.T)) + 0.5 * V ** 2, rel=1e-12))
    assert eq.T2 < fr.T2 and eq.rho2 > fr.rho2
    q_eq = hs.stagnation_heating(atm.p, atm.T, V, 300.0, 0.1, equilibrium=True).q_conv
    q_fr = hs.stagnation_heating(atm.p, atm.T, V, 300.0, 0.1, equilibrium=False).q_conv
    assert abs(q_eq / q_fr - 1.0) < 0.02


def test_frozen_state_is_the_perfect_gas_normal_shock():
    """Frozen: the perfect-gas ratios (NACA 1135 at M = 6: p2/p1 = 41.83, T2/T1 = 7.941)."""
    T = 220.0
    V = 6.0 * math.sqrt(1.4 * air.R_AIR * T)
    s = hs.post_shock_state(3000.0, T, V, equilibrium=False)
    assert float(s.p2) / 3000.0 == pytest.approx(41.833, rel=1e-4)
    assert float(s.T2) / T == pytest.approx(7.941, rel=1e-3)
    assert float(s.T0) == pytest.approx(T * (1 + 0.2 * 36.0), rel=1e-12)


# ---------------------------------------------------------------- Eckert, hand calculation
def test_eckert_chain_equals_a_hand_calculation_from_the_seed():
    """One turbulent station, p 4000 Pa, T 300 K, M 5.2, x 1.2 m, T_w 500 K, every step by
    hand with the seed's equation and constants (Pr 0.7, R = 8314.32/28.9644, Sutherland with
    288 K, 110 K and mu_ref 1.7894e-5, (c_p)_perf 1006, Theta 2778 K)."""
    p, T, M, x, Tw = 4000.0, 300.0, 5.2, 1.2, 500.0
    R = 8314.32 / 28.9644
    u = M * math.sqrt(1.4 * R * T)
    Pr = 0.7
    r = Pr ** (1.0 / 3.0)                                            # (2.43)
    T0 = T * (1.0 + 0.2 * M * M)
    Tr = r * (T0 - T) + T                                            # (2.44)
    Ts = T + 0.5 * (Tw - T) + 0.22 * (Tr - T)                        # (2.45)
    rho_s = p / (R * Ts)                                             # (2.46)
    mu_s = 1.7894e-5 * (288.0 + 110.0) / (Ts + 110.0) * (Ts / 288.0) ** 1.5   # (2.47)
    Re = rho_s * u * x / mu_s                                        # (2.48)
    assert Re < 4.56e6                                               # so (2.49) applies
    cf = 0.0592 / Re ** 0.2                                          # (2.49)
    St = 1.0 * cf / 2.0 * Pr ** (-2.0 / 3.0)                         # (2.51), flat plate
    e = math.exp(2778.0 / Ts)
    cp = 1006.0 * (1.0 + 0.4 / 1.4 * (2778.0 / Ts) ** 2 * e / (e - 1.0) ** 2)   # (2.53)
    ch = St * cp * rho_s * u                                         # (2.52)
    q = ch * (Tr - Tw)                                               # (2.54), convective
    got = ek.eckert_heating(p, T, M, u, Tw, x)
    assert bool(got.turbulent)
    for name, hand in [("T_r", Tr), ("T_ref", Ts), ("Re_ref", Re), ("c_f", cf), ("c_h", ch),
                       ("q_conv", q)]:
        assert float(getattr(got, name)) == pytest.approx(hand, rel=1e-12), name
    # and with radiation, eps 0.85 to a 220 K sky: (2.54) whole
    st = ht.Stations(np.array(["surface"]), np.array([x]), np.zeros(1), np.zeros(1),
                     np.array([0.85]))
    net = ht.station_heating(st, p, T, M, u, Tw, p_inf=3000.0, T_inf=220.0, V_inf=u)
    assert float(net.q_w[0]) == pytest.approx(q + 5.6704e-8 * 0.85 * (220.0 ** 4 - Tw ** 4),
                                              rel=1e-12)


# ---------------------------------------------------------------- limiting cases
def _flat_plate(re_x, transition):
    """Incompressible flat plate (M -> 0, T_w = T_e): c_f against Re_x = rho u x / mu."""
    T, p, u = 288.0, 101325.0, 10.0
    rho, mu = p / (air.R_AIR * T), float(air.sutherland_viscosity(T))
    x = re_x * mu / (rho * u)
    return ek.eckert_heating(p, T, 1e-9, u, T, x, transition=transition)


@pytest.mark.parametrize("re_x", [1e4, 1e5, 5e5])
def test_laminar_flat_plate_is_blasius(re_x):
    got = _flat_plate(re_x, transition=np.inf)
    assert not bool(got.turbulent)
    assert float(got.Re_ref) == pytest.approx(re_x, rel=1e-9)
    assert float(got.c_f) == pytest.approx(0.664 / math.sqrt(re_x), rel=1e-9)


@pytest.mark.parametrize("re_x", [1e6, 4e6, 1e7, 1e8])
def test_turbulent_flat_plate_is_the_power_law_then_schultz_grunow(re_x):
    got = _flat_plate(re_x, transition=0.0)
    expected = (0.0592 * re_x ** -0.2 if re_x <= 4.56e6 else
                0.37 * math.log10(re_x) ** -2.584)
    assert float(got.c_f) == pytest.approx(expected, rel=1e-9)


def test_the_skin_friction_switch_is_continuous_at_the_seeds_reynolds_number():
    assert ek.RE_SWITCH == pytest.approx(4.56e6, rel=2e-3)    # the seed's threshold
    lo, hi = ek.cf_turbulent([ek.RE_SWITCH * (1 - 1e-9), ek.RE_SWITCH * (1 + 1e-9)])
    assert lo == pytest.approx(hi, rel=1e-8)


@pytest.mark.parametrize("transition, r", [(0.0, 0.7 ** (1 / 3)), (np.inf, 0.7 ** 0.5)])
def test_recovery_factor_is_cbrt_or_sqrt_of_prandtl(transition, r):
    T, M = 220.0, 6.0
    got = ek.eckert_heating(3000.0, T, M, M * math.sqrt(1.4 * air.R_AIR * T), 300.0, 1.0,
                            transition=transition)
    assert (float(got.T_r) / T - 1.0) / (0.2 * M * M) == pytest.approx(r, rel=1e-12)


def test_transition_by_momentum_thickness_reynolds_number():
    """Re_theta / M_e grows as sqrt(x): with a threshold of 150 the layer is laminar near the
    nose and turbulent downstream, and the turbulent heating is the larger where they meet."""
    T, M = 220.0, 6.0
    u = M * math.sqrt(1.4 * air.R_AIR * T)
    x = np.geomspace(1e-3, 3.0, 60)
    got = ek.eckert_heating(3000.0, T, M, u, 300.0, x, transition=150.0)
    assert np.all(np.diff(got.re_theta_over_me) > 0)
    assert not got.turbulent[0] and got.turbulent[-1]
    k = int(np.argmax(got.turbulent))
    assert got.re_theta_over_me[k - 1] < 150.0 <= got.re_theta_over_me[k]
    assert got.q_conv[k] > got.q_conv[k - 1]


def test_heat_flux_falls_with_wall_temperature_to_zero_at_the_adiabatic_wall():
    T, M = 220.0, 6.0
    u = M * math.sqrt(1.4 * air.R_AIR * T)
    Tw = np.linspace(250.0, 2500.0, 50)
    q = ek.eckert_heating(3000.0, T, M, u, Tw, 1.0).q_conv
    assert np.all(np.diff(q) < 0)
    Tr = float(ek.eckert_heating(3000.0, T, M, u, 300.0, 1.0).T_r)  # T_r does not hang on T_w
    assert abs(float(ek.eckert_heating(3000.0, T, M, u, Tr, 1.0).q_conv)) < 1e-9 * q[0]
    s = hs.stagnation_heating(3000.0, T, u, Tw, 0.005)
    assert np.all(np.diff(s.q_conv) < 0)
    assert abs(float(hs.stagnation_heating(3000.0, T, u, float(s.state.T0), 0.005).q_conv)) \
        < 1e-9 * s.q_conv[0]


@pytest.mark.parametrize("kind", ["surface", "stagnation"])
def test_radiative_equilibrium_wall_lies_between_the_sky_and_the_adiabatic_wall(kind):
    T, M = 220.0, 6.0
    u = M * math.sqrt(1.4 * air.R_AIR * T)
    st = ht.Stations(np.array([kind]), np.array([0.0 if kind == "stagnation" else 1.0]),
                     np.array([0.005]), np.zeros(1), np.array([0.85]))
    net = lambda Tw: float(ht.station_heating(  # noqa: E731
        st, 3000.0, T, M, u, Tw, p_inf=3000.0, T_inf=T, V_inf=u).q_w[0])
    T_aw = float(ht.station_heating(st, 3000.0, T, M, u, 300.0, p_inf=3000.0, T_inf=T,
                                    V_inf=u).T_aw[0])
    T_eq = brentq(net, T + 1e-6, T_aw, xtol=1e-9)
    assert T < T_eq < T_aw
    assert net(T_eq - 1.0) > 0.0 > net(T_eq + 1.0)


def test_oscillator_cp_is_the_derivative_of_its_enthalpy_and_perfect_when_cold():
    T = np.linspace(200.0, 3000.0, 15)
    dT = 1e-3
    fd = (air.enthalpy_vibrating(T + dT) - air.enthalpy_vibrating(T - dT)) / (2 * dT)
    np.testing.assert_allclose(air.cp_vibrating(T), fd, rtol=1e-8)
    assert float(air.cp_vibrating(100.0)) == pytest.approx(1006.0, rel=1e-6)
    np.testing.assert_allclose(air.temperature_from_enthalpy(air.enthalpy_vibrating(T)), T,
                               rtol=1e-13)


@pytest.mark.parametrize("T, mu", [(288.15, 1.7894e-5), (216.65, 1.4216e-5),
                                   (270.65, 1.7037e-5)])
def test_sutherland_viscosity_matches_the_1976_standard_table(T, mu):
    """U.S. Standard Atmosphere 1976, Table I: sea level, 11-20 km, 47-51 km. Our constants
    (the seed's S = 110 K, T_ref = 288 K) against the standard's (110.4 K): within 0.2 %."""
    assert float(air.sutherland_viscosity(T)) == pytest.approx(mu, rel=2e-3)


# ---------------------------------------------------------------- input checks
@pytest.mark.parametrize("kwargs, match", [
    (dict(T_w=-10.0), r"T_w must lie in \[1.0, 6000.0\] K; got -10.0"),
    (dict(T_w=np.array([300.0, np.nan])), r"T_w must be finite; got nan at index \(1,\)"),
    (dict(p_e=-1.0), r"p_e must be >= 0 Pa; got -1.0"),
    (dict(M_e=np.inf), r"M_e must be finite"),
])
def test_bad_inputs_are_refused_naming_value_and_limit(kwargs, match):
    args = dict(p_e=3000.0, T_e=220.0, M_e=6.0, V_e=1780.0, T_w=300.0, x=1.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        ek.eckert_heating(**args)


def test_stagnation_outside_the_air_model_is_refused():
    with pytest.raises(ValueError, match="above 6000.0 K, the limit of the air model"):
        hs.stagnation_heating(100.0, 250.0, 7000.0, 300.0, 0.1)
    with pytest.raises(ValueError, match="radius must be > 0 m"):
        hs.stagnation_heating(3000.0, 220.0, 1780.0, 300.0, 0.0)
    with pytest.raises(ValueError, match="station 0 of kind 'leading_edge' needs a radius"):
        ht.check_stations(ht.Stations(np.array(["leading_edge"]), np.ones(1), np.zeros(1),
                                      np.zeros(1), np.ones(1)))


def test_swept_leading_edge_goes_from_the_cylinder_to_the_flat_plate():
    assert hs.swept_leading_edge(5.0, 1.0, 0.0) == pytest.approx(5.0)
    assert hs.swept_leading_edge(5.0, 1.0, math.pi / 2) == pytest.approx(1.0)
    lam = math.radians(67.3)
    assert hs.swept_leading_edge(5.0, 1.0, lam) == pytest.approx(
        math.hypot(5.0 * math.cos(lam), math.sin(lam)))
