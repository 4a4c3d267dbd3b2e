"""Outer-mold-line panel meshes: closedness, orientation, counts, tags, stations, I/O, symmetry,
and the IC3X body of revolution against analytic integrals of its seed profile (section 5.2.1).

The 2k/5k/20k/80k meshes of both vehicles are built once per module.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import fsolve
from scipy.spatial import cKDTree

from hsv_cosim.builders.geometry import MeshError, PanelMesh, Station, cruiser_mesh, ic3x_mesh, merge
from hsv_cosim.builders.geometry import cruiser as cruiser_mod
from hsv_cosim.builders.geometry import ic3x as ic3x_mod

TARGETS = (2000, 5000, 20000, 80000)

# --------------------------------------------------------------- seed 5.2.1 numbers, re-typed
A_NOSE, C, N = 0.005, 0.126, 0.6
X_CYL, L_BODY = 1.78, 3.56
C_ROOT, C_TIP, SWEEP = 0.864, 0.304, math.radians(67.3)
SHAFT_X, SHAFT_FROM_LE = 3.2, 0.518

IC3X_GROUPS = {"nose", "body", "base", "fin1", "fin2", "fin3", "fin4"}
CRUISER_GROUPS = {"forebody", "aftbody", "engine", "inlet", "nozzle_exit", "nozzle_ramp",
                  "elevon_l", "elevon_r", "rudder_l", "rudder_r"}


@pytest.fixture(scope="module")
def ic3x_meshes():
    return {n: ic3x_mesh(n) for n in TARGETS}


@pytest.fixture(scope="module")
def cruiser_meshes():
    return {n: cruiser_mesh(n) for n in TARGETS}


@pytest.fixture(scope="module")
def all_meshes(ic3x_meshes, cruiser_meshes):
    out = {("ic3x", n): m for n, m in ic3x_meshes.items()}
    out.update({("cruiser", n): m for n, m in cruiser_meshes.items()})
    return out


@pytest.fixture(scope="module")
def analytic_body():
    """Volume and wetted area of the IC3X body of revolution from the seed's profile, with the
    nose tangency solved independently of the module (fsolve on value and slope)."""
    r = lambda x: C * x ** N  # noqa: E731
    rp = lambda x: C * N * x ** (N - 1)  # noqa: E731

    def eqs(z):                          # sphere centred at xc meets r(x) at xt with equal slope
        xt, xc = z
        return [A_NOSE ** 2 - (xt - xc) ** 2 - r(xt) ** 2, (xc - xt) - r(xt) * rp(xt)]

    xt, xc = fsolve(eqs, [0.003, 0.006], xtol=1e-14)
    xtip = xc - A_NOSE
    R = r(X_CYL)
    vol = (quad(lambda x: math.pi * (A_NOSE ** 2 - (x - xc) ** 2), xtip, xt)[0]
           + quad(lambda x: math.pi * r(x) ** 2, xt, X_CYL, epsabs=1e-15, epsrel=1e-13)[0]
           + math.pi * R ** 2 * (L_BODY - X_CYL))
    lateral = (quad(lambda x: 2 * math.pi * A_NOSE, xtip, xt)[0]          # sphere zone 2 pi a h
               + quad(lambda x: 2 * math.pi * r(x) * math.sqrt(1 + rp(x) ** 2), xt, X_CYL,
                      epsabs=1e-15, epsrel=1e-13, limit=200)[0]
               + 2 * math.pi * R * (L_BODY - X_CYL))
    return {"x_t": xt, "x_c": xc, "x_tip": xtip, "R": R, "volume": vol,
            "area": lateral + math.pi * R ** 2, "lateral": lateral}


def panel_mismatch(m1: PanelMesh, m2: PanelMesh) -> float:
    """Largest distance between the corners of each panel of m1 and the nearest panel of m2
    (inf if the matching is not one-to-one): 0 to round-off when the panel sets are equal."""
    _, j = cKDTree(m2.centroids()).query(m1.centroids())
    if len(np.unique(j)) != len(j) or m1.n_triangles != m2.n_triangles:
        return math.inf
    A, B = m1.triangle_vertices(), m2.triangle_vertices()[j]
    D = np.linalg.norm(A[:, :, None, :] - B[:, None, :, :], axis=-1)
    return float(max(D.min(axis=2).max(), D.min(axis=1).max()))


# =================================================================== every mesh
@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
@pytest.mark.parametrize("n", TARGETS)
def test_closed_and_outward(all_meshes, vehicle, n):
    m = all_meshes[(vehicle, n)]
    m.check_closed()
    assert m.volume() > 0
    # every closed shell (component) on its own has positive volume
    shells = [["nose", "body", "base"], ["fin1"], ["fin2"], ["fin3"], ["fin4"]] if vehicle == "ic3x" else \
        [["forebody", "aftbody", "engine", "inlet", "nozzle_exit", "nozzle_ramp"], ["elevon_l"],
         ["elevon_r"],
         ["rudder_l"], ["rudder_r"]]
    used = []
    for groups in shells:
        assert m.submesh(groups).is_closed(), groups
        assert m.volume(groups) > 0, groups
        used.append(np.unique(m.triangles[m.triangles_of(groups)]))
    # the components are separate shells: no shared vertices, even where a fin root touches
    allv = np.concatenate(used)
    assert len(np.unique(allv)) == len(allv) == m.n_vertices
    # the area vectors of a closed surface sum to zero
    assert np.abs(m.area_vectors().sum(axis=0)).max() < 1e-12 * m.wetted_area()
    n_hat = m.normals()
    assert np.allclose(np.linalg.norm(n_hat, axis=1), 1.0, atol=1e-12)


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
@pytest.mark.parametrize("n", TARGETS)
def test_panel_count_within_20_percent(all_meshes, vehicle, n):
    assert abs(all_meshes[(vehicle, n)].n_triangles - n) <= 0.2 * n


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_every_triangle_in_exactly_one_group(all_meshes, vehicle):
    for n in TARGETS:
        m = all_meshes[(vehicle, n)]
        assert set(m.groups) == (IC3X_GROUPS if vehicle == "ic3x" else CRUISER_GROUPS)
        counts = np.bincount(np.concatenate(list(m.groups.values())), minlength=m.n_triangles)
        assert np.all(counts == 1)
        m.check_tags()


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_stations(all_meshes, vehicle):
    names = None
    for n in TARGETS:
        m = all_meshes[(vehicle, n)]
        assert 100 <= len(m.stations) <= 400           # hundreds, not tens of thousands
        if names is None:
            names = [s.name for s in m.stations]
        assert [s.name for s in m.stations] == names   # the same stations at every resolution
        gi, gnames = m.group_index()
        for s in m.stations:
            assert s.triangles.size > 0
            assert len(np.unique(gi[s.triangles])) == 1, f"{s.name} spans groups"
            if s.kind == "stagnation":
                assert s.running_length == 0.0
                assert s.radius > 0
            else:
                assert s.running_length > 0, s.name
            if s.kind == "leading_edge":
                assert s.radius > 0
        kinds = {s.kind for s in m.stations}
        assert kinds == ({"stagnation", "leading_edge", "surface"} if vehicle == "ic3x"
                         else {"leading_edge", "surface"})
        # stations never share a panel
        allt = np.concatenate([s.triangles for s in m.stations])
        assert len(np.unique(allt)) == len(allt)
        S = m.station_matrix()
        assert np.allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0)


def test_ic3x_station_running_lengths_follow_the_meridian(ic3x_meshes):
    m = ic3x_meshes[20000]
    st = {s.name: s for s in m.stations}
    # along the body the running length grows with the axial bin and is at least x - x_tip
    for p in ("p022", "p067"):
        run = [st[f"body_x{k:02d}_{p}"].running_length for k in range(18)]
        assert np.all(np.diff(run) > 0)
    cen = m.centroids()
    for s in m.stations:
        if s.name.startswith("body_"):
            x_nose = np.average(-cen[s.triangles, 0], weights=m.areas()[s.triangles])
            assert s.running_length >= x_nose - ic3x_mod.GEOMETRY["x_tip"] - 1e-12
    # fin leading-edge strips start at the leading edge
    assert max(st[f"fin1_le_s{j}"].running_length for j in range(4)) < 0.05


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_npz_round_trip(all_meshes, vehicle, tmp_path):
    m = all_meshes[(vehicle, 5000)]
    path = m.save(tmp_path / f"{vehicle}.npz")
    with np.load(path, allow_pickle=False) as z:        # loadable without pickles (FMU resources)
        assert "meta" in z
    b = PanelMesh.load(path)
    assert np.array_equal(b.vertices, m.vertices) and np.array_equal(b.triangles, m.triangles)
    assert b.name == m.name and b.reference == m.reference
    assert list(b.groups) == list(m.groups)
    assert all(np.array_equal(b.groups[g], m.groups[g]) for g in m.groups)
    assert set(b.hinges) == set(m.hinges)
    for g in m.hinges:
        assert np.array_equal(b.hinges[g][0], m.hinges[g][0]) and np.array_equal(b.hinges[g][1], m.hinges[g][1])
    assert len(b.stations) == len(m.stations)
    for s, t in zip(m.stations, b.stations):
        assert (s.name, s.kind, s.running_length, s.radius, s.sweep) == (t.name, t.kind, t.running_length,
                                                                         t.radius, t.sweep)
        assert np.array_equal(s.triangles, t.triangles)


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_submesh_and_merge(all_meshes, vehicle):
    m = all_meshes[(vehicle, 5000)]
    comps = (ic3x_mod if vehicle == "ic3x" else cruiser_mod).COMPONENTS
    parts = [m.submesh(g, name=k) for k, g in comps.items() if k != "vehicle"]
    for p in parts:
        p.check_closed()
        p.check_tags()
    whole = merge(parts, name="again")
    assert whole.n_triangles == m.n_triangles
    assert math.isclose(whole.volume(), m.volume(), rel_tol=1e-12)
    assert math.isclose(whole.wetted_area(), m.wetted_area(), rel_tol=1e-12)
    assert sorted(s.name for s in whole.stations) == sorted(s.name for s in m.stations)
    assert set(whole.hinges) == set(m.hinges)
    with pytest.raises(MeshError):
        merge([parts[0], parts[0]])
    assert m.submesh(comps["vehicle"]).n_triangles == m.n_triangles


def test_check_closed_catches_defects(ic3x_meshes):
    m = ic3x_meshes[2000]
    open_ = PanelMesh(m.vertices, m.triangles[1:])
    with pytest.raises(MeshError, match="exactly two"):
        open_.check_closed()
    flipped = m.triangles.copy()
    flipped[5] = flipped[5][::-1]
    with pytest.raises(MeshError, match="orientation"):
        PanelMesh(m.vertices, flipped).check_closed()
    v = np.vstack([m.vertices, m.vertices[:2].mean(axis=0)])
    deg = np.vstack([m.triangles, [[0, 1, len(v) - 1], [1, 0, len(v) - 1]]])
    with pytest.raises(MeshError, match="degenerate"):
        PanelMesh(v, deg).check_closed()
    assert m.is_closed()


def test_hinges(ic3x_meshes, cruiser_meshes):
    m = ic3x_meshes[20000]
    assert set(m.hinges) == {"fin1", "fin2", "fin3", "fin4"}
    for g, (p, a) in m.hinges.items():
        assert math.isclose(np.linalg.norm(a), 1.0, rel_tol=1e-14)
        assert p[0] == pytest.approx(-SHAFT_X, abs=1e-12)
        assert a[0] == 0.0 and np.allclose(np.cross([0.0, p[1], p[2]], a), 0.0, atol=1e-15)   # radial
        # the shaft lies 0.518 m behind the root leading edge
        v = m.vertices[np.unique(m.triangles[m.groups[g]])]
        assert -v[:, 0].max() == pytest.approx(SHAFT_X - SHAFT_FROM_LE, abs=1e-12)
    c = cruiser_meshes[20000]
    assert set(c.hinges) == {"elevon_l", "elevon_r", "rudder_l", "rudder_r"}
    for g, (p, a) in c.hinges.items():
        assert math.isclose(np.linalg.norm(a), 1.0, rel_tol=1e-14)
        v = c.vertices[np.unique(c.triangles[c.groups[g]])]
        assert v[:, 0].min() < p[0] < v[:, 0].max()
    # elevon axes both to +y, rudder axes both down into the body
    assert c.hinges["elevon_l"][1][1] > 0.9 and c.hinges["elevon_r"][1][1] > 0.9
    assert c.hinges["rudder_l"][1][2] > 0.9 and c.hinges["rudder_r"][1][2] > 0.9


# =================================================================== IC3X geometry
def test_ic3x_nose_tangency(analytic_body):
    t = ic3x_mod.nose_tangency()
    assert t["x_t"] == pytest.approx(analytic_body["x_t"], rel=1e-10)
    assert t["x_c"] == pytest.approx(analytic_body["x_c"], rel=1e-10)
    # value and slope continuous at the tangent point; nose tip on the axis
    eps = 1e-9
    for x in (t["x_t"] - eps, t["x_t"] + eps):
        assert float(ic3x_mod.radius(x)) == pytest.approx(C * t["x_t"] ** N, abs=2e-9)
    s_left = (ic3x_mod.radius(t["x_t"]) - ic3x_mod.radius(t["x_t"] - eps)) / eps
    s_right = (ic3x_mod.radius(t["x_t"] + eps) - ic3x_mod.radius(t["x_t"])) / eps
    assert s_left == pytest.approx(s_right, rel=1e-5)
    assert float(ic3x_mod.radius(t["x_tip"])) == pytest.approx(0.0, abs=1e-12)
    assert ic3x_mod.R_CYL == pytest.approx(0.126 * 1.78 ** 0.6, rel=1e-15)
    assert 2 * ic3x_mod.R_CYL == pytest.approx(0.36, abs=0.005)        # Table 5.3 "0.36 m"


def test_ic3x_volume_and_area_converge(ic3x_meshes, analytic_body):
    rows = []
    for n in TARGETS:
        b = ic3x_meshes[n].submesh(["nose", "body", "base"])
        ev = b.volume() / analytic_body["volume"] - 1.0
        ea = b.wetted_area() / analytic_body["area"] - 1.0
        h = math.sqrt(b.wetted_area() / b.n_triangles)
        rows.append((n, b.n_triangles, h, ev, ea))
    r = np.array(rows)
    # an inscribed polyhedron: the errors are negative, shrink with every refinement, and at
    # second order in the panel size h (least-squares slope of log|error| against log h)
    assert np.all(r[:, 3] < 0) and np.all(r[:, 4] < 0)
    assert np.all(np.diff(np.abs(r[:, 3])) < 0) and np.all(np.diff(np.abs(r[:, 4])) < 0)
    p_vol = np.polyfit(np.log(r[:, 2]), np.log(np.abs(r[:, 3])), 1)[0]
    p_area = np.polyfit(np.log(r[:, 2]), np.log(np.abs(r[:, 4])), 1)[0]
    print("\nIC3X body vs analytic (N_target, N_body, h, vol err, area err):")
    for row in rows:
        print("  %6d %6d %.4f %+.3e %+.3e" % row)
    print(f"  observed order in h: volume {p_vol:.2f}, area {p_area:.2f} "
          f"(in panel count: {p_vol / 2:.2f}, {p_area / 2:.2f})")
    assert 1.6 < p_vol < 2.6 and 1.6 < p_area < 2.6
    assert abs(r[-1, 3]) < 1.5e-3 and abs(r[-1, 4]) < 5e-4


def test_ic3x_lateral_area_by_group(ic3x_meshes, analytic_body):
    m = ic3x_meshes[80000]
    R = analytic_body["R"]
    assert m.wetted_area("base") == pytest.approx(math.pi * R ** 2, rel=2e-3)
    assert m.wetted_area(["nose", "body"]) == pytest.approx(analytic_body["lateral"], rel=5e-4)


def test_ic3x_fins(ic3x_meshes):
    m = ic3x_meshes[20000]
    span = (C_ROOT - C_TIP) / math.tan(SWEEP)
    trapezoid = 0.5 * (C_ROOT + C_TIP) * span
    R = ic3x_mod.R_CYL
    for g in ("fin1", "fin2", "fin3", "fin4"):
        p, axis = m.hinges[g]
        idx = m.groups[g]
        v = m.vertices[np.unique(m.triangles[idx])]
        radial = v[:, 1:] @ axis[1:]
        assert radial.min() == pytest.approx(R, abs=1e-12)
        assert radial.max() - R == pytest.approx(span, rel=1e-12)
        e_t = np.cross([1.0, 0.0, 0.0], axis)
        nt = m.normals()[idx] @ e_t
        a = m.areas()[idx]
        for sgn in (1, -1):
            projected = np.sum(a * np.abs(nt) * (sgn * nt > 1e-6))
            assert projected == pytest.approx(trapezoid, rel=1e-12)
        # root and tip chords, unswept trailing edge, thickness at half chord
        root = v[np.isclose(radial, R, atol=1e-12)]
        tip = v[np.isclose(radial, R + span, atol=1e-12)]
        assert np.ptp(root[:, 0]) == pytest.approx(C_ROOT, rel=1e-12)
        assert np.ptp(tip[:, 0]) == pytest.approx(C_TIP, rel=1e-12)
        assert root[:, 0].min() == pytest.approx(tip[:, 0].min(), abs=1e-12)      # same TE x
        half = root[np.isclose(root[:, 0], -(SHAFT_X - SHAFT_FROM_LE) - C_ROOT / 2, atol=1e-12)]
        t_root = np.ptp(half[:, 1:] @ e_t[1:])
        assert t_root == pytest.approx(0.05 * C_ROOT + 2 * 0.001, rel=1e-12)
        # fins do not cut into the body
        assert np.all(np.linalg.norm(v[:, 1:], axis=1) >= R - 1e-12)
    tip_to_tip = 2 * (R + span)
    assert tip_to_tip == pytest.approx(0.82, abs=0.01)          # Table 5.3 wingspan


@pytest.mark.parametrize("n", TARGETS)
def test_ic3x_mirror_symmetry(ic3x_meshes, n):
    m = ic3x_meshes[n]
    for axis in (1, 2):
        assert panel_mismatch(m, m.mirrored(axis)) < 1e-12


def test_ic3x_plus_configuration():
    m = ic3x_mesh(3000, fin_config="+")
    m.check_closed()
    assert m.hinges["fin1"][1] == pytest.approx([0.0, 0.0, -1.0], abs=1e-15)   # top fin
    for axis in (1, 2):
        assert panel_mismatch(m, m.mirrored(axis)) < 1e-12


def test_ic3x_body_normals_point_away_from_axis(ic3x_meshes):
    m = ic3x_meshes[5000]
    idx = m.triangles_of(["nose", "body"])
    c, n_hat = m.centroids()[idx], m.normals()[idx]
    assert np.all(np.einsum("ij,ij->i", c[:, 1:], n_hat[:, 1:]) > 0)
    assert np.all(m.normals()[m.groups["base"]][:, 0] == pytest.approx(-1.0))   # base faces aft


def _fin_frame_of(m, fin):
    """(vertices, e_s, e_t) of a fin: e_s its shaft axis (radially outward), e_t = x cross e_s."""
    v = m.vertices[np.unique(m.triangles[m.groups[fin]])]
    e_s = m.hinges[fin][1]
    return v, e_s, np.cross([1.0, 0.0, 0.0], e_s)


def test_ic3x_interpretations_written_down(ic3x_meshes, analytic_body):
    """Every interpretation of the seed's section 5.2.1 records the value the mesh really has:
    each is measured on the mesh (vertices, hinges, stations, reference) and compared with the
    recorded value and with the seed numbers re-typed at the top of this module; the derived
    numbers quoted in the texts are the mesh's.  An interpretation without a check fails."""
    m = ic3x_meshes[2000]
    it = ic3x_mod.INTERPRETATIONS
    ab = analytic_body
    v = m.vertices
    radial = np.hypot(v[:, 1], v[:, 2])
    body = np.unique(m.triangles[m.groups["body"]])
    R = radial[body].max()
    fins = [f"fin{k}" for k in range(1, 5)]

    def nose_sphere(a):
        nose = np.unique(m.triangles[m.groups["nose"]])
        # every nose vertex on the sphere of radius a whose centre fsolve put at x_c
        assert np.abs(np.linalg.norm(v[nose] + [ab["x_c"], 0.0, 0.0], axis=1) - a).max() < 1e-15
        assert a == A_NOSE and {s.radius for s in m.stations if s.kind == "stagnation"} == {a}
        assert f"x_t = {ab['x_t']:.6e} m" in it["nose_sphere"][2]

    def x_origin(x0):
        # eq. (5.1) holds literally in mesh coordinates: r = 0.126 (x0 - x)^0.6 on the power law
        xn = x0 - v[body, 0]
        pw = (xn > ab["x_t"] * (1 + 1e-9)) & (xn < X_CYL)
        assert np.allclose(radial[body][pw], C * xn[pw] ** N, rtol=1e-12, atol=0.0)
        assert -v[:, 0].min() == pytest.approx(L_BODY, rel=1e-15)
        assert v[:, 0].max() == pytest.approx(-ab["x_tip"], rel=1e-9)        # the physical tip
        assert f"{ab['x_tip'] * 1e3:.4f} mm" in it["x_origin"][2]

    def cylinder_radius(r_cyl):
        cyl = body[-v[body, 0] >= X_CYL]
        assert np.allclose(radial[cyl], r_cyl, rtol=1e-14, atol=0.0)
        assert r_cyl == pytest.approx(ab["R"], rel=1e-14) and round(2 * r_cyl, 2) == 0.36
        assert f"{r_cyl:.6f} m" in it["cylinder_radius"][2]

    def base(x_base):
        b = np.unique(m.triangles[m.groups["base"]])
        assert np.all(v[b, 0] == -x_base) and x_base == L_BODY

    def fin_span(span):
        assert span == pytest.approx((C_ROOT - C_TIP) / math.tan(SWEEP), rel=1e-14)
        for f in fins:
            vf, e_s, _ = _fin_frame_of(m, f)
            out = vf @ e_s
            assert out.max() - out.min() == pytest.approx(span, rel=1e-12)
        # the check the text quotes: tip to tip against Table 5.3's 0.82 m wingspan (1 %)
        assert m.reference["span"] == pytest.approx(2 * (R + span), rel=1e-12)
        assert m.reference["span"] == pytest.approx(0.82, rel=0.01)
        assert f"{span:.5f} m" in it["fin_span"][2]

    def fin_root_position(x_le):
        assert x_le == pytest.approx(SHAFT_X - SHAFT_FROM_LE, rel=1e-15)
        for f in fins:
            vf, _, _ = _fin_frame_of(m, f)
            assert -vf[:, 0].min() == pytest.approx(x_le + C_ROOT, rel=1e-12)    # root TE
            assert -vf[:, 0].max() == pytest.approx(x_le, rel=1e-12)             # root LE
            assert -m.hinges[f][0][0] == pytest.approx(SHAFT_X, rel=1e-15)        # shaft at 3.2 m
        assert x_le + C_ROOT < L_BODY                       # the root TE ahead of the base

    def fin_root_gap(gap):
        for f in fins:
            vf, e_s, _ = _fin_frame_of(m, f)
            assert (vf @ e_s).min() == pytest.approx(R + gap, rel=1e-12)

    def fin_thickness(tps):
        # the root section's thickness (along e_t): 5 % of the root chord plus the TPS on each face
        for f in fins:
            vf, e_s, e_t = _fin_frame_of(m, f)
            root = vf[np.isclose(vf @ e_s, R, rtol=0.0, atol=1e-12)]
            thick = (root @ e_t).max() - (root @ e_t).min()
            assert thick == pytest.approx(0.05 * C_ROOT + 2 * tps, rel=1e-12)
        assert tps == 0.001
        assert f"root {(0.05 * C_ROOT + 2 * tps) * 1e3:.1f} mm" in it["fin_thickness"][2]

    def fin_le_radius(r_le):
        # the mesh's leading edge is sharp (a circle through the LE section's points would give
        # the panel size, not a radius): at every spanwise section the foremost vertex is one
        # point of zero thickness, and the LE vertices lie on one straight line at the LE sweep.
        # The radius is the interpretation's reading: the TPS thickness, measured on the mesh.
        for f in fins:
            vf, e_s, e_t = _fin_frame_of(m, f)
            span, thick = vf @ e_s, vf @ e_t
            sections = np.unique(np.round(span, 12))
            le = np.array([vf[np.isclose(span, s, rtol=0.0, atol=1e-12)][
                np.argmax(vf[np.isclose(span, s, rtol=0.0, atol=1e-12), 0])] for s in sections])
            assert len(le) >= 3
            for s, p in zip(sections, le):
                at_le = np.isclose(span, s, rtol=0.0, atol=1e-12) & (vf[:, 0] == p[0])
                assert np.abs(thick[at_le]).max() < 1e-15        # sharp: one point, no radius
            sweep = np.arctan2(-(le[:, 0] - le[0, 0]), le @ e_s - le[0] @ e_s)[1:]
            assert np.allclose(sweep, SWEEP, rtol=1e-12, atol=0.0)
            root = vf[np.isclose(span, span.min(), rtol=0.0, atol=1e-12)]
            tps = 0.5 * ((root @ e_t).max() - (root @ e_t).min() - 0.05 * C_ROOT)
            assert r_le == pytest.approx(tps, rel=1e-9)
        stations = [s for s in m.stations if s.kind == "leading_edge"]
        assert len(stations) >= 4 and {s.radius for s in stations} == {r_le}
        assert all(s.sweep == pytest.approx(SWEEP, rel=1e-14) for s in stations)

    def fin_configuration(cfg):
        # measured: the roll angle of each fin's vertices (their centroid in the y-z plane, from
        # +y toward +z); "x" puts every fin at 45 deg between y and z (45, 135, -45, -135),
        # none in a plane of symmetry; "+" would put them at 0, 90, 180, -90
        rolls = {}
        for f in fins:
            vf, _, _ = _fin_frame_of(m, f)
            rolls[f] = math.degrees(math.atan2(vf[:, 2].mean(), vf[:, 1].mean()))
        assert sorted(round(r, 9) for r in rolls.values()) == [-135.0, -45.0, 45.0, 135.0]
        measured = "x" if all(abs(r % 90.0 - 45.0) < 1e-9 for r in rolls.values()) else "+"
        assert cfg == measured
        for f in fins:  # each fin's shaft along its vertices' roll angle
            e_s = m.hinges[f][1]
            assert math.degrees(math.atan2(e_s[2], e_s[1])) == pytest.approx(rolls[f], abs=1e-9)

    def reference_area(area):
        assert area == m.reference["area"] == pytest.approx(math.pi * R ** 2, rel=1e-14)
        assert f"R = r(1.78 m) = {R:.6f} m" in m.reference["area_is"]

    def seed_polar_fits(fits):
        # the printed coefficients of (6.18), (6.19) (listed for powers 5, 3, 1 and 6, 4, 2, 0)
        # under the ascending powers of the reading, the last one of (6.19) dropped
        assert fits["CL"] == dict(zip((1, 3, 5), (2.603e-1, -4.456e-5, 1.504e-9)))
        assert fits["CD"] == dict(zip((0, 2, 4), (8.478e-2, 5.450e-3, -4.908e-7)))
        a = np.arange(0.0, 10.5, 0.5)               # deg
        cl = sum(c * a ** k for k, c in fits["CL"].items())
        cd = sum(c * a ** k for k, c in fits["CD"].items())
        # a polar: lift through zero rising nearly linearly, drag rising from a positive C_D0
        assert cl[0] == 0.0 and np.all(np.diff(cl) > 0) and 2.0 < cl[-1] < 3.0
        assert cd[0] > 0.0 and np.all(np.diff(cd) > 0) and cd[-1] < 1.0

    checks = {"nose_sphere": (nose_sphere, "m"), "x_origin": (x_origin, "m"),
              "cylinder_radius": (cylinder_radius, "m"), "base": (base, "m"),
              "fin_span": (fin_span, "m"), "fin_root_position": (fin_root_position, "m"),
              "fin_root_gap": (fin_root_gap, "m"), "fin_thickness": (fin_thickness, "m per face"),
              "fin_le_radius": (fin_le_radius, "m"), "fin_configuration": (fin_configuration, "-"),
              "reference_area": (reference_area, "m^2"),
              "seed_polar_fits": (seed_polar_fits, "alpha in deg")}
    assert set(it) == set(checks)
    for key, (check, unit) in checks.items():
        value, recorded_unit, why = it[key]
        assert recorded_unit == unit, key
        check(value)
    # the reference quantities are the mesh's: moments about the apex, Table 5.3's CG
    assert m.reference["length"] == L_BODY and m.reference["moment_point"] == [0.0, 0.0, 0.0]
    assert m.reference["cg_fully_fueled"] == [-2.09, 0.0, 0.0]
    assert "0.82 m" in m.reference["span_is"] and "3.56 m" in m.reference["length_is"]


# =================================================================== cruiser geometry
def test_cruiser_volume_is_profile_area_times_width(cruiser_meshes):
    P = cruiser_mod.profile()
    # side profile as a polygon (x aft, z up), traversed around
    xs = [0.0, P["L"], P["x_e"], P["x_e"], P["x_i"], P["x_i"], P["x_r"]]
    zs = [0.0, P["z_t"], P["z_n"], P["z_c"], P["z_c"], P["z_ri"], P["z_r"]]
    area = 0.5 * abs(sum(xs[i] * zs[i - 1] - xs[i - 1] * zs[i] for i in range(len(xs))))
    for n in TARGETS:
        m = cruiser_meshes[n]
        body = cruiser_mod.COMPONENTS["body"]
        assert m.volume(body) == pytest.approx(area * P["width"], rel=1e-12)
        assert m.wetted_area("inlet") == pytest.approx(0.6 * P["width"], rel=1e-12)
        assert m.wetted_area("nozzle_exit") == pytest.approx(0.9 * P["width"], rel=1e-12)


@pytest.mark.parametrize("n", TARGETS)
def test_cruiser_mirror_symmetry(cruiser_meshes, n):
    m = cruiser_meshes[n]
    assert panel_mismatch(m, m.mirrored(1)) < 1e-12


def test_cruiser_control_surfaces(cruiser_meshes):
    m = cruiser_meshes[20000]
    P = cruiser_mod.profile()
    ch = cruiser_mod.CHOICES
    c_r, c_t, b = ch["cs_root_chord"][0], ch["cs_tip_chord"][0], ch["cs_span"][0]
    tc = cruiser_mod.SEED["control_surface_thickness_ratio"][0]
    for g in ("elevon_l", "elevon_r", "rudder_l", "rudder_r"):
        idx = m.groups[g]
        v = m.vertices[np.unique(m.triangles[idx])]
        # a diamond: volume = int t c^2 / 2 ds over the span, to discretisation error
        vol = tc / 2 * b * (c_r ** 2 + c_r * c_t + c_t ** 2) / 3
        assert m.volume(g) == pytest.approx(vol, rel=2e-3)
        if g.startswith("elevon"):
            assert np.all(np.abs(v[:, 1]) > P["width"] / 2)           # beside the side walls
        else:
            z_up = -v[:, 0] * math.tan(P["tau_U"])                   # above the upper surface
            assert np.all(-v[:, 2] > z_up)
    for k, val in ch.items():
        assert len(val) == 3 and isinstance(val[1], str) and len(val[2]) > 20, k


def test_station_and_reference_reflect_seed(cruiser_meshes):
    m = cruiser_meshes[2000]
    ref = m.reference
    assert ref["length"] == pytest.approx(30.4)
    assert ref["moment_point"][0] == pytest.approx(-(838 * 7.6 + 1250 * 22.8) / (838 + 1250), rel=1e-12)
    st = {s.name: s for s in m.stations}
    assert all(st[f"nose_le_e{j}"].kind == "leading_edge" for j in range(4))
    assert st["cowl_x0_e0"].running_length < st["cowl_x2_e0"].running_length < 6.1


def test_transformed_keeps_geometry(ic3x_meshes):
    m = ic3x_meshes[2000]
    th = 0.3
    Rz = np.array([[math.cos(th), -math.sin(th), 0], [math.sin(th), math.cos(th), 0], [0, 0, 1]])
    t = m.transformed(Rz, [1.0, 2.0, 3.0])
    assert t.volume() == pytest.approx(m.volume(), rel=1e-12)
    assert t.hinges["fin1"][1] == pytest.approx(Rz @ m.hinges["fin1"][1])
    with pytest.raises(ValueError):
        m.transformed(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError):
        Station("x", [0], 1.0, "wall")
