<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="AeroIc3xVehicle" guid="{5f187980-be16-f7c4-1695-41aacf6aebd9}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+b46d772bb807" description="Aerodynamic loads of the the whole IC3X, rigid, for monolithic runs: modified Newtonian, shock-expansion with the unsteady piston-theory correction, or piston theory per panel (Klock 2017, section 2.4); forces, moments, generalised forces, heating-station edge conditions.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="AeroIc3xVehicle" canNotUseMemoryManagementFunctions="true"/>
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
      <Build id="0.1.0+b46d772bb807" codeHash="b46d772bb8079db7a1b5ae34424b0d375349ca9309d08204b60d84ccec4b0063" bundle="hsvlib_b46d772bb807" pythonfmu="0.7.0" dataRecipe="dd3948ab52d399547002ba8f031859d377ac8ab1e0e3ed548f2ae435e1dfb4bb"/>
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
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[2]" valueReference="3" description="Moment reference point and centre of the body rates, body axes (x forward from the nose, y right, z down), component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[3]" valueReference="4" description="Moment reference point and centre of the body rates, body axes (x forward from the nose, y right, z down), component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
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
    <ScalarVariable name="omega_b[1]" valueReference="13" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 3.66 m), component 1" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-2700.0" max="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[2]" valueReference="14" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 3.66 m), component 2" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-2700.0" max="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_b[3]" valueReference="15" description="Body rates p, q, r (body axes), about x_ref (limit: 10000 m/s over the component's size 3.66 m), component 3" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-2700.0" max="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[1]" valueReference="16" description="Deflection of fin1 about its hinge line (right-handed)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="delta[2]" valueReference="17" description="Deflection of fin2 about its hinge line (right-handed)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="delta[3]" valueReference="18" description="Deflection of fin3 about its hinge line (right-handed)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="delta[4]" valueReference="19" description="Deflection of fin4 about its hinge line (right-handed)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[1]" valueReference="20" description="Deflection rate of fin1 (limit: a surface speed of 10000 m/s at its farthest point, 0.518 m from the hinge line)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-19000.0" max="19000.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[2]" valueReference="21" description="Deflection rate of fin2 (limit: a surface speed of 10000 m/s at its farthest point, 0.518 m from the hinge line)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-19000.0" max="19000.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[3]" valueReference="22" description="Deflection rate of fin3 (limit: a surface speed of 10000 m/s at its farthest point, 0.518 m from the hinge line)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-19000.0" max="19000.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_dot[4]" valueReference="23" description="Deflection rate of fin4 (limit: a surface speed of 10000 m/s at its farthest point, 0.518 m from the hinge line)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" displayUnit="deg/s" min="-19000.0" max="19000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="24" description="Aerodynamic force on the component, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="25" description="Aerodynamic force on the component, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="26" description="Aerodynamic force on the component, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="27" description="Aerodynamic moment about x_ref, body axes, component 1" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="28" description="Aerodynamic moment about x_ref, body axes, component 2" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="29" description="Aerodynamic moment about x_ref, body axes, component 3" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment[1]" valueReference="30" description="Aerodynamic moment of fin1 about its hinge line" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment[2]" valueReference="31" description="Aerodynamic moment of fin2 about its hinge line" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment[3]" valueReference="32" description="Aerodynamic moment of fin3 about its hinge line" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_moment[4]" valueReference="33" description="Aerodynamic moment of fin4 about its hinge line" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="CL" valueReference="34" description="Lift coefficient (wind axes, reference area s_ref)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD" valueReference="35" description="Drag coefficient (wind axes)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CY" valueReference="36" description="Side-force coefficient (wind axes)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cl" valueReference="37" description="Rolling-moment coefficient about x_ref (reference span)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cm" valueReference="38" description="Pitching-moment coefficient about x_ref (reference length)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Cn" valueReference="39" description="Yawing-moment coefficient about x_ref (reference span)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="p_e[1]" valueReference="40" description="Edge pressure at heating station stagnation" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[2]" valueReference="41" description="Edge pressure at heating station nose_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[3]" valueReference="42" description="Edge pressure at heating station nose_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[4]" valueReference="43" description="Edge pressure at heating station nose_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[5]" valueReference="44" description="Edge pressure at heating station nose_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[6]" valueReference="45" description="Edge pressure at heating station nose_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[7]" valueReference="46" description="Edge pressure at heating station nose_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[8]" valueReference="47" description="Edge pressure at heating station nose_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[9]" valueReference="48" description="Edge pressure at heating station nose_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[10]" valueReference="49" description="Edge pressure at heating station body_x00_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[11]" valueReference="50" description="Edge pressure at heating station body_x00_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[12]" valueReference="51" description="Edge pressure at heating station body_x00_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[13]" valueReference="52" description="Edge pressure at heating station body_x00_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[14]" valueReference="53" description="Edge pressure at heating station body_x00_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[15]" valueReference="54" description="Edge pressure at heating station body_x00_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[16]" valueReference="55" description="Edge pressure at heating station body_x00_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[17]" valueReference="56" description="Edge pressure at heating station body_x00_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[18]" valueReference="57" description="Edge pressure at heating station body_x01_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[19]" valueReference="58" description="Edge pressure at heating station body_x01_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[20]" valueReference="59" description="Edge pressure at heating station body_x01_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[21]" valueReference="60" description="Edge pressure at heating station body_x01_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[22]" valueReference="61" description="Edge pressure at heating station body_x01_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[23]" valueReference="62" description="Edge pressure at heating station body_x01_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[24]" valueReference="63" description="Edge pressure at heating station body_x01_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[25]" valueReference="64" description="Edge pressure at heating station body_x01_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[26]" valueReference="65" description="Edge pressure at heating station body_x02_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[27]" valueReference="66" description="Edge pressure at heating station body_x02_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[28]" valueReference="67" description="Edge pressure at heating station body_x02_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[29]" valueReference="68" description="Edge pressure at heating station body_x02_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[30]" valueReference="69" description="Edge pressure at heating station body_x02_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[31]" valueReference="70" description="Edge pressure at heating station body_x02_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[32]" valueReference="71" description="Edge pressure at heating station body_x02_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[33]" valueReference="72" description="Edge pressure at heating station body_x02_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[34]" valueReference="73" description="Edge pressure at heating station body_x03_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[35]" valueReference="74" description="Edge pressure at heating station body_x03_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[36]" valueReference="75" description="Edge pressure at heating station body_x03_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[37]" valueReference="76" description="Edge pressure at heating station body_x03_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[38]" valueReference="77" description="Edge pressure at heating station body_x03_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[39]" valueReference="78" description="Edge pressure at heating station body_x03_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[40]" valueReference="79" description="Edge pressure at heating station body_x03_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[41]" valueReference="80" description="Edge pressure at heating station body_x03_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[42]" valueReference="81" description="Edge pressure at heating station body_x04_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[43]" valueReference="82" description="Edge pressure at heating station body_x04_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[44]" valueReference="83" description="Edge pressure at heating station body_x04_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[45]" valueReference="84" description="Edge pressure at heating station body_x04_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[46]" valueReference="85" description="Edge pressure at heating station body_x04_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[47]" valueReference="86" description="Edge pressure at heating station body_x04_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[48]" valueReference="87" description="Edge pressure at heating station body_x04_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[49]" valueReference="88" description="Edge pressure at heating station body_x04_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[50]" valueReference="89" description="Edge pressure at heating station body_x05_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[51]" valueReference="90" description="Edge pressure at heating station body_x05_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[52]" valueReference="91" description="Edge pressure at heating station body_x05_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[53]" valueReference="92" description="Edge pressure at heating station body_x05_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[54]" valueReference="93" description="Edge pressure at heating station body_x05_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[55]" valueReference="94" description="Edge pressure at heating station body_x05_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[56]" valueReference="95" description="Edge pressure at heating station body_x05_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[57]" valueReference="96" description="Edge pressure at heating station body_x05_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[58]" valueReference="97" description="Edge pressure at heating station body_x06_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[59]" valueReference="98" description="Edge pressure at heating station body_x06_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[60]" valueReference="99" description="Edge pressure at heating station body_x06_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[61]" valueReference="100" description="Edge pressure at heating station body_x06_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[62]" valueReference="101" description="Edge pressure at heating station body_x06_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[63]" valueReference="102" description="Edge pressure at heating station body_x06_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[64]" valueReference="103" description="Edge pressure at heating station body_x06_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[65]" valueReference="104" description="Edge pressure at heating station body_x06_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[66]" valueReference="105" description="Edge pressure at heating station body_x07_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[67]" valueReference="106" description="Edge pressure at heating station body_x07_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[68]" valueReference="107" description="Edge pressure at heating station body_x07_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[69]" valueReference="108" description="Edge pressure at heating station body_x07_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[70]" valueReference="109" description="Edge pressure at heating station body_x07_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[71]" valueReference="110" description="Edge pressure at heating station body_x07_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[72]" valueReference="111" description="Edge pressure at heating station body_x07_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[73]" valueReference="112" description="Edge pressure at heating station body_x07_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[74]" valueReference="113" description="Edge pressure at heating station body_x08_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[75]" valueReference="114" description="Edge pressure at heating station body_x08_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[76]" valueReference="115" description="Edge pressure at heating station body_x08_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[77]" valueReference="116" description="Edge pressure at heating station body_x08_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[78]" valueReference="117" description="Edge pressure at heating station body_x08_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[79]" valueReference="118" description="Edge pressure at heating station body_x08_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[80]" valueReference="119" description="Edge pressure at heating station body_x08_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[81]" valueReference="120" description="Edge pressure at heating station body_x08_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[82]" valueReference="121" description="Edge pressure at heating station body_x09_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[83]" valueReference="122" description="Edge pressure at heating station body_x09_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[84]" valueReference="123" description="Edge pressure at heating station body_x09_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[85]" valueReference="124" description="Edge pressure at heating station body_x09_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[86]" valueReference="125" description="Edge pressure at heating station body_x09_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[87]" valueReference="126" description="Edge pressure at heating station body_x09_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[88]" valueReference="127" description="Edge pressure at heating station body_x09_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[89]" valueReference="128" description="Edge pressure at heating station body_x09_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[90]" valueReference="129" description="Edge pressure at heating station body_x10_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[91]" valueReference="130" description="Edge pressure at heating station body_x10_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[92]" valueReference="131" description="Edge pressure at heating station body_x10_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[93]" valueReference="132" description="Edge pressure at heating station body_x10_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[94]" valueReference="133" description="Edge pressure at heating station body_x10_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[95]" valueReference="134" description="Edge pressure at heating station body_x10_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[96]" valueReference="135" description="Edge pressure at heating station body_x10_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[97]" valueReference="136" description="Edge pressure at heating station body_x10_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[98]" valueReference="137" description="Edge pressure at heating station body_x11_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[99]" valueReference="138" description="Edge pressure at heating station body_x11_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[100]" valueReference="139" description="Edge pressure at heating station body_x11_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[101]" valueReference="140" description="Edge pressure at heating station body_x11_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[102]" valueReference="141" description="Edge pressure at heating station body_x11_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[103]" valueReference="142" description="Edge pressure at heating station body_x11_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[104]" valueReference="143" description="Edge pressure at heating station body_x11_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[105]" valueReference="144" description="Edge pressure at heating station body_x11_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[106]" valueReference="145" description="Edge pressure at heating station body_x12_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[107]" valueReference="146" description="Edge pressure at heating station body_x12_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[108]" valueReference="147" description="Edge pressure at heating station body_x12_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[109]" valueReference="148" description="Edge pressure at heating station body_x12_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[110]" valueReference="149" description="Edge pressure at heating station body_x12_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[111]" valueReference="150" description="Edge pressure at heating station body_x12_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[112]" valueReference="151" description="Edge pressure at heating station body_x12_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[113]" valueReference="152" description="Edge pressure at heating station body_x12_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[114]" valueReference="153" description="Edge pressure at heating station body_x13_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[115]" valueReference="154" description="Edge pressure at heating station body_x13_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[116]" valueReference="155" description="Edge pressure at heating station body_x13_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[117]" valueReference="156" description="Edge pressure at heating station body_x13_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[118]" valueReference="157" description="Edge pressure at heating station body_x13_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[119]" valueReference="158" description="Edge pressure at heating station body_x13_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[120]" valueReference="159" description="Edge pressure at heating station body_x13_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[121]" valueReference="160" description="Edge pressure at heating station body_x13_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[122]" valueReference="161" description="Edge pressure at heating station body_x14_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[123]" valueReference="162" description="Edge pressure at heating station body_x14_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[124]" valueReference="163" description="Edge pressure at heating station body_x14_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[125]" valueReference="164" description="Edge pressure at heating station body_x14_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[126]" valueReference="165" description="Edge pressure at heating station body_x14_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[127]" valueReference="166" description="Edge pressure at heating station body_x14_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[128]" valueReference="167" description="Edge pressure at heating station body_x14_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[129]" valueReference="168" description="Edge pressure at heating station body_x14_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[130]" valueReference="169" description="Edge pressure at heating station body_x15_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[131]" valueReference="170" description="Edge pressure at heating station body_x15_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[132]" valueReference="171" description="Edge pressure at heating station body_x15_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[133]" valueReference="172" description="Edge pressure at heating station body_x15_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[134]" valueReference="173" description="Edge pressure at heating station body_x15_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[135]" valueReference="174" description="Edge pressure at heating station body_x15_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[136]" valueReference="175" description="Edge pressure at heating station body_x15_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[137]" valueReference="176" description="Edge pressure at heating station body_x15_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[138]" valueReference="177" description="Edge pressure at heating station body_x16_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[139]" valueReference="178" description="Edge pressure at heating station body_x16_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[140]" valueReference="179" description="Edge pressure at heating station body_x16_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[141]" valueReference="180" description="Edge pressure at heating station body_x16_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[142]" valueReference="181" description="Edge pressure at heating station body_x16_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[143]" valueReference="182" description="Edge pressure at heating station body_x16_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[144]" valueReference="183" description="Edge pressure at heating station body_x16_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[145]" valueReference="184" description="Edge pressure at heating station body_x16_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[146]" valueReference="185" description="Edge pressure at heating station body_x17_p022" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[147]" valueReference="186" description="Edge pressure at heating station body_x17_p067" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[148]" valueReference="187" description="Edge pressure at heating station body_x17_p112" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[149]" valueReference="188" description="Edge pressure at heating station body_x17_p157" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[150]" valueReference="189" description="Edge pressure at heating station body_x17_p202" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[151]" valueReference="190" description="Edge pressure at heating station body_x17_p247" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[152]" valueReference="191" description="Edge pressure at heating station body_x17_p292" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[153]" valueReference="192" description="Edge pressure at heating station body_x17_p337" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[154]" valueReference="193" description="Edge pressure at heating station fin1_le_s0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[155]" valueReference="194" description="Edge pressure at heating station fin1_p_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[156]" valueReference="195" description="Edge pressure at heating station fin1_p_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[157]" valueReference="196" description="Edge pressure at heating station fin1_p_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[158]" valueReference="197" description="Edge pressure at heating station fin1_p_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[159]" valueReference="198" description="Edge pressure at heating station fin1_n_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[160]" valueReference="199" description="Edge pressure at heating station fin1_n_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[161]" valueReference="200" description="Edge pressure at heating station fin1_n_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[162]" valueReference="201" description="Edge pressure at heating station fin1_n_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[163]" valueReference="202" description="Edge pressure at heating station fin1_le_s1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[164]" valueReference="203" description="Edge pressure at heating station fin1_p_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[165]" valueReference="204" description="Edge pressure at heating station fin1_p_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[166]" valueReference="205" description="Edge pressure at heating station fin1_p_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[167]" valueReference="206" description="Edge pressure at heating station fin1_p_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[168]" valueReference="207" description="Edge pressure at heating station fin1_n_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[169]" valueReference="208" description="Edge pressure at heating station fin1_n_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[170]" valueReference="209" description="Edge pressure at heating station fin1_n_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[171]" valueReference="210" description="Edge pressure at heating station fin1_n_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[172]" valueReference="211" description="Edge pressure at heating station fin1_le_s2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[173]" valueReference="212" description="Edge pressure at heating station fin1_p_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[174]" valueReference="213" description="Edge pressure at heating station fin1_p_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[175]" valueReference="214" description="Edge pressure at heating station fin1_p_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[176]" valueReference="215" description="Edge pressure at heating station fin1_p_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[177]" valueReference="216" description="Edge pressure at heating station fin1_n_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[178]" valueReference="217" description="Edge pressure at heating station fin1_n_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[179]" valueReference="218" description="Edge pressure at heating station fin1_n_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[180]" valueReference="219" description="Edge pressure at heating station fin1_n_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[181]" valueReference="220" description="Edge pressure at heating station fin1_le_s3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[182]" valueReference="221" description="Edge pressure at heating station fin1_p_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[183]" valueReference="222" description="Edge pressure at heating station fin1_p_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[184]" valueReference="223" description="Edge pressure at heating station fin1_p_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[185]" valueReference="224" description="Edge pressure at heating station fin1_p_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[186]" valueReference="225" description="Edge pressure at heating station fin1_n_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[187]" valueReference="226" description="Edge pressure at heating station fin1_n_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[188]" valueReference="227" description="Edge pressure at heating station fin1_n_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[189]" valueReference="228" description="Edge pressure at heating station fin1_n_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[190]" valueReference="229" description="Edge pressure at heating station fin2_le_s0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[191]" valueReference="230" description="Edge pressure at heating station fin2_p_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[192]" valueReference="231" description="Edge pressure at heating station fin2_p_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[193]" valueReference="232" description="Edge pressure at heating station fin2_p_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[194]" valueReference="233" description="Edge pressure at heating station fin2_p_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[195]" valueReference="234" description="Edge pressure at heating station fin2_n_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[196]" valueReference="235" description="Edge pressure at heating station fin2_n_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[197]" valueReference="236" description="Edge pressure at heating station fin2_n_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[198]" valueReference="237" description="Edge pressure at heating station fin2_n_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[199]" valueReference="238" description="Edge pressure at heating station fin2_le_s1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[200]" valueReference="239" description="Edge pressure at heating station fin2_p_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[201]" valueReference="240" description="Edge pressure at heating station fin2_p_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[202]" valueReference="241" description="Edge pressure at heating station fin2_p_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[203]" valueReference="242" description="Edge pressure at heating station fin2_p_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[204]" valueReference="243" description="Edge pressure at heating station fin2_n_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[205]" valueReference="244" description="Edge pressure at heating station fin2_n_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[206]" valueReference="245" description="Edge pressure at heating station fin2_n_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[207]" valueReference="246" description="Edge pressure at heating station fin2_n_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[208]" valueReference="247" description="Edge pressure at heating station fin2_le_s2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[209]" valueReference="248" description="Edge pressure at heating station fin2_p_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[210]" valueReference="249" description="Edge pressure at heating station fin2_p_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[211]" valueReference="250" description="Edge pressure at heating station fin2_p_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[212]" valueReference="251" description="Edge pressure at heating station fin2_p_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[213]" valueReference="252" description="Edge pressure at heating station fin2_n_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[214]" valueReference="253" description="Edge pressure at heating station fin2_n_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[215]" valueReference="254" description="Edge pressure at heating station fin2_n_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[216]" valueReference="255" description="Edge pressure at heating station fin2_n_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[217]" valueReference="256" description="Edge pressure at heating station fin2_le_s3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[218]" valueReference="257" description="Edge pressure at heating station fin2_p_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[219]" valueReference="258" description="Edge pressure at heating station fin2_p_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[220]" valueReference="259" description="Edge pressure at heating station fin2_p_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[221]" valueReference="260" description="Edge pressure at heating station fin2_p_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[222]" valueReference="261" description="Edge pressure at heating station fin2_n_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[223]" valueReference="262" description="Edge pressure at heating station fin2_n_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[224]" valueReference="263" description="Edge pressure at heating station fin2_n_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[225]" valueReference="264" description="Edge pressure at heating station fin2_n_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[226]" valueReference="265" description="Edge pressure at heating station fin3_le_s0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[227]" valueReference="266" description="Edge pressure at heating station fin3_p_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[228]" valueReference="267" description="Edge pressure at heating station fin3_p_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[229]" valueReference="268" description="Edge pressure at heating station fin3_p_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[230]" valueReference="269" description="Edge pressure at heating station fin3_p_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[231]" valueReference="270" description="Edge pressure at heating station fin3_n_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[232]" valueReference="271" description="Edge pressure at heating station fin3_n_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[233]" valueReference="272" description="Edge pressure at heating station fin3_n_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[234]" valueReference="273" description="Edge pressure at heating station fin3_n_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[235]" valueReference="274" description="Edge pressure at heating station fin3_le_s1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[236]" valueReference="275" description="Edge pressure at heating station fin3_p_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[237]" valueReference="276" description="Edge pressure at heating station fin3_p_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[238]" valueReference="277" description="Edge pressure at heating station fin3_p_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[239]" valueReference="278" description="Edge pressure at heating station fin3_p_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[240]" valueReference="279" description="Edge pressure at heating station fin3_n_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[241]" valueReference="280" description="Edge pressure at heating station fin3_n_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[242]" valueReference="281" description="Edge pressure at heating station fin3_n_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[243]" valueReference="282" description="Edge pressure at heating station fin3_n_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[244]" valueReference="283" description="Edge pressure at heating station fin3_le_s2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[245]" valueReference="284" description="Edge pressure at heating station fin3_p_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[246]" valueReference="285" description="Edge pressure at heating station fin3_p_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[247]" valueReference="286" description="Edge pressure at heating station fin3_p_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[248]" valueReference="287" description="Edge pressure at heating station fin3_p_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[249]" valueReference="288" description="Edge pressure at heating station fin3_n_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[250]" valueReference="289" description="Edge pressure at heating station fin3_n_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[251]" valueReference="290" description="Edge pressure at heating station fin3_n_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[252]" valueReference="291" description="Edge pressure at heating station fin3_n_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[253]" valueReference="292" description="Edge pressure at heating station fin3_le_s3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[254]" valueReference="293" description="Edge pressure at heating station fin3_p_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[255]" valueReference="294" description="Edge pressure at heating station fin3_p_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[256]" valueReference="295" description="Edge pressure at heating station fin3_p_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[257]" valueReference="296" description="Edge pressure at heating station fin3_p_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[258]" valueReference="297" description="Edge pressure at heating station fin3_n_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[259]" valueReference="298" description="Edge pressure at heating station fin3_n_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[260]" valueReference="299" description="Edge pressure at heating station fin3_n_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[261]" valueReference="300" description="Edge pressure at heating station fin3_n_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[262]" valueReference="301" description="Edge pressure at heating station fin4_le_s0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[263]" valueReference="302" description="Edge pressure at heating station fin4_p_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[264]" valueReference="303" description="Edge pressure at heating station fin4_p_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[265]" valueReference="304" description="Edge pressure at heating station fin4_p_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[266]" valueReference="305" description="Edge pressure at heating station fin4_p_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[267]" valueReference="306" description="Edge pressure at heating station fin4_n_s0_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[268]" valueReference="307" description="Edge pressure at heating station fin4_n_s0_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[269]" valueReference="308" description="Edge pressure at heating station fin4_n_s0_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[270]" valueReference="309" description="Edge pressure at heating station fin4_n_s0_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[271]" valueReference="310" description="Edge pressure at heating station fin4_le_s1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[272]" valueReference="311" description="Edge pressure at heating station fin4_p_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[273]" valueReference="312" description="Edge pressure at heating station fin4_p_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[274]" valueReference="313" description="Edge pressure at heating station fin4_p_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[275]" valueReference="314" description="Edge pressure at heating station fin4_p_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[276]" valueReference="315" description="Edge pressure at heating station fin4_n_s1_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[277]" valueReference="316" description="Edge pressure at heating station fin4_n_s1_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[278]" valueReference="317" description="Edge pressure at heating station fin4_n_s1_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[279]" valueReference="318" description="Edge pressure at heating station fin4_n_s1_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[280]" valueReference="319" description="Edge pressure at heating station fin4_le_s2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[281]" valueReference="320" description="Edge pressure at heating station fin4_p_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[282]" valueReference="321" description="Edge pressure at heating station fin4_p_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[283]" valueReference="322" description="Edge pressure at heating station fin4_p_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[284]" valueReference="323" description="Edge pressure at heating station fin4_p_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[285]" valueReference="324" description="Edge pressure at heating station fin4_n_s2_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[286]" valueReference="325" description="Edge pressure at heating station fin4_n_s2_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[287]" valueReference="326" description="Edge pressure at heating station fin4_n_s2_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[288]" valueReference="327" description="Edge pressure at heating station fin4_n_s2_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[289]" valueReference="328" description="Edge pressure at heating station fin4_le_s3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[290]" valueReference="329" description="Edge pressure at heating station fin4_p_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[291]" valueReference="330" description="Edge pressure at heating station fin4_p_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[292]" valueReference="331" description="Edge pressure at heating station fin4_p_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[293]" valueReference="332" description="Edge pressure at heating station fin4_p_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[294]" valueReference="333" description="Edge pressure at heating station fin4_n_s3_c0" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[295]" valueReference="334" description="Edge pressure at heating station fin4_n_s3_c1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[296]" valueReference="335" description="Edge pressure at heating station fin4_n_s3_c2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_e[297]" valueReference="336" description="Edge pressure at heating station fin4_n_s3_c3" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[1]" valueReference="337" description="Edge temperature at heating station stagnation" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[2]" valueReference="338" description="Edge temperature at heating station nose_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[3]" valueReference="339" description="Edge temperature at heating station nose_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[4]" valueReference="340" description="Edge temperature at heating station nose_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[5]" valueReference="341" description="Edge temperature at heating station nose_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[6]" valueReference="342" description="Edge temperature at heating station nose_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[7]" valueReference="343" description="Edge temperature at heating station nose_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[8]" valueReference="344" description="Edge temperature at heating station nose_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[9]" valueReference="345" description="Edge temperature at heating station nose_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[10]" valueReference="346" description="Edge temperature at heating station body_x00_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[11]" valueReference="347" description="Edge temperature at heating station body_x00_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[12]" valueReference="348" description="Edge temperature at heating station body_x00_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[13]" valueReference="349" description="Edge temperature at heating station body_x00_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[14]" valueReference="350" description="Edge temperature at heating station body_x00_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[15]" valueReference="351" description="Edge temperature at heating station body_x00_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[16]" valueReference="352" description="Edge temperature at heating station body_x00_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[17]" valueReference="353" description="Edge temperature at heating station body_x00_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[18]" valueReference="354" description="Edge temperature at heating station body_x01_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[19]" valueReference="355" description="Edge temperature at heating station body_x01_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[20]" valueReference="356" description="Edge temperature at heating station body_x01_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[21]" valueReference="357" description="Edge temperature at heating station body_x01_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[22]" valueReference="358" description="Edge temperature at heating station body_x01_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[23]" valueReference="359" description="Edge temperature at heating station body_x01_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[24]" valueReference="360" description="Edge temperature at heating station body_x01_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[25]" valueReference="361" description="Edge temperature at heating station body_x01_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[26]" valueReference="362" description="Edge temperature at heating station body_x02_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[27]" valueReference="363" description="Edge temperature at heating station body_x02_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[28]" valueReference="364" description="Edge temperature at heating station body_x02_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[29]" valueReference="365" description="Edge temperature at heating station body_x02_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[30]" valueReference="366" description="Edge temperature at heating station body_x02_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[31]" valueReference="367" description="Edge temperature at heating station body_x02_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[32]" valueReference="368" description="Edge temperature at heating station body_x02_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[33]" valueReference="369" description="Edge temperature at heating station body_x02_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[34]" valueReference="370" description="Edge temperature at heating station body_x03_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[35]" valueReference="371" description="Edge temperature at heating station body_x03_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[36]" valueReference="372" description="Edge temperature at heating station body_x03_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[37]" valueReference="373" description="Edge temperature at heating station body_x03_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[38]" valueReference="374" description="Edge temperature at heating station body_x03_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[39]" valueReference="375" description="Edge temperature at heating station body_x03_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[40]" valueReference="376" description="Edge temperature at heating station body_x03_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[41]" valueReference="377" description="Edge temperature at heating station body_x03_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[42]" valueReference="378" description="Edge temperature at heating station body_x04_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[43]" valueReference="379" description="Edge temperature at heating station body_x04_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[44]" valueReference="380" description="Edge temperature at heating station body_x04_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[45]" valueReference="381" description="Edge temperature at heating station body_x04_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[46]" valueReference="382" description="Edge temperature at heating station body_x04_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[47]" valueReference="383" description="Edge temperature at heating station body_x04_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[48]" valueReference="384" description="Edge temperature at heating station body_x04_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[49]" valueReference="385" description="Edge temperature at heating station body_x04_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[50]" valueReference="386" description="Edge temperature at heating station body_x05_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[51]" valueReference="387" description="Edge temperature at heating station body_x05_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[52]" valueReference="388" description="Edge temperature at heating station body_x05_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[53]" valueReference="389" description="Edge temperature at heating station body_x05_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[54]" valueReference="390" description="Edge temperature at heating station body_x05_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[55]" valueReference="391" description="Edge temperature at heating station body_x05_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[56]" valueReference="392" description="Edge temperature at heating station body_x05_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[57]" valueReference="393" description="Edge temperature at heating station body_x05_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[58]" valueReference="394" description="Edge temperature at heating station body_x06_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[59]" valueReference="395" description="Edge temperature at heating station body_x06_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[60]" valueReference="396" description="Edge temperature at heating station body_x06_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[61]" valueReference="397" description="Edge temperature at heating station body_x06_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[62]" valueReference="398" description="Edge temperature at heating station body_x06_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[63]" valueReference="399" description="Edge temperature at heating station body_x06_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[64]" valueReference="400" description="Edge temperature at heating station body_x06_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[65]" valueReference="401" description="Edge temperature at heating station body_x06_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[66]" valueReference="402" description="Edge temperature at heating station body_x07_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[67]" valueReference="403" description="Edge temperature at heating station body_x07_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[68]" valueReference="404" description="Edge temperature at heating station body_x07_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[69]" valueReference="405" description="Edge temperature at heating station body_x07_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[70]" valueReference="406" description="Edge temperature at heating station body_x07_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[71]" valueReference="407" description="Edge temperature at heating station body_x07_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[72]" valueReference="408" description="Edge temperature at heating station body_x07_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[73]" valueReference="409" description="Edge temperature at heating station body_x07_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[74]" valueReference="410" description="Edge temperature at heating station body_x08_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[75]" valueReference="411" description="Edge temperature at heating station body_x08_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[76]" valueReference="412" description="Edge temperature at heating station body_x08_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[77]" valueReference="413" description="Edge temperature at heating station body_x08_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[78]" valueReference="414" description="Edge temperature at heating station body_x08_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[79]" valueReference="415" description="Edge temperature at heating station body_x08_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[80]" valueReference="416" description="Edge temperature at heating station body_x08_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[81]" valueReference="417" description="Edge temperature at heating station body_x08_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[82]" valueReference="418" description="Edge temperature at heating station body_x09_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[83]" valueReference="419" description="Edge temperature at heating station body_x09_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[84]" valueReference="420" description="Edge temperature at heating station body_x09_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[85]" valueReference="421" description="Edge temperature at heating station body_x09_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[86]" valueReference="422" description="Edge temperature at heating station body_x09_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[87]" valueReference="423" description="Edge temperature at heating station body_x09_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[88]" valueReference="424" description="Edge temperature at heating station body_x09_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[89]" valueReference="425" description="Edge temperature at heating station body_x09_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[90]" valueReference="426" description="Edge temperature at heating station body_x10_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[91]" valueReference="427" description="Edge temperature at heating station body_x10_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[92]" valueReference="428" description="Edge temperature at heating station body_x10_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[93]" valueReference="429" description="Edge temperature at heating station body_x10_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[94]" valueReference="430" description="Edge temperature at heating station body_x10_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[95]" valueReference="431" description="Edge temperature at heating station body_x10_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[96]" valueReference="432" description="Edge temperature at heating station body_x10_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[97]" valueReference="433" description="Edge temperature at heating station body_x10_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[98]" valueReference="434" description="Edge temperature at heating station body_x11_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[99]" valueReference="435" description="Edge temperature at heating station body_x11_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[100]" valueReference="436" description="Edge temperature at heating station body_x11_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[101]" valueReference="437" description="Edge temperature at heating station body_x11_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[102]" valueReference="438" description="Edge temperature at heating station body_x11_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[103]" valueReference="439" description="Edge temperature at heating station body_x11_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[104]" valueReference="440" description="Edge temperature at heating station body_x11_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[105]" valueReference="441" description="Edge temperature at heating station body_x11_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[106]" valueReference="442" description="Edge temperature at heating station body_x12_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[107]" valueReference="443" description="Edge temperature at heating station body_x12_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[108]" valueReference="444" description="Edge temperature at heating station body_x12_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[109]" valueReference="445" description="Edge temperature at heating station body_x12_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[110]" valueReference="446" description="Edge temperature at heating station body_x12_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[111]" valueReference="447" description="Edge temperature at heating station body_x12_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[112]" valueReference="448" description="Edge temperature at heating station body_x12_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[113]" valueReference="449" description="Edge temperature at heating station body_x12_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[114]" valueReference="450" description="Edge temperature at heating station body_x13_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[115]" valueReference="451" description="Edge temperature at heating station body_x13_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[116]" valueReference="452" description="Edge temperature at heating station body_x13_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[117]" valueReference="453" description="Edge temperature at heating station body_x13_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[118]" valueReference="454" description="Edge temperature at heating station body_x13_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[119]" valueReference="455" description="Edge temperature at heating station body_x13_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[120]" valueReference="456" description="Edge temperature at heating station body_x13_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[121]" valueReference="457" description="Edge temperature at heating station body_x13_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[122]" valueReference="458" description="Edge temperature at heating station body_x14_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[123]" valueReference="459" description="Edge temperature at heating station body_x14_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[124]" valueReference="460" description="Edge temperature at heating station body_x14_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[125]" valueReference="461" description="Edge temperature at heating station body_x14_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[126]" valueReference="462" description="Edge temperature at heating station body_x14_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[127]" valueReference="463" description="Edge temperature at heating station body_x14_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[128]" valueReference="464" description="Edge temperature at heating station body_x14_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[129]" valueReference="465" description="Edge temperature at heating station body_x14_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[130]" valueReference="466" description="Edge temperature at heating station body_x15_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[131]" valueReference="467" description="Edge temperature at heating station body_x15_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[132]" valueReference="468" description="Edge temperature at heating station body_x15_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[133]" valueReference="469" description="Edge temperature at heating station body_x15_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[134]" valueReference="470" description="Edge temperature at heating station body_x15_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[135]" valueReference="471" description="Edge temperature at heating station body_x15_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[136]" valueReference="472" description="Edge temperature at heating station body_x15_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[137]" valueReference="473" description="Edge temperature at heating station body_x15_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[138]" valueReference="474" description="Edge temperature at heating station body_x16_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[139]" valueReference="475" description="Edge temperature at heating station body_x16_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[140]" valueReference="476" description="Edge temperature at heating station body_x16_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[141]" valueReference="477" description="Edge temperature at heating station body_x16_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[142]" valueReference="478" description="Edge temperature at heating station body_x16_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[143]" valueReference="479" description="Edge temperature at heating station body_x16_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[144]" valueReference="480" description="Edge temperature at heating station body_x16_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[145]" valueReference="481" description="Edge temperature at heating station body_x16_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[146]" valueReference="482" description="Edge temperature at heating station body_x17_p022" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[147]" valueReference="483" description="Edge temperature at heating station body_x17_p067" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[148]" valueReference="484" description="Edge temperature at heating station body_x17_p112" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[149]" valueReference="485" description="Edge temperature at heating station body_x17_p157" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[150]" valueReference="486" description="Edge temperature at heating station body_x17_p202" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[151]" valueReference="487" description="Edge temperature at heating station body_x17_p247" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[152]" valueReference="488" description="Edge temperature at heating station body_x17_p292" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[153]" valueReference="489" description="Edge temperature at heating station body_x17_p337" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[154]" valueReference="490" description="Edge temperature at heating station fin1_le_s0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[155]" valueReference="491" description="Edge temperature at heating station fin1_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[156]" valueReference="492" description="Edge temperature at heating station fin1_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[157]" valueReference="493" description="Edge temperature at heating station fin1_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[158]" valueReference="494" description="Edge temperature at heating station fin1_p_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[159]" valueReference="495" description="Edge temperature at heating station fin1_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[160]" valueReference="496" description="Edge temperature at heating station fin1_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[161]" valueReference="497" description="Edge temperature at heating station fin1_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[162]" valueReference="498" description="Edge temperature at heating station fin1_n_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[163]" valueReference="499" description="Edge temperature at heating station fin1_le_s1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[164]" valueReference="500" description="Edge temperature at heating station fin1_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[165]" valueReference="501" description="Edge temperature at heating station fin1_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[166]" valueReference="502" description="Edge temperature at heating station fin1_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[167]" valueReference="503" description="Edge temperature at heating station fin1_p_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[168]" valueReference="504" description="Edge temperature at heating station fin1_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[169]" valueReference="505" description="Edge temperature at heating station fin1_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[170]" valueReference="506" description="Edge temperature at heating station fin1_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[171]" valueReference="507" description="Edge temperature at heating station fin1_n_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[172]" valueReference="508" description="Edge temperature at heating station fin1_le_s2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[173]" valueReference="509" description="Edge temperature at heating station fin1_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[174]" valueReference="510" description="Edge temperature at heating station fin1_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[175]" valueReference="511" description="Edge temperature at heating station fin1_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[176]" valueReference="512" description="Edge temperature at heating station fin1_p_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[177]" valueReference="513" description="Edge temperature at heating station fin1_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[178]" valueReference="514" description="Edge temperature at heating station fin1_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[179]" valueReference="515" description="Edge temperature at heating station fin1_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[180]" valueReference="516" description="Edge temperature at heating station fin1_n_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[181]" valueReference="517" description="Edge temperature at heating station fin1_le_s3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[182]" valueReference="518" description="Edge temperature at heating station fin1_p_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[183]" valueReference="519" description="Edge temperature at heating station fin1_p_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[184]" valueReference="520" description="Edge temperature at heating station fin1_p_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[185]" valueReference="521" description="Edge temperature at heating station fin1_p_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[186]" valueReference="522" description="Edge temperature at heating station fin1_n_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[187]" valueReference="523" description="Edge temperature at heating station fin1_n_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[188]" valueReference="524" description="Edge temperature at heating station fin1_n_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[189]" valueReference="525" description="Edge temperature at heating station fin1_n_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[190]" valueReference="526" description="Edge temperature at heating station fin2_le_s0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[191]" valueReference="527" description="Edge temperature at heating station fin2_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[192]" valueReference="528" description="Edge temperature at heating station fin2_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[193]" valueReference="529" description="Edge temperature at heating station fin2_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[194]" valueReference="530" description="Edge temperature at heating station fin2_p_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[195]" valueReference="531" description="Edge temperature at heating station fin2_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[196]" valueReference="532" description="Edge temperature at heating station fin2_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[197]" valueReference="533" description="Edge temperature at heating station fin2_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[198]" valueReference="534" description="Edge temperature at heating station fin2_n_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[199]" valueReference="535" description="Edge temperature at heating station fin2_le_s1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[200]" valueReference="536" description="Edge temperature at heating station fin2_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[201]" valueReference="537" description="Edge temperature at heating station fin2_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[202]" valueReference="538" description="Edge temperature at heating station fin2_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[203]" valueReference="539" description="Edge temperature at heating station fin2_p_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[204]" valueReference="540" description="Edge temperature at heating station fin2_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[205]" valueReference="541" description="Edge temperature at heating station fin2_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[206]" valueReference="542" description="Edge temperature at heating station fin2_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[207]" valueReference="543" description="Edge temperature at heating station fin2_n_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[208]" valueReference="544" description="Edge temperature at heating station fin2_le_s2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[209]" valueReference="545" description="Edge temperature at heating station fin2_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[210]" valueReference="546" description="Edge temperature at heating station fin2_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[211]" valueReference="547" description="Edge temperature at heating station fin2_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[212]" valueReference="548" description="Edge temperature at heating station fin2_p_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[213]" valueReference="549" description="Edge temperature at heating station fin2_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[214]" valueReference="550" description="Edge temperature at heating station fin2_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[215]" valueReference="551" description="Edge temperature at heating station fin2_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[216]" valueReference="552" description="Edge temperature at heating station fin2_n_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[217]" valueReference="553" description="Edge temperature at heating station fin2_le_s3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[218]" valueReference="554" description="Edge temperature at heating station fin2_p_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[219]" valueReference="555" description="Edge temperature at heating station fin2_p_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[220]" valueReference="556" description="Edge temperature at heating station fin2_p_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[221]" valueReference="557" description="Edge temperature at heating station fin2_p_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[222]" valueReference="558" description="Edge temperature at heating station fin2_n_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[223]" valueReference="559" description="Edge temperature at heating station fin2_n_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[224]" valueReference="560" description="Edge temperature at heating station fin2_n_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[225]" valueReference="561" description="Edge temperature at heating station fin2_n_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[226]" valueReference="562" description="Edge temperature at heating station fin3_le_s0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[227]" valueReference="563" description="Edge temperature at heating station fin3_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[228]" valueReference="564" description="Edge temperature at heating station fin3_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[229]" valueReference="565" description="Edge temperature at heating station fin3_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[230]" valueReference="566" description="Edge temperature at heating station fin3_p_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[231]" valueReference="567" description="Edge temperature at heating station fin3_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[232]" valueReference="568" description="Edge temperature at heating station fin3_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[233]" valueReference="569" description="Edge temperature at heating station fin3_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[234]" valueReference="570" description="Edge temperature at heating station fin3_n_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[235]" valueReference="571" description="Edge temperature at heating station fin3_le_s1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[236]" valueReference="572" description="Edge temperature at heating station fin3_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[237]" valueReference="573" description="Edge temperature at heating station fin3_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[238]" valueReference="574" description="Edge temperature at heating station fin3_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[239]" valueReference="575" description="Edge temperature at heating station fin3_p_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[240]" valueReference="576" description="Edge temperature at heating station fin3_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[241]" valueReference="577" description="Edge temperature at heating station fin3_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[242]" valueReference="578" description="Edge temperature at heating station fin3_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[243]" valueReference="579" description="Edge temperature at heating station fin3_n_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[244]" valueReference="580" description="Edge temperature at heating station fin3_le_s2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[245]" valueReference="581" description="Edge temperature at heating station fin3_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[246]" valueReference="582" description="Edge temperature at heating station fin3_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[247]" valueReference="583" description="Edge temperature at heating station fin3_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[248]" valueReference="584" description="Edge temperature at heating station fin3_p_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[249]" valueReference="585" description="Edge temperature at heating station fin3_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[250]" valueReference="586" description="Edge temperature at heating station fin3_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[251]" valueReference="587" description="Edge temperature at heating station fin3_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[252]" valueReference="588" description="Edge temperature at heating station fin3_n_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[253]" valueReference="589" description="Edge temperature at heating station fin3_le_s3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[254]" valueReference="590" description="Edge temperature at heating station fin3_p_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[255]" valueReference="591" description="Edge temperature at heating station fin3_p_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[256]" valueReference="592" description="Edge temperature at heating station fin3_p_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[257]" valueReference="593" description="Edge temperature at heating station fin3_p_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[258]" valueReference="594" description="Edge temperature at heating station fin3_n_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[259]" valueReference="595" description="Edge temperature at heating station fin3_n_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[260]" valueReference="596" description="Edge temperature at heating station fin3_n_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[261]" valueReference="597" description="Edge temperature at heating station fin3_n_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[262]" valueReference="598" description="Edge temperature at heating station fin4_le_s0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[263]" valueReference="599" description="Edge temperature at heating station fin4_p_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[264]" valueReference="600" description="Edge temperature at heating station fin4_p_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[265]" valueReference="601" description="Edge temperature at heating station fin4_p_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[266]" valueReference="602" description="Edge temperature at heating station fin4_p_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[267]" valueReference="603" description="Edge temperature at heating station fin4_n_s0_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[268]" valueReference="604" description="Edge temperature at heating station fin4_n_s0_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[269]" valueReference="605" description="Edge temperature at heating station fin4_n_s0_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[270]" valueReference="606" description="Edge temperature at heating station fin4_n_s0_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[271]" valueReference="607" description="Edge temperature at heating station fin4_le_s1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[272]" valueReference="608" description="Edge temperature at heating station fin4_p_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[273]" valueReference="609" description="Edge temperature at heating station fin4_p_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[274]" valueReference="610" description="Edge temperature at heating station fin4_p_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[275]" valueReference="611" description="Edge temperature at heating station fin4_p_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[276]" valueReference="612" description="Edge temperature at heating station fin4_n_s1_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[277]" valueReference="613" description="Edge temperature at heating station fin4_n_s1_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[278]" valueReference="614" description="Edge temperature at heating station fin4_n_s1_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[279]" valueReference="615" description="Edge temperature at heating station fin4_n_s1_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[280]" valueReference="616" description="Edge temperature at heating station fin4_le_s2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[281]" valueReference="617" description="Edge temperature at heating station fin4_p_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[282]" valueReference="618" description="Edge temperature at heating station fin4_p_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[283]" valueReference="619" description="Edge temperature at heating station fin4_p_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[284]" valueReference="620" description="Edge temperature at heating station fin4_p_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[285]" valueReference="621" description="Edge temperature at heating station fin4_n_s2_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[286]" valueReference="622" description="Edge temperature at heating station fin4_n_s2_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[287]" valueReference="623" description="Edge temperature at heating station fin4_n_s2_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[288]" valueReference="624" description="Edge temperature at heating station fin4_n_s2_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[289]" valueReference="625" description="Edge temperature at heating station fin4_le_s3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[290]" valueReference="626" description="Edge temperature at heating station fin4_p_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[291]" valueReference="627" description="Edge temperature at heating station fin4_p_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[292]" valueReference="628" description="Edge temperature at heating station fin4_p_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[293]" valueReference="629" description="Edge temperature at heating station fin4_p_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[294]" valueReference="630" description="Edge temperature at heating station fin4_n_s3_c0" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[295]" valueReference="631" description="Edge temperature at heating station fin4_n_s3_c1" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[296]" valueReference="632" description="Edge temperature at heating station fin4_n_s3_c2" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="T_e[297]" valueReference="633" description="Edge temperature at heating station fin4_n_s3_c3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="M_e[1]" valueReference="634" description="Edge Mach number at heating station stagnation" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[2]" valueReference="635" description="Edge Mach number at heating station nose_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[3]" valueReference="636" description="Edge Mach number at heating station nose_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[4]" valueReference="637" description="Edge Mach number at heating station nose_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[5]" valueReference="638" description="Edge Mach number at heating station nose_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[6]" valueReference="639" description="Edge Mach number at heating station nose_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[7]" valueReference="640" description="Edge Mach number at heating station nose_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[8]" valueReference="641" description="Edge Mach number at heating station nose_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[9]" valueReference="642" description="Edge Mach number at heating station nose_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[10]" valueReference="643" description="Edge Mach number at heating station body_x00_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[11]" valueReference="644" description="Edge Mach number at heating station body_x00_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[12]" valueReference="645" description="Edge Mach number at heating station body_x00_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[13]" valueReference="646" description="Edge Mach number at heating station body_x00_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[14]" valueReference="647" description="Edge Mach number at heating station body_x00_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[15]" valueReference="648" description="Edge Mach number at heating station body_x00_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[16]" valueReference="649" description="Edge Mach number at heating station body_x00_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[17]" valueReference="650" description="Edge Mach number at heating station body_x00_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[18]" valueReference="651" description="Edge Mach number at heating station body_x01_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[19]" valueReference="652" description="Edge Mach number at heating station body_x01_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[20]" valueReference="653" description="Edge Mach number at heating station body_x01_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[21]" valueReference="654" description="Edge Mach number at heating station body_x01_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[22]" valueReference="655" description="Edge Mach number at heating station body_x01_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[23]" valueReference="656" description="Edge Mach number at heating station body_x01_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[24]" valueReference="657" description="Edge Mach number at heating station body_x01_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[25]" valueReference="658" description="Edge Mach number at heating station body_x01_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[26]" valueReference="659" description="Edge Mach number at heating station body_x02_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[27]" valueReference="660" description="Edge Mach number at heating station body_x02_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[28]" valueReference="661" description="Edge Mach number at heating station body_x02_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[29]" valueReference="662" description="Edge Mach number at heating station body_x02_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[30]" valueReference="663" description="Edge Mach number at heating station body_x02_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[31]" valueReference="664" description="Edge Mach number at heating station body_x02_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[32]" valueReference="665" description="Edge Mach number at heating station body_x02_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[33]" valueReference="666" description="Edge Mach number at heating station body_x02_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[34]" valueReference="667" description="Edge Mach number at heating station body_x03_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[35]" valueReference="668" description="Edge Mach number at heating station body_x03_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[36]" valueReference="669" description="Edge Mach number at heating station body_x03_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[37]" valueReference="670" description="Edge Mach number at heating station body_x03_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[38]" valueReference="671" description="Edge Mach number at heating station body_x03_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[39]" valueReference="672" description="Edge Mach number at heating station body_x03_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[40]" valueReference="673" description="Edge Mach number at heating station body_x03_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[41]" valueReference="674" description="Edge Mach number at heating station body_x03_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[42]" valueReference="675" description="Edge Mach number at heating station body_x04_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[43]" valueReference="676" description="Edge Mach number at heating station body_x04_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[44]" valueReference="677" description="Edge Mach number at heating station body_x04_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[45]" valueReference="678" description="Edge Mach number at heating station body_x04_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[46]" valueReference="679" description="Edge Mach number at heating station body_x04_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[47]" valueReference="680" description="Edge Mach number at heating station body_x04_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[48]" valueReference="681" description="Edge Mach number at heating station body_x04_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[49]" valueReference="682" description="Edge Mach number at heating station body_x04_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[50]" valueReference="683" description="Edge Mach number at heating station body_x05_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[51]" valueReference="684" description="Edge Mach number at heating station body_x05_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[52]" valueReference="685" description="Edge Mach number at heating station body_x05_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[53]" valueReference="686" description="Edge Mach number at heating station body_x05_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[54]" valueReference="687" description="Edge Mach number at heating station body_x05_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[55]" valueReference="688" description="Edge Mach number at heating station body_x05_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[56]" valueReference="689" description="Edge Mach number at heating station body_x05_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[57]" valueReference="690" description="Edge Mach number at heating station body_x05_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[58]" valueReference="691" description="Edge Mach number at heating station body_x06_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[59]" valueReference="692" description="Edge Mach number at heating station body_x06_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[60]" valueReference="693" description="Edge Mach number at heating station body_x06_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[61]" valueReference="694" description="Edge Mach number at heating station body_x06_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[62]" valueReference="695" description="Edge Mach number at heating station body_x06_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[63]" valueReference="696" description="Edge Mach number at heating station body_x06_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[64]" valueReference="697" description="Edge Mach number at heating station body_x06_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[65]" valueReference="698" description="Edge Mach number at heating station body_x06_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[66]" valueReference="699" description="Edge Mach number at heating station body_x07_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[67]" valueReference="700" description="Edge Mach number at heating station body_x07_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[68]" valueReference="701" description="Edge Mach number at heating station body_x07_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[69]" valueReference="702" description="Edge Mach number at heating station body_x07_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[70]" valueReference="703" description="Edge Mach number at heating station body_x07_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[71]" valueReference="704" description="Edge Mach number at heating station body_x07_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[72]" valueReference="705" description="Edge Mach number at heating station body_x07_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[73]" valueReference="706" description="Edge Mach number at heating station body_x07_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[74]" valueReference="707" description="Edge Mach number at heating station body_x08_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[75]" valueReference="708" description="Edge Mach number at heating station body_x08_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[76]" valueReference="709" description="Edge Mach number at heating station body_x08_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[77]" valueReference="710" description="Edge Mach number at heating station body_x08_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[78]" valueReference="711" description="Edge Mach number at heating station body_x08_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[79]" valueReference="712" description="Edge Mach number at heating station body_x08_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[80]" valueReference="713" description="Edge Mach number at heating station body_x08_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[81]" valueReference="714" description="Edge Mach number at heating station body_x08_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[82]" valueReference="715" description="Edge Mach number at heating station body_x09_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[83]" valueReference="716" description="Edge Mach number at heating station body_x09_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[84]" valueReference="717" description="Edge Mach number at heating station body_x09_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[85]" valueReference="718" description="Edge Mach number at heating station body_x09_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[86]" valueReference="719" description="Edge Mach number at heating station body_x09_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[87]" valueReference="720" description="Edge Mach number at heating station body_x09_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[88]" valueReference="721" description="Edge Mach number at heating station body_x09_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[89]" valueReference="722" description="Edge Mach number at heating station body_x09_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[90]" valueReference="723" description="Edge Mach number at heating station body_x10_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[91]" valueReference="724" description="Edge Mach number at heating station body_x10_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[92]" valueReference="725" description="Edge Mach number at heating station body_x10_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[93]" valueReference="726" description="Edge Mach number at heating station body_x10_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[94]" valueReference="727" description="Edge Mach number at heating station body_x10_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[95]" valueReference="728" description="Edge Mach number at heating station body_x10_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[96]" valueReference="729" description="Edge Mach number at heating station body_x10_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[97]" valueReference="730" description="Edge Mach number at heating station body_x10_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[98]" valueReference="731" description="Edge Mach number at heating station body_x11_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[99]" valueReference="732" description="Edge Mach number at heating station body_x11_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[100]" valueReference="733" description="Edge Mach number at heating station body_x11_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[101]" valueReference="734" description="Edge Mach number at heating station body_x11_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[102]" valueReference="735" description="Edge Mach number at heating station body_x11_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[103]" valueReference="736" description="Edge Mach number at heating station body_x11_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[104]" valueReference="737" description="Edge Mach number at heating station body_x11_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[105]" valueReference="738" description="Edge Mach number at heating station body_x11_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[106]" valueReference="739" description="Edge Mach number at heating station body_x12_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[107]" valueReference="740" description="Edge Mach number at heating station body_x12_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[108]" valueReference="741" description="Edge Mach number at heating station body_x12_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[109]" valueReference="742" description="Edge Mach number at heating station body_x12_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[110]" valueReference="743" description="Edge Mach number at heating station body_x12_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[111]" valueReference="744" description="Edge Mach number at heating station body_x12_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[112]" valueReference="745" description="Edge Mach number at heating station body_x12_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[113]" valueReference="746" description="Edge Mach number at heating station body_x12_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[114]" valueReference="747" description="Edge Mach number at heating station body_x13_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[115]" valueReference="748" description="Edge Mach number at heating station body_x13_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[116]" valueReference="749" description="Edge Mach number at heating station body_x13_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[117]" valueReference="750" description="Edge Mach number at heating station body_x13_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[118]" valueReference="751" description="Edge Mach number at heating station body_x13_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[119]" valueReference="752" description="Edge Mach number at heating station body_x13_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[120]" valueReference="753" description="Edge Mach number at heating station body_x13_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[121]" valueReference="754" description="Edge Mach number at heating station body_x13_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[122]" valueReference="755" description="Edge Mach number at heating station body_x14_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[123]" valueReference="756" description="Edge Mach number at heating station body_x14_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[124]" valueReference="757" description="Edge Mach number at heating station body_x14_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[125]" valueReference="758" description="Edge Mach number at heating station body_x14_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[126]" valueReference="759" description="Edge Mach number at heating station body_x14_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[127]" valueReference="760" description="Edge Mach number at heating station body_x14_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[128]" valueReference="761" description="Edge Mach number at heating station body_x14_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[129]" valueReference="762" description="Edge Mach number at heating station body_x14_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[130]" valueReference="763" description="Edge Mach number at heating station body_x15_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[131]" valueReference="764" description="Edge Mach number at heating station body_x15_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[132]" valueReference="765" description="Edge Mach number at heating station body_x15_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[133]" valueReference="766" description="Edge Mach number at heating station body_x15_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[134]" valueReference="767" description="Edge Mach number at heating station body_x15_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[135]" valueReference="768" description="Edge Mach number at heating station body_x15_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[136]" valueReference="769" description="Edge Mach number at heating station body_x15_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[137]" valueReference="770" description="Edge Mach number at heating station body_x15_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[138]" valueReference="771" description="Edge Mach number at heating station body_x16_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[139]" valueReference="772" description="Edge Mach number at heating station body_x16_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[140]" valueReference="773" description="Edge Mach number at heating station body_x16_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[141]" valueReference="774" description="Edge Mach number at heating station body_x16_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[142]" valueReference="775" description="Edge Mach number at heating station body_x16_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[143]" valueReference="776" description="Edge Mach number at heating station body_x16_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[144]" valueReference="777" description="Edge Mach number at heating station body_x16_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[145]" valueReference="778" description="Edge Mach number at heating station body_x16_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[146]" valueReference="779" description="Edge Mach number at heating station body_x17_p022" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[147]" valueReference="780" description="Edge Mach number at heating station body_x17_p067" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[148]" valueReference="781" description="Edge Mach number at heating station body_x17_p112" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[149]" valueReference="782" description="Edge Mach number at heating station body_x17_p157" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[150]" valueReference="783" description="Edge Mach number at heating station body_x17_p202" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[151]" valueReference="784" description="Edge Mach number at heating station body_x17_p247" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[152]" valueReference="785" description="Edge Mach number at heating station body_x17_p292" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[153]" valueReference="786" description="Edge Mach number at heating station body_x17_p337" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[154]" valueReference="787" description="Edge Mach number at heating station fin1_le_s0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[155]" valueReference="788" description="Edge Mach number at heating station fin1_p_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[156]" valueReference="789" description="Edge Mach number at heating station fin1_p_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[157]" valueReference="790" description="Edge Mach number at heating station fin1_p_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[158]" valueReference="791" description="Edge Mach number at heating station fin1_p_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[159]" valueReference="792" description="Edge Mach number at heating station fin1_n_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[160]" valueReference="793" description="Edge Mach number at heating station fin1_n_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[161]" valueReference="794" description="Edge Mach number at heating station fin1_n_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[162]" valueReference="795" description="Edge Mach number at heating station fin1_n_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[163]" valueReference="796" description="Edge Mach number at heating station fin1_le_s1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[164]" valueReference="797" description="Edge Mach number at heating station fin1_p_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[165]" valueReference="798" description="Edge Mach number at heating station fin1_p_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[166]" valueReference="799" description="Edge Mach number at heating station fin1_p_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[167]" valueReference="800" description="Edge Mach number at heating station fin1_p_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[168]" valueReference="801" description="Edge Mach number at heating station fin1_n_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[169]" valueReference="802" description="Edge Mach number at heating station fin1_n_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[170]" valueReference="803" description="Edge Mach number at heating station fin1_n_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[171]" valueReference="804" description="Edge Mach number at heating station fin1_n_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[172]" valueReference="805" description="Edge Mach number at heating station fin1_le_s2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[173]" valueReference="806" description="Edge Mach number at heating station fin1_p_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[174]" valueReference="807" description="Edge Mach number at heating station fin1_p_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[175]" valueReference="808" description="Edge Mach number at heating station fin1_p_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[176]" valueReference="809" description="Edge Mach number at heating station fin1_p_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[177]" valueReference="810" description="Edge Mach number at heating station fin1_n_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[178]" valueReference="811" description="Edge Mach number at heating station fin1_n_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[179]" valueReference="812" description="Edge Mach number at heating station fin1_n_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[180]" valueReference="813" description="Edge Mach number at heating station fin1_n_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[181]" valueReference="814" description="Edge Mach number at heating station fin1_le_s3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[182]" valueReference="815" description="Edge Mach number at heating station fin1_p_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[183]" valueReference="816" description="Edge Mach number at heating station fin1_p_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[184]" valueReference="817" description="Edge Mach number at heating station fin1_p_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[185]" valueReference="818" description="Edge Mach number at heating station fin1_p_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[186]" valueReference="819" description="Edge Mach number at heating station fin1_n_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[187]" valueReference="820" description="Edge Mach number at heating station fin1_n_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[188]" valueReference="821" description="Edge Mach number at heating station fin1_n_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[189]" valueReference="822" description="Edge Mach number at heating station fin1_n_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[190]" valueReference="823" description="Edge Mach number at heating station fin2_le_s0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[191]" valueReference="824" description="Edge Mach number at heating station fin2_p_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[192]" valueReference="825" description="Edge Mach number at heating station fin2_p_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[193]" valueReference="826" description="Edge Mach number at heating station fin2_p_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[194]" valueReference="827" description="Edge Mach number at heating station fin2_p_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[195]" valueReference="828" description="Edge Mach number at heating station fin2_n_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[196]" valueReference="829" description="Edge Mach number at heating station fin2_n_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[197]" valueReference="830" description="Edge Mach number at heating station fin2_n_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[198]" valueReference="831" description="Edge Mach number at heating station fin2_n_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[199]" valueReference="832" description="Edge Mach number at heating station fin2_le_s1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[200]" valueReference="833" description="Edge Mach number at heating station fin2_p_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[201]" valueReference="834" description="Edge Mach number at heating station fin2_p_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[202]" valueReference="835" description="Edge Mach number at heating station fin2_p_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[203]" valueReference="836" description="Edge Mach number at heating station fin2_p_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[204]" valueReference="837" description="Edge Mach number at heating station fin2_n_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[205]" valueReference="838" description="Edge Mach number at heating station fin2_n_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[206]" valueReference="839" description="Edge Mach number at heating station fin2_n_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[207]" valueReference="840" description="Edge Mach number at heating station fin2_n_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[208]" valueReference="841" description="Edge Mach number at heating station fin2_le_s2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[209]" valueReference="842" description="Edge Mach number at heating station fin2_p_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[210]" valueReference="843" description="Edge Mach number at heating station fin2_p_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[211]" valueReference="844" description="Edge Mach number at heating station fin2_p_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[212]" valueReference="845" description="Edge Mach number at heating station fin2_p_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[213]" valueReference="846" description="Edge Mach number at heating station fin2_n_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[214]" valueReference="847" description="Edge Mach number at heating station fin2_n_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[215]" valueReference="848" description="Edge Mach number at heating station fin2_n_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[216]" valueReference="849" description="Edge Mach number at heating station fin2_n_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[217]" valueReference="850" description="Edge Mach number at heating station fin2_le_s3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[218]" valueReference="851" description="Edge Mach number at heating station fin2_p_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[219]" valueReference="852" description="Edge Mach number at heating station fin2_p_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[220]" valueReference="853" description="Edge Mach number at heating station fin2_p_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[221]" valueReference="854" description="Edge Mach number at heating station fin2_p_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[222]" valueReference="855" description="Edge Mach number at heating station fin2_n_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[223]" valueReference="856" description="Edge Mach number at heating station fin2_n_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[224]" valueReference="857" description="Edge Mach number at heating station fin2_n_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[225]" valueReference="858" description="Edge Mach number at heating station fin2_n_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[226]" valueReference="859" description="Edge Mach number at heating station fin3_le_s0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[227]" valueReference="860" description="Edge Mach number at heating station fin3_p_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[228]" valueReference="861" description="Edge Mach number at heating station fin3_p_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[229]" valueReference="862" description="Edge Mach number at heating station fin3_p_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[230]" valueReference="863" description="Edge Mach number at heating station fin3_p_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[231]" valueReference="864" description="Edge Mach number at heating station fin3_n_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[232]" valueReference="865" description="Edge Mach number at heating station fin3_n_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[233]" valueReference="866" description="Edge Mach number at heating station fin3_n_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[234]" valueReference="867" description="Edge Mach number at heating station fin3_n_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[235]" valueReference="868" description="Edge Mach number at heating station fin3_le_s1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[236]" valueReference="869" description="Edge Mach number at heating station fin3_p_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[237]" valueReference="870" description="Edge Mach number at heating station fin3_p_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[238]" valueReference="871" description="Edge Mach number at heating station fin3_p_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[239]" valueReference="872" description="Edge Mach number at heating station fin3_p_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[240]" valueReference="873" description="Edge Mach number at heating station fin3_n_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[241]" valueReference="874" description="Edge Mach number at heating station fin3_n_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[242]" valueReference="875" description="Edge Mach number at heating station fin3_n_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[243]" valueReference="876" description="Edge Mach number at heating station fin3_n_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[244]" valueReference="877" description="Edge Mach number at heating station fin3_le_s2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[245]" valueReference="878" description="Edge Mach number at heating station fin3_p_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[246]" valueReference="879" description="Edge Mach number at heating station fin3_p_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[247]" valueReference="880" description="Edge Mach number at heating station fin3_p_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[248]" valueReference="881" description="Edge Mach number at heating station fin3_p_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[249]" valueReference="882" description="Edge Mach number at heating station fin3_n_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[250]" valueReference="883" description="Edge Mach number at heating station fin3_n_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[251]" valueReference="884" description="Edge Mach number at heating station fin3_n_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[252]" valueReference="885" description="Edge Mach number at heating station fin3_n_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[253]" valueReference="886" description="Edge Mach number at heating station fin3_le_s3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[254]" valueReference="887" description="Edge Mach number at heating station fin3_p_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[255]" valueReference="888" description="Edge Mach number at heating station fin3_p_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[256]" valueReference="889" description="Edge Mach number at heating station fin3_p_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[257]" valueReference="890" description="Edge Mach number at heating station fin3_p_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[258]" valueReference="891" description="Edge Mach number at heating station fin3_n_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[259]" valueReference="892" description="Edge Mach number at heating station fin3_n_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[260]" valueReference="893" description="Edge Mach number at heating station fin3_n_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[261]" valueReference="894" description="Edge Mach number at heating station fin3_n_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[262]" valueReference="895" description="Edge Mach number at heating station fin4_le_s0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[263]" valueReference="896" description="Edge Mach number at heating station fin4_p_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[264]" valueReference="897" description="Edge Mach number at heating station fin4_p_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[265]" valueReference="898" description="Edge Mach number at heating station fin4_p_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[266]" valueReference="899" description="Edge Mach number at heating station fin4_p_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[267]" valueReference="900" description="Edge Mach number at heating station fin4_n_s0_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[268]" valueReference="901" description="Edge Mach number at heating station fin4_n_s0_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[269]" valueReference="902" description="Edge Mach number at heating station fin4_n_s0_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[270]" valueReference="903" description="Edge Mach number at heating station fin4_n_s0_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[271]" valueReference="904" description="Edge Mach number at heating station fin4_le_s1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[272]" valueReference="905" description="Edge Mach number at heating station fin4_p_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[273]" valueReference="906" description="Edge Mach number at heating station fin4_p_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[274]" valueReference="907" description="Edge Mach number at heating station fin4_p_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[275]" valueReference="908" description="Edge Mach number at heating station fin4_p_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[276]" valueReference="909" description="Edge Mach number at heating station fin4_n_s1_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[277]" valueReference="910" description="Edge Mach number at heating station fin4_n_s1_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[278]" valueReference="911" description="Edge Mach number at heating station fin4_n_s1_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[279]" valueReference="912" description="Edge Mach number at heating station fin4_n_s1_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[280]" valueReference="913" description="Edge Mach number at heating station fin4_le_s2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[281]" valueReference="914" description="Edge Mach number at heating station fin4_p_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[282]" valueReference="915" description="Edge Mach number at heating station fin4_p_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[283]" valueReference="916" description="Edge Mach number at heating station fin4_p_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[284]" valueReference="917" description="Edge Mach number at heating station fin4_p_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[285]" valueReference="918" description="Edge Mach number at heating station fin4_n_s2_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[286]" valueReference="919" description="Edge Mach number at heating station fin4_n_s2_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[287]" valueReference="920" description="Edge Mach number at heating station fin4_n_s2_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[288]" valueReference="921" description="Edge Mach number at heating station fin4_n_s2_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[289]" valueReference="922" description="Edge Mach number at heating station fin4_le_s3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[290]" valueReference="923" description="Edge Mach number at heating station fin4_p_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[291]" valueReference="924" description="Edge Mach number at heating station fin4_p_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[292]" valueReference="925" description="Edge Mach number at heating station fin4_p_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[293]" valueReference="926" description="Edge Mach number at heating station fin4_p_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[294]" valueReference="927" description="Edge Mach number at heating station fin4_n_s3_c0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[295]" valueReference="928" description="Edge Mach number at heating station fin4_n_s3_c1" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[296]" valueReference="929" description="Edge Mach number at heating station fin4_n_s3_c2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M_e[297]" valueReference="930" description="Edge Mach number at heating station fin4_n_s3_c3" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="V_e[1]" valueReference="931" description="Edge velocity at heating station stagnation" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[2]" valueReference="932" description="Edge velocity at heating station nose_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[3]" valueReference="933" description="Edge velocity at heating station nose_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[4]" valueReference="934" description="Edge velocity at heating station nose_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[5]" valueReference="935" description="Edge velocity at heating station nose_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[6]" valueReference="936" description="Edge velocity at heating station nose_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[7]" valueReference="937" description="Edge velocity at heating station nose_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[8]" valueReference="938" description="Edge velocity at heating station nose_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[9]" valueReference="939" description="Edge velocity at heating station nose_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[10]" valueReference="940" description="Edge velocity at heating station body_x00_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[11]" valueReference="941" description="Edge velocity at heating station body_x00_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[12]" valueReference="942" description="Edge velocity at heating station body_x00_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[13]" valueReference="943" description="Edge velocity at heating station body_x00_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[14]" valueReference="944" description="Edge velocity at heating station body_x00_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[15]" valueReference="945" description="Edge velocity at heating station body_x00_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[16]" valueReference="946" description="Edge velocity at heating station body_x00_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[17]" valueReference="947" description="Edge velocity at heating station body_x00_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[18]" valueReference="948" description="Edge velocity at heating station body_x01_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[19]" valueReference="949" description="Edge velocity at heating station body_x01_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[20]" valueReference="950" description="Edge velocity at heating station body_x01_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[21]" valueReference="951" description="Edge velocity at heating station body_x01_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[22]" valueReference="952" description="Edge velocity at heating station body_x01_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[23]" valueReference="953" description="Edge velocity at heating station body_x01_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[24]" valueReference="954" description="Edge velocity at heating station body_x01_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[25]" valueReference="955" description="Edge velocity at heating station body_x01_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[26]" valueReference="956" description="Edge velocity at heating station body_x02_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[27]" valueReference="957" description="Edge velocity at heating station body_x02_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[28]" valueReference="958" description="Edge velocity at heating station body_x02_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[29]" valueReference="959" description="Edge velocity at heating station body_x02_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[30]" valueReference="960" description="Edge velocity at heating station body_x02_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[31]" valueReference="961" description="Edge velocity at heating station body_x02_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[32]" valueReference="962" description="Edge velocity at heating station body_x02_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[33]" valueReference="963" description="Edge velocity at heating station body_x02_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[34]" valueReference="964" description="Edge velocity at heating station body_x03_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[35]" valueReference="965" description="Edge velocity at heating station body_x03_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[36]" valueReference="966" description="Edge velocity at heating station body_x03_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[37]" valueReference="967" description="Edge velocity at heating station body_x03_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[38]" valueReference="968" description="Edge velocity at heating station body_x03_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[39]" valueReference="969" description="Edge velocity at heating station body_x03_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[40]" valueReference="970" description="Edge velocity at heating station body_x03_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[41]" valueReference="971" description="Edge velocity at heating station body_x03_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[42]" valueReference="972" description="Edge velocity at heating station body_x04_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[43]" valueReference="973" description="Edge velocity at heating station body_x04_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[44]" valueReference="974" description="Edge velocity at heating station body_x04_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[45]" valueReference="975" description="Edge velocity at heating station body_x04_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[46]" valueReference="976" description="Edge velocity at heating station body_x04_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[47]" valueReference="977" description="Edge velocity at heating station body_x04_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[48]" valueReference="978" description="Edge velocity at heating station body_x04_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[49]" valueReference="979" description="Edge velocity at heating station body_x04_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[50]" valueReference="980" description="Edge velocity at heating station body_x05_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[51]" valueReference="981" description="Edge velocity at heating station body_x05_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[52]" valueReference="982" description="Edge velocity at heating station body_x05_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[53]" valueReference="983" description="Edge velocity at heating station body_x05_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[54]" valueReference="984" description="Edge velocity at heating station body_x05_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[55]" valueReference="985" description="Edge velocity at heating station body_x05_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[56]" valueReference="986" description="Edge velocity at heating station body_x05_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[57]" valueReference="987" description="Edge velocity at heating station body_x05_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[58]" valueReference="988" description="Edge velocity at heating station body_x06_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[59]" valueReference="989" description="Edge velocity at heating station body_x06_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[60]" valueReference="990" description="Edge velocity at heating station body_x06_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[61]" valueReference="991" description="Edge velocity at heating station body_x06_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[62]" valueReference="992" description="Edge velocity at heating station body_x06_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[63]" valueReference="993" description="Edge velocity at heating station body_x06_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[64]" valueReference="994" description="Edge velocity at heating station body_x06_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[65]" valueReference="995" description="Edge velocity at heating station body_x06_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[66]" valueReference="996" description="Edge velocity at heating station body_x07_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[67]" valueReference="997" description="Edge velocity at heating station body_x07_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[68]" valueReference="998" description="Edge velocity at heating station body_x07_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[69]" valueReference="999" description="Edge velocity at heating station body_x07_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[70]" valueReference="1000" description="Edge velocity at heating station body_x07_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[71]" valueReference="1001" description="Edge velocity at heating station body_x07_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[72]" valueReference="1002" description="Edge velocity at heating station body_x07_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[73]" valueReference="1003" description="Edge velocity at heating station body_x07_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[74]" valueReference="1004" description="Edge velocity at heating station body_x08_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[75]" valueReference="1005" description="Edge velocity at heating station body_x08_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[76]" valueReference="1006" description="Edge velocity at heating station body_x08_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[77]" valueReference="1007" description="Edge velocity at heating station body_x08_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[78]" valueReference="1008" description="Edge velocity at heating station body_x08_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[79]" valueReference="1009" description="Edge velocity at heating station body_x08_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[80]" valueReference="1010" description="Edge velocity at heating station body_x08_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[81]" valueReference="1011" description="Edge velocity at heating station body_x08_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[82]" valueReference="1012" description="Edge velocity at heating station body_x09_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[83]" valueReference="1013" description="Edge velocity at heating station body_x09_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[84]" valueReference="1014" description="Edge velocity at heating station body_x09_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[85]" valueReference="1015" description="Edge velocity at heating station body_x09_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[86]" valueReference="1016" description="Edge velocity at heating station body_x09_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[87]" valueReference="1017" description="Edge velocity at heating station body_x09_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[88]" valueReference="1018" description="Edge velocity at heating station body_x09_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[89]" valueReference="1019" description="Edge velocity at heating station body_x09_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[90]" valueReference="1020" description="Edge velocity at heating station body_x10_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[91]" valueReference="1021" description="Edge velocity at heating station body_x10_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[92]" valueReference="1022" description="Edge velocity at heating station body_x10_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[93]" valueReference="1023" description="Edge velocity at heating station body_x10_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[94]" valueReference="1024" description="Edge velocity at heating station body_x10_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[95]" valueReference="1025" description="Edge velocity at heating station body_x10_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[96]" valueReference="1026" description="Edge velocity at heating station body_x10_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[97]" valueReference="1027" description="Edge velocity at heating station body_x10_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[98]" valueReference="1028" description="Edge velocity at heating station body_x11_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[99]" valueReference="1029" description="Edge velocity at heating station body_x11_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[100]" valueReference="1030" description="Edge velocity at heating station body_x11_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[101]" valueReference="1031" description="Edge velocity at heating station body_x11_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[102]" valueReference="1032" description="Edge velocity at heating station body_x11_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[103]" valueReference="1033" description="Edge velocity at heating station body_x11_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[104]" valueReference="1034" description="Edge velocity at heating station body_x11_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[105]" valueReference="1035" description="Edge velocity at heating station body_x11_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[106]" valueReference="1036" description="Edge velocity at heating station body_x12_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[107]" valueReference="1037" description="Edge velocity at heating station body_x12_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[108]" valueReference="1038" description="Edge velocity at heating station body_x12_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[109]" valueReference="1039" description="Edge velocity at heating station body_x12_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[110]" valueReference="1040" description="Edge velocity at heating station body_x12_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[111]" valueReference="1041" description="Edge velocity at heating station body_x12_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[112]" valueReference="1042" description="Edge velocity at heating station body_x12_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[113]" valueReference="1043" description="Edge velocity at heating station body_x12_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[114]" valueReference="1044" description="Edge velocity at heating station body_x13_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[115]" valueReference="1045" description="Edge velocity at heating station body_x13_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[116]" valueReference="1046" description="Edge velocity at heating station body_x13_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[117]" valueReference="1047" description="Edge velocity at heating station body_x13_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[118]" valueReference="1048" description="Edge velocity at heating station body_x13_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[119]" valueReference="1049" description="Edge velocity at heating station body_x13_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[120]" valueReference="1050" description="Edge velocity at heating station body_x13_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[121]" valueReference="1051" description="Edge velocity at heating station body_x13_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[122]" valueReference="1052" description="Edge velocity at heating station body_x14_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[123]" valueReference="1053" description="Edge velocity at heating station body_x14_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[124]" valueReference="1054" description="Edge velocity at heating station body_x14_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[125]" valueReference="1055" description="Edge velocity at heating station body_x14_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[126]" valueReference="1056" description="Edge velocity at heating station body_x14_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[127]" valueReference="1057" description="Edge velocity at heating station body_x14_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[128]" valueReference="1058" description="Edge velocity at heating station body_x14_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[129]" valueReference="1059" description="Edge velocity at heating station body_x14_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[130]" valueReference="1060" description="Edge velocity at heating station body_x15_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[131]" valueReference="1061" description="Edge velocity at heating station body_x15_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[132]" valueReference="1062" description="Edge velocity at heating station body_x15_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[133]" valueReference="1063" description="Edge velocity at heating station body_x15_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[134]" valueReference="1064" description="Edge velocity at heating station body_x15_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[135]" valueReference="1065" description="Edge velocity at heating station body_x15_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[136]" valueReference="1066" description="Edge velocity at heating station body_x15_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[137]" valueReference="1067" description="Edge velocity at heating station body_x15_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[138]" valueReference="1068" description="Edge velocity at heating station body_x16_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[139]" valueReference="1069" description="Edge velocity at heating station body_x16_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[140]" valueReference="1070" description="Edge velocity at heating station body_x16_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[141]" valueReference="1071" description="Edge velocity at heating station body_x16_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[142]" valueReference="1072" description="Edge velocity at heating station body_x16_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[143]" valueReference="1073" description="Edge velocity at heating station body_x16_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[144]" valueReference="1074" description="Edge velocity at heating station body_x16_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[145]" valueReference="1075" description="Edge velocity at heating station body_x16_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[146]" valueReference="1076" description="Edge velocity at heating station body_x17_p022" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[147]" valueReference="1077" description="Edge velocity at heating station body_x17_p067" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[148]" valueReference="1078" description="Edge velocity at heating station body_x17_p112" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[149]" valueReference="1079" description="Edge velocity at heating station body_x17_p157" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[150]" valueReference="1080" description="Edge velocity at heating station body_x17_p202" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[151]" valueReference="1081" description="Edge velocity at heating station body_x17_p247" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[152]" valueReference="1082" description="Edge velocity at heating station body_x17_p292" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[153]" valueReference="1083" description="Edge velocity at heating station body_x17_p337" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[154]" valueReference="1084" description="Edge velocity at heating station fin1_le_s0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[155]" valueReference="1085" description="Edge velocity at heating station fin1_p_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[156]" valueReference="1086" description="Edge velocity at heating station fin1_p_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[157]" valueReference="1087" description="Edge velocity at heating station fin1_p_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[158]" valueReference="1088" description="Edge velocity at heating station fin1_p_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[159]" valueReference="1089" description="Edge velocity at heating station fin1_n_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[160]" valueReference="1090" description="Edge velocity at heating station fin1_n_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[161]" valueReference="1091" description="Edge velocity at heating station fin1_n_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[162]" valueReference="1092" description="Edge velocity at heating station fin1_n_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[163]" valueReference="1093" description="Edge velocity at heating station fin1_le_s1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[164]" valueReference="1094" description="Edge velocity at heating station fin1_p_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[165]" valueReference="1095" description="Edge velocity at heating station fin1_p_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[166]" valueReference="1096" description="Edge velocity at heating station fin1_p_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[167]" valueReference="1097" description="Edge velocity at heating station fin1_p_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[168]" valueReference="1098" description="Edge velocity at heating station fin1_n_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[169]" valueReference="1099" description="Edge velocity at heating station fin1_n_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[170]" valueReference="1100" description="Edge velocity at heating station fin1_n_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[171]" valueReference="1101" description="Edge velocity at heating station fin1_n_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[172]" valueReference="1102" description="Edge velocity at heating station fin1_le_s2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[173]" valueReference="1103" description="Edge velocity at heating station fin1_p_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[174]" valueReference="1104" description="Edge velocity at heating station fin1_p_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[175]" valueReference="1105" description="Edge velocity at heating station fin1_p_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[176]" valueReference="1106" description="Edge velocity at heating station fin1_p_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[177]" valueReference="1107" description="Edge velocity at heating station fin1_n_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[178]" valueReference="1108" description="Edge velocity at heating station fin1_n_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[179]" valueReference="1109" description="Edge velocity at heating station fin1_n_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[180]" valueReference="1110" description="Edge velocity at heating station fin1_n_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[181]" valueReference="1111" description="Edge velocity at heating station fin1_le_s3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[182]" valueReference="1112" description="Edge velocity at heating station fin1_p_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[183]" valueReference="1113" description="Edge velocity at heating station fin1_p_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[184]" valueReference="1114" description="Edge velocity at heating station fin1_p_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[185]" valueReference="1115" description="Edge velocity at heating station fin1_p_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[186]" valueReference="1116" description="Edge velocity at heating station fin1_n_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[187]" valueReference="1117" description="Edge velocity at heating station fin1_n_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[188]" valueReference="1118" description="Edge velocity at heating station fin1_n_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[189]" valueReference="1119" description="Edge velocity at heating station fin1_n_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[190]" valueReference="1120" description="Edge velocity at heating station fin2_le_s0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[191]" valueReference="1121" description="Edge velocity at heating station fin2_p_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[192]" valueReference="1122" description="Edge velocity at heating station fin2_p_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[193]" valueReference="1123" description="Edge velocity at heating station fin2_p_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[194]" valueReference="1124" description="Edge velocity at heating station fin2_p_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[195]" valueReference="1125" description="Edge velocity at heating station fin2_n_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[196]" valueReference="1126" description="Edge velocity at heating station fin2_n_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[197]" valueReference="1127" description="Edge velocity at heating station fin2_n_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[198]" valueReference="1128" description="Edge velocity at heating station fin2_n_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[199]" valueReference="1129" description="Edge velocity at heating station fin2_le_s1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[200]" valueReference="1130" description="Edge velocity at heating station fin2_p_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[201]" valueReference="1131" description="Edge velocity at heating station fin2_p_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[202]" valueReference="1132" description="Edge velocity at heating station fin2_p_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[203]" valueReference="1133" description="Edge velocity at heating station fin2_p_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[204]" valueReference="1134" description="Edge velocity at heating station fin2_n_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[205]" valueReference="1135" description="Edge velocity at heating station fin2_n_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[206]" valueReference="1136" description="Edge velocity at heating station fin2_n_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[207]" valueReference="1137" description="Edge velocity at heating station fin2_n_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[208]" valueReference="1138" description="Edge velocity at heating station fin2_le_s2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[209]" valueReference="1139" description="Edge velocity at heating station fin2_p_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[210]" valueReference="1140" description="Edge velocity at heating station fin2_p_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[211]" valueReference="1141" description="Edge velocity at heating station fin2_p_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[212]" valueReference="1142" description="Edge velocity at heating station fin2_p_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[213]" valueReference="1143" description="Edge velocity at heating station fin2_n_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[214]" valueReference="1144" description="Edge velocity at heating station fin2_n_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[215]" valueReference="1145" description="Edge velocity at heating station fin2_n_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[216]" valueReference="1146" description="Edge velocity at heating station fin2_n_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[217]" valueReference="1147" description="Edge velocity at heating station fin2_le_s3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[218]" valueReference="1148" description="Edge velocity at heating station fin2_p_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[219]" valueReference="1149" description="Edge velocity at heating station fin2_p_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[220]" valueReference="1150" description="Edge velocity at heating station fin2_p_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[221]" valueReference="1151" description="Edge velocity at heating station fin2_p_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[222]" valueReference="1152" description="Edge velocity at heating station fin2_n_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[223]" valueReference="1153" description="Edge velocity at heating station fin2_n_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[224]" valueReference="1154" description="Edge velocity at heating station fin2_n_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[225]" valueReference="1155" description="Edge velocity at heating station fin2_n_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[226]" valueReference="1156" description="Edge velocity at heating station fin3_le_s0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[227]" valueReference="1157" description="Edge velocity at heating station fin3_p_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[228]" valueReference="1158" description="Edge velocity at heating station fin3_p_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[229]" valueReference="1159" description="Edge velocity at heating station fin3_p_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[230]" valueReference="1160" description="Edge velocity at heating station fin3_p_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[231]" valueReference="1161" description="Edge velocity at heating station fin3_n_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[232]" valueReference="1162" description="Edge velocity at heating station fin3_n_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[233]" valueReference="1163" description="Edge velocity at heating station fin3_n_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[234]" valueReference="1164" description="Edge velocity at heating station fin3_n_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[235]" valueReference="1165" description="Edge velocity at heating station fin3_le_s1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[236]" valueReference="1166" description="Edge velocity at heating station fin3_p_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[237]" valueReference="1167" description="Edge velocity at heating station fin3_p_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[238]" valueReference="1168" description="Edge velocity at heating station fin3_p_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[239]" valueReference="1169" description="Edge velocity at heating station fin3_p_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[240]" valueReference="1170" description="Edge velocity at heating station fin3_n_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[241]" valueReference="1171" description="Edge velocity at heating station fin3_n_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[242]" valueReference="1172" description="Edge velocity at heating station fin3_n_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[243]" valueReference="1173" description="Edge velocity at heating station fin3_n_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[244]" valueReference="1174" description="Edge velocity at heating station fin3_le_s2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[245]" valueReference="1175" description="Edge velocity at heating station fin3_p_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[246]" valueReference="1176" description="Edge velocity at heating station fin3_p_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[247]" valueReference="1177" description="Edge velocity at heating station fin3_p_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[248]" valueReference="1178" description="Edge velocity at heating station fin3_p_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[249]" valueReference="1179" description="Edge velocity at heating station fin3_n_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[250]" valueReference="1180" description="Edge velocity at heating station fin3_n_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[251]" valueReference="1181" description="Edge velocity at heating station fin3_n_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[252]" valueReference="1182" description="Edge velocity at heating station fin3_n_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[253]" valueReference="1183" description="Edge velocity at heating station fin3_le_s3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[254]" valueReference="1184" description="Edge velocity at heating station fin3_p_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[255]" valueReference="1185" description="Edge velocity at heating station fin3_p_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[256]" valueReference="1186" description="Edge velocity at heating station fin3_p_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[257]" valueReference="1187" description="Edge velocity at heating station fin3_p_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[258]" valueReference="1188" description="Edge velocity at heating station fin3_n_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[259]" valueReference="1189" description="Edge velocity at heating station fin3_n_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[260]" valueReference="1190" description="Edge velocity at heating station fin3_n_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[261]" valueReference="1191" description="Edge velocity at heating station fin3_n_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[262]" valueReference="1192" description="Edge velocity at heating station fin4_le_s0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[263]" valueReference="1193" description="Edge velocity at heating station fin4_p_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[264]" valueReference="1194" description="Edge velocity at heating station fin4_p_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[265]" valueReference="1195" description="Edge velocity at heating station fin4_p_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[266]" valueReference="1196" description="Edge velocity at heating station fin4_p_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[267]" valueReference="1197" description="Edge velocity at heating station fin4_n_s0_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[268]" valueReference="1198" description="Edge velocity at heating station fin4_n_s0_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[269]" valueReference="1199" description="Edge velocity at heating station fin4_n_s0_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[270]" valueReference="1200" description="Edge velocity at heating station fin4_n_s0_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[271]" valueReference="1201" description="Edge velocity at heating station fin4_le_s1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[272]" valueReference="1202" description="Edge velocity at heating station fin4_p_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[273]" valueReference="1203" description="Edge velocity at heating station fin4_p_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[274]" valueReference="1204" description="Edge velocity at heating station fin4_p_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[275]" valueReference="1205" description="Edge velocity at heating station fin4_p_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[276]" valueReference="1206" description="Edge velocity at heating station fin4_n_s1_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[277]" valueReference="1207" description="Edge velocity at heating station fin4_n_s1_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[278]" valueReference="1208" description="Edge velocity at heating station fin4_n_s1_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[279]" valueReference="1209" description="Edge velocity at heating station fin4_n_s1_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[280]" valueReference="1210" description="Edge velocity at heating station fin4_le_s2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[281]" valueReference="1211" description="Edge velocity at heating station fin4_p_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[282]" valueReference="1212" description="Edge velocity at heating station fin4_p_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[283]" valueReference="1213" description="Edge velocity at heating station fin4_p_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[284]" valueReference="1214" description="Edge velocity at heating station fin4_p_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[285]" valueReference="1215" description="Edge velocity at heating station fin4_n_s2_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[286]" valueReference="1216" description="Edge velocity at heating station fin4_n_s2_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[287]" valueReference="1217" description="Edge velocity at heating station fin4_n_s2_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[288]" valueReference="1218" description="Edge velocity at heating station fin4_n_s2_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[289]" valueReference="1219" description="Edge velocity at heating station fin4_le_s3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[290]" valueReference="1220" description="Edge velocity at heating station fin4_p_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[291]" valueReference="1221" description="Edge velocity at heating station fin4_p_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[292]" valueReference="1222" description="Edge velocity at heating station fin4_p_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[293]" valueReference="1223" description="Edge velocity at heating station fin4_p_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[294]" valueReference="1224" description="Edge velocity at heating station fin4_n_s3_c0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[295]" valueReference="1225" description="Edge velocity at heating station fin4_n_s3_c1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[296]" valueReference="1226" description="Edge velocity at heating station fin4_n_s3_c2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_e[297]" valueReference="1227" description="Edge velocity at heating station fin4_n_s3_c3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="209" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="224" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="227" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="229" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="294" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="295" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="296" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="297" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="298" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="301" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="304" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="305" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="307" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="311" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="314" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="315" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="316" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="317" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="318" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="319" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="320" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="321" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="322" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="323" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="331" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="332" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="333" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="334" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="335" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="336" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="337" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="338" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="339" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="340" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="341" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="342" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="343" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="344" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="345" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="346" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="347" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="349" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="350" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="351" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="352" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="353" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="354" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="370" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="371" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="372" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="373" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="374" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="375" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="376" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="377" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="378" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="379" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="380" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="381" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="382" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="383" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="384" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="385" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="386" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="387" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="388" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="389" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="390" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="391" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="392" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="393" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="394" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="395" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="396" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="397" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="398" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="399" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="400" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="401" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="402" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="403" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="404" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="405" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="406" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="407" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="408" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="409" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="412" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="414" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="415" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="416" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="417" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="418" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="419" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="420" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="421" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="422" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="423" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="424" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="425" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="426" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="427" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="428" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="429" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="430" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="431" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="435" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="436" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="437" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="438" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="439" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="440" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="441" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="442" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="443" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="444" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="445" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="446" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="447" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="448" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="449" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="450" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="451" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="452" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="453" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="454" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="455" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="456" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="457" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="458" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="495" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="502" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="503" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="504" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="505" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="506" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="507" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="508" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="509" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="510" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="511" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="512" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="513" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="514" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="515" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="516" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="517" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="518" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="519" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="520" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="521" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="522" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="523" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="524" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="525" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="526" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="527" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="528" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="529" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="530" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="531" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="532" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="533" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="534" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="535" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="536" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="537" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="538" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="539" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="540" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="541" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="542" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="543" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="544" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="545" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="546" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="547" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="548" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="549" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="550" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="551" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="552" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="553" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="554" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="555" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="556" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="557" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="558" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="559" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="560" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="561" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="562" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="563" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="564" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="565" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="566" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="567" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="568" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="569" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="570" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="571" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="572" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="573" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="574" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="575" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="576" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="577" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="578" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="579" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="580" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="581" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="582" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="583" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="584" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="585" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="586" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="587" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="588" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="589" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="590" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="591" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="592" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="593" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="594" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="595" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="596" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="597" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="598" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="599" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="600" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="601" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="602" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="603" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="604" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="605" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="606" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="607" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="608" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="609" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="610" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="611" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="612" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="613" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="614" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="615" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="616" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="617" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="618" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="619" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="620" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="621" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="622" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="623" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="624" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="625" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="626" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="627" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="628" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="629" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="630" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="631" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="632" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="633" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="634" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="635" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="636" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="637" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="638" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="639" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="640" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="641" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="642" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="643" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="644" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="645" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="646" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="647" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="648" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="649" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="650" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="651" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="652" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="653" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="654" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="655" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="656" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="657" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="658" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="659" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="660" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="661" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="662" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="663" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="664" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="665" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="666" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="667" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="668" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="669" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="670" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="671" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="672" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="673" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="674" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="675" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="676" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="677" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="678" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="679" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="680" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="681" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="682" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="683" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="684" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="685" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="686" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="687" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="688" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="689" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="690" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="691" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="692" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="693" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="694" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="695" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="696" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="697" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="698" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="699" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="700" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="701" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="702" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="703" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="704" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="705" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="706" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="707" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="708" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="709" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="710" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="711" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="712" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="713" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="714" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="715" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="716" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="717" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="718" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="719" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="720" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="721" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="722" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="723" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="724" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="725" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="726" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="727" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="728" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="729" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="730" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="731" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="732" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="733" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="734" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="735" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="736" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="737" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="738" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="739" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="740" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="741" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="742" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="743" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="744" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="745" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="746" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="747" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="748" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="749" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="750" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="751" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="752" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="753" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="754" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="755" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="756" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="757" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="758" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="759" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="760" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="761" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="762" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="763" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="764" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="765" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="766" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="767" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="768" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="769" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="770" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="771" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="772" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="773" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="774" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="775" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="776" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="777" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="778" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="779" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="780" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="781" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="782" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="783" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="784" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="785" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="786" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="787" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="788" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="789" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="790" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="791" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="792" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="793" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="794" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="795" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="796" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="797" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="798" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="799" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="800" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="801" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="802" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="803" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="804" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="805" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="806" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="807" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="808" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="809" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="810" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="811" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="812" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="813" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="814" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="815" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="816" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="817" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="818" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="819" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="820" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="821" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="822" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="823" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="824" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="825" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="826" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="827" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="828" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="829" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="830" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="831" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="832" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="833" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="834" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="835" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="836" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="837" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="838" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="839" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="840" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="841" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="842" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="843" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="844" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="845" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="846" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="847" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="848" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="849" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="850" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="851" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="852" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="853" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="854" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="855" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="856" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="857" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="858" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="859" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="860" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="861" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="862" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="863" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="864" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="865" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="866" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="867" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="868" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="869" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="870" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="871" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="872" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="873" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="874" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="875" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="876" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="877" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="878" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="879" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="880" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="881" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="882" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="883" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="884" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="885" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="886" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="887" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="888" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="889" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="890" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="891" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="892" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="893" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="894" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="895" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="896" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="897" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="898" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="899" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="900" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="901" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="902" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="903" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="904" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="905" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="906" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="907" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="908" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="909" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="910" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="911" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="912" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="913" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="914" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="915" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="916" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="917" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="918" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="919" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="920" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="921" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="922" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="923" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="924" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="925" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="926" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="927" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="928" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="929" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="930" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="931" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="932" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="933" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="934" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="935" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="936" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="937" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="938" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="939" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="940" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="941" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="942" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="943" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="944" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="945" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="946" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="947" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="948" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="949" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="950" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="951" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="952" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="953" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="954" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="955" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="956" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="957" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="958" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="959" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="960" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="961" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="962" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="963" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="964" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="965" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="966" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="967" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="968" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="969" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="970" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="971" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="972" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="973" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="974" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="975" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="976" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="977" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="978" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="979" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="980" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="981" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="982" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="983" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="984" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="985" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="986" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="987" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="988" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="989" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="990" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="991" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="992" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="993" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="994" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="995" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="996" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="997" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="998" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="999" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1000" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1001" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1002" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1003" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1004" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1005" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1006" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1007" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1008" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1009" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1010" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1011" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1012" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1013" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1014" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1015" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1016" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1017" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1018" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1019" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1020" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1021" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1022" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1023" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1024" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1025" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1026" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1027" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1028" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1029" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1030" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1031" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1032" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1033" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1034" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1035" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1036" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1037" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1038" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1039" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1040" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1041" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1042" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1043" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1044" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1045" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1046" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1047" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1048" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1049" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1050" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1051" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1052" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1053" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1054" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1055" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1056" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1057" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1058" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1059" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1060" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1061" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1062" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1063" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1064" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1065" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1066" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1067" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1068" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1069" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1070" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1071" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1072" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1073" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1074" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1075" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1076" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1077" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1078" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1079" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1080" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1081" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1082" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1083" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1084" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1085" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1086" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1087" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1088" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1089" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1090" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1091" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1092" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1093" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1094" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1095" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1096" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1097" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1098" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1099" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1100" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1101" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1102" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1103" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1104" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1105" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1106" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1107" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1108" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1109" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1110" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1111" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1112" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1113" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1114" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1115" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1116" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1117" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1118" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1119" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1120" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1121" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1122" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1123" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1124" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1125" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1126" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1127" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1128" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1129" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1130" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1131" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1132" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1133" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1134" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1135" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1136" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1137" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1138" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1139" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1140" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1141" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1142" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1143" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1144" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1145" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1146" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1147" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1148" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1149" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1150" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1151" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1152" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1153" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1154" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1155" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1156" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1157" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1158" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1159" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1160" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1161" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1162" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1163" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1164" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1165" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1166" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1167" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1168" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1169" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1170" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1171" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1172" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1173" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1174" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1175" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1176" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1177" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1178" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1179" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1180" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1181" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1182" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1183" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1184" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1185" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1186" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1187" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1188" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1189" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1190" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1191" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1192" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1193" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1194" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1195" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1196" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1197" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1198" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1199" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1200" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1201" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1202" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1203" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1204" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1205" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1206" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1207" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1208" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1209" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1210" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1211" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1212" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1213" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1214" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1215" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1216" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1217" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1218" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1219" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1220" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1221" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1222" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1223" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1224" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1225" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1226" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1227" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1228" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
