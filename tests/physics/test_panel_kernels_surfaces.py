"""The compiled work around the panel loads (control-surface and root motions, per-copy
resultants, hinge moments: fmus/physics/panel_kernels_surfaces.py and its numba twins) against
the numpy reference, on random sets of copies and on the aero FMUs through FMI.

Both paths evaluate the same formulas (Rodrigues' matrix, cross products, sums), the kernel
per vertex and panel instead of as array operations, so they agree to round-off: moved
vertices and velocities to 1e-13 of their size, sums to 1e-12 of the sum of the magnitudes of
what they add (a resultant can cancel, so its own size is no scale).
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from hsv_cosim.builders.ic3x_flight import IC3X_CG
from hsv_cosim.builders.systems import FIN_ROLL
from hsv_cosim.fmus.physics import panel_aero as pa
from hsv_cosim.fmus.physics import panel_kernels as pk
from hsv_cosim.fmus.physics import panel_kernels_surfaces as ps
from tests.fmi_host import Instance

pytest.importorskip("numba")

N_CP, N_V = 3, 60


def _case(rng, with_root: bool):
    """N_CP copies of a random 60-vertex component with two surfaces (one a part, one the
    whole component, overlapping: applied in order), moving and deflected."""
    x = rng.normal(size=(N_CP, N_V, 3))
    tri = np.array([rng.choice(N_V, 3, replace=False) for _ in range(90)])
    sets = ps.surface_sets([np.arange(0, N_V, 2), np.arange(N_V)], tri, N_V)
    axes = rng.normal(size=(N_CP, 2, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    root = None
    if with_root:
        mount = np.array([pa.rotation_matrix(a, t) for a, t in zip(
            rng.normal(size=(N_CP, 3)) / np.sqrt(3), rng.uniform(-3, 3, N_CP))])
        root = ps.RootMotion(mount, -1.0, rng.normal(size=(N_CP, 3)),
                             0.01 * rng.normal(size=(N_CP, 6)), rng.normal(size=(N_CP, 6)))
    return dict(x=x, vel=rng.normal(size=x.shape), tri=tri, sets=sets,
                hinge_p=rng.normal(size=(N_CP, 2, 3)), hinge_a=axes,
                delta=rng.uniform(-0.3, 0.3, (N_CP, 2)), delta_dot=rng.normal(size=(N_CP, 2)),
                root=root, omega=rng.normal(size=3), ref=rng.normal(size=3))


@pytest.mark.parametrize("with_root", [False, True], ids=["surfaces", "surfaces-and-root"])
def test_compiled_surface_motion_equals_numpy(with_root):
    c = _case(np.random.default_rng(7), with_root)
    out = {}
    for compiled in (False, True):
        x, vel = c["x"].copy(), c["vel"].copy()
        pk.surface_motion(x, vel, c["sets"], c["hinge_p"], c["hinge_a"], c["delta"],
                          c["delta_dot"], c["root"], c["omega"], c["ref"], compiled=compiled)
        out[compiled] = x, vel
    (xa, va), (xb, vb) = out[False], out[True]
    assert np.abs(xa - c["x"]).max() > 0.1 and np.abs(va - c["vel"]).max() > 0.1  # moved
    np.testing.assert_allclose(xb, xa, rtol=0, atol=1e-13 * np.abs(xa).max())
    np.testing.assert_allclose(vb, va, rtol=0, atol=1e-13 * np.abs(va).max())


@pytest.mark.parametrize("with_root", [False, True], ids=["surfaces", "surfaces-and-root"])
def test_compiled_resultants_equal_numpy(with_root):
    rng = np.random.default_rng(11)
    c = _case(rng, with_root)
    n_t = len(c["tri"])
    f, centroids = rng.normal(size=(N_CP, n_t, 3)), rng.normal(size=(N_CP, n_t, 3))
    point = c["root"].point if with_root else None
    args = (f, centroids, c["sets"], c["hinge_p"], c["hinge_a"], c["delta"], point, c["ref"])
    a, b = (pk.resultants(*args, compiled=flag) for flag in (False, True))
    scale = np.abs(f).sum(axis=1).max()
    arm = 2 * np.abs(centroids).max() + np.abs(c["hinge_p"]).max() + np.abs(c["ref"]).max()
    np.testing.assert_allclose(b.force, a.force, rtol=0, atol=1e-12 * scale)
    for q in ("moment", "root_moment", "hinge"):
        np.testing.assert_allclose(getattr(b, q), getattr(a, q), rtol=0,
                                   atol=1e-12 * scale * arm, err_msg=q)
    np.testing.assert_allclose(b.turned_back, a.turned_back, rtol=0, atol=1e-13 * scale)
    assert not with_root or np.abs(a.root_moment).max() > 1.0
    assert np.abs(a.turned_back - f).max() > 0.01  # the surfaces' panels were turned back


def _carried_case(rng):
    """One copy of a random component with two surfaces carried by three main-body shapes
    (each surface its own shell, as on a vehicle mesh: no panel has vertices on and off it):
    on the surfaces each shape is its hinge section's rigid motion u + theta x l plus a
    residual d (the beam's curvature), elsewhere random."""
    c = _case(rng, False)
    blocks = [np.arange(0, 20), np.arange(20, 35), np.arange(35, N_V)]
    tri = np.array([rng.choice(b, 3, replace=False) for b in blocks for _ in range(30)])
    sets = ps.surface_sets(blocks[:2], tri, N_V)
    x0 = c["x"][:1]
    hp, ha = c["hinge_p"][:1], c["hinge_a"][:1]
    hinge_shapes = rng.normal(size=(1, 3, 2, 6))
    modes = rng.normal(size=(3, N_V, 3))
    residual = 0.01 * rng.normal(size=(3, N_V, 3))
    for k, idx in enumerate(sets.verts):
        lever = x0[0, idx] - hp[0, k]
        u, th = hinge_shapes[0, :, k, None, 0:3], hinge_shapes[0, :, k, None, 3:6]
        modes[:, idx] = u + np.cross(th, lever) + residual[:, idx]
    levers = [x0[:, v] - hp[:, k, None] for k, v in enumerate(sets.verts)]
    return x0, modes, residual, sets, hp, ha, hinge_shapes, levers, tri


def _carried_vertices(x0, modes, sets, hp, ha, delta, hinge_shapes, levers, eta):
    """The deformed, deflected vertices (no rates) as the aero slave makes them."""
    x = x0 + np.einsum("mvi,m->vi", modes, eta[0])[None]
    vel = np.zeros_like(x)
    ps.carry_surfaces(x, vel, sets, levers, ps.turn_back(ha, delta), delta,
                      ps.carried_motion(hinge_shapes, eta),
                      ps.carried_motion(hinge_shapes, 0 * eta), np.zeros_like(delta), ha)
    ps.surface_motion(x, vel, sets, hp, ha, delta, np.zeros_like(delta), None, np.zeros(3),
                      np.zeros(3))
    return x


def test_carried_surface_moves_with_its_hinge_section():
    """A deflected surface on a main body's shape: x = h + u + R l + theta x (R l) + R d (the
    section's translation, its rotation on the deflected lever, the residual turned with the
    surface) to 1e-13 of the lever; at zero deflection carry_surfaces changes no bit."""
    x0, modes, residual, sets, hp, ha, hs, levers, _ = _carried_case(np.random.default_rng(3))
    eta = np.array([[0.02, -0.01, 0.015]])
    delta = np.array([[0.3, -0.2]])
    x = _carried_vertices(x0, modes, sets, hp, ha, delta, hs, levers, eta)
    sec = ps.carried_motion(hs, eta)[0]
    for k, idx in enumerate(sets.verts):
        r = pa.rotation_matrix(ha[0, k], delta[0, k])
        rl = levers[k][0] @ r.T
        d = np.einsum("mvi,m->vi", residual[:, idx], eta[0]) @ r.T
        want = hp[0, k] + sec[k, 0:3] + rl + np.cross(sec[k, 3:6], rl) + d
        np.testing.assert_allclose(x[0, idx], want, rtol=0, atol=1e-13 * np.abs(rl).max())
    before = x0 + np.einsum("mvi,m->vi", modes, eta[0])[None]
    x, vel = before.copy(), np.ones_like(before)
    zero = np.zeros((1, 2))
    ps.carry_surfaces(x, vel, sets, levers, ps.turn_back(ha, zero), zero,
                      ps.carried_motion(hs, eta), ps.carried_motion(hs, eta), zero, ha)
    assert np.array_equal(x, before) and np.array_equal(vel, np.ones_like(before))


def _carried_state(case, eta, eta_dot, delta, delta_dot):
    """Vertices and rates of the carried surfaces at (eta, delta) moving at (eta_dot,
    delta_dot), as the aero slave makes them."""
    x0, modes, _, sets, hp, ha, hs, levers, _ = case
    x = x0 + np.einsum("mvi,m->vi", modes, eta[0])[None]
    vel = np.einsum("mvi,m->vi", modes, eta_dot[0])[None].copy()
    ps.carry_surfaces(x, vel, sets, levers, ps.turn_back(ha, delta), delta,
                      ps.carried_motion(hs, eta), ps.carried_motion(hs, eta_dot), delta_dot, ha)
    ps.surface_motion(x, vel, sets, hp, ha, delta, delta_dot, None, np.zeros(3), np.zeros(3))
    return x, vel


@pytest.mark.parametrize("delta0", [(0.3, -0.2), (0.0, 0.0)])
def test_carried_surface_rates_are_the_time_derivative(delta0):
    """The vertex rates of carried surfaces, with the shapes and the deflections both moving,
    equal the central time difference of the vertices (step 1e-6 s: truncation ~1e-12 of
    the rates, round-off ~1e-10 of them), also at zero deflection with a nonzero rate (there
    the turn's rate must not spin the hinge section's own motion: without the correction the
    error is 0.19 of the largest rate on this case)."""
    case = _carried_case(np.random.default_rng(3))
    sets = case[3]
    eta, eta_dot = np.array([[0.02, -0.01, 0.015]]), np.array([[0.4, 0.3, -0.5]])
    delta, delta_dot = np.array([delta0]), np.array([[1.0, 0.5]])
    h = 1e-6

    def at(t):
        return _carried_state(case, eta + t * eta_dot, eta_dot, delta + t * delta_dot,
                              delta_dot)[0]
    fd = (at(h) - at(-h)) / (2 * h)
    vel = _carried_state(case, eta, eta_dot, delta, delta_dot)[1]
    for idx in sets.verts:
        scale = np.abs(fd[0, idx]).max()
        np.testing.assert_allclose(vel[0, idx], fd[0, idx], rtol=0, atol=1e-8 * scale)


def test_carried_forces_are_the_work_conjugate():
    """Q_j = sum over the panels of f . (the centroid's displacement per unit eta_j): the
    kinematics are linear in eta, so the difference of the centroids at eta = e_j and 0 is
    that displacement exactly; Phi^T (R^T f) plus carried_forces equals it to 1e-12 of the sum
    of the magnitudes it adds (and differs from Phi^T (R^T f) alone by far more)."""
    rng = np.random.default_rng(4)
    x0, modes, _, sets, hp, ha, hs, _, tri = _carried_case(rng)
    delta = np.array([[0.25, -0.35]])
    c0 = (x0[:, tri[:, 0]] + x0[:, tri[:, 1]] + x0[:, tri[:, 2]]) / 3.0
    vlev = [x0[:, v] - hp[:, k, None] for k, v in enumerate(sets.verts)]
    clev = [c0[:, p] - hp[:, k, None] for k, p in enumerate(sets.panels)]
    f = rng.normal(size=(1, len(tri), 3))

    def centroids(eta):
        x = _carried_vertices(x0, modes, sets, hp, ha, delta, hs, vlev, eta)[0]
        return (x[tri[:, 0]] + x[tri[:, 1]] + x[tri[:, 2]]) / 3.0
    base = centroids(np.zeros((1, 3)))
    want = np.array([np.sum(f[0] * (centroids(np.eye(3)[j][None]) - base)) for j in range(3)])
    res = ps.resultants(f, c0, sets, hp, ha, delta, None, np.zeros(3))
    phi_c = ((modes[:, tri[:, 0]] + modes[:, tri[:, 1]] + modes[:, tri[:, 2]]) / 3.0
             ).reshape(1, 3, -1)
    turned = ps.modal_forces(phi_c, res.turned_back)
    got = turned + ps.carried_forces(res.turned_back, sets, clev, ps.turn_back(ha, delta),
                                     delta, hs)
    scale = np.abs(f).sum() * (np.abs(modes).max() + np.abs(hs).max() * np.abs(c0).max())
    np.testing.assert_allclose(got[0], want, rtol=0, atol=1e-12 * scale)
    assert np.abs(turned[0] - want).max() > 1e-3 * scale


FLIGHT = {"Mach": 6.0, "p_inf": 3168.0, "T_inf": 218.9, "rho_inf": 0.0504, "alpha": 0.05,
          "beta": 0.01, "omega_b[1]": 0.2, "omega_b[2]": 0.05, "omega_b[3]": -0.03}


@pytest.mark.parametrize("name", ["AeroIc3xFinSet", "AeroIc3xFin", "AeroIc3xBody",
                                  "AeroCruiserVehicleFlexible"])
def test_aero_fmu_outputs_alike_compiled_and_numpy(built, name, monkeypatch):
    """Every output of the FMU, moved and deflected, with HSV_NUMBA unset and HSV_NUMBA=0
    (the FMU runs in this process: the variable is read at each evaluation): equal to 1e-12
    of the largest output of its kind (a generalised force on a shape the loads hardly excite
    is a difference of large terms); compiled on one thread (HSV_NUMBA_THREADS=1) the same
    bits as on all."""
    rng = np.random.default_rng(5)
    with Instance(built[name], "aero") as inst:
        par = {**{f"x_ref[{i + 1}]": IC3X_CG[i] for i in range(3)}, "method": 1}
        if name == "AeroIc3xFinSet":
            par.update({f"mount_roll[{k + 1}]": r for k, r in enumerate(FIN_ROLL.values())})
        inst.initialize(par)
        motion = [n for n in inst.vars if n.startswith(("eta", "delta"))]
        values = 1e-3 * rng.uniform(-1, 1, len(motion))
        inst.set({**FLIGHT, **dict(zip(motion, values))})
        outs = inst.outputs()
        got = {}
        for flag, threads in (("1", ""), ("1", "1"), ("0", "")):
            monkeypatch.setenv("HSV_NUMBA", flag)
            monkeypatch.setenv("HSV_NUMBA_THREADS", threads)
            inst.set({"alpha": 0.05 + 1e-9})  # new inputs: evaluated again
            inst.set({"alpha": 0.05})
            got[flag + threads] = inst.get(outs)
    assert os.environ["HSV_NUMBA"] == "0"
    np.testing.assert_array_equal(got["11"], got["1"])
    kinds = np.array([n.split("[")[0].rstrip("0123456789") for n in outs])
    for kind in set(kinds):
        a, b = got["0"][kinds == kind], got["1"][kinds == kind]
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * np.abs(a).max() + 1e-300,
                                   err_msg=f"{name} {kind}")
