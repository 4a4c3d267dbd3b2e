"""Dormand-Prince 5(4) with error control over one interval: the method of Matlab's ode45, which
the seed integrates the rigid body with (Klock 2017, section 4.3.1).

:func:`integrate_interval` is ``scipy.integrate.RK45`` (scipy 1.17) stepped until it lands on the
interval's end, operation for operation: the same tableau, stage sums (``np.dot`` of the stage
matrix), error norm (RMS of the embedded error over ``atol + max(|y|, |y_new|) rtol``), step-size
controller (safety 0.9, factor limits 0.2 and 10, no growth after a rejection), initial-step
choice (Hairer, Norsett and Wanner, II.4) and smallest-step test, so its results are RK45's bit
for bit (tested against it). What it leaves out is RK45's per-call set-up, argument checks and
function wrappers, and its dense output, which a step of a co-simulation does not use: for the
6-DOF FMU's one or two RK steps per communication step that set-up cost as much as the steps.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["integrate_interval", "StepSizeError"]

# Dormand-Prince 5(4) (Dormand and Prince 1980), as scipy.integrate.RK45 holds it
_C = np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1])
_A = np.array([
    [0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
])
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E = np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
_STAGES = 6
# per stage s: the weights _A[s, :s] (views, as the step indexed them) and the node as a float
_A_ROWS = tuple(_A[s, :s] for s in range(_STAGES))
_C_F = tuple(float(c) for c in _C)
_ERROR_EXPONENT = -1 / (4 + 1)   # the embedded error estimate is of order 4
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_EPS = np.finfo(float).eps


class StepSizeError(RuntimeError):
    """The controller asked for a step below the spacing of the floating-point times."""


def _rms(x):
    """RMS of a real vector: ``np.linalg.norm(x) / sqrt(n)``, with norm's own arithmetic
    (``sqrt(x.dot(x))``, the same bits) without its dispatch."""
    return math.sqrt(x.dot(x)) / x.size ** 0.5


def initial_step(fun, t0, y0, t_bound, f0, rtol, atol):
    """A first step size for the interval (Hairer, Norsett and Wanner, Solving ODEs I, II.4),
    as RK45 chooses it when it is given none (one more evaluation of ``fun``)."""
    interval_length = abs(t_bound - t0)
    if interval_length == 0.0:
        return 0.0
    scale = atol + np.abs(y0) * rtol
    d0, d1 = _rms(y0 / scale), _rms(f0 / scale)
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    h0 = min(h0, interval_length)
    f1 = fun(t0 + h0, y0 + h0 * f0)
    d2 = _rms((f1 - f0) / scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 5)
    return min(100 * h0, h1, interval_length)


def _rk_step(fun, t, y, f, h, K):
    """One Dormand-Prince step of ``h`` from (t, y) with f = fun(t, y); stages into ``K``."""
    K[0] = f
    for s in range(1, _STAGES):
        dy = np.dot(K[:s].T, _A_ROWS[s]) * h
        K[s] = fun(t + _C_F[s] * h, y + dy)
    y_new = y + h * np.dot(K[:-1].T, _B)
    f_new = fun(t + h, y_new)
    K[-1] = f_new
    return y_new, f_new


def integrate_interval(fun, t, y, t_bound, *, rtol, atol, first_step=None, max_steps=5000):
    """Integrate ``y' = fun(t, y)`` (``fun`` returns a float array) from ``t`` to ``t_bound > t``.

    ``rtol`` below 100 machine epsilons is raised to it (as RK45 does, without its warning);
    ``atol`` scalar or per component. ``first_step`` (0 < first_step <= t_bound - t) or None:
    :func:`initial_step`. Returns ``(y(t_bound), h_abs, n)``: the step size the controller
    proposes next and the number of accepted steps. Raises :class:`StepSizeError`, or
    RuntimeError after ``max_steps`` accepted steps short of ``t_bound``.
    """
    rtol = max(rtol, 100 * _EPS)
    atol = np.asarray(atol)
    f = fun(t, y)
    h_abs = (initial_step(fun, t, y, t_bound, f, rtol, atol) if first_step is None
             else first_step)
    K = np.empty((_STAGES + 1, y.size))
    n = 0
    while True:
        min_step = 10 * abs(math.nextafter(t, math.inf) - t)
        if h_abs < min_step:
            h_abs = min_step
        rejected = False
        while True:
            if h_abs < min_step:
                raise StepSizeError(f"the step size fell below the spacing of the times at "
                                    f"t = {t!r} s")
            t_new = t + h_abs
            if t_new - t_bound > 0:
                t_new = t_bound
            h = t_new - t
            h_abs = np.abs(h)
            y_new, f_new = _rk_step(fun, t, y, f, h, K)
            scale = atol + np.maximum(np.abs(y), np.abs(y_new)) * rtol
            error_norm = _rms(np.dot(K.T, _E) * h / scale)
            if error_norm < 1:
                factor = (_MAX_FACTOR if error_norm == 0
                          else min(_MAX_FACTOR, _SAFETY * error_norm ** _ERROR_EXPONENT))
                h_abs *= min(1, factor) if rejected else factor
                break
            h_abs *= max(_MIN_FACTOR, _SAFETY * error_norm ** _ERROR_EXPONENT)
            rejected = True
        t, y, f = t_new, y_new, f_new
        n += 1
        if t - t_bound >= 0:
            return y, float(h_abs), n
        if n >= max_steps:
            raise RuntimeError(f"more than max_steps = {max_steps} steps were needed to reach "
                               f"t = {t_bound!r} s (stopped at t = {t!r} s)")
