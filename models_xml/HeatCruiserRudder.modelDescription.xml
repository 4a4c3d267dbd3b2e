<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HeatCruiserRudder" guid="{734f4542-5488-5b2d-21d1-5a6f9d870bfd}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+badeeb48f3de" description="Aerodynamic heating at the heating stations of the left cruiser rudder (the right one by mirror_y): Eckert reference temperature (laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, wall radiation (Klock 2017, section 2.5); station edge conditions and wall temperatures in, heat fluxes out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HeatCruiserRudder" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+badeeb48f3de" codeHash="badeeb48f3dee4d6b5b89db9253db1b15321b422a93d72f1d683fd12b993f643" bundle="hsvlib_badeeb48f3de" pythonfmu="0.7.0" dataRecipe="964fa8aad8d6b32d309dc5c72d2fc8ba5b944eca6f23d60203c023fa7dd8f67b"/>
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
    <ScalarVariable name="p_e[1]" valueReference="3" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_le_s0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="4" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="5" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="6" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="7" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="8" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="9" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="10" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_le_s1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="11" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="12" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="13" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="14" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="15" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="16" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="17" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_le_s2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="18" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="19" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="20" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="21" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="22" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="23" description="Edge pressure (the aero FMU's p_e) at heating station rudder_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="24" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_le_s0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="25" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="26" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="27" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="28" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="29" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="30" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="31" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_le_s1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="32" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="33" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="34" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="35" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="36" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="37" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="38" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_le_s2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="39" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="40" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="41" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="42" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="43" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="44" description="Edge temperature (the aero FMU's T_e) at heating station rudder_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="45" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_le_s0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="46" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="47" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="48" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="49" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="50" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="51" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="52" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_le_s1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="53" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="54" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="55" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="56" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="57" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="58" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="59" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_le_s2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="60" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="61" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="62" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="63" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="64" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="65" description="Edge Mach number (the aero FMU's M_e) at heating station rudder_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="66" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_le_s0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="67" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="68" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="69" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="70" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="71" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="72" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="73" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_le_s1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="74" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="75" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="76" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="77" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="78" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="79" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="80" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_le_s2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="81" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="82" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="83" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="84" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="85" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="86" description="Edge velocity (the aero FMU's V_e) at heating station rudder_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[1]" valueReference="87" description="Wall temperature at heating station rudder_l_le_s0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[2]" valueReference="88" description="Wall temperature at heating station rudder_l_p_s0_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[3]" valueReference="89" description="Wall temperature at heating station rudder_l_p_s0_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[4]" valueReference="90" description="Wall temperature at heating station rudder_l_p_s0_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[5]" valueReference="91" description="Wall temperature at heating station rudder_l_n_s0_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[6]" valueReference="92" description="Wall temperature at heating station rudder_l_n_s0_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[7]" valueReference="93" description="Wall temperature at heating station rudder_l_n_s0_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[8]" valueReference="94" description="Wall temperature at heating station rudder_l_le_s1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[9]" valueReference="95" description="Wall temperature at heating station rudder_l_p_s1_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[10]" valueReference="96" description="Wall temperature at heating station rudder_l_p_s1_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[11]" valueReference="97" description="Wall temperature at heating station rudder_l_p_s1_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[12]" valueReference="98" description="Wall temperature at heating station rudder_l_n_s1_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[13]" valueReference="99" description="Wall temperature at heating station rudder_l_n_s1_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[14]" valueReference="100" description="Wall temperature at heating station rudder_l_n_s1_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[15]" valueReference="101" description="Wall temperature at heating station rudder_l_le_s2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[16]" valueReference="102" description="Wall temperature at heating station rudder_l_p_s2_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[17]" valueReference="103" description="Wall temperature at heating station rudder_l_p_s2_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[18]" valueReference="104" description="Wall temperature at heating station rudder_l_p_s2_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[19]" valueReference="105" description="Wall temperature at heating station rudder_l_n_s2_c0" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[20]" valueReference="106" description="Wall temperature at heating station rudder_l_n_s2_c1" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[21]" valueReference="107" description="Wall temperature at heating station rudder_l_n_s2_c2" causality="input" variability="continuous">
      <Real start="293" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="108" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="109" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="110" description="Airspeed (the 6-DOF body's V)" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[1]" valueReference="111" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[2]" valueReference="112" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[3]" valueReference="113" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[4]" valueReference="114" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[5]" valueReference="115" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[6]" valueReference="116" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[7]" valueReference="117" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[8]" valueReference="118" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[9]" valueReference="119" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[10]" valueReference="120" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[11]" valueReference="121" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[12]" valueReference="122" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[13]" valueReference="123" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[14]" valueReference="124" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[15]" valueReference="125" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[16]" valueReference="126" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[17]" valueReference="127" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[18]" valueReference="128" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[19]" valueReference="129" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[20]" valueReference="130" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[21]" valueReference="131" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station rudder_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[1]" valueReference="132" description="Convective heat flux into the wall at heating station rudder_l_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[2]" valueReference="133" description="Convective heat flux into the wall at heating station rudder_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[3]" valueReference="134" description="Convective heat flux into the wall at heating station rudder_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[4]" valueReference="135" description="Convective heat flux into the wall at heating station rudder_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[5]" valueReference="136" description="Convective heat flux into the wall at heating station rudder_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[6]" valueReference="137" description="Convective heat flux into the wall at heating station rudder_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[7]" valueReference="138" description="Convective heat flux into the wall at heating station rudder_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[8]" valueReference="139" description="Convective heat flux into the wall at heating station rudder_l_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[9]" valueReference="140" description="Convective heat flux into the wall at heating station rudder_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[10]" valueReference="141" description="Convective heat flux into the wall at heating station rudder_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[11]" valueReference="142" description="Convective heat flux into the wall at heating station rudder_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[12]" valueReference="143" description="Convective heat flux into the wall at heating station rudder_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[13]" valueReference="144" description="Convective heat flux into the wall at heating station rudder_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[14]" valueReference="145" description="Convective heat flux into the wall at heating station rudder_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[15]" valueReference="146" description="Convective heat flux into the wall at heating station rudder_l_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[16]" valueReference="147" description="Convective heat flux into the wall at heating station rudder_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[17]" valueReference="148" description="Convective heat flux into the wall at heating station rudder_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[18]" valueReference="149" description="Convective heat flux into the wall at heating station rudder_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[19]" valueReference="150" description="Convective heat flux into the wall at heating station rudder_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[20]" valueReference="151" description="Convective heat flux into the wall at heating station rudder_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[21]" valueReference="152" description="Convective heat flux into the wall at heating station rudder_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[1]" valueReference="153" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[2]" valueReference="154" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[3]" valueReference="155" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[4]" valueReference="156" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[5]" valueReference="157" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[6]" valueReference="158" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[7]" valueReference="159" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[8]" valueReference="160" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[9]" valueReference="161" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[10]" valueReference="162" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[11]" valueReference="163" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[12]" valueReference="164" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[13]" valueReference="165" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[14]" valueReference="166" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[15]" valueReference="167" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[16]" valueReference="168" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[17]" valueReference="169" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[18]" valueReference="170" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[19]" valueReference="171" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[20]" valueReference="172" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[21]" valueReference="173" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station rudder_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[1]" valueReference="174" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[2]" valueReference="175" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[3]" valueReference="176" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[4]" valueReference="177" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[5]" valueReference="178" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[6]" valueReference="179" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[7]" valueReference="180" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[8]" valueReference="181" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[9]" valueReference="182" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[10]" valueReference="183" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[11]" valueReference="184" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[12]" valueReference="185" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[13]" valueReference="186" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[14]" valueReference="187" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[15]" valueReference="188" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[16]" valueReference="189" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[17]" valueReference="190" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[18]" valueReference="191" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[19]" valueReference="192" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[20]" valueReference="193" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[21]" valueReference="194" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station rudder_l_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="112" dependencies="4 25 46 67 88 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="5 26 47 68 89 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="6 27 48 69 90 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="7 28 49 70 91 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="8 29 50 71 92 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="9 30 51 72 93 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="10 31 52 73 94 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="11 32 53 74 95 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="12 33 54 75 96 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="13 34 55 76 97 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="14 35 56 77 98 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="15 36 57 78 99 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="16 37 58 79 100 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="17 38 59 80 101 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="18 39 60 81 102 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="19 40 61 82 103 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="20 41 62 83 104 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="21 42 63 84 105 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="22 43 64 85 106 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="23 44 65 86 107 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="24 45 66 87 108 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="4 25 46 67 88 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="5 26 47 68 89" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="6 27 48 69 90" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="7 28 49 70 91" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="8 29 50 71 92" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="9 30 51 72 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="10 31 52 73 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="11 32 53 74 95 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="12 33 54 75 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="13 34 55 76 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="14 35 56 77 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="15 36 57 78 99" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="16 37 58 79 100" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="17 38 59 80 101" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="18 39 60 81 102 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="19 40 61 82 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="20 41 62 83 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="21 42 63 84 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="22 43 64 85 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="23 44 65 86 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="24 45 66 87 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="4 25 46 67 88 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="5 26 47 68 89" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="6 27 48 69 90" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="7 28 49 70 91" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="8 29 50 71 92" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="9 30 51 72 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="10 31 52 73 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="11 32 53 74 95 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="12 33 54 75 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="13 34 55 76 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="14 35 56 77 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="15 36 57 78 99" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="16 37 58 79 100" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="17 38 59 80 101" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="18 39 60 81 102 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="19 40 61 82 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="20 41 62 83 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="21 42 63 84 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="22 43 64 85 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="23 44 65 86 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="24 45 66 87 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies="5 26 47 68 89" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="6 27 48 69 90" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="7 28 49 70 91" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="8 29 50 71 92" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="9 30 51 72 93" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="10 31 52 73 94" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies="12 33 54 75 96" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="13 34 55 76 97" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="14 35 56 77 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="15 36 57 78 99" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="16 37 58 79 100" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="17 38 59 80 101" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies="19 40 61 82 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="20 41 62 83 104" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="21 42 63 84 105" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="22 43 64 85 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="23 44 65 86 107" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="24 45 66 87 108" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
