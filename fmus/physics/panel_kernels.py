"""Panel loads through the compiled kernel when numba is there, else the numpy reference.

:func:`loads` has the signature and the result of :func:`.panel_aero.loads`. With numba
installed (the optional ``fast`` extra) and not disabled by the environment variable
``HSV_NUMBA=0``, the per-panel work runs as one compiled pass
(:mod:`.panel_kernels_numba`); otherwise :func:`.panel_aero.loads` runs, which stays the
reference. The compiled pass takes the steady panel state from a per-freestream table by
default (relative error on p, T, M2 below 1e-10 at Mach 2-12; ``HSV_AERO_TABLE=0`` or
``loads(..., table=False)``: the exact per-panel state, equal to the numpy path to round-off:
tests/physics/test_panel_kernels.py, test_panel_kernels_tables.py).
:func:`surface_motion` and :func:`resultants` dispatch the same way to the work around the
loads (control-surface and root motions, per-copy resultants, hinge moments), whose numpy
reference is :mod:`.panel_kernels_surfaces`.

Compile caching: numba caches compiled code on disk keyed by the source file's path, and an FMU
is unpacked to a new temporary folder at every instantiation, so the kernel source is copied to
a per-user folder of fixed, content-addressed name (``$HSV_KERNEL_CACHE``, else
``$XDG_CACHE_HOME/hsv_cosim/kernels``, else ``~/.cache/hsv_cosim/kernels``) and loaded from
there: the first evaluation on a machine compiles (a few seconds), every later one in any
process loads the cached machine code (a fraction of a second). Where that folder cannot be
written the bundled source is used as it is (numba's own user-wide cache then applies).

Threads: the compiled panel loads run on numba's threads, by default all cores (numba's
``NUMBA_NUM_THREADS``, read when numba is imported); ``HSV_NUMBA_THREADS=n``, read at every
call, runs them on at most n (on a machine that other processes load, 1 can be faster: a
parallel region waits for its sleeping threads to be scheduled). Results are the same bits for
any number of threads: each panel is computed alone, the force and moment sums run over chunks
fixed by the mesh, in a fixed order, and the passes around the loads (deformation, Phi^T F, the
stations' means, surfaces, resultants) are serial (tests/physics/test_panel_kernels.py). Where
numba has only its ``workqueue`` threading layer (no OpenMP or TBB), which a second host thread
must not enter while one is in it, the calls are serialised by a lock.
"""
from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import os
import sys
import threading
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import panel_aero as pa
from . import panel_kernels_surfaces as ps
from .gas_dynamics import _check_mach, _max_deflection_kernel, _nu_kernel, _nu_max_kernel
from .newtonian import modified_newtonian_cp_max

_KERNELS = None  # the loaded kernel module, False when unavailable (see _kernels)
_WORKQUEUE_LOCK = threading.Lock()  # see _launch


def _cache_folder() -> Path:
    base = os.environ.get("HSV_KERNEL_CACHE")
    if base:
        return Path(base)
    xdg = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(xdg) / "hsv_cosim" / "kernels"


def _stable_copy(bundled):
    """The kernel module loaded from its content-addressed copy in the cache folder, or
    ``bundled`` itself when the folder cannot be written."""
    source = Path(bundled.__file__).read_bytes()
    name = f"hsv_panel_kernels_{hashlib.sha256(source).hexdigest()[:16]}"
    if name in sys.modules:
        return sys.modules[name]
    try:
        folder = _cache_folder()
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{name}.py"
        if not path.is_file() or path.read_bytes() != source:
            tmp = folder / f"{name}.{os.getpid()}.tmp"
            tmp.write_bytes(source)
            os.replace(tmp, path)  # atomic: a concurrent process sees the old or the new file
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
        return module
    except OSError:
        sys.modules.pop(name, None)
        return bundled


def _kernels():
    """The compiled kernels' module, or None (numba missing or ``HSV_NUMBA=0``)."""
    global _KERNELS
    if os.environ.get("HSV_NUMBA", "1").strip() == "0":
        return None
    if _KERNELS is None:
        try:
            from . import panel_kernels_numba as bundled  # imports numba
        except ImportError:
            _KERNELS = False
        else:
            _KERNELS = _stable_copy(bundled)
            _start_threads_passive()
    return _KERNELS or None


def available() -> bool:
    """Whether :func:`loads` runs the compiled kernel by default."""
    return _kernels() is not None


def _select(compiled: bool | None):
    """The kernels' module for ``compiled`` (None: when available), or None for numpy."""
    kernels = _kernels() if compiled is None or compiled else None
    if compiled and kernels is None:
        raise ImportError("the compiled panel kernels need numba (pip install hsv-cosim[fast])"
                          " and HSV_NUMBA not 0")
    return kernels


def thread_limit() -> int | None:
    """``HSV_NUMBA_THREADS`` as a number of threads (None when unset or empty: numba's
    default); anything but a positive integer is a ValueError naming the variable."""
    text = os.environ.get("HSV_NUMBA_THREADS", "").strip()
    if not text:
        return None
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise ValueError(f"HSV_NUMBA_THREADS = {text!r} is not a positive integer (the number "
                         "of threads of the compiled aero kernels; unset: all cores)")
    return n


def _serialised():
    """The lock a call takes when numba's threading layer is ``workqueue`` (not re-entrant from
    a second thread) or not chosen yet (before the first parallel call), else nothing."""
    import numba
    try:
        layer = numba.threading_layer()
    except ValueError:  # no parallel call yet
        layer = "workqueue"
    return _WORKQUEUE_LOCK if layer == "workqueue" else contextlib.nullcontext()


def _start_threads_passive():
    """Start numba's threads now, with OpenMP's idle threads sleeping (``OMP_WAIT_POLICY=
    PASSIVE``) unless the host's environment sets a policy, and give the host its environment
    back as it was. GNU OpenMP (numba's ``omp`` threading layer) reads the variable once, when
    numba loads it, at the threads' start; its default spins idle threads, and on a loaded
    shared machine a spinning thread holds a core the other threads of the parallel region wait
    for: the body's evaluation measured 164 ms median instead of 24 at a load of 9 on 2 cores.
    What cannot be undone: the OpenMP runtime is one per process, so a host that uses GNU
    OpenMP itself afterwards, without setting a policy, gets the passive one too (child
    processes do not: the variable is gone again). Where numba's threads run already, or
    another layer (TBB, workqueue) is used, the policy changes nothing."""
    import numba
    host = os.environ.get("OMP_WAIT_POLICY")
    if host is None:
        os.environ["OMP_WAIT_POLICY"] = "PASSIVE"
    try:
        numba.get_num_threads()  # launches the threading layer (and loads libgomp)
    finally:
        if host is None:
            os.environ.pop("OMP_WAIT_POLICY", None)


def _launch(kernel, *args):
    """``kernel(*args)`` on at most ``HSV_NUMBA_THREADS`` threads (the caller's own setting
    restored after it)."""
    import numba
    n = thread_limit()
    with _serialised():
        if n is None:
            return kernel(*args)
        before = numba.get_num_threads()
        numba.set_num_threads(min(n, numba.config.NUMBA_NUM_THREADS))
        try:
            return kernel(*args)
        finally:
            numba.set_num_threads(before)


@lru_cache(maxsize=8)  # interface iterations and the copies repeat the freestream
def _upstream(mach: float, gamma: float) -> np.ndarray:
    m, g = np.float64(mach), np.float64(gamma)
    theta_max, beta_max = _max_deflection_kernel(m, g)
    nu1, nu_max = _nu_kernel(m, g), _nu_max_kernel(g)
    cp_max = modified_newtonian_cp_max(m, g)
    out = np.array([theta_max, beta_max, nu1, nu_max, nu1 - nu_max, cp_max], dtype=float)
    out.flags.writeable = False  # shared by the cache
    return out


@lru_cache(maxsize=4)
def _nu_table(gamma: float) -> np.ndarray:
    """The compiled kernels' start table of the inverse Prandtl-Meyer function, a function of
    gamma alone (``panel_kernels_numba.nu_table``, 0.4 ms to build; read-only)."""
    out = _kernels().nu_table(float(gamma))
    out.flags.writeable = False  # shared by the cache
    return out


def _read_only(*arrays):
    for a in arrays:
        a.flags.writeable = False  # shared by a cache (and one compiled signature)
    return arrays


_EXACT = _read_only(np.zeros(8), np.zeros(8))  # par[0] = 0: no table


@lru_cache(maxsize=8)  # the copies and the interface iterations repeat the freestream
def _steady_table(mach: float, gamma: float):
    """(table, params) of ``panel_kernels_numba.steady_table`` for this freestream (some
    0.1 ms to build: 768 exact panel states)."""
    k = _kernels()
    up = _upstream(mach, gamma)
    theta_max, x_max = up[0], np.sin(up[1]) ** 2
    if not theta_max > 0.0:
        return _EXACT
    weak = k.weak_table(mach, gamma, theta_max, x_max)
    inv_h = (k.WEAK_NODES - 1) / np.sqrt(theta_max)
    nu_inv_h = (k.NU_NODES - 1) / np.cbrt(up[3])
    return _read_only(*k.steady_table(mach, gamma, up, weak, inv_h, _nu_table(gamma),
                                      nu_inv_h))


def upstream_state(mach: float, gamma: float) -> np.ndarray:
    """What the per-panel solution needs of the freestream alone: theta_max, beta_max of the
    attached shock (2.13)-(2.17), nu(M1) (2.29), nu_max, theta_min (2.28) and the modified
    Newtonian Cp_max, from the numpy reference's own functions (kept for the last few
    freestreams: a function of its two arguments only; read-only)."""
    return _upstream(float(mach), float(gamma))


def tabled() -> bool:
    """Whether the compiled kernel takes the steady panel state from its per-call table
    (``HSV_AERO_TABLE``, default 1; 0: the exact per-panel solution, the reference)."""
    text = os.environ.get("HSV_AERO_TABLE", "1").strip()
    if text not in ("0", "1"):
        raise ValueError(f"HSV_AERO_TABLE = {text!r} is not 0 or 1 (the compiled aero kernels'"
                         " steady-state table: 1 on, 0 the exact per-panel solution)")
    return text == "1"


def loads(vertices: np.ndarray, triangles: np.ndarray, *, mach: float, p_inf: float,
          alpha: float, beta: float, method: int = pa.SHOCK_EXPANSION,
          vertex_velocity: np.ndarray | None = None, a_inf: float = 1.0,
          ref_point: np.ndarray = np.zeros(3), gamma: float = 1.4,
          compiled: bool | None = None, table: bool | None = None) -> pa.Loads:
    """:func:`.panel_aero.loads`, through the compiled kernel if ``compiled`` (default: when
    :func:`available`); ``compiled=True`` without numba raises ImportError. ``table``
    (default :func:`tabled`): the compiled kernel's steady panel state from its per-call
    table (``panel_kernels_numba.steady_table``: relative error on p, T, M2 below
    ``TABLE_BOUND`` = 1e-10 for 2 <= M <= 12 and 1.1 <= gamma <= 1.67, exact elsewhere)
    instead of per panel; the numpy path is always exact."""
    kernels = _select(compiled)
    if kernels is None:
        return pa.loads(vertices, triangles, mach=mach, p_inf=p_inf, alpha=alpha, beta=beta,
                        method=method, vertex_velocity=vertex_velocity, a_inf=a_inf,
                        ref_point=ref_point, gamma=gamma)
    if method not in pa.METHODS:
        raise ValueError(f"unknown aerodynamic method {method}; known: {pa.METHODS}")
    _check_mach(mach)
    n = len(triangles)
    x = np.ascontiguousarray(vertices, dtype=float)
    vel = np.zeros_like(x) if vertex_velocity is None else np.ascontiguousarray(
        vertex_velocity, dtype=float)
    out = (np.empty((n, 3)), np.empty((n, 3)), np.empty(n), np.empty(n), np.empty(n),
           np.empty(n), np.empty(n, dtype=np.int8), np.empty((n, 3)))
    centroids, normals, areas, p, T, M, regime, f = out
    force, moment = _launch(
        kernels.surface_loads, x, np.ascontiguousarray(triangles), vel,
        pa.wind_axes(alpha, beta)[0], 1.0 / a_inf, np.asarray(ref_point, dtype=float),
        int(method), float(mach), float(gamma), float(p_inf), upstream_state(mach, gamma),
        _nu_table(float(gamma)), *(_steady_table(float(mach), float(gamma)) if (
            tabled() if table is None else table) else _EXACT), centroids, normals, areas, p,
        T, M, regime, f)
    return pa.Loads(force, moment, f, p, T, M, regime, pa.PanelGeometry(centroids, normals, areas))


def _c(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=float)


def surface_motion(x, vel, sets: ps.SurfaceSets, hinge_p, hinge_a, delta, delta_dot,
                   root: ps.RootMotion | None, omega, ref, compiled: bool | None = None) -> None:
    """:func:`.panel_kernels_surfaces.surface_motion` (``x``, ``vel``: C-contiguous (N, V, 3),
    moved in place), compiled where :func:`loads` is."""
    kernels = _select(compiled)
    if kernels is None:
        return ps.surface_motion(x, vel, sets, hinge_p, hinge_a, delta, delta_dot, root, omega,
                                 ref)
    n_cp = x.shape[0]
    if root is None:
        root = ps.RootMotion(np.zeros((n_cp, 3, 3)), 1.0, np.zeros((n_cp, 3)),
                             np.zeros((n_cp, 6)), np.zeros((n_cp, 6)))
        has_root = False
    else:
        has_root = True
    kernels.surface_motion(x, vel, sets.vert_idx, sets.vert_ptr, _c(hinge_p), _c(hinge_a),
                           _c(delta), _c(delta_dot), has_root, _c(root.mount), float(root.det),
                           _c(root.point), _c(root.q), _c(root.q_dot), _c(omega), _c(ref))
    return None


def resultants(f, centroids, sets: ps.SurfaceSets, hinge_p, hinge_a, delta, root_point, ref,
               compiled: bool | None = None) -> ps.Resultants:
    """:func:`.panel_kernels_surfaces.resultants`, compiled where :func:`loads` is."""
    kernels = _select(compiled)
    if kernels is None:
        return ps.resultants(f, centroids, sets, hinge_p, hinge_a, delta, root_point, ref)
    n_cp, n_t = f.shape[:2]
    out = ps.Resultants(np.empty((n_cp, 3)), np.empty((n_cp, 3)), np.empty((n_cp, 3)),
                        np.empty((n_cp, len(sets.panels))), np.empty((n_cp, n_t, 3)))
    has_root = root_point is not None
    kernels.resultants(_c(f), _c(centroids), sets.panel_idx, sets.panel_ptr, _c(hinge_p),
                       _c(hinge_a), _c(delta), has_root,
                       _c(root_point) if has_root else np.zeros((n_cp, 3)), _c(ref), *out)
    return out


def modes_by_mode(modes_flat) -> np.ndarray:
    """``modes_flat`` (N, 3V, modes) as the compiled :func:`deformation` reads it, (N, modes, 3V)
    C-contiguous (one row per mode); a caller evaluating often keeps it."""
    return np.ascontiguousarray(np.swapaxes(modes_flat, 1, 2), dtype=float)


def deformation(x0, modes_flat, eta, eta_dot, compiled: bool | None = None, modes_t=None):
    """:func:`.panel_kernels_surfaces.deformation`, compiled where :func:`loads` is (from
    ``modes_t`` = :func:`modes_by_mode` of ``modes_flat`` if given, else made here)."""
    kernels = _select(compiled)
    if kernels is None:
        return ps.deformation(x0, modes_flat, eta, eta_dot)
    x, vel = np.empty(x0.shape), np.empty(x0.shape)
    kernels.deformation(_c(x0), modes_by_mode(modes_flat) if modes_t is None else modes_t,
                        _c(eta), _c(eta_dot), x, vel)
    return x, vel


def modal_forces(phi, f, compiled: bool | None = None) -> np.ndarray:
    """:func:`.panel_kernels_surfaces.modal_forces`, compiled where :func:`loads` is."""
    kernels = _select(compiled)
    if kernels is None:
        return ps.modal_forces(phi, f)
    out = np.empty(phi.shape[:2])
    kernels.modal_forces(_c(phi), _c(f), out)
    return out


def station_conditions(indicator, areas, p_ratio, T_ratio, mach, regime, p_inf: float,
                       T_inf: float, gas_constant: float, gamma: float = 1.4,
                       compiled: bool | None = None) -> np.ndarray:
    """:func:`.panel_aero.station_conditions`, compiled where :func:`loads` is."""
    kernels = _select(compiled)
    if kernels is None:
        return pa.station_conditions(indicator, areas, p_ratio, T_ratio, mach, regime, p_inf,
                                     T_inf, gas_constant, gamma)
    out = np.empty((indicator.shape[0], 4))
    kernels.station_conditions(indicator.indptr, indicator.indices, _c(indicator.data),
                               _c(areas), _c(p_ratio), _c(T_ratio), _c(mach),
                               np.ascontiguousarray(regime), float(p_inf), float(T_inf),
                               float(gas_constant), float(gamma), out)
    return out
