"""Outer mold line of the AFRL ISR cruiser, seed section 5.1 (Tables 5.1, 5.2, Figures 5.1-5.7).

What the seed's text gives (:data:`SEED`): a wedge-type vehicle akin to the X-43, built on the
2-D Bolender-Doman cruise vehicle; a straight leading edge; forebody and aftbody of 15.2 m each
(Table 5.1, two Euler-Bernoulli beams joined at the centre); a dual-mode ramjet/scramjet under
"nearly the entire underbelly" with a double-ramp inlet, isolator, combustor and nozzle whose
exhaust expands on the aftbody ramp; two nearly horizontal all-movable elevons and two nearly
vertical all-movable rudders, planform loosely based on the F-104 wing, symmetric diamond
(double-wedge) section 4.3 % thick.  Every dimension of Figures 5.1, 5.4 and 5.7 is missing from
the text, so every other number here is an engineering choice, recorded in :data:`CHOICES` as
``name -> (value, unit, why / where from)``.  The control surfaces' planform, thickness ratio
and pivot are not defined here: they are read from their structural model,
:data:`builders.structures.plate.CRUISER_CONTROL_SURFACE`, so that the aero mesh and the plate
finite-element model (whose modes are mapped onto this mesh) have one planform.

Shape.  The body is the Bolender-Doman side profile extruded across a constant width (the
vehicle is 2-D with a straight, unswept leading edge): a straight upper surface from the nose to
a sharp trailing edge, a two-ramp forebody underside up to the cowl lip, a full-width engine box
(inlet capture face, flat cowl, nozzle exit face) and a straight expansion ramp from the nozzle
exit up to the trailing edge.  The capture face and the nozzle exit face close the OML; they are
flow-through faces (the propulsion model owns them) and are tagged ``inlet`` and
``nozzle_exit`` so that aerodynamics can leave them out; so is the expansion ramp, tagged
``nozzle_ramp``: it is the nozzle's aftbody wall, wetted by the exhaust, not by the freestream
(seed 5.1), and the propulsion model carries its load (builders/propulsion_datasets.py).

Coordinates: **body axes**, x forward, y right, z down, origin at the leading edge (nose line)
on the plane of symmetry; the body x axis is parallel to the engine cowl (thrust line).  A point
x_nose metres aft of the nose is at ``x = -x_nose``.
"""
from __future__ import annotations

import math

import numpy as np

from .lifting_surface import diamond_surface, size_diamond
from .mesh import PanelMesh, Station
from .triangulation import GridAssembler, snap_edges
from ..structures.plate import CRUISER_CONTROL_SURFACE as _CS, cruiser_hinge_from_le

__all__ = ["cruiser_mesh", "SEED", "CHOICES", "profile", "COMPONENTS", "centre_of_gravity"]

SEED = {
    "forebody_length": (15.2, "m", "Table 5.1 L_fore"),
    "aftbody_length": (15.2, "m", "Table 5.1 L_aft"),
    "forebody_mass_per_length": (838.0, "kg/m", "Table 5.1"),
    "aftbody_mass_per_length": (1250.0, "kg/m", "Table 5.1"),
    "roll_inertia_per_length": (3280.0, "kg m^2/m", "Table 5.1 I_x"),
    "control_surface_thickness_ratio": (_CS["t_over_c"], "-",
                                        "5.1.2: symmetric double wedge, 4.3 % thick (the value held by "
                                        "builders.structures.plate.CRUISER_CONTROL_SURFACE)"),
    "control_surfaces": (4, "-", "5.1.2: two nearly horizontal elevons, two nearly vertical rudders, all-movable"),
}

_D = math.radians

CHOICES = {
    "body_width": (6.0, "m",
                   "Figure 5.1 not in the text. Table 5.1: I_x / mu = 3280 / 1044 = 3.14 m^2 (mean mu of the "
                   "two beams); a flat section of width w and height h has (w^2 + h^2) / 12 = 3.14 m^2 for "
                   "w ~ 6 m at h ~ 1.5 m. Constant along x (straight unswept leading edge, 5.1)."),
    "upper_surface_angle": (3.0, "deg",
                            "Bolender-Doman (seed ref. 27) upper forebody angle tau_1U = 3 deg (quoted from "
                            "memory of that paper, not from the seed); here one straight line nose to tail."),
    "ramp1_angle": (6.2, "deg", "Bolender-Doman lower forebody angle tau_1L = 6.2 deg (from memory); first inlet ramp."),
    "ramp1_length": (7.0, "m", "Chosen: the double-ramp inlet of 5.1.3 breaks at 7 m."),
    "ramp2_angle": (10.2, "deg", "Chosen: second ramp turns the flow 4 deg more (10.2 deg to the x axis)."),
    "inlet_x": (12.15, "m", "Chosen: engine centred on the 15.2 m fore/aft beam joint (the 'centre of the vehicle')."),
    "engine_length": (6.1, "m", "Bolender-Doman engine length 20 ft (from memory); inlet to nozzle exit."),
    "inlet_height": (0.6, "m",
                     "Chosen: cowl lip 0.6 m below the end of the second ramp; capture face 0.6 x 6 m = 3.6 m^2, "
                     "of the order needed for ~100 kN at Mach 6, 26 km (seed Table 6.1 flight condition)."),
    "nozzle_exit_height": (0.9, "m", "Chosen: cowl to the start of the expansion ramp at the nozzle exit."),
    "nose_le_radius": (0.005, "m",
                       "Chosen: leading-edge radius given to the nose leading-edge heating stations (the mesh "
                       "leading edge is sharp); X-43-class leading edge scaled to the 30 m vehicle."),
    "cs_root_chord": (_CS["root_chord"], "m",
                      "Chosen (Figure 5.4 not in the text): one F-104 wing panel at full scale. The planform "
                      "(cs_root_chord, cs_tip_chord, cs_span, cs_le_sweep) and the pivot (cs_hinge) are those "
                      "of the control surface's structural model, builders.structures.plate."
                      "CRUISER_CONTROL_SURFACE, read from there (see its CHOICES for the F-104 check: span, "
                      "area and mean aerodynamic chord of the F-104A wing within 1 %)."),
    "cs_tip_chord": (_CS["tip_chord"], "m", "Chosen: taper 0.375, the F-104 wing's (structural model's value)."),
    "cs_span": (_CS["span"], "m",
                "Chosen: exposed span of each surface = the F-104 semi-span (structural model's value); the "
                "elevons then span 12.6 m tip to tip, 0.42 of the body length (F-104: 0.40)."),
    "cs_le_sweep": (_CS["le_sweep_deg"], "deg",
                    "Chosen: F-104 leading-edge sweep of about 26.5 deg (from memory; structural model's "
                    "value); the trailing edge then sweeps forward 14.5 deg."),
    "cs_hinge": ("area centroid", "-",
                 "Chosen: each all-movable surface turns about a spanwise axis (perpendicular to the root chord, "
                 "in the chord plane) through the chordwise area centroid of the planform (%.4f m aft of the "
                 "root leading edge, plate.cruiser_hinge_from_le), where linear supersonic (Ackeret) theory "
                 "puts the centre of pressure, so hinge moments stay small; the structural model is clamped "
                 "about the same point." % cruiser_hinge_from_le()),
    "cs_le_radius": (0.002, "m", "Chosen: leading-edge radius for the control-surface leading-edge heating stations."),
    "cs_root_gap": (0.03, "m", "Chosen: clearance between each surface's root cap and the body (> root half "
                               "thickness x sin of the dihedral or cant, so deflected surfaces stay clear)."),
    "elevon_root_le_x": (26.0, "m", "Chosen: elevon root leading edge 26 m aft of the nose (root trailing edge 30.0 m, "
                                    "0.4 m ahead of the body's trailing edge)."),
    "elevon_dihedral": (5.0, "deg", "Chosen: 'nearly horizontal' (5.1.2): 5 deg dihedral, tips up."),
    "elevon_height": ("mid side wall at the hinge", "-",
                      "Chosen: the elevon chord plane sits at mid-height of the body side wall at the hinge station; "
                      "the root is beside the side wall (y = +-(w/2 + gap))."),
    "rudder_root_y": (2.4, "m", "Chosen: rudder roots 0.6 m inboard of the body edge on the upper surface."),
    "rudder_root_le_x": (26.0, "m", "Chosen: as the elevons."),
    "rudder_cant": (10.0, "deg", "Chosen: 'nearly vertical' (5.1.2): canted 10 deg outboard from the upper-surface normal."),
    "rudder_chord_line": ("parallel to the upper surface", "-",
                          "Chosen: root chord parallel to the 3 deg upper surface, so the root gap is uniform."),
    "moment_reference": ("estimated centre of gravity", "-",
                         "x from Table 5.1's mass distribution: (838 * 15.2 * 7.6 + 1250 * 15.2 * 22.8) / "
                         "(838 * 15.2 + 1250 * 15.2) = 16.70 m aft of the nose; z at mid-height of the section there."),
    "reference_area": ("planform L x w", "m^2", "Chosen: body planform area 30.4 m x 6 m (the seed states none)."),
    "panel_fraction_control_surfaces": (0.3, "-", "Chosen: 30 % of the panels on the four control surfaces."),
}

#: component datasets (one aero FMU each) as lists of groups
COMPONENTS = {
    "body": ["forebody", "aftbody", "engine", "inlet", "nozzle_exit", "nozzle_ramp"],
    "elevon_l": ["elevon_l"], "elevon_r": ["elevon_r"],
    "rudder_l": ["rudder_l"], "rudder_r": ["rudder_r"],
    "vehicle": ["forebody", "aftbody", "engine", "inlet", "nozzle_exit", "nozzle_ramp",
                "elevon_l", "elevon_r", "rudder_l", "rudder_r"],
}


def _c(name):
    return CHOICES[name][0]


def profile() -> dict:
    """The side profile in (x_nose aft, z_up) with every derived number: break points, heights,
    the derived aft ramp angle, the lengths used for the running lengths."""
    L_f, L_a = SEED["forebody_length"][0], SEED["aftbody_length"][0]
    L = L_f + L_a
    tU = _D(_c("upper_surface_angle"))
    t1, t2 = _D(_c("ramp1_angle")), _D(_c("ramp2_angle"))
    x_r = _c("ramp1_length")
    x_i = _c("inlet_x")
    x_e = x_i + _c("engine_length")
    z_r = -x_r * math.tan(t1)
    z_ri = z_r - (x_i - x_r) * math.tan(t2)             # end of the second ramp (top of capture face)
    z_c = z_ri - _c("inlet_height")                      # cowl
    z_n = z_c + _c("nozzle_exit_height")                 # start of the expansion ramp
    z_t = L * math.tan(tU)                               # trailing edge
    t_aft = math.atan((z_t - z_n) / (L - x_e))
    s_r = x_r / math.cos(t1)
    s_i = s_r + (x_i - x_r) / math.cos(t2)
    mu_f, mu_a = SEED["forebody_mass_per_length"][0], SEED["aftbody_mass_per_length"][0]
    x_cg = (mu_f * L_f * 0.5 * L_f + mu_a * L_a * (L_f + 0.5 * L_a)) / (mu_f * L_f + mu_a * L_a)
    return {"L": L, "L_fore": L_f, "x_r": x_r, "x_i": x_i, "x_e": x_e, "z_r": z_r, "z_ri": z_ri,
            "z_c": z_c, "z_n": z_n, "z_t": z_t, "tau_U": tU, "tau_1": t1, "tau_2": t2, "tau_aft": t_aft,
            "s_ramp_break": s_r, "s_inlet": s_i, "width": _c("body_width"), "x_cg": x_cg}


def _z_up(x, P):
    return x * math.tan(P["tau_U"])


def _z_low_main(x, P):
    """Lower line of the fuselage proper: ramps, then the engine top (internal), then the ramp."""
    x = np.asarray(x, dtype=float)
    z1 = -x * math.tan(P["tau_1"])
    z2 = P["z_r"] - (x - P["x_r"]) * math.tan(P["tau_2"])
    z3 = P["z_ri"] + (x - P["x_i"]) * (P["z_n"] - P["z_ri"]) / (P["x_e"] - P["x_i"])
    z4 = P["z_n"] + (x - P["x_e"]) * math.tan(P["tau_aft"])
    z = np.where(x <= P["x_r"], z1, np.where(x <= P["x_i"], z2, np.where(x <= P["x_e"], z3, z4)))
    # the trailing edge closes exactly
    return np.where(x >= P["L"], _z_up(P["L"], P), z)


def centre_of_gravity() -> tuple:
    """The estimated centre of gravity in body axes (CHOICES ``moment_reference``): x from
    Table 5.1's mass per length, z at mid-height of the section there; the aero datasets'
    moment reference, the 6-DOF body's origin and the propulsion FMU's lever arms."""
    P = profile()
    x_cg = P["x_cg"]
    z_cg = 0.5 * (float(_z_low_main(x_cg, P)) + _z_up(x_cg, P))
    return tuple(float(c) for c in _to_body(x_cg, 0.0, z_cg))


def _to_body(xn, y, zu):
    """(x_nose aft, y right, z up) -> body axes (x forward, y right, z down)."""
    return np.stack(np.broadcast_arrays(-np.asarray(xn, float), np.asarray(y, float),
                                        -np.asarray(zu, float)), axis=-1)


def _segment_nodes(breaks, h):
    xs = [np.array([breaks[0]])]
    for a, b in zip(breaks[:-1], breaks[1:]):
        n = max(2, int(round((b - a) / h)))
        xs.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(xs)


def _body_plan(h, P):
    w = P["width"]
    X = _segment_nodes([0.0, P["x_r"], P["x_i"], P["L_fore"], P["x_e"], P["L"]], h)
    ny = max(8, 4 * int(round(w / h / 4.0)))
    xs = np.linspace(0.0, P["L"], 2001)
    mean_h = np.trapezoid(_z_up(xs, P) - _z_low_main(xs, P), xs) / P["L"]
    nz = max(2, int(round(mean_h / h)))
    m = max(2, int(round(0.5 * (_c("inlet_height") + _c("nozzle_exit_height")) / h)))
    NX = len(X) - 1
    NXf = int(np.searchsorted(X, P["x_i"]))
    NXe = int(np.searchsorted(X, P["x_e"])) - NXf
    NXa = NX - NXf - NXe
    count = (2 * NX * ny + 2 * NXf * ny + 2 * NXa * ny + 2 * NXe * ny + 4 * ny * m
             + 2 * (2 * NX * nz - 2 * nz) + 2 * 2 * NXe * m)
    return X, ny, nz, m, count


def cruiser_mesh(n_panels_target: int = 20000) -> PanelMesh:
    """The AFRL ISR cruiser outer mold line as a closed, outward-oriented triangle mesh.

    Groups: ``forebody`` and ``aftbody`` (upper surface, underside ramps and side walls ahead of
    and behind the 15.2 m joint), ``engine`` (cowl and engine side walls), ``inlet`` (capture
    face) and ``nozzle_exit`` (exit face) -- both flow-through closures --, ``nozzle_ramp``
    (the expansion ramp behind the nozzle exit, wetted by the exhaust), ``elevon_l``,
    ``elevon_r``, ``rudder_l``, ``rudder_r``.  Hinges for the four surfaces (spanwise axes
    through the planform area centroid; positive deflection right-handed about the axis; both
    elevon axes point to +y, so positive is trailing edge down on either side; both rudder
    axes point from tip to root, down into the body, so positive is trailing edge left).  The
    mesh is mirror-symmetric in y.  Control surfaces are separate closed shells (all-movable, on
    shafts that are not meshed).

    Stations (running length from the nose leading edge along the surface; from the cowl lip on
    the engine; along the internal flow path for the expansion ramp; from each control
    surface's leading edge): ``nose_le_eJ`` (leading-edge strip, 4 spanwise bins),
    ``fore_up_xK_eJ`` (8 x 4), ``fore_lo_xK_eJ`` (6 x 4), ``aft_up_xK_eJ`` (6 x 4),
    ``aft_ramp_xK_eJ`` (5 x 4), ``cowl_xK_eJ`` (3 x 4), ``side_{r,l}_xK`` (8 per side),
    ``engine_side_{r,l}_xK`` (2 per side) and per control surface ``NAME_le_sJ`` (3) and
    ``NAME_{p,n}_sJ_cI`` (3 x 3 per face; ``p`` is the face toward +x_hat x span_hat on the right
    surfaces and its mirror image on the left: the lower face of both elevons, the outboard
    face of both rudders).
    """
    n_target = int(n_panels_target)
    if n_target < 1500:
        raise ValueError("n_panels_target below 1500 cannot hold the station layout")
    P = profile()
    w = P["width"]
    f_cs = _c("panel_fraction_control_surfaces")
    c_r, c_t, b = _c("cs_root_chord"), _c("cs_tip_chord"), _c("cs_span")
    aspect_cs = b / (0.5 * (c_r + c_t))
    n_body = (1.0 - f_cs) * n_target
    # body spacing: the exact count is a step function of h (ny, nz, rows jump), so scan h
    # around the area estimate and keep the closest; the control surfaces take the remainder
    h0 = math.sqrt(2.0 * 2.5 * P["L"] * w / n_body)
    best = min((abs(_body_plan(h, P)[-1] - n_body), h) for h in h0 * np.geomspace(0.6, 1.6, 121))
    X, ny, nz, m, count = _body_plan(best[1], P)
    nc, ns = size_diamond(max(n_target - count, 600) / 4.0, aspect=aspect_cs, nc_min=6, ns_min=3)

    asm = GridAssembler()
    half = np.linspace(0.0, 0.5 * w, ny // 2 + 1)
    Y = np.concatenate([-half[::-1], half[1:]])       # exactly mirror-symmetric
    yc = 0.5 * (Y[1:] + Y[:-1])
    XC = 0.5 * (X[1:] + X[:-1])
    col = np.arange(len(X) - 1)
    i_f = int(np.searchsorted(X, P["x_i"]))           # column index of the inlet
    i_e = int(np.searchsorted(X, P["x_e"]))
    i_j = int(np.searchsorted(X, P["L_fore"]))
    fore = XC < P["L_fore"]

    def surf(xcols, zfun, tag_fore, tag_aft, blk, cols):
        """Grid over (x columns, Y) at z = zfun(x); tag by the column's side of the joint."""
        xg = X[xcols[0]:xcols[1] + 1]
        Pg = _to_body(xg[:, None], Y[None, :], zfun(xg)[:, None] + 0.0 * Y[None, :])
        cc = cols[xcols[0]:xcols[1]]
        diag = np.broadcast_to(yc[None, :] > 0.0, (len(xg) - 1, ny))
        ff = fore[xcols[0]:xcols[1]]
        for tag, sel in ((tag_fore, ff), (tag_aft, ~ff)):
            if not sel.any():
                continue
            k0, k1 = np.flatnonzero(sel)[[0, -1]]
            asm.add(Pg[k0:k1 + 2], tag, diag_ac=diag[k0:k1 + 1], blk=blk,
                    col=cc[k0:k1 + 1, None] + 0 * yc[None, :], eta=yc[None, :] + 0 * cc[k0:k1 + 1, None])

    NX = len(X) - 1
    surf((0, NX), lambda x: _z_up(x, P), "forebody", "aftbody", 0, col)             # upper
    surf((0, i_f), lambda x: _z_low_main(x, P), "forebody", "aftbody", 1, col)       # ramps
    surf((i_e, NX), lambda x: _z_low_main(x, P), "nozzle_ramp", "nozzle_ramp", 2, col)  # exp. ramp
    surf((i_f, i_e), lambda x: np.full_like(x, P["z_c"]), "engine", "engine", 3, col)  # cowl
    # inlet capture face and nozzle exit face: (Y, rows from the cowl up)
    zeta = np.linspace(0.0, 1.0, m + 1)
    for x0, tag, blk in ((P["x_i"], "inlet", 4), (P["x_e"], "nozzle_exit", 5)):
        zr = P["z_c"] + zeta * (float(_z_low_main(x0, P)) - P["z_c"])
        Pg = _to_body(np.full((ny + 1, m + 1), x0), Y[:, None], zr[None, :])
        asm.add(Pg, tag, diag_ac=np.broadcast_to(yc[:, None] > 0.0, (ny, m)), blk=blk,
                eta=yc[:, None] + 0 * zeta[None, :-1])
    # side walls: main band (fuselage) and engine band, right side then its exact mirror
    eta_k = np.linspace(0.0, 1.0, nz + 1)
    zl = _z_low_main(X, P)
    zu = _z_up(X, P)
    Zm = zl[:, None] + eta_k[None, :] * (zu - zl)[:, None]
    Xe = X[i_f:i_e + 1]
    Ze = P["z_c"] + zeta[None, :] * (_z_low_main(Xe, P) - P["z_c"])[:, None]
    for sgn in (1.0, -1.0):
        Pm = _to_body(X[:, None] + 0 * eta_k[None, :], sgn * 0.5 * w, Zm)
        for tag, sel in (("forebody", fore), ("aftbody", ~fore)):
            k0, k1 = np.flatnonzero(sel)[[0, -1]]
            asm.add(Pm[k0:k1 + 2], tag, diag_ac=True, blk=6, side=sgn,
                    col=col[k0:k1 + 1, None] + 0 * eta_k[None, :-1])
        Pe = _to_body(Xe[:, None] + 0 * zeta[None, :], sgn * 0.5 * w, Ze)
        asm.add(Pe, "engine", diag_ac=True, blk=7, side=sgn,
                col=col[i_f:i_e, None] + 0 * zeta[None, :-1])

    # control surfaces, right side built, left side its mirror image
    tc = SEED["control_surface_thickness_ratio"][0]
    sweep = _D(_c("cs_le_sweep"))
    gap = _c("cs_root_gap")
    S = np.array([1.0, -1.0, 1.0])
    ex = np.array([1.0, 0.0, 0.0])
    cs = {}
    # elevon
    gam = _D(_c("elevon_dihedral"))
    xle = _c("elevon_root_le_x")
    x_cent = cruiser_hinge_from_le()                  # the pivot, shared with the structural model
    xh = xle + x_cent
    z_e = 0.5 * (float(_z_low_main(xh, P)) + _z_up(xh, P))
    e_c = -ex
    e_s = np.array([0.0, math.cos(gam), -math.sin(gam)])
    O = _to_body(xle, 0.5 * w + gap, z_e)
    frames = {"elevon_r": (O, e_c, e_s)}
    # rudder: chord along the upper surface, span canted outboard from its normal
    kap = _D(_c("rudder_cant"))
    tU = P["tau_U"]
    e_c = np.array([-math.cos(tU), 0.0, -math.sin(tU)])
    n_u = np.array([math.sin(tU), 0.0, -math.cos(tU)])            # upper-surface normal, body axes
    e_s = math.cos(kap) * n_u + math.sin(kap) * np.array([0.0, 1.0, 0.0])
    xr = _c("rudder_root_le_x")
    O = _to_body(xr, _c("rudder_root_y"), _z_up(xr, P)) + gap * n_u
    frames["rudder_r"] = (O, e_c, e_s)
    hinges = {}
    shell = 0
    for right, (O, e_c, e_s) in frames.items():
        e_t = np.cross(ex, e_s) if abs(np.dot(ex, e_s)) < 0.9 else np.cross(e_c, e_s)
        e_t = e_t - np.dot(e_t, e_c) * e_c
        e_t /= np.linalg.norm(e_t)
        left = right[:-1] + "l"
        for name, o, ec, es, et in ((right, O, e_c, e_s, e_t), (left, O * S, e_c * S, e_s * S, e_t * S)):
            shell += 1
            cs[name] = diamond_surface(asm, name, o, ec, es, et, c_r, c_t, b, sweep, tc, nc, ns, shell=shell)
            # hinge axes follow aircraft sign conventions: both elevon axes point to +y (positive
            # = trailing edge down), both rudder axes point from the tip toward the root, down
            # into the body (positive = trailing edge left)
            axis = es * np.sign(es[1]) if name.startswith("elevon") else -es
            hinges[name] = (o + x_cent * ec, axis)

    verts, tris, tags, attrs = asm.build(tol=1e-9)
    groups = {name: np.flatnonzero(tags == k) for k, name in enumerate(asm.tag_names)}
    mesh = PanelMesh(verts, tris, groups, hinges, [], {}, name="AFRL ISR cruiser")

    # ------------------------------------------------------------------ stations
    cen = mesh.centroids()
    area = mesh.areas()
    xn = -cen[:, 0]
    blk = attrs["blk"]
    run = np.full(mesh.n_triangles, np.nan)
    s_low = np.where(xn <= P["x_r"], xn / math.cos(P["tau_1"]),
                     P["s_ramp_break"] + (xn - P["x_r"]) / math.cos(P["tau_2"]))
    run = np.where(blk == 0, xn / math.cos(tU), run)
    run = np.where(blk == 1, s_low, run)
    run = np.where(blk == 2, P["s_inlet"] + (P["x_e"] - P["x_i"]) + (xn - P["x_e"]) / math.cos(P["tau_aft"]), run)
    run = np.where((blk == 3) | (blk == 7), xn - P["x_i"], run)
    run = np.where(blk == 6, xn, run)
    stations: list[Station] = []

    def add(name, idx, kind, r, radius_=0.0, sweep_=0.0):
        idx = np.asarray(idx, dtype=np.int64)
        if idx.size == 0:
            raise RuntimeError(f"station {name} is empty (resolution too low)")
        wts = area[idx]
        stations.append(Station(name, idx, float(np.sum(r[idx] * wts) / np.sum(wts)), kind, radius_, sweep_))

    colv = attrs["col"]
    eta = attrs["eta"]
    e_edges = Y[snap_edges(Y, np.linspace(-0.5 * w, 0.5 * w, 5))]
    ebin = np.clip(np.searchsorted(e_edges, eta, side="right") - 1, 0, 3)

    def xbins(c0, c1, nb):
        """Column-index bin edges between columns c0 and c1 (exclusive end), nb bins."""
        return c0 + snap_edges(X[c0:c1 + 1], np.linspace(X[c0], X[c1], nb + 1))

    ile = np.flatnonzero(((blk == 0) | (blk == 1)) & (colv == 0))
    for j in range(4):
        add(f"nose_le_e{j}", ile[ebin[ile] == j], "leading_edge", run, _c("nose_le_radius"), 0.0)
    plan = (("fore_up", 0, 1, i_j, 8), ("fore_lo", 1, 1, i_f, 6), ("aft_up", 0, i_j, NX, 6),
            ("aft_ramp", 2, i_e, NX, 5), ("cowl", 3, i_f, i_e, 3))
    for lab, bk, c0, c1, nb in plan:
        edges = xbins(c0, c1, nb)
        for k in range(nb):
            for j in range(4):
                sel = np.flatnonzero((blk == bk) & (colv >= edges[k]) & (colv < edges[k + 1]) & (ebin == j))
                add(f"{lab}_x{k}_e{j}", sel, "surface", run)
    side = attrs["side"]
    for sgn, sl in ((1.0, "r"), (-1.0, "l")):
        for c0, c1, k0 in ((0, i_j, 0), (i_j, NX, 4)):
            edges = xbins(c0, c1, 4)
            for k in range(4):
                sel = np.flatnonzero((blk == 6) & (side == sgn) & (colv >= edges[k]) & (colv < edges[k + 1]))
                add(f"side_{sl}_x{k0 + k}", sel, "surface", run)
        edges = xbins(i_f, i_e, 2)
        for k in range(2):
            sel = np.flatnonzero((blk == 7) & (side == sgn) & (colv >= edges[k]) & (colv < edges[k + 1]))
            add(f"engine_side_{sl}_x{k}", sel, "surface", run)
    u_nodes = np.linspace(0.0, 1.0, nc + 1)
    s_nodes = np.linspace(0.0, b, ns + 1)
    s_edges = snap_edges(s_nodes, np.linspace(0.0, b, 4))
    c_edges = snap_edges(u_nodes[1:], np.array([u_nodes[1], 1 / 3, 2 / 3, 1.0])) + 1
    for name in ("elevon_l", "elevon_r", "rudder_l", "rudder_r"):
        g = groups[name]
        ic, js, sd = attrs["ic"][g], attrs["js"][g], attrs["side"][g]
        r = np.full(mesh.n_triangles, np.nan)
        r[g] = attrs["u"][g] * (c_r + (c_t - c_r) * attrs["s"][g] / b)
        for j in range(3):
            inspan = (js >= s_edges[j]) & (js < s_edges[j + 1]) & (sd != 0)
            add(f"{name}_le_s{j}", g[inspan & (ic == 0)], "leading_edge", r, _c("cs_le_radius"), sweep)
            for sv, lab in ((1.0, "p"), (-1.0, "n")):
                for kc in range(3):
                    sel = inspan & (sd == sv) & (ic >= c_edges[kc]) & (ic < c_edges[kc + 1])
                    add(f"{name}_{lab}_s{j}_c{kc}", g[sel], "surface", r)
    mesh.stations = stations

    x_cg = P["x_cg"]
    tip = float(np.abs(mesh.vertices[np.unique(mesh.triangles[groups["elevon_r"]])][:, 1]).max())
    mesh.reference = {
        "vehicle": "AFRL ISR cruiser (seed section 5.1)",
        "frame": ("body axes: x forward (parallel to the engine cowl), y right, z down; origin at the leading "
                  "edge on the plane of symmetry; a point x_nose m aft of the nose is at x = -x_nose"),
        "area": P["L"] * w,
        "area_is": "body planform area, length 30.4 m x width %.2f m (chosen; the seed states none)" % w,
        "length": P["L"],
        "length_is": "body length, forebody + aftbody 15.2 + 15.2 m (seed Table 5.1)",
        "span": 2.0 * tip,
        "span_is": "elevon tip to elevon tip",
        "moment_point": list(centre_of_gravity()),
        "moment_point_is": ("estimated centre of gravity: x from Table 5.1's mass per length (%.3f m aft of the "
                            "nose), z at mid-height of the section there" % x_cg),
        "hinge_sign": ("positive deflection = right-handed rotation about the hinge axis: elevon axes +y "
                       "(trailing edge down), rudder axes tip-to-root into the body (trailing edge left)"),
        "profile": {k: float(v) for k, v in P.items()},
        "grid": {"columns": int(len(X) - 1), "ny": int(ny), "nz": int(nz), "engine_rows": int(m),
                 "cs_nc": int(nc), "cs_ns": int(ns), "n_panels_target": n_target},
        "components": COMPONENTS,
    }
    mesh.check_tags()
    return mesh
