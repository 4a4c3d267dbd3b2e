<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HeatCruiserElevon" guid="{fda1290c-f2a6-e503-3d5a-927e806fb5ab}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+badeeb48f3de" description="Aerodynamic heating at the heating stations of the left cruiser elevon (the right one by mirror_y): Eckert reference temperature (laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, wall radiation (Klock 2017, section 2.5); station edge conditions and wall temperatures in, heat fluxes out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HeatCruiserElevon" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+badeeb48f3de" codeHash="badeeb48f3dee4d6b5b89db9253db1b15321b422a93d72f1d683fd12b993f643" bundle="hsvlib_badeeb48f3de" pythonfmu="0.7.0" dataRecipe="07e7323517bb0705a9f1edb2c9932d4337d5d421fc05ed568a5e43e33d56670c"/>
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
    <ScalarVariable name="p_e[1]" valueReference="3" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_le_s0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="4" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="5" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="6" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="7" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="8" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="9" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="10" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_le_s1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="11" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="12" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="13" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="14" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="15" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="16" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="17" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_le_s2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="18" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="19" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="20" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="21" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="22" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="23" description="Edge pressure (the aero FMU's p_e) at heating station elevon_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="24" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_le_s0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="25" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="26" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="27" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="28" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="29" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="30" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="31" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_le_s1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="32" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="33" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="34" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="35" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="36" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="37" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="38" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_le_s2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="39" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="40" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="41" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="42" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="43" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="44" description="Edge temperature (the aero FMU's T_e) at heating station elevon_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="45" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_le_s0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="46" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="47" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="48" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="49" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="50" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="51" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="52" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_le_s1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="53" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="54" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="55" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="56" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="57" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="58" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="59" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_le_s2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="60" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="61" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="62" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="63" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="64" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="65" description="Edge Mach number (the aero FMU's M_e) at heating station elevon_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="66" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_le_s0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="67" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="68" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="69" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="70" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="71" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="72" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="73" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_le_s1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="74" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="75" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="76" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="77" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="78" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="79" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="80" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_le_s2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="81" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="82" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="83" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="84" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="85" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="86" description="Edge velocity (the aero FMU's V_e) at heating station elevon_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[1]" valueReference="87" description="Wall temperature at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:side)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[2]" valueReference="88" description="Wall temperature at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:shield)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[3]" valueReference="89" description="Wall temperature at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_outer)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[4]" valueReference="90" description="Wall temperature at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_inner)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[5]" valueReference="91" description="Wall temperature at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:structure)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[6]" valueReference="92" description="Wall temperature at heating station elevon_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[7]" valueReference="93" description="Wall temperature at heating station elevon_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[8]" valueReference="94" description="Wall temperature at heating station elevon_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[9]" valueReference="95" description="Wall temperature at heating station elevon_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[10]" valueReference="96" description="Wall temperature at heating station elevon_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[11]" valueReference="97" description="Wall temperature at heating station elevon_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[12]" valueReference="98" description="Wall temperature at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:side)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[13]" valueReference="99" description="Wall temperature at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:shield)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[14]" valueReference="100" description="Wall temperature at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_outer)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[15]" valueReference="101" description="Wall temperature at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_inner)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[16]" valueReference="102" description="Wall temperature at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:structure)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[17]" valueReference="103" description="Wall temperature at heating station elevon_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[18]" valueReference="104" description="Wall temperature at heating station elevon_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[19]" valueReference="105" description="Wall temperature at heating station elevon_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[20]" valueReference="106" description="Wall temperature at heating station elevon_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[21]" valueReference="107" description="Wall temperature at heating station elevon_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[22]" valueReference="108" description="Wall temperature at heating station elevon_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[23]" valueReference="109" description="Wall temperature at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:side)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[24]" valueReference="110" description="Wall temperature at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:shield)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[25]" valueReference="111" description="Wall temperature at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_outer)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[26]" valueReference="112" description="Wall temperature at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_inner)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[27]" valueReference="113" description="Wall temperature at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:structure)" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[28]" valueReference="114" description="Wall temperature at heating station elevon_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[29]" valueReference="115" description="Wall temperature at heating station elevon_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[30]" valueReference="116" description="Wall temperature at heating station elevon_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[31]" valueReference="117" description="Wall temperature at heating station elevon_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[32]" valueReference="118" description="Wall temperature at heating station elevon_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[33]" valueReference="119" description="Wall temperature at heating station elevon_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="120" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="121" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="122" description="Airspeed (the 6-DOF body's V)" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[1]" valueReference="123" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[2]" valueReference="124" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[3]" valueReference="125" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[4]" valueReference="126" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[5]" valueReference="127" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[6]" valueReference="128" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[7]" valueReference="129" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[8]" valueReference="130" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[9]" valueReference="131" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[10]" valueReference="132" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[11]" valueReference="133" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[12]" valueReference="134" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[13]" valueReference="135" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[14]" valueReference="136" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[15]" valueReference="137" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[16]" valueReference="138" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[17]" valueReference="139" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[18]" valueReference="140" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[19]" valueReference="141" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[20]" valueReference="142" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[21]" valueReference="143" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[22]" valueReference="144" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[23]" valueReference="145" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[24]" valueReference="146" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[25]" valueReference="147" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[26]" valueReference="148" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[27]" valueReference="149" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[28]" valueReference="150" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[29]" valueReference="151" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[30]" valueReference="152" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[31]" valueReference="153" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[32]" valueReference="154" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[33]" valueReference="155" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station elevon_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[1]" valueReference="156" description="Convective heat flux into the wall at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[2]" valueReference="157" description="Convective heat flux into the wall at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[3]" valueReference="158" description="Convective heat flux into the wall at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[4]" valueReference="159" description="Convective heat flux into the wall at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[5]" valueReference="160" description="Convective heat flux into the wall at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[6]" valueReference="161" description="Convective heat flux into the wall at heating station elevon_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[7]" valueReference="162" description="Convective heat flux into the wall at heating station elevon_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[8]" valueReference="163" description="Convective heat flux into the wall at heating station elevon_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[9]" valueReference="164" description="Convective heat flux into the wall at heating station elevon_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[10]" valueReference="165" description="Convective heat flux into the wall at heating station elevon_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[11]" valueReference="166" description="Convective heat flux into the wall at heating station elevon_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[12]" valueReference="167" description="Convective heat flux into the wall at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[13]" valueReference="168" description="Convective heat flux into the wall at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[14]" valueReference="169" description="Convective heat flux into the wall at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[15]" valueReference="170" description="Convective heat flux into the wall at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[16]" valueReference="171" description="Convective heat flux into the wall at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[17]" valueReference="172" description="Convective heat flux into the wall at heating station elevon_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[18]" valueReference="173" description="Convective heat flux into the wall at heating station elevon_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[19]" valueReference="174" description="Convective heat flux into the wall at heating station elevon_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[20]" valueReference="175" description="Convective heat flux into the wall at heating station elevon_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[21]" valueReference="176" description="Convective heat flux into the wall at heating station elevon_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[22]" valueReference="177" description="Convective heat flux into the wall at heating station elevon_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[23]" valueReference="178" description="Convective heat flux into the wall at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[24]" valueReference="179" description="Convective heat flux into the wall at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[25]" valueReference="180" description="Convective heat flux into the wall at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[26]" valueReference="181" description="Convective heat flux into the wall at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[27]" valueReference="182" description="Convective heat flux into the wall at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[28]" valueReference="183" description="Convective heat flux into the wall at heating station elevon_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[29]" valueReference="184" description="Convective heat flux into the wall at heating station elevon_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[30]" valueReference="185" description="Convective heat flux into the wall at heating station elevon_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[31]" valueReference="186" description="Convective heat flux into the wall at heating station elevon_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[32]" valueReference="187" description="Convective heat flux into the wall at heating station elevon_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[33]" valueReference="188" description="Convective heat flux into the wall at heating station elevon_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[1]" valueReference="189" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[2]" valueReference="190" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[3]" valueReference="191" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[4]" valueReference="192" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[5]" valueReference="193" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[6]" valueReference="194" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[7]" valueReference="195" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[8]" valueReference="196" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[9]" valueReference="197" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[10]" valueReference="198" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[11]" valueReference="199" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[12]" valueReference="200" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[13]" valueReference="201" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[14]" valueReference="202" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[15]" valueReference="203" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[16]" valueReference="204" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[17]" valueReference="205" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[18]" valueReference="206" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[19]" valueReference="207" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[20]" valueReference="208" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[21]" valueReference="209" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[22]" valueReference="210" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[23]" valueReference="211" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:side) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[24]" valueReference="212" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:shield) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[25]" valueReference="213" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[26]" valueReference="214" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[27]" valueReference="215" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:structure) (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[28]" valueReference="216" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[29]" valueReference="217" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[30]" valueReference="218" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[31]" valueReference="219" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[32]" valueReference="220" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[33]" valueReference="221" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station elevon_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[1]" valueReference="222" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:side) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[2]" valueReference="223" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:shield) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[3]" valueReference="224" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[4]" valueReference="225" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[5]" valueReference="226" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s0 (wall patch elevon_l_le_s0:structure) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[6]" valueReference="227" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[7]" valueReference="228" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[8]" valueReference="229" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[9]" valueReference="230" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[10]" valueReference="231" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[11]" valueReference="232" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[12]" valueReference="233" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:side) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[13]" valueReference="234" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:shield) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[14]" valueReference="235" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[15]" valueReference="236" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[16]" valueReference="237" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s1 (wall patch elevon_l_le_s1:structure) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[17]" valueReference="238" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[18]" valueReference="239" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[19]" valueReference="240" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[20]" valueReference="241" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[21]" valueReference="242" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[22]" valueReference="243" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[23]" valueReference="244" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:side) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[24]" valueReference="245" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:shield) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[25]" valueReference="246" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_outer) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[26]" valueReference="247" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:insulation_inner) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[27]" valueReference="248" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_le_s2 (wall patch elevon_l_le_s2:structure) (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[28]" valueReference="249" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[29]" valueReference="250" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[30]" valueReference="251" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[31]" valueReference="252" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[32]" valueReference="253" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[33]" valueReference="254" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station elevon_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="124" dependencies="4 25 46 67 88 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="4 25 46 67 89 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="4 25 46 67 90 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="4 25 46 67 91 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="4 25 46 67 92 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="5 26 47 68 93 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="6 27 48 69 94 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="7 28 49 70 95 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="8 29 50 71 96 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="9 30 51 72 97 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="10 31 52 73 98 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="11 32 53 74 99 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="11 32 53 74 100 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="11 32 53 74 101 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="11 32 53 74 102 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="11 32 53 74 103 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="12 33 54 75 104 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="13 34 55 76 105 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="14 35 56 77 106 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="15 36 57 78 107 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="16 37 58 79 108 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="17 38 59 80 109 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="18 39 60 81 110 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="18 39 60 81 111 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="18 39 60 81 112 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="18 39 60 81 113 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="18 39 60 81 114 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="19 40 61 82 115 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="20 41 62 83 116 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="21 42 63 84 117 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="22 43 64 85 118 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="23 44 65 86 119 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="24 45 66 87 120 122" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="4 25 46 67 88 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="4 25 46 67 89 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="4 25 46 67 90 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="4 25 46 67 91 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="4 25 46 67 92 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="5 26 47 68 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="6 27 48 69 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="7 28 49 70 95" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="8 29 50 71 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="9 30 51 72 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="10 31 52 73 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="11 32 53 74 99 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="11 32 53 74 100 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="11 32 53 74 101 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="11 32 53 74 102 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="11 32 53 74 103 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="12 33 54 75 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="13 34 55 76 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="14 35 56 77 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="15 36 57 78 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="16 37 58 79 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="17 38 59 80 109" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="18 39 60 81 110 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="18 39 60 81 111 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="18 39 60 81 112 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="18 39 60 81 113 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="18 39 60 81 114 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="19 40 61 82 115" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="20 41 62 83 116" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="21 42 63 84 117" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="22 43 64 85 118" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="23 44 65 86 119" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="24 45 66 87 120" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="4 25 46 67 88 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="4 25 46 67 89 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="4 25 46 67 90 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="4 25 46 67 91 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="4 25 46 67 92 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="5 26 47 68 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="6 27 48 69 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="7 28 49 70 95" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="8 29 50 71 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="9 30 51 72 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="10 31 52 73 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="11 32 53 74 99 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="11 32 53 74 100 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="11 32 53 74 101 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="11 32 53 74 102 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="11 32 53 74 103 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="12 33 54 75 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="13 34 55 76 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="14 35 56 77 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="209" dependencies="15 36 57 78 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="16 37 58 79 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="17 38 59 80 109" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="18 39 60 81 110 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="18 39 60 81 111 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="18 39 60 81 112 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="18 39 60 81 113 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="18 39 60 81 114 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="19 40 61 82 115" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="20 41 62 83 116" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="21 42 63 84 117" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="22 43 64 85 118" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="23 44 65 86 119" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="24 45 66 87 120" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies="5 26 47 68 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="229" dependencies="6 27 48 69 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="7 28 49 70 95" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="8 29 50 71 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="9 30 51 72 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="10 31 52 73 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies="12 33 54 75 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="13 34 55 76 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="14 35 56 77 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="15 36 57 78 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="16 37 58 79 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="17 38 59 80 109" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies="19 40 61 82 115" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="20 41 62 83 116" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="21 42 63 84 117" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="22 43 64 85 118" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="23 44 65 86 119" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="24 45 66 87 120" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
