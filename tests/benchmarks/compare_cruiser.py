"""The AFRL cruiser partitioned against monolithic from trim (seed 6.1.2, Table 6.2, Figures
6.3-6.6): the two shipped scenarios run with the open-loop elevon step, the pitch angle and
pitch rate RMSE between them (the seed: 0.14 deg and 0.58 deg/s over 3 s), the time histories
of position, velocity, Euler angles and body rates of both in one figure each, and the wall
time of each run with the per-FMU breakdown (the FMI calls timed from outside, as
:mod:`tests.benchmarks.bench_ic3x_doublet` does) against the seed's 14 and 32 minutes on an
8-core 2 GHz Xeon.

    python tests/benchmarks/compare_cruiser.py [--stop T] [--fmu-dir DIR] [--out DIR]
    python tests/benchmarks/compare_cruiser.py --variant monolithic --variant partitioned_rigid
        # the rigid pair too (the rigid partitioned RMSE against the rigid monolithic CSV)
    python tests/benchmarks/compare_cruiser.py --plot-only --out DIR   # figures of saved runs

Not a test (tests/test_cruiser.py runs a stated shorter part and checks the RMSE); the machine
is shared, so the wall times come with the machine reference of the doublet benchmark
(seconds per 21,315-panel shock-expansion evaluation) measured in the same run.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from hsv_cosim.fmus.physics.earth import R_MEAN  # noqa: E402
from hsv_cosim.master.scenario import build, load_scenario  # noqa: E402
from hsv_cosim.master.shipped import scenarios_dir  # noqa: E402

#: the seed's two (6.1.2): the flexible monolithic vehicle (one whole-vehicle dataset in the
#: fuselage modes) and the partitioned one (elastic fuselage, elevon sub-bodies)
VARIANTS = ("monolithic_flexible", "partitioned")
#: every variant that may run: the seed's two and the rigid pair (seed 6.1.1's rigid trims;
#: cruiser_monolithic.toml, cruiser_partitioned_rigid.toml), which the seed gives no time
#: history for
ALL_VARIANTS = VARIANTS + ("monolithic", "partitioned_rigid", "partitioned_rigid_surfaces")
#: each partitioned variant's monolithic twin, the RMSE's reference (the rigid surfaces on the
#: elastic fuselage: the seed's own flexible comparison, 6.1, the same three elastic DOFs)
TWIN = {"partitioned": "monolithic_flexible", "partitioned_rigid": "monolithic",
        "partitioned_rigid_surfaces": "monolithic_flexible"}
#: the seed's wall times for 3 s (6.1.2), minutes, 8-core 2.00 GHz Xeon
SEED_WALL_MIN = {"monolithic_flexible": 14.0, "partitioned": 32.0}
LINE_STYLE = {"monolithic_flexible": "-", "partitioned": "--", "monolithic": "-.",
              "partitioned_rigid": ":", "partitioned_rigid_surfaces": (0, (5, 1, 1, 1))}
#: the seed's RMSE between the two over 3 s (chapter 7): pitch angle, deg; pitch rate, deg/s
SEED_RMSE = {"theta_deg": 0.14, "q_deg_s": 0.58}
#: (figure, seed figure, [(column, label, scale)]): what Figures 6.3-6.6 draw
FIGURES = [
    ("position", "6.3", [("downrange", "north, m", 1.0), ("crossrange", "east, m", 1.0),
                         ("body.alt", "altitude, m", 1.0)]),
    ("velocity", "6.4", [("body.v_b[1]", "u, m/s", 1.0), ("body.v_b[2]", "v, m/s", 1.0),
                         ("body.v_b[3]", "w, m/s", 1.0)]),
    ("euler_angles", "6.5", [("body.euler[1]", "roll, deg", np.degrees(1.0)),
                             ("body.euler[2]", "pitch, deg", np.degrees(1.0)),
                             ("body.euler[3]", "yaw, deg", np.degrees(1.0))]),
    ("angular_rates", "6.6", [("body.omega_b[1]", "p, deg/s", np.degrees(1.0)),
                              ("body.omega_b[2]", "q, deg/s", np.degrees(1.0)),
                              ("body.omega_b[3]", "r, deg/s", np.degrees(1.0))]),
]


def rmse(mono, part, column: str) -> float:
    """Root mean square of the difference of ``column`` between the two results, over the
    monolithic one's output times (the partitioned one interpolated onto them; both record at
    the same interval, so this is a plain difference)."""
    other = np.interp(mono["time"], part["time"], part[column])
    return float(np.sqrt(np.mean((other - mono[column]) ** 2)))


def pitch_rmse(mono, part) -> dict:
    """{"theta_deg", "q_deg_s"}: the seed's two measures of agreement, in its units."""
    return {"theta_deg": float(np.degrees(rmse(mono, part, "body.euler[2]"))),
            "q_deg_s": float(np.degrees(rmse(mono, part, "body.omega_b[2]")))}


def _ground_track(res) -> dict:
    """North and east of the start along the round Earth (the systems' earth_model 2: radius
    R_MEAN, starting at lat0 = lon0 = 0 heading north), at the ground."""
    R = R_MEAN
    return {"downrange": R * (res["body.lat"] - res["body.lat"][0]),
            "crossrange": R * (res["body.lon"] - res["body.lon"][0])}


def draw_figures(results: dict, out_dir: Path) -> list[Path]:
    """One PNG per seed figure (6.3-6.6), every given variant's histories on each panel."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    tracks = {v: _ground_track(r) for v, r in results.items()}
    for name, seed_fig, panels in FIGURES:
        fig, axes = plt.subplots(len(panels), 1, figsize=(7, 7), sharex=True)
        for ax, (col, label, scale) in zip(axes, panels):
            for v, res in results.items():
                y = tracks[v][col] if col in tracks[v] else res[col]
                ax.plot(res["time"], scale * np.asarray(y), linestyle=LINE_STYLE[v], label=v)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
        axes[0].legend()
        axes[-1].set_xlabel("time, s")
        fig.suptitle(f"AFRL cruiser, rigid body {name.replace('_', ' ')} (seed Figure "
                     f"{seed_fig}): partitioned against monolithic", fontsize=10)
        fig.tight_layout()
        path = out_dir / f"cruiser_{name}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def _instrument(components) -> dict:
    from tests.benchmarks.bench_ic3x_doublet import instrument
    return instrument(components)


def run(variant: str, stop: float, fmu_dirs, out_dir: Path):
    """Run the shipped scenario ``variant`` to ``stop`` with every FMI call timed; returns
    (wall seconds, summary, per-component seconds, results CSV)."""
    sc = load_scenario(scenarios_dir() / f"cruiser_{variant}.toml", fmu_dirs=fmu_dirs)
    sc.experiment["stop"] = stop
    csv = out_dir / f"cruiser_{variant}.csv"
    with build(sc, results=csv) as sim:
        sim.initialize(self_test=False)
        stats = _instrument(sim.components)
        t0 = time.perf_counter()
        summary = sim.run()
        wall = time.perf_counter() - t0
    per_fmu = {name: sum(s for _, s in kinds.values()) for name, kinds in stats.items()}
    return wall, summary, per_fmu, csv


def report(variant, stop, wall, summary, per_fmu) -> dict:
    windows = summary["windows_run"]
    seed = (f"; seed: {SEED_WALL_MIN[variant]:g} min for 3 s on 8 cores, "
            f"{SEED_WALL_MIN[variant] * 60 / 3:.0f} s per simulated s"
            if variant in SEED_WALL_MIN else "")
    print(f"\ncruiser_{variant}: {stop:g} s simulated, {windows} windows, wall {wall:.1f} s "
          f"({wall / stop:.1f} wall s per simulated s{seed})")
    print("iterations per window: " + ", ".join(
        f"{g} {n:.2f}" for g, n in summary["mean_iterations"].items()))
    rows = defaultdict(float)
    for name, s in per_fmu.items():
        rows[name.split("_")[0] if name.startswith(("aero_", "struct_")) else name] += s
    rows["master (engine, accelerators, CSV)"] = wall - sum(per_fmu.values())
    print("| component | wall s per simulated s |\n| --- | --- |")
    for label, s in rows.items():
        print(f"| {label} | {s / stop:.2f} |")
    return {"wall": wall, "per_simulated_s": wall / stop, "windows": windows,
            "mean_iterations": summary["mean_iterations"], "breakdown": dict(rows)}


def _read(csv: Path):
    from fmpy.util import read_csv
    return read_csv(str(csv))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--stop", type=float, default=3.0)
    ap.add_argument("--fmu-dir", action="append", default=[])
    ap.add_argument("--out", type=Path, default=REPO / "results" / "cruiser")
    ap.add_argument("--plot-only", action="store_true",
                    help="no runs: the figures and RMSE of the CSVs already in --out")
    ap.add_argument("--variant", choices=ALL_VARIANTS, action="append",
                    help="run only this variant (repeatable; default the seed's two)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if not args.plot_only:
        from tests.benchmarks.bench_ic3x_doublet import machine_reference
        ref = machine_reference()
        print(f"machine reference (shock-expansion, 21,315 panels): {ref * 1e3:.3f} ms")
        timing = {"machine_reference_s": ref}
        for v in args.variant or VARIANTS:
            wall, summary, per_fmu, _ = run(v, args.stop, args.fmu_dir or None, args.out)
            timing[v] = report(v, args.stop, wall, summary, per_fmu)
        tag = "_".join(args.variant or VARIANTS)
        (args.out / f"timing_{tag}_{args.stop:g}s.json").write_text(json.dumps(timing, indent=1))
    results = {v: _read(args.out / f"cruiser_{v}.csv") for v in ALL_VARIANTS
               if (args.out / f"cruiser_{v}.csv").is_file()}
    for v, twin in TWIN.items():
        if v in results and twin in results:
            r = pitch_rmse(results[twin], results[v])
            print(f"\nRMSE {v} - {twin}: pitch angle {r['theta_deg']:.4f} deg, pitch rate "
                  f"{r['q_deg_s']:.4f} deg/s (seed, partitioned, over 3 s: "
                  f"{SEED_RMSE['theta_deg']} deg, {SEED_RMSE['q_deg_s']} deg/s)")
    for p in draw_figures(results, args.out):
        print(f"wrote {p}")


if __name__ == "__main__":
    main()
