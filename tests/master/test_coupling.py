"""The master's numerics on the classical co-simulation benchmarks, against monolithic solutions.

The linear two-mass oscillator is split into two FMUs with force-displacement coupling: ``m1``
(mass on a spring to the wall, input the coupling force) and ``m2`` (second mass on the coupling
spring and damper, inputs the first mass's position and velocity, output the coupling force).
Each FMU integrates exactly for held inputs, so all errors are coupling errors. The monolithic
reference is the matrix exponential of the coupled 4-state system.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

from hsv_cosim.master.acceleration import (LinearPredictor, RecurrencePredictor, _solve_spd,
                                           extrapolate_recurrence)
from hsv_cosim.master.component import Component
from hsv_cosim.master.coupling import RunError
from hsv_cosim.master.ssp import Connection
from hsv_cosim.master.plan import (IQNILS, Aitken, Convergence, GaussSeidel, Group, Implicit, InputTiming,
                                   Jacobi, NoAcceleration)
from hsv_cosim.master.plan_coupling import Predictor
from hsv_cosim.master.run import Experiment, Simulation

LINKS = [Connection("m1", "x", "m2", "x_in"), Connection("m1", "v", "m2", "v_in"), Connection("m2", "F", "m1", "F")]
WEAK = dict(m1=1.0, k1=1.0, m2=1.0, kc=1.0, dc=0.0)
STRONG = dict(m1=1.0, k1=1.0, m2=1.0, kc=400.0, dc=10.0)


def monolithic(p, T):
    """State (x1, v1, x2, v2) at T from x1(0) = 1."""
    m1, k1, m2, kc, dc = p["m1"], p["k1"], p["m2"], p["kc"], p["dc"]
    A = np.array([[0, 1, 0, 0],
                  [-(k1 + kc) / m1, -dc / m1, kc / m1, dc / m1],
                  [0, 0, 0, 1],
                  [kc / m2, dc / m2, -kc / m2, -dc / m2]])
    return expm(A * T) @ np.array([1.0, 0.0, 0.0, 0.0])


def simulation(fmus, p, h, T, plan=None, mass="Mass", results=None, links=LINKS, extra=None,
               **experiment):
    comps = {"m1": Component("m1", fmus[mass]), "m2": Component("m2", fmus["CoupledMass"])}
    comps.update(extra or {})
    start = {"m1": {"m": p["m1"], "k": p["k1"], "x0": 1.0},
             "m2": {"m": p["m2"], "kc": p["kc"], "dc": p["dc"]}}
    start.update(experiment.pop("start_values", {}))
    sim = Simulation(comps, links, plan or Group("root", ["m1", "m2"]),
                     Experiment(0.0, T, h, **experiment), start_values=start, results=results)
    return sim


def final_state(sim):
    c1, c2 = sim.components["m1"], sim.components["m2"]
    return np.r_[c1.get(c1.vector(["x", "v"])), c2.get(c2.vector(["x", "v"]))]


def run(fmus, p, h, T, **kw):
    with simulation(fmus, p, h, T, **kw) as sim:
        sim.initialize()
        summary = sim.run()
        return final_state(sim), summary


def iterated(members, tol, name="root", **kw):
    """An implicit group whose coupling signals all converge to ``tol`` (atol and rtol)."""
    group_kw = {k: kw.pop(k) for k in ("order", "substeps") if k in kw}
    return Group(name, members, coupling=Implicit(convergence=[Convergence(atol=tol, rtol=tol)],
                                                  **kw), **group_kw)


def implicit(**kw):
    return iterated(["m1", "m2"], 1e-12, max_iterations=200, **kw)


STEPS = (0.1, 0.05, 0.025, 0.0125)


@pytest.fixture(scope="module")
def weak_errors(test_fmus):
    ref = monolithic(WEAK, 10.0)
    out = {}
    for name, plan in [("gs", None), ("jacobi", Group("root", ["m1", "m2"], order=Jacobi())),
                       ("implicit", implicit())]:
        out[name] = np.array([np.linalg.norm(run(test_fmus, WEAK, h, 10.0, plan=plan)[0] - ref)
                              for h in STEPS])
    return out


def test_explicit_coupling_is_first_order(weak_errors):
    for name in ("gs", "jacobi"):
        ratios = weak_errors[name][:-1] / weak_errors[name][1:]
        # halving the step halves the error: observed order log2(ratio) within 0.15 of 1
        assert np.all(np.abs(np.log2(ratios[1:]) - 1.0) < 0.15), (name, ratios)


def test_implicit_coupling_is_more_accurate_and_converges_to_monolithic(weak_errors):
    assert np.all(weak_errors["implicit"] < weak_errors["gs"])
    assert np.all(weak_errors["implicit"] < weak_errors["jacobi"])
    ratios = weak_errors["implicit"][:-1] / weak_errors["implicit"][1:]
    # the converged window-mean scheme is trapezoidal: second order
    assert np.all(np.abs(np.log2(ratios) - 2.0) < 0.1), ratios
    assert weak_errors["implicit"][-1] < 1e-3


def test_strong_coupling_explicit_jacobi_unstable_implicit_stable(test_fmus):
    ref = monolithic(STRONG, 5.0)
    x_jac, _ = run(test_fmus, STRONG, 0.05, 5.0, plan=Group("root", ["m1", "m2"], order=Jacobi()))
    x_imp, _ = run(test_fmus, STRONG, 0.05, 5.0, plan=implicit(acceleration=IQNILS()))
    assert np.linalg.norm(x_jac) > 1e6  # blown up (the true state has norm < 1)
    assert np.linalg.norm(ref) < 1.0
    assert np.linalg.norm(x_imp - ref) < 1.0 and np.linalg.norm(x_imp) < 2.0


@pytest.mark.parametrize("p", [WEAK, STRONG], ids=["weak", "strong"])
def test_acceleration_needs_fewer_iterations(test_fmus, p):
    means = {}
    for acc, config in (("none", NoAcceleration()), ("aitken", Aitken(initial=0.5)),
                        ("iqn-ils", IQNILS(initial_relaxation=0.5))):
        plan = iterated(["m1", "m2"], 1e-10, max_iterations=200, acceleration=config)
        means[acc] = run(test_fmus, p, 0.05, 2.0, plan=plan)[1]["mean_iterations"]["root"]
    print(f"\nmean iterations per window ({'weak' if p is WEAK else 'strong'}): {means}")
    assert means["iqn-ils"] < means["none"]
    if p is STRONG:
        assert means["aitken"] < means["none"]


def _predicted(test_fmus, predictor, nested, tol, h=0.001, T=1.0, system=WEAK, **group):
    """The oscillator ``system`` (default the weakly coupled one) at a 1 ms step (or ``h`` over
    ``T``), iterated to ``tol``; ``nested``: inside an outer iterated group with a lag fed by x1
    (a loop inside a loop, as the interface loop inside the aeroelastic loop: the inner window
    runs again in every outer iteration); ``group``: more options of both groups."""
    kw = dict(acceleration=IQNILS(reuse=2), max_iterations=200, predictor=predictor, **group)
    inner = iterated(["m1", "m2"], tol, name="inner" if nested else "root", **kw)
    extra, links, start = {}, LINKS, {}
    if nested:
        extra = {"lag": Component("lag", test_fmus["FirstOrderLag"])}
        links, start = LINKS + [Connection("m1", "x", "lag", "u")], {"lag": {"tau": 0.2}}
    plan = iterated([inner, "lag"], tol, **kw) if nested else inner
    with simulation(test_fmus, system, h, T, plan=plan, links=links, extra=extra,
                    start_values=start) as sim:
        sim.initialize()
        summary = sim.run()
        state = final_state(sim)
        if nested:
            state = np.r_[state, extra["lag"].get(extra["lag"].vector(["y"]))]
        return state, summary["mean_iterations"]


@pytest.mark.parametrize("nested", [False, True], ids=["one-group", "nested"])
def test_the_linear_predictor_saves_iterations_not_accuracy(test_fmus, nested):
    """The first iterate extrapolated from the last two windows (and, in the inner loop, the
    last outer iteration's values): fewer iterations, and the converged state within the
    iteration tolerance of the held first iterate's. Each window is accepted when its signals
    agree within the tolerance either way, so the runs differ by less than one tolerance
    (measured 5e-7 of 1e-5 over 1000 windows)."""
    tol = 1e-5  # above the extrapolation's error h^2 x'' ~ 3e-6: one iteration may do
    hold, it_hold = _predicted(test_fmus, Predictor.HOLD, nested, tol)
    lin, it_lin = _predicted(test_fmus, Predictor.LINEAR, nested, tol)
    print(f"\niterations per window, hold {it_hold}, linear {it_lin}; "
          f"|difference| {np.abs(lin - hold).max():.2e}")
    assert all(it_lin[g] <= it_hold[g] for g in it_hold)
    assert sum(it_lin.values()) < 0.8 * sum(it_hold.values())
    assert np.abs(lin - hold).max() <= tol * max(1.0, np.abs(hold).max())


@pytest.mark.parametrize("nested", [False, True], ids=["one-group", "nested"])
def test_the_recurrence_predictor_follows_ringing_not_changing_the_solution(test_fmus, nested):
    """The oscillator ringing at about 7 and 13 windows per period (h = 0.5 s, its modes at 1
    and 1.73 rad/s), where a straight line through the last two windows misses the next value
    by a large part of the amplitude: each signal's recurrence fitted to its last 24 windows
    (a free linear system's signals follow one exactly) saves iterations, and the converged
    state stays within the iteration tolerance of the exact converged solution, the same
    scheme iterated to 1e-13 (measured: 1.25 iterations per window against 2.02 with the
    straight line; nested 1.24 outer and 1.93 inner against 2.01 and 5.01; the difference
    2.3e-7 of 1e-6 either way. The straight line's is 1e-13: its second iterate is IQN-ILS's
    exact step on this linear system; the recurrence's first iterate, accepted, is off by the
    fit's ridge)."""
    tol, h, T = 1e-6, 0.5, 50.0
    exact, _ = _predicted(test_fmus, Predictor.HOLD, nested, 1e-13, h, T)
    lin, it_lin = _predicted(test_fmus, Predictor.LINEAR, nested, tol, h, T)
    rec, it_rec = _predicted(test_fmus, Predictor.RECURRENCE, nested, tol, h, T)
    print(f"\niterations per window, linear {it_lin}, recurrence {it_rec}; |difference| from "
          f"the exact converged solution: linear {np.abs(lin - exact).max():.2e}, recurrence "
          f"{np.abs(rec - exact).max():.2e}")
    assert all(it_rec[g] <= it_lin[g] for g in it_lin)
    assert sum(it_rec.values()) < 0.7 * sum(it_lin.values())
    scale = max(1.0, np.abs(exact).max())
    assert np.abs(rec - exact).max() <= tol * scale
    assert np.abs(lin - exact).max() <= tol * scale


def test_recurrence_extrapolation():
    """Signals that are sums of damped sinusoids, a line and a constant follow a recurrence of
    order 6 exactly: the next value to 1e-6 of the amplitude from 24 points (ridge 1e-8); a
    straight line is extrapolated exactly; the Cholesky solve equals LAPACK's to round-off;
    with fewer points, unequal spacing, or a window run again, the predictor is the linear
    one."""
    n = np.arange(25.0)
    values = np.column_stack([
        np.exp(-0.05 * n) * np.sin(1.6 * n + 0.3) + 2.0,          # ringing about an offset
        np.exp(-0.02 * n) * np.cos(1.5 * n) + 0.3 * np.sin(0.2 * n),  # two frequencies
        3.0 + 0.5 * n,                                           # a line
        np.full(25, 4.0),                                        # a constant
        1e-9 * np.cos(np.pi / 2 * n)])                           # period 4 windows, tiny
    guess = extrapolate_recurrence(values[:24], 6)
    amplitude = np.ptp(values, axis=0)
    assert np.all(np.abs(guess - values[24]) <= 1e-6 * amplitude), guess - values[24]
    assert guess[2] == pytest.approx(15.0, abs=1e-12) and guess[3] == 4.0
    rng = np.random.default_rng(3)
    a = rng.normal(size=(6, 7, 7))
    a = a @ a.transpose(0, 2, 1) + 7 * np.eye(7)
    b = rng.normal(size=(6, 7))
    assert np.allclose(_solve_spd(a, b), np.linalg.solve(a, b[..., None])[..., 0],
                       rtol=1e-12, atol=1e-14)
    # a step inside the history (a fin command's): whatever the fit, the guess stays within
    # twice the signal's excursion from its last value
    stepped = values[:24] + np.where(n[:24] >= 21, 0.7, 0.0)[:, None]
    excursion = np.abs(stepped - stepped[-1]).max(axis=0)
    assert np.all(np.abs(extrapolate_recurrence(stepped, 6) - stepped[-1]) <= 2 * excursion)
    pred, line = RecurrencePredictor(), LinearPredictor()
    for k in range(22):  # 22 windows, 23 points: one short of the recurrence's 24
        for p in (pred, line):
            p.converged(k * 0.5, 0.5, values[k], values[k + 1])
    assert len(pred.points) == 23
    assert np.array_equal(pred.first_iterate(11.0, 0.5, values[22]),
                          line.first_iterate(11.0, 0.5, values[22]))
    pred.converged(11.0, 0.5, values[22], values[23])
    assert np.array_equal(pred.first_iterate(11.5, 0.5, values[23]),
                          extrapolate_recurrence(values[:24], 6))
    assert np.array_equal(pred.first_iterate(11.0, 0.5, values[22]), values[23])  # run again
    # a halved window: the points are not spaced at its step
    assert np.array_equal(pred.first_iterate(11.5, 0.25, values[23]),
                          values[23] + (values[23] - values[22]) * 0.5)


def _counted(comp, counts):
    """Count ``comp``'s FMI calls by kind into ``counts[kind]`` and ``counts[name, kind]``."""
    for method in ("set", "do_step", "get_state", "set_state"):
        fn = getattr(comp, method)

        def counted(*a, _fn=fn, _keys=(method, (comp.name, method)), **kw):
            for k in _keys:
                counts[k] = counts.get(k, 0) + 1
            return _fn(*a, **kw)
        setattr(comp, method, counted)


def _nested_run(test_fmus, share_states: bool):
    """The oscillator's loop inside an outer loop with a lag driven by x1 and a scheduled
    second lag: (final state, FMI calls by kind, windows)."""
    from hsv_cosim.master.coupling import Engine
    from hsv_cosim.master.run import Schedule
    kw = dict(acceleration=IQNILS(reuse=2), max_iterations=100)
    plan = iterated([iterated(["m1", "m2"], 1e-10, name="inner", **kw), "lag", "lag2"], 1e-10,
                    **kw)
    comps = {"m1": Component("m1", test_fmus["Mass"]),
             "m2": Component("m2", test_fmus["CoupledMass"]),
             "lag": Component("lag", test_fmus["FirstOrderLag"]),
             "lag2": Component("lag2", test_fmus["FirstOrderLag"])}
    counts = {}
    holder = Engine._holder
    if not share_states:  # every iterated level saves the states itself, as before issue 13
        Engine._holder = lambda self, g: g
    try:
        with Simulation(comps, LINKS + [Connection("m1", "x", "lag", "u")], plan,
                        Experiment(0.0, 1.0, 0.05), start_values={"m1": {"x0": 1.0}},
                        schedules=[Schedule("lag2", "u", [0.0, 1.0], [0.0, 2.0], "linear")]) as sim:
            sim.initialize()
            for c in comps.values():
                _counted(c, counts)
            sim.run()
            state = np.r_[final_state(sim), *(comps[n].get(comps[n].vector(["y"]))
                                              for n in ("lag", "lag2"))]
            return state, counts, sim.k
    finally:
        Engine._holder = holder


def test_one_state_save_per_window_and_one_set_per_step(test_fmus):
    """Nested iterated groups saving the FMU states once per window (the outer level's save
    serves the inner loop, whose windows start from the same states) give bit-identical
    results with fewer saves: one per FMU per window; a scheduled input rides in the same
    fmi2SetReal as the connected ones: one set per component and step."""
    shared, calls, windows = _nested_run(test_fmus, True)
    own, calls_own, _ = _nested_run(test_fmus, False)
    np.testing.assert_array_equal(shared, own)
    assert calls["get_state"] == 4 * windows
    assert calls_own["get_state"] > calls["get_state"]
    assert calls["set_state"] == calls_own["set_state"]
    # m2 (mean inputs, feedthrough force) is set again with end values after its step
    assert calls["set"] == calls["do_step"] + calls["m2", "do_step"]
    assert calls["lag2", "set"] == calls["lag2", "do_step"]


def one_variable_per_call(comp):
    """Make ``comp``'s get and set move one variable per FMI call, as a master without batched
    transfers would: the reference the batched calls must equal bit for bit."""
    from hsv_cosim.master.component import ValueVector
    get, put = comp.get, comp.set

    def get_one_by_one(vec):
        for k in range(vec.n):
            vec.values[k] = get(ValueVector([vec.vrs[k]]))[0]
        return vec.values

    def set_one_by_one(vec, values=None):
        if values is not None:
            vec.values[:] = values
        for k in range(vec.n):
            single = ValueVector([vec.vrs[k]])
            single.values[0] = vec.values[k]
            put(single)
    comp.get, comp.set = get_one_by_one, set_one_by_one


def read_history(csv: Path) -> np.ndarray:
    """Every recorded row of a results file (time first), as written (``repr`` of floats)."""
    return np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)


@pytest.mark.parametrize("one_by_one, rollback", [(True, True), (False, False)],
                         ids=["one-variable-per-call", "no-rollback"])
def test_batched_transfers_and_skipped_copies_give_bit_identical_histories(
        test_fmus, tmp_path, one_by_one, rollback):
    """The nested iterated oscillator (a loop inside a loop, a feedthrough member re-evaluated
    at end values, a scheduled input): its whole time history as run by default (one
    fmi2SetReal and one fmi2GetReal per FMU and step, states saved for rollback) equals, bit
    for bit, the run with one FMI call per variable, and the run without rollback (which takes
    no snapshot of the signals either)."""
    from hsv_cosim.master.run import Schedule

    def history(tag, one, rollback):
        kw = dict(acceleration=IQNILS(reuse=2), max_iterations=100, predictor=Predictor.LINEAR)
        plan = iterated([iterated(["m1", "m2"], 1e-10, name="inner", **kw), "lag", "lag2"],
                        1e-10, **kw)
        comps = {"m1": Component("m1", test_fmus["Mass"]),
                 "m2": Component("m2", test_fmus["CoupledMass"]),
                 "lag": Component("lag", test_fmus["FirstOrderLag"]),
                 "lag2": Component("lag2", test_fmus["FirstOrderLag"])}
        if one:
            for c in comps.values():
                one_variable_per_call(c)
        csv = tmp_path / f"{tag}.csv"
        with Simulation(comps, LINKS + [Connection("m1", "x", "lag", "u")], plan,
                        Experiment(0.0, 1.0, 0.05, rollback=rollback),
                        start_values={"m1": {"x0": 1.0}}, results=csv,
                        schedules=[Schedule("lag2", "u", [0.0, 1.0], [0.0, 2.0], "linear")]) as sim:
            sim.initialize()
            sim.run()
        return read_history(csv)

    default = history("default", False, True)
    other = history("other", one_by_one, rollback)
    assert default.shape == (21, 1 + 7)  # time; x, v of m1; x, v, F of m2; y of each lag
    np.testing.assert_array_equal(default, other)


def test_a_doublet_stretch_is_bit_identical_with_one_fmi_call_per_variable(built, tmp_path):
    """The README's aeroelastic doublet (8 FMUs, the fins' aero in one fin-set FMU, the
    interface loop inside the aeroelastic loop, IQN-ILS, the linear predictor) over its first
    windows: the default
    run (batched transfers, rollback) and the run with one FMI call per variable and no
    rollback write the same time history, bit for bit."""
    from hsv_cosim.master.scenario import build, load_scenario
    scenario = Path(__file__).resolve().parents[2] / "models_xml" / "scenarios" / \
        "ic3x_aeroelastic_doublet.toml"

    def history(tag, reference):
        sc = load_scenario(scenario, fmu_dirs=[Path(next(iter(built.values()))).parent])
        sc.experiment.update(stop=0.004, rollback=not reference)
        csv = tmp_path / f"{tag}.csv"
        with build(sc, results=csv) as sim:
            if reference:
                for c in sim.components.values():
                    one_variable_per_call(c)
            sim.initialize(self_test=False)
            sim.run()
        return read_history(csv)

    default = history("default", False)
    assert default.shape[0] == 5  # the start and four windows
    np.testing.assert_array_equal(default, history("reference", True))


def test_gauss_seidel_order_from_connections(test_fmus):
    """GaussSeidel(auto=True) steps m2 (whose force output depends on its inputs) after m1, its
    producer."""
    auto = Group("root", ["m2", "m1"], order=GaussSeidel(auto=True))
    a = run(test_fmus, WEAK, 0.05, 1.0, plan=auto)[0]
    b = run(test_fmus, WEAK, 0.05, 1.0, plan=Group("root", ["m1", "m2"]))[0]
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("root_iterates", [False, True], ids=["explicit-root", "iterated-root"])
def test_multi_rate_error_is_bounded(test_fmus, root_iterates):
    """A slow first-order lag of x1, stepped once per N fast windows, fed the window average.

    With N = 1 the fast group publishes its end value (Gauss-Seidel), with N >= 2 the trapezoidal
    average of its N sub-window values; the lag holds that over its step N h."""
    tau, h, T = 0.5, 0.01, 4.0
    p = WEAK
    m1, k1, m2, kc = p["m1"], p["k1"], p["m2"], p["kc"]
    A = np.zeros((5, 5))
    A[:4, :4] = [[0, 1, 0, 0], [-(k1 + kc) / m1, 0, kc / m1, 0], [0, 0, 0, 1], [kc / m2, 0, -kc / m2, 0]]
    A[4, 0], A[4, 4] = 1 / tau, -1 / tau
    y_ref = (expm(A * T) @ np.array([1.0, 0, 0, 0, 0]))[4]
    errors = {}
    for n in (1, 2, 5, 10, 20, 40):
        fast = iterated(["m1", "m2"], 1e-12, name="fast", substeps=n, acceleration=IQNILS())
        lag = Component("lag", test_fmus["FirstOrderLag"])
        with simulation(test_fmus, p, n * h, T,
                        plan=(iterated([fast, "lag"], 1e-12) if root_iterates
                              else Group("root", [fast, "lag"])),
                        links=LINKS + [Connection("m1", "x", "lag", "u")], extra={"lag": lag},
                        start_values={"lag": {"tau": tau}}) as sim:
            sim.initialize()
            sim.run()
            errors[n] = abs(lag.get(lag.vector(["y"]))[0] - y_ref)
    print(f"\nmulti-rate |y(T) - y_ref| against N (fast step {h} s): {errors}")
    # the slow lag sees the trapezoidal window average of x1 and holds it over N h: its error
    # grows like (N h)^2 and stays below 0.1 (N h)^2 / tau^2 for every N here
    # averaged (N >= 2): error below 0.05 (N h / tau)^2, and second order in the slow step
    for n in (2, 5, 10, 20, 40):
        assert errors[n] <= 0.05 * (n * h / tau) ** 2, (n, errors[n])
    assert 1.7 < np.log2(errors[40] / errors[20]) < 2.3
    if not root_iterates:
        # the end value of N = 1 is first order: worse than averaging over two windows
        assert errors[1] > errors[2]


@pytest.mark.parametrize("iterate, inputs, frac", [
    (False, InputTiming.MEAN, 0.5), (True, InputTiming.MEAN, 0.5), (True, InputTiming.END, 1.0)])
def test_schedules_are_read_at_mid_step_or_at_the_end_for_end_value_members(
        test_fmus, iterate, inputs, frac):
    """Two first-order lags (exact for a held input) beside the oscillator: ``lag`` driven by the
    schedule u = t directly, ``lag2`` by the same schedule through a feedthrough Gain. The direct
    one reads u at mid-step (the step mean) unless its group takes end values, then at the end:
    the exact recursion with those values, to 1e-12. Through the Gain, an iterated group sees
    the same (the Gain is re-evaluated at the step's end, so the mean of its start and end
    outputs is the mid-step value); read at the step's start instead, a scheduled load lagged
    the coupled ones by a step, and the Gain published a mid-step value as an end value."""
    from hsv_cosim.master.run import Schedule
    tau, h, T = 0.3, 0.05, 1.0
    lag, lag2 = (Component(n, test_fmus["FirstOrderLag"]) for n in ("lag", "lag2"))
    gain = Component("gain", test_fmus["Gain"])
    members = ["m1", "m2", "gain", "lag", "lag2"]
    plan = (iterated(members, 1e-13, inputs=inputs, max_iterations=100) if iterate
            else Group("root", members))
    with Simulation({"m1": Component("m1", test_fmus["Mass"]),
                     "m2": Component("m2", test_fmus["CoupledMass"]), "gain": gain, "lag": lag,
                     "lag2": lag2}, LINKS + [Connection("gain", "y", "lag2", "u")], plan,
                    Experiment(0.0, T, h), start_values={"lag": {"tau": tau}, "lag2": {"tau": tau}},
                    schedules=[Schedule("lag", "u", [0.0, 10.0], [0.0, 10.0], "linear"),
                               Schedule("gain", "u", [0.0, 10.0], [0.0, 10.0], "linear")]) as sim:
        sim.initialize()
        sim.run()
        y, y2 = lag.get(lag.vector(["y"]))[0], lag2.get(lag2.vector(["y"]))[0]
    a, want = np.exp(-h / tau), 0.0
    for n in range(int(round(T / h))):
        want = a * want + (1.0 - a) * (n + frac) * h
    assert y == pytest.approx(want, rel=1e-12, abs=1e-14)
    if iterate:
        assert y2 == pytest.approx(want, rel=1e-10, abs=1e-12)


def test_fmus_declaring_end_value_inputs_get_end_values(test_fmus):
    """A lag FMU whose model description declares end-value inputs (the hsv-cosim build
    annotation inputTiming = InputTiming.END that the structural sub-bodies carry), in an
    iterated group with window means: the master hands it the end values, as if it were listed
    in ``end_inputs`` (bit-identical), which differs from the window means an ordinary lag
    gets."""
    def lag_output(fmu, end_inputs=()):
        lag = Component("lag", test_fmus[fmu])
        plan = iterated(["m1", "m2", "lag"], 1e-13, max_iterations=100, end_inputs=end_inputs)
        with simulation(test_fmus, WEAK, 0.05, 1.0, plan=plan,
                        links=LINKS + [Connection("m1", "x", "lag", "u")], extra={"lag": lag},
                        start_values={"lag": {"tau": 0.3}}) as sim:
            sim.initialize()
            sim.run()
            return lag.get(lag.vector(["y"]))[0]

    listed, declared, mean = (lag_output("FirstOrderLag", ["lag"]), lag_output("EndLag"),
                              lag_output("FirstOrderLag"))
    assert declared == listed
    assert abs(declared - mean) > 1e-4


def test_iqn_ils_reuse_is_invariant_to_the_residual_scale():
    """IQN-ILS with reuse on a linear fixed point x = A x + b over two windows: the second
    window's iterates do not depend on a uniform change of the residual scale between the windows
    (the reused columns are rescaled), to 1e-12. Kept in the first window's scale, the reused
    residual differences would be weighted 1000 times too little against the new ones."""
    rng = np.random.default_rng(5)
    A = 0.9 * rng.standard_normal((6, 6)) / np.sqrt(6)
    iterates = {}
    for s2 in (1.0, 1e3):
        acc = IQNILS(reuse=2).build()
        seq = []
        for b, scale in ((np.ones(6), 1.0), (np.arange(6.0), s2)):
            acc.start_window(np.full(6, scale))
            x = np.zeros(6)
            for _ in range(4):
                x = acc.next(x, A @ x + b)
                seq.append(x.copy())
            acc.end_window()
        iterates[s2] = np.array(seq)
    np.testing.assert_allclose(iterates[1e3], iterates[1.0], rtol=1e-12, atol=1e-12)


def test_checkpoints_without_a_results_file_are_refused(test_fmus):
    with pytest.raises(ValueError, match="checkpoint_every needs a results file"):
        simulation(test_fmus, WEAK, 0.05, 1.0, checkpoint_every=5)


def test_broken_state_is_refused_at_start_up(test_fmus):
    with simulation(test_fmus, WEAK, 0.05, 1.0, plan=implicit(), mass="ForgetfulMass") as sim:
        with pytest.raises(RunError, match="m1.*restoring its saved state does not reproduce"):
            sim.initialize()


def test_discard_halves_the_step_and_recovers(test_fmus, tmp_path):
    res = tmp_path / "picky.csv"
    with simulation(test_fmus, WEAK, 0.1, 1.0, mass="PickyMass", results=res,
                    start_values={"m1": {"m": 1.0, "k": 1.0, "x0": 1.0, "h_max": 0.03}}) as sim:
        sim.initialize()
        summary = sim.run()
        x = final_state(sim)
    assert summary["stop_reached"]
    log = res.with_suffix(".log.jsonl").read_text()
    assert "fmi2Discard" in log and '"windows": 4' in log  # 0.1 -> 0.05 -> 0.025 (4 windows)
    ref, _ = run(test_fmus, WEAK, 0.025, 1.0, mass="PickyMass",
                 start_values={"m1": {"m": 1.0, "k": 1.0, "x0": 1.0, "h_max": 0.03}})
    # equal to a run at the halved step, up to the last bit of the window times (t + H/2 sums
    # against k*h products)
    np.testing.assert_allclose(x, ref, rtol=1e-14, atol=1e-15)


def test_discard_below_min_step_stops_with_a_message_and_keeps_results(test_fmus, tmp_path):
    res = tmp_path / "stuck.csv"
    with simulation(test_fmus, WEAK, 0.1, 1.0, mass="PickyMass", results=res, min_step=0.05,
                    start_values={"m1": {"m": 1.0, "k": 1.0, "x0": 1.0, "h_max": 0.01}}) as sim:
        sim.initialize()
        with pytest.raises(RunError, match=r"minimum 0.05 s: m1 returned fmi2Discard.*stuck.csv"):
            sim.run()
    from fmpy.util import read_csv
    assert len(read_csv(res)) == 1  # the initial point was written before the failure


def test_non_convergence_names_group_time_and_residual(test_fmus):
    plan = iterated(["m1", "m2"], 1e-14, max_iterations=2)
    with simulation(test_fmus, STRONG, 0.05, 1.0, plan=plan, min_step=0.05) as sim:
        sim.initialize()
        with pytest.raises(RunError, match=r"group 'root' did not converge in 2 iterations at "
                                           r"t = 0 s.*largest change .* in m\d\.\w+"):
            sim.run()


def test_fmi2error_stops_the_run_naming_the_fmu(test_fmus):
    with simulation(test_fmus, WEAK, 0.05, 1.0, start_values={"m1": {"m": -1.0}}) as sim:
        with pytest.raises(Exception, match=r"m1: fmi2SetReal returned Error.*m = -1.0"):
            sim.initialize()


@pytest.mark.parametrize("predictor", [Predictor.HOLD, Predictor.LINEAR, Predictor.RECURRENCE])
def test_checkpoint_and_resume_are_bit_identical(test_fmus, tmp_path, predictor):
    plan = lambda: implicit(acceleration=IQNILS(reuse=2),  # noqa: E731 (history is state too,
                            predictor=predictor)           # and the predictor's points)
    full = tmp_path / "full.csv"
    with simulation(test_fmus, WEAK, 0.05, 2.0, plan=plan(), results=full,
                    checkpoint_every=20) as sim:
        sim.initialize()
        sim.run()
    lines = full.read_text().splitlines()
    # resume from the checkpoint written at window 20 (t = 1 s) ... the last one is at window 40;
    # write a fresh checkpoint at window 20 from a second, interrupted run
    part = tmp_path / "part.csv"
    with simulation(test_fmus, WEAK, 0.05, 2.0, plan=plan(), results=part,
                    checkpoint_every=20) as sim:
        sim.initialize()
        sim.run(until_windows=20)
    resumed = tmp_path / "resumed.csv"
    with simulation(test_fmus, WEAK, 0.05, 2.0, plan=plan(), results=resumed) as sim:
        sim.initialize()
        sim.load_checkpoint(part.with_suffix(".checkpoint"))
        sim.run()
    after = resumed.read_text().splitlines()
    assert after[0] == lines[0]
    assert after[1:] == lines[1 + 20 + 1:], "resumed rows differ from the uninterrupted run"


def _gain_loop(test_fmus, k):
    comps = {n: Component(n, test_fmus["Gain"]) for n in ("g1", "g2")}
    links = [Connection("g1", "y", "g2", "u"), Connection("g2", "y", "g1", "u")]
    return Simulation(comps, links, Group("root", ["g1", "g2"]), Experiment(0.0, 0.1, 0.1),
                      start_values={"g1": {"k": k, "c": 1.0}, "g2": {"k": k}})


def test_initialization_solves_an_algebraic_loop(test_fmus):
    """y1 = k y2 + 1, y2 = k y1: the fixed point y1 = 1 / (1 - k^2) at the start time."""
    with _gain_loop(test_fmus, 0.5) as sim:
        sim.initialize()
        g1, g2 = sim.components["g1"], sim.components["g2"]
        y1, y2 = g1.get(g1.vector(["y"]))[0], g2.get(g2.vector(["y"]))[0]
        assert y1 == pytest.approx(4 / 3, rel=1e-6) and y2 == pytest.approx(2 / 3, rel=1e-6)


def test_diverging_algebraic_loop_is_reported(test_fmus):
    with _gain_loop(test_fmus, 2.0) as sim:
        with pytest.raises(RunError, match=r"did not settle at t = 0.0 s after 100 iterations "
                                           r"\(algebraic loop\?\): \['g\d.y'"):
            sim.initialize()


def test_build_ids_of_one_bundle_must_agree(test_fmus):
    from hsv_cosim.master.component import BuildInfo, FmuError, check_build_ids

    class Fake:
        def __init__(self, name, build):
            self.name, self.build, self.path = name, build, Path(f"{name}.fmu")

    a = Fake("a", BuildInfo("0.1.0+abc", "abc123", "hsvlib_abc"))
    b = Fake("b", BuildInfo("0.1.0+abc", "def456", "hsvlib_abc"))
    with pytest.raises(FmuError, match="bundle hsvlib_abc of b.fmu has code hash def456"):
        check_build_ids([a, b])
    c = Fake("c", BuildInfo("0.2.0+fff", "fff", "hsvlib_fff"))
    assert "different hsv-cosim versions" in check_build_ids([a, c])[0]
    with Component("real", test_fmus["Mass"]) as real:
        assert real.build is not None and real.build.bundle.startswith("hsvlib_")
        assert check_build_ids([real]) == []


def test_inputs_are_factor_times_signal_plus_offset_to_the_bit(test_fmus):
    """What a member is given for a connection is ``factor * signal + offset``, bit for bit: the
    engine's shortcut for the plain connection (factor 1, offset 0: ``signal + 0.0``) gives the
    bits of the full formula, -0.0 (which it turns into +0.0), infinities and NaN included."""
    from hsv_cosim.master.coupling import Engine
    comps = {n: Component(n, test_fmus["Gain"]) for n in ("a", "plain", "scaled")}
    try:
        links = [Connection("a", "y", "plain", "u"),
                 Connection("a", "y", "scaled", "u", factor=-2.0, offset=0.5)]
        eng = Engine(comps, links, Group("root", ["a", "plain", "scaled"]))
        assert [b.identity for n in ("plain", "scaled") for b in eng.in_blocks[n]] == [True, False]
        seen = {}
        for n in ("plain", "scaled"):
            comps[n].set = lambda vec, values=None, _n=n: seen.__setitem__(_n, vec.values[0])
        for v in (-0.0, 0.0, 1.5, -3.25, 1e-310, np.inf, -np.inf, np.nan):
            eng.lv["root"][0] = v
            for n in ("plain", "scaled"):
                eng._set_inputs(n, 0.0, 0.1)
            for n, (f, c) in {"plain": (1.0, 0.0), "scaled": (-2.0, 0.5)}.items():
                want = np.array([f]) * np.array([v]) + np.array([c])
                assert np.array([seen[n]]).view(np.int64)[0] == want.view(np.int64)[0], (n, v)
    finally:
        for c in comps.values():
            c.close()


def test_a_stateless_feedthrough_member_in_end_inputs_needs_one_set_per_step(test_fmus,
                                                                            tmp_path):
    """A member whose outputs are algebraic in its inputs (no state: the Gain, as the aero FMUs)
    listed in ``end_inputs`` gives the same time history, bit for bit, as when it takes the
    window means: stepped with the means, it is given the end values again before its outputs
    are read (a second fmi2SetReal per step), and its step, which has no state to advance,
    leaves nothing of the means behind. Listed, it takes one fmi2SetReal per step."""
    links = [Connection("m1", "x", "g", "u"), Connection("g", "y", "m2", "x_in"),
             Connection("m1", "v", "m2", "v_in"), Connection("m2", "F", "m1", "F")]

    def history(tag, end_inputs):
        comps = {"m1": Component("m1", test_fmus["Mass"]), "g": Component("g", test_fmus["Gain"]),
                 "m2": Component("m2", test_fmus["CoupledMass"])}
        sets = {"n": 0}
        put = comps["g"].set

        def counted(vec, values=None):
            sets["n"] += 1
            put(vec, values)
        comps["g"].set = counted
        plan = iterated(["m1", "g", "m2"], 1e-10, acceleration=IQNILS(reuse=2),
                        max_iterations=100, end_inputs=end_inputs)
        csv = tmp_path / f"{tag}.csv"
        with Simulation(comps, links, plan, Experiment(0.0, 1.0, 0.05),
                        start_values={"m1": {"x0": 1.0}, "g": {"k": 0.9, "c": 0.01}},
                        results=csv) as sim:
            sim.initialize(self_test=False)
            before = sets["n"]
            summary = sim.run()
        return read_history(csv), sets["n"] - before, summary

    means, sets_means, summary = history("means", ())
    ends, sets_ends, _ = history("ends", ("g",))
    np.testing.assert_array_equal(means, ends)
    steps = round(summary["mean_iterations"]["root"] * summary["windows"])  # g's steps
    assert steps > summary["windows"]  # iterated: more than one pass per window
    assert (sets_means, sets_ends) == (2 * steps, steps)
