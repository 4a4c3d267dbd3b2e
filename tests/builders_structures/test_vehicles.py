"""The vehicle structures: AFRL cruiser fuselage (seed Table 5.1), IC3X body beam (seed 5.2.1,
Table 5.3), IC3X carbon-carbon fin (seed 5.2.1), cruiser control surface (seed 5.1.2), materials.

What the seed gives to compare against: Table 5.1's properties (reproduced exactly), Table 5.3's
mass properties (reproduced by the fit), the fin geometry (reproduced). It gives NO structural
frequencies in its text: 5.1.1 names the three fuselage modes (torsion, longitudinal bending,
lateral bending) only in a figure, 6.2.6 says 102 whole-vehicle modes lie between 1 and 200 Hz
(figure 6.32 shows a subset, no values). So the frequencies here are checked against analytical
values where one exists (uniform torsion of the fuselage), against mesh convergence, and are
otherwise reported (printed with ``pytest -s``).
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from hsv_cosim.builders.structures import beam, materials, modes, plate


# ---------------------------------------------------------------------------- cruiser fuselage
@pytest.fixture(scope="module")
def fuselage_modes():
    fus = beam.cruiser_fuselage(40)
    K, M = fus.assemble()
    r = modes.solve_modes(K, M, 6 + 10, rigid_vectors=fus.rigid_body_vectors())
    labels, _ = modes.classify_frame_modes(r.phi, M, n_rigid=r.n_rigid)
    return fus, K, M, r, labels


# seed Table 5.1, transcribed from the seed's text (checked against it below when it is there)
TABLE_5_1 = {"Forebody length": 15.2, "Aftbody length": 15.2, "Forebody mass / unit length": 838.0,
             "Aftbody mass / unit length": 1250.0,
             "Rotational inertial about the vehicle length / unit length": 3280.0,
             "Lateral bending stiffness": 5.06e10, "Longitudinal bending stiffness": 6.32e9,
             "Torsional stiffness": 4.74e9}
SEED_TEXT = Path(__file__).resolve().parents[2].parent / "shared" / "seed" / "000_27b1ff9ef2ad3139.txt"


def _seed_table_5_1(text):
    """``{description: value}`` of the rows of Table 5.1 in the seed's text (tab-separated
    ``parameter, description, value`` rows above the caption ``Table 5.1:``)."""
    rows = text[:text.index("Table 5.1: AFRL cruiser")].rsplit("Parameter\tDescription\tValue", 1)[1]
    table = {}
    for row in rows.strip().splitlines():
        _, desc, value = row.split("\t")
        m = re.search(r"([0-9.]+)(?:\s*\\times\s*10\^\{(\d+)\})?", value)
        table[re.sub(r"</?b>", "", desc).strip()] = float(f"{m.group(1)}e{m.group(2) or 0}")
    return table


@pytest.mark.skipif(not SEED_TEXT.is_file(), reason=f"the seed's text is not at {SEED_TEXT}")
def test_table_5_1_transcription_is_the_seeds():
    assert _seed_table_5_1(SEED_TEXT.read_text(encoding="utf-8")) == TABLE_5_1


def _tip_compliance(fus, K, dof):
    """Tail-node displacement in ``dof`` (0 = u ... 5 = rz) under a unit load in that DOF, nose
    clamped: L/EA, L/GJ and L/EI exactly for linear bars and Hermite beams under end loads."""
    free = np.arange(6, fus.ndof)
    f = np.zeros(fus.ndof)
    f[fus.dof(fus.n_nodes - 1, beam.DOF_NAMES[dof])] = 1.0
    x = spla.spsolve(K[free][:, free].tocsc(), f[free])
    return x[fus.dof(fus.n_nodes - 1, beam.DOF_NAMES[dof]) - 6]


def test_fuselage_table_5_1(fuselage_modes):
    """The assembled fuselage (its K and M, not its input arrays) has Table 5.1's properties: the
    half masses from the rigid-body mass matrix (total mass and first moment about the nose), the
    roll inertia from it, and the three stiffnesses from the clamped-free tip compliances."""
    fus, K, M, r, labels = fuselage_modes
    t = TABLE_5_1
    Lf, La = t["Forebody length"], t["Aftbody length"]
    L = Lf + La
    assert -fus.nodes[:, 0].min() == pytest.approx(L, rel=1e-12)        # nose at 0, tail at -L
    R = fus.rigid_body_vectors()
    G = R.T @ (M @ R)
    mass, first_moment = G[0, 0], abs(G[2, 4])          # w-translation x pitch about the nose
    # mass = mu_f Lf + mu_a La, first moment = mu_f Lf^2/2 + mu_a La (Lf + La/2)
    mu_f, mu_a = np.linalg.solve([[Lf, La], [Lf**2 / 2, La * (Lf + La / 2)]], [mass, first_moment])
    # the consistent mass integrates a piecewise-constant mu exactly: round-off only
    assert mu_f == pytest.approx(t["Forebody mass / unit length"], rel=1e-10)
    assert mu_a == pytest.approx(t["Aftbody mass / unit length"], rel=1e-10)
    assert G[3, 3] / L == pytest.approx(t["Rotational inertial about the vehicle length / unit length"],
                                        rel=1e-12)
    # rel 1e-8: the solve's round-off (the clamped 80-element bending matrix has a condition
    # number ~1e8); the elements themselves are exact for end loads
    assert L / _tip_compliance(fus, K, 3) == pytest.approx(t["Torsional stiffness"], rel=1e-8)
    assert L / _tip_compliance(fus, K, 4) == pytest.approx(t["Longitudinal bending stiffness"], rel=1e-8)
    assert L / _tip_compliance(fus, K, 5) == pytest.approx(t["Lateral bending stiffness"], rel=1e-8)
    # EA is a choice (not in the seed): EIyy / r^2 with r = 0.75 m, to the 3 digits it is given
    EA = L / _tip_compliance(fus, K, 0)
    assert EA == pytest.approx(t["Longitudinal bending stiffness"] / 0.75**2, rel=5e-3)


def test_fuselage_free_free_modes(fuselage_modes):
    fus, K, M, r, labels = fuselage_modes
    assert r.n_rigid == 6
    # the automatic detection agrees: six near-zero frequencies
    auto = modes.solve_modes(K, M, 8)
    assert auto.n_rigid == 6
    assert np.all(auto.freq_hz[:6] < 1e-2)
    f = r.freq_hz[6:]
    lab = labels[6:]
    print("\ncruiser fuselage free-free elastic modes:")
    for fi, li in zip(f, lab):
        print(f"  {fi:8.3f} Hz  {li}")
    # first elastic mode: vertical (longitudinal) bending; then torsion; lateral bending in the
    # first four - the three mode types of seed 5.1.1
    assert lab[0] == "vertical bending"
    assert "torsion" in lab[:4] and "lateral bending" in lab[:4]
    # torsion of a uniform free-free shaft (GJ and Ix are uniform): f = 1/(2L) sqrt(GJ/Ix)
    ft = f[lab.index("torsion")]
    assert ft == pytest.approx(np.sqrt(4.74e9 / 3280.0) / (2 * 30.4), rel=1e-3)
    # mesh convergence, 20 vs 40 elements per half: bending (h^4) to 1e-6, torsion (h^2) 1e-3
    f20 = modes.solve_modes(*beam.cruiser_fuselage(20).assemble(), 10, n_rigid=6).freq_hz[6:]
    bend = [i for i in range(4) if "bending" in lab[i]]
    assert np.allclose(f20[bend], f[bend], rtol=1e-6)
    assert np.allclose(f20[:4], f[:4], rtol=1e-3)
    # consistency of the two bending planes with the stiffness ratio: lateral/vertical ~ sqrt(8)
    fv, fl = f[lab.index("vertical bending")], f[lab.index("lateral bending")]
    assert fl / fv == pytest.approx(np.sqrt(5.06e10 / 6.32e9), rel=1e-6)


# ---------------------------------------------------------------------------- IC3X body
def test_ic3x_body_reproduces_table_5_3():
    """The beam with the fins lumped reproduces the mass properties the systems fly with (seed
    Table 5.3's reserve-fuel column, builders/ic3x_flight.py), on the aero mesh's radius."""
    from hsv_cosim.builders.geometry import ic3x
    from hsv_cosim.builders.ic3x_flight import MASS_PROPERTIES
    mass_t, x_cg, Ix, Iy = MASS_PROPERTIES["reserve_fuel"]
    b = beam.ic3x_body(40, include_fin_masses=True)
    _, M = b.assemble()
    R = b.rigid_body_vectors()
    G = R.T @ (M @ R)
    mass = G[0, 0]
    assert mass == pytest.approx(mass_t, rel=1e-9)
    first = R[:, 0] @ (M @ _x_field(b))              # sum m x (x = -station)
    station_cg = -first / mass
    # fins are lumped at the shaft node while the fit placed them at their own CG: ~1 mm
    assert station_cg == pytest.approx(x_cg, abs=3e-3)
    Iy_nose = G[4, 4]                                # about the nose (origin)
    Iy_cg = Iy_nose - mass * station_cg**2
    assert Iy_cg == pytest.approx(Iy, rel=5e-3)
    assert G[3, 3] == pytest.approx(Ix, rel=1e-9)
    # one geometry: the beam's section radius is the OML's at every element midpoint
    s = b.info["stations"]
    np.testing.assert_array_equal(b.info["radius"], ic3x.radius(0.5 * (s[1:] + s[:-1])))
    assert b.info["radius"][-1] == ic3x.R_CYL


def _x_field(model):
    v = np.zeros(model.ndof)
    v[0::6] = model.nodes[:, 0]
    return v


def test_ic3x_body_modes_reported():
    b = beam.ic3x_body(40)
    K, M = b.assemble()
    r = modes.solve_modes(K, M, 6 + 8, rigid_vectors=b.rigid_body_vectors())
    labels, _ = modes.classify_frame_modes(r.phi, M, n_rigid=6)
    print("\nIC3X body beam (fins excluded) free-free elastic modes:")
    for fi, li in zip(r.freq_hz[6:], labels[6:]):
        print(f"  {fi:8.2f} Hz  {li}")
    f = r.freq_hz[6:]
    # axisymmetric: the bending modes come in equal pairs
    assert f[0] == pytest.approx(f[1], rel=1e-8)
    assert {labels[6], labels[7]} == {"vertical bending", "lateral bending"}
    # the seed reports its whole-vehicle modes (1st-3rd bending, 1st extension...) between 1 and
    # 200 Hz: our first body bending sits inside that band
    assert 1.0 < f[0] < 200.0


# ---------------------------------------------------------------------------- IC3X fin
def test_ic3x_fin_geometry_and_thickness():
    f = plate.ic3x_fin(24, 12)
    g = plate.IC3X_FIN
    assert g["span"] == pytest.approx(0.2342, abs=2e-4)
    x, y = f.nodes.T
    assert y.max() == pytest.approx(g["span"])
    tip = np.isclose(y, g["span"])
    assert x[tip].min() == pytest.approx(0.864 - 0.304) and x[tip].max() == pytest.approx(0.864)
    root = np.isclose(y, 0.0)
    assert x[root].max() - x[root].min() == pytest.approx(0.864)
    xi, eta = f.info["xi_eta"].T
    mid = np.isclose(xi, 0.5)
    c = 0.864 + (0.304 - 0.864) * eta
    assert np.allclose(f.thickness[mid], 0.05 * c[mid])
    assert np.allclose(f.thickness[np.isclose(xi, 0.0)], g["t_min"])
    # band clamp: the root nodes within 10 cm of the shaft, all five DOFs each
    band = f.info["band_nodes"]
    assert np.all(np.abs(x[band] - 0.518) <= 0.1 + 1e-12) and len(band) >= 3
    assert len(f.info["fixed"]) == 5 * len(band)
    # mass: the FE plate and the integral used by the body-beam fit agree (mesh: 1 %)
    mp = beam.ic3x_fin_mass_properties()
    assert f.total_mass() == pytest.approx(mp["mass"], rel=0.01)


@pytest.fixture(scope="module")
def fin_modes():
    out = {}
    for root in ("band", "root"):
        for n in ((24, 12), (48, 24)):
            f = plate.ic3x_fin(*n, root=root)
            K, M = f.assemble()
            free = np.setdiff1d(np.arange(f.ndof), f.info["fixed"])
            out[root, n] = modes.solve_modes(K, M, 6, free=free).freq_hz
    f = plate.ic3x_fin(24, 12, root="shaft")
    Ks, Ms, _ = plate.fin_with_shaft(f)
    out["shaft"] = modes.solve_modes(Ks, Ms, 6).freq_hz
    return out


def test_ic3x_fin_first_modes(fin_modes):
    print("\nIC3X fin (CC-QISO at 293 K), first six frequencies [Hz]:")
    for k, v in fin_modes.items():
        print(f"  {str(k):22s} " + " ".join(f"{x:8.1f}" for x in v))
    coarse, fine = fin_modes["band", (24, 12)], fin_modes["band", (48, 24)]
    # mesh convergence of the first two modes between 24 x 12 and 48 x 24 (DKT ~h^2; the ends of
    # the clamped band and the thin edges slow it, so 2 % rather than the plates' 1 %); the third
    # root-clamped mode moves 3 % between these meshes (reported, not asserted)
    assert np.allclose(coarse[:3], fine[:3], rtol=0.02)
    assert np.allclose(fin_modes["root", (24, 12)][:2], fin_modes["root", (48, 24)][:2],
                       rtol=0.02)
    # support stiffness ordering: flexible shaft < root band < whole root clamped
    assert fin_modes["shaft"][0] < fine[0] < fin_modes["root", (48, 24)][0]


# ---------------------------------------------------------------------------- control surface
def test_cruiser_control_surface_builds_and_vibrates():
    cs = plate.cruiser_control_surface()
    K, M = cs.assemble()
    free = np.setdiff1d(np.arange(cs.ndof), cs.info["fixed"])
    r = modes.solve_modes(K, M, 6, free=free)
    print(f"\ncruiser control surface (smeared, mass {cs.total_mass():.0f} kg): "
          + " ".join(f"{x:.2f}" for x in r.freq_hz) + " Hz")
    assert np.all(r.freq_hz > 0) and np.all(np.diff(r.freq_hz) >= 0)
    # smeared section at mid-chord of the root: skins at +-d/2 plus spar webs (spanwise, D_yy)
    # and stiffener webs (chordwise, D_xx); twist only from the skins
    g = plate.CRUISER_CONTROL_SURFACE
    xi, eta = cs.info["xi_eta"].T
    k = np.flatnonzero(np.isclose(xi, 0.5) & np.isclose(eta, 0.0))[0]
    d = g["t_over_c"] * g["root_chord"]
    Q = materials.TI834.plane_stress()
    E = materials.TI834.E()
    skin = g["skin_thickness"] * d**2 / 2 * Q
    web = E * g["web_thickness"] * d**3 / 12
    assert cs.D[k, 1, 1] == pytest.approx(skin[1, 1] + web / (g["root_chord"] / 24), rel=1e-12)
    assert cs.D[k, 0, 0] == pytest.approx(skin[0, 0] + web / (g["span"] / 20), rel=1e-12)
    assert cs.D[k, 2, 2] == pytest.approx(skin[2, 2], rel=1e-12)


# ---------------------------------------------------------------------------- materials
def test_materials():
    cc = materials.CC_QISO
    assert cc.rho == 1650.0 and cc.nu == 0.21                     # seed Table 5.5
    assert materials.TI6AL4V.rho == 5199.4 and materials.TI6AL4V.nu == 0.31
    assert cc.E(293.15) == pytest.approx(70e9)
    assert cc.E(1273.15) > cc.E(293.15) > cc.E(2773.15)
    assert cc.E(5000.0) == cc.E(2773.15)                           # held, not extrapolated
    assert materials.TI6AL4V.E(700.0) < materials.TI6AL4V.E(293.15)
    assert cc.thermal_strain(cc.T_ref) == 0.0
    assert cc.thermal_strain(1273.15) == pytest.approx(2.0e-6 * 980.0)
    assert np.allclose(cc.E(np.array([293.15, 1273.15])), [70e9, 77e9])
    for m in materials.MATERIALS.values():
        assert m.sources
