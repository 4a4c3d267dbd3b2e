<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructIc3xFinShaft" guid="{f144202a-d684-a388-375e-258375ab274f}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="IC3X fin on its carbon-carbon root shaft (a cubic beam, 17.8 cm, 2.0 cm diameter), displacement-driven sub-body (Klock 2017, sections 2.7.2-2.7.5, 5.2.1): three-level integration of its fixed-interface modes below 200 Hz under aerodynamic generalised forces and enforced motion of the shaft's inboard end; interface loads out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructIc3xFinShaft" canNotUseMemoryManagementFunctions="true"/>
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
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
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
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" inputTiming="end" dataRecipe="a6241901fcf06a3579fb20abfd09ba811793a77a6738cc68de11a8d2331cf684"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="mount_roll" valueReference="0" description="Rotation of the sub-body about the body x axis (one fin dataset for every fin of a cruciform tail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mirror_y" valueReference="1" description="Mirror the dataset in the body x-z plane (before mount_roll): the right-hand twin of a left-hand surface, as the aero FMU's mirror_y" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Q[1]" valueReference="2" description="Generalised aerodynamic force on mode 1" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[2]" valueReference="3" description="Generalised aerodynamic force on mode 2" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[3]" valueReference="4" description="Generalised aerodynamic force on mode 3" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[4]" valueReference="5" description="Generalised aerodynamic force on mode 4" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[1]" valueReference="6" description="Enforced translation of the root point, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[2]" valueReference="7" description="Enforced translation of the root point, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[3]" valueReference="8" description="Enforced translation of the root point, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[1]" valueReference="9" description="Enforced rotation of the root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[2]" valueReference="10" description="Enforced rotation of the root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[3]" valueReference="11" description="Enforced rotation of the root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[1]" valueReference="12" description="Enforced translation rate of the root point, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[2]" valueReference="13" description="Enforced translation rate of the root point, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[3]" valueReference="14" description="Enforced translation rate of the root point, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[1]" valueReference="15" description="Enforced rotation rate of the root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[2]" valueReference="16" description="Enforced rotation rate of the root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[3]" valueReference="17" description="Enforced rotation rate of the root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[1]" valueReference="18" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[2]" valueReference="19" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[3]" valueReference="20" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[1]" valueReference="21" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[2]" valueReference="22" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[3]" valueReference="23" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="interface_force" valueReference="24" description="1 = Klock (2017) (2.118) with the root rows (the loads reach the root through the elastic deflection of the basis); 2 = the root row of the reduced system (Guyan inertia, elastic inertia coupling and F_ext_root/M_ext_root: exact load transfer whatever the basis, and the coupled structure is the assembled reduced system; needs F_ext_root and M_ext_root connected: left at 0 the external loads do not reach the root)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="d[1]" valueReference="25" description="Amplitude of fixed-interface mode 1 (18.99 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[2]" valueReference="26" description="Amplitude of fixed-interface mode 2 (23 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[3]" valueReference="27" description="Amplitude of fixed-interface mode 3 (29.03 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[4]" valueReference="28" description="Amplitude of fixed-interface mode 4 (129 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[1]" valueReference="29" description="Rate of mode 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[2]" valueReference="30" description="Rate of mode 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[3]" valueReference="31" description="Rate of mode 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[4]" valueReference="32" description="Rate of mode 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_root[1]" valueReference="33" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_root[2]" valueReference="34" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_root[3]" valueReference="35" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[1]" valueReference="36" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[2]" valueReference="37" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[3]" valueReference="38" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[1]" valueReference="39" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[2]" valueReference="40" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[3]" valueReference="41" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[1]" valueReference="42" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[2]" valueReference="43" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[3]" valueReference="44" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[1]" valueReference="45" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[2]" valueReference="46" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[3]" valueReference="47" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[1]" valueReference="48" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[2]" valueReference="49" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[3]" valueReference="50" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment" valueReference="51" description="Moment of the sub-body's loads about its hinge axis" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_deflection" valueReference="52" description="Elastic deflection normal to the fin at mid tip chord" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="53" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c[1]" valueReference="54" description="Thermal mode coordinate 1, shape 'pod1' (amplitude in K; training range [-2.917e+04, 0] K): POD mode 1 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[1]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[2]" valueReference="55" description="Thermal mode coordinate 2, shape 'pod2' (amplitude in K; training range [-4910, 1755] K): POD mode 2 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[2]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[3]" valueReference="56" description="Thermal mode coordinate 3, shape 'pod3' (amplitude in K; training range [-1337, 2368] K): POD mode 3 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[3]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[4]" valueReference="57" description="Thermal mode coordinate 4, shape 'pod4' (amplitude in K; training range [-1939, 340] K): POD mode 4 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[4]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[5]" valueReference="58" description="Thermal mode coordinate 5, shape 'pod5' (amplitude in K; training range [-396, 166.8] K): POD mode 5 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[5]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="59" description="First natural frequency of the current (thermally updated) reduced model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="quasi_static_above_hz" valueReference="60" description="Modes whose reference frequency is above this (Hz) are condensed quasi-statically (mode-acceleration method, SubBodyModel.with_quasi_static), the others stepped by the three-level scheme; 0 = none (every mode stepped)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[1]" valueReference="61" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[2]" valueReference="62" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[3]" valueReference="63" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[4]" valueReference="64" description="Initial amplitude of mode 4 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[1]" valueReference="65" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[2]" valueReference="66" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[3]" valueReference="67" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[4]" valueReference="68" description="Initial rate of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="60" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
