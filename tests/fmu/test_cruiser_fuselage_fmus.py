"""The cruiser fuselage's FMUs through FMI (builders/cruiser_fuselage.py): the flexible
whole-vehicle aero at rest is the rigid one, its generalised forces are the loads' work on the
fuselage modes (the same modes the fuselage aero carries), and the fuselage structure's static
start is k eta = Q with the attachments moving as the dataset's shapes say."""
from __future__ import annotations

import math

import numpy as np
import pytest

from hsv_cosim.builders import cruiser_fuselage as cf
from hsv_cosim.builders.component_bases import vehicle_mesh
from tests.fmi_host import Instance
from tests.fmu.test_aero_fmu import VEC3, _loads, _open

Q3 = ["Q[1]", "Q[2]", "Q[3]"]
INPUTS = {"alpha": math.radians(2.0), "beta": math.radians(-1.0), "omega_b[2]": 0.02}


def test_flexible_vehicle_at_rest_is_the_rigid_vehicle(built):
    """eta = 0: the same panels, the same loads (to round-off, 1e-12 of the largest)."""
    for delta in (0.0, 0.2):
        inputs = {**INPUTS, "delta[1]": delta, "delta[2]": delta}
        rigid = _loads(built, "AeroCruiserVehicle", inputs=inputs)
        flexible = _loads(built, "AeroCruiserVehicleFlexible", inputs=inputs)
        np.testing.assert_allclose(flexible, rigid, rtol=0, atol=1e-12 * np.abs(rigid).max())


@pytest.mark.parametrize("elevons_deg", [0.0, 13.5])
def test_fuselage_generalised_forces_split_as_the_panels(built, elevons_deg):
    """The whole vehicle's Q on the fuselage modes: the fuselage aero's Q plus the four
    surfaces' loads through the attachment shapes at their hinge points (each surface FMU's F
    and M about its hinge), undeflected and with both elevons at 13.5 deg (the trim's). Each
    deflected surface rides its hinge's section rigidly in both (the section's rotation on the
    deflected lever); the monolithic dataset's shapes also carry the beam's curvature over the
    surfaces' 4.3 m chords near the free tail (where the bending moment, hence the curvature,
    vanishes), the partitioned attachment does not: measured 0.25 %, 0.90 %, 0.40 % of each
    mode's Q undeflected (-479, 311, 36.6 N at Mach 6, p_inf 3,168 Pa, 2 deg), 0.19 %, 0.86 %,
    0.50 % at 13.5 deg (-2,355, 346, 28.9 N; 10.7 %, 0.28 %, 17 % while the deflection turned
    the fuselage's own motion of the surface too). 2 % allowed."""
    mesh = vehicle_mesh("cruiser")
    psi = cf.point_shapes(cf.attachment_points(mesh))          # (4, 6, 3)
    elevons = {"delta[1]": math.radians(elevons_deg)}
    with _open(built, "AeroCruiserVehicleFlexible",
               inputs={**INPUTS, **elevons, "delta[2]": math.radians(elevons_deg)}) as inst:
        whole = np.array(inst.get(Q3))
    with _open(built, "AeroCruiserBody", inputs=INPUTS) as inst:
        parts = np.array(inst.get(Q3))
    for a, surf in enumerate(cf.ATTACHMENTS):
        fmu = "AeroCruiserElevon" if surf.startswith("elevon") else "AeroCruiserRudder"
        hinge = mesh.hinges[surf][0]
        params = {"mirror_y": surf.endswith("_r"),
                  **{f"x_ref[{i + 1}]": float(hinge[i]) for i in range(3)}}
        loads = _loads(built, fmu, params=params,
                       inputs={**INPUTS, **(elevons if fmu == "AeroCruiserElevon" else {})})
        parts = parts + psi[a].T @ np.asarray(loads)
    np.testing.assert_array_less(np.abs(parts - whole), 0.02 * np.abs(whole))


def test_fuselage_structure_static_start(built):
    """static_start: eta = Q / omega^2 (the free body's static deflection, 1e-12) and every
    attachment's motion psi eta (the dataset's shapes, 1e-12)."""
    inst = Instance(built["StructCruiserFuselage"], "struct")
    with inst:
        inst.initialize({})
        Q = np.array([800.0, -150.0, 60.0])
        inst.set(dict(zip(Q3, Q)))
        eta = np.array(inst.get(["eta[1]", "eta[2]", "eta[3]"]))
        _, _, f, _ = cf.fuselage_modes()
        np.testing.assert_allclose(eta, Q / (2 * np.pi * f) ** 2, rtol=1e-12)
        psi = cf.point_shapes(cf.attachment_points(vehicle_mesh("cruiser")))
        for a in range(len(cf.ATTACHMENTS)):
            u = np.array(inst.get([f"u_att{a + 1}[{i}]" for i in (1, 2, 3)]))
            th = np.array(inst.get([f"theta_att{a + 1}[{i}]" for i in (1, 2, 3)]))
            np.testing.assert_allclose(np.r_[u, th], psi[a] @ eta, rtol=0, atol=1e-12)
