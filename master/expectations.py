"""What a scenario expects of its run: ``[[expect]]`` tables, evaluated by ``hsv run`` on the
results it wrote, printed as a table and written as a JUnit XML file that CI systems read.

```toml
[[expect]]                       # a variable within bounds over a time interval
variable = "body.alt"
within = [22000.0, 23500.0]      # [lower, upper] in the variable's unit
during = [0.0, 3.0]              # optional: [from, to] s (default: the whole run)
reason = "a glide from 22.9 km loses a few hundred metres in 3 s"

[[expect]]                       # the final value within a tolerance
variable = "body.Mach"
final = 5.96
tolerance = 0.02                 # absolute

[[expect]]                       # a monotonic trend
variable = "body.Mach"
trend = "decreasing"             # or "increasing"; reversals up to `tolerance` are allowed
tolerance = 0.0
during = [0.1, 3.0]

[[expect]]
converged = true                 # every window converged: no window rejected or retried

[[expect]]
wall_time = 600.0                # s: a budget, reported as a warning (machines differ)
```

Every expectation has an optional ``name`` (default: made from what it checks) and ``reason``
(why the physics expects it). An expectation that fails is an error (``hsv run`` exits with
:data:`EXIT_FAILED`), except the wall-time budget, which is a warning. Errors in the tables name
the scenario file, the table's index and the key.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np

EXIT_FAILED = 3   # hsv run: the run completed but an expectation failed

_COMMON = {"name", "reason"}
_KINDS = {
    "within": {"variable", "within", "during"},
    "final": {"variable", "final", "tolerance"},
    "trend": {"variable", "trend", "tolerance", "during"},
    "converged": {"converged"},
    "wall_time": {"wall_time"},
}


class ExpectationError(ValueError):
    """A malformed ``[[expect]]`` table; the message names the file, the table and the key."""


@dataclass(frozen=True)
class Expectation:
    """One ``[[expect]]`` table: ``kind`` is a key of :data:`_KINDS`."""

    kind: str
    name: str
    reason: str = ""
    variable: str | None = None
    bounds: tuple[float, float] | None = None     # within
    during: tuple[float, float] | None = None     # within, trend
    target: float | None = None                   # final
    tolerance: float = 0.0                        # final, trend
    direction: str | None = None                  # trend
    budget: float | None = None                   # wall_time

    @property
    def severity(self) -> str:
        return "warning" if self.kind == "wall_time" else "error"


@dataclass(frozen=True)
class Outcome:
    expectation: Expectation
    passed: bool
    detail: str

    @property
    def status(self) -> str:
        if self.passed:
            return "pass"
        return "WARN" if self.expectation.severity == "warning" else "FAIL"


# ---------------------------------------------------------------------------------------------
# reading
# ---------------------------------------------------------------------------------------------
def _number(where: str, key: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ExpectationError(f"{where} {key} = {value!r}: give a finite number")
    return float(value)


def _pair(where: str, key: str, value) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise ExpectationError(f"{where} {key} = {value!r}: give [lower, upper]")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
               for v in value):
        raise ExpectationError(f"{where} {key} = {value!r}: give a finite number at each end")
    lo, hi = (float(v) for v in value)
    if not hi >= lo:
        raise ExpectationError(f"{where} {key} = {value!r}: the upper end is below the lower")
    return lo, hi


def _variable(where: str, value) -> str:
    comp, dot, var = str(value).partition(".")
    if not isinstance(value, str) or not dot or not comp or not var:
        raise ExpectationError(f"{where} variable = {value!r}: give 'component.variable'")
    return value


def expectation_from_toml(table: dict, source: Path | str, index: int) -> Expectation:
    """One ``[[expect]]`` table (``index`` from 1, as a reader counts them)."""
    where = f"{source}: [[expect]] {index}"
    if not isinstance(table, dict):
        raise ExpectationError(f"{where}: is not a table")
    kinds = [k for k in _KINDS if k in table]
    if len(kinds) != 1:
        raise ExpectationError(f"{where}: give exactly one of {', '.join(_KINDS)} "
                               f"(found {kinds or 'none'})")
    kind = kinds[0]
    unknown = set(table) - _KINDS[kind] - _COMMON
    if unknown:
        raise ExpectationError(f"{where}: unknown keys {sorted(unknown)} for a {kind!r} "
                               f"expectation; known: {sorted(_KINDS[kind] | _COMMON)}")
    kw: dict = {}
    if "variable" in _KINDS[kind]:
        if "variable" not in table:
            raise ExpectationError(f"{where}: a {kind!r} expectation needs 'variable'")
        kw["variable"] = _variable(where, table["variable"])
    if "during" in table:
        kw["during"] = _pair(where, "during", table["during"])
    if "tolerance" in table:
        kw["tolerance"] = _number(where, "tolerance", table["tolerance"])
        if kw["tolerance"] < 0:
            raise ExpectationError(f"{where} tolerance = {table['tolerance']!r}: must not be "
                                   "negative")
    if kind == "within":
        kw["bounds"] = _pair(where, "within", table["within"])
        default = f"{kw['variable']} within [{kw['bounds'][0]:g}, {kw['bounds'][1]:g}]"
    elif kind == "final":
        kw["target"] = _number(where, "final", table["final"])
        default = f"final {kw['variable']} = {kw['target']:g} ± {kw.get('tolerance', 0.0):g}"
    elif kind == "trend":
        if table["trend"] not in ("increasing", "decreasing"):
            raise ExpectationError(f"{where} trend = {table['trend']!r}: give 'increasing' or "
                                   "'decreasing'")
        kw["direction"] = table["trend"]
        default = f"{kw['variable']} {kw['direction']}"
    elif kind == "converged":
        if table["converged"] is not True:
            raise ExpectationError(f"{where} converged = {table['converged']!r}: the only "
                                   "expectation is true (every window converged)")
        default = "every window converged"
    else:
        kw["budget"] = _number(where, "wall_time", table["wall_time"])
        if kw["budget"] <= 0:
            raise ExpectationError(f"{where} wall_time = {table['wall_time']!r}: give seconds > 0")
        default = f"wall time within {kw['budget']:g} s"
    if "during" in kw and kind in ("within", "trend"):
        default += f" during [{kw['during'][0]:g}, {kw['during'][1]:g}] s"
    for key in ("name", "reason"):
        if key in table and not isinstance(table[key], str):
            raise ExpectationError(f"{where} {key} = {table[key]!r}: give a string")
    return Expectation(kind, table.get("name", default), table.get("reason", ""), **kw)


def expectations_from_toml(tables, source: Path | str) -> list[Expectation]:
    """The scenario's ``expect`` array of tables."""
    if not isinstance(tables, list):
        raise ExpectationError(f"{source}: 'expect' must be an array of tables ([[expect]])")
    out = [expectation_from_toml(t, source, k + 1) for k, t in enumerate(tables)]
    names = [e.name for e in out]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ExpectationError(f"{source}: [[expect]] names used twice: {twice}")
    return out


def variables(expectations: list[Expectation]) -> list[str]:
    """The result columns the expectations read, in order, each once."""
    return list(dict.fromkeys(e.variable for e in expectations if e.variable))


# ---------------------------------------------------------------------------------------------
# evaluating
# ---------------------------------------------------------------------------------------------
def _window(t: np.ndarray, during) -> np.ndarray:
    if during is None:
        return np.ones(len(t), bool)
    return (t >= during[0] - 1e-12) & (t <= during[1] + 1e-12)


def _evaluate_series(e: Expectation, t: np.ndarray, y: np.ndarray) -> Outcome:
    sel = _window(t, e.during)
    if not sel.any():
        return Outcome(e, False, f"no recorded time in [{e.during[0]:g}, {e.during[1]:g}] s")
    ts, ys = t[sel], y[sel]
    if not np.all(np.isfinite(ys)):
        k = int(np.flatnonzero(~np.isfinite(ys))[0])
        return Outcome(e, False, f"{ys[k]} at t = {ts[k]:.6g} s")
    if e.kind == "within":
        lo, hi = e.bounds
        bad = (ys < lo) | (ys > hi)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            return Outcome(e, False, f"{ys[k]:.6g} at t = {ts[k]:.6g} s (first of {bad.sum()} "
                                     f"values outside; range {ys.min():.6g} to {ys.max():.6g})")
        return Outcome(e, True, f"range {ys.min():.6g} to {ys.max():.6g}")
    if e.kind == "final":
        err = ys[-1] - e.target
        return Outcome(e, bool(abs(err) <= e.tolerance),
                       f"{ys[-1]:.6g} at t = {ts[-1]:.6g} s (off by {err:+.3g})")
    step = np.diff(ys) * (1.0 if e.direction == "increasing" else -1.0)
    worst = float(step.min()) if step.size else 0.0
    if worst < -e.tolerance:
        k = int(np.argmin(step))
        return Outcome(e, False, f"reverses by {-worst:.3g} between t = {ts[k]:.6g} and "
                                 f"{ts[k + 1]:.6g} s (tolerance {e.tolerance:g})")
    return Outcome(e, True, f"{ys[0]:.6g} to {ys[-1]:.6g}")


def evaluate(expectations: list[Expectation], results: Path, log: Path | None = None,
             summary: dict | None = None) -> list[Outcome]:
    """Each expectation against the results CSV (``hsv run``'s), its window log (JSON lines)
    and the run's summary (for the wall time)."""
    from fmpy.util import read_csv
    data = read_csv(str(results)) if any(e.variable for e in expectations) else None
    out = []
    for e in expectations:
        if e.variable is not None:
            if e.variable not in data.dtype.names:
                out.append(Outcome(e, False, f"{e.variable} is not in {results}"))
                continue
            out.append(_evaluate_series(e, np.asarray(data["time"], float),
                                        np.asarray(data[e.variable], float)))
        elif e.kind == "converged":
            rows = ([json.loads(ln) for ln in Path(log).read_text().splitlines() if ln.strip()]
                    if log is not None and Path(log).is_file() else None)
            if rows is None:
                out.append(Outcome(e, False, f"no window log {log}"))
                continue
            retried = [r for r in rows if r.get("rejections") or r.get("windows", 1) > 1]
            detail = (f"{len(rows)} windows, none retried" if not retried else
                      f"{len(retried)} of {len(rows)} windows retried, the first at t = "
                      f"{retried[0]['t']:.6g} s: {retried[0].get('rejections', [''])[0]}")
            out.append(Outcome(e, not retried, detail))
        else:
            wall = float((summary or {}).get("wall_time", float("nan")))
            out.append(Outcome(e, bool(wall <= e.budget), f"{wall:.3g} s"))
    return out


def failed(outcomes: list[Outcome]) -> list[Outcome]:
    """The outcomes that fail the run (errors, not warnings)."""
    return [o for o in outcomes if not o.passed and o.expectation.severity == "error"]


# ---------------------------------------------------------------------------------------------
# reporting
# ---------------------------------------------------------------------------------------------
def table(outcomes: list[Outcome]) -> str:
    """A plain-text table: status, name, what was found."""
    if not outcomes:
        return ""
    w = max(len(o.expectation.name) for o in outcomes)
    lines = [f"{'':4}  {'expectation':<{w}}  found", f"{'':4}  {'-' * w}  -----"]
    lines += [f"{o.status:4}  {o.expectation.name:<{w}}  {o.detail}" for o in outcomes]
    n_fail, n_warn = len(failed(outcomes)), sum(o.status == "WARN" for o in outcomes)
    lines.append(f"{len(outcomes) - n_fail - n_warn} passed, {n_fail} failed, {n_warn} warnings")
    return "\n".join(lines)


def write_junit(outcomes: list[Outcome], path: Path, suite: str, seconds: float = 0.0) -> Path:
    """A JUnit XML file (the ``testsuites``/``testsuite``/``testcase`` schema that Jenkins,
    GitLab and GitHub reporters read): one test case per expectation, ``failure`` for a failed
    error, ``system-out`` with a warning's text (warnings do not fail the suite)."""
    n_fail = len(failed(outcomes))
    root = ET.Element("testsuites", name="hsv run", tests=str(len(outcomes)),
                      failures=str(n_fail), errors="0", time=f"{seconds:.3f}")
    ts = ET.SubElement(root, "testsuite", name=suite, tests=str(len(outcomes)),
                       failures=str(n_fail), errors="0", skipped="0", time=f"{seconds:.3f}")
    for o in outcomes:
        tc = ET.SubElement(ts, "testcase", classname=suite, name=o.expectation.name, time="0")
        text = o.detail + (f"\nreason: {o.expectation.reason}" if o.expectation.reason else "")
        if o.status == "FAIL":
            f = ET.SubElement(tc, "failure", message=o.detail, type="expectation")
            f.text = text
        elif o.status == "WARN":
            ET.SubElement(tc, "system-out").text = f"warning: {text}"
    ET.indent(root)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
    return path
