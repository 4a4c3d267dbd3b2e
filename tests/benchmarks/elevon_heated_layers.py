"""Why the heated control surface loses about 1 % of its flutter margin where the seed loses
78 % (issue 14 item 3; seed 6.1.3). A diagnosis, not a test.

    python tests/benchmarks/elevon_heated_layers.py [--mach 3 4 5 6 8 10] [--times 0 25 50 100 150]

1. Layer temperatures against time: the elevon's FE conduction model (the ROM's training model,
   :func:`.thermal_vehicle.elevon.fe_run`) at mid-chord, mid-span, against a plain 1-D
   conduction through the same stack (shield, Min-K, Ti skin, the smeared web core to the
   mid-plane, adiabatic there) under the same station's Eckert heat flux
   (:func:`.thermal_vehicle.flight.station_flux`, convection minus radiation, linearised about
   each step's start); Ti-834's E(T) at the skin temperature.
2. The flutter Mach number against time under three readings of the section's thermoelastic
   stiffness, with the piston-theory estimate of ``elevon_flutter_sensitivity.py`` scaled so
   that its cold boundary is the FMU pair's (5.125; the factor applies to the aerodynamic
   stiffness and damping alike):
   * ``ours``: the product's (:func:`.heated_elevon.thermoelastic_plate`): the whole section
     (skins and smeared webs) at the mean of the two skins' temperatures;
   * ``layered``: each Ti layer at its own temperature: the skins at theirs, the spar and
     stiffener webs at the web core's mean (their E(T) in A and D, their own thermal force),
     so that hot skins on cold webs are stressed;
   * ``shield``: ``layered`` with the Rene 41 heat shields as structural faces (a laminate of
     shield / Min-K / skin in which the Min-K carries no stress, classical plate kinematics),
     E and alpha of Rene 41 below (choices).
   Each reading's K(T) = K_E(T) + K_sigma(N(T)) on its own cold 15 modes; N from the in-plane
   problem on the pivot's determinate support (as the product).
3. ``--rom-csv``: the ThermalCruiserElevon FMU's temperatures (a run of cruiser_elevon_heating
   at Mach 6) against the FE's, and the product's reading on either.
4. ``--rom-causes``: why the ROM under-heated the leading edge's titanium (below): the FE and
   the ROM (exact Galerkin projection), each on 0.1 s steps with the heating held over a step
   at the step start's wall temperatures as a master holds the heating FMU's fluxes, under
   three readings of the wall temperature the heating sees: every face its own (the FE's
   training runs), one per heating station (the ROM until this session), one per wall patch
   of the heating FMU (the product now).

Measured (defaults, 4 min on one core; ``--rom-csv`` of `hsv run cruiser_elevon_heating
--fmu-dir /tmp/x`, 14 s):
* mid-chord, Mach 5.125: the shield 1056 K at 50 s (1-D 1061), 1073 K at 150 s (1072); the
  Ti skin 294 K at 50 s, 299 K at 150 s (1-D 293, 298): E_Ti/E_ref 0.998. Mach 8: shield
  1692 K at 50 s (1690), skin 310 K at 150 s (1-D 308). Mach 3.5: shield 674 K, skin 296 K at
  150 s. The 10 mm Min-K (time constant (rho c t)_skin t_ins / k_ins ~ 1000 s and more with the
  webs) keeps the structure cold for the whole 150 s.
* the FE's leading-edge column (its whole end face heated, elevon_mesh CHOICES leading_edge) is
  hot through: Ti skin 1477 K at 50 s at Mach 6 (the top skin at mid-span). Until this
  session the ROM (the FMU, or the exact Galerkin projection alike: 550 K) gave 547 K there,
  and its shield 1785 K against the FE's 1532. The cause, measured (``--rom-causes``, 30 min
  on the loaded 2-core machine; the leading edge at mid-span, top side, Mach 6, 50 s,
  shield | Ti K):

      FE training run (graded steps), per face          1531.8  1481.4
      FE, 0.1 s held, per face                          1532.6  1509.8
        its projection on the POD basis                 1531.3  1506.2
      FE, 0.1 s held, station mean                      1781.3   415.4
      FE, 0.1 s held, patch mean                        1620.7  1479.0
      ROM (exact Galerkin), 0.1 s held, station         1782.5   549.9
      ROM (exact Galerkin), 0.1 s held, patch           1534.6  1525.1
      ROM (exact Galerkin), 0.1 s held, face            1526.5  1508.5

  The FE driven as the ROM was (one flux per heating station at the station's area-weighted
  mean wall temperature, chain.wall_outputs) starves its own titanium as the ROM did (415 K),
  and the ROM driven face by face follows the FE's per-face run within 8 K; the POD basis
  holds that state within 4 K. So neither the basis nor the Galerkin projection of the
  boundary terms: the one wall temperature per station. The leading-edge stations' walls
  span the column's end face, across the 1 mm Rene 41 shields, the Min-K and the Ti skins
  and web core, and the top and bottom faces beside it: the thin shields reach radiative
  equilibrium within seconds, the station's mean follows them, and the (near zero) net flux of
  that mean reaches the Ti end faces too, whose own wall is 600-1300 K cooler in the FE and
  would take a large convective flux (the per-face FE's spread across one leading-edge
  station: 321-1016 K at 0.5 s, 540-1882 K at 4.6 s, 1381-1728 K at 50 s; across any other
  station at most 250 K). The mend (the product now): the heating FMU's wall patches
  (heating_datasets CHOICES ``wall_patches_cruiser_elevon``; HeatCruiserElevon and
  ThermalCruiserElevon on 33 patches: each leading-edge station split into its side faces,
  shields, outer and inner Min-K, and Ti skin with web core), each heated at its own mean wall
  temperature with its station's edge conditions (the FE heated so: Ti within 31 K of its
  per-face run, its shield 88 K hotter; the ROM so: Ti 15 K, shield 2 K off the per-face FE);
  the POD basis and property ROMs are unchanged (the FE training runs are). The FMU's ROM
  against the FE (``--rom-csv``, Mach 6, LE | mid-chord, ROM|FE): Ti skin 1526.9|1476.9 at
  50 s, 1609.1|1576.7 at 150 s (the FE on 0.1 s steps gives 1510 at 50 s: part of the
  difference is the FE training run's own graded steps); shield 1539.2|1531.5,
  1591.8|1553.4; mid-chord skin 297.9|294.3, 303.2|301.8.
  The product's reading at Mach 6 (k_11, k_22 in 1/s^2, the growth at Mach 4.5 in 1/s),
  ROM | FE: 150 s 2344.3, 7263.7, +6.66 | 2346.4, 7298.5, +6.26 (the 21-station ROM: k_22
  7622, -4.2 % where the FE's falls 8.3 %; now 8.7 %).
  With the FE's temperatures the product's own reading loses 19 % of its margin in 150 s in
  the piston-theory estimate (5.148 -> 4.184); the FMU pair with the mended ROM (`hsv
  heated-flutter cruiser_elevon_flutter --times 0 50 100 150`) loses 10.6 %: 5.1247, 4.6813,
  4.6165, 4.5802 (before: 5.125, 5.167 at 50 s, 5.060 at 150 s, 1.3 %). The estimate's
  piston aerodynamics (scaled to the pair's cold boundary) is not the pair's, so the 19 % is a
  reference, not a prediction of the pair.
* flutter Mach number at 0/10/25/50/100/150 s: ours 5.148/4.617/4.554/4.408/4.231/4.184;
  layered 5.148/4.642/4.587/4.556/4.516/4.378; shield 15.119/7.091/6.776/6.300/6.210/6.172
  (59 % lost); shield with E(T) only (no K_sigma): 15.119 and no crossing below Mach 10 (the
  grid's top) after t = 0. At Mach 5 after 150 s the shield reading's torsional k_22 falls 22 %
  (19766 -> 15397 1/s^2), 12 % from E(T) and 10 % from K_sigma (N from -3.9 to +1.2 MN/m);
  ours falls 6 % (7960 -> 7474; N -2.1 to +0.9 MN/m, the leading-edge column's Ti): the
  flutter Mach number follows the gap k_22 - k_11, which both parts close.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

sys.path.insert(0, str(Path(__file__).parent))
import elevon_flutter_sensitivity as est                                    # noqa: E402

from hsv_cosim.builders import heated_elevon as he                          # noqa: E402
from hsv_cosim.builders.structures import materials as mt, plate, thermoelastic as th  # noqa
from hsv_cosim.builders.thermal_vehicle import elevon, flight               # noqa: E402
from hsv_cosim.builders.thermal_vehicle.elevon_mesh import elevon_mesh      # noqa: E402

G = plate.CRUISER_CONTROL_SURFACE
FMU_COLD = 5.1250093       # hsv flutter cruiser_elevon_flutter (measured, this session)

#: Rene 41, choices from handbook-typical values (not verified against a fetched source):
#: E 219 GPa at room temperature falling to about 170 GPa at 1100 K; mean CTE 12e-6/K at room
#: temperature rising to 15e-6/K at 1250 K; nu 0.31 (Ti-834's, for one Q per layer).
RENE41 = mt.Material("Rene 41", rho=mt.RENE41_RHO, nu=0.31,
                     E_table=((293.15, 219e9), (811.0, 190e9), (1089.0, 168e9), (1366.0, 140e9)),
                     alpha_table=((293.15, 12.0e-6), (811.0, 13.5e-6), (1255.0, 15.0e-6)))

# node levels of a column (elevon_mesh CHOICES layers (1, 2, 1, 2), bottom first)
LEVELS = {"shield_b": [0, 1], "skin_b": [3, 4], "core": [4, 5, 6, 7, 8], "skin_t": [8, 9],
          "shield_t": [11, 12]}


def layer_temperatures(T_nodes):
    """{layer: (plate nodes,)} mean temperature of each layer's levels in every column."""
    cols = elevon_mesh().columns
    return {k: T_nodes[cols[:, v]].mean(axis=1) for k, v in LEVELS.items()}


# ----------------------------------------------------------------------------------------------
# 1-D conduction check
# ----------------------------------------------------------------------------------------------
def stack_1d(depth):
    """(dz (cells,), materials (cells,)) of the half stack from the outer surface to the
    mid-plane at local depth ``depth``, 0.25 mm cells or finer."""
    from hsv_cosim.builders.thermal_vehicle.elevon_mesh import core_material, _core_fraction
    layers = [(G["heat_shield_thickness"], mt.RENE41_THERMAL),
              (G["insulation_thickness"], mt.MINK_THERMAL),
              (G["skin_thickness"], mt.TI834_THERMAL),
              (0.5 * depth - 0.5 * G["skin_thickness"], core_material(_core_fraction()))]
    dz, mats = [], []
    for t, m in layers:
        n = max(4, int(np.ceil(t / 0.25e-3)))
        dz += [t / n] * n
        mats += [m] * n
    return np.array(dz), mats


def conduction_1d(depth, q_of_Tw, times, T0=mt.T_REF, substeps=20):
    """Backward-Euler finite volumes through the half stack; the outer face takes q(T_w)
    (linearised about each step's start), the mid-plane adiabatic. Returns (k, cells)."""
    dz, mats = stack_1d(depth)
    n = len(dz)
    T = np.full(n, float(T0))
    out = [T.copy()]
    grid = [times[0]]
    for a, b in zip(times[:-1], times[1:]):
        for s in np.linspace(a, b, substeps + 1)[1:]:
            h = s - grid[-1]
            k = np.array([float(m.k(np.clip(Ti, 200, 2000))) for m, Ti in zip(mats, T)])
            c = np.array([float(m.rho_cp(np.clip(Ti, 200, 2000))) for m, Ti in zip(mats, T)]) * dz
            g = 1.0 / (0.5 * dz[:-1] / k[:-1] + 0.5 * dz[1:] / k[1:])   # face conductances
            q0 = q_of_Tw(grid[-1] + 0.5 * h, T[0])
            dq = (q_of_Tw(grid[-1] + 0.5 * h, T[0] + 0.5) - q0) / 0.5
            A = sp.diags(c / h).tolil()
            A[0, 0] -= dq
            for i, gi in enumerate(g):
                A[i, i] += gi
                A[i + 1, i + 1] += gi
                A[i, i + 1] -= gi
                A[i + 1, i] -= gi
            rhs = c / h * T
            rhs[0] += q0 - dq * T[0]
            T = spla.spsolve(A.tocsc(), rhs)
            grid.append(s)
        out.append(T.copy())
    return np.array(out), dz, mats


def layer_means_1d(T, dz, mats):
    names = {mt.RENE41_THERMAL.name: "shield", mt.MINK_THERMAL.name: "Min-K",
             mt.TI834_THERMAL.name: "skin"}
    keys = [names.get(m.name, "core") for m in mats]
    return {k: (T[:, [i for i, x in enumerate(keys) if x == k]]
                * dz[[i for i, x in enumerate(keys) if x == k]]).sum(axis=1)
            / dz[[i for i, x in enumerate(keys) if x == k]].sum()
            for k in ("shield", "Min-K", "skin", "core")}


def fe_at(mach, times):
    """(times, T (k, nodes)) of the FE run at ``mach`` on its training grid of steps
    (:func:`.elevon.snapshot_times`), interpolated linearly to ``times``."""
    grid = elevon.snapshot_times(max(times))
    t, T = elevon.fe_run(mach, grid)
    return np.asarray(times, float), np.array([[np.interp(x, t, T[:, i]) for i in
                                                range(T.shape[1])] for x in times])


def temperatures_report(mach, times):
    """FE against 1-D at mid-chord, mid-span (top), for one Mach number."""
    em = elevon_mesh()
    xi, eta = np.asarray(em.plate.info["xi_eta"]).T
    node = int(np.argmin((xi - 0.5) ** 2 + (eta - 0.5) ** 2))
    t, T = fe_at(mach, times)
    lay = {k: v[:, node] for k, v in
           {k: np.array([layer_temperatures(Tk)[k] for Tk in T]) for k in LEVELS}.items()}
    mink = T[:, em.columns[node, 10]]
    names = flight.station_names(elevon.COMPONENT)
    st = names.index("elevon_l_p_s1_c1")
    hist = elevon.history(mach, times[-1])

    def q(tt, Tw):
        Tws = np.full(len(names), Tw)
        return float(flight.station_flux(elevon.COMPONENT, hist, tt, Tws)[st])
    T1, dz, mats = conduction_1d(float(em.plate.info["depth"][node]), q, np.asarray(times))
    l1 = layer_means_1d(T1, dz, mats)
    ti = mt.TI834
    print(f"\nMach {mach:g}, 10 km, mid-chord mid-span, top side (K); FE | 1-D")
    print(f"{'t s':>6s} {'shield':>15s} {'Min-K mid':>9s} {'skin':>15s} {'core':>15s} "
          f"{'E_Ti/E_ref':>10s}")
    for k in range(len(t)):
        e = float(ti.E(lay["skin_t"][k]) / ti.E(mt.T_REF))
        print(f"{t[k]:6.0f} {lay['shield_t'][k]:7.1f}|{l1['shield'][k]:7.1f} {mink[k]:9.1f} "
              f"{lay['skin_t'][k]:7.1f}|{l1['skin'][k]:7.1f} {lay['core'][k]:7.1f}|"
              f"{l1['core'][k]:7.1f} {e:10.4f}")
    return t, T


# ----------------------------------------------------------------------------------------------
# thermoelastic readings
# ----------------------------------------------------------------------------------------------
class Reading:
    """K(T) of the clamped surface under one reading of its section (module docstring)."""

    def __init__(self, name, n_modes=15, geometric=True):
        self.name, self.geometric = name, geometric
        structural_shield = name.startswith("shield")
        self.model = plate.cruiser_control_surface()
        g, m = G, self.model
        d = np.asarray(m.info["depth"], float)
        c = G["root_chord"] + (G["tip_chord"] - G["root_chord"]) * m.info["xi_eta"][:, 1]
        self.d, self.p_sp, self.p_st = d, c / (g["n_spars"] + 1), g["span"] / (g["n_stiffeners"] + 1)
        self.z_sh = 0.5 * d + 0.5 * g["skin_thickness"] + g["insulation_thickness"] \
            + 0.5 * g["heat_shield_thickness"]
        self.structural_shield = structural_shield
        cold = {k: np.full(m.n_nodes, mt.T_REF) for k in LEVELS}
        self.cold_model = self.section_model(cold)
        K, M = self.cold_model.assemble()
        self.M = M
        self.te = th.ThermoelasticPlate(self.cold_model, mt.TI834, inplane="determinate")
        free = self.te.free
        from hsv_cosim.builders.structures import modes
        r = modes.solve_modes(K, M, n_modes, free=free)
        W = r.phi.T @ (est.w_mass(self.model) @ r.phi)
        keep = est.transverse(W)                  # the in-plane modes dropped (est.reduced)
        self.phi, self.omega = r.phi[:, keep], r.omega[keep]
        self.W = W[np.ix_(keep, keep)]
        from hsv_cosim.builders.structures.plate_flutter import aero_stiffness
        self.A = self.phi.T @ (aero_stiffness(self.model) @ self.phi)

    def _layers(self, lay):
        """[(Q (n,3,3) per node, t or web terms, z, alpha*dT vector (n,3))] of every layer."""
        ti, g = mt.TI834, G
        ts, tw = g["skin_thickness"], g["web_thickness"]
        n = self.model.n_nodes
        out = []
        q = np.array([[1.0, ti.nu, 0.0], [ti.nu, 1.0, 0.0], [0.0, 0.0, 0.5 * (1 - ti.nu)]]) \
            / (1 - ti.nu ** 2)
        one = np.array([1.0, 1.0, 0.0])
        for side, z in (("t", 0.5 * self.d), ("b", -0.5 * self.d)):
            T = lay[f"skin_{side}"]
            Q = ti.E(T)[:, None, None] * q
            out.append((Q * ts, Q * ts * z[:, None, None] ** 2,
                        np.einsum("nab,b->na", Q, one) * ts * ti.thermal_strain(T)[:, None]))
        Tc = lay["core"]
        E = ti.E(Tc)
        Aw = np.zeros((n, 3, 3))
        Aw[:, 1, 1] = E * tw * self.d / self.p_sp
        Aw[:, 0, 0] = E * tw * self.d / self.p_st
        Dw = np.zeros((n, 3, 3))
        Dw[:, 1, 1] = E * tw * self.d ** 3 / (12 * self.p_sp)
        Dw[:, 0, 0] = E * tw * self.d ** 3 / (12 * self.p_st)
        out.append((Aw, Dw, np.stack([Aw[:, 0, 0], Aw[:, 1, 1], 0 * E], 1)
                    * ti.thermal_strain(Tc)[:, None]))
        if self.structural_shield:
            ts_h = G["heat_shield_thickness"]
            for side, z in (("t", self.z_sh), ("b", -self.z_sh)):
                T = lay[f"shield_{side}"]
                Q = RENE41.E(T)[:, None, None] * q
                out.append((Q * ts_h, Q * ts_h * z[:, None, None] ** 2,
                            np.einsum("nab,b->na", Q, one) * ts_h
                            * RENE41.thermal_strain(T)[:, None]))
        return out

    def section_model(self, lay):
        """The plate with its section at the layer temperatures ``lay``; info['N_T'] the
        nodal thermal force (n, 3)."""
        parts = self._layers(lay)
        A = sum(p[0] for p in parts)
        D = sum(p[1] for p in parts)
        m = self.model
        out = plate.PlateModel(m.nodes, m.tris, A, D, m.m, thickness=m.thickness,
                               info=dict(m.info))
        out.info["N_T"] = sum(p[2] for p in parts)
        return out

    def stiffness(self, lay):
        """Phi^T (K_E + K_sigma) Phi at layer temperatures ``lay``, and the membrane N."""
        sm = self.section_model(lay)
        K, _ = sm.assemble()
        te = self.te
        NT = sm.info["N_T"][sm.tris].mean(axis=1)                        # (ne, 3)
        Ae = sm.A[sm.tris].mean(axis=1)
        area = te.area
        f = np.zeros(sm.ndof)
        np.add.at(f, te.mem_dofs.ravel(),
                  (area[:, None] * np.einsum("eai,ea->ei", te.Bm, NT)).ravel())
        rows = np.repeat(te.mem_dofs, 6, axis=1).ravel()
        cols = np.tile(te.mem_dofs, (1, 6)).ravel()
        km = area[:, None, None] * np.einsum("eai,eab,ebj->eij", te.Bm, Ae, te.Bm)
        Km = sp.coo_matrix((km.ravel(), (rows, cols)), shape=(sm.ndof, sm.ndof)).tocsr()
        u = np.zeros(sm.ndof)
        fr = te.inplane_free
        u[fr] = spla.spsolve(Km[fr][:, fr].tocsc(), f[fr])
        N = np.einsum("eab,eb->ea", Ae, np.einsum("eai,ei->ea", te.Bm, u[te.mem_dofs])) - NT
        Ks = te.geometric_stiffness(N if self.geometric else 0.0 * N)
        phi = self.phi
        return phi.T @ (K @ phi) + phi.T @ (Ks @ phi), N


def ours_stiffness(te, phi, lay):
    """The product's reading: the whole section at the skins' mean temperature."""
    T = 0.5 * (lay["skin_t"] + lay["skin_b"])
    K, _, _, st = te.stiffness(T)
    return phi.T @ (K @ phi), st.N


def growth(k, W, A, mach, kappa, rho, a):
    n = len(k)
    Kt = k + kappa * 2.0 * rho * a * a * mach * A
    C = kappa * 2.0 * rho * a * W
    S = np.block([[np.zeros((n, n)), np.eye(n)], [-Kt, -C]])
    return float(np.max(np.linalg.eigvals(S).real))


def crossing(ms, gs):
    """First Mach number of the grid ``ms`` where ``gs`` turns positive (linear between)."""
    for i in range(1, len(ms)):
        if gs[i - 1] <= 0.0 < gs[i]:
            return ms[i - 1] + (ms[i] - ms[i - 1]) * (-gs[i - 1]) / (gs[i] - gs[i - 1])
    return ms[0] if gs[0] > 0 else np.inf


def cold_crossing(k, W, A, kappa, rho, a, lo=1.0, hi=40.0):
    """The lowest crossing of :func:`growth` in [lo, hi] (2 % scan, then bisection)."""
    m = lo
    while m < hi:
        m2 = m * 1.02
        if growth(k, W, A, m2, kappa, rho, a) > 0:
            lo, hi = m, m2
            while hi - lo > 1e-4 * hi:
                mid = 0.5 * (lo + hi)
                lo, hi = (lo, mid) if growth(k, W, A, mid, kappa, rho, a) > 0 else (mid, hi)
            return 0.5 * (lo + hi)
        m = m2
    return np.inf


def rom_check(csv, times, mach=6.0):
    """The ThermalCruiserElevon FMU's temperatures (its a[1..r] in ``csv``, a run of
    cruiser_elevon_heating at Mach 6, reconstructed on the POD basis) against the FE run at
    the same Mach number, layer by layer at mid-chord mid-span and at the leading edge."""
    import csv as csv_mod
    with open(csv) as f:
        rows = list(csv_mod.reader(f))
    head, data = rows[0], np.array(rows[1:], float)
    b = elevon.basis()
    cols = [head.index(f"thermal.a[{j + 1}]") for j in range(b.n_modes)]
    a = np.array([np.interp(times, data[:, 0], data[:, c]) for c in cols])   # (r, k)
    T_rom = b.reconstruct(a).T
    _, T_fe = fe_at(mach, times)
    em = elevon_mesh()
    xi, eta = np.asarray(em.plate.info["xi_eta"]).T
    print(f"\nROM (FMU, {Path(csv).name}) against FE at Mach {mach:g} (K)")
    print(f"{'t s':>6s} {'where':>10s} {'shield':>15s} {'skin':>15s} {'core':>15s}")
    for x, name in ((0.0, "LE"), (0.5, "mid-chord")):
        node = int(np.argmin((xi - x) ** 2 + (eta - 0.5) ** 2))
        for k, t in enumerate(times):
            lr, lf = layer_temperatures(T_rom[k]), layer_temperatures(T_fe[k])
            print(f"{t:6.0f} {name:>10s} " + " ".join(
                f"{lr[key][node]:7.1f}|{lf[key][node]:7.1f}" for key in
                ("shield_t", "skin_t", "core")))
    return T_rom, T_fe


# ----------------------------------------------------------------------------------------------
# why the ROM under-heated the leading edge (--rom-causes)
# ----------------------------------------------------------------------------------------------
def wall_groups(kind):
    """``(group of every wetted face, station of every group)`` of one reading of the wall
    temperature the heating sees: ``face`` every face its own (the FE's), ``station`` one per
    heating station (the 21-station ROM's), ``patch`` the heating FMU's wall patches (the
    product's, :func:`.elevon_mesh.face_patches`)."""
    from hsv_cosim.builders.thermal_vehicle.elevon_mesh import face_patches
    em = elevon_mesh()
    if kind == "face":
        return np.arange(len(em.wetted)), em.face_station
    if kind == "station":
        return em.face_station, np.arange(em.n_stations)
    face_patch, _, station = face_patches(em)
    return face_patch, station


def group_outputs(groups):
    """:class:`RomOutputs` with one wall per group of wetted faces (area-weighted mean wall
    temperature, unit-flux load), as :func:`..thermal_rom.chain.wall_outputs`."""
    from hsv_cosim.builders.thermal_rom.chain import wall_outputs
    em = elevon_mesh()
    n = int(groups.max()) + 1
    return wall_outputs(em.mesh, em.wetted, groups, [str(g) for g in range(n)], {}, [])


def fe_held(mach, end, kind, h=0.1):
    """The FE model (lumped, backward Euler) on steps of ``h`` with the heating held over each
    step at the step start's wall temperatures of ``kind`` (:func:`wall_groups`), as a master
    holds the heating FMU's fluxes over a window: the FE driven as the ROM is, on the same
    mesh. Returns the nodal temperatures at ``end``."""
    from hsv_cosim.builders.thermal import Flux, solve_transient
    em = elevon_mesh()
    groups, station = wall_groups(kind)
    W = group_outputs(groups).station_weights
    law = flight.StationFlux(elevon.COMPONENT, elevon.history(mach, end), station)
    T = np.full(em.mesh.n_nodes, elevon.CHOICES["T0"][0])
    grid = np.linspace(0.0, end, int(round(end / h)) + 1)
    for t0, t1 in zip(grid[:-1], grid[1:]):
        q = law(0.5 * (t0 + t1), W @ T)[groups]
        T = solve_transient(em.mesh, T, [t1], [Flux(elevon.WETTED, q)], scheme="be", t0=t0,
                            newton="modified", lumped=True)[1][0]
    return T


def rom_held(mach, end, kind, h=0.1):
    """The ROM (the exact Galerkin projection, no property ROM) driven as the co-simulation
    drives it (:func:`..thermal_rom.chain.heated_rom_run`) with the walls of ``kind``."""
    from hsv_cosim.builders.thermal_rom.chain import heated_rom_run
    groups, station = wall_groups(kind)
    law = flight.StationFlux(elevon.COMPONENT, elevon.history(mach, end), station)
    b = elevon.basis()
    grid = np.linspace(0.0, end, int(round(end / h)) + 1)
    a = heated_rom_run(b, elevon.projection().properties, group_outputs(groups), law,
                       np.zeros(b.n_modes), grid, elevon.CHOICES["max_substep"][0])
    return b.reconstruct(a[-1])


def rom_causes(mach=6.0, end=50.0):
    """The leading edge's shield and Ti at mid-span after ``end`` s at ``mach`` under every
    combination of model (FE, ROM) and wall reading (module docstring, item 3)."""
    em = elevon_mesh()
    xi, eta = np.asarray(em.plate.info["xi_eta"]).T
    node = int(np.argmin(xi ** 2 + (eta - 0.5) ** 2))
    b = elevon.basis()

    def show(name, T):
        lay = layer_temperatures(T)
        print(f"{name:44s} {lay['shield_t'][node]:8.1f} {lay['skin_t'][node]:8.1f}", flush=True)
    print(f"\nleading edge, mid-span, top side, Mach {mach:g}, {end:g} s (K)")
    print(f"{'model, wall temperature of the heating':44s} {'shield':>8s} {'Ti skin':>8s}")
    _, T = elevon.fe_run(mach, elevon.snapshot_times(end))
    show("FE training run (graded steps), per face", T[-1])
    T_face = fe_held(mach, end, "face")
    show("FE, 0.1 s held, per face", T_face)
    show("  its projection on the POD basis", b.reconstruct(b.project(T_face)))
    for kind in ("station", "patch"):
        show(f"FE, 0.1 s held, {kind} mean", fe_held(mach, end, kind))
    for kind in ("station", "patch", "face"):
        show(f"ROM (exact Galerkin), 0.1 s held, {kind}", rom_held(mach, end, kind))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mach", type=float, nargs="+", default=[3, 3.5, 4, 4.5, 5, 5.5, 6, 7, 8, 10])
    ap.add_argument("--times", type=float, nargs="+", default=[0, 10, 25, 50, 100, 150])
    ap.add_argument("--report-mach", type=float, nargs="*", default=[3.5, 5.125, 8.0])
    ap.add_argument("--rom-csv", help="results of `hsv run cruiser_elevon_heating` (Mach 6)")
    ap.add_argument("--rom-causes", action="store_true",
                    help="only the leading edge under each model and wall reading (item 3)")
    args = ap.parse_args(argv)
    if args.rom_causes:
        rom_causes()
        return
    times = np.asarray(args.times)
    if args.rom_csv:
        T_rom, T_fe = rom_check(args.rom_csv, times)
    for m in args.report_mach:
        temperatures_report(m, times)
    rho, a = est.free_stream()
    # the calibration: the piston estimate's cold boundary on the product's plate
    base = est.flutter_mach(*est.reduced(plate.cruiser_control_surface(), 15), rho, a)
    kappa = base / FMU_COLD
    print(f"\npiston estimate cold {base:.3f}, FMU pair {FMU_COLD:.4f}: aero scaled by "
          f"{kappa:.4f}")
    runs = {m: fe_at(m, times)[1] for m in args.mach}
    te_ours = he.thermoelastic_plate()
    readings = {"ours": None, "layered": Reading("layered"), "shield": Reading("shield"),
                "shield, E(T) only": Reading("shield, E(T) only", geometric=False)}
    phi_ours = readings["layered"].phi      # the same cold model and modes as the product's
    if args.rom_csv:
        print("\nthe product's reading at Mach 6: generalised stiffness diag k_11, k_22 (1/s^2) "
              "and the growth (1/s) at Mach 4.5 with the ROM's and the FE's temperatures")
        rd = readings["layered"]
        for k_, t in enumerate(times):
            out = []
            for T in (T_rom[k_], T_fe[k_]):
                kk, _ = ours_stiffness(te_ours, phi_ours, layer_temperatures(T))
                out.append((kk[0, 0], kk[1, 1], growth(kk, rd.W, rd.A, 4.5, kappa, rho, a)))
            print(f"{t:6.0f} ROM " + " ".join(f"{v:10.3f}" for v in out[0]) + "   FE "
                  + " ".join(f"{v:10.3f}" for v in out[1]))
    print(f"\nflutter Mach number against time in flow (heated at each swept Mach number)")
    print(f"{'reading':18s} " + " ".join(f"{t:>7.0f}" for t in times))
    for name, rd in readings.items():
        rdr = rd or readings["layered"]
        W, A = rdr.W, rdr.A
        row = []
        for j, t in enumerate(times):
            if t == 0.0:            # cold at every Mach number: bisect, no grid
                lay = layer_temperatures(runs[args.mach[0]][0])
                k, _ = ours_stiffness(te_ours, phi_ours, lay) if rd is None else rd.stiffness(lay)
                row.append(cold_crossing(k, W, A, kappa, rho, a))
                continue
            gs = []
            for m in args.mach:
                lay = layer_temperatures(runs[m][j])
                k, _ = ours_stiffness(te_ours, phi_ours, lay) if rd is None else rd.stiffness(lay)
                gs.append(growth(k, W, A, m, kappa, rho, a))
            row.append(crossing(args.mach, gs))
        print(f"{name:18s} " + " ".join(f"{x:7.3f}" for x in row)
              + f"   cold f1..3 {rdr.omega[:3] / 2 / np.pi} Hz")


if __name__ == "__main__":
    main()
