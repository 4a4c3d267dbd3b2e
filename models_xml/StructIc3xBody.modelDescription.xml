<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructIc3xBody" guid="{af1a0d3e-1833-9ca6-8078-111ef070b601}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="IC3X body structure, free main body in its elastic beam modes (Klock 2017, section 2.7.1): generalised aerodynamic forces and fin interface loads in, modal amplitudes and the elastic motion of the fin roots out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructIc3xBody" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" inputTiming="end" dataRecipe="a608719f733d31ce6cc273f2474408191588b9ec4bfa07175a2d5504b580b9f7"/>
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
    <ScalarVariable name="Q[4]" valueReference="3" description="Generalised aerodynamic force on mode 4" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[5]" valueReference="4" description="Generalised aerodynamic force on mode 5" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[6]" valueReference="5" description="Generalised aerodynamic force on mode 6" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[1]" valueReference="6" description="Interface force on the body at fin1's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[2]" valueReference="7" description="Interface force on the body at fin1's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att1[3]" valueReference="8" description="Interface force on the body at fin1's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[1]" valueReference="9" description="Interface force on the body at fin2's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[2]" valueReference="10" description="Interface force on the body at fin2's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att2[3]" valueReference="11" description="Interface force on the body at fin2's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[1]" valueReference="12" description="Interface force on the body at fin3's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[2]" valueReference="13" description="Interface force on the body at fin3's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att3[3]" valueReference="14" description="Interface force on the body at fin3's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[1]" valueReference="15" description="Interface force on the body at fin4's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[2]" valueReference="16" description="Interface force on the body at fin4's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_att4[3]" valueReference="17" description="Interface force on the body at fin4's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[1]" valueReference="18" description="Interface moment on the body at fin1's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[2]" valueReference="19" description="Interface moment on the body at fin1's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att1[3]" valueReference="20" description="Interface moment on the body at fin1's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[1]" valueReference="21" description="Interface moment on the body at fin2's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[2]" valueReference="22" description="Interface moment on the body at fin2's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att2[3]" valueReference="23" description="Interface moment on the body at fin2's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[1]" valueReference="24" description="Interface moment on the body at fin3's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[2]" valueReference="25" description="Interface moment on the body at fin3's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att3[3]" valueReference="26" description="Interface moment on the body at fin3's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[1]" valueReference="27" description="Interface moment on the body at fin4's root, body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[2]" valueReference="28" description="Interface moment on the body at fin4's root, body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_att4[3]" valueReference="29" description="Interface moment on the body at fin4's root, body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="30" description="Amplitude of mode 1 (vertical bending 1, 51.2 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="31" description="Amplitude of mode 2 (lateral bending 1, 51.2 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="32" description="Amplitude of mode 3 (vertical bending 2, 123.7 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="33" description="Amplitude of mode 4 (lateral bending 2, 123.7 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="34" description="Amplitude of mode 5 (torsion 1, 219 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="35" description="Amplitude of mode 6 (vertical bending 3, 235.3 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="36" description="Rate of mode 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="37" description="Rate of mode 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="38" description="Rate of mode 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[4]" valueReference="39" description="Rate of mode 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[5]" valueReference="40" description="Rate of mode 5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[6]" valueReference="41" description="Rate of mode 6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[1]" valueReference="42" description="Elastic translation of the body at fin1's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[2]" valueReference="43" description="Elastic translation of the body at fin1's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att1[3]" valueReference="44" description="Elastic translation of the body at fin1's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[1]" valueReference="45" description="Elastic rotation of the body at fin1's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[2]" valueReference="46" description="Elastic rotation of the body at fin1's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att1[3]" valueReference="47" description="Elastic rotation of the body at fin1's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[1]" valueReference="48" description="Elastic translation rate of the body at fin1's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[2]" valueReference="49" description="Elastic translation rate of the body at fin1's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att1[3]" valueReference="50" description="Elastic translation rate of the body at fin1's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[1]" valueReference="51" description="Elastic rotation rate of the body at fin1's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[2]" valueReference="52" description="Elastic rotation rate of the body at fin1's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att1[3]" valueReference="53" description="Elastic rotation rate of the body at fin1's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[1]" valueReference="54" description="Elastic translation of the body at fin2's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[2]" valueReference="55" description="Elastic translation of the body at fin2's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att2[3]" valueReference="56" description="Elastic translation of the body at fin2's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[1]" valueReference="57" description="Elastic rotation of the body at fin2's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[2]" valueReference="58" description="Elastic rotation of the body at fin2's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att2[3]" valueReference="59" description="Elastic rotation of the body at fin2's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[1]" valueReference="60" description="Elastic translation rate of the body at fin2's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[2]" valueReference="61" description="Elastic translation rate of the body at fin2's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att2[3]" valueReference="62" description="Elastic translation rate of the body at fin2's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[1]" valueReference="63" description="Elastic rotation rate of the body at fin2's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[2]" valueReference="64" description="Elastic rotation rate of the body at fin2's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att2[3]" valueReference="65" description="Elastic rotation rate of the body at fin2's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[1]" valueReference="66" description="Elastic translation of the body at fin3's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[2]" valueReference="67" description="Elastic translation of the body at fin3's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att3[3]" valueReference="68" description="Elastic translation of the body at fin3's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[1]" valueReference="69" description="Elastic rotation of the body at fin3's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[2]" valueReference="70" description="Elastic rotation of the body at fin3's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att3[3]" valueReference="71" description="Elastic rotation of the body at fin3's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[1]" valueReference="72" description="Elastic translation rate of the body at fin3's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[2]" valueReference="73" description="Elastic translation rate of the body at fin3's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att3[3]" valueReference="74" description="Elastic translation rate of the body at fin3's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[1]" valueReference="75" description="Elastic rotation rate of the body at fin3's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[2]" valueReference="76" description="Elastic rotation rate of the body at fin3's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att3[3]" valueReference="77" description="Elastic rotation rate of the body at fin3's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[1]" valueReference="78" description="Elastic translation of the body at fin4's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[2]" valueReference="79" description="Elastic translation of the body at fin4's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_att4[3]" valueReference="80" description="Elastic translation of the body at fin4's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[1]" valueReference="81" description="Elastic rotation of the body at fin4's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[2]" valueReference="82" description="Elastic rotation of the body at fin4's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_att4[3]" valueReference="83" description="Elastic rotation of the body at fin4's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[1]" valueReference="84" description="Elastic translation rate of the body at fin4's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[2]" valueReference="85" description="Elastic translation rate of the body at fin4's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_dot_att4[3]" valueReference="86" description="Elastic translation rate of the body at fin4's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[1]" valueReference="87" description="Elastic rotation rate of the body at fin4's root, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[2]" valueReference="88" description="Elastic rotation rate of the body at fin4's root, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot_att4[3]" valueReference="89" description="Elastic rotation rate of the body at fin4's root, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="90" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c[1]" valueReference="91" description="Thermal mode coordinate 1, shape 'pod1' (amplitude in K; training range [-4.476e+04, 0] K): ThermalIc3xBody a[1]: the coordinate of the body thermal ROM's POD mode 1 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[2]" valueReference="92" description="Thermal mode coordinate 2, shape 'pod2' (amplitude in K; training range [-6593, 2452] K): ThermalIc3xBody a[2]: the coordinate of the body thermal ROM's POD mode 2 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[3]" valueReference="93" description="Thermal mode coordinate 3, shape 'pod3' (amplitude in K; training range [-2561, 1509] K): ThermalIc3xBody a[3]: the coordinate of the body thermal ROM's POD mode 3 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[4]" valueReference="94" description="Thermal mode coordinate 4, shape 'pod4' (amplitude in K; training range [-2252, 1072] K): ThermalIc3xBody a[4]: the coordinate of the body thermal ROM's POD mode 4 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[5]" valueReference="95" description="Thermal mode coordinate 5, shape 'pod5' (amplitude in K; training range [-324.6, 1059] K): ThermalIc3xBody a[5]: the coordinate of the body thermal ROM's POD mode 5 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[6]" valueReference="96" description="Thermal mode coordinate 6, shape 'pod6' (amplitude in K; training range [-224.3, 338.9] K): ThermalIc3xBody a[6]: the coordinate of the body thermal ROM's POD mode 6 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[7]" valueReference="97" description="Thermal mode coordinate 7, shape 'pod7' (amplitude in K; training range [-151.3, 99.58] K): ThermalIc3xBody a[7]: the coordinate of the body thermal ROM's POD mode 7 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[8]" valueReference="98" description="Thermal mode coordinate 8, shape 'pod8' (amplitude in K; training range [-64.16, 40.19] K): ThermalIc3xBody a[8]: the coordinate of the body thermal ROM's POD mode 8 about 293.15 K (builders/thermal_vehicle/body.py)" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="99" description="First natural frequency of the current (thermally updated) modal model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="100" description="1 = exact modal step, loads held over the step (for loads given at the step's start or as window means); 2 = the three-level scheme of the sub-bodies (2.106-2.116), Q averaged over three levels, interface loads as level-n values: the consistent choice when sub-bodies (SubBodyStructure) are attached (default if the body has attachments). 2 needs this step's END values of Q and of the interface loads (the FMU declares it, hsv-cosim annotation inputTiming, and the hsv master hands it end values; window means make it first order)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[1]" valueReference="101" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[2]" valueReference="102" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[3]" valueReference="103" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[4]" valueReference="104" description="Initial amplitude of mode 4 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[5]" valueReference="105" description="Initial amplitude of mode 5 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[6]" valueReference="106" description="Initial amplitude of mode 6 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[1]" valueReference="107" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[2]" valueReference="108" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[3]" valueReference="109" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[4]" valueReference="110" description="Initial rate of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[5]" valueReference="111" description="Initial rate of mode 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[6]" valueReference="112" description="Initial rate of mode 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="100" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="100"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
