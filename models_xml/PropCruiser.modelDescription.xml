<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="PropCruiser" guid="{e91d84b1-3901-d4de-a3be-dbcfa61ba23b}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30b4c673be14" description="Thrust of the AFRL ISR cruiser scramjet (builders/propulsion_datasets.py): 1-D scramjet, forebody and cowl shocks, isentropic diffuser and nozzle, Rayleigh heat addition with thermal choking, thrust and its moment about the centre of gravity (Klock 2017, section 2.9.1); the exhaust's pressure on the aftbody expansion ramp (seed 5.1) in the force and moment, its lift as ramp_lift; the air its inlet's capture face passes (station 1 by continuity) and the cowl shock's turn of it as a load (seed 5.1.3), turn_force; started and choked flags.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="PropCruiser" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
      <DisplayUnit name="ft" factor="3.280839895013123"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="ft/s" factor="3.280839895013123"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
    <Category name="logStatusError" description="Log messages with fmi2Error status."/>
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+30b4c673be14" codeHash="30b4c673be14725a87759dd54f8fdc609bdc86a40fb4f57a0ab5ca512d4bc8f7" bundle="hsvlib_30b4c673be14" pythonfmu="0.7.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="ramp[1]" valueReference="0" description="Inclination of forebody ramp 1 (front to back) to the body x axis, facing down into the flow" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1082104136236484" unit="rad" displayUnit="deg" min="0.0" max="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="ramp[2]" valueReference="1" description="Inclination of forebody ramp 2 (front to back) to the body x axis, facing down into the flow" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1780235837034216" unit="rad" displayUnit="deg" min="0.0" max="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_length[1]" valueReference="2" description="Extent of forebody ramp 1 along body x (the last ends at the capture face, the cowl lip's station)" causality="parameter" variability="fixed" initial="exact">
      <Real start="7" unit="m" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_length[2]" valueReference="3" description="Extent of forebody ramp 2 along body x (the last ends at the capture face, the cowl lip's station)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.15" unit="m" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nozzle_exit_height" valueReference="4" description="Height of the nozzle exit, cowl line to the trailing edge (Ae = height x inlet_width)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.880271096988865" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_inlet[1]" valueReference="5" description="Middle of the capture face, body axes from the centre of gravity (the cowl shock's turn acts turn_arm aft of it), component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.549616858237544" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_inlet[2]" valueReference="6" description="Middle of the capture face, body axes from the centre of gravity (the cowl shock's turn acts turn_arm aft of it), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_inlet[3]" valueReference="7" description="Middle of the capture face, body axes from the centre of gravity (the cowl shock's turn acts turn_arm aft of it), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.69300804498403" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inlet_height" valueReference="8" description="Height of the capture face, from the end of the last ramp to the cowl lip (station 1 then by continuity)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="inlet_width" valueReference="9" description="Width of the capture face and the nozzle" causality="parameter" variability="fixed" initial="exact">
      <Real start="6" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_c" valueReference="10" description="Combustion efficiency of (2.122)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.9" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="11" description="Ratio of specific heats of the air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4" min="1.01" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[1]" valueReference="12" description="A point on the thrust line, body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.550383141762456" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[2]" valueReference="13" description="A point on the thrust line, body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[3]" valueReference="14" description="A point on the thrust line, body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.54300804498403" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[1]" valueReference="15" description="Direction of the thrust, body axes (normalised by the FMU), component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[2]" valueReference="16" description="Direction of the thrust, body axes (normalised by the FMU), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[3]" valueReference="17" description="Direction of the thrust, body axes (normalised by the FMU), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_start[1]" valueReference="18" description="Start of the external expansion ramp (the nozzle's aftbody wall), body axes from the centre of gravity, in the x-z plane, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.550383141762456" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_start[2]" valueReference="19" description="Start of the external expansion ramp (the nozzle's aftbody wall), body axes from the centre of gravity, in the x-z plane, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_start[3]" valueReference="20" description="Start of the external expansion ramp (the nozzle's aftbody wall), body axes from the centre of gravity, in the x-z plane, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.09300804498403" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_end[1]" valueReference="21" description="End of the expansion ramp, the nozzle exit, body axes from the centre of gravity, in the x-z plane, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="-13.70038314176245" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_end[2]" valueReference="22" description="End of the expansion ramp, the nozzle exit, body axes from the centre of gravity, in the x-z plane, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_end[3]" valueReference="23" description="End of the expansion ramp, the nozzle exit, body axes from the centre of gravity, in the x-z plane, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.887263052004835" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_width" valueReference="24" description="Width of the expansion ramp" causality="parameter" variability="fixed" initial="exact">
      <Real start="6" unit="m" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_start_height" valueReference="25" description="Nozzle flow height at the ramp's start, cowl line to the ramp" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8999999999999999" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mach" valueReference="26" description="Freestream Mach number (the 6-DOF body's Mach; supersonic: a scramjet needs M &gt;= 1)" causality="input" variability="continuous">
      <Real start="6" min="1.0" max="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="27" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3520.85" unit="Pa" min="0.0" max="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="28" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="219.47" unit="K" min="1.0" max="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="29" description="Angle of attack (the 6-DOF body's alpha)" causality="input" variability="continuous">
      <Real start="0.0482" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="30" description="Fuel equivalence ratio (0: fuel off, 1: stoichiometric)" causality="input" variability="continuous">
      <Real start="0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="A_d" valueReference="31" description="Diffuser area ratio A2/A1 (2.121)" causality="input" variability="continuous">
      <Real start="0.5" min="0.05" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="32" description="Thrust force, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="33" description="Thrust force, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="34" description="Thrust force, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="35" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="36" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="37" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="38" description="Thrust along d_thrust, F^P of (2.126) (0 when unstarted; negative: net drag)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="m_air" valueReference="39" description="Air mass flow through the engine (0 when unstarted)" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="m_fuel" valueReference="40" description="Hydrogen mass flow burnt, f_st min(phi, phi_choke) m_air" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_1" valueReference="41" description="Mach number at station 1, inlet (behind the ramp and cowl shocks) (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_1" valueReference="42" description="Static pressure at station 1, inlet (behind the ramp and cowl shocks)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_1" valueReference="43" description="Static temperature at station 1, inlet (behind the ramp and cowl shocks)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_2" valueReference="44" description="Mach number at station 2, diffuser exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_2" valueReference="45" description="Static pressure at station 2, diffuser exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_2" valueReference="46" description="Static temperature at station 2, diffuser exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_3" valueReference="47" description="Mach number at station 3, combustor exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_3" valueReference="48" description="Static pressure at station 3, combustor exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_3" valueReference="49" description="Static temperature at station 3, combustor exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_e" valueReference="50" description="Mach number at station e, nozzle exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_e" valueReference="51" description="Static pressure at station e, nozzle exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_e" valueReference="52" description="Static temperature at station e, nozzle exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T0_2" valueReference="53" description="Total temperature at the combustor entry" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T0_3" valueReference="54" description="Total temperature at the combustor exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="u_e" valueReference="55" description="Velocity at the nozzle exit" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_choke" valueReference="56" description="Equivalence ratio that thermally chokes the combustor at this flight condition (0 when the inlet or diffuser is unstarted, 1000 when none does)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="h_1" valueReference="57" description="Flow height at station 1 (A_1 / inlet_width) by continuity with the captured air" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="turn_force" valueReference="58" description="Cowl shock's turn of the captured air to the engine axis, body z (down positive; in F and M)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_lift" valueReference="59" description="Exhaust pressure force on the expansion ramp normal to the thrust, upward (-z) positive (in F and M)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="started" valueReference="60" description="1: started (supersonic throughout); 0: unstarted" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="choked" valueReference="61" description="1: the combustor is thermally choked (phi &gt;= phi_choke, heat addition limited to it)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="27 28 29 30 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="27 28 29 30 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="27 28 29 30 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="27 28 29 30 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="27 28 29 30 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
