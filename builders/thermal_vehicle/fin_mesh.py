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

from functools import lru_cache

import numpy as np

from ..structures import materials as mt, plate
from .surface_mesh import WETTED, SurfaceMesh, surface_mesh

COMPONENT = "ic3x_fin"
SURFACE = "fin1"
TPS, CC = 0, 1          # material indices of the mesh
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
FinMesh = SurfaceMesh   # the fin's mesh is a surface mesh (the name kept for its users)
__all__ = ["CC", "CHOICES", "COMPONENT", "FinMesh", "SURFACE", "TPS", "WETTED", "fin_mesh"]


def _levels(t, tps, layers):
    """(plate nodes, levels) z of every column: TPS, carbon-carbon, TPS cells, bottom first."""
    n_tps_b, n_cc, n_tps_t = layers
    half = 0.5 * np.asarray(t, float)[:, None]
    bottom = -half - tps + tps * np.arange(n_tps_b) / n_tps_b
    core = -half + 2.0 * half * np.arange(n_cc + 1) / n_cc
    top = half + tps * np.arange(1, n_tps_t + 1) / n_tps_t
    return np.hstack([np.broadcast_to(bottom, (len(t), n_tps_b)), core,
                      np.broadcast_to(top, (len(t), n_tps_t))])


@lru_cache(maxsize=1)
def fin_mesh() -> FinMesh:
    """The fin's thermal mesh (:data:`CHOICES`), cached in the process."""
    model = plate.ic3x_fin(*CHOICES["planform"][0])
    layers = CHOICES["layers"][0]
    n_b, n_cc, n_t = layers
    z = _levels(model.thickness, CHOICES["tps_thickness"][0], layers)
    cells = np.r_[np.full(n_b, TPS), np.full(n_cc, CC), np.full(n_t, TPS)]
    mats = [None, None]
    mats[TPS], mats[CC] = mt.SILICA_TPS_THERMAL, mt.CC_QISO_THERMAL
    return surface_mesh(model, CHOICES["planform"][0], z, cells, mats,
                        np.arange(n_b, n_b + n_cc + 1), COMPONENT, SURFACE)
