"""The per-panel work of :func:`.panel_aero.loads` as one compiled pass (numba, optional).

This module is the compiled twin of the numpy reference: :mod:`.panel_aero` (geometry,
inclination, piston velocity, force and moment sums), :mod:`.gas_dynamics` (the four-regime
shock-expansion solution of seed Table 2.1, (2.13)-(2.34)) and :mod:`.piston_theory` (the
unsteady correction (2.40)-(2.42), piston theory (2.38)). The same formulas, written per panel
(a scalar loop instead of gathered index sets), so results agree with numpy's to round-off,
``fastmath`` off. What depends on the freestream alone (theta_max, beta_max, nu(M1), nu_max,
the Newtonian Cp_max) comes in precomputed by the numpy code. Two roots are started from
tables instead of per-panel closed forms and bounds (issue 13: the two regimes were 70 % of
the body's kernel time): the weak-shock angle from a table of the call's freestream
(:func:`weak_table`, polished by the same Newton iteration), the inverse Prandtl-Meyer
function from one of gamma (:func:`nu_table`, the same Halley iteration and stop test); the
roots are the same to rounding (to their conditioning, and better than the closed form within
1e-6 of theta_max), at a third and a half of the cost per panel.

By default (``panel_kernels``: ``HSV_AERO_TABLE``, ``table=``) even those roots are not
solved per panel: at one freestream (M, gamma) the steady state (p2/p_inf, T2/T_inf, M2) is a
function of the inclination alone, so :func:`steady_table` tabulates it per freestream (768
exact panel states, some 0.1 ms, kept for the last few freestreams) in three pieces that end at
the regime boundaries, and a panel interpolates (quintic) in its regime's piece; the regime
tests stay the exact ones, the detached and separated states and the panels within a small
band of theta_max or theta_min are exact. Relative error on p, T, M2 below TABLE_BOUND = 1e-10
for 2 <= M <= 12, gamma 1.1-1.67 (measured at most 6.4e-11; exact outside those ranges);
the unsteady piston correction is applied per panel on top, as before. The IC3X body's loads:
200 -> 110 ns per panel on one thread (an oblique panel interpolates p, T, M2 directly; an
expansion panel tan(mu2), then M2, T and p = T^(g/(g-1)) exactly). With the table off the
kernel is the numpy reference's twin to round-off, as described above.

:func:`surface_loads` runs in parallel (``prange`` over chunks of panels) with results
independent of the number of threads: per-panel values are computed alone, the force and moment
sums are taken per fixed chunk of :data:`CHUNK` panels and the chunks' sums are added serially
in order. The passes around it (deformation, Phi^T F, stations, control surfaces, per-copy
resultants: 0.05-0.3 ms each) stay serial: one parallel launch per evaluation, since on a
loaded machine every launch waits for a sleeping thread to be scheduled (measured in the
aeroelastic doublet), and each parallel function costs seconds more to compile.

It imports nothing of the package (only numpy and numba): :mod:`.panel_kernels` loads it from a
per-user folder of fixed path so that numba's on-disk cache survives the FMU being unpacked to
a new temporary folder at every instantiation. Without numba this module is never imported.
"""
import math

import numba
import numpy as np

_JIT = dict(cache=True, fastmath=False, nogil=True)
_PARALLEL = dict(_JIT, parallel=True)
#: panels per partial sum in the parallel reductions: the chunks, so the order of every sum, are
#: fixed by the mesh alone; which thread runs a chunk does not matter, and the partial sums are
#: added serially in chunk order, so results are the same bits for any number of threads
CHUNK = 256
_HALF_PI = 0.5 * math.pi
_THIRD = 1.0 / 3.0
# the method and regime codes of panel_aero and gas_dynamics
NEWTONIAN, SHOCK_EXPANSION, PISTON = 0, 1, 2
DETACHED, OBLIQUE, EXPANSION, SEPARATED = 0, 1, 2, 3


@numba.njit(**_JIT)
def _piston_poly(x, g):
    """gamma [x + (gamma+1)/4 x^2 + (gamma+1)/12 x^3], (2.38) less 1 (third order)."""
    return g * (x * (1.0 + (g + 1.0) * x * (0.25 + x / 12.0)))


@numba.njit(**_JIT)
def _weak_sin2beta(m, theta, g, x_max):
    """sin^2 of the weak-shock wave angle, (2.23)-(2.27): the Viete root and two Newton
    polishing steps of ``gas_dynamics._weak_sin2beta_kernel``."""
    m2 = m * m
    st = math.sin(theta)
    s2 = st * st
    c2 = 1.0 - s2
    b = -((m2 + 2.0) / m2 + g * s2)
    c = (2.0 * m2 + 1.0) / (m2 * m2) + (0.25 * (g + 1.0) ** 2 + (g - 1.0) / m2) * s2
    d = -c2 / (m2 * m2)
    p = c - b * b / 3.0
    q = b * (2.0 * b * b - 9.0 * c) / 27.0 + d
    r = math.sqrt(max(-p / 3.0, 0.0))
    cos3phi = -0.5 * q / (r * r * r) if r > 0.0 else 1.0
    phi = math.acos(min(max(cos3phi, -1.0), 1.0)) / 3.0
    x = 2.0 * r * math.cos(phi - 2.0 * math.pi / 3.0) - b / 3.0
    lo = 1.0 / m2
    x = min(max(x, lo), x_max)
    tt = st / math.sqrt(c2)
    gp1 = g + 1.0
    for _ in range(2):
        w = math.sqrt((1.0 - x) / x)
        mx1 = m2 * x - 1.0
        f = 2.0 * w * mx1 - tt * (m2 * (gp1 - 2.0 * x) + 2.0)
        fp = 2.0 * m2 * (w + tt) - mx1 / (x * x * w)
        step = f / fp if fp > 0.0 else 0.0
        x = min(max(x - step, lo), x_max)
    return x


@numba.njit(**_JIT)
def _tan_mach_angle(nu, g, t, first):
    """t = tan(Mach angle) at Prandtl-Meyer angle ``nu`` (0 < nu < nu_max): the Halley
    iteration of ``gas_dynamics._inverse_nu_kernel`` from ``t`` (raised to its lower bound
    t_lo), its stop test per panel from iteration ``first`` (0-based) on."""
    k2 = (g + 1.0) / (g - 1.0)
    k = math.sqrt(k2)
    inv_k2m1 = 1.0 / (k2 - 1.0)
    t_lo = (_HALF_PI * (k - 1.0) - nu) * inv_k2m1
    t = max(t, t_lo)
    for it in range(12):
        t2 = t * t
        a = k2 * t2 + 1.0
        b = t2 + 1.0
        q = (k * math.atan2(1.0, k * t) - math.atan2(1.0, t) - nu) * inv_k2m1
        den = max(1.0 - q * t * (k2 * b + a), 0.5)
        step = q * a * b / den
        t = max(t + step, t_lo)
        if it >= first and not abs(step) > 1e-11 * t * b:
            break
    return t


@numba.njit(**_JIT)
def _tan_start(nu, g):
    """The start of ``gas_dynamics._inverse_nu_kernel``: cot of the Mach-angle bound (the
    tangent bound t_lo is applied by :func:`_tan_mach_angle`)."""
    k2 = (g + 1.0) / (g - 1.0)
    u_bound = min(np.cbrt(nu * (3.0 * k2 / (k2 - 1.0))), _HALF_PI)
    return math.cos(u_bound) / math.sin(u_bound)


@numba.njit(**_JIT)
def _inverse_nu(nu, g):
    """Mach number of Prandtl-Meyer angle ``nu``: the Halley iteration on tan(Mach angle) of
    ``gas_dynamics._inverse_nu_kernel``, per panel (its start, its stop test per panel)."""
    nu_max = _HALF_PI * (math.sqrt((g + 1.0) / (g - 1.0)) - 1.0)
    if nu <= 1e-30:
        return 1.0
    if nu >= nu_max:
        return math.inf
    t = _tan_mach_angle(nu, g, _tan_start(nu, g), 2)
    return math.sqrt(1.0 + t * t) / t


#: nodes of the per-gamma table of the inverse Prandtl-Meyer function (:func:`nu_table`):
#: with 2048 its cubic interpolation starts the Halley iteration close enough for one step
#: (two atan2) to pass its stop test for about nine panels in ten, two steps for the rest
#: (1024 nodes: two in three; measured for gamma 1.01-1.67 on nu uniform in [0, nu_max])
NU_NODES = 2048


@numba.njit(**_JIT)
def nu_table(g):
    """y = 1/(1 + tan(Mach angle)) at Prandtl-Meyer angles nu_j = z_j^3, z_j uniform on
    [0, nu_max^(1/3)] (:func:`_inverse_nu`'s converged iteration): y is smooth in z at both
    ends (tan(pi/2 - mu) grows like z from nu = 0, tan(mu) vanishes like nu_max - nu), 0 at
    nu = 0, 1 at nu_max. A function of gamma alone: built once per gamma (some 0.4 ms)."""
    tab = np.empty(NU_NODES)
    z_max = np.cbrt(_HALF_PI * (math.sqrt((g + 1.0) / (g - 1.0)) - 1.0))
    tab[0], tab[NU_NODES - 1] = 0.0, 1.0
    for j in range(1, NU_NODES - 1):
        nu = (z_max * (j / (NU_NODES - 1))) ** 3
        tab[j] = 1.0 / (1.0 + _tan_mach_angle(nu, g, _tan_start(nu, g), 2))
    return tab


@numba.njit(**_JIT)
def _inverse_nu_from_table(nu, g, nu_max, tab, inv_h):
    """:func:`_inverse_nu` started from the cubic of :func:`nu_table` at nu^(1/3) (``inv_h``:
    nodes per unit of it) instead of the bounds, stopped by the same test from the first step
    on: one Halley step (two atan2) for most panels instead of three or four, the same root to
    rounding (its error after the stop test is far below it, as before)."""
    if nu <= 1e-30:
        return 1.0
    if nu >= nu_max:
        return math.inf
    t = _tan_from_table(nu, g, tab, inv_h)
    return math.sqrt(1.0 + t * t) / t


@numba.njit(**_JIT)
def _tan_from_table(nu, g, tab, inv_h):
    """tan(Mach angle) of :func:`_inverse_nu_from_table` (0 < nu < nu_max)."""
    y = _cubic(tab, np.cbrt(nu) * inv_h)
    return _tan_mach_angle(nu, g, (1.0 - y) / y if y > 0.0 else _tan_start(nu, g), 0)


@numba.njit(**_JIT)
def _shock_state(m, x, g):
    """(p2/p1, T2/T1, M2) behind a shock with sin^2(beta) = x, (2.19)-(2.22)."""
    mn2 = m * m * x
    p21 = (2.0 * g * mn2 - (g - 1.0)) / (g + 1.0)
    r21 = (g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0)
    t21 = p21 / r21
    m2n2 = ((g - 1.0) * mn2 + 2.0) / (2.0 * g * mn2 - (g - 1.0))
    return p21, t21, math.sqrt(m2n2 + m * m * (1.0 - x) / t21)


#: nodes of the per-call table of the weak-shock root (:func:`weak_table`): its cubic starts
#: the Newton steps within 1e-6 relative at M 6 (1e-10 at M 1.5, 1e-4 at M 30), two steps
#: bring that to rounding, a third or fourth where the second was above 1e-9 (high Mach
#: numbers); 128 nodes cost some 15 us per call (tests/physics/test_panel_kernels_tables.py)
WEAK_NODES = 128


@numba.njit(**_JIT)
def weak_table(m, g, theta_max, x_max):
    """sin^2 of the weak-shock wave angle (:func:`_weak_sin2beta`) at WEAK_NODES inclinations
    theta_j = theta_max - u_j^2, u_j uniform on [0, sqrt(theta_max)]: in u the root is smooth
    up to theta_max (X_max - X grows like sqrt(theta_max - theta) there, so like u). The same
    freestream for every panel of a call: one table per call, some 30 us."""
    tab = np.empty(WEAK_NODES)
    u_max = math.sqrt(theta_max)
    tab[:] = x_max  # [0]: the double root at theta_max, where the closed form is least accurate
    if theta_max <= 0.0:  # M = 1: no attached shock, no panel asks
        return tab
    for j in range(1, WEAK_NODES):
        u = u_max * (j / (WEAK_NODES - 1))
        tab[j] = _weak_sin2beta(m, theta_max - u * u, g, x_max)
    return tab


@numba.njit(**_JIT)
def _cubic(tab, r):
    """The cubic through the four nodes of ``tab`` (unit spacing) around ``r`` (in node units),
    Lagrange's form."""
    j = min(max(int(r) - 1, 0), tab.shape[0] - 4)
    r -= j
    a, b, c = r - 1.0, r - 2.0, r - 3.0
    return 0.5 * (c * (r * b * tab[j + 1] - a * b * tab[j] * _THIRD)
                  - r * a * (c * tab[j + 2] - b * tab[j + 3] * _THIRD))


@numba.njit(**_JIT)
def _weak_from_table(m, s, th, g, theta_max, x_max, tab, inv_h):
    """sin^2 of the weak-shock wave angle at inclination ``th`` (``s`` = sin th): the cubic of
    :func:`weak_table` at u = sqrt(theta_max - th), then two Newton steps on F(X) of
    ``gas_dynamics._weak_sin2beta_kernel`` (the same function, root and clipping to [1/M^2,
    x_max]), each f / f' written as A v / B with v = sqrt(X (1 - X)), A = X f and B = X^2
    sqrt((1 - X)/X) f' (one division and one square root per step instead of three and one),
    kept inside the bracket of the root that the signs of f give (bisection where a step would
    leave it), and further steps while the last one was above 1e-9 relative (high Mach
    numbers; near theta_max, where the weak and strong roots merge and Newton converges only
    linearly). The closed form's acos, cos and sin are not needed per panel: 2-3 times cheaper;
    the root solves the theta-beta-M relation to rounding up to theta_max (the closed form with
    two Newton steps misses it by up to 0.2 rad within 1e-6 relative of theta_max) and equals
    the closed form's to its conditioning below that (tests/physics/test_panel_kernels_tables
    .py)."""
    m2 = m * m
    lo, hi = 1.0 / m2, x_max  # a bracket of the root: F < 0 at 1/M^2, F >= 0 at x_max
    x = min(max(_cubic(tab, math.sqrt(max(theta_max - th, 0.0)) * inv_h), lo), hi)
    tt = s / math.sqrt(1.0 - s * s)
    gp1 = g + 1.0
    for it in range(40):
        v = math.sqrt(x * (1.0 - x))
        mx1 = m2 * x - 1.0
        a = 2.0 * v * mx1 - x * tt * (m2 * (gp1 - 2.0 * x) + 2.0)
        b = 2.0 * m2 * x * ((1.0 - x) + tt * v) - mx1
        if a < 0.0:
            lo = x
        else:
            hi = x
        x_new = x - a * v / b if b > 0.0 else 0.5 * (lo + hi)  # b > 0 where f' > 0
        if not lo <= x_new <= hi:  # never off the bracket (at the double root near theta_max)
            x_new = 0.5 * (lo + hi)
        step = x_new - x
        x = x_new
        if it >= 1 and not abs(step) > 1e-9 * x:
            break
    return x


@numba.njit(**_JIT)
def _steady_panel(m, th, s, g, theta_max, beta_max, nu1, nu_max, theta_min, weak, inv_h,
                  nu_tab, nu_inv_h):
    """(p2/p_inf, T2/T_inf, M2, regime) of one panel at inclination ``th`` (``s`` = sin th),
    seed Table 2.1; ``weak``, ``inv_h``: :func:`weak_table` and its nodes per unit u;
    ``nu_tab``, ``nu_inv_h``: :func:`nu_table` and its nodes per unit nu^(1/3)."""
    if th < theta_min:
        return 0.0, 0.0, math.inf, SEPARATED
    if th > theta_max:  # (2.18), denominator pi/2 - theta_max (see gas_dynamics)
        b_de = beta_max + (th - theta_max) * (_HALF_PI - beta_max) / (_HALF_PI - theta_max)
        sb = math.sin(b_de)
        p, t, m2 = _shock_state(m, sb * sb, g)
        return p, t, m2, DETACHED
    if th > 0.0:
        sb = math.sin(beta_max)
        p, t, m2 = _shock_state(m, _weak_from_table(m, s, th, g, theta_max, sb * sb, weak,
                                                    inv_h), g)
        return p, t, m2, OBLIQUE
    m2 = _inverse_nu_from_table(min(nu1 - th, nu_max), g, nu_max, nu_tab, nu_inv_h)  # (2.31)
    t21 = (1.0 + 0.5 * (g - 1.0) * m * m) / (1.0 + 0.5 * (g - 1.0) * m2 * m2)  # (2.32)-(2.34)
    return t21 ** (g / (g - 1.0)), t21, m2, EXPANSION


#: nodes per piece of the per-call steady-state table (:func:`steady_table`): three pieces
#: (oblique near theta = 0, oblique up to theta_max, expansion) of quintic interpolation;
#: its measured error on p, T, M2 is below :data:`TABLE_BOUND` for M in [TABLE_M_MIN,
#: TABLE_M_MAX], gamma in [TABLE_G_MIN, TABLE_G_MAX] (tests/physics/test_panel_kernels_tables.py;
#: with 192 nodes 3.2e-10 at gamma 1.1, M 12, and 1.4e-10 at gamma 1.4, M 2: above it);
#: 3 x 256 exact panel states cost some 0.1 ms per freestream (panel_kernels keeps the last few)
TABLE_NODES = 256
#: the stated relative error bound of the table on p/p_inf, T/T_inf and M2 (what the tests
#: check; measured at most 6.4e-11, at gamma 1.1 and M 12; 8e-12 at gamma 1.4)
TABLE_BOUND = 1e-10
#: the freestream Mach numbers the table is used at (outside: the exact per-panel solution;
#: above, the oblique shock varies on a scale 1/M in theta near the Mach wave that 192 nodes
#: no longer resolve to the bound)
TABLE_M_MIN, TABLE_M_MAX = 2.0, 12.0
#: the ratios of specific heats the table is used at (outside: exact): nearer 1 the error grows
#: past the bound (measured at M 12: 1.2e-10 at gamma 1.05, 2.3e-10 at 1.01, the aero FMUs'
#: lowest accepted gamma)
TABLE_G_MIN, TABLE_G_MAX = 1.1, 1.67
#: expansion panels within this many radians of theta_min (the nu_max end, where M2 -> inf
#: and p -> 0) use the exact solution: there even the exact one is conditioned only to
#: eps nu_max / (theta - theta_min)
TABLE_EXP_BAND = 1e-3
#: oblique panels within this many radians of theta_max (the detachment: the weak and strong
#: roots merge, the exact Newton iteration converges only linearly and the root is
#: conditioned like (theta_max - theta)^(-1/2)) use the exact solution too
TABLE_DET_BAND = 1e-6


@numba.njit(**_JIT)
def _quintic_weights(n, r):
    """(first node j, Lagrange's weights w0..w5) of the quintic through the six nodes j..j+5
    of a piece of ``n`` unit-spaced nodes around ``r`` (in node units, 0 <= r <= n - 1)."""
    j = min(max(int(r) - 2, 0), n - 6)
    r -= j
    d0, d1, d2, d3, d4, d5 = r, r - 1.0, r - 2.0, r - 3.0, r - 4.0, r - 5.0
    a2 = d0 * d1  # w_k = (prod of d_l, l < k) (prod of d_l, l > k) / prod (k - l)
    a3 = a2 * d2
    a4 = a3 * d3
    b3 = d4 * d5
    b2 = d3 * b3
    b1 = d2 * b2
    return (j, -d1 * b1 * (1.0 / 120.0), d0 * b1 * (1.0 / 24.0), -a2 * b2 * (1.0 / 12.0),
            a3 * b3 * (1.0 / 12.0), -a4 * d5 * (1.0 / 24.0), a4 * d4 * (1.0 / 120.0))


@numba.njit(**_JIT)
def _quintic(tab, base, n, r):
    """The quintic of :func:`_quintic_weights` through tab[base + j .. base + j + 5]."""
    j, w0, w1, w2, w3, w4, w5 = _quintic_weights(n, r)
    k = base + j
    return (w0 * tab[k] + w1 * tab[k + 1] + w2 * tab[k + 2] + w3 * tab[k + 3]
            + w4 * tab[k + 4] + w5 * tab[k + 5])


@numba.njit(**_JIT)
def _quintic3(tab, base, n, r):
    """:func:`_quintic` of three interleaved tables, tab[base + 3 i + c], c = 0, 1, 2."""
    j, w0, w1, w2, w3, w4, w5 = _quintic_weights(n, r)
    k = base + 3 * j
    out0 = (w0 * tab[k] + w1 * tab[k + 3] + w2 * tab[k + 6] + w3 * tab[k + 9]
            + w4 * tab[k + 12] + w5 * tab[k + 15])
    out1 = (w0 * tab[k + 1] + w1 * tab[k + 4] + w2 * tab[k + 7] + w3 * tab[k + 10]
            + w4 * tab[k + 13] + w5 * tab[k + 16])
    out2 = (w0 * tab[k + 2] + w1 * tab[k + 5] + w2 * tab[k + 8] + w3 * tab[k + 11]
            + w4 * tab[k + 14] + w5 * tab[k + 17])
    return out0, out1, out2


@numba.njit(**_JIT)
def steady_table(m, g, upstream, weak, inv_h, nu_tab, nu_inv_h):
    """The steady panel state of one freestream (M, gamma) as tables of the inclination (what
    :func:`_steady_panel` computes per panel, seed Table 2.1: at one freestream a function of
    theta alone), so that a panel interpolates instead of solving the weak-shock relation
    (2.23)-(2.27) or inverting Prandtl-Meyer (2.31). Three pieces of TABLE_NODES uniform
    nodes, each ending at a regime boundary (no interpolation across one):

    * [0, a], a = min(theta_max/2, 3/M), uniform in theta: (p, T, M2) behind the weak shock
      (2.19)-(2.22) of X = sin^2(beta) (near the Mach wave X varies on a scale 1/M of theta);
    * [a, theta_max], uniform in u = sqrt(theta_max - theta): the same (smooth in u up to the
      detachment, where the weak and strong roots merge, X_max - X ~ u);
    * [theta_min, 0], uniform in theta: q = tan(mu2) / (theta - theta_min) (tan(mu2) vanishes
      like nu_max - nu = theta - theta_min; q is smooth and 1/(K^2 - 1) at theta_min).

    Node values are of the exact per-panel roots (:func:`_weak_from_table`,
    :func:`_tan_from_table`), the oblique pieces' three interleaved (tab[3 i + c]).
    The expansion piece starts at e = max(theta_min, -pi/2) (no panel is inclined below -pi/2;
    gamma near 1 has theta_min below it). Returns (tab, params): params = (use, the lowest
    tabled theta max(theta_min + TABLE_EXP_BAND, -pi/2), a, nodes per unit theta on [0, a],
    sqrt(theta_max - a), nodes per unit u, e, nodes per unit theta on [e, 0]); use = 0 (the
    table is not built) outside TABLE_M_MIN..TABLE_M_MAX or TABLE_G_MIN..TABLE_G_MAX."""
    n = TABLE_NODES
    tab = np.zeros(7 * n)
    par = np.zeros(8)
    if not (TABLE_M_MIN <= m <= TABLE_M_MAX and TABLE_G_MIN <= g <= TABLE_G_MAX):
        return tab, par
    theta_max, nu1, theta_min = upstream[0], upstream[2], upstream[4]
    sb = math.sin(upstream[1])
    x_max = sb * sb
    a = min(0.5 * theta_max, 3.0 / m)
    uc = math.sqrt(theta_max - a)
    e = max(theta_min, -_HALF_PI)
    par[0], par[1] = 1.0, max(theta_min + TABLE_EXP_BAND, -_HALF_PI)
    par[2], par[3] = a, (n - 1) / a
    par[4], par[5], par[6], par[7] = uc, (n - 1) / uc, e, (n - 1) / (-e)
    tab[0], tab[1], tab[2] = _shock_state(m, 1.0 / (m * m), g)  # the Mach wave
    tab[3 * n], tab[3 * n + 1], tab[3 * n + 2] = _shock_state(m, x_max, g)  # the detachment
    k2 = (g + 1.0) / (g - 1.0)
    # q at e: its limit 1/(K^2 - 1) at nu_max, or the exact root where theta_min < -pi/2
    tab[6 * n] = 1.0 / (k2 - 1.0) if e == theta_min else _tan_from_table(
        nu1 - e, g, nu_tab, nu_inv_h) / (e - theta_min)
    for j in range(1, n):
        f = j / (n - 1)
        th = a * f
        x = _weak_from_table(m, math.sin(th), th, g, theta_max, x_max, weak, inv_h)
        tab[3 * j], tab[3 * j + 1], tab[3 * j + 2] = _shock_state(m, x, g)
        th = theta_max - (uc * f) ** 2
        x = _weak_from_table(m, math.sin(th), th, g, theta_max, x_max, weak, inv_h)
        k = 3 * (n + j)
        tab[k], tab[k + 1], tab[k + 2] = _shock_state(m, x, g)
        th = e * (1.0 - f)
        d = th - theta_min
        tab[6 * n + j] = _tan_from_table(nu1 - th, g, nu_tab, nu_inv_h) / d
    return tab, par


@numba.njit(**_JIT)
def _in_table(th, upstream, par):
    """Whether :func:`steady_table` (``par``) gives the state at inclination ``th``: built, and
    theta_min + TABLE_EXP_BAND (or -pi/2) <= th <= theta_max - TABLE_DET_BAND."""
    return par[0] != 0.0 and par[1] <= th <= upstream[0] - TABLE_DET_BAND


@numba.njit(**_JIT)
def _table_state(m, th, g, upstream, steady, par):
    """(p2/p_inf, T2/T_inf, M2, regime) from :func:`steady_table` where :func:`_in_table`: the
    regime by the exact tests, the oblique state interpolated (quintic) in its piece, the
    expansion's tan(mu2) so, then M2 and (2.32)-(2.34) exactly."""
    theta_max, theta_min = upstream[0], upstream[4]
    n = TABLE_NODES
    if th > 0.0:
        if th < par[2]:
            p, t, m2 = _quintic3(steady, 0, n, th * par[3])
        else:
            p, t, m2 = _quintic3(steady, 3 * n, n, math.sqrt(theta_max - th) * par[5])
        return p, t, m2, OBLIQUE
    d = th - theta_min
    tn = _quintic(steady, 6 * n, n, (th - par[6]) * par[7]) * d
    m2 = math.sqrt(1.0 + tn * tn) / tn
    t21 = (1.0 + 0.5 * (g - 1.0) * m * m) / (1.0 + 0.5 * (g - 1.0) * m2 * m2)
    return t21 ** (g / (g - 1.0)), t21, m2, EXPANSION


@numba.njit(**_JIT)
def _steady_from_table(m, th, s, g, upstream, weak, inv_h, nu_tab, nu_inv_h, steady, par):
    """:func:`_steady_panel` from :func:`steady_table` (``steady``, ``par``) where it holds
    (:func:`_table_state`), the rest exact (detached: closed form; separated; panels within
    TABLE_EXP_BAND of theta_min or TABLE_DET_BAND of theta_max; no table at this Mach):
    what :func:`_panel_load` does. Relative error on p, T, M2 below TABLE_BOUND
    (tests/physics/test_panel_kernels_tables.py)."""
    if _in_table(th, upstream, par):
        return _table_state(m, th, g, upstream, steady, par)
    return _steady_panel(m, th, s, g, upstream[0], upstream[1], upstream[2], upstream[3],
                         upstream[4], weak, inv_h, nu_tab, nu_inv_h)


@numba.njit(inline="always", **_JIT)  # into the loop: a call would pass 19 arrays
def _panel_load(i, x, tri, vel, v_dir, inv_a, method, m, g, p_inf, upstream, weak, inv_h,
                nu_tab, nu_inv_h, steady, par, centroids, normals, areas, p_out, t_out, m_out,
                regime, f_out):
    """Panel ``i``: geometry, inclination, piston velocity, pressure and the panel force
    f = -(p - p_inf) A n, into the output arrays. ``upstream``: (theta_max, beta_max, nu1,
    nu_max, theta_min, Newtonian Cp_max); ``weak``, ``inv_h``: the call's :func:`weak_table`,
    ``nu_tab``, ``nu_inv_h``: :func:`nu_table` of ``g``; ``steady``, ``par``: the call's
    :func:`steady_table` (par[0] = 0: the exact state). Scalars only: no small arrays
    allocated per panel."""
    third = 1.0 / 3.0
    i0, i1, i2 = tri[i, 0], tri[i, 1], tri[i, 2]
    ax, ay, az = x[i0, 0], x[i0, 1], x[i0, 2]
    bx, by, bz = x[i1, 0] - ax, x[i1, 1] - ay, x[i1, 2] - az
    cx, cy, cz = x[i2, 0] - ax, x[i2, 1] - ay, x[i2, 2] - az
    n0 = by * cz - bz * cy
    n1 = bz * cx - bx * cz
    n2 = bx * cy - by * cx
    twice = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    n0, n1, n2 = n0 / twice, n1 / twice, n2 / twice
    area = 0.5 * twice
    s = min(max(n0 * v_dir[0] + n1 * v_dir[1] + n2 * v_dir[2], -1.0), 1.0)
    th = math.asin(s)
    w = ((vel[i0, 0] + vel[i1, 0] + vel[i2, 0]) * n0 + (vel[i0, 1] + vel[i1, 1] + vel[i2, 1])
         * n1 + (vel[i0, 2] + vel[i1, 2] + vel[i2, 2]) * n2) * third * inv_a
    if _in_table(th, upstream, par):  # :func:`_steady_from_table`, the exact call as it was
        p, t, m2, reg = _table_state(m, th, g, upstream, steady, par)
    else:
        p, t, m2, reg = _steady_panel(m, th, s, g, upstream[0], upstream[1], upstream[2],
                                      upstream[3], upstream[4], weak, inv_h, nu_tab, nu_inv_h)
    if method == SHOCK_EXPANSION:  # (2.40)-(2.42) on the local state
        if reg != SEPARATED:
            x2 = w / math.sqrt(t) if t > 0.0 else 0.0
            p = max(p + p * _piston_poly(x2, g), 0.0)
        regime[i] = reg
    elif method == NEWTONIAN:
        sn = math.sin(max(th, 0.0))
        p = 1.0 + 0.5 * g * m * m * (upstream[5] * sn * sn)
        regime[i] = -1
    else:  # (2.39): the normal velocity over a_inf is M sin(theta) plus the unsteady part
        p = max(1.0 + _piston_poly(m * s + w, g), 0.0)
        regime[i] = -1
    scale = -((p - 1.0) * p_inf * area)
    centroids[i, 0] = (ax + x[i1, 0] + x[i2, 0]) / 3.0
    centroids[i, 1] = (ay + x[i1, 1] + x[i2, 1]) / 3.0
    centroids[i, 2] = (az + x[i1, 2] + x[i2, 2]) / 3.0
    normals[i, 0], normals[i, 1], normals[i, 2] = n0, n1, n2
    areas[i] = area
    p_out[i], t_out[i], m_out[i] = p, t, m2
    f_out[i, 0], f_out[i, 1], f_out[i, 2] = scale * n0, scale * n1, scale * n2


@numba.njit(**_JIT)
def _add_resultant(out, f, centroids, ref, lo, hi):
    """out[0:3] += sum of f[lo:hi], out[3:6] += sum of (centroid - ref) x f, in panel order."""
    for i in range(lo, hi):
        f0, f1, f2 = f[i, 0], f[i, 1], f[i, 2]
        r0, r1, r2 = centroids[i, 0] - ref[0], centroids[i, 1] - ref[1], centroids[i, 2] - ref[2]
        out[0] += f0
        out[1] += f1
        out[2] += f2
        out[3] += r1 * f2 - r2 * f1
        out[4] += r2 * f0 - r0 * f2
        out[5] += r0 * f1 - r1 * f0


@numba.njit(**_PARALLEL)
def surface_loads(x, tri, vel, v_dir, inv_a, ref, method, m, g, p_inf, upstream, nu_tab,
                  steady, par, centroids, normals, areas, p_out, t_out, m_out, regime, f_out):
    """The panels in parallel (:func:`_panel_load`, results into the preallocated output
    arrays; ``nu_tab``: :func:`nu_table` of ``g``; ``steady``, ``par``: :func:`steady_table`
    of the freestream, or par[0] = 0 for the exact state; the weak-shock table is built here);
    returns the (force, moment about ``ref``) sums, taken per :data:`CHUNK` of panels
    and the chunks' sums added in order: the same bits for any number of threads."""
    n = tri.shape[0]
    n_chunks = (n + CHUNK - 1) // CHUNK
    partial = np.zeros((n_chunks, 6))
    theta_max, sb = upstream[0], math.sin(upstream[1])
    weak = weak_table(m, g, theta_max, sb * sb)
    inv_h = (WEAK_NODES - 1) / math.sqrt(theta_max) if theta_max > 0.0 else 0.0
    nu_inv_h = (NU_NODES - 1) / np.cbrt(upstream[3])
    for k in numba.prange(n_chunks):
        lo, hi = k * CHUNK, min((k + 1) * CHUNK, n)
        for i in range(lo, hi):
            _panel_load(i, x, tri, vel, v_dir, inv_a, method, m, g, p_inf, upstream, weak,
                        inv_h, nu_tab, nu_inv_h, steady, par, centroids, normals, areas, p_out,
                        t_out, m_out, regime, f_out)
        _add_resultant(partial[k], f_out, centroids, ref, lo, hi)
    total = np.zeros(6)
    for k in range(n_chunks):
        for j in range(6):
            total[j] += partial[k, j]
    return total[0:3].copy(), total[3:6].copy()


@numba.njit(**_JIT)
def deformation(x0, modes_t, eta, eta_dot, x, vel):
    """Per copy c the deformed vertices x = x0 + Phi eta and their rate Phi eta_dot, into
    ``x``, ``vel`` (N, V, 3) C-contiguous; ``modes_t`` (N, modes, 3V): mode k's shape as one
    row, so that the inner loop runs along the coordinates (vectorised). Each coordinate is its
    own sum over the modes in mode order, from 0, then x0 added: the bits of a sum per
    coordinate."""
    n_cp, n = x.shape[0], 3 * x.shape[1]
    n_m = eta.shape[1]
    for c in range(n_cp):
        xs, vs, base = x[c].reshape(n), vel[c].reshape(n), x0[c].reshape(n)
        xs[:] = 0.0
        vs[:] = 0.0
        for k in range(n_m):
            e, ed, row = eta[c, k], eta_dot[c, k], modes_t[c, k]
            for i in range(n):
                xs[i] += row[i] * e
                vs[i] += row[i] * ed
        for i in range(n):
            xs[i] = base[i] + xs[i]


@numba.njit(**_JIT)
def modal_forces(phi, f, out):
    """Per copy c the generalised forces Q = Phi_c^T F, ``phi`` (N, modes, 3T) the shapes at the
    panel centroids, ``f`` (N, T, 3) the panel forces, into ``out`` (N, modes): each a sum over
    the panels in panel order."""
    n_cp, n_t = f.shape[0], f.shape[1]
    n_m = phi.shape[1]
    for c in range(n_cp):
        acc = out[c]
        acc[:] = 0.0
        for i in range(n_t):  # the modes innermost: independent sums, not one long chain
            f0, f1, f2 = f[c, i, 0], f[c, i, 1], f[c, i, 2]
            for mode in range(n_m):
                acc[mode] += (phi[c, mode, 3 * i] * f0 + phi[c, mode, 3 * i + 1] * f1
                              + phi[c, mode, 3 * i + 2] * f2)


@numba.njit(**_JIT)  # some 20 us of work: less than waking the threads costs
def station_conditions(indptr, indices, weights, areas, p_ratio, t_ratio, mach, regime, p_inf,
                       t_inf, gas_constant, g, out):
    """panel_aero.station_conditions with the indicator's CSR arrays (``weights`` its data),
    into ``out`` (S, 4): each station's sums over its panels in the indicator's order (the
    order of scipy's product)."""
    rg = g * gas_constant
    for s in range(indptr.shape[0] - 1):
        q0 = q1 = q2 = q3 = a_sum = 0.0
        for j in range(indptr[s], indptr[s + 1]):
            i, w = indices[j], weights[j]
            a = areas[i]
            mi = mach[i]
            if regime[i] == SEPARATED or not math.isfinite(mi):
                mi = 0.0
            v = mi * math.sqrt(rg * max(t_ratio[i], 0.0) * t_inf)
            q0 += w * (p_ratio[i] * p_inf * a)
            q1 += w * (t_ratio[i] * t_inf * a)
            q2 += w * (mi * a)
            q3 += w * (v * a)
            a_sum += w * a
        out[s, 0], out[s, 1], out[s, 2], out[s, 3] = q0 / a_sum, q1 / a_sum, q2 / a_sum, \
            q3 / a_sum


# ---------------------------------------------------------------- around the panel loads
# The compiled twins of panel_kernels_surfaces.surface_motion and .resultants: the same
# formulas (Rodrigues' matrix, cross products, sums), one pass per copy and surface.

@numba.njit(**_JIT)
def _rotation(a, angle):
    """Rodrigues' matrix cos I + sin [a]x + (1 - cos) a a^T for the unit axis ``a``
    (panel_aero.rotation_matrix)."""
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    r = np.empty((3, 3))
    r[0, 0], r[0, 1], r[0, 2] = c + t * a[0] * a[0], -s * a[2] + t * a[0] * a[1], \
        s * a[1] + t * a[0] * a[2]
    r[1, 0], r[1, 1], r[1, 2] = s * a[2] + t * a[1] * a[0], c + t * a[1] * a[1], \
        -s * a[0] + t * a[1] * a[2]
    r[2, 0], r[2, 1], r[2, 2] = -s * a[1] + t * a[2] * a[0], s * a[0] + t * a[2] * a[1], \
        c + t * a[2] * a[2]
    return r


@numba.njit(**_JIT)
def _turn(v, r, o0, o1, o2):
    """``v`` (3,) turned by ``r`` about the point (o0, o1, o2), in place."""
    d0, d1, d2 = v[0] - o0, v[1] - o1, v[2] - o2
    v[0] = o0 + (d0 * r[0, 0] + d1 * r[0, 1] + d2 * r[0, 2])
    v[1] = o1 + (d0 * r[1, 0] + d1 * r[1, 1] + d2 * r[1, 2])
    v[2] = o2 + (d0 * r[2, 0] + d1 * r[2, 1] + d2 * r[2, 2])


@numba.njit(**_JIT)
def _add_rigid(v, u0, u1, u2, w0, w1, w2, l0, l1, l2):
    """v += u + w x l, in place."""
    v[0] += u0 + (w1 * l2 - w2 * l1)
    v[1] += u1 + (w2 * l0 - w0 * l2)
    v[2] += u2 + (w0 * l1 - w1 * l0)


@numba.njit(**_JIT)
def surface_motion(x, vel, vert_idx, vert_ptr, hinge_p, hinge_a, delta, delta_dot, has_root,
                   mount, det, root_p, q, q_dot, omega, ref):
    """panel_kernels_surfaces.surface_motion on ``x``, ``vel`` (N, V, 3) in place; surface k's
    vertices ``vert_idx[vert_ptr[k]:vert_ptr[k + 1]]``; without ``has_root`` the root arrays
    are ignored."""
    n_cp, n_v = x.shape[0], x.shape[1]
    n_s = vert_ptr.shape[0] - 1
    for c in range(n_cp):
        for k in range(n_s):
            r = _rotation(hinge_a[c, k], delta[c, k])
            p0, p1, p2 = hinge_p[c, k, 0], hinge_p[c, k, 1], hinge_p[c, k, 2]
            for j in range(vert_ptr[k], vert_ptr[k + 1]):
                _turn(x[c, vert_idx[j]], r, p0, p1, p2)
                _turn(vel[c, vert_idx[j]], r, 0.0, 0.0, 0.0)
        if has_root:
            a = mount[c]
            u, th, ud, thd = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
            for i in range(3):
                u[i] = a[i, 0] * q[c, 0] + a[i, 1] * q[c, 1] + a[i, 2] * q[c, 2]
                th[i] = det * (a[i, 0] * q[c, 3] + a[i, 1] * q[c, 4] + a[i, 2] * q[c, 5])
                ud[i] = a[i, 0] * q_dot[c, 0] + a[i, 1] * q_dot[c, 1] + a[i, 2] * q_dot[c, 2]
                thd[i] = det * (a[i, 0] * q_dot[c, 3] + a[i, 1] * q_dot[c, 4]
                                + a[i, 2] * q_dot[c, 5])
            for v in range(n_v):  # the lever from the deflected, not yet translated vertex
                l0 = x[c, v, 0] - root_p[c, 0]
                l1 = x[c, v, 1] - root_p[c, 1]
                l2 = x[c, v, 2] - root_p[c, 2]
                _add_rigid(x[c, v], u[0], u[1], u[2], th[0], th[1], th[2], l0, l1, l2)
                _add_rigid(vel[c, v], ud[0], ud[1], ud[2], thd[0], thd[1], thd[2], l0, l1, l2)
        for v in range(n_v):
            _add_rigid(vel[c, v], 0.0, 0.0, 0.0, omega[0], omega[1], omega[2],
                       x[c, v, 0] - ref[0], x[c, v, 1] - ref[1], x[c, v, 2] - ref[2])
        for k in range(n_s):
            w0, w1, w2 = (delta_dot[c, k] * hinge_a[c, k, 0], delta_dot[c, k] * hinge_a[c, k, 1],
                          delta_dot[c, k] * hinge_a[c, k, 2])
            for j in range(vert_ptr[k], vert_ptr[k + 1]):
                v = vert_idx[j]
                _add_rigid(vel[c, v], 0.0, 0.0, 0.0, w0, w1, w2, x[c, v, 0] - hinge_p[c, k, 0],
                           x[c, v, 1] - hinge_p[c, k, 1], x[c, v, 2] - hinge_p[c, k, 2])


@numba.njit(**_JIT)
def _moment_sum(out, f, centroids, c, o0, o1, o2):
    """out += sum over the panels of copy c of (centroid - o) x f."""
    m0 = m1 = m2 = 0.0
    for i in range(f.shape[1]):
        r0, r1, r2 = centroids[c, i, 0] - o0, centroids[c, i, 1] - o1, centroids[c, i, 2] - o2
        m0 += r1 * f[c, i, 2] - r2 * f[c, i, 1]
        m1 += r2 * f[c, i, 0] - r0 * f[c, i, 2]
        m2 += r0 * f[c, i, 1] - r1 * f[c, i, 0]
    out[0] += m0
    out[1] += m1
    out[2] += m2


@numba.njit(**_JIT)
def resultants(f, centroids, panel_idx, panel_ptr, hinge_p, hinge_a, delta, has_root, root_p,
               ref, force, moment, root_moment, hinge, turned):
    """panel_kernels_surfaces.resultants into the preallocated ``force``, ``moment``,
    ``root_moment`` (N, 3), ``hinge`` (N, S) and ``turned`` (N, T, 3)."""
    n_cp, n_t = f.shape[0], f.shape[1]
    n_s = panel_ptr.shape[0] - 1
    for c in range(n_cp):
        f0 = f1 = f2 = 0.0
        for i in range(n_t):
            f0 += f[c, i, 0]
            f1 += f[c, i, 1]
            f2 += f[c, i, 2]
            turned[c, i, 0], turned[c, i, 1], turned[c, i, 2] = f[c, i, 0], f[c, i, 1], f[c, i, 2]
        force[c, 0], force[c, 1], force[c, 2] = f0, f1, f2
        moment[c, :] = 0.0
        _moment_sum(moment[c], f, centroids, c, ref[0], ref[1], ref[2])
        root_moment[c, :] = 0.0
        if has_root:
            _moment_sum(root_moment[c], f, centroids, c, root_p[c, 0], root_p[c, 1],
                        root_p[c, 2])
        for k in range(n_s):
            r = _rotation(hinge_a[c, k], -delta[c, k])
            h0, h1, h2 = hinge_p[c, k, 0], hinge_p[c, k, 1], hinge_p[c, k, 2]
            m0 = m1 = m2 = 0.0
            for j in range(panel_ptr[k], panel_ptr[k + 1]):
                i = panel_idx[j]
                r0, r1, r2 = centroids[c, i, 0] - h0, centroids[c, i, 1] - h1, \
                    centroids[c, i, 2] - h2
                m0 += r1 * f[c, i, 2] - r2 * f[c, i, 1]
                m1 += r2 * f[c, i, 0] - r0 * f[c, i, 2]
                m2 += r0 * f[c, i, 1] - r1 * f[c, i, 0]
                _turn(turned[c, i], r, 0.0, 0.0, 0.0)
            hinge[c, k] = m0 * hinge_a[c, k, 0] + m1 * hinge_a[c, k, 1] + m2 * hinge_a[c, k, 2]
