<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="AeroCruiserBody" guid="{6f298891-e77d-4a02-956b-0d17c24c5061}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+b46d772bb807" description="Aerodynamic loads of the AFRL cruiser fuselage (forebody, aftbody, engine outer surface) in its three elastic modes: modified Newtonian, shock-expansion with the unsteady piston-theory correction, or piston theory per panel (Klock 2017, section 2.4); forces, moments, generalised forces, heating-station edge conditions.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="AeroCruiserBody" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
      <DisplayUnit name="ft" factor="3.280839895013123"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="ft/s" factor="3.280839895013123"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="hsv-cosim">
      <Build id="0.1.0+b46d772bb807" codeHash="b46d772bb8079db7a1b5ae34424b0d375349ca9309d08204b60d84ccec4b0063" bundle="hsvlib_b46d772bb807" pythonfmu="0.7.0" dataRecipe="3f70c24138deb27a33064131c0554e68dc8ee1243706342f14168b8292dc1209"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="method" valueReference="0" description="Pressure model: 0 modified Newtonian, 1 shock-expansion with the unsteady piston correction, 2 third-order piston theory" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="1" description="Ratio of specific heats of the air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4" min="1.01" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[1]" valueReference="2" description="Moment reference point and centre of the body rates, body axes (x forward from the nose, y right, z down), component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="-16.69961685823754" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[2]" valueReference="3" description="Moment reference point and centre of the body rates, body axes (x forward from the nose, y right, z down), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[3]" valueReference="4" description="Moment reference point and centre of the body rates, body axes (x forward from the nose, y right, z down), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2940665618003818" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mount_roll" valueReference="5" description="Rotation of the component about the body x axis (the same fin dataset serves every fin of a cruciform tail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mirror_y" valueReference="6" description="Mirror the component in the x-z plane (the right-hand surface from the left-hand dataset)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Mach" valueReference="7" description="Freestream Mach number (supersonic: every method here needs M &gt;= 1)" causality="input" variability="continuous">
      <Real start="6" min="1.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_inf" valueReference="8" description="Freestream static pressure" causality="input" variability="continuous">
      <Real start="3000" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_inf" valueReference="9" description="Freestream static temperature" causality="input" variability="continuous">
      <Real start="220" unit="K" min="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho_inf" valueReference="10" description="Freestream density (for the coefficients' dynamic pressure)" causality="input" variability="continuous">
      <Real start="0.05" unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="11" description="Angle of attack" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="12" description="Sideslip angle" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[1]" valueReference="13" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 31.2 m), component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-320.0" max="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[2]" valueReference="14" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 31.2 m), component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-320.0" max="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[3]" valueReference="15" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 31.2 m), component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-320.0" max="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="16" description="Amplitude of shape 1: fuselage vertical bending 1 (limit: a displacement of the component's size, 31.2 m)" causality="input" variability="continuous">
      <Real start="0" min="-2500.0" max="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="17" description="Amplitude of shape 2: fuselage torsion 1 (limit: a displacement of the component's size, 31.2 m)" causality="input" variability="continuous">
      <Real start="0" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="18" description="Amplitude of shape 3: fuselage lateral bending 1 (limit: a displacement of the component's size, 31.2 m)" causality="input" variability="continuous">
      <Real start="0" min="-2300.0" max="2300.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="19" description="Rate of shape 1 (limit: a surface speed of 10000 m/s)" causality="input" variability="continuous">
      <Real start="0" min="-820000.0" max="820000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="20" description="Rate of shape 2 (limit: a surface speed of 10000 m/s)" causality="input" variability="continuous">
      <Real start="0" min="-650000.0" max="650000.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="21" description="Rate of shape 3 (limit: a surface speed of 10000 m/s)" causality="input" variability="continuous">
      <Real start="0" min="-760000.0" max="760000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="22" description="Aerodynamic force on the component, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="23" description="Aerodynamic force on the component, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="24" description="Aerodynamic force on the component, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="25" description="Aerodynamic moment about x_ref, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="26" description="Aerodynamic moment about x_ref, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="27" description="Aerodynamic moment about x_ref, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="Q[1]" valueReference="28" description="Generalised aerodynamic force on shape 1 (Phi^T F)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[2]" valueReference="29" description="Generalised aerodynamic force on shape 2 (Phi^T F)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[3]" valueReference="30" description="Generalised aerodynamic force on shape 3 (Phi^T F)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL" valueReference="31" description="Lift coefficient (wind axes, reference area s_ref)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD" valueReference="32" description="Drag coefficient (wind axes)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CY" valueReference="33" description="Side-force coefficient (wind axes)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cl" valueReference="34" description="Rolling-moment coefficient about x_ref (reference span)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cm" valueReference="35" description="Pitching-moment coefficient about x_ref (reference length)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cn" valueReference="36" description="Yawing-moment coefficient about x_ref (reference span)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_e[1]" valueReference="37" description="Edge pressure at heating station nose_le_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="38" description="Edge pressure at heating station nose_le_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="39" description="Edge pressure at heating station nose_le_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="40" description="Edge pressure at heating station nose_le_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="41" description="Edge pressure at heating station fore_up_x0_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="42" description="Edge pressure at heating station fore_up_x0_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="43" description="Edge pressure at heating station fore_up_x0_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="44" description="Edge pressure at heating station fore_up_x0_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="45" description="Edge pressure at heating station fore_up_x1_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="46" description="Edge pressure at heating station fore_up_x1_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="47" description="Edge pressure at heating station fore_up_x1_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="48" description="Edge pressure at heating station fore_up_x1_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="49" description="Edge pressure at heating station fore_up_x2_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="50" description="Edge pressure at heating station fore_up_x2_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="51" description="Edge pressure at heating station fore_up_x2_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="52" description="Edge pressure at heating station fore_up_x2_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="53" description="Edge pressure at heating station fore_up_x3_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="54" description="Edge pressure at heating station fore_up_x3_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="55" description="Edge pressure at heating station fore_up_x3_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="56" description="Edge pressure at heating station fore_up_x3_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="57" description="Edge pressure at heating station fore_up_x4_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[22]" valueReference="58" description="Edge pressure at heating station fore_up_x4_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[23]" valueReference="59" description="Edge pressure at heating station fore_up_x4_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[24]" valueReference="60" description="Edge pressure at heating station fore_up_x4_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[25]" valueReference="61" description="Edge pressure at heating station fore_up_x5_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[26]" valueReference="62" description="Edge pressure at heating station fore_up_x5_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[27]" valueReference="63" description="Edge pressure at heating station fore_up_x5_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[28]" valueReference="64" description="Edge pressure at heating station fore_up_x5_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[29]" valueReference="65" description="Edge pressure at heating station fore_up_x6_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[30]" valueReference="66" description="Edge pressure at heating station fore_up_x6_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[31]" valueReference="67" description="Edge pressure at heating station fore_up_x6_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[32]" valueReference="68" description="Edge pressure at heating station fore_up_x6_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[33]" valueReference="69" description="Edge pressure at heating station fore_up_x7_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[34]" valueReference="70" description="Edge pressure at heating station fore_up_x7_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[35]" valueReference="71" description="Edge pressure at heating station fore_up_x7_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[36]" valueReference="72" description="Edge pressure at heating station fore_up_x7_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[37]" valueReference="73" description="Edge pressure at heating station fore_lo_x0_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[38]" valueReference="74" description="Edge pressure at heating station fore_lo_x0_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[39]" valueReference="75" description="Edge pressure at heating station fore_lo_x0_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[40]" valueReference="76" description="Edge pressure at heating station fore_lo_x0_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[41]" valueReference="77" description="Edge pressure at heating station fore_lo_x1_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[42]" valueReference="78" description="Edge pressure at heating station fore_lo_x1_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[43]" valueReference="79" description="Edge pressure at heating station fore_lo_x1_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[44]" valueReference="80" description="Edge pressure at heating station fore_lo_x1_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[45]" valueReference="81" description="Edge pressure at heating station fore_lo_x2_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[46]" valueReference="82" description="Edge pressure at heating station fore_lo_x2_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[47]" valueReference="83" description="Edge pressure at heating station fore_lo_x2_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[48]" valueReference="84" description="Edge pressure at heating station fore_lo_x2_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[49]" valueReference="85" description="Edge pressure at heating station fore_lo_x3_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[50]" valueReference="86" description="Edge pressure at heating station fore_lo_x3_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[51]" valueReference="87" description="Edge pressure at heating station fore_lo_x3_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[52]" valueReference="88" description="Edge pressure at heating station fore_lo_x3_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[53]" valueReference="89" description="Edge pressure at heating station fore_lo_x4_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[54]" valueReference="90" description="Edge pressure at heating station fore_lo_x4_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[55]" valueReference="91" description="Edge pressure at heating station fore_lo_x4_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[56]" valueReference="92" description="Edge pressure at heating station fore_lo_x4_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[57]" valueReference="93" description="Edge pressure at heating station fore_lo_x5_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[58]" valueReference="94" description="Edge pressure at heating station fore_lo_x5_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[59]" valueReference="95" description="Edge pressure at heating station fore_lo_x5_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[60]" valueReference="96" description="Edge pressure at heating station fore_lo_x5_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[61]" valueReference="97" description="Edge pressure at heating station aft_up_x0_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[62]" valueReference="98" description="Edge pressure at heating station aft_up_x0_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[63]" valueReference="99" description="Edge pressure at heating station aft_up_x0_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[64]" valueReference="100" description="Edge pressure at heating station aft_up_x0_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[65]" valueReference="101" description="Edge pressure at heating station aft_up_x1_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[66]" valueReference="102" description="Edge pressure at heating station aft_up_x1_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[67]" valueReference="103" description="Edge pressure at heating station aft_up_x1_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[68]" valueReference="104" description="Edge pressure at heating station aft_up_x1_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[69]" valueReference="105" description="Edge pressure at heating station aft_up_x2_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[70]" valueReference="106" description="Edge pressure at heating station aft_up_x2_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[71]" valueReference="107" description="Edge pressure at heating station aft_up_x2_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[72]" valueReference="108" description="Edge pressure at heating station aft_up_x2_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[73]" valueReference="109" description="Edge pressure at heating station aft_up_x3_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[74]" valueReference="110" description="Edge pressure at heating station aft_up_x3_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[75]" valueReference="111" description="Edge pressure at heating station aft_up_x3_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[76]" valueReference="112" description="Edge pressure at heating station aft_up_x3_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[77]" valueReference="113" description="Edge pressure at heating station aft_up_x4_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[78]" valueReference="114" description="Edge pressure at heating station aft_up_x4_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[79]" valueReference="115" description="Edge pressure at heating station aft_up_x4_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[80]" valueReference="116" description="Edge pressure at heating station aft_up_x4_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[81]" valueReference="117" description="Edge pressure at heating station aft_up_x5_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[82]" valueReference="118" description="Edge pressure at heating station aft_up_x5_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[83]" valueReference="119" description="Edge pressure at heating station aft_up_x5_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[84]" valueReference="120" description="Edge pressure at heating station aft_up_x5_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[85]" valueReference="121" description="Edge pressure at heating station cowl_x0_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[86]" valueReference="122" description="Edge pressure at heating station cowl_x0_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[87]" valueReference="123" description="Edge pressure at heating station cowl_x0_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[88]" valueReference="124" description="Edge pressure at heating station cowl_x0_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[89]" valueReference="125" description="Edge pressure at heating station cowl_x1_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[90]" valueReference="126" description="Edge pressure at heating station cowl_x1_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[91]" valueReference="127" description="Edge pressure at heating station cowl_x1_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[92]" valueReference="128" description="Edge pressure at heating station cowl_x1_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[93]" valueReference="129" description="Edge pressure at heating station cowl_x2_e0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[94]" valueReference="130" description="Edge pressure at heating station cowl_x2_e1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[95]" valueReference="131" description="Edge pressure at heating station cowl_x2_e2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[96]" valueReference="132" description="Edge pressure at heating station cowl_x2_e3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[97]" valueReference="133" description="Edge pressure at heating station side_r_x0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[98]" valueReference="134" description="Edge pressure at heating station side_r_x1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[99]" valueReference="135" description="Edge pressure at heating station side_r_x2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[100]" valueReference="136" description="Edge pressure at heating station side_r_x3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[101]" valueReference="137" description="Edge pressure at heating station side_r_x4" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[102]" valueReference="138" description="Edge pressure at heating station side_r_x5" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[103]" valueReference="139" description="Edge pressure at heating station side_r_x6" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[104]" valueReference="140" description="Edge pressure at heating station side_r_x7" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[105]" valueReference="141" description="Edge pressure at heating station engine_side_r_x0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[106]" valueReference="142" description="Edge pressure at heating station engine_side_r_x1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[107]" valueReference="143" description="Edge pressure at heating station side_l_x0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[108]" valueReference="144" description="Edge pressure at heating station side_l_x1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[109]" valueReference="145" description="Edge pressure at heating station side_l_x2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[110]" valueReference="146" description="Edge pressure at heating station side_l_x3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[111]" valueReference="147" description="Edge pressure at heating station side_l_x4" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[112]" valueReference="148" description="Edge pressure at heating station side_l_x5" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[113]" valueReference="149" description="Edge pressure at heating station side_l_x6" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[114]" valueReference="150" description="Edge pressure at heating station side_l_x7" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[115]" valueReference="151" description="Edge pressure at heating station engine_side_l_x0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[116]" valueReference="152" description="Edge pressure at heating station engine_side_l_x1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="153" description="Edge temperature at heating station nose_le_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="154" description="Edge temperature at heating station nose_le_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="155" description="Edge temperature at heating station nose_le_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="156" description="Edge temperature at heating station nose_le_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="157" description="Edge temperature at heating station fore_up_x0_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="158" description="Edge temperature at heating station fore_up_x0_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="159" description="Edge temperature at heating station fore_up_x0_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="160" description="Edge temperature at heating station fore_up_x0_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="161" description="Edge temperature at heating station fore_up_x1_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="162" description="Edge temperature at heating station fore_up_x1_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="163" description="Edge temperature at heating station fore_up_x1_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="164" description="Edge temperature at heating station fore_up_x1_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="165" description="Edge temperature at heating station fore_up_x2_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="166" description="Edge temperature at heating station fore_up_x2_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="167" description="Edge temperature at heating station fore_up_x2_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="168" description="Edge temperature at heating station fore_up_x2_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="169" description="Edge temperature at heating station fore_up_x3_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="170" description="Edge temperature at heating station fore_up_x3_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="171" description="Edge temperature at heating station fore_up_x3_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="172" description="Edge temperature at heating station fore_up_x3_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="173" description="Edge temperature at heating station fore_up_x4_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[22]" valueReference="174" description="Edge temperature at heating station fore_up_x4_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[23]" valueReference="175" description="Edge temperature at heating station fore_up_x4_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[24]" valueReference="176" description="Edge temperature at heating station fore_up_x4_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[25]" valueReference="177" description="Edge temperature at heating station fore_up_x5_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[26]" valueReference="178" description="Edge temperature at heating station fore_up_x5_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[27]" valueReference="179" description="Edge temperature at heating station fore_up_x5_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[28]" valueReference="180" description="Edge temperature at heating station fore_up_x5_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[29]" valueReference="181" description="Edge temperature at heating station fore_up_x6_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[30]" valueReference="182" description="Edge temperature at heating station fore_up_x6_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[31]" valueReference="183" description="Edge temperature at heating station fore_up_x6_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[32]" valueReference="184" description="Edge temperature at heating station fore_up_x6_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[33]" valueReference="185" description="Edge temperature at heating station fore_up_x7_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[34]" valueReference="186" description="Edge temperature at heating station fore_up_x7_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[35]" valueReference="187" description="Edge temperature at heating station fore_up_x7_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[36]" valueReference="188" description="Edge temperature at heating station fore_up_x7_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[37]" valueReference="189" description="Edge temperature at heating station fore_lo_x0_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[38]" valueReference="190" description="Edge temperature at heating station fore_lo_x0_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[39]" valueReference="191" description="Edge temperature at heating station fore_lo_x0_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[40]" valueReference="192" description="Edge temperature at heating station fore_lo_x0_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[41]" valueReference="193" description="Edge temperature at heating station fore_lo_x1_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[42]" valueReference="194" description="Edge temperature at heating station fore_lo_x1_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[43]" valueReference="195" description="Edge temperature at heating station fore_lo_x1_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[44]" valueReference="196" description="Edge temperature at heating station fore_lo_x1_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[45]" valueReference="197" description="Edge temperature at heating station fore_lo_x2_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[46]" valueReference="198" description="Edge temperature at heating station fore_lo_x2_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[47]" valueReference="199" description="Edge temperature at heating station fore_lo_x2_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[48]" valueReference="200" description="Edge temperature at heating station fore_lo_x2_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[49]" valueReference="201" description="Edge temperature at heating station fore_lo_x3_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[50]" valueReference="202" description="Edge temperature at heating station fore_lo_x3_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[51]" valueReference="203" description="Edge temperature at heating station fore_lo_x3_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[52]" valueReference="204" description="Edge temperature at heating station fore_lo_x3_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[53]" valueReference="205" description="Edge temperature at heating station fore_lo_x4_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[54]" valueReference="206" description="Edge temperature at heating station fore_lo_x4_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[55]" valueReference="207" description="Edge temperature at heating station fore_lo_x4_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[56]" valueReference="208" description="Edge temperature at heating station fore_lo_x4_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[57]" valueReference="209" description="Edge temperature at heating station fore_lo_x5_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[58]" valueReference="210" description="Edge temperature at heating station fore_lo_x5_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[59]" valueReference="211" description="Edge temperature at heating station fore_lo_x5_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[60]" valueReference="212" description="Edge temperature at heating station fore_lo_x5_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[61]" valueReference="213" description="Edge temperature at heating station aft_up_x0_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[62]" valueReference="214" description="Edge temperature at heating station aft_up_x0_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[63]" valueReference="215" description="Edge temperature at heating station aft_up_x0_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[64]" valueReference="216" description="Edge temperature at heating station aft_up_x0_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[65]" valueReference="217" description="Edge temperature at heating station aft_up_x1_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[66]" valueReference="218" description="Edge temperature at heating station aft_up_x1_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[67]" valueReference="219" description="Edge temperature at heating station aft_up_x1_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[68]" valueReference="220" description="Edge temperature at heating station aft_up_x1_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[69]" valueReference="221" description="Edge temperature at heating station aft_up_x2_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[70]" valueReference="222" description="Edge temperature at heating station aft_up_x2_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[71]" valueReference="223" description="Edge temperature at heating station aft_up_x2_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[72]" valueReference="224" description="Edge temperature at heating station aft_up_x2_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[73]" valueReference="225" description="Edge temperature at heating station aft_up_x3_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[74]" valueReference="226" description="Edge temperature at heating station aft_up_x3_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[75]" valueReference="227" description="Edge temperature at heating station aft_up_x3_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[76]" valueReference="228" description="Edge temperature at heating station aft_up_x3_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[77]" valueReference="229" description="Edge temperature at heating station aft_up_x4_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[78]" valueReference="230" description="Edge temperature at heating station aft_up_x4_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[79]" valueReference="231" description="Edge temperature at heating station aft_up_x4_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[80]" valueReference="232" description="Edge temperature at heating station aft_up_x4_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[81]" valueReference="233" description="Edge temperature at heating station aft_up_x5_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[82]" valueReference="234" description="Edge temperature at heating station aft_up_x5_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[83]" valueReference="235" description="Edge temperature at heating station aft_up_x5_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[84]" valueReference="236" description="Edge temperature at heating station aft_up_x5_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[85]" valueReference="237" description="Edge temperature at heating station cowl_x0_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[86]" valueReference="238" description="Edge temperature at heating station cowl_x0_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[87]" valueReference="239" description="Edge temperature at heating station cowl_x0_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[88]" valueReference="240" description="Edge temperature at heating station cowl_x0_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[89]" valueReference="241" description="Edge temperature at heating station cowl_x1_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[90]" valueReference="242" description="Edge temperature at heating station cowl_x1_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[91]" valueReference="243" description="Edge temperature at heating station cowl_x1_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[92]" valueReference="244" description="Edge temperature at heating station cowl_x1_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[93]" valueReference="245" description="Edge temperature at heating station cowl_x2_e0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[94]" valueReference="246" description="Edge temperature at heating station cowl_x2_e1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[95]" valueReference="247" description="Edge temperature at heating station cowl_x2_e2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[96]" valueReference="248" description="Edge temperature at heating station cowl_x2_e3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[97]" valueReference="249" description="Edge temperature at heating station side_r_x0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[98]" valueReference="250" description="Edge temperature at heating station side_r_x1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[99]" valueReference="251" description="Edge temperature at heating station side_r_x2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[100]" valueReference="252" description="Edge temperature at heating station side_r_x3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[101]" valueReference="253" description="Edge temperature at heating station side_r_x4" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[102]" valueReference="254" description="Edge temperature at heating station side_r_x5" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[103]" valueReference="255" description="Edge temperature at heating station side_r_x6" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[104]" valueReference="256" description="Edge temperature at heating station side_r_x7" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[105]" valueReference="257" description="Edge temperature at heating station engine_side_r_x0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[106]" valueReference="258" description="Edge temperature at heating station engine_side_r_x1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[107]" valueReference="259" description="Edge temperature at heating station side_l_x0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[108]" valueReference="260" description="Edge temperature at heating station side_l_x1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[109]" valueReference="261" description="Edge temperature at heating station side_l_x2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[110]" valueReference="262" description="Edge temperature at heating station side_l_x3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[111]" valueReference="263" description="Edge temperature at heating station side_l_x4" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[112]" valueReference="264" description="Edge temperature at heating station side_l_x5" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[113]" valueReference="265" description="Edge temperature at heating station side_l_x6" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[114]" valueReference="266" description="Edge temperature at heating station side_l_x7" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[115]" valueReference="267" description="Edge temperature at heating station engine_side_l_x0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[116]" valueReference="268" description="Edge temperature at heating station engine_side_l_x1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="269" description="Edge Mach number at heating station nose_le_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="270" description="Edge Mach number at heating station nose_le_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="271" description="Edge Mach number at heating station nose_le_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="272" description="Edge Mach number at heating station nose_le_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="273" description="Edge Mach number at heating station fore_up_x0_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="274" description="Edge Mach number at heating station fore_up_x0_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="275" description="Edge Mach number at heating station fore_up_x0_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="276" description="Edge Mach number at heating station fore_up_x0_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="277" description="Edge Mach number at heating station fore_up_x1_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="278" description="Edge Mach number at heating station fore_up_x1_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="279" description="Edge Mach number at heating station fore_up_x1_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="280" description="Edge Mach number at heating station fore_up_x1_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="281" description="Edge Mach number at heating station fore_up_x2_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="282" description="Edge Mach number at heating station fore_up_x2_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="283" description="Edge Mach number at heating station fore_up_x2_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="284" description="Edge Mach number at heating station fore_up_x2_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="285" description="Edge Mach number at heating station fore_up_x3_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="286" description="Edge Mach number at heating station fore_up_x3_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="287" description="Edge Mach number at heating station fore_up_x3_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="288" description="Edge Mach number at heating station fore_up_x3_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="289" description="Edge Mach number at heating station fore_up_x4_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[22]" valueReference="290" description="Edge Mach number at heating station fore_up_x4_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[23]" valueReference="291" description="Edge Mach number at heating station fore_up_x4_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[24]" valueReference="292" description="Edge Mach number at heating station fore_up_x4_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[25]" valueReference="293" description="Edge Mach number at heating station fore_up_x5_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[26]" valueReference="294" description="Edge Mach number at heating station fore_up_x5_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[27]" valueReference="295" description="Edge Mach number at heating station fore_up_x5_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[28]" valueReference="296" description="Edge Mach number at heating station fore_up_x5_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[29]" valueReference="297" description="Edge Mach number at heating station fore_up_x6_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[30]" valueReference="298" description="Edge Mach number at heating station fore_up_x6_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[31]" valueReference="299" description="Edge Mach number at heating station fore_up_x6_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[32]" valueReference="300" description="Edge Mach number at heating station fore_up_x6_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[33]" valueReference="301" description="Edge Mach number at heating station fore_up_x7_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[34]" valueReference="302" description="Edge Mach number at heating station fore_up_x7_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[35]" valueReference="303" description="Edge Mach number at heating station fore_up_x7_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[36]" valueReference="304" description="Edge Mach number at heating station fore_up_x7_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[37]" valueReference="305" description="Edge Mach number at heating station fore_lo_x0_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[38]" valueReference="306" description="Edge Mach number at heating station fore_lo_x0_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[39]" valueReference="307" description="Edge Mach number at heating station fore_lo_x0_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[40]" valueReference="308" description="Edge Mach number at heating station fore_lo_x0_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[41]" valueReference="309" description="Edge Mach number at heating station fore_lo_x1_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[42]" valueReference="310" description="Edge Mach number at heating station fore_lo_x1_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[43]" valueReference="311" description="Edge Mach number at heating station fore_lo_x1_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[44]" valueReference="312" description="Edge Mach number at heating station fore_lo_x1_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[45]" valueReference="313" description="Edge Mach number at heating station fore_lo_x2_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[46]" valueReference="314" description="Edge Mach number at heating station fore_lo_x2_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[47]" valueReference="315" description="Edge Mach number at heating station fore_lo_x2_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[48]" valueReference="316" description="Edge Mach number at heating station fore_lo_x2_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[49]" valueReference="317" description="Edge Mach number at heating station fore_lo_x3_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[50]" valueReference="318" description="Edge Mach number at heating station fore_lo_x3_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[51]" valueReference="319" description="Edge Mach number at heating station fore_lo_x3_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[52]" valueReference="320" description="Edge Mach number at heating station fore_lo_x3_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[53]" valueReference="321" description="Edge Mach number at heating station fore_lo_x4_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[54]" valueReference="322" description="Edge Mach number at heating station fore_lo_x4_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[55]" valueReference="323" description="Edge Mach number at heating station fore_lo_x4_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[56]" valueReference="324" description="Edge Mach number at heating station fore_lo_x4_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[57]" valueReference="325" description="Edge Mach number at heating station fore_lo_x5_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[58]" valueReference="326" description="Edge Mach number at heating station fore_lo_x5_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[59]" valueReference="327" description="Edge Mach number at heating station fore_lo_x5_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[60]" valueReference="328" description="Edge Mach number at heating station fore_lo_x5_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[61]" valueReference="329" description="Edge Mach number at heating station aft_up_x0_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[62]" valueReference="330" description="Edge Mach number at heating station aft_up_x0_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[63]" valueReference="331" description="Edge Mach number at heating station aft_up_x0_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[64]" valueReference="332" description="Edge Mach number at heating station aft_up_x0_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[65]" valueReference="333" description="Edge Mach number at heating station aft_up_x1_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[66]" valueReference="334" description="Edge Mach number at heating station aft_up_x1_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[67]" valueReference="335" description="Edge Mach number at heating station aft_up_x1_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[68]" valueReference="336" description="Edge Mach number at heating station aft_up_x1_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[69]" valueReference="337" description="Edge Mach number at heating station aft_up_x2_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[70]" valueReference="338" description="Edge Mach number at heating station aft_up_x2_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[71]" valueReference="339" description="Edge Mach number at heating station aft_up_x2_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[72]" valueReference="340" description="Edge Mach number at heating station aft_up_x2_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[73]" valueReference="341" description="Edge Mach number at heating station aft_up_x3_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[74]" valueReference="342" description="Edge Mach number at heating station aft_up_x3_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[75]" valueReference="343" description="Edge Mach number at heating station aft_up_x3_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[76]" valueReference="344" description="Edge Mach number at heating station aft_up_x3_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[77]" valueReference="345" description="Edge Mach number at heating station aft_up_x4_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[78]" valueReference="346" description="Edge Mach number at heating station aft_up_x4_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[79]" valueReference="347" description="Edge Mach number at heating station aft_up_x4_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[80]" valueReference="348" description="Edge Mach number at heating station aft_up_x4_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[81]" valueReference="349" description="Edge Mach number at heating station aft_up_x5_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[82]" valueReference="350" description="Edge Mach number at heating station aft_up_x5_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[83]" valueReference="351" description="Edge Mach number at heating station aft_up_x5_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[84]" valueReference="352" description="Edge Mach number at heating station aft_up_x5_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[85]" valueReference="353" description="Edge Mach number at heating station cowl_x0_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[86]" valueReference="354" description="Edge Mach number at heating station cowl_x0_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[87]" valueReference="355" description="Edge Mach number at heating station cowl_x0_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[88]" valueReference="356" description="Edge Mach number at heating station cowl_x0_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[89]" valueReference="357" description="Edge Mach number at heating station cowl_x1_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[90]" valueReference="358" description="Edge Mach number at heating station cowl_x1_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[91]" valueReference="359" description="Edge Mach number at heating station cowl_x1_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[92]" valueReference="360" description="Edge Mach number at heating station cowl_x1_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[93]" valueReference="361" description="Edge Mach number at heating station cowl_x2_e0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[94]" valueReference="362" description="Edge Mach number at heating station cowl_x2_e1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[95]" valueReference="363" description="Edge Mach number at heating station cowl_x2_e2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[96]" valueReference="364" description="Edge Mach number at heating station cowl_x2_e3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[97]" valueReference="365" description="Edge Mach number at heating station side_r_x0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[98]" valueReference="366" description="Edge Mach number at heating station side_r_x1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[99]" valueReference="367" description="Edge Mach number at heating station side_r_x2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[100]" valueReference="368" description="Edge Mach number at heating station side_r_x3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[101]" valueReference="369" description="Edge Mach number at heating station side_r_x4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[102]" valueReference="370" description="Edge Mach number at heating station side_r_x5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[103]" valueReference="371" description="Edge Mach number at heating station side_r_x6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[104]" valueReference="372" description="Edge Mach number at heating station side_r_x7" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[105]" valueReference="373" description="Edge Mach number at heating station engine_side_r_x0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[106]" valueReference="374" description="Edge Mach number at heating station engine_side_r_x1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[107]" valueReference="375" description="Edge Mach number at heating station side_l_x0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[108]" valueReference="376" description="Edge Mach number at heating station side_l_x1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[109]" valueReference="377" description="Edge Mach number at heating station side_l_x2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[110]" valueReference="378" description="Edge Mach number at heating station side_l_x3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[111]" valueReference="379" description="Edge Mach number at heating station side_l_x4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[112]" valueReference="380" description="Edge Mach number at heating station side_l_x5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[113]" valueReference="381" description="Edge Mach number at heating station side_l_x6" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[114]" valueReference="382" description="Edge Mach number at heating station side_l_x7" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[115]" valueReference="383" description="Edge Mach number at heating station engine_side_l_x0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[116]" valueReference="384" description="Edge Mach number at heating station engine_side_l_x1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="385" description="Edge velocity at heating station nose_le_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="386" description="Edge velocity at heating station nose_le_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="387" description="Edge velocity at heating station nose_le_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="388" description="Edge velocity at heating station nose_le_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="389" description="Edge velocity at heating station fore_up_x0_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="390" description="Edge velocity at heating station fore_up_x0_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="391" description="Edge velocity at heating station fore_up_x0_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="392" description="Edge velocity at heating station fore_up_x0_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="393" description="Edge velocity at heating station fore_up_x1_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="394" description="Edge velocity at heating station fore_up_x1_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="395" description="Edge velocity at heating station fore_up_x1_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="396" description="Edge velocity at heating station fore_up_x1_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="397" description="Edge velocity at heating station fore_up_x2_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="398" description="Edge velocity at heating station fore_up_x2_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="399" description="Edge velocity at heating station fore_up_x2_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="400" description="Edge velocity at heating station fore_up_x2_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="401" description="Edge velocity at heating station fore_up_x3_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="402" description="Edge velocity at heating station fore_up_x3_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="403" description="Edge velocity at heating station fore_up_x3_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="404" description="Edge velocity at heating station fore_up_x3_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="405" description="Edge velocity at heating station fore_up_x4_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[22]" valueReference="406" description="Edge velocity at heating station fore_up_x4_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[23]" valueReference="407" description="Edge velocity at heating station fore_up_x4_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[24]" valueReference="408" description="Edge velocity at heating station fore_up_x4_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[25]" valueReference="409" description="Edge velocity at heating station fore_up_x5_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[26]" valueReference="410" description="Edge velocity at heating station fore_up_x5_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[27]" valueReference="411" description="Edge velocity at heating station fore_up_x5_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[28]" valueReference="412" description="Edge velocity at heating station fore_up_x5_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[29]" valueReference="413" description="Edge velocity at heating station fore_up_x6_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[30]" valueReference="414" description="Edge velocity at heating station fore_up_x6_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[31]" valueReference="415" description="Edge velocity at heating station fore_up_x6_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[32]" valueReference="416" description="Edge velocity at heating station fore_up_x6_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[33]" valueReference="417" description="Edge velocity at heating station fore_up_x7_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[34]" valueReference="418" description="Edge velocity at heating station fore_up_x7_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[35]" valueReference="419" description="Edge velocity at heating station fore_up_x7_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[36]" valueReference="420" description="Edge velocity at heating station fore_up_x7_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[37]" valueReference="421" description="Edge velocity at heating station fore_lo_x0_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[38]" valueReference="422" description="Edge velocity at heating station fore_lo_x0_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[39]" valueReference="423" description="Edge velocity at heating station fore_lo_x0_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[40]" valueReference="424" description="Edge velocity at heating station fore_lo_x0_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[41]" valueReference="425" description="Edge velocity at heating station fore_lo_x1_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[42]" valueReference="426" description="Edge velocity at heating station fore_lo_x1_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[43]" valueReference="427" description="Edge velocity at heating station fore_lo_x1_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[44]" valueReference="428" description="Edge velocity at heating station fore_lo_x1_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[45]" valueReference="429" description="Edge velocity at heating station fore_lo_x2_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[46]" valueReference="430" description="Edge velocity at heating station fore_lo_x2_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[47]" valueReference="431" description="Edge velocity at heating station fore_lo_x2_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[48]" valueReference="432" description="Edge velocity at heating station fore_lo_x2_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[49]" valueReference="433" description="Edge velocity at heating station fore_lo_x3_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[50]" valueReference="434" description="Edge velocity at heating station fore_lo_x3_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[51]" valueReference="435" description="Edge velocity at heating station fore_lo_x3_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[52]" valueReference="436" description="Edge velocity at heating station fore_lo_x3_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[53]" valueReference="437" description="Edge velocity at heating station fore_lo_x4_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[54]" valueReference="438" description="Edge velocity at heating station fore_lo_x4_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[55]" valueReference="439" description="Edge velocity at heating station fore_lo_x4_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[56]" valueReference="440" description="Edge velocity at heating station fore_lo_x4_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[57]" valueReference="441" description="Edge velocity at heating station fore_lo_x5_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[58]" valueReference="442" description="Edge velocity at heating station fore_lo_x5_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[59]" valueReference="443" description="Edge velocity at heating station fore_lo_x5_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[60]" valueReference="444" description="Edge velocity at heating station fore_lo_x5_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[61]" valueReference="445" description="Edge velocity at heating station aft_up_x0_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[62]" valueReference="446" description="Edge velocity at heating station aft_up_x0_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[63]" valueReference="447" description="Edge velocity at heating station aft_up_x0_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[64]" valueReference="448" description="Edge velocity at heating station aft_up_x0_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[65]" valueReference="449" description="Edge velocity at heating station aft_up_x1_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[66]" valueReference="450" description="Edge velocity at heating station aft_up_x1_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[67]" valueReference="451" description="Edge velocity at heating station aft_up_x1_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[68]" valueReference="452" description="Edge velocity at heating station aft_up_x1_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[69]" valueReference="453" description="Edge velocity at heating station aft_up_x2_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[70]" valueReference="454" description="Edge velocity at heating station aft_up_x2_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[71]" valueReference="455" description="Edge velocity at heating station aft_up_x2_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[72]" valueReference="456" description="Edge velocity at heating station aft_up_x2_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[73]" valueReference="457" description="Edge velocity at heating station aft_up_x3_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[74]" valueReference="458" description="Edge velocity at heating station aft_up_x3_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[75]" valueReference="459" description="Edge velocity at heating station aft_up_x3_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[76]" valueReference="460" description="Edge velocity at heating station aft_up_x3_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[77]" valueReference="461" description="Edge velocity at heating station aft_up_x4_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[78]" valueReference="462" description="Edge velocity at heating station aft_up_x4_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[79]" valueReference="463" description="Edge velocity at heating station aft_up_x4_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[80]" valueReference="464" description="Edge velocity at heating station aft_up_x4_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[81]" valueReference="465" description="Edge velocity at heating station aft_up_x5_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[82]" valueReference="466" description="Edge velocity at heating station aft_up_x5_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[83]" valueReference="467" description="Edge velocity at heating station aft_up_x5_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[84]" valueReference="468" description="Edge velocity at heating station aft_up_x5_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[85]" valueReference="469" description="Edge velocity at heating station cowl_x0_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[86]" valueReference="470" description="Edge velocity at heating station cowl_x0_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[87]" valueReference="471" description="Edge velocity at heating station cowl_x0_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[88]" valueReference="472" description="Edge velocity at heating station cowl_x0_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[89]" valueReference="473" description="Edge velocity at heating station cowl_x1_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[90]" valueReference="474" description="Edge velocity at heating station cowl_x1_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[91]" valueReference="475" description="Edge velocity at heating station cowl_x1_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[92]" valueReference="476" description="Edge velocity at heating station cowl_x1_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[93]" valueReference="477" description="Edge velocity at heating station cowl_x2_e0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[94]" valueReference="478" description="Edge velocity at heating station cowl_x2_e1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[95]" valueReference="479" description="Edge velocity at heating station cowl_x2_e2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[96]" valueReference="480" description="Edge velocity at heating station cowl_x2_e3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[97]" valueReference="481" description="Edge velocity at heating station side_r_x0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[98]" valueReference="482" description="Edge velocity at heating station side_r_x1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[99]" valueReference="483" description="Edge velocity at heating station side_r_x2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[100]" valueReference="484" description="Edge velocity at heating station side_r_x3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[101]" valueReference="485" description="Edge velocity at heating station side_r_x4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[102]" valueReference="486" description="Edge velocity at heating station side_r_x5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[103]" valueReference="487" description="Edge velocity at heating station side_r_x6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[104]" valueReference="488" description="Edge velocity at heating station side_r_x7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[105]" valueReference="489" description="Edge velocity at heating station engine_side_r_x0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[106]" valueReference="490" description="Edge velocity at heating station engine_side_r_x1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[107]" valueReference="491" description="Edge velocity at heating station side_l_x0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[108]" valueReference="492" description="Edge velocity at heating station side_l_x1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[109]" valueReference="493" description="Edge velocity at heating station side_l_x2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[110]" valueReference="494" description="Edge velocity at heating station side_l_x3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[111]" valueReference="495" description="Edge velocity at heating station side_l_x4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[112]" valueReference="496" description="Edge velocity at heating station side_l_x5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[113]" valueReference="497" description="Edge velocity at heating station side_l_x6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[114]" valueReference="498" description="Edge velocity at heating station side_l_x7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[115]" valueReference="499" description="Edge velocity at heating station engine_side_l_x0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[116]" valueReference="500" description="Edge velocity at heating station engine_side_l_x1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="23" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="209" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="224" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="227" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="229" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="294" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="295" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="296" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="297" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="298" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="301" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="304" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="305" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="307" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="311" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="314" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="315" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="316" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="317" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="318" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="319" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="320" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="321" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="322" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="323" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="331" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="332" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="333" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="334" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="335" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="336" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="337" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="338" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="339" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="340" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="341" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="342" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="343" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="344" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="345" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="346" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="347" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="349" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="350" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="351" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="352" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="353" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="354" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="370" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="371" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="372" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="373" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="374" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="375" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="376" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="377" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="378" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="379" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="380" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="381" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="382" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="383" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="384" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="385" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="386" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="387" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="388" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="389" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="390" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="391" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="392" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="393" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="394" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="395" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="396" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="397" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="398" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="399" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="400" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="401" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="402" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="403" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="404" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="405" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="406" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="407" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="408" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="409" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="412" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="414" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="415" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="416" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="417" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="418" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="419" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="420" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="421" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="422" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="423" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="424" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="425" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="426" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="427" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="428" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="429" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="430" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="431" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="435" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="436" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="437" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="438" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="439" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="440" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="441" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="442" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="443" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="444" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="445" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="446" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="447" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="448" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="449" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="450" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="451" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="452" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="453" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="454" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="455" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="456" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="457" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="458" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="495" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
