"""Variants of the README's aeroelastic doublet (issue 13) for the speed comparisons: the shipped
scenario runs the four fins' aero in one fin-set FMU (``aero_fins``, AeroIc3xFinSet) and the body
aero on its coarse mesh level (AeroIc3xBodyCoarse); its twin with four single-fin FMUs
(``aero_fin1..4``, AeroIc3xFin), the one on the fine body mesh (AeroIc3xBody), and the one with
the fins on their root shafts (AeroIc3xFinSetShaft, StructIc3xFinShaft: system
``ic3x_aeroelastic_finset_shaft``, issue 12 item 4) are made here from the loaded scenario, so the
variants differ from the shipped run in nothing else.
"""
from __future__ import annotations

import re
import zipfile
from pathlib import Path

from hsv_cosim.master import ssp
from hsv_cosim.master.scenario import Scenario

FIN_SET = "aero_fins"
N_FINS = 4
#: a fin-set variable: the fin's number as a suffix of the name (``Q2[5]``) or as the index of a
#: per-fin scalar (``delta[2]``)
_SUFFIXED = re.compile(rf"^{FIN_SET}\.([A-Za-z_]+?)([1-{N_FINS}])\[(\d+)\]$")
_INDEXED = re.compile(rf"^{FIN_SET}\.(delta|delta_dot|hinge_moment|mount_roll)\[([1-{N_FINS}])\]$")


def single_fin_name(name: str) -> str:
    """The single-fin system's name of a fin-set variable (``aero_fins.delta[3]`` ->
    ``aero_fin3.delta[1]``, ``aero_fins.Q2[5]`` -> ``aero_fin2.Q[5]``); other names unchanged.
    The set's totals (``aero_fins.F[1]``) have no single-fin name: refused."""
    if m := _INDEXED.match(name):
        return f"aero_fin{m[2]}.{m[1]}[1]"
    if m := _SUFFIXED.match(name):
        return f"aero_fin{m[2]}.{m[1]}[{m[3]}]"
    if name.startswith(FIN_SET + "."):
        raise KeyError(f"{name}: a fin-set total with no single-fin counterpart")
    return name


def single_fins(sc: Scenario, folder: Path | None = None) -> Scenario:
    """``sc`` (the shipped doublet, loaded) turned into its four-single-fin twin, in place: the
    system ``ic3x_aeroelastic.ssd`` beside the fin-set one, with the fin-set system's body aero
    (a copy written to ``folder`` when that is another mesh level than ``ic3x_aeroelastic``'s),
    the plan's ``aero_fins`` member (and end-value entry) replaced by ``aero_fin1..4``, the
    inputs and outputs renamed by :func:`single_fin_name`."""
    if sc.system_path.name != "ic3x_aeroelastic_finset.ssd":
        raise ValueError(f"{sc.path}: system {sc.system_path.name}, not the fin-set system")
    body_aero = ssp.read_system(sc.system_path).components["aero"].source
    sc.system_path = sc.system_path.with_name("ic3x_aeroelastic.ssd")
    if ssp.read_system(sc.system_path).components["aero"].source != body_aero:
        if folder is None:
            raise ValueError(f"{sc.path}: the fin-set system's body aero is {body_aero}; give a "
                             "folder for the single-fin system on it")
        body_mesh(sc, folder, Path(body_aero).stem)
    fins = [f"aero_fin{k}" for k in range(1, N_FINS + 1)]
    for group in sc.plan["groups"].values():
        for key in ("members", "end_inputs"):
            if key in group:
                group[key] = [m for member in group[key]
                              for m in (fins if member == FIN_SET else [member])]
    sc.inputs = {single_fin_name(k): v for k, v in sc.inputs.items()}
    sc.initial = {single_fin_name(k): v for k, v in sc.initial.items()}
    if sc.outputs is not None:
        sc.outputs = [single_fin_name(n) for n in sc.outputs]
    return sc


#: the body aero's mesh levels: level -> FMU
BODY_MESHES = {"fine": "AeroIc3xBody", "coarse": "AeroIc3xBodyCoarse"}


def body_mesh(sc: Scenario, folder: Path, fmu: str) -> Scenario:
    """``sc`` with its body aero ``aero`` on another mesh level (``fmu``, one of
    :data:`BODY_MESHES`' FMUs: the same variables): a copy of its system written to ``folder``
    with the component's source changed."""
    system = ssp.read_system(sc.system_path)
    comp = system.components["aero"]
    old = Path(comp.source).name
    if old.removesuffix(".fmu") not in BODY_MESHES.values():
        raise ValueError(f"{sc.system_path}: aero is {comp.source}, not a body mesh level")
    comp.source = comp.source.replace(old, f"{fmu}.fmu")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    level = next(k for k, v in BODY_MESHES.items() if v == fmu)
    path = folder / sc.system_path.name.replace(".ssd", f"_{level}.ssd")
    ssp.write_system(system, path, for_libcosim=False)
    sc.system_path = path
    return sc


def shaft_fins(sc: Scenario, folder: Path, fmu_dirs) -> Scenario:
    """``sc`` with the fins on their root shafts: the system
    ``ic3x_aeroelastic_finset_shaft`` (builders/systems.py) made from the model descriptions of
    its FMUs as built in ``fmu_dirs`` (the first folder holding each) and written to ``folder``;
    components, names and connections are the fin-set system's, the plan and the inputs
    unchanged. The trim fragment stays the clamped fins' (its unknowns are the rigid ones; the
    structures start from their static deflection under its loads)."""
    from hsv_cosim.builders import systems
    if sc.system_path.name != "ic3x_aeroelastic_finset.ssd":
        raise ValueError(f"{sc.path}: system {sc.system_path.name}, not the fin-set system")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for name in systems.SHAFT_FMUS:
        fmu = next((Path(d) / f"{name}.fmu" for d in fmu_dirs
                    if (Path(d) / f"{name}.fmu").is_file()), None)
        if fmu is None:
            raise FileNotFoundError(f"{name}.fmu in none of {[str(d) for d in fmu_dirs]}")
        with zipfile.ZipFile(fmu) as z:
            (folder / f"{name}.modelDescription.xml").write_bytes(z.read("modelDescription.xml"))
    path = folder / "ic3x_aeroelastic_finset_shaft.ssd"
    ssp.write_system(systems.ic3x_aeroelastic_finset_shaft(folder), path, for_libcosim=False)
    sc.system_path = path
    return sc


def write_body_scenario(folder: Path, fmu_dirs, level: str = "fine",
                        source: Path | None = None) -> Path:
    """The shipped doublet on another body mesh ``level`` (:data:`BODY_MESHES`) as a scenario
    file of its own, to be trimmed on that mesh (``hsv trim``) and run from its own trim: in
    ``folder``, its system (:func:`body_mesh`) and ``ic3x_aeroelastic_doublet_<level>.toml``,
    the shipped scenario's text with its system, its ``initial_from``
    (``trim/ic3x_aeroelastic_doublet_<level>.trim.toml`` beside it, written by ``hsv trim``) and
    its [trim] table's starts (the shipped trim's values: the other level's trim is near)
    changed. Returns the scenario's path. Then::

        hsv trim FOLDER/ic3x_aeroelastic_doublet_fine.toml --fmu-dir DIR
        python tests/benchmarks/bench_ic3x_doublet.py --cpu --fmu-dir DIR \\
            --scenario FOLDER/ic3x_aeroelastic_doublet_fine.toml --compare SHIPPED.csv
    """
    import tomllib
    from hsv_cosim.master.scenario import load_scenario
    src = Path(source) if source else (Path(__file__).resolve().parents[2] / "models_xml"
                                       / "scenarios" / "ic3x_aeroelastic_doublet.toml")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    sc = body_mesh(load_scenario(src, fmu_dirs=fmu_dirs), folder, BODY_MESHES[level])
    text = src.read_text()
    spec = tomllib.loads(text)
    trim = tomllib.loads((src.parent / spec["initial_from"]).read_text())["trim"]["variables"]
    name = f"ic3x_aeroelastic_doublet_{level}"
    lines = text.splitlines(keepends=True)
    current = None
    for k, line in enumerate(lines):
        if line.startswith("system = "):
            lines[k] = f'system = "{sc.system_path.resolve()}"\n'
        elif line.startswith("initial_from = "):
            lines[k] = f'initial_from = "trim/{name}.trim.toml"\n'
        if line.startswith("[[trim.variables]]"):
            current = ""
        elif current == "" and line.startswith("name = "):
            current = tomllib.loads(line)["name"]
        elif current and line.startswith("start = "):
            lines[k] = f"start = {trim[current]!r}  # the shipped scenario's trim\n"
            current = None
    path = folder / f"{name}.toml"
    path.write_text("".join(lines))
    return path


if __name__ == "__main__":
    import argparse
    ap = argparse.ArgumentParser(description="write the doublet's scenario on another body "
                                             "mesh level (write_body_scenario)")
    ap.add_argument("folder", type=Path)
    ap.add_argument("--level", choices=sorted(BODY_MESHES), default="fine")
    ap.add_argument("--fmu-dir", action="append", default=[])
    args = ap.parse_args()
    print(write_body_scenario(args.folder, [Path(d) for d in args.fmu_dir], args.level))
