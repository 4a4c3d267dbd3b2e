"""The co-simulation engine: runs a coupling plan (:mod:`master.plan`) over FMU components, FMI
calls only. The plan is only read: the engine derives its own member order and parent maps and
builds its own accelerators, so one plan can be run again or by another engine.

Signals. Every connected output (component, variable) is a signal with an index. Each group G
keeps ``lv[G]``, the values of the signals as seen at G's level: the latest value for outputs of
G's direct members, the end value (one sub-window) or the window average (several sub-windows,
trapezoidal rule) for outputs of its subgroups. A connection is read at the level of the lowest
group that holds both ends; Jacobi groups read the window-start copy ``lv0[G]``. In an implicit
group with ``inputs`` MEAN every input holds the mean of the signal's window-start value and its
current end value (FMUs cannot interpolate inputs, and the mean of a linear signal is its exact
window average): the converged scheme is trapezoidal, second order in the step, where the end
value (``inputs`` END) would give first order. Input schedules (scenario ``[inputs]``) are read
at mid-step (the step mean to second order), or at the step's end for members that take end
values; a feedthrough member with a schedule is re-evaluated at the end values after its step,
so that it publishes end values.

Members listed in a group's ``end_inputs``, and FMUs that declare it (hsv-cosim build annotation
``inputTiming`` = ``InputTiming.END``: the three-level structures, which average the levels
themselves), get the current end values instead of the means.

Windows. ``_window(G, t, h)`` runs G's window: an explicit group steps its members once over
[t, t+h] in their order (:class:`_ExplicitWindow`); an implicit one (:class:`_ImplicitWindow`)
saves the states of all FMUs below it, runs the members, compares each coupling signal with the
value the pass was run with against ``atol + rtol*|x|`` of the signal's convergence entry, and
until they agree restores the states and runs again from the accelerator's guess. A Discard or
a non-converged iteration rejects the whole top-level window: the engine restores everything and
halves the step, down to ``min_step``. The connections at the start time settle, passed through
the members in the engine's order, to the plan's ``initial`` measure, else to the root's
convergence measures (the default ``Convergence()`` for an explicit root or unmatched signals).
"""
from __future__ import annotations

import time as _time
from dataclasses import dataclass, field

import numpy as np

from hsv_cosim.fmus.contract import InputTiming
from .component import ERROR, Component, FmuError
from .plan import (Convergence, GaussSeidel, Group, Interpolation, Jacobi, Plan, PlanError,
                   gauss_seidel_order)
from .plan_coupling import IterateOn, Predictor
from .ssp import Connection
from .tearing import iterated_signals


class WindowRejected(Exception):
    """A window could not be completed (Discard or no convergence); the caller retries."""


class RunError(RuntimeError):
    """The run cannot continue; the message names the FMU, the time and the residuals."""


@dataclass
class WindowStats:
    """What one top-level window cost, for the per-window log."""

    time: float
    step: float
    iterations: dict = field(default_factory=dict)  # group -> iterations summed over its windows
    residual: dict = field(default_factory=dict)    # group -> largest scaled final residual
    rejections: list = field(default_factory=list)  # why the window was halved, if it was


@dataclass
class _InputBlock:
    """Inputs of one component read from one group level."""

    level: Group
    src: np.ndarray       # signal indices
    pos: np.ndarray       # positions in the component's input vector
    factor: np.ndarray
    offset: np.ndarray
    jacobi: bool
    linear: bool          # interpolate over the level's window (component is in a faster subgroup)
    mean: bool            # iterated level: hold the window mean of start and end values
    averaged: np.ndarray  # per signal: already a window average (from a multi-rate subgroup)
    values: np.ndarray = None  # the level's signal values this block reads (lv0 or lv)
    starts: np.ndarray = None  # the level's window-start values (lvs)

    def __post_init__(self):
        self.any_averaged = bool(np.any(self.averaged))
        # what _set_inputs can skip, decided once: the window interpolation or mean, and the
        # scaling when every factor is 1 and every offset 0 (then v + 0.0: the bits of
        # 1.0*v + 0.0, a -0.0 included)
        self.plain = not (self.linear or self.mean)
        self.identity = bool(np.all(self.factor == 1.0) and np.all(self.offset == 0.0))


class Engine:
    """Runs ``plan`` (a :class:`Plan`, or the root :class:`Group` of one) over ``components``
    connected by ``links``; ``schedules``: component -> its input schedules. The plan is only
    read: the engine keeps its own order and parent maps, and its own accelerators."""

    def __init__(self, components: dict[str, Component], links: list[Connection],
                 plan: Plan | Group, schedules: dict | None = None):
        self.components = components
        self.plan = Plan.of(plan)
        self.links = list(links)
        self.schedules = schedules or {}
        leaves = self.plan.leaves()
        missing = sorted(set(components) - set(leaves))
        unknown = sorted(set(leaves) - set(components))
        if unknown:
            raise ValueError(f"the coupling plan names unknown components {unknown}")
        if missing:
            raise ValueError(f"components {missing} are not in the coupling plan")
        self.groups = {g.name: g for g in self.plan.groups()}
        # per group, the components and the groups below it (the plan is only read: computed
        # once, not at every save, restore and snapshot)
        self.leaves_of = {g.name: tuple(g.leaves()) for g in self.groups.values()}
        self.groups_of = {g.name: tuple(g.groups()) for g in self.groups.values()}
        self.parent_of: dict[str, Group] = {}  # component or subgroup name -> its group
        for g in self.groups.values():
            for m in g.members:
                self.parent_of[m.name if isinstance(m, Group) else m] = g
        # Gauss-Seidel order: a component whose outputs depend on its inputs (feedthrough) should
        # step after the components that feed it; other edges (into state-only components) can
        # wait a window and do not constrain the order
        feeds: dict[str, set[str]] = {}
        for ln in self.links:
            if components[ln.end_element].feedthrough:
                feeds.setdefault(ln.start_element, set()).add(ln.end_element)
        self.members = {
            g.name: (tuple(gauss_seidel_order(g.members, feeds))
                     if isinstance(g.order, GaussSeidel) and g.order.auto else g.members)
            for g in self.groups.values()}
        self._index_signals()
        self.acc = {g.name: g.coupling.acceleration.build()
                    for g in self.groups.values() if g.iterated}
        self.pred = {g.name: g.coupling.predictor.build() for g in self.groups.values()
                     if g.iterated and g.coupling.predictor is not Predictor.HOLD}
        self.windows = {g.name: (_ImplicitWindow if g.iterated else _ExplicitWindow)(self, g)
                        for g in self.groups.values()}
        # the start-time settling: the plan's initial measure for every signal, else the root's
        if self.plan.initial is not None:
            self._init_atol = np.full(len(self.signals), self.plan.initial.atol)
            self._init_rtol = np.full(len(self.signals), self.plan.initial.rtol)
        else:
            self._init_atol, self._init_rtol = _tolerances(
                self.plan.root, [".".join(s) for s in self.signals], fallback=Convergence())
        # every component in the engine's own order (subgroups in place, depth first)
        self.leaf_order = self._flat_order(self.plan.root)
        self.lv = {g: self.x0.copy() for g in self.groups}
        self.lv0 = {g: self.x0.copy() for g in self.groups}  # what Jacobi members read
        self.lvs = {g: self.x0.copy() for g in self.groups}  # values at the window start
        for blocks in self.in_blocks.values():  # the arrays each input block reads: updated in
            for b in blocks:                    # place only, never rebound
                b.values = (self.lv0 if b.jacobi else self.lv)[b.level.name]
                b.starts = self.lvs[b.level.name]
        self.win = {g: (0.0, 1.0) for g in self.groups}
        self._saved_states: dict[tuple[str, str], object] = {}
        # per group, its ancestors whose windows start when its own does (nearest first): the
        # chain of single-substep groups above it; their saved states are its own (see _holder)
        self._same_start = {}
        for g in self.groups.values():
            chain, a = [], g
            while a.substeps == 1 and a.name in self.parent_of:
                a = self.parent_of[a.name]
                chain.append(a)
            self._same_start[g.name] = chain
        self.stats: WindowStats | None = None
        self.rollback = True

    # ---------------------------------------------------------------- set-up
    def _flat_order(self, g: Group) -> list[str]:
        """The components below ``g`` in the order this engine steps them, depth first."""
        out = []
        for m in self.members[g.name]:
            out.extend(self._flat_order(m) if isinstance(m, Group) else [m])
        return out

    def _path(self, g: Group) -> list[Group]:
        """From the root down to ``g``."""
        path = [g]
        while path[0].name in self.parent_of:
            path.insert(0, self.parent_of[path[0].name])
        return path

    def _index_signals(self):
        sig = {}
        for ln in self.links:
            sig.setdefault((ln.start_element, ln.start_connector), len(sig))
        self.signals = list(sig)
        self.x0 = np.zeros(len(sig))
        self.out_idx, self.out_vec, self.out_names, self.out_head = {}, {}, {}, {}
        for name, comp in self.components.items():
            own = [(k, v) for (c, v), k in sig.items() if c == name]
            self.out_idx[name] = np.array([k for k, _ in own], dtype=np.intp)
            self.out_names[name] = [v for _, v in own]
            self.out_vec[name] = comp.vector(self.out_names[name])
            self.out_head[name] = self.out_vec[name].values  # the signals' part of the vector
        # signals produced below each group, for aggregation to its parent
        self.produced = {g.name: np.array(sorted(k for c in g.leaves() for k in self.out_idx[c]),
                                          dtype=np.intp) for g in self.groups.values()}
        # members whose FMUs declare that they take their inputs' end values over a step
        # (hsv-cosim build annotation, fmus.contract.BuildInfo; the three-level structures):
        # treated as listed in end_inputs
        self.end_members = {name for name, comp in self.components.items()
                            if getattr(comp.build, "input_timing", None) is InputTiming.END}
        self.in_vec, self.in_blocks, self.sched_pos = {}, {}, {}
        coupled = {g: set() for g in self.groups}
        for name, comp in self.components.items():
            mine = [ln for ln in self.links if ln.end_element == name]
            dsts = [ln.end_connector for ln in mine]
            if len(set(dsts)) != len(dsts):
                dup = sorted({d for d in dsts if dsts.count(d) > 1})
                raise ValueError(f"inputs {dup} of {name} have more than one source")
            # scheduled inputs (never connected: Simulation refuses both) ride in the same
            # vector: one fmi2SetReal per component and step
            scheduled = list(dict.fromkeys(sc.variable for sc in self.schedules.get(name, ())))
            self.in_vec[name] = comp.vector(dsts + scheduled)
            self.sched_pos[name] = [(sc, len(dsts) + scheduled.index(sc.variable))
                                    for sc in self.schedules.get(name, ())]
            blocks: dict[tuple, list] = {}
            takes_end = name in self.end_members
            for pos, ln in enumerate(mine):
                level = self._common_group(ln.start_element, ln.end_element)
                coupled[level.name].add(sig[(ln.start_element, ln.start_connector)])
                dst_path = self._path(self.parent_of[ln.end_element])
                below = dst_path[dst_path.index(level) + 1] if self.parent_of[ln.end_element] is not level \
                    else None
                linear = below is not None and below.interpolation is Interpolation.LINEAR
                mean = (level.iterated and level.coupling.inputs is InputTiming.MEAN
                        and name not in level.coupling.end_inputs and not takes_end)
                blocks.setdefault((level.name, linear, mean), []).append((pos, ln))
            self.in_blocks[name] = [
                _InputBlock(self.groups[lvl], np.array([sig[(l.start_element, l.start_connector)] for _, l in items]),
                            np.array([p for p, _ in items], dtype=np.intp),
                            np.array([l.factor for _, l in items]),
                            np.array([l.offset for _, l in items]),
                            isinstance(self.groups[lvl].order, Jacobi), linear, mean,
                            np.array([self._published_average(l.start_element, self.groups[lvl])
                                      for _, l in items], dtype=bool))
                for (lvl, linear, mean), items in blocks.items()]
        self.coupled = {g: np.array(sorted(s), dtype=np.intp) for g, s in coupled.items()}
        # input schedules (known functions of time) are read at mid-step, the step mean to second
        # order for a member that holds its inputs over the step, or at the step's end for a
        # member that takes end values (iterated with inputs END, or listed in end_inputs: the
        # three-level structures average the levels themselves)
        self.sched_frac = {}
        for name in self.components:
            parent = self.parent_of[name]
            ends = parent.iterated and (
                parent.coupling.inputs is InputTiming.END or name in self.end_members
                or any(name in g.coupling.end_inputs for g in self._path(parent) if g.iterated))
            self.sched_frac[name] = 1.0 if ends else 0.5
        # components stepped with mid-step inputs (window means or schedules) whose connected
        # outputs have feedthrough: re-evaluated with the end values after the step, so that what
        # they publish is an end value
        self.end_update = {
            name: (any(b.mean for b in self.in_blocks[name])
                   or (name in self.schedules and self.sched_frac[name] < 1.0))
            and any(v in comp.feedthrough for (c, v) in self.signals if c == name)
            for name, comp in self.components.items()}

    def _published_average(self, src: str, level: Group) -> bool:
        """Whether the level-``level`` value of an output of ``src`` is a window average: some
        group between ``level`` and ``src`` runs several sub-windows per window of its parent."""
        path = self._path(self.parent_of[src])
        return any(g.substeps > 1 for g in path[path.index(level) + 1:])

    def _common_group(self, a: str, b: str) -> Group:
        pa, pb = self._path(self.parent_of[a]), self._path(self.parent_of[b])
        common = self.plan.root
        for ga, gb in zip(pa, pb):
            if ga is not gb:
                break
            common = ga
        return common

    # ---------------------------------------------------------------- exchange
    def _set_inputs(self, name: str, t: float, h: float, end: bool = False):
        """Inputs for the step [t, t+h]; ``end``: the values at t+h instead (to evaluate the
        feedthrough outputs at the communication point after a step taken with window means)."""
        vec = self.in_vec[name]
        for b in self.in_blocks[name]:
            v = b.values[b.src]
            if not b.plain:
                t0, H = self.win[b.level.name]
                start = b.starts[b.src]
                if b.linear:  # the value at the end of this sub-step, or its mean over it
                    frac = (t + (0.5 if b.mean and not end else 1.0) * h - t0) / H
                    v = start + (v - start) * frac
                elif not end:  # a window average is already the mean over the window
                    v = (np.where(b.averaged, v, 0.5 * (start + v)) if b.any_averaged
                         else 0.5 * (start + v))
            vec.values[b.pos] = v + 0.0 if b.identity else b.factor * v + b.offset
        if self.sched_pos[name]:
            ts = t + (1.0 if end else self.sched_frac[name]) * h
            for sched, k in self.sched_pos[name]:  # in order: a later schedule of one input wins
                vec.values[k] = sched.value(ts)
        self.components[name].set(vec)

    def _read_outputs(self, name: str, into: np.ndarray):
        self.components[name].get(self.out_vec[name])
        into[self.out_idx[name]] = self.out_head[name]

    def share_outputs(self, name: str, variables) -> np.ndarray | None:
        """Let a reader of ``variables`` of component ``name`` (the results recorder) take them
        from the engine's own read of its outputs instead of a call of its own: the variables
        not among its signals join that read (one fmi2GetReal per step either way). Returns
        their positions in ``out_vec[name]`` (a vector only ever extended, so positions stay
        valid; read it when ``components[name].is_current(out_vec[name])``), or None for a
        component whose outputs the engine does not read (nothing to share: the reader reads
        it once per record instead of the engine once per step)."""
        names = self.out_names[name]
        if not names:
            return None
        extra = [v for v in dict.fromkeys(variables) if v not in names]
        if extra:
            names.extend(extra)
            n = len(self.out_idx[name])
            self.out_vec[name] = self.components[name].vector(names)
            self.out_head[name] = self.out_vec[name].values[:n]
        at = {v: k for k, v in enumerate(names)}
        return np.array([at[v] for v in variables], dtype=np.intp)

    # ---------------------------------------------------------------- initialization
    def initialize(self, start: float, max_iterations: int = 100):
        """After every component left initialization mode: iterate the connections through the
        feedthrough outputs at the start time until the signals stop changing (algebraic loops).
        ``max_iterations=0`` takes the outputs as they are, without passing them through the
        inputs first (what libcosim does)."""
        x = self.x0
        for name in self.components:
            self._read_outputs(name, x)
        settled = max_iterations == 0
        for _ in range(max_iterations):
            for g in self.groups:
                for store in (self.lv, self.lv0, self.lvs):
                    store[g][:] = x
            old = x.copy()
            for name in self.leaf_order:  # the Gauss-Seidel order the windows use
                self._set_inputs(name, start, 0.0)
                self._read_outputs(name, x)
            tol = self._init_atol + self._init_rtol * np.abs(x)
            if np.all(np.abs(x - old) <= tol):
                settled = True
                break
        if not settled:
            bad = np.flatnonzero(np.abs(x - old) > tol)
            names = [".".join(self.signals[k]) for k in bad[:5]]
            raise RunError(f"the connections did not settle at t = {start} s after "
                           f"{max_iterations} iterations (algebraic loop?): {names}")
        for g in self.groups:
            for store in (self.lv, self.lv0, self.lvs):
                store[g][:] = x

    def self_test(self, start: float, step: float) -> list[str]:
        """State round-trip test of every FMU; members of iterated groups must pass, others only
        disable rollback. Returns warnings."""
        iterated = {c for g in self.groups.values() if g.iterated for c in g.leaves()}
        warnings = []
        for name, comp in self.components.items():
            try:
                comp.self_test_state(start, step, comp.real_outputs())
            except FmuError as e:
                if name in iterated:
                    raise RunError(str(e)) from None
                self.rollback = False
                warnings.append(f"{e}; rejected windows cannot be retried in this run")
        return warnings

    # ---------------------------------------------------------------- stepping
    def _holder(self, group: Group) -> Group:
        """The group under whose name the FMU states below ``group`` at the start of its window
        are saved: the topmost iterated group (or the root, which :meth:`step` saves for
        rollback) among ``group`` and its ancestors whose windows start when ``group``'s does.
        In that chain every window starts from the same FMU states (a subgroup's members step
        only inside it), so one save per window serves every level of a nested iteration."""
        holder = group
        for a in self._same_start[group.name]:
            if a.iterated or (a is self.plan.root and self.rollback):
                holder = a
        return holder

    def _save(self, group: Group):
        for name in self.leaves_of[group.name]:
            key = (group.name, name)  # keyed by group too: nested iterated groups save their own
            self._saved_states[key] = self.components[name].get_state(self._saved_states.get(key))

    def _restore(self, group: Group, holder: Group | None = None):
        """The states below ``group`` as ``holder`` (default: ``group``) saved them."""
        key = (holder or group).name
        for name in self.leaves_of[group.name]:
            self.components[name].set_state(self._saved_states[(key, name)])

    def _snapshot(self, group: Group):
        """Signal values, the accelerators' reused history and the predictors' points of every
        group below ``group``: a rejected or re-run window must not leave history from a
        discarded trajectory."""
        return {g.name: (self.lv[g.name].copy(), self.lv0[g.name].copy(), self.lvs[g.name].copy(),
                         self.acc[g.name].state() if g.name in self.acc else None,
                         self.pred[g.name].state() if g.name in self.pred else None)
                for g in self.groups_of[group.name]}

    def _load(self, snap, iterating: str | None = None):
        """Put back a snapshot. ``iterating``: the group whose window is run again: its
        accelerator keeps its current history, and the predictors below it keep their points
        (the values a subgroup converged to in the discarded pass are its best first guess in
        the next; a guess changes no accepted result beyond the convergence measures)."""
        for g, (a, b, c, acc, pred) in snap.items():
            self.lv[g][:] = a
            self.lv0[g][:] = b
            self.lvs[g][:] = c
            if acc is not None and g != iterating:
                self.acc[g].load_state(acc)
            if pred is not None and iterating is None:
                self.pred[g].load_state(pred)

    def _step_leaf(self, name: str, t: float, h: float):
        self._set_inputs(name, t, h)
        if not self.components[name].do_step(t, h):
            raise WindowRejected(f"{name} returned fmi2Discard for the step [{t:.9g}, "
                                 f"{t + h:.9g}] s")
        if self.end_update[name]:
            self._set_inputs(name, t, h, end=True)
        self._read_outputs(name, self.lv[self.parent_of[name].name])

    def _advance(self, g: Group, t: float, H: float):
        """A subgroup over its parent's window: ``g.substeps`` windows, then publish its signals
        to the parent (end value, or trapezoidal window average)."""
        n = g.substeps
        idx = self.produced[g.name]
        parent = self.lv[self.parent_of[g.name].name]
        if n == 1:
            self._window(g, t, H)
            parent[idx] = self.lv[g.name][idx]
            return
        acc = 0.5 * self.lv[g.name][idx]
        h = H / n  # every sub-window the same size: t(k+1) - t(k) jitters by ulps of t, and
        for k in range(n):  # FMUs that key caches or levels on the step would see new steps
            self._window(g, t + H * k / n, h)
            acc += self.lv[g.name][idx] * (0.5 if k == n - 1 else 1.0)
        parent[idx] = acc / n

    def _run_members(self, g: Group, t: float, h: float):
        for m in self.members[g.name]:
            if isinstance(m, Group):
                self._advance(m, t, h)
            else:
                self._step_leaf(m, t, h)

    def _window(self, g: Group, t: float, h: float):
        self.win[g.name] = (t, h)
        self.lv0[g.name][:] = self.lv[g.name]
        self.lvs[g.name][:] = self.lv[g.name]
        self.windows[g.name].run(t, h)

    def step(self, t: float, H: float, min_step: float) -> list[WindowStats]:
        """Advance everything from t to t+H, halving the step after rejected windows."""
        self.stats = WindowStats(t, H)
        if self.rollback:
            self._save(self.plan.root)
        # without rollback a rejected window ends the run: nothing to put back
        snap = self._snapshot(self.plan.root) if self.rollback else None
        try:
            self._window(self.plan.root, t, H)
            return [self.stats]
        except WindowRejected as why:
            if not self.rollback:
                raise RunError(f"window [{t:.9g}, {t + H:.9g}] s rejected and rollback is not "
                               f"possible: {why}") from None
            if H / 2 < min_step * (1 - 1e-12):
                raise RunError(f"window [{t:.9g}, {t + H:.9g}] s rejected and the step cannot be "
                               f"halved below the minimum {min_step:g} s: {why}") from None
            self._restore(self.plan.root)
            self._load(snap)
            reason = str(why)
        first = self.step(t, H / 2, min_step)
        first[0].rejections.insert(0, f"[{t:.9g}, {t + H:.9g}] s: {reason}")
        return first + self.step(t + H / 2, H / 2, min_step)

    # ---------------------------------------------------------------- checkpoints
    def engine_state(self) -> dict:
        return {"lv": {k: v.copy() for k, v in self.lv.items()},
                "lv0": {k: v.copy() for k, v in self.lv0.items()},
                "lvs": {k: v.copy() for k, v in self.lvs.items()},
                "acc": {k: a.state() for k, a in self.acc.items()},
                "pred": {k: p.state() for k, p in self.pred.items()}}

    def load_engine_state(self, s: dict):
        for k, v in s["lv"].items():
            self.lv[k][:] = v
        for k, v in s["lv0"].items():
            self.lv0[k][:] = v
        for k, v in s["lvs"].items():
            self.lvs[k][:] = v
        for k, a in self.acc.items():
            a.load_state(s["acc"].get(k, {}))
        for k, p in self.pred.items():  # checkpoints written before predictors: none
            p.load_state(s.get("pred", {}).get(k, []))

    def wall_times(self) -> dict[str, float]:
        return {n: c.wall_time for n, c in self.components.items()}

    def close(self):
        for (_, name), state in self._saved_states.items():
            self.components[name].free_state(state)
        self._saved_states.clear()


def now() -> float:
    return _time.perf_counter()


class _ExplicitWindow:
    """One pass of an explicit group's members over its window."""

    def __init__(self, engine: Engine, group: Group):
        self.engine, self.group = engine, group

    def run(self, t: float, h: float):
        self.engine._run_members(self.group, t, h)


class _ImplicitWindow:
    """An implicit group's window, iterated to convergence: save the states of every FMU below
    the group, run the members, compare the coupling signals with the values the pass was run
    with against each signal's ``atol + rtol*|x|``, and until they agree restore the states and
    run again from the accelerator's next guess."""

    def __init__(self, engine: Engine, group: Group):
        self.engine, self.group = engine, group
        self.C = iterated_signals(engine, group)  # every coupling signal, or the torn ones
        torn = group.coupling.iterate_on is IterateOn.TORN
        self.atol, self.rtol = _tolerances(
            group, [".".join(engine.signals[k]) for k in self.C],
            what=("torn coupling signals (iterate_on = 'torn': a member overwrites the others "
                  "before they are read)") if torn else "coupling signals")

    def run(self, t: float, h: float):
        eng, g = self.engine, self.group
        holder = eng._holder(g)
        if holder is g and not (g is eng.plan.root and eng.rollback):  # else saved already
            eng._save(g)
        snap = eng._snapshot(g)
        try:
            self._iterate(t, h, holder, snap, retry=False)
        except FmuError as e:
            # an iterate the accelerator extrapolated (from this window's columns, the reused
            # ones, or the predictor) left an input's range: start the window again from its
            # start values, without the earlier windows' columns, so that the first step is
            # plain relaxation; a refusal on this retry ends the run. Without reused columns
            # and from the start values already, the retry would repeat the refused attempt
            # to the bit: the refusal ends the run at once
            if not _refused_input(e) or not (self.guessed or eng.acc[g.name].has_history()):
                raise
            eng._restore(g, holder)
            eng._load(snap)
            eng.acc[g.name].drop_history()
            eng.stats.iterations[g.name] = eng.stats.iterations.get(g.name, 0) + self.tried
            eng.stats.rejections.append(
                f"group {g.name!r} at t = {t:.9g} s (step {h:.9g} s): an iterate was refused, "
                f"retried from the window start without reused history: {e}")
            self._iterate(t, h, holder, snap, retry=True)

    def _iterate(self, t: float, h: float, holder: Group, snap, retry: bool):
        """The window's fixed-point iteration; ``retry``: from the window-start values (no
        predictor)."""
        eng, g, C = self.engine, self.group, self.C
        lv, lv0 = eng.lv[g.name], eng.lv0[g.name]
        acc = eng.acc[g.name]
        start = lv[C].copy()
        pred = eng.pred.get(g.name)
        x = start if pred is None or retry else pred.first_iterate(t, h, start)
        self.guessed = x is not start and not np.array_equal(x, start)  # a retry would differ
        acc.start_window(self.atol + self.rtol * np.abs(start))
        for it in range(1, g.coupling.max_iterations + 1):
            self.tried = it  # iterations begun, counted if this one is refused
            lv[C] = x
            lv0[C] = x
            eng._run_members(g, t, h)
            gx = lv[C]  # fancy indexing: a copy already
            tol = self.atol + self.rtol * np.abs(gx)
            err = np.abs(gx - x)
            worst = float(np.max(err / tol)) if C.size else 0.0
            if worst <= 1.0:
                break
            eng._restore(g, holder)
            eng._load(snap, iterating=g.name)  # this group's own iteration history goes on
            x = acc.next(x, gx)
        else:
            k = int(np.argmax(err / tol))
            raise WindowRejected(
                f"group {g.name!r} did not converge in {g.coupling.max_iterations} iterations at "
                f"t = {t:.9g} s (step {h:.9g} s): largest change {err[k]:.3e} in "
                f"{'.'.join(eng.signals[C[k]])} (tolerance {tol[k]:.3e})")
        acc.end_window()
        if pred is not None:
            pred.converged(t, h, start, lv[C])
        eng.stats.iterations[g.name] = eng.stats.iterations.get(g.name, 0) + it
        eng.stats.residual[g.name] = max(eng.stats.residual.get(g.name, 0.0), worst)


def _refused_input(e: FmuError) -> bool:
    """An FMU refused the values set (fmi2SetReal returned fmi2Error: outside its limits, not
    finite): FMI 2.0 allows restoring a saved state after fmi2Error, so the window can be
    retried."""
    return e.call == "fmi2SetReal" and e.status == ERROR


def _tolerances(group: Group, signals: list[str], fallback: Convergence | None = None,
                what: str = "coupling signals"):
    """Per signal (``component.variable``) the atol and rtol of its convergence entry in the
    (implicit) ``group``: the first that matches it; ``fallback`` for signals no entry matches,
    and for an explicit group. Without a fallback every signal must match, and every entry that
    is not the catch-all must be the first match of some signal: one that matches nothing is a
    typo, one whose signals all match an earlier entry would silently never be used.
    Refusals are :class:`PlanError` of the group's key ``convergence``; ``what`` names the
    signals in them."""
    if not group.iterated:
        measures = [fallback] * len(signals)
        return (np.array([m.atol for m in measures], dtype=float),
                np.array([m.rtol for m in measures], dtype=float))
    entries = group.coupling.convergence
    first = [group.coupling.entry_of(s) for s in signals]
    if fallback is None:
        def fail(problem):
            raise PlanError(f"group {group.name!r}", "convergence", problem, group=group.name)

        def entry(k):
            return f"entry {k + 1} (signals {list(entries[k].signals)})"
        lost = [s for s, k in zip(signals, first) if k is None]
        if lost:
            fail(f"has no entry for the {what} {lost[:5]}"
                 f"{' ...' if len(lost) > 5 else ''} (entries' signals "
                 f"{[list(c.signals) for c in entries]}); add a catch-all entry, signals = '*'")
        used = set(first)
        for k, c in enumerate(entries):
            if k in used or c.catch_all:
                continue
            hits = [s for s in signals if c.matches(s)]
            if not hits:
                fail(f"{entry(k)} matches none of the group's {what} ({signals[:8]}"
                     f"{' ...' if len(signals) > 8 else ''})")
            earlier = sorted({first[signals.index(s)] for s in hits})
            fail(f"{entry(k)} is never used: {' and '.join(entry(j) for j in earlier)} "
                 f"{'comes' if len(earlier) == 1 else 'come'} first and "
                 f"measure{'s' if len(earlier) == 1 else ''} every signal it matches "
                 f"({hits[:5]}{' ...' if len(hits) > 5 else ''}); put the narrower entry first")
    measures = [fallback if k is None else entries[k] for k in first]
    return (np.array([m.atol for m in measures], dtype=float),
            np.array([m.rtol for m in measures], dtype=float))
