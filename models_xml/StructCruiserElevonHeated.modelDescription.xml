<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="StructCruiserElevonHeated" guid="{a8045f6c-e86a-a797-ab0f-6c2e50c2f93e}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+30291731b5a7" description="The AFRL cruiser's control surface alone, clamped on its pivot, in its 15 fixed-interface modes (free-body form, undamped) with its thermoelastic stiffness on the ThermalCruiserElevon coordinates c (Klock 2017, sections 2.8, 6.1.3; builders/heated_elevon.py).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="StructCruiserElevonHeated" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.0005"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+30291731b5a7" codeHash="30291731b5a7504b76ae5810ed4e856e7d91006a20222b5331a006f935c9d014" bundle="hsvlib_30291731b5a7" pythonfmu="0.7.0" dataRecipe="a3e0765eeb0cca7045ccaae78a834cba985d61229f017ed3d68603ef2fd44cb1"/>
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
    <ScalarVariable name="Q[9]" valueReference="8" description="Generalised aerodynamic force on mode 9" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[10]" valueReference="9" description="Generalised aerodynamic force on mode 10" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[11]" valueReference="10" description="Generalised aerodynamic force on mode 11" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[12]" valueReference="11" description="Generalised aerodynamic force on mode 12" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[13]" valueReference="12" description="Generalised aerodynamic force on mode 13" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[14]" valueReference="13" description="Generalised aerodynamic force on mode 14" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q[15]" valueReference="14" description="Generalised aerodynamic force on mode 15" causality="input" variability="continuous">
      <Real start="0" min="-1000000000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="15" description="Amplitude of mode 1 (elevon_l mode 1, 7.745 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="16" description="Amplitude of mode 2 (elevon_l mode 2, 14.2 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="17" description="Amplitude of mode 3 (elevon_l mode 3, 29.6 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="18" description="Amplitude of mode 4 (elevon_l mode 4, 31.18 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="19" description="Amplitude of mode 5 (elevon_l mode 5, 40.23 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="20" description="Amplitude of mode 6 (elevon_l mode 6, 45.11 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[7]" valueReference="21" description="Amplitude of mode 7 (elevon_l mode 7, 62.15 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[8]" valueReference="22" description="Amplitude of mode 8 (elevon_l mode 8, 66.52 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[9]" valueReference="23" description="Amplitude of mode 9 (elevon_l mode 9, 73.63 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[10]" valueReference="24" description="Amplitude of mode 10 (elevon_l mode 10, 87.96 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[11]" valueReference="25" description="Amplitude of mode 11 (elevon_l mode 11, 93.77 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[12]" valueReference="26" description="Amplitude of mode 12 (elevon_l mode 12, 99.18 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[13]" valueReference="27" description="Amplitude of mode 13 (elevon_l mode 13, 102.6 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[14]" valueReference="28" description="Amplitude of mode 14 (elevon_l mode 14, 111.8 Hz)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta[15]" valueReference="29" description="Amplitude of mode 15 (elevon_l mode 15, 118.8 Hz)" causality="output" variability="continuous">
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
    <ScalarVariable name="eta_dot[4]" valueReference="33" description="Rate of mode 4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[5]" valueReference="34" description="Rate of mode 5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[6]" valueReference="35" description="Rate of mode 6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[7]" valueReference="36" description="Rate of mode 7" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[8]" valueReference="37" description="Rate of mode 8" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[9]" valueReference="38" description="Rate of mode 9" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[10]" valueReference="39" description="Rate of mode 10" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[11]" valueReference="40" description="Rate of mode 11" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[12]" valueReference="41" description="Rate of mode 12" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[13]" valueReference="42" description="Rate of mode 13" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[14]" valueReference="43" description="Rate of mode 14" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[15]" valueReference="44" description="Rate of mode 15" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="static_start" valueReference="45" description="Start from the static deflection under the loads of the first step (no start transient); the outputs before it are those of the static state under the inputs set" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c[1]" valueReference="46" description="Thermal mode coordinate 1, shape 'pod1' (amplitude in K; training range [-7890, 8.679e+04] K): POD mode 1 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[1]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[2]" valueReference="47" description="Thermal mode coordinate 2, shape 'pod2' (amplitude in K; training range [-2.231e+04, 1.693e+04] K): POD mode 2 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[2]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[3]" valueReference="48" description="Thermal mode coordinate 3, shape 'pod3' (amplitude in K; training range [-1.695e+04, 8371] K): POD mode 3 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[3]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[4]" valueReference="49" description="Thermal mode coordinate 4, shape 'pod4' (amplitude in K; training range [-4229, 4936] K): POD mode 4 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[4]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[5]" valueReference="50" description="Thermal mode coordinate 5, shape 'pod5' (amplitude in K; training range [-3567, 3341] K): POD mode 5 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[5]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[6]" valueReference="51" description="Thermal mode coordinate 6, shape 'pod6' (amplitude in K; training range [-2306, 1602] K): POD mode 6 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[6]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[7]" valueReference="52" description="Thermal mode coordinate 7, shape 'pod7' (amplitude in K; training range [-1155, 1180] K): POD mode 7 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[7]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[8]" valueReference="53" description="Thermal mode coordinate 8, shape 'pod8' (amplitude in K; training range [-693.5, 924.8] K): POD mode 8 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[8]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[9]" valueReference="54" description="Thermal mode coordinate 9, shape 'pod9' (amplitude in K; training range [-512.2, 450] K): POD mode 9 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[9]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[10]" valueReference="55" description="Thermal mode coordinate 10, shape 'pod10' (amplitude in K; training range [-446.4, 431.4] K): POD mode 10 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[10]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[11]" valueReference="56" description="Thermal mode coordinate 11, shape 'pod11' (amplitude in K; training range [-386.1, 713.7] K): POD mode 11 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[11]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[12]" valueReference="57" description="Thermal mode coordinate 12, shape 'pod12' (amplitude in K; training range [-639.8, 600.3] K): POD mode 12 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[12]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[13]" valueReference="58" description="Thermal mode coordinate 13, shape 'pod13' (amplitude in K; training range [-438.6, 295.4] K): POD mode 13 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[13]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c[14]" valueReference="59" description="Thermal mode coordinate 14, shape 'pod14' (amplitude in K; training range [-268.1, 306.2] K): POD mode 14 of the cruiser control surface's temperatures about 293.15 K at 10 km (ThermalCruiserElevon a[14]); the plate's mean and top-minus-bottom skin temperatures of the mode" causality="input" variability="continuous">
      <Real start="0" unit="K" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="60" description="First natural frequency of the current (thermally updated) modal model" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="61" description="1 = exact modal step, loads held over the step (for loads given at the step's start or as window means); 2 = the three-level scheme of the sub-bodies (2.106-2.116), Q averaged over three levels, interface loads as level-n values: the consistent choice when sub-bodies (SubBodyStructure) are attached (default if the body has attachments). 2 needs this step's END values of Q and of the interface loads (the FMU declares it, hsv-cosim annotation inputTiming, and the hsv master hands it end values; window means make it first order)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[1]" valueReference="62" description="Initial amplitude of mode 1 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[2]" valueReference="63" description="Initial amplitude of mode 2 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[3]" valueReference="64" description="Initial amplitude of mode 3 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[4]" valueReference="65" description="Initial amplitude of mode 4 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[5]" valueReference="66" description="Initial amplitude of mode 5 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[6]" valueReference="67" description="Initial amplitude of mode 6 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[7]" valueReference="68" description="Initial amplitude of mode 7 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[8]" valueReference="69" description="Initial amplitude of mode 8 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[9]" valueReference="70" description="Initial amplitude of mode 9 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[10]" valueReference="71" description="Initial amplitude of mode 10 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[11]" valueReference="72" description="Initial amplitude of mode 11 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[12]" valueReference="73" description="Initial amplitude of mode 12 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[13]" valueReference="74" description="Initial amplitude of mode 13 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[14]" valueReference="75" description="Initial amplitude of mode 14 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0[15]" valueReference="76" description="Initial amplitude of mode 15 (added to the static deflection if static_start)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[1]" valueReference="77" description="Initial rate of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[2]" valueReference="78" description="Initial rate of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[3]" valueReference="79" description="Initial rate of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[4]" valueReference="80" description="Initial rate of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[5]" valueReference="81" description="Initial rate of mode 5" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[6]" valueReference="82" description="Initial rate of mode 6" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[7]" valueReference="83" description="Initial rate of mode 7" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[8]" valueReference="84" description="Initial rate of mode 8" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[9]" valueReference="85" description="Initial rate of mode 9" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[10]" valueReference="86" description="Initial rate of mode 10" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[11]" valueReference="87" description="Initial rate of mode 11" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[12]" valueReference="88" description="Initial rate of mode 12" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[13]" valueReference="89" description="Initial rate of mode 13" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[14]" valueReference="90" description="Initial rate of mode 14" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot0[15]" valueReference="91" description="Initial rate of mode 15" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="61" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="61"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
