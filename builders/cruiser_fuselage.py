"""The AFRL cruiser's fuselage as an elastic free main body (seed 5.1.1, 6.1; issue 12 item 5).

The fuselage is the Table 5.1 beam pair (:func:`.structures.beam.cruiser_fuselage`: two 15.2 m
Euler-Bernoulli beams joined at the centre, 838 and 1,250 kg/m, free-free). Seed 5.1.1: "Three
elastic mode shapes are derived from the beam structure model: a torsion, longitudinal bend, and
lateral bend", so the basis is the first free-free mode of each of these three families
(:func:`fuselage_modes`; on our beam 9.51 Hz vertical (longitudinal) bending, 19.78 Hz torsion,
26.91 Hz lateral bending: the second vertical bending mode, 26.49 Hz, lies below the first
lateral one and is left out, as the seed's count of three leaves it out).

One basis, three uses (same model, order and signs, cached once per process):

* the structure FMU StructCruiserFuselage (:func:`structure_dataset`, the free-body form of
  ``fmus/slaves/structure.py``): frequencies, modal damping and the shapes at the four
  all-movable surfaces' hinge points (their attachments: translation and section rotation, for
  the interface loads and the sub-bodies' root motion; seed 5.1.1: "connections to the
  sub-body interface locations are considered rigid");
* the fuselage aero dataset (AeroCruiserBody) and the whole-vehicle aero dataset
  (AeroCruiserVehicleFlexible): the shapes on every vertex (:func:`modes_on_mesh`), each x
  section rigid and following its beam section (seed 5.1.1), by
  :func:`.structures.aero_modes.beam_operator`. On the whole vehicle the four surfaces' vertices
  follow the beam too, at their own stations: the seed's monolithic vehicle, whose surfaces are
  "deformed slightly by the longitudinal bending mode of the fuselage" (6.1.1).

Every value chosen here is in CHOICES.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from ..fmus.datasets import FreeBodyDataset
from .structures import beam, canonical, modes
from .structures.aero_modes import beam_operator

#: the seed's three fuselage modes (5.1.1), by family in :func:`.structures.modes.
#: classify_frame_modes`'s labels: the first of each
FAMILIES = ("vertical bending", "torsion", "lateral bending")
#: the sub-bodies' attachments on the fuselage: the four all-movable surfaces' hinge points
ATTACHMENTS = ("elevon_l", "elevon_r", "rudder_l", "rudder_r")
CHOICES = {
    "modes": (FAMILIES, "-", "seed 5.1.1: three elastic modes, torsion, longitudinal and lateral "
                             "bending: the first free-free mode of each family of the Table 5.1 "
                             "beam"),
    "modal_damping": (0.02, "-", "chosen: 2 % of critical, the value of every other structure "
                                 "FMU of the suite (struct_datasets.CHOICES; the seed gives "
                                 "none)"),
    "beam_elements": (20, "per half", "the beam's elements per 15.2 m half (beam.cruiser_fuselage "
                                      "default): the three modes within 1e-5 of the exact "
                                      "stepped-beam frequencies (tests/builders_structures/"
                                      "test_cruiser_fuselage.py)"),
}


@lru_cache(maxsize=1)
def fuselage_modes():
    """The fuselage beam and its seed basis: ``(model, phi (ndof, 3) mass-normalised,
    freq_hz (3,), names)``, the first free-free mode of each family of :data:`FAMILIES`, in
    frequency order, signs by the suite's rule (:mod:`.structures.canonical`)."""
    model = beam.cruiser_fuselage(n_per_half=CHOICES["beam_elements"][0])
    K, M = model.assemble()
    R = model.rigid_body_vectors()
    r = modes.solve_modes(K, M, R.shape[1] + 12, rigid_vectors=R)
    phi, f = r.phi[:, r.n_rigid:], r.freq_hz[r.n_rigid:]
    labels, _ = modes.classify_frame_modes(phi, M)
    pick = []
    for fam in FAMILIES:
        hits = [j for j, lab in enumerate(labels) if lab == fam]
        if not hits:
            raise ValueError(f"no {fam} mode among the fuselage's lowest 12 elastic modes")
        pick.append(hits[0])
    pick = sorted(pick, key=lambda j: f[j])
    phi = canonical.canonical_basis(phi[:, pick])[0]
    names = [f"fuselage {labels[j]} 1" for j in pick]
    return model, phi, f[pick].copy(), names


def modes_on_mesh(mesh):
    """The fuselage modes on every vertex of the cruiser ``mesh`` (a component cut from the
    vehicle mesh, or the whole vehicle): ``(shapes (3, V, 3), freq_hz (3,), names)``, for an aero
    dataset's ``modes``."""
    model, phi, f, names = fuselage_modes()
    P, _ = beam_operator(model, mesh.vertices)
    shapes = np.ascontiguousarray((P @ phi).T.reshape(phi.shape[1], mesh.n_vertices, 3))
    return shapes, f.copy(), list(names)


def point_shapes(points) -> np.ndarray:
    """(n, 6, 3): the translation and the section rotation (body axes, small rotations) of the
    fuselage at the body-axes ``points`` (n, 3) per unit amplitude of each mode. The rotation is
    read off the beam map itself, exactly: a point offset by e_y moves by (-rz, 0, rx) more than
    the point, one offset by e_z by (ry, -rx, 0) more (:func:`.structures.aero_modes.
    beam_operator`, linear in the offset)."""
    model, phi, _, _ = fuselage_modes()
    p = np.asarray(points, float).reshape(-1, 3)
    n = len(p)
    ey, ez = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    P, _ = beam_operator(model, np.vstack([p, p + ey, p + ez]))
    d = (P @ phi).reshape(3, n, 3, -1)              # (point set, point, xyz, mode)
    dy, dz = d[1] - d[0], d[2] - d[0]
    rx, ry, rz = dy[:, 2], dz[:, 0], -dy[:, 0]
    return np.concatenate([d[0], np.stack([rx, ry, rz], axis=1)], axis=1)


def attachment_points(mesh) -> np.ndarray:
    """(4, 3): the hinge points of :data:`ATTACHMENTS` on the cruiser vehicle ``mesh``."""
    return np.array([mesh.hinges[a][0] for a in ATTACHMENTS], dtype=float)


def structure_dataset(path: Path) -> Path:
    """The fuselage as a free main body (StructCruiserFuselage): the three seed modes, their
    damping, the shapes at the four surfaces' hinge points."""
    from .aero_datasets import DATASETS
    from .component_bases import vehicle_mesh
    mesh = vehicle_mesh("cruiser", DATASETS["cruiser_vehicle"].n_panels)
    _, _, f, names = fuselage_modes()
    points = attachment_points(mesh)
    return FreeBodyDataset(
        name="cruiser_fuselage", thermal=None, omega=2.0 * np.pi * f,
        zeta=np.full(len(f), CHOICES["modal_damping"][0]),
        attachment_names=np.array(ATTACHMENTS), attachment_points=points,
        attachment_shapes=point_shapes(points), mode_names=np.array(names)).save(path)


def structure_resources(folder: Path) -> None:
    """For ``FmuSpec.make_resources``: StructCruiserFuselage's ``structure.npz``."""
    structure_dataset(Path(folder) / FreeBodyDataset.FILE)


# ----------------------------------------------------------------------------------------------
# the systems' wiring (builders/systems.py: cruiser_partitioned, cruiser_monolithic_flexible)
# ----------------------------------------------------------------------------------------------
def add_fuselage(b, mds: dict, aero: str = "aero", name: str = "struct") -> str:
    """StructCruiserFuselage as component ``name`` of the system builder ``b``, driven by the
    generalised forces of the aero component ``aero`` (whose dataset carries the same three
    modes: AeroCruiserBody or AeroCruiserVehicleFlexible) and deforming its mesh."""
    b.add(name, mds["StructCruiserFuselage"])
    b.connect(f"{aero}.Q", f"{name}.Q")
    b.connect(f"{name}.eta", f"{aero}.eta")
    b.connect(f"{name}.eta_dot", f"{aero}.eta_dot")
    return name


def mount_sub_body(b, surface: str, sub_body: str, name: str = "struct") -> None:
    """The sub-body structure ``sub_body`` of ``surface`` (one of :data:`ATTACHMENTS`) mounted
    on the fuselage ``name``: its root moves with the fuselage's elastic motion at the hinge
    point, its interface loads act on the fuselage there (seed 2.7, 4.1)."""
    att = f"att{ATTACHMENTS.index(surface) + 1}"
    for src, dst in (("u", "u_root"), ("theta", "theta_root"), ("u_dot", "u_root_dot"),
                     ("theta_dot", "theta_root_dot")):
        b.connect(f"{name}.{src}_{att}", f"{sub_body}.{dst}")
    b.connect(f"{sub_body}.F_root", f"{name}.F_{att}")
    b.connect(f"{sub_body}.M_root", f"{name}.M_{att}")


def load_rigid_surface(b, surface: str, aero: str, name: str = "struct") -> None:
    """A rigid surface's aero loads (``aero``'s F, M, body axes, its moment reference at the
    surface's hinge point) on the fuselage ``name`` at that hinge point. (The rigid surface does
    not follow the fuselage's elastic motion: its aero sees the rigid body's.)"""
    att = f"att{ATTACHMENTS.index(surface) + 1}"
    b.connect(f"{aero}.F", f"{name}.F_{att}")
    b.connect(f"{aero}.M", f"{name}.M_{att}")
