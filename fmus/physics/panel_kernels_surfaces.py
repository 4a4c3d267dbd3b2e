"""The aero slave's work around the panel loads, numpy reference: the rigid motions that
deflect control surfaces and move a sub-body's root, and the resultants of the panel forces
per copy, about the root point and about each hinge line (issue 13).

For a set of ``N`` identical copies (the four IC3X fins in one FMU) every array has the copy
as its leading axis: vertices ``(N, V, 3)``, panel forces ``(N, T, 3)``, hinge points and axes
``(N, S, 3)``, deflections ``(N, S)``. :mod:`.panel_kernels` runs the compiled twins of these
(:mod:`.panel_kernels_numba`, one pass per copy with no temporaries) where numba is there, else
these; the two agree to round-off (tests/physics/test_panel_kernels_surfaces.py).

The elastic deformation x = x0 + Phi eta (:func:`deformation`) and the generalised forces
Phi^T F (:func:`modal_forces`) are matrix products here (BLAS: its order of the sums may depend
on the CPU and its threads); their twins sum in a fixed order (per coordinate over the modes,
per mode over the panels).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import panel_aero as pa


class SurfaceSets(NamedTuple):
    """Which vertices and panels each control surface owns, in both forms: ``verts``/``panels``
    per surface an index array, or ``slice(None)`` where the surface is the whole component (an
    all-movable fin: a view instead of a gathered copy); ``*_idx``/``*_ptr`` the same
    concatenated, surface k's entries at ``idx[ptr[k]:ptr[k + 1]]`` (what the kernel takes)."""

    verts: list
    panels: list
    vert_idx: np.ndarray
    vert_ptr: np.ndarray
    panel_idx: np.ndarray
    panel_ptr: np.ndarray


def _as_slice(index: np.ndarray, n: int):
    return slice(None) if len(index) == n and np.array_equal(index, np.arange(n)) else index


def _flat(lists) -> tuple[np.ndarray, np.ndarray]:
    ptr = np.zeros(len(lists) + 1, dtype=np.int64)
    ptr[1:] = np.cumsum([len(a) for a in lists])
    idx = np.concatenate([np.asarray(a, dtype=np.int64) for a in lists]) if lists else \
        np.zeros(0, dtype=np.int64)
    return idx, ptr


def surface_sets(vertex_lists, triangles: np.ndarray, n_vertices: int) -> SurfaceSets:
    """The :class:`SurfaceSets` of surfaces given by their vertex lists; a surface's panels are
    the triangles whose three vertices it owns."""
    vertex_lists = [np.asarray(v, dtype=np.int64) for v in vertex_lists]
    panel_lists = [np.flatnonzero(np.isin(triangles, v).all(axis=1)) for v in vertex_lists]
    return SurfaceSets([_as_slice(v, n_vertices) for v in vertex_lists],
                       [_as_slice(p, len(triangles)) for p in panel_lists],
                       *_flat(vertex_lists), *_flat(panel_lists))


class RootMotion(NamedTuple):
    """A sub-body's root motion (seed 2.117's constraint modes): ``mount`` (N, 3, 3) the copies'
    mounting rotations, ``det`` its determinant (-1 mirrored: rotations are axial vectors),
    ``point`` (N, 3) the root points, ``q``/``q_dot`` (N, 6) translation and rotation about the
    root point in the dataset's axes, and their rates."""

    mount: np.ndarray
    det: float
    point: np.ndarray
    q: np.ndarray
    q_dot: np.ndarray


def surface_motion(x, vel, sets: SurfaceSets, hinge_p, hinge_a, delta, delta_dot,
                   root: RootMotion | None, omega, ref) -> None:
    """Move the deformed vertices ``x`` (N, V, 3) and their deformation rates ``vel``, in
    place: each surface turned about its hinge line by its deflection (its deformation turns
    with it), the root's rigid motion applied exactly to the deflected component (translation
    plus rotation about the root point), then the velocity of the body rates about ``ref``
    and of the deflection rates added."""
    zero = np.zeros((len(x), 3))  # the rates turn about the axis through the origin
    for k, idx in enumerate(sets.verts):
        ax = hinge_a[:, k]
        x[:, idx] = pa.rodrigues(x[:, idx], hinge_p[:, k], ax, delta[:, k])
        vel[:, idx] = pa.rodrigues(vel[:, idx], zero, ax, delta[:, k])
    if root is not None:
        A, det = root.mount, root.det
        lever = x - root.point[:, None]
        for v, q in ((x, root.q), (vel, root.q_dot)):
            u, th = A @ q[:, 0:3, None], A @ q[:, 3:6, None]
            v += np.swapaxes(u, 1, 2) + pa.cross(det * np.swapaxes(th, 1, 2), lever)
    vel += pa.cross(omega, x - ref)
    for k, idx in enumerate(sets.verts):
        vel[:, idx] += pa.cross((delta_dot[:, k, None] * hinge_a[:, k])[:, None],
                                x[:, idx] - hinge_p[:, k, None])


class Resultants(NamedTuple):
    """Per copy: ``force`` and ``moment`` (about ``ref``) of its panel forces, ``root_moment``
    about its root point (zeros without one), ``hinge`` (N, S) each surface's moment about its
    hinge line, and ``turned_back`` (N, T, 3) the panel forces turned back by each surface's
    deflection (the frame its mode shapes were built in; the forces themselves where no
    surface)."""

    force: np.ndarray
    moment: np.ndarray
    root_moment: np.ndarray
    hinge: np.ndarray
    turned_back: np.ndarray


def resultants(f, centroids, sets: SurfaceSets, hinge_p, hinge_a, delta, root_point,
               ref) -> Resultants:
    """The :class:`Resultants` of the panel forces ``f`` (N, T, 3) acting at ``centroids``;
    ``root_point`` (N, 3) or None. Sums are matrix products with a vector of ones (a strided
    reduction costs 20 times more on these shapes)."""
    n_cp, n_t = f.shape[:2]
    ones = np.ones(n_t)
    force = ones @ f
    moment = ones @ pa.cross(centroids - ref, f)
    root_moment = (np.zeros((n_cp, 3)) if root_point is None
                   else ones @ pa.cross(centroids - root_point[:, None], f))
    turned = f.copy() if sets.panels else f
    hinge = np.empty((n_cp, len(sets.panels)))
    for k, panels in enumerate(sets.panels):
        turned[:, panels] = pa.rodrigues(turned[:, panels], np.zeros((n_cp, 3)), hinge_a[:, k],
                                         -delta[:, k])
        m = np.ones(f[0, panels].shape[0]) @ pa.cross(
            centroids[:, panels] - hinge_p[:, k, None], f[:, panels])
        hinge[:, k] = (m * hinge_a[:, k]).sum(axis=1)
    return Resultants(force, moment, root_moment, hinge, turned)


def deformation(x0, modes_flat, eta, eta_dot):
    """Per copy the deformed vertices x0 + Phi eta and their rates Phi eta_dot, (N, V, 3) each:
    ``x0`` (N, V, 3), ``modes_flat`` (N, 3V, modes) C-contiguous (a strided operand costs
    matmul its BLAS call), ``eta``/``eta_dot`` (N, modes)."""
    def combine(q):
        return (modes_flat @ np.ascontiguousarray(q)[..., None]).reshape(x0.shape)
    return x0 + combine(eta), combine(eta_dot)


def modal_forces(phi, f) -> np.ndarray:
    """Per copy the generalised forces Phi^T F, (N, modes): ``phi`` (N, modes, 3T) the shapes at
    the panel centroids, ``f`` (N, T, 3) the panel forces (in the shapes' frame)."""
    return (phi @ f.reshape(len(f), -1, 1))[..., 0]


# ------------------------------------------------------------ surfaces carried by a main body
# A main body's shape (the cruiser fuselage's, on the whole vehicle's mesh) moves a rigid surface
# hinged on it as the hinge's section moves it: translation u_h plus the section rotation
# theta_h applied to the DEFLECTED lever, x = h + u_h + R l + theta_h x (R l) + R d, with
# l = x0 - h and d = phi(x0) - u_h - theta_h x l what remains of the shape on the surface (the
# beam's curvature over it, which turns with the surface). surface_motion turns the whole
# deformed vertex, h + R (l + phi); adding first, before the turn, the difference turned back,
# (R^T - I) u_h + (R^T theta_h - theta_h) x l, gives exactly the above. Its work-conjugate
# generalised force on the turned-back panel forces g = R^T f at the undeflected levers l_c:
# dQ = ((R^T - I) u_h) . sum g + (R^T theta_h - theta_h) . sum l_c x g. Both vanish at zero
# deflection and deflection rate (where a surface is skipped: the results are the same bits as
# without).
# Numpy only, shared by the numba and numpy paths: on the flexible cruiser (670 vertices and
# 1,336 panels per surface) 0.53 ms an evaluation with both elevons deflected, measured on a
# loaded 2-core machine (/tmp/h5/micro.py), against some 7-10 ms for the evaluation.

def carried_motion(hinge_shapes, eta) -> np.ndarray:
    """The hinges' sections' motion (N, S, 6), translation and rotation, from ``hinge_shapes``
    (N, modes, S, 6) (mounted) and the amplitudes ``eta`` (N, modes) (or their rates)."""
    return np.einsum("nmsk,nm->nsk", hinge_shapes, eta)


def turn_back(hinge_a, delta) -> np.ndarray:
    """R^T (N, S, 3, 3): each surface's turn by its deflection, inverted (one Rodrigues call
    for all: 60 us each)."""
    return pa.rotation_matrix(hinge_a, -delta)


def _turned_back_difference(a, r_t):
    """(R^T - I) a for (N, n, 3) vectors ``a`` and R^T ``r_t`` (N, 3, 3)."""
    return a @ np.swapaxes(r_t, 1, 2) - a


def carry_surfaces(x, vel, sets: SurfaceSets, levers, r_t, delta, section, section_dot,
                   delta_dot, hinge_a):
    """Before :func:`surface_motion`: add to each deflected or deflecting surface's deformed
    vertices ``x`` and rates ``vel`` (N, V, 3), in place, the correction that makes its
    main-body motion rigid with its hinge's section (block comment above). ``levers`` per
    surface its undeflected vertices less the hinge point, (N, v_k, 3); ``r_t`` from
    :func:`turn_back`; ``section``, ``section_dot`` (N, S, 6) from :func:`carried_motion`;
    ``delta_dot`` (N, S) the deflection rates about ``hinge_a`` (N, S, 3).

    The rates: surface_motion adds w x (x - h) for the turn's rate w = delta_dot a, which
    would also spin the hinge section's own motion; since R^T w = w, subtracting
    w x (R^T u_h) + (w x R^T theta_h) x l before the turn leaves exactly
    d/dt (u_h + R l + theta_h x (R l) + R d)."""
    for k, idx in enumerate(sets.verts):
        turning = np.any(delta_dot[:, k])
        if not (np.any(delta[:, k]) or turning):
            continue
        both = np.concatenate((section[:, k], section_dot[:, k]), axis=1)  # (N, 12)
        du, dw, du_dot, dw_dot = np.moveaxis(_turned_back_difference(
            both.reshape(len(both), 4, 3), r_t[:, k]), 1, 0)
        x[:, idx] += du[:, None] + pa.cross(dw[:, None], levers[k])
        vel[:, idx] += du_dot[:, None] + pa.cross(dw_dot[:, None], levers[k])
        if turning:
            w = delta_dot[:, k, None] * hinge_a[:, k]                      # (N, 3)
            u_t, th_t = section[:, k, :3] + du, section[:, k, 3:] + dw     # R^T u_h, R^T theta_h
            vel[:, idx] -= (pa.cross(w, u_t)[:, None]
                            + pa.cross(pa.cross(w, th_t)[:, None], levers[k]))


def carried_forces(turned_back, sets: SurfaceSets, levers, r_t, delta,
                   hinge_shapes) -> np.ndarray:
    """(N, modes): what the main-body shapes' generalised forces gain over Phi^T (R^T f) when
    the surfaces are carried rigidly (block comment above); ``turned_back`` (N, T, 3) the panel
    forces turned back by the deflections, ``levers`` per surface its undeflected panel
    centroids less the hinge point (N, t_k, 3), ``r_t`` from :func:`turn_back`,
    ``hinge_shapes`` (N, modes, S, 6)."""
    n_cp, n_m = hinge_shapes.shape[:2]
    dq = np.zeros((n_cp, n_m))
    for k, panels in enumerate(sets.panels):
        if not np.any(delta[:, k]):
            continue
        g = turned_back[:, panels]
        ones = np.ones(g.shape[1])
        force, moment = ones @ g, ones @ pa.cross(levers[k], g)   # (N, 3) each
        d = _turned_back_difference(hinge_shapes[:, :, k].reshape(n_cp, 2 * n_m, 3),
                                    r_t[:, k])  # rows u_1, theta_1, u_2, ...
        dq += (d[:, 0::2] @ force[..., None])[..., 0] + (d[:, 1::2] @ moment[..., None])[..., 0]
    return dq
