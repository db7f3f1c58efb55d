<?xml version="1.0" encoding="UTF-8"?>
<!--
  modal_identifier: online modal identification of the 20-storey frame (fmus/modal-identifier,
  docs/monitoring.md): 2nd-order Butterworth prefilter and decimation, multi-output ARX by
  recursive least squares with forgetting, modal frequencies and damping of the AR part,
  tracked against the intact (baseline) frequencies. Inputs: measured ground acceleration ag,
  measured absolute floor accelerations a_meas[i] (only floors with sensor[i] are read);
  outputs: f_est[k], zeta_est[k], identified[k] (k = 1..3), updates, rms_a, and the damage
  alarm on the monitored mode's frequency (alarm, alarm_time, alarm_size, alarm_confidence,
  alarm_mode, alarm_region, alarm_ready, alarm_excited, alarm_active, alarm_current_*; its
  settings the alarm_* parameters, alarm_baseline_f = 0: learn the baseline). Optional
  inputs: measured storey device forces f_dev[j], summed into the ARX input channels
  force_group[j] = 1..G (0, the default: not read) and divided by force_scale.
  Discrete, sampled: samples at t0 + n*sample_period, fmi2DoStep(t, h) takes those in
  [t, t + h) with the inputs held (intended: h = sample_period, one sample per step); one
  identifier update every `decimation` samples. Outputs change only inside fmi2DoStep (no
  direct feedthrough). Written as the contract (the per-floor families were expanded from the
  variable table once); fmus/modal-identifier-fmu/tests/contract.rs checks it against
  fmus/modal-identifier-fmu/src/variables.rs, both ways.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="modal_identifier"
  guid="{8e4b2c71-3d9a-4f05-b6e8-1a7c5d20f934}"
  description="Online modal identification (prefilter, recursive multi-output ARX, modal frequencies and damping) from floor and ground accelerations"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="modal_identifier"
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
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="input" variability="continuous" description="Measured ground acceleration (the identifier's input)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="a_meas[1]" valueReference="101" causality="input" variability="continuous" description="Measured absolute acceleration of floor 1 (read only when sensor[1] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="a_meas[2]" valueReference="102" causality="input" variability="continuous" description="Measured absolute acceleration of floor 2 (read only when sensor[2] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="a_meas[3]" valueReference="103" causality="input" variability="continuous" description="Measured absolute acceleration of floor 3 (read only when sensor[3] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="a_meas[4]" valueReference="104" causality="input" variability="continuous" description="Measured absolute acceleration of floor 4 (read only when sensor[4] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="a_meas[5]" valueReference="105" causality="input" variability="continuous" description="Measured absolute acceleration of floor 5 (read only when sensor[5] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="a_meas[6]" valueReference="106" causality="input" variability="continuous" description="Measured absolute acceleration of floor 6 (read only when sensor[6] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="a_meas[7]" valueReference="107" causality="input" variability="continuous" description="Measured absolute acceleration of floor 7 (read only when sensor[7] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="a_meas[8]" valueReference="108" causality="input" variability="continuous" description="Measured absolute acceleration of floor 8 (read only when sensor[8] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="a_meas[9]" valueReference="109" causality="input" variability="continuous" description="Measured absolute acceleration of floor 9 (read only when sensor[9] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="a_meas[10]" valueReference="110" causality="input" variability="continuous" description="Measured absolute acceleration of floor 10 (read only when sensor[10] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="a_meas[11]" valueReference="111" causality="input" variability="continuous" description="Measured absolute acceleration of floor 11 (read only when sensor[11] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="a_meas[12]" valueReference="112" causality="input" variability="continuous" description="Measured absolute acceleration of floor 12 (read only when sensor[12] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="a_meas[13]" valueReference="113" causality="input" variability="continuous" description="Measured absolute acceleration of floor 13 (read only when sensor[13] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="a_meas[14]" valueReference="114" causality="input" variability="continuous" description="Measured absolute acceleration of floor 14 (read only when sensor[14] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="a_meas[15]" valueReference="115" causality="input" variability="continuous" description="Measured absolute acceleration of floor 15 (read only when sensor[15] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="a_meas[16]" valueReference="116" causality="input" variability="continuous" description="Measured absolute acceleration of floor 16 (read only when sensor[16] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="a_meas[17]" valueReference="117" causality="input" variability="continuous" description="Measured absolute acceleration of floor 17 (read only when sensor[17] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="a_meas[18]" valueReference="118" causality="input" variability="continuous" description="Measured absolute acceleration of floor 18 (read only when sensor[18] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="a_meas[19]" valueReference="119" causality="input" variability="continuous" description="Measured absolute acceleration of floor 19 (read only when sensor[19] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="a_meas[20]" valueReference="120" causality="input" variability="continuous" description="Measured absolute acceleration of floor 20 (read only when sensor[20] is true)">
      <Real unit="m/s2" start="0.0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="sensor[1]" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 1: a_meas[1] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="sensor[2]" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 2: a_meas[2] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="sensor[3]" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 3: a_meas[3] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="sensor[4]" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 4: a_meas[4] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="sensor[5]" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 5: a_meas[5] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="sensor[6]" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 6: a_meas[6] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="sensor[7]" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 7: a_meas[7] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="sensor[8]" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 8: a_meas[8] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="sensor[9]" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 9: a_meas[9] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="sensor[10]" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 10: a_meas[10] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="sensor[11]" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 11: a_meas[11] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="sensor[12]" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 12: a_meas[12] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="sensor[13]" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 13: a_meas[13] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="sensor[14]" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 14: a_meas[14] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="sensor[15]" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 15: a_meas[15] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="sensor[16]" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 16: a_meas[16] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="sensor[17]" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 17: a_meas[17] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="sensor[18]" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 18: a_meas[18] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="sensor[19]" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 19: a_meas[19] is an output channel of the identified model">
      <Boolean start="false"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="sensor[20]" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Accelerometer on floor 20: a_meas[20] is an output channel of the identified model">
      <Boolean start="true"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="sample_period" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Period of the identifier's samples, taken at t0 + n*sample_period; fmi2DoStep(t, h) takes those in [t, t + h) with the inputs held (intended: h = sample_period, one sample per step)">
      <Real unit="s" start="0.005" min="1e-9"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="decimation" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Decimation ratio r: one identifier update every r samples (identifier step r * sample_period)">
      <Integer start="20" min="1" max="100000"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="cutoff" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Cutoff of the 2nd-order Butterworth anti-alias low-pass on every channel; must lie below 1/(2 sample_period)">
      <Real unit="Hz" start="2.0" min="1e-9"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="order" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="AR order p of the multi-output ARX model">
      <Integer start="2" min="1" max="10"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="lambda" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="RLS forgetting factor per identifier update, in (0, 1] (memory r * sample_period / (1 - lambda))">
      <Real start="0.99" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="delta" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="RLS initial covariance P0 = delta I (also the trace bound delta n)">
      <Real start="1000.0" min="0.0"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="baseline_f[1]" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Intact lateral frequency 1 for mode tracking (ascending; default the benchmark frame's elastic f1)">
      <Real unit="Hz" start="0.26173" min="0.0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="baseline_f[2]" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Intact lateral frequency 2 for mode tracking (ascending; default the benchmark frame's elastic f2)">
      <Real unit="Hz" start="0.75543" min="0.0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="baseline_f[3]" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Intact lateral frequency 3 for mode tracking (ascending; default the benchmark frame's elastic f3)">
      <Real unit="Hz" start="1.30581" min="0.0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="baseline_f[4]" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Intact lateral frequency 4 for mode tracking (ascending; default the benchmark frame's elastic f4)">
      <Real unit="Hz" start="1.83849" min="0.0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="baseline_f[5]" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Intact lateral frequency 5 for mode tracking (ascending; default the benchmark frame's elastic f5)">
      <Real unit="Hz" start="2.42011" min="0.0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="f_min" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Physical-mode filter: lowest frequency kept (also the lower edge of mode 1's tracking band)">
      <Real unit="Hz" start="0.05" min="0.0"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="f_max" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Physical-mode filter: highest frequency kept (also the upper edge of the last baseline_f's band); above baseline_f[5]">
      <Real unit="Hz" start="2.5" min="0.0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="zeta_max" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Physical-mode filter: poles with damping ratio at or above this are not modes">
      <Real start="0.25" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="noise_rms" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="RMS of white Gaussian noise added inside to every read a_meas channel (0: none)">
      <Real unit="m/s2" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="ag_noise_rms" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="RMS of white Gaussian noise added inside to ag (0: none)">
      <Real unit="m/s2" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="seed" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Seed of the internal noise">
      <Integer start="1" min="0" max="2147483647"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="input_timing" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="When the inputs set before fmi2DoStep(t, h) were sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the identifier after the structure; used one step later)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="f_est[1]" valueReference="301" causality="output" variability="discrete" initial="calculated" description="Identified frequency of lateral mode 1 (0 while not identified)">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="f_est[2]" valueReference="302" causality="output" variability="discrete" initial="calculated" description="Identified frequency of lateral mode 2 (0 while not identified)">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="f_est[3]" valueReference="303" causality="output" variability="discrete" initial="calculated" description="Identified frequency of lateral mode 3 (0 while not identified)">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="zeta_est[1]" valueReference="401" causality="output" variability="discrete" initial="calculated" description="Identified damping ratio of lateral mode 1 (0 while not identified)">
      <Real/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="zeta_est[2]" valueReference="402" causality="output" variability="discrete" initial="calculated" description="Identified damping ratio of lateral mode 2 (0 while not identified)">
      <Real/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="zeta_est[3]" valueReference="403" causality="output" variability="discrete" initial="calculated" description="Identified damping ratio of lateral mode 3 (0 while not identified)">
      <Real/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="identified[1]" valueReference="301" causality="output" variability="discrete" initial="calculated" description="True when the last identifier update found a physical pole in the tracking band of mode 1">
      <Boolean/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="identified[2]" valueReference="302" causality="output" variability="discrete" initial="calculated" description="True when the last identifier update found a physical pole in the tracking band of mode 2">
      <Boolean/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="identified[3]" valueReference="303" causality="output" variability="discrete" initial="calculated" description="True when the last identifier update found a physical pole in the tracking band of mode 3">
      <Boolean/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="updates" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Identifier updates (RLS steps) so far">
      <Integer/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="rms_a" valueReference="7" causality="output" variability="discrete" initial="calculated" description="RMS of the read floor channels (noise included) over the samples of the last identifier update (0 before the first)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="alarm_monitored_mode" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: the tracked mode k whose frequency it watches (default f2)">
      <Integer start="2" min="1" max="3"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="alarm_baseline_f" valueReference="509" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: intact frequency f_ref of the monitored mode; 0 = learn it from the baseline window (use 0 when devices act on the structure)">
      <Real unit="Hz" start="0.0" min="0.0"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="alarm_threshold" valueReference="501" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: size threshold d_min on the equivalent stiffness loss 1 - (f/f_ref)^2, in (0, 1)">
      <Real start="0.06" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="alarm_z_min" valueReference="502" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: significance z_min, the size over its baseline standard deviation">
      <Real start="3.0" min="0.0"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="alarm_hold" valueReference="503" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: hold time the condition size > alarm_threshold and z > alarm_z_min must last (excited) before the alarm latches">
      <Real unit="s" start="1.5" min="0.0"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="alarm_a_min" valueReference="504" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: excitation gate on the running RMS of the read floor accelerations (below it the timer is held and the baseline does not accumulate)">
      <Real unit="m/s2" start="0.05" min="0.0"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="alarm_gate_time" valueReference="505" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: time constant of the running RMS of the excitation gate">
      <Real unit="s" start="1.0" min="0.0"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="alarm_settle" valueReference="506" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: excited time with the mode identified before the baseline window (identifier convergence)">
      <Real unit="s" start="20.0" min="0.0"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="alarm_window" valueReference="507" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: length of the baseline window of excited, identified, intact data (f_ref when learnt, and the scatter of the size)">
      <Real unit="s" start="30.0" min="0.0"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="alarm_sd_min" valueReference="508" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: floor on the baseline standard deviation of the size">
      <Real start="0.002" min="0.0"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="alarm_median" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: length of the running median of the size, in identifier steps (1 = none)">
      <Integer start="9" min="1" max="1000"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="alarm" valueReference="400" causality="output" variability="discrete" initial="calculated" description="Damage alarm: latched stiffness-loss alarm">
      <Boolean/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="alarm_time" valueReference="601" causality="output" variability="discrete" initial="calculated" description="Damage alarm: time it was raised (-1 before)">
      <Real unit="s"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="alarm_size" valueReference="602" causality="output" variability="discrete" initial="calculated" description="Damage alarm: peak equivalent stiffness loss 1 - (f/f_ref)^2 of the monitored mode while its condition held since the alarm (0 before)">
      <Real/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="alarm_confidence" valueReference="603" causality="output" variability="discrete" initial="calculated" description="Damage alarm: z (size over its baseline standard deviation) at that peak (0 before)">
      <Real/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="alarm_mode" valueReference="20" causality="output" variability="discrete" initial="calculated" description="Damage alarm: the mode k that raised it (0 before)">
      <Integer/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="alarm_region" valueReference="21" causality="output" variability="discrete" initial="calculated" description="Damage alarm: region of the loss, 0 = global (always: a frequency alarm does not localise)">
      <Integer/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="alarm_ready" valueReference="401" causality="output" variability="discrete" initial="calculated" description="Damage alarm: the baseline is complete (before, the alarm cannot be raised)">
      <Boolean/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="alarm_excited" valueReference="402" causality="output" variability="discrete" initial="calculated" description="Damage alarm: the running RMS of the read floor accelerations is at least alarm_a_min">
      <Boolean/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="alarm_active" valueReference="403" causality="output" variability="discrete" initial="calculated" description="Damage alarm: its condition holds now, with the data exciting (the hold timer runs)">
      <Boolean/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="alarm_current_size" valueReference="604" causality="output" variability="discrete" initial="calculated" description="Damage alarm: current running-median size of the monitored mode (0 until the baseline is complete)">
      <Real/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="alarm_current_confidence" valueReference="605" causality="output" variability="discrete" initial="calculated" description="Damage alarm: z of the current size (0 until the baseline is complete)">
      <Real/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="sensor_check" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Bad sensors: check every read channel for stuck (silent) and saturated (clipped) values; non-finite values are caught either way. A bad floor channel is excluded and the identifier restarted on the others, until it has passed the check for sensor_readmit">
      <Boolean start="true"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="sensor_stuck_window" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Bad sensors: a channel holding one value this long is reported stuck (sensor_status 1); it is excluded already after 0.1 s">
      <Real unit="s" start="0.5" min="0.0"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="sensor_resettle" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Bad sensors: after a channel is excluded and the identifier restarted, the modes are reported not identified for this long (the fresh fit converges; the damage alarm sees no data)">
      <Real unit="s" start="20.0" min="0.0"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="sensor_status[1]" valueReference="101" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[1] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="sensor_status[2]" valueReference="102" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[2] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="sensor_status[3]" valueReference="103" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[3] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="sensor_status[4]" valueReference="104" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[4] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="sensor_status[5]" valueReference="105" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[5] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="sensor_status[6]" valueReference="106" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[6] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="sensor_status[7]" valueReference="107" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[7] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="sensor_status[8]" valueReference="108" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[8] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="sensor_status[9]" valueReference="109" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[9] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="sensor_status[10]" valueReference="110" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[10] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="sensor_status[11]" valueReference="111" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[11] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="sensor_status[12]" valueReference="112" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[12] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="sensor_status[13]" valueReference="113" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[13] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="sensor_status[14]" valueReference="114" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[14] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="sensor_status[15]" valueReference="115" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[15] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="sensor_status[16]" valueReference="116" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[16] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="sensor_status[17]" valueReference="117" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[17] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="sensor_status[18]" valueReference="118" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[18] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="sensor_status[19]" valueReference="119" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[19] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="sensor_status[20]" valueReference="120" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of a_meas[20] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite">
      <Integer/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="sensor_excluded[1]" valueReference="501" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[1] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="sensor_excluded[2]" valueReference="502" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[2] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="sensor_excluded[3]" valueReference="503" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[3] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="sensor_excluded[4]" valueReference="504" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[4] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="sensor_excluded[5]" valueReference="505" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[5] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="sensor_excluded[6]" valueReference="506" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[6] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="sensor_excluded[7]" valueReference="507" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[7] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="sensor_excluded[8]" valueReference="508" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[8] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="sensor_excluded[9]" valueReference="509" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[9] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="sensor_excluded[10]" valueReference="510" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[10] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="sensor_excluded[11]" valueReference="511" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[11] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="sensor_excluded[12]" valueReference="512" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[12] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="sensor_excluded[13]" valueReference="513" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[13] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="sensor_excluded[14]" valueReference="514" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[14] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="sensor_excluded[15]" valueReference="515" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[15] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="sensor_excluded[16]" valueReference="516" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[16] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="sensor_excluded[17]" valueReference="517" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[17] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="sensor_excluded[18]" valueReference="518" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[18] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="sensor_excluded[19]" valueReference="519" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[19] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="sensor_excluded[20]" valueReference="520" causality="output" variability="discrete" initial="calculated" description="Bad sensors: a_meas[20] is excluded from the identification now (until readmitted, see sensor_readmit)">
      <Boolean/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="ag_status" valueReference="30" causality="output" variability="discrete" initial="calculated" description="Bad sensors: status of ag now (0 ok, 1 stuck, 2 saturated, 3 non-finite); while ag is excluded the identification stops">
      <Integer/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="sensors_excluded" valueReference="31" causality="output" variability="discrete" initial="calculated" description="Bad sensors: channels excluded now (floors and ag; a readmitted channel no longer counts)">
      <Integer/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="f_dev[1]" valueReference="701" causality="input" variability="continuous" description="Device forces: measured total device force of storey 1 (positive resisting positive drift velocity; read only when force_group[1] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="f_dev[2]" valueReference="702" causality="input" variability="continuous" description="Device forces: measured total device force of storey 2 (positive resisting positive drift velocity; read only when force_group[2] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="f_dev[3]" valueReference="703" causality="input" variability="continuous" description="Device forces: measured total device force of storey 3 (positive resisting positive drift velocity; read only when force_group[3] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="f_dev[4]" valueReference="704" causality="input" variability="continuous" description="Device forces: measured total device force of storey 4 (positive resisting positive drift velocity; read only when force_group[4] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="f_dev[5]" valueReference="705" causality="input" variability="continuous" description="Device forces: measured total device force of storey 5 (positive resisting positive drift velocity; read only when force_group[5] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="f_dev[6]" valueReference="706" causality="input" variability="continuous" description="Device forces: measured total device force of storey 6 (positive resisting positive drift velocity; read only when force_group[6] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="f_dev[7]" valueReference="707" causality="input" variability="continuous" description="Device forces: measured total device force of storey 7 (positive resisting positive drift velocity; read only when force_group[7] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="f_dev[8]" valueReference="708" causality="input" variability="continuous" description="Device forces: measured total device force of storey 8 (positive resisting positive drift velocity; read only when force_group[8] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="f_dev[9]" valueReference="709" causality="input" variability="continuous" description="Device forces: measured total device force of storey 9 (positive resisting positive drift velocity; read only when force_group[9] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="f_dev[10]" valueReference="710" causality="input" variability="continuous" description="Device forces: measured total device force of storey 10 (positive resisting positive drift velocity; read only when force_group[10] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="f_dev[11]" valueReference="711" causality="input" variability="continuous" description="Device forces: measured total device force of storey 11 (positive resisting positive drift velocity; read only when force_group[11] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="f_dev[12]" valueReference="712" causality="input" variability="continuous" description="Device forces: measured total device force of storey 12 (positive resisting positive drift velocity; read only when force_group[12] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="f_dev[13]" valueReference="713" causality="input" variability="continuous" description="Device forces: measured total device force of storey 13 (positive resisting positive drift velocity; read only when force_group[13] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="f_dev[14]" valueReference="714" causality="input" variability="continuous" description="Device forces: measured total device force of storey 14 (positive resisting positive drift velocity; read only when force_group[14] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="f_dev[15]" valueReference="715" causality="input" variability="continuous" description="Device forces: measured total device force of storey 15 (positive resisting positive drift velocity; read only when force_group[15] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="f_dev[16]" valueReference="716" causality="input" variability="continuous" description="Device forces: measured total device force of storey 16 (positive resisting positive drift velocity; read only when force_group[16] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="f_dev[17]" valueReference="717" causality="input" variability="continuous" description="Device forces: measured total device force of storey 17 (positive resisting positive drift velocity; read only when force_group[17] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="f_dev[18]" valueReference="718" causality="input" variability="continuous" description="Device forces: measured total device force of storey 18 (positive resisting positive drift velocity; read only when force_group[18] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="f_dev[19]" valueReference="719" causality="input" variability="continuous" description="Device forces: measured total device force of storey 19 (positive resisting positive drift velocity; read only when force_group[19] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="f_dev[20]" valueReference="720" causality="input" variability="continuous" description="Device forces: measured total device force of storey 20 (positive resisting positive drift velocity; read only when force_group[20] &gt; 0 or remove_device_response)">
      <Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="force_group[1]" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[1] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="force_group[2]" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[2] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="force_group[3]" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[3] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="force_group[4]" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[4] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="force_group[5]" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[5] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="force_group[6]" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[6] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="force_group[7]" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[7] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="force_group[8]" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[8] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="force_group[9]" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[9] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="force_group[10]" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[10] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="force_group[11]" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[11] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="force_group[12]" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[12] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="force_group[13]" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[13] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="force_group[14]" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[14] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="force_group[15]" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[15] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="force_group[16]" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[16] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="force_group[17]" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[17] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="force_group[18]" valueReference="58" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[18] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="force_group[19]" valueReference="59" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[19] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="force_group[20]" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="Device forces: the ARX input channel g = 1, 2, ... that f_dev[20] is summed into (0: not read). The groups used must be 1...G without gaps; with G &gt; 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation">
      <Integer start="0" min="0" max="20"/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="force_scale" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Device forces: every force channel is divided by this before the prefilter (keeps the regressor's entries of the order of the accelerations)">
      <Real unit="N" start="1000000.0" min="0.0"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="sensor_readmit" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Bad sensors: an excluded channel whose samples have all passed the check for this long (doubled at each further readmission of that channel) is readmitted and the identifier restarted with it (the modes then resettle for sensor_resettle); 0: an excluded channel is never readmitted">
      <Real unit="s" start="10.0" min="0.0"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="alarm_sd_max" valueReference="510" causality="parameter" variability="fixed" initial="exact" description="Damage alarm: bound on the baseline's scatter (the standard deviation of the size over the baseline window): the baseline completes only when it is at most this, else the window slides on until it is (0.02 = alarm_threshold / alarm_z_min at the defaults: a wandering baseline cannot resolve the threshold); at least alarm_sd_min">
      <Real start="0.02" min="0.0"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="alarm_baseline" valueReference="606" causality="output" variability="discrete" initial="calculated" description="Damage alarm: the baseline f_ref of the monitored mode in use (given or learnt; 0 until the baseline is complete)">
      <Real unit="Hz"/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="alarm_baseline_sd" valueReference="607" causality="output" variability="discrete" initial="calculated" description="Damage alarm: scatter s_k (standard deviation of the size) of the last complete baseline window tested: the accepted one once alarm_ready, before that the last one rejected for exceeding alarm_sd_max (0 before the first complete window)">
      <Real/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="alarm_ready_time" valueReference="608" causality="output" variability="discrete" initial="calculated" description="Damage alarm: time the baseline completed and the alarm armed (-1 before)">
      <Real unit="s"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="remove_device_response" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Device forces: subtract from every read floor acceleration the response of the intact elastic benchmark frame (its 20-mode floor model, as in the controller design model) to the measured storey forces f_dev[1...20], all read; the identified model is then that of the bare frame, not of the frame stiffened by its devices. Not with force_group">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
