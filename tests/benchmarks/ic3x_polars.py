"""IC3X lift and drag polars at Mach 6.5 and the rigid cruise trim at Mach 6, 22.9 km (seed 6.2.2).

Run as ``python tests/benchmarks/ic3x_polars.py`` from the repository (not collected by pytest;
``tests/physics/test_panel_aero.py`` imports :func:`trim` from here and runs it on a coarse mesh).

What it does
------------
1. Polars: shock-expansion (``panel_aero.SHOCK_EXPANSION``, steady, so the piston correction is
   zero) on the 20k-panel IC3X mesh (x fins) at Mach 6.5 for alpha = -10 .. 10 deg; C_L, C_D and
   C_m about the nose and about the CG, all on the mesh's reference area pi R^2 = 0.0996 m^2
   (the seed states none) and length 3.56 m.  Plotted into ``results/aero/ic3x_polars_m6p5.png``
   beside the seed's fits (6.18), (6.19).
2. Trim: steady level flight of the rigid vehicle at Mach 6, 22.9 km (1976 atmosphere), end of
   cruise (seed Figure 6.15), i.e. the "reserve fuel only" column of seed Table 5.3: m = 307 kg,
   CG 2.06 m aft of the nose (``MASS_PROPERTIES``, builders/ic3x_flight.py), the mass the
   terminal-phase systems fly with (their ``TRIM_TERMINAL``).  Unknowns alpha, the symmetric fin deflection delta and the thrust
   T (along body x through the CG); equations: body-axis force balance in x and z and the
   pitching moment about the CG, solved together by ``scipy.optimize.root``.  Printed beside
   the seed's alpha = 2.3 deg, delta = -0.46 deg, T = 958 N, with sensitivities (mesh, local
   gravity, 75 kft = 22.86 km, fully fuelled mass).  The sectional lift and drag along the body
   at the trim (the content of seed Figure 6.15) go into ``results/aero/ic3x_trim_distribution.png``.

Conventions
-----------
Body axes x forward, y right, z down, origin at the nose (power-law apex).  Level flight with
flight-path angle 0, so the pitch attitude equals alpha and gravity in body axes is
``m g (-sin a, 0, cos a)``.  The residuals are the seed's (6.11)-(6.13) written in these axes:

    F_x,aero + T - m g sin a = 0,   F_z,aero + m g cos a = 0,   M_y,aero(CG) = 0

(the seed's (6.8) prints ``T = D + m g cos(alpha)``; its (6.11) has the sin, which is the
correct weight component along the body axis, and is what is used).

Symmetric fin deflection ``delta`` (the seed: "applied to each fin symmetrically across the plane
of symmetry"): fins 1 and 2 (y > 0) rotate by +delta about their hinge axes (radially outward,
right-handed), fins 3 and 4 (y < 0) by -delta, their mirror images.  With these signs
**positive delta moves every trailing edge down** (+z), which adds lift at the tail and a
nose-down moment: the conventional elevator sign (checked in test_panel_aero.py).
The seed does not state its sign convention.

The seed's fits, as printed (alpha not stated in unit)::

    C_L = 2.603e-1 a^5 - 4.456e-5 a^3 + 1.504e-9 a                      (6.18)
    C_D = 8.478e-2 a^6 + 5.450e-3 a^4 - 4.908e-7 a^2 + 3.482e-2         (6.19)

Read literally they cannot describe the polar (with a in rad C_L(10 deg) = 4e-5).  The one
reading used, "reading R", and the reference area it is compared on (pi R^2) are stated once,
in ``builders/geometry/ic3x.py``: ``INTERPRETATIONS['seed_polar_fits']`` (the coefficients in
ascending powers under descending labels, alpha in deg, the impossible a^6 term of (6.19)
dropped) and ``INTERPRETATIONS['reference_area']`` (what our C_D0 and lift slope are against
it).  The script reports, beside them, the area ratio that would make our lift equal to
reading R, and our C_D0 on that area, which shows that no other reference area reconciles both.
"""
from __future__ import annotations

import argparse
import math
import pathlib
import time

import numpy as np
from scipy import optimize

from hsv_cosim.builders.geometry import ic3x, ic3x_mesh
from hsv_cosim.builders.ic3x_flight import MASS_PROPERTIES, SEED_TRIM, TRIM_FULL, TRIM_TERMINAL
from hsv_cosim.fmus.physics import panel_aero as pa
from hsv_cosim.fmus.physics.atmosphere import R0_GEOPOTENTIAL, us1976

REPO = pathlib.Path(__file__).resolve().parents[2]
OUT_DIR = REPO / "results" / "aero"

G0 = 9.80665
GAMMA = 1.4
# SEED_TRIM (seed Figure 6.15), the mass properties (seed Table 5.3) and our trims are the vehicle's
# definition, builders/ic3x_flight.py
SEED_TRIM_MACH, SEED_TRIM_ALT = 6.0, 22.9e3
#: fin -> sign of its rotation for a symmetric (pitch) deflection, see the module docstring
PITCH_SIGNS = {"fin1": 1.0, "fin2": 1.0, "fin3": -1.0, "fin4": -1.0}
#: (mass kg, CG m aft of the nose) of seed Table 5.3's columns
RESERVE, FULL = (MASS_PROPERTIES[k][:2] for k in ("reserve_fuel", "fully_fueled"))


# ----------------------------------------------------------------------------- seed fits
def seed_fit_literal(alpha_rad):
    """(6.18), (6.19) exactly as printed, alpha in rad."""
    a = np.asarray(alpha_rad, dtype=float)
    cl = 2.603e-1 * a ** 5 - 4.456e-5 * a ** 3 + 1.504e-9 * a
    cd = 8.478e-2 * a ** 6 + 5.450e-3 * a ** 4 - 4.908e-7 * a ** 2 + 3.482e-2
    return cl, cd


def seed_fit_reading_r(alpha_deg):
    """(6.18), (6.19) as ``ic3x.INTERPRETATIONS['seed_polar_fits']`` reads them: coefficients
    in ascending powers, alpha in deg, the impossible a^6 term of (6.19) dropped."""
    fits = ic3x.INTERPRETATIONS["seed_polar_fits"][0]
    a = np.asarray(alpha_deg, dtype=float)
    cl = sum(c * a ** k for k, c in fits["CL"].items())
    cd = sum(c * a ** k for k, c in fits["CD"].items())
    return cl, cd


# ----------------------------------------------------------------------------- helpers
def fin_vertex_sets(mesh):
    """{fin: vertex indices}; raises if a fin shares a vertex with another group (a rigid
    rotation of the fin would then drag the body surface with it)."""
    out = {}
    for fin in PITCH_SIGNS:
        own = np.unique(mesh.triangles[mesh.groups[fin]])
        others = np.unique(mesh.triangles[np.setdiff1d(np.arange(mesh.n_triangles), mesh.groups[fin])])
        if np.intersect1d(own, others).size:
            raise ValueError(f"{fin} shares vertices with the rest of the mesh")
        out[fin] = own
    return out


def deflect_fins(mesh, delta, signs=PITCH_SIGNS, vertex_sets=None):
    """Vertices with every fin in ``signs`` rotated by ``sign * delta`` [rad] about its hinge."""
    vs = fin_vertex_sets(mesh) if vertex_sets is None else vertex_sets
    v = mesh.vertices.copy()
    for fin, s in signs.items():
        point, axis = mesh.hinges[fin]
        v[vs[fin]] = pa.rodrigues(mesh.vertices[vs[fin]], point, axis, s * delta)
    return v


def local_gravity(z):
    """g0 (r0 / (r0 + z))^2 with the 1976 standard's effective Earth radius r0."""
    return G0 * (R0_GEOPOTENTIAL / (R0_GEOPOTENTIAL + z)) ** 2


def trim(mesh, mach=SEED_TRIM_MACH, altitude=SEED_TRIM_ALT, mass=RESERVE[0], x_cg=RESERVE[1],
         g=G0, method=pa.SHOCK_EXPANSION, guess=(math.radians(2.0), 0.0, 0.3), xtol=1e-12):
    """Rigid steady level-flight trim: alpha, symmetric fin deflection delta [rad] and thrust T [N].

    Solved with ``scipy.optimize.root`` (MINPACK hybrd) in the scaled unknowns
    (alpha, delta, T / W) on the scaled residuals (F_x/W, F_z/W, M_y,CG/(W l)).
    Returns a dict with the solution, the residuals in N and N m, the function count and
    the aerodynamic loads at the trim.
    """
    atm = us1976(altitude)
    weight = mass * g
    cg = np.array([-x_cg, 0.0, 0.0])
    length = float(mesh.reference["length"])
    vsets = fin_vertex_sets(mesh)

    def aero(a, d):
        return pa.loads(deflect_fins(mesh, d, vertex_sets=vsets), mesh.triangles, mach=mach,
                        p_inf=atm.p, alpha=a, beta=0.0, method=method, ref_point=cg)

    def residual(x):
        a, d, t = x
        ld = aero(a, d)
        return np.array([(ld.force[0] + t * weight - weight * math.sin(a)) / weight,
                         (ld.force[2] + weight * math.cos(a)) / weight,
                         ld.moment[1] / (weight * length)])

    t0 = time.perf_counter()
    sol = optimize.root(residual, np.asarray(guess, dtype=float), method="hybr",
                        options={"xtol": xtol})
    elapsed = time.perf_counter() - t0
    a, d, t = sol.x
    ld = aero(a, d)
    thrust = t * weight
    qbar = 0.5 * GAMMA * atm.p * mach * mach
    coef = pa.coefficients(ld.force, ld.moment, a, 0.0, qbar, mesh.reference["area"],
                           length, mesh.reference["span"])
    return {"success": bool(sol.success), "message": sol.message, "nfev": int(sol.nfev),
            "seconds": elapsed, "alpha": a, "delta": d, "thrust": thrust,
            "alpha_deg": math.degrees(a), "delta_deg": math.degrees(d),
            "residual_N": np.array([ld.force[0] + thrust - weight * math.sin(a),
                                    ld.force[2] + weight * math.cos(a)]),
            "residual_Nm": float(ld.moment[1]), "loads": ld, "weight": weight, "qbar": qbar,
            "atmosphere": atm, "cg": cg, "coefficients": coef, "n_panels": mesh.n_triangles}


def polars(mesh, mach, alphas_deg, x_cg=RESERVE[1], method=pa.SHOCK_EXPANSION):
    """C_L, C_D, C_m (nose) and C_m (CG) on the mesh's reference area and length."""
    s, c, b = mesh.reference["area"], mesh.reference["length"], mesh.reference["span"]
    qbar = 0.5 * GAMMA * mach * mach  # p_inf = 1: inviscid coefficients do not depend on it
    cg = np.array([-x_cg, 0.0, 0.0])
    out = {k: [] for k in ("CL", "CD", "Cm_nose", "Cm_cg", "CY", "Cl", "Cn")}
    for ad in alphas_deg:
        a = math.radians(ad)
        ld = pa.loads(mesh.vertices, mesh.triangles, mach=mach, p_inf=1.0, alpha=a, beta=0.0,
                      method=method)
        co = pa.coefficients(ld.force, ld.moment, a, 0.0, qbar, s, c, b)
        m_cg = pa.transfer_moment(ld.moment, ld.force, np.zeros(3), cg)
        for k in ("CL", "CD", "CY", "Cl", "Cn"):
            out[k].append(co[k])
        out["Cm_nose"].append(co["Cm"])
        out["Cm_cg"].append(m_cg[1] / (qbar * s * c))
    return {k: np.array(v) for k, v in out.items()}


def section_distribution(mesh, loads, alpha, n_bins=60):
    """Lift and drag per unit body length [N/m] along the body (distance from the nose).

    Each panel's wind-axis force is spread uniformly over the axial extent of its corners and
    integrated into the bins exactly (binning centroids aliases with the ring spacing); panels
    without axial extent (the flat base) are returned apart: ``(x, lift, drag, base_lift,
    base_drag)``, the last two in N.
    """
    fw = loads.panel_forces @ pa.wind_axes(alpha, 0.0).T
    xs = -mesh.vertices[mesh.triangles][:, :, 0]
    lo, hi = xs.min(axis=1), xs.max(axis=1)
    flat = hi - lo < 1e-9
    edges = np.linspace(0.0, mesh.reference["length"], n_bins + 1)
    lo_, hi_ = lo[~flat, None], hi[~flat, None]
    share = np.clip(np.minimum(hi_, edges[None, 1:]) - np.maximum(lo_, edges[None, :-1]), 0.0, None)
    share /= (hi_ - lo_)
    dx = np.diff(edges)
    lift = (-fw[~flat, 2]) @ share / dx
    drag = (-fw[~flat, 0]) @ share / dx
    return (0.5 * (edges[1:] + edges[:-1]), lift, drag, float(-fw[flat, 2].sum()),
            float(-fw[flat, 0].sum()))


# ----------------------------------------------------------------------------- main
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--panels", type=int, default=20000, help="panel target of the polar mesh")
    ap.add_argument("--out", type=pathlib.Path, default=OUT_DIR)
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args(argv)

    mesh = ic3x_mesh(args.panels)
    alphas = np.arange(-10.0, 10.0 + 1e-9, 1.0)
    pol = polars(mesh, 6.5, alphas)
    cl_lit, cd_lit = seed_fit_literal(np.radians(alphas))
    cl_r, cd_r = seed_fit_reading_r(alphas)
    print(f"IC3X, {mesh.n_triangles} panels, shock-expansion, Mach 6.5; S_ref = "
          f"{mesh.reference['area']:.5f} m^2 (pi R^2), l_ref = {mesh.reference['length']} m, "
          "C_m positive nose up")
    print(" alpha    CL       CD     Cm_nose  Cm_cg  | seed (6.18),(6.19) literal | reading R: CL     CD")
    for i, ad in enumerate(alphas):
        print(f"{ad:6.1f} {pol['CL'][i]:8.4f} {pol['CD'][i]:7.4f} {pol['Cm_nose'][i]:8.4f} "
              f"{pol['Cm_cg'][i]:7.4f} | {cl_lit[i]:10.3e} {cd_lit[i]:8.5f}      | "
              f"{cl_r[i]:8.4f} {cd_r[i]:7.4f}")
    pos = alphas > 0.5
    area_ratio = np.sum(pol["CL"][pos] * cl_r[pos]) / np.sum(cl_r[pos] ** 2)
    cla = np.polyfit(np.radians(alphas[np.abs(alphas) <= 2]), pol["CL"][np.abs(alphas) <= 2], 1)[0]
    fits = ic3x.INTERPRETATIONS["seed_polar_fits"][0]
    cla_deg = cla * math.pi / 180
    print(f"our C_L,alpha (|alpha| <= 2 deg) = {cla:.3f} /rad = {cla_deg:.4f} /deg, "
          f"{100 * (1 - cla_deg / fits['CL'][1]):.0f} % below reading R's {fits['CL'][1]} /deg "
          "(both on pi R^2)")
    print(f"least-squares C_L(ours) / C_L(reading R), alpha > 0: {area_ratio:.3f}  -> reading R "
          f"matches our lift if its reference area were {area_ratio * mesh.reference['area']:.4f} m^2")
    print(f"C_D0: ours {pol['CD'][alphas == 0][0]:.4f} (base {2 / (GAMMA * 6.5 ** 2):.4f} of it, "
          f"separated base p = 0); reading R {fits['CD'][0]} (the printed constant 3.482e-2 is "
          f"its a^6 term); on the area that matches the lift ours would be "
          f"{pol['CD'][alphas == 0][0] / area_ratio:.4f}")
    sym = max(np.max(np.abs(pol[k])) for k in ("CY", "Cl", "Cn"))
    print(f"max |C_Y|, |C_l|, |C_n| over the sweep: {sym:.1e} (beta = 0, mirror-symmetric mesh)")

    # trims
    print("\nRigid trim, Mach 6, 1976 atmosphere; unknowns alpha, delta (+ = trailing edges down), T")
    rows = []
    base = dict(mach=SEED_TRIM_MACH, altitude=SEED_TRIM_ALT, mass=RESERVE[0], x_cg=RESERVE[1],
                g=G0)
    cases = [(f"20k, 22.9 km, {RESERVE[0]:.0f} kg, CG {RESERVE[1]}, g0", args.panels, base)]
    for n in (5000, 80000):
        cases.append((f"{n // 1000}k mesh", n, base))
    cases.append(("local g at 22.9 km", args.panels, dict(base, g=local_gravity(SEED_TRIM_ALT))))
    cases.append(("75 kft = 22.86 km", args.panels, dict(base, altitude=22860.0)))
    cases.append((f"fully fuelled {FULL[0]:.0f} kg, CG {FULL[1]}", args.panels,
                  dict(base, mass=FULL[0], x_cg=FULL[1])))
    meshes = {args.panels: mesh}
    for label, n, kw in cases:
        m = meshes.setdefault(n, ic3x_mesh(n))
        r = trim(m, **kw)
        rows.append((label, r))
    r0 = rows[0][1]
    atm = r0["atmosphere"]
    print(f"22.9 km: T = {atm.T:.2f} K, p = {atm.p:.1f} Pa, rho = {atm.rho:.5f} kg/m^3, a = {atm.a:.2f} m/s,"
          f" V = {6 * atm.a:.1f} m/s, q = {r0['qbar']:.0f} Pa")
    print(f"{'case':38s} {'alpha deg':>9s} {'delta deg':>9s} {'T N':>8s}  residuals (N, N, N m)   nfev")
    print(f"{'seed Figure 6.15':38s} {SEED_TRIM['alpha_deg']:9.3f} {SEED_TRIM['delta_deg']:9.3f} "
          f"{SEED_TRIM['thrust_N']:8.1f}")
    for label, r in rows:
        print(f"{label:38s} {r['alpha_deg']:9.3f} {r['delta_deg']:9.3f} {r['thrust']:8.1f}  "
              f"{r['residual_N'][0]:.1e} {r['residual_N'][1]:.1e} {r['residual_Nm']:.1e}  {r['nfev']:3d}"
              f"{'' if r['success'] else '  NOT CONVERGED: ' + r['message']}")
    for name, tr, row in (("TRIM_TERMINAL", TRIM_TERMINAL, "first row, rounded: the aeroelastic "
                                                          "systems start from it"),
                          ("TRIM_FULL", TRIM_FULL, "the fully fuelled row, rounded")):
        print(f"{name + ' (builders/ic3x_flight.py)':38s} {tr['alpha_deg']:9.3f} "
              f"{tr['delta_deg']:9.3f} {tr['thrust']:8.1f}  ({row})")
    print(f"at the 20k trim: C_L = {r0['coefficients']['CL']:.4f}, C_D = {r0['coefficients']['CD']:.4f}, "
          f"L = {-(pa.wind_axes(r0['alpha'], 0) @ r0['loads'].force)[2]:.1f} N, "
          f"D = {-(pa.wind_axes(r0['alpha'], 0) @ r0['loads'].force)[0]:.1f} N, "
          f"W = {r0['weight']:.1f} N")

    if args.no_plot:
        return 0
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    args.out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.8))
    ax[0].plot(alphas, pol["CL"], "o-", label=f"ours, SE, {mesh.n_triangles} panels, S = pi R^2")
    ax[0].plot(alphas, cl_r, "s--", label="seed (6.18), reading R (alpha deg, ascending)")
    ax[0].plot(alphas, cl_r * area_ratio, ":", color="C1",
               label=f"reading R x {area_ratio:.3f} (area ratio fitted to our lift)")
    ax[0].plot(alphas, cl_lit, "x-", color="0.5", label="seed (6.18) as printed (alpha rad)")
    ax[0].set(xlabel="alpha [deg]", ylabel="C_L", title="IC3X lift, Mach 6.5")
    ax[1].plot(alphas, pol["CD"], "o-", label="ours, S = pi R^2")
    ax[1].plot(alphas, cd_r, "s--", label="seed (6.19), reading R (a^6 term dropped)")
    ax[1].plot(alphas, cd_r * area_ratio, ":", color="C1", label=f"reading R x {area_ratio:.3f}")
    ax[1].plot(alphas, cd_lit, "x-", color="0.5", label="seed (6.19) as printed (alpha rad)")
    ax[1].set(xlabel="alpha [deg]", ylabel="C_D", title="IC3X drag, Mach 6.5")
    ax[2].plot(pol["CD"], pol["CL"], "o-", label="ours")
    ax[2].plot(cd_r, cl_r, "s--", label="seed, reading R")
    ax[2].set(xlabel="C_D", ylabel="C_L", title="drag polar")
    for a_ in ax:
        a_.grid(True, alpha=0.3)
        a_.legend(fontsize=7)
    fig.tight_layout()
    p1 = args.out / "ic3x_polars_m6p5.png"
    fig.savefig(p1, dpi=120)
    plt.close(fig)

    x, lift, drag, base_l, base_d = section_distribution(mesh, r0["loads"], r0["alpha"])
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    ax.plot(x, lift, label="lift per unit length")
    ax.plot(x, drag, label="drag per unit length (flat base apart)")
    ax.axvline(RESERVE[1], color="0.5", ls=":", label=f"CG {RESERVE[1]} m")
    ax.set(xlabel="distance from the nose [m]", ylabel="N/m",
           title=(f"IC3X rigid trim, Mach 6, 22.9 km, {mesh.n_triangles} panels\n"
                  f"ours: alpha {r0['alpha_deg']:.2f} deg, delta {r0['delta_deg']:.2f} deg, "
                  f"T {r0['thrust']:.0f} N;  seed Fig. 6.15: 2.3 deg, -0.46 deg, 958 N"))
    ax.text(0.02, 0.6, f"base (separated, p = 0): drag {base_d:.0f} N, lift {base_l:.1f} N\n"
            f"total lift {np.sum(lift * np.diff(x)[0]) + base_l:.0f} N, W {r0['weight']:.0f} N",
            transform=ax.transAxes, fontsize=8)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    p2 = args.out / "ic3x_trim_distribution.png"
    fig.savefig(p2, dpi=120)
    plt.close(fig)
    print(f"\nwrote {p1.relative_to(REPO) if p1.is_relative_to(REPO) else p1}, "
          f"{p2.relative_to(REPO) if p2.is_relative_to(REPO) else p2}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
