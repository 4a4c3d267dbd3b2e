"""Aero FMU: pressure loads on one vehicle component's panel mesh (DESIGN section 5, seed 2.4).

A thin FMI shell over :mod:`..physics.panel_aero`. The component's dataset (panel mesh, control
surfaces with their hinges, heating stations, reference values, elastic mode shapes on the mesh
vertices) is the :class:`..datasets.AeroDataset` in ``resources/data/aero.npz``; the interface is
sized from it when the FMU is built, so every dataset gives its own FMU from this one slave.

Each evaluation deforms the mesh, x = x0 + sum(phi_i eta_i), rotates every control surface about
its hinge line by its deflection (its mode shapes turn with it), recomputes the panel normals and
takes the panel pressures from the chosen method; the surface's normal velocity (body rates about
``x_ref``, mode rates, deflection rates) drives the unsteady piston terms. A sub-body dataset
(one all-movable surface with a ``root_point``) has six more coordinates after its shapes: the
root's rigid motion (translation, rotation about the root point, the dataset's own axes), applied
exactly to the deflected surface; their generalised forces are the loads' resultant force and
moment about the root point in those axes, what a sub-body structure's force-summation interface
force takes (f_r = U^T F). A main body's dataset carrying rigid surfaces (``hinge_shapes``:
the whole flexible cruiser on the fuselage's modes) moves each deflected surface with its
hinge's section instead, the section's translation plus its rotation on the deflected lever
(only the rest of the shape turns with the surface), and its generalised forces are the work
of the loads on that motion (:func:`..physics.panel_kernels_surfaces.carry_surfaces`,
``carried_forces``). All outputs are algebraic in the inputs, so they are computed when read
after the inputs changed, not in ``doStep``.

A set of identical surfaces (``N_COPIES`` > 1, a build-time class attribute: the four IC3X fins
in one FMU) stacks the copies' panels into one mesh, each copy mounted by its own
``mount_roll[c]``, and evaluates them together, vectorised over the copies; its per-copy
variables carry the copy's number (``eta1[i]``, ``Q2[i]``, ``F3``, ``p_e4[s]``; surface ``j`` of
copy ``c`` is ``delta[(c-1) n_surf + j]``), ``F`` and ``M`` are the set's totals. Each copy's
outputs equal those of a one-copy FMU with the same inputs to round-off (the sums are taken in
another order).

The panel loads come from :func:`..physics.panel_kernels.loads`, the deformation by the shapes,
the surfaces' and the root's motions, the per-copy, root and hinge resultants, the generalised
forces and the heating stations' edge conditions from its ``deformation``, ``surface_motion``,
``resultants``, ``modal_forces`` and ``station_conditions``: the compiled kernels where numba is
installed (``HSV_NUMBA=0`` disables them; parallel on all cores, ``HSV_NUMBA_THREADS=n`` at most
n, the same bits for any number), else the numpy reference (:mod:`..physics.panel_aero`,
:mod:`..physics.panel_kernels_surfaces`); the two agree to round-off.
"""
from __future__ import annotations

import numpy as np

from ..datasets import AeroDataset
from ..physics import panel_aero as pa
from ..physics import panel_kernels as pk
from ..physics import panel_kernels_surfaces as ps
from ..physics.atmosphere import M0, R_STAR
from .base import FmuInputError, HsvSlave

R_AIR = R_STAR / M0  # J/(kg K), the 1976 standard's gas constant of air
_ZERO = np.zeros(3)
# Declared limits of the motion inputs (refused at set time): no input may move the surface by
# more than the component's size (a linear mode shape, or a linearised root rotation above
# 1 rad, is meaningless long before) or, from its rate alone, at more than SPEED_MAX (above
# orbital speed: no elastic vibration, actuator or body rotation comes near it)
SPEED_MAX = 1.0e4  # m/s
ROTATION_MAX = 1.0  # rad, a root rotation (the root motion is applied linearised)


def _nice(x: float) -> float:
    """``x`` rounded down to two significant digits: a limit written to the model description
    must not depend on the last bits of computed data (mode shapes), DESIGN section 4. A value
    within 1e-6 below a rounding boundary counts as on it: analytically round values come out
    of the FE data a little below (the flutter panel's 50000 as 49999.99736), and machines
    differ in the data by up to 6e-9, far less than that band."""
    if not np.isfinite(x) or x <= 0:
        return float(x)
    e = int(np.floor(np.log10(x * (1 + 1e-6)))) - 1
    return float(f"{int(np.floor(x / 10.0 ** e * (1 + 1e-6)))}e{e}")


class AeroSurface(HsvSlave):
    """Aerodynamic loads, generalised forces and heating-station edge conditions."""

    N_COPIES = 1  # identical copies of the component in one instance (set per FMU at build)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        st = self.static
        data = self.load_dataset(AeroDataset)  # validated: the shapes agree with the mesh
        st.name = data.name
        st.x0 = data.vertices
        st.tri0 = data.triangles
        st.modes0 = data.modes
        st.surface_names = [str(s) for s in data.surface_names]
        st.surface_vertices = data.surface_vertex_lists()
        st.hinges = (data.hinge_points, data.hinge_axes)
        st.mirror_hinges = (data.mirror_hinge_points, data.mirror_hinge_axes)
        st.stations = data.station_triangle_lists()
        st.station_names = [str(s) for s in data.station_names]
        st.ref = (data.s_ref, data.c_ref, data.b_ref)
        st.root_point0 = data.root_point
        st.hinge_shapes0 = data.hinge_shapes  # (modes, surfaces, 6) or None
        st.n_el = len(st.modes0)
        st.n_root = 0 if st.root_point0 is None else 6
        n_modes, n_surf, n_st = st.n_el + st.n_root, len(st.surface_names), len(st.stations)
        st.n_copies = n_cp = int(type(self).N_COPIES)
        # per-copy names: unchanged for one copy, numbered (eta1, F2, ...) in a set
        tag = [""] if n_cp == 1 else [str(c + 1) for c in range(n_cp)]
        of = [""] if n_cp == 1 else [f" (copy {c + 1})" for c in range(n_cp)]
        surf = [(c, k, f"{st.surface_names[k]}{of[c]}") for c in range(n_cp) for k in range(n_surf)]

        real, vec = self.real, self.real_vector
        # --- parameters
        self.k_method = self.integer("method", "parameter", pa.SHOCK_EXPANSION, min=0, max=2,
                                     description="Pressure model: 0 modified Newtonian, "
                                                 "1 shock-expansion with the unsteady piston "
                                                 "correction, 2 third-order piston theory")
        self.k_gamma = real("gamma", "parameter", 1.4, min=1.01, max=1.67,
                            description="Ratio of specific heats of the air")
        self.k_ref = vec("x_ref", 3, "parameter", data.ref_point, unit="m",
                         description="Moment reference point and centre of the body rates, body "
                                     "axes (x forward from the nose, y right, z down)")
        roll = dict(unit="rad", display_unit="deg",
                    description="Rotation of the component about the body x axis (the same fin "
                                "dataset serves every fin of a cruciform tail)")
        self.k_roll = (np.array([real("mount_roll", "parameter", 0.0, **roll)]) if n_cp == 1
                       else vec("mount_roll", n_cp, "parameter", 0.0, **roll))
        self.k_mirror = self.boolean("mirror_y", "parameter", False,
                                     description="Mirror the component in the x-z plane (the "
                                                 "right-hand surface from the left-hand dataset)")
        # --- inputs
        self.k_mach = real("Mach", "input", 6.0, min=1.0, max=50.0,
                           description="Freestream Mach number (supersonic: every method here "
                                       "needs M >= 1)")
        self.k_p = real("p_inf", "input", 3000.0, unit="Pa", min=0.0,
                        description="Freestream static pressure")
        self.k_T = real("T_inf", "input", 220.0, unit="K", min=1.0,
                        description="Freestream static temperature")
        self.k_rho = real("rho_inf", "input", 0.05, unit="kg/m3", min=0.0,
                          description="Freestream density (for the coefficients' dynamic "
                                      "pressure)")
        self.k_alpha = real("alpha", "input", 0.0, unit="rad", display_unit="deg",
                            min=-np.pi / 2, max=np.pi / 2, description="Angle of attack")
        self.k_beta = real("beta", "input", 0.0, unit="rad", display_unit="deg",
                           min=-np.pi / 2, max=np.pi / 2, description="Sideslip angle")
        size = float(np.linalg.norm(np.ptp(st.x0, axis=0)))  # bounding-box diagonal, m
        w_max = _nice(SPEED_MAX / size)
        self.k_omega = vec("omega_b", 3, "input", 0.0, unit="rad/s", display_unit="deg/s",
                           min=-w_max, max=w_max,
                           description=f"Body rates p, q, r (body axes), about x_ref (limit: "
                                       f"{SPEED_MAX:g} m/s over the component's size "
                                       f"{size:.3g} m)")
        lim = data.deflection_limit
        self.k_delta = np.array([real(f"delta[{j + 1}]", "input", 0.0, unit="rad",
                                      display_unit="deg", min=-lim[k], max=lim[k],
                                      description=f"Deflection of {what} about its hinge line "
                                                  "(right-handed)")
                                 for j, (c, k, what) in enumerate(surf)], dtype=np.intp)
        arms = [float(np.max(np.linalg.norm(np.cross(
            st.x0[idx] - st.hinges[0][k], st.hinges[1][k] / np.linalg.norm(st.hinges[1][k])),
            axis=1))) if len(idx) else size for k, idx in enumerate(st.surface_vertices)]
        dd_max = [_nice(SPEED_MAX / max(a, 1e-3 * size)) for a in arms]
        self.k_ddot = np.array([real(
            f"delta_dot[{j + 1}]", "input", 0.0, unit="rad/s", display_unit="deg/s",
            min=-dd_max[k], max=dd_max[k],
            description=f"Deflection rate of {what} (limit: a surface speed of "
                        f"{SPEED_MAX:g} m/s at its farthest point, {arms[k]:.3g} m from the "
                        "hinge line)") for j, (c, k, what) in enumerate(surf)], dtype=np.intp)
        names = [str(n) for n in (data.mode_names if data.mode_names is not None else
                                  [f"elastic mode {i + 1} (mass-normalised)"
                                   for i in range(st.n_el)])]
        names += [f"root {q} {a} (rigid motion about the root point, the sub-body's own axes: "
                  f"its {v}[{i}]; Q = the loads' resultant {w})"
                  for q, v, w in [("translation", "u_r", "force"),
                                  ("rotation", "theta_r", "moment about the root point")]
                  for i, a in enumerate("xyz", start=1)][:st.n_root]
        # per shape: largest vertex displacement per unit amplitude (m per unit), the root
        # translations 1 m/m; a root rotation's limit is ROTATION_MAX, its rate's SPEED_MAX/size
        reach = [float(np.max(np.linalg.norm(st.modes0[i], axis=1))) for i in range(st.n_el)]
        reach += [1.0, 1.0, 1.0, size, size, size][:st.n_root]
        eta_max = [_nice(size / max(reach[i], 1e-12)) for i in range(st.n_el)]
        eta_max += [_nice(size)] * 3 + [ROTATION_MAX] * 3 if st.n_root else []
        rate_max = [_nice(SPEED_MAX / max(reach[i], 1e-12)) for i in range(n_modes)]
        lim_text = [f"a displacement of the component's size, {size:.3g} m"] * (st.n_el + 3)
        lim_text = (lim_text[:n_modes - st.n_root + min(st.n_root, 3)]
                    + [f"{ROTATION_MAX:g} rad, the root rotation is applied linearised"]
                    * (st.n_root - 3 if st.n_root else 0))
        self.k_eta = np.array([[real(
            f"eta{tag[c]}[{i + 1}]", "input", 0.0, min=-eta_max[i], max=eta_max[i],
            description=f"Amplitude of shape {i + 1}{of[c]}: {names[i]} (limit: {lim_text[i]})")
            for i in range(n_modes)] for c in range(n_cp)], dtype=np.intp).reshape(-1)
        self.k_etadot = np.array([[real(
            f"eta_dot{tag[c]}[{i + 1}]", "input", 0.0, min=-rate_max[i], max=rate_max[i],
            description=f"Rate of shape {i + 1}{of[c]} (limit: a surface speed of "
                        f"{SPEED_MAX:g} m/s)")
            for i in range(n_modes)] for c in range(n_cp)], dtype=np.intp).reshape(-1)
        inputs = [self.real_names[k] for k in np.r_[
            self.k_mach, self.k_p, self.k_T, self.k_rho, self.k_alpha, self.k_beta,
            self.k_omega, self.k_delta, self.k_ddot, self.k_eta, self.k_etadot]]
        out = dict(depends_on=inputs)
        # --- outputs
        whole = "the component" if n_cp == 1 else f"the {n_cp} copies together"
        self.o_F = vec("F", 3, "output", unit="N", **out,
                       description=f"Aerodynamic force on {whole}, body axes")
        self.o_M = vec("M", 3, "output", unit="N.m", **out,
                       description="Aerodynamic moment" + ("" if n_cp == 1 else f" on {whole}")
                                   + " about x_ref, body axes")
        if n_cp > 1:
            self.o_Fc = np.array([vec(f"F{tag[c]}", 3, "output", unit="N", **out,
                                      description=f"Aerodynamic force on copy {c + 1}, body "
                                                  "axes") for c in range(n_cp)])
            self.o_Mc = np.array([vec(f"M{tag[c]}", 3, "output", unit="N.m", **out,
                                      description=f"Aerodynamic moment on copy {c + 1} about "
                                                  "x_ref, body axes") for c in range(n_cp)])
        self.o_Q = np.array([self.real_array(f"Q{tag[c]}", n_modes, "output", **out,
                                             description=lambda i, c=c: (
            f"Generalised aerodynamic force on shape {i + 1}{of[c]} (Phi^T F)"))
            for c in range(n_cp)]).reshape(n_cp, n_modes)
        self.o_H = np.array([real(f"hinge_moment[{j + 1}]", "output", unit="N.m", **out,
                                  description=f"Aerodynamic moment of {what} about its hinge "
                                              "line")
                             for j, (c, k, what) in enumerate(surf)], dtype=np.intp)
        self.o_coef = {c: real(c, "output", **out, description=d) for c, d in [
            ("CL", "Lift coefficient (wind axes, reference area s_ref)"),
            ("CD", "Drag coefficient (wind axes)"),
            ("CY", "Side-force coefficient (wind axes)"),
            ("Cl", "Rolling-moment coefficient about x_ref (reference span)"),
            ("Cm", "Pitching-moment coefficient about x_ref (reference length)"),
            ("Cn", "Yawing-moment coefficient about x_ref (reference span)")]}
        self.o_station = np.array([[
            [real(f"{q}{tag[c]}[{s + 1}]", "output", unit=u, **out,
                  description=f"{what} at heating station {st.station_names[s]}{of[c]}")
             for s in range(n_st)]
            for q, u, what in [("p_e", "Pa", "Edge pressure"), ("T_e", "K", "Edge temperature"),
                               ("M_e", "1", "Edge Mach number"),
                               ("V_e", "m/s", "Edge velocity")]] for c in range(n_cp)],
            dtype=np.intp).reshape(n_cp, 4, n_st)
        self.freeze_interface()

    # ---------------------------------------------------------------- geometry
    def _prepare(self):
        """Mount the dataset (mirror in y, then roll about x) into ``self.static``, one mounted
        copy per ``mount_roll`` (leading axis of the arrays: the copy)."""
        st = self.static
        rolls, mirror = tuple(float(v) for v in self.r[self.k_roll]), bool(self.b[self.k_mirror])
        if getattr(st, "prepared_for", None) == (rolls, mirror):
            return
        c, s = np.cos(rolls), np.sin(rolls)
        z, o = np.zeros_like(c), np.ones_like(c)
        roll_m = np.moveaxis(np.array([[o, z, z], [z, c, -s], [z, s, c]]), -1, 0)  # (N, 3, 3)
        mount = roll_m @ np.diag([1.0, -1.0 if mirror else 1.0, 1.0])
        st.x = st.x0 @ np.swapaxes(mount, 1, 2)                        # (N, V, 3)
        st.modes = np.einsum("mvj,nij->nmvi", st.modes0, mount)         # (N, modes, V, 3)
        st.mount, st.mount_det = mount, -1.0 if mirror else 1.0  # axial vectors: det * mount
        if st.n_root:
            st.root_p = mount @ st.root_point0                          # (N, 3)
        st.tri = st.tri0[:, [0, 2, 1]] if mirror else st.tri0  # a mirror turns normals inward
        n_v, n_t = len(st.x0), len(st.tri)
        # the copies' panels stacked into one mesh
        st.tri_all = (st.tri[None] + n_v * np.arange(st.n_copies)[:, None, None]).reshape(-1, 3)
        points, axes = st.mirror_hinges if mirror else st.hinges  # right-hand hinges as built
        st.hinge_p = points @ np.swapaxes(roll_m, 1, 2)                 # (N, surfaces, 3)
        st.hinge_a = axes @ np.swapaxes(roll_m, 1, 2)
        st.sets = ps.surface_sets(st.surface_vertices, st.tri, n_v)
        # every copy's stations over the stacked panels: one sparse product for all copies
        st.indicator = pa.station_indicator([p + c * n_t for c in range(st.n_copies)
                                             for p in st.stations], st.n_copies * n_t)
        n_modes, t = st.modes.shape[1], st.tri
        # deformation of copy c = modes_flat[c] @ eta_c
        st.modes_flat = np.ascontiguousarray(  # contiguous: a strided operand costs matmul BLAS
            np.swapaxes(st.modes.reshape(st.n_copies, n_modes, 3 * n_v), 1, 2))
        st.modes_t = pk.modes_by_mode(st.modes_flat)  # the compiled deformation's layout
        # mode shapes at the panel centroids, flattened: Q_c = phi_c[c] @ panel forces of copy c
        st.phi_c = ((st.modes[:, :, t[:, 0]] + st.modes[:, :, t[:, 1]] + st.modes[:, :, t[:, 2]])
                    / 3.0).reshape(st.n_copies, n_modes, 3 * n_t)
        if st.hinge_shapes0 is not None:  # surfaces carried rigidly by the main body's shapes
            hs = st.hinge_shapes0.reshape(st.n_el, -1, 2, 3)           # translation, rotation
            hs = np.einsum("msqj,nij->nmsqi", hs, mount)
            hs[:, :, :, 1] *= st.mount_det                             # rotations: axial vectors
            st.hinge_shapes = np.ascontiguousarray(hs.reshape(st.n_copies, st.n_el, -1, 6))
            c0 = (st.x[:, t[:, 0]] + st.x[:, t[:, 1]] + st.x[:, t[:, 2]]) / 3.0
            st.carry_levers = ([st.x[:, v] - st.hinge_p[:, k, None]
                                for k, v in enumerate(st.sets.verts)],
                               [c0[:, p] - st.hinge_p[:, k, None]
                                for k, p in enumerate(st.sets.panels)])
        st.prepared_for = (rolls, mirror)

    def state_restored(self):
        if getattr(self, "initialized", False):
            self._prepare()

    # ---------------------------------------------------------------- FMI
    def initialize(self):
        if int(self.i[self.k_method]) not in pa.METHODS:
            raise FmuInputError(f"method = {int(self.i[self.k_method])} is not one of "
                                f"{sorted(pa.METHODS)}")
        self._prepare()
        self.refresh_outputs()

    def do_step(self, current_time, step_size):
        return True  # no state: the outputs are algebraic and computed when read

    def refresh_outputs(self):
        if not self.initialized and not hasattr(self.static, "x"):
            return
        st, r = self.static, self.r
        n_cp, n_el, n_surf = st.n_copies, st.n_el, len(st.surface_vertices)
        ref = r[self.k_ref]
        eta = r[self.k_eta].reshape(n_cp, -1)
        etadot = r[self.k_etadot].reshape(n_cp, -1)
        delta = r[self.k_delta].reshape(n_cp, n_surf)
        ddot = r[self.k_ddot].reshape(n_cp, n_surf)
        if n_el:  # x = x0 + Phi eta; vel: the deformation's rate (new arrays: no copy of x0)
            x, vel = pk.deformation(st.x, st.modes_flat, eta[:, :n_el], etadot[:, :n_el],
                                    modes_t=st.modes_t)
        else:
            x, vel = st.x.copy(), np.zeros_like(st.x)
        carried = st.hinge_shapes0 is not None and n_surf and (np.any(delta) or np.any(ddot))
        if carried:  # a main body's shapes move its deflected surfaces with the hinges' sections
            r_t = ps.turn_back(st.hinge_a, delta)
            ps.carry_surfaces(x, vel, st.sets, st.carry_levers[0], r_t, delta,
                              ps.carried_motion(st.hinge_shapes, eta[:, :n_el]),
                              ps.carried_motion(st.hinge_shapes, etadot[:, :n_el]),
                              ddot, st.hinge_a)
        # the surfaces' deflections (the shapes turn with their surface), the root's rigid motion
        # (exactly a rigid motion of the deflected surface), the rates of body and deflections
        root = ps.RootMotion(st.mount, st.mount_det, st.root_p, eta[:, n_el:n_el + 6],
                             etadot[:, n_el:n_el + 6]) if st.n_root else None
        pk.surface_motion(x, vel, st.sets, st.hinge_p, st.hinge_a, delta, ddot, root,
                          r[self.k_omega], ref)
        mach, p_inf, T_inf = float(r[self.k_mach]), float(r[self.k_p]), float(r[self.k_T])
        gamma = float(r[self.k_gamma])
        alpha, beta = float(r[self.k_alpha]), float(r[self.k_beta])
        a_inf = np.sqrt(gamma * R_AIR * T_inf)
        lo = pk.loads(x.reshape(-1, 3), st.tri_all, mach=mach, p_inf=p_inf, alpha=alpha,
                      beta=beta, method=int(self.i[self.k_method]),
                      vertex_velocity=vel.reshape(-1, 3), a_inf=a_inf, ref_point=ref,
                      gamma=gamma)
        r[self.o_F], r[self.o_M] = lo.force, lo.moment
        f = lo.panel_forces.reshape(n_cp, -1, 3)
        centroids = lo.geometry.centroids.reshape(f.shape)
        if n_cp > 1 or n_surf or st.n_root:  # per copy, about the root and the hinge lines
            res = pk.resultants(f, centroids, st.sets, st.hinge_p, st.hinge_a, delta,
                                st.root_p if st.n_root else None, ref)
            force, turned_back = (lo.force[None] if n_cp == 1 else res.force), res.turned_back
            r[self.o_H] = res.hinge.reshape(-1)
        else:  # the body: no surface, no root, one copy
            force, turned_back = lo.force[None], f
        if n_cp > 1:
            r[self.o_Fc] = res.force
            r[self.o_Mc] = res.moment
        if n_el:  # on the shapes turned with their surfaces: the loads turned back instead
            q = pk.modal_forces(st.phi_c, turned_back)
            if carried:  # the work of the loads on the surfaces carried by the hinges' sections
                q += ps.carried_forces(turned_back, st.sets, st.carry_levers[1], r_t, delta,
                                       st.hinge_shapes)
            r[self.o_Q[:, :n_el]] = q
        if st.n_root:  # the rigid motions' generalised forces: resultant about the root point
            A_T, det = np.swapaxes(st.mount, 1, 2), st.mount_det
            m_root = res.root_moment[..., None]
            r[self.o_Q[:, n_el:]] = np.concatenate(
                ((A_T @ force[..., None])[..., 0], det * (A_T @ m_root)[..., 0]), axis=1)
        # the coefficients' dynamic pressure from the density input, 0.5 rho V^2 (equal to
        # 0.5 gamma p M^2 when the inputs are a consistent perfect-gas state)
        qbar = 0.5 * float(r[self.k_rho]) * (mach * a_inf) ** 2
        if qbar > 0:
            coef = pa.coefficients(lo.force, lo.moment, alpha, beta, qbar, *st.ref)
            for name, k in self.o_coef.items():
                r[k] = coef[name]
        if len(st.stations):
            edge = pk.station_conditions(st.indicator, lo.geometry.areas, lo.p_ratio, lo.T_ratio,
                                         lo.mach, lo.regime, p_inf, T_inf, R_AIR, gamma)
            r[self.o_station] = np.swapaxes(edge.reshape(n_cp, -1, 4), 1, 2)
