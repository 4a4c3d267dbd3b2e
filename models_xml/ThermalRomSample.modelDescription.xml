<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThermalRomSample" guid="{3ca9291e-6d6f-fd57-f5bb-4aa881310c9c}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+62655670629c" description="POD thermal ROM (5 modes) of a layered-slab stand-in for the seed's sample substructure (tungsten ballast, silica TPS, Ti-6Al-4V skin; Klock 2017, sections 2.6, 3.2, 5.2.3, 6.3.6) with an SVD-regression property ROM; station heat fluxes in, wall, probe and extreme temperatures out (builders/thermal_rom/sample_case.py).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThermalRomSample" canNotUseMemoryManagementFunctions="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="37.5" stepSize="0.125"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+62655670629c" codeHash="62655670629cd047f491b98a08e2595dec7c45e979b25fa18e9fa6f8a577765e" bundle="hsvlib_62655670629c" pythonfmu="0.7.0" dataRecipe="b0daef27da7f142d653509a6e0eea3c499a03de72af5bcf0e72f5e5f64469cd2"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="Heat flux into the wall at station wall1 (s = 1.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Heat flux into the wall at station wall2 (s = 4.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Heat flux into the wall at station wall3 (s = 7.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Heat flux into the wall at station wall4 (s = 10.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Heat flux into the wall at station wall5 (s = 13.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Heat flux into the wall at station wall6 (s = 16.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="Heat flux into the wall at station wall7 (s = 19.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="7" description="Heat flux into the wall at station wall8 (s = 22.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="8" description="Heat flux into the wall at station wall9 (s = 25.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[10]" valueReference="9" description="Heat flux into the wall at station wall10 (s = 28.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[11]" valueReference="10" description="Heat flux into the wall at station wall11 (s = 30.83 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[12]" valueReference="11" description="Heat flux into the wall at station wall12 (s = 32.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[13]" valueReference="12" description="Heat flux into the wall at station wall13 (s = 34.17 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[14]" valueReference="13" description="Heat flux into the wall at station wall14 (s = 35.83 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[15]" valueReference="14" description="Heat flux into the wall at station wall15 (s = 37.50 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[16]" valueReference="15" description="Heat flux into the wall at station wall16 (s = 39.17 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[17]" valueReference="16" description="Heat flux into the wall at station wall17 (s = 40.75 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[18]" valueReference="17" description="Heat flux into the wall at station wall18 (s = 42.25 mm) (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="18" description="Longest internal Crank-Nicolson step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.125" unit="s" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tol" valueReference="19" description="Fixed-point tolerance: the largest change of any nodal temperature between the last two iterates of a step" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-06" unit="K" min="1e-12" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[1]" valueReference="20" description="Initial thermal mode coordinate 1 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-180000.0" max="180000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[2]" valueReference="21" description="Initial thermal mode coordinate 2 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-180000.0" max="180000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[3]" valueReference="22" description="Initial thermal mode coordinate 3 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-180000.0" max="180000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[4]" valueReference="23" description="Initial thermal mode coordinate 4 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-180000.0" max="180000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[5]" valueReference="24" description="Initial thermal mode coordinate 5 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-180000.0" max="180000.0"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="25" description="Thermal mode coordinate 1 (POD mode about 1260 K; training range [-191.7, 2109] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="26" description="Thermal mode coordinate 2 (POD mode about 1260 K; training range [-218.5, 159.1] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="27" description="Thermal mode coordinate 3 (POD mode about 1260 K; training range [-74.38, 31.78] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="28" description="Thermal mode coordinate 4 (POD mode about 1260 K; training range [-16.58, 37.74] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="29" description="Thermal mode coordinate 5 (POD mode about 1260 K; training range [-19.25, 8.318] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[1]" valueReference="30" description="Wall temperature at station wall1 (s = 1.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[2]" valueReference="31" description="Wall temperature at station wall2 (s = 4.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[3]" valueReference="32" description="Wall temperature at station wall3 (s = 7.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[4]" valueReference="33" description="Wall temperature at station wall4 (s = 10.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[5]" valueReference="34" description="Wall temperature at station wall5 (s = 13.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[6]" valueReference="35" description="Wall temperature at station wall6 (s = 16.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[7]" valueReference="36" description="Wall temperature at station wall7 (s = 19.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[8]" valueReference="37" description="Wall temperature at station wall8 (s = 22.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[9]" valueReference="38" description="Wall temperature at station wall9 (s = 25.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[10]" valueReference="39" description="Wall temperature at station wall10 (s = 28.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[11]" valueReference="40" description="Wall temperature at station wall11 (s = 30.83 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[12]" valueReference="41" description="Wall temperature at station wall12 (s = 32.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[13]" valueReference="42" description="Wall temperature at station wall13 (s = 34.17 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[14]" valueReference="43" description="Wall temperature at station wall14 (s = 35.83 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[15]" valueReference="44" description="Wall temperature at station wall15 (s = 37.50 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[16]" valueReference="45" description="Wall temperature at station wall16 (s = 39.17 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[17]" valueReference="46" description="Wall temperature at station wall17 (s = 40.75 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[18]" valueReference="47" description="Wall temperature at station wall18 (s = 42.25 mm)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[1]" valueReference="48" description="Temperature at probe ballast at the exposed surface, s = 0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[2]" valueReference="49" description="Temperature at probe TPS-skin bond line, 5 mm in" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[3]" valueReference="50" description="Temperature at probe TPS surface at mid-thickness" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[1]" valueReference="51" description="Lowest temperature in ballast (Tungsten)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[2]" valueReference="52" description="Lowest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[3]" valueReference="53" description="Lowest temperature in skin (Ti-6Al-4V)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[1]" valueReference="54" description="Highest temperature in ballast (Tungsten)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[2]" valueReference="55" description="Highest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[3]" valueReference="56" description="Highest temperature in skin (Ti-6Al-4V)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="range_excess" valueReference="57" description="How far the coordinates are outside the property ROM's training range, in box widths (0 inside)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="out_of_range" valueReference="58" description="A coordinate is outside the property ROM's training range (its properties are held at the nearest trained point)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="59" description="Most fixed-point iterations a substep of the last step took" causality="output" variability="discrete">
      <Integer/>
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
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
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
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
