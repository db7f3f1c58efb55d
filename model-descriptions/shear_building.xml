<?xml version="1.0" encoding="UTF-8"?>
<!--
  shear_building: N-storey shear building (N <= 20) with linear or Bouc-Wen storeys, damage
  schedules (steps and ramps of k or c), device forces f[i] (docs/interface-contract.md sign: floor i receives
  -f[i], floor i-1 +f[i]) and external floor loads p[i]; presets for the structures of thesis
  chapter 5. All 20 floors are always present; floors above n_storeys output 0.
  The contract: fmus/shear-building-fmu/tests/contract.rs checks it against the variable table
  of fmus/shear-building-fmu/src/variables.rs, both ways. See docs/shear-building.md.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="shear_building"
  guid="{b7e0c3a1-5d2f-4c86-9e1a-7f3b2d6c4e58}"
  description="N-storey shear building: linear or Bouc-Wen storeys, damage schedules, device forces and floor loads"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="shear_building"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="input" variability="continuous" description="Ground acceleration">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="f[1]" valueReference="101" causality="input" variability="continuous" description="Device force in storey 1 (positive resisting positive dv; floor 1 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="f[2]" valueReference="102" causality="input" variability="continuous" description="Device force in storey 2 (positive resisting positive dv; floor 2 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="f[3]" valueReference="103" causality="input" variability="continuous" description="Device force in storey 3 (positive resisting positive dv; floor 3 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="f[4]" valueReference="104" causality="input" variability="continuous" description="Device force in storey 4 (positive resisting positive dv; floor 4 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="f[5]" valueReference="105" causality="input" variability="continuous" description="Device force in storey 5 (positive resisting positive dv; floor 5 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="f[6]" valueReference="106" causality="input" variability="continuous" description="Device force in storey 6 (positive resisting positive dv; floor 6 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="f[7]" valueReference="107" causality="input" variability="continuous" description="Device force in storey 7 (positive resisting positive dv; floor 7 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="f[8]" valueReference="108" causality="input" variability="continuous" description="Device force in storey 8 (positive resisting positive dv; floor 8 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="f[9]" valueReference="109" causality="input" variability="continuous" description="Device force in storey 9 (positive resisting positive dv; floor 9 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="f[10]" valueReference="110" causality="input" variability="continuous" description="Device force in storey 10 (positive resisting positive dv; floor 10 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="f[11]" valueReference="111" causality="input" variability="continuous" description="Device force in storey 11 (positive resisting positive dv; floor 11 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="f[12]" valueReference="112" causality="input" variability="continuous" description="Device force in storey 12 (positive resisting positive dv; floor 12 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="f[13]" valueReference="113" causality="input" variability="continuous" description="Device force in storey 13 (positive resisting positive dv; floor 13 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="f[14]" valueReference="114" causality="input" variability="continuous" description="Device force in storey 14 (positive resisting positive dv; floor 14 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="f[15]" valueReference="115" causality="input" variability="continuous" description="Device force in storey 15 (positive resisting positive dv; floor 15 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="f[16]" valueReference="116" causality="input" variability="continuous" description="Device force in storey 16 (positive resisting positive dv; floor 16 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="f[17]" valueReference="117" causality="input" variability="continuous" description="Device force in storey 17 (positive resisting positive dv; floor 17 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="f[18]" valueReference="118" causality="input" variability="continuous" description="Device force in storey 18 (positive resisting positive dv; floor 18 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="f[19]" valueReference="119" causality="input" variability="continuous" description="Device force in storey 19 (positive resisting positive dv; floor 19 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="f[20]" valueReference="120" causality="input" variability="continuous" description="Device force in storey 20 (positive resisting positive dv; floor 20 receives -f)">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="p[1]" valueReference="201" causality="input" variability="continuous" description="External load on floor 1, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="p[2]" valueReference="202" causality="input" variability="continuous" description="External load on floor 2, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="p[3]" valueReference="203" causality="input" variability="continuous" description="External load on floor 3, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="p[4]" valueReference="204" causality="input" variability="continuous" description="External load on floor 4, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="p[5]" valueReference="205" causality="input" variability="continuous" description="External load on floor 5, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="p[6]" valueReference="206" causality="input" variability="continuous" description="External load on floor 6, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="p[7]" valueReference="207" causality="input" variability="continuous" description="External load on floor 7, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="p[8]" valueReference="208" causality="input" variability="continuous" description="External load on floor 8, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="p[9]" valueReference="209" causality="input" variability="continuous" description="External load on floor 9, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="p[10]" valueReference="210" causality="input" variability="continuous" description="External load on floor 10, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="p[11]" valueReference="211" causality="input" variability="continuous" description="External load on floor 11, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="p[12]" valueReference="212" causality="input" variability="continuous" description="External load on floor 12, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="p[13]" valueReference="213" causality="input" variability="continuous" description="External load on floor 13, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="p[14]" valueReference="214" causality="input" variability="continuous" description="External load on floor 14, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="p[15]" valueReference="215" causality="input" variability="continuous" description="External load on floor 15, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="p[16]" valueReference="216" causality="input" variability="continuous" description="External load on floor 16, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="p[17]" valueReference="217" causality="input" variability="continuous" description="External load on floor 17, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="p[18]" valueReference="218" causality="input" variability="continuous" description="External load on floor 18, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="p[19]" valueReference="219" causality="input" variability="continuous" description="External load on floor 19, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="p[20]" valueReference="220" causality="input" variability="continuous" description="External load on floor 20, positive along x">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="base_shear" valueReference="1" causality="output" variability="continuous" initial="calculated" description="Force of storey 1 into the foundation, s_1 + f[1]">
      <Real unit="N"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="energy_kinetic" valueReference="2" causality="output" variability="continuous" initial="calculated" description="Kinetic energy relative to the ground">
      <Real unit="J"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="energy_input" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Work of -m ag and p on the relative motion">
      <Real unit="J"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="energy_damping" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Energy dissipated by the storey dampers c">
      <Real unit="J"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="energy_restoring" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Work of the restoring forces r (elastic + hysteretic)">
      <Real unit="J"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="energy_device" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Work absorbed by the device forces f">
      <Real unit="J"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="a[1]" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 1">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="a[2]" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 2">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="a[3]" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 3">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="a[4]" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 4">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="a[5]" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 5">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="a[6]" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 6">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="a[7]" valueReference="307" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 7">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="a[8]" valueReference="308" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 8">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="a[9]" valueReference="309" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 9">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="a[10]" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 10">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="a[11]" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 11">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="a[12]" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 12">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="a[13]" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 13">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="a[14]" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 14">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="a[15]" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 15">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="a[16]" valueReference="316" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 16">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="a[17]" valueReference="317" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 17">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="a[18]" valueReference="318" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 18">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="a[19]" valueReference="319" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 19">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="a[20]" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 20">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="x[1]" valueReference="401" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 1 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="x[2]" valueReference="402" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 2 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="x[3]" valueReference="403" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 3 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="x[4]" valueReference="404" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 4 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="x[5]" valueReference="405" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 5 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="x[6]" valueReference="406" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 6 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="x[7]" valueReference="407" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 7 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="x[8]" valueReference="408" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 8 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="x[9]" valueReference="409" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 9 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="x[10]" valueReference="410" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 10 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="x[11]" valueReference="411" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 11 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="x[12]" valueReference="412" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 12 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="x[13]" valueReference="413" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 13 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="x[14]" valueReference="414" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 14 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="x[15]" valueReference="415" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 15 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="x[16]" valueReference="416" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 16 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="x[17]" valueReference="417" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 17 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="x[18]" valueReference="418" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 18 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="x[19]" valueReference="419" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 19 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="x[20]" valueReference="420" causality="output" variability="continuous" initial="calculated" description="Displacement of floor 20 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="v[1]" valueReference="501" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 1 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="v[2]" valueReference="502" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 2 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="v[3]" valueReference="503" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 3 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="v[4]" valueReference="504" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 4 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="v[5]" valueReference="505" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 5 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="v[6]" valueReference="506" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 6 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="v[7]" valueReference="507" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 7 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="v[8]" valueReference="508" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 8 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="v[9]" valueReference="509" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 9 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="v[10]" valueReference="510" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 10 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="v[11]" valueReference="511" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 11 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="v[12]" valueReference="512" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 12 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="v[13]" valueReference="513" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 13 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="v[14]" valueReference="514" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 14 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="v[15]" valueReference="515" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 15 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="v[16]" valueReference="516" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 16 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="v[17]" valueReference="517" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 17 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="v[18]" valueReference="518" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 18 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="v[19]" valueReference="519" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 19 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="v[20]" valueReference="520" causality="output" variability="continuous" initial="calculated" description="Velocity of floor 20 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="d[1]" valueReference="601" causality="output" variability="continuous" initial="calculated" description="Drift of storey 1">
      <Real unit="m"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="d[2]" valueReference="602" causality="output" variability="continuous" initial="calculated" description="Drift of storey 2">
      <Real unit="m"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="d[3]" valueReference="603" causality="output" variability="continuous" initial="calculated" description="Drift of storey 3">
      <Real unit="m"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="d[4]" valueReference="604" causality="output" variability="continuous" initial="calculated" description="Drift of storey 4">
      <Real unit="m"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="d[5]" valueReference="605" causality="output" variability="continuous" initial="calculated" description="Drift of storey 5">
      <Real unit="m"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="d[6]" valueReference="606" causality="output" variability="continuous" initial="calculated" description="Drift of storey 6">
      <Real unit="m"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="d[7]" valueReference="607" causality="output" variability="continuous" initial="calculated" description="Drift of storey 7">
      <Real unit="m"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="d[8]" valueReference="608" causality="output" variability="continuous" initial="calculated" description="Drift of storey 8">
      <Real unit="m"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="d[9]" valueReference="609" causality="output" variability="continuous" initial="calculated" description="Drift of storey 9">
      <Real unit="m"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="d[10]" valueReference="610" causality="output" variability="continuous" initial="calculated" description="Drift of storey 10">
      <Real unit="m"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="d[11]" valueReference="611" causality="output" variability="continuous" initial="calculated" description="Drift of storey 11">
      <Real unit="m"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="d[12]" valueReference="612" causality="output" variability="continuous" initial="calculated" description="Drift of storey 12">
      <Real unit="m"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="d[13]" valueReference="613" causality="output" variability="continuous" initial="calculated" description="Drift of storey 13">
      <Real unit="m"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="d[14]" valueReference="614" causality="output" variability="continuous" initial="calculated" description="Drift of storey 14">
      <Real unit="m"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="d[15]" valueReference="615" causality="output" variability="continuous" initial="calculated" description="Drift of storey 15">
      <Real unit="m"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="d[16]" valueReference="616" causality="output" variability="continuous" initial="calculated" description="Drift of storey 16">
      <Real unit="m"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="d[17]" valueReference="617" causality="output" variability="continuous" initial="calculated" description="Drift of storey 17">
      <Real unit="m"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="d[18]" valueReference="618" causality="output" variability="continuous" initial="calculated" description="Drift of storey 18">
      <Real unit="m"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="d[19]" valueReference="619" causality="output" variability="continuous" initial="calculated" description="Drift of storey 19">
      <Real unit="m"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="d[20]" valueReference="620" causality="output" variability="continuous" initial="calculated" description="Drift of storey 20">
      <Real unit="m"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="dv[1]" valueReference="701" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 1">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="dv[2]" valueReference="702" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 2">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="dv[3]" valueReference="703" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 3">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="dv[4]" valueReference="704" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 4">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="dv[5]" valueReference="705" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 5">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="dv[6]" valueReference="706" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 6">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="dv[7]" valueReference="707" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 7">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="dv[8]" valueReference="708" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 8">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="dv[9]" valueReference="709" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 9">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="dv[10]" valueReference="710" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 10">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="dv[11]" valueReference="711" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 11">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="dv[12]" valueReference="712" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 12">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="dv[13]" valueReference="713" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 13">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="dv[14]" valueReference="714" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 14">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="dv[15]" valueReference="715" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 15">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="dv[16]" valueReference="716" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 16">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="dv[17]" valueReference="717" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 17">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="dv[18]" valueReference="718" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 18">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="dv[19]" valueReference="719" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 19">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="dv[20]" valueReference="720" causality="output" variability="continuous" initial="calculated" description="Drift velocity of storey 20">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="r[1]" valueReference="801" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 1">
      <Real unit="N"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="r[2]" valueReference="802" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 2">
      <Real unit="N"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="r[3]" valueReference="803" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 3">
      <Real unit="N"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="r[4]" valueReference="804" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 4">
      <Real unit="N"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="r[5]" valueReference="805" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 5">
      <Real unit="N"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="r[6]" valueReference="806" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 6">
      <Real unit="N"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="r[7]" valueReference="807" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 7">
      <Real unit="N"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="r[8]" valueReference="808" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 8">
      <Real unit="N"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="r[9]" valueReference="809" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 9">
      <Real unit="N"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="r[10]" valueReference="810" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 10">
      <Real unit="N"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="r[11]" valueReference="811" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 11">
      <Real unit="N"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="r[12]" valueReference="812" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 12">
      <Real unit="N"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="r[13]" valueReference="813" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 13">
      <Real unit="N"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="r[14]" valueReference="814" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 14">
      <Real unit="N"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="r[15]" valueReference="815" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 15">
      <Real unit="N"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="r[16]" valueReference="816" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 16">
      <Real unit="N"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="r[17]" valueReference="817" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 17">
      <Real unit="N"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="r[18]" valueReference="818" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 18">
      <Real unit="N"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="r[19]" valueReference="819" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 19">
      <Real unit="N"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="r[20]" valueReference="820" causality="output" variability="continuous" initial="calculated" description="Restoring force of storey 20">
      <Real unit="N"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="k_now[1]" valueReference="901" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 1 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="k_now[2]" valueReference="902" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 2 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="k_now[3]" valueReference="903" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 3 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="k_now[4]" valueReference="904" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 4 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="k_now[5]" valueReference="905" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 5 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="k_now[6]" valueReference="906" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 6 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="k_now[7]" valueReference="907" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 7 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="k_now[8]" valueReference="908" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 8 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="k_now[9]" valueReference="909" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 9 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="k_now[10]" valueReference="910" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 10 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="k_now[11]" valueReference="911" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 11 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="k_now[12]" valueReference="912" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 12 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="k_now[13]" valueReference="913" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 13 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="k_now[14]" valueReference="914" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 14 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="k_now[15]" valueReference="915" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 15 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="k_now[16]" valueReference="916" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 16 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="k_now[17]" valueReference="917" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 17 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="k_now[18]" valueReference="918" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 18 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="k_now[19]" valueReference="919" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 19 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="k_now[20]" valueReference="920" causality="output" variability="continuous" initial="calculated" description="Current stiffness of storey 20 (damage schedule)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="c_now[1]" valueReference="1001" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 1 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="c_now[2]" valueReference="1002" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 2 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="c_now[3]" valueReference="1003" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 3 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="c_now[4]" valueReference="1004" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 4 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="c_now[5]" valueReference="1005" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 5 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="c_now[6]" valueReference="1006" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 6 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="c_now[7]" valueReference="1007" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 7 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="c_now[8]" valueReference="1008" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 8 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="c_now[9]" valueReference="1009" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 9 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="c_now[10]" valueReference="1010" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 10 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="c_now[11]" valueReference="1011" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 11 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="c_now[12]" valueReference="1012" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 12 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="c_now[13]" valueReference="1013" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 13 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="c_now[14]" valueReference="1014" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 14 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="c_now[15]" valueReference="1015" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 15 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="c_now[16]" valueReference="1016" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 16 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="c_now[17]" valueReference="1017" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 17 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="c_now[18]" valueReference="1018" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 18 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="c_now[19]" valueReference="1019" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 19 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="c_now[20]" valueReference="1020" causality="output" variability="continuous" initial="calculated" description="Current damping of storey 20 (damage schedule)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="n_storeys" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Number of storeys N; floors above N output 0">
      <Integer start="2" min="1" max="20"/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="preset" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="0: use the parameters; 1-7: a thesis chapter 5 structure (docs/shear-building.md), replacing them">
      <Integer start="0" min="0" max="7"/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="storey_law" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="0 linear, 1 Bouc-Wen r = alpha k d + (1-alpha) k z, 2 Bouc-Wen force form (thesis 5-55)">
      <Integer start="0" min="0" max="2"/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="harmonic_floor" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Floor of the built-in load harmonic_amp sin(harmonic_omega t); 0: none">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="harmonic_amp" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the built-in harmonic floor load">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="harmonic_omega" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Circular frequency of the built-in harmonic floor load">
      <Real unit="rad/s" start="0"/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="tolerance" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Relative tolerance of the internal DP5(4) integrator">
      <Real start="1e-9" min="1e-14" max="0.01"/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="m[1]" valueReference="1101" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 1">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="m[2]" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 2">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="m[3]" valueReference="1103" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 3">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="m[4]" valueReference="1104" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 4">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="m[5]" valueReference="1105" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 5">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="m[6]" valueReference="1106" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 6">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="m[7]" valueReference="1107" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 7">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="m[8]" valueReference="1108" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 8">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="m[9]" valueReference="1109" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 9">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="m[10]" valueReference="1110" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 10">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="m[11]" valueReference="1111" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 11">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="m[12]" valueReference="1112" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 12">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 227 --><ScalarVariable name="m[13]" valueReference="1113" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 13">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 228 --><ScalarVariable name="m[14]" valueReference="1114" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 14">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 229 --><ScalarVariable name="m[15]" valueReference="1115" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 15">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 230 --><ScalarVariable name="m[16]" valueReference="1116" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 16">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 231 --><ScalarVariable name="m[17]" valueReference="1117" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 17">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 232 --><ScalarVariable name="m[18]" valueReference="1118" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 18">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 233 --><ScalarVariable name="m[19]" valueReference="1119" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 19">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 234 --><ScalarVariable name="m[20]" valueReference="1120" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 20">
      <Real unit="kg" start="1" min="1e-300"/></ScalarVariable>
    <!-- 235 --><ScalarVariable name="k[1]" valueReference="1201" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 1">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 236 --><ScalarVariable name="k[2]" valueReference="1202" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 2">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 237 --><ScalarVariable name="k[3]" valueReference="1203" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 3">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 238 --><ScalarVariable name="k[4]" valueReference="1204" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 4">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 239 --><ScalarVariable name="k[5]" valueReference="1205" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 5">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 240 --><ScalarVariable name="k[6]" valueReference="1206" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 6">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 241 --><ScalarVariable name="k[7]" valueReference="1207" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 7">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 242 --><ScalarVariable name="k[8]" valueReference="1208" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 8">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 243 --><ScalarVariable name="k[9]" valueReference="1209" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 9">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 244 --><ScalarVariable name="k[10]" valueReference="1210" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 10">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 245 --><ScalarVariable name="k[11]" valueReference="1211" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 11">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 246 --><ScalarVariable name="k[12]" valueReference="1212" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 12">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 247 --><ScalarVariable name="k[13]" valueReference="1213" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 13">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 248 --><ScalarVariable name="k[14]" valueReference="1214" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 14">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 249 --><ScalarVariable name="k[15]" valueReference="1215" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 15">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 250 --><ScalarVariable name="k[16]" valueReference="1216" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 16">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 251 --><ScalarVariable name="k[17]" valueReference="1217" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 17">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 252 --><ScalarVariable name="k[18]" valueReference="1218" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 18">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 253 --><ScalarVariable name="k[19]" valueReference="1219" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 19">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 254 --><ScalarVariable name="k[20]" valueReference="1220" causality="parameter" variability="fixed" initial="exact" description="Stiffness of storey 20">
      <Real unit="N/m" start="10" min="0"/></ScalarVariable>
    <!-- 255 --><ScalarVariable name="c[1]" valueReference="1301" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 1">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 256 --><ScalarVariable name="c[2]" valueReference="1302" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 2">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 257 --><ScalarVariable name="c[3]" valueReference="1303" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 3">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 258 --><ScalarVariable name="c[4]" valueReference="1304" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 4">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 259 --><ScalarVariable name="c[5]" valueReference="1305" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 5">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 260 --><ScalarVariable name="c[6]" valueReference="1306" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 6">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 261 --><ScalarVariable name="c[7]" valueReference="1307" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 7">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 262 --><ScalarVariable name="c[8]" valueReference="1308" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 8">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 263 --><ScalarVariable name="c[9]" valueReference="1309" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 9">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 264 --><ScalarVariable name="c[10]" valueReference="1310" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 10">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 265 --><ScalarVariable name="c[11]" valueReference="1311" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 11">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 266 --><ScalarVariable name="c[12]" valueReference="1312" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 12">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 267 --><ScalarVariable name="c[13]" valueReference="1313" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 13">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 268 --><ScalarVariable name="c[14]" valueReference="1314" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 14">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 269 --><ScalarVariable name="c[15]" valueReference="1315" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 15">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 270 --><ScalarVariable name="c[16]" valueReference="1316" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 16">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 271 --><ScalarVariable name="c[17]" valueReference="1317" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 17">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 272 --><ScalarVariable name="c[18]" valueReference="1318" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 18">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 273 --><ScalarVariable name="c[19]" valueReference="1319" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 19">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 274 --><ScalarVariable name="c[20]" valueReference="1320" causality="parameter" variability="fixed" initial="exact" description="Damping of storey 20">
      <Real unit="N.s/m" start="0.5" min="0"/></ScalarVariable>
    <!-- 275 --><ScalarVariable name="alpha[1]" valueReference="1401" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 1">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 276 --><ScalarVariable name="alpha[2]" valueReference="1402" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 2">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 277 --><ScalarVariable name="alpha[3]" valueReference="1403" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 3">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 278 --><ScalarVariable name="alpha[4]" valueReference="1404" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 4">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 279 --><ScalarVariable name="alpha[5]" valueReference="1405" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 5">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 280 --><ScalarVariable name="alpha[6]" valueReference="1406" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 6">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 281 --><ScalarVariable name="alpha[7]" valueReference="1407" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 7">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 282 --><ScalarVariable name="alpha[8]" valueReference="1408" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 8">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 283 --><ScalarVariable name="alpha[9]" valueReference="1409" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 9">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 284 --><ScalarVariable name="alpha[10]" valueReference="1410" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 10">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 285 --><ScalarVariable name="alpha[11]" valueReference="1411" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 11">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 286 --><ScalarVariable name="alpha[12]" valueReference="1412" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 12">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 287 --><ScalarVariable name="alpha[13]" valueReference="1413" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 13">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 288 --><ScalarVariable name="alpha[14]" valueReference="1414" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 14">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 289 --><ScalarVariable name="alpha[15]" valueReference="1415" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 15">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 290 --><ScalarVariable name="alpha[16]" valueReference="1416" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 16">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 291 --><ScalarVariable name="alpha[17]" valueReference="1417" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 17">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 292 --><ScalarVariable name="alpha[18]" valueReference="1418" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 18">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 293 --><ScalarVariable name="alpha[19]" valueReference="1419" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 19">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 294 --><ScalarVariable name="alpha[20]" valueReference="1420" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen post-yield stiffness ratio of storey 20">
      <Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 295 --><ScalarVariable name="bw_a[1]" valueReference="1501" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 1">
      <Real start="1"/></ScalarVariable>
    <!-- 296 --><ScalarVariable name="bw_a[2]" valueReference="1502" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 2">
      <Real start="1"/></ScalarVariable>
    <!-- 297 --><ScalarVariable name="bw_a[3]" valueReference="1503" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 3">
      <Real start="1"/></ScalarVariable>
    <!-- 298 --><ScalarVariable name="bw_a[4]" valueReference="1504" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 4">
      <Real start="1"/></ScalarVariable>
    <!-- 299 --><ScalarVariable name="bw_a[5]" valueReference="1505" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 5">
      <Real start="1"/></ScalarVariable>
    <!-- 300 --><ScalarVariable name="bw_a[6]" valueReference="1506" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 6">
      <Real start="1"/></ScalarVariable>
    <!-- 301 --><ScalarVariable name="bw_a[7]" valueReference="1507" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 7">
      <Real start="1"/></ScalarVariable>
    <!-- 302 --><ScalarVariable name="bw_a[8]" valueReference="1508" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 8">
      <Real start="1"/></ScalarVariable>
    <!-- 303 --><ScalarVariable name="bw_a[9]" valueReference="1509" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 9">
      <Real start="1"/></ScalarVariable>
    <!-- 304 --><ScalarVariable name="bw_a[10]" valueReference="1510" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 10">
      <Real start="1"/></ScalarVariable>
    <!-- 305 --><ScalarVariable name="bw_a[11]" valueReference="1511" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 11">
      <Real start="1"/></ScalarVariable>
    <!-- 306 --><ScalarVariable name="bw_a[12]" valueReference="1512" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 12">
      <Real start="1"/></ScalarVariable>
    <!-- 307 --><ScalarVariable name="bw_a[13]" valueReference="1513" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 13">
      <Real start="1"/></ScalarVariable>
    <!-- 308 --><ScalarVariable name="bw_a[14]" valueReference="1514" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 14">
      <Real start="1"/></ScalarVariable>
    <!-- 309 --><ScalarVariable name="bw_a[15]" valueReference="1515" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 15">
      <Real start="1"/></ScalarVariable>
    <!-- 310 --><ScalarVariable name="bw_a[16]" valueReference="1516" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 16">
      <Real start="1"/></ScalarVariable>
    <!-- 311 --><ScalarVariable name="bw_a[17]" valueReference="1517" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 17">
      <Real start="1"/></ScalarVariable>
    <!-- 312 --><ScalarVariable name="bw_a[18]" valueReference="1518" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 18">
      <Real start="1"/></ScalarVariable>
    <!-- 313 --><ScalarVariable name="bw_a[19]" valueReference="1519" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 19">
      <Real start="1"/></ScalarVariable>
    <!-- 314 --><ScalarVariable name="bw_a[20]" valueReference="1520" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen A of storey 20">
      <Real start="1"/></ScalarVariable>
    <!-- 315 --><ScalarVariable name="beta[1]" valueReference="1601" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 1 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 316 --><ScalarVariable name="beta[2]" valueReference="1602" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 2 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 317 --><ScalarVariable name="beta[3]" valueReference="1603" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 3 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 318 --><ScalarVariable name="beta[4]" valueReference="1604" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 4 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 319 --><ScalarVariable name="beta[5]" valueReference="1605" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 5 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 320 --><ScalarVariable name="beta[6]" valueReference="1606" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 6 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 321 --><ScalarVariable name="beta[7]" valueReference="1607" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 7 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 322 --><ScalarVariable name="beta[8]" valueReference="1608" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 8 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 323 --><ScalarVariable name="beta[9]" valueReference="1609" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 9 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 324 --><ScalarVariable name="beta[10]" valueReference="1610" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 10 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 325 --><ScalarVariable name="beta[11]" valueReference="1611" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 11 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 326 --><ScalarVariable name="beta[12]" valueReference="1612" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 12 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 327 --><ScalarVariable name="beta[13]" valueReference="1613" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 13 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 328 --><ScalarVariable name="beta[14]" valueReference="1614" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 14 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 329 --><ScalarVariable name="beta[15]" valueReference="1615" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 15 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 330 --><ScalarVariable name="beta[16]" valueReference="1616" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 16 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 331 --><ScalarVariable name="beta[17]" valueReference="1617" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 17 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 332 --><ScalarVariable name="beta[18]" valueReference="1618" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 18 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 333 --><ScalarVariable name="beta[19]" valueReference="1619" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 19 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 334 --><ScalarVariable name="beta[20]" valueReference="1620" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen beta of storey 20 (1/m^n, or N^(1-n)/m in the force form)">
      <Real start="2"/></ScalarVariable>
    <!-- 335 --><ScalarVariable name="gamma[1]" valueReference="1701" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 1 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 336 --><ScalarVariable name="gamma[2]" valueReference="1702" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 2 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 337 --><ScalarVariable name="gamma[3]" valueReference="1703" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 3 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 338 --><ScalarVariable name="gamma[4]" valueReference="1704" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 4 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 339 --><ScalarVariable name="gamma[5]" valueReference="1705" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 5 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 340 --><ScalarVariable name="gamma[6]" valueReference="1706" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 6 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 341 --><ScalarVariable name="gamma[7]" valueReference="1707" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 7 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 342 --><ScalarVariable name="gamma[8]" valueReference="1708" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 8 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 343 --><ScalarVariable name="gamma[9]" valueReference="1709" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 9 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 344 --><ScalarVariable name="gamma[10]" valueReference="1710" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 10 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 345 --><ScalarVariable name="gamma[11]" valueReference="1711" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 11 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 346 --><ScalarVariable name="gamma[12]" valueReference="1712" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 12 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 347 --><ScalarVariable name="gamma[13]" valueReference="1713" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 13 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 348 --><ScalarVariable name="gamma[14]" valueReference="1714" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 14 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 349 --><ScalarVariable name="gamma[15]" valueReference="1715" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 15 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 350 --><ScalarVariable name="gamma[16]" valueReference="1716" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 16 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 351 --><ScalarVariable name="gamma[17]" valueReference="1717" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 17 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 352 --><ScalarVariable name="gamma[18]" valueReference="1718" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 18 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 353 --><ScalarVariable name="gamma[19]" valueReference="1719" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 19 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 354 --><ScalarVariable name="gamma[20]" valueReference="1720" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen gamma of storey 20 (units as beta)">
      <Real start="1"/></ScalarVariable>
    <!-- 355 --><ScalarVariable name="bw_n[1]" valueReference="1801" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 1">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 356 --><ScalarVariable name="bw_n[2]" valueReference="1802" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 2">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 357 --><ScalarVariable name="bw_n[3]" valueReference="1803" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 3">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 358 --><ScalarVariable name="bw_n[4]" valueReference="1804" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 4">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 359 --><ScalarVariable name="bw_n[5]" valueReference="1805" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 5">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 360 --><ScalarVariable name="bw_n[6]" valueReference="1806" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 6">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 361 --><ScalarVariable name="bw_n[7]" valueReference="1807" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 7">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 362 --><ScalarVariable name="bw_n[8]" valueReference="1808" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 8">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 363 --><ScalarVariable name="bw_n[9]" valueReference="1809" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 9">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 364 --><ScalarVariable name="bw_n[10]" valueReference="1810" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 10">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 365 --><ScalarVariable name="bw_n[11]" valueReference="1811" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 11">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 366 --><ScalarVariable name="bw_n[12]" valueReference="1812" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 12">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 367 --><ScalarVariable name="bw_n[13]" valueReference="1813" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 13">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 368 --><ScalarVariable name="bw_n[14]" valueReference="1814" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 14">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 369 --><ScalarVariable name="bw_n[15]" valueReference="1815" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 15">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 370 --><ScalarVariable name="bw_n[16]" valueReference="1816" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 16">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 371 --><ScalarVariable name="bw_n[17]" valueReference="1817" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 17">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 372 --><ScalarVariable name="bw_n[18]" valueReference="1818" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 18">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 373 --><ScalarVariable name="bw_n[19]" valueReference="1819" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 19">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 374 --><ScalarVariable name="bw_n[20]" valueReference="1820" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n of storey 20">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 375 --><ScalarVariable name="damage[1].storey" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Damage event 1: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 376 --><ScalarVariable name="damage[2].storey" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Damage event 2: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 377 --><ScalarVariable name="damage[3].storey" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Damage event 3: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 378 --><ScalarVariable name="damage[4].storey" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Damage event 4: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 379 --><ScalarVariable name="damage[5].storey" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Damage event 5: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 380 --><ScalarVariable name="damage[6].storey" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Damage event 6: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 381 --><ScalarVariable name="damage[7].storey" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Damage event 7: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 382 --><ScalarVariable name="damage[8].storey" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Damage event 8: storey (0: unused)">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 383 --><ScalarVariable name="damage[1].target" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Damage event 1: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 384 --><ScalarVariable name="damage[2].target" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Damage event 2: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 385 --><ScalarVariable name="damage[3].target" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Damage event 3: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 386 --><ScalarVariable name="damage[4].target" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="Damage event 4: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 387 --><ScalarVariable name="damage[5].target" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Damage event 5: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 388 --><ScalarVariable name="damage[6].target" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Damage event 6: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 389 --><ScalarVariable name="damage[7].target" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="Damage event 7: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 390 --><ScalarVariable name="damage[8].target" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="Damage event 8: 1 stiffness k, 2 damping c">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 391 --><ScalarVariable name="damage[1].t0" valueReference="2001" causality="parameter" variability="fixed" initial="exact" description="Damage event 1: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 392 --><ScalarVariable name="damage[2].t0" valueReference="2002" causality="parameter" variability="fixed" initial="exact" description="Damage event 2: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 393 --><ScalarVariable name="damage[3].t0" valueReference="2003" causality="parameter" variability="fixed" initial="exact" description="Damage event 3: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 394 --><ScalarVariable name="damage[4].t0" valueReference="2004" causality="parameter" variability="fixed" initial="exact" description="Damage event 4: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 395 --><ScalarVariable name="damage[5].t0" valueReference="2005" causality="parameter" variability="fixed" initial="exact" description="Damage event 5: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 396 --><ScalarVariable name="damage[6].t0" valueReference="2006" causality="parameter" variability="fixed" initial="exact" description="Damage event 6: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 397 --><ScalarVariable name="damage[7].t0" valueReference="2007" causality="parameter" variability="fixed" initial="exact" description="Damage event 7: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 398 --><ScalarVariable name="damage[8].t0" valueReference="2008" causality="parameter" variability="fixed" initial="exact" description="Damage event 8: start time">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 399 --><ScalarVariable name="damage[1].t1" valueReference="2101" causality="parameter" variability="fixed" initial="exact" description="Damage event 1: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 400 --><ScalarVariable name="damage[2].t1" valueReference="2102" causality="parameter" variability="fixed" initial="exact" description="Damage event 2: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 401 --><ScalarVariable name="damage[3].t1" valueReference="2103" causality="parameter" variability="fixed" initial="exact" description="Damage event 3: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 402 --><ScalarVariable name="damage[4].t1" valueReference="2104" causality="parameter" variability="fixed" initial="exact" description="Damage event 4: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 403 --><ScalarVariable name="damage[5].t1" valueReference="2105" causality="parameter" variability="fixed" initial="exact" description="Damage event 5: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 404 --><ScalarVariable name="damage[6].t1" valueReference="2106" causality="parameter" variability="fixed" initial="exact" description="Damage event 6: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 405 --><ScalarVariable name="damage[7].t1" valueReference="2107" causality="parameter" variability="fixed" initial="exact" description="Damage event 7: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 406 --><ScalarVariable name="damage[8].t1" valueReference="2108" causality="parameter" variability="fixed" initial="exact" description="Damage event 8: end of the ramp (= t0: a step)">
      <Real unit="s" start="0"/></ScalarVariable>
    <!-- 407 --><ScalarVariable name="damage[1].value" valueReference="2201" causality="parameter" variability="fixed" initial="exact" description="Damage event 1: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 408 --><ScalarVariable name="damage[2].value" valueReference="2202" causality="parameter" variability="fixed" initial="exact" description="Damage event 2: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 409 --><ScalarVariable name="damage[3].value" valueReference="2203" causality="parameter" variability="fixed" initial="exact" description="Damage event 3: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 410 --><ScalarVariable name="damage[4].value" valueReference="2204" causality="parameter" variability="fixed" initial="exact" description="Damage event 4: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 411 --><ScalarVariable name="damage[5].value" valueReference="2205" causality="parameter" variability="fixed" initial="exact" description="Damage event 5: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 412 --><ScalarVariable name="damage[6].value" valueReference="2206" causality="parameter" variability="fixed" initial="exact" description="Damage event 6: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 413 --><ScalarVariable name="damage[7].value" valueReference="2207" causality="parameter" variability="fixed" initial="exact" description="Damage event 7: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
    <!-- 414 --><ScalarVariable name="damage[8].value" valueReference="2208" causality="parameter" variability="fixed" initial="exact" description="Damage event 8: new value of k [N/m] or c [N.s/m]">
      <Real start="0" min="0"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies="2 3 22" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="3 4 23" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="50" dependencies="4 5 24" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51" dependencies="5 6 25" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="6 7 26" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="53" dependencies="7 8 27" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="54" dependencies="8 9 28" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="55" dependencies="9 10 29" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="56" dependencies="10 11 30" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="57" dependencies="11 12 31" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="58" dependencies="12 13 32" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="59" dependencies="13 14 33" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="60" dependencies="14 15 34" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="61" dependencies="15 16 35" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="62" dependencies="16 17 36" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="63" dependencies="17 18 37" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="64" dependencies="18 19 38" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="65" dependencies="19 20 39" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="66" dependencies="20 21 40" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="67" dependencies="21 41" dependenciesKind="dependent dependent"/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
