"""One FMU instance as the master sees it: FMI calls only, every status checked.

The wrapper resolves value references once, moves vectors of values with preallocated ctypes
arrays in one ``fmi2GetReal``/``fmi2SetReal`` call, saves and restores state, and collects the
FMU's log messages so that a failure can be reported with them. It works with any FMI 2.0
co-simulation FMU; the suite's own FMUs additionally carry a build annotation
(:class:`hsv_cosim.fmus.contract.BuildInfo`) that :func:`check_build_ids` compares.
"""
from __future__ import annotations

import ctypes
import shutil
import time as _time
import zipfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

from hsv_cosim.fmus import contract
from hsv_cosim.fmus.contract import BuildInfo

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class FmuError(RuntimeError):
    """An FMU call failed; the message names the instance, the call, the time and the FMU's log."""

    def __init__(self, component: str, call: str, status: int, time: float | None,
                 messages: list[str], detail: str = ""):
        self.component, self.call, self.status, self.time = component, call, status, time
        self.messages = messages
        at = "" if time is None else f" at t = {time:.9g} s"
        log = "".join(f"\n    {m}" for m in messages[-5:])
        super().__init__(f"{component}: {call} returned {STATUS_NAMES[status]}{at}"
                         f"{': ' + detail if detail else ''}{log}")


def read_build_info(fmu_path: Path) -> BuildInfo | None:
    """The suite's build annotation, or None for a foreign FMU; an annotation that breaks the
    contract raises :class:`hsv_cosim.fmus.contract.BuildAnnotationError` naming the FMU and
    the attribute."""
    with zipfile.ZipFile(fmu_path) as z:
        md = z.read("modelDescription.xml")
    try:
        return contract.read_build_info(md)
    except contract.BuildAnnotationError as e:
        raise contract.BuildAnnotationError(f"{fmu_path}: {e}") from None


class ValueVector:
    """Preallocated value references and values for one batched get or set on one FMU.
    ``read_at``: the component's :attr:`Component.changes` when :meth:`Component.get` last
    filled ``values`` (None: never), so that a reader can tell whether they are still current."""

    def __init__(self, vrs):
        self.n = len(vrs)
        self.vrs = (ctypes.c_uint32 * self.n)(*vrs)
        self.buf = (ctypes.c_double * self.n)()
        self.values = np.frombuffer(self.buf, dtype=np.float64)  # a view: no copies
        self.read_at = None


class Component:
    """An instantiated FMI 2.0 co-simulation FMU."""

    def __init__(self, name: str, fmu_path: Path, unzip_dir: str | None = None,
                 logging_on: bool = False):
        self.name = name
        self.path = Path(fmu_path)
        # counts the calls through this wrapper that may change what the FMU's outputs read
        # (set, step, state restore, reset, initialization): a vector read at the current count
        # holds the FMU's current values (:meth:`is_current`); calls that bypass the wrapper
        # (its fmpy object ``fmu``) are not counted
        self.changes = 0
        self.md = read_model_description(str(self.path))
        if self.md.coSimulation is None:
            raise FmuError(name, "load", ERROR, None, [], f"{self.path} is not a co-simulation FMU")
        self.variables = {v.name: v for v in self.md.modelVariables}
        # outputs that may depend on inputs at a communication point (absent dependencies: all)
        self.feedthrough = {u.variable.name for u in self.md.outputs
                            if u.dependencies is None or len(u.dependencies) > 0}
        try:
            self.build = read_build_info(self.path)
        except contract.BuildAnnotationError as e:
            raise FmuError(name, "load", ERROR, None, [], str(e)) from None
        # a folder we extract ourselves is ours to remove (close, or a failed __init__)
        self._owns_unzip_dir = unzip_dir is None
        self.unzip_dir = unzip_dir or extract(str(self.path))
        self.fmu = None
        self._instantiated = False
        try:
            self._load(name, logging_on)
        except BaseException:
            self._release()
            raise
        self.time: float | None = None
        self.can_state = bool(self.md.coSimulation.canGetAndSetFMUstate)
        self.can_serialize = bool(self.md.coSimulation.canSerializeFMUstate)
        self.wall_time = 0.0  # seconds spent in this FMU's get, set and doStep (run summary)

    def _load(self, name: str, logging_on: bool):
        """Load the library and instantiate (``__init__`` releases everything if this fails)."""
        self.messages: list[str] = []
        self._logger = fmi2CallbackLoggerTYPE(self._log)  # referenced for the FMU's lifetime
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = self._logger
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        try:
            self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
            self._instantiated = True
        except Exception:
            raise FmuError(name, "fmi2Instantiate", ERROR, None, self.messages,
                           f"could not instantiate {self.path}") from None
        self._c = self.fmu.component
        # fmpy's configured ctypes functions, called directly: they return the status instead of
        # raising (fmi2Discard is an answer, not an exception) and skip fmpy's per-call wrapper
        dll = self.fmu.dll
        self._fn = {n: getattr(dll, n) for n in (
            "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
            "fmi2GetReal", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString",
            "fmi2DoStep", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
            "fmi2Terminate")}
        # the calls of every window, bound once (a dict lookup fewer per call)
        self._get_real, self._set_real, self._do_step = (
            self._fn["fmi2GetReal"], self._fn["fmi2SetReal"], self._fn["fmi2DoStep"])

    def _release(self):
        """Free the instance (fmpy's freeInstance also unloads the library) or, when
        instantiation never succeeded, just unload the library; then remove the folder we
        extracted. Each Component extracts its own copy, so each loads its own library file;
        a shared ``unzip_dir`` loads one file several times, which the loader reference-counts."""
        try:
            if self.fmu is not None:
                if self._instantiated:
                    self.fmu.freeInstance()
                else:
                    self.fmu.freeLibrary()
        finally:
            if self._owns_unzip_dir:
                shutil.rmtree(self.unzip_dir, ignore_errors=True)

    # ---------------------------------------------------------------- helpers
    def _log(self, env, instance, status, category, message):
        self.messages.append(f"[{STATUS_NAMES[status]}] {message.decode('utf-8', 'replace')}")
        del self.messages[:-50]

    def _check(self, call: str, status: int, detail: str = ""):
        if status > WARNING:
            raise FmuError(self.name, call, status, self.time, self.messages, detail)
        return status

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.name} ({self.path.name}) has no variable {name!r}") from None

    def vector(self, names) -> ValueVector:
        """A batched transfer for Real variables ``names``."""
        vs = [self.variable(n) for n in names]
        wrong = [v.name for v in vs if v.type != "Real"]
        if wrong:
            raise TypeError(f"{self.name}: {wrong} are not Real variables")
        return ValueVector([v.valueReference for v in vs])

    # ---------------------------------------------------------------- life cycle
    def setup(self, start_time: float, stop_time: float | None = None):
        self.time = start_time
        self.changes += 1
        f = self._fn
        self._check("fmi2SetupExperiment", f["fmi2SetupExperiment"](
            self._c, 0, 0.0, start_time, 0 if stop_time is None else 1,
            0.0 if stop_time is None else stop_time))
        self._check("fmi2EnterInitializationMode", f["fmi2EnterInitializationMode"](self._c))

    def reset(self):
        """``fmi2Reset``: the instance as ``fmi2Instantiate`` left it (every variable at its
        start value; fixed parameters may be set again after :meth:`setup`)."""
        self.changes += 1
        try:
            self.fmu.reset()
        except Exception:  # fmpy raises its own exception type: report it as the FMU's
            raise FmuError(self.name, "fmi2Reset", ERROR, self.time, self.messages) from None

    def exit_initialization(self):
        self.changes += 1
        self._check("fmi2ExitInitializationMode", self._fn["fmi2ExitInitializationMode"](self._c))

    def set_start_values(self, values: dict):
        """Parameters and start values by name, any FMI type."""
        self.changes += 1
        for name, value in values.items():
            v = self.variable(name)
            vr = (ctypes.c_uint32 * 1)(v.valueReference)
            f = self._fn
            if v.type == "Real":
                st = f["fmi2SetReal"](self._c, vr, 1, (ctypes.c_double * 1)(float(value)))
            elif v.type in ("Integer", "Enumeration"):
                st = f["fmi2SetInteger"](self._c, vr, 1, (ctypes.c_int * 1)(int(value)))
            elif v.type == "Boolean":
                st = f["fmi2SetBoolean"](self._c, vr, 1, (ctypes.c_int * 1)(int(bool(value))))
            else:
                st = f["fmi2SetString"](self._c, vr, 1, (ctypes.c_char_p * 1)(str(value).encode()))
            self._check("fmi2Set" + v.type, st, f"{name} = {value!r}")

    def get(self, vec: ValueVector) -> np.ndarray:
        """Read into ``vec.values`` (returned, a view)."""
        if vec.n:
            w0 = _time.perf_counter()  # FMUs with algebraic outputs compute them when read
            status = self._get_real(self._c, vec.vrs, vec.n, vec.buf)
            self.wall_time += _time.perf_counter() - w0
            if status > WARNING:
                vec.read_at = None
                self._check("fmi2GetReal", status)
        vec.read_at = self.changes
        return vec.values

    def is_current(self, vec: ValueVector) -> bool:
        """Whether ``vec.values`` are what :meth:`get` would read now: read by it, and no call
        through this wrapper since that may have changed the FMU's outputs."""
        return vec.read_at == self.changes

    def set(self, vec: ValueVector, values=None):
        """Write ``values`` (or what is already in ``vec.values``)."""
        self.changes += 1
        if values is not None:
            vec.values[:] = values
        if vec.n:
            status = self._set_real(self._c, vec.vrs, vec.n, vec.buf)
            if status > WARNING:
                self._check("fmi2SetReal", status)

    def do_step(self, t: float, h: float) -> bool:
        """Step; True on fmi2OK/Warning, False on fmi2Discard; raises on Error/Fatal."""
        self.time = t
        self.changes += 1
        w0 = _time.perf_counter()
        status = self._do_step(self._c, t, h, 1)
        self.wall_time += _time.perf_counter() - w0
        if status == DISCARD:
            return False
        self._check("fmi2DoStep", status, f"step {h:.9g} s")
        self.time = t + h
        return True

    # ---------------------------------------------------------------- state
    def get_state(self, state=None):
        """Save the state (into ``state`` when given, as FMI allows)."""
        state = ctypes.c_void_p() if state is None else state
        self._check("fmi2GetFMUstate", self._fn["fmi2GetFMUstate"](self._c, ctypes.byref(state)))
        return state

    def set_state(self, state):
        self.changes += 1
        self._check("fmi2SetFMUstate", self._fn["fmi2SetFMUstate"](self._c, state))

    def free_state(self, state):
        self._check("fmi2FreeFMUstate", self._fn["fmi2FreeFMUstate"](self._c, ctypes.byref(state)))

    def serialize(self, state) -> bytes:
        try:
            return bytes(self.fmu.serializeFMUstate(state))
        except Exception:
            raise FmuError(self.name, "fmi2SerializeFMUstate", ERROR, self.time,
                           self.messages) from None

    def deserialize(self, data: bytes):
        try:
            return self.fmu.deSerializeFMUstate(data)
        except Exception:
            raise FmuError(self.name, "fmi2DeSerializeFMUstate", ERROR, self.time,
                           self.messages) from None

    def self_test_state(self, t: float, h: float, outputs: ValueVector):
        """Refuse an FMU whose state does not round-trip: save, two steps, restore, the same two
        steps again must give bit-identical ``outputs`` (two steps: state that shows only from
        the second step on, such as earlier time levels, is covered too); the FMU is left in its
        original state."""
        if not self.can_state:
            raise FmuError(self.name, "state self-test", ERROR, t, [],
                           "the FMU cannot get and set its state (canGetAndSetFMUstate is false), "
                           "so it cannot take part in an iterated coupling group")
        s0 = self.get_state()
        runs = []
        try:
            for _ in range(2):
                self.set_state(s0)
                rows = []
                for k in range(2):
                    self.do_step(t + k * h, h)
                    rows.append(self.get(outputs).copy())
                runs.append(np.array(rows))
            self.set_state(s0)
        finally:
            self.free_state(s0)
        self.time = t
        first, second = runs
        if not np.array_equal(first, second, equal_nan=True):
            step, k = np.argwhere(first != second)[0]
            vr = outputs.vrs[k]
            name = next(v.name for v in self.md.modelVariables if v.valueReference == vr
                        and v.type == "Real")
            raise FmuError(self.name, "state self-test", ERROR, t, self.messages,
                           f"restoring its saved state does not reproduce step {step + 1}: {name} "
                           f"was {first[step, k]!r} then {second[step, k]!r}; refusing to "
                           "iterate this FMU")

    def real_outputs(self) -> ValueVector:
        """All Real outputs, for the self-test."""
        return self.vector([v.name for v in self.md.modelVariables
                            if v.causality == "output" and v.type == "Real"])

    def close(self):
        """Terminate and free the instance; a second call does nothing."""
        if getattr(self, "_closed", False):
            return
        self._closed = True
        try:
            self._fn["fmi2Terminate"](self._c)
        finally:
            self._release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def check_build_ids(components) -> list[str]:
    """Our FMUs in one process: a bundle name must always mean the same code. Returns warnings
    (different suite versions mixed); raises when one bundle name has two code hashes."""
    by_bundle: dict[str, tuple[str, str]] = {}
    versions = {}
    for c in components:
        if c.build is None:
            continue
        seen = by_bundle.setdefault(c.build.bundle, (c.build.code_hash, c.name))
        if seen[0] != c.build.code_hash:
            raise FmuError(c.name, "build check", ERROR, None, [],
                           f"bundle {c.build.bundle} of {c.path.name} has code hash "
                           f"{c.build.code_hash}, but {seen[1]} loaded it with {seen[0]}")
        versions.setdefault(c.build.version, []).append(c.name)
    if len(versions) > 1:
        return [f"FMUs from different hsv-cosim versions in one run: {versions}"]
    return []
