"""The thermal model of the AFRL cruiser's control surface (the left elevon) and its POD thermal
ROM (issue 14 item 3; seed 6.1.3): the ThermalCruiserElevon FMU's dataset and the thermal basis
of the heated control surface's thermoelastic structure (its ``c[1..r]`` are this ROM's
``a[1..r]``).

Seed 6.1.3: "the Eckert reference temperature method and the POD thermal ROM ... time march the
thermal analysis of the control surface starting at the reference state of uniform 293-K
structure", "flown at 10-km altitude". Which Mach number heats it: the seed's root loci are "for
various Mach numbers and flow exposure times" and its temporary frequency rise appears at Mach
3-5.5 only, so each Mach number has its own thermal history: the surface is flown at the Mach
number of the stability point from 293 K. So the ROM is trained on FE runs at several Mach
numbers spanning the range (:data:`CHOICES` ``training_mach``) and is valid between them.

Chain (every value chosen in :data:`CHOICES`):

1. the FE mesh of :mod:`.elevon_mesh` (heat shield, Min-K, Ti-834 skins, smeared web core);
2. per training Mach number a steady flight at 10 km, zero incidence, from the uniform 293.15 K,
   backward Euler on graded steps with the heating FMU's flux linearised about each step's
   start (:func:`.flight.heated_flight`), lumped capacity (the mesh's cells are 0.2 m wide and
   1 mm thick: the consistent capacity undershoots to 0 K beside the 2 MW/m^2 leading edge);
3. POD of all the runs' snapshots together about 293.15 K (a = 0 is the cold surface and the
   structures' reference state), truncated by the relative energy lost (2.77);
4. property ROMs of C_r, K_r, g_r (SVD regression and least squares on Latin-hypercube samples
   of the snapshots' coordinate box widened by a margin, selected on held-out points,
   :func:`..thermal_rom.chain.select_property_rom`); the FMU carries the best SVD regression;
5. the dataset: the 33 HeatCruiserElevon wall patches (same names and order: the 21 stations,
   the three leading-edge ones split by the parts of the skin system their end face crosses,
   :func:`.elevon_mesh.face_patches`), probes, the four materials, ``a_init`` = 0 (the uniform
   293.15 K). The FE runs heat every wetted face at its own temperature; the ROM, as the
   co-simulation drives it, one flux per patch at the patch's mean wall temperature. With one
   per station (the 21 until this session) the leading-edge end face, which spans shield,
   Min-K and titanium, took the flux of its mean temperature, set by the shields in radiative
   equilibrium: its Ti got 547 K where the FE gives 1477 K at Mach 6, 50 s
   (tests/benchmarks/elevon_heated_layers.py ``--rom-causes``).

The heating law (:mod:`hsv_cosim.fmus.physics.heating_stagnation`) has no dissociation and
refuses stagnation temperatures above 6000 K: at 10 km that is Mach 11.3, above the top of the
training range (Mach 10); the seed's cold flutter Mach number (16.1) lies beyond any heating
model here.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from ..structures import materials as mt
from ..thermal_rom import chain, pod
from ..thermal_rom.galerkin import GalerkinProjection
from ..thermal_rom.rom_dataset import RomOutputs, write_rom_dataset
from . import flight
from .elevon_mesh import CHOICES as MESH_CHOICES, COMPONENT, CORE, INSULATION, SHIELD, SKIN, \
    WETTED, elevon_mesh, face_patches, skin_levels

#: name -> (value, unit, why)
CHOICES = {
    "altitude": (10000.0, "m", "seed 6.1.3: the control surface is flown at 10 km"),
    "T0": (mt.T_REF, "K", "seed 6.1.3: from the uniform 293 K reference state (the structures' "
                          "T_REF, so a = 0 is the cold surface)"),
    "training_mach": ((3.0, 5.5, 8.0, 10.0), "-",
                      "chosen: the seed's low-Mach end (3), the end of its frequency rise "
                      "(5.5), and up to 10, below the heating law's 6000 K stagnation limit "
                      "(Mach 11.3 at 10 km)"),
    "duration": (150.0, "s", "chosen: past the seed's 100 s, after which its flutter Mach "
                             "number has settled"),
    "steps": (30, "-", "chosen: backward Euler, 30 steps graded geometrically from 0.05 s to "
                       "the end (the first seconds heat the shield fast, the skins follow "
                       "slowly through the insulation)"),
    "energy_tol": (1e-5, "-", "chosen: the fewest modes whose relative energy lost (2.77) is at "
                              "most 1e-5 (as the IC3X fin)"),
    "box_margin": (0.1, "-", "chosen: the training box is the snapshots' coordinate range "
                             "widened by 10 % of its width on each side (as the IC3X fin)"),
    "training": ((256, 1, 128, 2), "samples, seed",
                 "chosen: 256 LHS training points (seed 1), 128 held-out points (seed 2)"),
    "coupling_step": (0.1, "s", "chosen: the heating held over 0.1 s in the ROM-against-FE "
                                "check, as a master couples the heating and thermal FMUs (the "
                                "explicit coupling of the wall temperature is unstable over "
                                "seconds at the 2 MW/m^2 leading edge)"),
    "max_substep": (0.5, "s", "chosen: the ROM's Crank-Nicolson substep (the FMU's max_substep)"),
    "clip_range": (MESH_CHOICES["held_range"][0], "K",
                   "the property ROMs' training fields are clipped to the materials' held "
                   "range (elevon_mesh CHOICES held_range)"),
}


def history(mach: float, duration: float | None = None) -> flight.FlightHistory:
    """Steady flight at ``mach``, 10 km, zero incidence, for ``duration`` (default CHOICES)."""
    d = CHOICES["duration"][0] if duration is None else float(duration)
    h = CHOICES["altitude"][0]
    return flight.FlightHistory(f"elevon Mach {mach:g}", [0.0, d], [mach] * 2, [h] * 2,
                                [0.0, 0.0], [0.0, 0.0],
                                description=f"steady Mach {mach:g} at {h / 1e3:g} km, alpha 0, "
                                            f"{d:g} s (seed 6.1.3)")


def snapshot_times(duration: float | None = None) -> np.ndarray:
    d = CHOICES["duration"][0] if duration is None else float(duration)
    return np.r_[0.0, np.geomspace(0.05, d, CHOICES["steps"][0])]


def fe_run(mach: float, times=None) -> tuple[np.ndarray, np.ndarray]:
    """(times, T (k, nodes)) of the FE model flown at ``mach`` from the uniform 293.15 K."""
    em = elevon_mesh()
    times = snapshot_times() if times is None else np.asarray(times, float)
    t, T, _ = flight.heated_flight(em.mesh, WETTED, em.face_station, COMPONENT,
                                   history(mach, times[-1]), CHOICES["T0"][0], times,
                                   scheme="be", lumped=True)
    return t, T


@lru_cache(maxsize=1)
def training_runs() -> dict:
    """{Mach: (times, T)} of the training FE runs."""
    return {m: fe_run(m) for m in CHOICES["training_mach"][0]}


@lru_cache(maxsize=1)
def basis() -> pod.PodBasis:
    """The POD basis of every training snapshot about T_REF, truncated by (2.77)."""
    snaps = np.vstack([T for _, T in training_runs().values()])
    return pod.pod(snaps.T, T_ref=CHOICES["T0"][0], energy_tol=CHOICES["energy_tol"][0])


@lru_cache(maxsize=1)
def projection() -> GalerkinProjection:
    return GalerkinProjection(chain.clipped_assembler(elevon_mesh().mesh,
                                                      CHOICES["clip_range"][0], lumped=True),
                              basis())


def training_box():
    return chain.training_box(basis(), CHOICES["box_margin"][0])


@lru_cache(maxsize=1)
def property_selection():
    """SVD-regression and least-squares property ROMs, trained and selected."""
    return chain.select_property_rom(projection(), training_box(), CHOICES["training"][0])


def probes() -> dict:
    """Probe name -> thermal node: the outer shield at the leading edge, the top skin at
    mid-chord of the root, mid-span and tip, the web core at mid-span."""
    em = elevon_mesh()
    xi, eta = np.asarray(em.plate.info["xi_eta"]).T

    def node(x, e):
        return int(np.argmin((xi - x) ** 2 + (eta - e) ** 2))
    top = em.columns.shape[1] - 1
    skin = skin_levels()[1][0]                       # the top skin's inner level
    core = em.columns.shape[1] // 2
    return {"heat shield at the leading edge, mid-span": em.columns[node(0.0, 0.5), top],
            "top skin at mid-chord, root": em.columns[node(0.5, 0.0), skin],
            "top skin at mid-chord, mid-span": em.columns[node(0.5, 0.5), skin],
            "top skin at mid-chord, tip": em.columns[node(0.5, 1.0), skin],
            "web core mid-plane at mid-chord, mid-span": em.columns[node(0.5, 0.5), core]}


def outputs() -> RomOutputs:
    """Wall patches (the HeatCruiserElevon wall patches, :func:`.elevon_mesh.face_patches`),
    probes and material groups."""
    em = elevon_mesh()
    names = [None] * 4
    names[SHIELD] = f"heat shield ({mt.RENE41_THERMAL.name})"
    names[INSULATION] = f"insulation ({mt.MINK_THERMAL.name})"
    names[SKIN] = f"structural skins ({mt.TI834_THERMAL.name})"
    names[CORE] = "spar and stiffener web core (Ti-834, smeared)"
    face_patch, patch_names, _ = face_patches(em)
    return chain.wall_outputs(em.mesh, em.wetted, face_patch, patch_names, probes(), names)


def rom_run(mach: float, times, model=None) -> np.ndarray:
    """The ROM's nodal temperatures (k, nodes) at ``times`` flown at ``mach`` from 293.15 K,
    the heating in the loop at the ROM's own wall-patch temperatures (each patch heated with
    its station's edge conditions, as the heating FMU), held over coupling steps of at most
    CHOICES ``coupling_step`` (as a master stepping the heating and thermal ROM FMUs;
    :func:`..thermal_rom.chain.heated_rom_run`), with property ROM ``model``
    (default: the FMU's; ``"exact"``: the Galerkin projection itself)."""
    from hsv_cosim.fmus.physics import thermal_rom as tr
    g = projection()
    if model is None:
        model = property_selection().best["svd"].model
    props = g.properties if model == "exact" else \
        (lambda a: tr.unpack_properties(model.predict(a), g.n))
    times = np.asarray(times, float)
    h = CHOICES["coupling_step"][0]
    grid = np.unique(np.r_[np.arange(0.0, times[-1], h), times])
    patch_station = face_patches(elevon_mesh())[2]
    law = flight.StationFlux(COMPONENT, history(mach, times[-1]), patch_station)
    a = chain.heated_rom_run(basis(), props, outputs(), law, np.zeros(basis().n_modes), grid,
                             CHOICES["max_substep"][0])
    return basis().reconstruct(a[np.searchsorted(grid, times)].T).T


def rom_dataset(folder: Path) -> Path:
    """``thermal_rom.npz`` of the ThermalCruiserElevon FMU."""
    b = basis()
    return write_rom_dataset(Path(folder) / "thermal_rom.npz", COMPONENT, b,
                             property_selection().best["svd"].model, outputs(),
                             np.zeros(b.n_modes), CHOICES["max_substep"][0])


def clear_caches(fe: bool = False):
    """Forget the POD basis and property ROMs computed in this process (and the FE runs and
    the mesh too with ``fe``)."""
    for f in (basis, projection, property_selection) + ((training_runs, elevon_mesh) if fe
                                                        else ()):
        f.cache_clear()
