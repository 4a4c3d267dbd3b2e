"""Ours against libcosim (issue 13): the same exported system run by libcosimpy and by our
master in one benchmark run, so both see the same machine and load.

    python tests/benchmarks/bench_libcosim.py [--fmu-dir DIR] [--steps N] [--no-vehicle]
        [--clock wall|cpu]

1. Cheap FMUs: the two-mass oscillator (two suite test FMUs) exported as an .ssd, libcosim's
   fixed-step algorithm against our explicit Jacobi group (the same scheme: every FMU stepped
   over the window with the window-start values), with rollback (our default: every FMU's
   state saved at each window so a rejected window can be halved) and without it (what
   libcosim does). Each timed 3 times, interleaved, best kept. Per window per FMU.
2. The IC3X aeroelastic system of the doublet (8 instances, the fins' aero in one fin-set
   FMU) exported as .ssp (what ``hsv export-ssp`` writes), libcosim in a child process (an
   abort must not end the benchmark) against our explicit Jacobi run of ``--steps`` windows:
   the explicit variant of the doublet's system, physics-bound.

Only the stepping is timed (loading, instantiation and initialization are not), by the wall
clock or, with ``--clock cpu``, by the process's CPU time (every thread's: libcosim steps its
FMUs on worker threads), which a shared machine's load disturbs less. Not a test.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO))

from hsv_cosim.master import ssp  # noqa: E402
from hsv_cosim.master.component import Component  # noqa: E402
from hsv_cosim.master.plan import Group, Jacobi  # noqa: E402
from hsv_cosim.master.run import Experiment, Simulation  # noqa: E402
from tests.benchmarks import bench_master  # noqa: E402
from tests.fmu_factory import build_test_fmu  # noqa: E402

VEHICLE = REPO / "models_xml" / "ic3x_aeroelastic_finset.ssd"

CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}

#: libcosim over ``steps`` windows of an exported system, in a child process: prints the
#: stepping's time by the clock ``clock`` (a name of CLOCKS)
_CHILD = r"""
import json, sys, time
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.ERROR)
ex = CosimExecution.from_ssp_file({path!r})
clock = dict(wall=time.perf_counter, cpu=time.process_time)[{clock!r}]
t0 = clock()
ok = ex.step({steps!r})
print("RESULT " + json.dumps(dict(ok=bool(ok), seconds=clock() - t0)))
"""


def libcosim_child(path: Path, steps: int, clock: str) -> float:
    """Seconds of libcosim's ``steps`` windows of the system at ``path`` (child process)."""
    code = _CHILD.format(path=str(path), steps=steps, clock=clock)
    proc = subprocess.run([sys.executable, "-c", code],
                          capture_output=True, text=True, timeout=3600, cwd=path.parent)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    if proc.returncode or not lines:
        raise RuntimeError(f"libcosim failed (exit {proc.returncode}): {proc.stderr[-2000:]}")
    r = json.loads(lines[-1][len("RESULT "):])
    if not r["ok"]:
        raise RuntimeError("libcosim's step() returned false")
    return r["seconds"]


def ours_jacobi(system: ssp.System, fmus: dict, steps: int, clock: str,
                rollback: bool = False) -> float:
    """Seconds of our explicit Jacobi run of ``steps`` windows of ``system``."""
    comps = {n: Component(n, p) for n, p in fmus.items()}
    h = system.step_size
    with Simulation(comps, system.connections,
                    Group("root", list(system.components), order=Jacobi()),
                    Experiment(0.0, steps * h, h, rollback=rollback),
                    start_values={n: c.parameters for n, c in system.components.items()}) as sim:
        sim.initialize(self_test=False)
        t0 = CLOCKS[clock]()
        sim.run()
        return CLOCKS[clock]() - t0


def cheap_fmus(tmp: Path, clock: str):
    """Section 1: the two-mass system, ours and libcosim interleaved."""
    fmus = {c: build_test_fmu(bench_master.SLAVES, c, tmp) for c in ("Mass", "CoupledMass")}
    system = ssp.read_system(bench_master.SSD)
    system.step_size = bench_master.H
    folder = tmp / "export"
    folder.mkdir()
    for p in fmus.values():
        (folder / p.name).write_bytes(p.read_bytes())
    ssp.write_system(system, folder / "two_mass.ssd")
    plan = lambda: Group("root", ["m1", "m2"], order=Jacobi())  # noqa: E731
    best = {}
    for _ in range(2):  # interleaved: a change of load hits every variant alike
        c = CLOCKS[clock]
        for key, fn in (("libcosim", lambda: bench_master.libcosim_run(folder, c)),
                        ("ours, rollback", lambda: bench_master.master_run(fmus, plan, True, c)),
                        ("ours, no rollback",
                         lambda: bench_master.master_run(fmus, plan, False, c))):
            best[key] = min(best.get(key, float("inf")), fn())
    per = lambda s: s / bench_master.WINDOWS / 2 * 1e6  # noqa: E731
    print(f"two-mass system (2 cheap FMUs), {bench_master.WINDOWS} windows, explicit Jacobi, "
          f"{clock} time")
    for key, s in best.items():
        print(f"  {key:20s} {per(s):7.1f} us per window per FMU"
              + ("" if key == "libcosim" else f"   ours/libcosim {s / best['libcosim']:.2f}"))


def vehicle(tmp: Path, fmu_dirs, steps: int, clock: str):
    """Section 2: the aeroelastic IC3X, explicit, ours and libcosim."""
    system = ssp.read_system(VEHICLE)
    fmus = ssp.resolve_fmus(system, fmu_dirs)
    archive = ssp.write_ssp(system, fmus, tmp / "ic3x_aeroelastic.ssp")
    theirs = libcosim_child(Path(archive), steps, clock)
    ours = ours_jacobi(system, fmus, steps, clock)
    print(f"\nIC3X aeroelastic system ({len(fmus)} FMUs), {steps} windows of "
          f"{system.step_size:g} s, explicit Jacobi, no rollback, {clock} time")
    print(f"  libcosim {theirs:.2f} s, ours {ours:.2f} s: ours/libcosim {ours / theirs:.2f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", action="append", default=[])
    ap.add_argument("--steps", type=int, default=20, help="windows of the vehicle run")
    ap.add_argument("--no-vehicle", action="store_true", help="only the cheap FMUs")
    ap.add_argument("--clock", choices=sorted(CLOCKS), default="wall")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        cheap_fmus(tmp, args.clock)
        if not args.no_vehicle:
            vehicle(tmp, [Path(d) for d in args.fmu_dir] + [REPO / "build" / "fmus"],
                    args.steps, args.clock)


if __name__ == "__main__":
    sys.exit(main())
