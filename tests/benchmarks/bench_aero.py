"""Aero benchmarks (issue 4), with a baseline measured in the same run.

    python tests/benchmarks/bench_aero.py [--evaluations [--fmu-dir DIR [--baseline-dir OLD]]]
        (--evaluations: section 3 only, on the FMUs in DIR if given, else freshly built;
        --baseline-dir: instead, the body and fin-set FMUs of OLD against DIR's, interleaved)

1. Shock-expansion plus third-order piston correction, integrated to forces and moments, on the
   IC3X at about 2k, 5k, 20k, 80k panels and at the seed's 21,315 panels (the seed: 6 s per
   solution on one core); baseline: computing only the panel normals and areas of the same mesh.
2. One doStep of the AeroIc3xVehicle FMU including the FMI transfers (set the flight condition,
   step, get every output), against the trivial cycle of the transfer benchmark FMU.
3. Issue 13: one evaluation of the body, one fin, four single-fin FMUs and the fin-set FMU as
   the aeroelastic doublet calls them (the motion inputs and the angle of attack changed, every
   output read), with the numpy reference (HSV_NUMBA=0), the compiled kernels on one thread
   (HSV_NUMBA_THREADS=1) and on all of numba's threads, interleaved (each mode measured in turn,
   several rounds, the best of each), in units of a machine-speed reference measured in the
   same run (a fixed numpy shock-expansion evaluation on 21,315 panels), so that figures from
   two machines, or two loads of one, compare; and the ratios against the numpy path. Also the
   CPU seconds per evaluation of the whole process (all threads): on a machine that others
   load, the wall-time gain of the threads is understated, the CPU time shows what they cost.
``--baseline-dir OLD``: before/after of a change (issue 13), the body and fin-set FMUs of OLD
and of DIR in one process (each FMU carries its own kernels and library), instantiated alike
and timed in turn, several rounds, the best of each: wall and process CPU per evaluation on one
thread and on all of numba's threads, and on one thread with the steady-state table off
(HSV_AERO_TABLE=0: the exact per-panel state), in reference units, and the ratios new / old.
Not a test: timings are noisy on shared machines.
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from hsv_cosim.builders import catalog, packaging  # noqa: E402
from hsv_cosim.builders.geometry import ic3x  # noqa: E402
from hsv_cosim.fmus.physics import panel_aero as pa  # noqa: E402
from hsv_cosim.builders.ic3x_flight import IC3X_CG  # noqa: E402
from hsv_cosim.builders.systems import FIN_ROLL  # noqa: E402
from hsv_cosim.fmus.physics import panel_kernels  # noqa: E402
from tests.benchmarks.bench_ic3x_doublet import machine_reference  # noqa: E402
from tests.benchmarks.timing import per_call  # noqa: E402
from tests.fmi_host import Instance  # noqa: E402

REF = {f"x_ref[{i + 1}]": IC3X_CG[i] for i in range(3)}
FLIGHT = {"Mach": 6.0, "p_inf": 3168.0, "T_inf": 218.9, "rho_inf": 0.0504, "alpha": 0.048}


def evaluation(inst: Instance):
    """One evaluation as the doublet asks for it: the angle of attack and every motion input
    (eta, eta_dot, delta, delta_dot of every copy) set to new values with one fmi2SetReal,
    every output read with one fmi2GetReal."""
    names = ["alpha"] + [n for n in inst.vars if n.startswith(("eta", "delta"))]
    vr_in = (ctypes.c_uint32 * len(names))(*inst.vr(names))
    vals = (ctypes.c_double * len(names))(*([0.048] + [1e-5] * (len(names) - 1)))
    outs = inst.outputs()
    vr_out = (ctypes.c_uint32 * len(outs))(*inst.vr(outs))
    buf = (ctypes.c_double * len(outs))()
    dll, comp = inst.fmu.dll, inst.fmu.component

    def cycle():
        for i in range(len(names)):
            vals[i] += 1e-9  # new inputs each call: no result can be reused
        dll.fmi2SetReal(comp, vr_in, len(names), vals)
        dll.fmi2GetReal(comp, vr_out, len(outs), buf)
    return cycle


MODES = {"numpy": {"HSV_NUMBA": "0"}, "1 thread": {"HSV_NUMBA_THREADS": "1"},
         "all threads": {}}  # the environment of each mode (read at every evaluation)
#: before/after only: the compiled kernels' exact steady state (their per-freestream table off;
#: an FMU older than the table ignores the variable)
EXACT = {"1 th. exact": {"HSV_NUMBA_THREADS": "1", "HSV_AERO_TABLE": "0"}}
ENV = ("HSV_NUMBA", "HSV_NUMBA_THREADS", "HSV_AERO_TABLE")  # what the modes set


def _timed(cycle) -> tuple[float, float]:
    """Best-of-5 (wall, process CPU) seconds per call of ``cycle``."""
    number = 1
    while timeit.timeit(cycle, number=number) < 0.06:
        number *= 2
    best = (float("inf"), float("inf"))
    for _ in range(5):
        w, c = time.perf_counter(), time.process_time()
        for _ in range(number):
            cycle()
        best = min(best, ((time.perf_counter() - w) / number, (time.process_time() - c) / number))
    return best


@contextlib.contextmanager
def _environment():
    """Yields ``use(env)``, which puts one mode's environment (the variables of :data:`ENV`
    cleared, then ``env``'s set); the caller's values of :data:`ENV` come back at the end."""
    saved = {k: os.environ.get(k) for k in ENV}

    def use(env: dict):
        for k in saved:
            os.environ.pop(k, None)
        os.environ.update(env)
    try:
        yield use
    finally:
        for k, v in saved.items():
            os.environ.pop(k, None)
            if v is not None:
                os.environ[k] = v


def numpy_vs_compiled(fmus: dict[str, Path], rounds: int = 3):
    """Section 3: per evaluation, numpy, compiled on one thread and on all, in machine-reference
    units, interleaved over ``rounds``."""
    import numba
    ref = machine_reference()
    insts = {"body": [Instance(fmus["AeroIc3xBody"], "body")],
             "one fin": [Instance(fmus["AeroIc3xFin"], "fin1")],
             "four fins": [Instance(fmus["AeroIc3xFin"], f"fin{k + 1}") for k in range(4)],
             "fin set": [Instance(fmus["AeroIc3xFinSet"], "fins")]}
    insts["body"][0].initialize({**REF, "method": 1})
    for k, (inst, roll) in enumerate(zip(insts["four fins"], FIN_ROLL.values())):
        inst.initialize({**REF, "method": 1, "mount_roll": roll})
    insts["one fin"][0].initialize({**REF, "method": 1, "mount_roll": 0.0})
    insts["fin set"][0].initialize({**REF, "method": 1, **{
        f"mount_roll[{k + 1}]": r for k, r in enumerate(FIN_ROLL.values())}})
    for group in insts.values():
        for inst in group:
            inst.set(FLIGHT)
    cycles = {label: [evaluation(i) for i in group] for label, group in insts.items()}
    times = {label: {m: (float("inf"),) * 2 for m in MODES} for label in cycles}
    with _environment() as use:
        for _ in range(rounds):
            for label, group in cycles.items():
                for mode, env in MODES.items():
                    use(env)
                    t = _timed(lambda: [c() for c in group])
                    times[label][mode] = min(times[label][mode], t)
    print(f"\nAero evaluations as the doublet asks for them (set motion, get all outputs); "
          f"machine reference: shock-expansion on 21,315 panels {ref * 1e3:.2f} ms; numba "
          f"threads {numba.config.NUMBA_NUM_THREADS}; load {os.getloadavg()[0]:.1f}")
    print(f"{'':10} {'numpy':>8} {'1 thread':>9} {'all':>8}   (wall, reference units)   "
          f"numpy / 1 thread, / all   CPU s per wall s: 1 thread, all")
    for label, t in times.items():
        w = {m: t[m][0] / ref for m in MODES}
        cpu = {m: t[m][1] / t[m][0] for m in MODES}
        print(f"{label:10} {w['numpy']:8.3f} {w['1 thread']:9.3f} {w['all threads']:8.3f}"
              f"   {w['numpy'] / w['1 thread']:24.2f} {w['numpy'] / w['all threads']:6.2f}"
              f"   {cpu['1 thread']:22.2f} {cpu['all threads']:5.2f}")
    for mode in MODES:
        print(f"four single-fin FMUs / fin-set FMU, {mode}: "
              f"{times['four fins'][mode][0] / times['fin set'][mode][0]:.2f}")
    for group in insts.values():
        for inst in group:
            inst.close()


def _set_instances(folder: Path) -> dict[str, Instance]:
    """The body and the fin-set FMU of ``folder``, initialised as the doublet runs them."""
    body = Instance(folder / "AeroIc3xBody.fmu", "body")
    body.initialize({**REF, "method": 1})
    fins = Instance(folder / "AeroIc3xFinSet.fmu", "fins")
    fins.initialize({**REF, "method": 1, **{
        f"mount_roll[{k + 1}]": r for k, r in enumerate(FIN_ROLL.values())}})
    for inst in (body, fins):
        inst.set(FLIGHT)
    return {"body": body, "fin set": fins}


def before_after(old: Path, new: Path, rounds: int = 5):
    """Body and fin-set FMUs of ``old`` against ``new`` per evaluation, interleaved."""
    ref = machine_reference()
    insts = {"old": _set_instances(old), "new": _set_instances(new)}
    cycles = {v: {k: evaluation(i) for k, i in d.items()} for v, d in insts.items()}
    modes = {**{m: MODES[m] for m in ("1 thread", "all threads")}, **EXACT}
    best = {}
    with _environment() as use:
        for _ in range(rounds):
            for label in ("body", "fin set"):
                for mode, env in modes.items():
                    use(env)
                    for version in ("old", "new"):
                        key = (label, mode, version)
                        t = _timed(cycles[version][label])
                        best[key] = tuple(min(a, b) for a, b in zip(best.get(key, t), t))
    print(f"\nBefore/after per evaluation (set motion, get all outputs), interleaved, best of "
          f"{rounds}; machine reference {ref * 1e3:.2f} ms = 1 unit; load "
          f"{os.getloadavg()[0]:.1f}\nold: {old}\nnew: {new}")
    print(f"{'':8} {'mode':12} {'old wall':>9} {'new wall':>9} {'new/old':>8} "
          f"{'old CPU':>8} {'new CPU':>8} {'new/old':>8}   (reference units)")
    for label in ("body", "fin set"):
        for mode in modes:
            (wo, co), (wn, cn) = best[(label, mode, "old")], best[(label, mode, "new")]
            print(f"{label:8} {mode:12} {wo / ref:9.3f} {wn / ref:9.3f} {wn / wo:8.3f} "
                  f"{co / ref:8.3f} {cn / ref:8.3f} {cn / co:8.3f}")
    for d in insts.values():
        for inst in d.values():
            inst.close()


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    names = ("AeroIc3xBody", "AeroIc3xFin", "AeroIc3xFinSet")
    if "--evaluations" in argv:  # section 3 only
        if "--fmu-dir" in argv:
            folder = Path(argv[argv.index("--fmu-dir") + 1])
            if "--baseline-dir" in argv:
                before_after(Path(argv[argv.index("--baseline-dir") + 1]), folder)
                return
            numpy_vs_compiled({n: folder / f"{n}.fmu" for n in names})
            return
        with tempfile.TemporaryDirectory() as tmp:
            numpy_vs_compiled({n: packaging.build_fmu(catalog.SPECS[n], Path(tmp))
                               for n in names})
        return
    print("IC3X, shock-expansion + 3rd-order piston, forces and moments (one core)")
    print(f"{'target':>8} {'panels':>8} {'loads ms':>9} {'geometry ms':>12} {'ratio':>6} {'us/panel':>9}")
    for target in (2000, 5000, 20000, 26000, 80000):
        mesh = ic3x.ic3x_mesh(target)
        x, tri = mesh.vertices, mesh.triangles
        vel = np.cross([0.0, 0.1, 0.0], x)
        t = per_call(lambda: pa.loads(x, tri, mach=6.5, p_inf=3000.0, alpha=0.04, beta=0.0,
                                      vertex_velocity=vel, a_inf=300.0))
        g = per_call(lambda: pa.triangle_geometry(x, tri))
        print(f"{target:8d} {len(tri):8d} {t * 1e3:9.2f} {g * 1e3:12.2f} {t / g:6.1f} "
              f"{t / len(tri) * 1e6:9.3f}")
    print("(the seed's 21,315-panel shock-expansion solution took 6 s per evaluation)")
    with tempfile.TemporaryDirectory() as tmp:
        fmu = packaging.build_fmu(catalog.SPECS["AeroIc3xVehicle"], Path(tmp))
        with Instance(fmu) as inst:
            inst.initialize()
            f = inst.fmu
            ins = ["Mach", "p_inf", "T_inf", "rho_inf", "alpha"]
            vr_in = (ctypes.c_uint32 * 5)(*inst.vr(ins))
            vals = (ctypes.c_double * 5)(6.5, 3000.0, 220.0, 0.05, 0.04)
            outs = inst.outputs()
            vr_out = (ctypes.c_uint32 * len(outs))(*inst.vr(outs))
            buf = (ctypes.c_double * len(outs))()
            fn = {n: getattr(f.dll, n) for n in ("fmi2SetReal", "fmi2DoStep", "fmi2GetReal")}
            t = [0.0]

            def cycle():
                vals[4] += 1e-9  # a new angle of attack each call: no result can be reused
                fn["fmi2SetReal"](f.component, vr_in, 5, vals)
                fn["fmi2DoStep"](f.component, t[0], 1e-3, 1)
                fn["fmi2GetReal"](f.component, vr_out, len(outs), buf)
                t[0] += 1e-3
            c = per_call(cycle)
            data = Path(inst.unzip) / "resources" / "data" / "aero.npz"
            n_panels = len(np.load(data)["triangles"])
            print(f"AeroIc3xVehicle FMU ({n_panels} panels, {len(outs)} outputs): "
                  f"set(5)+doStep+get(all) {c * 1e3:.2f} ms")
        numpy_vs_compiled({n: packaging.build_fmu(catalog.SPECS[n], Path(tmp)) for n in names})
        print(f"(compiled kernel available: {panel_kernels.available()})")


if __name__ == "__main__":
    main()
