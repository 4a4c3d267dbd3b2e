"""End to end: the committed vehicle systems match the builders, and the vehicle scenario runs
through the master with the built FMUs."""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from fmpy.util import read_csv

from hsv_cosim.builders.systems import SYSTEMS, write_systems
from hsv_cosim.master.testing import run

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models_xml"


def test_committed_systems_match_a_fresh_build(tmp_path):
    for xml in MODELS.glob("*.modelDescription.xml"):
        shutil.copy(xml, tmp_path / xml.name)
    written = write_systems(tmp_path)
    assert sorted(p.stem for p in written) == sorted(SYSTEMS)
    for p in written:
        committed = MODELS / p.name
        assert committed.read_bytes() == p.read_bytes(), (
            f"{committed} differs from a fresh build: run 'hsv build --models-xml models_xml' and commit models_xml")


def _run_scenario(built, tmp_path, name: str, stop: float, extra_outputs=()):
    """The committed scenario ``name``, cut to ``stop`` seconds, with the session's FMUs, through
    the pytest API users write their integration tests with (hsv_cosim.master.testing)."""
    res = run(MODELS / "scenarios" / f"{name}.toml", results_dir=tmp_path, stop=stop,
              outputs=extra_outputs, fmu_dirs=[Path(built["SixDofBody"]).parent])
    assert res.summary["stop_reached"]
    return res.summary, read_csv(res.csv)


def test_ic3x_rigid_glide_scenario_runs(built, tmp_path):
    _, data = _run_scenario(built, tmp_path, "ic3x_rigid_glide", 0.1)
    assert len(data) == 11
    # 0.1 s of flight at Mach 6, 22.9 km: speed and height barely change, drag slows it
    assert np.all(np.abs(data["body.alt"] - 22900.0) < 5.0)
    assert np.all(np.diff(data["body.V"]) < 0)
    assert np.all(np.abs(data["body.Mach"] - 6.0) < 0.01)
    assert np.all(data["aero.CD"] > 0) and np.all(data["aero.CL"] > 0)  # positive alpha: lift up


def test_ic3x_aeroelastic_scenario_runs(built, tmp_path):
    """The partitioned IC3X: 20 ms from trim; the interface loads and fin deflections are those
    of a fin carrying its share of the trim lift, and the fins are mirrored twins.

    The "x" fins pair up across the plane of symmetry (x-z): fin1 (upper right) with fin4 (upper
    left), fin2 (lower right) with fin3 (lower left); the scenario deflects the right fins by
    +delta and the left ones by -delta (the trim setting in these 20 ms; the doublet, from 0.5 s,
    keeps the same symmetry), and the vehicle flies without sideslip.  So each pair's aero force is mirrored, F_y changing sign, and its
    tip deflection and hinge moment change sign (each fin's normal and hinge axis are built by
    the same right-handed rule from its roll angle, so the mirror image of one fin's frame is the
    other's with the normal reversed).  The pairs are not equal to each other: the angle of
    attack makes the lower fins see more load than the upper ones."""
    fin_outputs = [f"{c}.{q}[{i}]" for k in range(1, 5)
                   for c, q in [("aero_fins", f"F{k}"), (f"struct_fin{k}", "F_root")]
                   for i in (1, 2, 3)]
    fin_outputs += [f"struct_fin{k}.{q}" for k in range(1, 5)
                    for q in ("tip_deflection", "hinge_moment")]
    summary, data = _run_scenario(built, tmp_path, "ic3x_aeroelastic_doublet", 0.02,
                                  fin_outputs + ["body.beta"])
    assert 1.0 <= summary["mean_iterations"]["aeroelastic"] <= 30
    F_aero = {k: np.column_stack([data[f"aero_fins.F{k}[{i}]"] for i in (1, 2, 3)])
              for k in range(1, 5)}
    # near trim the fins' structures hand the body their aero loads (force summation: the
    # resultant from the aero FMUs' root-motion coordinates, turned back to body axes), less
    # the small inertia of the elastic motion: the fin's interface force equals its aero force
    # to 1 % (the aero force is the resultant about x_ref, its force part is the same)
    late = data["time"] > 0.005
    for k in (1, 3):
        F_root = np.column_stack([data[f"struct_fin{k}.F_root[{i}]"] for i in (1, 2, 3)])
        assert np.abs(F_aero[k][late]).max() > 50.0
        np.testing.assert_allclose(F_root[late], F_aero[k][late], rtol=0,
                                   atol=0.01 * np.abs(F_aero[k][late]).max())
    assert np.all(np.abs(data["body.Mach"] - 6.0) < 0.01)
    assert np.abs(data["body.beta"]).max() < 1e-8                 # symmetric flight (rad)
    # The mirror relation holds to round-off: the meshes are mirror-exact (test_geometry), so
    # the pairs differ only by the order of floating-point sums, amplified by the coupling
    # iterations (measured 1e-8 of the values). 1e-6 of the largest value leaves room for
    # another BLAS and is far below what a swapped pairing (upper and lower fins: tip deflections
    # 1.6 % apart, hinge moments 20 %) or a deflection applied to one side would leave.
    mirror = np.array([1.0, -1.0, 1.0])
    for right, left in ((1, 4), (2, 3)):
        F = np.abs(F_aero[right]).max()
        np.testing.assert_allclose(F_aero[left], F_aero[right] * mirror, rtol=0, atol=1e-6 * F)
        for q in ("tip_deflection", "hinge_moment"):
            a, b = data[f"struct_fin{right}.{q}"], data[f"struct_fin{left}.{q}"]
            np.testing.assert_allclose(b, -a, rtol=0, atol=1e-6 * np.abs(a).max())
    tip1 = data["struct_fin1.tip_deflection"]
    assert np.all(np.abs(tip1) < 1e-3) and np.abs(tip1).max() > 1e-6     # small, but deflected
    h1, h2 = (np.abs(data[f"struct_fin{k}.hinge_moment"]).max() for k in (1, 2))
    assert h2 > 1.1 * h1                            # the lower fins carry more: the pairs differ


def test_ic3x_aerothermoelastic_scenario_runs(built, tmp_path):
    """The heated IC3X: 0.03 s (three thermal windows of ten aeroelastic windows each). The
    aerothermal loop closes: the heating FMUs see the thermal ROMs' wall temperatures (the
    tungsten nose near 1400 K after the cruise, so its net flux is far below the cold-wall
    value), the ROMs take the heating's net fluxes, and the structures' thermal inputs are the
    ROMs' coordinates: the fins start from the end of the cruise, about 1470 K, where
    carbon-carbon is stiffer than cold (394 Hz against 385 Hz cold, builders/thermal_vehicle)."""
    extra = ["heat_body.T_w[1]", "struct_fin1.c[1]"]
    summary, data = _run_scenario(built, tmp_path, "ic3x_aerothermoelastic", 0.03, extra)
    assert summary["windows"] == 3
    # explicit, in the plan's order: the aeroelastic loop and the heating take the ROMs' values
    # of the window start, so at each communication point they hold the previous one's
    np.testing.assert_allclose(data["heat_body.T_w[1]"][1:], data["therm_body.T_wall[1]"][:-1],
                               rtol=1e-12)
    np.testing.assert_allclose(data["struct_fin1.c[1]"][1:], data["therm_fin1.a[1]"][:-1],
                               rtol=1e-12)
    assert data["heat_body.T_w[1]"][0] == data["therm_body.T_wall[1]"][0]
    assert np.all((data["therm_body.T_wall[1]"] > 1300.0) & (data["therm_body.T_wall[1]"] < 1500.0))
    # still heated, but above 1300 K the nose radiates more than 0.85 sigma 1300^4 = 137 kW/m^2
    assert np.all(data["heat_body.q_w[1]"] > 0.0)
    assert np.all(data["heat_body.q_w[1]"] < data["heat_body.q_stag"] - 1.0e5)
    f1 = data["struct_fin1.omega_1"][1:] / (2.0 * np.pi)
    assert np.all((f1 > 390.0) & (f1 < 400.0)), f1
    assert np.all(data["therm_body.range_excess"] == 0.0)
