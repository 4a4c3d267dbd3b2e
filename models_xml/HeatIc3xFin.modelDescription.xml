<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HeatIc3xFin" guid="{ab885b27-2b27-6dda-3ef5-874f12e9ef32}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+badeeb48f3de" description="Aerodynamic heating at the heating stations of the one IC3X all-movable fin (fin 1; the others by mount_roll): Eckert reference temperature (laminar/turbulent), Fay-Riddell stagnation point and swept leading edges, wall radiation (Klock 2017, section 2.5); station edge conditions and wall temperatures in, heat fluxes out.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HeatIc3xFin" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+badeeb48f3de" codeHash="badeeb48f3dee4d6b5b89db9253db1b15321b422a93d72f1d683fd12b993f643" bundle="hsvlib_badeeb48f3de" pythonfmu="0.7.0" dataRecipe="307d4a7e7248432cde38803f9fb6aa2f4b431f361fc2714448e25543468ba32b"/>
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
    <ScalarVariable name="p_e[1]" valueReference="3" description="Edge pressure (the aero FMU's p_e) at heating station fin1_le_s0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="4" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="5" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="6" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="7" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s0_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="8" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s0_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="9" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s0_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="10" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s0_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="11" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s0_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="12" description="Edge pressure (the aero FMU's p_e) at heating station fin1_le_s1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="13" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="14" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="15" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="16" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s1_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="17" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s1_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="18" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s1_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="19" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s1_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="20" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s1_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="21" description="Edge pressure (the aero FMU's p_e) at heating station fin1_le_s2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="22" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="23" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[22]" valueReference="24" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[23]" valueReference="25" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s2_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[24]" valueReference="26" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s2_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[25]" valueReference="27" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s2_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[26]" valueReference="28" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s2_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[27]" valueReference="29" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s2_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[28]" valueReference="30" description="Edge pressure (the aero FMU's p_e) at heating station fin1_le_s3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[29]" valueReference="31" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s3_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[30]" valueReference="32" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s3_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[31]" valueReference="33" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s3_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[32]" valueReference="34" description="Edge pressure (the aero FMU's p_e) at heating station fin1_p_s3_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[33]" valueReference="35" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s3_c0" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[34]" valueReference="36" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s3_c1" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[35]" valueReference="37" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s3_c2" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[36]" valueReference="38" description="Edge pressure (the aero FMU's p_e) at heating station fin1_n_s3_c3" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="39" description="Edge temperature (the aero FMU's T_e) at heating station fin1_le_s0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="40" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="41" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="42" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="43" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s0_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="44" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s0_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="45" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s0_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="46" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s0_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="47" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s0_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="48" description="Edge temperature (the aero FMU's T_e) at heating station fin1_le_s1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="49" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="50" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="51" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="52" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s1_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="53" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s1_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="54" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s1_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="55" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s1_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="56" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s1_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="57" description="Edge temperature (the aero FMU's T_e) at heating station fin1_le_s2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="58" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="59" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[22]" valueReference="60" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[23]" valueReference="61" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s2_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[24]" valueReference="62" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s2_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[25]" valueReference="63" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s2_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[26]" valueReference="64" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s2_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[27]" valueReference="65" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s2_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[28]" valueReference="66" description="Edge temperature (the aero FMU's T_e) at heating station fin1_le_s3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[29]" valueReference="67" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s3_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[30]" valueReference="68" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s3_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[31]" valueReference="69" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s3_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[32]" valueReference="70" description="Edge temperature (the aero FMU's T_e) at heating station fin1_p_s3_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[33]" valueReference="71" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s3_c0" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[34]" valueReference="72" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s3_c1" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[35]" valueReference="73" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s3_c2" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[36]" valueReference="74" description="Edge temperature (the aero FMU's T_e) at heating station fin1_n_s3_c3" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="75" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_le_s0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="76" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="77" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="78" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="79" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s0_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="80" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s0_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="81" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s0_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="82" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s0_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="83" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s0_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="84" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_le_s1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="85" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="86" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="87" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="88" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s1_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="89" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s1_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="90" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s1_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="91" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s1_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="92" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s1_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="93" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_le_s2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="94" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="95" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[22]" valueReference="96" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[23]" valueReference="97" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s2_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[24]" valueReference="98" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s2_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[25]" valueReference="99" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s2_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[26]" valueReference="100" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s2_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[27]" valueReference="101" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s2_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[28]" valueReference="102" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_le_s3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[29]" valueReference="103" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s3_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[30]" valueReference="104" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s3_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[31]" valueReference="105" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s3_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[32]" valueReference="106" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_p_s3_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[33]" valueReference="107" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s3_c0" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[34]" valueReference="108" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s3_c1" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[35]" valueReference="109" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s3_c2" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[36]" valueReference="110" description="Edge Mach number (the aero FMU's M_e) at heating station fin1_n_s3_c3" causality="input" variability="continuous">
      <Real start="6" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="111" description="Edge velocity (the aero FMU's V_e) at heating station fin1_le_s0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="112" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="113" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="114" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="115" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s0_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="116" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s0_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="117" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s0_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="118" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s0_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="119" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s0_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="120" description="Edge velocity (the aero FMU's V_e) at heating station fin1_le_s1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="121" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="122" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="123" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="124" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s1_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="125" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s1_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="126" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s1_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="127" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s1_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="128" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s1_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="129" description="Edge velocity (the aero FMU's V_e) at heating station fin1_le_s2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="130" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="131" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[22]" valueReference="132" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[23]" valueReference="133" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s2_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[24]" valueReference="134" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s2_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[25]" valueReference="135" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s2_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[26]" valueReference="136" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s2_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[27]" valueReference="137" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s2_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[28]" valueReference="138" description="Edge velocity (the aero FMU's V_e) at heating station fin1_le_s3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[29]" valueReference="139" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s3_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[30]" valueReference="140" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s3_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[31]" valueReference="141" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s3_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[32]" valueReference="142" description="Edge velocity (the aero FMU's V_e) at heating station fin1_p_s3_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[33]" valueReference="143" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s3_c0" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[34]" valueReference="144" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s3_c1" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[35]" valueReference="145" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s3_c2" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[36]" valueReference="146" description="Edge velocity (the aero FMU's V_e) at heating station fin1_n_s3_c3" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[1]" valueReference="147" description="Wall temperature at heating station fin1_le_s0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[2]" valueReference="148" description="Wall temperature at heating station fin1_p_s0_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[3]" valueReference="149" description="Wall temperature at heating station fin1_p_s0_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[4]" valueReference="150" description="Wall temperature at heating station fin1_p_s0_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[5]" valueReference="151" description="Wall temperature at heating station fin1_p_s0_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[6]" valueReference="152" description="Wall temperature at heating station fin1_n_s0_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[7]" valueReference="153" description="Wall temperature at heating station fin1_n_s0_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[8]" valueReference="154" description="Wall temperature at heating station fin1_n_s0_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[9]" valueReference="155" description="Wall temperature at heating station fin1_n_s0_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[10]" valueReference="156" description="Wall temperature at heating station fin1_le_s1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[11]" valueReference="157" description="Wall temperature at heating station fin1_p_s1_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[12]" valueReference="158" description="Wall temperature at heating station fin1_p_s1_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[13]" valueReference="159" description="Wall temperature at heating station fin1_p_s1_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[14]" valueReference="160" description="Wall temperature at heating station fin1_p_s1_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[15]" valueReference="161" description="Wall temperature at heating station fin1_n_s1_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[16]" valueReference="162" description="Wall temperature at heating station fin1_n_s1_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[17]" valueReference="163" description="Wall temperature at heating station fin1_n_s1_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[18]" valueReference="164" description="Wall temperature at heating station fin1_n_s1_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[19]" valueReference="165" description="Wall temperature at heating station fin1_le_s2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[20]" valueReference="166" description="Wall temperature at heating station fin1_p_s2_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[21]" valueReference="167" description="Wall temperature at heating station fin1_p_s2_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[22]" valueReference="168" description="Wall temperature at heating station fin1_p_s2_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[23]" valueReference="169" description="Wall temperature at heating station fin1_p_s2_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[24]" valueReference="170" description="Wall temperature at heating station fin1_n_s2_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[25]" valueReference="171" description="Wall temperature at heating station fin1_n_s2_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[26]" valueReference="172" description="Wall temperature at heating station fin1_n_s2_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[27]" valueReference="173" description="Wall temperature at heating station fin1_n_s2_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[28]" valueReference="174" description="Wall temperature at heating station fin1_le_s3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[29]" valueReference="175" description="Wall temperature at heating station fin1_p_s3_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[30]" valueReference="176" description="Wall temperature at heating station fin1_p_s3_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[31]" valueReference="177" description="Wall temperature at heating station fin1_p_s3_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[32]" valueReference="178" description="Wall temperature at heating station fin1_p_s3_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[33]" valueReference="179" description="Wall temperature at heating station fin1_n_s3_c0" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[34]" valueReference="180" description="Wall temperature at heating station fin1_n_s3_c1" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[35]" valueReference="181" description="Wall temperature at heating station fin1_n_s3_c2" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_w[36]" valueReference="182" description="Wall temperature at heating station fin1_n_s3_c3" causality="input" variability="continuous">
      <Real start="238" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="183" description="Freestream static pressure (the 6-DOF body's p_inf)" causality="input" variability="continuous">
      <Real start="3168" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="184" description="Freestream static temperature (the 6-DOF body's T_inf)" causality="input" variability="continuous">
      <Real start="218.9" unit="K" min="1.0" max="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="185" description="Airspeed (the 6-DOF body's V)" causality="input" variability="continuous">
      <Real start="1779.6" unit="m/s" min="0.0" max="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[1]" valueReference="186" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[2]" valueReference="187" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[3]" valueReference="188" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[4]" valueReference="189" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[5]" valueReference="190" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[6]" valueReference="191" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[7]" valueReference="192" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[8]" valueReference="193" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[9]" valueReference="194" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[10]" valueReference="195" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[11]" valueReference="196" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[12]" valueReference="197" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[13]" valueReference="198" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[14]" valueReference="199" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[15]" valueReference="200" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[16]" valueReference="201" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[17]" valueReference="202" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[18]" valueReference="203" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[19]" valueReference="204" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[20]" valueReference="205" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[21]" valueReference="206" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[22]" valueReference="207" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[23]" valueReference="208" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[24]" valueReference="209" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[25]" valueReference="210" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[26]" valueReference="211" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[27]" valueReference="212" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[28]" valueReference="213" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_le_s3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[29]" valueReference="214" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[30]" valueReference="215" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[31]" valueReference="216" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[32]" valueReference="217" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_p_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[33]" valueReference="218" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[34]" valueReference="219" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[35]" valueReference="220" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_w[36]" valueReference="221" description="Net heat flux into the wall (convection minus radiation eps sigma (T_w^4 - T_inf^4)) at heating station fin1_n_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[1]" valueReference="222" description="Convective heat flux into the wall at heating station fin1_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[2]" valueReference="223" description="Convective heat flux into the wall at heating station fin1_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[3]" valueReference="224" description="Convective heat flux into the wall at heating station fin1_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[4]" valueReference="225" description="Convective heat flux into the wall at heating station fin1_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[5]" valueReference="226" description="Convective heat flux into the wall at heating station fin1_p_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[6]" valueReference="227" description="Convective heat flux into the wall at heating station fin1_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[7]" valueReference="228" description="Convective heat flux into the wall at heating station fin1_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[8]" valueReference="229" description="Convective heat flux into the wall at heating station fin1_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[9]" valueReference="230" description="Convective heat flux into the wall at heating station fin1_n_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[10]" valueReference="231" description="Convective heat flux into the wall at heating station fin1_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[11]" valueReference="232" description="Convective heat flux into the wall at heating station fin1_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[12]" valueReference="233" description="Convective heat flux into the wall at heating station fin1_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[13]" valueReference="234" description="Convective heat flux into the wall at heating station fin1_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[14]" valueReference="235" description="Convective heat flux into the wall at heating station fin1_p_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[15]" valueReference="236" description="Convective heat flux into the wall at heating station fin1_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[16]" valueReference="237" description="Convective heat flux into the wall at heating station fin1_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[17]" valueReference="238" description="Convective heat flux into the wall at heating station fin1_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[18]" valueReference="239" description="Convective heat flux into the wall at heating station fin1_n_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[19]" valueReference="240" description="Convective heat flux into the wall at heating station fin1_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[20]" valueReference="241" description="Convective heat flux into the wall at heating station fin1_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[21]" valueReference="242" description="Convective heat flux into the wall at heating station fin1_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[22]" valueReference="243" description="Convective heat flux into the wall at heating station fin1_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[23]" valueReference="244" description="Convective heat flux into the wall at heating station fin1_p_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[24]" valueReference="245" description="Convective heat flux into the wall at heating station fin1_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[25]" valueReference="246" description="Convective heat flux into the wall at heating station fin1_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[26]" valueReference="247" description="Convective heat flux into the wall at heating station fin1_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[27]" valueReference="248" description="Convective heat flux into the wall at heating station fin1_n_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[28]" valueReference="249" description="Convective heat flux into the wall at heating station fin1_le_s3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[29]" valueReference="250" description="Convective heat flux into the wall at heating station fin1_p_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[30]" valueReference="251" description="Convective heat flux into the wall at heating station fin1_p_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[31]" valueReference="252" description="Convective heat flux into the wall at heating station fin1_p_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[32]" valueReference="253" description="Convective heat flux into the wall at heating station fin1_p_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[33]" valueReference="254" description="Convective heat flux into the wall at heating station fin1_n_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[34]" valueReference="255" description="Convective heat flux into the wall at heating station fin1_n_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[35]" valueReference="256" description="Convective heat flux into the wall at heating station fin1_n_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="q_conv[36]" valueReference="257" description="Convective heat flux into the wall at heating station fin1_n_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="W/m2"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[1]" valueReference="258" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[2]" valueReference="259" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[3]" valueReference="260" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[4]" valueReference="261" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[5]" valueReference="262" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[6]" valueReference="263" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[7]" valueReference="264" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[8]" valueReference="265" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[9]" valueReference="266" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s0_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[10]" valueReference="267" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[11]" valueReference="268" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[12]" valueReference="269" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[13]" valueReference="270" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[14]" valueReference="271" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[15]" valueReference="272" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[16]" valueReference="273" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[17]" valueReference="274" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[18]" valueReference="275" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s1_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[19]" valueReference="276" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[20]" valueReference="277" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[21]" valueReference="278" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[22]" valueReference="279" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[23]" valueReference="280" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[24]" valueReference="281" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[25]" valueReference="282" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[26]" valueReference="283" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[27]" valueReference="284" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s2_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[28]" valueReference="285" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_le_s3 (leading_edge)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[29]" valueReference="286" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[30]" valueReference="287" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[31]" valueReference="288" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[32]" valueReference="289" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_p_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[33]" valueReference="290" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s3_c0 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[34]" valueReference="291" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s3_c1 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[35]" valueReference="292" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s3_c2 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw[36]" valueReference="293" description="Adiabatic wall temperature of the convective model (recovery temperature; total temperature at a stagnation point) at heating station fin1_n_s3_c3 (surface)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[1]" valueReference="294" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_le_s0 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[2]" valueReference="295" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[3]" valueReference="296" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[4]" valueReference="297" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[5]" valueReference="298" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s0_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[6]" valueReference="299" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s0_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[7]" valueReference="300" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s0_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[8]" valueReference="301" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s0_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[9]" valueReference="302" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s0_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[10]" valueReference="303" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_le_s1 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[11]" valueReference="304" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[12]" valueReference="305" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[13]" valueReference="306" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[14]" valueReference="307" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s1_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[15]" valueReference="308" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s1_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[16]" valueReference="309" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s1_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[17]" valueReference="310" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s1_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[18]" valueReference="311" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s1_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[19]" valueReference="312" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_le_s2 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[20]" valueReference="313" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[21]" valueReference="314" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[22]" valueReference="315" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[23]" valueReference="316" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s2_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[24]" valueReference="317" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s2_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[25]" valueReference="318" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s2_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[26]" valueReference="319" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s2_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[27]" valueReference="320" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s2_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[28]" valueReference="321" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_le_s3 (leading_edge)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[29]" valueReference="322" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s3_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[30]" valueReference="323" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s3_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[31]" valueReference="324" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s3_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[32]" valueReference="325" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_p_s3_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[33]" valueReference="326" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s3_c0 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[34]" valueReference="327" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s3_c1 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[35]" valueReference="328" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s3_c2 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bl_state[36]" valueReference="329" description="Boundary-layer state: 1 turbulent, 0 laminar, -1 no attached layer (stagnation point, leading edge, separated flow) at heating station fin1_n_s3_c3 (surface)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="187" dependencies="4 40 76 112 148 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="5 41 77 113 149 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="6 42 78 114 150 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="7 43 79 115 151 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="8 44 80 116 152 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="9 45 81 117 153 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="10 46 82 118 154 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="11 47 83 119 155 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="12 48 84 120 156 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="13 49 85 121 157 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="14 50 86 122 158 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="15 51 87 123 159 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="16 52 88 124 160 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="17 53 89 125 161 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="18 54 90 126 162 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="19 55 91 127 163 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="20 56 92 128 164 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="21 57 93 129 165 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="22 58 94 130 166 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="23 59 95 131 167 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="24 60 96 132 168 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="25 61 97 133 169 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="209" dependencies="26 62 98 134 170 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="27 63 99 135 171 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="28 64 100 136 172 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="29 65 101 137 173 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="30 66 102 138 174 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="31 67 103 139 175 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="32 68 104 140 176 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="33 69 105 141 177 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="34 70 106 142 178 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="35 71 107 143 179 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="36 72 108 144 180 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="37 73 109 145 181 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="38 74 110 146 182 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="39 75 111 147 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="4 40 76 112 148 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="224" dependencies="5 41 77 113 149" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="6 42 78 114 150" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="7 43 79 115 151" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="227" dependencies="8 44 80 116 152" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="9 45 81 117 153" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="229" dependencies="10 46 82 118 154" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="11 47 83 119 155" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="12 48 84 120 156" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="13 49 85 121 157 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="14 50 86 122 158" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies="15 51 87 123 159" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="16 52 88 124 160" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="17 53 89 125 161" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="18 54 90 126 162" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="19 55 91 127 163" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="20 56 92 128 164" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="21 57 93 129 165" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="22 58 94 130 166 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="23 59 95 131 167" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="24 60 96 132 168" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="25 61 97 133 169" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="26 62 98 134 170" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="27 63 99 135 171" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="28 64 100 136 172" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="29 65 101 137 173" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="30 66 102 138 174" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="31 67 103 139 175 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="32 68 104 140 176" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="33 69 105 141 177" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="34 70 106 142 178" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="35 71 107 143 179" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="36 72 108 144 180" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="37 73 109 145 181" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="38 74 110 146 182" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="39 75 111 147 183" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="4 40 76 112 148 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="5 41 77 113 149" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="6 42 78 114 150" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="7 43 79 115 151" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="8 44 80 116 152" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="9 45 81 117 153" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="10 46 82 118 154" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="11 47 83 119 155" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="12 48 84 120 156" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="13 49 85 121 157 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="14 50 86 122 158" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="15 51 87 123 159" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="16 52 88 124 160" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="17 53 89 125 161" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="18 54 90 126 162" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="19 55 91 127 163" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="20 56 92 128 164" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="21 57 93 129 165" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="22 58 94 130 166 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="23 59 95 131 167" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="24 60 96 132 168" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="25 61 97 133 169" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="26 62 98 134 170" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="27 63 99 135 171" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="28 64 100 136 172" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="29 65 101 137 173" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="30 66 102 138 174" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="31 67 103 139 175 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="32 68 104 140 176" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="33 69 105 141 177" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="34 70 106 142 178" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="35 71 107 143 179" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="36 72 108 144 180" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="37 73 109 145 181" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="38 74 110 146 182" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="294" dependencies="39 75 111 147 183" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies="5 41 77 113 149" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="297" dependencies="6 42 78 114 150" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="298" dependencies="7 43 79 115 151" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="8 44 80 116 152" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="9 45 81 117 153" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="301" dependencies="10 46 82 118 154" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="11 47 83 119 155" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="12 48 84 120 156" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies="14 50 86 122 158" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="15 51 87 123 159" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="307" dependencies="16 52 88 124 160" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="17 53 89 125 161" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="18 54 90 126 162" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="19 55 91 127 163" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="311" dependencies="20 56 92 128 164" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="21 57 93 129 165" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies="23 59 95 131 167" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="315" dependencies="24 60 96 132 168" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="316" dependencies="25 61 97 133 169" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="317" dependencies="26 62 98 134 170" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="318" dependencies="27 63 99 135 171" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="319" dependencies="28 64 100 136 172" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="320" dependencies="29 65 101 137 173" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="321" dependencies="30 66 102 138 174" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies="32 68 104 140 176" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="33 69 105 141 177" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="34 70 106 142 178" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="35 71 107 143 179" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="36 72 108 144 180" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="37 73 109 145 181" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="38 74 110 146 182" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="39 75 111 147 183" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
