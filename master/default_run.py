"""``hsv run`` without arguments: the product's one command. It runs the default scenario
(:data:`DEFAULT_SCENARIO`, the IC3X terminal phase with all six disciplines) on a fresh
machine: the FMUs its system names are built first into the build folder (``$HSV_BUILD_DIR``,
else ``./build/fmus``; one progress line per FMU, FMUs already built from the same code and
data kept), then the run writes results and the per-window log into ``./results/``, the
figures beside them and the one-page summary.

The FMUs are built by the builders, which the master does not import: the function that builds
them is the entry point ``build`` of the group :data:`PROVIDER_GROUP` (pyproject.toml:
``hsv_cosim.builders.fmu_provider:provide``), called with the FMU names, the build folder and a
function that prints a line.
"""
from __future__ import annotations

from importlib.metadata import entry_points
from pathlib import Path
from typing import Callable

from . import ssp
from .shipped import shipped_scenarios

#: the scenario ``hsv run`` runs without arguments
DEFAULT_SCENARIO = "ic3x_terminal"
#: the entry-point group of the function that builds FMUs by name (the builders')
PROVIDER_GROUP = "hsv_cosim.fmu_provider"


def default_scenario() -> Path:
    """The shipped default scenario's file."""
    return shipped_scenarios()[DEFAULT_SCENARIO]


def fmu_names(scenario: Path) -> list[str]:
    """The FMU names (file names without ``.fmu``) the scenario's system loads, in order."""
    from .scenario import load_scenario
    system = ssp.read_system(load_scenario(scenario).system_path)
    return list(dict.fromkeys(Path(c.source).stem for c in system.components.values()))


def provide_fmus(names: list[str], build_dir: Path,
                 report: Callable[[str], None] = print) -> list[Path]:
    """Build the FMUs ``names`` into ``build_dir`` unless they are there and current, through
    the builders' entry point; RuntimeError when no builder is installed."""
    found = [e for e in entry_points(group=PROVIDER_GROUP) if e.name == "build"]
    if not found:
        raise RuntimeError(f"no FMU builder installed (entry point 'build' in the group "
                           f"{PROVIDER_GROUP}): build the FMUs {', '.join(names)} into "
                           f"{build_dir} with 'hsv build', or reinstall hsv-cosim")
    return found[0].load()(names, Path(build_dir), report)


def write_figures(results: Path, report: Callable[[str], None] = print) -> list[Path]:
    """The figures of the run beside its results (:func:`.plots.plot_results`)."""
    from .plots import plot_results
    figures = list(plot_results(Path(results), None, None))
    for f in figures:
        report(f"figure {f}")
    return figures


def write_run_summary(results: Path, scenario: Path) -> Path | None:
    """The one-page summary of the run (:func:`.summary.write_summary`), None until that module
    exists."""
    # CALL SITE of the one-page summary (issue 16 item 2, another engineer's master/summary.py,
    # write_summary(results_csv, out_dir, scenario=None) -> Path): the default run ends here
    try:
        from .summary import write_summary
    except ImportError:
        return None
    return write_summary(Path(results), Path(results).parent, scenario=scenario)


def run_default(build_dir: Path | None = None, results: Path | None = None,
                stop: float | None = None, progress: bool = True,
                report: Callable[[str], None] = print) -> dict:
    """Build what the default scenario needs, run it (``stop``: an earlier stop time), write
    its figures and summary; returns the run's summary with ``figures`` and ``page`` (the
    one-page summary, or None) added."""
    from .scenario import run_scenario
    scenario = default_scenario()
    build_dir = Path(build_dir) if build_dir else ssp.default_fmu_dir()
    names = fmu_names(scenario)
    report(f"hsv run: the default scenario {DEFAULT_SCENARIO} ({scenario}); "
           f"{len(names)} FMUs in {build_dir}")
    provide_fmus(names, build_dir, report)
    summary = run_scenario(scenario, results, progress=progress, fmu_dirs=[build_dir],
                           stop=stop)
    summary["figures"] = write_figures(Path(summary["results"]), report)
    summary["page"] = write_run_summary(Path(summary["results"]), scenario)
    return summary
