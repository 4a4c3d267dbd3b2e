"""The AFRL cruiser control surface's thermal model and its POD thermal ROM (builders/
thermal_vehicle/elevon.py, elevon_mesh.py; issue 14 item 3, seed 6.1.3): FE conduction on the
structural plate's layout extruded through its skin system, trained on Eckert heating at 10 km
over Mach 3-10 from the uniform 293.15 K.

What is checked:
* the mesh: every plate node's column spans the plate's skin system (Rene 41 shield, Min-K, the
  Ti-834 skins centred at +-d/2, the web core), the materials' volumes are the layers' (1 %),
  every one of the 21 HeatCruiserElevon stations owns wall faces;
* the heating FMU's 33 wall patches on the mesh: each layer of the leading-edge end face its
  own wall (:func:`test_wall_patches_give_each_layer_of_the_leading_edge_its_own_wall`);
* the ROM (the FMU's property ROM, the heating in the loop at its wall-patch temperatures)
  against the FE at a Mach number it was not trained at (6.5), over the first 60 s, region by
  region, the leading edge's titanium and shields included: see
  :func:`test_rom_against_fe_between_training_mach_numbers` for the tolerances and why.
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


def test_wall_patches_give_each_layer_of_the_leading_edge_its_own_wall():
    """The heating FMU's 33 wall patches on the thermal mesh (elevon_mesh.face_patches): each
    owns wetted faces, all of its own station; a leading-edge station's top and bottom faces
    are its ``side`` patch, its end faces fall into its shield, outer and inner Min-K and
    structure (Ti skin and web core) patches by the material of their cell layer, the outer
    Min-K's nearer the surface than the inner's."""
    m = em.elevon_mesh()
    face_patch, names, station = em.face_patches(m)
    assert len(names) == 33 and sorted(set(face_patch)) == list(range(33))
    np.testing.assert_array_equal(station[face_patch], m.face_station)
    level = np.empty(m.mesh.n_nodes, int)
    level[m.columns] = np.arange(m.columns.shape[1])[None, :]
    lower = level[m.wetted].min(axis=1)                     # an end face's cell layer
    cells = em._levels(m.plate.info["depth"])[1]
    n_cells = len(cells)
    materials = {"shield": {em.SHIELD}, "insulation_outer": {em.INSULATION},
                 "insulation_inner": {em.INSULATION}, "structure": {em.SKIN, em.CORE}}
    depth = {}
    for j, name in enumerate(names):
        faces = face_patch == j
        if ":" not in name:
            assert "_le_" not in name
            continue
        part = name.split(":")[1]
        kinds = set(m.face_kind[faces].tolist())
        if part == "side":
            assert kinds <= {"top", "bottom"}
            continue
        assert kinds == {"le"}
        assert set(cells[lower[faces]].tolist()) <= materials[part], name
        depth[part] = np.minimum(lower[faces], n_cells - 1 - lower[faces]).max()
    assert depth["shield"] < depth["insulation_outer"] < depth["insulation_inner"] \
        < depth["structure"]


def test_rom_against_fe_between_training_mach_numbers():
    """Mach 6.5 (trained at 5.5 and 8), 60 s from 293.15 K: the ROM (the FMU's property ROM,
    heated at its own wall-patch temperatures on 0.1 s coupling steps, as the co-simulation
    drives it) against its FE training model (every face at its own temperature, the training
    runs' graded steps). Measured (by region: largest |ROM - FE| over the run, of the FE's
    largest rise): the leading-edge column's Ti skins 59.6 K of 1503 K (4.0 %; against the FE
    on 0.1 s steps 47.4 K: the graded steps' own error there is up to 43 K), its shields
    171.2 K of 1878 K (9.1 %; the wall patches' own approximation: the FE heated at the patch
    means is 88 K off its per-face shield at mid-span, 50 s, Mach 6); the skins of the second
    chordwise column, which the leading edge heats by conduction, 37.5 K of 72 K; the skins
    behind the Min-K from the third column on 15.9 K (they rise 6 K: the 14 POD modes that
    carry the leading edge's 1500 K leave about 1 % of it as noise elsewhere); all nodes'
    RMSE 17.4 K of 1878 K. With one wall temperature per heating station (until this
    session) the leading-edge Ti was 930 K too cold here and all nodes' RMSE 87 K.
    Tolerances: those values with about a quarter of margin (the property ROM's and the
    graded steps' errors move with the training): Ti at the leading edge within 5 % of its
    rise, shields 11 %, second-column skins 45 K, the rest of the skins 20 K, RMSE 1.2 %."""
    times = elevon.snapshot_times(60.0)
    _, T_fe = elevon.fe_run(6.5, times)
    T_rom = elevon.rom_run(6.5, times)
    m = em.elevon_mesh()
    xi = m.plate.info["xi_eta"][:, 0]
    chord = np.unique(xi)
    bottom, top = em.skin_levels()
    T0 = elevon.CHOICES["T0"][0]

    def compare(columns, levels):
        nodes = m.columns[columns][:, levels].ravel()
        return (np.abs(T_rom[:, nodes] - T_fe[:, nodes]).max(),
                (T_fe[:, nodes] - T0).max())
    skins = np.r_[bottom, top]
    le_ti = compare(xi == chord[0], skins)
    le_shield = compare(xi == chord[0], [0, 1, -2, -1])
    second = compare(xi == chord[1], skins)
    rest = compare(xi >= chord[2], skins)
    rmse = float(np.sqrt(np.mean((T_rom - T_fe) ** 2)))
    full = (T_fe - T0).max()
    for name, (err, rise) in (("leading-edge Ti", le_ti), ("leading-edge shields", le_shield),
                              ("second-column skins", second), ("other skins", rest)):
        print(f"{name}: max |ROM - FE| {err:.1f} K of a {rise:.0f} K rise")
    print(f"all nodes RMSE {rmse:.1f} K of a {full:.0f} K rise")
    assert le_ti[1] > 1000.0 and second[1] > 30.0     # the leading edge heats through
    assert le_ti[0] <= 0.05 * le_ti[1]
    assert le_shield[0] <= 0.11 * le_shield[1]
    assert second[0] <= 45.0
    assert rest[0] <= 20.0  # a noise cap only: these skins rise ~6 K, so it cannot show under-heating
    assert rmse <= 0.012 * full
