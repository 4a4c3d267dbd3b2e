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

from hsv_cosim.builders import catalog, packaging, thermal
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


# ----------------------------------------------------------------------------- the FMU
@pytest.fixture(scope="module")
def sample_fmu(tmp_path_factory):
    return packaging.build_fmu(catalog.UNSHIPPED["ThermalRomSample"],
                               tmp_path_factory.mktemp("thermal_rom"))


def test_fmu_equals_physics(sample_fmu):
    """The FMU run standalone (FMPy) under the case's station fluxes gives the physics
    function's trajectory: the same steps, to the fixed-point tolerance (1e-6 K)."""
    from fmpy import simulate_fmu
    _, x, _ = sc.stations(sc.mesh())
    q = sc.flux_624(x)
    res = simulate_fmu(str(sample_fmu), stop_time=37.5, output_interval=0.25, step_size=0.125,
                       start_values={f"q[{j + 1}]": float(v) for j, v in enumerate(q)},
                       output=[f"a[{j + 1}]" for j in range(5)] + ["out_of_range"])
    model = sc.property_selection().best["svd"].model
    b = sc.basis()
    ref = b.project(sc.rom_run(model).T).T              # the physics function's coordinates
    got = np.column_stack([res[f"a[{j + 1}]"] for j in range(5)])
    np.testing.assert_allclose(got, ref[:len(got)], atol=1e-5)
    assert not res["out_of_range"].any()


def test_out_of_range_flag(sample_fmu):
    """Fluxes far beyond the case push the coordinates out of the training box: the flag and
    the excess say so, a warning is logged, and the FMU goes on to the end of the case with the
    properties held at the nearest trained point (extrapolated, they stopped the fixed point
    converging at 1.25 s and every later step was fmi2Discard: the seed found extrapolation
    diverges). The excess grows with the cooling, the temperatures stay physical."""
    from fmpy import simulate_fmu
    logged = []
    res = simulate_fmu(str(sample_fmu), stop_time=37.5, step_size=0.125, debug_logging=False,
                       start_values={f"q[{j + 1}]": -3e5 for j in range(10)},
                       output=["out_of_range", "range_excess", "T_min[2]", "iterations"],
                       logger=lambda *args: logged.append(args[-1]))
    assert res["time"][-1] == pytest.approx(37.5)
    assert res["out_of_range"][-1] and res["range_excess"][-1] > 1.0
    assert np.all(np.diff(res["range_excess"][res["out_of_range"]]) >= -1e-9)
    assert 200.0 < res["T_min[2]"][-1] < 1260.0
    assert res["iterations"].max() <= 10
    text = [m.decode() if isinstance(m, bytes) else str(m) for m in logged]
    assert sum("training box" in m and "nearest trained point" in m for m in text) == 1, text
