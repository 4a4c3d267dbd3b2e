"""The recurrence predictor's fit kept for later windows (``Recurrence(refit=k)``, issue 13):
the fit's parts, compiled and numpy, equal to the bit; its coefficients applied to the fitted
history give its own guess to the bit, and applied to later rows still follow an exact
recurrence; the predictor fits once per ``refit`` windows, and a window run again from a
restored snapshot makes the choice, and the guess, of its first run."""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.master import acceleration as acc
from hsv_cosim.master.plan_coupling import PlanError, Recurrence

from .test_recurrence_kernel import _signals

pytest.importorskip("numba")


def _ringing(n: int) -> np.ndarray:
    """Two exact order-6 recurrences (damped ringing about offsets), a line and a constant."""
    k = np.arange(float(n))
    return np.column_stack([np.exp(-0.05 * k) * np.sin(1.6 * k + 0.3) + 2.0,
                            np.exp(-0.02 * k) * np.cos(1.5 * k) + 0.3 * np.sin(0.2 * k),
                            3.0 + 0.5 * k, np.full(n, 4.0)])


@pytest.mark.parametrize("order,n,m", [(6, 24, 333), (3, 10, 40), (12, 48, 205)])
def test_compiled_fit_parts_and_apply_are_the_numpy_ones_to_the_bit(order, n, m):
    rng = np.random.default_rng(order + n + m)
    values = _signals(rng, n + 3, m)
    ref = acc.fit_recurrence(values[:n], order, compiled=False)
    fast = acc.fit_recurrence(values[:n], order, compiled=True)
    for a, b in zip(ref, fast):
        assert a.dtype == b.dtype and np.array_equal(a, b)
    for fit, compiled in ((ref, False), (fast, True)):
        # on its own history: the fit's guess, bit for bit (the same operations in order)
        assert np.array_equal(acc.apply_recurrence(values[:n], fit, compiled=compiled), fit[0])
    later = [acc.apply_recurrence(values[:n + 3], fit, compiled=c)
             for fit, c in ((ref, False), (fast, True))]
    assert np.array_equal(*later)


def test_kept_coefficients_follow_an_exact_recurrence():
    """Fitted to rows 0..23, applied three windows later: the ringing's coefficients do not
    change, so the guess is as good as a fresh fit's (1e-6 of the excursion, the bound of
    test_coupling.py's recurrence test; the ridge leaves about 1e-10)."""
    values = _ringing(30)
    fit = acc.fit_recurrence(values[:24], 6)
    guess = acc.apply_recurrence(values[:27], fit)
    assert np.all(np.abs(guess - values[27]) <= 1e-6 * np.ptp(values, axis=0))


def _fed(refit: int, windows: int, values: np.ndarray, h: float = 0.5):
    """A predictor of order 6 over 24 points fed ``windows`` windows: its guesses by window."""
    pred = acc.RecurrencePredictor(6, 24, refit)
    guesses = {}
    for k in range(windows):
        guesses[k] = pred.first_iterate(k * h, h, values[k])
        pred.converged(k * h, h, values[k], values[k + 1])
    return pred, guesses


def test_refit_fits_once_per_refit_windows_and_guesses_as_well(monkeypatch):
    values = _ringing(60)
    calls = []
    fit = acc.fit_recurrence
    monkeypatch.setattr(acc, "fit_recurrence", lambda v, o: calls.append(len(v)) or fit(v, o))
    _, every = _fed(1, 50, values)
    assert len(calls) == 50 - 23  # from window 23, with 24 points
    calls.clear()
    _, third = _fed(3, 50, values)
    assert len(calls) == 9  # windows 23, 26, ..., 47
    amplitude = np.ptp(values, axis=0)
    for k in range(23, 50):
        assert np.all(np.abs(third[k] - values[k + 1]) <= 1e-6 * amplitude), k
        if (k - 23) % 3 == 0:
            assert np.array_equal(third[k], every[k])  # a fit window: today's guess


def test_a_window_run_again_from_its_snapshot_guesses_as_its_first_run():
    values = _ringing(60) + 1e-3 * np.random.default_rng(0).normal(size=(60, 4))
    pred, _ = _fed(3, 31, values)  # fits at windows 23, 26, 29
    snap = pred.state()
    assert isinstance(snap, tuple) and snap[1][0] == 29 * 0.5
    later = {}
    for k in range(31, 36):  # 31 from the fit at 29, fits at 32 and 35
        later[k] = pred.first_iterate(k * 0.5, 0.5, values[k])
        pred.converged(k * 0.5, 0.5, values[k], values[k + 1])
    pred.load_state(snap)
    again = pred.first_iterate(31 * 0.5, 0.5, values[31])  # from the fit at 29, as at first
    assert np.array_equal(again, later[31]) and not np.array_equal(again, _fresh(values, 31))
    pred.converged(31 * 0.5, 0.5, values[31], values[32])
    assert np.array_equal(pred.first_iterate(32 * 0.5, 0.5, values[32]), later[32])
    assert np.array_equal(later[32], _fresh(values, 32))
    with pytest.raises(ValueError, match="read-only"):
        snap[1][1][1][0, 0] = 0.0
    # an old checkpoint, points only: the next window fits
    pred.load_state(list(snap[0]))
    assert np.array_equal(pred.first_iterate(15.5, 0.5, values[31]), _fresh(values, 31))


def _fresh(values: np.ndarray, k: int) -> np.ndarray:
    """The guess of a fit to the 24 points before window ``k``'s end."""
    return acc.extrapolate_recurrence(values[k - 23:k + 1], 6)


def test_refit_in_the_plan():
    assert Recurrence(order=12, history=48, refit=2).build().refit == 2
    assert Recurrence().build().refit == 1
    with pytest.raises(PlanError, match="refit"):
        Recurrence(refit=0)


def test_refit_toml_round_trip():
    import tomllib

    from hsv_cosim.master.plan import Group, Implicit, Plan
    from hsv_cosim.master.plan_toml import plan_from_toml, plan_to_toml
    for refit in (1, 3):
        plan = Plan(Group("g", ["a", "b"], coupling=Implicit(
            predictor=Recurrence(order=3, history=10, refit=refit))))
        text = plan_to_toml(plan)
        assert ("refit = 3" in text) == (refit == 3)  # the default is not written
        assert plan_from_toml(tomllib.loads(text)["plan"]) == plan


def test_spacing_cache_still_sees_an_uneven_step():
    """The spacing check reuses the last equally spaced history's times: a history restored
    with one step of another length inside is checked in full (the line's guess, not the
    recurrence's), and the equally spaced one again takes the recurrence."""
    values = _ringing(40)
    pred, _ = _fed(1, 30, values)
    good = pred.state()
    assert np.array_equal(pred.first_iterate(15.0, 0.5, values[30]), _fresh(values, 30))
    uneven = [(t + (0.1 if i < 10 else 0.0), v) for i, (t, v) in enumerate(good)]
    pred.load_state(uneven)
    line = values[30] + (values[30] - values[29])
    assert np.array_equal(pred.first_iterate(15.0, 0.5, values[30]), line)
    pred.load_state(good)
    assert np.array_equal(pred.first_iterate(15.0, 0.5, values[30]), _fresh(values, 30))
