"""``hsv check``: a corpus of broken systems, one planted defect each, made from the shipped rigid
glide (6-DOF body and whole-vehicle aero) and aeroelastic systems; each defect is found and named
by component and variable, and the shipped systems and scenarios pass (no errors)."""
from __future__ import annotations

import re
import shutil
import zipfile
from pathlib import Path

import pytest

from hsv_cosim.master import ssp
from hsv_cosim.master import system_check as sc
from hsv_cosim.master.cli import main
from hsv_cosim.master.plan import Group, Implicit, InputTiming, Plan
from hsv_cosim.master.shipped import scenarios_dir

REPO = Path(__file__).resolve().parents[2]
GLIDE = REPO / "models_xml" / "ic3x_rigid_glide.ssd"


@pytest.fixture(scope="module")
def fmu_dir(built):
    return Path(built["SixDofBody"]).parent


def _tampered(fmu: Path, out: Path, edit) -> Path:
    """A copy of ``fmu`` whose model description went through ``edit(text) -> text``."""
    with zipfile.ZipFile(fmu) as zin, zipfile.ZipFile(out, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = edit(data.decode()).encode()
            zout.writestr(item, data)
    return out


def _glide(tmp_path, edit=None, name="broken.ssd") -> Path:
    system = ssp.read_system(GLIDE)
    if edit:
        edit(system, tmp_path)
    return ssp.write_system(system, tmp_path / name)


def _connector(system, comp, name, kind):
    system.components[comp].connectors.setdefault(name, ssp.Connector(name, kind, "Real"))


def _rewire(system, tmp_path):          # body.alt (m) into aero.alpha (rad)
    for ln in system.connections:
        if (ln.end_element, ln.end_connector) == ("aero", "alpha"):
            ln.start_connector = "alt"
    _connector(system, "body", "alt", "output")


def _input_to_input(system, tmp_path):
    _connector(system, "body", "F2[1]", "input")
    system.connections.append(ssp.Connection("aero", "Mach", "body", "F2[1]"))


def _fed_twice(system, tmp_path):
    _connector(system, "body", "alpha", "output")
    _connector(system, "aero", "beta", "input")
    system.connections.append(ssp.Connection("body", "alpha", "aero", "beta"))


def _unconnected(system, tmp_path):
    system.connections = [ln for ln in system.connections
                          if (ln.end_element, ln.end_connector) != ("aero", "Mach")]
    del system.components["aero"].connectors["Mach"]


def _outside_envelope(system, tmp_path):
    system.components["body"].parameters["alt0"] = 1.0e6


def _source(fmu_name):
    def edit(system, tmp_path):
        system.components["aero"].source = fmu_name
    return edit


def _no_start_on_mach(text):
    return re.sub(r'(<ScalarVariable name="Mach"[^>]*causality="input"[^>]*>\s*<Real[^>]*?) '
                  r'start="[^"]*"', r"\1", text, count=1)


def _other_code(text):
    """The aero FMU's code under the 6-DOF body's bundle name (its code hash unchanged): two
    different codes that would be imported under one module name in one process."""
    return re.sub(r'bundle="hsvlib_\w+"', f'bundle="{BODY_BUNDLE[0]}"', text, count=1)


BODY_BUNDLE = []   # the built SixDofBody's bundle name (set by the test)


def _findings(path, fmu_dirs, **kw):
    return sc.check(path, fmu_dirs, **kw)


def _one(findings, severity, where, pattern):
    hits = [f for f in findings if f.severity == severity and f.where == where
            and re.search(pattern, f.message)]
    assert len(hits) == 1, "\n".join(map(str, findings))


@pytest.mark.parametrize("edit, severity, where, pattern", [
    (_rewire, "error", "aero.alpha", r"is in 'rad' but is fed from body\.alt in 'm' with no "
                                     r"unit conversion"),
    # refused by the SSD reader already (the finding is the file's, the message names both)
    (_input_to_input, "error", None, r"<ssd:Connection startElement='aero' startConnector='Mach' "
                                     r"endElement='body' endConnector='F2\[1\]'>: a connection "
                                     r"cannot start at aero\.Mach of kind 'input'"),
    (_fed_twice, "error", None, r"endConnector='beta'>: aero\.beta already has a source: "
                                r"body\.beta"),
    (_unconnected, "warning", "aero.Mach", r"is not connected: it holds its start value 6"),
    (_outside_envelope, "error", "body.alt0", r"start value 1000000\.0 m is outside its limits "
                                              r"\[-5000\.0, 86000\.0\] m"),
])
def test_each_planted_defect_of_the_system_file_is_found(tmp_path, fmu_dir, edit, severity,
                                                         where, pattern):
    path = _glide(tmp_path, edit)
    findings = _findings(path, [fmu_dir])
    _one(findings, severity, where or str(path), pattern)
    errors = [f for f in findings if f.severity == "error"]
    assert len(errors) == (severity == "error"), "\n".join(map(str, errors))


@pytest.mark.parametrize("tamper, where, pattern", [
    (_no_start_on_mach, "aero.Mach", r"is an input that nothing drives and its FMU gives no "
                                     r"start value"),
    (_other_code, "aero", r"bundles its code as hsvlib_\w+ with code hash \w+, but body bundles "
                          r"different code under that name"),
])
def test_each_planted_defect_of_an_fmu_is_found(tmp_path, fmu_dir, tamper, where, pattern):
    with zipfile.ZipFile(fmu_dir / "SixDofBody.fmu") as z:
        BODY_BUNDLE[:] = re.findall(r'bundle="(hsvlib_\w+)"', z.read("modelDescription.xml").decode())
    _tampered(fmu_dir / "AeroIc3xVehicle.fmu", tmp_path / "Tampered.fmu", tamper)
    edit = _source("Tampered.fmu")
    if tamper is _no_start_on_mach:
        def edit(system, tmp_path):
            _unconnected(system, tmp_path)
            _source("Tampered.fmu")(system, tmp_path)
    findings = _findings(_glide(tmp_path, edit), [tmp_path, fmu_dir])
    _one(findings, "error", where, pattern)
    if tamper is _no_start_on_mach:   # fmpy's validation says so too, for the component
        _one(findings, "error", "aero", r'Tampered\.fmu: invalid model description: Variable '
                                        r'"Mach" \(line 79\) has no start value')


def test_an_fmu_without_state_rollback_in_an_iterated_group(tmp_path, fmu_dir):
    _tampered(fmu_dir / "AeroIc3xVehicle.fmu", tmp_path / "Tampered.fmu",
              lambda t: t.replace('canGetAndSetFMUstate="true"', 'canGetAndSetFMUstate="false"'))
    path = _glide(tmp_path, _source("Tampered.fmu"))
    iterated = Plan(Group("root", ["body", "aero"], coupling=Implicit()))
    _one(_findings(path, [tmp_path, fmu_dir], plan=iterated), "error", "aero",
         r"is in the iterated group 'root' but its FMU cannot save and restore its state")
    assert not [f for f in _findings(path, [tmp_path, fmu_dir], plan=Plan(Group(
        "root", ["body", "aero"]))) if f.severity == "error"]


def test_end_value_inputs_in_a_group_of_window_means_are_a_note(fmu_dir):
    system = REPO / "models_xml" / "ic3x_aeroelastic.ssd"
    names = list(ssp.read_system(system).components)
    plan = Plan(Group("all", names, coupling=Implicit(inputs=InputTiming.MEAN)))
    findings = _findings(system, [fmu_dir], plan=plan)
    notes = [f for f in findings if f.severity == "note"]
    assert sorted(f.where for f in notes) == sorted(n for n in names if n.startswith("struct"))
    assert all("declares end-value inputs" in f.message for f in notes)


def test_a_scenario_start_value_outside_the_envelope_and_undriven_inputs(tmp_path, fmu_dir):
    scenario = tmp_path / "s.toml"
    shutil.copy(GLIDE, tmp_path / GLIDE.name)
    scenario.write_text(f'system = "{GLIDE.name}"\nfmu_dirs = ["{fmu_dir}"]\n'
                        '[initial]\n"body.lat0" = 2.0\n'
                        '[inputs."body.F2[1]"]\ntimes = [0.0]\nvalues = [1000.0]\n')
    findings = sc.check_scenario(scenario)
    _one(findings, "error", "body.lat0", r"start value 2\.0 rad is outside its limits")
    # the scheduled input is driven; its two siblings are not
    _one(findings, "warning", "body.F2[2:3]", r"are not connected: each holds its start value 0")


@pytest.mark.parametrize("name", ["ic3x_rigid_glide", "ic3x_aeroelastic_doublet"])
def test_the_shipped_scenarios_pass(name, fmu_dir, capsys):
    assert main(["check", name, "--fmu-dir", str(fmu_dir)]) == 0
    out = capsys.readouterr().out
    assert out.rstrip().splitlines()[-1].startswith("0 errors")


def test_a_broken_system_exits_1_naming_component_and_variable(tmp_path, fmu_dir, capsys):
    path = _glide(tmp_path, _rewire)
    assert main(["check", str(path), "--fmu-dir", str(fmu_dir)]) == 1
    assert "error    aero.alpha: is in 'rad' but is fed from body.alt" in capsys.readouterr().out
