"""The heated control surface's flutter boundary on its FE model's own temperatures (issue 14
item 3; seed 6.1.3): does what is left of the thermal ROM's error against its FE model matter
for flutter? A measurement, not a test.

    python tests/benchmarks/elevon_fe_flutter.py [--scenario FILE] [--fmu-dir DIR] [--times 50 150]

The FMU pair of ``hsv heated-flutter cruiser_elevon_flutter`` (AeroCruiserElevonClamped,
StructCruiserElevonHeated) swept as that command sweeps it (:class:`hsv_cosim.master.
heated_flutter.HeatedFlutter`, a two-point bracket over Mach 3-5.25 refined to 0.5 %, as
tests/master/test_heated_flutter.py), but with the structure's thermal coordinates c at each
swept Mach number M and time t the POD projection of the FE model's temperatures
(:func:`hsv_cosim.builders.thermal_vehicle.elevon.fe_run` at M on its training grid to 150 s,
projected on :func:`~hsv_cosim.builders.thermal_vehicle.elevon.basis`, linear in time between
its snapshots) instead of the ThermalCruiserElevon FMU's coordinates after the heating
system's run. (The FE on graded steps of ``elevon.snapshot_times(50)`` rather than of 150 s
stops at Mach 3 with a Rene 41 node at 76 K, below any table: hence the one grid.)

Measured (this session, the FMUs of the wall-patch ROM, about 5 min on the loaded 2-core
machine): flutter Mach 4.7013 at 50 s, 4.6090 at 150 s on the FE's temperatures (10.1 % of the
cold 5.1247 lost), against the ROM's 4.6813 and 4.5802 (10.6 %) through `hsv heated-flutter`:
the ROM's boundary within 0.6 % of the FE's. (The ROM of one wall temperature per heating
station gave 5.167 and 5.060: 10 % above the FE's.) The piston-theory estimate of
elevon_heated_layers.py loses 19 % on the same FE temperatures: its aerodynamics is not the
pair's.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from hsv_cosim.builders.thermal_vehicle import elevon
from hsv_cosim.master.flutter import FlutterSpec
from hsv_cosim.master.heated_flutter import HeatedFlutter, HeatedSpec
from hsv_cosim.master.linearize import spec_of
from hsv_cosim.master.scenario import load_scenario
from hsv_cosim.master.shipped import scenario_path

BRACKET = (3.0, 5.25)     # tests/master/test_heated_flutter.py's HEATED


class FeHistory:
    """The heated-flutter thermal history from the FE model: ``coordinates(mach, k)`` are the
    POD coordinates of the FE's temperatures after exposure time ``hspec.times[k]`` at Mach
    ``mach`` (one FE run per Mach number, cached)."""

    def __init__(self, hspec: HeatedSpec):
        self.hspec, self.runs = hspec, {}

    def coordinates(self, mach: float, k: int) -> dict:
        mach = float(mach)
        if mach not in self.runs:
            t, T = elevon.fe_run(mach)
            self.runs[mach] = (t, elevon.basis().project(T.T))
            print(f"  FE run at Mach {mach:.4f}", flush=True)
        t, A = self.runs[mach]
        a = np.array([np.interp(self.hspec.times[k], t, row) for row in A])
        return dict(zip(self.hspec.coordinates, a))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default="cruiser_elevon_flutter")
    ap.add_argument("--fmu-dir", action="append", default=[])
    ap.add_argument("--times", type=float, nargs="+", default=[50.0, 150.0])
    args = ap.parse_args(argv)
    sc = load_scenario(scenario_path(args.scenario), [Path(d) for d in args.fmu_dir])
    hspec = HeatedSpec.of(sc, sorted(set([0.0] + args.times)))
    history = FeHistory(hspec)
    fspec = FlutterSpec("aero.Mach", *BRACKET, points=2, rtol=5e-3, trace="panel.eta[1]",
                        verify_time=0.5)
    for k, t in enumerate(hspec.times):
        if t == 0.0:
            continue
        res = HeatedFlutter(sc, spec_of(sc), fspec, history, k).analyse(verify=False)
        onsets = [b.value for b in res.boundaries if b.kind == "onset"]
        print(f"FE temperatures, {t:g} s in flow: flutter Mach {onsets}", flush=True)


if __name__ == "__main__":
    main()
