"""The README's aeroelastic doublet (issue 13): wall seconds per simulated second, with the
per-FMU and master breakdown of the issue's table and a machine-speed reference measured in
the same run, so that figures from two machines (or two loads of one) compare.

    python tests/benchmarks/bench_ic3x_doublet.py [--stop T] [--shift] [--fmu-dir DIR]
        [--csv OUT] [--compare BASE.csv] [--no-predictor] [--interval H] [--profile OUT]
        [--single-fins] [--fine-body] [--shaft-fins] [--cpu]

``--cpu`` times the breakdown and the total in the process's CPU seconds (all its threads)
instead of wall seconds: on a loaded shared machine the wall figures grow with the load, the
CPU figures much less (the before/after pairs of issue 13 are stated in them). Its clock is a
system call, 3-6 us here against 0.06 us for the wall clock: two per timed FMI call, about
0.5 CPU s per simulated s of the doublet's 56 calls a window, counted in the FMU rows.
``--shift`` moves the fin doublet (0.5-0.9 s) into the first 0.3 s, compressed twice (steps at
0.05, 0.15 and 0.25 s), so a short run covers the smooth phase and the doublet. ``--compare``
prints, per recorded signal, the largest difference against a CSV of an earlier run over that
signal's range (what issue 13's results tolerance is stated in). ``--single-fins`` runs the
shipped scenario's twin with four single-fin aero FMUs instead of the fin set, ``--fine-body``
the body aero on the fine mesh (AeroIc3xBody; from the shipped coarse-mesh trim: for speed
figures, its own trim is ``doublet_variants.write_body_scenario``), ``--shaft-fins`` the fins on their root shafts (system
``ic3x_aeroelastic_finset_shaft``, its FMUs AeroIc3xFinSetShaft and StructIc3xFinShaft in a
``--fmu-dir``) (:mod:`tests.benchmarks.doublet_variants`); ``HSV_NUMBA=0`` in
the environment forces the aero FMUs' numpy path. Not a test: the machine is
shared; the reference below is what the wall figures are to be read against.

Before/after on a shared machine: run the older code at the same time as the newer one, so
both see the same load (each takes one core), e.g. an older commit unpacked with ``git archive
COMMIT master fmus builders models_xml | tar -x -C OLD``, a folder PKG/hsv_cosim with links to
OLD's four folders, its FMUs built by ``hsv build ... --out OLD_FMUS`` from that checkout, and
``PYTHONPATH=PKG python tests/benchmarks/bench_ic3x_doublet.py --fmu-dir OLD_FMUS --scenario
OLD/models_xml/scenarios/ic3x_aeroelastic_doublet.toml`` beside the plain command.

Breakdown: each component's FMI calls are wrapped (from outside, by this script) with a timer
and a counter: an aero FMU computes its loads when its outputs are read (fmi2GetReal), a
structure in fmi2DoStep; "FMU state" is fmi2GetFMUstate/fmi2SetFMUstate; "master" is the rest
of the run's time (the engine, the accelerators, the CSV) less what the timers themselves cost
outside the intervals they record, their own row (the number of timed calls times that cost,
measured after the run on methods that do nothing: :func:`wrapper_cost`). "FMI call overhead" estimates
the part of the rows above that is the calls themselves, not the physics: the number of calls
times the cost of an empty one (a fmi2GetReal of one output of the 6-DOF FMU, whose outputs are
up to date after its step), measured after the run. ``--profile OUT`` writes a cProfile of the
run (``python -m pstats OUT``; the FMUs' Python code runs in this process and shows in it).
"""
from __future__ import annotations

import argparse
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO))

from hsv_cosim.fmus.physics import gas_dynamics as gd  # noqa: E402
from hsv_cosim.master.scenario import build, load_scenario  # noqa: E402

from tests.benchmarks import doublet_variants  # noqa: E402
from tests.benchmarks.timing import per_call  # noqa: E402

SCENARIO = REPO / "models_xml" / "scenarios" / "ic3x_aeroelastic_doublet.toml"
CALLS = {"get": "get", "set": "set", "do_step": "doStep", "get_state": "state",
         "set_state": "state"}
#: the table's rows: component name prefix -> row label
ROWS = [("aero_fin", "four fin aero"), ("aero", "body aero"), ("body", "6-DOF"),
        ("struct_fin", "four fin structures"), ("struct", "body structure")]


def machine_reference() -> float:
    """Seconds per shock-expansion evaluation (2.13-2.34) at Mach 6 on a fixed set of 21,315
    inclinations (the seed's SEP mesh size), every regime: the machine's speed at this kind of
    work, measured in the same run as the doublet."""
    theta = np.deg2rad(np.random.default_rng(2017).uniform(-50.0, 60.0, 21_315))
    return per_call(lambda: gd.shock_expansion_cp(6.0, theta))


def shift_doublet(inputs: dict) -> None:
    """The fin schedules' times t >= 0.5 s mapped to 0.05 + (t - 0.5)/2: the doublet inside
    the first 0.3 s."""
    for name, table in inputs.items():
        if ".delta[" in name:
            table["times"] = [t if t < 0.5 else 0.05 + (t - 0.5) / 2 for t in table["times"]]


#: the clock of the breakdown and the total: wall time, or with ``--cpu`` this process's CPU time
#: (every thread: the aero kernels' numba threads count), what a loaded shared machine does not
#: inflate (the wall figures are then the CPU figures times the load's share)
CLOCK = time.perf_counter


def instrument(components) -> dict:
    """Wrap every component's FMI methods with a timer and a counter (per component and call
    kind: ``stats[name][kind] = [calls, seconds]``)."""
    stats = defaultdict(lambda: defaultdict(lambda: [0, 0.0]))
    clock = CLOCK
    for name, comp in components.items():
        for method, kind in CALLS.items():
            fn = getattr(comp, method)

            def timed(*a, _fn=fn, _cell=stats[name][kind], **kw):
                t0 = clock()
                try:
                    return _fn(*a, **kw)
                finally:
                    _cell[0] += 1
                    _cell[1] += clock() - t0
            setattr(comp, method, timed)
    return stats


class _NoFmu:
    """The wrapped methods of a component, doing nothing (:func:`wrapper_cost`)."""

    def get(self, *a):
        return None

    set = do_step = get_state = set_state = get


def wrapper_cost(calls: int = 20_000) -> float:
    """Seconds per call that the timing wrapper of :func:`instrument` costs outside the interval
    it records (the call of the wrapper, its bookkeeping, the part of each clock read outside
    the interval): time of the benchmark, not of the master, which the master row (the rest of
    the run) would otherwise carry; measured on a component whose methods do nothing, in the
    clock of the run (with ``--cpu`` a system call of 3-6 us here)."""
    plain = _NoFmu()
    fake = _NoFmu()
    stats = instrument({"fake": fake})
    clock = CLOCK
    best = float("inf")
    for _ in range(3):
        stats["fake"]["get"][:] = [0, 0.0]
        t0 = clock()
        for _ in range(calls):
            fake.get(None)
        total = clock() - t0
        t0 = clock()
        for _ in range(calls):
            plain.get(None)
        bare = clock() - t0
        best = min(best, (total - stats["fake"]["get"][1] - bare) / calls)
    return max(best, 0.0)


def empty_call_cost(comp) -> float:
    """Seconds per fmi2GetReal of one output of ``comp`` when nothing is to be computed (the
    component's own method, not the timing wrapper of :func:`instrument`)."""
    vec = comp.vector([comp.md.outputs[0].variable.name])
    type(comp).get(comp, vec)  # brings the output up to date, if it was not
    return per_call(lambda: type(comp).get(comp, vec))


def run(stop: float, shift: bool, fmu_dirs, csv: Path, interval: float | None,
        predictor: bool | None, scenario: Path = SCENARIO, profile: Path | None = None,
        single_fins: bool = False, fine_body: bool = False, shaft_fins: bool = False):
    sc = load_scenario(scenario, fmu_dirs=fmu_dirs)
    if shaft_fins:
        doublet_variants.shaft_fins(sc, csv.parent / "shaft_system", fmu_dirs)
    if fine_body:
        doublet_variants.body_mesh(sc, csv.parent, doublet_variants.BODY_MESHES["fine"])
    if single_fins:
        doublet_variants.single_fins(sc, csv.parent)
    sc.experiment["stop"] = stop
    if interval:
        sc.experiment["output_interval"] = interval
    if shift:
        shift_doublet(sc.inputs)
    if predictor is False:
        for group in sc.plan["groups"].values():
            group.pop("predictor", None)
    with build(sc, results=csv) as sim:
        sim.initialize(self_test=False)
        kernel = warm_recurrence_kernel()
        stats = instrument(sim.components)
        prof = None
        if profile:
            import cProfile
            prof = cProfile.Profile()
            prof.enable()
        t0 = CLOCK()
        summary = sim.run()
        wall = CLOCK() - t0
        if prof is not None:
            prof.disable()
            prof.dump_stats(str(profile))
        empty = empty_call_cost(sim.components["body"])
    summary["recurrence_kernel_load"] = kernel
    summary["wrapper_cost"] = wrapper_cost()
    return wall, summary, stats, empty


def warm_recurrence_kernel() -> float:
    """Load the recurrence predictor's compiled fit before the timed run (its first call reads
    numba's cache: 0.5-0.7 CPU s once per process, which would otherwise land in the master row
    of whichever run calls it first); returns the clock seconds that took (0 when it was loaded
    already or numba is not used). A one-time cost of the process, reported beside the rows."""
    from hsv_cosim.master import acceleration
    t0 = CLOCK()
    acceleration.extrapolate_recurrence(np.linspace(0.0, 1.0, 48).reshape(24, 2), 6)
    return CLOCK() - t0


def report(stop, wall, summary, stats, ref, empty, rows=ROWS):
    """Print the run's table; ``rows`` (component name prefix -> row label, first match)
    label the components (another system's benchmark gives its own)."""
    windows = summary["windows_run"]
    print(f"\nIC3X aeroelastic doublet, {stop:g} s simulated, {windows} windows")
    print(f"machine reference (shock-expansion, 21,315 panels, mean of before and after): "
          f"{ref * 1e3:.3f} ms")
    what = "CPU" if CLOCK is time.process_time else "wall"
    print(f"{what}: {wall:.1f} s, {wall / stop:.1f} {what} s per simulated s "
          f"({wall / stop / ref:,.0f} reference evaluations per simulated s)")
    print(f"one-time, before the timed run (not in the rows): the recurrence predictor's "
          f"compiled fit loaded in {summary.get('recurrence_kernel_load', 0.0):.2f} {what} s")
    print("iterations per window: " + ", ".join(
        f"{g} {n:.2f}" for g, n in summary["mean_iterations"].items()))
    table = defaultdict(float)
    for name, kinds in stats.items():
        label = next(lab for prefix, lab in rows if name.startswith(prefix))
        table[label] += sum(s for k, (n, s) in kinds.items() if k != "state")
    state = sum(kinds["state"][1] for kinds in stats.values())
    table["FMU state (save + restore)"] = state
    n_all = sum(n for kinds in stats.values() for n, _ in kinds.values())
    wrappers = n_all * summary.get("wrapper_cost", 0.0)
    table["master (engine, accelerators, CSV)"] = wall - sum(table.values()) - wrappers
    table[f"this benchmark's timing wrappers, outside the rows above ({n_all / windows:.1f} "
          f"calls per window at {summary.get('wrapper_cost', 0.0) * 1e6:.2f} us)"] = wrappers
    print(f"\n| item | {what} s per simulated s |\n| --- | --- |")
    for label, s in table.items():
        print(f"| {label} | {s / stop:.2f} |")
    print(f"| total | {wall / stop:.2f} |")
    calls = defaultdict(int)
    for kinds in stats.values():
        for k, (n, _) in kinds.items():
            calls[k] += n
    n_calls = sum(n for k, n in calls.items() if k != "state")  # get, set, doStep
    print(f"| FMI call overhead, inside the FMU rows ({n_calls / windows:.1f} calls per window "
          f"at {empty * 1e6:.1f} us) | {n_calls * empty / stop:.2f} |")
    print("\nFMI calls per window: " + ", ".join(f"{k} {n / windows:.1f}"
                                               for k, n in sorted(calls.items())))
    steps = {name: kinds["doStep"][0] / windows for name, kinds in stats.items()}
    print("doStep per window: " + ", ".join(f"{n} {s:.2f}" for n, s in steps.items()))


def compare(csv: Path, base: Path):
    """Largest difference of every signal against ``base`` over the signal's range in base
    (a fin-set run and a single-fin one compare by :func:`.doublet_variants.single_fin_name`)."""
    from fmpy.util import read_csv
    a, b = read_csv(csv), read_csv(base)
    ours = {doublet_variants.single_fin_name(c): c for c in a.dtype.names[1:]}
    n = min(len(a), len(b))
    print(f"\nagainst {base} ({n} rows): largest |difference| / range of the signal")
    worst = 0.0
    for name in b.dtype.names[1:]:
        mine = a[ours[doublet_variants.single_fin_name(name)]]
        rng = float(np.ptp(b[name][:n])) or max(abs(float(b[name][0])), 1e-300)
        d = float(np.max(np.abs(mine[:n] - b[name][:n]))) / rng
        worst = max(worst, d)
        print(f"  {name:28s} {d:.2e}  (range {rng:.4g})")
    print(f"  worst: {worst:.2e}")
    return worst


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--shift", action="store_true", help="the doublet inside the first 0.3 s")
    ap.add_argument("--fmu-dir", action="append", default=[])
    ap.add_argument("--csv", type=Path, default=REPO / "results" / "bench_ic3x_doublet.csv")
    ap.add_argument("--compare", type=Path)
    ap.add_argument("--interval", type=float, help="output interval (default the scenario's)")
    ap.add_argument("--scenario", type=Path, default=SCENARIO,
                    help="another copy of the doublet scenario (an older checkout's)")
    ap.add_argument("--profile", type=Path, help="write a cProfile of the run to this file")
    ap.add_argument("--no-predictor", action="store_true",
                    help="the groups' first iterate without the predictor")
    ap.add_argument("--single-fins", action="store_true",
                    help="four single-fin aero FMUs instead of the fin set")
    ap.add_argument("--fine-body", action="store_true",
                    help="the body aero on the fine mesh (AeroIc3xBody)")
    ap.add_argument("--cpu", action="store_true",
                    help="time the breakdown and the total in this process's CPU seconds, not "
                         "wall seconds (a loaded shared machine)")
    ap.add_argument("--shaft-fins", action="store_true",
                    help="the fins on their root shafts (AeroIc3xFinSetShaft, "
                         "StructIc3xFinShaft)")
    args = ap.parse_args(argv)
    global CLOCK
    CLOCK = time.process_time if args.cpu else time.perf_counter
    dirs = [Path(d) for d in args.fmu_dir] + [REPO / "build" / "fmus"]
    ref_before = machine_reference()
    wall, summary, stats, empty = run(args.stop, args.shift, dirs, args.csv, args.interval,
                                      False if args.no_predictor else None, args.scenario,
                                      args.profile, args.single_fins, args.fine_body,
                                      args.shaft_fins)
    # the reference before and after the run, their mean: the load of a shared machine drifts
    ref_after = machine_reference()
    print(f"machine reference before the run {ref_before * 1e3:.3f} ms, after "
          f"{ref_after * 1e3:.3f} ms")
    report(args.stop, wall, summary, stats, 0.5 * (ref_before + ref_after), empty)
    if args.compare:
        compare(args.csv, args.compare)


if __name__ == "__main__":
    sys.exit(main())
