"""The displacement-driven sub-body of the structural ROM, seed (Klock 2017) (2.89)-(2.119).

Conventions as in :mod:`.rom_free_body`: plain numpy/scipy arrays, a state dataclass for the FMU
to deep-copy, and steps that return a new state rather than change the one given (the interface
loop re-runs a step from the same state).  Input checks: :mod:`.rom_inputs`; the difference
formulas, start level and invariant shared with the free body: :mod:`.rom_three_level`.

Partitioned FE matrices (r = restrained/root DOFs with enforced motion, u = the others), the
modified stiffness ``K*(T) = K_C(T) + K_G(T)`` (2.90), and a fixed basis ``Phi`` (n_u x m) of
fixed-interface Ritz vectors (elastic only, 2.99) go into :class:`SubBodyModel`, which precomputes

* constraint modes ``U = -(K*_uu)^-1 K*_ur`` (2.91),
* ``m_uu = Phi^T M_uu Phi`` (2.102, the identity for a mass-normalised basis, but any positive
  semi-definite value, including zero, is accepted), ``k_uu = Phi^T K*_uu Phi`` (2.103),
* the enforced-acceleration matrix ``G = Phi^T [M_uu (K*_uu)^-1 K*_ur - M_ur]`` of (2.105),
* the root-row matrices of (2.118)/(2.119),

factorising ``K*_uu`` once (``cho_factor``, or ``splu`` when it is sparse) and
``H1 = m_uu/h^2 + k_uu/3`` (2.113) once per step size (``cho_factor``, ``lu_factor`` if ``k_uu``
is indefinite).  A new stiffness (thermal update) gives a new model through
:meth:`SubBodyModel.with_stiffness` (full FE matrices: everything refactorised) or
:meth:`SubBodyModel.with_modal_stiffness` (only ``k_uu`` from a surrogate; constraint modes kept at
the reference state).

The three-level scheme (2.106)-(2.116), with ``h = Delta t_AE``::

    H1 d(n+1) = H2 + H3 d(n) + H4 d(n-1)                                         (2.112)
    H1 = m_uu/h^2 + k_uu/3,  H3 = 2 m_uu/h^2 - k_uu/3,  H4 = -m_uu/h^2 - k_uu/3   (2.113, 2.115-6)
    H2 = (f(n+1) + f(n) + f(n-1))/3 + G (x_r(n+1) - 2 x_r(n) + x_r(n-1))/h^2     (2.114, 2.111)

i.e. central differences for d' and d'' (2.106)-(2.107) and the stiffness and load terms averaged
over the three levels.  Without inertia (``m_uu = 0``, hence ``G = 0``) it reduces to
``k (d(n+1) + d(n) + d(n-1)) = f(n+1) + f(n) + f(n-1)``, which returns ``d = k^-1 f`` exactly once
the two starting levels are static, which (2.109)-(2.110) make them.  Properties (derived here,
verified in the tests): second order; unconditionally stable and non-dissipative, the discrete
frequency of a mode being ``cos(Omega h) = (1 - w^2 h^2/6)/(1 + w^2 h^2/3)``, so the period
lengthens by ``w^2 h^2/8`` (``Omega -> 2 pi/(3 h)`` for ``w h -> infinity``); with ``f = 0``,
``x_r'' = 0`` and a constant symmetric ``k`` it conserves exactly the discrete energy
``E = 1/2 [Dd^T m Dd/h^2 + (d1^T k d1 + d1^T k d0 + d0^T k d0)/3]`` (``Dd = d1 - d0`` over one step;
:func:`sub_body_discrete_energy`).

Start, (2.108)-(2.110): ``d(-1) = d(0) - h d'(0)``, ``f(-1) = k d(-1)``, ``f(0) = k d(0)``: the
seed assumes zero initial acceleration and puts the static forces of the two start levels in the
load history.  That is exact for a body starting in static equilibrium (the no-inertia property);
for a body starting with a velocity but no load it is a one-step spurious load ``k h d'(0)/3`` whose
O(h^3) effect keeps second order.  A body released from a non-equilibrium state, or a root that is
already accelerating, violates the assumption and the start then costs one order (the global error
becomes first order, see the tests).  :func:`sub_body_initial_state` therefore also accepts the
actual initial load ``f0`` and root acceleration: it then sets ``f(-1) = f(0) = f0`` and
``d(-1) = d0 - h d0' + h^2/2 d0''`` with ``d0''`` from the equation of motion.  Without those
arguments it is the seed's start exactly.

Stiffness changing per step: the seed evaluates H1, H3, H4 with the *current* ``k_uu(T)``.  Then
the no-inertia property is lost: a step change of ``k`` under a constant load leaves a persistent,
undamped oscillation of period ``3 h`` (the massless recursion has its roots at the cube roots of
unity) of amplitude ``2 |1/k_new - 1/k_old| f``; with inertia the same happens to the modes with
``w h >> 1`` (for ``w h << 1`` the response is the physical vibration about the new static
state).  ``stiffness_levels="levelwise"`` in :func:`sub_body_step` keeps the property by
averaging the internal forces ``k(j) d(j)`` of each level with the stiffness that level was computed
with (``H3 d(n) -> 2 m d(n)/h^2 - k(n) d(n)/3``, ``H4 d(n-1) -> -m d(n-1)/h^2 - k(n-1) d(n-1)/3``);
with a constant stiffness both forms are identical.  The default is the seed's.

After the solve, (2.117) ``x_u(n+1) = U x_r(n+1) + Phi d(n+1)``.

Interface force (2.118), Table 4.1 step 7, evaluated as in the seed from the three levels,
``F_r^W = -M_ru x_u'' - K*_ru x_u`` with the central difference and the three-level average.  It is
computed on the reduced form ``x_u = U x_r + Phi d`` with the current ``U`` (identical when the
stiffness is constant; with a changing stiffness it avoids a spurious "acceleration"
``M_ru (U(n+1) - U(n)) x_r / h^2`` from the jump of the constraint motion).  The seed's (2.118) keeps
only the ``x_u`` terms of the first row of (2.89).  If the model is given ``M_rr`` and/or ``K_rr``,
the rest of that row, ``-M_rr x_r'' - K*_rr x_r``, is added (three-level forms again), and the force
is then the full reaction of the sub-body on the root.  Without ``K_rr`` the seed's force is *not*
zero for a static rigid translation of the root: ``-K_ru U x_r = +K_rr x_r`` for a statically
determinate root, a spurious spring force growing with the root displacement.  The force is
centred at level ``n`` (``t_F = t(n)``, the time of the step's start), second-order accurate there.
A main body that receives it must treat it as a level-n value of the same scheme:
:func:`.rom_free_body.free_body_three_level_step` with ``f_centred``.  The converged interface
iteration is then the three-level scheme of the assembled main body + sub-bodies (its stability
and invariant included; the tests compare with the assembled system).  Holding this force over the
main body's exact step (:func:`.rom_free_body.free_body_step`) instead couples two different
discretisations and gains energy: the IC3X body with its four fins, no aerodynamics, 1 ms, grew
25-fold in 2 s.

External force on the main body without the thermal part (2.119): ``F_r^{W/B} = -K*_ru (x_u^E -
x_u,T^E)`` with ``x_u^E = Phi d(n+1)`` and the thermal deformation ``x_u,T^E = Phi k_uu^-1 f_T``, the
quasi-static response to the generalised thermal load ``f_T`` (the thermal part of ``f_u``, 2.101).

Root motion, Table 4.1 step 3: :func:`root_displacement_update` (trapezoidal rule on the root
velocities).  Steps 1-2 (the main body's motion transformed to the sub-body root) belong to the FMU
that knows the attachment geometry and are not here.
"""

from __future__ import annotations

import copy as _copy
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .rom_inputs import as_dense, as_matrix, as_scalar, as_square, as_vector
from .rom_three_level import backward_rate, second_difference, start_level, three_level_energy

__all__ = [
    "SubBodyModel", "SubBodyState", "SubBodyOutputs", "sub_body_initial_state", "sub_body_step",
    "sub_body_discrete_energy", "root_displacement_update", "seed_interface_force",
    "sub_body_static_interface_force", "sub_body_advance",
]


def _read_only(*arrays):
    """``arrays``, made read-only: cached factors and matrices that a model shares with its
    copies (the structure slaves' IMMUTABLE_STATE shares the model between saved states)."""
    for a in arrays:
        a.flags.writeable = False
    return arrays


def _factor_spd_or_lu(A, name):
    """The factor of a dense square matrix as :func:`_solve` reads it: ``("cho", (c, lower),
    potrs)``, the Cholesky factor with LAPACK's potrs, when ``A`` is symmetric to 1e-12 of its
    largest entry and positive definite; else ``("lu", (lu, piv))``. The arrays are read-only
    (the factors are cached and shared). ValueError if singular."""
    scale = np.abs(A).max() if A.size else 0.0
    if np.allclose(A, A.T, rtol=0.0, atol=1e-12 * scale):
        try:
            c, lower = sla.cho_factor(A, lower=True, check_finite=False)
        except np.linalg.LinAlgError:
            pass
        else:  # LAPACK's potrs itself: what cho_solve calls, without its per-call checks
            potrs, = sla.get_lapack_funcs(("potrs",), (c,))
            _read_only(c)
            return "cho", (c, lower), potrs
    with warnings.catch_warnings():           # singularity is reported below, as a ValueError
        warnings.simplefilter("ignore", sla.LinAlgWarning)
        lu, piv = sla.lu_factor(A, check_finite=False)
    d = np.abs(np.diag(lu))
    if d.size == 0 or d.min() <= 1e-13 * max(d.max(), np.finfo(float).tiny):
        raise ValueError(f"{name} is singular (or numerically so): smallest pivot {d.min():.3e}, "
                         f"largest {d.max():.3e}")
    return "lu", _read_only(lu, piv)


def _solve(fac, b):
    kind, f = fac[0], fac[1]
    if kind == "cho":
        x, info = fac[2](f[0], b, lower=f[1])
        if info != 0:
            raise ValueError(f"illegal value in argument {-info} of LAPACK potrs")
        return x
    if kind == "lu":
        return sla.lu_solve(f, b, check_finite=False)
    return f.solve(b)      # splu


class SubBodyModel:
    """Precomputed reduced sub-body (seed 2.7.2-2.7.5) at one stiffness state ``K*(T)``.

    Parameters (FE partitions, dense arrays or scipy.sparse; ``n_u`` unrestrained, ``n_r`` root DOFs)
    ----------
    M_uu : (n_u, n_u) mass of the unrestrained DOFs.   M_ur : (n_u, n_r) coupling mass (M_ru = M_ur^T).
    K_uu : (n_u, n_u) modified stiffness K*_uu(T) (2.90), nonsingular (the root restrains the body).
    K_ur : (n_u, n_r) K*_ur(T) (K*_ru = K*_ur^T).
    Phi : (n_u, m) fixed-interface Ritz basis (elastic vectors, zero at the root by construction).
    M_rr, K_rr : (n_r, n_r), optional: the root-row terms that (2.118) leaves out; given, the
        interface force is the full first row of (2.89) (see the module docstring).
    c_uu : (m, m) or its diagonal (m,), optional: generalised damping ``c d'`` of the elastic
        coordinates, added to the three-level scheme with the central difference (2.106): H1
        gains ``c/(2h)`` and the right-hand side ``c d(n-1)/(2h)``. The seed's scheme has none
        (default); with it the scheme is dissipative instead of conserving its invariant. Kept by
        the stiffness updates (reference-state damping). It acts on the elastic coordinates
        only, relative to the root, so it adds nothing to the force-summation root row.

    Attributes: ``U`` constraint modes (2.91), ``m_uu``, ``k_uu`` (2.102)-(2.103), ``G`` the
    enforced-acceleration matrix of (2.105), ``n_u``, ``n_r``, ``n_modes``.  The model is not
    modified by the step functions; a stiffness update returns a new model.
    """

    def __init__(self, M_uu, M_ur, K_uu, K_ur, Phi, *, M_rr=None, K_rr=None, c_uu=None):
        try:
            Phi = np.asarray(as_dense(Phi) if sp.issparse(Phi) else Phi, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"Phi must be a real (n_u, m) array; got {type(Phi).__name__}") from exc
        if np.ndim(Phi) != 2 or Phi.shape[0] < 1 or Phi.shape[1] < 1:
            raise ValueError(f"Phi must be a 2-D (n_u, m) array with m >= 1; got shape {np.shape(Phi)}")
        Phi = as_matrix("Phi", Phi, Phi.shape)
        n_u, m = Phi.shape
        if len(np.shape(M_ur) if not sp.issparse(M_ur) else M_ur.shape) != 2:
            raise ValueError(f"M_ur must be a 2-D (n_u, n_r) array; got shape {np.shape(M_ur)}")
        n_r = int((M_ur.shape if sp.issparse(M_ur) else np.shape(M_ur))[1])
        if n_r < 1:
            raise ValueError(f"M_ur must have at least one column (root DOF); got shape {np.shape(M_ur)}")
        self.n_u, self.n_r, self.n_modes = n_u, n_r, m
        self.Phi = Phi
        self.M_uu = as_matrix("M_uu", M_uu, (n_u, n_u), allow_sparse=True)
        self.M_ur = as_matrix("M_ur", M_ur, (n_u, n_r), allow_sparse=True)
        self.M_rr = None if M_rr is None else as_dense(as_matrix("M_rr", M_rr, (n_r, n_r)))
        # constant mass projections
        self.m_uu = as_dense(self.Phi.T @ (self.M_uu @ self.Phi))
        self.m_uu = 0.5 * (self.m_uu + self.m_uu.T)
        self._Mr_d = np.asarray(as_dense(self.M_ur.T @ self.Phi))          # M_ru Phi   (n_r, m)
        # generalised damping of the elastic coordinates (the seed's scheme has none)
        self.c_uu = (np.zeros((m, m)) if c_uu is None
                     else as_square("c_uu", c_uu, m))
        # the modes condensed quasi-statically (with_quasi_static; None = all stepped) and the
        # inertia and damping the step uses (those of the stepped modes only when condensed)
        self.quasi_static = None
        self._m_step, self._c_step = self.m_uu, self.c_uu
        self._set_stiffness(K_uu, K_ur, K_rr)

    # -- stiffness-dependent part --------------------------------------------------------------
    def _set_stiffness(self, K_uu, K_ur, K_rr):
        n_u, n_r = self.n_u, self.n_r
        K_uu = as_matrix("K_uu", K_uu, (n_u, n_u), allow_sparse=True)
        K_ur = as_matrix("K_ur", K_ur, (n_u, n_r), allow_sparse=True)
        self.K_rr = None if K_rr is None else as_dense(as_matrix("K_rr", K_rr, (n_r, n_r)))
        if sp.issparse(K_uu):
            try:
                fac = ("splu", spla.splu(sp.csc_matrix(K_uu)))
            except RuntimeError as exc:
                raise ValueError(f"K_uu is singular: the root DOFs must restrain the sub-body ({exc})") from None
        else:
            fac = _factor_spd_or_lu(K_uu, "K_uu (the root DOFs must restrain the sub-body)")
        self.K_uu, self.K_ur = K_uu, K_ur
        self.U = -np.asarray(_solve(fac, as_dense(K_ur)), dtype=float).reshape(n_u, n_r)   # (2.91)
        if not np.all(np.isfinite(self.U)):
            raise ValueError("K_uu is singular: the constraint modes U = -K_uu^-1 K_ur are not finite")
        k = as_dense(self.Phi.T @ (K_uu @ self.Phi))
        self.k_uu = 0.5 * (k + k.T)                                          # (2.103)
        # G = Phi^T [M_uu K_uu^-1 K_ur - M_ur] = -Phi^T (M_uu U + M_ur)       (2.105)
        self.G = -(np.asarray(self.Phi.T @ (self.M_uu @ self.U))
                   + np.asarray(self.M_ur.T @ self.Phi).T)
        M_ru_U = np.asarray(self.M_ur.T @ self.U)
        K_ru_U = np.asarray(self.K_ur.T @ self.U)
        self._Mr_r_seed = M_ru_U                                             # M_ru U
        self._S_seed = K_ru_U                                                # K_ru U
        self._Mr_r = M_ru_U + (0.0 if self.M_rr is None else self.M_rr)
        self._S = K_ru_U + (0.0 if self.K_rr is None else self.K_rr)         # Guyan root stiffness
        self._Kr_d = np.asarray(as_dense(self.K_ur.T @ self.Phi))              # K_ru Phi  (n_r, m)
        # the reduced root row [I, U^T] of (2.89) (interface_force="summation"): Guyan mass
        # T_r^T M T_r (without the root DOFs' own M_rr if the model has none) and the elastic
        # coupling -G^T; its stiffness coupling vanishes, K_uu U = -K_ur. A new K (with_stiffness)
        # changes U: f_r = U^T F_u must then be formed with the same U (exact as long as U is
        # the rigid motion, a statically determinate root)
        UMU = np.asarray(self.U.T @ (self.M_uu @ self.U))
        M_G = self._Mr_r + M_ru_U.T + UMU
        self.M_G = 0.5 * (M_G + M_G.T)
        self._neg_M_G = -self.M_G   # the step's -M_G x_r'' (negation is exact)
        self._h1 = {}
        self._h34 = {}
        self._kfac = None

    def with_stiffness(self, K_uu, K_ur, K_rr=None) -> "SubBodyModel":
        """A model at a new stiffness ``K*(T)`` (thermal update): U, k_uu, G, root terms and every
        factorisation recomputed.  ``K_rr`` is required if this model has one."""
        if self.K_rr is not None and K_rr is None:
            raise ValueError("K_rr must be given with the new K_uu, K_ur: this model includes the "
                             "root-row stiffness in its interface force")
        new = _copy.copy(self)
        new._set_stiffness(K_uu, K_ur, K_rr)
        return new

    def with_modal_stiffness(self, k_uu) -> "SubBodyModel":
        """A model with only the generalised stiffness replaced (e.g. from a surrogate ``k(c)``).

        The constraint modes ``U``, ``G`` and the root-row matrices stay at this model's stiffness;
        that is an approximation when the root region's stiffness changes with temperature.
        """
        k = as_square("k_uu", k_uu, self.n_modes, allow_vector=False)
        new = _copy.copy(self)
        new.k_uu = 0.5 * (k + k.T)
        new._h1 = {}
        new._h34 = {}
        new._kfac = None
        return new

    def with_quasi_static(self, modes) -> "SubBodyModel":
        """A model whose modes ``modes`` (indices or a boolean mask of length m; empty or None =
        none, this model itself) are condensed quasi-statically instead of stepped: the
        mode-acceleration / static-correction method (Craig & Kurdila, Fundamentals of Structural
        Dynamics, 2nd ed. 2006, the mode-acceleration method of mode superposition; Geradin &
        Rixen, Mechanical Vibrations, 3rd ed. 2015, the mode acceleration method) for modes far above the
        step's resolution (``omega h >> 1``), which the three-level scheme cannot follow anyway
        (their discrete frequency tends to ``2 pi/(3 h)``: a spurious period-3 ringing).

        The condensed modes ``h`` lose their own inertia and damping (the rows and columns ``h``
        of ``m_uu`` and ``c_uu``, including any coupling to the kept modes ``k``, which a
        mass-normalised basis does not have) and satisfy at every new level the static equation
        of their rows of (2.100)-(2.105)::

            k_hk d_k(n+1) + k_hh d_h(n+1) = f_h(n+1) + G_h x_r''(n)

        with the enforced root acceleration of the step (2.111): the base-motion inertia load
        reaches them quasi-statically. The kept modes are stepped by the three-level scheme
        (2.112) as before, their rows coupled to ``d_h`` through ``k_kh`` (the thermal ``k(c)``
        of :meth:`with_modal_stiffness` is not diagonal: ``k_hh``, ``k_hk`` come from it, the
        condensed set stays). Eliminating ``d_h`` gives the three-level scheme of the statically
        condensed (Guyan) modal system ``k_c = k_kk - k_kh k_hh^-1 k_hk``,
        ``f_c = f_k - k_kh k_hh^-1 f_h`` (the kept rows average ``d_h`` over the three levels,
        each level static); both are solved at once: with ``m``, ``c`` zero in the rows ``h``,
        ``H1`` of (2.113) is ``k/3`` there and the right-hand side ``(f_h + G_h x_r'')/3``.
        Its error against the dynamic modes is of order ``(omega_load/omega_h)^2`` (the
        neglected ``d_h''``); the interface force (2.118) takes ``d_h''`` from the differences of
        the static levels.
        """
        if modes is None:
            return self
        mask = np.zeros(self.n_modes, dtype=bool)
        modes = np.asarray(modes)
        if modes.dtype == bool:
            if modes.shape != (self.n_modes,):
                raise ValueError(f"a quasi-static mask must have {self.n_modes} entries; got "
                                 f"shape {modes.shape}")
            mask = modes.copy()
        elif modes.size:
            idx = modes.astype(int).ravel()
            if idx.min() < 0 or idx.max() >= self.n_modes:
                raise ValueError(f"quasi-static mode indices must be in [0, {self.n_modes}); "
                                 f"got {idx.tolist()}")
            mask[idx] = True
        if not mask.any():
            return self
        new = _copy.copy(self)
        new.quasi_static = _read_only(mask)[0]
        keep = np.outer(~mask, ~mask)
        new._m_step = _read_only(np.where(keep, self.m_uu, 0.0))[0]
        new._c_step = _read_only(np.where(keep, self.c_uu, 0.0))[0]
        new._h1 = {}
        new._h34 = {}
        return new

    def with_quasi_static_above(self, frequency_hz, omega=None) -> "SubBodyModel":
        """:meth:`with_quasi_static` for the modes whose natural frequency is above
        ``frequency_hz`` (None or <= 0: none, this model). ``omega`` (m,) rad/s: the modes'
        frequencies (e.g. a dataset's); default those of this model's ``k_uu``, ``m_uu`` diagonals
        (exact for a mass-normalised diagonal basis)."""
        if frequency_hz is None or frequency_hz <= 0:
            return self
        if omega is None:
            omega = np.sqrt(np.abs(np.diag(self.k_uu)) / np.maximum(np.diag(self.m_uu), 1e-300))
        omega = as_vector("omega", omega, self.n_modes)
        return self.with_quasi_static(omega > 2.0 * np.pi * float(frequency_hz))

    # -- factorisations --------------------------------------------------------------------------
    def h1_factor(self, dt):
        """Factor of ``H1 = m_uu/dt^2 + c_uu/(2 dt) + k_uu/3`` (2.113, with the damping's central
        difference), cached per step size."""
        key = float(dt)
        fac = self._h1.get(key)
        if fac is None:
            H1 = self._m_step / (key * key) + self._c_step / (2.0 * key) + self.k_uu / 3.0
            fac = _factor_spd_or_lu(H1, f"H1 = m_uu/dt^2 + c_uu/(2 dt) + k_uu/3 (dt = {key!r})")
            if len(self._h1) > 8:
                self._h1.clear()
            self._h1[key] = fac
        return fac

    def three_level_matrices(self, dt):
        """``(m_uu/dt^2, H3, H4)`` of (2.115)-(2.116), ``H3 = 2 m_uu/dt^2 - k_uu/3``,
        ``H4 = -m_uu/dt^2 - k_uu/3``, cached per step size as :meth:`h1_factor` (read-only)."""
        key = float(dt)
        mats = self._h34.get(key)
        if mats is None:
            mh2 = self._m_step / (key * key)
            mats = _read_only(mh2, 2.0 * mh2 - self.k_uu / 3.0, -mh2 - self.k_uu / 3.0)
            if len(self._h34) > 8:
                self._h34.clear()
            self._h34[key] = mats
        return mats

    def _k_factor(self):
        if self._kfac is None:
            self._kfac = _factor_spd_or_lu(self.k_uu, "k_uu")
        return self._kfac

    # -- helpers ------------------------------------------------------------------------------------
    def generalised_force(self, F_u):
        """``f_u = Phi^T F_u`` (2.104) for a physical load on the unrestrained DOFs."""
        return self.Phi.T @ as_vector("F_u", F_u, self.n_u)

    def constraint_motion(self, x_r, d):
        """``x_u = U x_r + Phi d`` (2.117): total motion of the unrestrained DOFs."""
        return self.U @ as_vector("x_r", x_r, self.n_r) + self.Phi @ as_vector("d", d, self.n_modes)

    def static_modal_deflection(self, f):
        """``k_uu^-1 f``: quasi-static modal response (used for the thermal deformation of (2.119))."""
        return _solve(self._k_factor(), as_vector("f", f, self.n_modes))

    def copy(self) -> "SubBodyModel":
        return _copy.deepcopy(self)


@dataclass
class SubBodyState:
    """Time levels of the three-level scheme, for an FMU to deep-copy.

    ``t`` time of level n; ``dt`` the (constant) step ``Delta t_AE`` the levels are spaced by;
    (m,) ``d`` = d(n), ``d_prev`` = d(n-1); ``f`` = f_u(n), ``f_prev`` = f_u(n-1) (generalised loads);
    ``g`` = k(n) d(n), ``g_prev`` = k(n-1) d(n-1) (internal forces with the stiffness of their level,
    used by ``stiffness_levels="levelwise"``); (n_r,) ``x_r`` = x_r(n), ``x_r_prev`` = x_r(n-1) and
    ``x_r_dot`` = root velocity at n (for Table 4.1 step 3); ``f_r``, ``f_r_prev`` the external
    loads on the root coordinates at n, n-1 (``interface_force="summation"``; None = zero).
    """

    t: float
    dt: float
    d: np.ndarray
    d_prev: np.ndarray
    f: np.ndarray
    f_prev: np.ndarray
    g: np.ndarray
    g_prev: np.ndarray
    x_r: np.ndarray
    x_r_prev: np.ndarray
    x_r_dot: np.ndarray
    f_r: np.ndarray | None = None
    f_r_prev: np.ndarray | None = None

    def copy(self) -> "SubBodyState":
        fr = [None if a is None else a.copy() for a in (self.f_r, self.f_r_prev)]
        return SubBodyState(float(self.t), float(self.dt),
                            *(getattr(self, n).copy() for n in
                              ("d", "d_prev", "f", "f_prev", "g", "g_prev", "x_r", "x_r_prev",
                               "x_r_dot")), *fr)


@dataclass
class SubBodyOutputs:
    """Results of one sub-body step n -> n+1.

    ``d`` d(n+1); ``d_dot`` d'(n+1) by the second-order backward difference
    ``(3 d(n+1) - 4 d(n) + d(n-1))/(2h)``; ``d_dot_centred`` d'(n) (2.106); ``d_ddot_centred``
    d''(n) (2.107); ``x_r`` x_r(n+1); ``x_u`` x_u(n+1) (2.117); ``F_r`` the interface force (2.118)
    on the main body at the root DOFs, centred at ``t_F = t(n)``; ``F_wb`` the external force on the
    main body without the thermal part (2.119) at t(n+1).
    """

    d: np.ndarray
    d_dot: np.ndarray
    d_dot_centred: np.ndarray
    d_ddot_centred: np.ndarray
    x_r: np.ndarray
    x_u: np.ndarray | None
    F_r: np.ndarray
    t_F: float
    F_wb: np.ndarray


def root_displacement_update(x_r, x_r_dot, x_r_dot_next, dt):
    """Table 4.1 step 3: ``x_r(n+1) = x_r(n) + (x_r'(n+1) + x_r'(n))/2 dt`` (trapezoidal rule)."""
    x_r = np.atleast_1d(np.asarray(x_r, dtype=float))
    n = x_r.size
    x_r = as_vector("x_r", x_r, n)
    v0 = as_vector("x_r_dot", x_r_dot, n)
    v1 = as_vector("x_r_dot_next", x_r_dot_next, n)
    return x_r + 0.5 * (v0 + v1) * as_scalar("dt", dt, positive=True)


def sub_body_initial_state(model: SubBodyModel, dt, *, d0=None, d_dot0=None, x_r0=None,
                           x_r_dot0=None, x_r_ddot0=None, f0=None, f_root0=None,
                           t0=0.0) -> SubBodyState:
    """Starting levels n = 0 and n = -1 of the three-level scheme, (2.108)-(2.110).

    Defaults are zeros.  With ``f0`` and ``x_r_ddot0`` left out this is the seed's start exactly:
    ``d(-1) = d0 - dt d_dot0`` (2.108), ``f(-1) = k_uu d(-1)`` (2.109), ``f(0) = k_uu d0`` (2.110),
    ``x_r(-1) = x_r0 - dt x_r_dot0`` (zero initial acceleration everywhere).

    ``f0`` (the actual generalised load at t0) and/or ``x_r_ddot0`` (the root acceleration at t0)
    make it second-order also when the initial acceleration is not zero: ``f(-1) = f(0) = f0``
    (``f0`` defaulting to ``k_uu d0`` when only ``x_r_ddot0`` is given),
    ``x_r(-1) = x_r0 - dt x_r_dot0 + dt^2/2 x_r_ddot0``, ``d(-1) = d0 - dt d_dot0 + dt^2/2 d_ddot0``
    with ``m_uu d_ddot0 = f(0) + G x_r_ddot0 - k_uu d0`` (a massless model needs that right-hand
    side to vanish: its initial state must be static).  ``f_root0`` (n_r,) is the external load on
    the root coordinates at t0 for ``interface_force="summation"``, held at levels 0 and -1.
    """
    h = as_scalar("dt", dt, positive=True)
    m, nr = model.n_modes, model.n_r
    d0 = np.zeros(m) if d0 is None else as_vector("d0", d0, m)
    v0 = np.zeros(m) if d_dot0 is None else as_vector("d_dot0", d_dot0, m)
    xr0 = np.zeros(nr) if x_r0 is None else as_vector("x_r0", x_r0, nr)
    vr0 = np.zeros(nr) if x_r_dot0 is None else as_vector("x_r_dot0", x_r_dot0, nr)
    ar0 = np.zeros(nr) if x_r_ddot0 is None else as_vector("x_r_ddot0", x_r_ddot0, nr)
    k = model.k_uu
    if f0 is None and x_r_ddot0 is None:            # the seed, (2.108)-(2.110)
        d_m1 = d0 - h * v0
        f_0, f_m1 = k @ d0, k @ d_m1
    else:
        f_0 = k @ d0 if f0 is None else as_vector("f0", f0, m)
        f_m1 = f_0.copy()
        rhs = f_0 + model.G @ ar0 - k @ d0
        scale = max(np.abs(f_0).max(), np.abs(model.G @ ar0).max(), np.abs(k @ d0).max(), 1e-300)
        if np.abs(rhs).max() <= 1e-13 * scale:
            a0 = np.zeros(m)
        else:
            try:
                a0 = _solve(_factor_spd_or_lu(model.m_uu, "m_uu"), rhs)
            except ValueError:
                raise ValueError("f0 / x_r_ddot0: the initial state is not in static equilibrium "
                                 "and m_uu is singular, so the initial modal acceleration is "
                                 "undefined") from None
        d_m1 = start_level(d0, v0, a0, h)
    xr_m1 = start_level(xr0, vr0, ar0, h)
    fr0 = None if f_root0 is None else as_vector("f_root0", f_root0, nr)
    return SubBodyState(as_scalar("t0", t0), h, d0, d_m1, np.asarray(f_0, float), np.asarray(f_m1, float),
                        k @ d0, k @ d_m1, xr0, xr_m1, vr0, fr0, None if fr0 is None else fr0.copy())


def sub_body_step(model: SubBodyModel, state: SubBodyState, f_next, *, x_r_next=None,
                  x_r_dot_next=None, f_thermal=None, stiffness_levels="seed",
                  interface_force="seed", f_root_next=None, with_x_u=True):
    """One aeroelastic step n -> n+1 of the sub-body, seed Table 4.1 steps 3-7.

    Parameters
    ----------
    model : :class:`SubBodyModel` at the stiffness of this step (``K*(T)``).
    state : :class:`SubBodyState` at level n (not modified).
    f_next : (m,) generalised load ``f_u(n+1) = Phi^T (F^H + F^A)`` (2.101, 2.104).
    x_r_next : (n_r,) enforced root displacement at n+1.  If omitted, ``x_r_dot_next`` must be
        given and step 3 of Table 4.1 (:func:`root_displacement_update`) computes it.
    x_r_dot_next : (n_r,) root velocity at n+1 (stored for the next step 3).  If omitted it is
        estimated by the second-order backward difference of the root displacements.
    f_thermal : (m,) the thermal part of ``f_next`` (generalised), for (2.119); None = no thermal load.
    stiffness_levels : ``"seed"`` (H3, H4 with the current k_uu, as (2.115)-(2.116)) or
        ``"levelwise"`` (each level's internal force with its own stiffness; see module docstring).
    interface_force : ``"seed"``, (2.118) with the root rows: the first row of (2.89) on
        ``x_u = U x_r + Phi d``; or ``"summation"``, the root row of the reduced system (the
        row of (2.89) premultiplied by ``[I, U^T]``, the Galerkin projection that the d-equation
        (2.100)-(2.105) is the other row of)::

            F_r = -M_G x_r'' + G^T d'' - S x_r(avg) + f_r(avg),   M_G = T^T M T,  S = K_rr + K_ru U

        with the three-level central difference and averages at level n, and ``f_r = U^T F_u``
        the external load's generalised force on the constraint modes (for a statically
        determinate root, the load's resultant force and moment about the root point).  Its
        stiffness coupling cancels (``U^T K_uu Phi = -K_ru Phi``): the load reaches the root
        through ``f_r`` exactly, whatever the basis, where the seed form relies on the basis
        representing the static deflection ``K_uu^-1 F_u`` (measured on the IC3X fin: 0.6-5 %
        of the resultant for smooth pressure fields).  The coupled main body + sub-body is then
        the three-level scheme of the assembled *reduced* system (tests).
    f_root_next : (n_r,) ``f_r`` at level n+1 (``"summation"``; None = zero).
    with_x_u : False leaves out the physical displacement ``x_u`` (2.117) of the outputs (None):
        a product with the (n_u, m) basis, the largest of the step for a fine FE model, that a
        caller which publishes only modal and root quantities does not need.

    The step length is ``state.dt`` (the scheme needs equally spaced levels; an FMU must refuse
    another communication step size).  Returns ``(new_state, outputs)``: :class:`SubBodyState` at
    n+1 and :class:`SubBodyOutputs`.
    """
    if stiffness_levels not in ("seed", "levelwise"):
        raise ValueError(f"stiffness_levels must be 'seed' or 'levelwise'; got {stiffness_levels!r}")
    if interface_force not in ("seed", "summation"):
        raise ValueError(f"interface_force must be 'seed' or 'summation'; got {interface_force!r}")
    if not isinstance(model, SubBodyModel):
        raise ValueError(f"model must be a SubBodyModel; got {type(model).__name__}")
    m, nr = model.n_modes, model.n_r
    if state.d.shape != (m,) or state.x_r.shape != (nr,):
        raise ValueError(f"state does not match the model: state has {state.d.size} modes and "
                         f"{state.x_r.size} root DOFs, the model {m} and {nr}")
    h = state.dt
    f1 = as_vector("f_next", f_next, m)
    if x_r_next is None:
        if x_r_dot_next is None:
            raise ValueError("x_r_next or x_r_dot_next must be given")
        v1 = as_vector("x_r_dot_next", x_r_dot_next, nr)
        xr1 = state.x_r + 0.5 * (state.x_r_dot + v1) * h                    # Table 4.1 step 3
    else:
        xr1 = as_vector("x_r_next", x_r_next, nr)
        v1 = (None if x_r_dot_next is None else as_vector("x_r_dot_next", x_r_dot_next, nr))
        if v1 is None:
            v1 = backward_rate(xr1, state.x_r, state.x_r_prev, h)
    fT = None if f_thermal is None else as_vector("f_thermal", f_thermal, m)
    fr1 = None if f_root_next is None else as_vector("f_root_next", f_root_next, nr)
    if stiffness_levels == "levelwise":
        new, d_dot, d_ddot_c, F_r = _advance(model, state, f1, xr1, v1, interface_force, fr1,
                                             levelwise=True)
    else:
        new, d_dot, d_ddot_c, F_r = sub_body_advance(model, state, f1, xr1, v1, interface_force,
                                                     fr1)
    d1, d0, dm1 = new.d, state.d, state.d_prev
    if not np.isfinite(d1).all():
        raise ValueError("the step produced non-finite modal coordinates (check the model and inputs)")
    d_dot_c = (d1 - dm1) / (2.0 * h)                                         # (2.106)
    x_u1 = model.U @ xr1 + model.Phi @ d1 if with_x_u else None              # (2.117)
    dT = np.zeros(m) if fT is None else model.static_modal_deflection(fT)
    F_wb = -model._Kr_d @ (d1 - dT)                                          # (2.119)
    # the public step's levels own their arrays (sub_body_advance shares them with ``state``)
    new = SubBodyState(new.t, h, d1, d0.copy(), f1, state.f.copy(), new.g, state.g.copy(),
                       xr1, state.x_r.copy(), v1, new.f_r.copy(), new.f_r_prev.copy())
    out = SubBodyOutputs(d1.copy(), d_dot, d_dot_c, d_ddot_c, xr1.copy(), x_u1, F_r,
                         float(state.t), F_wb)
    return new, out


def sub_body_advance(model: SubBodyModel, state: SubBodyState, f_next, x_r_next, x_r_dot_next,
                     interface_force="seed", f_root_next=None):
    """The arithmetic of :func:`sub_body_step` (``stiffness_levels="seed"``, the root motion
    given) without its argument checks and without the outputs a structure FMU does not publish
    (``x_u``, ``F_wb``, the centred rate): for a caller whose inputs are already checked, finite
    float arrays of the model's shapes, e.g. an FMU's inputs (checked when they were set).

    ``f_next`` (m,), ``x_r_next``, ``x_r_dot_next`` (n_r,), ``f_root_next`` (n_r,, or None) become
    arrays of the new state: the caller must not change them afterwards. The new state shares
    level n's arrays with ``state`` (a state is never changed in place).  ``interface_force`` is
    ``"seed"`` or ``"summation"`` (not checked).  Returns ``(new_state, d'(n+1), d''(n),
    F_r)``: the same values, to the bit, as :func:`sub_body_step` gives in ``new_state``,
    ``outputs.d_dot``, ``outputs.d_ddot_centred`` and ``outputs.F_r`` (the same operations in
    the same order). A non-finite result is not refused here (the FMU's output check does).
    """
    return _advance(model, state, f_next, x_r_next, x_r_dot_next, interface_force, f_root_next)


def _advance(model, state, f1, xr1, v1, form, fr1, levelwise=False):
    """:func:`sub_body_advance`, also with ``stiffness_levels="levelwise"``.

    Written for its per-call cost (the FMUs step it thousands of times per simulated second):
    ``ndarray.dot`` instead of ``@`` (the same BLAS call on the same operands, so the same
    bits, without the matmul ufunc's dispatch), sums formed in place in their first
    temporary, and the external root load averaged only by the form that uses it; every
    value is the same operation in the same order as (2.106)-(2.118) written out
    (tests/physics/test_structural_rom.py compares to the bit)."""
    h = state.dt
    d0, dm1 = state.d, state.d_prev
    mh2, H3, H4 = model.three_level_matrices(h)
    a_r = second_difference(xr1, state.x_r, state.x_r_prev, h)              # (2.111)
    Ga = model.G.dot(a_r)
    rhs = f1 + state.f                                                      # (2.114)
    rhs += state.f_prev
    rhs /= 3.0
    rhs += Ga
    if not levelwise:
        rhs += H3.dot(d0)                                                   # (2.115-2.116)
        rhs += H4.dot(dm1)
    else:
        rhs += mh2.dot(2.0 * d0 - dm1)
        rhs -= (state.g + state.g_prev) / 3.0
    damp = model._c_step.dot(dm1)   # damping c d' with the central difference
    damp /= 2.0 * h
    rhs += damp
    qs = model.quasi_static
    if qs is not None:      # the condensed modes' static rows (SubBodyModel.with_quasi_static)
        rhs[qs] = (f1[qs] + Ga[qs]) / 3.0
    d1 = _solve(model.h1_factor(h), rhs)                                     # (2.112)
    d_ddot_c = second_difference(d1, d0, dm1, h)                             # (2.107)
    # (2.118): -M_ru x_u'' - K_ru x_u(avg) [- M_rr x_r'' - K_rr x_r(avg)], x_u = U x_r + Phi d
    xr_avg = xr1 + state.x_r
    xr_avg += state.x_r_prev
    xr_avg /= 3.0
    zero = _ZEROS.get(model.n_r)
    if zero is None:
        zero = _ZEROS[model.n_r] = _read_only(np.zeros(model.n_r))[0]
    fr1 = zero if fr1 is None else fr1
    fr0 = zero if state.f_r is None else state.f_r
    if form == "seed":   # each form averages only the levels it uses
        d_avg, fr_avg = d1 + d0, None
        d_avg += dm1
        d_avg /= 3.0
    else:
        d_avg, fr_avg = None, fr1 + fr0
        fr_avg += zero if state.f_r_prev is None else state.f_r_prev
        fr_avg /= 3.0
    F_r = _interface_force(model, form, a_r, d_ddot_c, xr_avg, d_avg, fr_avg)
    new = SubBodyState(state.t + h, h, d1, d0, f1, state.f, model.k_uu.dot(d1), state.g,
                       xr1, state.x_r, v1, fr1, fr0)
    return new, backward_rate(d1, d0, dm1, h), d_ddot_c, F_r


#: read-only zero vectors by length: the external root load left out
_ZEROS: dict[int, np.ndarray] = {}


def _interface_force(model: SubBodyModel, form, a_r, d_ddot, xr_avg, d_avg, fr_avg):
    """The interface force at level n from the level-n central differences (root acceleration
    ``a_r``, modal acceleration ``d_ddot``) and three-level averages (``xr_avg``, ``d_avg``, the
    external root load ``fr_avg``): (2.118) with the root rows (``form == "seed"``, which does
    not read ``fr_avg``) or the reduced system's root row (``"summation"``, which does not read
    ``d_avg``), as :func:`sub_body_step` documents. ``.dot`` and in-place sums: the values of
    the expressions written with ``@``, left to right, to the bit (see :func:`_advance`)."""
    if form == "seed":
        return (-(model._Mr_r.dot(a_r) + model._Mr_d.dot(d_ddot))
                - (model._S.dot(xr_avg) + model._Kr_d.dot(d_avg)))
    F_r = model._neg_M_G.dot(a_r)       # -M_G x_r'' + G^T d'' - S x_r(avg) + f_r(avg)
    F_r += model.G.T.dot(d_ddot)
    F_r -= model._S.dot(xr_avg)
    F_r += fr_avg
    return F_r


def sub_body_static_interface_force(model: SubBodyModel, d, x_r, *, interface_force="seed",
                                    f_root=None):
    """The interface force of the sub-body at rest: deflection ``d`` (m,), root held at ``x_r``
    (n_r,), external root load ``f_root`` (n_r,, ``"summation"``; None = zero). It is the force
    :func:`sub_body_step` gives when every level holds these values (no acceleration): for the
    static deflection ``d = k_uu^-1 f`` (seed 4.1) the force of the sub-body's static state, which
    an FMU publishes before its first step (``-K_ru x_u`` of (2.118) with the root rows, or
    ``f_r - S x_r`` in the summation form)."""
    if interface_force not in ("seed", "summation"):
        raise ValueError(f"interface_force must be 'seed' or 'summation'; got {interface_force!r}")
    nr = model.n_r
    d = as_vector("d", d, model.n_modes)
    x_r = as_vector("x_r", x_r, nr)
    fr = np.zeros(nr) if f_root is None else as_vector("f_root", f_root, nr)
    return _interface_force(model, interface_force, np.zeros(nr), np.zeros(model.n_modes), x_r, d,
                            fr)


def seed_interface_force(model: SubBodyModel, state_n: SubBodyState, state_np1: SubBodyState):
    """The literal (2.118) (only the x_u terms of the first row of (2.89)), centred at level n.

    For comparison with :attr:`SubBodyOutputs.F_r`: it differs by ``M_rr x_r'' + K_rr x_r(avg)``.
    ``state_n`` is the state before the step, ``state_np1`` after it.
    """
    h = state_n.dt
    a_r = second_difference(state_np1.x_r, state_n.x_r, state_n.x_r_prev, h)
    xr_avg = (state_np1.x_r + state_n.x_r + state_n.x_r_prev) / 3.0
    d_dd = second_difference(state_np1.d, state_n.d, state_n.d_prev, h)
    d_avg = (state_np1.d + state_n.d + state_n.d_prev) / 3.0
    return -(model._Mr_r_seed @ a_r + model._Mr_d @ d_dd) - (model._S_seed @ xr_avg + model._Kr_d @ d_avg)


def sub_body_discrete_energy(model: SubBodyModel, state: SubBodyState):
    """The invariant of the three-level scheme between levels n-1 and n (constant symmetric k):

    ``E = 1/2 [(d - d_prev)^T m (d - d_prev)/h^2 + (d^T k d + d^T k d_prev + d_prev^T k d_prev)/3]``.
    Exactly conserved by :func:`sub_body_step` when ``f = 0`` and ``x_r'' = 0``; ~ the mechanical
    energy ``d'.m.d'/2 + d.k.d/2`` (to O(h^2)).
    """
    return three_level_energy(model.m_uu, model.k_uu, state.d, state.d_prev, state.dt)
