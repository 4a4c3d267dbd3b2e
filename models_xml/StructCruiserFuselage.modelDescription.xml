<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructCruiserFuselage" guid="{443f6ce9-d521-5454-e1ea-3b7caafac35f}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="AFRL cruiser fuselage structure, free main body in the three elastic modes of the Table 5.1 beam pair (Klock 2017, sections 2.7.1, 5.1.1: longitudinal bending, torsion, lateral bending): generalised aerodynamic forces and the four surfaces' interface loads in, modal amplitudes and the elastic motion of the surfaces' hinge points out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructCruiserFuselage" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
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
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" inputTiming="end" dataRecipe="d95389ed49d5acb455fad36ea78915bcf8d6904ff19bafb4100ad54420860a7c"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="Q[1]" valueReference="0" description="Generalised aerodynamic force on mode 1" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[2]" valueReference="1" description="Generalised aerodynamic force on mode 2" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[3]" valueReference="2" description="Generalised aerodynamic force on mode 3" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[1]" valueReference="3" description="Interface force on the body at elevon_l's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[2]" valueReference="4" description="Interface force on the body at elevon_l's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[3]" valueReference="5" description="Interface force on the body at elevon_l's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[1]" valueReference="6" description="Interface force on the body at elevon_r's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[2]" valueReference="7" description="Interface force on the body at elevon_r's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[3]" valueReference="8" description="Interface force on the body at elevon_r's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[1]" valueReference="9" description="Interface force on the body at rudder_l's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[2]" valueReference="10" description="Interface force on the body at rudder_l's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[3]" valueReference="11" description="Interface force on the body at rudder_l's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[1]" valueReference="12" description="Interface force on the body at rudder_r's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[2]" valueReference="13" description="Interface force on the body at rudder_r's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[3]" valueReference="14" description="Interface force on the body at rudder_r's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[1]" valueReference="15" description="Interface moment on the body at elevon_l's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[2]" valueReference="16" description="Interface moment on the body at elevon_l's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[3]" valueReference="17" description="Interface moment on the body at elevon_l's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[1]" valueReference="18" description="Interface moment on the body at elevon_r's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[2]" valueReference="19" description="Interface moment on the body at elevon_r's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[3]" valueReference="20" description="Interface moment on the body at elevon_r's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[1]" valueReference="21" description="Interface moment on the body at rudder_l's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[2]" valueReference="22" description="Interface moment on the body at rudder_l's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[3]" valueReference="23" description="Interface moment on the body at rudder_l's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[1]" valueReference="24" description="Interface moment on the body at rudder_r's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[2]" valueReference="25" description="Interface moment on the body at rudder_r's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[3]" valueReference="26" description="Interface moment on the body at rudder_r's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="27" description="Amplitude of mode 1 (fuselage vertical bending 1, 9.51 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="28" description="Amplitude of mode 2 (fuselage torsion 1, 19.78 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="29" description="Amplitude of mode 3 (fuselage lateral bending 1, 26.91 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="30" description="Rate of mode 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="31" description="Rate of mode 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="32" description="Rate of mode 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[1]" valueReference="33" description="Elastic translation of the body at elevon_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[2]" valueReference="34" description="Elastic translation of the body at elevon_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[3]" valueReference="35" description="Elastic translation of the body at elevon_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[1]" valueReference="36" description="Elastic rotation of the body at elevon_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[2]" valueReference="37" description="Elastic rotation of the body at elevon_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[3]" valueReference="38" description="Elastic rotation of the body at elevon_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[1]" valueReference="39" description="Elastic translation rate of the body at elevon_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[2]" valueReference="40" description="Elastic translation rate of the body at elevon_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[3]" valueReference="41" description="Elastic translation rate of the body at elevon_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[1]" valueReference="42" description="Elastic rotation rate of the body at elevon_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[2]" valueReference="43" description="Elastic rotation rate of the body at elevon_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[3]" valueReference="44" description="Elastic rotation rate of the body at elevon_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[1]" valueReference="45" description="Elastic translation of the body at elevon_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[2]" valueReference="46" description="Elastic translation of the body at elevon_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[3]" valueReference="47" description="Elastic translation of the body at elevon_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[1]" valueReference="48" description="Elastic rotation of the body at elevon_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[2]" valueReference="49" description="Elastic rotation of the body at elevon_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[3]" valueReference="50" description="Elastic rotation of the body at elevon_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[1]" valueReference="51" description="Elastic translation rate of the body at elevon_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[2]" valueReference="52" description="Elastic translation rate of the body at elevon_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[3]" valueReference="53" description="Elastic translation rate of the body at elevon_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[1]" valueReference="54" description="Elastic rotation rate of the body at elevon_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[2]" valueReference="55" description="Elastic rotation rate of the body at elevon_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[3]" valueReference="56" description="Elastic rotation rate of the body at elevon_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[1]" valueReference="57" description="Elastic translation of the body at rudder_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[2]" valueReference="58" description="Elastic translation of the body at rudder_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[3]" valueReference="59" description="Elastic translation of the body at rudder_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[1]" valueReference="60" description="Elastic rotation of the body at rudder_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[2]" valueReference="61" description="Elastic rotation of the body at rudder_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[3]" valueReference="62" description="Elastic rotation of the body at rudder_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[1]" valueReference="63" description="Elastic translation rate of the body at rudder_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[2]" valueReference="64" description="Elastic translation rate of the body at rudder_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[3]" valueReference="65" description="Elastic translation rate of the body at rudder_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[1]" valueReference="66" description="Elastic rotation rate of the body at rudder_l's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[2]" valueReference="67" description="Elastic rotation rate of the body at rudder_l's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[3]" valueReference="68" description="Elastic rotation rate of the body at rudder_l's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[1]" valueReference="69" description="Elastic translation of the body at rudder_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[2]" valueReference="70" description="Elastic translation of the body at rudder_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[3]" valueReference="71" description="Elastic translation of the body at rudder_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[1]" valueReference="72" description="Elastic rotation of the body at rudder_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[2]" valueReference="73" description="Elastic rotation of the body at rudder_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[3]" valueReference="74" description="Elastic rotation of the body at rudder_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[1]" valueReference="75" description="Elastic translation rate of the body at rudder_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[2]" valueReference="76" description="Elastic translation rate of the body at rudder_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[3]" valueReference="77" description="Elastic translation rate of the body at rudder_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[1]" valueReference="78" description="Elastic rotation rate of the body at rudder_r's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[2]" valueReference="79" description="Elastic rotation rate of the body at rudder_r's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[3]" valueReference="80" description="Elastic rotation rate of the body at rudder_r's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="81" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="82" description="First natural frequency of the current (thermally updated) modal model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="83" description="1 = exact modal step, loads held over the step (for loads given at the step's start or as window means); 2 = the three-level scheme of the sub-bodies (2.106-2.116), Q averaged over three levels, interface loads as level-n values: the consistent choice when sub-bodies (SubBodyStructure) are attached (default if the body has attachments). 2 needs this step's END values of Q and of the interface loads (the FMU declares it, hsv-cosim annotation inputTiming, and the hsv master hands it end values; window means make it first order)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[1]" valueReference="84" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[2]" valueReference="85" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[3]" valueReference="86" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[1]" valueReference="87" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[2]" valueReference="88" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[3]" valueReference="89" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="83" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
