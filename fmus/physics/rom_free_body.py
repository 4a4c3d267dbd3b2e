"""The free main body of the structural ROM, seed (Klock 2017) (2.84)-(2.88).

Pure numpy/scipy on plain arrays, with a small state dataclass that an FMU can deep-copy
(``state.copy()`` or :func:`copy.deepcopy`) for ``fmi2GetFMUstate``.  The step functions never
modify the state they are given: they return a new one, so the interface loop of seed Table 4.1
can re-run a step from the same state as often as it likes.  The input checks are
:mod:`.rom_inputs`, the parts of the seed's three-level scheme both bodies share
:mod:`.rom_three_level`.

The exact step
--------------
Mass-normalised Ritz/modal coordinates ``eta`` (``Phi^T M Phi = I``)::

    eta'' + C eta' + k eta = f(t),        f = Phi^T F,   C = diag(2 zeta_j omega_j) by default

``k`` (n x n, or its diagonal) may change from one communication step to the next (thermal
softening: ``k(c)`` from the thermal mode coordinates); within a step ``k`` and ``C`` are held and
``f`` is either held (zero-order hold) or varies linearly from the step's start value to its end
value (first-order hold).

*Scheme: exact discretisation.*  With ``y = [eta; h eta']`` and ``s = t/h`` the system is
``dy/ds = A y + B h^2 f``, ``A = [[0, I], [-k h^2, -C h]]``, ``B = [0; I]``; for
``f = f0 + s (f1 - f0)`` its exact solution over the step is
``y(1) = e^A y(0) + Gamma0 h^2 f0 + Gamma1 h^2 (f1 - f0)``.  When ``k`` is symmetric and ``C`` is
diagonal in the eigenbasis of ``k`` (no damping, modal or Rayleigh damping) the three matrices are
the modal closed form: per mode ``cos x``, ``sin x / x``, ``(1 - cos x)/x^2``, ``(x - sin x)/x^3``
with ``x = w h`` for an undamped mode (series near ``x = 0``, cosh/sinh for a negative stiffness),
the 4x4 matrix exponential below for a damped one, transformed back with the eigenvectors.
Otherwise (non-proportional damping, e.g. reference-mode damping ``diag(2 zeta w)`` with a
thermally coupled ``k``) they come from one exponential of the augmented (4n x 4n) matrix
``[[A, B, 0], [0, 0, I], [0, 0, 0]]`` (Van Loan).  Consequences: no stability or step-size limit,
no numerical damping or period error, the energy of a free undamped oscillation conserved to
round-off (~1e-15 per step measured), singular ``k`` (rigid or near-rigid modes) allowed, and the
result exact whenever the force really is held or linear over the step.  When ``f`` is a smooth
signal sampled at the step boundaries the only error is the hold: first order in ``h`` for the
zero-order hold, second order for the linear hold.  The matrices are computed once per distinct
``(k, C, h)`` and cached, so repeated interface iterations over the same step, or steps with an
unchanged stiffness, cost two small matrix-vector products.  The seed integrated the main body with
ode45 (section 4.3.1); for this linear system the exact step is the limit of that.

Coupled to sub-bodies: the three-level scheme
---------------------------------------------
A main body that receives the sub-bodies' interface forces (2.118) is integrated by the seed's
three-level scheme (2.106)-(2.116) instead (:func:`free_body_three_level_step`), the scheme of its
sub-bodies (:mod:`.rom_sub_body`): the converged interface iteration is then the three-level
scheme of the assembled structure, stable and conserving its invariant.  Holding the interface
force over the exact step couples two different discretisations and gains energy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .rom_inputs import as_scalar, as_square, as_vector
from .rom_three_level import backward_rate, start_level, three_level_energy

__all__ = [
    "FreeBodyState", "free_body_initial_state", "free_body_step", "free_body_acceleration",
    "free_body_energy", "free_body_propagator", "modal_damping",
    "FreeBodyLevels", "free_body_levels_initial", "free_body_three_level_step",
    "free_body_three_level_advance",
    "free_body_levels_energy",
]


def modal_damping(omega, zeta):
    """Diagonal of the modal damping matrix, ``2 zeta_j omega_j`` (for ``c`` in :func:`free_body_step`).

    ``omega`` (rad/s) are the reference frequencies; with a thermally updated ``k`` the damping is
    kept at the reference values (a modelling choice: the seed gives no damping model).
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    zeta = np.broadcast_to(np.asarray(zeta, dtype=float), omega.shape)
    as_vector("omega", omega, omega.size)
    as_vector("zeta", zeta, omega.size)
    return 2.0 * zeta * omega


@dataclass
class FreeBodyState:
    """State of the free main body in mass-normalised modal coordinates.

    ``t`` time (s); ``eta`` (n,) modal amplitudes; ``eta_dot`` (n,) their rates; ``f`` (n,) the
    generalised force at ``t`` (the end value of the last step: the default start value of the next
    linear-hold step).  The exact step needs no earlier time levels.
    """

    t: float
    eta: np.ndarray
    eta_dot: np.ndarray
    f: np.ndarray

    @property
    def n_modes(self) -> int:
        return int(self.eta.size)

    def copy(self) -> "FreeBodyState":
        return FreeBodyState(float(self.t), self.eta.copy(), self.eta_dot.copy(), self.f.copy())


def free_body_initial_state(eta0, eta_dot0=None, f0=None, t0=0.0) -> FreeBodyState:
    """Initial state; ``eta_dot0`` and ``f0`` default to zeros of the size of ``eta0``."""
    eta0 = np.atleast_1d(np.asarray(eta0, dtype=float))
    n = eta0.size
    if n == 0:
        raise ValueError("eta0 must hold at least one mode; got an empty array")
    eta0 = as_vector("eta0", eta0, n)
    eta_dot0 = np.zeros(n) if eta_dot0 is None else as_vector("eta_dot0", eta_dot0, n)
    f0 = np.zeros(n) if f0 is None else as_vector("f0", f0, n)
    return FreeBodyState(as_scalar("t0", t0), eta0, eta_dot0, f0)


@dataclass(frozen=True)
class _Propagator:
    n: int
    h: float
    method: str          # "modal" (closed form in the eigenbasis of k) or "expm"
    phi: np.ndarray      # (2n, 2n) e^A in the scaled variables y = [eta; h eta']
    gamma0: np.ndarray   # (2n, n) response to a held (scaled) input
    gamma1: np.ndarray   # (2n, n) response to a unit-slope ramp of the (scaled) input


_PROP_CACHE: dict = {}
_PROP_CACHE_MAX = 32
_SERIES_TERMS = 14


def _undamped_functions(z):
    """``C = cos(x)``, ``S1 = sin(x)/x``, ``S2 = (1 - cos x)/x^2``, ``S3 = (x - sin x)/x^3`` of
    ``x = sqrt(z)``, ``z = lambda h^2`` (any sign: cosh/sinh for z < 0), i.e.
    ``sum_j (-z)^j/(2j + k)!`` for k = 0..3; the series is used for ``|z| < 0.5`` (no cancellation)."""
    z = np.asarray(z, dtype=float)
    out = [np.empty_like(z) for _ in range(4)]
    small = np.abs(z) < 0.5
    if np.any(small):
        zs = z[small]
        for kk in range(4):
            term = np.full_like(zs, 1.0 / math.factorial(kk))
            acc = term.copy()
            for j in range(1, _SERIES_TERMS):
                term = term * (-zs) / ((2 * j + kk - 1) * (2 * j + kk))
                acc += term
            out[kk][small] = acc
    pos = (~small) & (z > 0)
    if np.any(pos):
        x = np.sqrt(z[pos])
        out[0][pos] = np.cos(x)
        out[1][pos] = np.sin(x) / x
        out[2][pos] = 2.0 * np.sin(0.5 * x) ** 2 / (x * x)
        out[3][pos] = (x - np.sin(x)) / x**3
    neg = (~small) & (z < 0)
    if np.any(neg):
        y = np.sqrt(-z[neg])
        out[0][neg] = np.cosh(y)
        out[1][neg] = np.sinh(y) / y
        out[2][neg] = 2.0 * np.sinh(0.5 * y) ** 2 / (y * y)
        out[3][neg] = (np.sinh(y) - y) / y**3
    return out


def _augmented_expm(a, b_cols):
    """Blocks (e^a, Gamma0, Gamma1) of expm([[a, B, 0], [0, 0, I], [0, 0, 0]]) (Van Loan)."""
    n2, n = a.shape[0], b_cols.shape[1]
    Z = np.zeros((n2 + 2 * n, n2 + 2 * n))
    Z[:n2, :n2] = a
    Z[:n2, n2:n2 + n] = b_cols
    Z[n2:n2 + n, n2 + n:] = np.eye(n)
    E = sla.expm(Z)
    return E[:n2, :n2], E[:n2, n2:n2 + n], E[:n2, n2 + n:]


def free_body_propagator(k, c, dt):
    """The exact one-step matrices for ``eta'' + c eta' + k eta = f`` over ``dt`` (cached).

    Returns an object with ``phi``, ``gamma0``, ``gamma1`` and ``method`` such that, with
    ``y = [eta; dt eta']``, ``y1 = phi y0 + gamma0 dt^2 f0 + gamma1 dt^2 (f1 - f0)`` for ``f``
    linear from ``f0`` to ``f1``.  ``k``: (n, n) or its diagonal (n,); ``c``: likewise, or None.

    ``method == "modal"`` when ``k`` is symmetric and ``c`` is diagonal in the eigenbasis ``V`` of
    ``k`` (no damping, modal or Rayleigh damping): each mode ``q_j`` has the closed form of
    :func:`_undamped_functions` (``z_j = lambda_j h^2``; accurate to a few ulps for any ``w h``,
    ``lambda = 0`` and ``lambda < 0``), or, if damped, the exponential of its own
    4x4 augmented matrix; then ``phi = diag(V, V) P diag(V, V)^T``.  Otherwise
    (non-proportional damping, non-symmetric ``k``) ``method == "expm"``: the exponential of the
    full 4n x 4n augmented matrix (Van Loan).  The closed form matters for long undamped runs:
    Pade-and-squaring round-off makes the energy of a free oscillation drift by ~1e-14 (w h)^2
    per step (measured 6e-13 per step at w h = 31), the closed form by ~1e-15.
    """
    n = int(np.shape(k)[0]) if np.ndim(k) >= 1 else 1
    k = as_square("k", k, n)
    c = np.zeros((n, n)) if c is None else as_square("c", c, n)
    dt = as_scalar("dt", dt, positive=True)
    key = (n, dt, k.tobytes(), c.tobytes())
    prop = _PROP_CACHE.get(key)
    if prop is not None:
        return prop
    h = float(dt)
    kmax = max(np.abs(k).max(), np.finfo(float).tiny)
    prop = None
    if np.allclose(k, k.T, rtol=0.0, atol=1e-13 * kmax):
        lam, V = np.linalg.eigh(0.5 * (k + k.T))
        cm = V.T @ c @ V
        cdiag = np.diag(cm).copy()
        off = cm - np.diag(cdiag)
        cscale = np.abs(c).max()
        if cscale == 0.0 or np.abs(off).max() <= 1e-12 * cscale:
            z = lam * h * h
            P = np.zeros((2, 2, n))        # P[a, b, j]: per-mode 2x2 blocks in scaled variables
            g0 = np.zeros((2, n))
            g1 = np.zeros((2, n))
            und = cdiag == 0.0
            if np.any(und):
                C0, S1, S2, S3 = _undamped_functions(z[und])
                P[0, 0, und], P[0, 1, und] = C0, S1
                P[1, 0, und], P[1, 1, und] = -z[und] * S1, C0
                g0[0, und], g0[1, und] = S2, S1
                g1[0, und], g1[1, und] = S3, S2
            for j in np.flatnonzero(~und):
                a = np.array([[0.0, 1.0], [-z[j], -cdiag[j] * h]])
                e, G0, G1 = _augmented_expm(a, np.array([[0.0], [1.0]]))
                P[:, :, j], g0[:, j], g1[:, j] = e, G0[:, 0], G1[:, 0]
            VT = V.T
            blk = lambda v: (V * v) @ VT
            phi = np.block([[blk(P[0, 0]), blk(P[0, 1])], [blk(P[1, 0]), blk(P[1, 1])]])
            gamma0 = np.vstack((blk(g0[0]), blk(g0[1])))
            gamma1 = np.vstack((blk(g1[0]), blk(g1[1])))
            prop = _Propagator(n, h, "modal", phi, gamma0, gamma1)
    if prop is None:
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.eye(n)
        a[n:, :n] = -k * h * h
        a[n:, n:] = -c * h
        b = np.vstack((np.zeros((n, n)), np.eye(n)))   # B = [0; I] on the scaled input h^2 f
        e, G0, G1 = _augmented_expm(a, b)
        prop = _Propagator(n, h, "expm", e, G0, G1)
    if len(_PROP_CACHE) >= _PROP_CACHE_MAX:
        _PROP_CACHE.pop(next(iter(_PROP_CACHE)))
    _PROP_CACHE[key] = prop
    return prop


def free_body_step(state: FreeBodyState, dt, f, k, *, c=None, f_end=None) -> FreeBodyState:
    """Advance the free main body (2.88) (with damping) exactly over one step of length ``dt``.

    Parameters
    ----------
    state : :class:`FreeBodyState` at the step's start (not modified).
    dt : step length, s (> 0).
    f : (n,) generalised force ``Phi^T F`` at the step's start (units of Phi^T F).
    k : (n, n) generalised stiffness, or (n,) its diagonal ``omega^2``; held over the step.
    c : (n, n) generalised damping, (n,) its diagonal (see :func:`modal_damping`), or None (none).
    f_end : (n,) force at the step's end for a linear variation over the step; None holds ``f``.

    Returns the state at ``t + dt`` (``state.f`` = the end value of the force).
    """
    n = state.n_modes
    h = as_scalar("dt", dt, positive=True)
    f0 = as_vector("f", f, n)
    f1 = f0 if f_end is None else as_vector("f_end", f_end, n)
    K = as_square("k", k, n)
    C = np.zeros((n, n)) if c is None else as_square("c", c, n)
    prop = free_body_propagator(K, C, h)
    y0 = np.concatenate((state.eta, h * state.eta_dot))
    y1 = prop.phi @ y0 + prop.gamma0 @ (h * h * f0)
    if f_end is not None:
        y1 += prop.gamma1 @ (h * h * (f1 - f0))
    return FreeBodyState(state.t + h, y1[:n].copy(), y1[n:] / h, f1.copy())


def free_body_acceleration(state: FreeBodyState, k, c=None, f=None):
    """``eta'' = f - c eta' - k eta`` at the state's time (``f`` defaults to ``state.f``)."""
    n = state.n_modes
    K = as_square("k", k, n)
    C = np.zeros((n, n)) if c is None else as_square("c", c, n)
    f = state.f if f is None else as_vector("f", f, n)
    return f - C @ state.eta_dot - K @ state.eta


def free_body_energy(state: FreeBodyState, k):
    """Mechanical energy per unit generalised mass, ``eta'.eta'/2 + eta.k.eta/2`` (symmetric part of k)."""
    K = as_square("k", k, state.n_modes)
    return 0.5 * float(state.eta_dot @ state.eta_dot) + 0.25 * float(state.eta @ (K + K.T) @ state.eta)


# --------------------------------------------------------------------------------------------
# coupled to sub-bodies: the three-level scheme (2.106)-(2.116) on (2.88)
# --------------------------------------------------------------------------------------------

@dataclass
class FreeBodyLevels:
    """Time levels of the free main body integrated by the three-level scheme.

    ``t`` time of level n; ``dt`` the level spacing; (n,) ``eta`` = eta(n), ``eta_prev`` =
    eta(n-1); ``f`` = f(n), ``f_prev`` = f(n-1), the generalised forces that are averaged over the
    three levels (external loads given at the levels, e.g. aerodynamic).
    """

    t: float
    dt: float
    eta: np.ndarray
    eta_prev: np.ndarray
    f: np.ndarray
    f_prev: np.ndarray

    @property
    def n_modes(self) -> int:
        return int(self.eta.size)

    def copy(self) -> "FreeBodyLevels":
        return FreeBodyLevels(float(self.t), float(self.dt), self.eta.copy(), self.eta_prev.copy(),
                              self.f.copy(), self.f_prev.copy())


def free_body_levels_initial(eta0, dt, k, *, eta_dot0=None, f0=None, f_centred0=None, c=None,
                             t0=0.0) -> FreeBodyLevels:
    """Starting levels n = 0, -1 of :func:`free_body_three_level_step`: ``f(-1) = f(0) = f0``
    (default zero) and ``eta(-1) = eta0 - h eta_dot0 + h^2/2 eta''(0)`` with
    ``eta''(0) = f0 + f_c0 - c eta_dot0 - k eta0`` from (2.88) (``f_centred0`` = the unaveraged
    loads at t0, default none): the second-order start of
    :func:`.rom_sub_body.sub_body_initial_state` (for a
    static start it is the seed's (2.108)-(2.110))."""
    eta0 = np.atleast_1d(np.asarray(eta0, dtype=float))
    n = eta0.size
    if n == 0:
        raise ValueError("eta0 must hold at least one mode; got an empty array")
    eta0 = as_vector("eta0", eta0, n)
    h = as_scalar("dt", dt, positive=True)
    K = as_square("k", k, n)
    C = np.zeros((n, n)) if c is None else as_square("c", c, n)
    v0 = np.zeros(n) if eta_dot0 is None else as_vector("eta_dot0", eta_dot0, n)
    fc = np.zeros(n) if f_centred0 is None else as_vector("f_centred0", f_centred0, n)
    f_0 = np.zeros(n) if f0 is None else as_vector("f0", f0, n)
    a0 = f_0 + fc - C @ v0 - K @ eta0
    return FreeBodyLevels(as_scalar("t0", t0), h, eta0, start_level(eta0, v0, a0, h),
                          f_0.copy(), f_0.copy())


def free_body_three_level_step(state: FreeBodyLevels, f_next, k, *, c=None, f_centred=None):
    """One step n -> n+1 of the free main body (2.88) by the seed's three-level scheme
    (2.106)-(2.116), the scheme of its sub-bodies, with unit generalised mass::

        (eta(n+1) - 2 eta(n) + eta(n-1))/h^2 + c (eta(n+1) - eta(n-1))/(2 h)
            + k (eta(n+1) + eta(n) + eta(n-1))/3 = (f(n+1) + f(n) + f(n-1))/3 + f_c(n)

    ``f_next`` (n,) is the force at level n+1 of the loads averaged over the levels (aerodynamic);
    ``f_centred`` (n,) loads that are already level-n values of the scheme, the sub-bodies'
    interface forces (2.118): those are central differences and three-level averages at level n
    themselves, so they enter unaveraged.

    Why this and not the exact step of :func:`free_body_step` when sub-bodies are attached: with
    both bodies on the same scheme the converged interface iteration is the three-level scheme of
    the assembled main body + sub-bodies, unconditionally stable and energy-conserving (tested).
    The exact step with the interface force held over the step (even extrapolated to mid-step)
    is a different discretisation on each side of the interface, and the IC3X body + fins without
    any aerodynamics then gain energy exponentially (measured: 25x in 2 s at 1 ms).

    Returns ``(levels at n+1, eta'(n+1))``, the rate by the second-order backward difference.
    """
    n = state.n_modes
    f1 = as_vector("f_next", f_next, n)
    fc = np.zeros(n) if f_centred is None else as_vector("f_centred", f_centred, n)
    if np.ndim(k) == 1 and (c is None or np.ndim(c) == 1):
        k = as_vector("k", k, n)
        c = np.zeros(n) if c is None else as_vector("c", c, n)
    else:
        k = as_square("k", k, n)
        c = np.zeros((n, n)) if c is None else as_square("c", c, n)
    new, rate = free_body_three_level_advance(state, f1, k, c, fc)
    if not np.isfinite(new.eta).all():
        raise ValueError("the step produced non-finite modal coordinates (check the inputs)")
    # the public step's levels own their arrays (free_body_three_level_advance shares them)
    return FreeBodyLevels(new.t, new.dt, new.eta, state.eta.copy(), new.f, state.f.copy()), rate


def free_body_three_level_advance(state: FreeBodyLevels, f1, k, c, fc):
    """The arithmetic of :func:`free_body_three_level_step` without its argument checks, for a
    caller whose arguments are finite float arrays of the right shapes already (an FMU's
    inputs, checked when set; its outputs are checked after the step): ``f1``, ``fc`` (n,),
    ``k``, ``c`` both (n,) (diagonal) or both (n, n). ``f1`` becomes the new level's load and
    the new levels share level n's arrays with ``state`` (levels are never changed in place).
    Returns ``(levels at n+1, eta'(n+1))``, the values of the checked step to the bit."""
    h = state.dt
    e0, em1 = state.eta, state.eta_prev
    if k.ndim == 1:
        # diagonal k and c (the modal model at its reference state): the dense form below with
        # its products by diagonal matrices done elementwise, H1 diagonal; the same values to
        # the bit (a product's sum of exact zeros adds nothing, LAPACK's solve of a diagonal
        # system divides: tests/physics/test_structural_rom.py), without the (n, n) arrays
        rhs = ((f1 + state.f + state.f_prev) / 3.0 + fc + (2.0 * e0 - em1) / (h * h)
               + c * em1 / (2.0 * h) - k * (e0 + em1) / 3.0)
        e1 = rhs / (1.0 / (h * h) + c / (2.0 * h) + k / 3.0)
    else:
        H1 = np.eye(k.shape[0]) / (h * h) + c / (2.0 * h) + k / 3.0
        rhs = ((f1 + state.f + state.f_prev) / 3.0 + fc + (2.0 * e0 - em1) / (h * h)
               + c @ em1 / (2.0 * h) - k @ (e0 + em1) / 3.0)
        e1 = np.linalg.solve(H1, rhs)
    new = FreeBodyLevels(state.t + h, h, e1, e0, f1, state.f)
    return new, backward_rate(e1, e0, em1, h)


def free_body_levels_energy(state: FreeBodyLevels, k):
    """The discrete invariant of :func:`free_body_three_level_step` without damping and loads
    (the free-body form of :func:`.rom_sub_body.sub_body_discrete_energy`, unit mass)."""
    n = state.n_modes
    return three_level_energy(np.eye(n), as_square("k", k, n), state.eta, state.eta_prev, state.dt)
