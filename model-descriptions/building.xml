<?xml version="1.0" encoding="UTF-8"?>
<!--
  building: the 20-storey nonlinear benchmark building (Ohtori et al. 2004), one N-S moment
  frame as a plane finite-element model (fmus/building, docs/building.md).
  Written by hand as the contract (the 20-row per-floor families were expanded from the
  variable table once); fmus/building-fmu/tests/contract.rs checks it against the variable
  table of fmus/building-fmu/src/variables.rs, both ways.
  Units SI. Floors 1..20 (20 = roof), storey i joins floor i-1 and floor i; x, v relative to
  the ground, a absolute. Device sign (docs/interface-contract.md): f[i] > 0 resists positive dv[i]; the
  frame receives -f[i] on floor i and +f[i] on floor i-1. Inputs are held over each
  communication step, which is split into Newmark steps no longer than step_size. Outputs are
  the state at the end of the last step: no direct feedthrough.
  All outputs are per frame (half the building's seismic mass).
  Monitoring truth (vr 801-805, 821-840, 861-880; Integer 3, 4, 101-120, 201-220): tangent
  frequencies of the first 5 lateral modes and tangent storey stiffness of the equivalent
  shear model from the hinge states of the last step, hinge state per storey
  (docs/building.md, "Monitoring truth"); computed only when read.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="building"
  guid="{5b0e7d8a-20f1-4c3e-9a6b-0d4e2c1f7a93}"
  description="20-storey nonlinear benchmark building: plane frame with bilinear plastic hinges, Newmark average acceleration"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="building"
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
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="input" variability="continuous" description="Ground acceleration">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="f[1]" valueReference="101" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 1">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="f[2]" valueReference="102" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 2">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="f[3]" valueReference="103" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 3">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="f[4]" valueReference="104" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 4">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="f[5]" valueReference="105" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 5">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="f[6]" valueReference="106" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 6">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="f[7]" valueReference="107" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 7">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="f[8]" valueReference="108" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 8">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="f[9]" valueReference="109" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 9">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="f[10]" valueReference="110" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 10">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="f[11]" valueReference="111" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 11">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="f[12]" valueReference="112" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 12">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="f[13]" valueReference="113" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 13">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="f[14]" valueReference="114" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 14">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="f[15]" valueReference="115" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 15">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="f[16]" valueReference="116" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 16">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="f[17]" valueReference="117" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 17">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="f[18]" valueReference="118" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 18">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="f[19]" valueReference="119" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 19">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="f[20]" valueReference="120" causality="input" variability="continuous" description="Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey 20">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="a[1]" valueReference="201" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 1">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="a[2]" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 2">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="a[3]" valueReference="203" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 3">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="a[4]" valueReference="204" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 4">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="a[5]" valueReference="205" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 5">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="a[6]" valueReference="206" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 6">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="a[7]" valueReference="207" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 7">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="a[8]" valueReference="208" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 8">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="a[9]" valueReference="209" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 9">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="a[10]" valueReference="210" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 10">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="a[11]" valueReference="211" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 11">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="a[12]" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 12">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="a[13]" valueReference="213" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 13">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="a[14]" valueReference="214" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 14">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="a[15]" valueReference="215" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 15">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="a[16]" valueReference="216" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 16">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="a[17]" valueReference="217" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 17">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="a[18]" valueReference="218" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 18">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="a[19]" valueReference="219" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 19">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="a[20]" valueReference="220" causality="output" variability="continuous" initial="calculated" description="Absolute acceleration of floor 20">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="x[1]" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 1">
      <Real unit="m"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="x[2]" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 2">
      <Real unit="m"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="x[3]" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 3">
      <Real unit="m"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="x[4]" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 4">
      <Real unit="m"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="x[5]" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 5">
      <Real unit="m"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="x[6]" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 6">
      <Real unit="m"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="x[7]" valueReference="307" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 7">
      <Real unit="m"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="x[8]" valueReference="308" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 8">
      <Real unit="m"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="x[9]" valueReference="309" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 9">
      <Real unit="m"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="x[10]" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 10">
      <Real unit="m"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="x[11]" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 11">
      <Real unit="m"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="x[12]" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 12">
      <Real unit="m"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="x[13]" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 13">
      <Real unit="m"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="x[14]" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 14">
      <Real unit="m"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="x[15]" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 15">
      <Real unit="m"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="x[16]" valueReference="316" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 16">
      <Real unit="m"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="x[17]" valueReference="317" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 17">
      <Real unit="m"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="x[18]" valueReference="318" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 18">
      <Real unit="m"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="x[19]" valueReference="319" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 19">
      <Real unit="m"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="x[20]" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Displacement relative to the ground of floor 20">
      <Real unit="m"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="v[1]" valueReference="401" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 1">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="v[2]" valueReference="402" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 2">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="v[3]" valueReference="403" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 3">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="v[4]" valueReference="404" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 4">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="v[5]" valueReference="405" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 5">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="v[6]" valueReference="406" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 6">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="v[7]" valueReference="407" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 7">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="v[8]" valueReference="408" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 8">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="v[9]" valueReference="409" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 9">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="v[10]" valueReference="410" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 10">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="v[11]" valueReference="411" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 11">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="v[12]" valueReference="412" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 12">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="v[13]" valueReference="413" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 13">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="v[14]" valueReference="414" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 14">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="v[15]" valueReference="415" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 15">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="v[16]" valueReference="416" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 16">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="v[17]" valueReference="417" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 17">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="v[18]" valueReference="418" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 18">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="v[19]" valueReference="419" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 19">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="v[20]" valueReference="420" causality="output" variability="continuous" initial="calculated" description="Velocity relative to the ground of floor 20">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="d[1]" valueReference="501" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 1">
      <Real unit="m"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="d[2]" valueReference="502" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 2">
      <Real unit="m"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="d[3]" valueReference="503" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 3">
      <Real unit="m"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="d[4]" valueReference="504" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 4">
      <Real unit="m"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="d[5]" valueReference="505" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 5">
      <Real unit="m"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="d[6]" valueReference="506" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 6">
      <Real unit="m"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="d[7]" valueReference="507" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 7">
      <Real unit="m"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="d[8]" valueReference="508" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 8">
      <Real unit="m"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="d[9]" valueReference="509" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 9">
      <Real unit="m"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="d[10]" valueReference="510" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 10">
      <Real unit="m"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="d[11]" valueReference="511" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 11">
      <Real unit="m"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="d[12]" valueReference="512" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 12">
      <Real unit="m"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="d[13]" valueReference="513" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 13">
      <Real unit="m"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="d[14]" valueReference="514" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 14">
      <Real unit="m"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="d[15]" valueReference="515" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 15">
      <Real unit="m"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="d[16]" valueReference="516" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 16">
      <Real unit="m"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="d[17]" valueReference="517" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 17">
      <Real unit="m"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="d[18]" valueReference="518" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 18">
      <Real unit="m"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="d[19]" valueReference="519" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 19">
      <Real unit="m"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="d[20]" valueReference="520" causality="output" variability="continuous" initial="calculated" description="Drift x[i] - x[i-1] of storey 20">
      <Real unit="m"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="dv[1]" valueReference="601" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 1">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="dv[2]" valueReference="602" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 2">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="dv[3]" valueReference="603" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 3">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="dv[4]" valueReference="604" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 4">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="dv[5]" valueReference="605" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 5">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="dv[6]" valueReference="606" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 6">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="dv[7]" valueReference="607" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 7">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="dv[8]" valueReference="608" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 8">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="dv[9]" valueReference="609" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 9">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="dv[10]" valueReference="610" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 10">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="dv[11]" valueReference="611" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 11">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="dv[12]" valueReference="612" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 12">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="dv[13]" valueReference="613" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 13">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="dv[14]" valueReference="614" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 14">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="dv[15]" valueReference="615" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 15">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="dv[16]" valueReference="616" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 16">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="dv[17]" valueReference="617" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 17">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="dv[18]" valueReference="618" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 18">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="dv[19]" valueReference="619" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 19">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="dv[20]" valueReference="620" causality="output" variability="continuous" initial="calculated" description="Drift velocity v[i] - v[i-1] of storey 20">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="base_shear" valueReference="700" causality="output" variability="continuous" initial="calculated" description="Base shear sum of m_i a[i] (frame masses)">
      <Real unit="N"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="peak_drift_ratio" valueReference="701" causality="output" variability="continuous" initial="calculated" description="Peak so far of max_i |d[i]|/h_i (J1)">
      <Real/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="peak_accel" valueReference="702" causality="output" variability="continuous" initial="calculated" description="Peak so far of max_i |a[i]| (J2)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="peak_base_shear" valueReference="703" causality="output" variability="continuous" initial="calculated" description="Peak so far of |base_shear| (J3)">
      <Real unit="N"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="peak_disp" valueReference="704" causality="output" variability="continuous" initial="calculated" description="Peak so far of max_i |x[i]| (J12)">
      <Real unit="m"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="peak_vel" valueReference="705" causality="output" variability="continuous" initial="calculated" description="Peak so far of max_i |v[i]| (J13, J14)">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="rms_drift_ratio" valueReference="706" causality="output" variability="continuous" initial="calculated" description="max_i of the running RMS of d[i]/h_i (J4)">
      <Real/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="rms_accel" valueReference="707" causality="output" variability="continuous" initial="calculated" description="max_i of the running RMS of a[i] (J5)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="rms_base_shear" valueReference="708" causality="output" variability="continuous" initial="calculated" description="Running RMS of base_shear (J6)">
      <Real unit="N"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="peak_ductility" valueReference="709" causality="output" variability="continuous" initial="calculated" description="Peak so far of the member-end curvature ductility |phi|/phi_y (J7)">
      <Real/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="rms_ductility" valueReference="710" causality="output" variability="continuous" initial="calculated" description="max over member ends of the running RMS of the curvature ductility (J10)">
      <Real/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="hysteretic_energy" valueReference="711" causality="output" variability="continuous" initial="calculated" description="Plastic work of all hinges so far">
      <Real unit="J"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="energy_norm" valueReference="712" causality="output" variability="continuous" initial="calculated" description="max over member ends of the plastic work / (M_y phi_y) (J8)">
      <Real unit="m"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="input_energy" valueReference="713" causality="output" variability="continuous" initial="calculated" description="Energy input by the ground motion so far">
      <Real unit="J"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="damping_energy" valueReference="714" causality="output" variability="continuous" initial="calculated" description="Energy dissipated by the Rayleigh damping so far">
      <Real unit="J"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="device_energy" valueReference="715" causality="output" variability="continuous" initial="calculated" description="Work of the device forces on the frame so far (negative when devices dissipate)">
      <Real unit="J"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="plastic_connections" valueReference="0" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far (J9)">
      <Integer/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="damping_ratio" valueReference="1000" causality="parameter" variability="fixed" initial="exact" description="Rayleigh damping ratio at the two anchor modes">
      <Real start="0.02" min="0" max="0.5"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="post_yield_ratio" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Post-yield stiffness ratio of the plastic hinges (kinematic hardening)">
      <Real start="0.02" min="0" max="0.5"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="E" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Young's modulus of the steel">
      <Real unit="Pa" start="1.99e11" min="1e9"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="fy_column" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Yield stress of the columns">
      <Real unit="Pa" start="345e6" min="1e6"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="fy_beam" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Yield stress of the beams">
      <Real unit="Pa" start="248e6" min="1e6"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="hinge_length_factor" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Plastic hinge length / section depth (curvature from the hinge rotation)">
      <Real start="0.5" min="0.01" max="10"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="step_size" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Largest internal Newmark step; a communication step is split into equal sub-steps no longer than this">
      <Real unit="s" start="0.005" min="1e-5" max="0.1"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="rtol" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Relative residual tolerance of the equilibrium iterations">
      <Real start="1e-10" min="1e-14" max="0.001"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="gravity" valueReference="1008" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration for the P-Delta loads">
      <Real unit="m/s2" start="9.80665" min="0" max="100"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="damping_mode_i" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="First anchor mode of the Rayleigh damping (1-based)">
      <Integer start="1" min="1" max="49"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="damping_mode_j" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Second anchor mode of the Rayleigh damping (1-based, &gt; damping_mode_i)">
      <Integer start="5" min="2" max="50"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="p_delta" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Include the P-Delta geometric stiffness of the gravity loads">
      <Boolean start="false"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="f_tangent[1]" valueReference="801" causality="output" variability="discrete" initial="calculated" description="Tangent frequency (hinge states of the last step) of lateral mode 1">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="f_tangent[2]" valueReference="802" causality="output" variability="discrete" initial="calculated" description="Tangent frequency (hinge states of the last step) of lateral mode 2">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="f_tangent[3]" valueReference="803" causality="output" variability="discrete" initial="calculated" description="Tangent frequency (hinge states of the last step) of lateral mode 3">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="f_tangent[4]" valueReference="804" causality="output" variability="discrete" initial="calculated" description="Tangent frequency (hinge states of the last step) of lateral mode 4">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="f_tangent[5]" valueReference="805" causality="output" variability="discrete" initial="calculated" description="Tangent frequency (hinge states of the last step) of lateral mode 5">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="k_tangent[1]" valueReference="821" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 1">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="k_tangent[2]" valueReference="822" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 2">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="k_tangent[3]" valueReference="823" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 3">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="k_tangent[4]" valueReference="824" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 4">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="k_tangent[5]" valueReference="825" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 5">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="k_tangent[6]" valueReference="826" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 6">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="k_tangent[7]" valueReference="827" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 7">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="k_tangent[8]" valueReference="828" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 8">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="k_tangent[9]" valueReference="829" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 9">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="k_tangent[10]" valueReference="830" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 10">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="k_tangent[11]" valueReference="831" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 11">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="k_tangent[12]" valueReference="832" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 12">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="k_tangent[13]" valueReference="833" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 13">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="k_tangent[14]" valueReference="834" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 14">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="k_tangent[15]" valueReference="835" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 15">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="k_tangent[16]" valueReference="836" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 16">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="k_tangent[17]" valueReference="837" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 17">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="k_tangent[18]" valueReference="838" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 18">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="k_tangent[19]" valueReference="839" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 19">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="k_tangent[20]" valueReference="840" causality="output" variability="discrete" initial="calculated" description="Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey 20">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="storey_peak_ductility[1]" valueReference="861" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 1">
      <Real/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="storey_peak_ductility[2]" valueReference="862" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 2">
      <Real/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="storey_peak_ductility[3]" valueReference="863" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 3">
      <Real/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="storey_peak_ductility[4]" valueReference="864" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 4">
      <Real/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="storey_peak_ductility[5]" valueReference="865" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 5">
      <Real/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="storey_peak_ductility[6]" valueReference="866" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 6">
      <Real/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="storey_peak_ductility[7]" valueReference="867" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 7">
      <Real/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="storey_peak_ductility[8]" valueReference="868" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 8">
      <Real/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="storey_peak_ductility[9]" valueReference="869" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 9">
      <Real/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="storey_peak_ductility[10]" valueReference="870" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 10">
      <Real/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="storey_peak_ductility[11]" valueReference="871" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 11">
      <Real/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="storey_peak_ductility[12]" valueReference="872" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 12">
      <Real/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="storey_peak_ductility[13]" valueReference="873" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 13">
      <Real/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="storey_peak_ductility[14]" valueReference="874" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 14">
      <Real/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="storey_peak_ductility[15]" valueReference="875" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 15">
      <Real/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="storey_peak_ductility[16]" valueReference="876" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 16">
      <Real/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="storey_peak_ductility[17]" valueReference="877" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 17">
      <Real/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="storey_peak_ductility[18]" valueReference="878" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 18">
      <Real/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="storey_peak_ductility[19]" valueReference="879" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 19">
      <Real/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="storey_peak_ductility[20]" valueReference="880" causality="output" variability="continuous" initial="calculated" description="Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i = 20">
      <Real/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="active_hinges[1]" valueReference="101" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 1">
      <Integer/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="active_hinges[2]" valueReference="102" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 2">
      <Integer/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="active_hinges[3]" valueReference="103" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 3">
      <Integer/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="active_hinges[4]" valueReference="104" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 4">
      <Integer/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="active_hinges[5]" valueReference="105" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 5">
      <Integer/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="active_hinges[6]" valueReference="106" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 6">
      <Integer/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="active_hinges[7]" valueReference="107" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 7">
      <Integer/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="active_hinges[8]" valueReference="108" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 8">
      <Integer/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="active_hinges[9]" valueReference="109" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 9">
      <Integer/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="active_hinges[10]" valueReference="110" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 10">
      <Integer/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="active_hinges[11]" valueReference="111" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 11">
      <Integer/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="active_hinges[12]" valueReference="112" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 12">
      <Integer/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="active_hinges[13]" valueReference="113" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 13">
      <Integer/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="active_hinges[14]" valueReference="114" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 14">
      <Integer/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="active_hinges[15]" valueReference="115" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 15">
      <Integer/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="active_hinges[16]" valueReference="116" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 16">
      <Integer/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="active_hinges[17]" valueReference="117" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 17">
      <Integer/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="active_hinges[18]" valueReference="118" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 18">
      <Integer/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="active_hinges[19]" valueReference="119" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 19">
      <Integer/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="active_hinges[20]" valueReference="120" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step among the columns of storey i and the beams of floor i, i = 20">
      <Integer/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="yielded_hinges[1]" valueReference="201" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 1">
      <Integer/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="yielded_hinges[2]" valueReference="202" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 2">
      <Integer/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="yielded_hinges[3]" valueReference="203" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 3">
      <Integer/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="yielded_hinges[4]" valueReference="204" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 4">
      <Integer/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="yielded_hinges[5]" valueReference="205" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 5">
      <Integer/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="yielded_hinges[6]" valueReference="206" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 6">
      <Integer/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="yielded_hinges[7]" valueReference="207" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 7">
      <Integer/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="yielded_hinges[8]" valueReference="208" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 8">
      <Integer/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="yielded_hinges[9]" valueReference="209" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 9">
      <Integer/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="yielded_hinges[10]" valueReference="210" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 10">
      <Integer/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="yielded_hinges[11]" valueReference="211" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 11">
      <Integer/></ScalarVariable>
    <!-- 227 --><ScalarVariable name="yielded_hinges[12]" valueReference="212" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 12">
      <Integer/></ScalarVariable>
    <!-- 228 --><ScalarVariable name="yielded_hinges[13]" valueReference="213" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 13">
      <Integer/></ScalarVariable>
    <!-- 229 --><ScalarVariable name="yielded_hinges[14]" valueReference="214" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 14">
      <Integer/></ScalarVariable>
    <!-- 230 --><ScalarVariable name="yielded_hinges[15]" valueReference="215" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 15">
      <Integer/></ScalarVariable>
    <!-- 231 --><ScalarVariable name="yielded_hinges[16]" valueReference="216" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 16">
      <Integer/></ScalarVariable>
    <!-- 232 --><ScalarVariable name="yielded_hinges[17]" valueReference="217" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 17">
      <Integer/></ScalarVariable>
    <!-- 233 --><ScalarVariable name="yielded_hinges[18]" valueReference="218" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 18">
      <Integer/></ScalarVariable>
    <!-- 234 --><ScalarVariable name="yielded_hinges[19]" valueReference="219" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 19">
      <Integer/></ScalarVariable>
    <!-- 235 --><ScalarVariable name="yielded_hinges[20]" valueReference="220" causality="output" variability="discrete" initial="calculated" description="Member ends that have yielded so far among the columns of storey i and the beams of floor i, i = 20">
      <Integer/></ScalarVariable>
    <!-- 236 --><ScalarVariable name="active_hinges_total" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Member ends yielding in the last step (all members)">
      <Integer/></ScalarVariable>
    <!-- 237 --><ScalarVariable name="tangent_status" valueReference="4" causality="output" variability="discrete" initial="calculated" description="0, or the sum of: 1 tangent not positive definite (k_tangent 0), 2 fewer than 5 lateral modes (missing f_tangent 0), 4 a storey drift not positive (its k_tangent 0)">
      <Integer/></ScalarVariable>
    <!-- 238 --><ScalarVariable name="force_jumps" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Device forces changed between steps act as a jump at the step's start (held actuator commands); false: they enter the first sub-step as a ramp from the previous values (continuous device forces)">
      <Boolean start="false"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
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
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
