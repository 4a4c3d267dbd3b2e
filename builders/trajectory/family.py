"""The family of seed Figure 6.18 and the representative case (seed 6.2.3), their outputs and
the ``hsv trajectory`` command.

Outputs of :func:`write_case` (one trajectory): ``<stem>.csv`` (t, altitude, range, Mach,
flight-path angle, angle of attack: the re-integrated trajectory every 0.1 s and at t_f, the
seed's 0.1 s records of 6.2.4), ``<stem>.toml`` (the angle of attack as a scenario input
schedule, ``[inputs."NAME"]`` with times, values [rad] and linear interpolation, the form of
``models_xml/scenarios/*.toml``) and ``<stem>.png`` (the time histories of seed Figure 6.19).
:func:`write_family` adds ``family.csv`` (one row per case) and ``family.png`` (altitude
against range, the representative case bold, as seed Figure 6.18).
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hsv_cosim.fmus.physics.atmosphere import us1976

from . import ocp
from .dynamics import PointMass
from .polars import INLET_DRAG_FACTOR, Polars, cached_table

#: seed 6.2.3: initial Mach numbers and altitudes (50 .. 100 kft) of Figure 6.18
FAMILY_MACH = (5.0, 6.0, 7.0, 8.0, 9.0, 10.0)
FAMILY_ALT = (15.24e3, 18.29e3, 21.34e3, 24.38e3, 27.43e3, 30.48e3)
#: seed 6.2.3: the representative case and what the seed reports of it
REPRESENTATIVE = (6.0, 22.9e3)
SEED_REPRESENTATIVE = {"time_s": 37.5, "range_m": 49.1e3, "final_mach": 2.6}
AERO_FMU = "AeroIc3xVehicle"
CSV_STEP = 0.1  # s


@dataclass
class CaseResult:
    """A solved case and the check of its re-integration (final-state differences, SI)."""

    trajectory: ocp.Trajectory
    reintegration_error: np.ndarray   #: |collocated - solve_ivp| at t_f, (h, x, v, gamma)

    def row(self) -> dict:
        tr, k = self.trajectory, self.trajectory.kkt
        return {"mach0": tr.problem.mach0, "alt0_m": tr.problem.h0, "success": tr.success,
                "time_s": tr.tf, "range_m": tr.states[1, -1], "final_mach": tr.mach[-1],
                "final_speed_m_s": tr.states[2, -1],
                "final_gamma_deg": math.degrees(tr.states[3, -1]),
                "min_mach": float(tr.mach.min()), "max_mach": float(tr.mach.max()),
                "stationarity": k["stationarity"], "violation": k["violation"],
                "reintegration_dh_m": self.reintegration_error[0],
                "reintegration_dv_m_s": self.reintegration_error[2],
                "iterations": tr.iterations}


def vehicle_from_fmu(fmu: Path, cache_dir: Path | None = None,
                     drag_factor: float = INLET_DRAG_FACTOR, **grid) -> PointMass:
    """The point mass with the polars of the aero FMU at ``fmu`` (table cached in ``cache_dir``,
    default a ``polars`` folder beside the FMU)."""
    cache = Path(cache_dir) if cache_dir else Path(fmu).parent / "polars"
    pol = Polars(cached_table(Path(fmu), cache, **grid), drag_factor)
    return PointMass(pol, pol.s_ref)


def solve_case(vehicle: PointMass, mach0: float, h0: float, n_segments: int = 30,
               alpha_rate: float | None = None, warm: ocp.Trajectory | None = None
               ) -> CaseResult:
    """Optimise one case and re-integrate it: from ``warm`` (the solution of a neighbouring
    case) when given, and from the push-over guess when that fails or none is given."""
    problem = ocp.Problem(mach0, h0, n_segments=n_segments, alpha_rate=alpha_rate)
    tr = ocp.solve(problem, vehicle, guess=warm)
    if not tr.success and warm is not None:
        tr = ocp.solve(problem, vehicle)
    sol = tr.reintegrate()
    return CaseResult(tr, np.abs(sol.y[:, -1] - tr.states[:, -1]))


def sampled(tr: ocp.Trajectory, step: float = CSV_STEP) -> dict:
    """The re-integrated trajectory every ``step`` s and at t_f (SI units, angles in rad)."""
    t = np.unique(np.r_[np.arange(0.0, tr.tf, step), tr.tf])
    y = tr.reintegrate().sol(t)
    return {"t": t, "alt": y[0], "range": y[1], "mach": y[2] / us1976(np.maximum(y[0], 0.0)).a,
            "speed": y[2], "gamma": y[3], "alpha": tr.alpha_at(t)}


def schedule_samples(tr: ocp.Trajectory) -> tuple[np.ndarray, np.ndarray]:
    """The optimised angle of attack [rad] at the collocation's nodes and midpoints (times
    [s], values), to be interpolated linearly (the control is quadratic on each segment;
    linear interpolation of these samples differs from it by less than 0.01 deg on 20
    segments, the tests' mesh)."""
    t = np.linspace(0.0, tr.tf, 2 * tr.alpha_mid.size + 1)
    return t, tr.alpha_at(t)


def schedule_toml(tr: ocp.Trajectory, input_name: str = "aero.alpha") -> str:
    """The optimised angle of attack as a scenario input schedule (TOML fragment) of
    :func:`schedule_samples`, linear in between."""
    t, u = schedule_samples(tr)
    p = tr.problem
    fmt = lambda xs, d: ", ".join(f"{x:.{d}f}" for x in xs)  # noqa: E731
    return (f"# IC3X terminal trajectory of maximum final kinetic energy (hsv trajectory): from "
            f"Mach {p.mach0:g} at {p.h0:g} m,\n# level, to the ground in {tr.tf:.2f} s, range "
            f"{tr.states[1, -1]:.0f} m, final Mach {tr.mach[-1]:.3f}. Angle of attack [rad].\n"
            f'[inputs."{input_name}"]\ntimes = [{fmt(t, 4)}]\nvalues = [{fmt(u, 6)}]\n'
            f'interpolation = "linear"\n')


def write_case(res: CaseResult, out: Path, stem: str, input_name: str = "aero.alpha",
               plot: bool = True) -> list[Path]:
    """CSV, TOML schedule and (``plot``) the figure of one case."""
    out.mkdir(parents=True, exist_ok=True)
    s = sampled(res.trajectory)
    csv_path = out / f"{stem}.csv"
    with csv_path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_s", "alt_m", "range_m", "mach", "speed_m_s", "gamma_deg", "alpha_deg"])
        for i in range(s["t"].size):
            w.writerow([f"{s['t'][i]:.4f}", f"{s['alt'][i]:.3f}", f"{s['range'][i]:.3f}",
                        f"{s['mach'][i]:.5f}", f"{s['speed'][i]:.3f}",
                        f"{math.degrees(s['gamma'][i]):.5f}", f"{math.degrees(s['alpha'][i]):.5f}"])
    toml_path = out / f"{stem}.toml"
    toml_path.write_text(schedule_toml(res.trajectory, input_name))
    paths = [csv_path, toml_path]
    if plot:
        paths.append(_plot_case(s, res.trajectory, out / f"{stem}.png"))
    return paths


def _plot_case(s: dict, tr: ocp.Trajectory, path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    ax[0, 0].plot(s["t"], s["alt"] / 1e3)
    ax[0, 0].set(ylabel="altitude [km]")
    ax[0, 1].plot(s["t"], s["speed"])
    ax[0, 1].set(ylabel="speed [m/s]")
    ax[1, 0].plot(s["t"], np.degrees(s["alpha"]))
    ax[1, 0].set(ylabel="angle of attack [deg]", xlabel="t [s]")
    ax[1, 1].plot(s["t"], np.degrees(s["gamma"]))
    ax[1, 1].set(ylabel="flight-path angle [deg]", xlabel="t [s]")
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    p = tr.problem
    fig.suptitle(f"IC3X terminal trajectory from Mach {p.mach0:g}, {p.h0 / 1e3:.1f} km: "
                 f"{tr.tf:.1f} s, {tr.states[1, -1] / 1e3:.1f} km, final Mach {tr.mach[-1]:.2f}\n"
                 f"(seed Figure 6.19, Mach 6, 22.9 km: 37.5 s, 49.1 km, final Mach 2.6)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def solve_family(vehicle: PointMass, machs=FAMILY_MACH, alts=FAMILY_ALT, n_segments: int = 30,
                 progress=None) -> list[CaseResult]:
    """Every (Mach, altitude) of the grid, each started from the last converged case (a
    neighbour: warm starts converge in fewer iterations); ``progress(text)`` after each case."""
    out, last = [], None
    for m in machs:
        for h in alts:
            out.append(solve_case(vehicle, m, h, n_segments, warm=last))
            if out[-1].trajectory.success:
                last = out[-1].trajectory
            if progress:
                r = out[-1].row()
                progress(f"Mach {m:g}, {h / 1e3:.1f} km: {r['time_s']:.1f} s, "
                         f"{r['range_m'] / 1e3:.1f} km, final Mach {r['final_mach']:.2f}"
                         f"{'' if r['success'] else '  NOT CONVERGED'}")
    return out


def write_family(results: list[CaseResult], out: Path, representative: CaseResult | None = None,
                 plot: bool = True) -> list[Path]:
    """``family.csv`` and (``plot``) ``family.png``."""
    out.mkdir(parents=True, exist_ok=True)
    rows = [r.row() for r in results]
    path = out / "family.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    paths = [path]
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 5))
        for r in results:
            tr = r.trajectory
            ax.plot(tr.states[1] / 1e3, tr.states[0] / 1e3, lw=0.8,
                    color=plt.cm.viridis((tr.problem.mach0 - 5.0) / 5.0))
        if representative is not None:
            tr = representative.trajectory
            ax.plot(tr.states[1] / 1e3, tr.states[0] / 1e3, "k", lw=2.5,
                    label=f"Mach {tr.problem.mach0:g}, {tr.problem.h0 / 1e3:.1f} km")
            ax.legend()
        sm = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(5, 10))
        fig.colorbar(sm, ax=ax, label="initial Mach")
        ax.set(xlabel="range [km]", ylabel="altitude [km]",
               title="IC3X terminal trajectories of maximum final kinetic energy (seed Fig. 6.18)")
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "family.png", dpi=120)
        plt.close(fig)
        paths.append(out / "family.png")
    return paths
