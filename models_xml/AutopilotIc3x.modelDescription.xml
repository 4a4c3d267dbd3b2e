<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="AutopilotIc3x" guid="{4b5db5ac-fcea-d05c-619c-39ff118efb81}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+c592fbab9156" description="IC3X pitch autopilot tracking a commanded angle of attack: PI on the alpha error with pitch-rate damping and trim feed-forward, gains scheduled on dynamic pressure and airspeed (the design poles placed on the cruise short-period model, Mach 6 at 22.9 km, scaled to them) or fixed, conditional-integration anti-windup, deflection- and rate-limited first-order actuator, x-configuration fin mixing (d, d, -d, -d).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="AutopilotIc3x" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="bar" factor="1e-05"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
    <Category name="logStatusError" description="Log messages with fmi2Error status."/>
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.002"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+c592fbab9156" codeHash="c592fbab9156ba38078ad3b24d39c2b45eeac0caf5704d876fd9b8b7466784b7" bundle="hsvlib_c592fbab9156" pythonfmu="0.7.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="k_p" valueReference="0" description="Proportional gain on the alpha error e = alpha_cmd - alpha (rad of fin per rad), flown with schedule = false" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.5187074069662994" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_i" valueReference="1" description="Integral gain on the alpha error: the fin deflection rate (rad/s) per rad of error, flown with schedule = false" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.359940569775092" unit="rad/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_q" valueReference="2" description="Pitch-rate feedback gain (rad of fin per rad/s), flown with schedule = false" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1398893701574619" unit="s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_trim" valueReference="3" description="Feed-forward pitch deflection (the trim), also the actuator's initial deflection" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_max" valueReference="4" description="Fin deflection limit (+-)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2617993877991494" unit="rad" displayUnit="deg" min="1e-06" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_max" valueReference="5" description="Fin deflection rate limit (+-)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.490658503988659" unit="rad/s" displayUnit="deg/s" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_actuator" valueReference="6" description="Time constant of the first-order actuator lag (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" unit="s" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule" valueReference="7" description="Gains scheduled on the dynamic pressure and airspeed (the design poles placed at every step); false: the fixed gains k_p, k_i, k_q" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_cmd" valueReference="8" description="Commanded angle of attack" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="9" description="Angle of attack (the 6-DOF body's alpha)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="10" description="Pitch rate (the 6-DOF body's omega_b[2])" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd" valueReference="11" description="Commanded pitch rate, the rate the commanded path needs (the rate feedback acts on q - q_cmd)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="qbar" valueReference="12" description="Dynamic pressure (the 6-DOF body's qbar): the gain schedule's; start: the cruise fit's, Mach 6 at 22.9 km" causality="input" variability="continuous">
      <Real start="88725.4087" unit="Pa" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="13" description="Airspeed (the 6-DOF body's V): the gain schedule's; start: the cruise fit's" causality="input" variability="continuous">
      <Real start="1781.89362" unit="m/s" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[1]" valueReference="14" description="Fin deflections, x-configuration pitch mixing (d, d, -d, -d), component 1" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta[2]" valueReference="15" description="Fin deflections, x-configuration pitch mixing (d, d, -d, -d), component 2" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta[3]" valueReference="16" description="Fin deflections, x-configuration pitch mixing (d, d, -d, -d), component 3" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta[4]" valueReference="17" description="Fin deflections, x-configuration pitch mixing (d, d, -d, -d), component 4" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[1]" valueReference="18" description="Fin deflection rates over the last step (connect to the aero FMU's delta_dot), component 1" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[2]" valueReference="19" description="Fin deflection rates over the last step (connect to the aero FMU's delta_dot), component 2" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[3]" valueReference="20" description="Fin deflection rates over the last step (connect to the aero FMU's delta_dot), component 3" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[4]" valueReference="21" description="Fin deflection rates over the last step (connect to the aero FMU's delta_dot), component 4" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_pitch" valueReference="22" description="Pitch deflection d of the actuator" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_cmd" valueReference="23" description="Unlimited pitch deflection command of the last step (at initialization: of the initial inputs)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_error" valueReference="24" description="Alpha error alpha_cmd - alpha at the last step's start (at initialization: of the initial inputs)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="integral_term" valueReference="25" description="The integral term z of the command, z' = k_i e (anti-windup: held while saturated)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gain_p" valueReference="26" description="Proportional gain of the last step (at initialization: of the initial inputs), scheduled or the parameter k_p" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="gain_i" valueReference="27" description="Integral gain of the last step (at initialization: of the initial inputs), scheduled or the parameter k_i" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gain_q" valueReference="28" description="Pitch-rate gain of the last step (at initialization: of the initial inputs), scheduled or the parameter k_q" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
