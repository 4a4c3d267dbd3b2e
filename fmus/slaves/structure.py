"""Structural ROM FMUs (DESIGN section 5, seed 2.7): thin FMI shells over
:mod:`..physics.rom_free_body` and :mod:`..physics.rom_sub_body`, data from
``resources/data/structure.npz``.

``FreeBodyStructure`` — the free main body in modal coordinates (2.84-2.88): inputs the
generalised aerodynamic forces of its modes and one load port per attachment point (interface
force and moment of a sub-body, body axes, at the attachment); outputs the modal amplitudes and
rates and, at each attachment, the elastic translation and rotation and their rates (seed
Table 4.1 steps 1-3: what a sub-body needs at its root). ``integrator``: the exact modal step
(loads held over the step) or, the default when the body has attachments, the sub-bodies'
three-level scheme with their interface loads as its level-n values — the consistent pairing:
the exact step with a held interface force gains energy (rom_sub_body module docstring).

``SubBodyStructure`` — a displacement-driven sub-body (2.89-2.119), three-level integration
(2.106-2.116): inputs the generalised aerodynamic forces of its fixed-interface modes and the root
motion (translation and rotation of the root point and their rates, body axes); outputs the
modal amplitudes and rates, the interface force and moment on the main body at the root point
(2.118, with the root rows; or, ``interface_force = 2``, the force-summation form with the
external loads' resultant ``F_ext_root``, ``M_ext_root`` as further inputs), the root motion in
the sub-body's own axes (for an aero FMU's root-motion shapes), the hinge moment and the tip
deflection. ``mount_roll`` turns the dataset about the body x axis and ``mirror_y`` mirrors it
in the x-z plane, as the aero FMU does, so one FMU serves every fin of a cruciform tail or both
surfaces of a pair.

Both start from initial-condition parameters of their modal state, ``eta0[i]``, ``eta_dot0[i]``
(the free body) and ``d0[i]``, ``d_dot0[i]`` (the sub-body), start 0: at rest, or, with
``static_start``, an offset from the static deflection. ``hsv linearize`` perturbs the states
through them (a fixed parameter is the one way FMI gives a master to move a state). With
``static_start`` the outputs in Initialization Mode, at fmi2ExitInitializationMode and until the
first step (recomputed when inputs are set: the master's start-time fixed point) are those of
the static state under the inputs set, the deflection and, of a sub-body, its interface loads:
what the first step publishes when the inputs stay, so a flexible start has no first-window
kick from loads that appear only after a step.

Thermoelastic stiffness (issue 5 items 3-4, seed 2.7.3, 6.2.7), both forms
(:class:`ThermalCoordinates`): when the dataset carries a thermal model (``ts_*`` arrays: the
fin's surrogate, :func:`builders.struct_datasets.ic3x_fin_thermal_surrogate`, or the body beam's
exact material parts, :mod:`builders.structures.body_thermal`) the FMU has inputs ``c[1..n_c]``,
the thermal mode coordinates. The free body then steps with the full k(c) (its modal damping
stays at the reference frequencies) and adds f_T(c) to its generalised forces. At a doStep whose
c differs from the previous one the generalised stiffness and thermal load come from the thermal
model, anchored at
the dataset's reference stiffness, ``k(c) = k_ref + k~(c) - k~(0)``, ``f_T(c) = f~(c) - f~(0)``
(so c = 0 is the unheated model exactly, and the surrogate's own error at the reference corner
does not appear as a jump), and the model is ``model.with_modal_stiffness(k(c))`` (constraint
modes and root rows kept at the reference stiffness: an approximation when the root region
softens). Models are cached per distinct c (c is normally held over many steps: the thermal ROM
is slow), so an unchanged c never refactorises. ``f_T`` is added to the generalised force of the
step (the f_u = Phi^T (F^H + F^A) of 2.101/2.104) and passed as its thermal part. ``omega_1`` is the
first frequency of the current reduced model. A coordinate outside the surrogate's training box
keeps the run going (the surrogate extrapolates) and logs one warning per excursion naming the
coordinate, its value and the range.
"""
from __future__ import annotations

from collections import OrderedDict

import numpy as np
from pythonfmu.enums import Fmi2Status
from scipy.linalg import eigh

from ..physics import rom_free_body as fb
from ..physics import rom_sub_body as sb
from ..datasets import FreeBodyDataset, SubBodyDataset
from ..physics import surrogate_eval as se
from .base import FmuInputError, HsvSlave

EXACT, THREE_LEVEL = 1, 2  # FreeBodyStructure.integrator
SEED, SUMMATION = 1, 2     # SubBodyStructure.interface_force


_MIRROR = np.diag([1.0, -1.0, 1.0])


def _roll(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _thermal_surrogate(d):
    """The thermal surrogate stored in a structure dataset (its ``thermal`` model), or None."""
    if d.thermal is None:
        return None
    try:
        return se.from_arrays(d.thermal.meta, d.thermal.arrays)
    except (KeyError, ValueError) as e:
        raise FmuInputError(f"the thermal surrogate of the structure dataset cannot be read: "
                            f"{e}") from None


# Two communication steps are one step size of the three-level scheme when they differ by less
# than this, relative. A master's window sizes t1 - t0 jitter by ulps of t (ulp(8 s) = 1.8e-15 s,
# 1.8e-12 of a 1 ms step; 2e-9 of a 0.1 ms step at 1000 s), and restarting the levels on such a
# jitter, every step, multiplied the unresolved modes' ringing by 1e3-1e4 a step
# (tests/benchmarks/fin_high_modes.py: the IC3X terminal phase from 8.0 s); a real change of
# step (halving after a rejected window) is 0.5.
SAME_STEP_RTOL = 1e-6


def _same_step(h_levels: float, h: float) -> bool:
    """Whether a step of size ``h`` continues levels spaced ``h_levels`` (:data:`SAME_STEP_RTOL`)."""
    return abs(h_levels - h) <= SAME_STEP_RTOL * h


_MODEL_CACHE = 32  # distinct thermal states whose reduced models are kept
# declared limit of a thermal mode coordinate (a temperature amplitude): far outside every
# training range. The coordinates of a thermal ROM's orthonormal POD modes scale with the square
# root of its FE node count times the temperature rise (the IC3X body's a[1] is about -4.4e4 K at
# the end of the cruise: 4,087 nodes ~1000 K above 293 K), so the bound is 1e6 K, not a melting
# point
C_MAX = 1.0e6  # K
# bounds on the load and motion inputs: far beyond anything a vehicle structure carries (1e12 N is
# a hundred million tonnes-force), far inside the double range, so that a step that accepts them
# cannot leave an overflowing level in the three-level history that poisons every later step
LOAD_MAX = 1.0e12        # N, N.m, and the generalised forces on mass-normalised modes
MOTION_MAX = 1.0e3       # m, rad (root motion)
RATE_MAX = 1.0e6         # m/s, rad/s
_LOAD = dict(min=-LOAD_MAX, max=LOAD_MAX)


def _first_frequency(k, m=None):
    """Lowest natural frequency (rad/s) of the reduced model (k, m); m = identity if None."""
    lam = eigh(k, m, eigvals_only=True, subset_by_index=[0, 0])[0]
    return float(np.sqrt(max(lam, 0.0)))


def _static_deflection(w2, f):
    """The free body's static modal deflection k^-1 f (seed 4.1), k = diag(w2) (w2 of shape
    (n,)) or the (n, n) w2; a rigid (zero-frequency) mode has none."""
    if w2.ndim == 1:
        return np.divide(f, w2, out=np.zeros_like(f), where=w2 > 0)
    return np.linalg.solve(w2, f)


def _modal_start(slave, state: str, n: int):
    """The initial-condition parameters ``{state}0[1..n]`` and ``{state}_dot0[1..n]`` of the
    modal state at t = 0 (what ``hsv linearize`` perturbs, seed (6.4)-(6.5)); start 0 is the
    start at rest. With ``static_start`` they are an offset from the static deflection.
    Returns their indices in ``slave.r``."""
    amp = slave.real_array(f"{state}0", n, "parameter", min=-MOTION_MAX, max=MOTION_MAX,
                           description=lambda i: f"Initial amplitude of mode {i + 1} (added to "
                                                 "the static deflection if static_start)")
    rate = slave.real_array(f"{state}_dot0", n, "parameter", min=-RATE_MAX, max=RATE_MAX,
                            description=lambda i: f"Initial rate of mode {i + 1}")
    return amp, rate


class ThermalCoordinates:
    """The thermal mode coordinates c[1..n_c] of a structure FMU whose dataset carries a thermal
    model (``ts_*``: a surrogate, or exact material parts): inputs registered from its metadata,
    the stiffness and thermal load anchored at the dataset's reference stiffness,
    ``k(c) = k_ref + k~(c) - k~(0)``, ``f_T(c) = f~(c) - f~(0)`` (c = 0 is the reference model
    exactly), derived models cached per distinct c, and one warning per excursion of a
    coordinate outside the training box. Needs ``self.static.thermal`` (the dataset's typed
    ThermalModel: coordinate names, descriptions) and ``self.static.sur`` set (None: none)."""

    def _register_thermal(self, k_ref):
        st = self.static
        st.models = OrderedDict()   # c (tuple) -> derived, read-only data
        self.k_c = np.zeros(0, dtype=np.intp)
        self.c_key = None           # the thermal state of the current model (tuple), None = ref
        self.c_warned = []          # per coordinate: outside the box and already warned
        if st.sur is None:
            return
        names = list(st.thermal.coordinates or [f"shape {j + 1}"
                                                 for j in range(st.sur.n_inputs)])
        descr = st.thermal.descriptions or {}
        st.c_names = [f"c[{j + 1}]" for j in range(len(names))]
        st.c_shapes = names
        self.k_c = np.array([self.real(
            f"c[{j + 1}]", "input", 0.0, unit="K", min=-C_MAX, max=C_MAX,
            description=f"Thermal mode coordinate {j + 1}, shape '{nm}' (amplitude "
                        f"in K; training range [{st.sur.lower[j]:.4g}, {st.sur.upper[j]:.4g}] K): "
                        + str(descr.get(nm, "")))
            for j, nm in enumerate(names)], dtype=np.intp)
        st.k_ref = np.array(k_ref, dtype=float)
        st.k0_sur, st.f0_sur = se.unpack(st.sur.predict(np.zeros(len(names))), st.sur.n_modes)

    def _reset_thermal(self):
        self.c_key, self.c_warned = None, []

    def _thermal_c(self):
        """(key, c) of the current thermal coordinates, or None at the reference state."""
        if self.static.sur is None:
            return None
        c = self.r[self.k_c]
        key = tuple(c.tolist())  # plain floats (a generator of float(x) and np.any cost 10x)
        if key != self.c_key:
            self._check_box(c)
            self.c_key = key
        return (key, c) if any(key) else None  # c: a copy already (fancy indexing)

    def _thermal_kf(self, c):
        """(k(c), f_T(c)), anchored at the reference."""
        st = self.static
        k, f = st.sur.stiffness(c)
        return st.k_ref + (k - st.k0_sur), f - st.f0_sur

    def _thermal_cached(self, key, c, make):
        """``make(c)`` for the thermal state ``key``, computed once per distinct state."""
        models = self.static.models
        hit = models.get(key)
        if hit is None:
            hit = models[key] = make(c)
            if len(models) > _MODEL_CACHE:
                models.popitem(last=False)
        else:
            models.move_to_end(key)
        return hit

    def _check_box(self, c):
        st = self.static
        lo, hi = st.sur.lower, st.sur.upper
        warned = self.c_warned if len(self.c_warned) == len(c) else [False] * len(c)
        outside = [bool(x < lo[j] or x > hi[j]) for j, x in enumerate(c)]
        for j, x in enumerate(c):
            if outside[j] and not warned[j]:
                self.log(f"{st.c_names[j]} ('{st.c_shapes[j]}') = {x:g} K is outside the thermal "
                         f"model's training range [{lo[j]:g}, {hi[j]:g}] K: the stiffness "
                         "and thermal load are extrapolated", Fmi2Status.warning)
        self.c_warned = outside  # a new list: the state is never changed in place (IMMUTABLE_STATE)


class FreeBodyStructure(ThermalCoordinates, HsvSlave):
    """Free main body: eta'' + 2 zeta omega eta' + k(c) eta = Q_aero + f_T(c) + Psi^T loads,
    k = diag(omega^2) at the reference thermal state."""

    IMMUTABLE_STATE = STEP_REFRESHES_OUTPUTS = True

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        d = self.load_dataset(FreeBodyDataset)
        st = self.static
        st.omega, st.zeta = d.omega, d.zeta
        st.damping = fb.modal_damping(st.omega, st.zeta)  # at the reference frequencies
        st.damping_matrix = np.diag(st.damping)           # with a thermal (dense) k(c)
        st.psi = d.attachment_shapes  # (attachment, 6, mode)
        st.att_names = [str(a) for a in d.attachment_names]
        n, na = len(st.omega), len(st.att_names)
        vec = self.real_vector
        self.k_Q = self.real_array("Q", n, "input", **_LOAD, description=lambda i: (
            f"Generalised aerodynamic force on mode {i + 1}"))
        self.k_F = np.array([vec(f"F_att{a + 1}", 3, "input", 0.0, unit="N", **_LOAD,
                                 description=f"Interface force on the body at "
                                             f"{st.att_names[a]}'s root, body axes")
                             for a in range(na)], dtype=np.intp).reshape(na, 3)
        self.k_M = np.array([vec(f"M_att{a + 1}", 3, "input", 0.0, unit="N.m", **_LOAD,
                                 description=f"Interface moment on the body at "
                                             f"{st.att_names[a]}'s root, body axes")
                             for a in range(na)], dtype=np.intp).reshape(na, 3)
        self.k_FM = np.concatenate((self.k_F, self.k_M), axis=1)  # the loads, one index
        self.o_eta = self.real_array("eta", n, "output", description=lambda i: (
            f"Amplitude of mode {i + 1} ({d.mode_names[i]}, {st.omega[i] / 2 / np.pi:.4g} Hz)"))
        self.o_etadot = self.real_array("eta_dot", n, "output",
                                        description=lambda i: f"Rate of mode {i + 1}")
        self.o_att = {}
        for a in range(na):
            for q, u, what in [("u", "m", "Elastic translation"), ("theta", "rad", "Elastic rotation"),
                               ("u_dot", "m/s", "Elastic translation rate"),
                               ("theta_dot", "rad/s", "Elastic rotation rate")]:
                self.o_att[(a, q)] = vec(f"{q}_att{a + 1}", 3, "output", unit=u,
                                         description=f"{what} of the body at {st.att_names[a]}'s "
                                                     "root, body axes")
        # per attachment, where its displacement (u, theta) and rate (u_dot, theta_dot) go
        o = self.o_att
        self.o_disp, self.o_vel = (
            np.array([np.r_[o[(a, p)], o[(a, q)]] for a in range(na)], dtype=np.intp).reshape(na, 6)
            for p, q in (("u", "theta"), ("u_dot", "theta_dot")))
        self.k_static = self.boolean("static_start", "parameter", True,
                                     description="Start from the static deflection under the "
                                                 "loads of the first step (no start transient); "
                                                 "the outputs before it are those of the static "
                                                 "state under the inputs set")
        st.thermal, st.sur = d.thermal, _thermal_surrogate(d)
        self._register_thermal(np.diag(st.omega ** 2))
        st.omega_1_ref = float(np.sqrt(max(np.min(st.omega ** 2), 0.0)))
        st.w2_ref = st.omega ** 2   # k at the reference state, formed once (read-only)
        st.w2_ref.flags.writeable = False
        self.o_omega1 = self.real("omega_1", "output", unit="rad/s",
                                  description="First natural frequency of the current (thermally "
                                              "updated) modal model")
        self.k_integ = self.integer(
            "integrator", "parameter", THREE_LEVEL if na else EXACT, min=EXACT, max=THREE_LEVEL,
            description=f"{EXACT} = exact modal step, loads held over the step (for loads given "
                        f"at the step's start or as window means); {THREE_LEVEL} = the three-level "
                        "scheme of the sub-bodies (2.106-2.116), Q averaged over three levels, "
                        "interface loads as level-n values: the consistent choice when sub-bodies "
                        "(SubBodyStructure) are attached (default if the body has attachments). "
                        f"{THREE_LEVEL} needs this step's END values of Q and of the interface "
                        "loads (the FMU declares it, hsv-cosim annotation inputTiming, and the "
                        "hsv master hands it end values; window means make it first order)")
        self.k_eta0, self.k_etadot0 = _modal_start(self, "eta", n)
        self.state = fb.free_body_initial_state(np.zeros(n))
        self.levels = None
        self.started = False
        self.freeze_interface()

    def _interface_force(self):
        loads = self.r[self.k_FM]  # (att, 6): force, moment
        return np.einsum("akm,ak->m", self.static.psi, loads)

    def initialize(self):
        self.state = fb.free_body_initial_state(self.r[self.k_eta0], self.r[self.k_etadot0],
                                                f0=self.r[self.k_Q] + self._interface_force())
        self.levels = None  # the three-level scheme's levels, set up at the first doStep
        self.started = False
        self._reset_thermal()
        self._initial_outputs()

    def refresh_outputs(self):
        if not self.started:  # before the first step: the start state of the inputs set
            self._initial_outputs()

    def _initial_outputs(self):
        """The outputs of the start state, in Initialization Mode and until the first step:
        with ``static_start`` the modes at rest in their static deflection under the inputs'
        loads (k eta = Q + f_T + Psi^T loads, seed 4.1), the state the first step starts from
        when the inputs stay as they are; otherwise ``eta0``."""
        w2, f_T, omega_1 = self._thermal()
        eta = self.r[self.k_eta0]
        if self.b[self.k_static]:
            f = self.r[self.k_Q] + self._interface_force()
            eta = _static_deflection(w2, f if f_T is None else f + f_T) + eta
        self._outputs(eta, self.r[self.k_etadot0])
        self.r[self.o_omega1] = omega_1

    def _thermal(self):
        """(k: omega^2 (n,) at the reference or (n, n), f_T or None, omega_1) at the current
        thermal coordinates (modal damping stays at the reference frequencies)."""
        st = self.static
        tc = self._thermal_c()
        if tc is None:
            return st.w2_ref, None, st.omega_1_ref

        def make(c):
            k, f = self._thermal_kf(c)
            return k, f, _first_frequency(k)
        return self._thermal_cached(*tc, make)

    def do_step(self, current_time, step_size):
        st = self.static
        w2, f_T, omega_1 = self._thermal()
        Q, F_c = self.r[self.k_Q], self._interface_force()
        if f_T is not None:
            Q = Q + f_T
        c = st.damping
        self.r[self.o_omega1] = omega_1
        s = self.state
        if not self.started:
            self.started = True
            if self.b[self.k_static]:
                f = Q + F_c
                # the modal start parameters are an offset from the static deflection
                s = self.state = fb.free_body_initial_state(_static_deflection(w2, f) + s.eta,
                                                            s.eta_dot, f0=f, t0=current_time)
        if self.i[self.k_integ] == EXACT:
            s = self.state = fb.free_body_step(s, step_size, Q + F_c, w2, c=c)
            self._outputs(s.eta, s.eta_dot)
            return True
        lv = self.levels
        if lv is None or not _same_step(lv.dt, step_size):
            # (re)start the levels from the current state: they must be equally spaced
            lv = fb.free_body_levels_initial(s.eta, step_size, w2, eta_dot0=s.eta_dot, c=c,
                                             f0=Q, f_centred0=F_c, t0=current_time)
        # the step's arithmetic without its argument checks (the inputs were checked when set,
        # the outputs are checked after the step); a dense k(c) takes the dense damping
        self.levels, eta_dot = fb.free_body_three_level_advance(
            lv, Q, w2, c if w2.ndim == 1 else st.damping_matrix, F_c)
        s = self.state = fb.FreeBodyState(lv.t + step_size, self.levels.eta.copy(), eta_dot,
                                          Q + F_c)
        self._outputs(s.eta, s.eta_dot)
        return True

    def _outputs(self, eta, eta_dot):
        r, psi = self.r, self.static.psi
        r[self.o_eta], r[self.o_etadot] = eta, eta_dot
        r[self.o_disp], r[self.o_vel] = psi @ eta, psi @ eta_dot  # (att, 6)


class SubBodyStructure(ThermalCoordinates, HsvSlave):
    """Displacement-driven sub-body with the seed's three-level scheme."""

    IMMUTABLE_STATE = STEP_REFRESHES_OUTPUTS = True

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        d = self.load_dataset(SubBodyDataset)
        st = self.static
        st.model = sb.SubBodyModel(d.Muu, d.Mur, d.Kuu, d.Kur, d.phi, M_rr=d.Mrr, K_rr=d.Krr,
                                   c_uu=fb.modal_damping(d.omega, d.zeta))  # at the reference
        st.omega, st.p0, st.hinge = d.omega, d.root_point, d.hinge_axis
        # the twin surface's hinge as built (as the aero FMU's mirror), else the mirror image
        # of an axis of rotation
        st.mirror_hinge = d.mirror_hinge_axis if d.mirror_hinge_axis is not None \
            else -(_MIRROR @ st.hinge)
        st.phi_tip = d.phi[d.tip_w_index]
        n = len(st.omega)
        st.thermal, st.sur = d.thermal, _thermal_surrogate(d)
        st.omega_1_ref = _first_frequency(st.model.k_uu, st.model.m_uu)
        real, vec = self.real, self.real_vector
        self.k_roll = real("mount_roll", "parameter", 0.0, unit="rad", display_unit="deg",
                           description="Rotation of the sub-body about the body x axis (one fin "
                                       "dataset for every fin of a cruciform tail)")
        self.k_mirror = self.boolean("mirror_y", "parameter", False,
                                     description="Mirror the dataset in the body x-z plane (before "
                                                 "mount_roll): the right-hand twin of a left-hand "
                                                 "surface, as the aero FMU's mirror_y")
        self.k_Q = self.real_array("Q", n, "input", **_LOAD, description=lambda i: (
            f"Generalised aerodynamic force on mode {i + 1}"))
        self.k_u = vec("u_root", 3, "input", 0.0, unit="m", min=-MOTION_MAX, max=MOTION_MAX,
                       description="Enforced translation of the root point, body axes")
        self.k_th = vec("theta_root", 3, "input", 0.0, unit="rad", min=-MOTION_MAX, max=MOTION_MAX,
                        description="Enforced rotation of the root, body axes")
        self.k_ud = vec("u_root_dot", 3, "input", 0.0, unit="m/s", min=-RATE_MAX, max=RATE_MAX,
                        description="Enforced translation rate of the root point, body axes")
        self.k_thd = vec("theta_root_dot", 3, "input", 0.0, unit="rad/s", min=-RATE_MAX,
                         max=RATE_MAX,
                         description="Enforced rotation rate of the root, body axes")
        own = "the sub-body's own axes (before mount_roll)"
        self.k_Fe = vec("F_ext_root", 3, "input", 0.0, unit="N", **_LOAD,
                        description=f"Resultant of the external (aerodynamic) loads on the "
                                    f"sub-body, {own}: f_r = U^T F_u, e.g. an aero FMU's "
                                    "generalised forces on the root-translation shapes; used by "
                                    f"interface_force = {SUMMATION}")
        self.k_Me = vec("M_ext_root", 3, "input", 0.0, unit="N.m", **_LOAD,
                        description=f"Moment of the external loads about the root point, {own}; "
                                    f"used by interface_force = {SUMMATION}")
        self.k_FMe = np.concatenate((self.k_Fe, self.k_Me))  # the external root load f_r
        self.k_form = self.integer(
            "interface_force", "parameter", SEED, min=SEED, max=SUMMATION,
            description=f"{SEED} = Klock (2017) (2.118) with the root rows (the loads reach the "
                        "root through the elastic deflection of the basis); "
                        f"{SUMMATION} = the root row of the reduced system (Guyan inertia, elastic "
                        "inertia coupling and F_ext_root/M_ext_root: exact load transfer whatever "
                        "the basis, and the coupled structure is the assembled reduced system; "
                        "needs F_ext_root and M_ext_root connected: left at 0 the external loads "
                        "do not reach the root)")
        self.o_d = self.real_array("d", n, "output", description=lambda i: (
            f"Amplitude of fixed-interface mode {i + 1} ({st.omega[i] / 2 / np.pi:.4g} Hz)"))
        self.o_ddot = self.real_array("d_dot", n, "output",
                                      description=lambda i: f"Rate of mode {i + 1}")
        self.o_F = vec("F_root", 3, "output", unit="N",
                       description="Interface force of the sub-body on the main body at the root "
                                   "point, body axes (2.118 or its force-summation form, "
                                   "interface_force; at the step's start time)")
        self.o_M = vec("M_root", 3, "output", unit="N.m",
                       description="Interface moment on the main body about the root point, "
                                   "body axes (2.118 or its force-summation form; at the step's "
                                   "start time)")
        self.o_root = {q: vec(f"{q}_r", 3, "output", unit=u,
                              description=f"{what} of the root, {own} (x_r of Klock (2017) "
                                          "(2.89), as used in the last step): the root-motion "
                                          "inputs of an aero FMU")
                       for q, u, what in [("u", "m", "Translation"), ("theta", "rad", "Rotation"),
                                          ("u_dot", "m/s", "Translation rate"),
                                          ("theta_dot", "rad/s", "Rotation rate")]}
        self.o_xr = np.r_[self.o_root["u"], self.o_root["theta"]]        # x_r, as _root
        self.o_vr = np.r_[self.o_root["u_dot"], self.o_root["theta_dot"]]  # its rate
        self.o_hinge = real("hinge_moment", "output", unit="N.m",
                            description="Moment of the sub-body's loads about its hinge axis")
        self.o_tip = real("tip_deflection", "output", unit="m",
                          description="Elastic deflection normal to the fin at mid tip chord")
        self.k_static = self.boolean("static_start", "parameter", True,
                                     description="Start from the static deflection under the "
                                                 "loads of the first step (no start transient); "
                                                 "the outputs before it are those of the static "
                                                 "state under the inputs set")
        self._register_thermal(st.model.k_uu)
        self.o_omega1 = real("omega_1", "output", unit="rad/s",
                             description="First natural frequency of the current (thermally "
                                         "updated) reduced model")
        self.k_qs = real("quasi_static_above_hz", "parameter", 0.0, min=0.0,
                         description="Modes whose reference frequency is above this (Hz) are condensed "
                                     "quasi-statically (mode-acceleration method, "
                                     "SubBodyModel.with_quasi_static), the others stepped by the "
                                     "three-level scheme; 0 = none (every mode stepped)")
        self.k_d0, self.k_ddot0 = _modal_start(self, "d", n)
        self.state = None
        st.qs_models = {}           # quasi_static_above_hz -> the reference model so condensed
        self.a_r_levels = None      # (x_r(n-1), h) of the last step: its root acceleration
        self.mount = None           # (A, B, hinge axis) of the mounting parameters (_mount)
        self.freeze_interface()

    def _thermal(self):
        """(model, f_T or None, omega_1) at the current thermal coordinates."""
        st = self.static
        tc = self._thermal_c()
        ref = self._reference_model()
        if tc is None:
            return ref, None, st.omega_1_ref   # the reference state, exactly
        qs = ref.quasi_static

        def make(c):
            k, f = self._thermal_kf(c)
            model = st.model.with_modal_stiffness(k)
            omega_1 = _first_frequency(model.k_uu, model.m_uu)
            return model.with_quasi_static(qs), f, omega_1
        key, c = tc
        # the cache is shared by the instances: the condensed set is part of the key
        return self._thermal_cached(key if qs is None else (key, tuple(qs.tolist())), c, make)

    def _reference_model(self):
        """The reference model with the modes above ``quasi_static_above_hz`` condensed (the
        model itself for 0), made once per value and kept in ``static``: a model holds LAPACK
        routines in its cached factors, which an FMU state must not (it is serialised)."""
        st = self.static
        hz = float(self.r[self.k_qs])
        model = st.qs_models.get(hz)
        if model is None:
            model = st.qs_models[hz] = st.model.with_quasi_static_above(hz, st.omega)
        return model

    def _mount(self):
        """Dataset -> body axes: ``A`` for vectors (forces, translations) and ``B = det(A) A`` for
        axial vectors (moments, rotations), with A = roll (after a mirror in y if mirror_y), and
        the hinge axis in body axes. Of fixed parameters: computed at initialization."""
        A = roll = _roll(float(self.r[self.k_roll]))
        B = A
        if self.b[self.k_mirror]:
            A = A @ _MIRROR
            B = -A
        hinge = self.static.mirror_hinge if self.b[self.k_mirror] else self.static.hinge
        return A, B, roll @ hinge

    def _root(self):
        """Root motion in the dataset's own axes: x_r = (t, theta), and its rate."""
        A, B, _ = self.mount
        r = self.r
        # .dot: the BLAS call of ``@`` on the same operands (the same bits), without the
        # matmul ufunc's dispatch (a microsecond per product: the fins step thousands of times)
        x = np.concatenate((A.T.dot(r[self.k_u]), B.T.dot(r[self.k_th])))
        v = np.concatenate((A.T.dot(r[self.k_ud]), B.T.dot(r[self.k_thd])))
        return x, v

    def initialize(self):
        self.mount = self._mount()
        self.state = None  # the step size is known at the first doStep
        self.a_r_levels = None
        self._reset_thermal()
        self._initial_outputs()

    def refresh_outputs(self):
        if self.state is None:  # before the first step: the start state of the inputs set
            self._initial_outputs()

    def _initial_outputs(self):
        """The outputs of the start state, in Initialization Mode and until the first step:
        with ``static_start`` the sub-body at rest in its static deflection under the inputs'
        loads (K d = Q, seed 4.1) and the interface force of that state, the force the first
        step publishes when the inputs stay as they are; otherwise at rest in ``d0`` with no
        interface force."""
        x_r, v_r = self._root()
        model, f_T, omega_1 = self._thermal()
        d, F_r = self.r[self.k_d0], np.zeros(6)
        if self.b[self.k_static]:
            form, f_root = self._interface_form()
            d = model.static_modal_deflection(self._modal_force(f_T)) + d
            F_r = sb.sub_body_static_interface_force(model, d, x_r, interface_force=form,
                                                     f_root=f_root)
        self._publish(d, self.r[self.k_ddot0], F_r, x_r, v_r)
        self.r[self.o_omega1] = omega_1

    def _modal_force(self, f_T):
        """The generalised force of the step: Q plus the thermal load f_T (None: none)."""
        f = self.r[self.k_Q]
        return f if f_T is None else f + f_T

    def _interface_form(self):
        """(interface_force form of :func:`.rom_sub_body.sub_body_step`, the external root
        load f_root of the summation form or None)."""
        if self.i[self.k_form] == SUMMATION:
            return "summation", self.r[self.k_FMe]  # F_ext_root, M_ext_root: a new array
        return "seed", None

    def _last_root_acceleration(self, s):
        """The root acceleration of the last step (2.111) from the levels ``s`` it left, formed
        only at a restart that needs it (None before the first step)."""
        if self.a_r_levels is None:
            return None
        x_r_prev_prev, h = self.a_r_levels
        return (s.x_r - 2.0 * s.x_r_prev + x_r_prev_prev) / h ** 2

    def do_step(self, current_time, step_size):
        x_r, v_r = self._root()
        model, f_T, omega_1 = self._thermal()
        f = self._modal_force(f_T)
        form, f_root = self._interface_form()
        s = self.state
        if s is None or not _same_step(s.dt, step_size):
            # start (or restart after a step change): the three-level scheme needs equally
            # spaced levels. The root inputs are this step's END values, so level 0 is taken
            # back from them with the root velocity at the start, and a restart continues from
            # the last level with its rates and root acceleration (a root moving steadily must
            # not see a spurious acceleration -v/h at a start)
            if s is None:
                # the modal start parameters are an offset from the static deflection
                d0, v0 = self.r[self.k_d0], self.r[self.k_ddot0]
                if self.b[self.k_static]:
                    d0 = model.static_modal_deflection(f) + d0
                xr0, vr0, ar0 = x_r - step_size * v_r, v_r, None
            else:
                d0, v0 = s.d, self.r[self.o_ddot].copy()  # second-order rate of the last step
                xr0, vr0, ar0 = s.x_r, s.x_r_dot, self._last_root_acceleration(s)
            s = sb.sub_body_initial_state(model, step_size, d0=d0, d_dot0=v0, x_r0=xr0,
                                          x_r_dot0=vr0, x_r_ddot0=ar0, f0=f, f_root0=f_root,
                                          t0=current_time)
        self.a_r_levels = (s.x_r_prev, step_size)  # its root acceleration, if a restart needs it
        # sub_body_step's arithmetic without its checks (the inputs were checked when set, the
        # outputs are checked after the step) and without the outputs not published here (the
        # thermal load f_T enters f; sub_body_step uses it apart only for F_wb, 2.119)
        self.state, d_dot, _, F_r = sb.sub_body_advance(model, s, f, x_r, v_r, form, f_root)
        # (2.118) is the level-n value of the scheme (centred at the step's start: its central
        # differences need the end level); the main body takes it as such when it runs the same
        # scheme (FreeBodyStructure integrator 2), which makes the coupled pair the three-level
        # scheme of the assembled structure
        self._publish(self.state.d, d_dot, F_r, x_r, v_r)
        self.r[self.o_omega1] = omega_1
        return True

    def _publish(self, d, d_dot, F_r, x_r, v_r):
        r = self.r
        A, B, hinge = self.mount
        r[self.o_d], r[self.o_ddot] = d, d_dot
        r[self.o_xr], r[self.o_vr] = x_r, v_r   # (u, theta), (u_dot, theta_dot)
        F, M = A.dot(F_r[:3]), B.dot(F_r[3:])  # .dot: as in _root
        r[self.o_F], r[self.o_M] = F, M
        r[self.o_hinge] = M.dot(hinge)
        r[self.o_tip] = float(self.static.phi_tip.dot(d))
