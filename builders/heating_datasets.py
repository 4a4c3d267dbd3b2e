"""Heating FMU datasets (``resources/data/heating.npz``, the schema
:class:`~hsv_cosim.fmus.datasets.HeatingDataset`): one component's heating stations, taken from
the same panel mesh as the component's aero dataset (:mod:`.aero_datasets`), in the same order,
so that the aero FMU's ``p_e[i]``, ``T_e[i]``, ``M_e[i]``, ``V_e[i]`` feed the heating FMU's
inputs of the same names one to one.

Components: the IC3X body and fin 1 (the other fins are the same FMU: heating is invariant under
the aero FMU's ``mount_roll``), the cruiser body, left elevon and left rudder (the right ones by
the aero FMU's ``mirror_y``). Every value chosen here is in :data:`CHOICES`.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from ..fmus.datasets import HeatingDataset
from .aero_datasets import DATASETS, buried_root_faces
from .component_bases import vehicle_mesh

#: name -> (value, unit, where it came from)
CHOICES = {
    "emissivity_ic3x": (0.85, "-", "chosen: a silica TPS surface (the stand-in for the seed's "
                                   "Acusil-II, Table 5.5, which gives no emissivity); "
                                   "fused-silica coatings are 0.8-0.9"),
    "emissivity_cruiser": (0.8, "-", "chosen: an oxidised nickel superalloy skin (Rene 41, seed "
                                     "5.1, Table 5.2, gives no emissivity); 0.8 is the usual "
                                     "design value for oxidised superalloys"),
    "wall_temperature_ic3x": (238.0, "K", "seed 5.2.3: the substructure starts the cruise at a "
                                          "uniform 238 K"),
    "wall_temperature_cruiser": (293.0, "K", "seed 6.1.3: the control surface starts from a "
                                             "uniform 293 K reference state"),
    "wall_patches_cruiser_elevon": (
        ("side", "shield", "insulation_outer", "insulation_inner", "structure"), "-",
        "chosen: each leading-edge station's wall split into the parts of the elevon's FE "
        "model it heats (thermal_vehicle/elevon_mesh.py: the top and bottom faces beside the "
        "leading edge, and across the end face the Rene 41 shields, the outer and inner "
        "halves of the Min-K, the Ti-834 skins with the web core), each at its own wall "
        "temperature: one wall temperature for the whole end face (the station mean) heats "
        "the thin shields to radiative equilibrium within seconds and starves the titanium, "
        "whose own wall is 600-1300 K cooler (tests/benchmarks/elevon_heated_layers.py: the "
        "FE driven so gives 415 K on the leading-edge Ti at Mach 6, 50 s, where each face "
        "at its own temperature gives 1510 K)"),
}

#: the heating FMUs' components: heating dataset name -> aero dataset it shares the stations of
COMPONENTS = {"ic3x_body": "ic3x_body", "ic3x_fin": "ic3x_fin", "cruiser_body": "cruiser_body",
              "cruiser_elevon": "cruiser_elevon", "cruiser_rudder": "cruiser_rudder"}


def component_stations(aero_name: str) -> list:
    """The heating stations of the aero dataset ``aero_name``, in its order: the component's
    submesh stations that keep a wetted panel once the buried fin root faces are dropped (what
    :func:`.aero_datasets.make_dataset` keeps)."""
    ds = DATASETS[aero_name]
    mesh = vehicle_mesh(ds.vehicle, ds.n_panels).submesh(list(ds.groups), name=ds.name)
    buried = buried_root_faces(mesh)
    return [st for st in mesh.stations if np.setdiff1d(st.triangles, buried).size]


def wall_patches(name: str, station_names, station_kind) -> tuple[list, np.ndarray] | None:
    """(names, station index) of the heating FMU's wall patches of component ``name``: its
    leading-edge stations split into the parts of CHOICES ``wall_patches_<name>`` (named
    ``<station>:<part>``), every other station one patch of its own name; None where the
    component has no such choice (one patch per station)."""
    choice = CHOICES.get(f"wall_patches_{name}")
    if choice is None:
        return None
    names, station = [], []
    for s, (st, kind) in enumerate(zip(station_names, station_kind)):
        parts = choice[0] if kind == "leading_edge" else (None,)
        names += [str(st) if p is None else f"{st}:{p}" for p in parts]
        station += [s] * len(parts)
    return names, np.array(station, dtype=np.int64)


def heating_dataset(name: str) -> HeatingDataset:
    """The :class:`HeatingDataset` of component ``name`` (a key of :data:`COMPONENTS`), with
    its wall patches (:func:`wall_patches`) where it has them."""
    ds = DATASETS[COMPONENTS[name]]
    stations = component_stations(COMPONENTS[name])
    n = len(stations)
    patches = wall_patches(name, [st.name for st in stations], [st.kind for st in stations])
    return HeatingDataset(
        name=name, vehicle=ds.vehicle,
        station_names=np.array([st.name for st in stations], dtype="U64"),
        station_kind=np.array([st.kind for st in stations], dtype="U16"),
        station_running_length=np.array([st.running_length for st in stations]),
        station_radius=np.array([st.radius for st in stations]),
        station_sweep=np.array([st.sweep for st in stations]),
        station_emissivity=np.full(n, CHOICES[f"emissivity_{ds.vehicle}"][0]),
        wall_temperature=np.full(n, CHOICES[f"wall_temperature_{ds.vehicle}"][0]),
        patch_names=None if patches is None else np.array(patches[0], dtype="U64"),
        patch_station=None if patches is None else patches[1])


def resource_maker(name: str) -> Callable[[Path], None]:
    """For ``FmuSpec.make_resources``: writes ``heating.npz`` of component ``name``."""
    def make(folder: Path):
        heating_dataset(name).save(Path(folder) / HeatingDataset.FILE)
    make.__name__ = f"make_heating_{name}"
    return make
