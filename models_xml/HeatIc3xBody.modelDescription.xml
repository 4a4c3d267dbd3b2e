<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HeatIc3xBody" guid="{4efcb388-978e-9bd5-e53f-c03ab6c263e1}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+badeeb48f3de" description="Aerodynamic heating at the heating stations of the IC3X body (nose cap, power-law forebody, cylinder, base): Eckert reference temperature (laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, wall radiation (Klock 2017, section 2.5); station edge conditions and wall temperatures in, heat fluxes out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HeatIc3xBody" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="W/m2">
      <BaseUnit kg="1" s="-3"/>
      <DisplayUnit name="kW/m2" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="ft/s" factor="3.280839895013123"/>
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
      <Build id="0.1.0+badeeb48f3de" codeHash="badeeb48f3dee4d6b5b89db9253db1b15321b422a93d72f1d683fd12b993f643" bundle="hsvlib_badeeb48f3de" pythonfmu="0.7.0" dataRecipe="d7f3e9af6327cb176f4028de2ebb6ecee6b6dfb7f821789afe286867e6bf1e83"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="transition" valueReference="0" description="Boundary-layer transition threshold of Re_theta / M_e: turbulent where it is reached (0: turbulent everywhere, the seed's worst case; a very large value: laminar everywhere)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="lewis" valueReference="1" description="Lewis number of the Fay-Riddell stagnation heating (the seed takes 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0.1" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="equilibrium" valueReference="2" description="Post-shock state of the stagnation heating: true equilibrium (vibrationally excited air), false frozen (perfect gas)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[1]" valueReference="3" description="Edge pressure (the aero FMU's p_e) at heating station stagnation" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="4" description="Edge pressure (the aero FMU's p_e) at heating station nose_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="5" description="Edge pressure (the aero FMU's p_e) at heating station nose_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="6" description="Edge pressure (the aero FMU's p_e) at heating station nose_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="7" description="Edge pressure (the aero FMU's p_e) at heating station nose_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="8" description="Edge pressure (the aero FMU's p_e) at heating station nose_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="9" description="Edge pressure (the aero FMU's p_e) at heating station nose_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="10" description="Edge pressure (the aero FMU's p_e) at heating station nose_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="11" description="Edge pressure (the aero FMU's p_e) at heating station nose_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="12" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="13" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="14" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="15" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="16" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="17" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="18" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="19" description="Edge pressure (the aero FMU's p_e) at heating station body_x00_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="20" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="21" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="22" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="23" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[22]" valueReference="24" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[23]" valueReference="25" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[24]" valueReference="26" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[25]" valueReference="27" description="Edge pressure (the aero FMU's p_e) at heating station body_x01_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[26]" valueReference="28" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[27]" valueReference="29" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[28]" valueReference="30" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[29]" valueReference="31" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[30]" valueReference="32" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[31]" valueReference="33" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[32]" valueReference="34" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[33]" valueReference="35" description="Edge pressure (the aero FMU's p_e) at heating station body_x02_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[34]" valueReference="36" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[35]" valueReference="37" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[36]" valueReference="38" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[37]" valueReference="39" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[38]" valueReference="40" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[39]" valueReference="41" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[40]" valueReference="42" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[41]" valueReference="43" description="Edge pressure (the aero FMU's p_e) at heating station body_x03_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[42]" valueReference="44" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[43]" valueReference="45" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[44]" valueReference="46" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[45]" valueReference="47" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[46]" valueReference="48" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[47]" valueReference="49" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[48]" valueReference="50" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[49]" valueReference="51" description="Edge pressure (the aero FMU's p_e) at heating station body_x04_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[50]" valueReference="52" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[51]" valueReference="53" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[52]" valueReference="54" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[53]" valueReference="55" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[54]" valueReference="56" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[55]" valueReference="57" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[56]" valueReference="58" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[57]" valueReference="59" description="Edge pressure (the aero FMU's p_e) at heating station body_x05_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[58]" valueReference="60" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[59]" valueReference="61" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[60]" valueReference="62" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[61]" valueReference="63" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[62]" valueReference="64" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[63]" valueReference="65" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[64]" valueReference="66" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[65]" valueReference="67" description="Edge pressure (the aero FMU's p_e) at heating station body_x06_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[66]" valueReference="68" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[67]" valueReference="69" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[68]" valueReference="70" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[69]" valueReference="71" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[70]" valueReference="72" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[71]" valueReference="73" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[72]" valueReference="74" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[73]" valueReference="75" description="Edge pressure (the aero FMU's p_e) at heating station body_x07_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[74]" valueReference="76" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[75]" valueReference="77" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[76]" valueReference="78" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[77]" valueReference="79" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[78]" valueReference="80" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[79]" valueReference="81" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[80]" valueReference="82" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[81]" valueReference="83" description="Edge pressure (the aero FMU's p_e) at heating station body_x08_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[82]" valueReference="84" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[83]" valueReference="85" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[84]" valueReference="86" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[85]" valueReference="87" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[86]" valueReference="88" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[87]" valueReference="89" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[88]" valueReference="90" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[89]" valueReference="91" description="Edge pressure (the aero FMU's p_e) at heating station body_x09_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[90]" valueReference="92" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[91]" valueReference="93" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[92]" valueReference="94" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[93]" valueReference="95" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[94]" valueReference="96" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[95]" valueReference="97" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[96]" valueReference="98" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[97]" valueReference="99" description="Edge pressure (the aero FMU's p_e) at heating station body_x10_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[98]" valueReference="100" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[99]" valueReference="101" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[100]" valueReference="102" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[101]" valueReference="103" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[102]" valueReference="104" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[103]" valueReference="105" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[104]" valueReference="106" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[105]" valueReference="107" description="Edge pressure (the aero FMU's p_e) at heating station body_x11_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[106]" valueReference="108" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[107]" valueReference="109" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[108]" valueReference="110" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[109]" valueReference="111" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[110]" valueReference="112" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[111]" valueReference="113" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[112]" valueReference="114" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[113]" valueReference="115" description="Edge pressure (the aero FMU's p_e) at heating station body_x12_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[114]" valueReference="116" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[115]" valueReference="117" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[116]" valueReference="118" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[117]" valueReference="119" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[118]" valueReference="120" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[119]" valueReference="121" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[120]" valueReference="122" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[121]" valueReference="123" description="Edge pressure (the aero FMU's p_e) at heating station body_x13_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[122]" valueReference="124" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[123]" valueReference="125" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[124]" valueReference="126" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[125]" valueReference="127" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[126]" valueReference="128" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[127]" valueReference="129" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[128]" valueReference="130" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[129]" valueReference="131" description="Edge pressure (the aero FMU's p_e) at heating station body_x14_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[130]" valueReference="132" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[131]" valueReference="133" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[132]" valueReference="134" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[133]" valueReference="135" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[134]" valueReference="136" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[135]" valueReference="137" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[136]" valueReference="138" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[137]" valueReference="139" description="Edge pressure (the aero FMU's p_e) at heating station body_x15_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[138]" valueReference="140" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[139]" valueReference="141" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[140]" valueReference="142" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[141]" valueReference="143" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[142]" valueReference="144" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[143]" valueReference="145" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[144]" valueReference="146" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[145]" valueReference="147" description="Edge pressure (the aero FMU's p_e) at heating station body_x16_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[146]" valueReference="148" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p022" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[147]" valueReference="149" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p067" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[148]" valueReference="150" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p112" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[149]" valueReference="151" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p157" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[150]" valueReference="152" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p202" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[151]" valueReference="153" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p247" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[152]" valueReference="154" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p292" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[153]" valueReference="155" description="Edge pressure (the aero FMU's p_e) at heating station body_x17_p337" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="156" description="Edge temperature (the aero FMU's T_e) at heating station stagnation" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="157" description="Edge temperature (the aero FMU's T_e) at heating station nose_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="158" description="Edge temperature (the aero FMU's T_e) at heating station nose_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="159" description="Edge temperature (the aero FMU's T_e) at heating station nose_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="160" description="Edge temperature (the aero FMU's T_e) at heating station nose_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="161" description="Edge temperature (the aero FMU's T_e) at heating station nose_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="162" description="Edge temperature (the aero FMU's T_e) at heating station nose_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="163" description="Edge temperature (the aero FMU's T_e) at heating station nose_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="164" description="Edge temperature (the aero FMU's T_e) at heating station nose_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="165" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="166" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="167" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="168" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="169" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="170" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="171" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="172" description="Edge temperature (the aero FMU's T_e) at heating station body_x00_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="173" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="174" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="175" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="176" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[22]" valueReference="177" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[23]" valueReference="178" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[24]" valueReference="179" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[25]" valueReference="180" description="Edge temperature (the aero FMU's T_e) at heating station body_x01_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[26]" valueReference="181" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[27]" valueReference="182" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[28]" valueReference="183" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[29]" valueReference="184" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[30]" valueReference="185" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[31]" valueReference="186" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[32]" valueReference="187" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[33]" valueReference="188" description="Edge temperature (the aero FMU's T_e) at heating station body_x02_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[34]" valueReference="189" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[35]" valueReference="190" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[36]" valueReference="191" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[37]" valueReference="192" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[38]" valueReference="193" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[39]" valueReference="194" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[40]" valueReference="195" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[41]" valueReference="196" description="Edge temperature (the aero FMU's T_e) at heating station body_x03_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[42]" valueReference="197" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[43]" valueReference="198" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[44]" valueReference="199" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[45]" valueReference="200" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[46]" valueReference="201" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[47]" valueReference="202" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[48]" valueReference="203" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[49]" valueReference="204" description="Edge temperature (the aero FMU's T_e) at heating station body_x04_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[50]" valueReference="205" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[51]" valueReference="206" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[52]" valueReference="207" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[53]" valueReference="208" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[54]" valueReference="209" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[55]" valueReference="210" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[56]" valueReference="211" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[57]" valueReference="212" description="Edge temperature (the aero FMU's T_e) at heating station body_x05_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[58]" valueReference="213" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[59]" valueReference="214" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[60]" valueReference="215" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[61]" valueReference="216" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[62]" valueReference="217" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[63]" valueReference="218" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[64]" valueReference="219" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[65]" valueReference="220" description="Edge temperature (the aero FMU's T_e) at heating station body_x06_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[66]" valueReference="221" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[67]" valueReference="222" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[68]" valueReference="223" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[69]" valueReference="224" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[70]" valueReference="225" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[71]" valueReference="226" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[72]" valueReference="227" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[73]" valueReference="228" description="Edge temperature (the aero FMU's T_e) at heating station body_x07_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[74]" valueReference="229" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[75]" valueReference="230" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[76]" valueReference="231" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[77]" valueReference="232" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[78]" valueReference="233" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[79]" valueReference="234" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[80]" valueReference="235" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[81]" valueReference="236" description="Edge temperature (the aero FMU's T_e) at heating station body_x08_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[82]" valueReference="237" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[83]" valueReference="238" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[84]" valueReference="239" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[85]" valueReference="240" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[86]" valueReference="241" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[87]" valueReference="242" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[88]" valueReference="243" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[89]" valueReference="244" description="Edge temperature (the aero FMU's T_e) at heating station body_x09_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[90]" valueReference="245" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[91]" valueReference="246" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[92]" valueReference="247" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[93]" valueReference="248" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[94]" valueReference="249" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[95]" valueReference="250" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[96]" valueReference="251" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[97]" valueReference="252" description="Edge temperature (the aero FMU's T_e) at heating station body_x10_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[98]" valueReference="253" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[99]" valueReference="254" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[100]" valueReference="255" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[101]" valueReference="256" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[102]" valueReference="257" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[103]" valueReference="258" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[104]" valueReference="259" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[105]" valueReference="260" description="Edge temperature (the aero FMU's T_e) at heating station body_x11_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[106]" valueReference="261" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[107]" valueReference="262" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[108]" valueReference="263" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[109]" valueReference="264" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[110]" valueReference="265" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[111]" valueReference="266" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[112]" valueReference="267" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[113]" valueReference="268" description="Edge temperature (the aero FMU's T_e) at heating station body_x12_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[114]" valueReference="269" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[115]" valueReference="270" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[116]" valueReference="271" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[117]" valueReference="272" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[118]" valueReference="273" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[119]" valueReference="274" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[120]" valueReference="275" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[121]" valueReference="276" description="Edge temperature (the aero FMU's T_e) at heating station body_x13_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[122]" valueReference="277" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[123]" valueReference="278" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[124]" valueReference="279" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[125]" valueReference="280" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[126]" valueReference="281" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[127]" valueReference="282" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[128]" valueReference="283" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[129]" valueReference="284" description="Edge temperature (the aero FMU's T_e) at heating station body_x14_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[130]" valueReference="285" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[131]" valueReference="286" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[132]" valueReference="287" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[133]" valueReference="288" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[134]" valueReference="289" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[135]" valueReference="290" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[136]" valueReference="291" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[137]" valueReference="292" description="Edge temperature (the aero FMU's T_e) at heating station body_x15_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[138]" valueReference="293" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[139]" valueReference="294" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[140]" valueReference="295" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[141]" valueReference="296" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[142]" valueReference="297" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[143]" valueReference="298" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[144]" valueReference="299" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[145]" valueReference="300" description="Edge temperature (the aero FMU's T_e) at heating station body_x16_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[146]" valueReference="301" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p022" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[147]" valueReference="302" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p067" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[148]" valueReference="303" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p112" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[149]" valueReference="304" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p157" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[150]" valueReference="305" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p202" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[151]" valueReference="306" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p247" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[152]" valueReference="307" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p292" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[153]" valueReference="308" description="Edge temperature (the aero FMU's T_e) at heating station body_x17_p337" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="309" description="Edge Mach number (the aero FMU's M_e) at heating station stagnation" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="310" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="311" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="312" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="313" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="314" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="315" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="316" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="317" description="Edge Mach number (the aero FMU's M_e) at heating station nose_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="318" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="319" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="320" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="321" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="322" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="323" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="324" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="325" description="Edge Mach number (the aero FMU's M_e) at heating station body_x00_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="326" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="327" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="328" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="329" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[22]" valueReference="330" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[23]" valueReference="331" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[24]" valueReference="332" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[25]" valueReference="333" description="Edge Mach number (the aero FMU's M_e) at heating station body_x01_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[26]" valueReference="334" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[27]" valueReference="335" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[28]" valueReference="336" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[29]" valueReference="337" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[30]" valueReference="338" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[31]" valueReference="339" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[32]" valueReference="340" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[33]" valueReference="341" description="Edge Mach number (the aero FMU's M_e) at heating station body_x02_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[34]" valueReference="342" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[35]" valueReference="343" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[36]" valueReference="344" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[37]" valueReference="345" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[38]" valueReference="346" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[39]" valueReference="347" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[40]" valueReference="348" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[41]" valueReference="349" description="Edge Mach number (the aero FMU's M_e) at heating station body_x03_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[42]" valueReference="350" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[43]" valueReference="351" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[44]" valueReference="352" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[45]" valueReference="353" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[46]" valueReference="354" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[47]" valueReference="355" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[48]" valueReference="356" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[49]" valueReference="357" description="Edge Mach number (the aero FMU's M_e) at heating station body_x04_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[50]" valueReference="358" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[51]" valueReference="359" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[52]" valueReference="360" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[53]" valueReference="361" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[54]" valueReference="362" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[55]" valueReference="363" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[56]" valueReference="364" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[57]" valueReference="365" description="Edge Mach number (the aero FMU's M_e) at heating station body_x05_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[58]" valueReference="366" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[59]" valueReference="367" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[60]" valueReference="368" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[61]" valueReference="369" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[62]" valueReference="370" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[63]" valueReference="371" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[64]" valueReference="372" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[65]" valueReference="373" description="Edge Mach number (the aero FMU's M_e) at heating station body_x06_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[66]" valueReference="374" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[67]" valueReference="375" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[68]" valueReference="376" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[69]" valueReference="377" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[70]" valueReference="378" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[71]" valueReference="379" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[72]" valueReference="380" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[73]" valueReference="381" description="Edge Mach number (the aero FMU's M_e) at heating station body_x07_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[74]" valueReference="382" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[75]" valueReference="383" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[76]" valueReference="384" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[77]" valueReference="385" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[78]" valueReference="386" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[79]" valueReference="387" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[80]" valueReference="388" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[81]" valueReference="389" description="Edge Mach number (the aero FMU's M_e) at heating station body_x08_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[82]" valueReference="390" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[83]" valueReference="391" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[84]" valueReference="392" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[85]" valueReference="393" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[86]" valueReference="394" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[87]" valueReference="395" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[88]" valueReference="396" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[89]" valueReference="397" description="Edge Mach number (the aero FMU's M_e) at heating station body_x09_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[90]" valueReference="398" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[91]" valueReference="399" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[92]" valueReference="400" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[93]" valueReference="401" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[94]" valueReference="402" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[95]" valueReference="403" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[96]" valueReference="404" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[97]" valueReference="405" description="Edge Mach number (the aero FMU's M_e) at heating station body_x10_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[98]" valueReference="406" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[99]" valueReference="407" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[100]" valueReference="408" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[101]" valueReference="409" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[102]" valueReference="410" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[103]" valueReference="411" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[104]" valueReference="412" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[105]" valueReference="413" description="Edge Mach number (the aero FMU's M_e) at heating station body_x11_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[106]" valueReference="414" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[107]" valueReference="415" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[108]" valueReference="416" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[109]" valueReference="417" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[110]" valueReference="418" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[111]" valueReference="419" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[112]" valueReference="420" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[113]" valueReference="421" description="Edge Mach number (the aero FMU's M_e) at heating station body_x12_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[114]" valueReference="422" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[115]" valueReference="423" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[116]" valueReference="424" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[117]" valueReference="425" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[118]" valueReference="426" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[119]" valueReference="427" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[120]" valueReference="428" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[121]" valueReference="429" description="Edge Mach number (the aero FMU's M_e) at heating station body_x13_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[122]" valueReference="430" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[123]" valueReference="431" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[124]" valueReference="432" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[125]" valueReference="433" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[126]" valueReference="434" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[127]" valueReference="435" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[128]" valueReference="436" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[129]" valueReference="437" description="Edge Mach number (the aero FMU's M_e) at heating station body_x14_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[130]" valueReference="438" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[131]" valueReference="439" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[132]" valueReference="440" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[133]" valueReference="441" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[134]" valueReference="442" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[135]" valueReference="443" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[136]" valueReference="444" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[137]" valueReference="445" description="Edge Mach number (the aero FMU's M_e) at heating station body_x15_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[138]" valueReference="446" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[139]" valueReference="447" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[140]" valueReference="448" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[141]" valueReference="449" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[142]" valueReference="450" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[143]" valueReference="451" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[144]" valueReference="452" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[145]" valueReference="453" description="Edge Mach number (the aero FMU's M_e) at heating station body_x16_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[146]" valueReference="454" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p022" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[147]" valueReference="455" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p067" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[148]" valueReference="456" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p112" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[149]" valueReference="457" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p157" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[150]" valueReference="458" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p202" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[151]" valueReference="459" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p247" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[152]" valueReference="460" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p292" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[153]" valueReference="461" description="Edge Mach number (the aero FMU's M_e) at heating station body_x17_p337" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="462" description="Edge velocity (the aero FMU's V_e) at heating station stagnation" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="463" description="Edge velocity (the aero FMU's V_e) at heating station nose_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="464" description="Edge velocity (the aero FMU's V_e) at heating station nose_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="465" description="Edge velocity (the aero FMU's V_e) at heating station nose_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="466" description="Edge velocity (the aero FMU's V_e) at heating station nose_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="467" description="Edge velocity (the aero FMU's V_e) at heating station nose_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="468" description="Edge velocity (the aero FMU's V_e) at heating station nose_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="469" description="Edge velocity (the aero FMU's V_e) at heating station nose_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="470" description="Edge velocity (the aero FMU's V_e) at heating station nose_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="471" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="472" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="473" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="474" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="475" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="476" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="477" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="478" description="Edge velocity (the aero FMU's V_e) at heating station body_x00_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="479" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="480" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="481" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="482" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[22]" valueReference="483" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[23]" valueReference="484" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[24]" valueReference="485" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[25]" valueReference="486" description="Edge velocity (the aero FMU's V_e) at heating station body_x01_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[26]" valueReference="487" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[27]" valueReference="488" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[28]" valueReference="489" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[29]" valueReference="490" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[30]" valueReference="491" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[31]" valueReference="492" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[32]" valueReference="493" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[33]" valueReference="494" description="Edge velocity (the aero FMU's V_e) at heating station body_x02_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[34]" valueReference="495" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[35]" valueReference="496" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[36]" valueReference="497" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[37]" valueReference="498" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[38]" valueReference="499" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[39]" valueReference="500" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[40]" valueReference="501" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[41]" valueReference="502" description="Edge velocity (the aero FMU's V_e) at heating station body_x03_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[42]" valueReference="503" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[43]" valueReference="504" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[44]" valueReference="505" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[45]" valueReference="506" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[46]" valueReference="507" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[47]" valueReference="508" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[48]" valueReference="509" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[49]" valueReference="510" description="Edge velocity (the aero FMU's V_e) at heating station body_x04_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[50]" valueReference="511" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[51]" valueReference="512" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[52]" valueReference="513" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[53]" valueReference="514" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[54]" valueReference="515" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[55]" valueReference="516" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[56]" valueReference="517" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[57]" valueReference="518" description="Edge velocity (the aero FMU's V_e) at heating station body_x05_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[58]" valueReference="519" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[59]" valueReference="520" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[60]" valueReference="521" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[61]" valueReference="522" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[62]" valueReference="523" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[63]" valueReference="524" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[64]" valueReference="525" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[65]" valueReference="526" description="Edge velocity (the aero FMU's V_e) at heating station body_x06_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[66]" valueReference="527" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[67]" valueReference="528" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[68]" valueReference="529" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[69]" valueReference="530" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[70]" valueReference="531" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[71]" valueReference="532" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[72]" valueReference="533" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[73]" valueReference="534" description="Edge velocity (the aero FMU's V_e) at heating station body_x07_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[74]" valueReference="535" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[75]" valueReference="536" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[76]" valueReference="537" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[77]" valueReference="538" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[78]" valueReference="539" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[79]" valueReference="540" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[80]" valueReference="541" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[81]" valueReference="542" description="Edge velocity (the aero FMU's V_e) at heating station body_x08_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[82]" valueReference="543" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[83]" valueReference="544" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[84]" valueReference="545" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[85]" valueReference="546" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[86]" valueReference="547" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[87]" valueReference="548" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[88]" valueReference="549" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[89]" valueReference="550" description="Edge velocity (the aero FMU's V_e) at heating station body_x09_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[90]" valueReference="551" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[91]" valueReference="552" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[92]" valueReference="553" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[93]" valueReference="554" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[94]" valueReference="555" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[95]" valueReference="556" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[96]" valueReference="557" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[97]" valueReference="558" description="Edge velocity (the aero FMU's V_e) at heating station body_x10_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[98]" valueReference="559" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[99]" valueReference="560" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[100]" valueReference="561" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[101]" valueReference="562" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[102]" valueReference="563" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[103]" valueReference="564" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[104]" valueReference="565" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[105]" valueReference="566" description="Edge velocity (the aero FMU's V_e) at heating station body_x11_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[106]" valueReference="567" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[107]" valueReference="568" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[108]" valueReference="569" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[109]" valueReference="570" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[110]" valueReference="571" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[111]" valueReference="572" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[112]" valueReference="573" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[113]" valueReference="574" description="Edge velocity (the aero FMU's V_e) at heating station body_x12_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[114]" valueReference="575" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[115]" valueReference="576" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[116]" valueReference="577" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[117]" valueReference="578" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[118]" valueReference="579" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[119]" valueReference="580" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[120]" valueReference="581" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[121]" valueReference="582" description="Edge velocity (the aero FMU's V_e) at heating station body_x13_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[122]" valueReference="583" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[123]" valueReference="584" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[124]" valueReference="585" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[125]" valueReference="586" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[126]" valueReference="587" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[127]" valueReference="588" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[128]" valueReference="589" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[129]" valueReference="590" description="Edge velocity (the aero FMU's V_e) at heating station body_x14_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[130]" valueReference="591" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[131]" valueReference="592" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[132]" valueReference="593" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[133]" valueReference="594" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[134]" valueReference="595" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[135]" valueReference="596" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[136]" valueReference="597" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[137]" valueReference="598" description="Edge velocity (the aero FMU's V_e) at heating station body_x15_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[138]" valueReference="599" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[139]" valueReference="600" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[140]" valueReference="601" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[141]" valueReference="602" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[142]" valueReference="603" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[143]" valueReference="604" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[144]" valueReference="605" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[145]" valueReference="606" description="Edge velocity (the aero FMU's V_e) at heating station body_x16_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[146]" valueReference="607" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p022" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[147]" valueReference="608" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p067" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[148]" valueReference="609" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p112" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[149]" valueReference="610" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p157" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[150]" valueReference="611" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p202" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[151]" valueReference="612" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p247" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[152]" valueReference="613" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p292" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[153]" valueReference="614" description="Edge velocity (the aero FMU's V_e) at heating station body_x17_p337" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[1]" valueReference="615" description="Wall temperature at heating station stagnation" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[2]" valueReference="616" description="Wall temperature at heating station nose_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[3]" valueReference="617" description="Wall temperature at heating station nose_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[4]" valueReference="618" description="Wall temperature at heating station nose_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[5]" valueReference="619" description="Wall temperature at heating station nose_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[6]" valueReference="620" description="Wall temperature at heating station nose_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[7]" valueReference="621" description="Wall temperature at heating station nose_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[8]" valueReference="622" description="Wall temperature at heating station nose_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[9]" valueReference="623" description="Wall temperature at heating station nose_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[10]" valueReference="624" description="Wall temperature at heating station body_x00_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[11]" valueReference="625" description="Wall temperature at heating station body_x00_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[12]" valueReference="626" description="Wall temperature at heating station body_x00_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[13]" valueReference="627" description="Wall temperature at heating station body_x00_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[14]" valueReference="628" description="Wall temperature at heating station body_x00_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[15]" valueReference="629" description="Wall temperature at heating station body_x00_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[16]" valueReference="630" description="Wall temperature at heating station body_x00_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[17]" valueReference="631" description="Wall temperature at heating station body_x00_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[18]" valueReference="632" description="Wall temperature at heating station body_x01_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[19]" valueReference="633" description="Wall temperature at heating station body_x01_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[20]" valueReference="634" description="Wall temperature at heating station body_x01_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[21]" valueReference="635" description="Wall temperature at heating station body_x01_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[22]" valueReference="636" description="Wall temperature at heating station body_x01_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[23]" valueReference="637" description="Wall temperature at heating station body_x01_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[24]" valueReference="638" description="Wall temperature at heating station body_x01_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[25]" valueReference="639" description="Wall temperature at heating station body_x01_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[26]" valueReference="640" description="Wall temperature at heating station body_x02_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[27]" valueReference="641" description="Wall temperature at heating station body_x02_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[28]" valueReference="642" description="Wall temperature at heating station body_x02_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[29]" valueReference="643" description="Wall temperature at heating station body_x02_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[30]" valueReference="644" description="Wall temperature at heating station body_x02_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[31]" valueReference="645" description="Wall temperature at heating station body_x02_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[32]" valueReference="646" description="Wall temperature at heating station body_x02_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[33]" valueReference="647" description="Wall temperature at heating station body_x02_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[34]" valueReference="648" description="Wall temperature at heating station body_x03_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[35]" valueReference="649" description="Wall temperature at heating station body_x03_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[36]" valueReference="650" description="Wall temperature at heating station body_x03_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[37]" valueReference="651" description="Wall temperature at heating station body_x03_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[38]" valueReference="652" description="Wall temperature at heating station body_x03_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[39]" valueReference="653" description="Wall temperature at heating station body_x03_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[40]" valueReference="654" description="Wall temperature at heating station body_x03_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[41]" valueReference="655" description="Wall temperature at heating station body_x03_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[42]" valueReference="656" description="Wall temperature at heating station body_x04_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[43]" valueReference="657" description="Wall temperature at heating station body_x04_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[44]" valueReference="658" description="Wall temperature at heating station body_x04_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[45]" valueReference="659" description="Wall temperature at heating station body_x04_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[46]" valueReference="660" description="Wall temperature at heating station body_x04_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[47]" valueReference="661" description="Wall temperature at heating station body_x04_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[48]" valueReference="662" description="Wall temperature at heating station body_x04_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[49]" valueReference="663" description="Wall temperature at heating station body_x04_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[50]" valueReference="664" description="Wall temperature at heating station body_x05_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[51]" valueReference="665" description="Wall temperature at heating station body_x05_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[52]" valueReference="666" description="Wall temperature at heating station body_x05_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[53]" valueReference="667" description="Wall temperature at heating station body_x05_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[54]" valueReference="668" description="Wall temperature at heating station body_x05_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[55]" valueReference="669" description="Wall temperature at heating station body_x05_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[56]" valueReference="670" description="Wall temperature at heating station body_x05_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[57]" valueReference="671" description="Wall temperature at heating station body_x05_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[58]" valueReference="672" description="Wall temperature at heating station body_x06_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[59]" valueReference="673" description="Wall temperature at heating station body_x06_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[60]" valueReference="674" description="Wall temperature at heating station body_x06_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[61]" valueReference="675" description="Wall temperature at heating station body_x06_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[62]" valueReference="676" description="Wall temperature at heating station body_x06_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[63]" valueReference="677" description="Wall temperature at heating station body_x06_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[64]" valueReference="678" description="Wall temperature at heating station body_x06_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[65]" valueReference="679" description="Wall temperature at heating station body_x06_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[66]" valueReference="680" description="Wall temperature at heating station body_x07_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[67]" valueReference="681" description="Wall temperature at heating station body_x07_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[68]" valueReference="682" description="Wall temperature at heating station body_x07_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[69]" valueReference="683" description="Wall temperature at heating station body_x07_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[70]" valueReference="684" description="Wall temperature at heating station body_x07_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[71]" valueReference="685" description="Wall temperature at heating station body_x07_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[72]" valueReference="686" description="Wall temperature at heating station body_x07_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[73]" valueReference="687" description="Wall temperature at heating station body_x07_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[74]" valueReference="688" description="Wall temperature at heating station body_x08_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[75]" valueReference="689" description="Wall temperature at heating station body_x08_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[76]" valueReference="690" description="Wall temperature at heating station body_x08_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[77]" valueReference="691" description="Wall temperature at heating station body_x08_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[78]" valueReference="692" description="Wall temperature at heating station body_x08_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[79]" valueReference="693" description="Wall temperature at heating station body_x08_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[80]" valueReference="694" description="Wall temperature at heating station body_x08_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[81]" valueReference="695" description="Wall temperature at heating station body_x08_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[82]" valueReference="696" description="Wall temperature at heating station body_x09_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[83]" valueReference="697" description="Wall temperature at heating station body_x09_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[84]" valueReference="698" description="Wall temperature at heating station body_x09_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[85]" valueReference="699" description="Wall temperature at heating station body_x09_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[86]" valueReference="700" description="Wall temperature at heating station body_x09_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[87]" valueReference="701" description="Wall temperature at heating station body_x09_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[88]" valueReference="702" description="Wall temperature at heating station body_x09_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[89]" valueReference="703" description="Wall temperature at heating station body_x09_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[90]" valueReference="704" description="Wall temperature at heating station body_x10_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[91]" valueReference="705" description="Wall temperature at heating station body_x10_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[92]" valueReference="706" description="Wall temperature at heating station body_x10_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[93]" valueReference="707" description="Wall temperature at heating station body_x10_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[94]" valueReference="708" description="Wall temperature at heating station body_x10_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[95]" valueReference="709" description="Wall temperature at heating station body_x10_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[96]" valueReference="710" description="Wall temperature at heating station body_x10_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[97]" valueReference="711" description="Wall temperature at heating station body_x10_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[98]" valueReference="712" description="Wall temperature at heating station body_x11_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[99]" valueReference="713" description="Wall temperature at heating station body_x11_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[100]" valueReference="714" description="Wall temperature at heating station body_x11_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[101]" valueReference="715" description="Wall temperature at heating station body_x11_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[102]" valueReference="716" description="Wall temperature at heating station body_x11_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[103]" valueReference="717" description="Wall temperature at heating station body_x11_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[104]" valueReference="718" description="Wall temperature at heating station body_x11_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[105]" valueReference="719" description="Wall temperature at heating station body_x11_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[106]" valueReference="720" description="Wall temperature at heating station body_x12_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[107]" valueReference="721" description="Wall temperature at heating station body_x12_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[108]" valueReference="722" description="Wall temperature at heating station body_x12_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[109]" valueReference="723" description="Wall temperature at heating station body_x12_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[110]" valueReference="724" description="Wall temperature at heating station body_x12_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[111]" valueReference="725" description="Wall temperature at heating station body_x12_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[112]" valueReference="726" description="Wall temperature at heating station body_x12_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[113]" valueReference="727" description="Wall temperature at heating station body_x12_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[114]" valueReference="728" description="Wall temperature at heating station body_x13_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[115]" valueReference="729" description="Wall temperature at heating station body_x13_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[116]" valueReference="730" description="Wall temperature at heating station body_x13_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[117]" valueReference="731" description="Wall temperature at heating station body_x13_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[118]" valueReference="732" description="Wall temperature at heating station body_x13_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[119]" valueReference="733" description="Wall temperature at heating station body_x13_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[120]" valueReference="734" description="Wall temperature at heating station body_x13_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[121]" valueReference="735" description="Wall temperature at heating station body_x13_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[122]" valueReference="736" description="Wall temperature at heating station body_x14_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[123]" valueReference="737" description="Wall temperature at heating station body_x14_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[124]" valueReference="738" description="Wall temperature at heating station body_x14_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[125]" valueReference="739" description="Wall temperature at heating station body_x14_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[126]" valueReference="740" description="Wall temperature at heating station body_x14_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[127]" valueReference="741" description="Wall temperature at heating station body_x14_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[128]" valueReference="742" description="Wall temperature at heating station body_x14_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[129]" valueReference="743" description="Wall temperature at heating station body_x14_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[130]" valueReference="744" description="Wall temperature at heating station body_x15_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[131]" valueReference="745" description="Wall temperature at heating station body_x15_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[132]" valueReference="746" description="Wall temperature at heating station body_x15_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[133]" valueReference="747" description="Wall temperature at heating station body_x15_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[134]" valueReference="748" description="Wall temperature at heating station body_x15_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[135]" valueReference="749" description="Wall temperature at heating station body_x15_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[136]" valueReference="750" description="Wall temperature at heating station body_x15_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[137]" valueReference="751" description="Wall temperature at heating station body_x15_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[138]" valueReference="752" description="Wall temperature at heating station body_x16_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[139]" valueReference="753" description="Wall temperature at heating station body_x16_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[140]" valueReference="754" description="Wall temperature at heating station body_x16_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[141]" valueReference="755" description="Wall temperature at heating station body_x16_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[142]" valueReference="756" description="Wall temperature at heating station body_x16_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[143]" valueReference="757" description="Wall temperature at heating station body_x16_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[144]" valueReference="758" description="Wall temperature at heating station body_x16_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[145]" valueReference="759" description="Wall temperature at heating station body_x16_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[146]" valueReference="760" description="Wall temperature at heating station body_x17_p022" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[147]" valueReference="761" description="Wall temperature at heating station body_x17_p067" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[148]" valueReference="762" description="Wall temperature at heating station body_x17_p112" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[149]" valueReference="763" description="Wall temperature at heating station body_x17_p157" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[150]" valueReference="764" description="Wall temperature at heating station body_x17_p202" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[151]" valueReference="765" description="Wall temperature at heating station body_x17_p247" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[152]" valueReference="766" description="Wall temperature at heating station body_x17_p292" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[153]" valueReference="767" description="Wall temperature at heating station body_x17_p337" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="768" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="769" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="770" description="Airspeed (the 6-DOF body's V)" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[1]" valueReference="771" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station stagnation (stagnation)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[2]" valueReference="772" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[3]" valueReference="773" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[4]" valueReference="774" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[5]" valueReference="775" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[6]" valueReference="776" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[7]" valueReference="777" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[8]" valueReference="778" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[9]" valueReference="779" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[10]" valueReference="780" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[11]" valueReference="781" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[12]" valueReference="782" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[13]" valueReference="783" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[14]" valueReference="784" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[15]" valueReference="785" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[16]" valueReference="786" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[17]" valueReference="787" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x00_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[18]" valueReference="788" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[19]" valueReference="789" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[20]" valueReference="790" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[21]" valueReference="791" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[22]" valueReference="792" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[23]" valueReference="793" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[24]" valueReference="794" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[25]" valueReference="795" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x01_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[26]" valueReference="796" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[27]" valueReference="797" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[28]" valueReference="798" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[29]" valueReference="799" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[30]" valueReference="800" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[31]" valueReference="801" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[32]" valueReference="802" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[33]" valueReference="803" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x02_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[34]" valueReference="804" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[35]" valueReference="805" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[36]" valueReference="806" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[37]" valueReference="807" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[38]" valueReference="808" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[39]" valueReference="809" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[40]" valueReference="810" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[41]" valueReference="811" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x03_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[42]" valueReference="812" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[43]" valueReference="813" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[44]" valueReference="814" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[45]" valueReference="815" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[46]" valueReference="816" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[47]" valueReference="817" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[48]" valueReference="818" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[49]" valueReference="819" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x04_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[50]" valueReference="820" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[51]" valueReference="821" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[52]" valueReference="822" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[53]" valueReference="823" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[54]" valueReference="824" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[55]" valueReference="825" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[56]" valueReference="826" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[57]" valueReference="827" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x05_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[58]" valueReference="828" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[59]" valueReference="829" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[60]" valueReference="830" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[61]" valueReference="831" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[62]" valueReference="832" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[63]" valueReference="833" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[64]" valueReference="834" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[65]" valueReference="835" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x06_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[66]" valueReference="836" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[67]" valueReference="837" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[68]" valueReference="838" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[69]" valueReference="839" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[70]" valueReference="840" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[71]" valueReference="841" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[72]" valueReference="842" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[73]" valueReference="843" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x07_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[74]" valueReference="844" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[75]" valueReference="845" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[76]" valueReference="846" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[77]" valueReference="847" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[78]" valueReference="848" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[79]" valueReference="849" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[80]" valueReference="850" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[81]" valueReference="851" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x08_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[82]" valueReference="852" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[83]" valueReference="853" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[84]" valueReference="854" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[85]" valueReference="855" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[86]" valueReference="856" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[87]" valueReference="857" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[88]" valueReference="858" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[89]" valueReference="859" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x09_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[90]" valueReference="860" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[91]" valueReference="861" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[92]" valueReference="862" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[93]" valueReference="863" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[94]" valueReference="864" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[95]" valueReference="865" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[96]" valueReference="866" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[97]" valueReference="867" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x10_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[98]" valueReference="868" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[99]" valueReference="869" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[100]" valueReference="870" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[101]" valueReference="871" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[102]" valueReference="872" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[103]" valueReference="873" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[104]" valueReference="874" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[105]" valueReference="875" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x11_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[106]" valueReference="876" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[107]" valueReference="877" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[108]" valueReference="878" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[109]" valueReference="879" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[110]" valueReference="880" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[111]" valueReference="881" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[112]" valueReference="882" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[113]" valueReference="883" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x12_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[114]" valueReference="884" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[115]" valueReference="885" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[116]" valueReference="886" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[117]" valueReference="887" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[118]" valueReference="888" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[119]" valueReference="889" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[120]" valueReference="890" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[121]" valueReference="891" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x13_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[122]" valueReference="892" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[123]" valueReference="893" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[124]" valueReference="894" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[125]" valueReference="895" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[126]" valueReference="896" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[127]" valueReference="897" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[128]" valueReference="898" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[129]" valueReference="899" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x14_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[130]" valueReference="900" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[131]" valueReference="901" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[132]" valueReference="902" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[133]" valueReference="903" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[134]" valueReference="904" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[135]" valueReference="905" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[136]" valueReference="906" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[137]" valueReference="907" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x15_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[138]" valueReference="908" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[139]" valueReference="909" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[140]" valueReference="910" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[141]" valueReference="911" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[142]" valueReference="912" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[143]" valueReference="913" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[144]" valueReference="914" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[145]" valueReference="915" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x16_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[146]" valueReference="916" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[147]" valueReference="917" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[148]" valueReference="918" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[149]" valueReference="919" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[150]" valueReference="920" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[151]" valueReference="921" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[152]" valueReference="922" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[153]" valueReference="923" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station body_x17_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[1]" valueReference="924" description="Convective heat flux into the wall at heating station stagnation (stagnation)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[2]" valueReference="925" description="Convective heat flux into the wall at heating station nose_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[3]" valueReference="926" description="Convective heat flux into the wall at heating station nose_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[4]" valueReference="927" description="Convective heat flux into the wall at heating station nose_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[5]" valueReference="928" description="Convective heat flux into the wall at heating station nose_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[6]" valueReference="929" description="Convective heat flux into the wall at heating station nose_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[7]" valueReference="930" description="Convective heat flux into the wall at heating station nose_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[8]" valueReference="931" description="Convective heat flux into the wall at heating station nose_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[9]" valueReference="932" description="Convective heat flux into the wall at heating station nose_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[10]" valueReference="933" description="Convective heat flux into the wall at heating station body_x00_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[11]" valueReference="934" description="Convective heat flux into the wall at heating station body_x00_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[12]" valueReference="935" description="Convective heat flux into the wall at heating station body_x00_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[13]" valueReference="936" description="Convective heat flux into the wall at heating station body_x00_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[14]" valueReference="937" description="Convective heat flux into the wall at heating station body_x00_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[15]" valueReference="938" description="Convective heat flux into the wall at heating station body_x00_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[16]" valueReference="939" description="Convective heat flux into the wall at heating station body_x00_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[17]" valueReference="940" description="Convective heat flux into the wall at heating station body_x00_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[18]" valueReference="941" description="Convective heat flux into the wall at heating station body_x01_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[19]" valueReference="942" description="Convective heat flux into the wall at heating station body_x01_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[20]" valueReference="943" description="Convective heat flux into the wall at heating station body_x01_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[21]" valueReference="944" description="Convective heat flux into the wall at heating station body_x01_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[22]" valueReference="945" description="Convective heat flux into the wall at heating station body_x01_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[23]" valueReference="946" description="Convective heat flux into the wall at heating station body_x01_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[24]" valueReference="947" description="Convective heat flux into the wall at heating station body_x01_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[25]" valueReference="948" description="Convective heat flux into the wall at heating station body_x01_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[26]" valueReference="949" description="Convective heat flux into the wall at heating station body_x02_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[27]" valueReference="950" description="Convective heat flux into the wall at heating station body_x02_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[28]" valueReference="951" description="Convective heat flux into the wall at heating station body_x02_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[29]" valueReference="952" description="Convective heat flux into the wall at heating station body_x02_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[30]" valueReference="953" description="Convective heat flux into the wall at heating station body_x02_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[31]" valueReference="954" description="Convective heat flux into the wall at heating station body_x02_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[32]" valueReference="955" description="Convective heat flux into the wall at heating station body_x02_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[33]" valueReference="956" description="Convective heat flux into the wall at heating station body_x02_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[34]" valueReference="957" description="Convective heat flux into the wall at heating station body_x03_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[35]" valueReference="958" description="Convective heat flux into the wall at heating station body_x03_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[36]" valueReference="959" description="Convective heat flux into the wall at heating station body_x03_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[37]" valueReference="960" description="Convective heat flux into the wall at heating station body_x03_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[38]" valueReference="961" description="Convective heat flux into the wall at heating station body_x03_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[39]" valueReference="962" description="Convective heat flux into the wall at heating station body_x03_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[40]" valueReference="963" description="Convective heat flux into the wall at heating station body_x03_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[41]" valueReference="964" description="Convective heat flux into the wall at heating station body_x03_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[42]" valueReference="965" description="Convective heat flux into the wall at heating station body_x04_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[43]" valueReference="966" description="Convective heat flux into the wall at heating station body_x04_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[44]" valueReference="967" description="Convective heat flux into the wall at heating station body_x04_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[45]" valueReference="968" description="Convective heat flux into the wall at heating station body_x04_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[46]" valueReference="969" description="Convective heat flux into the wall at heating station body_x04_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[47]" valueReference="970" description="Convective heat flux into the wall at heating station body_x04_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[48]" valueReference="971" description="Convective heat flux into the wall at heating station body_x04_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[49]" valueReference="972" description="Convective heat flux into the wall at heating station body_x04_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[50]" valueReference="973" description="Convective heat flux into the wall at heating station body_x05_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[51]" valueReference="974" description="Convective heat flux into the wall at heating station body_x05_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[52]" valueReference="975" description="Convective heat flux into the wall at heating station body_x05_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[53]" valueReference="976" description="Convective heat flux into the wall at heating station body_x05_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[54]" valueReference="977" description="Convective heat flux into the wall at heating station body_x05_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[55]" valueReference="978" description="Convective heat flux into the wall at heating station body_x05_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[56]" valueReference="979" description="Convective heat flux into the wall at heating station body_x05_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[57]" valueReference="980" description="Convective heat flux into the wall at heating station body_x05_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[58]" valueReference="981" description="Convective heat flux into the wall at heating station body_x06_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[59]" valueReference="982" description="Convective heat flux into the wall at heating station body_x06_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[60]" valueReference="983" description="Convective heat flux into the wall at heating station body_x06_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[61]" valueReference="984" description="Convective heat flux into the wall at heating station body_x06_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[62]" valueReference="985" description="Convective heat flux into the wall at heating station body_x06_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[63]" valueReference="986" description="Convective heat flux into the wall at heating station body_x06_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[64]" valueReference="987" description="Convective heat flux into the wall at heating station body_x06_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[65]" valueReference="988" description="Convective heat flux into the wall at heating station body_x06_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[66]" valueReference="989" description="Convective heat flux into the wall at heating station body_x07_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[67]" valueReference="990" description="Convective heat flux into the wall at heating station body_x07_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[68]" valueReference="991" description="Convective heat flux into the wall at heating station body_x07_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[69]" valueReference="992" description="Convective heat flux into the wall at heating station body_x07_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[70]" valueReference="993" description="Convective heat flux into the wall at heating station body_x07_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[71]" valueReference="994" description="Convective heat flux into the wall at heating station body_x07_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[72]" valueReference="995" description="Convective heat flux into the wall at heating station body_x07_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[73]" valueReference="996" description="Convective heat flux into the wall at heating station body_x07_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[74]" valueReference="997" description="Convective heat flux into the wall at heating station body_x08_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[75]" valueReference="998" description="Convective heat flux into the wall at heating station body_x08_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[76]" valueReference="999" description="Convective heat flux into the wall at heating station body_x08_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[77]" valueReference="1000" description="Convective heat flux into the wall at heating station body_x08_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[78]" valueReference="1001" description="Convective heat flux into the wall at heating station body_x08_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[79]" valueReference="1002" description="Convective heat flux into the wall at heating station body_x08_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[80]" valueReference="1003" description="Convective heat flux into the wall at heating station body_x08_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[81]" valueReference="1004" description="Convective heat flux into the wall at heating station body_x08_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[82]" valueReference="1005" description="Convective heat flux into the wall at heating station body_x09_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[83]" valueReference="1006" description="Convective heat flux into the wall at heating station body_x09_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[84]" valueReference="1007" description="Convective heat flux into the wall at heating station body_x09_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[85]" valueReference="1008" description="Convective heat flux into the wall at heating station body_x09_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[86]" valueReference="1009" description="Convective heat flux into the wall at heating station body_x09_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[87]" valueReference="1010" description="Convective heat flux into the wall at heating station body_x09_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[88]" valueReference="1011" description="Convective heat flux into the wall at heating station body_x09_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[89]" valueReference="1012" description="Convective heat flux into the wall at heating station body_x09_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[90]" valueReference="1013" description="Convective heat flux into the wall at heating station body_x10_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[91]" valueReference="1014" description="Convective heat flux into the wall at heating station body_x10_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[92]" valueReference="1015" description="Convective heat flux into the wall at heating station body_x10_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[93]" valueReference="1016" description="Convective heat flux into the wall at heating station body_x10_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[94]" valueReference="1017" description="Convective heat flux into the wall at heating station body_x10_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[95]" valueReference="1018" description="Convective heat flux into the wall at heating station body_x10_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[96]" valueReference="1019" description="Convective heat flux into the wall at heating station body_x10_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[97]" valueReference="1020" description="Convective heat flux into the wall at heating station body_x10_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[98]" valueReference="1021" description="Convective heat flux into the wall at heating station body_x11_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[99]" valueReference="1022" description="Convective heat flux into the wall at heating station body_x11_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[100]" valueReference="1023" description="Convective heat flux into the wall at heating station body_x11_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[101]" valueReference="1024" description="Convective heat flux into the wall at heating station body_x11_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[102]" valueReference="1025" description="Convective heat flux into the wall at heating station body_x11_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[103]" valueReference="1026" description="Convective heat flux into the wall at heating station body_x11_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[104]" valueReference="1027" description="Convective heat flux into the wall at heating station body_x11_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[105]" valueReference="1028" description="Convective heat flux into the wall at heating station body_x11_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[106]" valueReference="1029" description="Convective heat flux into the wall at heating station body_x12_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[107]" valueReference="1030" description="Convective heat flux into the wall at heating station body_x12_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[108]" valueReference="1031" description="Convective heat flux into the wall at heating station body_x12_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[109]" valueReference="1032" description="Convective heat flux into the wall at heating station body_x12_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[110]" valueReference="1033" description="Convective heat flux into the wall at heating station body_x12_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[111]" valueReference="1034" description="Convective heat flux into the wall at heating station body_x12_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[112]" valueReference="1035" description="Convective heat flux into the wall at heating station body_x12_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[113]" valueReference="1036" description="Convective heat flux into the wall at heating station body_x12_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[114]" valueReference="1037" description="Convective heat flux into the wall at heating station body_x13_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[115]" valueReference="1038" description="Convective heat flux into the wall at heating station body_x13_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[116]" valueReference="1039" description="Convective heat flux into the wall at heating station body_x13_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[117]" valueReference="1040" description="Convective heat flux into the wall at heating station body_x13_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[118]" valueReference="1041" description="Convective heat flux into the wall at heating station body_x13_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[119]" valueReference="1042" description="Convective heat flux into the wall at heating station body_x13_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[120]" valueReference="1043" description="Convective heat flux into the wall at heating station body_x13_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[121]" valueReference="1044" description="Convective heat flux into the wall at heating station body_x13_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[122]" valueReference="1045" description="Convective heat flux into the wall at heating station body_x14_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[123]" valueReference="1046" description="Convective heat flux into the wall at heating station body_x14_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[124]" valueReference="1047" description="Convective heat flux into the wall at heating station body_x14_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[125]" valueReference="1048" description="Convective heat flux into the wall at heating station body_x14_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[126]" valueReference="1049" description="Convective heat flux into the wall at heating station body_x14_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[127]" valueReference="1050" description="Convective heat flux into the wall at heating station body_x14_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[128]" valueReference="1051" description="Convective heat flux into the wall at heating station body_x14_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[129]" valueReference="1052" description="Convective heat flux into the wall at heating station body_x14_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[130]" valueReference="1053" description="Convective heat flux into the wall at heating station body_x15_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[131]" valueReference="1054" description="Convective heat flux into the wall at heating station body_x15_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[132]" valueReference="1055" description="Convective heat flux into the wall at heating station body_x15_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[133]" valueReference="1056" description="Convective heat flux into the wall at heating station body_x15_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[134]" valueReference="1057" description="Convective heat flux into the wall at heating station body_x15_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[135]" valueReference="1058" description="Convective heat flux into the wall at heating station body_x15_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[136]" valueReference="1059" description="Convective heat flux into the wall at heating station body_x15_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[137]" valueReference="1060" description="Convective heat flux into the wall at heating station body_x15_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[138]" valueReference="1061" description="Convective heat flux into the wall at heating station body_x16_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[139]" valueReference="1062" description="Convective heat flux into the wall at heating station body_x16_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[140]" valueReference="1063" description="Convective heat flux into the wall at heating station body_x16_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[141]" valueReference="1064" description="Convective heat flux into the wall at heating station body_x16_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[142]" valueReference="1065" description="Convective heat flux into the wall at heating station body_x16_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[143]" valueReference="1066" description="Convective heat flux into the wall at heating station body_x16_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[144]" valueReference="1067" description="Convective heat flux into the wall at heating station body_x16_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[145]" valueReference="1068" description="Convective heat flux into the wall at heating station body_x16_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[146]" valueReference="1069" description="Convective heat flux into the wall at heating station body_x17_p022 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[147]" valueReference="1070" description="Convective heat flux into the wall at heating station body_x17_p067 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[148]" valueReference="1071" description="Convective heat flux into the wall at heating station body_x17_p112 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[149]" valueReference="1072" description="Convective heat flux into the wall at heating station body_x17_p157 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[150]" valueReference="1073" description="Convective heat flux into the wall at heating station body_x17_p202 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[151]" valueReference="1074" description="Convective heat flux into the wall at heating station body_x17_p247 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[152]" valueReference="1075" description="Convective heat flux into the wall at heating station body_x17_p292 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[153]" valueReference="1076" description="Convective heat flux into the wall at heating station body_x17_p337 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[1]" valueReference="1077" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station stagnation (stagnation)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[2]" valueReference="1078" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[3]" valueReference="1079" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[4]" valueReference="1080" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[5]" valueReference="1081" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[6]" valueReference="1082" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[7]" valueReference="1083" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[8]" valueReference="1084" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[9]" valueReference="1085" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[10]" valueReference="1086" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[11]" valueReference="1087" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[12]" valueReference="1088" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[13]" valueReference="1089" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[14]" valueReference="1090" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[15]" valueReference="1091" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[16]" valueReference="1092" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[17]" valueReference="1093" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x00_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[18]" valueReference="1094" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[19]" valueReference="1095" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[20]" valueReference="1096" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[21]" valueReference="1097" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[22]" valueReference="1098" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[23]" valueReference="1099" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[24]" valueReference="1100" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[25]" valueReference="1101" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x01_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[26]" valueReference="1102" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[27]" valueReference="1103" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[28]" valueReference="1104" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[29]" valueReference="1105" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[30]" valueReference="1106" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[31]" valueReference="1107" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[32]" valueReference="1108" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[33]" valueReference="1109" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x02_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[34]" valueReference="1110" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[35]" valueReference="1111" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[36]" valueReference="1112" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[37]" valueReference="1113" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[38]" valueReference="1114" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[39]" valueReference="1115" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[40]" valueReference="1116" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[41]" valueReference="1117" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x03_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[42]" valueReference="1118" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[43]" valueReference="1119" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[44]" valueReference="1120" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[45]" valueReference="1121" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[46]" valueReference="1122" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[47]" valueReference="1123" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[48]" valueReference="1124" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[49]" valueReference="1125" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x04_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[50]" valueReference="1126" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[51]" valueReference="1127" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[52]" valueReference="1128" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[53]" valueReference="1129" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[54]" valueReference="1130" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[55]" valueReference="1131" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[56]" valueReference="1132" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[57]" valueReference="1133" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x05_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[58]" valueReference="1134" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[59]" valueReference="1135" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[60]" valueReference="1136" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[61]" valueReference="1137" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[62]" valueReference="1138" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[63]" valueReference="1139" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[64]" valueReference="1140" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[65]" valueReference="1141" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x06_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[66]" valueReference="1142" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[67]" valueReference="1143" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[68]" valueReference="1144" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[69]" valueReference="1145" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[70]" valueReference="1146" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[71]" valueReference="1147" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[72]" valueReference="1148" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[73]" valueReference="1149" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x07_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[74]" valueReference="1150" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[75]" valueReference="1151" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[76]" valueReference="1152" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[77]" valueReference="1153" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[78]" valueReference="1154" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[79]" valueReference="1155" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[80]" valueReference="1156" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[81]" valueReference="1157" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x08_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[82]" valueReference="1158" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[83]" valueReference="1159" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[84]" valueReference="1160" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[85]" valueReference="1161" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[86]" valueReference="1162" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[87]" valueReference="1163" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[88]" valueReference="1164" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[89]" valueReference="1165" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x09_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[90]" valueReference="1166" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[91]" valueReference="1167" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[92]" valueReference="1168" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[93]" valueReference="1169" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[94]" valueReference="1170" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[95]" valueReference="1171" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[96]" valueReference="1172" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[97]" valueReference="1173" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x10_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[98]" valueReference="1174" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[99]" valueReference="1175" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[100]" valueReference="1176" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[101]" valueReference="1177" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[102]" valueReference="1178" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[103]" valueReference="1179" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[104]" valueReference="1180" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[105]" valueReference="1181" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x11_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[106]" valueReference="1182" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[107]" valueReference="1183" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[108]" valueReference="1184" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[109]" valueReference="1185" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[110]" valueReference="1186" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[111]" valueReference="1187" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[112]" valueReference="1188" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[113]" valueReference="1189" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x12_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[114]" valueReference="1190" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[115]" valueReference="1191" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[116]" valueReference="1192" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[117]" valueReference="1193" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[118]" valueReference="1194" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[119]" valueReference="1195" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[120]" valueReference="1196" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[121]" valueReference="1197" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x13_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[122]" valueReference="1198" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[123]" valueReference="1199" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[124]" valueReference="1200" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[125]" valueReference="1201" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[126]" valueReference="1202" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[127]" valueReference="1203" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[128]" valueReference="1204" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[129]" valueReference="1205" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x14_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[130]" valueReference="1206" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[131]" valueReference="1207" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[132]" valueReference="1208" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[133]" valueReference="1209" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[134]" valueReference="1210" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[135]" valueReference="1211" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[136]" valueReference="1212" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[137]" valueReference="1213" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x15_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[138]" valueReference="1214" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[139]" valueReference="1215" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[140]" valueReference="1216" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[141]" valueReference="1217" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[142]" valueReference="1218" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[143]" valueReference="1219" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[144]" valueReference="1220" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[145]" valueReference="1221" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x16_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[146]" valueReference="1222" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p022 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[147]" valueReference="1223" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p067 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[148]" valueReference="1224" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p112 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[149]" valueReference="1225" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p157 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[150]" valueReference="1226" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p202 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[151]" valueReference="1227" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p247 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[152]" valueReference="1228" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p292 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[153]" valueReference="1229" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station body_x17_p337 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[1]" valueReference="1230" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station stagnation (stagnation)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[2]" valueReference="1231" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[3]" valueReference="1232" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[4]" valueReference="1233" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[5]" valueReference="1234" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[6]" valueReference="1235" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[7]" valueReference="1236" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[8]" valueReference="1237" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[9]" valueReference="1238" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[10]" valueReference="1239" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[11]" valueReference="1240" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[12]" valueReference="1241" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[13]" valueReference="1242" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[14]" valueReference="1243" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[15]" valueReference="1244" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[16]" valueReference="1245" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[17]" valueReference="1246" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x00_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[18]" valueReference="1247" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[19]" valueReference="1248" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[20]" valueReference="1249" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[21]" valueReference="1250" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[22]" valueReference="1251" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[23]" valueReference="1252" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[24]" valueReference="1253" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[25]" valueReference="1254" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x01_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[26]" valueReference="1255" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[27]" valueReference="1256" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[28]" valueReference="1257" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[29]" valueReference="1258" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[30]" valueReference="1259" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[31]" valueReference="1260" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[32]" valueReference="1261" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[33]" valueReference="1262" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x02_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[34]" valueReference="1263" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[35]" valueReference="1264" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[36]" valueReference="1265" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[37]" valueReference="1266" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[38]" valueReference="1267" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[39]" valueReference="1268" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[40]" valueReference="1269" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[41]" valueReference="1270" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x03_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[42]" valueReference="1271" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[43]" valueReference="1272" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[44]" valueReference="1273" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[45]" valueReference="1274" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[46]" valueReference="1275" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[47]" valueReference="1276" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[48]" valueReference="1277" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[49]" valueReference="1278" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x04_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[50]" valueReference="1279" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[51]" valueReference="1280" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[52]" valueReference="1281" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[53]" valueReference="1282" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[54]" valueReference="1283" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[55]" valueReference="1284" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[56]" valueReference="1285" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[57]" valueReference="1286" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x05_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[58]" valueReference="1287" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[59]" valueReference="1288" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[60]" valueReference="1289" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[61]" valueReference="1290" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[62]" valueReference="1291" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[63]" valueReference="1292" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[64]" valueReference="1293" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[65]" valueReference="1294" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x06_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[66]" valueReference="1295" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[67]" valueReference="1296" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[68]" valueReference="1297" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[69]" valueReference="1298" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[70]" valueReference="1299" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[71]" valueReference="1300" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[72]" valueReference="1301" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[73]" valueReference="1302" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x07_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[74]" valueReference="1303" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[75]" valueReference="1304" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[76]" valueReference="1305" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[77]" valueReference="1306" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[78]" valueReference="1307" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[79]" valueReference="1308" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[80]" valueReference="1309" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[81]" valueReference="1310" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x08_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[82]" valueReference="1311" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[83]" valueReference="1312" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[84]" valueReference="1313" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[85]" valueReference="1314" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[86]" valueReference="1315" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[87]" valueReference="1316" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[88]" valueReference="1317" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[89]" valueReference="1318" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x09_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[90]" valueReference="1319" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[91]" valueReference="1320" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[92]" valueReference="1321" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[93]" valueReference="1322" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[94]" valueReference="1323" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[95]" valueReference="1324" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[96]" valueReference="1325" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[97]" valueReference="1326" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x10_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[98]" valueReference="1327" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[99]" valueReference="1328" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[100]" valueReference="1329" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[101]" valueReference="1330" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[102]" valueReference="1331" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[103]" valueReference="1332" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[104]" valueReference="1333" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[105]" valueReference="1334" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x11_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[106]" valueReference="1335" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[107]" valueReference="1336" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[108]" valueReference="1337" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[109]" valueReference="1338" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[110]" valueReference="1339" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[111]" valueReference="1340" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[112]" valueReference="1341" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[113]" valueReference="1342" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x12_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[114]" valueReference="1343" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[115]" valueReference="1344" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[116]" valueReference="1345" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[117]" valueReference="1346" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[118]" valueReference="1347" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[119]" valueReference="1348" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[120]" valueReference="1349" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[121]" valueReference="1350" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x13_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[122]" valueReference="1351" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[123]" valueReference="1352" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[124]" valueReference="1353" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[125]" valueReference="1354" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[126]" valueReference="1355" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[127]" valueReference="1356" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[128]" valueReference="1357" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[129]" valueReference="1358" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x14_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[130]" valueReference="1359" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[131]" valueReference="1360" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[132]" valueReference="1361" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[133]" valueReference="1362" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[134]" valueReference="1363" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[135]" valueReference="1364" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[136]" valueReference="1365" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[137]" valueReference="1366" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x15_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[138]" valueReference="1367" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[139]" valueReference="1368" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[140]" valueReference="1369" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[141]" valueReference="1370" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[142]" valueReference="1371" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[143]" valueReference="1372" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[144]" valueReference="1373" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[145]" valueReference="1374" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x16_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[146]" valueReference="1375" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p022 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[147]" valueReference="1376" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p067 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[148]" valueReference="1377" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p112 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[149]" valueReference="1378" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p157 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[150]" valueReference="1379" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p202 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[151]" valueReference="1380" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p247 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[152]" valueReference="1381" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p292 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[153]" valueReference="1382" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station body_x17_p337 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_stag" valueReference="1383" description="Fay-Riddell stagnation-point convective heat flux at station stagnation (nose radius 0.005 m)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="772" dependencies="616 769 770 771" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="773" dependencies="5 158 311 464 617 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="774" dependencies="6 159 312 465 618 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="775" dependencies="7 160 313 466 619 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="776" dependencies="8 161 314 467 620 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="777" dependencies="9 162 315 468 621 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="778" dependencies="10 163 316 469 622 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="779" dependencies="11 164 317 470 623 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="780" dependencies="12 165 318 471 624 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="781" dependencies="13 166 319 472 625 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="782" dependencies="14 167 320 473 626 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="783" dependencies="15 168 321 474 627 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="784" dependencies="16 169 322 475 628 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="785" dependencies="17 170 323 476 629 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="786" dependencies="18 171 324 477 630 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="787" dependencies="19 172 325 478 631 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="788" dependencies="20 173 326 479 632 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="789" dependencies="21 174 327 480 633 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="790" dependencies="22 175 328 481 634 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="791" dependencies="23 176 329 482 635 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="792" dependencies="24 177 330 483 636 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="793" dependencies="25 178 331 484 637 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="794" dependencies="26 179 332 485 638 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="795" dependencies="27 180 333 486 639 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="796" dependencies="28 181 334 487 640 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="797" dependencies="29 182 335 488 641 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="798" dependencies="30 183 336 489 642 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="799" dependencies="31 184 337 490 643 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="800" dependencies="32 185 338 491 644 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="801" dependencies="33 186 339 492 645 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="802" dependencies="34 187 340 493 646 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="803" dependencies="35 188 341 494 647 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="804" dependencies="36 189 342 495 648 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="805" dependencies="37 190 343 496 649 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="806" dependencies="38 191 344 497 650 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="807" dependencies="39 192 345 498 651 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="808" dependencies="40 193 346 499 652 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="809" dependencies="41 194 347 500 653 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="810" dependencies="42 195 348 501 654 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="811" dependencies="43 196 349 502 655 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="812" dependencies="44 197 350 503 656 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="813" dependencies="45 198 351 504 657 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="814" dependencies="46 199 352 505 658 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="815" dependencies="47 200 353 506 659 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="816" dependencies="48 201 354 507 660 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="817" dependencies="49 202 355 508 661 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="818" dependencies="50 203 356 509 662 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="819" dependencies="51 204 357 510 663 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="820" dependencies="52 205 358 511 664 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="821" dependencies="53 206 359 512 665 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="822" dependencies="54 207 360 513 666 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="823" dependencies="55 208 361 514 667 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="824" dependencies="56 209 362 515 668 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="825" dependencies="57 210 363 516 669 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="826" dependencies="58 211 364 517 670 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="827" dependencies="59 212 365 518 671 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="828" dependencies="60 213 366 519 672 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="829" dependencies="61 214 367 520 673 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="830" dependencies="62 215 368 521 674 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="831" dependencies="63 216 369 522 675 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="832" dependencies="64 217 370 523 676 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="833" dependencies="65 218 371 524 677 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="834" dependencies="66 219 372 525 678 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="835" dependencies="67 220 373 526 679 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="836" dependencies="68 221 374 527 680 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="837" dependencies="69 222 375 528 681 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="838" dependencies="70 223 376 529 682 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="839" dependencies="71 224 377 530 683 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="840" dependencies="72 225 378 531 684 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="841" dependencies="73 226 379 532 685 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="842" dependencies="74 227 380 533 686 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="843" dependencies="75 228 381 534 687 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="844" dependencies="76 229 382 535 688 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="845" dependencies="77 230 383 536 689 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="846" dependencies="78 231 384 537 690 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="847" dependencies="79 232 385 538 691 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="848" dependencies="80 233 386 539 692 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="849" dependencies="81 234 387 540 693 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="850" dependencies="82 235 388 541 694 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="851" dependencies="83 236 389 542 695 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="852" dependencies="84 237 390 543 696 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="853" dependencies="85 238 391 544 697 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="854" dependencies="86 239 392 545 698 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="855" dependencies="87 240 393 546 699 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="856" dependencies="88 241 394 547 700 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="857" dependencies="89 242 395 548 701 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="858" dependencies="90 243 396 549 702 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="859" dependencies="91 244 397 550 703 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="860" dependencies="92 245 398 551 704 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="861" dependencies="93 246 399 552 705 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="862" dependencies="94 247 400 553 706 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="863" dependencies="95 248 401 554 707 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="864" dependencies="96 249 402 555 708 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="865" dependencies="97 250 403 556 709 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="866" dependencies="98 251 404 557 710 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="867" dependencies="99 252 405 558 711 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="868" dependencies="100 253 406 559 712 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="869" dependencies="101 254 407 560 713 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="870" dependencies="102 255 408 561 714 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="871" dependencies="103 256 409 562 715 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="872" dependencies="104 257 410 563 716 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="873" dependencies="105 258 411 564 717 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="874" dependencies="106 259 412 565 718 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="875" dependencies="107 260 413 566 719 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="876" dependencies="108 261 414 567 720 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="877" dependencies="109 262 415 568 721 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="878" dependencies="110 263 416 569 722 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="879" dependencies="111 264 417 570 723 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="880" dependencies="112 265 418 571 724 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="881" dependencies="113 266 419 572 725 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="882" dependencies="114 267 420 573 726 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="883" dependencies="115 268 421 574 727 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="884" dependencies="116 269 422 575 728 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="885" dependencies="117 270 423 576 729 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="886" dependencies="118 271 424 577 730 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="887" dependencies="119 272 425 578 731 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="888" dependencies="120 273 426 579 732 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="889" dependencies="121 274 427 580 733 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="890" dependencies="122 275 428 581 734 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="891" dependencies="123 276 429 582 735 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="892" dependencies="124 277 430 583 736 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="893" dependencies="125 278 431 584 737 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="894" dependencies="126 279 432 585 738 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="895" dependencies="127 280 433 586 739 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="896" dependencies="128 281 434 587 740 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="897" dependencies="129 282 435 588 741 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="898" dependencies="130 283 436 589 742 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="899" dependencies="131 284 437 590 743 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="900" dependencies="132 285 438 591 744 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="901" dependencies="133 286 439 592 745 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="902" dependencies="134 287 440 593 746 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="903" dependencies="135 288 441 594 747 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="904" dependencies="136 289 442 595 748 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="905" dependencies="137 290 443 596 749 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="906" dependencies="138 291 444 597 750 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="907" dependencies="139 292 445 598 751 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="908" dependencies="140 293 446 599 752 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="909" dependencies="141 294 447 600 753 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="910" dependencies="142 295 448 601 754 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="911" dependencies="143 296 449 602 755 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="912" dependencies="144 297 450 603 756 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="913" dependencies="145 298 451 604 757 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="914" dependencies="146 299 452 605 758 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="915" dependencies="147 300 453 606 759 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="916" dependencies="148 301 454 607 760 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="917" dependencies="149 302 455 608 761 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="918" dependencies="150 303 456 609 762 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="919" dependencies="151 304 457 610 763 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="920" dependencies="152 305 458 611 764 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="921" dependencies="153 306 459 612 765 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="922" dependencies="154 307 460 613 766 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="923" dependencies="155 308 461 614 767 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="924" dependencies="156 309 462 615 768 770" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="925" dependencies="616 769 770 771" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="926" dependencies="5 158 311 464 617" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="927" dependencies="6 159 312 465 618" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="928" dependencies="7 160 313 466 619" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="929" dependencies="8 161 314 467 620" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="930" dependencies="9 162 315 468 621" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="931" dependencies="10 163 316 469 622" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="932" dependencies="11 164 317 470 623" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="933" dependencies="12 165 318 471 624" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="934" dependencies="13 166 319 472 625" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="935" dependencies="14 167 320 473 626" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="936" dependencies="15 168 321 474 627" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="937" dependencies="16 169 322 475 628" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="938" dependencies="17 170 323 476 629" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="939" dependencies="18 171 324 477 630" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="940" dependencies="19 172 325 478 631" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="941" dependencies="20 173 326 479 632" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="942" dependencies="21 174 327 480 633" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="943" dependencies="22 175 328 481 634" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="944" dependencies="23 176 329 482 635" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="945" dependencies="24 177 330 483 636" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="946" dependencies="25 178 331 484 637" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="947" dependencies="26 179 332 485 638" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="948" dependencies="27 180 333 486 639" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="949" dependencies="28 181 334 487 640" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="950" dependencies="29 182 335 488 641" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="951" dependencies="30 183 336 489 642" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="952" dependencies="31 184 337 490 643" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="953" dependencies="32 185 338 491 644" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="954" dependencies="33 186 339 492 645" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="955" dependencies="34 187 340 493 646" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="956" dependencies="35 188 341 494 647" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="957" dependencies="36 189 342 495 648" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="958" dependencies="37 190 343 496 649" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="959" dependencies="38 191 344 497 650" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="960" dependencies="39 192 345 498 651" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="961" dependencies="40 193 346 499 652" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="962" dependencies="41 194 347 500 653" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="963" dependencies="42 195 348 501 654" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="964" dependencies="43 196 349 502 655" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="965" dependencies="44 197 350 503 656" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="966" dependencies="45 198 351 504 657" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="967" dependencies="46 199 352 505 658" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="968" dependencies="47 200 353 506 659" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="969" dependencies="48 201 354 507 660" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="970" dependencies="49 202 355 508 661" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="971" dependencies="50 203 356 509 662" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="972" dependencies="51 204 357 510 663" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="973" dependencies="52 205 358 511 664" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="974" dependencies="53 206 359 512 665" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="975" dependencies="54 207 360 513 666" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="976" dependencies="55 208 361 514 667" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="977" dependencies="56 209 362 515 668" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="978" dependencies="57 210 363 516 669" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="979" dependencies="58 211 364 517 670" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="980" dependencies="59 212 365 518 671" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="981" dependencies="60 213 366 519 672" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="982" dependencies="61 214 367 520 673" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="983" dependencies="62 215 368 521 674" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="984" dependencies="63 216 369 522 675" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="985" dependencies="64 217 370 523 676" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="986" dependencies="65 218 371 524 677" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="987" dependencies="66 219 372 525 678" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="988" dependencies="67 220 373 526 679" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="989" dependencies="68 221 374 527 680" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="990" dependencies="69 222 375 528 681" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="991" dependencies="70 223 376 529 682" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="992" dependencies="71 224 377 530 683" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="993" dependencies="72 225 378 531 684" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="994" dependencies="73 226 379 532 685" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="995" dependencies="74 227 380 533 686" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="996" dependencies="75 228 381 534 687" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="997" dependencies="76 229 382 535 688" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="998" dependencies="77 230 383 536 689" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="999" dependencies="78 231 384 537 690" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1000" dependencies="79 232 385 538 691" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1001" dependencies="80 233 386 539 692" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1002" dependencies="81 234 387 540 693" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1003" dependencies="82 235 388 541 694" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1004" dependencies="83 236 389 542 695" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1005" dependencies="84 237 390 543 696" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1006" dependencies="85 238 391 544 697" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1007" dependencies="86 239 392 545 698" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1008" dependencies="87 240 393 546 699" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1009" dependencies="88 241 394 547 700" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1010" dependencies="89 242 395 548 701" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1011" dependencies="90 243 396 549 702" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1012" dependencies="91 244 397 550 703" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1013" dependencies="92 245 398 551 704" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1014" dependencies="93 246 399 552 705" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1015" dependencies="94 247 400 553 706" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1016" dependencies="95 248 401 554 707" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1017" dependencies="96 249 402 555 708" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1018" dependencies="97 250 403 556 709" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1019" dependencies="98 251 404 557 710" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1020" dependencies="99 252 405 558 711" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1021" dependencies="100 253 406 559 712" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1022" dependencies="101 254 407 560 713" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1023" dependencies="102 255 408 561 714" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1024" dependencies="103 256 409 562 715" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1025" dependencies="104 257 410 563 716" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1026" dependencies="105 258 411 564 717" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1027" dependencies="106 259 412 565 718" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1028" dependencies="107 260 413 566 719" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1029" dependencies="108 261 414 567 720" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1030" dependencies="109 262 415 568 721" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1031" dependencies="110 263 416 569 722" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1032" dependencies="111 264 417 570 723" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1033" dependencies="112 265 418 571 724" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1034" dependencies="113 266 419 572 725" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1035" dependencies="114 267 420 573 726" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1036" dependencies="115 268 421 574 727" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1037" dependencies="116 269 422 575 728" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1038" dependencies="117 270 423 576 729" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1039" dependencies="118 271 424 577 730" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1040" dependencies="119 272 425 578 731" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1041" dependencies="120 273 426 579 732" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1042" dependencies="121 274 427 580 733" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1043" dependencies="122 275 428 581 734" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1044" dependencies="123 276 429 582 735" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1045" dependencies="124 277 430 583 736" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1046" dependencies="125 278 431 584 737" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1047" dependencies="126 279 432 585 738" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1048" dependencies="127 280 433 586 739" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1049" dependencies="128 281 434 587 740" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1050" dependencies="129 282 435 588 741" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1051" dependencies="130 283 436 589 742" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1052" dependencies="131 284 437 590 743" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1053" dependencies="132 285 438 591 744" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1054" dependencies="133 286 439 592 745" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1055" dependencies="134 287 440 593 746" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1056" dependencies="135 288 441 594 747" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1057" dependencies="136 289 442 595 748" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1058" dependencies="137 290 443 596 749" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1059" dependencies="138 291 444 597 750" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1060" dependencies="139 292 445 598 751" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1061" dependencies="140 293 446 599 752" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1062" dependencies="141 294 447 600 753" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1063" dependencies="142 295 448 601 754" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1064" dependencies="143 296 449 602 755" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1065" dependencies="144 297 450 603 756" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1066" dependencies="145 298 451 604 757" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1067" dependencies="146 299 452 605 758" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1068" dependencies="147 300 453 606 759" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1069" dependencies="148 301 454 607 760" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1070" dependencies="149 302 455 608 761" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1071" dependencies="150 303 456 609 762" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1072" dependencies="151 304 457 610 763" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1073" dependencies="152 305 458 611 764" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1074" dependencies="153 306 459 612 765" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1075" dependencies="154 307 460 613 766" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1076" dependencies="155 308 461 614 767" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1077" dependencies="156 309 462 615 768" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1078" dependencies="616 769 770 771" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="1079" dependencies="5 158 311 464 617" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1080" dependencies="6 159 312 465 618" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1081" dependencies="7 160 313 466 619" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1082" dependencies="8 161 314 467 620" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1083" dependencies="9 162 315 468 621" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1084" dependencies="10 163 316 469 622" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1085" dependencies="11 164 317 470 623" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1086" dependencies="12 165 318 471 624" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1087" dependencies="13 166 319 472 625" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1088" dependencies="14 167 320 473 626" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1089" dependencies="15 168 321 474 627" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1090" dependencies="16 169 322 475 628" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1091" dependencies="17 170 323 476 629" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1092" dependencies="18 171 324 477 630" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1093" dependencies="19 172 325 478 631" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1094" dependencies="20 173 326 479 632" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1095" dependencies="21 174 327 480 633" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1096" dependencies="22 175 328 481 634" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1097" dependencies="23 176 329 482 635" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1098" dependencies="24 177 330 483 636" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1099" dependencies="25 178 331 484 637" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1100" dependencies="26 179 332 485 638" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1101" dependencies="27 180 333 486 639" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1102" dependencies="28 181 334 487 640" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1103" dependencies="29 182 335 488 641" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1104" dependencies="30 183 336 489 642" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1105" dependencies="31 184 337 490 643" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1106" dependencies="32 185 338 491 644" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1107" dependencies="33 186 339 492 645" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1108" dependencies="34 187 340 493 646" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1109" dependencies="35 188 341 494 647" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1110" dependencies="36 189 342 495 648" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1111" dependencies="37 190 343 496 649" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1112" dependencies="38 191 344 497 650" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1113" dependencies="39 192 345 498 651" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1114" dependencies="40 193 346 499 652" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1115" dependencies="41 194 347 500 653" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1116" dependencies="42 195 348 501 654" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1117" dependencies="43 196 349 502 655" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1118" dependencies="44 197 350 503 656" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1119" dependencies="45 198 351 504 657" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1120" dependencies="46 199 352 505 658" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1121" dependencies="47 200 353 506 659" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1122" dependencies="48 201 354 507 660" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1123" dependencies="49 202 355 508 661" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1124" dependencies="50 203 356 509 662" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1125" dependencies="51 204 357 510 663" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1126" dependencies="52 205 358 511 664" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1127" dependencies="53 206 359 512 665" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1128" dependencies="54 207 360 513 666" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1129" dependencies="55 208 361 514 667" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1130" dependencies="56 209 362 515 668" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1131" dependencies="57 210 363 516 669" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1132" dependencies="58 211 364 517 670" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1133" dependencies="59 212 365 518 671" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1134" dependencies="60 213 366 519 672" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1135" dependencies="61 214 367 520 673" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1136" dependencies="62 215 368 521 674" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1137" dependencies="63 216 369 522 675" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1138" dependencies="64 217 370 523 676" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1139" dependencies="65 218 371 524 677" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1140" dependencies="66 219 372 525 678" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1141" dependencies="67 220 373 526 679" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1142" dependencies="68 221 374 527 680" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1143" dependencies="69 222 375 528 681" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1144" dependencies="70 223 376 529 682" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1145" dependencies="71 224 377 530 683" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1146" dependencies="72 225 378 531 684" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1147" dependencies="73 226 379 532 685" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1148" dependencies="74 227 380 533 686" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1149" dependencies="75 228 381 534 687" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1150" dependencies="76 229 382 535 688" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1151" dependencies="77 230 383 536 689" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1152" dependencies="78 231 384 537 690" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1153" dependencies="79 232 385 538 691" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1154" dependencies="80 233 386 539 692" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1155" dependencies="81 234 387 540 693" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1156" dependencies="82 235 388 541 694" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1157" dependencies="83 236 389 542 695" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1158" dependencies="84 237 390 543 696" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1159" dependencies="85 238 391 544 697" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1160" dependencies="86 239 392 545 698" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1161" dependencies="87 240 393 546 699" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1162" dependencies="88 241 394 547 700" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1163" dependencies="89 242 395 548 701" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1164" dependencies="90 243 396 549 702" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1165" dependencies="91 244 397 550 703" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1166" dependencies="92 245 398 551 704" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1167" dependencies="93 246 399 552 705" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1168" dependencies="94 247 400 553 706" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1169" dependencies="95 248 401 554 707" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1170" dependencies="96 249 402 555 708" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1171" dependencies="97 250 403 556 709" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1172" dependencies="98 251 404 557 710" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1173" dependencies="99 252 405 558 711" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1174" dependencies="100 253 406 559 712" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1175" dependencies="101 254 407 560 713" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1176" dependencies="102 255 408 561 714" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1177" dependencies="103 256 409 562 715" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1178" dependencies="104 257 410 563 716" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1179" dependencies="105 258 411 564 717" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1180" dependencies="106 259 412 565 718" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1181" dependencies="107 260 413 566 719" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1182" dependencies="108 261 414 567 720" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1183" dependencies="109 262 415 568 721" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1184" dependencies="110 263 416 569 722" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1185" dependencies="111 264 417 570 723" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1186" dependencies="112 265 418 571 724" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1187" dependencies="113 266 419 572 725" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1188" dependencies="114 267 420 573 726" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1189" dependencies="115 268 421 574 727" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1190" dependencies="116 269 422 575 728" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1191" dependencies="117 270 423 576 729" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1192" dependencies="118 271 424 577 730" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1193" dependencies="119 272 425 578 731" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1194" dependencies="120 273 426 579 732" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1195" dependencies="121 274 427 580 733" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1196" dependencies="122 275 428 581 734" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1197" dependencies="123 276 429 582 735" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1198" dependencies="124 277 430 583 736" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1199" dependencies="125 278 431 584 737" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1200" dependencies="126 279 432 585 738" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1201" dependencies="127 280 433 586 739" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1202" dependencies="128 281 434 587 740" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1203" dependencies="129 282 435 588 741" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1204" dependencies="130 283 436 589 742" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1205" dependencies="131 284 437 590 743" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1206" dependencies="132 285 438 591 744" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1207" dependencies="133 286 439 592 745" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1208" dependencies="134 287 440 593 746" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1209" dependencies="135 288 441 594 747" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1210" dependencies="136 289 442 595 748" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1211" dependencies="137 290 443 596 749" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1212" dependencies="138 291 444 597 750" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1213" dependencies="139 292 445 598 751" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1214" dependencies="140 293 446 599 752" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1215" dependencies="141 294 447 600 753" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1216" dependencies="142 295 448 601 754" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1217" dependencies="143 296 449 602 755" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1218" dependencies="144 297 450 603 756" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1219" dependencies="145 298 451 604 757" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1220" dependencies="146 299 452 605 758" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1221" dependencies="147 300 453 606 759" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1222" dependencies="148 301 454 607 760" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1223" dependencies="149 302 455 608 761" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1224" dependencies="150 303 456 609 762" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1225" dependencies="151 304 457 610 763" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1226" dependencies="152 305 458 611 764" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1227" dependencies="153 306 459 612 765" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1228" dependencies="154 307 460 613 766" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1229" dependencies="155 308 461 614 767" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1230" dependencies="156 309 462 615 768" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1231" dependencies=""/>
      <Unknown index="1232" dependencies="5 158 311 464 617" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1233" dependencies="6 159 312 465 618" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1234" dependencies="7 160 313 466 619" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1235" dependencies="8 161 314 467 620" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1236" dependencies="9 162 315 468 621" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1237" dependencies="10 163 316 469 622" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1238" dependencies="11 164 317 470 623" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1239" dependencies="12 165 318 471 624" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1240" dependencies="13 166 319 472 625" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1241" dependencies="14 167 320 473 626" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1242" dependencies="15 168 321 474 627" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1243" dependencies="16 169 322 475 628" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1244" dependencies="17 170 323 476 629" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1245" dependencies="18 171 324 477 630" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1246" dependencies="19 172 325 478 631" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1247" dependencies="20 173 326 479 632" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1248" dependencies="21 174 327 480 633" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1249" dependencies="22 175 328 481 634" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1250" dependencies="23 176 329 482 635" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1251" dependencies="24 177 330 483 636" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1252" dependencies="25 178 331 484 637" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1253" dependencies="26 179 332 485 638" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1254" dependencies="27 180 333 486 639" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1255" dependencies="28 181 334 487 640" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1256" dependencies="29 182 335 488 641" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1257" dependencies="30 183 336 489 642" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1258" dependencies="31 184 337 490 643" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1259" dependencies="32 185 338 491 644" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1260" dependencies="33 186 339 492 645" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1261" dependencies="34 187 340 493 646" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1262" dependencies="35 188 341 494 647" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1263" dependencies="36 189 342 495 648" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1264" dependencies="37 190 343 496 649" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1265" dependencies="38 191 344 497 650" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1266" dependencies="39 192 345 498 651" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1267" dependencies="40 193 346 499 652" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1268" dependencies="41 194 347 500 653" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1269" dependencies="42 195 348 501 654" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1270" dependencies="43 196 349 502 655" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1271" dependencies="44 197 350 503 656" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1272" dependencies="45 198 351 504 657" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1273" dependencies="46 199 352 505 658" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1274" dependencies="47 200 353 506 659" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1275" dependencies="48 201 354 507 660" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1276" dependencies="49 202 355 508 661" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1277" dependencies="50 203 356 509 662" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1278" dependencies="51 204 357 510 663" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1279" dependencies="52 205 358 511 664" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1280" dependencies="53 206 359 512 665" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1281" dependencies="54 207 360 513 666" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1282" dependencies="55 208 361 514 667" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1283" dependencies="56 209 362 515 668" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1284" dependencies="57 210 363 516 669" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1285" dependencies="58 211 364 517 670" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1286" dependencies="59 212 365 518 671" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1287" dependencies="60 213 366 519 672" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1288" dependencies="61 214 367 520 673" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1289" dependencies="62 215 368 521 674" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1290" dependencies="63 216 369 522 675" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1291" dependencies="64 217 370 523 676" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1292" dependencies="65 218 371 524 677" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1293" dependencies="66 219 372 525 678" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1294" dependencies="67 220 373 526 679" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1295" dependencies="68 221 374 527 680" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1296" dependencies="69 222 375 528 681" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1297" dependencies="70 223 376 529 682" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1298" dependencies="71 224 377 530 683" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1299" dependencies="72 225 378 531 684" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1300" dependencies="73 226 379 532 685" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1301" dependencies="74 227 380 533 686" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1302" dependencies="75 228 381 534 687" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1303" dependencies="76 229 382 535 688" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1304" dependencies="77 230 383 536 689" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1305" dependencies="78 231 384 537 690" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1306" dependencies="79 232 385 538 691" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1307" dependencies="80 233 386 539 692" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1308" dependencies="81 234 387 540 693" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1309" dependencies="82 235 388 541 694" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1310" dependencies="83 236 389 542 695" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1311" dependencies="84 237 390 543 696" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1312" dependencies="85 238 391 544 697" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1313" dependencies="86 239 392 545 698" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1314" dependencies="87 240 393 546 699" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1315" dependencies="88 241 394 547 700" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1316" dependencies="89 242 395 548 701" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1317" dependencies="90 243 396 549 702" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1318" dependencies="91 244 397 550 703" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1319" dependencies="92 245 398 551 704" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1320" dependencies="93 246 399 552 705" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1321" dependencies="94 247 400 553 706" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1322" dependencies="95 248 401 554 707" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1323" dependencies="96 249 402 555 708" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1324" dependencies="97 250 403 556 709" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1325" dependencies="98 251 404 557 710" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1326" dependencies="99 252 405 558 711" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1327" dependencies="100 253 406 559 712" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1328" dependencies="101 254 407 560 713" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1329" dependencies="102 255 408 561 714" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1330" dependencies="103 256 409 562 715" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1331" dependencies="104 257 410 563 716" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1332" dependencies="105 258 411 564 717" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1333" dependencies="106 259 412 565 718" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1334" dependencies="107 260 413 566 719" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1335" dependencies="108 261 414 567 720" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1336" dependencies="109 262 415 568 721" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1337" dependencies="110 263 416 569 722" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1338" dependencies="111 264 417 570 723" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1339" dependencies="112 265 418 571 724" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1340" dependencies="113 266 419 572 725" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1341" dependencies="114 267 420 573 726" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1342" dependencies="115 268 421 574 727" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1343" dependencies="116 269 422 575 728" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1344" dependencies="117 270 423 576 729" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1345" dependencies="118 271 424 577 730" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1346" dependencies="119 272 425 578 731" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1347" dependencies="120 273 426 579 732" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1348" dependencies="121 274 427 580 733" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1349" dependencies="122 275 428 581 734" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1350" dependencies="123 276 429 582 735" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1351" dependencies="124 277 430 583 736" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1352" dependencies="125 278 431 584 737" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1353" dependencies="126 279 432 585 738" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1354" dependencies="127 280 433 586 739" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1355" dependencies="128 281 434 587 740" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1356" dependencies="129 282 435 588 741" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1357" dependencies="130 283 436 589 742" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1358" dependencies="131 284 437 590 743" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1359" dependencies="132 285 438 591 744" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1360" dependencies="133 286 439 592 745" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1361" dependencies="134 287 440 593 746" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1362" dependencies="135 288 441 594 747" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1363" dependencies="136 289 442 595 748" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1364" dependencies="137 290 443 596 749" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1365" dependencies="138 291 444 597 750" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1366" dependencies="139 292 445 598 751" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1367" dependencies="140 293 446 599 752" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1368" dependencies="141 294 447 600 753" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1369" dependencies="142 295 448 601 754" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1370" dependencies="143 296 449 602 755" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1371" dependencies="144 297 450 603 756" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1372" dependencies="145 298 451 604 757" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1373" dependencies="146 299 452 605 758" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1374" dependencies="147 300 453 606 759" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1375" dependencies="148 301 454 607 760" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1376" dependencies="149 302 455 608 761" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1377" dependencies="150 303 456 609 762" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1378" dependencies="151 304 457 610 763" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1379" dependencies="152 305 458 611 764" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1380" dependencies="153 306 459 612 765" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1381" dependencies="154 307 460 613 766" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1382" dependencies="155 308 461 614 767" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1383" dependencies="156 309 462 615 768" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1384" dependencies="616 769 770 771" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
