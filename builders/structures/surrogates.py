"""Surrogates of the generalised thermoelastic stiffness k(c) and thermal load f(c) over the thermal
mode coordinates c (seed 2.8, 3.1, 3.2.1-3.2.3, 6.2.7, 6.3.1; DESIGN section 6).

Training data: Latin-hypercube samples (``scipy.stats.qmc.LatinHypercube`` with a fixed seed) of
c in the thermal basis' box, each evaluated by the FE model
(:class:`.thermoelastic.GeneralisedThermoelastic`), and an independent held-out LHS set (another
seed) for the test errors - the seed's procedure of Figures 2.10 and 6.33.

Outputs y = [upper triangle of k (row-major), f] (n(n+1)/2 + n values, the layout of
:mod:`fmus.physics.surrogate_eval`, which evaluates every exported model in numpy).

Surrogates
----------
(a) **SVD regression** (seed 3.1, 3.2.3). The sample matrix S (outputs x samples, (3.1), (3.12))
    is first centred and scaled row by row (y - mean)/scale, with the per-output scale of the
    error measure below (a choice: the seed's S is raw, which lets the largest entries, the k_ii,
    dominate the singular values and makes the truncation blind to the off-diagonal entries and
    the load). ``S = U Sigma V^T`` (3.5); the r leading right-singular vectors are regressed on
    the complete polynomial of degree d of the box-scaled c, ``d^T R_svd = V_r`` (3.6-3.7, least
    squares), and ``y~ = U_r Sigma_r R_svd^T d~`` (3.8), premultiplied into one matrix. The model
    states its training error exactly: ``||S - S~||_F^2 = sum_{i>r} sigma_i^2 (truncation)
    + ||Sigma_r (V_r^T - R_svd^T d)||_F^2 (regression)`` (the two parts are orthogonal because
    U_r is orthogonal to the discarded left vectors), and its r retained singular values only
    (the discarded ones can be the FE data's round-off: on the IC3X fin's shaft 9e-9 and 4e-9 of
    sigma_1 under two solver stacks). With every singular vector kept the model *is* the
    least-squares polynomial (b): truncation is its only difference.
(b) **Least-squares polynomial** (seed 3.2.1, (3.9)-(3.11)) of degree d in c, per output.
(c) **Kriging** with SMT's KRG (the DACE-style model the seed used through Matlab's dacefit):
    trends constant/linear/quadratic and correlations pow_exp (power 1.9), abs_exp, squar_exp,
    matern32, matern52 and squar_sin_exp (SMT 2.x's set for KRG; 3 x 6 = 18 combinations, the
    seed's count, though the seed's six DACE correlations were exp, expg, gauss, lin, spherical
    and spline). By default one KRG per output block (the 15 k entries share hyper-parameters,
    the n load entries have their own), since k and f vary on different scales over c. The
    trained model is exported (standardisation, theta, training points, beta, gamma) and
    evaluated by :class:`fmus.physics.surrogate_eval.KrigingSurrogate` without SMT.
    Hyper-parameters by Cobyla: SMT 2.15's default TNC silently keeps theta0 for a KRG with
    several outputs (checked: such a model is rejected). squar_sin_exp fits come out
    ill-conditioned here (their predictor's rounding is ~1e-3 of the outputs, so neither SMT nor
    anything else reproduces them); :func:`best_by` skips ill-conditioned models.
(d) **Hybrid** (not in the seed): the material part k_E(c), f(c) is evaluated exactly
    (:meth:`.thermoelastic.GeneralisedThermoelastic.material_part`, O(elements x n^2) numpy),
    and only the geometric stiffness k_sigma(c) - smooth, a few per cent of k - goes to (a)-(c).
    The piecewise-linear E(T) table makes k(c) kinked at its breakpoints (1273 K, 1773 K), which
    limits every smooth surrogate of the total k to ~1 % at 50 samples - as large as the
    geometric-stiffness effect itself on this carbon-carbon fin; the hybrid reaches ~1e-4.

Errors
------
Per-output scale: ``sqrt(k_ii k_jj)`` at the reference state (= omega_i omega_j) for the
stiffness entries and, for every load entry, the largest load-vector norm ``max ||f||_2`` over the
training set (single entries of f change sign inside the box). Reported on the held-out set:
RMS and maximum of |y~ - y| / scale over every output and sample ("rms_rel", "max_rel"), the same for the k block
and the f block separately, the largest relative error of the reduced-model frequencies
(eigenvalues of k~ against those of k), and the seed's NRMSE (6.7) (RMS over the range of each
output, worst output, among the outputs whose range exceeds ``RANGE_RTOL`` of their scale).
"""
from __future__ import annotations

from dataclasses import dataclass, field
import math
import time
import warnings

import numpy as np
from scipy.stats import qmc

from hsv_cosim.fmus.physics import surrogate_eval as se

from . import canonical

#: an output whose range over the held-out set is below this fraction of its scale is constant
#: to round-off and has no range-normalised error (6.7): the samples come from stiff
#: eigenproblems fixed to ~1e-9 relative (tests/builders_structures/test_reproducibility.py); on
#: the IC3X fin's shaft four off-diagonal k entries, zero by the modes' symmetry, range over
#: 1e-9 to 4e-8 of their scale and moved by 60 % between solver stacks, the NRMSE with them by
#: 7 %. The smallest range of a varying output there is 4e-3 of its scale: 1e-6 is a margin of
#: 25 above the round-off and 4000 below that.
RANGE_RTOL = 1e-6

KRIGING_TRENDS = ("constant", "linear", "quadratic")
KRIGING_CORRELATIONS = ("pow_exp", "abs_exp", "squar_exp", "matern32", "matern52",
                        "squar_sin_exp")


# ----------------------------------------------------------------------------------------------
# Samples
# ----------------------------------------------------------------------------------------------
def lhs(lower, upper, n, seed):
    """n Latin-hypercube points in the box [lower, upper] (scipy.stats.qmc, fixed seed)."""
    lower = np.asarray(lower, float)
    upper = np.asarray(upper, float)
    try:
        sampler = qmc.LatinHypercube(d=len(lower), rng=seed)
    except TypeError:                                  # scipy < 1.15
        sampler = qmc.LatinHypercube(d=len(lower), seed=seed)
    return qmc.scale(sampler.random(n), lower, upper)


@dataclass
class SampleSet:
    C: np.ndarray                # (s, r) thermal coordinates
    Y: np.ndarray                # (s, m) outputs [upper(k), f]
    lower: np.ndarray
    upper: np.ndarray
    n_modes: int
    names: list = field(default_factory=list)
    seed: int | None = None
    seconds: float = 0.0         # wall time of the FE evaluations
    Y_geo: np.ndarray | None = None   # (s, m) geometric-stiffness part [upper(k_sigma), 0]

    def geometric(self):
        """The same samples with the geometric-stiffness part as outputs."""
        return SampleSet(self.C, self.Y_geo, self.lower, self.upper, self.n_modes, self.names,
                         self.seed, self.seconds)


def make_samples(gen, n, seed, lower=None, upper=None):
    """FE samples of ``gen`` (:class:`.thermoelastic.GeneralisedThermoelastic`) at n LHS points
    (total outputs and their geometric-stiffness part)."""
    lower = gen.basis.lower if lower is None else np.asarray(lower, float)
    upper = gen.basis.upper if upper is None else np.asarray(upper, float)
    C = lhs(lower, upper, n, seed)
    t0 = time.perf_counter()
    Y, Yg = [], []
    zero = np.zeros(gen.n)
    for c in C:
        kE, ks, f = gen.parts(c)
        Y.append(se.pack(kE + ks, f))
        Yg.append(se.pack(ks, zero))
    return SampleSet(C, np.array(Y), lower, upper, gen.n, gen.output_names(), seed,
                     time.perf_counter() - t0, np.array(Yg))


def _check_poly(n_samples, nx, degree):
    p = se.n_monomials(nx, degree)
    if p > n_samples:
        raise ValueError(f"a degree-{degree} polynomial in {nx} variables has {p} terms, more "
                         f"than the {n_samples} samples")
    return p


# ----------------------------------------------------------------------------------------------
# (a) SVD regression, (b) least squares
# ----------------------------------------------------------------------------------------------
def fit_svd(train: SampleSet, degree=2, n_basis=None, energy_tol=1e-12, scale=None):
    """SVD-regression surrogate (see the module docstring).

    Keeps ``n_basis`` singular vectors, or (default) the fewest whose discarded relative energy
    sum_{i>r} sigma_i^2 / sum sigma_i^2 is at most ``energy_tol``. ``scale``: per-output scale
    (default: max |y - mean| over the training set). The returned model's ``meta`` holds the
    r retained singular values, r, and the stated training error (Frobenius norm of the scaled
    training residual) split into ``truncation_error`` and ``regression_error``.
    """
    C, Y = train.C, train.Y
    s, m = Y.shape
    _check_poly(s, C.shape[1], degree)
    mean = Y.mean(axis=0)
    if scale is None:
        scale = np.max(np.abs(Y - mean), axis=0)
        scale[scale == 0.0] = 1.0
    scale = np.asarray(scale, float)
    S = ((Y - mean) / scale).T                                  # (m, s), seed (3.1)/(3.12)
    U, sig, Vt = canonical.svd(S)
    energy = np.cumsum(sig[::-1] ** 2)[::-1]                   # energy[i] = sum_{j>=i} sigma_j^2
    total = energy[0] if energy[0] > 0 else 1.0
    if n_basis is None:
        r = next((i for i in range(1, len(sig) + 1)
                  if (energy[i] if i < len(sig) else 0.0) <= energy_tol * total), len(sig))
    else:
        r = int(min(n_basis, len(sig)))
    d = se.poly_features(se.box_scale(C, train.lower, train.upper), degree)   # (s, p) = d^T
    V = Vt[:r].T                                               # (s, r)
    R, *_ = np.linalg.lstsq(d, V, rcond=None)                  # (3.6)-(3.7)
    W = (U[:, :r] * sig[:r]) @ R.T                             # U Sigma R^T (3.8)
    trunc = math.sqrt(energy[r]) if r < len(sig) else 0.0
    reg = float(np.linalg.norm(sig[:r, None] * (V - d @ R).T))
    meta = {"method": "svd_regression", "n_basis": r, "singular_values": sig[:r].tolist(),
            "truncation_error": trunc, "regression_error": reg,
            "training_error_fro": math.hypot(trunc, reg),
            "training_error_note": "Frobenius norm of (Y - Y~)/scale over the training samples",
            "n_train": s}
    return se.PolynomialSurrogate(W, degree, mean, scale, train.lower, train.upper,
                                  train.n_modes, meta, n_outputs=m)


def fit_least_squares(train: SampleSet, degree=2):
    """Least-squares complete polynomial of ``degree`` in c for every output (seed 3.2.1)."""
    C, Y = train.C, train.Y
    _check_poly(len(Y), C.shape[1], degree)
    d = se.poly_features(se.box_scale(C, train.lower, train.upper), degree)
    Wt, *_ = np.linalg.lstsq(d, Y, rcond=None)                 # (p, m): (3.11)
    m = Y.shape[1]
    return se.PolynomialSurrogate(Wt.T, degree, np.zeros(m), np.ones(m), train.lower,
                                  train.upper, train.n_modes,
                                  {"method": "least_squares", "n_train": len(Y)}, n_outputs=m)


# ----------------------------------------------------------------------------------------------
# (c) kriging with SMT
# ----------------------------------------------------------------------------------------------
def output_blocks(n_modes):
    """Default kriging groups: the stiffness entries and the load entries."""
    nk = n_modes * (n_modes + 1) // 2
    return [np.arange(nk), np.arange(nk, nk + n_modes)]


def _export_krg(sm, outputs, poly, corr):
    theta = np.asarray(sm.corr.theta, float).ravel().copy()
    if not np.array_equal(theta, np.asarray(sm.optimal_theta, float).ravel()):
        raise RuntimeError("SMT's kernel theta differs from optimal_theta; export would not "
                           "reproduce its predictions")
    return se.KrigingGroup(
        outputs=np.asarray(outputs, int), poly=poly, corr=corr, power=float(sm._pow_exp_power),
        theta=theta, X_offset=np.asarray(sm.X_offset, float).copy(),
        X_scale=np.asarray(sm.X_scale, float).copy(), X_train=np.asarray(sm.X_norma, float).copy(),
        y_mean=np.atleast_1d(np.asarray(sm.y_mean, float)).copy(),
        y_std=np.atleast_1d(np.asarray(sm.y_std, float)).copy(),
        beta=np.asarray(sm.optimal_par["beta"], float).copy(),
        gamma=np.asarray(sm.optimal_par["gamma"], float).copy())


def fit_kriging(train: SampleSet, poly="linear", corr="squar_exp", groups=None, n_start=10,
                seed=41, hyper_opt="Cobyla", **options):
    """Train SMT KRG model(s) and export them. Returns (KrigingSurrogate, [SMT models], groups).

    ``groups``: list of output-index arrays, one KRG (shared hyper-parameters) each (default
    :func:`output_blocks`; ``'each'``: one KRG per output, SMT's intended use, n(n+1)/2 + n
    trainings, 7-10 times slower and no more accurate here). Outputs constant over the training
    set get no KRG (their value is stored). ``hyper_opt``: 'Cobyla' by default because SMT's
    default TNC silently keeps theta0 when a KRG has several outputs (SMT 2.15: its likelihood
    gradient fails and the start point is retained); a model whose theta did not move from
    theta0 is rejected. ``options`` go to ``smt.surrogate_models.KRG``.
    """
    from smt.surrogate_models import KRG                       # training-time dependency only
    m = train.Y.shape[1]
    if groups is None:
        groups = output_blocks(train.n_modes)
    elif isinstance(groups, str) and groups == "each":
        groups = [np.array([i]) for i in range(m)]
    varying = np.ptp(train.Y, axis=0) > 0.0
    groups = [np.asarray(g, int)[varying[np.asarray(g, int)]] for g in groups]
    groups = [g for g in groups if len(g)]
    constant = train.Y.mean(axis=0)
    exported, smts = [], []
    for idx in groups:
        sm = KRG(poly=poly, corr=corr, n_start=n_start, seed=seed, print_global=False,
                 hyper_opt=hyper_opt, **options)
        with warnings.catch_warnings():
            # SMT warns that KRG "is not intended" for several outputs; a group shares its
            # hyper-parameters on purpose (as DACE's dacefit does). groups='each' avoids it.
            warnings.simplefilter("ignore")
            sm.set_training_values(train.C, train.Y[:, idx])
            sm.train()
        theta0 = np.broadcast_to(np.asarray(sm.options["theta0"], float),
                                 np.shape(sm.optimal_theta))
        if np.array_equal(np.asarray(sm.optimal_theta, float), theta0):
            raise RuntimeError(f"SMT KRG ({poly}/{corr}, hyper_opt={hyper_opt}) kept theta0: "
                               "the hyper-parameter optimisation did not run")
        exported.append(_export_krg(sm, idx, poly, corr))
        smts.append(sm)
    meta = {"method": "kriging", "library": "smt", "smt_version": _smt_version(),
            "poly": poly, "corr": corr, "n_train": len(train.Y)}
    return (se.KrigingSurrogate(exported, train.lower, train.upper, train.n_modes, meta,
                                constant, n_outputs=m), smts, groups)


def fit_hybrid(train: SampleSet, material, method="svd", **kwargs):
    """Exact material part (``material``: :meth:`.thermoelastic.GeneralisedThermoelastic.
    material_part`) plus a surrogate of the geometric-stiffness samples ``train.Y_geo`` by
    ``method`` 'svd', 'ls' or 'kriging' (``kwargs`` to its fit function)."""
    geo = train.geometric()
    if method == "svd":
        g = fit_svd(geo, **kwargs)
    elif method == "ls":
        g = fit_least_squares(geo, **kwargs)
    elif method == "kriging":
        g = fit_kriging(geo, **kwargs)[0]
    else:
        raise ValueError(f"unknown method {method!r}")
    return se.HybridSurrogate(material, g, {"method": f"hybrid/{method}"})


def smt_predict(smts, groups, C, n_outputs):
    """Predictions of the SMT models themselves (for checking the export)."""
    C = np.atleast_2d(C)
    Y = np.empty((len(C), n_outputs))
    for sm, idx in zip(smts, groups):
        Y[:, np.asarray(idx, int)] = sm.predict_values(C)
    return Y


def _smt_version():
    try:
        import smt
        return getattr(smt, "__version__", "unknown")
    except ImportError:                                        # pragma: no cover
        return None


# ----------------------------------------------------------------------------------------------
# Errors and cost
# ----------------------------------------------------------------------------------------------
def errors(model, test: SampleSet, scale):
    """Held-out errors of ``model`` (see the module docstring); for kriging also ``roundoff``,
    the largest rounding-error scale of its predictor relative to the output scale (above ~1e-8
    the model is ill-conditioned and not reproducible by any implementation)."""
    Yp = model.predict(test.C)
    Y = test.Y
    n = test.n_modes
    nk = n * (n + 1) // 2
    E = np.abs(Yp - Y) / scale
    k_true, _ = se.unpack(Y, n)
    k_pred, _ = se.unpack(Yp, n)
    w_true = np.sqrt(np.abs(np.linalg.eigvalsh(k_true)))
    w_pred = np.sqrt(np.abs(np.linalg.eigvalsh(0.5 * (k_pred + np.swapaxes(k_pred, 1, 2)))))
    # (6.7) over the outputs that vary: a range within RANGE_RTOL of the scale is round-off (an
    # entry zero by symmetry), and its error over it round-off over round-off
    rng = Y.max(axis=0) - Y.min(axis=0)
    varies = rng > RANGE_RTOL * np.broadcast_to(scale, rng.shape)
    nrmse = np.sqrt(np.mean((Yp - Y)[:, varies] ** 2, axis=0)) / rng[varies]
    extra = {}
    if hasattr(model, "roundoff"):
        extra["roundoff"] = float(np.max(model.roundoff(test.C) / scale))
    return {
        **extra,
        "rms_rel": float(np.sqrt(np.mean(E ** 2))), "max_rel": float(E.max()),
        "k_rms_rel": float(np.sqrt(np.mean(E[:, :nk] ** 2))), "k_max_rel": float(E[:, :nk].max()),
        "f_rms_rel": float(np.sqrt(np.mean(E[:, nk:] ** 2))), "f_max_rel": float(E[:, nk:].max()),
        "freq_max_rel": float(np.max(np.abs(w_pred / w_true - 1.0))),
        "nrmse_max": float(nrmse.max()) if nrmse.size else 0.0,
    }


def validate(model, test: SampleSet, scale):
    """Held-out errors of ``model``, also written into ``model.meta`` (and so exported):
    ``test_errors`` (the dict of :func:`errors`), ``stated_error`` (= its max_rel, the largest
    error relative to the output scale over the held-out set), ``output_scale`` and ``n_test``."""
    e = errors(model, test, scale)
    model.meta.update(test_errors=e, stated_error=e["max_rel"], n_test=len(test.Y),
                      output_scale=np.asarray(scale, float).tolist())
    return e


def eval_cost(model, c, repeats=5, number=None):
    """Seconds per single-point evaluation ``model.predict(c)`` (best of ``repeats``)."""
    c = np.asarray(c, float)
    model.predict(c)
    if number is None:
        t0 = time.perf_counter()
        model.predict(c)
        number = max(1, int(0.02 / max(time.perf_counter() - t0, 1e-7)))
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(number):
            model.predict(c)
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def kriging_study(train, test, scale, trends=KRIGING_TRENDS, correlations=KRIGING_CORRELATIONS,
                  n_start=10, groups=None, error_fn=None):
    """Every trend x correlation combination: (rows, {(poly, corr): KrigingSurrogate}).
    ``groups`` go to :func:`fit_kriging`; ``error_fn(model, test, scale)`` gives each row's
    errors (default :func:`errors`, the thermoelastic layout's)."""
    error_fn = errors if error_fn is None else error_fn
    rows, models = [], {}
    for poly in trends:
        for corr in correlations:
            t0 = time.perf_counter()
            try:
                m = fit_kriging(train, poly, corr, groups=groups, n_start=n_start)[0]
            except Exception as exc:                           # report, do not stop the study
                rows.append({"poly": poly, "corr": corr, "error": repr(exc)})
                continue
            row = {"poly": poly, "corr": corr, "train_s": time.perf_counter() - t0}
            row.update(error_fn(m, test, scale))
            rows.append(row)
            models[(poly, corr)] = m
    return rows, models


def best_by(rows, key="max_rel", max_roundoff=1e-8):
    """The row with the smallest ``key`` among the well-conditioned ones."""
    ok = [r for r in rows if key in r and r.get("roundoff", 0.0) <= max_roundoff]
    return min(ok, key=lambda r: r[key]) if ok else None


# ----------------------------------------------------------------------------------------------
# The whole comparison (python -m builders.structures.surrogates)
# ----------------------------------------------------------------------------------------------
def _row(name, model, test, scale, c_eval, note=""):
    return {"surrogate": name, **errors(model, test, scale),
            "eval_us": 1e6 * eval_cost(model, c_eval), "note": note}


def _print_kriging(rows, out):
    out(f"{'trend':10s} {'corr':14s} {'rms_rel':>9s} {'max_rel':>9s} {'k_max':>9s} "
        f"{'f_max':>9s} {'freq_max':>9s} {'roundoff':>9s} {'train s':>8s}")
    for r in rows:
        if "error" in r:
            out(f"{r['poly']:10s} {r['corr']:14s} failed: {r['error']}")
            continue
        out(f"{r['poly']:10s} {r['corr']:14s} {r['rms_rel']:9.2e} {r['max_rel']:9.2e} "
            f"{r['k_max_rel']:9.2e} {r['f_max_rel']:9.2e} {r['freq_max_rel']:9.2e} "
            f"{r.get('roundoff', 0.0):9.1e} {r['train_s']:8.2f}")


def study(n_train=50, n_test=100, n_chord=12, n_span=6, n_modes=5, seed_train=1, seed_test=2,
          n_start=10, kriging_all=True, out=print):
    """Train every surrogate on the fin and print the comparison tables. Returns a dict."""
    from . import thermoelastic as th
    fin = th.fin_thermoelastic(n_chord=n_chord, n_span=n_span, n_modes=n_modes)
    train = make_samples(fin.gen, n_train, seed_train)
    test = make_samples(fin.gen, n_test, seed_test)
    scale = fin.gen.output_scale(train.Y)
    mat = fin.gen.material_part()
    out(f"fin {n_chord}x{n_span}, {n_modes} modes {np.round(fin.modes.freq_hz, 1)} Hz; "
        f"{n_train} training / {n_test} test LHS samples "
        f"({1e3 * train.seconds / n_train:.2f} ms per FE sample)")
    ks_size = np.max(np.abs(test.Y_geo) / scale)
    out(f"geometric-stiffness part on the test set: max |k_sigma| / scale = {ks_size:.2e}")
    c_mid = 0.5 * (train.lower + train.upper)
    rows, models = [], {}
    degs = [d for d in (1, 2, 3, 4) if se.n_monomials(len(c_mid), d) <= n_train]
    for deg in degs:
        m = fit_svd(train, deg, scale=scale)
        rows.append(_row(f"svd deg {deg}", m, test, scale, c_mid, f"r={m.meta['n_basis']}"))
        models[rows[-1]["surrogate"]] = m
        m = fit_svd(train, deg, n_basis=n_modes, scale=scale)
        rows.append(_row(f"svd deg {deg} r={n_modes}", m, test, scale, c_mid,
                         f"stated train err {m.meta['training_error_fro']:.2e}"))
        models[rows[-1]["surrogate"]] = m
        m = fit_least_squares(train, deg)
        rows.append(_row(f"ls deg {deg}", m, test, scale, c_mid))
        models[rows[-1]["surrogate"]] = m
    combos = (KRIGING_TRENDS, KRIGING_CORRELATIONS) if kriging_all else \
        (("quadratic",), ("matern52",))
    krows, kmodels = kriging_study(train, test, scale, *combos, n_start=n_start)
    out("\nkriging of k and f (one KRG for the k block, one for the f block):")
    _print_kriging(krows, out)
    kb = best_by(krows)
    if kb is not None:
        km = kmodels[(kb["poly"], kb["corr"])]
        rows.append(_row(f"kriging {kb['poly']}/{kb['corr']}", km, test, scale, c_mid,
                         f"best of {len(kmodels)}"))
        models[rows[-1]["surrogate"]] = km
    # hybrids: exact material part + surrogate of the geometric stiffness
    rows.append(_row("material part only (no K_sigma)", mat, test, scale, c_mid, "exact k_E, f"))
    for deg in degs:
        m = fit_hybrid(train, mat, "svd", degree=deg, scale=scale)
        rows.append(_row(f"hybrid: exact + svd deg {deg}", m, test, scale, c_mid,
                         f"r={m.geometric.meta['n_basis']}"))
        models[rows[-1]["surrogate"]] = m
    geo_test = test.geometric()
    hk_rows = []
    for poly in combos[0]:
        for corr in combos[1]:
            t0 = time.perf_counter()
            try:
                m = fit_hybrid(train, mat, "kriging", poly=poly, corr=corr, n_start=n_start)
            except Exception as exc:
                hk_rows.append({"poly": poly, "corr": corr, "error": repr(exc)})
                continue
            r = {"poly": poly, "corr": corr, "train_s": time.perf_counter() - t0,
                 **errors(m, test, scale)}
            hk_rows.append(r)
            models[("hybrid", poly, corr)] = m
    out("\nhybrid: exact material part + kriging of K_sigma only (errors of the total k, f):")
    _print_kriging(hk_rows, out)
    hb = best_by(hk_rows)
    if hb is not None:
        m = models[("hybrid", hb["poly"], hb["corr"])]
        rows.append(_row(f"hybrid: exact + kriging {hb['poly']}/{hb['corr']}", m, test, scale,
                         c_mid, f"best of {len(hk_rows)}"))
        models[rows[-1]["surrogate"]] = m
    del geo_test
    out("\nsurrogate comparison (held-out set; errors relative to the output scale):")
    out(f"{'surrogate':40s} {'rms_rel':>9s} {'max_rel':>9s} {'k_max':>9s} {'f_max':>9s} "
        f"{'freq_max':>9s} {'eval us':>8s}")
    for r in rows:
        out(f"{r['surrogate']:40s} {r['rms_rel']:9.2e} {r['max_rel']:9.2e} {r['k_max_rel']:9.2e} "
            f"{r['f_max_rel']:9.2e} {r['freq_max_rel']:9.2e} {r['eval_us']:8.1f} {r['note']}")
    return {"fin": fin, "train": train, "test": test, "scale": scale, "rows": rows,
            "kriging_rows": krows, "hybrid_kriging_rows": hk_rows, "models": models}


if __name__ == "__main__":                                      # pragma: no cover
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-train", type=int, default=50)
    ap.add_argument("--n-test", type=int, default=100)
    ap.add_argument("--n-start", type=int, default=10)
    a = ap.parse_args()
    study(a.n_train, a.n_test, n_start=a.n_start)
