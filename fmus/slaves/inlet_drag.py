"""InletDrag FMU: the extra drag of the seed's factor on the vehicle's aerodynamic drag, as a
force to add to the aero FMU's (DESIGN section 5).

A thin FMI shell over :mod:`..physics.inlet_drag`: the aero FMU's force ``F_aero`` (body axes)
and the body's ``alpha`` and ``beta`` in, ``F`` = (factor - 1) D along the velocity's opposite
out, with D the drag of ``F_aero``; connect ``F`` to a load port of the 6-DOF body at the CG
(it carries no moment). The output is algebraic in the inputs (computed when read); no state.
"""
from __future__ import annotations

import numpy as np

from ..physics import inlet_drag as idr
from .base import HsvSlave

F_LIM = 1.0e10  # N: far beyond the aerodynamic force on any flying vehicle


class InletDrag(HsvSlave):
    """The extra drag of a factor on the aerodynamic drag, as a body-axes force."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        real, vec = self.real, self.real_vector
        self.k_factor = real("factor", "parameter", idr.INLET_DRAG_FACTOR, min=0.0, max=10.0,
                             description="Factor on the aerodynamic drag (seed 6.2.3: 1.5 for "
                                         "the IC3X's undescribed scramjet inlet); 1: no extra "
                                         "drag")
        self.k_F = vec("F_aero", 3, "input", 0.0, unit="N", min=-F_LIM, max=F_LIM,
                       description="Aerodynamic force on the vehicle, body axes (the aero "
                                   "FMU's F)")
        self.k_alpha = real("alpha", "input", 0.0, unit="rad", display_unit="deg",
                            min=-np.pi / 2, max=np.pi / 2,
                            description="Angle of attack (the 6-DOF body's alpha)")
        self.k_beta = real("beta", "input", 0.0, unit="rad", display_unit="deg",
                           min=-np.pi / 2, max=np.pi / 2,
                           description="Sideslip angle (the 6-DOF body's beta)")
        inputs = [self.real_names[k] for k in np.r_[self.k_F, self.k_alpha, self.k_beta]]
        self.o_F = vec("F", 3, "output", unit="N", depends_on=inputs,
                       description="Extra drag force (factor - 1) D against the velocity, body "
                                   "axes (to a 6-DOF load port at the CG)")
        self.o_D = real("D_aero", "output", unit="N", depends_on=inputs,
                        description="Drag of F_aero: minus its component along the velocity")
        self.freeze_interface()

    def initialize(self):
        self.refresh_outputs()

    def do_step(self, current_time, step_size):
        return True  # no state: the outputs are algebraic and computed when read

    def refresh_outputs(self):
        r = self.r
        force, a, b = r[self.k_F], float(r[self.k_alpha]), float(r[self.k_beta])
        r[self.o_D] = idr.drag(force, a, b)
        r[self.o_F] = idr.extra_drag(force, a, b, float(r[self.k_factor]))
