"""Numpy-only evaluators of the thermoelastic stiffness surrogates (DESIGN section 6: trained
offline, by :mod:`builders.structures.surrogates` with SMT for kriging, and exported as plain
coefficients; nothing here needs SMT or scipy).

A surrogate maps the thermal mode coordinates c (r,) to the output vector

    y = [k_11, k_12, ..., k_1n, k_22, ..., k_nn, f_1, ..., f_n]

(the row-major upper triangle of the generalised stiffness k(c) = Phi^T K*(c) Phi, then the
generalised thermal load f(c) = Phi^T F_H(c)); :meth:`Surrogate.stiffness` unpacks it into the
symmetric k and f. (Another output layout may be named by ``n_outputs``: the thermal ROM's
property models, :mod:`.thermal_rom`, use the same models for [upper(C_r), upper(K_r), g_r].)
Three kinds, one file format (``.npz`` of arrays plus a JSON ``meta`` entry):

* ``'polynomial'`` - the SVD-regression surrogate (seed 3.1, 3.2.3) and the least-squares
  polynomial (seed 3.2.1) both reduce to ``y = mean + scale * (W p(z))`` with p(z) the complete
  polynomial of degree d in the box-scaled coordinates ``z = 2 (c - lower)/(upper - lower) - 1``
  (monomials in the order of :func:`monomial_terms`) and W premultiplied (for the SVD model
  W = U_r Sigma_r R_svd^T, seed (3.8): one matrix-vector product per evaluation).
* ``'kriging'`` - SMT's KRG (ordinary/universal kriging with a constant, linear or quadratic
  trend and a pow_exp, abs_exp, squar_exp, matern32, matern52 or squar_sin_exp correlation), one
  or several groups of outputs each with its own hyper-parameters. For a group, with SMT's
  standardisation ``x = (c - X_offset)/X_scale``::

      y = y_mean + y_std * (F(x) beta + r(x) gamma),
      r_j(x) = R(theta, |x - X_j|),  X_j the standardised training points,

  F the trend basis in SMT's order ([1], [1, x], [1, x, x_k x_l (l >= k)]), beta the generalised
  least-squares trend coefficients and gamma = R^-1 (Y - F beta) the weights, as SMT stores them
  after training (``optimal_par['beta']``, ``optimal_par['gamma']``).

* ``'material'`` - :class:`MaterialPart`, no surrogate: the exact k_E(c) and f(c) of the FE
  model from per-element modal projections and the E(T), alpha(T) tables.
* ``'composite'`` - :class:`CompositeSurrogate`: the sum of several models, e.g. one exact
  material part per material of a beam (the free main body).
* ``'hybrid'`` - :class:`HybridSurrogate`: the exact material part plus any of the above trained
  on the geometric (thermal-stress) stiffness alone; about 40 times more accurate on the IC3X fin
  than a surrogate of the total k, whose error is dominated by the kinks that the
  piecewise-linear E(T) table puts into k(c).

Every model stores its training box; :func:`box_check` (and :meth:`Surrogate.check`) says whether
a c is inside and how far outside it is, so that an FMU can flag and log an extrapolation.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations_with_replacement
import json
import math

import numpy as np

FORMAT_VERSION = 1


# ----------------------------------------------------------------------------------------------
# Helpers shared with the trainer
# ----------------------------------------------------------------------------------------------
def monomial_terms(nx, degree):
    """Tuples of variable indices of the complete polynomial of ``degree`` in ``nx`` variables:
    (), (0,), (1,), ..., (0, 0), (0, 1), ... (a monomial is the product of the listed
    variables). Count: C(nx + degree, degree)."""
    terms = [()]
    for d in range(1, int(degree) + 1):
        terms += list(combinations_with_replacement(range(nx), d))
    return terms


def n_monomials(nx, degree):
    return math.comb(nx + degree, degree)


@lru_cache(maxsize=64)
def _feature_plan(nx, degree):
    """(p, max(degree, 1)) indices: row q lists the variables of term q of
    :func:`monomial_terms`, padded with ``nx`` (the column of ones that :func:`poly_features`
    appends). Computed once per (nx, degree): an FMU evaluates the features every fixed-point
    iteration, and one gather and one product replace a Python loop over the terms."""
    terms = monomial_terms(nx, degree)
    plan = np.full((len(terms), max(int(degree), 1)), nx, dtype=np.intp)
    for q, t in enumerate(terms):
        plan[q, :len(t)] = t
    return plan


def poly_features(z, degree):
    """(m, p) complete-polynomial features of the rows of z (m, nx)."""
    z = np.atleast_2d(np.asarray(z, float))
    m, nx = z.shape
    ones = np.empty((m, nx + 1))
    ones[:, :nx] = z
    ones[:, nx] = 1.0
    # each monomial multiplied left to right, ((z_i z_j) z_k) 1 1: the same products in the
    # same order as building a term from its first d-1 variables (bit-identical features)
    return ones[:, _feature_plan(nx, int(degree))].prod(axis=2)


def box_scale(c, lower, upper):
    """z = 2 (c - lower)/(upper - lower) - 1 (the box maps to [-1, 1]^r)."""
    return 2.0 * (np.asarray(c, float) - lower) / (upper - lower) - 1.0


def upper_indices(n):
    return np.triu_indices(n)


def thermoelastic_outputs(n):
    """The number of outputs of the thermoelastic layout [upper(k), f] for n modes."""
    return n * (n + 1) // 2 + n


def n_modes_of(n_outputs):
    """n from n_outputs = n (n + 1)/2 + n."""
    n = int(round((-3.0 + math.sqrt(9.0 + 8.0 * n_outputs)) / 2.0))
    if n * (n + 1) // 2 + n != n_outputs:
        raise ValueError(f"{n_outputs} outputs are not n(n+1)/2 + n for any n")
    return n


def unpack(y, n):
    """(k (..., n, n) symmetric, f (..., n)) from outputs y (..., n(n+1)/2 + n)."""
    y = np.asarray(y, float)
    iu = upper_indices(n)
    nk = len(iu[0])
    if y.shape[-1] != nk + n:
        raise ValueError(f"expected {nk + n} outputs for n = {n}, got {y.shape[-1]}")
    k = np.zeros(y.shape[:-1] + (n, n))
    k[..., iu[0], iu[1]] = y[..., :nk]
    k[..., iu[1], iu[0]] = y[..., :nk]
    return k, y[..., nk:]


def pack(k, f):
    k = np.asarray(k, float)
    n = k.shape[-1]
    iu = upper_indices(n)
    return np.concatenate([k[..., iu[0], iu[1]], np.asarray(f, float)], axis=-1)


@dataclass(frozen=True)
class BoxCheck:
    """Whether c lies in the training box [lower, upper] (with ``tol`` in box-width units).

    ``distance``: Euclidean distance from c to the box, in the units of c (0 inside);
    ``scaled_distance``: the largest excess over any coordinate divided by that coordinate's box
    width (0 inside; 1 means one box width outside); ``worst``: index of that coordinate (-1
    inside).
    """

    inside: bool
    distance: float
    scaled_distance: float
    worst: int

    def message(self, names=None):
        if self.inside:
            return "inside the training box"
        nm = names[self.worst] if names is not None else f"c[{self.worst}]"
        return (f"outside the training box: {nm} is {self.scaled_distance:.3g} box widths out "
                f"(distance {self.distance:.4g})")


def box_check(c, lower, upper, tol=0.0):
    c = np.asarray(c, float)
    lower = np.asarray(lower, float)
    upper = np.asarray(upper, float)
    if c.shape != lower.shape:
        raise ValueError(f"c has shape {c.shape}, the box {lower.shape}")
    if not np.all(np.isfinite(c)):
        return BoxCheck(False, math.inf, math.inf, int(np.flatnonzero(~np.isfinite(c))[0]))
    excess = np.maximum(lower - c, 0.0) + np.maximum(c - upper, 0.0)
    scaled = excess / (upper - lower)
    worst = int(np.argmax(scaled))
    inside = bool(scaled[worst] <= tol)
    return BoxCheck(inside, float(np.linalg.norm(excess)), float(scaled[worst]),
                    -1 if scaled[worst] == 0.0 else worst)


# ----------------------------------------------------------------------------------------------
# Kriging kernels and trends (SMT's definitions)
# ----------------------------------------------------------------------------------------------
def _trend(x, poly):
    m = x.shape[0]
    if poly == "constant":
        return np.ones((m, 1))
    if poly == "linear":
        return np.hstack([np.ones((m, 1)), x])
    if poly == "quadratic":
        cols = [np.ones((m, 1)), x]
        for k in range(x.shape[1]):
            cols.append(x[:, k, None] * x[:, k:])
        return np.hstack(cols)
    raise ValueError(f"unknown kriging trend {poly!r}")


def _correlation(dx, corr, theta, power):
    """r (m, nt) from componentwise differences dx (m, nt, nx) of standardised inputs."""
    nx = dx.shape[-1]
    a = np.abs(dx)
    if corr in ("pow_exp", "abs_exp", "squar_exp"):
        return np.exp(-np.einsum("mtk,k->mt", a ** power, theta))
    if corr == "matern52":
        ll = a * theta
        return np.prod(1.0 + math.sqrt(5.0) * ll + (5.0 / 3.0) * ll ** 2, axis=-1) * \
            np.exp(-math.sqrt(5.0) * ll.sum(axis=-1))
    if corr == "matern32":
        ll = a * theta
        return np.prod(1.0 + math.sqrt(3.0) * ll, axis=-1) * \
            np.exp(-math.sqrt(3.0) * ll.sum(axis=-1))
    if corr == "squar_sin_exp":
        return np.exp(-np.einsum("mtk,k->mt", np.sin(a * theta[nx:]) ** 2, theta[:nx]))
    raise ValueError(f"unknown kriging correlation {corr!r}")


# ----------------------------------------------------------------------------------------------
# Surrogates
# ----------------------------------------------------------------------------------------------
class Surrogate:
    """Base: training box, output layout, unpacking, box check."""

    kind = "base"

    def __init__(self, lower, upper, n_modes, meta=None, n_outputs=None):
        self.lower = np.asarray(lower, float)
        self.upper = np.asarray(upper, float)
        self.n_modes = int(n_modes)
        self.meta = dict(meta or {})
        self.n_inputs = len(self.lower)
        # the thermoelastic layout [upper(k), f] unless another is named (the thermal ROM's
        # property models: [upper(C_r), upper(K_r), g_r], fmus.physics.thermal_rom)
        self._layout = thermoelastic_outputs(self.n_modes)
        self.n_outputs = self._layout if n_outputs is None else int(n_outputs)

    def _inputs(self, c):
        c = np.asarray(c, float)
        single = c.ndim == 1
        c = np.atleast_2d(c)
        if c.shape[1] != self.n_inputs:
            raise ValueError(f"expected {self.n_inputs} thermal coordinates, got {c.shape[1]}")
        return c, single

    def predict(self, c):
        """Outputs y (n_outputs,) for c (r,), or (m, n_outputs) for c (m, r)."""
        c, single = self._inputs(c)
        y = self._predict(c)
        return y[0] if single else y

    def stiffness(self, c):
        """(k (n, n), f (n,)) at c (r,)."""
        return unpack(self.predict(c), self.n_modes)

    def check(self, c, tol=0.0):
        return box_check(c, self.lower, self.upper, tol)

    def _predict(self, c):
        raise NotImplementedError

    # --- persistence --------------------------------------------------------------------
    def arrays(self):
        return {"lower": self.lower, "upper": self.upper}

    def meta_dict(self):
        out = dict(self.meta, kind=self.kind, n_modes=self.n_modes, version=FORMAT_VERSION)
        if self.n_outputs != self._layout:   # written only when it is not the default layout
            out["n_outputs"] = self.n_outputs
        return out

    def save(self, path):
        arr = dict(self.arrays())
        arr["meta"] = np.array(json.dumps(self.meta_dict()))
        np.savez(path, **arr)


class PolynomialSurrogate(Surrogate):
    """y = mean + scale * (W p(z)) (SVD regression and least squares, see the module doc)."""

    kind = "polynomial"

    def __init__(self, W, degree, mean, scale, lower, upper, n_modes, meta=None,
                 n_outputs=None):
        super().__init__(lower, upper, n_modes, meta, n_outputs)
        self.W = np.asarray(W, float)
        self.degree = int(degree)
        self.mean = np.asarray(mean, float)
        self.scale = np.asarray(scale, float)
        if self.W.shape != (self.n_outputs, n_monomials(self.n_inputs, self.degree)):
            raise ValueError(f"W has shape {self.W.shape}")

    def _predict(self, c):
        P = poly_features(box_scale(c, self.lower, self.upper), self.degree)
        return self.mean + self.scale * (P @ self.W.T)

    def arrays(self):
        return dict(super().arrays(), W=self.W, mean=self.mean, scale=self.scale)

    def meta_dict(self):
        return dict(super().meta_dict(), degree=self.degree)


@dataclass
class KrigingGroup:
    """One SMT KRG model over the outputs ``outputs`` (indices into y)."""

    outputs: np.ndarray
    poly: str
    corr: str
    power: float
    theta: np.ndarray
    X_offset: np.ndarray
    X_scale: np.ndarray
    X_train: np.ndarray        # standardised training points (nt, nx)
    y_mean: np.ndarray
    y_std: np.ndarray
    beta: np.ndarray           # (p, ny)
    gamma: np.ndarray          # (nt, ny)

    def predict(self, c):
        x = (c - self.X_offset) / self.X_scale
        dx = x[:, None, :] - self.X_train[None, :, :]
        r = _correlation(dx, self.corr, self.theta, self.power)
        return self.y_mean + self.y_std * (_trend(x, self.poly) @ self.beta + r @ self.gamma)

    def roundoff(self, c):
        """(m, ny) scale of the rounding error of :meth:`predict` (and of SMT's own predictor):
        eps * y_std * (|F| |beta| + |r| |gamma|). Large weights gamma (an ill-conditioned
        correlation matrix, very long correlation lengths) make it large, and then no two
        implementations - nor SMT's batch and single-point calls - agree better than this."""
        x = (c - self.X_offset) / self.X_scale
        r = _correlation(x[:, None, :] - self.X_train[None, :, :], self.corr, self.theta,
                         self.power)
        F = _trend(x, self.poly)
        return np.finfo(float).eps * self.y_std * (np.abs(F) @ np.abs(self.beta)
                                                     + np.abs(r) @ np.abs(self.gamma))


class KrigingSurrogate(Surrogate):
    """Exported SMT KRG model(s); see the module docstring for the formula. Outputs that no group
    covers (constant in the training set, e.g. the zero load of a geometric-stiffness part) take
    the values ``constant``."""

    kind = "kriging"
    _FIELDS = ("outputs", "theta", "X_offset", "X_scale", "X_train", "y_mean", "y_std", "beta",
               "gamma")

    def __init__(self, groups, lower, upper, n_modes, meta=None, constant=None,
                 n_outputs=None):
        super().__init__(lower, upper, n_modes, meta, n_outputs)
        self.groups = list(groups)
        cover = np.concatenate([g.outputs for g in self.groups]) if self.groups else []
        if len(set(np.asarray(cover).tolist())) != len(cover) or \
                not set(np.asarray(cover).tolist()) <= set(range(self.n_outputs)):
            raise ValueError("kriging groups must cover distinct, valid outputs")
        self.constant = (np.zeros(self.n_outputs) if constant is None
                         else np.asarray(constant, float))

    def _predict(self, c):
        y = np.broadcast_to(self.constant, (c.shape[0], self.n_outputs)).copy()
        for g in self.groups:
            y[:, g.outputs] = g.predict(c)
        return y

    def roundoff(self, c):
        """Rounding-error scale of the prediction at c (see :meth:`KrigingGroup.roundoff`)."""
        c, single = self._inputs(c)
        e = np.zeros((c.shape[0], self.n_outputs))
        for g in self.groups:
            e[:, g.outputs] = g.roundoff(c)
        return e[0] if single else e

    def arrays(self):
        a = dict(super().arrays(), constant=self.constant)
        for i, g in enumerate(self.groups):
            for f in self._FIELDS:
                a[f"g{i}_{f}"] = np.asarray(getattr(g, f))
        return a

    def meta_dict(self):
        return dict(super().meta_dict(),
                    groups=[{"poly": g.poly, "corr": g.corr, "power": g.power}
                            for g in self.groups])


class MaterialPart(Surrogate):
    """The exact material part of the reduced model: k_E(c) and f(c) with no surrogate.

    ``k_E(c) = sum_e E(T_e)/E(T_ref) g_e`` and ``f(c) = sum_e E(T_e)/E(T_ref) (eps_th(T_e) fm_e +
    kappa_e fb_e)``, ``kappa_e = -alpha_t(T_e) dT_e / t_e``, with ``T_e = T_ref + Psi_e c`` and
    ``dT_e = Psi'_e c`` (element means of the thermal modes), E and the secant alpha linearly
    interpolated in their tables (held constant outside, as in ``builders.structures.materials``)
    and ``alpha_t`` the central difference (h = 0.01 K) of eps_th. ``g_e`` (ne, n(n+1)/2) are the
    reference element stiffnesses projected on the modes (upper triangles), ``fm_e``, ``fb_e``
    (ne, n) the projected unit membrane and thermal-moment loads. It reproduces the FE model's
    k_E and f to round-off (the thermal stresses enter only the geometric stiffness, which a
    :class:`HybridSurrogate` adds from a surrogate). Cost: O(n_elements x n^2) per evaluation.
    """

    kind = "material"
    _FIELDS = ("E_table", "alpha_table", "psi_mid", "psi_diff", "t_e", "g", "fm", "fb")

    def __init__(self, T_ref, E_table, alpha_table, psi_mid, psi_diff, t_e, g, fm, fb, lower,
                 upper, n_modes, meta=None):
        super().__init__(lower, upper, n_modes, meta)
        self.T_ref = float(T_ref)
        self.E_table = np.asarray(E_table, float)
        self.alpha_table = np.asarray(alpha_table, float)
        self.psi_mid = np.asarray(psi_mid, float)
        self.psi_diff = np.asarray(psi_diff, float)
        self.t_e = np.asarray(t_e, float)
        self.g = np.asarray(g, float)
        self.fm = np.asarray(fm, float)
        self.fb = np.asarray(fb, float)
        self.E_ref = float(np.interp(self.T_ref, *self.E_table.T))

    def _strain(self, T):
        return np.interp(T, *self.alpha_table.T) * (T - self.T_ref)

    def _predict(self, c):
        T = self.T_ref + c @ self.psi_mid.T                   # (m, ne)
        dT = c @ self.psi_diff.T
        s = np.interp(T, *self.E_table.T) / self.E_ref
        h = 1e-2
        at = (self._strain(T + h) - self._strain(T - h)) / (2.0 * h)
        yk = s @ self.g
        yf = (s * self._strain(T)) @ self.fm + (s * (-at * dT / self.t_e)) @ self.fb
        return np.hstack([yk, yf])

    def arrays(self):
        return dict(super().arrays(), **{f: getattr(self, f) for f in self._FIELDS})

    def meta_dict(self):
        return dict(super().meta_dict(), T_ref=self.T_ref)


class HybridSurrogate(Surrogate):
    """Exact material part plus a surrogate of the geometric (thermal-stress) stiffness only:
    ``y(c) = material(c) + geometric(c)``. The piecewise-linear E(T) table puts kinks into k(c)
    that no smooth surrogate follows; the thermal-stress part is smooth and small, so the
    surrogate's error is confined to it."""

    kind = "hybrid"

    def __init__(self, material: MaterialPart, geometric: Surrogate, meta=None):
        super().__init__(material.lower, material.upper, material.n_modes, meta)
        if geometric.n_modes != material.n_modes or geometric.n_inputs != material.n_inputs:
            raise ValueError("material and geometric parts do not match")
        self.material = material
        self.geometric = geometric

    def _predict(self, c):
        return self.material._predict(c) + self.geometric._predict(c)

    def arrays(self):
        a = super().arrays()
        a.update({f"mat_{k}": v for k, v in self.material.arrays().items()})
        a.update({f"geo_{k}": v for k, v in self.geometric.arrays().items()})
        return a

    def meta_dict(self):
        return dict(super().meta_dict(), material=self.material.meta_dict(),
                    geometric=self.geometric.meta_dict())


class CompositeSurrogate(Surrogate):
    """The sum of several models over the same coordinates and basis, ``y(c) = sum_i y_i(c)``:
    for a structure of several materials, one :class:`MaterialPart` per material (each with its
    own E(T), alpha(T) tables over its own elements)."""

    kind = "composite"

    def __init__(self, parts, meta=None):
        parts = list(parts)
        if not parts:
            raise ValueError("a composite needs at least one part")
        p0 = parts[0]
        super().__init__(p0.lower, p0.upper, p0.n_modes, meta)
        for p in parts[1:]:
            if (p.n_modes, p.n_inputs) != (p0.n_modes, p0.n_inputs):
                raise ValueError("the parts of a composite do not match")
        self.parts = parts

    def _predict(self, c):
        return sum(p._predict(c) for p in self.parts)

    def arrays(self):
        a = super().arrays()
        for i, p in enumerate(self.parts):
            a.update({f"p{i}_{k}": v for k, v in p.arrays().items()})
        return a

    def meta_dict(self):
        return dict(super().meta_dict(), parts=[p.meta_dict() for p in self.parts])


def load(path):
    """A surrogate from a file written by :meth:`Surrogate.save`."""
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        a = {k: z[k] for k in z.files if k != "meta"}
    return from_arrays(meta, a)


def from_arrays(meta, a):
    kind = meta.get("kind")
    if meta.get("version") != FORMAT_VERSION:
        raise ValueError(f"surrogate format version {meta.get('version')} != {FORMAT_VERSION}")
    rest = {k: v for k, v in meta.items()
            if k not in ("kind", "n_modes", "version", "degree", "groups", "T_ref", "material",
                         "geometric", "parts", "n_outputs")}
    n_outputs = meta.get("n_outputs")
    if kind == "polynomial":
        return PolynomialSurrogate(a["W"], meta["degree"], a["mean"], a["scale"], a["lower"],
                                   a["upper"], meta["n_modes"], rest, n_outputs)
    if kind == "kriging":
        groups = []
        for i, gm in enumerate(meta["groups"]):
            f = {name: a[f"g{i}_{name}"] for name in KrigingSurrogate._FIELDS}
            f["outputs"] = f["outputs"].astype(int)
            groups.append(KrigingGroup(poly=gm["poly"], corr=gm["corr"], power=float(gm["power"]),
                                       **f))
        return KrigingSurrogate(groups, a["lower"], a["upper"], meta["n_modes"], rest,
                                a["constant"], n_outputs)
    if kind == "material":
        return MaterialPart(meta["T_ref"], *(a[f] for f in MaterialPart._FIELDS), a["lower"],
                            a["upper"], meta["n_modes"], rest)
    def sub(prefix):
        return {k[len(prefix):]: v for k, v in a.items() if k.startswith(prefix)}
    if kind == "hybrid":
        return HybridSurrogate(from_arrays(meta["material"], sub("mat_")),
                               from_arrays(meta["geometric"], sub("geo_")), rest)
    if kind == "composite":
        return CompositeSurrogate([from_arrays(m, sub(f"p{i}_"))
                                   for i, m in enumerate(meta["parts"])], rest)
    raise ValueError(f"unknown surrogate kind {kind!r}")
