"""The FMUs this suite builds, by name. ``hsv build`` with no names builds all of them."""
from __future__ import annotations

from ..fmus.contract import InputTiming
from .aero_datasets import DATASETS, resource_maker
from .heating_datasets import resource_maker as heating_maker
from .packaging import FmuSpec
from .panel_datasets import aero_panel_dataset, resource_makers, struct_panel_dataset
from .propulsion_datasets import engine
from .struct_datasets import resource_maker as structure_maker
from .thermal_rom.sample_case import sample_dataset as thermal_rom_sample
from .thermal_vehicle.fin import rom_dataset as thermal_rom_fin
from .thermal_vehicle.body import body_dataset as thermal_rom_body
from .thermal_vehicle.elevon import rom_dataset as thermal_rom_elevon
from . import cruiser_fuselage, heated_elevon

# A flight condition inside every aero dataset's envelope: Mach 6 at 22.9 km (the IC3X cruise)
_AERO_INPUTS = {"Mach": 6.0, "p_inf": 3168.0, "T_inf": 218.9, "rho_inf": 0.0504,
                "alpha": 0.04, "beta": 0.01, "omega_b[2]": 0.05}


def _aero_spec(fmu_name: str, dataset, copies: int = 1, make_resources=None) -> FmuSpec:
    """The aero FMU of ``dataset`` (a name in DATASETS, or a Dataset written by
    ``make_resources``); ``copies`` > 1: that many identical copies in one instance, each
    mounted by its own ``mount_roll[c]`` (slaves/aero.py, N_COPIES)."""
    ds = DATASETS[dataset] if isinstance(dataset, str) else dataset
    inputs = dict(_AERO_INPUTS)
    if ds.surfaces:
        inputs.update({"delta[1]": 0.02, "delta_dot[1]": 0.1})
    what = ds.description + ("" if copies == 1 else f", {copies} copies in one instance, each "
                                                    "rolled by its own mount_roll[c]")
    return FmuSpec(
        name=fmu_name, module="slaves.aero", cls="AeroSurface",
        class_attrs={} if copies == 1 else {"N_COPIES": copies},
        description=f"Aerodynamic loads of the {what}: modified Newtonian, "
                    "shock-expansion with the unsteady piston-theory correction, or piston "
                    "theory per panel (Klock 2017, section 2.4); forces, moments, generalised "
                    "forces, heating-station edge conditions.",
        make_resources=make_resources or resource_maker(dataset), stop_time=1.0,
        step_size=1e-3, example_inputs=inputs)

def _heating_spec(fmu_name: str, component: str) -> FmuSpec:
    """A heating FMU on the stations of the aero dataset ``component`` (same order)."""
    return FmuSpec(
        name=fmu_name, module="slaves.heating", cls="HeatingStations",
        description=f"Aerodynamic heating at the heating stations of the "
                    f"{DATASETS[component].description}: Eckert reference temperature "
                    "(laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, "
                    "wall radiation (Klock 2017, section 2.5); station edge conditions and wall "
                    "temperatures in, heat fluxes out.",
        make_resources=heating_maker(component), stop_time=1.0, step_size=1e-3,
        example_inputs={"T_w[1]": 600.0, "p_e[2]": 5000.0, "V_inf": 1900.0})


def _propulsion_spec(fmu_name: str, vehicle: str, inputs: dict) -> FmuSpec:
    """The scramjet FMU of ``vehicle`` (its engine: builders/propulsion_datasets.py); an engine
    whose nozzle expands on the vehicle's aftbody carries the ramp's load too."""
    ramp = ("; the exhaust's pressure on the aftbody expansion ramp (seed 5.1) in the force and "
            "moment, its lift as ramp_lift" if "ramp_width" in engine(vehicle) else "")
    if "ramp_lengths" in engine(vehicle):
        ramp += ("; the air its inlet's capture face passes (station 1 by continuity) and the "
                 "cowl shock's turn of it as a load (seed 5.1.3), turn_force")
    return FmuSpec(
        name=fmu_name, module="slaves.propulsion", cls="Scramjet",
        description=f"Thrust of {engine(vehicle)['description']}: 1-D scramjet, forebody and "
                    "cowl shocks, isentropic diffuser and nozzle, Rayleigh heat addition with "
                    "thermal choking, thrust and its moment about the centre of gravity "
                    f"(Klock 2017, section 2.9.1){ramp}; started and choked flags.",
        class_attrs={"ENGINE": engine(vehicle)}, stop_time=1.0, step_size=1e-3,
        example_inputs=inputs)


def _structure_spec(fmu_name: str, cls: str, dataset: str, description: str,
                    inputs: dict) -> FmuSpec:
    """A structural ROM FMU on the three-level scheme: it takes its inputs' end values."""
    return FmuSpec(name=fmu_name, module="slaves.structure", cls=cls, description=description,
                   make_resources=structure_maker(dataset), stop_time=1.0, step_size=1e-3,
                   input_timing=InputTiming.END, example_inputs=inputs)


SPECS: dict[str, FmuSpec] = {
    spec.name: spec
    for spec in [
        FmuSpec(
            name="SixDofBody",
            module="slaves.sixdof",
            cls="SixDofBody",
            description="Main-body rigid-body flight mechanics: quaternion attitude, flat, round or "
                        "WGS-84 rotating Earth with J2 gravity, 1976 U.S. Standard Atmosphere, "
                        "Dormand-Prince 5(4) integration inside doStep (Klock 2017, section "
                        "4.3.1).",
            stop_time=30.0,
            step_size=0.01,
            class_attrs={"N_LOAD_PORTS": 6},  # aero, propulsion, four sub-body interfaces
            example_parameters={"alt0": 20000.0, "v_b0[1]": 1500.0, "omega_b0[2]": 0.01},
            example_inputs={"F1[1]": 2000.0, "F1[3]": -3000.0, "M1[1]": 20.0, "M1[2]": -50.0,
                            "M1[3]": 5.0, "F2[2]": 100.0},
        ),
        _aero_spec("AeroIc3xBody", "ic3x_body"),
        _aero_spec("AeroIc3xBodyCoarse", "ic3x_body_5k"),
        _aero_spec("AeroIc3xFin", "ic3x_fin"),
        _aero_spec("AeroIc3xFinSet", "ic3x_fin", copies=4),
        _aero_spec("AeroIc3xFinSetShaft", "ic3x_fin_shaft", copies=4),
        _aero_spec("AeroIc3xVehicle", "ic3x_vehicle"),
        _aero_spec("AeroCruiserBody", "cruiser_body"),
        _aero_spec("AeroCruiserElevon", "cruiser_elevon"),
        _aero_spec("AeroCruiserRudder", "cruiser_rudder"),
        _aero_spec("AeroCruiserVehicle", "cruiser_vehicle"),
        _aero_spec("AeroCruiserVehicleFlexible", "cruiser_vehicle_flexible"),
        _heating_spec("HeatIc3xBody", "ic3x_body"),
        _heating_spec("HeatIc3xFin", "ic3x_fin"),
        _heating_spec("HeatCruiserBody", "cruiser_body"),
        _heating_spec("HeatCruiserElevon", "cruiser_elevon"),
        _heating_spec("HeatCruiserRudder", "cruiser_rudder"),
        _structure_spec(
            "StructIc3xBody", "FreeBodyStructure", "ic3x_body",
            "IC3X body structure, free main body in its elastic beam modes (Klock 2017, section "
            "2.7.1): generalised aerodynamic forces and fin interface loads in, modal amplitudes and the "
            "elastic motion of the fin roots out.",
            {"Q[1]": 50.0, "Q[2]": -20.0, "F_att1[3]": -100.0, "M_att2[2]": 5.0}),
        _structure_spec(
            "StructIc3xFin", "SubBodyStructure", "ic3x_fin",
            "IC3X fin structure, displacement-driven sub-body (Klock 2017, sections 2.7.2-2.7.5): "
            "three-level integration of its fixed-interface modes under aerodynamic generalised forces and "
            "enforced root motion; interface loads out.",
            {"Q[1]": 20.0, "Q[2]": -5.0, "u_root_dot[3]": 1e-3, "theta_root_dot[1]": 1e-3}),
        _structure_spec(
            "StructIc3xFinShaft", "SubBodyStructure", "ic3x_fin_shaft",
            "IC3X fin on its carbon-carbon root shaft (a cubic beam, 17.8 cm, 2.0 cm "
            "diameter), displacement-driven sub-body (Klock 2017, sections 2.7.2-2.7.5, "
            "5.2.1): three-level integration of its fixed-interface modes below 200 Hz under "
            "aerodynamic generalised forces and enforced motion of the shaft's inboard end; "
            "interface loads out.",
            {"Q[1]": 20.0, "Q[2]": -5.0, "u_root_dot[3]": 1e-3, "theta_root_dot[1]": 1e-3}),
        _structure_spec(
            "StructCruiserElevon", "SubBodyStructure", "cruiser_elevon",
            "AFRL cruiser left elevon structure, displacement-driven sub-body (Klock 2017, "
            "sections 2.7.2-2.7.5, 5.1.2): three-level integration of its fixed-interface modes and static inertia "
            "shapes under aerodynamic generalised forces and enforced root motion; interface "
            "loads out.",
            {"Q[1]": 200.0, "Q[2]": -50.0, "u_root_dot[3]": 1e-3, "theta_root_dot[2]": 1e-3}),
        FmuSpec(
            name="StructCruiserFuselage", module="slaves.structure", cls="FreeBodyStructure",
            description="AFRL cruiser fuselage structure, free main body in the three elastic "
                        "modes of the Table 5.1 beam pair (Klock 2017, sections 2.7.1, 5.1.1: "
                        "longitudinal bending, torsion, lateral bending): generalised "
                        "aerodynamic forces and the four surfaces' interface loads in, modal "
                        "amplitudes and the elastic motion of the surfaces' hinge points out.",
            make_resources=cruiser_fuselage.structure_resources, stop_time=1.0,
            step_size=1e-3, input_timing=InputTiming.END,
            example_inputs={"Q[1]": 500.0, "Q[2]": -200.0, "F_att1[3]": -1.0e4,
                            "M_att3[2]": 50.0}),
        _propulsion_spec("PropIc3x", "ic3x", {"phi": 0.25, "alpha": 0.05}),
        _propulsion_spec("PropCruiser", "cruiser", {"phi": 0.2, "alpha": 0.03, "p_inf": 2188.4,
                                                    "T_inf": 222.54}),
        FmuSpec(
            name="AutopilotIc3x", module="slaves.autopilot", cls="AlphaAutopilot",
            description="IC3X pitch autopilot tracking a commanded angle of attack: PI on the "
                        "alpha error with pitch-rate damping and trim feed-forward, gains "
                        "scheduled on dynamic pressure and airspeed (the design poles placed on "
                        "the cruise short-period model, Mach 6 at 22.9 km, scaled to them) or "
                        "fixed, conditional-integration anti-windup, deflection- and "
                        "rate-limited first-order actuator, x-configuration fin mixing "
                        "(d, d, -d, -d).",
            stop_time=1.0, step_size=2e-3,
            # the cruise trim alpha 0.0404 rad (2.315 deg) and a 1 deg step on it, at about
            # twice the cruise's dynamic pressure (the terminal phase's first seconds)
            example_inputs={"alpha_cmd": 0.0579, "alpha": 0.0404, "q": 0.01, "qbar": 1.8e5,
                            "V": 1750.0}),
        FmuSpec(
            name="InletDrag", module="slaves.inlet_drag", cls="InletDrag",
            description="Extra drag of a factor on the aerodynamic drag (the seed's 1.5 for "
                        "the IC3X's undescribed scramjet inlet, 6.2.3): the aero FMU's force "
                        "and the body's alpha, beta in, (factor - 1) D against the velocity "
                        "out as a body-axes force for a 6-DOF load port.",
            stop_time=1.0, step_size=1e-3,
            example_inputs={"F_aero[1]": -2000.0, "F_aero[3]": 9000.0, "alpha": -0.07}),
        FmuSpec(
            name="AeroFlutterPanel", module="slaves.aero", cls="AeroSurface",
            description="Piston-theory loads on the 2-D flutter panel (a simply supported strip "
                        "on the upper surface; builders/panel_datasets.py).",
            make_resources=aero_panel_dataset, stop_time=1.0, step_size=5e-4,
            example_inputs={"Mach": 10.0, "p_inf": 2e5, "T_inf": 250.0, "rho_inf": 2.8,
                            "eta[1]": 1e-3, "eta_dot[1]": 0.1}),
        FmuSpec(
            name="StructFlutterPanel", module="slaves.structure", cls="FreeBodyStructure",
            description="The 2-D flutter panel's in-vacuo modes (free-body form, no damping).",
            make_resources=struct_panel_dataset, stop_time=1.0, step_size=5e-4,
            example_inputs={"Q[1]": 10.0, "Q[2]": -3.0}),
        FmuSpec(
            name="AeroFlutterPanelClamped", module="slaves.aero", cls="AeroSurface",
            description="Piston-theory loads on the 2-D flutter panel, clamped at both ends "
                        "(the clamped-clamped beam's modes; builders/panel_datasets.py).",
            make_resources=resource_makers("clamped")[0], stop_time=1.0, step_size=5e-4,
            example_inputs={"Mach": 10.0, "p_inf": 3.6e5, "T_inf": 250.0, "rho_inf": 5.0,
                            "eta[1]": 1e-3, "eta_dot[1]": 0.1}),
        FmuSpec(
            name="StructFlutterPanelClamped", module="slaves.structure", cls="FreeBodyStructure",
            description="The clamped 2-D flutter panel's in-vacuo modes (free-body form, no "
                        "damping).",
            make_resources=resource_makers("clamped")[1], stop_time=1.0, step_size=5e-4,
            example_inputs={"Q[1]": 10.0, "Q[2]": -3.0}),
        FmuSpec(
            name="AeroFlutterPlateAR2", module="slaves.aero", cls="AeroSurface",
            description="Piston-theory loads on the rectangular flutter plate, a/b = 2 (a along "
                        "the flow), simply supported on all edges (builders/panel_datasets.py).",
            make_resources=resource_makers("simply_supported", 2.0)[0], stop_time=1.0,
            step_size=5e-4,
            example_inputs={"Mach": 10.0, "p_inf": 6e5, "T_inf": 250.0, "rho_inf": 8.4,
                            "eta[1]": 1e-3, "eta_dot[1]": 0.1}),
        FmuSpec(
            name="StructFlutterPlateAR2", module="slaves.structure", cls="FreeBodyStructure",
            description="The simply supported a/b = 2 flutter plate's in-vacuo modes of its first "
                        "spanwise family (free-body form, no damping).",
            make_resources=resource_makers("simply_supported", 2.0)[1], stop_time=1.0,
            step_size=5e-4, example_inputs={"Q[1]": 10.0, "Q[2]": -3.0}),
        FmuSpec(
            name="AeroFlutterPlateClampedAR05", module="slaves.aero", cls="AeroSurface",
            description="Piston-theory loads on the rectangular flutter plate, a/b = 0.5 (a "
                        "along the flow), clamped on all edges (builders/panel_datasets.py).",
            make_resources=resource_makers("clamped", 0.5)[0], stop_time=1.0, step_size=5e-4,
            example_inputs={"Mach": 10.0, "p_inf": 3.8e5, "T_inf": 250.0, "rho_inf": 5.3,
                            "eta[1]": 1e-3, "eta_dot[1]": 0.1}),
        FmuSpec(
            name="StructFlutterPlateClampedAR05", module="slaves.structure",
            cls="FreeBodyStructure",
            description="The clamped a/b = 0.5 flutter plate's in-vacuo modes of its first "
                        "spanwise family (free-body form, no damping).",
            make_resources=resource_makers("clamped", 0.5)[1], stop_time=1.0, step_size=5e-4,
            example_inputs={"Q[1]": 10.0, "Q[2]": -3.0}),
        FmuSpec(
            name="ThermalRomSample", module="slaves.thermal_rom", cls="ThermalRom",
            description="POD thermal ROM (5 modes) of a layered-slab stand-in for the seed's "
                        "sample substructure (tungsten ballast, silica TPS, Ti-6Al-4V skin; "
                        "Klock 2017, sections 2.6, 3.2, 5.2.3, 6.3.6) with an SVD-regression "
                        "property ROM; station heat fluxes in, wall, probe and extreme "
                        "temperatures out (builders/thermal_rom/sample_case.py).",
            make_resources=thermal_rom_sample, stop_time=37.5, step_size=0.125,
            example_inputs={"q[1]": -1.2e5, "q[5]": -6.0e4, "q[12]": -2.0e4}),
        FmuSpec(
            name="ThermalIc3xFin", module="slaves.thermal_rom", cls="ThermalRom",
            description="POD thermal ROM (5 modes) of IC3X fin 1 (carbon-carbon with a 1 mm "
                        "silica TPS; Klock 2017, sections 5.2.1, 6.2.4-6.2.5) trained on the "
                        "terminal phase after the 520 s cruise, coordinates about 293.15 K "
                        "(StructIc3xFin's c), SVD-regression property ROM; the 36 HeatIc3xFin "
                        "station fluxes in, wall, probe and extreme temperatures out "
                        "(builders/thermal_vehicle/fin.py).",
            make_resources=thermal_rom_fin, stop_time=37.5, step_size=0.1,
            example_inputs={"q[1]": 4.0e5, "q[2]": 1.0e5, "q[20]": -2.0e4}),
        FmuSpec(
            name="ThermalIc3xBody", module="slaves.thermal_rom", cls="ThermalRom",
            description="POD thermal ROM of the IC3X body (tungsten ballast, silica TPS, "
                        "Ti-6Al-4V skin, steel casing; Klock 2017, sections 5.2.1, 6.2.4-6.2.5) "
                        "trained on the terminal phase after the 520 s cruise, coordinates "
                        "about 293.15 K, SVD-regression property ROM; the 153 HeatIc3xBody "
                        "station fluxes in, wall, probe and extreme temperatures out "
                        "(builders/thermal_vehicle/body.py).",
            make_resources=thermal_rom_body, stop_time=37.5, step_size=0.1,
            example_inputs={"q[1]": 4.0e5, "q[20]": 2.0e4, "q[100]": 1.0e4}),
        FmuSpec(
            name="ThermalCruiserElevon", module="slaves.thermal_rom", cls="ThermalRom",
            description="POD thermal ROM of the AFRL cruiser's control surface (Rene 41 heat "
                        "shield, Min-K insulation, Ti-834 skins and web core; Klock 2017, "
                        "sections 5.1.2, 6.1.3) trained at 10 km on steady flights at Mach 3 to "
                        "10 from the uniform 293.15 K (its coordinates about it), "
                        "SVD-regression property ROM; the 33 HeatCruiserElevon wall-patch "
                        "fluxes (its 21 stations, each leading edge split by the layers its "
                        "end face crosses) in, wall, probe and extreme temperatures out "
                        "(builders/thermal_vehicle/elevon.py).",
            make_resources=thermal_rom_elevon, stop_time=150.0, step_size=0.1,
            example_inputs={"q[1]": 1.0e6, "q[2]": 2.0e5, "q[5]": 1.0e5}),
        FmuSpec(
            name="StructCruiserElevonHeated", module="slaves.structure",
            cls="FreeBodyStructure",
            description="The AFRL cruiser's control surface alone, clamped on its pivot, in its "
                        "15 fixed-interface modes (free-body form, undamped) with its "
                        "thermoelastic stiffness on the ThermalCruiserElevon coordinates c "
                        "(Klock 2017, sections 2.8, 6.1.3; builders/heated_elevon.py).",
            make_resources=heated_elevon.structure_dataset, stop_time=1.0, step_size=5e-4,
            example_inputs={"Q[1]": 100.0, "Q[2]": -30.0, "c[1]": 100.0}),
        _aero_spec("AeroCruiserElevonClamped", heated_elevon.AERO,
                   make_resources=heated_elevon.aero_dataset),
    ]
}


def select(names) -> list[FmuSpec]:
    """The specs for ``names`` (all when empty); unknown names raise with the known ones."""
    if not names:
        return list(SPECS.values())
    unknown = [n for n in names if n not in SPECS]
    if unknown:
        raise KeyError(f"unknown FMU name(s) {unknown}; known: {sorted(SPECS)}")
    return [SPECS[n] for n in names]
