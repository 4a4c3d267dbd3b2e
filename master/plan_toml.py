"""The TOML form of a coupling plan (a scenario's ``[plan]`` table), one to one with the types of
:mod:`master.plan`::

    [plan]
    root = "aeroelastic"                  # the group the experiment's step runs
    initial = { atol = 1e-8, rtol = 1e-6 }    # Plan(..., initial=Convergence(atol=, rtol=)):
                                          # how far the connections settle at the start time
                                          # (left out: the root's convergence entries)

    [plan.groups.aeroelastic]             # Group("aeroelastic", ...)
    members = ["body", "aero", "interface"]   # a name with a [plan.groups.*] table is a subgroup
    order = "gauss-seidel"                # GaussSeidel(); "jacobi": Jacobi(); { method =
                                          # "gauss-seidel", auto = true }: GaussSeidel(auto=True)
    coupling = "implicit"                 # Implicit(...), the keys below; "explicit": Explicit()
    acceleration = { method = "iqn-ils", reuse = 4 }    # IQNILS(reuse=4); also
                                          # initial_relaxation = 0.5, filter_limit = 1e-2 (the
                                          # QR2 filter's limit, 0: none); "none", "aitken",
                                          # { method = "aitken", initial = 0.5 },
                                          # { method = "constant-relaxation", omega = 0.5 }
    max_iterations = 30
    inputs = "mean"                       # InputTiming.MEAN; "end": InputTiming.END
    end_inputs = []                       # components that take end values all the same
    predictor = "linear"                  # Predictor.LINEAR: the first iterate extrapolated
                                          # from the last two windows; "recurrence": each
                                          # signal's fitted recurrence; "hold" (the default);
                                          # { method = "recurrence", order = 12, history = 60 }:
                                          # Recurrence(12, 60), the fit's lags and points
    iterate_on = "all"                    # IterateOn.ALL; "torn": only the signals a member
                                          # reads before their producer steps (master.tearing)
    [[plan.groups.aeroelastic.convergence]]   # Convergence(signals, atol, rtol), first match wins
    signals = ["struct*.u_*"]             # patterns of component.variable; "*" every signal
    atol = 1e-5
    rtol = 1e-3

    [plan.groups.interface]
    members = ["struct", "struct_fin1"]
    substeps = 1                          # windows per window of the parent
    interpolation = "hold"                # or "linear": how it sees its parent's signals

Keys left out take the Python defaults. Every error names the file, the table and the key.
"""
from __future__ import annotations

import dataclasses
import json
import re

from .plan import (Convergence, Explicit, GaussSeidel, Group, Implicit, Interpolation, Jacobi, Plan,
                   PlanError)
from .plan_coupling import ACCELERATIONS, Recurrence

ORDERS = {"gauss-seidel": GaussSeidel, "jacobi": Jacobi}
COUPLINGS = {"explicit": Explicit, "implicit": Implicit}
GROUP_KEYS = ("members", "order", "coupling", "substeps", "interpolation")
IMPLICIT_KEYS = ("convergence", "acceleration", "max_iterations", "inputs", "end_inputs",
                 "predictor", "iterate_on")
CONVERGENCE_KEYS = ("signals", "atol", "rtol")
PLAN_KEYS = ("root", "groups", "initial")


# ---------------------------------------------------------------- reading
def plan_from_toml(table: dict, source: str = "", components=None) -> Plan:
    """The plan of a scenario's ``[plan]`` table. ``source`` (the file) prefixes every message;
    with ``components`` (the system's component names) every member that is not a group must be
    one of them, and every one of them must be in the plan."""
    return _Reader(table, f"{source}: " if source else "", components).plan()


class _Reader:
    def __init__(self, table, prefix: str, components):
        self.prefix = prefix
        self.components = None if components is None else list(components)
        if not isinstance(table, dict):
            self._fail("[plan]", "", "must be a table")
        unknown = sorted(set(table) - set(PLAN_KEYS))
        if unknown:
            hint = ("; a plan is [plan] root = NAME and one [plan.groups.NAME] table per group"
                    if set(unknown) & set(GROUP_KEYS + IMPLICIT_KEYS) else "")
            self._fail("[plan]", "", f"unknown keys {unknown}; known: {sorted(PLAN_KEYS)}{hint}")
        self.initial = table.get("initial")
        self.groups = table.get("groups")
        if not isinstance(self.groups, dict) or not self.groups or \
                not all(isinstance(g, dict) for g in self.groups.values()):
            self._fail("[plan]", "groups", "needs one or more [plan.groups.NAME] tables")
        self.root = table.get("root")
        if not isinstance(self.root, str) or self.root not in self.groups:
            self._fail("[plan]", "root", f"= {self.root!r} must name one of the group tables "
                       f"{sorted(self.groups)}")
        self.parent: dict[str, str] = {}   # group or component -> the group that lists it

    def _fail(self, table: str, key: str, problem: str):
        raise PlanError(f"{self.prefix}{table}", key, problem)

    def plan(self) -> Plan:
        root = self._group(self.root, ())
        lost = sorted(set(self.groups) - {self.root} - set(self.parent))
        if lost:
            self._fail(f"[plan.groups.{lost[0]}]", "", f"is not in the plan: no group from the "
                       f"root {self.root!r} lists it in its members")
        if self.components is not None:
            missing = [c for c in self.components if c not in self.parent]
            if missing:
                self._fail("[plan]", "", f"components {missing} are not in the coupling plan")
        initial = None
        if self.initial is not None:
            d = self.initial
            if not isinstance(d, dict) or set(d) - {"atol", "rtol"}:
                self._fail("[plan]", "initial",
                           f"= {d!r}: give a table {{ atol = ..., rtol = ... }}")
            try:
                initial = Convergence(**d)
            except PlanError as e:
                raise e.at(f"{self.prefix}[plan]", "initial.") from None
        try:
            return Plan(root, initial)
        except PlanError as e:  # substeps or interpolation of the root
            raise e.at(f"{self.prefix}[plan.groups.{self.root}]") from None

    def _group(self, name: str, above: tuple[str, ...]) -> Group:
        where = f"[plan.groups.{name}]"
        d = self.groups[name]
        unknown = sorted(set(d) - set(GROUP_KEYS + IMPLICIT_KEYS))
        if unknown:
            self._fail(where, "", f"unknown keys {unknown}; known: "
                       f"{sorted(GROUP_KEYS + IMPLICIT_KEYS)}")
        members = d.get("members")
        if not isinstance(members, list) or not members or \
                not all(isinstance(m, str) for m in members):
            self._fail(where, "members", f"= {members!r}: give a list of component and group "
                       "names")
        built = []
        for m in members:
            if m in above + (name,):
                self._fail(where, "members", f"{m!r} makes a cycle: "
                           f"{' -> '.join(above + (name, m))}")
            if m in self.parent:
                self._fail(where, "members", f"{m!r} is already a member of group "
                           f"{self.parent[m]!r}")
            self.parent[m] = name
            if m in self.groups:
                built.append(self._group(m, above + (name,)))
            elif self.components is not None and m not in self.components:
                self._fail(where, "members", f"{m!r} is neither a group ([plan.groups.*]) nor a "
                           f"component of the system ({self.components})")
            else:
                built.append(m)
        coupling = self._choice(where, "coupling", d.get("coupling", "explicit"), COUPLINGS,
                                parameters=False)
        extra = {k: d[k] for k in IMPLICIT_KEYS if k in d}
        if coupling is Explicit:
            if extra:
                self._fail(where, sorted(extra)[0], 'needs coupling = "implicit"')
            coupling = Explicit()
        else:
            coupling = self._implicit(name, where, extra)
        kw = {k: d[k] for k in ("substeps", "interpolation") if k in d}
        if "order" in d:
            kw["order"] = self._choice(where, "order", d["order"], ORDERS)
        try:
            return Group(name, built, coupling=coupling, **kw)
        except PlanError as e:
            raise e.at(f"{self.prefix}{where}") from None

    def _implicit(self, name: str, where: str, d: dict) -> Implicit:
        kw = dict(d)
        if "end_inputs" in kw and not isinstance(kw["end_inputs"], list):
            self._fail(where, "end_inputs", f"= {kw['end_inputs']!r}: give a list of component "
                       "names, e.g. [\"struct\"]")
        if "convergence" in kw:
            entries = kw["convergence"]
            if not isinstance(entries, list) or not entries or \
                    not all(isinstance(c, dict) for c in entries):
                self._fail(where, "convergence", "give one or more "
                           f"[[plan.groups.{name}.convergence]] tables")
            kw["convergence"] = [self._convergence(name, k, c) for k, c in enumerate(entries)]
        if isinstance(kw.get("predictor"), dict):
            kw["predictor"] = self._choice(where, "predictor", kw["predictor"],
                                           {"recurrence": Recurrence})
        if "acceleration" in kw:
            kw["acceleration"] = self._choice(where, "acceleration", kw["acceleration"],
                                              ACCELERATIONS)
        try:
            return Implicit(**kw)
        except PlanError as e:
            raise e.at(f"{self.prefix}{where}") from None

    def _convergence(self, name: str, k: int, d: dict) -> Convergence:
        where = f"[[plan.groups.{name}.convergence]] entry {k + 1}"
        unknown = sorted(set(d) - set(CONVERGENCE_KEYS))
        if unknown:
            self._fail(where, "", f"unknown keys {unknown}; known: {list(CONVERGENCE_KEYS)}")
        if "signals" in d and not isinstance(d["signals"], (str, list)):
            self._fail(where, "signals", f"= {d['signals']!r}: give a pattern or a list of them")
        try:
            return Convergence(**d)
        except PlanError as e:
            raise e.at(f"{self.prefix}{where}") from None

    def _choice(self, where: str, key: str, value, choices: dict, parameters=True):
        """A choice among ``choices`` written as its name or, with parameters, as a table
        ``{ method = NAME, parameter = value, ... }``; the class itself without ``parameters``."""
        names = " or ".join(repr(n) for n in choices)
        if isinstance(value, dict) and parameters:
            params = dict(value)
            method = params.pop("method", None)
        else:
            method, params = value, {}
        if not isinstance(method, str) or method not in choices:
            form = " (a name, or a table { method = NAME, ... })" if parameters else ""
            self._fail(where, key, f"= {value!r}: give {names}{form}")
        cls = choices[method]
        if not parameters:
            return cls
        fields = [f.name for f in dataclasses.fields(cls)]
        unknown = sorted(set(params) - set(fields))
        if unknown:
            self._fail(where, key, f"{method!r} has no parameters {unknown}; "
                       f"its parameters: {fields}")
        required = [f.name for f in dataclasses.fields(cls)
                    if f.default is dataclasses.MISSING and f.name not in params]
        if required:
            self._fail(where, key, f"= {value!r}: {method!r} needs {required}, "
                       f"e.g. {{ method = \"{method}\", {required[0]} = ... }}")
        try:
            return cls(**params)
        except PlanError as e:
            raise e.at(f"{self.prefix}{where}", f"{key}.") from None


# ---------------------------------------------------------------- writing
def plan_to_dict(plan: Plan | Group) -> dict:
    """The ``[plan]`` table of ``plan`` as tomllib would read it (keys at their defaults left
    out); ``plan_from_toml(plan_to_dict(p)) == Plan.of(p)``."""
    plan = Plan.of(plan)
    d = {"root": plan.root.name}
    if plan.initial is not None:
        d["initial"] = {"atol": plan.initial.atol, "rtol": plan.initial.rtol}
    return {**d, "groups": {g.name: _group_dict(g) for g in plan.groups()}}


def _group_dict(g: Group) -> dict:
    d = {"members": [m.name if isinstance(m, Group) else m for m in g.members]}
    if g.order != GaussSeidel():
        d["order"] = _method_value(g.order, ORDERS)
    d["coupling"] = _name_of(type(g.coupling), COUPLINGS)
    if g.substeps != 1:
        d["substeps"] = g.substeps
    if g.interpolation is not Interpolation.HOLD:
        d["interpolation"] = g.interpolation.value
    if isinstance(g.coupling, Implicit):
        c, default = g.coupling, Implicit()
        if c.acceleration != default.acceleration:
            d["acceleration"] = _method_value(c.acceleration, ACCELERATIONS)
        if c.max_iterations != default.max_iterations:
            d["max_iterations"] = c.max_iterations
        if c.inputs is not default.inputs:
            d["inputs"] = c.inputs.value
        if c.end_inputs:
            d["end_inputs"] = list(c.end_inputs)
        if c.predictor is not default.predictor:
            d["predictor"] = ({"method": "recurrence", "order": c.predictor.order,
                               "history": c.predictor.history,
                               **({"refit": c.predictor.refit} if c.predictor.refit != 1 else {})}
                              if isinstance(c.predictor, Recurrence) else c.predictor.value)
        if c.iterate_on is not default.iterate_on:
            d["iterate_on"] = c.iterate_on.value
        d["convergence"] = [{"signals": e.signals[0] if len(e.signals) == 1 else list(e.signals),
                             "atol": e.atol, "rtol": e.rtol} for e in c.convergence]
    return d


def _name_of(cls, choices: dict) -> str:
    return next(n for n, c in choices.items() if c is cls)


def _method_value(obj, choices: dict):
    """The name alone when every parameter is at its default, else the ``method`` table."""
    name = _name_of(type(obj), choices)
    params = {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)
              if f.default is dataclasses.MISSING or getattr(obj, f.name) != f.default}
    return {"method": name, **params} if params else name


def plan_to_toml(plan: Plan | Group) -> str:
    """The ``[plan]`` table of ``plan`` as TOML text (to save a plan built in Python)."""
    d = plan_to_dict(plan)
    out = ["[plan]", f"root = {_value(d['root'])}"]
    if "initial" in d:
        out.append(f"initial = {_value(d['initial'])}")
    for name, g in d["groups"].items():
        out += ["", f"[plan.groups.{_key(name)}]"]
        out += [f"{_key(k)} = {_value(v)}" for k, v in g.items() if k != "convergence"]
        for entry in g.get("convergence", ()):
            out.append(f"[[plan.groups.{_key(name)}.convergence]]")
            out += [f"{k} = {_value(v)}" for k, v in entry.items()]
    return "\n".join(out) + "\n"


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)   # repr round-trips a float exactly, and is valid TOML for finite values
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
