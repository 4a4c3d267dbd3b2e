"""``hsv check``: what is wrong with a system (or a scenario's system, plan and start values)
before anything runs. Every finding names the component and the variable.

Errors (exit status 1):

* the SSD against the SSP schemas, and its connectors and parameter values against the FMUs'
  model descriptions (:func:`ssp.check_against_fmus`);
* a connection whose start is not an output (or a parameter) or whose end is not an input (or a
  parameter), an input fed by two connections;
* a connection between variables of different units with no linear transformation in the SSD
  (with one, the SSD's factor and offset are trusted and the finding is a note);
* an input that nothing drives (no connection, no parameter binding, no scenario input or
  start value) and whose FMU gives no start value, or a start value outside its limits;
* a start value (the SSD's parameter bindings, the scenario's ``[initial]``) outside the limits
  the FMU declares (``min``/``max``: its validity envelope; the ROMs' training ranges are
  declared that way);
* two of our FMUs bundling the same code name with different code (:func:`check_build_ids`:
  they cannot share one process);
* with a plan: an FMU that cannot save and restore its state in an iterated group.

Warnings: unconnected inputs running on their start values, FMUs of different suite versions.
Notes: FMUs that declare end-value inputs (``inputTiming = end``) in an iterated group whose
inputs are window means (our engine hands them end values; another master may not).
"""
from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

from . import ssp
from .plan import Group, Implicit, Plan

SEVERITIES = ("error", "warning", "note")


@dataclass(frozen=True)
class Finding:
    severity: str          # one of SEVERITIES
    where: str             # "component.variable", "component" or the file
    message: str

    def __str__(self) -> str:
        if self.message.startswith(self.where):   # the reader's messages name file and line
            return f"{self.severity:7}  {self.message}"
        return f"{self.severity:7}  {self.where}: {self.message}"


def _unit(var) -> str | None:
    declared = getattr(var, "declaredType", None)
    return getattr(var, "unit", None) or (getattr(declared, "unit", None) if declared else None)


def _limits(var) -> tuple[float | None, float | None]:
    declared = getattr(var, "declaredType", None)

    def one(key):
        value = getattr(var, key, None)
        if value is None and declared is not None:
            value = getattr(declared, key, None)
        return None if value is None else float(value)
    return one("min"), one("max")


def _outside(var, value) -> str | None:
    """Why ``value`` is outside the variable's declared limits, or None."""
    if var.type != "Real" and var.type != "Integer":
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    lo, hi = _limits(var)
    unit = f" {_unit(var)}" if _unit(var) else ""
    if (lo is not None and x < lo) or (hi is not None and x > hi) or x != x:
        return (f"{x!r}{unit} is outside its limits [{'-inf' if lo is None else lo!r}, "
                f"{'inf' if hi is None else hi!r}]{unit}")
    return None


def _split_index(name: str) -> tuple[str, int | None]:
    """``("F2", 3)`` of ``"F2[3]"``; ``(name, None)`` of a scalar."""
    if name.endswith("]") and "[" in name:
        base, _, index = name[:-1].rpartition("[")
        if index.isdigit():
            return base, int(index)
    return name, None


def _ranges(base: str, items: list) -> str:
    """``F2[1:3]`` for the elements 1, 2, 3 of F2 (``F2[1:2,5]`` with gaps), or the name."""
    if len(items) == 1:
        return items[0][1]
    idx = sorted(i for i, _ in items)
    runs, first = [], idx[0]
    for a, b in zip(idx, idx[1:] + [None]):
        if b != a + 1:
            runs.append(f"{first}" if first == a else f"{first}:{a}")
            first = b
    return f"{base}[{','.join(runs)}]"


def _members(g: Group):
    for m in g.members:
        if isinstance(m, Group):
            yield from _members(m)
        else:
            yield m


def _groups(g: Group):
    yield g
    for m in g.members:
        if isinstance(m, Group):
            yield from _groups(m)


def _build_infos(fmus: dict[str, Path]) -> dict:
    from hsv_cosim.fmus.contract import read_build_info
    out = {}
    for name, path in fmus.items():
        with zipfile.ZipFile(path) as z:
            out[name] = read_build_info(z.read("modelDescription.xml"))
    return out


def check(system_path, fmu_dirs=(), plan: Plan | Group | None = None, initial=None,
          driven=()) -> list[Finding]:
    """The findings of the system at ``system_path`` with its FMUs looked up as ``hsv run``
    does; ``plan``, ``initial`` (``{component: {variable: value}}``) and ``driven`` (the
    ``(component, variable)`` pairs a scenario's input schedules drive) come from a scenario."""
    from fmpy import read_model_description
    findings: list[Finding] = []
    where = str(system_path)
    for p in ssp.schema_problems(system_path) if Path(system_path).suffix == ".ssd" else []:
        findings.append(Finding("error", where, p))
    try:
        system = ssp.read_system(system_path)
    except ssp.SspError as e:   # what the reader refuses (it names the element and the line)
        return findings + [Finding("error", where, p) for p in e.problems
                           if Finding("error", where, p) not in findings]
    try:
        fmus = ssp.resolve_fmus(system, fmu_dirs)
    except ssp.SspError as e:
        return findings + [Finding("error", where, p) for p in e.problems]
    from fmpy.model_description import ValidationError
    mds = {}
    for name, path in fmus.items():
        try:
            mds[name] = read_model_description(str(path))
        except ValidationError as e:
            findings += [Finding("error", name, f"{path.name}: invalid model description: {p}")
                         for p in e.problems]
            mds[name] = read_model_description(str(path), validate=False)
    try:
        ssp.check_against_fmus(system, mds)
    except ssp.SspError as e:
        findings += [Finding("error", where, p) for p in e.problems]
    variables = {c: {v.name: v for v in md.modelVariables} for c, md in mds.items()}

    def var(comp, name):
        return variables.get(comp, {}).get(name)

    # connections: causality, fan-in, units
    fed: dict[tuple, list] = {}
    for ln in system.connections:
        src, dst = var(ln.start_element, ln.start_connector), var(ln.end_element, ln.end_connector)
        s_name = f"{ln.start_element}.{ln.start_connector}"
        d_name = f"{ln.end_element}.{ln.end_connector}"
        if src is None or dst is None:
            continue   # reported by check_against_fmus
        if src.causality not in ("output", "parameter", "calculatedParameter"):
            findings.append(Finding("error", s_name, f"starts a connection to {d_name} but has "
                                    f"causality {src.causality!r} (an output is needed)"))
        if dst.causality not in ("input", "parameter"):
            findings.append(Finding("error", d_name, f"ends a connection from {s_name} but has "
                                    f"causality {dst.causality!r} (an input is needed)"))
        fed.setdefault((ln.end_element, ln.end_connector), []).append(s_name)
        su, du = _unit(src), _unit(dst)
        if su and du and su != du:
            if ln.factor != 1.0 or ln.offset != 0.0:
                findings.append(Finding("note", d_name, f"in {du!r} from {s_name} in {su!r}, "
                                        f"converted by the SSD's factor {ln.factor!r} and offset "
                                        f"{ln.offset!r}"))
            else:
                findings.append(Finding("error", d_name, f"is in {du!r} but is fed from {s_name} "
                                        f"in {su!r} with no unit conversion in the SSD"))
    for (comp, name), sources in fed.items():
        if len(sources) > 1:
            findings.append(Finding("error", f"{comp}.{name}", f"is fed by {len(sources)} "
                                    f"connections: {', '.join(sources)}"))

    # start values: the SSD's bindings and the scenario's [initial] against the limits
    starts: dict[tuple, object] = {}
    for comp in system.components.values():
        for name, value in comp.parameters.items():
            starts[(comp.name, name)] = value
    for comp, values in (initial or {}).items():
        for name, value in values.items():
            starts[(comp, name)] = value
    for (comp, name), value in starts.items():
        v = var(comp, name)
        why = None if v is None else _outside(v, value)
        if why:
            findings.append(Finding("error", f"{comp}.{name}", f"start value {why}"))

    # inputs nothing drives (warnings for a vector's elements on one start value in one line)
    driven = set(driven)
    idle: dict[tuple, list] = {}
    for comp, vs in variables.items():
        for name, v in vs.items():
            key = (comp, name)
            if v.causality != "input" or key in fed or key in starts or key in driven:
                continue
            if v.start is None:
                findings.append(Finding("error", f"{comp}.{name}", "is an input that nothing "
                                        "drives and its FMU gives no start value"))
                continue
            why = _outside(v, v.start)
            if why:
                findings.append(Finding("error", f"{comp}.{name}", f"is an input that nothing "
                                        f"drives and its start value {why}"))
            else:
                base, index = _split_index(name)
                idle.setdefault((comp, base, v.start, _unit(v)), []).append((index, name))
    for (comp, base, start, unit), items in idle.items():
        names = _ranges(base, items)
        findings.append(Finding("warning", f"{comp}.{names}", f"{'is' if len(items) == 1 else 'are'}"
                                f" not connected: {'it holds its' if len(items) == 1 else 'each holds its'}"
                                f" start value {start}{f' {unit}' if unit else ''}"))

    # our FMUs' builds in one process
    infos = _build_infos(fmus)
    by_bundle: dict[str, tuple] = {}
    versions: dict[str, list] = {}
    for comp, info in infos.items():
        if info is None:
            continue
        seen = by_bundle.setdefault(info.bundle, (info.code_hash, comp))
        if seen[0] != info.code_hash:
            findings.append(Finding("error", comp, f"bundles its code as {info.bundle} with code "
                                    f"hash {info.code_hash[:12]}, but {seen[1]} bundles different "
                                    f"code under that name ({seen[0][:12]}): they cannot share "
                                    "one process; rebuild them together"))
        versions.setdefault(info.build_id.split("+")[0], []).append(comp)
    if len(versions) > 1:
        findings.append(Finding("warning", where, f"FMUs of different hsv-cosim versions: "
                                f"{versions}"))

    # the plan: rollback in iterated groups, end-value inputs fed window means
    if plan is not None:
        root = plan.root if isinstance(plan, Plan) else plan
        from hsv_cosim.fmus.contract import InputTiming
        for g in _groups(root):
            if not isinstance(g.coupling, Implicit):
                continue
            for m in _members(g):
                md = mds.get(m)
                if md is not None and not md.coSimulation.canGetAndSetFMUstate:
                    findings.append(Finding("error", m, f"is in the iterated group {g.name!r} but "
                                            "its FMU cannot save and restore its state "
                                            "(canGetAndSetFMUstate is false)"))
            mean = g.coupling.inputs is InputTiming.MEAN
            for m in g.members:
                info = infos.get(m) if isinstance(m, str) else None
                if mean and info is not None and info.input_timing is InputTiming.END \
                        and m not in g.coupling.end_inputs:
                    findings.append(Finding("note", m, f"declares end-value inputs but is in "
                                            f"{g.name!r}, whose inputs are window means: hsv's "
                                            "engine hands it end values, another master may "
                                            "not"))
    order = {s: k for k, s in enumerate(SEVERITIES)}
    return sorted(findings, key=lambda f: order[f.severity])


def check_scenario(path, fmu_dirs=()) -> list[Finding]:
    """:func:`check` of a scenario's system with its plan, ``[initial]`` and ``[inputs]``."""
    from .plan_toml import plan_from_toml
    from .scenario import load_scenario
    sc = load_scenario(path, fmu_dirs)
    system = ssp.read_system(sc.system_path)
    plan = (plan_from_toml(sc.plan, sc.path, list(system.components))
            if sc.plan is not None else None)
    initial: dict = {}
    for key, value in sc.initial.items():
        comp, _, name = key.partition(".")
        initial.setdefault(comp, {})[name] = value
    driven = [tuple(key.split(".", 1)) for key in sc.inputs]
    return check(sc.system_path, sc.fmu_dirs, plan, initial, driven)


def report(findings: list[Finding]) -> str:
    counts = {s: sum(f.severity == s for f in findings) for s in SEVERITIES}
    lines = [str(f) for f in findings]
    lines.append(", ".join(f"{n} {s}{'s' if n != 1 else ''}" for s, n in counts.items()))
    return "\n".join(lines)
