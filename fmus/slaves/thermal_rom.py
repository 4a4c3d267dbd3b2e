"""Thermal ROM FMU: the POD thermal model of one structure (DESIGN section 5, seed 2.6, 3.2).

A thin FMI shell over :mod:`..physics.thermal_rom`, configured entirely by its dataset
(:class:`..datasets.ThermalRomDataset`): the station heat fluxes ``q[1..N]`` come in (W/m^2,
positive into the wall), are mapped onto the modes by the dataset's ``Phi^T B`` and drive the
generalised heat equation from the coordinates ``a_init + da_start`` (the dataset's initial
state, offset by the parameters ``da_start``, 0 by default), stepped by Crank-Nicolson in
substeps of at most ``max_substep`` with the property ROM
(C_r, K_r, g_r of the modal coordinates) evaluated at each step's midpoint in a fixed-point loop
to ``tol`` (K), started from the last two substeps' rates extrapolated (kept in the FMU state,
so a rollback restores them too). A substep whose loop does not converge is halved, up to
four times (:func:`..physics.thermal_rom.advance`), before the step returns fmi2Discard (retry
with a smaller step).

Input timing: a step [t, t+h] takes ``q`` as the window mean (the trapezoidal load
(f(t) + f(t+h))/2 of (2.83)): the engine's default, so the build annotation declares no
``inputTiming``.

Outside the training range: the property ROM is evaluated at the coordinates clipped to its
training box (the nearest trained point), never extrapolated. The seed found that the
extrapolated properties make the solution diverge, and so did we: after one step of 1e6 W/m^2
fluxes the polynomial's C_r, K_r, far outside the box, stopped the fixed point converging, and
every later step was refused. Holding the properties at the box's edge is what a material table
does outside its range; the coordinates stay a solution of a generalised heat equation whose
capacity and conductivity are those of a trained (physical) field, so the loop converges and
the solution stays bounded, only with properties that are no longer those of the actual field.
``out_of_range`` flags it, ``range_excess`` says how far (in box widths), and a warning is
logged once per excursion.

Outputs: the modal coordinates ``a``, the wall temperature at every station and the temperature
at every probe (rows of the modes), the minimum and maximum nodal temperature per material,
``out_of_range`` and ``range_excess``, and ``iterations`` (the most fixed-point iterations a
substep of the last step took). A field with a non-positive absolute temperature (at the start
or after a step) is an error naming the inputs that caused it; the step is undone.
"""
from __future__ import annotations

import numpy as np
from pythonfmu.enums import Fmi2Status

from ..datasets import ThermalRomDataset
from ..physics import surrogate_eval as se
from ..physics import thermal_rom as tr
from .base import FmuInputError, HsvSlave

# Refused station flux: 1e8 W/m^2 is ten times the stagnation heating of a lunar-return capsule
Q_MAX = 1.0e8  # W/m^2
# Refused initial coordinate: the modes are orthonormal over the V nodes, so a = Phi^T (T - T_ref)
# and |a_j| <= ||T - T_ref||_2 <= sqrt(V) max|T - T_ref|; a field within 1e4 K of T_ref (beyond
# any solid's range) has |a_j| <= 1e4 sqrt(V) K (rounded up to two digits: a start value must lie
# inside its declared limits, and the vehicle ROMs start near -4e4 K)
T_SPREAD_MAX = 1.0e4  # K


def coordinate_limit(n_nodes: int) -> float:
    """The declared bound of an initial mode coordinate on ``n_nodes`` nodes (K)."""
    bound = T_SPREAD_MAX * float(np.sqrt(n_nodes))
    scale = 10.0 ** (np.floor(np.log10(bound)) - 1)
    return float(np.ceil(bound / scale) * scale)


class ThermalRom(HsvSlave):
    """POD thermal ROM with a property ROM of the generalised capacity and conductivity."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        d = self.load_dataset(ThermalRomDataset)
        if d.properties is None:
            raise FmuInputError(f"the thermal ROM dataset {d.FILE} has no property ROM "
                                "(keys ts_*)")
        st = self.static
        try:
            st.props = se.from_arrays(d.properties.meta, d.properties.arrays)
        except (KeyError, ValueError) as e:
            raise FmuInputError(f"the property ROM of {d.FILE} cannot be read: {e}") from None
        n = len(d.a_init)
        if (st.props.n_inputs, st.props.n_outputs) != (n, tr.n_property_outputs(n)):
            raise FmuInputError(f"the property ROM of {d.FILE} maps {st.props.n_inputs} "
                                f"coordinates to {st.props.n_outputs} values; {n} modes need "
                                f"{n} to {tr.n_property_outputs(n)}")
        st.n, st.T_ref, st.a_init = n, d.T_ref, d.a_init
        st.lower, st.upper = d.lower, d.upper
        try:
            st.extremes = tr.GroupExtremes(d.node_modes, d.material_node_lists())
        except ValueError as e:
            raise FmuInputError(f"the materials of {d.FILE}: {e}") from None
        st.station_modes, st.flux_modes, st.probe_modes = (d.station_modes, d.flux_modes,
                                                           d.probe_modes)
        real = self.real
        self.k_q = self.real_array("q", len(d.station_names), "input", unit="W/m2",
                                   min=-Q_MAX, max=Q_MAX, description=lambda i: (
                                       f"Heat flux into the wall at station "
                                       f"{d.station_names[i]} (window mean)"))
        self.k_dt = real("max_substep", "parameter", d.max_substep, unit="s", min=1e-6,
                         max=1e3, description="Longest internal Crank-Nicolson step")
        self.k_tol = real("tol", "parameter", tr.TOL, unit="K", min=1e-12, max=1.0,
                          description="Fixed-point tolerance: the largest change of any nodal "
                                      "temperature between the last two iterates of a step")
        a_max = coordinate_limit(d.node_modes.shape[0])
        # an offset from the dataset's initial state, not the state itself: a start value in the
        # model description must not carry the computed data's last bits (they differ between
        # machines, and the description is in the GUID)
        self.k_a0 = self.real_array("da_start", n, "parameter", unit="K", min=-a_max, max=a_max,
                                    description=lambda i: (
                                        f"Initial thermal mode coordinate {i + 1} less the "
                                        "dataset's initial state (0: start from it)"))
        self.o_a = self.real_array("a", n, "output", unit="K", description=lambda i: (
            f"Thermal mode coordinate {i + 1} (POD mode about {d.T_ref:g} K; training range "
            f"[{d.lower[i]:.4g}, {d.upper[i]:.4g}] K)"))
        self.o_wall = self.real_array("T_wall", len(d.station_names), "output", unit="K",
                                      description=lambda i: f"Wall temperature at station "
                                                            f"{d.station_names[i]}")
        self.o_probe = self.real_array("T_probe", len(d.probe_names), "output", unit="K",
                                       description=lambda i: f"Temperature at probe "
                                                             f"{d.probe_names[i]}")
        mats = [str(m) for m in d.material_names]
        self.o_min = self.real_array("T_min", len(mats), "output", unit="K",
                                     description=lambda i: f"Lowest temperature in {mats[i]}")
        self.o_max = self.real_array("T_max", len(mats), "output", unit="K",
                                     description=lambda i: f"Highest temperature in {mats[i]}")
        self.o_excess = real("range_excess", "output", unit="1",
                             description="How far the coordinates are outside the property "
                                         "ROM's training range, in box widths (0 inside)")
        self.o_flag = self.boolean("out_of_range", "output", False,
                                   description="A coordinate is outside the property ROM's "
                                               "training range (its properties are "
                                               "held at the nearest trained point)")
        self.o_iter = self.integer("iterations", "output", 0,
                                   description="Most fixed-point iterations a substep of the "
                                               "last step took")
        self.a = st.a_init.copy()
        self.history = None       # the last substeps' increments and lengths: the next's start
        self.warned = False
        self.freeze_interface()

    # ------------------------------------------------------------------ FMI life cycle
    def initialize(self):
        self.a = self.static.a_init + self.r[self.k_a0]
        self.history = None
        self.warned = False
        self._write_outputs(self.a)

    def _properties(self, a):
        # outside the training box the properties are those of the nearest trained point: the
        # extrapolated polynomial is unbounded there (the seed found the solution diverges)
        st = self.static
        return tr.unpack_properties(st.props.predict(np.minimum(np.maximum(a, st.lower),
                                                                st.upper)), st.n)

    def do_step(self, current_time, step_size):
        st = self.static
        f = st.flux_modes @ self.r[self.k_q]
        try:
            done = tr.advance(self.a, f, step_size, float(self.r[self.k_dt]), self._properties,
                              float(self.r[self.k_tol]), self.history)
        except tr.ConvergenceError as e:
            self.log(f"doStep from t = {current_time!r} s (h = {step_size!r} s): {e}; "
                     f"station fluxes {self.suspects()}: retry with a smaller step",
                     Fmi2Status.warning)
            return False
        except np.linalg.LinAlgError as e:
            raise FmuInputError(f"the generalised system is singular ({e}) at coordinates "
                                f"{self.a.tolist()}: caused by input {self.suspects()}") from None
        self._write_outputs(done.a)   # raises (and the step is undone) on a non-physical field
        self.a, self.history = done.a, done.history
        self.i[self.o_iter] = done.iterations
        return True

    def _write_outputs(self, a):
        st, r = self.static, self.r
        t_min, t_max = st.extremes(st.T_ref, a)
        if not t_min.min() > 0.0:
            raise FmuInputError(f"the temperature field has a minimum of {t_min.min()!r} K, "
                                "not a positive absolute temperature (coordinates "
                                f"{a.tolist()}): caused by input {self.suspects()}")
        r[self.o_a] = a
        r[self.o_wall] = tr.field(st.T_ref, st.station_modes, a)
        r[self.o_probe] = tr.field(st.T_ref, st.probe_modes, a)
        r[self.o_min], r[self.o_max] = t_min, t_max
        inside = bool(np.all(st.lower <= a) and np.all(a <= st.upper))   # the common case
        self.b[self.o_flag] = not inside
        r[self.o_excess] = 0.0
        if not inside:
            box = se.box_check(a, st.lower, st.upper)
            r[self.o_excess] = box.scaled_distance
            if not self.warned:
                names = [f"a[{j + 1}]" for j in range(st.n)]
                self.log(f"thermal mode coordinates {box.message(names)} of the property ROM: "
                         "C_r, K_r are held at the nearest trained point (extrapolated, the "
                         "seed found, the solution diverges)", Fmi2Status.warning)
        self.warned = not inside
