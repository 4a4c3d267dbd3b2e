<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="SixDofBody" guid="{40e0b60b-cc91-e87b-22b5-a84be6fa4907}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+3356f3b878f5" description="Main-body rigid-body flight mechanics: quaternion attitude, flat, round or WGS-84 rotating Earth with J2 gravity, 1976 U.S. Standard Atmosphere, Dormand-Prince 5(4) integration inside doStep (Klock 2017, section 4.3.1).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="SixDofBody" canNotUseMemoryManagementFunctions="true"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="ft/s2" factor="3.280839895013123"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
    <Category name="logStatusError" description="Log messages with fmi2Error status."/>
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.01"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+3356f3b878f5" codeHash="3356f3b878f54e16d2f501c95a7edf8f8f05d234cba12a373d7011619d4b42dd" bundle="hsvlib_3356f3b878f5" pythonfmu="0.7.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" description="Mass of the body" causality="parameter" variability="fixed" initial="exact">
      <Real start="1000" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx" valueReference="1" description="Moment of inertia about body x through the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="2" description="Moment of inertia about body y through the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real start="1000" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Izz" valueReference="3" description="Moment of inertia about body z through the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real start="1000" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy" valueReference="4" description="Product of inertia integral(x y dm); the tensor holds -Ixy" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz" valueReference="5" description="Product of inertia integral(x z dm); the tensor holds -Ixz" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz" valueReference="6" description="Product of inertia integral(y z dm); the tensor holds -Iyz" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="earth_model" valueReference="7" description="Earth model: 0 flat (constant g0, NED frame at the initial point), 1 round non-rotating, 2 WGS-84 rotating with J2 gravity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="lat0" valueReference="8" description="Initial geodetic latitude" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="lon0" valueReference="9" description="Initial longitude" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alt0" valueReference="10" description="Initial geodetic altitude above the ellipsoid (sphere); limits: the range of the 1976 U.S. Standard Atmosphere" causality="parameter" variability="fixed" initial="exact">
      <Real start="10000" unit="m" min="-5000.0" max="86000.0"/>
    </ScalarVariable>
    <ScalarVariable name="euler0[1]" valueReference="11" description="Initial Euler angles roll, pitch, yaw (3-2-1) to local NED, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="euler0[2]" valueReference="12" description="Initial Euler angles roll, pitch, yaw (3-2-1) to local NED, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="euler0[3]" valueReference="13" description="Initial Euler angles roll, pitch, yaw (3-2-1) to local NED, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="v_b0[1]" valueReference="14" description="Initial velocity relative to the Earth in body axes (u, v, w), component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_b0[2]" valueReference="15" description="Initial velocity relative to the Earth in body axes (u, v, w), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_b0[3]" valueReference="16" description="Initial velocity relative to the Earth in body axes (u, v, w), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b0[1]" valueReference="17" description="Initial body rates p, q, r relative to inertial space, body axes, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b0[2]" valueReference="18" description="Initial body rates p, q, r relative to inertial space, body axes, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b0[3]" valueReference="19" description="Initial body rates p, q, r relative to inertial space, body axes, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="20" description="Relative error tolerance of the Dormand-Prince integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10" min="1e-14" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="atol" valueReference="21" description="Absolute error tolerance of the Dormand-Prince integrator (on every state component, SI units)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10" min="1e-16" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="F1[1]" valueReference="22" description="Load port 1: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F1[2]" valueReference="23" description="Load port 1: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F1[3]" valueReference="24" description="Load port 1: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M1[1]" valueReference="25" description="Load port 1: moment in body axes about its application point r1, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M1[2]" valueReference="26" description="Load port 1: moment in body axes about its application point r1, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M1[3]" valueReference="27" description="Load port 1: moment in body axes about its application point r1, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r1[1]" valueReference="28" description="Load port 1: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r1[2]" valueReference="29" description="Load port 1: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r1[3]" valueReference="30" description="Load port 1: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F2[1]" valueReference="31" description="Load port 2: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2[2]" valueReference="32" description="Load port 2: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2[3]" valueReference="33" description="Load port 2: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M2[1]" valueReference="34" description="Load port 2: moment in body axes about its application point r2, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M2[2]" valueReference="35" description="Load port 2: moment in body axes about its application point r2, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M2[3]" valueReference="36" description="Load port 2: moment in body axes about its application point r2, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r2[1]" valueReference="37" description="Load port 2: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r2[2]" valueReference="38" description="Load port 2: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r2[3]" valueReference="39" description="Load port 2: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F3[1]" valueReference="40" description="Load port 3: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F3[2]" valueReference="41" description="Load port 3: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F3[3]" valueReference="42" description="Load port 3: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M3[1]" valueReference="43" description="Load port 3: moment in body axes about its application point r3, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M3[2]" valueReference="44" description="Load port 3: moment in body axes about its application point r3, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M3[3]" valueReference="45" description="Load port 3: moment in body axes about its application point r3, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r3[1]" valueReference="46" description="Load port 3: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r3[2]" valueReference="47" description="Load port 3: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r3[3]" valueReference="48" description="Load port 3: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F4[1]" valueReference="49" description="Load port 4: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F4[2]" valueReference="50" description="Load port 4: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F4[3]" valueReference="51" description="Load port 4: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M4[1]" valueReference="52" description="Load port 4: moment in body axes about its application point r4, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M4[2]" valueReference="53" description="Load port 4: moment in body axes about its application point r4, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M4[3]" valueReference="54" description="Load port 4: moment in body axes about its application point r4, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r4[1]" valueReference="55" description="Load port 4: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r4[2]" valueReference="56" description="Load port 4: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r4[3]" valueReference="57" description="Load port 4: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F5[1]" valueReference="58" description="Load port 5: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F5[2]" valueReference="59" description="Load port 5: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F5[3]" valueReference="60" description="Load port 5: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M5[1]" valueReference="61" description="Load port 5: moment in body axes about its application point r5, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M5[2]" valueReference="62" description="Load port 5: moment in body axes about its application point r5, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M5[3]" valueReference="63" description="Load port 5: moment in body axes about its application point r5, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r5[1]" valueReference="64" description="Load port 5: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r5[2]" valueReference="65" description="Load port 5: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r5[3]" valueReference="66" description="Load port 5: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F6[1]" valueReference="67" description="Load port 6: force in body axes, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F6[2]" valueReference="68" description="Load port 6: force in body axes, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F6[3]" valueReference="69" description="Load port 6: force in body axes, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M6[1]" valueReference="70" description="Load port 6: moment in body axes about its application point r6, component 1" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M6[2]" valueReference="71" description="Load port 6: moment in body axes about its application point r6, component 2" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M6[3]" valueReference="72" description="Load port 6: moment in body axes about its application point r6, component 3" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="r6[1]" valueReference="73" description="Load port 6: application point in body axes from the centre of gravity, component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r6[2]" valueReference="74" description="Load port 6: application point in body axes from the centre of gravity, component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r6[3]" valueReference="75" description="Load port 6: application point in body axes from the centre of gravity, component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r_e[1]" valueReference="76" description="Position of the centre of gravity: ECEF for the round and WGS-84 models, NED from the initial point for the flat model, component 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r_e[2]" valueReference="77" description="Position of the centre of gravity: ECEF for the round and WGS-84 models, NED from the initial point for the flat model, component 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r_e[3]" valueReference="78" description="Position of the centre of gravity: ECEF for the round and WGS-84 models, NED from the initial point for the flat model, component 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lat" valueReference="79" description="Geodetic latitude" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="lon" valueReference="80" description="Longitude" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alt" valueReference="81" description="Geodetic altitude" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="euler[1]" valueReference="82" description="Euler angles roll, pitch, yaw (3-2-1) relative to local NED, component 1" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="euler[2]" valueReference="83" description="Euler angles roll, pitch, yaw (3-2-1) relative to local NED, component 2" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="euler[3]" valueReference="84" description="Euler angles roll, pitch, yaw (3-2-1) relative to local NED, component 3" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_att[1]" valueReference="85" description="Attitude quaternion body to state frame (scalar first), component 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_att[2]" valueReference="86" description="Attitude quaternion body to state frame (scalar first), component 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_att[3]" valueReference="87" description="Attitude quaternion body to state frame (scalar first), component 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_att[4]" valueReference="88" description="Attitude quaternion body to state frame (scalar first), component 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_b[1]" valueReference="89" description="Velocity relative to the Earth in body axes (u, v, w), component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_b[2]" valueReference="90" description="Velocity relative to the Earth in body axes (u, v, w), component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_b[3]" valueReference="91" description="Velocity relative to the Earth in body axes (u, v, w), component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ned[1]" valueReference="92" description="Velocity relative to the Earth in local NED axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ned[2]" valueReference="93" description="Velocity relative to the Earth in local NED axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ned[3]" valueReference="94" description="Velocity relative to the Earth in local NED axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[1]" valueReference="95" description="Body rates p, q, r relative to inertial space, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[2]" valueReference="96" description="Body rates p, q, r relative to inertial space, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[3]" valueReference="97" description="Body rates p, q, r relative to inertial space, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_b[1]" valueReference="98" description="Inertial acceleration of the centre of gravity in body axes (gravity included), component 1" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_b[2]" valueReference="99" description="Inertial acceleration of the centre of gravity in body axes (gravity included), component 2" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_b[3]" valueReference="100" description="Inertial acceleration of the centre of gravity in body axes (gravity included), component 3" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f_b[1]" valueReference="101" description="Specific force (what an accelerometer at the centre of gravity reads) in body axes, component 1" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f_b[2]" valueReference="102" description="Specific force (what an accelerometer at the centre of gravity reads) in body axes, component 2" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f_b[3]" valueReference="103" description="Specific force (what an accelerometer at the centre of gravity reads) in body axes, component 3" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="omegadot_b[1]" valueReference="104" description="Angular acceleration relative to inertial space, body axes, component 1" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="omegadot_b[2]" valueReference="105" description="Angular acceleration relative to inertial space, body axes, component 2" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="omegadot_b[3]" valueReference="106" description="Angular acceleration relative to inertial space, body axes, component 3" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="107" description="Flight-path angle relative to the Earth" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="108" description="Airspeed (no wind: speed relative to the Earth)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="Mach" valueReference="109" description="Mach number" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="qbar" valueReference="110" description="Dynamic pressure" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="111" description="Angle of attack atan2(w, u)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="112" description="Sideslip angle asin(v / V)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="113" description="Freestream static pressure (1976 U.S. Standard Atmosphere)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="114" description="Freestream static temperature (1976 U.S. Standard Atmosphere)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="rho_inf" valueReference="115" description="Freestream density (1976 U.S. Standard Atmosphere)" causality="output" variability="continuous">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="a_inf" valueReference="116" description="Freestream speed of sound" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="g_local" valueReference="117" description="Magnitude of the local gravitational acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="23 24 25 26 27 28 32 33 34 35 36 37 41 42 43 44 45 46 50 51 52 53 54 55 59 60 61 62 63 64 68 69 70 71 72 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
