<?xml version="1.0" encoding="UTF-8"?>
<!--
  controller: LQG primary controller (reduced-order design model, Kalman estimator) and the
  MR-damper voltage laws of thesis ch. 4 (fmus/controller, docs/controller.md).
  Written as the contract (the 20-row per-floor families were expanded from the variable
  table once); fmus/controller-fmu/tests/contract.rs checks it against the variable table of
  fmus/controller-fmu/src/variables.rs, both ways.
  Units SI. Floors/storeys 1..20 (docs/interface-contract.md): f_meas[i], f_des[i], f_act[i] > 0 resist
  positive dv[i]. Discrete time: samples at t0 + k*dt_control; fmi2DoStep(t, h) takes the
  samples in [t, t+h) with the inputs set at t; outputs are held between samples and change
  only inside fmi2DoStep (no direct feedthrough).
  law: 0 passive-off, 1 passive-on, 2 COC, 3 MCOC, 4 MaxMin, 5 TSKInv (inverse TSK model
  tsk_inverse), 6 Lyapunov, 7 decentralised bang-bang, 8 maximum energy dissipation,
  9 modulated homogeneous friction, 10 signum, 11 active.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="controller"
  guid="{c7a3e1d4-6b2f-4f8e-9d15-3a0b7c2e5f61}"
  description="LQG with a Kalman observer on a reduced-order design model and every MR-damper voltage law (thesis ch. 4)"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="controller"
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
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="V.s2/m"><BaseUnit kg="1" m="1" s="-1" A="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="input" variability="continuous"
      description="Ground acceleration (used by the decentralised bang-bang law)">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="a[1]" valueReference="101" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 1">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="a[2]" valueReference="102" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 2">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="a[3]" valueReference="103" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 3">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="a[4]" valueReference="104" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 4">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="a[5]" valueReference="105" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 5">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="a[6]" valueReference="106" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 6">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="a[7]" valueReference="107" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 7">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="a[8]" valueReference="108" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 8">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="a[9]" valueReference="109" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 9">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="a[10]" valueReference="110" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 10">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="a[11]" valueReference="111" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 11">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="a[12]" valueReference="112" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 12">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="a[13]" valueReference="113" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 13">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="a[14]" valueReference="114" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 14">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="a[15]" valueReference="115" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 15">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="a[16]" valueReference="116" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 16">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="a[17]" valueReference="117" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 17">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="a[18]" valueReference="118" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 18">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="a[19]" valueReference="119" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 19">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="a[20]" valueReference="120" causality="input" variability="continuous"
      description="True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor 20">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="f_meas[1]" valueReference="201" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 1">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="f_meas[2]" valueReference="202" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 2">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="f_meas[3]" valueReference="203" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 3">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="f_meas[4]" valueReference="204" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 4">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="f_meas[5]" valueReference="205" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 5">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="f_meas[6]" valueReference="206" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 6">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="f_meas[7]" valueReference="207" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 7">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="f_meas[8]" valueReference="208" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 8">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="f_meas[9]" valueReference="209" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 9">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="f_meas[10]" valueReference="210" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 10">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="f_meas[11]" valueReference="211" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 11">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="f_meas[12]" valueReference="212" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 12">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="f_meas[13]" valueReference="213" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 13">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="f_meas[14]" valueReference="214" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 14">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="f_meas[15]" valueReference="215" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 15">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="f_meas[16]" valueReference="216" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 16">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="f_meas[17]" valueReference="217" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 17">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="f_meas[18]" valueReference="218" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 18">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="f_meas[19]" valueReference="219" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 19">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="f_meas[20]" valueReference="220" causality="input" variability="continuous"
      description="Measured total device force (positive resists positive dv) of storey 20">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="d[1]" valueReference="301" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 1">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="d[2]" valueReference="302" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 2">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="d[3]" valueReference="303" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 3">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="d[4]" valueReference="304" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 4">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="d[5]" valueReference="305" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 5">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="d[6]" valueReference="306" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 6">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="d[7]" valueReference="307" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 7">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="d[8]" valueReference="308" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 8">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="d[9]" valueReference="309" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 9">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="d[10]" valueReference="310" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 10">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="d[11]" valueReference="311" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 11">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="d[12]" valueReference="312" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 12">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="d[13]" valueReference="313" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 13">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="d[14]" valueReference="314" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 14">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="d[15]" valueReference="315" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 15">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="d[16]" valueReference="316" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 16">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="d[17]" valueReference="317" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 17">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="d[18]" valueReference="318" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 18">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="d[19]" valueReference="319" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 19">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="d[20]" valueReference="320" causality="input" variability="continuous"
      description="Measured drift (device stroke) of storey 20">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="dv[1]" valueReference="401" causality="input" variability="continuous"
      description="Measured drift velocity of storey 1">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="dv[2]" valueReference="402" causality="input" variability="continuous"
      description="Measured drift velocity of storey 2">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="dv[3]" valueReference="403" causality="input" variability="continuous"
      description="Measured drift velocity of storey 3">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="dv[4]" valueReference="404" causality="input" variability="continuous"
      description="Measured drift velocity of storey 4">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="dv[5]" valueReference="405" causality="input" variability="continuous"
      description="Measured drift velocity of storey 5">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="dv[6]" valueReference="406" causality="input" variability="continuous"
      description="Measured drift velocity of storey 6">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="dv[7]" valueReference="407" causality="input" variability="continuous"
      description="Measured drift velocity of storey 7">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="dv[8]" valueReference="408" causality="input" variability="continuous"
      description="Measured drift velocity of storey 8">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="dv[9]" valueReference="409" causality="input" variability="continuous"
      description="Measured drift velocity of storey 9">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="dv[10]" valueReference="410" causality="input" variability="continuous"
      description="Measured drift velocity of storey 10">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="dv[11]" valueReference="411" causality="input" variability="continuous"
      description="Measured drift velocity of storey 11">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="dv[12]" valueReference="412" causality="input" variability="continuous"
      description="Measured drift velocity of storey 12">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="dv[13]" valueReference="413" causality="input" variability="continuous"
      description="Measured drift velocity of storey 13">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="dv[14]" valueReference="414" causality="input" variability="continuous"
      description="Measured drift velocity of storey 14">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="dv[15]" valueReference="415" causality="input" variability="continuous"
      description="Measured drift velocity of storey 15">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="dv[16]" valueReference="416" causality="input" variability="continuous"
      description="Measured drift velocity of storey 16">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="dv[17]" valueReference="417" causality="input" variability="continuous"
      description="Measured drift velocity of storey 17">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="dv[18]" valueReference="418" causality="input" variability="continuous"
      description="Measured drift velocity of storey 18">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="dv[19]" valueReference="419" causality="input" variability="continuous"
      description="Measured drift velocity of storey 19">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="dv[20]" valueReference="420" causality="input" variability="continuous"
      description="Measured drift velocity of storey 20">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="voltage[1]" valueReference="501" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 1">
      <Real unit="V"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="voltage[2]" valueReference="502" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="voltage[3]" valueReference="503" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 3">
      <Real unit="V"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="voltage[4]" valueReference="504" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 4">
      <Real unit="V"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="voltage[5]" valueReference="505" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 5">
      <Real unit="V"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="voltage[6]" valueReference="506" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 6">
      <Real unit="V"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="voltage[7]" valueReference="507" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 7">
      <Real unit="V"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="voltage[8]" valueReference="508" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 8">
      <Real unit="V"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="voltage[9]" valueReference="509" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 9">
      <Real unit="V"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="voltage[10]" valueReference="510" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 10">
      <Real unit="V"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="voltage[11]" valueReference="511" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 11">
      <Real unit="V"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="voltage[12]" valueReference="512" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 12">
      <Real unit="V"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="voltage[13]" valueReference="513" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 13">
      <Real unit="V"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="voltage[14]" valueReference="514" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 14">
      <Real unit="V"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="voltage[15]" valueReference="515" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 15">
      <Real unit="V"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="voltage[16]" valueReference="516" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 16">
      <Real unit="V"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="voltage[17]" valueReference="517" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 17">
      <Real unit="V"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="voltage[18]" valueReference="518" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 18">
      <Real unit="V"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="voltage[19]" valueReference="519" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 19">
      <Real unit="V"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="voltage[20]" valueReference="520" causality="output" variability="discrete" initial="calculated"
      description="Command voltage in [0, v_max] to the dampers of storey 20">
      <Real unit="V"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="f_des[1]" valueReference="601" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 1">
      <Real unit="N"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="f_des[2]" valueReference="602" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 2">
      <Real unit="N"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="f_des[3]" valueReference="603" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 3">
      <Real unit="N"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="f_des[4]" valueReference="604" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 4">
      <Real unit="N"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="f_des[5]" valueReference="605" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 5">
      <Real unit="N"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="f_des[6]" valueReference="606" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 6">
      <Real unit="N"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="f_des[7]" valueReference="607" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 7">
      <Real unit="N"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="f_des[8]" valueReference="608" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 8">
      <Real unit="N"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="f_des[9]" valueReference="609" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 9">
      <Real unit="N"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="f_des[10]" valueReference="610" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 10">
      <Real unit="N"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="f_des[11]" valueReference="611" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 11">
      <Real unit="N"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="f_des[12]" valueReference="612" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 12">
      <Real unit="N"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="f_des[13]" valueReference="613" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 13">
      <Real unit="N"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="f_des[14]" valueReference="614" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 14">
      <Real unit="N"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="f_des[15]" valueReference="615" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 15">
      <Real unit="N"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="f_des[16]" valueReference="616" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 16">
      <Real unit="N"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="f_des[17]" valueReference="617" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 17">
      <Real unit="N"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="f_des[18]" valueReference="618" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 18">
      <Real unit="N"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="f_des[19]" valueReference="619" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 19">
      <Real unit="N"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="f_des[20]" valueReference="620" causality="output" variability="discrete" initial="calculated"
      description="Desired total force of the LQG primary controller of storey 20">
      <Real unit="N"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="f_act[1]" valueReference="701" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 1">
      <Real unit="N"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="f_act[2]" valueReference="702" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 2">
      <Real unit="N"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="f_act[3]" valueReference="703" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 3">
      <Real unit="N"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="f_act[4]" valueReference="704" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 4">
      <Real unit="N"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="f_act[5]" valueReference="705" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 5">
      <Real unit="N"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="f_act[6]" valueReference="706" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 6">
      <Real unit="N"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="f_act[7]" valueReference="707" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 7">
      <Real unit="N"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="f_act[8]" valueReference="708" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 8">
      <Real unit="N"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="f_act[9]" valueReference="709" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 9">
      <Real unit="N"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="f_act[10]" valueReference="710" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 10">
      <Real unit="N"/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="f_act[11]" valueReference="711" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 11">
      <Real unit="N"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="f_act[12]" valueReference="712" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 12">
      <Real unit="N"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="f_act[13]" valueReference="713" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 13">
      <Real unit="N"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="f_act[14]" valueReference="714" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 14">
      <Real unit="N"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="f_act[15]" valueReference="715" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 15">
      <Real unit="N"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="f_act[16]" valueReference="716" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 16">
      <Real unit="N"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="f_act[17]" valueReference="717" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 17">
      <Real unit="N"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="f_act[18]" valueReference="718" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 18">
      <Real unit="N"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="f_act[19]" valueReference="719" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 19">
      <Real unit="N"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="f_act[20]" valueReference="720" causality="output" variability="discrete" initial="calculated"
      description="Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey 20">
      <Real unit="N"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="a_meas[1]" valueReference="801" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 1">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="a_meas[2]" valueReference="802" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 2">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="a_meas[3]" valueReference="803" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 3">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="a_meas[4]" valueReference="804" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 4">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="a_meas[5]" valueReference="805" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 5">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="a_meas[6]" valueReference="806" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 6">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="a_meas[7]" valueReference="807" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 7">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="a_meas[8]" valueReference="808" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 8">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="a_meas[9]" valueReference="809" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 9">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="a_meas[10]" valueReference="810" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 10">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="a_meas[11]" valueReference="811" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 11">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="a_meas[12]" valueReference="812" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 12">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="a_meas[13]" valueReference="813" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 13">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="a_meas[14]" valueReference="814" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 14">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="a_meas[15]" valueReference="815" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 15">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="a_meas[16]" valueReference="816" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 16">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="a_meas[17]" valueReference="817" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 17">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="a_meas[18]" valueReference="818" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 18">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="a_meas[19]" valueReference="819" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 19">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="a_meas[20]" valueReference="820" causality="output" variability="discrete" initial="calculated"
      description="Measured acceleration after noise and A/D (0 without a sensor) of floor 20">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="v_max" valueReference="1000" causality="parameter" variability="fixed" initial="exact"
      description="Maximum command voltage">
      <Real unit="V" min="0" start="10"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="f_capacity" valueReference="1001" causality="parameter" variability="fixed" initial="exact"
      description="Capacity of one device (MCOC f_max per device, active clipping)">
      <Real unit="N" min="0" start="1000000"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="dt_control" valueReference="1002" causality="parameter" variability="fixed" initial="exact"
      description="Control period: samples at t0 + k*dt_control, outputs held in between">
      <Real unit="s" min="1e-06" start="0.005"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="noise_rms" valueReference="1003" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer noise RMS">
      <Real unit="V" min="0" start="0.03"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="sensitivity" valueReference="1004" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer sensitivity (10 V/g)">
      <Real unit="V.s2/m" min="1e-09" start="1.0197162129779282"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="adc_range" valueReference="1005" causality="parameter" variability="fixed" initial="exact"
      description="A/D full-scale range +-adc_range">
      <Real unit="V" min="1e-09" start="10"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="q_weight" valueReference="1006" causality="parameter" variability="fixed" initial="exact"
      description="LQG weight on each floor absolute acceleration (SI)">
      <Real min="0" start="3000000000"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="r_weight" valueReference="1007" causality="parameter" variability="fixed" initial="exact"
      description="LQG weight on each per-device force (SI)">
      <Real min="0" start="0.125"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="gamma_g" valueReference="1008" causality="parameter" variability="fixed" initial="exact"
      description="Ratio of ground-acceleration to sensor-noise intensity for the Kalman filter">
      <Real min="0" start="25"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="mhf_gain" valueReference="1009" causality="parameter" variability="fixed" initial="exact"
      description="Modulated homogeneous friction gain g_n per device">
      <Real unit="N/m" min="0" start="50000000"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="signum_k" valueReference="1010" causality="parameter" variability="fixed" initial="exact"
      description="Signum law constant K (eq. 4.23)">
      <Real start="-0.1"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="law" valueReference="0" causality="parameter" variability="fixed" initial="exact"
      description="Voltage law: 0 passive-off, 1 passive-on, 2 COC, 3 MCOC, 4 MaxMin, 5 TSKInv, 6 Lyapunov, 7 decentralised bang-bang, 8 maximum energy dissipation, 9 modulated homogeneous friction, 10 signum, 11 active">
      <Integer min="0" max="11" start="2"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="seed" valueReference="1" causality="parameter" variability="fixed" initial="exact"
      description="Seed of the sensor noise">
      <Integer start="1"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="n_modes" valueReference="2" causality="parameter" variability="fixed" initial="exact"
      description="Modes of the design model (state dimension 2*n_modes) when the design is computed at initialisation">
      <Integer min="1" max="20" start="20"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="adc_bits" valueReference="3" causality="parameter" variability="fixed" initial="exact"
      description="A/D resolution in bits; 0 = no quantisation">
      <Integer min="0" max="24" start="12"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="signum_n" valueReference="4" causality="parameter" variability="fixed" initial="exact"
      description="Signum law N (eq. 4.23)">
      <Integer min="1" max="1000" start="6"/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="estimator_force" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Forces fed to the Kalman estimator: 0 measured f_meas, 1 desired f_des (thesis 4.34)">
      <Integer min="0" max="1" start="0"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="n_dev[1]" valueReference="101" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 1">
      <Integer min="0" max="100" start="2"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="n_dev[2]" valueReference="102" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 2">
      <Integer min="0" max="100" start="3"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="n_dev[3]" valueReference="103" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 3">
      <Integer min="0" max="100" start="0"/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="n_dev[4]" valueReference="104" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 4">
      <Integer min="0" max="100" start="2"/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="n_dev[5]" valueReference="105" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 5">
      <Integer min="0" max="100" start="0"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="n_dev[6]" valueReference="106" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 6">
      <Integer min="0" max="100" start="2"/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="n_dev[7]" valueReference="107" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 7">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="n_dev[8]" valueReference="108" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 8">
      <Integer min="0" max="100" start="0"/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="n_dev[9]" valueReference="109" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 9">
      <Integer min="0" max="100" start="3"/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="n_dev[10]" valueReference="110" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 10">
      <Integer min="0" max="100" start="2"/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="n_dev[11]" valueReference="111" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 11">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="n_dev[12]" valueReference="112" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 12">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="n_dev[13]" valueReference="113" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 13">
      <Integer min="0" max="100" start="2"/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="n_dev[14]" valueReference="114" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 14">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="n_dev[15]" valueReference="115" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 15">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="n_dev[16]" valueReference="116" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 16">
      <Integer min="0" max="100" start="0"/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="n_dev[17]" valueReference="117" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 17">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="n_dev[18]" valueReference="118" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 18">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="n_dev[19]" valueReference="119" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 19">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="n_dev[20]" valueReference="120" causality="parameter" variability="fixed" initial="exact"
      description="Number of devices in storey 20">
      <Integer min="0" max="100" start="1"/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="sensor[1]" valueReference="101" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 1">
      <Boolean start="false"/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="sensor[2]" valueReference="102" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 2">
      <Boolean start="true"/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="sensor[3]" valueReference="103" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 3">
      <Boolean start="false"/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="sensor[4]" valueReference="104" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 4">
      <Boolean start="true"/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="sensor[5]" valueReference="105" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 5">
      <Boolean start="false"/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="sensor[6]" valueReference="106" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 6">
      <Boolean start="true"/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="sensor[7]" valueReference="107" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 7">
      <Boolean start="false"/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="sensor[8]" valueReference="108" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 8">
      <Boolean start="true"/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="sensor[9]" valueReference="109" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 9">
      <Boolean start="false"/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="sensor[10]" valueReference="110" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 10">
      <Boolean start="true"/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="sensor[11]" valueReference="111" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 11">
      <Boolean start="false"/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="sensor[12]" valueReference="112" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 12">
      <Boolean start="true"/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="sensor[13]" valueReference="113" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 13">
      <Boolean start="false"/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="sensor[14]" valueReference="114" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 14">
      <Boolean start="true"/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="sensor[15]" valueReference="115" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 15">
      <Boolean start="false"/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="sensor[16]" valueReference="116" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 16">
      <Boolean start="true"/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="sensor[17]" valueReference="117" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 17">
      <Boolean start="false"/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="sensor[18]" valueReference="118" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 18">
      <Boolean start="true"/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="sensor[19]" valueReference="119" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 19">
      <Boolean start="false"/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="sensor[20]" valueReference="120" causality="parameter" variability="fixed" initial="exact"
      description="Accelerometer on floor 20">
      <Boolean start="true"/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="design" valueReference="0" causality="parameter" variability="fixed" initial="exact"
      description="Design file (JSON from cosim design: gains, weights, weight profiles, ground-accelerometer noise); its gains are used when the weight parameters match the file, otherwise the design is recomputed with the profiles of the file; relative paths resolve in the resources folder, then the working directory; empty = computed at initialisation">
      <String start=""/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="tsk_inverse" valueReference="1" causality="parameter" variability="fixed" initial="exact"
      description="Inverse TSK model of law 5 (TSKInv, JSON of tsk-fuzzy, one device, docs/tsk-model-format.md); relative paths resolve in the resources folder, then the working directory; read only when law = 5">
      <String start="tskinv-inverse.json"/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="tsk_forward" valueReference="2" causality="parameter" variability="fixed" initial="exact"
      description="Optional forward TSK model of the device force for law 5: when set its prediction replaces f_meas in the inverse model's force feedback; empty = measured force">
      <String start=""/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="input_timing" valueReference="6" causality="parameter" variability="fixed" initial="exact"
      description="When the inputs set before fmi2DoStep(t, h) were sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the controller after its sensors' sources): they are then used one step later, the first being those set during initialisation (docs/controller.md)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="q_drift" valueReference="1011" causality="parameter" variability="fixed" initial="exact"
      description="LQG weight on each storey drift (SI, 1/m2)">
      <Real min="0" start="20000000000000"/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="q_velocity" valueReference="1012" causality="parameter" variability="fixed" initial="exact"
      description="LQG weight on each storey drift velocity (SI, s2/m2)">
      <Real min="0" start="0"/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="forward_tolerance" valueReference="1013" causality="parameter" variability="fixed" initial="exact"
      description="MaxMin: relative tolerance of the forward damper model's integrator, in (0, 0.01] (the damper FMUs keep their own tolerance)">
      <Real min="0" max="0.01" start="1e-06"/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="saturation" valueReference="7" causality="parameter" variability="fixed" initial="exact"
      description="Active law: 0 each storey's demand clipped to its capacity n_dev*f_capacity; 1 every storey's demand scaled by one factor, so that the most loaded storey is at its capacity and the LQG's force pattern is kept">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
