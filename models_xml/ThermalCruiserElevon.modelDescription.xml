<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThermalCruiserElevon" guid="{2e3033ce-1dc5-f046-3b4d-b1925f2fd511}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+62655670629c" description="POD thermal ROM of the AFRL cruiser's control surface (Rene 41 heat shield, Min-K insulation, Ti-834 skins and web core; Klock 2017, sections 5.1.2, 6.1.3) trained at 10 km on steady flights at Mach 3 to 10 from the uniform 293.15 K (its coordinates about it), SVD-regression property ROM; the 33 HeatCruiserElevon wall-patch fluxes (its 21 stations, each leading edge split by the layers its end face crosses) in, wall, probe and extreme temperatures out (builders/thermal_vehicle/elevon.py).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThermalCruiserElevon" canNotUseMemoryManagementFunctions="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="150.0" stepSize="0.1"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+62655670629c" codeHash="62655670629cd047f491b98a08e2595dec7c45e979b25fa18e9fa6f8a577765e" bundle="hsvlib_62655670629c" pythonfmu="0.7.0" dataRecipe="9481366b707006975914cf4c8d26a2c119bb6e05c0b65e971b0719b72d5e867f"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="Heat flux into the wall at station elevon_l_le_s0:side (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Heat flux into the wall at station elevon_l_le_s0:shield (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Heat flux into the wall at station elevon_l_le_s0:insulation_outer (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Heat flux into the wall at station elevon_l_le_s0:insulation_inner (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Heat flux into the wall at station elevon_l_le_s0:structure (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Heat flux into the wall at station elevon_l_p_s0_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="Heat flux into the wall at station elevon_l_p_s0_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="7" description="Heat flux into the wall at station elevon_l_p_s0_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="8" description="Heat flux into the wall at station elevon_l_n_s0_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[10]" valueReference="9" description="Heat flux into the wall at station elevon_l_n_s0_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[11]" valueReference="10" description="Heat flux into the wall at station elevon_l_n_s0_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[12]" valueReference="11" description="Heat flux into the wall at station elevon_l_le_s1:side (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[13]" valueReference="12" description="Heat flux into the wall at station elevon_l_le_s1:shield (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[14]" valueReference="13" description="Heat flux into the wall at station elevon_l_le_s1:insulation_outer (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[15]" valueReference="14" description="Heat flux into the wall at station elevon_l_le_s1:insulation_inner (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[16]" valueReference="15" description="Heat flux into the wall at station elevon_l_le_s1:structure (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[17]" valueReference="16" description="Heat flux into the wall at station elevon_l_p_s1_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[18]" valueReference="17" description="Heat flux into the wall at station elevon_l_p_s1_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[19]" valueReference="18" description="Heat flux into the wall at station elevon_l_p_s1_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[20]" valueReference="19" description="Heat flux into the wall at station elevon_l_n_s1_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[21]" valueReference="20" description="Heat flux into the wall at station elevon_l_n_s1_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[22]" valueReference="21" description="Heat flux into the wall at station elevon_l_n_s1_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[23]" valueReference="22" description="Heat flux into the wall at station elevon_l_le_s2:side (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[24]" valueReference="23" description="Heat flux into the wall at station elevon_l_le_s2:shield (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[25]" valueReference="24" description="Heat flux into the wall at station elevon_l_le_s2:insulation_outer (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[26]" valueReference="25" description="Heat flux into the wall at station elevon_l_le_s2:insulation_inner (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[27]" valueReference="26" description="Heat flux into the wall at station elevon_l_le_s2:structure (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[28]" valueReference="27" description="Heat flux into the wall at station elevon_l_p_s2_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[29]" valueReference="28" description="Heat flux into the wall at station elevon_l_p_s2_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[30]" valueReference="29" description="Heat flux into the wall at station elevon_l_p_s2_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[31]" valueReference="30" description="Heat flux into the wall at station elevon_l_n_s2_c0 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[32]" valueReference="31" description="Heat flux into the wall at station elevon_l_n_s2_c1 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[33]" valueReference="32" description="Heat flux into the wall at station elevon_l_n_s2_c2 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="33" description="Longest internal Crank-Nicolson step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" unit="s" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tol" valueReference="34" description="Fixed-point tolerance: the largest change of any nodal temperature between the last two iterates of a step" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-06" unit="K" min="1e-12" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[1]" valueReference="35" description="Initial thermal mode coordinate 1 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[2]" valueReference="36" description="Initial thermal mode coordinate 2 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[3]" valueReference="37" description="Initial thermal mode coordinate 3 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[4]" valueReference="38" description="Initial thermal mode coordinate 4 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[5]" valueReference="39" description="Initial thermal mode coordinate 5 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[6]" valueReference="40" description="Initial thermal mode coordinate 6 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[7]" valueReference="41" description="Initial thermal mode coordinate 7 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[8]" valueReference="42" description="Initial thermal mode coordinate 8 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[9]" valueReference="43" description="Initial thermal mode coordinate 9 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[10]" valueReference="44" description="Initial thermal mode coordinate 10 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[11]" valueReference="45" description="Initial thermal mode coordinate 11 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[12]" valueReference="46" description="Initial thermal mode coordinate 12 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[13]" valueReference="47" description="Initial thermal mode coordinate 13 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[14]" valueReference="48" description="Initial thermal mode coordinate 14 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="49" description="Thermal mode coordinate 1 (POD mode about 293.15 K; training range [-7890, 8.679e+04] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="50" description="Thermal mode coordinate 2 (POD mode about 293.15 K; training range [-2.231e+04, 1.693e+04] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="51" description="Thermal mode coordinate 3 (POD mode about 293.15 K; training range [-1.695e+04, 8371] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="52" description="Thermal mode coordinate 4 (POD mode about 293.15 K; training range [-4229, 4936] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="53" description="Thermal mode coordinate 5 (POD mode about 293.15 K; training range [-3567, 3341] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[6]" valueReference="54" description="Thermal mode coordinate 6 (POD mode about 293.15 K; training range [-2306, 1602] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[7]" valueReference="55" description="Thermal mode coordinate 7 (POD mode about 293.15 K; training range [-1155, 1180] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[8]" valueReference="56" description="Thermal mode coordinate 8 (POD mode about 293.15 K; training range [-693.5, 924.8] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[9]" valueReference="57" description="Thermal mode coordinate 9 (POD mode about 293.15 K; training range [-512.2, 450] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[10]" valueReference="58" description="Thermal mode coordinate 10 (POD mode about 293.15 K; training range [-446.4, 431.4] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[11]" valueReference="59" description="Thermal mode coordinate 11 (POD mode about 293.15 K; training range [-386.1, 713.7] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[12]" valueReference="60" description="Thermal mode coordinate 12 (POD mode about 293.15 K; training range [-639.8, 600.3] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[13]" valueReference="61" description="Thermal mode coordinate 13 (POD mode about 293.15 K; training range [-438.6, 295.4] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[14]" valueReference="62" description="Thermal mode coordinate 14 (POD mode about 293.15 K; training range [-268.1, 306.2] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[1]" valueReference="63" description="Wall temperature at station elevon_l_le_s0:side" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[2]" valueReference="64" description="Wall temperature at station elevon_l_le_s0:shield" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[3]" valueReference="65" description="Wall temperature at station elevon_l_le_s0:insulation_outer" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[4]" valueReference="66" description="Wall temperature at station elevon_l_le_s0:insulation_inner" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[5]" valueReference="67" description="Wall temperature at station elevon_l_le_s0:structure" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[6]" valueReference="68" description="Wall temperature at station elevon_l_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[7]" valueReference="69" description="Wall temperature at station elevon_l_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[8]" valueReference="70" description="Wall temperature at station elevon_l_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[9]" valueReference="71" description="Wall temperature at station elevon_l_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[10]" valueReference="72" description="Wall temperature at station elevon_l_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[11]" valueReference="73" description="Wall temperature at station elevon_l_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[12]" valueReference="74" description="Wall temperature at station elevon_l_le_s1:side" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[13]" valueReference="75" description="Wall temperature at station elevon_l_le_s1:shield" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[14]" valueReference="76" description="Wall temperature at station elevon_l_le_s1:insulation_outer" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[15]" valueReference="77" description="Wall temperature at station elevon_l_le_s1:insulation_inner" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[16]" valueReference="78" description="Wall temperature at station elevon_l_le_s1:structure" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[17]" valueReference="79" description="Wall temperature at station elevon_l_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[18]" valueReference="80" description="Wall temperature at station elevon_l_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[19]" valueReference="81" description="Wall temperature at station elevon_l_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[20]" valueReference="82" description="Wall temperature at station elevon_l_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[21]" valueReference="83" description="Wall temperature at station elevon_l_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[22]" valueReference="84" description="Wall temperature at station elevon_l_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[23]" valueReference="85" description="Wall temperature at station elevon_l_le_s2:side" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[24]" valueReference="86" description="Wall temperature at station elevon_l_le_s2:shield" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[25]" valueReference="87" description="Wall temperature at station elevon_l_le_s2:insulation_outer" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[26]" valueReference="88" description="Wall temperature at station elevon_l_le_s2:insulation_inner" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[27]" valueReference="89" description="Wall temperature at station elevon_l_le_s2:structure" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[28]" valueReference="90" description="Wall temperature at station elevon_l_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[29]" valueReference="91" description="Wall temperature at station elevon_l_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[30]" valueReference="92" description="Wall temperature at station elevon_l_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[31]" valueReference="93" description="Wall temperature at station elevon_l_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[32]" valueReference="94" description="Wall temperature at station elevon_l_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[33]" valueReference="95" description="Wall temperature at station elevon_l_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[1]" valueReference="96" description="Temperature at probe heat shield at the leading edge, mid-span" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[2]" valueReference="97" description="Temperature at probe top skin at mid-chord, root" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[3]" valueReference="98" description="Temperature at probe top skin at mid-chord, mid-span" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[4]" valueReference="99" description="Temperature at probe top skin at mid-chord, tip" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[5]" valueReference="100" description="Temperature at probe web core mid-plane at mid-chord, mid-span" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[1]" valueReference="101" description="Lowest temperature in heat shield (Rene 41)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[2]" valueReference="102" description="Lowest temperature in insulation (Min-K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[3]" valueReference="103" description="Lowest temperature in structural skins (Ti-834)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[4]" valueReference="104" description="Lowest temperature in spar and stiffener web core (Ti-834, smeared)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[1]" valueReference="105" description="Highest temperature in heat shield (Rene 41)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[2]" valueReference="106" description="Highest temperature in insulation (Min-K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[3]" valueReference="107" description="Highest temperature in structural skins (Ti-834)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[4]" valueReference="108" description="Highest temperature in spar and stiffener web core (Ti-834, smeared)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="range_excess" valueReference="109" description="How far the coordinates are outside the property ROM's training range, in box widths (0 inside)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="out_of_range" valueReference="110" description="A coordinate is outside the property ROM's training range (its properties are held at the nearest trained point)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="111" description="Most fixed-point iterations a substep of the last step took" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
