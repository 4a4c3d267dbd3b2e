"""The AFRL cruiser control surface's thermal model and its POD thermal ROM (builders/
thermal_vehicle/elevon.py, elevon_mesh.py; issue 14 item 3, seed 6.1.3): FE conduction on the
structural plate's layout extruded through its skin system, trained on Eckert heating at 10 km
over Mach 3-10 from the uniform 293.15 K.

What is checked:
* the mesh: every plate node's column spans the plate's skin system (Rene 41 shield, Min-K, the
  Ti-834 skins centred at +-d/2, the web core), the materials' volumes are the layers' (1 %),
  every one of the 21 HeatCruiserElevon stations owns wall faces;
* the ROM (the FMU's property ROM, the heating in the loop at its station wall temperatures)
  against the FE at a Mach number it was not trained at (6.5), over the first 60 s: see
  :func:`test_rom_against_fe_between_training_mach_numbers` for the tolerances and why (weak).
"""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.builders.structures import plate
from hsv_cosim.builders.thermal_vehicle import elevon, elevon_mesh as em

G = plate.CRUISER_CONTROL_SURFACE


def test_columns_span_the_plate_skin_system():
    m = em.elevon_mesh()
    model = m.plate
    assert m.columns.shape == (model.n_nodes, 13)
    np.testing.assert_array_equal(m.mesh.nodes[m.columns[:, 0], :2], model.nodes)
    z = m.mesh.nodes[m.columns, 2]                               # (plate nodes, levels)
    d = model.info["depth"]
    outer = d / 2 + G["skin_thickness"] / 2 + G["insulation_thickness"] \
        + G["heat_shield_thickness"]
    np.testing.assert_allclose(z[:, -1], outer, rtol=1e-12)
    np.testing.assert_allclose(z[:, 0], -outer, rtol=1e-12)
    bottom, top = em.skin_levels()
    np.testing.assert_allclose(z[:, top].mean(axis=1), d / 2, rtol=1e-12)   # skins at +-d/2
    np.testing.assert_allclose(z[:, bottom].mean(axis=1), -d / 2, rtol=1e-12)
    vol = m.mesh.element_volumes()
    area = model.areas().sum()
    for mat, t in ((em.SHIELD, G["heat_shield_thickness"]), (em.SKIN, G["skin_thickness"]),
                   (em.INSULATION, G["insulation_thickness"])):
        assert vol[m.mesh.material == mat].sum() == pytest.approx(2 * t * area, rel=1e-2)
    assert sorted(set(m.face_station)) == list(range(m.n_stations)) and m.n_stations == 21


def test_rom_against_fe_between_training_mach_numbers():
    """Mach 6.5 (trained at 5.5 and 8), 60 s from 293.15 K. Measured: the titanium skins away
    from the leading-edge column (what the structure's stiffness mostly sees) rise 72 K, the
    ROM's worst skin node is 23 K off; all nodes' RMSE 87 K of a 1878 K rise. Tolerances: the
    skins within 40 % of their rise (a weak bound: 14 POD modes of four Mach numbers' runs
    interpolate the skins' slow heating between them coarsely), the RMSE within 6 % of the
    largest rise. The leading-edge column itself is outside the skin bound: its end face spans
    five materials, whose per-face heating in the FE differs from the station-averaged wall
    temperature the heating FMU (and so the ROM) sees, by up to a thousand kelvin there."""
    times = elevon.snapshot_times(60.0)
    _, T_fe = elevon.fe_run(6.5, times)
    T_rom = elevon.rom_run(6.5, times)
    m = em.elevon_mesh()
    xi = m.plate.info["xi_eta"][:, 0]
    bottom, top = em.skin_levels()
    skins = m.columns[xi > 0.0][:, np.r_[bottom, top]].ravel()
    rise = (T_fe[:, skins] - elevon.CHOICES["T0"][0]).max()
    err = np.abs(T_rom[:, skins] - T_fe[:, skins]).max()
    rmse = float(np.sqrt(np.mean((T_rom - T_fe) ** 2)))
    full = (T_fe - elevon.CHOICES["T0"][0]).max()
    print(f"skins off the leading edge: rise {rise:.1f} K, max |ROM - FE| {err:.2f} K; "
          f"all nodes RMSE {rmse:.1f} K of a {full:.0f} K rise")
    assert rise > 10.0          # the skins do heat
    assert err <= 0.4 * rise
    assert rmse <= 0.06 * full
