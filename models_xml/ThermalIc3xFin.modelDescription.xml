<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThermalIc3xFin" guid="{64fbf01b-7b41-1941-fc95-f10b4cf5b98d}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+62655670629c" description="POD thermal ROM (5 modes) of IC3X fin 1 (carbon-carbon with a 1 mm silica TPS; Klock 2017, sections 5.2.1, 6.2.4-6.2.5) trained on the terminal phase after the 520 s cruise, coordinates about 293.15 K (StructIc3xFin's c), SVD-regression property ROM; the 36 HeatIc3xFin station fluxes in, wall, probe and extreme temperatures out (builders/thermal_vehicle/fin.py).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThermalIc3xFin" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="W/m2">
      <BaseUnit kg="1" s="-3"/>
      <DisplayUnit name="kW/m2" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="37.5" stepSize="0.1"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+62655670629c" codeHash="62655670629cd047f491b98a08e2595dec7c45e979b25fa18e9fa6f8a577765e" bundle="hsvlib_62655670629c" pythonfmu="0.7.0" dataRecipe="7843035a0756d75d41c3b920815033f6db07d99cf0a725d552f325bf3dd81d94"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="Heat flux into the wall at station fin1_le_s0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Heat flux into the wall at station fin1_p_s0_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Heat flux into the wall at station fin1_p_s0_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Heat flux into the wall at station fin1_p_s0_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Heat flux into the wall at station fin1_p_s0_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Heat flux into the wall at station fin1_n_s0_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="Heat flux into the wall at station fin1_n_s0_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="7" description="Heat flux into the wall at station fin1_n_s0_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="8" description="Heat flux into the wall at station fin1_n_s0_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[10]" valueReference="9" description="Heat flux into the wall at station fin1_le_s1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[11]" valueReference="10" description="Heat flux into the wall at station fin1_p_s1_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[12]" valueReference="11" description="Heat flux into the wall at station fin1_p_s1_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[13]" valueReference="12" description="Heat flux into the wall at station fin1_p_s1_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[14]" valueReference="13" description="Heat flux into the wall at station fin1_p_s1_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[15]" valueReference="14" description="Heat flux into the wall at station fin1_n_s1_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[16]" valueReference="15" description="Heat flux into the wall at station fin1_n_s1_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[17]" valueReference="16" description="Heat flux into the wall at station fin1_n_s1_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[18]" valueReference="17" description="Heat flux into the wall at station fin1_n_s1_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[19]" valueReference="18" description="Heat flux into the wall at station fin1_le_s2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[20]" valueReference="19" description="Heat flux into the wall at station fin1_p_s2_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[21]" valueReference="20" description="Heat flux into the wall at station fin1_p_s2_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[22]" valueReference="21" description="Heat flux into the wall at station fin1_p_s2_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[23]" valueReference="22" description="Heat flux into the wall at station fin1_p_s2_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[24]" valueReference="23" description="Heat flux into the wall at station fin1_n_s2_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[25]" valueReference="24" description="Heat flux into the wall at station fin1_n_s2_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[26]" valueReference="25" description="Heat flux into the wall at station fin1_n_s2_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[27]" valueReference="26" description="Heat flux into the wall at station fin1_n_s2_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[28]" valueReference="27" description="Heat flux into the wall at station fin1_le_s3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[29]" valueReference="28" description="Heat flux into the wall at station fin1_p_s3_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[30]" valueReference="29" description="Heat flux into the wall at station fin1_p_s3_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[31]" valueReference="30" description="Heat flux into the wall at station fin1_p_s3_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[32]" valueReference="31" description="Heat flux into the wall at station fin1_p_s3_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[33]" valueReference="32" description="Heat flux into the wall at station fin1_n_s3_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[34]" valueReference="33" description="Heat flux into the wall at station fin1_n_s3_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[35]" valueReference="34" description="Heat flux into the wall at station fin1_n_s3_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[36]" valueReference="35" description="Heat flux into the wall at station fin1_n_s3_c3 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="36" description="Longest internal Crank-Nicolson step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" unit="s" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tol" valueReference="37" description="Fixed-point tolerance: the largest change of any nodal temperature between the last two iterates of a step" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-06" unit="K" min="1e-12" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[1]" valueReference="38" description="Initial thermal mode coordinate 1 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-410000.0" max="410000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[2]" valueReference="39" description="Initial thermal mode coordinate 2 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-410000.0" max="410000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[3]" valueReference="40" description="Initial thermal mode coordinate 3 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-410000.0" max="410000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[4]" valueReference="41" description="Initial thermal mode coordinate 4 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-410000.0" max="410000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[5]" valueReference="42" description="Initial thermal mode coordinate 5 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-410000.0" max="410000.0"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="43" description="Thermal mode coordinate 1 (POD mode about 293.15 K; training range [-2.917e+04, -2.291e+04] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="44" description="Thermal mode coordinate 2 (POD mode about 293.15 K; training range [-4910, 1755] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="45" description="Thermal mode coordinate 3 (POD mode about 293.15 K; training range [-1337, 2368] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="46" description="Thermal mode coordinate 4 (POD mode about 293.15 K; training range [-1939, 340] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="47" description="Thermal mode coordinate 5 (POD mode about 293.15 K; training range [-396, 166.8] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[1]" valueReference="48" description="Wall temperature at station fin1_le_s0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[2]" valueReference="49" description="Wall temperature at station fin1_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[3]" valueReference="50" description="Wall temperature at station fin1_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[4]" valueReference="51" description="Wall temperature at station fin1_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[5]" valueReference="52" description="Wall temperature at station fin1_p_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[6]" valueReference="53" description="Wall temperature at station fin1_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[7]" valueReference="54" description="Wall temperature at station fin1_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[8]" valueReference="55" description="Wall temperature at station fin1_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[9]" valueReference="56" description="Wall temperature at station fin1_n_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[10]" valueReference="57" description="Wall temperature at station fin1_le_s1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[11]" valueReference="58" description="Wall temperature at station fin1_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[12]" valueReference="59" description="Wall temperature at station fin1_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[13]" valueReference="60" description="Wall temperature at station fin1_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[14]" valueReference="61" description="Wall temperature at station fin1_p_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[15]" valueReference="62" description="Wall temperature at station fin1_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[16]" valueReference="63" description="Wall temperature at station fin1_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[17]" valueReference="64" description="Wall temperature at station fin1_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[18]" valueReference="65" description="Wall temperature at station fin1_n_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[19]" valueReference="66" description="Wall temperature at station fin1_le_s2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[20]" valueReference="67" description="Wall temperature at station fin1_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[21]" valueReference="68" description="Wall temperature at station fin1_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[22]" valueReference="69" description="Wall temperature at station fin1_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[23]" valueReference="70" description="Wall temperature at station fin1_p_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[24]" valueReference="71" description="Wall temperature at station fin1_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[25]" valueReference="72" description="Wall temperature at station fin1_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[26]" valueReference="73" description="Wall temperature at station fin1_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[27]" valueReference="74" description="Wall temperature at station fin1_n_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[28]" valueReference="75" description="Wall temperature at station fin1_le_s3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[29]" valueReference="76" description="Wall temperature at station fin1_p_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[30]" valueReference="77" description="Wall temperature at station fin1_p_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[31]" valueReference="78" description="Wall temperature at station fin1_p_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[32]" valueReference="79" description="Wall temperature at station fin1_p_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[33]" valueReference="80" description="Wall temperature at station fin1_n_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[34]" valueReference="81" description="Wall temperature at station fin1_n_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[35]" valueReference="82" description="Wall temperature at station fin1_n_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[36]" valueReference="83" description="Wall temperature at station fin1_n_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[1]" valueReference="84" description="Temperature at probe leading edge at mid-span, outer surface" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[2]" valueReference="85" description="Temperature at probe root at mid-chord, carbon-carbon mid-plane" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[3]" valueReference="86" description="Temperature at probe tip at mid-chord, outer surface" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[4]" valueReference="87" description="Temperature at probe bond line TPS / carbon-carbon at mid-chord, mid-span (upper side)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[1]" valueReference="88" description="Lowest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[2]" valueReference="89" description="Lowest temperature in fin structure (CC-QISO)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[1]" valueReference="90" description="Highest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[2]" valueReference="91" description="Highest temperature in fin structure (CC-QISO)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="range_excess" valueReference="92" description="How far the coordinates are outside the property ROM's training range, in box widths (0 inside)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="out_of_range" valueReference="93" description="A coordinate is outside the property ROM's training range (its properties are held at the nearest trained point)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="94" description="Most fixed-point iterations a substep of the last step took" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
