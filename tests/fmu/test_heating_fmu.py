"""The heating FMUs through FMI: standalone values equal the physics, the stations are the aero
FMUs' stations, bad input is fmi2Error naming the variable, and the aero -> heating chain through
the master at the IC3X cruise condition (Mach 6, 22.9 km, builders/ic3x_flight.py).

The heating physics itself is tested as plain numpy in tests/physics/test_heating.py.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from hsv_cosim.builders.ic3x_flight import CRUISE
from hsv_cosim.builders.system_builder import SystemBuilder, load_model_descriptions
from hsv_cosim.builders import heating_datasets as hd
from hsv_cosim.builders.geometry import ic3x
from hsv_cosim.fmus.datasets import DatasetError, HeatingDataset
from hsv_cosim.fmus.physics import heating as ht
from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.master.run import Experiment, Simulation
from tests.fmi_host import Instance

PAIRS = [("AeroIc3xBody", "HeatIc3xBody"), ("AeroIc3xFin", "HeatIc3xFin"),
         ("AeroCruiserBody", "HeatCruiserBody"), ("AeroCruiserElevon", "HeatCruiserElevon"),
         ("AeroCruiserRudder", "HeatCruiserRudder")]
ATM = us1976(CRUISE["alt0"])
V_CRUISE = CRUISE["mach"] * ATM.a


def _stations(md, vector: str) -> list[str]:
    """Station names of ``vector[i]`` in order, from the variables' descriptions."""
    found = {}
    for v in md.modelVariables:
        m = re.fullmatch(rf"{vector}\[(\d+)\]", v.name)
        if m:
            found[int(m.group(1))] = re.search(r"at heating station (\S+)", v.description)[1]
    return [found[i] for i in sorted(found)]


@pytest.mark.parametrize("aero, heat", PAIRS)
def test_stations_are_the_aero_fmus_stations_in_order(built, aero, heat):
    """The edge inputs are the aero FMU's stations one to one; the wall temperatures and fluxes
    are too, or (HeatCruiserElevon) its wall patches, which follow the stations in order, a
    station's patches together."""
    from itertools import groupby
    md_a, md_h = (read_model_description(str(built[n]), validate=False) for n in (aero, heat))
    names = _stations(md_a, "p_e")
    walls = _stations(md_h, "q_w")
    assert names and _stations(md_h, "p_e") == names == [k for k, _ in groupby(walls)]
    assert _stations(md_h, "T_w") == walls
    assert (len(walls) > len(names)) == (heat == "HeatCruiserElevon")


def test_cruiser_elevon_wall_patches_split_the_leading_edges_only():
    """HeatCruiserElevon's 33 wall patches: each of its 3 leading-edge stations in the 5 parts
    of heating_datasets CHOICES wall_patches_cruiser_elevon, every other station one patch of
    its own name; the other heating datasets have none (one patch per station)."""
    ds = hd.heating_dataset("cruiser_elevon")
    names, station = ds.patches()
    parts = hd.CHOICES["wall_patches_cruiser_elevon"][0]
    le = np.flatnonzero(ds.station_kind == "leading_edge")
    assert len(le) == 3 and len(names) == len(ds.station_names) + len(le) * (len(parts) - 1)
    for j, (n, s) in enumerate(zip(names, station)):
        st = str(ds.station_names[s])
        assert n == (f"{st}:{parts[list(station[:j]).count(s)]}" if s in le else st)
    assert hd.heating_dataset("cruiser_body").patch_station is None


def test_ic3x_heating_datasets_hold_the_geometry_of_their_stations():
    """The nose's stagnation station has the 5 mm nose radius (seed 5.2.1), the fin's four
    leading-edge stations the 67.3 deg sweep and the 1 mm leading-edge radius; the rest are
    surfaces with positive running lengths."""
    body, fin = hd.heating_dataset("ic3x_body"), hd.heating_dataset("ic3x_fin")
    assert str(body.station_names[0]) == "stagnation" == str(body.station_kind[0])
    assert body.station_radius[0] == pytest.approx(ic3x.A_NOSE, rel=1e-12)
    assert set(body.station_kind[1:].tolist()) == {"surface"}
    assert np.all(body.station_running_length[1:] > 0.0)
    le = fin.station_kind == "leading_edge"
    assert le.sum() == 4 and set(fin.station_kind[~le].tolist()) == {"surface"}
    np.testing.assert_allclose(fin.station_sweep[le], math.radians(ic3x.FIN_LE_SWEEP_DEG))
    np.testing.assert_allclose(fin.station_radius[le], ic3x.FIN_LE_RADIUS)
    np.testing.assert_array_equal(body.wall_temperature, 238.0)


def test_heating_dataset_round_trip_and_refusals(tmp_path):
    ds = hd.heating_dataset("ic3x_fin")
    path = ds.save(tmp_path / HeatingDataset.FILE)
    back = HeatingDataset.load(path)
    for k, v in ds.to_arrays().items():
        np.testing.assert_array_equal(back.to_arrays()[k], v, err_msg=k)
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    del arrays["station_sweep"]
    np.savez(tmp_path / "missing.npz", **arrays)
    with pytest.raises(DatasetError, match="key 'station_sweep' is missing"):
        HeatingDataset.load(tmp_path / "missing.npz")
    arrays["station_sweep"] = np.zeros(3)
    np.savez(tmp_path / "short.npz", **arrays)
    with pytest.raises(DatasetError, match=r"key 'station_sweep' should have shape \(N=36,\)"):
        HeatingDataset.load(tmp_path / "short.npz")


def _dataset(inst: Instance) -> HeatingDataset:
    return HeatingDataset.load(Path(inst.unzip) / "resources" / "data" / HeatingDataset.FILE)


@pytest.mark.parametrize("name, transition, equilibrium",
                         [("HeatIc3xBody", 0.0, True), ("HeatIc3xBody", 150.0, False),
                          ("HeatIc3xFin", 150.0, True), ("HeatCruiserElevon", 0.0, True)])
def test_standalone_outputs_equal_the_physics_function(built, name, transition, equilibrium):
    """Random edge conditions at every station and wall temperatures at every wall patch
    through FMI: every output equals :func:`station_heating` on the FMU's own dataset, each
    patch with its station's edge conditions and geometry (HeatCruiserElevon's 33 patches on 21
    stations; the others one per station), bit for bit."""
    rng = np.random.default_rng(3)
    with Instance(built[name], "heat") as inst:
        inst.initialize({"transition": transition, "equilibrium": equilibrium})
        data = _dataset(inst)
        n = len(data.station_names)
        _, ps = data.patches()
        T_e = rng.uniform(250.0, 900.0, n)
        M_e = rng.uniform(0.5, 6.0, n)
        edge = {"p_e": rng.uniform(500.0, 3e4, n), "T_e": T_e, "M_e": M_e,
                "V_e": M_e * np.sqrt(1.4 * 287.05 * T_e)}
        T_w = rng.uniform(240.0, 1500.0, len(ps))
        inst.set({f"{q}[{i + 1}]": v[i] for q, v in edge.items() for i in range(n)})
        inst.set({f"T_w[{j + 1}]": T_w[j] for j in range(len(ps))})
        free = {"p_inf": ATM.p, "T_inf": ATM.T, "V_inf": V_CRUISE}
        inst.set(free)
        inst.step(1e-3)
        st = ht.check_stations(ht.Stations(
            data.station_kind, data.station_running_length, data.station_radius,
            data.station_sweep, data.station_emissivity).at(ps))
        ref = ht.station_heating(st, *(v[ps] for v in edge.values()), T_w,
                                 transition=transition, equilibrium=equilibrium, **free)
        for q, got in [("q_w", ref.q_w), ("q_conv", ref.q_conv), ("T_aw", ref.T_aw),
                       ("bl_state", ref.state)]:
            np.testing.assert_array_equal(inst.get([f"{q}[{i + 1}]" for i in range(len(ps))]),
                                          got, err_msg=q)
        if "q_stag" in inst.vars:
            assert inst.get(["q_stag"])[0] == ref.q_stag
        if transition:  # the laminar and turbulent layers both occur
            states = set(ref.state[st.kind == ht.SURFACE].tolist())
            assert {ht.LAMINAR, ht.TURBULENT} <= states, states


def test_bad_input_is_fmi2error_naming_the_variable(built):
    with Instance(built["HeatIc3xBody"], "heat") as inst:
        inst.initialize()
        with pytest.raises(Exception, match="status 3"):
            inst.set({"T_e[2]": math.nan})
        assert "T_e[2] = nan is not a finite number" in inst.log_text()
        with pytest.raises(Exception, match="status 3"):
            inst.set({"T_w[3]": -5.0})
        assert "T_w[3] = -5.0 K is outside its limits [1.0, 6000.0] K" in inst.log_text()
        inst.set({"V_inf": 8000.0})  # inside the declared limits, outside the air model
        with pytest.raises(Exception, match="status 3"):
            inst.get(["q_stag"])
        assert "the limit of the air model" in inst.log_text()
        assert "V_inf = 8000.0 m/s" in inst.log_text()
        inst.set({"V_inf": V_CRUISE})  # still usable
        assert np.all(np.isfinite(inst.get(inst.outputs())))


def test_declared_dependencies_are_the_stations_own_inputs(built):
    md = read_model_description(str(built["HeatIc3xBody"]), validate=False)
    names = [v.name for v in md.modelVariables]
    deps = {o.variable.name: sorted(d.name for d in o.dependencies) for o in md.outputs}
    kinds = _dataset_kinds(built["HeatIc3xBody"])
    i = int(np.flatnonzero(kinds == ht.SURFACE)[0]) + 1
    assert deps[f"q_w[{i}]"] == sorted([f"{q}[{i}]" for q in ("p_e", "T_e", "M_e", "V_e", "T_w")]
                                       + ["T_inf"])
    s = int(np.flatnonzero(kinds == ht.STAGNATION)[0]) + 1
    assert deps["q_stag"] == sorted(["p_inf", "T_inf", "V_inf", f"T_w[{s}]"])
    assert all(d in names for ds in deps.values() for d in ds)


def _dataset_kinds(fmu) -> np.ndarray:
    with Instance(fmu, "kinds") as inst:
        return _dataset(inst).station_kind


def _chain(built, alpha_deg: float):
    """AeroIc3xBody -> HeatIc3xBody through the master, at the IC3X cruise condition."""
    xml = Path(built["HeatIc3xBody"]).parent / "xml"
    mds = load_model_descriptions(xml, ("AeroIc3xBody", "HeatIc3xBody"))
    b = SystemBuilder("ic3x_body_heating", "IC3X body aero feeding its heating stations")
    b.add("aero", mds["AeroIc3xBody"], {"method": 1})
    b.add("heat", mds["HeatIc3xBody"])
    for q in ("p_e", "T_e", "M_e", "V_e"):
        b.connect(f"aero.{q}", f"heat.{q}")
    start = {"aero": {"Mach": CRUISE["mach"], "p_inf": ATM.p, "T_inf": ATM.T,
                      "rho_inf": ATM.rho, "alpha": math.radians(alpha_deg)},
             "heat": {"p_inf": ATM.p, "T_inf": ATM.T, "V_inf": V_CRUISE}}
    sim = Simulation.from_system(b.system(0.0, 0.002, 0.001), fmu_dirs=[xml.parent],
                                 experiment=Experiment(0.0, 0.002, 0.001), start_values=start)
    with sim:
        sim.initialize()
        sim.run()
        heat = sim.components["heat"]
        names = _stations(mds["HeatIc3xBody"], "q_w")
        q_w = heat.get(heat.vector([f"q_w[{i + 1}]" for i in range(len(names))]))
        q_stag = float(heat.get(heat.vector(["q_stag"]))[0])
    return dict(zip(names, q_w)), q_stag


def test_aero_to_heating_chain_at_the_ic3x_cruise(built):
    """Mach 6 at 22.9 km, alpha 2.3 deg (seed Figure 6.15). Expected stagnation heating, from
    Sutton-Graves with the 5 mm nose radius: 1.7415e-4 sqrt(0.0505 / 0.005) 1780^3 = 3.3 MW/m^2
    for a cold wall, 2.8 MW/m^2 for the 238 K wall with the (1 - h_w/h_0) factor: ours must be
    within 20 % of the latter (test_heating.py measures +4..+14 % over a range). The windward
    (lower, z down) side is heated more than the leeward side at every body station ring, and
    the body's heating falls off from the nose (the first ring) to the cylinder."""
    by_name, q_stag = _chain(built, CRUISE["alpha_deg"])
    sg = 1.7415e-4 * math.sqrt(ATM.rho / 0.005) * V_CRUISE ** 3
    h0 = 1006.0 * ATM.T + 0.5 * V_CRUISE ** 2
    assert 1e6 < q_stag < 1e7
    assert q_stag == pytest.approx(sg * (1.0 - 1006.0 * 238.0 / h0), rel=0.20)
    rings = sorted({n.split("_p")[0] for n in by_name if n.startswith("body_x")})
    assert len(rings) == 18
    for ring in rings:  # sectors centred 67/112 deg flank the bottom line, 247/292 the top
        windward = by_name[f"{ring}_p067"] + by_name[f"{ring}_p112"]
        leeward = by_name[f"{ring}_p247"] + by_name[f"{ring}_p292"]
        assert windward > leeward > 0.0, ring
    assert by_name["stagnation"] > by_name[f"{rings[0]}_p067"] > by_name[f"{rings[-1]}_p067"]
