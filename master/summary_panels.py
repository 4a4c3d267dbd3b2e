"""The panels of the one-page run summary (:mod:`.summary`), chosen from what the results hold.

Each ``*_panels`` function looks for the columns its panel needs in a :class:`RunRecord` and
returns the panels it can draw (none when the columns are absent, never an error): the
trajectory (altitude, range, Mach), the angle of attack against its command with the fin
deflections, temperature extremes by component (seed Figures 6.22 and 6.24: each component's
lowest and highest temperature against time), modal amplitudes of the body and the fins, the
interface loads at the fin roots, and the iterations per window from the window log.

Columns are found by variable name, ``<instance>.<variable>``, as the suite's FMUs publish them
(``alt``, ``Mach``, ``alpha``, ``alpha_cmd``, ``delta[k]``, ``T_max[k]``/``T_min[k]``,
``eta[k]``/``d[k]``, ``F_root[k]``); names, units and display units come from the model
descriptions through :mod:`.plots` when the scenario is known, else the column names are shown.
"""
from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .plots import (Quantity, RunInfo, describe_variable, draw_iterations, draw_wall_times,
                    iterated_groups, split_index)

#: the WGS-84 ellipsoid: semi-major axis (m) and first eccentricity squared
WGS84_A = 6378137.0
WGS84_E2 = 6.69437999014e-3
MAX_CURVES = 6  # lines in one panel; the lowest modes of each instance are kept


@dataclass
class RunRecord:
    """What a results file and the files beside it hold, for the summary's panels."""

    csv: Path
    data: np.ndarray            # fmpy.util.read_csv's structured array
    info: RunInfo               # names, units and hold inputs (plots.run_info)
    rows: list[dict]            # the window log (plots.read_window_log)
    summary: dict               # RESULTS.summary.json ({} when absent)
    inputs: dict = field(default_factory=dict)  # the scenario's [inputs] tables

    @property
    def time(self) -> np.ndarray:
        return np.asarray(self.data["time"], dtype=float)

    @property
    def columns(self) -> list[str]:
        return [n for n in self.data.dtype.names if n != "time"]

    def quantity(self, column: str) -> Quantity:
        instance = column.split(".", 1)[0]
        return describe_variable(column, self.info.models.get(instance), column in self.info.hold)

    def description(self, column: str) -> str | None:
        """The variable's description in its model description (None: not known)."""
        instance, variable = column.split(".", 1)
        md = self.info.models.get(instance)
        v = None if md is None else next((v for v in md.modelVariables if v.name == variable),
                                         None)
        return None if v is None else v.description

    def values(self, column: str) -> np.ndarray:
        """The column in its display unit."""
        return self.quantity(column).display(self.data[column])

    def with_variable(self, *bases: str) -> list[str]:
        """The columns whose variable (its index dropped) is one of ``bases``, in file order."""
        return [c for c in self.columns if split_index(c.split(".", 1)[1])[0] in bases]

    def body(self) -> str | None:
        """The instance that flies the vehicle: the one publishing the altitude, else Mach."""
        for variable in ("alt", "Mach"):
            found = self.with_variable(variable)
            if found:
                return found[0].split(".", 1)[0]
        return None


@dataclass
class Curve:
    label: str | None
    time: np.ndarray
    values: np.ndarray
    hold: bool = False      # a piecewise-constant input: drawn as steps
    dashed: bool = False
    unit: str = ""          # the display unit of ``values``


@dataclass
class Band:
    """A range between two curves (a component's lowest and highest temperature)."""

    label: str
    time: np.ndarray
    low: np.ndarray | None
    high: np.ndarray | None


@dataclass
class Panel:
    title: str
    unit: str = ""
    curves: list[Curve] = field(default_factory=list)
    bands: list[Band] = field(default_factory=list)
    draw: Callable | None = None    # draws itself on an axis (the window log's panels)


# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------
def _instance_stem(instance: str) -> str:
    """``struct_fin3`` -> ``struct_fin``: the instances of one kind (the four fins)."""
    return re.sub(r"\d+$", "", instance) or instance


def _in_km(values: np.ndarray) -> tuple[np.ndarray, str]:
    """Metres as km when they span a kilometre or more (a long flight), else as metres."""
    span = float(np.nanmax(values) - np.nanmin(values)) if values.size else 0.0
    return (values / 1e3, "km") if span >= 1e3 else (values, "m")


def ground_track(lat: np.ndarray, lon: np.ndarray) -> np.ndarray:
    """Length of the ground track from the first sample, m (``lat``, ``lon`` geodetic, rad): the
    steps between samples on the WGS-84 ellipsoid, each with the meridional and prime-vertical
    radii of curvature at its mid latitude (a mean sphere would be 0.6 % off near the equator)."""
    mid = 0.5 * (lat[1:] + lat[:-1])
    w = 1.0 - WGS84_E2 * np.sin(mid) ** 2
    meridional, prime_vertical = WGS84_A * (1.0 - WGS84_E2) / w ** 1.5, WGS84_A / np.sqrt(w)
    step = np.hypot(meridional * np.diff(lat), prime_vertical * np.cos(mid) * np.diff(lon))
    return np.concatenate([[0.0], np.cumsum(step)])


def track_distance(t: np.ndarray, v_north: np.ndarray, v_east: np.ndarray) -> np.ndarray:
    """Distance flown over the ground from the start: the horizontal speed integrated by the
    trapezoidal rule, m."""
    speed = np.hypot(v_north, v_east)
    return np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t))])


def _curve(run: RunRecord, column: str, label: str | None = None, dashed: bool = False) -> Curve:
    q = run.quantity(column)
    return Curve(label, run.time, q.display(run.data[column]), q.hold, dashed, q.unit)


# ---------------------------------------------------------------------------------------------
# the panels
# ---------------------------------------------------------------------------------------------
def trajectory_panels(run: RunRecord) -> list[Panel]:
    """Altitude, range over the ground and Mach number of the flying body."""
    body = run.body()
    if body is None:
        return []
    panels = []
    cols = set(run.columns)
    if f"{body}.alt" in cols:
        alt, unit = _in_km(np.asarray(run.data[f"{body}.alt"], dtype=float))
        panels.append(Panel(f"Altitude ({body}.alt)", unit, [Curve(None, run.time, alt)]))
    if {f"{body}.lat", f"{body}.lon"} <= cols:
        dist = ground_track(np.asarray(run.data[f"{body}.lat"], dtype=float),
                            np.asarray(run.data[f"{body}.lon"], dtype=float))
        how = "ground track from lat, lon"
    elif {f"{body}.v_ned[1]", f"{body}.v_ned[2]"} <= cols:
        dist = track_distance(run.time, np.asarray(run.data[f"{body}.v_ned[1]"], dtype=float),
                              np.asarray(run.data[f"{body}.v_ned[2]"], dtype=float))
        how = "horizontal speed v_ned integrated"
    else:
        dist = None
    if dist is not None:
        dist, unit = _in_km(dist)
        panels.append(Panel(f"Range from the start ({how})", unit,
                            [Curve(None, run.time, dist)]))
    if f"{body}.Mach" in cols:
        panels.append(Panel(f"Mach number ({body}.Mach)", "",
                            [Curve(None, run.time, np.asarray(run.data[f"{body}.Mach"], float))]))
    return panels


def _schedule_curve(run: RunRecord, key: str, label: str) -> Curve:
    """A scenario's input table as the master applies it (:class:`.run.Schedule`), at the
    recorded times and its own switch times within the run."""
    from .run import Schedule
    table = run.inputs[key]
    comp, _, variable = key.partition(".")
    schedule = Schedule(comp, variable, table["times"], table["values"],
                        table.get("interpolation", "linear"))
    t = run.time
    t = np.union1d(t, schedule.times[(schedule.times >= t[0]) & (schedule.times <= t[-1])])
    q = describe_variable(key, run.info.models.get(comp))
    return Curve(label, t, q.display([schedule.value(x) for x in t]),
                 schedule.interpolation == "hold", dashed=True, unit=q.unit)


def _same_variable(columns: list[str]) -> str:
    """A legend entry for equal columns: ``"delta[1] of aero_fin1, aero_fin2"``; one column
    is named as it is."""
    variables = {c.split(".", 1)[1] for c in columns}
    if len(columns) == 1:
        return columns[0]
    if len(variables) == 1:
        return f"{variables.pop()} of {', '.join(c.split('.', 1)[0] for c in columns)}"
    return " = ".join(columns)


def attitude_panels(run: RunRecord) -> list[Panel]:
    """The angle of attack against its command (a recorded ``alpha_cmd`` or the scenario's
    schedule of one) and the fin deflections, in one panel (angles, in degrees)."""
    body = run.body()
    curves = []
    if body is not None and f"{body}.alpha" in run.columns:
        curves.append(_curve(run, f"{body}.alpha", f"alpha ({body})"))
    commands = run.with_variable("alpha_cmd")
    curves += [_curve(run, c, f"command: {c}", dashed=True) for c in commands]
    if not commands:
        curves += [_schedule_curve(run, k, f"command: schedule of {k}") for k in run.inputs
                   if k.split(".", 1)[-1] == "alpha_cmd"]
    fins: list[tuple[np.ndarray, list[str]]] = []  # the same deflection at both ends of a
    for c in run.with_variable("delta"):             # connection, or fins moved together: once
        y = run.values(c)
        same = next((cols for values, cols in fins if np.array_equal(y, values)), None)
        if same is None:
            fins.append((y, [c]))
        else:
            same.append(c)
    curves += [_curve(run, cols[0], _same_variable(cols)) for _, cols in fins]
    if not curves:
        return []
    return [Panel("Angle of attack and fin deflections", curves[0].unit, curves)]


def _material(description: str | None, variable: str) -> str:
    """``"Highest temperature in TPS (Acusil-II)"`` -> ``"TPS (Acusil-II)"``."""
    m = re.match(r"(?:Highest|Lowest) temperature in (.+)", description or "")
    return m.group(1) if m else f"component {split_index(variable)[1]}"


def temperature_panels(run: RunRecord) -> list[Panel]:
    """Each component's temperature range against time (seed Figures 6.22, 6.24): per kind of
    thermal instance (the body; the fins together) and index k, the lowest ``T_min[k]`` and
    the highest ``T_max[k]`` over its instances."""
    groups: dict[tuple[str, int], dict] = {}
    for c in run.with_variable("T_max", "T_min"):
        instance, variable = c.split(".", 1)
        base, k = split_index(variable)
        g = groups.setdefault((_instance_stem(instance), k or 0),
                              {"T_max": [], "T_min": [], "instances": set(), "label": None})
        g[base].append(run.values(c))
        g["instances"].add(instance)
        g["label"] = g["label"] or _material(run.description(c), variable)
    if not groups:
        return []
    bands = []
    for (stem, _), g in groups.items():
        n = len(g["instances"])
        who = stem if n == 1 else f"{stem} \u00d7{n}"
        bands.append(Band(f"{who}: {g['label']}", run.time,
                          np.min(g["T_min"], axis=0) if g["T_min"] else None,
                          np.max(g["T_max"], axis=0) if g["T_max"] else None))
    unit = run.quantity(run.with_variable("T_max", "T_min")[0]).unit
    return [Panel("Temperature extremes by component (solid: highest, dashed: lowest)", unit,
                  bands=bands)]


def _mode_label(run: RunRecord, column: str) -> str:
    """``struct.eta[1]`` with the mode's name from its description: ``"struct.eta[1]
    (vertical bending 1, 51.11 Hz)"``."""
    m = re.search(r"\(([^()]*)\)\s*$", run.description(column) or "")
    return f"{column} ({m.group(1)})" if m else column


def modal_panels(run: RunRecord) -> list[Panel]:
    """Modal amplitudes (``eta[k]`` of the free body, ``d[k]`` of the sub-bodies), one panel
    per kind of structure instance, the lowest modes of each instance first."""
    by_kind: dict[str, list[str]] = {}
    for c in run.with_variable("eta", "d"):
        by_kind.setdefault(_instance_stem(c.split(".", 1)[0]), []).append(c)
    panels = []
    for kind, cols in by_kind.items():
        cols = sorted(cols, key=lambda c: (split_index(c.split(".", 1)[1])[1] or 0, c))
        shown = cols[:MAX_CURVES]
        more = f", the lowest {len(shown)} of {len(cols)}" if len(cols) > len(shown) else ""
        panels.append(Panel(f"Modal amplitudes: {kind}{more}", run.quantity(shown[0]).unit,
                            [_curve(run, c, _mode_label(run, c)) for c in shown]))
    return panels


def load_panels(run: RunRecord) -> list[Panel]:
    """The interface force at each fin root (``F_root`` of the sub-bodies): its magnitude when
    all three components are recorded, else the components there are."""
    vectors: dict[str, dict[int, str]] = {}
    for c in run.with_variable("F_root"):
        instance, variable = c.split(".", 1)
        vectors.setdefault(instance, {})[split_index(variable)[1] or 0] = c
    curves = []
    for instance, parts in vectors.items():
        if set(parts) == {1, 2, 3}:
            magnitude = np.sqrt(sum(run.values(parts[i]) ** 2 for i in (1, 2, 3)))
            curves.append(Curve(f"|{instance}.F_root|", run.time, magnitude))
        else:
            curves += [_curve(run, parts[i], parts[i]) for i in sorted(parts)]
    if not curves:
        return []
    unit = run.quantity(next(iter(next(iter(vectors.values())).values()))).unit
    return [Panel("Interface force at the fin roots", unit, curves[:2 * MAX_CURVES])]


def window_panels(run: RunRecord) -> list[Panel]:
    """Iterations per window of the iterated groups, from the window log; the wall time per
    window when no group iterates (an explicit run)."""
    if not run.rows:
        return []
    if iterated_groups(run.rows):
        return [Panel("", draw=lambda ax: draw_iterations(ax, run.rows))]
    return [Panel("", draw=lambda ax: draw_wall_times(ax, run.rows))]


#: the panels of the page, in reading order
PANELS = (trajectory_panels, attitude_panels, temperature_panels, modal_panels, load_panels,
          window_panels)


def choose_panels(run: RunRecord) -> list[Panel]:
    """Every panel the results allow, in :data:`PANELS` order."""
    return [p for pick in PANELS for p in pick(run)]
