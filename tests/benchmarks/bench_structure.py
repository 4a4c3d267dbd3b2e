"""Benchmarks of the structural ROM FMUs (issue 5): ``doStep`` of a sub-body with the thermoelastic
stiffness update, and the surrogate evaluation cost, kriging against SVD regression.

    python tests/benchmarks/bench_structure.py            # builds the two FMUs, prints tables
    python tests/benchmarks/bench_structure.py --against OLD_FMU_DIR [--new NEW_FMU_DIR]

``--against``: the master's interface-loop cycle (:mod:`tests.benchmarks.structure_cycle`) on
freshly built StructIc3xFin, StructIc3xBody and SixDofBody against the builds of the same FMUs
in OLD_FMU_DIR (e.g. ``hsv build ... --out`` from an older checkout): CPU time per cycle of
each, their ratio, and whether the two runs' outputs are bit for bit the same. ``--new``: the
FMUs of NEW_FMU_DIR (e.g. ``hsv build StructIc3xFin StructIc3xBody SixDofBody --out``) instead
of a fresh build.

1. One doStep cycle (set the generalised forces and root motion, step, get the outputs) through
   fmpy of the IC3X fin sub-body FMU (17 vectors: 6 fixed-interface modes + 6 static inertia
   shapes + 5 static thermal shapes) with the thermal coordinates c held constant (the normal
   case: the model for c is cached), with c changing at every step (surrogate evaluation + new
   reduced model + H1 factorisation),
   and, as the baseline, the free-body FMU's cycle (6 modes, the three-level scheme it runs
   with attachments).
2. The same for the physics alone (no FMI) with a synthetic 15-mode sub-body, the size the issue
   names: ``sub_body_step`` with a constant model against ``with_modal_stiffness`` + step.
3. Surrogate evaluation cost per point (``surrogates.eval_cost``) on the fin basis: SVD
   regression and kriging of the total k, f, and the hybrids (exact material part + SVD or
   kriging of the geometric stiffness, the FMU's model). The seed found kriging ~100x slower.

Not a test: timings are noisy on shared machines, so nothing here passes or fails.
"""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))  # the repository, for tests.* helpers

from hsv_cosim.builders import catalog, packaging  # noqa: E402
from tests.benchmarks.timing import per_call  # noqa: E402
from tests.fmi_host import Instance  # noqa: E402




def fmu_cycles(out: Path):
    paths = packaging.build_all([catalog.SPECS["StructIc3xFin"], catalog.SPECS["StructIc3xBody"]],
                                out, out / "xml")
    fin, body = (next(p for p in paths if p.stem == n) for n in ("StructIc3xFin", "StructIc3xBody"))
    rows = []
    h = 1e-3

    def cycle(inst, inputs, outputs, vary_c=False):
        vr_in = inst.vr(inputs)
        vr_out = inst.vr(outputs)
        vr_c = inst.vr(["c[1]", "c[2]"]) if vary_c else None
        vals = [float(0.1 * (i + 1)) for i in range(len(vr_in))]
        k = [0]

        def one():
            if vr_c is not None:
                k[0] += 1
                inst.fmu.setReal(vr_c, [300.0 + 1e-3 * k[0], 100.0 - 1e-3 * k[0]])
            inst.fmu.setReal(vr_in, vals)
            inst.fmu.doStep(currentCommunicationPoint=inst.time, communicationStepSize=h)
            inst.time += h
            inst.fmu.getReal(vr_out)
        return one

    # fin sub-body
    for label, c0, vary in [("fin sub-body, c = 0 (reference model)", 0.0, False),
                            ("fin sub-body, c constant (cached model)", 300.0, False),
                            ("fin sub-body, c changing every step", 300.0, True)]:
        with Instance(fin, label) as inst:
            n = sum(1 for v in inst.md.modelVariables if v.name.startswith("Q["))
            inst.initialize({"c[1]": c0, "c[2]": c0 / 3})
            inputs = [f"Q[{i + 1}]" for i in range(n)] + [f"u_root[{i}]" for i in (1, 2, 3)] + \
                     [f"u_root_dot[{i}]" for i in (1, 2, 3)]
            inst.step(h)
            rows.append((label, per_call(cycle(inst, inputs, inst.outputs(), vary))))
    with Instance(body, "body") as inst:
        inst.initialize()
        n = sum(1 for v in inst.md.modelVariables if v.name.startswith("Q["))
        inputs = [f"Q[{i + 1}]" for i in range(n)] + [f"F_att1[{i}]" for i in (1, 2, 3)]
        inst.step(h)
        rows.append(("free body (baseline)", per_call(cycle(inst, inputs, inst.outputs()))))
    return rows


def physics_15_modes():
    from hsv_cosim.fmus.physics import rom_sub_body
    rng = np.random.default_rng(0)
    n_u, n_r, m = 300, 6, 15
    A = rng.standard_normal((n_u, n_u))
    K = A @ A.T + n_u * np.eye(n_u)
    M = np.eye(n_u) + 0.01 * np.ones((n_u, n_u)) / n_u
    Kur = 0.1 * rng.standard_normal((n_u, n_r))
    Mur = 0.01 * rng.standard_normal((n_u, n_r))
    w, V = np.linalg.eigh(K)
    Phi = V[:, :m]
    model = rom_sub_body.SubBodyModel(M, Mur, K, Kur, Phi)
    h = 1e-3
    state = [rom_sub_body.sub_body_initial_state(model, h)]
    f = np.ones(m)
    k0 = model.k_uu
    xr = np.zeros(n_r)
    it = [0]

    def const():
        state[0], _ = rom_sub_body.sub_body_step(model, state[0], f, x_r_next=xr)

    def update():
        it[0] += 1
        mdl = model.with_modal_stiffness(k0 * (1.0 - 1e-6 * (it[0] % 1000)))
        state[0], _ = rom_sub_body.sub_body_step(mdl, state[0], f, x_r_next=xr)
    return [("15-mode sub_body_step, constant model", per_call(const)),
            ("15-mode with_modal_stiffness + step", per_call(update))]


def surrogate_costs():
    from hsv_cosim.builders import struct_datasets as sd
    from hsv_cosim.builders.structures import materials, surrogates as su, thermoelastic as th
    b = sd.ic3x_fin_basis()
    te = th.ThermoelasticPlate(b["model"], materials.CC_QISO)
    basis = th.synthetic_fin_basis(b["model"])
    gen = th.GeneralisedThermoelastic(te, b["phi"], basis)
    train = su.make_samples(gen, 50, 1)
    test = su.make_samples(gen, 30, 2)
    scale = gen.output_scale(train.Y)
    mat = gen.material_part()
    c = 0.5 * (basis.lower + basis.upper)
    rows = []
    t0 = time.perf_counter()
    models = {
        "SVD regression deg 2 (total k, f)": su.fit_svd(train, 2, scale=scale),
        "kriging linear/squar_exp (total k, f)": su.fit_kriging(train, "linear", "squar_exp")[0],
        "hybrid: exact + SVD deg 2 (the FMU's)": su.fit_hybrid(train, mat, "svd", degree=2,
                                                               scale=scale),
        "hybrid: exact + kriging linear/squar_exp": su.fit_hybrid(train, mat, "kriging",
                                                                  poly="linear",
                                                                  corr="squar_exp"),
        "material part only (exact k_E, f)": mat,
    }
    print(f"(surrogates trained in {time.perf_counter() - t0:.1f} s; {len(b['names'])} modes, "
          f"{gen.n_outputs} outputs, {basis.n} thermal coordinates)")
    for name, m in models.items():
        e = su.errors(m, test, scale)
        rows.append((name, su.eval_cost(m, c), e["max_rel"]))
    return rows


def against(old: Path, new: Path | None = None):
    from tests.benchmarks import structure_cycle
    if new is not None:
        rows = structure_cycle.compare(new, old)
    else:
        with tempfile.TemporaryDirectory(prefix="bench_structure_") as tmp:
            new = Path(tmp)
            packaging.build_all([catalog.SPECS[n] for n in structure_cycle.CASES], new,
                                new / "xml")
            rows = structure_cycle.compare(new, old)
    print(f"\ninterface-loop cycle (restore, set, doStep 1 ms, get), CPU time, against {old}:")
    for name, t_old, t_new, same in rows:
        print(f"  {name:16s} {1e6 * t_old:8.1f} us -> {1e6 * t_new:8.1f} us   "
              f"{t_new / t_old:5.2f} x   outputs {'bit-identical' if same else 'DIFFER'}")


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", type=Path, metavar="OLD_FMU_DIR",
                    help="compare the interface-loop cycle with older builds of the FMUs")
    ap.add_argument("--new", type=Path, metavar="NEW_FMU_DIR",
                    help="with --against: these builds instead of a fresh build")
    args = ap.parse_args(argv)
    if args.against:
        return against(args.against, args.new)
    with tempfile.TemporaryDirectory(prefix="bench_structure_") as tmp:
        rows = fmu_cycles(Path(tmp))
    print("\ndoStep cycle through fmpy (set inputs, doStep h = 1 ms, get all outputs):")
    base = rows[-1][1]
    for name, t in rows:
        print(f"  {name:45s} {1e6 * t:9.1f} us   {t / base:5.2f} x baseline")
    print("\nphysics only (numpy):")
    for name, t in physics_15_modes():
        print(f"  {name:45s} {1e6 * t:9.1f} us")
    print("\nsurrogate evaluation per point (held-out max error relative to the output scale):")
    rows = surrogate_costs()
    svd = rows[0][1]
    for name, t, e in rows:
        print(f"  {name:45s} {1e6 * t:9.1f} us   {t / svd:6.1f} x SVD   max_rel {e:.2e}")


if __name__ == "__main__":
    main()
