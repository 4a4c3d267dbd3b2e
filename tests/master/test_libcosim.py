"""Interoperability: a system we export runs in libcosim (OSP) and gives our explicit Jacobi
results. libcosim's fixed-step algorithm steps every FMU over the same window with the inputs
taken at the window start, which is what our Jacobi group does. At the start libcosim transfers
the values in Initialization Mode, where our FMUs compute their outputs from what was set so far
(issue 9): the coupling outputs become consistent, as our default initial iterations make them.
(Before, the outputs there were their start values, and ours had to run with
``initial_iterations=0`` to match.)"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from hsv_cosim.master import ssp
from hsv_cosim.master.component import Component
from hsv_cosim.master.ssp import Connection
from hsv_cosim.master.plan import Group, Jacobi
from hsv_cosim.master.run import Experiment, Simulation

DATA = Path(__file__).resolve().parent / "data"
STEPS, H = 50, 0.02


def libcosim_run(ssd: Path, steps: int):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssd))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.step(steps)
    out = {}
    for info in ex.slave_infos():
        refs = {v.name.decode(): v.reference for v in ex.slave_variables(info.index)
                if v.type == CosimVariableType.REAL.value}
        out[info.name.decode()] = dict(zip(refs, obs.last_real_values(info.index,
                                                                       list(refs.values()))))
    return out, ex.status().current_time * 1e-9


def test_exported_system_in_libcosim_matches_our_jacobi_run(tmp_path, test_fmus):
    system = ssp.read_system(DATA / "two_mass.ssd")
    fmus = ssp.resolve_fmus(system, [Path(test_fmus["Mass"]).parent])
    comps = {n: Component(n, p) for n, p in fmus.items()}
    ssp.check_against_fmus(system, {n: c.md for n, c in comps.items()})
    system.step_size = H
    out = tmp_path / "export"
    out.mkdir()
    for p in fmus.values():
        shutil.copy(p, out / p.name)
    ssp.write_system(system, out / "two_mass.ssd")
    theirs, t_end = libcosim_run(out / "two_mass.ssd", STEPS)
    assert t_end == pytest.approx(STEPS * H)

    with Simulation(comps, system.connections, Group("root", ["m1", "m2"], order=Jacobi()),
                    Experiment(0.0, STEPS * H, H),
                    start_values={n: c.parameters for n, c in system.components.items()}) as sim:
        sim.initialize()
        sim.run()
        ours = {n: dict(zip(["x", "v"], c.get(c.vector(["x", "v"])))) for n, c in comps.items()}
    for name in ("m1", "m2"):
        for var in ("x", "v"):
            # the same arithmetic in the same FMUs: equal to the last few bits
            assert ours[name][var] == pytest.approx(theirs[name][var], rel=1e-12, abs=1e-14), \
                (name, var, ours[name][var], theirs[name][var])


# ---------------------------------------------------------------------------------------------
# The shipped vehicle systems (issue 9 part B): exported as .ssp (what `hsv export-ssp` writes)
# and run in libcosim, they equal our explicit Jacobi run of the same system with the same step.
# libcosim reads outputs in Initialization Mode: before the FMUs computed them there, the rigid
# system handed Mach = 0 to the aero FMU, which refused it, and libcosim aborted the process. So
# libcosim runs in a child process: an abort fails the test instead of killing it.

REPO = Path(__file__).resolve().parents[2]
_CHILD = r"""
import json, sys
sys.path.insert(0, {tests!r})
from test_libcosim import libcosim_run
out, t_end = libcosim_run(__import__("pathlib").Path({ssp!r}), {steps!r})
print("RESULT " + json.dumps(dict(values=out, t_end=t_end)))
"""


def _libcosim_in_child(ssp_path: Path, steps: int) -> tuple[dict, float]:
    import json
    import subprocess
    import sys
    code = _CHILD.format(tests=str(Path(__file__).parent), ssp=str(ssp_path), steps=steps)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=900, cwd=ssp_path.parent)
    lines = [l for l in proc.stdout.splitlines() if l.startswith("RESULT ")]
    assert proc.returncode == 0 and lines, (
        f"libcosim exited with status {proc.returncode}:\n{proc.stdout[-3000:]}\n"
        f"{proc.stderr[-3000:]}")
    r = json.loads(lines[-1][len("RESULT "):])
    return r["values"], r["t_end"]


def _ours(system, fmus: dict, steps: int, h: float) -> dict:
    comps = {n: Component(n, p) for n, p in fmus.items()}
    with Simulation(comps, system.connections, Group("root", list(system.components), order=Jacobi()),
                    Experiment(0.0, steps * h, h),
                    start_values={n: c.parameters for n, c in system.components.items()}) as sim:
        sim.initialize()
        sim.run()
        out = {}
        for n, c in comps.items():
            names = [v.name for v in c.md.modelVariables
                     if v.type == "Real" and v.causality == "output"]
            out[n] = dict(zip(names, c.get(c.vector(names))))
    return out


# the aeroelastic system: 11 instances, 441 connections; the structures' end-value inputs get
# window-start values here as in our explicit Jacobi plan (both are the same explicit scheme)
# Every other shipped system for 3 windows (each window runs every FMU's step at least once, and
# the third consumes outputs computed from inputs another FMU stepped: what an exchange error
# would show); a new system in models_xml joins by itself.
_PROVEN_LONGER = {"ic3x_rigid_glide.ssd": 25, "ic3x_aeroelastic.ssd": 10}
_SHIPPED = sorted(p.name for p in (REPO / "models_xml").glob("*.ssd"))
# Known difference, found when every shipped system joined this test (2026-12-17): in these the
# two runs differ after the first window already (fin roots 8e-7 to 1.3e-6, the body's a_b
# 1.6e-7 relative; then growing), not at round-off. Their start holds an algebraic loop (aero
# loads <-> elastic shapes) that our master iterates until it settles (initial_iterations, up to
# 100), while libcosim transfers the values once per simulator in Initialization Mode (as many
# passes as instances). Measured on ic3x_aeroelastic_finset (8 instances): our loop has not
# settled after 8 passes (the 8-pass start is what libcosim starts from); ic3x_aeroelastic's 11
# passes settle it, and it agrees to 1e-12. To mend: a start that settles in fewer passes, or
# compare against ours run with libcosim's pass count.
_DIFFER = {"cruiser_monolithic_flexible.ssd", "cruiser_partitioned.ssd",
           "cruiser_partitioned_rigid_surfaces.ssd", "ic3x_aeroelastic_finset.ssd",
           "ic3x_aerothermoelastic.ssd", "ic3x_terminal.ssd"}


def _case(ssd):
    mark = pytest.mark.xfail(reason="libcosim's start leaves the algebraic loop unsettled "
                                    "(see _DIFFER)", strict=False) if ssd in _DIFFER else ()
    return pytest.param(ssd, _PROVEN_LONGER.get(ssd, 3), marks=mark)


@pytest.mark.parametrize("ssd, steps", [_case(s) for s in _SHIPPED])
def test_shipped_system_as_ssp_in_libcosim_matches_our_jacobi_run(built, tmp_path, ssd, steps):
    system = ssp.read_system(REPO / "models_xml" / ssd)
    fmus = ssp.resolve_fmus(system, [Path(next(iter(built.values()))).parent])
    archive = ssp.write_ssp(system, fmus, tmp_path / (Path(ssd).stem + ".ssp"))
    h = system.step_size
    theirs, t_end = _libcosim_in_child(Path(archive), steps)
    assert t_end == pytest.approx(steps * h, rel=1e-12)
    ours = _ours(system, fmus, steps, h)
    worst = 0.0
    for comp, values in ours.items():
        for var, mine in values.items():
            other = theirs[comp][var]
            scale = max(abs(mine), abs(other), 1.0)
            worst = max(worst, abs(mine - other) / scale)
            # the same arithmetic in the same FMUs, fed the same inputs: equal to round-off
            assert mine == pytest.approx(other, rel=1e-12, abs=1e-12), (comp, var, mine, other)
    print(f"{ssd}: largest deviation |ours - libcosim| / max(|value|, 1) = {worst:.3g}")
