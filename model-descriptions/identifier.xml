<?xml version="1.0" encoding="UTF-8"?>
<!--
  identifier: online structural identification (thesis chapter 5): EKF, IEKF, UKF, IUKF
  (joint state-parameter), RLS with one forgetting factor, AMFF-RLS and AMFF-RLS-UI (unknown
  input). Inputs: measured floor accelerations a_meas[i], ground acceleration ag, known loads
  p[i]; outputs: estimates k_hat[i], c_hat[i], Bouc-Wen parameters, the unknown input u_hat,
  forgetting factors lambda_k[i], lambda_c[i], standard deviations sd_k[i], sd_c[i];
  monitoring: sensor_status[i], sensor_status_ag, n_bad_sensors (stuck, saturated, non-finite
  channels, excluded from the update), frozen[i], and the damage alarm alarm[i], alarm_time[i],
  alarm_size[i], alarm_confidence[i], alarm_any, alarm_first_time. All 20 floors are always present; entries above
  n_storeys are ignored (inputs) or 0 (outputs). Estimates change only in fmi2DoStep (no direct
  feedthrough). The contract: fmus/identifier-fmu/tests/contract.rs checks it against
  fmus/identifier-fmu/src/variables.rs, both ways. See docs/identifier.md.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="identifier"
  guid="{5c1d7e2a-9b43-4f60-8a2e-3d6b1f9c0e47}"
  description="Online structural identification: EKF, IEKF, UKF, IUKF, RLS, AMFF-RLS, AMFF-RLS-UI"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="identifier"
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
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="input" variability="continuous" description="Measured ground acceleration (ignored by AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="a_meas[1]" valueReference="101" causality="input" variability="continuous" description="Measured absolute acceleration of floor 1 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="a_meas[2]" valueReference="102" causality="input" variability="continuous" description="Measured absolute acceleration of floor 2 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="a_meas[3]" valueReference="103" causality="input" variability="continuous" description="Measured absolute acceleration of floor 3 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="a_meas[4]" valueReference="104" causality="input" variability="continuous" description="Measured absolute acceleration of floor 4 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="a_meas[5]" valueReference="105" causality="input" variability="continuous" description="Measured absolute acceleration of floor 5 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="a_meas[6]" valueReference="106" causality="input" variability="continuous" description="Measured absolute acceleration of floor 6 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="a_meas[7]" valueReference="107" causality="input" variability="continuous" description="Measured absolute acceleration of floor 7 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="a_meas[8]" valueReference="108" causality="input" variability="continuous" description="Measured absolute acceleration of floor 8 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="a_meas[9]" valueReference="109" causality="input" variability="continuous" description="Measured absolute acceleration of floor 9 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="a_meas[10]" valueReference="110" causality="input" variability="continuous" description="Measured absolute acceleration of floor 10 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="a_meas[11]" valueReference="111" causality="input" variability="continuous" description="Measured absolute acceleration of floor 11 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="a_meas[12]" valueReference="112" causality="input" variability="continuous" description="Measured absolute acceleration of floor 12 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="a_meas[13]" valueReference="113" causality="input" variability="continuous" description="Measured absolute acceleration of floor 13 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="a_meas[14]" valueReference="114" causality="input" variability="continuous" description="Measured absolute acceleration of floor 14 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="a_meas[15]" valueReference="115" causality="input" variability="continuous" description="Measured absolute acceleration of floor 15 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="a_meas[16]" valueReference="116" causality="input" variability="continuous" description="Measured absolute acceleration of floor 16 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="a_meas[17]" valueReference="117" causality="input" variability="continuous" description="Measured absolute acceleration of floor 17 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="a_meas[18]" valueReference="118" causality="input" variability="continuous" description="Measured absolute acceleration of floor 18 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="a_meas[19]" valueReference="119" causality="input" variability="continuous" description="Measured absolute acceleration of floor 19 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="a_meas[20]" valueReference="120" causality="input" variability="continuous" description="Measured absolute acceleration of floor 20 (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="p[1]" valueReference="201" causality="input" variability="continuous" description="Known external load on floor 1">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="p[2]" valueReference="202" causality="input" variability="continuous" description="Known external load on floor 2">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="p[3]" valueReference="203" causality="input" variability="continuous" description="Known external load on floor 3">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="p[4]" valueReference="204" causality="input" variability="continuous" description="Known external load on floor 4">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="p[5]" valueReference="205" causality="input" variability="continuous" description="Known external load on floor 5">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="p[6]" valueReference="206" causality="input" variability="continuous" description="Known external load on floor 6">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="p[7]" valueReference="207" causality="input" variability="continuous" description="Known external load on floor 7">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="p[8]" valueReference="208" causality="input" variability="continuous" description="Known external load on floor 8">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="p[9]" valueReference="209" causality="input" variability="continuous" description="Known external load on floor 9">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="p[10]" valueReference="210" causality="input" variability="continuous" description="Known external load on floor 10">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="p[11]" valueReference="211" causality="input" variability="continuous" description="Known external load on floor 11">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="p[12]" valueReference="212" causality="input" variability="continuous" description="Known external load on floor 12">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="p[13]" valueReference="213" causality="input" variability="continuous" description="Known external load on floor 13">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="p[14]" valueReference="214" causality="input" variability="continuous" description="Known external load on floor 14">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="p[15]" valueReference="215" causality="input" variability="continuous" description="Known external load on floor 15">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="p[16]" valueReference="216" causality="input" variability="continuous" description="Known external load on floor 16">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="p[17]" valueReference="217" causality="input" variability="continuous" description="Known external load on floor 17">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="p[18]" valueReference="218" causality="input" variability="continuous" description="Known external load on floor 18">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="p[19]" valueReference="219" causality="input" variability="continuous" description="Known external load on floor 19">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="p[20]" valueReference="220" causality="input" variability="continuous" description="Known external load on floor 20">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="u_hat" valueReference="1" causality="output" variability="discrete" initial="calculated" description="AMFF-RLS-UI: estimated unknown input, high-passed (m/s2 for the ground motion, N for a floor load)">
      <Real/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="beta_hat" valueReference="2" causality="output" variability="discrete" initial="calculated" description="Estimated Bouc-Wen beta (SDOF structures)">
      <Real/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="gamma_hat" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Estimated Bouc-Wen gamma (SDOF structures)">
      <Real/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="alpha_hat" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Estimated Bouc-Wen exponent alpha (structure 1, Kalman filters)">
      <Real/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="k_hat[1]" valueReference="301" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 1">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="k_hat[2]" valueReference="302" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 2">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="k_hat[3]" valueReference="303" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 3">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="k_hat[4]" valueReference="304" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 4">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="k_hat[5]" valueReference="305" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 5">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="k_hat[6]" valueReference="306" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 6">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="k_hat[7]" valueReference="307" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 7">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="k_hat[8]" valueReference="308" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 8">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="k_hat[9]" valueReference="309" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 9">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="k_hat[10]" valueReference="310" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 10">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="k_hat[11]" valueReference="311" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 11">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="k_hat[12]" valueReference="312" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 12">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="k_hat[13]" valueReference="313" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 13">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="k_hat[14]" valueReference="314" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 14">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="k_hat[15]" valueReference="315" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 15">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="k_hat[16]" valueReference="316" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 16">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="k_hat[17]" valueReference="317" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 17">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="k_hat[18]" valueReference="318" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 18">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="k_hat[19]" valueReference="319" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 19">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="k_hat[20]" valueReference="320" causality="output" variability="discrete" initial="calculated" description="Estimated stiffness of storey 20">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="c_hat[1]" valueReference="401" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 1">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="c_hat[2]" valueReference="402" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 2">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="c_hat[3]" valueReference="403" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 3">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="c_hat[4]" valueReference="404" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 4">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="c_hat[5]" valueReference="405" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 5">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="c_hat[6]" valueReference="406" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 6">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="c_hat[7]" valueReference="407" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 7">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="c_hat[8]" valueReference="408" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 8">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="c_hat[9]" valueReference="409" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 9">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="c_hat[10]" valueReference="410" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 10">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="c_hat[11]" valueReference="411" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 11">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="c_hat[12]" valueReference="412" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 12">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="c_hat[13]" valueReference="413" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 13">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="c_hat[14]" valueReference="414" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 14">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="c_hat[15]" valueReference="415" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 15">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="c_hat[16]" valueReference="416" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 16">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="c_hat[17]" valueReference="417" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 17">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="c_hat[18]" valueReference="418" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 18">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="c_hat[19]" valueReference="419" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 19">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="c_hat[20]" valueReference="420" causality="output" variability="discrete" initial="calculated" description="Estimated damping of storey 20">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="lambda_k[1]" valueReference="501" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[1] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="lambda_k[2]" valueReference="502" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[2] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="lambda_k[3]" valueReference="503" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[3] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="lambda_k[4]" valueReference="504" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[4] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="lambda_k[5]" valueReference="505" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[5] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="lambda_k[6]" valueReference="506" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[6] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="lambda_k[7]" valueReference="507" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[7] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="lambda_k[8]" valueReference="508" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[8] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="lambda_k[9]" valueReference="509" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[9] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="lambda_k[10]" valueReference="510" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[10] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="lambda_k[11]" valueReference="511" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[11] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="lambda_k[12]" valueReference="512" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[12] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="lambda_k[13]" valueReference="513" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[13] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="lambda_k[14]" valueReference="514" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[14] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="lambda_k[15]" valueReference="515" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[15] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="lambda_k[16]" valueReference="516" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[16] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="lambda_k[17]" valueReference="517" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[17] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="lambda_k[18]" valueReference="518" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[18] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="lambda_k[19]" valueReference="519" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[19] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="lambda_k[20]" valueReference="520" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of k_hat[20] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="lambda_c[1]" valueReference="601" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[1] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="lambda_c[2]" valueReference="602" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[2] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="lambda_c[3]" valueReference="603" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[3] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="lambda_c[4]" valueReference="604" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[4] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="lambda_c[5]" valueReference="605" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[5] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="lambda_c[6]" valueReference="606" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[6] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="lambda_c[7]" valueReference="607" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[7] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="lambda_c[8]" valueReference="608" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[8] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="lambda_c[9]" valueReference="609" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[9] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="lambda_c[10]" valueReference="610" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[10] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="lambda_c[11]" valueReference="611" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[11] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="lambda_c[12]" valueReference="612" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[12] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="lambda_c[13]" valueReference="613" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[13] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="lambda_c[14]" valueReference="614" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[14] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="lambda_c[15]" valueReference="615" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[15] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="lambda_c[16]" valueReference="616" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[16] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="lambda_c[17]" valueReference="617" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[17] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="lambda_c[18]" valueReference="618" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[18] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="lambda_c[19]" valueReference="619" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[19] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="lambda_c[20]" valueReference="620" causality="output" variability="discrete" initial="calculated" description="Forgetting factor of c_hat[20] (RLS family; 1 otherwise)">
      <Real/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="x_hat[1]" valueReference="701" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 1 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="x_hat[2]" valueReference="702" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 2 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="x_hat[3]" valueReference="703" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 3 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="x_hat[4]" valueReference="704" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 4 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="x_hat[5]" valueReference="705" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 5 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="x_hat[6]" valueReference="706" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 6 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="x_hat[7]" valueReference="707" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 7 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="x_hat[8]" valueReference="708" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 8 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="x_hat[9]" valueReference="709" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 9 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="x_hat[10]" valueReference="710" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 10 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="x_hat[11]" valueReference="711" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 11 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="x_hat[12]" valueReference="712" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 12 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="x_hat[13]" valueReference="713" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 13 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="x_hat[14]" valueReference="714" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 14 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="x_hat[15]" valueReference="715" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 15 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="x_hat[16]" valueReference="716" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 16 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="x_hat[17]" valueReference="717" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 17 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="x_hat[18]" valueReference="718" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 18 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="x_hat[19]" valueReference="719" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 19 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="x_hat[20]" valueReference="720" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated displacement of floor 20 relative to the ground">
      <Real unit="m"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="v_hat[1]" valueReference="801" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 1 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="v_hat[2]" valueReference="802" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 2 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="v_hat[3]" valueReference="803" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 3 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="v_hat[4]" valueReference="804" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 4 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="v_hat[5]" valueReference="805" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 5 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="v_hat[6]" valueReference="806" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 6 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="v_hat[7]" valueReference="807" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 7 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="v_hat[8]" valueReference="808" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 8 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="v_hat[9]" valueReference="809" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 9 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="v_hat[10]" valueReference="810" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 10 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="v_hat[11]" valueReference="811" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 11 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="v_hat[12]" valueReference="812" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 12 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="v_hat[13]" valueReference="813" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 13 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="v_hat[14]" valueReference="814" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 14 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="v_hat[15]" valueReference="815" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 15 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="v_hat[16]" valueReference="816" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 16 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="v_hat[17]" valueReference="817" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 17 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="v_hat[18]" valueReference="818" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 18 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="v_hat[19]" valueReference="819" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 19 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="v_hat[20]" valueReference="820" causality="output" variability="discrete" initial="calculated" description="Kalman filters: estimated velocity of floor 20 relative to the ground">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="algorithm" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="1 EKF, 2 IEKF, 3 UKF, 4 IUKF, 5 RLS (one factor), 6 AMFF-RLS, 7 AMFF-RLS-UI">
      <Integer start="3" min="1" max="7"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="n_storeys" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Number of storeys N">
      <Integer start="2" min="1" max="20"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="preset" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="0: use the parameters; 1-7: the thesis chapter 5 structure and initial guess of shear_building preset 1-7 (docs/identifier.md)">
      <Integer start="0" min="0" max="7"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="structure" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="0 linear storeys, 1 SDOF Bouc-Wen (5-21, Kalman filters), 2 SDOF Bouc-Wen force form (5-55, AMFF-RLS)">
      <Integer start="0" min="0" max="2"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="unknown_floor" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="AMFF-RLS-UI: 0 ground motion unknown, j: load on floor j unknown">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="seed" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Seed of the internal measurement noise">
      <Integer start="1" min="0" max="2147483647"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="hysteresis" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="Structure 2: 1 also estimates beta and gamma">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="noise_ratio" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="RMS noise-to-signal ratio of noise added inside to a_meas and ag (0: none)">
      <Real start="0.0" min="0"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="p0" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="RLS family: initial covariance of each parameter">
      <Real start="10000000000.0" min="1e-300"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="lambda_sff" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="RLS (algorithm 5): the forgetting factor">
      <Real start="0.95" min="5e-1" max="1"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="fc" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="RLS family: corner of the leaky integrators and high-pass filters">
      <Real unit="Hz" start="0.05" min="1e-6"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="sigma_a" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Kalman filters: measurement noise standard deviation of a_meas">
      <Real unit="m/s2" start="0.01" min="1e-12"/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="sigma_ag" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Kalman filters: noise standard deviation of ag (process noise)">
      <Real unit="m/s2" start="0.005" min="0"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="beta0" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Initial guess of Bouc-Wen beta">
      <Real start="0.0"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="gamma0" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Initial guess of Bouc-Wen gamma">
      <Real start="0.5"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="alpha0" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the Bouc-Wen exponent (structure 2: the known exponent n)">
      <Real start="1.0" min="1e-1"/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="m[1]" valueReference="901" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 1 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="m[2]" valueReference="902" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 2 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="m[3]" valueReference="903" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 3 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="m[4]" valueReference="904" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 4 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="m[5]" valueReference="905" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 5 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="m[6]" valueReference="906" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 6 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="m[7]" valueReference="907" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 7 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="m[8]" valueReference="908" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 8 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="m[9]" valueReference="909" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 9 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="m[10]" valueReference="910" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 10 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="m[11]" valueReference="911" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 11 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="m[12]" valueReference="912" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 12 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="m[13]" valueReference="913" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 13 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="m[14]" valueReference="914" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 14 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="m[15]" valueReference="915" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 15 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="m[16]" valueReference="916" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 16 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="m[17]" valueReference="917" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 17 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="m[18]" valueReference="918" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 18 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="m[19]" valueReference="919" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 19 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="m[20]" valueReference="920" causality="parameter" variability="fixed" initial="exact" description="Mass of floor 20 (known)">
      <Real unit="kg" start="1.0" min="1e-300"/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="k0[1]" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 1">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="k0[2]" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 2">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="k0[3]" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 3">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="k0[4]" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 4">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="k0[5]" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 5">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="k0[6]" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 6">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="k0[7]" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 7">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="k0[8]" valueReference="1008" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 8">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="k0[9]" valueReference="1009" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 9">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="k0[10]" valueReference="1010" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 10">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="k0[11]" valueReference="1011" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 11">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="k0[12]" valueReference="1012" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 12">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="k0[13]" valueReference="1013" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 13">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="k0[14]" valueReference="1014" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 14">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="k0[15]" valueReference="1015" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 15">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="k0[16]" valueReference="1016" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 16">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="k0[17]" valueReference="1017" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 17">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="k0[18]" valueReference="1018" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 18">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="k0[19]" valueReference="1019" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 19">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="k0[20]" valueReference="1020" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the stiffness of storey 20">
      <Real unit="N/m" start="5.0"/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="c0[1]" valueReference="1101" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 1">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="c0[2]" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 2">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="c0[3]" valueReference="1103" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 3">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="c0[4]" valueReference="1104" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 4">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="c0[5]" valueReference="1105" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 5">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 227 --><ScalarVariable name="c0[6]" valueReference="1106" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 6">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 228 --><ScalarVariable name="c0[7]" valueReference="1107" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 7">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 229 --><ScalarVariable name="c0[8]" valueReference="1108" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 8">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 230 --><ScalarVariable name="c0[9]" valueReference="1109" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 9">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 231 --><ScalarVariable name="c0[10]" valueReference="1110" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 10">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 232 --><ScalarVariable name="c0[11]" valueReference="1111" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 11">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 233 --><ScalarVariable name="c0[12]" valueReference="1112" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 12">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 234 --><ScalarVariable name="c0[13]" valueReference="1113" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 13">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 235 --><ScalarVariable name="c0[14]" valueReference="1114" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 14">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 236 --><ScalarVariable name="c0[15]" valueReference="1115" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 15">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 237 --><ScalarVariable name="c0[16]" valueReference="1116" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 16">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 238 --><ScalarVariable name="c0[17]" valueReference="1117" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 17">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 239 --><ScalarVariable name="c0[18]" valueReference="1118" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 18">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 240 --><ScalarVariable name="c0[19]" valueReference="1119" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 19">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 241 --><ScalarVariable name="c0[20]" valueReference="1120" causality="parameter" variability="fixed" initial="exact" description="Initial guess of the damping of storey 20">
      <Real unit="N.s/m" start="0.3"/></ScalarVariable>
    <!-- 242 --><ScalarVariable name="input_timing" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="When a_meas set before fmi2DoStep(t, h) was sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the identifier after the structure; used one step later, docs/identifier.md)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 243 --><ScalarVariable name="update" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="0 the thesis's update, 1 excitation-aware: RLS family forgets, Kalman filters open the parameter noise, only while the data excite and show a change (docs/identifier.md)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 244 --><ScalarVariable name="sd_k[1]" valueReference="1201" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[1] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 245 --><ScalarVariable name="sd_k[2]" valueReference="1202" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[2] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 246 --><ScalarVariable name="sd_k[3]" valueReference="1203" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[3] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 247 --><ScalarVariable name="sd_k[4]" valueReference="1204" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[4] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 248 --><ScalarVariable name="sd_k[5]" valueReference="1205" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[5] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 249 --><ScalarVariable name="sd_k[6]" valueReference="1206" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[6] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 250 --><ScalarVariable name="sd_k[7]" valueReference="1207" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[7] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 251 --><ScalarVariable name="sd_k[8]" valueReference="1208" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[8] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 252 --><ScalarVariable name="sd_k[9]" valueReference="1209" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[9] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 253 --><ScalarVariable name="sd_k[10]" valueReference="1210" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[10] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 254 --><ScalarVariable name="sd_k[11]" valueReference="1211" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[11] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 255 --><ScalarVariable name="sd_k[12]" valueReference="1212" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[12] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 256 --><ScalarVariable name="sd_k[13]" valueReference="1213" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[13] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 257 --><ScalarVariable name="sd_k[14]" valueReference="1214" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[14] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 258 --><ScalarVariable name="sd_k[15]" valueReference="1215" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[15] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 259 --><ScalarVariable name="sd_k[16]" valueReference="1216" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[16] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 260 --><ScalarVariable name="sd_k[17]" valueReference="1217" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[17] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 261 --><ScalarVariable name="sd_k[18]" valueReference="1218" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[18] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 262 --><ScalarVariable name="sd_k[19]" valueReference="1219" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[19] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 263 --><ScalarVariable name="sd_k[20]" valueReference="1220" causality="output" variability="discrete" initial="calculated" description="Standard deviation of k_hat[20] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 264 --><ScalarVariable name="sd_c[1]" valueReference="1301" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[1] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 265 --><ScalarVariable name="sd_c[2]" valueReference="1302" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[2] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 266 --><ScalarVariable name="sd_c[3]" valueReference="1303" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[3] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 267 --><ScalarVariable name="sd_c[4]" valueReference="1304" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[4] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 268 --><ScalarVariable name="sd_c[5]" valueReference="1305" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[5] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 269 --><ScalarVariable name="sd_c[6]" valueReference="1306" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[6] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 270 --><ScalarVariable name="sd_c[7]" valueReference="1307" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[7] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 271 --><ScalarVariable name="sd_c[8]" valueReference="1308" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[8] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 272 --><ScalarVariable name="sd_c[9]" valueReference="1309" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[9] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 273 --><ScalarVariable name="sd_c[10]" valueReference="1310" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[10] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 274 --><ScalarVariable name="sd_c[11]" valueReference="1311" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[11] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 275 --><ScalarVariable name="sd_c[12]" valueReference="1312" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[12] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 276 --><ScalarVariable name="sd_c[13]" valueReference="1313" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[13] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 277 --><ScalarVariable name="sd_c[14]" valueReference="1314" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[14] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 278 --><ScalarVariable name="sd_c[15]" valueReference="1315" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[15] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 279 --><ScalarVariable name="sd_c[16]" valueReference="1316" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[16] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 280 --><ScalarVariable name="sd_c[17]" valueReference="1317" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[17] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 281 --><ScalarVariable name="sd_c[18]" valueReference="1318" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[18] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 282 --><ScalarVariable name="sd_c[19]" valueReference="1319" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[19] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 283 --><ScalarVariable name="sd_c[20]" valueReference="1320" causality="output" variability="discrete" initial="calculated" description="Standard deviation of c_hat[20] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)">
      <Real unit="N.s/m"/></ScalarVariable>
    <!-- 284 --><ScalarVariable name="sensor_check" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="1: stuck (constant longer than stuck_window) and saturated (clipped) channels are detected and excluded; 0: only non-finite values are (always excluded)">
      <Integer start="1" min="0" max="1"/></ScalarVariable>
    <!-- 285 --><ScalarVariable name="stuck_window" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="A channel repeating the identical value for longer than this is reported stuck (a run longer than 0.1 s is excluded from its first sample on)">
      <Real unit="s" start="0.5" min="0.0"/></ScalarVariable>
    <!-- 286 --><ScalarVariable name="alarm_threshold" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: relative stiffness loss 1 - k_hat/k_ref above which a storey may alarm">
      <Real start="0.1" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 287 --><ScalarVariable name="alarm_z" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: the loss must exceed this many standard deviations sd_k">
      <Real start="3.0" min="0.0"/></ScalarVariable>
    <!-- 288 --><ScalarVariable name="alarm_hold" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: the loss must persist this long while the data excite (0: 1 s for the Kalman filters, 2 s for the RLS family)">
      <Real unit="s" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 289 --><ScalarVariable name="k_ref[1]" valueReference="1401" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 1 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 290 --><ScalarVariable name="k_ref[2]" valueReference="1402" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 2 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 291 --><ScalarVariable name="k_ref[3]" valueReference="1403" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 3 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 292 --><ScalarVariable name="k_ref[4]" valueReference="1404" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 4 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 293 --><ScalarVariable name="k_ref[5]" valueReference="1405" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 5 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 294 --><ScalarVariable name="k_ref[6]" valueReference="1406" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 6 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 295 --><ScalarVariable name="k_ref[7]" valueReference="1407" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 7 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 296 --><ScalarVariable name="k_ref[8]" valueReference="1408" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 8 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 297 --><ScalarVariable name="k_ref[9]" valueReference="1409" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 9 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 298 --><ScalarVariable name="k_ref[10]" valueReference="1410" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 10 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 299 --><ScalarVariable name="k_ref[11]" valueReference="1411" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 11 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 300 --><ScalarVariable name="k_ref[12]" valueReference="1412" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 12 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 301 --><ScalarVariable name="k_ref[13]" valueReference="1413" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 13 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 302 --><ScalarVariable name="k_ref[14]" valueReference="1414" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 14 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 303 --><ScalarVariable name="k_ref[15]" valueReference="1415" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 15 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 304 --><ScalarVariable name="k_ref[16]" valueReference="1416" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 16 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 305 --><ScalarVariable name="k_ref[17]" valueReference="1417" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 17 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 306 --><ScalarVariable name="k_ref[18]" valueReference="1418" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 18 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 307 --><ScalarVariable name="k_ref[19]" valueReference="1419" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 19 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 308 --><ScalarVariable name="k_ref[20]" valueReference="1420" causality="parameter" variability="fixed" initial="exact" description="Undamaged stiffness of storey 20 for the alarm (0: estimated in the first well-excited window)">
      <Real unit="N/m" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 309 --><ScalarVariable name="alarm_first_time" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Time of the first damage alarm of any storey (-1: none)">
      <Real unit="s"/></ScalarVariable>
    <!-- 310 --><ScalarVariable name="alarm_time[1]" valueReference="1501" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 1 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 311 --><ScalarVariable name="alarm_time[2]" valueReference="1502" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 2 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 312 --><ScalarVariable name="alarm_time[3]" valueReference="1503" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 3 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 313 --><ScalarVariable name="alarm_time[4]" valueReference="1504" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 4 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 314 --><ScalarVariable name="alarm_time[5]" valueReference="1505" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 5 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 315 --><ScalarVariable name="alarm_time[6]" valueReference="1506" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 6 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 316 --><ScalarVariable name="alarm_time[7]" valueReference="1507" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 7 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 317 --><ScalarVariable name="alarm_time[8]" valueReference="1508" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 8 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 318 --><ScalarVariable name="alarm_time[9]" valueReference="1509" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 9 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 319 --><ScalarVariable name="alarm_time[10]" valueReference="1510" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 10 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 320 --><ScalarVariable name="alarm_time[11]" valueReference="1511" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 11 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 321 --><ScalarVariable name="alarm_time[12]" valueReference="1512" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 12 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 322 --><ScalarVariable name="alarm_time[13]" valueReference="1513" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 13 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 323 --><ScalarVariable name="alarm_time[14]" valueReference="1514" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 14 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 324 --><ScalarVariable name="alarm_time[15]" valueReference="1515" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 15 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 325 --><ScalarVariable name="alarm_time[16]" valueReference="1516" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 16 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 326 --><ScalarVariable name="alarm_time[17]" valueReference="1517" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 17 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 327 --><ScalarVariable name="alarm_time[18]" valueReference="1518" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 18 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 328 --><ScalarVariable name="alarm_time[19]" valueReference="1519" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 19 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 329 --><ScalarVariable name="alarm_time[20]" valueReference="1520" causality="output" variability="discrete" initial="calculated" description="Time the damage alarm of storey 20 was raised (-1: not raised)">
      <Real unit="s"/></ScalarVariable>
    <!-- 330 --><ScalarVariable name="alarm_size[1]" valueReference="1601" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 1: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 331 --><ScalarVariable name="alarm_size[2]" valueReference="1602" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 2: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 332 --><ScalarVariable name="alarm_size[3]" valueReference="1603" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 3: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 333 --><ScalarVariable name="alarm_size[4]" valueReference="1604" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 4: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 334 --><ScalarVariable name="alarm_size[5]" valueReference="1605" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 5: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 335 --><ScalarVariable name="alarm_size[6]" valueReference="1606" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 6: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 336 --><ScalarVariable name="alarm_size[7]" valueReference="1607" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 7: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 337 --><ScalarVariable name="alarm_size[8]" valueReference="1608" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 8: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 338 --><ScalarVariable name="alarm_size[9]" valueReference="1609" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 9: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 339 --><ScalarVariable name="alarm_size[10]" valueReference="1610" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 10: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 340 --><ScalarVariable name="alarm_size[11]" valueReference="1611" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 11: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 341 --><ScalarVariable name="alarm_size[12]" valueReference="1612" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 12: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 342 --><ScalarVariable name="alarm_size[13]" valueReference="1613" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 13: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 343 --><ScalarVariable name="alarm_size[14]" valueReference="1614" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 14: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 344 --><ScalarVariable name="alarm_size[15]" valueReference="1615" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 15: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 345 --><ScalarVariable name="alarm_size[16]" valueReference="1616" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 16: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 346 --><ScalarVariable name="alarm_size[17]" valueReference="1617" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 17: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 347 --><ScalarVariable name="alarm_size[18]" valueReference="1618" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 18: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 348 --><ScalarVariable name="alarm_size[19]" valueReference="1619" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 19: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 349 --><ScalarVariable name="alarm_size[20]" valueReference="1620" causality="output" variability="discrete" initial="calculated" description="Estimated relative stiffness loss of storey 20: 1 - k_hat/k_ref (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 350 --><ScalarVariable name="alarm_confidence[1]" valueReference="1701" causality="output" variability="discrete" initial="calculated" description="Loss of storey 1 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 351 --><ScalarVariable name="alarm_confidence[2]" valueReference="1702" causality="output" variability="discrete" initial="calculated" description="Loss of storey 2 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 352 --><ScalarVariable name="alarm_confidence[3]" valueReference="1703" causality="output" variability="discrete" initial="calculated" description="Loss of storey 3 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 353 --><ScalarVariable name="alarm_confidence[4]" valueReference="1704" causality="output" variability="discrete" initial="calculated" description="Loss of storey 4 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 354 --><ScalarVariable name="alarm_confidence[5]" valueReference="1705" causality="output" variability="discrete" initial="calculated" description="Loss of storey 5 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 355 --><ScalarVariable name="alarm_confidence[6]" valueReference="1706" causality="output" variability="discrete" initial="calculated" description="Loss of storey 6 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 356 --><ScalarVariable name="alarm_confidence[7]" valueReference="1707" causality="output" variability="discrete" initial="calculated" description="Loss of storey 7 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 357 --><ScalarVariable name="alarm_confidence[8]" valueReference="1708" causality="output" variability="discrete" initial="calculated" description="Loss of storey 8 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 358 --><ScalarVariable name="alarm_confidence[9]" valueReference="1709" causality="output" variability="discrete" initial="calculated" description="Loss of storey 9 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 359 --><ScalarVariable name="alarm_confidence[10]" valueReference="1710" causality="output" variability="discrete" initial="calculated" description="Loss of storey 10 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 360 --><ScalarVariable name="alarm_confidence[11]" valueReference="1711" causality="output" variability="discrete" initial="calculated" description="Loss of storey 11 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 361 --><ScalarVariable name="alarm_confidence[12]" valueReference="1712" causality="output" variability="discrete" initial="calculated" description="Loss of storey 12 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 362 --><ScalarVariable name="alarm_confidence[13]" valueReference="1713" causality="output" variability="discrete" initial="calculated" description="Loss of storey 13 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 363 --><ScalarVariable name="alarm_confidence[14]" valueReference="1714" causality="output" variability="discrete" initial="calculated" description="Loss of storey 14 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 364 --><ScalarVariable name="alarm_confidence[15]" valueReference="1715" causality="output" variability="discrete" initial="calculated" description="Loss of storey 15 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 365 --><ScalarVariable name="alarm_confidence[16]" valueReference="1716" causality="output" variability="discrete" initial="calculated" description="Loss of storey 16 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 366 --><ScalarVariable name="alarm_confidence[17]" valueReference="1717" causality="output" variability="discrete" initial="calculated" description="Loss of storey 17 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 367 --><ScalarVariable name="alarm_confidence[18]" valueReference="1718" causality="output" variability="discrete" initial="calculated" description="Loss of storey 18 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 368 --><ScalarVariable name="alarm_confidence[19]" valueReference="1719" causality="output" variability="discrete" initial="calculated" description="Loss of storey 19 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 369 --><ScalarVariable name="alarm_confidence[20]" valueReference="1720" causality="output" variability="discrete" initial="calculated" description="Loss of storey 20 in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)">
      <Real/></ScalarVariable>
    <!-- 370 --><ScalarVariable name="n_bad_sensors" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Number of measured channels (a_meas and ag) reported bad">
      <Integer/></ScalarVariable>
    <!-- 371 --><ScalarVariable name="sensor_status_ag" valueReference="11" causality="output" variability="discrete" initial="calculated" description="Status of ag: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 372 --><ScalarVariable name="alarm_any" valueReference="12" causality="output" variability="discrete" initial="calculated" description="1 when any storey has raised its damage alarm (latched)">
      <Integer/></ScalarVariable>
    <!-- 373 --><ScalarVariable name="sensor_status[1]" valueReference="101" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[1]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 374 --><ScalarVariable name="sensor_status[2]" valueReference="102" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[2]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 375 --><ScalarVariable name="sensor_status[3]" valueReference="103" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[3]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 376 --><ScalarVariable name="sensor_status[4]" valueReference="104" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[4]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 377 --><ScalarVariable name="sensor_status[5]" valueReference="105" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[5]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 378 --><ScalarVariable name="sensor_status[6]" valueReference="106" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[6]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 379 --><ScalarVariable name="sensor_status[7]" valueReference="107" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[7]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 380 --><ScalarVariable name="sensor_status[8]" valueReference="108" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[8]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 381 --><ScalarVariable name="sensor_status[9]" valueReference="109" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[9]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 382 --><ScalarVariable name="sensor_status[10]" valueReference="110" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[10]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 383 --><ScalarVariable name="sensor_status[11]" valueReference="111" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[11]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 384 --><ScalarVariable name="sensor_status[12]" valueReference="112" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[12]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 385 --><ScalarVariable name="sensor_status[13]" valueReference="113" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[13]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 386 --><ScalarVariable name="sensor_status[14]" valueReference="114" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[14]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 387 --><ScalarVariable name="sensor_status[15]" valueReference="115" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[15]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 388 --><ScalarVariable name="sensor_status[16]" valueReference="116" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[16]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 389 --><ScalarVariable name="sensor_status[17]" valueReference="117" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[17]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 390 --><ScalarVariable name="sensor_status[18]" valueReference="118" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[18]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 391 --><ScalarVariable name="sensor_status[19]" valueReference="119" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[19]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 392 --><ScalarVariable name="sensor_status[20]" valueReference="120" causality="output" variability="discrete" initial="calculated" description="Status of a_meas[20]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite">
      <Integer/></ScalarVariable>
    <!-- 393 --><ScalarVariable name="alarm[1]" valueReference="201" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 1: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 394 --><ScalarVariable name="alarm[2]" valueReference="202" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 2: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 395 --><ScalarVariable name="alarm[3]" valueReference="203" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 3: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 396 --><ScalarVariable name="alarm[4]" valueReference="204" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 4: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 397 --><ScalarVariable name="alarm[5]" valueReference="205" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 5: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 398 --><ScalarVariable name="alarm[6]" valueReference="206" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 6: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 399 --><ScalarVariable name="alarm[7]" valueReference="207" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 7: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 400 --><ScalarVariable name="alarm[8]" valueReference="208" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 8: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 401 --><ScalarVariable name="alarm[9]" valueReference="209" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 9: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 402 --><ScalarVariable name="alarm[10]" valueReference="210" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 10: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 403 --><ScalarVariable name="alarm[11]" valueReference="211" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 11: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 404 --><ScalarVariable name="alarm[12]" valueReference="212" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 12: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 405 --><ScalarVariable name="alarm[13]" valueReference="213" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 13: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 406 --><ScalarVariable name="alarm[14]" valueReference="214" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 14: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 407 --><ScalarVariable name="alarm[15]" valueReference="215" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 15: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 408 --><ScalarVariable name="alarm[16]" valueReference="216" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 16: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 409 --><ScalarVariable name="alarm[17]" valueReference="217" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 17: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 410 --><ScalarVariable name="alarm[18]" valueReference="218" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 18: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 411 --><ScalarVariable name="alarm[19]" valueReference="219" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 19: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 412 --><ScalarVariable name="alarm[20]" valueReference="220" causality="output" variability="discrete" initial="calculated" description="Damage alarm of storey 20: 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)">
      <Integer/></ScalarVariable>
    <!-- 413 --><ScalarVariable name="frozen[1]" valueReference="301" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[1] and c_hat[1] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 414 --><ScalarVariable name="frozen[2]" valueReference="302" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[2] and c_hat[2] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 415 --><ScalarVariable name="frozen[3]" valueReference="303" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[3] and c_hat[3] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 416 --><ScalarVariable name="frozen[4]" valueReference="304" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[4] and c_hat[4] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 417 --><ScalarVariable name="frozen[5]" valueReference="305" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[5] and c_hat[5] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 418 --><ScalarVariable name="frozen[6]" valueReference="306" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[6] and c_hat[6] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 419 --><ScalarVariable name="frozen[7]" valueReference="307" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[7] and c_hat[7] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 420 --><ScalarVariable name="frozen[8]" valueReference="308" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[8] and c_hat[8] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 421 --><ScalarVariable name="frozen[9]" valueReference="309" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[9] and c_hat[9] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 422 --><ScalarVariable name="frozen[10]" valueReference="310" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[10] and c_hat[10] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 423 --><ScalarVariable name="frozen[11]" valueReference="311" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[11] and c_hat[11] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 424 --><ScalarVariable name="frozen[12]" valueReference="312" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[12] and c_hat[12] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 425 --><ScalarVariable name="frozen[13]" valueReference="313" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[13] and c_hat[13] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 426 --><ScalarVariable name="frozen[14]" valueReference="314" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[14] and c_hat[14] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 427 --><ScalarVariable name="frozen[15]" valueReference="315" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[15] and c_hat[15] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 428 --><ScalarVariable name="frozen[16]" valueReference="316" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[16] and c_hat[16] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 429 --><ScalarVariable name="frozen[17]" valueReference="317" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[17] and c_hat[17] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 430 --><ScalarVariable name="frozen[18]" valueReference="318" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[18] and c_hat[18] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 431 --><ScalarVariable name="frozen[19]" valueReference="319" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[19] and c_hat[19] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 432 --><ScalarVariable name="frozen[20]" valueReference="320" causality="output" variability="discrete" initial="calculated" description="1 while k_hat[20] and c_hat[20] are held because a channel they need is excluded">
      <Integer/></ScalarVariable>
    <!-- 433 --><ScalarVariable name="bias_compensation" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="AMFF-RLS (6) on linear storeys with update = 1: 1 compensates the errors-in-variables bias of the measurement noise in the integrated regressors (bias-compensated least squares), the noise sd of a_meas and ag taken as sigma_a and sigma_ag; 0: none (docs/identifier.md)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
