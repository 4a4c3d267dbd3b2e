"""Convergence acceleration of the fixed-point iteration of one coupling group in one window.

The coupling problem of a group is x = G(x): ``x`` the group's coupling signals, ``G`` one pass of
the window with inputs derived from ``x``. Each accelerator proposes the next iterate from the
current iterate ``x`` and the result ``gx = G(x)``; residual ``r = gx - x``.

Residuals are scaled per signal by ``atol + rtol*|x|`` (fixed at the window start; ``atol`` and
``rtol`` of the signal's convergence measure in the plan) so signals of different units weigh
alike, which matters for Aitken's and IQN-ILS's inner products.

The plan's configuration types (``plan.NoAcceleration``, ``ConstantRelaxation``, ``Aitken``,
``IQNILS``) validate the parameters and ``build()`` these.

References: constant and Aitken relaxation as in Kuettler & Wall, Comput. Mech. 43 (2008);
IQN-ILS (interface quasi-Newton, inverse Jacobian from a least-squares model) as in Degroote,
Bathe & Vierendeels, Comput. Struct. 87 (2009), with optional reuse of past windows.
"""
from __future__ import annotations

import math
import os

import numpy as np


class Accelerator:
    """The interface of an accelerator, and the plain fixed point: the next iterate is G(x)."""

    def start_window(self, scale: np.ndarray):
        self.scale = scale

    def next(self, x: np.ndarray, gx: np.ndarray) -> np.ndarray:
        return gx.copy()

    def end_window(self):
        pass

    def drop_history(self):
        """Forget what was learnt in earlier windows (none here)."""

    def has_history(self) -> bool:
        """Whether :meth:`drop_history` would forget anything."""
        return False

    def state(self) -> dict:
        return {}

    def load_state(self, state: dict):
        pass


class FixedPoint(Accelerator):
    """Plain fixed point (``plan.NoAcceleration``)."""


class Relaxation(Accelerator):
    """x + omega (G(x) - x) (``plan.ConstantRelaxation``)."""

    def __init__(self, omega: float):
        self.omega = omega

    def next(self, x, gx):
        return x + self.omega * (gx - x)


class AitkenRelaxation(Accelerator):
    """Dynamic relaxation: omega_k+1 = -omega_k (r_k . (r_k+1 - r_k)) / |r_k+1 - r_k|^2
    (``plan.Aitken``)."""

    def __init__(self, omega0: float, omega_max: float = 1.0):
        self.omega0, self.omega_max = omega0, omega_max

    def start_window(self, scale):
        super().start_window(scale)
        self.omega = self.omega0
        self.r_prev = None

    def next(self, x, gx):
        r = (gx - x) / self.scale
        if self.r_prev is not None:
            dr = r - self.r_prev
            denom = float(dr @ dr)
            if denom > 0.0:
                self.omega = -self.omega * float(self.r_prev @ dr) / denom
                self.omega = float(np.clip(self.omega, -self.omega_max, self.omega_max))
        self.r_prev = r
        return x + self.omega * (gx - x)


def qr2_filter(V: np.ndarray, limit: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """QR decomposition of the columns of ``V`` that are not nearly dependent on the columns
    before them: the QR2 filter of Haelterman, Bogaers, Scheufele, Uekermann & Mehl, Comput.
    Struct. 171 (2016) (preCICE's ``QR2`` filter). The columns are orthogonalised in order by
    classical Gram-Schmidt against the kept ones, reorthogonalised once ("twice is enough":
    Giraud, Langou & Rozloznik, Comput. Math. Appl. 50 (2005), the second pass makes the
    classical scheme as orthogonal as the modified one and a nearly dependent column loses its
    orthogonality in one pass), and a column is dropped when the norm of its part orthogonal
    to the kept columns is below ``limit`` times its own norm (or is zero).

    Returns ``kept`` (indices of the kept columns, ascending), ``Q`` (m x k, orthonormal) and
    ``R`` (k x k, upper triangular) with ``V[:, kept] = Q R``. Each pass is two matrix-vector
    products (four per column instead of four per column and kept column: 0.1 ms instead of
    2 ms for 15 columns of 333 rows); no LAPACK pivoting: which columns survive does not depend
    on the BLAS kernel beyond round-off of the test itself."""
    m, n = V.shape
    Q = np.zeros((m, n))
    R = np.zeros((n, n))
    kept: list[int] = []
    for j in range(n):
        v = V[:, j].astype(float, copy=True)
        norm_v = math.sqrt(v @ v)  # correctly rounded, as np.sqrt: the same bits, one call less
        k = len(kept)
        if k:  # the two passes written out (the same products and sums, fewer calls)
            Qk = Q[:, :k]
            QkT = Qk.T
            c = QkT @ v
            v -= Qk @ c
            c2 = QkT @ v
            v -= Qk @ c2
        norm_orth = math.sqrt(v @ v)
        if norm_v == 0.0 or norm_orth < limit * norm_v or norm_orth == 0.0:
            continue
        if k:
            R[:k, k] = (c + 0.0) + c2  # the coefficients summed from zero, in pass order
        R[k, k] = norm_orth
        Q[:, k] = v / norm_orth
        kept.append(j)
    k = len(kept)
    return np.array(kept, dtype=np.intp), Q[:, :k], R[:k, :k]


def back_substitution(R: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with R x = b, ``R`` upper triangular with a nonzero diagonal."""
    x = np.zeros(len(b))
    for i in range(len(b) - 1, -1, -1):
        x[i] = (b[i] - R[i, i + 1:] @ x[i + 1:]) / R[i, i]
    return x


#: IQN-ILS's defaults, here and in the plan's ``IQNILS`` (one statement of each): the first
#: iteration's relaxation of a window without history, and the QR2 filter's limit, preCICE's
#: (QR2 with limit 1e-2 when its configuration names no filter)
INITIAL_RELAXATION = 0.5
FILTER_LIMIT = 1e-2


class InterfaceQuasiNewton(Accelerator):
    """Interface quasi-Newton with an inverse Jacobian from least squares (IQN-ILS,
    ``plan.IQNILS``).

    Columns: differences of scaled residuals V and of outputs W over this window's iterations
    (and of up to ``reuse`` earlier windows), newest first. The update solves V a = -r in the
    least-squares sense and takes x_next = G(x) + W a; the first iteration of a window without
    history uses constant relaxation ``omega0``.

    ``filter_limit`` > 0: the least squares run on the columns the QR2 filter keeps
    (:func:`qr2_filter`, newest first, so an older column nearly dependent on newer ones is the
    one dropped): nearly dependent columns (an old window's secant that a new one repeats, a
    signal whose residual is at the noise of its scale) otherwise give huge, opposite
    coefficients and a wild step. ``filter_limit`` = 0: every column, ``np.linalg.lstsq`` with
    ``rcond`` (the behaviour before the filter).
    """

    def __init__(self, omega0: float = INITIAL_RELAXATION, reuse: int = 0, rcond: float = 1e-10,
                 filter_limit: float = FILTER_LIMIT):
        self.omega0, self.reuse, self.rcond = omega0, reuse, rcond
        self.filter_limit = filter_limit
        self.old_windows: list[tuple[np.ndarray, np.ndarray]] = []
        self._old = None  # the earlier windows' columns as this window uses them (_old_columns)

    def start_window(self, scale):
        super().start_window(scale)
        self.r_prev = self.g_prev = None
        self.V: list[np.ndarray] = []
        self.W: list[np.ndarray] = []
        self._old = None

    def _old_columns(self) -> list[np.ndarray]:
        """The earlier windows' V columns rescaled by this window's scale (they are kept
        unscaled: a changed scale would otherwise mix units between the columns) and their W
        columns, each as one block, newest window first: formed once per window."""
        if self._old is None:
            self._old = ([np.column_stack([v for v, _ in self.old_windows])
                          / np.reshape(self.scale, (-1, 1)),
                          np.column_stack([w for _, w in self.old_windows])]
                         if self.old_windows else [])
        return self._old

    def next(self, x, gx):
        r = (gx - x) / self.scale
        if self.r_prev is not None:
            self.V.insert(0, r - self.r_prev)
            self.W.insert(0, gx - self.g_prev)
        self.r_prev, self.g_prev = r, gx.copy()
        old = self._old_columns()
        if not self.V and not old:
            return x + self.omega0 * (gx - x)
        V = np.column_stack(self.V + old[:1])
        W = np.column_stack(self.W + old[1:])
        if self.filter_limit <= 0.0:
            alpha = np.linalg.lstsq(V, -r, rcond=self.rcond)[0]
            return gx + W @ alpha
        kept, Q, R = qr2_filter(V, self.filter_limit)
        if not kept.size:  # every column zero: nothing to model the Jacobian with
            return x + self.omega0 * (gx - x)
        alpha = back_substitution(R, -(Q.T @ r))
        return gx + W[:, kept] @ alpha

    def end_window(self):
        if self.reuse > 0 and self.V:
            scale = np.broadcast_to(self.scale, self.V[0].shape)[:, None]
            self.old_windows.insert(0, (_frozen(np.column_stack(self.V) * scale),
                                        _frozen(np.column_stack(self.W))))
            del self.old_windows[self.reuse:]

    def drop_history(self):
        """Forget the earlier windows' columns (after an iterate they led to was refused)."""
        self.old_windows = []
        self._old = None

    def has_history(self) -> bool:
        return bool(self.old_windows)

    def state(self):
        """The reused windows' columns: read-only arrays, shared with the snapshot (taken at
        every window start, restored far less often)."""
        return {"old_windows": list(self.old_windows)}

    def load_state(self, state):
        self.old_windows = [(_frozen(v), _frozen(w)) for v, w in state.get("old_windows", [])]
        self._old = None


#: two times (or steps) are the same within this relative tolerance (predictor histories)
TIME_RTOL = 1e-9


class LinearPredictor:
    """The first iterate of a group's window from the converged values at earlier communication
    points (``plan.Predictor.LINEAR``): their linear extrapolation from the last two to the
    window's end, or, when the same window is run again (a group nested in an iterated group
    runs its window once per outer iteration), the values that window converged to last time.
    Without two earlier points it holds the window-start values. Keeps at most three points;
    the engine snapshots its :meth:`state` with the accelerators' so that a rejected window
    leaves no points of a discarded trajectory."""

    def __init__(self):
        self.points: list[tuple[float, np.ndarray]] = []  # (time, converged values), ascending

    @staticmethod
    def _same(a: float, b: float) -> bool:
        return abs(a - b) <= TIME_RTOL * max(1.0, abs(a), abs(b))

    def first_iterate(self, t: float, h: float, x: np.ndarray) -> np.ndarray:
        """The guess for window [t, t+h], whose signals are ``x`` at its start."""
        pts = self.points
        if pts and self._same(pts[-1][0], t + h):
            return pts[-1][1].copy()
        if len(pts) >= 2 and self._same(pts[-1][0], t):
            (t0, x0), (t1, x1) = pts[-2], pts[-1]
            return x1 + (x1 - x0) * (h / (t1 - t0))
        return x.copy()

    keep = 3  # points kept: the last window's two and one before (a re-run window's own)

    def converged(self, t: float, h: float, start: np.ndarray, end: np.ndarray):
        """Window [t, t+h] converged from ``start`` to ``end``."""
        pts = self.points  # ascending: the points at or after t (a discarded pass's) are last
        while pts and (pts[-1][0] >= t or self._same(pts[-1][0], t)):
            pts = pts[:-1]
        pts = pts + [(float(t), _frozen(start)), (float(t + h), _frozen(end))]  # plain floats:
        self.points = pts[-self.keep:]  # checkpoints

    def state(self) -> list:
        """The points: read-only arrays, shared with the snapshot (taken at every window
        start, restored far less often)."""
        return list(self.points)

    def load_state(self, state: list):
        self.points = [(t, _frozen(x)) for t, x in state]


#: the recurrence fit's ridge, relative: small enough that an exact recurrence extrapolates to
#: about 1e-10 of the signal's excursion (tests/master/test_coupling.py asserts 1e-6), large
#: enough for the elimination of a rank-deficient fit (a signal with fewer modes than the order)
RIDGE = 1e-10


class RecurrencePredictor(LinearPredictor):
    """The first iterate from a linear recurrence fitted to each signal's converged values at
    the last ``history`` communication points (``plan.Predictor.RECURRENCE``): per signal
    x_n = a_1 x_(n-1) + ... + a_p x_(n-p) + c, ``p = order``, by least squares (a ridge of
    ``RIDGE`` times the largest diagonal term keeps it solvable), extrapolated one window. A structure that
    rings (the fins' modes sampled at about four windows per period after a fin step) follows
    such a recurrence, with the same coefficients for a free linear response; the straight
    line of :class:`LinearPredictor`, which is the recurrence 2 x_(n-1) - x_(n-2), misses it by
    the ringing's amplitude. Per signal the recurrence is used only where its one-step residual
    over the history is below the straight line's and its guess stays within twice the
    signal's largest excursion over the history from its last value; with fewer points,
    points not equally spaced at the window's step, or a window run again, this is
    :class:`LinearPredictor`. With ``refit`` above 1 the fit is made at every ``refit``-th
    window only, the windows between extrapolated with its coefficients
    (:func:`apply_recurrence`): the fit's cost once per ``refit`` windows, a guess that
    differs by what the coefficients of a history ``refit - 1`` windows older miss.

    Plain elementwise arithmetic (no BLAS or LAPACK call), so the guess is the same on every
    CPU (the rest of a window, the accelerators' least squares and the FMUs, is not bound to
    that); accepted windows differ from another predictor's by less than the convergence
    measures."""

    def __init__(self, order: int = 6, history: int = 24, refit: int = 1):
        super().__init__()
        self.order, self.history, self.refit = order, history, refit
        self.keep = history + 1  # with the re-run window's own
        self._fit = None  # (window start it was fitted at, fit_recurrence's tuple)
        self._spaced_times = None  # (h, times) of the last history found equally spaced

    def first_iterate(self, t: float, h: float, x: np.ndarray) -> np.ndarray:
        pts = self.points
        if pts and self._same(pts[-1][0], t + h):
            return pts[-1][1].copy()
        last = pts[-self.history:]
        if (len(last) < self.history or not self._same(last[-1][0], t)
                or not self._spaced([p[0] for p in last], h)):
            return super().first_iterate(t, h, x)
        return self._guess(t, h, last)

    def _spaced(self, times: list, h: float) -> bool:
        """:func:`_equally_spaced`, checking only the newest step when the other times are
        those of the last history found equally spaced at ``h`` (a cache: no state)."""
        seen = self._spaced_times
        new = times[-2:] if seen is not None and seen[0] == h and seen[1][1:] == times[:-1] \
            else times
        if not _equally_spaced(new, h):
            return False
        self._spaced_times = (h, times)
        return True

    def _guess(self, t: float, h: float, last: list) -> np.ndarray:
        """Fitted afresh when the last fit is ``refit`` windows old (or from another step, or
        none); in between, the last fit's coefficients applied to the newest points."""
        if self.refit > 1 and self._fit is not None:
            since = (t - self._fit[0]) / h
            k = round(since)
            if 0 < k < self.refit and abs(since - k) <= TIME_RTOL * max(1.0, k) \
                    and len(self._fit[1][2]) == len(last[-1][1]):
                return apply_recurrence(np.array([p[1] for p in last[-self.order:]]),
                                        self._fit[1])
        fit = fit_recurrence(np.array([p[1] for p in last]), self.order)
        for part in fit[1:]:  # shared with snapshots (state)
            part.flags.writeable = False
        self._fit = (t, fit)
        return fit[0]

    def state(self):
        """The points (:meth:`LinearPredictor.state`) and, with ``refit`` above 1, the last fit
        (read-only arrays, never written): a window run again after its snapshot is restored
        fits, or reuses the fit, as its first run did."""
        points = super().state()
        return points if self.refit == 1 else (points, self._fit)

    def load_state(self, state):
        points, self._fit = state if isinstance(state, tuple) else (state, None)
        super().load_state(points)


def _frozen(a: np.ndarray) -> np.ndarray:
    """A read-only copy of ``a`` (``a`` itself when it is one already: a read-only float array
    that owns its data, as this makes): history that snapshots share instead of copying."""
    if (isinstance(a, np.ndarray) and a.base is None and not a.flags.writeable
            and a.dtype == np.float64):
        return a
    out = np.array(a, dtype=float)
    out.flags.writeable = False
    return out


def _equally_spaced(times: list, h: float) -> bool:
    """Every step between consecutive ``times`` (floats) is ``h`` as
    :meth:`LinearPredictor._same` compares, in one pass (plain floats: a third of the numpy
    form's 30 us for the doublet's 48 points)."""
    return all(abs((b - a) - h) <= TIME_RTOL * max(1.0, abs(b - a), abs(h))
               for a, b in zip(times, times[1:]))


def extrapolate_recurrence(values: np.ndarray, order: int,
                           compiled: bool | None = None) -> np.ndarray:
    """The next row of ``values`` (rows: equally spaced times, oldest first; columns: signals)
    from each column's fitted recurrence of ``order`` (:class:`RecurrencePredictor`), or from
    its straight line through the last two rows where that fits the rows better.

    ``compiled``: through the numba kernel (:mod:`.acceleration_numba`, the same bits), default
    when numba is installed and ``HSV_NUMBA`` is not 0; ``False``: the numpy reference below
    (about 150 numpy calls: 1.2-8 ms for the doublet's 333 signals on the loaded 2-core machine,
    against 0.18-0.26 ms compiled, measured side by side; the first compiled fit on a machine
    compiles for about 8 s, later processes load numba's cache in about 1 s)."""
    return fit_recurrence(values, order, compiled)[0]


def fit_recurrence(values: np.ndarray, order: int, compiled: bool | None = None) -> tuple:
    """:func:`extrapolate_recurrence`'s guess with the fit that made it, for
    :func:`apply_recurrence` in later windows: (guess, coefficients (order + 1, signals) of
    the scaled signals, whether the recurrence fits better than the line (signals), the last
    row and the scale the fit's signals are taken about)."""
    kernel = _recurrence_kernel() if compiled is None or compiled else None
    if compiled and kernel is None:
        raise ImportError("the compiled recurrence fit needs numba and HSV_NUMBA not 0")
    if kernel is not None:
        return kernel(np.ascontiguousarray(values, dtype=float), int(order), RIDGE)
    return _fit_recurrence_numpy(values, order)


def apply_recurrence(recent: np.ndarray, fit: tuple, compiled: bool | None = None) -> np.ndarray:
    """The next row after ``recent`` (the last ``order`` rows or more, oldest first) by the
    coefficients of ``fit`` (:func:`fit_recurrence`, from an earlier history), in the frame
    that fit took its signals about (its last row and scale): where the recurrence fitted
    better than the line and its guess stays within twice the fitted history's largest
    excursion from that last row, the recurrence, else the straight line through the last two
    rows. Elementwise, in the order of the fit's own guess (the same bits on every CPU)."""
    kernel = _recurrence_kernel(_apply=True) if compiled is None or compiled else None
    if compiled and kernel is None:
        raise ImportError("the compiled recurrence fit needs numba and HSV_NUMBA not 0")
    _, coef, better, last, scale = fit
    if kernel is not None:
        return kernel(np.ascontiguousarray(recent, dtype=float), coef, better, last, scale)
    order = len(coef) - 1
    y = (recent[-order:] - last) / np.where(scale > 0.0, scale, 1.0)
    fitted = y[-1] * coef[0]
    for k in range(1, order):
        fitted += y[-1 - k] * coef[k]
    fitted += 1.0 * coef[order]
    use = better & (np.abs(fitted) <= 2.0)
    return last + scale * np.where(use, fitted, 2.0 * y[-1] - y[-2])


_KERNEL = None  # the compiled fit and apply, False when numba is missing (_recurrence_kernel)


def _recurrence_kernel(_apply: bool = False):
    """The compiled fit (``_apply``: the compiled :func:`apply_recurrence`), or None (numba not
    installed, or ``HSV_NUMBA=0`` in the environment, read at every call as the aero FMUs read
    it)."""
    global _KERNEL
    if os.environ.get("HSV_NUMBA", "1").strip() == "0":
        return None
    if _KERNEL is None:
        try:
            from .acceleration_numba import apply_recurrence, fit_recurrence
        except ImportError:
            _KERNEL = False
        else:
            _KERNEL = (fit_recurrence, apply_recurrence)
            # compiled (or read from numba's cache) together, at the first fit
            tiny = np.zeros(2)
            apply_recurrence(np.zeros((3, 2)), np.zeros((3, 2)), tiny > 0.0, tiny, tiny)
    return _KERNEL[_apply] if _KERNEL else None


def _fit_recurrence_numpy(values: np.ndarray, order: int) -> tuple:
    """:func:`fit_recurrence` in numpy: the reference."""
    last = values[-1]
    dev = values - last  # about the last value, scaled to 1: the ridge is then scale-free
    scale = np.max(np.abs(dev), axis=0)
    y = dev / np.where(scale > 0.0, scale, 1.0)
    n, q = len(y), order + 1
    # regressors (y_(j-1) ... y_(j-p), 1) of the rows j = order ... n-1 and of the guess, j = n
    reg = np.empty((n - order + 1, y.shape[1], q))
    for i in range(1, order + 1):
        reg[:, :, i - 1] = y[order - i:n + 1 - i]
    reg[:, :, order] = 1.0
    target = y[order:]
    gram, rhs = _normal_equations(y, order)
    ridge = RIDGE * np.maximum(1.0, np.max(np.diagonal(gram, axis1=1, axis2=2), axis=1))
    gram[:, np.arange(q), np.arange(q)] += ridge[:, None]
    coef = _solve_spd(gram, rhs)
    fitted = reg[..., 0] * coef[:, 0]
    for k in range(1, q):
        fitted += reg[..., k] * coef[:, k]
    # the one-step misfit over the history, the recurrence's and the line's (largest: exact)
    fit = np.max(np.abs(fitted[:-1] - target), axis=0)
    line = np.max(np.abs(2.0 * y[order - 1:n - 1] - y[order - 2:n - 2] - target), axis=0)
    guess = fitted[-1]
    # an overfitted recurrence (a step inside the history) can extrapolate far outside what the
    # signal did: beyond twice its largest excursion from the last value, take the line
    better = fit < line
    use = better & (np.abs(guess) <= 2.0)
    return (last + scale * np.where(use, guess, 2.0 * y[-1] - y[-2]), np.ascontiguousarray(coef.T),
            better, last.astype(float), scale.astype(float))


def _normal_equations(y: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """The least-squares normal equations of every column's recurrence (regressors y_(j-1) ...
    y_(j-p), 1 for the rows j = order ... n-1), stacked (signals, q, q) and (signals, q): each
    entry a sum of lagged products y_a y_(a+d), read off running sums of those products (one
    per lag instead of one product per entry and row; sequential sums, the same on every CPU)."""
    n, m, q = len(y), len(y) - order, order + 1
    zero = np.zeros((1, y.shape[1]))
    run = [np.concatenate([zero, np.cumsum(y[:n - d] * y[d:], axis=0)]) for d in range(q)]
    run_y = np.concatenate([zero, np.cumsum(y, axis=0)])
    gram = np.empty((y.shape[1], q, q))
    rhs = np.empty((y.shape[1], q))
    for i in range(order):  # regressor i is y_(j-1-i), over a = j-1-i = order-1-i ... n-2-i
        for k in range(i, order):  # y_(j-1-k) y_(j-1-i): lag k-i from a = order-1-k
            gram[:, i, k] = gram[:, k, i] = run[k - i][n - 1 - k] - run[k - i][order - 1 - k]
        gram[:, i, order] = gram[:, order, i] = run_y[n - 1 - i] - run_y[order - 1 - i]
        rhs[:, i] = run[i + 1][n - 1 - i] - run[i + 1][order - 1 - i]
    gram[:, order, order] = m
    rhs[:, order] = run_y[n] - run_y[order]
    return gram, rhs


def _solve_spd(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with a[s] x[s] = b[s] for a stack of symmetric positive definite matrices, by Gaussian
    elimination (no pivoting needed) in elementwise operations: the same bits on every CPU,
    unlike a LAPACK kernel."""
    a, b = a.copy(), b.copy()
    n = a.shape[-1]
    for j in range(n - 1):
        f = a[:, j + 1:, j] / a[:, j, j][:, None]
        a[:, j + 1:, j:] -= f[:, :, None] * a[:, None, j, j:]
        b[:, j + 1:] -= f * b[:, j, None]
    x = np.empty_like(b)
    for i in reversed(range(n)):
        acc = b[:, i].copy()
        for k in range(i + 1, n):
            acc -= a[:, i, k] * x[:, k]
        x[:, i] = acc / a[:, i, i]
    return x
