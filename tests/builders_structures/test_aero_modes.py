"""Mode shapes on the aero meshes' vertices (builders.structures.aero_modes): IC3X fin plate modes
on the four fins of the x configuration, the cruiser control surface's sub-body basis on its
elevons and rudders (left and right), free-free beam modes on the IC3X and cruiser bodies, all
on the 20k-panel meshes. Measured numbers are printed (``pytest -s``).

Tolerances: rigid motions, nodal reproduction and face symmetry are exact algebra (linear fields
in linear interpolation, cubics in the Hermite interpolation), so they are checked to 1e-12
relative (round-off of ~1e4 products); the FE mass normalisation to 1e-10.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline
import scipy.sparse as sp
from scipy.spatial import cKDTree

from hsv_cosim.builders.geometry import cruiser, cruiser_mesh, ic3x, ic3x_mesh
from hsv_cosim.builders.structures import aero_modes as am
from hsv_cosim.builders.structures import beam, plate

FINS = ("fin1", "fin2", "fin3", "fin4")
N_FIN, N_BODY = 6, 8


@pytest.fixture(scope="module")
def ic3x_full():
    return ic3x_mesh(20000)


@pytest.fixture(scope="module")
def fin_model():
    return plate.ic3x_fin()              # 24 x 12, band clamp (the defaults)


@pytest.fixture(scope="module")
def fins(ic3x_full, fin_model):
    out = {}
    for name in FINS:
        mesh = ic3x_full.submesh(name)
        out[name] = (mesh, am.fin_modes_on_mesh(mesh, name, N_FIN, model=fin_model),
                     am.fin_modes_on_mesh(mesh, name, N_FIN, model=fin_model, kirchhoff=False))
    return out


@pytest.fixture(scope="module")
def cruiser_full():
    return cruiser_mesh(20000)


@pytest.fixture(scope="module")
def bodies(ic3x_full, cruiser_full):
    cm = cruiser_full
    ib = ic3x_full.submesh(ic3x.COMPONENTS["body"])
    cb = cm.submesh([g for g in cruiser.COMPONENTS["body"] if g not in ("inlet", "nozzle_exit")])
    return {"ic3x": (ib, am.body_modes_on_mesh(ib, N_BODY, vehicle="ic3x")),
            "cruiser": (cb, am.body_modes_on_mesh(cb, N_BODY, vehicle="cruiser"))}


def _rigid_expected(points, origin, E=np.eye(3)):
    """(V, 3, 6): displacements of a rigid body for unit translations along and rotations about
    the columns of E (through ``origin``)."""
    r = points - origin
    out = np.empty((len(points), 3, 6))
    for j in range(3):
        out[:, :, j] = E[:, j]
        out[:, :, 3 + j] = np.cross(E[:, j], r)
    return out


def _rel(a, b):
    return float(np.abs(a - b).max() / np.abs(b).max())


# ---------------------------------------------------------------------------------- fins
def test_fin_frames_match_the_geometry(fins):
    R = ic3x.R_CYL
    for name, (mesh, ms, _) in fins.items():
        fr = ms.info["frame"]
        phi = ic3x.FIN_ANGLES["x"][name]
        e_s = np.array([0.0, np.cos(phi), np.sin(phi)])
        assert np.allclose(fr["e_span"], e_s, atol=1e-14)
        assert np.allclose(fr["e_chord"], [-1.0, 0.0, 0.0], atol=1e-12)
        assert np.allclose(fr["e_normal"], -np.cross([1.0, 0.0, 0.0], e_s), atol=1e-12)
        assert np.allclose(fr["origin"], np.array([-ic3x.FIN_ROOT_LE_X, 0, 0]) + R * e_s, atol=1e-12)
        assert ms.info["n_vertices_mapped"] == mesh.n_vertices
        # every vertex inside the plate planform (the geometries agree), at most half the root
        # thickness (0.025 c + 1 mm TPS = 22.6 mm) off the mid-plane
        assert ms.info["max_outside_distance"] < 1e-12
        assert ms.info["max_offset"] == pytest.approx(0.025 * 0.864 + 0.001, rel=1e-9)


def test_fin_rigid_motion_maps_rigidly(fins, fin_model):
    Rp = fin_model.rigid_body_vectors()          # plate axes, origin at the root leading edge
    for name, (mesh, ms, ms_mid) in fins.items():
        fr = ms.info["frame"]
        E = np.column_stack([fr["e_chord"], fr["e_span"], fr["e_normal"]])
        want = _rigid_expected(mesh.vertices, fr["origin"], E)
        got = (ms.operator @ Rp).reshape(mesh.n_vertices, 3, 6)
        err = _rel(got, want)
        assert err < 1e-12, (name, err)
        # without the fibre rotation the rotations are off by (offset x rotation) <= 22.6 mm/rad
        mid = (ms_mid.operator @ Rp).reshape(mesh.n_vertices, 3, 6)
        dev = np.abs(mid - want)[:, :, 3:].max()
        assert dev == pytest.approx(ms.info["max_offset"], rel=1e-9)
    print(f"\nfin rigid motions: max relative error {err:.2e} (Kirchhoff), "
          f"{dev * 1e3:.1f} mm per rad of rotation without the fibre rotation")


def test_fin_first_bending_mode(fins, fin_model):
    print("\nIC3X fin modes (24 x 12 DKT, band clamp, 293 K) [Hz]: "
          + " ".join(f"{f:.1f}" for f in fins["fin1"][1].freq_hz))
    for name, (mesh, ms, ms_mid) in fins.items():
        fr = ms.info["frame"]
        n = fr["e_normal"]
        loc = (mesh.vertices - fr["origin"]) @ np.column_stack([fr["e_chord"], fr["e_span"], n])
        # the same FE vector through both operators (separate eigen-solves differ at round-off)
        d = ms.shapes[0]
        d_mid = (ms_mid.operator @ ms.phi[:, 0]).reshape(-1, 3)
        dn = d_mid @ n
        # mid-surface motion: purely normal to the fin plane (membrane and bending uncouple)
        inplane = d_mid - dn[:, None] * n
        assert np.abs(inplane).max() < 1e-12 * np.abs(dn).max()
        # with the fibre rotation: same normal component, small in-plane part (offset x slope)
        assert np.allclose(d @ n, dn, rtol=0, atol=1e-13 * np.abs(dn).max())
        ratio = np.abs(d - (d @ n)[:, None] * n).max() / np.abs(dn).max()
        assert ratio < 0.1
        # largest at the tip
        span = plate.IC3X_FIN["span"]
        assert loc[np.argmax(np.abs(dn)), 1] == pytest.approx(span, abs=1e-9)
        # zero on the root between the first and last clamped plate nodes, small next to it
        xb = fin_model.nodes[fin_model.info["band_nodes"], 0]
        band = (np.abs(loc[:, 1]) < 1e-12) & (loc[:, 0] >= xb.min()) & (loc[:, 0] <= xb.max())
        assert band.sum() >= 4
        assert np.abs(d[band]).max() < 1e-12 * np.abs(dn).max()
        near = (loc[:, 1] < 0.1 * span) & (np.abs(loc[:, 0] - 0.518) <= 0.1)
        assert np.abs(dn[near]).max() < 0.05 * np.abs(dn).max()
    print(f"fin mode 1: in-plane/normal (fibre rotation) {ratio:.3f}; max |d.n| near the "
          f"root band {np.abs(dn[near]).max() / np.abs(dn).max():.4f} of the tip value")


def test_interpolation_reproduces_plate_nodes(fin_model, fins):
    phi = fins["fin1"][1].phi
    nodes = fin_model.nodes
    rng = np.random.default_rng(1)
    z = rng.uniform(-0.02, 0.02, len(nodes))
    for kirch, zz in ((True, z), (False, z), (True, 0.0 * z)):
        P, info = am.plate_operator(fin_model, np.column_stack([nodes, zz]), kirchhoff=kirch)
        d = (P @ phi).reshape(len(nodes), 3, -1)
        u, v, w, rx, ry = (phi[k::5] for k in range(5))
        zc = zz[:, None] if kirch else 0.0
        assert np.abs(d[:, 0] - (u + zc * ry)).max() < 1e-14 * np.abs(phi).max()
        assert np.abs(d[:, 1] - (v - zc * rx)).max() < 1e-14 * np.abs(phi).max()
        assert np.abs(d[:, 2] - w).max() < 1e-14 * np.abs(phi).max()
        assert info["outside_distance"].max() == 0.0
    # slightly outside the planform: nearest triangle, its linear field extrapolated (exact for
    # linear fields), the distance reported
    q = np.array([[-1e-4, 0.0, 0.0], [0.432, -2e-4, 0.0], [0.864 + 3e-4, 0.1, 0.0]])
    P, info = am.plate_operator(fin_model, q)
    assert info["outside_distance"] == pytest.approx([1e-4, 2e-4, 3e-4], rel=1e-6)
    Rp = fin_model.rigid_body_vectors()
    assert _rel((P @ Rp).reshape(3, 3, 6), _rigid_expected(q, np.zeros(3))) < 1e-12


def test_linear_interpolation_error_against_the_element_cubic(fin_model, fins):
    """The DKT's own w field is not C0-polynomial; the BCIZ cubic of its mass matrix is. At the
    element centroids, where linear interpolation is least accurate, the two differ by:"""
    phi = fins["fin1"][1].phi
    X = fin_model.nodes[fin_model.tris]
    N, _ = plate.bciz_shape(X)(np.full(3, 1.0 / 3.0))
    ben = (5 * fin_model.tris[:, :, None] + np.array([2, 3, 4])).reshape(-1, 9)
    errs = []
    for j in range(phi.shape[1]):
        wc = np.einsum("ej,ej->e", N, phi[ben, j])
        wl = phi[2::5, j][fin_model.tris].mean(axis=1)
        errs.append(np.abs(wc - wl).max() / np.abs(phi[2::5, j]).max())
    print("\nlinear vs BCIZ cubic w at element centroids, per mode (of max |w|): "
          + " ".join(f"{e:.4f}" for e in errs))
    assert errs[0] < 0.02 and max(errs) < 0.05


def test_both_fin_faces_move_together(fins):
    for name, (mesh, ms, ms_mid) in fins.items():
        fr = ms.info["frame"]
        n = fr["e_normal"]
        loc = (mesh.vertices - fr["origin"]) @ np.column_stack([fr["e_chord"], fr["e_span"], n])
        up, lo = np.flatnonzero(loc[:, 2] > 1e-9), np.flatnonzero(loc[:, 2] < -1e-9)
        dist, k = cKDTree(loc[lo] * [1, 1, -1]).query(loc[up])
        assert np.all(dist < 1e-12) and len(up) == len(lo)
        a, b = up, lo[k]
        T = (ms_mid.operator @ ms.phi).T.reshape(ms.n_modes, -1, 3)
        for m in range(ms.n_modes):
            s, t = ms.shapes[m], T[m]
            scale = np.abs(t).max()
            # the two faces get the same normal displacement: thickness preserved to first order
            assert np.abs(s[a] @ n - s[b] @ n).max() < 1e-13 * scale
            # mid-surface mapping: identical displacement of both faces
            assert np.abs(t[a] - t[b]).max() < 1e-13 * scale
            # fibre rotation: the faces' mean is the mid-surface motion
            assert np.abs(0.5 * (s[a] + s[b]) - t[a]).max() < 1e-13 * scale
    print(f"\n{len(up)} face pairs per fin matched at the same planform point")


def test_four_fins_carry_the_same_modes_in_their_own_frames(fins):
    ref = None
    phi = fins["fin1"][1].phi                              # one FE solution through each operator
    for name, (mesh, ms, _) in fins.items():
        fr = ms.info["frame"]
        E = np.column_stack([fr["e_chord"], fr["e_span"], fr["e_normal"]])
        loc = (mesh.vertices - fr["origin"]) @ E
        local = (ms.operator @ phi).T.reshape(phi.shape[1], -1, 3) @ E   # plate-axes components
        # the independent eigen-solves agree too (to solver precision; signs fixed)
        assert np.abs(ms.phi - phi).max() < 1e-8 * np.abs(phi).max()
        if ref is None:
            ref, tree = local, cKDTree(loc)
            continue
        dist, k = tree.query(loc)
        assert dist.max() < 1e-12
        assert np.abs(local - ref[:, k]).max() < 1e-12 * np.abs(ref).max()


def test_fin_mass_normalised(fins, fin_model):
    ms = fins["fin1"][1]
    _, M = fin_model.assemble()
    G = ms.phi.T @ (M @ ms.phi)
    assert np.allclose(G, np.eye(ms.n_modes), atol=1e-10)
    assert np.allclose(ms.generalized_mass, 1.0, atol=1e-10)
    print(f"\nfin generalized masses: {ms.generalized_mass}")


def test_fin_on_the_whole_vehicle_mesh(ic3x_full, fin_model, fins):
    ms = am.fin_modes_on_mesh(ic3x_full, "fin3", 2, model=fin_model)
    mesh, sub, _ = fins["fin3"]
    verts = np.unique(ic3x_full.triangles[ic3x_full.triangles_of("fin3")])
    dist, k = cKDTree(mesh.vertices).query(ic3x_full.vertices[verts])
    assert dist.max() == 0.0
    A = (ms.operator @ sub.phi).T.reshape(sub.n_modes, -1, 3)
    assert np.abs(A[:, verts] - sub.shapes[:, k]).max() <= 1e-15 * np.abs(sub.shapes).max()
    others = np.setdiff1d(np.arange(ic3x_full.n_vertices), verts)
    assert np.all(ms.shapes[:, others] == 0.0)


def _rotation(axis, angle):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * Kx + (1 - np.cos(angle)) * Kx @ Kx


def test_deflected_and_plus_configuration_fins(ic3x_full, fin_model, fins):
    """The frame comes from the mesh: a fin mesh turned 10 deg about its hinge, and a fin of the
    '+' arrangement, carry the same shapes in their own planform frames."""
    mesh0, ms0, _ = fins["fin2"]
    p, a = mesh0.hinges["fin2"]
    Rm = _rotation(a, np.radians(10.0))
    turned = mesh0.transformed(Rm, p - Rm @ p)
    ms = am.fin_modes_on_mesh(turned, "fin2", 2, model=fin_model)
    d = (ms.operator @ ms0.phi[:, :2]).T.reshape(2, -1, 3)
    assert np.abs(d - ms0.shapes[:2] @ Rm.T).max() < 1e-12 * np.abs(ms0.shapes[:2]).max()
    assert np.allclose(ms.info["frame"]["e_chord"], Rm @ [-1.0, 0.0, 0.0], atol=1e-12)
    plus = ic3x_mesh(4000, fin_config="+")
    for name in ("fin1", "fin2"):
        msp = am.fin_modes_on_mesh(plus.submesh(name), name, 2, model=fin_model)
        fr = msp.info["frame"]
        phi = ic3x.FIN_ANGLES["+"][name]
        assert np.allclose(fr["e_span"], [0.0, np.cos(phi), np.sin(phi)], atol=1e-14)
        V = msp.shapes.shape[1]
        got = (msp.operator @ fin_model.rigid_body_vectors()).reshape(V, 3, 6)
        E = np.column_stack([fr["e_chord"], fr["e_span"], fr["e_normal"]])
        assert _rel(got, _rigid_expected(plus.submesh(name).vertices, fr["origin"], E)) < 1e-12


def test_fin_bad_input(ic3x_full, fin_model):
    with pytest.raises(KeyError):
        am.fin_modes_on_mesh(ic3x_full.submesh("fin1"), "fin2", 2, model=fin_model)
    wrong = plate.ic3x_fin(8, 4, params={"span": 0.18})       # planform shorter than the mesh's
    with pytest.raises(ValueError, match="outside the plate planform"):
        am.fin_modes_on_mesh(ic3x_full.submesh("fin1"), "fin1", 2, model=wrong)


def test_fin_shaft_root_option(ic3x_full):
    ms = am.fin_modes_on_mesh(ic3x_full.submesh("fin1"), "fin1", 3, n_chord=12, n_span=6,
                              root="shaft")
    assert np.all(np.isfinite(ms.shapes)) and np.allclose(ms.generalized_mass, 1.0, atol=1e-10)
    print(f"\nfin on the flexible shaft (12 x 6): {ms.freq_hz.round(1)} Hz")


# ---------------------------------------------------------------------------------- cruiser surfaces
CS_SURFACES = ("elevon_l", "elevon_r", "rudder_l", "rudder_r")
MIRROR_Y = np.diag([1.0, -1.0, 1.0])     # the aero FMU's mirror_y (fmus/slaves/aero.py, _prepare)


@pytest.fixture(scope="module")
def cs_basis():
    """The sub-body bases of the left elevon and rudder: what their aero datasets carry."""
    from hsv_cosim.builders.struct_datasets import cruiser_surface_basis
    return {k: cruiser_surface_basis(f"{k}_l") for k in ("elevon", "rudder")}


@pytest.fixture(scope="module")
def cs_datasets(tmp_path_factory):
    """The cruiser_elevon and cruiser_rudder aero datasets as the FMUs load them."""
    from hsv_cosim.builders import aero_datasets as ad
    folder = tmp_path_factory.mktemp("aero_datasets")
    out = {}
    for k in ("elevon", "rudder"):
        path = ad.make_dataset(ad.DATASETS[f"cruiser_{k}"], folder / f"{k}.npz")
        with np.load(path) as z:
            out[k] = {n: z[n] for n in z.files}
    return out


def _plate_frame(b):
    return {"origin": b["frame"]["origin"], "E": b["E"]}


def _nodal_kinematics(phi, nodes, z, E):
    """(n, 3, k) body-axes displacement of the fibre points at plate nodes ``nodes`` and offsets
    z: E (u + z ry, v - z rx, w), straight from the FE vector (no interpolation)."""
    u, v, w, rx, ry = (phi[plate.NDOF_NODE * nodes + c] for c in range(5))
    zc = np.asarray(z, float)[:, None]
    local = np.stack([u + zc * ry, v - zc * rx, w], axis=1)             # (n, 3, k)
    return np.einsum("ab,nbk->nak", E, local)


@pytest.mark.parametrize("name", CS_SURFACES)
def test_cruiser_surface_frames_match_the_geometry(cruiser_full, cs_basis, name):
    """The plate lies on the aero surface: same planform (every vertex on it to round-off, its
    corners at the root leading edge and the root trailing edge), the aero hinge on the plate's
    pivot, the span axis from root to tip on both sides (the rudders' hinge axes point the other
    way), the chord aft."""
    model = cs_basis[name[:-2]]["model"]
    g = plate.CRUISER_CONTROL_SURFACE
    ch = cruiser.CHOICES
    P, info = am.fin_operator(cruiser_full, name, model)
    fr, loc = info["frame"], info["planform"]
    if name.startswith("elevon"):
        gam = np.radians(ch["elevon_dihedral"][0])
        e_s = np.array([0.0, np.cos(gam), -np.sin(gam)])          # right elevon, tip up
    else:
        tau, kap = cruiser.profile()["tau_U"], np.radians(ch["rudder_cant"][0])
        n_up = np.array([np.sin(tau), 0.0, -np.cos(tau)])
        e_s = np.cos(kap) * n_up + np.sin(kap) * np.array([0.0, 1.0, 0.0])
    if name.endswith("_l"):
        e_s = MIRROR_Y @ e_s
    assert np.allclose(fr["e_span"], e_s, atol=1e-12)
    assert fr["e_chord"][0] < -0.99
    assert info["max_outside_distance"] < 1e-12
    assert info["max_offset"] == pytest.approx(0.5 * g["t_over_c"] * g["root_chord"], rel=1e-9)
    # the origin (hinge point - pivot distance along the chord) is the root leading-edge vertex
    verts = cruiser_full.vertices[fr["vertices"]]
    assert np.linalg.norm(verts - fr["origin"], axis=1).min() < 1e-12
    assert loc[:, 0].min() == pytest.approx(0.0, abs=1e-12)
    assert loc[:, 0].max() == pytest.approx(g["root_chord"], rel=1e-12)
    assert loc[:, 1].min() == pytest.approx(0.0, abs=1e-12)
    assert loc[:, 1].max() == pytest.approx(g["span"], rel=1e-12)
    tip = np.abs(loc[:, 1] - g["span"]) < 1e-9
    assert np.ptp(loc[tip, 0]) == pytest.approx(g["tip_chord"], rel=1e-12)


@pytest.mark.parametrize("name", CS_SURFACES)
def test_cruiser_surface_rigid_motion_maps_rigidly(cruiser_full, cs_basis, name):
    model = cs_basis[name[:-2]]["model"]
    P, info = am.fin_operator(cruiser_full, name, model)
    fr = info["frame"]
    verts = fr["vertices"]
    V = cruiser_full.n_vertices
    got = (P @ model.rigid_body_vectors()).reshape(V, 3, 6)[verts]
    want = _rigid_expected(cruiser_full.vertices[verts], fr["origin"], fr["E"])
    assert _rel(got, want) < 1e-12


@pytest.mark.parametrize("surface", ["elevon", "rudder"])
def test_cruiser_shapes_reproduce_the_fe_nodes(cs_basis, cs_datasets, surface):
    """Interpolation consistency: at the plate's nodes (with fibre offsets) the mapping gives the
    nodal FE displacement, and the dataset's shapes at the aero vertices that sit on plate nodes
    are that nodal displacement."""
    b, d = cs_basis[surface], cs_datasets[surface]
    model, phi, E = b["model"], b["phi"], b["E"]
    frame = _plate_frame(b)
    nodes = np.arange(model.n_nodes)
    z = np.random.default_rng(3).uniform(-0.08, 0.08, model.n_nodes)
    pts = frame["origin"] + np.column_stack([model.nodes, z]) @ E.T
    P, info = am.surface_operator(model, frame, pts)
    got = (P @ phi).reshape(model.n_nodes, 3, -1)
    scale = np.abs(got).max()
    assert info["outside_distance"].max() < 1e-12
    assert np.abs(got - _nodal_kinematics(phi, nodes, z, E)).max() < 1e-13 * scale
    # the dataset's vertices on plate nodes
    loc = (d["vertices"] - frame["origin"]) @ E
    dist, k = cKDTree(model.nodes).query(loc[:, :2])
    on = np.flatnonzero(dist < 1e-9)
    assert len(on) >= 10
    want = _nodal_kinematics(phi, k[on], loc[on, 2], E)                 # (n, 3, modes)
    assert np.abs(d["modes"][:, on].transpose(1, 2, 0) - want).max() < 1e-12 * scale
    assert d["modes"].shape == (phi.shape[1], len(d["vertices"]), 3)
    print(f"\n{surface}: {len(on)} dataset vertices on plate nodes; basis of {phi.shape[1]} "
          f"(modes {b['freq_hz'].round(2)} Hz + static inertia shapes)")


@pytest.mark.parametrize("surface", ["elevon", "rudder"])
def test_cruiser_surface_roots_stay_put(cs_basis, cs_datasets, surface):
    """Every basis vector leaves the root fitting where it is: the aero hinge point and the root
    chord around it over the clamp's half-width (less one plate node spacing) do not move, nor do
    the dataset's root vertices over the clamped band; the tip does."""
    b, d = cs_basis[surface], cs_datasets[surface]
    model = b["model"]
    x, shapes = d["vertices"], d["modes"]
    p_h, axis = d["hinge_points"][0], d["hinge_axes"][0]
    e_c = b["E"][:, 0]
    g = plate.CRUISER_CONTROL_SURFACE
    h = np.diff(np.sort(model.nodes[model.info["root_nodes"], 0])).max()
    t = np.linspace(-1.0, 1.0, 21) * (g["clamp_half_width"] - h)
    pts = p_h + t[:, None] * e_c
    P, _ = am.surface_operator(model, _plate_frame(b), pts)
    assert np.abs(P @ b["phi"]).max() <= 1e-12 * np.abs(b["phi"]).max()
    span = (x - p_h) @ axis
    chord = (x - p_h) @ e_c
    xb = model.nodes[model.info["band_nodes"], 0] - model.info["hinge_from_le"]
    root = np.abs(span) < 1e-9
    band = root & (chord >= xb.min() - 1e-12) & (chord <= xb.max() + 1e-12)
    assert band.sum() >= 3 and root.sum() > band.sum()
    scale = np.abs(shapes).max(axis=(1, 2))                             # per basis vector
    assert np.all(scale > 0)
    assert np.all(np.abs(shapes[:, band]).max(axis=(1, 2)) <= 1e-12 * scale)
    tip = np.abs(np.abs(span) - np.abs(span).max()) < 1e-9
    assert np.all(np.abs(shapes[:6][:, tip]).max(axis=(1, 2)) > 0.1 * scale[:6])


@pytest.mark.parametrize("surface", ["elevon", "rudder"])
def test_mirror_gives_the_mirrored_shapes(cruiser_full, cs_basis, cs_datasets, surface):
    """The left-hand dataset mirrored as the aero FMU does it (vertices and shapes times
    diag(1, -1, 1)) is the vehicle's right-hand surface carrying the plate vectors reflected
    through the mid-plane; the reflection is a symmetry of the plate (same K and M), so these
    are the right-hand surface's own basis vectors."""
    b, d = cs_basis[surface], cs_datasets[surface]
    xm, shapes_m = d["vertices"] @ MIRROR_Y, d["modes"] @ MIRROR_Y
    right = f"{surface}_r"
    P, info = am.fin_operator(cruiser_full, right, b["model"])
    verts = info["frame"]["vertices"]
    dist, k = cKDTree(xm).query(cruiser_full.vertices[verts])
    assert dist.max() < 1e-12 and len(np.unique(k)) == len(verts) == len(xm)
    n = b["phi"].shape[1]
    want = (P @ am.midplane_reflected(b["phi"])).T.reshape(n, -1, 3)[:, verts]
    scale = np.abs(want).max()
    assert np.abs(shapes_m[:, k] - want).max() < 1e-12 * scale
    # without the reflection the bending parts would come out with the wrong sign
    plain = (P @ b["phi"]).T.reshape(n, -1, 3)[:, verts]
    assert np.abs(shapes_m[:, k] - plain).max() > 0.5 * scale
    J = sp.diags(am.midplane_reflected(np.ones(b["model"].ndof)))
    for A in (b["K"], b["M"]):
        assert abs(J @ A @ J - A).max() <= 1e-14 * abs(A).max()


# ---------------------------------------------------------------------------------- bodies
@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_body_rigid_motion_maps_rigidly(bodies, vehicle):
    mesh, ms = bodies[vehicle]
    model = ms.info["model"]
    o = np.array([-2.09, 0.03, -0.05]) if vehicle == "ic3x" else np.array([-16.7, 0.4, -0.6])
    got = (ms.operator @ model.rigid_body_vectors(origin=o)).reshape(mesh.n_vertices, 3, 6)
    err = _rel(got, _rigid_expected(mesh.vertices, o))
    print(f"\n{vehicle} body rigid motions: max relative error {err:.2e}")
    assert err < 1e-12


def _beam_fields(model, phi_j):
    """Independent piecewise-cubic Hermite (scipy) of v and w along body x, and linear u, rx."""
    x = model.nodes[:, 0]
    o = np.argsort(x)
    x = x[o]
    u, v, w, rx, ry, rz = (phi_j[k::6][o] for k in range(6))
    return (x, u, rx, CubicHermiteSpline(x, v, rz), CubicHermiteSpline(x, w, -ry))


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_body_bending_mode_1(bodies, vehicle):
    mesh, ms = bodies[vehicle]
    model = ms.info["model"]
    print(f"\n{vehicle} body free-free elastic modes: "
          + ", ".join(f"{nm} {f:.2f} Hz" for nm, f in zip(ms.names, ms.freq_hz)))
    assert ms.names[0] == "vertical bending 1"
    x, u, rx, sv, sw = _beam_fields(model, ms.phi[:, 0])
    wn = np.abs(ms.phi[2::6, 0]).max()
    assert np.abs(u).max() < 1e-10 * wn and np.abs(rx).max() < 1e-10 * wn   # pure bending
    P = mesh.vertices
    dz = P[:, 2]                                  # the beam line is y = z = 0
    d = ms.shapes[0]
    wx = sw(P[:, 0])
    scale = np.abs(d).max()
    # every vertex: vertical translation = the beam's deflection at its station (plane sections)
    assert np.abs(d[:, 2] - wx).max() < 1e-12 * scale
    # no lateral motion but the eigen-solver's round-off in the other bending plane (measured
    # 1.2e-12 of the mode on the IC3X beam of 307 kg and the mesh's radius, 1.0e-12 before)
    assert np.abs(d[:, 1]).max() < 2e-12 * scale
    # and the section stays normal to the deformed axis: u = -w'(x) dz (= ry dz)
    assert np.abs(d[:, 0] + sw.derivative()(P[:, 0]) * dz).max() < 1e-11 * scale
    # on the neutral plane of vertical bending (z = 0) the displacement is the beam deflection
    neutral = np.abs(dz) < 1e-9
    assert neutral.sum() > 20
    assert np.abs(d[neutral] - np.column_stack([0 * wx, 0 * wx, wx])[neutral]).max() < 2e-12 * scale
    # at the nodal stations, the nodal value
    at_node = np.isin(P[:, 0], model.nodes[:, 0]) & neutral
    if at_node.any():
        node = np.searchsorted(x, P[at_node, 0])
        # to round-off (measured 2.3e-14 of the mode on the IC3X beam, below 1e-14 before it
        # took the mesh's radius and the 307 kg)
        assert np.allclose(d[at_node, 2], sw(x[node]), rtol=0, atol=5e-14 * scale)
    print(f"{vehicle}: {neutral.sum()} vertices on the neutral plane, max |d| {scale:.3g} m per "
          f"unit amplitude")


def test_ic3x_lateral_partner_and_pairs(bodies):
    mesh, ms = bodies["ic3x"]
    model = ms.info["model"]
    _, M = model.assemble()
    assert ms.names[:2] == ["vertical bending 1", "lateral bending 1"]
    assert ms.freq_hz[1] == pytest.approx(ms.freq_hz[0], rel=1e-9)
    # the pair is separated: pure planes
    fr = ms.info["energy_fractions"]
    assert fr["vertical bending"][0] > 1 - 1e-10 and fr["lateral bending"][1] > 1 - 1e-10
    _, _, _, sv, _ = _beam_fields(model, ms.phi[:, 1])
    d = ms.shapes[1]
    P = mesh.vertices
    scale = np.abs(d).max()
    assert np.abs(d[:, 1] - sv(P[:, 0])).max() < 1e-12 * scale
    assert np.abs(d[:, 0] + sv.derivative()(P[:, 0]) * P[:, 1]).max() < 1e-11 * scale
    assert np.abs(d[:, 2]).max() < 2e-12 * scale     # round-off, as in test_body_bending_mode_1


@pytest.mark.parametrize("vehicle", ["ic3x", "cruiser"])
def test_body_mass_normalised(bodies, vehicle):
    _, ms = bodies[vehicle]
    model = ms.info["model"]
    _, M = model.assemble()
    G = ms.phi.T @ (M @ ms.phi)
    assert np.allclose(G, np.eye(ms.n_modes), atol=1e-10)
    # elastic modes are M-orthogonal to the rigid ones (they were skipped, not mixed in)
    R = model.rigid_body_vectors()
    assert np.abs(R.T @ (M @ ms.phi)).max() < 1e-8 * np.sqrt(np.abs(np.diag(R.T @ M @ R)).max())
    assert np.allclose(ms.generalized_mass, 1.0, atol=1e-10)


def test_torsion_sign(bodies):
    """Torsion: right-handed rotation rx of the section: (0, -rx dz, rx dy)."""
    mesh, ms = bodies["cruiser"]
    j = ms.names.index("torsion 1")
    x, u, rx, _, _ = _beam_fields(ms.info["model"], ms.phi[:, j])
    P = mesh.vertices
    r = np.interp(P[:, 0], x, rx)
    d = ms.shapes[j]
    want = np.column_stack([0 * r, -r * P[:, 2], r * P[:, 1]])
    assert np.abs(d - want).max() < 1e-12 * np.abs(d).max()


# ---------------------------------------------------------------------------------- all
def test_shapes_finite_on_every_vertex(fins, bodies):
    for name, (mesh, ms, ms_mid) in fins.items():
        for m in (ms, ms_mid):
            assert m.shapes.shape == (N_FIN, mesh.n_vertices, 3)
            assert np.all(np.isfinite(m.shapes))
    for vehicle, (mesh, ms) in bodies.items():
        assert ms.shapes.shape == (N_BODY, mesh.n_vertices, 3)
        assert np.all(np.isfinite(ms.shapes))
        assert ms.info["beyond_ends"] < 1e-9
        assert ms.info["n_vertices_mapped"] == mesh.n_vertices
        # every vertex moves in the first mode (no vertex dropped by the lookup)
        assert np.all(np.linalg.norm(ms.shapes[:3], axis=2).max(axis=0) > 0)
    eta = np.linspace(0.1, 0.6, N_BODY)
    mesh, ms = bodies["ic3x"]
    assert np.allclose(ms.displacement(eta), np.einsum("i,ivk->vk", eta, ms.shapes))
