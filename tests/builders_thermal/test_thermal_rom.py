"""POD thermal ROM, property ROMs and the thermal ROM FMU (issue 11, deliverables 4-5).

References outside the ROM code: the FE conduction of ``builders.thermal`` (another engineer's
full-order model) and, for the POD, the definition (2.77) evaluated directly on the matrices.
The seed's Table 6.5 (final RMSE: no property ROM 167.7 K, SVD 2.2 K, least squares 2.2 K,
kriging 2.8 K) is the bar for ours, on the layered-slab stand-in for the substructure
(``builders/thermal_rom/sample_case.py``).
"""
from __future__ import annotations

import time

import numpy as np
import pytest

from hsv_cosim.builders import thermal
from hsv_cosim.builders.structures.materials import ThermalMaterial
from hsv_cosim.builders.thermal.boundary import Flux
from hsv_cosim.builders.thermal.transient import solve_transient
from hsv_cosim.builders.thermal_rom import pod, property_roms, sample_case as sc
from hsv_cosim.builders.thermal_rom.galerkin import GalerkinProjection
from hsv_cosim.fmus.physics import thermal_rom as tr

SEED_TABLE_6_5 = {"none": 167.7, "svd": 2.2, "ls": 2.2, "kriging": 2.8}   # K, final RMSE


def rmse(a, b):
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


# ---------------------------------------------------------------------------------------- POD
def test_pod_truncation_error_is_2_77():
    """The truncation error the basis states is (2.77) computed from the matrices, it meets the
    energy tolerance with the fewest modes, and all modes reproduce the snapshots exactly."""
    rng = np.random.default_rng(3)
    A = 300.0 + rng.standard_normal((200, 6)) @ np.diag([50, 10, 3, 1, 0.1, 0.01]) \
        @ rng.standard_normal((6, 40))
    for tol in (1e-2, 1e-4, 1e-6, 1e-8):
        b = pod.pod(A, T_ref=300.0, energy_tol=tol)
        D = A - 300.0
        direct = np.linalg.norm(D - b.phi @ (b.phi.T @ D)) ** 2 / np.linalg.norm(D) ** 2
        assert b.truncation_error == pytest.approx(direct, rel=1e-8, abs=1e-15)
        assert b.truncation_error <= tol
        if b.n_modes > 1:
            assert pod.relative_energy_lost(b.sigma, b.n_modes - 1) > tol
        np.testing.assert_allclose(b.phi.T @ b.phi, np.eye(b.n_modes), atol=1e-12)
    full = pod.pod(A, T_ref=300.0, n_modes=6)
    np.testing.assert_allclose(full.reconstruct(full.coordinates), A, atol=1e-9)


# ------------------------------------------------------------------- ROM against the FE model
def _constant_slab():
    mats = [ThermalMaterial.constant("metal", 50.0, 8000.0, 500.0),
            ThermalMaterial.constant("insulator", 0.5, 300.0, 1000.0)]
    return thermal.layered_slab([(mats[0], 0.01, 6), (mats[1], 0.01, 6)], 0.04, 8)


def test_rom_with_constant_properties_matches_fe():
    """Constant materials make the FE model linear: the Galerkin ROM then differs from the FE
    solution it was built from only by the truncation (all modes: round-off; the error falls
    as modes are added)."""
    m = _constant_slab()
    times = np.linspace(0.0, 20.0, 41)
    q = 5e4
    _, T = solve_transient(m, 400.0, times, [Flux("top", q)], scheme="cn", dt=0.5, tol=1e-9)
    F = thermal.boundary_flux_vector(m, "top", q)
    errs = []
    for n in (2, 4, 8, None):
        b = pod.pod(T.T, T_ref=400.0, n_modes=n, energy_tol=1e-14)
        g = GalerkinProjection(lambda T_: thermal.assemble(m, T_), b)
        C, K, gr = g.properties(np.zeros(b.n_modes))
        props = lambda a, C=C, K=K, gr=gr: (C, K, gr)        # noqa: E731 (constant)
        a = tr.integrate(np.zeros(b.n_modes), g.load(F), 0.5, 40, props, tol=1e-12)
        errs.append(rmse(b.reconstruct(a.T).T, T))
    print("constant-property ROM RMSE against FE for 2, 4, 8, all modes:", errs)
    # (2.77) at 1e-14: the residual is the truncation of the last, round-off-sized modes
    assert errs[-1] < 1e-4
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.05


# ------------------------------------------------------------------- property ROMs (seed 6.3)
def test_poly_features_are_the_monomials_bit_for_bit():
    """The property ROMs' features (surrogate_eval.poly_features, evaluated every fixed-point
    iteration of the FMU) are exactly the products of each term's variables taken left to
    right, in the order of monomial_terms, for every degree the trainers use (0-6)."""
    from functools import reduce
    from hsv_cosim.fmus.physics import surrogate_eval as se
    rng = np.random.default_rng(5)
    for nx in (1, 3, 5):
        z = rng.uniform(-1.5, 1.5, (4, nx))
        for degree in range(7):
            terms = se.monomial_terms(nx, degree)
            ref = np.array([[reduce(lambda p, v: p * row[v], t, 1.0) for t in terms]
                            for row in z])
            got = se.poly_features(z, degree)
            assert got.shape == (4, se.n_monomials(nx, degree)) and np.array_equal(got, ref)
            assert np.array_equal(se.poly_features(z[0], degree), ref[:1])


def test_property_rom_held_out_errors_and_selection():
    """Every candidate's held-out normalised L-inf error is stated; the selection per method
    and overall is the smallest; the best SVD and least-squares models are accurate to 1 % of
    the entry scale on the sample case (the seed's Figure 6.43: ~1e-2 at n > 100)."""
    sel = sc.property_selection()
    for method in ("svd", "ls"):
        errs = [c.errors["max_rel"] for c in sel.candidates if c.method == method]
        assert sel.best[method].errors["max_rel"] == min(errs)
        assert sel.best[method].errors["max_rel"] < 1e-2
        assert sel.best[method].model.meta["stated_error"] == min(errs)
    assert sel.overall.errors["max_rel"] == min(c.errors["max_rel"] for c in sel.best.values())


def test_property_rom_error_falls_with_training_size():
    """The best SVD and least-squares errors against the training-set size (seed Figures
    6.42/6.43: a steady decline, flattening once the cubic limit is reached)."""
    sizes = (16, 32, 64, 128, 256)
    errs = sc.training_size_errors(sizes)
    print("\nheld-out normalised L-inf error against training size", sizes)
    for method, e in errs.items():
        print(f"  {method:4s}", " ".join(f"{x:.2e}" for x in e))
        assert e[-1] < e[0] / 5
        assert all(b <= a * 1.5 for a, b in zip(e, e[1:]))   # no real rise (LHS noise only)


@pytest.fixture(scope="module")
def kriging_selection():
    """Kriging (SMT KRG, exported to numpy) on 48 LHS samples: two trends, one correlation
    (SMT's training dominates this file's run time)."""
    g = sc.projection()
    lo, hi = sc.training_box(g.basis)
    return property_roms.fit_candidates(g.samples(48, 1, lo, hi), g.samples(64, 2, lo, hi),
                                        methods=("kriging",),
                                        kriging=(("constant", "linear"), ("squar_exp",)),
                                        n_start=1)


def test_kriging_property_rom(kriging_selection):
    errs = [c.errors["max_rel"] for c in kriging_selection.candidates]
    assert len(errs) == 2
    assert kriging_selection.best["kriging"].errors["max_rel"] == min(errs) < 5e-2


# ---------------------------------------------------------------------- the Table 6.5 case
def test_table_6_5(kriging_selection):
    """Final RMSE and run time of the FE, the 5-mode ROM with constant properties (the mean FE
    field's) and with the SVD, least-squares and kriging property ROMs: each no worse than the
    seed's Table 6.5."""
    _, T, _, fe_s = sc.fe_run()
    sel = sc.property_selection()
    models = {"none": sc.constant_properties(), "svd": sel.best["svd"].model,
              "ls": sel.best["ls"].model, "kriging": kriging_selection.best["kriging"].model}
    rows = [("FE", 0.0, fe_s)]
    for key, model in models.items():
        t0 = time.perf_counter()
        Tr = sc.rom_run(model)
        rows.append((key, rmse(Tr[-1], T[-1]), time.perf_counter() - t0))
        assert rows[-1][1] <= SEED_TABLE_6_5[key], rows[-1]
    print("\nTable 6.5 (ours | seed): property ROM, final RMSE [K], run time [s]")
    for key, e, s in rows:
        print(f"  {key:8s} {e:8.3f} K {s:7.2f} s | {SEED_TABLE_6_5.get(key, 0.0):6.1f} K")


def test_rmse_falls_with_modes():
    """SVD property ROMs for 2, 5 and 8 modes (seed Figure 6.48: 0.4 K at 8 modes)."""
    _, T, _, _ = sc.fe_run()
    errs = []
    for n in (2, 5, 8):
        model = sc.property_selection(n, ("svd",)).best["svd"].model
        errs.append(rmse(sc.rom_run(model, n)[-1], T[-1]))
    print("final RMSE for 2, 5, 8 modes:", errs)
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.4


# ------------------------------------------------------------------- the stepping (FMU's)
def test_extrapolated_start_is_exact_for_a_quadratic_trajectory():
    """The fixed point's start extrapolates the last two substeps' rates linearly in time to
    the new substep's midpoint: for a trajectory quadratic in time it is the exact next value,
    with unequal substeps too (the midpoint rates of a quadratic are exact)."""
    a = lambda t: np.array([3.0 - 2.0 * t + 0.7 * t ** 2, 1.5 * t ** 2])   # noqa: E731
    t0, h1, h2, dt = 2.0, 0.3, 0.5, 0.2
    history = np.array([np.append(a(t0) - a(t0 - h1), h1),
                        np.append(a(t0 - h1) - a(t0 - h1 - h2), h2)])
    np.testing.assert_allclose(tr.extrapolated_start(a(t0), dt, history), a(t0 + dt),
                               rtol=1e-13)
    # one substep of history: the rate held (exact for a linear trajectory)
    lin = lambda t: np.array([1.0 + 4.0 * t])   # noqa: E731
    one = np.append(lin(t0) - lin(t0 - h1), h1)[None, :]
    np.testing.assert_allclose(tr.extrapolated_start(lin(t0), dt, one), lin(t0 + dt))
    assert tr.extrapolated_start(a(t0), dt, None) is None
    # advance hands the history on: its last two substeps, newest first
    props = lambda a_: (np.eye(2), np.eye(2), np.zeros(2))   # noqa: E731
    done = tr.advance(np.zeros(2), np.ones(2), 0.3, 0.1, props)
    assert done.history.shape == (2, 3) and np.all(done.history[:, -1] == pytest.approx(0.1))


def test_advance_halves_a_substep_whose_fixed_point_fails():
    """A conductivity that rises steeply with the coordinate (K = 1 + 20 a^2, C = 1, no load):
    the Picard loop of a step of 0.25 s or more from a = 1 does not converge, that of 0.125 s
    does. advance over 1 s halves the failing substeps (the decay then lets longer ones
    converge) and lands within the Crank-Nicolson error of its 0.125-0.5 s substeps (2e-2) of
    the converged solution (1000 steps of 1 ms); with no halving allowed it raises."""
    props = lambda a: (np.eye(1), np.array([[1.0 + 20.0 * a[0] ** 2]]), np.zeros(1))  # noqa
    a0, f = np.array([1.0]), np.zeros(1)
    with pytest.raises(tr.ConvergenceError):
        tr.crank_nicolson_step(a0, f, 0.25, props)
    assert tr.crank_nicolson_step(a0, f, 0.125, props)[1] < tr.MAX_ITERATIONS
    with pytest.raises(tr.ConvergenceError):
        tr.advance(a0, f, 1.0, 1.0, props, halvings=0)
    done = tr.advance(a0, f, 1.0, 1.0, props)
    fine = tr.advance(a0, f, 1.0, 1e-3, props)
    assert 2 <= done.substeps <= 8 and fine.substeps == 1000
    np.testing.assert_allclose(done.a, fine.a, rtol=0, atol=2e-2)
