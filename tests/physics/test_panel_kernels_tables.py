"""The compiled kernels' per-call and per-gamma tables (issue 13) against the functions they
start: the weak-shock root (seed (2.23)-(2.27)) and the inverse Prandtl-Meyer function (2.31).

``panel_kernels_numba`` no longer solves the weak-shock cubic in closed form per panel (acos,
cos, sin) nor starts the Prandtl-Meyer inversion from its bounds (cbrt, cos, sin and at least
three Halley steps): it interpolates a start in a table (of the call's freestream, of gamma)
and polishes it with the same Newton / Halley iteration to the same stop test. What is
checked, over the whole range of the FMUs' inputs (gamma 1.01-1.67, M up to 50):

* weak shock: the root solves the theta-beta-M relation to rounding everywhere up to
  theta_max (backward error in theta; the closed form misses it by up to 0.2 rad within
  1e-6 relative of theta_max, where its Newton polish meets the double root), and equals the
  closed form's root to its conditioning where that one is right;
* Prandtl-Meyer: the Mach number equals the numpy reference's (``gas_dynamics``, started from
  the bounds) to rounding times the conditioning dM/M ~ dnu/(nu_max - nu), including the ends
  nu = 0, 1e-30, nu_max and beyond.

And the optional per-freestream table of the whole steady panel state (``steady_table``, the
compiled path's default, ``HSV_AERO_TABLE=0`` / ``table=False`` the exact reference): against
the exact per-panel state over every regime and its boundaries, its stated bound TABLE_BOUND.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from hsv_cosim.fmus.physics import gas_dynamics as gd
from hsv_cosim.fmus.physics import panel_aero as pa
from hsv_cosim.fmus.physics import panel_kernels as pk

numba = pytest.importorskip("numba")

GAMMAS = (1.01, 1.1, 1.4, 1.67)
MACHS = (1.02, 1.2, 2.0, 6.0, 20.0, 50.0)
EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def kernels():
    k = pk._kernels()
    if k is None:
        pytest.skip("compiled kernels disabled (HSV_NUMBA=0)")
    return k


def _weak_pair(k, m, g, theta):
    """(closed form, from the table) sin^2 of the weak-shock angle at each of ``theta``."""
    theta_max, beta_max = pk.upstream_state(m, g)[:2]
    x_max = math.sin(beta_max) ** 2
    tab = k.weak_table(m, g, theta_max, x_max)
    inv_h = (k.WEAK_NODES - 1) / math.sqrt(theta_max)
    closed = np.array([k._weak_sin2beta(m, t, g, x_max) for t in theta])
    table = np.array([k._weak_from_table(m, math.sin(t), t, g, theta_max, x_max, tab, inv_h)
                      for t in theta])
    return closed, table


def _theta_of(m, x, g):
    """The theta-beta-M relation (2.13) in X = sin^2 beta."""
    return np.arctan(2.0 * np.sqrt((1.0 - x) / x) * (m * m * x - 1.0)
                     / (m * m * (g + 1.0 - 2.0 * x) + 2.0))


def _inclinations(theta_max):
    """Uniform on [0, theta_max] and clustered at theta_max (1 - theta/theta_max = 1e-16..1)."""
    d = np.r_[np.logspace(-16, 0, 300), np.linspace(0.0, 1.0, 701)]
    return theta_max * (1.0 - d), d


@pytest.mark.parametrize("g", GAMMAS)
def test_weak_shock_from_table_solves_the_relation_up_to_theta_max(kernels, g):
    """Backward error: theta(X) - theta below 4e-15 rad (measured at most 9e-16; theta(X)
    itself is evaluated with a few roundings of theta ~ 1)."""
    for m in MACHS:
        theta, _ = _inclinations(pk.upstream_state(m, g)[0])
        _, table = _weak_pair(kernels, m, g, theta)
        np.testing.assert_allclose(_theta_of(m, table, g), theta, rtol=0, atol=4e-15,
                                   err_msg=f"M {m} gamma {g}")


@pytest.mark.parametrize("g", GAMMAS)
def test_weak_shock_from_table_equals_the_closed_form_where_conditioned(kernels, g):
    """At least 1e-6 relative below theta_max both solve the relation to rounding and agree
    to 2e-13 relative (measured 8e-14: dX/dtheta grows like (theta_max - theta)^(-1/2), so
    an ulp of theta moves X by up to ~5e-14 at 1e-6); a tenth below, to 1e-14."""
    for m in MACHS:
        theta, d = _inclinations(pk.upstream_state(m, g)[0])
        closed, table = _weak_pair(kernels, m, g, theta)
        rel = np.abs(table - closed) / closed
        assert rel[d >= 1e-6].max() < 2e-13, (m, g)
        assert rel[d >= 0.1].max() < 1e-14, (m, g)


def test_weak_table_ends(kernels):
    """The table's first node is the shock at theta_max (sin^2 beta_max, set), its last the
    Mach wave at theta = 0 (1/M^2, from the closed form)."""
    for g in GAMMAS:
        for m in MACHS:
            theta_max, beta_max = pk.upstream_state(m, g)[:2]
            tab = kernels.weak_table(m, g, theta_max, math.sin(beta_max) ** 2)
            assert tab[0] == math.sin(beta_max) ** 2
            assert tab[-1] == pytest.approx(1.0 / (m * m), rel=1e-15)


@pytest.mark.parametrize("g", GAMMAS + (1.05, 1.2))
def test_inverse_nu_from_table_equals_the_reference(kernels, g):
    """Over [0, nu_max] (uniform, clustered at both ends) and beyond: |dM|/M below
    4e-15 (1 + nu_max/(nu_max - nu)) (measured at most 5e-16 times that factor: near nu_max
    M ~ (K^2 - 1)/(nu_max - nu), so one rounding of nu is amplified by it); M = 1 at and below
    nu = 1e-30, inf at and beyond nu_max, both bit for bit."""
    nu_max = float(gd.prandtl_meyer_max(g))
    d = np.r_[np.logspace(-16, 0, 400), np.linspace(0.0, 1.0, 2001)]
    nu = np.r_[nu_max * (1.0 - d), nu_max * np.logspace(-40, 0, 200), 0.0, 1e-30, 2e-30,
               nu_max, np.nextafter(nu_max, 0.0), 2.0 * nu_max]
    tab = pk._nu_table(g)
    inv_h = (kernels.NU_NODES - 1) / np.cbrt(nu_max)
    new = np.array([kernels._inverse_nu_from_table(v, g, nu_max, tab, inv_h) for v in nu])
    ref = np.asarray(gd.inverse_prandtl_meyer(np.minimum(nu, nu_max), g))
    ends = (nu <= 1e-30) | (nu >= nu_max)
    np.testing.assert_array_equal(new[ends], ref[ends])
    rel = np.abs(new[~ends] - ref[~ends]) / ref[~ends]
    cond = 1.0 + nu_max / (nu_max - nu[~ends])
    assert (rel / cond).max() < 4e-15, (rel / cond).max()
    assert tab[0] == 0.0 and tab[-1] == 1.0


def test_table_starts_cover_mach_one_and_gamma_change(kernels):
    """At M = 1 (theta_max = 0: no attached shock, no oblique panel, a table of one point) and
    for two gammas in a row (the per-gamma table is cached by gamma) the compiled loads equal
    the numpy reference's to round-off (the steady-state table off: the exact path)."""
    x = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    tri = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    for mach, g in [(1.0, 1.4), (5.0, 1.4), (5.0, 1.1), (1.0, 1.1)]:
        kw = dict(mach=mach, p_inf=1e3, alpha=0.1, beta=0.05, gamma=g)
        a, b = pa.loads(x, tri, **kw), pk.loads(x, tri, compiled=True, table=False, **kw)
        np.testing.assert_allclose(b.p_ratio, a.p_ratio, rtol=1e-12, err_msg=str(kw))
        np.testing.assert_allclose(b.mach, a.mach, rtol=1e-12, err_msg=str(kw))


def _steady_pair(k, m, g, theta):
    """(exact, from the steady table) (p, T, M2, regime) at each of ``theta``."""
    up = pk.upstream_state(m, g)
    steady, par = pk._steady_table(m, g)
    theta_max, x_max = up[0], math.sin(up[1]) ** 2
    weak = k.weak_table(m, g, theta_max, x_max)
    inv_h = (k.WEAK_NODES - 1) / math.sqrt(theta_max)
    nu_tab, nu_inv_h = pk._nu_table(g), (k.NU_NODES - 1) / np.cbrt(up[3])
    exact = np.array([k._steady_panel(m, t, math.sin(t), g, *up[:5], weak, inv_h, nu_tab,
                                      nu_inv_h) for t in theta])
    table = np.array([k._steady_from_table(m, t, math.sin(t), g, up, weak, inv_h, nu_tab,
                                           nu_inv_h, steady, par) for t in theta])
    return exact, table, par


def _all_inclinations(m, g):
    """[-pi/2, pi/2] uniform, and clustered (1e-16..1 relative) at both sides of theta_max,
    theta = 0, theta_min (and the exact bands' edges), the split a of the oblique pieces."""
    theta_max, theta_min = pk.upstream_state(m, g)[[0, 4]]
    d = np.logspace(-16, 0, 120)
    a = min(0.5 * theta_max, 3.0 / m)
    th = np.r_[np.linspace(-0.5 * np.pi, 0.5 * np.pi, 2001), theta_max * (1.0 - d),
               theta_max * (1.0 + d), theta_max - 1e-6 * (1.0 + d), theta_max * d, -d,
               theta_min * (1.0 - d), theta_min * (1.0 + d), theta_min + 1e-3 * (1.0 + d),
               a * (1.0 - d), a * (1.0 + d), 0.0, theta_max, theta_min, a]
    return th[np.abs(th) <= 0.5 * np.pi]


@pytest.mark.parametrize("g", (1.1, 1.2, 1.4, 1.67))
def test_steady_table_within_its_bound_over_every_regime(kernels, g):
    """p/p_inf, T/T_inf, M2 from the table within TABLE_BOUND = 1e-10 relative of the exact
    per-panel state, the regime the same, at M 2-12 (the table's range) over every
    inclination, boundaries included (measured at most 6.4e-11, at gamma 1.1 and M 12; at
    gamma 1.4 8e-12: what is left there is the exact roots' own conditioning next to the
    exact bands)."""
    bound = kernels.TABLE_BOUND
    assert bound == 1e-10
    for m in (2.0, 3.0, 4.5, 6.0, 8.0, 10.0, 12.0):
        exact, table, par = _steady_pair(kernels, m, g, _all_inclinations(m, g))
        assert par[0] == 1.0
        np.testing.assert_array_equal(table[:, 3], exact[:, 3])
        assert {0, 1, 2}.issubset(set(exact[:, 3].tolist())), (m, g)
        for j, q in enumerate(("p", "T", "M2")):
            e, t = exact[:, j], table[:, j]
            np.testing.assert_array_equal(np.isfinite(t), np.isfinite(e))
            ok = np.isfinite(e) & (e != 0.0)
            rel = np.abs(t[ok] / e[ok] - 1.0)
            assert rel.max() <= bound, (m, g, q, rel.max())
            np.testing.assert_array_equal(t[~ok], e[~ok])


def test_steady_table_only_in_its_mach_range(kernels):
    """Outside M 2-12 no table is built (par[0] = 0) and the state is the exact one, bit for
    bit; at M = 1 (no attached shock) neither."""
    for m in (1.0, 1.5, 1.99, 12.01, 20.0):
        th = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 301)
        if m > 1.0:
            exact, table, par = _steady_pair(kernels, m, 1.4, th)
            assert par[0] == 0.0
            np.testing.assert_array_equal(table, exact)
        else:
            assert pk._steady_table(m, 1.4)[1][0] == 0.0


def test_steady_table_only_in_its_gamma_range(kernels):
    """Below gamma 1.1 (the aero FMUs accept 1.01: there the table's error reached 2.3e-10 at
    M 12, above the bound) and above 1.67 no table is built and the state is the exact one,
    bit for bit; at 1.1 and 1.67 it is."""
    th = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 301)
    for g in (1.01, 1.05, 1.0999, 1.6701, 2.0):
        exact, table, par = _steady_pair(kernels, 12.0, g, th)
        assert par[0] == 0.0, g
        np.testing.assert_array_equal(table, exact)
    for g in (1.1, 1.67):
        assert _steady_pair(kernels, 12.0, g, th)[2][0] == 1.0


def test_table_switch(kernels, monkeypatch):
    """HSV_AERO_TABLE (default 1) and ``table=``: on, the loads differ from the exact ones by
    round-off-level amounts only; off (0 or table=False), the exact state."""
    x = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    tri = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    kw = dict(mach=5.0, p_inf=1e3, alpha=0.1, beta=0.05, compiled=True)
    monkeypatch.delenv("HSV_AERO_TABLE", raising=False)
    assert pk.tabled()
    on, off = pk.loads(x, tri, **kw), pk.loads(x, tri, table=False, **kw)
    monkeypatch.setenv("HSV_AERO_TABLE", "0")
    assert not pk.tabled()
    np.testing.assert_array_equal(pk.loads(x, tri, **kw).p_ratio, off.p_ratio)
    np.testing.assert_array_equal(pk.loads(x, tri, table=True, **kw).p_ratio, on.p_ratio)
    np.testing.assert_allclose(on.p_ratio, off.p_ratio, rtol=kernels.TABLE_BOUND)
    assert not np.array_equal(on.p_ratio, off.p_ratio)  # the table is used
    monkeypatch.setenv("HSV_AERO_TABLE", "yes")
    with pytest.raises(ValueError, match="HSV_AERO_TABLE"):
        pk.loads(x, tri, **kw)
