"""Thermoelastic fin stiffness and its surrogates (issue 5 item 3 and its "Thermal softening"
test; seed 2.8, 3.1-3.2, 6.2.7).

What is checked, and against what:
* uniform heating with free thermal expansion (statically determinate in-plane support) gives no
  thermal stress, and every frequency, of the full FE model and of the reduced model on the fixed
  reference modes, scales with sqrt(E(T)/E(T_ref)) to round-off (1e-9);
* a compatible (linear) temperature field with constant alpha gives no stress either; a clamped
  ('band') root compresses the root under uniform heating;
* the geometric stiffness against the classical buckling load of a simply supported square plate
  in uniaxial compression, N_cr = 4 pi^2 D / b^2 (Timoshenko & Gere), within 1 % on 12 x 12;
* the thermal-moment load against the exact free-plate solution of a uniform through-thickness
  temperature difference (spherical curvature alpha dT / t, hot side convex) to round-off;
* the fast modal projection equals Phi^T K* Phi assembled by the sparse FE route (1e-12);
* a thermal-gradient state: the geometric-stiffness change computed directly by the FE model is
  reproduced by every surrogate within its stated (held-out) error, and the hybrid surrogates
  (exact material part + surrogate of K_sigma) resolve it (error < 5 % of the change);
* the exported kriging models, evaluated in numpy, equal SMT's predictions to 1e-10 (relative to
  each output's magnitude) for every trend with the five pow_exp/abs_exp/squar_exp/matern
  correlations, and to the predictor's own rounding (which SMT's batch and single-point calls
  do not beat either) for squar_sin_exp, whose fits are ill-conditioned here; all 18 survive a
  save/load round trip;
* the SVD surrogate's error at its training points equals (to 1e-9) the training error it
  states, which is never below its stated truncation error;
* a thermal coordinate far outside the training range is flagged with its distance.
Everything runs on the coarse fin (12 x 6 mesh, 5 modes, 50 training and 100 test samples).
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from hsv_cosim.builders.structures import materials, plate, surrogates as sg, thermoelastic as th
from hsv_cosim.fmus.physics import surrogate_eval as se

T_REF = materials.T_REF
CC = materials.CC_QISO


@pytest.fixture(scope="module")
def fin():
    return th.fin_thermoelastic(n_chord=12, n_span=6, n_modes=5)


@pytest.fixture(scope="module")
def data(fin):
    train = sg.make_samples(fin.gen, 50, seed=1)
    test = sg.make_samples(fin.gen, 100, seed=2)
    return train, test, fin.gen.output_scale(train.Y)


@pytest.fixture(scope="module")
def surrogate_set(fin, data):
    """Surrogates with their stated (held-out) errors."""
    train, test, scale = data
    mat = fin.gen.material_part()
    models = {
        "svd deg 2": sg.fit_svd(train, 2, scale=scale),
        "ls deg 2": sg.fit_least_squares(train, 2),
        "hybrid svd deg 2": sg.fit_hybrid(train, mat, "svd", degree=2, scale=scale),
    }
    try:
        import smt  # noqa: F401
    except ImportError:
        pass
    else:
        models["kriging quadratic/matern52"] = sg.fit_kriging(train, "quadratic", "matern52",
                                                              n_start=3)[0]
        models["hybrid kriging quadratic/matern52"] = sg.fit_hybrid(
            train, mat, "kriging", poly="quadratic", corr="matern52", n_start=3)
    for m in models.values():
        sg.validate(m, test, scale)
    return models


# ----------------------------------------------------------------------------------------------
# Thermal softening
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("T", [773.15, 1273.15, 1773.15, 2273.15])
def test_uniform_heating_scales_frequencies_with_sqrt_E(fin, T):
    te = fin.te
    Tn = np.full(fin.model.n_nodes, T)
    st = te.membrane_state(Tn)
    n_scale = te.E_ref * float(CC.thermal_strain(T)) * te.t_e.max()   # fully restrained N
    assert np.abs(st.N).max() < 1e-9 * n_scale                         # free expansion
    ratio = math.sqrt(float(CC.E(T)) / te.E_ref)
    f_ref = fin.modes.freq_hz
    full = te.modes(Tn, len(f_ref)).freq_hz
    np.testing.assert_allclose(full / f_ref, ratio, rtol=1e-9, atol=0)
    k, f, _ = fin.gen.from_temperature(Tn)
    np.testing.assert_allclose(th.reduced_frequencies(k) / f_ref, ratio, rtol=1e-12, atol=0)
    # no through-thickness dT: the in-plane thermal load does not reach the bending modes
    assert np.abs(f).max() < 1e-12 * np.abs(te.thermal_load(Tn)).max()
    # CC-QISO stiffens up to 1273 K (E x 1.10) and softens above (x 0.95 at 2273 K)
    assert (ratio > 1.0) == (T <= 1773.15)


def test_compatible_field_stress_is_discretisation_error_and_a_clamped_root_is_not(fin):
    """A linear temperature field with constant alpha is stress-free in the continuum under the
    determinate support; the CST cannot represent its quadratic displacements, so the computed
    stress is an O(h) discretisation error (measured 6.3 %, 3.4 %, 1.6 % of the fully
    restrained value on 12x6, 24x12, 48x24). A clamped ('band') root compresses the root."""
    mat = dataclasses.replace(CC, alpha_table=((T_REF, 2.0e-6),), E_table=((T_REF, 70e9),))
    spurious = []
    for nc, ns in ((12, 6), (24, 12), (48, 24)):
        model = plate.ic3x_fin(nc, ns)
        x, y = model.nodes.T
        te = th.ThermoelasticPlate(model, mat)
        n_scale = 70e9 * 2e-6 * 1000.0 * te.t_e.max()
        spurious.append(np.abs(te.membrane_state(T_REF + 300 + 800 * x + 1500 * y).N).max()
                        / n_scale)
    assert spurious[-1] < 0.02
    assert spurious[1] / spurious[2] > 1.7 and spurious[0] > spurious[1]   # first order
    te_band = th.ThermoelasticPlate(fin.model, mat, inplane="band")
    st = te_band.membrane_state(np.full(fin.model.n_nodes, T_REF + 500.0))
    # elements with an edge on the clamped band cannot grow along it: compressed in x
    on_band = np.isin(fin.model.tris, fin.model.info["band_nodes"]).sum(axis=1) >= 2
    restrained = 70e9 * 2e-6 * 500.0 * te_band.t_e[on_band] / (1 - CC.nu)
    assert np.all(st.N[on_band, 0] < -0.3 * restrained)
    free_st = th.ThermoelasticPlate(fin.model, mat).membrane_state(
        np.full(fin.model.n_nodes, T_REF + 500.0))
    assert np.abs(free_st.N).max() < 1e-9 * restrained.max()            # determinate: none


def test_geometric_stiffness_buckling_of_simply_supported_square_plate():
    E, nu, h, n = 70e9, 0.3, 0.01, 12
    mat = dataclasses.replace(CC, nu=nu, E_table=((T_REF, E),))
    nodes, tris = plate.rectangle_mesh(1.0, 1.0, n, n)
    A, D, m = plate.isotropic_section(E, nu, np.full(len(nodes), h), 2700.0)
    pm = plate.PlateModel(nodes, tris, A, D, m)
    x, y = pm.nodes.T
    ex = np.flatnonzero(np.isclose(x, 0) | np.isclose(x, 1))
    ey = np.flatnonzero(np.isclose(y, 0) | np.isclose(y, 1))
    fixed = np.concatenate([plate.fixed_dofs(pm, ex, ("w", "rx")),
                            plate.fixed_dofs(pm, ey, ("w", "ry")),
                            plate.fixed_dofs(pm, range(pm.n_nodes), ("u", "v"))])
    te = th.ThermoelasticPlate(pm, mat, fixed=fixed,
                               inplane_fixed=plate.fixed_dofs(pm, [0], ("u", "v")))
    free = te.free
    K = te.stiffness_E(T_REF)[free][:, free].tocsc()
    Kg = te.geometric_stiffness(np.tile([-1.0, 0.0, 0.0], (len(pm.tris), 1)))
    mu = spla.eigsh(-Kg[free][:, free].tocsc(), k=1, M=K, which="LA",
                    v0=np.ones(len(free)), return_eigenvectors=False)  # mu = 1 / N_cr
    n_cr = 1.0 / mu.max()
    D0 = E * h**3 / (12 * (1 - nu**2))
    assert abs(n_cr / (4 * np.pi**2 * D0) - 1.0) < 0.01                  # measured -0.45 %


def test_thermal_moment_of_a_free_plate_gives_the_exact_spherical_curvature():
    E, h, dT = 70e9, 0.02, 40.0
    nodes, tris = plate.rectangle_mesh(0.6, 0.4, 6, 4)
    A, D, m = plate.isotropic_section(E, CC.nu, np.full(len(nodes), h), CC.rho)
    pm = plate.PlateModel(nodes, tris, A, D, m)
    mat = dataclasses.replace(CC, E_table=((T_REF, E),))
    corners = [0, 4, 30]                                  # nodes (0, 0), (0, .4), (.6, 0)
    te = th.ThermoelasticPlate(pm, mat, fixed=plate.fixed_dofs(pm, corners, ("w",)),
                               inplane_fixed=plate.fixed_dofs(pm, [0], ("u", "v")))
    T = np.full(pm.n_nodes, 900.0)
    F = te.thermal_load(T, np.full(pm.n_nodes, dT))
    K = te.stiffness_E(T)
    ben = np.setdiff1d(np.concatenate([np.arange(pm.n_nodes) * 5 + k for k in (2, 3, 4)]),
                       te.fixed)
    w = np.zeros(pm.ndof)
    w[ben] = np.linalg.solve(K[ben][:, ben].toarray(), F[ben])
    kappa = -float(th.tangent_expansion(mat, 900.0)) * dT / h          # w_xx = w_yy = kappa
    x, y = pm.nodes.T
    # exact: w = kappa (x^2 + y^2)/2 + a + b x + c y, with w = 0 at the three corners
    P = np.column_stack([np.ones(3), x[corners], y[corners]])
    a, b, c = np.linalg.solve(P, -kappa * (x[corners] ** 2 + y[corners] ** 2) / 2)
    w_ex = kappa * (x**2 + y**2) / 2 + a + b * x + c * y
    s = np.abs(w_ex).max()
    np.testing.assert_allclose(w[2::5], w_ex, rtol=0, atol=1e-9 * s)
    np.testing.assert_allclose(w[3::5], kappa * y + c, rtol=0, atol=1e-9 * s)      # rx = w_y
    np.testing.assert_allclose(w[4::5], -(kappa * x + b), rtol=0, atol=1e-9 * s)   # ry = -w_x
    assert kappa < 0 and w_ex[np.argmin(np.abs(x - 0.3) + np.abs(y - 0.2))] > 0   # hot side convex


def test_modal_projection_equals_the_sparse_fe_route(fin):
    for c in ([0, 0, 0, 0, 0], [500, 200, 100, 300, 30], [1000, 300, 200, 400, -50]):
        k, f = fin.gen(np.asarray(c, float))
        kd, fd = fin.gen.direct(np.asarray(c, float))
        assert np.abs(k - kd).max() < 1e-12 * np.abs(kd).max()
        assert np.abs(f - fd).max() <= 1e-12 * max(np.abs(fd).max(), 1.0)
    k0, _ = fin.gen(np.zeros(5))
    np.testing.assert_allclose(k0, np.diag(fin.modes.omega**2), rtol=0,
                               atol=1e-10 * fin.modes.omega[-1] ** 2)


def test_material_part_is_exact(fin, data):
    _, test, scale = data
    mat = fin.gen.material_part()
    for c in test.C[:10]:
        kE, _, f = fin.gen.parts(c)
        np.testing.assert_allclose(mat.predict(c), se.pack(kE, f), rtol=0, atol=1e-12 * scale.max())


# ----------------------------------------------------------------------------------------------
# Surrogates
# ----------------------------------------------------------------------------------------------
def test_lhs_is_reproducible_and_stratified():
    lo, hi = np.array([0.0, -50.0]), np.array([1000.0, 50.0])
    a = sg.lhs(lo, hi, 20, seed=7)
    np.testing.assert_array_equal(a, sg.lhs(lo, hi, 20, seed=7))
    z = (a - lo) / (hi - lo)
    for j in range(2):
        assert sorted(np.floor(z[:, j] * 20).astype(int)) == list(range(20))


def test_thermal_gradient_geometric_stiffness_reproduced_within_stated_error(fin, data,
                                                                              surrogate_set):
    _, _, scale = data
    c = np.array([500.0, 300.0, 0.0, 400.0, 0.0])       # chordwise gradient + LE hot spot
    T, _ = fin.basis.temperature(c)
    K, KE, Ks, st = fin.te.stiffness(T)                  # direct FE: K* = K_E + K_sigma
    phi = fin.modes.phi
    ks = phi.T @ (Ks @ phi)
    k_fe = phi.T @ (K @ phi)
    np.testing.assert_allclose(ks, fin.gen.parts(c)[1], rtol=0, atol=1e-12 * np.abs(k_fe).max())
    nk = 15
    change = np.max(np.abs(se.pack(ks, np.zeros(5))[:nk]) / scale[:nk])
    assert change > 5e-3                                 # a real geometric-stiffness change
    for name, m in surrogate_set.items():
        err = np.max(np.abs(m.predict(c)[:nk] - se.pack(k_fe, np.zeros(5))[:nk]) / scale[:nk])
        stated = m.meta["test_errors"]["k_max_rel"]
        assert err <= stated, (name, err, stated)
        if name.startswith("hybrid"):
            assert err < 0.05 * change, (name, err, change)
            assert stated < 0.1 * change, (name, stated, change)


def test_held_out_errors(surrogate_set):
    e = {k: m.meta["test_errors"] for k, m in surrogate_set.items()}
    # measured at this setup: svd/ls deg 2 k_max 1.3e-2, kriging 7.5e-3, hybrids 3e-4
    for k, v in e.items():
        bound = 1e-3 if k.startswith("hybrid") else 3e-2
        assert v["k_max_rel"] < bound, (k, v)
        assert v["freq_max_rel"] < bound, (k, v)


def test_exported_kriging_equals_smt_for_all_combinations(data, tmp_path):
    pytest.importorskip("smt")
    train, test, _ = data
    for poly in sg.KRIGING_TRENDS:
        for corr in sg.KRIGING_CORRELATIONS:
            model, smts, groups = sg.fit_kriging(train, poly, corr, n_start=1)
            y_smt = sg.smt_predict(smts, groups, test.C, train.Y.shape[1])
            y_np = model.predict(test.C)
            ref = np.abs(y_smt).max(axis=0)
            # equal to the rounding of the predictor itself (SMT's batch and single-point calls
            # differ by as much: measured <= 15 x the roundoff scale)
            roundoff = model.roundoff(test.C)
            assert np.all(np.abs(y_np - y_smt) <= 1e-10 * ref + 64 * roundoff), (poly, corr)
            if corr != "squar_sin_exp":        # ill-conditioned here (roundoff ~1e-3 of scale)
                assert np.all(np.abs(y_np - y_smt) <= 1e-10 * ref), (poly, corr)
            path = tmp_path / f"krg_{poly}_{corr}.npz"
            model.save(path)
            back = se.load(path)
            np.testing.assert_array_equal(back.predict(test.C), y_np)
            one = model.predict(test.C[0])                   # single-point path
            assert np.all(np.abs(one - y_smt[0]) <= 1e-10 * ref + 64 * roundoff[0])


def test_hybrid_and_polynomial_round_trip(surrogate_set, data, tmp_path):
    _, test, _ = data
    for name, m in surrogate_set.items():
        path = tmp_path / (name.replace(" ", "_").replace("/", "_") + ".npz")
        m.save(path)
        back = se.load(path)
        np.testing.assert_array_equal(back.predict(test.C), m.predict(test.C))
        assert back.meta["stated_error"] == m.meta["stated_error"]
        k, f = back.stiffness(test.C[0])
        assert k.shape == (5, 5) and np.array_equal(k, k.T) and f.shape == (5,)


@pytest.mark.parametrize("degree,n_basis", [(1, 3), (2, 3), (2, 5), (2, None)])
def test_svd_training_error_within_stated_truncation(data, degree, n_basis):
    train, _, scale = data
    m = sg.fit_svd(train, degree, n_basis=n_basis, scale=scale)
    resid = np.linalg.norm((m.predict(train.C) - train.Y) / m.scale)
    stated = m.meta["training_error_fro"]
    assert resid <= stated * (1 + 1e-9) and resid >= stated * (1 - 1e-9)
    assert stated >= m.meta["truncation_error"]
    # the metadata states the r retained singular values of the scaled, centred sample matrix
    # and the truncation error of the discarded ones: checked against an SVD of our own (the
    # same LAPACK routine; 1e-12 of sigma_1 is 1e4 x eps)
    r = m.meta["n_basis"]
    own = np.linalg.svd(((train.Y - m.mean) / m.scale).T, compute_uv=False)
    np.testing.assert_allclose(m.meta["singular_values"], own[:r], rtol=0, atol=1e-12 * own[0])
    assert math.isclose(m.meta["truncation_error"], float(np.sqrt(np.sum(own[r:] ** 2))),
                        rel_tol=1e-9, abs_tol=1e-12 * own[0])
    ls = sg.fit_least_squares(train, degree)
    # differs from least squares by at most the truncation (in scaled units)
    d = np.linalg.norm((m.predict(train.C) - ls.predict(train.C)) / m.scale)
    assert d <= m.meta["truncation_error"] * (1 + 1e-9) + 1e-9


def test_untruncated_svd_regression_is_least_squares(data):
    train, test, scale = data
    m = sg.fit_svd(train, 2, n_basis=train.Y.shape[1], scale=scale)
    assert m.meta["truncation_error"] == 0.0
    ls = sg.fit_least_squares(train, 2)
    np.testing.assert_allclose(m.predict(test.C), ls.predict(test.C), rtol=0,
                               atol=1e-9 * np.abs(test.Y).max())


def test_far_outside_coordinate_is_flagged(surrogate_set, fin, tmp_path):
    lo, hi = fin.basis.lower, fin.basis.upper
    m = surrogate_set["hybrid svd deg 2"]
    m.save(tmp_path / "h.npz")
    ev = se.load(tmp_path / "h.npz")
    inside = ev.check(0.5 * (lo + hi))
    assert inside.inside and inside.distance == 0.0 and inside.worst == -1
    c = 0.5 * (lo + hi)
    c[0] = 5000.0                                        # uniform rise 5000 K, box [0, 1000]
    chk = ev.check(c)
    assert not chk.inside and chk.worst == 0
    assert chk.distance == pytest.approx(4000.0) and chk.scaled_distance == pytest.approx(4.0)
    assert "uniform" in chk.message(list(fin.basis.names))
    c2 = c.copy()
    c2[4] = -150.0                                       # through-thickness box [-50, 50]
    chk2 = ev.check(c2)
    assert chk2.distance == pytest.approx(math.hypot(4000.0, 100.0)) and chk2.worst == 0
    assert not ev.check(np.full(5, np.nan)).inside
    edge = hi.copy()
    assert ev.check(edge).inside and not ev.check(edge * (1 + 1e-3)).inside
    assert ev.check(edge * (1 + 1e-3), tol=1e-2).inside
