"""Plan options of issue 13 (the doublet's iterations per window), on the two-mass oscillator of
test_coupling: ``predictor = Recurrence(order, history)``, and ``iterate_on = "torn"``: an
implicit Gauss-Seidel group iterates only on the signals a member reads before their producer
steps (master.tearing; m1 then m2: m2's force F is read by m1 at its guess, m1's x and v by m2
after m1 stepped)."""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.master.plan import Group, Jacobi
from hsv_cosim.master.plan_coupling import IterateOn, PlanError, Predictor, Implicit
from hsv_cosim.master.plan_toml import plan_from_toml, plan_to_dict
from hsv_cosim.master.tearing import torn_signals

from .test_coupling import WEAK, iterated, simulation


def _torn_names(test_fmus, order):
    plan = iterated(["m1", "m2"], 1e-8, order=order, iterate_on="torn")
    with simulation(test_fmus, WEAK, 0.1, 1.0, plan=plan) as sim:
        sim.initialize()
        eng = sim.engine
        return (sorted(".".join(eng.signals[k]) for k in torn_signals(eng, eng.plan.root)),
                sorted(".".join(eng.signals[k]) for k in eng.windows["root"].C))


def test_the_torn_signals_are_the_back_edges(test_fmus):
    """Gauss-Seidel m1, m2: only m2.F is read before its producer steps; Jacobi: every signal
    is read at its window-start copy."""
    from hsv_cosim.master.plan import GaussSeidel
    assert _torn_names(test_fmus, GaussSeidel()) == (["m2.F"], ["m2.F"])
    everything = ["m1.v", "m1.x", "m2.F"]
    assert _torn_names(test_fmus, Jacobi()) == (everything, everything)


def _run(test_fmus, tol, iterate_on, nested, h=0.05, T=5.0):
    """The strongly coupled oscillator (IQN-ILS, the recurrence predictor), optionally inside an
    outer iterated group with a lag fed by x1: test_coupling's _predicted on it."""
    from .test_coupling import STRONG, _predicted
    return _predicted(test_fmus, Predictor.RECURRENCE, nested, tol, h, T, system=STRONG,
                      iterate_on=iterate_on)


@pytest.mark.parametrize("nested", [False, True], ids=["one-group", "nested"])
def test_iterating_on_the_torn_signals_saves_iterations_not_accuracy(test_fmus, nested):
    """Fewer iterations than testing every coupling signal (x and v of m1 are overwritten by m1
    before m2 reads them, so their guesses never count), and the state within the iteration
    tolerance of the exact converged solution (every signal iterated to 1e-13): a pass
    accepted on the torn signals has every input within its measure of its producer's output."""
    tol = 1e-6
    exact, _ = _run(test_fmus, 1e-13, "all", nested)
    every, it_all = _run(test_fmus, tol, "all", nested)
    torn, it_torn = _run(test_fmus, tol, "torn", nested)
    print(f"\niterations per window, all {it_all}, torn {it_torn}; |difference| from the exact "
          f"converged solution: all {np.abs(every - exact).max():.2e}, torn "
          f"{np.abs(torn - exact).max():.2e}")
    assert all(it_torn[g] <= it_all[g] for g in it_all)
    assert sum(it_torn.values()) < sum(it_all.values())
    # measured: 1.40 against 1.44 iterations per window; nested 1.00 outer and 1.40 inner
    # against 1.24 and 2.10; the difference from the exact solution 2.2e-8 either way (7e-8
    # and 1.7e-8 testing every signal), of the tolerance 1e-6
    scale = max(1.0, np.abs(exact).max())
    assert np.abs(torn - exact).max() <= tol * scale
    assert np.abs(every - exact).max() <= tol * scale


def test_iterate_on_in_the_plan_and_its_toml():
    assert Implicit().iterate_on is IterateOn.ALL
    assert Implicit(iterate_on="torn").iterate_on is IterateOn.TORN
    with pytest.raises(PlanError, match="iterate_on"):
        Implicit(iterate_on="forward")
    table = {"root": "g", "groups": {"g": {"members": ["a", "b"], "coupling": "implicit",
                                           "iterate_on": "torn"}}}
    plan = plan_from_toml(table)
    assert plan.root.coupling.iterate_on is IterateOn.TORN
    assert plan_to_dict(plan)["groups"]["g"]["iterate_on"] == "torn"
    assert "iterate_on" not in plan_to_dict(plan_from_toml(
        {"root": "g", "groups": {"g": {"members": ["a", "b"], "coupling": "implicit"}}}))["groups"]["g"]


def test_the_recurrence_fit_in_the_plan_and_its_toml():
    """``predictor = { method = "recurrence", order, history }``: the fit's lags and points."""
    from hsv_cosim.master.acceleration import RecurrencePredictor
    from hsv_cosim.master.plan_coupling import Recurrence
    rec = Implicit(predictor=Recurrence(12, 60)).predictor
    built = rec.build()
    assert isinstance(built, RecurrencePredictor) and (built.order, built.history) == (12, 60)
    with pytest.raises(PlanError, match="history"):
        Recurrence(12, 24)  # fewer fitted rows than unknowns
    table = {"root": "g", "groups": {"g": {"members": ["a", "b"], "coupling": "implicit",
             "predictor": {"method": "recurrence", "order": 12, "history": 60}}}}
    plan = plan_from_toml(table)
    assert plan.root.coupling.predictor == Recurrence(12, 60)
    assert plan_from_toml(plan_to_dict(plan)) == plan
    with pytest.raises(PlanError, match="predictor"):
        plan_from_toml({"root": "g", "groups": {"g": {"members": ["a", "b"],
                        "coupling": "implicit", "predictor": {"method": "linear"}}}})


@pytest.mark.parametrize("nested", [False, True], ids=["one-group", "nested"])
def test_a_longer_recurrence_follows_ringing_not_changing_the_solution(test_fmus, nested):
    """Recurrence(8, 30) on the ringing oscillator of test_coupling's recurrence test (h = 0.5
    s, about 7 and 13 windows per period): fewer iterations than the straight line, and the
    state within the iteration tolerance of the exact converged solution (iterated to 1e-13).
    Measured: 1.33 iterations per window against 2.04 with the line; nested 1.30 outer and
    2.21 inner against 2.01 and 5.05; the difference 2.9e-8 of 1e-6 either way."""
    from hsv_cosim.master.plan_coupling import Recurrence
    from .test_coupling import _predicted
    tol, h, T = 1e-6, 0.5, 50.0
    exact, _ = _predicted(test_fmus, Predictor.HOLD, nested, 1e-13, h, T)
    lin, it_lin = _predicted(test_fmus, Predictor.LINEAR, nested, tol, h, T)
    rec, it_rec = _predicted(test_fmus, Recurrence(8, 30), nested, tol, h, T)
    print(f"\niterations per window, linear {it_lin}, Recurrence(8, 30) {it_rec}; |difference| "
          f"from the exact converged solution {np.abs(rec - exact).max():.2e}")
    assert sum(it_rec.values()) < 0.8 * sum(it_lin.values())
    assert np.abs(rec - exact).max() <= tol * max(1.0, np.abs(exact).max())


def test_an_entry_matching_only_forward_signals_is_refused_as_torn(test_fmus):
    """With iterate_on = "torn" a convergence entry for a signal that is not torn (m1.x: m1
    writes it before m2 reads it) matches none of the iterated signals; the refusal says they
    are the torn ones, not that m1.x is no coupling signal."""
    from hsv_cosim.master.plan import Convergence
    plan = Group("root", ["m1", "m2"], coupling=Implicit(
        convergence=[Convergence(("m1.x",), atol=1e-8, rtol=0.0), Convergence(atol=1e-8,
                                                                              rtol=1e-8)],
        iterate_on="torn"))
    with pytest.raises(PlanError, match=r"entry 1 \(signals \['m1.x'\]\) matches none of the "
                                        r"group's torn coupling signals \(iterate_on = 'torn'"):
        with simulation(test_fmus, WEAK, 0.1, 0.2, plan=plan) as sim:
            sim.initialize()
