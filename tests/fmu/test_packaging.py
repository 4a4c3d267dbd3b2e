"""The packaging pipeline's pieces: bundle closure, InitialUnknowns rule, archive determinism,
and the shell's interface checks (limits, fixed parameters, outputs) through FMI."""
from __future__ import annotations

import zipfile
from pathlib import Path

import pytest
from lxml import etree

from hsv_cosim.builders import packaging
from hsv_cosim.builders.units import unit_definitions
from hsv_cosim.fmus import contract
from hsv_cosim.fmus.contract import content_guid
from tests.fmi_host import Instance


def test_bundle_holds_the_slave_and_what_it_imports_only():
    files = packaging._bundle_files(packaging.FMUS_DIR, "slaves.sixdof")
    assert {"slaves/sixdof.py", "slaves/base.py", "physics/rigid_body.py",
            "physics/atmosphere.py", "physics/earth.py", "__init__.py"} <= set(files)
    assert not any(f.startswith("physics/") and "gas_dynamics" in f for f in files)


def test_missing_slave_module_is_a_clear_error():
    with pytest.raises(FileNotFoundError, match="slaves.nothing"):
        packaging._bundle_files(packaging.FMUS_DIR, "slaves.nothing")


def test_initial_unknowns_rule():
    xml = b"""<ModelVariables>
      <ScalarVariable name="p" causality="parameter" variability="fixed" initial="exact"/>
      <ScalarVariable name="u" causality="input" variability="continuous"/>
      <ScalarVariable name="y" causality="output" variability="continuous"/>
      <ScalarVariable name="z" causality="output" variability="continuous" initial="exact"/>
      <ScalarVariable name="c" causality="calculatedParameter" variability="fixed"/>
    </ModelVariables>"""
    assert packaging.initial_unknowns(list(etree.fromstring(xml))) == [3, 5]


def test_archive_is_deterministic(tmp_path):
    files = {"b.txt": b"2", "a/x.py": b"1", "binaries/linux64/m.so": b"\x7fELF"}
    packaging.write_zip(files, tmp_path / "1.zip")
    packaging.write_zip(dict(reversed(files.items())), tmp_path / "2.zip")
    assert (tmp_path / "1.zip").read_bytes() == (tmp_path / "2.zip").read_bytes()
    with zipfile.ZipFile(tmp_path / "1.zip") as z:
        assert [i.filename for i in z.infolist()] == sorted(files)
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}


def test_guid_changes_with_content():
    a = content_guid({"x": b"1"}, "X")
    assert a == content_guid({"x": b"1"}, "X") != content_guid({"x": b"2"}, "X")


def test_guid_ignores_what_the_building_machine_generates():
    """Computed data and our compiled binary differ between machines in their bytes (BLAS
    kernel, C compiler); the GUID stands on the description, which carries their recipes'
    hashes. Everything else counts, pythonfmu's stock binaries included."""
    base = {"modelDescription.xml": b"<md codeHash='1' dataRecipe='2'/>",
            "resources/slave.py": b"code", "resources/data/aero.npz": b"data",
            "binaries/linux64/X.so": b"elf", "binaries/win64/X.dll": b"pe"}
    g = content_guid(base, "X")
    assert content_guid({**base, "resources/data/aero.npz": b"data'"}, "X") == g
    assert content_guid({**base, "binaries/linux64/X.so": b"elf'"}, "X") == g
    for member in ("resources/slave.py", "binaries/win64/X.dll", "modelDescription.xml"):
        assert content_guid({**base, member: base[member] + b"'"}, "X") != g
    assert content_guid({**base, "binaries/linux64/evil.so": b"elf"}, "X") != g


@pytest.mark.parametrize("tamper", ["data edited", "binary replaced", "data added", "manifest lost"])
def test_validation_catches_edited_machine_generated_members(tmp_path, tamper):
    """What the GUID leaves out is checked against the archive's manifest of SHA-256."""
    from hsv_cosim.builders import catalog
    from hsv_cosim.master.validation import validate
    fmu = packaging.build_fmu(catalog.SPECS["AeroFlutterPanel"], tmp_path)
    with zipfile.ZipFile(fmu) as z:
        files = {n: z.read(n) for n in z.namelist()}
    assert validate(fmu).ok
    if tamper == "data edited":
        files["resources/data/aero.npz"] += b"\0"
    elif tamper == "binary replaced":
        files["binaries/linux64/AeroFlutterPanel.so"] = b"garbage"
    elif tamper == "data added":
        files["resources/data/extra.npz"] = b"x"
    else:
        del files[contract.MANIFEST]
    bad = tmp_path / "bad.fmu"
    packaging.write_zip(files, bad)
    report = validate(bad)
    assert not report.ok
    assert any(("manifest" in p or "machine_generated" in p) for p in report.text().splitlines())


def test_data_recipe_follows_the_generating_code(tmp_path, monkeypatch):
    """The recipe hash covers the maker's module and what it imports from builders and fmus."""
    from hsv_cosim.builders import aero_datasets, struct_datasets
    a = packaging.data_recipe_hash(aero_datasets.resource_maker("ic3x_fin"))
    assert a == packaging.data_recipe_hash(aero_datasets.resource_maker("ic3x_fin"))
    assert a != packaging.data_recipe_hash(aero_datasets.resource_maker("ic3x_body"))
    assert a != packaging.data_recipe_hash(struct_datasets.resource_maker("ic3x_fin"))
    # a change in a module it imports (the canonical sign rule, two levels down) changes it
    from hsv_cosim.builders.structures import canonical
    src = Path(canonical.__file__)
    real_read = Path.read_bytes
    monkeypatch.setattr(Path, "read_bytes", lambda p: real_read(p) + (b"#" if p == src else b""))
    assert packaging.data_recipe_hash(aero_datasets.resource_maker("ic3x_fin")) != a


#: the FMUs whose data recipe reads the IC3X terminal start fragment: the thermal ROMs trained on
#: its path (builders/thermal_vehicle/flight.py TERMINAL) and the structures whose thermoelastic
#: surrogates are trained in those ROMs' coordinate boxes; and, as the recipe follows modules,
#: not functions (a needless rebuild, never a stale FMU), the cruiser elevon's, whose makers
#: import the same modules (thermal_vehicle/flight.py, struct_datasets.py) for other functions
TRAINED_ON_TERMINAL_PATH = {"ThermalIc3xFin", "ThermalIc3xBody", "StructIc3xFin",
                            "StructIc3xFinShaft", "StructIc3xBody"}
SHARING_ITS_MODULES = {"ThermalCruiserElevon", "StructCruiserElevon", "StructCruiserElevonHeated",
                       "AeroCruiserElevonClamped"}


def test_data_recipe_follows_the_data_files_it_reads(monkeypatch):
    """A change to the terminal start fragment (a data file, not Python) changes the recipe hash
    of the FMUs trained on its path, and of no other FMU."""
    from hsv_cosim.builders import catalog
    from hsv_cosim.builders.trajectory import terminal_start
    assert terminal_start.RECIPE_DATA == (("hsv_cosim.models_xml.scenarios.terminal",
                                           terminal_start.FRAGMENT.name),)
    fragment = packaging._resource_file(*terminal_start.RECIPE_DATA[0]).resolve()
    assert fragment == (Path(__file__).resolve().parents[2] / terminal_start.FRAGMENT)
    makers = {n: s.make_resources for n, s in catalog.SPECS.items() if s.make_resources}
    before = {n: packaging.data_recipe_hash(m) for n, m in makers.items()}
    real_read = Path.read_bytes
    monkeypatch.setattr(Path, "read_bytes",
                        lambda p: real_read(p) + (b"#" if p.resolve() == fragment else b""))
    changed = {n for n, m in makers.items() if packaging.data_recipe_hash(m) != before[n]}
    assert changed == TRAINED_ON_TERMINAL_PATH | SHARING_ITS_MODULES


def test_unknown_unit_is_refused():
    with pytest.raises(ValueError, match="furlong"):
        unit_definitions({"m", "furlong"})


def test_degree_display_unit():
    root = unit_definitions({"rad"})
    du = root.find("Unit/DisplayUnit")
    assert du.get("name") == "deg" and float(du.get("factor")) == pytest.approx(57.29577951308232)


@pytest.fixture
def body(built):
    inst = Instance(built["SixDofBody"])
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    yield inst
    inst.close()


def test_parameter_limits_are_checked_on_set(body):
    with pytest.raises(Exception, match="status 3"):
        body.set({"rtol": 0.5})
    assert "rtol = 0.5" in body.log_text() and "outside its limits" in body.log_text()


def test_fixed_parameters_cannot_change_after_initialization(body):
    body.fmu.exitInitializationMode()
    with pytest.raises(Exception, match="status 3"):
        body.set({"mass": 2.0})
    assert "mass is a fixed parameter" in body.log_text()


def test_outputs_cannot_be_set(body):
    with pytest.raises(Exception, match="status 3"):
        body.set({"alt": 2.0})
    assert "alt is not an input or parameter" in body.log_text()


def test_wrong_value_reference_is_an_error(body):
    with pytest.raises(Exception, match="status 3"):
        body.fmu.getReal([100000])
    assert "100000" in body.log_text()


def test_state_from_another_build_is_refused(body):
    body.fmu.exitInitializationMode()
    blob = bytearray(body.fmu.serializeFMUstate(body.fmu.getFMUstate()))
    i = blob.index(b"+") + 1
    blob[i:i + 4] = b"beef"  # a different code hash
    with pytest.raises(Exception, match="status 3"):
        body.fmu.deSerializeFMUstate(bytes(blob))
    assert "comes from build" in body.log_text()
