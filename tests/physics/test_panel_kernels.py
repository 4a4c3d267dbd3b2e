"""The compiled panel kernel (fmus/physics/panel_kernels*.py) against the numpy reference.

Every aero dataset the catalog ships (IC3X body, fin, vehicle; cruiser body, elevon, rudder,
vehicle; the flutter panels), deformed by its mode shapes and moving (body rates and mode
rates), with each of the three pressure methods, at flight conditions that put panels in all
four shock-expansion regimes. With its steady-state table off (``table=False``, as
``HSV_AERO_TABLE=0``) the kernel evaluates the same formulas per panel instead of per
gathered regime, with fastmath off, so the two agree to round-off: per-panel quantities to
1e-12 relative (the local Mach number near the vacuum limit to its conditioning, below), force
and moment sums to 1e-12 of the sum of the panel forces' magnitudes (the resultant can cancel,
so its own size is no scale; the sums are taken in another order). The same for the work
around the loads that the kernels also do: the deformation by the mode shapes, the generalised
forces Phi^T F and the heating stations' edge conditions. With the table on (the compiled
default) the panel states and loads are within its stated bound of the exact ones on every
dataset at Mach 3-10 (test_table_within_its_bound_on_every_dataset).

The compiled kernels run in parallel; their results are the same bits for any number of
threads (a subprocess with numba's pool at 3 threads, run on 1, 2 and 3 of them).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from io import BytesIO

import numpy as np
import pytest

from hsv_cosim.builders import catalog
from hsv_cosim.fmus.physics import panel_aero as pa
from hsv_cosim.fmus.physics import panel_kernels as pk

pytest.importorskip("numba")

AERO_FMUS = sorted(n for n, s in catalog.SPECS.items() if s.module == "slaves.aero"
                   and not s.class_attrs)
# (Mach, alpha, beta): cruise; steep enough for detached shocks and separated lee panels
CONDITIONS = [(6.0, 0.04, 0.01), (3.0, 0.9, -0.3), (12.0, -0.5, 0.2)]


def _dataset(built, name):
    with zipfile.ZipFile(built[name]) as z:
        return dict(np.load(BytesIO(z.read("resources/data/aero.npz"))))


def _deformed(data, rng):
    x, modes = data["vertices"], data["modes"]
    size = np.linalg.norm(np.ptp(x, axis=0))
    if len(modes):  # a visible deformation: 1 % of the size per mode at most
        reach = np.abs(modes).reshape(len(modes), -1).max(axis=1)
        x = x + np.einsum("m,mvi->vi", 0.01 * size / reach * rng.uniform(-1, 1, len(modes)),
                          modes)
    vel = np.cross(rng.normal(size=3) * 50.0 / size, x - x.mean(axis=0))
    return x, vel


@pytest.mark.parametrize("name", AERO_FMUS)
def test_compiled_equals_numpy_on_every_dataset(built, name):
    data = _dataset(built, name)
    rng = np.random.default_rng(13)
    x, vel = _deformed(data, rng)
    tri = data["triangles"]
    ref = data["ref_point"]
    worst = {}
    for method in pa.METHODS:
        for mach, alpha, beta in CONDITIONS:
            kw = dict(mach=mach, p_inf=3000.0, alpha=alpha, beta=beta, method=method,
                      vertex_velocity=vel, a_inf=300.0, ref_point=ref)
            a = pk.loads(x, tri, compiled=False, **kw)
            b = pk.loads(x, tri, compiled=True, table=False, **kw)
            np.testing.assert_array_equal(a.regime, b.regime)
            for q in ("p_ratio", "T_ratio"):
                np.testing.assert_allclose(getattr(b, q), getattr(a, q), rtol=1e-12,
                                           atol=1e-14, err_msg=f"{name} {q} method {method}")
            finite = np.isfinite(a.mach)
            np.testing.assert_array_equal(finite, np.isfinite(b.mach))
            # near the vacuum limit nu_max - nu ~ (K^2 - 1)/M: the rounding of nu is amplified
            # by M (gas_dynamics.inverse_prandtl_meyer), 1e-11 relative at M = 5e4 on the lee
            # of the cruiser body at Mach 12
            m_a, m_b = a.mach[finite], b.mach[finite]
            np.testing.assert_array_less(np.abs(m_b - m_a),
                                         1e-12 * m_a * np.maximum(1.0, m_a / 100.0))
            for q in ("centroids", "normals", "areas"):
                np.testing.assert_allclose(getattr(b.geometry, q), getattr(a.geometry, q),
                                           rtol=1e-13, atol=1e-15)
            scale = np.abs(a.panel_forces).sum()
            np.testing.assert_allclose(b.panel_forces, a.panel_forces, rtol=1e-12,
                                       atol=1e-14 * scale)
            arm = np.ptp(x, axis=0).max()
            np.testing.assert_allclose(b.force, a.force, rtol=0, atol=1e-12 * scale)
            np.testing.assert_allclose(b.moment, a.moment, rtol=0, atol=1e-12 * scale * arm)
            # (a flat panel on the lee side has no Newtonian load at all: scale 0)
            worst[method] = max(worst.get(method, 0.0),
                                np.abs(b.force - a.force).max() / max(scale, 1e-300))
    print(f"{name}: {len(tri)} panels, worst |dF|/sum|f| per method {worst}")


def _around_the_loads(data, compiled, table=None):
    """The deformation by the shapes (amplitudes and rates), the generalised forces of the
    loads on the deformed surface, the stations' edge conditions: what the aero slave asks of
    the kernels besides the loads, on one copy of the dataset."""
    rng = np.random.default_rng(17)
    x0, modes, tri = data["vertices"], data["modes"], data["triangles"]
    n_m = len(modes)
    flat = np.ascontiguousarray(np.swapaxes(modes.reshape(1, n_m, 3 * len(x0)), 1, 2))
    reach = np.abs(modes).reshape(n_m, -1).max(axis=1) if n_m else np.ones(0)
    size = np.linalg.norm(np.ptp(x0, axis=0))
    eta, eta_dot = (0.01 * size / reach * rng.uniform(-1, 1, (2, 1, n_m)))
    x, vel = pk.deformation(x0[None], flat, eta, 100.0 * eta_dot, compiled=compiled)
    lo = pk.loads(x[0], tri, mach=6.0, p_inf=3000.0, alpha=0.3, beta=0.1, vertex_velocity=vel[0],
                  a_inf=300.0, ref_point=data["ref_point"], compiled=compiled, table=table)
    phi = ((modes[:, tri[:, 0]] + modes[:, tri[:, 1]] + modes[:, tri[:, 2]]) / 3.0).reshape(
        1, n_m, 3 * len(tri))
    q = pk.modal_forces(phi, lo.panel_forces[None], compiled=compiled)
    stations = np.split(data["station_triangles"], data["station_offsets"][1:-1])
    edge = pk.station_conditions(pa.station_indicator(stations, len(tri)), lo.geometry.areas,
                                 lo.p_ratio, lo.T_ratio, lo.mach, lo.regime, 3000.0, 220.0,
                                 287.05, compiled=compiled) if len(stations[0]) else np.zeros(0)
    return dict(x=x, vel=vel, q=q, edge=edge, f=lo.panel_forces, phi=phi)


@pytest.mark.parametrize("name", AERO_FMUS)
def test_compiled_equals_numpy_around_the_loads(built, name):
    """Deformed vertices and rates to 1e-13 of their size (a sum of a few products), Phi^T F to
    1e-12 of the sum of the magnitudes of its terms, the edge conditions to 1e-12 relative (a
    mean of positive terms: the panels' own round-off differences, above, carry into them)."""
    data = _dataset(built, name)
    a, b = (_around_the_loads(data, flag, table=False) for flag in (False, True))
    for q in ("x", "vel"):
        np.testing.assert_allclose(b[q], a[q], rtol=0, atol=1e-13 * np.abs(a[q]).max(),
                                   err_msg=q)
    terms = np.abs(a["phi"]) @ np.abs(a["f"]).reshape(-1)
    np.testing.assert_array_less(np.abs(b["q"] - a["q"]), 1e-12 * terms + 1e-300)
    np.testing.assert_allclose(b["edge"], a["edge"], rtol=1e-12, atol=0)
    assert len(data["modes"]) == 0 or np.abs(a["x"] - data["vertices"]).max() > 0


TABLE_CONDITIONS = [(m, alpha, beta) for m in (3.0, 4.5, 6.0, 8.0, 10.0)
                    for alpha, beta in ((0.04, 0.01), (0.5, -0.2), (-0.9, 0.3))]


def _relative(exact, table):
    """max |table/exact - 1| where exact is finite and nonzero; elsewhere the two equal."""
    ok = np.isfinite(exact) & (exact != 0.0)
    np.testing.assert_array_equal(table[~ok], exact[~ok])
    return np.abs(table[ok] / exact[ok] - 1.0).max(initial=0.0)


@pytest.mark.parametrize("name", AERO_FMUS)
def test_table_within_its_bound_on_every_dataset(built, name):
    """The steady-state table (the compiled default) against the exact compiled state on every
    dataset, deformed, shock-expansion, Mach 3-10, cruise to steep angles (all four regimes).
    At rest: regimes the same, p/p_inf, T/T_inf, M2 within TABLE_BOUND = 1e-10 relative
    (measured at most 8.1e-12). Moving (the piston correction (2.40)-(2.42) on the steady
    state): T, M2 the same way; p = p_s (1 + P(x2)), x2 = w/sqrt(T), differs by dp_s (1 + P)
    + p_s P'(x2) x2 dT/(2T), so within 2 TABLE_BOUND of max(p, p_s) (where 1 + P nearly
    vanishes, on the lee, p's relative error is amplified: 1.6e-10 measured at p = 1e-13 on
    the cruiser body); panel forces within that times p_inf A (the error is p's, not that of
    p - p_inf, which cancels near p_inf), force and moment within its sum (times the arm)."""
    data = _dataset(built, name)
    x, vel = _deformed(data, np.random.default_rng(13))
    tri, ref = data["triangles"], data["ref_point"]
    bound = pk._kernels().TABLE_BOUND
    worst = 0.0
    for mach, alpha, beta in TABLE_CONDITIONS:
        kw = dict(mach=mach, p_inf=3000.0, alpha=alpha, beta=beta, a_inf=300.0, ref_point=ref,
                  compiled=True)
        rest = pk.loads(x, tri, table=False, **kw)
        a, b = (pk.loads(x, tri, table=flag, vertex_velocity=vel, **kw) for flag in (False, True))
        rest_b = pk.loads(x, tri, table=True, **kw)
        np.testing.assert_array_equal(a.regime, b.regime)
        np.testing.assert_array_equal(rest.regime, rest_b.regime)
        for q in ("p_ratio", "T_ratio", "mach"):
            rel = _relative(getattr(rest, q), getattr(rest_b, q))
            assert rel <= bound, (name, mach, alpha, q, rel)
            worst = max(worst, rel)
        for q in ("T_ratio", "mach"):
            assert _relative(getattr(a, q), getattr(b, q)) <= bound, (name, mach, alpha, q)
        p_scale = 2.0 * bound * np.maximum(a.p_ratio, rest.p_ratio)
        np.testing.assert_array_less(np.abs(b.p_ratio - a.p_ratio), p_scale + 1e-300)
        load = p_scale * 3000.0 * a.geometry.areas
        np.testing.assert_array_less(np.abs(b.panel_forces - a.panel_forces).max(axis=1),
                                     load + 1e-300)
        np.testing.assert_allclose(b.force, a.force, rtol=0, atol=load.sum())
        arm = np.ptp(x, axis=0).max()
        np.testing.assert_allclose(b.moment, a.moment, rtol=0, atol=load.sum() * arm)
    print(f"{name}: {len(tri)} panels, worst relative steady table error {worst:.1e}")


def test_station_sums_equal_scipy_product_bit_for_bit():
    """The compiled edge conditions on given panel states: the sums in the sparse product's
    order, so the same bits as the numpy reference (random states, overlapping stations, a
    separated and a vacuum-limit panel)."""
    rng = np.random.default_rng(3)
    n = 500
    stations = [rng.choice(n, rng.integers(1, 60), replace=False) for _ in range(40)]
    p, t, m = rng.uniform(0.1, 50, n), rng.uniform(0.5, 9, n), rng.uniform(0.5, 20, n)
    regime = rng.integers(0, 4, n).astype(np.int8)
    m[7], regime[8] = np.inf, 3
    args = (pa.station_indicator(stations, n), rng.uniform(1e-3, 1, n), p, t, m, regime, 3000.0,
            220.0, 287.05, 1.4)
    a, b = (pk.station_conditions(*args, compiled=flag) for flag in (False, True))
    assert np.isfinite(a).all()
    np.testing.assert_array_equal(b, a)


_THREADS_SCRIPT = """
import hashlib, json, sys
import numpy as np, numba, os
sys.path[:0] = json.loads(sys.argv[1])
import tests.physics.test_panel_kernels as t
digests = {}
for path in sys.argv[2:]:
    data = dict(np.load(path))
    for n in (1, 2, 3):
        os.environ["HSV_NUMBA_THREADS"] = str(n)
        out = t._around_the_loads(data, True)
        digests.setdefault(path, []).append(hashlib.sha256(b"".join(
            np.ascontiguousarray(v).tobytes() for v in out.values())).hexdigest())
print(json.dumps({"digests": digests, "pool": numba.config.NUMBA_NUM_THREADS}))
"""


def test_compiled_results_independent_of_the_thread_count(built, tmp_path):
    """Loads, deformation, Phi^T F and stations of the IC3X body and fin on 1, 2 and 3 threads:
    the same bytes (numba's pool set to 3 threads in one subprocess, so that this holds on a
    machine of any size)."""
    paths = []
    for name in ("AeroIc3xBody", "AeroIc3xFin"):
        paths.append(tmp_path / f"{name}.npz")
        np.savez(paths[-1], **_dataset(built, name))
    env = {**os.environ, "NUMBA_NUM_THREADS": "3"}
    env.pop("HSV_NUMBA", None)
    run = subprocess.run([sys.executable, "-c", _THREADS_SCRIPT, json.dumps(sys.path),
                          *map(str, paths)], capture_output=True, text=True, env=env, check=True)
    out = json.loads(run.stdout.splitlines()[-1])
    assert out["pool"] == 3 and len(out["digests"]) == 2
    for path, digests in out["digests"].items():
        assert len(set(digests)) == 1, (path, digests)


def test_thread_limit_from_the_environment(monkeypatch):
    monkeypatch.delenv("HSV_NUMBA_THREADS", raising=False)
    assert pk.thread_limit() is None
    monkeypatch.setenv("HSV_NUMBA_THREADS", " 2 ")
    assert pk.thread_limit() == 2
    for bad in ("0", "-1", "two", "1.5"):
        monkeypatch.setenv("HSV_NUMBA_THREADS", bad)
        with pytest.raises(ValueError, match="HSV_NUMBA_THREADS = .* is not a positive integer"):
            pk.thread_limit()


def test_every_regime_is_covered(built):
    data = _dataset(built, "AeroIc3xVehicle")
    seen = set()
    for mach, alpha, beta in CONDITIONS:
        lo = pk.loads(data["vertices"], data["triangles"], mach=mach, p_inf=1.0, alpha=alpha,
                      beta=beta, compiled=True)
        seen |= set(np.unique(lo.regime).tolist())
    assert seen == {0, 1, 2, 3}


def test_disabled_by_environment_and_numpy_when_missing(monkeypatch):
    x = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    tri = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    kw = dict(mach=5.0, p_inf=1e3, alpha=0.1, beta=0.05)
    ref = pa.loads(x, tri, **kw)
    monkeypatch.setenv("HSV_NUMBA", "0")
    assert not pk.available()
    off = pk.loads(x, tri, **kw)
    np.testing.assert_array_equal(off.panel_forces, ref.panel_forces)  # the numpy path itself
    with pytest.raises(ImportError, match="numba"):
        pk.loads(x, tri, compiled=True, **kw)
    monkeypatch.delenv("HSV_NUMBA")
    assert pk.available()
    monkeypatch.setattr(pk, "_KERNELS", False)  # as when numba cannot be imported
    assert not pk.available()
    np.testing.assert_array_equal(pk.loads(x, tri, **kw).force, ref.force)


def test_kernel_loaded_from_the_per_user_cache_folder():
    """The FMU's unpacked folder changes at every instantiation; the kernel source that numba
    caches against lives at a fixed, content-addressed path."""
    module = pk._kernels()
    path = pk.Path(module.__file__)
    assert path.parent == pk._cache_folder()
    assert path.read_bytes() == pk.Path(pk.__file__).with_name(
        "panel_kernels_numba.py").read_bytes()
