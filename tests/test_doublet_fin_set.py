"""The README's aeroelastic doublet runs the four fins' aero in one fin-set FMU (issue 13): its
time histories equal those of its twin with four single-fin FMUs (the system ic3x_aeroelastic,
tests/benchmarks/doublet_variants.py) to round-off, through the whole coupled run (the
iterated interface loop inside the iterated aeroelastic loop, IQN-ILS, the predictor).

The fin set evaluates the same per-panel arithmetic as the four single fins, its sums in
another order (1e-12 per evaluation, tests/fmu/test_fin_set_fmu.py); the coupling iterations
carry such differences on without amplifying them much: measured 2.8e-13 of each signal's range
over 0.3 s with the doublet compressed into it (bench_ic3x_doublet.py --shift --compare). The
bound, 1e-10 of each signal's range (the start value's size for a constant), leaves room for
another BLAS and is far below what a fin fed another fin's inputs or a dropped load would leave
(the fins' loads differ between the pairs by percent).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from fmpy.util import read_csv

from hsv_cosim.master.scenario import build, load_scenario
from tests.benchmarks.doublet_variants import single_fin_name, single_fins

SCENARIO = Path(__file__).resolve().parent.parent / "models_xml" / "scenarios" / \
    "ic3x_aeroelastic_doublet.toml"
#: each fin's loads, hinge moment and a generalised force on its elastic and root shapes
FIN_OUTPUTS = [f"aero_fins.{q}{k}[{i}]" for k in range(1, 5) for q in ("F", "M")
               for i in (1, 2, 3)] + \
              [f"aero_fins.{q}[{k}]" for k in range(1, 5) for q in ("hinge_moment", "delta")] + \
              [f"aero_fins.Q{k}[{i}]" for k in range(1, 5) for i in (1, 18, 23)] + \
              [f"struct_fin{k}.tip_deflection" for k in range(1, 5)]
STOP = 0.008


def _run(built, tmp_path, tag: str, variant=None):
    sc = load_scenario(SCENARIO, fmu_dirs=[Path(built["SixDofBody"]).parent])
    sc.experiment.update(stop=STOP)
    sc.outputs = list(dict.fromkeys([*sc.outputs, *FIN_OUTPUTS]))
    for name, table in sc.inputs.items():  # the doublet's steps at 3, 5 and 7 ms
        if ".delta[" in name:
            table["times"] = [t if t < 0.5 else 0.003 + (t - 0.5) / 100 for t in table["times"]]
    if variant:
        variant(sc)
    csv = tmp_path / f"{tag}.csv"
    with build(sc, results=csv) as sim:
        sim.initialize(self_test=False)
        summary = sim.run()
    return summary, read_csv(csv)


def test_the_fin_set_doublet_equals_the_single_fin_one(built, tmp_path):
    set_summary, fin_set = _run(built, tmp_path, "fin_set")
    one_summary, singles = _run(built, tmp_path, "single_fins",
                                lambda sc: single_fins(sc, tmp_path / "single_fin_system"))
    assert set_summary["mean_iterations"] == one_summary["mean_iterations"]
    assert len(fin_set) == len(singles) == round(STOP / 0.001) + 1
    delta = fin_set["aero_fins.delta[1]"]
    assert np.ptp(delta) > 0.03 and np.ptp(fin_set["aero_fins.hinge_moment[1]"]) > 1.0
    for name in fin_set.dtype.names[1:]:
        a, b = fin_set[name], singles[single_fin_name(name)]
        scale = float(np.ptp(b)) or abs(float(b[0]))
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-10 * scale, err_msg=name)
