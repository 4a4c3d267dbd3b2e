"""The steps from FE snapshots of a heated vehicle component to its thermal ROM FMU's dataset,
shared by the IC3X fin and body models (:mod:`hsv_cosim.builders.thermal_vehicle`); the
sample case (:mod:`.sample_case`) shows the same chain on the seed's Table 6.5 case.

* :func:`clipped_assembler`: the FE capacity and conductivity at temperatures clipped to the
  materials' tables (200-2000 K): the property ROMs are trained on Latin-hypercube points of a
  box of POD coordinates, whose corners reconstruct fields outside any physical range;
* :func:`training_box`: the snapshots' coordinate range widened by a margin (seed 6.3.1);
* :func:`wall_outputs`: the station averages, unit-flux loads, probes and material groups of a
  mesh whose wall faces are mapped to heating stations (:class:`.rom_dataset.RomOutputs`);
* :func:`select_property_rom`: trained and selected property ROMs
  (:func:`.property_roms.fit_candidates`, held-out normalised L-infinity error);
* :func:`heated_rom_run`: the ROM stepped as the FMU steps it, with the heating evaluated at
  the ROM's own station wall temperatures at the start of every step (the co-simulation's
  coupling), for the ROM-against-FE checks.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from hsv_cosim.fmus.physics import thermal_rom as tr

from .. import thermal
from ..structures.materials import T_THERMAL_RANGE
from . import property_roms
from .galerkin import GalerkinProjection
from .pod import PodBasis
from .rom_dataset import RomOutputs


def clipped_assembler(mesh, T_range=T_THERMAL_RANGE, lumped: bool = False) -> Callable:
    """``assemble(T) -> (C, K)`` of ``mesh`` at ``T`` clipped to ``T_range`` (K); ``lumped``:
    row-sum capacity (as the FE runs of that mesh)."""
    lo, hi = T_range

    def assemble(T):
        return thermal.assemble(mesh, np.clip(T, lo, hi), lumped=lumped)
    return assemble


def training_box(basis: PodBasis, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The snapshots' coordinate range widened by ``margin`` of its width on each side."""
    lo, hi = basis.coordinate_range()
    pad = margin * (hi - lo)
    return lo - pad, hi + pad


def wall_outputs(mesh, faces: np.ndarray, face_station: np.ndarray, station_names: list,
                 probes: dict, material_names: list) -> RomOutputs:
    """Where the ROM reports: per station the area-weighted mean of its faces' nodes and the
    nodal load of a unit flux on its faces; ``probes`` {name: node}; the nodes of every
    material of ``mesh`` (``material_names`` in the mesh's material order)."""
    S = len(station_names)
    weights = np.zeros((S, mesh.n_nodes))
    loads = np.zeros((mesh.n_nodes, S))
    for s in range(S):
        f = faces[face_station == s]
        if not len(f):
            raise ValueError(f"station {station_names[s]} has no wall face")
        loads[:, s] = thermal.boundary_flux_vector(mesh, f, 1.0)
        weights[s] = loads[:, s] / loads[:, s].sum()     # int N dA over the station's area
    groups = [np.unique(mesh.elements[mesh.material == i]) for i in range(len(material_names))]
    return RomOutputs(list(station_names), weights, loads, list(probes),
                      np.array(list(probes.values()), dtype=int), list(material_names), groups)


def select_property_rom(projection: GalerkinProjection, box, training,
                        methods=("svd", "ls")) -> property_roms.Selection:
    """Property ROMs trained on ``training = (n_train, seed_train, n_test, seed_test)`` LHS
    points of ``box`` (lower, upper) and selected on the held-out set."""
    lo, hi = box
    n_train, s_train, n_test, s_test = training
    return property_roms.fit_candidates(projection.samples(n_train, s_train, lo, hi),
                                        projection.samples(n_test, s_test, lo, hi),
                                        methods=methods)


def heated_rom_run(basis: PodBasis, properties: Callable, outputs: RomOutputs,
                   heating: Callable, a0, times, max_substep: float) -> np.ndarray:
    """Coordinates (k, m) at ``times`` of the ROM under ``heating(t, T_station) -> q`` (W/m^2
    per station), evaluated at the step's mid time and the station wall temperatures at its
    start, held over the step (a zero-order hold, as a master stepping the heating and the
    thermal ROM FMUs does); ``properties(a) -> (C_r, K_r, g_r)``."""
    phi = basis.phi
    station_modes = np.asarray(outputs.station_weights) @ phi
    flux_modes = phi.T @ np.asarray(outputs.flux_loads)
    out = np.empty((len(times), basis.n_modes))
    out[0] = a = np.asarray(a0, float)
    carry = {}                 # the last substeps, the next step's start (advance's default)
    for i in range(1, len(times)):
        t0, t1 = times[i - 1], times[i]
        q = heating(0.5 * (t0 + t1), basis.T_ref + station_modes @ a)
        adv = tr.advance(a, flux_modes @ q, t1 - t0, max_substep, properties, **carry)
        out[i] = a = adv.a
        carry = {"history": adv.history}
    return out
