"""Turn a slave in ``fmus/`` into a complete, reproducible FMI 2.0 co-simulation FMU.

Steps (DESIGN section 4):

1. Stage the slave module and the part of ``fmus`` it imports under the unique name
   ``hsvlib_<code hash>`` with a ``_build_info.py``, and a generated entry module
   ``<Name>_<hash>.py`` for pythonfmu's loader.
   pythonfmu FMUs share ``sys.modules`` in one process; unique names keep two builds apart.
2. Let pythonfmu build the archive (it imports the slave and writes a first modelDescription).
3. Complete the modelDescription with lxml: unit definitions, the exact ``InitialUnknowns``,
   the build annotation (:class:`hsv_cosim.fmus.contract.BuildInfo`, with the hash of the
   data-generation recipe), no time stamp, a GUID that is a hash of the archive's code and
   description and of that recipe (:func:`hsv_cosim.fmus.contract.content_guid`).
4. Put the suite's own FMI export library (``builders/native``) in place of pythonfmu's Linux
   binary: it reports Python exceptions as ``fmi2Error`` and keeps the instance alive.
5. Write the archive deterministically (sorted entries, fixed times and permissions), so two
   builds of the same code are byte-identical, and, when asked (``hsv build --models-xml DIR``,
   ``build_fmu(..., models_xml=DIR)``), the canonical XML to ``DIR``.
"""
from __future__ import annotations

import ast
import hashlib
import io
import shutil
import sys
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import pythonfmu
from lxml import etree
from pythonfmu.builder import FmuBuilder

from .. import fmus as _fmus_package
from ..fmus.contract import (BUILD_ELEMENT, DATA_FOLDER, DATA_PREFIX, GUID_PLACEHOLDER, MANIFEST,
                             TOOL, BuildInfo, InputTiming, content_guid, manifest, with_guid)
from .fmu_docs import documentation_files
from .units import unit_definitions

BUILDERS_DIR = Path(__file__).resolve().parent
FMUS_DIR = Path(_fmus_package.__file__).resolve().parent
GENERATION_TOOL = "hsv-cosim {version} (PythonFMU {pythonfmu})"
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)
@dataclass(frozen=True)
class FmuSpec:
    """What to build: an FMU ``name`` (its model identifier) from class ``cls`` in ``module``.

    ``module`` is a dotted path inside the ``fmus`` package (``"slaves.sixdof"``).
    ``make_resources(folder)`` writes the FMU's data files (meshes, ROM matrices) into
    ``resources/data``; it runs once per build. ``class_attrs`` are build-time constants set on
    the FMU's class (for example the number of load ports of a body). ``example_parameters`` and
    ``example_inputs`` are a valid operating point, used by the tests and in the documentation.
    ``input_timing`` = :attr:`InputTiming.END` declares that the inputs of a step are that
    step's end values (the build annotation's ``inputTiming="end"``: the inputs set before
    doStep(t, h) are their values at t + h, so an iterating master should hand the FMU end
    values, not window means); None declares nothing. (A string is read as an
    :class:`InputTiming` value.)
    """

    name: str
    module: str
    cls: str
    description: str
    make_resources: Callable[[Path], None] | None = None
    stop_time: float = 1.0
    step_size: float = 1e-3
    class_attrs: dict = field(default_factory=dict)
    example_parameters: dict = field(default_factory=dict)
    example_inputs: dict = field(default_factory=dict)
    fmus_dir: Path = field(default=FMUS_DIR)
    # END: the FMU's inputs for a step are that step's END values (the three-level structures
    # average the levels themselves); written into the build annotation the master reads, so
    # that an iterated group hands it end values rather than window means
    input_timing: InputTiming | None = None

    def __post_init__(self):
        if self.input_timing is not None:  # InputTiming("end") is InputTiming.END; bad: refused
            object.__setattr__(self, "input_timing", InputTiming(self.input_timing))


def _relative_imports(path: Path, fmus_dir: Path) -> set[Path]:
    """The files inside ``fmus_dir`` that module ``path`` imports relatively (one level)."""
    tree = ast.parse(path.read_bytes(), filename=str(path))
    package = path.parent
    found = set()
    for node in ast.walk(tree):
        if not isinstance(node, ast.ImportFrom) or node.level == 0:
            continue
        base = package
        for _ in range(node.level - 1):
            base = base.parent
        target = base.joinpath(*node.module.split(".")) if node.module else base
        candidates = [target.with_suffix(".py"), target / "__init__.py"]
        candidates += [target / f"{alias.name}.py" for alias in node.names]
        found.update(c.resolve() for c in candidates if c.is_file())
    return {f for f in found if fmus_dir.resolve() in f.parents}


def _bundle_files(fmus_dir: Path, module: str) -> dict[str, bytes]:
    """The sources an FMU needs: ``module`` (dotted, inside ``fmus_dir``), everything it imports
    from the package transitively, and the ``__init__`` of every package on the way."""
    fmus_dir = fmus_dir.resolve()
    todo = [fmus_dir.joinpath(*module.split(".")).with_suffix(".py"), fmus_dir / "__init__.py"]
    if not todo[0].is_file():
        raise FileNotFoundError(f"slave module {module!r} not found: {todo[0]} does not exist")
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for parent in path.parents:
            if parent == fmus_dir.parent:
                break
            todo.append(parent / "__init__.py")
        todo.extend(_relative_imports(path, fmus_dir) - seen)
    return {p.relative_to(fmus_dir).as_posix(): p.read_bytes()
            for p in sorted(seen) if p.name != "_build_info.py"}


def code_hash(fmus_dir: Path, module: str) -> str:
    """Hash of the code bundled for ``module``, the export library and the pythonfmu version."""
    h = hashlib.sha256()
    for rel, data in _bundle_files(fmus_dir, module).items():
        h.update(rel.encode() + b"\0" + hashlib.sha256(data).digest())
    from . import native        # how the export library is built, not the compiler's bytes
    for source in native.SOURCES:
        h.update(source.read_bytes())
    h.update(" ".join(native.CFLAGS + native.LOADER_FLAGS).encode())
    for header in sorted(native.fmi2_include().glob("fmi2*.h")):
        h.update(header.name.encode() + b"\0" + header.read_bytes())
    h.update(pythonfmu.__version__.encode())
    return h.hexdigest()


def build_identity(spec: FmuSpec) -> BuildInfo:
    """The build annotation of ``spec``'s FMU: code hash, bundle name, data recipe, timing."""
    from hsv_cosim.fmus import __version__
    digest = code_hash(spec.fmus_dir, spec.module)
    return BuildInfo(build_id=f"{__version__}+{digest[:12]}", code_hash=digest,
                     bundle=f"hsvlib_{digest[:12]}", pythonfmu=pythonfmu.__version__,
                     data_recipe=None if spec.make_resources is None
                     else data_recipe_hash(spec.make_resources),
                     input_timing=spec.input_timing)


def _stage(spec: FmuSpec, stage: Path, build: BuildInfo) -> tuple[Path, list[Path]]:
    pkg = stage / build.bundle
    for rel, data in _bundle_files(spec.fmus_dir, spec.module).items():
        (pkg / rel).parent.mkdir(parents=True, exist_ok=True)
        (pkg / rel).write_bytes(data)
    (pkg / "_build_info.py").write_text(
        '"""Written by builders.packaging: which build this bundled code is (the model '
        'description\'s build annotation)."""\n'
        "from .contract import BuildInfo\n\n"
        f"BUILD_INFO = BuildInfo.from_attributes({build.to_attributes()!r})\n")
    project = [pkg]
    if spec.make_resources is not None:
        data = stage / DATA_FOLDER  # pythonfmu puts project files into resources/
        data.mkdir()
        spec.make_resources(data)
        project.append(data)
    module = f"{spec.name}_{build.code_hash[:10]}"
    entry = stage / f"{module}.py"  # beside the bundle: pythonfmu imports it from its folder
    # pythonfmu's loader finds the slave class by the literal text "class X(Fmi2Slave):"
    entry.write_text(
        f'"""FMU entry module of {spec.name}, generated by builders.packaging (build '
        f'{build.build_id})."""\n'
        f"from {build.bundle}.{spec.module} import {spec.cls} as Fmi2Slave\n\n\n"
        f"class {spec.name}(Fmi2Slave):\n"
        f'    """{spec.description}"""\n'
        + "".join(f"    {k} = {v!r}\n" for k, v in sorted(spec.class_attrs.items())))
    return entry, project


def _insert_in_order(root: etree._Element, elem: etree._Element):
    """Insert a top-level element where the FMI 2.0 schema wants it."""
    order = ["ModelExchange", "CoSimulation", "UnitDefinitions", "TypeDefinitions",
             "LogCategories", "DefaultExperiment", "VendorAnnotations", "ModelVariables",
             "ModelStructure"]
    rank = order.index(elem.tag)
    for i, child in enumerate(root):
        if order.index(child.tag) > rank:
            root.insert(i, elem)
            return
    root.append(elem)


def initial_unknowns(variables: list[etree._Element]) -> list[int]:
    """1-based indices of the variables FMI 2.0 requires in ``InitialUnknowns`` (no Derivatives):
    outputs whose effective ``initial`` is approx or calculated, and calculated parameters."""
    idx = []
    for i, sv in enumerate(variables, start=1):
        causality, initial = sv.get("causality", "local"), sv.get("initial")
        if causality == "output" and initial in (None, "approx", "calculated"):
            idx.append(i)
        elif causality == "calculatedParameter" and initial in (None, "approx", "calculated"):
            idx.append(i)
    return idx


def complete_model_description(raw: bytes, *, build: BuildInfo, description: str,
                               stop_time: float, step_size: float) -> bytes:
    """pythonfmu's modelDescription -> the full contract of DESIGN section 4 (GUID placeholder)."""
    root = etree.fromstring(raw, etree.XMLParser(remove_blank_text=True))
    root.attrib.pop("generationDateAndTime", None)
    root.set("guid", GUID_PLACEHOLDER)
    root.set("generationTool", GENERATION_TOOL.format(version=build.version,
                                                      pythonfmu=pythonfmu.__version__))
    root.set("version", build.build_id)
    root.set("description", description)
    variables = root.findall("ModelVariables/ScalarVariable")
    used = {sv[0].get("unit") for sv in variables if sv[0].get("unit")}
    if used:
        _insert_in_order(root, unit_definitions(used))
    for old in root.findall("DefaultExperiment"):
        root.remove(old)
    _insert_in_order(root, etree.Element("DefaultExperiment", startTime="0.0",
                                         stopTime=repr(float(stop_time)),
                                         stepSize=repr(float(step_size))))
    vendor = etree.Element("VendorAnnotations")
    tool = etree.SubElement(vendor, "Tool", name=TOOL)
    etree.SubElement(tool, BUILD_ELEMENT, build.to_attributes())
    _insert_in_order(root, vendor)
    structure = root.find("ModelStructure")
    for old in structure.findall("InitialUnknowns"):
        structure.remove(old)
    unknowns = initial_unknowns(variables)
    if unknowns:
        init = etree.SubElement(structure, "InitialUnknowns")
        for i in unknowns:
            etree.SubElement(init, "Unknown", index=str(i))
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def _root_of(module: str, roots: dict[str, Path]) -> str | None:
    """The package of ``roots`` that dotted ``module`` lies in, if any."""
    return next((r for r in roots if module == r or module.startswith(r + ".")), None)


def _package_relative(path: Path, roots: dict[str, Path]) -> str:
    """``path`` as ``builders/...`` or ``fmus/...``: the same in a source tree and an install."""
    for root, folder in roots.items():
        if path.is_relative_to(folder):
            return f"{root.rpartition('.')[2]}/{path.relative_to(folder).as_posix()}"
    raise ValueError(f"{path} is not in {sorted(roots)}")


def _parse(path: Path) -> ast.Module:
    return ast.parse(path.read_bytes(), filename=str(path))


def _imported_sources(path: Path, roots: dict[str, Path], tree: ast.Module | None = None
                      ) -> set[Path]:
    """Files of the packages ``roots`` (top-level name -> folder) that ``path`` (parsed:
    ``tree``) imports, relatively or absolutely, anywhere in the module (one level)."""
    tree = _parse(path) if tree is None else tree
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = path.parent
            for _ in range(node.level - 1):
                base = base.parent
            target = base.joinpath(*node.module.split(".")) if node.module else base
        elif isinstance(node, ast.ImportFrom) and _root_of(node.module, roots):
            root = _root_of(node.module, roots)
            target = roots[root].joinpath(*node.module[len(root) + 1:].split(".")) \
                if node.module != root else roots[root]
        elif isinstance(node, ast.Import):
            for alias in node.names:
                root = _root_of(alias.name, roots)
                if root:
                    t = roots[root].joinpath(*alias.name[len(root) + 1:].split(".")) \
                        if alias.name != root else roots[root]
                    found.update(c for c in (t.with_suffix(".py"), t / "__init__.py") if c.is_file())
            continue
        else:
            continue
        candidates = [target.with_suffix(".py"), target / "__init__.py"]
        candidates += [target / f"{alias.name}.py" for alias in node.names]
        found.update(c.resolve() for c in candidates if c.is_file())
    return found


#: the module-level name under which a builder module lists the data files it reads
RECIPE_DATA = "RECIPE_DATA"


def recipe_data(path: Path, tree: ast.Module | None = None) -> list[tuple[str, str]]:
    """The data files the module at ``path`` (parsed: ``tree``) declares it reads: its
    module-level ``RECIPE_DATA = ((package, resource), ...)``, a literal (read without
    importing the module)."""
    tree = _parse(path) if tree is None else tree
    for node in tree.body:
        targets = (node.targets if isinstance(node, ast.Assign)
                   else [node.target] if isinstance(node, ast.AnnAssign) else [])
        if any(isinstance(t, ast.Name) and t.id == RECIPE_DATA for t in targets):
            return [(str(p), str(r)) for p, r in ast.literal_eval(node.value)]
    return []


def _resource_file(package: str, resource: str) -> Path:
    """The file of ``resource`` in ``package`` (source tree or install alike)."""
    from importlib.resources import files
    return Path(str(files(package) / resource))


def data_recipe_hash(make_resources: Callable[[Path], None]) -> str:
    """Hash of what generates an FMU's data: the maker's name (which names its dataset), the
    source of its module with everything it imports from ``builders`` and ``fmus``,
    transitively, and the data files those modules read (their :data:`RECIPE_DATA`: the IC3X
    terminal start fragment, on whose path the thermal ROMs are trained; no other file is read
    by a dataset build, measured by auditing every file each catalog maker opens). Not the
    data's bytes (see :func:`hsv_cosim.fmus.contract.content_guid`)."""
    roots = {"hsv_cosim.builders": BUILDERS_DIR, "hsv_cosim.fmus": FMUS_DIR}
    package, _, rest = make_resources.__module__.partition(".")
    package2, _, rest = rest.partition(".")
    todo = [roots[f"{package}.{package2}"].joinpath(*rest.split(".")).with_suffix(".py")]
    seen: set[Path] = set()
    data: set[tuple[str, str]] = set()
    while todo:
        path = todo.pop().resolve()
        if path in seen:
            continue
        seen.add(path)
        tree = _parse(path)
        todo.extend(_imported_sources(path, roots, tree) - seen)
        data.update(recipe_data(path, tree))
    h = hashlib.sha256(f"{make_resources.__module__}.{make_resources.__name__}".encode())
    for path in sorted(seen):
        h.update(_package_relative(path, roots).encode() + b"\0"
                 + hashlib.sha256(path.read_bytes()).digest())
    for package, resource in sorted(data):
        h.update(f"{package}/{resource}".encode() + b"\0"
                 + hashlib.sha256(_resource_file(package, resource).read_bytes()).digest())
    return h.hexdigest()


def write_zip(files: dict[str, bytes], path: Path):
    """Deterministic archive: sorted members, fixed time stamps and permissions."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name in sorted(files):
            info = zipfile.ZipInfo(name, date_time=_ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.create_system = 3
            mode = 0o755 if name.startswith("binaries/") else 0o644
            info.external_attr = (0o100000 | mode) << 16
            z.writestr(info, files[name])
    path.write_bytes(buf.getvalue())


def _forget_modules(prefixes: tuple[str, ...]):
    """The build imported the staged bundle; drop it so that FMUs loaded later in this process
    import their own copy from their own resources."""
    for name in list(sys.modules):
        if name.split(".")[0] in prefixes:
            del sys.modules[name]


def build_fmu(spec: FmuSpec, out_dir: Path, models_xml: Path | None = None, *,
              export_library: str = "native") -> Path:
    """Build ``<out_dir>/<spec.name>.fmu``; also write ``<models_xml>/<name>.modelDescription.xml``.

    ``export_library="pythonfmu"`` keeps pythonfmu's stock Linux binary (for comparisons only: it
    reports Python exceptions as fmi2Fatal and cannot report fmi2Error).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    build = build_identity(spec)
    if export_library not in ("native", "pythonfmu"):
        raise ValueError(f"export_library must be 'native' or 'pythonfmu', not {export_library!r}")
    library = None
    if export_library == "native":
        from . import native
        library = native.build_export_library(out_dir / "native")
    with tempfile.TemporaryDirectory(prefix="hsv_build_") as tmp:
        tmp = Path(tmp)
        entry, project = _stage(spec, tmp / "stage", build)
        path_before = list(sys.path)
        try:
            raw_fmu = FmuBuilder.build_FMU(entry, dest=tmp / "raw", project_files=project,
                                           canGetAndSetFMUstate=True, canSerializeFMUstate=True)
        finally:
            sys.path[:] = path_before
            _forget_modules((build.bundle, entry.stem))
        with zipfile.ZipFile(raw_fmu) as z:
            files = {n: z.read(n) for n in z.namelist() if not n.endswith("/")}
    files = {n: d for n, d in files.items() if "__pycache__" not in n}
    if spec.make_resources is not None and not any(n.startswith(DATA_PREFIX) for n in files):
        raise RuntimeError(f"{spec.name}: make_resources {spec.make_resources.__name__} wrote "
                           f"nothing into {DATA_PREFIX}")
    if library is not None:
        files[f"binaries/linux64/{spec.name}.so"] = library.read_bytes()
        files[native.PYTHON_RECORD] = native.python_record()   # where the loader finds Python
    files["resources/slaveclass.txt"] = spec.name.encode()
    md = complete_model_description(files["modelDescription.xml"], build=build,
                                    description=spec.description, stop_time=spec.stop_time,
                                    step_size=spec.step_size)
    files["modelDescription.xml"] = md
    files.update(documentation_files(spec, md, _bundle_files(spec.fmus_dir, spec.module), build))
    files[MANIFEST] = manifest(files, spec.name)
    files["modelDescription.xml"] = with_guid(md, content_guid(files, spec.name))
    target = out_dir / f"{spec.name}.fmu"
    write_zip(files, target)
    if models_xml is not None:
        Path(models_xml).mkdir(parents=True, exist_ok=True)
        (Path(models_xml) / f"{spec.name}.modelDescription.xml").write_bytes(
            files["modelDescription.xml"])
    return target


def build_all(specs, out_dir: Path, models_xml: Path | None = None, progress=None) -> list[Path]:
    """Build several FMUs; ``progress`` is an optional callable taking the FMU name."""
    paths = []
    for spec in specs:
        if progress:
            progress(spec.name)
        paths.append(build_fmu(spec, out_dir, models_xml))
    return paths


def clean(out_dir: Path):
    shutil.rmtree(out_dir, ignore_errors=True)
