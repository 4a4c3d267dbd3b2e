"""The FE conduction mesh of the AFRL cruiser's all-movable control surface (the left elevon,
seed 5.1.2 and 6.1.3) and its heating-station mapping (:mod:`.surface_mesh`).

Geometry: the planform of the STRUCTURAL plate (:func:`hsv_cosim.builders.structures.plate.
cruiser_control_surface`, whose smeared plate has two Ti-834 skins at +-d/2, d = 4.3 % of the
local chord floored at 5 mm, spanwise spars and chordwise stiffeners between them) extruded
through the skin system of seed Figure 5.5 as the structural plate carries it (one definition
for both disciplines): from the outside in on each side a Rene 41 heat shield, Min-K
insulation, the Ti-834 skin centred at +-d/2, then the web core between the skins. The webs
(25.4 mm Ti-834 spars at pitch c/24 and stiffeners at pitch span/20) are smeared into a core
material of the titanium's conductivity and heat capacity times their volume fraction
(:data:`CHOICES` ``core_fraction``): it conducts through the thickness as the webs do, and
in-plane more than the real webs (isotropic smearing; the skins dominate in-plane conduction
anyway). Stations: the AeroCruiserElevon / HeatCruiserElevon stations (top, bottom, leading
edge; the root, tip and trailing-edge end faces adiabatic). The leading-edge end face takes
the leading-edge stations' heat over the whole column (CHOICES ``leading_edge``); across it the
heating FMU's wall patches (:func:`face_patches`) give each part of the skin system its own
wall temperature.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..structures import materials as mt, plate
from . import flight
from .surface_mesh import WETTED, SurfaceMesh, surface_mesh

COMPONENT = "cruiser_elevon"
SURFACE = "elevon_l"
SHIELD, INSULATION, SKIN, CORE = 0, 1, 2, 3    # material indices of the mesh
_G = plate.CRUISER_CONTROL_SURFACE


def _core_fraction() -> float:
    """Volume fraction of the spar and stiffener webs at the planform's mean chord."""
    c = 0.5 * (_G["root_chord"] + _G["tip_chord"])
    return _G["web_thickness"] * ((_G["n_spars"] + 1) / c + (_G["n_stiffeners"] + 1) / _G["span"])


#: name -> (value, unit, why)
CHOICES = {
    "planform": ((20, 14), "cells (chord, span)",
                 "the structural plate's mesh (plate.cruiser_control_surface defaults), so that "
                 "every plate node has its column of thermal nodes"),
    "layers": ((1, 2, 1, 2), "cells (heat shield, insulation, skin, half core)",
               "chosen: one cell per 1 mm Rene 41 shield and per 1.5 mm Ti skin (both conduct "
               "well, nearly isothermal through their thickness), two through the 10 mm Min-K "
               "(which carries the gradient) and two per half of the web core; 12 cells, 13 "
               "node levels per column"),
    "core_fraction": (_core_fraction(), "-",
                      "web volume fraction at the mean chord (2.75 m): 25.4 mm webs, 24 spar "
                      "pitches per chord and 20 stiffener pitches per span (seed 5.1.2 counts, "
                      "the structural plate's pitches)"),
    "held_range": ((100.0, 10000.0), "K",
                   "chosen: every material's tables held at their end values from 100 K and up "
                   "to 10000 K (the tables stop at 200-2000 K): flown at 10 km from Mach ~8 up "
                   "(the seed sweeps to Mach 19) the heat shield's radiative equilibrium is "
                   "beyond 2000 K and beyond any metal's melting point (Rene 41 ~1590 K); the "
                   "seed's study heats the surface there all the same, so the model does, with "
                   "no melting or ablation"),
    "leading_edge": ("the whole end face", "-",
                     "chosen: the leading-edge stations heat the column's whole end face (as "
                     "the IC3X fin's); the shield's wrap of the leading edge is not modelled: "
                     "heating the shield's end faces alone gives a non-monotone FE solution "
                     "(negative temperatures) on hexahedra 200 times wider than thick"),
    "thicknesses": ({k: _G[k] for k in ("heat_shield_thickness", "insulation_thickness",
                                        "skin_thickness")}, "m",
                    "the structural plate's skin system (plate.CRUISER_CONTROL_SURFACE)"),
}


def core_material(fraction: float) -> mt.ThermalMaterial:
    """The smeared web core: Ti-834's k and rho times ``fraction`` (its c_p unchanged)."""
    ti = mt.TI834_THERMAL

    def scaled(table, f):
        return [(T, f * v) for T, v in zip(table.T, table.values)]
    return mt.ThermalMaterial.from_tables(
        f"Ti-834 web core ({fraction:.3f} smeared)", k=scaled(ti.k_table, fraction),
        cp=scaled(ti.cp_table, 1.0), rho=scaled(ti.rho_table, fraction),
        sources={"all": f"Ti-834 (TI834_THERMAL) times the web volume fraction {fraction:.4f} "
                        "(k and rho; c_p per kg unchanged)"})


def held(material: mt.ThermalMaterial, lo: float, hi: float) -> mt.ThermalMaterial:
    """``material`` with its k, c_p and rho tables held at their end values over [lo, hi] K."""
    def ext(table):
        pairs = list(zip(table.T, table.values))
        if pairs[0][0] > lo:
            pairs.insert(0, (lo, pairs[0][1]))
        if pairs[-1][0] < hi:
            pairs.append((hi, pairs[-1][1]))
        return pairs
    return mt.ThermalMaterial.from_tables(
        material.name, k=ext(material.k_table), cp=ext(material.cp_table),
        rho=ext(material.rho_table),
        sources={**material.sources, "held": f"end values held over [{lo:g}, {hi:g}] K "
                                             "(elevon_mesh CHOICES held_range)"})


def _levels(depth) -> tuple[np.ndarray, np.ndarray]:
    """(plate nodes, levels) z of every column and the material of every cell layer, bottom
    first: shield, insulation, skin, core, core, skin, insulation, shield (:data:`CHOICES`)."""
    n_sh, n_in, n_sk, n_co = CHOICES["layers"][0]
    th = CHOICES["thicknesses"][0]
    t_sh, t_in, t_sk = (th[k] for k in ("heat_shield_thickness", "insulation_thickness",
                                        "skin_thickness"))
    half = 0.5 * np.asarray(depth, float)[:, None]
    core_top = half - 0.5 * t_sk                               # the skin is centred at +-d/2

    def spread(a, b, n):                                       # n cells from a to b (no b)
        return a + (b - a) * np.arange(n)[None, :] / n
    upper = np.hstack([spread(0.0 * half, core_top, n_co),
                       spread(core_top, half + 0.5 * t_sk, n_sk),
                       spread(half + 0.5 * t_sk, half + 0.5 * t_sk + t_in, n_in),
                       spread(half + 0.5 * t_sk + t_in, half + 0.5 * t_sk + t_in + t_sh, n_sh),
                       half + 0.5 * t_sk + t_in + t_sh])        # z >= 0, mid-plane first
    z = np.hstack([-upper[:, :0:-1], upper])                   # mirror the lower half
    half_cells = np.r_[np.full(n_co, CORE), np.full(n_sk, SKIN), np.full(n_in, INSULATION),
                       np.full(n_sh, SHIELD)]
    return z, np.r_[half_cells[::-1], half_cells]


def skin_levels() -> tuple[np.ndarray, np.ndarray]:
    """The node levels of the bottom and of the top skin (each skin's two bounding levels)."""
    n_sh, n_in, n_sk, n_co = CHOICES["layers"][0]
    bottom = n_sh + n_in + np.arange(n_sk + 1)
    top = 2 * (n_sh + n_in + n_sk + n_co) - bottom[::-1]
    return bottom, top


def end_face_part(level) -> np.ndarray:
    """The wall-patch part (heating_datasets CHOICES ``wall_patches_cruiser_elevon``) of an
    end face whose lower node level is ``level`` (bottom first): the cell layer counted from
    the nearer outer surface is a shield (``shield``), the outer or inner half of the Min-K
    (``insulation_outer``, ``insulation_inner``), or a skin or web-core layer (``structure``)."""
    n_sh, n_in, n_sk, n_co = CHOICES["layers"][0]
    n_cells = 2 * (n_sh + n_in + n_sk + n_co)
    level = np.asarray(level, int)
    out_in = np.minimum(level, n_cells - 1 - level)         # cell layers from the outside
    ins = out_in - n_sh                                      # index inside the Min-K
    return np.where(out_in < n_sh, "shield",
                    np.where(out_in >= n_sh + n_in, "structure",
                             np.where(2 * ins < n_in, "insulation_outer", "insulation_inner")))


def face_patches(m: SurfaceMesh) -> tuple[np.ndarray, list, np.ndarray]:
    """``(face_patch (f,), patch names, patch_station)``: the heating FMU's wall patch
    (:func:`hsv_cosim.builders.heating_datasets.wall_patches`) of every wetted face of ``m``:
    a leading-edge station's top and bottom faces its ``side`` patch, its end faces the part of
    their cell layer (:func:`end_face_part`); a face of any other station that station's one
    patch."""
    names, station = flight.heating_dataset(COMPONENT).patches()
    index = {n: j for j, n in enumerate(names)}
    st_names = flight.station_names(COMPONENT)
    level = np.empty(m.mesh.n_nodes, int)
    level[m.columns] = np.arange(m.columns.shape[1])[None, :]
    part = np.where(m.face_kind == "le", end_face_part(level[m.wetted].min(axis=1)), "side")
    face_patch = np.array([index.get(f"{st_names[s]}:{p}", index.get(st_names[s], -1))
                           for s, p in zip(m.face_station, part)])
    if np.any(face_patch < 0) or np.any(station[face_patch] != m.face_station):
        raise RuntimeError("the elevon's wetted faces do not map onto the heating FMU's wall "
                           "patches")
    return face_patch, names, station


@lru_cache(maxsize=1)
def elevon_mesh() -> SurfaceMesh:
    """The elevon's thermal mesh (:data:`CHOICES`), cached in the process."""
    model = plate.cruiser_control_surface(*CHOICES["planform"][0])
    z, cells = _levels(model.info["depth"])
    mats = [None] * 4
    mats[SHIELD], mats[INSULATION] = mt.RENE41_THERMAL, mt.MINK_THERMAL
    mats[SKIN], mats[CORE] = mt.TI834_THERMAL, core_material(CHOICES["core_fraction"][0])
    mats = [held(m, *CHOICES["held_range"][0]) for m in mats]
    bottom, top = skin_levels()
    return surface_mesh(model, CHOICES["planform"][0], z, cells, mats,
                        np.arange(bottom[0], top[-1] + 1), COMPONENT, SURFACE)


__all__ = ["COMPONENT", "CHOICES", "CORE", "INSULATION", "SHIELD", "SKIN", "SURFACE", "WETTED",
           "core_material", "elevon_mesh", "end_face_part", "face_patches", "skin_levels"]
