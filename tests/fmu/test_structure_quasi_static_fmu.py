"""The sub-body structure FMU's ``quasi_static_above_hz`` (issue 13): the fin's modes above it
condensed quasi-statically (:meth:`hsv_cosim.fmus.physics.rom_sub_body.SubBodyModel.with_quasi_static`).
Every tolerance is stated next to its assertion."""
from __future__ import annotations

import math

import numpy as np

from tests.fmi_host import Instance
from tests.fmu.test_structure_fmu import _dataset


def _c1_low(fmu):
    """Half the lower end of c[1]'s training range, as the FMU describes it (the thermal
    basis itself takes a minute to build)."""
    import re
    import zipfile
    xml = zipfile.ZipFile(fmu).read("modelDescription.xml").decode()
    m = re.search(r'name="c\[1\]"[^>]*training range \[([-0-9.e+]+), ', xml)
    return 0.5 * float(m[1])


def _run(inst, n_steps, h=1e-3, k0=0):
    """Steps k0 .. k0 + n_steps - 1 of a varying load and a moving root; returns the
    (n_steps, m) modal amplitudes and (n_steps, 6) root loads."""
    d, F = [], []
    names = [f"d[{i}]" for i in range(1, 18)]
    loads = [f"{q}[{i}]" for q in ("F_root", "M_root") for i in (1, 2, 3)]
    for k in range(k0, k0 + n_steps):
        inst.set({"Q[1]": 30.0 * math.sin(0.3 * k), "Q[3]": -4.0, "Q[9]": 2.0 * math.cos(0.2 * k),
                  "u_root[3]": 1e-4 * k * k * h, "u_root_dot[3]": 2e-4 * k})
        inst.step(h)
        d.append(inst.get(names))
        F.append(inst.get(loads))
    return np.array(d), np.array(F)


def test_fin_fmu_condenses_as_the_numpy_model(built):
    """The FMU at 1 kHz against the numpy sub-body with the dataset's modes above 1 kHz condensed
    (12 of 17), the FMU's start and inputs: equal to 1e-12 of each output's range (the same
    arithmetic; the FMU runs sub_body_advance, the reference sub_body_step). The condensed
    modes differ from the stepped FMU's (the option does something: more than 1e-3 of their
    range) and the default (0) is the stepped model."""
    from hsv_cosim.fmus.physics import rom_free_body, rom_sub_body
    fmu = built["StructIc3xFin"]
    d = _dataset(fmu)
    model = rom_sub_body.SubBodyModel(d["Muu"], d["Mur"], d["Kuu"], d["Kur"], d["phi"],
                                      M_rr=d["Mrr"], K_rr=d["Krr"],
                                      c_uu=rom_free_body.modal_damping(d["omega"], d["zeta"]))
    qs = model.with_quasi_static_above(1000.0, d["omega"])
    assert int(qs.quasi_static.sum()) == 12
    n, h, steps = len(d["omega"]), 1e-3, 30
    with Instance(fmu, "qs") as inst:
        inst.initialize({"quasi_static_above_hz": 1000.0})
        d_fmu, F_fmu = _run(inst, steps)
    with Instance(fmu, "stepped") as inst:
        inst.initialize()
        d_dyn, _ = _run(inst, steps)
    def reference(m):
        state, d_ref, f_ref = None, [], []
        for k in range(steps):
            f = np.zeros(n)
            f[0], f[2], f[8] = 30.0 * math.sin(0.3 * k), -4.0, 2.0 * math.cos(0.2 * k)
            x_r = np.r_[0.0, 0.0, 1e-4 * k * k * h, 0.0, 0.0, 0.0]
            v_r = np.r_[0.0, 0.0, 2e-4 * k, 0.0, 0.0, 0.0]
            if state is None:
                state = rom_sub_body.sub_body_initial_state(
                    m, h, d0=m.static_modal_deflection(f), d_dot0=np.zeros(n),
                    x_r0=x_r - h * v_r, x_r_dot0=v_r, f0=f, t0=0.0)
            state, out = rom_sub_body.sub_body_step(m, state, f, x_r_next=x_r, x_r_dot_next=v_r)
            d_ref.append(out.d)
            f_ref.append(out.F_r)
        return np.array(d_ref), np.array(f_ref)

    def close(got, want):  # 1e-12 of each output's range (or size, for a near-constant one)
        scale = np.maximum(np.ptp(want, axis=0), np.abs(want).max(axis=0))
        return (np.abs(got - want).max(axis=0) <= 1e-12 * scale + 1e-300).all()

    ref, f_ref = reference(qs)
    scale = np.maximum(np.ptp(ref, axis=0), np.abs(ref).max(axis=0))
    # the unmirrored fin's mount is the identity: F_root, M_root are the interface force F_r
    assert close(d_fmu, ref) and close(F_fmu, f_ref)
    assert close(d_dyn, reference(model)[0])
    hi = qs.quasi_static
    assert (np.abs(d_fmu - d_dyn).max(axis=0)[hi] > 1e-3 * scale[hi]).any()


def test_heated_condensed_and_stepped_instances_do_not_share_models(built):
    """The thermal models are cached per FMU (shared by its instances): a condensed and a stepped
    instance at the same heated state, stepped alternately, give what each gives alone, bit for
    bit, and differ from each other."""
    fmu = built["StructIc3xFin"]
    c = {"c[1]": _c1_low(fmu)}
    steps = 10

    def alone(start):
        with Instance(fmu, "alone") as inst:
            inst.initialize({**c, **start})
            return np.hstack(_run(inst, steps))

    qs_alone, dyn_alone = alone({"quasi_static_above_hz": 500.0}), alone({})
    a, b = Instance(fmu, "a"), Instance(fmu, "b")
    a.initialize({**c, "quasi_static_above_hz": 500.0})
    b.initialize(c)
    out_a, out_b = [], []
    for k in range(steps):
        out_a.append(np.hstack(_run(a, 1, k0=k))[0])
        out_b.append(np.hstack(_run(b, 1, k0=k))[0])
    a.close()
    b.close()
    assert np.array_equal(np.array(out_a), qs_alone)
    assert np.array_equal(np.array(out_b), dyn_alone)
    assert not np.array_equal(qs_alone, dyn_alone)


def test_failed_condensed_step_leaves_no_trace(built):
    """With modes condensed (and heated: a condensed thermal model per state) the FMU's state
    still serialises, and a failed step leaves no trace (the models stay out of the state)."""
    from tests.fmu.test_structure_fmu import (
        _FAILING, _fin_inputs_at, assert_failed_step_leaves_no_trace)
    assert_failed_step_leaves_no_trace(built["StructIc3xFin"],
                                       {"interface_force": 2, "quasi_static_above_hz": 1000.0},
                                       _fin_inputs_at, _FAILING, 1e-3)
