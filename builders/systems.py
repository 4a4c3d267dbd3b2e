"""The SSP systems of the vehicles, written to ``models_xml/`` by ``hsv build --models-xml``
(committed; a test fails when a fresh build differs). They are stated with vector connections
(:mod:`.system_builder`) and expanded against the FMUs' model descriptions, so a system always
matches the FMUs built with it; what is written is SSP's scalar connections.

``ic3x_rigid_glide``: the rigid IC3X, the 6-DOF body fed by the whole-vehicle aero FMU (loads
about the centre of gravity into load port 1); initial state: Mach 6 at 22.9 km in level flight
at the seed's cruise trim angle of attack, 2.3 deg (seed Figure 6.15); see :mod:`.ic3x_flight`.

Every IC3X system flies the terminal phase (or the end of the cruise that leads into it): the
mass properties are seed Table 5.3's reserve-fuel column (307 kg, CG 2.06 m, Ix 7.37,
Iy = Iz 338 kg m^2; ``IC3X_MASS_TERMINAL``, ``IC3X_CG_TERMINAL``), as in the seed, whose cruise
burns all non-reserve fuel (6.2.2) and whose terminal phase keeps the mass (6.2.7). The
aeroelastic systems start from the rigid trim of that vehicle (``TRIM_TERMINAL``).
"""
from __future__ import annotations

import math
from pathlib import Path

from hsv_cosim.fmus.physics.atmosphere import us1976
from hsv_cosim.master import ssp  # the master's SSP writer: one implementation of the format

from .aero_datasets import DATASETS as AERO_DATASETS
from .component_bases import vehicle_mesh
from .geometry import cruiser, ic3x
from .structures.beam import CRUISER_FUSELAGE
from .ic3x_flight import CRUISE, IC3X_CG_TERMINAL, IC3X_MASS_TERMINAL, TRIM_TERMINAL
from .system_builder import SystemBuilder, blocks, load_model_descriptions

#: the flight condition the 6-DOF body hands to every aero FMU
FLIGHT = ("Mach", "p_inf", "T_inf", "rho_inf", "alpha", "beta", "omega_b")
FIN_ROLL = {f: a - ic3x.FIN_ANGLES["x"]["fin1"] for f, a in ic3x.FIN_ANGLES["x"].items()}


def _level_flight(alpha_deg: float) -> dict:
    """The 6-DOF body's parameters: reserve fuel (the terminal phase's mass), the WGS-84
    rotating Earth with J2 (the body's default ``earth_model`` 2), level flight at the cruise Mach number and altitude, pitched up by
    ``alpha_deg``."""
    V = CRUISE["mach"] * us1976(CRUISE["alt0"]).a
    a = math.radians(alpha_deg)
    return {**IC3X_MASS_TERMINAL, "earth_model": 2, "lat0": 0.0, "lon0": 0.0,
            "alt0": CRUISE["alt0"], "euler0[2]": a, "v_b0[1]": V * math.cos(a),
            "v_b0[3]": V * math.sin(a)}


#: the aero FMUs' moment reference point: the terminal-phase CG
_CG_REF = {f"x_ref[{i + 1}]": IC3X_CG_TERMINAL[i] for i in range(3)}


def _feed_flight(b: SystemBuilder, aero: str) -> None:
    for name in FLIGHT:
        b.connect(f"body.{name}", f"{aero}.{name}")


def ic3x_rigid_glide(models_xml: Path) -> ssp.System:
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroIc3xVehicle"))
    b = SystemBuilder("ic3x_rigid_glide", "Rigid IC3X: 6-DOF body and whole-vehicle "
                                          "shock-expansion aero, Mach 6 at 22.9 km")
    b.add("body", mds["SixDofBody"], _level_flight(CRUISE["alpha_deg"]))
    b.add("aero", mds["AeroIc3xVehicle"], dict(_CG_REF, method=1))
    _feed_flight(b, "aero")
    b.connect("aero.F", "body.F1")
    b.connect("aero.M", "body.M1")
    return b.system(0.0, 3.0, 0.002, connector_order="use")


def ic3x_rigid_autopilot(models_xml: Path) -> ssp.System:
    """:func:`ic3x_rigid_glide` with the pitch autopilot (AutopilotIc3x) commanding the fins:
    the body's alpha and pitch rate in, and its dynamic pressure and airspeed for the gain
    schedule, the four fin deflections to the aero FMU; the alpha command and the trim
    feed-forward are the scenario's."""
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroIc3xVehicle", "AutopilotIc3x"))
    b = SystemBuilder("ic3x_rigid_autopilot", "Rigid IC3X with its alpha-tracking autopilot: "
                                              "6-DOF body, whole-vehicle shock-expansion aero, "
                                              "pitch autopilot on the fins, Mach 6 at 22.9 km")
    _add_rigid_autopilot(b, mds, _level_flight(CRUISE["alpha_deg"]))
    return b.system(0.0, 3.0, 0.002, connector_order="use")


def _add_rigid_autopilot(b: SystemBuilder, mds: dict, body: dict,
                         autopilot: dict | None = None) -> None:
    """The body (``body``: its parameters), the whole-vehicle aero and the autopilot
    (``autopilot``: its parameters) of :func:`ic3x_rigid_autopilot` added to ``b``."""
    b.add("body", mds["SixDofBody"], body)
    b.add("aero", mds["AeroIc3xVehicle"], dict(_CG_REF, method=1))
    b.add("autopilot", mds["AutopilotIc3x"], autopilot)
    _feed_flight(b, "aero")
    b.connect("aero.F", "body.F1")
    b.connect("aero.M", "body.M1")
    _feed_autopilot(b, "aero")


#: the body's outputs the autopilot takes: alpha and pitch rate, and the flight condition its
#: gains are scheduled on (dynamic pressure, airspeed)
AUTOPILOT_INPUTS = (("alpha", "alpha"), ("omega_b[2]", "q"), ("qbar", "qbar"), ("V", "V"))


def _feed_autopilot(b: SystemBuilder, fin_aero: str) -> None:
    """The autopilot's inputs from the body; its fin deflections and rates to ``fin_aero``."""
    for src, dst in AUTOPILOT_INPUTS:
        b.connect(f"body.{src}", f"autopilot.{dst}")
    b.connect("autopilot.delta", f"{fin_aero}.delta")
    b.connect("autopilot.delta_dot", f"{fin_aero}.delta_dot")


def ic3x_terminal_rigid(models_xml: Path) -> ssp.System:
    """The rigid IC3X flying the optimised terminal phase (issue 16 item 3): the 6-DOF body
    (reserve-fuel mass, the optimiser's round non-rotating Earth), the whole-vehicle aero, the
    autopilot tracking the optimised alpha schedule on the fins, and the inlet's extra drag
    (InletDrag: the seed's factor 1.5 on the aero FMU's drag, as the trajectory's polars apply
    it) into load port 2 at the CG. The body and the autopilot's feed-forward start where the
    committed start fragment (:mod:`.trajectory.terminal_start`) says; the schedule and the
    window are the scenario's (models_xml/scenarios/ic3x_terminal_rigid.toml); the default
    experiment stops at the optimiser's final time."""
    from .trajectory.terminal_start import committed_start
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroIc3xVehicle", "AutopilotIc3x",
                                               "InletDrag"))
    start = committed_start()
    b = SystemBuilder("ic3x_terminal_rigid", "Rigid IC3X in its optimised terminal phase: 6-DOF "
                                             "body, whole-vehicle aero with the inlet's extra "
                                             "drag, alpha-tracking autopilot; Mach 6 at 22.9 km "
                                             "to the ground")
    of = {c: {k.partition(".")[2]: v for k, v in start["initial"].items()
              if k.startswith(c + ".")} for c in ("body", "autopilot")}
    _add_rigid_autopilot(b, mds, {**IC3X_MASS_TERMINAL, **of["body"]}, of["autopilot"])
    b.add("inlet", mds["InletDrag"])
    b.connect("aero.F", "inlet.F_aero")
    b.connect("body.alpha", "inlet.alpha")
    b.connect("body.beta", "inlet.beta")
    b.connect("inlet.F", "body.F2")
    return b.system(0.0, round(start["trajectory"]["time_s"], 2), 0.02, connector_order="use")


def ic3x_aeroelastic(models_xml: Path) -> ssp.System:
    """The IC3X partitioned as the seed does (section 6.2, Table 4.1): the 6-DOF body with the
    body aero FMU and the body's free modes (StructIc3xBody) as the main body, and the four fins as
    displacement-driven sub-bodies (StructIc3xFin, rolled to each fin) each with its aero FMU.
    The fins' loads reach the 6-DOF body and the body's modes through their interface forces at
    the fin roots (6-DOF load ports 3-6 at the root points), in the force-summation form (the
    fin aero's generalised forces on its root-motion shapes give the loads' resultant exactly);
    the fin aero sees each fin's elastic modes and its rigid motion with the body's elastic
    deformation at the root; port 2 carries the thrust."""
    mds = load_model_descriptions(models_xml, AEROELASTIC_FMUS)
    b = SystemBuilder("ic3x_aeroelastic", "IC3X partitioned: 6-DOF body, body aero and free "
                                          "body modes as the main body; four fins as "
                                          "displacement-driven sub-bodies with their aero")
    _add_aeroelastic(b, mds)
    return b.system(0.0, 2.0, 0.001)


AEROELASTIC_FMUS = ("SixDofBody", "AeroIc3xBody", "AeroIc3xFin", "StructIc3xBody",
                    "StructIc3xFin")


def ic3x_aeroelastic_finset(models_xml: Path) -> ssp.System:
    """:func:`ic3x_aeroelastic` for speed (issue 13), the system of the README's aeroelastic
    doublet: the four fins' aero in one FMU, ``aero_fins`` (AeroIc3xFinSet: the four fins
    stacked and evaluated together; fin k's variables are ``eta{k}``, ``Q{k}``, ``delta[k]``,
    ...), the same physics in one instance instead of four; and the body aero on its coarse mesh
    level (AeroIc3xBodyCoarse, 3,696 panels, 0.3x the time of the 14,240 of AeroIc3xBody; its
    force and moment error against the refined limit in its dataset: F_x 1.7 %, F_z 0.49 %,
    M_y 1.2 %, the fine level's 0.62, 0.17, 0.41 %)."""
    mds = load_model_descriptions(models_xml, tuple(
        {"AeroIc3xFin": "AeroIc3xFinSet", "AeroIc3xBody": "AeroIc3xBodyCoarse"}.get(n, n)
        for n in AEROELASTIC_FMUS))
    b = SystemBuilder("ic3x_aeroelastic_finset", "IC3X partitioned as ic3x_aeroelastic, the "
                                                 "four fins' aero in one fin-set FMU, the body "
                                                 "aero on its coarse mesh level")
    _add_aeroelastic(b, mds, fin_set=True, body_aero="AeroIc3xBodyCoarse")
    return b.system(0.0, 2.0, 0.001)


#: the FMUs of :func:`ic3x_aeroelastic_finset_shaft`: the fins on their root shafts
SHAFT_FMUS = ("SixDofBody", "AeroIc3xBodyCoarse", "AeroIc3xFinSetShaft", "StructIc3xBody",
              "StructIc3xFinShaft")


def ic3x_aeroelastic_finset_shaft(models_xml: Path) -> ssp.System:
    """:func:`ic3x_aeroelastic_finset` with the fins on their carbon-carbon root shafts (seed
    5.2.1; StructIc3xFinShaft, AeroIc3xFinSetShaft: the fixed-interface modes below 200 Hz of
    the fin on its shaft, 19.0, 23.0, 29.0, 129 Hz, where the clamped band's first is 385 Hz;
    builders/component_bases.py CHOICES 'fin_root'). The same components, names and
    connections: only the fin FMUs and their number of modes differ. Not in :data:`SYSTEMS`
    (no committed .ssd): on their shafts our fins flutter at the cruise's dynamic pressure
    (tests/benchmarks/fin_shaft_flutter.py); the doublet's variant on it is made by
    tests/benchmarks/doublet_variants.py shaft_fins."""
    mds = load_model_descriptions(models_xml, SHAFT_FMUS)
    mds["AeroIc3xFinSet"], mds["StructIc3xFin"] = (mds.pop("AeroIc3xFinSetShaft"),
                                                   mds.pop("StructIc3xFinShaft"))
    b = SystemBuilder("ic3x_aeroelastic_finset_shaft",
                      "IC3X partitioned as ic3x_aeroelastic_finset, the fins on their root "
                      "shafts")
    _add_aeroelastic(b, mds, fin_set=True, body_aero="AeroIc3xBodyCoarse")
    return b.system(0.0, 2.0, 0.001)


def _add_aeroelastic(b: SystemBuilder, mds: dict, fin_set: bool = False,
                     body_aero: str = "AeroIc3xBody") -> dict:
    """The components and connections of :func:`ic3x_aeroelastic` added to ``b``; ``fin_set``:
    the fins' aero as the one component ``aero_fins`` (AeroIc3xFinSet); ``body_aero``: the
    body aero FMU (a mesh level); ``mds['StructIc3xFin']``, ``mds['AeroIc3xFin[Set]']``: the fin
    FMUs' model descriptions (the clamped fin's, or the fin's on its shaft). Returns each fin's
    aero: ``{fin: (component, suffix of its per-fin variables)}``."""
    fins = list(FIN_ROLL)
    body = _level_flight(TRIM_TERMINAL["alpha_deg"])
    for k, f in enumerate(fins):  # application points of the fin loads (ports 3-6), from the CG
        root = _fin_root(f)
        body.update({f"r{k + 3}[{i + 1}]": float(root[i] - IC3X_CG_TERMINAL[i])
                     for i in range(3)})
    ref = _CG_REF
    b.add("body", mds["SixDofBody"], body)
    b.add("aero", mds[body_aero], dict(ref, method=1))
    b.add("struct", mds["StructIc3xBody"])
    for f in fins:
        if not fin_set:
            b.add(f"aero_{f}", mds["AeroIc3xFin"], dict(ref, method=1, mount_roll=FIN_ROLL[f]))
        b.add(f"struct_{f}", mds["StructIc3xFin"], {"mount_roll": FIN_ROLL[f],
                                                     "interface_force": 2})
    if fin_set:
        b.add("aero_fins", mds["AeroIc3xFinSet"], dict(ref, method=1, **{
            f"mount_roll[{k + 1}]": FIN_ROLL[f] for k, f in enumerate(fins)}))
    # each fin's aero: the component and the suffix of its per-fin variables
    fin_aero = {f: ("aero_fins", str(k + 1)) if fin_set else (f"aero_{f}", "")
                for k, f in enumerate(fins)}
    # the fin aero's shapes: the fin's modes, then its root translation and rotation (the
    # constraint modes U x_r of 2.117, builders.aero_datasets)
    sf = "struct_fin1"
    modes, root_u, root_theta = blocks(b.size(sf, "d"), b.size(sf, "u_r"), b.size(sf, "theta_r"))
    n_shapes = b.size(fin_aero["fin1"][0], "eta" + fin_aero["fin1"][1])
    if n_shapes != b.size(sf, "d") + b.size(sf, "u_r") + b.size(sf, "theta_r"):
        raise ValueError(f"AeroIc3xFin has {n_shapes} shapes, StructIc3xFin {b.size(sf, 'd')} "
                         "modes: the aero dataset must carry the fin basis and then its six "
                         "root-motion shapes (builders.aero_datasets)")
    for aero in ["aero"] + list(dict.fromkeys(a for a, _ in fin_aero.values())):
        _feed_flight(b, aero)
    b.connect("aero.F", "body.F1")
    b.connect("aero.M", "body.M1")
    b.connect("aero.Q", "struct.Q")
    b.connect("struct.eta", "aero.eta")
    b.connect("struct.eta_dot", "aero.eta_dot")
    for k, f in enumerate(fins):
        (af, n), sf, att, port = fin_aero[f], f"struct_{f}", f"att{k + 1}", k + 3
        b.connect(f"{af}.Q{n}{modes}", f"{sf}.Q")
        b.connect(f"{sf}.d", f"{af}.eta{n}{modes}")
        b.connect(f"{sf}.d_dot", f"{af}.eta_dot{n}{modes}")
        # the fin's rigid motion with the body's elastic deformation at its root, and the
        # loads' resultant about the root, f_r = U^T F, for the force-summation interface force
        for shapes, q, ext in ((root_u, "u", "F_ext_root"), (root_theta, "theta", "M_ext_root")):
            b.connect_elementwise((f"{sf}.{q}_r", f"{af}.eta{n}{shapes}"),
                                  (f"{sf}.{q}_dot_r", f"{af}.eta_dot{n}{shapes}"),
                                  (f"{af}.Q{n}{shapes}", f"{sf}.{ext}"))
        for src, dst in (("u", "u_root"), ("theta", "theta_root"), ("u_dot", "u_root_dot"),
                         ("theta_dot", "theta_root_dot")):
            b.connect(f"struct.{src}_{att}", f"{sf}.{dst}")
        b.connect(f"{sf}.F_root", f"struct.F_{att}")
        b.connect(f"{sf}.M_root", f"struct.M_{att}")
        b.connect(f"{sf}.F_root", f"body.F{port}")
        b.connect(f"{sf}.M_root", f"body.M{port}")
    return fin_aero


def ic3x_aerothermoelastic(models_xml: Path) -> ssp.System:
    """The aeroelastic IC3X of :func:`ic3x_aeroelastic` with its aerothermal loop (seed 4.3.4,
    6.2.4): a heating FMU on the station edge conditions of the body aero and of each fin's aero
    (HeatIc3xBody, HeatIc3xFin), fed with the freestream of the 6-DOF body and the wall
    temperatures of its thermal ROM (ThermalIc3xBody, ThermalIc3xFin per fin), whose station heat
    fluxes drive it; the thermal ROMs' mode coordinates are the structures' thermal inputs
    ``c`` (their POD modes are the structures' thermal modes, about the structures' reference
    temperature: builders/thermal_vehicle). The thermal ROMs start from the end of the 520 s
    cruise (their datasets' ``a_init``). Which components are stepped at which rate is the
    scenario's plan (the thermal window a multiple of the aeroelastic one)."""
    mds = load_model_descriptions(models_xml, AEROELASTIC_FMUS + AEROTHERMAL_FMUS)
    b = SystemBuilder("ic3x_aerothermoelastic",
                      "IC3X partitioned and heated: the aeroelastic IC3X with heating and "
                      "thermal ROMs of the body and the four fins")
    _add_aerothermal(b, mds, _add_aeroelastic(b, mds))
    return b.system(0.0, 2.0, 0.01)


AEROTHERMAL_FMUS = ("HeatIc3xBody", "HeatIc3xFin", "ThermalIc3xBody", "ThermalIc3xFin")


def _add_aerothermal(b: SystemBuilder, mds: dict, fin_aero: dict) -> None:
    """The heating FMUs and thermal ROMs of :func:`ic3x_aerothermoelastic` added to ``b``, on
    the edge conditions of the body aero ``aero`` and of each fin's aero ``fin_aero[fin]``
    (component, suffix of its per-fin variables: :func:`_add_aeroelastic`)."""
    for part, (aero, n), struct, heating, rom in (
            [("body", ("aero", ""), "struct", "HeatIc3xBody", "ThermalIc3xBody")]
            + [(f, fin_aero[f], f"struct_{f}", "HeatIc3xFin", "ThermalIc3xFin")
               for f in FIN_ROLL]):
        heat, therm = f"heat_{part}", f"therm_{part}"
        b.add(heat, mds[heating])
        b.add(therm, mds[rom])
        for edge in ("p_e", "T_e", "M_e", "V_e"):
            b.connect(f"{aero}.{edge}{n}", f"{heat}.{edge}")
        for src, dst in (("p_inf", "p_inf"), ("T_inf", "T_inf"), ("V", "V_inf")):
            b.connect(f"body.{src}", f"{heat}.{dst}")
        b.connect(f"{heat}.q_w", f"{therm}.q")   # the net flux: convection less radiation
        b.connect(f"{therm}.T_wall", f"{heat}.T_w")
        b.connect(f"{therm}.a", f"{struct}.c")


#: the FMUs of :func:`ic3x_terminal`: the aerothermoelastic IC3X with the coarse body mesh and
#: the fin set, the autopilot and the scramjet
TERMINAL_FMUS = ("SixDofBody", "AeroIc3xBodyCoarse", "AeroIc3xFinSet", "StructIc3xBody",
                 "StructIc3xFin") + AEROTHERMAL_FMUS + ("AutopilotIc3x", "PropIc3x")


def ic3x_terminal(models_xml: Path) -> ssp.System:
    """The IC3X terminal phase with all six disciplines (seed 6.2, 6.4; issue 16): the
    aerothermoelastic IC3X of :func:`ic3x_aerothermoelastic` (6-DOF body, body aero with the
    body's free modes, the four fins as displacement-driven sub-bodies whose stiffness follows
    their thermal ROMs, heating and thermal ROMs of body and fins), flown by the alpha-tracking
    autopilot (AutopilotIc3x: the body's alpha, pitch rate, dynamic pressure and airspeed in,
    its gains scheduled on the last two; the four fin deflections and rates to the fin aero),
    with the scramjet (PropIc3x, load port 2) on the body's freestream.

    For speed the body aero is the coarse mesh level, AeroIc3xBodyCoarse (3,696 panels, 0.31x
    the time of the 14,240-panel AeroIc3xBody; force error against the refined limit at Mach 6:
    F_x 1.7 %, F_z 0.49 %, M_y 1.2 %, builders/aero_datasets.py), and the four fins' aero is one
    AeroIc3xFinSet (equal to four AeroIc3xFin to 1e-12, one FMU call instead of four).
    Measured in the default scenario (1 s, 431 wall s per simulated s on the loaded 2-core
    machine): the coarse body aero 50 wall s per simulated s, the fin set 127.

    The scramjet's fuel equivalence ratio is the scenario's: the terminal phase is unpowered
    (seed 6.2.7: "the propulsion system is inactive"; 6.3.6: "unpropelled"), so the scenarios
    set ``prop.phi`` to 0 and the FMU gives the drag of the unfuelled flow path (1.07 kN at
    Mach 6 and -4 deg). That is the inlet drag that the trajectory optimiser represents by its
    factor 1.5 on the aero drag coefficient (seed 6.2.3; builders/trajectory/polars.py,
    INLET_DRAG_FACTOR): no FMU of this system applies that factor, so the inlet is counted once
    (adding the factor as a force too would count it twice)."""
    mds = load_model_descriptions(models_xml, TERMINAL_FMUS)
    b = SystemBuilder("ic3x_terminal", "IC3X terminal phase, all six disciplines: 6-DOF body, "
                                       "body and fin aero, body modes and fin sub-bodies, "
                                       "heating and thermal ROMs, autopilot, scramjet")
    fin_aero = _add_aeroelastic(b, mds, fin_set=True, body_aero="AeroIc3xBodyCoarse")
    _add_aerothermal(b, mds, fin_aero)
    b.add("autopilot", mds["AutopilotIc3x"])
    _feed_autopilot(b, "aero_fins")
    b.add("prop", mds["PropIc3x"])
    for name in ("Mach", "p_inf", "T_inf", "alpha"):
        b.connect(f"body.{name}", f"prop.{name}")
    b.connect("prop.F", "body.F2")
    b.connect("prop.M", "body.M2")
    return b.system(0.0, 37.5, 0.01)


def _fin_root(fin: str):
    mesh = ic3x.ic3x_mesh(2000)
    return mesh.hinges[fin][0]


def _cruiser_mass() -> dict:
    """The AFRL cruiser's mass properties from seed Table 5.1 (:data:`.structures.beam.
    CRUISER_FUSELAGE`): two uniform 15.2 m halves (838 and 1250 kg/m), mass 31,738 kg, CG 16.70
    m aft of the nose; Iyy the halves' line masses about the CG, Izz = Iyy (the table's beams
    carry no width), Ixx the table's 3280 kg m^2/m over the length. The 6-DOF parameters and the
    CG in body axes from the nose: x from the halves, z the geometry's estimate (mid-height of
    the section, :func:`.geometry.cruiser.centre_of_gravity`), the point about which the
    propulsion FMU's lever arms and the aero datasets' moments are taken."""
    f = CRUISER_FUSELAGE
    halves = [(f["mu_fore"] * f["L_fore"], f["L_fore"] / 2, f["L_fore"]),
              (f["mu_aft"] * f["L_aft"], f["L_fore"] + f["L_aft"] / 2, f["L_aft"])]
    mass = sum(m for m, _, _ in halves)
    x_cg = sum(m * x for m, x, _ in halves) / mass
    iyy = sum(m * (length ** 2 / 12 + (x - x_cg) ** 2) for m, x, length in halves)
    ixx = f["Ix"] * (f["L_fore"] + f["L_aft"])
    return {"mass": mass, "Ixx": ixx, "Iyy": iyy, "Izz": iyy,
            "cg": (-x_cg, 0.0, cruiser.centre_of_gravity()[2])}


#: the cruiser's flight condition, seed Table 6.1: Mach 6 at 26 km
CRUISER_CRUISE = {"alt0": 26000.0, "mach": 6.0, "alpha_deg": 2.0}
#: the cruiser's four all-movable surfaces: component name, aero FMU, mirror_y
CRUISER_SURFACES = (("elevon_l", "AeroCruiserElevon", False),
                    ("elevon_r", "AeroCruiserElevon", True),
                    ("rudder_l", "AeroCruiserRudder", False),
                    ("rudder_r", "AeroCruiserRudder", True))


def _add_cruiser_body(b: SystemBuilder, mds: dict, body_extra: dict | None = None) -> dict:
    """The cruiser's 6-DOF body (Table 5.1 mass, level flight at Mach 6, 26 km) and its
    scramjet (PropCruiser, load port 2, its equivalence ratio the scenario's); returns the
    aero FMUs' moment reference (the CG)."""
    m = _cruiser_mass()
    V = CRUISER_CRUISE["mach"] * us1976(CRUISER_CRUISE["alt0"]).a
    a = math.radians(CRUISER_CRUISE["alpha_deg"])
    body = {k: m[k] for k in ("mass", "Ixx", "Iyy", "Izz")}
    body.update({"earth_model": 2, "lat0": 0.0, "lon0": 0.0, "alt0": CRUISER_CRUISE["alt0"],
                 "euler0[2]": a, "v_b0[1]": V * math.cos(a), "v_b0[3]": V * math.sin(a)},
                **(body_extra or {}))
    b.add("body", mds["SixDofBody"], body)
    b.add("prop", mds["PropCruiser"])
    for name in ("Mach", "p_inf", "T_inf", "alpha"):
        b.connect(f"body.{name}", f"prop.{name}")
    b.connect("prop.F", "body.F2")
    b.connect("prop.M", "body.M2")
    return {f"x_ref[{i + 1}]": m["cg"][i] for i in range(3)}


def cruiser_monolithic(models_xml: Path) -> ssp.System:
    """The AFRL cruiser monolithic (seed 6.1.2): the 6-DOF body with one whole-vehicle aero FMU
    (AeroCruiserVehicle, load port 1; its four surfaces rigid, deflected by ``aero.delta``:
    elevon_l, elevon_r, rudder_l, rudder_r) and the scramjet (port 2). The vehicle dataset
    carries no fuselage modes: this is the rigid monolithic vehicle (the flexible one:
    :func:`cruiser_monolithic_flexible`)."""
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroCruiserVehicle",
                                               "PropCruiser"))
    b = SystemBuilder("cruiser_monolithic", "AFRL cruiser monolithic: 6-DOF body, whole-vehicle "
                                            "aero, scramjet; Mach 6 at 26 km")
    _add_whole_vehicle(b, mds, "AeroCruiserVehicle")
    return b.system(0.0, 3.0, 0.001, connector_order="use")


def _add_whole_vehicle(b: SystemBuilder, mds, aero_fmu: str):
    """The monolithic cruisers' common part: the 6-DOF body (with the scramjet on port 2) and
    the whole-vehicle aero FMU ``aero_fmu`` as ``aero`` on load port 1, fed the flight state."""
    ref = _add_cruiser_body(b, mds)
    b.add("aero", mds[aero_fmu], dict(ref, method=1))
    _feed_flight(b, "aero")
    b.connect("aero.F", "body.F1")
    b.connect("aero.M", "body.M1")


def cruiser_monolithic_flexible(models_xml: Path) -> ssp.System:
    """The flexible AFRL cruiser monolithic, as the seed builds it (6.1.1-6.1.2): one
    whole-vehicle aero dataset deformed by the fuselage's three elastic modes
    (AeroCruiserVehicleFlexible; its surfaces rigid, carried by the fuselage at their stations)
    and the fuselage's free modes (StructCruiserFuselage) under that FMU's generalised forces,
    with the 6-DOF body and the scramjet of :func:`cruiser_monolithic`."""
    from .cruiser_fuselage import add_fuselage
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroCruiserVehicleFlexible",
                                               "PropCruiser", "StructCruiserFuselage"))
    b = SystemBuilder("cruiser_monolithic_flexible", "AFRL cruiser monolithic, flexible: 6-DOF "
                                                     "body, whole-vehicle aero in the fuselage "
                                                     "modes, fuselage structure, scramjet; Mach "
                                                     "6 at 26 km")
    _add_whole_vehicle(b, mds, "AeroCruiserVehicleFlexible")
    add_fuselage(b, mds)
    return b.system(0.0, 3.0, 0.001)


def cruiser_partitioned(models_xml: Path) -> ssp.System:
    """The AFRL cruiser partitioned (seed 6.1.1): the 6-DOF body with the fuselage aero
    (AeroCruiserBody, port 1) and the scramjet (port 2); the two elevons as displacement-driven
    sub-bodies (StructCruiserElevon, the right one by ``mirror_y``) with their aero, their
    interface loads (force summation) into ports 3-4 at the hinge points; the fuselage an
    elastic free main body (StructCruiserFuselage, its three modes in the fuselage aero,
    :mod:`.cruiser_fuselage`), the elevons mounted on it (their roots move with its elastic
    motion, their interface loads drive it); the two rudders rigid (no rudder structure FMU),
    their aero loads about their hinge points into ports 5-6 there and onto the fuselage."""
    return _cruiser_partitioned(models_xml, flexible=True)


def cruiser_partitioned_rigid(models_xml: Path) -> ssp.System:
    """:func:`cruiser_partitioned` with rigid elevons (the seed's rigid partitioned vehicle,
    6.1.1): the same aero FMUs, panels and moment reference, no elevon structures; each
    surface's aero loads about the CG straight into its body port (3-6), as the rudders'. Its
    trim against the rigid monolithic vehicle's isolates the partition of the panels into
    separate aero datasets."""
    return _cruiser_partitioned(models_xml, flexible=False)


def cruiser_partitioned_rigid_surfaces(models_xml: Path) -> ssp.System:
    """:func:`cruiser_partitioned` with all four surfaces rigid on the elastic fuselage: the
    seed's flexible comparison (6.1: "to allow each model to have the same number of elastic
    degrees of freedom, the lifting surfaces are assumed rigid"), the partitioned twin of
    :func:`cruiser_monolithic_flexible` with the same three elastic DOFs. Each surface's aero
    loads about its hinge point into its body port there and onto the fuselage; the surfaces do
    not follow the fuselage's elastic motion (seed 6.1.1: "the partitioned solution control
    surfaces do not deform with the fuselage")."""
    return _cruiser_partitioned(models_xml, flexible=False, fuselage=True)


_PARTITIONED = {  # (elevon sub-bodies, elastic fuselage): system name, description
    (True, True): ("cruiser_partitioned", "AFRL cruiser partitioned: 6-DOF body, fuselage aero "
                   "and free modes, scramjet; elevons as sub-bodies with their aero; rigid "
                   "rudders; Mach 6 at 26 km"),
    (False, False): ("cruiser_partitioned_rigid", "AFRL cruiser partitioned, rigid: 6-DOF body, "
                     "fuselage aero, scramjet; rigid elevons and rudders with their aero; Mach 6 "
                     "at 26 km"),
    (False, True): ("cruiser_partitioned_rigid_surfaces", "AFRL cruiser partitioned: 6-DOF "
                    "body, fuselage aero and free modes, scramjet; rigid elevons and rudders "
                    "with their aero; Mach 6 at 26 km"),
}


def _cruiser_partitioned(models_xml: Path, flexible: bool, fuselage: bool | None = None
                         ) -> ssp.System:
    """The partitioned cruiser: ``flexible`` the elevons as sub-bodies, else rigid;
    ``fuselage`` (default: ``flexible``) the elastic fuselage (StructCruiserFuselage) as the
    main body, the surfaces' loads on it at their hinge points."""
    from . import cruiser_fuselage as fus
    fuselage = flexible if fuselage is None else fuselage
    mds = load_model_descriptions(models_xml, ("SixDofBody", "AeroCruiserBody", "PropCruiser",
                                               "AeroCruiserElevon", "AeroCruiserRudder")
                                  + (("StructCruiserElevon",) if flexible else ())
                                  + (("StructCruiserFuselage",) if fuselage else ()))
    ports, hinges = {}, {}
    if flexible or fuselage:  # every surface's loads act at its hinge point
        cg = _cruiser_mass()["cg"]
        mesh = vehicle_mesh("cruiser", AERO_DATASETS["cruiser_vehicle"].n_panels)
        for k, (surf, _, _) in enumerate(CRUISER_SURFACES):
            hinges[surf] = root = mesh.hinges[surf][0]
            ports.update({f"r{k + 3}[{i + 1}]": float(root[i] - cg[i]) for i in range(3)})
    b = SystemBuilder(*_PARTITIONED[(flexible, fuselage)])
    ref = _add_cruiser_body(b, mds, ports)
    b.add("aero", mds["AeroCruiserBody"], dict(ref, method=1))
    _feed_flight(b, "aero")
    b.connect("aero.F", "body.F1")
    b.connect("aero.M", "body.M1")
    if fuselage:
        fus.add_fuselage(b, mds)
    for k, (surf, aero_fmu, mirror) in enumerate(CRUISER_SURFACES):
        af = f"aero_{surf}"
        sub_body = flexible and k < 2
        # a rigid surface at its own port's point: moments about its hinge
        at = ({f"x_ref[{i + 1}]": float(hinges[surf][i]) for i in range(3)}
              if hinges and not sub_body else ref)
        b.add(af, mds[aero_fmu], dict(at, method=1, mirror_y=mirror))
        _feed_flight(b, af)
        if not sub_body:   # rigid surface: its loads into the body (and fuselage)
            b.connect(f"{af}.F", f"body.F{k + 3}")
            b.connect(f"{af}.M", f"body.M{k + 3}")
            if fuselage:
                fus.load_rigid_surface(b, surf, af)
            continue
        sf = f"struct_{surf}"
        b.add(sf, mds["StructCruiserElevon"], {"mirror_y": mirror, "interface_force": 2})
        modes, root_u, root_theta = blocks(b.size(sf, "d"), b.size(sf, "u_r"),
                                           b.size(sf, "theta_r"))
        b.connect(f"{af}.Q{modes}", f"{sf}.Q")
        b.connect(f"{sf}.d", f"{af}.eta{modes}")
        b.connect(f"{sf}.d_dot", f"{af}.eta_dot{modes}")
        for shapes, q, ext in ((root_u, "u", "F_ext_root"), (root_theta, "theta", "M_ext_root")):
            b.connect_elementwise((f"{sf}.{q}_r", f"{af}.eta{shapes}"),
                                  (f"{sf}.{q}_dot_r", f"{af}.eta_dot{shapes}"),
                                  (f"{af}.Q{shapes}", f"{sf}.{ext}"))
        b.connect(f"{sf}.F_root", f"body.F{k + 3}")
        b.connect(f"{sf}.M_root", f"body.M{k + 3}")
        if fuselage:
            fus.mount_sub_body(b, surf, sf)
    return b.system(0.0, 3.0, 0.001)


def _panel_flutter(models_xml: Path, name: str, support: str, suffix: str) -> ssp.System:
    """The 2-D flutter panel strip: third-order piston theory (``method`` 2) on the panel's
    in-vacuo modes, Q to the structure and its eta, eta_dot back; the structure starts from its
    modal start parameters eta0, eta_dot0 (``static_start`` off: a static deflection under the
    first step's loads would be a different start from the one ``hsv linearize`` sets). The
    flow condition is the scenario's (models_xml/scenarios/panel_flutter_*.toml)."""
    aero, struct = f"AeroFlutterPanel{suffix}", f"StructFlutterPanel{suffix}"
    mds = load_model_descriptions(models_xml, (aero, struct))
    b = SystemBuilder(name, f"A 2-D {support} flutter panel strip: piston theory on its "
                            "in-vacuo modes")
    b.add("aero", mds[aero], {"method": 2})
    b.add("panel", mds[struct], {"static_start": False})
    for src, dst in [("aero.Q", "panel.Q"), ("panel.eta", "aero.eta"),
                     ("panel.eta_dot", "aero.eta_dot")]:
        b.connect(src, dst)
    return b.system(0.0, 0.1, 2.5e-4)


def cruiser_elevon_heating(models_xml: Path) -> ssp.System:
    """The heated control surface of seed 6.1.3, its thermal side: the clamped elevon's aero
    (rigid, undeflected) hands its station edge conditions to the heating, whose net fluxes
    drive the thermal ROM, whose wall temperatures return to the heating. The flight condition
    (10 km, the Mach number, V_inf with it) is the scenario's
    (models_xml/scenarios/cruiser_elevon_heating.toml)."""
    mds = load_model_descriptions(models_xml, ("AeroCruiserElevonClamped", "HeatCruiserElevon",
                                               "ThermalCruiserElevon"))
    b = SystemBuilder("cruiser_elevon_heating", "The AFRL cruiser's control surface heated in "
                                                "flight: aero edge conditions, Eckert heating, "
                                                "POD thermal ROM")
    b.add("aero", mds["AeroCruiserElevonClamped"])
    b.add("heat", mds["HeatCruiserElevon"])
    b.add("thermal", mds["ThermalCruiserElevon"])
    for edge in ("p_e", "T_e", "M_e", "V_e"):
        b.connect(f"aero.{edge}", f"heat.{edge}")
    b.connect("heat.q_w", "thermal.q")   # the net flux: convection less radiation
    b.connect("thermal.T_wall", "heat.T_w")
    return b.system(0.0, 150.0, 0.1)


def cruiser_elevon_flutter(models_xml: Path) -> ssp.System:
    """The heated control surface of seed 6.1.3, its aeroelastic side: the clamped elevon's
    aero on its 15 modes, Q to the thermoelastic structure and its eta, eta_dot back (as the
    flutter panels, :func:`_panel_flutter`); the structure's thermal coordinates c are left
    open, set by the scenario (``hsv heated-flutter`` sets them from the heating system's
    thermal ROM, :mod:`hsv_cosim.master.heated_flutter`)."""
    mds = load_model_descriptions(models_xml, ("AeroCruiserElevonClamped",
                                               "StructCruiserElevonHeated"))
    b = SystemBuilder("cruiser_elevon_flutter", "The AFRL cruiser's control surface clamped on "
                                                "its pivot: aero on its 15 modes and its "
                                                "thermoelastic structure")
    b.add("aero", mds["AeroCruiserElevonClamped"])
    b.add("panel", mds["StructCruiserElevonHeated"], {"static_start": False})
    for src, dst in [("aero.Q", "panel.Q"), ("panel.eta", "aero.eta"),
                     ("panel.eta_dot", "aero.eta_dot")]:
        b.connect(src, dst)
    return b.system(0.0, 0.1, 5e-4)


def panel_flutter_ss(models_xml: Path) -> ssp.System:
    return _panel_flutter(models_xml, "panel_flutter_ss", "simply supported", "")


def panel_flutter_clamped(models_xml: Path) -> ssp.System:
    return _panel_flutter(models_xml, "panel_flutter_clamped", "clamped", "Clamped")


SYSTEMS = {"ic3x_rigid_glide": ic3x_rigid_glide, "ic3x_rigid_autopilot": ic3x_rigid_autopilot,
           "ic3x_terminal_rigid": ic3x_terminal_rigid,
           "ic3x_aeroelastic": ic3x_aeroelastic,
           "ic3x_aeroelastic_finset": ic3x_aeroelastic_finset,
           "ic3x_aerothermoelastic": ic3x_aerothermoelastic, "ic3x_terminal": ic3x_terminal,
           "panel_flutter_ss": panel_flutter_ss, "panel_flutter_clamped": panel_flutter_clamped,
           "cruiser_elevon_heating": cruiser_elevon_heating,
           "cruiser_elevon_flutter": cruiser_elevon_flutter,
           "cruiser_monolithic": cruiser_monolithic,
           "cruiser_monolithic_flexible": cruiser_monolithic_flexible,
           "cruiser_partitioned": cruiser_partitioned,
           "cruiser_partitioned_rigid": cruiser_partitioned_rigid,
           "cruiser_partitioned_rigid_surfaces": cruiser_partitioned_rigid_surfaces}


def write_systems(models_xml: Path) -> list[Path]:
    """Write every system whose FMUs' model descriptions are in ``models_xml``."""
    out = []
    for name, make in SYSTEMS.items():
        try:
            system = make(Path(models_xml))
        except (FileNotFoundError, OSError):
            continue  # its FMUs were not built here
        out.append(ssp.write_system(system, Path(models_xml) / f"{name}.ssd"))
    return out
