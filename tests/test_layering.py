"""The product's layering and packaging (DESIGN section 2, issue 10):

(a) the import rules between the packages, read from every module's imports (ast, function-level
    imports included): ``fmus`` imports nothing of ``builders`` or ``master`` and names no
    ``hsv_cosim`` module absolutely (it is bundled into FMUs under another name); ``master``
    imports nothing of ``builders``; ``builders`` imports of the master only its file formats, ``master.ssp`` and
    ``master.trim_fragment`` (the start fragments a scenario names; the trajectory writes one); no
    product module imports ``tests`` or the old top-level names;
(b) pyproject's explicit ``packages`` list names every source folder, and each is a package;
(c) the wheel holds only ``hsv_cosim/...`` and its dist-info: every source file, the shipped
    models_xml, the native C source, the ``hsv`` script and the ``build`` command's entry point;
(d) the unzipped wheel, with no repository on the path and a temporary working directory, imports
    the command line from itself, finds and reads its shipped scenarios and systems, and builds
    and validates an FMU into ./build/fmus.
"""
from __future__ import annotations

import ast
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import textwrap
import tomllib
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
#: repository folder -> the package pip installs it as
FOLDERS = {"fmus": "hsv_cosim.fmus", "builders": "hsv_cosim.builders",
           "master": "hsv_cosim.master", "models_xml": "hsv_cosim.models_xml"}
#: the master modules the builders may import: file formats they write, importing only the stdlib
MASTER_FORMATS = ("hsv_cosim.master.ssp", "hsv_cosim.master.trim_fragment")
OLD_NAMES = ("fmus", "builders", "master", "models_xml", "tests")


def _source_files() -> list[Path]:
    """The files of the source folders a clean checkout has (tracked or new, never ignored)."""
    try:
        listed = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", *FOLDERS],
                                cwd=REPO, capture_output=True, text=True, check=True).stdout
        files = [REPO / line for line in listed.splitlines()]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout
        files = [p for f in FOLDERS for p in (REPO / f).rglob("*") if p.is_file()]
    return sorted(p for p in files if p.is_file() and "__pycache__" not in p.parts)


def _module_name(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = [FOLDERS[rel.parts[0]], *rel.parts[1:]]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> list[tuple[int, str, bool]]:
    """(line, absolute name, relative?) of every import in the module, relative ones resolved;
    ``from a import b`` imports ``a.b`` (a module or a name in ``a``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name, False) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package[:len(package) - node.level + 1])
                name = f"{base}.{node.module}" if node.module else base
            else:
                name = node.module
            out += [(node.lineno, f"{name}.{a.name}", bool(node.level)) for a in node.names]
    return out


def _within(name: str, package: str) -> bool:
    return name == package or name.startswith(package + ".")


def _violations() -> list[str]:
    found = []
    for path in _source_files():
        if path.suffix != ".py":
            continue
        where = path.relative_to(REPO)
        top = where.parts[0]
        for line, name, relative in _imports(path):
            first = name.split(".")[0]
            if first in OLD_NAMES:
                found.append(f"{where}:{line}: imports {name} (a repository folder, not the "
                             "installed hsv_cosim namespace)")
            if top == "fmus" and first == "hsv_cosim" and not relative:
                found.append(f"{where}:{line}: imports {name} absolutely; fmus is bundled into "
                             "FMUs under another name, so it imports relatively")
            if top == "fmus" and (_within(name, "hsv_cosim.builders")
                                  or _within(name, "hsv_cosim.master")):
                found.append(f"{where}:{line}: fmus imports {name}")
            if top == "master" and _within(name, "hsv_cosim.builders"):
                found.append(f"{where}:{line}: master imports {name} (the builders reach the "
                             "command line through the hsv_cosim.commands entry points)")
            if top == "builders" and _within(name, "hsv_cosim.master") \
                    and not any(_within(name, f) for f in MASTER_FORMATS):
                found.append(f"{where}:{line}: builders import {name} (of the master, only "
                             f"its file formats {', '.join(MASTER_FORMATS)})")
    return found


def test_import_rules_between_the_packages():
    assert _violations() == []


def test_the_import_reader_sees_what_it_must():
    """The rules above read real imports: relative ones resolved, function-level ones seen."""
    cli = {n: rel for _, n, rel in _imports(REPO / "master" / "cli.py")}
    assert cli["hsv_cosim.master.ssp.default_fmu_dir"] is True
    assert cli["hsv_cosim.master.validation.validate"] is True  # imported inside a function
    assert cli["importlib.metadata.entry_points"] is False
    built = {n for _, n, _ in _imports(REPO / "builders" / "systems.py")}
    assert {"hsv_cosim.master.ssp", "hsv_cosim.builders.system_builder.SystemBuilder",
            "hsv_cosim.fmus.physics.atmosphere.us1976"} <= built


def test_pyproject_names_every_source_folder():
    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert config["package-dir"] == {package: folder for folder, package in FOLDERS.items()}
    listed = set(config["packages"])
    folders = {_module_name(p.parent / "__init__.py") for p in _source_files()}
    assert folders - listed == set(), "source folders missing from pyproject's packages"
    assert listed - folders == set(), "packages in pyproject without a source folder"
    for package in listed:
        top, *sub = package.split(".")[1:]
        folder = REPO.joinpath(top, *sub)
        assert (folder / "__init__.py").is_file(), f"{folder} is listed but is no package"


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """A wheel built from a copy of the source files (the repository gets no build/ folder)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    for path in _source_files() + [REPO / "pyproject.toml", REPO / "README.md"]:
        dest = src / path.relative_to(REPO)
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, dest)
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q",
                    "-w", str(tmp / "dist")], check=True, capture_output=True, timeout=600)
    (found,) = (tmp / "dist").glob("hsv_cosim-*.whl")
    return found


def test_wheel_holds_only_the_namespace_with_its_data(wheel):
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/METADATA"))
        entry_points = z.read(f"{info}/entry_points.txt").decode()
    outside = [n for n in names if not n.startswith(("hsv_cosim/", info + "/"))]
    assert outside == []
    inside = {n[len("hsv_cosim/"):] for n in names if n.startswith("hsv_cosim/")}
    expected = {str(p.relative_to(REPO)) for p in _source_files()}
    assert expected - inside == set(), "source files missing from the wheel"
    assert inside - expected == set(), "files in the wheel that are no source file"
    for data in ("models_xml/ic3x_rigid_glide.ssd", "models_xml/ic3x_aeroelastic.ssd",
                 "models_xml/ic3x_aerothermoelastic.ssd",
                 "models_xml/scenarios/ic3x_aerothermoelastic.toml",
                 "models_xml/SixDofBody.modelDescription.xml",
                 "models_xml/scenarios/ic3x_rigid_glide.toml",
                 "models_xml/scenarios/ic3x_aeroelastic_doublet.toml"):
        assert data in inside
    assert any(n.startswith("builders/native/") and n.endswith(".c") for n in inside)
    assert "hsv = hsv_cosim.master.cli:main" in entry_points
    assert "build = hsv_cosim.builders.cli:register" in entry_points


PROBE = textwrap.dedent("""
    import json, sys
    from hsv_cosim.master import cli, shipped, ssp
    from hsv_cosim.master.scenario import load_scenario
    parser = cli.build_parser()
    scenario = parser.parse_args(["run", "ic3x_rigid_glide"]).scenario
    sc = load_scenario(scenario)
    system = ssp.read_system(sc.system_path)
    build = parser.parse_args(["build", "SixDofBody"])  # the builders' command, by entry point
    files = {n: getattr(m, "__file__", None) or "" for n, m in sys.modules.items()
             if n.startswith("hsv_cosim") and getattr(m, "__file__", None)}
    print(json.dumps({"scenario": scenario, "scenarios": sorted(shipped.shipped_scenarios()),
                      "results": str(sc.results), "fmu_dirs": [str(d) for d in sc.fmu_dirs],
                      "components": sorted(system.components), "build": build.func.__module__,
                      "fmu_dir": str(ssp.default_fmu_dir()), "files": files}))
""")


@pytest.mark.slow
def test_unzipped_wheel_runs_from_anywhere(wheel, tmp_path):
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as z:
        z.extractall(site)
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()
    # -S: no site-packages processing, so the editable install's path hook of this repository
    # is not loaded; the dependencies come from the environment's site-packages, behind the wheel
    deps = sysconfig.get_paths()["purelib"]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "HSV_BUILD_DIR")}
    env["PYTHONPATH"] = os.pathsep.join([str(site), deps])
    proc = subprocess.run([sys.executable, "-S", "-c", PROBE], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    got = json.loads(proc.stdout)
    assert got["files"] and all(Path(f).is_relative_to(site) for f in got["files"].values()), \
        [f for f in got["files"].values() if not Path(f).is_relative_to(site)]
    assert Path(got["scenario"]) == site / "hsv_cosim/models_xml/scenarios/ic3x_rigid_glide.toml"
    # every scenario the repository ships is in the wheel and found from it
    ours = sorted(p.stem for p in (REPO / "models_xml" / "scenarios").glob("*.toml"))
    assert got["scenarios"] == ours
    assert "ic3x_rigid_glide" in got["scenarios"]
    assert Path(got["results"]) == cwd / "results" / "ic3x_rigid_glide.csv"
    assert got["fmu_dirs"] == [] and Path(got["fmu_dir"]) == cwd / "build" / "fmus"
    assert got["components"] == ["aero", "body"]
    assert got["build"] == "hsv_cosim.builders.cli"
    for command in (["build", "SixDofBody"], ["validate"]):
        proc = subprocess.run([sys.executable, "-S", "-c", "import sys; from hsv_cosim.master."
                               f"cli import main; sys.exit(main({command!r}))"],
                              cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (cwd / "build" / "fmus" / "SixDofBody.fmu").is_file()
    assert "all FMUs valid" in proc.stdout
