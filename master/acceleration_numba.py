"""The recurrence predictor's fit (:func:`.acceleration.extrapolate_recurrence`) compiled with
numba: the same operations in the same order per signal as the numpy reference, so the same
bits (numba without ``fastmath`` neither reassociates nor fuses a multiply and an add;
tests/master/test_recurrence_kernel.py asserts equality to the bit on random and ringing
signals). Every loop nest runs over the signals innermost, which are independent: the compiler
vectorises across them without changing any one signal's arithmetic. Imports numba:
:mod:`.acceleration` loads this module only when numba is installed and ``HSV_NUMBA`` is not
0, at the first fit (compiled once per machine, then read from numba's cache next to this
file)."""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def _max_nan(a, b):
    """max(a, b) as ``np.max`` reduces: a NaN, once met, stays."""
    return b if (b > a or b != b) and a == a else a


@numba.njit(cache=True)
def _scaled(values):
    """The last row, each column's largest excursion from it, and the rows about the last,
    scaled to 1 (a zero excursion left unscaled)."""
    n, m = values.shape
    last = values[n - 1].copy()
    scale = np.zeros(m)
    for j in range(n):
        for s in range(m):
            scale[s] = _max_nan(scale[s], abs(values[j, s] - last[s]))
    y = np.empty((n, m))
    for j in range(n):
        for s in range(m):
            y[j, s] = (values[j, s] - last[s]) / (scale[s] if scale[s] > 0.0 else 1.0)
    return last, scale, y


@numba.njit(cache=True)
def _normal_equations(y, order):
    """:func:`.acceleration._normal_equations`, laid out (q, q, signals) and (q, signals): the
    running sums of the lagged products (numpy's cumsum with a zero in front), differenced.
    One lag's running sums at a time in a buffer of (rows + 1, signals), read off before the
    next lag's overwrite them: the same sums in the same order as all lags' at once, in a
    buffer the cache holds (the doublet's 205 signals over 48 windows: 80 kB instead of 1 MB)."""
    n, m = y.shape
    q = order + 1
    run = np.empty((n + 1, m))
    gram = np.empty((q, q, m))
    rhs = np.empty((q, m))
    for d in range(q):
        for s in range(m):
            run[0, s] = 0.0
            run[1, s] = y[0, s] * y[d, s]
        for a in range(1, n - d):
            for s in range(m):
                run[a + 1, s] = run[a, s] + y[a, s] * y[a + d, s]
        for i in range(order - d):  # lag d = k - i: the entries (i, i + d)
            k = i + d
            for s in range(m):
                gram[i, k, s] = gram[k, i, s] = run[n - 1 - k, s] - run[order - 1 - k, s]
        if d > 0:  # rhs[i] is lag i + 1
            for s in range(m):
                rhs[d - 1, s] = run[n - d, s] - run[order - d, s]
    for s in range(m):
        run[0, s] = 0.0
        run[1, s] = y[0, s]
    for a in range(1, n):
        for s in range(m):
            run[a + 1, s] = run[a, s] + y[a, s]
    for i in range(order):
        for s in range(m):
            gram[i, order, s] = gram[order, i, s] = run[n - 1 - i, s] - run[order - 1 - i, s]
    for s in range(m):
        gram[order, order, s] = n - order
        rhs[order, s] = run[n, s] - run[order, s]
    return gram, rhs


@numba.njit(cache=True)
def _add_ridge(gram, ridge_rel):
    """``ridge_rel`` times max(1, the largest diagonal term) on each diagonal, in place."""
    q, _, m = gram.shape
    for s in range(m):
        top = 0.0
        for i in range(q):
            top = _max_nan(top, gram[i, i, s])  # >= 0 (or NaN): as np.max of the diagonal
        ridge = ridge_rel * (top if top > 1.0 or top != top else 1.0)
        for i in range(q):
            gram[i, i, s] += ridge


@numba.njit(cache=True)
def _solve_spd(a, b):
    """:func:`.acceleration._solve_spd` on (q, q, signals) and (q, signals), in place of both;
    returns x (q, signals). Column j below the diagonal, once eliminated, is never read again:
    it is left as it is (the reference's zeros there do not enter x)."""
    q, _, m = a.shape
    f = np.empty(m)
    for j in range(q - 1):
        for i in range(j + 1, q):
            for s in range(m):
                f[s] = a[i, j, s] / a[j, j, s]
            for k in range(j + 1, q):
                for s in range(m):
                    a[i, k, s] -= f[s] * a[j, k, s]
            for s in range(m):
                b[i, s] -= f[s] * b[j, s]
    x = np.empty((q, m))
    for i in range(q - 1, -1, -1):
        for s in range(m):
            f[s] = b[i, s]
        for k in range(i + 1, q):
            for s in range(m):
                f[s] -= a[i, k, s] * x[k, s]
        for s in range(m):
            x[i, s] = f[s] / a[i, i, s]
    return x


@numba.njit(cache=True)
def fit_recurrence(values, order, ridge_rel):
    """:func:`.acceleration.fit_recurrence` (``ridge_rel``: its ``RIDGE``): the guess, the
    coefficients (q, signals), which signals take the recurrence, the last row and the scale."""
    n, m = values.shape
    rows = n - order
    last, scale, y = _scaled(values)
    gram, rhs = _normal_equations(y, order)
    _add_ridge(gram, ridge_rel)
    coef = _solve_spd(gram, rhs)
    fit = np.zeros(m)   # the largest one-step misfit over the history: the recurrence's
    line = np.zeros(m)  # and the straight line's
    fitted = np.empty(m)
    for r in range(rows + 1):  # the fit rows, then the guess's
        for s in range(m):
            fitted[s] = y[order - 1 + r, s] * coef[0, s]
        for k in range(1, order):
            for s in range(m):
                fitted[s] += y[order - 1 - k + r, s] * coef[k, s]
        for s in range(m):
            fitted[s] += 1.0 * coef[order, s]
        if r < rows:
            for s in range(m):
                target = y[order + r, s]
                fit[s] = _max_nan(fit[s], abs(fitted[s] - target))
                line[s] = _max_nan(line[s], abs(2.0 * y[order - 1 + r, s] - y[order - 2 + r, s]
                                                - target))
    out = np.empty(m)
    better = np.empty(m, dtype=np.bool_)
    for s in range(m):
        better[s] = fit[s] < line[s]
        use = better[s] and abs(fitted[s]) <= 2.0
        out[s] = last[s] + scale[s] * (fitted[s] if use else 2.0 * y[n - 1, s] - y[n - 2, s])
    return out, coef, better, last, scale


@numba.njit(cache=True)
def extrapolate_recurrence(values, order, ridge_rel):
    """:func:`.acceleration.extrapolate_recurrence` (``ridge_rel``: its ``RIDGE``)."""
    return fit_recurrence(values, order, ridge_rel)[0]


@numba.njit(cache=True)
def apply_recurrence(recent, coef, better, last, scale):
    """:func:`.acceleration.apply_recurrence` on a fit's parts, ``recent`` its last ``order``
    rows or more."""
    n, m = recent.shape
    order = coef.shape[0] - 1
    y = np.empty((order, m))
    for j in range(order):
        for s in range(m):
            y[j, s] = (recent[n - order + j, s] - last[s]) / (scale[s] if scale[s] > 0.0 else 1.0)
    out = np.empty(m)
    for s in range(m):
        fitted = y[order - 1, s] * coef[0, s]
        for k in range(1, order):
            fitted += y[order - 1 - k, s] * coef[k, s]
        fitted += 1.0 * coef[order, s]
        use = better[s] and abs(fitted) <= 2.0
        out[s] = last[s] + scale[s] * (fitted if use else 2.0 * y[order - 1, s] - y[order - 2, s])
    return out
