"""Outer mold line of the AFRL Initial Concept 3.X (IC3X), seed section 5.2.1 and Table 5.3.

Geometry (seed text, checked against Table 5.3):

* nose: a sphere of 10 mm diameter (radius a = 5 mm), tangent to the power-law forebody;
* forebody: ``r = 0.126 x^0.6`` (eq. 5.1, x in metres from the nose along the axis) up to
  x = 1.78 m, where r = 0.178083 m;
* cylinder of constant diameter from 1.78 m to the flat base at 3.56 m;
* four all-movable fins of symmetric diamond section (maximum thickness at half chord, 5 % of
  the chord plus the 1 mm TPS), root chord 0.864 m, tip chord 0.304 m, leading edge swept
  67.3 deg, trailing edge unswept, each on a radial shaft whose axis is 3.2 m from the nose and
  0.518 m aft of the fin's root leading edge.

Coordinates (the mesh's frame, also in ``reference['frame']``): **body axes**, x forward along
the axis of symmetry, y right, z down, origin on the axis at the apex of the power law
(x_nose = 0 of eq. 5.1).  A point x_nose metres aft of the nose is at ``x = -x_nose``; the
physical tip of the spherical nose is 1.18 mm aft of the origin (see :func:`nose_tangency`).

Everything the seed leaves open or states loosely is in :data:`INTERPRETATIONS` as
``name -> (value, unit, why)``.  :func:`ic3x_mesh` builds the triangulated, closed, outward
mesh with groups ``nose``, ``body``, ``base``, ``fin1`` .. ``fin4``, the fin hinges (shaft axes)
and the heating stations.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from .lifting_surface import diamond_counts, diamond_surface, size_diamond
from .mesh import PanelMesh, Station
from .triangulation import GridAssembler, snap_edges

__all__ = ["ic3x_mesh", "nose_tangency", "radius", "meridian_length", "fin_geometry",
           "INTERPRETATIONS", "GEOMETRY", "FIN_ANGLES", "COMPONENTS"]

# ------------------------------------------------------------------- seed 5.2.1 values
NOSE_DIAMETER = 0.010          # m, "10-mm diameter hemisphere"
POWER_COEFF = 0.126            # eq. (5.1)
POWER_EXP = 0.6                # eq. (5.1)
X_CYLINDER = 1.78              # m from the nose, power law -> cylinder
BODY_LENGTH = 3.56             # m, nose tip to trailing end (Table 5.3 too)
FIN_ROOT_CHORD = 0.864         # m
FIN_TIP_CHORD = 0.304          # m
FIN_LE_SWEEP_DEG = 67.3        # deg, trailing edge unswept
FIN_THICKNESS_RATIO = 0.05     # max thickness / chord, at 50 % chord
FIN_TPS = 0.001                # m, TPS layer on the fin
FIN_SHAFT_X = 3.2              # m, shaft centre from the nose tip
FIN_SHAFT_FROM_LE = 0.518      # m, shaft from the (root) leading edge
FIN_SHAFT_LENGTH = 0.178       # m (not meshed: inside the body / fin)
FIN_SHAFT_DIAMETER = 0.020     # m (not meshed)
TABLE_WINGSPAN = 0.82          # m, Table 5.3, used as a check of the derived fin span
TABLE_DIAMETER = 0.36          # m, Table 5.3 and text "0.36-m constant diameter"

A_NOSE = 0.5 * NOSE_DIAMETER
R_CYL = POWER_COEFF * X_CYLINDER ** POWER_EXP                 # 0.178083 m
FIN_SPAN = (FIN_ROOT_CHORD - FIN_TIP_CHORD) / math.tan(math.radians(FIN_LE_SWEEP_DEG))
FIN_ROOT_LE_X = FIN_SHAFT_X - FIN_SHAFT_FROM_LE               # 2.682 m
FIN_ROOT_GAP = 0.0             # m, root plane tangent to the cylinder (see INTERPRETATIONS)
FIN_LE_RADIUS = FIN_TPS        # m, for leading-edge heating only (mesh LE is sharp)

#: roll angles of the fins, rad, measured in the y-z plane from +y toward +z (right-handed
#: about +x, i.e. clockwise seen from behind): "x" configuration, fin1 upper right, fin2 lower
#: right, fin3 lower left, fin4 upper left.  "+" puts fin1 on top, then right, bottom, left.
FIN_ANGLES = {
    "x": {"fin1": -0.25 * math.pi, "fin2": 0.25 * math.pi, "fin3": 0.75 * math.pi, "fin4": -0.75 * math.pi},
    "+": {"fin1": -0.5 * math.pi, "fin2": 0.0, "fin3": 0.5 * math.pi, "fin4": math.pi},
}

#: component datasets (one aero FMU each) as lists of groups
COMPONENTS = {
    "body": ["nose", "body", "base"],
    "fin1": ["fin1"], "fin2": ["fin2"], "fin3": ["fin3"], "fin4": ["fin4"],
    "vehicle": ["nose", "body", "base", "fin1", "fin2", "fin3", "fin4"],
}


def nose_tangency(a: float = A_NOSE, c: float = POWER_COEFF, n: float = POWER_EXP) -> dict:
    """The sphere of radius ``a`` centred on the axis and tangent to ``r = c x^n``.

    Tangency (equal radius and slope at x_t) puts the centre at ``x_c = x_t + r r'`` and needs
    ``r^2 (1 + r'^2) = a^2`` at x_t; the left side grows monotonically with x, so the root is
    unique.  Returns x_t, r_t, the slope there, the centre x_c, the nose tip x_tip = x_c - a and
    the polar angle psi_t of the tangent circle seen from the centre (0 at the tip).
    """
    def f(x):
        r = c * x ** n
        rp = c * n * x ** (n - 1.0)
        return r * r * (1.0 + rp * rp) - a * a

    x_t = brentq(f, 1e-12, 1.0, xtol=1e-16, rtol=4 * np.finfo(float).eps, maxiter=500)
    r_t = c * x_t ** n
    slope = c * n * x_t ** (n - 1.0)
    x_c = x_t + r_t * slope
    psi_t = math.atan2(r_t, x_c - x_t)
    return {"x_t": x_t, "r_t": r_t, "slope_t": slope, "x_c": x_c, "x_tip": x_c - a,
            "psi_t": psi_t, "a": a}


_TAN = nose_tangency()


def radius(x_nose) -> np.ndarray:
    """Body radius (m) at ``x_nose`` metres aft of the power-law apex (NaN outside the body)."""
    x = np.asarray(x_nose, dtype=float)
    t = _TAN
    with np.errstate(invalid="ignore"):
        r = np.where(x <= t["x_t"], np.sqrt(np.maximum(t["a"] ** 2 - (x - t["x_c"]) ** 2, 0.0)),
                     np.where(x <= X_CYLINDER, POWER_COEFF * np.abs(x) ** POWER_EXP, R_CYL))
    return np.where((x < t["x_tip"]) | (x > BODY_LENGTH), np.nan, r)


def _power_table(n: int = 40001):
    """Fine table along the power-law segment: x, arc length from the nose tip, and
    F = int ds / r (the spacing integral used to place rings)."""
    t = _TAN
    tau = np.linspace(0.0, 1.0, n)
    x = t["x_t"] + (X_CYLINDER - t["x_t"]) * tau ** 2
    r = POWER_COEFF * x ** POWER_EXP
    rp = POWER_COEFF * POWER_EXP * x ** (POWER_EXP - 1.0)
    ds = np.sqrt(1.0 + rp * rp)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (ds[1:] + ds[:-1]) * np.diff(x))])
    g = ds / r
    F = np.concatenate([[0.0], np.cumsum(0.5 * (g[1:] + g[:-1]) * np.diff(x))])
    return x, t["a"] * t["psi_t"] + s, F


_PX, _PS, _PF = _power_table()


def meridian_length(x_nose) -> np.ndarray:
    """Arc length (m) along the meridian from the nose tip to the station ``x_nose`` (the
    boundary-layer running length of the body's heating stations)."""
    x = np.asarray(x_nose, dtype=float)
    t = _TAN
    cos_psi = np.clip((t["x_c"] - x) / t["a"], -1.0, 1.0)
    s_sph = t["a"] * np.arccos(cos_psi)
    s_pow = np.interp(x, _PX, _PS)
    s_cyl = _PS[-1] + (x - X_CYLINDER)
    return np.where(x <= t["x_t"], s_sph, np.where(x <= X_CYLINDER, s_pow, s_cyl))


def fin_geometry() -> dict:
    """Derived fin numbers: span, planform area, root and tip leading/trailing edges (m from
    the nose), maximum thicknesses, tip-to-tip span (against Table 5.3's 0.82 m)."""
    tanL = math.tan(math.radians(FIN_LE_SWEEP_DEG))
    b = FIN_SPAN
    return {
        "span": b,
        "planform_area": 0.5 * (FIN_ROOT_CHORD + FIN_TIP_CHORD) * b,
        "root_le_x": FIN_ROOT_LE_X, "root_te_x": FIN_ROOT_LE_X + FIN_ROOT_CHORD,
        "tip_le_x": FIN_ROOT_LE_X + b * tanL, "tip_te_x": FIN_ROOT_LE_X + b * tanL + FIN_TIP_CHORD,
        "root_t_max": FIN_THICKNESS_RATIO * FIN_ROOT_CHORD + 2 * FIN_TPS,
        "tip_t_max": FIN_THICKNESS_RATIO * FIN_TIP_CHORD + 2 * FIN_TPS,
        "tip_to_tip": 2.0 * (R_CYL + FIN_ROOT_GAP + b),
        "shaft_fraction_of_root_chord": FIN_SHAFT_FROM_LE / FIN_ROOT_CHORD,
    }


GEOMETRY = {**{k: v for k, v in _TAN.items()}, "R_cyl": R_CYL, **{"fin_" + k: v for k, v in fin_geometry().items()}}

INTERPRETATIONS = {
    "nose_sphere": (A_NOSE, "m",
                    "Seed: '10-mm diameter hemisphere tangent-transitioned to power-law forebody'. A full "
                    "hemisphere ends at its equator with zero slope, which r = 0.126 x^0.6 (slope "
                    "0.0756 x^-0.4) never has, so the nose is the spherical cap of radius 5 mm tangent to "
                    "the power law: tangent "
                    f"point x_t = {_TAN['x_t']:.6e} m, r_t = {_TAN['r_t']:.6e} m, centre x_c = "
                    f"{_TAN['x_c']:.6e} m, cap half-angle {math.degrees(_TAN['psi_t']):.3f} deg (solved "
                    "with brentq, not assumed)."),
    "x_origin": (0.0, "m",
                 "x of eq. (5.1) is measured from the power-law apex; the sphere cuts the apex off, so "
                 f"the physical nose tip is at x_nose = {_TAN['x_tip'] * 1e3:.4f} mm. The mesh origin is the "
                 "apex, so that eq. (5.1), the 1.78 m transition, the 3.2 m shafts and the 3.56 m end hold "
                 f"literally; the tip-to-base length is therefore {BODY_LENGTH - _TAN['x_tip']:.5f} m, not 3.56 m."),
    "cylinder_radius": (R_CYL, "m",
                        "Seed: at 1.78 m the body 'transitions to a 0.36-m constant diameter cylinder, which "
                        "continues until the trailing end, 3.56-m from the nose tip': 0.36 m is the diameter "
                        f"and the cylinder is 1.78 m long. r(1.78) = {R_CYL:.6f} m, diameter {2 * R_CYL:.5f} m, "
                        "which rounds to 0.36. The cylinder takes r(1.78) so the OML has no step (a 0.36 m "
                        "diameter would need a 1.9 mm radial step); the slope is discontinuous there "
                        f"({math.degrees(math.atan(POWER_COEFF * POWER_EXP * X_CYLINDER ** (POWER_EXP - 1))):.2f} deg to 0)."),
    "base": (BODY_LENGTH, "m", "The trailing end is a flat base disk at 3.56 m (group 'base')."),
    "fin_span": (FIN_SPAN, "m",
                 "Not given in the text: from the unswept trailing edge and the 67.3 deg leading edge, "
                 f"span = (c_root - c_tip) / tan(67.3 deg) = 0.560 / {math.tan(math.radians(FIN_LE_SWEEP_DEG)):.4f} = {FIN_SPAN:.5f} m (exposed, from the "
                 f"root at the body surface). Check: tip-to-tip 2 (R + span) = {fin_geometry()['tip_to_tip']:.4f} m "
                 "against Table 5.3 wingspan 0.82 m."),
    "fin_root_position": (FIN_ROOT_LE_X, "m",
                          "'shafts 51.8 cm from the leading edge ... centre of each fin shaft attached to the body "
                          "3.2 m from the nose tip': read as 51.8 cm along the root chord, so the root leading "
                          "edge is at 2.682 m and the root trailing edge at 3.546 m, 14 mm ahead of the base."),
    "fin_root_gap": (FIN_ROOT_GAP, "m",
                     "The fin root plane is tangent to the cylinder (distance R from the axis); the 17.8 cm "
                     "shafts (= R) reach from the axis to the root. The root cap touches the body only along "
                     "its chord line, so the shells do not intersect, also when the fin rotates about its "
                     "shaft (the root plane is perpendicular to the shaft)."),
    "fin_thickness": (FIN_TPS, "m per face",
                      "'maximum thickness is 5% of the chord, plus a 1 mm TPS layer': read as a 1 mm layer on "
                      "each face, t_max = 0.05 c + 2 mm (root 45.2 mm, tip 17.2 mm). The alternative reading "
                      "(+1 mm in total) is FIN_TPS = 0.5 mm. The TPS is tapered with the diamond to sharp "
                      "leading and trailing edges in the mesh."),
    "fin_le_radius": (FIN_LE_RADIUS, "m",
                      "Leading-edge radius given to the fin leading-edge heating stations (swept-cylinder "
                      "stagnation heating needs one; the seed's diamond is sharp): the 1 mm TPS thickness."),
    "fin_configuration": ("x", "-",
                          "The text does not say + or x (Figure 5.9 is not in the text). Seed 6.2.2: for "
                          "longitudinal trim 'the fin deflection was applied to each fin symmetrically across "
                          "the plane of symmetry', i.e. all four fins pitch the vehicle, which is the x "
                          "configuration; Table 6.7 likewise samples all four fin deflections for the 1 deg "
                          "pitch-up manoeuvre of 6.4.4. '+' is available as an option."),
    "seed_polar_fits": ({"CL": {1: 2.603e-1, 3: -4.456e-5, 5: 1.504e-9},
                         "CD": {0: 8.478e-2, 2: 5.450e-3, 4: -4.908e-7}}, "alpha in deg",
                        "The seed's Mach 6.5 fits (6.18) C_L = 2.603e-1 a^5 - 4.456e-5 a^3 + 1.504e-9 a and "
                        "(6.19) C_D = 8.478e-2 a^6 + 5.450e-3 a^4 - 4.908e-7 a^2 + 3.482e-2 cannot describe a "
                        "polar as printed (a in rad: C_L(10 deg) = 4e-5; in deg: 2.6e4). Read as coefficients "
                        "listed in ascending powers under descending labels (Matlab's polyfit order reversed), "
                        "alpha in deg ('reading R'): C_L = 0.2603 a - 4.456e-5 a^3 + 1.504e-9 a^5, C_D = "
                        "0.08478 + 5.450e-3 a^2 - 4.908e-7 a^4; the printed constant 3.482e-2 is then the a^6 "
                        "coefficient, impossible as printed (3.5e4 at 10 deg: it lost its exponent) and "
                        "dropped. {power: coefficient}. The one reading used (tests/benchmarks/ic3x_polars.py)."),
    "reference_area": (math.pi * R_CYL ** 2, "m^2",
                       "Not stated in the seed; body cross-section pi R^2 (missile convention), the area on "
                       "which our coefficients are compared with the seed's fits (seed_polar_fits). On it, at "
                       "Mach 6.5 (shock-expansion, 20k panels, separated base p = 0), our C_D0 is 0.0861 "
                       "against the fit's 0.0848 (1.6 % above; the base alone is 2 / (gamma M^2) = 0.034) and "
                       "our lift slope 0.147 /deg is 43 % below the fit's 0.2603 /deg. No other area "
                       "reconciles both: the one that matches our lift to the fit (0.060 m^2, 0.60 pi R^2) "
                       "puts our C_D0 at 0.143, 69 % above the fit's, so the area stays pi R^2 and the lift "
                       "slope is a difference of the aerodynamic models (measured by "
                       "tests/benchmarks/ic3x_polars.py)."),
}


def _fin_frame(phi: float):
    e_s = np.array([0.0, math.cos(phi), math.sin(phi)])          # outward along the shaft
    e_x = np.array([1.0, 0.0, 0.0])
    e_t = np.cross(e_x, e_s)                                       # (0, -sin, cos)
    e_c = -e_x                                                     # chordwise aft
    return e_c, e_s, e_t


def _plan(n_target: int, fin_fraction: float, aspect: float):
    """Grid sizes for a panel-count target: fins (nc, ns), body n_theta and the ring-spacing
    scale lam (axial over circumferential panel size)."""
    t = _TAN
    b = FIN_SPAN
    c_mean = 0.5 * (FIN_ROOT_CHORD + FIN_TIP_CHORD)
    nc, ns = size_diamond(fin_fraction * n_target / 4.0, aspect=b / c_mean)
    n_body = max(n_target - 4 * diamond_counts(nc, ns), 500)
    # spacing integral J = int ds / max(r, r_t) over nose, power law and cylinder, + 1 for the base
    F_sph = t["a"] * t["psi_t"] / t["r_t"]
    F_pow = _PF[-1]
    F_cyl = (BODY_LENGTH - X_CYLINDER) / R_CYL
    J = F_sph + F_pow + F_cyl + 1.0
    nth = math.sqrt(n_body * math.pi * aspect / J)
    lo = max(16, 8 * int(nth // 8))                 # multiples of 8, the nearer in log
    ntheta = lo if (lo >= nth or math.log(nth / lo) <= math.log((lo + 8) / nth)) else lo + 8
    n_tot = (n_body + 2 * ntheta) / (2.0 * ntheta)
    lam = ntheta * J / (2.0 * math.pi * n_tot)
    return nc, ns, ntheta, lam, (F_sph, F_pow, F_cyl)


def _meridian_nodes(ntheta: int, lam: float, F):
    """Nodes (x, r) of the nose cap, power law, cylinder and base, spacing ``lam 2 pi max(r,
    r_t) / ntheta`` (panels about ``lam`` times longer than wide), with nodes at the tangent
    point, at 1.78 m and at the base corner."""
    t = _TAN
    k = ntheta / (2.0 * math.pi * lam)
    F_sph, F_pow, F_cyl = F
    n_sph = max(2, int(round(F_sph * k)))
    n_pow = max(12, int(round(F_pow * k)))
    n_cyl = max(6, int(round(F_cyl * k)))
    n_base = max(2, int(round(1.0 * k)))
    psi = np.linspace(0.0, t["psi_t"], n_sph + 1)
    x_sph = t["x_c"] - t["a"] * np.cos(psi)
    r_sph = t["a"] * np.sin(psi)
    x_sph[-1], r_sph[-1] = t["x_t"], t["r_t"]
    x_pow = np.interp(np.linspace(0.0, _PF[-1], n_pow + 1), _PF, _PX)
    x_pow[0], x_pow[-1] = t["x_t"], X_CYLINDER
    r_pow = POWER_COEFF * x_pow ** POWER_EXP
    x_cyl = np.linspace(X_CYLINDER, BODY_LENGTH, n_cyl + 1)
    r_cyl = np.full_like(x_cyl, R_CYL)
    r_base = np.linspace(R_CYL, 0.0, n_base + 1)
    x_base = np.full_like(r_base, BODY_LENGTH)
    return {"nose": (x_sph, r_sph), "body": (np.concatenate([x_pow, x_cyl[1:]]),
                                             np.concatenate([r_pow, r_cyl[1:]])),
            "base": (x_base, r_base), "n": (n_sph, n_pow, n_cyl, n_base)}


def ic3x_mesh(n_panels_target: int = 20000, fin_config: str = "x", fin_fraction: float = 0.3,
              aspect: float = 1.5) -> PanelMesh:
    """The IC3X outer mold line as a closed, outward-oriented triangle mesh.

    ``n_panels_target`` sets the resolution (about 2,000 to 80,000 panels; the result is within
    a few per cent).  ``fin_fraction`` of the panels go to the four fins; body panels are about
    ``aspect`` times longer (along the meridian) than wide.  The number of panels around the body
    is a multiple of 8, so that the mesh is mirror-symmetric in y and z and the 8 circumferential
    station sectors (45 deg each, edges at the fin planes and the planes of symmetry of the
    x configuration) fall on grid lines.

    Groups: ``nose`` (spherical cap), ``body`` (power law and cylinder), ``base`` (flat aft
    disk), ``fin1`` .. ``fin4`` (see :data:`FIN_ANGLES`).  Hinges: each fin's shaft, point on the
    root plane at 3.2 m, axis radially outward (positive deflection right-handed about it).
    Stations: ``stagnation`` (the polar cap), ``nose_pXXX`` (rest of the cap by sector), 18 axial
    bins x 8 sectors on the body ``body_xNN_pXXX`` (XXX the sector's centre angle, rounded
    down, in deg from +y toward +z: p067 and p112 flank the bottom line), and per fin 4 spanwise bins of a leading-edge strip
    ``finK_le_sJ`` plus 4 chordwise bins on each face ``finK_{p,n}_sJ_cI`` (p: the face whose
    normal is +x_hat x span_hat).  Running lengths: meridian arc from the nose tip (body),
    streamwise distance from the leading edge (fins).
    """
    if fin_config not in FIN_ANGLES:
        raise ValueError(f"fin_config must be one of {sorted(FIN_ANGLES)}")
    n_target = int(n_panels_target)
    if n_target < 1500:
        raise ValueError("n_panels_target below 1500 cannot hold the station layout")
    nc, ns, ntheta, lam, F = _plan(n_target, fin_fraction, aspect)
    nodes = _meridian_nodes(ntheta, lam, F)
    t = _TAN

    asm = GridAssembler()
    theta = 2.0 * np.pi * np.arange(ntheta + 1) / ntheta
    th_c = 0.5 * (theta[1:] + theta[:-1])
    diag = np.sin(2.0 * th_c) > 0.0                   # mirror-symmetric split in y and z
    cth, sth = np.cos(theta), np.sin(theta)
    cth[-1], sth[-1] = 1.0, 0.0                       # the seam closes exactly
    for tag in ("nose", "body", "base"):
        x, r = nodes[tag]
        P = np.stack([np.broadcast_to(-x[:, None], (len(x), ntheta + 1)),
                      r[:, None] * cth[None, :], r[:, None] * sth[None, :]], axis=-1)
        rows = np.arange(len(x) - 1)
        asm.add(P, tag, diag_ac=np.broadcast_to(diag, (len(x) - 1, ntheta)),
                row=rows[:, None], theta=th_c[None, :], xi=0.5 * (x[1:] + x[:-1])[:, None])

    fins = {}
    for k, (name, phi) in enumerate(FIN_ANGLES[fin_config].items()):
        e_c, e_s, e_t = _fin_frame(phi)
        root_le = np.array([-FIN_ROOT_LE_X, 0.0, 0.0]) + (R_CYL + FIN_ROOT_GAP) * e_s
        fins[name] = diamond_surface(asm, name, root_le, e_c, e_s, e_t, FIN_ROOT_CHORD, FIN_TIP_CHORD,
                                     FIN_SPAN, math.radians(FIN_LE_SWEEP_DEG), FIN_THICKNESS_RATIO,
                                     nc, ns, skin=FIN_TPS, shell=k + 1)

    verts, tris, tags, attrs = asm.build(tol=1e-9)
    groups = {name: np.flatnonzero(tags == k) for k, name in enumerate(asm.tag_names)}

    hinges = {}
    for name, phi in FIN_ANGLES[fin_config].items():
        e_c, e_s, e_t = _fin_frame(phi)
        hinges[name] = (np.array([-FIN_SHAFT_X, 0.0, 0.0]) + (R_CYL + FIN_ROOT_GAP) * e_s, e_s)

    mesh = PanelMesh(verts, tris, groups, hinges, [], {}, name=f"IC3X ({fin_config} fins)")
    cen = mesh.centroids()
    area = mesh.areas()
    s_run = meridian_length(np.clip(-cen[:, 0], t["x_tip"], BODY_LENGTH))
    stations: list[Station] = []

    def add(name, idx, kind, run=None, radius_=0.0, sweep=0.0, runlen=None):
        idx = np.asarray(idx, dtype=np.int64)
        if idx.size == 0:
            raise RuntimeError(f"station {name} is empty (resolution too low)")
        if runlen is None:
            w = area[idx]
            runlen = float(np.sum(run[idx] * w) / np.sum(w))
        stations.append(Station(name, idx, runlen, kind, radius_, sweep))

    th = np.nan_to_num(attrs["theta"])                # NaN on the fins
    sector = np.floor(np.mod(th, 2 * np.pi) / (np.pi / 4)).astype(int) % 8   # [45 k, 45 (k+1)) deg
    # nose cap: the polar fan is the stagnation station
    nose = groups["nose"]
    row = attrs["row"]
    add("stagnation", nose[row[nose] == 0], "stagnation", runlen=0.0, radius_=t["a"])
    for sct in range(8):
        add(f"nose_p{45 * sct + 22:03d}", nose[(row[nose] >= 1) & (sector[nose] == sct)], "surface", s_run)
    # body: axial bins snapped to ring nodes
    xb = nodes["body"][0]
    desired = np.array([t["x_t"], 0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.25, 1.5, X_CYLINDER,
                        2.0, 2.25, 2.5, 2.75, 3.0, 3.25, BODY_LENGTH])
    edges = snap_edges(xb, desired)
    body = groups["body"]
    brow = row[body]
    for kb in range(len(edges) - 1):
        inbin = (brow >= edges[kb]) & (brow < edges[kb + 1])
        for sct in range(8):
            add(f"body_x{kb:02d}_p{45 * sct + 22:03d}", body[inbin & (sector[body] == sct)], "surface", s_run)
    # fins
    u_nodes = np.linspace(0.0, 1.0, nc + 1)
    s_nodes = np.linspace(0.0, FIN_SPAN, ns + 1)
    s_edges = snap_edges(s_nodes, np.linspace(0.0, FIN_SPAN, 5))
    c_edges = snap_edges(u_nodes[1:], np.array([u_nodes[1], 0.25, 0.5, 0.75, 1.0])) + 1
    sweep = math.radians(FIN_LE_SWEEP_DEG)
    for name in FIN_ANGLES[fin_config]:
        g = groups[name]
        ic, js, side = attrs["ic"][g], attrs["js"][g], attrs["side"][g]
        chord = FIN_ROOT_CHORD + (FIN_TIP_CHORD - FIN_ROOT_CHORD) * attrs["s"][g] / FIN_SPAN
        run = np.full(mesh.n_triangles, np.nan)
        run[g] = attrs["u"][g] * chord
        for j in range(4):
            inspan = (js >= s_edges[j]) & (js < s_edges[j + 1]) & (side != 0)
            add(f"{name}_le_s{j}", g[inspan & (ic == 0)], "leading_edge", run, FIN_LE_RADIUS, sweep)
            for sd, lab in ((1.0, "p"), (-1.0, "n")):
                for kc in range(4):
                    sel = inspan & (side == sd) & (ic >= c_edges[kc]) & (ic < c_edges[kc + 1])
                    add(f"{name}_{lab}_s{j}_c{kc}", g[sel], "surface", run)
    mesh.stations = stations

    fg = fin_geometry()
    mesh.reference = {
        "vehicle": "AFRL IC3X (seed section 5.2.1)",
        "frame": ("body axes: x forward along the axis of symmetry, y right, z down; origin on the axis at "
                  "the apex of r = 0.126 x^0.6 (the physical nose tip is at x = -%.6f m); a point x_nose m "
                  "aft of the nose is at x = -x_nose" % t["x_tip"]),
        "area": math.pi * R_CYL ** 2,
        "area_is": "body cross-section pi R^2, R = r(1.78 m) = %.6f m (the seed states none)" % R_CYL,
        "length": BODY_LENGTH,
        "length_is": "body length 3.56 m (nose to base); the body diameter is in 'diameter'",
        "diameter": 2.0 * R_CYL,
        "span": fg["tip_to_tip"],
        "span_is": "fin tip to opposite fin tip 2 (R + fin span), seed Table 5.3 wingspan 0.82 m",
        "moment_point": [0.0, 0.0, 0.0],
        "moment_point_is": "the nose (power-law apex), as the seed's eq. (6.10) takes moments about the nose tip",
        "cg_fully_fueled": [-2.09, 0.0, 0.0],
        "cg_reserve_fuel": [-2.06, 0.0, 0.0],
        "cg_is": "seed Table 5.3 centre of gravity, 2.09 m / 2.06 m aft of the nose",
        "fin_config": fin_config,
        "fin_angles_rad": dict(FIN_ANGLES[fin_config]),
        "hinge_sign": "positive deflection = right-handed rotation about the hinge axis (radially outward)",
        "grid": {"n_theta": ntheta, "meridian_intervals": list(nodes["n"]), "fin_nc": nc, "fin_ns": ns,
                 "aspect": float(lam), "n_panels_target": n_target},
        "components": COMPONENTS,
    }
    mesh.check_tags()
    return mesh
