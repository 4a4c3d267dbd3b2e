"""The FMU build contract (:mod:`hsv_cosim.fmus.contract`): the Build annotation that the
packaging writes and the master's components and validation read, and the bundled code's
``BUILD_INFO``, which must be the same object."""
from __future__ import annotations

import ast
import xml.etree.ElementTree as ElementTree
import zipfile

import pytest

from hsv_cosim.builders import catalog, packaging
from hsv_cosim.fmus import contract
from hsv_cosim.fmus.contract import BuildAnnotationError, BuildInfo, InputTiming
from hsv_cosim.master import component
from hsv_cosim.master.validation import validate

FULL = BuildInfo("0.1.0+0123456789ab", "0123456789ab" + "f" * 52, "hsvlib_0123456789ab",
                 pythonfmu="0.7.0", data_recipe="d" * 64, input_timing=InputTiming.END)
BARE = BuildInfo("0.1.0+0123456789ab", "0123456789ab" + "f" * 52, "hsvlib_0123456789ab")
THREE_LEVEL = {"StructIc3xBody", "StructIc3xFin", "StructIc3xFinShaft", "StructCruiserElevon",
               "StructCruiserFuselage"}  # take end values
# the least a pythonfmu model description holds for complete_model_description
RAW = (b'<fmiModelDescription fmiVersion="2.0" modelName="X" guid="x">'
       b'<CoSimulation modelIdentifier="X"/><ModelVariables/><ModelStructure/>'
       b'</fmiModelDescription>')


@pytest.mark.parametrize("build", [FULL, BARE], ids=["full", "bare"])
def test_build_info_round_trips_through_the_model_description(build):
    """What the packaging writes (complete_model_description) reads back as the same BuildInfo,
    and its attributes are the contract's names, None fields left out."""
    md = packaging.complete_model_description(RAW, build=build, description="d", stop_time=1.0,
                                              step_size=0.1)
    assert contract.read_build_info(md) == build
    attributes = build.to_attributes()
    assert BuildInfo.from_attributes(attributes) == build
    assert list(attributes) == ["id", "codeHash", "bundle", "pythonfmu", "inputTiming",
                                "dataRecipe"][:len(attributes)]
    if build is FULL:
        assert attributes["inputTiming"] == "end" and build.version == "0.1.0"
    else:
        assert set(attributes) == {"id", "codeHash", "bundle"}


def test_a_foreign_model_description_has_no_build_info():
    assert contract.read_build_info(RAW) is None


@pytest.mark.parametrize("attribute", ["id", "codeHash", "bundle"])
def test_missing_required_attribute_is_named(attribute):
    attributes = {k: v for k, v in FULL.to_attributes().items() if k != attribute}
    with pytest.raises(BuildAnnotationError, match=f"attribute '{attribute}' is missing"):
        BuildInfo.from_attributes(attributes)


def test_wrong_attribute_values_are_named():
    with pytest.raises(BuildAnnotationError,
                       match=r"@inputTiming = 'step-end' is not one of \['mean', 'end'\]"):
        BuildInfo.from_attributes({**FULL.to_attributes(), "inputTiming": "step-end"})
    with pytest.raises(BuildAnnotationError, match=r"Build/@codeHash\) must be a non-empty"):
        BuildInfo.from_attributes({**FULL.to_attributes(), "codeHash": ""})
    with pytest.raises(BuildAnnotationError, match="input_timing must be an InputTiming"):
        BuildInfo("0.1.0+x", "x", "hsvlib_x", input_timing="end")
    # an attribute the contract does not name (a later version's) is ignored
    assert BuildInfo.from_attributes({**FULL.to_attributes(), "future": "1"}) == FULL


def test_fmu_spec_reads_input_timing_as_the_enum():
    spec = catalog.SPECS["StructIc3xFin"]
    assert spec.input_timing is InputTiming.END
    assert packaging.FmuSpec("X", "slaves.aero", "A", "d", input_timing="end").input_timing \
        is InputTiming.END
    with pytest.raises(ValueError, match="step-end"):
        packaging.FmuSpec("X", "slaves.aero", "A", "d", input_timing="step-end")


def _bundled_build_info(fmu) -> BuildInfo:
    """The BUILD_INFO of the bundled code, read from its ``_build_info.py`` without importing."""
    with zipfile.ZipFile(fmu) as z:
        name = next(n for n in z.namelist() if n.endswith("/_build_info.py"))
        tree = ast.parse(z.read(name))
    call = next(n for n in ast.walk(tree) if isinstance(n, ast.Call))
    return BuildInfo.from_attributes(ast.literal_eval(call.args[0]))


@pytest.mark.parametrize("name", sorted(catalog.SPECS))
def test_every_fmu_carries_its_build_identity_in_description_and_code(built, name):
    """The master reads the annotation that packaging.build_identity computed, the bundled code
    carries the same BuildInfo, and only the three-level structures declare end-value inputs."""
    spec = catalog.SPECS[name]
    build = component.read_build_info(built[name])
    assert build == packaging.build_identity(spec) == _bundled_build_info(built[name])
    assert build.input_timing is (InputTiming.END if name in THREE_LEVEL else None)
    assert (build.data_recipe is None) == (spec.make_resources is None)


def test_broken_annotation_is_reported_by_validation_and_refused_by_the_master(built, tmp_path):
    """An FMU whose Build element lost its codeHash: validation names the attribute, and the
    master refuses to load it (FmuError of the instance) with the FMU's path and the attribute."""
    src = built["AeroFlutterPanel"]
    with zipfile.ZipFile(src) as z:
        files = {n: z.read(n) for n in z.namelist()}
    build = contract.read_build_info(files["modelDescription.xml"])
    files["modelDescription.xml"] = files["modelDescription.xml"].replace(
        f' codeHash="{build.code_hash}"'.encode(), b"")
    bad = tmp_path / "AeroFlutterPanel.fmu"
    packaging.write_zip(files, bad)
    problems = validate(bad).problems["hsv-cosim contract"]
    assert any("attribute 'codeHash' is missing" in p for p in problems), problems
    with pytest.raises(BuildAnnotationError, match=f"{bad}: .*'codeHash' is missing"):
        component.read_build_info(bad)
    with pytest.raises(component.FmuError, match=r"panel: load returned Error: .*'codeHash' is "
                                                 "missing"):
        component.Component("panel", bad)


def test_content_guid_itself_hashes_the_description_with_the_placeholder():
    """The GUID rule lives in the contract: the archive as built (placeholder) and as shipped (its
    GUID written in) hash to the same GUID, so neither the packaging nor validation substitutes
    the placeholder itself."""
    md = packaging.complete_model_description(RAW, build=FULL, description="x", stop_time=1.0,
                                              step_size=0.01)
    assert f'guid="{contract.GUID_PLACEHOLDER}"'.encode() in md
    files = {contract.MODEL_DESCRIPTION: md, "resources/slave.py": b"code"}
    guid = contract.content_guid(files, "X")
    shipped = contract.with_guid(md, guid)
    assert f'guid="{guid}"'.encode() in shipped and contract.GUID_PLACEHOLDER.encode() not in shipped
    assert contract.content_guid({**files, contract.MODEL_DESCRIPTION: shipped}, "X") == guid
    other = contract.with_guid(md, "{11111111-2222-3333-4444-555555555555}")
    assert contract.content_guid({**files, contract.MODEL_DESCRIPTION: other}, "X") == guid
    assert contract.content_guid({**files, "resources/slave.py": b"code'"}, "X") != guid


def test_validation_recomputes_the_guid_of_a_built_fmu(built):
    """validation's archive_guid just calls content_guid on the archive as shipped."""
    from hsv_cosim.master.validation import archive_guid
    path = built["StructIc3xFin"]
    with zipfile.ZipFile(path) as z:
        files = {n: z.read(n) for n in z.namelist() if not n.endswith("/")}
    md = files[contract.MODEL_DESCRIPTION]
    guid = ElementTree.fromstring(md).get("guid")
    assert archive_guid(files, md, "StructIc3xFin") == guid
    assert contract.content_guid(files, "StructIc3xFin") == guid
