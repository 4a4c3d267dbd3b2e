"""Integrated panel loads of :mod:`fmus.physics.panel_aero` on closed meshes (seed 2.4, 6.2.2).

Physics level (no FMU).  What is checked, and against what:

* 2-D wedge and thin flat plate (closed meshes built here): the integrated force against the
  analytical oblique-shock / Prandtl-Meyer result, computed independently of
  :mod:`fmus.physics.gas_dynamics` (weak wave angle by bracketed root finding on the theta-beta-M
  relation, inverse Prandtl-Meyer by root finding) and cross-checked against pygasflow.
* Sharp cone at zero incidence: the tangent-wedge shock-expansion surface pressure against the
  Taylor-Maccoll solution of pygasflow (``conical_shockwave_solver``); the over-prediction is
  reported and bounded (the seed, 6.2.2.1, notes SEP over-predicts on conical noses).
* IC3X (``builders.geometry.ic3x_mesh``): convergence under refinement with the observed rate,
  symmetry at zero incidence, moment transfer between reference points, a deflected fin
  (direction, amount), and the rigid cruise trim on a coarse mesh (values printed, not asserted
  against the seed; the full comparison is ``tests/benchmarks/ic3x_polars.py``).

Every tolerance is stated where it is used, with the reason.  "Round-off bound" below means
``N eps sum_i |f_i|`` (``N`` panels, ``f_i`` the panel forces, or ``|r_i| |f_i|`` for moments): a
rigorous worst-case bound of the error of summing ``N`` rounded terms, pessimistic by about
``sqrt(N)``.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from hsv_cosim.builders.geometry import PanelMesh, ic3x_mesh
from hsv_cosim.fmus.physics import gas_dynamics as gd
from hsv_cosim.fmus.physics import panel_aero as pa
from tests.benchmarks.ic3x_polars import (PITCH_SIGNS, RESERVE, SEED_TRIM, deflect_fins,
                                          fin_vertex_sets, polars, seed_fit_reading_r, trim)

EPS = np.finfo(float).eps
GAMMA = 1.4


# =============================================================================== references
# Independent of fmus.physics.gas_dynamics: bracketed root finding instead of its closed-form
# cubic and Halley inverse; same textbook relations (NACA Report 1135).
def _tan_theta(mach, beta, g=GAMMA):
    m2s2 = (mach * math.sin(beta)) ** 2
    return 2.0 / math.tan(beta) * (m2s2 - 1.0) / (mach * mach * (g + math.cos(2.0 * beta)) + 2.0)


def weak_wave_angle(mach, theta, g=GAMMA):
    """Weak-shock wave angle: the root of tan(theta(beta)) = tan(theta) between the Mach angle
    and the wave angle of maximum deflection (found by bounded minimisation)."""
    mu = math.asin(1.0 / mach)
    b_max = minimize_scalar(lambda b: -_tan_theta(mach, b, g), bounds=(mu, 0.5 * math.pi),
                            method="bounded", options={"xatol": 1e-12}).x
    assert _tan_theta(mach, b_max, g) > math.tan(theta), "detached: not a valid reference point"
    return brentq(lambda b: _tan_theta(mach, b, g) - math.tan(theta), mu, b_max,
                  xtol=1e-16, rtol=4 * EPS, maxiter=200)


def oblique_p_ratio(mach, theta, g=GAMMA):
    mn2 = (mach * math.sin(weak_wave_angle(mach, theta, g))) ** 2
    return (2.0 * g * mn2 - (g - 1.0)) / (g + 1.0)


def nu(mach, g=GAMMA):
    k = math.sqrt((g + 1.0) / (g - 1.0))
    s = math.sqrt(mach * mach - 1.0)
    return k * math.atan(s / k) - math.atan(s)


NU_MAX = 0.5 * math.pi * (math.sqrt((GAMMA + 1.0) / (GAMMA - 1.0)) - 1.0)


def expansion_p_ratio(mach, theta, g=GAMMA):
    """Prandtl-Meyer expansion by -theta >= 0; 0 beyond the vacuum limit (the separated regime
    the seed assumes, p = 0)."""
    target = nu(mach, g) - theta
    if target >= NU_MAX:
        return 0.0
    m2 = brentq(lambda m: nu(m, g) - target, mach, 1e4, xtol=1e-14, rtol=4 * EPS, maxiter=200)
    return ((1.0 + 0.5 * (g - 1.0) * mach ** 2) / (1.0 + 0.5 * (g - 1.0) * m2 ** 2)) ** (g / (g - 1.0))


def surface_p_ratio(mach, theta):
    return oblique_p_ratio(mach, theta) if theta > 0 else expansion_p_ratio(mach, theta)


def normal_shock_p_ratio(mach, g=GAMMA):
    return (2.0 * g * mach * mach - (g - 1.0)) / (g + 1.0)


# =============================================================================== test meshes
def _orient_and_check(vertices, triangles, name):
    """Flip to outward orientation (positive divergence-theorem volume) and require a closed,
    consistently oriented mesh."""
    mesh = PanelMesh(vertices, triangles, {"all": np.arange(len(triangles))}, name=name)
    if mesh.volume() < 0:
        mesh = PanelMesh(vertices, triangles[:, ::-1], {"all": np.arange(len(triangles))}, name=name)
    mesh.check_closed()
    assert mesh.volume() > 0
    return mesh


def extruded_prism(section_xz, span, n_per_side=3, n_span=2):
    """Closed prism: convex polygon ``section_xz`` (corners in the x-z plane) extruded over
    y in [-span/2, span/2]; every side subdivided into ``n_per_side`` panels, the span into
    ``n_span``; end caps fanned from the section centroid (the caps then lie exactly in the
    planes y = +-span/2, so their normals are exactly +-y)."""
    corners = np.asarray(section_xz, dtype=float)
    ring = []
    for i in range(len(corners)):
        a, b = corners[i], corners[(i + 1) % len(corners)]
        for k in range(n_per_side):
            ring.append(a + (b - a) * k / n_per_side)
    ring = np.array(ring)
    nr = len(ring)
    ys = np.linspace(-0.5 * span, 0.5 * span, n_span + 1)
    verts = [np.array([p[0], y, p[1]]) for y in ys for p in ring]
    centre = corners.mean(axis=0)
    verts += [np.array([centre[0], ys[0], centre[1]]), np.array([centre[0], ys[-1], centre[1]])]
    c0, c1 = len(verts) - 2, len(verts) - 1
    tris = []
    for j in range(n_span):
        for i in range(nr):
            a, b = j * nr + i, j * nr + (i + 1) % nr
            c, d = a + nr, b + nr
            tris += [(a, b, d), (a, d, c)]
    for i in range(nr):
        tris.append((c0, (i + 1) % nr, i))
        tris.append((c1, n_span * nr + i, n_span * nr + (i + 1) % nr))
    return _orient_and_check(np.array(verts), np.array(tris), "prism")


def wedge_mesh(delta, chord=1.0, span=0.7):
    """Wedge of half-angle ``delta``: apex edge along y at the origin, base at x = -chord."""
    h = chord * math.tan(delta)
    return extruded_prism([(0.0, 0.0), (-chord, h), (-chord, -h)], span, n_per_side=4, n_span=3)


def plate_mesh(chord, span, thickness):
    """Flat plate: a closed box of ``thickness`` (the thin edges) between x = -chord and 0."""
    t = 0.5 * thickness
    return extruded_prism([(0.0, -t), (0.0, t), (-chord, t), (-chord, -t)], span,
                          n_per_side=3, n_span=2)


def cone_mesh(half_angle, length=1.0, n_phi=96, n_rings=5):
    """Sharp cone, apex at the origin, axis along -x, closed by a flat base at x = -length.

    Ring vertices sit at radius ``x tan(half_angle) / cos(pi / n_phi)``: every facet then
    contains a generator of the true cone along its midline and is the tangent plane there, so
    every facet's inclination at zero incidence is exactly ``half_angle`` (a faceted cone with
    its vertices on the true cone would be inclined by atan(tan(half_angle) cos(pi/n_phi)))."""
    phi = 2.0 * math.pi * np.arange(n_phi) / n_phi
    rho = math.tan(half_angle) / math.cos(math.pi / n_phi)
    s = np.linspace(0.0, length, n_rings + 1)[1:]
    verts = [np.zeros(3)]
    for si in s:
        verts += [np.array([-si, si * rho * math.cos(p), si * rho * math.sin(p)]) for p in phi]
    verts.append(np.array([-length, 0.0, 0.0]))
    ctr = len(verts) - 1
    tris = [(0, 1 + k, 1 + (k + 1) % n_phi) for k in range(n_phi)]
    for j in range(n_rings - 1):
        for k in range(n_phi):
            a, b = 1 + j * n_phi + k, 1 + j * n_phi + (k + 1) % n_phi
            tris += [(a, a + n_phi, b + n_phi), (a, b + n_phi, b)]
    last = 1 + (n_rings - 1) * n_phi
    tris += [(ctr, last + (k + 1) % n_phi, last + k) for k in range(n_phi)]
    return _orient_and_check(np.array(verts), np.array(tris), "cone")


def roundoff_bound(panel_forces, arms=None):
    """N eps sum|f_i| (or sum |r_i| |f_i|): worst-case rounding of the panel sums."""
    mag = np.linalg.norm(panel_forces, axis=1)
    if arms is not None:
        mag = mag * np.linalg.norm(arms, axis=1)
    return len(mag) * EPS * mag.sum()


# =============================================================================== references check
@pytest.mark.parametrize("mach", [3.0, 6.0])
def test_reference_against_pygasflow(mach):
    """The independent reference here agrees with pygasflow (its closed-form cubic for the wave
    angle, Hartley et al. 1991; its Prandtl-Meyer inverse). Tolerance 1e-10 relative: pygasflow
    works in degrees and inverts Prandtl-Meyer with a root-finder tolerance, not to the last
    bit (observed 1.8e-12)."""
    oblique_shockwave_solver = pytest.importorskip("pygasflow.solvers").oblique_shockwave_solver
    pgf_isen = pytest.importorskip("pygasflow.isentropic")
    m_from_prandtl_meyer_angle, pressure_ratio = pgf_isen.m_from_prandtl_meyer_angle, pgf_isen.pressure_ratio
    for deg in (2.0, 5.0, 10.0, 15.0, 23.0):
        ref = oblique_shockwave_solver("mu", mach, "theta", deg, to_dict=True)
        assert oblique_p_ratio(mach, math.radians(deg)) == pytest.approx(float(ref["pr"]), rel=1e-10)
        m2 = float(m_from_prandtl_meyer_angle(math.degrees(nu(mach)) + deg))
        p_pg = float(pressure_ratio(m2)) / float(pressure_ratio(mach))
        assert expansion_p_ratio(mach, -math.radians(deg)) == pytest.approx(p_pg, rel=1e-10)


# =============================================================================== wedge
@pytest.mark.parametrize("mach", [3.0, 6.0])
@pytest.mark.parametrize("delta_deg", [5.0, 10.0, 15.0])
@pytest.mark.parametrize("alpha_deg", [0.0, 3.0, 8.0])
def test_wedge_force_equals_oblique_shock_result(mach, delta_deg, alpha_deg):
    """Closed wedge (prism, end caps): force = sum over faces of (p - p_inf) A n with the
    lower face at delta + alpha, the upper at delta - alpha (oblique shock, or Prandtl-Meyer when
    negative), the base at -(90 deg - alpha) (separated at these Mach numbers: p = 0), the end
    caps at 0 (p = p_inf).

    Tolerance: 2e-13 of sum |(p - p_inf) A| over the faces.  The reference and the model both
    reach the panel pressure to a few ulp (root finding to 4 eps here, a Newton-polished cubic
    there); normals and areas are exact to ~1 ulp; ~100 panels are summed.  Observed: 1.1e-15.
    """
    d, a = math.radians(delta_deg), math.radians(alpha_deg)
    chord, span, p_inf = 1.0, 0.7, 2.5e3
    mesh = wedge_mesh(d, chord, span)
    ld = pa.loads(mesh.vertices, mesh.triangles, mach=mach, p_inf=p_inf, alpha=a, beta=0.0)

    face_area = span * chord / math.cos(d)
    base_area = 2.0 * span * chord * math.tan(d)
    theta_base = -(0.5 * math.pi - a)
    faces = [  # (p/p_inf, area, outward normal)
        (surface_p_ratio(mach, d + a), face_area, np.array([math.sin(d), 0.0, math.cos(d)])),
        (surface_p_ratio(mach, d - a), face_area, np.array([math.sin(d), 0.0, -math.cos(d)])),
        (expansion_p_ratio(mach, theta_base), base_area, np.array([-1.0, 0.0, 0.0])),
    ]
    expected = -sum((p - 1.0) * p_inf * area * n for p, area, n in faces)
    scale = sum(abs(p - 1.0) * p_inf * area for p, area, _ in faces)
    # the model puts the base in the separated regime, as the independent criterion says
    assert nu(mach) - theta_base > NU_MAX
    geo = pa.triangle_geometry(mesh.vertices, mesh.triangles)
    base = geo.normals[:, 0] < -0.5
    assert np.all(ld.regime[base] == gd.SEPARATED) and np.all(ld.p_ratio[base] == 0.0)
    np.testing.assert_allclose(ld.force, expected, rtol=0, atol=2e-13 * scale)
    # nothing out of the plane of symmetry, and the closed-form drag at zero incidence:
    # F_x = -2 b c tan(delta) p_wedge (the base at p = 0 cancels the p_inf of the faces)
    assert abs(ld.force[1]) <= 2e-13 * scale
    if alpha_deg == 0.0:
        p_w = oblique_p_ratio(mach, d) * p_inf
        assert ld.force[0] == pytest.approx(-2.0 * span * chord * math.tan(d) * p_w, rel=2e-13)
        assert abs(ld.force[2]) <= 2e-13 * scale


# =============================================================================== flat plate
@pytest.mark.parametrize("mach", [3.0, 6.0])
@pytest.mark.parametrize("alpha_deg", [2.0, 4.0, 6.0, 8.0, 10.0])
def test_flat_plate_lift_and_drag(mach, alpha_deg):
    """Thin closed plate: lift and drag equal the shock-expansion flat-plate result,
    N = (p_windward - p_leeward) c b, L = N cos(alpha), D = N sin(alpha), with the windward
    pressure from the weak oblique shock at alpha and the leeward from the Prandtl-Meyer
    expansion by alpha.

    Tolerance: the thin edges (thickness t = 1e-10 c) are not in the flat-plate result.  Their
    pressure lies between 0 and the normal-shock value (the detached-shock regime interpolates the
    wave angle up to 90 deg), so they change L and D by at most (p_ns/p_inf + 1) p_inf 2 t b
    (leading and trailing edge; the end caps are exactly at theta = 0).  On top, 1e-12 relative
    for rounding.
    """
    a = math.radians(alpha_deg)
    chord, span, t, p_inf = 1.0, 2.0, 1e-10, 1.0e4
    mesh = plate_mesh(chord, span, t)
    ld = pa.loads(mesh.vertices, mesh.triangles, mach=mach, p_inf=p_inf, alpha=a, beta=0.0)
    fw = pa.wind_axes(a, 0.0) @ ld.force
    lift, drag = -fw[2], -fw[0]

    p_w, p_l = oblique_p_ratio(mach, a), expansion_p_ratio(mach, -a)
    normal = (p_w - p_l) * p_inf * chord * span
    edge_bound = (normal_shock_p_ratio(mach) + 1.0) * p_inf * 2.0 * t * span
    assert lift == pytest.approx(normal * math.cos(a), rel=1e-12, abs=edge_bound)
    assert drag == pytest.approx(normal * math.sin(a), rel=1e-12, abs=edge_bound)
    assert abs(fw[1]) <= 1e-12 * normal
    # the faces are in the regimes the flat-plate result assumes
    geo = pa.triangle_geometry(mesh.vertices, mesh.triangles)
    assert np.all(ld.regime[geo.normals[:, 2] > 0.5] == gd.OBLIQUE)
    assert np.all(ld.regime[geo.normals[:, 2] < -0.5] == gd.EXPANSION)


# =============================================================================== cone
CONE_MACHS = (4.0, 5.0, 6.0, 8.0, 10.0)
CONE_ANGLES = (10.0, 12.5, 15.0, 17.5, 20.0)


def test_cone_tangent_wedge_against_taylor_maccoll(capsys):
    """Sharp cone at zero incidence, Mach 4-10, half-angles 10-20 deg: the tangent-wedge
    shock-expansion panel pressure against the Taylor-Maccoll cone pressure of pygasflow.

    Exact parts (round-off): every facet is at the cone angle (to 1e-14 rad), carries the
    oblique-shock pressure of that angle, and the base is separated, so the axial force is
    -p_SE A_base to round-off (2e-13 relative; ~500 panels, pressures to a few ulp).

    Reported: e_p = p_SE/p_TM - 1 and e_Cp = Cp_SE/Cp_TM - 1.  Asserted: SE over-predicts
    everywhere (the missing 3-D relief of conical flow, seed 6.2.2.1), with e_p < 0.35 and
    0.15 < e_Cp < 0.75 on this domain (measured: e_p 0.19-0.33, e_Cp 0.20-0.69).  Why these
    bounds: in hypersonic small-disturbance theory both Cp/theta^2 depend on K = M theta; as
    K -> inf the wedge gives gamma + 1 = 2.4 and the cone 2 (gamma+1)(gamma+7)/(gamma+3)^2 =
    2.08, a 15 % over-prediction of Cp that is the lower limit; the over-prediction grows as K
    falls (K = M sin(theta) >= 0.69 here; it diverges in the linear limit K -> 0, where the
    wedge Cp ~ theta and the cone Cp ~ theta^2 ln(1/theta)).  pygasflow integrates
    Taylor-Maccoll with rtol 1e-8 and brackets the shock angle; its error is orders below these.
    """
    conical_shockwave_solver = pytest.importorskip("pygasflow.solvers").conical_shockwave_solver
    rows = []
    for deg in CONE_ANGLES:
        th = math.radians(deg)
        mesh = cone_mesh(th)
        geo = pa.triangle_geometry(mesh.vertices, mesh.triangles)
        conical = geo.normals[:, 0] > 0.0
        base = ~conical
        a_base = geo.areas[base].sum()
        for mach in CONE_MACHS:
            ld = pa.loads(mesh.vertices, mesh.triangles, mach=mach, p_inf=1.0, alpha=0.0, beta=0.0)
            theta = pa.inclination(geo.normals, np.array([1.0, 0.0, 0.0]))
            np.testing.assert_allclose(theta[conical], th, rtol=0, atol=1e-14)
            p_se = oblique_p_ratio(mach, th)
            np.testing.assert_allclose(ld.p_ratio[conical], p_se, rtol=1e-13)
            assert np.all(ld.regime[base] == gd.SEPARATED)
            assert ld.force[0] == pytest.approx(-p_se * a_base, rel=2e-13)
            assert np.abs(ld.force[1:]).max() <= 2e-13 * p_se * a_base
            p_tm = float(conical_shockwave_solver(mach, "theta_c", deg, to_dict=True)["pc_pu"])
            e_p = p_se / p_tm - 1.0
            e_cp = (p_se - 1.0) / (p_tm - 1.0) - 1.0
            rows.append((mach, deg, mach * math.sin(th), p_se, p_tm, e_p, e_cp))
    with capsys.disabled():
        print("\ncone, tangent-wedge shock-expansion vs Taylor-Maccoll (pygasflow)")
        print("   M  theta_c   K     p_SE/p    p_TM/p    e_p     e_Cp")
        for r in rows:
            print(f"{r[0]:5.1f} {r[1]:6.1f} {r[2]:5.2f} {r[3]:9.4f} {r[4]:9.4f} {r[5]:7.4f} {r[6]:7.4f}")
    e_p = np.array([r[5] for r in rows])
    e_cp = np.array([r[6] for r in rows])
    assert np.all(e_p > 0.0) and e_p.max() < 0.35
    assert e_cp.min() > 0.15 and e_cp.max() < 0.75
    # the over-prediction falls as the similarity parameter K grows (the trend of the theory)
    k = np.array([r[2] for r in rows])
    order = np.argsort(k)
    assert np.corrcoef(k[order], e_cp[order])[0, 1] < -0.8


# =============================================================================== IC3X
LEVELS = (2000, 5000, 20000, 80000)


@pytest.fixture(scope="module")
def meshes():
    return {n: ic3x_mesh(n) for n in LEVELS}


def _observed_order(h, q):
    """p with (q1 - q0)/(q2 - q1) = (h1^p - h0^p)/(h2^p - h1^p), the model q = q* + C h^p on
    three levels with arbitrary spacing ratios."""
    r = (q[1] - q[0]) / (q[2] - q[1])
    return brentq(lambda p: (h[1] ** p - h[0] ** p) / (h[2] ** p - h[1] ** p) - r, 0.1, 8.0)


def test_ic3x_forces_converge_under_refinement(meshes, capsys):
    """Axial force, normal force and pitching moment (about the nose) at Mach 6.5, alpha 4 deg,
    on 2k, 5k, 20k and 80k panels.

    The leading error is the faceting of the body of revolution: the inscribed facets of a ring
    of n_theta panels are inclined by ~(pi/n_theta)^2/2 less than the surface (relative), so
    the error should fall as n_theta^-2 (the fins are flat faces and converge far faster).  The
    mesh planner does not keep the panel aspect ratio fixed between levels, so n_theta^2 is not
    proportional to the panel count N, and the order measured in N^-1/2 is irregular; the order
    is asserted in h = 1/n_theta: within [1.8, 2.2] for both triples of levels (measured
    1.96-2.01; +-0.2 allows the meridional spacing, which is refined at a different rate, its
    share of the error).  The differences between levels must fall monotonically.
    """
    mach, alpha = 6.5, math.radians(4.0)
    rows = []
    for n in LEVELS:
        m = meshes[n]
        ld = pa.loads(m.vertices, m.triangles, mach=mach, p_inf=1.0, alpha=alpha, beta=0.0)
        rows.append((m.reference["grid"]["n_theta"], m.n_triangles, ld.force[0], ld.force[2],
                     ld.moment[1]))
    rows = np.array(rows)
    h_theta, h_n = 1.0 / rows[:, 0], rows[:, 1] ** -0.5
    out = []
    for col, name in ((2, "F_x"), (3, "F_z"), (4, "M_y")):
        q = rows[:, col]
        d = np.abs(np.diff(q))
        assert np.all(d[1:] < d[:-1]), (name, d)
        p_theta = [_observed_order(h_theta[i:i + 3], q[i:i + 3]) for i in range(2)]
        p_n = [_observed_order(h_n[i:i + 3], q[i:i + 3]) for i in range(2)]
        p = p_theta[-1]
        q_star = q[-1] + (q[-1] - q[-2]) / ((h_theta[-2] / h_theta[-1]) ** p - 1.0)
        out.append((name, q, p_theta, p_n, q_star, abs(q[-1] / q_star - 1.0)))
        for pt in p_theta:
            assert 1.8 <= pt <= 2.2, (name, p_theta)
    with capsys.disabled():
        print("\nIC3X refinement, Mach 6.5, alpha 4 deg, shock-expansion, p_inf = 1 (N, N m per Pa)")
        print("levels: n_theta " + str(rows[:, 0].astype(int).tolist()) + ", panels "
              + str(rows[:, 1].astype(int).tolist()))
        for name, q, pt, pn, qs, e in out:
            print(f"{name}: {np.array2string(q, precision=6)}  order in 1/n_theta "
                  f"{pt[0]:.3f}, {pt[1]:.3f}; in N^-1/2 {pn[0]:.3f}, {pn[1]:.3f}; "
                  f"Richardson {qs:.6f}, 80k error {e:.1e}")


@pytest.mark.parametrize("n", [5000, 80000])
def test_ic3x_symmetric_at_zero_incidence(meshes, n):
    """Zero incidence: no side force, rolling or yawing moment (and, the x-fin vehicle being
    mirror-symmetric in z too, no normal force or pitching moment) -- to the round-off bound of
    the panel sums, far below 1e-12 of the axial force.  At alpha = 4 deg, beta = 0 the
    lateral ones stay zero (mirror symmetry in y)."""
    m = meshes[n]
    geo = pa.triangle_geometry(m.vertices, m.triangles)
    for alpha_deg in (0.0, 4.0):
        ld = pa.loads(m.vertices, m.triangles, mach=6.5, p_inf=1.0, alpha=math.radians(alpha_deg),
                      beta=0.0)
        fb = roundoff_bound(ld.panel_forces)
        mb = roundoff_bound(ld.panel_forces, geo.centroids)
        assert fb < 1e-8 * abs(ld.force[0])  # the bound itself is small
        lateral = [(ld.force[1], fb), (ld.moment[0], mb), (ld.moment[2], mb)]
        if alpha_deg == 0.0:
            lateral += [(ld.force[2], fb), (ld.moment[1], mb)]
        for value, bound in lateral:
            assert abs(value) <= bound, (alpha_deg, value, bound)


def test_moment_transfer_between_reference_points(meshes):
    """transfer_moment(M_A, F, A, B) equals loads(..., ref_point=B).moment, for an asymmetric
    case (alpha 5 deg, beta 3 deg, each fin deflected differently) and three points.
    Tolerance: the round-off bound of the moment sums about B (the two sides are different
    sums of the same panel forces)."""
    m = meshes[5000]
    v = deflect_fins(m, math.radians(1.0), {"fin1": 1.0, "fin2": -2.0, "fin3": 0.5, "fin4": 3.0})
    kw = dict(mach=6.5, p_inf=3.5e3, alpha=math.radians(5.0), beta=math.radians(3.0))
    a_pt = np.zeros(3)
    ref = pa.loads(v, m.triangles, ref_point=a_pt, **kw)
    geo = pa.triangle_geometry(v, m.triangles)
    assert np.all(np.abs(ref.moment) > 1.0)  # a genuinely 3-D load
    for b_pt in (np.array([-2.06, 0.0, 0.0]), np.array([-3.2, 0.3, -0.1]), np.array([1.0, -2.0, 0.5])):
        direct = pa.loads(v, m.triangles, ref_point=b_pt, **kw)
        np.testing.assert_array_equal(direct.force, ref.force)  # same panel forces, same sum
        moved = pa.transfer_moment(ref.moment, ref.force, a_pt, b_pt)
        bound = roundoff_bound(ref.panel_forces, geo.centroids - b_pt) + \
            roundoff_bound(ref.panel_forces, geo.centroids - a_pt)
        np.testing.assert_allclose(moved, direct.moment, rtol=0, atol=bound)
        # and back
        np.testing.assert_allclose(pa.transfer_moment(direct.moment, direct.force, b_pt, a_pt),
                                   ref.moment, rtol=0, atol=bound)


def test_deflected_fin_changes_forces_by_the_fin_increment(meshes, capsys):
    """fin1 (upper right) rotated by +1 deg about its hinge (Rodrigues), Mach 6.5, alpha 0.

    Amount, exactly: the vehicle's change of force and of moment (about the CG) equals the
    change of the loads of fin1 alone, deflected minus undeflected (the panel methods are local:
    no panel's pressure depends on another's) -- to the round-off bound.

    Direction: +delta moves fin1's trailing edge toward +e_t = x_hat x e_s (e_s the hinge axis,
    radially out), so the +e_t face becomes windward and the force change points along -e_t:
    the component along -e_t is positive and carries > 99.8 % of |dF| (the rest is the drag
    increment, O(delta) of it, and the spanwise tilt of the faces).

    Magnitude, physically: thin-airfoil (Ackeret) theory gives dN = 2 gamma M^2 delta A_plan /
    sqrt(M^2 - 1) p_inf for a plate of plan area A_plan.  Shock-expansion on a diamond of face
    half-angle eps (3.05 deg, area-weighted, incl. the 1 mm TPS) is steeper: the strip result
    dN = A_plan/2 [p(eps+d) + p(d-eps) - p(eps-d) - p(-eps-d)] p_inf (module pressure function)
    is 6.4 % above Ackeret here; the mesh must agree with the strip result to 2 % (the strip
    uses one eps, the fin's varies from 3.0 to 3.2 deg along the span with the constant TPS,
    and the leading edge and tip faces are left out; measured 1.0 %) and with Ackeret to within
    [0 %, +8 %].
    """
    m = meshes[20000]
    mach, d = 6.5, math.radians(1.0)
    cg = np.array([-2.06, 0.0, 0.0])
    kw = dict(mach=mach, p_inf=1.0, alpha=0.0, beta=0.0, ref_point=cg)
    v1 = deflect_fins(m, d, {"fin1": 1.0})
    fin = m.triangles[m.groups["fin1"]]
    whole0, whole1 = pa.loads(m.vertices, m.triangles, **kw), pa.loads(v1, m.triangles, **kw)
    fin0, fin1 = pa.loads(m.vertices, fin, **kw), pa.loads(v1, fin, **kw)
    # only the fin's vertices moved
    moved = np.flatnonzero(np.any(v1 != m.vertices, axis=1))
    assert set(moved.tolist()) <= set(fin_vertex_sets(m)["fin1"].tolist())

    d_f, d_m = whole1.force - whole0.force, whole1.moment - whole0.moment
    geo0 = pa.triangle_geometry(m.vertices, m.triangles)
    fb = roundoff_bound(whole0.panel_forces) + roundoff_bound(whole1.panel_forces)
    mb = roundoff_bound(whole0.panel_forces, geo0.centroids - cg) * 2.0
    np.testing.assert_allclose(d_f, fin1.force - fin0.force, rtol=0, atol=fb)
    np.testing.assert_allclose(d_m, fin1.moment - fin0.moment, rtol=0, atol=mb)

    _, e_s = m.hinges["fin1"]
    e_t = np.cross([1.0, 0.0, 0.0], e_s)
    dn = -d_f @ e_t
    assert dn > 0.998 * np.linalg.norm(d_f)
    assert d_f[0] < 0.0  # more drag

    g = pa.triangle_geometry(m.vertices, fin)
    nt = g.normals @ e_t
    a_plan = np.sum(g.areas[nt > 0] * nt[nt > 0])
    faces = np.abs(nt) > 0.5
    eps = math.asin(np.sum(np.abs(g.normals[faces, 0]) * g.areas[faces]) / g.areas[faces].sum())
    ackeret = 2.0 * GAMMA * mach ** 2 * d * a_plan / math.sqrt(mach ** 2 - 1.0)
    p = lambda th: float(gd.shock_expansion_cp(mach, th).p_ratio)
    strip = 0.5 * a_plan * (p(eps + d) + p(d - eps) - p(eps - d) - p(-eps - d))
    with capsys.disabled():
        print(f"\nfin1 +1 deg at Mach 6.5: dN = {dn:.6f} p_inf m^2, strip {strip:.6f} "
              f"({dn / strip - 1:+.4f}), Ackeret {ackeret:.6f} ({dn / ackeret - 1:+.4f}); "
              f"A_plan {a_plan:.5f} m^2, eps {math.degrees(eps):.3f} deg, dF = {d_f}")
    assert dn == pytest.approx(strip, rel=0.02)
    assert 1.0 <= dn / ackeret <= 1.08


def test_symmetric_pitch_deflection_signs(meshes):
    """All four fins, the symmetric (pitch) set of PITCH_SIGNS, +1 deg at Mach 6, alpha 2 deg:
    positive delta is trailing edges down, so lift rises (F_z falls), the moment about the CG
    is nose-down, and the lateral force and moments stay zero (the deflected vehicle is still
    mirror-symmetric in y) -- to the round-off bound."""
    m = meshes[20000]
    cg = np.array([-2.06, 0.0, 0.0])
    kw = dict(mach=6.0, p_inf=1.0, alpha=math.radians(2.0), beta=0.0, ref_point=cg)
    l0 = pa.loads(m.vertices, m.triangles, **kw)
    l1 = pa.loads(deflect_fins(m, math.radians(1.0)), m.triangles, **kw)
    assert l1.force[2] < l0.force[2]
    assert l1.moment[1] < l0.moment[1]
    geo = pa.triangle_geometry(m.vertices, m.triangles)
    fb = roundoff_bound(l1.panel_forces)
    mb = roundoff_bound(l1.panel_forces, geo.centroids - cg)
    assert abs(l1.force[1]) <= fb and abs(l1.moment[0]) <= mb and abs(l1.moment[2]) <= mb
    # a pure pitch set of signs: fins on the same side turn the same way, mirror pairs opposite
    assert PITCH_SIGNS["fin1"] == PITCH_SIGNS["fin2"] == -PITCH_SIGNS["fin3"] == -PITCH_SIGNS["fin4"]


def test_rigid_cruise_trim_coarse_mesh(meshes, capsys):
    """Rigid steady level-flight trim at Mach 6, 22.9 km (1976 atmosphere), end of cruise
    (seed Table 5.3 reserve fuel: 307 kg, CG 2.06 m), 5k panels: scipy.optimize.root on
    (alpha, delta, T).

    Asserted: convergence to a consistent trim -- residual forces below 1e-6 N and the moment
    below 1e-6 N m (W = 3011 N; MINPACK's xtol 1e-12 on O(1) scaled unknowns leaves ~1e-12 W),
    confirmed by an independent evaluation in the seed's own form (6.11)-(6.13): loads about the
    nose, moment balance M_y,nose + x_cg m g cos(alpha) = 0.  And only plausibility beyond that:
    0 < alpha < 10 deg, |delta| < 5 deg, T > 0.  Not asserted: agreement with the seed's
    alpha 2.3 deg, delta -0.46 deg, T 958 N (printed beside ours; see the benchmark)."""
    m = meshes[5000]
    r = trim(m)
    with capsys.disabled():
        print(f"\ntrim, 5k panels: alpha {r['alpha_deg']:.3f} deg, delta {r['delta_deg']:.3f} deg "
              f"(+ = trailing edges down), T {r['thrust']:.1f} N; residuals {r['residual_N']} N, "
              f"{r['residual_Nm']:.2e} N m; {r['nfev']} evaluations, {r['seconds'] * 1e3:.0f} ms"
              f"  [seed Figure 6.15: alpha {SEED_TRIM['alpha_deg']} deg, delta "
              f"{SEED_TRIM['delta_deg']} deg, T {SEED_TRIM['thrust_N']:.0f} N]")
    assert r["success"], r["message"]
    assert np.all(np.abs(r["residual_N"]) < 1e-6) and abs(r["residual_Nm"]) < 1e-6

    a, w = r["alpha"], r["weight"]
    nose = pa.loads(deflect_fins(m, r["delta"]), m.triangles, mach=6.0, p_inf=r["atmosphere"].p,
                    alpha=a, beta=0.0)
    fx = nose.force[0] + r["thrust"] - w * math.sin(a)
    fz = nose.force[2] + w * math.cos(a)
    my = nose.moment[1] + RESERVE[1] * w * math.cos(a)
    assert abs(fx) < 1e-6 and abs(fz) < 1e-6 and abs(my) < 1e-5
    assert abs(nose.force[1]) < 1e-9 * w and abs(nose.moment[0]) < 1e-9 * w and abs(nose.moment[2]) < 1e-9 * w
    assert 0.0 < r["alpha_deg"] < 10.0 and abs(r["delta_deg"]) < 5.0 and r["thrust"] > 0.0


def test_ic3x_zero_lift_drag_confirms_the_one_reading_of_the_seed_fits(meshes):
    """The seed's Mach 6.5 fits (6.19), (6.18) as ``ic3x.INTERPRETATIONS['seed_polar_fits']``
    reads them, on the reference area pi R^2 of ``INTERPRETATIONS['reference_area']``: our
    C_D0 (shock-expansion, separated base) equals the fit's 0.0848 to 5 % (measured 0.6 % on
    5k panels, 1.6 % on 20k; the levels 2k-20k spread by 3 %, and the seed's SEP treats the nose
    otherwise), where the printed constant 0.0348 is 59 % off. The lift slope on the same area
    is 43 % below the fit's (an area ratio of 0.57, the model difference that area states):
    between 0.5 and 0.65 of it."""
    pol = polars(meshes[5000], 6.5, [0.0, 1.0])
    cl, cd = pol["CL"], pol["CD"]
    cl_fit, cd_fit = seed_fit_reading_r(np.array([0.0, 1.0]))
    assert cd[0] == pytest.approx(cd_fit[0], rel=0.05)
    assert abs(cd[0] / 3.482e-2 - 1.0) > 0.5
    assert 0.5 < cl[1] / cl_fit[1] < 0.65


def test_cross_and_column_sum_equal_numpy():
    """The hand-written ``cross`` and ``column_sum`` against ``np.cross`` and ``np.sum``: the
    cross product bit for bit (the same arithmetic, broadcast), the sum to round-off (another
    order of the additions)."""
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=(1000, 3)), rng.normal(size=(1000, 3))
    np.testing.assert_array_equal(pa.cross(a, b), np.cross(a, b))
    np.testing.assert_array_equal(pa.cross(a[0], b), np.cross(a[0], b))  # broadcast
    stacked = rng.normal(size=(4, 50, 3))
    np.testing.assert_array_equal(pa.cross(stacked, b[:50]), np.cross(stacked, b[:50]))
    big = rng.normal(size=(20000, 3)) * 1e3
    np.testing.assert_allclose(pa.column_sum(big), big.sum(axis=0), rtol=0,
                               atol=1e-12 * np.abs(big).sum())


def test_rodrigues_against_scipy_rotation_and_per_copy():
    """Rotation about a line against scipy's rotation vectors (independent), for one line and
    for one line per leading index (the fin set's copies), to round-off."""
    from scipy.spatial.transform import Rotation
    rng = np.random.default_rng(5)
    pts = rng.normal(size=(4, 30, 3))
    axes = rng.normal(size=(4, 3))
    axes /= np.linalg.norm(axes, axis=1)[:, None]
    origins, angles = rng.normal(size=(4, 3)), rng.uniform(-2, 2, 4)
    batched = pa.rodrigues(pts, origins, axes, angles)
    for k in range(4):
        expect = origins[k] + Rotation.from_rotvec(angles[k] * axes[k]).apply(pts[k] - origins[k])
        np.testing.assert_allclose(pa.rodrigues(pts[k], origins[k], axes[k], angles[k]), expect,
                                   rtol=0, atol=1e-14 * 10)
        np.testing.assert_allclose(batched[k], expect, rtol=0, atol=1e-13)
