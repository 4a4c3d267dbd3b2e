"""Thermoelastic stiffness of a plate structure and its projection on a fixed modal basis (seed 2.8,
2.7.3 (2.100-2.105), 6.2.7; issue 5 item 3).

For a temperature state the full-order stiffness is

    K*(T) = K_E(T) + K_sigma(N(T)),

* ``K_E(T)``: the elastic stiffness with the material degraded by temperature. The sections of the
  plate are those of one isotropic material at ``T_ref`` (:func:`.plate.isotropic_section`), so
  A and D are proportional to E; each element's reference stiffness (membrane and bending) is
  multiplied by ``E(T_e) / E(T_ref)``, T_e the mean of the element's nodal mid-surface
  temperatures. Poisson's ratio and the density do not depend on T (seed 6.2.7: constant mass).
* ``N(T)``: the membrane stress resultants (N/m) of the thermal problem. The in-plane problem
  ``K_m(T) u = f_th`` is solved with the free thermal strain ``eps_th = alpha(T_e)(T_e - T_ref)``
  (secant alpha of :mod:`.materials`) in every CST element, on the in-plane support of the root
  (below), and ``N_e = A_e(T) (B_m u_e - eps_th [1, 1, 0])``.
* ``K_sigma``: the geometric (stress) stiffness of the bending DOFs,
  ``K_sigma_e = int G^T [[Nxx, Nxy], [Nxy, Nyy]] G dA`` with G the gradient of the transverse
  displacement. The DKT has no interior w, so G is that of the Zienkiewicz (BCIZ) reduced cubic
  already used for the plate's consistent mass (same nodal DOFs); integrated exactly (quadratic
  gradients, constant N) by a 9-point rule. Checked against the buckling load of a simply
  supported square plate (k = 4) in the tests.
* the thermal load ``F_H(T)`` (the seed's heat-induced force of (2.101)): the membrane part
  ``sum_e A_e B_m^T eps_th`` and, for a through-thickness temperature difference ``dT`` (top
  minus bottom, linear through the thickness), the thermal-moment part
  ``int B_b^T D(x) kappa_th dA`` with ``kappa_th = -alpha_t(T_e) dT_e / t_e [1, 1, 0]`` (curvature
  convention of :func:`.plate.dkt_curvature_B`; the hot side becomes convex) and ``alpha_t`` the
  tangent expansion coefficient d(eps_th)/dT at the mid-surface temperature. A flat plate's
  bending modes have no in-plane components, so only the through-thickness part reaches the
  generalised load ``Phi^T F_H``; the mid-surface temperature enters it through E(T) and alpha_t.
  E is taken at the mid-surface temperature over the whole thickness.

Root constraint of the in-plane (thermal-stress) problem
--------------------------------------------------------
The bending DOFs (and the in-plane DOFs, for the vibration problem) are clamped on the root band
as in :func:`.plate.ic3x_fin`. For the thermal stresses two in-plane supports are offered:

* ``'determinate'`` (default): u, v at the band node nearest the shaft axis and v at the band node
  farthest from it (3 constraints, statically determinate). The fin grows freely in its plane
  relative to the fitting (a pinned shaft mount), so a uniform temperature, or any compatible
  (linear) thermal strain field, gives no thermal stress; stresses come from the non-linear part
  of the temperature distribution (self-equilibrated). This is the state the seed's issue test
  "uniform heating lowers the frequencies as E(T) says" assumes.
* ``'band'``: u and v fixed on every band node: a fitting that does not let the root grow (upper
  bound of the root's thermal stress); uniform heating then compresses the root region.

Reduced quantities (seed 2.102-2.104)
-------------------------------------
With the mass-normalised modes ``Phi`` (n columns) of the reference state (T = T_ref, no stress),
held fixed, ``k(c) = Phi^T K*(T(c)) Phi`` (n x n, symmetric, = diag(omega_ref^2) at c = 0) and
``f(c) = Phi^T F_H(T(c))``. :class:`GeneralisedThermoelastic` evaluates both from precomputed
per-element projections (the only full-order solve per state is the in-plane problem, a few
hundred DOFs), and also by the direct sparse route, ``Phi^T K* Phi``, for checking.

Thermal states (seed 2.120, 6.2.7)
----------------------------------
``T(x) = T_ref + Psi c`` with thermal mode coordinates c. Until the thermal ROM delivers POD modes
of the fin, :func:`synthetic_fin_basis` gives documented smooth shapes over the planform (see
there). A :class:`ThermalBasis` holds, per coordinate, a mid-surface shape and a
through-thickness-difference shape, so that POD modes of either kind drop in unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import materials, modes as modes_mod, plate as plate_mod

_MEM = np.array([0, 1, 5, 6, 10, 11])                 # element-local u, v of the 15 DOFs
_BEN = np.array([2, 3, 4, 7, 8, 9, 12, 13, 14])       # element-local w, rx, ry
_ONE = np.array([1.0, 1.0, 0.0])                      # isotropic thermal strain / curvature


# ----------------------------------------------------------------------------------------------
# Thermal bases
# ----------------------------------------------------------------------------------------------
@dataclass
class ThermalBasis:
    """Thermal modes: ``T_mid = T_ref + mid @ c``, ``dT = diff @ c`` (top minus bottom surface).

    ``mid``, ``diff``: (n_nodes, r) kelvin per unit coordinate; ``lower``/``upper``: (r,) the
    sampling box of c (the training range of the surrogates).
    """

    names: tuple
    mid: np.ndarray
    diff: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    T_ref: float = materials.T_REF
    descriptions: dict = field(default_factory=dict)

    def __post_init__(self):
        self.mid = np.asarray(self.mid, float)
        self.diff = np.asarray(self.diff, float)
        self.lower = np.asarray(self.lower, float)
        self.upper = np.asarray(self.upper, float)
        r = len(self.names)
        if self.mid.shape[1] != r or self.diff.shape != self.mid.shape:
            raise ValueError("mid and diff must both be (n_nodes, len(names))")
        if self.lower.shape != (r,) or self.upper.shape != (r,) or np.any(self.upper <= self.lower):
            raise ValueError("lower/upper must be (r,) with upper > lower")

    @property
    def n(self):
        return len(self.names)

    def temperature(self, c):
        """(T_mid (n_nodes,), dT (n_nodes,)) of the thermal coordinates ``c`` (r,)."""
        c = np.asarray(c, float)
        if c.shape != (self.n,):
            raise ValueError(f"c must have shape ({self.n},), got {c.shape}")
        return self.T_ref + self.mid @ c, self.diff @ c


SYNTHETIC_FIN_RANGES = {
    "uniform": (0.0, 1000.0),
    "chordwise": (0.0, 300.0),
    "spanwise": (0.0, 200.0),
    "le_hot_spot": (0.0, 400.0),
    "through_thickness": (-50.0, 50.0),
}
SYNTHETIC_FIN_SHAPES = {
    "uniform": "psi = 1: uniform rise of the mid-surface temperature (soak).",
    "chordwise": "psi = (2 xi - 1)^2, xi the chordwise fraction: the thin leading and trailing "
                 "edges of the diamond section hotter than the thick mid-chord (thermal mass under "
                 "a common heat flux); 1 at the edges, 0 at mid-chord.",
    "spanwise": "psi = eta, the spanwise fraction: root cooler (conduction into the shaft and "
                "body), tip hotter; linear, so it is stress-free under the determinate support "
                "but for the non-linearity of alpha(T) and E(T).",
    "le_hot_spot": "psi = exp(-(xi/0.2)^2 - ((eta - 0.5)/0.4)^2): a hot spot on the leading edge "
                   "at mid-span (stagnation-line heating), 1 at its centre.",
    "through_thickness": "top-minus-bottom temperature difference of 1 K per unit c, uniform over "
                         "the planform, linear through the thickness, zero mid-surface change "
                         "(windward side hotter at incidence); it produces the thermal moment "
                         "and so the generalised thermal load.",
}
SYNTHETIC_FIN_RANGE_CHOICES = (
    "Ranges are choices (the seed bounds c by the temperatures of interest, 'between the minimum "
    "freestream temperature and maximum stagnation temperature'): Mach 6 at 22.9 km has "
    "T_inf ~ 219 K and T_0 ~ 1800 K. The box keeps T >= T_ref (the E(T) table starts there) and "
    "T <= T_ref + 1900 K ~ 2190 K at its hottest corner; the soak coordinate passes the E(T) "
    "table's breakpoints at 1273 K and 1773 K, so k(c) has kinks there (piecewise-linear E).")


def synthetic_fin_basis(model, ranges=None, names=None):
    """Synthetic thermal modes of a trapezoidal fin (:func:`.plate.ic3x_fin`), until the thermal
    ROM's POD modes exist. See ``SYNTHETIC_FIN_SHAPES`` and ``SYNTHETIC_FIN_RANGE_CHOICES``.

    ``ranges``: {name: (lo, hi)} overriding ``SYNTHETIC_FIN_RANGES`` (kelvin); ``names``: the
    subset and order of shapes (default all five).
    """
    xi, eta = np.asarray(model.info["xi_eta"], float).T
    names = tuple(names or SYNTHETIC_FIN_RANGES)
    rng = dict(SYNTHETIC_FIN_RANGES, **(ranges or {}))
    n = len(xi)
    shapes = {
        "uniform": (np.ones(n), np.zeros(n)),
        "chordwise": ((2.0 * xi - 1.0) ** 2, np.zeros(n)),
        "spanwise": (eta.copy(), np.zeros(n)),
        "le_hot_spot": (np.exp(-(xi / 0.2) ** 2 - ((eta - 0.5) / 0.4) ** 2), np.zeros(n)),
        "through_thickness": (np.zeros(n), np.ones(n)),
    }
    unknown = set(names) - set(shapes)
    if unknown:
        raise ValueError(f"unknown thermal shapes {sorted(unknown)}")
    mid = np.column_stack([shapes[k][0] for k in names])
    diff = np.column_stack([shapes[k][1] for k in names])
    return ThermalBasis(names, mid, diff, [rng[k][0] for k in names], [rng[k][1] for k in names],
                        T_ref=materials.T_REF,
                        descriptions={k: SYNTHETIC_FIN_SHAPES[k] for k in names}
                        | {"ranges": SYNTHETIC_FIN_RANGE_CHOICES})


# ----------------------------------------------------------------------------------------------
# Full-order thermoelastic plate
# ----------------------------------------------------------------------------------------------
def tangent_expansion(material, T, h=1e-2):
    """d eps_th / dT [1/K] (central difference of the secant law; exact for its piecewise
    quadratic eps_th except within h of a table breakpoint)."""
    T = np.asarray(T, float)
    return (material.thermal_strain(T + h) - material.thermal_strain(T - h)) / (2.0 * h)


def inplane_support(model, kind="determinate"):
    """In-plane DOFs fixed for the thermal-stress problem of a fin (see the module docstring)."""
    band = np.asarray(model.info["band_nodes"], int)
    if kind == "band":
        return plate_mod.fixed_dofs(model, band, ("u", "v"))
    if kind != "determinate":
        raise ValueError(f"in-plane support must be 'determinate' or 'band', not {kind!r}")
    # the pivot (shaft axis) from the root leading edge: the fin's shaft, the elevon's hinge
    xs = model.info.get("hinge_from_le", model.info["params"].get("shaft_from_le"))
    x = model.nodes[band, 0]
    a = band[np.argmin(np.abs(x - xs))]
    b = band[np.argmax(np.abs(model.nodes[band, 0] - model.nodes[a, 0]))]
    if a == b:
        raise ValueError("the determinate in-plane support needs two distinct band nodes")
    return np.array(sorted({model.dof(a, "u"), model.dof(a, "v"), model.dof(b, "v")}))


@dataclass
class MembraneState:
    N: np.ndarray            # (ne, 3) membrane stress resultants Nxx, Nyy, Nxy [N/m]
    u: np.ndarray            # (ndof,) in-plane displacement (u, v entries only)
    T_e: np.ndarray          # (ne,) element temperatures
    factor: np.ndarray       # (ne,) E(T_e)/E(T_ref)
    eps_th: np.ndarray       # (ne,) free thermal strain


class ThermoelasticPlate:
    """Temperature-dependent stiffness, thermal stresses, geometric stiffness and thermal load of a
    :class:`.plate.PlateModel` made of one isotropic ``material`` (sections at ``T_ref``).

    ``fixed``: the constrained DOFs of the structure (default ``model.info['fixed']``);
    ``inplane_fixed``: the in-plane DOFs fixed in the thermal-stress problem (default: the fin's
    determinate support, :func:`inplane_support`; any set that removes the three in-plane rigid
    motions).
    """

    def __init__(self, model, material=materials.CC_QISO, fixed=None, inplane_fixed=None,
                 T_ref=None, inplane="determinate"):
        self.model = model
        self.material = material
        self.T_ref = float(material.T_ref if T_ref is None else T_ref)
        self.E_ref = float(material.E(self.T_ref))
        n = model.ndof
        self.fixed = np.asarray(model.info.get("fixed", []) if fixed is None else fixed, int)
        self.free = np.setdiff1d(np.arange(n), self.fixed)
        if inplane_fixed is None:
            inplane_fixed = inplane_support(model, inplane)
        self.inplane_fixed = np.asarray(inplane_fixed, int)
        X = model.nodes[model.tris]
        ne = len(X)
        two_a, b, c = plate_mod._geometry(X)
        self.area = 0.5 * two_a
        self.ke, self.me, self.dofs = model.element_matrices()
        self.Bm = plate_mod.cst_membrane_b(two_a, b, c)  # membrane CST
        self.Abar = model.A[model.tris].mean(axis=1)                     # (ne, 3, 3)
        self.km = self.ke[:, _MEM[:, None], _MEM[None, :]]               # (ne, 6, 6)
        self.jm = self.area[:, None] * np.einsum("eai,eab,b->ei", self.Bm, self.Abar, _ONE)
        # bending: thermal-moment load integral int B^T D [1,1,0] dA and geometric stiffness
        G = plate_mod._dkt_G(X)
        Dn = model.D[model.tris]
        t_node = np.sqrt(12.0 * model.D[:, 0, 0] / model.A[:, 0, 0])
        self.t_e = t_node[model.tris].mean(axis=1)
        shape = plate_mod.bciz_shape(X)
        Lq, wq = plate_mod.triangle_rule(3)
        jb = np.zeros((ne, 9))
        gs = np.zeros((ne, 3, 9, 9))
        S = np.array([[[1.0, 0.0], [0.0, 0.0]], [[0.0, 0.0], [0.0, 1.0]],
                      [[0.0, 1.0], [1.0, 0.0]]])
        for L, w in zip(Lq, wq):
            B = plate_mod.dkt_curvature_B(X, L, G)
            D = np.einsum("i,eiab->eab", L, Dn)
            jb += (w * self.area)[:, None] * np.einsum("eai,eab,b->ei", B, D, _ONE)
            _, g = shape(L)                                              # (ne, 9, 2)
            gs += (w * self.area)[:, None, None, None] * np.einsum("eia,kab,ejb->ekij", g, S, g)
        self.jb = jb
        self.gs = gs
        self.mem_dofs = self.dofs[:, _MEM]
        self.ben_dofs = self.dofs[:, _BEN]
        # in-plane DOFs of the thermal problem
        allm = np.sort(np.concatenate([np.arange(model.n_nodes) * plate_mod.NDOF_NODE,
                                       np.arange(model.n_nodes) * plate_mod.NDOF_NODE + 1]))
        self.inplane_free = np.setdiff1d(allm, self.inplane_fixed)
        _, self.M = model.assemble()

    # --- temperature-dependent quantities ------------------------------------------------
    @property
    def n_elements(self):
        return len(self.area)

    def element_temperature(self, T):
        """Element temperatures (mean of the nodal values) of a nodal field or a scalar."""
        T = np.broadcast_to(np.asarray(T, float), (self.model.n_nodes,))
        return T[self.model.tris].mean(axis=1)

    def modulus_factor(self, T_e):
        return np.asarray(self.material.E(T_e), float) / self.E_ref

    def _assemble(self, vals, dofs):
        m = dofs.shape[1]
        rows = np.repeat(dofs, m, axis=1).ravel()
        cols = np.tile(dofs, (1, m)).ravel()
        n = self.model.ndof
        A = sp.coo_matrix((vals.ravel(), (rows, cols)), shape=(n, n)).tocsr()
        return (0.5 * (A + A.T)).tocsr()

    def stiffness_E(self, T):
        """K_E(T): elastic stiffness with element moduli E(T_e) (sparse, full size)."""
        s = self.modulus_factor(self.element_temperature(T))
        return self._assemble(self.ke * s[:, None, None], self.dofs)

    def membrane_state(self, T):
        """Thermal stresses of the in-plane problem (see the module docstring)."""
        T_e = self.element_temperature(T)
        s = self.modulus_factor(T_e)
        eps = np.asarray(self.material.thermal_strain(T_e), float)
        n = self.model.ndof
        u = np.zeros(n)
        if np.any(eps != 0.0):
            Km = self._assemble(self.km * s[:, None, None], self.mem_dofs)
            f = np.zeros(n)
            np.add.at(f, self.mem_dofs.ravel(), ((s * eps)[:, None] * self.jm).ravel())
            fr = self.inplane_free
            u[fr] = spla.spsolve(Km[fr][:, fr].tocsc(), f[fr])
        strain = np.einsum("eai,ei->ea", self.Bm, u[self.mem_dofs]) - eps[:, None] * _ONE
        N = s[:, None] * np.einsum("eab,eb->ea", self.Abar, strain)
        return MembraneState(N=N, u=u, T_e=T_e, factor=s, eps_th=eps)

    def geometric_stiffness(self, N):
        """K_sigma of the bending DOFs for element stress resultants N (ne, 3) (sparse)."""
        kg = np.einsum("ek,ekij->eij", np.asarray(N, float), self.gs)
        return self._assemble(kg, self.ben_dofs)

    def thermal_curvature(self, T, dT):
        """(ne,) kappa_th coefficient: kappa_th = value * [1, 1, 0] (1/m)."""
        T_e = self.element_temperature(T)
        dT_e = self.element_temperature(dT)
        return -tangent_expansion(self.material, T_e) * dT_e / self.t_e

    def thermal_load(self, T, dT=0.0):
        """F_H(T, dT) (ndof,): membrane and thermal-moment equivalent nodal forces."""
        T_e = self.element_temperature(T)
        s = self.modulus_factor(T_e)
        eps = np.asarray(self.material.thermal_strain(T_e), float)
        kap = self.thermal_curvature(T, dT)
        f = np.zeros(self.model.ndof)
        np.add.at(f, self.mem_dofs.ravel(), ((s * eps)[:, None] * self.jm).ravel())
        np.add.at(f, self.ben_dofs.ravel(), ((s * kap)[:, None] * self.jb).ravel())
        return f

    def stiffness(self, T):
        """(K*, K_E, K_sigma, MembraneState) at the mid-surface temperature field T."""
        st = self.membrane_state(T)
        KE = self.stiffness_E(T)
        Ks = self.geometric_stiffness(st.N)
        return (KE + Ks).tocsr(), KE, Ks, st

    def reference_modes(self, n_modes):
        """Mass-normalised modes at T_ref (no thermal stress) on the structure's free DOFs."""
        return modes_mod.solve_modes(self.stiffness_E(self.T_ref), self.M, n_modes, free=self.free)

    def modes(self, T, n_modes):
        """Full-order modes of K*(T) (direct eigen-solution, for checks)."""
        K, _, _, _ = self.stiffness(T)
        return modes_mod.solve_modes(K, self.M, n_modes, free=self.free)


# ----------------------------------------------------------------------------------------------
# Generalised (modal) quantities
# ----------------------------------------------------------------------------------------------
def upper_triangle(n):
    """Row-major upper-triangle indices (i <= j) of an n x n matrix (the surrogates' order)."""
    return np.triu_indices(n)


class GeneralisedThermoelastic:
    """k(c) = Phi^T K*(T(c)) Phi and f(c) = Phi^T F_H(T(c)) on a fixed modal basis ``phi``.

    ``phi``: (ndof, n), e.g. ``ThermoelasticPlate.reference_modes(n).phi`` (mass-normalised, so
    the generalised mass is the identity). ``basis``: the :class:`ThermalBasis` of c.
    """

    def __init__(self, te: ThermoelasticPlate, phi, basis: ThermalBasis):
        self.te = te
        self.phi = np.asarray(phi, float)
        self.basis = basis
        if basis.mid.shape[0] != te.model.n_nodes:
            raise ValueError("thermal basis and plate have different node counts")
        P = self.phi[te.dofs]                                            # (ne, 15, n)
        Pm = self.phi[te.mem_dofs]
        Pb = self.phi[te.ben_dofs]
        gE = np.einsum("ein,eij,ejm->enm", P, te.ke, P)                  # (ne, n, n)
        self.gE = 0.5 * (gE + gE.transpose(0, 2, 1))
        gS = np.einsum("ein,ekij,ejm->eknm", Pb, te.gs, Pb)              # (ne, 3, n, n)
        self.gS = 0.5 * (gS + gS.transpose(0, 1, 3, 2))
        self.fm = np.einsum("ein,ei->en", Pm, te.jm)                     # (ne, n)
        self.fb = np.einsum("ein,ei->en", Pb, te.jb)
        self.n = self.phi.shape[1]
        self.iu = upper_triangle(self.n)

    @property
    def n_outputs(self):
        return len(self.iu[0]) + self.n

    def from_temperature(self, T, dT=0.0):
        """(k, f, MembraneState) for nodal mid-surface temperatures T and difference dT."""
        te = self.te
        st = te.membrane_state(T)
        s = st.factor
        k = np.einsum("e,enm->nm", s, self.gE) + np.einsum("ek,eknm->nm", st.N, self.gS)
        kap = te.thermal_curvature(T, dT)
        f = (s * st.eps_th) @ self.fm + (s * kap) @ self.fb
        return k, f, st

    def __call__(self, c):
        """(k (n, n), f (n,)) at thermal coordinates c."""
        T, dT = self.basis.temperature(c)
        k, f, _ = self.from_temperature(T, dT)
        return k, f

    def parts(self, c):
        """(k_E, k_sigma, f) separately: the material and the geometric-stiffness parts of k."""
        T, dT = self.basis.temperature(c)
        st = self.te.membrane_state(T)
        kE = np.einsum("e,enm->nm", st.factor, self.gE)
        ks = np.einsum("ek,eknm->nm", st.N, self.gS)
        kap = self.te.thermal_curvature(T, dT)
        f = (st.factor * st.eps_th) @ self.fm + (st.factor * kap) @ self.fb
        return kE, ks, f

    def geometric_outputs(self, c):
        """Output vector of the geometric-stiffness part alone: [upper(k_sigma), 0]."""
        _, ks, _ = self.parts(c)
        return np.concatenate([ks[self.iu], np.zeros(self.n)])

    def material_part(self):
        """The exact, numpy-only evaluator of k_E(c) and f(c)
        (:class:`fmus.physics.surrogate_eval.MaterialPart`)."""
        from hsv_cosim.fmus.physics.surrogate_eval import MaterialPart
        te, b = self.te, self.basis
        tris = te.model.tris
        return MaterialPart(
            te.T_ref, np.asarray(te.material.E_table, float),
            np.asarray(te.material.alpha_table, float), b.mid[tris].mean(axis=1),
            b.diff[tris].mean(axis=1), te.t_e, self.gE[:, self.iu[0], self.iu[1]], self.fm,
            self.fb, b.lower, b.upper, self.n,
            {"material": te.material.name, "note": "exact k_E(c) and f(c) of the FE model"})

    def direct(self, c):
        """The same by the full sparse route: Phi^T K*(c) Phi, Phi^T F_H(c) (for checks)."""
        T, dT = self.basis.temperature(c)
        K, _, _, _ = self.te.stiffness(T)
        F = self.te.thermal_load(T, dT)
        return self.phi.T @ (K @ self.phi), self.phi.T @ F

    def outputs(self, c):
        """Output vector y = [upper triangle of k (row-major, i <= j), f] of one state."""
        k, f = self(c)
        return np.concatenate([k[self.iu], f])

    def sample(self, C):
        """Outputs (s, n_outputs) at the thermal coordinates C (s, r)."""
        C = np.atleast_2d(np.asarray(C, float))
        return np.array([self.outputs(c) for c in C])

    def output_names(self):
        i, j = self.iu
        return [f"k_{a + 1}_{b + 1}" for a, b in zip(i, j)] + [f"f_{a + 1}" for a in range(self.n)]

    def output_scale(self, Y_train=None):
        """Per-output scale for relative errors: sqrt(k_ii k_jj) at the reference state
        (omega_i omega_j) for the stiffness entries; for every load entry the largest load-vector
        norm max_s ||f(c_s)||_2 over ``Y_train`` (1 without it). A common load scale, because
        single entries of f change sign inside the box (their own maxima would exaggerate
        errors of loads that do not matter)."""
        k0, _ = self(np.zeros(self.basis.n))
        d = np.sqrt(np.abs(np.diag(k0)))
        i, j = self.iu
        sf = 1.0
        if Y_train is not None:
            sf = float(np.max(np.linalg.norm(np.asarray(Y_train)[:, len(i):], axis=1)))
            sf = sf if sf > 0.0 else 1.0
        return np.concatenate([d[i] * d[j], np.full(self.n, sf)])


def reduced_frequencies(k):
    """Frequencies [Hz] of the reduced model with identity generalised mass."""
    lam = np.linalg.eigvalsh(0.5 * (k + k.T))
    return np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi)


@dataclass
class FinThermoelastic:
    """Everything the fin's surrogates are trained from."""

    model: object
    te: ThermoelasticPlate
    modes: object
    basis: ThermalBasis
    gen: GeneralisedThermoelastic


def fin_thermoelastic(n_chord=12, n_span=6, n_modes=5, inplane="determinate", ranges=None,
                      shapes=None, root="band"):
    """The IC3X fin (:func:`.plate.ic3x_fin`) with its thermoelastic model, reference modes, the
    synthetic thermal basis and the generalised quantities."""
    model = plate_mod.ic3x_fin(n_chord=n_chord, n_span=n_span, root=root)
    te = ThermoelasticPlate(model, materials.CC_QISO, inplane=inplane)
    md = te.reference_modes(n_modes)
    basis = synthetic_fin_basis(model, ranges=ranges, names=shapes)
    return FinThermoelastic(model, te, md, basis, GeneralisedThermoelastic(te, md.phi, basis))
