"""Dataset schemas: the data files the builders write into an FMU's ``resources/data`` and its
slave reads (DESIGN section 2: one module that both sides import).

One dataclass per kind of dataset, whose fields are the file's keys:

* :class:`AeroDataset` (``aero.npz``): a component's panel mesh, control surfaces and hinges,
  heating stations, reference values and elastic shapes on the mesh vertices (the aero slave);
* :class:`HeatingDataset` (``heating.npz``): a component's heating stations, their kinds,
  running lengths, radii, sweeps and emissivities (the heating slave);
* :class:`FreeBodyDataset` and :class:`SubBodyDataset` (``structure.npz``, told apart by the key
  ``kind``): a structural ROM as a free main body in its modes, or as a displacement-driven
  sub-body with its free/restrained matrices and Ritz basis (the structure slaves), each with an
  optional :class:`ThermalModel` (the ``ts_*`` keys).

* :class:`ThermalRomDataset` (``thermal_rom.npz``): a POD thermal ROM with its property ROM
  (the thermal ROM slave).

(The flutter panel's two FMUs are the aero slave and the free-body structure slave: their files
are an :class:`AeroDataset` and a :class:`FreeBodyDataset`.)

Each dataset ``save(path)``\\ s itself as ``.npz`` (no pickles), ``load(path)``\\ s itself, and
``validate()``\\ s its keys: dtype kind, shape (named dimensions such as ``V``, the number of
mesh vertices, must agree between keys), finite floats, indices in range and ragged offsets that
fit; a violation raises :class:`DatasetError` naming the file, the key, what was expected and
what was found. It is bundled into FMUs, so it imports numpy only.
"""
from __future__ import annotations

import json
from dataclasses import MISSING, dataclass, field, fields
from pathlib import Path
from typing import ClassVar

import numpy as np

_KIND_NAMES = {"f": "float", "i": "integer", "U": "string"}
_SCALAR_TYPES = {"f": float, "i": int, "U": str}  # how a scalar key is held


class DatasetError(ValueError):
    """A dataset file that breaks its schema; ``source`` is the file, ``key`` the key (or None
    when the file as a whole cannot be read)."""

    def __init__(self, source, key: str | None, message: str):
        self.source, self.key = str(source), key
        super().__init__(f"dataset {self.source}: {message}")


def key(*shape, kind: str = "f", optional: bool = False, index: str | None = None,
        offsets: str | None = None):
    """A dataset key of ``shape`` (ints, dimension names such as ``"V"``, or ``"S+1"``) and dtype
    ``kind`` (``"f"`` float, ``"i"`` integer, ``"U"`` string). A scalar (no shape) is held as a
    Python ``float``, ``int`` or ``str``. ``index``: the values index dimension ``index`` (each
    in [0, n)); ``offsets``: the values are the offsets of the ragged key ``offsets`` (starting
    at 0, non-decreasing, ending at its length). An ``optional`` key may be absent (None)."""
    return field(default=None if optional else MISSING,
                 metadata={"shape": shape, "kind": kind, "index": index, "offsets": offsets})


def thermal_model():
    """The optional :class:`ThermalModel` of a structure dataset (its ``ts_*`` keys)."""
    return field(default=None, metadata={"thermal": True})


def pack_ragged(arrays) -> tuple[np.ndarray, np.ndarray]:
    """A list of integer arrays as ``(flat, offsets)``: item k is ``flat[offsets[k]:offsets[k+1]]``."""
    offsets = np.cumsum([0] + [len(a) for a in arrays]).astype(np.int64)
    flat = np.concatenate([np.asarray(a, dtype=np.int64) for a in arrays]) if arrays else \
        np.zeros(0, dtype=np.int64)
    return flat, offsets


def unpack_ragged(flat: np.ndarray, offsets: np.ndarray) -> list[np.ndarray]:
    """The inverse of :func:`pack_ragged`."""
    return [flat[offsets[k]:offsets[k + 1]] for k in range(len(offsets) - 1)]


@dataclass(frozen=True, eq=False)   # (arrays have no truth value: compare to_arrays())
class ThermalModel:
    """A structure's thermal model (a surrogate, or exact material parts, of k(c) and f(c)):
    the surrogate's ``meta`` dict and ``arrays`` (:func:`..physics.surrogate_eval.from_arrays`),
    and the typed ``coordinates`` (the names of the thermal coordinates c[1..n_c], None: unnamed)
    with their ``descriptions`` ({coordinate: text}, notes such as ``ranges`` beside them).
    Stored as the keys ``ts_<name>`` and the JSON ``ts_meta``, the coordinates and descriptions
    in it as ``thermal_coordinates`` and ``thermal_descriptions``. :meth:`validate` checks the
    surrogate kind and size (:attr:`kind`, :attr:`n_modes`), the training box (:attr:`lower`,
    :attr:`upper`, one entry per coordinate) and that every float array is finite."""

    meta: dict
    arrays: dict
    coordinates: tuple[str, ...] | None = None
    descriptions: dict | None = None

    PREFIX: ClassVar[str] = "ts_"
    META: ClassVar[str] = "ts_meta"
    COORDINATES: ClassVar[str] = "thermal_coordinates"   # their keys in ts_meta
    DESCRIPTIONS: ClassVar[str] = "thermal_descriptions"

    def __post_init__(self):
        for k in (self.COORDINATES, self.DESCRIPTIONS):
            if k in self.meta:
                raise TypeError(f"ThermalModel: {k!r} is a field (coordinates=, "
                                "descriptions=), not a surrogate meta key")
        if self.coordinates is not None:
            object.__setattr__(self, "coordinates", tuple(self.coordinates))

    @property
    def kind(self) -> str:
        """The surrogate kind (``polynomial``, ``material``, ``composite``, ...)."""
        return self.meta.get("kind")

    @property
    def n_modes(self) -> int:
        return self.meta.get("n_modes")

    @property
    def lower(self) -> np.ndarray:
        """The training box's lower corner (one entry per coordinate)."""
        return self.arrays.get("lower")

    @property
    def upper(self) -> np.ndarray:
        return self.arrays.get("upper")

    def to_arrays(self) -> dict[str, np.ndarray]:
        out = {f"{self.PREFIX}{k}": np.asarray(v) for k, v in self.arrays.items()}
        meta = dict(self.meta)
        if self.coordinates is not None:
            meta[self.COORDINATES] = list(self.coordinates)
        if self.descriptions is not None:
            meta[self.DESCRIPTIONS] = dict(self.descriptions)
        out[self.META] = np.array(json.dumps(meta, sort_keys=True))
        return out

    def validate(self, source):
        """Raise :class:`DatasetError` (key ``ts_meta`` or ``ts_<name>``) unless the model is
        well formed: a kind, a positive number of modes, a finite training box of n_c entries
        (lower <= upper) matching the n_c coordinate names, descriptions as text, finite
        float arrays."""
        def fail(name, message):
            raise DatasetError(source, name, message)
        m = self.META
        if not isinstance(self.kind, str) or not self.kind:
            fail(m, f"key {m!r} should name the surrogate kind ('kind'), found {self.kind!r}")
        if not isinstance(self.n_modes, int) or isinstance(self.n_modes, bool) \
                or self.n_modes < 1:
            fail(m, f"key {m!r} should give a positive integer 'n_modes', found {self.n_modes!r}")
        for name, value in self.arrays.items():
            value = np.asarray(value)
            if value.dtype.kind == "f" and not np.all(np.isfinite(value)):
                fail(self.PREFIX + name, f"key {self.PREFIX + name!r} has "
                                         f"{int(np.sum(~np.isfinite(value)))} non-finite values")
        box = []
        for name in ("lower", "upper"):
            value = self.arrays.get(name)
            key_name = self.PREFIX + name
            if value is None:
                fail(key_name, f"key {key_name!r} (the training box) is missing")
            value = np.asarray(value)
            if value.dtype.kind != "f" or value.ndim != 1 or (box and value.shape != box[0].shape):
                fail(key_name, f"key {key_name!r} should have shape (n_c,) of float"
                               f"{f' (n_c={len(box[0])} from {self.PREFIX}lower)' if box else ''}"
                               f", found shape {value.shape} of {value.dtype}")
            box.append(value)
        if np.any(box[0] > box[1]):
            fail(self.PREFIX + "upper", f"key {self.PREFIX}upper is below {self.PREFIX}lower")
        n_c = len(box[0])
        if self.coordinates is not None:
            c = self.coordinates
            if not all(isinstance(x, str) and x for x in c) or len(set(c)) != len(c):
                fail(m, f"{self.COORDINATES} in {m!r} should be distinct names, found {list(c)}")
            if len(c) != n_c:
                fail(m, f"{self.COORDINATES} in {m!r} names {len(c)} coordinates, the training "
                        f"box ({self.PREFIX}lower) has n_c={n_c}")
        if self.descriptions is not None:
            d = self.descriptions
            if not isinstance(d, dict) or not all(isinstance(k, str) and isinstance(v, str)
                                                  for k, v in d.items()):
                fail(m, f"{self.DESCRIPTIONS} in {m!r} should map names to text, found {d!r}")
            missing = [x for x in (self.coordinates or ()) if x not in d]
            if missing:
                fail(m, f"{self.DESCRIPTIONS} in {m!r} does not describe {missing}")

    @classmethod
    def from_arrays(cls, raw: dict, source) -> ThermalModel | None:
        """The thermal model among a file's ``raw`` arrays, or None when it has none."""
        if cls.META not in raw:
            return None
        try:
            meta = json.loads(str(raw[cls.META]))
        except ValueError as e:
            raise DatasetError(source, cls.META, f"key {cls.META!r} is not JSON: {e}") from None
        if not isinstance(meta, dict):
            raise DatasetError(source, cls.META, f"key {cls.META!r} should be a JSON object, "
                                                 f"found {type(meta).__name__}")
        arrays = {k[len(cls.PREFIX):]: v for k, v in raw.items()
                  if k.startswith(cls.PREFIX) and k != cls.META}
        coordinates = meta.pop(cls.COORDINATES, None)
        descriptions = meta.pop(cls.DESCRIPTIONS, None)
        if coordinates is not None and not isinstance(coordinates, list):
            raise DatasetError(source, cls.META, f"{cls.COORDINATES} in {cls.META!r} should be a "
                                                 f"list of names, found {coordinates!r}")
        return cls(meta, arrays, coordinates, descriptions)


def _dims(spec: tuple, bound: dict) -> tuple[list, list[str], list[str]]:
    """For a shape ``spec``: the expected sizes (None where a name is not bound yet), their text
    (``V=726``) and where the bound names came from (``V from 'vertices'``)."""
    sizes, text, origins = [], [], []
    for d in spec:
        if isinstance(d, int):
            sizes.append(d)
            text.append(str(d))
            continue
        name, _, plus = d.partition("+")
        n = bound.get(name)
        sizes.append(None if n is None else n[0] + int(plus or 0))
        text.append(d if n is None else f"{d}={sizes[-1]}")
        if n is not None and f"{name} from {n[1]!r}" not in origins:
            origins.append(f"{name} from {n[1]!r}")
    return sizes, text, origins


class Dataset:
    """What every dataset schema does; subclasses are keyword-only frozen dataclasses whose
    fields are declared with :func:`key` (and :func:`thermal_model`), without ``==`` (compare
    their :meth:`to_arrays`)."""

    FILE: ClassVar[str]             # its name in resources/data
    KIND: ClassVar[str | None] = None  # the value of its "kind" key, if the file has one

    # ---------------------------------------------------------------- writing
    def to_arrays(self) -> dict[str, np.ndarray]:
        """The file's keys, in field order (``kind`` first)."""
        out = {} if self.KIND is None else {"kind": np.array(self.KIND)}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None:
                continue
            if isinstance(value, ThermalModel):
                out.update(value.to_arrays())
            else:
                out[f.name] = value if isinstance(value, np.ndarray) else np.array(value)
        return out

    def save(self, path) -> Path:
        """Validate, then write ``path`` (compressed ``.npz``)."""
        self.validate(path)
        np.savez_compressed(path, **self.to_arrays())
        return Path(path)

    # ---------------------------------------------------------------- reading
    @classmethod
    def load(cls, path):
        """Read and validate ``path``; :class:`DatasetError` names what is wrong."""
        try:
            with np.load(path, allow_pickle=False) as d:
                raw = {k: d[k] for k in d.files}
        except Exception as e:  # any failure to read it: missing, empty, truncated, corrupt
            raise DatasetError(path, None, f"cannot be read ({cls.__name__}): "
                                           f"{type(e).__name__}: {e}") from None
        return cls.from_arrays(raw, path)

    @classmethod
    def from_arrays(cls, raw: dict, source="<arrays>"):
        """The dataset from a file's ``raw`` arrays (``source`` names the file in errors)."""
        if cls.KIND is not None and str(raw.get("kind")) != cls.KIND:
            found = "has no key 'kind'" if "kind" not in raw else \
                f"is a {raw['kind']!s} dataset (key 'kind')"
            raise DatasetError(source, "kind", f"{found}, this FMU needs a {cls.KIND} one")
        values = {}
        for f in fields(cls):
            if f.metadata.get("thermal"):
                values[f.name] = ThermalModel.from_arrays(raw, source)
                continue
            if f.name not in raw:
                if f.default is MISSING:
                    raise DatasetError(source, f.name, f"key {f.name!r} is missing "
                                                       f"({cls.__name__} needs it)")
                continue
            a = raw[f.name]
            if not f.metadata["shape"] and a.ndim == 0:  # scalars as Python values
                a = _SCALAR_TYPES[f.metadata["kind"]](a) \
                    if a.dtype.kind == f.metadata["kind"] else a
            values[f.name] = a
        dataset = cls(**values)
        dataset.validate(source)
        return dataset

    # ---------------------------------------------------------------- checking
    def validate(self, source=None):
        """Check every key against the schema; raises :class:`DatasetError` on the first
        violation (``source`` names the file in the message)."""
        source = f"<{type(self).__name__}>" if source is None else source
        bound: dict[str, tuple[int, str]] = {}   # dimension name -> (size, key it came from)
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, ThermalModel):
                value.validate(source)
            if value is None or isinstance(value, ThermalModel):
                continue
            self._check_key(source, f.name, value, f.metadata, bound)
        for f in fields(self):
            value, meta = getattr(self, f.name), f.metadata
            if value is not None and meta.get("index"):
                n, value = bound[meta["index"]][0], np.asarray(value)
                if value.size and (value.min() < 0 or value.max() >= n):
                    raise DatasetError(source, f.name,
                                       f"key {f.name!r} indexes {meta['index']}={n} "
                                       f"(from {bound[meta['index']][1]!r}) but holds "
                                       f"[{value.min()}, {value.max()}]")
            if value is not None and meta.get("offsets"):
                n = len(getattr(self, meta["offsets"]))
                if value[0] != 0 or value[-1] != n or np.any(np.diff(value) < 0):
                    raise DatasetError(source, f.name,
                                       f"key {f.name!r} should be offsets into "
                                       f"{meta['offsets']!r} (from 0, non-decreasing, to {n}), "
                                       f"found {value[:3]}...{value[-3:]}")

    @staticmethod
    def _check_key(source, name: str, value, meta, bound: dict):
        spec, kind = meta["shape"], meta["kind"]
        sizes, text, origins = _dims(spec, bound)
        expected = f"shape ({', '.join(text)}{',' if len(text) == 1 else ''}) of {_KIND_NAMES[kind]}"
        if origins:
            expected += f" ({', '.join(origins)})"
        if not spec and not isinstance(value, np.ndarray):
            ok = isinstance(value, _SCALAR_TYPES[kind])
            found = f"{type(value).__name__} {value!r}"
        else:
            ok = (isinstance(value, np.ndarray) and value.dtype.kind == kind
                  and value.ndim == len(spec)
                  and all(s is None or s == n for s, n in zip(sizes, value.shape)))
            found = (f"shape {value.shape} of {value.dtype}" if isinstance(value, np.ndarray)
                     else type(value).__name__)
        if not ok:
            raise DatasetError(source, name, f"key {name!r} should have {expected}, found {found}")
        for d, n in zip(spec, np.shape(value)):
            if isinstance(d, str):
                dim, _, plus = d.partition("+")
                bound.setdefault(dim, (n - int(plus or 0), name))
        if kind == "f" and not np.all(np.isfinite(value)):
            raise DatasetError(source, name, f"key {name!r} holds non-finite values")


@dataclass(frozen=True, kw_only=True, eq=False)
class AeroDataset(Dataset):
    """One vehicle component's aero data (``aero.npz``): V mesh vertices, T triangles in G
    groups, S control surfaces (S >= 0), M elastic shapes (and, for a sub-body, its root point),
    N heating stations."""

    FILE: ClassVar[str] = "aero.npz"

    name: str = key(kind="U")
    vehicle: str = key(kind="U")
    vertices: np.ndarray = key("V", 3)
    triangles: np.ndarray = key("T", 3, kind="i", index="V")
    group_index: np.ndarray = key("T", kind="i", index="G")
    group_names: np.ndarray = key("G", kind="U")
    surface_names: np.ndarray = key("S", kind="U")
    surface_vertices: np.ndarray = key("SV", kind="i", index="V")    # ragged, per surface
    surface_offsets: np.ndarray = key("S+1", kind="i", offsets="surface_vertices")
    hinge_points: np.ndarray = key("S", 3)
    hinge_axes: np.ndarray = key("S", 3)
    # hinges of the mirrored surfaces (mirror_y): the right-hand twin's as the vehicle defines it
    mirror_hinge_points: np.ndarray = key("S", 3)
    mirror_hinge_axes: np.ndarray = key("S", 3)
    deflection_limit: np.ndarray = key("S")
    modes: np.ndarray = key("M", "V", 3)
    mode_freqs: np.ndarray = key("M")
    mode_names: np.ndarray | None = key("M", kind="U", optional=True)
    root_point: np.ndarray | None = key(3, optional=True)   # a sub-body: its root's rigid motion
    # shapes of a main body carrying rigid surfaces: per shape and surface the translation and
    # section rotation (body axes, per unit amplitude) at the surface's hinge point; the surface
    # then moves rigidly with that section, its deflection turning only the rest of the shape.
    # Absent, or a row of zeros: a shape of the surface's own, turned whole with its deflection
    hinge_shapes: np.ndarray | None = key("M", "S", 6, optional=True)
    station_names: np.ndarray = key("N", kind="U")
    station_triangles: np.ndarray = key("NT", kind="i", index="T")   # ragged, per station
    station_offsets: np.ndarray = key("N+1", kind="i", offsets="station_triangles")
    station_running_length: np.ndarray = key("N")
    station_kind: np.ndarray = key("N", kind="U")
    station_radius: np.ndarray = key("N")
    ref_point: np.ndarray = key(3)
    s_ref: float = key()
    c_ref: float = key()
    b_ref: float = key()

    def surface_vertex_lists(self) -> list[np.ndarray]:
        """The vertices of each control surface."""
        return unpack_ragged(self.surface_vertices, self.surface_offsets)

    def station_triangle_lists(self) -> list[np.ndarray]:
        """The triangles of each heating station."""
        return unpack_ragged(self.station_triangles, self.station_offsets)


@dataclass(frozen=True, kw_only=True, eq=False)
class HeatingDataset(Dataset):
    """One component's heating stations (``heating.npz``, the heating slave): N stations in the
    order of the component's :class:`AeroDataset` (whose ``p_e[i]`` ... feed them), each with
    its kind (``stagnation``, ``leading_edge`` or ``surface``, :mod:`..physics.heating`),
    boundary-layer running length (m), nose or leading-edge radius (m, 0 where unused),
    leading-edge sweep (rad), wall emissivity and the wall temperature the FMU starts from (K,
    the start value of its ``T_w[i]`` inputs).

    Optional wall patches (W): where one station's wall spans parts at very different
    temperatures (a leading edge across a layered skin), ``patch_names`` and ``patch_station``
    (the station whose edge conditions and geometry each patch takes) make the FMU's wall
    temperatures ``T_w[j]`` and its fluxes per patch instead of per station; its edge inputs
    stay per station. Absent: one patch per station."""

    FILE: ClassVar[str] = "heating.npz"

    name: str = key(kind="U")
    vehicle: str = key(kind="U")
    station_names: np.ndarray = key("N", kind="U")
    station_kind: np.ndarray = key("N", kind="U")
    station_running_length: np.ndarray = key("N")
    station_radius: np.ndarray = key("N")
    station_sweep: np.ndarray = key("N")
    station_emissivity: np.ndarray = key("N")
    wall_temperature: np.ndarray = key("N")
    patch_names: np.ndarray | None = key("W", kind="U", optional=True)
    patch_station: np.ndarray | None = key("W", kind="i", optional=True, index="N")

    def patches(self) -> tuple[list, np.ndarray]:
        """(names, station index) of the wall patches: the stations themselves when the
        dataset has none."""
        if (self.patch_names is None) != (self.patch_station is None):
            raise ValueError("patch_names and patch_station come together")
        if self.patch_station is None:
            return [str(s) for s in self.station_names], np.arange(len(self.station_names))
        return [str(s) for s in self.patch_names], np.asarray(self.patch_station, np.intp)


@dataclass(frozen=True, kw_only=True, eq=False)
class FreeBodyDataset(Dataset):
    """A free main body in M modes with A attachment points (``structure.npz``, kind "free")."""

    FILE: ClassVar[str] = "structure.npz"
    KIND: ClassVar[str] = "free"

    name: str = key(kind="U")
    thermal: ThermalModel | None = thermal_model()
    omega: np.ndarray = key("M")                       # rad/s
    zeta: np.ndarray = key("M")                        # modal damping ratios
    attachment_names: np.ndarray = key("A", kind="U")
    attachment_points: np.ndarray = key("A", 3)
    attachment_shapes: np.ndarray = key("A", 6, "M")   # (attachment, translation+rotation, mode)
    mode_names: np.ndarray = key("M", kind="U")


@dataclass(frozen=True, kw_only=True, eq=False)
class SubBodyDataset(Dataset):
    """A displacement-driven sub-body (``structure.npz``, kind "sub-body"): U free DOFs, the six
    coordinates of its root point as the restrained ones, an M-vector basis on the free DOFs."""

    FILE: ClassVar[str] = "structure.npz"
    KIND: ClassVar[str] = "sub-body"

    name: str = key(kind="U")
    Kuu: np.ndarray = key("U", "U")
    Kur: np.ndarray = key("U", 6)
    Muu: np.ndarray = key("U", "U")
    Mur: np.ndarray = key("U", 6)
    Krr: np.ndarray = key(6, 6)
    Mrr: np.ndarray = key(6, 6)
    phi: np.ndarray = key("U", "M")
    omega: np.ndarray = key("M")          # generalised frequencies sqrt(k_jj), rad/s
    zeta: np.ndarray = key("M")
    root_point: np.ndarray = key(3)
    hinge_axis: np.ndarray = key(3)
    plate_to_body: np.ndarray = key(3, 3)
    tip_w_index: int = key(kind="i", index="U")  # the free DOF of the tip deflection output
    mode_names: np.ndarray = key("M", kind="U")
    mirror_hinge_axis: np.ndarray | None = key(3, optional=True)  # the right-hand twin's, built
    thermal: ThermalModel | None = thermal_model()


@dataclass(frozen=True, kw_only=True, eq=False)
class ThermalRomDataset(Dataset):
    """A POD thermal ROM (``thermal_rom.npz``, seed 2.6, 3.2; :mod:`..physics.thermal_rom`):
    M orthonormal modes about a uniform reference temperature on V FE nodes, N heating stations,
    P probes, G materials. The property ROM of C_r(a), K_r(a), g_r(a) is the ``properties``
    model (the ``ts_*`` keys, a :mod:`..physics.surrogate_eval` model with the layout of
    :func:`..physics.thermal_rom.pack_properties`); its training box is ``lower``, ``upper``."""

    FILE: ClassVar[str] = "thermal_rom.npz"

    name: str = key(kind="U")
    T_ref: float = key()                    # K, uniform reference temperature of the expansion
    a_init: np.ndarray = key("M")           # initial modal coordinates (K)
    lower: np.ndarray = key("M")            # training range of the coordinates (K)
    upper: np.ndarray = key("M")
    node_modes: np.ndarray = key("V", "M")  # POD modes at every node (for the extremes)
    material_names: np.ndarray = key("G", kind="U")
    material_nodes: np.ndarray = key("GV", kind="i", index="V")   # ragged, per material
    material_offsets: np.ndarray = key("G+1", kind="i", offsets="material_nodes")
    station_names: np.ndarray = key("N", kind="U")
    station_modes: np.ndarray = key("N", "M")   # wall temperature at a station = T_ref + row @ a
    flux_modes: np.ndarray = key("M", "N")      # Phi^T B: generalised load per unit station flux
    probe_names: np.ndarray = key("P", kind="U")
    probe_modes: np.ndarray = key("P", "M")
    max_substep: float = key()              # s, default internal Crank-Nicolson step
    properties: ThermalModel = thermal_model()

    def material_node_lists(self) -> list[np.ndarray]:
        """The nodes of each material."""
        return unpack_ragged(self.material_nodes, self.material_offsets)
