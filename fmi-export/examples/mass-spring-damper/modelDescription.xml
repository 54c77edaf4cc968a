<?xml version="1.0" encoding="UTF-8"?>
<!-- The example FMU of fmi-export: the one source of truth of its interface (build.rs generates
     its variable table). Value references: parameters 1.., input 101, outputs 201.. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MassSpringDamper"
  guid="{8e6ba912-4f28-4f84-9e72-86ffbbbca39f}"
  description="A mass on a spring and a damper driven by a force: m x'' + c x' + k x = F"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="fmi-export"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="MassSpringDamper"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Log messages with status fmi2Error or fmi2Fatal"/>
    <Category name="logStatusWarning" description="Log messages with status fmi2Warning"/>
    <Category name="logAll" description="All categories: enabling it enables every category"/>
    <Category name="logCalls" description="The name of every fmi2 function called"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <ScalarVariable name="m" valueReference="1" causality="parameter" variability="fixed"
      description="Mass, kg; must be &gt; 0">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="tunable"
      description="Spring stiffness, N/m; must be &gt;= 0 (the start gives an undamped frequency of 1 Hz with m = 1 kg)">
      <Real unit="N/m" start="39.47841760435743"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="3" causality="parameter" variability="tunable"
      description="Damping coefficient, N.s/m; must be &gt;= 0">
      <Real unit="N.s/m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed"
      description="Initial displacement, m">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="5" causality="parameter" variability="fixed"
      description="Initial velocity, m/s">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F" valueReference="101" causality="input" variability="continuous"
      description="External force on the mass, N, positive along x; held over a communication step">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="201" causality="output" variability="continuous"
      description="Displacement from the spring's rest position, m">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="202" causality="output" variability="continuous"
      description="Velocity dx/dt, m/s">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- x and v are states: they do not depend on F at the same communication point. -->
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
