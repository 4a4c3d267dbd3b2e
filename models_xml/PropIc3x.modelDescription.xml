<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="PropIc3x" guid="{96c730cc-1fa3-4688-c3e5-0e1a5e1ae104}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30b4c673be14" description="Thrust of the IC3X scramjet (builders/propulsion_datasets.py): 1-D scramjet, forebody and cowl shocks, isentropic diffuser and nozzle, Rayleigh heat addition with thermal choking, thrust and its moment about the centre of gravity (Klock 2017, section 2.9.1); started and choked flags.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="PropIc3x" canNotUseMemoryManagementFunctions="true"/>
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
      <Real start="0.1745329251994329" unit="rad" displayUnit="deg" min="0.0" max="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="inlet_height" valueReference="1" description="Height of the flow at the inlet, station 1, behind the cowl shock" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.18" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="inlet_width" valueReference="2" description="Width of the inlet (A1 = height x width)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="m" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="nozzle_area_ratio" valueReference="3" description="Nozzle exit over combustor area A_n = Ae/A3 (2.121)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_c" valueReference="4" description="Combustion efficiency of (2.122)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.9" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="5" description="Ratio of specific heats of the air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4" min="1.01" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[1]" valueReference="6" description="A point on the thrust line, body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.47" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[2]" valueReference="7" description="A point on the thrust line, body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_thrust[3]" valueReference="8" description="A point on the thrust line, body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[1]" valueReference="9" description="Direction of the thrust, body axes (normalised by the FMU), component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[2]" valueReference="10" description="Direction of the thrust, body axes (normalised by the FMU), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_thrust[3]" valueReference="11" description="Direction of the thrust, body axes (normalised by the FMU), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mach" valueReference="12" description="Freestream Mach number (the 6-DOF body's Mach; supersonic: a scramjet needs M &gt;= 1)" causality="input" variability="continuous">
      <Real start="6" min="1.0" max="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="13" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3520.85" unit="Pa" min="0.0" max="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="14" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="219.47" unit="K" min="1.0" max="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="15" description="Angle of attack (the 6-DOF body's alpha)" causality="input" variability="continuous">
      <Real start="0.0482" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="16" description="Fuel equivalence ratio (0: fuel off, 1: stoichiometric)" causality="input" variability="continuous">
      <Real start="0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="A_d" valueReference="17" description="Diffuser area ratio A2/A1 (2.121)" causality="input" variability="continuous">
      <Real start="0.6" min="0.05" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="18" description="Thrust force, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="19" description="Thrust force, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="20" description="Thrust force, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="21" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="22" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="23" description="Moment of the thrust about the centre of gravity (r_thrust x F), body axes, component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="24" description="Thrust along d_thrust, F^P of (2.126) (0 when unstarted; negative: net drag)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="m_air" valueReference="25" description="Air mass flow through the engine (0 when unstarted)" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="m_fuel" valueReference="26" description="Hydrogen mass flow burnt, f_st min(phi, phi_choke) m_air" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_1" valueReference="27" description="Mach number at station 1, inlet (behind the ramp and cowl shocks) (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_1" valueReference="28" description="Static pressure at station 1, inlet (behind the ramp and cowl shocks)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_1" valueReference="29" description="Static temperature at station 1, inlet (behind the ramp and cowl shocks)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_2" valueReference="30" description="Mach number at station 2, diffuser exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_2" valueReference="31" description="Static pressure at station 2, diffuser exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_2" valueReference="32" description="Static temperature at station 2, diffuser exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_3" valueReference="33" description="Mach number at station 3, combustor exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_3" valueReference="34" description="Static pressure at station 3, combustor exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_3" valueReference="35" description="Static temperature at station 3, combustor exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="Mach_e" valueReference="36" description="Mach number at station e, nozzle exit (0: not reached, unstarted)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_e" valueReference="37" description="Static pressure at station e, nozzle exit" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_e" valueReference="38" description="Static temperature at station e, nozzle exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T0_2" valueReference="39" description="Total temperature at the combustor entry" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T0_3" valueReference="40" description="Total temperature at the combustor exit" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="u_e" valueReference="41" description="Velocity at the nozzle exit" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_choke" valueReference="42" description="Equivalence ratio that thermally chokes the combustor at this flight condition (0 when the inlet or diffuser is unstarted, 1000 when none does)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="started" valueReference="43" description="1: started (supersonic throughout); 0: unstarted" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="choked" valueReference="44" description="1: the combustor is thermally choked (phi &gt;= phi_choke, heat addition limited to it)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="13 14 15 16" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="13 14 15 16" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="13 14 15 16" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="13 14 15 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="13 14 15 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="13 14 15 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="13 14 15 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="13 14 15 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
