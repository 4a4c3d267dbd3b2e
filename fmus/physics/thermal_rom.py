"""The POD thermal reduced-order model: Crank-Nicolson on the generalised heat equation with
temperature-dependent properties (seed 2.6.2-2.6.3, (2.78)-(2.83); DESIGN section 5).

The full-order FE system is ``C(T) dT/dt + K(T) T = F(t)`` (2.78). With the nodal temperatures
expanded about a fixed reference field ``T_ref`` in the orthonormal POD basis ``Phi`` (nodes x n),
``T = T_ref + Phi a``, the Galerkin projection (premultiply by ``Phi^T``) gives

    C_r(a) da/dt + K_r(a) a = f_r(t) - g_r(a),                                   (2.79)-(2.82)
    C_r(a) = Phi^T C(T(a)) Phi,  K_r(a) = Phi^T K(T(a)) Phi,
    f_r(t) = Phi^T F(t),         g_r(a) = Phi^T K(T(a)) T_ref.

``g_r`` is the conduction of the reference field itself; it vanishes when ``T_ref`` is uniform
and K holds conduction only (a uniform field carries no flux: the rows of K sum to zero), but
the formulation keeps it so that any reference field is exact.

Time stepping (2.83) with the properties at the step's midpoint ``a_m = (a_0 + a_1)/2`` (the
second-order choice for a nonlinear system, unconditionally stable):

    C_m (a_1 - a_0)/dt + K_m (a_0 + a_1)/2 = f_mean - g_m,   that is
    (C_m/dt + K_m/2) (a_1 - a_0) = f_mean - g_m - K_m a_0,

with ``f_mean = (f_r(t_0) + f_r(t_1))/2``, solved for the increment by a fixed-point (Picard)
loop on ``a_1``: the properties are re-evaluated at the new midpoint until the change of ``a_1``
is at most ``tol`` in the 2-norm. Because the columns of ``Phi`` are orthonormal, a change of
``delta`` in ``a`` changes no nodal temperature by more than ``||delta||_2``: ``tol`` is a bound
in kelvin on every node's temperature (default :data:`TOL`).

:func:`advance` steps one communication interval in equal substeps, each loop started from the
last substeps' rates extrapolated (:func:`extrapolated_start`), and halves a substep whose loop
does not converge (the Picard map contracts by about dt times the slope of the properties).

The properties come from a property ROM (:mod:`.surrogate_eval`, trained offline) whose output
vector is laid out by :func:`pack_properties`: the row-major upper triangles of ``C_r`` and
``K_r``, then ``g_r``. Pure numpy, no FMI (DESIGN section 2).
"""
from __future__ import annotations

from functools import lru_cache
import math
from typing import Callable, NamedTuple

import numpy as np

TOL = 1e-6          # K: the fixed-point loop's bound on the change of a_1 (2-norm)
MAX_ITERATIONS = 50
MAX_HALVINGS = 4    # a substep that does not converge is retried down to 1/16 of its length


class ConvergenceError(ArithmeticError):
    """The fixed-point loop of a Crank-Nicolson step did not converge (a smaller step may)."""


def n_property_outputs(n: int) -> int:
    """Length of a packed property vector for n modes: two upper triangles and g_r."""
    return n * (n + 1) + n


@lru_cache(maxsize=16)
def _upper(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Row-major upper-triangle indices of an n x n matrix (cached: read every iteration)."""
    return np.triu_indices(n)


@lru_cache(maxsize=16)
def _symmetric_gather(n: int) -> np.ndarray:
    """(2, n, n) positions in a packed property vector of every entry of C_r and K_r (entry
    (i, j) and (j, i) both read the upper triangle's): one fancy index unpacks both matrices."""
    iu = _upper(n)
    nt = len(iu[0])
    pos = np.empty((n, n), dtype=np.intp)
    pos[iu[0], iu[1]] = np.arange(nt)
    pos[iu[1], iu[0]] = np.arange(nt)
    return np.stack([pos, pos + nt])


def pack_properties(C: np.ndarray, K: np.ndarray, g: np.ndarray) -> np.ndarray:
    """[upper(C_r) row-major, upper(K_r) row-major, g_r] (the property ROMs' output layout)."""
    iu = _upper(C.shape[-1])
    return np.concatenate([C[..., iu[0], iu[1]], K[..., iu[0], iu[1]], np.asarray(g, float)],
                          axis=-1)


def unpack_properties(y: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(C_r, K_r symmetric (..., n, n), g_r (..., n)) from a packed vector (..., n(n+1) + n)."""
    y = np.asarray(y, float)
    if y.shape[-1] != n_property_outputs(n):
        raise ValueError(f"a packed property vector of {n} modes has "
                         f"{n_property_outputs(n)} entries, got {y.shape[-1]}")
    CK = y[..., _symmetric_gather(n)]              # (..., 2, n, n)
    return CK[..., 0, :, :], CK[..., 1, :, :], y[..., n * (n + 1):]


Properties = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


def crank_nicolson_step(a0: np.ndarray, f_mean: np.ndarray, dt: float, properties: Properties,
                        tol: float = TOL, max_iterations: int = MAX_ITERATIONS,
                        a_guess: np.ndarray | None = None) -> tuple[np.ndarray, int]:
    """One step of (2.83) from ``a0`` over ``dt`` under the mean generalised load ``f_mean``;
    ``properties(a) -> (C_r, K_r, g_r)``. Returns ``(a1, iterations)``; raises
    :class:`ConvergenceError` when the fixed-point loop has not met ``tol`` (K, see the module
    docstring) after ``max_iterations`` or produced a non-finite iterate."""
    a1 = np.array(a0 if a_guess is None else a_guess, dtype=float)
    change = math.inf
    for it in range(1, max_iterations + 1):
        C, K, g = properties(0.5 * (a0 + a1))
        rhs = f_mean - g - K @ a0
        new = a0 + np.linalg.solve(C / dt + 0.5 * K, rhs)
        d = new - a1
        change = math.sqrt(float(d @ d))      # the 2-norm; not finite iff the iterate is not
        a1 = new
        if not math.isfinite(change):
            break
        if change <= tol:
            return a1, it
    raise ConvergenceError(f"Crank-Nicolson fixed point not converged after {it} iterations "
                           f"(last change {change:.3g} K, tolerance {tol:.3g} K, dt = {dt:g} s)")


# The last substeps, newest first, as rows [increment of a (n), step length]: at most two rows,
# one array (an FMU keeps it in its state and copies it at every step); None: no history
History = np.ndarray | None


def extrapolated_start(a0: np.ndarray, dt: float, history: History) -> np.ndarray | None:
    """The fixed point's start for a substep of ``dt`` from ``a0``: the coordinates' rate over
    the last two substeps (``history``) extrapolated linearly in time to the new substep's
    midpoint, or the last rate held when there is one (None: no history, start from ``a0``).
    On the Table 6.5 case at dt = 0.125 s the loop then takes 2.8 iterations a step (4.2 from
    ``a0``, 3.7 with the last rate held); the result differs only within ``tol``."""
    if history is None:
        return None
    h1 = history[0, -1]
    v1 = history[0, :-1] / h1
    if len(history) == 1:
        return a0 + v1 * dt
    h2 = history[1, -1]
    v2 = history[1, :-1] / h2       # the rates are those at the substeps' midpoints
    return a0 + (v1 + (v1 - v2) * ((h1 + dt) / (h1 + h2))) * dt


class Advance(NamedTuple):
    """What :func:`advance` did over one interval: the coordinates reached, the last substeps'
    increments and lengths (the next call's ``history``), the most fixed-point iterations any
    substep took, and the number of substeps (more than planned when some were halved)."""

    a: np.ndarray
    history: History
    iterations: int
    substeps: int


def advance(a0: np.ndarray, f_mean: np.ndarray, h: float, max_substep: float,
            properties: Properties, tol: float = TOL, history: History = None,
            halvings: int = MAX_HALVINGS) -> Advance:
    """Integrate over ``h`` under the constant mean load ``f_mean`` in equal substeps no longer
    than ``max_substep`` (:func:`substeps`). Each substep's fixed point starts from
    :func:`extrapolated_start` of the substeps before it (``history``, e.g. the previous call's;
    None: from ``a0``). A substep whose fixed point does not converge is retried as two
    halves, down to ``halvings`` levels (the contraction of the Picard loop grows with dt times
    the slope of the properties); :class:`ConvergenceError` when even the smallest does not."""
    count, dt = substeps(h, max_substep)
    a, most, done = np.asarray(a0, float), 0, 0
    for _ in range(count):
        a, history, it, n = _substep(a, f_mean, dt, properties, tol, history, halvings)
        most, done = max(most, it), done + n
    return Advance(a, history, most, done)


def _substep(a0, f_mean, dt, properties, tol, history, halvings):
    """One substep of :func:`advance`, halved recursively when its fixed point fails."""
    try:
        a1, it = crank_nicolson_step(a0, f_mean, dt, properties, tol,
                                     a_guess=extrapolated_start(a0, dt, history))
        newest = np.append(a1 - a0, dt)[None, :]
        return a1, (newest if history is None else np.vstack([newest, history[:1]])), it, 1
    except ConvergenceError:
        if halvings <= 0:
            raise
    a_half, history, it1, n1 = _substep(a0, f_mean, 0.5 * dt, properties, tol, None,
                                        halvings - 1)
    a1, history, it2, n2 = _substep(a_half, f_mean, 0.5 * dt, properties, tol, history,
                                    halvings - 1)
    return a1, history, max(it1, it2), n1 + n2


def integrate(a0: np.ndarray, f_mean: np.ndarray, dt: float, n_steps: int,
              properties: Properties, tol: float = TOL) -> np.ndarray:
    """``n_steps`` Crank-Nicolson steps of ``dt`` under loads ``f_mean`` ((n,): constant, or
    (n_steps, n): one mean per step); returns the coordinates (n_steps + 1, n), ``a0`` first.
    Each step is one :func:`advance` (started from the steps before it)."""
    f = np.broadcast_to(np.asarray(f_mean, float), (n_steps, len(a0)))
    out = np.empty((n_steps + 1, len(a0)))
    out[0] = a0
    history = None
    for k in range(n_steps):
        done = advance(out[k], f[k], dt, dt, properties, tol, history)
        out[k + 1], history = done.a, done.history
    return out


def substeps(h: float, max_substep: float) -> tuple[int, float]:
    """(count, length) of the equal substeps no longer than ``max_substep`` that make ``h``."""
    n = max(1, int(np.ceil(h / max_substep * (1.0 - 1e-12))))
    return n, h / n


def field(ref: np.ndarray, modes: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Temperatures ``ref + modes @ a`` at the rows of ``modes`` (nodes, stations or probes)."""
    return ref + modes @ a


class GroupExtremes:
    """(min, max) of the reconstructed nodal temperatures ``ref + node_modes @ a`` over each
    node group (the materials; a node may belong to several): the groups' rows are gathered
    once, so an evaluation is one product and two ``reduceat`` (it runs at every FMU step)."""

    def __init__(self, node_modes: np.ndarray, groups: list[np.ndarray]):
        sizes = [len(g) for g in groups]
        if not groups or min(sizes) == 0:
            raise ValueError(f"every node group needs a node (sizes {sizes})")
        self.modes = np.asarray(node_modes, float)[np.concatenate(groups)]
        self.starts = np.cumsum([0] + sizes[:-1])

    def __call__(self, ref: float, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        T = field(ref, self.modes, a)
        return np.minimum.reduceat(T, self.starts), np.maximum.reduceat(T, self.starts)
