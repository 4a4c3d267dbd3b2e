"""The QR2 filter of the IQN-ILS columns (master.acceleration.qr2_filter; Haelterman, Bogaers,
Scheufele, Uekermann & Mehl, Comput. Struct. 171 (2016)), against numpy's QR and on fixed
points where nearly dependent columns spoil the unfiltered least squares."""
from __future__ import annotations

import numpy as np
import pytest

from hsv_cosim.master.acceleration import InterfaceQuasiNewton, back_substitution, qr2_filter
from hsv_cosim.master.plan import IQNILS
from hsv_cosim.master.plan_coupling import PlanError


def test_independent_columns_are_kept_and_factor_like_numpy():
    """Well-conditioned columns all survive; Q R reproduces them and |R| equals numpy's
    (LAPACK Householder) |R| to round-off (1e-12 relative: Gram-Schmidt with one
    reorthogonalisation is as accurate for a condition number of about 10)."""
    V = np.random.default_rng(3).standard_normal((9, 4))
    kept, Q, R = qr2_filter(V, 1e-2)
    assert kept.tolist() == [0, 1, 2, 3]
    np.testing.assert_allclose(Q @ R, V, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Q.T @ Q, np.eye(4), rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.abs(R), np.abs(np.linalg.qr(V)[1]), rtol=1e-12, atol=1e-12)
    b = np.arange(9.0)
    # the filtered least squares without a dropped column is the ordinary one
    np.testing.assert_allclose(back_substitution(R, Q.T @ b), np.linalg.lstsq(V, b, rcond=None)[0],
                               rtol=1e-10, atol=1e-12)


def test_nearly_dependent_columns_are_dropped_by_their_orthogonal_part():
    """A column whose part orthogonal to the earlier ones is 1e-3 of its norm is dropped at the
    limit 1e-2 and kept at 1e-4; an exactly repeated column and a zero column always go."""
    rng = np.random.default_rng(4)
    a, b = rng.standard_normal(8), rng.standard_normal(8)
    e = rng.standard_normal(8)
    e -= (e @ a) / (a @ a) * a
    e -= (e @ b) / (b @ b) * b  # not exactly orthogonal to span(a, b): fine, 1e-3 is the scale
    near = a + b + 1e-3 * np.linalg.norm(a + b) * e / np.linalg.norm(e)
    V = np.column_stack([a, b, near, 2.0 * a, np.zeros(8)])
    assert qr2_filter(V, 1e-2)[0].tolist() == [0, 1]
    assert qr2_filter(V, 1e-4)[0].tolist() == [0, 1, 2]


def test_a_nearly_repeated_secant_blows_up_the_unfiltered_step_only():
    """A signal whose residual the iterations do not reduce (it sits at 1 in its scale, noise
    at its tolerance) while the other one converges: its residual differences are 0 and 1e-8,
    the two columns (-1, 0) and (-0.5, 1e-8) are dependent to 1e-8 (above lstsq's rcond 1e-10)
    and the output differences do not follow them. The least squares resolve the 1e-8: the
    step is 5e7 times the residual; the filter drops the older column (orthogonal part 2e-8 of
    its norm) and the step stays of the residual's order (exactly (1, 1) here: one secant)."""
    iterates = [(np.array([0.0, 0.0]), np.array([2.0, 1.0])),
                (np.array([1.0, 0.0]), np.array([2.0, 1.0])),
                (np.array([2.0, 0.0]), np.array([2.5, 1.0 + 1e-8]))]

    def last_step(limit):
        acc = InterfaceQuasiNewton(0.5, filter_limit=limit)
        acc.start_window(np.ones(2))
        for x, gx in iterates:
            x_next = acc.next(x, gx)
        return x_next - iterates[-1][0]

    wild, filtered = last_step(0.0), last_step(1e-2)
    assert np.max(np.abs(wild)) > 1e7
    np.testing.assert_allclose(filtered, [1.0, 1.0], atol=1e-7)


def noisy_fixed_point(limit: float, seed: int, windows: int = 40, n: int = 6,
                      max_iterations: int = 30) -> tuple[int, int]:
    """IQN-ILS with reuse 4 over ``windows`` windows of x = A x + b(t), one of whose signals is
    at its noise level (its value is noise of the size of its absolute tolerance, as a modal
    amplitude of a mode the loads do not excite, evaluated through an inner loop converged to
    its tolerance): (iterations, windows that did not converge within ``max_iterations``)."""
    rng = np.random.default_rng(seed)
    A = 0.8 * rng.standard_normal((n, n))
    noise = np.random.default_rng(seed + 100)
    atol, rtol = 1e-5, 1e-3
    acc = InterfaceQuasiNewton(0.5, reuse=4, filter_limit=limit)
    x = np.zeros(n)
    total = failed = 0
    for w in range(windows):
        b = np.r_[np.sin(0.01 * w + np.arange(n - 1)), 0.0]

        def G(x):
            y = A @ x + b
            y[-1] = atol * noise.standard_normal()
            return y
        acc.start_window(atol + rtol * np.abs(x))
        for it in range(1, max_iterations + 1):
            gx = G(x)
            if np.all(np.abs(gx - x) <= atol + rtol * np.abs(gx)):
                break
            x = acc.next(x, gx)
        else:
            failed += 1
        total += it
        acc.end_window()
    return total, failed


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_a_signal_at_its_noise_level_stalls_the_unfiltered_iteration_only(seed):
    """The noise signal's scaled residual differences are O(1) noise: reused columns become
    nearly dependent with inconsistent output differences and the unfiltered iteration stalls
    (10-27 of 40 windows not converged in 30 iterations with these seeds); the filtered one
    converges in every window, in 3-5 iterations on average (measured 143-179 in all)."""
    total, failed = noisy_fixed_point(1e-2, seed)
    assert failed == 0 and total < 40 * 6
    assert noisy_fixed_point(0.0, seed)[1] >= 5


def test_the_filter_is_a_plan_option_with_preCICEs_default():
    assert IQNILS().filter_limit == 1e-2
    assert IQNILS().build().filter_limit == 1e-2
    # one default: the accelerator built without the plan (tests, tools) filters alike, and
    # starts a window without history with the plan's relaxation
    made, plain = IQNILS().build(), InterfaceQuasiNewton()
    assert (plain.filter_limit, plain.omega0) == (made.filter_limit, made.omega0)
    assert IQNILS(filter_limit=0.0).build().filter_limit == 0.0
    for bad in (-1e-3, 1.0, float("nan"), "1e-2"):
        with pytest.raises(PlanError, match="IQNILS: filter_limit"):
            IQNILS(filter_limit=bad)


def _qr2_reference(V, limit):
    """The QR2 filter as its docstring states it, written plainly: a loop of two classical
    Gram-Schmidt passes, the coefficients added to a zero vector, np.sqrt norms (what
    qr2_filter computed before its calls were cut)."""
    m, n = V.shape
    Q, R, kept = np.zeros((m, n)), np.zeros((n, n)), []
    for j in range(n):
        v = V[:, j].astype(float, copy=True)
        norm_v = float(np.sqrt(v @ v))
        k = len(kept)
        coeff = np.zeros(k)
        for _ in range(2 if k else 0):
            c = Q[:, :k].T @ v
            coeff += c
            v -= Q[:, :k] @ c
        norm_orth = float(np.sqrt(v @ v))
        if norm_v == 0.0 or norm_orth < limit * norm_v or norm_orth == 0.0:
            continue
        R[:k, k], R[k, k], Q[:, k] = coeff, norm_orth, v / norm_orth
        kept.append(j)
    k = len(kept)
    return np.array(kept, dtype=np.intp), Q[:, :k], R[:k, :k]


@pytest.mark.parametrize("m, n", [(333, 18), (72, 9), (5, 3), (4, 9)])
def test_the_filter_equals_its_plain_statement_to_the_bit(m, n):
    """qr2_filter (its passes written out, math.sqrt) gives the plain loop's kept columns, Q and
    R bit for bit, signs of zeros included (the doublet's results are compared byte for byte
    across such changes): random columns with a nearly repeated one, a zero one and a -0.0 one."""
    rng = np.random.default_rng(m * n)
    for trial in range(20):
        V = rng.standard_normal((m, n))
        V[:, min(3, n - 1)] = V[:, 1] * 1.0001 + 1e-9 * V[:, 0]
        if trial % 3 == 0:
            V[:, 0] = 0.0
        if trial % 4 == 0:
            V[:, -1] = -0.0
        for got, want in zip(qr2_filter(V, 1e-2), _qr2_reference(V, 1e-2)):
            assert got.shape == want.shape
            assert np.array_equal(got, want) and np.array_equal(np.signbit(got), np.signbit(want))
