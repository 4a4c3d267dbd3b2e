<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThermalIc3xBody" guid="{84b92b13-cb83-3c7f-9866-ba7b360954e7}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+62655670629c" description="POD thermal ROM of the IC3X body (tungsten ballast, silica TPS, Ti-6Al-4V skin, steel casing; Klock 2017, sections 5.2.1, 6.2.4-6.2.5) trained on the terminal phase after the 520 s cruise, coordinates about 293.15 K, SVD-regression property ROM; the 153 HeatIc3xBody station fluxes in, wall, probe and extreme temperatures out (builders/thermal_vehicle/body.py).">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThermalIc3xBody" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+62655670629c" codeHash="62655670629cd047f491b98a08e2595dec7c45e979b25fa18e9fa6f8a577765e" bundle="hsvlib_62655670629c" pythonfmu="0.7.0" dataRecipe="4a344617768be607a266b3cccb6afe45e79e920b7bd0ef60e0b8180689645982"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="Heat flux into the wall at station stagnation (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Heat flux into the wall at station nose_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Heat flux into the wall at station nose_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Heat flux into the wall at station nose_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Heat flux into the wall at station nose_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Heat flux into the wall at station nose_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="Heat flux into the wall at station nose_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="7" description="Heat flux into the wall at station nose_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="8" description="Heat flux into the wall at station nose_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[10]" valueReference="9" description="Heat flux into the wall at station body_x00_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[11]" valueReference="10" description="Heat flux into the wall at station body_x00_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[12]" valueReference="11" description="Heat flux into the wall at station body_x00_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[13]" valueReference="12" description="Heat flux into the wall at station body_x00_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[14]" valueReference="13" description="Heat flux into the wall at station body_x00_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[15]" valueReference="14" description="Heat flux into the wall at station body_x00_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[16]" valueReference="15" description="Heat flux into the wall at station body_x00_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[17]" valueReference="16" description="Heat flux into the wall at station body_x00_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[18]" valueReference="17" description="Heat flux into the wall at station body_x01_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[19]" valueReference="18" description="Heat flux into the wall at station body_x01_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[20]" valueReference="19" description="Heat flux into the wall at station body_x01_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[21]" valueReference="20" description="Heat flux into the wall at station body_x01_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[22]" valueReference="21" description="Heat flux into the wall at station body_x01_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[23]" valueReference="22" description="Heat flux into the wall at station body_x01_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[24]" valueReference="23" description="Heat flux into the wall at station body_x01_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[25]" valueReference="24" description="Heat flux into the wall at station body_x01_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[26]" valueReference="25" description="Heat flux into the wall at station body_x02_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[27]" valueReference="26" description="Heat flux into the wall at station body_x02_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[28]" valueReference="27" description="Heat flux into the wall at station body_x02_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[29]" valueReference="28" description="Heat flux into the wall at station body_x02_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[30]" valueReference="29" description="Heat flux into the wall at station body_x02_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[31]" valueReference="30" description="Heat flux into the wall at station body_x02_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[32]" valueReference="31" description="Heat flux into the wall at station body_x02_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[33]" valueReference="32" description="Heat flux into the wall at station body_x02_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[34]" valueReference="33" description="Heat flux into the wall at station body_x03_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[35]" valueReference="34" description="Heat flux into the wall at station body_x03_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[36]" valueReference="35" description="Heat flux into the wall at station body_x03_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[37]" valueReference="36" description="Heat flux into the wall at station body_x03_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[38]" valueReference="37" description="Heat flux into the wall at station body_x03_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[39]" valueReference="38" description="Heat flux into the wall at station body_x03_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[40]" valueReference="39" description="Heat flux into the wall at station body_x03_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[41]" valueReference="40" description="Heat flux into the wall at station body_x03_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[42]" valueReference="41" description="Heat flux into the wall at station body_x04_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[43]" valueReference="42" description="Heat flux into the wall at station body_x04_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[44]" valueReference="43" description="Heat flux into the wall at station body_x04_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[45]" valueReference="44" description="Heat flux into the wall at station body_x04_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[46]" valueReference="45" description="Heat flux into the wall at station body_x04_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[47]" valueReference="46" description="Heat flux into the wall at station body_x04_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[48]" valueReference="47" description="Heat flux into the wall at station body_x04_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[49]" valueReference="48" description="Heat flux into the wall at station body_x04_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[50]" valueReference="49" description="Heat flux into the wall at station body_x05_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[51]" valueReference="50" description="Heat flux into the wall at station body_x05_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[52]" valueReference="51" description="Heat flux into the wall at station body_x05_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[53]" valueReference="52" description="Heat flux into the wall at station body_x05_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[54]" valueReference="53" description="Heat flux into the wall at station body_x05_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[55]" valueReference="54" description="Heat flux into the wall at station body_x05_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[56]" valueReference="55" description="Heat flux into the wall at station body_x05_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[57]" valueReference="56" description="Heat flux into the wall at station body_x05_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[58]" valueReference="57" description="Heat flux into the wall at station body_x06_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[59]" valueReference="58" description="Heat flux into the wall at station body_x06_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[60]" valueReference="59" description="Heat flux into the wall at station body_x06_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[61]" valueReference="60" description="Heat flux into the wall at station body_x06_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[62]" valueReference="61" description="Heat flux into the wall at station body_x06_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[63]" valueReference="62" description="Heat flux into the wall at station body_x06_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[64]" valueReference="63" description="Heat flux into the wall at station body_x06_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[65]" valueReference="64" description="Heat flux into the wall at station body_x06_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[66]" valueReference="65" description="Heat flux into the wall at station body_x07_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[67]" valueReference="66" description="Heat flux into the wall at station body_x07_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[68]" valueReference="67" description="Heat flux into the wall at station body_x07_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[69]" valueReference="68" description="Heat flux into the wall at station body_x07_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[70]" valueReference="69" description="Heat flux into the wall at station body_x07_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[71]" valueReference="70" description="Heat flux into the wall at station body_x07_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[72]" valueReference="71" description="Heat flux into the wall at station body_x07_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[73]" valueReference="72" description="Heat flux into the wall at station body_x07_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[74]" valueReference="73" description="Heat flux into the wall at station body_x08_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[75]" valueReference="74" description="Heat flux into the wall at station body_x08_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[76]" valueReference="75" description="Heat flux into the wall at station body_x08_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[77]" valueReference="76" description="Heat flux into the wall at station body_x08_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[78]" valueReference="77" description="Heat flux into the wall at station body_x08_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[79]" valueReference="78" description="Heat flux into the wall at station body_x08_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[80]" valueReference="79" description="Heat flux into the wall at station body_x08_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[81]" valueReference="80" description="Heat flux into the wall at station body_x08_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[82]" valueReference="81" description="Heat flux into the wall at station body_x09_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[83]" valueReference="82" description="Heat flux into the wall at station body_x09_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[84]" valueReference="83" description="Heat flux into the wall at station body_x09_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[85]" valueReference="84" description="Heat flux into the wall at station body_x09_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[86]" valueReference="85" description="Heat flux into the wall at station body_x09_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[87]" valueReference="86" description="Heat flux into the wall at station body_x09_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[88]" valueReference="87" description="Heat flux into the wall at station body_x09_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[89]" valueReference="88" description="Heat flux into the wall at station body_x09_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[90]" valueReference="89" description="Heat flux into the wall at station body_x10_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[91]" valueReference="90" description="Heat flux into the wall at station body_x10_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[92]" valueReference="91" description="Heat flux into the wall at station body_x10_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[93]" valueReference="92" description="Heat flux into the wall at station body_x10_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[94]" valueReference="93" description="Heat flux into the wall at station body_x10_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[95]" valueReference="94" description="Heat flux into the wall at station body_x10_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[96]" valueReference="95" description="Heat flux into the wall at station body_x10_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[97]" valueReference="96" description="Heat flux into the wall at station body_x10_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[98]" valueReference="97" description="Heat flux into the wall at station body_x11_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[99]" valueReference="98" description="Heat flux into the wall at station body_x11_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[100]" valueReference="99" description="Heat flux into the wall at station body_x11_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[101]" valueReference="100" description="Heat flux into the wall at station body_x11_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[102]" valueReference="101" description="Heat flux into the wall at station body_x11_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[103]" valueReference="102" description="Heat flux into the wall at station body_x11_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[104]" valueReference="103" description="Heat flux into the wall at station body_x11_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[105]" valueReference="104" description="Heat flux into the wall at station body_x11_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[106]" valueReference="105" description="Heat flux into the wall at station body_x12_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[107]" valueReference="106" description="Heat flux into the wall at station body_x12_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[108]" valueReference="107" description="Heat flux into the wall at station body_x12_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[109]" valueReference="108" description="Heat flux into the wall at station body_x12_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[110]" valueReference="109" description="Heat flux into the wall at station body_x12_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[111]" valueReference="110" description="Heat flux into the wall at station body_x12_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[112]" valueReference="111" description="Heat flux into the wall at station body_x12_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[113]" valueReference="112" description="Heat flux into the wall at station body_x12_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[114]" valueReference="113" description="Heat flux into the wall at station body_x13_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[115]" valueReference="114" description="Heat flux into the wall at station body_x13_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[116]" valueReference="115" description="Heat flux into the wall at station body_x13_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[117]" valueReference="116" description="Heat flux into the wall at station body_x13_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[118]" valueReference="117" description="Heat flux into the wall at station body_x13_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[119]" valueReference="118" description="Heat flux into the wall at station body_x13_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[120]" valueReference="119" description="Heat flux into the wall at station body_x13_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[121]" valueReference="120" description="Heat flux into the wall at station body_x13_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[122]" valueReference="121" description="Heat flux into the wall at station body_x14_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[123]" valueReference="122" description="Heat flux into the wall at station body_x14_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[124]" valueReference="123" description="Heat flux into the wall at station body_x14_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[125]" valueReference="124" description="Heat flux into the wall at station body_x14_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[126]" valueReference="125" description="Heat flux into the wall at station body_x14_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[127]" valueReference="126" description="Heat flux into the wall at station body_x14_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[128]" valueReference="127" description="Heat flux into the wall at station body_x14_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[129]" valueReference="128" description="Heat flux into the wall at station body_x14_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[130]" valueReference="129" description="Heat flux into the wall at station body_x15_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[131]" valueReference="130" description="Heat flux into the wall at station body_x15_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[132]" valueReference="131" description="Heat flux into the wall at station body_x15_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[133]" valueReference="132" description="Heat flux into the wall at station body_x15_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[134]" valueReference="133" description="Heat flux into the wall at station body_x15_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[135]" valueReference="134" description="Heat flux into the wall at station body_x15_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[136]" valueReference="135" description="Heat flux into the wall at station body_x15_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[137]" valueReference="136" description="Heat flux into the wall at station body_x15_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[138]" valueReference="137" description="Heat flux into the wall at station body_x16_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[139]" valueReference="138" description="Heat flux into the wall at station body_x16_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[140]" valueReference="139" description="Heat flux into the wall at station body_x16_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[141]" valueReference="140" description="Heat flux into the wall at station body_x16_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[142]" valueReference="141" description="Heat flux into the wall at station body_x16_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[143]" valueReference="142" description="Heat flux into the wall at station body_x16_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[144]" valueReference="143" description="Heat flux into the wall at station body_x16_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[145]" valueReference="144" description="Heat flux into the wall at station body_x16_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[146]" valueReference="145" description="Heat flux into the wall at station body_x17_p022 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[147]" valueReference="146" description="Heat flux into the wall at station body_x17_p067 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[148]" valueReference="147" description="Heat flux into the wall at station body_x17_p112 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[149]" valueReference="148" description="Heat flux into the wall at station body_x17_p157 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[150]" valueReference="149" description="Heat flux into the wall at station body_x17_p202 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[151]" valueReference="150" description="Heat flux into the wall at station body_x17_p247 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[152]" valueReference="151" description="Heat flux into the wall at station body_x17_p292 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[153]" valueReference="152" description="Heat flux into the wall at station body_x17_p337 (window mean)" causality="input" variability="continuous">
      <Real start="0" unit="W/m2" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="153" description="Longest internal Crank-Nicolson step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" unit="s" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tol" valueReference="154" description="Fixed-point tolerance: the largest change of any nodal temperature between the last two iterates of a step" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-06" unit="K" min="1e-12" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[1]" valueReference="155" description="Initial thermal mode coordinate 1 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[2]" valueReference="156" description="Initial thermal mode coordinate 2 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[3]" valueReference="157" description="Initial thermal mode coordinate 3 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[4]" valueReference="158" description="Initial thermal mode coordinate 4 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[5]" valueReference="159" description="Initial thermal mode coordinate 5 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[6]" valueReference="160" description="Initial thermal mode coordinate 6 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[7]" valueReference="161" description="Initial thermal mode coordinate 7 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="da_start[8]" valueReference="162" description="Initial thermal mode coordinate 8 less the dataset's initial state (0: start from it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="K" min="-640000.0" max="640000.0"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="163" description="Thermal mode coordinate 1 (POD mode about 293.15 K; training range [-4.476e+04, -3.477e+04] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="164" description="Thermal mode coordinate 2 (POD mode about 293.15 K; training range [-6593, 2452] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="165" description="Thermal mode coordinate 3 (POD mode about 293.15 K; training range [-2561, 1509] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="166" description="Thermal mode coordinate 4 (POD mode about 293.15 K; training range [-2252, 1072] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="167" description="Thermal mode coordinate 5 (POD mode about 293.15 K; training range [-324.6, 1059] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[6]" valueReference="168" description="Thermal mode coordinate 6 (POD mode about 293.15 K; training range [-224.3, 338.9] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[7]" valueReference="169" description="Thermal mode coordinate 7 (POD mode about 293.15 K; training range [-151.3, 99.58] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="a[8]" valueReference="170" description="Thermal mode coordinate 8 (POD mode about 293.15 K; training range [-64.16, 40.19] K)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[1]" valueReference="171" description="Wall temperature at station stagnation" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[2]" valueReference="172" description="Wall temperature at station nose_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[3]" valueReference="173" description="Wall temperature at station nose_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[4]" valueReference="174" description="Wall temperature at station nose_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[5]" valueReference="175" description="Wall temperature at station nose_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[6]" valueReference="176" description="Wall temperature at station nose_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[7]" valueReference="177" description="Wall temperature at station nose_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[8]" valueReference="178" description="Wall temperature at station nose_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[9]" valueReference="179" description="Wall temperature at station nose_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[10]" valueReference="180" description="Wall temperature at station body_x00_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[11]" valueReference="181" description="Wall temperature at station body_x00_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[12]" valueReference="182" description="Wall temperature at station body_x00_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[13]" valueReference="183" description="Wall temperature at station body_x00_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[14]" valueReference="184" description="Wall temperature at station body_x00_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[15]" valueReference="185" description="Wall temperature at station body_x00_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[16]" valueReference="186" description="Wall temperature at station body_x00_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[17]" valueReference="187" description="Wall temperature at station body_x00_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[18]" valueReference="188" description="Wall temperature at station body_x01_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[19]" valueReference="189" description="Wall temperature at station body_x01_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[20]" valueReference="190" description="Wall temperature at station body_x01_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[21]" valueReference="191" description="Wall temperature at station body_x01_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[22]" valueReference="192" description="Wall temperature at station body_x01_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[23]" valueReference="193" description="Wall temperature at station body_x01_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[24]" valueReference="194" description="Wall temperature at station body_x01_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[25]" valueReference="195" description="Wall temperature at station body_x01_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[26]" valueReference="196" description="Wall temperature at station body_x02_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[27]" valueReference="197" description="Wall temperature at station body_x02_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[28]" valueReference="198" description="Wall temperature at station body_x02_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[29]" valueReference="199" description="Wall temperature at station body_x02_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[30]" valueReference="200" description="Wall temperature at station body_x02_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[31]" valueReference="201" description="Wall temperature at station body_x02_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[32]" valueReference="202" description="Wall temperature at station body_x02_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[33]" valueReference="203" description="Wall temperature at station body_x02_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[34]" valueReference="204" description="Wall temperature at station body_x03_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[35]" valueReference="205" description="Wall temperature at station body_x03_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[36]" valueReference="206" description="Wall temperature at station body_x03_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[37]" valueReference="207" description="Wall temperature at station body_x03_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[38]" valueReference="208" description="Wall temperature at station body_x03_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[39]" valueReference="209" description="Wall temperature at station body_x03_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[40]" valueReference="210" description="Wall temperature at station body_x03_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[41]" valueReference="211" description="Wall temperature at station body_x03_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[42]" valueReference="212" description="Wall temperature at station body_x04_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[43]" valueReference="213" description="Wall temperature at station body_x04_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[44]" valueReference="214" description="Wall temperature at station body_x04_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[45]" valueReference="215" description="Wall temperature at station body_x04_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[46]" valueReference="216" description="Wall temperature at station body_x04_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[47]" valueReference="217" description="Wall temperature at station body_x04_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[48]" valueReference="218" description="Wall temperature at station body_x04_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[49]" valueReference="219" description="Wall temperature at station body_x04_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[50]" valueReference="220" description="Wall temperature at station body_x05_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[51]" valueReference="221" description="Wall temperature at station body_x05_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[52]" valueReference="222" description="Wall temperature at station body_x05_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[53]" valueReference="223" description="Wall temperature at station body_x05_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[54]" valueReference="224" description="Wall temperature at station body_x05_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[55]" valueReference="225" description="Wall temperature at station body_x05_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[56]" valueReference="226" description="Wall temperature at station body_x05_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[57]" valueReference="227" description="Wall temperature at station body_x05_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[58]" valueReference="228" description="Wall temperature at station body_x06_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[59]" valueReference="229" description="Wall temperature at station body_x06_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[60]" valueReference="230" description="Wall temperature at station body_x06_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[61]" valueReference="231" description="Wall temperature at station body_x06_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[62]" valueReference="232" description="Wall temperature at station body_x06_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[63]" valueReference="233" description="Wall temperature at station body_x06_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[64]" valueReference="234" description="Wall temperature at station body_x06_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[65]" valueReference="235" description="Wall temperature at station body_x06_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[66]" valueReference="236" description="Wall temperature at station body_x07_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[67]" valueReference="237" description="Wall temperature at station body_x07_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[68]" valueReference="238" description="Wall temperature at station body_x07_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[69]" valueReference="239" description="Wall temperature at station body_x07_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[70]" valueReference="240" description="Wall temperature at station body_x07_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[71]" valueReference="241" description="Wall temperature at station body_x07_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[72]" valueReference="242" description="Wall temperature at station body_x07_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[73]" valueReference="243" description="Wall temperature at station body_x07_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[74]" valueReference="244" description="Wall temperature at station body_x08_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[75]" valueReference="245" description="Wall temperature at station body_x08_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[76]" valueReference="246" description="Wall temperature at station body_x08_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[77]" valueReference="247" description="Wall temperature at station body_x08_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[78]" valueReference="248" description="Wall temperature at station body_x08_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[79]" valueReference="249" description="Wall temperature at station body_x08_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[80]" valueReference="250" description="Wall temperature at station body_x08_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[81]" valueReference="251" description="Wall temperature at station body_x08_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[82]" valueReference="252" description="Wall temperature at station body_x09_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[83]" valueReference="253" description="Wall temperature at station body_x09_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[84]" valueReference="254" description="Wall temperature at station body_x09_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[85]" valueReference="255" description="Wall temperature at station body_x09_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[86]" valueReference="256" description="Wall temperature at station body_x09_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[87]" valueReference="257" description="Wall temperature at station body_x09_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[88]" valueReference="258" description="Wall temperature at station body_x09_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[89]" valueReference="259" description="Wall temperature at station body_x09_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[90]" valueReference="260" description="Wall temperature at station body_x10_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[91]" valueReference="261" description="Wall temperature at station body_x10_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[92]" valueReference="262" description="Wall temperature at station body_x10_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[93]" valueReference="263" description="Wall temperature at station body_x10_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[94]" valueReference="264" description="Wall temperature at station body_x10_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[95]" valueReference="265" description="Wall temperature at station body_x10_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[96]" valueReference="266" description="Wall temperature at station body_x10_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[97]" valueReference="267" description="Wall temperature at station body_x10_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[98]" valueReference="268" description="Wall temperature at station body_x11_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[99]" valueReference="269" description="Wall temperature at station body_x11_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[100]" valueReference="270" description="Wall temperature at station body_x11_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[101]" valueReference="271" description="Wall temperature at station body_x11_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[102]" valueReference="272" description="Wall temperature at station body_x11_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[103]" valueReference="273" description="Wall temperature at station body_x11_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[104]" valueReference="274" description="Wall temperature at station body_x11_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[105]" valueReference="275" description="Wall temperature at station body_x11_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[106]" valueReference="276" description="Wall temperature at station body_x12_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[107]" valueReference="277" description="Wall temperature at station body_x12_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[108]" valueReference="278" description="Wall temperature at station body_x12_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[109]" valueReference="279" description="Wall temperature at station body_x12_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[110]" valueReference="280" description="Wall temperature at station body_x12_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[111]" valueReference="281" description="Wall temperature at station body_x12_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[112]" valueReference="282" description="Wall temperature at station body_x12_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[113]" valueReference="283" description="Wall temperature at station body_x12_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[114]" valueReference="284" description="Wall temperature at station body_x13_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[115]" valueReference="285" description="Wall temperature at station body_x13_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[116]" valueReference="286" description="Wall temperature at station body_x13_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[117]" valueReference="287" description="Wall temperature at station body_x13_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[118]" valueReference="288" description="Wall temperature at station body_x13_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[119]" valueReference="289" description="Wall temperature at station body_x13_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[120]" valueReference="290" description="Wall temperature at station body_x13_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[121]" valueReference="291" description="Wall temperature at station body_x13_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[122]" valueReference="292" description="Wall temperature at station body_x14_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[123]" valueReference="293" description="Wall temperature at station body_x14_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[124]" valueReference="294" description="Wall temperature at station body_x14_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[125]" valueReference="295" description="Wall temperature at station body_x14_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[126]" valueReference="296" description="Wall temperature at station body_x14_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[127]" valueReference="297" description="Wall temperature at station body_x14_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[128]" valueReference="298" description="Wall temperature at station body_x14_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[129]" valueReference="299" description="Wall temperature at station body_x14_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[130]" valueReference="300" description="Wall temperature at station body_x15_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[131]" valueReference="301" description="Wall temperature at station body_x15_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[132]" valueReference="302" description="Wall temperature at station body_x15_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[133]" valueReference="303" description="Wall temperature at station body_x15_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[134]" valueReference="304" description="Wall temperature at station body_x15_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[135]" valueReference="305" description="Wall temperature at station body_x15_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[136]" valueReference="306" description="Wall temperature at station body_x15_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[137]" valueReference="307" description="Wall temperature at station body_x15_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[138]" valueReference="308" description="Wall temperature at station body_x16_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[139]" valueReference="309" description="Wall temperature at station body_x16_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[140]" valueReference="310" description="Wall temperature at station body_x16_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[141]" valueReference="311" description="Wall temperature at station body_x16_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[142]" valueReference="312" description="Wall temperature at station body_x16_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[143]" valueReference="313" description="Wall temperature at station body_x16_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[144]" valueReference="314" description="Wall temperature at station body_x16_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[145]" valueReference="315" description="Wall temperature at station body_x16_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[146]" valueReference="316" description="Wall temperature at station body_x17_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[147]" valueReference="317" description="Wall temperature at station body_x17_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[148]" valueReference="318" description="Wall temperature at station body_x17_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[149]" valueReference="319" description="Wall temperature at station body_x17_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[150]" valueReference="320" description="Wall temperature at station body_x17_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[151]" valueReference="321" description="Wall temperature at station body_x17_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[152]" valueReference="322" description="Wall temperature at station body_x17_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_wall[153]" valueReference="323" description="Wall temperature at station body_x17_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[1]" valueReference="324" description="Temperature at probe stagnation point (ballast nose tip)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[2]" valueReference="325" description="Temperature at probe ballast core on the axis, 0.1 m" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[3]" valueReference="326" description="Temperature at probe windward fore-body bond line, 0.5 m" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[4]" valueReference="327" description="Temperature at probe mid-body bond line (windward), 1.78 m" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[5]" valueReference="328" description="Temperature at probe casing inner face (windward), 2.25 m" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_probe[6]" valueReference="329" description="Temperature at probe tail OML (windward), 3.4 m" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[1]" valueReference="330" description="Lowest temperature in ballast (Tungsten)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[2]" valueReference="331" description="Lowest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[3]" valueReference="332" description="Lowest temperature in skin (Ti-6Al-4V)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_min[4]" valueReference="333" description="Lowest temperature in casing (Carbon steel)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[1]" valueReference="334" description="Highest temperature in ballast (Tungsten)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[2]" valueReference="335" description="Highest temperature in TPS (Acusil-II)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[3]" valueReference="336" description="Highest temperature in skin (Ti-6Al-4V)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_max[4]" valueReference="337" description="Highest temperature in casing (Carbon steel)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="range_excess" valueReference="338" description="How far the coordinates are outside the property ROM's training range, in box widths (0 inside)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="out_of_range" valueReference="339" description="A coordinate is outside the property ROM's training range (its properties are held at the nearest trained point)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="340" description="Most fixed-point iterations a substep of the last step took" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
