"""The shell every suite slave is built on: typed variable stores, bulk transfers, state, errors.

A slave registers its interface through :meth:`HsvSlave.real` (and friends), which keeps the value
of every variable of one type in a numpy array indexed by value reference. The bulk FMI hooks
(``get_real``/``set_real``) are then one fancy-indexing operation instead of one Python call per
variable, and saving the FMU state is a copy of a handful of arrays.

Errors: a slave raises :class:`FmuInputError` (bad input, names variable, value and limit) or any
other exception; the suite's FMI export library turns it into ``fmi2Error`` with the message and
keeps the instance usable. ``do_step`` returns ``False`` only to ask for a smaller step
(``fmi2Discard``, DESIGN section 4.4).

Everything in ``self.__dict__`` is FMU state and is copied by ``_get_fmu_state`` (independently,
without ``copy.deepcopy`` for what slaves hold: see ``_copy_value``; a slave that declares
``IMMUTABLE_STATE`` shares its objects and copies only the value stores), except the
interface bookkeeping named in ``_NOT_STATE``, the value indices a slave keeps in attributes named
``k_*`` (inputs, parameters) and ``o_*`` (outputs), and the read-only data it puts in
``self.static`` (meshes, ROM matrices loaded from ``resources/``): forgetting to list a new
attribute can therefore never give a wrong rollback, only a slower one.
"""
from __future__ import annotations

import copy
import dataclasses
import functools
import os
import pickle
from types import SimpleNamespace
from typing import Iterable, NamedTuple, Sequence

import numpy as np
from pythonfmu import Fmi2Slave
from pythonfmu.enums import Fmi2Causality, Fmi2Initial, Fmi2Variability
from pythonfmu.variables import Boolean, Integer, Real

from .. import BUILD_INFO
from ..contract import DATA_FOLDER
from ..datasets import DatasetError

_NOT_STATE = frozenset({
    "vars", "static", "log_queue", "resources", "instance_name", "visible", "guid", "author",
    "license", "version", "copyright", "modelName", "description", "default_experiment", "_meta",
    "_input_vrs", "_fixed_vrs", "_limits", "_type_of", "_kind", "_idx", "_input_mask",
    "_fixed_mask", "_lo", "_hi", "real_names", "_plans", "_state_keys", "_n_attrs",
    "_out_r", "_in_r", "_stepping", "_real_causality",
    "_in_init",  # the FMI mode is the instance's, not part of a state that may be restored
})
_STATE_MAGIC = b"HSVSTATE1"
_STORES = ("_r", "_i", "_b", "_s")  # the typed value stores, written in place by sets and steps


_IMMUTABLE = (int, float, bool, str, bytes, type(None), np.generic)


def _copy_value(v):
    """An independent copy of one state value without ``copy.deepcopy`` (its memo and dispatch
    cost tens of microseconds on the structures' time levels): arrays copied, immutable scalars,
    frozen dataclasses and tuples of immutables shared, lists, tuples and dicts copied element
    by element, the slaves' (non-frozen) state dataclasses by their own ``copy()`` (which must
    return an independent copy: the physics' time-level classes do) or field by field; anything
    else deep-copied. The copier is looked up by the value's exact type (:func:`_copier`,
    cached): a state copy is a dict lookup per value, not a chain of isinstance tests."""
    t = type(v)
    fn = _COPIERS.get(t)
    if fn is None:
        fn = _COPIERS[t] = _copier(t)
    return fn(v)


def _share(v):
    return v


def _own_copy(v):
    return v.copy()


def _copy_list(v):
    return [_copy_value(e) for e in v]


def _copy_tuple(v):
    return v if all(isinstance(e, _IMMUTABLE) for e in v) else tuple(map(_copy_value, v))


def _copy_dict(v):
    return {k: _copy_value(e) for k, e in v.items()}


def _copy_fields(v):
    out = copy.copy(v)
    for f in dataclasses.fields(v):
        setattr(out, f.name, _copy_value(getattr(v, f.name)))
    return out


def _copier(t: type):
    """How :func:`_copy_value` copies a value of exact type ``t`` (the rules in its docstring;
    subclasses of list, tuple and dict are deep-copied, as they were)."""
    if issubclass(t, np.ndarray):
        return np.ndarray.copy if t is np.ndarray else _own_copy
    if issubclass(t, _IMMUTABLE):
        return _share
    special = {list: _copy_list, tuple: _copy_tuple, dict: _copy_dict}.get(t)
    if special is not None:
        return special
    params = getattr(t, "__dataclass_params__", None)
    if params is not None:
        if params.frozen:
            return _share
        if "copy" in t.__dict__:  # a state class that says how to copy itself (independently)
            return _own_copy
        return _copy_fields
    return copy.deepcopy


#: exact type -> its copier (filled as types are met; a slave holds a handful of types)
_COPIERS: dict[type, object] = {}


def _shared_state(d: dict, out: dict | None = None) -> dict:
    """A state dict of a slave with ``IMMUTABLE_STATE``: its objects shared, its typed stores
    (written in place by sets and steps) copied; written into ``out`` (a new dict holding
    ``d``'s entries already: no second copy of the dict) when given."""
    if out is None:
        out = dict(d)
    for k in _STORES:
        out[k] = d[k].copy()
    return out


def _copy_state(d: dict) -> dict:
    """A deep copy of a state dict, fast for what slaves hold (:func:`_copy_value`)."""
    return {k: _copy_value(v) for k, v in d.items()}


class _Plan(NamedTuple):
    """What a bulk get/set needs for one list of value references (see ``HsvSlave._plan``)."""

    vrs: np.ndarray        # the value references
    idx: np.ndarray        # their positions in the typed store
    settable: bool         # all are inputs or parameters
    fixed: bool            # some are fixed parameters
    lo: np.ndarray | None  # declared limits, None when none is declared
    hi: np.ndarray | None
    lo_f: np.ndarray | None  # the limits clipped to the finite doubles: a value is finite and
    hi_f: np.ndarray | None  # within its limits if and only if lo_f <= value <= hi_f


#: the number of True entries of a boolean array: ``== size`` is ``.all()`` at a third of its
#: cost on the short arrays of a set or a step (a reduction's set-up is most of it)
_count_true = np.count_nonzero


class FmuInputError(ValueError):
    """Bad input: the message names the variable, the value and the limit it broke."""


def _checked_step(fn):
    """Wrap a slave's ``do_step`` (done for every subclass that defines one, see
    :meth:`HsvSlave.__init_subclass__`): the step either publishes finite outputs or leaves the
    FMU as it was before it and raises :class:`FmuInputError` naming the inputs that caused it.
    A step that raises is rolled back too, so a later step with sane inputs is never poisoned."""

    @functools.wraps(fn)
    def do_step(self, current_time, step_size):
        if self._stepping:  # a subclass's do_step calling super().do_step: checked once, outside
            return fn(self, current_time, step_size)
        before = self._step_snapshot()
        self._stepping = True
        try:
            result = fn(self, current_time, step_size)
            if result is True or (type(result) is not bool and result in (0, 1)):
                bad = self._nonfinite_outputs()
                if bad.size:
                    raise FmuInputError(self._blame(
                        bad, f"doStep from t = {current_time!r} s (h = {step_size!r} s)"))
                if self.STEP_REFRESHES_OUTPUTS:
                    self._stale = False
                if not self._stale:  # else the feedthrough outputs are checked when read
                    self._good_in = self._r[self._in_r]  # fancy indexing: a copy already
            return result
        except FmuInputError:
            self._step_rollback(before)
            raise
        except Exception as e:  # a physics routine's own check: say which inputs caused it
            self._step_rollback(before)
            raise FmuInputError(f"doStep from t = {current_time!r} s (h = {step_size!r} s): "
                                f"{type(e).__name__}: {e}; caused by input {self.suspects()}; "
                                "the FMU is left as it was before") from e
        except BaseException:
            self._step_rollback(before)
            raise
        finally:
            self._stepping = False

    do_step._hsv_checked = True
    return do_step


_KIND_CODES = {"r": 0, "i": 1, "b": 2, "s": 3}
_KIND_NAMES = {"r": "Real", "i": "Integer", "b": "Boolean", "s": "String"}


def _causality(name: str) -> Fmi2Causality:
    return Fmi2Causality[name]


class HsvSlave(Fmi2Slave):
    """Base class of all suite slaves (FMI 2.0 co-simulation through pythonfmu)."""

    author = "hsv-cosim developers"
    license = "MIT"

    #: True when the slave never changes an object its state attributes hold: it rebinds the
    #: attribute (``self.state = new``) and writes only the typed stores (``self.r`` ...) in
    #: place. A saved state, a restore and the rollback of a failed step then share those
    #: objects and copy only the stores (:meth:`_shared_state`), instead of copying every time
    #: level. Tested per slave: a failed step leaves the state as it was, a save, step, restore
    #: and step repeats the step bit for bit (tests/fmu/test_fmu_contract.py).
    IMMUTABLE_STATE = False
    #: True when ``do_step`` writes every feedthrough output (``depends_on``) from the inputs
    #: it steps with: the outputs are current after the step and are not computed again when
    #: read before the next input change.
    STEP_REFRESHES_OUTPUTS = False

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        step = cls.__dict__.get("do_step")
        if step is not None and not getattr(step, "_hsv_checked", False):
            cls.do_step = _checked_step(step)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.static = SimpleNamespace()
        self._meta: dict[str, dict] = {}
        self._input_vrs: list[int] = []
        self._fixed_vrs: set[int] = set()
        self._limits: dict[int, tuple[float, float, str]] = {}
        self._r: list[float] | np.ndarray = []
        self.real_names: list[str] = []  # name of the Real variable stored at self.r[k]
        self._i: list[int] | np.ndarray = []
        self._b: list[bool] | np.ndarray = []
        self._s: list[str] = []
        self._type_of: dict[int, tuple[str, int]] = {}
        self._real_causality: list[str] = []
        self.initialized = False
        self._stale = False  # inputs changed since the feedthrough outputs were computed
        self._in_init = False      # between fmi2EnterInitializationMode and its exit
        self._init_dirty = True    # something was set since the initial outputs were computed
        self._stepping = False
        self._plans: dict[tuple, _Plan] = {}

    def load_dataset(self, schema):
        """The FMU's dataset of ``schema`` (a :mod:`..datasets` class) from
        ``resources/data/<schema.FILE>``, validated; a missing, unreadable or misshapen file is
        an :class:`FmuInputError` naming the file and the key (so instantiation fails with
        fmi2Error and that message)."""
        path = os.path.join(self.resources or "", DATA_FOLDER, schema.FILE)
        try:
            return schema.load(path)
        except DatasetError as e:
            raise FmuInputError(str(e)) from None
        except Exception as e:  # not a schema violation: still name the file
            raise FmuInputError(f"{path}: cannot be loaded ({schema.__name__}): "
                                f"{type(e).__name__}: {e}") from None

    # ------------------------------------------------------------------ registration
    def real(self, name: str, causality: str, start: float = 0.0, *, unit: str = "1",
             description: str, variability: str | None = None, display_unit: str | None = None,
             depends_on: Sequence[str] | None = None, min: float | None = None,
             max: float | None = None) -> int:
        """Register a Real variable and return the index of its value in ``self.r``.

        ``depends_on`` (outputs only) lists the inputs the output is an algebraic function of at
        a communication point; ``None`` means it changes only in ``do_step``.
        ``min``/``max`` are checked on every set and written to the model description.
        """
        if variability is None:
            variability = {"parameter": "fixed", "calculatedParameter": "fixed"}.get(
                causality, "continuous")
        k = len(self._r)
        self._r.append(float(start))
        self.real_names.append(name)
        self._real_causality.append(causality)
        var = Real(name, causality=_causality(causality), variability=Fmi2Variability[variability],
                   description=description,
                   initial=Fmi2Initial.exact if causality in ("parameter",) else None,
                   getter=lambda k=k: float(self._r[k]), setter=lambda v, k=k: self._set_r(k, v))
        self._register(var, ("r", k))
        self._meta[name] = dict(unit=unit, display_unit=display_unit, depends_on=depends_on,
                                min=min, max=max)
        vr = var.value_reference
        if causality in ("input", "parameter"):
            self._input_vrs.append(vr)
        if causality == "parameter" and variability == "fixed":
            self._fixed_vrs.add(vr)
        if min is not None or max is not None:
            self._limits[vr] = (-np.inf if min is None else min, np.inf if max is None else max, unit)
        return k

    def real_vector(self, name: str, n: int, causality: str, start: Iterable[float] | float = 0.0,
                    **kw) -> np.ndarray:
        """Register ``name[1]..name[n]`` (FMI structured naming); returns their indices in ``self.r``."""
        starts = np.broadcast_to(np.asarray(start, dtype=float), (n,))
        desc = kw.pop("description")
        return np.array([self.real(f"{name}[{j + 1}]", causality, float(starts[j]),
                                   description=f"{desc}, component {j + 1}", **kw)
                         for j in range(n)], dtype=np.intp)

    def real_array(self, name: str, n: int, causality: str, start: float = 0.0, *,
                   description, **kw) -> np.ndarray:
        """Register ``name[1]..name[n]`` with their own descriptions (``description(i)`` for
        0-based ``i``: modes, surfaces and stations each have a name); indices in ``self.r``."""
        return np.array([self.real(f"{name}[{i + 1}]", causality, start, description=description(i),
                                   **kw) for i in range(n)], dtype=np.intp)

    def integer(self, name: str, causality: str, start: int = 0, *, description: str,
                variability: str | None = None, min: int | None = None, max: int | None = None) -> int:
        """Register an Integer variable; returns its index in ``self.i``."""
        variability = variability or ("fixed" if causality == "parameter" else "discrete")
        k = len(self._i)
        self._i.append(int(start))
        var = Integer(name, causality=_causality(causality), variability=Fmi2Variability[variability],
                      description=description,
                      initial=Fmi2Initial.exact if causality == "parameter" else None,
                      getter=lambda k=k: int(self._i[k]), setter=lambda v, k=k: self._set_i(k, v))
        self._register(var, ("i", k))
        self._meta[name] = dict(min=min, max=max)
        if causality in ("input", "parameter"):
            self._input_vrs.append(var.value_reference)
        if causality == "parameter" and variability == "fixed":
            self._fixed_vrs.add(var.value_reference)
        if min is not None or max is not None:
            self._limits[var.value_reference] = (-np.inf if min is None else min,
                                                 np.inf if max is None else max, "")
        return k

    def boolean(self, name: str, causality: str, start: bool = False, *, description: str,
                variability: str | None = None) -> int:
        """Register a Boolean variable; returns its index in ``self.b``."""
        variability = variability or ("fixed" if causality == "parameter" else "discrete")
        k = len(self._b)
        self._b.append(bool(start))
        var = Boolean(name, causality=_causality(causality), variability=Fmi2Variability[variability],
                      description=description,
                      initial=Fmi2Initial.exact if causality == "parameter" else None,
                      getter=lambda k=k: bool(self._b[k]), setter=lambda v, k=k: self._set_b(k, v))
        self._register(var, ("b", k))
        self._meta[name] = {}
        if causality in ("input", "parameter"):
            self._input_vrs.append(var.value_reference)
        if causality == "parameter" and variability == "fixed":
            self._fixed_vrs.add(var.value_reference)
        return k

    def _register(self, var, where):
        self.register_variable(var, nested=False)
        self._type_of[var.value_reference] = where

    def freeze_interface(self):
        """Turn the registration lists into arrays; call at the end of ``__init__``."""
        self._r = np.array(self._r, dtype=float)
        self._i = np.array(self._i, dtype=np.int64)
        self._b = np.array(self._b, dtype=bool)
        n = len(self._type_of)
        # per value reference: kind code, index into its typed store, input flag, limits
        self._kind = np.empty(n, dtype=np.int8)
        self._idx = np.empty(n, dtype=np.intp)
        for vr, (kind, k) in self._type_of.items():
            self._kind[vr] = _KIND_CODES[kind]
            self._idx[vr] = k
        self._input_mask = np.zeros(n, dtype=bool)
        self._input_mask[self._input_vrs] = True
        self._fixed_mask = np.zeros(n, dtype=bool)
        self._fixed_mask[list(self._fixed_vrs)] = True
        self._lo = np.full(n, -np.inf)
        self._hi = np.full(n, np.inf)
        for vr, (lo, hi, _) in self._limits.items():
            self._lo[vr], self._hi[vr] = lo, hi
        caus = np.array(self._real_causality, dtype=object)
        self._out_r = np.flatnonzero(caus == "output")   # what the FMU publishes
        self._in_r = np.flatnonzero((caus == "input") | (caus == "parameter"))
        self._good_in = self._r[self._in_r].copy()  # inputs of the last finite evaluation

    @property
    def r(self) -> np.ndarray:
        """All Real values, indexed by the numbers :meth:`real` returned."""
        return self._r

    @property
    def i(self) -> np.ndarray:
        return self._i

    @property
    def b(self) -> np.ndarray:
        return self._b

    # ------------------------------------------------------------------ FMI bulk hooks
    def _plan(self, vrs, kind: str) -> _Plan:
        """Index arrays and checks for one list of value references, cached: hosts call with the
        same lists again and again, so the per-call cost is a dict lookup."""
        key = (kind, tuple(vrs))
        plan = self._plans.get(key)
        if plan is None:
            plan = self._make_plan(key[1], kind)
            if len(self._plans) >= 512:
                self._plans.clear()
            self._plans[key] = plan
        return plan

    def _make_plan(self, vrs: tuple, kind: str) -> _Plan:
        arr = np.asarray(vrs, dtype=np.intp).reshape(-1)
        if arr.size and (arr.min() < 0 or arr.max() >= len(self._kind)
                         or np.any(self._kind[arr] != _KIND_CODES[kind])):
            raise FmuInputError(f"value references {list(vrs)} are not all {_KIND_NAMES[kind]} "
                                f"variables of {type(self).__name__}")
        settable = bool(self._input_mask[arr].all())
        lo, hi = self._lo[arr], self._hi[arr]
        if not (np.isfinite(lo) | np.isfinite(hi)).any():
            lo = hi = None
        big = np.finfo(float).max
        return _Plan(arr, self._idx[arr], settable, bool(self._fixed_mask[arr].any()), lo, hi,
                     None if lo is None else np.maximum(lo, -big),
                     None if hi is None else np.minimum(hi, big))

    def _check_set(self, plan: _Plan, values: np.ndarray):
        """Refuse setting outputs, non-finite values, values outside declared limits and fixed
        parameters after initialization; every message names the variable. A set that breaks
        none of the rules passes with a few whole-vector tests; one that breaks some is looked
        at rule by rule, in :meth:`_refuse_set`, to name the first variable that breaks the
        first rule."""
        if (not plan.settable or values.shape != plan.vrs.shape
                or (plan.fixed and self.initialized)
                or _count_true(np.isfinite(values) if plan.lo_f is None  # NaN fails both:
                               else (values >= plan.lo_f) & (values <= plan.hi_f)) != values.size):
            self._refuse_set(plan, values)

    def _refuse_set(self, plan: _Plan, values: np.ndarray):
        """Raise :class:`FmuInputError` for the first rule of :meth:`_check_set` that the set
        breaks, naming the variable, the value and the limit."""
        name = lambda j: self.vars[int(plan.vrs[j])].name  # noqa: E731
        if not plan.settable:
            j = int(np.flatnonzero(~self._input_mask[plan.vrs])[0])
            raise FmuInputError(f"{name(j)} is not an input or parameter and cannot be set")
        if values.shape != plan.vrs.shape:
            raise FmuInputError(f"{values.size} values given for {plan.vrs.size} variables")
        finite = np.isfinite(values)
        if not finite.all():
            j = int(np.flatnonzero(~finite)[0])
            raise FmuInputError(f"{name(j)} = {float(values[j])!r} is not a finite number")
        if plan.fixed and self.initialized:
            j = int(np.flatnonzero(self._fixed_mask[plan.vrs])[0])
            raise FmuInputError(f"{name(j)} is a fixed parameter: it can only be set before the "
                                "end of initialization")
        if plan.lo is not None:
            out = (values < plan.lo) | (values > plan.hi)
            if out.any():
                j = int(np.flatnonzero(out)[0])
                unit = self._limits[int(plan.vrs[j])][2]
                unit = "" if unit in ("", "1") else f" {unit}"
                raise FmuInputError(f"{name(j)} = {float(values[j])!r}{unit} is outside its limits "
                                    f"[{float(plan.lo[j])!r}, {float(plan.hi[j])!r}]{unit}")

    def set_real(self, vrs, values):
        plan = self._plan(vrs, "r")
        values = np.array(values, dtype=float)
        self._check_set(plan, values)
        self._r[plan.idx] = values
        self._stale = self._init_dirty = True

    def get_real(self, vrs):
        plan = self._plan(vrs, "r")
        self._bring_outputs_up_to_date()
        # a list: pythonfmu's stock binary (still used on Windows) reads the result as one
        return self._r[plan.idx].tolist()

    def _bring_outputs_up_to_date(self):
        """Outputs as FMI 2.0 defines them at this point: in Initialization Mode the initial
        outputs from the parameters and inputs set so far (the code path of
        ``exit_initialization_mode``), afterwards the feedthrough outputs recomputed when
        inputs changed. Either is checked; if it raises, the outputs keep their last good
        values, stay stale and the next read retries."""
        if self._in_init:
            if self._init_dirty:
                self._compute_initial_outputs()
        elif self._stale:
            self._checked_outputs(self.refresh_outputs, "the outputs after inputs were set")

    def _compute_initial_outputs(self):
        self._checked_outputs(self.initialize, "the initial outputs")
        self._init_dirty = False

    def _checked_outputs(self, compute, what: str):
        """Run ``compute`` (it writes the outputs); non-finite outputs or an exception keep the
        previous outputs and raise, naming the likely inputs."""
        saved = self._r[self._out_r].copy()
        try:
            compute()
            bad = self._nonfinite_outputs()
            if bad.size:
                raise FmuInputError(self._blame(bad, what))
        except BaseException:
            self._r[self._out_r] = saved
            raise
        self._stale = False
        self._good_in = self._r[self._in_r]

    # ------------------------------------------------------------------ output checks
    def _nonfinite_outputs(self) -> np.ndarray:
        """Indices (into ``self.r``) of the published Real outputs that are not finite."""
        ok = np.isfinite(self._r[self._out_r])
        return self._out_r[:0] if _count_true(ok) == ok.size else self._out_r[~ok]

    def _unit(self, k) -> str:
        u = self._meta.get(self.real_names[k], {}).get("unit")
        return "" if u in (None, "", "1") else f" {u}"

    def suspects(self, n: int = 3) -> str:
        """The Real inputs and parameters most likely responsible for a bad result, with their
        values: those changed since the last evaluation whose outputs were all finite, ranked
        by |value| / max(|last good value|, 1) (an absurd magnitude first); when none changed,
        the largest of all."""
        r, k_in = self._r, self._in_r
        vals, good = r[k_in], self._good_in
        changed = vals != good
        cand = np.flatnonzero(changed) if changed.any() else np.arange(len(k_in))
        score = np.abs(vals[cand]) / np.maximum(np.abs(good[cand]), 1.0)
        order = cand[np.argsort(-score, kind="stable")][:n]
        parts = []
        for j in order:
            k = int(k_in[j])
            lo, hi = self._limits.get(self.vars_by_r(k), (-np.inf, np.inf, ""))[:2]
            lim = (f", declared limits [{lo!r}, {hi!r}]" if np.isfinite(lo) or np.isfinite(hi)
                   else "")
            parts.append(f"{self.real_names[k]} = {float(r[k])!r}{self._unit(k)} (last good "
                         f"{float(good[j])!r}{lim})")
        which = ("changed since the last evaluation with finite outputs" if changed.any()
                 else "none changed since the last good evaluation: the largest")
        more = "" if len(cand) <= n else f" and {len(cand) - n} more"
        return f"{', '.join(parts)}{more} ({which})"

    def vars_by_r(self, k: int) -> int:
        """Value reference of the Real stored at ``self.r[k]``."""
        m = getattr(self.static, "_vr_of_r", None)
        if m is None:
            m = self.static._vr_of_r = {i: vr for vr, (kind, i) in self._type_of.items()
                                        if kind == "r"}
        return m[k]

    def _blame(self, bad: np.ndarray, when: str) -> str:
        r = self._r
        outs = ", ".join(f"{self.real_names[k]} = {float(r[k])!r}" for k in bad[:3])
        if len(bad) > 3:
            outs += f" and {len(bad) - 3} more"
        return (f"{when}: output {outs} is not finite (every published output must be a "
                f"finite number): caused by input {self.suspects()}; the FMU is left as it was "
                "before")

    def set_integer(self, vrs, values):
        plan = self._plan(vrs, "i")
        values = np.array(values, dtype=np.int64)
        self._check_set(plan, values.astype(float))
        self._i[plan.idx] = values
        self._stale = self._init_dirty = True

    def get_integer(self, vrs):
        return self._i[self._plan(vrs, "i").idx].tolist()

    def set_boolean(self, vrs, values):
        plan = self._plan(vrs, "b")
        self._check_set(plan, np.zeros(len(plan.vrs)))
        self._b[plan.idx] = np.array(values, dtype=bool)
        self._stale = self._init_dirty = True

    def get_boolean(self, vrs):
        return self._b[self._plan(vrs, "b").idx].tolist()

    def get_string(self, vrs):
        return [self._s[k] for k in self._plan(vrs, "s").idx]

    def set_string(self, vrs, values):
        plan = self._plan(vrs, "s")
        self._check_set(plan, np.zeros(len(plan.vrs)))
        for k, v in zip(plan.idx, values):
            self._s[k] = str(v)
        self._stale = self._init_dirty = True

    # single-value setters used by pythonfmu's per-variable closures
    def _set_r(self, k, v):
        self._r[k] = v

    def _set_i(self, k, v):
        self._i[k] = v

    def _set_b(self, k, v):
        self._b[k] = v

    # ------------------------------------------------------------------ life cycle
    def enter_initialization_mode(self):
        self._in_init = True
        self._init_dirty = True

    def exit_initialization_mode(self):
        if self._init_dirty or not self._in_init:
            self._compute_initial_outputs()  # the same code path as a read in Initialization Mode
        self._in_init = False
        self.initialized = True

    def initialize(self):
        """Check parameters and compute the initial outputs; override."""

    def refresh_outputs(self):
        """Recompute the outputs that depend algebraically on inputs (declared ``depends_on``);
        called before outputs are read after inputs changed. Override when there are any."""

    # ------------------------------------------------------------------ state
    def _state_attributes(self) -> list[str]:
        """The names of the attributes that are FMU state (module docstring)."""
        d = self.__dict__
        if d.get("_n_attrs") != len(d):  # attributes were added since: list the state again
            d["_state_keys"] = [k for k in d
                                if k not in _NOT_STATE and not k.startswith(("k_", "o_"))]
            d["_n_attrs"] = 0
            d["_n_attrs"] = len(d)
        return d["_state_keys"]

    def _get_fmu_state(self):
        d = self.__dict__
        if self.IMMUTABLE_STATE:
            return _shared_state(d, {k: d[k] for k in self._state_attributes()})
        return {k: _copy_value(d[k]) for k in self._state_attributes()}

    def _step_snapshot(self):
        """What a failed step is rolled back to: the FMU state (:meth:`_get_fmu_state`)."""
        return self._get_fmu_state()

    def _step_rollback(self, snap):
        if self.IMMUTABLE_STATE:
            self.__dict__.update(snap)  # a snapshot of one step: its stores are not shared
        else:
            self._set_fmu_state(snap)

    def _set_fmu_state(self, state):
        self.__dict__.update(_shared_state(state) if self.IMMUTABLE_STATE else _copy_state(state))
        if self._in_init:  # the initial outputs follow the restored values at the next read/exit
            self._init_dirty = True
        self.state_restored()

    def state_restored(self):
        """Called after a state was set: rebuild what ``self.static`` derives from parameters
        (the restored state may come from an instance with other parameter values)."""

    @staticmethod
    def _fmu_state_to_bytes(state) -> bytes:
        return _STATE_MAGIC + BUILD_INFO.build_id.encode() + b"\0" + pickle.dumps(
            state, protocol=pickle.HIGHEST_PROTOCOL)

    @staticmethod
    def _fmu_state_from_bytes(data: bytes):
        data = bytes(data)
        if not data.startswith(_STATE_MAGIC):
            raise FmuInputError("serialized FMU state is not an hsv-cosim state")
        head, _, body = data[len(_STATE_MAGIC):].partition(b"\0")
        if head.decode() != BUILD_INFO.build_id:
            raise FmuInputError(f"serialized FMU state comes from build {head.decode()!r}, this FMU "
                                f"is build {BUILD_INFO.build_id!r}")
        return pickle.loads(body)

    # ------------------------------------------------------------------ model description
    def to_xml(self, model_options=dict()):
        """pythonfmu's description plus units, limits and output dependencies."""
        root = super().to_xml(model_options)
        names = {v.name: i + 1 for i, v in enumerate(self.vars.values())}
        for sv in root.iter("ScalarVariable"):
            meta = self._meta.get(sv.get("name"), {})
            typ = sv[0]
            if typ.tag == "Real":
                if meta.get("unit") not in (None, "1"):
                    typ.set("unit", meta["unit"])
                if meta.get("display_unit"):
                    typ.set("displayUnit", meta["display_unit"])
            for key in ("min", "max"):
                if meta.get(key) is not None and typ.tag in ("Real", "Integer"):
                    typ.set(key, repr(float(meta[key])) if typ.tag == "Real" else str(int(meta[key])))
        outputs = root.find("ModelStructure/Outputs")
        if outputs is not None:
            index_to_name = {i: n for n, i in names.items()}
            for unknown in outputs:
                deps = self._meta.get(index_to_name[int(unknown.get("index"))], {}).get("depends_on")
                idx = sorted(names[d] for d in (deps or ()))
                unknown.set("dependencies", " ".join(map(str, idx)))
                if idx:
                    unknown.set("dependenciesKind", " ".join("dependent" for _ in idx))
        return root
