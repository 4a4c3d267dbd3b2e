"""The master's Python API: ``Simulation.from_system``, observers a user adds or swaps in, and
context managers that free the FMUs whatever happens."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from fmpy.util import read_csv

from hsv_cosim.master import run as run_module
from hsv_cosim.master.coupling import RunError
from hsv_cosim.master.observers import CsvRecorder, Observer, WindowLog
from hsv_cosim.master.plan import IQNILS, Convergence, Group, Implicit
from hsv_cosim.master.run import Experiment, Simulation, StartValueError
from hsv_cosim.master.ssp import SspError

DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture
def system(tmp_path) -> Path:
    shutil.copy(DATA / "two_mass.ssd", tmp_path / "two_mass.ssd")
    return tmp_path / "two_mass.ssd"


def implicit() -> Group:
    return Group("root", ["m1", "m2"], coupling=Implicit(
        convergence=[Convergence(atol=1e-10, rtol=1e-10)], acceleration=IQNILS()))


def two_mass(system, test_fmus, plan=None, **kw) -> Simulation:
    return Simulation.from_system(system, plan, fmu_dirs=[Path(test_fmus["Mass"]).parent],
                                  experiment=Experiment(0.0, 1.0, 0.05), **kw)


class IterationsPerWindow(Observer):
    """What a user writes to follow convergence: iterations of the root group per window."""

    def __init__(self):
        self.rows = []

    def window_done(self, sim, t, stats):
        self.rows.append((t, sim.time, sum(s.iterations.get("root", 0) for s in stats)))


def test_a_custom_observer_sees_every_window(system, test_fmus, tmp_path):
    res = tmp_path / "r.csv"
    seen = IterationsPerWindow()
    with two_mass(system, test_fmus, implicit(), results=res, observers=[seen]) as sim:
        sim.initialize()
        summary = sim.run()
    assert len(seen.rows) == summary["windows"] == 20
    assert [t for t, _, _ in seen.rows] == pytest.approx(np.arange(20) * 0.05)
    assert seen.rows[-1][1] == 1.0
    log = [json.loads(ln) for ln in res.with_suffix(".log.jsonl").read_text().splitlines()]
    # what it collected is what the built-in window log wrote
    assert [n for _, _, n in seen.rows] == [ln["iterations"]["root"] for ln in log]
    assert np.mean([n for _, _, n in seen.rows]) == pytest.approx(
        summary["mean_iterations"]["root"])
    assert all(n >= 2 for _, _, n in seen.rows)  # implicit: at least one correction per window


def test_add_observer_after_construction(system, test_fmus):
    with two_mass(system, test_fmus) as sim:
        seen = sim.add_observer(IterationsPerWindow())
        sim.initialize()
        sim.run(until_windows=3)
    assert len(seen.rows) == 3


def test_a_csv_recorder_of_ones_own_replaces_the_default(system, test_fmus, tmp_path):
    full = tmp_path / "full.csv"
    with two_mass(system, test_fmus, results=full) as sim:
        sim.initialize()
        sim.run()
    mine = tmp_path / "mine.csv"
    with two_mass(system, test_fmus, observers=[CsvRecorder(mine, outputs=["m2.F", "m1.x"])]) as sim:
        assert [type(o) for o in sim.observers] == [CsvRecorder]
        sim.initialize()
        summary = sim.run()
    assert summary["results"] is None  # the default files were not written
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["two_mass.ssd", "full.csv", "full.log.jsonl", "full.summary.json", "mine.csv"])
    a, b = read_csv(full), read_csv(mine)
    assert b.dtype.names == ("time", "m2.F", "m1.x")
    for name in b.dtype.names:
        np.testing.assert_array_equal(a[name], b[name])


def count_gets(sim) -> dict:
    """Wrap every component's ``get`` with a counter (calls per component)."""
    calls = {name: 0 for name in sim.components}
    for name, comp in sim.components.items():
        def get(vec, _get=comp.get, _name=name):
            calls[_name] += 1
            return _get(vec)
        comp.get = get
    return calls


def test_the_recorder_reads_the_engines_outputs_instead_of_calling_again(system, test_fmus,
                                                                           tmp_path,
                                                                           monkeypatch):
    """The recorder takes its columns from the engine's own read of each FMU's outputs when
    that read is current (variables that are not signals, m2.x and m2.v, join it): the same
    file, bit for bit, as a recorder that reads every FMU itself, with one fmi2GetReal per
    recorded FMU and record fewer (iterated with rollback: the read after the converged pass
    is the current one, the restored states of the passes before are not)."""
    outputs = ["m2.x", "m1.x", "m2.F", "m1.v", "m2.v"]

    def history(tag):
        csv = tmp_path / f"{tag}.csv"
        with two_mass(system, test_fmus, implicit(),
                      observers=[CsvRecorder(csv, outputs=outputs)]) as sim:
            sim.initialize()
            calls = count_gets(sim)
            summary = sim.run()
        return csv.read_bytes(), calls, summary["windows"]

    shared, calls_shared, windows = history("shared")
    from hsv_cosim.master.coupling import Engine
    monkeypatch.setattr(Engine, "share_outputs", lambda self, name, variables: None)
    own, calls_own, _ = history("own")
    assert shared == own
    assert shared.count(b"\n") == windows + 2  # header, the start, every window
    # every record after the start saves one call per FMU (the start's record follows the
    # FMUs' state self-test, which leaves the engine's reads of the settling stale)
    assert {n: calls_own[n] - calls_shared[n] for n in calls_own} == {"m1": windows,
                                                                      "m2": windows}


def test_a_recorder_reads_for_itself_when_the_engines_read_is_not_current(system, test_fmus,
                                                                          tmp_path):
    """After a step and a state restore the engine's last read is stale (the wrapper cannot
    know that the restored state is the one it read): the recorder calls the FMU itself, and
    the row is what the FMU holds."""
    import io
    csv = tmp_path / "r.csv"
    rec = CsvRecorder(csv, outputs=["m2.x", "m2.F"])
    with two_mass(system, test_fmus, implicit(), observers=[rec]) as sim:
        sim.initialize()
        sim.run(until_windows=3)
        comp, vec = sim.components["m2"], sim.engine.out_vec["m2"]
        assert comp.is_current(vec)
        state = comp.get_state()
        comp.do_step(sim.time, 0.05)  # moves the FMU on: the engine's read is stale
        comp.set_state(state)
        comp.free_state(state)
        assert not comp.is_current(vec)
        before = vec.values.copy()
        vec.values[:] = np.nan  # a stale read the recorder must not use
        rec.f = io.StringIO()  # the run closed the file
        rec.record(sim.time)
        assert np.isfinite(rec.row).all()
        np.testing.assert_array_equal(rec.row[[1]], before[[0]])  # m2.F: the same state


class Exploding(Observer):
    def window_done(self, sim, t, stats):
        if sim.k == 5:
            raise ZeroDivisionError("no room left")


def test_an_observer_that_raises_fails_the_run_naming_it_and_the_csv_is_kept(system, test_fmus,
                                                                             tmp_path):
    res = tmp_path / "r.csv"
    with two_mass(system, test_fmus, results=res, observers=[Exploding()]) as sim:
        sim.initialize()
        with pytest.raises(RunError) as e:
            sim.run()
    msg = str(e.value)
    assert "observer Exploding failed in window_done at t = 0.25 s" in msg
    assert "ZeroDivisionError: no room left" in msg and f"results so far in {res}" in msg
    data = read_csv(res)  # closed and readable: the start and the five windows
    assert len(data) == 6 and data["time"][-1] == pytest.approx(0.25)
    summary = json.loads(res.with_suffix(".summary.json").read_text())
    assert not summary["stop_reached"] and "Exploding" in summary["error"]


class RefusesToStart(Observer):
    def started(self, sim):
        raise ValueError("no such column")


def test_an_observer_that_refuses_to_start_stops_the_others_and_nothing_runs(system, test_fmus,
                                                                              tmp_path):
    log = WindowLog(tmp_path / "w.jsonl")
    with two_mass(system, test_fmus, observers=[log, RefusesToStart()]) as sim:
        sim.initialize()
        with pytest.raises(ValueError, match="no such column"):
            sim.run()
        assert sim.k == 0
    assert log.f is None and (tmp_path / "w.jsonl").read_text() == ""  # closed


def test_from_system_names_a_missing_system_file(tmp_path):
    with pytest.raises(SspError, match="nothing.ssd"):
        Simulation.from_system(tmp_path / "nothing.ssd")


def test_from_system_names_the_missing_fmu_and_where_it_looked(system, tmp_path):
    with pytest.raises(SspError, match=r"two_mass.ssd.*'Mass.fmu' of component 'm1' not found"):
        Simulation.from_system(system, fmu_dirs=[tmp_path / "empty"])


def test_from_system_applies_bindings_under_start_values_and_checks_them(system, test_fmus):
    with two_mass(system, test_fmus, start_values={"m2": {"m": 2.0}}) as sim:
        assert sim.start_values["m1"] == {"x0": 1.0, "k": 1.0}  # the .ssd's bindings
        assert sim.start_values["m2"] == {"kc": 1.0, "m": 2.0}
    with pytest.raises(StartValueError, match=r"'m1.x0' = 'high': m1.x0 is a Real variable"):
        two_mass(system, test_fmus, start_values={"m1": {"x0": "high"}})
    with pytest.raises(StartValueError, match=r"'m3.x0': no component 'm3'"):
        two_mass(system, test_fmus, start_values={"m3": {"x0": 1.0}})


@pytest.fixture
def opened(monkeypatch):
    """Every Component that from_system opens, to see that it was closed."""
    made = []

    class Recorded(run_module.Component):
        def __init__(self, *a, **kw):
            super().__init__(*a, **kw)
            made.append(self)

    monkeypatch.setattr(run_module, "Component", Recorded)
    return made


def test_from_system_closes_what_it_opened_when_the_plan_is_wrong(system, test_fmus, opened):
    with pytest.raises(ValueError, match=r"components \['m2'\] are not in the coupling plan"):
        two_mass(system, test_fmus, Group("root", ["m1"]))
    assert len(opened) == 2 and all(c._closed for c in opened)


def test_a_with_block_closes_every_component_when_its_body_raises(system, test_fmus, opened):
    with pytest.raises(KeyError, match="boom"):
        with two_mass(system, test_fmus) as sim:
            sim.initialize()
            sim.run(until_windows=2)
            raise KeyError("boom")
    assert len(opened) == 2 and all(c._closed for c in opened)


def test_resume_into_the_same_results_drops_the_rows_and_log_lines_after_the_checkpoint(
        system, test_fmus, tmp_path):
    res = tmp_path / "r.csv"
    ex = Experiment(0.0, 1.0, 0.05, checkpoint_every=12)
    fmu_dirs = [Path(test_fmus["Mass"]).parent]
    with Simulation.from_system(system, fmu_dirs=fmu_dirs, experiment=ex, results=res) as sim:
        sim.initialize()
        sim.run()
    csv, log = res.read_text(), res.with_suffix(".log.jsonl").read_text()
    with Simulation.from_system(system, fmu_dirs=fmu_dirs, experiment=ex, results=res) as sim:
        sim.initialize()
        sim.load_checkpoint(res.with_suffix(".checkpoint"))
        summary = sim.run(append=True)
    assert summary["resumed_at"] == pytest.approx(0.6) and summary["windows_run"] == 8
    assert res.read_text() == csv
    again = res.with_suffix(".log.jsonl").read_text().splitlines()
    assert [json.loads(ln)["t"] for ln in again] == [json.loads(ln)["t"] for ln in log.splitlines()]


def test_from_system_runs_a_self_contained_ssp_and_a_system_object(system, test_fmus, tmp_path):
    from hsv_cosim.master import ssp
    fmu_dirs = [Path(test_fmus["Mass"]).parent]
    model = ssp.read_system(system)
    archive = ssp.write_ssp(model, ssp.resolve_fmus(model, fmu_dirs), tmp_path / "two_mass.ssp")
    ex = Experiment(0.0, 0.5, 0.05)
    rows = {}
    for label, source, dirs in (("ssp", archive, ()), ("object", model, fmu_dirs)):
        res = tmp_path / f"{label}.csv"
        with Simulation.from_system(source, fmu_dirs=dirs, experiment=ex, results=res,
                                    progress=True) as sim:
            sim.initialize()
            assert sim.run()["stop_reached"]
        rows[label] = res.read_text()
    assert rows["ssp"] == rows["object"] and len(rows["ssp"].splitlines()) == 12


def _breaks_at_window(sim, k: int, error: Exception):
    """The engine's step raises ``error`` at window ``k`` (after ``k`` good windows)."""
    step = sim.engine.step

    def breaking(t, H, min_step):
        if sim.k == k:
            raise error
        return step(t, H, min_step)
    sim.engine.step = breaking


@pytest.mark.parametrize("error", [np.linalg.LinAlgError("SVD did not converge"),
                                   ValueError("schedule broke"), KeyError("engine bug")])
def test_any_exception_of_the_engine_stops_the_observers_and_keeps_the_files(
        system, test_fmus, tmp_path, error):
    res = tmp_path / "r.csv"
    with two_mass(system, test_fmus, results=res) as sim:
        sim.initialize()
        _breaks_at_window(sim, 3, error)
        with pytest.raises(RunError) as e:
            sim.run()
        assert all(getattr(o, "f", None) is None for o in sim.observers)  # files closed
    msg = str(e.value)
    assert e.value.__cause__ is error
    assert f"{type(error).__name__}:" in msg and "t = 0.15 s after 3 of 20 windows" in msg
    assert f"results so far in {res}" in msg
    data = read_csv(res)  # closed and readable: the start and three windows
    assert len(data) == 4
    summary = json.loads(res.with_suffix(".summary.json").read_text())
    assert not summary["stop_reached"] and summary["windows"] == 3
    assert summary["error"] == str(error)
    assert len(res.with_suffix(".log.jsonl").read_text().splitlines()) == 3


class FailsWhenToldOfTheFailure(Observer):
    def failed(self, sim, error):
        raise OSError("disk full")


def test_an_observer_failing_in_failed_is_reported_not_swallowed(system, test_fmus, tmp_path):
    res = tmp_path / "r.csv"
    with two_mass(system, test_fmus, results=res,
                  observers=[FailsWhenToldOfTheFailure()]) as sim:
        sim.initialize()
        _breaks_at_window(sim, 2, RunError("the coupling broke"))
        with pytest.raises(RunError) as e:
            sim.run()
    msg = str(e.value)
    assert msg.startswith("the coupling broke")  # the run's own error comes first
    assert "observer FailsWhenToldOfTheFailure failed in failed" in msg and "disk full" in msg
    summary = json.loads(res.with_suffix(".summary.json").read_text())
    assert summary["error"] == "the coupling broke"
    assert any("FailsWhenToldOfTheFailure failed in failed" in w and "disk full" in w
               for w in summary["warnings"])


def test_observers_without_the_recorder_create_their_folders(system, test_fmus, tmp_path):
    from hsv_cosim.master.observers import Checkpointer, SummaryWriter
    log, summary = tmp_path / "a" / "w.jsonl", tmp_path / "b" / "s.json"
    checkpoint = tmp_path / "c" / "d" / "run.checkpoint"
    with two_mass(system, test_fmus) as sim:
        sim.observers = [WindowLog(log), Checkpointer(checkpoint, every=5), SummaryWriter(summary)]
        sim.initialize()
        sim.run(until_windows=5)
    assert len(log.read_text().splitlines()) == 5
    assert json.loads(summary.read_text())["windows"] == 5
    assert checkpoint.is_file()
