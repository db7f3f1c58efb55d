<?xml version="1.0" encoding="UTF-8"?>
<!--
  ground_motion: playback of a recorded accelerogram (two-column text or PEER NGA .AT2) or a
  seeded synthetic record (Kanai-Tajimi filtered white noise, Jennings envelope, scaled to a
  PGA). Written by hand: the contract. fmus/ground-motion-fmu/tests/contract.rs checks it
  against the variable table of fmus/ground-motion-fmu/src/variables.rs.
  Output ag at a communication point t is scale*a(t): linear between samples, 0 before the
  first and after the last sample; g = 9.81 m/s2. See docs/ground-motion.md.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ground_motion"
  guid="{6f1d2a4e-3b7c-4e0a-9a52-0c4d8e7b91f3}"
  description="Ground acceleration: record playback (text or PEER AT2) or seeded synthetic Kanai-Tajimi motion"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="ground_motion"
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
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ag" valueReference="0" causality="output" variability="continuous" initial="calculated" description="Ground acceleration scale*a(t - prelude) at the current communication point (linear between samples, 0 outside the record; the ambient noise before t = prelude)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="pga" valueReference="1" causality="calculatedParameter" variability="fixed" initial="calculated" description="Peak |ag| over the samples of the scaled record">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="record_end" valueReference="2" causality="calculatedParameter" variability="fixed" initial="calculated" description="Time of the record's last sample (prelude + its end); ag = 0 after it">
      <Real unit="s"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="record" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Path of a two-column 'time accel' text file or a PEER NGA .AT2 file; empty: the synthetic record">
      <String start=""/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="units" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Unit of the file's values: auto (m/s2 for text, the header's for .AT2), m/s2, g (9.81 m/s2), cm/s2 or gal">
      <String start="auto"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="scale" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Scale factor (intensity) applied to the record">
      <Real start="1"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="omega_g" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Synthetic: Kanai-Tajimi ground frequency">
      <Real unit="rad/s" start="15.6" min="1e-6"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="zeta_g" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Synthetic: Kanai-Tajimi ground damping ratio">
      <Real start="0.6" min="1e-6"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="duration" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Synthetic: length of the record">
      <Real unit="s" start="20" min="1e-6"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="env_t1" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Synthetic: end of the (t/t1)^2 rise of the Jennings envelope">
      <Real unit="s" start="2" min="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="env_t2" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Synthetic: end of the envelope's plateau">
      <Real unit="s" start="10" min="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="env_decay" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Synthetic: decay rate c of exp(-c (t - t2)) after t2">
      <Real unit="1/s" start="0.3" min="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="target_pga" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Synthetic: peak |a| before scale (0.3 g)">
      <Real unit="m/s2" start="2.943" min="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="synth_dt" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Synthetic: sample interval">
      <Real unit="s" start="0.005" min="1e-6"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="seed" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Synthetic: seed of the white noise (same seed, same record)">
      <Integer start="1" min="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="prelude" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Seconds of ambient white ground noise before the record (the record starts at t = prelude; 0: none)">
      <Real unit="s" start="0" min="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="prelude_rms" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="RMS of the prelude's white ground noise (not scaled by scale)">
      <Real unit="m/s2" start="0.3" min="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="prelude_dt" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Sample interval of the prelude's white noise">
      <Real unit="s" start="0.005" min="1e-6"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="prelude_seed" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Seed of the prelude's white noise">
      <Integer start="1" min="0"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
