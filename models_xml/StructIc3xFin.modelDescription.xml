<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructIc3xFin" guid="{a2ab05c9-6046-44cf-9156-79f10f78a2f4}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="IC3X fin structure, displacement-driven sub-body (Klock 2017, sections 2.7.2-2.7.5): three-level integration of its fixed-interface modes under aerodynamic generalised forces and enforced root motion; interface loads out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructIc3xFin" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" inputTiming="end" dataRecipe="187ed7855b648453a9e21b96cfb7b3436d5fb0ae3ea9ddfd4f2c0c94d42fab6a"/>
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
    <ScalarVariable name="Q[5]" valueReference="6" description="Generalised aerodynamic force on mode 5" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[6]" valueReference="7" description="Generalised aerodynamic force on mode 6" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[7]" valueReference="8" description="Generalised aerodynamic force on mode 7" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[8]" valueReference="9" description="Generalised aerodynamic force on mode 8" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[9]" valueReference="10" description="Generalised aerodynamic force on mode 9" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[10]" valueReference="11" description="Generalised aerodynamic force on mode 10" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[11]" valueReference="12" description="Generalised aerodynamic force on mode 11" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[12]" valueReference="13" description="Generalised aerodynamic force on mode 12" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[13]" valueReference="14" description="Generalised aerodynamic force on mode 13" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[14]" valueReference="15" description="Generalised aerodynamic force on mode 14" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[15]" valueReference="16" description="Generalised aerodynamic force on mode 15" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[16]" valueReference="17" description="Generalised aerodynamic force on mode 16" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[17]" valueReference="18" description="Generalised aerodynamic force on mode 17" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[1]" valueReference="19" description="Enforced translation of the root point, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[2]" valueReference="20" description="Enforced translation of the root point, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root[3]" valueReference="21" description="Enforced translation of the root point, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[1]" valueReference="22" description="Enforced rotation of the root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[2]" valueReference="23" description="Enforced rotation of the root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root[3]" valueReference="24" description="Enforced rotation of the root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[1]" valueReference="25" description="Enforced translation rate of the root point, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[2]" valueReference="26" description="Enforced translation rate of the root point, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_root_dot[3]" valueReference="27" description="Enforced translation rate of the root point, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[1]" valueReference="28" description="Enforced rotation rate of the root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[2]" valueReference="29" description="Enforced rotation rate of the root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_root_dot[3]" valueReference="30" description="Enforced rotation rate of the root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[1]" valueReference="31" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[2]" valueReference="32" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext_root[3]" valueReference="33" description="Resultant of the external (aerodynamic) loads on the sub-body, the sub-body's own axes (before mount_roll): f_r = U^T F_u, e.g. an aero FMU's generalised forces on the root-translation shapes; used by interface_force = 2, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[1]" valueReference="34" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[2]" valueReference="35" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_ext_root[3]" valueReference="36" description="Moment of the external loads about the root point, the sub-body's own axes (before mount_roll); used by interface_force = 2, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="interface_force" valueReference="37" description="1 = Klock (2017) (2.118) with the root rows (the loads reach the root through the elastic deflection of the basis); 2 = the root row of the reduced system (Guyan inertia, elastic inertia coupling and F_ext_root/M_ext_root: exact load transfer whatever the basis, and the coupled structure is the assembled reduced system; needs F_ext_root and M_ext_root connected: left at 0 the external loads do not reach the root)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="d[1]" valueReference="38" description="Amplitude of fixed-interface mode 1 (384.6 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[2]" valueReference="39" description="Amplitude of fixed-interface mode 2 (401.2 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[3]" valueReference="40" description="Amplitude of fixed-interface mode 3 (716.6 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[4]" valueReference="41" description="Amplitude of fixed-interface mode 4 (942.3 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[5]" valueReference="42" description="Amplitude of fixed-interface mode 5 (999.6 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[6]" valueReference="43" description="Amplitude of fixed-interface mode 6 (1505 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[7]" valueReference="44" description="Amplitude of fixed-interface mode 7 (2291 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[8]" valueReference="45" description="Amplitude of fixed-interface mode 8 (2120 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[9]" valueReference="46" description="Amplitude of fixed-interface mode 9 (2227 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[10]" valueReference="47" description="Amplitude of fixed-interface mode 10 (2462 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[11]" valueReference="48" description="Amplitude of fixed-interface mode 11 (4079 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[12]" valueReference="49" description="Amplitude of fixed-interface mode 12 (3178 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[13]" valueReference="50" description="Amplitude of fixed-interface mode 13 (9626 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[14]" valueReference="51" description="Amplitude of fixed-interface mode 14 (1.859e+04 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[15]" valueReference="52" description="Amplitude of fixed-interface mode 15 (1.861e+04 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[16]" valueReference="53" description="Amplitude of fixed-interface mode 16 (1.886e+04 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d[17]" valueReference="54" description="Amplitude of fixed-interface mode 17 (4179 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[1]" valueReference="55" description="Rate of mode 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[2]" valueReference="56" description="Rate of mode 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[3]" valueReference="57" description="Rate of mode 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[4]" valueReference="58" description="Rate of mode 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[5]" valueReference="59" description="Rate of mode 5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[6]" valueReference="60" description="Rate of mode 6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[7]" valueReference="61" description="Rate of mode 7" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[8]" valueReference="62" description="Rate of mode 8" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[9]" valueReference="63" description="Rate of mode 9" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[10]" valueReference="64" description="Rate of mode 10" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[11]" valueReference="65" description="Rate of mode 11" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[12]" valueReference="66" description="Rate of mode 12" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[13]" valueReference="67" description="Rate of mode 13" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[14]" valueReference="68" description="Rate of mode 14" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[15]" valueReference="69" description="Rate of mode 15" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[16]" valueReference="70" description="Rate of mode 16" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_dot[17]" valueReference="71" description="Rate of mode 17" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_root[1]" valueReference="72" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_root[2]" valueReference="73" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_root[3]" valueReference="74" description="Interface force of the sub-body on the main body at the root point, body axes (2.118 or its force-summation form, interface_force; at the step's start time), component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[1]" valueReference="75" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[2]" valueReference="76" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_root[3]" valueReference="77" description="Interface moment on the main body about the root point, body axes (2.118 or its force-summation form; at the step's start time), component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[1]" valueReference="78" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[2]" valueReference="79" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_r[3]" valueReference="80" description="Translation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[1]" valueReference="81" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[2]" valueReference="82" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_r[3]" valueReference="83" description="Rotation of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[1]" valueReference="84" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[2]" valueReference="85" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_r[3]" valueReference="86" description="Translation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[1]" valueReference="87" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[2]" valueReference="88" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_r[3]" valueReference="89" description="Rotation rate of the root, the sub-body's own axes (before mount_roll) (x_r of Klock (2017) (2.89), as used in the last step): the root-motion inputs of an aero FMU, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment" valueReference="90" description="Moment of the sub-body's loads about its hinge axis" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_deflection" valueReference="91" description="Elastic deflection normal to the fin at mid tip chord" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="92" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c[1]" valueReference="93" description="Thermal mode coordinate 1, shape 'pod1' (amplitude in K; training range [-2.917e+04, 0] K): POD mode 1 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[1]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[2]" valueReference="94" description="Thermal mode coordinate 2, shape 'pod2' (amplitude in K; training range [-4910, 1755] K): POD mode 2 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[2]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[3]" valueReference="95" description="Thermal mode coordinate 3, shape 'pod3' (amplitude in K; training range [-1337, 2368] K): POD mode 3 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[3]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[4]" valueReference="96" description="Thermal mode coordinate 4, shape 'pod4' (amplitude in K; training range [-1939, 340] K): POD mode 4 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[4]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[5]" valueReference="97" description="Thermal mode coordinate 5, shape 'pod5' (amplitude in K; training range [-396, 166.8] K): POD mode 5 of the IC3X fin's terminal-phase temperatures about 293.15 K (ThermalIc3xFin a[5]); the plate's mid-surface and top-minus-bottom carbon-carbon temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="98" description="First natural frequency of the current (thermally updated) reduced model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="quasi_static_above_hz" valueReference="99" description="Modes whose reference frequency is above this (Hz) are condensed quasi-statically (mode-acceleration method, SubBodyModel.with_quasi_static), the others stepped by the three-level scheme; 0 = none (every mode stepped)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[1]" valueReference="100" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[2]" valueReference="101" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[3]" valueReference="102" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[4]" valueReference="103" description="Initial amplitude of mode 4 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[5]" valueReference="104" description="Initial amplitude of mode 5 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[6]" valueReference="105" description="Initial amplitude of mode 6 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[7]" valueReference="106" description="Initial amplitude of mode 7 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[8]" valueReference="107" description="Initial amplitude of mode 8 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[9]" valueReference="108" description="Initial amplitude of mode 9 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[10]" valueReference="109" description="Initial amplitude of mode 10 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[11]" valueReference="110" description="Initial amplitude of mode 11 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[12]" valueReference="111" description="Initial amplitude of mode 12 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[13]" valueReference="112" description="Initial amplitude of mode 13 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[14]" valueReference="113" description="Initial amplitude of mode 14 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[15]" valueReference="114" description="Initial amplitude of mode 15 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[16]" valueReference="115" description="Initial amplitude of mode 16 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d0[17]" valueReference="116" description="Initial amplitude of mode 17 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[1]" valueReference="117" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[2]" valueReference="118" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[3]" valueReference="119" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[4]" valueReference="120" description="Initial rate of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[5]" valueReference="121" description="Initial rate of mode 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[6]" valueReference="122" description="Initial rate of mode 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[7]" valueReference="123" description="Initial rate of mode 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[8]" valueReference="124" description="Initial rate of mode 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[9]" valueReference="125" description="Initial rate of mode 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[10]" valueReference="126" description="Initial rate of mode 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[11]" valueReference="127" description="Initial rate of mode 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[12]" valueReference="128" description="Initial rate of mode 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[13]" valueReference="129" description="Initial rate of mode 13" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[14]" valueReference="130" description="Initial rate of mode 14" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[15]" valueReference="131" description="Initial rate of mode 15" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[16]" valueReference="132" description="Initial rate of mode 16" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_dot0[17]" valueReference="133" description="Initial rate of mode 17" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="99" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="99"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
