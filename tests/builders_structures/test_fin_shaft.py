"""The IC3X fin on its carbon-carbon root shaft as a displacement-driven sub-body (seed 5.2.1:
17.8 cm long, 2.0 cm diameter, solid CC; the seed's FEM has it as cubic beam elements):
:func:`builders.structures.plate.fin_shaft_system` and the ``root='shaft'`` path of
:func:`builders.structures.sub_body.sub_body_basis`.

Checked against physics that does not come from the code under test: a rigid motion of the root
moves the whole fin rigidly (the constraint modes of 2.117 carry no strain); the fin's pitch
about the shaft, the lowest torsion-like mode, against the rigid fin on the shaft's torsion
spring GJ / L with the plate's own inertia about the shaft axis; and the clamped band's 385 Hz
falling to the shaft's 19, 23, 29 Hz (the frequencies the issue quotes from fin_with_shaft).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from hsv_cosim.builders.component_bases import vehicle_mesh
from hsv_cosim.builders.structures import materials, plate, sub_body


@pytest.fixture(scope="module")
def fin_mesh():
    return vehicle_mesh("ic3x").submesh(["fin1"])


@pytest.fixture(scope="module")
def shaft_basis(fin_mesh):
    return sub_body.sub_body_basis(fin_mesh, "fin1", plate.ic3x_fin(root="shaft"), 6)


def test_shaft_modes_are_the_lowest_of_the_vehicle(fin_mesh, shaft_basis):
    """First modes 19.0, 23.0, 29.0 Hz on the shaft against 385 Hz with the band clamped:
    the shaft, not the fin, is the soft part (1 % on the quoted values)."""
    band = sub_body.sub_body_basis(fin_mesh, "fin1", plate.ic3x_fin(), 6)
    assert band["freq_hz"][0] == pytest.approx(384.6, rel=1e-3)
    np.testing.assert_allclose(shaft_basis["freq_hz"][:3], [19.0, 23.0, 29.0], rtol=0.01)
    assert shaft_basis["freq_hz"][3] > 100.0


def test_rigid_root_motion_moves_the_fin_rigidly(shaft_basis):
    """The constraint modes U = -K_uu^-1 K_ur R of a unit rigid motion of the root point, on the
    plate DOFs, equal the rigid field of that motion at every plate node (the shaft and the
    fin move as one rigid body: no strain), to 1e-7 of the field (round-off: K_uu spans the
    soft shaft and the stiff plate, measured 1.3e-9)."""
    b = shaft_basis
    K, free, fixed, R, Tm = b["K"], b["free"], b["fixed"], b["R"], b["T_map"]
    U = -spla.splu(K[free][:, free].tocsc()).solve(np.asarray((K[free][:, fixed] @ R)))
    full = np.zeros((K.shape[0], 6))
    full[free], full[fixed] = U, R
    model = b["model"]
    everywhere = dict(model.info)
    everywhere["fixed"] = np.arange(model.ndof)
    model.info, kept = everywhere, model.info
    try:
        frame = {"origin": b["frame"]["origin"], "E": b["E"]}
        rigid = sub_body.root_rigid_map(model, frame, b["p0"])
    finally:
        model.info = kept
    np.testing.assert_allclose(Tm @ full, rigid, rtol=0, atol=1e-7 * np.abs(rigid).max())


def test_fin_pitch_on_the_shaft_torsion_spring(shaft_basis):
    """The mode that turns the fin about the shaft axis (the largest rotation about the plate's
    y axis at the shaft node) against a rigid fin on the shaft's torsion spring: f = sqrt(GJ /
    (L I_s)) / 2 pi, I_s the plate's mass moment about the shaft axis (from its mass matrix and
    a unit pitch field). The fin's chordwise CG offset from the shaft couples the pitch with
    the shaft's bending, which moves the coupled frequency by some percent either way, and the
    fin's own flexibility lowers it: within 15 % of the rigid-fin value (measured 29.0 Hz
    against 26.6 Hz, 9 % above): the shaft's torsion sets the fin's pitch mode."""
    b = shaft_basis
    model, g = b["model"], plate.IC3X_FIN
    _, M = model.assemble()
    x = model.nodes[:, 0] - g["shaft_from_le"]
    pitch = np.zeros(model.ndof)                         # unit rotation about the shaft (plate y)
    pitch[2::plate.NDOF_NODE] = -x                       # w = -ry x
    pitch[4::plate.NDOF_NODE] = 1.0                      # ry
    I_s = pitch @ (M @ pitch)
    mat = materials.CC_QISO
    J = math.pi * g["shaft_diameter"] ** 4 / 32
    f_rigid = math.sqrt(float(mat.G(model.info["T"])) * J / g["shaft_length"] / I_s) / (2 * math.pi)
    phi = b["phi_struct"]
    shaft_ry = phi[-12 + 4, :3]                          # the shaft node's ry in the first modes
    k = int(np.argmax(np.abs(shaft_ry) / np.linalg.norm(phi[:, :3], axis=0)))
    f = b["freq_hz"][k]
    assert f == pytest.approx(f_rigid, rel=0.15), (f, f_rigid)


def test_the_sub_body_dataset_of_the_fin_on_its_shaft(shaft_basis):
    """The structure dataset made from the shaft basis (what StructIc3xFin would read): its
    generalised frequencies of the modes are the basis' (19, 23, 29 Hz ...), its tip-deflection
    row is the plate's tip w, and its restrained coordinates are the six of the root point."""
    from hsv_cosim.builders.struct_datasets import _sub_body_dataset
    b = shaft_basis
    d = _sub_body_dataset(b, "ic3x_fin_shaft")
    np.testing.assert_allclose(d.omega[:6] / (2 * np.pi), b["freq_hz"], rtol=1e-9)
    model = b["model"]
    tip = np.flatnonzero(np.isclose(model.nodes[:, 1], model.nodes[:, 1].max()))
    tip_node = tip[np.argmin(np.abs(model.nodes[tip, 0] - model.nodes[tip, 0].mean()))]
    np.testing.assert_array_equal(d.phi[d.tip_w_index], b["phi"][plate.NDOF_NODE * tip_node + 2])
    assert d.Kur.shape == (len(b["free"]), 6) and d.Krr.shape == (6, 6)
