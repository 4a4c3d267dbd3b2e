<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="InletDrag" guid="{61db1083-71d4-9d60-0255-18028e10aa25}" generationTool="hsv-cosim 0.1.0 (PythonFMU 0.7.0)" variableNamingConvention="structured" author="hsv-cosim developers" license="MIT" version="0.1.0+850928577deb" description="Extra drag of a factor on the aerodynamic drag (the seed's 1.5 for the IC3X's undescribed scramjet inlet, 6.2.3): the aero FMU's force and the body's alpha, beta in, (factor - 1) D against the velocity out as a body-axes force for a 6-DOF load port.">
  <CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="InletDrag" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
      <Build id="0.1.0+850928577deb" codeHash="850928577debbdc0eb62e253ec354e5eb7a4406f65fe341f6a667745775c2ba7" bundle="hsvlib_850928577deb" pythonfmu="0.7.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="factor" valueReference="0" description="Factor on the aerodynamic drag (seed 6.2.3: 1.5 for the IC3X's undescribed scramjet inlet); 1: no extra drag" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero[1]" valueReference="1" description="Aerodynamic force on the vehicle, body axes (the aero FMU's F), component 1" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-10000000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero[2]" valueReference="2" description="Aerodynamic force on the vehicle, body axes (the aero FMU's F), component 2" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-10000000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero[3]" valueReference="3" description="Aerodynamic force on the vehicle, body axes (the aero FMU's F), component 3" causality="input" variability="continuous">
      <Real start="0" unit="N" min="-10000000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="4" description="Angle of attack (the 6-DOF body's alpha)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="5" description="Sideslip angle (the 6-DOF body's beta)" causality="input" variability="continuous">
      <Real start="0" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="6" description="Extra drag force (factor - 1) D against the velocity, body axes (to a 6-DOF load port at the CG), component 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="7" description="Extra drag force (factor - 1) D against the velocity, body axes (to a 6-DOF load port at the CG), component 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="8" description="Extra drag force (factor - 1) D against the velocity, body axes (to a 6-DOF load port at the CG), component 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="D_aero" valueReference="9" description="Drag of F_aero: minus its component along the velocity" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
