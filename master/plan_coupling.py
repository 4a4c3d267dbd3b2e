"""How a group of the coupling plan couples its members over a window (DESIGN section 7).

``Explicit()``: each member steps once per window. ``Implicit(...)``: the window is repeated,
with the states of every FMU below the group restored in between, until the coupling signals
stop changing by more than their convergence measure; the next guess comes from an accelerator.

Every type here is a frozen dataclass validated at construction: a value it cannot run is refused
with a :class:`PlanError` that names the key. The accelerator configurations build the
accelerators the engine runs (:mod:`master.acceleration`).
"""
from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from enum import Enum

from hsv_cosim.fmus.contract import InputTiming
from . import acceleration


class PlanError(ValueError):
    """A coupling plan that cannot be run. ``where`` says which object or table (the group, the
    TOML file and table), ``key`` which of its keys, ``problem`` what is wrong with it;
    ``group``: the name of the group it is about, when known (a scenario re-labels an error the
    engine finds with the group's TOML table)."""

    def __init__(self, where: str, key: str, problem: str, group: str | None = None):
        self.where, self.key, self.problem, self.group = where, key, problem, group
        # a TOML table header is its own label: "f.toml: [plan.groups.g] key ...", "group 'g': key"
        label = where if not where or where.endswith("]") else f"{where}:"
        super().__init__(" ".join(s for s in (label, key, problem) if s))

    def at(self, where: str, key_prefix: str = "") -> "PlanError":
        """The same problem reported from an enclosing object or table."""
        key = f"{key_prefix}{self.key}" if key_prefix else self.key
        return PlanError(where, key, self.problem, self.group)


def _finite_positive(owner: str, key: str, value, lower_open: bool = True,
                     upper: float | None = None):
    """``value`` is a real number > 0 (>= 0 with ``lower_open=False``), at most ``upper``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise PlanError(owner, key, f"= {value!r}: give a finite number")
    if value < 0 or (lower_open and value == 0) or (upper is not None and value > upper):
        bounds = (f"in {'(' if lower_open else '['}0, {upper:g}]" if upper is not None
                  else "> 0" if lower_open else ">= 0")
        raise PlanError(owner, key, f"= {value!r} must be {bounds}")


def _count(owner: str, key: str, value, least: int):
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise PlanError(owner, key, f"= {value!r} must be an integer >= {least}")


# ---------------------------------------------------------------- convergence measures
CATCH_ALL = "*"


def _pattern_regex(pattern: str) -> re.Pattern:
    """``*`` any run of characters, ``?`` one; everything else literal (brackets of array
    elements such as ``eta[1]`` included, unlike fnmatch)."""
    return re.compile("".join(".*" if c == "*" else "." if c == "?" else re.escape(c)
                              for c in pattern) + r"\Z")


@dataclass(frozen=True)
class Convergence:
    """The convergence measure of one set of coupling signals: a signal ``x`` (an output
    ``component.variable`` that the group's members exchange) has converged when it changes by at
    most ``atol + rtol*|x|`` between two iterations; the same scale weighs the signals in the
    accelerator. ``signals``: patterns of ``component.variable`` (``*`` any characters, ``?`` one;
    ``"*"`` every signal, the catch-all). A group's entries are tried in order, the first that
    matches a signal measures it."""

    signals: tuple[str, ...] = (CATCH_ALL,)
    atol: float = 1e-8
    rtol: float = 1e-6

    def __post_init__(self):
        signals = (self.signals,) if isinstance(self.signals, str) else self.signals
        try:
            signals = tuple(signals)
        except TypeError:
            raise PlanError("Convergence", "signals", f"= {self.signals!r}: give a pattern or a "
                            "list of patterns of component.variable") from None
        if not signals or not all(isinstance(s, str) and s for s in signals):
            raise PlanError("Convergence", "signals", f"= {self.signals!r}: give a pattern or a "
                            "list of non-empty patterns of component.variable")
        object.__setattr__(self, "signals", signals)
        # > 0: a signal at zero must still have a tolerance (and a scale for the accelerator)
        _finite_positive("Convergence", "atol", self.atol)
        _finite_positive("Convergence", "rtol", self.rtol, lower_open=False)
        object.__setattr__(self, "_regex", [_pattern_regex(s) for s in signals])

    @property
    def catch_all(self) -> bool:
        return CATCH_ALL in self.signals

    def matches(self, signal: str) -> bool:
        """Whether ``signal`` (``component.variable``) is one of this entry's."""
        return any(r.match(signal) for r in self._regex)


# ---------------------------------------------------------------- accelerators
@dataclass(frozen=True)
class NoAcceleration:
    """Plain fixed point: the next guess is the last iteration's result."""

    def build(self) -> acceleration.Accelerator:
        return acceleration.FixedPoint()


@dataclass(frozen=True)
class ConstantRelaxation:
    """x + omega (G(x) - x), omega in (0, 1]."""

    omega: float

    def __post_init__(self):
        _finite_positive("ConstantRelaxation", "omega", self.omega, upper=1.0)

    def build(self) -> acceleration.Accelerator:
        return acceleration.Relaxation(self.omega)


@dataclass(frozen=True)
class Aitken:
    """Aitken's dynamic relaxation, starting each window from the factor ``initial``."""

    initial: float = 0.5

    def __post_init__(self):
        _finite_positive("Aitken", "initial", self.initial, upper=1.0)

    def build(self) -> acceleration.Accelerator:
        return acceleration.AitkenRelaxation(self.initial)


@dataclass(frozen=True)
class IQNILS:
    """Interface quasi-Newton (least-squares inverse Jacobian) with the residual differences of
    up to ``reuse`` earlier windows; a window without history starts with constant relaxation
    ``initial_relaxation``. ``filter_limit``: the QR2 filter of the least-squares columns
    (Haelterman et al., Comput. Struct. 171 (2016)): a column whose part orthogonal to the newer
    kept columns is below ``filter_limit`` times its norm is left out; the default 1e-2 is
    preCICE's (QR2, limit 1e-2, when its configuration names no filter); 0: no filter, every
    column in a minimum-norm least-squares solve. The defaults are the accelerator's own
    (:data:`acceleration.INITIAL_RELAXATION`, :data:`acceleration.FILTER_LIMIT`)."""

    reuse: int = 0
    initial_relaxation: float = acceleration.INITIAL_RELAXATION
    filter_limit: float = acceleration.FILTER_LIMIT

    def __post_init__(self):
        _count("IQNILS", "reuse", self.reuse, 0)
        _finite_positive("IQNILS", "initial_relaxation", self.initial_relaxation, upper=1.0)
        _finite_positive("IQNILS", "filter_limit", self.filter_limit, lower_open=False)
        if self.filter_limit >= 1.0:  # every column but a zero one would be dropped
            raise PlanError("IQNILS", "filter_limit", f"= {self.filter_limit!r} must be in [0, 1)")

    def build(self) -> acceleration.Accelerator:
        return acceleration.InterfaceQuasiNewton(self.initial_relaxation, self.reuse,
                                                 filter_limit=self.filter_limit)


#: the accelerators by their TOML method name: the one registry (the TOML reader and writer and
#: the check below derive theirs from it)
ACCELERATIONS = {"none": NoAcceleration, "constant-relaxation": ConstantRelaxation,
                 "aitken": Aitken, "iqn-ils": IQNILS}


def _signature(cls) -> str:
    return f"{cls.__name__}({', '.join(f.name for f in dataclasses.fields(cls))})"


# ---------------------------------------------------------------- first iterates
class Predictor(str, Enum):
    """The first iterate of an implicit group's window: ``HOLD`` the coupling signals' values
    at the window start (the last window's converged values), ``LINEAR`` their linear
    extrapolation from the converged values at the last two communication points (and, when
    the window is re-run inside an outer iteration, the values it converged to in the last
    run), ``RECURRENCE`` each signal's linear recurrence fitted to its last 24 converged
    values, extrapolated (a ringing structure follows one; where it fits worse than the
    straight line, and until 24 equally spaced points exist, as ``LINEAR``:
    :class:`acceleration.RecurrencePredictor`). Only the first guess changes: a window is
    accepted, either way, when its signals agree within the convergence measures."""

    HOLD = "hold"
    LINEAR = "linear"
    RECURRENCE = "recurrence"

    def build(self) -> acceleration.LinearPredictor | None:
        """The engine's predictor of a group (None: hold the window-start values)."""
        made = {Predictor.LINEAR: acceleration.LinearPredictor,
                Predictor.RECURRENCE: acceleration.RecurrencePredictor}.get(self)
        return None if made is None else made()


class IterateOn(str, Enum):
    """The signals an implicit group's window iterates on (tests for convergence, accelerates
    and predicts): ``ALL`` every coupling signal; ``TORN`` (Gauss-Seidel groups) only those a
    member reads before their producer steps in a pass, the tear variables
    (:mod:`master.tearing`): a signal produced and then read in the same pass is never read at
    its guess, so its agreement with that guess is no part of convergence. Each torn signal
    keeps its own convergence measure; a pass accepted with ``TORN`` has every input within its
    measure of its producer's output (the forward ones exactly), as with ``ALL``."""

    ALL = "all"
    TORN = "torn"


@dataclass(frozen=True)
class Recurrence:
    """``Predictor.RECURRENCE`` with its fit chosen: each signal's recurrence of ``order`` lags
    fitted to its last ``history`` converged values (``Predictor.RECURRENCE``: 6 and 24). More
    lags follow more modes of a ringing structure in one signal; a longer history takes longer
    to forget a step (until it has, the fit falls back to the straight line where that fits
    better). ``refit``: the fit made every ``refit``-th window only, the windows between
    extrapolated with its coefficients (cheaper; the guesses differ by what older
    coefficients miss). TOML: ``predictor = { method = "recurrence", order = 12, history = 60,
    refit = 2 }``."""

    order: int = 6
    history: int = 24
    #: fit every ``refit``-th window, the windows between extrapolated with the last fit's
    #: coefficients (the fit's cost once per ``refit`` windows; 1: every window)
    refit: int = 1

    def __post_init__(self):
        _count("Recurrence", "order", self.order, 1)
        _count("Recurrence", "refit", self.refit, 1)
        # at least as many fitted rows (history - order) as unknowns (order + 1)
        _count("Recurrence", "history", self.history, 2 * self.order + 1)

    def build(self) -> acceleration.RecurrencePredictor:
        return acceleration.RecurrencePredictor(self.order, self.history, self.refit)

    @property
    def value(self) -> str:
        return Predictor.RECURRENCE.value


# ---------------------------------------------------------------- the two couplings
@dataclass(frozen=True)
class Explicit:
    """Each member steps once per window (no iteration, no rollback needed)."""


@dataclass(frozen=True)
class Implicit:
    """The window is iterated to convergence with state rollback.

    ``convergence``: the measures of the group's coupling signals (every signal must match one);
    ``acceleration``: the accelerator of the fixed-point iteration; ``max_iterations`` before the
    window is rejected (and the step halved); ``inputs``: what the members are given for a
    coupling signal over the window, ``InputTiming.MEAN`` (the mean of its window-start and end
    values: trapezoidal, second order) or ``InputTiming.END`` (its end value: first order, a
    backward-Euler hold); ``end_inputs``: with MEAN, components below the group that take end
    values all the same, because their own scheme averages its input time levels (FMUs that
    declare END in their build annotation need not be listed); ``predictor``: the window's
    first iterate, :class:`Predictor` (``LINEAR`` saves iterations on a smooth trajectory);
    ``iterate_on``: :class:`IterateOn`, every coupling signal or only the torn ones."""

    convergence: tuple[Convergence, ...] = (Convergence(),)
    acceleration: NoAcceleration | ConstantRelaxation | Aitken | IQNILS = NoAcceleration()
    max_iterations: int = 50
    inputs: InputTiming = InputTiming.MEAN
    end_inputs: tuple[str, ...] = field(default=())
    predictor: Predictor | Recurrence = Predictor.HOLD
    iterate_on: IterateOn = IterateOn.ALL

    def __post_init__(self):
        conv = (self.convergence,) if isinstance(self.convergence, Convergence) else \
            tuple(self.convergence)
        if not conv or not all(isinstance(c, Convergence) for c in conv):
            raise PlanError("Implicit", "convergence", f"= {self.convergence!r}: give one or "
                            "more Convergence(signals, atol, rtol)")
        for k, c in enumerate(conv[:-1]):
            if c.catch_all:
                raise PlanError("Implicit", "convergence", f"entry {k + 1} matches every signal "
                                f"({CATCH_ALL!r}): the entries after it would never be used; put "
                                "the catch-all last")
        object.__setattr__(self, "convergence", conv)
        if not isinstance(self.acceleration, tuple(ACCELERATIONS.values())):
            forms = [_signature(c) for c in ACCELERATIONS.values()]
            raise PlanError("Implicit", "acceleration", f"= {self.acceleration!r}: give "
                            f"{', '.join(forms[:-1])} or {forms[-1]}")
        _count("Implicit", "max_iterations", self.max_iterations, 1)
        try:
            object.__setattr__(self, "inputs", InputTiming(self.inputs))
        except ValueError:
            raise PlanError("Implicit", "inputs", f"= {self.inputs!r}: give "
                            + " or ".join(repr(t.value) for t in InputTiming)) from None
        ends = (self.end_inputs,) if isinstance(self.end_inputs, str) else tuple(self.end_inputs)
        if not all(isinstance(e, str) and e for e in ends) or len(set(ends)) != len(ends):
            raise PlanError("Implicit", "end_inputs", f"= {self.end_inputs!r}: give distinct "
                            "component names")
        if ends and self.inputs is InputTiming.END:
            raise PlanError("Implicit", "end_inputs", f"= {list(ends)}: every member takes end "
                            "values already (inputs = 'end'); end_inputs only means something "
                            "with inputs = 'mean'")
        object.__setattr__(self, "end_inputs", ends)
        try:
            if not isinstance(self.predictor, Recurrence):
                object.__setattr__(self, "predictor", Predictor(self.predictor))
        except ValueError:
            raise PlanError("Implicit", "predictor", f"= {self.predictor!r}: give "
                            + " or ".join(repr(p.value) for p in Predictor)
                            + " or Recurrence(order, history)") from None
        try:
            object.__setattr__(self, "iterate_on", IterateOn(self.iterate_on))
        except ValueError:
            raise PlanError("Implicit", "iterate_on", f"= {self.iterate_on!r}: give "
                            + " or ".join(repr(p.value) for p in IterateOn)) from None

    def entry_of(self, signal: str) -> int | None:
        """The index of the convergence entry of ``signal`` (``component.variable``): the first
        that matches (None: none does)."""
        return next((k for k, c in enumerate(self.convergence) if c.matches(signal)), None)

    def measure(self, signal: str) -> Convergence | None:
        """The convergence entry of ``signal`` (``component.variable``), the first that matches."""
        k = self.entry_of(signal)
        return None if k is None else self.convergence[k]
