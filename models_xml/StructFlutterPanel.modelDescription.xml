<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructFlutterPanel" guid="{5ade6d24-b5a9-dabb-9a83-42bb2b3e41c8}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="The 2-D flutter panel's in-vacuo modes (free-body form, no damping).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructFlutterPanel" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.0005"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" dataRecipe="9a94d7076fb585648f9a7aa69625f836132e66557a6cea3c54a6e2dba09ac010"/>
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
    <ScalarVariable name="Q[7]" valueReference="6" description="Generalised aerodynamic force on mode 7" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[8]" valueReference="7" description="Generalised aerodynamic force on mode 8" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="8" description="Amplitude of mode 1 (panel mode 1, 19.87 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="9" description="Amplitude of mode 2 (panel mode 2, 79.48 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="10" description="Amplitude of mode 3 (panel mode 3, 178.8 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="11" description="Amplitude of mode 4 (panel mode 4, 317.9 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="12" description="Amplitude of mode 5 (panel mode 5, 496.7 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="13" description="Amplitude of mode 6 (panel mode 6, 715.3 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[7]" valueReference="14" description="Amplitude of mode 7 (panel mode 7, 973.7 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[8]" valueReference="15" description="Amplitude of mode 8 (panel mode 8, 1272 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="16" description="Rate of mode 1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="17" description="Rate of mode 2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="18" description="Rate of mode 3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[4]" valueReference="19" description="Rate of mode 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[5]" valueReference="20" description="Rate of mode 5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[6]" valueReference="21" description="Rate of mode 6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[7]" valueReference="22" description="Rate of mode 7" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[8]" valueReference="23" description="Rate of mode 8" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="24" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="25" description="First natural frequency of the current (thermally updated) modal model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="26" description="1 = exact modal step, loads held over the step (for loads given at the step's start or as window means); 2 = the three-level scheme of the sub-bodies (2.106-2.116), Q averaged over three levels, interface loads as level-n values: the consistent choice when sub-bodies (SubBodyStructure) are attached (default if the body has attachments). 2 needs this step's END values of Q and of the interface loads (the FMU declares it, hsv-cosim annotation inputTiming, and the hsv master hands it end values; window means make it first order)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[1]" valueReference="27" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[2]" valueReference="28" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[3]" valueReference="29" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[4]" valueReference="30" description="Initial amplitude of mode 4 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[5]" valueReference="31" description="Initial amplitude of mode 5 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[6]" valueReference="32" description="Initial amplitude of mode 6 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[7]" valueReference="33" description="Initial amplitude of mode 7 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[8]" valueReference="34" description="Initial amplitude of mode 8 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[1]" valueReference="35" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[2]" valueReference="36" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[3]" valueReference="37" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[4]" valueReference="38" description="Initial rate of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[5]" valueReference="39" description="Initial rate of mode 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[6]" valueReference="40" description="Initial rate of mode 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[7]" valueReference="41" description="Initial rate of mode 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[8]" valueReference="42" description="Initial rate of mode 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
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
      <Unknown index="26" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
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
      <Unknown index="26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
