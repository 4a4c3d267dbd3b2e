"""The seed's Table 6.5 case (6.3.6) on a layered-slab stand-in for the sample substructure.

The seed's substructure (5.2.3: tungsten nose ballast, Acusil-II TPS, Ti-6Al-4V skin; 6,478
nodes, an Abaqus mesh of the ballast/fore-body interface, Figure 5.13, an image) is not
available as geometry. Built instead on the FE conduction (:mod:`hsv_cosim.builders.thermal`):
a 2-D layered slab (``layered_slab``) of the same three materials stacked in y - the tungsten
ballast (y = 0 up), the silica TPS over it, the skin over that - whose end ``xmin`` is the surface
exposed to the flow, crossing the three layers as the seed's exposed surface runs from the ballast
onto the TPS-covered fore-body; adiabatic elsewhere. Dimensions and cells are in
:data:`CHOICES`. The case is the seed's: a uniform 1260 K start, the steady outward flux (6.24)
``q = -20341.7 (exp(-100 s + 4)/10 + 0.9)`` W/m^2 with s the distance along the exposed surface
from the ballast edge furthest from the TPS (y = 0), 37.5 s. The flux is applied per heating
station (one per exposed face, its value at the face centre) in the FE run and in the ROM alike.
(A stack heated on the TPS face cannot take (6.24): 130 kW/m^2 out of a 0.1 W/(m K) insulator
freezes its surface below the materials' 200 K tables within seconds; the seed put its largest
flux on the ballast.)

The POD snapshots come from this FE run itself (the seed took them from the trajectory's
terminal phase and then ran this case): 5 modes, T_ref = 1260 K. The property ROMs are trained
on Latin-hypercube samples of the snapshots' coordinate range widened by a margin, and tested
on an independent set; the FMU carries the best SVD regression (the seed's default).
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from hsv_cosim.fmus.physics import thermal_rom as tr

from .. import thermal
from ..structures import materials as mt
from ..thermal.boundary import Flux
from ..thermal.transient import solve_transient
from . import pod, property_roms
from .galerkin import GalerkinProjection
from .rom_dataset import RomOutputs, write_rom_dataset

CHOICES = {
    "layers": ((("ballast", mt.TUNGSTEN_THERMAL, 0.030, 10), ("TPS", mt.SILICA_TPS_THERMAL,
                                                                0.010, 6),
                ("skin", mt.TI6AL4V_THERMAL, 0.003, 2)),
               "m, cells", "chosen: a 30 mm ballast, a 10 mm TPS, a 3 mm skin (the seed's "
                           "Figure 5.13 gives no dimensions; (6.24)'s exp(-100 s) part decays "
                           "over the first 40 mm, on the ballast)"),
    "width": ((0.05, 16, 10.0), "m, cells, last/first cell", "chosen: 50 mm deep from the "
                                                            "exposed end, cells graded towards it"),
    "T0": (1260.0, "K", "seed 6.3.6: a uniform 1260 K start"),
    "duration": (37.5, "s", "seed 6.3.6: the terminal phase"),
    "fe_dt": (0.125, "s", "chosen: FE Crank-Nicolson step (300 steps); ROM step the same "
                          "(a 0.5 s ROM step keeps the final RMSE against the FE at 0.142 K "
                          "but raises the largest RMSE of the run, at 0.5 s, from 0.27 to "
                          "1.44 K)"),
    "snapshots": (150, "-", "chosen: one snapshot every 0.25 s"),
    "n_modes": (5, "-", "seed 6.3: 5 POD modes"),
    "box_margin": (0.1, "-", "chosen: the training box is the snapshots' coordinate range "
                             "widened by 10 % of its width on each side (the ROM's own "
                             "trajectory differs slightly from the projected FE one, and the "
                             "snapshots, every 0.25 s, miss the peaks of the first second: "
                             "with 5 % a[4] left the box by 0.4 % of its width at 0.5 s)"),
    "training": ((256, 1, 128, 2), "samples, seed",
                 "chosen: 256 LHS training points (seed 1), 128 held-out points (seed 2)"),
}


def flux_624(x):
    """The seed's steady outward heat flux (6.24), W/m^2 (negative: out of the wall)."""
    return -20341.7 * (np.exp(-100.0 * np.asarray(x, float) + 4.0) / 10.0 + 0.9)


@lru_cache(maxsize=1)
def mesh():
    """The layered slab (:data:`CHOICES`) with its exposed faces (``xmin``) sorted by s = y
    (the stations)."""
    layers = [(m, t, n) for _, m, t, n in CHOICES["layers"][0]]
    width, n_width, ratio = CHOICES["width"][0]
    m = thermal.layered_slab(layers, width, thermal.graded(n_width, width, ratio))
    exposed = m.faces["xmin"]
    m.faces["xmin"] = exposed = exposed[np.argsort(m.nodes[exposed].mean(axis=1)[:, 1],
                                                   kind="stable")]
    for j in range(len(exposed)):              # one named face set per heating station
        m.faces[f"station{j + 1}"] = exposed[j:j + 1]
    return m


def stations(m) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(names, face-centre x, nodal loads (nodes, S) of a unit flux on each station)."""
    exposed = m.faces["xmin"]
    s = m.nodes[exposed].mean(axis=1)[:, 1]
    loads = np.column_stack([thermal.boundary_flux_vector(m, f"station{j + 1}", 1.0)
                             for j in range(len(exposed))])
    return [f"wall{j + 1} (s = {1e3 * sj:.2f} mm)" for j, sj in enumerate(s)], s, loads


def _assemble(T):
    return thermal.assemble(mesh(), T)


@lru_cache(maxsize=1)
def fe_run():
    """The FE solution of the case: (times, T (k, nodes), station fluxes, seconds)."""
    import time
    m = mesh()
    _, x, _ = stations(m)
    q = flux_624(x)
    duration, n_snap = CHOICES["duration"][0], CHOICES["snapshots"][0]
    times = np.linspace(0.0, duration, n_snap + 1)
    t0 = time.perf_counter()
    t, T = solve_transient(m, CHOICES["T0"][0], times, [Flux("xmin", q)], scheme="cn",
                                   dt=CHOICES["fe_dt"][0], tol=1e-6)
    return t, T, q, time.perf_counter() - t0


def basis(n_modes: int | None = None) -> pod.PodBasis:
    """The POD basis of the FE snapshots about T0 (``n_modes`` default :data:`CHOICES`)."""
    _, T, _, _ = fe_run()
    return pod.pod(T.T, T_ref=CHOICES["T0"][0], n_modes=n_modes or CHOICES["n_modes"][0])


def training_box(b: pod.PodBasis) -> tuple[np.ndarray, np.ndarray]:
    """The snapshots' coordinate range widened by the margin of :data:`CHOICES`."""
    lo, hi = b.coordinate_range()
    pad = CHOICES["box_margin"][0] * (hi - lo)
    return lo - pad, hi + pad


@lru_cache(maxsize=4)
def projection(n_modes: int | None = None) -> GalerkinProjection:
    return GalerkinProjection(_assemble, basis(n_modes))


@lru_cache(maxsize=4)
def property_selection(n_modes: int | None = None, methods=("svd", "ls")):
    """Trained and selected property ROMs (:func:`.property_roms.fit_candidates`)."""
    g = projection(n_modes)
    lo, hi = training_box(g.basis)
    n_train, s_train, n_test, s_test = CHOICES["training"][0]
    return property_roms.fit_candidates(g.samples(n_train, s_train, lo, hi),
                                        g.samples(n_test, s_test, lo, hi), methods=methods)


def training_size_errors(sizes=(16, 32, 64, 128, 256), methods=("svd", "ls")) -> dict:
    """The best held-out normalised L-inf error per method against the training-set size (the
    seed's Figures 6.42/6.43), on the one held-out set of :data:`CHOICES`:
    ``{method: [error per size]}``."""
    g = projection()
    lo, hi = training_box(g.basis)
    _, s_train, n_test, s_test = CHOICES["training"][0]
    test = g.samples(n_test, s_test, lo, hi)
    out = {m: [] for m in methods}
    for n in sizes:
        sel = property_roms.fit_candidates(g.samples(n, s_train, lo, hi), test, methods=methods)
        for m in methods:
            out[m].append(sel.best[m].errors["max_rel"])
    return out


def constant_properties(n_modes: int | None = None):
    """The seed's constant-property model: the properties at the mean FE temperature field."""
    g = projection(n_modes)
    _, T, _, _ = fe_run()
    lo, hi = training_box(g.basis)
    y = g.packed(g.basis.project(T.mean(axis=0)))
    return property_roms.constant_model(y, lo, hi, g.n)


def rom_run(model, n_modes: int | None = None) -> np.ndarray:
    """The ROM's nodal temperatures at the FE snapshot times with property ``model`` (a
    surrogate of the packed properties, or None: the exact Galerkin projection)."""
    g = projection(n_modes)
    t, _, q, _ = fe_run()
    _, _, loads = stations(mesh())
    props = g.properties if model is None else \
        (lambda a: tr.unpack_properties(model.predict(a), g.n))
    dt = CHOICES["fe_dt"][0]
    per = int(round((t[1] - t[0]) / dt))
    a = tr.integrate(np.zeros(g.n), g.load(loads @ q), dt, per * (len(t) - 1), props)
    return g.basis.reconstruct(a[::per].T).T


def outputs(m) -> RomOutputs:
    """Stations (exposed faces), probes and material node groups of the slab."""
    names, _, loads = stations(m)
    top = m.faces["xmin"]
    weights = np.zeros((len(top), m.n_nodes))
    np.add.at(weights, (np.repeat(np.arange(len(top)), 2), top.ravel()), 0.5)
    layers = CHOICES["layers"][0]
    y_bounds = np.cumsum([0.0] + [t for _, _, t, _ in layers])
    probes = {"ballast at the exposed surface, s = 0": (0.0, 0.0),
              "TPS-skin bond line, 5 mm in": (0.005, y_bounds[2]),
              "TPS surface at mid-thickness": (0.0, 0.5 * (y_bounds[1] + y_bounds[2]))}
    nodes = [int(np.argmin(np.linalg.norm(m.nodes - np.array(p), axis=1)))
             for p in probes.values()]
    groups = [np.unique(m.elements[m.material == i]) for i in range(len(layers))]
    return RomOutputs(names, weights, loads, list(probes), np.array(nodes),
                      [f"{label} ({mat.name})" for label, mat, _, _ in layers], groups)


def sample_dataset(path: Path) -> Path:
    """``thermal_rom.npz`` of the ThermalRomSample FMU: 5 modes, the best SVD regression."""
    sel = property_selection()
    g = projection()
    return write_rom_dataset(Path(path) / "thermal_rom.npz", "sample_substructure", g.basis,
                             sel.best["svd"].model, outputs(mesh()), np.zeros(g.n),
                             CHOICES["fe_dt"][0])
