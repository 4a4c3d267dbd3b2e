"""Thermoelastic IC3X body beam: the free main body's stiffness and thermal load as functions of
thermal mode coordinates c (seed 2.7.3, 2.8; DESIGN section 5, "stiffness updated from the
thermal coordinates" for both forms of the structural ROM).

The shipped StructIc3xBody takes the POD modes of the body's thermal ROM (ThermalIc3xBody,
:mod:`hsv_cosim.builders.thermal_vehicle.body`) as its coordinates: :func:`section_patterns`
reduces each mode's FE temperature field to what the beam sees per element - the mean
temperature rise of the element's material (the titanium shell's skin elements, or the tungsten
ballast's) and the shell's linear gradient across the section (the sin(theta) = z/r component
of the skin temperature, z down), both volume-weighted over the FE elements overlapping the beam
element's axial range - so that the structure's ``c[1..r]`` are the ROM's ``a[1..r]``.
:func:`section_temperatures` is the same reduction of one temperature field (the reference of
the tests). The synthetic shapes below (:func:`synthetic_patterns`) stay as analytic fixtures:

* ``uniform`` c[1]: the whole structure at T_ref + c1;
* ``windward gradient`` c[2]: across each section of the titanium shell, T = T_mean + c2 z / r
  (body axes, z down: the lower, windward side hotter at positive angle of attack), a
  difference of 2 c2 between the lower and upper skins; the tungsten ballast inside stays
  isothermal across its section;
* ``nose`` c[3]: T_mean += c3 (1 - s/L) along the body (the nose hotter, the base at T_mean).

Consequences in the beam model (:func:`.beam.ic3x_body`): each element's mean temperature
``T_e = T_ref + Psi_e c`` (synthetic: ``T_ref + c1 + c3 (1 - s_e/L)``) sets E(T_e), G(T_e) of
its material, and the whole element
stiffness scales with E(T_e)/E(T_ref) (EA, EI ~ E; GJ ~ G = E/(2(1 + nu))); the mass does not
change. The gradient gives each shell element a free thermal curvature ``alpha_t(T_e) g_e / r_e``
(``T = T_e + g_e z / r`` across the section; synthetic: ``g_e = c2``)
(in its x-z plane) and the mean temperature a free axial strain ``eps_th(T_e)``: their consistent
nodal loads (:meth:`.beam.FrameModel.thermal_curvature_load`, ``thermal_strain_load``). A free
beam takes a linear gradient and a uniform expansion without stress, so there is no geometric
stiffness: the reduced k(c) and f(c) are exactly the per-material
:class:`fmus.physics.surrogate_eval.MaterialPart` sums (one per material, in a
:class:`~fmus.physics.surrogate_eval.CompositeSurrogate`), to round-off, which the FMU evaluates.
:func:`fe_generalised` is the same from the FE model assembled at c, the independent reference of
the tests.
"""
from __future__ import annotations

import numpy as np

from hsv_cosim.fmus.physics import surrogate_eval as se

from dataclasses import dataclass

from . import beam, materials

COORDINATES = ("uniform", "windward gradient", "nose")
RANGES = {"uniform": (0.0, 600.0), "windward gradient": (0.0, 150.0), "nose": (0.0, 400.0)}
DESCRIPTIONS = {
    "uniform": "the whole body structure c K above 293 K",
    "windward gradient": "the titanium shell c K hotter on its lower (windward) skin and c K "
                         "colder on its upper skin, linear across each section",
    "nose": "c K at the nose falling linearly to 0 at the base",
    "ranges": "chosen: up to 600 K uniform, 150 K across the section, 400 K nose-to-base; "
              "synthetic until the thermal ROM exists",
}


@dataclass(frozen=True)
class SectionPatterns:
    """What the beam sees of n thermal coordinates, per element e and coordinate j: ``mid``
    (ne, n) the element material's mean temperature rise per unit c_j, ``diff`` (ne, n) the
    section's temperature difference (K per unit c_j) across the thickness t_e = 2 r_e in
    :class:`fmus.physics.surrogate_eval.MaterialPart`'s convention, ``-2 g`` for
    ``T = T_mean + g z / r``; the coordinates' box and names with a description each."""

    mid: np.ndarray
    diff: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    coordinates: tuple
    descriptions: dict


def synthetic_patterns(model) -> SectionPatterns:
    """The three synthetic coordinates of the module docstring on the elements of ``model``."""
    s = model.info["stations"]
    sm = 0.5 * (s[:-1] + s[1:])
    ne = len(sm)
    mid = np.column_stack([np.ones(ne), np.zeros(ne), 1.0 - sm / float(s[-1])])
    diff = np.zeros_like(mid)
    diff[~model.info["ballast"], 1] = -2.0      # kappa = -alpha_t dT/t = alpha_t c2 / r, t = 2 r
    return SectionPatterns(mid, diff, np.array([RANGES[c][0] for c in COORDINATES]),
                           np.array([RANGES[c][1] for c in COORDINATES]), COORDINATES,
                           DESCRIPTIONS)


def element_temperature_patterns(model):
    """(ne, 3) T_e per unit c of the synthetic coordinates (:func:`synthetic_patterns`)."""
    return synthetic_patterns(model).mid


def _overlap_weights(model, thermal_mesh, material) -> np.ndarray:
    """(ne, m) weights of the thermal mesh's elements of ``material`` (an index) in each beam
    element: volume times the fraction of the FE element's axial extent inside the beam
    element's (axial positions from the nose, x = -s), rows normalised."""
    s = model.info["stations"]
    xe = -thermal_mesh.nodes[thermal_mesh.elements][:, :, 0]
    a, b = xe.min(axis=1), xe.max(axis=1)
    sel = thermal_mesh.material == material
    vol = np.where(sel, thermal_mesh.element_volumes(), 0.0)
    W = np.clip(np.minimum(b[None], s[1:, None]) - np.maximum(a[None], s[:-1, None]), 0.0, None)
    W = W / np.maximum(b - a, 1e-300)[None] * vol[None]
    total = W.sum(axis=1, keepdims=True)
    return np.divide(W, total, out=np.zeros_like(W), where=total > 0)


def section_temperatures(model, thermal_mesh, T, shell: int, ballast: int):
    """(T_e (ne,), g_e (ne,)) of the nodal temperature field(s) ``T`` ((nodes,) or (nodes, k))
    of ``thermal_mesh`` (x forward along the axis, z down, as the geometry's body axes): each
    beam element's mean over the FE elements of its material that overlap it (tungsten
    ``ballast`` in the beam's ballast elements, the titanium ``shell`` elsewhere; FE element
    temperatures are the means of their nodes), and for the shell the gradient g of the
    weighted least-squares fit ``T = T_e + g_y y/r + g z/r`` over those elements (0 in the
    ballast, isothermal across its section as in the synthetic model). A beam element with no
    FE element of its material gets the other material's (refused when neither exists)."""
    T = np.asarray(T, float)
    Tel = T[thermal_mesh.elements].mean(axis=1)                     # (m,) or (m, k)
    ball = model.info["ballast"]
    Ws, Wb = (_overlap_weights(model, thermal_mesh, mat) for mat in (shell, ballast))
    W = np.where(ball[:, None], Wb, Ws)
    empty = W.sum(axis=1) == 0.0
    W[empty] = np.where(ball[empty, None], Ws[empty], Wb[empty])
    if np.any(W.sum(axis=1) == 0.0):
        raise ValueError("a beam element overlaps no element of the thermal mesh")
    c = thermal_mesh.nodes[thermal_mesh.elements].mean(axis=1)
    theta = np.arctan2(c[:, 2], c[:, 1])
    mean = W @ Tel
    fit = np.stack([np.ones_like(theta), np.cos(theta), np.sin(theta)], axis=1)     # (m, 3)
    T2 = Tel.reshape(len(Tel), -1)
    g = np.zeros((len(ball), T2.shape[1]))
    for e in np.flatnonzero(~ball):
        w = np.sqrt(Ws[e])[:, None]
        g[e] = np.linalg.lstsq(fit * w, T2 * w, rcond=None)[0][2]
    return mean, g.reshape(mean.shape)


def section_patterns(model, thermal_mesh, modes, T_ref, lower, upper, shell: int,
                     ballast: int, names=None) -> SectionPatterns:
    """The beam's :class:`SectionPatterns` of thermal ``modes`` (nodes, n) of ``thermal_mesh``
    (a field ``T_ref + modes @ c``, T_ref uniform; :func:`section_temperatures` of each mode,
    which is linear in the field); the box ``lower``, ``upper`` (n,)."""
    modes = np.asarray(modes, float)
    mid, g = section_temperatures(model, thermal_mesh, modes, shell, ballast)
    if abs(T_ref - materials.T_REF) > 1e-9:
        raise ValueError(f"the thermal modes are about {T_ref} K, the structure's reference is "
                         f"{materials.T_REF} K")
    n = modes.shape[1]
    names = tuple(names or [f"thermal mode {j + 1}" for j in range(n)])
    return SectionPatterns(mid, -2.0 * g, np.asarray(lower, float), np.asarray(upper, float),
                           names, {nm: f"coordinate of {nm} (K)" for nm in names})


def _element_vectors(model, phi, load):
    """(ne, n): phi^T of the nodal load vector of each element alone (``load(mask)``)."""
    ne = len(model.elements)
    out = np.zeros((ne, phi.shape[1]))
    for e in range(ne):
        mask = np.zeros(ne)
        mask[e] = 1.0
        out[e] = phi.T @ load(mask)
    return out


def material_parts(model, phi, patterns: SectionPatterns | None = None
                   ) -> se.CompositeSurrogate:
    """The exact k(c), f(c) on the basis ``phi`` (ndof, n) of the reference ``model``
    (:func:`.beam.ic3x_body` at T_ref) as one MaterialPart per material, over the thermal
    coordinates of ``patterns`` (default: the synthetic ones)."""
    pt = synthetic_patterns(model) if patterns is None else patterns
    n = phi.shape[1]
    ke, _, dofs = model._element_global()
    iu = se.upper_indices(n)
    g = np.array([(phi[d].T @ k @ phi[d])[iu] for k, d in zip(ke, dofs)])
    r = model.info["radius"]
    ball = model.info["ballast"]
    fm = _element_vectors(model, phi, model.thermal_strain_load)
    fb = _element_vectors(model, phi, model.thermal_curvature_load)
    psi_mid, psi_diff, lower, upper = pt.mid, pt.diff, pt.lower, pt.upper
    parts = []
    for mat, sel in ((materials.TI6AL4V, ~ball), (materials.TUNGSTEN, ball)):
        parts.append(se.MaterialPart(materials.T_REF, mat.E_table, mat.alpha_table,
                                     psi_mid[sel], psi_diff[sel], 2.0 * r[sel], g[sel], fm[sel],
                                     fb[sel], lower, upper, n, meta={"material": mat.name}))
    return se.CompositeSurrogate(parts, meta={   # (COORDINATES, DESCRIPTIONS: the dataset's)
        "model": "exact material parts of the IC3X body beam (builders.structures.body_thermal)",
        "stated_error": 0.0,
        "stated_error_note": "no surrogate: the per-element sums reproduce the FE model's k(c) "
                             "and f(c) to round-off (tests)"})


def fe_generalised(phi, c, patterns: SectionPatterns | None = None, **model_kwargs):
    """(k (n, n), f (n,)) from the FE model assembled at thermal coordinates c of ``patterns``
    (default: the synthetic ones): :func:`fe_generalised_at` their element temperatures."""
    c = np.asarray(c, float)
    pt = synthetic_patterns(beam.ic3x_body(**model_kwargs)) if patterns is None else patterns
    return fe_generalised_at(phi, materials.T_REF + pt.mid @ c, -0.5 * (pt.diff @ c),
                             **model_kwargs)


def fe_generalised_at(phi, T_e, g_e, **model_kwargs):
    """(k (n, n), f (n,)) of the body beam assembled at element temperatures ``T_e`` (ne,)
    with the shell's section gradients ``g_e`` (``T = T_e + g_e z / r``, K): its stiffness at
    E(T_e), G(T_e) and the consistent loads of the free thermal curvature alpha_t g_e / r_e
    (shell elements) and the thermal strain eps_th(T_e)."""
    T_e, g_e = np.asarray(T_e, float), np.asarray(g_e, float)
    model = beam.ic3x_body(T=lambda s: T_e, **model_kwargs)
    Te, r, ball = model.info["T"], model.info["radius"], model.info["ballast"]

    def eps(T):               # the element's material: titanium shell, tungsten ballast
        return np.where(ball, materials.TUNGSTEN.thermal_strain(T),
                        materials.TI6AL4V.thermal_strain(T))
    h = 1e-2
    alpha_t = (eps(Te + h) - eps(Te - h)) / (2 * h)
    kappa = np.where(ball, 0.0, alpha_t * g_e / r)
    F = model.thermal_curvature_load(kappa) + model.thermal_strain_load(eps(Te))
    K, _ = model.assemble()
    return phi.T @ (K @ phi), phi.T @ F
