"""The FMUs do not depend on the machine's BLAS kernel (issue 9).

Another CPU makes OpenBLAS pick another kernel; eigensolvers and least squares then return other
last bits, other signs and, for repeated eigenvalues, other bases of the same subspace. This test
makes that happen on any machine, without touching the BLAS settings: every solver call of the
builders goes through :mod:`builders.structures.canonical`, whose raw solvers are wrapped here to

* perturb every input matrix by a relative 1e-15 in each entry (symmetrically), and
* scramble the outputs before the canonical rule sees them: each vector's sign flipped at random,
  each cluster of repeated values mixed by a random rotation (for an SVD, left and right together).

Every FMU of the catalog is then built again, and

* its model description (GUID included) must be byte-identical to the normal build's, and
* every array of its computed data within ``DATA_RTOL`` of the normal build's, relative to the
  array's largest magnitude (strings and integers exactly equal; JSON metadata compared value by
  value, numbers to ``DATA_RTOL`` relative or ``META_ATOL`` absolute, a list of numbers as an
  array at its largest magnitude, and an ``*_error`` to ``DATA_RTOL`` absolute, see below).

Tolerances. The FE eigenproblems here are stiff (largest over smallest eigenvalue ~1e7 and
more), so double precision fixes their eigenvalues and vectors to ~1e-16 x 1e7 = 1e-9 relative,
whatever the solver: the measured differences are at most 3e-9 of an array's scale here, and
6e-9 between builds under the real Sandybridge and Haswell kernels (StructCruiserElevon's basis
both times). ``DATA_RTOL = 1e-7`` leaves a margin of 16 and is far below anything physical (the
FMU tests compare physics at 1e-6 or looser).
Two exceptions, both round-off by construction: the thermal membrane-load coefficients of the
body beam (``*_fm``) are zero for bending and torsion modes up to round-off (1e-12 of ``*_fb``,
with which they sum into the same generalised thermal force), so they are compared at the scale
of ``*_fb``; and the metadata's error metrics include round-off-sized relative errors (1e-16)
that are compared to ``META_ATOL = 1e-12`` absolute. Two more in the surrogates' metadata of
the fin on its shaft (StructIc3xFinShaft), where the plate's part of the mode that turns the fin
on its shaft is a small difference of the FE data, fixed to 3e-7 of itself: its output scale,
1.3 in a list of 1.3 to 930, is compared at the list's scale (4e-10 of it apart), and the
errors ``*_error`` (relative to the output scales, or in the units of the scaled sample matrix,
whose entries are at most 1), which the data fix to their own tolerance, are compared to
``DATA_RTOL`` absolute (reference_error 4e-11 apart, truncation_error 9.0e-9 against 3.8e-9: the
singular values it sums are round-off).
"""
from __future__ import annotations

import io
import json
import zipfile

import numpy as np
import pytest

from hsv_cosim.builders import catalog, packaging, struct_datasets
from hsv_cosim.builders.structures import canonical

DATA_RTOL = 1e-7
GUARD = 100.0   # no eigenvalue gap of a build within this factor of the cluster threshold
META_ATOL = 1e-12
SCALE_WITH = {"_fm": "_fb"}   # round-off arrays compared at the scale of their partner
JITTER = 1e-15
_PHI = 0.6180339887498949


def _jitter_factor(i, j):
    """1 + JITTER * r(i, j), r in [-1, 1), symmetric in (i, j), deterministic."""
    i, j = np.asarray(i, float), np.asarray(j, float)
    r = 2.0 * np.mod(_PHI * (i + j + 1.0) + 0.5 * _PHI * i * j, 1.0) - 1.0
    return 1.0 + JITTER * r


def jittered(A):
    """``A`` (dense or sparse) with every entry perturbed by a relative JITTER, symmetrically."""
    if A is None:
        return None
    if hasattr(A, "tocoo"):
        C = A.tocoo(copy=True)
        C.data = C.data * _jitter_factor(C.row, C.col)
        return C.tocsc()
    A = np.asarray(A, float)
    i, j = np.indices(A.shape)
    return A * _jitter_factor(i, j)


class Scrambler:
    """Random signs and in-cluster rotations, as another eigensolver or kernel may return."""

    def __init__(self, seed=12345):
        self.rng = np.random.default_rng(seed)
        self.calls = 0
        self.near_threshold: list[float] = []   # eigenvalue gaps within 100x of CLUSTER_RTOL

    def _watch(self, lam):
        g = canonical.relative_gaps(np.sort(lam))
        rt = canonical.CLUSTER_RTOL
        self.near_threshold += g[(g > rt / GUARD) & (g < rt * GUARD)].tolist()

    def mix(self, values, n):
        G = np.zeros((n, n))
        for c in canonical.clusters(values):
            k = c.stop - c.start
            Q, _ = np.linalg.qr(self.rng.standard_normal((k, k)))
            G[c, c] = Q * self.rng.choice([-1.0, 1.0], size=k)
        self.calls += 1
        return G

    def eigsh(self, A, k, M=None, **kw):
        lam, V = _RAW["eigsh"](jittered(A), k=k, M=jittered(M), **kw)
        order = np.argsort(lam)
        lam, V = lam[order], V[:, order]
        self._watch(lam)
        return lam, V @ self.mix(lam, len(lam))

    def eigh(self, A, B=None):
        lam, V = _RAW["eigh"](jittered(A), jittered(B))
        self._watch(lam)
        return lam, V @ self.mix(lam, len(lam))

    def svd(self, S, full_matrices=False):
        U, s, Vt = _RAW["svd"](jittered(S), full_matrices=full_matrices)
        G = self.mix(s, len(s))
        return U @ G, s, G.T @ Vt


_RAW = {"eigsh": canonical._raw_eigsh, "eigh": canonical._raw_eigh, "svd": canonical._raw_svd}


@pytest.fixture(scope="module")
def scrambled_build(tmp_path_factory):
    out = tmp_path_factory.mktemp("fmus_scrambled")
    scr = Scrambler()
    specs = [s for s in catalog.SPECS.values() if s.make_resources is not None]
    struct_datasets.clear_caches()         # or the bases of the normal build are reused
    try:
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(canonical, "_raw_eigsh", scr.eigsh)
            mp.setattr(canonical, "_raw_eigh", scr.eigh)
            mp.setattr(canonical, "_raw_svd", scr.svd)
            paths = packaging.build_all(specs, out)
    finally:
        struct_datasets.clear_caches()     # nothing scrambled stays behind for other tests
    assert scr.calls > 0, "no solver call went through builders.structures.canonical"
    return {p.stem: p for p in paths}, scr


def _data_arrays(fmu):
    with zipfile.ZipFile(fmu) as z:
        out = {}
        for name in z.namelist():
            if name.startswith(packaging.DATA_PREFIX) and name.endswith(".npz"):
                with np.load(io.BytesIO(z.read(name)), allow_pickle=False) as d:
                    out.update({f"{name}:{k}": d[k] for k in d.files})
        return out


def _md(fmu):
    with zipfile.ZipFile(fmu) as z:
        return z.read("modelDescription.xml")


def _assert_meta_close(a, b, where):
    if isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            _assert_meta_close(a[k], b[k], f"{where}/{k}")
    elif where.endswith("_error") and isinstance(a, float):   # relative already: see above
        assert abs(a - b) <= DATA_RTOL, f"{where}: {a} != {b}"
    elif isinstance(a, list) and a and all(isinstance(x, float) for x in a + b):
        assert len(a) == len(b), where        # a list of numbers is an array: at its own scale
        err = float(np.max(np.abs(np.subtract(a, b))))
        assert err <= DATA_RTOL * float(np.max(np.abs(a))) + META_ATOL, f"{where}: {a} != {b}"
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_meta_close(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= DATA_RTOL * max(abs(a), abs(b)) + META_ATOL, f"{where}: {a} != {b}"
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


DATA_FMUS = sorted(n for n, s in catalog.SPECS.items() if s.make_resources is not None)


@pytest.mark.slow
@pytest.mark.parametrize("name", DATA_FMUS)
def test_scrambled_solvers_give_the_same_fmu(built, scrambled_build, name):
    scrambled, scr = scrambled_build
    calls = scr.calls
    assert _md(scrambled[name]) == _md(built[name]), \
        f"{name}: model description (or GUID) depends on the solvers' last bits and signs"
    ref, new = _data_arrays(built[name]), _data_arrays(scrambled[name])
    assert ref.keys() == new.keys()
    worst = 0.0
    for key, a in ref.items():
        b = new[key]
        if a.dtype.kind == "U" and a.ndim == 0 and str(a).startswith("{"):
            _assert_meta_close(json.loads(str(a)), json.loads(str(b)), f"{name} {key}")
            continue
        assert a.shape == b.shape and a.dtype == b.dtype, key
        if np.issubdtype(a.dtype, np.floating) and a.size:
            scale = float(np.max(np.abs(a)))
            for suffix, partner in SCALE_WITH.items():
                if key.endswith(suffix):
                    scale = max(scale, float(np.max(np.abs(ref[key[:-len(suffix)] + partner]))))
            err = float(np.max(np.abs(b - a))) / scale if scale > 0 else float(np.max(np.abs(b)))
            worst = max(worst, err)
            assert err <= DATA_RTOL, f"{name} {key}: relative difference {err:.2e} > {DATA_RTOL}"
        else:
            np.testing.assert_array_equal(a, b, err_msg=f"{name} {key}")
    print(f"\n{name}: {len(ref)} arrays, worst relative difference {worst:.2e} "
          f"({calls} scrambled solver calls in the build)")


@pytest.mark.slow
def test_no_eigenvalue_gap_near_the_cluster_threshold(scrambled_build):
    """Repeated eigenvalues are told from distinct ones by a relative gap of CLUSTER_RTOL. A gap
    within a factor GUARD of it could fall on either side on another machine, and the vectors
    would then differ by a rotation of order one: no build may have one (repeated pairs split
    by round-off up to 3e-9 here, distinct modes 1e-3 apart or more)."""
    _, scr = scrambled_build
    assert not scr.near_threshold, (
        f"eigenvalue gaps {scr.near_threshold} lie within {GUARD}x of the cluster threshold "
        f"{canonical.CLUSTER_RTOL}: the canonical basis is not robust there")


def test_canonical_basis_is_independent_of_sign_and_subspace_basis():
    """The rule itself: a random orthonormal basis with a doubly and a triply repeated value,
    turned by any block-orthogonal G, comes out the same (to round-off)."""
    rng = np.random.default_rng(1)
    V, _ = np.linalg.qr(rng.standard_normal((40, 7)))
    lam = np.array([1.0, 2.0, 2.0, 3.0, 5.0, 5.0, 5.0])
    ref, lam_ref, _ = canonical.canonical_basis(V, lam)
    for seed in range(5):
        G = Scrambler(seed).mix(lam, 7)
        perm = np.random.default_rng(seed).permutation(7)
        out, lam_out, _ = canonical.canonical_basis((V @ G)[:, perm], lam[perm])
        np.testing.assert_allclose(out, ref, atol=1e-13)
        np.testing.assert_array_equal(lam_out, lam_ref)
    # the antisymmetric shape whose two extremes are equal: its sign no longer hangs on round-off
    x = np.linspace(0.0, 1.0, 41)
    v = np.sin(2 * np.pi * x)[:, None]
    a = canonical.canonical_basis(v * (1 + 1e-15 * rng.standard_normal(v.shape)))[0]
    b = canonical.canonical_basis(-v)[0]
    np.testing.assert_allclose(a, b, atol=1e-14)


def test_svd_product_unchanged_and_canonical():
    rng = np.random.default_rng(2)
    S = rng.standard_normal((30, 6)) @ np.diag([5, 3, 3, 1, 1e-3, 0]) @ rng.standard_normal((6, 6))
    U, s, Vt = canonical.svd(S)
    np.testing.assert_allclose((U * s) @ Vt, S, atol=1e-12)
    U2, s2, Vt2 = canonical.svd(-S)          # the same singular triplets up to signs
    np.testing.assert_allclose(s2, s, rtol=1e-12)
    np.testing.assert_allclose((U2 * s2) @ Vt2, -S, atol=1e-12)
    np.testing.assert_allclose(U2[:, :4], U[:, :4], atol=1e-10)   # left vectors: canonical
