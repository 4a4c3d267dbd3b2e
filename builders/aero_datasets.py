"""Aero FMU datasets: one panel mesh per vehicle component, with its control surfaces, heating
stations, reference values and elastic mode shapes on the mesh vertices, in one ``.npz`` file that
the aero slave loads from ``resources/data/aero.npz`` (the schema
:class:`~hsv_cosim.fmus.datasets.AeroDataset`; no pickles, numpy only at run time).

Components (DESIGN section 5, issue 4): the IC3X body, one IC3X fin (the others are the same FMU
rolled about the body axis by the ``mount_roll`` parameter), the IC3X whole vehicle; the cruiser
body, one elevon and one rudder (the right-hand ones are the same FMUs with ``mirror_y``), and the
cruiser whole vehicle. The cruiser's inlet capture face and nozzle exit close its mesh but carry
propulsion, not aerodynamic, loads, as does the expansion ramp behind the nozzle (wetted by the
exhaust): they are left out of the aero datasets, and so are the IC3X
fins' root faces that lie on the body (:func:`buried_root_faces`).

Elastic shapes: the bodies carry their free-free beam modes; the IC3X fin, the cruiser elevon and
the cruiser rudder carry the Ritz basis of their displacement-driven sub-body (fixed-interface
modes and static load shapes, :mod:`builders.component_bases`, seed 2.7.2-2.7.3 and 5.1.2) on
their vertices; a right-hand surface (``mirror_y``) gets the mirror image of the left-hand shapes,
which is a basis of the right-hand surface (:mod:`builders.structures.aero_modes`). The
whole-vehicle datasets ``ic3x_vehicle`` and ``cruiser_vehicle`` are rigid; ``cruiser_vehicle_flexible``
is the seed's monolithic cruiser (6.1.1): the whole mesh in the fuselage's three modes
(:mod:`builders.cruiser_fuselage`), the surfaces rigid, each hinged on its beam section (the
shapes' translation and rotation there, ``hinge_shapes``: a deflected surface is turned, not the
fuselage's motion that carries it).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from ..fmus.datasets import AeroDataset, pack_ragged
from . import component_bases
from .component_bases import VEHICLE_PANELS, vehicle_mesh as _vehicle_mesh
from .geometry import cruiser, ic3x
from .geometry.mesh import PanelMesh

DEFLECTION_LIMIT = np.radians(30.0)  # chosen: +-30 deg for every all-movable surface
#: the cruiser's faces the propulsion FMU owns: the flow-through closures and the expansion ramp,
#: wetted by the exhaust (its pressure: fmus/physics/scramjet.py expansion_ramp_load)
PROPULSION_FACES = ("inlet", "nozzle_exit", "nozzle_ramp")


@dataclass(frozen=True)
class Dataset:
    """How to make one component's dataset from a vehicle mesh."""

    name: str
    vehicle: str                       # "ic3x" or "cruiser"
    groups: tuple[str, ...]
    surfaces: tuple[str, ...] = ()     # groups that rotate about their hinges (inputs delta_k)
    n_panels: int = VEHICLE_PANELS     # target of the whole-vehicle mesh it is cut from
    modes: Callable[[PanelMesh], tuple[np.ndarray, np.ndarray]] | None = None
    description: str = ""
    # a sub-body (one all-movable surface on its root): the aero FMU also takes the root's rigid
    # motion about this surface's hinge point (its root point) as six coordinates
    root_motion: bool = False
    # a main body carrying its surfaces rigidly: the (S, 6, M) translation and section rotation
    # of the main body's shapes at the surfaces' hinge points (AeroDataset.hinge_shapes)
    hinge_shapes: Callable[[np.ndarray], np.ndarray] | None = None


def _mirror_hinge(full: PanelMesh, mesh: PanelMesh, surface: str):
    twin = surface[:-2] + "_r" if surface.endswith("_l") else None
    if twin in full.hinges:
        return full.hinges[twin]
    p, a = mesh.hinges[surface]
    m = np.array([1.0, -1.0, 1.0])
    return p * m, -(a * m)


def buried_root_faces(mesh: PanelMesh, tol: float = 1e-9) -> np.ndarray:
    """Triangles of the IC3X fins' flat root faces: each fin is a closed shell whose root face
    lies on the body (the root plane is tangent to the cylinder), so the face is not wetted and
    carries no aerodynamic load. The cruiser's surfaces stand off their body (a root gap) and
    keep theirs."""
    out = []
    for fin in (g for g in mesh.groups if g.startswith("fin") and g in mesh.hinges):
        tri = mesh.triangles_of([fin])
        span = mesh.vertices[mesh.triangles[tri]] @ mesh.hinges[fin][1]  # along the hinge axis
        out.append(tri[np.all(np.abs(span - span.min()) < tol, axis=1)])
    return np.concatenate(out) if out else np.zeros(0, dtype=int)


def _without(mesh: PanelMesh, drop: np.ndarray) -> PanelMesh:
    """``mesh`` without the triangles ``drop`` (groups and stations re-indexed)."""
    keep = np.setdiff1d(np.arange(mesh.n_triangles), drop)
    new_index = np.full(mesh.n_triangles, -1)
    new_index[keep] = np.arange(len(keep))
    groups = {g: new_index[t][new_index[t] >= 0] for g, t in mesh.groups.items()}
    stations = []
    for st in mesh.stations:
        t = new_index[st.triangles]
        st = type(st)(**{**st.__dict__, "triangles": t[t >= 0]})
        if len(st.triangles):
            stations.append(st)
    return type(mesh)(vertices=mesh.vertices, triangles=mesh.triangles[keep], groups=groups,
                      hinges=mesh.hinges, stations=stations, reference=mesh.reference,
                      name=mesh.name)


def make_dataset(ds: Dataset, path: Path) -> Path:
    """Write the dataset of ``ds`` to ``path`` (.npz)."""
    full = _vehicle_mesh(ds.vehicle, ds.n_panels)
    mesh = full.submesh(list(ds.groups), name=ds.name)
    mesh = _without(mesh, buried_root_faces(mesh))
    names = None
    if ds.modes is not None:
        shapes, freqs, *named = ds.modes(mesh)   # (shapes, freqs[, names])
        names = named[0] if named else None
    else:
        shapes, freqs = np.zeros((0, mesh.n_vertices, 3)), np.zeros(0)
    root = mesh.hinges[ds.surfaces[0]][0] if ds.root_motion else None
    carried = None
    if ds.hinge_shapes is not None:
        points = np.array([mesh.hinges[s][0] for s in ds.surfaces]).reshape(-1, 3)
        carried = np.transpose(ds.hinge_shapes(points), (2, 0, 1))   # (M, S, 6)
    return save_dataset(path, ds.name, ds.vehicle, mesh, full, ds.surfaces, shapes, freqs, names,
                        root_point=root, hinge_shapes=carried)


def save_dataset(path: Path, name: str, vehicle: str, mesh: PanelMesh, full: PanelMesh,
                 surfaces, shapes: np.ndarray, freqs: np.ndarray, names=None,
                 root_point=None, hinge_shapes=None) -> Path:
    """The :class:`AeroDataset` the aero slave reads: ``mesh`` (the component), ``full`` (the
    vehicle it is cut from: reference values and the mirrored surfaces' hinges), mode ``shapes``
    (n, V, 3) and, optionally, their ``names`` (the FMU's variable descriptions) and the
    ``root_point`` of a sub-body (the FMU then takes the root's rigid motion as six more
    coordinates), or the ``hinge_shapes`` (M, S, 6) of a main body's shapes carrying rigid
    surfaces (:class:`..fmus.datasets.AeroDataset`)."""
    ref = full.reference
    verts_of = {}
    for s in surfaces:
        tri = mesh.triangles_of([s])
        verts_of[s] = np.unique(mesh.triangles[tri])
    sv_flat, sv_off = pack_ragged([verts_of[s] for s in surfaces])
    stations = [st for st in mesh.stations]
    st_flat, st_off = pack_ragged([st.triangles for st in stations])
    group_index, group_names = mesh.group_index()
    surfaces = tuple(surfaces)
    return AeroDataset(
        name=name, vehicle=vehicle,
        vertices=mesh.vertices, triangles=mesh.triangles.astype(np.int64),
        group_index=group_index, group_names=np.array(group_names),
        surface_names=np.array(surfaces, dtype="U32"),
        surface_vertices=sv_flat, surface_offsets=sv_off,
        hinge_points=np.array([mesh.hinges[s][0] for s in surfaces]).reshape(-1, 3),
        hinge_axes=np.array([mesh.hinges[s][1] for s in surfaces]).reshape(-1, 3),
        # hinges of the mirrored surfaces, for mirror_y: the right-hand counterpart's as the
        # vehicle mesh defines it (its own sign convention), else the mirror image of the hinge
        # with the axis turned so that the mirrored surface moves as the mirror image
        mirror_hinge_points=np.array([_mirror_hinge(full, mesh, s)[0]
                                      for s in surfaces]).reshape(-1, 3),
        mirror_hinge_axes=np.array([_mirror_hinge(full, mesh, s)[1]
                                    for s in surfaces]).reshape(-1, 3),
        deflection_limit=np.full(len(surfaces), DEFLECTION_LIMIT),
        modes=np.asarray(shapes, dtype=float), mode_freqs=np.asarray(freqs, dtype=float),
        mode_names=None if names is None else np.array([str(n) for n in names]),
        root_point=None if root_point is None else np.asarray(root_point, dtype=float),
        hinge_shapes=None if hinge_shapes is None else np.asarray(hinge_shapes, dtype=float),
        station_names=np.array([st.name for st in stations], dtype="U64"),
        station_triangles=st_flat, station_offsets=st_off,
        station_running_length=np.array([st.running_length for st in stations]),
        station_kind=np.array([st.kind for st in stations], dtype="U16"),
        station_radius=np.array([st.radius for st in stations]),
        ref_point=np.asarray(ref["moment_point"], dtype=float),
        s_ref=float(ref["area"]), c_ref=float(ref["length"]), b_ref=float(ref["span"]),
    ).save(path)


def _ic3x_body_modes(mesh: PanelMesh, n: int = 6):
    from .structures.aero_modes import body_modes_on_mesh
    ms = body_modes_on_mesh(mesh, n, vehicle="ic3x")
    return ms.shapes, ms.freq_hz


def _sub_body_modes(basis: str, surface: str, root: str = "band"):
    """Modes of a dataset: the sub-body basis of ``surface`` (fixed-interface modes and static
    load shapes, :mod:`builders.component_bases`: ``ic3x_fin_basis`` or
    ``cruiser_surface_basis``) mapped onto the mesh vertices by
    :func:`.structures.aero_modes.fin_operator`, in the basis' order and signs, so that the aero
    FMU's generalised forces drive the structure FMU directly. The static shapes have no
    frequency (0 in ``mode_freqs``). (The root's rigid motion, the constraint modes of (2.117),
    is not a stored shape: the FMU applies it exactly to the deflected surface, see
    ``root_motion``.) ``root``: the IC3X fin's root (``component_bases.CHOICES['fin_root']``:
    the clamped band or the shaft)."""
    def modes(mesh: PanelMesh):
        from .structures.aero_modes import fin_operator
        b = (component_bases.ic3x_fin_basis(root=root) if basis == "ic3x_fin"
             else component_bases.cruiser_surface_basis(surface))
        P, _ = fin_operator(mesh, surface, b["model"])
        shapes = (P @ b["phi"]).T.reshape(b["phi"].shape[1], -1, 3)
        freqs = np.r_[b["freq_hz"], np.zeros(b["phi"].shape[1] - len(b["freq_hz"]))]
        return shapes, freqs, list(b["names"])
    modes.__name__ = f"_{basis}_{surface}_{root}_modes"
    return modes


def _cruiser_fuselage_modes(mesh: PanelMesh):
    """The cruiser fuselage's three seed modes (5.1.1) on every vertex of ``mesh``, the basis of
    StructCruiserFuselage (:mod:`builders.cruiser_fuselage`)."""
    from .cruiser_fuselage import modes_on_mesh
    return modes_on_mesh(mesh)


def _cruiser_fuselage_hinge_shapes(points: np.ndarray) -> np.ndarray:
    """The fuselage's three modes at the surfaces' hinge points (S, 6, 3): each surface a rigid
    body hinged on its beam section (seed 5.1.1: rigid connections)."""
    from .cruiser_fuselage import point_shapes
    return point_shapes(points)


DATASETS = {d.name: d for d in [
    Dataset("ic3x_body", "ic3x", tuple(ic3x.COMPONENTS["body"]),
            modes=_ic3x_body_modes,
            description="IC3X body (nose cap, power-law forebody, cylinder, base)"),
    # a coarser mesh level of the body (issue 13), cut from the 5k-panel vehicle mesh: 3,696
    # panels for 14,240, 0.31x the time per evaluation. Its error against the refined limit
    # (Richardson extrapolation in 1/n_theta, order 2, from the 20k and 80k levels; Mach 6,
    # alpha 2.76 deg, moment about the CG), measured: F_x 1.7 %, F_z 0.49 %, M_y 1.2 % (the
    # 20k level's: 0.62 %, 0.17 %, 0.41 %)
    Dataset("ic3x_body_5k", "ic3x", tuple(ic3x.COMPONENTS["body"]), n_panels=5000,
            modes=_ic3x_body_modes,
            description="IC3X body, coarse mesh level (3,696 panels; against the refined "
                        "limit at Mach 6 and 2.76 deg: F_x 1.7 %, F_z 0.49 %, M_y 1.2 %, the "
                        "14,240-panel AeroIc3xBody 0.62 %, 0.17 %, 0.41 %)"),
    Dataset("ic3x_fin", "ic3x", ("fin1",), surfaces=("fin1",), root_motion=True,
            modes=_sub_body_modes("ic3x_fin", "fin1"),
            description="one IC3X all-movable fin (fin 1; the others by mount_roll)"),
    # the fin on its carbon-carbon root shaft (seed 5.2.1; component_bases.CHOICES 'fin_root',
    # 'fin_shaft_basis'): its modes below 200 Hz, 19.0, 23.0, 29.0 and 129 Hz
    Dataset("ic3x_fin_shaft", "ic3x", ("fin1",), surfaces=("fin1",), root_motion=True,
            modes=_sub_body_modes("ic3x_fin", "fin1", root="shaft"),
            description="one IC3X all-movable fin on its root shaft (fin 1; the others by "
                        "mount_roll)"),
    Dataset("ic3x_vehicle", "ic3x", tuple(ic3x.COMPONENTS["vehicle"]),
            surfaces=("fin1", "fin2", "fin3", "fin4"),
            description="the whole IC3X, rigid, for monolithic runs"),
    Dataset("cruiser_body", "cruiser",
            tuple(g for g in cruiser.COMPONENTS["body"] if g not in PROPULSION_FACES),
            modes=_cruiser_fuselage_modes,
            description="AFRL cruiser fuselage (forebody, aftbody, engine outer surface) in "
                        "its three elastic modes"),
    Dataset("cruiser_elevon", "cruiser", ("elevon_l",), surfaces=("elevon_l",), root_motion=True,
            modes=_sub_body_modes("cruiser_surface", "elevon_l"),
            description="left cruiser elevon (the right one by mirror_y)"),
    Dataset("cruiser_rudder", "cruiser", ("rudder_l",), surfaces=("rudder_l",), root_motion=True,
            modes=_sub_body_modes("cruiser_surface", "rudder_l"),
            description="left cruiser rudder (the right one by mirror_y)"),
    Dataset("cruiser_vehicle", "cruiser",
            tuple(g for g in cruiser.COMPONENTS["vehicle"] if g not in PROPULSION_FACES),
            surfaces=("elevon_l", "elevon_r", "rudder_l", "rudder_r"),
            description="the whole AFRL cruiser, rigid, for monolithic runs"),
    # the seed's monolithic vehicle (6.1.1): the whole mesh deformed by the fuselage's three
    # modes, the surfaces rigid but carried by the beam at their stations
    Dataset("cruiser_vehicle_flexible", "cruiser",
            tuple(g for g in cruiser.COMPONENTS["vehicle"] if g not in PROPULSION_FACES),
            surfaces=("elevon_l", "elevon_r", "rudder_l", "rudder_r"),
            modes=_cruiser_fuselage_modes, hinge_shapes=_cruiser_fuselage_hinge_shapes,
            description="the whole AFRL cruiser deformed by the fuselage's three elastic modes "
                        "(surfaces rigid, following the fuselage), for monolithic runs"),
]}


def resource_maker(name: str) -> Callable[[Path], None]:
    """For ``FmuSpec.make_resources``: writes ``aero.npz`` of dataset ``name`` into the folder."""
    def make(folder: Path):
        make_dataset(DATASETS[name], Path(folder) / AeroDataset.FILE)
    make.__name__ = f"make_{name}"
    return make
