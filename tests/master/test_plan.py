"""The typed coupling plan: what it refuses (in Python and in TOML, naming the file, the table and
the key), its TOML round trip, the shipped scenarios' plans, and that the engine only reads it
(a plan runs twice and in two engines alike; auto order leaves it as it was; per-signal-set
convergence measures are the ones the iteration uses)."""
from __future__ import annotations

import copy
import tomllib
from importlib.resources import files

import numpy as np
import pytest

from hsv_cosim.master.plan import (IQNILS, Aitken, ConstantRelaxation, Convergence, Explicit,
                                   GaussSeidel, Group, Implicit, InputTiming, Interpolation, Jacobi,
                                   NoAcceleration, Plan, PlanError)
from hsv_cosim.master.observers import Observer
from hsv_cosim.master.plan_coupling import IterateOn, Predictor, Recurrence
from hsv_cosim.master.plan_toml import plan_from_toml, plan_to_dict, plan_to_toml
from tests.master.test_coupling import STRONG, WEAK, final_state, simulation

SCENARIOS = files("hsv_cosim.models_xml") / "scenarios"


# ---------------------------------------------------------------- refused in Python
@pytest.mark.parametrize("make, match", [
    (lambda: Group("g", []), r"group 'g': members = \[\]"),
    (lambda: Group("g", ["a", "a"]), r"group 'g': members name \['a'\] more than once"),
    (lambda: Group("g", ["a"], order="jacobi"), r"group 'g': order = 'jacobi': give GaussSeidel"),
    (lambda: Group("g", ["a"], coupling="implicit"), r"group 'g': coupling = 'implicit'"),
    (lambda: Group("g", ["a"], substeps=0), r"group 'g': substeps = 0 must be a positive"),
    (lambda: Group("g", ["a"], substeps=1.5), r"group 'g': substeps = 1.5"),
    (lambda: Group("g", ["a"], interpolation="cubic"), r"group 'g': interpolation = 'cubic'"),
    (lambda: Group("g", ["a"], coupling=Implicit(end_inputs=["b"])),
     r"group 'g': end_inputs names \['b'\], not components below"),
    (lambda: GaussSeidel(auto="yes"), r"GaussSeidel: auto = 'yes' must be a boolean"),
    (lambda: Implicit(max_iterations=0), r"Implicit: max_iterations = 0 must be an integer >= 1"),
    (lambda: Implicit(acceleration="iqn-ils"), r"Implicit: acceleration = 'iqn-ils': give"),
    (lambda: Implicit(inputs="start"), r"Implicit: inputs = 'start': give 'mean' or 'end'"),
    (lambda: Implicit(predictor="quadratic"),
     r"Implicit: predictor = 'quadratic': give 'hold' or 'linear' or 'recurrence'"),
    (lambda: Implicit(convergence=[]), r"Implicit: convergence = \[\]"),
    (lambda: Implicit(convergence=[Convergence(), Convergence("m1.x")]),
     r"Implicit: convergence entry 1 matches every signal .* put the catch-all last"),
    (lambda: Implicit(inputs=InputTiming.END, end_inputs=["a"]),
     r"Implicit: end_inputs = \['a'\]: every member takes end values already"),
    (lambda: Convergence(atol=0.0), r"Convergence: atol = 0.0 must be > 0"),
    (lambda: Convergence(rtol=-1e-3), r"Convergence: rtol = -0.001 must be >= 0"),
    (lambda: Convergence(atol=float("nan")), r"Convergence: atol = nan: give a finite number"),
    (lambda: Convergence(signals=[]), r"Convergence: signals = \[\]"),
    (lambda: ConstantRelaxation(1.5), r"ConstantRelaxation: omega = 1.5 must be in \(0, 1\]"),
    (lambda: Aitken(initial=0.0), r"Aitken: initial = 0.0 must be in \(0, 1\]"),
    (lambda: IQNILS(reuse=-1), r"IQNILS: reuse = -1 must be an integer >= 0"),
    (lambda: IQNILS(initial_relaxation=2), r"IQNILS: initial_relaxation = 2 must be in"),
    (lambda: Plan(Group("r", ["a"], substeps=2)),
     r"group 'r' \(the root\): substeps = 2: the root runs at the top-level window"),
    (lambda: Plan(Group("r", ["a"], interpolation=Interpolation.LINEAR)),
     r"group 'r' \(the root\): interpolation = 'linear'.*the root has no parent"),
    (lambda: Plan(Group("r", ["a", Group("s", ["a"])])),
     r"plan 'r': members components \['a'\] appear more than once"),
    (lambda: Plan(Group("r", [Group("s", ["a"]), Group("t", [Group("s", ["b"])])])),
     r"plan 'r': members groups \['s'\] appear more than once"),
    (lambda: Plan(Group("r", ["s", Group("t", [Group("s", ["b"])])])),
     r"plan 'r': members \['s'\] name both a group and a component"),
])
def test_python_plan_refuses_what_it_cannot_run(make, match):
    with pytest.raises(PlanError, match=match):
        make()


def test_a_plan_is_frozen():
    g = Group("g", ["a", "b"])
    with pytest.raises(AttributeError):
        g.members = ("b", "a")
    assert isinstance(g.members, tuple)


# ---------------------------------------------------------------- refused in TOML
BASE = '''[plan]
root = "r"
[plan.groups.r]
members = ["m1", "s"]
[plan.groups.s]
members = ["m2"]
'''


@pytest.mark.parametrize("toml, match", [
    (BASE + 'acceleration = "iqn-ils"\n',
     r'\[plan.groups.s\] acceleration needs coupling = "implicit"'),
    (BASE + 'coupling = "explicit"\nmax_iterations = 3\n',
     r'\[plan.groups.s\] max_iterations needs coupling = "implicit"'),
    (BASE + '[[plan.groups.s.convergence]]\natol = 1e-3\n',
     r'\[plan.groups.s\] convergence needs coupling = "implicit"'),
    (BASE + 'coupling = "implicitt"\n',
     r"\[plan.groups.s\] coupling = 'implicitt': give 'explicit' or 'implicit'"),
    (BASE + 'coupling = "implicit"\nacceleration = "typo"\n',
     r"\[plan.groups.s\] acceleration = 'typo': give 'none' or 'constant-relaxation' or "
     r"'aitken' or 'iqn-ils'"),
    (BASE + 'coupling = "implicit"\nacceleration = { method = "iqn-ils", reus = 3 }\n',
     r"\[plan.groups.s\] acceleration 'iqn-ils' has no parameters \['reus'\]"),
    (BASE + 'coupling = "implicit"\nacceleration = { method = "iqn-ils", reuse = -3 }\n',
     r"\[plan.groups.s\] acceleration.reuse = -3 must be an integer >= 0"),
    (BASE + 'coupling = "implicit"\nacceleration = "constant-relaxation"\n',
     r"\[plan.groups.s\] acceleration = 'constant-relaxation': 'constant-relaxation' needs "
     r"\['omega'\]"),
    (BASE + 'coupling = "implicit"\ninputs = "start"\n',
     r"\[plan.groups.s\] inputs = 'start': give 'mean' or 'end'"),
    (BASE + 'coupling = "implicit"\npredictor = "cubic"\n',
     r"\[plan.groups.s\] predictor = 'cubic': give 'hold' or 'linear' or 'recurrence'"),
    (BASE + 'predictor = "linear"\n', r'\[plan.groups.s\] predictor needs coupling = "implicit"'),
    (BASE + 'coupling = "implicit"\nend_inputs = "m2"\n',
     r"\[plan.groups.s\] end_inputs = 'm2': give a list of component names"),
    (BASE + 'coupling = "implicit"\ninputs = "end"\nend_inputs = ["m2"]\n',
     r"\[plan.groups.s\] end_inputs = \['m2'\]: every member takes end values already"),
    (BASE + 'coupling = "implicit"\nend_inputs = ["m1"]\n',
     r"\[plan.groups.s\] end_inputs names \['m1'\], not components below"),
    (BASE + 'coupling = "implicit"\nmax_iterations = 0\n',
     r"\[plan.groups.s\] max_iterations = 0 must be an integer >= 1"),
    (BASE + 'coupling = "implicit"\n[[plan.groups.s.convergence]]\natol = -1\n',
     r"\[\[plan.groups.s.convergence\]\] entry 1: atol = -1 must be > 0"),
    (BASE + 'coupling = "implicit"\n[[plan.groups.s.convergence]]\natl = 1\n',
     r"\[\[plan.groups.s.convergence\]\] entry 1: unknown keys \['atl'\]"),
    (BASE + 'coupling = "implicit"\nconvergence = { atol = 1e-3 }\n',
     r"\[plan.groups.s\] convergence give one or more \[\[plan.groups.s.convergence\]\] tables"),
    (BASE + 'coupling = "implicit"\n[[plan.groups.s.convergence]]\n[[plan.groups.s.convergence]]\n'
            'signals = "m2.F"\n',
     r"\[plan.groups.s\] convergence entry 1 matches every signal"),
    (BASE + 'order = "random"\n', r"\[plan.groups.s\] order = 'random': give 'gauss-seidel' or "
                                  r"'jacobi'"),
    (BASE + 'order = { method = "jacobi", auto = true }\n',
     r"\[plan.groups.s\] order 'jacobi' has no parameters \['auto'\]"),
    (BASE + 'order = { method = "gauss-seidel", auto = 1 }\n',
     r"\[plan.groups.s\] order.auto = 1 must be a boolean"),
    (BASE + 'interpolation = "cubic"\n', r"\[plan.groups.s\] interpolation = 'cubic'"),
    (BASE + 'substeps = 0\n', r"\[plan.groups.s\] substeps = 0 must be a positive integer"),
    (BASE + 'speed = 3\n', r"\[plan.groups.s\] unknown keys \['speed'\]; known: "),
    (BASE.replace('[plan.groups.r]', '[plan.groups.r]\nsubsteps = 2'),
     r"\[plan.groups.r\] substeps = 2: the root runs at the top-level window"),
    (BASE.replace('[plan.groups.r]', '[plan.groups.r]\ninterpolation = "linear"'),
     r"\[plan.groups.r\] interpolation = 'linear'.*the root has no parent"),
    (BASE.replace('members = ["m2"]', 'members = ["m2", "r"]'),
     r"\[plan.groups.s\] members 'r' makes a cycle: r -> s -> r"),
    (BASE.replace('members = ["m2"]', 'members = ["m2", "s"]'),
     r"\[plan.groups.s\] members 's' makes a cycle: r -> s -> s"),
    (BASE.replace('members = ["m2"]', 'members = ["m1", "m2"]'),
     r"\[plan.groups.s\] members 'm1' is already a member of group 'r'"),
    (BASE.replace('members = ["m2"]', 'members = ["m3"]'),
     r"\[plan.groups.s\] members 'm3' is neither a group \(\[plan.groups.\*\]\) nor a component"),
    (BASE.replace('members = ["m1", "s"]', 'members = ["m1", "m2"]'),
     r"\[plan.groups.s\] is not in the plan: no group from the root 'r' lists it"),
    (BASE.replace('members = ["m2"]', 'members = "m2"'),
     r"\[plan.groups.s\] members = 'm2': give a list"),
    (BASE.replace('root = "r"', 'root = "q"'),
     r"\[plan\] root = 'q' must name one of the group tables \['r', 's'\]"),
    (BASE.replace('root = "r"\n', ''), r"\[plan\] root = None must name one of the group"),
    (BASE.replace('root = "r"', 'root = "r"\ninitial = { atol = -1 }'),
     r"\[plan\] initial.atol = -1 must be > 0"),
    ('[plan]\nroot = "r"\n', r"\[plan\] groups needs one or more \[plan.groups.NAME\] tables"),
    (BASE.replace('root = "r"', 'root = "r"\ninitial = { atol = 1e-3, signals = "m1.*" }'),
     r"\[plan\] initial = .*: give a table \{ atol = \.\.\., rtol = \.\.\. \}"),
    ('[plan]\nmembers = ["m1", "m2"]\niterate = true\n',
     r"\[plan\] unknown keys \['iterate', 'members'\]; known: \['groups', 'initial', 'root'\]; "
     r"a plan is \[plan\] root = NAME and one \[plan.groups.NAME\] table per group"),
])
def test_toml_plan_refuses_naming_file_table_and_key(toml, match):
    with pytest.raises(PlanError, match=r"^s\.toml: " + match):
        plan_from_toml(tomllib.loads(toml)["plan"], "s.toml", components=["m1", "m2"])


def test_toml_plan_must_hold_every_component_of_the_system():
    with pytest.raises(PlanError, match=r"s.toml: \[plan\] components \['m3'\] are not in the "
                                        r"coupling plan"):
        plan_from_toml(tomllib.loads(BASE)["plan"], "s.toml", components=["m1", "m2", "m3"])


# ---------------------------------------------------------------- one to one
def _big_plan() -> Plan:
    """Every type and every non-default value the TOML form has."""
    fast = Group("fast", ["m2", "lag"], order=Jacobi(), substeps=4,
                 interpolation=Interpolation.LINEAR,
                 coupling=Implicit(acceleration=Aitken(initial=0.3), inputs=InputTiming.END,
                                   predictor=Predictor.LINEAR))
    inner = Group("inner", ["gain"], coupling=Implicit(acceleration=ConstantRelaxation(0.7),
                                                       end_inputs=["gain"], max_iterations=7,
                                                       predictor=Predictor.RECURRENCE))
    return Plan(Group("top level", ["m1", fast, inner, "w"], order=GaussSeidel(auto=True),
                      coupling=Implicit(convergence=[Convergence(["m1.x", "m?.v"], 1e-7, 0.0),
                                                     Convergence("*", atol=1e-5, rtol=1e-3)],
                                        acceleration=IQNILS(reuse=4, initial_relaxation=0.25),
                                        max_iterations=30)))


def test_toml_round_trip():
    plan = _big_plan()
    text = plan_to_toml(plan)
    assert plan_from_toml(tomllib.loads(text)["plan"]) == plan
    assert plan_from_toml(plan_to_dict(plan)) == plan
    explicit = Plan(Group("root", ["a", Group("b", ["c"], substeps=3)]))
    assert plan_from_toml(tomllib.loads(plan_to_toml(explicit))["plan"]) == explicit
    assert plan_to_dict(explicit) == {"root": "root", "groups": {
        "root": {"members": ["a", "b"], "coupling": "explicit"},
        "b": {"members": ["c"], "coupling": "explicit", "substeps": 3}}}


def test_shipped_scenarios_plans():
    """The two shipped scenarios' plans, as the Python types (the numbers they ran with before
    the typed plan: one catch-all convergence entry per group)."""
    def plan_of(name):
        data = tomllib.loads((SCENARIOS / name).read_text())
        return plan_from_toml(data["plan"], name)

    assert plan_of("ic3x_rigid_glide.toml") == Plan(
        Group("root", ["body", "aero"], order=GaussSeidel(auto=True)))
    structures = ["struct", "struct_fin1", "struct_fin2", "struct_fin3", "struct_fin4"]
    # issue 13: recurrences of 12 lags over 48 windows and 24 over 72, both groups on their
    # torn signals, the body after the interface loop, each fitted every second window
    recurrence = Recurrence(order=12, history=48, refit=2)
    interface = Group("interface", structures, coupling=Implicit(
        convergence=[Convergence("*", atol=1e-5, rtol=1e-4)], acceleration=IQNILS(reuse=4),
        max_iterations=30, inputs=InputTiming.END, predictor=Recurrence(order=24, history=72, refit=2),
        iterate_on=IterateOn.TORN))
    assert plan_of("ic3x_aeroelastic_doublet.toml") == Plan(Group(
        "aeroelastic", ["aero", "aero_fins", interface, "body"],
        coupling=Implicit(convergence=[Convergence("*", atol=1e-5, rtol=1e-3)],
                          acceleration=IQNILS(reuse=4), max_iterations=30,
                          end_inputs=["aero", "aero_fins"],
                          predictor=recurrence, iterate_on=IterateOn.TORN)))


# ---------------------------------------------------------------- the engine only reads it
def _run(test_fmus, plan, p=WEAK, T=1.0):
    with simulation(test_fmus, p, 0.05, T, plan=plan) as sim:
        sim.initialize()
        summary = sim.run()
        return final_state(sim), summary, sim.engine


def test_one_plan_runs_twice_and_in_two_engines_alike(test_fmus):
    """The same plan object (auto order, implicit with IQN-ILS history) run one after the other
    and by two engines side by side: bit-identical results, and the plan unchanged."""
    plan = Plan(Group("root", ["m2", "m1"], order=GaussSeidel(auto=True), coupling=Implicit(
        convergence=[Convergence(atol=1e-10, rtol=1e-10)], acceleration=IQNILS(reuse=2),
        max_iterations=100)))
    before = copy.deepcopy(plan)
    x1, s1, engine = _run(test_fmus, plan)
    x2, s2, _ = _run(test_fmus, plan)
    assert (x1 == x2).all() and s1["mean_iterations"] == s2["mean_iterations"]
    assert plan == before and plan.root.members == ("m2", "m1")
    assert engine.members["root"] == ("m1", "m2")   # the engine's own order
    # two engines over the one plan, stepped alternately
    sims = [simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan) for _ in range(2)]
    try:
        for sim in sims:
            sim.initialize()
        t = 0.0
        for _ in range(20):
            for sim in sims:
                sim.engine.step(t, 0.05, 0.05)
            t += 0.05
        a, b = (final_state(sim) for sim in sims)
    finally:
        for sim in sims:
            sim.close()
    assert (a == b).all()
    assert plan == before


def test_per_signal_set_convergence_is_the_one_used(test_fmus):
    """The strongly coupled oscillator iterated to 1e-10 on every signal, then with m2's force
    measured loosely (1e-2) and the rest as before: fewer iterations per window, and the
    scaled residual the engine reports stays within each signal's own tolerance."""
    def mean_iterations(convergence):
        plan = Group("root", ["m1", "m2"], coupling=Implicit(convergence=convergence,
                                                             max_iterations=200))
        residuals = []

        class Residuals(Observer):
            def window_done(self, sim, t, stats):
                residuals.extend(s.residual["root"] for s in stats)
        with simulation(test_fmus, STRONG, 0.05, 1.0, plan=plan) as sim:
            sim.add_observer(Residuals())
            window = sim.engine.windows["root"]
            names = [".".join(sim.engine.signals[k]) for k in window.C]
            for name, atol, rtol in zip(names, window.atol, window.rtol):  # each its own entry
                entry = next(c for c in convergence if c.matches(name))
                assert (atol, rtol) == (entry.atol, entry.rtol), name
            sim.initialize()
            summary = sim.run()
        # the largest final change of every window, in units of each signal's own tolerance
        assert len(residuals) == 20 and max(residuals) <= 1.0
        return summary["mean_iterations"]["root"]

    tight = mean_iterations([Convergence("*", atol=1e-10, rtol=1e-10)])
    loose_force = mean_iterations([Convergence("m2.F", atol=1e-2, rtol=1e-2),
                                   Convergence("*", atol=1e-10, rtol=1e-10)])
    loose_motion = mean_iterations([Convergence(["m1.x", "m1.v"], atol=1e-2, rtol=1e-2),
                                    Convergence("*", atol=1e-10, rtol=1e-10)])
    print(f"\nmean iterations: all 1e-10 {tight}, force 1e-2 {loose_force}, "
          f"motion 1e-2 {loose_motion}")
    assert loose_force < tight and loose_motion < tight


@pytest.mark.parametrize("convergence, match", [
    ([Convergence("m1.*", atol=1e-8, rtol=1e-8)],
     r"group 'root': convergence has no entry for the coupling signals \['m2.F'\]"),
    ([Convergence("m3.*"), Convergence("*")],
     r"group 'root': convergence entry 1 \(signals \['m3.\*'\]\) matches none of the group's "
     r"coupling signals"),
    # hidden by an earlier entry: it would never be used (m1.x measured to 1e-3, not 1e-12)
    ([Convergence("m?.*", 1e-3), Convergence("m1.x", 1e-12)],
     r"group 'root': convergence entry 2 \(signals \['m1.x'\]\) is never used: entry 1 "
     r"\(signals \['m\?.\*'\]\) comes first and measures every signal it matches "
     r"\(\['m1.x'\]\); put the narrower entry first"),
    ([Convergence("m1.x"), Convergence("m2.*"), Convergence(["m1.x", "m2.F"]), Convergence("*")],
     r"entry 3 \(signals \['m1.x', 'm2.F'\]\) is never used: entry 1 \(signals \['m1.x'\]\) "
     r"and entry 2 \(signals \['m2.\*'\]\) come first and measure every signal"),
])
def test_convergence_entries_must_fit_the_coupling_signals(test_fmus, convergence, match):
    plan = Group("root", ["m1", "m2"], coupling=Implicit(convergence=convergence))
    with pytest.raises(PlanError, match=match) as e:
        simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan)
    assert (e.value.where, e.value.key, e.value.group) == ("group 'root'", "convergence", "root")


def test_a_narrower_entry_before_a_broader_one_is_used(test_fmus):
    plan = Group("root", ["m1", "m2"], coupling=Implicit(
        convergence=[Convergence("m1.x", 1e-12), Convergence("m?.*", 1e-3)]))
    with simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan) as sim:
        window = sim.engine.windows["root"]
        atol = dict(zip([".".join(sim.engine.signals[k]) for k in window.C], window.atol))
    assert atol.pop("m1.x") == 1e-12 and set(atol.values()) == {1e-3}


def test_patterns_take_brackets_literally():
    c = Convergence(["struct.eta[1]", "aero_fin?.F_*"])
    assert c.matches("struct.eta[1]") and not c.matches("struct.eta1")
    assert c.matches("aero_fin3.F_root[2]") and not c.matches("aero_fin12.F_root[2]")
    assert Convergence().matches("anything.at[all]")


def test_engine_accepts_a_plan_or_its_root_group(test_fmus):
    group = Group("root", ["m1", "m2"], order=Jacobi())
    a = _run(test_fmus, group)[0]
    b = _run(test_fmus, Plan(group))[0]
    assert (a == b).all()


def test_explicit_is_the_default_coupling():
    g = Group("g", ["a"])
    assert g.coupling == Explicit() and not g.iterated and g.order == GaussSeidel()
    assert Implicit().acceleration == NoAcceleration()
    assert Implicit().convergence == (Convergence("*", atol=1e-8, rtol=1e-6),)



def test_one_accelerator_registry():
    from hsv_cosim.master import plan_coupling, plan_toml
    assert plan_toml.ACCELERATIONS is plan_coupling.ACCELERATIONS
    with pytest.raises(PlanError, match=r"give NoAcceleration\(\), ConstantRelaxation\(omega\), "
                                        r"Aitken\(initial\) or "
                                        r"IQNILS\(reuse, initial_relaxation, filter_limit\)"):
        Implicit(acceleration="iqn-ils")


def test_initial_settling_follows_the_engines_order(test_fmus):
    """The start-time iteration passes the connections through the members in the order the
    windows use (the auto Gauss-Seidel order, m1 before m2), not the order the plan lists."""
    plan = Plan(Group("root", ["m2", "m1"], order=GaussSeidel(auto=True)))
    with simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan) as sim:
        seen = []
        set_inputs = sim.engine._set_inputs
        sim.engine._set_inputs = lambda name, *a, **kw: (seen.append(name),
                                                         set_inputs(name, *a, **kw))
        sim.initialize()
    assert sim.engine.members["root"] == ("m1", "m2")
    assert seen[:2] == ["m1", "m2"] and seen[:len(seen) // 2 * 2] == ["m1", "m2"] * (len(seen) // 2)


def test_initial_settling_tolerance_is_part_of_the_plan(test_fmus):
    explicit = Group("root", ["m1", "m2"])
    with simulation(test_fmus, WEAK, 0.05, 1.0, plan=explicit) as sim:  # the defaults
        assert set(sim.engine._init_atol) == {1e-8} and set(sim.engine._init_rtol) == {1e-6}
    plan = Plan(explicit, initial=Convergence(atol=1e-3, rtol=1e-4))
    with simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan) as sim:
        assert set(sim.engine._init_atol) == {1e-3} and set(sim.engine._init_rtol) == {1e-4}
        sim.initialize()
    # in TOML: [plan] initial = { atol, rtol }, written back by plan_to_toml
    text = plan_to_toml(plan)
    assert "initial = { atol = 0.001, rtol = 0.0001 }" in text
    assert plan_from_toml(tomllib.loads(text)["plan"]) == plan
    assert plan_from_toml(plan_to_dict(plan)) == plan
    with pytest.raises(PlanError, match=r"Plan: initial = .* signals '\*'"):
        Plan(explicit, initial=Convergence("m1.*"))


@pytest.mark.parametrize("acceleration", [IQNILS(reuse=2), Aitken()], ids=["iqn-ils", "aitken"])
def test_the_accelerator_scales_each_signal_by_its_own_entry(test_fmus, acceleration):
    """The scale the accelerator weighs the residuals with is, per signal, the atol + rtol*|x|
    (x at the window start) of that signal's first matching entry."""
    entries = {"m2.F": (1e-2, 1e-3), "other": (1e-10, 1e-9)}
    plan = Group("root", ["m1", "m2"], coupling=Implicit(
        convergence=[Convergence("m2.F", *entries["m2.F"]), Convergence("*", *entries["other"])],
        acceleration=acceleration, max_iterations=200))
    with simulation(test_fmus, STRONG, 0.05, 0.2, plan=plan) as sim:
        eng, C = sim.engine, sim.engine.windows["root"].C
        names = [".".join(eng.signals[k]) for k in C]
        assert "m2.F" in names and len(names) > 1
        acc, seen = eng.acc["root"], []
        start_window = acc.start_window

        def recording(scale):
            seen.append((eng.lv["root"][C].copy(), np.array(scale, dtype=float)))
            start_window(scale)
        acc.start_window = recording
        sim.initialize()
        sim.run()
    assert len(seen) == 4
    atol = np.array([entries.get(n, entries["other"])[0] for n in names])
    rtol = np.array([entries.get(n, entries["other"])[1] for n in names])
    for x, scale in seen:
        assert np.abs(x).max() > 0
        np.testing.assert_array_equal(scale, atol + rtol * np.abs(x))
