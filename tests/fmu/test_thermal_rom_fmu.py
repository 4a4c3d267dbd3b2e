"""The thermal ROM FMU (ThermalRomSample, issue 11 item 5) through FMI: a standalone run equals
the physics, a saved state restores the run bit for bit (in the instance and serialised into
another), coordinates outside the training range are flagged and survived, and bad input - a NaN
flux or start temperature, a negative absolute temperature at the start or after a step, a
missing resource file - is fmi2Error naming the variable or the file, never a crash.

The ROM against the FE model (Table 6.5) and its physics are tested in
tests/builders_thermal/test_thermal_rom.py.
"""
from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from hsv_cosim.builders import packaging
from hsv_cosim.builders.thermal_rom import sample_case as sc
from hsv_cosim.fmus.datasets import ThermalRomDataset
from tests.fmi_host import Instance

NAME = "ThermalRomSample"
H = 0.125          # s, the case's step (the FE's and the ROM's)


def _case_fluxes() -> dict:
    """The station fluxes of the Table 6.5 case ((6.24) at the station centres)."""
    _, x, _ = sc.stations(sc.mesh())
    return {f"q[{j + 1}]": float(v) for j, v in enumerate(sc.flux_624(x))}


def _dataset(fmu) -> ThermalRomDataset:
    with zipfile.ZipFile(fmu) as z:
        return ThermalRomDataset.from_arrays(
            dict(np.load(io.BytesIO(z.read(f"resources/data/{ThermalRomDataset.FILE}")))))


def _last_error(inst) -> str:
    return inst.messages[-1][1] if inst.messages else ""


# ------------------------------------------------------------------------------ standalone run
def test_standalone_run_equals_physics(built):
    """The FMU run standalone (FMPy's simulate_fmu) under the case's station fluxes gives the
    physics function's trajectory (``sample_case.rom_run``: the same steps and the same start of
    each fixed point), to well within the fixed-point tolerance (1e-6 K); no coordinate leaves
    the training box on the case."""
    from fmpy import simulate_fmu
    res = simulate_fmu(str(built[NAME]), stop_time=37.5, output_interval=0.25, step_size=H,
                       start_values=_case_fluxes(),
                       output=[f"a[{j + 1}]" for j in range(5)] + ["out_of_range"])
    model = sc.property_selection().best["svd"].model
    ref = sc.basis().project(sc.rom_run(model).T).T     # the physics function's coordinates
    got = np.column_stack([res[f"a[{j + 1}]"] for j in range(5)])
    assert len(got) == len(ref) == 151
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-6)
    assert not res["out_of_range"].any()


def test_state_save_and_restore_is_exact(built):
    """fmi2GetFMUstate mid-run (the fixed point's extrapolated start is part of the state),
    20 more steps, fmi2SetFMUstate and the same 20 steps again: every output bit for bit; the
    serialised state set into a fresh instance gives the same outputs too."""
    fluxes = _case_fluxes()

    def steps(inst, n=20):
        vrs = inst.vr(inst.outputs())
        out = []
        for _ in range(n):
            inst.step(H)
            out.append(inst.fmu.getReal(vrs))
        return np.array(out)

    with Instance(built[NAME]) as inst:
        inst.initialize()
        inst.set(fluxes)
        steps(inst)
        state, t = inst.fmu.getFMUstate(), inst.time
        blob = inst.fmu.serializeFMUstate(state)
        first = steps(inst)
        inst.fmu.setFMUstate(state)
        inst.time = t
        again = steps(inst)
        inst.fmu.freeFMUstate(state)
    assert np.array_equal(first, again)
    with Instance(built[NAME], "fresh") as other:
        other.initialize()
        other.set(fluxes)
        restored = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUstate(restored)
        other.time = t
        assert np.array_equal(steps(other), first)
        other.fmu.freeFMUstate(restored)


def test_out_of_range_flag(built):
    """Fluxes far beyond the case push the coordinates out of the training box: the flag and
    the excess say so, one warning is logged, and the FMU goes on to the end of the case with
    the properties held at the nearest trained point (extrapolated, they stopped the fixed
    point converging at 1.25 s and every later step was fmi2Discard: the seed found that
    extrapolation diverges). The excess grows with the cooling; the temperatures stay
    physical (the TPS cools from 1260 K, stays far above 0 K)."""
    from fmpy import simulate_fmu
    logged = []
    res = simulate_fmu(str(built[NAME]), stop_time=37.5, step_size=H, debug_logging=False,
                       start_values={f"q[{j + 1}]": -3e5 for j in range(10)},
                       output=["out_of_range", "range_excess", "T_min[2]", "iterations"],
                       logger=lambda *args: logged.append(args[-1]))
    assert res["time"][-1] == pytest.approx(37.5)
    assert res["out_of_range"][-1] and res["range_excess"][-1] > 1.0
    assert np.all(np.diff(res["range_excess"][res["out_of_range"]]) >= -1e-9)
    assert 200.0 < res["T_min[2]"][-1] < 1260.0
    assert res["iterations"].max() <= 10
    text = [m.decode() if isinstance(m, bytes) else str(m) for m in logged]
    assert sum("training box" in m and "nearest trained point" in m for m in text) == 1, text


# ---------------------------------------------------------------------------------- bad input
def test_nan_flux_and_start_temperature_are_refused_naming_them(built):
    """A NaN station flux and a NaN start coordinate are refused at fmi2SetReal with the
    variable named; the instance goes on stepping."""
    with Instance(built[NAME]) as inst:
        inst.fmu.setupExperiment(startTime=0.0)
        inst.fmu.enterInitializationMode()
        with pytest.raises(FMICallException):
            inst.set({"da_start[2]": float("nan")})
        assert "da_start[2] = nan is not a finite number" in _last_error(inst)
        inst.fmu.exitInitializationMode()
        with pytest.raises(FMICallException):
            inst.set({"q[3]": float("nan")})
        assert "q[3] = nan is not a finite number" in _last_error(inst)
        inst.set(_case_fluxes())
        inst.step(H)
        assert np.all(np.isfinite(inst.get(inst.outputs())))


def test_negative_start_temperature_is_an_error_naming_the_start(built):
    """Start coordinates inside their declared limits whose field has a negative absolute
    temperature at a node: fmi2ExitInitializationMode fails, naming the temperature and the
    da_start inputs that caused it."""
    d = _dataset(built[NAME])
    node = int(np.argmax(np.abs(d.node_modes).sum(axis=1)))
    a = -9e3 * np.sign(d.node_modes[node])          # |a_j| within the limits (1e4 K)
    assert d.T_ref + d.node_modes[node] @ a < 0.0    # the field this start gives
    with Instance(built[NAME]) as inst:
        inst.fmu.setupExperiment(startTime=0.0)
        inst.fmu.enterInitializationMode()
        inst.set({f"da_start[{j + 1}]": float(v) for j, v in enumerate(a - d.a_init)})
        with pytest.raises(FMICallException):
            inst.fmu.exitInitializationMode()
        msg = _last_error(inst)
    assert "not a positive absolute temperature" in msg and "da_start[" in msg, msg


def test_step_to_a_negative_temperature_is_an_error_and_rolled_back(built):
    """The largest outward flux the FMU accepts (1e8 W/m^2) on every station for one step
    would cool the ballast's surface below 0 K: fmi2Error naming the temperature and the
    fluxes; the FMU is left as before the step (the next sane steps equal those of an instance
    that never saw it)."""
    fluxes = _case_fluxes()
    with Instance(built[NAME]) as inst, Instance(built[NAME], "reference") as ref:
        for i in (inst, ref):
            i.initialize()
            i.set(fluxes)
            i.step(H)
        inst.set({k: -1e8 for k in fluxes})
        with pytest.raises(FMICallException):
            inst.fmu.doStep(currentCommunicationPoint=inst.time, communicationStepSize=H)
        msg = _last_error(inst)
        assert "not a positive absolute temperature" in msg and "q[" in msg, msg
        inst.set(fluxes)
        for i in (inst, ref):
            i.step(H)
        assert np.array_equal(inst.get(inst.outputs()), ref.get(ref.outputs()))


def test_missing_resource_file_is_an_instantiation_error_naming_it(built, tmp_path):
    """The FMU without its dataset: fmi2Instantiate fails with a message naming the file; the
    host and a good instance are unaffected."""
    src = built[NAME]
    bad = tmp_path / f"{NAME}.fmu"
    with zipfile.ZipFile(src) as z:
        files = {n: z.read(n) for n in z.namelist()
                 if not n.endswith("/") and not n.endswith(ThermalRomDataset.FILE)}
    packaging.write_zip(files, bad)
    inst = Instance.__new__(Instance)          # keep the messages of the failed constructor
    with pytest.raises(Exception):
        Instance.__init__(inst, bad)
    assert any(ThermalRomDataset.FILE in m for _, m in inst.messages), inst.messages
    with Instance(src) as ok:
        ok.initialize()
        ok.step(H)
