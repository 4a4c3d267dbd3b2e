"""Structural ROM FMU datasets (``resources/data/structure.npz``, the schemas
:class:`~hsv_cosim.fmus.datasets.FreeBodyDataset` and
:class:`~hsv_cosim.fmus.datasets.SubBodyDataset`), seed 2.7, DESIGN section 5. The sub-body bases
they share with the aero datasets are in :mod:`.component_bases`.

* ``ic3x_body`` (free main body): the IC3X body's free-free elastic beam modes, the same basis
  (same model, same order and signs) as the AeroIc3xBody dataset, so that the aero FMU's
  generalised forces drive it directly; frequencies, modal damping, and the mode shapes at the
  four fin attachment points (translation of the fin root point on the body surface, rotation of
  the section) for the interface loads and the root motion of the sub-bodies; and its thermal
  model (``ts_*``): the exact k(c), f(c) of the body beam over the POD modes of the body's
  thermal ROM (ThermalIc3xBody: its ``c[1..r]`` are that ROM's ``a[1..r]``,
  :func:`.thermal_vehicle.body.structure_patterns`, :mod:`.structures.body_thermal`).
* ``ic3x_fin`` (displacement-driven sub-body): the IC3X fin plate model with the root band as the
  restrained DOFs, tied rigidly to the root point (the hinge at the root): the six restrained
  coordinates are the root point's translation and rotation in body axes. The elastic basis is
  the fixed-interface modes of the AeroIc3xFin dataset (same model and signs).
  The fin dataset also carries the thermoelastic surrogate (issue 5 items 3-4, seed 2.7.3, 2.8,
  6.2.7): the hybrid model (exact material part k_E(c), f(c) + SVD degree-2 regression of the
  geometric stiffness k_sigma(c); the best accuracy per cost of
  :func:`.structures.surrogates.study`) of the generalised stiffness and thermal load on this
  same basis (free DOFs), over the POD modes of the fin's thermal ROM (ThermalIc3xFin,
  :func:`.thermal_vehicle.fin.structure_thermal_basis`: its ``c[1..r]`` are that ROM's
  ``a[1..r]``), trained on Latin-hypercube FE samples of the ROM's training box with fixed
  seeds and validated on an independent set; its arrays are stored in
  ``structure.npz`` with the prefix ``ts_`` (JSON metadata in ``ts_meta``, with the held-out
  errors), see :func:`ic3x_fin_thermal_surrogate`.
* ``cruiser_elevon`` (displacement-driven sub-body, seed 5.1.2): the cruiser control surface's
  plate (:func:`.structures.plate.cruiser_control_surface`, the aero mesh's planform) on the
  left elevon, root band about the pivot tied to the hinge point, the basis of the
  AeroCruiserElevon dataset (6 fixed-interface modes + 6 static inertia shapes,
  :func:`cruiser_surface_basis`); no thermal surrogate. The right elevon is its mirror image
  (``mirror_y`` of the aero and structure FMUs; the dataset carries the twin's hinge axis).

Every value chosen here is in CHOICES.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Callable

import numpy as np
import scipy.sparse as sp

from ..fmus.datasets import FreeBodyDataset, SubBodyDataset, ThermalModel
from . import component_bases
from .aero_datasets import DATASETS as AERO_DATASETS
from .component_bases import N_MODES, cruiser_surface_basis, ic3x_fin_basis, vehicle_mesh
from .structures import beam, plate
from .structures.aero_modes import body_modes_on_mesh

CHOICES = {
    **component_bases.CHOICES,  # the sub-body bases' (fin root point, in-plane support)
    "modal_damping": (0.02, "-", "chosen: 2 % of critical on every elastic mode of the free body "
                                 "and on every basis vector of the sub-bodies (at its generalised "
                                 "frequency sqrt(k_jj)) (the seed gives none; typical of a bolted "
                                 "airframe; without it the fins' modes ring undamped but for the "
                                 "aerodynamic damping)"),
    "thermal_training": ((50, 1, 30, 2), "samples, seed",
                         "chosen: 50 LHS training points (seed 1) and 30 held-out points (seed 2) "
                         "of the fin thermal ROM's coordinates over its training box "
                         "(thermal_vehicle.fin.structure_thermal_basis); the study's sample "
                         "size"),
    "thermal_surrogate": ("hybrid: exact material part + SVD regression degree 2", "-",
                          "the best accuracy/cost of the surrogate study (about 1e-4 of the "
                          "output scale against about 1e-2 for smooth surrogates of the total "
                          "k, which the kinks of the piecewise-linear E(T) limit)"),
}


def ic3x_body_dataset(path: Path) -> Path:
    """The IC3X body as a free main body (StructIc3xBody) with its exact thermal model."""
    mesh = vehicle_mesh("ic3x", AERO_DATASETS["ic3x_body"].n_panels)
    body = mesh.submesh(list(AERO_DATASETS["ic3x_body"].groups))
    ms = body_modes_on_mesh(body, N_MODES, vehicle="ic3x")
    model = ms.info["model"]
    from .structures.aero_modes import beam_operator
    fins = ["fin1", "fin2", "fin3", "fin4"]
    points = np.array([mesh.hinges[f][0] for f in fins])  # fin roots on the body surface
    P, _ = beam_operator(model, points)
    trans = (P @ ms.phi).reshape(len(fins), 3, -1)           # (attachment, xyz, mode)
    node = int(np.argmin(np.abs(model.nodes[:, 0] - points[0, 0])))
    rot_dofs = beam.NDOF_NODE * node + np.array([3, 4, 5])   # rx, ry, rz of the section
    rot = np.broadcast_to(ms.phi[rot_dofs][None], (len(fins), 3, ms.phi.shape[1]))
    omega = 2.0 * np.pi * ms.freq_hz
    from .structures import body_thermal
    from .thermal_vehicle.body import structure_patterns
    patterns = structure_patterns(model)          # c = the ThermalIc3xBody ROM's a
    thermal = body_thermal.material_parts(model, ms.phi, patterns)   # k(c), f(c), exact
    return FreeBodyDataset(
        name="ic3x_body", thermal=_thermal_model(thermal, patterns.coordinates,
                                                 patterns.descriptions),
        omega=omega, zeta=np.full(len(omega), CHOICES["modal_damping"][0]),
        attachment_names=np.array(fins), attachment_points=points,
        attachment_shapes=np.concatenate([trans, rot], axis=1),  # (attachment, 6, mode)
        mode_names=np.array(ms.names)).save(path)


def _thermal_model(surrogate, coordinates, descriptions) -> ThermalModel:
    """A dataset's thermal model from a surrogate (or material parts) of k(c), f(c) on the
    thermal coordinates named ``coordinates`` ({name: text} ``descriptions``)."""
    return ThermalModel(surrogate.meta_dict(), {k: np.asarray(v)
                                                for k, v in surrogate.arrays().items()},
                        coordinates=list(coordinates), descriptions=dict(descriptions))


@lru_cache(maxsize=2)
def ic3x_fin_thermal_surrogate(root: str = component_bases.CHOICES["fin_root"][0]):
    """The hybrid surrogate of k(c), f(c) on the fin basis ``ic3x_fin_basis(root=root)['phi']``
    (on the plate DOFs; the dataset's ``phi`` is the same basis on the structure's free DOFs),
    trained and validated (``meta['test_errors']``, ``meta['stated_error']`` = the largest
    held-out error relative to the output scale). Returns ``(HybridSurrogate, ThermalBasis,
    info)``; cached in the process. On the shaft (``root='shaft'``) the surrogate is of the
    plate's part: the shaft stays at the reference temperature (the seed's thermal FEM leaves
    the shafts out, 6.2.4), so its stiffness is the constant the FMU's anchoring at the
    dataset's reference stiffness adds (k = k_ref + k~(c) - k~(0))."""
    from .structures import materials, thermoelastic as th
    b = ic3x_fin_basis(root=root)
    te = th.ThermoelasticPlate(b["model"], materials.CC_QISO,
                               inplane=CHOICES["thermal_inplane_support"][0])
    from .thermal_vehicle.fin import fin_mesh, structure_thermal_basis
    if not np.array_equal(fin_mesh().plate.nodes, b["model"].nodes):
        raise RuntimeError("the fin thermal ROM's columns are not on the fin basis' plate nodes")
    basis = structure_thermal_basis()     # the ThermalIc3xFin ROM's modes: c = its a
    note = ("ic3x_fin_basis phi (6 fixed-interface modes + 6 static inertia shapes + 5 static "
            "thermal shapes of synthetic coordinates)"
            if root == "band" else
            f"ic3x_fin_basis(root='shaft') phi ({len(b['freq_hz'])} fixed-interface modes of the "
            "fin on its shaft below 200 Hz; the plate's part, the shaft unheated)")
    model, info = thermal_surrogate(b, te, basis, note)
    return model, basis, info


def thermal_surrogate(b: dict, te, basis, basis_note: str, training=None):
    """The hybrid thermoelastic surrogate (exact material part k_E(c), f(c) + SVD degree-2
    regression of the geometric stiffness, CHOICES ``thermal_surrogate``) of the basis
    ``b['phi']`` (full plate DOFs, zero at ``b['fixed']``) of the plate ``te``
    (:class:`.structures.thermoelastic.ThermoelasticPlate`) over the thermal coordinates of
    ``basis`` (:class:`~.structures.thermoelastic.ThermalBasis`), trained on ``training`` =
    (n_train, seed_train, n_test, seed_test) LHS samples (default CHOICES ``thermal_training``)
    plus the reference state and validated on the held-out set. Returns
    ``(HybridSurrogate, info)``."""
    import time
    from hsv_cosim.fmus.physics import surrogate_eval as se
    from .structures import surrogates, thermoelastic as th
    t0 = time.perf_counter()
    on_shaft = b.get("T_map") is not None   # the structure's DOFs are the shaft system's
    if not on_shaft and not np.array_equal(te.fixed, b["fixed"]):
        raise RuntimeError("the thermoelastic plate and the basis restrain different DOFs")
    gen = th.GeneralisedThermoelastic(te, b["phi"], basis)
    n_train, seed_train, n_test, seed_test = training or CHOICES["thermal_training"][0]
    train = surrogates.make_samples(gen, n_train, seed_train)
    # the reference state c = 0 (where the FMU sits unheated, and a corner of the box for most
    # coordinates: an LHS design never samples corners) joins the training set
    zero = np.zeros(basis.n)
    kE0, ks0, f0 = gen.parts(zero)
    train = surrogates.SampleSet(
        np.vstack([zero, train.C]), np.vstack([se.pack(kE0 + ks0, f0), train.Y]), train.lower,
        train.upper, train.n_modes, train.names, train.seed, train.seconds,
        np.vstack([se.pack(ks0, np.zeros(gen.n)), train.Y_geo]))
    test = surrogates.make_samples(gen, n_test, seed_test)
    scale = gen.output_scale(train.Y)
    model = surrogates.fit_hybrid(train, gen.material_part(), "svd", degree=2, scale=scale)
    err = surrogates.validate(model, test, scale)
    # the reference state: the surrogate against the dataset's k = Phi^T K_uu Phi at c = 0
    # (on the structure's DOFs: with a shaft, the shaft's stiffness included), and against the
    # plate's part of it, which is what the surrogate models
    phi_u = b.get("phi_struct", b["phi"])[b["free"]]
    k_ref = phi_u.T @ (b["K"][b["free"]][:, b["free"]] @ phi_u)
    k_plate = (b["phi"].T @ (sp.csr_matrix(b["model"].assemble()[0]) @ b["phi"]) if on_shaft
               else k_ref)
    k0, _ = model.stiffness(zero)
    d = np.sqrt(np.diag(k_ref))
    # the FMU's anchored model y(c) - y~(0) + y_ref, validated on the same held-out set (of
    # the plate's part: on a shaft, less the shaft's constant stiffness k_ref - k_plate, which
    # the anchoring adds exactly)
    shift = se.pack(k_plate, np.zeros(gen.n)) - model.predict(zero)

    class _Anchored:
        def predict(self, c):
            return model.predict(c) + shift

    # stated to 3 significant digits: on a shaft the anchored form's errors carry the round-off
    # of adding the shaft's large constant stiffness back (1e-4 of freq_max_rel between solver
    # stacks, tests/builders_structures/test_reproducibility.py), which no statement needs (the
    # range-normalised RMSE leaves out the outputs constant to round-off, surrogates.errors)
    err_a = {k: float(f"{v:.3g}") for k, v in surrogates.errors(_Anchored(), test, scale).items()}
    model.meta.update(
        anchored_test_errors=err_a,
        stated_error=_up_to_3_digits(max(err["max_rel"], err_a["max_rel"])),
        stated_error_note="the largest held-out |y~ - y| / scale of the surrogate and of the "
                          "FMU's anchored form; scale = omega_i omega_j for k_ij (so it bounds "
                          "the relative change of k_ii and about half that of omega_i), "
                          "max ||f||_2 over the training set for f",
        basis=basis_note,
        ranges_note=basis.descriptions["ranges"], thermal_T_ref=float(basis.T_ref),
        reference_error=float(np.max(np.abs(k0 - k_plate) / np.outer(d, d))),
        reference_error_note="max |k~(0) - Phi^T K_plate Phi| / (omega_i omega_j): the FMU "
                             "anchors k(c) at the dataset's reference stiffness, k = k_ref + "
                             "k~(c) - k~(0), so c = 0 is the reference state exactly (k_ref = "
                             "Phi^T K_uu Phi, which on a shaft adds the unheated shaft's "
                             "stiffness to the plate's)",
        n_train=n_train + 1, seed_train=seed_train, seed_test=seed_test,
        geometric_fraction_max=float(np.max(np.abs(test.Y_geo) / scale)))
    info = {"seconds": time.perf_counter() - t0, "errors": err, "anchored_errors": err_a}
    return model, info


def _sub_body_dataset(b: dict, name: str, thermal: ThermalModel | None = None) -> SubBodyDataset:
    """The dataset of a displacement-driven sub-body (what
    ``fmus.slaves.structure.SubBodyStructure`` reads) from a sub-body basis ``b``
    (:func:`.structures.sub_body.sub_body_basis`): the free/restrained partition of K and M with
    the restrained DOFs as the root point's six coordinates (R), the basis on the free DOFs, its
    generalised frequencies, the root point and hinge axis (and the right-hand twin's, if the
    basis has one), and the free-DOF index of w at the tip chord's middle node (the tip
    deflection output), with the optional ``thermal`` model."""
    K, M, free, fixed, R = b["K"], b["M"], b["free"], b["fixed"], b["R"]
    model, phi_u = b["model"], b["phi_struct"][free]   # the structure's DOFs (sub_body)
    Kuu, Kur = K[free][:, free], K[free][:, fixed] @ R
    Muu, Mur = M[free][:, free], M[free][:, fixed] @ R
    Krr = R.T @ (K[fixed][:, fixed] @ R)
    Mrr = R.T @ (M[fixed][:, fixed] @ R)
    kgen = phi_u.T @ (Kuu @ phi_u)
    nd = plate.NDOF_NODE
    # a node of the tip chord at mid chord, to report the tip deflection normal to the surface
    tip = np.flatnonzero(np.isclose(model.nodes[:, 1], model.nodes[:, 1].max()))
    tip_node = int(tip[np.argmin(np.abs(model.nodes[tip, 0] - model.nodes[tip, 0].mean()))])
    w_dof = nd * tip_node + 2      # its plate DOF, and that DOF among the structure's DOFs
    if b.get("T_map") is not None:  # a fin on its shaft (sub_body_basis, root='shaft')
        w_dof = int(b["T_map"][[w_dof]].indices[0])
    tip_w = np.flatnonzero(free == w_dof)
    return SubBodyDataset(
        name=name,
        Kuu=Kuu.toarray(), Kur=np.asarray(Kur), Muu=Muu.toarray(), Mur=np.asarray(Mur),
        Krr=np.asarray(Krr), Mrr=np.asarray(Mrr), phi=phi_u,
        omega=np.sqrt(np.maximum(np.diag(kgen), 0.0)),
        zeta=np.full(phi_u.shape[1], CHOICES["modal_damping"][0]), root_point=b["p0"],
        hinge_axis=b["hinge_axis"], plate_to_body=b["E"], tip_w_index=int(tip_w[0]),
        mode_names=np.array(b["names"]), mirror_hinge_axis=b.get("mirror_hinge_axis"),
        thermal=thermal)


def ic3x_fin_dataset(path: Path, root: str = component_bases.CHOICES["fin_root"][0]) -> Path:
    """The IC3X fin sub-body with its thermoelastic surrogate: on its clamped root band
    (StructIc3xFin, ``root='band'``) or on its shaft (StructIc3xFinShaft, ``root='shaft'``)."""
    sur, basis, _ = ic3x_fin_thermal_surrogate(root)
    thermal = _thermal_model(sur, basis.names, {k: basis.descriptions[k] for k in basis.names})
    name = "ic3x_fin" if root == "band" else f"ic3x_fin_{root}"
    return _sub_body_dataset(ic3x_fin_basis(root=root), name, thermal).save(path)


def ic3x_fin_shaft_dataset(path: Path) -> Path:
    """The IC3X fin on its root shaft (StructIc3xFinShaft): :func:`ic3x_fin_dataset` with
    ``root='shaft'``."""
    return ic3x_fin_dataset(path, root="shaft")


def cruiser_elevon_dataset(path: Path) -> Path:
    """The cruiser's left elevon as a displacement-driven sub-body (StructCruiserElevon), on the
    basis its aero dataset carries (:func:`cruiser_surface_basis`); no thermal surrogate."""
    return _sub_body_dataset(cruiser_surface_basis("elevon_l"), "cruiser_elevon").save(path)


MAKERS = {"ic3x_body": ic3x_body_dataset, "ic3x_fin": ic3x_fin_dataset,
          "ic3x_fin_shaft": ic3x_fin_shaft_dataset,
          "cruiser_elevon": cruiser_elevon_dataset}


def resource_maker(name: str) -> Callable[[Path], None]:
    def make(folder: Path):
        MAKERS[name](Path(folder) / SubBodyDataset.FILE)  # (FreeBodyDataset's too)
    make.__name__ = f"make_structure_{name}"
    return make


def clear_caches():
    """Forget the bases and surrogates computed in this process (they are cached because the
    aero and structure datasets of one component share them)."""
    from .thermal_vehicle import fin
    component_bases.clear_caches()
    fin.clear_caches()        # the fin thermal ROM's basis, on which the surrogate is trained
    ic3x_fin_thermal_surrogate.cache_clear()


def _up_to_3_digits(x: float) -> float:
    """``x`` > 0 rounded up to 3 significant digits (a stated error bound stays a bound)."""
    import math
    step = 10.0 ** (math.floor(math.log10(x)) - 2)
    return float(f"{math.ceil(x / step - 1e-9) * step:.3g}")
