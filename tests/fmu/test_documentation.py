"""Every FMU documents itself (issue 15 item 2): ``documentation/index.html`` exists, is
well-formed XHTML5, lists every variable as its model description declares it, names the seed's
equations it implements and the tests that verify it (files that exist), and ``hsv info`` prints
the same."""
from __future__ import annotations

import json
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from lxml import etree

from hsv_cosim.builders import catalog
from hsv_cosim.master.info import describe

REPO = Path(__file__).resolve().parents[2]
XHTML = "{http://www.w3.org/1999/xhtml}"


def _docs(path):
    with zipfile.ZipFile(path) as z:
        return z.read("documentation/index.html"), json.loads(z.read("documentation/about.json"))


@pytest.mark.parametrize("name", sorted(catalog.SPECS))
def test_the_documentation_lists_every_variable_as_declared(built, name):
    page, about = _docs(built[name])
    assert page.startswith(b"<!DOCTYPE html>\n")
    root = etree.fromstring(page.split(b"\n", 1)[1])     # well-formed XML, or this raises
    assert root.tag == f"{XHTML}html" and root.find(f"{XHTML}head/{XHTML}title") is not None
    table = root.find(f".//{XHTML}table[@id='variables']")
    header = [th.text for th in table.iter(f"{XHTML}th")]
    rows = [[td.text or "" for td in tr.iter(f"{XHTML}td")]
            for tr in table.find(f"{XHTML}tbody").iter(f"{XHTML}tr")]
    md = read_model_description(str(built[name]))
    assert len(rows) == len(md.modelVariables)
    for row, v in zip(rows, md.modelVariables):
        got = dict(zip(header, row))
        unit = v.unit or (v.declaredType.unit if v.declaredType else "") or ""
        assert (got["name"], got["causality"], got["variability"], got["unit"]) == (
            v.name, v.causality, v.variability, unit)
        assert got["start"] == ("" if v.start is None else str(v.start))
        assert got["description"] == (v.description or "")
    text = etree.tostring(root, method="text", encoding="unicode")
    assert about["name"] == name and about["build"]["id"] in text
    for eq in about["equations"]:
        assert f"({eq})" in text


@pytest.mark.parametrize("name", sorted(catalog.SPECS))
def test_the_documentation_names_tests_that_exist(built, name):
    _, about = _docs(built[name])
    tests = [v["test"] for v in about["verification"]]
    assert tests and all((REPO / t).is_file() for t in tests), tests
    assert "tests/fmu/test_fuzz.py" in tests


def test_the_disciplines_cite_their_equations(built):
    cited = {n: set(_docs(built[n])[1]["equations"]) for n in
             ("AeroIc3xFin", "HeatIc3xFin", "StructIc3xFin", "ThermalRomSample", "PropIc3x")}
    assert {"2.23", "2.40"} <= cited["AeroIc3xFin"]          # oblique shock, piston theory
    assert {"2.43", "2.66"} <= cited["HeatIc3xFin"]          # Eckert, Fay-Riddell
    assert {"2.106", "2.117"} <= cited["StructIc3xFin"]      # three-level scheme, constraint
    assert {"2.83"} <= cited["ThermalRomSample"]             # Crank-Nicolson on the ROM
    assert {"2.121", "2.126"} <= cited["PropIc3x"]           # diffuser, thrust


def test_hsv_info_prints_the_documentation(built):
    text = describe(built["HeatIc3xFin"])
    for part in ("The model (documentation/index.html):", "Equations of Klock (2017):",
                 "Validity envelope:", "Verified by:", "tests/physics/test_heating.py",
                 "Data built by hsv_cosim.builders.heating_datasets"):
        assert part in text, part
