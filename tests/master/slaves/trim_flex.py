"""Test slaves of the flexible trim: an elastic lifting surface split as the partitioned IC3X's
fins are, into its aero (algebraic) and its structure (a state that hands its load on only
after a step), so that the surface's lift reaches the 6-DOF body through the structure.

``SurfaceAero``: the generalised force on the surface's one elastic mode (its twist, which adds
to the angle of attack), ``Q = qbar S CLa (alpha + eta)``: feedthrough.

``SpringSurface``: the mode ``m eta'' + c eta' + k eta = Q``, integrated exactly over a step with
Q held (the step's end value: the FMU is built with input timing END); the force on the body at
the root is the spring's and damper's, ``F_root = (0, 0, -(k eta + c eta'))`` (lift up, body z
down). In Initialization Mode the structure has not moved yet: ``F_root = 0``, as the IC3X fin
structures' root loads. With ``static_start`` (default) the first step starts from the static
deflection ``eta = Q / k`` at rest (seed 4.1); coupled with ``SurfaceAero`` in an iterated
group the converged static deflection is ``eta = qbar S CLa alpha / (k - qbar S CLa)``, and the
root force is then ``k eta``.
"""
from __future__ import annotations

import numpy as np
from scipy.linalg import expm

from .base import HsvSlave


class SurfaceAero(HsvSlave):
    """Generalised aerodynamic force on the surface's twist mode (algebraic, no state)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        real = self.real
        self.k_S = real("S", "parameter", 0.2, unit="1", description="Surface area, m^2")
        self.k_CLa = real("CLa", "parameter", 3.0, unit="1",
                          description="Lift slope of the surface per radian of incidence")
        self.k_alpha = real("alpha", "input", 0.0, unit="rad", description="Angle of attack")
        self.k_qbar = real("qbar", "input", 0.0, unit="Pa", description="Dynamic pressure")
        self.k_eta = real("eta", "input", 0.0, unit="rad",
                          description="Elastic twist of the surface (its mode amplitude)")
        self.k_Q = real("Q", "output", unit="N", depends_on=["alpha", "qbar", "eta"],
                        description="Generalised force on the twist mode (the surface's lift)")
        self.freeze_interface()

    def initialize(self):
        self.refresh_outputs()

    def refresh_outputs(self):
        S, CLa, a, q, eta = self.r[[self.k_S, self.k_CLa, self.k_alpha, self.k_qbar, self.k_eta]]
        self.r[self.k_Q] = q * S * CLa * (a + eta)

    def do_step(self, current_time, step_size):
        self.refresh_outputs()
        return True


class SpringSurface(HsvSlave):
    """The surface's twist mode on a spring, its root force on the body after each step."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        real = self.real
        self.k_m = real("m", "parameter", 1.0, unit="1", min=1e-9,
                        description="Generalised mass of the mode, kg m^2")
        self.k_k = real("k", "parameter", 5.0e4, unit="1", min=1e-9,
                        description="Generalised stiffness of the mode, N/rad")
        self.k_c = real("c", "parameter", 10.0, unit="1",
                        description="Generalised damping of the mode, N s/rad")
        self.k_static = self.boolean("static_start", "parameter", True,
                                     description="Start from the static deflection Q / k under "
                                                 "the load of the first step, at rest")
        self.k_Q = real("Q", "input", 0.0, unit="N", description="Generalised force on the mode")
        self.k_eta = real("eta", "output", unit="rad", description="Mode amplitude (twist)")
        self.k_etadot = real("eta_dot", "output", unit="rad/s", description="Mode rate")
        self.k_F = self.real_vector("F_root", 3, "output", unit="N",
                                    description="Force of the surface on the body at its root, "
                                                "body axes")
        self.z = np.zeros(2)
        self.started = False
        self.freeze_interface()

    def initialize(self):
        self.z = np.zeros(2)
        self.started = False
        self._publish(root_force=False)

    def _publish(self, root_force: bool = True):
        k, c = self.r[[self.k_k, self.k_c]]
        self.r[self.k_eta], self.r[self.k_etadot] = self.z
        force = k * self.z[0] + c * self.z[1] if root_force else 0.0
        self.r[self.k_F] = np.array([0.0, 0.0, -force])

    def _exact_step(self, h: float, m: float, k: float, c: float) -> np.ndarray:
        """exp(M h) of z' = A z + B Q with Q held (augmented), cached per step and parameters."""
        cache = self.static.__dict__.setdefault("steps", {})
        E = cache.get((h, m, k, c))
        if E is None:
            M = np.zeros((3, 3))
            M[:2, :2] = [[0.0, 1.0], [-k / m, -c / m]]
            M[1, 2] = 1.0 / m
            E = cache[(h, m, k, c)] = expm(M * h)
        return E

    def do_step(self, current_time, step_size):
        m, k, c, Q = self.r[[self.k_m, self.k_k, self.k_c, self.k_Q]]
        if not self.started:
            self.started = True
            if self.b[self.k_static]:
                self.z = np.array([Q / k, 0.0])
        E = self._exact_step(float(step_size), float(m), float(k), float(c))
        self.z = E[:2, :2] @ self.z + E[:2, 2] * Q
        self._publish()
        return True
