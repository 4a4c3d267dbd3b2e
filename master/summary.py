"""``hsv summary``: the one page a user looks at first after ``hsv run``.

:func:`write_summary` writes, beside the results (or into ``out_dir``), ``<stem>.summary.png``:
every panel the results allow (:mod:`.summary_panels`: trajectory, angle of attack and fin
deflections, temperature extremes by component, modal amplitudes, fin-root loads, iterations
per window) under a title line with the run's numbers; and ``<stem>.summary.html``: that picture
and a short table (:mod:`.summary_page`) of the scenario, the system, simulated and wall time,
wall seconds per simulated second, windows, iterations per iterated group, the expectations
with their reasons, and where the full figures and the CSV are.

``hsv run`` writes the page after a scenario whose ``[output]`` table says ``summary = true``.
A results file without a scenario, a window log or temperatures still gives a page: what is
absent is left out.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

from .plots import find_scenario, legend_outside, plain_numbers, read_window_log, run_info
from .summary_page import page_html, run_facts
from .summary_panels import Panel, RunRecord, choose_panels


def _read_json(path: Path) -> dict:
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return {}
    return data if isinstance(data, dict) else {}


def _load_scenario(scenario: Path | None):
    """The scenario object, or None when there is none or it no longer loads."""
    if scenario is None:
        return None
    from .scenario import ScenarioError, load_scenario
    try:
        return load_scenario(scenario)
    except (ScenarioError, OSError):
        return None


def _expectations(sc, csv: Path, summary: dict) -> list:
    """The scenario's expectations evaluated on the results, as ``hsv run`` evaluates them
    (the wall-time budget against the summary's wall time)."""
    if sc is None or not sc.expectations:
        return []
    from .expectations import evaluate
    return evaluate(sc.expectations, csv, csv.with_suffix(".log.jsonl"), summary)


# ---------------------------------------------------------------------------------------------
# the picture
# ---------------------------------------------------------------------------------------------
def _marker(values) -> str | None:
    """A dot for a series of one sample (a run that stopped at once), which a line would hide."""
    return "o" if len(values) == 1 else None


def _draw(ax, panel: Panel, t_range: tuple[float, float]) -> None:
    from matplotlib.ticker import ScalarFormatter
    if panel.draw is not None:
        panel.draw(ax)
    for band in panel.bands:  # as the seed's Figures 6.22, 6.24: two lines of one colour
        color = None
        for values, style in ((band.high, "-"), (band.low, "--")):
            if values is not None:
                (line,) = ax.plot(band.time, values, style, lw=1.2, color=color,
                                  label=band.label if color is None else None,
                                  marker=_marker(values))
                color = line.get_color()
    for c in panel.curves:
        ax.plot(c.time, c.values, "--" if c.dashed else "-", lw=1.2, label=c.label,
                drawstyle="steps-post" if c.hold else "default", marker=_marker(c.values))
    if panel.title:
        ax.set_title(panel.title, loc="left", fontsize=9)
    if panel.unit:
        ax.set_ylabel(f"[{panel.unit}]", fontsize=8)
    if (panel.bands or any(c.label for c in panel.curves)) and ax.get_legend() is None:
        legend_outside(ax)
    if t_range[1] > t_range[0]:
        ax.set_xlim(*t_range)
    plain_numbers(ax.xaxis)
    # as many digits as the ticks need (22900.05 m, not 22900 five times), no offset
    ax.yaxis.set_major_formatter(ScalarFormatter(useOffset=False))
    ax.tick_params(labelsize=8)
    ax.grid(alpha=0.3)
    ax.set_xlabel("time [s]", fontsize=8)


def _figure(run: RunRecord, panels: list[Panel], title: str, facts: str):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = max(len(panels), 1)
    cols = 3 if n >= 5 else min(n, 2)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.4 * cols, 1.0 + 3.0 * rows), squeeze=False,
                             layout="constrained")
    t = run.time
    for ax, panel in zip(axes.flat, panels):
        _draw(ax, panel, (float(t[0]), float(t[-1])))
    for ax in list(axes.flat)[len(panels):]:
        ax.set_axis_off()
    if not panels:
        axes[0, 0].text(0.5, 0.5, "the results hold none of the quantities this page shows",
                        ha="center", va="center", fontsize=10)
    fig.suptitle(f"{title}\n{facts}", fontsize=11)
    return plt, fig


# ---------------------------------------------------------------------------------------------
# the page
# ---------------------------------------------------------------------------------------------
def write_summary(results_csv: Path, out_dir: Path | None = None,
                  scenario: Path | None = None) -> Path:
    """Write ``<stem>.summary.png`` and ``<stem>.summary.html`` for the results CSV of a run
    (its window log and summary JSON read from beside it when there) into ``out_dir`` (default:
    beside the results); ``scenario``: the scenario that wrote them (default: found with
    :func:`.plots.find_scenario`). Returns the HTML page."""
    from fmpy.util import read_csv

    from .cli import check_results_csv
    csv = Path(results_csv)
    check_results_csv(csv)
    out_dir = Path(out_dir) if out_dir else csv.parent
    out_dir.mkdir(parents=True, exist_ok=True)
    scenario = Path(scenario) if scenario else find_scenario(csv)
    sc = _load_scenario(scenario)
    summary = _read_json(csv.with_suffix(".summary.json"))
    run = RunRecord(csv, read_csv(str(csv)), run_info(csv, scenario),
                    read_window_log(csv.with_suffix(".log.jsonl")), summary,
                    dict(sc.inputs) if sc is not None else {})
    outcomes = _expectations(sc, csv, summary)
    facts = run_facts(run, outcomes)
    plt, fig = _figure(run, choose_panels(run), run.info.title, facts.headline())
    png = out_dir / f"{csv.stem}.summary.png"
    fig.savefig(png, dpi=100)
    plt.close(fig)
    html = out_dir / f"{csv.stem}.summary.html"
    html.write_text(page_html(run, facts, outcomes, scenario, sc, png, out_dir),
                    encoding="utf-8")
    return html


# ---------------------------------------------------------------------------------------------
# the command
# ---------------------------------------------------------------------------------------------
def _cmd_summary(args) -> int:
    page = write_summary(Path(args.results), Path(args.out) if args.out else None,
                         Path(args.scenario) if args.scenario else None)
    print(f"summary {page}\npicture {page.with_suffix('.png')}")
    return 0


def register(sub) -> None:
    """Add ``hsv summary RESULTS.csv [--out DIR] [--scenario TOML]``."""
    s = sub.add_parser("summary", help="the one-page summary of a run (PNG and HTML): "
                                       "trajectory, angle of attack, temperatures, modes, "
                                       "loads, iterations, expectations")
    s.add_argument("results", metavar="RESULTS.csv")
    s.add_argument("--out", default=None, help="folder for the page (default: beside it)")
    s.add_argument("--scenario", default=None,
                   help="the scenario that wrote the results (default: found from the summary "
                        "JSON beside them, or a scenario whose results they are)")
    s.set_defaults(func=_cmd_summary)

