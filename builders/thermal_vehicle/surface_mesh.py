"""The FE conduction mesh of an all-movable surface extruded from its structural plate, and the
mapping of its wetted faces to the surface's heating stations: shared by the IC3X fin
(:mod:`.fin_mesh`) and the cruiser elevon (:mod:`.elevon_mesh`).

Geometry: every node of the structural plate (a structured trapezoid of ``planform`` =
(n_chord, n_span) cells, :func:`hsv_cosim.builders.structures.plate.trapezoid_mesh`; x
chordwise aft of the root leading edge, y spanwise, the plate's frame) carries a column of
thermal nodes at the heights ``z`` (plate nodes, levels), bottom (z < 0) to top; hexahedra fill
the space between neighbouring columns, one material index per cell layer. Face sets: ``top``
and ``bottom`` (the outer levels), ``le``, ``te`` (the chordwise ends), ``root``, ``tip``.

Stations (:func:`station_map`): each wetted face takes the station of the nearest wetted panel
of the component's aero mesh (panel centroids placed in the plate's frame by
:func:`hsv_cosim.builders.structures.aero_modes.fin_frame`, the frame the aero and structure
FMUs share): a top or bottom face among the panels on its own side of the mid-plane, an end face
at the leading edge among the leading-edge stations' panels.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..structures.aero_modes import fin_frame, pivot_from_le
from ..thermal import ThermalMesh
from . import flight

WETTED = "wetted"       # the face set of the heated faces (top, bottom, leading edge), in order
WETTED_KINDS = ("top", "bottom", "le")


@dataclass(frozen=True, eq=False)
class SurfaceMesh:
    """A surface's thermal mesh with its plate columns and wetted faces.

    ``columns`` (plate nodes, node layers): the thermal node of each plate node at each level,
    bottom (z < 0) to top; ``cc_levels``: the levels bounding and inside the load-carrying
    structure (the fin's carbon-carbon, the elevon's titanium skins and web core);
    ``wetted`` (f, 4) faces (top, bottom, leading edge) and ``face_station`` (f,) their stations
    (indices into :func:`.flight.station_names` of ``component``); ``face_kind`` (f,) 'top',
    'bottom' or 'le'."""

    mesh: ThermalMesh
    plate: object
    columns: np.ndarray
    cc_levels: np.ndarray
    wetted: np.ndarray
    face_station: np.ndarray
    face_kind: np.ndarray
    component: str = "ic3x_fin"

    @property
    def n_stations(self) -> int:
        return len(flight.station_names(self.component))

    def station_faces(self, s: int) -> np.ndarray:
        return self.wetted[self.face_station == s]


def extrude(model, planform, z, cell_material):
    """Nodes, hexahedra, materials, columns and the boundary faces of ``model``'s plate
    (``planform`` = (n_chord, n_span) cells) extruded to the levels ``z`` (plate nodes, levels),
    cell layer k of material ``cell_material[k]``."""
    nc, ns = planform
    n_lev = z.shape[1]
    n_plate = model.n_nodes
    columns = np.arange(n_plate * n_lev).reshape(n_plate, n_lev)
    nodes = np.column_stack([np.repeat(model.nodes, n_lev, axis=0), z.ravel()])
    grid = np.arange(n_plate).reshape(nc + 1, ns + 1)       # plate node of (chord i, span j)
    i, j, k = np.meshgrid(np.arange(nc), np.arange(ns), np.arange(n_lev - 1), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()

    def at(di, dj, dk):
        return columns[grid[i + di, j + dj], k + dk]

    hexes = np.column_stack([at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0),
                             at(0, 0, 1), at(1, 0, 1), at(1, 1, 1), at(0, 1, 1)])
    material = np.asarray(cell_material, dtype=np.int64)[k]

    def quads(level):             # the faces of every planform cell at one level
        ii, jj = np.meshgrid(np.arange(nc), np.arange(ns), indexing="ij")
        ii, jj = ii.ravel(), jj.ravel()
        return np.column_stack([columns[grid[ii + a, jj + b], level] for a, b in
                                ((0, 0), (1, 0), (1, 1), (0, 1))])

    def ends(ci=None, cj=None):   # faces of the column walls at a chord or span end
        if ci is not None:
            a, b = np.meshgrid(np.arange(ns), np.arange(n_lev - 1), indexing="ij")
            p0, p1 = grid[ci, a.ravel()], grid[ci, a.ravel() + 1]
        else:
            a, b = np.meshgrid(np.arange(nc), np.arange(n_lev - 1), indexing="ij")
            p0, p1 = grid[a.ravel(), cj], grid[a.ravel() + 1, cj]
        kk = b.ravel()
        return np.column_stack([columns[p0, kk], columns[p1, kk], columns[p1, kk + 1],
                                columns[p0, kk + 1]])

    faces = {"top": quads(n_lev - 1), "bottom": quads(0), "le": ends(ci=0),
             "te": ends(ci=nc), "root": ends(cj=0), "tip": ends(cj=ns)}
    return nodes, hexes, material, columns, faces


def station_map(nodes, faces, component: str, surface: str, model) -> dict:
    """Station of every wetted face (module docstring): nearest wetted aero panel centroid."""
    cp = flight.component_panels(component)
    frame = fin_frame(cp.mesh, surface, pivot_from_le(model))
    tri = cp.mesh.triangles
    centroids = cp.mesh.vertices[tri].mean(axis=1)
    loc = (centroids - frame["origin"]) @ frame["E"]         # plate frame (x, y, z)
    owner = np.concatenate([np.full(len(p), s) for s, p in enumerate(cp.station_panels)])
    panel = np.concatenate(cp.station_panels)
    kinds = np.asarray(flight.heating_dataset(component).station_kind).astype(str)
    out = {}
    for name, f in faces.items():
        c = nodes[f].mean(axis=1)
        if name == "le":
            pick = kinds[owner] == "leading_edge"
        else:
            pick = np.sign(loc[panel, 2]) == (1.0 if name == "top" else -1.0)
        tree = cKDTree(loc[panel[pick]])
        _, idx = tree.query(c)
        out[name] = owner[pick][idx]
    return out


def surface_mesh(model, planform, z, cell_material, materials, structure_levels,
                 component: str, surface: str) -> SurfaceMesh:
    """The :class:`SurfaceMesh` of ``model`` extruded to ``z`` (:func:`extrude`) with the
    thermal ``materials`` (indexed by ``cell_material``), the load-carrying ``structure_levels``,
    and its top, bottom and leading-edge faces mapped to the stations of ``component``'s
    ``surface``."""
    nodes, hexes, material, columns, faces = extrude(model, planform, z, cell_material)
    wetted = np.vstack([faces[k] for k in WETTED_KINDS])
    mesh = ThermalMesh(nodes, hexes, material, list(materials), {**faces, WETTED: wetted})
    stations = station_map(nodes, {k: faces[k] for k in WETTED_KINDS}, component, surface,
                           model)
    return SurfaceMesh(mesh, model, columns, np.asarray(structure_levels), wetted,
                       np.concatenate([stations[k] for k in WETTED_KINDS]),
                       np.concatenate([np.full(len(faces[k]), k) for k in WETTED_KINDS]),
                       component)
