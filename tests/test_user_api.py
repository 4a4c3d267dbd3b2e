"""A system-integration test as a user writes it, against the documented pytest API only: the
``hsv_run`` fixture that installing hsv-cosim registers (hsv_cosim.master.testing). The one
thing a user does differently is where the FMUs are: a user runs ``hsv build`` first (then the
default ./build/fmus is found), here the session's freshly built FMUs are named."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def test_a_shipped_scenario_through_the_pytest_fixture(hsv_run, built):
    res = hsv_run("ic3x_rigid_glide", stop=0.2, outputs=["body.q_att[1]"],
                  fmu_dirs=[Path(built["SixDofBody"]).parent])
    assert res.time[0] == 0.0 and res.time[-1] == 0.2 and len(res.time) == 21
    assert res.unit("body.alt") == "m" and res.unit("body.alpha") == "rad"
    assert res.description("body.alt") == "Geodetic altitude"
    # 0.2 s of unpowered flight at Mach 6: drag slows the vehicle, the height barely changes
    assert np.all(np.diff(res["body.Mach"]) < 0) and res.final("body.Mach") < 6.0
    assert abs(res.at("body.alt", 0.1) - 22900.0) < 5.0
    assert "body.q_att[1]" in res
    # the scenario's own expectations were evaluated on the shortened run and hold there too,
    # except its final Mach number, which belongs to the full 3 s
    failed = {o.expectation.name for o in res.expectations if o.status == "FAIL"}
    assert failed == {"final body.Mach = 5.966 ± 0.01"}, failed
    assert not res.passed
