"""3-D Euler-Bernoulli frame elements, assembly to scipy.sparse, boundary conditions, and the
fuselage beams of the two vehicles (seed 5.1.1 Table 5.1, AFRL cruiser; seed 5.2.1, IC3X).

The element (two nodes, 12 DOF, nodal DOFs ``(u, v, w, rx, ry, rz)``, Hermite bending, consistent
mass) and its orientation by a reference vector ``ref`` are :mod:`.frame_element`'s.

Frames and units: SI. The vehicle beams use body axes with the origin at the nose tip, x forward,
y right, z down (DESIGN section 3), so the structure lies at x <= 0 and a station s (distance aft of
the nose) is at x = -s.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from . import materials
from .frame_element import block_rotation, element_frame, element_matrices_global
from .nodal import NodalDofs
from .plate import IC3X_FIN
from ..geometry import ic3x as ic3x_geometry
from ..ic3x_flight import MASS_PROPERTIES

NDOF_NODE = 6
DOF_NAMES = ("u", "v", "w", "rx", "ry", "rz")


# ----------------------------------------------------------------------------------------------
# Model
# ----------------------------------------------------------------------------------------------
@dataclass
class FrameModel(NodalDofs):
    """Nodes, two-node elements with section properties, optional lumped masses.

    Section arrays have one entry per element. ``point_masses`` is a list of
    ``(node, mass, (Ixx, Iyy, Izz))`` (global axes) added to the mass matrix.
    """

    DOF_NAMES = DOF_NAMES

    nodes: np.ndarray                    # (n, 3)
    elements: np.ndarray                 # (ne, 2) int
    EA: np.ndarray
    GJ: np.ndarray
    EIy: np.ndarray
    EIz: np.ndarray
    mu: np.ndarray                       # mass per length, kg/m
    jx: np.ndarray                       # mass moment of inertia per length about the axis, kg m
    ref: np.ndarray                      # (ne, 3) orientation vectors
    point_masses: list = field(default_factory=list)
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        self.nodes = np.atleast_2d(np.asarray(self.nodes, float))
        self.elements = np.atleast_2d(np.asarray(self.elements, int))
        ne = len(self.elements)
        for name in ("EA", "GJ", "EIy", "EIz", "mu", "jx"):
            a = np.broadcast_to(np.asarray(getattr(self, name), float), (ne,)).copy()
            setattr(self, name, a)
        self.ref = np.broadcast_to(np.asarray(self.ref, float), (ne, 3)).copy()

    def element_lengths(self):
        d = self.nodes[self.elements[:, 1]] - self.nodes[self.elements[:, 0]]
        return np.linalg.norm(d, axis=1)

    def _element_global(self):
        """Per-element 12x12 global stiffness and mass (ne, 12, 12) and DOF maps (ne, 12)."""
        ne = len(self.elements)
        ke = np.empty((ne, 12, 12))
        me = np.empty((ne, 12, 12))
        for e, (a, b) in enumerate(self.elements):
            ke[e], me[e] = element_matrices_global(self.nodes[a], self.nodes[b], self.ref[e],
                                                   self.EA[e], self.GJ[e], self.EIy[e],
                                                   self.EIz[e], self.mu[e], self.jx[e])
        base = NDOF_NODE * self.elements
        dofs = np.concatenate([base[:, :1] + np.arange(6), base[:, 1:] + np.arange(6)], axis=1)
        return ke, me, dofs

    def assemble(self):
        """(K, M) as scipy.sparse CSR matrices of size ndof."""
        ke, me, dofs = self._element_global()
        rows = np.repeat(dofs, 12, axis=1).ravel()
        cols = np.tile(dofs, (1, 12)).ravel()
        n = self.ndof
        K = sp.coo_matrix((ke.ravel(), (rows, cols)), shape=(n, n)).tocsr()
        M = sp.coo_matrix((me.ravel(), (rows, cols)), shape=(n, n)).tocsr()
        if self.point_masses:
            d = np.zeros(n)
            for node, mass, inertia in self.point_masses:
                i0 = NDOF_NODE * int(node)
                d[i0:i0 + 3] += mass
                d[i0 + 3:i0 + 6] += np.asarray(inertia, float)
            M = M + sp.diags(d)
        K = 0.5 * (K + K.T)
        M = 0.5 * (M + M.T)
        return K.tocsr(), M.tocsr()

    def stiffness(self):
        return self.assemble()[0]

    def mass(self):
        return self.assemble()[1]

    # --- loads ---------------------------------------------------------------------------
    def nodal_load(self, node, force=(0.0, 0.0, 0.0), moment=(0.0, 0.0, 0.0)):
        """Load vector (ndof,) with a force and a moment (global axes) at ``node``."""
        f = np.zeros(self.ndof)
        i0 = NDOF_NODE * int(node)
        f[i0:i0 + 3] = force
        f[i0 + 3:i0 + 6] = moment
        return f

    def distributed_load(self, q, elements=None):
        """Consistent load vector of a uniform line load ``q`` (N/m, global (3,)) on elements."""
        q = np.asarray(q, float)

        def local(e, lam, L):
            ql = lam @ q                       # local components (qx, qy, qz)
            fl = np.zeros(12)
            fl[[0, 6]] = ql[0] * L / 2
            # x-y plane: (v, rz): qL/2, qL^2/12, qL/2, -qL^2/12
            fl[[1, 5, 7, 11]] = ql[1] * np.array([L / 2, L * L / 12, L / 2, -L * L / 12])
            # x-z plane: rotations flipped
            fl[[2, 4, 8, 10]] = ql[2] * np.array([L / 2, -L * L / 12, L / 2, L * L / 12])
            return fl
        return self._element_loads(local, elements)

    def thermal_curvature_load(self, kappa_xz, kappa_xy=0.0):
        """Equivalent nodal loads (ndof,) of a thermal curvature per element (1/m, element axes):
        the curvature the element would take in free thermal expansion, ``kappa_xz`` = w'' in its
        x-z plane and ``kappa_xy`` = v'' in its x-y plane (for a through-section temperature
        gradient dT/dz: kappa_xz = -alpha dT/dz). The consistent load int B^T EI kappa dx of the
        Hermite element is a pair of end moments, EI kappa (-1, +1) on dv/dx (= rz) and on dw/dx
        (= -ry); a free beam takes the curvature exactly without stress."""
        ne = len(self.elements)
        kz = np.broadcast_to(np.asarray(kappa_xz, float), (ne,))
        ky = np.broadcast_to(np.asarray(kappa_xy, float), (ne,))

        def local(e, lam, L):
            fl = np.zeros(12)
            fl[[5, 11]] = self.EIz[e] * ky[e] * np.array([-1.0, 1.0])
            fl[[4, 10]] = self.EIy[e] * kz[e] * np.array([1.0, -1.0])
            return fl
        return self._element_loads(local)

    def thermal_strain_load(self, eps):
        """Equivalent nodal loads (ndof,) of a free axial thermal strain per element, EA eps
        (-1, +1) along each element's axis (a free beam elongates by it without stress)."""
        eps = np.broadcast_to(np.asarray(eps, float), (len(self.elements),))

        def local(e, lam, L):
            fl = np.zeros(12)
            fl[[0, 6]] = self.EA[e] * eps[e] * np.array([-1.0, 1.0])
            return fl
        return self._element_loads(local)

    def _element_loads(self, local, elements=None):
        """Assembled (ndof,) load of the element-axes vectors ``local(e, lam, L)`` (12,)."""
        f = np.zeros(self.ndof)
        for e in (range(len(self.elements)) if elements is None else elements):
            a, b = self.elements[e]
            lam, L = element_frame(self.nodes[a], self.nodes[b], self.ref[e])
            f[self._element_dofs(a, b)] += block_rotation(lam).T @ local(e, lam, L)
        return f

    def _element_dofs(self, a, b):
        return np.r_[NDOF_NODE * a + np.arange(6), NDOF_NODE * b + np.arange(6)]

    def rigid_body_vectors(self, origin=(0.0, 0.0, 0.0)):
        """(ndof, 6) rigid translations x, y, z and rotations about x, y, z through ``origin``."""
        R = np.zeros((self.ndof, 6))
        r = self.nodes - np.asarray(origin, float)
        for j in range(3):
            R[j::NDOF_NODE, j] = 1.0
            a = np.zeros(3)
            a[j] = 1.0
            R[0::NDOF_NODE, 3 + j] = np.cross(a, r)[:, 0]
            R[1::NDOF_NODE, 3 + j] = np.cross(a, r)[:, 1]
            R[2::NDOF_NODE, 3 + j] = np.cross(a, r)[:, 2]
            R[3 + j::NDOF_NODE, 3 + j] = 1.0
        return R


# ----------------------------------------------------------------------------------------------
# Boundary conditions
# ----------------------------------------------------------------------------------------------
def fixed_dofs(model, clamped=(), pinned=(), fixed=None):
    """Sorted indices of constrained DOFs.

    ``clamped``: nodes with all six DOFs fixed; ``pinned``: nodes with the three translations fixed
    (rotations free); ``fixed``: ``{node: ('u', 'rx', ...)}`` for any other combination. Free
    structures pass nothing.
    """
    out = set()
    for n in clamped:
        out.update(NDOF_NODE * int(n) + np.arange(6))
    for n in pinned:
        out.update(NDOF_NODE * int(n) + np.arange(3))
    for n, names in (fixed or {}).items():
        out.update(model.dof(n, nm) for nm in names)
    return np.array(sorted(out), dtype=int)


def free_dofs(ndof, fixed):
    """Complement of ``fixed`` in range(ndof)."""
    mask = np.ones(ndof, bool)
    mask[np.asarray(fixed, int)] = False
    return np.flatnonzero(mask)


def reduce(A, free):
    """Rows and columns ``free`` of a sparse matrix (or entries of a vector)."""
    if sp.issparse(A):
        A = A.tocsr()
        return A[free][:, free].tocsc()
    return np.asarray(A)[free]


def expand(x, free, ndof):
    """Full-size vector(s) from values on ``free`` DOFs (zeros on constrained DOFs)."""
    x = np.asarray(x)
    out = np.zeros((ndof,) + x.shape[1:], dtype=x.dtype)
    out[free] = x
    return out


# ----------------------------------------------------------------------------------------------
# Builders
# ----------------------------------------------------------------------------------------------
def straight_beam(length, n_elements, EA, GJ, EIy, EIz, mu, jx, direction=(1.0, 0.0, 0.0),
                  origin=(0.0, 0.0, 0.0), ref=None):
    """A uniform (or per-element) straight beam of ``n_elements`` equal elements."""
    d = np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    if ref is None:
        ref = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 else np.array([0.0, 0.0, 1.0])
    s = np.linspace(0.0, length, n_elements + 1)
    nodes = np.asarray(origin, float) + s[:, None] * d
    elements = np.column_stack([np.arange(n_elements), np.arange(1, n_elements + 1)])
    return FrameModel(nodes, elements, EA, GJ, EIy, EIz, mu, jx, ref)


# --- AFRL ISR cruiser fuselage, seed 5.1.1 Table 5.1 -------------------------------------------
CRUISER_FUSELAGE = {
    # seed Table 5.1
    "L_fore": 15.2,            # m, forebody length
    "L_aft": 15.2,             # m, aftbody length
    "mu_fore": 838.0,          # kg/m, forebody (nose half) mass per length
    "mu_aft": 1250.0,          # kg/m, aftbody (tail half, propulsion and expansion ramp) per length
    "Ix": 3280.0,              # kg m^2/m, rotational inertia about the vehicle length per length
    "EIzz": 5.06e10,           # N m^2, lateral bending stiffness (bending in the x-y plane)
    "EIyy": 6.32e9,            # N m^2, longitudinal bending stiffness (x-z plane, vertical)
    "GJ": 4.74e9,              # N m^2, torsional stiffness
    # choice
    "EA": 1.12e10,             # N, axial stiffness (not in the seed)
}
CRUISER_FUSELAGE_CHOICES = {
    "EA": "1.12e10 N. Not given by the seed (whose fuselage basis has only torsion, longitudinal "
          "and lateral bending modes). Taken as EIyy / r^2 with r = 0.75 m, the radius of gyration "
          "of a thin-walled section of depth ~1.5 m whose material sits at its upper and lower "
          "skins; equivalently 0.10 m^2 of titanium (E ~ 110 GPa), 460 kg/m of the 838-1250 kg/m. "
          "It puts the first axial mode near 54 Hz, far above the bending and torsion modes, so "
          "its exact value barely matters.",
    "uniform_halves": "Each half has uniform mass and inertia (Table 5.1 gives one value per half "
                      "and one Ix); stiffness is the same along the whole length; the two beams "
                      "are joined rigidly at the centre (a shared node).",
    "Ix_both": "The single Ix of Table 5.1 is used on both halves.",
    "frame": "Body axes, origin at the nose tip, x forward: the nose is at x = 0, the joint at "
             "x = -15.2 m, the tail at x = -30.4 m.",
}


def cruiser_fuselage(n_per_half=20, params=None):
    """The AFRL cruiser fuselage: two 15.2 m Euler-Bernoulli beams joined at the centre (free)."""
    p = dict(CRUISER_FUSELAGE, **(params or {}))
    n = 2 * n_per_half
    s = np.concatenate([np.linspace(0.0, p["L_fore"], n_per_half + 1),
                        p["L_fore"] + np.linspace(0.0, p["L_aft"], n_per_half + 1)[1:]])
    nodes = np.column_stack([-s, np.zeros_like(s), np.zeros_like(s)])
    elements = np.column_stack([np.arange(n), np.arange(1, n + 1)])
    mu = np.where(np.arange(n) < n_per_half, p["mu_fore"], p["mu_aft"])
    model = FrameModel(nodes, elements, EA=p["EA"], GJ=p["GJ"], EIy=p["EIyy"], EIz=p["EIzz"],
                       mu=mu, jx=p["Ix"], ref=(0.0, 1.0, 0.0))
    model.info = {"vehicle": "AFRL ISR cruiser", "params": p, "choices": CRUISER_FUSELAGE_CHOICES,
                  "joint_node": n_per_half, "stations": s,
                  "mass": float(np.sum(mu * model.element_lengths()))}
    return model


# --- IC3X body, seed 5.2.1 and Table 5.3 -------------------------------------------------------
# The geometry is the aero mesh's (builders/geometry/ic3x.py): one OML radius r(s) for both,
# the power law (5.1) to 1.78 m and the cylinder of radius r(1.78 m) = 0.17808 m after it
# (INTERPRETATIONS['cylinder_radius']); the mass properties are the flying vehicle's
# (builders/ic3x_flight.py: the terminal phase's reserve-fuel column of seed Table 5.3).
_MASS, _X_CG, _IX, _IY = MASS_PROPERTIES["reserve_fuel"]
IC3X_BODY = {
    # seed 5.2.1 / Table 5.3, through the geometry and flight definitions
    "length": ic3x_geometry.BODY_LENGTH,      # m
    "radius": ic3x_geometry.radius,           # m, r(s) of the OML (s m aft of the nose)
    "cylinder_radius": ic3x_geometry.R_CYL,   # m, aft of 1.78 m
    "mass_total": _MASS,       # kg, reserve fuel (terminal phase), whole vehicle incl. fins
    "x_cg": _X_CG,             # m aft of the nose
    "Ix_total": _IX,           # kg m^2 about the axis
    "Iy_total": _IY,           # kg m^2 about the CG (= Iz)
    "x_fin_shaft": ic3x_geometry.FIN_SHAFT_X,  # m, fin shaft centre
    "ballast_length": 0.20,    # m, solid tungsten nose ballast
    # choices
    "t_skin": 2.2e-3,          # m, uniform monocoque thickness
    "n_fins": 4,
}
IC3X_SHAFT_FROM_LE = IC3X_FIN["shaft_from_le"]   # m, fin shaft axis aft of the root LE (seed 5.2.1)
IC3X_BODY_CHOICES = {
    "t_skin": "2.2 mm uniform Ti-6Al-4V monocoque: the mean of the 1.3-3.1 mm range of seed "
              "5.2.1 (the optimised distribution is only in a figure).",
    "section": "thin-walled circular tube of the OML radius r(s) of the aero mesh (the cylinder "
               "r(1.78 m) = 0.17808 m, not the 0.18 m of the rounded 0.36 m diameter, which "
               "made EI and GJ 3.3 % higher and left a 1.9 mm step at 1.78 m; "
               "EI = E pi r^3 t, GJ = G 2 pi r^3 t, EA = E 2 pi r t) aft of the ballast; solid tungsten section over the first 0.20 m "
               "(seed: 'a solid tungsten ballast that forms the first 20 cm of the nose'); the "
               "10 mm nose hemisphere is ignored; the TPS (Acusil-II, E = 0.01 GPa, seed 5.2.2) "
               "and the internal stiffeners carry no load here.",
    "mass": "shell (rho of Table 5.5) + ballast + a non-structural distribution a + b s + c s^2 "
            "fitted so that body + 4 fins (point masses at the shaft station) reproduce Table "
            "5.3's reserve-fuel mass, CG and pitch inertia exactly (307 kg: the terminal phase "
            "the systems fly, builders/ic3x_flight.py); the steel casing is not "
            "separate (seed: its mass is in the distributed non-structural masses).",
    "roll_inertia": "jx = shell mu r^2 + ballast mu r^2/2 + kappa^2 r^2 mu_ns, with kappa fitted "
                    "to Table 5.3's Ix (whole vehicle, fins included).",
    "fins": "Fin mass from the fin planform and diamond thickness in CC-QISO plus 1 mm TPS per "
            "side (3.62 kg each); the fins are displacement-driven sub-bodies (seed 2.7.2), "
            "whose inertia reaches the body through the interface forces, so by default they are "
            "NOT in the body model (include_fin_masses=True lumps them at the 3.2 m shaft node, "
            "1.3 cm forward of their CG; the fit itself uses their CG station).",
    "ballast_region": "the Ti shell mass is kept over the ballast length too (the fit absorbs it).",
    "materials": "E at the reference temperature 293 K; Ti-6Al-4V and tungsten from materials.py.",
}


def ic3x_fin_mass_properties(n=401):
    """Mass properties of one IC3X fin (CC-QISO diamond section plus the 1 mm TPS as mass).

    Returns a dict: ``mass`` (kg), ``x_cg`` (m aft of the root leading edge), ``y_cg`` (m outboard
    of the root), ``kx2`` and ``ky2`` (squared radii of gyration about the CG, chordwise and
    spanwise, m^2).
    """
    g = IC3X_FIN
    eta = np.linspace(0.0, 1.0, n)
    xi = np.linspace(0.0, 1.0, n)
    E, X = np.meshgrid(eta, xi, indexing="ij")
    c = g["root_chord"] + (g["tip_chord"] - g["root_chord"]) * E
    xle = (g["root_chord"] - g["tip_chord"]) * E           # trailing edge unswept
    x = xle + X * c
    y = E * g["span"]
    t = g["t_over_c"] * c * (1.0 - np.abs(2.0 * X - 1.0))
    m_area = materials.CC_QISO.rho * t + 2 * g["tps_thickness"] * materials.ACUSIL_II.rho
    jac = c * g["span"]                                       # dx dy = c span dxi deta

    def integ(f):
        return np.trapezoid(np.trapezoid(f * m_area * jac, xi, axis=1), eta)

    mass = integ(np.ones_like(x))
    xc, yc = integ(x) / mass, integ(y) / mass
    return {"mass": mass, "x_cg": xc, "y_cg": yc,
            "kx2": integ(x * x) / mass - xc**2, "ky2": integ(y * y) / mass - yc**2}


def ic3x_body(n_elements=40, include_fin_masses=False, params=None, T=materials.T_REF):
    """A generic Euler-Bernoulli beam of the IC3X body (free), properties as IC3X_BODY_CHOICES.

    ``T`` (K): the structure's temperature, a number or a function of the station s (m aft of
    the nose, the elements' midpoints) giving each element's mean temperature (E(T), G(T) of its
    material; the mass does not change)."""
    p = dict(IC3X_BODY, **(params or {}))
    Lb = p["length"]
    s = np.linspace(0.0, Lb, n_elements + 1)
    if not np.any(np.isclose(s, p["x_fin_shaft"])):  # put a node at the shaft station
        s = np.sort(np.append(s, p["x_fin_shaft"]))
    ne = len(s) - 1
    sm = 0.5 * (s[:-1] + s[1:])
    Le = np.diff(s)
    R = p["cylinder_radius"]
    r = np.asarray(p["radius"](sm), dtype=float)
    t = p["t_skin"]
    ti, w = materials.TI6AL4V, materials.TUNGSTEN
    Te = np.asarray(T(sm), float) if callable(T) else np.full(ne, float(T))
    E, G = ti.E(Te), ti.G(Te)
    EA = E * 2 * np.pi * r * t
    EI = E * np.pi * r**3 * t
    GJ = G * 2 * np.pi * r**3 * t
    mu_shell = ti.rho * 2 * np.pi * r * t
    ball = sm < p["ballast_length"]
    Ew, Gw = w.E(Te), w.G(Te)
    EA = np.where(ball, Ew * np.pi * r**2, EA)
    EI = np.where(ball, Ew * np.pi * r**4 / 4, EI)
    GJ = np.where(ball, Gw * np.pi * r**4 / 2, GJ)
    mu_ball = np.where(ball, w.rho * np.pi * r**2, 0.0)
    jx_known = mu_shell * r**2 + mu_ball * r**2 / 2

    # fins as point masses at their CG station; '+' arrangement (two fins in each plane)
    fin = ic3x_fin_mass_properties()
    nf = p["n_fins"]
    m_fins = nf * fin["mass"]
    r_fin = R + fin["y_cg"]
    xs = p["x_fin_shaft"] + (fin["x_cg"] - IC3X_SHAFT_FROM_LE)
    Ix_fins = m_fins * (r_fin**2 + fin["ky2"])
    Iy_fins_own = m_fins * (0.5 * (r_fin**2 + fin["ky2"]) + fin["kx2"])   # about their CG

    # fit mu_ns = c0 + c1 s + c2 s^2 (element-wise midpoint values) to total mass, CG, Iy
    mt, xcg, Iy = p["mass_total"], p["x_cg"], p["Iy_total"]
    mu_known = mu_shell + mu_ball
    # moments about the nose: sum mu L, sum mu L s, sum mu L s^2 (+ element own s-inertia L^3/12)
    def moments(mu_e):
        m0 = np.sum(mu_e * Le)
        m1 = np.sum(mu_e * Le * sm)
        m2 = np.sum(mu_e * (Le * sm**2 + Le**3 / 12))
        return np.array([m0, m1, m2])
    target = np.array([mt, mt * xcg, Iy + mt * xcg**2])
    target = target - moments(mu_known) - m_fins * np.array([1.0, xs, xs**2])
    target[2] -= Iy_fins_own
    A = np.column_stack([moments(sm**k) for k in range(3)])
    coef = np.linalg.solve(A, target)
    mu_ns = coef[0] + coef[1] * sm + coef[2] * sm**2
    if np.any(mu_ns < 0):
        raise ValueError("IC3X non-structural mass fit went negative; adjust the choices")
    mu = mu_known + mu_ns
    # roll inertia: fit kappa
    Ix_rest = p["Ix_total"] - Ix_fins - np.sum(jx_known * Le)
    denom = np.sum(mu_ns * r**2 * Le)
    kappa2 = Ix_rest / denom
    if not 0.0 < kappa2 <= 1.0:
        raise ValueError(f"IC3X roll-inertia fit gives kappa^2 = {kappa2:.3f} outside (0, 1]")
    jx = jx_known + kappa2 * mu_ns * r**2

    nodes = np.column_stack([-s, np.zeros_like(s), np.zeros_like(s)])
    elements = np.column_stack([np.arange(ne), np.arange(1, ne + 1)])
    pm = []
    fin_node = int(np.argmin(np.abs(s - p["x_fin_shaft"])))
    if include_fin_masses:
        # lumped at the shaft node; the offset of the fin CG from the shaft station is kept in
        # the pitch/yaw inertia by the parallel-axis term
        d = xs - s[fin_node]
        own = Iy_fins_own + m_fins * d * d
        pm.append((fin_node, m_fins, (Ix_fins, own, own)))
    model = FrameModel(nodes, elements, EA=EA, GJ=GJ, EIy=EI, EIz=EI, mu=mu, jx=jx,
                       ref=(0.0, 1.0, 0.0), point_masses=pm)
    model.info = {"vehicle": "IC3X", "params": p, "choices": IC3X_BODY_CHOICES, "stations": s,
                  "fin_node": fin_node, "fin": fin, "fin_cg_station": xs,
                  "mu_ns_coefficients": coef, "kappa": float(np.sqrt(kappa2)),
                  "mass_body": float(np.sum(mu * Le)), "T": Te, "radius": r, "ballast": ball}
    return model
