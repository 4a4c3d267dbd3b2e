"""Benchmarks of the thermal ROM (issue 11): the FMU over the seed's Table 6.5 case, the property
ROMs' evaluation cost, and the FE solve it replaces.

    python tests/benchmarks/bench_thermal_rom.py      # builds ThermalRomSample, prints tables

1. The ThermalRomSample FMU through fmpy over the 37.5 s case (uniform 1260 K, the outward flux
   (6.24), 300 doSteps of 0.125 s, all outputs read after each), against the same integration
   by the physics alone (``sample_case.rom_run``, no FMI) measured in this run, and with a 0.5 s
   communication step (the same 300 Crank-Nicolson substeps, a quarter of the FMI calls), wall
   and CPU seconds. The issue's target is 0.2 s; the seed took 6.3 s with its SVD property ROM.
2. Property-ROM evaluation per point (the best SVD regression, the best least squares, and a
   kriging model trained like the Table 6.5 test's), relative to SVD (seed: SVD and least
   squares about 100x faster than kriging), with the held-out normalised L-inf error.
3. The FE solve of the case (the 6,478-node seed model took 2.6 s in Abaqus; ours is a coarser
   slab) beside the ROM runs of Table 6.5.

Not a test: timings are noisy on shared machines, so nothing here passes or fails.
"""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))  # the repository, for tests.* helpers

from hsv_cosim.builders import catalog, packaging  # noqa: E402
from hsv_cosim.builders.structures import surrogates as su  # noqa: E402
from hsv_cosim.builders.thermal_rom import property_roms, sample_case as sc  # noqa: E402
from tests.benchmarks.timing import per_call  # noqa: E402
from tests.fmi_host import Instance  # noqa: E402

NAME = "ThermalRomSample"
DURATION, H = 37.5, 0.125   # s: the case, the FE's and the ROM's step
SEED_SVD_ROM = 6.3          # s, seed Table 6.5
TARGET = 0.2                # s, issue 11


def cpu_seconds(fn, repeat: int = 5) -> float:
    """Best-of-``repeat`` CPU seconds of this process for one call of ``fn`` (on a shared,
    loaded machine the wall time also counts the waits for a core)."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def fmu_runs(out: Path) -> list[tuple[str, float, float]]:
    """(name, wall seconds, CPU seconds) of the whole case through the FMU: instantiation, and
    the stepping at two communication steps (state restored before each repeat)."""
    fmu = packaging.build_fmu(catalog.SPECS[NAME], out)
    _, x, _ = sc.stations(sc.mesh())
    fluxes = {f"q[{j + 1}]": float(v) for j, v in enumerate(sc.flux_624(x))}

    def instantiate():
        with Instance(fmu, "bench", unzip_dir=unzip) as inst:
            inst.initialize()

    with Instance(fmu, "bench") as inst:
        unzip = inst.unzip
        inst.initialize()
        inst.set(fluxes)
        vrs = inst.vr(inst.outputs())
        start = inst.fmu.getFMUstate()
        rows = [("instantiate + initialize", per_call(instantiate), cpu_seconds(instantiate))]
        for h in (H, 4 * H):
            def run(h=h):
                inst.fmu.setFMUstate(start)
                t = 0.0
                for _ in range(int(round(DURATION / h))):
                    inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                    inst.fmu.getReal(vrs)
                    t += h
            rows.append((f"37.5 s case, h = {h:g} s ({int(round(DURATION / h))} doSteps)",
                         per_call(run), cpu_seconds(run)))
        inst.fmu.freeFMUstate(start)
    return rows


def kriging_model(g):
    """A kriging property ROM trained like tests/builders_thermal's (48 LHS samples, linear
    trend, squared-exponential correlation, one start)."""
    lo, hi = sc.training_box(g.basis)
    sel = property_roms.fit_candidates(g.samples(48, 1, lo, hi), g.samples(64, 2, lo, hi),
                                       methods=("kriging",),
                                       kriging=(("linear",), ("squar_exp",)), n_start=1)
    return sel.best["kriging"]


def main():
    sel = sc.property_selection()
    g = sc.projection()
    _, _, _, fe_seconds = sc.fe_run()
    models = {"svd": sel.best["svd"], "ls": sel.best["ls"], "kriging": kriging_model(g)}
    physics = per_call(lambda: sc.rom_run(models["svd"].model))

    with tempfile.TemporaryDirectory(prefix="bench_thermal_rom_") as tmp:
        rows = fmu_runs(Path(tmp))
    print(f"\n{NAME} through fmpy (target {TARGET:g} s, seed {SEED_SVD_ROM:g} s with SVD):")
    for name, t, cpu in rows:
        print(f"  {name:45s} {t:8.3f} s   {t / physics:5.2f} x physics alone   "
              f"(CPU {cpu:.3f} s)")
    print(f"  {'physics alone (rom_run, SVD, no FMI)':45s} {physics:8.3f} s")

    print("\nproperty-ROM evaluation per point (held-out normalised L-inf error):")
    c = 0.5 * (g.basis.coordinate_range()[0] + g.basis.coordinate_range()[1])
    cost = {k: su.eval_cost(m.model, c) for k, m in models.items()}
    for k, m in models.items():
        print(f"  {m.label:30s} {1e6 * cost[k]:9.1f} us   {cost[k] / cost['svd']:6.1f} x SVD   "
              f"max_rel {m.errors['max_rel']:.2e}")

    print("\nTable 6.5 run times (37.5 s case):")
    print(f"  {'FE (Crank-Nicolson, Picard)':30s} {fe_seconds:8.3f} s   "
          f"({sc.mesh().n_nodes} nodes, 300 steps; first call of the session)")
    runs = {"constant properties": sc.constant_properties()}
    runs.update({m.label: m.model for m in models.values()})
    for label, model in runs.items():
        t0 = time.perf_counter()
        sc.rom_run(model)
        t = time.perf_counter() - t0
        print(f"  {'ROM, ' + label:30s} {t:8.3f} s   {fe_seconds / t:6.1f} x faster than FE")


if __name__ == "__main__":
    main()
