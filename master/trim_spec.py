"""The trim specification of a scenario: its ``[trim]`` table, read and checked.

```toml
[trim]
tolerance = 1e-9          # accept a solution whose cost r_trim (seed 4.4) is below this
agree = 0.01              # two accepted solutions must agree within 1 % (seed 4.2)
shake = 0.1               # restart from the solution times U(1 - shake, 1 + shake) (seed 4.2)
max_attempts = 8          # Nelder-Mead runs at most
max_evaluations = 2000    # FMU evaluations per Nelder-Mead run at most
seed = 1                  # of the random shaking (reproducible trims)
evaluation = "initialization"  # or "step": how a candidate is evaluated (master.trim_step)
windows = 1               # evaluation = "step": windows of the plan stepped per evaluation

[trim.flight]             # the flight condition the angle of attack "alpha" moves in (optional)
body = "body"             # the 6-DOF body FMU: v_b0 = V (cos alpha, v, sin alpha), euler0[2] =
speed = 1791.0            # gamma + alpha; speed (m/s) and flight_path_angle (rad) default to
flight_path_angle = 0.0   # those of the system's (and [initial]'s) v_b0 and euler0

[[trim.variables]]
name = "alpha"            # the angle of attack of [trim.flight] (no `set`)
start = 0.045             # initial guess
bounds = [-0.2, 0.2]
[[trim.variables]]
name = "fin_pitch"
start = -0.008
bounds = [-0.1, 0.1]
set = { "aero.delta[1]" = 1.0, "aero.delta[3]" = -1.0 }   # FMU variable = gain * value
atol = 1e-6               # agreement floor (the variable's unit) where it is near zero

[[trim.residuals]]        # one term w (a - a_desired)^2 of the cost (seed 4.3, 4.4)
variable = "body.a_b[3]"
desired = 0.0             # the desired-rate vector: non-zero for steady pull-ups and turns
weight = 1.0
rate = false              # true (evaluation = "step"): the variable's change per second over
                          # the evaluation, e.g. a modal rate's: the modal acceleration
```
Every error names the scenario file and the key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

#: the trim variable that moves the angle of attack of ``[trim.flight]``
ALPHA = "alpha"

_TOP = {"tolerance", "agree", "shake", "max_attempts", "max_evaluations", "seed", "flight",
        "variables", "residuals", "evaluation", "windows"}
_FLIGHT = {"body", "speed", "flight_path_angle"}
_VARIABLE = {"name", "start", "bounds", "set", "atol"}
_RESIDUAL = {"variable", "desired", "weight", "rate"}


class Evaluation(str, Enum):
    """``[trim] evaluation``: how a candidate's residuals are read (:mod:`.trim_step`)."""

    INITIALIZATION = "initialization"
    STEP = "step"


class TrimSpecError(ValueError):
    """A malformed ``[trim]`` table; the message names the file and the key."""


@dataclass(frozen=True)
class Flight:
    """The 6-DOF body whose initial velocity and pitch the angle of attack sets; ``speed`` and
    ``flight_path_angle`` None: those of the body's start values."""

    body: str
    speed: float | None = None
    flight_path_angle: float | None = None


@dataclass(frozen=True)
class TrimVariable:
    """One independent variable of the trim: ``set`` maps FMU variables ``comp.var`` to gains
    (each is set to gain * value); empty for :data:`ALPHA`, which moves ``[trim.flight]``."""

    name: str
    start: float
    bounds: tuple[float, float] = (-math.inf, math.inf)
    set: dict[str, float] = field(default_factory=dict)
    atol: float = 1e-6


@dataclass(frozen=True)
class Residual:
    """One acceleration of the cost: w (value - desired)^2; ``rate``: the value is the
    variable's change per second over a step evaluation (a modal rate's: the modal
    acceleration)."""

    variable: str
    desired: float = 0.0
    weight: float = 1.0
    rate: bool = False


@dataclass(frozen=True)
class TrimSpec:
    variables: tuple[TrimVariable, ...]
    residuals: tuple[Residual, ...]
    flight: Flight | None = None
    tolerance: float = 1e-9
    agree: float = 0.01
    shake: float = 0.1
    max_attempts: int = 8
    max_evaluations: int = 2000
    seed: int = 1
    evaluation: Evaluation = Evaluation.INITIALIZATION
    windows: int = 1

    @property
    def names(self) -> list[str]:
        return [v.name for v in self.variables]

    def targets(self) -> list[str]:
        """Every FMU variable ``comp.var`` the trim sets (the flight's body parameters too)."""
        out = [k for v in self.variables for k in v.set]
        if self.flight is not None and ALPHA in self.names:
            b = self.flight.body
            out += [f"{b}.v_b0[1]", f"{b}.v_b0[3]", f"{b}.euler0[2]"]
        return out


def _number(where: str, key: str, value, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TrimSpecError(f"{where} {key} = {value!r}: give a finite number")
    if positive and not value > 0:
        raise TrimSpecError(f"{where} {key} = {value!r}: must be positive")
    return float(value)


def _integer(where: str, key: str, value, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise TrimSpecError(f"{where} {key} = {value!r}: give an integer >= {least}")
    return value


def _keys(where: str, table, known: set[str], required: set[str] = frozenset()):
    if not isinstance(table, dict):
        raise TrimSpecError(f"{where}: must be a table, got {table!r}")
    unknown = set(table) - known
    if unknown:
        raise TrimSpecError(f"{where}: unknown keys {sorted(unknown)}; known: {sorted(known)}")
    missing = required - set(table)
    if missing:
        raise TrimSpecError(f"{where}: missing {sorted(missing)}")


def _fmu_variable(where: str, key: str, name) -> str:
    comp, dot, var = str(name).partition(".")
    if not isinstance(name, str) or not dot or not comp or not var:
        raise TrimSpecError(f"{where} {key} {name!r} must be 'component.variable'")
    return name


def _flight(where: str, table) -> Flight:
    _keys(where, table, _FLIGHT, {"body"})
    if not isinstance(table["body"], str) or not table["body"]:
        raise TrimSpecError(f"{where} body = {table['body']!r}: give the 6-DOF component's name")
    speed = table.get("speed")
    gamma = table.get("flight_path_angle")
    return Flight(table["body"], None if speed is None else _number(where, "speed", speed, True),
                  None if gamma is None else _number(where, "flight_path_angle", gamma))


def _variable(where: str, table, flight: Flight | None) -> TrimVariable:
    _keys(where, table, _VARIABLE, {"name", "start"})
    name = table["name"]
    if not isinstance(name, str) or not name:
        raise TrimSpecError(f"{where} name = {name!r}: give a name")
    start = _number(where, "start", table["start"])
    bounds = table.get("bounds", [-math.inf, math.inf])
    if (not isinstance(bounds, list) or len(bounds) != 2
            or any(isinstance(b, bool) or not isinstance(b, (int, float)) for b in bounds)
            or not bounds[0] < bounds[1]):
        raise TrimSpecError(f"{where} bounds = {bounds!r}: give [lower, upper], lower < upper")
    if not bounds[0] <= start <= bounds[1]:
        raise TrimSpecError(f"{where} start = {start!r} is outside bounds {bounds!r}")
    gains = table.get("set", {})
    if not isinstance(gains, dict):
        raise TrimSpecError(f"{where} set = {gains!r}: give a table {{'comp.var' = gain}}")
    gains = {_fmu_variable(where, "set", k): _number(where, f"set.{k!r}", g)
             for k, g in gains.items()}
    if not gains:
        if name != ALPHA:
            raise TrimSpecError(f"{where} {name!r}: say which FMU variables it sets (set = "
                                f"{{'comp.var' = gain}}); only {ALPHA!r} may go without, as the "
                                "angle of attack of [trim.flight]")
        if flight is None:
            raise TrimSpecError(f"{where} {ALPHA!r} without `set` is the angle of attack of "
                                "[trim.flight], which is missing (body = the 6-DOF component)")
    atol = _number(where, "atol", table.get("atol", 1e-6), positive=True)
    return TrimVariable(name, start, (float(bounds[0]), float(bounds[1])), gains, atol)


def _residual(where: str, table) -> Residual:
    _keys(where, table, _RESIDUAL, {"variable"})
    rate = table.get("rate", False)
    if not isinstance(rate, bool):
        raise TrimSpecError(f"{where} rate = {rate!r}: give true or false")
    return Residual(_fmu_variable(where, "variable", table["variable"]),
                    _number(where, "desired", table.get("desired", 0.0)),
                    _number(where, "weight", table.get("weight", 1.0), positive=True), rate)


def _entries(where: str, tables, what: str) -> list:
    if not isinstance(tables, list) or not tables:
        raise TrimSpecError(f"{where}: give at least one [[trim.{what}]] table")
    return tables


def trim_spec_from_toml(table, source: Path | str) -> TrimSpec:
    """The :class:`TrimSpec` of a scenario's ``[trim]`` table (``source``: the file, for
    messages)."""
    where = f"{source}: [trim]"
    _keys(where, table, _TOP, {"variables", "residuals"})
    flight = _flight(f"{where}.flight", table["flight"]) if "flight" in table else None
    variables = tuple(_variable(f"{source}: [[trim.variables]] {i}", t, flight) for i, t in
                      enumerate(_entries(where, table["variables"], "variables"), 1))
    names = [v.name for v in variables]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise TrimSpecError(f"{where}: variables {dup} are given twice")
    set_twice = sorted({k for k in (k for v in variables for k in v.set)
                        if sum(k in v.set for v in variables) > 1})
    if set_twice:
        raise TrimSpecError(f"{where}: FMU variables {set_twice} are set by two trim variables")
    residuals = tuple(_residual(f"{source}: [[trim.residuals]] {i}", t) for i, t in
                      enumerate(_entries(where, table["residuals"], "residuals"), 1))
    seen = [r.variable for r in residuals]
    if len(set(seen)) != len(seen):
        raise TrimSpecError(f"{where}: a residual variable is given twice: {seen}")
    spec = TrimSpec(variables, residuals, flight)
    opts = {"tolerance": _number(where, "tolerance", table.get("tolerance", spec.tolerance), True),
            "agree": _number(where, "agree", table.get("agree", spec.agree), True),
            "shake": _number(where, "shake", table.get("shake", spec.shake), True),
            "max_attempts": _integer(where, "max_attempts",
                                     table.get("max_attempts", spec.max_attempts), 2),
            "max_evaluations": _integer(where, "max_evaluations",
                                        table.get("max_evaluations", spec.max_evaluations), 1),
            "seed": _integer(where, "seed", table.get("seed", spec.seed), 0)}
    if not opts["shake"] < 1:
        raise TrimSpecError(f"{where} shake = {opts['shake']!r}: a fraction below 1 (0.1: 10 %)")
    how = table.get("evaluation", Evaluation.INITIALIZATION.value)
    if how not in {e.value for e in Evaluation}:
        raise TrimSpecError(f"{where} evaluation = {how!r}: give one of "
                            f"{[e.value for e in Evaluation]}")
    opts["evaluation"] = Evaluation(how)
    opts["windows"] = _integer(where, "windows", table.get("windows", 1), 1)
    if opts["evaluation"] is not Evaluation.STEP:
        if "windows" in table:
            raise TrimSpecError(f"{where} windows = {table['windows']!r}: only with evaluation "
                                f"= {Evaluation.STEP.value!r} (nothing is stepped in "
                                "Initialization Mode)")
        rated = [r.variable for r in residuals if r.rate]
        if rated:
            raise TrimSpecError(f"{where}: residuals {rated} with rate = true need evaluation = "
                                f"{Evaluation.STEP.value!r} (a rate needs time to pass)")
    return TrimSpec(variables, residuals, flight, **opts)
