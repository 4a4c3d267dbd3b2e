"""Ritz error at the IC3X fin's tip of candidate static thermal shapes of its basis (issue 13
item 4): the Galerkin static solution ``Phi (Phi^T K*(T) Phi)^-1 Phi^T (F + F_H(T))`` against the
FE solution ``K*(T)^-1 (F + F_H(T))`` on the free DOFs, under fields of the ThermalIc3xFin ROM's
coordinates (``K*`` = K_E(T) + K_sigma(T), F the inertia load of a 100 m/s^2 root acceleration
normal to the fin, F_H the thermal load: the case of tests/fmu/test_structure_fmu.py
``test_static_load_under_heated_stiffness_matches_fe``). No surrogate: this is the basis' part
of that test's error alone.

Every basis is the 6 fixed-interface modes, the 6 static shapes of the root inertia loads and
the thermal shapes named, M-orthonormalised (builders/structures/ritz.combined_basis).

    python -m tests.benchmarks.fin_thermal_shapes

Measured (2026-12-17), tip error at the test's states (first POD mode alone at the middle of
its range; the cruise's end; the middle of the box):

==================================================  ==  ========  =========  ==========
thermal shapes                                       n  first     cruise     box middle
==================================================  ==  ========  =========  ==========
synthetic coordinates, cold K (shipped)             17  -4.4e-3   +1.1e-2    +6.8e-3
POD modes at their far range end, cold K            17  -6.6e-2   -2.3e-2    -2.1e-2
POD modes at their far range end, heated K*(T)      17  -4.9e-2   -9.1e-3    -1.3e-2
POD of the heated deformations of the flight        17  -2.2e-2   +7.5e-5    -1.1e-2
POD ends, heated, + POD 1 at half its end, heated   18  +1.6e-4   -5.3e-4    +1.3e-4
==================================================  ==  ========  =========  ==========

POD mode 1 spans -29,000 to 0 (the terminal phase's heating): its thermal deformation is far
from linear in its coordinate (a basis holding its heated shape at half its end misses the
state at its end by 31 % at the tip), and the cold stiffness' responses miss the heated ones
(the cold-K shape at its end: 11.6 % off there under K*(T), 6e-12 under the cold K). Only the 18-vector basis meets
the test's original bounds (5e-4 and 1e-2); it changes the fin FMUs' variable count (Q[1..18]).
"""
from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import splu, spsolve

from hsv_cosim.builders import component_bases as cb
from hsv_cosim.builders.structures import materials, plate, ritz, thermoelastic as th
from hsv_cosim.builders.thermal_vehicle import fin


def setup():
    """The fin's basis pieces, FE model, thermal basis, inertia load and the tip DOF."""
    b = cb.ic3x_fin_basis()
    model, free = b["model"], b["free"]
    K, M = b["K"], b["M"]
    Kuu, Muu = K[free][:, free].tocsc(), M[free][:, free]
    Kur, Mur = K[free][:, b["fixed"]] @ b["R"], np.asarray(M[free][:, b["fixed"]] @ b["R"])
    lu = splu(Kuu)
    U = -lu.solve(np.asarray(Kur))
    nodes = model.nodes
    tip = np.flatnonzero(np.isclose(nodes[:, 1], nodes[:, 1].max()))
    tip_node = int(tip[np.argmin(np.abs(nodes[tip, 0] - nodes[tip, 0].mean()))])
    return {"free": free, "Muu": Muu, "lu": lu, "modes": b["phi"][free][:, :cb.N_MODES],
            "inertia": lu.solve(np.asarray(Muu @ U + Mur)),
            "F": -100.0 * (Muu @ U[:, 2] + Mur[:, 2]),
            "w": int(np.flatnonzero(free == plate.NDOF_NODE * tip_node + 2)[0]),
            "te": th.ThermoelasticPlate(model, materials.CC_QISO),
            "syn": th.synthetic_fin_basis(model), "tb": fin.structure_thermal_basis()}


def far_end(tb, j, fraction=1.0):
    """Coordinates with mode ``j`` alone at ``fraction`` of its range end farther from 0."""
    c = np.zeros(tb.n)
    c[j] = fraction * (tb.upper[j] if abs(tb.upper[j]) >= abs(tb.lower[j]) else tb.lower[j])
    return c


def thermal_shapes(s, tb, states, heated):
    """Static shapes of the thermal loads of ``tb`` at ``states``, under the cold stiffness or
    under the heated K*(T) of each state."""
    out = []
    for c in states:
        T, dT = tb.temperature(c)
        f = s["te"].thermal_load(T, dT)[s["free"]]
        out.append(spsolve(s["te"].stiffness(T)[0][s["free"]][:, s["free"]].tocsc(), f)
                   if heated else s["lu"].solve(f))
    return np.column_stack(out)


def tip_errors(s, shapes, states):
    """Relative Ritz error at the tip, {state name: error}, of the basis with ``shapes``."""
    P, _ = ritz.combined_basis(s["Muu"], modes=s["modes"],
                               static_shapes=np.column_stack([s["inertia"], shapes]))
    out = {}
    for name, c in states.items():
        T, dT = s["tb"].temperature(c)
        Kf = s["te"].stiffness(T)[0][s["free"]][:, s["free"]].tocsc()
        f = s["F"] + s["te"].thermal_load(T, dT)[s["free"]]
        k = P.T @ (Kf @ P)
        x_r = P @ np.linalg.solve(0.5 * (k + k.T), P.T @ f)
        out[name] = x_r[s["w"]] / spsolve(Kf, f)[s["w"]] - 1.0
    return P.shape[1], out


def flight_deformation_pod(s, r):
    """The r leading M-orthogonal directions of the heated thermal deformations over the ROM's
    terminal snapshots and the cruise's end state."""
    _, T, _ = fin.terminal()
    b = fin.basis()
    A = np.vstack([fin.a_init()] + [b.project(T[k]) for k in range(len(T))])
    X = thermal_shapes(s, s["tb"], list(A), heated=True)
    lam, V = np.linalg.eigh(X.T @ (s["Muu"] @ X))
    return X @ V[:, ::-1][:, :r]


def main():
    s = setup()
    tb, syn = s["tb"], s["syn"]
    mid = 0.5 * (tb.lower + tb.upper)
    states = {"first mode": np.where(np.arange(tb.n) == 0, mid, 0.0), "cruise end": fin.a_init(),
              "box middle": mid}
    ends = [far_end(tb, j) for j in range(tb.n)]
    syn_ends = [np.where(np.arange(syn.n) == j, syn.upper if syn.upper[j] != 0 else syn.lower,
                         0.0) for j in range(syn.n)]
    candidates = {
        "synthetic coordinates, cold K (shipped)": thermal_shapes(s, syn, syn_ends, False),
        "POD modes at their far range end, cold K": thermal_shapes(s, tb, ends, False),
        "POD modes at their far range end, heated K*(T)": thermal_shapes(s, tb, ends, True),
        "POD of the heated deformations of the flight": flight_deformation_pod(s, tb.n),
        "POD ends, heated, + POD 1 at half its end, heated": thermal_shapes(
            s, tb, ends + [far_end(tb, 0, 0.5)], True),
    }
    print(f"{'thermal shapes':50s} {'n':>3s} " + " ".join(f"{k:>11s}" for k in states))
    for label, shapes in candidates.items():
        n, err = tip_errors(s, shapes, states)
        print(f"{label:50s} {n:3d} " + " ".join(f"{err[k]:+11.2e}" for k in states), flush=True)


if __name__ == "__main__":
    main()
