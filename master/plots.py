"""``hsv plot``: figures of a results CSV (and its per-window log, when beside it).

The figures are meant to be read without the code. Every column ``<instance>.<variable>`` is
looked up in the model description of its FMU (the scenario names the system, the system names
each instance's FMU): the panel is titled with a readable name shortened from the variable's
description (or, for the few structured names whose components have names of their own, such as
``euler[2]``, that name: "Pitch angle"), values are shown in the variable's display unit (angles
in degrees) and the axis is labelled with that unit. Inputs the scenario holds piecewise
constant are drawn as steps. The window figure shows the window size, the iterations of each
iterated group (when any group iterates) and the wall time per window.

Without a scenario (results written elsewhere, or the system gone) the figures still come, with
the column names and no units.
"""
from __future__ import annotations

import json
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .shipped import scenarios_dir

#: where scenarios are looked for besides the results' folder; None: the shipped ones (looked up
#: when a plot needs them, not when this module is imported)
SCENARIO_DIRS: tuple[Path, ...] | None = None


def _scenario_dirs() -> tuple[Path, ...]:
    return (scenarios_dir(),) if SCENARIO_DIRS is None else tuple(SCENARIO_DIRS)


#: structured names whose components are named by convention rather than by axis:
#: (the vector's name, its components' names)
COMPONENT_NAMES = {
    "euler": ("Euler angles", ("roll angle", "pitch angle", "yaw angle")),
    "omega_b": ("Body rates", ("roll rate", "pitch rate", "yaw rate")),
    "omegadot_b": ("Angular accelerations", ("roll acceleration", "pitch acceleration",
                                              "yaw acceleration")),
}
#: axis names of a frame named in a description ("... in local NED axes, component 3")
FRAME_AXES = {"NED": ("north", "east", "down")}

MAX_LINES = 4  # lines in one panel; longer vectors are split over several panels
MAP_FROM = 13  # vectors of this many components and more are drawn as one colour map


# ---------------------------------------------------------------------------------------------
# what a column is
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Quantity:
    """How to show one results column: ``display = factor * value + offset`` in ``unit``."""

    column: str
    name: str
    unit: str = ""
    factor: float = 1.0
    offset: float = 0.0
    hold: bool = False  # a piecewise-constant scenario input: drawn as steps
    panel: str = ""  # columns sharing a panel key are drawn in one panel
    panel_name: str = ""  # that panel's title
    label: str = ""  # the column's legend entry in a panel of several

    def display(self, values):
        return self.factor * np.asarray(values, dtype=float) + self.offset


def split_index(name: str) -> tuple[str, int | None]:
    """``"F_root[3]"`` -> ``("F_root", 3)``; ``"alt"`` -> ``("alt", None)``."""
    m = re.fullmatch(r"(.*)\[(\d+)\]", name)
    return (m.group(1), int(m.group(2))) if m else (name, None)


def _drop_parentheses(text: str) -> str:
    """Remove parenthetical remarks and formulas such as ``atan2(w, u)``, innermost first."""
    while True:
        shorter = re.sub(r"\s*[\w.]*\([^()]*\)", "", text)
        if shorter == text:
            return text
        text = shorter


def shorten(description: str) -> str:
    """The head of a variable description: no remarks in parentheses, no frame, no trailing
    clauses. ``"Flight-path angle relative to the Earth"`` -> ``"Flight-path angle"``."""
    text = _drop_parentheses(description)
    text = re.sub(r",\s*component \d+\s*$", "", text)
    head, colon, tail = text.partition(": ")
    # "Position of the centre of gravity: ECEF for ..." keeps its head; a numbered label
    # ("Load port 2: force in body axes") needs what follows the colon
    text = f"{head}: {tail}" if colon and re.search(r"\d$", head) else head
    text = re.sub(r",?\s+in [\w'-]+ axes\b", "", text)
    text = re.split(r",|;| relative to | on the component\b", text, maxsplit=1)[0]
    return text.strip()


def _axis_name(description: str, index: int) -> str:
    """``"body x"`` for component 1 of a vector in body axes; ``"component 4"`` otherwise."""
    frame = re.search(r"([\w'-]+) axes", description)
    if frame and index <= 3:
        word = frame.group(1)
        axes = FRAME_AXES.get(word)
        return axes[index - 1] if axes else f"{word} {'xyz'[index - 1]}"
    return f"component {index}"


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def name_parts(variable: str, description: str | None) -> tuple[str, str | None]:
    """(quantity, component) of an FMU variable: ``("Euler angles", "pitch angle")`` for
    ``euler[2]``, ``("Aerodynamic force", "body z")`` for ``F[3]`` "..., body axes, component
    3", ``("Geodetic altitude", None)`` for ``alt``."""
    base, index = split_index(variable)
    if index is not None and base in COMPONENT_NAMES and index <= len(COMPONENT_NAMES[base][1]):
        vector, components = COMPONENT_NAMES[base]
        return vector, components[index - 1]
    if not description:
        return variable, None
    component = re.search(r",\s*component (\d+)\s*$", description)
    return (_capital(shorten(description)),
            _axis_name(description, int(component.group(1))) if component else None)


def readable_name(variable: str, description: str | None) -> str:
    """A panel title for an FMU variable, from its description: "Pitch angle",
    "Aerodynamic force, body z", "Geodetic altitude"."""
    head, component = name_parts(variable, description)
    if component is None:
        return head
    base = split_index(variable)[0]
    return _capital(component) if base in COMPONENT_NAMES else f"{head}, {component}"


_SUPERSCRIPT = str.maketrans("23-", "²³⁻")


def unit_text(unit: str) -> str:
    """``"m/s2"`` -> ``"m/s²"``, ``"N.m"`` -> ``"N·m"``, ``"kg/m3"`` -> ``"kg/m³"``."""
    unit = re.sub(r"(?<=[A-Za-z])(-?[23])\b", lambda m: m.group(1).translate(_SUPERSCRIPT), unit)
    return unit.replace(".", "·")


def _display_unit(md, unit: str | None, display: str | None):
    """(name, factor, offset) of the unit to show: the variable's declared display unit, for
    an angle without one the unit's degree display unit, else the unit itself."""
    if not unit:
        return "", 1.0, 0.0
    definition = next((u for u in md.unitDefinitions if u.name == unit), None)
    options = {d.name: d for d in definition.displayUnits} if definition else {}
    if display not in options:
        display = next((n for n in options if n.startswith("deg") and "rad" in unit), None)
    if display is None:
        return unit, 1.0, 0.0
    return display, float(options[display].factor), float(options[display].offset or 0.0)


def describe_variable(column: str, md=None, hold: bool = False) -> Quantity:
    """The Quantity of ``<instance>.<variable>``; ``md`` is the instance's fmpy model
    description (None: the bare column name, no unit)."""
    instance, _, variable = column.partition(".")
    base, index = split_index(variable)
    panel = f"{instance}.{base}"
    v = None if md is None else next((v for v in md.modelVariables if v.name == variable), None)
    if v is None:
        return Quantity(column, variable, hold=hold,
                        panel=panel if index is not None else column, panel_name=base,
                        label=variable)
    unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
    display = v.displayUnit or (v.declaredType.displayUnit if v.declaredType is not None else None)
    shown, factor, offset = _display_unit(md, unit, display)
    head, component = name_parts(variable, v.description)
    # vector components share a panel only when they share a unit
    return Quantity(column, readable_name(variable, v.description), shown, factor, offset, hold,
                    panel=f"{panel}:{shown}" if index is not None else column,
                    panel_name=head, label=component or variable)


# ---------------------------------------------------------------------------------------------
# where the metadata comes from
# ---------------------------------------------------------------------------------------------
def find_scenario(csv_path: Path) -> Path | None:
    """The scenario that wrote ``csv_path``: the summary's ``scenario`` if it names one, else a
    scenario beside the results (or one folder up, or among the shipped scenarios) whose results
    are this file, else one of the same name."""
    csv_path = Path(csv_path).resolve()
    summary = csv_path.with_suffix(".summary.json")
    if summary.is_file():
        try:
            named = json.loads(summary.read_text()).get("scenario")
        except (json.JSONDecodeError, AttributeError):
            named = None
        if named and Path(named).is_file():
            return Path(named)
    from .scenario import ScenarioError, load_scenario
    candidates = [p for d in (csv_path.parent, csv_path.parent.parent, *_scenario_dirs())
                  for p in sorted(d.glob("*.toml"))]
    same_name = None
    for path in dict.fromkeys(candidates):
        try:
            results = load_scenario(path).results
        except (ScenarioError, OSError):
            continue
        if results == csv_path:
            return path
        if same_name is None and path.stem == csv_path.stem:
            same_name = path
    return same_name


@dataclass
class RunInfo:
    """What the scenario and its system say about a results file."""

    title: str  # the scenario's description, else the results' name
    models: dict  # instance -> fmpy ModelDescription
    hold: set  # columns of inputs the scenario holds piecewise constant


def run_info(csv_path: Path, scenario: Path | None) -> RunInfo:
    """The model description of every instance of the scenario's system: the canonical
    ``<Model>.modelDescription.xml`` beside the .ssd (models_xml/), else the FMU's own.
    Instances with neither, or a scenario or system that cannot be read, get bare names."""
    info = RunInfo(Path(csv_path).stem, {}, set())
    if scenario is None:
        return info
    from fmpy import read_model_description

    from . import ssp
    from .scenario import ScenarioError, load_scenario
    try:
        sc = load_scenario(scenario)
        info.title = tomllib.loads(Path(scenario).read_text()).get("description", info.title)
        info.hold = {k for k, table in sc.inputs.items()
                     if table.get("interpolation", "linear") == "hold"}
        system = ssp.read_system(sc.system_path)
    except (ScenarioError, ssp.SspError, OSError):
        return info
    sources = {name: Path(system.path).parent / f"{Path(comp.source).stem}.modelDescription.xml"
               for name, comp in system.components.items()}
    if not all(p.is_file() for p in sources.values()):
        try:
            fmus = ssp.resolve_fmus(system, sc.fmu_dirs + [ssp.default_fmu_dir()])
        except ssp.SspError:
            fmus = {}
        sources = {n: p if p.is_file() else fmus.get(n) for n, p in sources.items()}
    for name, source in sources.items():
        if source is None:
            continue
        try:
            info.models[name] = read_model_description(str(source), validate=False)
        except Exception:  # noqa: BLE001 - an unreadable FMU: that instance gets bare names
            continue
    return info


# ---------------------------------------------------------------------------------------------
# figures
# ---------------------------------------------------------------------------------------------
def plain_numbers(axis) -> None:
    """Tick labels without offset, multiplier or floating-point noise (0.001, not
    0.0010000000000002; 22900, not 1e4 + 2.29)."""
    from matplotlib.ticker import FuncFormatter
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.7g}".replace("-", "\u2212")))


def _panels(quantities: list[Quantity]) -> list[list[Quantity]]:
    """Columns grouped into panels: components of one vector together, at most MAX_LINES to
    a panel, or all in one colour map from MAP_FROM components on."""
    groups: dict[str, list[Quantity]] = {}
    for q in quantities:
        groups.setdefault(q.panel, []).append(q)
    return [chunk for g in groups.values()
            for chunk in ([g] if len(g) >= MAP_FROM else
                          [g[k:k + MAX_LINES] for k in range(0, len(g), MAX_LINES)])]


def _panel_title(panel: list[Quantity]) -> tuple[str, list[str]]:
    """The title of a panel and its legend entries. Components of one vector: the vector's
    name and the components' ("Aerodynamic force"; "body x", "body z"). Variables whose
    names differ in the middle ("Deflection of fin1 about its hinge line", "... fin2 ..."):
    those words in the title and the legend ("Deflection of fin1, fin2 about its hinge line";
    "fin1", "fin2")."""
    if len(panel) == 1:
        return panel[0].name, []
    if len({q.panel_name for q in panel}) == 1 and len({q.label for q in panel}) == len(panel):
        return panel[0].panel_name, [q.label for q in panel]
    words = [q.name.split() for q in panel]
    n = min(len(w) for w in words)
    head = next((k for k in range(n) if len({w[k] for w in words}) > 1), n)
    tail = next((k for k in range(n - head) if len({w[-1 - k] for w in words}) > 1), n - head)
    middles = [" ".join(w[head:len(w) - tail]) for w in words]
    if not all(middles) or len(set(middles)) < len(panel):
        return panel[0].panel_name, [q.column for q in panel]
    # many (a colour map's rows): the shared words only
    middle = ", ".join(middles) if len(panel) <= MAX_LINES else "\u2026"
    parts = words[0][:head] + [middle] + (words[0][-tail:] if tail else [])
    return " ".join(parts).removesuffix(" \u2026"), middles


def _columns_text(panel: list[Quantity]) -> str:
    """The panel's columns, short: ``F[1..3]`` for consecutive components, else listed."""
    variables = [q.column.split(".", 1)[1] for q in panel]
    parts = [split_index(v) for v in variables]
    bases = {b for b, _ in parts}
    indices = [i for _, i in parts]
    if len(panel) > 2 and len(bases) == 1 and None not in indices \
            and indices == list(range(indices[0], indices[0] + len(indices))):
        return f"{bases.pop()}[{indices[0]}..{indices[-1]}]"
    return ", ".join(variables)


#: units shown with an SI prefix when every value is small (4e-05 m reads better as 40 µm)
PREFIXABLE = ("m", "N", "Pa", "J", "W", "s")
_PREFIXES = ((1e-3, "m"), (1e-6, "\u00b5"), (1e-9, "n"))


def si_prefixed(unit: str, peak: float) -> tuple[str, float]:
    """(unit, scale) for values up to ``peak`` in ``unit``: ``("µm", 1e-6)`` for 4e-05 m; the
    unit itself (scale 1) for values of 0.01 and more, or a unit that takes no prefix."""
    first = re.match(r"[A-Za-z]+", unit or "")
    if not first or first.group(0) not in PREFIXABLE or not 0 < peak < 1e-2:
        return unit, 1.0
    scale, prefix = next(((f, p) for f, p in _PREFIXES if peak >= f), _PREFIXES[-1])
    return prefix + unit, scale


def _draw_map(ax, time, data, panel: list[Quantity]) -> None:
    """A long vector (heating stations, modes) as a colour map: component over time."""
    title, _ = _panel_title(panel)
    values = np.array([q.display(data[q.column]) for q in panel])
    index = [split_index(q.column.split(".", 1)[1])[1] for q in panel]
    mesh = ax.pcolormesh(time, index, values, shading="nearest", cmap="viridis")
    ax.set_xlim(time[0], time[-1])  # not half a sample beyond the run at either end
    bar = ax.figure.colorbar(mesh, ax=ax, pad=0.01, aspect=12)
    bar.set_label(f"[{unit_text(panel[0].unit)}]" if panel[0].unit else "", fontsize=8)
    bar.ax.tick_params(labelsize=7)
    plain_numbers(bar.ax.yaxis)
    base = split_index(panel[0].column.split(".", 1)[1])[0]
    ax.set_title(title, loc="left", fontsize=9)
    ax.set_title(_columns_text(panel), loc="right", fontsize=7, color="0.45")
    ax.set_ylabel(f"k of {base}[k]", fontsize=8)
    ax.tick_params(labelsize=8)


def _draw_panel(ax, time, data, panel: list[Quantity]) -> None:
    if len(panel) >= MAP_FROM:
        _draw_map(ax, time, data, panel)
        return
    title, labels = _panel_title(panel)
    values = [q.display(data[q.column]) for q in panel]
    unit, scale = panel[0].unit, 1.0
    if all(q.factor == 1.0 and q.offset == 0.0 for q in panel):
        unit, scale = si_prefixed(unit, max(float(np.nanmax(np.abs(v), initial=0.0))
                                            for v in values))
    for q, y, label in zip(panel, values, labels or [None] * len(panel)):
        ax.plot(time, y / scale, lw=1.2, drawstyle="steps-post" if q.hold else "default",
                label=label)
    ax.set_title(title, loc="left", fontsize=9)
    ax.set_title(_columns_text(panel), loc="right", fontsize=7, color="0.45")
    ax.set_ylabel(f"[{unit_text(unit)}]" if unit else "", fontsize=8)
    plain_numbers(ax.yaxis)
    ax.tick_params(labelsize=8)
    ax.grid(alpha=0.3)
    if len(panel) > 1:
        legend_outside(ax)


def legend_outside(ax, **kwargs) -> None:
    """The legend right of the panel, where it covers no data."""
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, **kwargs)


def _component_figure(plt, title: str, time, data, panels: list[list[Quantity]]):
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 1.2 + 1.7 * len(panels)), sharex=True,
                             squeeze=False, layout="constrained")
    for ax, panel in zip(axes[:, 0], panels):
        _draw_panel(ax, time, data, panel)
    axes[-1, 0].set_xlabel("time [s]")
    plain_numbers(axes[-1, 0].xaxis)
    fig.suptitle(title, fontsize=11)
    return fig


def _windows_figure(plt, title: str, rows: list[dict]):
    """Window size, iterations of the iterated groups (if any) and wall time per window."""
    t = np.array([r["t"] for r in rows], dtype=float)
    # the mean window after halving, to 12 digits: 0.001, not 0.0010000000000000002
    step = np.array([float(f"{r['step'] / max(r.get('windows', 1), 1):.12g}") for r in rows])
    groups = iterated_groups(rows)
    scale, step_unit = (1e3, "ms") if step.max() < 0.1 else (1.0, "s")
    n = 2 + bool(groups)
    fig, axes = plt.subplots(n, 1, figsize=(9, 1.2 + 1.9 * n), sharex=True, layout="constrained")
    ax = axes[0]
    # each window drawn over its own span, the last one included
    ax.step(np.append(t, t[-1] + rows[-1]["step"]),
            np.append(step, step[-1]) * scale, where="post", lw=1.2)
    ax.set_ylim(0, 1.2 * step.max() * scale)
    ax.set_title("Window size (the mean of its parts where a window was halved)", loc="left",
                 fontsize=9)
    ax.set_ylabel(f"[{step_unit}]", fontsize=8)
    rejected = [r["t"] for r in rows if r.get("rejections")]
    if rejected:
        ax.plot(rejected, np.interp(rejected, t, step * scale), "rv", ms=4,
                label="window with rejected steps")
        legend_outside(ax)
    if groups:
        draw_iterations(axes[1], rows)
    draw_wall_times(axes[-1], rows)
    for ax in axes:
        plain_numbers(ax.yaxis)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    plain_numbers(axes[-1].xaxis)
    fig.suptitle(f"{title}: coupling windows", fontsize=11)
    return fig


def read_window_log(path: Path) -> list[dict]:
    """The rows of a window log (RESULTS.log.jsonl, one JSON object per top-level window);
    none when the file is missing."""
    path = Path(path)
    if not path.is_file():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def iterated_groups(rows: list[dict]) -> list[str]:
    """The groups that iterate in any window of the log, sorted by name."""
    return sorted({g for r in rows for g in r.get("iterations", {})})


def _mean_span(rows: list[dict]) -> int:
    """Windows in the running mean drawn over per-window values: about 50 means a run."""
    return max(1, len(rows) // 50)


def _mean_note(span: int) -> list[str]:
    return [f"bold: running mean over {span} windows"] if span > 1 else []


def draw_iterations(ax, rows: list[dict]) -> None:
    """Iterations per window of every iterated group of the log, one line each."""
    t = np.array([r["t"] for r in rows], dtype=float)
    span = _mean_span(rows)
    for g in iterated_groups(rows):
        window_series(ax, t, [r["iterations"].get(g, 0) for r in rows], span, g)
    ax.set_ylim(bottom=0)
    ax.yaxis.get_major_locator().set_params(integer=True)
    notes = "; ".join(["nested groups: summed over the outer iterations"] + _mean_note(span))
    ax.set_title(f"Iterations per window ({notes})", loc="left", fontsize=9)
    legend_outside(ax, title="group", title_fontsize=7)


def draw_wall_times(ax, rows: list[dict]) -> None:
    """The engine's wall time per window, in ms."""
    t = np.array([r["t"] for r in rows], dtype=float)
    span = _mean_span(rows)
    window_series(ax, t, [1e3 * r.get("wall", np.nan) for r in rows], span)
    ax.set_ylim(bottom=0)
    ax.set_title("Wall time per window" + "".join(f" ({n})" for n in _mean_note(span)),
                 loc="left", fontsize=9)
    ax.set_ylabel("[ms]", fontsize=8)


def window_series(ax, t, values, span: int, label: str | None = None) -> None:
    """Per-window values as faint steps, with their running mean over ``span`` windows on
    top (thousands of windows of 3, 4, 3, 4 iterations otherwise read as a solid bar)."""
    values = np.asarray(values, dtype=float)
    if span == 1:
        ax.step(t, values, where="post", lw=1.0, label=label)
        return
    (raw,) = ax.step(t, values, where="post", lw=0.5, alpha=0.3)
    mean = np.convolve(values, np.ones(span) / span, mode="valid")
    ax.plot(t[span - 1:], mean, lw=1.4, color=raw.get_color(), label=label)


def plot_results(csv_path: Path, out_dir: Path | None = None, variables=None,
                 per_figure: int = 6, scenario: Path | None = None) -> list[Path]:
    """One figure per component instance (up to ``per_figure`` panels each, or the chosen
    ``variables``), plus the coupling windows from the log. ``scenario``: the scenario file
    that wrote the results (default: found with :func:`find_scenario`). Returns the files."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fmpy.util import read_csv

    csv_path = Path(csv_path)
    if not csv_path.is_file():
        raise FileNotFoundError(f"{csv_path} does not exist")
    data = read_csv(csv_path)
    names = [n for n in data.dtype.names if n != "time"]
    if variables:
        missing = [v for v in variables if v not in names]
        if missing:
            raise ValueError(f"{csv_path} has no columns {missing}")
        names = list(variables)
    out_dir = Path(out_dir) if out_dir else csv_path.parent
    out_dir.mkdir(parents=True, exist_ok=True)
    info = run_info(csv_path, Path(scenario) if scenario else find_scenario(csv_path))

    by_instance: dict[str, list[Quantity]] = {}
    for column in names:
        instance = column.split(".", 1)[0]
        q = describe_variable(column, info.models.get(instance), column in info.hold)
        by_instance.setdefault(instance, []).append(q)
    files = []
    for instance, quantities in by_instance.items():
        panels = _panels(quantities)
        model = info.models[instance].modelName if instance in info.models else None
        count = -(-len(panels) // per_figure)
        size = -(-len(panels) // count)  # as many panels in each: 8 as 4 + 4, not 6 + 2
        for k in range(count):
            part = f" ({k + 1}/{count})" if count > 1 else ""
            title = f"{info.title}: {instance}{f' ({model})' if model else ''}{part}"
            fig = _component_figure(plt, title, data["time"], data,
                                    panels[k * size:(k + 1) * size])
            suffix = "" if k == 0 else f"_{k + 1}"
            files.append(_save(plt, fig, out_dir / f"{csv_path.stem}_{instance}{suffix}.png"))
    rows = read_window_log(csv_path.with_suffix(".log.jsonl"))
    if rows:
        fig = _windows_figure(plt, info.title, rows)
        files.append(_save(plt, fig, out_dir / f"{csv_path.stem}_windows.png"))
    return files


def _save(plt, fig, path: Path) -> Path:
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
