<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HeatCruiserBody" guid="{8a130a53-2b35-6fc4-aa84-29b73a86d6cc}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+badeeb48f3de" description="Aerodynamic heating at the heating stations of the AFRL cruiser fuselage (forebody, aftbody, engine outer surface) in its three elastic modes: Eckert reference temperature (laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, wall radiation (Klock 2017, section 2.5); station edge conditions and wall temperatures in, heat fluxes out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HeatCruiserBody" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+badeeb48f3de" codeHash="badeeb48f3dee4d6b5b89db9253db1b15321b422a93d72f1d683fd12b993f643" bundle="hsvlib_badeeb48f3de" pythonfmu="0.7.0" dataRecipe="46d81d8ed68bdeeff08a7d8eade605a8ff6136cf4e4970997e7d181d1a484c33"/>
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
    <ScalarVariable name="p_e[1]" valueReference="3" description="Edge pressure (the aero FMU's p_e) at heating station nose_le_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="4" description="Edge pressure (the aero FMU's p_e) at heating station nose_le_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="5" description="Edge pressure (the aero FMU's p_e) at heating station nose_le_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="6" description="Edge pressure (the aero FMU's p_e) at heating station nose_le_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="7" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x0_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="8" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x0_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="9" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x0_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="10" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x0_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="11" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x1_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="12" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x1_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="13" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x1_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="14" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x1_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="15" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x2_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="16" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x2_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="17" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x2_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="18" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x2_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="19" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x3_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="20" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x3_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="21" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x3_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="22" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x3_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="23" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x4_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[22]" valueReference="24" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x4_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[23]" valueReference="25" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x4_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[24]" valueReference="26" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x4_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[25]" valueReference="27" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x5_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[26]" valueReference="28" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x5_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[27]" valueReference="29" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x5_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[28]" valueReference="30" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x5_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[29]" valueReference="31" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x6_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[30]" valueReference="32" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x6_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[31]" valueReference="33" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x6_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[32]" valueReference="34" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x6_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[33]" valueReference="35" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x7_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[34]" valueReference="36" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x7_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[35]" valueReference="37" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x7_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[36]" valueReference="38" description="Edge pressure (the aero FMU's p_e) at heating station fore_up_x7_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[37]" valueReference="39" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x0_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[38]" valueReference="40" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x0_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[39]" valueReference="41" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x0_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[40]" valueReference="42" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x0_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[41]" valueReference="43" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x1_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[42]" valueReference="44" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x1_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[43]" valueReference="45" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x1_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[44]" valueReference="46" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x1_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[45]" valueReference="47" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x2_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[46]" valueReference="48" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x2_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[47]" valueReference="49" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x2_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[48]" valueReference="50" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x2_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[49]" valueReference="51" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x3_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[50]" valueReference="52" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x3_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[51]" valueReference="53" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x3_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[52]" valueReference="54" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x3_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[53]" valueReference="55" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x4_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[54]" valueReference="56" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x4_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[55]" valueReference="57" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x4_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[56]" valueReference="58" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x4_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[57]" valueReference="59" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x5_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[58]" valueReference="60" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x5_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[59]" valueReference="61" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x5_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[60]" valueReference="62" description="Edge pressure (the aero FMU's p_e) at heating station fore_lo_x5_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[61]" valueReference="63" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x0_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[62]" valueReference="64" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x0_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[63]" valueReference="65" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x0_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[64]" valueReference="66" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x0_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[65]" valueReference="67" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x1_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[66]" valueReference="68" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x1_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[67]" valueReference="69" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x1_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[68]" valueReference="70" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x1_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[69]" valueReference="71" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x2_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[70]" valueReference="72" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x2_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[71]" valueReference="73" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x2_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[72]" valueReference="74" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x2_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[73]" valueReference="75" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x3_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[74]" valueReference="76" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x3_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[75]" valueReference="77" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x3_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[76]" valueReference="78" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x3_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[77]" valueReference="79" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x4_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[78]" valueReference="80" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x4_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[79]" valueReference="81" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x4_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[80]" valueReference="82" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x4_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[81]" valueReference="83" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x5_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[82]" valueReference="84" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x5_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[83]" valueReference="85" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x5_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[84]" valueReference="86" description="Edge pressure (the aero FMU's p_e) at heating station aft_up_x5_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[85]" valueReference="87" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x0_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[86]" valueReference="88" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x0_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[87]" valueReference="89" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x0_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[88]" valueReference="90" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x0_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[89]" valueReference="91" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x1_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[90]" valueReference="92" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x1_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[91]" valueReference="93" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x1_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[92]" valueReference="94" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x1_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[93]" valueReference="95" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x2_e0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[94]" valueReference="96" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x2_e1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[95]" valueReference="97" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x2_e2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[96]" valueReference="98" description="Edge pressure (the aero FMU's p_e) at heating station cowl_x2_e3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[97]" valueReference="99" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[98]" valueReference="100" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[99]" valueReference="101" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[100]" valueReference="102" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[101]" valueReference="103" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x4" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[102]" valueReference="104" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x5" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[103]" valueReference="105" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x6" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[104]" valueReference="106" description="Edge pressure (the aero FMU's p_e) at heating station side_r_x7" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[105]" valueReference="107" description="Edge pressure (the aero FMU's p_e) at heating station engine_side_r_x0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[106]" valueReference="108" description="Edge pressure (the aero FMU's p_e) at heating station engine_side_r_x1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[107]" valueReference="109" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[108]" valueReference="110" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[109]" valueReference="111" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[110]" valueReference="112" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[111]" valueReference="113" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x4" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[112]" valueReference="114" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x5" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[113]" valueReference="115" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x6" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[114]" valueReference="116" description="Edge pressure (the aero FMU's p_e) at heating station side_l_x7" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[115]" valueReference="117" description="Edge pressure (the aero FMU's p_e) at heating station engine_side_l_x0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[116]" valueReference="118" description="Edge pressure (the aero FMU's p_e) at heating station engine_side_l_x1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="119" description="Edge temperature (the aero FMU's T_e) at heating station nose_le_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="120" description="Edge temperature (the aero FMU's T_e) at heating station nose_le_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="121" description="Edge temperature (the aero FMU's T_e) at heating station nose_le_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="122" description="Edge temperature (the aero FMU's T_e) at heating station nose_le_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="123" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x0_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="124" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x0_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="125" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x0_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="126" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x0_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="127" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x1_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="128" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x1_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="129" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x1_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="130" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x1_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="131" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x2_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="132" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x2_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="133" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x2_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="134" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x2_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="135" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x3_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="136" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x3_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="137" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x3_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="138" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x3_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="139" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x4_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[22]" valueReference="140" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x4_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[23]" valueReference="141" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x4_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[24]" valueReference="142" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x4_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[25]" valueReference="143" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x5_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[26]" valueReference="144" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x5_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[27]" valueReference="145" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x5_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[28]" valueReference="146" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x5_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[29]" valueReference="147" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x6_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[30]" valueReference="148" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x6_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[31]" valueReference="149" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x6_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[32]" valueReference="150" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x6_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[33]" valueReference="151" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x7_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[34]" valueReference="152" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x7_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[35]" valueReference="153" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x7_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[36]" valueReference="154" description="Edge temperature (the aero FMU's T_e) at heating station fore_up_x7_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[37]" valueReference="155" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x0_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[38]" valueReference="156" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x0_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[39]" valueReference="157" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x0_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[40]" valueReference="158" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x0_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[41]" valueReference="159" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x1_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[42]" valueReference="160" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x1_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[43]" valueReference="161" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x1_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[44]" valueReference="162" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x1_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[45]" valueReference="163" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x2_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[46]" valueReference="164" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x2_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[47]" valueReference="165" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x2_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[48]" valueReference="166" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x2_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[49]" valueReference="167" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x3_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[50]" valueReference="168" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x3_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[51]" valueReference="169" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x3_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[52]" valueReference="170" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x3_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[53]" valueReference="171" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x4_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[54]" valueReference="172" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x4_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[55]" valueReference="173" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x4_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[56]" valueReference="174" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x4_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[57]" valueReference="175" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x5_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[58]" valueReference="176" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x5_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[59]" valueReference="177" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x5_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[60]" valueReference="178" description="Edge temperature (the aero FMU's T_e) at heating station fore_lo_x5_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[61]" valueReference="179" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x0_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[62]" valueReference="180" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x0_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[63]" valueReference="181" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x0_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[64]" valueReference="182" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x0_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[65]" valueReference="183" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x1_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[66]" valueReference="184" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x1_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[67]" valueReference="185" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x1_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[68]" valueReference="186" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x1_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[69]" valueReference="187" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x2_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[70]" valueReference="188" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x2_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[71]" valueReference="189" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x2_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[72]" valueReference="190" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x2_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[73]" valueReference="191" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x3_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[74]" valueReference="192" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x3_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[75]" valueReference="193" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x3_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[76]" valueReference="194" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x3_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[77]" valueReference="195" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x4_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[78]" valueReference="196" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x4_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[79]" valueReference="197" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x4_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[80]" valueReference="198" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x4_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[81]" valueReference="199" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x5_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[82]" valueReference="200" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x5_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[83]" valueReference="201" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x5_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[84]" valueReference="202" description="Edge temperature (the aero FMU's T_e) at heating station aft_up_x5_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[85]" valueReference="203" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x0_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[86]" valueReference="204" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x0_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[87]" valueReference="205" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x0_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[88]" valueReference="206" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x0_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[89]" valueReference="207" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x1_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[90]" valueReference="208" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x1_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[91]" valueReference="209" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x1_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[92]" valueReference="210" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x1_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[93]" valueReference="211" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x2_e0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[94]" valueReference="212" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x2_e1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[95]" valueReference="213" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x2_e2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[96]" valueReference="214" description="Edge temperature (the aero FMU's T_e) at heating station cowl_x2_e3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[97]" valueReference="215" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[98]" valueReference="216" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[99]" valueReference="217" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[100]" valueReference="218" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[101]" valueReference="219" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x4" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[102]" valueReference="220" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x5" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[103]" valueReference="221" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x6" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[104]" valueReference="222" description="Edge temperature (the aero FMU's T_e) at heating station side_r_x7" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[105]" valueReference="223" description="Edge temperature (the aero FMU's T_e) at heating station engine_side_r_x0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[106]" valueReference="224" description="Edge temperature (the aero FMU's T_e) at heating station engine_side_r_x1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[107]" valueReference="225" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[108]" valueReference="226" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[109]" valueReference="227" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[110]" valueReference="228" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[111]" valueReference="229" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x4" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[112]" valueReference="230" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x5" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[113]" valueReference="231" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x6" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[114]" valueReference="232" description="Edge temperature (the aero FMU's T_e) at heating station side_l_x7" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[115]" valueReference="233" description="Edge temperature (the aero FMU's T_e) at heating station engine_side_l_x0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[116]" valueReference="234" description="Edge temperature (the aero FMU's T_e) at heating station engine_side_l_x1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="235" description="Edge Mach number (the aero FMU's M_e) at heating station nose_le_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="236" description="Edge Mach number (the aero FMU's M_e) at heating station nose_le_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="237" description="Edge Mach number (the aero FMU's M_e) at heating station nose_le_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="238" description="Edge Mach number (the aero FMU's M_e) at heating station nose_le_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="239" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x0_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="240" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x0_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="241" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x0_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="242" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x0_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="243" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x1_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="244" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x1_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="245" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x1_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="246" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x1_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="247" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x2_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="248" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x2_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="249" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x2_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="250" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x2_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="251" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x3_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="252" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x3_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="253" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x3_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="254" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x3_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="255" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x4_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[22]" valueReference="256" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x4_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[23]" valueReference="257" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x4_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[24]" valueReference="258" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x4_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[25]" valueReference="259" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x5_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[26]" valueReference="260" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x5_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[27]" valueReference="261" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x5_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[28]" valueReference="262" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x5_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[29]" valueReference="263" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x6_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[30]" valueReference="264" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x6_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[31]" valueReference="265" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x6_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[32]" valueReference="266" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x6_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[33]" valueReference="267" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x7_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[34]" valueReference="268" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x7_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[35]" valueReference="269" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x7_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[36]" valueReference="270" description="Edge Mach number (the aero FMU's M_e) at heating station fore_up_x7_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[37]" valueReference="271" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x0_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[38]" valueReference="272" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x0_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[39]" valueReference="273" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x0_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[40]" valueReference="274" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x0_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[41]" valueReference="275" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x1_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[42]" valueReference="276" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x1_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[43]" valueReference="277" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x1_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[44]" valueReference="278" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x1_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[45]" valueReference="279" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x2_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[46]" valueReference="280" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x2_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[47]" valueReference="281" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x2_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[48]" valueReference="282" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x2_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[49]" valueReference="283" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x3_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[50]" valueReference="284" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x3_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[51]" valueReference="285" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x3_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[52]" valueReference="286" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x3_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[53]" valueReference="287" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x4_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[54]" valueReference="288" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x4_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[55]" valueReference="289" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x4_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[56]" valueReference="290" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x4_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[57]" valueReference="291" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x5_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[58]" valueReference="292" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x5_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[59]" valueReference="293" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x5_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[60]" valueReference="294" description="Edge Mach number (the aero FMU's M_e) at heating station fore_lo_x5_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[61]" valueReference="295" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x0_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[62]" valueReference="296" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x0_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[63]" valueReference="297" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x0_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[64]" valueReference="298" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x0_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[65]" valueReference="299" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x1_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[66]" valueReference="300" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x1_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[67]" valueReference="301" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x1_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[68]" valueReference="302" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x1_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[69]" valueReference="303" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x2_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[70]" valueReference="304" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x2_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[71]" valueReference="305" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x2_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[72]" valueReference="306" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x2_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[73]" valueReference="307" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x3_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[74]" valueReference="308" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x3_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[75]" valueReference="309" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x3_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[76]" valueReference="310" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x3_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[77]" valueReference="311" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x4_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[78]" valueReference="312" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x4_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[79]" valueReference="313" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x4_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[80]" valueReference="314" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x4_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[81]" valueReference="315" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x5_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[82]" valueReference="316" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x5_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[83]" valueReference="317" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x5_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[84]" valueReference="318" description="Edge Mach number (the aero FMU's M_e) at heating station aft_up_x5_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[85]" valueReference="319" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x0_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[86]" valueReference="320" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x0_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[87]" valueReference="321" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x0_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[88]" valueReference="322" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x0_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[89]" valueReference="323" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x1_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[90]" valueReference="324" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x1_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[91]" valueReference="325" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x1_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[92]" valueReference="326" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x1_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[93]" valueReference="327" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x2_e0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[94]" valueReference="328" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x2_e1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[95]" valueReference="329" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x2_e2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[96]" valueReference="330" description="Edge Mach number (the aero FMU's M_e) at heating station cowl_x2_e3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[97]" valueReference="331" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[98]" valueReference="332" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[99]" valueReference="333" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[100]" valueReference="334" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[101]" valueReference="335" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x4" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[102]" valueReference="336" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x5" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[103]" valueReference="337" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x6" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[104]" valueReference="338" description="Edge Mach number (the aero FMU's M_e) at heating station side_r_x7" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[105]" valueReference="339" description="Edge Mach number (the aero FMU's M_e) at heating station engine_side_r_x0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[106]" valueReference="340" description="Edge Mach number (the aero FMU's M_e) at heating station engine_side_r_x1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[107]" valueReference="341" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[108]" valueReference="342" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[109]" valueReference="343" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[110]" valueReference="344" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[111]" valueReference="345" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x4" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[112]" valueReference="346" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x5" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[113]" valueReference="347" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x6" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[114]" valueReference="348" description="Edge Mach number (the aero FMU's M_e) at heating station side_l_x7" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[115]" valueReference="349" description="Edge Mach number (the aero FMU's M_e) at heating station engine_side_l_x0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[116]" valueReference="350" description="Edge Mach number (the aero FMU's M_e) at heating station engine_side_l_x1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="351" description="Edge velocity (the aero FMU's V_e) at heating station nose_le_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="352" description="Edge velocity (the aero FMU's V_e) at heating station nose_le_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="353" description="Edge velocity (the aero FMU's V_e) at heating station nose_le_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="354" description="Edge velocity (the aero FMU's V_e) at heating station nose_le_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="355" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x0_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="356" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x0_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="357" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x0_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="358" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x0_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="359" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x1_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="360" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x1_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="361" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x1_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="362" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x1_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="363" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x2_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="364" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x2_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="365" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x2_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="366" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x2_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="367" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x3_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="368" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x3_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="369" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x3_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="370" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x3_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="371" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x4_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[22]" valueReference="372" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x4_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[23]" valueReference="373" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x4_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[24]" valueReference="374" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x4_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[25]" valueReference="375" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x5_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[26]" valueReference="376" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x5_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[27]" valueReference="377" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x5_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[28]" valueReference="378" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x5_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[29]" valueReference="379" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x6_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[30]" valueReference="380" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x6_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[31]" valueReference="381" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x6_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[32]" valueReference="382" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x6_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[33]" valueReference="383" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x7_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[34]" valueReference="384" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x7_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[35]" valueReference="385" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x7_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[36]" valueReference="386" description="Edge velocity (the aero FMU's V_e) at heating station fore_up_x7_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[37]" valueReference="387" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x0_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[38]" valueReference="388" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x0_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[39]" valueReference="389" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x0_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[40]" valueReference="390" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x0_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[41]" valueReference="391" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x1_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[42]" valueReference="392" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x1_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[43]" valueReference="393" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x1_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[44]" valueReference="394" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x1_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[45]" valueReference="395" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x2_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[46]" valueReference="396" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x2_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[47]" valueReference="397" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x2_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[48]" valueReference="398" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x2_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[49]" valueReference="399" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x3_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[50]" valueReference="400" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x3_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[51]" valueReference="401" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x3_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[52]" valueReference="402" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x3_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[53]" valueReference="403" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x4_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[54]" valueReference="404" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x4_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[55]" valueReference="405" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x4_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[56]" valueReference="406" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x4_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[57]" valueReference="407" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x5_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[58]" valueReference="408" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x5_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[59]" valueReference="409" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x5_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[60]" valueReference="410" description="Edge velocity (the aero FMU's V_e) at heating station fore_lo_x5_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[61]" valueReference="411" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x0_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[62]" valueReference="412" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x0_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[63]" valueReference="413" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x0_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[64]" valueReference="414" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x0_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[65]" valueReference="415" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x1_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[66]" valueReference="416" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x1_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[67]" valueReference="417" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x1_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[68]" valueReference="418" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x1_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[69]" valueReference="419" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x2_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[70]" valueReference="420" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x2_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[71]" valueReference="421" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x2_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[72]" valueReference="422" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x2_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[73]" valueReference="423" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x3_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[74]" valueReference="424" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x3_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[75]" valueReference="425" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x3_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[76]" valueReference="426" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x3_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[77]" valueReference="427" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x4_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[78]" valueReference="428" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x4_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[79]" valueReference="429" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x4_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[80]" valueReference="430" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x4_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[81]" valueReference="431" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x5_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[82]" valueReference="432" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x5_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[83]" valueReference="433" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x5_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[84]" valueReference="434" description="Edge velocity (the aero FMU's V_e) at heating station aft_up_x5_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[85]" valueReference="435" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x0_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[86]" valueReference="436" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x0_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[87]" valueReference="437" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x0_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[88]" valueReference="438" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x0_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[89]" valueReference="439" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x1_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[90]" valueReference="440" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x1_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[91]" valueReference="441" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x1_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[92]" valueReference="442" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x1_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[93]" valueReference="443" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x2_e0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[94]" valueReference="444" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x2_e1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[95]" valueReference="445" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x2_e2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[96]" valueReference="446" description="Edge velocity (the aero FMU's V_e) at heating station cowl_x2_e3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[97]" valueReference="447" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[98]" valueReference="448" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[99]" valueReference="449" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[100]" valueReference="450" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[101]" valueReference="451" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x4" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[102]" valueReference="452" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x5" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[103]" valueReference="453" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x6" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[104]" valueReference="454" description="Edge velocity (the aero FMU's V_e) at heating station side_r_x7" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[105]" valueReference="455" description="Edge velocity (the aero FMU's V_e) at heating station engine_side_r_x0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[106]" valueReference="456" description="Edge velocity (the aero FMU's V_e) at heating station engine_side_r_x1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[107]" valueReference="457" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[108]" valueReference="458" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[109]" valueReference="459" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[110]" valueReference="460" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[111]" valueReference="461" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x4" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[112]" valueReference="462" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x5" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[113]" valueReference="463" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x6" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[114]" valueReference="464" description="Edge velocity (the aero FMU's V_e) at heating station side_l_x7" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[115]" valueReference="465" description="Edge velocity (the aero FMU's V_e) at heating station engine_side_l_x0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[116]" valueReference="466" description="Edge velocity (the aero FMU's V_e) at heating station engine_side_l_x1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[1]" valueReference="467" description="Wall temperature at heating station nose_le_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[2]" valueReference="468" description="Wall temperature at heating station nose_le_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[3]" valueReference="469" description="Wall temperature at heating station nose_le_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[4]" valueReference="470" description="Wall temperature at heating station nose_le_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[5]" valueReference="471" description="Wall temperature at heating station fore_up_x0_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[6]" valueReference="472" description="Wall temperature at heating station fore_up_x0_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[7]" valueReference="473" description="Wall temperature at heating station fore_up_x0_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[8]" valueReference="474" description="Wall temperature at heating station fore_up_x0_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[9]" valueReference="475" description="Wall temperature at heating station fore_up_x1_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[10]" valueReference="476" description="Wall temperature at heating station fore_up_x1_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[11]" valueReference="477" description="Wall temperature at heating station fore_up_x1_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[12]" valueReference="478" description="Wall temperature at heating station fore_up_x1_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[13]" valueReference="479" description="Wall temperature at heating station fore_up_x2_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[14]" valueReference="480" description="Wall temperature at heating station fore_up_x2_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[15]" valueReference="481" description="Wall temperature at heating station fore_up_x2_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[16]" valueReference="482" description="Wall temperature at heating station fore_up_x2_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[17]" valueReference="483" description="Wall temperature at heating station fore_up_x3_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[18]" valueReference="484" description="Wall temperature at heating station fore_up_x3_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[19]" valueReference="485" description="Wall temperature at heating station fore_up_x3_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[20]" valueReference="486" description="Wall temperature at heating station fore_up_x3_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[21]" valueReference="487" description="Wall temperature at heating station fore_up_x4_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[22]" valueReference="488" description="Wall temperature at heating station fore_up_x4_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[23]" valueReference="489" description="Wall temperature at heating station fore_up_x4_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[24]" valueReference="490" description="Wall temperature at heating station fore_up_x4_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[25]" valueReference="491" description="Wall temperature at heating station fore_up_x5_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[26]" valueReference="492" description="Wall temperature at heating station fore_up_x5_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[27]" valueReference="493" description="Wall temperature at heating station fore_up_x5_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[28]" valueReference="494" description="Wall temperature at heating station fore_up_x5_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[29]" valueReference="495" description="Wall temperature at heating station fore_up_x6_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[30]" valueReference="496" description="Wall temperature at heating station fore_up_x6_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[31]" valueReference="497" description="Wall temperature at heating station fore_up_x6_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[32]" valueReference="498" description="Wall temperature at heating station fore_up_x6_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[33]" valueReference="499" description="Wall temperature at heating station fore_up_x7_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[34]" valueReference="500" description="Wall temperature at heating station fore_up_x7_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[35]" valueReference="501" description="Wall temperature at heating station fore_up_x7_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[36]" valueReference="502" description="Wall temperature at heating station fore_up_x7_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[37]" valueReference="503" description="Wall temperature at heating station fore_lo_x0_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[38]" valueReference="504" description="Wall temperature at heating station fore_lo_x0_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[39]" valueReference="505" description="Wall temperature at heating station fore_lo_x0_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[40]" valueReference="506" description="Wall temperature at heating station fore_lo_x0_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[41]" valueReference="507" description="Wall temperature at heating station fore_lo_x1_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[42]" valueReference="508" description="Wall temperature at heating station fore_lo_x1_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[43]" valueReference="509" description="Wall temperature at heating station fore_lo_x1_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[44]" valueReference="510" description="Wall temperature at heating station fore_lo_x1_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[45]" valueReference="511" description="Wall temperature at heating station fore_lo_x2_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[46]" valueReference="512" description="Wall temperature at heating station fore_lo_x2_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[47]" valueReference="513" description="Wall temperature at heating station fore_lo_x2_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[48]" valueReference="514" description="Wall temperature at heating station fore_lo_x2_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[49]" valueReference="515" description="Wall temperature at heating station fore_lo_x3_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[50]" valueReference="516" description="Wall temperature at heating station fore_lo_x3_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[51]" valueReference="517" description="Wall temperature at heating station fore_lo_x3_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[52]" valueReference="518" description="Wall temperature at heating station fore_lo_x3_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[53]" valueReference="519" description="Wall temperature at heating station fore_lo_x4_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[54]" valueReference="520" description="Wall temperature at heating station fore_lo_x4_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[55]" valueReference="521" description="Wall temperature at heating station fore_lo_x4_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[56]" valueReference="522" description="Wall temperature at heating station fore_lo_x4_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[57]" valueReference="523" description="Wall temperature at heating station fore_lo_x5_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[58]" valueReference="524" description="Wall temperature at heating station fore_lo_x5_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[59]" valueReference="525" description="Wall temperature at heating station fore_lo_x5_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[60]" valueReference="526" description="Wall temperature at heating station fore_lo_x5_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[61]" valueReference="527" description="Wall temperature at heating station aft_up_x0_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[62]" valueReference="528" description="Wall temperature at heating station aft_up_x0_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[63]" valueReference="529" description="Wall temperature at heating station aft_up_x0_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[64]" valueReference="530" description="Wall temperature at heating station aft_up_x0_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[65]" valueReference="531" description="Wall temperature at heating station aft_up_x1_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[66]" valueReference="532" description="Wall temperature at heating station aft_up_x1_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[67]" valueReference="533" description="Wall temperature at heating station aft_up_x1_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[68]" valueReference="534" description="Wall temperature at heating station aft_up_x1_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[69]" valueReference="535" description="Wall temperature at heating station aft_up_x2_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[70]" valueReference="536" description="Wall temperature at heating station aft_up_x2_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[71]" valueReference="537" description="Wall temperature at heating station aft_up_x2_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[72]" valueReference="538" description="Wall temperature at heating station aft_up_x2_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[73]" valueReference="539" description="Wall temperature at heating station aft_up_x3_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[74]" valueReference="540" description="Wall temperature at heating station aft_up_x3_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[75]" valueReference="541" description="Wall temperature at heating station aft_up_x3_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[76]" valueReference="542" description="Wall temperature at heating station aft_up_x3_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[77]" valueReference="543" description="Wall temperature at heating station aft_up_x4_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[78]" valueReference="544" description="Wall temperature at heating station aft_up_x4_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[79]" valueReference="545" description="Wall temperature at heating station aft_up_x4_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[80]" valueReference="546" description="Wall temperature at heating station aft_up_x4_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[81]" valueReference="547" description="Wall temperature at heating station aft_up_x5_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[82]" valueReference="548" description="Wall temperature at heating station aft_up_x5_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[83]" valueReference="549" description="Wall temperature at heating station aft_up_x5_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[84]" valueReference="550" description="Wall temperature at heating station aft_up_x5_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[85]" valueReference="551" description="Wall temperature at heating station cowl_x0_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[86]" valueReference="552" description="Wall temperature at heating station cowl_x0_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[87]" valueReference="553" description="Wall temperature at heating station cowl_x0_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[88]" valueReference="554" description="Wall temperature at heating station cowl_x0_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[89]" valueReference="555" description="Wall temperature at heating station cowl_x1_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[90]" valueReference="556" description="Wall temperature at heating station cowl_x1_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[91]" valueReference="557" description="Wall temperature at heating station cowl_x1_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[92]" valueReference="558" description="Wall temperature at heating station cowl_x1_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[93]" valueReference="559" description="Wall temperature at heating station cowl_x2_e0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[94]" valueReference="560" description="Wall temperature at heating station cowl_x2_e1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[95]" valueReference="561" description="Wall temperature at heating station cowl_x2_e2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[96]" valueReference="562" description="Wall temperature at heating station cowl_x2_e3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[97]" valueReference="563" description="Wall temperature at heating station side_r_x0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[98]" valueReference="564" description="Wall temperature at heating station side_r_x1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[99]" valueReference="565" description="Wall temperature at heating station side_r_x2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[100]" valueReference="566" description="Wall temperature at heating station side_r_x3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[101]" valueReference="567" description="Wall temperature at heating station side_r_x4" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[102]" valueReference="568" description="Wall temperature at heating station side_r_x5" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[103]" valueReference="569" description="Wall temperature at heating station side_r_x6" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[104]" valueReference="570" description="Wall temperature at heating station side_r_x7" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[105]" valueReference="571" description="Wall temperature at heating station engine_side_r_x0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[106]" valueReference="572" description="Wall temperature at heating station engine_side_r_x1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[107]" valueReference="573" description="Wall temperature at heating station side_l_x0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[108]" valueReference="574" description="Wall temperature at heating station side_l_x1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[109]" valueReference="575" description="Wall temperature at heating station side_l_x2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[110]" valueReference="576" description="Wall temperature at heating station side_l_x3" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[111]" valueReference="577" description="Wall temperature at heating station side_l_x4" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[112]" valueReference="578" description="Wall temperature at heating station side_l_x5" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[113]" valueReference="579" description="Wall temperature at heating station side_l_x6" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[114]" valueReference="580" description="Wall temperature at heating station side_l_x7" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[115]" valueReference="581" description="Wall temperature at heating station engine_side_l_x0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[116]" valueReference="582" description="Wall temperature at heating station engine_side_l_x1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="583" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="584" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="585" description="Airspeed (the 6-DOF body's V)" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[1]" valueReference="586" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_le_e0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[2]" valueReference="587" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_le_e1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[3]" valueReference="588" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_le_e2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[4]" valueReference="589" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station nose_le_e3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[5]" valueReference="590" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[6]" valueReference="591" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[7]" valueReference="592" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[8]" valueReference="593" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[9]" valueReference="594" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[10]" valueReference="595" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[11]" valueReference="596" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[12]" valueReference="597" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[13]" valueReference="598" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[14]" valueReference="599" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[15]" valueReference="600" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[16]" valueReference="601" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[17]" valueReference="602" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[18]" valueReference="603" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[19]" valueReference="604" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[20]" valueReference="605" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[21]" valueReference="606" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[22]" valueReference="607" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[23]" valueReference="608" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[24]" valueReference="609" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[25]" valueReference="610" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[26]" valueReference="611" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[27]" valueReference="612" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[28]" valueReference="613" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[29]" valueReference="614" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x6_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[30]" valueReference="615" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x6_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[31]" valueReference="616" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x6_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[32]" valueReference="617" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x6_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[33]" valueReference="618" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x7_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[34]" valueReference="619" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x7_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[35]" valueReference="620" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x7_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[36]" valueReference="621" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_up_x7_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[37]" valueReference="622" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[38]" valueReference="623" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[39]" valueReference="624" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[40]" valueReference="625" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[41]" valueReference="626" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[42]" valueReference="627" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[43]" valueReference="628" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[44]" valueReference="629" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[45]" valueReference="630" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[46]" valueReference="631" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[47]" valueReference="632" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[48]" valueReference="633" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[49]" valueReference="634" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[50]" valueReference="635" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[51]" valueReference="636" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[52]" valueReference="637" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[53]" valueReference="638" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[54]" valueReference="639" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[55]" valueReference="640" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[56]" valueReference="641" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[57]" valueReference="642" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[58]" valueReference="643" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[59]" valueReference="644" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[60]" valueReference="645" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fore_lo_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[61]" valueReference="646" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[62]" valueReference="647" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[63]" valueReference="648" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[64]" valueReference="649" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[65]" valueReference="650" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[66]" valueReference="651" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[67]" valueReference="652" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[68]" valueReference="653" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[69]" valueReference="654" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[70]" valueReference="655" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[71]" valueReference="656" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[72]" valueReference="657" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[73]" valueReference="658" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[74]" valueReference="659" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[75]" valueReference="660" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[76]" valueReference="661" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[77]" valueReference="662" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[78]" valueReference="663" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[79]" valueReference="664" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[80]" valueReference="665" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[81]" valueReference="666" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[82]" valueReference="667" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[83]" valueReference="668" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[84]" valueReference="669" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station aft_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[85]" valueReference="670" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[86]" valueReference="671" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[87]" valueReference="672" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[88]" valueReference="673" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[89]" valueReference="674" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[90]" valueReference="675" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[91]" valueReference="676" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[92]" valueReference="677" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[93]" valueReference="678" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[94]" valueReference="679" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[95]" valueReference="680" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[96]" valueReference="681" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station cowl_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[97]" valueReference="682" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[98]" valueReference="683" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[99]" valueReference="684" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[100]" valueReference="685" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[101]" valueReference="686" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x4 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[102]" valueReference="687" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x5 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[103]" valueReference="688" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x6 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[104]" valueReference="689" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_r_x7 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[105]" valueReference="690" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station engine_side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[106]" valueReference="691" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station engine_side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[107]" valueReference="692" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[108]" valueReference="693" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[109]" valueReference="694" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[110]" valueReference="695" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[111]" valueReference="696" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x4 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[112]" valueReference="697" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x5 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[113]" valueReference="698" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x6 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[114]" valueReference="699" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station side_l_x7 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[115]" valueReference="700" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station engine_side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[116]" valueReference="701" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station engine_side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[1]" valueReference="702" description="Convective heat flux into the wall at heating station nose_le_e0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[2]" valueReference="703" description="Convective heat flux into the wall at heating station nose_le_e1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[3]" valueReference="704" description="Convective heat flux into the wall at heating station nose_le_e2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[4]" valueReference="705" description="Convective heat flux into the wall at heating station nose_le_e3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[5]" valueReference="706" description="Convective heat flux into the wall at heating station fore_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[6]" valueReference="707" description="Convective heat flux into the wall at heating station fore_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[7]" valueReference="708" description="Convective heat flux into the wall at heating station fore_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[8]" valueReference="709" description="Convective heat flux into the wall at heating station fore_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[9]" valueReference="710" description="Convective heat flux into the wall at heating station fore_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[10]" valueReference="711" description="Convective heat flux into the wall at heating station fore_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[11]" valueReference="712" description="Convective heat flux into the wall at heating station fore_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[12]" valueReference="713" description="Convective heat flux into the wall at heating station fore_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[13]" valueReference="714" description="Convective heat flux into the wall at heating station fore_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[14]" valueReference="715" description="Convective heat flux into the wall at heating station fore_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[15]" valueReference="716" description="Convective heat flux into the wall at heating station fore_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[16]" valueReference="717" description="Convective heat flux into the wall at heating station fore_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[17]" valueReference="718" description="Convective heat flux into the wall at heating station fore_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[18]" valueReference="719" description="Convective heat flux into the wall at heating station fore_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[19]" valueReference="720" description="Convective heat flux into the wall at heating station fore_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[20]" valueReference="721" description="Convective heat flux into the wall at heating station fore_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[21]" valueReference="722" description="Convective heat flux into the wall at heating station fore_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[22]" valueReference="723" description="Convective heat flux into the wall at heating station fore_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[23]" valueReference="724" description="Convective heat flux into the wall at heating station fore_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[24]" valueReference="725" description="Convective heat flux into the wall at heating station fore_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[25]" valueReference="726" description="Convective heat flux into the wall at heating station fore_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[26]" valueReference="727" description="Convective heat flux into the wall at heating station fore_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[27]" valueReference="728" description="Convective heat flux into the wall at heating station fore_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[28]" valueReference="729" description="Convective heat flux into the wall at heating station fore_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[29]" valueReference="730" description="Convective heat flux into the wall at heating station fore_up_x6_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[30]" valueReference="731" description="Convective heat flux into the wall at heating station fore_up_x6_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[31]" valueReference="732" description="Convective heat flux into the wall at heating station fore_up_x6_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[32]" valueReference="733" description="Convective heat flux into the wall at heating station fore_up_x6_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[33]" valueReference="734" description="Convective heat flux into the wall at heating station fore_up_x7_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[34]" valueReference="735" description="Convective heat flux into the wall at heating station fore_up_x7_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[35]" valueReference="736" description="Convective heat flux into the wall at heating station fore_up_x7_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[36]" valueReference="737" description="Convective heat flux into the wall at heating station fore_up_x7_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[37]" valueReference="738" description="Convective heat flux into the wall at heating station fore_lo_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[38]" valueReference="739" description="Convective heat flux into the wall at heating station fore_lo_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[39]" valueReference="740" description="Convective heat flux into the wall at heating station fore_lo_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[40]" valueReference="741" description="Convective heat flux into the wall at heating station fore_lo_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[41]" valueReference="742" description="Convective heat flux into the wall at heating station fore_lo_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[42]" valueReference="743" description="Convective heat flux into the wall at heating station fore_lo_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[43]" valueReference="744" description="Convective heat flux into the wall at heating station fore_lo_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[44]" valueReference="745" description="Convective heat flux into the wall at heating station fore_lo_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[45]" valueReference="746" description="Convective heat flux into the wall at heating station fore_lo_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[46]" valueReference="747" description="Convective heat flux into the wall at heating station fore_lo_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[47]" valueReference="748" description="Convective heat flux into the wall at heating station fore_lo_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[48]" valueReference="749" description="Convective heat flux into the wall at heating station fore_lo_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[49]" valueReference="750" description="Convective heat flux into the wall at heating station fore_lo_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[50]" valueReference="751" description="Convective heat flux into the wall at heating station fore_lo_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[51]" valueReference="752" description="Convective heat flux into the wall at heating station fore_lo_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[52]" valueReference="753" description="Convective heat flux into the wall at heating station fore_lo_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[53]" valueReference="754" description="Convective heat flux into the wall at heating station fore_lo_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[54]" valueReference="755" description="Convective heat flux into the wall at heating station fore_lo_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[55]" valueReference="756" description="Convective heat flux into the wall at heating station fore_lo_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[56]" valueReference="757" description="Convective heat flux into the wall at heating station fore_lo_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[57]" valueReference="758" description="Convective heat flux into the wall at heating station fore_lo_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[58]" valueReference="759" description="Convective heat flux into the wall at heating station fore_lo_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[59]" valueReference="760" description="Convective heat flux into the wall at heating station fore_lo_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[60]" valueReference="761" description="Convective heat flux into the wall at heating station fore_lo_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[61]" valueReference="762" description="Convective heat flux into the wall at heating station aft_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[62]" valueReference="763" description="Convective heat flux into the wall at heating station aft_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[63]" valueReference="764" description="Convective heat flux into the wall at heating station aft_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[64]" valueReference="765" description="Convective heat flux into the wall at heating station aft_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[65]" valueReference="766" description="Convective heat flux into the wall at heating station aft_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[66]" valueReference="767" description="Convective heat flux into the wall at heating station aft_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[67]" valueReference="768" description="Convective heat flux into the wall at heating station aft_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[68]" valueReference="769" description="Convective heat flux into the wall at heating station aft_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[69]" valueReference="770" description="Convective heat flux into the wall at heating station aft_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[70]" valueReference="771" description="Convective heat flux into the wall at heating station aft_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[71]" valueReference="772" description="Convective heat flux into the wall at heating station aft_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[72]" valueReference="773" description="Convective heat flux into the wall at heating station aft_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[73]" valueReference="774" description="Convective heat flux into the wall at heating station aft_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[74]" valueReference="775" description="Convective heat flux into the wall at heating station aft_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[75]" valueReference="776" description="Convective heat flux into the wall at heating station aft_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[76]" valueReference="777" description="Convective heat flux into the wall at heating station aft_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[77]" valueReference="778" description="Convective heat flux into the wall at heating station aft_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[78]" valueReference="779" description="Convective heat flux into the wall at heating station aft_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[79]" valueReference="780" description="Convective heat flux into the wall at heating station aft_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[80]" valueReference="781" description="Convective heat flux into the wall at heating station aft_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[81]" valueReference="782" description="Convective heat flux into the wall at heating station aft_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[82]" valueReference="783" description="Convective heat flux into the wall at heating station aft_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[83]" valueReference="784" description="Convective heat flux into the wall at heating station aft_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[84]" valueReference="785" description="Convective heat flux into the wall at heating station aft_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[85]" valueReference="786" description="Convective heat flux into the wall at heating station cowl_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[86]" valueReference="787" description="Convective heat flux into the wall at heating station cowl_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[87]" valueReference="788" description="Convective heat flux into the wall at heating station cowl_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[88]" valueReference="789" description="Convective heat flux into the wall at heating station cowl_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[89]" valueReference="790" description="Convective heat flux into the wall at heating station cowl_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[90]" valueReference="791" description="Convective heat flux into the wall at heating station cowl_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[91]" valueReference="792" description="Convective heat flux into the wall at heating station cowl_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[92]" valueReference="793" description="Convective heat flux into the wall at heating station cowl_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[93]" valueReference="794" description="Convective heat flux into the wall at heating station cowl_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[94]" valueReference="795" description="Convective heat flux into the wall at heating station cowl_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[95]" valueReference="796" description="Convective heat flux into the wall at heating station cowl_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[96]" valueReference="797" description="Convective heat flux into the wall at heating station cowl_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[97]" valueReference="798" description="Convective heat flux into the wall at heating station side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[98]" valueReference="799" description="Convective heat flux into the wall at heating station side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[99]" valueReference="800" description="Convective heat flux into the wall at heating station side_r_x2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[100]" valueReference="801" description="Convective heat flux into the wall at heating station side_r_x3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[101]" valueReference="802" description="Convective heat flux into the wall at heating station side_r_x4 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[102]" valueReference="803" description="Convective heat flux into the wall at heating station side_r_x5 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[103]" valueReference="804" description="Convective heat flux into the wall at heating station side_r_x6 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[104]" valueReference="805" description="Convective heat flux into the wall at heating station side_r_x7 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[105]" valueReference="806" description="Convective heat flux into the wall at heating station engine_side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[106]" valueReference="807" description="Convective heat flux into the wall at heating station engine_side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[107]" valueReference="808" description="Convective heat flux into the wall at heating station side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[108]" valueReference="809" description="Convective heat flux into the wall at heating station side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[109]" valueReference="810" description="Convective heat flux into the wall at heating station side_l_x2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[110]" valueReference="811" description="Convective heat flux into the wall at heating station side_l_x3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[111]" valueReference="812" description="Convective heat flux into the wall at heating station side_l_x4 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[112]" valueReference="813" description="Convective heat flux into the wall at heating station side_l_x5 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[113]" valueReference="814" description="Convective heat flux into the wall at heating station side_l_x6 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[114]" valueReference="815" description="Convective heat flux into the wall at heating station side_l_x7 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[115]" valueReference="816" description="Convective heat flux into the wall at heating station engine_side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[116]" valueReference="817" description="Convective heat flux into the wall at heating station engine_side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[1]" valueReference="818" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_le_e0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[2]" valueReference="819" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_le_e1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[3]" valueReference="820" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_le_e2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[4]" valueReference="821" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station nose_le_e3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[5]" valueReference="822" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[6]" valueReference="823" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[7]" valueReference="824" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[8]" valueReference="825" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[9]" valueReference="826" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[10]" valueReference="827" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[11]" valueReference="828" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[12]" valueReference="829" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[13]" valueReference="830" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[14]" valueReference="831" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[15]" valueReference="832" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[16]" valueReference="833" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[17]" valueReference="834" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[18]" valueReference="835" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[19]" valueReference="836" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[20]" valueReference="837" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[21]" valueReference="838" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[22]" valueReference="839" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[23]" valueReference="840" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[24]" valueReference="841" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[25]" valueReference="842" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[26]" valueReference="843" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[27]" valueReference="844" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[28]" valueReference="845" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[29]" valueReference="846" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x6_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[30]" valueReference="847" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x6_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[31]" valueReference="848" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x6_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[32]" valueReference="849" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x6_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[33]" valueReference="850" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x7_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[34]" valueReference="851" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x7_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[35]" valueReference="852" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x7_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[36]" valueReference="853" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_up_x7_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[37]" valueReference="854" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[38]" valueReference="855" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[39]" valueReference="856" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[40]" valueReference="857" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[41]" valueReference="858" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[42]" valueReference="859" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[43]" valueReference="860" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[44]" valueReference="861" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[45]" valueReference="862" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[46]" valueReference="863" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[47]" valueReference="864" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[48]" valueReference="865" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[49]" valueReference="866" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[50]" valueReference="867" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[51]" valueReference="868" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[52]" valueReference="869" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[53]" valueReference="870" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[54]" valueReference="871" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[55]" valueReference="872" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[56]" valueReference="873" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[57]" valueReference="874" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[58]" valueReference="875" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[59]" valueReference="876" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[60]" valueReference="877" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fore_lo_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[61]" valueReference="878" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[62]" valueReference="879" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[63]" valueReference="880" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[64]" valueReference="881" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[65]" valueReference="882" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[66]" valueReference="883" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[67]" valueReference="884" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[68]" valueReference="885" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[69]" valueReference="886" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[70]" valueReference="887" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[71]" valueReference="888" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[72]" valueReference="889" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[73]" valueReference="890" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[74]" valueReference="891" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[75]" valueReference="892" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[76]" valueReference="893" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[77]" valueReference="894" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[78]" valueReference="895" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[79]" valueReference="896" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[80]" valueReference="897" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[81]" valueReference="898" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[82]" valueReference="899" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[83]" valueReference="900" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[84]" valueReference="901" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station aft_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[85]" valueReference="902" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x0_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[86]" valueReference="903" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x0_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[87]" valueReference="904" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x0_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[88]" valueReference="905" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x0_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[89]" valueReference="906" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x1_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[90]" valueReference="907" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x1_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[91]" valueReference="908" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x1_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[92]" valueReference="909" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x1_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[93]" valueReference="910" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x2_e0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[94]" valueReference="911" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x2_e1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[95]" valueReference="912" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x2_e2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[96]" valueReference="913" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station cowl_x2_e3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[97]" valueReference="914" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[98]" valueReference="915" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[99]" valueReference="916" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[100]" valueReference="917" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[101]" valueReference="918" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x4 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[102]" valueReference="919" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x5 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[103]" valueReference="920" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x6 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[104]" valueReference="921" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_r_x7 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[105]" valueReference="922" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station engine_side_r_x0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[106]" valueReference="923" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station engine_side_r_x1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[107]" valueReference="924" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[108]" valueReference="925" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[109]" valueReference="926" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[110]" valueReference="927" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[111]" valueReference="928" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x4 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[112]" valueReference="929" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x5 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[113]" valueReference="930" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x6 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[114]" valueReference="931" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station side_l_x7 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[115]" valueReference="932" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station engine_side_l_x0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[116]" valueReference="933" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station engine_side_l_x1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[1]" valueReference="934" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_le_e0 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[2]" valueReference="935" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_le_e1 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[3]" valueReference="936" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_le_e2 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[4]" valueReference="937" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station nose_le_e3 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[5]" valueReference="938" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[6]" valueReference="939" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[7]" valueReference="940" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[8]" valueReference="941" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[9]" valueReference="942" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[10]" valueReference="943" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[11]" valueReference="944" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[12]" valueReference="945" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[13]" valueReference="946" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[14]" valueReference="947" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[15]" valueReference="948" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[16]" valueReference="949" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[17]" valueReference="950" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[18]" valueReference="951" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[19]" valueReference="952" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[20]" valueReference="953" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[21]" valueReference="954" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[22]" valueReference="955" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[23]" valueReference="956" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[24]" valueReference="957" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[25]" valueReference="958" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[26]" valueReference="959" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[27]" valueReference="960" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[28]" valueReference="961" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[29]" valueReference="962" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x6_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[30]" valueReference="963" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x6_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[31]" valueReference="964" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x6_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[32]" valueReference="965" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x6_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[33]" valueReference="966" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x7_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[34]" valueReference="967" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x7_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[35]" valueReference="968" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x7_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[36]" valueReference="969" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_up_x7_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[37]" valueReference="970" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x0_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[38]" valueReference="971" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x0_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[39]" valueReference="972" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x0_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[40]" valueReference="973" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x0_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[41]" valueReference="974" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x1_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[42]" valueReference="975" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x1_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[43]" valueReference="976" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x1_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[44]" valueReference="977" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x1_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[45]" valueReference="978" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x2_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[46]" valueReference="979" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x2_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[47]" valueReference="980" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x2_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[48]" valueReference="981" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x2_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[49]" valueReference="982" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x3_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[50]" valueReference="983" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x3_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[51]" valueReference="984" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x3_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[52]" valueReference="985" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x3_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[53]" valueReference="986" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x4_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[54]" valueReference="987" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x4_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[55]" valueReference="988" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x4_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[56]" valueReference="989" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x4_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[57]" valueReference="990" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x5_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[58]" valueReference="991" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x5_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[59]" valueReference="992" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x5_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[60]" valueReference="993" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fore_lo_x5_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[61]" valueReference="994" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x0_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[62]" valueReference="995" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x0_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[63]" valueReference="996" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x0_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[64]" valueReference="997" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x0_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[65]" valueReference="998" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x1_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[66]" valueReference="999" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x1_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[67]" valueReference="1000" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x1_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[68]" valueReference="1001" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x1_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[69]" valueReference="1002" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x2_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[70]" valueReference="1003" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x2_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[71]" valueReference="1004" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x2_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[72]" valueReference="1005" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x2_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[73]" valueReference="1006" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x3_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[74]" valueReference="1007" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x3_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[75]" valueReference="1008" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x3_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[76]" valueReference="1009" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x3_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[77]" valueReference="1010" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x4_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[78]" valueReference="1011" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x4_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[79]" valueReference="1012" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x4_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[80]" valueReference="1013" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x4_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[81]" valueReference="1014" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x5_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[82]" valueReference="1015" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x5_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[83]" valueReference="1016" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x5_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[84]" valueReference="1017" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station aft_up_x5_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[85]" valueReference="1018" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x0_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[86]" valueReference="1019" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x0_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[87]" valueReference="1020" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x0_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[88]" valueReference="1021" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x0_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[89]" valueReference="1022" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x1_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[90]" valueReference="1023" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x1_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[91]" valueReference="1024" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x1_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[92]" valueReference="1025" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x1_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[93]" valueReference="1026" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x2_e0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[94]" valueReference="1027" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x2_e1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[95]" valueReference="1028" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x2_e2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[96]" valueReference="1029" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station cowl_x2_e3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[97]" valueReference="1030" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[98]" valueReference="1031" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[99]" valueReference="1032" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[100]" valueReference="1033" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[101]" valueReference="1034" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x4 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[102]" valueReference="1035" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x5 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[103]" valueReference="1036" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x6 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[104]" valueReference="1037" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_r_x7 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[105]" valueReference="1038" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station engine_side_r_x0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[106]" valueReference="1039" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station engine_side_r_x1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[107]" valueReference="1040" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[108]" valueReference="1041" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[109]" valueReference="1042" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[110]" valueReference="1043" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[111]" valueReference="1044" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x4 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[112]" valueReference="1045" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x5 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[113]" valueReference="1046" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x6 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[114]" valueReference="1047" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station side_l_x7 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[115]" valueReference="1048" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station engine_side_l_x0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[116]" valueReference="1049" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station engine_side_l_x1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="587" dependencies="4 120 236 352 468 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="588" dependencies="5 121 237 353 469 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="589" dependencies="6 122 238 354 470 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="590" dependencies="7 123 239 355 471 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="591" dependencies="8 124 240 356 472 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="592" dependencies="9 125 241 357 473 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="593" dependencies="10 126 242 358 474 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="594" dependencies="11 127 243 359 475 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="595" dependencies="12 128 244 360 476 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="596" dependencies="13 129 245 361 477 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="597" dependencies="14 130 246 362 478 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="598" dependencies="15 131 247 363 479 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="599" dependencies="16 132 248 364 480 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="600" dependencies="17 133 249 365 481 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="601" dependencies="18 134 250 366 482 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="602" dependencies="19 135 251 367 483 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="603" dependencies="20 136 252 368 484 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="604" dependencies="21 137 253 369 485 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="605" dependencies="22 138 254 370 486 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="606" dependencies="23 139 255 371 487 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="607" dependencies="24 140 256 372 488 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="608" dependencies="25 141 257 373 489 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="609" dependencies="26 142 258 374 490 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="610" dependencies="27 143 259 375 491 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="611" dependencies="28 144 260 376 492 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="612" dependencies="29 145 261 377 493 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="613" dependencies="30 146 262 378 494 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="614" dependencies="31 147 263 379 495 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="615" dependencies="32 148 264 380 496 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="616" dependencies="33 149 265 381 497 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="617" dependencies="34 150 266 382 498 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="618" dependencies="35 151 267 383 499 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="619" dependencies="36 152 268 384 500 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="620" dependencies="37 153 269 385 501 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="621" dependencies="38 154 270 386 502 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="622" dependencies="39 155 271 387 503 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="623" dependencies="40 156 272 388 504 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="624" dependencies="41 157 273 389 505 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="625" dependencies="42 158 274 390 506 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="626" dependencies="43 159 275 391 507 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="627" dependencies="44 160 276 392 508 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="628" dependencies="45 161 277 393 509 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="629" dependencies="46 162 278 394 510 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="630" dependencies="47 163 279 395 511 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="631" dependencies="48 164 280 396 512 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="632" dependencies="49 165 281 397 513 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="633" dependencies="50 166 282 398 514 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="634" dependencies="51 167 283 399 515 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="635" dependencies="52 168 284 400 516 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="636" dependencies="53 169 285 401 517 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="637" dependencies="54 170 286 402 518 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="638" dependencies="55 171 287 403 519 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="639" dependencies="56 172 288 404 520 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="640" dependencies="57 173 289 405 521 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="641" dependencies="58 174 290 406 522 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="642" dependencies="59 175 291 407 523 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="643" dependencies="60 176 292 408 524 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="644" dependencies="61 177 293 409 525 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="645" dependencies="62 178 294 410 526 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="646" dependencies="63 179 295 411 527 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="647" dependencies="64 180 296 412 528 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="648" dependencies="65 181 297 413 529 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="649" dependencies="66 182 298 414 530 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="650" dependencies="67 183 299 415 531 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="651" dependencies="68 184 300 416 532 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="652" dependencies="69 185 301 417 533 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="653" dependencies="70 186 302 418 534 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="654" dependencies="71 187 303 419 535 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="655" dependencies="72 188 304 420 536 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="656" dependencies="73 189 305 421 537 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="657" dependencies="74 190 306 422 538 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="658" dependencies="75 191 307 423 539 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="659" dependencies="76 192 308 424 540 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="660" dependencies="77 193 309 425 541 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="661" dependencies="78 194 310 426 542 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="662" dependencies="79 195 311 427 543 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="663" dependencies="80 196 312 428 544 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="664" dependencies="81 197 313 429 545 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="665" dependencies="82 198 314 430 546 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="666" dependencies="83 199 315 431 547 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="667" dependencies="84 200 316 432 548 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="668" dependencies="85 201 317 433 549 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="669" dependencies="86 202 318 434 550 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="670" dependencies="87 203 319 435 551 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="671" dependencies="88 204 320 436 552 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="672" dependencies="89 205 321 437 553 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="673" dependencies="90 206 322 438 554 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="674" dependencies="91 207 323 439 555 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="675" dependencies="92 208 324 440 556 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="676" dependencies="93 209 325 441 557 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="677" dependencies="94 210 326 442 558 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="678" dependencies="95 211 327 443 559 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="679" dependencies="96 212 328 444 560 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="680" dependencies="97 213 329 445 561 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="681" dependencies="98 214 330 446 562 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="682" dependencies="99 215 331 447 563 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="683" dependencies="100 216 332 448 564 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="684" dependencies="101 217 333 449 565 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="685" dependencies="102 218 334 450 566 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="686" dependencies="103 219 335 451 567 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="687" dependencies="104 220 336 452 568 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="688" dependencies="105 221 337 453 569 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="689" dependencies="106 222 338 454 570 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="690" dependencies="107 223 339 455 571 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="691" dependencies="108 224 340 456 572 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="692" dependencies="109 225 341 457 573 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="693" dependencies="110 226 342 458 574 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="694" dependencies="111 227 343 459 575 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="695" dependencies="112 228 344 460 576 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="696" dependencies="113 229 345 461 577 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="697" dependencies="114 230 346 462 578 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="698" dependencies="115 231 347 463 579 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="699" dependencies="116 232 348 464 580 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="700" dependencies="117 233 349 465 581 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="701" dependencies="118 234 350 466 582 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="702" dependencies="119 235 351 467 583 585" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="703" dependencies="4 120 236 352 468 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="704" dependencies="5 121 237 353 469 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="705" dependencies="6 122 238 354 470 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="706" dependencies="7 123 239 355 471 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="707" dependencies="8 124 240 356 472" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="708" dependencies="9 125 241 357 473" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="709" dependencies="10 126 242 358 474" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="710" dependencies="11 127 243 359 475" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="711" dependencies="12 128 244 360 476" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="712" dependencies="13 129 245 361 477" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="713" dependencies="14 130 246 362 478" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="714" dependencies="15 131 247 363 479" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="715" dependencies="16 132 248 364 480" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="716" dependencies="17 133 249 365 481" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="717" dependencies="18 134 250 366 482" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="718" dependencies="19 135 251 367 483" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="719" dependencies="20 136 252 368 484" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="720" dependencies="21 137 253 369 485" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="721" dependencies="22 138 254 370 486" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="722" dependencies="23 139 255 371 487" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="723" dependencies="24 140 256 372 488" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="724" dependencies="25 141 257 373 489" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="725" dependencies="26 142 258 374 490" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="726" dependencies="27 143 259 375 491" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="727" dependencies="28 144 260 376 492" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="728" dependencies="29 145 261 377 493" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="729" dependencies="30 146 262 378 494" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="730" dependencies="31 147 263 379 495" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="731" dependencies="32 148 264 380 496" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="732" dependencies="33 149 265 381 497" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="733" dependencies="34 150 266 382 498" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="734" dependencies="35 151 267 383 499" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="735" dependencies="36 152 268 384 500" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="736" dependencies="37 153 269 385 501" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="737" dependencies="38 154 270 386 502" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="738" dependencies="39 155 271 387 503" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="739" dependencies="40 156 272 388 504" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="740" dependencies="41 157 273 389 505" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="741" dependencies="42 158 274 390 506" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="742" dependencies="43 159 275 391 507" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="743" dependencies="44 160 276 392 508" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="744" dependencies="45 161 277 393 509" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="745" dependencies="46 162 278 394 510" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="746" dependencies="47 163 279 395 511" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="747" dependencies="48 164 280 396 512" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="748" dependencies="49 165 281 397 513" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="749" dependencies="50 166 282 398 514" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="750" dependencies="51 167 283 399 515" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="751" dependencies="52 168 284 400 516" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="752" dependencies="53 169 285 401 517" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="753" dependencies="54 170 286 402 518" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="754" dependencies="55 171 287 403 519" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="755" dependencies="56 172 288 404 520" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="756" dependencies="57 173 289 405 521" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="757" dependencies="58 174 290 406 522" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="758" dependencies="59 175 291 407 523" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="759" dependencies="60 176 292 408 524" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="760" dependencies="61 177 293 409 525" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="761" dependencies="62 178 294 410 526" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="762" dependencies="63 179 295 411 527" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="763" dependencies="64 180 296 412 528" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="764" dependencies="65 181 297 413 529" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="765" dependencies="66 182 298 414 530" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="766" dependencies="67 183 299 415 531" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="767" dependencies="68 184 300 416 532" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="768" dependencies="69 185 301 417 533" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="769" dependencies="70 186 302 418 534" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="770" dependencies="71 187 303 419 535" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="771" dependencies="72 188 304 420 536" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="772" dependencies="73 189 305 421 537" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="773" dependencies="74 190 306 422 538" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="774" dependencies="75 191 307 423 539" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="775" dependencies="76 192 308 424 540" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="776" dependencies="77 193 309 425 541" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="777" dependencies="78 194 310 426 542" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="778" dependencies="79 195 311 427 543" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="779" dependencies="80 196 312 428 544" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="780" dependencies="81 197 313 429 545" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="781" dependencies="82 198 314 430 546" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="782" dependencies="83 199 315 431 547" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="783" dependencies="84 200 316 432 548" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="784" dependencies="85 201 317 433 549" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="785" dependencies="86 202 318 434 550" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="786" dependencies="87 203 319 435 551" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="787" dependencies="88 204 320 436 552" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="788" dependencies="89 205 321 437 553" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="789" dependencies="90 206 322 438 554" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="790" dependencies="91 207 323 439 555" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="791" dependencies="92 208 324 440 556" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="792" dependencies="93 209 325 441 557" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="793" dependencies="94 210 326 442 558" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="794" dependencies="95 211 327 443 559" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="795" dependencies="96 212 328 444 560" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="796" dependencies="97 213 329 445 561" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="797" dependencies="98 214 330 446 562" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="798" dependencies="99 215 331 447 563" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="799" dependencies="100 216 332 448 564" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="800" dependencies="101 217 333 449 565" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="801" dependencies="102 218 334 450 566" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="802" dependencies="103 219 335 451 567" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="803" dependencies="104 220 336 452 568" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="804" dependencies="105 221 337 453 569" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="805" dependencies="106 222 338 454 570" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="806" dependencies="107 223 339 455 571" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="807" dependencies="108 224 340 456 572" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="808" dependencies="109 225 341 457 573" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="809" dependencies="110 226 342 458 574" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="810" dependencies="111 227 343 459 575" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="811" dependencies="112 228 344 460 576" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="812" dependencies="113 229 345 461 577" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="813" dependencies="114 230 346 462 578" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="814" dependencies="115 231 347 463 579" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="815" dependencies="116 232 348 464 580" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="816" dependencies="117 233 349 465 581" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="817" dependencies="118 234 350 466 582" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="818" dependencies="119 235 351 467 583" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="819" dependencies="4 120 236 352 468 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="820" dependencies="5 121 237 353 469 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="821" dependencies="6 122 238 354 470 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="822" dependencies="7 123 239 355 471 584 585 586" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="823" dependencies="8 124 240 356 472" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="824" dependencies="9 125 241 357 473" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="825" dependencies="10 126 242 358 474" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="826" dependencies="11 127 243 359 475" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="827" dependencies="12 128 244 360 476" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="828" dependencies="13 129 245 361 477" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="829" dependencies="14 130 246 362 478" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="830" dependencies="15 131 247 363 479" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="831" dependencies="16 132 248 364 480" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="832" dependencies="17 133 249 365 481" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="833" dependencies="18 134 250 366 482" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="834" dependencies="19 135 251 367 483" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="835" dependencies="20 136 252 368 484" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="836" dependencies="21 137 253 369 485" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="837" dependencies="22 138 254 370 486" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="838" dependencies="23 139 255 371 487" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="839" dependencies="24 140 256 372 488" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="840" dependencies="25 141 257 373 489" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="841" dependencies="26 142 258 374 490" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="842" dependencies="27 143 259 375 491" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="843" dependencies="28 144 260 376 492" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="844" dependencies="29 145 261 377 493" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="845" dependencies="30 146 262 378 494" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="846" dependencies="31 147 263 379 495" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="847" dependencies="32 148 264 380 496" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="848" dependencies="33 149 265 381 497" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="849" dependencies="34 150 266 382 498" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="850" dependencies="35 151 267 383 499" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="851" dependencies="36 152 268 384 500" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="852" dependencies="37 153 269 385 501" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="853" dependencies="38 154 270 386 502" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="854" dependencies="39 155 271 387 503" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="855" dependencies="40 156 272 388 504" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="856" dependencies="41 157 273 389 505" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="857" dependencies="42 158 274 390 506" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="858" dependencies="43 159 275 391 507" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="859" dependencies="44 160 276 392 508" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="860" dependencies="45 161 277 393 509" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="861" dependencies="46 162 278 394 510" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="862" dependencies="47 163 279 395 511" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="863" dependencies="48 164 280 396 512" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="864" dependencies="49 165 281 397 513" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="865" dependencies="50 166 282 398 514" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="866" dependencies="51 167 283 399 515" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="867" dependencies="52 168 284 400 516" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="868" dependencies="53 169 285 401 517" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="869" dependencies="54 170 286 402 518" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="870" dependencies="55 171 287 403 519" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="871" dependencies="56 172 288 404 520" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="872" dependencies="57 173 289 405 521" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="873" dependencies="58 174 290 406 522" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="874" dependencies="59 175 291 407 523" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="875" dependencies="60 176 292 408 524" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="876" dependencies="61 177 293 409 525" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="877" dependencies="62 178 294 410 526" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="878" dependencies="63 179 295 411 527" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="879" dependencies="64 180 296 412 528" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="880" dependencies="65 181 297 413 529" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="881" dependencies="66 182 298 414 530" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="882" dependencies="67 183 299 415 531" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="883" dependencies="68 184 300 416 532" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="884" dependencies="69 185 301 417 533" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="885" dependencies="70 186 302 418 534" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="886" dependencies="71 187 303 419 535" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="887" dependencies="72 188 304 420 536" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="888" dependencies="73 189 305 421 537" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="889" dependencies="74 190 306 422 538" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="890" dependencies="75 191 307 423 539" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="891" dependencies="76 192 308 424 540" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="892" dependencies="77 193 309 425 541" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="893" dependencies="78 194 310 426 542" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="894" dependencies="79 195 311 427 543" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="895" dependencies="80 196 312 428 544" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="896" dependencies="81 197 313 429 545" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="897" dependencies="82 198 314 430 546" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="898" dependencies="83 199 315 431 547" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="899" dependencies="84 200 316 432 548" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="900" dependencies="85 201 317 433 549" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="901" dependencies="86 202 318 434 550" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="902" dependencies="87 203 319 435 551" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="903" dependencies="88 204 320 436 552" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="904" dependencies="89 205 321 437 553" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="905" dependencies="90 206 322 438 554" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="906" dependencies="91 207 323 439 555" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="907" dependencies="92 208 324 440 556" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="908" dependencies="93 209 325 441 557" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="909" dependencies="94 210 326 442 558" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="910" dependencies="95 211 327 443 559" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="911" dependencies="96 212 328 444 560" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="912" dependencies="97 213 329 445 561" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="913" dependencies="98 214 330 446 562" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="914" dependencies="99 215 331 447 563" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="915" dependencies="100 216 332 448 564" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="916" dependencies="101 217 333 449 565" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="917" dependencies="102 218 334 450 566" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="918" dependencies="103 219 335 451 567" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="919" dependencies="104 220 336 452 568" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="920" dependencies="105 221 337 453 569" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="921" dependencies="106 222 338 454 570" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="922" dependencies="107 223 339 455 571" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="923" dependencies="108 224 340 456 572" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="924" dependencies="109 225 341 457 573" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="925" dependencies="110 226 342 458 574" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="926" dependencies="111 227 343 459 575" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="927" dependencies="112 228 344 460 576" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="928" dependencies="113 229 345 461 577" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="929" dependencies="114 230 346 462 578" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="930" dependencies="115 231 347 463 579" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="931" dependencies="116 232 348 464 580" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="932" dependencies="117 233 349 465 581" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="933" dependencies="118 234 350 466 582" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="934" dependencies="119 235 351 467 583" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies="8 124 240 356 472" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="940" dependencies="9 125 241 357 473" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="941" dependencies="10 126 242 358 474" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="942" dependencies="11 127 243 359 475" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="943" dependencies="12 128 244 360 476" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="944" dependencies="13 129 245 361 477" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="945" dependencies="14 130 246 362 478" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="946" dependencies="15 131 247 363 479" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="947" dependencies="16 132 248 364 480" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="948" dependencies="17 133 249 365 481" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="949" dependencies="18 134 250 366 482" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="950" dependencies="19 135 251 367 483" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="951" dependencies="20 136 252 368 484" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="952" dependencies="21 137 253 369 485" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="953" dependencies="22 138 254 370 486" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="954" dependencies="23 139 255 371 487" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="955" dependencies="24 140 256 372 488" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="956" dependencies="25 141 257 373 489" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="957" dependencies="26 142 258 374 490" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="958" dependencies="27 143 259 375 491" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="959" dependencies="28 144 260 376 492" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="960" dependencies="29 145 261 377 493" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="961" dependencies="30 146 262 378 494" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="962" dependencies="31 147 263 379 495" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="963" dependencies="32 148 264 380 496" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="964" dependencies="33 149 265 381 497" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="965" dependencies="34 150 266 382 498" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="966" dependencies="35 151 267 383 499" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="967" dependencies="36 152 268 384 500" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="968" dependencies="37 153 269 385 501" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="969" dependencies="38 154 270 386 502" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="970" dependencies="39 155 271 387 503" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="971" dependencies="40 156 272 388 504" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="972" dependencies="41 157 273 389 505" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="973" dependencies="42 158 274 390 506" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="974" dependencies="43 159 275 391 507" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="975" dependencies="44 160 276 392 508" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="976" dependencies="45 161 277 393 509" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="977" dependencies="46 162 278 394 510" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="978" dependencies="47 163 279 395 511" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="979" dependencies="48 164 280 396 512" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="980" dependencies="49 165 281 397 513" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="981" dependencies="50 166 282 398 514" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="982" dependencies="51 167 283 399 515" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="983" dependencies="52 168 284 400 516" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="984" dependencies="53 169 285 401 517" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="985" dependencies="54 170 286 402 518" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="986" dependencies="55 171 287 403 519" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="987" dependencies="56 172 288 404 520" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="988" dependencies="57 173 289 405 521" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="989" dependencies="58 174 290 406 522" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="990" dependencies="59 175 291 407 523" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="991" dependencies="60 176 292 408 524" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="992" dependencies="61 177 293 409 525" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="993" dependencies="62 178 294 410 526" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="994" dependencies="63 179 295 411 527" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="995" dependencies="64 180 296 412 528" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="996" dependencies="65 181 297 413 529" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="997" dependencies="66 182 298 414 530" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="998" dependencies="67 183 299 415 531" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="999" dependencies="68 184 300 416 532" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1000" dependencies="69 185 301 417 533" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1001" dependencies="70 186 302 418 534" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1002" dependencies="71 187 303 419 535" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1003" dependencies="72 188 304 420 536" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1004" dependencies="73 189 305 421 537" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1005" dependencies="74 190 306 422 538" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1006" dependencies="75 191 307 423 539" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1007" dependencies="76 192 308 424 540" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1008" dependencies="77 193 309 425 541" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1009" dependencies="78 194 310 426 542" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1010" dependencies="79 195 311 427 543" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1011" dependencies="80 196 312 428 544" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1012" dependencies="81 197 313 429 545" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1013" dependencies="82 198 314 430 546" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1014" dependencies="83 199 315 431 547" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1015" dependencies="84 200 316 432 548" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1016" dependencies="85 201 317 433 549" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1017" dependencies="86 202 318 434 550" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1018" dependencies="87 203 319 435 551" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1019" dependencies="88 204 320 436 552" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1020" dependencies="89 205 321 437 553" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1021" dependencies="90 206 322 438 554" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1022" dependencies="91 207 323 439 555" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1023" dependencies="92 208 324 440 556" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1024" dependencies="93 209 325 441 557" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1025" dependencies="94 210 326 442 558" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1026" dependencies="95 211 327 443 559" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1027" dependencies="96 212 328 444 560" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1028" dependencies="97 213 329 445 561" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1029" dependencies="98 214 330 446 562" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1030" dependencies="99 215 331 447 563" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1031" dependencies="100 216 332 448 564" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1032" dependencies="101 217 333 449 565" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1033" dependencies="102 218 334 450 566" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1034" dependencies="103 219 335 451 567" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1035" dependencies="104 220 336 452 568" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1036" dependencies="105 221 337 453 569" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1037" dependencies="106 222 338 454 570" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1038" dependencies="107 223 339 455 571" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1039" dependencies="108 224 340 456 572" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1040" dependencies="109 225 341 457 573" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1041" dependencies="110 226 342 458 574" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1042" dependencies="111 227 343 459 575" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1043" dependencies="112 228 344 460 576" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1044" dependencies="113 229 345 461 577" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1045" dependencies="114 230 346 462 578" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1046" dependencies="115 231 347 463 579" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1047" dependencies="116 232 348 464 580" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1048" dependencies="117 233 349 465 581" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1049" dependencies="118 234 350 466 582" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="1050" dependencies="119 235 351 467 583" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
