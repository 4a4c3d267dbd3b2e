"""The ``hsv`` command line: build, validate and inspect the suite's FMUs, fly the NESC checks.

Errors are reported in one place (:func:`main`): a bad input (a file that is not what the
command takes, a wrong key or value) is one line ``hsv <cmd>: <file>: <what>`` and exit status 2,
a run or build that fails is exit status 1, Ctrl-C is exit status 130 (``hsv run`` stops at the
end of a window, closes and keeps its results and says where they are).

Commands of other parts of the suite (``hsv build``, in the builders) are added by the
functions registered in the entry-point group ``hsv_cosim.commands`` (pyproject.toml): each
takes the sub-command parsers and adds its own, so the master imports nothing of the builders.
Default folders are the working directory's, never the repository's: FMUs in
``$HSV_BUILD_DIR`` or ``./build/fmus``; the results of ``hsv nesc`` and of a shipped scenario
in ``./results`` (a scenario of one's own writes beside itself unless it says otherwise).
"""
from __future__ import annotations

import argparse
import sys
import zipfile
from importlib.metadata import entry_points
from pathlib import Path

from .shipped import scenario_path
from .ssp import BUILD_DIR_ENV, default_fmu_dir

#: the entry-point group of the functions that add commands to ``hsv``
COMMANDS_GROUP = "hsv_cosim.commands"
_BUILD_DEFAULT = f"${BUILD_DIR_ENV}, else ./build/fmus"


def _fmu_paths(given, build_dir: Path) -> list[Path]:
    if given:
        return [Path(p) for p in given]
    paths = sorted(Path(build_dir).glob("*.fmu"))
    if not paths:
        raise SystemExit(f"hsv validate: no FMU given and none in {build_dir}; run 'hsv build' first")
    return paths


def _cmd_validate(args) -> int:
    from .validation import validate
    failed = 0
    build_dir = Path(args.build_dir) if args.build_dir else default_fmu_dir()
    for path in _fmu_paths(args.fmus, build_dir):
        report = validate(path)
        print(report.text())
        failed += not report.ok
    print(f"{failed} FMU(s) with problems" if failed else "all FMUs valid")
    return 1 if failed else 0


def _cmd_info(args) -> int:
    from .info import describe
    print(describe(Path(args.fmu)))
    return 0


def _cmd_nesc(args) -> int:
    from .nesc import run_check_cases
    fmu = Path(args.fmu) if args.fmu else default_fmu_dir() / "SixDofBody.fmu"
    return run_check_cases(fmu, Path(args.reference) if args.reference else None, Path(args.out))


def _cmd_run(args) -> int:
    from .scenario import run_scenario
    results = Path(args.results) if args.results else None
    if args.scenario is None:  # the product's one command: the default scenario, FMUs built first
        from .default_run import run_default
        if args.resume or args.fmu_dir:
            raise ValueError("--resume and --fmu-dir need a SCENARIO; 'hsv run' alone builds the "
                             f"default scenario's FMUs into {_BUILD_DEFAULT}")
        summary = run_default(results=results, stop=args.stop, progress=not args.quiet)
    else:
        summary = run_scenario(Path(args.scenario), results, progress=not args.quiet,
                               resume=Path(args.resume) if args.resume else None,
                               fmu_dirs=[Path(d) for d in args.fmu_dir] + [default_fmu_dir()],
                               stop=args.stop)
    resumed = ("" if summary.get("resumed_at") is None else
               f"resumed at t = {summary['resumed_at']:.6g} s, ")
    print(f"{resumed}reached t = {summary['time']:.6g} s in {summary['windows']} windows, wall "
          f"time {summary['wall_time']:.3g} s (real-time factor {summary['real_time_factor']:.3g})")
    if summary["mean_iterations"]:
        print("mean iterations per window: " + ", ".join(
            f"{g} {n:.2f}" for g, n in summary["mean_iterations"].items()))
    for w in summary["warnings"]:
        print(f"warning: {w}")
    print(f"results: {summary['results']}")
    if summary.get("page"):
        print(f"summary: {summary['page']}  (look at this first)")
    if summary["expectations"]:
        from .expectations import EXIT_FAILED, failed, table
        print(f"\nexpectations ({summary['junit']}):\n{table(summary['expectations'])}")
        if failed(summary["expectations"]):
            return EXIT_FAILED
    return 0


def _cmd_check(args) -> int:
    from . import system_check
    path = Path(args.system)
    dirs = [Path(d) for d in args.fmu_dir] + [default_fmu_dir()]
    if path.suffix.lower() == ".toml":
        findings = system_check.check_scenario(path, dirs)
    else:
        findings = system_check.check(path, dirs)
    print(system_check.report(findings))
    return 1 if any(f.severity == "error" for f in findings) else 0


def _cmd_export_ssp(args) -> int:
    from . import ssp
    system = ssp.read_system(Path(args.system))
    fmus = ssp.resolve_fmus(system, [Path(d) for d in args.fmu_dir] + [default_fmu_dir()])
    ssp.write_ssp(system, fmus, Path(args.out))
    print(f"wrote {args.out} ({len(fmus)} FMUs inside)")
    return 0


def check_results_csv(path: Path, variables=()) -> None:
    """Refuse, naming the file, anything that is not a results CSV of ``hsv run`` (a header line
    whose first column is ``time``, then rows of as many numbers) or lacks ``variables``."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{path}: is a folder, not a results CSV")
    if not path.is_file():
        raise FileNotFoundError(f"{path}: does not exist")
    try:
        with open(path, encoding="utf-8") as f:
            header, row = f.readline(), f.readline()
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a results CSV: not text") from None
    names = [h.strip().strip('"') for h in header.strip().split(",")]
    if names[0] != "time":
        raise ValueError(f"{path}: not a results CSV: its first line {header.strip()[:60]!r} does "
                         "not start with a \"time\" column (hsv run writes RESULTS.csv with one)")
    if not row.strip():
        raise ValueError(f"{path}: results CSV with a header but no rows")
    fields = row.strip().split(",")
    try:
        [float(x) for x in fields]
    except ValueError:
        raise ValueError(f"{path}: not a results CSV: its second line is not numbers") from None
    if len(fields) != len(names):
        raise ValueError(f"{path}: not a results CSV: {len(names)} columns in the header, "
                         f"{len(fields)} in the first row")
    missing = [v for v in variables if v not in names[1:]]
    if missing:
        shown = ", ".join(names[1:13]) + (" ..." if len(names) > 13 else "")
        raise ValueError(f"{path}: no column {', '.join(map(repr, missing))}; its columns: {shown}")


def _cmd_plot(args) -> int:
    from .plots import plot_results
    check_results_csv(Path(args.results), args.variables or ())
    for f in plot_results(Path(args.results), Path(args.out) if args.out else None,
                          args.variables or None):
        print(f"figure {f}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="hsv", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    for provider in sorted(entry_points(group=COMMANDS_GROUP), key=lambda e: e.name):
        try:
            provider.load()(sub)  # e.g. hsv_cosim.builders.cli:register adds "build"
        except Exception as e:  # noqa: BLE001 - one broken plugin must not take down hsv
            print(f"hsv: warning: command plugin {provider.name} ({provider.value}) skipped: "
                  f"{type(e).__name__}: {e}", file=sys.stderr)

    v = sub.add_parser("validate", help="fmpy validation, FMI 2.0 XSD and the suite's own checks")
    v.add_argument("fmus", nargs="*", metavar="FMU")
    v.add_argument("--build-dir", default=None, help=f"default: {_BUILD_DEFAULT}")
    v.set_defaults(func=_cmd_validate)

    i = sub.add_parser("info", help="list an FMU's variables with causality, units and start values")
    i.add_argument("fmu", metavar="FMU")
    i.set_defaults(func=_cmd_info)

    r = sub.add_parser("run", help="run a scenario (TOML) and write results, log and summary")
    r.add_argument("scenario", metavar="SCENARIO", type=lambda s: str(scenario_path(s)),
                   nargs="?", default=None,
                   help="a scenario file, or the name of a shipped one (ic3x_rigid_glide); "
                        "none: the default scenario, the IC3X terminal phase with all six "
                        f"disciplines, its FMUs built first into {_BUILD_DEFAULT}")
    r.add_argument("--stop", type=float, default=None, metavar="T",
                   help="stop time in place of the scenario's (a shorter run)")
    r.add_argument("--results", default=None,
                   help="results CSV (default: the scenario's; for a shipped scenario "
                        "./results/<name>.csv)")
    r.add_argument("--fmu-dir", action="append", default=[],
                   help="folder to look for FMUs in (repeatable; the build folder, "
                        f"{_BUILD_DEFAULT}, is searched last)")
    r.add_argument("--resume", default=None, metavar="CHECKPOINT",
                   help="continue from a checkpoint written by an earlier run of this scenario")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=_cmd_run)

    c = sub.add_parser("check", help="check a system (.ssd, .ssp) or a scenario (its system, plan "
                                     "and start values) against its FMUs before a run: units, "
                                     "causality, undriven inputs, limits, builds, rollback; "
                                     "exit 1 on an error")
    c.add_argument("system", metavar="SYSTEM", type=lambda s: str(scenario_path(s)),
                   help=".ssd, .ssp, a scenario (TOML) or the name of a shipped scenario")
    c.add_argument("--fmu-dir", action="append", default=[],
                   help=f"folder to look for FMUs in (repeatable; then {_BUILD_DEFAULT})")
    c.set_defaults(func=_cmd_check)

    e = sub.add_parser("export-ssp", help="write a self-contained .ssp archive (FMUs inside)")
    e.add_argument("system", metavar="SYSTEM", help=".ssd file, .ssp archive or folder")
    e.add_argument("out", metavar="OUT.ssp")
    e.add_argument("--fmu-dir", action="append", default=[])
    e.set_defaults(func=_cmd_export_ssp)

    pl = sub.add_parser("plot", help="figures of a results CSV and its window log")
    pl.add_argument("results", metavar="RESULTS.csv")
    pl.add_argument("--out", default=None, help="folder for the figures (default: beside it)")
    pl.add_argument("variables", nargs="*", metavar="VARIABLE", help="columns to plot")
    pl.set_defaults(func=_cmd_plot)

    from . import sweep
    sweep.register(sub)
    from . import flutter, linearize
    linearize.register(sub)
    flutter.register(sub)
    from . import trim_scenario
    trim_scenario.register(sub)
    from . import summary
    summary.register(sub)
    from . import heated_flutter
    heated_flutter.register(sub)
    n = sub.add_parser("nesc", help="fly NASA NESC 6-DOF check cases 1 and 2 through the 6-DOF "
                                    "FMU, plot ours against the NASA tools and give a verdict: "
                                    "a PASS/FAIL table of each quantity against its tolerance "
                                    "(exit 1 when one is out of it; no verdict without the data)")
    n.add_argument("--fmu", default=None,
                   help=f"the 6-DOF FMU (default: SixDofBody.fmu in {_BUILD_DEFAULT})")
    n.add_argument("--ref", "--reference", dest="reference", default=None, metavar="DIR",
                   help="folder of the NESC CSV files (default: $HSV_NESC_DIR, else "
                        "../shared/reference/nesc from the working directory)")
    n.add_argument("--out", default=str(Path("results") / "nesc"))
    n.set_defaults(func=_cmd_nesc)
    return p


#: the argument each command is about: named in a message that does not name a file itself
_SUBJECT = {"info": "fmu", "run": "scenario", "check": "system", "plot": "results", "nesc": "fmu",
            "export-ssp": "system"}

BAD_INPUT = (KeyError, ValueError, OSError, zipfile.BadZipFile)  # ValueError: also our
#                                    ScenarioError, SspError, CheckpointError, UnicodeDecodeError


def _what(e: BaseException) -> str:
    """The text of a known error, without the exception class decoration."""
    if isinstance(e, KeyError) and e.args:
        return str(e.args[0])
    if isinstance(e, UnicodeDecodeError):
        return f"not UTF-8 text (byte {e.start})"
    if isinstance(e, zipfile.BadZipFile):
        return f"not a zip archive ({e})"
    if isinstance(e, OSError) and e.filename and e.strerror:
        return f"{e.filename}: {e.strerror}"
    return str(e) or type(e).__name__


def error_message(command: str, subject: str | None, e: BaseException) -> str:
    """``hsv <command>: <file>: <what>``; the file is added when the message does not name it."""
    from .checkpoint import CheckpointError
    from .scenario import ScenarioError
    from .ssp import SspError
    what = _what(e)
    names_its_file = (isinstance(e, (ScenarioError, SspError, CheckpointError))
                      or isinstance(e, OSError) and bool(e.filename))
    if subject and not names_its_file and subject not in what and Path(subject).name not in what:
        what = f"{subject}: {what}"
    return f"hsv {command}: {what}"


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    subject = getattr(args, _SUBJECT.get(args.command, ""), None)
    try:
        return args.func(args)
    except KeyboardInterrupt as e:  # Ctrl-C; hsv run says where it stopped and what it kept
        print(f"hsv {args.command}: {e or 'interrupted'}", file=sys.stderr)
        return 130
    except RuntimeError as e:  # a run or a build that failed (FMU error, no compiler, ...)
        print(error_message(args.command, None, e), file=sys.stderr)
        return 1
    except BAD_INPUT as e:  # bad input: files, names, values
        print(error_message(args.command, subject, e), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
