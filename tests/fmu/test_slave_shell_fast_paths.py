"""The per-call fast paths of the slave shell and the stepping kernels (issue 13) against the
code they replaced, to the bit: the set check (finiteness and declared limits in one test of
clipped bounds), the state snapshot of an IMMUTABLE_STATE slave, the Dormand-Prince RMS norm,
the 6-DOF body's cross product and norm, and the free body's unchecked three-level step.

In-process (no FMU build): the shell's arithmetic is what an FMU runs."""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.fmus.physics import dormand_prince as dp
from hsv_cosim.fmus.physics import rom_free_body as fb
from hsv_cosim.fmus.slaves import sixdof
from hsv_cosim.fmus.slaves.base import FmuInputError, HsvSlave

BIG = np.finfo(float).max


class _Shell(HsvSlave):
    """Three inputs: limited both sides, unlimited, limited below only; one output."""

    IMMUTABLE_STATE = True

    def __init__(self, **kw):
        super().__init__(**kw)
        self.k_a = self.real("a", "input", 0.0, min=-1.0, max=2.0, unit="m", description="a")
        self.k_b = self.real("b", "input", 0.0, description="b")
        self.k_c = self.real("c", "input", 0.0, min=0.0, description="c")
        self.o_y = self.real("y", "output", description="y")
        self.state = (1.0, np.zeros(2))
        self.freeze_interface()

    def do_step(self, current_time, step_size):
        with np.errstate(over="ignore"):  # b = 1e308: y = inf
            self.r[self.o_y] = self.r[self.k_a] + 10.0 * self.r[self.k_b]
        self.state = (current_time + step_size, self.state[1])
        return True


def _old_check_refuses(values, lo, hi):
    """The set check as it was: not finite, or outside [lo, hi]."""
    return not np.isfinite(values).all() or bool(((values < lo) | (values > hi)).any())


def _candidates():
    """Values at and beyond every limit, the extremes of the doubles, infinities and NaN."""
    edge = [-1.0, 2.0, 0.0, np.nextafter(-1.0, -2.0), np.nextafter(2.0, 3.0), -0.0,
            np.nextafter(0.0, -1.0), BIG, -BIG, np.inf, -np.inf, np.nan, 1.0, 0.5, -1e300]
    rng = np.random.default_rng(3)
    for _ in range(300):
        yield rng.choice(edge, 3)


def test_set_check_refuses_exactly_what_the_old_check_refused_and_says_why():
    s = _Shell(instance_name="shell", resources=None)
    lo, hi = np.array([-1.0, -np.inf, 0.0]), np.array([2.0, np.inf, np.inf])
    n_refused = 0
    for values in _candidates():
        before = s.r.copy()
        refuses = _old_check_refuses(values, lo, hi)
        if refuses:
            n_refused += 1
            with pytest.raises(FmuInputError, match=r"is not a finite number|outside its limits"):
                s.set_real([0, 1, 2], list(values))
            assert np.array_equal(s.r, before)  # a refused set changes nothing
        else:
            s.set_real([0, 1, 2], list(values))
            assert np.array_equal(s.r[[s.k_a, s.k_b, s.k_c]], values)
    assert 0 < n_refused < 300  # both outcomes met
    # the message names variable, value and limit
    with pytest.raises(FmuInputError, match=r"a = 2\.5 m is outside its limits \[-1\.0, 2\.0\] m"):
        s.set_real([0], [2.5])
    with pytest.raises(FmuInputError, match=r"b = inf is not a finite number"):
        s.set_real([1], [np.inf])


def test_immutable_state_snapshot_shares_objects_and_copies_the_stores():
    s = _Shell(instance_name="shell", resources=None)
    snap = s._get_fmu_state()
    assert snap["state"] is s.state
    for k in ("_r", "_i", "_b", "_s"):
        assert snap[k] is not s.__dict__[k] and np.array_equal(snap[k], s.__dict__[k])
    s.set_real([0], [1.5])
    s.do_step(0.0, 0.1)
    assert s.r[s.o_y] == 1.5 and snap["_r"][s.o_y] == 0.0
    s._set_fmu_state(snap)
    assert s.r[s.o_y] == 0.0 and s.r[s.k_a] == 0.0


def test_a_step_with_a_non_finite_output_is_refused_and_rolled_back():
    s = _Shell(instance_name="shell", resources=None)
    s.set_real([0], [1.0])
    s.do_step(0.0, 0.1)
    state, r = s.state, s.r.copy()
    s.set_real([1], [1e308])
    with pytest.raises(FmuInputError, match=r"output y = inf is not finite.*caused by input b = 1e\+308"):
        s.do_step(0.1, 0.1)
    assert s.state is state and np.array_equal(s.r[s.o_y], r[s.o_y])


def test_rms_is_the_old_norm_to_the_bit():
    rng = np.random.default_rng(4)
    for n in (1, 3, 13, 40):
        for _ in range(200):
            x = rng.standard_normal(n) * 10.0 ** rng.uniform(-150, 150)  # x.dot(x) stays finite
            assert dp._rms(x) == np.linalg.norm(x) / x.size ** 0.5


def test_sixdof_cross_and_norm_are_numpys_to_the_bit():
    rng = np.random.default_rng(5)
    for _ in range(200):
        a, b = rng.standard_normal((4, 3)) * 1e3, rng.standard_normal((4, 3)) * 1e-2
        assert np.array_equal(sixdof._cross(a, b), np.cross(a, b))
        assert sixdof._norm(a[0]) == float(np.linalg.norm(a[0]))


@pytest.mark.parametrize("dense", [False, True])
def test_free_body_unchecked_step_equals_the_checked_step_to_the_bit(dense):
    rng = np.random.default_rng(6)
    n, h = 6, 1e-3
    w2 = (2 * np.pi * rng.uniform(5.0, 200.0, n)) ** 2
    c = fb.modal_damping(np.sqrt(w2), 0.02)
    k = np.diag(w2) + (1e3 * np.ones((n, n)) if dense else 0.0)
    k_arg, c_arg = (k, np.diag(c)) if dense else (w2, c)
    lv = fb.free_body_levels_initial(rng.standard_normal(n), h, k, c=c, f0=rng.standard_normal(n))
    slow = fast = lv
    for _ in range(20):
        f, fc = rng.standard_normal(n), rng.standard_normal(n)
        slow, rate_s = fb.free_body_three_level_step(slow, f, k_arg, c=c, f_centred=fc)
        fast, rate_f = fb.free_body_three_level_advance(fast, f.copy(), k_arg, c_arg, fc)
        assert np.array_equal(slow.eta, fast.eta) and np.array_equal(rate_s, rate_f)
        assert np.array_equal(slow.eta_prev, fast.eta_prev) and slow.t == fast.t
