"""System-integration tests in pytest: run a scenario and get its results as named arrays with
units. Installing hsv-cosim registers the pytest fixture ``hsv_run`` (the ``pytest11`` entry
point :mod:`hsv_cosim.master.pytest_plugin`), which is :func:`run` writing into the test's
``tmp_path``::

    def test_the_glide_slows_down(hsv_run):
        res = hsv_run("ic3x_rigid_glide", stop=0.5)         # a shipped scenario, or a file
        assert res.unit("body.Mach") == "1"
        assert res.final("body.Mach") < res["body.Mach"][0]  # drag, no thrust
        assert res.passed                                    # the scenario's own [[expect]]

The FMUs are looked up as ``hsv run`` does (the scenario's ``fmu_dirs``, then ``fmu_dirs``
given here, then ``$HSV_BUILD_DIR`` or ``./build/fmus``): build them first (``hsv build``), or
point ``fmu_dirs`` at your own. Nothing here is specific to our FMUs: any scenario of any SSP
system runs.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .expectations import failed
from .scenario import build, check_expectations, load_scenario
from .shipped import scenario_path
from .ssp.locate import default_fmu_dir


@dataclass
class Results:
    """A completed run: ``res["comp.var"]`` is the recorded series (numpy array), ``res.time``
    the times; ``unit`` and ``description`` come from the FMUs' model descriptions."""

    time: np.ndarray
    series: dict[str, np.ndarray]
    units: dict[str, str]
    descriptions: dict[str, str]
    summary: dict
    csv: Path
    expectations: list = field(default_factory=list)   # master.expectations.Outcome

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.series[name]
        except KeyError:
            raise KeyError(f"{name!r} was not recorded; recorded: {sorted(self.series)}") \
                from None

    def __contains__(self, name: str) -> bool:
        return name in self.series

    @property
    def names(self) -> list[str]:
        return list(self.series)

    def unit(self, name: str) -> str:
        """The variable's unit ('' when its FMU declares none)."""
        self[name]
        return self.units.get(name, "")

    def description(self, name: str) -> str:
        self[name]
        return self.descriptions.get(name, "")

    def final(self, name: str) -> float:
        return float(self[name][-1])

    def at(self, name: str, t: float) -> float:
        """The series linearly interpolated at time ``t``."""
        return float(np.interp(t, self.time, self[name]))

    def during(self, name: str, t0: float, t1: float) -> np.ndarray:
        """The recorded values with t0 <= time <= t1."""
        sel = (self.time >= t0) & (self.time <= t1)
        return self[name][sel]

    @property
    def passed(self) -> bool:
        """No expectation of the scenario failed (warnings do not count)."""
        return not failed(self.expectations)


def _unit(variable) -> str:
    declared = getattr(variable, "declaredType", None)
    return variable.unit or (getattr(declared, "unit", None) if declared else None) or ""


def run(scenario, *, results_dir: Path | None = None, stop: float | None = None,
        step: float | None = None, initial: dict | None = None, outputs=(),
        fmu_dirs=()) -> Results:
    """Run ``scenario`` (a TOML file, or the name of a shipped one) to its stop time, or to
    ``stop``; ``step`` overrides the top-level window, ``initial`` adds or overrides
    ``{"component.variable": value}`` start values, ``outputs`` are recorded besides the
    scenario's. Results go to ``results_dir/<scenario>.csv`` (default: where ``hsv run`` writes
    them). The scenario's expectations are evaluated (``Results.expectations``, ``passed``);
    a failed run raises :class:`master.run.RunError` as ``hsv run`` does."""
    sc = load_scenario(scenario_path(str(scenario)), [*map(Path, fmu_dirs), default_fmu_dir()])
    if stop is not None:
        sc.experiment["stop"] = float(stop)
    if step is not None:
        sc.experiment["step"] = float(step)
    sc.initial.update(initial or {})
    if sc.outputs is not None:
        sc.outputs = list(dict.fromkeys([*sc.outputs, *outputs]))
    if results_dir is not None:
        sc.results = Path(results_dir) / f"{sc.path.stem}.csv"
    units, descriptions = {}, {}
    with build(sc) as sim:
        for name, comp in sim.components.items():
            for var, v in comp.variables.items():
                units[f"{name}.{var}"] = _unit(v)
                descriptions[f"{name}.{var}"] = v.description or ""
        sim.initialize()
        summary = sim.run()
    check_expectations(sc, summary)
    from fmpy.util import read_csv
    data = read_csv(str(sc.results))
    cols = [c for c in data.dtype.names if c != "time"]
    return Results(np.asarray(data["time"], float),
                   {c: np.asarray(data[c], float) for c in cols},
                   {c: units.get(c, "") for c in cols}, {c: descriptions.get(c, "") for c in cols},
                   summary, Path(sc.results), summary["expectations"])
