"""Every FMU documents itself: ``documentation/index.html`` (FMI 2.0's place for it, section
2.2.7 of the standard) and the same content as ``documentation/about.json`` for ``hsv info``.

Generated at build time from what the FMU is made of, so it cannot drift from the model:

* what the model is (the catalog's description, the slave module's docstring);
* the equations of Klock (2017) it implements, by number, collected from the docstrings and
  comments of the code bundled into the FMU;
* its validity envelope: every input and parameter with declared limits;
* every variable with causality, variability, unit, start value, limits and description, read
  from the finished model description;
* the tests that verify it and what they show (:mod:`.verification`);
* the build identifier, the code hash, and the provenance of its data (the builder function and
  the hash of its recipe; the data themselves differ in round-off between machines, so their
  bytes are not named here, as they are not in the GUID).

Deterministic: the same code gives the same bytes, on any machine.
"""
from __future__ import annotations

import json
import re
from xml.etree import ElementTree as ET

from lxml import etree

from .verification import verification

_EQUATION = re.compile(r"\(([2-7]\.\d{1,3}[a-z]?)\)")   # the seed's chapters 2-7 number them


def equations(sources: dict[str, bytes]) -> list[str]:
    """The seed's equation numbers cited in the bundled sources, sorted by chapter and number."""
    found = set()
    for data in sources.values():
        found.update(_EQUATION.findall(data.decode("utf-8", "replace")))

    def key(n):
        chapter, rest = n.split(".")
        digits = re.match(r"\d+", rest).group()
        return int(chapter), int(digits), rest
    return sorted(found, key=key)


def _variables(md: bytes) -> list[dict]:
    root = etree.fromstring(md)
    out = []
    for sv in root.iter("ScalarVariable"):
        typ = next(c for c in sv if isinstance(c.tag, str))
        out.append({"name": sv.get("name"), "causality": sv.get("causality", "local"),
                    "variability": sv.get("variability", "continuous"), "type": typ.tag,
                    "unit": typ.get("unit", ""), "start": typ.get("start", ""),
                    "min": typ.get("min", ""), "max": typ.get("max", ""),
                    "description": sv.get("description", "")})
    return out


def _module_docstring(sources: dict[str, bytes], module: str) -> str:
    path = module.replace(".", "/") + ".py"
    text = sources.get(path, b"").decode("utf-8", "replace")
    m = re.match(r'\s*(?:from __future__[^\n]*\n\s*)?"""(.*?)"""', text, re.S)
    return m.group(1).strip() if m else ""


def about(spec, md: bytes, sources: dict[str, bytes], build) -> dict:
    """The documentation's content (``about.json``)."""
    variables = _variables(md)
    envelope = [v for v in variables if v["causality"] in ("input", "parameter")
                and (v["min"] or v["max"])]
    data = None
    if spec.make_resources is not None:
        maker = spec.make_resources
        qualname = getattr(maker, "__qualname__", repr(maker)).split(".<locals>")[0]
        data = {"builder": f"{maker.__module__}.{qualname}",
                "recipe_hash": build.data_recipe}
    return {
        "name": spec.name,
        "description": spec.description,
        "model": _module_docstring(sources, spec.module),
        "equations": equations(sources),
        "envelope": [{k: v[k] for k in ("name", "unit", "min", "max")} for v in envelope],
        "variables": variables,
        "verification": [{"test": t, "shows": s} for t, s in verification(
            spec.name, spec.module, spec.make_resources is not None)],
        "build": {"id": build.build_id, "code_hash": build.code_hash, "bundle": build.bundle,
                  "pythonfmu": build.pythonfmu,
                  "input_timing": None if build.input_timing is None else
                  build.input_timing.value},
        "data": data,
        "reference": "J. E. Klock, Simulation of aerothermoelastic hypersonic vehicles "
                     "(dissertation, 2017); equation numbers are its",
    }


def _table(parent, header, rows):
    t = ET.SubElement(parent, "table")
    tr = ET.SubElement(ET.SubElement(t, "thead"), "tr")
    for h in header:
        ET.SubElement(tr, "th").text = h
    body = ET.SubElement(t, "tbody")
    for r in rows:
        tr = ET.SubElement(body, "tr")
        for c in r:
            ET.SubElement(tr, "td").text = str(c)
    return t


def html(info: dict) -> bytes:
    """``index.html`` (well-formed XHTML5) of :func:`about`'s content."""
    root = ET.Element("html", xmlns="http://www.w3.org/1999/xhtml", lang="en")
    head = ET.SubElement(root, "head")
    ET.SubElement(head, "meta", charset="utf-8")
    ET.SubElement(head, "title").text = f"{info['name']}: documentation"
    ET.SubElement(head, "style").text = (
        "body{font-family:sans-serif;max-width:70em;margin:auto}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
        "text-align:left;vertical-align:top}pre{white-space:pre-wrap}")
    body = ET.SubElement(root, "body")
    ET.SubElement(body, "h1").text = info["name"]
    ET.SubElement(body, "p").text = info["description"]
    ET.SubElement(body, "h2").text = "The model"
    ET.SubElement(body, "pre").text = info["model"] or "(no module docstring)"
    ET.SubElement(body, "h2").text = "Equations"
    ET.SubElement(body, "p").text = (
        (", ".join(f"({n})" for n in info["equations"]) or "none cited")
        + f" of {info['reference']}.")
    ET.SubElement(body, "h2").text = "Validity envelope"
    ET.SubElement(body, "p").text = ("Inputs and parameters with declared limits; a value "
                                     "outside them is refused with fmi2Error naming it.")
    _table(body, ("variable", "unit", "min", "max"),
           [(v["name"], v["unit"], v["min"], v["max"]) for v in info["envelope"]])
    ET.SubElement(body, "h2").text = "Variables"
    keys = ("name", "causality", "variability", "type", "unit", "start", "min", "max",
            "description")
    t = _table(body, keys, [tuple(v[k] for k in keys) for v in info["variables"]])
    t.set("id", "variables")
    ET.SubElement(body, "h2").text = "Verification"
    ul = ET.SubElement(body, "ul")
    for v in info["verification"]:
        li = ET.SubElement(ul, "li")
        ET.SubElement(li, "code").text = v["test"]
        li[-1].tail = f": {v['shows']}"
    ET.SubElement(body, "h2").text = "Build and provenance"
    b = info["build"]
    rows = [("build", b["id"]), ("code hash", b["code_hash"]), ("bundle", b["bundle"]),
            ("pythonfmu", b["pythonfmu"]), ("input timing", b["input_timing"] or "(the plan's)")]
    if info["data"]:
        rows += [("data built by", info["data"]["builder"]),
                 ("data recipe hash", info["data"]["recipe_hash"])]
    _table(body, ("", ""), rows)
    ET.indent(root)
    return ("<!DOCTYPE html>\n" + ET.tostring(root, encoding="unicode") + "\n").encode()


def documentation_files(spec, md: bytes, sources: dict[str, bytes], build) -> dict[str, bytes]:
    """``{archive member: bytes}`` of the FMU's documentation."""
    info = about(spec, md, sources, build)
    return {"documentation/index.html": html(info),
            "documentation/about.json": json.dumps(info, indent=1, sort_keys=True).encode()}
