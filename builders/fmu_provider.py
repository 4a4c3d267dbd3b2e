"""FMUs built on demand: the ones a run needs, built into the build folder unless an FMU of the
same code and data is already there. ``hsv run`` without arguments calls :func:`provide`
through the entry point ``hsv_cosim.fmu_provider`` (pyproject.toml), so the master imports
nothing of the builders.

An FMU in the folder is current when its build annotation (``Build`` element of its model
description: build id, code hash, bundle name, pythonfmu version, data recipe, input timing)
equals the one :func:`.packaging.build_identity` gives its catalog entry now: the code hash
covers the bundled Python code and the export library's C source, the data recipe the code
that generates its data (:func:`.packaging.data_recipe_hash`), so an FMU whose code or data
recipe changed is built again and any other is kept.
"""
from __future__ import annotations

import time
import zipfile
from pathlib import Path
from typing import Callable, Iterable

from ..fmus import contract
from . import catalog, packaging


def is_current(spec: packaging.FmuSpec, path: Path) -> bool:
    """Whether ``path`` is an FMU built from ``spec``'s present code and data recipe."""
    try:
        with zipfile.ZipFile(path) as z:
            built = contract.read_build_info(z.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, contract.BuildAnnotationError):
        return False  # absent, unreadable or not ours: build it
    return (built is not None
            and built.to_attributes() == packaging.build_identity(spec).to_attributes())


def provide(names: Iterable[str], out_dir: Path,
            report: Callable[[str], None] = print) -> list[Path]:
    """``<out_dir>/<name>.fmu`` of every catalog FMU in ``names``, building those that are
    missing or not current (:func:`is_current`); one ``report`` line per FMU. Names that are
    not in the catalog raise KeyError naming them and the known ones."""
    specs = catalog.select(list(dict.fromkeys(names)))
    out_dir = Path(out_dir)
    paths = []
    for k, spec in enumerate(specs, 1):
        head = f"[{k:{len(str(len(specs)))}d}/{len(specs)}] {spec.name}"
        path = out_dir / f"{spec.name}.fmu"
        if is_current(spec, path):
            report(f"{head}: up to date ({path})")
        else:
            report(f"{head}: building ...")
            t0 = time.perf_counter()
            path = packaging.build_fmu(spec, out_dir)
            report(f"{head}: built in {time.perf_counter() - t0:.0f} s ({path})")
        paths.append(path)
    return paths
