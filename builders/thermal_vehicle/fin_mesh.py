"""The FE conduction mesh of IC3X fin 1 and its heating-station mapping (seed 5.2.1-5.2.2).

Geometry: the planform of the STRUCTURAL plate mesh (:func:`hsv_cosim.builders.structures.
plate.ic3x_fin`, the model of :func:`hsv_cosim.builders.component_bases.ic3x_fin_basis`)
extruded through the local thickness of the diamond section: every plate node (x chordwise aft
of the root leading edge, y spanwise, the plate's frame) carries a column of thermal nodes at
z = -(t/2 + t_TPS) .. +(t/2 + t_TPS), t the plate's carbon-carbon thickness at that node
(5 % of the chord at mid-chord, the 1 mm floor at the leading and trailing edges, as the
structure), t_TPS the seed's 1 mm TPS on each face (seed 5.2.1: "plus a 1 mm TPS layer"), in
the layers of :data:`CHOICES`. Hexahedra between the columns; the materials are
``CC_QISO_THERMAL`` (the fin structure) and ``SILICA_TPS_THERMAL`` (the TPS, the stand-in for
the seed's fin TPS, as the heating datasets' emissivity assumes).

Wetted faces and stations: the outer faces of the two TPS layers (``top``, z > 0, and
``bottom``) and the leading-edge end faces (``le``, x = 0) take heat. Each face takes the
station of the nearest wetted panel of the AeroIc3xFin mesh (the panel centroids placed in the
plate's frame by :func:`hsv_cosim.builders.structures.aero_modes.fin_frame`, the frame the aero
and structure FMUs share): a top or bottom face among the panels on its own side of the
mid-plane, an end face at the leading edge among the leading-edge stations' panels. So the
mapping follows the stations' span and chord bands as the aero mesh cuts them (four spanwise
bins; a leading-edge strip and four chordwise bins per side). The root (seed 6.2.4: the fins
are simulated apart from the body, gap heating neglected), the tip and the trailing-edge end
faces are adiabatic (the aero stations do not cover them).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.spatial import cKDTree

from ..structures import materials as mt, plate
from ..structures.aero_modes import fin_frame, pivot_from_le
from ..thermal import ThermalMesh
from . import flight

COMPONENT = "ic3x_fin"
SURFACE = "fin1"
TPS, CC = 0, 1          # material indices of the mesh
WETTED = "wetted"       # the face set of the heated faces (top, bottom, leading edge), in order
#: name -> (value, unit, why)
CHOICES = {
    "planform": ((24, 12), "cells (chord, span)",
                 "the structural plate's mesh (plate.ic3x_fin defaults), so that every plate "
                 "node has its column of thermal nodes"),
    "layers": ((1, 2, 1), "cells (TPS, carbon-carbon, TPS)",
               "chosen: one linear cell per 1 mm TPS layer and two through the carbon-carbon "
               "(5 node layers); the carbon-carbon conducts 500 times better than the TPS, so "
               "its through-thickness profile is nearly linear and the TPS carries the "
               "gradient; a refinement check is in the tests"),
    "tps_thickness": (plate.IC3X_FIN["tps_thickness"], "m", "seed 5.2.1: 1 mm TPS on each face"),
}


@dataclass(frozen=True, eq=False)
class FinMesh:
    """The fin's thermal mesh with its plate columns and wetted faces.

    ``columns`` (plate nodes, node layers): the thermal node of each plate node at each level,
    bottom (z < 0) to top; ``cc_levels``: the levels bounding and inside the carbon-carbon;
    ``wetted`` (f, 4) faces (top, bottom, leading edge) and ``face_station`` (f,) their stations
    (indices into :func:`.flight.station_names` of the fin); ``face_kind`` (f,) 'top',
    'bottom' or 'le'."""

    mesh: ThermalMesh
    plate: object
    columns: np.ndarray
    cc_levels: np.ndarray
    wetted: np.ndarray
    face_station: np.ndarray
    face_kind: np.ndarray

    @property
    def n_stations(self) -> int:
        return len(flight.station_names(COMPONENT))

    def station_faces(self, s: int) -> np.ndarray:
        return self.wetted[self.face_station == s]


def _levels(t, tps, layers):
    """(plate nodes, levels) z of every column: TPS, carbon-carbon, TPS cells, bottom first."""
    n_tps_b, n_cc, n_tps_t = layers
    half = 0.5 * np.asarray(t, float)[:, None]
    bottom = -half - tps + tps * np.arange(n_tps_b) / n_tps_b
    core = -half + 2.0 * half * np.arange(n_cc + 1) / n_cc
    top = half + tps * np.arange(1, n_tps_t + 1) / n_tps_t
    return np.hstack([np.broadcast_to(bottom, (len(t), n_tps_b)), core,
                      np.broadcast_to(top, (len(t), n_tps_t))])


def _extrude(model, layers, tps):
    """Nodes, hexahedra, materials, columns and the boundary faces of the extruded plate."""
    nc, ns = CHOICES["planform"][0]
    z = _levels(model.thickness, tps, layers)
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
    n_b, n_cc, _ = layers
    material = np.where((k >= n_b) & (k < n_b + n_cc), CC, TPS)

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
    cc_levels = np.arange(n_b, n_b + n_cc + 1)
    return nodes, hexes, material, columns, cc_levels, faces


def _station_map(nodes, faces):
    """Station of every wetted face (module docstring): nearest wetted aero panel centroid."""
    cp = flight.component_panels(COMPONENT)
    model_pivot = pivot_from_le(plate.ic3x_fin())
    frame = fin_frame(cp.mesh, SURFACE, model_pivot)
    tri = cp.mesh.triangles
    centroids = cp.mesh.vertices[tri].mean(axis=1)
    loc = (centroids - frame["origin"]) @ frame["E"]         # plate frame (x, y, z)
    owner = np.concatenate([np.full(len(p), s) for s, p in enumerate(cp.station_panels)])
    panel = np.concatenate(cp.station_panels)
    kinds = np.asarray(flight.heating_dataset(COMPONENT).station_kind).astype(str)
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


@lru_cache(maxsize=1)
def fin_mesh() -> FinMesh:
    """The fin's thermal mesh (:data:`CHOICES`), cached in the process."""
    model = plate.ic3x_fin(*CHOICES["planform"][0])
    nodes, hexes, material, columns, cc_levels, faces = _extrude(
        model, CHOICES["layers"][0], CHOICES["tps_thickness"][0])
    mats = [None, None]
    mats[TPS], mats[CC] = mt.SILICA_TPS_THERMAL, mt.CC_QISO_THERMAL
    kinds = ("top", "bottom", "le")
    wetted = np.vstack([faces[k] for k in kinds])
    mesh = ThermalMesh(nodes, hexes, material, mats, {**faces, WETTED: wetted})
    stations = _station_map(nodes, {k: faces[k] for k in kinds})
    return FinMesh(mesh, model, columns, cc_levels, wetted,
                   np.concatenate([stations[k] for k in kinds]),
                   np.concatenate([np.full(len(faces[k]), k) for k in kinds]))
