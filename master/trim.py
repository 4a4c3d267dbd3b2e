"""Trim over the FMUs (seed 4.2): Nelder-Mead on the cost of the residual accelerations, with
random shaking out of local minima, through FMI calls only.

**Each evaluation** (:mod:`.trim_step`, ``[trim] evaluation``) reads the cost's variables, the
6-DOF body's accelerations ``a_b`` and ``omegadot_b`` and whatever else the spec names, at a
candidate. By default (``"initialization"``) the candidate's parameters and inputs are set in
Initialization Mode and the master's start-time fixed point is run through the feedthrough
outputs (``Engine.initialize``, the same as at the start of a run). FMI 2.0 allows exactly this:
in Initialization Mode parameters and inputs may be set again and again, and outputs read are
the initial outputs of the values set so far. So an evaluation is the right-hand side of (4.2)
at the start of the run the fragment will start, with no time step taken and no
re-instantiation. What it cannot see: loads whose path runs through an FMU's state, such as the
partitioned IC3X's fin loads, which its fin structures hand on to the body after their first
step (with their static deformation, 4.1); a trim variable that does not move the residuals is
refused (:func:`check_influence`). Those systems evaluate with ``"step"``: windows of the
scenario's plan stepped and every FMU rolled back (:class:`.trim_step.StepEvaluation`).

**The search**: :func:`scipy.optimize.minimize` (Nelder-Mead, Lagarias et al. as the seed's
fminsearch) from the spec's initial guesses, on r_trim = sum w (a - a_desired)^2 (4.3, 4.4).
Then the solution is shaken (each variable times a random number in [1 - shake, 1 + shake], a
zero one replaced by one in [-shake, shake]) and the search restarted from there; a solution is
accepted when its cost is below the tolerance and it agrees with an earlier solution below the
tolerance within ``agree`` (relative, plus each variable's ``atol``). Every attempt is logged.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.optimize import minimize

from .component import FmuError
from .coupling import RunError
from .run import Simulation
from .trim_spec import ALPHA, Evaluation, TrimSpec
from .trim_step import evaluation, rates


class TrimError(RuntimeError):
    """No trim found: no two solutions below the tolerance agreed within the attempts."""


@dataclass
class Attempt:
    """One Nelder-Mead run: where it started and ended, its cost and FMU evaluations."""

    number: int
    start: list[float]
    end: list[float]
    cost: float
    evaluations: int
    below_tolerance: bool
    note: str = ""


@dataclass
class TrimResult:
    """The trim: variables by name, the FMU values they set (``comp.var``), residuals
    (value - desired, by variable), cost, every attempt, and the wall time it took (s)."""

    variables: dict[str, float]
    values: dict[str, float]
    residuals: dict[str, float]
    cost: float
    accepted: bool
    attempts: list[Attempt] = field(default_factory=list)
    wall_time: float = 0.0

    @property
    def evaluations(self) -> int:
        return sum(a.evaluations for a in self.attempts)


def _split(key: str) -> tuple[str, str]:
    comp, _, var = key.partition(".")
    return comp, var


class TrimProblem:
    """The residuals of trim candidates through the FMUs of ``sim``, which it puts into (and
    keeps in) Initialization Mode, or, with step evaluation, steps and rolls back
    (:mod:`.trim_step`); the simulation's start values are the base every candidate is set
    over. Unknown components or variables raise KeyError naming them; :meth:`close` frees
    what an evaluation keeps."""

    def __init__(self, sim: Simulation, spec: TrimSpec):
        self.sim, self.spec = sim, spec
        ex = sim.experiment
        self.iterations = ex.initial_iterations or 100  # the accelerations need the loop closed
        for key in spec.targets() + [r.variable for r in spec.residuals]:
            comp, var = _split(key)
            if comp not in sim.components:
                raise KeyError(f"trim: {key!r} names no component of the system (its "
                               f"components: {sorted(sim.components)})")
            sim.components[comp].variable(var)
        for name, comp in sim.components.items():
            comp.setup(ex.start, ex.stop)
            comp.set_start_values(sim.start_values.get(name, {}))
        self._reads = {}
        for r in spec.residuals:
            comp, var = _split(r.variable)
            self._reads.setdefault(comp, []).append(var)
        self._vectors = {c: sim.components[c].vector(v) for c, v in self._reads.items()}
        self.desired = np.array([r.desired for r in spec.residuals])
        self.weights = np.array([r.weight for r in spec.residuals])
        self.flight = self._flight_condition() if ALPHA in spec.names else None
        self.rated = np.array([r.rate for r in spec.residuals])
        rewind = list(dict.fromkeys(_split(r.variable)[0] for r in spec.residuals if not r.rate))
        self.evaluator = evaluation(sim, spec.evaluation, spec.targets(), rewind, spec.windows,
                                    self.iterations)
        self.evaluations = 0

    def _start(self, key: str) -> float:
        comp, var = _split(key)
        given = self.sim.start_values.get(comp, {})
        if var in given:
            return float(given[var])
        start = self.sim.components[comp].variable(var).start
        return float(start) if start is not None else 0.0

    def _flight_condition(self) -> tuple[float, float, float]:
        """Speed, the sideways velocity and the flight-path angle the angle of attack moves in:
        the spec's, else those of the body's start values (v_b0, euler0[2])."""
        f = self.spec.flight
        u, v, w = (self._start(f"{f.body}.v_b0[{i}]") for i in (1, 2, 3))
        speed = f.speed if f.speed is not None else math.sqrt(u * u + v * v + w * w)
        if not speed > abs(v):
            raise ValueError(f"trim: [trim.flight] speed {speed!r} m/s of {f.body} must exceed "
                             f"its sideways velocity v_b0[2] = {v!r} m/s")
        gamma = (f.flight_path_angle if f.flight_path_angle is not None
                 else self._start(f"{f.body}.euler0[2]") - math.atan2(w, u))
        return speed, v, gamma

    def values(self, x) -> dict[str, float]:
        """The FMU values (``comp.var`` -> value) candidate ``x`` sets."""
        out: dict[str, float] = {}
        for var, value in zip(self.spec.variables, x):
            value = float(value)
            if var.set:
                out.update({k: g * value for k, g in var.set.items()})
            else:  # the angle of attack at the flight's speed and flight-path angle
                speed, v, gamma = self.flight
                body = self.spec.flight.body
                along = math.sqrt(speed * speed - v * v)
                out[f"{body}.v_b0[1]"] = along * math.cos(value)
                out[f"{body}.v_b0[3]"] = along * math.sin(value)
                out[f"{body}.euler0[2]"] = gamma + value
        return out

    def residuals(self, x) -> np.ndarray:
        """Residual accelerations (value - desired, in the spec's order) at candidate ``x``."""
        return self.current_residuals(self.values(x))

    def current_residuals(self, values: dict[str, float] | None = None) -> np.ndarray:
        """Residual accelerations at the FMU ``values`` (``comp.var`` -> value) over the
        simulation's start values and schedules (None: at those alone, which is where its run
        starts)."""
        self.evaluations += 1
        start, end, now = self.evaluator.evaluate(values or {}, self._read)
        if self.rated.any():
            now = np.where(self.rated, rates(start, end, self.evaluator.elapsed), now)
        return now - self.desired

    def _read(self) -> np.ndarray:
        """The residual variables' current values, in the spec's order."""
        got = {c: self.sim.components[c].get(v) for c, v in self._vectors.items()}
        pos = {c: 0 for c in got}
        a = np.empty(len(self.spec.residuals))
        for k, r in enumerate(self.spec.residuals):
            comp, _ = _split(r.variable)
            a[k] = got[comp][pos[comp]]
            pos[comp] += 1
        return a

    def close(self):
        """Free the FMU states the evaluator keeps (before the components close)."""
        close = getattr(self.evaluator, "close", None)
        if close is not None:
            close()

    def cost_of(self, r: np.ndarray) -> float:
        """r_trim (4.4) of residuals ``r`` with the spec's weights."""
        return float(np.sum(self.weights * r * r))

    def cost(self, x) -> float:
        """r_trim (4.4) with the spec's weights; a candidate the FMUs refuse (outside their
        limits, the start-time loop not settling) costs infinity."""
        try:
            r = self.residuals(x)
        except (FmuError, RunError):
            return math.inf
        c = self.cost_of(r)
        return c if math.isfinite(c) else math.inf


def shaken(x: np.ndarray, spec: TrimSpec, rng: np.random.Generator) -> np.ndarray:
    """The seed's shaking: each variable times U(1 - s, 1 + s), a zero one U(-s, s), in bounds."""
    s = spec.shake
    y = np.where(x != 0.0, x * rng.uniform(1.0 - s, 1.0 + s, x.size), rng.uniform(-s, s, x.size))
    lo, hi = np.array([v.bounds for v in spec.variables]).T
    return np.clip(y, lo, hi)


def agree(a: np.ndarray, b: np.ndarray, spec: TrimSpec) -> bool:
    """Two solutions the same within ``agree`` (relative) plus each variable's ``atol``."""
    atol = np.array([v.atol for v in spec.variables])
    return bool(np.all(np.abs(a - b) <= spec.agree * np.maximum(np.abs(a), np.abs(b)) + atol))


def search(cost, spec: TrimSpec, log=None) -> tuple[np.ndarray, float, bool, list[Attempt]]:
    """Nelder-Mead on ``cost`` with shaking (module docstring): the solution, its cost, whether
    it was accepted, and the attempts. ``log(attempt)`` is called after every attempt."""
    rng = np.random.default_rng(spec.seed)
    bounds = [v.bounds for v in spec.variables]
    xatol = 0.01 * min(v.atol for v in spec.variables)
    x = np.array([v.start for v in spec.variables])
    attempts: list[Attempt] = []
    good: list[np.ndarray] = []
    best = (x, math.inf)
    for number in range(1, spec.max_attempts + 1):
        count = [0]

        def counted(y):
            count[0] += 1
            return cost(y)

        res = minimize(counted, x, method="Nelder-Mead", bounds=bounds,
                       options={"xatol": xatol, "fatol": 1e-3 * spec.tolerance,
                                "maxfev": spec.max_evaluations, "maxiter": spec.max_evaluations})
        end, value = np.asarray(res.x, dtype=float), float(res.fun)
        below = value <= spec.tolerance
        match = below and any(agree(end, g, spec) for g in good)
        note = ("accepted: agrees with an earlier solution" if match else
                "below tolerance: shaken to confirm" if below else
                "above tolerance: a local minimum or not converged, shaken")
        attempt = Attempt(number, x.tolist(), end.tolist(), value, count[0], below, note)
        attempts.append(attempt)
        if log is not None:
            log(attempt)
        if value < best[1]:
            best = (end, value)
        if match:
            return end, value, True, attempts
        if below:
            good.append(end)
        x = shaken(best[0], spec, rng)  # the best solution so far, shaken loose
    return best[0], best[1], False, attempts


def check_influence(problem: TrimProblem, x0: np.ndarray) -> None:
    """Refuse trim variables the residuals do not depend on at the start: a load whose path runs
    through an FMU's state (a sub-body's forces handed on by its structure after its first step)
    is invisible to an Initialization-Mode evaluation, and Nelder-Mead would wander for ever."""
    base = problem.residuals(x0)
    dead = []
    for k, var in enumerate(problem.spec.variables):
        x = x0.copy()
        x[k] += 0.05 * x[k] if x[k] != 0.0 else 2.5e-4  # the first simplex's steps
        if np.array_equal(problem.residuals(x), base):
            dead.append(var.name)
    if dead:
        where = ("after the evaluation's windows" if problem.spec.evaluation is Evaluation.STEP
                 else "at the start (set in Initialization Mode)")
        raise ValueError(f"the residuals {[r.variable for r in problem.spec.residuals]} do not "
                        f"change with the trim variables {dead} {where}: what they set reaches "
                        "the residuals only through an FMU's state (e.g. a structure that hands "
                        "on its loads after a step: evaluation = \"step\"), or not at all")


def trim(sim: Simulation, spec: TrimSpec, log=None) -> TrimResult:
    """Trim the system of ``sim`` (loaded, not initialized; its FMUs stay in Initialization
    Mode) to ``spec``; the result is evaluated once more at the solution. Raises ValueError
    when a trim variable does not move the residuals (:func:`check_influence`)."""
    wall0 = time.perf_counter()
    problem = TrimProblem(sim, spec)
    try:
        check_influence(problem, np.array([v.start for v in spec.variables]))
        x, value, accepted, attempts = search(problem.cost, spec, log)
        r = problem.residuals(x)
    finally:
        problem.close()
    return TrimResult(dict(zip(spec.names, map(float, x))), problem.values(x),
                      {s.variable: float(v) for s, v in zip(spec.residuals, r)}, value, accepted,
                      attempts, time.perf_counter() - wall0)


def record(result: TrimResult, spec: TrimSpec) -> dict:
    """The fragment's ``[trim]`` table: the result, the tolerance, every attempt."""
    return {"accepted": result.accepted, "cost": result.cost, "tolerance": spec.tolerance,
            "evaluation": spec.evaluation.value,
            **({"windows": spec.windows} if spec.evaluation is Evaluation.STEP else {}),
            "evaluations": result.evaluations, "wall_time": round(result.wall_time, 1),
            "variables": result.variables,
            "residuals": result.residuals,
            "attempts": [asdict(a) for a in result.attempts]}
