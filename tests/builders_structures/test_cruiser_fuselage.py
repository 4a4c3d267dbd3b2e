"""The AFRL cruiser fuselage's free-main-body basis (builders/cruiser_fuselage.py, seed 5.1.1):
its three modes against the exact free-free frequencies of the Table 5.1 beam pair (a stepped
Euler-Bernoulli beam: two uniform halves of different mass per length, one EI), their mapping
onto the aero meshes and the attachment shapes. The uniform free-free beam's analytical
frequencies are checked on the FE beam itself in test_beam.py."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from hsv_cosim.builders import cruiser_fuselage as cf
from hsv_cosim.builders.structures import beam

P = beam.CRUISER_FUSELAGE


def _segment(beta, x):
    """Rows [w, w', w'', w'''] at x of the basis (cosh, sinh, cos, sin)(beta x)."""
    ch, sh, c, s = np.cosh(beta * x), np.sinh(beta * x), np.cos(beta * x), np.sin(beta * x)
    b = beta
    return np.array([[ch, sh, c, s],
                     [b * sh, b * ch, -b * s, b * c],
                     [b**2 * ch, b**2 * sh, -b**2 * c, -b**2 * s],
                     [b**3 * sh, b**3 * ch, b**3 * s, -b**3 * c]])


def _stepped_det(omega, EI, mu1, L1, mu2, L2):
    """Determinant of the free-free stepped beam's 8 boundary and joint conditions (each
    segment on its own local coordinate from 0; the same EI, so w, w', w'', w''' continuous),
    its rows scaled to unit norm (the roots are the natural frequencies)."""
    b1, b2 = (omega**2 * mu1 / EI) ** 0.25, (omega**2 * mu2 / EI) ** 0.25
    A = np.zeros((8, 8))
    A[0:2, 0:4] = _segment(b1, 0.0)[2:4]            # free end at the nose: w'' = w''' = 0
    A[2:6, 0:4] = _segment(b1, L1)                   # joint: segment 1's end ...
    A[2:6, 4:8] = -_segment(b2, 0.0)                 # ... equals segment 2's start
    A[6:8, 4:8] = _segment(b2, L2)[2:4]              # free end at the tail
    A /= np.linalg.norm(A, axis=1, keepdims=True)
    return np.linalg.det(A)


def _stepped_frequencies(EI, n=2):
    """The lowest ``n`` elastic free-free bending frequencies (Hz) of the Table 5.1 beam pair by
    root bracketing of :func:`_stepped_det`."""
    args = (EI, P["mu_fore"], P["L_fore"], P["mu_aft"], P["L_aft"])
    w = np.linspace(1.0, 600.0, 6000)
    d = np.array([_stepped_det(x, *args) for x in w])
    roots = [brentq(_stepped_det, w[i], w[i + 1], args=args, xtol=1e-12)
             for i in np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))]
    return np.array(roots[:n]) / (2 * np.pi)


def test_three_seed_modes_against_exact_stepped_beam():
    """Seed 5.1.1: a torsion, a longitudinal and a lateral bending mode. The bending modes equal
    the exact stepped-beam values to 1e-6 (the 40 cubic Hermite elements converge as h^4:
    measured 1e-7); torsion the uniform shaft's (one GJ, one Ix: pi/L sqrt(GJ/Ix)) times the
    linear consistent-mass element's known excess 1 + (k h)^2 / 24 (k h = pi / 40: 2.6e-4),
    to 1e-6 (the next term is (k h)^4, 4e-8)."""
    _, phi, f, names = cf.fuselage_modes()
    assert names == ["fuselage vertical bending 1", "fuselage torsion 1",
                     "fuselage lateral bending 1"]
    L = P["L_fore"] + P["L_aft"]
    kh = np.pi / len(beam.cruiser_fuselage(cf.CHOICES["beam_elements"][0]).elements)
    exact = [_stepped_frequencies(P["EIyy"], 1)[0],
             np.pi / L * np.sqrt(P["GJ"] / P["Ix"]) / (2 * np.pi) * (1 + kh**2 / 24),
             _stepped_frequencies(P["EIzz"], 1)[0]]
    np.testing.assert_allclose(f, exact, rtol=1e-6)
    assert f == pytest.approx([9.510, 19.777, 26.910], abs=1e-3)   # the values stated in docs


def test_stepped_reference_reduces_to_uniform_beam():
    """The reference itself: with equal halves it gives the uniform free-free beam's
    beta L = 4.7300, 7.8532 (Blevins), to the table's 5 digits."""
    EI, mu, L = 1.0, 1.0, 1.0
    args = (EI, mu, L / 2, mu, L / 2)
    w = np.linspace(1.0, 80.0, 4000)
    d = np.array([_stepped_det(x, *args) for x in w])
    roots = [brentq(_stepped_det, w[i], w[i + 1], args=args)
             for i in np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))][:2]
    np.testing.assert_allclose(np.sqrt(roots), [4.7300, 7.8532], atol=6e-5)   # beta = sqrt(omega)


def test_basis_mass_normalised_and_free_of_rigid_motion():
    """phi^T M phi = I and phi^T M R = 0 (to 1e-10): unit generalised masses, and the body's
    rigid accelerations put no inertia load on the modes (the free-body form's premise)."""
    model, phi, _, _ = cf.fuselage_modes()
    K, M = model.assemble()
    np.testing.assert_allclose(phi.T @ (M @ phi), np.eye(3), atol=1e-10)
    R = model.rigid_body_vectors()
    assert np.abs(phi.T @ (M @ R)).max() < 1e-10 * np.sqrt(model.info["mass"])


def test_attachment_rotation_is_the_beam_slope():
    """The section rotation at a hinge point: ry = -dw/dx, rz = dv/dx of the axis's translation
    (central differences, h = 1 mm: error ~h^2 w''' ~ 1e-9 of the slope), rx the section's twist
    (y, z offsets move by -rx dz, rx dy)."""
    from hsv_cosim.builders.component_bases import vehicle_mesh
    p = cf.attachment_points(vehicle_mesh("cruiser"))
    S = cf.point_shapes(p)
    axis = p * [1.0, 0.0, 0.0]
    h = 1e-3
    fwd, aft = cf.point_shapes(axis + [h, 0, 0]), cf.point_shapes(axis - [h, 0, 0])
    slope = (fwd - aft)[:, :3] / (2 * h)
    np.testing.assert_allclose(S[:, 4], -slope[:, 2], atol=1e-8)
    np.testing.assert_allclose(S[:, 5], slope[:, 1], atol=1e-8)
    on_axis = cf.point_shapes(axis)
    off = p - axis
    np.testing.assert_allclose(S[:, 1] - on_axis[:, 1], -S[:, 3] * off[:, 2:3], atol=1e-12)
    np.testing.assert_allclose(S[:, 2] - on_axis[:, 2], S[:, 3] * off[:, 1:2], atol=1e-12)


def test_body_and_vehicle_meshes_carry_one_basis():
    """The fuselage aero dataset's shapes and the whole vehicle's agree exactly on the shared
    vertices (the same beam map of the same points), and the vehicle's surfaces move with the
    fuselage: an elevon vertex follows the beam section at its station."""
    from hsv_cosim.builders.component_bases import vehicle_mesh
    full = vehicle_mesh("cruiser")
    body = full.submesh(["forebody", "aftbody"])
    s_full, f_full, _ = cf.modes_on_mesh(full)
    s_body, f_body, _ = cf.modes_on_mesh(body)
    np.testing.assert_array_equal(f_full, f_body)
    idx = {tuple(v): i for i, v in enumerate(full.vertices)}
    at = np.array([idx[tuple(v)] for v in body.vertices])
    np.testing.assert_array_equal(s_body, s_full[:, at])
    elevon = np.unique(full.triangles[full.triangles_of(["elevon_l"])])
    assert np.abs(s_full[0][elevon, 2]).min() > 0.0     # the bending moves every elevon vertex
