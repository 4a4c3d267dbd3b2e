"""The numbers of the one-page run summary and its HTML (:mod:`.summary`).

:func:`run_facts` takes them from the files a run leaves: the window log (windows, retried
windows, iterations per iterated group, the engine's wall time per window), the summary JSON
(the run's wall time, the wall time per FMU, warnings, the error of a failed run) and the
expectations as evaluated on the results. Every number of the HTML table is in a cell whose
``id`` names it (``windows``, ``wall_time``, ``iter-mean-<group>`` ...), for scripts to read.
"""
from __future__ import annotations

import html
import os
from dataclasses import dataclass, field
from pathlib import Path

from .plots import iterated_groups
from .summary_panels import RunRecord


@dataclass
class RunFacts:
    """What the page says about a run, in numbers."""

    start: float
    end: float
    simulated: float                  # s of simulated time this run covered
    wall: float | None                # s, the run's own (summary JSON); None: not known
    windows: int                      # top-level windows in the log
    retried: int                      # of which halved or rejected at least once
    window_wall: float                # s, the engine's wall time summed over the windows
    iterations: dict = field(default_factory=dict)    # group -> (mean, max) per window
    fmu_wall: dict = field(default_factory=dict)      # instance -> s in its FMI calls
    counts: tuple[int, int, int] = (0, 0, 0)          # expectations passed, failed, warned
    warnings: list = field(default_factory=list)
    error: str | None = None

    @property
    def wall_per_simulated(self) -> float | None:
        if self.wall is None or not self.simulated > 0:
            return None
        return self.wall / self.simulated

    def headline(self) -> str:
        """One line under the picture's title."""
        parts = [f"{self.start:.6g} to {self.end:.6g} s simulated"]
        if self.wall is not None:
            rate = self.wall_per_simulated
            parts[0] += f" in {self.wall:.3g} s wall" + (
                f" ({rate:.3g} wall s per simulated s)" if rate is not None else "")
        if self.windows:
            parts.append(f"{self.windows} windows" + (f" ({self.retried} retried)"
                                                      if self.retried else ""))
        parts += [f"{g}: {mean:.3g} iterations per window (max {most})"
                  for g, (mean, most) in self.iterations.items()]
        passed, failed, warned = self.counts
        if sum(self.counts):
            parts.append(f"expectations: {passed} passed, {failed} failed"
                         + (f", {warned} warnings" if warned else ""))
        if self.error:
            parts.append("the run FAILED")
        return "; ".join(parts)


def run_facts(run: RunRecord, outcomes: list) -> RunFacts:
    """The numbers of ``run`` (its log and summary JSON) and of the evaluated expectations."""
    t = run.time
    s = run.summary
    end = float(s.get("time", t[-1]))
    begin = s.get("resumed_at")
    begin = float(t[0]) if begin is None else float(begin)
    iterations = {}
    for g in iterated_groups(run.rows):
        counts = [r["iterations"][g] for r in run.rows if g in r.get("iterations", {})]
        iterations[g] = (sum(counts) / len(counts), max(counts))
    statuses = [o.status for o in outcomes]
    return RunFacts(
        start=float(t[0]), end=end, simulated=end - begin,
        wall=float(s["wall_time"]) if "wall_time" in s else None,
        windows=len(run.rows),
        retried=sum(bool(r.get("rejections")) or r.get("windows", 1) > 1 for r in run.rows),
        window_wall=float(sum(r.get("wall", 0.0) for r in run.rows)),
        iterations=iterations, fmu_wall=dict(s.get("fmu_wall_time") or {}),
        counts=(statuses.count("pass"), statuses.count("FAIL"), statuses.count("WARN")),
        warnings=list(s.get("warnings") or []), error=s.get("error"))


# ---------------------------------------------------------------------------------------------
# HTML
# ---------------------------------------------------------------------------------------------
STYLE = """body { font-family: sans-serif; margin: 1.5em; color: #222; }
img { max-width: 100%; border: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.8em 0 1.5em; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #1a7f37; } .FAIL { color: #c62828; font-weight: bold; } .WARN { color: #b26a00; }
"""


def _e(text) -> str:
    return html.escape(str(text))


def _num(value, digits: int = 6) -> str:
    return "&ndash;" if value is None else f"{value:.{digits}g}"


def _row(name: str, value: str, key: str | None = None, numeric: bool = False) -> str:
    attrs = (f' id="{key}"' if key else "") + (' class="num"' if numeric else "")
    return f"<tr><th>{_e(name)}</th><td{attrs}>{value}</td></tr>"


def _link(path: Path, out_dir: Path) -> str:
    """A link to ``path`` relative to the page, so the folder can be moved as a whole."""
    rel = os.path.relpath(path, out_dir)
    return f'<a href="{_e(Path(rel).as_posix())}">{_e(path)}</a>'


def _run_table(run: RunRecord, facts: RunFacts, scenario: Path | None, sc) -> str:
    desc = f" &mdash; {_e(run.info.title)}" if scenario is not None else ""
    rows = [
        _row("Scenario", (_e(scenario) + desc) if scenario else "not found", "scenario"),
        _row("System", _e(sc.system_path) if sc is not None else "&ndash;", "system"),
        _row("Simulated time [s]", f"{facts.start:.6g} to {facts.end:.6g} "
             f"(<span id=\"simulated\">{facts.simulated:.6g}</span> s)"),
        _row("Wall time [s]", _num(facts.wall, 4), "wall_time", True),
        _row("Wall s per simulated s", _num(facts.wall_per_simulated, 4), "wall_per_simulated",
             True),
        _row("Windows", str(facts.windows), "windows", True),
        _row("Windows retried (halved or rejected)", str(facts.retried), "retried", True),
        _row("Engine wall time in the windows [s]", _num(facts.window_wall, 6), "window_wall",
             True),
    ]
    if facts.error:
        rows.append(_row("Error", f'<span class="FAIL">{_e(facts.error)}</span>', "error"))
    rows += [_row("Warning", _e(w)) for w in facts.warnings]
    return "<table>" + "".join(rows) + "</table>"


def _iterations_table(facts: RunFacts) -> str:
    if not facts.iterations:
        return "<p>No group iterates (an explicit run).</p>"
    body = "".join(f'<tr><td>{_e(g)}</td><td class="num" id="iter-mean-{_e(g)}">{mean:.6g}</td>'
                   f'<td class="num" id="iter-max-{_e(g)}">{most}</td></tr>'
                   for g, (mean, most) in facts.iterations.items())
    return ("<table><tr><th>iterated group</th><th>mean iterations per window</th>"
            "<th>max</th></tr>" + body + "</table><p>A nested group's iterations are summed "
            "over its sub-windows and its parent's iterations within each window.</p>")


def _fmu_table(facts: RunFacts) -> str:
    if not facts.fmu_wall:
        return ""
    body = "".join(f'<tr><td>{_e(n)}</td><td class="num">{w:.3g}</td></tr>' for n, w in
                   sorted(facts.fmu_wall.items(), key=lambda item: -item[1]))
    return ("<h2>Wall time per FMU</h2><table><tr><th>instance</th>"
            "<th>s in its FMI calls</th></tr>" + body + "</table>")


def _expectations_table(outcomes: list, sc) -> str:
    if not outcomes:
        return ("<p>The scenario states no expectations.</p>" if sc is not None else
                "<p>No scenario found: no expectations evaluated.</p>")
    body = "".join(f'<tr class="expectation"><td class="{o.status}">{o.status}</td>'
                   f"<td>{_e(o.expectation.name)}</td><td>{_e(o.detail)}</td>"
                   f"<td>{_e(o.expectation.reason)}</td></tr>" for o in outcomes)
    return ("<table><tr><th>status</th><th>expectation</th><th>found</th><th>reason</th></tr>"
            + body + "</table>")


def _files_list(run: RunRecord, out_dir: Path) -> str:
    csv = run.csv
    items = [("results (CSV)", csv)]
    items += [(what, csv.with_suffix(suffix)) for what, suffix in
              (("window log", ".log.jsonl"), ("run summary (JSON)", ".summary.json"),
               ("expectations (JUnit XML)", ".junit.xml"))
              if csv.with_suffix(suffix).is_file()]
    figures = sorted(p for d in {csv.parent, out_dir} for p in d.glob(f"{csv.stem}_*.png"))
    items += [("figure", p) for p in figures]
    lines = [f"<li>{_e(what)}: {_link(p, out_dir)}</li>" for what, p in items]
    if not figures:
        lines.append(f"<li>the full figures of every recorded variable: <code>hsv plot "
                     f"{_e(csv)}</code></li>")
    return "<ul>" + "".join(lines) + "</ul>"


def page_html(run: RunRecord, facts: RunFacts, outcomes: list, scenario: Path | None, sc,
              png: Path, out_dir: Path) -> str:
    """The HTML page: the picture, then the tables and the files."""
    title = _e(run.info.title)
    passed, failed, warned = facts.counts
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{title}: run summary</title><style>{STYLE}</style></head><body>\n"
            f"<h1>{title}</h1>\n<p>{_e(facts.headline())}</p>\n"
            f'<img src="{_e(png.name)}" alt="summary figures of {title}">\n'
            f"<h2>Run</h2>{_run_table(run, facts, scenario, sc)}\n"
            f"<h2>Iterations per window</h2>{_iterations_table(facts)}\n"
            f'<h2>Expectations: <span id="expect-passed">{passed}</span> passed, '
            f'<span id="expect-failed">{failed}</span> failed, '
            f'<span id="expect-warned">{warned}</span> warnings</h2>'
            f"{_expectations_table(outcomes, sc)}\n"
            f"{_fmu_table(facts)}\n<h2>Files</h2>{_files_list(run, out_dir)}\n"
            "</body></html>\n")
