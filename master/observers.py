"""Observers of a run: what it records, logs, shows and checkpoints, as libcosim has them.

:meth:`Simulation.run <hsv_cosim.master.run.Simulation.run>` loops the windows and calls every
observer's hooks; it knows no files. An observer is any object with some of these methods
(:class:`Observer` gives all of them as no-ops, to subclass):

- ``started(sim)``: before the first window of a ``run()``; ``sim.resuming`` is true when the
  run continues from a checkpoint (files are then appended to, not started afresh). Raising
  ``ValueError`` refuses to run (bad input, reported as such); nothing has been stepped yet.
- ``window_done(sim, t, stats)``: after each top-level window [t, sim.time]; ``stats`` is the
  engine's list of :class:`~hsv_cosim.master.coupling.WindowStats` of that window (more than one
  when it was halved); ``sim.window_step`` is its length, ``sim.window_wall`` the wall time the
  engine took for it.
- ``interrupted(sim)``: Ctrl-C stopped the run between two windows (every FMU is at sim.time).
- ``failed(sim, error)``: the run stops on ``error`` (an FMU, the coupling or an observer).
- ``stopped(sim, summary)``: always last, after a run that ended in any way (``summary`` says
  how); release files here. Called on every observer that started, even when one raises.
- ``kept()``: what it left on disk, for the message of a run that stops early (or None).

An exception from an observer (other than Ctrl-C) stops the run with a message that names the
observer; the others are still stopped, so the results written so far stay readable.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .checkpoint import CheckpointError, save_checkpoint
from .component import FmuError
from .coupling import now

if TYPE_CHECKING:  # only passed through
    from .coupling import WindowStats
    from .run import Simulation


class Observer:
    """Base class of observers: every hook does nothing; override those you need."""

    def started(self, sim: Simulation) -> None:
        """The run starts (or resumes, ``sim.resuming``) at ``sim.time``."""

    def window_done(self, sim: Simulation, t: float, stats: list[WindowStats]) -> None:
        """A top-level window from ``t`` to ``sim.time`` is done."""

    def interrupted(self, sim: Simulation) -> None:
        """Ctrl-C stopped the run between two windows, at ``sim.time``."""

    def failed(self, sim: Simulation, error: Exception) -> None:
        """The run stops on ``error``; ``stopped`` follows."""

    def stopped(self, sim: Simulation, summary: dict) -> None:
        """The run ended (``summary``: stop reached, interrupted, error); close files here."""

    def kept(self) -> str | None:
        """What this observer left on disk, said when a run stops early."""
        return None


def output_columns(components, outputs=None) -> list[tuple[str, str]]:
    """``(component, variable)`` pairs of ``outputs`` ("component.variable" names, checked
    against ``components``); every Real output of every component when ``outputs`` is None."""
    if outputs is None:
        return [(n, v.name) for n, c in components.items() for v in c.md.modelVariables
                if v.causality == "output" and v.type == "Real"]
    cols = []
    for spec in outputs:
        comp, _, var = spec.partition(".")
        if comp not in components or not var:
            raise ValueError(f"output {spec!r} is not component.variable of this system")
        components[comp].variable(var)
        cols.append((comp, var))
    return cols


class CsvRecorder(Observer):
    """Variables to CSV (readable by ``fmpy.util.read_csv``) at the start and every
    ``experiment.record_every`` windows and at the stop time; every line is flushed, so a killed
    run leaves a readable file. ``outputs``: "component.variable" names, or None for the
    simulation's outputs. Resuming appends to the file (after dropping rows past the checkpoint)
    when it holds this run's columns, and starts it at the checkpoint when it is missing or empty.
    """

    def __init__(self, path: Path, outputs: list[str] | None = None):
        self.path = Path(path)
        self.outputs = outputs
        self.f = None

    def started(self, sim):
        columns = (sim.outputs if self.outputs is None
                   else output_columns(sim.components, self.outputs))
        by_comp: dict[str, list[int]] = {}
        for j, (c, _) in enumerate(columns):
            by_comp.setdefault(c, []).append(j)
        # each component's columns, and where the engine's read of its outputs holds them (the
        # recorder reads those values when they are current: no fmi2GetReal of its own)
        self.reads = [(sim.components[c], sim.components[c].vector([columns[j][1] for j in js]),
                       np.array(js), c, sim.engine.share_outputs(c, [columns[j][1] for j in js]))
                      for c, js in by_comp.items()]
        self.engine_reads = sim.engine.out_vec
        self.row = np.empty(len(columns))
        self.every, self.windows = sim.experiment.record_every, sim.experiment.windows
        header = ",".join(['"time"'] + [f'"{c}.{v}"' for c, v in columns])
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # appending to a file that is missing or empty starts it (header included)
        fresh = not (sim.resuming and self.path.is_file() and self.path.stat().st_size > 0)
        if not fresh:
            with open(self.path) as f:
                first = f.readline().rstrip("\r\n")
            if first != header:
                raise CheckpointError(
                    f"results file {self.path} does not have this scenario's columns (its header "
                    f"is {first[:120]!r}...); give a new --results file or the one of the run "
                    "that wrote the checkpoint")
            self._truncate_after(sim.time)  # what was written after the checkpoint is redone
            self.f = open(self.path, "a")
            return
        self.f = open(self.path, "w")
        self.f.write(header + "\n")
        self.f.flush()
        if sim.resuming or sim.k == 0:  # a resumed run into a new file starts at the checkpoint
            self.record(sim.time)

    def _truncate_after(self, t: float):
        """Drop rows after ``t`` (resuming from a checkpoint written at ``t``)."""
        lines = self.path.read_text().splitlines(keepends=True)
        keep = lines[:1] + [ln for ln in lines[1:] if float(ln.split(",", 1)[0]) <= t * (1 + 1e-15)]
        self.path.write_text("".join(keep))

    def record(self, t: float):
        for comp, vec, js, name, shared in self.reads:
            if shared is not None and comp.is_current(self.engine_reads[name]):
                self.row[js] = self.engine_reads[name].values[shared]
            else:
                self.row[js] = comp.get(vec)
        # repr of plain floats (tolist): the shortest text that reads back to the same double
        self.f.write(",".join(map(repr, [float(t)] + self.row.tolist())) + "\n")
        self.f.flush()

    def window_done(self, sim, t, stats):
        if sim.k % self.every == 0 or sim.k == self.windows:
            self.record(sim.time)

    def stopped(self, sim, summary):
        if self.f is not None:
            self.f.close()
            self.f = None

    def kept(self):
        return f"results so far in {self.path} (closed, readable)"


class WindowLog(Observer):
    """One JSON line per top-level window: start time, step, sub-windows, iterations and largest
    final residual per group, rejections, wall time. A resumed run drops the lines from the
    checkpoint time on (those windows are run again) and appends."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.f = None

    def started(self, sim):
        if sim.resuming and self.path.exists():
            kept = [ln for ln in self.path.read_text().splitlines(keepends=True)
                    if json.loads(ln)["t"] < sim.time]
            self.path.write_text("".join(kept))
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.f = open(self.path, "a" if sim.resuming else "w")

    def window_done(self, sim, t, stats):
        self.f.write(json.dumps({
            "t": t, "step": sim.window_step, "windows": len(stats),
            "iterations": {g: sum(s.iterations.get(g, 0) for s in stats)
                           for g in {g for s in stats for g in s.iterations}},
            "residual": {g: max(s.residual.get(g, 0.0) for s in stats)
                         for g in {g for s in stats for g in s.residual}},
            "rejections": [r for s in stats for r in s.rejections],
            "wall": sim.window_wall}) + "\n")
        self.f.flush()

    def stopped(self, sim, summary):
        if self.f is not None:
            self.f.close()
            self.f = None


class ProgressBar(Observer):
    """A tqdm bar of simulated time with the real-time factor (none when not on a terminal)."""

    def started(self, sim):
        from tqdm import tqdm
        ex = sim.experiment
        self.t0, self.wall0 = sim.time, now()
        self.bar = tqdm(total=ex.stop - ex.start, initial=sim.time - ex.start, unit="s sim",
                        mininterval=0.5, disable=None,  # None: no bar when not on a terminal
                        bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} s [{elapsed}<{remaining}"
                                   "{postfix}]")

    def window_done(self, sim, t, stats):
        self.bar.update(sim.time - sim.experiment.start - self.bar.n)
        rtf = (sim.time - self.t0) / max(now() - self.wall0, 1e-9)
        self.bar.set_postfix_str(f"RTF {rtf:.3g}")

    def stopped(self, sim, summary):
        self.bar.close()


class Checkpointer(Observer):
    """A checkpoint to ``path`` every ``every`` windows (0: none), and one when Ctrl-C stops the
    run between two windows (if it ran a window and every FMU can serialize its state), so
    ``load_checkpoint`` / ``hsv run --resume`` continues exactly."""

    def __init__(self, path: Path, every: int = 0):
        self.path = Path(path)
        self.every = every
        self.at_interrupt: Path | None = None

    def started(self, sim):
        self.k0 = sim.k
        self.at_interrupt = None

    def window_done(self, sim, t, stats):
        if self.every and sim.k % self.every == 0:
            save_checkpoint(sim, self.path)

    def interrupted(self, sim):
        if sim.k > self.k0 and all(c.can_state and c.can_serialize
                                   for c in sim.components.values()):
            try:
                save_checkpoint(sim, self.path)
                self.at_interrupt = self.path
            except (FmuError, OSError, KeyboardInterrupt):
                pass  # the run is stopping: say only what was written

    def kept(self):
        if self.at_interrupt is None:
            return None
        return f"checkpoint {self.at_interrupt}: continue with --resume {self.at_interrupt}"


class SummaryWriter(Observer):
    """The run's summary (``Simulation.run``'s return value) as JSON, also after a failed or
    interrupted run."""

    def __init__(self, path: Path):
        self.path = Path(path)

    def stopped(self, sim, summary):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(summary, indent=2))


def default_observers(results: Path | None, checkpoint_every: int = 0,
                      progress: bool = False) -> list[Observer]:
    """What ``hsv run`` attaches: with ``results`` (a CSV path) the recorder, the window log
    (RESULTS.log.jsonl), checkpoints (RESULTS.checkpoint) and the summary (RESULTS.summary.json);
    with ``progress`` the bar."""
    out: list[Observer] = []
    if results is not None:
        results = Path(results)
        out += [CsvRecorder(results), WindowLog(results.with_suffix(".log.jsonl")),
                Checkpointer(results.with_suffix(".checkpoint"), checkpoint_every)]
    if progress:
        out.append(ProgressBar())
    if results is not None:
        out.append(SummaryWriter(results.with_suffix(".summary.json")))
    return out
